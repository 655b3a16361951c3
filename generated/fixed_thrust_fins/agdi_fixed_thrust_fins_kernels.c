/*
 * GENERATED FILE - DO NOT EDIT.
 * Kernels of model structure 'fixed_thrust_fins',
 * derived in derive/*.py (SymPy) and exported through CasADi SX with common
 * subexpression elimination. Regenerate with `agdi generate` (or `make generate`);
 * check with `agdi generate --check`.
 * derivation sources sha256: db14a9811e5a90226ffe5ef84697ae0410745fd66a86442a6a49f06984ab6daa
 * agdi_fixed_thrust_fins_mass_inverse: 576 instructions
 * agdi_fixed_thrust_fins_plant: 601 instructions
 * agdi_fixed_thrust_fins_inner: 4177 instructions
 * agdi_fixed_thrust_fins_outer: 1333 instructions
 * agdi_fixed_thrust_fins_sample_agdi: 1440 instructions
 * agdi_fixed_thrust_fins_sample_agdi_printed: 2586 instructions
 * agdi_fixed_thrust_fins_sample_pid: 229 instructions
 * agdi_fixed_thrust_fins_sample_open_loop: 130 instructions
 * agdi_fixed_thrust_fins_advance: 2481 instructions
 * agdi_fixed_thrust_fins_step: 17 instructions
 * agdi_fixed_thrust_fins_chunk: 1290 instructions
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) agdi_fixed_thrust_fins_kernels_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_copy CASADI_PREFIX(copy)
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s11 CASADI_PREFIX(s11)
#define casadi_s12 CASADI_PREFIX(s12)
#define casadi_s13 CASADI_PREFIX(s13)
#define casadi_s14 CASADI_PREFIX(s14)
#define casadi_s15 CASADI_PREFIX(s15)
#define casadi_s16 CASADI_PREFIX(s16)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
#define casadi_sign CASADI_PREFIX(sign)
#define casadi_sq CASADI_PREFIX(sq)
#define casadi_zeros CASADI_PREFIX(zeros)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

casadi_real casadi_sign(casadi_real x) { return x<0 ? -1 : x>0 ? 1 : x;}

#define casadi_to_int(x) ((casadi_int) x)

void casadi_copy(const casadi_real* x, casadi_int n, casadi_real* y) {
  casadi_int i;
  if (y) {
    if (x) {
      for (i=0; i<n; ++i) *y++ = *x++;
    } else {
      for (i=0; i<n; ++i) *y++ = 0.;
    }
  }
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_kernels_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_kernels_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_kernels_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {41, 1, 1};
static const casadi_int casadi_s1[3] = {36, 1, 1};
static const casadi_int casadi_s2[3] = {12, 1, 1};
static const casadi_int casadi_s3[3] = {2, 1, 1};
static const casadi_int casadi_s4[3] = {77, 1, 1};
static const casadi_int casadi_s5[3] = {6, 1, 1};
static const casadi_int casadi_s6[3] = {5, 1, 1};
static const casadi_int casadi_s7[3] = {1, 1, 1};
static const casadi_int casadi_s8[3] = {3, 1, 1};
static const casadi_int casadi_s9[3] = {62, 1, 1};
static const casadi_int casadi_s10[3] = {8, 1, 1};
static const casadi_int casadi_s11[3] = {83, 1, 1};
static const casadi_int casadi_s12[3] = {11, 1, 1};
static const casadi_int casadi_s13[3] = {7, 1, 1};
static const casadi_int casadi_s14[3] = {1, 256, 1};
static const casadi_int casadi_s15[3] = {8, 256, 1};
static const casadi_int casadi_s16[3] = {62, 256, 1};

static const casadi_real casadi_zeros[2048] = 
  {0.};

/* agdi_fixed_thrust_fins_mass_inverse:(p_plant[41])->(Minv[36]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[0]? arg[0][13] : 0;
  a01=(a00-a01);
  a02=casadi_sq(a01);
  a03=arg[0]? arg[0][8] : 0;
  a03=(a00*a03);
  a04=casadi_sq(a03);
  a02=(a02+a04);
  a05=arg[0]? arg[0][7] : 0;
  a05=(a00*a05);
  a06=casadi_sq(a05);
  a02=(a02+a06);
  a02=sqrt(a02);
  a01=(a01/a02);
  a06=(a05*a01);
  a07=arg[0]? arg[0][5] : 0;
  a08=arg[0]? arg[0][18] : 0;
  a07=(a07-a08);
  a08=(a05/a02);
  a09=(a07*a08);
  a06=(a06+a09);
  a09=(a06*a01);
  a09=(a09-a05);
  a10=arg[0]? arg[0][6] : 0;
  a10=(a00*a10);
  a11=arg[0]? arg[0][20] : 0;
  a11=(a10-a11);
  a12=(a11*a08);
  a13=(a12*a01);
  a14=casadi_sq(a13);
  a15=arg[0]? arg[0][14] : 0;
  a15=(a00-a15);
  a16=casadi_sq(a15);
  a14=(a14+a16);
  a14=(a14+a04);
  a04=(a03/a02);
  a16=(a12*a04);
  a17=casadi_sq(a16);
  a14=(a14+a17);
  a17=(a12*a08);
  a17=(a11-a17);
  a18=casadi_sq(a17);
  a14=(a14+a18);
  a14=sqrt(a14);
  a13=(a13/a14);
  a18=(a09*a13);
  a15=(a15/a14);
  a19=(a11*a15);
  a18=(a18+a19);
  a19=(a06*a04);
  a16=(a16/a14);
  a20=(a19*a16);
  a18=(a18+a20);
  a20=(a06*a08);
  a07=(a07-a20);
  a17=(a17/a14);
  a20=(a07*a17);
  a18=(a18+a20);
  a20=(a18*a13);
  a09=(a09-a20);
  a20=arg[0]? arg[0][19] : 0;
  a20=(a20+a10);
  a10=(a20*a04);
  a21=(a10*a01);
  a22=(a21*a13);
  a23=(a03/a14);
  a24=(a05*a23);
  a22=(a22-a24);
  a24=(a10*a04);
  a24=(a24-a20);
  a25=(a24*a16);
  a22=(a22+a25);
  a25=(a10*a08);
  a26=(a25*a17);
  a22=(a22-a26);
  a26=(a22*a13);
  a21=(a21-a26);
  a26=casadi_sq(a21);
  a27=(a22*a15);
  a28=casadi_sq(a27);
  a26=(a26+a28);
  a28=arg[0]? arg[0][15] : 0;
  a00=(a00-a28);
  a28=casadi_sq(a00);
  a26=(a26+a28);
  a28=(a22*a23);
  a28=(a05+a28);
  a29=casadi_sq(a28);
  a26=(a26+a29);
  a29=(a22*a16);
  a24=(a24-a29);
  a29=casadi_sq(a24);
  a26=(a26+a29);
  a29=(a22*a17);
  a25=(a25+a29);
  a29=casadi_sq(a25);
  a26=(a26+a29);
  a26=sqrt(a26);
  a21=(a21/a26);
  a29=(a09*a21);
  a30=(a18*a15);
  a11=(a11-a30);
  a27=(a27/a26);
  a30=(a11*a27);
  a29=(a29-a30);
  a30=(a18*a23);
  a28=(a28/a26);
  a31=(a30*a28);
  a29=(a29+a31);
  a31=(a18*a16);
  a19=(a19-a31);
  a24=(a24/a26);
  a31=(a19*a24);
  a29=(a29+a31);
  a31=(a18*a17);
  a07=(a07-a31);
  a25=(a25/a26);
  a31=(a07*a25);
  a29=(a29-a31);
  a31=(a29*a21);
  a09=(a09-a31);
  a31=(a03*a15);
  a32=arg[0]? arg[0][3] : 0;
  a33=arg[0]? arg[0][16] : 0;
  a32=(a32-a33);
  a33=(a32*a23);
  a31=(a31+a33);
  a33=(a31*a13);
  a34=(a33*a21);
  a35=(a31*a15);
  a35=(a35-a03);
  a36=(a35*a27);
  a34=(a34-a36);
  a00=(a00/a26);
  a36=(a05*a00);
  a34=(a34+a36);
  a36=(a31*a23);
  a32=(a32-a36);
  a36=(a32*a28);
  a34=(a34+a36);
  a36=(a31*a16);
  a37=(a36*a24);
  a34=(a34+a37);
  a37=(a31*a17);
  a38=(a37*a25);
  a34=(a34-a38);
  a38=(a34*a21);
  a33=(a33-a38);
  a38=casadi_sq(a33);
  a39=(a34*a27);
  a35=(a35+a39);
  a39=casadi_sq(a35);
  a38=(a38+a39);
  a39=(a34*a00);
  a05=(a05-a39);
  a39=casadi_sq(a05);
  a38=(a38+a39);
  a39=(a34*a28);
  a32=(a32-a39);
  a39=casadi_sq(a32);
  a38=(a38+a39);
  a39=(a34*a24);
  a36=(a36-a39);
  a39=casadi_sq(a36);
  a38=(a38+a39);
  a39=(a34*a25);
  a37=(a37+a39);
  a39=casadi_sq(a37);
  a38=(a38+a39);
  a38=sqrt(a38);
  a33=(a33/a38);
  a39=(a09*a33);
  a40=(a29*a27);
  a11=(a11+a40);
  a35=(a35/a38);
  a40=(a11*a35);
  a39=(a39+a40);
  a40=(a29*a00);
  a05=(a05/a38);
  a41=(a40*a05);
  a39=(a39-a41);
  a41=(a29*a28);
  a30=(a30-a41);
  a32=(a32/a38);
  a41=(a30*a32);
  a39=(a39+a41);
  a41=(a29*a24);
  a19=(a19-a41);
  a36=(a36/a38);
  a41=(a19*a36);
  a39=(a39+a41);
  a41=(a29*a25);
  a07=(a07+a41);
  a37=(a37/a38);
  a41=(a07*a37);
  a39=(a39+a41);
  a41=(a39*a33);
  a09=(a09-a41);
  a41=(a03*a01);
  a42=arg[0]? arg[0][4] : 0;
  a43=arg[0]? arg[0][17] : 0;
  a42=(a42-a43);
  a43=(a42*a04);
  a41=(a41+a43);
  a43=(a41*a01);
  a03=(a03-a43);
  a43=(a03*a13);
  a44=(a41*a04);
  a42=(a42-a44);
  a44=(a42*a16);
  a43=(a43+a44);
  a44=(a41*a08);
  a45=(a44*a17);
  a43=(a43+a45);
  a45=(a43*a13);
  a03=(a03-a45);
  a45=(a03*a21);
  a46=(a43*a15);
  a47=(a46*a27);
  a45=(a45+a47);
  a47=(a20*a00);
  a45=(a45-a47);
  a47=(a43*a23);
  a48=(a47*a28);
  a45=(a45+a48);
  a48=(a43*a16);
  a42=(a42-a48);
  a48=(a42*a24);
  a45=(a45+a48);
  a48=(a43*a17);
  a44=(a44-a48);
  a48=(a44*a25);
  a45=(a45-a48);
  a48=(a45*a21);
  a03=(a03-a48);
  a48=(a03*a33);
  a49=(a45*a27);
  a49=(a49-a46);
  a46=(a49*a35);
  a48=(a48+a46);
  a46=(a45*a00);
  a20=(a20+a46);
  a46=(a20*a05);
  a48=(a48-a46);
  a46=(a45*a28);
  a47=(a47-a46);
  a46=(a47*a32);
  a48=(a48+a46);
  a46=(a45*a24);
  a42=(a42-a46);
  a46=(a42*a36);
  a48=(a48+a46);
  a46=(a45*a25);
  a44=(a44+a46);
  a46=(a44*a37);
  a48=(a48+a46);
  a46=(a48*a33);
  a03=(a03-a46);
  a46=casadi_sq(a03);
  a50=(a48*a35);
  a49=(a49-a50);
  a50=casadi_sq(a49);
  a46=(a46+a50);
  a50=(a48*a05);
  a20=(a20+a50);
  a50=casadi_sq(a20);
  a46=(a46+a50);
  a50=(a48*a32);
  a47=(a47-a50);
  a50=casadi_sq(a47);
  a46=(a46+a50);
  a50=(a48*a36);
  a42=(a42-a50);
  a50=casadi_sq(a42);
  a46=(a46+a50);
  a50=(a48*a37);
  a44=(a44-a50);
  a50=casadi_sq(a44);
  a46=(a46+a50);
  a46=sqrt(a46);
  a03=(a03/a46);
  a50=(a09*a03);
  a51=(a39*a35);
  a11=(a11-a51);
  a49=(a49/a46);
  a51=(a11*a49);
  a50=(a50+a51);
  a51=(a39*a05);
  a40=(a40+a51);
  a20=(a20/a46);
  a51=(a40*a20);
  a50=(a50+a51);
  a51=(a39*a32);
  a30=(a30-a51);
  a47=(a47/a46);
  a51=(a30*a47);
  a50=(a50+a51);
  a51=(a39*a36);
  a19=(a19-a51);
  a42=(a42/a46);
  a51=(a19*a42);
  a50=(a50+a51);
  a51=(a39*a37);
  a07=(a07-a51);
  a44=(a44/a46);
  a51=(a07*a44);
  a50=(a50+a51);
  a51=(a50*a03);
  a09=(a09-a51);
  a51=casadi_sq(a09);
  a52=(a50*a49);
  a11=(a11-a52);
  a52=casadi_sq(a11);
  a51=(a51+a52);
  a52=(a50*a20);
  a52=(a52-a40);
  a40=casadi_sq(a52);
  a51=(a51+a40);
  a40=(a50*a47);
  a30=(a30-a40);
  a40=casadi_sq(a30);
  a51=(a51+a40);
  a40=(a50*a42);
  a19=(a19-a40);
  a40=casadi_sq(a19);
  a51=(a51+a40);
  a40=(a50*a44);
  a07=(a07-a40);
  a40=casadi_sq(a07);
  a51=(a51+a40);
  a51=sqrt(a51);
  a09=(a09/a51);
  a09=(a09/a51);
  a40=(a06*a09);
  a01=(a01+a40);
  a40=(a50*a09);
  a03=(a03-a40);
  a03=(a03/a46);
  a40=(a41*a03);
  a01=(a01-a40);
  a40=(a29*a09);
  a21=(a21-a40);
  a40=(a45*a03);
  a21=(a21-a40);
  a40=(a39*a09);
  a33=(a33-a40);
  a40=(a48*a03);
  a33=(a33-a40);
  a33=(a33/a38);
  a40=(a34*a33);
  a21=(a21-a40);
  a21=(a21/a26);
  a40=(a10*a21);
  a01=(a01+a40);
  a40=(a18*a09);
  a13=(a13-a40);
  a40=(a43*a03);
  a13=(a13-a40);
  a40=(a31*a33);
  a13=(a13+a40);
  a40=(a22*a21);
  a13=(a13-a40);
  a13=(a13/a14);
  a40=(a12*a13);
  a01=(a01+a40);
  a01=(a01/a02);
  if (res[0]!=0) res[0][0]=a01;
  a11=(a11/a51);
  a11=(a11/a51);
  a01=(a06*a11);
  a40=(a50*a11);
  a49=(a49-a40);
  a49=(a49/a46);
  a40=(a41*a49);
  a01=(a01-a40);
  a40=(a29*a11);
  a27=(a27+a40);
  a40=(a45*a49);
  a27=(a27+a40);
  a40=(a39*a11);
  a35=(a35-a40);
  a40=(a48*a49);
  a35=(a35-a40);
  a35=(a35/a38);
  a40=(a34*a35);
  a27=(a27+a40);
  a27=(a27/a26);
  a40=(a10*a27);
  a01=(a01-a40);
  a40=(a18*a11);
  a15=(a15-a40);
  a40=(a43*a49);
  a15=(a15-a40);
  a40=(a31*a35);
  a15=(a15+a40);
  a40=(a22*a27);
  a15=(a15+a40);
  a15=(a15/a14);
  a40=(a12*a15);
  a01=(a01+a40);
  a01=(a01/a02);
  if (res[0]!=0) res[0][1]=a01;
  a52=(a52/a51);
  a52=(a52/a51);
  a01=(a06*a52);
  a40=(a50*a52);
  a20=(a20+a40);
  a20=(a20/a46);
  a40=(a41*a20);
  a01=(a01+a40);
  a40=(a29*a52);
  a00=(a00-a40);
  a40=(a45*a20);
  a00=(a00+a40);
  a40=(a39*a52);
  a05=(a05-a40);
  a40=(a48*a20);
  a05=(a05+a40);
  a05=(a05/a38);
  a40=(a34*a05);
  a00=(a00-a40);
  a00=(a00/a26);
  a40=(a10*a00);
  a01=(a01+a40);
  a40=(a43*a20);
  a53=(a18*a52);
  a40=(a40-a53);
  a53=(a31*a05);
  a40=(a40+a53);
  a53=(a22*a00);
  a40=(a40-a53);
  a40=(a40/a14);
  a53=(a12*a40);
  a01=(a01+a53);
  a01=(a01/a02);
  if (res[0]!=0) res[0][2]=a01;
  a30=(a30/a51);
  a30=(a30/a51);
  a01=(a06*a30);
  a53=(a50*a30);
  a47=(a47-a53);
  a47=(a47/a46);
  a53=(a41*a47);
  a01=(a01-a53);
  a53=(a29*a30);
  a28=(a28-a53);
  a53=(a45*a47);
  a28=(a28-a53);
  a53=(a39*a30);
  a32=(a32-a53);
  a53=(a48*a47);
  a32=(a32-a53);
  a32=(a32/a38);
  a53=(a34*a32);
  a28=(a28-a53);
  a28=(a28/a26);
  a53=(a10*a28);
  a01=(a01+a53);
  a53=(a31*a32);
  a54=(a18*a30);
  a23=(a23+a54);
  a54=(a43*a47);
  a23=(a23+a54);
  a53=(a53-a23);
  a23=(a22*a28);
  a53=(a53-a23);
  a53=(a53/a14);
  a23=(a12*a53);
  a01=(a01+a23);
  a01=(a01/a02);
  if (res[0]!=0) res[0][3]=a01;
  a19=(a19/a51);
  a19=(a19/a51);
  a01=(a06*a19);
  a04=(a04+a01);
  a01=(a50*a19);
  a42=(a42-a01);
  a42=(a42/a46);
  a01=(a41*a42);
  a04=(a04-a01);
  a01=(a29*a19);
  a24=(a24-a01);
  a01=(a45*a42);
  a24=(a24-a01);
  a01=(a39*a19);
  a36=(a36-a01);
  a01=(a48*a42);
  a36=(a36-a01);
  a36=(a36/a38);
  a01=(a34*a36);
  a24=(a24-a01);
  a24=(a24/a26);
  a01=(a10*a24);
  a04=(a04+a01);
  a01=(a18*a19);
  a16=(a16-a01);
  a01=(a43*a42);
  a16=(a16-a01);
  a01=(a31*a36);
  a16=(a16+a01);
  a01=(a22*a24);
  a16=(a16-a01);
  a16=(a16/a14);
  a01=(a12*a16);
  a04=(a04+a01);
  a04=(a04/a02);
  if (res[0]!=0) res[0][4]=a04;
  a07=(a07/a51);
  a07=(a07/a51);
  a06=(a06*a07);
  a06=(a06-a08);
  a50=(a50*a07);
  a44=(a44-a50);
  a44=(a44/a46);
  a41=(a41*a44);
  a06=(a06-a41);
  a29=(a29*a07);
  a25=(a25+a29);
  a45=(a45*a44);
  a25=(a25+a45);
  a39=(a39*a07);
  a37=(a37-a39);
  a48=(a48*a44);
  a37=(a37-a48);
  a37=(a37/a38);
  a34=(a34*a37);
  a25=(a25+a34);
  a25=(a25/a26);
  a10=(a10*a25);
  a06=(a06-a10);
  a18=(a18*a07);
  a17=(a17-a18);
  a43=(a43*a44);
  a17=(a17-a43);
  a31=(a31*a37);
  a17=(a17+a31);
  a22=(a22*a25);
  a17=(a17+a22);
  a17=(a17/a14);
  a12=(a12*a17);
  a06=(a06+a12);
  a06=(a06/a02);
  if (res[0]!=0) res[0][5]=a06;
  if (res[0]!=0) res[0][6]=a13;
  if (res[0]!=0) res[0][7]=a15;
  if (res[0]!=0) res[0][8]=a40;
  if (res[0]!=0) res[0][9]=a53;
  if (res[0]!=0) res[0][10]=a16;
  if (res[0]!=0) res[0][11]=a17;
  if (res[0]!=0) res[0][12]=a21;
  a27=(-a27);
  if (res[0]!=0) res[0][13]=a27;
  if (res[0]!=0) res[0][14]=a00;
  if (res[0]!=0) res[0][15]=a28;
  if (res[0]!=0) res[0][16]=a24;
  a25=(-a25);
  if (res[0]!=0) res[0][17]=a25;
  if (res[0]!=0) res[0][18]=a33;
  if (res[0]!=0) res[0][19]=a35;
  if (res[0]!=0) res[0][20]=a05;
  if (res[0]!=0) res[0][21]=a32;
  if (res[0]!=0) res[0][22]=a36;
  if (res[0]!=0) res[0][23]=a37;
  if (res[0]!=0) res[0][24]=a03;
  if (res[0]!=0) res[0][25]=a49;
  a20=(-a20);
  if (res[0]!=0) res[0][26]=a20;
  if (res[0]!=0) res[0][27]=a47;
  if (res[0]!=0) res[0][28]=a42;
  if (res[0]!=0) res[0][29]=a44;
  if (res[0]!=0) res[0][30]=a09;
  if (res[0]!=0) res[0][31]=a11;
  if (res[0]!=0) res[0][32]=a52;
  if (res[0]!=0) res[0][33]=a30;
  if (res[0]!=0) res[0][34]=a19;
  if (res[0]!=0) res[0][35]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_mass_inverse(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_mass_inverse_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_mass_inverse_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_mass_inverse_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_mass_inverse_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_mass_inverse_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_mass_inverse_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_mass_inverse_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_mass_inverse_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p_plant";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_mass_inverse_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Minv";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_mass_inverse_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_mass_inverse_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_mass_inverse_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_mass_inverse_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_plant:(x[12],delta[2],p[77],flow[6])->(x_dot[12]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67;
  a00=arg[0]? arg[0][7] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=cos(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=sin(a03);
  a05=(a02*a04);
  a06=arg[0]? arg[0][4] : 0;
  a07=sin(a06);
  a08=(a05*a07);
  a03=cos(a03);
  a01=sin(a01);
  a09=(a03*a01);
  a08=(a08-a09);
  a10=(a00*a08);
  a11=arg[0]? arg[0][8] : 0;
  a12=(a04*a01);
  a13=(a03*a02);
  a14=(a13*a07);
  a14=(a12+a14);
  a15=(a11*a14);
  a10=(a10+a15);
  a15=arg[0]? arg[0][6] : 0;
  a16=(a15*a02);
  a17=cos(a06);
  a16=(a16*a17);
  a10=(a10+a16);
  if (res[0]!=0) res[0][0]=a10;
  a12=(a12*a07);
  a13=(a13+a12);
  a12=(a00*a13);
  a09=(a09*a07);
  a10=(a09-a05);
  a16=(a11*a10);
  a12=(a12+a16);
  a16=(a15*a17);
  a16=(a16*a01);
  a12=(a12+a16);
  if (res[0]!=0) res[0][1]=a12;
  a12=(a00*a17);
  a12=(a12*a04);
  a16=(a15*a07);
  a12=(a12-a16);
  a16=(a11*a03);
  a16=(a16*a17);
  a12=(a12+a16);
  if (res[0]!=0) res[0][2]=a12;
  a12=arg[0]? arg[0][9] : 0;
  a16=arg[0]? arg[0][10] : 0;
  a18=(a16*a04);
  a06=tan(a06);
  a18=(a18*a06);
  a18=(a12+a18);
  a19=arg[0]? arg[0][11] : 0;
  a20=(a19*a03);
  a20=(a20*a06);
  a18=(a18+a20);
  if (res[0]!=0) res[0][3]=a18;
  a18=(a16*a03);
  a20=(a19*a04);
  a18=(a18-a20);
  if (res[0]!=0) res[0][4]=a18;
  a18=(a16/a17);
  a18=(a18*a04);
  a20=(a19/a17);
  a20=(a20*a03);
  a18=(a18+a20);
  if (res[0]!=0) res[0][5]=a18;
  a18=arg[2]? arg[2][41] : 0;
  a20=arg[2]? arg[2][38] : 0;
  a06=arg[2]? arg[2][12] : 0;
  a21=(a06*a07);
  a20=(a20+a21);
  a21=arg[2]? arg[2][20] : 0;
  a22=(a21*a19);
  a23=arg[2]? arg[2][14] : 0;
  a24=arg[3]? arg[3][1] : 0;
  a25=(a24*a13);
  a26=(a00-a25);
  a27=arg[3]? arg[3][0] : 0;
  a28=(a27*a08);
  a26=(a26-a28);
  a29=arg[3]? arg[3][2] : 0;
  a30=(a29*a17);
  a30=(a30*a04);
  a26=(a26-a30);
  a31=(a23*a26);
  a22=(a22+a31);
  a31=(a19*a22);
  a20=(a20-a31);
  a31=arg[2]? arg[2][13] : 0;
  a32=(a25+a28);
  a32=(a32+a30);
  a33=(a19*a32);
  a34=arg[3]? arg[3][5] : 0;
  a35=(a34*a07);
  a33=(a33-a35);
  a36=(a24*a10);
  a37=(a27*a14);
  a38=(a36+a37);
  a39=(a29*a03);
  a39=(a39*a17);
  a38=(a38+a39);
  a40=(a16*a38);
  a33=(a33-a40);
  a40=arg[3]? arg[3][4] : 0;
  a41=(a40*a17);
  a41=(a41*a01);
  a33=(a33+a41);
  a42=arg[3]? arg[3][3] : 0;
  a43=(a42*a02);
  a43=(a43*a17);
  a33=(a33+a43);
  a33=(a31*a33);
  a20=(a20-a33);
  a33=arg[2]? arg[2][19] : 0;
  a44=(a33*a16);
  a45=arg[2]? arg[2][15] : 0;
  a46=(a11-a36);
  a46=(a46-a37);
  a46=(a46-a39);
  a47=(a45*a46);
  a44=(a44+a47);
  a47=(a16*a44);
  a20=(a20+a47);
  a47=arg[2]? arg[2][1] : 0;
  a48=(a06/a47);
  a41=(a41-a35);
  a41=(a41+a43);
  a43=(a48*a41);
  a20=(a20+a43);
  a43=arg[2]? arg[2][21] : 0;
  a29=(a29*a07);
  a35=(a15+a29);
  a49=(a24*a17);
  a49=(a49*a01);
  a35=(a35-a49);
  a27=(a27*a02);
  a27=(a27*a17);
  a35=(a35-a27);
  a43=(a43*a35);
  a02=casadi_fabs(a35);
  a43=(a43*a02);
  a20=(a20+a43);
  a43=arg[2]? arg[2][2] : 0;
  a02=(a43*a19);
  a01=(a02*a00);
  a20=(a20+a01);
  a50=arg[2]? arg[2][6] : 0;
  a51=(a43*a50);
  a52=casadi_sq(a16);
  a53=(a51*a52);
  a20=(a20+a53);
  a53=casadi_sq(a19);
  a51=(a51*a53);
  a20=(a20+a51);
  a51=(a47*a43);
  a54=(a51*a07);
  a20=(a20-a54);
  a54=(a43*a16);
  a55=(a54*a11);
  a20=(a20-a55);
  a56=(a43*a12);
  a57=(a56*a16);
  a58=arg[2]? arg[2][7] : 0;
  a59=(a57*a58);
  a20=(a20-a59);
  a59=(a56*a19);
  a60=arg[2]? arg[2][8] : 0;
  a61=(a59*a60);
  a20=(a20-a61);
  a18=(a18*a20);
  a61=arg[2]? arg[2][42] : 0;
  a13=(a40*a13);
  a08=(a42*a08);
  a13=(a13+a08);
  a08=(a34*a17);
  a08=(a08*a04);
  a62=(a13+a08);
  a63=(a48*a62);
  a64=(a12*a44);
  a38=(a12*a38);
  a13=(a13+a38);
  a49=(a49-a29);
  a49=(a49+a27);
  a27=(a19*a49);
  a13=(a13-a27);
  a13=(a13+a08);
  a23=(a23*a13);
  a64=(a64+a23);
  a63=(a63-a64);
  a64=(a31*a19);
  a64=(a64*a35);
  a63=(a63+a64);
  a64=arg[2]? arg[2][24] : 0;
  a64=(a64*a19);
  a23=casadi_fabs(a19);
  a64=(a64*a23);
  a63=(a63+a64);
  a64=arg[2]? arg[2][31] : 0;
  a64=(a64*a35);
  a64=(a64*a26);
  a63=(a63+a64);
  a64=arg[2]? arg[2][22] : 0;
  a64=(a64*a26);
  a08=(a25-a00);
  a08=(a08+a28);
  a08=(a08+a30);
  a08=casadi_fabs(a08);
  a64=(a64*a08);
  a63=(a63+a64);
  a64=(a56*a11);
  a63=(a63+a64);
  a27=(a43*a58);
  a29=casadi_sq(a12);
  a38=(a27*a29);
  a63=(a63+a38);
  a27=(a27*a53);
  a63=(a63+a27);
  a27=(a06*a17);
  a27=(a27*a04);
  a63=(a63-a27);
  a02=(a02*a15);
  a63=(a63-a02);
  a27=(a51*a17);
  a27=(a27*a04);
  a63=(a63+a27);
  a57=(a57*a50);
  a63=(a63-a57);
  a57=(a54*a19);
  a27=(a57*a60);
  a63=(a63-a27);
  a27=-5.0000000000000000e-01;
  a53=arg[2]? arg[2][37] : 0;
  a27=(a27*a53);
  a38=arg[2]? arg[2][36] : 0;
  a27=(a27*a38);
  a65=arg[2]? arg[2][0] : 0;
  a27=(a27*a65);
  a66=arg[2]? arg[2][35] : 0;
  a67=(a19*a66);
  a67=(a00+a67);
  a67=(a67-a25);
  a67=(a67-a28);
  a67=(a67-a30);
  a67=(a35*a67);
  a30=arg[1]? arg[1][1] : 0;
  a28=casadi_sq(a35);
  a30=(a30*a28);
  a67=(a67-a30);
  a30=(a27*a67);
  a63=(a63+a30);
  a61=(a61*a63);
  a18=(a18+a61);
  a61=arg[2]? arg[2][43] : 0;
  a30=(a12*a22);
  a40=(a40*a10);
  a42=(a42*a14);
  a40=(a40+a42);
  a49=(a16*a49);
  a49=(a40+a49);
  a32=(a12*a32);
  a49=(a49-a32);
  a34=(a34*a03);
  a34=(a34*a17);
  a49=(a49+a34);
  a45=(a45*a49);
  a30=(a30-a45);
  a40=(a40+a34);
  a48=(a48*a40);
  a30=(a30+a48);
  a48=arg[2]? arg[2][25] : 0;
  a48=(a48*a16);
  a34=casadi_fabs(a16);
  a48=(a48*a34);
  a30=(a30+a48);
  a48=arg[2]? arg[2][32] : 0;
  a48=(a48*a35);
  a48=(a48*a46);
  a30=(a30+a48);
  a48=arg[2]? arg[2][23] : 0;
  a48=(a48*a46);
  a45=(a37-a11);
  a05=(a05-a09);
  a24=(a24*a05);
  a45=(a45-a24);
  a45=(a45+a39);
  a45=casadi_fabs(a45);
  a48=(a48*a45);
  a30=(a30+a48);
  a54=(a54*a15);
  a30=(a30+a54);
  a43=(a43*a60);
  a29=(a43*a29);
  a30=(a30+a29);
  a43=(a43*a52);
  a30=(a30+a43);
  a43=(a06*a03);
  a43=(a43*a17);
  a30=(a30-a43);
  a43=(a31*a16);
  a43=(a43*a35);
  a30=(a30-a43);
  a56=(a56*a00);
  a30=(a30-a56);
  a00=(a51*a03);
  a00=(a00*a17);
  a30=(a30+a00);
  a59=(a59*a50);
  a30=(a30-a59);
  a57=(a57*a58);
  a30=(a30-a57);
  a57=(a16*a66);
  a11=(a11-a57);
  a11=(a11-a36);
  a11=(a11-a37);
  a11=(a11-a39);
  a11=(a35*a11);
  a39=arg[1]? arg[1][0] : 0;
  a39=(a39*a28);
  a11=(a11-a39);
  a39=(a27*a11);
  a30=(a30+a39);
  a61=(a61*a30);
  a18=(a18+a61);
  a61=arg[2]? arg[2][44] : 0;
  a39=arg[2]? arg[2][40] : 0;
  a28=arg[2]? arg[2][17] : 0;
  a28=(a28*a16);
  a37=(a33*a46);
  a28=(a28+a37);
  a37=(a19*a28);
  a39=(a39-a37);
  a37=(a22*a46);
  a39=(a39-a37);
  a37=arg[2]? arg[2][18] : 0;
  a37=(a37*a19);
  a36=(a21*a26);
  a37=(a37+a36);
  a36=(a16*a37);
  a39=(a39+a36);
  a36=(a44*a26);
  a39=(a39+a36);
  a36=arg[2]? arg[2][4] : 0;
  a57=(a36*a16);
  a57=(a57*a19);
  a39=(a39+a57);
  a57=arg[2]? arg[2][30] : 0;
  a57=(a57*a12);
  a59=casadi_fabs(a12);
  a57=(a57*a59);
  a39=(a39+a57);
  a57=arg[2]? arg[2][5] : 0;
  a59=(a57*a16);
  a59=(a59*a19);
  a39=(a39-a59);
  a59=arg[2]? arg[2][10] : 0;
  a59=(a06*a59);
  a00=(a59/a47);
  a43=(a00*a40);
  a39=(a39+a43);
  a43=arg[2]? arg[2][11] : 0;
  a43=(a06*a43);
  a52=(a43*a17);
  a52=(a52*a04);
  a39=(a39+a52);
  a52=(a54*a58);
  a39=(a39+a52);
  a52=(a02*a60);
  a39=(a39+a52);
  a52=(a59*a03);
  a52=(a52*a17);
  a39=(a39-a52);
  a52=(a43/a47);
  a29=(a52*a62);
  a39=(a39-a29);
  a29=(a56*a58);
  a39=(a39-a29);
  a29=(a64*a60);
  a39=(a39-a29);
  a29=(a51*a58);
  a15=(a29*a03);
  a15=(a15*a17);
  a39=(a39+a15);
  a15=(a51*a60);
  a48=(a15*a17);
  a48=(a48*a04);
  a39=(a39-a48);
  a61=(a61*a39);
  a18=(a18+a61);
  a61=arg[2]? arg[2][45] : 0;
  a43=(a43*a07);
  a37=(a12*a37);
  a44=(a44*a35);
  a37=(a37+a44);
  a33=(a33*a49);
  a37=(a37+a33);
  a43=(a43-a37);
  a57=(a57*a12);
  a57=(a57*a19);
  a43=(a43+a57);
  a57=arg[2]? arg[2][16] : 0;
  a57=(a57*a12);
  a37=(a57*a19);
  a43=(a43+a37);
  a37=arg[2]? arg[2][28] : 0;
  a37=(a37*a16);
  a37=(a37*a34);
  a43=(a43+a37);
  a37=arg[2]? arg[2][33] : 0;
  a37=(a37*a35);
  a37=(a37*a46);
  a43=(a43+a37);
  a37=arg[2]? arg[2][26] : 0;
  a37=(a37*a46);
  a37=(a37*a45);
  a43=(a43+a37);
  a31=(a31*a35);
  a46=(a31*a46);
  a43=(a43+a46);
  a46=arg[2]? arg[2][3] : 0;
  a46=(a46*a12);
  a37=(a46*a19);
  a43=(a43-a37);
  a37=arg[2]? arg[2][9] : 0;
  a06=(a06*a37);
  a37=(a06*a03);
  a37=(a37*a17);
  a43=(a43+a37);
  a52=(a52*a41);
  a43=(a43+a52);
  a56=(a56*a50);
  a43=(a43+a56);
  a56=(a01*a60);
  a43=(a43+a56);
  a47=(a06/a47);
  a40=(a47*a40);
  a43=(a43-a40);
  a15=(a15*a07);
  a43=(a43-a15);
  a54=(a54*a50);
  a43=(a43-a54);
  a60=(a55*a60);
  a43=(a43-a60);
  a60=5.0000000000000000e-01;
  a60=(a60*a53);
  a60=(a60*a38);
  a60=(a60*a65);
  a60=(a60*a66);
  a60=(a60*a11);
  a43=(a43+a60);
  a51=(a51*a50);
  a03=(a51*a03);
  a03=(a03*a17);
  a43=(a43-a03);
  a61=(a61*a43);
  a18=(a18+a61);
  a61=arg[2]? arg[2][46] : 0;
  a28=(a12*a28);
  a21=(a21*a13);
  a28=(a28-a21);
  a22=(a22*a35);
  a28=(a28+a22);
  a46=(a46*a16);
  a28=(a28+a46);
  a46=arg[2]? arg[2][29] : 0;
  a46=(a46*a19);
  a46=(a46*a23);
  a28=(a28+a46);
  a46=arg[2]? arg[2][34] : 0;
  a46=(a46*a35);
  a46=(a46*a26);
  a28=(a28+a46);
  a46=arg[2]? arg[2][27] : 0;
  a46=(a46*a26);
  a46=(a46*a08);
  a28=(a28+a46);
  a59=(a59*a07);
  a28=(a28-a59);
  a36=(a36*a12);
  a36=(a36*a16);
  a28=(a28-a36);
  a57=(a57*a16);
  a28=(a28-a57);
  a31=(a31*a26);
  a28=(a28-a31);
  a47=(a47*a62);
  a28=(a28+a47);
  a29=(a29*a07);
  a28=(a28+a29);
  a64=(a64*a50);
  a28=(a28+a64);
  a55=(a55*a58);
  a28=(a28+a55);
  a06=(a06*a17);
  a06=(a06*a04);
  a28=(a28-a06);
  a00=(a00*a41);
  a28=(a28-a00);
  a02=(a02*a50);
  a28=(a28-a02);
  a01=(a01*a58);
  a28=(a28-a01);
  a51=(a51*a17);
  a51=(a51*a04);
  a28=(a28+a51);
  a27=(a27*a66);
  a27=(a27*a67);
  a28=(a28+a27);
  a61=(a61*a28);
  a18=(a18+a61);
  if (res[0]!=0) res[0][6]=a18;
  a18=arg[2]? arg[2][47] : 0;
  a18=(a18*a20);
  a61=arg[2]? arg[2][48] : 0;
  a61=(a61*a63);
  a18=(a18+a61);
  a61=arg[2]? arg[2][49] : 0;
  a61=(a61*a30);
  a18=(a18+a61);
  a61=arg[2]? arg[2][50] : 0;
  a61=(a61*a39);
  a18=(a18+a61);
  a61=arg[2]? arg[2][51] : 0;
  a61=(a61*a43);
  a18=(a18+a61);
  a61=arg[2]? arg[2][52] : 0;
  a61=(a61*a28);
  a18=(a18+a61);
  if (res[0]!=0) res[0][7]=a18;
  a18=arg[2]? arg[2][53] : 0;
  a18=(a18*a20);
  a61=arg[2]? arg[2][54] : 0;
  a61=(a61*a63);
  a18=(a18+a61);
  a61=arg[2]? arg[2][55] : 0;
  a61=(a61*a30);
  a18=(a18+a61);
  a61=arg[2]? arg[2][56] : 0;
  a61=(a61*a39);
  a18=(a18+a61);
  a61=arg[2]? arg[2][57] : 0;
  a61=(a61*a43);
  a18=(a18+a61);
  a61=arg[2]? arg[2][58] : 0;
  a61=(a61*a28);
  a18=(a18+a61);
  if (res[0]!=0) res[0][8]=a18;
  a18=arg[2]? arg[2][59] : 0;
  a18=(a18*a20);
  a61=arg[2]? arg[2][60] : 0;
  a61=(a61*a63);
  a18=(a18+a61);
  a61=arg[2]? arg[2][61] : 0;
  a61=(a61*a30);
  a18=(a18+a61);
  a61=arg[2]? arg[2][62] : 0;
  a61=(a61*a39);
  a18=(a18+a61);
  a61=arg[2]? arg[2][63] : 0;
  a61=(a61*a43);
  a18=(a18+a61);
  a61=arg[2]? arg[2][64] : 0;
  a61=(a61*a28);
  a18=(a18+a61);
  if (res[0]!=0) res[0][9]=a18;
  a18=arg[2]? arg[2][65] : 0;
  a18=(a18*a20);
  a61=arg[2]? arg[2][66] : 0;
  a61=(a61*a63);
  a18=(a18+a61);
  a61=arg[2]? arg[2][67] : 0;
  a61=(a61*a30);
  a18=(a18+a61);
  a61=arg[2]? arg[2][68] : 0;
  a61=(a61*a39);
  a18=(a18+a61);
  a61=arg[2]? arg[2][69] : 0;
  a61=(a61*a43);
  a18=(a18+a61);
  a61=arg[2]? arg[2][70] : 0;
  a61=(a61*a28);
  a18=(a18+a61);
  if (res[0]!=0) res[0][10]=a18;
  a18=arg[2]? arg[2][71] : 0;
  a18=(a18*a20);
  a20=arg[2]? arg[2][72] : 0;
  a20=(a20*a63);
  a18=(a18+a20);
  a20=arg[2]? arg[2][73] : 0;
  a20=(a20*a30);
  a18=(a18+a20);
  a20=arg[2]? arg[2][74] : 0;
  a20=(a20*a39);
  a18=(a18+a20);
  a20=arg[2]? arg[2][75] : 0;
  a20=(a20*a43);
  a18=(a18+a20);
  a20=arg[2]? arg[2][76] : 0;
  a20=(a20*a28);
  a18=(a18+a20);
  if (res[0]!=0) res[0][11]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_plant(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_plant_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_plant_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_plant_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_plant_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_plant_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_plant_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_plant_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_plant_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "delta";
    case 2: return "p";
    case 3: return "flow";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_plant_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_plant_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s4;
    case 3: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_plant_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_plant_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_plant_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_inner:(x[12],delta[2],ref[6],cs[5],gains[41],p[77])->(u[2],cs_dot[5],s,xi,A[2],B,delta_scale) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172, a173, a174, a175, a176, a177, a178, a179;
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  casadi_real a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203;
  casadi_real a204, a205, a206, a207, a208, a209, a210, a211, a212, a213, a214, a215;
  casadi_real a216, a217, a218, a219, a220, a221, a222, a223, a224, a225, a226, a227;
  casadi_real a228, a229, a230, a231, a232, a233, a234, a235, a236, a237, a238, a239;
  casadi_real a240, a241, a242, a243, a244, a245, a246, a247, a248, a249, a250, a251;
  casadi_real a252, a253, a254, a255, a256, a257, a258, a259, a260, a261, a262, a263;
  casadi_real a264, a265, a266, a267, a268, a269, a270, a271, a272, a273, a274, a275;
  casadi_real a276, a277, a278, a279, a280, a281, a282, a283, a284, a285;
  a000=arg[4]? arg[4][12] : 0;
  a001=5.0000000000000000e-01;
  a002=1.;
  a003=arg[4]? arg[4][0] : 0;
  a004=(a002-a003);
  a005=arg[5]? arg[5][37] : 0;
  a006=(a001*a005);
  a007=arg[5]? arg[5][67] : 0;
  a008=(a006*a007);
  a009=arg[5]? arg[5][36] : 0;
  a008=(a008*a009);
  a010=arg[5]? arg[5][0] : 0;
  a008=(a008*a010);
  a011=arg[0]? arg[0][6] : 0;
  a012=casadi_sq(a011);
  a008=(a008*a012);
  a013=-5.0000000000000000e-01;
  a014=(a013*a005);
  a015=arg[5]? arg[5][69] : 0;
  a016=(a014*a015);
  a016=(a016*a009);
  a016=(a016*a010);
  a017=arg[5]? arg[5][35] : 0;
  a016=(a016*a017);
  a016=(a016*a012);
  a008=(a008+a016);
  a008=(a004*a008);
  a016=(a014*a009);
  a018=(a016*a003);
  a018=(a018*a010);
  a018=(a018*a017);
  a018=(a018*a012);
  a019=arg[5]? arg[5][4] : 0;
  a020=arg[5]? arg[5][17] : 0;
  a021=(a019-a020);
  a018=(a018/a021);
  a018=(a008+a018);
  a022=arg[5]? arg[5][72] : 0;
  a023=(a006*a022);
  a023=(a023*a009);
  a023=(a023*a010);
  a023=(a023*a012);
  a024=arg[5]? arg[5][76] : 0;
  a025=(a006*a024);
  a025=(a025*a009);
  a025=(a025*a010);
  a025=(a025*a017);
  a025=(a025*a012);
  a023=(a023+a025);
  a023=(a004*a023);
  a025=(a006*a009);
  a026=(a025*a003);
  a026=(a026*a010);
  a026=(a026*a017);
  a026=(a026*a012);
  a027=arg[5]? arg[5][5] : 0;
  a028=arg[5]? arg[5][18] : 0;
  a029=(a027-a028);
  a026=(a026/a029);
  a023=(a023+a026);
  a026=(a018*a023);
  a030=arg[4]? arg[4][9] : 0;
  a031=casadi_sq(a030);
  a032=(a026*a031);
  a033=arg[5]? arg[5][66] : 0;
  a034=(a006*a033);
  a034=(a034*a009);
  a034=(a034*a010);
  a034=(a034*a012);
  a035=arg[5]? arg[5][70] : 0;
  a036=(a006*a035);
  a036=(a036*a009);
  a036=(a036*a010);
  a036=(a036*a017);
  a036=(a036*a012);
  a034=(a034+a036);
  a034=(a004*a034);
  a036=arg[5]? arg[5][73] : 0;
  a037=(a006*a036);
  a037=(a037*a009);
  a037=(a037*a010);
  a037=(a037*a012);
  a038=arg[5]? arg[5][75] : 0;
  a039=(a014*a038);
  a039=(a039*a009);
  a039=(a039*a010);
  a039=(a039*a017);
  a039=(a039*a012);
  a037=(a037+a039);
  a037=(a004*a037);
  a039=(a034*a037);
  a040=(a039*a031);
  a032=(a032-a040);
  a040=-2.;
  a041=(a040*a018);
  a042=arg[4]? arg[4][1] : 0;
  a043=(a041*a042);
  a044=arg[2]? arg[2][0] : 0;
  a045=(a043*a044);
  a046=arg[0]? arg[0][3] : 0;
  a047=cos(a046);
  a045=(a045*a047);
  a048=(a040*a037);
  a049=(a048*a042);
  a050=arg[0]? arg[0][4] : 0;
  a051=(a049*a050);
  a052=sin(a046);
  a053=(a051*a052);
  a045=(a045+a053);
  a053=(2.*a018);
  a054=(a053*a042);
  a055=(a054*a050);
  a055=(a055*a047);
  a045=(a045+a055);
  a055=(2.*a037);
  a056=(a055*a042);
  a057=(a056*a044);
  a058=(a057*a052);
  a045=(a045+a058);
  a058=arg[4]? arg[4][2] : 0;
  a059=(a041*a058);
  a060=arg[2]? arg[2][1] : 0;
  a061=(a059*a060);
  a062=cos(a050);
  a063=(a061/a062);
  a064=(a063*a052);
  a045=(a045+a064);
  a064=(a048*a058);
  a065=(a064*a060);
  a066=(a065/a062);
  a066=(a066*a047);
  a045=(a045+a066);
  a066=(a053*a058);
  a067=arg[0]? arg[0][5] : 0;
  a068=(a066*a067);
  a069=(a068/a062);
  a070=(a069*a052);
  a045=(a045+a070);
  a070=(a055*a058);
  a071=(a070*a067);
  a072=(a071/a062);
  a072=(a072*a047);
  a045=(a045+a072);
  a072=casadi_sq(a045);
  a073=arg[4]? arg[4][7] : 0;
  a074=(a073+a072);
  a075=(a040*a034);
  a076=(a075*a042);
  a077=(a076*a044);
  a077=(a077*a047);
  a078=(a040*a023);
  a079=(a078*a042);
  a080=(a079*a050);
  a081=(a080*a052);
  a077=(a077+a081);
  a081=(2.*a034);
  a082=(a081*a042);
  a083=(a082*a050);
  a083=(a083*a047);
  a077=(a077+a083);
  a083=(2.*a023);
  a084=(a083*a042);
  a085=(a084*a044);
  a086=(a085*a052);
  a077=(a077+a086);
  a086=(a075*a058);
  a087=(a086*a060);
  a088=(a087/a062);
  a089=(a088*a052);
  a077=(a077+a089);
  a089=(a078*a058);
  a090=(a089*a060);
  a091=(a090/a062);
  a091=(a091*a047);
  a077=(a077+a091);
  a091=(a081*a058);
  a092=(a091*a067);
  a093=(a092/a062);
  a094=(a093*a052);
  a077=(a077+a094);
  a094=(a083*a058);
  a095=(a094*a067);
  a096=(a095/a062);
  a096=(a096*a047);
  a077=(a077+a096);
  a096=casadi_sq(a077);
  a074=(a074+a096);
  a097=(a072/a074);
  a097=(a002-a097);
  a098=(a026*a097);
  a099=(a096/a074);
  a099=(a002-a099);
  a100=(a098*a099);
  a032=(a032+a100);
  a098=(a098*a030);
  a032=(a032+a098);
  a098=(a026*a099);
  a098=(a098*a030);
  a032=(a032+a098);
  a098=(a045*a077);
  a098=(a098/a074);
  a100=(a039*a098);
  a100=(a100*a098);
  a032=(a032+a100);
  a026=(a026*a098);
  a026=(a026*a098);
  a032=(a032-a026);
  a026=(a039*a097);
  a100=(a026*a099);
  a032=(a032-a100);
  a026=(a026*a030);
  a032=(a032-a026);
  a039=(a039*a099);
  a039=(a039*a030);
  a032=(a032-a039);
  a039=(a001/a032);
  a026=arg[4]? arg[4][13] : 0;
  a100=(a002-a026);
  a039=(a039*a100);
  a101=arg[5]? arg[5][65] : 0;
  a102=arg[5]? arg[5][38] : 0;
  a103=arg[5]? arg[5][12] : 0;
  a104=sin(a050);
  a105=(a103*a104);
  a106=(a102+a105);
  a107=arg[0]? arg[0][11] : 0;
  a108=arg[5]? arg[5][20] : 0;
  a109=(a108*a107);
  a110=arg[5]? arg[5][14] : 0;
  a111=arg[0]? arg[0][7] : 0;
  a110=(a110*a111);
  a109=(a109+a110);
  a112=(a107*a109);
  a113=(a106-a112);
  a114=arg[0]? arg[0][10] : 0;
  a115=arg[5]? arg[5][19] : 0;
  a116=(a115*a114);
  a117=arg[5]? arg[5][15] : 0;
  a118=arg[0]? arg[0][8] : 0;
  a117=(a117*a118);
  a116=(a116+a117);
  a119=(a114*a116);
  a113=(a113+a119);
  a120=arg[5]? arg[5][21] : 0;
  a120=(a120*a011);
  a121=casadi_fabs(a011);
  a120=(a120*a121);
  a113=(a113+a120);
  a121=arg[5]? arg[5][2] : 0;
  a122=(a121*a107);
  a123=(a122*a111);
  a113=(a113+a123);
  a124=arg[5]? arg[5][6] : 0;
  a125=(a121*a124);
  a126=casadi_sq(a114);
  a127=(a125*a126);
  a127=(a113+a127);
  a128=casadi_sq(a107);
  a129=(a125*a128);
  a127=(a127+a129);
  a129=arg[5]? arg[5][1] : 0;
  a129=(a129*a121);
  a130=(a129*a104);
  a127=(a127-a130);
  a131=(a121*a114);
  a132=(a131*a118);
  a127=(a127-a132);
  a133=arg[0]? arg[0][9] : 0;
  a134=(a121*a133);
  a135=(a134*a114);
  a136=arg[5]? arg[5][7] : 0;
  a137=(a135*a136);
  a127=(a127-a137);
  a138=(a134*a107);
  a139=arg[5]? arg[5][8] : 0;
  a140=(a138*a139);
  a127=(a127-a140);
  a140=(a101*a127);
  a141=arg[5]? arg[5][13] : 0;
  a142=(a141*a107);
  a142=(a142*a011);
  a143=(a133*a116);
  a142=(a142-a143);
  a143=arg[5]? arg[5][24] : 0;
  a144=(a143*a107);
  a145=casadi_fabs(a107);
  a144=(a144*a145);
  a142=(a142+a144);
  a144=arg[5]? arg[5][31] : 0;
  a144=(a144*a011);
  a144=(a144*a111);
  a142=(a142+a144);
  a146=arg[5]? arg[5][22] : 0;
  a146=(a146*a111);
  a147=casadi_fabs(a111);
  a146=(a146*a147);
  a142=(a142+a146);
  a148=(a134*a118);
  a149=(a142+a148);
  a150=(a121*a136);
  a151=casadi_sq(a133);
  a152=(a150*a151);
  a149=(a149+a152);
  a153=(a150*a128);
  a149=(a149+a153);
  a153=(a103*a062);
  a153=(a153*a052);
  a149=(a149-a153);
  a154=(a122*a011);
  a149=(a149-a154);
  a155=(a129*a062);
  a155=(a155*a052);
  a149=(a149+a155);
  a156=(a135*a124);
  a149=(a149-a156);
  a156=(a131*a107);
  a157=(a156*a139);
  a149=(a149-a157);
  a016=(a016*a010);
  a157=(a016*a011);
  a158=(a107*a017);
  a158=(a111+a158);
  a159=(a157*a158);
  a159=(a149+a159);
  a160=(a033*a159);
  a140=(a140+a160);
  a160=(a133*a109);
  a161=arg[5]? arg[5][25] : 0;
  a162=(a161*a114);
  a163=casadi_fabs(a114);
  a162=(a162*a163);
  a160=(a160+a162);
  a162=arg[5]? arg[5][32] : 0;
  a162=(a162*a011);
  a162=(a162*a118);
  a160=(a160+a162);
  a164=arg[5]? arg[5][23] : 0;
  a164=(a164*a118);
  a165=casadi_fabs(a118);
  a164=(a164*a165);
  a160=(a160+a164);
  a166=(a131*a011);
  a167=(a160+a166);
  a168=(a121*a139);
  a151=(a168*a151);
  a167=(a167+a151);
  a169=(a168*a126);
  a167=(a167+a169);
  a169=(a103*a047);
  a169=(a169*a062);
  a167=(a167-a169);
  a170=(a141*a114);
  a170=(a170*a011);
  a167=(a167-a170);
  a171=(a134*a111);
  a167=(a167-a171);
  a172=(a129*a047);
  a172=(a172*a062);
  a167=(a167+a172);
  a138=(a138*a124);
  a167=(a167-a138);
  a156=(a156*a136);
  a167=(a167-a156);
  a156=(a114*a017);
  a156=(a118-a156);
  a138=(a157*a156);
  a138=(a167+a138);
  a173=(a007*a138);
  a140=(a140+a173);
  a173=arg[5]? arg[5][68] : 0;
  a174=arg[5]? arg[5][40] : 0;
  a175=(a020*a114);
  a176=(a115*a118);
  a175=(a175+a176);
  a177=(a107*a175);
  a177=(a174-a177);
  a178=(a118*a109);
  a177=(a177-a178);
  a178=(a028*a107);
  a179=(a108*a111);
  a178=(a178+a179);
  a180=(a114*a178);
  a177=(a177+a180);
  a180=(a111*a116);
  a177=(a177+a180);
  a180=(a019*a114);
  a180=(a180*a107);
  a177=(a177+a180);
  a180=arg[5]? arg[5][30] : 0;
  a180=(a180*a133);
  a181=casadi_fabs(a133);
  a180=(a180*a181);
  a177=(a177+a180);
  a181=(a027*a114);
  a181=(a181*a107);
  a177=(a177-a181);
  a181=arg[5]? arg[5][11] : 0;
  a181=(a103*a181);
  a182=(a181*a062);
  a182=(a182*a052);
  a183=(a177+a182);
  a184=(a166*a136);
  a183=(a183+a184);
  a184=(a154*a139);
  a183=(a183+a184);
  a184=arg[5]? arg[5][10] : 0;
  a184=(a103*a184);
  a185=(a184*a047);
  a185=(a185*a062);
  a183=(a183-a185);
  a186=(a171*a136);
  a183=(a183-a186);
  a187=(a148*a139);
  a183=(a183-a187);
  a188=(a129*a136);
  a189=(a188*a047);
  a189=(a189*a062);
  a183=(a183+a189);
  a190=(a129*a139);
  a191=(a190*a062);
  a191=(a191*a052);
  a183=(a183-a191);
  a192=(a173*a183);
  a140=(a140+a192);
  a192=(a181*a104);
  a178=(a133*a178);
  a116=(a011*a116);
  a178=(a178+a116);
  a116=(a192-a178);
  a193=(a027*a133);
  a194=(a193*a107);
  a116=(a116+a194);
  a195=arg[5]? arg[5][16] : 0;
  a196=(a195*a133);
  a197=(a196*a107);
  a116=(a116+a197);
  a198=arg[5]? arg[5][28] : 0;
  a199=(a198*a114);
  a199=(a199*a163);
  a116=(a116+a199);
  a163=arg[5]? arg[5][33] : 0;
  a163=(a163*a011);
  a163=(a163*a118);
  a116=(a116+a163);
  a200=arg[5]? arg[5][26] : 0;
  a200=(a200*a118);
  a200=(a200*a165);
  a116=(a116+a200);
  a165=(a141*a011);
  a201=(a165*a118);
  a116=(a116+a201);
  a202=arg[5]? arg[5][3] : 0;
  a203=(a202*a133);
  a204=(a203*a107);
  a116=(a116-a204);
  a205=arg[5]? arg[5][9] : 0;
  a205=(a103*a205);
  a206=(a205*a047);
  a206=(a206*a062);
  a116=(a116+a206);
  a207=(a171*a124);
  a116=(a116+a207);
  a208=(a123*a139);
  a116=(a116+a208);
  a190=(a190*a104);
  a116=(a116-a190);
  a166=(a166*a124);
  a116=(a116-a166);
  a166=(a132*a139);
  a116=(a116-a166);
  a166=(a129*a124);
  a208=(a166*a047);
  a208=(a208*a062);
  a209=(a116-a208);
  a025=(a025*a010);
  a210=(a025*a011);
  a210=(a210*a017);
  a211=(a210*a156);
  a209=(a209+a211);
  a211=(a015*a209);
  a140=(a140+a211);
  a175=(a133*a175);
  a109=(a011*a109);
  a175=(a175+a109);
  a109=(a203*a114);
  a109=(a175+a109);
  a211=arg[5]? arg[5][29] : 0;
  a212=(a211*a107);
  a212=(a212*a145);
  a109=(a109+a212);
  a145=arg[5]? arg[5][34] : 0;
  a145=(a145*a011);
  a145=(a145*a111);
  a109=(a109+a145);
  a213=arg[5]? arg[5][27] : 0;
  a213=(a213*a111);
  a213=(a213*a147);
  a109=(a109+a213);
  a147=(a184*a104);
  a109=(a109-a147);
  a214=(a019*a133);
  a215=(a214*a114);
  a109=(a109-a215);
  a216=(a196*a114);
  a109=(a109-a216);
  a216=(a165*a111);
  a109=(a109-a216);
  a188=(a188*a104);
  a109=(a109+a188);
  a217=(a148*a124);
  a109=(a109+a217);
  a218=(a132*a136);
  a109=(a109+a218);
  a218=(a205*a062);
  a218=(a218*a052);
  a109=(a109-a218);
  a154=(a154*a124);
  a109=(a109-a154);
  a154=(a123*a136);
  a109=(a109-a154);
  a166=(a166*a062);
  a166=(a166*a052);
  a109=(a109+a166);
  a154=(a157*a017);
  a219=(a154*a158);
  a219=(a109+a219);
  a220=(a035*a219);
  a140=(a140+a220);
  a220=arg[3]? arg[3][1] : 0;
  a108=(a108*a220);
  a108=(a108+a110);
  a110=(a220*a108);
  a106=(a106-a110);
  a221=arg[3]? arg[3][0] : 0;
  a115=(a115*a221);
  a115=(a115+a117);
  a117=(a221*a115);
  a106=(a106+a117);
  a106=(a106+a120);
  a222=(a121*a220);
  a223=(a222*a111);
  a106=(a106+a223);
  a224=casadi_sq(a221);
  a225=(a125*a224);
  a106=(a106+a225);
  a225=casadi_sq(a220);
  a226=(a125*a225);
  a106=(a106+a226);
  a106=(a106-a130);
  a226=(a121*a221);
  a227=(a226*a118);
  a106=(a106-a227);
  a228=(a134*a221);
  a229=(a228*a136);
  a106=(a106-a229);
  a229=(a134*a220);
  a230=(a229*a139);
  a106=(a106-a230);
  a230=(a101*a106);
  a231=(a141*a220);
  a231=(a231*a011);
  a232=(a133*a115);
  a231=(a231-a232);
  a143=(a143*a220);
  a232=casadi_fabs(a220);
  a143=(a143*a232);
  a231=(a231+a143);
  a231=(a231+a144);
  a231=(a231+a146);
  a148=(a231+a148);
  a148=(a148+a152);
  a146=(a150*a225);
  a148=(a148+a146);
  a148=(a148-a153);
  a153=(a222*a011);
  a148=(a148-a153);
  a148=(a148+a155);
  a228=(a228*a124);
  a148=(a148-a228);
  a228=(a226*a220);
  a155=(a228*a139);
  a148=(a148-a155);
  a155=(a220*a017);
  a155=(a111+a155);
  a146=(a157*a155);
  a148=(a148+a146);
  a146=(a033*a148);
  a230=(a230+a146);
  a146=(a133*a108);
  a161=(a161*a221);
  a144=casadi_fabs(a221);
  a161=(a161*a144);
  a146=(a146+a161);
  a146=(a146+a162);
  a146=(a146+a164);
  a164=(a226*a011);
  a162=(a146+a164);
  a162=(a162+a151);
  a161=(a168*a224);
  a162=(a162+a161);
  a162=(a162-a169);
  a141=(a141*a221);
  a141=(a141*a011);
  a162=(a162-a141);
  a162=(a162-a171);
  a162=(a162+a172);
  a229=(a229*a124);
  a162=(a162-a229);
  a228=(a228*a136);
  a162=(a162-a228);
  a228=(a221*a017);
  a228=(a118-a228);
  a157=(a157*a228);
  a162=(a162+a157);
  a157=(a007*a162);
  a230=(a230+a157);
  a020=(a020*a221);
  a020=(a020+a176);
  a176=(a220*a020);
  a174=(a174-a176);
  a176=(a118*a108);
  a174=(a174-a176);
  a028=(a028*a220);
  a028=(a028+a179);
  a179=(a221*a028);
  a174=(a174+a179);
  a179=(a111*a115);
  a174=(a174+a179);
  a179=(a019*a221);
  a179=(a179*a220);
  a174=(a174+a179);
  a174=(a174+a180);
  a180=(a027*a221);
  a180=(a180*a220);
  a174=(a174-a180);
  a182=(a174+a182);
  a180=(a164*a136);
  a182=(a182+a180);
  a180=(a153*a139);
  a182=(a182+a180);
  a182=(a182-a185);
  a182=(a182-a186);
  a182=(a182-a187);
  a182=(a182+a189);
  a182=(a182-a191);
  a191=(a173*a182);
  a230=(a230+a191);
  a028=(a133*a028);
  a115=(a011*a115);
  a028=(a028+a115);
  a192=(a192-a028);
  a193=(a193*a220);
  a192=(a192+a193);
  a193=(a196*a220);
  a192=(a192+a193);
  a198=(a198*a221);
  a198=(a198*a144);
  a192=(a192+a198);
  a192=(a192+a163);
  a192=(a192+a200);
  a192=(a192+a201);
  a144=(a203*a220);
  a192=(a192-a144);
  a192=(a192+a206);
  a192=(a192+a207);
  a207=(a223*a139);
  a192=(a192+a207);
  a192=(a192-a190);
  a164=(a164*a124);
  a192=(a192-a164);
  a164=(a227*a139);
  a192=(a192-a164);
  a192=(a192-a208);
  a210=(a210*a228);
  a192=(a192+a210);
  a210=(a015*a192);
  a230=(a230+a210);
  a020=(a133*a020);
  a108=(a011*a108);
  a020=(a020+a108);
  a108=(a203*a221);
  a108=(a020+a108);
  a211=(a211*a220);
  a211=(a211*a232);
  a108=(a108+a211);
  a108=(a108+a145);
  a108=(a108+a213);
  a108=(a108-a147);
  a214=(a214*a221);
  a108=(a108-a214);
  a214=(a196*a221);
  a108=(a108-a214);
  a108=(a108-a216);
  a108=(a108+a188);
  a108=(a108+a217);
  a217=(a227*a136);
  a108=(a108+a217);
  a108=(a108-a218);
  a153=(a153*a124);
  a108=(a108-a153);
  a153=(a223*a136);
  a108=(a108-a153);
  a108=(a108+a166);
  a154=(a154*a155);
  a108=(a108+a154);
  a154=(a035*a108);
  a230=(a230+a154);
  a154=(a140-a230);
  a166=arg[4]? arg[4][8] : 0;
  a153=(-a166);
  a218=arg[3]? arg[3][2] : 0;
  a217=(a218+a072);
  a217=(a217+a096);
  a188=(a045/a217);
  a216=(a040*a042);
  a214=arg[2]? arg[2][2] : 0;
  a147=casadi_sq(a214);
  a147=(a216*a147);
  a232=arg[4]? arg[4][3] : 0;
  a210=(a042*a214);
  a164=(a040*a050);
  a190=(2.*a044);
  a164=(a164+a190);
  a210=(a210*a164);
  a164=(a040*a044);
  a190=(2.*a050);
  a164=(a164+a190);
  a164=(a042*a164);
  a190=(a114*a047);
  a207=(a107*a052);
  a190=(a190-a207);
  a207=(a164*a190);
  a207=(a210+a207);
  a206=arg[2]? arg[2][3] : 0;
  a144=(a058*a206);
  a193=(a040*a067);
  a115=(2.*a060);
  a193=(a193+a115);
  a144=(a144*a193);
  a207=(a207+a144);
  a193=(a040*a060);
  a115=(2.*a067);
  a193=(a193+a115);
  a193=(a058*a193);
  a115=(a114/a062);
  a115=(a115*a052);
  a191=(a107/a062);
  a191=(a191*a047);
  a115=(a115+a191);
  a191=(a193*a115);
  a207=(a207+a191);
  a191=(a232*a207);
  a189=arg[4]? arg[4][4] : 0;
  a187=(a050-a044);
  a187=casadi_sq(a187);
  a187=(a042*a187);
  a186=(a067-a060);
  a186=casadi_sq(a186);
  a186=(a058*a186);
  a187=(a187+a186);
  a186=(a189*a187);
  a191=(a191+a186);
  a191=(a147-a191);
  a185=(a040*a058);
  a180=casadi_sq(a206);
  a180=(a185*a180);
  a191=(a191+a180);
  a179=(a216*a044);
  a176=arg[2]? arg[2][4] : 0;
  a157=(a179*a176);
  a229=(a191+a157);
  a172=(a216*a126);
  a171=casadi_sq(a047);
  a172=(a172*a171);
  a229=(a229+a172);
  a172=(a216*a128);
  a169=casadi_sq(a052);
  a172=(a172*a169);
  a229=(a229+a172);
  a172=(a185*a060);
  a161=arg[2]? arg[2][5] : 0;
  a143=(a172*a161);
  a229=(a229+a143);
  a233=(2.*a042);
  a234=(a233*a050);
  a235=(a234*a176);
  a229=(a229+a235);
  a236=(2.*a058);
  a237=(a236*a067);
  a238=(a237*a161);
  a229=(a229+a238);
  a239=-4.;
  a240=(a239*a042);
  a241=(a240*a107);
  a241=(a241*a214);
  a241=(a241*a052);
  a229=(a229+a241);
  a242=(a040*a140);
  a243=(a242*a042);
  a243=(a243*a050);
  a243=(a243*a047);
  a229=(a229+a243);
  a243=arg[5]? arg[5][71] : 0;
  a244=(a243*a127);
  a159=(a022*a159);
  a244=(a244+a159);
  a138=(a036*a138);
  a244=(a244+a138);
  a138=arg[5]? arg[5][74] : 0;
  a159=(a138*a183);
  a244=(a244+a159);
  a209=(a038*a209);
  a244=(a244+a209);
  a219=(a024*a219);
  a244=(a244+a219);
  a219=(a040*a244);
  a209=(a219*a042);
  a209=(a209*a044);
  a209=(a209*a052);
  a229=(a229+a209);
  a209=(a185*a126);
  a159=casadi_sq(a062);
  a209=(a209/a159);
  a209=(a209*a169);
  a229=(a229+a209);
  a209=(a185*a128);
  a209=(a209*a171);
  a209=(a209/a159);
  a229=(a229+a209);
  a140=(2.*a140);
  a209=(a140*a042);
  a209=(a209*a044);
  a209=(a209*a047);
  a229=(a229+a209);
  a209=(2.*a244);
  a245=(a209*a042);
  a245=(a245*a050);
  a245=(a245*a052);
  a229=(a229+a245);
  a245=4.;
  a246=(a245*a042);
  a247=(a246*a114);
  a248=(a247*a214);
  a248=(a248*a047);
  a229=(a229+a248);
  a242=(a242*a058);
  a242=(a242*a067);
  a242=(a242/a062);
  a242=(a242*a052);
  a229=(a229+a242);
  a219=(a219*a058);
  a219=(a219*a067);
  a219=(a219/a062);
  a219=(a219*a047);
  a229=(a229+a219);
  a219=(a216*a133);
  a242=(a219*a114);
  a242=(a242*a044);
  a242=(a242*a052);
  a229=(a229+a242);
  a242=(a219*a107);
  a242=(a242*a044);
  a242=(a242*a047);
  a229=(a229+a242);
  a242=(a179*a126);
  a242=(a242*a169);
  a249=tan(a050);
  a242=(a242*a249);
  a229=(a229+a242);
  a242=(a179*a128);
  a242=(a242*a171);
  a242=(a242*a249);
  a229=(a229+a242);
  a140=(a140*a058);
  a140=(a140*a060);
  a140=(a140/a062);
  a140=(a140*a052);
  a229=(a229+a140);
  a209=(a209*a058);
  a209=(a209*a060);
  a209=(a209/a062);
  a209=(a209*a047);
  a229=(a229+a209);
  a209=(a233*a133);
  a140=(a209*a114);
  a140=(a140*a050);
  a140=(a140*a052);
  a229=(a229+a140);
  a140=(a209*a107);
  a140=(a140*a050);
  a140=(a140*a047);
  a229=(a229+a140);
  a140=(a234*a126);
  a140=(a140*a169);
  a140=(a140*a249);
  a229=(a229+a140);
  a140=(a234*a128);
  a140=(a140*a171);
  a140=(a140*a249);
  a229=(a229+a140);
  a140=(a247*a107);
  a242=(a140*a047);
  a242=(a242*a052);
  a229=(a229+a242);
  a242=(a245*a058);
  a242=(a242*a206);
  a250=(a242*a114);
  a250=(a250/a062);
  a250=(a250*a052);
  a229=(a229+a250);
  a251=(a242*a107);
  a251=(a251/a062);
  a251=(a251*a047);
  a229=(a229+a251);
  a251=(a239*a058);
  a252=(a251*a114);
  a252=(a252*a107);
  a252=(a252/a159);
  a252=(a252*a047);
  a252=(a252*a052);
  a229=(a229+a252);
  a253=(a185*a133);
  a254=(a253*a067);
  a255=(a254*a114);
  a255=(a255/a062);
  a255=(a255*a047);
  a229=(a229+a255);
  a253=(a253*a060);
  a255=(a253*a107);
  a255=(a255/a062);
  a255=(a255*a052);
  a229=(a229+a255);
  a255=(a236*a133);
  a256=(a255*a067);
  a257=(a256*a107);
  a257=(a257/a062);
  a257=(a257*a052);
  a229=(a229+a257);
  a255=(a255*a060);
  a257=(a255*a114);
  a257=(a257/a062);
  a257=(a257*a047);
  a229=(a229+a257);
  a257=(a240*a114);
  a257=(a257*a107);
  a257=(a257*a044);
  a257=(a257*a047);
  a257=(a257*a052);
  a257=(a257*a249);
  a229=(a229+a257);
  a257=(a185*a067);
  a258=(a257*a114);
  a258=(a258*a107);
  a258=(a258*a171);
  a259=(a258/a062);
  a259=(a259*a249);
  a229=(a229+a259);
  a258=(a258/a159);
  a258=(a258*a104);
  a229=(a229+a258);
  a258=(a257*a126);
  a259=(a258/a062);
  a259=(a259*a047);
  a259=(a259*a052);
  a259=(a259*a249);
  a229=(a229+a259);
  a258=(a258/a159);
  a258=(a258*a047);
  a258=(a258*a052);
  a258=(a258*a104);
  a229=(a229+a258);
  a258=(a172*a114);
  a258=(a258*a107);
  a259=(a258/a062);
  a259=(a259*a169);
  a259=(a259*a249);
  a229=(a229+a259);
  a258=(a258/a159);
  a258=(a258*a169);
  a258=(a258*a104);
  a229=(a229+a258);
  a258=(a172*a128);
  a259=(a258/a062);
  a259=(a259*a047);
  a259=(a259*a052);
  a259=(a259*a249);
  a229=(a229+a259);
  a258=(a258/a159);
  a258=(a258*a047);
  a258=(a258*a052);
  a258=(a258*a104);
  a229=(a229+a258);
  a258=(a237*a114);
  a258=(a258*a107);
  a259=(a258/a062);
  a259=(a259*a169);
  a259=(a259*a249);
  a229=(a229+a259);
  a258=(a258/a159);
  a258=(a258*a169);
  a258=(a258*a104);
  a229=(a229+a258);
  a258=(a237*a128);
  a259=(a258/a062);
  a259=(a259*a047);
  a259=(a259*a052);
  a259=(a259*a249);
  a229=(a229+a259);
  a258=(a258/a159);
  a258=(a258*a047);
  a258=(a258*a052);
  a258=(a258*a104);
  a229=(a229+a258);
  a258=(a236*a060);
  a259=(a258*a114);
  a259=(a259*a107);
  a259=(a259*a171);
  a260=(a259/a062);
  a260=(a260*a249);
  a229=(a229+a260);
  a259=(a259/a159);
  a259=(a259*a104);
  a229=(a229+a259);
  a259=(a258*a126);
  a260=(a259/a062);
  a260=(a260*a047);
  a260=(a260*a052);
  a260=(a260*a249);
  a229=(a229+a260);
  a259=(a259/a159);
  a259=(a259*a047);
  a259=(a259*a052);
  a259=(a259*a104);
  a229=(a229+a259);
  a140=(a140*a050);
  a140=(a140*a047);
  a140=(a140*a052);
  a140=(a140*a249);
  a229=(a229+a140);
  a140=(a188*a229);
  a259=casadi_fmax(a153,a140);
  a259=casadi_fmin(a166,a259);
  a260=(a018*a259);
  a154=(a154+a260);
  a217=(a077/a217);
  a229=(a217*a229);
  a260=casadi_fmax(a153,a229);
  a260=casadi_fmin(a166,a260);
  a261=(a034*a260);
  a154=(a154+a261);
  a261=(a221*a047);
  a262=(a220*a052);
  a261=(a261-a262);
  a164=(a164*a261);
  a210=(a210+a164);
  a210=(a210+a144);
  a144=(a221/a062);
  a144=(a144*a052);
  a164=(a220/a062);
  a164=(a164*a047);
  a144=(a144+a164);
  a193=(a193*a144);
  a210=(a210+a193);
  a210=(a232*a210);
  a210=(a210+a186);
  a147=(a147-a210);
  a147=(a147+a180);
  a147=(a147+a157);
  a157=(a216*a224);
  a157=(a157*a171);
  a147=(a147+a157);
  a157=(a216*a225);
  a157=(a157*a169);
  a147=(a147+a157);
  a147=(a147+a143);
  a147=(a147+a235);
  a147=(a147+a238);
  a143=(a240*a220);
  a143=(a143*a214);
  a143=(a143*a052);
  a147=(a147+a143);
  a143=(a040*a230);
  a157=(a143*a042);
  a157=(a157*a050);
  a157=(a157*a047);
  a147=(a147+a157);
  a106=(a243*a106);
  a148=(a022*a148);
  a106=(a106+a148);
  a162=(a036*a162);
  a106=(a106+a162);
  a182=(a138*a182);
  a106=(a106+a182);
  a192=(a038*a192);
  a106=(a106+a192);
  a108=(a024*a108);
  a106=(a106+a108);
  a108=(a040*a106);
  a192=(a108*a042);
  a192=(a192*a044);
  a192=(a192*a052);
  a147=(a147+a192);
  a192=(a185*a224);
  a192=(a192/a159);
  a192=(a192*a169);
  a147=(a147+a192);
  a192=(a185*a225);
  a192=(a192*a171);
  a192=(a192/a159);
  a147=(a147+a192);
  a230=(2.*a230);
  a192=(a230*a042);
  a192=(a192*a044);
  a192=(a192*a047);
  a147=(a147+a192);
  a192=(2.*a106);
  a182=(a192*a042);
  a182=(a182*a050);
  a182=(a182*a052);
  a147=(a147+a182);
  a246=(a246*a221);
  a182=(a246*a214);
  a182=(a182*a047);
  a147=(a147+a182);
  a143=(a143*a058);
  a143=(a143*a067);
  a143=(a143/a062);
  a143=(a143*a052);
  a147=(a147+a143);
  a108=(a108*a058);
  a108=(a108*a067);
  a108=(a108/a062);
  a108=(a108*a047);
  a147=(a147+a108);
  a108=(a219*a221);
  a108=(a108*a044);
  a108=(a108*a052);
  a147=(a147+a108);
  a219=(a219*a220);
  a219=(a219*a044);
  a219=(a219*a047);
  a147=(a147+a219);
  a219=(a179*a224);
  a219=(a219*a169);
  a219=(a219*a249);
  a147=(a147+a219);
  a219=(a179*a225);
  a219=(a219*a171);
  a219=(a219*a249);
  a147=(a147+a219);
  a230=(a230*a058);
  a230=(a230*a060);
  a230=(a230/a062);
  a230=(a230*a052);
  a147=(a147+a230);
  a192=(a192*a058);
  a192=(a192*a060);
  a192=(a192/a062);
  a192=(a192*a047);
  a147=(a147+a192);
  a192=(a209*a221);
  a192=(a192*a050);
  a192=(a192*a052);
  a147=(a147+a192);
  a209=(a209*a220);
  a209=(a209*a050);
  a209=(a209*a047);
  a147=(a147+a209);
  a209=(a234*a224);
  a209=(a209*a169);
  a209=(a209*a249);
  a147=(a147+a209);
  a209=(a234*a225);
  a209=(a209*a171);
  a209=(a209*a249);
  a147=(a147+a209);
  a246=(a246*a220);
  a209=(a246*a047);
  a209=(a209*a052);
  a147=(a147+a209);
  a209=(a242*a221);
  a209=(a209/a062);
  a209=(a209*a052);
  a147=(a147+a209);
  a209=(a242*a220);
  a209=(a209/a062);
  a209=(a209*a047);
  a147=(a147+a209);
  a251=(a251*a221);
  a251=(a251*a220);
  a251=(a251/a159);
  a251=(a251*a047);
  a251=(a251*a052);
  a147=(a147+a251);
  a254=(a254*a221);
  a254=(a254/a062);
  a254=(a254*a047);
  a147=(a147+a254);
  a253=(a253*a220);
  a253=(a253/a062);
  a253=(a253*a052);
  a147=(a147+a253);
  a256=(a256*a220);
  a256=(a256/a062);
  a256=(a256*a052);
  a147=(a147+a256);
  a255=(a255*a221);
  a255=(a255/a062);
  a255=(a255*a047);
  a147=(a147+a255);
  a255=(a240*a221);
  a255=(a255*a220);
  a255=(a255*a044);
  a255=(a255*a047);
  a255=(a255*a052);
  a255=(a255*a249);
  a147=(a147+a255);
  a255=(a257*a221);
  a255=(a255*a220);
  a255=(a255*a171);
  a256=(a255/a062);
  a256=(a256*a249);
  a147=(a147+a256);
  a255=(a255/a159);
  a255=(a255*a104);
  a147=(a147+a255);
  a257=(a257*a224);
  a255=(a257/a062);
  a255=(a255*a047);
  a255=(a255*a052);
  a255=(a255*a249);
  a147=(a147+a255);
  a257=(a257/a159);
  a257=(a257*a047);
  a257=(a257*a052);
  a257=(a257*a104);
  a147=(a147+a257);
  a257=(a172*a221);
  a257=(a257*a220);
  a255=(a257/a062);
  a255=(a255*a169);
  a255=(a255*a249);
  a147=(a147+a255);
  a257=(a257/a159);
  a257=(a257*a169);
  a257=(a257*a104);
  a147=(a147+a257);
  a257=(a172*a225);
  a255=(a257/a062);
  a255=(a255*a047);
  a255=(a255*a052);
  a255=(a255*a249);
  a147=(a147+a255);
  a257=(a257/a159);
  a257=(a257*a047);
  a257=(a257*a052);
  a257=(a257*a104);
  a147=(a147+a257);
  a257=(a237*a221);
  a257=(a257*a220);
  a255=(a257/a062);
  a255=(a255*a169);
  a255=(a255*a249);
  a147=(a147+a255);
  a257=(a257/a159);
  a257=(a257*a169);
  a257=(a257*a104);
  a147=(a147+a257);
  a257=(a237*a225);
  a255=(a257/a062);
  a255=(a255*a047);
  a255=(a255*a052);
  a255=(a255*a249);
  a147=(a147+a255);
  a257=(a257/a159);
  a257=(a257*a047);
  a257=(a257*a052);
  a257=(a257*a104);
  a147=(a147+a257);
  a257=(a258*a221);
  a257=(a257*a220);
  a257=(a257*a171);
  a255=(a257/a062);
  a255=(a255*a249);
  a147=(a147+a255);
  a257=(a257/a159);
  a257=(a257*a104);
  a147=(a147+a257);
  a258=(a258*a224);
  a257=(a258/a062);
  a257=(a257*a047);
  a257=(a257*a052);
  a257=(a257*a249);
  a147=(a147+a257);
  a258=(a258/a159);
  a258=(a258*a047);
  a258=(a258*a052);
  a258=(a258*a104);
  a147=(a147+a258);
  a246=(a246*a050);
  a246=(a246*a047);
  a246=(a246*a052);
  a246=(a246*a249);
  a147=(a147+a246);
  a246=(a188*a147);
  a246=casadi_fmax(a153,a246);
  a246=casadi_fmin(a166,a246);
  a258=(a018*a246);
  a154=(a154-a258);
  a147=(a217*a147);
  a147=casadi_fmax(a153,a147);
  a147=casadi_fmin(a166,a147);
  a258=(a034*a147);
  a154=(a154-a258);
  a078=(a078*a154);
  a258=(a078*a031);
  a244=(a244-a106);
  a259=(a037*a259);
  a244=(a244+a259);
  a260=(a023*a260);
  a244=(a244+a260);
  a246=(a037*a246);
  a244=(a244-a246);
  a147=(a023*a147);
  a244=(a244-a147);
  a081=(a081*a244);
  a147=(a081*a031);
  a258=(a258+a147);
  a147=(a034*a097);
  a246=(a005*a007);
  a246=(a246*a009);
  a246=(a246*a010);
  a246=(a246*a011);
  a260=(a005*a015);
  a260=(a260*a009);
  a260=(a260*a010);
  a260=(a260*a011);
  a260=(a260*a017);
  a246=(a246-a260);
  a246=(a004*a246);
  a260=arg[5]? arg[5][41] : 0;
  a127=(a260*a127);
  a259=arg[5]? arg[5][42] : 0;
  a106=(a011*a158);
  a257=arg[1]? arg[1][1] : 0;
  a257=(a257*a012);
  a106=(a106-a257);
  a257=(a016*a106);
  a149=(a149+a257);
  a149=(a259*a149);
  a127=(a127+a149);
  a149=arg[5]? arg[5][43] : 0;
  a257=(a011*a156);
  a255=arg[1]? arg[1][0] : 0;
  a255=(a255*a012);
  a257=(a257-a255);
  a255=(a016*a257);
  a167=(a167+a255);
  a167=(a149*a167);
  a127=(a127+a167);
  a167=arg[5]? arg[5][44] : 0;
  a183=(a167*a183);
  a127=(a127+a183);
  a183=arg[5]? arg[5][45] : 0;
  a025=(a025*a017);
  a025=(a025*a257);
  a116=(a116+a025);
  a116=(a116-a208);
  a116=(a183*a116);
  a127=(a127+a116);
  a116=arg[5]? arg[5][46] : 0;
  a016=(a016*a017);
  a016=(a016*a106);
  a109=(a109+a016);
  a109=(a116*a109);
  a127=(a127+a109);
  a109=(a246*a127);
  a016=(a005*a009);
  a016=(a016*a003);
  a016=(a016*a010);
  a016=(a016*a011);
  a016=(a016*a017);
  a208=(a016/a021);
  a025=(a208*a127);
  a109=(a109-a025);
  a179=(a179*a047);
  a025=(a234*a047);
  a179=(a179+a025);
  a172=(a172/a062);
  a025=(a172*a052);
  a179=(a179+a025);
  a025=(a237/a062);
  a255=(a025*a052);
  a179=(a179+a255);
  a109=(a109*a179);
  a255=(a005*a036);
  a255=(a255*a009);
  a255=(a255*a010);
  a255=(a255*a011);
  a256=(a005*a038);
  a256=(a256*a009);
  a256=(a256*a010);
  a256=(a256*a011);
  a256=(a256*a017);
  a255=(a255-a256);
  a255=(a004*a255);
  a256=(a255*a127);
  a253=(a216*a050);
  a253=(a253*a052);
  a254=(a233*a044);
  a254=(a254*a052);
  a253=(a253+a254);
  a172=(a172*a047);
  a253=(a253+a172);
  a025=(a025*a047);
  a253=(a253+a025);
  a256=(a256*a253);
  a109=(a109+a256);
  a059=(a059/a062);
  a059=(a059*a052);
  a256=(a064/a062);
  a256=(a256*a047);
  a059=(a059+a256);
  a059=(a206*a059);
  a109=(a109+a059);
  a059=(a043*a047);
  a056=(a056*a052);
  a059=(a059+a056);
  a059=(a214*a059);
  a109=(a109+a059);
  a049=(a049*a052);
  a059=(a054*a047);
  a049=(a049+a059);
  a061=(a061/a159);
  a061=(a061*a052);
  a061=(a061*a104);
  a049=(a049+a061);
  a065=(a065/a159);
  a065=(a065*a047);
  a065=(a065*a104);
  a049=(a049+a065);
  a068=(a068/a159);
  a068=(a068*a052);
  a068=(a068*a104);
  a049=(a049+a068);
  a071=(a071/a159);
  a071=(a071*a047);
  a071=(a071*a104);
  a049=(a049+a071);
  a049=(a190*a049);
  a109=(a109+a049);
  a066=(a066/a062);
  a066=(a066*a052);
  a049=(a070/a062);
  a049=(a049*a047);
  a066=(a066+a049);
  a066=(a115*a066);
  a109=(a109+a066);
  a066=(a114*a052);
  a066=(a066*a249);
  a066=(a133+a066);
  a049=(a107*a047);
  a049=(a049*a249);
  a066=(a066+a049);
  a043=(a043*a050);
  a043=(a043*a052);
  a051=(a051*a047);
  a043=(a043+a051);
  a054=(a054*a044);
  a054=(a054*a052);
  a043=(a043+a054);
  a057=(a057*a047);
  a043=(a043+a057);
  a063=(a063*a047);
  a043=(a043+a063);
  a064=(a064*a067);
  a064=(a064/a062);
  a064=(a064*a052);
  a043=(a043+a064);
  a069=(a069*a047);
  a043=(a043+a069);
  a070=(a070*a060);
  a070=(a070/a062);
  a070=(a070*a052);
  a043=(a043+a070);
  a043=(a066*a043);
  a109=(a109+a043);
  a043=(2.*a077);
  a070=(a043*a072);
  a069=casadi_sq(a074);
  a070=(a070/a069);
  a064=(a077/a074);
  a070=(a070-a064);
  a070=(a109*a070);
  a064=(a005*a033);
  a064=(a064*a009);
  a064=(a064*a010);
  a064=(a064*a011);
  a063=(a005*a035);
  a063=(a063*a009);
  a063=(a063*a010);
  a063=(a063*a011);
  a063=(a063*a017);
  a064=(a064+a063);
  a064=(a004*a064);
  a063=(a064*a127);
  a063=(a063*a179);
  a179=(a005*a022);
  a179=(a179*a009);
  a179=(a179*a010);
  a179=(a179*a011);
  a057=(a005*a024);
  a057=(a057*a009);
  a057=(a057*a010);
  a057=(a057*a011);
  a057=(a057*a017);
  a179=(a179+a057);
  a179=(a004*a179);
  a057=(a179*a127);
  a054=(a016/a029);
  a054=(a054*a127);
  a057=(a057+a054);
  a057=(a057*a253);
  a063=(a063+a057);
  a086=(a086/a062);
  a086=(a086*a052);
  a057=(a089/a062);
  a057=(a057*a047);
  a086=(a086+a057);
  a086=(a206*a086);
  a063=(a063+a086);
  a086=(a076*a047);
  a084=(a084*a052);
  a086=(a086+a084);
  a086=(a214*a086);
  a063=(a063+a086);
  a079=(a079*a052);
  a086=(a082*a047);
  a079=(a079+a086);
  a087=(a087/a159);
  a087=(a087*a052);
  a087=(a087*a104);
  a079=(a079+a087);
  a090=(a090/a159);
  a090=(a090*a047);
  a090=(a090*a104);
  a079=(a079+a090);
  a092=(a092/a159);
  a092=(a092*a052);
  a092=(a092*a104);
  a079=(a079+a092);
  a095=(a095/a159);
  a095=(a095*a047);
  a095=(a095*a104);
  a079=(a079+a095);
  a190=(a190*a079);
  a063=(a063+a190);
  a091=(a091/a062);
  a091=(a091*a052);
  a190=(a094/a062);
  a190=(a190*a047);
  a091=(a091+a190);
  a115=(a115*a091);
  a063=(a063+a115);
  a076=(a076*a050);
  a076=(a076*a052);
  a080=(a080*a047);
  a076=(a076+a080);
  a082=(a082*a044);
  a082=(a082*a052);
  a076=(a076+a082);
  a085=(a085*a047);
  a076=(a076+a085);
  a088=(a088*a047);
  a076=(a076+a088);
  a089=(a089*a067);
  a089=(a089/a062);
  a089=(a089*a052);
  a076=(a076+a089);
  a093=(a093*a047);
  a076=(a076+a093);
  a094=(a094*a060);
  a094=(a094/a062);
  a094=(a094*a052);
  a076=(a076+a094);
  a066=(a066*a076);
  a063=(a063+a066);
  a066=(2.*a045);
  a076=(a066*a096);
  a076=(a076/a069);
  a094=(a045/a074);
  a076=(a076-a094);
  a076=(a063*a076);
  a070=(a070+a076);
  a076=(a147*a070);
  a094=(a076*a114);
  a258=(a258+a094);
  a094=(a040*a077);
  a094=(a094/a074);
  a077=(a096*a077);
  a077=(2.*a077);
  a077=(a077/a069);
  a094=(a094+a077);
  a094=(a063*a094);
  a066=(a066*a109);
  a066=(a066*a096);
  a066=(a066/a069);
  a094=(a094+a066);
  a066=(a147*a094);
  a096=(a066*a107);
  a258=(a258+a096);
  a096=arg[4]? arg[4][11] : 0;
  a147=(a147*a096);
  a077=(a147*a107);
  a258=(a258+a077);
  a077=(a034*a098);
  a093=(a040*a045);
  a093=(a093/a074);
  a045=(a072*a045);
  a045=(2.*a045);
  a045=(a045/a069);
  a093=(a093+a045);
  a109=(a109*a093);
  a043=(a043*a063);
  a043=(a043*a072);
  a043=(a043/a069);
  a109=(a109+a043);
  a043=(a077*a109);
  a069=(a043*a221);
  a258=(a258-a069);
  a069=(a077*a070);
  a072=(a069*a220);
  a258=(a258-a072);
  a072=arg[4]? arg[4][10] : 0;
  a077=(a077*a072);
  a063=(a077*a221);
  a258=(a258-a063);
  a063=(a034*a070);
  a063=(a063*a030);
  a093=(a063*a114);
  a258=(a258+a093);
  a093=(a034*a094);
  a093=(a093*a030);
  a045=(a093*a107);
  a258=(a258+a045);
  a034=(a034*a096);
  a034=(a034*a030);
  a045=(a034*a107);
  a258=(a258+a045);
  a045=(a023*a098);
  a074=(a045*a070);
  a089=(a074*a114);
  a258=(a258-a089);
  a089=(a045*a094);
  a088=(a089*a107);
  a258=(a258-a088);
  a045=(a045*a096);
  a088=(a045*a107);
  a258=(a258-a088);
  a088=(a023*a099);
  a085=(a088*a109);
  a082=(a085*a221);
  a258=(a258+a082);
  a082=(a088*a070);
  a080=(a082*a220);
  a258=(a258+a080);
  a088=(a088*a072);
  a080=(a088*a221);
  a258=(a258+a080);
  a080=(a023*a109);
  a080=(a080*a030);
  a115=(a080*a221);
  a258=(a258+a115);
  a115=(a023*a070);
  a115=(a115*a030);
  a091=(a115*a220);
  a258=(a258+a091);
  a023=(a023*a072);
  a023=(a023*a030);
  a091=(a023*a221);
  a258=(a258+a091);
  a076=(a076*a221);
  a258=(a258-a076);
  a066=(a066*a220);
  a258=(a258-a066);
  a147=(a147*a220);
  a258=(a258-a147);
  a043=(a043*a114);
  a258=(a258+a043);
  a069=(a069*a107);
  a258=(a258+a069);
  a077=(a077*a114);
  a258=(a258+a077);
  a063=(a063*a221);
  a258=(a258-a063);
  a093=(a093*a220);
  a258=(a258-a093);
  a034=(a034*a220);
  a258=(a258-a034);
  a074=(a074*a221);
  a258=(a258+a074);
  a089=(a089*a220);
  a258=(a258+a089);
  a045=(a045*a220);
  a258=(a258+a045);
  a085=(a085*a114);
  a258=(a258-a085);
  a082=(a082*a107);
  a258=(a258-a082);
  a088=(a088*a114);
  a258=(a258-a088);
  a080=(a080*a114);
  a258=(a258-a080);
  a115=(a115*a107);
  a258=(a258-a115);
  a023=(a023*a114);
  a258=(a258-a023);
  a075=(a075*a244);
  a075=(a075*a098);
  a075=(a075*a098);
  a258=(a258+a075);
  a075=(a078*a097);
  a023=(a075*a099);
  a258=(a258+a023);
  a075=(a075*a030);
  a258=(a258+a075);
  a078=(a078*a099);
  a078=(a078*a030);
  a258=(a258+a078);
  a078=(a081*a097);
  a075=(a078*a099);
  a258=(a258+a075);
  a078=(a078*a030);
  a258=(a258+a078);
  a081=(a081*a099);
  a081=(a081*a030);
  a258=(a258+a081);
  a083=(a083*a154);
  a083=(a083*a098);
  a083=(a083*a098);
  a258=(a258+a083);
  a083=(a039*a258);
  a081=(a001*a097);
  a081=(a081*a026);
  a081=(a081/a032);
  a081=(a081*a258);
  a083=(a083+a081);
  a081=(a001*a098);
  a081=(a081*a026);
  a081=(a081/a032);
  a041=(a041*a244);
  a078=(a041*a031);
  a055=(a055*a154);
  a075=(a055*a031);
  a078=(a078+a075);
  a075=(a018*a097);
  a023=(a075*a070);
  a115=(a023*a221);
  a078=(a078+a115);
  a115=(a075*a094);
  a080=(a115*a220);
  a078=(a078+a080);
  a075=(a075*a096);
  a080=(a075*a220);
  a078=(a078+a080);
  a080=(a018*a098);
  a088=(a080*a109);
  a082=(a088*a114);
  a078=(a078-a082);
  a082=(a080*a070);
  a085=(a082*a107);
  a078=(a078-a085);
  a080=(a080*a072);
  a085=(a080*a114);
  a078=(a078-a085);
  a085=(a018*a070);
  a085=(a085*a030);
  a045=(a085*a221);
  a078=(a078+a045);
  a045=(a018*a094);
  a045=(a045*a030);
  a089=(a045*a220);
  a078=(a078+a089);
  a018=(a018*a096);
  a018=(a018*a030);
  a089=(a018*a220);
  a078=(a078+a089);
  a089=(a037*a098);
  a074=(a089*a070);
  a034=(a074*a221);
  a078=(a078-a034);
  a094=(a089*a094);
  a034=(a094*a220);
  a078=(a078-a034);
  a089=(a089*a096);
  a034=(a089*a220);
  a078=(a078-a034);
  a034=(a037*a099);
  a093=(a034*a109);
  a063=(a093*a114);
  a078=(a078+a063);
  a063=(a034*a070);
  a077=(a063*a107);
  a078=(a078+a077);
  a034=(a034*a072);
  a077=(a034*a114);
  a078=(a078+a077);
  a109=(a037*a109);
  a109=(a109*a030);
  a077=(a109*a114);
  a078=(a078+a077);
  a070=(a037*a070);
  a070=(a070*a030);
  a077=(a070*a107);
  a078=(a078+a077);
  a037=(a037*a072);
  a037=(a037*a030);
  a077=(a037*a114);
  a078=(a078+a077);
  a023=(a023*a114);
  a078=(a078-a023);
  a115=(a115*a107);
  a078=(a078-a115);
  a075=(a075*a107);
  a078=(a078-a075);
  a088=(a088*a221);
  a078=(a078+a088);
  a082=(a082*a220);
  a078=(a078+a082);
  a080=(a080*a221);
  a078=(a078+a080);
  a085=(a085*a114);
  a078=(a078-a085);
  a045=(a045*a107);
  a078=(a078-a045);
  a018=(a018*a107);
  a078=(a078-a018);
  a074=(a074*a114);
  a078=(a078+a074);
  a094=(a094*a107);
  a078=(a078+a094);
  a089=(a089*a107);
  a078=(a078+a089);
  a093=(a093*a221);
  a078=(a078-a093);
  a063=(a063*a220);
  a078=(a078-a063);
  a034=(a034*a221);
  a078=(a078-a034);
  a109=(a109*a221);
  a078=(a078-a109);
  a070=(a070*a220);
  a078=(a078-a070);
  a037=(a037*a221);
  a078=(a078-a037);
  a037=(a041*a097);
  a070=(a037*a099);
  a078=(a078+a070);
  a037=(a037*a030);
  a078=(a078+a037);
  a041=(a041*a099);
  a041=(a041*a030);
  a078=(a078+a041);
  a048=(a048*a154);
  a048=(a048*a098);
  a048=(a048*a098);
  a078=(a078+a048);
  a053=(a053*a244);
  a053=(a053*a098);
  a053=(a053*a098);
  a078=(a078+a053);
  a097=(a055*a097);
  a053=(a097*a099);
  a078=(a078+a053);
  a097=(a097*a030);
  a078=(a078+a097);
  a055=(a055*a099);
  a055=(a055*a030);
  a078=(a078+a055);
  a055=(a081*a078);
  a083=(a083-a055);
  a083=(a000*a083);
  a083=(a083+a140);
  a140=arg[4]? arg[4][19] : 0;
  a188=(a188*a140);
  a055=arg[4]? arg[4][14] : 0;
  a097=arg[3]? arg[3][3] : 0;
  a053=casadi_sq(a083);
  a039=(a039*a078);
  a081=(a081*a258);
  a039=(a039-a081);
  a099=(a001*a099);
  a099=(a099*a026);
  a099=(a099/a032);
  a099=(a099*a078);
  a039=(a039+a099);
  a039=(a000*a039);
  a039=(a039+a229);
  a229=casadi_sq(a039);
  a053=(a053+a229);
  a053=sqrt(a053);
  a053=(a097*a053);
  a055=(a055+a053);
  a188=(a188*a055);
  a053=0.;
  a229=arg[4]? arg[4][18] : 0;
  a053=(a053<a229);
  a099=(a232*a187);
  a207=(a207+a099);
  a099=arg[3]? arg[3][4] : 0;
  a099=(a189*a099);
  a207=(a207+a099);
  a078=casadi_fabs(a207);
  a229=(a229+a078);
  a229=(a207/a229);
  a229=(a053?a229:0);
  a053=(!a053);
  a078=casadi_sign(a207);
  a053=(a053?a078:0);
  a229=(a229+a053);
  a188=(a188*a229);
  a083=(a083-a188);
  if (res[0]!=0) res[0][0]=a083;
  a217=(a217*a140);
  a217=(a217*a055);
  a217=(a217*a229);
  a039=(a039-a217);
  if (res[0]!=0) res[0][1]=a039;
  a102=(a102+a105);
  a110=(a102-a110);
  a110=(a110+a117);
  a110=(a110+a120);
  a110=(a110+a223);
  a117=(a121*a124);
  a105=(a117*a224);
  a110=(a110+a105);
  a105=(a117*a225);
  a110=(a110+a105);
  a110=(a110-a130);
  a110=(a110-a227);
  a121=(a121*a133);
  a105=(a121*a221);
  a039=(a105*a136);
  a110=(a110-a039);
  a039=(a121*a220);
  a217=(a039*a139);
  a110=(a110-a217);
  a217=(a101*a110);
  a229=(a121*a118);
  a231=(a231+a229);
  a231=(a231+a152);
  a055=(a150*a225);
  a231=(a231+a055);
  a055=cos(a050);
  a083=(a103*a055);
  a188=sin(a046);
  a083=(a083*a188);
  a231=(a231-a083);
  a222=(a222*a011);
  a231=(a231-a222);
  a053=(a129*a055);
  a053=(a053*a188);
  a231=(a231+a053);
  a105=(a105*a124);
  a231=(a231-a105);
  a105=(a226*a220);
  a078=(a105*a139);
  a231=(a231-a078);
  a078=(a013*a005);
  a032=(a078*a009);
  a081=(a032*a010);
  a258=(a081*a011);
  a098=(a258*a155);
  a231=(a231+a098);
  a098=(a033*a231);
  a217=(a217+a098);
  a226=(a226*a011);
  a146=(a146+a226);
  a146=(a146+a151);
  a098=(a168*a224);
  a146=(a146+a098);
  a046=cos(a046);
  a098=(a103*a046);
  a098=(a098*a055);
  a146=(a146-a098);
  a146=(a146-a141);
  a141=(a121*a111);
  a146=(a146-a141);
  a244=(a129*a046);
  a244=(a244*a055);
  a146=(a146+a244);
  a039=(a039*a124);
  a146=(a146-a039);
  a105=(a105*a136);
  a146=(a146-a105);
  a105=(a258*a228);
  a146=(a146+a105);
  a105=(a007*a146);
  a217=(a217+a105);
  a105=(a181*a055);
  a105=(a105*a188);
  a174=(a174+a105);
  a039=(a226*a136);
  a174=(a174+a039);
  a039=(a222*a139);
  a174=(a174+a039);
  a039=(a184*a046);
  a039=(a039*a055);
  a174=(a174-a039);
  a048=(a141*a136);
  a174=(a174-a048);
  a154=(a229*a139);
  a174=(a174-a154);
  a041=(a129*a136);
  a037=(a041*a046);
  a037=(a037*a055);
  a174=(a174+a037);
  a070=(a129*a139);
  a109=(a070*a055);
  a109=(a109*a188);
  a174=(a174-a109);
  a034=(a173*a174);
  a217=(a217+a034);
  a034=(a181*a104);
  a028=(a034-a028);
  a027=(a027*a133);
  a063=(a027*a220);
  a028=(a028+a063);
  a195=(a195*a133);
  a063=(a195*a220);
  a028=(a028+a063);
  a028=(a028+a198);
  a028=(a028+a163);
  a028=(a028+a200);
  a028=(a028+a201);
  a202=(a202*a133);
  a198=(a202*a220);
  a028=(a028-a198);
  a198=(a205*a046);
  a198=(a198*a055);
  a028=(a028+a198);
  a063=(a141*a124);
  a028=(a028+a063);
  a093=(a223*a139);
  a028=(a028+a093);
  a070=(a070*a104);
  a028=(a028-a070);
  a226=(a226*a124);
  a028=(a028-a226);
  a226=(a227*a139);
  a028=(a028-a226);
  a226=(a129*a124);
  a093=(a226*a046);
  a093=(a093*a055);
  a028=(a028-a093);
  a089=(a001*a005);
  a094=(a089*a009);
  a074=(a094*a010);
  a018=(a074*a011);
  a018=(a018*a017);
  a228=(a018*a228);
  a028=(a028+a228);
  a228=(a015*a028);
  a217=(a217+a228);
  a228=(a202*a221);
  a020=(a020+a228);
  a020=(a020+a211);
  a020=(a020+a145);
  a020=(a020+a213);
  a211=(a184*a104);
  a020=(a020-a211);
  a019=(a019*a133);
  a228=(a019*a221);
  a020=(a020-a228);
  a228=(a195*a221);
  a020=(a020-a228);
  a228=(a165*a111);
  a020=(a020-a228);
  a041=(a041*a104);
  a020=(a020+a041);
  a045=(a229*a124);
  a020=(a020+a045);
  a227=(a227*a136);
  a020=(a020+a227);
  a227=(a205*a055);
  a227=(a227*a188);
  a020=(a020-a227);
  a222=(a222*a124);
  a020=(a020-a222);
  a223=(a223*a136);
  a020=(a020-a223);
  a226=(a226*a055);
  a226=(a226*a188);
  a020=(a020+a226);
  a223=(a258*a017);
  a155=(a223*a155);
  a020=(a020+a155);
  a155=(a035*a020);
  a217=(a217+a155);
  a155=(a089*a007);
  a155=(a155*a009);
  a155=(a155*a010);
  a155=(a155*a012);
  a222=(a078*a015);
  a222=(a222*a009);
  a222=(a222*a010);
  a222=(a222*a017);
  a222=(a222*a012);
  a155=(a155+a222);
  a155=(a004*a155);
  a032=(a032*a003);
  a032=(a032*a010);
  a032=(a032*a017);
  a032=(a032*a012);
  a032=(a032/a021);
  a155=(a155+a032);
  a032=(a040*a155);
  a222=(a032*a042);
  a085=(a222*a044);
  a085=(a085*a046);
  a080=(a089*a036);
  a080=(a080*a009);
  a080=(a080*a010);
  a080=(a080*a012);
  a078=(a078*a038);
  a078=(a078*a009);
  a078=(a078*a010);
  a078=(a078*a017);
  a078=(a078*a012);
  a080=(a080+a078);
  a080=(a004*a080);
  a078=(a040*a080);
  a082=(a078*a042);
  a088=(a082*a050);
  a075=(a088*a188);
  a085=(a085+a075);
  a075=(2.*a155);
  a115=(a075*a042);
  a023=(a115*a050);
  a023=(a023*a046);
  a085=(a085+a023);
  a023=(2.*a080);
  a077=(a023*a042);
  a069=(a077*a044);
  a043=(a069*a188);
  a085=(a085+a043);
  a043=(a032*a058);
  a147=(a043*a060);
  a066=(a147/a055);
  a076=(a066*a188);
  a085=(a085+a076);
  a076=(a078*a058);
  a091=(a076*a060);
  a190=(a091/a055);
  a190=(a190*a046);
  a085=(a085+a190);
  a190=(a075*a058);
  a079=(a190*a067);
  a095=(a079/a055);
  a092=(a095*a188);
  a085=(a085+a092);
  a092=(a023*a058);
  a090=(a092*a067);
  a087=(a090/a055);
  a087=(a087*a046);
  a085=(a085+a087);
  a087=casadi_sq(a085);
  a086=(a218+a087);
  a084=(a089*a033);
  a084=(a084*a009);
  a084=(a084*a010);
  a084=(a084*a012);
  a057=(a089*a035);
  a057=(a057*a009);
  a057=(a057*a010);
  a057=(a057*a017);
  a057=(a057*a012);
  a084=(a084+a057);
  a084=(a004*a084);
  a057=(a040*a084);
  a253=(a057*a042);
  a054=(a253*a044);
  a054=(a054*a046);
  a127=(a089*a022);
  a127=(a127*a009);
  a127=(a127*a010);
  a127=(a127*a012);
  a089=(a089*a024);
  a089=(a089*a009);
  a089=(a089*a010);
  a089=(a089*a017);
  a089=(a089*a012);
  a127=(a127+a089);
  a127=(a004*a127);
  a094=(a094*a003);
  a094=(a094*a010);
  a094=(a094*a017);
  a094=(a094*a012);
  a094=(a094/a029);
  a127=(a127+a094);
  a094=(a040*a127);
  a089=(a094*a042);
  a051=(a089*a050);
  a049=(a051*a188);
  a054=(a054+a049);
  a049=(2.*a084);
  a071=(a049*a042);
  a068=(a071*a050);
  a068=(a068*a046);
  a054=(a054+a068);
  a068=(2.*a127);
  a065=(a068*a042);
  a061=(a065*a044);
  a059=(a061*a188);
  a054=(a054+a059);
  a059=(a057*a058);
  a056=(a059*a060);
  a256=(a056/a055);
  a025=(a256*a188);
  a054=(a054+a025);
  a025=(a094*a058);
  a172=(a025*a060);
  a254=(a172/a055);
  a254=(a254*a046);
  a054=(a054+a254);
  a254=(a049*a058);
  a251=(a254*a067);
  a209=(a251/a055);
  a192=(a209*a188);
  a054=(a054+a192);
  a192=(a068*a058);
  a230=(a192*a067);
  a219=(a230/a055);
  a219=(a219*a046);
  a054=(a054+a219);
  a219=casadi_sq(a054);
  a086=(a086+a219);
  a108=(a085/a086);
  a143=(a040*a042);
  a182=casadi_sq(a214);
  a182=(a143*a182);
  a162=(a042*a214);
  a148=(a040*a050);
  a157=(2.*a044);
  a148=(a148+a157);
  a162=(a162*a148);
  a148=(a040*a044);
  a157=(2.*a050);
  a148=(a148+a157);
  a148=(a042*a148);
  a157=(a221*a046);
  a180=(a220*a188);
  a157=(a157-a180);
  a157=(a148*a157);
  a157=(a162+a157);
  a180=(a058*a206);
  a210=(a040*a067);
  a186=(2.*a060);
  a210=(a210+a186);
  a180=(a180*a210);
  a157=(a157+a180);
  a210=(a040*a060);
  a186=(2.*a067);
  a210=(a210+a186);
  a210=(a058*a210);
  a186=(a221/a055);
  a186=(a186*a188);
  a193=(a220/a055);
  a193=(a193*a046);
  a186=(a186+a193);
  a186=(a210*a186);
  a157=(a157+a186);
  a157=(a232*a157);
  a186=(a050-a044);
  a186=casadi_sq(a186);
  a193=(a042*a186);
  a144=(a067-a060);
  a144=casadi_sq(a144);
  a164=(a058*a144);
  a193=(a193+a164);
  a189=(a189*a193);
  a157=(a157+a189);
  a157=(a182-a157);
  a164=(a040*a058);
  a261=casadi_sq(a206);
  a261=(a164*a261);
  a157=(a157+a261);
  a262=(a143*a044);
  a263=(a262*a176);
  a157=(a157+a263);
  a264=(a143*a224);
  a265=casadi_sq(a046);
  a264=(a264*a265);
  a157=(a157+a264);
  a264=(a143*a225);
  a266=casadi_sq(a188);
  a264=(a264*a266);
  a157=(a157+a264);
  a264=(a164*a060);
  a267=(a264*a161);
  a157=(a157+a267);
  a268=(2.*a042);
  a269=(a268*a050);
  a270=(a269*a176);
  a157=(a157+a270);
  a271=(2.*a058);
  a272=(a271*a067);
  a273=(a272*a161);
  a157=(a157+a273);
  a274=(a239*a042);
  a275=(a274*a220);
  a275=(a275*a214);
  a275=(a275*a188);
  a157=(a157+a275);
  a275=(a040*a217);
  a276=(a275*a042);
  a276=(a276*a050);
  a276=(a276*a046);
  a157=(a157+a276);
  a110=(a243*a110);
  a231=(a022*a231);
  a110=(a110+a231);
  a146=(a036*a146);
  a110=(a110+a146);
  a174=(a138*a174);
  a110=(a110+a174);
  a028=(a038*a028);
  a110=(a110+a028);
  a020=(a024*a020);
  a110=(a110+a020);
  a020=(a040*a110);
  a028=(a020*a042);
  a028=(a028*a044);
  a028=(a028*a188);
  a157=(a157+a028);
  a028=(a164*a224);
  a174=casadi_sq(a055);
  a028=(a028/a174);
  a028=(a028*a266);
  a157=(a157+a028);
  a028=(a164*a225);
  a028=(a028*a265);
  a028=(a028/a174);
  a157=(a157+a028);
  a028=(2.*a217);
  a146=(a028*a042);
  a146=(a146*a044);
  a146=(a146*a046);
  a157=(a157+a146);
  a146=(2.*a110);
  a231=(a146*a042);
  a231=(a231*a050);
  a231=(a231*a188);
  a157=(a157+a231);
  a231=(a245*a042);
  a276=(a231*a221);
  a277=(a276*a214);
  a277=(a277*a046);
  a157=(a157+a277);
  a275=(a275*a058);
  a275=(a275*a067);
  a275=(a275/a055);
  a275=(a275*a188);
  a157=(a157+a275);
  a020=(a020*a058);
  a020=(a020*a067);
  a020=(a020/a055);
  a020=(a020*a046);
  a157=(a157+a020);
  a020=(a143*a133);
  a275=(a020*a221);
  a275=(a275*a044);
  a275=(a275*a188);
  a157=(a157+a275);
  a275=(a020*a220);
  a275=(a275*a044);
  a275=(a275*a046);
  a157=(a157+a275);
  a275=(a262*a224);
  a275=(a275*a266);
  a277=tan(a050);
  a275=(a275*a277);
  a157=(a157+a275);
  a275=(a262*a225);
  a275=(a275*a265);
  a275=(a275*a277);
  a157=(a157+a275);
  a028=(a028*a058);
  a028=(a028*a060);
  a028=(a028/a055);
  a028=(a028*a188);
  a157=(a157+a028);
  a146=(a146*a058);
  a146=(a146*a060);
  a146=(a146/a055);
  a146=(a146*a046);
  a157=(a157+a146);
  a146=(a268*a133);
  a028=(a146*a221);
  a028=(a028*a050);
  a028=(a028*a188);
  a157=(a157+a028);
  a028=(a146*a220);
  a028=(a028*a050);
  a028=(a028*a046);
  a157=(a157+a028);
  a028=(a269*a224);
  a028=(a028*a266);
  a028=(a028*a277);
  a157=(a157+a028);
  a028=(a269*a225);
  a028=(a028*a265);
  a028=(a028*a277);
  a157=(a157+a028);
  a276=(a276*a220);
  a028=(a276*a046);
  a028=(a028*a188);
  a157=(a157+a028);
  a245=(a245*a058);
  a245=(a245*a206);
  a028=(a245*a221);
  a028=(a028/a055);
  a028=(a028*a188);
  a157=(a157+a028);
  a028=(a245*a220);
  a028=(a028/a055);
  a028=(a028*a046);
  a157=(a157+a028);
  a239=(a239*a058);
  a028=(a239*a221);
  a028=(a028*a220);
  a028=(a028/a174);
  a028=(a028*a046);
  a028=(a028*a188);
  a157=(a157+a028);
  a028=(a164*a133);
  a275=(a028*a067);
  a278=(a275*a221);
  a278=(a278/a055);
  a278=(a278*a046);
  a157=(a157+a278);
  a028=(a028*a060);
  a278=(a028*a220);
  a278=(a278/a055);
  a278=(a278*a188);
  a157=(a157+a278);
  a278=(a271*a133);
  a279=(a278*a067);
  a280=(a279*a220);
  a280=(a280/a055);
  a280=(a280*a188);
  a157=(a157+a280);
  a278=(a278*a060);
  a280=(a278*a221);
  a280=(a280/a055);
  a280=(a280*a046);
  a157=(a157+a280);
  a280=(a274*a221);
  a280=(a280*a220);
  a280=(a280*a044);
  a280=(a280*a046);
  a280=(a280*a188);
  a280=(a280*a277);
  a157=(a157+a280);
  a280=(a164*a067);
  a281=(a280*a221);
  a281=(a281*a220);
  a281=(a281*a265);
  a282=(a281/a055);
  a282=(a282*a277);
  a157=(a157+a282);
  a281=(a281/a174);
  a281=(a281*a104);
  a157=(a157+a281);
  a281=(a280*a224);
  a282=(a281/a055);
  a282=(a282*a046);
  a282=(a282*a188);
  a282=(a282*a277);
  a157=(a157+a282);
  a281=(a281/a174);
  a281=(a281*a046);
  a281=(a281*a188);
  a281=(a281*a104);
  a157=(a157+a281);
  a281=(a264*a221);
  a281=(a281*a220);
  a282=(a281/a055);
  a282=(a282*a266);
  a282=(a282*a277);
  a157=(a157+a282);
  a281=(a281/a174);
  a281=(a281*a266);
  a281=(a281*a104);
  a157=(a157+a281);
  a281=(a264*a225);
  a282=(a281/a055);
  a282=(a282*a046);
  a282=(a282*a188);
  a282=(a282*a277);
  a157=(a157+a282);
  a281=(a281/a174);
  a281=(a281*a046);
  a281=(a281*a188);
  a281=(a281*a104);
  a157=(a157+a281);
  a281=(a272*a221);
  a281=(a281*a220);
  a282=(a281/a055);
  a282=(a282*a266);
  a282=(a282*a277);
  a157=(a157+a282);
  a281=(a281/a174);
  a281=(a281*a266);
  a281=(a281*a104);
  a157=(a157+a281);
  a225=(a272*a225);
  a281=(a225/a055);
  a281=(a281*a046);
  a281=(a281*a188);
  a281=(a281*a277);
  a157=(a157+a281);
  a225=(a225/a174);
  a225=(a225*a046);
  a225=(a225*a188);
  a225=(a225*a104);
  a157=(a157+a225);
  a271=(a271*a060);
  a225=(a271*a221);
  a225=(a225*a220);
  a225=(a225*a265);
  a281=(a225/a055);
  a281=(a281*a277);
  a157=(a157+a281);
  a225=(a225/a174);
  a225=(a225*a104);
  a157=(a157+a225);
  a224=(a271*a224);
  a225=(a224/a055);
  a225=(a225*a046);
  a225=(a225*a188);
  a225=(a225*a277);
  a157=(a157+a225);
  a224=(a224/a174);
  a224=(a224*a046);
  a224=(a224*a188);
  a224=(a224*a104);
  a157=(a157+a224);
  a276=(a276*a050);
  a276=(a276*a046);
  a276=(a276*a188);
  a276=(a276*a277);
  a157=(a157+a276);
  a276=(a108*a157);
  a276=casadi_fmax(a153,a276);
  a276=casadi_fmin(a166,a276);
  a224=(a155*a276);
  a225=(a217+a224);
  a086=(a054/a086);
  a157=(a086*a157);
  a157=casadi_fmax(a153,a157);
  a157=casadi_fmin(a166,a157);
  a281=(a084*a157);
  a225=(a225+a281);
  if (res[1]!=0) res[1][0]=a225;
  a276=(a080*a276);
  a225=(a110+a276);
  a157=(a127*a157);
  a225=(a225+a157);
  if (res[1]!=0) res[1][1]=a225;
  a225=arg[4]? arg[4][5] : 0;
  a282=arg[4]? arg[4][6] : 0;
  a282=(a282+a186);
  a282=(a282+a144);
  a225=(a225/a282);
  a225=(a225-a218);
  if (res[1]!=0) res[1][2]=a225;
  a225=arg[4]? arg[4][17] : 0;
  a282=arg[4]? arg[4][16] : 0;
  a225=(a225*a282);
  a282=(a155*a127);
  a144=(a282*a031);
  a186=(a084*a080);
  a283=(a186*a031);
  a144=(a144-a283);
  a073=(a073+a087);
  a073=(a073+a219);
  a283=(a087/a073);
  a283=(a002-a283);
  a284=(a282*a283);
  a285=(a219/a073);
  a002=(a002-a285);
  a285=(a284*a002);
  a144=(a144+a285);
  a284=(a284*a030);
  a144=(a144+a284);
  a284=(a282*a002);
  a284=(a284*a030);
  a144=(a144+a284);
  a284=(a085*a054);
  a284=(a284/a073);
  a285=(a186*a284);
  a285=(a285*a284);
  a144=(a144+a285);
  a282=(a282*a284);
  a282=(a282*a284);
  a144=(a144-a282);
  a282=(a186*a283);
  a285=(a282*a002);
  a144=(a144-a285);
  a282=(a282*a030);
  a144=(a144-a282);
  a186=(a186*a002);
  a186=(a186*a030);
  a144=(a144-a186);
  a186=(a001/a144);
  a186=(a186*a100);
  a102=(a102-a112);
  a102=(a102+a119);
  a102=(a102+a120);
  a102=(a102+a123);
  a120=(a117*a126);
  a102=(a102+a120);
  a117=(a117*a128);
  a102=(a102+a117);
  a102=(a102-a130);
  a102=(a102-a132);
  a117=(a121*a114);
  a120=(a117*a136);
  a102=(a102-a120);
  a121=(a121*a107);
  a120=(a121*a139);
  a102=(a102-a120);
  a120=(a101*a102);
  a229=(a142+a229);
  a229=(a229+a152);
  a119=(a150*a128);
  a229=(a229+a119);
  a229=(a229-a083);
  a083=(a122*a011);
  a229=(a229-a083);
  a229=(a229+a053);
  a117=(a117*a124);
  a229=(a229-a117);
  a117=(a131*a107);
  a053=(a117*a139);
  a229=(a229-a053);
  a053=(a258*a158);
  a053=(a229+a053);
  a119=(a033*a053);
  a120=(a120+a119);
  a119=(a131*a011);
  a112=(a160+a119);
  a112=(a112+a151);
  a100=(a168*a126);
  a112=(a112+a100);
  a112=(a112-a098);
  a112=(a112-a170);
  a112=(a112-a141);
  a112=(a112+a244);
  a121=(a121*a124);
  a112=(a112-a121);
  a117=(a117*a136);
  a112=(a112-a117);
  a258=(a258*a156);
  a258=(a112+a258);
  a117=(a007*a258);
  a120=(a120+a117);
  a105=(a177+a105);
  a117=(a119*a136);
  a105=(a105+a117);
  a117=(a083*a139);
  a105=(a105+a117);
  a105=(a105-a039);
  a105=(a105-a048);
  a105=(a105-a154);
  a105=(a105+a037);
  a105=(a105-a109);
  a109=(a173*a105);
  a120=(a120+a109);
  a034=(a034-a178);
  a027=(a027*a107);
  a034=(a034+a027);
  a027=(a195*a107);
  a034=(a034+a027);
  a034=(a034+a199);
  a034=(a034+a163);
  a034=(a034+a200);
  a034=(a034+a201);
  a027=(a202*a107);
  a034=(a034-a027);
  a034=(a034+a198);
  a034=(a034+a063);
  a063=(a123*a139);
  a034=(a034+a063);
  a034=(a034-a070);
  a119=(a119*a124);
  a034=(a034-a119);
  a119=(a132*a139);
  a034=(a034-a119);
  a119=(a034-a093);
  a018=(a018*a156);
  a119=(a119+a018);
  a018=(a015*a119);
  a120=(a120+a018);
  a202=(a202*a114);
  a202=(a175+a202);
  a202=(a202+a212);
  a202=(a202+a145);
  a202=(a202+a213);
  a202=(a202-a211);
  a019=(a019*a114);
  a202=(a202-a019);
  a195=(a195*a114);
  a202=(a202-a195);
  a202=(a202-a228);
  a202=(a202+a041);
  a202=(a202+a045);
  a045=(a132*a136);
  a202=(a202+a045);
  a202=(a202-a227);
  a083=(a083*a124);
  a202=(a202-a083);
  a083=(a123*a136);
  a202=(a202-a083);
  a202=(a202+a226);
  a223=(a223*a158);
  a223=(a202+a223);
  a226=(a035*a223);
  a120=(a120+a226);
  a217=(a120-a217);
  a226=(a114*a046);
  a083=(a107*a188);
  a226=(a226-a083);
  a148=(a148*a226);
  a162=(a162+a148);
  a162=(a162+a180);
  a180=(a114/a055);
  a180=(a180*a188);
  a148=(a107/a055);
  a148=(a148*a046);
  a180=(a180+a148);
  a210=(a210*a180);
  a162=(a162+a210);
  a210=(a232*a162);
  a210=(a210+a189);
  a182=(a182-a210);
  a182=(a182+a261);
  a182=(a182+a263);
  a263=(a143*a126);
  a263=(a263*a265);
  a182=(a182+a263);
  a263=(a143*a128);
  a263=(a263*a266);
  a182=(a182+a263);
  a182=(a182+a267);
  a182=(a182+a270);
  a182=(a182+a273);
  a273=(a274*a107);
  a273=(a273*a214);
  a273=(a273*a188);
  a182=(a182+a273);
  a273=(a040*a120);
  a270=(a273*a042);
  a270=(a270*a050);
  a270=(a270*a046);
  a182=(a182+a270);
  a270=(a243*a102);
  a053=(a022*a053);
  a270=(a270+a053);
  a258=(a036*a258);
  a270=(a270+a258);
  a258=(a138*a105);
  a270=(a270+a258);
  a119=(a038*a119);
  a270=(a270+a119);
  a223=(a024*a223);
  a270=(a270+a223);
  a223=(a040*a270);
  a119=(a223*a042);
  a119=(a119*a044);
  a119=(a119*a188);
  a182=(a182+a119);
  a119=(a164*a126);
  a119=(a119/a174);
  a119=(a119*a266);
  a182=(a182+a119);
  a164=(a164*a128);
  a164=(a164*a265);
  a164=(a164/a174);
  a182=(a182+a164);
  a120=(2.*a120);
  a164=(a120*a042);
  a164=(a164*a044);
  a164=(a164*a046);
  a182=(a182+a164);
  a164=(2.*a270);
  a119=(a164*a042);
  a119=(a119*a050);
  a119=(a119*a188);
  a182=(a182+a119);
  a231=(a231*a114);
  a119=(a231*a214);
  a119=(a119*a046);
  a182=(a182+a119);
  a273=(a273*a058);
  a273=(a273*a067);
  a273=(a273/a055);
  a273=(a273*a188);
  a182=(a182+a273);
  a223=(a223*a058);
  a223=(a223*a067);
  a223=(a223/a055);
  a223=(a223*a046);
  a182=(a182+a223);
  a223=(a020*a114);
  a223=(a223*a044);
  a223=(a223*a188);
  a182=(a182+a223);
  a020=(a020*a107);
  a020=(a020*a044);
  a020=(a020*a046);
  a182=(a182+a020);
  a020=(a262*a126);
  a020=(a020*a266);
  a020=(a020*a277);
  a182=(a182+a020);
  a020=(a262*a128);
  a020=(a020*a265);
  a020=(a020*a277);
  a182=(a182+a020);
  a120=(a120*a058);
  a120=(a120*a060);
  a120=(a120/a055);
  a120=(a120*a188);
  a182=(a182+a120);
  a164=(a164*a058);
  a164=(a164*a060);
  a164=(a164/a055);
  a164=(a164*a046);
  a182=(a182+a164);
  a164=(a146*a114);
  a164=(a164*a050);
  a164=(a164*a188);
  a182=(a182+a164);
  a146=(a146*a107);
  a146=(a146*a050);
  a146=(a146*a046);
  a182=(a182+a146);
  a146=(a269*a126);
  a146=(a146*a266);
  a146=(a146*a277);
  a182=(a182+a146);
  a146=(a269*a128);
  a146=(a146*a265);
  a146=(a146*a277);
  a182=(a182+a146);
  a231=(a231*a107);
  a146=(a231*a046);
  a146=(a146*a188);
  a182=(a182+a146);
  a146=(a245*a114);
  a146=(a146/a055);
  a146=(a146*a188);
  a182=(a182+a146);
  a245=(a245*a107);
  a245=(a245/a055);
  a245=(a245*a046);
  a182=(a182+a245);
  a239=(a239*a114);
  a239=(a239*a107);
  a239=(a239/a174);
  a239=(a239*a046);
  a239=(a239*a188);
  a182=(a182+a239);
  a275=(a275*a114);
  a275=(a275/a055);
  a275=(a275*a046);
  a182=(a182+a275);
  a028=(a028*a107);
  a028=(a028/a055);
  a028=(a028*a188);
  a182=(a182+a028);
  a279=(a279*a107);
  a279=(a279/a055);
  a279=(a279*a188);
  a182=(a182+a279);
  a278=(a278*a114);
  a278=(a278/a055);
  a278=(a278*a046);
  a182=(a182+a278);
  a274=(a274*a114);
  a274=(a274*a107);
  a274=(a274*a044);
  a274=(a274*a046);
  a274=(a274*a188);
  a274=(a274*a277);
  a182=(a182+a274);
  a274=(a280*a114);
  a274=(a274*a107);
  a274=(a274*a265);
  a278=(a274/a055);
  a278=(a278*a277);
  a182=(a182+a278);
  a274=(a274/a174);
  a274=(a274*a104);
  a182=(a182+a274);
  a280=(a280*a126);
  a274=(a280/a055);
  a274=(a274*a046);
  a274=(a274*a188);
  a274=(a274*a277);
  a182=(a182+a274);
  a280=(a280/a174);
  a280=(a280*a046);
  a280=(a280*a188);
  a280=(a280*a104);
  a182=(a182+a280);
  a280=(a264*a114);
  a280=(a280*a107);
  a274=(a280/a055);
  a274=(a274*a266);
  a274=(a274*a277);
  a182=(a182+a274);
  a280=(a280/a174);
  a280=(a280*a266);
  a280=(a280*a104);
  a182=(a182+a280);
  a280=(a264*a128);
  a274=(a280/a055);
  a274=(a274*a046);
  a274=(a274*a188);
  a274=(a274*a277);
  a182=(a182+a274);
  a280=(a280/a174);
  a280=(a280*a046);
  a280=(a280*a188);
  a280=(a280*a104);
  a182=(a182+a280);
  a280=(a272*a114);
  a280=(a280*a107);
  a274=(a280/a055);
  a274=(a274*a266);
  a274=(a274*a277);
  a182=(a182+a274);
  a280=(a280/a174);
  a280=(a280*a266);
  a280=(a280*a104);
  a182=(a182+a280);
  a128=(a272*a128);
  a280=(a128/a055);
  a280=(a280*a046);
  a280=(a280*a188);
  a280=(a280*a277);
  a182=(a182+a280);
  a128=(a128/a174);
  a128=(a128*a046);
  a128=(a128*a188);
  a128=(a128*a104);
  a182=(a182+a128);
  a128=(a271*a114);
  a128=(a128*a107);
  a128=(a128*a265);
  a265=(a128/a055);
  a265=(a265*a277);
  a182=(a182+a265);
  a128=(a128/a174);
  a128=(a128*a104);
  a182=(a182+a128);
  a271=(a271*a126);
  a126=(a271/a055);
  a126=(a126*a046);
  a126=(a126*a188);
  a126=(a126*a277);
  a182=(a182+a126);
  a271=(a271/a174);
  a271=(a271*a046);
  a271=(a271*a188);
  a271=(a271*a104);
  a182=(a182+a271);
  a231=(a231*a050);
  a231=(a231*a046);
  a231=(a231*a188);
  a231=(a231*a277);
  a182=(a182+a231);
  a108=(a108*a182);
  a231=casadi_fmax(a153,a108);
  a231=casadi_fmin(a166,a231);
  a271=(a155*a231);
  a217=(a217+a271);
  a086=(a086*a182);
  a153=casadi_fmax(a153,a086);
  a166=casadi_fmin(a166,a153);
  a153=(a084*a166);
  a217=(a217+a153);
  a217=(a217-a224);
  a217=(a217-a281);
  a094=(a094*a217);
  a281=(a094*a031);
  a270=(a270-a110);
  a231=(a080*a231);
  a270=(a270+a231);
  a166=(a127*a166);
  a270=(a270+a166);
  a270=(a270-a276);
  a270=(a270-a157);
  a049=(a049*a270);
  a157=(a049*a031);
  a281=(a281+a157);
  a157=(a084*a283);
  a260=(a260*a102);
  a102=(a081*a106);
  a229=(a229+a102);
  a259=(a259*a229);
  a260=(a260+a259);
  a259=(a081*a257);
  a112=(a112+a259);
  a149=(a149*a112);
  a260=(a260+a149);
  a167=(a167*a105);
  a260=(a260+a167);
  a074=(a074*a017);
  a074=(a074*a257);
  a034=(a034+a074);
  a034=(a034-a093);
  a183=(a183*a034);
  a260=(a260+a183);
  a081=(a081*a017);
  a081=(a081*a106);
  a202=(a202+a081);
  a116=(a116*a202);
  a260=(a260+a116);
  a246=(a246*a260);
  a208=(a208*a260);
  a246=(a246-a208);
  a262=(a262*a046);
  a269=(a269*a046);
  a262=(a262+a269);
  a264=(a264/a055);
  a269=(a264*a188);
  a262=(a262+a269);
  a272=(a272/a055);
  a269=(a272*a188);
  a262=(a262+a269);
  a246=(a246*a262);
  a255=(a255*a260);
  a143=(a143*a050);
  a143=(a143*a188);
  a268=(a268*a044);
  a268=(a268*a188);
  a143=(a143+a268);
  a264=(a264*a046);
  a143=(a143+a264);
  a272=(a272*a046);
  a143=(a143+a272);
  a255=(a255*a143);
  a246=(a246+a255);
  a043=(a043/a055);
  a043=(a043*a188);
  a255=(a076/a055);
  a255=(a255*a046);
  a043=(a043+a255);
  a043=(a206*a043);
  a246=(a246+a043);
  a043=(a222*a046);
  a077=(a077*a188);
  a043=(a043+a077);
  a043=(a214*a043);
  a246=(a246+a043);
  a082=(a082*a188);
  a043=(a115*a046);
  a082=(a082+a043);
  a147=(a147/a174);
  a147=(a147*a188);
  a147=(a147*a104);
  a082=(a082+a147);
  a091=(a091/a174);
  a091=(a091*a046);
  a091=(a091*a104);
  a082=(a082+a091);
  a079=(a079/a174);
  a079=(a079*a188);
  a079=(a079*a104);
  a082=(a082+a079);
  a090=(a090/a174);
  a090=(a090*a046);
  a090=(a090*a104);
  a082=(a082+a090);
  a082=(a226*a082);
  a246=(a246+a082);
  a190=(a190/a055);
  a190=(a190*a188);
  a082=(a092/a055);
  a082=(a082*a046);
  a190=(a190+a082);
  a190=(a180*a190);
  a246=(a246+a190);
  a190=(a114*a188);
  a190=(a190*a277);
  a190=(a133+a190);
  a082=(a107*a046);
  a082=(a082*a277);
  a190=(a190+a082);
  a222=(a222*a050);
  a222=(a222*a188);
  a088=(a088*a046);
  a222=(a222+a088);
  a115=(a115*a044);
  a115=(a115*a188);
  a222=(a222+a115);
  a069=(a069*a046);
  a222=(a222+a069);
  a066=(a066*a046);
  a222=(a222+a066);
  a076=(a076*a067);
  a076=(a076/a055);
  a076=(a076*a188);
  a222=(a222+a076);
  a095=(a095*a046);
  a222=(a222+a095);
  a092=(a092*a060);
  a092=(a092/a055);
  a092=(a092*a188);
  a222=(a222+a092);
  a222=(a190*a222);
  a246=(a246+a222);
  a222=(2.*a054);
  a092=(a222*a087);
  a095=casadi_sq(a073);
  a092=(a092/a095);
  a076=(a054/a073);
  a092=(a092-a076);
  a092=(a246*a092);
  a064=(a064*a260);
  a064=(a064*a262);
  a179=(a179*a260);
  a016=(a016/a029);
  a016=(a016*a260);
  a179=(a179+a016);
  a179=(a179*a143);
  a064=(a064+a179);
  a059=(a059/a055);
  a059=(a059*a188);
  a179=(a025/a055);
  a179=(a179*a046);
  a059=(a059+a179);
  a206=(a206*a059);
  a064=(a064+a206);
  a206=(a253*a046);
  a065=(a065*a188);
  a206=(a206+a065);
  a214=(a214*a206);
  a064=(a064+a214);
  a089=(a089*a188);
  a214=(a071*a046);
  a089=(a089+a214);
  a056=(a056/a174);
  a056=(a056*a188);
  a056=(a056*a104);
  a089=(a089+a056);
  a172=(a172/a174);
  a172=(a172*a046);
  a172=(a172*a104);
  a089=(a089+a172);
  a251=(a251/a174);
  a251=(a251*a188);
  a251=(a251*a104);
  a089=(a089+a251);
  a230=(a230/a174);
  a230=(a230*a046);
  a230=(a230*a104);
  a089=(a089+a230);
  a226=(a226*a089);
  a064=(a064+a226);
  a254=(a254/a055);
  a254=(a254*a188);
  a226=(a192/a055);
  a226=(a226*a046);
  a254=(a254+a226);
  a180=(a180*a254);
  a064=(a064+a180);
  a253=(a253*a050);
  a253=(a253*a188);
  a051=(a051*a046);
  a253=(a253+a051);
  a071=(a071*a044);
  a071=(a071*a188);
  a253=(a253+a071);
  a061=(a061*a046);
  a253=(a253+a061);
  a256=(a256*a046);
  a253=(a253+a256);
  a025=(a025*a067);
  a025=(a025/a055);
  a025=(a025*a188);
  a253=(a253+a025);
  a209=(a209*a046);
  a253=(a253+a209);
  a192=(a192*a060);
  a192=(a192/a055);
  a192=(a192*a188);
  a253=(a253+a192);
  a190=(a190*a253);
  a064=(a064+a190);
  a190=(2.*a085);
  a253=(a190*a219);
  a253=(a253/a095);
  a192=(a085/a073);
  a253=(a253-a192);
  a253=(a064*a253);
  a092=(a092+a253);
  a253=(a157*a092);
  a192=(a253*a114);
  a281=(a281+a192);
  a192=(a040*a054);
  a192=(a192/a073);
  a054=(a219*a054);
  a054=(2.*a054);
  a054=(a054/a095);
  a192=(a192+a054);
  a192=(a064*a192);
  a190=(a190*a246);
  a190=(a190*a219);
  a190=(a190/a095);
  a192=(a192+a190);
  a190=(a157*a192);
  a219=(a190*a107);
  a281=(a281+a219);
  a157=(a157*a096);
  a219=(a157*a107);
  a281=(a281+a219);
  a219=(a084*a284);
  a054=(a040*a085);
  a054=(a054/a073);
  a085=(a087*a085);
  a085=(2.*a085);
  a085=(a085/a095);
  a054=(a054+a085);
  a246=(a246*a054);
  a222=(a222*a064);
  a222=(a222*a087);
  a222=(a222/a095);
  a246=(a246+a222);
  a222=(a219*a246);
  a095=(a222*a221);
  a281=(a281-a095);
  a095=(a219*a092);
  a087=(a095*a220);
  a281=(a281-a087);
  a219=(a219*a072);
  a087=(a219*a221);
  a281=(a281-a087);
  a087=(a084*a092);
  a087=(a087*a030);
  a064=(a087*a114);
  a281=(a281+a064);
  a064=(a084*a192);
  a064=(a064*a030);
  a054=(a064*a107);
  a281=(a281+a054);
  a084=(a084*a096);
  a084=(a084*a030);
  a054=(a084*a107);
  a281=(a281+a054);
  a054=(a127*a284);
  a085=(a054*a092);
  a073=(a085*a114);
  a281=(a281-a073);
  a073=(a054*a192);
  a188=(a073*a107);
  a281=(a281-a188);
  a054=(a054*a096);
  a188=(a054*a107);
  a281=(a281-a188);
  a188=(a127*a002);
  a055=(a188*a246);
  a209=(a055*a221);
  a281=(a281+a209);
  a209=(a188*a092);
  a046=(a209*a220);
  a281=(a281+a046);
  a188=(a188*a072);
  a046=(a188*a221);
  a281=(a281+a046);
  a046=(a127*a246);
  a046=(a046*a030);
  a025=(a046*a221);
  a281=(a281+a025);
  a025=(a127*a092);
  a025=(a025*a030);
  a256=(a025*a220);
  a281=(a281+a256);
  a127=(a127*a072);
  a127=(a127*a030);
  a256=(a127*a221);
  a281=(a281+a256);
  a253=(a253*a221);
  a281=(a281-a253);
  a190=(a190*a220);
  a281=(a281-a190);
  a157=(a157*a220);
  a281=(a281-a157);
  a222=(a222*a114);
  a281=(a281+a222);
  a095=(a095*a107);
  a281=(a281+a095);
  a219=(a219*a114);
  a281=(a281+a219);
  a087=(a087*a221);
  a281=(a281-a087);
  a064=(a064*a220);
  a281=(a281-a064);
  a084=(a084*a220);
  a281=(a281-a084);
  a085=(a085*a221);
  a281=(a281+a085);
  a073=(a073*a220);
  a281=(a281+a073);
  a054=(a054*a220);
  a281=(a281+a054);
  a055=(a055*a114);
  a281=(a281-a055);
  a209=(a209*a107);
  a281=(a281-a209);
  a188=(a188*a114);
  a281=(a281-a188);
  a046=(a046*a114);
  a281=(a281-a046);
  a025=(a025*a107);
  a281=(a281-a025);
  a127=(a127*a114);
  a281=(a281-a127);
  a057=(a057*a270);
  a057=(a057*a284);
  a057=(a057*a284);
  a281=(a281+a057);
  a057=(a094*a283);
  a127=(a057*a002);
  a281=(a281+a127);
  a057=(a057*a030);
  a281=(a281+a057);
  a094=(a094*a002);
  a094=(a094*a030);
  a281=(a281+a094);
  a094=(a049*a283);
  a057=(a094*a002);
  a281=(a281+a057);
  a094=(a094*a030);
  a281=(a281+a094);
  a049=(a049*a002);
  a049=(a049*a030);
  a281=(a281+a049);
  a068=(a068*a217);
  a068=(a068*a284);
  a068=(a068*a284);
  a281=(a281+a068);
  a068=(a186*a281);
  a049=(a001*a283);
  a049=(a049*a026);
  a049=(a049/a144);
  a049=(a049*a281);
  a068=(a068+a049);
  a049=(a001*a284);
  a049=(a049*a026);
  a049=(a049/a144);
  a032=(a032*a270);
  a094=(a032*a031);
  a023=(a023*a217);
  a031=(a023*a031);
  a094=(a094+a031);
  a031=(a155*a283);
  a057=(a031*a092);
  a127=(a057*a221);
  a094=(a094+a127);
  a127=(a031*a192);
  a025=(a127*a220);
  a094=(a094+a025);
  a031=(a031*a096);
  a025=(a031*a220);
  a094=(a094+a025);
  a025=(a155*a284);
  a046=(a025*a246);
  a188=(a046*a114);
  a094=(a094-a188);
  a188=(a025*a092);
  a209=(a188*a107);
  a094=(a094-a209);
  a025=(a025*a072);
  a209=(a025*a114);
  a094=(a094-a209);
  a209=(a155*a092);
  a209=(a209*a030);
  a055=(a209*a221);
  a094=(a094+a055);
  a055=(a155*a192);
  a055=(a055*a030);
  a054=(a055*a220);
  a094=(a094+a054);
  a155=(a155*a096);
  a155=(a155*a030);
  a054=(a155*a220);
  a094=(a094+a054);
  a054=(a080*a284);
  a073=(a054*a092);
  a085=(a073*a221);
  a094=(a094-a085);
  a192=(a054*a192);
  a085=(a192*a220);
  a094=(a094-a085);
  a054=(a054*a096);
  a096=(a054*a220);
  a094=(a094-a096);
  a096=(a080*a002);
  a085=(a096*a246);
  a084=(a085*a114);
  a094=(a094+a084);
  a084=(a096*a092);
  a064=(a084*a107);
  a094=(a094+a064);
  a096=(a096*a072);
  a064=(a096*a114);
  a094=(a094+a064);
  a246=(a080*a246);
  a246=(a246*a030);
  a064=(a246*a114);
  a094=(a094+a064);
  a092=(a080*a092);
  a092=(a092*a030);
  a064=(a092*a107);
  a094=(a094+a064);
  a080=(a080*a072);
  a080=(a080*a030);
  a072=(a080*a114);
  a094=(a094+a072);
  a057=(a057*a114);
  a094=(a094-a057);
  a127=(a127*a107);
  a094=(a094-a127);
  a031=(a031*a107);
  a094=(a094-a031);
  a046=(a046*a221);
  a094=(a094+a046);
  a188=(a188*a220);
  a094=(a094+a188);
  a025=(a025*a221);
  a094=(a094+a025);
  a209=(a209*a114);
  a094=(a094-a209);
  a055=(a055*a107);
  a094=(a094-a055);
  a155=(a155*a107);
  a094=(a094-a155);
  a073=(a073*a114);
  a094=(a094+a073);
  a192=(a192*a107);
  a094=(a094+a192);
  a054=(a054*a107);
  a094=(a094+a054);
  a085=(a085*a221);
  a094=(a094-a085);
  a084=(a084*a220);
  a094=(a094-a084);
  a096=(a096*a221);
  a094=(a094-a096);
  a246=(a246*a221);
  a094=(a094-a246);
  a092=(a092*a220);
  a094=(a094-a092);
  a080=(a080*a221);
  a094=(a094-a080);
  a080=(a032*a283);
  a221=(a080*a002);
  a094=(a094+a221);
  a080=(a080*a030);
  a094=(a094+a080);
  a032=(a032*a002);
  a032=(a032*a030);
  a094=(a094+a032);
  a078=(a078*a217);
  a078=(a078*a284);
  a078=(a078*a284);
  a094=(a094+a078);
  a075=(a075*a270);
  a075=(a075*a284);
  a075=(a075*a284);
  a094=(a094+a075);
  a283=(a023*a283);
  a075=(a283*a002);
  a094=(a094+a075);
  a283=(a283*a030);
  a094=(a094+a283);
  a023=(a023*a002);
  a023=(a023*a030);
  a094=(a094+a023);
  a023=(a049*a094);
  a068=(a068-a023);
  a068=(a000*a068);
  a068=(a068+a108);
  a068=casadi_sq(a068);
  a186=(a186*a094);
  a049=(a049*a281);
  a186=(a186-a049);
  a002=(a001*a002);
  a002=(a002*a026);
  a002=(a002/a144);
  a002=(a002*a094);
  a186=(a186+a002);
  a000=(a000*a186);
  a000=(a000+a086);
  a000=casadi_sq(a000);
  a068=(a068+a000);
  a068=sqrt(a068);
  a225=(a225*a068);
  a232=(a232*a193);
  a162=(a162+a232);
  a162=(a162+a099);
  a162=casadi_fabs(a162);
  a225=(a225*a162);
  a162=arg[4]? arg[4][15] : 0;
  a097=(a097*a162);
  a225=(a225-a097);
  a140=(a140*a225);
  if (res[1]!=0) res[1][3]=a140;
  if (res[1]!=0) res[1][4]=a193;
  if (res[2]!=0) res[2][0]=a207;
  if (res[3]!=0) res[3][0]=a187;
  a187=(a014*a009);
  a187=(a187*a003);
  a187=(a187*a010);
  a187=(a187*a017);
  a187=(a187*a012);
  a187=(a187/a021);
  a187=(a008+a187);
  a207=(a040*a187);
  a193=(a207*a042);
  a193=(a193*a044);
  a193=(a193*a047);
  a140=(a006*a036);
  a140=(a140*a009);
  a140=(a140*a010);
  a140=(a140*a012);
  a225=(a014*a038);
  a225=(a225*a009);
  a225=(a225*a010);
  a225=(a225*a017);
  a225=(a225*a012);
  a140=(a140+a225);
  a140=(a004*a140);
  a225=(a040*a140);
  a097=(a225*a042);
  a097=(a097*a050);
  a097=(a097*a052);
  a193=(a193+a097);
  a187=(2.*a187);
  a097=(a187*a042);
  a097=(a097*a050);
  a097=(a097*a047);
  a193=(a193+a097);
  a140=(2.*a140);
  a097=(a140*a042);
  a097=(a097*a044);
  a097=(a097*a052);
  a193=(a193+a097);
  a207=(a207*a058);
  a207=(a207*a060);
  a207=(a207/a062);
  a207=(a207*a052);
  a193=(a193+a207);
  a225=(a225*a058);
  a225=(a225*a060);
  a225=(a225/a062);
  a225=(a225*a047);
  a193=(a193+a225);
  a187=(a187*a058);
  a187=(a187*a067);
  a187=(a187/a062);
  a187=(a187*a052);
  a193=(a193+a187);
  a140=(a140*a058);
  a140=(a140*a067);
  a140=(a140/a062);
  a140=(a140*a047);
  a193=(a193+a140);
  if (res[4]!=0) res[4][0]=a193;
  a193=(a006*a033);
  a193=(a193*a009);
  a193=(a193*a010);
  a193=(a193*a012);
  a140=(a006*a035);
  a140=(a140*a009);
  a140=(a140*a010);
  a140=(a140*a017);
  a140=(a140*a012);
  a193=(a193+a140);
  a193=(a004*a193);
  a140=(a040*a193);
  a187=(a140*a042);
  a187=(a187*a044);
  a187=(a187*a047);
  a225=(a006*a022);
  a225=(a225*a009);
  a225=(a225*a010);
  a225=(a225*a012);
  a207=(a006*a024);
  a207=(a207*a009);
  a207=(a207*a010);
  a207=(a207*a017);
  a207=(a207*a012);
  a225=(a225+a207);
  a225=(a004*a225);
  a207=(a006*a009);
  a207=(a207*a003);
  a207=(a207*a010);
  a207=(a207*a017);
  a207=(a207*a012);
  a207=(a207/a029);
  a225=(a225+a207);
  a207=(a040*a225);
  a097=(a207*a042);
  a097=(a097*a050);
  a097=(a097*a052);
  a187=(a187+a097);
  a193=(2.*a193);
  a097=(a193*a042);
  a097=(a097*a050);
  a097=(a097*a047);
  a187=(a187+a097);
  a225=(2.*a225);
  a097=(a225*a042);
  a097=(a097*a044);
  a097=(a097*a052);
  a187=(a187+a097);
  a140=(a140*a058);
  a140=(a140*a060);
  a140=(a140/a062);
  a140=(a140*a052);
  a187=(a187+a140);
  a207=(a207*a058);
  a207=(a207*a060);
  a207=(a207/a062);
  a207=(a207*a047);
  a187=(a187+a207);
  a193=(a193*a058);
  a193=(a193*a067);
  a193=(a193/a062);
  a193=(a193*a052);
  a187=(a187+a193);
  a225=(a225*a058);
  a225=(a225*a067);
  a225=(a225/a062);
  a225=(a225*a047);
  a187=(a187+a225);
  if (res[4]!=0) res[4][1]=a187;
  a187=(a216*a044);
  a176=(a187*a176);
  a191=(a191+a176);
  a176=casadi_sq(a114);
  a225=(a216*a176);
  a225=(a225*a171);
  a191=(a191+a225);
  a225=casadi_sq(a107);
  a193=(a216*a225);
  a193=(a193*a169);
  a191=(a191+a193);
  a193=(a185*a060);
  a161=(a193*a161);
  a191=(a191+a161);
  a191=(a191+a235);
  a191=(a191+a238);
  a191=(a191+a241);
  a241=(a125*a176);
  a113=(a113+a241);
  a125=(a125*a225);
  a113=(a113+a125);
  a113=(a113-a130);
  a113=(a113-a132);
  a113=(a113-a137);
  a137=(a134*a107);
  a130=(a137*a139);
  a113=(a113-a130);
  a101=(a101*a113);
  a118=(a134*a118);
  a142=(a142+a118);
  a142=(a142+a152);
  a150=(a150*a225);
  a142=(a142+a150);
  a150=(a103*a062);
  a150=(a150*a052);
  a142=(a142-a150);
  a122=(a122*a011);
  a142=(a142-a122);
  a150=(a129*a062);
  a150=(a150*a052);
  a142=(a142+a150);
  a135=(a135*a124);
  a142=(a142-a135);
  a135=(a131*a107);
  a150=(a135*a139);
  a142=(a142-a150);
  a013=(a013*a005);
  a013=(a013*a009);
  a013=(a013*a010);
  a013=(a013*a011);
  a150=(a013*a158);
  a142=(a142+a150);
  a150=(a033*a142);
  a101=(a101+a150);
  a131=(a131*a011);
  a160=(a160+a131);
  a160=(a160+a151);
  a168=(a168*a176);
  a160=(a160+a168);
  a103=(a103*a047);
  a103=(a103*a062);
  a160=(a160-a103);
  a160=(a160-a170);
  a134=(a134*a111);
  a160=(a160-a134);
  a170=(a129*a047);
  a170=(a170*a062);
  a160=(a160+a170);
  a137=(a137*a124);
  a160=(a160-a137);
  a135=(a135*a136);
  a160=(a160-a135);
  a135=(a013*a156);
  a160=(a160+a135);
  a007=(a007*a160);
  a101=(a101+a007);
  a007=(a181*a062);
  a007=(a007*a052);
  a177=(a177+a007);
  a007=(a131*a136);
  a177=(a177+a007);
  a007=(a122*a139);
  a177=(a177+a007);
  a007=(a184*a047);
  a007=(a007*a062);
  a177=(a177-a007);
  a007=(a134*a136);
  a177=(a177-a007);
  a007=(a118*a139);
  a177=(a177-a007);
  a007=(a129*a136);
  a135=(a007*a047);
  a135=(a135*a062);
  a177=(a177+a135);
  a135=(a129*a139);
  a137=(a135*a062);
  a137=(a137*a052);
  a177=(a177-a137);
  a173=(a173*a177);
  a101=(a101+a173);
  a181=(a181*a104);
  a181=(a181-a178);
  a181=(a181+a194);
  a181=(a181+a197);
  a181=(a181+a199);
  a181=(a181+a163);
  a181=(a181+a200);
  a181=(a181+a201);
  a181=(a181-a204);
  a204=(a205*a047);
  a204=(a204*a062);
  a181=(a181+a204);
  a134=(a134*a124);
  a181=(a181+a134);
  a134=(a123*a139);
  a181=(a181+a134);
  a135=(a135*a104);
  a181=(a181-a135);
  a131=(a131*a124);
  a181=(a181-a131);
  a139=(a132*a139);
  a181=(a181-a139);
  a129=(a129*a124);
  a139=(a129*a047);
  a139=(a139*a062);
  a181=(a181-a139);
  a001=(a001*a005);
  a001=(a001*a009);
  a001=(a001*a010);
  a001=(a001*a011);
  a001=(a001*a017);
  a001=(a001*a156);
  a181=(a181+a001);
  a015=(a015*a181);
  a101=(a101+a015);
  a203=(a203*a114);
  a175=(a175+a203);
  a175=(a175+a212);
  a175=(a175+a145);
  a175=(a175+a213);
  a184=(a184*a104);
  a175=(a175-a184);
  a175=(a175-a215);
  a196=(a196*a114);
  a175=(a175-a196);
  a165=(a165*a111);
  a175=(a175-a165);
  a007=(a007*a104);
  a175=(a175+a007);
  a118=(a118*a124);
  a175=(a175+a118);
  a132=(a132*a136);
  a175=(a175+a132);
  a205=(a205*a062);
  a205=(a205*a052);
  a175=(a175-a205);
  a122=(a122*a124);
  a175=(a175-a122);
  a123=(a123*a136);
  a175=(a175-a123);
  a129=(a129*a062);
  a129=(a129*a052);
  a175=(a175+a129);
  a013=(a013*a017);
  a013=(a013*a158);
  a175=(a175+a013);
  a013=(a035*a175);
  a101=(a101+a013);
  a013=(a040*a101);
  a158=(a013*a042);
  a158=(a158*a050);
  a158=(a158*a047);
  a191=(a191+a158);
  a243=(a243*a113);
  a142=(a022*a142);
  a243=(a243+a142);
  a160=(a036*a160);
  a243=(a243+a160);
  a138=(a138*a177);
  a243=(a243+a138);
  a181=(a038*a181);
  a243=(a243+a181);
  a175=(a024*a175);
  a243=(a243+a175);
  a175=(a040*a243);
  a181=(a175*a042);
  a181=(a181*a044);
  a181=(a181*a052);
  a191=(a191+a181);
  a181=(a185*a176);
  a181=(a181/a159);
  a181=(a181*a169);
  a191=(a191+a181);
  a181=(a185*a225);
  a181=(a181*a171);
  a181=(a181/a159);
  a191=(a191+a181);
  a101=(2.*a101);
  a181=(a101*a042);
  a181=(a181*a044);
  a181=(a181*a047);
  a191=(a191+a181);
  a243=(2.*a243);
  a181=(a243*a042);
  a181=(a181*a050);
  a181=(a181*a052);
  a191=(a191+a181);
  a191=(a191+a248);
  a013=(a013*a058);
  a013=(a013*a067);
  a013=(a013/a062);
  a013=(a013*a052);
  a191=(a191+a013);
  a175=(a175*a058);
  a175=(a175*a067);
  a175=(a175/a062);
  a175=(a175*a047);
  a191=(a191+a175);
  a216=(a216*a133);
  a175=(a216*a114);
  a175=(a175*a044);
  a175=(a175*a052);
  a191=(a191+a175);
  a216=(a216*a107);
  a216=(a216*a044);
  a216=(a216*a047);
  a191=(a191+a216);
  a216=(a187*a176);
  a216=(a216*a169);
  a216=(a216*a249);
  a191=(a191+a216);
  a187=(a187*a225);
  a187=(a187*a171);
  a187=(a187*a249);
  a191=(a191+a187);
  a101=(a101*a058);
  a101=(a101*a060);
  a101=(a101/a062);
  a101=(a101*a052);
  a191=(a191+a101);
  a243=(a243*a058);
  a243=(a243*a060);
  a243=(a243/a062);
  a243=(a243*a047);
  a191=(a191+a243);
  a233=(a233*a133);
  a243=(a233*a114);
  a243=(a243*a050);
  a243=(a243*a052);
  a191=(a191+a243);
  a233=(a233*a107);
  a233=(a233*a050);
  a233=(a233*a047);
  a191=(a191+a233);
  a233=(a234*a176);
  a233=(a233*a169);
  a233=(a233*a249);
  a191=(a191+a233);
  a234=(a234*a225);
  a234=(a234*a171);
  a234=(a234*a249);
  a191=(a191+a234);
  a247=(a247*a107);
  a234=(a247*a047);
  a234=(a234*a052);
  a191=(a191+a234);
  a191=(a191+a250);
  a242=(a242*a107);
  a242=(a242/a062);
  a242=(a242*a047);
  a191=(a191+a242);
  a191=(a191+a252);
  a252=(a185*a133);
  a242=(a252*a067);
  a242=(a242*a114);
  a242=(a242/a062);
  a242=(a242*a047);
  a191=(a191+a242);
  a252=(a252*a060);
  a252=(a252*a107);
  a252=(a252/a062);
  a252=(a252*a052);
  a191=(a191+a252);
  a133=(a236*a133);
  a252=(a133*a067);
  a252=(a252*a107);
  a252=(a252/a062);
  a252=(a252*a052);
  a191=(a191+a252);
  a133=(a133*a060);
  a133=(a133*a114);
  a133=(a133/a062);
  a133=(a133*a047);
  a191=(a191+a133);
  a240=(a240*a114);
  a240=(a240*a107);
  a240=(a240*a044);
  a240=(a240*a047);
  a240=(a240*a052);
  a240=(a240*a249);
  a191=(a191+a240);
  a185=(a185*a067);
  a240=(a185*a114);
  a240=(a240*a107);
  a240=(a240*a171);
  a133=(a240/a062);
  a133=(a133*a249);
  a191=(a191+a133);
  a240=(a240/a159);
  a240=(a240*a104);
  a191=(a191+a240);
  a185=(a185*a176);
  a240=(a185/a062);
  a240=(a240*a047);
  a240=(a240*a052);
  a240=(a240*a249);
  a191=(a191+a240);
  a185=(a185/a159);
  a185=(a185*a047);
  a185=(a185*a052);
  a185=(a185*a104);
  a191=(a191+a185);
  a185=(a193*a114);
  a185=(a185*a107);
  a240=(a185/a062);
  a240=(a240*a169);
  a240=(a240*a249);
  a191=(a191+a240);
  a185=(a185/a159);
  a185=(a185*a169);
  a185=(a185*a104);
  a191=(a191+a185);
  a193=(a193*a225);
  a185=(a193/a062);
  a185=(a185*a047);
  a185=(a185*a052);
  a185=(a185*a249);
  a191=(a191+a185);
  a193=(a193/a159);
  a193=(a193*a047);
  a193=(a193*a052);
  a193=(a193*a104);
  a191=(a191+a193);
  a193=(a237*a114);
  a193=(a193*a107);
  a185=(a193/a062);
  a185=(a185*a169);
  a185=(a185*a249);
  a191=(a191+a185);
  a193=(a193/a159);
  a193=(a193*a169);
  a193=(a193*a104);
  a191=(a191+a193);
  a237=(a237*a225);
  a225=(a237/a062);
  a225=(a225*a047);
  a225=(a225*a052);
  a225=(a225*a249);
  a191=(a191+a225);
  a237=(a237/a159);
  a237=(a237*a047);
  a237=(a237*a052);
  a237=(a237*a104);
  a191=(a191+a237);
  a236=(a236*a060);
  a114=(a236*a114);
  a114=(a114*a107);
  a114=(a114*a171);
  a171=(a114/a062);
  a171=(a171*a249);
  a191=(a191+a171);
  a114=(a114/a159);
  a114=(a114*a104);
  a191=(a191+a114);
  a236=(a236*a176);
  a176=(a236/a062);
  a176=(a176*a047);
  a176=(a176*a052);
  a176=(a176*a249);
  a191=(a191+a176);
  a236=(a236/a159);
  a236=(a236*a047);
  a236=(a236*a052);
  a236=(a236*a104);
  a191=(a191+a236);
  a247=(a247*a050);
  a247=(a247*a047);
  a247=(a247*a052);
  a247=(a247*a249);
  a191=(a191+a247);
  if (res[5]!=0) res[5][0]=a191;
  a191=(a014*a009);
  a191=(a191*a003);
  a191=(a191*a010);
  a191=(a191*a017);
  a191=(a191*a012);
  a191=(a191/a021);
  a008=(a008+a191);
  a191=(a040*a008);
  a021=(a191*a042);
  a021=(a021*a044);
  a021=(a021*a047);
  a036=(a006*a036);
  a036=(a036*a009);
  a036=(a036*a010);
  a036=(a036*a012);
  a014=(a014*a038);
  a014=(a014*a009);
  a014=(a014*a010);
  a014=(a014*a017);
  a014=(a014*a012);
  a036=(a036+a014);
  a036=(a004*a036);
  a014=(a040*a036);
  a038=(a014*a042);
  a038=(a038*a050);
  a038=(a038*a052);
  a021=(a021+a038);
  a008=(2.*a008);
  a038=(a008*a042);
  a038=(a038*a050);
  a038=(a038*a047);
  a021=(a021+a038);
  a036=(2.*a036);
  a038=(a036*a042);
  a038=(a038*a044);
  a038=(a038*a052);
  a021=(a021+a038);
  a191=(a191*a058);
  a191=(a191*a060);
  a191=(a191/a062);
  a191=(a191*a052);
  a021=(a021+a191);
  a014=(a014*a058);
  a014=(a014*a060);
  a014=(a014/a062);
  a014=(a014*a047);
  a021=(a021+a014);
  a008=(a008*a058);
  a008=(a008*a067);
  a008=(a008/a062);
  a008=(a008*a052);
  a021=(a021+a008);
  a036=(a036*a058);
  a036=(a036*a067);
  a036=(a036/a062);
  a036=(a036*a047);
  a021=(a021+a036);
  a021=casadi_sq(a021);
  a218=(a218+a021);
  a033=(a006*a033);
  a033=(a033*a009);
  a033=(a033*a010);
  a033=(a033*a012);
  a035=(a006*a035);
  a035=(a035*a009);
  a035=(a035*a010);
  a035=(a035*a017);
  a035=(a035*a012);
  a033=(a033+a035);
  a033=(a004*a033);
  a035=(a040*a033);
  a036=(a035*a042);
  a036=(a036*a044);
  a036=(a036*a047);
  a022=(a006*a022);
  a022=(a022*a009);
  a022=(a022*a010);
  a022=(a022*a012);
  a024=(a006*a024);
  a024=(a024*a009);
  a024=(a024*a010);
  a024=(a024*a017);
  a024=(a024*a012);
  a022=(a022+a024);
  a004=(a004*a022);
  a006=(a006*a009);
  a006=(a006*a003);
  a006=(a006*a010);
  a006=(a006*a017);
  a006=(a006*a012);
  a006=(a006/a029);
  a004=(a004+a006);
  a040=(a040*a004);
  a006=(a040*a042);
  a006=(a006*a050);
  a006=(a006*a052);
  a036=(a036+a006);
  a033=(2.*a033);
  a006=(a033*a042);
  a006=(a006*a050);
  a006=(a006*a047);
  a036=(a036+a006);
  a004=(2.*a004);
  a042=(a004*a042);
  a042=(a042*a044);
  a042=(a042*a052);
  a036=(a036+a042);
  a035=(a035*a058);
  a035=(a035*a060);
  a035=(a035/a062);
  a035=(a035*a052);
  a036=(a036+a035);
  a040=(a040*a058);
  a040=(a040*a060);
  a040=(a040/a062);
  a040=(a040*a047);
  a036=(a036+a040);
  a033=(a033*a058);
  a033=(a033*a067);
  a033=(a033/a062);
  a033=(a033*a052);
  a036=(a036+a033);
  a004=(a004*a058);
  a004=(a004*a067);
  a004=(a004/a062);
  a004=(a004*a047);
  a036=(a036+a004);
  a036=casadi_sq(a036);
  a218=(a218+a036);
  a021=(a021/a218);
  a036=(a036/a218);
  a021=(a021+a036);
  if (res[6]!=0) res[6][0]=a021;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_inner(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_inner_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_inner_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_inner_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_inner_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_inner_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_inner_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_inner_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_inner_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "delta";
    case 2: return "ref";
    case 3: return "cs";
    case 4: return "gains";
    case 5: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_inner_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "cs_dot";
    case 2: return "s";
    case 3: return "xi";
    case 4: return "A";
    case 5: return "B";
    case 6: return "delta_scale";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_inner_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s5;
    case 3: return casadi_s6;
    case 4: return casadi_s0;
    case 5: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_inner_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s6;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_inner_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_inner_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_outer:(x[12],delta[2],ref[6],cs[3],gains[41],p[77])->(u[2],cs_dot[3],s,xi,A[2],B,delta_scale) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170;
  a000=arg[4]? arg[4][32] : 0;
  a001=1.;
  a002=arg[4]? arg[4][33] : 0;
  a003=(a001-a002);
  a004=arg[4]? arg[4][30] : 0;
  a005=(1./a004);
  a006=arg[4]? arg[4][31] : 0;
  a005=(a005/a006);
  a007=arg[0]? arg[0][7] : 0;
  a008=arg[0]? arg[0][5] : 0;
  a009=cos(a008);
  a010=arg[0]? arg[0][3] : 0;
  a011=sin(a010);
  a012=(a009*a011);
  a013=arg[0]? arg[0][4] : 0;
  a014=sin(a013);
  a015=(a012*a014);
  a010=cos(a010);
  a008=sin(a008);
  a016=(a010*a008);
  a015=(a015-a016);
  a015=(a007*a015);
  a017=arg[0]? arg[0][8] : 0;
  a018=(a011*a008);
  a019=(a010*a009);
  a020=(a019*a014);
  a020=(a018+a020);
  a020=(a017*a020);
  a015=(a015+a020);
  a020=arg[0]? arg[0][6] : 0;
  a021=(a020*a009);
  a022=cos(a013);
  a021=(a021*a022);
  a015=(a015+a021);
  a021=(a020*a022);
  a023=(a007*a011);
  a023=(a023*a014);
  a023=(a021+a023);
  a024=(a017*a010);
  a025=(a024*a014);
  a025=(a023+a025);
  a026=(a015*a025);
  a005=(a005/a026);
  a027=arg[4]? arg[4][34] : 0;
  a028=(a001-a027);
  a005=(a005*a028);
  a028=(a007*a022);
  a028=(a028*a011);
  a029=(a020*a014);
  a029=(a028-a029);
  a030=(a024*a022);
  a031=(a029+a030);
  a032=(a015*a031);
  a032=(a032*a004);
  a032=(a032*a006);
  a033=(a015*a004);
  a033=(a033*a006);
  a034=arg[2]? arg[2][3] : 0;
  a033=(a033*a034);
  a032=(a032-a033);
  a035=-2.;
  a036=(a035*a015);
  a036=(a036*a004);
  a037=arg[4]? arg[4][29] : 0;
  a036=(a036*a037);
  a038=arg[2]? arg[2][5] : 0;
  a036=(a036*a038);
  a032=(a032+a036);
  a039=(2.*a015);
  a040=(a039*a004);
  a040=(a040*a037);
  a041=(a007*a010);
  a041=(a041*a022);
  a042=(a017*a022);
  a042=(a042*a011);
  a041=(a041-a042);
  a042=arg[0]? arg[0][9] : 0;
  a043=arg[0]? arg[0][10] : 0;
  a044=(a043*a011);
  a013=tan(a013);
  a044=(a044*a013);
  a044=(a042+a044);
  a045=arg[0]? arg[0][11] : 0;
  a046=(a045*a010);
  a046=(a046*a013);
  a044=(a044+a046);
  a041=(a041*a044);
  a046=(a043*a010);
  a013=(a045*a011);
  a046=(a046-a013);
  a013=(a046*a025);
  a041=(a041-a013);
  a013=arg[5]? arg[5][41] : 0;
  a047=arg[5]? arg[5][38] : 0;
  a048=arg[5]? arg[5][12] : 0;
  a049=(a048*a014);
  a049=(a047+a049);
  a050=arg[5]? arg[5][20] : 0;
  a051=(a050*a045);
  a052=arg[5]? arg[5][14] : 0;
  a052=(a052*a007);
  a051=(a051+a052);
  a052=(a045*a051);
  a049=(a049-a052);
  a053=arg[5]? arg[5][19] : 0;
  a054=(a053*a043);
  a055=arg[5]? arg[5][15] : 0;
  a055=(a055*a017);
  a054=(a054+a055);
  a055=(a043*a054);
  a049=(a049+a055);
  a056=arg[5]? arg[5][21] : 0;
  a056=(a056*a020);
  a057=casadi_fabs(a020);
  a056=(a056*a057);
  a049=(a049+a056);
  a057=arg[5]? arg[5][2] : 0;
  a058=(a057*a045);
  a059=(a058*a007);
  a049=(a049+a059);
  a060=arg[5]? arg[5][6] : 0;
  a061=(a057*a060);
  a062=casadi_sq(a043);
  a063=(a061*a062);
  a049=(a049+a063);
  a064=casadi_sq(a045);
  a065=(a061*a064);
  a049=(a049+a065);
  a065=arg[5]? arg[5][1] : 0;
  a065=(a065*a057);
  a066=(a065*a014);
  a049=(a049-a066);
  a066=(a057*a043);
  a067=(a066*a017);
  a049=(a049-a067);
  a068=(a057*a042);
  a069=(a068*a043);
  a070=arg[5]? arg[5][7] : 0;
  a071=(a069*a070);
  a049=(a049-a071);
  a072=(a068*a045);
  a073=arg[5]? arg[5][8] : 0;
  a074=(a072*a073);
  a049=(a049-a074);
  a074=(a013*a049);
  a075=arg[5]? arg[5][42] : 0;
  a076=arg[5]? arg[5][13] : 0;
  a077=(a076*a045);
  a077=(a077*a020);
  a078=(a042*a054);
  a077=(a077-a078);
  a078=arg[5]? arg[5][24] : 0;
  a078=(a078*a045);
  a079=casadi_fabs(a045);
  a078=(a078*a079);
  a077=(a077+a078);
  a078=arg[5]? arg[5][31] : 0;
  a078=(a078*a020);
  a078=(a078*a007);
  a077=(a077+a078);
  a078=arg[5]? arg[5][22] : 0;
  a078=(a078*a007);
  a080=casadi_fabs(a007);
  a078=(a078*a080);
  a077=(a077+a078);
  a078=(a068*a017);
  a081=(a077+a078);
  a082=(a057*a070);
  a083=casadi_sq(a042);
  a084=(a082*a083);
  a081=(a081+a084);
  a085=(a082*a064);
  a081=(a081+a085);
  a085=(a048*a022);
  a085=(a085*a011);
  a081=(a081-a085);
  a085=(a058*a020);
  a081=(a081-a085);
  a086=(a065*a022);
  a086=(a086*a011);
  a081=(a081+a086);
  a086=(a069*a060);
  a081=(a081-a086);
  a086=(a066*a045);
  a087=(a086*a073);
  a081=(a081-a087);
  a087=-5.0000000000000000e-01;
  a088=arg[5]? arg[5][37] : 0;
  a087=(a087*a088);
  a089=arg[5]? arg[5][36] : 0;
  a087=(a087*a089);
  a090=arg[5]? arg[5][0] : 0;
  a087=(a087*a090);
  a091=arg[5]? arg[5][35] : 0;
  a092=(a045*a091);
  a092=(a007+a092);
  a092=(a020*a092);
  a093=arg[1]? arg[1][1] : 0;
  a094=casadi_sq(a020);
  a093=(a093*a094);
  a092=(a092-a093);
  a093=(a087*a092);
  a081=(a081+a093);
  a095=(a075*a081);
  a074=(a074+a095);
  a095=arg[5]? arg[5][43] : 0;
  a096=(a042*a051);
  a097=arg[5]? arg[5][25] : 0;
  a097=(a097*a043);
  a098=casadi_fabs(a043);
  a097=(a097*a098);
  a096=(a096+a097);
  a097=arg[5]? arg[5][32] : 0;
  a097=(a097*a020);
  a097=(a097*a017);
  a096=(a096+a097);
  a097=arg[5]? arg[5][23] : 0;
  a097=(a097*a017);
  a099=casadi_fabs(a017);
  a097=(a097*a099);
  a096=(a096+a097);
  a097=(a066*a020);
  a100=(a096+a097);
  a057=(a057*a073);
  a083=(a057*a083);
  a100=(a100+a083);
  a101=(a057*a062);
  a100=(a100+a101);
  a101=(a048*a010);
  a101=(a101*a022);
  a100=(a100-a101);
  a101=(a076*a043);
  a101=(a101*a020);
  a100=(a100-a101);
  a102=(a068*a007);
  a100=(a100-a102);
  a103=(a065*a010);
  a103=(a103*a022);
  a100=(a100+a103);
  a072=(a072*a060);
  a100=(a100-a072);
  a086=(a086*a070);
  a100=(a100-a086);
  a086=(a043*a091);
  a086=(a017-a086);
  a086=(a020*a086);
  a072=arg[1]? arg[1][0] : 0;
  a072=(a072*a094);
  a086=(a086-a072);
  a072=(a087*a086);
  a100=(a100+a072);
  a072=(a095*a100);
  a074=(a074+a072);
  a072=arg[5]? arg[5][44] : 0;
  a094=arg[5]? arg[5][40] : 0;
  a103=arg[5]? arg[5][17] : 0;
  a103=(a103*a043);
  a053=(a053*a017);
  a103=(a103+a053);
  a053=(a045*a103);
  a094=(a094-a053);
  a053=(a051*a017);
  a094=(a094-a053);
  a053=arg[5]? arg[5][18] : 0;
  a053=(a053*a045);
  a050=(a050*a007);
  a053=(a053+a050);
  a050=(a043*a053);
  a094=(a094+a050);
  a050=(a054*a007);
  a094=(a094+a050);
  a050=arg[5]? arg[5][4] : 0;
  a104=(a050*a043);
  a104=(a104*a045);
  a094=(a094+a104);
  a104=arg[5]? arg[5][30] : 0;
  a104=(a104*a042);
  a105=casadi_fabs(a042);
  a104=(a104*a105);
  a094=(a094+a104);
  a104=arg[5]? arg[5][5] : 0;
  a105=(a104*a043);
  a105=(a105*a045);
  a094=(a094-a105);
  a105=arg[5]? arg[5][11] : 0;
  a105=(a048*a105);
  a106=(a105*a022);
  a106=(a106*a011);
  a106=(a094+a106);
  a107=(a097*a070);
  a106=(a106+a107);
  a107=(a085*a073);
  a106=(a106+a107);
  a107=arg[5]? arg[5][10] : 0;
  a107=(a048*a107);
  a108=(a107*a010);
  a108=(a108*a022);
  a106=(a106-a108);
  a108=(a102*a070);
  a106=(a106-a108);
  a108=(a078*a073);
  a106=(a106-a108);
  a108=(a065*a070);
  a109=(a108*a010);
  a109=(a109*a022);
  a106=(a106+a109);
  a109=(a065*a073);
  a110=(a109*a022);
  a110=(a110*a011);
  a106=(a106-a110);
  a110=(a072*a106);
  a074=(a074+a110);
  a110=arg[5]? arg[5][45] : 0;
  a111=(a105*a014);
  a053=(a042*a053);
  a054=(a054*a020);
  a053=(a053+a054);
  a111=(a111-a053);
  a104=(a104*a042);
  a104=(a104*a045);
  a111=(a111+a104);
  a054=arg[5]? arg[5][16] : 0;
  a054=(a054*a042);
  a112=(a054*a045);
  a111=(a111+a112);
  a113=arg[5]? arg[5][28] : 0;
  a113=(a113*a043);
  a113=(a113*a098);
  a111=(a111+a113);
  a098=arg[5]? arg[5][33] : 0;
  a098=(a098*a020);
  a098=(a098*a017);
  a111=(a111+a098);
  a114=arg[5]? arg[5][26] : 0;
  a114=(a114*a017);
  a114=(a114*a099);
  a111=(a111+a114);
  a076=(a076*a020);
  a099=(a076*a017);
  a111=(a111+a099);
  a115=arg[5]? arg[5][3] : 0;
  a115=(a115*a042);
  a116=(a115*a045);
  a111=(a111-a116);
  a117=arg[5]? arg[5][9] : 0;
  a117=(a048*a117);
  a118=(a117*a010);
  a118=(a118*a022);
  a111=(a111+a118);
  a102=(a102*a060);
  a111=(a111+a102);
  a102=(a059*a073);
  a111=(a111+a102);
  a109=(a109*a014);
  a111=(a111-a109);
  a097=(a097*a060);
  a111=(a111-a097);
  a097=(a067*a073);
  a111=(a111-a097);
  a097=5.0000000000000000e-01;
  a097=(a097*a088);
  a097=(a097*a089);
  a097=(a097*a090);
  a097=(a097*a091);
  a097=(a097*a086);
  a111=(a111+a097);
  a090=(a065*a060);
  a089=(a090*a010);
  a089=(a089*a022);
  a111=(a111-a089);
  a089=(a110*a111);
  a074=(a074+a089);
  a089=arg[5]? arg[5][46] : 0;
  a103=(a042*a103);
  a051=(a051*a020);
  a103=(a103+a051);
  a051=(a115*a043);
  a051=(a103+a051);
  a088=arg[5]? arg[5][29] : 0;
  a088=(a088*a045);
  a088=(a088*a079);
  a051=(a051+a088);
  a079=arg[5]? arg[5][34] : 0;
  a079=(a079*a020);
  a079=(a079*a007);
  a051=(a051+a079);
  a109=arg[5]? arg[5][27] : 0;
  a109=(a109*a007);
  a109=(a109*a080);
  a051=(a051+a109);
  a080=(a107*a014);
  a051=(a051-a080);
  a050=(a050*a042);
  a050=(a050*a043);
  a051=(a051-a050);
  a042=(a054*a043);
  a051=(a051-a042);
  a042=(a076*a007);
  a051=(a051-a042);
  a108=(a108*a014);
  a051=(a051+a108);
  a078=(a078*a060);
  a051=(a051+a078);
  a078=(a067*a070);
  a051=(a051+a078);
  a078=(a117*a022);
  a078=(a078*a011);
  a051=(a051-a078);
  a085=(a085*a060);
  a051=(a051-a085);
  a085=(a059*a070);
  a051=(a051-a085);
  a090=(a090*a022);
  a090=(a090*a011);
  a051=(a051+a090);
  a090=(a087*a091);
  a090=(a090*a092);
  a051=(a051+a090);
  a090=(a089*a051);
  a074=(a074+a090);
  a090=(a074*a014);
  a090=(a041-a090);
  a085=arg[5]? arg[5][47] : 0;
  a078=(a085*a049);
  a108=arg[5]? arg[5][48] : 0;
  a042=(a108*a081);
  a078=(a078+a042);
  a042=arg[5]? arg[5][49] : 0;
  a080=(a042*a100);
  a078=(a078+a080);
  a080=arg[5]? arg[5][50] : 0;
  a102=(a080*a106);
  a078=(a078+a102);
  a102=arg[5]? arg[5][51] : 0;
  a118=(a102*a111);
  a078=(a078+a118);
  a118=arg[5]? arg[5][52] : 0;
  a119=(a118*a051);
  a078=(a078+a119);
  a119=(a078*a022);
  a119=(a119*a011);
  a090=(a090+a119);
  a119=arg[5]? arg[5][53] : 0;
  a049=(a119*a049);
  a120=arg[5]? arg[5][54] : 0;
  a081=(a120*a081);
  a049=(a049+a081);
  a081=arg[5]? arg[5][55] : 0;
  a100=(a081*a100);
  a049=(a049+a100);
  a100=arg[5]? arg[5][56] : 0;
  a106=(a100*a106);
  a049=(a049+a106);
  a106=arg[5]? arg[5][57] : 0;
  a111=(a106*a111);
  a049=(a049+a111);
  a111=arg[5]? arg[5][58] : 0;
  a051=(a111*a051);
  a049=(a049+a051);
  a051=(a049*a010);
  a051=(a051*a022);
  a090=(a090+a051);
  a051=(a040*a090);
  a032=(a032+a051);
  a051=arg[4]? arg[4][24] : 0;
  a121=(a028*a008);
  a122=(a020*a008);
  a122=(a122*a014);
  a121=(a121-a122);
  a030=(a030*a008);
  a121=(a121+a030);
  a030=(2.*a121);
  a123=arg[4]? arg[4][20] : 0;
  a124=(a030*a123);
  a125=arg[0]? arg[0][1] : 0;
  a126=arg[2]? arg[2][0] : 0;
  a125=(a125-a126);
  a124=(a124*a125);
  a126=(-a025);
  a126=(2.*a126);
  a127=arg[4]? arg[4][21] : 0;
  a128=(a126*a127);
  a129=arg[0]? arg[0][2] : 0;
  a130=arg[2]? arg[2][1] : 0;
  a129=(a129-a130);
  a128=(a128*a129);
  a124=(a124+a128);
  a130=(a051*a124);
  a131=(a001-a051);
  a124=(a131*a124);
  a130=(a130+a124);
  a124=arg[4]? arg[4][27] : 0;
  a132=casadi_sq(a130);
  a133=(a124+a132);
  a134=(a039*a123);
  a134=(a134*a125);
  a135=(a051*a134);
  a134=(a131*a134);
  a135=(a135+a134);
  a134=casadi_sq(a135);
  a133=(a133+a134);
  a136=(a130/a133);
  a137=(a035*a123);
  a138=(a018*a014);
  a138=(a019+a138);
  a139=(a007*a138);
  a140=(a016*a014);
  a140=(a140-a012);
  a141=(a017*a140);
  a139=(a139+a141);
  a141=(a021*a008);
  a139=(a139+a141);
  a141=casadi_sq(a139);
  a141=(a137*a141);
  a142=arg[2]? arg[2][2] : 0;
  a143=casadi_sq(a142);
  a144=(a137*a143);
  a141=(a141+a144);
  a144=(a035*a127);
  a145=casadi_sq(a031);
  a145=(a144*a145);
  a141=(a141+a145);
  a145=casadi_sq(a034);
  a146=(a144*a145);
  a141=(a141+a146);
  a146=arg[4]? arg[4][23] : 0;
  a147=(a123*a146);
  a148=casadi_sq(a125);
  a149=(a147*a148);
  a141=(a141-a149);
  a150=(a127*a146);
  a151=casadi_sq(a129);
  a152=(a150*a151);
  a141=(a141-a152);
  a153=(a035*a139);
  a153=(a153*a123);
  a154=(a153*a125);
  a141=(a141+a154);
  a155=(a035*a031);
  a155=(a155*a127);
  a156=(a155*a129);
  a141=(a141+a156);
  a157=(2.*a123);
  a158=arg[2]? arg[2][4] : 0;
  a159=(a157*a158);
  a159=(a159*a125);
  a141=(a141+a159);
  a160=(2.*a127);
  a161=(a160*a038);
  a161=(a161*a129);
  a141=(a141+a161);
  a162=4.;
  a163=(a162*a139);
  a163=(a163*a123);
  a163=(a163*a142);
  a141=(a141+a163);
  a163=(a162*a031);
  a163=(a163*a127);
  a163=(a163*a034);
  a141=(a141+a163);
  a163=arg[4]? arg[4][22] : 0;
  a153=(a153*a163);
  a153=(a153*a125);
  a141=(a141+a153);
  a155=(a155*a163);
  a155=(a155*a129);
  a141=(a141+a155);
  a155=(a157*a163);
  a155=(a155*a142);
  a155=(a155*a125);
  a141=(a141+a155);
  a155=(a160*a163);
  a155=(a155*a034);
  a155=(a155*a129);
  a141=(a141+a155);
  a141=(a051*a141);
  a155=(a123*a163);
  a153=(a155*a148);
  a164=(a127*a163);
  a165=(a164*a151);
  a153=(a153+a165);
  a154=(a154-a153);
  a154=(a154+a156);
  a156=(a157*a142);
  a156=(a156*a125);
  a154=(a154+a156);
  a156=(a160*a034);
  a156=(a156*a129);
  a154=(a154+a156);
  a154=(a131*a154);
  a141=(a141+a154);
  a154=(a136*a141);
  a154=(a154*a015);
  a154=(a154*a025);
  a154=(a154*a004);
  a154=(a154*a006);
  a032=(a032-a154);
  a032=(a005*a032);
  a154=(a015/a026);
  a156=(a034-a031);
  a165=(a136*a025);
  a165=(a141*a165);
  a156=(a156+a165);
  a156=(a006*a156);
  a165=(2.*a037);
  a166=(a038-a090);
  a166=(a165*a166);
  a156=(a156+a166);
  a166=(a154*a156);
  a166=(a027*a166);
  a032=(a032-a166);
  a166=(a003*a032);
  a167=(a132/a133);
  a167=(a001-a167);
  a167=(a167*a002);
  a167=(a167*a032);
  a166=(a166+a167);
  a167=(a130*a135);
  a167=(a167/a133);
  a167=(a167*a002);
  a168=(a121/a026);
  a168=(a168*a156);
  a156=(a142-a139);
  a136=(a136*a121);
  a169=(a135/a133);
  a170=(a169*a015);
  a136=(a136+a170);
  a136=(a141*a136);
  a156=(a156-a136);
  a156=(a004*a156);
  a136=arg[4]? arg[4][28] : 0;
  a170=(2.*a136);
  a078=(a078*a138);
  a049=(a049*a140);
  a078=(a078+a049);
  a049=(a046*a121);
  a078=(a078+a049);
  a140=(a007*a140);
  a138=(a017*a138);
  a140=(a140-a138);
  a140=(a140*a044);
  a078=(a078+a140);
  a140=(a043/a022);
  a140=(a140*a011);
  a138=(a045/a022);
  a138=(a138*a010);
  a140=(a140+a138);
  a140=(a140*a015);
  a078=(a078+a140);
  a074=(a074*a022);
  a074=(a074*a008);
  a078=(a078+a074);
  a074=(a158-a078);
  a074=(a170*a074);
  a156=(a156+a074);
  a156=(a156/a015);
  a168=(a168+a156);
  a168=(a027*a168);
  a156=(a121*a004);
  a156=(a156*a006);
  a156=(a156*a034);
  a074=(a025*a139);
  a074=(a074*a004);
  a074=(a074*a006);
  a156=(a156-a074);
  a074=(a121*a031);
  a074=(a074*a004);
  a074=(a074*a006);
  a156=(a156-a074);
  a074=(a025*a004);
  a074=(a074*a006);
  a074=(a074*a142);
  a156=(a156+a074);
  a121=(a035*a121);
  a121=(a121*a004);
  a121=(a121*a037);
  a121=(a121*a090);
  a156=(a156+a121);
  a121=(a035*a025);
  a121=(a121*a006);
  a121=(a121*a136);
  a121=(a121*a158);
  a156=(a156-a121);
  a030=(a030*a004);
  a030=(a030*a037);
  a030=(a030*a038);
  a156=(a156+a030);
  a030=(a126*a006);
  a030=(a030*a136);
  a030=(a030*a078);
  a156=(a156+a030);
  a169=(a169*a141);
  a169=(a169*a015);
  a169=(a169*a025);
  a169=(a169*a004);
  a169=(a169*a006);
  a156=(a156-a169);
  a156=(a005*a156);
  a168=(a168+a156);
  a156=(a167*a168);
  a166=(a166-a156);
  a166=(a000*a166);
  a156=arg[3]? arg[3][0] : 0;
  a132=(a156+a132);
  a132=(a132+a134);
  a130=(a130/a132);
  a169=(a130*a141);
  a166=(a166+a169);
  a169=arg[4]? arg[4][40] : 0;
  a130=(a130*a169);
  a030=arg[4]? arg[4][35] : 0;
  a078=arg[3]? arg[3][1] : 0;
  a090=casadi_sq(a166);
  a138=(a003*a168);
  a167=(a167*a032);
  a138=(a138-a167);
  a134=(a134/a133);
  a134=(a001-a134);
  a134=(a134*a002);
  a134=(a134*a168);
  a138=(a138+a134);
  a138=(a000*a138);
  a135=(a135/a132);
  a141=(a135*a141);
  a138=(a138+a141);
  a141=casadi_sq(a138);
  a090=(a090+a141);
  a090=sqrt(a090);
  a090=(a078*a090);
  a030=(a030+a090);
  a130=(a130*a030);
  a090=0.;
  a141=arg[4]? arg[4][39] : 0;
  a090=(a090<a141);
  a139=(a139-a142);
  a139=(a157*a139);
  a139=(a139*a125);
  a031=(a031-a034);
  a031=(a160*a031);
  a031=(a031*a129);
  a139=(a139+a031);
  a148=(a123*a148);
  a151=(a127*a151);
  a148=(a148+a151);
  a151=(a163*a148);
  a139=(a139+a151);
  a031=arg[3]? arg[3][2] : 0;
  a146=(a146*a031);
  a139=(a139+a146);
  a139=(a051*a139);
  a031=(a163*a031);
  a132=(a148+a031);
  a134=(a131*a132);
  a139=(a139+a134);
  a134=casadi_fabs(a139);
  a141=(a141+a134);
  a141=(a139/a141);
  a141=(a090?a141:0);
  a090=(!a090);
  a139=casadi_sign(a139);
  a090=(a090?a139:0);
  a141=(a141+a090);
  a130=(a130*a141);
  a166=(a166-a130);
  if (res[0]!=0) res[0][0]=a166;
  a135=(a135*a169);
  a135=(a135*a030);
  a135=(a135*a141);
  a138=(a138-a135);
  if (res[0]!=0) res[0][1]=a138;
  a138=arg[4]? arg[4][25] : 0;
  a135=arg[4]? arg[4][26] : 0;
  a141=casadi_sq(a125);
  a135=(a135+a141);
  a030=casadi_sq(a129);
  a135=(a135+a030);
  a138=(a138/a135);
  a138=(a138-a156);
  if (res[1]!=0) res[1][0]=a138;
  a138=arg[4]? arg[4][38] : 0;
  a135=arg[4]? arg[4][37] : 0;
  a138=(a138*a135);
  a024=(a024*a022);
  a135=(a029+a024);
  a166=(a015*a135);
  a166=(a166*a004);
  a166=(a166*a006);
  a166=(a166-a033);
  a166=(a166+a036);
  a036=(a048*a014);
  a047=(a047+a036);
  a047=(a047-a052);
  a047=(a047+a055);
  a047=(a047+a056);
  a047=(a047+a059);
  a047=(a047+a063);
  a061=(a061*a064);
  a047=(a047+a061);
  a061=(a065*a014);
  a047=(a047-a061);
  a047=(a047-a067);
  a047=(a047-a071);
  a071=(a068*a045);
  a061=(a071*a073);
  a047=(a047-a061);
  a013=(a013*a047);
  a061=(a068*a017);
  a077=(a077+a061);
  a077=(a077+a084);
  a082=(a082*a064);
  a077=(a077+a082);
  a082=(a048*a022);
  a082=(a082*a011);
  a077=(a077-a082);
  a058=(a058*a020);
  a077=(a077-a058);
  a082=(a065*a022);
  a082=(a082*a011);
  a077=(a077+a082);
  a069=(a069*a060);
  a077=(a077-a069);
  a045=(a066*a045);
  a069=(a045*a073);
  a077=(a077-a069);
  a077=(a077+a093);
  a075=(a075*a077);
  a013=(a013+a075);
  a066=(a066*a020);
  a096=(a096+a066);
  a096=(a096+a083);
  a057=(a057*a062);
  a096=(a096+a057);
  a048=(a048*a010);
  a048=(a048*a022);
  a096=(a096-a048);
  a096=(a096-a101);
  a068=(a068*a007);
  a096=(a096-a068);
  a101=(a065*a010);
  a101=(a101*a022);
  a096=(a096+a101);
  a071=(a071*a060);
  a096=(a096-a071);
  a045=(a045*a070);
  a096=(a096-a045);
  a086=(a087*a086);
  a096=(a096+a086);
  a095=(a095*a096);
  a013=(a013+a095);
  a095=(a105*a022);
  a095=(a095*a011);
  a094=(a094+a095);
  a095=(a066*a070);
  a094=(a094+a095);
  a095=(a058*a073);
  a094=(a094+a095);
  a095=(a107*a010);
  a095=(a095*a022);
  a094=(a094-a095);
  a095=(a068*a070);
  a094=(a094-a095);
  a095=(a061*a073);
  a094=(a094-a095);
  a095=(a065*a070);
  a086=(a095*a010);
  a086=(a086*a022);
  a094=(a094+a086);
  a086=(a065*a073);
  a045=(a086*a022);
  a045=(a045*a011);
  a094=(a094-a045);
  a072=(a072*a094);
  a013=(a013+a072);
  a105=(a105*a014);
  a105=(a105-a053);
  a105=(a105+a104);
  a105=(a105+a112);
  a105=(a105+a113);
  a105=(a105+a098);
  a105=(a105+a114);
  a105=(a105+a099);
  a105=(a105-a116);
  a116=(a117*a010);
  a116=(a116*a022);
  a105=(a105+a116);
  a068=(a068*a060);
  a105=(a105+a068);
  a068=(a059*a073);
  a105=(a105+a068);
  a086=(a086*a014);
  a105=(a105-a086);
  a066=(a066*a060);
  a105=(a105-a066);
  a073=(a067*a073);
  a105=(a105-a073);
  a105=(a105+a097);
  a065=(a065*a060);
  a097=(a065*a010);
  a097=(a097*a022);
  a105=(a105-a097);
  a110=(a110*a105);
  a013=(a013+a110);
  a115=(a115*a043);
  a103=(a103+a115);
  a103=(a103+a088);
  a103=(a103+a079);
  a103=(a103+a109);
  a107=(a107*a014);
  a103=(a103-a107);
  a103=(a103-a050);
  a054=(a054*a043);
  a103=(a103-a054);
  a076=(a076*a007);
  a103=(a103-a076);
  a095=(a095*a014);
  a103=(a103+a095);
  a061=(a061*a060);
  a103=(a103+a061);
  a067=(a067*a070);
  a103=(a103+a067);
  a117=(a117*a022);
  a117=(a117*a011);
  a103=(a103-a117);
  a058=(a058*a060);
  a103=(a103-a058);
  a059=(a059*a070);
  a103=(a103-a059);
  a065=(a065*a022);
  a065=(a065*a011);
  a103=(a103+a065);
  a087=(a087*a091);
  a087=(a087*a092);
  a103=(a103+a087);
  a089=(a089*a103);
  a013=(a013+a089);
  a089=(a013*a014);
  a041=(a041-a089);
  a085=(a085*a047);
  a108=(a108*a077);
  a085=(a085+a108);
  a042=(a042*a096);
  a085=(a085+a042);
  a080=(a080*a094);
  a085=(a085+a080);
  a102=(a102*a105);
  a085=(a085+a102);
  a118=(a118*a103);
  a085=(a085+a118);
  a118=(a085*a022);
  a118=(a118*a011);
  a041=(a041+a118);
  a119=(a119*a047);
  a120=(a120*a077);
  a119=(a119+a120);
  a081=(a081*a096);
  a119=(a119+a081);
  a100=(a100*a094);
  a119=(a119+a100);
  a106=(a106*a105);
  a119=(a119+a106);
  a111=(a111*a103);
  a119=(a119+a111);
  a111=(a119*a010);
  a111=(a111*a022);
  a041=(a041+a111);
  a040=(a040*a041);
  a166=(a166+a040);
  a028=(a028*a008);
  a028=(a028-a122);
  a024=(a024*a008);
  a028=(a028+a024);
  a024=(2.*a028);
  a040=(a024*a123);
  a040=(a040*a125);
  a040=(a040+a128);
  a128=(a051*a040);
  a040=(a131*a040);
  a128=(a128+a040);
  a040=casadi_sq(a128);
  a124=(a124+a040);
  a039=(a039*a123);
  a039=(a039*a125);
  a111=(a051*a039);
  a039=(a131*a039);
  a111=(a111+a039);
  a039=casadi_sq(a111);
  a124=(a124+a039);
  a103=(a128/a124);
  a018=(a018*a014);
  a019=(a019+a018);
  a018=(a007*a019);
  a016=(a016*a014);
  a016=(a016-a012);
  a012=(a017*a016);
  a018=(a018+a012);
  a021=(a021*a008);
  a018=(a018+a021);
  a021=casadi_sq(a018);
  a021=(a137*a021);
  a012=(a137*a143);
  a021=(a021+a012);
  a012=casadi_sq(a135);
  a012=(a144*a012);
  a021=(a021+a012);
  a012=(a144*a145);
  a021=(a021+a012);
  a147=(a147*a141);
  a021=(a021-a147);
  a150=(a150*a030);
  a021=(a021-a150);
  a150=(a035*a018);
  a150=(a150*a123);
  a147=(a150*a125);
  a021=(a021+a147);
  a012=(a035*a135);
  a012=(a012*a127);
  a106=(a012*a129);
  a021=(a021+a106);
  a021=(a021+a159);
  a021=(a021+a161);
  a105=(a162*a018);
  a105=(a105*a123);
  a105=(a105*a142);
  a021=(a021+a105);
  a105=(a162*a135);
  a105=(a105*a127);
  a105=(a105*a034);
  a021=(a021+a105);
  a150=(a150*a163);
  a150=(a150*a125);
  a021=(a021+a150);
  a012=(a012*a163);
  a012=(a012*a129);
  a021=(a021+a012);
  a012=(a157*a163);
  a012=(a012*a142);
  a012=(a012*a125);
  a021=(a021+a012);
  a012=(a160*a163);
  a012=(a012*a034);
  a012=(a012*a129);
  a021=(a021+a012);
  a021=(a051*a021);
  a155=(a155*a141);
  a164=(a164*a030);
  a155=(a155+a164);
  a147=(a147-a155);
  a147=(a147+a106);
  a106=(a157*a142);
  a106=(a106*a125);
  a147=(a147+a106);
  a106=(a160*a034);
  a106=(a106*a129);
  a147=(a147+a106);
  a147=(a131*a147);
  a021=(a021+a147);
  a147=(a103*a021);
  a147=(a147*a015);
  a147=(a147*a025);
  a147=(a147*a004);
  a147=(a147*a006);
  a166=(a166-a147);
  a166=(a005*a166);
  a147=(a034-a135);
  a106=(a103*a025);
  a106=(a021*a106);
  a147=(a147+a106);
  a147=(a006*a147);
  a106=(a038-a041);
  a165=(a165*a106);
  a147=(a147+a165);
  a154=(a154*a147);
  a154=(a027*a154);
  a166=(a166-a154);
  a154=(a003*a166);
  a165=(a040/a124);
  a165=(a001-a165);
  a165=(a165*a002);
  a165=(a165*a166);
  a154=(a154+a165);
  a165=(a128*a111);
  a165=(a165/a124);
  a165=(a165*a002);
  a026=(a028/a026);
  a026=(a026*a147);
  a147=(a142-a018);
  a103=(a103*a028);
  a106=(a111/a124);
  a155=(a106*a015);
  a103=(a103+a155);
  a103=(a021*a103);
  a147=(a147-a103);
  a147=(a004*a147);
  a085=(a085*a019);
  a119=(a119*a016);
  a085=(a085+a119);
  a046=(a046*a028);
  a085=(a085+a046);
  a016=(a007*a016);
  a019=(a017*a019);
  a016=(a016-a019);
  a016=(a016*a044);
  a085=(a085+a016);
  a085=(a085+a140);
  a013=(a013*a022);
  a013=(a013*a008);
  a085=(a085+a013);
  a158=(a158-a085);
  a170=(a170*a158);
  a147=(a147+a170);
  a147=(a147/a015);
  a026=(a026+a147);
  a027=(a027*a026);
  a026=(a028*a004);
  a026=(a026*a006);
  a026=(a026*a034);
  a147=(a025*a018);
  a147=(a147*a004);
  a147=(a147*a006);
  a026=(a026-a147);
  a147=(a028*a135);
  a147=(a147*a004);
  a147=(a147*a006);
  a026=(a026-a147);
  a026=(a026+a074);
  a028=(a035*a028);
  a028=(a028*a004);
  a028=(a028*a037);
  a028=(a028*a041);
  a026=(a026+a028);
  a026=(a026-a121);
  a024=(a024*a004);
  a024=(a024*a037);
  a024=(a024*a038);
  a026=(a026+a024);
  a126=(a126*a006);
  a126=(a126*a136);
  a126=(a126*a085);
  a026=(a026+a126);
  a106=(a106*a021);
  a106=(a106*a015);
  a106=(a106*a025);
  a106=(a106*a004);
  a106=(a106*a006);
  a026=(a026-a106);
  a005=(a005*a026);
  a027=(a027+a005);
  a005=(a165*a027);
  a154=(a154-a005);
  a154=(a000*a154);
  a040=(a156+a040);
  a040=(a040+a039);
  a128=(a128/a040);
  a128=(a128*a021);
  a154=(a154+a128);
  a154=casadi_sq(a154);
  a003=(a003*a027);
  a165=(a165*a166);
  a003=(a003-a165);
  a039=(a039/a124);
  a039=(a001-a039);
  a039=(a039*a002);
  a039=(a039*a027);
  a003=(a003+a039);
  a000=(a000*a003);
  a111=(a111/a040);
  a111=(a111*a021);
  a000=(a000+a111);
  a000=casadi_sq(a000);
  a154=(a154+a000);
  a154=sqrt(a154);
  a138=(a138*a154);
  a018=(a018-a142);
  a018=(a157*a018);
  a018=(a018*a125);
  a135=(a135-a034);
  a135=(a160*a135);
  a135=(a135*a129);
  a018=(a018+a135);
  a141=(a123*a141);
  a030=(a127*a030);
  a141=(a141+a030);
  a030=(a163*a141);
  a018=(a018+a030);
  a018=(a018+a146);
  a018=(a051*a018);
  a031=(a141+a031);
  a031=(a131*a031);
  a018=(a018+a031);
  a018=casadi_fabs(a018);
  a138=(a138*a018);
  a018=arg[4]? arg[4][36] : 0;
  a078=(a078*a018);
  a138=(a138-a078);
  a169=(a169*a138);
  if (res[1]!=0) res[1][1]=a169;
  if (res[1]!=0) res[1][2]=a141;
  a141=(2.*a123);
  a169=(a010*a009);
  a138=(a011*a008);
  a138=(a138*a014);
  a169=(a169+a138);
  a169=(a007*a169);
  a138=(a010*a008);
  a138=(a138*a014);
  a009=(a009*a011);
  a138=(a138-a009);
  a138=(a017*a138);
  a169=(a169+a138);
  a020=(a020*a022);
  a020=(a020*a008);
  a169=(a169+a020);
  a020=(a169-a142);
  a141=(a141*a020);
  a141=(a141*a125);
  a020=(2.*a127);
  a138=(a017*a010);
  a138=(a138*a022);
  a029=(a029+a138);
  a138=(a029-a034);
  a020=(a020*a138);
  a020=(a020*a129);
  a141=(a141+a020);
  a141=(a141+a151);
  a141=(a141+a146);
  a141=(a051*a141);
  a001=(a001-a051);
  a001=(a001*a132);
  a141=(a141+a001);
  if (res[2]!=0) res[2][0]=a141;
  if (res[3]!=0) res[3][0]=a148;
  a007=(a007*a022);
  a007=(a007*a011);
  a007=(a007*a008);
  a007=(a007-a122);
  a017=(a017*a010);
  a022=(a017*a022);
  a022=(a022*a008);
  a007=(a007+a022);
  a007=(2.*a007);
  a007=(a007*a123);
  a007=(a007*a125);
  a022=(a017*a014);
  a022=(a023+a022);
  a022=(-a022);
  a022=(2.*a022);
  a022=(a022*a127);
  a022=(a022*a129);
  a022=(a007+a022);
  a008=(a051*a022);
  a022=(a131*a022);
  a008=(a008+a022);
  if (res[4]!=0) res[4][0]=a008;
  a015=(2.*a015);
  a015=(a015*a123);
  a015=(a015*a125);
  a008=(a051*a015);
  a015=(a131*a015);
  a008=(a008+a015);
  if (res[4]!=0) res[4][1]=a008;
  a015=casadi_sq(a169);
  a015=(a137*a015);
  a137=(a137*a143);
  a015=(a015+a137);
  a137=casadi_sq(a029);
  a137=(a144*a137);
  a015=(a015+a137);
  a144=(a144*a145);
  a015=(a015+a144);
  a015=(a015-a149);
  a015=(a015-a152);
  a152=(a035*a169);
  a152=(a152*a123);
  a149=(a152*a125);
  a015=(a015+a149);
  a035=(a035*a029);
  a035=(a035*a127);
  a144=(a035*a129);
  a015=(a015+a144);
  a015=(a015+a159);
  a015=(a015+a161);
  a169=(a162*a169);
  a169=(a169*a123);
  a169=(a169*a142);
  a015=(a015+a169);
  a162=(a162*a029);
  a162=(a162*a127);
  a162=(a162*a034);
  a015=(a015+a162);
  a152=(a152*a163);
  a152=(a152*a125);
  a015=(a015+a152);
  a035=(a035*a163);
  a035=(a035*a129);
  a015=(a015+a035);
  a035=(a157*a163);
  a035=(a035*a142);
  a035=(a035*a125);
  a015=(a015+a035);
  a163=(a160*a163);
  a163=(a163*a034);
  a163=(a163*a129);
  a015=(a015+a163);
  a015=(a051*a015);
  a149=(a149-a153);
  a149=(a149+a144);
  a157=(a157*a142);
  a157=(a157*a125);
  a149=(a149+a157);
  a160=(a160*a034);
  a160=(a160*a129);
  a149=(a149+a160);
  a149=(a131*a149);
  a015=(a015+a149);
  if (res[5]!=0) res[5][0]=a015;
  a017=(a017*a014);
  a023=(a023+a017);
  a023=(-a023);
  a023=(2.*a023);
  a023=(a023*a127);
  a023=(a023*a129);
  a007=(a007+a023);
  a051=(a051*a007);
  a131=(a131*a007);
  a051=(a051+a131);
  a051=casadi_sq(a051);
  a156=(a156+a051);
  a008=casadi_sq(a008);
  a156=(a156+a008);
  a051=(a051/a156);
  a008=(a008/a156);
  a051=(a051+a008);
  if (res[6]!=0) res[6][0]=a051;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_outer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_outer_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_outer_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_outer_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_outer_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_outer_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_outer_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_outer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_outer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "delta";
    case 2: return "ref";
    case 3: return "cs";
    case 4: return "gains";
    case 5: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_outer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "cs_dot";
    case 2: return "s";
    case 3: return "xi";
    case 4: return "A";
    case 5: return "B";
    case 6: return "delta_scale";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_outer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s5;
    case 3: return casadi_s8;
    case 4: return casadi_s0;
    case 5: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_outer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s8;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_outer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_outer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_sample_agdi:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172, a173, a174, a175, a176, a177, a178, a179;
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  casadi_real a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203;
  casadi_real a204, a205, a206, a207, a208;
  a000=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a000;
  a000=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a000;
  a001=arg[0]? arg[0][2] : 0;
  if (res[0]!=0) res[0][2]=a001;
  a002=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][3]=a002;
  a003=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][4]=a003;
  a004=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][5]=a004;
  a005=arg[0]? arg[0][6] : 0;
  if (res[0]!=0) res[0][6]=a005;
  a006=arg[0]? arg[0][7] : 0;
  if (res[0]!=0) res[0][7]=a006;
  a007=arg[0]? arg[0][8] : 0;
  if (res[0]!=0) res[0][8]=a007;
  a008=arg[0]? arg[0][9] : 0;
  if (res[0]!=0) res[0][9]=a008;
  a009=arg[0]? arg[0][10] : 0;
  if (res[0]!=0) res[0][10]=a009;
  a010=arg[0]? arg[0][11] : 0;
  if (res[0]!=0) res[0][11]=a010;
  a011=arg[0]? arg[0][12] : 0;
  if (res[0]!=0) res[0][12]=a011;
  a012=arg[0]? arg[0][13] : 0;
  if (res[0]!=0) res[0][13]=a012;
  a013=arg[3]? arg[3][1] : 0;
  a014=5.0000000000000000e-01;
  a015=arg[4]? arg[4][37] : 0;
  a016=(a014*a015);
  a017=arg[4]? arg[4][67] : 0;
  a018=(a016*a017);
  a019=arg[4]? arg[4][36] : 0;
  a018=(a018*a019);
  a020=arg[4]? arg[4][0] : 0;
  a018=(a018*a020);
  a021=arg[0]? arg[0][33] : 0;
  a022=sin(a003);
  a023=(a021*a022);
  a024=(a005+a023);
  a025=arg[0]? arg[0][32] : 0;
  a026=cos(a003);
  a027=(a025*a026);
  a028=sin(a004);
  a027=(a027*a028);
  a024=(a024-a027);
  a029=arg[0]? arg[0][31] : 0;
  a030=cos(a004);
  a031=(a029*a030);
  a031=(a031*a026);
  a024=(a024-a031);
  a032=casadi_sq(a024);
  a018=(a018*a032);
  a033=-5.0000000000000000e-01;
  a015=(a033*a015);
  a034=arg[4]? arg[4][69] : 0;
  a035=(a015*a034);
  a035=(a035*a019);
  a035=(a035*a020);
  a036=arg[4]? arg[4][35] : 0;
  a035=(a035*a036);
  a035=(a035*a032);
  a018=(a018+a035);
  a035=cos(a002);
  a037=(a018*a035);
  a038=arg[4]? arg[4][73] : 0;
  a039=(a016*a038);
  a039=(a039*a019);
  a039=(a039*a020);
  a039=(a039*a032);
  a040=arg[4]? arg[4][75] : 0;
  a041=(a015*a040);
  a041=(a041*a019);
  a041=(a041*a020);
  a041=(a041*a036);
  a041=(a041*a032);
  a039=(a039+a041);
  a002=sin(a002);
  a041=(a039*a002);
  a037=(a037-a041);
  a041=arg[0]? arg[0][34] : 0;
  a018=(a018/a026);
  a018=(a018*a002);
  a039=(a039/a026);
  a039=(a039*a035);
  a018=(a018+a039);
  a039=casadi_sq(a018);
  a042=(a041+a039);
  a043=arg[4]? arg[4][66] : 0;
  a044=(a016*a043);
  a044=(a044*a019);
  a044=(a044*a020);
  a044=(a044*a032);
  a045=arg[4]? arg[4][70] : 0;
  a046=(a016*a045);
  a046=(a046*a019);
  a046=(a046*a020);
  a046=(a046*a036);
  a046=(a046*a032);
  a044=(a044+a046);
  a046=(a044/a026);
  a046=(a046*a002);
  a047=arg[4]? arg[4][72] : 0;
  a048=(a016*a047);
  a048=(a048*a019);
  a048=(a048*a020);
  a048=(a048*a032);
  a049=arg[4]? arg[4][76] : 0;
  a050=(a016*a049);
  a050=(a050*a019);
  a050=(a050*a020);
  a050=(a050*a036);
  a050=(a050*a032);
  a048=(a048+a050);
  a050=(a048/a026);
  a050=(a050*a035);
  a046=(a046+a050);
  a050=casadi_sq(a046);
  a042=(a042+a050);
  a051=(a037*a042);
  a052=(a037*a018);
  a044=(a044*a035);
  a048=(a048*a002);
  a044=(a044-a048);
  a048=(a044*a046);
  a052=(a052+a048);
  a048=(a018*a052);
  a051=(a051-a048);
  a048=casadi_sq(a041);
  a053=casadi_sq(a037);
  a054=(a041*a053);
  a048=(a048+a054);
  a054=casadi_sq(a044);
  a055=(a041*a054);
  a048=(a048+a055);
  a055=(a041*a039);
  a048=(a048+a055);
  a055=(a041*a050);
  a048=(a048+a055);
  a050=(a053*a050);
  a048=(a048+a050);
  a039=(a054*a039);
  a048=(a048+a039);
  a039=-2.;
  a039=(a039*a037);
  a039=(a039*a044);
  a039=(a039*a018);
  a039=(a039*a046);
  a048=(a048+a039);
  a039=(a051/a048);
  a050=arg[2]? arg[2][68] : 0;
  a055=casadi_sq(a050);
  a056=arg[3]? arg[3][4] : 0;
  a057=(-a056);
  a058=arg[3]? arg[3][6] : 0;
  a059=1.;
  a060=arg[2]? arg[2][66] : 0;
  a061=(a059-a060);
  a062=(a035*a030);
  a063=(a002*a028);
  a064=(a063*a022);
  a064=(a062+a064);
  a065=(a025*a064);
  a066=(a006-a065);
  a067=(a030*a002);
  a068=(a067*a022);
  a069=(a035*a028);
  a068=(a068-a069);
  a070=(a029*a068);
  a066=(a066-a070);
  a071=(a021*a026);
  a071=(a071*a002);
  a066=(a066-a071);
  a072=(a066*a026);
  a072=(a072*a002);
  a072=(a072*a028);
  a073=(a024*a028);
  a073=(a073*a022);
  a072=(a072-a073);
  a069=(a069*a022);
  a073=(a069-a067);
  a074=(a025*a073);
  a075=(a007-a074);
  a062=(a062*a022);
  a063=(a063+a062);
  a062=(a029*a063);
  a075=(a075-a062);
  a076=(a021*a035);
  a076=(a076*a026);
  a075=(a075-a076);
  a077=(a075*a035);
  a078=(a077*a026);
  a078=(a078*a028);
  a072=(a072+a078);
  a072=(a061*a072);
  a078=(a060*a024);
  a079=(a078*a028);
  a079=(a079*a022);
  a072=(a072-a079);
  a079=arg[0]? arg[0][37] : 0;
  a080=(a024*a026);
  a081=(a066*a002);
  a081=(a081*a022);
  a081=(a080+a081);
  a077=(a077*a022);
  a081=(a081+a077);
  a081=(a061*a081);
  a077=(a078*a026);
  a081=(a081+a077);
  a077=casadi_sq(a081);
  a082=(a079+a077);
  a083=(a072*a082);
  a084=(a072*a081);
  a085=(a081*a084);
  a083=(a083-a085);
  a085=casadi_sq(a079);
  a086=casadi_sq(a072);
  a087=(a079*a086);
  a085=(a085+a087);
  a087=(a063*a075);
  a088=(a068*a066);
  a087=(a087+a088);
  a088=(a024*a030);
  a088=(a088*a026);
  a087=(a087+a088);
  a087=(a061*a087);
  a078=(a078*a030);
  a078=(a078*a026);
  a087=(a087+a078);
  a078=casadi_sq(a087);
  a088=(a079*a078);
  a085=(a085+a088);
  a088=(a079*a077);
  a085=(a085+a088);
  a077=(a078*a077);
  a085=(a085+a077);
  a077=(a083/a085);
  a080=(a080*a028);
  a080=(a025+a080);
  a080=(a060*a080);
  a088=(a025-a080);
  a089=(a006*a064);
  a090=(a007*a073);
  a089=(a089+a090);
  a090=(a005*a026);
  a090=(a090*a028);
  a089=(a089+a090);
  a089=(a061*a089);
  a088=(a088-a089);
  a090=casadi_sq(a066);
  a090=(a032+a090);
  a091=casadi_sq(a075);
  a090=(a090+a091);
  a091=sqrt(a090);
  a092=arg[3]? arg[3][5] : 0;
  a093=sin(a092);
  a094=(a091*a093);
  a095=arg[1]? arg[1][2] : 0;
  a096=(a095-a025);
  a097=arg[2]? arg[2][56] : 0;
  a098=arg[1]? arg[1][0] : 0;
  a000=(a000-a098);
  a098=(a097*a000);
  a099=(a096-a098);
  a100=(-a094);
  a099=casadi_fmax(a099,a100);
  a099=casadi_fmin(a094,a099);
  a088=(a088+a099);
  a099=arg[2]? arg[2][64] : 0;
  a100=arg[0]? arg[0][42] : 0;
  a101=arg[2]? arg[2][59] : 0;
  a102=(a100+a101);
  a103=(a099*a102);
  a104=-1.;
  a105=arg[2]? arg[2][60] : 0;
  a106=(a105/a102);
  a107=arg[0]? arg[0][38] : 0;
  a108=(a107*a097);
  a108=(a000+a108);
  a106=(a106*a108);
  a106=casadi_fmax(a104,a106);
  a106=casadi_fmin(a059,a106);
  a103=(a103*a106);
  a088=(a088-a103);
  a103=(a077*a088);
  a106=(a072*a084);
  a086=(a079+a086);
  a086=(a086+a078);
  a086=(a081*a086);
  a106=(a106-a086);
  a086=(a106/a085);
  a078=(a024*a022);
  a078=(a021-a078);
  a060=(a060*a078);
  a078=(a021-a060);
  a109=(a006*a026);
  a109=(a109*a002);
  a110=(a005*a022);
  a109=(a109-a110);
  a110=(a007*a035);
  a110=(a110*a026);
  a109=(a109+a110);
  a061=(a061*a109);
  a078=(a078-a061);
  a109=sin(a056);
  a091=(a091*a109);
  a109=arg[1]? arg[1][3] : 0;
  a110=(a109-a021);
  a111=arg[1]? arg[1][1] : 0;
  a001=(a001-a111);
  a111=(a097*a001);
  a110=(a110-a111);
  a112=(-a091);
  a110=casadi_fmax(a110,a112);
  a110=casadi_fmin(a091,a110);
  a078=(a078+a110);
  a110=arg[0]? arg[0][43] : 0;
  a112=(a110+a101);
  a113=(a099*a112);
  a114=(a105/a112);
  a115=arg[0]? arg[0][39] : 0;
  a116=(a115*a097);
  a116=(a001+a116);
  a114=(a114*a116);
  a114=casadi_fmax(a104,a114);
  a114=casadi_fmin(a059,a114);
  a113=(a113*a114);
  a078=(a078-a113);
  a113=(a086*a078);
  a103=(a103+a113);
  a113=(-a058);
  a103=casadi_fmax(a103,a113);
  a058=casadi_fmin(a058,a103);
  a103=(a003+a058);
  a057=casadi_fmax(a057,a103);
  a057=casadi_fmin(a056,a057);
  a113=arg[0]? arg[0][16] : 0;
  a114=(a057-a113);
  a114=(a055*a114);
  a050=(2.*a050);
  a117=arg[2]? arg[2][69] : 0;
  a050=(a050*a117);
  a103=casadi_fabs(a103);
  a103=(a103<=a056);
  a056=arg[2]? arg[2][67] : 0;
  a117=(a025-a095);
  a117=(a117+a098);
  a117=casadi_fabs(a117);
  a117=(a117<=a094);
  a094=arg[1]? arg[1][4] : 0;
  a080=(a080-a095);
  a080=(a080+a089);
  a080=(a097*a080);
  a094=(a094-a080);
  a077=(a077*a094);
  a077=(a117?a077:0);
  a080=(a021-a109);
  a080=(a080+a111);
  a080=casadi_fabs(a080);
  a080=(a080<=a091);
  a091=arg[1]? arg[1][5] : 0;
  a060=(a060-a109);
  a060=(a060+a061);
  a097=(a097*a060);
  a091=(a091-a097);
  a086=(a086*a091);
  a086=(a080?a086:0);
  a077=(a077+a086);
  a077=(a056*a077);
  a103=(a103?a077:0);
  a077=arg[0]? arg[0][18] : 0;
  a103=(a103-a077);
  a103=(a050*a103);
  a114=(a114+a103);
  a103=arg[4]? arg[4][71] : 0;
  a086=arg[4]? arg[4][38] : 0;
  a097=arg[4]? arg[4][12] : 0;
  a060=(a097*a022);
  a086=(a086+a060);
  a060=arg[4]? arg[4][20] : 0;
  a061=(a060*a010);
  a109=arg[4]? arg[4][14] : 0;
  a111=arg[2]? arg[2][55] : 0;
  a089=(a109*a111);
  a089=(a089*a066);
  a089=(a061+a089);
  a095=(a010*a089);
  a095=(a086-a095);
  a098=arg[4]? arg[4][13] : 0;
  a118=(a065+a070);
  a118=(a118+a071);
  a119=(a010*a118);
  a120=(a074+a062);
  a120=(a120+a076);
  a121=(a009*a120);
  a119=(a119-a121);
  a119=(a098*a119);
  a095=(a095-a119);
  a121=arg[4]? arg[4][19] : 0;
  a122=(a121*a009);
  a123=arg[4]? arg[4][15] : 0;
  a124=(a123*a111);
  a124=(a124*a075);
  a124=(a122+a124);
  a125=(a009*a124);
  a095=(a095+a125);
  a125=arg[4]? arg[4][21] : 0;
  a125=(a125*a024);
  a126=casadi_fabs(a024);
  a125=(a125*a126);
  a095=(a095+a125);
  a126=arg[4]? arg[4][2] : 0;
  a127=(a126*a010);
  a128=(a127*a006);
  a095=(a095+a128);
  a129=arg[4]? arg[4][6] : 0;
  a130=(a126*a129);
  a131=casadi_sq(a009);
  a132=(a130*a131);
  a095=(a095+a132);
  a133=casadi_sq(a010);
  a130=(a130*a133);
  a095=(a095+a130);
  a134=arg[4]? arg[4][1] : 0;
  a134=(a134*a126);
  a135=(a134*a022);
  a095=(a095-a135);
  a136=(a126*a009);
  a137=(a136*a007);
  a095=(a095-a137);
  a138=(a126*a008);
  a139=(a138*a009);
  a140=arg[4]? arg[4][7] : 0;
  a141=(a139*a140);
  a095=(a095-a141);
  a142=(a138*a010);
  a143=arg[4]? arg[4][8] : 0;
  a144=(a142*a143);
  a095=(a095-a144);
  a103=(a103*a095);
  a145=(a098*a010);
  a145=(a145*a024);
  a146=(a008*a124);
  a120=(a008*a120);
  a027=(a027-a023);
  a027=(a027+a031);
  a031=(a010*a027);
  a120=(a120-a031);
  a031=(a109*a120);
  a146=(a146+a031);
  a146=(a145-a146);
  a023=arg[4]? arg[4][24] : 0;
  a023=(a023*a010);
  a147=casadi_fabs(a010);
  a023=(a023*a147);
  a146=(a146+a023);
  a148=(a138*a007);
  a146=(a146+a148);
  a149=(a126*a140);
  a150=casadi_sq(a008);
  a151=(a149*a150);
  a146=(a146+a151);
  a149=(a149*a133);
  a146=(a146+a149);
  a152=(a097*a026);
  a152=(a152*a002);
  a146=(a146-a152);
  a127=(a127*a005);
  a146=(a146-a127);
  a153=arg[4]? arg[4][31] : 0;
  a154=(a153*a111);
  a154=(a154*a024);
  a154=(a154*a066);
  a146=(a146+a154);
  a154=arg[4]? arg[4][22] : 0;
  a155=(a154*a111);
  a155=(a155*a066);
  a156=(a065-a006);
  a156=(a156+a070);
  a156=(a156+a071);
  a157=(a111*a156);
  a157=casadi_fabs(a157);
  a155=(a155*a157);
  a146=(a146+a155);
  a155=(a134*a026);
  a155=(a155*a002);
  a146=(a146+a155);
  a139=(a139*a129);
  a146=(a146-a139);
  a158=(a136*a010);
  a159=(a158*a143);
  a146=(a146-a159);
  a015=(a015*a019);
  a015=(a015*a020);
  a160=(a111*a066);
  a161=(a010*a036);
  a160=(a160+a161);
  a162=(a015*a160);
  a162=(a162*a024);
  a146=(a146+a162);
  a047=(a047*a146);
  a103=(a103+a047);
  a047=(a008*a089);
  a027=(a009*a027);
  a118=(a008*a118);
  a027=(a027-a118);
  a118=(a123*a027);
  a047=(a047-a118);
  a162=arg[4]? arg[4][25] : 0;
  a162=(a162*a009);
  a163=casadi_fabs(a009);
  a162=(a162*a163);
  a047=(a047+a162);
  a136=(a136*a005);
  a047=(a047+a136);
  a126=(a126*a143);
  a150=(a126*a150);
  a047=(a047+a150);
  a126=(a126*a131);
  a047=(a047+a126);
  a164=(a097*a035);
  a164=(a164*a026);
  a047=(a047-a164);
  a165=(a098*a009);
  a165=(a165*a024);
  a047=(a047-a165);
  a138=(a138*a006);
  a047=(a047-a138);
  a166=arg[4]? arg[4][32] : 0;
  a167=(a166*a111);
  a167=(a167*a024);
  a167=(a167*a075);
  a047=(a047+a167);
  a167=arg[4]? arg[4][23] : 0;
  a168=(a167*a111);
  a168=(a168*a075);
  a169=(a062-a007);
  a067=(a067-a069);
  a067=(a025*a067);
  a169=(a169-a067);
  a169=(a169+a076);
  a067=(a111*a169);
  a067=casadi_fabs(a067);
  a168=(a168*a067);
  a047=(a047+a168);
  a168=(a134*a035);
  a168=(a168*a026);
  a047=(a047+a168);
  a142=(a142*a129);
  a047=(a047-a142);
  a158=(a158*a140);
  a047=(a047-a158);
  a069=(a111*a075);
  a170=(a009*a036);
  a069=(a069-a170);
  a171=(a015*a069);
  a171=(a171*a024);
  a047=(a047+a171);
  a038=(a038*a047);
  a103=(a103+a038);
  a038=arg[4]? arg[4][74] : 0;
  a171=arg[4]? arg[4][40] : 0;
  a172=arg[4]? arg[4][17] : 0;
  a172=(a172*a009);
  a173=(a121*a111);
  a173=(a173*a075);
  a173=(a172+a173);
  a174=(a010*a173);
  a174=(a171-a174);
  a175=arg[4]? arg[4][18] : 0;
  a175=(a175*a010);
  a176=(a060*a111);
  a176=(a176*a066);
  a176=(a175+a176);
  a177=(a009*a176);
  a174=(a174+a177);
  a177=arg[4]? arg[4][4] : 0;
  a178=(a177*a009);
  a178=(a178*a010);
  a174=(a174+a178);
  a179=arg[4]? arg[4][30] : 0;
  a179=(a179*a008);
  a180=casadi_fabs(a008);
  a179=(a179*a180);
  a174=(a174+a179);
  a180=(a111*a089);
  a180=(a180*a075);
  a174=(a174-a180);
  a180=arg[4]? arg[4][5] : 0;
  a181=(a180*a009);
  a181=(a181*a010);
  a174=(a174-a181);
  a182=(a111*a124);
  a182=(a182*a066);
  a174=(a174+a182);
  a182=arg[4]? arg[4][11] : 0;
  a182=(a097*a182);
  a183=(a182*a026);
  a183=(a183*a002);
  a174=(a174+a183);
  a184=(a136*a140);
  a174=(a174+a184);
  a185=(a127*a143);
  a174=(a174+a185);
  a186=arg[4]? arg[4][10] : 0;
  a186=(a097*a186);
  a187=(a186*a035);
  a187=(a187*a026);
  a174=(a174-a187);
  a188=(a138*a140);
  a174=(a174-a188);
  a189=(a148*a143);
  a174=(a174-a189);
  a190=(a134*a140);
  a191=(a190*a035);
  a191=(a191*a026);
  a174=(a174+a191);
  a192=(a134*a143);
  a193=(a192*a026);
  a193=(a193*a002);
  a174=(a174-a193);
  a038=(a038*a174);
  a103=(a103+a038);
  a182=(a182*a022);
  a176=(a008*a176);
  a124=(a124*a024);
  a176=(a176+a124);
  a027=(a121*a027);
  a176=(a176+a027);
  a176=(a182-a176);
  a180=(a180*a008);
  a180=(a180*a010);
  a176=(a176+a180);
  a124=arg[4]? arg[4][16] : 0;
  a124=(a124*a008);
  a038=(a124*a010);
  a176=(a176+a038);
  a194=arg[4]? arg[4][28] : 0;
  a194=(a194*a009);
  a194=(a194*a163);
  a176=(a176+a194);
  a163=arg[4]? arg[4][3] : 0;
  a163=(a163*a008);
  a195=(a163*a010);
  a176=(a176-a195);
  a196=arg[4]? arg[4][9] : 0;
  a097=(a097*a196);
  a196=(a097*a035);
  a196=(a196*a026);
  a176=(a176+a196);
  a197=arg[4]? arg[4][33] : 0;
  a198=(a197*a111);
  a198=(a198*a024);
  a198=(a198*a075);
  a176=(a176+a198);
  a198=arg[4]? arg[4][26] : 0;
  a199=(a198*a111);
  a199=(a199*a075);
  a199=(a199*a067);
  a176=(a176+a199);
  a199=(a098*a111);
  a199=(a199*a024);
  a067=(a199*a075);
  a176=(a176+a067);
  a067=(a138*a129);
  a176=(a176+a067);
  a200=(a128*a143);
  a176=(a176+a200);
  a192=(a192*a022);
  a176=(a176-a192);
  a201=(a136*a129);
  a176=(a176-a201);
  a143=(a137*a143);
  a176=(a176-a143);
  a134=(a134*a129);
  a202=(a134*a035);
  a202=(a202*a026);
  a176=(a176-a202);
  a016=(a016*a019);
  a016=(a016*a020);
  a016=(a016*a036);
  a069=(a016*a069);
  a069=(a069*a024);
  a176=(a176+a069);
  a040=(a040*a176);
  a103=(a103+a040);
  a173=(a008*a173);
  a120=(a060*a120);
  a173=(a173-a120);
  a089=(a089*a024);
  a173=(a173+a089);
  a163=(a163*a009);
  a173=(a173+a163);
  a089=arg[4]? arg[4][29] : 0;
  a089=(a089*a010);
  a089=(a089*a147);
  a173=(a173+a089);
  a186=(a186*a022);
  a173=(a173-a186);
  a177=(a177*a008);
  a177=(a177*a009);
  a173=(a173-a177);
  a124=(a124*a009);
  a173=(a173-a124);
  a147=arg[4]? arg[4][34] : 0;
  a040=(a147*a111);
  a040=(a040*a024);
  a040=(a040*a066);
  a173=(a173+a040);
  a040=arg[4]? arg[4][27] : 0;
  a111=(a040*a111);
  a111=(a111*a066);
  a111=(a111*a157);
  a173=(a173+a111);
  a190=(a190*a022);
  a173=(a173+a190);
  a111=(a148*a129);
  a173=(a173+a111);
  a157=(a137*a140);
  a173=(a173+a157);
  a097=(a097*a026);
  a097=(a097*a002);
  a173=(a173-a097);
  a199=(a199*a066);
  a173=(a173-a199);
  a129=(a127*a129);
  a173=(a173-a129);
  a140=(a128*a140);
  a173=(a173-a140);
  a134=(a134*a026);
  a134=(a134*a002);
  a173=(a173+a134);
  a036=(a015*a036);
  a160=(a036*a160);
  a160=(a160*a024);
  a173=(a173+a160);
  a049=(a049*a173);
  a103=(a103+a049);
  a049=(a103*a002);
  a049=(a114+a049);
  a160=arg[2]? arg[2][44] : 0;
  a199=(a160*a077);
  a049=(a049+a199);
  a199=arg[2]? arg[2][45] : 0;
  a069=(a199*a113);
  a049=(a049+a069);
  a069=arg[4]? arg[4][65] : 0;
  a069=(a069*a095);
  a043=(a043*a146);
  a069=(a069+a043);
  a017=(a017*a047);
  a069=(a069+a017);
  a017=arg[4]? arg[4][68] : 0;
  a017=(a017*a174);
  a069=(a069+a017);
  a034=(a034*a176);
  a069=(a069+a034);
  a045=(a045*a173);
  a069=(a069+a045);
  a045=(a069*a035);
  a049=(a049-a045);
  a045=(a199*a003);
  a049=(a049-a045);
  a045=(a160*a010);
  a173=(a045*a002);
  a049=(a049+a173);
  a173=(a008*a009);
  a034=(a173*a002);
  a049=(a049+a034);
  a034=(a008*a010);
  a176=(a034*a035);
  a049=(a049+a176);
  a176=casadi_sq(a002);
  a017=(a131*a176);
  a174=tan(a003);
  a017=(a017*a174);
  a049=(a049+a017);
  a017=casadi_sq(a035);
  a047=(a133*a017);
  a047=(a047*a174);
  a049=(a049+a047);
  a047=(a160*a009);
  a043=(a047*a035);
  a049=(a049-a043);
  a043=(2.*a009);
  a043=(a043*a010);
  a043=(a043*a035);
  a043=(a043*a002);
  a043=(a043*a174);
  a049=(a049+a043);
  a043=arg[2]? arg[2][53] : 0;
  a146=arg[0]? arg[0][40] : 0;
  a095=arg[2]? arg[2][48] : 0;
  a020=(a146+a095);
  a019=(a043*a020);
  a203=arg[2]? arg[2][49] : 0;
  a204=(a203/a020);
  a205=(a009*a035);
  a205=(a205-a077);
  a206=(a010*a002);
  a205=(a205-a206);
  a206=arg[0]? arg[0][35] : 0;
  a207=(a206*a199);
  a205=(a205+a207);
  a003=(a003-a113);
  a207=(a160*a003);
  a205=(a205+a207);
  a204=(a204*a205);
  a204=casadi_fmax(a104,a204);
  a204=casadi_fmin(a059,a204);
  a019=(a019*a204);
  a049=(a049-a019);
  a039=(a039*a049);
  a053=(a041+a053);
  a053=(a053+a054);
  a054=(a018*a053);
  a019=(a037*a052);
  a054=(a054-a019);
  a019=(a054/a048);
  a204=(-a093);
  a090=pow(a090,a033);
  a090=(a090*a096);
  a204=casadi_fmax(a204,a090);
  a093=casadi_fmin(a093,a204);
  a093=asin(a093);
  a204=arg[0]? arg[0][17] : 0;
  a090=(a093-a204);
  a096=(-a092);
  a033=(a004-a093);
  a207=arg[3]? arg[3][7] : 0;
  a082=(a087*a082);
  a208=(a082/a085);
  a088=(a208*a088);
  a084=(a087*a084);
  a084=(a084/a085);
  a078=(a084*a078);
  a088=(a088+a078);
  a078=(-a207);
  a088=casadi_fmax(a088,a078);
  a207=casadi_fmin(a207,a088);
  a033=(a033+a207);
  a096=casadi_fmax(a096,a033);
  a096=casadi_fmin(a092,a096);
  a090=(a090+a096);
  a055=(a055*a090);
  a033=casadi_fabs(a033);
  a033=(a033<=a092);
  a208=(a208*a094);
  a117=(a117?a208:0);
  a084=(a084*a091);
  a080=(a080?a084:0);
  a117=(a117+a080);
  a056=(a056*a117);
  a033=(a033?a056:0);
  a056=arg[0]? arg[0][19] : 0;
  a033=(a033-a056);
  a050=(a050*a033);
  a055=(a055+a050);
  a050=(a160*a056);
  a050=(a055+a050);
  a033=(a199*a204);
  a050=(a050+a033);
  a033=(a199*a004);
  a050=(a050-a033);
  a069=(a069/a026);
  a069=(a069*a002);
  a050=(a050-a069);
  a103=(a103/a026);
  a103=(a103*a035);
  a050=(a050-a103);
  a034=(a034/a026);
  a034=(a034*a002);
  a050=(a050+a034);
  a047=(a047/a026);
  a047=(a047*a002);
  a050=(a050-a047);
  a045=(a045/a026);
  a045=(a045*a035);
  a050=(a050-a045);
  a173=(a173/a026);
  a173=(a173*a035);
  a050=(a050-a173);
  a173=(a009*a010);
  a045=(a173/a026);
  a045=(a045*a176);
  a045=(a045*a174);
  a050=(a050+a045);
  a045=casadi_sq(a026);
  a047=(a173/a045);
  a047=(a047*a176);
  a047=(a047*a022);
  a050=(a050+a047);
  a047=(a133/a026);
  a047=(a047*a035);
  a047=(a047*a002);
  a047=(a047*a174);
  a050=(a050+a047);
  a133=(a133/a045);
  a133=(a133*a035);
  a133=(a133*a002);
  a133=(a133*a022);
  a050=(a050+a133);
  a173=(a173*a017);
  a017=(a173/a026);
  a017=(a017*a174);
  a050=(a050-a017);
  a173=(a173/a045);
  a173=(a173*a022);
  a050=(a050-a173);
  a173=(a131/a026);
  a173=(a173*a035);
  a173=(a173*a002);
  a173=(a173*a174);
  a050=(a050-a173);
  a131=(a131/a045);
  a131=(a131*a035);
  a131=(a131*a002);
  a131=(a131*a022);
  a050=(a050-a131);
  a131=arg[0]? arg[0][41] : 0;
  a045=(a131+a095);
  a173=(a043*a045);
  a174=(a203/a045);
  a017=(a009/a026);
  a017=(a017*a002);
  a017=(a017-a056);
  a133=(a010/a026);
  a133=(a133*a035);
  a017=(a017+a133);
  a133=arg[0]? arg[0][36] : 0;
  a199=(a133*a199);
  a017=(a017+a199);
  a004=(a004-a204);
  a160=(a160*a004);
  a017=(a017+a160);
  a174=(a174*a017);
  a104=casadi_fmax(a104,a174);
  a059=casadi_fmin(a059,a104);
  a173=(a173*a059);
  a050=(a050-a173);
  a019=(a019*a050);
  a039=(a039+a019);
  a019=(-a013);
  a039=casadi_fmax(a039,a019);
  a039=casadi_fmin(a013,a039);
  if (res[0]!=0) res[0][14]=a039;
  a042=(a044*a042);
  a039=(a046*a052);
  a042=(a042-a039);
  a039=(a042/a048);
  a039=(a039*a049);
  a053=(a046*a053);
  a052=(a044*a052);
  a053=(a053-a052);
  a052=(a053/a048);
  a052=(a052*a050);
  a039=(a039+a052);
  a039=casadi_fmax(a039,a019);
  a013=casadi_fmin(a013,a039);
  if (res[0]!=0) res[0][15]=a013;
  a013=arg[3]? arg[3][0] : 0;
  a039=(a013*a077);
  a113=(a113+a039);
  a039=(a014*a114);
  a019=casadi_sq(a013);
  a039=(a039*a019);
  a113=(a113+a039);
  if (res[0]!=0) res[0][16]=a113;
  a113=(a013*a056);
  a204=(a204+a113);
  a113=(a014*a055);
  a113=(a113*a019);
  a204=(a204+a113);
  if (res[0]!=0) res[0][17]=a204;
  a114=(a013*a114);
  a077=(a077+a114);
  if (res[0]!=0) res[0][18]=a077;
  a055=(a013*a055);
  a056=(a056+a055);
  if (res[0]!=0) res[0][19]=a056;
  a056=arg[0]? arg[0][20] : 0;
  if (res[0]!=0) res[0][20]=a056;
  a056=arg[0]? arg[0][21] : 0;
  if (res[0]!=0) res[0][21]=a056;
  a056=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][22]=a056;
  a056=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][23]=a056;
  a056=arg[0]? arg[0][24] : 0;
  if (res[0]!=0) res[0][24]=a056;
  a056=arg[0]? arg[0][25] : 0;
  if (res[0]!=0) res[0][25]=a056;
  a056=arg[0]? arg[0][26] : 0;
  if (res[0]!=0) res[0][26]=a056;
  a056=arg[0]? arg[0][27] : 0;
  if (res[0]!=0) res[0][27]=a056;
  a056=arg[0]? arg[0][28] : 0;
  a055=arg[4]? arg[4][41] : 0;
  a109=(a109*a066);
  a061=(a061+a109);
  a109=(a010*a061);
  a086=(a086-a109);
  a086=(a086-a119);
  a123=(a123*a075);
  a122=(a122+a123);
  a123=(a009*a122);
  a086=(a086+a123);
  a086=(a086+a125);
  a086=(a086+a128);
  a086=(a086+a132);
  a086=(a086+a130);
  a086=(a086-a135);
  a086=(a086-a137);
  a086=(a086-a141);
  a086=(a086-a144);
  a055=(a055*a086);
  a144=arg[4]? arg[4][42] : 0;
  a141=(a008*a122);
  a141=(a141+a031);
  a145=(a145-a141);
  a145=(a145+a023);
  a153=(a153*a024);
  a153=(a153*a066);
  a145=(a145+a153);
  a154=(a154*a066);
  a156=casadi_fabs(a156);
  a154=(a154*a156);
  a145=(a145+a154);
  a145=(a145+a148);
  a145=(a145+a151);
  a145=(a145+a149);
  a145=(a145-a152);
  a145=(a145-a127);
  a145=(a145+a155);
  a145=(a145-a139);
  a145=(a145-a159);
  a161=(a006+a161);
  a161=(a161-a065);
  a161=(a161-a070);
  a161=(a161-a071);
  a161=(a024*a161);
  a012=(a012*a032);
  a161=(a161-a012);
  a012=(a015*a161);
  a145=(a145+a012);
  a144=(a144*a145);
  a055=(a055+a144);
  a144=arg[4]? arg[4][43] : 0;
  a012=(a008*a061);
  a012=(a012-a118);
  a012=(a012+a162);
  a166=(a166*a024);
  a166=(a166*a075);
  a012=(a012+a166);
  a167=(a167*a075);
  a169=casadi_fabs(a169);
  a167=(a167*a169);
  a012=(a012+a167);
  a012=(a012+a136);
  a012=(a012+a150);
  a012=(a012+a126);
  a012=(a012-a164);
  a012=(a012-a165);
  a012=(a012-a138);
  a012=(a012+a168);
  a012=(a012-a142);
  a012=(a012-a158);
  a170=(a007-a170);
  a170=(a170-a074);
  a170=(a170-a062);
  a170=(a170-a076);
  a170=(a024*a170);
  a011=(a011*a032);
  a170=(a170-a011);
  a015=(a015*a170);
  a012=(a012+a015);
  a144=(a144*a012);
  a055=(a055+a144);
  a144=arg[4]? arg[4][44] : 0;
  a121=(a121*a075);
  a172=(a172+a121);
  a010=(a010*a172);
  a171=(a171-a010);
  a010=(a061*a075);
  a171=(a171-a010);
  a060=(a060*a066);
  a175=(a175+a060);
  a009=(a009*a175);
  a171=(a171+a009);
  a009=(a122*a066);
  a171=(a171+a009);
  a171=(a171+a178);
  a171=(a171+a179);
  a171=(a171-a181);
  a171=(a171+a183);
  a171=(a171+a184);
  a171=(a171+a185);
  a171=(a171-a187);
  a171=(a171-a188);
  a171=(a171-a189);
  a171=(a171+a191);
  a171=(a171-a193);
  a144=(a144*a171);
  a055=(a055+a144);
  a144=arg[4]? arg[4][45] : 0;
  a175=(a008*a175);
  a122=(a122*a024);
  a175=(a175+a122);
  a175=(a175+a027);
  a182=(a182-a175);
  a182=(a182+a180);
  a182=(a182+a038);
  a182=(a182+a194);
  a197=(a197*a024);
  a197=(a197*a075);
  a182=(a182+a197);
  a198=(a198*a075);
  a198=(a198*a169);
  a182=(a182+a198);
  a098=(a098*a024);
  a075=(a098*a075);
  a182=(a182+a075);
  a182=(a182-a195);
  a182=(a182+a196);
  a182=(a182+a067);
  a182=(a182+a200);
  a182=(a182-a192);
  a182=(a182-a201);
  a182=(a182-a143);
  a016=(a016*a170);
  a182=(a182+a016);
  a182=(a182-a202);
  a144=(a144*a182);
  a055=(a055+a144);
  a144=arg[4]? arg[4][46] : 0;
  a008=(a008*a172);
  a008=(a008-a120);
  a061=(a061*a024);
  a008=(a008+a061);
  a008=(a008+a163);
  a008=(a008+a089);
  a147=(a147*a024);
  a147=(a147*a066);
  a008=(a008+a147);
  a040=(a040*a066);
  a040=(a040*a156);
  a008=(a008+a040);
  a008=(a008-a186);
  a008=(a008-a177);
  a008=(a008-a124);
  a098=(a098*a066);
  a008=(a008-a098);
  a008=(a008+a190);
  a008=(a008+a111);
  a008=(a008+a157);
  a008=(a008-a097);
  a008=(a008-a129);
  a008=(a008-a140);
  a008=(a008+a134);
  a036=(a036*a161);
  a008=(a008+a036);
  a144=(a144*a008);
  a055=(a055+a144);
  a144=arg[2]? arg[2][41] : 0;
  a005=(a005-a056);
  a036=(a144*a005);
  a055=(a055+a036);
  a055=(a013*a055);
  a056=(a056+a055);
  if (res[0]!=0) res[0][28]=a056;
  a056=arg[0]? arg[0][29] : 0;
  a055=arg[4]? arg[4][47] : 0;
  a055=(a055*a086);
  a036=arg[4]? arg[4][48] : 0;
  a036=(a036*a145);
  a055=(a055+a036);
  a036=arg[4]? arg[4][49] : 0;
  a036=(a036*a012);
  a055=(a055+a036);
  a036=arg[4]? arg[4][50] : 0;
  a036=(a036*a171);
  a055=(a055+a036);
  a036=arg[4]? arg[4][51] : 0;
  a036=(a036*a182);
  a055=(a055+a036);
  a036=arg[4]? arg[4][52] : 0;
  a036=(a036*a008);
  a055=(a055+a036);
  a006=(a006-a056);
  a036=(a144*a006);
  a055=(a055+a036);
  a055=(a013*a055);
  a056=(a056+a055);
  if (res[0]!=0) res[0][29]=a056;
  a056=arg[0]? arg[0][30] : 0;
  a055=arg[4]? arg[4][53] : 0;
  a055=(a055*a086);
  a086=arg[4]? arg[4][54] : 0;
  a086=(a086*a145);
  a055=(a055+a086);
  a086=arg[4]? arg[4][55] : 0;
  a086=(a086*a012);
  a055=(a055+a086);
  a086=arg[4]? arg[4][56] : 0;
  a086=(a086*a171);
  a055=(a055+a086);
  a086=arg[4]? arg[4][57] : 0;
  a086=(a086*a182);
  a055=(a055+a086);
  a086=arg[4]? arg[4][58] : 0;
  a086=(a086*a008);
  a055=(a055+a086);
  a007=(a007-a056);
  a144=(a144*a007);
  a055=(a055+a144);
  a055=(a013*a055);
  a056=(a056+a055);
  if (res[0]!=0) res[0][30]=a056;
  a056=arg[2]? arg[2][42] : 0;
  a055=arg[2]? arg[2][43] : 0;
  a056=(a056*a055);
  a068=(a006*a068);
  a063=(a007*a063);
  a068=(a068+a063);
  a030=(a005*a030);
  a030=(a030*a026);
  a068=(a068+a030);
  a068=(a056*a068);
  a068=(a013*a068);
  a029=(a029+a068);
  if (res[0]!=0) res[0][31]=a029;
  a064=(a006*a064);
  a073=(a007*a073);
  a064=(a064+a073);
  a073=(a005*a026);
  a073=(a073*a028);
  a064=(a064+a073);
  a064=(a056*a064);
  a064=(a013*a064);
  a025=(a025+a064);
  if (res[0]!=0) res[0][32]=a025;
  a006=(a006*a026);
  a006=(a006*a002);
  a005=(a005*a022);
  a006=(a006-a005);
  a007=(a007*a035);
  a007=(a007*a026);
  a006=(a006+a007);
  a056=(a056*a006);
  a056=(a013*a056);
  a021=(a021+a056);
  if (res[0]!=0) res[0][33]=a021;
  a021=arg[2]? arg[2][46] : 0;
  a056=arg[2]? arg[2][47] : 0;
  a006=casadi_sq(a003);
  a056=(a056+a006);
  a006=casadi_sq(a004);
  a056=(a056+a006);
  a021=(a021/a056);
  a021=(a021-a041);
  a021=(a013*a021);
  a041=(a041+a021);
  if (res[0]!=0) res[0][34]=a041;
  a041=casadi_fabs(a205);
  a020=(a020/a203);
  a021=(a041<=a020);
  a003=(a013*a003);
  a021=(a021?a003:0);
  a206=(a206+a021);
  if (res[0]!=0) res[0][35]=a206;
  a206=casadi_fabs(a017);
  a045=(a045/a203);
  a203=(a206<=a045);
  a004=(a013*a004);
  a203=(a203?a004:0);
  a133=(a133+a203);
  if (res[0]!=0) res[0][36]=a133;
  a133=arg[2]? arg[2][57] : 0;
  a203=arg[2]? arg[2][58] : 0;
  a004=casadi_sq(a000);
  a203=(a203+a004);
  a004=casadi_sq(a001);
  a203=(a203+a004);
  a133=(a133/a203);
  a133=(a133-a079);
  a133=(a013*a133);
  a079=(a079+a133);
  if (res[0]!=0) res[0][37]=a079;
  a079=casadi_fabs(a108);
  a102=(a102/a105);
  a133=(a079<=a102);
  a000=(a013*a000);
  a133=(a133?a000:0);
  a107=(a107+a133);
  if (res[0]!=0) res[0][38]=a107;
  a107=casadi_fabs(a116);
  a112=(a112/a105);
  a105=(a107<=a112);
  a001=(a013*a001);
  a105=(a105?a001:0);
  a115=(a115+a105);
  if (res[0]!=0) res[0][39]=a115;
  a115=arg[2]? arg[2][52] : 0;
  a105=0.;
  a001=arg[2]? arg[2][54] : 0;
  a001=(a001*a043);
  a020=(a020<a041);
  a043=arg[2]? arg[2][50] : 0;
  a133=arg[0]? arg[0][44] : 0;
  a133=casadi_fabs(a133);
  a041=(a041-a133);
  a041=(a041/a013);
  a041=(a095+a041);
  a041=casadi_fmax(a105,a041);
  a041=casadi_fmin(a115,a041);
  a041=(a043*a041);
  a020=(a020?a041:0);
  a041=arg[2]? arg[2][51] : 0;
  a133=(a146*a041);
  a020=(a020-a133);
  a020=(a001*a020);
  a020=(a020*a013);
  a146=(a146+a020);
  a146=casadi_fmax(a105,a146);
  a146=casadi_fmin(a115,a146);
  if (res[0]!=0) res[0][40]=a146;
  a045=(a045<a206);
  a146=arg[0]? arg[0][45] : 0;
  a146=casadi_fabs(a146);
  a206=(a206-a146);
  a206=(a206/a013);
  a095=(a095+a206);
  a095=casadi_fmax(a105,a095);
  a095=casadi_fmin(a115,a095);
  a043=(a043*a095);
  a045=(a045?a043:0);
  a041=(a131*a041);
  a045=(a045-a041);
  a001=(a001*a045);
  a001=(a001*a013);
  a131=(a131+a001);
  a131=casadi_fmax(a105,a131);
  a115=casadi_fmin(a115,a131);
  if (res[0]!=0) res[0][41]=a115;
  a115=arg[2]? arg[2][63] : 0;
  a131=arg[2]? arg[2][65] : 0;
  a131=(a131*a099);
  a102=(a102<a079);
  a099=arg[2]? arg[2][61] : 0;
  a001=arg[0]? arg[0][46] : 0;
  a001=casadi_fabs(a001);
  a079=(a079-a001);
  a079=(a079/a013);
  a079=(a101+a079);
  a079=casadi_fmax(a105,a079);
  a079=casadi_fmin(a115,a079);
  a079=(a099*a079);
  a102=(a102?a079:0);
  a079=arg[2]? arg[2][62] : 0;
  a001=(a100*a079);
  a102=(a102-a001);
  a102=(a131*a102);
  a102=(a102*a013);
  a100=(a100+a102);
  a100=casadi_fmax(a105,a100);
  a100=casadi_fmin(a115,a100);
  if (res[0]!=0) res[0][42]=a100;
  a112=(a112<a107);
  a100=arg[0]? arg[0][47] : 0;
  a100=casadi_fabs(a100);
  a107=(a107-a100);
  a107=(a107/a013);
  a101=(a101+a107);
  a101=casadi_fmax(a105,a101);
  a101=casadi_fmin(a115,a101);
  a099=(a099*a101);
  a112=(a112?a099:0);
  a079=(a110*a079);
  a112=(a112-a079);
  a131=(a131*a112);
  a131=(a131*a013);
  a110=(a110+a131);
  a105=casadi_fmax(a105,a110);
  a115=casadi_fmin(a115,a105);
  if (res[0]!=0) res[0][43]=a115;
  if (res[0]!=0) res[0][44]=a205;
  if (res[0]!=0) res[0][45]=a017;
  if (res[0]!=0) res[0][46]=a108;
  if (res[0]!=0) res[0][47]=a116;
  a116=arg[0]? arg[0][48] : 0;
  if (res[0]!=0) res[0][48]=a116;
  a116=arg[0]? arg[0][49] : 0;
  if (res[0]!=0) res[0][49]=a116;
  a116=arg[0]? arg[0][50] : 0;
  if (res[0]!=0) res[0][50]=a116;
  a116=arg[0]? arg[0][51] : 0;
  if (res[0]!=0) res[0][51]=a116;
  if (res[0]!=0) res[0][52]=a058;
  if (res[0]!=0) res[0][53]=a207;
  if (res[0]!=0) res[0][54]=a057;
  a093=(a093+a096);
  if (res[0]!=0) res[0][55]=a093;
  a093=arg[0]? arg[0][56] : 0;
  if (res[0]!=0) res[0][56]=a093;
  a093=arg[0]? arg[0][57] : 0;
  if (res[0]!=0) res[0][57]=a093;
  a093=arg[0]? arg[0][58] : 0;
  if (res[0]!=0) res[0][58]=a093;
  a093=arg[0]? arg[0][59] : 0;
  if (res[0]!=0) res[0][59]=a093;
  a037=(a014*a037);
  a037=(a037/a048);
  a037=(a037*a051);
  a044=(a014*a044);
  a044=(a044/a048);
  a044=(a044*a042);
  a037=(a037+a044);
  a018=(a014*a018);
  a018=(a018/a048);
  a018=(a018*a054);
  a037=(a037+a018);
  a046=(a014*a046);
  a046=(a046/a048);
  a046=(a046*a053);
  a037=(a037+a046);
  if (res[0]!=0) res[0][60]=a037;
  a072=(a014*a072);
  a072=(a072/a085);
  a072=(a072*a083);
  a087=(a014*a087);
  a087=(a087/a085);
  a087=(a087*a082);
  a072=(a072+a087);
  a014=(a014*a081);
  a014=(a014/a085);
  a014=(a014*a106);
  a072=(a072-a014);
  if (res[0]!=0) res[0][61]=a072;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_agdi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_agdi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_agdi_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_agdi_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_agdi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_sample_agdi_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_sample_agdi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_sample_agdi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_sample_agdi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "ref";
    case 2: return "gains";
    case 3: return "loop";
    case 4: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_sample_agdi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_sampled";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_sample_agdi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s10;
    case 2: return casadi_s11;
    case 3: return casadi_s12;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_sample_agdi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_agdi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_agdi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_sample_agdi_printed:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172, a173, a174, a175, a176, a177, a178, a179;
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  casadi_real a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203;
  casadi_real a204, a205, a206, a207, a208, a209, a210, a211, a212, a213, a214, a215;
  casadi_real a216, a217, a218, a219, a220, a221, a222, a223, a224, a225, a226, a227;
  casadi_real a228, a229, a230, a231, a232, a233, a234, a235;
  a000=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a000;
  a000=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a000;
  a001=arg[0]? arg[0][2] : 0;
  if (res[0]!=0) res[0][2]=a001;
  a002=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][3]=a002;
  a003=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][4]=a003;
  a004=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][5]=a004;
  a005=arg[0]? arg[0][6] : 0;
  if (res[0]!=0) res[0][6]=a005;
  a006=arg[0]? arg[0][7] : 0;
  if (res[0]!=0) res[0][7]=a006;
  a007=arg[0]? arg[0][8] : 0;
  if (res[0]!=0) res[0][8]=a007;
  a008=arg[0]? arg[0][9] : 0;
  if (res[0]!=0) res[0][9]=a008;
  a009=arg[0]? arg[0][10] : 0;
  if (res[0]!=0) res[0][10]=a009;
  a010=arg[0]? arg[0][11] : 0;
  if (res[0]!=0) res[0][11]=a010;
  a011=arg[0]? arg[0][12] : 0;
  if (res[0]!=0) res[0][12]=a011;
  a012=arg[0]? arg[0][13] : 0;
  if (res[0]!=0) res[0][13]=a012;
  a013=arg[3]? arg[3][1] : 0;
  a014=arg[2]? arg[2][12] : 0;
  a015=5.0000000000000000e-01;
  a016=1.;
  a017=arg[2]? arg[2][0] : 0;
  a018=(a016-a017);
  a019=arg[4]? arg[4][37] : 0;
  a020=(a015*a019);
  a021=arg[4]? arg[4][67] : 0;
  a022=(a020*a021);
  a023=arg[4]? arg[4][36] : 0;
  a022=(a022*a023);
  a024=arg[4]? arg[4][0] : 0;
  a022=(a022*a024);
  a025=casadi_sq(a005);
  a022=(a022*a025);
  a026=-5.0000000000000000e-01;
  a026=(a026*a019);
  a027=arg[4]? arg[4][69] : 0;
  a028=(a026*a027);
  a028=(a028*a023);
  a028=(a028*a024);
  a029=arg[4]? arg[4][35] : 0;
  a028=(a028*a029);
  a028=(a028*a025);
  a022=(a022+a028);
  a022=(a018*a022);
  a028=(a026*a023);
  a030=(a028*a017);
  a030=(a030*a024);
  a030=(a030*a029);
  a030=(a030*a025);
  a031=arg[4]? arg[4][4] : 0;
  a032=arg[4]? arg[4][17] : 0;
  a033=(a031-a032);
  a030=(a030/a033);
  a022=(a022+a030);
  a030=arg[4]? arg[4][72] : 0;
  a034=(a020*a030);
  a034=(a034*a023);
  a034=(a034*a024);
  a034=(a034*a025);
  a035=arg[4]? arg[4][76] : 0;
  a036=(a020*a035);
  a036=(a036*a023);
  a036=(a036*a024);
  a036=(a036*a029);
  a036=(a036*a025);
  a034=(a034+a036);
  a034=(a018*a034);
  a036=(a020*a023);
  a037=(a036*a017);
  a037=(a037*a024);
  a037=(a037*a029);
  a037=(a037*a025);
  a038=arg[4]? arg[4][5] : 0;
  a039=arg[4]? arg[4][18] : 0;
  a040=(a038-a039);
  a037=(a037/a040);
  a034=(a034+a037);
  a037=(a022*a034);
  a041=arg[2]? arg[2][9] : 0;
  a042=casadi_sq(a041);
  a043=(a037*a042);
  a044=arg[4]? arg[4][66] : 0;
  a045=(a020*a044);
  a045=(a045*a023);
  a045=(a045*a024);
  a045=(a045*a025);
  a046=arg[4]? arg[4][70] : 0;
  a047=(a020*a046);
  a047=(a047*a023);
  a047=(a047*a024);
  a047=(a047*a029);
  a047=(a047*a025);
  a045=(a045+a047);
  a045=(a018*a045);
  a047=arg[4]? arg[4][73] : 0;
  a020=(a020*a047);
  a020=(a020*a023);
  a020=(a020*a024);
  a020=(a020*a025);
  a048=arg[4]? arg[4][75] : 0;
  a026=(a026*a048);
  a026=(a026*a023);
  a026=(a026*a024);
  a026=(a026*a029);
  a026=(a026*a025);
  a020=(a020+a026);
  a020=(a018*a020);
  a026=(a045*a020);
  a049=(a026*a042);
  a043=(a043-a049);
  a049=-2.;
  a050=(a049*a022);
  a051=arg[2]? arg[2][1] : 0;
  a052=(a050*a051);
  a053=arg[0]? arg[0][16] : 0;
  a054=(a052*a053);
  a055=cos(a002);
  a054=(a054*a055);
  a056=(a049*a020);
  a057=(a056*a051);
  a058=(a057*a003);
  a002=sin(a002);
  a059=(a058*a002);
  a054=(a054+a059);
  a059=(2.*a022);
  a060=(a059*a051);
  a061=(a060*a003);
  a061=(a061*a055);
  a054=(a054+a061);
  a061=(2.*a020);
  a062=(a061*a051);
  a063=(a062*a053);
  a064=(a063*a002);
  a054=(a054+a064);
  a064=arg[2]? arg[2][2] : 0;
  a065=(a050*a064);
  a066=arg[0]? arg[0][17] : 0;
  a067=(a065*a066);
  a068=cos(a003);
  a069=(a067/a068);
  a070=(a069*a002);
  a054=(a054+a070);
  a070=(a056*a064);
  a071=(a070*a066);
  a072=(a071/a068);
  a072=(a072*a055);
  a054=(a054+a072);
  a072=(a059*a064);
  a073=(a072*a004);
  a074=(a073/a068);
  a075=(a074*a002);
  a054=(a054+a075);
  a075=(a061*a064);
  a076=(a075*a004);
  a077=(a076/a068);
  a077=(a077*a055);
  a054=(a054+a077);
  a077=casadi_sq(a054);
  a078=arg[2]? arg[2][7] : 0;
  a078=(a078+a077);
  a079=(a049*a045);
  a080=(a079*a051);
  a081=(a080*a053);
  a081=(a081*a055);
  a082=(a049*a034);
  a083=(a082*a051);
  a084=(a083*a003);
  a085=(a084*a002);
  a081=(a081+a085);
  a085=(2.*a045);
  a086=(a085*a051);
  a087=(a086*a003);
  a087=(a087*a055);
  a081=(a081+a087);
  a087=(2.*a034);
  a088=(a087*a051);
  a089=(a088*a053);
  a090=(a089*a002);
  a081=(a081+a090);
  a090=(a079*a064);
  a091=(a090*a066);
  a092=(a091/a068);
  a093=(a092*a002);
  a081=(a081+a093);
  a093=(a082*a064);
  a094=(a093*a066);
  a095=(a094/a068);
  a095=(a095*a055);
  a081=(a081+a095);
  a095=(a085*a064);
  a096=(a095*a004);
  a097=(a096/a068);
  a098=(a097*a002);
  a081=(a081+a098);
  a098=(a087*a064);
  a099=(a098*a004);
  a100=(a099/a068);
  a100=(a100*a055);
  a081=(a081+a100);
  a100=casadi_sq(a081);
  a078=(a078+a100);
  a101=(a077/a078);
  a101=(a016-a101);
  a102=(a037*a101);
  a103=(a100/a078);
  a103=(a016-a103);
  a104=(a102*a103);
  a043=(a043+a104);
  a102=(a102*a041);
  a043=(a043+a102);
  a102=(a037*a103);
  a102=(a102*a041);
  a043=(a043+a102);
  a102=(a054*a081);
  a102=(a102/a078);
  a104=(a026*a102);
  a104=(a104*a102);
  a043=(a043+a104);
  a037=(a037*a102);
  a037=(a037*a102);
  a043=(a043-a037);
  a037=(a026*a101);
  a104=(a037*a103);
  a043=(a043-a104);
  a037=(a037*a041);
  a043=(a043-a037);
  a026=(a026*a103);
  a026=(a026*a041);
  a043=(a043-a026);
  a026=(a015/a043);
  a037=arg[2]? arg[2][13] : 0;
  a104=(a016-a037);
  a026=(a026*a104);
  a104=arg[4]? arg[4][65] : 0;
  a105=arg[4]? arg[4][38] : 0;
  a106=arg[4]? arg[4][12] : 0;
  a107=sin(a003);
  a108=(a106*a107);
  a105=(a105+a108);
  a108=arg[4]? arg[4][20] : 0;
  a109=(a108*a010);
  a110=arg[4]? arg[4][14] : 0;
  a110=(a110*a006);
  a109=(a109+a110);
  a111=(a010*a109);
  a111=(a105-a111);
  a112=arg[4]? arg[4][19] : 0;
  a113=(a112*a009);
  a114=arg[4]? arg[4][15] : 0;
  a114=(a114*a007);
  a113=(a113+a114);
  a115=(a009*a113);
  a111=(a111+a115);
  a115=arg[4]? arg[4][21] : 0;
  a115=(a115*a005);
  a116=casadi_fabs(a005);
  a115=(a115*a116);
  a111=(a111+a115);
  a116=arg[4]? arg[4][2] : 0;
  a117=(a116*a010);
  a118=(a117*a006);
  a111=(a111+a118);
  a119=arg[4]? arg[4][6] : 0;
  a120=(a116*a119);
  a121=casadi_sq(a009);
  a122=(a120*a121);
  a111=(a111+a122);
  a122=casadi_sq(a010);
  a123=(a120*a122);
  a111=(a111+a123);
  a123=arg[4]? arg[4][1] : 0;
  a123=(a123*a116);
  a124=(a123*a107);
  a111=(a111-a124);
  a125=(a116*a009);
  a126=(a125*a007);
  a111=(a111-a126);
  a127=(a116*a008);
  a128=(a127*a009);
  a129=arg[4]? arg[4][7] : 0;
  a130=(a128*a129);
  a111=(a111-a130);
  a130=(a127*a010);
  a131=arg[4]? arg[4][8] : 0;
  a132=(a130*a131);
  a111=(a111-a132);
  a132=(a104*a111);
  a133=arg[4]? arg[4][13] : 0;
  a134=(a133*a010);
  a134=(a134*a005);
  a135=(a008*a113);
  a134=(a134-a135);
  a135=arg[4]? arg[4][24] : 0;
  a136=(a135*a010);
  a137=casadi_fabs(a010);
  a136=(a136*a137);
  a134=(a134+a136);
  a136=arg[4]? arg[4][31] : 0;
  a136=(a136*a005);
  a136=(a136*a006);
  a134=(a134+a136);
  a138=arg[4]? arg[4][22] : 0;
  a138=(a138*a006);
  a139=casadi_fabs(a006);
  a138=(a138*a139);
  a134=(a134+a138);
  a140=(a127*a007);
  a134=(a134+a140);
  a141=(a116*a129);
  a142=casadi_sq(a008);
  a143=(a141*a142);
  a134=(a134+a143);
  a144=(a141*a122);
  a134=(a134+a144);
  a144=(a106*a068);
  a144=(a144*a002);
  a134=(a134-a144);
  a117=(a117*a005);
  a134=(a134-a117);
  a145=(a123*a068);
  a145=(a145*a002);
  a134=(a134+a145);
  a128=(a128*a119);
  a134=(a134-a128);
  a128=(a125*a010);
  a146=(a128*a131);
  a134=(a134-a146);
  a028=(a028*a024);
  a146=(a028*a005);
  a147=(a010*a029);
  a147=(a006+a147);
  a148=(a146*a147);
  a148=(a134+a148);
  a149=(a044*a148);
  a132=(a132+a149);
  a149=(a008*a109);
  a150=arg[4]? arg[4][25] : 0;
  a151=(a150*a009);
  a152=casadi_fabs(a009);
  a151=(a151*a152);
  a149=(a149+a151);
  a151=arg[4]? arg[4][32] : 0;
  a151=(a151*a005);
  a151=(a151*a007);
  a149=(a149+a151);
  a153=arg[4]? arg[4][23] : 0;
  a153=(a153*a007);
  a154=casadi_fabs(a007);
  a153=(a153*a154);
  a149=(a149+a153);
  a125=(a125*a005);
  a149=(a149+a125);
  a155=(a116*a131);
  a142=(a155*a142);
  a149=(a149+a142);
  a156=(a155*a121);
  a149=(a149+a156);
  a156=(a106*a055);
  a156=(a156*a068);
  a149=(a149-a156);
  a157=(a133*a009);
  a157=(a157*a005);
  a149=(a149-a157);
  a157=(a127*a006);
  a149=(a149-a157);
  a158=(a123*a055);
  a158=(a158*a068);
  a149=(a149+a158);
  a130=(a130*a119);
  a149=(a149-a130);
  a128=(a128*a129);
  a149=(a149-a128);
  a128=(a009*a029);
  a128=(a007-a128);
  a130=(a146*a128);
  a130=(a149+a130);
  a159=(a021*a130);
  a132=(a132+a159);
  a159=arg[4]? arg[4][68] : 0;
  a160=arg[4]? arg[4][40] : 0;
  a161=(a032*a009);
  a162=(a112*a007);
  a161=(a161+a162);
  a163=(a010*a161);
  a163=(a160-a163);
  a164=(a007*a109);
  a164=(a163-a164);
  a165=(a039*a010);
  a166=(a108*a006);
  a165=(a165+a166);
  a167=(a009*a165);
  a164=(a164+a167);
  a168=(a006*a113);
  a164=(a164+a168);
  a168=(a031*a009);
  a168=(a168*a010);
  a164=(a164+a168);
  a169=arg[4]? arg[4][30] : 0;
  a169=(a169*a008);
  a170=casadi_fabs(a008);
  a169=(a169*a170);
  a164=(a164+a169);
  a170=(a038*a009);
  a170=(a170*a010);
  a164=(a164-a170);
  a171=arg[4]? arg[4][11] : 0;
  a171=(a106*a171);
  a172=(a171*a068);
  a172=(a172*a002);
  a164=(a164+a172);
  a173=(a125*a129);
  a164=(a164+a173);
  a174=(a117*a131);
  a164=(a164+a174);
  a175=arg[4]? arg[4][10] : 0;
  a175=(a106*a175);
  a176=(a175*a055);
  a176=(a176*a068);
  a164=(a164-a176);
  a177=(a157*a129);
  a164=(a164-a177);
  a178=(a140*a131);
  a164=(a164-a178);
  a179=(a123*a129);
  a180=(a179*a055);
  a180=(a180*a068);
  a164=(a164+a180);
  a181=(a123*a131);
  a182=(a181*a068);
  a182=(a182*a002);
  a164=(a164-a182);
  a183=(a159*a164);
  a132=(a132+a183);
  a171=(a171*a107);
  a165=(a008*a165);
  a183=(a005*a113);
  a183=(a165+a183);
  a183=(a171-a183);
  a184=(a038*a008);
  a185=(a184*a010);
  a183=(a183+a185);
  a186=arg[4]? arg[4][16] : 0;
  a186=(a186*a008);
  a187=(a186*a010);
  a183=(a183+a187);
  a188=arg[4]? arg[4][28] : 0;
  a189=(a188*a009);
  a189=(a189*a152);
  a183=(a183+a189);
  a152=arg[4]? arg[4][33] : 0;
  a152=(a152*a005);
  a152=(a152*a007);
  a183=(a183+a152);
  a190=arg[4]? arg[4][26] : 0;
  a190=(a190*a007);
  a190=(a190*a154);
  a183=(a183+a190);
  a154=(a133*a005);
  a191=(a154*a007);
  a183=(a183+a191);
  a192=arg[4]? arg[4][3] : 0;
  a192=(a192*a008);
  a193=(a192*a010);
  a183=(a183-a193);
  a194=arg[4]? arg[4][9] : 0;
  a106=(a106*a194);
  a194=(a106*a055);
  a194=(a194*a068);
  a183=(a183+a194);
  a195=(a157*a119);
  a183=(a183+a195);
  a196=(a118*a131);
  a183=(a183+a196);
  a181=(a181*a107);
  a183=(a183-a181);
  a125=(a125*a119);
  a183=(a183-a125);
  a197=(a126*a131);
  a183=(a183-a197);
  a123=(a123*a119);
  a198=(a123*a055);
  a198=(a198*a068);
  a199=(a183-a198);
  a036=(a036*a024);
  a200=(a036*a005);
  a200=(a200*a029);
  a201=(a200*a128);
  a199=(a199+a201);
  a201=(a027*a199);
  a132=(a132+a201);
  a161=(a008*a161);
  a201=(a005*a109);
  a201=(a161+a201);
  a202=(a192*a009);
  a201=(a201+a202);
  a203=arg[4]? arg[4][29] : 0;
  a204=(a203*a010);
  a204=(a204*a137);
  a201=(a201+a204);
  a137=arg[4]? arg[4][34] : 0;
  a137=(a137*a005);
  a137=(a137*a006);
  a201=(a201+a137);
  a205=arg[4]? arg[4][27] : 0;
  a205=(a205*a006);
  a205=(a205*a139);
  a201=(a201+a205);
  a175=(a175*a107);
  a201=(a201-a175);
  a139=(a031*a008);
  a206=(a139*a009);
  a201=(a201-a206);
  a207=(a186*a009);
  a201=(a201-a207);
  a154=(a154*a006);
  a201=(a201-a154);
  a179=(a179*a107);
  a201=(a201+a179);
  a208=(a140*a119);
  a201=(a201+a208);
  a126=(a126*a129);
  a201=(a201+a126);
  a106=(a106*a068);
  a106=(a106*a002);
  a201=(a201-a106);
  a117=(a117*a119);
  a201=(a201-a117);
  a118=(a118*a129);
  a201=(a201-a118);
  a123=(a123*a068);
  a123=(a123*a002);
  a201=(a201+a123);
  a209=(a146*a029);
  a210=(a209*a147);
  a210=(a201+a210);
  a211=(a046*a210);
  a132=(a132+a211);
  a211=arg[0]? arg[0][21] : 0;
  a108=(a108*a211);
  a108=(a108+a110);
  a110=(a211*a108);
  a105=(a105-a110);
  a110=arg[0]? arg[0][20] : 0;
  a112=(a112*a110);
  a112=(a112+a114);
  a114=(a110*a112);
  a105=(a105+a114);
  a105=(a105+a115);
  a115=(a116*a211);
  a114=(a115*a006);
  a105=(a105+a114);
  a212=casadi_sq(a110);
  a213=(a120*a212);
  a105=(a105+a213);
  a213=casadi_sq(a211);
  a120=(a120*a213);
  a105=(a105+a120);
  a105=(a105-a124);
  a116=(a116*a110);
  a124=(a116*a007);
  a105=(a105-a124);
  a120=(a127*a110);
  a214=(a120*a129);
  a105=(a105-a214);
  a127=(a127*a211);
  a214=(a127*a131);
  a105=(a105-a214);
  a104=(a104*a105);
  a214=(a133*a211);
  a214=(a214*a005);
  a215=(a008*a112);
  a214=(a214-a215);
  a135=(a135*a211);
  a215=casadi_fabs(a211);
  a135=(a135*a215);
  a214=(a214+a135);
  a214=(a214+a136);
  a214=(a214+a138);
  a214=(a214+a140);
  a214=(a214+a143);
  a141=(a141*a213);
  a214=(a214+a141);
  a214=(a214-a144);
  a115=(a115*a005);
  a214=(a214-a115);
  a214=(a214+a145);
  a120=(a120*a119);
  a214=(a214-a120);
  a120=(a116*a211);
  a145=(a120*a131);
  a214=(a214-a145);
  a145=(a211*a029);
  a145=(a006+a145);
  a144=(a146*a145);
  a214=(a214+a144);
  a144=(a044*a214);
  a104=(a104+a144);
  a144=(a008*a108);
  a150=(a150*a110);
  a141=casadi_fabs(a110);
  a150=(a150*a141);
  a144=(a144+a150);
  a144=(a144+a151);
  a144=(a144+a153);
  a116=(a116*a005);
  a144=(a144+a116);
  a144=(a144+a142);
  a155=(a155*a212);
  a144=(a144+a155);
  a144=(a144-a156);
  a133=(a133*a110);
  a133=(a133*a005);
  a144=(a144-a133);
  a144=(a144-a157);
  a144=(a144+a158);
  a127=(a127*a119);
  a144=(a144-a127);
  a120=(a120*a129);
  a144=(a144-a120);
  a120=(a110*a029);
  a120=(a007-a120);
  a146=(a146*a120);
  a144=(a144+a146);
  a146=(a021*a144);
  a104=(a104+a146);
  a032=(a032*a110);
  a032=(a032+a162);
  a162=(a211*a032);
  a160=(a160-a162);
  a162=(a007*a108);
  a160=(a160-a162);
  a039=(a039*a211);
  a039=(a039+a166);
  a166=(a110*a039);
  a160=(a160+a166);
  a166=(a006*a112);
  a160=(a160+a166);
  a031=(a031*a110);
  a031=(a031*a211);
  a160=(a160+a031);
  a160=(a160+a169);
  a038=(a038*a110);
  a038=(a038*a211);
  a160=(a160-a038);
  a160=(a160+a172);
  a038=(a116*a129);
  a160=(a160+a038);
  a038=(a115*a131);
  a160=(a160+a038);
  a160=(a160-a176);
  a160=(a160-a177);
  a160=(a160-a178);
  a160=(a160+a180);
  a160=(a160-a182);
  a159=(a159*a160);
  a104=(a104+a159);
  a039=(a008*a039);
  a112=(a005*a112);
  a039=(a039+a112);
  a039=(a171-a039);
  a184=(a184*a211);
  a039=(a039+a184);
  a184=(a186*a211);
  a039=(a039+a184);
  a188=(a188*a110);
  a188=(a188*a141);
  a039=(a039+a188);
  a039=(a039+a152);
  a039=(a039+a190);
  a039=(a039+a191);
  a188=(a192*a211);
  a039=(a039-a188);
  a039=(a039+a194);
  a039=(a039+a195);
  a188=(a114*a131);
  a039=(a039+a188);
  a039=(a039-a181);
  a116=(a116*a119);
  a039=(a039-a116);
  a131=(a124*a131);
  a039=(a039-a131);
  a039=(a039-a198);
  a200=(a200*a120);
  a039=(a039+a200);
  a200=(a027*a039);
  a104=(a104+a200);
  a032=(a008*a032);
  a108=(a005*a108);
  a032=(a032+a108);
  a192=(a192*a110);
  a032=(a032+a192);
  a203=(a203*a211);
  a203=(a203*a215);
  a032=(a032+a203);
  a032=(a032+a137);
  a032=(a032+a205);
  a032=(a032-a175);
  a139=(a139*a110);
  a032=(a032-a139);
  a186=(a186*a110);
  a032=(a032-a186);
  a032=(a032-a154);
  a032=(a032+a179);
  a032=(a032+a208);
  a124=(a124*a129);
  a032=(a032+a124);
  a032=(a032-a106);
  a115=(a115*a119);
  a032=(a032-a115);
  a114=(a114*a129);
  a032=(a032-a114);
  a032=(a032+a123);
  a209=(a209*a145);
  a032=(a032+a209);
  a209=(a046*a032);
  a104=(a104+a209);
  a209=(a132-a104);
  a145=arg[2]? arg[2][8] : 0;
  a114=(-a145);
  a129=arg[0]? arg[0][22] : 0;
  a115=(a129+a077);
  a115=(a115+a100);
  a119=(a054/a115);
  a124=(a049*a051);
  a186=arg[0]? arg[0][18] : 0;
  a139=casadi_sq(a186);
  a139=(a124*a139);
  a203=arg[2]? arg[2][3] : 0;
  a215=(a051*a186);
  a192=(a049*a003);
  a108=(2.*a053);
  a192=(a192+a108);
  a215=(a215*a192);
  a192=(a049*a053);
  a108=(2.*a003);
  a192=(a192+a108);
  a192=(a051*a192);
  a108=(a009*a055);
  a200=(a010*a002);
  a108=(a108-a200);
  a200=(a192*a108);
  a200=(a215+a200);
  a120=arg[0]? arg[0][19] : 0;
  a131=(a064*a120);
  a116=(a049*a004);
  a188=(2.*a066);
  a116=(a116+a188);
  a131=(a131*a116);
  a200=(a200+a131);
  a116=(a049*a066);
  a188=(2.*a004);
  a116=(a116+a188);
  a116=(a064*a116);
  a188=(a009/a068);
  a188=(a188*a002);
  a141=(a010/a068);
  a141=(a141*a055);
  a188=(a188+a141);
  a141=(a116*a188);
  a200=(a200+a141);
  a141=(a203*a200);
  a184=arg[2]? arg[2][4] : 0;
  a112=(a003-a053);
  a112=casadi_sq(a112);
  a159=(a051*a112);
  a038=(a004-a066);
  a038=casadi_sq(a038);
  a031=(a064*a038);
  a159=(a159+a031);
  a031=(a184*a159);
  a141=(a141+a031);
  a141=(a139-a141);
  a166=(a049*a064);
  a162=casadi_sq(a120);
  a162=(a166*a162);
  a141=(a141+a162);
  a146=(a124*a053);
  a127=arg[3]? arg[3][8] : 0;
  a158=casadi_sq(a127);
  a157=arg[3]? arg[3][4] : 0;
  a133=(-a157);
  a156=arg[3]? arg[3][6] : 0;
  a155=arg[2]? arg[2][32] : 0;
  a142=arg[2]? arg[2][33] : 0;
  a153=(a016-a142);
  a151=arg[2]? arg[2][30] : 0;
  a150=(1./a151);
  a143=arg[2]? arg[2][31] : 0;
  a150=(a150/a143);
  a140=cos(a004);
  a138=(a140*a002);
  a136=(a138*a107);
  a135=sin(a004);
  a216=(a055*a135);
  a136=(a136-a216);
  a136=(a006*a136);
  a217=(a002*a135);
  a218=(a055*a140);
  a219=(a218*a107);
  a219=(a217+a219);
  a219=(a007*a219);
  a136=(a136+a219);
  a140=(a005*a140);
  a140=(a140*a068);
  a136=(a136+a140);
  a140=(a005*a068);
  a219=(a006*a002);
  a219=(a219*a107);
  a219=(a140+a219);
  a220=(a007*a055);
  a221=(a220*a107);
  a219=(a219+a221);
  a221=(a136*a219);
  a150=(a150/a221);
  a222=arg[2]? arg[2][34] : 0;
  a223=(a016-a222);
  a150=(a150*a223);
  a223=(a006*a068);
  a223=(a223*a002);
  a224=(a005*a107);
  a224=(a223-a224);
  a220=(a220*a068);
  a224=(a224+a220);
  a225=(a136*a224);
  a225=(a225*a151);
  a225=(a225*a143);
  a226=(a136*a151);
  a226=(a226*a143);
  a227=arg[1]? arg[1][3] : 0;
  a226=(a226*a227);
  a225=(a225-a226);
  a226=(a049*a136);
  a226=(a226*a151);
  a228=arg[2]? arg[2][29] : 0;
  a226=(a226*a228);
  a229=arg[1]? arg[1][5] : 0;
  a226=(a226*a229);
  a225=(a225+a226);
  a226=(2.*a136);
  a230=(a226*a151);
  a230=(a230*a228);
  a231=(a006*a055);
  a231=(a231*a068);
  a232=(a007*a068);
  a232=(a232*a002);
  a231=(a231-a232);
  a232=(a009*a002);
  a233=tan(a003);
  a232=(a232*a233);
  a232=(a008+a232);
  a234=(a010*a055);
  a234=(a234*a233);
  a232=(a232+a234);
  a231=(a231*a232);
  a234=(a108*a219);
  a231=(a231-a234);
  a234=arg[4]? arg[4][41] : 0;
  a234=(a234*a111);
  a235=arg[4]? arg[4][42] : 0;
  a147=(a005*a147);
  a012=(a012*a025);
  a147=(a147-a012);
  a012=(a028*a147);
  a134=(a134+a012);
  a235=(a235*a134);
  a234=(a234+a235);
  a235=arg[4]? arg[4][43] : 0;
  a128=(a005*a128);
  a011=(a011*a025);
  a128=(a128-a011);
  a011=(a028*a128);
  a149=(a149+a011);
  a235=(a235*a149);
  a234=(a234+a235);
  a235=arg[4]? arg[4][44] : 0;
  a011=(a109*a007);
  a163=(a163-a011);
  a163=(a163+a167);
  a167=(a113*a006);
  a163=(a163+a167);
  a163=(a163+a168);
  a163=(a163+a169);
  a163=(a163-a170);
  a163=(a163+a172);
  a163=(a163+a173);
  a163=(a163+a174);
  a163=(a163-a176);
  a163=(a163-a177);
  a163=(a163-a178);
  a163=(a163+a180);
  a163=(a163-a182);
  a182=(a235*a163);
  a182=(a234+a182);
  a180=arg[4]? arg[4][45] : 0;
  a113=(a113*a005);
  a165=(a165+a113);
  a171=(a171-a165);
  a171=(a171+a185);
  a171=(a171+a187);
  a171=(a171+a189);
  a171=(a171+a152);
  a171=(a171+a190);
  a171=(a171+a191);
  a171=(a171-a193);
  a171=(a171+a194);
  a171=(a171+a195);
  a171=(a171+a196);
  a171=(a171-a181);
  a171=(a171-a125);
  a171=(a171-a197);
  a036=(a036*a029);
  a036=(a036*a128);
  a171=(a171+a036);
  a171=(a171-a198);
  a128=(a180*a171);
  a182=(a182+a128);
  a128=arg[4]? arg[4][46] : 0;
  a109=(a109*a005);
  a161=(a161+a109);
  a161=(a161+a202);
  a161=(a161+a204);
  a161=(a161+a137);
  a161=(a161+a205);
  a161=(a161-a175);
  a161=(a161-a206);
  a161=(a161-a207);
  a161=(a161-a154);
  a161=(a161+a179);
  a161=(a161+a208);
  a161=(a161+a126);
  a161=(a161-a106);
  a161=(a161-a117);
  a161=(a161-a118);
  a161=(a161+a123);
  a028=(a028*a029);
  a028=(a028*a147);
  a161=(a161+a028);
  a147=(a128*a161);
  a182=(a182+a147);
  a147=(a182*a107);
  a231=(a231-a147);
  a147=arg[4]? arg[4][47] : 0;
  a147=(a147*a111);
  a123=arg[4]? arg[4][48] : 0;
  a123=(a123*a134);
  a147=(a147+a123);
  a123=arg[4]? arg[4][49] : 0;
  a123=(a123*a149);
  a147=(a147+a123);
  a123=arg[4]? arg[4][50] : 0;
  a123=(a123*a163);
  a147=(a147+a123);
  a123=arg[4]? arg[4][51] : 0;
  a123=(a123*a171);
  a147=(a147+a123);
  a123=arg[4]? arg[4][52] : 0;
  a123=(a123*a161);
  a147=(a147+a123);
  a123=(a147*a068);
  a123=(a123*a002);
  a231=(a231+a123);
  a123=arg[4]? arg[4][53] : 0;
  a123=(a123*a111);
  a118=arg[4]? arg[4][54] : 0;
  a118=(a118*a134);
  a123=(a123+a118);
  a118=arg[4]? arg[4][55] : 0;
  a118=(a118*a149);
  a123=(a123+a118);
  a118=arg[4]? arg[4][56] : 0;
  a118=(a118*a163);
  a123=(a123+a118);
  a118=arg[4]? arg[4][57] : 0;
  a118=(a118*a171);
  a123=(a123+a118);
  a118=arg[4]? arg[4][58] : 0;
  a118=(a118*a161);
  a123=(a123+a118);
  a118=(a123*a055);
  a118=(a118*a068);
  a231=(a231+a118);
  a230=(a230*a231);
  a225=(a225+a230);
  a230=arg[2]? arg[2][24] : 0;
  a223=(a223*a135);
  a118=(a005*a135);
  a118=(a118*a107);
  a223=(a223-a118);
  a220=(a220*a135);
  a223=(a223+a220);
  a220=(2.*a223);
  a118=arg[2]? arg[2][20] : 0;
  a161=(a220*a118);
  a171=arg[1]? arg[1][0] : 0;
  a000=(a000-a171);
  a161=(a161*a000);
  a171=(-a219);
  a171=(2.*a171);
  a163=arg[2]? arg[2][21] : 0;
  a149=(a171*a163);
  a134=arg[1]? arg[1][1] : 0;
  a001=(a001-a134);
  a149=(a149*a001);
  a161=(a161+a149);
  a149=(a230*a161);
  a134=(a016-a230);
  a161=(a134*a161);
  a149=(a149+a161);
  a161=arg[2]? arg[2][27] : 0;
  a117=casadi_sq(a149);
  a161=(a161+a117);
  a226=(a226*a118);
  a226=(a226*a000);
  a106=(a230*a226);
  a226=(a134*a226);
  a106=(a106+a226);
  a226=casadi_sq(a106);
  a161=(a161+a226);
  a126=(a149/a161);
  a208=(a049*a118);
  a217=(a217*a107);
  a218=(a218+a217);
  a217=(a006*a218);
  a216=(a216*a107);
  a216=(a216-a138);
  a138=(a007*a216);
  a217=(a217+a138);
  a140=(a140*a135);
  a217=(a217+a140);
  a140=casadi_sq(a217);
  a140=(a208*a140);
  a138=arg[1]? arg[1][2] : 0;
  a179=casadi_sq(a138);
  a208=(a208*a179);
  a140=(a140+a208);
  a208=(a049*a163);
  a179=casadi_sq(a224);
  a179=(a208*a179);
  a140=(a140+a179);
  a179=casadi_sq(a227);
  a208=(a208*a179);
  a140=(a140+a208);
  a208=arg[2]? arg[2][23] : 0;
  a179=(a118*a208);
  a154=casadi_sq(a000);
  a179=(a179*a154);
  a140=(a140-a179);
  a179=(a163*a208);
  a207=casadi_sq(a001);
  a179=(a179*a207);
  a140=(a140-a179);
  a179=(a049*a217);
  a179=(a179*a118);
  a206=(a179*a000);
  a140=(a140+a206);
  a175=(a049*a224);
  a175=(a175*a163);
  a205=(a175*a001);
  a140=(a140+a205);
  a137=(2.*a118);
  a204=arg[1]? arg[1][4] : 0;
  a202=(a137*a204);
  a202=(a202*a000);
  a140=(a140+a202);
  a202=(2.*a163);
  a109=(a202*a229);
  a109=(a109*a001);
  a140=(a140+a109);
  a109=4.;
  a197=(a109*a217);
  a197=(a197*a118);
  a197=(a197*a138);
  a140=(a140+a197);
  a197=(a109*a224);
  a197=(a197*a163);
  a197=(a197*a227);
  a140=(a140+a197);
  a197=arg[2]? arg[2][22] : 0;
  a179=(a179*a197);
  a179=(a179*a000);
  a140=(a140+a179);
  a175=(a175*a197);
  a175=(a175*a001);
  a140=(a140+a175);
  a175=(a137*a197);
  a175=(a175*a138);
  a175=(a175*a000);
  a140=(a140+a175);
  a175=(a202*a197);
  a175=(a175*a227);
  a175=(a175*a001);
  a140=(a140+a175);
  a140=(a230*a140);
  a175=(a118*a197);
  a175=(a175*a154);
  a179=(a163*a197);
  a179=(a179*a207);
  a175=(a175+a179);
  a206=(a206-a175);
  a206=(a206+a205);
  a205=(a137*a138);
  a205=(a205*a000);
  a206=(a206+a205);
  a205=(a202*a227);
  a205=(a205*a001);
  a206=(a206+a205);
  a206=(a134*a206);
  a140=(a140+a206);
  a206=(a126*a140);
  a206=(a206*a136);
  a206=(a206*a219);
  a206=(a206*a151);
  a206=(a206*a143);
  a225=(a225-a206);
  a225=(a150*a225);
  a206=(a136/a221);
  a205=(a227-a224);
  a175=(a126*a219);
  a175=(a140*a175);
  a205=(a205+a175);
  a205=(a143*a205);
  a175=(2.*a228);
  a179=(a229-a231);
  a175=(a175*a179);
  a205=(a205+a175);
  a206=(a206*a205);
  a206=(a222*a206);
  a225=(a225-a206);
  a206=(a153*a225);
  a175=(a117/a161);
  a175=(a016-a175);
  a175=(a175*a142);
  a175=(a175*a225);
  a206=(a206+a175);
  a175=(a149*a106);
  a175=(a175/a161);
  a175=(a175*a142);
  a221=(a223/a221);
  a221=(a221*a205);
  a205=(a138-a217);
  a126=(a126*a223);
  a179=(a106/a161);
  a125=(a179*a136);
  a126=(a126+a125);
  a126=(a140*a126);
  a205=(a205-a126);
  a205=(a151*a205);
  a126=arg[2]? arg[2][28] : 0;
  a125=(2.*a126);
  a147=(a147*a218);
  a123=(a123*a216);
  a147=(a147+a123);
  a123=(a108*a223);
  a147=(a147+a123);
  a006=(a006*a216);
  a007=(a007*a218);
  a006=(a006-a007);
  a006=(a006*a232);
  a147=(a147+a006);
  a006=(a188*a136);
  a147=(a147+a006);
  a182=(a182*a068);
  a182=(a182*a135);
  a147=(a147+a182);
  a182=(a204-a147);
  a125=(a125*a182);
  a205=(a205+a125);
  a205=(a205/a136);
  a221=(a221+a205);
  a222=(a222*a221);
  a221=(a223*a151);
  a221=(a221*a143);
  a221=(a221*a227);
  a205=(a219*a217);
  a205=(a205*a151);
  a205=(a205*a143);
  a221=(a221-a205);
  a205=(a223*a224);
  a205=(a205*a151);
  a205=(a205*a143);
  a221=(a221-a205);
  a205=(a219*a151);
  a205=(a205*a143);
  a205=(a205*a138);
  a221=(a221+a205);
  a223=(a049*a223);
  a223=(a223*a151);
  a223=(a223*a228);
  a223=(a223*a231);
  a221=(a221+a223);
  a223=(a049*a219);
  a223=(a223*a143);
  a223=(a223*a126);
  a223=(a223*a204);
  a221=(a221-a223);
  a220=(a220*a151);
  a220=(a220*a228);
  a220=(a220*a229);
  a221=(a221+a220);
  a171=(a171*a143);
  a171=(a171*a126);
  a171=(a171*a147);
  a221=(a221+a171);
  a179=(a179*a140);
  a179=(a179*a136);
  a179=(a179*a219);
  a179=(a179*a151);
  a179=(a179*a143);
  a221=(a221-a179);
  a150=(a150*a221);
  a222=(a222+a150);
  a150=(a175*a222);
  a206=(a206-a150);
  a206=(a155*a206);
  a150=arg[0]? arg[0][25] : 0;
  a221=(a150+a117);
  a221=(a221+a226);
  a149=(a149/a221);
  a179=(a149*a140);
  a206=(a206+a179);
  a179=arg[2]? arg[2][40] : 0;
  a149=(a149*a179);
  a143=arg[2]? arg[2][35] : 0;
  a151=arg[0]? arg[0][26] : 0;
  a219=casadi_sq(a206);
  a153=(a153*a222);
  a175=(a175*a225);
  a153=(a153-a175);
  a161=(a226/a161);
  a016=(a016-a161);
  a016=(a016*a142);
  a016=(a016*a222);
  a153=(a153+a016);
  a155=(a155*a153);
  a106=(a106/a221);
  a140=(a106*a140);
  a155=(a155+a140);
  a140=casadi_sq(a155);
  a219=(a219+a140);
  a219=sqrt(a219);
  a140=(a151*a219);
  a143=(a143+a140);
  a149=(a149*a143);
  a140=0.;
  a153=arg[2]? arg[2][39] : 0;
  a016=(a140<a153);
  a217=(a217-a138);
  a137=(a137*a217);
  a137=(a137*a000);
  a224=(a224-a227);
  a202=(a202*a224);
  a202=(a202*a001);
  a137=(a137+a202);
  a118=(a118*a154);
  a163=(a163*a207);
  a118=(a118+a163);
  a163=(a197*a118);
  a137=(a137+a163);
  a163=arg[0]? arg[0][27] : 0;
  a208=(a208*a163);
  a137=(a137+a208);
  a230=(a230*a137);
  a197=(a197*a163);
  a197=(a118+a197);
  a134=(a134*a197);
  a230=(a230+a134);
  a134=casadi_fabs(a230);
  a153=(a153+a134);
  a153=(a230/a153);
  a153=(a016?a153:0);
  a016=(!a016);
  a197=casadi_sign(a230);
  a016=(a016?a197:0);
  a153=(a153+a016);
  a149=(a149*a153);
  a206=(a206-a149);
  a149=(-a156);
  a206=casadi_fmax(a206,a149);
  a156=casadi_fmin(a156,a206);
  a206=(a003+a156);
  a133=casadi_fmax(a133,a206);
  a157=casadi_fmin(a157,a133);
  a133=(a157-a053);
  a133=(a158*a133);
  a127=(a049*a127);
  a206=arg[3]? arg[3][9] : 0;
  a127=(a127*a206);
  a206=(a127*a186);
  a133=(a133+a206);
  a206=(a146*a133);
  a141=(a141+a206);
  a149=(a124*a121);
  a016=casadi_sq(a055);
  a149=(a149*a016);
  a141=(a141+a149);
  a149=(a124*a122);
  a197=casadi_sq(a002);
  a149=(a149*a197);
  a141=(a141+a149);
  a149=(a166*a066);
  a137=arg[3]? arg[3][5] : 0;
  a208=(-a137);
  a202=arg[3]? arg[3][7] : 0;
  a106=(a106*a179);
  a106=(a106*a143);
  a106=(a106*a153);
  a155=(a155-a106);
  a106=(-a202);
  a155=casadi_fmax(a155,a106);
  a202=casadi_fmin(a202,a155);
  a155=(a004+a202);
  a208=casadi_fmax(a208,a155);
  a137=casadi_fmin(a137,a208);
  a208=(a137-a066);
  a158=(a158*a208);
  a127=(a127*a120);
  a158=(a158+a127);
  a127=(a149*a158);
  a141=(a141+a127);
  a208=(2.*a051);
  a155=(a208*a003);
  a106=(a155*a133);
  a141=(a141+a106);
  a153=(2.*a064);
  a143=(a153*a004);
  a001=(a143*a158);
  a141=(a141+a001);
  a224=-4.;
  a227=(a224*a051);
  a000=(a227*a010);
  a000=(a000*a186);
  a000=(a000*a002);
  a141=(a141+a000);
  a000=(a049*a132);
  a217=(a000*a051);
  a217=(a217*a003);
  a217=(a217*a055);
  a141=(a141+a217);
  a217=arg[4]? arg[4][71] : 0;
  a111=(a217*a111);
  a148=(a030*a148);
  a111=(a111+a148);
  a130=(a047*a130);
  a111=(a111+a130);
  a130=arg[4]? arg[4][74] : 0;
  a148=(a130*a164);
  a111=(a111+a148);
  a199=(a048*a199);
  a111=(a111+a199);
  a210=(a035*a210);
  a111=(a111+a210);
  a210=(a049*a111);
  a199=(a210*a051);
  a199=(a199*a053);
  a199=(a199*a002);
  a141=(a141+a199);
  a199=(a166*a121);
  a148=casadi_sq(a068);
  a199=(a199/a148);
  a199=(a199*a197);
  a141=(a141+a199);
  a199=(a166*a122);
  a199=(a199*a016);
  a199=(a199/a148);
  a141=(a141+a199);
  a132=(2.*a132);
  a199=(a132*a051);
  a199=(a199*a053);
  a199=(a199*a055);
  a141=(a141+a199);
  a199=(2.*a111);
  a138=(a199*a051);
  a138=(a138*a003);
  a138=(a138*a002);
  a141=(a141+a138);
  a138=(a109*a051);
  a222=(a138*a009);
  a142=(a222*a186);
  a142=(a142*a055);
  a141=(a141+a142);
  a000=(a000*a064);
  a000=(a000*a004);
  a000=(a000/a068);
  a000=(a000*a002);
  a141=(a141+a000);
  a210=(a210*a064);
  a210=(a210*a004);
  a210=(a210/a068);
  a210=(a210*a055);
  a141=(a141+a210);
  a210=(a124*a008);
  a000=(a210*a009);
  a000=(a000*a053);
  a000=(a000*a002);
  a141=(a141+a000);
  a000=(a210*a010);
  a000=(a000*a053);
  a000=(a000*a055);
  a141=(a141+a000);
  a000=(a146*a121);
  a000=(a000*a197);
  a000=(a000*a233);
  a141=(a141+a000);
  a000=(a146*a122);
  a000=(a000*a016);
  a000=(a000*a233);
  a141=(a141+a000);
  a132=(a132*a064);
  a132=(a132*a066);
  a132=(a132/a068);
  a132=(a132*a002);
  a141=(a141+a132);
  a199=(a199*a064);
  a199=(a199*a066);
  a199=(a199/a068);
  a199=(a199*a055);
  a141=(a141+a199);
  a199=(a208*a008);
  a132=(a199*a009);
  a132=(a132*a003);
  a132=(a132*a002);
  a141=(a141+a132);
  a132=(a199*a010);
  a132=(a132*a003);
  a132=(a132*a055);
  a141=(a141+a132);
  a132=(a155*a121);
  a132=(a132*a197);
  a132=(a132*a233);
  a141=(a141+a132);
  a132=(a155*a122);
  a132=(a132*a016);
  a132=(a132*a233);
  a141=(a141+a132);
  a222=(a222*a010);
  a132=(a222*a055);
  a132=(a132*a002);
  a141=(a141+a132);
  a109=(a109*a064);
  a109=(a109*a120);
  a132=(a109*a009);
  a132=(a132/a068);
  a132=(a132*a002);
  a141=(a141+a132);
  a132=(a109*a010);
  a132=(a132/a068);
  a132=(a132*a055);
  a141=(a141+a132);
  a224=(a224*a064);
  a132=(a224*a009);
  a132=(a132*a010);
  a132=(a132/a148);
  a132=(a132*a055);
  a132=(a132*a002);
  a141=(a141+a132);
  a132=(a166*a008);
  a000=(a132*a004);
  a142=(a000*a009);
  a142=(a142/a068);
  a142=(a142*a055);
  a141=(a141+a142);
  a132=(a132*a066);
  a142=(a132*a010);
  a142=(a142/a068);
  a142=(a142*a002);
  a141=(a141+a142);
  a008=(a153*a008);
  a142=(a008*a004);
  a161=(a142*a010);
  a161=(a161/a068);
  a161=(a161*a002);
  a141=(a141+a161);
  a008=(a008*a066);
  a161=(a008*a009);
  a161=(a161/a068);
  a161=(a161*a055);
  a141=(a141+a161);
  a161=(a227*a009);
  a161=(a161*a010);
  a161=(a161*a053);
  a161=(a161*a055);
  a161=(a161*a002);
  a161=(a161*a233);
  a141=(a141+a161);
  a161=(a166*a004);
  a175=(a161*a009);
  a175=(a175*a010);
  a175=(a175*a016);
  a225=(a175/a068);
  a225=(a225*a233);
  a141=(a141+a225);
  a175=(a175/a148);
  a175=(a175*a107);
  a141=(a141+a175);
  a175=(a161*a121);
  a225=(a175/a068);
  a225=(a225*a055);
  a225=(a225*a002);
  a225=(a225*a233);
  a141=(a141+a225);
  a175=(a175/a148);
  a175=(a175*a055);
  a175=(a175*a002);
  a175=(a175*a107);
  a141=(a141+a175);
  a175=(a149*a009);
  a175=(a175*a010);
  a225=(a175/a068);
  a225=(a225*a197);
  a225=(a225*a233);
  a141=(a141+a225);
  a175=(a175/a148);
  a175=(a175*a197);
  a175=(a175*a107);
  a141=(a141+a175);
  a175=(a149*a122);
  a225=(a175/a068);
  a225=(a225*a055);
  a225=(a225*a002);
  a225=(a225*a233);
  a141=(a141+a225);
  a175=(a175/a148);
  a175=(a175*a055);
  a175=(a175*a002);
  a175=(a175*a107);
  a141=(a141+a175);
  a175=(a143*a009);
  a175=(a175*a010);
  a225=(a175/a068);
  a225=(a225*a197);
  a225=(a225*a233);
  a141=(a141+a225);
  a175=(a175/a148);
  a175=(a175*a197);
  a175=(a175*a107);
  a141=(a141+a175);
  a122=(a143*a122);
  a175=(a122/a068);
  a175=(a175*a055);
  a175=(a175*a002);
  a175=(a175*a233);
  a141=(a141+a175);
  a122=(a122/a148);
  a122=(a122*a055);
  a122=(a122*a002);
  a122=(a122*a107);
  a141=(a141+a122);
  a153=(a153*a066);
  a122=(a153*a009);
  a122=(a122*a010);
  a122=(a122*a016);
  a175=(a122/a068);
  a175=(a175*a233);
  a141=(a141+a175);
  a122=(a122/a148);
  a122=(a122*a107);
  a141=(a141+a122);
  a121=(a153*a121);
  a122=(a121/a068);
  a122=(a122*a055);
  a122=(a122*a002);
  a122=(a122*a233);
  a141=(a141+a122);
  a121=(a121/a148);
  a121=(a121*a055);
  a121=(a121*a002);
  a121=(a121*a107);
  a141=(a141+a121);
  a222=(a222*a003);
  a222=(a222*a055);
  a222=(a222*a002);
  a222=(a222*a233);
  a141=(a141+a222);
  a222=(a119*a141);
  a121=casadi_fmax(a114,a222);
  a121=casadi_fmin(a145,a121);
  a122=(a022*a121);
  a209=(a209+a122);
  a122=(a081/a115);
  a141=(a122*a141);
  a175=casadi_fmax(a114,a141);
  a175=casadi_fmin(a145,a175);
  a225=(a045*a175);
  a209=(a209+a225);
  a225=(a110*a055);
  a136=(a211*a002);
  a225=(a225-a136);
  a192=(a192*a225);
  a215=(a215+a192);
  a215=(a215+a131);
  a131=(a110/a068);
  a131=(a131*a002);
  a192=(a211/a068);
  a192=(a192*a055);
  a131=(a131+a192);
  a116=(a116*a131);
  a215=(a215+a116);
  a215=(a203*a215);
  a215=(a215+a031);
  a139=(a139-a215);
  a139=(a139+a162);
  a139=(a139+a206);
  a206=(a124*a212);
  a206=(a206*a016);
  a139=(a139+a206);
  a206=(a124*a213);
  a206=(a206*a197);
  a139=(a139+a206);
  a139=(a139+a127);
  a139=(a139+a106);
  a139=(a139+a001);
  a001=(a227*a211);
  a001=(a001*a186);
  a001=(a001*a002);
  a139=(a139+a001);
  a001=(a049*a104);
  a106=(a001*a051);
  a106=(a106*a003);
  a106=(a106*a055);
  a139=(a139+a106);
  a217=(a217*a105);
  a214=(a030*a214);
  a217=(a217+a214);
  a144=(a047*a144);
  a217=(a217+a144);
  a130=(a130*a160);
  a217=(a217+a130);
  a039=(a048*a039);
  a217=(a217+a039);
  a032=(a035*a032);
  a217=(a217+a032);
  a032=(a049*a217);
  a039=(a032*a051);
  a039=(a039*a053);
  a039=(a039*a002);
  a139=(a139+a039);
  a039=(a166*a212);
  a039=(a039/a148);
  a039=(a039*a197);
  a139=(a139+a039);
  a166=(a166*a213);
  a166=(a166*a016);
  a166=(a166/a148);
  a139=(a139+a166);
  a166=(2.*a104);
  a039=(a166*a051);
  a039=(a039*a053);
  a039=(a039*a055);
  a139=(a139+a039);
  a039=(2.*a217);
  a051=(a039*a051);
  a051=(a051*a003);
  a051=(a051*a002);
  a139=(a139+a051);
  a138=(a138*a110);
  a051=(a138*a186);
  a051=(a051*a055);
  a139=(a139+a051);
  a001=(a001*a064);
  a001=(a001*a004);
  a001=(a001/a068);
  a001=(a001*a002);
  a139=(a139+a001);
  a032=(a032*a064);
  a032=(a032*a004);
  a032=(a032/a068);
  a032=(a032*a055);
  a139=(a139+a032);
  a032=(a210*a110);
  a032=(a032*a053);
  a032=(a032*a002);
  a139=(a139+a032);
  a210=(a210*a211);
  a210=(a210*a053);
  a210=(a210*a055);
  a139=(a139+a210);
  a210=(a146*a212);
  a210=(a210*a197);
  a210=(a210*a233);
  a139=(a139+a210);
  a210=(a146*a213);
  a210=(a210*a016);
  a210=(a210*a233);
  a139=(a139+a210);
  a166=(a166*a064);
  a166=(a166*a066);
  a166=(a166/a068);
  a166=(a166*a002);
  a139=(a139+a166);
  a039=(a039*a064);
  a039=(a039*a066);
  a039=(a039/a068);
  a039=(a039*a055);
  a139=(a139+a039);
  a039=(a199*a110);
  a039=(a039*a003);
  a039=(a039*a002);
  a139=(a139+a039);
  a199=(a199*a211);
  a199=(a199*a003);
  a199=(a199*a055);
  a139=(a139+a199);
  a199=(a155*a212);
  a199=(a199*a197);
  a199=(a199*a233);
  a139=(a139+a199);
  a199=(a155*a213);
  a199=(a199*a016);
  a199=(a199*a233);
  a139=(a139+a199);
  a138=(a138*a211);
  a199=(a138*a055);
  a199=(a199*a002);
  a139=(a139+a199);
  a199=(a109*a110);
  a199=(a199/a068);
  a199=(a199*a002);
  a139=(a139+a199);
  a109=(a109*a211);
  a109=(a109/a068);
  a109=(a109*a055);
  a139=(a139+a109);
  a224=(a224*a110);
  a224=(a224*a211);
  a224=(a224/a148);
  a224=(a224*a055);
  a224=(a224*a002);
  a139=(a139+a224);
  a000=(a000*a110);
  a000=(a000/a068);
  a000=(a000*a055);
  a139=(a139+a000);
  a132=(a132*a211);
  a132=(a132/a068);
  a132=(a132*a002);
  a139=(a139+a132);
  a142=(a142*a211);
  a142=(a142/a068);
  a142=(a142*a002);
  a139=(a139+a142);
  a008=(a008*a110);
  a008=(a008/a068);
  a008=(a008*a055);
  a139=(a139+a008);
  a227=(a227*a110);
  a227=(a227*a211);
  a227=(a227*a053);
  a227=(a227*a055);
  a227=(a227*a002);
  a227=(a227*a233);
  a139=(a139+a227);
  a227=(a161*a110);
  a227=(a227*a211);
  a227=(a227*a016);
  a008=(a227/a068);
  a008=(a008*a233);
  a139=(a139+a008);
  a227=(a227/a148);
  a227=(a227*a107);
  a139=(a139+a227);
  a161=(a161*a212);
  a227=(a161/a068);
  a227=(a227*a055);
  a227=(a227*a002);
  a227=(a227*a233);
  a139=(a139+a227);
  a161=(a161/a148);
  a161=(a161*a055);
  a161=(a161*a002);
  a161=(a161*a107);
  a139=(a139+a161);
  a161=(a149*a110);
  a161=(a161*a211);
  a227=(a161/a068);
  a227=(a227*a197);
  a227=(a227*a233);
  a139=(a139+a227);
  a161=(a161/a148);
  a161=(a161*a197);
  a161=(a161*a107);
  a139=(a139+a161);
  a161=(a149*a213);
  a227=(a161/a068);
  a227=(a227*a055);
  a227=(a227*a002);
  a227=(a227*a233);
  a139=(a139+a227);
  a161=(a161/a148);
  a161=(a161*a055);
  a161=(a161*a002);
  a161=(a161*a107);
  a139=(a139+a161);
  a161=(a143*a110);
  a161=(a161*a211);
  a227=(a161/a068);
  a227=(a227*a197);
  a227=(a227*a233);
  a139=(a139+a227);
  a161=(a161/a148);
  a161=(a161*a197);
  a161=(a161*a107);
  a139=(a139+a161);
  a213=(a143*a213);
  a161=(a213/a068);
  a161=(a161*a055);
  a161=(a161*a002);
  a161=(a161*a233);
  a139=(a139+a161);
  a213=(a213/a148);
  a213=(a213*a055);
  a213=(a213*a002);
  a213=(a213*a107);
  a139=(a139+a213);
  a213=(a153*a110);
  a213=(a213*a211);
  a213=(a213*a016);
  a016=(a213/a068);
  a016=(a016*a233);
  a139=(a139+a016);
  a213=(a213/a148);
  a213=(a213*a107);
  a139=(a139+a213);
  a153=(a153*a212);
  a212=(a153/a068);
  a212=(a212*a055);
  a212=(a212*a002);
  a212=(a212*a233);
  a139=(a139+a212);
  a153=(a153/a148);
  a153=(a153*a055);
  a153=(a153*a002);
  a153=(a153*a107);
  a139=(a139+a153);
  a138=(a138*a003);
  a138=(a138*a055);
  a138=(a138*a002);
  a138=(a138*a233);
  a139=(a139+a138);
  a138=(a119*a139);
  a138=casadi_fmax(a114,a138);
  a138=casadi_fmin(a145,a138);
  a233=(a022*a138);
  a209=(a209-a233);
  a139=(a122*a139);
  a114=casadi_fmax(a114,a139);
  a145=casadi_fmin(a145,a114);
  a114=(a045*a145);
  a209=(a209-a114);
  a082=(a082*a209);
  a139=(a082*a042);
  a111=(a111-a217);
  a121=(a020*a121);
  a111=(a111+a121);
  a175=(a034*a175);
  a111=(a111+a175);
  a138=(a020*a138);
  a111=(a111-a138);
  a145=(a034*a145);
  a111=(a111-a145);
  a085=(a085*a111);
  a175=(a085*a042);
  a139=(a139+a175);
  a175=(a045*a101);
  a021=(a019*a021);
  a021=(a021*a023);
  a021=(a021*a024);
  a021=(a021*a005);
  a027=(a019*a027);
  a027=(a027*a023);
  a027=(a027*a024);
  a027=(a027*a005);
  a027=(a027*a029);
  a021=(a021-a027);
  a021=(a018*a021);
  a235=(a235*a164);
  a234=(a234+a235);
  a183=(a183+a036);
  a183=(a183-a198);
  a180=(a180*a183);
  a234=(a234+a180);
  a201=(a201+a028);
  a128=(a128*a201);
  a234=(a234+a128);
  a021=(a021*a234);
  a128=(a019*a023);
  a128=(a128*a017);
  a128=(a128*a024);
  a128=(a128*a005);
  a128=(a128*a029);
  a033=(a128/a033);
  a033=(a033*a234);
  a021=(a021-a033);
  a146=(a146*a055);
  a155=(a155*a055);
  a146=(a146+a155);
  a149=(a149/a068);
  a155=(a149*a002);
  a146=(a146+a155);
  a143=(a143/a068);
  a155=(a143*a002);
  a146=(a146+a155);
  a021=(a021*a146);
  a047=(a019*a047);
  a047=(a047*a023);
  a047=(a047*a024);
  a047=(a047*a005);
  a048=(a019*a048);
  a048=(a048*a023);
  a048=(a048*a024);
  a048=(a048*a005);
  a048=(a048*a029);
  a047=(a047-a048);
  a047=(a018*a047);
  a047=(a047*a234);
  a124=(a124*a003);
  a124=(a124*a002);
  a208=(a208*a053);
  a208=(a208*a002);
  a124=(a124+a208);
  a149=(a149*a055);
  a124=(a124+a149);
  a143=(a143*a055);
  a124=(a124+a143);
  a047=(a047*a124);
  a021=(a021+a047);
  a065=(a065/a068);
  a065=(a065*a002);
  a047=(a070/a068);
  a047=(a047*a055);
  a065=(a065+a047);
  a065=(a120*a065);
  a021=(a021+a065);
  a065=(a052*a055);
  a062=(a062*a002);
  a065=(a065+a062);
  a065=(a186*a065);
  a021=(a021+a065);
  a057=(a057*a002);
  a065=(a060*a055);
  a057=(a057+a065);
  a067=(a067/a148);
  a067=(a067*a002);
  a067=(a067*a107);
  a057=(a057+a067);
  a071=(a071/a148);
  a071=(a071*a055);
  a071=(a071*a107);
  a057=(a057+a071);
  a073=(a073/a148);
  a073=(a073*a002);
  a073=(a073*a107);
  a057=(a057+a073);
  a076=(a076/a148);
  a076=(a076*a055);
  a076=(a076*a107);
  a057=(a057+a076);
  a057=(a108*a057);
  a021=(a021+a057);
  a072=(a072/a068);
  a072=(a072*a002);
  a057=(a075/a068);
  a057=(a057*a055);
  a072=(a072+a057);
  a072=(a188*a072);
  a021=(a021+a072);
  a052=(a052*a003);
  a052=(a052*a002);
  a058=(a058*a055);
  a052=(a052+a058);
  a060=(a060*a053);
  a060=(a060*a002);
  a052=(a052+a060);
  a063=(a063*a055);
  a052=(a052+a063);
  a069=(a069*a055);
  a052=(a052+a069);
  a070=(a070*a004);
  a070=(a070/a068);
  a070=(a070*a002);
  a052=(a052+a070);
  a074=(a074*a055);
  a052=(a052+a074);
  a075=(a075*a066);
  a075=(a075/a068);
  a075=(a075*a002);
  a052=(a052+a075);
  a052=(a232*a052);
  a021=(a021+a052);
  a052=(2.*a081);
  a075=(a052*a077);
  a074=casadi_sq(a078);
  a075=(a075/a074);
  a070=(a081/a078);
  a075=(a075-a070);
  a075=(a021*a075);
  a044=(a019*a044);
  a044=(a044*a023);
  a044=(a044*a024);
  a044=(a044*a005);
  a046=(a019*a046);
  a046=(a046*a023);
  a046=(a046*a024);
  a046=(a046*a005);
  a046=(a046*a029);
  a044=(a044+a046);
  a044=(a018*a044);
  a044=(a044*a234);
  a044=(a044*a146);
  a030=(a019*a030);
  a030=(a030*a023);
  a030=(a030*a024);
  a030=(a030*a005);
  a019=(a019*a035);
  a019=(a019*a023);
  a019=(a019*a024);
  a019=(a019*a005);
  a019=(a019*a029);
  a030=(a030+a019);
  a018=(a018*a030);
  a018=(a018*a234);
  a128=(a128/a040);
  a128=(a128*a234);
  a018=(a018+a128);
  a018=(a018*a124);
  a044=(a044+a018);
  a090=(a090/a068);
  a090=(a090*a002);
  a018=(a093/a068);
  a018=(a018*a055);
  a090=(a090+a018);
  a090=(a120*a090);
  a044=(a044+a090);
  a090=(a080*a055);
  a088=(a088*a002);
  a090=(a090+a088);
  a090=(a186*a090);
  a044=(a044+a090);
  a083=(a083*a002);
  a090=(a086*a055);
  a083=(a083+a090);
  a091=(a091/a148);
  a091=(a091*a002);
  a091=(a091*a107);
  a083=(a083+a091);
  a094=(a094/a148);
  a094=(a094*a055);
  a094=(a094*a107);
  a083=(a083+a094);
  a096=(a096/a148);
  a096=(a096*a002);
  a096=(a096*a107);
  a083=(a083+a096);
  a099=(a099/a148);
  a099=(a099*a055);
  a099=(a099*a107);
  a083=(a083+a099);
  a108=(a108*a083);
  a044=(a044+a108);
  a095=(a095/a068);
  a095=(a095*a002);
  a108=(a098/a068);
  a108=(a108*a055);
  a095=(a095+a108);
  a188=(a188*a095);
  a044=(a044+a188);
  a080=(a080*a003);
  a080=(a080*a002);
  a084=(a084*a055);
  a080=(a080+a084);
  a086=(a086*a053);
  a086=(a086*a002);
  a080=(a080+a086);
  a089=(a089*a055);
  a080=(a080+a089);
  a092=(a092*a055);
  a080=(a080+a092);
  a093=(a093*a004);
  a093=(a093/a068);
  a093=(a093*a002);
  a080=(a080+a093);
  a097=(a097*a055);
  a080=(a080+a097);
  a098=(a098*a066);
  a098=(a098/a068);
  a098=(a098*a002);
  a080=(a080+a098);
  a232=(a232*a080);
  a044=(a044+a232);
  a232=(2.*a054);
  a080=(a232*a100);
  a080=(a080/a074);
  a098=(a054/a078);
  a080=(a080-a098);
  a080=(a044*a080);
  a075=(a075+a080);
  a080=(a175*a075);
  a098=(a080*a009);
  a139=(a139+a098);
  a098=(a049*a081);
  a098=(a098/a078);
  a081=(a100*a081);
  a081=(2.*a081);
  a081=(a081/a074);
  a098=(a098+a081);
  a098=(a044*a098);
  a232=(a232*a021);
  a232=(a232*a100);
  a232=(a232/a074);
  a098=(a098+a232);
  a232=(a175*a098);
  a081=(a232*a010);
  a139=(a139+a081);
  a081=arg[2]? arg[2][11] : 0;
  a175=(a175*a081);
  a002=(a175*a010);
  a139=(a139+a002);
  a002=(a045*a102);
  a049=(a049*a054);
  a049=(a049/a078);
  a054=(a077*a054);
  a054=(2.*a054);
  a054=(a054/a074);
  a049=(a049+a054);
  a021=(a021*a049);
  a052=(a052*a044);
  a052=(a052*a077);
  a052=(a052/a074);
  a021=(a021+a052);
  a052=(a002*a021);
  a074=(a052*a110);
  a139=(a139-a074);
  a074=(a002*a075);
  a044=(a074*a211);
  a139=(a139-a044);
  a044=arg[2]? arg[2][10] : 0;
  a002=(a002*a044);
  a049=(a002*a110);
  a139=(a139-a049);
  a049=(a045*a075);
  a049=(a049*a041);
  a054=(a049*a009);
  a139=(a139+a054);
  a054=(a045*a098);
  a054=(a054*a041);
  a078=(a054*a010);
  a139=(a139+a078);
  a045=(a045*a081);
  a045=(a045*a041);
  a078=(a045*a010);
  a139=(a139+a078);
  a078=(a034*a102);
  a068=(a078*a075);
  a097=(a068*a009);
  a139=(a139-a097);
  a097=(a078*a098);
  a055=(a097*a010);
  a139=(a139-a055);
  a078=(a078*a081);
  a055=(a078*a010);
  a139=(a139-a055);
  a055=(a034*a103);
  a093=(a055*a021);
  a004=(a093*a110);
  a139=(a139+a004);
  a004=(a055*a075);
  a092=(a004*a211);
  a139=(a139+a092);
  a055=(a055*a044);
  a092=(a055*a110);
  a139=(a139+a092);
  a092=(a034*a021);
  a092=(a092*a041);
  a089=(a092*a110);
  a139=(a139+a089);
  a089=(a034*a075);
  a089=(a089*a041);
  a086=(a089*a211);
  a139=(a139+a086);
  a034=(a034*a044);
  a034=(a034*a041);
  a086=(a034*a110);
  a139=(a139+a086);
  a080=(a080*a110);
  a139=(a139-a080);
  a232=(a232*a211);
  a139=(a139-a232);
  a175=(a175*a211);
  a139=(a139-a175);
  a052=(a052*a009);
  a139=(a139+a052);
  a074=(a074*a010);
  a139=(a139+a074);
  a002=(a002*a009);
  a139=(a139+a002);
  a049=(a049*a110);
  a139=(a139-a049);
  a054=(a054*a211);
  a139=(a139-a054);
  a045=(a045*a211);
  a139=(a139-a045);
  a068=(a068*a110);
  a139=(a139+a068);
  a097=(a097*a211);
  a139=(a139+a097);
  a078=(a078*a211);
  a139=(a139+a078);
  a093=(a093*a009);
  a139=(a139-a093);
  a004=(a004*a010);
  a139=(a139-a004);
  a055=(a055*a009);
  a139=(a139-a055);
  a092=(a092*a009);
  a139=(a139-a092);
  a089=(a089*a010);
  a139=(a139-a089);
  a034=(a034*a009);
  a139=(a139-a034);
  a079=(a079*a111);
  a079=(a079*a102);
  a079=(a079*a102);
  a139=(a139+a079);
  a079=(a082*a101);
  a034=(a079*a103);
  a139=(a139+a034);
  a079=(a079*a041);
  a139=(a139+a079);
  a082=(a082*a103);
  a082=(a082*a041);
  a139=(a139+a082);
  a082=(a085*a101);
  a079=(a082*a103);
  a139=(a139+a079);
  a082=(a082*a041);
  a139=(a139+a082);
  a085=(a085*a103);
  a085=(a085*a041);
  a139=(a139+a085);
  a087=(a087*a209);
  a087=(a087*a102);
  a087=(a087*a102);
  a139=(a139+a087);
  a087=(a026*a139);
  a085=(a015*a101);
  a085=(a085*a037);
  a085=(a085/a043);
  a085=(a085*a139);
  a087=(a087+a085);
  a085=(a015*a102);
  a085=(a085*a037);
  a085=(a085/a043);
  a050=(a050*a111);
  a082=(a050*a042);
  a061=(a061*a209);
  a042=(a061*a042);
  a082=(a082+a042);
  a042=(a022*a101);
  a079=(a042*a075);
  a034=(a079*a110);
  a082=(a082+a034);
  a034=(a042*a098);
  a089=(a034*a211);
  a082=(a082+a089);
  a042=(a042*a081);
  a089=(a042*a211);
  a082=(a082+a089);
  a089=(a022*a102);
  a092=(a089*a021);
  a055=(a092*a009);
  a082=(a082-a055);
  a055=(a089*a075);
  a004=(a055*a010);
  a082=(a082-a004);
  a089=(a089*a044);
  a004=(a089*a009);
  a082=(a082-a004);
  a004=(a022*a075);
  a004=(a004*a041);
  a093=(a004*a110);
  a082=(a082+a093);
  a093=(a022*a098);
  a093=(a093*a041);
  a078=(a093*a211);
  a082=(a082+a078);
  a022=(a022*a081);
  a022=(a022*a041);
  a078=(a022*a211);
  a082=(a082+a078);
  a078=(a020*a102);
  a097=(a078*a075);
  a068=(a097*a110);
  a082=(a082-a068);
  a098=(a078*a098);
  a068=(a098*a211);
  a082=(a082-a068);
  a078=(a078*a081);
  a081=(a078*a211);
  a082=(a082-a081);
  a081=(a020*a103);
  a068=(a081*a021);
  a045=(a068*a009);
  a082=(a082+a045);
  a045=(a081*a075);
  a054=(a045*a010);
  a082=(a082+a054);
  a081=(a081*a044);
  a054=(a081*a009);
  a082=(a082+a054);
  a021=(a020*a021);
  a021=(a021*a041);
  a054=(a021*a009);
  a082=(a082+a054);
  a075=(a020*a075);
  a075=(a075*a041);
  a054=(a075*a010);
  a082=(a082+a054);
  a020=(a020*a044);
  a020=(a020*a041);
  a044=(a020*a009);
  a082=(a082+a044);
  a079=(a079*a009);
  a082=(a082-a079);
  a034=(a034*a010);
  a082=(a082-a034);
  a042=(a042*a010);
  a082=(a082-a042);
  a092=(a092*a110);
  a082=(a082+a092);
  a055=(a055*a211);
  a082=(a082+a055);
  a089=(a089*a110);
  a082=(a082+a089);
  a004=(a004*a009);
  a082=(a082-a004);
  a093=(a093*a010);
  a082=(a082-a093);
  a022=(a022*a010);
  a082=(a082-a022);
  a097=(a097*a009);
  a082=(a082+a097);
  a098=(a098*a010);
  a082=(a082+a098);
  a078=(a078*a010);
  a082=(a082+a078);
  a068=(a068*a110);
  a082=(a082-a068);
  a045=(a045*a211);
  a082=(a082-a045);
  a081=(a081*a110);
  a082=(a082-a081);
  a021=(a021*a110);
  a082=(a082-a021);
  a075=(a075*a211);
  a082=(a082-a075);
  a020=(a020*a110);
  a082=(a082-a020);
  a020=(a050*a101);
  a075=(a020*a103);
  a082=(a082+a075);
  a020=(a020*a041);
  a082=(a082+a020);
  a050=(a050*a103);
  a050=(a050*a041);
  a082=(a082+a050);
  a056=(a056*a209);
  a056=(a056*a102);
  a056=(a056*a102);
  a082=(a082+a056);
  a059=(a059*a111);
  a059=(a059*a102);
  a059=(a059*a102);
  a082=(a082+a059);
  a101=(a061*a101);
  a059=(a101*a103);
  a082=(a082+a059);
  a101=(a101*a041);
  a082=(a082+a101);
  a061=(a061*a103);
  a061=(a061*a041);
  a082=(a082+a061);
  a061=(a085*a082);
  a087=(a087-a061);
  a087=(a014*a087);
  a087=(a087+a222);
  a222=arg[2]? arg[2][19] : 0;
  a119=(a119*a222);
  a061=arg[2]? arg[2][14] : 0;
  a041=arg[0]? arg[0][23] : 0;
  a101=casadi_sq(a087);
  a026=(a026*a082);
  a085=(a085*a139);
  a026=(a026-a085);
  a103=(a015*a103);
  a103=(a103*a037);
  a103=(a103/a043);
  a103=(a103*a082);
  a026=(a026+a103);
  a014=(a014*a026);
  a014=(a014+a141);
  a141=casadi_sq(a014);
  a101=(a101+a141);
  a101=sqrt(a101);
  a141=(a041*a101);
  a061=(a061+a141);
  a119=(a119*a061);
  a141=arg[2]? arg[2][18] : 0;
  a140=(a140<a141);
  a203=(a203*a159);
  a200=(a200+a203);
  a203=arg[0]? arg[0][24] : 0;
  a184=(a184*a203);
  a200=(a200+a184);
  a184=casadi_fabs(a200);
  a141=(a141+a184);
  a141=(a200/a141);
  a141=(a140?a141:0);
  a140=(!a140);
  a026=casadi_sign(a200);
  a140=(a140?a026:0);
  a141=(a141+a140);
  a119=(a119*a141);
  a087=(a087-a119);
  a119=(-a013);
  a087=casadi_fmax(a087,a119);
  a087=casadi_fmin(a013,a087);
  if (res[0]!=0) res[0][14]=a087;
  a122=(a122*a222);
  a122=(a122*a061);
  a122=(a122*a141);
  a014=(a014-a122);
  a014=casadi_fmax(a014,a119);
  a013=casadi_fmin(a013,a014);
  if (res[0]!=0) res[0][15]=a013;
  a013=arg[3]? arg[3][0] : 0;
  a014=(a013*a186);
  a053=(a053+a014);
  a014=(a015*a133);
  a119=casadi_sq(a013);
  a014=(a014*a119);
  a053=(a053+a014);
  if (res[0]!=0) res[0][16]=a053;
  a053=(a013*a120);
  a066=(a066+a053);
  a015=(a015*a158);
  a015=(a015*a119);
  a066=(a066+a015);
  if (res[0]!=0) res[0][17]=a066;
  a133=(a013*a133);
  a186=(a186+a133);
  if (res[0]!=0) res[0][18]=a186;
  a158=(a013*a158);
  a120=(a120+a158);
  if (res[0]!=0) res[0][19]=a120;
  a104=(a104+a233);
  a104=(a104+a114);
  a104=(a013*a104);
  a110=(a110+a104);
  if (res[0]!=0) res[0][20]=a110;
  a217=(a217+a138);
  a217=(a217+a145);
  a217=(a013*a217);
  a211=(a211+a217);
  if (res[0]!=0) res[0][21]=a211;
  a211=arg[2]? arg[2][5] : 0;
  a217=arg[2]? arg[2][6] : 0;
  a217=(a217+a112);
  a217=(a217+a038);
  a211=(a211/a217);
  a211=(a211-a129);
  a211=(a013*a211);
  a129=(a129+a211);
  if (res[0]!=0) res[0][22]=a129;
  a129=arg[2]? arg[2][17] : 0;
  a211=arg[2]? arg[2][16] : 0;
  a129=(a129*a211);
  a129=(a129*a101);
  a129=(a129*a184);
  a184=arg[2]? arg[2][15] : 0;
  a184=(a041*a184);
  a129=(a129-a184);
  a222=(a222*a129);
  a222=(a013*a222);
  a041=(a041+a222);
  if (res[0]!=0) res[0][23]=a041;
  a041=(a013*a159);
  a203=(a203+a041);
  if (res[0]!=0) res[0][24]=a203;
  a203=arg[2]? arg[2][25] : 0;
  a041=arg[2]? arg[2][26] : 0;
  a041=(a041+a154);
  a041=(a041+a207);
  a203=(a203/a041);
  a203=(a203-a150);
  a203=(a013*a203);
  a150=(a150+a203);
  if (res[0]!=0) res[0][25]=a150;
  a150=arg[2]? arg[2][38] : 0;
  a203=arg[2]? arg[2][37] : 0;
  a150=(a150*a203);
  a150=(a150*a219);
  a150=(a150*a134);
  a134=arg[2]? arg[2][36] : 0;
  a134=(a151*a134);
  a150=(a150-a134);
  a179=(a179*a150);
  a179=(a013*a179);
  a151=(a151+a179);
  if (res[0]!=0) res[0][26]=a151;
  a013=(a013*a118);
  a163=(a163+a013);
  if (res[0]!=0) res[0][27]=a163;
  a163=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][28]=a163;
  a163=arg[0]? arg[0][29] : 0;
  if (res[0]!=0) res[0][29]=a163;
  a163=arg[0]? arg[0][30] : 0;
  if (res[0]!=0) res[0][30]=a163;
  a163=arg[0]? arg[0][31] : 0;
  if (res[0]!=0) res[0][31]=a163;
  a163=arg[0]? arg[0][32] : 0;
  if (res[0]!=0) res[0][32]=a163;
  a163=arg[0]? arg[0][33] : 0;
  if (res[0]!=0) res[0][33]=a163;
  a163=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][34]=a163;
  a163=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][35]=a163;
  a163=arg[0]? arg[0][36] : 0;
  if (res[0]!=0) res[0][36]=a163;
  a163=arg[0]? arg[0][37] : 0;
  if (res[0]!=0) res[0][37]=a163;
  a163=arg[0]? arg[0][38] : 0;
  if (res[0]!=0) res[0][38]=a163;
  a163=arg[0]? arg[0][39] : 0;
  if (res[0]!=0) res[0][39]=a163;
  a163=arg[0]? arg[0][40] : 0;
  if (res[0]!=0) res[0][40]=a163;
  a163=arg[0]? arg[0][41] : 0;
  if (res[0]!=0) res[0][41]=a163;
  a163=arg[0]? arg[0][42] : 0;
  if (res[0]!=0) res[0][42]=a163;
  a163=arg[0]? arg[0][43] : 0;
  if (res[0]!=0) res[0][43]=a163;
  a163=arg[0]? arg[0][44] : 0;
  if (res[0]!=0) res[0][44]=a163;
  a163=arg[0]? arg[0][45] : 0;
  if (res[0]!=0) res[0][45]=a163;
  a163=arg[0]? arg[0][46] : 0;
  if (res[0]!=0) res[0][46]=a163;
  a163=arg[0]? arg[0][47] : 0;
  if (res[0]!=0) res[0][47]=a163;
  a163=arg[0]? arg[0][48] : 0;
  if (res[0]!=0) res[0][48]=a163;
  a163=arg[0]? arg[0][49] : 0;
  if (res[0]!=0) res[0][49]=a163;
  a163=arg[0]? arg[0][50] : 0;
  if (res[0]!=0) res[0][50]=a163;
  a163=arg[0]? arg[0][51] : 0;
  if (res[0]!=0) res[0][51]=a163;
  if (res[0]!=0) res[0][52]=a156;
  if (res[0]!=0) res[0][53]=a202;
  if (res[0]!=0) res[0][54]=a157;
  if (res[0]!=0) res[0][55]=a137;
  if (res[0]!=0) res[0][56]=a200;
  if (res[0]!=0) res[0][57]=a230;
  if (res[0]!=0) res[0][58]=a159;
  if (res[0]!=0) res[0][59]=a118;
  a077=(a077/a115);
  a100=(a100/a115);
  a077=(a077+a100);
  if (res[0]!=0) res[0][60]=a077;
  a117=(a117/a221);
  a226=(a226/a221);
  a117=(a117+a226);
  if (res[0]!=0) res[0][61]=a117;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_agdi_printed(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_agdi_printed_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_agdi_printed_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_agdi_printed_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_agdi_printed_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_sample_agdi_printed_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_sample_agdi_printed_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_sample_agdi_printed_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_sample_agdi_printed_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "ref";
    case 2: return "gains";
    case 3: return "loop";
    case 4: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_sample_agdi_printed_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_sampled";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_sample_agdi_printed_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s10;
    case 2: return casadi_s11;
    case 3: return casadi_s12;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_sample_agdi_printed_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_agdi_printed_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_agdi_printed_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_sample_pid:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24;
  a00=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a01=arg[0]? arg[0][2] : 0;
  if (res[0]!=0) res[0][2]=a01;
  a02=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][3]=a02;
  a02=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][4]=a02;
  a03=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][5]=a03;
  a04=arg[0]? arg[0][6] : 0;
  if (res[0]!=0) res[0][6]=a04;
  a05=arg[0]? arg[0][7] : 0;
  if (res[0]!=0) res[0][7]=a05;
  a06=arg[0]? arg[0][8] : 0;
  if (res[0]!=0) res[0][8]=a06;
  a07=arg[0]? arg[0][9] : 0;
  if (res[0]!=0) res[0][9]=a07;
  a07=arg[0]? arg[0][10] : 0;
  if (res[0]!=0) res[0][10]=a07;
  a08=arg[0]? arg[0][11] : 0;
  if (res[0]!=0) res[0][11]=a08;
  a09=arg[0]? arg[0][12] : 0;
  if (res[0]!=0) res[0][12]=a09;
  a09=arg[0]? arg[0][13] : 0;
  if (res[0]!=0) res[0][13]=a09;
  a09=arg[3]? arg[3][1] : 0;
  a10=(-a09);
  a11=arg[0]? arg[0][49] : 0;
  a12=arg[2]? arg[2][72] : 0;
  a13=arg[3]? arg[3][4] : 0;
  a14=(-a13);
  a15=arg[0]? arg[0][48] : 0;
  a16=arg[2]? arg[2][70] : 0;
  a17=arg[1]? arg[1][1] : 0;
  a01=(a01-a17);
  a16=(a16*a01);
  a17=(a15+a16);
  a18=arg[2]? arg[2][82] : 0;
  a19=sin(a13);
  a20=(-a19);
  a21=arg[1]? arg[1][3] : 0;
  a04=casadi_sq(a04);
  a05=casadi_sq(a05);
  a04=(a04+a05);
  a06=casadi_sq(a06);
  a04=(a04+a06);
  a06=-5.0000000000000000e-01;
  a04=pow(a04,a06);
  a21=(a21*a04);
  a20=casadi_fmax(a20,a21);
  a19=casadi_fmin(a19,a20);
  a19=asin(a19);
  a19=(a18*a19);
  a17=(a17-a19);
  a14=casadi_fmax(a14,a17);
  a13=casadi_fmin(a13,a14);
  a02=(a13-a02);
  a12=(a12*a02);
  a14=(a11+a12);
  a17=arg[2]? arg[2][74] : 0;
  a17=(a17*a07);
  a14=(a14-a17);
  a14=casadi_fmax(a10,a14);
  a14=casadi_fmin(a09,a14);
  if (res[0]!=0) res[0][14]=a14;
  a07=arg[0]? arg[0][51] : 0;
  a20=arg[2]? arg[2][78] : 0;
  a21=arg[3]? arg[3][5] : 0;
  a06=sin(a21);
  a05=(-a06);
  a22=arg[1]? arg[1][2] : 0;
  a22=(a22*a04);
  a05=casadi_fmax(a05,a22);
  a06=casadi_fmin(a06,a05);
  a06=asin(a06);
  a18=(a18*a06);
  a06=(a18-a03);
  a05=(-a21);
  a22=arg[1]? arg[1][0] : 0;
  a00=(a00-a22);
  a22=arg[2]? arg[2][76] : 0;
  a04=arg[0]? arg[0][50] : 0;
  a22=(a22*a04);
  a22=(a00+a22);
  a23=arg[2]? arg[2][75] : 0;
  a24=(a22/a23);
  a24=atan(a24);
  a24=(-a24);
  a05=casadi_fmax(a05,a24);
  a21=casadi_fmin(a21,a05);
  a06=(a06+a21);
  a05=sin(a06);
  a06=cos(a06);
  a05=atan2(a05,a06);
  a20=(a20*a05);
  a06=(a07+a20);
  a24=arg[2]? arg[2][80] : 0;
  a24=(a24*a08);
  a06=(a06-a24);
  a10=casadi_fmax(a10,a06);
  a09=casadi_fmin(a09,a10);
  a10=(-a09);
  if (res[0]!=0) res[0][15]=a10;
  if (res[0]!=0) res[0][16]=a13;
  a18=(a18+a21);
  if (res[0]!=0) res[0][17]=a18;
  a21=0.;
  if (res[0]!=0) res[0][18]=a21;
  if (res[0]!=0) res[0][19]=a21;
  a21=arg[0]? arg[0][20] : 0;
  if (res[0]!=0) res[0][20]=a21;
  a21=arg[0]? arg[0][21] : 0;
  if (res[0]!=0) res[0][21]=a21;
  a21=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][22]=a21;
  a21=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][23]=a21;
  a21=arg[0]? arg[0][24] : 0;
  if (res[0]!=0) res[0][24]=a21;
  a21=arg[0]? arg[0][25] : 0;
  if (res[0]!=0) res[0][25]=a21;
  a21=arg[0]? arg[0][26] : 0;
  if (res[0]!=0) res[0][26]=a21;
  a21=arg[0]? arg[0][27] : 0;
  if (res[0]!=0) res[0][27]=a21;
  a21=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][28]=a21;
  a21=arg[0]? arg[0][29] : 0;
  if (res[0]!=0) res[0][29]=a21;
  a21=arg[0]? arg[0][30] : 0;
  if (res[0]!=0) res[0][30]=a21;
  a21=arg[0]? arg[0][31] : 0;
  if (res[0]!=0) res[0][31]=a21;
  a21=arg[0]? arg[0][32] : 0;
  if (res[0]!=0) res[0][32]=a21;
  a21=arg[0]? arg[0][33] : 0;
  if (res[0]!=0) res[0][33]=a21;
  a21=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][34]=a21;
  a21=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][35]=a21;
  a21=arg[0]? arg[0][36] : 0;
  if (res[0]!=0) res[0][36]=a21;
  a21=arg[0]? arg[0][37] : 0;
  if (res[0]!=0) res[0][37]=a21;
  a21=arg[0]? arg[0][38] : 0;
  if (res[0]!=0) res[0][38]=a21;
  a21=arg[0]? arg[0][39] : 0;
  if (res[0]!=0) res[0][39]=a21;
  a21=arg[0]? arg[0][40] : 0;
  if (res[0]!=0) res[0][40]=a21;
  a21=arg[0]? arg[0][41] : 0;
  if (res[0]!=0) res[0][41]=a21;
  a21=arg[0]? arg[0][42] : 0;
  if (res[0]!=0) res[0][42]=a21;
  a21=arg[0]? arg[0][43] : 0;
  if (res[0]!=0) res[0][43]=a21;
  a21=arg[0]? arg[0][44] : 0;
  if (res[0]!=0) res[0][44]=a21;
  a21=arg[0]? arg[0][45] : 0;
  if (res[0]!=0) res[0][45]=a21;
  a21=arg[0]? arg[0][46] : 0;
  if (res[0]!=0) res[0][46]=a21;
  a21=arg[0]? arg[0][47] : 0;
  if (res[0]!=0) res[0][47]=a21;
  a21=arg[3]? arg[3][0] : 0;
  a10=arg[2]? arg[2][71] : 0;
  a10=(a10*a01);
  a19=(a19-a15);
  a19=(a19-a16);
  a19=(a19+a13);
  a16=arg[2]? arg[2][81] : 0;
  a19=(a19/a16);
  a10=(a10+a19);
  a10=(a21*a10);
  a15=(a15+a10);
  if (res[0]!=0) res[0][48]=a15;
  a15=arg[2]? arg[2][73] : 0;
  a15=(a15*a02);
  a17=(a17-a11);
  a17=(a17-a12);
  a17=(a17+a14);
  a17=(a17/a16);
  a15=(a15+a17);
  a15=(a21*a15);
  a11=(a11+a15);
  if (res[0]!=0) res[0][49]=a11;
  a11=casadi_fabs(a00);
  a15=arg[2]? arg[2][77] : 0;
  a11=(a11<=a15);
  a15=casadi_sq(a23);
  a22=casadi_sq(a22);
  a15=(a15+a22);
  a23=(a23/a15);
  a23=(a23*a00);
  a23=(a21*a23);
  a11=(a11?a23:0);
  a04=(a04+a11);
  if (res[0]!=0) res[0][50]=a04;
  a04=arg[2]? arg[2][79] : 0;
  a04=(a04*a05);
  a24=(a24-a07);
  a24=(a24-a20);
  a24=(a24+a09);
  a24=(a24/a16);
  a04=(a04+a24);
  a21=(a21*a04);
  a07=(a07+a21);
  if (res[0]!=0) res[0][51]=a07;
  if (res[0]!=0) res[0][52]=a02;
  a03=(a18-a03);
  if (res[0]!=0) res[0][53]=a03;
  if (res[0]!=0) res[0][54]=a13;
  if (res[0]!=0) res[0][55]=a18;
  a18=arg[0]? arg[0][56] : 0;
  if (res[0]!=0) res[0][56]=a18;
  a18=arg[0]? arg[0][57] : 0;
  if (res[0]!=0) res[0][57]=a18;
  a18=arg[0]? arg[0][58] : 0;
  if (res[0]!=0) res[0][58]=a18;
  a18=arg[0]? arg[0][59] : 0;
  if (res[0]!=0) res[0][59]=a18;
  a18=arg[0]? arg[0][60] : 0;
  if (res[0]!=0) res[0][60]=a18;
  a18=arg[0]? arg[0][61] : 0;
  if (res[0]!=0) res[0][61]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_pid(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_pid_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_pid_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_pid_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_pid_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_sample_pid_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_sample_pid_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_sample_pid_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_sample_pid_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "ref";
    case 2: return "gains";
    case 3: return "loop";
    case 4: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_sample_pid_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_sampled";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_sample_pid_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s10;
    case 2: return casadi_s11;
    case 3: return casadi_s12;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_sample_pid_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_pid_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_pid_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_sample_open_loop:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2;
  a0=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a0;
  a0=arg[0]? arg[0][2] : 0;
  if (res[0]!=0) res[0][2]=a0;
  a0=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][3]=a0;
  a0=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][4]=a0;
  a0=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][5]=a0;
  a0=arg[0]? arg[0][6] : 0;
  if (res[0]!=0) res[0][6]=a0;
  a0=arg[0]? arg[0][7] : 0;
  if (res[0]!=0) res[0][7]=a0;
  a0=arg[0]? arg[0][8] : 0;
  if (res[0]!=0) res[0][8]=a0;
  a0=arg[0]? arg[0][9] : 0;
  if (res[0]!=0) res[0][9]=a0;
  a0=arg[0]? arg[0][10] : 0;
  if (res[0]!=0) res[0][10]=a0;
  a0=arg[0]? arg[0][11] : 0;
  if (res[0]!=0) res[0][11]=a0;
  a0=arg[0]? arg[0][12] : 0;
  if (res[0]!=0) res[0][12]=a0;
  a0=arg[0]? arg[0][13] : 0;
  if (res[0]!=0) res[0][13]=a0;
  a0=arg[3]? arg[3][1] : 0;
  a1=arg[1]? arg[1][6] : 0;
  a2=(-a0);
  a1=casadi_fmax(a1,a2);
  a1=casadi_fmin(a0,a1);
  if (res[0]!=0) res[0][14]=a1;
  a1=arg[1]? arg[1][7] : 0;
  a1=casadi_fmax(a1,a2);
  a0=casadi_fmin(a0,a1);
  if (res[0]!=0) res[0][15]=a0;
  a0=arg[0]? arg[0][16] : 0;
  if (res[0]!=0) res[0][16]=a0;
  a0=arg[0]? arg[0][17] : 0;
  if (res[0]!=0) res[0][17]=a0;
  a0=arg[0]? arg[0][18] : 0;
  if (res[0]!=0) res[0][18]=a0;
  a0=arg[0]? arg[0][19] : 0;
  if (res[0]!=0) res[0][19]=a0;
  a0=arg[0]? arg[0][20] : 0;
  if (res[0]!=0) res[0][20]=a0;
  a0=arg[0]? arg[0][21] : 0;
  if (res[0]!=0) res[0][21]=a0;
  a0=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][22]=a0;
  a0=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][23]=a0;
  a0=arg[0]? arg[0][24] : 0;
  if (res[0]!=0) res[0][24]=a0;
  a0=arg[0]? arg[0][25] : 0;
  if (res[0]!=0) res[0][25]=a0;
  a0=arg[0]? arg[0][26] : 0;
  if (res[0]!=0) res[0][26]=a0;
  a0=arg[0]? arg[0][27] : 0;
  if (res[0]!=0) res[0][27]=a0;
  a0=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][28]=a0;
  a0=arg[0]? arg[0][29] : 0;
  if (res[0]!=0) res[0][29]=a0;
  a0=arg[0]? arg[0][30] : 0;
  if (res[0]!=0) res[0][30]=a0;
  a0=arg[0]? arg[0][31] : 0;
  if (res[0]!=0) res[0][31]=a0;
  a0=arg[0]? arg[0][32] : 0;
  if (res[0]!=0) res[0][32]=a0;
  a0=arg[0]? arg[0][33] : 0;
  if (res[0]!=0) res[0][33]=a0;
  a0=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][34]=a0;
  a0=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][35]=a0;
  a0=arg[0]? arg[0][36] : 0;
  if (res[0]!=0) res[0][36]=a0;
  a0=arg[0]? arg[0][37] : 0;
  if (res[0]!=0) res[0][37]=a0;
  a0=arg[0]? arg[0][38] : 0;
  if (res[0]!=0) res[0][38]=a0;
  a0=arg[0]? arg[0][39] : 0;
  if (res[0]!=0) res[0][39]=a0;
  a0=arg[0]? arg[0][40] : 0;
  if (res[0]!=0) res[0][40]=a0;
  a0=arg[0]? arg[0][41] : 0;
  if (res[0]!=0) res[0][41]=a0;
  a0=arg[0]? arg[0][42] : 0;
  if (res[0]!=0) res[0][42]=a0;
  a0=arg[0]? arg[0][43] : 0;
  if (res[0]!=0) res[0][43]=a0;
  a0=arg[0]? arg[0][44] : 0;
  if (res[0]!=0) res[0][44]=a0;
  a0=arg[0]? arg[0][45] : 0;
  if (res[0]!=0) res[0][45]=a0;
  a0=arg[0]? arg[0][46] : 0;
  if (res[0]!=0) res[0][46]=a0;
  a0=arg[0]? arg[0][47] : 0;
  if (res[0]!=0) res[0][47]=a0;
  a0=arg[0]? arg[0][48] : 0;
  if (res[0]!=0) res[0][48]=a0;
  a0=arg[0]? arg[0][49] : 0;
  if (res[0]!=0) res[0][49]=a0;
  a0=arg[0]? arg[0][50] : 0;
  if (res[0]!=0) res[0][50]=a0;
  a0=arg[0]? arg[0][51] : 0;
  if (res[0]!=0) res[0][51]=a0;
  a0=arg[0]? arg[0][52] : 0;
  if (res[0]!=0) res[0][52]=a0;
  a0=arg[0]? arg[0][53] : 0;
  if (res[0]!=0) res[0][53]=a0;
  a0=arg[0]? arg[0][54] : 0;
  if (res[0]!=0) res[0][54]=a0;
  a0=arg[0]? arg[0][55] : 0;
  if (res[0]!=0) res[0][55]=a0;
  a0=arg[0]? arg[0][56] : 0;
  if (res[0]!=0) res[0][56]=a0;
  a0=arg[0]? arg[0][57] : 0;
  if (res[0]!=0) res[0][57]=a0;
  a0=arg[0]? arg[0][58] : 0;
  if (res[0]!=0) res[0][58]=a0;
  a0=arg[0]? arg[0][59] : 0;
  if (res[0]!=0) res[0][59]=a0;
  a0=arg[0]? arg[0][60] : 0;
  if (res[0]!=0) res[0][60]=a0;
  a0=arg[0]? arg[0][61] : 0;
  if (res[0]!=0) res[0][61]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_open_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_open_loop_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_open_loop_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_open_loop_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_sample_open_loop_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_sample_open_loop_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_sample_open_loop_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_sample_open_loop_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_sample_open_loop_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "ref";
    case 2: return "gains";
    case 3: return "loop";
    case 4: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_sample_open_loop_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_sampled";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_sample_open_loop_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s10;
    case 2: return casadi_s11;
    case 3: return casadi_s12;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_sample_open_loop_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_open_loop_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_sample_open_loop_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_advance:(z[62],t,dt,loop[11],env[7],p[77])->(z_next[62]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172, a173, a174, a175, a176, a177, a178, a179;
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  casadi_real a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203;
  casadi_real a204, a205, a206;
  a000=arg[0]? arg[0][0] : 0;
  a001=arg[2]? arg[2][0] : 0;
  a002=6.;
  a002=(a001/a002);
  a003=arg[0]? arg[0][7] : 0;
  a004=arg[0]? arg[0][5] : 0;
  a005=cos(a004);
  a006=arg[0]? arg[0][3] : 0;
  a007=sin(a006);
  a008=(a005*a007);
  a009=arg[0]? arg[0][4] : 0;
  a010=sin(a009);
  a011=(a008*a010);
  a012=cos(a006);
  a013=sin(a004);
  a014=(a012*a013);
  a011=(a011-a014);
  a015=(a003*a011);
  a016=arg[0]? arg[0][8] : 0;
  a017=(a007*a013);
  a018=(a012*a005);
  a019=(a018*a010);
  a019=(a017+a019);
  a020=(a016*a019);
  a015=(a015+a020);
  a020=arg[0]? arg[0][6] : 0;
  a021=(a020*a005);
  a022=cos(a009);
  a021=(a021*a022);
  a015=(a015+a021);
  a021=2.;
  a021=(a001/a021);
  a023=arg[5]? arg[5][47] : 0;
  a024=arg[5]? arg[5][38] : 0;
  a025=arg[5]? arg[5][12] : 0;
  a026=(a025*a010);
  a026=(a024+a026);
  a027=arg[0]? arg[0][11] : 0;
  a028=arg[5]? arg[5][20] : 0;
  a029=(a028*a027);
  a030=arg[5]? arg[5][14] : 0;
  a031=arg[4]? arg[4][1] : 0;
  a032=6.2831853071795862e+00;
  a033=arg[4]? arg[4][3] : 0;
  a032=(a032*a033);
  a034=arg[4]? arg[4][4] : 0;
  a032=(a032/a034);
  a035=arg[4]? arg[4][6] : 0;
  a036=-6.2831853071795862e+00;
  a037=arg[1]? arg[1][0] : 0;
  a038=(a036*a037);
  a038=(a038/a034);
  a038=(a035+a038);
  a039=3.9478417604357432e+01;
  a040=arg[5]? arg[5][1] : 0;
  a041=(a039/a040);
  a042=casadi_sq(a034);
  a041=(a041/a042);
  a043=arg[4]? arg[4][5] : 0;
  a044=cos(a043);
  a045=(a000*a044);
  a046=arg[0]? arg[0][1] : 0;
  a043=sin(a043);
  a047=(a046*a043);
  a045=(a045+a047);
  a045=(a041*a045);
  a038=(a038+a045);
  a045=cos(a038);
  a047=(a032*a045);
  a048=-3.9478417604357432e+01;
  a048=(a048/a040);
  a048=(a048/a042);
  a049=0.;
  a050=arg[0]? arg[0][2] : 0;
  a051=casadi_fmax(a049,a050);
  a051=(a048*a051);
  a051=exp(a051);
  a047=(a047*a051);
  a047=(a047*a043);
  a047=(a031+a047);
  a017=(a017*a010);
  a018=(a018+a017);
  a017=(a047*a018);
  a052=(a003-a017);
  a053=arg[4]? arg[4][0] : 0;
  a054=(a032*a044);
  a055=(a054*a045);
  a055=(a055*a051);
  a055=(a053+a055);
  a056=(a055*a011);
  a052=(a052-a056);
  a057=arg[4]? arg[4][2] : 0;
  a058=(a036*a033);
  a058=(a058/a034);
  a059=(a058*a051);
  a038=sin(a038);
  a059=(a059*a038);
  a059=(a057+a059);
  a060=(a059*a022);
  a060=(a060*a007);
  a052=(a052-a060);
  a061=(a030*a052);
  a029=(a029+a061);
  a061=(a027*a029);
  a026=(a026-a061);
  a061=arg[5]? arg[5][13] : 0;
  a062=(a017+a056);
  a062=(a062+a060);
  a063=(a027*a062);
  a039=(a039*a033);
  a039=(a039/a042);
  a045=(a039*a045);
  a045=(a045*a051);
  a042=(a045*a010);
  a063=(a063-a042);
  a033=arg[0]? arg[0][10] : 0;
  a014=(a014*a010);
  a064=(a014-a008);
  a065=(a047*a064);
  a066=(a055*a019);
  a067=(a065+a066);
  a068=(a059*a012);
  a068=(a068*a022);
  a067=(a067+a068);
  a069=(a033*a067);
  a063=(a063-a069);
  a069=(a039*a051);
  a069=(a069*a043);
  a069=(a069*a038);
  a070=(a069*a022);
  a070=(a070*a013);
  a063=(a063+a070);
  a071=(a039*a044);
  a051=(a071*a051);
  a051=(a051*a038);
  a038=(a051*a005);
  a038=(a038*a022);
  a063=(a063+a038);
  a063=(a061*a063);
  a026=(a026-a063);
  a063=arg[5]? arg[5][19] : 0;
  a072=(a063*a033);
  a073=arg[5]? arg[5][15] : 0;
  a074=(a016-a065);
  a074=(a074-a066);
  a074=(a074-a068);
  a075=(a073*a074);
  a072=(a072+a075);
  a075=(a033*a072);
  a026=(a026+a075);
  a075=(a025/a040);
  a070=(a070-a042);
  a070=(a070+a038);
  a038=(a075*a070);
  a026=(a026+a038);
  a038=arg[5]? arg[5][21] : 0;
  a059=(a059*a010);
  a042=(a020+a059);
  a076=(a047*a022);
  a076=(a076*a013);
  a042=(a042-a076);
  a055=(a055*a005);
  a055=(a055*a022);
  a042=(a042-a055);
  a005=(a038*a042);
  a077=casadi_fabs(a042);
  a005=(a005*a077);
  a026=(a026+a005);
  a005=arg[5]? arg[5][2] : 0;
  a077=(a005*a027);
  a078=(a077*a003);
  a026=(a026+a078);
  a079=arg[5]? arg[5][6] : 0;
  a080=(a005*a079);
  a081=casadi_sq(a033);
  a082=(a080*a081);
  a026=(a026+a082);
  a082=casadi_sq(a027);
  a083=(a080*a082);
  a026=(a026+a083);
  a083=(a040*a005);
  a084=(a083*a010);
  a026=(a026-a084);
  a084=(a005*a033);
  a085=(a084*a016);
  a026=(a026-a085);
  a086=arg[0]? arg[0][9] : 0;
  a087=(a005*a086);
  a088=(a087*a033);
  a089=arg[5]? arg[5][7] : 0;
  a090=(a088*a089);
  a026=(a026-a090);
  a090=(a087*a027);
  a091=arg[5]? arg[5][8] : 0;
  a092=(a090*a091);
  a026=(a026-a092);
  a092=(a023*a026);
  a093=arg[5]? arg[5][48] : 0;
  a094=(a069*a018);
  a011=(a051*a011);
  a094=(a094+a011);
  a011=(a045*a022);
  a011=(a011*a007);
  a095=(a094+a011);
  a096=(a075*a095);
  a097=(a086*a072);
  a067=(a086*a067);
  a094=(a094+a067);
  a076=(a076-a059);
  a076=(a076+a055);
  a055=(a027*a076);
  a094=(a094-a055);
  a094=(a094+a011);
  a011=(a030*a094);
  a097=(a097+a011);
  a096=(a096-a097);
  a097=(a061*a027);
  a097=(a097*a042);
  a096=(a096+a097);
  a097=arg[5]? arg[5][24] : 0;
  a011=(a097*a027);
  a055=casadi_fabs(a027);
  a011=(a011*a055);
  a096=(a096+a011);
  a011=arg[5]? arg[5][31] : 0;
  a059=(a011*a042);
  a059=(a059*a052);
  a096=(a096+a059);
  a059=arg[5]? arg[5][22] : 0;
  a067=(a059*a052);
  a098=(a017-a003);
  a098=(a098+a056);
  a098=(a098+a060);
  a098=casadi_fabs(a098);
  a067=(a067*a098);
  a096=(a096+a067);
  a067=(a087*a016);
  a096=(a096+a067);
  a099=(a005*a089);
  a100=casadi_sq(a086);
  a101=(a099*a100);
  a096=(a096+a101);
  a082=(a099*a082);
  a096=(a096+a082);
  a082=(a025*a022);
  a082=(a082*a007);
  a096=(a096-a082);
  a077=(a077*a020);
  a096=(a096-a077);
  a082=(a083*a022);
  a082=(a082*a007);
  a096=(a096+a082);
  a088=(a088*a079);
  a096=(a096-a088);
  a088=(a084*a027);
  a082=(a088*a091);
  a096=(a096-a082);
  a082=-5.0000000000000000e-01;
  a101=arg[5]? arg[5][37] : 0;
  a082=(a082*a101);
  a102=arg[5]? arg[5][36] : 0;
  a082=(a082*a102);
  a103=arg[5]? arg[5][0] : 0;
  a082=(a082*a103);
  a104=arg[5]? arg[5][35] : 0;
  a105=(a027*a104);
  a105=(a003+a105);
  a105=(a105-a017);
  a105=(a105-a056);
  a105=(a105-a060);
  a105=(a042*a105);
  a060=arg[0]? arg[0][13] : 0;
  a056=casadi_sq(a042);
  a017=(a060*a056);
  a105=(a105-a017);
  a017=(a082*a105);
  a096=(a096+a017);
  a017=(a093*a096);
  a092=(a092+a017);
  a017=arg[5]? arg[5][49] : 0;
  a106=(a086*a029);
  a069=(a069*a064);
  a051=(a051*a019);
  a069=(a069+a051);
  a076=(a033*a076);
  a076=(a069+a076);
  a062=(a086*a062);
  a076=(a076-a062);
  a045=(a045*a012);
  a045=(a045*a022);
  a076=(a076+a045);
  a062=(a073*a076);
  a106=(a106-a062);
  a069=(a069+a045);
  a045=(a075*a069);
  a106=(a106+a045);
  a045=arg[5]? arg[5][25] : 0;
  a062=(a045*a033);
  a051=casadi_fabs(a033);
  a062=(a062*a051);
  a106=(a106+a062);
  a062=arg[5]? arg[5][32] : 0;
  a019=(a062*a042);
  a019=(a019*a074);
  a106=(a106+a019);
  a019=arg[5]? arg[5][23] : 0;
  a107=(a019*a074);
  a108=(a066-a016);
  a008=(a008-a014);
  a047=(a047*a008);
  a108=(a108-a047);
  a108=(a108+a068);
  a108=casadi_fabs(a108);
  a107=(a107*a108);
  a106=(a106+a107);
  a084=(a084*a020);
  a106=(a106+a084);
  a107=(a005*a091);
  a100=(a107*a100);
  a106=(a106+a100);
  a081=(a107*a081);
  a106=(a106+a081);
  a081=(a025*a012);
  a081=(a081*a022);
  a106=(a106-a081);
  a081=(a061*a033);
  a081=(a081*a042);
  a106=(a106-a081);
  a087=(a087*a003);
  a106=(a106-a087);
  a081=(a083*a012);
  a081=(a081*a022);
  a106=(a106+a081);
  a090=(a090*a079);
  a106=(a106-a090);
  a088=(a088*a089);
  a106=(a106-a088);
  a088=(a033*a104);
  a088=(a016-a088);
  a088=(a088-a065);
  a088=(a088-a066);
  a088=(a088-a068);
  a088=(a042*a088);
  a068=arg[0]? arg[0][12] : 0;
  a056=(a068*a056);
  a088=(a088-a056);
  a056=(a082*a088);
  a106=(a106+a056);
  a056=(a017*a106);
  a092=(a092+a056);
  a056=arg[5]? arg[5][50] : 0;
  a066=arg[5]? arg[5][40] : 0;
  a065=arg[5]? arg[5][17] : 0;
  a090=(a065*a033);
  a081=(a063*a074);
  a090=(a090+a081);
  a081=(a027*a090);
  a081=(a066-a081);
  a100=(a029*a074);
  a081=(a081-a100);
  a100=arg[5]? arg[5][18] : 0;
  a047=(a100*a027);
  a008=(a028*a052);
  a047=(a047+a008);
  a008=(a033*a047);
  a081=(a081+a008);
  a008=(a072*a052);
  a081=(a081+a008);
  a008=arg[5]? arg[5][4] : 0;
  a014=(a008*a033);
  a014=(a014*a027);
  a081=(a081+a014);
  a014=arg[5]? arg[5][30] : 0;
  a109=(a014*a086);
  a110=casadi_fabs(a086);
  a109=(a109*a110);
  a081=(a081+a109);
  a109=arg[5]? arg[5][5] : 0;
  a110=(a109*a033);
  a110=(a110*a027);
  a081=(a081-a110);
  a110=arg[5]? arg[5][10] : 0;
  a110=(a025*a110);
  a111=(a110/a040);
  a112=(a111*a069);
  a081=(a081+a112);
  a112=arg[5]? arg[5][11] : 0;
  a112=(a025*a112);
  a113=(a112*a022);
  a113=(a113*a007);
  a081=(a081+a113);
  a113=(a084*a089);
  a081=(a081+a113);
  a113=(a077*a091);
  a081=(a081+a113);
  a113=(a110*a012);
  a113=(a113*a022);
  a081=(a081-a113);
  a113=(a112/a040);
  a114=(a113*a095);
  a081=(a081-a114);
  a114=(a087*a089);
  a081=(a081-a114);
  a114=(a067*a091);
  a081=(a081-a114);
  a114=(a083*a089);
  a115=(a114*a012);
  a115=(a115*a022);
  a081=(a081+a115);
  a115=(a083*a091);
  a116=(a115*a022);
  a116=(a116*a007);
  a081=(a081-a116);
  a116=(a056*a081);
  a092=(a092+a116);
  a116=arg[5]? arg[5][51] : 0;
  a117=(a112*a010);
  a047=(a086*a047);
  a072=(a072*a042);
  a047=(a047+a072);
  a076=(a063*a076);
  a047=(a047+a076);
  a117=(a117-a047);
  a047=(a109*a086);
  a047=(a047*a027);
  a117=(a117+a047);
  a047=arg[5]? arg[5][16] : 0;
  a076=(a047*a086);
  a072=(a076*a027);
  a117=(a117+a072);
  a072=arg[5]? arg[5][28] : 0;
  a118=(a072*a033);
  a118=(a118*a051);
  a117=(a117+a118);
  a118=arg[5]? arg[5][33] : 0;
  a051=(a118*a042);
  a051=(a051*a074);
  a117=(a117+a051);
  a051=arg[5]? arg[5][26] : 0;
  a119=(a051*a074);
  a119=(a119*a108);
  a117=(a117+a119);
  a119=(a061*a042);
  a074=(a119*a074);
  a117=(a117+a074);
  a074=arg[5]? arg[5][3] : 0;
  a108=(a074*a086);
  a120=(a108*a027);
  a117=(a117-a120);
  a120=arg[5]? arg[5][9] : 0;
  a120=(a025*a120);
  a121=(a120*a012);
  a121=(a121*a022);
  a117=(a117+a121);
  a121=(a113*a070);
  a117=(a117+a121);
  a087=(a087*a079);
  a117=(a117+a087);
  a087=(a078*a091);
  a117=(a117+a087);
  a040=(a120/a040);
  a069=(a040*a069);
  a117=(a117-a069);
  a069=(a115*a010);
  a117=(a117-a069);
  a084=(a084*a079);
  a117=(a117-a084);
  a084=(a085*a091);
  a117=(a117-a084);
  a084=5.0000000000000000e-01;
  a084=(a084*a101);
  a084=(a084*a102);
  a084=(a084*a103);
  a084=(a084*a104);
  a088=(a084*a088);
  a117=(a117+a088);
  a088=(a083*a079);
  a103=(a088*a012);
  a103=(a103*a022);
  a117=(a117-a103);
  a103=(a116*a117);
  a092=(a092+a103);
  a103=arg[5]? arg[5][52] : 0;
  a090=(a086*a090);
  a094=(a028*a094);
  a090=(a090-a094);
  a029=(a029*a042);
  a090=(a090+a029);
  a108=(a108*a033);
  a090=(a090+a108);
  a108=arg[5]? arg[5][29] : 0;
  a029=(a108*a027);
  a029=(a029*a055);
  a090=(a090+a029);
  a029=arg[5]? arg[5][34] : 0;
  a042=(a029*a042);
  a042=(a042*a052);
  a090=(a090+a042);
  a042=arg[5]? arg[5][27] : 0;
  a055=(a042*a052);
  a055=(a055*a098);
  a090=(a090+a055);
  a055=(a110*a010);
  a090=(a090-a055);
  a055=(a008*a086);
  a055=(a055*a033);
  a090=(a090-a055);
  a076=(a076*a033);
  a090=(a090-a076);
  a119=(a119*a052);
  a090=(a090-a119);
  a095=(a040*a095);
  a090=(a090+a095);
  a095=(a114*a010);
  a090=(a090+a095);
  a067=(a067*a079);
  a090=(a090+a067);
  a085=(a085*a089);
  a090=(a090+a085);
  a085=(a120*a022);
  a085=(a085*a007);
  a090=(a090-a085);
  a070=(a111*a070);
  a090=(a090-a070);
  a077=(a077*a079);
  a090=(a090-a077);
  a078=(a078*a089);
  a090=(a090-a078);
  a078=(a088*a022);
  a078=(a078*a007);
  a090=(a090+a078);
  a078=(a082*a104);
  a105=(a078*a105);
  a090=(a090+a105);
  a105=(a103*a090);
  a092=(a092+a105);
  a105=(a021*a092);
  a105=(a003+a105);
  a077=(a033/a022);
  a077=(a077*a007);
  a070=(a027/a022);
  a070=(a070*a012);
  a077=(a077+a070);
  a070=(a021*a077);
  a070=(a004+a070);
  a085=cos(a070);
  a067=(a033*a007);
  a095=tan(a009);
  a067=(a067*a095);
  a067=(a086+a067);
  a119=(a027*a012);
  a119=(a119*a095);
  a067=(a067+a119);
  a119=(a021*a067);
  a119=(a006+a119);
  a095=sin(a119);
  a052=(a085*a095);
  a076=(a033*a012);
  a055=(a027*a007);
  a076=(a076-a055);
  a055=(a021*a076);
  a055=(a009+a055);
  a098=sin(a055);
  a094=(a052*a098);
  a119=cos(a119);
  a070=sin(a070);
  a102=(a119*a070);
  a094=(a094-a102);
  a101=(a105*a094);
  a069=arg[5]? arg[5][53] : 0;
  a087=(a069*a026);
  a121=arg[5]? arg[5][54] : 0;
  a122=(a121*a096);
  a087=(a087+a122);
  a122=arg[5]? arg[5][55] : 0;
  a123=(a122*a106);
  a087=(a087+a123);
  a123=arg[5]? arg[5][56] : 0;
  a124=(a123*a081);
  a087=(a087+a124);
  a124=arg[5]? arg[5][57] : 0;
  a125=(a124*a117);
  a087=(a087+a125);
  a125=arg[5]? arg[5][58] : 0;
  a126=(a125*a090);
  a087=(a087+a126);
  a126=(a021*a087);
  a126=(a016+a126);
  a127=(a095*a070);
  a128=(a119*a085);
  a129=(a128*a098);
  a129=(a127+a129);
  a130=(a126*a129);
  a101=(a101+a130);
  a130=arg[5]? arg[5][41] : 0;
  a131=(a130*a026);
  a132=arg[5]? arg[5][42] : 0;
  a133=(a132*a096);
  a131=(a131+a133);
  a133=arg[5]? arg[5][43] : 0;
  a134=(a133*a106);
  a131=(a131+a134);
  a134=arg[5]? arg[5][44] : 0;
  a135=(a134*a081);
  a131=(a131+a135);
  a135=arg[5]? arg[5][45] : 0;
  a136=(a135*a117);
  a131=(a131+a136);
  a136=arg[5]? arg[5][46] : 0;
  a137=(a136*a090);
  a131=(a131+a137);
  a137=(a021*a131);
  a137=(a020+a137);
  a138=(a137*a085);
  a139=cos(a055);
  a138=(a138*a139);
  a101=(a101+a138);
  a138=(2.*a101);
  a138=(a015+a138);
  a140=(a025*a098);
  a140=(a024+a140);
  a141=arg[5]? arg[5][71] : 0;
  a142=(a141*a026);
  a143=arg[5]? arg[5][72] : 0;
  a144=(a143*a096);
  a142=(a142+a144);
  a144=arg[5]? arg[5][73] : 0;
  a145=(a144*a106);
  a142=(a142+a145);
  a145=arg[5]? arg[5][74] : 0;
  a146=(a145*a081);
  a142=(a142+a146);
  a146=arg[5]? arg[5][75] : 0;
  a147=(a146*a117);
  a142=(a142+a147);
  a147=arg[5]? arg[5][76] : 0;
  a148=(a147*a090);
  a142=(a142+a148);
  a148=(a021*a142);
  a148=(a027+a148);
  a149=(a028*a148);
  a150=(a037+a021);
  a150=(a036*a150);
  a150=(a150/a034);
  a150=(a035+a150);
  a015=(a021*a015);
  a015=(a000+a015);
  a015=(a015*a044);
  a018=(a003*a018);
  a064=(a016*a064);
  a018=(a018+a064);
  a064=(a020*a022);
  a064=(a064*a013);
  a018=(a018+a064);
  a064=(a021*a018);
  a064=(a046+a064);
  a064=(a064*a043);
  a015=(a015+a064);
  a015=(a041*a015);
  a015=(a150+a015);
  a064=cos(a015);
  a013=(a032*a064);
  a151=(a003*a022);
  a151=(a151*a007);
  a010=(a020*a010);
  a151=(a151-a010);
  a012=(a016*a012);
  a012=(a012*a022);
  a151=(a151+a012);
  a012=(a021*a151);
  a012=(a050+a012);
  a012=casadi_fmax(a049,a012);
  a012=(a048*a012);
  a012=exp(a012);
  a013=(a013*a012);
  a013=(a013*a043);
  a013=(a031+a013);
  a127=(a127*a098);
  a128=(a128+a127);
  a127=(a013*a128);
  a022=(a105-a127);
  a010=(a054*a064);
  a010=(a010*a012);
  a010=(a053+a010);
  a007=(a010*a094);
  a022=(a022-a007);
  a152=(a058*a012);
  a015=sin(a015);
  a152=(a152*a015);
  a152=(a057+a152);
  a153=(a152*a139);
  a153=(a153*a095);
  a022=(a022-a153);
  a154=(a030*a022);
  a149=(a149+a154);
  a154=(a148*a149);
  a140=(a140-a154);
  a154=(a127+a007);
  a154=(a154+a153);
  a155=(a148*a154);
  a064=(a039*a064);
  a064=(a064*a012);
  a156=(a064*a098);
  a155=(a155-a156);
  a157=arg[5]? arg[5][65] : 0;
  a158=(a157*a026);
  a159=arg[5]? arg[5][66] : 0;
  a160=(a159*a096);
  a158=(a158+a160);
  a160=arg[5]? arg[5][67] : 0;
  a161=(a160*a106);
  a158=(a158+a161);
  a161=arg[5]? arg[5][68] : 0;
  a162=(a161*a081);
  a158=(a158+a162);
  a162=arg[5]? arg[5][69] : 0;
  a163=(a162*a117);
  a158=(a158+a163);
  a163=arg[5]? arg[5][70] : 0;
  a164=(a163*a090);
  a158=(a158+a164);
  a164=(a021*a158);
  a164=(a033+a164);
  a102=(a102*a098);
  a165=(a102-a052);
  a166=(a013*a165);
  a167=(a010*a129);
  a168=(a166+a167);
  a169=(a152*a119);
  a169=(a169*a139);
  a168=(a168+a169);
  a170=(a164*a168);
  a155=(a155-a170);
  a170=(a039*a012);
  a170=(a170*a043);
  a170=(a170*a015);
  a171=(a170*a139);
  a171=(a171*a070);
  a155=(a155+a171);
  a012=(a071*a012);
  a012=(a012*a015);
  a015=(a012*a085);
  a015=(a015*a139);
  a155=(a155+a015);
  a155=(a061*a155);
  a140=(a140-a155);
  a155=(a063*a164);
  a172=(a126-a166);
  a172=(a172-a167);
  a172=(a172-a169);
  a173=(a073*a172);
  a155=(a155+a173);
  a173=(a164*a155);
  a140=(a140+a173);
  a171=(a171-a156);
  a171=(a171+a015);
  a015=(a075*a171);
  a140=(a140+a015);
  a152=(a152*a098);
  a015=(a137+a152);
  a156=(a013*a139);
  a156=(a156*a070);
  a015=(a015-a156);
  a010=(a010*a085);
  a010=(a010*a139);
  a015=(a015-a010);
  a085=(a038*a015);
  a173=casadi_fabs(a015);
  a085=(a085*a173);
  a140=(a140+a085);
  a085=(a005*a148);
  a173=(a085*a105);
  a140=(a140+a173);
  a174=casadi_sq(a164);
  a175=(a080*a174);
  a140=(a140+a175);
  a175=casadi_sq(a148);
  a176=(a080*a175);
  a140=(a140+a176);
  a176=(a083*a098);
  a140=(a140-a176);
  a176=(a005*a164);
  a177=(a176*a126);
  a140=(a140-a177);
  a178=arg[5]? arg[5][59] : 0;
  a026=(a178*a026);
  a179=arg[5]? arg[5][60] : 0;
  a096=(a179*a096);
  a026=(a026+a096);
  a096=arg[5]? arg[5][61] : 0;
  a106=(a096*a106);
  a026=(a026+a106);
  a106=arg[5]? arg[5][62] : 0;
  a081=(a106*a081);
  a026=(a026+a081);
  a081=arg[5]? arg[5][63] : 0;
  a117=(a081*a117);
  a026=(a026+a117);
  a117=arg[5]? arg[5][64] : 0;
  a090=(a117*a090);
  a026=(a026+a090);
  a090=(a021*a026);
  a090=(a086+a090);
  a180=(a005*a090);
  a181=(a180*a164);
  a182=(a181*a089);
  a140=(a140-a182);
  a182=(a180*a148);
  a183=(a182*a091);
  a140=(a140-a183);
  a183=(a023*a140);
  a184=(a170*a128);
  a094=(a012*a094);
  a184=(a184+a094);
  a094=(a064*a139);
  a094=(a094*a095);
  a185=(a184+a094);
  a186=(a075*a185);
  a187=(a090*a155);
  a168=(a090*a168);
  a184=(a184+a168);
  a156=(a156-a152);
  a156=(a156+a010);
  a010=(a148*a156);
  a184=(a184-a010);
  a184=(a184+a094);
  a094=(a030*a184);
  a187=(a187+a094);
  a186=(a186-a187);
  a187=(a061*a148);
  a187=(a187*a015);
  a186=(a186+a187);
  a187=(a097*a148);
  a094=casadi_fabs(a148);
  a187=(a187*a094);
  a186=(a186+a187);
  a187=(a011*a015);
  a187=(a187*a022);
  a186=(a186+a187);
  a187=(a059*a022);
  a010=(a127-a105);
  a010=(a010+a007);
  a010=(a010+a153);
  a010=casadi_fabs(a010);
  a187=(a187*a010);
  a186=(a186+a187);
  a187=(a180*a126);
  a186=(a186+a187);
  a152=casadi_sq(a090);
  a168=(a099*a152);
  a186=(a186+a168);
  a175=(a099*a175);
  a186=(a186+a175);
  a175=(a025*a139);
  a175=(a175*a095);
  a186=(a186-a175);
  a085=(a085*a137);
  a186=(a186-a085);
  a175=(a083*a139);
  a175=(a175*a095);
  a186=(a186+a175);
  a181=(a181*a079);
  a186=(a186-a181);
  a181=(a176*a148);
  a175=(a181*a091);
  a186=(a186-a175);
  a175=(a148*a104);
  a175=(a105+a175);
  a175=(a175-a127);
  a175=(a175-a007);
  a175=(a175-a153);
  a175=(a015*a175);
  a153=arg[3]? arg[3][2] : 0;
  a007=(-a153);
  a127=arg[0]? arg[0][15] : 0;
  a168=(a127-a060);
  a188=arg[3]? arg[3][3] : 0;
  a168=(a168/a188);
  a168=casadi_fmax(a007,a168);
  a168=casadi_fmin(a153,a168);
  a189=(a021*a168);
  a189=(a060+a189);
  a190=casadi_sq(a015);
  a191=(a189*a190);
  a175=(a175-a191);
  a191=(a082*a175);
  a186=(a186+a191);
  a191=(a093*a186);
  a183=(a183+a191);
  a191=(a090*a149);
  a170=(a170*a165);
  a012=(a012*a129);
  a170=(a170+a012);
  a156=(a164*a156);
  a156=(a170+a156);
  a154=(a090*a154);
  a156=(a156-a154);
  a064=(a064*a119);
  a064=(a064*a139);
  a156=(a156+a064);
  a154=(a073*a156);
  a191=(a191-a154);
  a170=(a170+a064);
  a064=(a075*a170);
  a191=(a191+a064);
  a064=(a045*a164);
  a154=casadi_fabs(a164);
  a064=(a064*a154);
  a191=(a191+a064);
  a064=(a062*a015);
  a064=(a064*a172);
  a191=(a191+a064);
  a064=(a019*a172);
  a012=(a167-a126);
  a052=(a052-a102);
  a013=(a013*a052);
  a012=(a012-a013);
  a012=(a012+a169);
  a012=casadi_fabs(a012);
  a064=(a064*a012);
  a191=(a191+a064);
  a176=(a176*a137);
  a191=(a191+a176);
  a152=(a107*a152);
  a191=(a191+a152);
  a174=(a107*a174);
  a191=(a191+a174);
  a174=(a025*a119);
  a174=(a174*a139);
  a191=(a191-a174);
  a174=(a061*a164);
  a174=(a174*a015);
  a191=(a191-a174);
  a180=(a180*a105);
  a191=(a191-a180);
  a174=(a083*a119);
  a174=(a174*a139);
  a191=(a191+a174);
  a182=(a182*a079);
  a191=(a191-a182);
  a181=(a181*a089);
  a191=(a191-a181);
  a181=(a164*a104);
  a181=(a126-a181);
  a181=(a181-a166);
  a181=(a181-a167);
  a181=(a181-a169);
  a181=(a015*a181);
  a169=arg[0]? arg[0][14] : 0;
  a167=(a169-a068);
  a167=(a167/a188);
  a167=casadi_fmax(a007,a167);
  a167=casadi_fmin(a153,a167);
  a166=(a021*a167);
  a166=(a068+a166);
  a190=(a166*a190);
  a181=(a181-a190);
  a190=(a082*a181);
  a191=(a191+a190);
  a190=(a017*a191);
  a183=(a183+a190);
  a190=(a065*a164);
  a182=(a063*a172);
  a190=(a190+a182);
  a182=(a148*a190);
  a182=(a066-a182);
  a174=(a149*a172);
  a182=(a182-a174);
  a174=(a100*a148);
  a152=(a028*a022);
  a174=(a174+a152);
  a152=(a164*a174);
  a182=(a182+a152);
  a152=(a155*a022);
  a182=(a182+a152);
  a152=(a008*a164);
  a152=(a152*a148);
  a182=(a182+a152);
  a152=(a014*a090);
  a064=casadi_fabs(a090);
  a152=(a152*a064);
  a182=(a182+a152);
  a152=(a109*a164);
  a152=(a152*a148);
  a182=(a182-a152);
  a152=(a111*a170);
  a182=(a182+a152);
  a152=(a112*a139);
  a152=(a152*a095);
  a182=(a182+a152);
  a152=(a176*a089);
  a182=(a182+a152);
  a152=(a085*a091);
  a182=(a182+a152);
  a152=(a110*a119);
  a152=(a152*a139);
  a182=(a182-a152);
  a152=(a113*a185);
  a182=(a182-a152);
  a152=(a180*a089);
  a182=(a182-a152);
  a152=(a187*a091);
  a182=(a182-a152);
  a152=(a114*a119);
  a152=(a152*a139);
  a182=(a182+a152);
  a152=(a115*a139);
  a152=(a152*a095);
  a182=(a182-a152);
  a152=(a056*a182);
  a183=(a183+a152);
  a152=(a112*a098);
  a174=(a090*a174);
  a155=(a155*a015);
  a174=(a174+a155);
  a156=(a063*a156);
  a174=(a174+a156);
  a152=(a152-a174);
  a174=(a109*a090);
  a174=(a174*a148);
  a152=(a152+a174);
  a174=(a047*a090);
  a156=(a174*a148);
  a152=(a152+a156);
  a156=(a072*a164);
  a156=(a156*a154);
  a152=(a152+a156);
  a156=(a118*a015);
  a156=(a156*a172);
  a152=(a152+a156);
  a156=(a051*a172);
  a156=(a156*a012);
  a152=(a152+a156);
  a156=(a061*a015);
  a172=(a156*a172);
  a152=(a152+a172);
  a172=(a074*a090);
  a012=(a172*a148);
  a152=(a152-a012);
  a012=(a120*a119);
  a012=(a012*a139);
  a152=(a152+a012);
  a012=(a113*a171);
  a152=(a152+a012);
  a180=(a180*a079);
  a152=(a152+a180);
  a180=(a173*a091);
  a152=(a152+a180);
  a170=(a040*a170);
  a152=(a152-a170);
  a170=(a115*a098);
  a152=(a152-a170);
  a176=(a176*a079);
  a152=(a152-a176);
  a176=(a177*a091);
  a152=(a152-a176);
  a181=(a084*a181);
  a152=(a152+a181);
  a181=(a088*a119);
  a181=(a181*a139);
  a152=(a152-a181);
  a181=(a116*a152);
  a183=(a183+a181);
  a190=(a090*a190);
  a184=(a028*a184);
  a190=(a190-a184);
  a149=(a149*a015);
  a190=(a190+a149);
  a172=(a172*a164);
  a190=(a190+a172);
  a172=(a108*a148);
  a172=(a172*a094);
  a190=(a190+a172);
  a015=(a029*a015);
  a015=(a015*a022);
  a190=(a190+a015);
  a015=(a042*a022);
  a015=(a015*a010);
  a190=(a190+a015);
  a015=(a110*a098);
  a190=(a190-a015);
  a015=(a008*a090);
  a015=(a015*a164);
  a190=(a190-a015);
  a174=(a174*a164);
  a190=(a190-a174);
  a156=(a156*a022);
  a190=(a190-a156);
  a185=(a040*a185);
  a190=(a190+a185);
  a185=(a114*a098);
  a190=(a190+a185);
  a187=(a187*a079);
  a190=(a190+a187);
  a177=(a177*a089);
  a190=(a190+a177);
  a177=(a120*a139);
  a177=(a177*a095);
  a190=(a190-a177);
  a171=(a111*a171);
  a190=(a190-a171);
  a085=(a085*a079);
  a190=(a190-a085);
  a173=(a173*a089);
  a190=(a190-a173);
  a173=(a088*a139);
  a173=(a173*a095);
  a190=(a190+a173);
  a175=(a078*a175);
  a190=(a190+a175);
  a175=(a103*a190);
  a183=(a183+a175);
  a175=(a021*a183);
  a175=(a003+a175);
  a173=(a164/a139);
  a173=(a173*a095);
  a085=(a148/a139);
  a085=(a085*a119);
  a173=(a173+a085);
  a085=(a021*a173);
  a085=(a004+a085);
  a171=cos(a085);
  a177=(a164*a095);
  a055=tan(a055);
  a177=(a177*a055);
  a090=(a090+a177);
  a177=(a148*a119);
  a177=(a177*a055);
  a090=(a090+a177);
  a177=(a021*a090);
  a177=(a006+a177);
  a055=sin(a177);
  a187=(a171*a055);
  a164=(a164*a119);
  a148=(a148*a095);
  a164=(a164-a148);
  a148=(a021*a164);
  a148=(a009+a148);
  a185=sin(a148);
  a156=(a187*a185);
  a177=cos(a177);
  a085=sin(a085);
  a022=(a177*a085);
  a156=(a156-a022);
  a174=(a175*a156);
  a015=(a069*a140);
  a010=(a121*a186);
  a015=(a015+a010);
  a010=(a122*a191);
  a015=(a015+a010);
  a010=(a123*a182);
  a015=(a015+a010);
  a010=(a124*a152);
  a015=(a015+a010);
  a010=(a125*a190);
  a015=(a015+a010);
  a010=(a021*a015);
  a010=(a016+a010);
  a172=(a055*a085);
  a094=(a177*a171);
  a149=(a094*a185);
  a149=(a172+a149);
  a184=(a010*a149);
  a174=(a174+a184);
  a184=(a130*a140);
  a181=(a132*a186);
  a184=(a184+a181);
  a181=(a133*a191);
  a184=(a184+a181);
  a181=(a134*a182);
  a184=(a184+a181);
  a181=(a135*a152);
  a184=(a184+a181);
  a181=(a136*a190);
  a184=(a184+a181);
  a181=(a021*a184);
  a181=(a020+a181);
  a176=(a181*a171);
  a170=cos(a148);
  a176=(a176*a170);
  a174=(a174+a176);
  a176=(2.*a174);
  a138=(a138+a176);
  a176=(a025*a185);
  a176=(a024+a176);
  a180=(a141*a140);
  a012=(a143*a186);
  a180=(a180+a012);
  a012=(a144*a191);
  a180=(a180+a012);
  a012=(a145*a182);
  a180=(a180+a012);
  a012=(a146*a152);
  a180=(a180+a012);
  a012=(a147*a190);
  a180=(a180+a012);
  a012=(a021*a180);
  a012=(a027+a012);
  a154=(a028*a012);
  a101=(a021*a101);
  a101=(a000+a101);
  a101=(a101*a044);
  a128=(a105*a128);
  a165=(a126*a165);
  a128=(a128+a165);
  a165=(a137*a139);
  a165=(a165*a070);
  a128=(a128+a165);
  a165=(a021*a128);
  a165=(a046+a165);
  a165=(a165*a043);
  a101=(a101+a165);
  a101=(a041*a101);
  a150=(a150+a101);
  a101=cos(a150);
  a165=(a032*a101);
  a105=(a105*a139);
  a105=(a105*a095);
  a137=(a137*a098);
  a105=(a105-a137);
  a126=(a126*a119);
  a126=(a126*a139);
  a105=(a105+a126);
  a126=(a021*a105);
  a126=(a050+a126);
  a126=casadi_fmax(a049,a126);
  a126=(a048*a126);
  a126=exp(a126);
  a165=(a165*a126);
  a165=(a165*a043);
  a165=(a031+a165);
  a172=(a172*a185);
  a094=(a094+a172);
  a172=(a165*a094);
  a139=(a175-a172);
  a119=(a054*a101);
  a119=(a119*a126);
  a119=(a053+a119);
  a137=(a119*a156);
  a139=(a139-a137);
  a098=(a058*a126);
  a150=sin(a150);
  a098=(a098*a150);
  a098=(a057+a098);
  a095=(a098*a170);
  a095=(a095*a055);
  a139=(a139-a095);
  a070=(a030*a139);
  a154=(a154+a070);
  a070=(a012*a154);
  a176=(a176-a070);
  a070=(a172+a137);
  a070=(a070+a095);
  a155=(a012*a070);
  a101=(a039*a101);
  a101=(a101*a126);
  a064=(a101*a185);
  a155=(a155-a064);
  a013=(a157*a140);
  a052=(a159*a186);
  a013=(a013+a052);
  a052=(a160*a191);
  a013=(a013+a052);
  a052=(a161*a182);
  a013=(a013+a052);
  a052=(a162*a152);
  a013=(a013+a052);
  a052=(a163*a190);
  a013=(a013+a052);
  a052=(a021*a013);
  a052=(a033+a052);
  a022=(a022*a185);
  a102=(a022-a187);
  a129=(a165*a102);
  a192=(a119*a149);
  a193=(a129+a192);
  a194=(a098*a177);
  a194=(a194*a170);
  a193=(a193+a194);
  a195=(a052*a193);
  a155=(a155-a195);
  a195=(a039*a126);
  a195=(a195*a043);
  a195=(a195*a150);
  a196=(a195*a170);
  a196=(a196*a085);
  a155=(a155+a196);
  a126=(a071*a126);
  a126=(a126*a150);
  a150=(a126*a171);
  a150=(a150*a170);
  a155=(a155+a150);
  a155=(a061*a155);
  a176=(a176-a155);
  a155=(a063*a052);
  a197=(a010-a129);
  a197=(a197-a192);
  a197=(a197-a194);
  a198=(a073*a197);
  a155=(a155+a198);
  a198=(a052*a155);
  a176=(a176+a198);
  a196=(a196-a064);
  a196=(a196+a150);
  a150=(a075*a196);
  a176=(a176+a150);
  a098=(a098*a185);
  a150=(a181+a098);
  a064=(a165*a170);
  a064=(a064*a085);
  a150=(a150-a064);
  a119=(a119*a171);
  a119=(a119*a170);
  a150=(a150-a119);
  a171=(a038*a150);
  a198=casadi_fabs(a150);
  a171=(a171*a198);
  a176=(a176+a171);
  a171=(a005*a012);
  a198=(a171*a175);
  a176=(a176+a198);
  a199=casadi_sq(a052);
  a200=(a080*a199);
  a176=(a176+a200);
  a200=casadi_sq(a012);
  a201=(a080*a200);
  a176=(a176+a201);
  a201=(a083*a185);
  a176=(a176-a201);
  a201=(a005*a052);
  a202=(a201*a010);
  a176=(a176-a202);
  a140=(a178*a140);
  a186=(a179*a186);
  a140=(a140+a186);
  a191=(a096*a191);
  a140=(a140+a191);
  a182=(a106*a182);
  a140=(a140+a182);
  a152=(a081*a152);
  a140=(a140+a152);
  a190=(a117*a190);
  a140=(a140+a190);
  a190=(a021*a140);
  a190=(a086+a190);
  a152=(a005*a190);
  a182=(a152*a052);
  a191=(a182*a089);
  a176=(a176-a191);
  a191=(a152*a012);
  a186=(a191*a091);
  a176=(a176-a186);
  a186=(a023*a176);
  a203=(a195*a094);
  a156=(a126*a156);
  a203=(a203+a156);
  a156=(a101*a170);
  a156=(a156*a055);
  a204=(a203+a156);
  a205=(a075*a204);
  a206=(a190*a155);
  a193=(a190*a193);
  a203=(a203+a193);
  a064=(a064-a098);
  a064=(a064+a119);
  a119=(a012*a064);
  a203=(a203-a119);
  a203=(a203+a156);
  a156=(a030*a203);
  a206=(a206+a156);
  a205=(a205-a206);
  a206=(a061*a012);
  a206=(a206*a150);
  a205=(a205+a206);
  a206=(a097*a012);
  a156=casadi_fabs(a012);
  a206=(a206*a156);
  a205=(a205+a206);
  a206=(a011*a150);
  a206=(a206*a139);
  a205=(a205+a206);
  a206=(a059*a139);
  a119=(a172-a175);
  a119=(a119+a137);
  a119=(a119+a095);
  a119=casadi_fabs(a119);
  a206=(a206*a119);
  a205=(a205+a206);
  a206=(a152*a010);
  a205=(a205+a206);
  a098=casadi_sq(a190);
  a193=(a099*a098);
  a205=(a205+a193);
  a200=(a099*a200);
  a205=(a205+a200);
  a200=(a025*a170);
  a200=(a200*a055);
  a205=(a205-a200);
  a171=(a171*a181);
  a205=(a205-a171);
  a200=(a083*a170);
  a200=(a200*a055);
  a205=(a205+a200);
  a182=(a182*a079);
  a205=(a205-a182);
  a182=(a201*a012);
  a200=(a182*a091);
  a205=(a205-a200);
  a200=(a012*a104);
  a200=(a175+a200);
  a200=(a200-a172);
  a200=(a200-a137);
  a200=(a200-a095);
  a200=(a150*a200);
  a189=(a127-a189);
  a189=(a189/a188);
  a189=casadi_fmax(a007,a189);
  a189=casadi_fmin(a153,a189);
  a095=(a021*a189);
  a095=(a060+a095);
  a137=casadi_sq(a150);
  a172=(a095*a137);
  a200=(a200-a172);
  a172=(a082*a200);
  a205=(a205+a172);
  a172=(a093*a205);
  a186=(a186+a172);
  a172=(a190*a154);
  a195=(a195*a102);
  a126=(a126*a149);
  a195=(a195+a126);
  a064=(a052*a064);
  a064=(a195+a064);
  a070=(a190*a070);
  a064=(a064-a070);
  a101=(a101*a177);
  a101=(a101*a170);
  a064=(a064+a101);
  a070=(a073*a064);
  a172=(a172-a070);
  a195=(a195+a101);
  a101=(a075*a195);
  a172=(a172+a101);
  a101=(a045*a052);
  a070=casadi_fabs(a052);
  a101=(a101*a070);
  a172=(a172+a101);
  a101=(a062*a150);
  a101=(a101*a197);
  a172=(a172+a101);
  a101=(a019*a197);
  a126=(a192-a010);
  a187=(a187-a022);
  a165=(a165*a187);
  a126=(a126-a165);
  a126=(a126+a194);
  a126=casadi_fabs(a126);
  a101=(a101*a126);
  a172=(a172+a101);
  a201=(a201*a181);
  a172=(a172+a201);
  a098=(a107*a098);
  a172=(a172+a098);
  a199=(a107*a199);
  a172=(a172+a199);
  a199=(a025*a177);
  a199=(a199*a170);
  a172=(a172-a199);
  a199=(a061*a052);
  a199=(a199*a150);
  a172=(a172-a199);
  a152=(a152*a175);
  a172=(a172-a152);
  a199=(a083*a177);
  a199=(a199*a170);
  a172=(a172+a199);
  a191=(a191*a079);
  a172=(a172-a191);
  a182=(a182*a089);
  a172=(a172-a182);
  a182=(a052*a104);
  a182=(a010-a182);
  a182=(a182-a129);
  a182=(a182-a192);
  a182=(a182-a194);
  a182=(a150*a182);
  a166=(a169-a166);
  a166=(a166/a188);
  a166=casadi_fmax(a007,a166);
  a166=casadi_fmin(a153,a166);
  a021=(a021*a166);
  a021=(a068+a021);
  a137=(a021*a137);
  a182=(a182-a137);
  a137=(a082*a182);
  a172=(a172+a137);
  a137=(a017*a172);
  a186=(a186+a137);
  a137=(a065*a052);
  a194=(a063*a197);
  a137=(a137+a194);
  a194=(a012*a137);
  a194=(a066-a194);
  a192=(a154*a197);
  a194=(a194-a192);
  a192=(a100*a012);
  a129=(a028*a139);
  a192=(a192+a129);
  a129=(a052*a192);
  a194=(a194+a129);
  a129=(a155*a139);
  a194=(a194+a129);
  a129=(a008*a052);
  a129=(a129*a012);
  a194=(a194+a129);
  a129=(a014*a190);
  a191=casadi_fabs(a190);
  a129=(a129*a191);
  a194=(a194+a129);
  a129=(a109*a052);
  a129=(a129*a012);
  a194=(a194-a129);
  a129=(a111*a195);
  a194=(a194+a129);
  a129=(a112*a170);
  a129=(a129*a055);
  a194=(a194+a129);
  a129=(a201*a089);
  a194=(a194+a129);
  a129=(a171*a091);
  a194=(a194+a129);
  a129=(a110*a177);
  a129=(a129*a170);
  a194=(a194-a129);
  a129=(a113*a204);
  a194=(a194-a129);
  a129=(a152*a089);
  a194=(a194-a129);
  a129=(a206*a091);
  a194=(a194-a129);
  a129=(a114*a177);
  a129=(a129*a170);
  a194=(a194+a129);
  a129=(a115*a170);
  a129=(a129*a055);
  a194=(a194-a129);
  a129=(a056*a194);
  a186=(a186+a129);
  a129=(a112*a185);
  a192=(a190*a192);
  a155=(a155*a150);
  a192=(a192+a155);
  a064=(a063*a064);
  a192=(a192+a064);
  a129=(a129-a192);
  a192=(a109*a190);
  a192=(a192*a012);
  a129=(a129+a192);
  a192=(a047*a190);
  a064=(a192*a012);
  a129=(a129+a064);
  a064=(a072*a052);
  a064=(a064*a070);
  a129=(a129+a064);
  a064=(a118*a150);
  a064=(a064*a197);
  a129=(a129+a064);
  a064=(a051*a197);
  a064=(a064*a126);
  a129=(a129+a064);
  a064=(a061*a150);
  a197=(a064*a197);
  a129=(a129+a197);
  a197=(a074*a190);
  a126=(a197*a012);
  a129=(a129-a126);
  a126=(a120*a177);
  a126=(a126*a170);
  a129=(a129+a126);
  a126=(a113*a196);
  a129=(a129+a126);
  a152=(a152*a079);
  a129=(a129+a152);
  a152=(a198*a091);
  a129=(a129+a152);
  a195=(a040*a195);
  a129=(a129-a195);
  a195=(a115*a185);
  a129=(a129-a195);
  a201=(a201*a079);
  a129=(a129-a201);
  a201=(a202*a091);
  a129=(a129-a201);
  a182=(a084*a182);
  a129=(a129+a182);
  a182=(a088*a177);
  a182=(a182*a170);
  a129=(a129-a182);
  a182=(a116*a129);
  a186=(a186+a182);
  a137=(a190*a137);
  a203=(a028*a203);
  a137=(a137-a203);
  a154=(a154*a150);
  a137=(a137+a154);
  a197=(a197*a052);
  a137=(a137+a197);
  a197=(a108*a012);
  a197=(a197*a156);
  a137=(a137+a197);
  a150=(a029*a150);
  a150=(a150*a139);
  a137=(a137+a150);
  a150=(a042*a139);
  a150=(a150*a119);
  a137=(a137+a150);
  a150=(a110*a185);
  a137=(a137-a150);
  a150=(a008*a190);
  a150=(a150*a052);
  a137=(a137-a150);
  a192=(a192*a052);
  a137=(a137-a192);
  a064=(a064*a139);
  a137=(a137-a064);
  a204=(a040*a204);
  a137=(a137+a204);
  a204=(a114*a185);
  a137=(a137+a204);
  a206=(a206*a079);
  a137=(a137+a206);
  a202=(a202*a089);
  a137=(a137+a202);
  a202=(a120*a170);
  a202=(a202*a055);
  a137=(a137-a202);
  a196=(a111*a196);
  a137=(a137-a196);
  a171=(a171*a079);
  a137=(a137-a171);
  a198=(a198*a089);
  a137=(a137-a198);
  a198=(a088*a170);
  a198=(a198*a055);
  a137=(a137+a198);
  a200=(a078*a200);
  a137=(a137+a200);
  a200=(a103*a137);
  a186=(a186+a200);
  a200=(a001*a186);
  a200=(a003+a200);
  a198=(a052/a170);
  a198=(a198*a055);
  a171=(a012/a170);
  a171=(a171*a177);
  a198=(a198+a171);
  a171=(a001*a198);
  a171=(a004+a171);
  a196=cos(a171);
  a202=(a052*a055);
  a148=tan(a148);
  a202=(a202*a148);
  a190=(a190+a202);
  a202=(a012*a177);
  a202=(a202*a148);
  a190=(a190+a202);
  a202=(a001*a190);
  a202=(a006+a202);
  a148=sin(a202);
  a206=(a196*a148);
  a052=(a052*a177);
  a012=(a012*a055);
  a052=(a052-a012);
  a012=(a001*a052);
  a012=(a009+a012);
  a204=sin(a012);
  a064=(a206*a204);
  a202=cos(a202);
  a171=sin(a171);
  a139=(a202*a171);
  a064=(a064-a139);
  a192=(a200*a064);
  a150=(a069*a176);
  a119=(a121*a205);
  a150=(a150+a119);
  a119=(a122*a172);
  a150=(a150+a119);
  a119=(a123*a194);
  a150=(a150+a119);
  a119=(a124*a129);
  a150=(a150+a119);
  a119=(a125*a137);
  a150=(a150+a119);
  a119=(a001*a150);
  a119=(a016+a119);
  a197=(a148*a171);
  a156=(a202*a196);
  a154=(a156*a204);
  a154=(a197+a154);
  a203=(a119*a154);
  a192=(a192+a203);
  a203=(a130*a176);
  a182=(a132*a205);
  a203=(a203+a182);
  a182=(a133*a172);
  a203=(a203+a182);
  a182=(a134*a194);
  a203=(a203+a182);
  a182=(a135*a129);
  a203=(a203+a182);
  a182=(a136*a137);
  a203=(a203+a182);
  a182=(a001*a203);
  a182=(a020+a182);
  a201=(a182*a196);
  a195=cos(a012);
  a201=(a201*a195);
  a192=(a192+a201);
  a138=(a138+a192);
  a138=(a002*a138);
  a138=(a000+a138);
  if (res[0]!=0) res[0][0]=a138;
  a128=(2.*a128);
  a018=(a018+a128);
  a094=(a175*a094);
  a102=(a010*a102);
  a094=(a094+a102);
  a102=(a181*a170);
  a102=(a102*a085);
  a094=(a094+a102);
  a102=(2.*a094);
  a018=(a018+a102);
  a197=(a197*a204);
  a156=(a156+a197);
  a197=(a200*a156);
  a139=(a139*a204);
  a102=(a139-a206);
  a085=(a119*a102);
  a197=(a197+a085);
  a085=(a182*a195);
  a085=(a085*a171);
  a197=(a197+a085);
  a018=(a018+a197);
  a018=(a002*a018);
  a018=(a046+a018);
  if (res[0]!=0) res[0][1]=a018;
  a105=(2.*a105);
  a151=(a151+a105);
  a175=(a175*a170);
  a175=(a175*a055);
  a181=(a181*a185);
  a175=(a175-a181);
  a010=(a010*a177);
  a010=(a010*a170);
  a175=(a175+a010);
  a010=(2.*a175);
  a151=(a151+a010);
  a010=(a200*a195);
  a010=(a010*a148);
  a170=(a182*a204);
  a010=(a010-a170);
  a170=(a119*a202);
  a170=(a170*a195);
  a010=(a010+a170);
  a151=(a151+a010);
  a151=(a002*a151);
  a151=(a050+a151);
  if (res[0]!=0) res[0][2]=a151;
  a090=(2.*a090);
  a067=(a067+a090);
  a190=(2.*a190);
  a067=(a067+a190);
  a190=(a178*a176);
  a090=(a179*a205);
  a190=(a190+a090);
  a090=(a096*a172);
  a190=(a190+a090);
  a090=(a106*a194);
  a190=(a190+a090);
  a090=(a081*a129);
  a190=(a190+a090);
  a090=(a117*a137);
  a190=(a190+a090);
  a090=(a001*a190);
  a090=(a086+a090);
  a151=(a157*a176);
  a010=(a159*a205);
  a151=(a151+a010);
  a010=(a160*a172);
  a151=(a151+a010);
  a010=(a161*a194);
  a151=(a151+a010);
  a010=(a162*a129);
  a151=(a151+a010);
  a010=(a163*a137);
  a151=(a151+a010);
  a010=(a001*a151);
  a010=(a033+a010);
  a170=(a010*a148);
  a012=tan(a012);
  a170=(a170*a012);
  a170=(a090+a170);
  a176=(a141*a176);
  a205=(a143*a205);
  a176=(a176+a205);
  a172=(a144*a172);
  a176=(a176+a172);
  a194=(a145*a194);
  a176=(a176+a194);
  a129=(a146*a129);
  a176=(a176+a129);
  a137=(a147*a137);
  a176=(a176+a137);
  a137=(a001*a176);
  a137=(a027+a137);
  a129=(a137*a202);
  a129=(a129*a012);
  a170=(a170+a129);
  a067=(a067+a170);
  a067=(a002*a067);
  a006=(a006+a067);
  if (res[0]!=0) res[0][3]=a006;
  a164=(2.*a164);
  a076=(a076+a164);
  a052=(2.*a052);
  a076=(a076+a052);
  a052=(a010*a202);
  a164=(a137*a148);
  a052=(a052-a164);
  a076=(a076+a052);
  a076=(a002*a076);
  a009=(a009+a076);
  if (res[0]!=0) res[0][4]=a009;
  a173=(2.*a173);
  a077=(a077+a173);
  a198=(2.*a198);
  a077=(a077+a198);
  a198=(a010/a195);
  a198=(a198*a148);
  a173=(a137/a195);
  a173=(a173*a202);
  a198=(a198+a173);
  a077=(a077+a198);
  a077=(a002*a077);
  a004=(a004+a077);
  if (res[0]!=0) res[0][5]=a004;
  a184=(2.*a184);
  a131=(a131+a184);
  a203=(2.*a203);
  a131=(a131+a203);
  a203=(a025*a204);
  a024=(a024+a203);
  a203=(a028*a137);
  a037=(a037+a001);
  a036=(a036*a037);
  a036=(a036/a034);
  a035=(a035+a036);
  a174=(a001*a174);
  a000=(a000+a174);
  a000=(a000*a044);
  a094=(a001*a094);
  a046=(a046+a094);
  a046=(a046*a043);
  a000=(a000+a046);
  a041=(a041*a000);
  a035=(a035+a041);
  a041=cos(a035);
  a032=(a032*a041);
  a175=(a001*a175);
  a050=(a050+a175);
  a049=casadi_fmax(a049,a050);
  a048=(a048*a049);
  a048=exp(a048);
  a032=(a032*a048);
  a032=(a032*a043);
  a031=(a031+a032);
  a032=(a031*a156);
  a049=(a200-a032);
  a054=(a054*a041);
  a054=(a054*a048);
  a053=(a053+a054);
  a054=(a053*a064);
  a049=(a049-a054);
  a058=(a058*a048);
  a035=sin(a035);
  a058=(a058*a035);
  a057=(a057+a058);
  a058=(a057*a195);
  a058=(a058*a148);
  a049=(a049-a058);
  a050=(a030*a049);
  a203=(a203+a050);
  a050=(a137*a203);
  a024=(a024-a050);
  a050=(a032+a054);
  a050=(a050+a058);
  a175=(a137*a050);
  a041=(a039*a041);
  a041=(a041*a048);
  a000=(a041*a204);
  a175=(a175-a000);
  a046=(a031*a102);
  a094=(a053*a154);
  a044=(a046+a094);
  a174=(a057*a202);
  a174=(a174*a195);
  a044=(a044+a174);
  a036=(a010*a044);
  a175=(a175-a036);
  a039=(a039*a048);
  a039=(a039*a043);
  a039=(a039*a035);
  a043=(a039*a195);
  a043=(a043*a171);
  a175=(a175+a043);
  a071=(a071*a048);
  a071=(a071*a035);
  a035=(a071*a196);
  a035=(a035*a195);
  a175=(a175+a035);
  a175=(a061*a175);
  a024=(a024-a175);
  a175=(a063*a010);
  a048=(a119-a046);
  a048=(a048-a094);
  a048=(a048-a174);
  a036=(a073*a048);
  a175=(a175+a036);
  a036=(a010*a175);
  a024=(a024+a036);
  a043=(a043-a000);
  a043=(a043+a035);
  a035=(a075*a043);
  a024=(a024+a035);
  a057=(a057*a204);
  a035=(a182+a057);
  a000=(a031*a195);
  a000=(a000*a171);
  a035=(a035-a000);
  a053=(a053*a196);
  a053=(a053*a195);
  a035=(a035-a053);
  a038=(a038*a035);
  a196=casadi_fabs(a035);
  a038=(a038*a196);
  a024=(a024+a038);
  a038=(a005*a137);
  a196=(a038*a200);
  a024=(a024+a196);
  a171=casadi_sq(a010);
  a036=(a080*a171);
  a024=(a024+a036);
  a036=casadi_sq(a137);
  a080=(a080*a036);
  a024=(a024+a080);
  a080=(a083*a204);
  a024=(a024-a080);
  a080=(a005*a010);
  a034=(a080*a119);
  a024=(a024-a034);
  a005=(a005*a090);
  a037=(a005*a010);
  a184=(a037*a089);
  a024=(a024-a184);
  a184=(a005*a137);
  a004=(a184*a091);
  a024=(a024-a004);
  a130=(a130*a024);
  a156=(a039*a156);
  a064=(a071*a064);
  a156=(a156+a064);
  a064=(a041*a195);
  a064=(a064*a148);
  a004=(a156+a064);
  a077=(a075*a004);
  a198=(a090*a175);
  a044=(a090*a044);
  a156=(a156+a044);
  a000=(a000-a057);
  a000=(a000+a053);
  a053=(a137*a000);
  a156=(a156-a053);
  a156=(a156+a064);
  a030=(a030*a156);
  a198=(a198+a030);
  a077=(a077-a198);
  a198=(a061*a137);
  a198=(a198*a035);
  a077=(a077+a198);
  a097=(a097*a137);
  a198=casadi_fabs(a137);
  a097=(a097*a198);
  a077=(a077+a097);
  a011=(a011*a035);
  a011=(a011*a049);
  a077=(a077+a011);
  a059=(a059*a049);
  a011=(a032-a200);
  a011=(a011+a054);
  a011=(a011+a058);
  a011=casadi_fabs(a011);
  a059=(a059*a011);
  a077=(a077+a059);
  a059=(a005*a119);
  a077=(a077+a059);
  a097=casadi_sq(a090);
  a030=(a099*a097);
  a077=(a077+a030);
  a099=(a099*a036);
  a077=(a077+a099);
  a099=(a025*a195);
  a099=(a099*a148);
  a077=(a077-a099);
  a038=(a038*a182);
  a077=(a077-a038);
  a099=(a083*a195);
  a099=(a099*a148);
  a077=(a077+a099);
  a037=(a037*a079);
  a077=(a077-a037);
  a037=(a080*a137);
  a099=(a037*a091);
  a077=(a077-a099);
  a099=(a137*a104);
  a099=(a200+a099);
  a099=(a099-a032);
  a099=(a099-a054);
  a099=(a099-a058);
  a099=(a035*a099);
  a095=(a127-a095);
  a095=(a095/a188);
  a095=casadi_fmax(a007,a095);
  a095=casadi_fmin(a153,a095);
  a058=(a001*a095);
  a058=(a060+a058);
  a054=casadi_sq(a035);
  a032=(a058*a054);
  a099=(a099-a032);
  a032=(a082*a099);
  a077=(a077+a032);
  a132=(a132*a077);
  a130=(a130+a132);
  a132=(a090*a203);
  a039=(a039*a102);
  a071=(a071*a154);
  a039=(a039+a071);
  a000=(a010*a000);
  a000=(a039+a000);
  a050=(a090*a050);
  a000=(a000-a050);
  a041=(a041*a202);
  a041=(a041*a195);
  a000=(a000+a041);
  a073=(a073*a000);
  a132=(a132-a073);
  a039=(a039+a041);
  a075=(a075*a039);
  a132=(a132+a075);
  a045=(a045*a010);
  a075=casadi_fabs(a010);
  a045=(a045*a075);
  a132=(a132+a045);
  a062=(a062*a035);
  a062=(a062*a048);
  a132=(a132+a062);
  a019=(a019*a048);
  a062=(a094-a119);
  a206=(a206-a139);
  a031=(a031*a206);
  a062=(a062-a031);
  a062=(a062+a174);
  a062=casadi_fabs(a062);
  a019=(a019*a062);
  a132=(a132+a019);
  a080=(a080*a182);
  a132=(a132+a080);
  a097=(a107*a097);
  a132=(a132+a097);
  a107=(a107*a171);
  a132=(a132+a107);
  a025=(a025*a202);
  a025=(a025*a195);
  a132=(a132-a025);
  a025=(a061*a010);
  a025=(a025*a035);
  a132=(a132-a025);
  a005=(a005*a200);
  a132=(a132-a005);
  a083=(a083*a202);
  a083=(a083*a195);
  a132=(a132+a083);
  a184=(a184*a079);
  a132=(a132-a184);
  a037=(a037*a089);
  a132=(a132-a037);
  a104=(a010*a104);
  a119=(a119-a104);
  a119=(a119-a046);
  a119=(a119-a094);
  a119=(a119-a174);
  a119=(a035*a119);
  a021=(a169-a021);
  a021=(a021/a188);
  a021=casadi_fmax(a007,a021);
  a021=casadi_fmin(a153,a021);
  a001=(a001*a021);
  a001=(a068+a001);
  a054=(a001*a054);
  a119=(a119-a054);
  a082=(a082*a119);
  a132=(a132+a082);
  a133=(a133*a132);
  a130=(a130+a133);
  a065=(a065*a010);
  a133=(a063*a048);
  a065=(a065+a133);
  a133=(a137*a065);
  a066=(a066-a133);
  a133=(a203*a048);
  a066=(a066-a133);
  a100=(a100*a137);
  a133=(a028*a049);
  a100=(a100+a133);
  a133=(a010*a100);
  a066=(a066+a133);
  a133=(a175*a049);
  a066=(a066+a133);
  a133=(a008*a010);
  a133=(a133*a137);
  a066=(a066+a133);
  a014=(a014*a090);
  a133=casadi_fabs(a090);
  a014=(a014*a133);
  a066=(a066+a014);
  a014=(a109*a010);
  a014=(a014*a137);
  a066=(a066-a014);
  a014=(a111*a039);
  a066=(a066+a014);
  a014=(a112*a195);
  a014=(a014*a148);
  a066=(a066+a014);
  a014=(a080*a089);
  a066=(a066+a014);
  a014=(a038*a091);
  a066=(a066+a014);
  a014=(a110*a202);
  a014=(a014*a195);
  a066=(a066-a014);
  a014=(a113*a004);
  a066=(a066-a014);
  a014=(a005*a089);
  a066=(a066-a014);
  a014=(a059*a091);
  a066=(a066-a014);
  a014=(a114*a202);
  a014=(a014*a195);
  a066=(a066+a014);
  a014=(a115*a195);
  a014=(a014*a148);
  a066=(a066-a014);
  a134=(a134*a066);
  a130=(a130+a134);
  a112=(a112*a204);
  a100=(a090*a100);
  a175=(a175*a035);
  a100=(a100+a175);
  a063=(a063*a000);
  a100=(a100+a063);
  a112=(a112-a100);
  a109=(a109*a090);
  a109=(a109*a137);
  a112=(a112+a109);
  a047=(a047*a090);
  a109=(a047*a137);
  a112=(a112+a109);
  a072=(a072*a010);
  a072=(a072*a075);
  a112=(a112+a072);
  a118=(a118*a035);
  a118=(a118*a048);
  a112=(a112+a118);
  a051=(a051*a048);
  a051=(a051*a062);
  a112=(a112+a051);
  a061=(a061*a035);
  a048=(a061*a048);
  a112=(a112+a048);
  a074=(a074*a090);
  a048=(a074*a137);
  a112=(a112-a048);
  a048=(a120*a202);
  a048=(a048*a195);
  a112=(a112+a048);
  a113=(a113*a043);
  a112=(a112+a113);
  a005=(a005*a079);
  a112=(a112+a005);
  a005=(a196*a091);
  a112=(a112+a005);
  a039=(a040*a039);
  a112=(a112-a039);
  a115=(a115*a204);
  a112=(a112-a115);
  a080=(a080*a079);
  a112=(a112-a080);
  a091=(a034*a091);
  a112=(a112-a091);
  a084=(a084*a119);
  a112=(a112+a084);
  a202=(a088*a202);
  a202=(a202*a195);
  a112=(a112-a202);
  a135=(a135*a112);
  a130=(a130+a135);
  a065=(a090*a065);
  a028=(a028*a156);
  a065=(a065-a028);
  a203=(a203*a035);
  a065=(a065+a203);
  a074=(a074*a010);
  a065=(a065+a074);
  a108=(a108*a137);
  a108=(a108*a198);
  a065=(a065+a108);
  a029=(a029*a035);
  a029=(a029*a049);
  a065=(a065+a029);
  a042=(a042*a049);
  a042=(a042*a011);
  a065=(a065+a042);
  a110=(a110*a204);
  a065=(a065-a110);
  a008=(a008*a090);
  a008=(a008*a010);
  a065=(a065-a008);
  a047=(a047*a010);
  a065=(a065-a047);
  a061=(a061*a049);
  a065=(a065-a061);
  a040=(a040*a004);
  a065=(a065+a040);
  a114=(a114*a204);
  a065=(a065+a114);
  a059=(a059*a079);
  a065=(a065+a059);
  a034=(a034*a089);
  a065=(a065+a034);
  a120=(a120*a195);
  a120=(a120*a148);
  a065=(a065-a120);
  a111=(a111*a043);
  a065=(a065-a111);
  a038=(a038*a079);
  a065=(a065-a038);
  a196=(a196*a089);
  a065=(a065-a196);
  a088=(a088*a195);
  a088=(a088*a148);
  a065=(a065+a088);
  a078=(a078*a099);
  a065=(a065+a078);
  a136=(a136*a065);
  a130=(a130+a136);
  a131=(a131+a130);
  a131=(a002*a131);
  a020=(a020+a131);
  if (res[0]!=0) res[0][6]=a020;
  a183=(2.*a183);
  a092=(a092+a183);
  a186=(2.*a186);
  a092=(a092+a186);
  a023=(a023*a024);
  a093=(a093*a077);
  a023=(a023+a093);
  a017=(a017*a132);
  a023=(a023+a017);
  a056=(a056*a066);
  a023=(a023+a056);
  a116=(a116*a112);
  a023=(a023+a116);
  a103=(a103*a065);
  a023=(a023+a103);
  a092=(a092+a023);
  a092=(a002*a092);
  a003=(a003+a092);
  if (res[0]!=0) res[0][7]=a003;
  a015=(2.*a015);
  a087=(a087+a015);
  a150=(2.*a150);
  a087=(a087+a150);
  a069=(a069*a024);
  a121=(a121*a077);
  a069=(a069+a121);
  a122=(a122*a132);
  a069=(a069+a122);
  a123=(a123*a066);
  a069=(a069+a123);
  a124=(a124*a112);
  a069=(a069+a124);
  a125=(a125*a065);
  a069=(a069+a125);
  a087=(a087+a069);
  a087=(a002*a087);
  a016=(a016+a087);
  if (res[0]!=0) res[0][8]=a016;
  a140=(2.*a140);
  a026=(a026+a140);
  a190=(2.*a190);
  a026=(a026+a190);
  a178=(a178*a024);
  a179=(a179*a077);
  a178=(a178+a179);
  a096=(a096*a132);
  a178=(a178+a096);
  a106=(a106*a066);
  a178=(a178+a106);
  a081=(a081*a112);
  a178=(a178+a081);
  a117=(a117*a065);
  a178=(a178+a117);
  a026=(a026+a178);
  a026=(a002*a026);
  a086=(a086+a026);
  if (res[0]!=0) res[0][9]=a086;
  a013=(2.*a013);
  a158=(a158+a013);
  a151=(2.*a151);
  a158=(a158+a151);
  a157=(a157*a024);
  a159=(a159*a077);
  a157=(a157+a159);
  a160=(a160*a132);
  a157=(a157+a160);
  a161=(a161*a066);
  a157=(a157+a161);
  a162=(a162*a112);
  a157=(a157+a162);
  a163=(a163*a065);
  a157=(a157+a163);
  a158=(a158+a157);
  a158=(a002*a158);
  a033=(a033+a158);
  if (res[0]!=0) res[0][10]=a033;
  a180=(2.*a180);
  a142=(a142+a180);
  a176=(2.*a176);
  a142=(a142+a176);
  a141=(a141*a024);
  a143=(a143*a077);
  a141=(a141+a143);
  a144=(a144*a132);
  a141=(a141+a144);
  a145=(a145*a066);
  a141=(a141+a145);
  a146=(a146*a112);
  a141=(a141+a146);
  a147=(a147*a065);
  a141=(a141+a147);
  a142=(a142+a141);
  a142=(a002*a142);
  a027=(a027+a142);
  if (res[0]!=0) res[0][11]=a027;
  a166=(2.*a166);
  a167=(a167+a166);
  a021=(2.*a021);
  a167=(a167+a021);
  a001=(a169-a001);
  a001=(a001/a188);
  a001=casadi_fmax(a007,a001);
  a001=casadi_fmin(a153,a001);
  a167=(a167+a001);
  a167=(a002*a167);
  a068=(a068+a167);
  if (res[0]!=0) res[0][12]=a068;
  a189=(2.*a189);
  a168=(a168+a189);
  a095=(2.*a095);
  a168=(a168+a095);
  a058=(a127-a058);
  a058=(a058/a188);
  a007=casadi_fmax(a007,a058);
  a153=casadi_fmin(a153,a007);
  a168=(a168+a153);
  a002=(a002*a168);
  a060=(a060+a002);
  if (res[0]!=0) res[0][13]=a060;
  if (res[0]!=0) res[0][14]=a169;
  if (res[0]!=0) res[0][15]=a127;
  a127=arg[0]? arg[0][16] : 0;
  if (res[0]!=0) res[0][16]=a127;
  a127=arg[0]? arg[0][17] : 0;
  if (res[0]!=0) res[0][17]=a127;
  a127=arg[0]? arg[0][18] : 0;
  if (res[0]!=0) res[0][18]=a127;
  a127=arg[0]? arg[0][19] : 0;
  if (res[0]!=0) res[0][19]=a127;
  a127=arg[0]? arg[0][20] : 0;
  if (res[0]!=0) res[0][20]=a127;
  a127=arg[0]? arg[0][21] : 0;
  if (res[0]!=0) res[0][21]=a127;
  a127=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][22]=a127;
  a127=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][23]=a127;
  a127=arg[0]? arg[0][24] : 0;
  if (res[0]!=0) res[0][24]=a127;
  a127=arg[0]? arg[0][25] : 0;
  if (res[0]!=0) res[0][25]=a127;
  a127=arg[0]? arg[0][26] : 0;
  if (res[0]!=0) res[0][26]=a127;
  a127=arg[0]? arg[0][27] : 0;
  if (res[0]!=0) res[0][27]=a127;
  a127=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][28]=a127;
  a127=arg[0]? arg[0][29] : 0;
  if (res[0]!=0) res[0][29]=a127;
  a127=arg[0]? arg[0][30] : 0;
  if (res[0]!=0) res[0][30]=a127;
  a127=arg[0]? arg[0][31] : 0;
  if (res[0]!=0) res[0][31]=a127;
  a127=arg[0]? arg[0][32] : 0;
  if (res[0]!=0) res[0][32]=a127;
  a127=arg[0]? arg[0][33] : 0;
  if (res[0]!=0) res[0][33]=a127;
  a127=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][34]=a127;
  a127=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][35]=a127;
  a127=arg[0]? arg[0][36] : 0;
  if (res[0]!=0) res[0][36]=a127;
  a127=arg[0]? arg[0][37] : 0;
  if (res[0]!=0) res[0][37]=a127;
  a127=arg[0]? arg[0][38] : 0;
  if (res[0]!=0) res[0][38]=a127;
  a127=arg[0]? arg[0][39] : 0;
  if (res[0]!=0) res[0][39]=a127;
  a127=arg[0]? arg[0][40] : 0;
  if (res[0]!=0) res[0][40]=a127;
  a127=arg[0]? arg[0][41] : 0;
  if (res[0]!=0) res[0][41]=a127;
  a127=arg[0]? arg[0][42] : 0;
  if (res[0]!=0) res[0][42]=a127;
  a127=arg[0]? arg[0][43] : 0;
  if (res[0]!=0) res[0][43]=a127;
  a127=arg[0]? arg[0][44] : 0;
  if (res[0]!=0) res[0][44]=a127;
  a127=arg[0]? arg[0][45] : 0;
  if (res[0]!=0) res[0][45]=a127;
  a127=arg[0]? arg[0][46] : 0;
  if (res[0]!=0) res[0][46]=a127;
  a127=arg[0]? arg[0][47] : 0;
  if (res[0]!=0) res[0][47]=a127;
  a127=arg[0]? arg[0][48] : 0;
  if (res[0]!=0) res[0][48]=a127;
  a127=arg[0]? arg[0][49] : 0;
  if (res[0]!=0) res[0][49]=a127;
  a127=arg[0]? arg[0][50] : 0;
  if (res[0]!=0) res[0][50]=a127;
  a127=arg[0]? arg[0][51] : 0;
  if (res[0]!=0) res[0][51]=a127;
  a127=arg[0]? arg[0][52] : 0;
  if (res[0]!=0) res[0][52]=a127;
  a127=arg[0]? arg[0][53] : 0;
  if (res[0]!=0) res[0][53]=a127;
  a127=arg[0]? arg[0][54] : 0;
  if (res[0]!=0) res[0][54]=a127;
  a127=arg[0]? arg[0][55] : 0;
  if (res[0]!=0) res[0][55]=a127;
  a127=arg[0]? arg[0][56] : 0;
  if (res[0]!=0) res[0][56]=a127;
  a127=arg[0]? arg[0][57] : 0;
  if (res[0]!=0) res[0][57]=a127;
  a127=arg[0]? arg[0][58] : 0;
  if (res[0]!=0) res[0][58]=a127;
  a127=arg[0]? arg[0][59] : 0;
  if (res[0]!=0) res[0][59]=a127;
  a127=arg[0]? arg[0][60] : 0;
  if (res[0]!=0) res[0][60]=a127;
  a127=arg[0]? arg[0][61] : 0;
  if (res[0]!=0) res[0][61]=a127;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_advance(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_advance_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_advance_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_advance_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_advance_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_advance_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_advance_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_advance_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_advance_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "t";
    case 2: return "dt";
    case 3: return "loop";
    case 4: return "env";
    case 5: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_advance_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_advance_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s7;
    case 2: return casadi_s7;
    case 3: return casadi_s12;
    case 4: return casadi_s13;
    case 5: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_advance_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_advance_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_advance_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_hold:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0;
  a0=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a0;
  a0=arg[0]? arg[0][2] : 0;
  if (res[0]!=0) res[0][2]=a0;
  a0=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][3]=a0;
  a0=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][4]=a0;
  a0=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][5]=a0;
  a0=arg[0]? arg[0][6] : 0;
  if (res[0]!=0) res[0][6]=a0;
  a0=arg[0]? arg[0][7] : 0;
  if (res[0]!=0) res[0][7]=a0;
  a0=arg[0]? arg[0][8] : 0;
  if (res[0]!=0) res[0][8]=a0;
  a0=arg[0]? arg[0][9] : 0;
  if (res[0]!=0) res[0][9]=a0;
  a0=arg[0]? arg[0][10] : 0;
  if (res[0]!=0) res[0][10]=a0;
  a0=arg[0]? arg[0][11] : 0;
  if (res[0]!=0) res[0][11]=a0;
  a0=arg[0]? arg[0][12] : 0;
  if (res[0]!=0) res[0][12]=a0;
  a0=arg[0]? arg[0][13] : 0;
  if (res[0]!=0) res[0][13]=a0;
  a0=arg[0]? arg[0][14] : 0;
  if (res[0]!=0) res[0][14]=a0;
  a0=arg[0]? arg[0][15] : 0;
  if (res[0]!=0) res[0][15]=a0;
  a0=arg[0]? arg[0][16] : 0;
  if (res[0]!=0) res[0][16]=a0;
  a0=arg[0]? arg[0][17] : 0;
  if (res[0]!=0) res[0][17]=a0;
  a0=arg[0]? arg[0][18] : 0;
  if (res[0]!=0) res[0][18]=a0;
  a0=arg[0]? arg[0][19] : 0;
  if (res[0]!=0) res[0][19]=a0;
  a0=arg[0]? arg[0][20] : 0;
  if (res[0]!=0) res[0][20]=a0;
  a0=arg[0]? arg[0][21] : 0;
  if (res[0]!=0) res[0][21]=a0;
  a0=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][22]=a0;
  a0=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][23]=a0;
  a0=arg[0]? arg[0][24] : 0;
  if (res[0]!=0) res[0][24]=a0;
  a0=arg[0]? arg[0][25] : 0;
  if (res[0]!=0) res[0][25]=a0;
  a0=arg[0]? arg[0][26] : 0;
  if (res[0]!=0) res[0][26]=a0;
  a0=arg[0]? arg[0][27] : 0;
  if (res[0]!=0) res[0][27]=a0;
  a0=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][28]=a0;
  a0=arg[0]? arg[0][29] : 0;
  if (res[0]!=0) res[0][29]=a0;
  a0=arg[0]? arg[0][30] : 0;
  if (res[0]!=0) res[0][30]=a0;
  a0=arg[0]? arg[0][31] : 0;
  if (res[0]!=0) res[0][31]=a0;
  a0=arg[0]? arg[0][32] : 0;
  if (res[0]!=0) res[0][32]=a0;
  a0=arg[0]? arg[0][33] : 0;
  if (res[0]!=0) res[0][33]=a0;
  a0=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][34]=a0;
  a0=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][35]=a0;
  a0=arg[0]? arg[0][36] : 0;
  if (res[0]!=0) res[0][36]=a0;
  a0=arg[0]? arg[0][37] : 0;
  if (res[0]!=0) res[0][37]=a0;
  a0=arg[0]? arg[0][38] : 0;
  if (res[0]!=0) res[0][38]=a0;
  a0=arg[0]? arg[0][39] : 0;
  if (res[0]!=0) res[0][39]=a0;
  a0=arg[0]? arg[0][40] : 0;
  if (res[0]!=0) res[0][40]=a0;
  a0=arg[0]? arg[0][41] : 0;
  if (res[0]!=0) res[0][41]=a0;
  a0=arg[0]? arg[0][42] : 0;
  if (res[0]!=0) res[0][42]=a0;
  a0=arg[0]? arg[0][43] : 0;
  if (res[0]!=0) res[0][43]=a0;
  a0=arg[0]? arg[0][44] : 0;
  if (res[0]!=0) res[0][44]=a0;
  a0=arg[0]? arg[0][45] : 0;
  if (res[0]!=0) res[0][45]=a0;
  a0=arg[0]? arg[0][46] : 0;
  if (res[0]!=0) res[0][46]=a0;
  a0=arg[0]? arg[0][47] : 0;
  if (res[0]!=0) res[0][47]=a0;
  a0=arg[0]? arg[0][48] : 0;
  if (res[0]!=0) res[0][48]=a0;
  a0=arg[0]? arg[0][49] : 0;
  if (res[0]!=0) res[0][49]=a0;
  a0=arg[0]? arg[0][50] : 0;
  if (res[0]!=0) res[0][50]=a0;
  a0=arg[0]? arg[0][51] : 0;
  if (res[0]!=0) res[0][51]=a0;
  a0=arg[0]? arg[0][52] : 0;
  if (res[0]!=0) res[0][52]=a0;
  a0=arg[0]? arg[0][53] : 0;
  if (res[0]!=0) res[0][53]=a0;
  a0=arg[0]? arg[0][54] : 0;
  if (res[0]!=0) res[0][54]=a0;
  a0=arg[0]? arg[0][55] : 0;
  if (res[0]!=0) res[0][55]=a0;
  a0=arg[0]? arg[0][56] : 0;
  if (res[0]!=0) res[0][56]=a0;
  a0=arg[0]? arg[0][57] : 0;
  if (res[0]!=0) res[0][57]=a0;
  a0=arg[0]? arg[0][58] : 0;
  if (res[0]!=0) res[0][58]=a0;
  a0=arg[0]? arg[0][59] : 0;
  if (res[0]!=0) res[0][59]=a0;
  a0=arg[0]? arg[0][60] : 0;
  if (res[0]!=0) res[0][60]=a0;
  a0=arg[0]? arg[0][61] : 0;
  if (res[0]!=0) res[0][61]=a0;
  return 0;
}

/* agdi_fixed_thrust_fins_sample:(i0,i1[62],i2[8],i3[83],i4[11],i5[77])->(o0[62]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  switch (arg[0] ? casadi_to_int(*arg[0]) : 0) {
    case 0:
    if (casadi_f11(arg+1, res, iw, w, 0)) return 1;
    break;
    case 1:
    if (casadi_f4(arg+1, res, iw, w, 0)) return 1;
    break;
    case 2:
    if (casadi_f5(arg+1, res, iw, w, 0)) return 1;
    break;
    case 3:
    if (casadi_f4(arg+1, res, iw, w, 0)) return 1;
    break;
    case 4:
    if (casadi_f6(arg+1, res, iw, w, 0)) return 1;
    break;
    case 5:
    if (casadi_f7(arg+1, res, iw, w, 0)) return 1;
    break;
    default:
    if (casadi_f11(arg+1, res, iw, w, 0)) return 1;
    break;
  }
  return 0;
}

/* agdi_fixed_thrust_fins_step:(z[62],t,sample,dt,ref[8],gains[83],loop[11],env[7],p_plant[77],p_ctrl[77])->(z_next[62]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, w0, w1, w3, *w4=w+236, *w8=w+298, *w9=w+360;
  const casadi_real **arg1=arg+10, *wr2, *wr4, *wr5, *wr6, *wr7;
  /* #0: @0 = input[2][0] */
  w0 = arg[2] ? arg[2][0] : 0;
  /* #1: @1 = 1 */
  w1 = 1.;
  /* #2: @2 = input[6][0] */
  wr2 = arg[6] ? arg[6] : casadi_zeros;
  /* #3: @3 = @2[10] */
  w3 = wr2[10];
  /* #4: @1 = (@1+@3) */
  w1 += w3;
  /* #5: @0 = (@0*@1) */
  w0 *= w1;
  /* #6: @4 = input[0][0] */
  wr4 = arg[0] ? arg[0] : casadi_zeros;
  /* #7: @5 = input[4][0] */
  wr5 = arg[4] ? arg[4] : casadi_zeros;
  /* #8: @6 = input[5][0] */
  wr6 = arg[5] ? arg[5] : casadi_zeros;
  /* #9: @7 = input[9][0] */
  wr7 = arg[9] ? arg[9] : casadi_zeros;
  /* #10: @8 = agdi_fixed_thrust_fins_sample(@0, @4, @5, @6, @2, @7) */
  arg1[0]=(&w0);
  arg1[1]=wr4;
  arg1[2]=wr5;
  arg1[3]=wr6;
  arg1[4]=wr2;
  arg1[5]=wr7;
  res1[0]=w8;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #11: @0 = input[1][0] */
  w0 = arg[1] ? arg[1][0] : 0;
  /* #12: @1 = input[3][0] */
  w1 = arg[3] ? arg[3][0] : 0;
  /* #13: @9 = input[7][0] */
  casadi_copy(arg[7], 7, w9);
  /* #14: @7 = input[8][0] */
  wr7 = arg[8] ? arg[8] : casadi_zeros;
  /* #15: @4 = agdi_fixed_thrust_fins_advance(@8, @0, @1, @2, @9, @7) */
  arg1[0]=w8;
  arg1[1]=(&w0);
  arg1[2]=(&w1);
  arg1[3]=wr2;
  arg1[4]=w9;
  arg1[5]=wr7;
  res1[0]=w4;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #16: output[0][0] = @4 */
  casadi_copy(w4, 62, res[0]);
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_step(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_step_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_step_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_step_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_step_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_step_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_step_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_step_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_step_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "t";
    case 2: return "sample";
    case 3: return "dt";
    case 4: return "ref";
    case 5: return "gains";
    case 6: return "loop";
    case 7: return "env";
    case 8: return "p_plant";
    case 9: return "p_ctrl";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_step_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_step_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s7;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s10;
    case 5: return casadi_s11;
    case 6: return casadi_s12;
    case 7: return casadi_s13;
    case 8: return casadi_s4;
    case 9: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_step_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_step_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 21;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 367;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_step_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 21*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 367*sizeof(casadi_real);
  return 0;
}

/* agdi_fixed_thrust_fins_chunk:(z[62],t[1x256],sample[1x256],dt,ref[8x256],gains[83],loop[11],env[7],p_plant[77],p_ctrl[77])->(z_steps[62x256]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w00=w+549, w02, w04, w05, *w10=w+611, *w13=w+618;
  const casadi_real **arg1=arg+10, *wr00, *wr01, *wr03, *wr06, *wr07, *wr08, *wr09, *wr11, *wr12;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = @1[0] */
  w02 = wr01[0];
  /* #3: @3 = input[2][0] */
  wr03 = arg[2] ? arg[2] : casadi_zeros;
  /* #4: @4 = @3[0] */
  w04 = wr03[0];
  /* #5: @5 = input[3][0] */
  w05 = arg[3] ? arg[3][0] : 0;
  /* #6: @6 = input[4][0] */
  wr06 = arg[4] ? arg[4] : casadi_zeros;
  /* #7: @7 = @6[:8] */
  wr07 = wr06+0;
  /* #8: @8 = input[5][0] */
  wr08 = arg[5] ? arg[5] : casadi_zeros;
  /* #9: @9 = input[6][0] */
  wr09 = arg[6] ? arg[6] : casadi_zeros;
  /* #10: @10 = input[7][0] */
  casadi_copy(arg[7], 7, w10);
  /* #11: @11 = input[8][0] */
  wr11 = arg[8] ? arg[8] : casadi_zeros;
  /* #12: @12 = input[9][0] */
  wr12 = arg[9] ? arg[9] : casadi_zeros;
  /* #13: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=wr00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #14: output[0][0] = @13 */
  casadi_copy(w13, 62, res[0]);
  /* #15: @2 = @1[1] */
  w02 = wr01[1];
  /* #16: @4 = @3[1] */
  w04 = wr03[1];
  /* #17: @7 = @6[8:16] */
  wr07 = wr06+8;
  /* #18: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #19: output[0][1] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+62);
  /* #20: @2 = @1[2] */
  w02 = wr01[2];
  /* #21: @4 = @3[2] */
  w04 = wr03[2];
  /* #22: @7 = @6[16:24] */
  wr07 = wr06+16;
  /* #23: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #24: output[0][2] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+124);
  /* #25: @2 = @1[3] */
  w02 = wr01[3];
  /* #26: @4 = @3[3] */
  w04 = wr03[3];
  /* #27: @7 = @6[24:32] */
  wr07 = wr06+24;
  /* #28: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #29: output[0][3] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+186);
  /* #30: @2 = @1[4] */
  w02 = wr01[4];
  /* #31: @4 = @3[4] */
  w04 = wr03[4];
  /* #32: @7 = @6[32:40] */
  wr07 = wr06+32;
  /* #33: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #34: output[0][4] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+248);
  /* #35: @2 = @1[5] */
  w02 = wr01[5];
  /* #36: @4 = @3[5] */
  w04 = wr03[5];
  /* #37: @7 = @6[40:48] */
  wr07 = wr06+40;
  /* #38: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #39: output[0][5] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+310);
  /* #40: @2 = @1[6] */
  w02 = wr01[6];
  /* #41: @4 = @3[6] */
  w04 = wr03[6];
  /* #42: @7 = @6[48:56] */
  wr07 = wr06+48;
  /* #43: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #44: output[0][6] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+372);
  /* #45: @2 = @1[7] */
  w02 = wr01[7];
  /* #46: @4 = @3[7] */
  w04 = wr03[7];
  /* #47: @7 = @6[56:64] */
  wr07 = wr06+56;
  /* #48: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #49: output[0][7] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+434);
  /* #50: @2 = @1[8] */
  w02 = wr01[8];
  /* #51: @4 = @3[8] */
  w04 = wr03[8];
  /* #52: @7 = @6[64:72] */
  wr07 = wr06+64;
  /* #53: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][8] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+496);
  /* #55: @2 = @1[9] */
  w02 = wr01[9];
  /* #56: @4 = @3[9] */
  w04 = wr03[9];
  /* #57: @7 = @6[72:80] */
  wr07 = wr06+72;
  /* #58: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #59: output[0][9] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+558);
  /* #60: @2 = @1[10] */
  w02 = wr01[10];
  /* #61: @4 = @3[10] */
  w04 = wr03[10];
  /* #62: @7 = @6[80:88] */
  wr07 = wr06+80;
  /* #63: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #64: output[0][10] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+620);
  /* #65: @2 = @1[11] */
  w02 = wr01[11];
  /* #66: @4 = @3[11] */
  w04 = wr03[11];
  /* #67: @7 = @6[88:96] */
  wr07 = wr06+88;
  /* #68: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #69: output[0][11] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+682);
  /* #70: @2 = @1[12] */
  w02 = wr01[12];
  /* #71: @4 = @3[12] */
  w04 = wr03[12];
  /* #72: @7 = @6[96:104] */
  wr07 = wr06+96;
  /* #73: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #74: output[0][12] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+744);
  /* #75: @2 = @1[13] */
  w02 = wr01[13];
  /* #76: @4 = @3[13] */
  w04 = wr03[13];
  /* #77: @7 = @6[104:112] */
  wr07 = wr06+104;
  /* #78: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #79: output[0][13] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+806);
  /* #80: @2 = @1[14] */
  w02 = wr01[14];
  /* #81: @4 = @3[14] */
  w04 = wr03[14];
  /* #82: @7 = @6[112:120] */
  wr07 = wr06+112;
  /* #83: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #84: output[0][14] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+868);
  /* #85: @2 = @1[15] */
  w02 = wr01[15];
  /* #86: @4 = @3[15] */
  w04 = wr03[15];
  /* #87: @7 = @6[120:128] */
  wr07 = wr06+120;
  /* #88: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #89: output[0][15] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+930);
  /* #90: @2 = @1[16] */
  w02 = wr01[16];
  /* #91: @4 = @3[16] */
  w04 = wr03[16];
  /* #92: @7 = @6[128:136] */
  wr07 = wr06+128;
  /* #93: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #94: output[0][16] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+992);
  /* #95: @2 = @1[17] */
  w02 = wr01[17];
  /* #96: @4 = @3[17] */
  w04 = wr03[17];
  /* #97: @7 = @6[136:144] */
  wr07 = wr06+136;
  /* #98: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #99: output[0][17] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+1054);
  /* #100: @2 = @1[18] */
  w02 = wr01[18];
  /* #101: @4 = @3[18] */
  w04 = wr03[18];
  /* #102: @7 = @6[144:152] */
  wr07 = wr06+144;
  /* #103: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #104: output[0][18] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+1116);
  /* #105: @2 = @1[19] */
  w02 = wr01[19];
  /* #106: @4 = @3[19] */
  w04 = wr03[19];
  /* #107: @7 = @6[152:160] */
  wr07 = wr06+152;
  /* #108: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #109: output[0][19] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+1178);
  /* #110: @2 = @1[20] */
  w02 = wr01[20];
  /* #111: @4 = @3[20] */
  w04 = wr03[20];
  /* #112: @7 = @6[160:168] */
  wr07 = wr06+160;
  /* #113: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #114: output[0][20] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+1240);
  /* #115: @2 = @1[21] */
  w02 = wr01[21];
  /* #116: @4 = @3[21] */
  w04 = wr03[21];
  /* #117: @7 = @6[168:176] */
  wr07 = wr06+168;
  /* #118: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #119: output[0][21] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+1302);
  /* #120: @2 = @1[22] */
  w02 = wr01[22];
  /* #121: @4 = @3[22] */
  w04 = wr03[22];
  /* #122: @7 = @6[176:184] */
  wr07 = wr06+176;
  /* #123: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #124: output[0][22] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+1364);
  /* #125: @2 = @1[23] */
  w02 = wr01[23];
  /* #126: @4 = @3[23] */
  w04 = wr03[23];
  /* #127: @7 = @6[184:192] */
  wr07 = wr06+184;
  /* #128: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #129: output[0][23] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+1426);
  /* #130: @2 = @1[24] */
  w02 = wr01[24];
  /* #131: @4 = @3[24] */
  w04 = wr03[24];
  /* #132: @7 = @6[192:200] */
  wr07 = wr06+192;
  /* #133: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #134: output[0][24] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+1488);
  /* #135: @2 = @1[25] */
  w02 = wr01[25];
  /* #136: @4 = @3[25] */
  w04 = wr03[25];
  /* #137: @7 = @6[200:208] */
  wr07 = wr06+200;
  /* #138: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #139: output[0][25] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+1550);
  /* #140: @2 = @1[26] */
  w02 = wr01[26];
  /* #141: @4 = @3[26] */
  w04 = wr03[26];
  /* #142: @7 = @6[208:216] */
  wr07 = wr06+208;
  /* #143: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #144: output[0][26] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+1612);
  /* #145: @2 = @1[27] */
  w02 = wr01[27];
  /* #146: @4 = @3[27] */
  w04 = wr03[27];
  /* #147: @7 = @6[216:224] */
  wr07 = wr06+216;
  /* #148: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #149: output[0][27] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+1674);
  /* #150: @2 = @1[28] */
  w02 = wr01[28];
  /* #151: @4 = @3[28] */
  w04 = wr03[28];
  /* #152: @7 = @6[224:232] */
  wr07 = wr06+224;
  /* #153: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #154: output[0][28] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+1736);
  /* #155: @2 = @1[29] */
  w02 = wr01[29];
  /* #156: @4 = @3[29] */
  w04 = wr03[29];
  /* #157: @7 = @6[232:240] */
  wr07 = wr06+232;
  /* #158: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #159: output[0][29] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+1798);
  /* #160: @2 = @1[30] */
  w02 = wr01[30];
  /* #161: @4 = @3[30] */
  w04 = wr03[30];
  /* #162: @7 = @6[240:248] */
  wr07 = wr06+240;
  /* #163: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #164: output[0][30] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+1860);
  /* #165: @2 = @1[31] */
  w02 = wr01[31];
  /* #166: @4 = @3[31] */
  w04 = wr03[31];
  /* #167: @7 = @6[248:256] */
  wr07 = wr06+248;
  /* #168: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #169: output[0][31] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+1922);
  /* #170: @2 = @1[32] */
  w02 = wr01[32];
  /* #171: @4 = @3[32] */
  w04 = wr03[32];
  /* #172: @7 = @6[256:264] */
  wr07 = wr06+256;
  /* #173: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #174: output[0][32] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+1984);
  /* #175: @2 = @1[33] */
  w02 = wr01[33];
  /* #176: @4 = @3[33] */
  w04 = wr03[33];
  /* #177: @7 = @6[264:272] */
  wr07 = wr06+264;
  /* #178: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #179: output[0][33] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+2046);
  /* #180: @2 = @1[34] */
  w02 = wr01[34];
  /* #181: @4 = @3[34] */
  w04 = wr03[34];
  /* #182: @7 = @6[272:280] */
  wr07 = wr06+272;
  /* #183: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #184: output[0][34] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+2108);
  /* #185: @2 = @1[35] */
  w02 = wr01[35];
  /* #186: @4 = @3[35] */
  w04 = wr03[35];
  /* #187: @7 = @6[280:288] */
  wr07 = wr06+280;
  /* #188: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #189: output[0][35] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+2170);
  /* #190: @2 = @1[36] */
  w02 = wr01[36];
  /* #191: @4 = @3[36] */
  w04 = wr03[36];
  /* #192: @7 = @6[288:296] */
  wr07 = wr06+288;
  /* #193: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #194: output[0][36] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+2232);
  /* #195: @2 = @1[37] */
  w02 = wr01[37];
  /* #196: @4 = @3[37] */
  w04 = wr03[37];
  /* #197: @7 = @6[296:304] */
  wr07 = wr06+296;
  /* #198: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #199: output[0][37] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+2294);
  /* #200: @2 = @1[38] */
  w02 = wr01[38];
  /* #201: @4 = @3[38] */
  w04 = wr03[38];
  /* #202: @7 = @6[304:312] */
  wr07 = wr06+304;
  /* #203: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #204: output[0][38] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+2356);
  /* #205: @2 = @1[39] */
  w02 = wr01[39];
  /* #206: @4 = @3[39] */
  w04 = wr03[39];
  /* #207: @7 = @6[312:320] */
  wr07 = wr06+312;
  /* #208: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #209: output[0][39] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+2418);
  /* #210: @2 = @1[40] */
  w02 = wr01[40];
  /* #211: @4 = @3[40] */
  w04 = wr03[40];
  /* #212: @7 = @6[320:328] */
  wr07 = wr06+320;
  /* #213: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #214: output[0][40] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+2480);
  /* #215: @2 = @1[41] */
  w02 = wr01[41];
  /* #216: @4 = @3[41] */
  w04 = wr03[41];
  /* #217: @7 = @6[328:336] */
  wr07 = wr06+328;
  /* #218: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #219: output[0][41] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+2542);
  /* #220: @2 = @1[42] */
  w02 = wr01[42];
  /* #221: @4 = @3[42] */
  w04 = wr03[42];
  /* #222: @7 = @6[336:344] */
  wr07 = wr06+336;
  /* #223: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #224: output[0][42] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+2604);
  /* #225: @2 = @1[43] */
  w02 = wr01[43];
  /* #226: @4 = @3[43] */
  w04 = wr03[43];
  /* #227: @7 = @6[344:352] */
  wr07 = wr06+344;
  /* #228: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #229: output[0][43] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+2666);
  /* #230: @2 = @1[44] */
  w02 = wr01[44];
  /* #231: @4 = @3[44] */
  w04 = wr03[44];
  /* #232: @7 = @6[352:360] */
  wr07 = wr06+352;
  /* #233: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #234: output[0][44] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+2728);
  /* #235: @2 = @1[45] */
  w02 = wr01[45];
  /* #236: @4 = @3[45] */
  w04 = wr03[45];
  /* #237: @7 = @6[360:368] */
  wr07 = wr06+360;
  /* #238: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #239: output[0][45] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+2790);
  /* #240: @2 = @1[46] */
  w02 = wr01[46];
  /* #241: @4 = @3[46] */
  w04 = wr03[46];
  /* #242: @7 = @6[368:376] */
  wr07 = wr06+368;
  /* #243: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #244: output[0][46] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+2852);
  /* #245: @2 = @1[47] */
  w02 = wr01[47];
  /* #246: @4 = @3[47] */
  w04 = wr03[47];
  /* #247: @7 = @6[376:384] */
  wr07 = wr06+376;
  /* #248: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #249: output[0][47] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+2914);
  /* #250: @2 = @1[48] */
  w02 = wr01[48];
  /* #251: @4 = @3[48] */
  w04 = wr03[48];
  /* #252: @7 = @6[384:392] */
  wr07 = wr06+384;
  /* #253: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #254: output[0][48] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+2976);
  /* #255: @2 = @1[49] */
  w02 = wr01[49];
  /* #256: @4 = @3[49] */
  w04 = wr03[49];
  /* #257: @7 = @6[392:400] */
  wr07 = wr06+392;
  /* #258: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #259: output[0][49] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+3038);
  /* #260: @2 = @1[50] */
  w02 = wr01[50];
  /* #261: @4 = @3[50] */
  w04 = wr03[50];
  /* #262: @7 = @6[400:408] */
  wr07 = wr06+400;
  /* #263: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #264: output[0][50] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+3100);
  /* #265: @2 = @1[51] */
  w02 = wr01[51];
  /* #266: @4 = @3[51] */
  w04 = wr03[51];
  /* #267: @7 = @6[408:416] */
  wr07 = wr06+408;
  /* #268: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #269: output[0][51] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+3162);
  /* #270: @2 = @1[52] */
  w02 = wr01[52];
  /* #271: @4 = @3[52] */
  w04 = wr03[52];
  /* #272: @7 = @6[416:424] */
  wr07 = wr06+416;
  /* #273: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #274: output[0][52] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+3224);
  /* #275: @2 = @1[53] */
  w02 = wr01[53];
  /* #276: @4 = @3[53] */
  w04 = wr03[53];
  /* #277: @7 = @6[424:432] */
  wr07 = wr06+424;
  /* #278: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #279: output[0][53] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+3286);
  /* #280: @2 = @1[54] */
  w02 = wr01[54];
  /* #281: @4 = @3[54] */
  w04 = wr03[54];
  /* #282: @7 = @6[432:440] */
  wr07 = wr06+432;
  /* #283: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #284: output[0][54] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+3348);
  /* #285: @2 = @1[55] */
  w02 = wr01[55];
  /* #286: @4 = @3[55] */
  w04 = wr03[55];
  /* #287: @7 = @6[440:448] */
  wr07 = wr06+440;
  /* #288: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #289: output[0][55] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+3410);
  /* #290: @2 = @1[56] */
  w02 = wr01[56];
  /* #291: @4 = @3[56] */
  w04 = wr03[56];
  /* #292: @7 = @6[448:456] */
  wr07 = wr06+448;
  /* #293: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #294: output[0][56] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+3472);
  /* #295: @2 = @1[57] */
  w02 = wr01[57];
  /* #296: @4 = @3[57] */
  w04 = wr03[57];
  /* #297: @7 = @6[456:464] */
  wr07 = wr06+456;
  /* #298: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #299: output[0][57] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+3534);
  /* #300: @2 = @1[58] */
  w02 = wr01[58];
  /* #301: @4 = @3[58] */
  w04 = wr03[58];
  /* #302: @7 = @6[464:472] */
  wr07 = wr06+464;
  /* #303: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #304: output[0][58] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+3596);
  /* #305: @2 = @1[59] */
  w02 = wr01[59];
  /* #306: @4 = @3[59] */
  w04 = wr03[59];
  /* #307: @7 = @6[472:480] */
  wr07 = wr06+472;
  /* #308: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #309: output[0][59] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+3658);
  /* #310: @2 = @1[60] */
  w02 = wr01[60];
  /* #311: @4 = @3[60] */
  w04 = wr03[60];
  /* #312: @7 = @6[480:488] */
  wr07 = wr06+480;
  /* #313: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #314: output[0][60] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+3720);
  /* #315: @2 = @1[61] */
  w02 = wr01[61];
  /* #316: @4 = @3[61] */
  w04 = wr03[61];
  /* #317: @7 = @6[488:496] */
  wr07 = wr06+488;
  /* #318: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #319: output[0][61] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+3782);
  /* #320: @2 = @1[62] */
  w02 = wr01[62];
  /* #321: @4 = @3[62] */
  w04 = wr03[62];
  /* #322: @7 = @6[496:504] */
  wr07 = wr06+496;
  /* #323: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #324: output[0][62] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+3844);
  /* #325: @2 = @1[63] */
  w02 = wr01[63];
  /* #326: @4 = @3[63] */
  w04 = wr03[63];
  /* #327: @7 = @6[504:512] */
  wr07 = wr06+504;
  /* #328: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #329: output[0][63] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+3906);
  /* #330: @2 = @1[64] */
  w02 = wr01[64];
  /* #331: @4 = @3[64] */
  w04 = wr03[64];
  /* #332: @7 = @6[512:520] */
  wr07 = wr06+512;
  /* #333: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #334: output[0][64] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+3968);
  /* #335: @2 = @1[65] */
  w02 = wr01[65];
  /* #336: @4 = @3[65] */
  w04 = wr03[65];
  /* #337: @7 = @6[520:528] */
  wr07 = wr06+520;
  /* #338: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #339: output[0][65] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+4030);
  /* #340: @2 = @1[66] */
  w02 = wr01[66];
  /* #341: @4 = @3[66] */
  w04 = wr03[66];
  /* #342: @7 = @6[528:536] */
  wr07 = wr06+528;
  /* #343: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #344: output[0][66] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+4092);
  /* #345: @2 = @1[67] */
  w02 = wr01[67];
  /* #346: @4 = @3[67] */
  w04 = wr03[67];
  /* #347: @7 = @6[536:544] */
  wr07 = wr06+536;
  /* #348: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #349: output[0][67] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+4154);
  /* #350: @2 = @1[68] */
  w02 = wr01[68];
  /* #351: @4 = @3[68] */
  w04 = wr03[68];
  /* #352: @7 = @6[544:552] */
  wr07 = wr06+544;
  /* #353: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #354: output[0][68] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+4216);
  /* #355: @2 = @1[69] */
  w02 = wr01[69];
  /* #356: @4 = @3[69] */
  w04 = wr03[69];
  /* #357: @7 = @6[552:560] */
  wr07 = wr06+552;
  /* #358: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #359: output[0][69] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+4278);
  /* #360: @2 = @1[70] */
  w02 = wr01[70];
  /* #361: @4 = @3[70] */
  w04 = wr03[70];
  /* #362: @7 = @6[560:568] */
  wr07 = wr06+560;
  /* #363: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #364: output[0][70] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+4340);
  /* #365: @2 = @1[71] */
  w02 = wr01[71];
  /* #366: @4 = @3[71] */
  w04 = wr03[71];
  /* #367: @7 = @6[568:576] */
  wr07 = wr06+568;
  /* #368: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #369: output[0][71] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+4402);
  /* #370: @2 = @1[72] */
  w02 = wr01[72];
  /* #371: @4 = @3[72] */
  w04 = wr03[72];
  /* #372: @7 = @6[576:584] */
  wr07 = wr06+576;
  /* #373: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #374: output[0][72] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+4464);
  /* #375: @2 = @1[73] */
  w02 = wr01[73];
  /* #376: @4 = @3[73] */
  w04 = wr03[73];
  /* #377: @7 = @6[584:592] */
  wr07 = wr06+584;
  /* #378: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #379: output[0][73] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+4526);
  /* #380: @2 = @1[74] */
  w02 = wr01[74];
  /* #381: @4 = @3[74] */
  w04 = wr03[74];
  /* #382: @7 = @6[592:600] */
  wr07 = wr06+592;
  /* #383: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #384: output[0][74] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+4588);
  /* #385: @2 = @1[75] */
  w02 = wr01[75];
  /* #386: @4 = @3[75] */
  w04 = wr03[75];
  /* #387: @7 = @6[600:608] */
  wr07 = wr06+600;
  /* #388: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #389: output[0][75] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+4650);
  /* #390: @2 = @1[76] */
  w02 = wr01[76];
  /* #391: @4 = @3[76] */
  w04 = wr03[76];
  /* #392: @7 = @6[608:616] */
  wr07 = wr06+608;
  /* #393: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #394: output[0][76] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+4712);
  /* #395: @2 = @1[77] */
  w02 = wr01[77];
  /* #396: @4 = @3[77] */
  w04 = wr03[77];
  /* #397: @7 = @6[616:624] */
  wr07 = wr06+616;
  /* #398: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #399: output[0][77] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+4774);
  /* #400: @2 = @1[78] */
  w02 = wr01[78];
  /* #401: @4 = @3[78] */
  w04 = wr03[78];
  /* #402: @7 = @6[624:632] */
  wr07 = wr06+624;
  /* #403: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #404: output[0][78] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+4836);
  /* #405: @2 = @1[79] */
  w02 = wr01[79];
  /* #406: @4 = @3[79] */
  w04 = wr03[79];
  /* #407: @7 = @6[632:640] */
  wr07 = wr06+632;
  /* #408: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #409: output[0][79] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+4898);
  /* #410: @2 = @1[80] */
  w02 = wr01[80];
  /* #411: @4 = @3[80] */
  w04 = wr03[80];
  /* #412: @7 = @6[640:648] */
  wr07 = wr06+640;
  /* #413: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #414: output[0][80] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+4960);
  /* #415: @2 = @1[81] */
  w02 = wr01[81];
  /* #416: @4 = @3[81] */
  w04 = wr03[81];
  /* #417: @7 = @6[648:656] */
  wr07 = wr06+648;
  /* #418: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #419: output[0][81] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+5022);
  /* #420: @2 = @1[82] */
  w02 = wr01[82];
  /* #421: @4 = @3[82] */
  w04 = wr03[82];
  /* #422: @7 = @6[656:664] */
  wr07 = wr06+656;
  /* #423: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #424: output[0][82] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+5084);
  /* #425: @2 = @1[83] */
  w02 = wr01[83];
  /* #426: @4 = @3[83] */
  w04 = wr03[83];
  /* #427: @7 = @6[664:672] */
  wr07 = wr06+664;
  /* #428: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #429: output[0][83] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+5146);
  /* #430: @2 = @1[84] */
  w02 = wr01[84];
  /* #431: @4 = @3[84] */
  w04 = wr03[84];
  /* #432: @7 = @6[672:680] */
  wr07 = wr06+672;
  /* #433: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #434: output[0][84] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+5208);
  /* #435: @2 = @1[85] */
  w02 = wr01[85];
  /* #436: @4 = @3[85] */
  w04 = wr03[85];
  /* #437: @7 = @6[680:688] */
  wr07 = wr06+680;
  /* #438: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #439: output[0][85] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+5270);
  /* #440: @2 = @1[86] */
  w02 = wr01[86];
  /* #441: @4 = @3[86] */
  w04 = wr03[86];
  /* #442: @7 = @6[688:696] */
  wr07 = wr06+688;
  /* #443: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #444: output[0][86] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+5332);
  /* #445: @2 = @1[87] */
  w02 = wr01[87];
  /* #446: @4 = @3[87] */
  w04 = wr03[87];
  /* #447: @7 = @6[696:704] */
  wr07 = wr06+696;
  /* #448: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #449: output[0][87] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+5394);
  /* #450: @2 = @1[88] */
  w02 = wr01[88];
  /* #451: @4 = @3[88] */
  w04 = wr03[88];
  /* #452: @7 = @6[704:712] */
  wr07 = wr06+704;
  /* #453: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #454: output[0][88] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+5456);
  /* #455: @2 = @1[89] */
  w02 = wr01[89];
  /* #456: @4 = @3[89] */
  w04 = wr03[89];
  /* #457: @7 = @6[712:720] */
  wr07 = wr06+712;
  /* #458: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #459: output[0][89] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+5518);
  /* #460: @2 = @1[90] */
  w02 = wr01[90];
  /* #461: @4 = @3[90] */
  w04 = wr03[90];
  /* #462: @7 = @6[720:728] */
  wr07 = wr06+720;
  /* #463: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #464: output[0][90] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+5580);
  /* #465: @2 = @1[91] */
  w02 = wr01[91];
  /* #466: @4 = @3[91] */
  w04 = wr03[91];
  /* #467: @7 = @6[728:736] */
  wr07 = wr06+728;
  /* #468: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #469: output[0][91] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+5642);
  /* #470: @2 = @1[92] */
  w02 = wr01[92];
  /* #471: @4 = @3[92] */
  w04 = wr03[92];
  /* #472: @7 = @6[736:744] */
  wr07 = wr06+736;
  /* #473: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #474: output[0][92] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+5704);
  /* #475: @2 = @1[93] */
  w02 = wr01[93];
  /* #476: @4 = @3[93] */
  w04 = wr03[93];
  /* #477: @7 = @6[744:752] */
  wr07 = wr06+744;
  /* #478: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #479: output[0][93] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+5766);
  /* #480: @2 = @1[94] */
  w02 = wr01[94];
  /* #481: @4 = @3[94] */
  w04 = wr03[94];
  /* #482: @7 = @6[752:760] */
  wr07 = wr06+752;
  /* #483: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #484: output[0][94] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+5828);
  /* #485: @2 = @1[95] */
  w02 = wr01[95];
  /* #486: @4 = @3[95] */
  w04 = wr03[95];
  /* #487: @7 = @6[760:768] */
  wr07 = wr06+760;
  /* #488: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #489: output[0][95] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+5890);
  /* #490: @2 = @1[96] */
  w02 = wr01[96];
  /* #491: @4 = @3[96] */
  w04 = wr03[96];
  /* #492: @7 = @6[768:776] */
  wr07 = wr06+768;
  /* #493: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #494: output[0][96] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+5952);
  /* #495: @2 = @1[97] */
  w02 = wr01[97];
  /* #496: @4 = @3[97] */
  w04 = wr03[97];
  /* #497: @7 = @6[776:784] */
  wr07 = wr06+776;
  /* #498: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #499: output[0][97] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+6014);
  /* #500: @2 = @1[98] */
  w02 = wr01[98];
  /* #501: @4 = @3[98] */
  w04 = wr03[98];
  /* #502: @7 = @6[784:792] */
  wr07 = wr06+784;
  /* #503: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #504: output[0][98] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+6076);
  /* #505: @2 = @1[99] */
  w02 = wr01[99];
  /* #506: @4 = @3[99] */
  w04 = wr03[99];
  /* #507: @7 = @6[792:800] */
  wr07 = wr06+792;
  /* #508: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #509: output[0][99] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+6138);
  /* #510: @2 = @1[100] */
  w02 = wr01[100];
  /* #511: @4 = @3[100] */
  w04 = wr03[100];
  /* #512: @7 = @6[800:808] */
  wr07 = wr06+800;
  /* #513: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #514: output[0][100] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+6200);
  /* #515: @2 = @1[101] */
  w02 = wr01[101];
  /* #516: @4 = @3[101] */
  w04 = wr03[101];
  /* #517: @7 = @6[808:816] */
  wr07 = wr06+808;
  /* #518: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #519: output[0][101] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+6262);
  /* #520: @2 = @1[102] */
  w02 = wr01[102];
  /* #521: @4 = @3[102] */
  w04 = wr03[102];
  /* #522: @7 = @6[816:824] */
  wr07 = wr06+816;
  /* #523: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #524: output[0][102] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+6324);
  /* #525: @2 = @1[103] */
  w02 = wr01[103];
  /* #526: @4 = @3[103] */
  w04 = wr03[103];
  /* #527: @7 = @6[824:832] */
  wr07 = wr06+824;
  /* #528: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #529: output[0][103] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+6386);
  /* #530: @2 = @1[104] */
  w02 = wr01[104];
  /* #531: @4 = @3[104] */
  w04 = wr03[104];
  /* #532: @7 = @6[832:840] */
  wr07 = wr06+832;
  /* #533: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #534: output[0][104] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+6448);
  /* #535: @2 = @1[105] */
  w02 = wr01[105];
  /* #536: @4 = @3[105] */
  w04 = wr03[105];
  /* #537: @7 = @6[840:848] */
  wr07 = wr06+840;
  /* #538: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #539: output[0][105] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+6510);
  /* #540: @2 = @1[106] */
  w02 = wr01[106];
  /* #541: @4 = @3[106] */
  w04 = wr03[106];
  /* #542: @7 = @6[848:856] */
  wr07 = wr06+848;
  /* #543: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #544: output[0][106] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+6572);
  /* #545: @2 = @1[107] */
  w02 = wr01[107];
  /* #546: @4 = @3[107] */
  w04 = wr03[107];
  /* #547: @7 = @6[856:864] */
  wr07 = wr06+856;
  /* #548: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #549: output[0][107] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+6634);
  /* #550: @2 = @1[108] */
  w02 = wr01[108];
  /* #551: @4 = @3[108] */
  w04 = wr03[108];
  /* #552: @7 = @6[864:872] */
  wr07 = wr06+864;
  /* #553: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #554: output[0][108] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+6696);
  /* #555: @2 = @1[109] */
  w02 = wr01[109];
  /* #556: @4 = @3[109] */
  w04 = wr03[109];
  /* #557: @7 = @6[872:880] */
  wr07 = wr06+872;
  /* #558: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #559: output[0][109] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+6758);
  /* #560: @2 = @1[110] */
  w02 = wr01[110];
  /* #561: @4 = @3[110] */
  w04 = wr03[110];
  /* #562: @7 = @6[880:888] */
  wr07 = wr06+880;
  /* #563: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #564: output[0][110] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+6820);
  /* #565: @2 = @1[111] */
  w02 = wr01[111];
  /* #566: @4 = @3[111] */
  w04 = wr03[111];
  /* #567: @7 = @6[888:896] */
  wr07 = wr06+888;
  /* #568: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #569: output[0][111] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+6882);
  /* #570: @2 = @1[112] */
  w02 = wr01[112];
  /* #571: @4 = @3[112] */
  w04 = wr03[112];
  /* #572: @7 = @6[896:904] */
  wr07 = wr06+896;
  /* #573: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #574: output[0][112] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+6944);
  /* #575: @2 = @1[113] */
  w02 = wr01[113];
  /* #576: @4 = @3[113] */
  w04 = wr03[113];
  /* #577: @7 = @6[904:912] */
  wr07 = wr06+904;
  /* #578: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #579: output[0][113] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7006);
  /* #580: @2 = @1[114] */
  w02 = wr01[114];
  /* #581: @4 = @3[114] */
  w04 = wr03[114];
  /* #582: @7 = @6[912:920] */
  wr07 = wr06+912;
  /* #583: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #584: output[0][114] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+7068);
  /* #585: @2 = @1[115] */
  w02 = wr01[115];
  /* #586: @4 = @3[115] */
  w04 = wr03[115];
  /* #587: @7 = @6[920:928] */
  wr07 = wr06+920;
  /* #588: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #589: output[0][115] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7130);
  /* #590: @2 = @1[116] */
  w02 = wr01[116];
  /* #591: @4 = @3[116] */
  w04 = wr03[116];
  /* #592: @7 = @6[928:936] */
  wr07 = wr06+928;
  /* #593: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #594: output[0][116] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+7192);
  /* #595: @2 = @1[117] */
  w02 = wr01[117];
  /* #596: @4 = @3[117] */
  w04 = wr03[117];
  /* #597: @7 = @6[936:944] */
  wr07 = wr06+936;
  /* #598: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #599: output[0][117] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7254);
  /* #600: @2 = @1[118] */
  w02 = wr01[118];
  /* #601: @4 = @3[118] */
  w04 = wr03[118];
  /* #602: @7 = @6[944:952] */
  wr07 = wr06+944;
  /* #603: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #604: output[0][118] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+7316);
  /* #605: @2 = @1[119] */
  w02 = wr01[119];
  /* #606: @4 = @3[119] */
  w04 = wr03[119];
  /* #607: @7 = @6[952:960] */
  wr07 = wr06+952;
  /* #608: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #609: output[0][119] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7378);
  /* #610: @2 = @1[120] */
  w02 = wr01[120];
  /* #611: @4 = @3[120] */
  w04 = wr03[120];
  /* #612: @7 = @6[960:968] */
  wr07 = wr06+960;
  /* #613: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #614: output[0][120] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+7440);
  /* #615: @2 = @1[121] */
  w02 = wr01[121];
  /* #616: @4 = @3[121] */
  w04 = wr03[121];
  /* #617: @7 = @6[968:976] */
  wr07 = wr06+968;
  /* #618: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #619: output[0][121] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7502);
  /* #620: @2 = @1[122] */
  w02 = wr01[122];
  /* #621: @4 = @3[122] */
  w04 = wr03[122];
  /* #622: @7 = @6[976:984] */
  wr07 = wr06+976;
  /* #623: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #624: output[0][122] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+7564);
  /* #625: @2 = @1[123] */
  w02 = wr01[123];
  /* #626: @4 = @3[123] */
  w04 = wr03[123];
  /* #627: @7 = @6[984:992] */
  wr07 = wr06+984;
  /* #628: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #629: output[0][123] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7626);
  /* #630: @2 = @1[124] */
  w02 = wr01[124];
  /* #631: @4 = @3[124] */
  w04 = wr03[124];
  /* #632: @7 = @6[992:1000] */
  wr07 = wr06+992;
  /* #633: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #634: output[0][124] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+7688);
  /* #635: @2 = @1[125] */
  w02 = wr01[125];
  /* #636: @4 = @3[125] */
  w04 = wr03[125];
  /* #637: @7 = @6[1000:1008] */
  wr07 = wr06+1000;
  /* #638: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #639: output[0][125] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7750);
  /* #640: @2 = @1[126] */
  w02 = wr01[126];
  /* #641: @4 = @3[126] */
  w04 = wr03[126];
  /* #642: @7 = @6[1008:1016] */
  wr07 = wr06+1008;
  /* #643: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #644: output[0][126] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+7812);
  /* #645: @2 = @1[127] */
  w02 = wr01[127];
  /* #646: @4 = @3[127] */
  w04 = wr03[127];
  /* #647: @7 = @6[1016:1024] */
  wr07 = wr06+1016;
  /* #648: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #649: output[0][127] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7874);
  /* #650: @2 = @1[128] */
  w02 = wr01[128];
  /* #651: @4 = @3[128] */
  w04 = wr03[128];
  /* #652: @7 = @6[1024:1032] */
  wr07 = wr06+1024;
  /* #653: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #654: output[0][128] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+7936);
  /* #655: @2 = @1[129] */
  w02 = wr01[129];
  /* #656: @4 = @3[129] */
  w04 = wr03[129];
  /* #657: @7 = @6[1032:1040] */
  wr07 = wr06+1032;
  /* #658: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #659: output[0][129] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+7998);
  /* #660: @2 = @1[130] */
  w02 = wr01[130];
  /* #661: @4 = @3[130] */
  w04 = wr03[130];
  /* #662: @7 = @6[1040:1048] */
  wr07 = wr06+1040;
  /* #663: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #664: output[0][130] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+8060);
  /* #665: @2 = @1[131] */
  w02 = wr01[131];
  /* #666: @4 = @3[131] */
  w04 = wr03[131];
  /* #667: @7 = @6[1048:1056] */
  wr07 = wr06+1048;
  /* #668: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #669: output[0][131] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+8122);
  /* #670: @2 = @1[132] */
  w02 = wr01[132];
  /* #671: @4 = @3[132] */
  w04 = wr03[132];
  /* #672: @7 = @6[1056:1064] */
  wr07 = wr06+1056;
  /* #673: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #674: output[0][132] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+8184);
  /* #675: @2 = @1[133] */
  w02 = wr01[133];
  /* #676: @4 = @3[133] */
  w04 = wr03[133];
  /* #677: @7 = @6[1064:1072] */
  wr07 = wr06+1064;
  /* #678: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #679: output[0][133] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+8246);
  /* #680: @2 = @1[134] */
  w02 = wr01[134];
  /* #681: @4 = @3[134] */
  w04 = wr03[134];
  /* #682: @7 = @6[1072:1080] */
  wr07 = wr06+1072;
  /* #683: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #684: output[0][134] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+8308);
  /* #685: @2 = @1[135] */
  w02 = wr01[135];
  /* #686: @4 = @3[135] */
  w04 = wr03[135];
  /* #687: @7 = @6[1080:1088] */
  wr07 = wr06+1080;
  /* #688: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #689: output[0][135] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+8370);
  /* #690: @2 = @1[136] */
  w02 = wr01[136];
  /* #691: @4 = @3[136] */
  w04 = wr03[136];
  /* #692: @7 = @6[1088:1096] */
  wr07 = wr06+1088;
  /* #693: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #694: output[0][136] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+8432);
  /* #695: @2 = @1[137] */
  w02 = wr01[137];
  /* #696: @4 = @3[137] */
  w04 = wr03[137];
  /* #697: @7 = @6[1096:1104] */
  wr07 = wr06+1096;
  /* #698: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #699: output[0][137] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+8494);
  /* #700: @2 = @1[138] */
  w02 = wr01[138];
  /* #701: @4 = @3[138] */
  w04 = wr03[138];
  /* #702: @7 = @6[1104:1112] */
  wr07 = wr06+1104;
  /* #703: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #704: output[0][138] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+8556);
  /* #705: @2 = @1[139] */
  w02 = wr01[139];
  /* #706: @4 = @3[139] */
  w04 = wr03[139];
  /* #707: @7 = @6[1112:1120] */
  wr07 = wr06+1112;
  /* #708: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #709: output[0][139] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+8618);
  /* #710: @2 = @1[140] */
  w02 = wr01[140];
  /* #711: @4 = @3[140] */
  w04 = wr03[140];
  /* #712: @7 = @6[1120:1128] */
  wr07 = wr06+1120;
  /* #713: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #714: output[0][140] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+8680);
  /* #715: @2 = @1[141] */
  w02 = wr01[141];
  /* #716: @4 = @3[141] */
  w04 = wr03[141];
  /* #717: @7 = @6[1128:1136] */
  wr07 = wr06+1128;
  /* #718: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #719: output[0][141] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+8742);
  /* #720: @2 = @1[142] */
  w02 = wr01[142];
  /* #721: @4 = @3[142] */
  w04 = wr03[142];
  /* #722: @7 = @6[1136:1144] */
  wr07 = wr06+1136;
  /* #723: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #724: output[0][142] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+8804);
  /* #725: @2 = @1[143] */
  w02 = wr01[143];
  /* #726: @4 = @3[143] */
  w04 = wr03[143];
  /* #727: @7 = @6[1144:1152] */
  wr07 = wr06+1144;
  /* #728: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #729: output[0][143] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+8866);
  /* #730: @2 = @1[144] */
  w02 = wr01[144];
  /* #731: @4 = @3[144] */
  w04 = wr03[144];
  /* #732: @7 = @6[1152:1160] */
  wr07 = wr06+1152;
  /* #733: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #734: output[0][144] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+8928);
  /* #735: @2 = @1[145] */
  w02 = wr01[145];
  /* #736: @4 = @3[145] */
  w04 = wr03[145];
  /* #737: @7 = @6[1160:1168] */
  wr07 = wr06+1160;
  /* #738: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #739: output[0][145] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+8990);
  /* #740: @2 = @1[146] */
  w02 = wr01[146];
  /* #741: @4 = @3[146] */
  w04 = wr03[146];
  /* #742: @7 = @6[1168:1176] */
  wr07 = wr06+1168;
  /* #743: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #744: output[0][146] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+9052);
  /* #745: @2 = @1[147] */
  w02 = wr01[147];
  /* #746: @4 = @3[147] */
  w04 = wr03[147];
  /* #747: @7 = @6[1176:1184] */
  wr07 = wr06+1176;
  /* #748: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #749: output[0][147] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+9114);
  /* #750: @2 = @1[148] */
  w02 = wr01[148];
  /* #751: @4 = @3[148] */
  w04 = wr03[148];
  /* #752: @7 = @6[1184:1192] */
  wr07 = wr06+1184;
  /* #753: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #754: output[0][148] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+9176);
  /* #755: @2 = @1[149] */
  w02 = wr01[149];
  /* #756: @4 = @3[149] */
  w04 = wr03[149];
  /* #757: @7 = @6[1192:1200] */
  wr07 = wr06+1192;
  /* #758: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #759: output[0][149] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+9238);
  /* #760: @2 = @1[150] */
  w02 = wr01[150];
  /* #761: @4 = @3[150] */
  w04 = wr03[150];
  /* #762: @7 = @6[1200:1208] */
  wr07 = wr06+1200;
  /* #763: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #764: output[0][150] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+9300);
  /* #765: @2 = @1[151] */
  w02 = wr01[151];
  /* #766: @4 = @3[151] */
  w04 = wr03[151];
  /* #767: @7 = @6[1208:1216] */
  wr07 = wr06+1208;
  /* #768: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #769: output[0][151] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+9362);
  /* #770: @2 = @1[152] */
  w02 = wr01[152];
  /* #771: @4 = @3[152] */
  w04 = wr03[152];
  /* #772: @7 = @6[1216:1224] */
  wr07 = wr06+1216;
  /* #773: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #774: output[0][152] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+9424);
  /* #775: @2 = @1[153] */
  w02 = wr01[153];
  /* #776: @4 = @3[153] */
  w04 = wr03[153];
  /* #777: @7 = @6[1224:1232] */
  wr07 = wr06+1224;
  /* #778: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #779: output[0][153] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+9486);
  /* #780: @2 = @1[154] */
  w02 = wr01[154];
  /* #781: @4 = @3[154] */
  w04 = wr03[154];
  /* #782: @7 = @6[1232:1240] */
  wr07 = wr06+1232;
  /* #783: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #784: output[0][154] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+9548);
  /* #785: @2 = @1[155] */
  w02 = wr01[155];
  /* #786: @4 = @3[155] */
  w04 = wr03[155];
  /* #787: @7 = @6[1240:1248] */
  wr07 = wr06+1240;
  /* #788: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #789: output[0][155] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+9610);
  /* #790: @2 = @1[156] */
  w02 = wr01[156];
  /* #791: @4 = @3[156] */
  w04 = wr03[156];
  /* #792: @7 = @6[1248:1256] */
  wr07 = wr06+1248;
  /* #793: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #794: output[0][156] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+9672);
  /* #795: @2 = @1[157] */
  w02 = wr01[157];
  /* #796: @4 = @3[157] */
  w04 = wr03[157];
  /* #797: @7 = @6[1256:1264] */
  wr07 = wr06+1256;
  /* #798: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #799: output[0][157] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+9734);
  /* #800: @2 = @1[158] */
  w02 = wr01[158];
  /* #801: @4 = @3[158] */
  w04 = wr03[158];
  /* #802: @7 = @6[1264:1272] */
  wr07 = wr06+1264;
  /* #803: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #804: output[0][158] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+9796);
  /* #805: @2 = @1[159] */
  w02 = wr01[159];
  /* #806: @4 = @3[159] */
  w04 = wr03[159];
  /* #807: @7 = @6[1272:1280] */
  wr07 = wr06+1272;
  /* #808: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #809: output[0][159] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+9858);
  /* #810: @2 = @1[160] */
  w02 = wr01[160];
  /* #811: @4 = @3[160] */
  w04 = wr03[160];
  /* #812: @7 = @6[1280:1288] */
  wr07 = wr06+1280;
  /* #813: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #814: output[0][160] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+9920);
  /* #815: @2 = @1[161] */
  w02 = wr01[161];
  /* #816: @4 = @3[161] */
  w04 = wr03[161];
  /* #817: @7 = @6[1288:1296] */
  wr07 = wr06+1288;
  /* #818: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #819: output[0][161] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+9982);
  /* #820: @2 = @1[162] */
  w02 = wr01[162];
  /* #821: @4 = @3[162] */
  w04 = wr03[162];
  /* #822: @7 = @6[1296:1304] */
  wr07 = wr06+1296;
  /* #823: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #824: output[0][162] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+10044);
  /* #825: @2 = @1[163] */
  w02 = wr01[163];
  /* #826: @4 = @3[163] */
  w04 = wr03[163];
  /* #827: @7 = @6[1304:1312] */
  wr07 = wr06+1304;
  /* #828: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #829: output[0][163] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+10106);
  /* #830: @2 = @1[164] */
  w02 = wr01[164];
  /* #831: @4 = @3[164] */
  w04 = wr03[164];
  /* #832: @7 = @6[1312:1320] */
  wr07 = wr06+1312;
  /* #833: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #834: output[0][164] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+10168);
  /* #835: @2 = @1[165] */
  w02 = wr01[165];
  /* #836: @4 = @3[165] */
  w04 = wr03[165];
  /* #837: @7 = @6[1320:1328] */
  wr07 = wr06+1320;
  /* #838: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #839: output[0][165] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+10230);
  /* #840: @2 = @1[166] */
  w02 = wr01[166];
  /* #841: @4 = @3[166] */
  w04 = wr03[166];
  /* #842: @7 = @6[1328:1336] */
  wr07 = wr06+1328;
  /* #843: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #844: output[0][166] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+10292);
  /* #845: @2 = @1[167] */
  w02 = wr01[167];
  /* #846: @4 = @3[167] */
  w04 = wr03[167];
  /* #847: @7 = @6[1336:1344] */
  wr07 = wr06+1336;
  /* #848: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #849: output[0][167] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+10354);
  /* #850: @2 = @1[168] */
  w02 = wr01[168];
  /* #851: @4 = @3[168] */
  w04 = wr03[168];
  /* #852: @7 = @6[1344:1352] */
  wr07 = wr06+1344;
  /* #853: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #854: output[0][168] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+10416);
  /* #855: @2 = @1[169] */
  w02 = wr01[169];
  /* #856: @4 = @3[169] */
  w04 = wr03[169];
  /* #857: @7 = @6[1352:1360] */
  wr07 = wr06+1352;
  /* #858: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #859: output[0][169] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+10478);
  /* #860: @2 = @1[170] */
  w02 = wr01[170];
  /* #861: @4 = @3[170] */
  w04 = wr03[170];
  /* #862: @7 = @6[1360:1368] */
  wr07 = wr06+1360;
  /* #863: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #864: output[0][170] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+10540);
  /* #865: @2 = @1[171] */
  w02 = wr01[171];
  /* #866: @4 = @3[171] */
  w04 = wr03[171];
  /* #867: @7 = @6[1368:1376] */
  wr07 = wr06+1368;
  /* #868: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #869: output[0][171] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+10602);
  /* #870: @2 = @1[172] */
  w02 = wr01[172];
  /* #871: @4 = @3[172] */
  w04 = wr03[172];
  /* #872: @7 = @6[1376:1384] */
  wr07 = wr06+1376;
  /* #873: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #874: output[0][172] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+10664);
  /* #875: @2 = @1[173] */
  w02 = wr01[173];
  /* #876: @4 = @3[173] */
  w04 = wr03[173];
  /* #877: @7 = @6[1384:1392] */
  wr07 = wr06+1384;
  /* #878: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #879: output[0][173] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+10726);
  /* #880: @2 = @1[174] */
  w02 = wr01[174];
  /* #881: @4 = @3[174] */
  w04 = wr03[174];
  /* #882: @7 = @6[1392:1400] */
  wr07 = wr06+1392;
  /* #883: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #884: output[0][174] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+10788);
  /* #885: @2 = @1[175] */
  w02 = wr01[175];
  /* #886: @4 = @3[175] */
  w04 = wr03[175];
  /* #887: @7 = @6[1400:1408] */
  wr07 = wr06+1400;
  /* #888: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #889: output[0][175] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+10850);
  /* #890: @2 = @1[176] */
  w02 = wr01[176];
  /* #891: @4 = @3[176] */
  w04 = wr03[176];
  /* #892: @7 = @6[1408:1416] */
  wr07 = wr06+1408;
  /* #893: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #894: output[0][176] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+10912);
  /* #895: @2 = @1[177] */
  w02 = wr01[177];
  /* #896: @4 = @3[177] */
  w04 = wr03[177];
  /* #897: @7 = @6[1416:1424] */
  wr07 = wr06+1416;
  /* #898: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #899: output[0][177] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+10974);
  /* #900: @2 = @1[178] */
  w02 = wr01[178];
  /* #901: @4 = @3[178] */
  w04 = wr03[178];
  /* #902: @7 = @6[1424:1432] */
  wr07 = wr06+1424;
  /* #903: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #904: output[0][178] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+11036);
  /* #905: @2 = @1[179] */
  w02 = wr01[179];
  /* #906: @4 = @3[179] */
  w04 = wr03[179];
  /* #907: @7 = @6[1432:1440] */
  wr07 = wr06+1432;
  /* #908: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #909: output[0][179] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+11098);
  /* #910: @2 = @1[180] */
  w02 = wr01[180];
  /* #911: @4 = @3[180] */
  w04 = wr03[180];
  /* #912: @7 = @6[1440:1448] */
  wr07 = wr06+1440;
  /* #913: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #914: output[0][180] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+11160);
  /* #915: @2 = @1[181] */
  w02 = wr01[181];
  /* #916: @4 = @3[181] */
  w04 = wr03[181];
  /* #917: @7 = @6[1448:1456] */
  wr07 = wr06+1448;
  /* #918: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #919: output[0][181] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+11222);
  /* #920: @2 = @1[182] */
  w02 = wr01[182];
  /* #921: @4 = @3[182] */
  w04 = wr03[182];
  /* #922: @7 = @6[1456:1464] */
  wr07 = wr06+1456;
  /* #923: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #924: output[0][182] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+11284);
  /* #925: @2 = @1[183] */
  w02 = wr01[183];
  /* #926: @4 = @3[183] */
  w04 = wr03[183];
  /* #927: @7 = @6[1464:1472] */
  wr07 = wr06+1464;
  /* #928: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #929: output[0][183] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+11346);
  /* #930: @2 = @1[184] */
  w02 = wr01[184];
  /* #931: @4 = @3[184] */
  w04 = wr03[184];
  /* #932: @7 = @6[1472:1480] */
  wr07 = wr06+1472;
  /* #933: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #934: output[0][184] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+11408);
  /* #935: @2 = @1[185] */
  w02 = wr01[185];
  /* #936: @4 = @3[185] */
  w04 = wr03[185];
  /* #937: @7 = @6[1480:1488] */
  wr07 = wr06+1480;
  /* #938: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #939: output[0][185] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+11470);
  /* #940: @2 = @1[186] */
  w02 = wr01[186];
  /* #941: @4 = @3[186] */
  w04 = wr03[186];
  /* #942: @7 = @6[1488:1496] */
  wr07 = wr06+1488;
  /* #943: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #944: output[0][186] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+11532);
  /* #945: @2 = @1[187] */
  w02 = wr01[187];
  /* #946: @4 = @3[187] */
  w04 = wr03[187];
  /* #947: @7 = @6[1496:1504] */
  wr07 = wr06+1496;
  /* #948: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #949: output[0][187] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+11594);
  /* #950: @2 = @1[188] */
  w02 = wr01[188];
  /* #951: @4 = @3[188] */
  w04 = wr03[188];
  /* #952: @7 = @6[1504:1512] */
  wr07 = wr06+1504;
  /* #953: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #954: output[0][188] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+11656);
  /* #955: @2 = @1[189] */
  w02 = wr01[189];
  /* #956: @4 = @3[189] */
  w04 = wr03[189];
  /* #957: @7 = @6[1512:1520] */
  wr07 = wr06+1512;
  /* #958: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #959: output[0][189] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+11718);
  /* #960: @2 = @1[190] */
  w02 = wr01[190];
  /* #961: @4 = @3[190] */
  w04 = wr03[190];
  /* #962: @7 = @6[1520:1528] */
  wr07 = wr06+1520;
  /* #963: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #964: output[0][190] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+11780);
  /* #965: @2 = @1[191] */
  w02 = wr01[191];
  /* #966: @4 = @3[191] */
  w04 = wr03[191];
  /* #967: @7 = @6[1528:1536] */
  wr07 = wr06+1528;
  /* #968: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #969: output[0][191] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+11842);
  /* #970: @2 = @1[192] */
  w02 = wr01[192];
  /* #971: @4 = @3[192] */
  w04 = wr03[192];
  /* #972: @7 = @6[1536:1544] */
  wr07 = wr06+1536;
  /* #973: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #974: output[0][192] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+11904);
  /* #975: @2 = @1[193] */
  w02 = wr01[193];
  /* #976: @4 = @3[193] */
  w04 = wr03[193];
  /* #977: @7 = @6[1544:1552] */
  wr07 = wr06+1544;
  /* #978: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #979: output[0][193] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+11966);
  /* #980: @2 = @1[194] */
  w02 = wr01[194];
  /* #981: @4 = @3[194] */
  w04 = wr03[194];
  /* #982: @7 = @6[1552:1560] */
  wr07 = wr06+1552;
  /* #983: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #984: output[0][194] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+12028);
  /* #985: @2 = @1[195] */
  w02 = wr01[195];
  /* #986: @4 = @3[195] */
  w04 = wr03[195];
  /* #987: @7 = @6[1560:1568] */
  wr07 = wr06+1560;
  /* #988: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #989: output[0][195] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+12090);
  /* #990: @2 = @1[196] */
  w02 = wr01[196];
  /* #991: @4 = @3[196] */
  w04 = wr03[196];
  /* #992: @7 = @6[1568:1576] */
  wr07 = wr06+1568;
  /* #993: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #994: output[0][196] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+12152);
  /* #995: @2 = @1[197] */
  w02 = wr01[197];
  /* #996: @4 = @3[197] */
  w04 = wr03[197];
  /* #997: @7 = @6[1576:1584] */
  wr07 = wr06+1576;
  /* #998: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #999: output[0][197] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+12214);
  /* #1000: @2 = @1[198] */
  w02 = wr01[198];
  /* #1001: @4 = @3[198] */
  w04 = wr03[198];
  /* #1002: @7 = @6[1584:1592] */
  wr07 = wr06+1584;
  /* #1003: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1004: output[0][198] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+12276);
  /* #1005: @2 = @1[199] */
  w02 = wr01[199];
  /* #1006: @4 = @3[199] */
  w04 = wr03[199];
  /* #1007: @7 = @6[1592:1600] */
  wr07 = wr06+1592;
  /* #1008: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1009: output[0][199] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+12338);
  /* #1010: @2 = @1[200] */
  w02 = wr01[200];
  /* #1011: @4 = @3[200] */
  w04 = wr03[200];
  /* #1012: @7 = @6[1600:1608] */
  wr07 = wr06+1600;
  /* #1013: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1014: output[0][200] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+12400);
  /* #1015: @2 = @1[201] */
  w02 = wr01[201];
  /* #1016: @4 = @3[201] */
  w04 = wr03[201];
  /* #1017: @7 = @6[1608:1616] */
  wr07 = wr06+1608;
  /* #1018: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1019: output[0][201] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+12462);
  /* #1020: @2 = @1[202] */
  w02 = wr01[202];
  /* #1021: @4 = @3[202] */
  w04 = wr03[202];
  /* #1022: @7 = @6[1616:1624] */
  wr07 = wr06+1616;
  /* #1023: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1024: output[0][202] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+12524);
  /* #1025: @2 = @1[203] */
  w02 = wr01[203];
  /* #1026: @4 = @3[203] */
  w04 = wr03[203];
  /* #1027: @7 = @6[1624:1632] */
  wr07 = wr06+1624;
  /* #1028: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1029: output[0][203] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+12586);
  /* #1030: @2 = @1[204] */
  w02 = wr01[204];
  /* #1031: @4 = @3[204] */
  w04 = wr03[204];
  /* #1032: @7 = @6[1632:1640] */
  wr07 = wr06+1632;
  /* #1033: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1034: output[0][204] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+12648);
  /* #1035: @2 = @1[205] */
  w02 = wr01[205];
  /* #1036: @4 = @3[205] */
  w04 = wr03[205];
  /* #1037: @7 = @6[1640:1648] */
  wr07 = wr06+1640;
  /* #1038: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1039: output[0][205] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+12710);
  /* #1040: @2 = @1[206] */
  w02 = wr01[206];
  /* #1041: @4 = @3[206] */
  w04 = wr03[206];
  /* #1042: @7 = @6[1648:1656] */
  wr07 = wr06+1648;
  /* #1043: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1044: output[0][206] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+12772);
  /* #1045: @2 = @1[207] */
  w02 = wr01[207];
  /* #1046: @4 = @3[207] */
  w04 = wr03[207];
  /* #1047: @7 = @6[1656:1664] */
  wr07 = wr06+1656;
  /* #1048: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1049: output[0][207] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+12834);
  /* #1050: @2 = @1[208] */
  w02 = wr01[208];
  /* #1051: @4 = @3[208] */
  w04 = wr03[208];
  /* #1052: @7 = @6[1664:1672] */
  wr07 = wr06+1664;
  /* #1053: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1054: output[0][208] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+12896);
  /* #1055: @2 = @1[209] */
  w02 = wr01[209];
  /* #1056: @4 = @3[209] */
  w04 = wr03[209];
  /* #1057: @7 = @6[1672:1680] */
  wr07 = wr06+1672;
  /* #1058: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1059: output[0][209] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+12958);
  /* #1060: @2 = @1[210] */
  w02 = wr01[210];
  /* #1061: @4 = @3[210] */
  w04 = wr03[210];
  /* #1062: @7 = @6[1680:1688] */
  wr07 = wr06+1680;
  /* #1063: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1064: output[0][210] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+13020);
  /* #1065: @2 = @1[211] */
  w02 = wr01[211];
  /* #1066: @4 = @3[211] */
  w04 = wr03[211];
  /* #1067: @7 = @6[1688:1696] */
  wr07 = wr06+1688;
  /* #1068: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1069: output[0][211] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+13082);
  /* #1070: @2 = @1[212] */
  w02 = wr01[212];
  /* #1071: @4 = @3[212] */
  w04 = wr03[212];
  /* #1072: @7 = @6[1696:1704] */
  wr07 = wr06+1696;
  /* #1073: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1074: output[0][212] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+13144);
  /* #1075: @2 = @1[213] */
  w02 = wr01[213];
  /* #1076: @4 = @3[213] */
  w04 = wr03[213];
  /* #1077: @7 = @6[1704:1712] */
  wr07 = wr06+1704;
  /* #1078: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1079: output[0][213] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+13206);
  /* #1080: @2 = @1[214] */
  w02 = wr01[214];
  /* #1081: @4 = @3[214] */
  w04 = wr03[214];
  /* #1082: @7 = @6[1712:1720] */
  wr07 = wr06+1712;
  /* #1083: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1084: output[0][214] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+13268);
  /* #1085: @2 = @1[215] */
  w02 = wr01[215];
  /* #1086: @4 = @3[215] */
  w04 = wr03[215];
  /* #1087: @7 = @6[1720:1728] */
  wr07 = wr06+1720;
  /* #1088: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1089: output[0][215] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+13330);
  /* #1090: @2 = @1[216] */
  w02 = wr01[216];
  /* #1091: @4 = @3[216] */
  w04 = wr03[216];
  /* #1092: @7 = @6[1728:1736] */
  wr07 = wr06+1728;
  /* #1093: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1094: output[0][216] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+13392);
  /* #1095: @2 = @1[217] */
  w02 = wr01[217];
  /* #1096: @4 = @3[217] */
  w04 = wr03[217];
  /* #1097: @7 = @6[1736:1744] */
  wr07 = wr06+1736;
  /* #1098: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1099: output[0][217] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+13454);
  /* #1100: @2 = @1[218] */
  w02 = wr01[218];
  /* #1101: @4 = @3[218] */
  w04 = wr03[218];
  /* #1102: @7 = @6[1744:1752] */
  wr07 = wr06+1744;
  /* #1103: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1104: output[0][218] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+13516);
  /* #1105: @2 = @1[219] */
  w02 = wr01[219];
  /* #1106: @4 = @3[219] */
  w04 = wr03[219];
  /* #1107: @7 = @6[1752:1760] */
  wr07 = wr06+1752;
  /* #1108: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1109: output[0][219] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+13578);
  /* #1110: @2 = @1[220] */
  w02 = wr01[220];
  /* #1111: @4 = @3[220] */
  w04 = wr03[220];
  /* #1112: @7 = @6[1760:1768] */
  wr07 = wr06+1760;
  /* #1113: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1114: output[0][220] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+13640);
  /* #1115: @2 = @1[221] */
  w02 = wr01[221];
  /* #1116: @4 = @3[221] */
  w04 = wr03[221];
  /* #1117: @7 = @6[1768:1776] */
  wr07 = wr06+1768;
  /* #1118: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1119: output[0][221] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+13702);
  /* #1120: @2 = @1[222] */
  w02 = wr01[222];
  /* #1121: @4 = @3[222] */
  w04 = wr03[222];
  /* #1122: @7 = @6[1776:1784] */
  wr07 = wr06+1776;
  /* #1123: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1124: output[0][222] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+13764);
  /* #1125: @2 = @1[223] */
  w02 = wr01[223];
  /* #1126: @4 = @3[223] */
  w04 = wr03[223];
  /* #1127: @7 = @6[1784:1792] */
  wr07 = wr06+1784;
  /* #1128: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1129: output[0][223] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+13826);
  /* #1130: @2 = @1[224] */
  w02 = wr01[224];
  /* #1131: @4 = @3[224] */
  w04 = wr03[224];
  /* #1132: @7 = @6[1792:1800] */
  wr07 = wr06+1792;
  /* #1133: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1134: output[0][224] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+13888);
  /* #1135: @2 = @1[225] */
  w02 = wr01[225];
  /* #1136: @4 = @3[225] */
  w04 = wr03[225];
  /* #1137: @7 = @6[1800:1808] */
  wr07 = wr06+1800;
  /* #1138: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1139: output[0][225] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+13950);
  /* #1140: @2 = @1[226] */
  w02 = wr01[226];
  /* #1141: @4 = @3[226] */
  w04 = wr03[226];
  /* #1142: @7 = @6[1808:1816] */
  wr07 = wr06+1808;
  /* #1143: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1144: output[0][226] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+14012);
  /* #1145: @2 = @1[227] */
  w02 = wr01[227];
  /* #1146: @4 = @3[227] */
  w04 = wr03[227];
  /* #1147: @7 = @6[1816:1824] */
  wr07 = wr06+1816;
  /* #1148: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1149: output[0][227] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+14074);
  /* #1150: @2 = @1[228] */
  w02 = wr01[228];
  /* #1151: @4 = @3[228] */
  w04 = wr03[228];
  /* #1152: @7 = @6[1824:1832] */
  wr07 = wr06+1824;
  /* #1153: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1154: output[0][228] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+14136);
  /* #1155: @2 = @1[229] */
  w02 = wr01[229];
  /* #1156: @4 = @3[229] */
  w04 = wr03[229];
  /* #1157: @7 = @6[1832:1840] */
  wr07 = wr06+1832;
  /* #1158: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1159: output[0][229] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+14198);
  /* #1160: @2 = @1[230] */
  w02 = wr01[230];
  /* #1161: @4 = @3[230] */
  w04 = wr03[230];
  /* #1162: @7 = @6[1840:1848] */
  wr07 = wr06+1840;
  /* #1163: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1164: output[0][230] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+14260);
  /* #1165: @2 = @1[231] */
  w02 = wr01[231];
  /* #1166: @4 = @3[231] */
  w04 = wr03[231];
  /* #1167: @7 = @6[1848:1856] */
  wr07 = wr06+1848;
  /* #1168: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1169: output[0][231] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+14322);
  /* #1170: @2 = @1[232] */
  w02 = wr01[232];
  /* #1171: @4 = @3[232] */
  w04 = wr03[232];
  /* #1172: @7 = @6[1856:1864] */
  wr07 = wr06+1856;
  /* #1173: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1174: output[0][232] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+14384);
  /* #1175: @2 = @1[233] */
  w02 = wr01[233];
  /* #1176: @4 = @3[233] */
  w04 = wr03[233];
  /* #1177: @7 = @6[1864:1872] */
  wr07 = wr06+1864;
  /* #1178: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1179: output[0][233] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+14446);
  /* #1180: @2 = @1[234] */
  w02 = wr01[234];
  /* #1181: @4 = @3[234] */
  w04 = wr03[234];
  /* #1182: @7 = @6[1872:1880] */
  wr07 = wr06+1872;
  /* #1183: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1184: output[0][234] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+14508);
  /* #1185: @2 = @1[235] */
  w02 = wr01[235];
  /* #1186: @4 = @3[235] */
  w04 = wr03[235];
  /* #1187: @7 = @6[1880:1888] */
  wr07 = wr06+1880;
  /* #1188: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1189: output[0][235] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+14570);
  /* #1190: @2 = @1[236] */
  w02 = wr01[236];
  /* #1191: @4 = @3[236] */
  w04 = wr03[236];
  /* #1192: @7 = @6[1888:1896] */
  wr07 = wr06+1888;
  /* #1193: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1194: output[0][236] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+14632);
  /* #1195: @2 = @1[237] */
  w02 = wr01[237];
  /* #1196: @4 = @3[237] */
  w04 = wr03[237];
  /* #1197: @7 = @6[1896:1904] */
  wr07 = wr06+1896;
  /* #1198: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1199: output[0][237] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+14694);
  /* #1200: @2 = @1[238] */
  w02 = wr01[238];
  /* #1201: @4 = @3[238] */
  w04 = wr03[238];
  /* #1202: @7 = @6[1904:1912] */
  wr07 = wr06+1904;
  /* #1203: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1204: output[0][238] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+14756);
  /* #1205: @2 = @1[239] */
  w02 = wr01[239];
  /* #1206: @4 = @3[239] */
  w04 = wr03[239];
  /* #1207: @7 = @6[1912:1920] */
  wr07 = wr06+1912;
  /* #1208: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1209: output[0][239] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+14818);
  /* #1210: @2 = @1[240] */
  w02 = wr01[240];
  /* #1211: @4 = @3[240] */
  w04 = wr03[240];
  /* #1212: @7 = @6[1920:1928] */
  wr07 = wr06+1920;
  /* #1213: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1214: output[0][240] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+14880);
  /* #1215: @2 = @1[241] */
  w02 = wr01[241];
  /* #1216: @4 = @3[241] */
  w04 = wr03[241];
  /* #1217: @7 = @6[1928:1936] */
  wr07 = wr06+1928;
  /* #1218: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1219: output[0][241] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+14942);
  /* #1220: @2 = @1[242] */
  w02 = wr01[242];
  /* #1221: @4 = @3[242] */
  w04 = wr03[242];
  /* #1222: @7 = @6[1936:1944] */
  wr07 = wr06+1936;
  /* #1223: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1224: output[0][242] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+15004);
  /* #1225: @2 = @1[243] */
  w02 = wr01[243];
  /* #1226: @4 = @3[243] */
  w04 = wr03[243];
  /* #1227: @7 = @6[1944:1952] */
  wr07 = wr06+1944;
  /* #1228: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1229: output[0][243] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+15066);
  /* #1230: @2 = @1[244] */
  w02 = wr01[244];
  /* #1231: @4 = @3[244] */
  w04 = wr03[244];
  /* #1232: @7 = @6[1952:1960] */
  wr07 = wr06+1952;
  /* #1233: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1234: output[0][244] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+15128);
  /* #1235: @2 = @1[245] */
  w02 = wr01[245];
  /* #1236: @4 = @3[245] */
  w04 = wr03[245];
  /* #1237: @7 = @6[1960:1968] */
  wr07 = wr06+1960;
  /* #1238: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1239: output[0][245] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+15190);
  /* #1240: @2 = @1[246] */
  w02 = wr01[246];
  /* #1241: @4 = @3[246] */
  w04 = wr03[246];
  /* #1242: @7 = @6[1968:1976] */
  wr07 = wr06+1968;
  /* #1243: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1244: output[0][246] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+15252);
  /* #1245: @2 = @1[247] */
  w02 = wr01[247];
  /* #1246: @4 = @3[247] */
  w04 = wr03[247];
  /* #1247: @7 = @6[1976:1984] */
  wr07 = wr06+1976;
  /* #1248: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1249: output[0][247] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+15314);
  /* #1250: @2 = @1[248] */
  w02 = wr01[248];
  /* #1251: @4 = @3[248] */
  w04 = wr03[248];
  /* #1252: @7 = @6[1984:1992] */
  wr07 = wr06+1984;
  /* #1253: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1254: output[0][248] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+15376);
  /* #1255: @2 = @1[249] */
  w02 = wr01[249];
  /* #1256: @4 = @3[249] */
  w04 = wr03[249];
  /* #1257: @7 = @6[1992:2000] */
  wr07 = wr06+1992;
  /* #1258: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1259: output[0][249] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+15438);
  /* #1260: @2 = @1[250] */
  w02 = wr01[250];
  /* #1261: @4 = @3[250] */
  w04 = wr03[250];
  /* #1262: @7 = @6[2000:2008] */
  wr07 = wr06+2000;
  /* #1263: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1264: output[0][250] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+15500);
  /* #1265: @2 = @1[251] */
  w02 = wr01[251];
  /* #1266: @4 = @3[251] */
  w04 = wr03[251];
  /* #1267: @7 = @6[2008:2016] */
  wr07 = wr06+2008;
  /* #1268: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1269: output[0][251] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+15562);
  /* #1270: @2 = @1[252] */
  w02 = wr01[252];
  /* #1271: @4 = @3[252] */
  w04 = wr03[252];
  /* #1272: @7 = @6[2016:2024] */
  wr07 = wr06+2016;
  /* #1273: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1274: output[0][252] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+15624);
  /* #1275: @2 = @1[253] */
  w02 = wr01[253];
  /* #1276: @4 = @3[253] */
  w04 = wr03[253];
  /* #1277: @7 = @6[2024:2032] */
  wr07 = wr06+2024;
  /* #1278: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1279: output[0][253] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+15686);
  /* #1280: @2 = @1[254] */
  w02 = wr01[254];
  /* #1281: @4 = @3[254] */
  w04 = wr03[254];
  /* #1282: @7 = @6[2032:2040] */
  wr07 = wr06+2032;
  /* #1283: @13 = agdi_fixed_thrust_fins_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w00;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1284: output[0][254] = @13 */
  if (res[0]) casadi_copy(w13, 62, res[0]+15748);
  /* #1285: @2 = @1[255] */
  w02 = wr01[255];
  /* #1286: @4 = @3[255] */
  w04 = wr03[255];
  /* #1287: @7 = @6[2040:2048] */
  wr07 = wr06+2040;
  /* #1288: @0 = agdi_fixed_thrust_fins_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
  arg1[0]=w13;
  arg1[1]=(&w02);
  arg1[2]=(&w04);
  arg1[3]=(&w05);
  arg1[4]=wr07;
  arg1[5]=wr08;
  arg1[6]=wr09;
  arg1[7]=w10;
  arg1[8]=wr11;
  arg1[9]=wr12;
  res1[0]=w00;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #1289: output[0][255] = @0 */
  if (res[0]) casadi_copy(w00, 62, res[0]+15810);
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_chunk(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_chunk_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_chunk_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_chunk_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_fixed_thrust_fins_chunk_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_chunk_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int agdi_fixed_thrust_fins_chunk_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_fixed_thrust_fins_chunk_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_chunk_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "t";
    case 2: return "sample";
    case 3: return "dt";
    case 4: return "ref";
    case 5: return "gains";
    case 6: return "loop";
    case 7: return "env";
    case 8: return "p_plant";
    case 9: return "p_ctrl";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_fixed_thrust_fins_chunk_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_steps";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_chunk_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s14;
    case 2: return casadi_s14;
    case 3: return casadi_s7;
    case 4: return casadi_s15;
    case 5: return casadi_s11;
    case 6: return casadi_s12;
    case 7: return casadi_s13;
    case 8: return casadi_s4;
    case 9: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_fixed_thrust_fins_chunk_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_chunk_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 31;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 680;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_fixed_thrust_fins_chunk_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 31*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 680*sizeof(casadi_real);
  return 0;
}


