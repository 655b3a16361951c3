#!/bin/bash
# A user's mistakes, through the command line as a user types them (docs/testing.md): each
# bad input must give one line on stderr and exit 2, with no traceback and no results
# folder; two good runs must succeed. argparse's own usage errors (no scenario, an unknown
# command or option) print the usage line before the error, as argparse does.
# usage: tools/bad_inputs.sh [CHECKOUT]   (default: this checkout; needs its .venv, make test)
D=$(cd "${1:-$(dirname "$0")/..}" && pwd) || exit 1; cd "$D" || exit 1
A=$D/.venv/bin/agdi; T=$(mktemp -d); bad=0; good=0; tb=0; n=0
printf 'not = [toml' > $T/broken.toml
printf 'name = "x"\nvehicle = "mbari"\n' > $T/notime.toml
sed 's/^seed = 0/seed = -1/' scenarios/staircase.toml > $T/negseed.toml
sed 's/^name = .*/name = "bad name!"/' scenarios/staircase.toml > $T/badname.toml
printf 'bogus = 1\n' | cat scenarios/staircase.toml - > $T/unknownkey.toml
printf '[[row]]\nname = "a"\n' > $T/norow.toml
printf '[[row]]\nname = "a"\nscenario = "%s/scenarios/staircase.toml"\nruns = 0\n' "$D" > $T/runs0.toml
printf 'x = 1\n' > $T/notrows.toml
printf 'name = "c"\nscenarios = ["%s/scenarios/staircase.toml"]\nseeds = 0\n[grid]\n"environment.current_E" = [0.1]\n' "$D" > $T/camp0.toml
printf 'name = "c"\nscenarios = ["%s/scenarios/staircase.toml"]\nseeds = 2\n[grid]\n"environment.nope" = [0.1]\n' "$D" > $T/campkey.toml
printf 'name = "c"\nscenarios = ["nope.toml"]\nseeds = 2\n[grid]\n"environment.current_E" = [0.1]\n' > $T/campscen.toml
printf '\xff\xfe' > $T/binary.toml
check() {  # expected-exit, then the command
  want=$1; shift; n=$((n+1))
  out=$("$@" 2>$T/err >/dev/null); rc=$?
  lines=$(grep -c '' $T/err)
  if grep -q Traceback $T/err; then tb=$((tb+1)); echo "TRACEBACK: $*"; head -3 $T/err; fi
  if [ "$want" = 2 ]; then
    if [ $rc = 2 ] && [ "$lines" = 1 ]; then bad=$((bad+1)); else echo "NOT ONE LINE/2 (rc $rc, $lines lines): $*"; cat $T/err | head -3; fi
  else
    if [ $rc = "$want" ]; then good=$((good+1)); else echo "UNEXPECTED rc $rc: $*"; tail -2 $T/err; fi
  fi
}
S=scenarios/staircase.toml; O="--out $T/o --no-figures"
check 2 $A run $T/missing.toml $O
check 2 $A run $T/broken.toml $O
check 2 $A run $T/binary.toml $O
check 2 $A run $T/notime.toml $O
check 2 $A run $T/negseed.toml $O
check 2 $A run $T/badname.toml $O
check 2 $A run $T/unknownkey.toml $O
# one bad --set each on the staircase
for kv in nonsense \
          controller.law=lqr \
          controller.nope=1 \
          controller.pos_c3=abc \
          controller.pos_u_min=0 \
          controller.pos_u_min=-1 \
          controller.att_freeze_hold=-0.5 \
          controller.pos_ff_accel=2 \
          controller.obs_water=0.5 \
          controller.obs_start=2 \
          controller.obs_prior=0 \
          loop.psi_widen_deg=-1 \
          loop.psi_widen_deg=46 \
          loop.psi_widen_rate_deg_s=-2 \
          metrics.settling_dwell=1 \
          metrics.settling_band=0 \
          controller.obs_L_v=50 \
          controller.obs_L_m=0 \
          controller.pos_filter_omega=0 \
          time.dt=0 \
          time.dt=0.07 \
          time.duration=-5 \
          time.transient=1e9 \
          time.duration=1e12 \
          loop.control_rate_hz=0 \
          loop.theta_max_deg=95 \
          loop.psi_max_deg=90 \
          loop.dive_max_deg=100 \
          loop.wave_filter=3 \
          loop.servo_time_constant_s=0.001 \
          environment.wave_amplitude=-1 \
          environment.wave_period=0 \
          perturbation.table1_variation=0.7 \
          reference.kind=spiral \
          reference.steps=0 \
          reference.step_period=0 \
          vehicle=submarine \
          limits.error=0; do
  check 2 $A run $S $O --set "$kv"
done
check 2 $A run $S $O --runs 0
check 2 $A run $S $O --seed -3
check 2 $A run scenarios/remus-rudder-step.toml $O --set controller.law=pid --set reference.kind=helix
check 2 $A compare $S --laws agdi,lqr --out $T/c
check 2 $A compare $S --runs 0 --out $T/c
check 2 $A compare --variants $T/norow.toml --out $T/c
check 2 $A compare --variants $T/runs0.toml --out $T/c
check 2 $A compare --variants $T/notrows.toml --out $T/c
check 2 $A compare --variants $T/missing.toml --out $T/c
check 2 $A compare scenarios/remus-rudder-step.toml --out $T/c
check 2 $A campaign $T/camp0.toml --out $T/k
check 2 $A campaign $T/campkey.toml --out $T/k
check 2 $A campaign $T/campscen.toml --out $T/k
check 2 $A campaign $T/missing.toml --out $T/k
check 2 $A campaign scenarios/campaigns/robustness.toml --workers 0 --out $T/k
check 2 $A vehicle nosuch
check 2 $A vehicle $T/broken.toml
check 2 $A linearise nosuch
check 2 $A linearise remus --set B=abc
check 2 $A linearise remus --set nope=1
check 2 $A generate --structure nosuch
check 2 $A bench --bogus
check 2 $A run
check 2 $A frobnicate
check 2 $A run $S --out /proc/forbidden --no-figures
check 2 $D/.venv/bin/python tools/tune.py agdi remus --sweeps 0 --set controller.pos_shape=7
check 2 $D/.venv/bin/python tools/tune.py agdi mbari --sweeps 0 --set nonsense
check 2 $D/.venv/bin/python tools/variant_table.py --check --doc README.md
check 0 $A vehicle remus
check 0 $A run $S --out $T/ok --no-figures --set time.duration=20
for d in o c k; do [ -e $T/$d ] && echo "RESULTS LEFT: $T/$d"; done
echo "$n cases: $bad bad inputs one line exit 2, $good good runs, $tb tracebacks"
rm -rf $T
[ "$tb" = 0 ] && [ "$good" = 2 ] && [ $((bad + 3)) = $((n - 2)) ]
