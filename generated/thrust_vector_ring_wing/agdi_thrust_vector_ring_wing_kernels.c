/*
 * GENERATED FILE - DO NOT EDIT.
 * Kernels of model structure 'thrust_vector_ring_wing',
 * derived in derive/*.py (SymPy) and exported through CasADi SX with common
 * subexpression elimination. Regenerate with `agdi generate` (or `make generate`);
 * check with `agdi generate --check`.
 * derivation sources sha256: db14a9811e5a90226ffe5ef84697ae0410745fd66a86442a6a49f06984ab6daa
 * agdi_thrust_vector_ring_wing_mass_inverse: 576 instructions
 * agdi_thrust_vector_ring_wing_plant: 619 instructions
 * agdi_thrust_vector_ring_wing_inner: 4099 instructions
 * agdi_thrust_vector_ring_wing_outer: 1355 instructions
 * agdi_thrust_vector_ring_wing_sample_agdi: 1437 instructions
 * agdi_thrust_vector_ring_wing_sample_agdi_printed: 2615 instructions
 * agdi_thrust_vector_ring_wing_sample_pid: 229 instructions
 * agdi_thrust_vector_ring_wing_sample_open_loop: 130 instructions
 * agdi_thrust_vector_ring_wing_advance: 2547 instructions
 * agdi_thrust_vector_ring_wing_step: 17 instructions
 * agdi_thrust_vector_ring_wing_chunk: 1290 instructions
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) agdi_thrust_vector_ring_wing_kernels_ ## ID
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
CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_kernels_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_kernels_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_kernels_casadi_real_size(void) { return (int) sizeof(casadi_real); }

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

/* agdi_thrust_vector_ring_wing_mass_inverse:(p_plant[41])->(Minv[36]) */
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

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_mass_inverse(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_mass_inverse_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_mass_inverse_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_mass_inverse_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_mass_inverse_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_mass_inverse_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_mass_inverse_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_mass_inverse_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_mass_inverse_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p_plant";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_mass_inverse_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Minv";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_mass_inverse_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_mass_inverse_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_mass_inverse_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_mass_inverse_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_plant:(x[12],delta[2],p[77],flow[6])->(x_dot[12]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72;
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
  a20=arg[2]? arg[2][12] : 0;
  a06=(a20*a07);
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
  a06=(a06-a31);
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
  a06=(a06-a33);
  a33=arg[2]? arg[2][19] : 0;
  a44=(a33*a16);
  a45=arg[2]? arg[2][15] : 0;
  a46=(a11-a36);
  a46=(a46-a37);
  a46=(a46-a39);
  a47=(a45*a46);
  a44=(a44+a47);
  a47=(a16*a44);
  a06=(a06+a47);
  a47=arg[2]? arg[2][1] : 0;
  a48=(a20/a47);
  a41=(a41-a35);
  a41=(a41+a43);
  a43=(a48*a41);
  a06=(a06+a43);
  a43=arg[2]? arg[2][38] : 0;
  a35=arg[1]? arg[1][1] : 0;
  a49=cos(a35);
  a49=(a43*a49);
  a50=arg[1]? arg[1][0] : 0;
  a51=cos(a50);
  a49=(a49*a51);
  a06=(a06+a49);
  a49=arg[2]? arg[2][21] : 0;
  a29=(a29*a07);
  a52=(a15+a29);
  a53=(a24*a17);
  a53=(a53*a01);
  a52=(a52-a53);
  a27=(a27*a02);
  a27=(a27*a17);
  a52=(a52-a27);
  a49=(a49*a52);
  a02=casadi_fabs(a52);
  a49=(a49*a02);
  a06=(a06+a49);
  a49=arg[2]? arg[2][2] : 0;
  a02=(a49*a19);
  a01=(a02*a00);
  a06=(a06+a01);
  a54=arg[2]? arg[2][6] : 0;
  a55=(a49*a54);
  a56=casadi_sq(a16);
  a57=(a55*a56);
  a06=(a06+a57);
  a57=casadi_sq(a19);
  a55=(a55*a57);
  a06=(a06+a55);
  a55=(a47*a49);
  a58=(a55*a07);
  a06=(a06-a58);
  a58=(a49*a16);
  a59=(a58*a11);
  a06=(a06-a59);
  a60=(a49*a12);
  a61=(a60*a16);
  a62=arg[2]? arg[2][7] : 0;
  a63=(a61*a62);
  a06=(a06-a63);
  a63=(a60*a19);
  a64=arg[2]? arg[2][8] : 0;
  a65=(a63*a64);
  a06=(a06-a65);
  a18=(a18*a06);
  a65=arg[2]? arg[2][42] : 0;
  a13=(a40*a13);
  a08=(a42*a08);
  a13=(a13+a08);
  a08=(a34*a17);
  a08=(a08*a04);
  a66=(a13+a08);
  a67=(a48*a66);
  a68=(a12*a44);
  a38=(a12*a38);
  a13=(a13+a38);
  a53=(a53-a29);
  a53=(a53+a27);
  a27=(a19*a53);
  a13=(a13-a27);
  a13=(a13+a08);
  a23=(a23*a13);
  a68=(a68+a23);
  a67=(a67-a68);
  a68=(a43*a51);
  a23=sin(a35);
  a68=(a68*a23);
  a67=(a67+a68);
  a68=(a31*a19);
  a68=(a68*a52);
  a67=(a67+a68);
  a68=arg[2]? arg[2][24] : 0;
  a68=(a68*a19);
  a08=casadi_fabs(a19);
  a68=(a68*a08);
  a67=(a67+a68);
  a68=arg[2]? arg[2][31] : 0;
  a68=(a68*a52);
  a68=(a68*a26);
  a67=(a67+a68);
  a68=arg[2]? arg[2][22] : 0;
  a68=(a68*a26);
  a27=(a25-a00);
  a27=(a27+a28);
  a27=(a27+a30);
  a27=casadi_fabs(a27);
  a68=(a68*a27);
  a67=(a67+a68);
  a68=(a60*a11);
  a67=(a67+a68);
  a29=(a49*a62);
  a38=casadi_sq(a12);
  a69=(a29*a38);
  a67=(a67+a69);
  a29=(a29*a57);
  a67=(a67+a29);
  a29=(a20*a17);
  a29=(a29*a04);
  a67=(a67-a29);
  a02=(a02*a15);
  a67=(a67-a02);
  a29=(a55*a17);
  a29=(a29*a04);
  a67=(a67+a29);
  a61=(a61*a54);
  a67=(a67-a61);
  a61=(a58*a19);
  a29=(a61*a64);
  a67=(a67-a29);
  a29=-5.0000000000000000e-01;
  a57=arg[2]? arg[2][37] : 0;
  a29=(a29*a57);
  a69=arg[2]? arg[2][36] : 0;
  a29=(a29*a69);
  a70=arg[2]? arg[2][0] : 0;
  a29=(a29*a70);
  a71=arg[2]? arg[2][35] : 0;
  a72=(a19*a71);
  a72=(a00+a72);
  a72=(a72-a25);
  a72=(a72-a28);
  a72=(a72-a30);
  a72=(a52*a72);
  a30=casadi_sq(a52);
  a35=(a35*a30);
  a72=(a72-a35);
  a35=(a29*a72);
  a67=(a67+a35);
  a65=(a65*a67);
  a18=(a18+a65);
  a65=arg[2]? arg[2][43] : 0;
  a35=sin(a50);
  a28=(a43*a35);
  a40=(a40*a10);
  a42=(a42*a14);
  a40=(a40+a42);
  a53=(a16*a53);
  a53=(a40+a53);
  a32=(a12*a32);
  a53=(a53-a32);
  a34=(a34*a03);
  a34=(a34*a17);
  a53=(a53+a34);
  a45=(a45*a53);
  a28=(a28-a45);
  a45=(a12*a22);
  a28=(a28+a45);
  a40=(a40+a34);
  a48=(a48*a40);
  a28=(a28+a48);
  a48=arg[2]? arg[2][25] : 0;
  a48=(a48*a16);
  a34=casadi_fabs(a16);
  a48=(a48*a34);
  a28=(a28+a48);
  a48=arg[2]? arg[2][32] : 0;
  a48=(a48*a52);
  a48=(a48*a46);
  a28=(a28+a48);
  a48=arg[2]? arg[2][23] : 0;
  a48=(a48*a46);
  a45=(a37-a11);
  a05=(a05-a09);
  a24=(a24*a05);
  a45=(a45-a24);
  a45=(a45+a39);
  a45=casadi_fabs(a45);
  a48=(a48*a45);
  a28=(a28+a48);
  a58=(a58*a15);
  a28=(a28+a58);
  a49=(a49*a64);
  a38=(a49*a38);
  a28=(a28+a38);
  a49=(a49*a56);
  a28=(a28+a49);
  a49=(a20*a03);
  a49=(a49*a17);
  a28=(a28-a49);
  a49=(a31*a16);
  a49=(a49*a52);
  a28=(a28-a49);
  a60=(a60*a00);
  a28=(a28-a60);
  a00=(a55*a03);
  a00=(a00*a17);
  a28=(a28+a00);
  a63=(a63*a54);
  a28=(a28-a63);
  a61=(a61*a62);
  a28=(a28-a61);
  a61=(a16*a71);
  a11=(a11-a61);
  a11=(a11-a36);
  a11=(a11-a37);
  a11=(a11-a39);
  a11=(a52*a11);
  a50=(a50*a30);
  a11=(a11-a50);
  a50=(a29*a11);
  a28=(a28+a50);
  a65=(a65*a28);
  a18=(a18+a65);
  a65=arg[2]? arg[2][44] : 0;
  a50=arg[2]? arg[2][40] : 0;
  a30=arg[2]? arg[2][17] : 0;
  a30=(a30*a16);
  a39=(a33*a46);
  a30=(a30+a39);
  a39=(a19*a30);
  a50=(a50-a39);
  a39=(a22*a46);
  a50=(a50-a39);
  a39=arg[2]? arg[2][18] : 0;
  a39=(a39*a19);
  a37=(a21*a26);
  a39=(a39+a37);
  a37=(a16*a39);
  a50=(a50+a37);
  a37=(a44*a26);
  a50=(a50+a37);
  a37=arg[2]? arg[2][4] : 0;
  a36=(a37*a16);
  a36=(a36*a19);
  a50=(a50+a36);
  a36=arg[2]? arg[2][30] : 0;
  a36=(a36*a12);
  a61=casadi_fabs(a12);
  a36=(a36*a61);
  a50=(a50+a36);
  a36=arg[2]? arg[2][5] : 0;
  a61=(a36*a16);
  a61=(a61*a19);
  a50=(a50-a61);
  a61=arg[2]? arg[2][10] : 0;
  a61=(a20*a61);
  a63=(a61/a47);
  a00=(a63*a40);
  a50=(a50+a00);
  a00=arg[2]? arg[2][11] : 0;
  a00=(a20*a00);
  a49=(a00*a17);
  a49=(a49*a04);
  a50=(a50+a49);
  a49=(a58*a62);
  a50=(a50+a49);
  a49=(a02*a64);
  a50=(a50+a49);
  a49=(a61*a03);
  a49=(a49*a17);
  a50=(a50-a49);
  a49=(a00/a47);
  a56=(a49*a66);
  a50=(a50-a56);
  a56=(a60*a62);
  a50=(a50-a56);
  a56=(a68*a64);
  a50=(a50-a56);
  a56=(a55*a62);
  a38=(a56*a03);
  a38=(a38*a17);
  a50=(a50+a38);
  a38=(a55*a64);
  a15=(a38*a17);
  a15=(a15*a04);
  a50=(a50-a15);
  a65=(a65*a50);
  a18=(a18+a65);
  a65=arg[2]? arg[2][45] : 0;
  a00=(a00*a07);
  a39=(a12*a39);
  a44=(a44*a52);
  a39=(a39+a44);
  a33=(a33*a53);
  a39=(a39+a33);
  a00=(a00-a39);
  a36=(a36*a12);
  a36=(a36*a19);
  a00=(a00+a36);
  a36=arg[2]? arg[2][16] : 0;
  a36=(a36*a12);
  a39=(a36*a19);
  a00=(a00+a39);
  a39=arg[2]? arg[2][28] : 0;
  a39=(a39*a16);
  a39=(a39*a34);
  a00=(a00+a39);
  a39=arg[2]? arg[2][33] : 0;
  a39=(a39*a52);
  a39=(a39*a46);
  a00=(a00+a39);
  a39=arg[2]? arg[2][26] : 0;
  a39=(a39*a46);
  a39=(a39*a45);
  a00=(a00+a39);
  a31=(a31*a52);
  a46=(a31*a46);
  a00=(a00+a46);
  a46=arg[2]? arg[2][3] : 0;
  a46=(a46*a12);
  a39=(a46*a19);
  a00=(a00-a39);
  a39=arg[2]? arg[2][39] : 0;
  a43=(a43*a39);
  a35=(a43*a35);
  a00=(a00-a35);
  a35=arg[2]? arg[2][9] : 0;
  a20=(a20*a35);
  a35=(a20*a03);
  a35=(a35*a17);
  a00=(a00+a35);
  a49=(a49*a41);
  a00=(a00+a49);
  a60=(a60*a54);
  a00=(a00+a60);
  a60=(a01*a64);
  a00=(a00+a60);
  a47=(a20/a47);
  a40=(a47*a40);
  a00=(a00-a40);
  a38=(a38*a07);
  a00=(a00-a38);
  a58=(a58*a54);
  a00=(a00-a58);
  a64=(a59*a64);
  a00=(a00-a64);
  a64=5.0000000000000000e-01;
  a64=(a64*a57);
  a64=(a64*a69);
  a64=(a64*a70);
  a64=(a64*a71);
  a64=(a64*a11);
  a00=(a00+a64);
  a55=(a55*a54);
  a03=(a55*a03);
  a03=(a03*a17);
  a00=(a00-a03);
  a65=(a65*a00);
  a18=(a18+a65);
  a65=arg[2]? arg[2][46] : 0;
  a30=(a12*a30);
  a21=(a21*a13);
  a30=(a30-a21);
  a22=(a22*a52);
  a30=(a30+a22);
  a46=(a46*a16);
  a30=(a30+a46);
  a46=arg[2]? arg[2][29] : 0;
  a46=(a46*a19);
  a46=(a46*a08);
  a30=(a30+a46);
  a46=arg[2]? arg[2][34] : 0;
  a46=(a46*a52);
  a46=(a46*a26);
  a30=(a30+a46);
  a46=arg[2]? arg[2][27] : 0;
  a46=(a46*a26);
  a46=(a46*a27);
  a30=(a30+a46);
  a61=(a61*a07);
  a30=(a30-a61);
  a37=(a37*a12);
  a37=(a37*a16);
  a30=(a30-a37);
  a36=(a36*a16);
  a30=(a30-a36);
  a31=(a31*a26);
  a30=(a30-a31);
  a47=(a47*a66);
  a30=(a30+a47);
  a43=(a43*a51);
  a43=(a43*a23);
  a30=(a30+a43);
  a56=(a56*a07);
  a30=(a30+a56);
  a68=(a68*a54);
  a30=(a30+a68);
  a59=(a59*a62);
  a30=(a30+a59);
  a20=(a20*a17);
  a20=(a20*a04);
  a30=(a30-a20);
  a63=(a63*a41);
  a30=(a30-a63);
  a02=(a02*a54);
  a30=(a30-a02);
  a01=(a01*a62);
  a30=(a30-a01);
  a55=(a55*a17);
  a55=(a55*a04);
  a30=(a30+a55);
  a29=(a29*a71);
  a29=(a29*a72);
  a30=(a30+a29);
  a65=(a65*a30);
  a18=(a18+a65);
  if (res[0]!=0) res[0][6]=a18;
  a18=arg[2]? arg[2][47] : 0;
  a18=(a18*a06);
  a65=arg[2]? arg[2][48] : 0;
  a65=(a65*a67);
  a18=(a18+a65);
  a65=arg[2]? arg[2][49] : 0;
  a65=(a65*a28);
  a18=(a18+a65);
  a65=arg[2]? arg[2][50] : 0;
  a65=(a65*a50);
  a18=(a18+a65);
  a65=arg[2]? arg[2][51] : 0;
  a65=(a65*a00);
  a18=(a18+a65);
  a65=arg[2]? arg[2][52] : 0;
  a65=(a65*a30);
  a18=(a18+a65);
  if (res[0]!=0) res[0][7]=a18;
  a18=arg[2]? arg[2][53] : 0;
  a18=(a18*a06);
  a65=arg[2]? arg[2][54] : 0;
  a65=(a65*a67);
  a18=(a18+a65);
  a65=arg[2]? arg[2][55] : 0;
  a65=(a65*a28);
  a18=(a18+a65);
  a65=arg[2]? arg[2][56] : 0;
  a65=(a65*a50);
  a18=(a18+a65);
  a65=arg[2]? arg[2][57] : 0;
  a65=(a65*a00);
  a18=(a18+a65);
  a65=arg[2]? arg[2][58] : 0;
  a65=(a65*a30);
  a18=(a18+a65);
  if (res[0]!=0) res[0][8]=a18;
  a18=arg[2]? arg[2][59] : 0;
  a18=(a18*a06);
  a65=arg[2]? arg[2][60] : 0;
  a65=(a65*a67);
  a18=(a18+a65);
  a65=arg[2]? arg[2][61] : 0;
  a65=(a65*a28);
  a18=(a18+a65);
  a65=arg[2]? arg[2][62] : 0;
  a65=(a65*a50);
  a18=(a18+a65);
  a65=arg[2]? arg[2][63] : 0;
  a65=(a65*a00);
  a18=(a18+a65);
  a65=arg[2]? arg[2][64] : 0;
  a65=(a65*a30);
  a18=(a18+a65);
  if (res[0]!=0) res[0][9]=a18;
  a18=arg[2]? arg[2][65] : 0;
  a18=(a18*a06);
  a65=arg[2]? arg[2][66] : 0;
  a65=(a65*a67);
  a18=(a18+a65);
  a65=arg[2]? arg[2][67] : 0;
  a65=(a65*a28);
  a18=(a18+a65);
  a65=arg[2]? arg[2][68] : 0;
  a65=(a65*a50);
  a18=(a18+a65);
  a65=arg[2]? arg[2][69] : 0;
  a65=(a65*a00);
  a18=(a18+a65);
  a65=arg[2]? arg[2][70] : 0;
  a65=(a65*a30);
  a18=(a18+a65);
  if (res[0]!=0) res[0][10]=a18;
  a18=arg[2]? arg[2][71] : 0;
  a18=(a18*a06);
  a06=arg[2]? arg[2][72] : 0;
  a06=(a06*a67);
  a18=(a18+a06);
  a06=arg[2]? arg[2][73] : 0;
  a06=(a06*a28);
  a18=(a18+a06);
  a06=arg[2]? arg[2][74] : 0;
  a06=(a06*a50);
  a18=(a18+a06);
  a06=arg[2]? arg[2][75] : 0;
  a06=(a06*a00);
  a18=(a18+a06);
  a06=arg[2]? arg[2][76] : 0;
  a06=(a06*a30);
  a18=(a18+a06);
  if (res[0]!=0) res[0][11]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_plant(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_plant_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_plant_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_plant_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_plant_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_plant_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_plant_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_plant_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_plant_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "delta";
    case 2: return "p";
    case 3: return "flow";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_plant_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_plant_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s4;
    case 3: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_plant_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_plant_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_plant_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_inner:(x[12],delta[2],ref[6],cs[5],gains[41],p[77])->(u[2],cs_dot[5],s,xi,A[2],B,delta_scale) */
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
  casadi_real a276, a277, a278, a279, a280, a281, a282, a283, a284, a285, a286, a287;
  casadi_real a288, a289, a290, a291, a292, a293, a294, a295, a296, a297, a298, a299;
  casadi_real a300, a301, a302;
  a000=arg[4]? arg[4][12] : 0;
  a001=5.0000000000000000e-01;
  a002=1.;
  a003=arg[4]? arg[4][0] : 0;
  a004=(a002-a003);
  a005=arg[5]? arg[5][67] : 0;
  a006=arg[5]? arg[5][38] : 0;
  a007=arg[5]? arg[5][37] : 0;
  a008=(a001*a007);
  a009=arg[5]? arg[5][36] : 0;
  a008=(a008*a009);
  a010=arg[5]? arg[5][0] : 0;
  a008=(a008*a010);
  a011=arg[0]? arg[0][6] : 0;
  a012=casadi_sq(a011);
  a013=(a008*a012);
  a013=(a006+a013);
  a014=(a005*a013);
  a015=arg[5]? arg[5][69] : 0;
  a016=-5.0000000000000000e-01;
  a017=(a016*a007);
  a017=(a017*a009);
  a017=(a017*a010);
  a018=arg[5]? arg[5][35] : 0;
  a019=(a017*a018);
  a020=(a019*a012);
  a021=arg[5]? arg[5][39] : 0;
  a022=(a006*a021);
  a020=(a020-a022);
  a023=(a015*a020);
  a014=(a014+a023);
  a014=(a004*a014);
  a003=(a006*a003);
  a003=(a003*a021);
  a021=arg[5]? arg[5][4] : 0;
  a023=arg[5]? arg[5][17] : 0;
  a024=(a021-a023);
  a024=(a003/a024);
  a014=(a014-a024);
  a025=arg[5]? arg[5][72] : 0;
  a026=(a025*a013);
  a027=arg[5]? arg[5][76] : 0;
  a028=(a008*a018);
  a029=(a028*a012);
  a029=(a022+a029);
  a030=(a027*a029);
  a030=(a026+a030);
  a030=(a004*a030);
  a031=arg[5]? arg[5][5] : 0;
  a032=arg[5]? arg[5][18] : 0;
  a033=(a031-a032);
  a034=(a003/a033);
  a030=(a030+a034);
  a034=(a014*a030);
  a035=arg[4]? arg[4][9] : 0;
  a036=casadi_sq(a035);
  a037=(a034*a036);
  a038=arg[5]? arg[5][66] : 0;
  a039=(a038*a013);
  a040=arg[5]? arg[5][70] : 0;
  a029=(a040*a029);
  a029=(a039+a029);
  a029=(a004*a029);
  a041=arg[5]? arg[5][73] : 0;
  a013=(a041*a013);
  a042=arg[5]? arg[5][75] : 0;
  a020=(a042*a020);
  a013=(a013+a020);
  a013=(a004*a013);
  a020=(a029*a013);
  a043=(a020*a036);
  a037=(a037-a043);
  a043=-2.;
  a044=(a043*a014);
  a045=arg[4]? arg[4][1] : 0;
  a046=(a044*a045);
  a047=arg[2]? arg[2][0] : 0;
  a048=(a046*a047);
  a049=arg[0]? arg[0][3] : 0;
  a050=cos(a049);
  a048=(a048*a050);
  a051=(a043*a013);
  a052=(a051*a045);
  a053=arg[0]? arg[0][4] : 0;
  a054=(a052*a053);
  a055=sin(a049);
  a056=(a054*a055);
  a048=(a048+a056);
  a056=(2.*a014);
  a057=(a056*a045);
  a058=(a057*a053);
  a058=(a058*a050);
  a048=(a048+a058);
  a058=(2.*a013);
  a059=(a058*a045);
  a060=(a059*a047);
  a061=(a060*a055);
  a048=(a048+a061);
  a061=arg[4]? arg[4][2] : 0;
  a062=(a044*a061);
  a063=arg[2]? arg[2][1] : 0;
  a064=(a062*a063);
  a065=cos(a053);
  a066=(a064/a065);
  a067=(a066*a055);
  a067=(a048+a067);
  a068=(a051*a061);
  a069=(a068*a063);
  a070=(a069/a065);
  a070=(a070*a050);
  a067=(a067+a070);
  a070=(a056*a061);
  a071=arg[0]? arg[0][5] : 0;
  a072=(a070*a071);
  a073=(a072/a065);
  a074=(a073*a055);
  a067=(a067+a074);
  a074=(a058*a061);
  a075=(a074*a071);
  a076=(a075/a065);
  a076=(a076*a050);
  a067=(a067+a076);
  a076=casadi_sq(a067);
  a077=arg[4]? arg[4][7] : 0;
  a078=(a077+a076);
  a079=(a043*a029);
  a080=(a079*a045);
  a081=(a080*a047);
  a081=(a081*a050);
  a082=(a043*a030);
  a083=(a082*a045);
  a084=(a083*a053);
  a085=(a084*a055);
  a081=(a081+a085);
  a085=(2.*a029);
  a086=(a085*a045);
  a087=(a086*a053);
  a087=(a087*a050);
  a081=(a081+a087);
  a087=(2.*a030);
  a088=(a087*a045);
  a089=(a088*a047);
  a090=(a089*a055);
  a081=(a081+a090);
  a090=(a079*a061);
  a091=(a090*a063);
  a092=(a091/a065);
  a093=(a092*a055);
  a081=(a081+a093);
  a093=(a082*a061);
  a094=(a093*a063);
  a095=(a094/a065);
  a095=(a095*a050);
  a081=(a081+a095);
  a095=(a085*a061);
  a096=(a095*a071);
  a097=(a096/a065);
  a098=(a097*a055);
  a081=(a081+a098);
  a098=(a087*a061);
  a099=(a098*a071);
  a100=(a099/a065);
  a100=(a100*a050);
  a081=(a081+a100);
  a100=casadi_sq(a081);
  a078=(a078+a100);
  a101=(a076/a078);
  a101=(a002-a101);
  a102=(a034*a101);
  a103=(a100/a078);
  a103=(a002-a103);
  a104=(a102*a103);
  a037=(a037+a104);
  a102=(a102*a035);
  a037=(a037+a102);
  a102=(a034*a103);
  a102=(a102*a035);
  a037=(a037+a102);
  a102=(a067*a081);
  a102=(a102/a078);
  a104=(a020*a102);
  a104=(a104*a102);
  a037=(a037+a104);
  a034=(a034*a102);
  a034=(a034*a102);
  a037=(a037-a034);
  a034=(a020*a101);
  a104=(a034*a103);
  a037=(a037-a104);
  a034=(a034*a035);
  a037=(a037-a034);
  a020=(a020*a103);
  a020=(a020*a035);
  a037=(a037-a020);
  a020=(a001/a037);
  a034=arg[4]? arg[4][13] : 0;
  a104=(a002-a034);
  a020=(a020*a104);
  a105=arg[5]? arg[5][65] : 0;
  a106=arg[5]? arg[5][12] : 0;
  a107=sin(a053);
  a108=(a106*a107);
  a109=(a006+a108);
  a110=arg[0]? arg[0][11] : 0;
  a111=arg[5]? arg[5][20] : 0;
  a112=(a111*a110);
  a113=arg[5]? arg[5][14] : 0;
  a114=arg[0]? arg[0][7] : 0;
  a113=(a113*a114);
  a112=(a112+a113);
  a115=(a110*a112);
  a116=(a109-a115);
  a117=arg[0]? arg[0][10] : 0;
  a118=arg[5]? arg[5][19] : 0;
  a119=(a118*a117);
  a120=arg[5]? arg[5][15] : 0;
  a121=arg[0]? arg[0][8] : 0;
  a120=(a120*a121);
  a119=(a119+a120);
  a122=(a117*a119);
  a116=(a116+a122);
  a123=arg[5]? arg[5][21] : 0;
  a123=(a123*a011);
  a124=casadi_fabs(a011);
  a123=(a123*a124);
  a116=(a116+a123);
  a124=arg[5]? arg[5][2] : 0;
  a125=(a124*a110);
  a126=(a125*a114);
  a116=(a116+a126);
  a127=arg[5]? arg[5][6] : 0;
  a128=(a124*a127);
  a129=casadi_sq(a117);
  a130=(a128*a129);
  a131=(a116+a130);
  a132=casadi_sq(a110);
  a133=(a128*a132);
  a131=(a131+a133);
  a134=arg[5]? arg[5][1] : 0;
  a134=(a134*a124);
  a135=(a134*a107);
  a131=(a131-a135);
  a136=(a124*a117);
  a137=(a136*a121);
  a131=(a131-a137);
  a138=arg[0]? arg[0][9] : 0;
  a139=(a124*a138);
  a140=(a139*a117);
  a141=arg[5]? arg[5][7] : 0;
  a142=(a140*a141);
  a131=(a131-a142);
  a143=(a139*a110);
  a144=arg[5]? arg[5][8] : 0;
  a145=(a143*a144);
  a131=(a131-a145);
  a146=(a105*a131);
  a147=arg[5]? arg[5][13] : 0;
  a148=(a147*a110);
  a148=(a148*a011);
  a149=(a138*a119);
  a150=(a148-a149);
  a151=arg[5]? arg[5][24] : 0;
  a152=(a151*a110);
  a153=casadi_fabs(a110);
  a152=(a152*a153);
  a150=(a150+a152);
  a154=arg[5]? arg[5][31] : 0;
  a154=(a154*a011);
  a154=(a154*a114);
  a150=(a150+a154);
  a155=arg[5]? arg[5][22] : 0;
  a155=(a155*a114);
  a156=casadi_fabs(a114);
  a155=(a155*a156);
  a150=(a150+a155);
  a157=(a139*a121);
  a158=(a150+a157);
  a159=(a124*a141);
  a160=casadi_sq(a138);
  a161=(a159*a160);
  a158=(a158+a161);
  a162=(a159*a132);
  a158=(a158+a162);
  a163=(a106*a065);
  a163=(a163*a055);
  a158=(a158-a163);
  a164=(a125*a011);
  a158=(a158-a164);
  a165=(a134*a065);
  a165=(a165*a055);
  a158=(a158+a165);
  a166=(a140*a127);
  a158=(a158-a166);
  a167=(a136*a110);
  a168=(a167*a144);
  a158=(a158-a168);
  a169=(a017*a011);
  a170=(a110*a018);
  a170=(a114+a170);
  a171=(a169*a170);
  a158=(a158+a171);
  a171=(a038*a158);
  a146=(a146+a171);
  a171=(a138*a112);
  a172=arg[5]? arg[5][25] : 0;
  a173=(a172*a117);
  a174=casadi_fabs(a117);
  a173=(a173*a174);
  a175=(a171+a173);
  a176=arg[5]? arg[5][32] : 0;
  a176=(a176*a011);
  a176=(a176*a121);
  a175=(a175+a176);
  a177=arg[5]? arg[5][23] : 0;
  a177=(a177*a121);
  a178=casadi_fabs(a121);
  a177=(a177*a178);
  a175=(a175+a177);
  a179=(a136*a011);
  a180=(a175+a179);
  a181=(a124*a144);
  a160=(a181*a160);
  a180=(a180+a160);
  a182=(a181*a129);
  a180=(a180+a182);
  a183=(a106*a050);
  a183=(a183*a065);
  a180=(a180-a183);
  a184=(a147*a117);
  a184=(a184*a011);
  a180=(a180-a184);
  a185=(a139*a114);
  a180=(a180-a185);
  a186=(a134*a050);
  a186=(a186*a065);
  a180=(a180+a186);
  a143=(a143*a127);
  a180=(a180-a143);
  a167=(a167*a141);
  a180=(a180-a167);
  a187=(a117*a018);
  a187=(a121-a187);
  a188=(a169*a187);
  a180=(a180+a188);
  a188=(a005*a180);
  a146=(a146+a188);
  a188=arg[5]? arg[5][68] : 0;
  a189=arg[5]? arg[5][40] : 0;
  a190=(a023*a117);
  a191=(a118*a121);
  a190=(a190+a191);
  a192=(a110*a190);
  a192=(a189-a192);
  a193=(a121*a112);
  a192=(a192-a193);
  a193=(a032*a110);
  a194=(a111*a114);
  a193=(a193+a194);
  a195=(a117*a193);
  a192=(a192+a195);
  a195=(a114*a119);
  a192=(a192+a195);
  a195=(a021*a117);
  a195=(a195*a110);
  a192=(a192+a195);
  a195=arg[5]? arg[5][30] : 0;
  a195=(a195*a138);
  a196=casadi_fabs(a138);
  a195=(a195*a196);
  a192=(a192+a195);
  a196=(a031*a117);
  a196=(a196*a110);
  a192=(a192-a196);
  a196=arg[5]? arg[5][11] : 0;
  a196=(a106*a196);
  a197=(a196*a065);
  a197=(a197*a055);
  a198=(a192+a197);
  a199=(a179*a141);
  a198=(a198+a199);
  a199=(a164*a144);
  a198=(a198+a199);
  a199=arg[5]? arg[5][10] : 0;
  a199=(a106*a199);
  a200=(a199*a050);
  a200=(a200*a065);
  a198=(a198-a200);
  a201=(a185*a141);
  a198=(a198-a201);
  a202=(a157*a144);
  a198=(a198-a202);
  a203=(a134*a141);
  a204=(a203*a050);
  a204=(a204*a065);
  a198=(a198+a204);
  a205=(a134*a144);
  a206=(a205*a065);
  a206=(a206*a055);
  a198=(a198-a206);
  a207=(a188*a198);
  a146=(a146+a207);
  a207=(a196*a107);
  a193=(a138*a193);
  a119=(a011*a119);
  a193=(a193+a119);
  a119=(a207-a193);
  a208=(a031*a138);
  a209=(a208*a110);
  a119=(a119+a209);
  a210=arg[5]? arg[5][16] : 0;
  a211=(a210*a138);
  a212=(a211*a110);
  a119=(a119+a212);
  a213=arg[5]? arg[5][28] : 0;
  a214=(a213*a117);
  a214=(a214*a174);
  a119=(a119+a214);
  a174=arg[5]? arg[5][33] : 0;
  a174=(a174*a011);
  a174=(a174*a121);
  a119=(a119+a174);
  a215=arg[5]? arg[5][26] : 0;
  a215=(a215*a121);
  a215=(a215*a178);
  a119=(a119+a215);
  a178=(a147*a011);
  a216=(a178*a121);
  a119=(a119+a216);
  a217=arg[5]? arg[5][3] : 0;
  a218=(a217*a138);
  a219=(a218*a110);
  a119=(a119-a219);
  a220=arg[5]? arg[5][9] : 0;
  a220=(a106*a220);
  a221=(a220*a050);
  a221=(a221*a065);
  a222=(a119+a221);
  a223=(a185*a127);
  a222=(a222+a223);
  a224=(a126*a144);
  a222=(a222+a224);
  a205=(a205*a107);
  a222=(a222-a205);
  a225=(a179*a127);
  a222=(a222-a225);
  a226=(a137*a144);
  a222=(a222-a226);
  a227=(a134*a127);
  a228=(a227*a050);
  a228=(a228*a065);
  a222=(a222-a228);
  a229=(a008*a011);
  a229=(a229*a018);
  a230=(a229*a187);
  a222=(a222+a230);
  a230=(a015*a222);
  a146=(a146+a230);
  a190=(a138*a190);
  a112=(a011*a112);
  a190=(a190+a112);
  a112=(a218*a117);
  a112=(a190+a112);
  a230=arg[5]? arg[5][29] : 0;
  a231=(a230*a110);
  a231=(a231*a153);
  a112=(a112+a231);
  a153=arg[5]? arg[5][34] : 0;
  a153=(a153*a011);
  a153=(a153*a114);
  a112=(a112+a153);
  a232=arg[5]? arg[5][27] : 0;
  a232=(a232*a114);
  a232=(a232*a156);
  a112=(a112+a232);
  a156=(a199*a107);
  a112=(a112-a156);
  a233=(a021*a138);
  a234=(a233*a117);
  a112=(a112-a234);
  a235=(a211*a117);
  a112=(a112-a235);
  a235=(a178*a114);
  a112=(a112-a235);
  a203=(a203*a107);
  a236=(a112+a203);
  a237=(a157*a127);
  a236=(a236+a237);
  a238=(a137*a141);
  a236=(a236+a238);
  a239=(a220*a065);
  a239=(a239*a055);
  a236=(a236-a239);
  a240=(a164*a127);
  a236=(a236-a240);
  a241=(a126*a141);
  a236=(a236-a241);
  a227=(a227*a065);
  a227=(a227*a055);
  a236=(a236+a227);
  a242=(a169*a018);
  a243=(a242*a170);
  a236=(a236+a243);
  a243=(a040*a236);
  a146=(a146+a243);
  a243=arg[3]? arg[3][1] : 0;
  a111=(a111*a243);
  a111=(a111+a113);
  a113=(a243*a111);
  a109=(a109-a113);
  a244=arg[3]? arg[3][0] : 0;
  a118=(a118*a244);
  a118=(a118+a120);
  a120=(a244*a118);
  a109=(a109+a120);
  a109=(a109+a123);
  a245=(a124*a243);
  a246=(a245*a114);
  a109=(a109+a246);
  a247=casadi_sq(a244);
  a248=(a128*a247);
  a109=(a109+a248);
  a248=casadi_sq(a243);
  a249=(a128*a248);
  a109=(a109+a249);
  a109=(a109-a135);
  a249=(a124*a244);
  a250=(a249*a121);
  a109=(a109-a250);
  a251=(a139*a244);
  a252=(a251*a141);
  a109=(a109-a252);
  a252=(a139*a243);
  a253=(a252*a144);
  a109=(a109-a253);
  a253=(a105*a109);
  a254=(a147*a243);
  a254=(a254*a011);
  a255=(a138*a118);
  a254=(a254-a255);
  a151=(a151*a243);
  a255=casadi_fabs(a243);
  a151=(a151*a255);
  a254=(a254+a151);
  a254=(a254+a154);
  a254=(a254+a155);
  a151=(a254+a157);
  a151=(a151+a161);
  a256=(a159*a248);
  a151=(a151+a256);
  a151=(a151-a163);
  a256=(a245*a011);
  a151=(a151-a256);
  a151=(a151+a165);
  a251=(a251*a127);
  a151=(a151-a251);
  a251=(a249*a243);
  a257=(a251*a144);
  a151=(a151-a257);
  a257=(a243*a018);
  a257=(a114+a257);
  a258=(a169*a257);
  a151=(a151+a258);
  a258=(a038*a151);
  a253=(a253+a258);
  a258=(a138*a111);
  a172=(a172*a244);
  a259=casadi_fabs(a244);
  a172=(a172*a259);
  a258=(a258+a172);
  a258=(a258+a176);
  a258=(a258+a177);
  a172=(a249*a011);
  a260=(a258+a172);
  a260=(a260+a160);
  a261=(a181*a247);
  a260=(a260+a261);
  a260=(a260-a183);
  a147=(a147*a244);
  a147=(a147*a011);
  a260=(a260-a147);
  a260=(a260-a185);
  a260=(a260+a186);
  a252=(a252*a127);
  a260=(a260-a252);
  a251=(a251*a141);
  a260=(a260-a251);
  a251=(a244*a018);
  a251=(a121-a251);
  a169=(a169*a251);
  a260=(a260+a169);
  a169=(a005*a260);
  a253=(a253+a169);
  a023=(a023*a244);
  a023=(a023+a191);
  a191=(a243*a023);
  a189=(a189-a191);
  a191=(a121*a111);
  a189=(a189-a191);
  a032=(a032*a243);
  a032=(a032+a194);
  a194=(a244*a032);
  a189=(a189+a194);
  a194=(a114*a118);
  a189=(a189+a194);
  a194=(a021*a244);
  a194=(a194*a243);
  a189=(a189+a194);
  a189=(a189+a195);
  a195=(a031*a244);
  a195=(a195*a243);
  a189=(a189-a195);
  a197=(a189+a197);
  a195=(a172*a141);
  a197=(a197+a195);
  a195=(a256*a144);
  a197=(a197+a195);
  a197=(a197-a200);
  a197=(a197-a201);
  a197=(a197-a202);
  a197=(a197+a204);
  a197=(a197-a206);
  a206=(a188*a197);
  a253=(a253+a206);
  a032=(a138*a032);
  a118=(a011*a118);
  a032=(a032+a118);
  a207=(a207-a032);
  a208=(a208*a243);
  a207=(a207+a208);
  a208=(a211*a243);
  a207=(a207+a208);
  a213=(a213*a244);
  a213=(a213*a259);
  a207=(a207+a213);
  a207=(a207+a174);
  a207=(a207+a215);
  a207=(a207+a216);
  a259=(a218*a243);
  a207=(a207-a259);
  a207=(a207+a221);
  a207=(a207+a223);
  a259=(a246*a144);
  a207=(a207+a259);
  a207=(a207-a205);
  a172=(a172*a127);
  a207=(a207-a172);
  a172=(a250*a144);
  a207=(a207-a172);
  a207=(a207-a228);
  a229=(a229*a251);
  a207=(a207+a229);
  a229=(a015*a207);
  a253=(a253+a229);
  a023=(a138*a023);
  a111=(a011*a111);
  a023=(a023+a111);
  a111=(a218*a244);
  a111=(a023+a111);
  a230=(a230*a243);
  a230=(a230*a255);
  a111=(a111+a230);
  a111=(a111+a153);
  a111=(a111+a232);
  a111=(a111-a156);
  a233=(a233*a244);
  a111=(a111-a233);
  a233=(a211*a244);
  a111=(a111-a233);
  a111=(a111-a235);
  a111=(a111+a203);
  a111=(a111+a237);
  a235=(a250*a141);
  a111=(a111+a235);
  a111=(a111-a239);
  a256=(a256*a127);
  a111=(a111-a256);
  a256=(a246*a141);
  a111=(a111-a256);
  a111=(a111+a227);
  a242=(a242*a257);
  a111=(a111+a242);
  a242=(a040*a111);
  a253=(a253+a242);
  a242=(a146-a253);
  a256=arg[4]? arg[4][8] : 0;
  a235=(-a256);
  a233=arg[3]? arg[3][2] : 0;
  a156=(a233+a076);
  a156=(a156+a100);
  a255=(a067/a156);
  a229=(a043*a045);
  a172=arg[2]? arg[2][2] : 0;
  a259=casadi_sq(a172);
  a259=(a229*a259);
  a208=arg[4]? arg[4][3] : 0;
  a118=(a045*a172);
  a206=(a043*a053);
  a204=(2.*a047);
  a206=(a206+a204);
  a118=(a118*a206);
  a206=(a043*a047);
  a204=(2.*a053);
  a206=(a206+a204);
  a206=(a045*a206);
  a204=(a117*a050);
  a202=(a110*a055);
  a204=(a204-a202);
  a202=(a206*a204);
  a202=(a118+a202);
  a201=arg[2]? arg[2][3] : 0;
  a200=(a061*a201);
  a195=(a043*a071);
  a194=(2.*a063);
  a195=(a195+a194);
  a200=(a200*a195);
  a202=(a202+a200);
  a195=(a043*a063);
  a194=(2.*a071);
  a195=(a195+a194);
  a195=(a061*a195);
  a194=(a117/a065);
  a194=(a194*a055);
  a191=(a110/a065);
  a191=(a191*a050);
  a194=(a194+a191);
  a191=(a195*a194);
  a202=(a202+a191);
  a191=(a208*a202);
  a169=arg[4]? arg[4][4] : 0;
  a252=(a053-a047);
  a252=casadi_sq(a252);
  a252=(a045*a252);
  a261=(a071-a063);
  a261=casadi_sq(a261);
  a261=(a061*a261);
  a252=(a252+a261);
  a261=(a169*a252);
  a191=(a191+a261);
  a191=(a259-a191);
  a262=(a043*a061);
  a263=casadi_sq(a201);
  a263=(a262*a263);
  a191=(a191+a263);
  a264=(a229*a047);
  a265=arg[2]? arg[2][4] : 0;
  a266=(a264*a265);
  a267=(a191+a266);
  a268=(a229*a129);
  a269=casadi_sq(a050);
  a268=(a268*a269);
  a267=(a267+a268);
  a268=(a229*a132);
  a270=casadi_sq(a055);
  a268=(a268*a270);
  a267=(a267+a268);
  a268=(a262*a063);
  a271=arg[2]? arg[2][5] : 0;
  a272=(a268*a271);
  a267=(a267+a272);
  a273=(2.*a045);
  a274=(a273*a053);
  a275=(a274*a265);
  a267=(a267+a275);
  a276=(2.*a061);
  a277=(a276*a071);
  a278=(a277*a271);
  a267=(a267+a278);
  a279=-4.;
  a280=(a279*a045);
  a281=(a280*a110);
  a281=(a281*a172);
  a281=(a281*a055);
  a267=(a267+a281);
  a282=(a043*a146);
  a283=(a282*a045);
  a283=(a283*a053);
  a283=(a283*a050);
  a267=(a267+a283);
  a283=arg[5]? arg[5][71] : 0;
  a131=(a283*a131);
  a158=(a025*a158);
  a131=(a131+a158);
  a180=(a041*a180);
  a131=(a131+a180);
  a180=arg[5]? arg[5][74] : 0;
  a158=(a180*a198);
  a131=(a131+a158);
  a222=(a042*a222);
  a131=(a131+a222);
  a236=(a027*a236);
  a131=(a131+a236);
  a236=(a043*a131);
  a222=(a236*a045);
  a222=(a222*a047);
  a222=(a222*a055);
  a267=(a267+a222);
  a222=(a262*a129);
  a158=casadi_sq(a065);
  a222=(a222/a158);
  a222=(a222*a270);
  a267=(a267+a222);
  a222=(a262*a132);
  a222=(a222*a269);
  a222=(a222/a158);
  a267=(a267+a222);
  a146=(2.*a146);
  a222=(a146*a045);
  a222=(a222*a047);
  a222=(a222*a050);
  a267=(a267+a222);
  a222=(2.*a131);
  a284=(a222*a045);
  a284=(a284*a053);
  a284=(a284*a055);
  a267=(a267+a284);
  a284=4.;
  a285=(a284*a045);
  a286=(a285*a117);
  a287=(a286*a172);
  a287=(a287*a050);
  a267=(a267+a287);
  a282=(a282*a061);
  a282=(a282*a071);
  a282=(a282/a065);
  a282=(a282*a055);
  a267=(a267+a282);
  a236=(a236*a061);
  a236=(a236*a071);
  a236=(a236/a065);
  a236=(a236*a050);
  a267=(a267+a236);
  a236=(a229*a138);
  a282=(a236*a117);
  a282=(a282*a047);
  a282=(a282*a055);
  a267=(a267+a282);
  a282=(a236*a110);
  a282=(a282*a047);
  a282=(a282*a050);
  a267=(a267+a282);
  a282=(a264*a129);
  a282=(a282*a270);
  a288=tan(a053);
  a282=(a282*a288);
  a267=(a267+a282);
  a282=(a264*a132);
  a282=(a282*a269);
  a282=(a282*a288);
  a267=(a267+a282);
  a146=(a146*a061);
  a146=(a146*a063);
  a146=(a146/a065);
  a146=(a146*a055);
  a267=(a267+a146);
  a222=(a222*a061);
  a222=(a222*a063);
  a222=(a222/a065);
  a222=(a222*a050);
  a267=(a267+a222);
  a222=(a273*a138);
  a146=(a222*a117);
  a146=(a146*a053);
  a146=(a146*a055);
  a267=(a267+a146);
  a146=(a222*a110);
  a146=(a146*a053);
  a146=(a146*a050);
  a267=(a267+a146);
  a146=(a274*a129);
  a146=(a146*a270);
  a146=(a146*a288);
  a267=(a267+a146);
  a146=(a274*a132);
  a146=(a146*a269);
  a146=(a146*a288);
  a267=(a267+a146);
  a146=(a286*a110);
  a282=(a146*a050);
  a282=(a282*a055);
  a267=(a267+a282);
  a282=(a284*a061);
  a282=(a282*a201);
  a289=(a282*a117);
  a289=(a289/a065);
  a289=(a289*a055);
  a267=(a267+a289);
  a290=(a282*a110);
  a290=(a290/a065);
  a290=(a290*a050);
  a267=(a267+a290);
  a290=(a279*a061);
  a291=(a290*a117);
  a291=(a291*a110);
  a291=(a291/a158);
  a291=(a291*a050);
  a291=(a291*a055);
  a267=(a267+a291);
  a292=(a262*a138);
  a293=(a292*a071);
  a294=(a293*a117);
  a294=(a294/a065);
  a294=(a294*a050);
  a267=(a267+a294);
  a292=(a292*a063);
  a294=(a292*a110);
  a294=(a294/a065);
  a294=(a294*a055);
  a267=(a267+a294);
  a294=(a276*a138);
  a295=(a294*a071);
  a296=(a295*a110);
  a296=(a296/a065);
  a296=(a296*a055);
  a267=(a267+a296);
  a294=(a294*a063);
  a296=(a294*a117);
  a296=(a296/a065);
  a296=(a296*a050);
  a267=(a267+a296);
  a296=(a280*a117);
  a296=(a296*a110);
  a296=(a296*a047);
  a296=(a296*a050);
  a296=(a296*a055);
  a296=(a296*a288);
  a267=(a267+a296);
  a296=(a262*a071);
  a297=(a296*a117);
  a297=(a297*a110);
  a297=(a297*a269);
  a298=(a297/a065);
  a298=(a298*a288);
  a267=(a267+a298);
  a297=(a297/a158);
  a297=(a297*a107);
  a267=(a267+a297);
  a297=(a296*a129);
  a298=(a297/a065);
  a298=(a298*a050);
  a298=(a298*a055);
  a298=(a298*a288);
  a267=(a267+a298);
  a297=(a297/a158);
  a297=(a297*a050);
  a297=(a297*a055);
  a297=(a297*a107);
  a267=(a267+a297);
  a297=(a268*a117);
  a297=(a297*a110);
  a298=(a297/a065);
  a298=(a298*a270);
  a298=(a298*a288);
  a267=(a267+a298);
  a297=(a297/a158);
  a297=(a297*a270);
  a297=(a297*a107);
  a267=(a267+a297);
  a297=(a268*a132);
  a298=(a297/a065);
  a298=(a298*a050);
  a298=(a298*a055);
  a298=(a298*a288);
  a267=(a267+a298);
  a297=(a297/a158);
  a297=(a297*a050);
  a297=(a297*a055);
  a297=(a297*a107);
  a267=(a267+a297);
  a297=(a277*a117);
  a297=(a297*a110);
  a298=(a297/a065);
  a298=(a298*a270);
  a298=(a298*a288);
  a267=(a267+a298);
  a297=(a297/a158);
  a297=(a297*a270);
  a297=(a297*a107);
  a267=(a267+a297);
  a297=(a277*a132);
  a298=(a297/a065);
  a298=(a298*a050);
  a298=(a298*a055);
  a298=(a298*a288);
  a267=(a267+a298);
  a297=(a297/a158);
  a297=(a297*a050);
  a297=(a297*a055);
  a297=(a297*a107);
  a267=(a267+a297);
  a297=(a276*a063);
  a298=(a297*a117);
  a298=(a298*a110);
  a298=(a298*a269);
  a299=(a298/a065);
  a299=(a299*a288);
  a267=(a267+a299);
  a298=(a298/a158);
  a298=(a298*a107);
  a267=(a267+a298);
  a298=(a297*a129);
  a299=(a298/a065);
  a299=(a299*a050);
  a299=(a299*a055);
  a299=(a299*a288);
  a267=(a267+a299);
  a298=(a298/a158);
  a298=(a298*a050);
  a298=(a298*a055);
  a298=(a298*a107);
  a267=(a267+a298);
  a146=(a146*a053);
  a146=(a146*a050);
  a146=(a146*a055);
  a146=(a146*a288);
  a267=(a267+a146);
  a146=(a255*a267);
  a298=casadi_fmax(a235,a146);
  a298=casadi_fmin(a256,a298);
  a299=(a014*a298);
  a242=(a242+a299);
  a156=(a081/a156);
  a267=(a156*a267);
  a299=casadi_fmax(a235,a267);
  a299=casadi_fmin(a256,a299);
  a300=(a029*a299);
  a242=(a242+a300);
  a300=(a244*a050);
  a301=(a243*a055);
  a300=(a300-a301);
  a206=(a206*a300);
  a118=(a118+a206);
  a118=(a118+a200);
  a200=(a244/a065);
  a200=(a200*a055);
  a206=(a243/a065);
  a206=(a206*a050);
  a200=(a200+a206);
  a195=(a195*a200);
  a118=(a118+a195);
  a118=(a208*a118);
  a118=(a118+a261);
  a259=(a259-a118);
  a259=(a259+a263);
  a259=(a259+a266);
  a266=(a229*a247);
  a266=(a266*a269);
  a259=(a259+a266);
  a266=(a229*a248);
  a266=(a266*a270);
  a259=(a259+a266);
  a259=(a259+a272);
  a259=(a259+a275);
  a259=(a259+a278);
  a272=(a280*a243);
  a272=(a272*a172);
  a272=(a272*a055);
  a259=(a259+a272);
  a272=(a043*a253);
  a266=(a272*a045);
  a266=(a266*a053);
  a266=(a266*a050);
  a259=(a259+a266);
  a109=(a283*a109);
  a151=(a025*a151);
  a109=(a109+a151);
  a260=(a041*a260);
  a109=(a109+a260);
  a197=(a180*a197);
  a109=(a109+a197);
  a207=(a042*a207);
  a109=(a109+a207);
  a111=(a027*a111);
  a109=(a109+a111);
  a111=(a043*a109);
  a207=(a111*a045);
  a207=(a207*a047);
  a207=(a207*a055);
  a259=(a259+a207);
  a207=(a262*a247);
  a207=(a207/a158);
  a207=(a207*a270);
  a259=(a259+a207);
  a207=(a262*a248);
  a207=(a207*a269);
  a207=(a207/a158);
  a259=(a259+a207);
  a253=(2.*a253);
  a207=(a253*a045);
  a207=(a207*a047);
  a207=(a207*a050);
  a259=(a259+a207);
  a207=(2.*a109);
  a197=(a207*a045);
  a197=(a197*a053);
  a197=(a197*a055);
  a259=(a259+a197);
  a285=(a285*a244);
  a197=(a285*a172);
  a197=(a197*a050);
  a259=(a259+a197);
  a272=(a272*a061);
  a272=(a272*a071);
  a272=(a272/a065);
  a272=(a272*a055);
  a259=(a259+a272);
  a111=(a111*a061);
  a111=(a111*a071);
  a111=(a111/a065);
  a111=(a111*a050);
  a259=(a259+a111);
  a111=(a236*a244);
  a111=(a111*a047);
  a111=(a111*a055);
  a259=(a259+a111);
  a236=(a236*a243);
  a236=(a236*a047);
  a236=(a236*a050);
  a259=(a259+a236);
  a236=(a264*a247);
  a236=(a236*a270);
  a236=(a236*a288);
  a259=(a259+a236);
  a236=(a264*a248);
  a236=(a236*a269);
  a236=(a236*a288);
  a259=(a259+a236);
  a253=(a253*a061);
  a253=(a253*a063);
  a253=(a253/a065);
  a253=(a253*a055);
  a259=(a259+a253);
  a207=(a207*a061);
  a207=(a207*a063);
  a207=(a207/a065);
  a207=(a207*a050);
  a259=(a259+a207);
  a207=(a222*a244);
  a207=(a207*a053);
  a207=(a207*a055);
  a259=(a259+a207);
  a222=(a222*a243);
  a222=(a222*a053);
  a222=(a222*a050);
  a259=(a259+a222);
  a222=(a274*a247);
  a222=(a222*a270);
  a222=(a222*a288);
  a259=(a259+a222);
  a222=(a274*a248);
  a222=(a222*a269);
  a222=(a222*a288);
  a259=(a259+a222);
  a285=(a285*a243);
  a222=(a285*a050);
  a222=(a222*a055);
  a259=(a259+a222);
  a222=(a282*a244);
  a222=(a222/a065);
  a222=(a222*a055);
  a259=(a259+a222);
  a222=(a282*a243);
  a222=(a222/a065);
  a222=(a222*a050);
  a259=(a259+a222);
  a290=(a290*a244);
  a290=(a290*a243);
  a290=(a290/a158);
  a290=(a290*a050);
  a290=(a290*a055);
  a259=(a259+a290);
  a293=(a293*a244);
  a293=(a293/a065);
  a293=(a293*a050);
  a259=(a259+a293);
  a292=(a292*a243);
  a292=(a292/a065);
  a292=(a292*a055);
  a259=(a259+a292);
  a295=(a295*a243);
  a295=(a295/a065);
  a295=(a295*a055);
  a259=(a259+a295);
  a294=(a294*a244);
  a294=(a294/a065);
  a294=(a294*a050);
  a259=(a259+a294);
  a294=(a280*a244);
  a294=(a294*a243);
  a294=(a294*a047);
  a294=(a294*a050);
  a294=(a294*a055);
  a294=(a294*a288);
  a259=(a259+a294);
  a294=(a296*a244);
  a294=(a294*a243);
  a294=(a294*a269);
  a295=(a294/a065);
  a295=(a295*a288);
  a259=(a259+a295);
  a294=(a294/a158);
  a294=(a294*a107);
  a259=(a259+a294);
  a296=(a296*a247);
  a294=(a296/a065);
  a294=(a294*a050);
  a294=(a294*a055);
  a294=(a294*a288);
  a259=(a259+a294);
  a296=(a296/a158);
  a296=(a296*a050);
  a296=(a296*a055);
  a296=(a296*a107);
  a259=(a259+a296);
  a296=(a268*a244);
  a296=(a296*a243);
  a294=(a296/a065);
  a294=(a294*a270);
  a294=(a294*a288);
  a259=(a259+a294);
  a296=(a296/a158);
  a296=(a296*a270);
  a296=(a296*a107);
  a259=(a259+a296);
  a296=(a268*a248);
  a294=(a296/a065);
  a294=(a294*a050);
  a294=(a294*a055);
  a294=(a294*a288);
  a259=(a259+a294);
  a296=(a296/a158);
  a296=(a296*a050);
  a296=(a296*a055);
  a296=(a296*a107);
  a259=(a259+a296);
  a296=(a277*a244);
  a296=(a296*a243);
  a294=(a296/a065);
  a294=(a294*a270);
  a294=(a294*a288);
  a259=(a259+a294);
  a296=(a296/a158);
  a296=(a296*a270);
  a296=(a296*a107);
  a259=(a259+a296);
  a296=(a277*a248);
  a294=(a296/a065);
  a294=(a294*a050);
  a294=(a294*a055);
  a294=(a294*a288);
  a259=(a259+a294);
  a296=(a296/a158);
  a296=(a296*a050);
  a296=(a296*a055);
  a296=(a296*a107);
  a259=(a259+a296);
  a296=(a297*a244);
  a296=(a296*a243);
  a296=(a296*a269);
  a294=(a296/a065);
  a294=(a294*a288);
  a259=(a259+a294);
  a296=(a296/a158);
  a296=(a296*a107);
  a259=(a259+a296);
  a297=(a297*a247);
  a296=(a297/a065);
  a296=(a296*a050);
  a296=(a296*a055);
  a296=(a296*a288);
  a259=(a259+a296);
  a297=(a297/a158);
  a297=(a297*a050);
  a297=(a297*a055);
  a297=(a297*a107);
  a259=(a259+a297);
  a285=(a285*a053);
  a285=(a285*a050);
  a285=(a285*a055);
  a285=(a285*a288);
  a259=(a259+a285);
  a285=(a255*a259);
  a285=casadi_fmax(a235,a285);
  a285=casadi_fmin(a256,a285);
  a297=(a014*a285);
  a242=(a242-a297);
  a259=(a156*a259);
  a259=casadi_fmax(a235,a259);
  a259=casadi_fmin(a256,a259);
  a297=(a029*a259);
  a242=(a242-a297);
  a082=(a082*a242);
  a297=(a082*a036);
  a131=(a131-a109);
  a298=(a013*a298);
  a131=(a131+a298);
  a299=(a030*a299);
  a131=(a131+a299);
  a285=(a013*a285);
  a131=(a131-a285);
  a259=(a030*a259);
  a131=(a131-a259);
  a085=(a085*a131);
  a259=(a085*a036);
  a297=(a297+a259);
  a259=(a029*a101);
  a285=(a007*a005);
  a285=(a285*a009);
  a285=(a285*a010);
  a285=(a285*a011);
  a299=(a007*a015);
  a299=(a299*a009);
  a299=(a299*a010);
  a299=(a299*a011);
  a299=(a299*a018);
  a285=(a285-a299);
  a285=(a004*a285);
  a299=arg[5]? arg[5][41] : 0;
  a298=(a108-a115);
  a298=(a298+a122);
  a109=arg[1]? arg[1][1] : 0;
  a296=cos(a109);
  a296=(a006*a296);
  a294=arg[1]? arg[1][0] : 0;
  a295=cos(a294);
  a296=(a296*a295);
  a298=(a298+a296);
  a298=(a298+a123);
  a298=(a298+a126);
  a130=(a298+a130);
  a130=(a130+a133);
  a130=(a130-a135);
  a130=(a130-a137);
  a130=(a130-a142);
  a130=(a130-a145);
  a130=(a299*a130);
  a145=arg[5]? arg[5][42] : 0;
  a133=(a006*a295);
  a296=sin(a109);
  a133=(a133*a296);
  a133=(a133-a149);
  a133=(a133+a148);
  a133=(a133+a152);
  a133=(a133+a154);
  a133=(a133+a155);
  a157=(a133+a157);
  a157=(a157+a161);
  a157=(a157+a162);
  a157=(a157-a163);
  a157=(a157-a164);
  a157=(a157+a165);
  a157=(a157-a166);
  a157=(a157-a168);
  a168=(a011*a170);
  a109=(a109*a012);
  a168=(a168-a109);
  a109=(a017*a168);
  a157=(a157+a109);
  a157=(a145*a157);
  a130=(a130+a157);
  a157=arg[5]? arg[5][43] : 0;
  a109=sin(a294);
  a166=(a006*a109);
  a166=(a166+a171);
  a166=(a166+a173);
  a166=(a166+a176);
  a166=(a166+a177);
  a179=(a166+a179);
  a179=(a179+a160);
  a179=(a179+a182);
  a179=(a179-a183);
  a179=(a179-a184);
  a179=(a179-a185);
  a179=(a179+a186);
  a179=(a179-a143);
  a179=(a179-a167);
  a167=(a011*a187);
  a294=(a294*a012);
  a167=(a167-a294);
  a017=(a017*a167);
  a179=(a179+a017);
  a179=(a157*a179);
  a130=(a130+a179);
  a179=arg[5]? arg[5][44] : 0;
  a198=(a179*a198);
  a130=(a130+a198);
  a198=arg[5]? arg[5][45] : 0;
  a017=(a022*a109);
  a119=(a119-a017);
  a119=(a119+a221);
  a119=(a119+a223);
  a119=(a119+a224);
  a119=(a119-a205);
  a119=(a119-a225);
  a119=(a119-a226);
  a028=(a028*a167);
  a119=(a119+a028);
  a119=(a119-a228);
  a119=(a198*a119);
  a130=(a130+a119);
  a119=arg[5]? arg[5][46] : 0;
  a228=(a022*a295);
  a228=(a228*a296);
  a112=(a112+a228);
  a112=(a112+a203);
  a112=(a112+a237);
  a112=(a112+a238);
  a112=(a112-a239);
  a112=(a112-a240);
  a112=(a112-a241);
  a112=(a112+a227);
  a019=(a019*a168);
  a112=(a112+a019);
  a112=(a119*a112);
  a130=(a130+a112);
  a112=(a285*a130);
  a264=(a264*a050);
  a019=(a274*a050);
  a264=(a264+a019);
  a268=(a268/a065);
  a019=(a268*a055);
  a264=(a264+a019);
  a019=(a277/a065);
  a227=(a019*a055);
  a264=(a264+a227);
  a112=(a112*a264);
  a227=(a007*a041);
  a227=(a227*a009);
  a227=(a227*a010);
  a227=(a227*a011);
  a241=(a007*a042);
  a241=(a241*a009);
  a241=(a241*a010);
  a241=(a241*a011);
  a241=(a241*a018);
  a227=(a227-a241);
  a227=(a004*a227);
  a241=(a227*a130);
  a240=(a229*a053);
  a240=(a240*a055);
  a239=(a273*a047);
  a239=(a239*a055);
  a240=(a240+a239);
  a268=(a268*a050);
  a240=(a240+a268);
  a019=(a019*a050);
  a240=(a240+a019);
  a241=(a241*a240);
  a112=(a112+a241);
  a062=(a062/a065);
  a062=(a062*a055);
  a241=(a068/a065);
  a241=(a241*a050);
  a062=(a062+a241);
  a062=(a201*a062);
  a112=(a112+a062);
  a062=(a046*a050);
  a059=(a059*a055);
  a062=(a062+a059);
  a062=(a172*a062);
  a112=(a112+a062);
  a052=(a052*a055);
  a062=(a057*a050);
  a052=(a052+a062);
  a064=(a064/a158);
  a064=(a064*a055);
  a064=(a064*a107);
  a052=(a052+a064);
  a069=(a069/a158);
  a069=(a069*a050);
  a069=(a069*a107);
  a052=(a052+a069);
  a072=(a072/a158);
  a072=(a072*a055);
  a072=(a072*a107);
  a052=(a052+a072);
  a075=(a075/a158);
  a075=(a075*a050);
  a075=(a075*a107);
  a052=(a052+a075);
  a052=(a204*a052);
  a112=(a112+a052);
  a070=(a070/a065);
  a070=(a070*a055);
  a052=(a074/a065);
  a052=(a052*a050);
  a070=(a070+a052);
  a070=(a194*a070);
  a112=(a112+a070);
  a070=(a117*a055);
  a070=(a070*a288);
  a070=(a138+a070);
  a052=(a110*a050);
  a052=(a052*a288);
  a070=(a070+a052);
  a046=(a046*a053);
  a046=(a046*a055);
  a054=(a054*a050);
  a046=(a046+a054);
  a057=(a057*a047);
  a057=(a057*a055);
  a046=(a046+a057);
  a060=(a060*a050);
  a046=(a046+a060);
  a066=(a066*a050);
  a046=(a046+a066);
  a068=(a068*a071);
  a068=(a068/a065);
  a068=(a068*a055);
  a046=(a046+a068);
  a073=(a073*a050);
  a046=(a046+a073);
  a074=(a074*a063);
  a074=(a074/a065);
  a074=(a074*a055);
  a046=(a046+a074);
  a046=(a070*a046);
  a112=(a112+a046);
  a046=(2.*a081);
  a074=(a046*a076);
  a073=casadi_sq(a078);
  a074=(a074/a073);
  a068=(a081/a078);
  a074=(a074-a068);
  a074=(a112*a074);
  a068=(a007*a038);
  a068=(a068*a009);
  a068=(a068*a010);
  a068=(a068*a011);
  a066=(a007*a040);
  a066=(a066*a009);
  a066=(a066*a010);
  a066=(a066*a011);
  a066=(a066*a018);
  a068=(a068+a066);
  a068=(a004*a068);
  a066=(a068*a130);
  a066=(a066*a264);
  a264=(a007*a025);
  a264=(a264*a009);
  a264=(a264*a010);
  a264=(a264*a011);
  a060=(a007*a027);
  a060=(a060*a009);
  a060=(a060*a010);
  a060=(a060*a011);
  a060=(a060*a018);
  a264=(a264+a060);
  a264=(a004*a264);
  a130=(a264*a130);
  a130=(a130*a240);
  a066=(a066+a130);
  a090=(a090/a065);
  a090=(a090*a055);
  a130=(a093/a065);
  a130=(a130*a050);
  a090=(a090+a130);
  a090=(a201*a090);
  a066=(a066+a090);
  a090=(a080*a050);
  a088=(a088*a055);
  a090=(a090+a088);
  a090=(a172*a090);
  a066=(a066+a090);
  a083=(a083*a055);
  a090=(a086*a050);
  a083=(a083+a090);
  a091=(a091/a158);
  a091=(a091*a055);
  a091=(a091*a107);
  a083=(a083+a091);
  a094=(a094/a158);
  a094=(a094*a050);
  a094=(a094*a107);
  a083=(a083+a094);
  a096=(a096/a158);
  a096=(a096*a055);
  a096=(a096*a107);
  a083=(a083+a096);
  a099=(a099/a158);
  a099=(a099*a050);
  a099=(a099*a107);
  a083=(a083+a099);
  a204=(a204*a083);
  a066=(a066+a204);
  a095=(a095/a065);
  a095=(a095*a055);
  a204=(a098/a065);
  a204=(a204*a050);
  a095=(a095+a204);
  a194=(a194*a095);
  a066=(a066+a194);
  a080=(a080*a053);
  a080=(a080*a055);
  a084=(a084*a050);
  a080=(a080+a084);
  a086=(a086*a047);
  a086=(a086*a055);
  a080=(a080+a086);
  a089=(a089*a050);
  a080=(a080+a089);
  a092=(a092*a050);
  a080=(a080+a092);
  a093=(a093*a071);
  a093=(a093/a065);
  a093=(a093*a055);
  a080=(a080+a093);
  a097=(a097*a050);
  a080=(a080+a097);
  a098=(a098*a063);
  a098=(a098/a065);
  a098=(a098*a055);
  a080=(a080+a098);
  a070=(a070*a080);
  a066=(a066+a070);
  a070=(2.*a067);
  a080=(a070*a100);
  a080=(a080/a073);
  a098=(a067/a078);
  a080=(a080-a098);
  a080=(a066*a080);
  a074=(a074+a080);
  a080=(a259*a074);
  a098=(a080*a117);
  a297=(a297+a098);
  a098=(a043*a081);
  a098=(a098/a078);
  a081=(a100*a081);
  a081=(2.*a081);
  a081=(a081/a073);
  a098=(a098+a081);
  a098=(a066*a098);
  a070=(a070*a112);
  a070=(a070*a100);
  a070=(a070/a073);
  a098=(a098+a070);
  a070=(a259*a098);
  a100=(a070*a110);
  a297=(a297+a100);
  a100=arg[4]? arg[4][11] : 0;
  a259=(a259*a100);
  a081=(a259*a110);
  a297=(a297+a081);
  a081=(a029*a102);
  a097=(a043*a067);
  a097=(a097/a078);
  a067=(a076*a067);
  a067=(2.*a067);
  a067=(a067/a073);
  a097=(a097+a067);
  a112=(a112*a097);
  a046=(a046*a066);
  a046=(a046*a076);
  a046=(a046/a073);
  a112=(a112+a046);
  a046=(a081*a112);
  a073=(a046*a244);
  a297=(a297-a073);
  a073=(a081*a074);
  a076=(a073*a243);
  a297=(a297-a076);
  a076=arg[4]? arg[4][10] : 0;
  a081=(a081*a076);
  a066=(a081*a244);
  a297=(a297-a066);
  a066=(a029*a074);
  a066=(a066*a035);
  a097=(a066*a117);
  a297=(a297+a097);
  a097=(a029*a098);
  a097=(a097*a035);
  a067=(a097*a110);
  a297=(a297+a067);
  a029=(a029*a100);
  a029=(a029*a035);
  a067=(a029*a110);
  a297=(a297+a067);
  a067=(a030*a102);
  a078=(a067*a074);
  a093=(a078*a117);
  a297=(a297-a093);
  a093=(a067*a098);
  a092=(a093*a110);
  a297=(a297-a092);
  a067=(a067*a100);
  a092=(a067*a110);
  a297=(a297-a092);
  a092=(a030*a103);
  a089=(a092*a112);
  a086=(a089*a244);
  a297=(a297+a086);
  a086=(a092*a074);
  a084=(a086*a243);
  a297=(a297+a084);
  a092=(a092*a076);
  a084=(a092*a244);
  a297=(a297+a084);
  a084=(a030*a112);
  a084=(a084*a035);
  a194=(a084*a244);
  a297=(a297+a194);
  a194=(a030*a074);
  a194=(a194*a035);
  a095=(a194*a243);
  a297=(a297+a095);
  a030=(a030*a076);
  a030=(a030*a035);
  a095=(a030*a244);
  a297=(a297+a095);
  a080=(a080*a244);
  a297=(a297-a080);
  a070=(a070*a243);
  a297=(a297-a070);
  a259=(a259*a243);
  a297=(a297-a259);
  a046=(a046*a117);
  a297=(a297+a046);
  a073=(a073*a110);
  a297=(a297+a073);
  a081=(a081*a117);
  a297=(a297+a081);
  a066=(a066*a244);
  a297=(a297-a066);
  a097=(a097*a243);
  a297=(a297-a097);
  a029=(a029*a243);
  a297=(a297-a029);
  a078=(a078*a244);
  a297=(a297+a078);
  a093=(a093*a243);
  a297=(a297+a093);
  a067=(a067*a243);
  a297=(a297+a067);
  a089=(a089*a117);
  a297=(a297-a089);
  a086=(a086*a110);
  a297=(a297-a086);
  a092=(a092*a117);
  a297=(a297-a092);
  a084=(a084*a117);
  a297=(a297-a084);
  a194=(a194*a110);
  a297=(a297-a194);
  a030=(a030*a117);
  a297=(a297-a030);
  a079=(a079*a131);
  a079=(a079*a102);
  a079=(a079*a102);
  a297=(a297+a079);
  a079=(a082*a101);
  a030=(a079*a103);
  a297=(a297+a030);
  a079=(a079*a035);
  a297=(a297+a079);
  a082=(a082*a103);
  a082=(a082*a035);
  a297=(a297+a082);
  a082=(a085*a101);
  a079=(a082*a103);
  a297=(a297+a079);
  a082=(a082*a035);
  a297=(a297+a082);
  a085=(a085*a103);
  a085=(a085*a035);
  a297=(a297+a085);
  a087=(a087*a242);
  a087=(a087*a102);
  a087=(a087*a102);
  a297=(a297+a087);
  a087=(a020*a297);
  a085=(a001*a101);
  a085=(a085*a034);
  a085=(a085/a037);
  a085=(a085*a297);
  a087=(a087+a085);
  a085=(a001*a102);
  a085=(a085*a034);
  a085=(a085/a037);
  a082=(a044*a131);
  a079=(a082*a036);
  a030=(a058*a242);
  a194=(a030*a036);
  a079=(a079+a194);
  a194=(a014*a101);
  a084=(a194*a074);
  a092=(a084*a244);
  a079=(a079+a092);
  a092=(a194*a098);
  a086=(a092*a243);
  a079=(a079+a086);
  a194=(a194*a100);
  a086=(a194*a243);
  a079=(a079+a086);
  a086=(a014*a102);
  a089=(a086*a112);
  a067=(a089*a117);
  a079=(a079-a067);
  a067=(a086*a074);
  a093=(a067*a110);
  a079=(a079-a093);
  a086=(a086*a076);
  a093=(a086*a117);
  a079=(a079-a093);
  a093=(a014*a074);
  a093=(a093*a035);
  a078=(a093*a244);
  a079=(a079+a078);
  a078=(a014*a098);
  a078=(a078*a035);
  a029=(a078*a243);
  a079=(a079+a029);
  a014=(a014*a100);
  a014=(a014*a035);
  a029=(a014*a243);
  a079=(a079+a029);
  a029=(a013*a102);
  a097=(a029*a074);
  a066=(a097*a244);
  a079=(a079-a066);
  a098=(a029*a098);
  a066=(a098*a243);
  a079=(a079-a066);
  a029=(a029*a100);
  a066=(a029*a243);
  a079=(a079-a066);
  a066=(a013*a103);
  a081=(a066*a112);
  a073=(a081*a117);
  a079=(a079+a073);
  a073=(a066*a074);
  a046=(a073*a110);
  a079=(a079+a046);
  a066=(a066*a076);
  a046=(a066*a117);
  a079=(a079+a046);
  a112=(a013*a112);
  a112=(a112*a035);
  a046=(a112*a117);
  a079=(a079+a046);
  a074=(a013*a074);
  a074=(a074*a035);
  a046=(a074*a110);
  a079=(a079+a046);
  a013=(a013*a076);
  a013=(a013*a035);
  a046=(a013*a117);
  a079=(a079+a046);
  a084=(a084*a117);
  a079=(a079-a084);
  a092=(a092*a110);
  a079=(a079-a092);
  a194=(a194*a110);
  a079=(a079-a194);
  a089=(a089*a244);
  a079=(a079+a089);
  a067=(a067*a243);
  a079=(a079+a067);
  a086=(a086*a244);
  a079=(a079+a086);
  a093=(a093*a117);
  a079=(a079-a093);
  a078=(a078*a110);
  a079=(a079-a078);
  a014=(a014*a110);
  a079=(a079-a014);
  a097=(a097*a117);
  a079=(a079+a097);
  a098=(a098*a110);
  a079=(a079+a098);
  a029=(a029*a110);
  a079=(a079+a029);
  a081=(a081*a244);
  a079=(a079-a081);
  a073=(a073*a243);
  a079=(a079-a073);
  a066=(a066*a244);
  a079=(a079-a066);
  a112=(a112*a244);
  a079=(a079-a112);
  a074=(a074*a243);
  a079=(a079-a074);
  a013=(a013*a244);
  a079=(a079-a013);
  a013=(a082*a101);
  a074=(a013*a103);
  a079=(a079+a074);
  a013=(a013*a035);
  a079=(a079+a013);
  a082=(a082*a103);
  a082=(a082*a035);
  a079=(a079+a082);
  a242=(a051*a242);
  a242=(a242*a102);
  a242=(a242*a102);
  a079=(a079+a242);
  a131=(a056*a131);
  a131=(a131*a102);
  a131=(a131*a102);
  a079=(a079+a131);
  a101=(a030*a101);
  a131=(a101*a103);
  a079=(a079+a131);
  a101=(a101*a035);
  a079=(a079+a101);
  a030=(a030*a103);
  a030=(a030*a035);
  a079=(a079+a030);
  a030=(a085*a079);
  a087=(a087-a030);
  a087=(a000*a087);
  a087=(a087+a146);
  a146=arg[4]? arg[4][19] : 0;
  a255=(a255*a146);
  a030=arg[4]? arg[4][14] : 0;
  a101=arg[3]? arg[3][3] : 0;
  a131=casadi_sq(a087);
  a020=(a020*a079);
  a085=(a085*a297);
  a020=(a020-a085);
  a103=(a001*a103);
  a103=(a103*a034);
  a103=(a103/a037);
  a103=(a103*a079);
  a020=(a020+a103);
  a020=(a000*a020);
  a020=(a020+a267);
  a267=casadi_sq(a020);
  a131=(a131+a267);
  a131=sqrt(a131);
  a131=(a101*a131);
  a030=(a030+a131);
  a255=(a255*a030);
  a131=0.;
  a267=arg[4]? arg[4][18] : 0;
  a131=(a131<a267);
  a103=(a208*a252);
  a202=(a202+a103);
  a103=arg[3]? arg[3][4] : 0;
  a103=(a169*a103);
  a202=(a202+a103);
  a079=casadi_fabs(a202);
  a267=(a267+a079);
  a267=(a202/a267);
  a267=(a131?a267:0);
  a131=(!a131);
  a079=casadi_sign(a202);
  a131=(a131?a079:0);
  a267=(a267+a131);
  a255=(a255*a267);
  a087=(a087-a255);
  if (res[0]!=0) res[0][0]=a087;
  a156=(a156*a146);
  a156=(a156*a030);
  a156=(a156*a267);
  a020=(a020-a156);
  if (res[0]!=0) res[0][1]=a020;
  a108=(a006+a108);
  a113=(a108-a113);
  a113=(a113+a120);
  a113=(a113+a123);
  a113=(a113+a246);
  a120=(a124*a127);
  a020=(a120*a247);
  a113=(a113+a020);
  a020=(a120*a248);
  a113=(a113+a020);
  a113=(a113-a135);
  a113=(a113-a250);
  a124=(a124*a138);
  a020=(a124*a244);
  a156=(a020*a141);
  a113=(a113-a156);
  a156=(a124*a243);
  a267=(a156*a144);
  a113=(a113-a267);
  a267=(a105*a113);
  a030=(a124*a121);
  a254=(a254+a030);
  a254=(a254+a161);
  a087=(a159*a248);
  a254=(a254+a087);
  a087=cos(a053);
  a255=(a106*a087);
  a131=sin(a049);
  a255=(a255*a131);
  a254=(a254-a255);
  a245=(a245*a011);
  a254=(a254-a245);
  a079=(a134*a087);
  a079=(a079*a131);
  a254=(a254+a079);
  a020=(a020*a127);
  a254=(a254-a020);
  a020=(a249*a243);
  a037=(a020*a144);
  a254=(a254-a037);
  a037=(a016*a007);
  a037=(a037*a009);
  a037=(a037*a010);
  a085=(a037*a011);
  a297=(a085*a257);
  a254=(a254+a297);
  a297=(a038*a254);
  a267=(a267+a297);
  a249=(a249*a011);
  a258=(a258+a249);
  a258=(a258+a160);
  a297=(a181*a247);
  a258=(a258+a297);
  a049=cos(a049);
  a297=(a106*a049);
  a297=(a297*a087);
  a258=(a258-a297);
  a258=(a258-a147);
  a147=(a124*a114);
  a258=(a258-a147);
  a102=(a134*a049);
  a102=(a102*a087);
  a258=(a258+a102);
  a156=(a156*a127);
  a258=(a258-a156);
  a020=(a020*a141);
  a258=(a258-a020);
  a020=(a085*a251);
  a258=(a258+a020);
  a020=(a005*a258);
  a267=(a267+a020);
  a020=(a196*a087);
  a020=(a020*a131);
  a189=(a189+a020);
  a156=(a249*a141);
  a189=(a189+a156);
  a156=(a245*a144);
  a189=(a189+a156);
  a156=(a199*a049);
  a156=(a156*a087);
  a189=(a189-a156);
  a242=(a147*a141);
  a189=(a189-a242);
  a082=(a030*a144);
  a189=(a189-a082);
  a013=(a134*a141);
  a074=(a013*a049);
  a074=(a074*a087);
  a189=(a189+a074);
  a112=(a134*a144);
  a066=(a112*a087);
  a066=(a066*a131);
  a189=(a189-a066);
  a073=(a188*a189);
  a267=(a267+a073);
  a073=(a196*a107);
  a032=(a073-a032);
  a031=(a031*a138);
  a081=(a031*a243);
  a032=(a032+a081);
  a210=(a210*a138);
  a081=(a210*a243);
  a032=(a032+a081);
  a032=(a032+a213);
  a032=(a032+a174);
  a032=(a032+a215);
  a032=(a032+a216);
  a217=(a217*a138);
  a213=(a217*a243);
  a032=(a032-a213);
  a213=(a220*a049);
  a213=(a213*a087);
  a032=(a032+a213);
  a081=(a147*a127);
  a032=(a032+a081);
  a029=(a246*a144);
  a032=(a032+a029);
  a112=(a112*a107);
  a032=(a032-a112);
  a249=(a249*a127);
  a032=(a032-a249);
  a249=(a250*a144);
  a032=(a032-a249);
  a249=(a134*a127);
  a029=(a249*a049);
  a029=(a029*a087);
  a032=(a032-a029);
  a098=(a001*a007);
  a098=(a098*a009);
  a098=(a098*a010);
  a097=(a098*a011);
  a097=(a097*a018);
  a251=(a097*a251);
  a032=(a032+a251);
  a251=(a015*a032);
  a267=(a267+a251);
  a251=(a217*a244);
  a023=(a023+a251);
  a023=(a023+a230);
  a023=(a023+a153);
  a023=(a023+a232);
  a230=(a199*a107);
  a023=(a023-a230);
  a021=(a021*a138);
  a251=(a021*a244);
  a023=(a023-a251);
  a251=(a210*a244);
  a023=(a023-a251);
  a251=(a178*a114);
  a023=(a023-a251);
  a013=(a013*a107);
  a023=(a023+a013);
  a014=(a030*a127);
  a023=(a023+a014);
  a250=(a250*a141);
  a023=(a023+a250);
  a250=(a220*a087);
  a250=(a250*a131);
  a023=(a023-a250);
  a245=(a245*a127);
  a023=(a023-a245);
  a246=(a246*a141);
  a023=(a023-a246);
  a249=(a249*a087);
  a249=(a249*a131);
  a023=(a023+a249);
  a246=(a085*a018);
  a257=(a246*a257);
  a023=(a023+a257);
  a257=(a040*a023);
  a267=(a267+a257);
  a257=(a098*a012);
  a006=(a006+a257);
  a257=(a005*a006);
  a245=(a037*a018);
  a078=(a245*a012);
  a078=(a078-a022);
  a093=(a015*a078);
  a257=(a257+a093);
  a257=(a004*a257);
  a257=(a257-a024);
  a024=(a043*a257);
  a093=(a024*a045);
  a086=(a093*a047);
  a086=(a086*a049);
  a067=(a041*a006);
  a078=(a042*a078);
  a067=(a067+a078);
  a067=(a004*a067);
  a078=(a043*a067);
  a089=(a078*a045);
  a194=(a089*a053);
  a092=(a194*a131);
  a086=(a086+a092);
  a092=(2.*a257);
  a084=(a092*a045);
  a046=(a084*a053);
  a046=(a046*a049);
  a086=(a086+a046);
  a046=(2.*a067);
  a259=(a046*a045);
  a070=(a259*a047);
  a080=(a070*a131);
  a086=(a086+a080);
  a080=(a024*a061);
  a095=(a080*a063);
  a204=(a095/a087);
  a083=(a204*a131);
  a086=(a086+a083);
  a083=(a078*a061);
  a099=(a083*a063);
  a096=(a099/a087);
  a096=(a096*a049);
  a086=(a086+a096);
  a096=(a092*a061);
  a094=(a096*a071);
  a091=(a094/a087);
  a090=(a091*a131);
  a086=(a086+a090);
  a090=(a046*a061);
  a088=(a090*a071);
  a130=(a088/a087);
  a130=(a130*a049);
  a086=(a086+a130);
  a130=casadi_sq(a086);
  a240=(a233+a130);
  a060=(a038*a006);
  a098=(a098*a018);
  a057=(a098*a012);
  a057=(a022+a057);
  a054=(a040*a057);
  a060=(a060+a054);
  a060=(a004*a060);
  a054=(a043*a060);
  a052=(a054*a045);
  a075=(a052*a047);
  a075=(a075*a049);
  a006=(a025*a006);
  a057=(a027*a057);
  a006=(a006+a057);
  a006=(a004*a006);
  a057=(a003/a033);
  a006=(a006+a057);
  a057=(a043*a006);
  a072=(a057*a045);
  a069=(a072*a053);
  a064=(a069*a131);
  a075=(a075+a064);
  a064=(2.*a060);
  a062=(a064*a045);
  a059=(a062*a053);
  a059=(a059*a049);
  a075=(a075+a059);
  a059=(2.*a006);
  a241=(a059*a045);
  a019=(a241*a047);
  a268=(a019*a131);
  a075=(a075+a268);
  a268=(a054*a061);
  a239=(a268*a063);
  a238=(a239/a087);
  a237=(a238*a131);
  a075=(a075+a237);
  a237=(a057*a061);
  a203=(a237*a063);
  a228=(a203/a087);
  a228=(a228*a049);
  a075=(a075+a228);
  a228=(a064*a061);
  a028=(a228*a071);
  a226=(a028/a087);
  a225=(a226*a131);
  a075=(a075+a225);
  a225=(a059*a061);
  a205=(a225*a071);
  a224=(a205/a087);
  a224=(a224*a049);
  a075=(a075+a224);
  a224=casadi_sq(a075);
  a240=(a240+a224);
  a223=(a086/a240);
  a221=(a043*a045);
  a017=casadi_sq(a172);
  a017=(a221*a017);
  a294=(a045*a172);
  a143=(a043*a053);
  a186=(2.*a047);
  a143=(a143+a186);
  a294=(a294*a143);
  a143=(a043*a047);
  a186=(2.*a053);
  a143=(a143+a186);
  a143=(a045*a143);
  a186=(a244*a049);
  a185=(a243*a131);
  a186=(a186-a185);
  a186=(a143*a186);
  a186=(a294+a186);
  a185=(a061*a201);
  a183=(a043*a071);
  a182=(2.*a063);
  a183=(a183+a182);
  a185=(a185*a183);
  a186=(a186+a185);
  a183=(a043*a063);
  a182=(2.*a071);
  a183=(a183+a182);
  a183=(a061*a183);
  a182=(a244/a087);
  a182=(a182*a131);
  a177=(a243/a087);
  a177=(a177*a049);
  a182=(a182+a177);
  a182=(a183*a182);
  a186=(a186+a182);
  a186=(a208*a186);
  a182=(a053-a047);
  a182=casadi_sq(a182);
  a177=(a045*a182);
  a176=(a071-a063);
  a176=casadi_sq(a176);
  a173=(a061*a176);
  a177=(a177+a173);
  a169=(a169*a177);
  a186=(a186+a169);
  a186=(a017-a186);
  a173=(a043*a061);
  a171=casadi_sq(a201);
  a171=(a173*a171);
  a186=(a186+a171);
  a165=(a221*a047);
  a164=(a165*a265);
  a186=(a186+a164);
  a163=(a221*a247);
  a162=casadi_sq(a049);
  a163=(a163*a162);
  a186=(a186+a163);
  a163=(a221*a248);
  a155=casadi_sq(a131);
  a163=(a163*a155);
  a186=(a186+a163);
  a163=(a173*a063);
  a154=(a163*a271);
  a186=(a186+a154);
  a152=(2.*a045);
  a148=(a152*a053);
  a149=(a148*a265);
  a186=(a186+a149);
  a292=(2.*a061);
  a293=(a292*a071);
  a290=(a293*a271);
  a186=(a186+a290);
  a222=(a279*a045);
  a207=(a222*a243);
  a207=(a207*a172);
  a207=(a207*a131);
  a186=(a186+a207);
  a207=(a043*a267);
  a253=(a207*a045);
  a253=(a253*a053);
  a253=(a253*a049);
  a186=(a186+a253);
  a113=(a283*a113);
  a254=(a025*a254);
  a113=(a113+a254);
  a258=(a041*a258);
  a113=(a113+a258);
  a189=(a180*a189);
  a113=(a113+a189);
  a032=(a042*a032);
  a113=(a113+a032);
  a023=(a027*a023);
  a113=(a113+a023);
  a023=(a043*a113);
  a032=(a023*a045);
  a032=(a032*a047);
  a032=(a032*a131);
  a186=(a186+a032);
  a032=(a173*a247);
  a189=casadi_sq(a087);
  a032=(a032/a189);
  a032=(a032*a155);
  a186=(a186+a032);
  a032=(a173*a248);
  a032=(a032*a162);
  a032=(a032/a189);
  a186=(a186+a032);
  a032=(2.*a267);
  a258=(a032*a045);
  a258=(a258*a047);
  a258=(a258*a049);
  a186=(a186+a258);
  a258=(2.*a113);
  a254=(a258*a045);
  a254=(a254*a053);
  a254=(a254*a131);
  a186=(a186+a254);
  a254=(a284*a045);
  a253=(a254*a244);
  a236=(a253*a172);
  a236=(a236*a049);
  a186=(a186+a236);
  a207=(a207*a061);
  a207=(a207*a071);
  a207=(a207/a087);
  a207=(a207*a131);
  a186=(a186+a207);
  a023=(a023*a061);
  a023=(a023*a071);
  a023=(a023/a087);
  a023=(a023*a049);
  a186=(a186+a023);
  a023=(a221*a138);
  a207=(a023*a244);
  a207=(a207*a047);
  a207=(a207*a131);
  a186=(a186+a207);
  a207=(a023*a243);
  a207=(a207*a047);
  a207=(a207*a049);
  a186=(a186+a207);
  a207=(a165*a247);
  a207=(a207*a155);
  a236=tan(a053);
  a207=(a207*a236);
  a186=(a186+a207);
  a207=(a165*a248);
  a207=(a207*a162);
  a207=(a207*a236);
  a186=(a186+a207);
  a032=(a032*a061);
  a032=(a032*a063);
  a032=(a032/a087);
  a032=(a032*a131);
  a186=(a186+a032);
  a258=(a258*a061);
  a258=(a258*a063);
  a258=(a258/a087);
  a258=(a258*a049);
  a186=(a186+a258);
  a258=(a152*a138);
  a032=(a258*a244);
  a032=(a032*a053);
  a032=(a032*a131);
  a186=(a186+a032);
  a032=(a258*a243);
  a032=(a032*a053);
  a032=(a032*a049);
  a186=(a186+a032);
  a032=(a148*a247);
  a032=(a032*a155);
  a032=(a032*a236);
  a186=(a186+a032);
  a032=(a148*a248);
  a032=(a032*a162);
  a032=(a032*a236);
  a186=(a186+a032);
  a253=(a253*a243);
  a032=(a253*a049);
  a032=(a032*a131);
  a186=(a186+a032);
  a284=(a284*a061);
  a284=(a284*a201);
  a032=(a284*a244);
  a032=(a032/a087);
  a032=(a032*a131);
  a186=(a186+a032);
  a032=(a284*a243);
  a032=(a032/a087);
  a032=(a032*a049);
  a186=(a186+a032);
  a279=(a279*a061);
  a032=(a279*a244);
  a032=(a032*a243);
  a032=(a032/a189);
  a032=(a032*a049);
  a032=(a032*a131);
  a186=(a186+a032);
  a032=(a173*a138);
  a207=(a032*a071);
  a111=(a207*a244);
  a111=(a111/a087);
  a111=(a111*a049);
  a186=(a186+a111);
  a032=(a032*a063);
  a111=(a032*a243);
  a111=(a111/a087);
  a111=(a111*a131);
  a186=(a186+a111);
  a111=(a292*a138);
  a272=(a111*a071);
  a197=(a272*a243);
  a197=(a197/a087);
  a197=(a197*a131);
  a186=(a186+a197);
  a111=(a111*a063);
  a197=(a111*a244);
  a197=(a197/a087);
  a197=(a197*a049);
  a186=(a186+a197);
  a197=(a222*a244);
  a197=(a197*a243);
  a197=(a197*a047);
  a197=(a197*a049);
  a197=(a197*a131);
  a197=(a197*a236);
  a186=(a186+a197);
  a197=(a173*a071);
  a260=(a197*a244);
  a260=(a260*a243);
  a260=(a260*a162);
  a151=(a260/a087);
  a151=(a151*a236);
  a186=(a186+a151);
  a260=(a260/a189);
  a260=(a260*a107);
  a186=(a186+a260);
  a260=(a197*a247);
  a151=(a260/a087);
  a151=(a151*a049);
  a151=(a151*a131);
  a151=(a151*a236);
  a186=(a186+a151);
  a260=(a260/a189);
  a260=(a260*a049);
  a260=(a260*a131);
  a260=(a260*a107);
  a186=(a186+a260);
  a260=(a163*a244);
  a260=(a260*a243);
  a151=(a260/a087);
  a151=(a151*a155);
  a151=(a151*a236);
  a186=(a186+a151);
  a260=(a260/a189);
  a260=(a260*a155);
  a260=(a260*a107);
  a186=(a186+a260);
  a260=(a163*a248);
  a151=(a260/a087);
  a151=(a151*a049);
  a151=(a151*a131);
  a151=(a151*a236);
  a186=(a186+a151);
  a260=(a260/a189);
  a260=(a260*a049);
  a260=(a260*a131);
  a260=(a260*a107);
  a186=(a186+a260);
  a260=(a293*a244);
  a260=(a260*a243);
  a151=(a260/a087);
  a151=(a151*a155);
  a151=(a151*a236);
  a186=(a186+a151);
  a260=(a260/a189);
  a260=(a260*a155);
  a260=(a260*a107);
  a186=(a186+a260);
  a248=(a293*a248);
  a260=(a248/a087);
  a260=(a260*a049);
  a260=(a260*a131);
  a260=(a260*a236);
  a186=(a186+a260);
  a248=(a248/a189);
  a248=(a248*a049);
  a248=(a248*a131);
  a248=(a248*a107);
  a186=(a186+a248);
  a292=(a292*a063);
  a248=(a292*a244);
  a248=(a248*a243);
  a248=(a248*a162);
  a260=(a248/a087);
  a260=(a260*a236);
  a186=(a186+a260);
  a248=(a248/a189);
  a248=(a248*a107);
  a186=(a186+a248);
  a247=(a292*a247);
  a248=(a247/a087);
  a248=(a248*a049);
  a248=(a248*a131);
  a248=(a248*a236);
  a186=(a186+a248);
  a247=(a247/a189);
  a247=(a247*a049);
  a247=(a247*a131);
  a247=(a247*a107);
  a186=(a186+a247);
  a253=(a253*a053);
  a253=(a253*a049);
  a253=(a253*a131);
  a253=(a253*a236);
  a186=(a186+a253);
  a253=(a223*a186);
  a253=casadi_fmax(a235,a253);
  a253=casadi_fmin(a256,a253);
  a247=(a257*a253);
  a248=(a267+a247);
  a240=(a075/a240);
  a186=(a240*a186);
  a186=casadi_fmax(a235,a186);
  a186=casadi_fmin(a256,a186);
  a260=(a060*a186);
  a248=(a248+a260);
  if (res[1]!=0) res[1][0]=a248;
  a253=(a067*a253);
  a248=(a113+a253);
  a186=(a006*a186);
  a248=(a248+a186);
  if (res[1]!=0) res[1][1]=a248;
  a248=arg[4]? arg[4][5] : 0;
  a151=arg[4]? arg[4][6] : 0;
  a151=(a151+a182);
  a151=(a151+a176);
  a248=(a248/a151);
  a248=(a248-a233);
  if (res[1]!=0) res[1][2]=a248;
  a248=arg[4]? arg[4][17] : 0;
  a151=arg[4]? arg[4][16] : 0;
  a248=(a248*a151);
  a151=(a257*a006);
  a176=(a151*a036);
  a182=(a060*a067);
  a266=(a182*a036);
  a176=(a176-a266);
  a077=(a077+a130);
  a077=(a077+a224);
  a266=(a130/a077);
  a266=(a002-a266);
  a263=(a151*a266);
  a118=(a224/a077);
  a002=(a002-a118);
  a118=(a263*a002);
  a176=(a176+a118);
  a263=(a263*a035);
  a176=(a176+a263);
  a263=(a151*a002);
  a263=(a263*a035);
  a176=(a176+a263);
  a263=(a086*a075);
  a263=(a263/a077);
  a118=(a182*a263);
  a118=(a118*a263);
  a176=(a176+a118);
  a151=(a151*a263);
  a151=(a151*a263);
  a176=(a176-a151);
  a151=(a182*a266);
  a118=(a151*a002);
  a176=(a176-a118);
  a151=(a151*a035);
  a176=(a176-a151);
  a182=(a182*a002);
  a182=(a182*a035);
  a176=(a176-a182);
  a182=(a001/a176);
  a182=(a182*a104);
  a108=(a108-a115);
  a108=(a108+a122);
  a108=(a108+a123);
  a108=(a108+a126);
  a123=(a120*a129);
  a108=(a108+a123);
  a120=(a120*a132);
  a108=(a108+a120);
  a108=(a108-a135);
  a108=(a108-a137);
  a122=(a124*a117);
  a115=(a122*a141);
  a108=(a108-a115);
  a124=(a124*a110);
  a104=(a124*a144);
  a108=(a108-a104);
  a151=(a105*a108);
  a118=(a150+a030);
  a118=(a118+a161);
  a261=(a159*a132);
  a118=(a118+a261);
  a118=(a118-a255);
  a195=(a125*a011);
  a118=(a118-a195);
  a118=(a118+a079);
  a122=(a122*a127);
  a118=(a118-a122);
  a200=(a136*a110);
  a206=(a200*a144);
  a118=(a118-a206);
  a300=(a085*a170);
  a118=(a118+a300);
  a300=(a038*a118);
  a151=(a151+a300);
  a300=(a136*a011);
  a301=(a175+a300);
  a301=(a301+a160);
  a302=(a181*a129);
  a301=(a301+a302);
  a301=(a301-a297);
  a301=(a301-a184);
  a301=(a301-a147);
  a301=(a301+a102);
  a124=(a124*a127);
  a301=(a301-a124);
  a200=(a200*a141);
  a301=(a301-a200);
  a085=(a085*a187);
  a301=(a301+a085);
  a085=(a005*a301);
  a151=(a151+a085);
  a020=(a192+a020);
  a085=(a300*a141);
  a020=(a020+a085);
  a085=(a195*a144);
  a020=(a020+a085);
  a020=(a020-a156);
  a020=(a020-a242);
  a020=(a020-a082);
  a020=(a020+a074);
  a020=(a020-a066);
  a066=(a188*a020);
  a151=(a151+a066);
  a073=(a073-a193);
  a031=(a031*a110);
  a073=(a073+a031);
  a031=(a210*a110);
  a073=(a073+a031);
  a073=(a073+a214);
  a073=(a073+a174);
  a073=(a073+a215);
  a073=(a073+a216);
  a031=(a217*a110);
  a073=(a073-a031);
  a031=(a073+a213);
  a031=(a031+a081);
  a066=(a126*a144);
  a031=(a031+a066);
  a031=(a031-a112);
  a074=(a300*a127);
  a031=(a031-a074);
  a082=(a137*a144);
  a031=(a031-a082);
  a031=(a031-a029);
  a097=(a097*a187);
  a031=(a031+a097);
  a097=(a015*a031);
  a151=(a151+a097);
  a217=(a217*a117);
  a217=(a190+a217);
  a217=(a217+a231);
  a217=(a217+a153);
  a217=(a217+a232);
  a217=(a217-a230);
  a021=(a021*a117);
  a217=(a217-a021);
  a210=(a210*a117);
  a217=(a217-a210);
  a217=(a217-a251);
  a251=(a217+a013);
  a251=(a251+a014);
  a210=(a137*a141);
  a251=(a251+a210);
  a251=(a251-a250);
  a021=(a195*a127);
  a251=(a251-a021);
  a230=(a126*a141);
  a251=(a251-a230);
  a251=(a251+a249);
  a246=(a246*a170);
  a251=(a251+a246);
  a246=(a040*a251);
  a151=(a151+a246);
  a267=(a151-a267);
  a246=(a117*a049);
  a097=(a110*a131);
  a246=(a246-a097);
  a143=(a143*a246);
  a294=(a294+a143);
  a294=(a294+a185);
  a185=(a117/a087);
  a185=(a185*a131);
  a143=(a110/a087);
  a143=(a143*a049);
  a185=(a185+a143);
  a183=(a183*a185);
  a294=(a294+a183);
  a183=(a208*a294);
  a183=(a183+a169);
  a017=(a017-a183);
  a017=(a017+a171);
  a017=(a017+a164);
  a164=(a221*a129);
  a164=(a164*a162);
  a017=(a017+a164);
  a164=(a221*a132);
  a164=(a164*a155);
  a017=(a017+a164);
  a017=(a017+a154);
  a017=(a017+a149);
  a017=(a017+a290);
  a290=(a222*a110);
  a290=(a290*a172);
  a290=(a290*a131);
  a017=(a017+a290);
  a290=(a043*a151);
  a149=(a290*a045);
  a149=(a149*a053);
  a149=(a149*a049);
  a017=(a017+a149);
  a108=(a283*a108);
  a118=(a025*a118);
  a108=(a108+a118);
  a301=(a041*a301);
  a108=(a108+a301);
  a301=(a180*a020);
  a108=(a108+a301);
  a031=(a042*a031);
  a108=(a108+a031);
  a251=(a027*a251);
  a108=(a108+a251);
  a251=(a043*a108);
  a031=(a251*a045);
  a031=(a031*a047);
  a031=(a031*a131);
  a017=(a017+a031);
  a031=(a173*a129);
  a031=(a031/a189);
  a031=(a031*a155);
  a017=(a017+a031);
  a173=(a173*a132);
  a173=(a173*a162);
  a173=(a173/a189);
  a017=(a017+a173);
  a151=(2.*a151);
  a173=(a151*a045);
  a173=(a173*a047);
  a173=(a173*a049);
  a017=(a017+a173);
  a173=(2.*a108);
  a031=(a173*a045);
  a031=(a031*a053);
  a031=(a031*a131);
  a017=(a017+a031);
  a254=(a254*a117);
  a031=(a254*a172);
  a031=(a031*a049);
  a017=(a017+a031);
  a290=(a290*a061);
  a290=(a290*a071);
  a290=(a290/a087);
  a290=(a290*a131);
  a017=(a017+a290);
  a251=(a251*a061);
  a251=(a251*a071);
  a251=(a251/a087);
  a251=(a251*a049);
  a017=(a017+a251);
  a251=(a023*a117);
  a251=(a251*a047);
  a251=(a251*a131);
  a017=(a017+a251);
  a023=(a023*a110);
  a023=(a023*a047);
  a023=(a023*a049);
  a017=(a017+a023);
  a023=(a165*a129);
  a023=(a023*a155);
  a023=(a023*a236);
  a017=(a017+a023);
  a023=(a165*a132);
  a023=(a023*a162);
  a023=(a023*a236);
  a017=(a017+a023);
  a151=(a151*a061);
  a151=(a151*a063);
  a151=(a151/a087);
  a151=(a151*a131);
  a017=(a017+a151);
  a173=(a173*a061);
  a173=(a173*a063);
  a173=(a173/a087);
  a173=(a173*a049);
  a017=(a017+a173);
  a173=(a258*a117);
  a173=(a173*a053);
  a173=(a173*a131);
  a017=(a017+a173);
  a258=(a258*a110);
  a258=(a258*a053);
  a258=(a258*a049);
  a017=(a017+a258);
  a258=(a148*a129);
  a258=(a258*a155);
  a258=(a258*a236);
  a017=(a017+a258);
  a258=(a148*a132);
  a258=(a258*a162);
  a258=(a258*a236);
  a017=(a017+a258);
  a254=(a254*a110);
  a258=(a254*a049);
  a258=(a258*a131);
  a017=(a017+a258);
  a258=(a284*a117);
  a258=(a258/a087);
  a258=(a258*a131);
  a017=(a017+a258);
  a284=(a284*a110);
  a284=(a284/a087);
  a284=(a284*a049);
  a017=(a017+a284);
  a279=(a279*a117);
  a279=(a279*a110);
  a279=(a279/a189);
  a279=(a279*a049);
  a279=(a279*a131);
  a017=(a017+a279);
  a207=(a207*a117);
  a207=(a207/a087);
  a207=(a207*a049);
  a017=(a017+a207);
  a032=(a032*a110);
  a032=(a032/a087);
  a032=(a032*a131);
  a017=(a017+a032);
  a272=(a272*a110);
  a272=(a272/a087);
  a272=(a272*a131);
  a017=(a017+a272);
  a111=(a111*a117);
  a111=(a111/a087);
  a111=(a111*a049);
  a017=(a017+a111);
  a222=(a222*a117);
  a222=(a222*a110);
  a222=(a222*a047);
  a222=(a222*a049);
  a222=(a222*a131);
  a222=(a222*a236);
  a017=(a017+a222);
  a222=(a197*a117);
  a222=(a222*a110);
  a222=(a222*a162);
  a111=(a222/a087);
  a111=(a111*a236);
  a017=(a017+a111);
  a222=(a222/a189);
  a222=(a222*a107);
  a017=(a017+a222);
  a197=(a197*a129);
  a222=(a197/a087);
  a222=(a222*a049);
  a222=(a222*a131);
  a222=(a222*a236);
  a017=(a017+a222);
  a197=(a197/a189);
  a197=(a197*a049);
  a197=(a197*a131);
  a197=(a197*a107);
  a017=(a017+a197);
  a197=(a163*a117);
  a197=(a197*a110);
  a222=(a197/a087);
  a222=(a222*a155);
  a222=(a222*a236);
  a017=(a017+a222);
  a197=(a197/a189);
  a197=(a197*a155);
  a197=(a197*a107);
  a017=(a017+a197);
  a197=(a163*a132);
  a222=(a197/a087);
  a222=(a222*a049);
  a222=(a222*a131);
  a222=(a222*a236);
  a017=(a017+a222);
  a197=(a197/a189);
  a197=(a197*a049);
  a197=(a197*a131);
  a197=(a197*a107);
  a017=(a017+a197);
  a197=(a293*a117);
  a197=(a197*a110);
  a222=(a197/a087);
  a222=(a222*a155);
  a222=(a222*a236);
  a017=(a017+a222);
  a197=(a197/a189);
  a197=(a197*a155);
  a197=(a197*a107);
  a017=(a017+a197);
  a132=(a293*a132);
  a197=(a132/a087);
  a197=(a197*a049);
  a197=(a197*a131);
  a197=(a197*a236);
  a017=(a017+a197);
  a132=(a132/a189);
  a132=(a132*a049);
  a132=(a132*a131);
  a132=(a132*a107);
  a017=(a017+a132);
  a132=(a292*a117);
  a132=(a132*a110);
  a132=(a132*a162);
  a162=(a132/a087);
  a162=(a162*a236);
  a017=(a017+a162);
  a132=(a132/a189);
  a132=(a132*a107);
  a017=(a017+a132);
  a292=(a292*a129);
  a129=(a292/a087);
  a129=(a129*a049);
  a129=(a129*a131);
  a129=(a129*a236);
  a017=(a017+a129);
  a292=(a292/a189);
  a292=(a292*a049);
  a292=(a292*a131);
  a292=(a292*a107);
  a017=(a017+a292);
  a254=(a254*a053);
  a254=(a254*a049);
  a254=(a254*a131);
  a254=(a254*a236);
  a017=(a017+a254);
  a223=(a223*a017);
  a254=casadi_fmax(a235,a223);
  a254=casadi_fmin(a256,a254);
  a292=(a257*a254);
  a267=(a267+a292);
  a240=(a240*a017);
  a235=casadi_fmax(a235,a240);
  a256=casadi_fmin(a256,a235);
  a235=(a060*a256);
  a267=(a267+a235);
  a267=(a267-a247);
  a267=(a267-a260);
  a057=(a057*a267);
  a260=(a057*a036);
  a108=(a108-a113);
  a254=(a067*a254);
  a108=(a108+a254);
  a256=(a006*a256);
  a108=(a108+a256);
  a108=(a108-a253);
  a108=(a108-a186);
  a064=(a064*a108);
  a186=(a064*a036);
  a260=(a260+a186);
  a186=(a060*a266);
  a298=(a298+a123);
  a298=(a298+a120);
  a298=(a298-a135);
  a298=(a298-a137);
  a298=(a298-a115);
  a298=(a298-a104);
  a299=(a299*a298);
  a133=(a133+a030);
  a133=(a133+a161);
  a133=(a133+a261);
  a133=(a133-a255);
  a133=(a133-a195);
  a133=(a133+a079);
  a133=(a133-a122);
  a133=(a133-a206);
  a206=(a037*a168);
  a133=(a133+a206);
  a145=(a145*a133);
  a299=(a299+a145);
  a166=(a166+a300);
  a166=(a166+a160);
  a166=(a166+a302);
  a166=(a166-a297);
  a166=(a166-a184);
  a166=(a166-a147);
  a166=(a166+a102);
  a166=(a166-a124);
  a166=(a166-a200);
  a037=(a037*a167);
  a166=(a166+a037);
  a157=(a157*a166);
  a299=(a299+a157);
  a179=(a179*a020);
  a299=(a299+a179);
  a109=(a022*a109);
  a073=(a073-a109);
  a073=(a073+a213);
  a073=(a073+a081);
  a073=(a073+a066);
  a073=(a073-a112);
  a073=(a073-a074);
  a073=(a073-a082);
  a098=(a098*a167);
  a073=(a073+a098);
  a073=(a073-a029);
  a198=(a198*a073);
  a299=(a299+a198);
  a295=(a022*a295);
  a295=(a295*a296);
  a217=(a217+a295);
  a217=(a217+a013);
  a217=(a217+a014);
  a217=(a217+a210);
  a217=(a217-a250);
  a217=(a217-a021);
  a217=(a217-a230);
  a217=(a217+a249);
  a245=(a245*a168);
  a217=(a217+a245);
  a119=(a119*a217);
  a299=(a299+a119);
  a285=(a285*a299);
  a165=(a165*a049);
  a148=(a148*a049);
  a165=(a165+a148);
  a163=(a163/a087);
  a148=(a163*a131);
  a165=(a165+a148);
  a293=(a293/a087);
  a148=(a293*a131);
  a165=(a165+a148);
  a285=(a285*a165);
  a227=(a227*a299);
  a221=(a221*a053);
  a221=(a221*a131);
  a152=(a152*a047);
  a152=(a152*a131);
  a221=(a221+a152);
  a163=(a163*a049);
  a221=(a221+a163);
  a293=(a293*a049);
  a221=(a221+a293);
  a227=(a227*a221);
  a285=(a285+a227);
  a080=(a080/a087);
  a080=(a080*a131);
  a227=(a083/a087);
  a227=(a227*a049);
  a080=(a080+a227);
  a080=(a201*a080);
  a285=(a285+a080);
  a080=(a093*a049);
  a259=(a259*a131);
  a080=(a080+a259);
  a080=(a172*a080);
  a285=(a285+a080);
  a089=(a089*a131);
  a080=(a084*a049);
  a089=(a089+a080);
  a095=(a095/a189);
  a095=(a095*a131);
  a095=(a095*a107);
  a089=(a089+a095);
  a099=(a099/a189);
  a099=(a099*a049);
  a099=(a099*a107);
  a089=(a089+a099);
  a094=(a094/a189);
  a094=(a094*a131);
  a094=(a094*a107);
  a089=(a089+a094);
  a088=(a088/a189);
  a088=(a088*a049);
  a088=(a088*a107);
  a089=(a089+a088);
  a089=(a246*a089);
  a285=(a285+a089);
  a096=(a096/a087);
  a096=(a096*a131);
  a089=(a090/a087);
  a089=(a089*a049);
  a096=(a096+a089);
  a096=(a185*a096);
  a285=(a285+a096);
  a096=(a117*a131);
  a096=(a096*a236);
  a096=(a138+a096);
  a089=(a110*a049);
  a089=(a089*a236);
  a096=(a096+a089);
  a093=(a093*a053);
  a093=(a093*a131);
  a194=(a194*a049);
  a093=(a093+a194);
  a084=(a084*a047);
  a084=(a084*a131);
  a093=(a093+a084);
  a070=(a070*a049);
  a093=(a093+a070);
  a204=(a204*a049);
  a093=(a093+a204);
  a083=(a083*a071);
  a083=(a083/a087);
  a083=(a083*a131);
  a093=(a093+a083);
  a091=(a091*a049);
  a093=(a093+a091);
  a090=(a090*a063);
  a090=(a090/a087);
  a090=(a090*a131);
  a093=(a093+a090);
  a093=(a096*a093);
  a285=(a285+a093);
  a093=(2.*a075);
  a090=(a093*a130);
  a091=casadi_sq(a077);
  a090=(a090/a091);
  a083=(a075/a077);
  a090=(a090-a083);
  a090=(a285*a090);
  a068=(a068*a299);
  a068=(a068*a165);
  a264=(a264*a299);
  a264=(a264*a221);
  a068=(a068+a264);
  a268=(a268/a087);
  a268=(a268*a131);
  a264=(a237/a087);
  a264=(a264*a049);
  a268=(a268+a264);
  a201=(a201*a268);
  a068=(a068+a201);
  a201=(a052*a049);
  a241=(a241*a131);
  a201=(a201+a241);
  a172=(a172*a201);
  a068=(a068+a172);
  a072=(a072*a131);
  a172=(a062*a049);
  a072=(a072+a172);
  a239=(a239/a189);
  a239=(a239*a131);
  a239=(a239*a107);
  a072=(a072+a239);
  a203=(a203/a189);
  a203=(a203*a049);
  a203=(a203*a107);
  a072=(a072+a203);
  a028=(a028/a189);
  a028=(a028*a131);
  a028=(a028*a107);
  a072=(a072+a028);
  a205=(a205/a189);
  a205=(a205*a049);
  a205=(a205*a107);
  a072=(a072+a205);
  a246=(a246*a072);
  a068=(a068+a246);
  a228=(a228/a087);
  a228=(a228*a131);
  a246=(a225/a087);
  a246=(a246*a049);
  a228=(a228+a246);
  a185=(a185*a228);
  a068=(a068+a185);
  a052=(a052*a053);
  a052=(a052*a131);
  a069=(a069*a049);
  a052=(a052+a069);
  a062=(a062*a047);
  a062=(a062*a131);
  a052=(a052+a062);
  a019=(a019*a049);
  a052=(a052+a019);
  a238=(a238*a049);
  a052=(a052+a238);
  a237=(a237*a071);
  a237=(a237/a087);
  a237=(a237*a131);
  a052=(a052+a237);
  a226=(a226*a049);
  a052=(a052+a226);
  a225=(a225*a063);
  a225=(a225/a087);
  a225=(a225*a131);
  a052=(a052+a225);
  a096=(a096*a052);
  a068=(a068+a096);
  a096=(2.*a086);
  a052=(a096*a224);
  a052=(a052/a091);
  a225=(a086/a077);
  a052=(a052-a225);
  a052=(a068*a052);
  a090=(a090+a052);
  a052=(a186*a090);
  a225=(a052*a117);
  a260=(a260+a225);
  a225=(a043*a075);
  a225=(a225/a077);
  a075=(a224*a075);
  a075=(2.*a075);
  a075=(a075/a091);
  a225=(a225+a075);
  a225=(a068*a225);
  a096=(a096*a285);
  a096=(a096*a224);
  a096=(a096/a091);
  a225=(a225+a096);
  a096=(a186*a225);
  a224=(a096*a110);
  a260=(a260+a224);
  a186=(a186*a100);
  a224=(a186*a110);
  a260=(a260+a224);
  a224=(a060*a263);
  a075=(a043*a086);
  a075=(a075/a077);
  a086=(a130*a086);
  a086=(2.*a086);
  a086=(a086/a091);
  a075=(a075+a086);
  a285=(a285*a075);
  a093=(a093*a068);
  a093=(a093*a130);
  a093=(a093/a091);
  a285=(a285+a093);
  a093=(a224*a285);
  a091=(a093*a244);
  a260=(a260-a091);
  a091=(a224*a090);
  a130=(a091*a243);
  a260=(a260-a130);
  a224=(a224*a076);
  a130=(a224*a244);
  a260=(a260-a130);
  a130=(a060*a090);
  a130=(a130*a035);
  a068=(a130*a117);
  a260=(a260+a068);
  a068=(a060*a225);
  a068=(a068*a035);
  a075=(a068*a110);
  a260=(a260+a075);
  a060=(a060*a100);
  a060=(a060*a035);
  a075=(a060*a110);
  a260=(a260+a075);
  a075=(a006*a263);
  a086=(a075*a090);
  a077=(a086*a117);
  a260=(a260-a077);
  a077=(a075*a225);
  a131=(a077*a110);
  a260=(a260-a131);
  a075=(a075*a100);
  a131=(a075*a110);
  a260=(a260-a131);
  a131=(a006*a002);
  a087=(a131*a285);
  a226=(a087*a244);
  a260=(a260+a226);
  a226=(a131*a090);
  a049=(a226*a243);
  a260=(a260+a049);
  a131=(a131*a076);
  a049=(a131*a244);
  a260=(a260+a049);
  a049=(a006*a285);
  a049=(a049*a035);
  a237=(a049*a244);
  a260=(a260+a237);
  a237=(a006*a090);
  a237=(a237*a035);
  a238=(a237*a243);
  a260=(a260+a238);
  a006=(a006*a076);
  a006=(a006*a035);
  a238=(a006*a244);
  a260=(a260+a238);
  a052=(a052*a244);
  a260=(a260-a052);
  a096=(a096*a243);
  a260=(a260-a096);
  a186=(a186*a243);
  a260=(a260-a186);
  a093=(a093*a117);
  a260=(a260+a093);
  a091=(a091*a110);
  a260=(a260+a091);
  a224=(a224*a117);
  a260=(a260+a224);
  a130=(a130*a244);
  a260=(a260-a130);
  a068=(a068*a243);
  a260=(a260-a068);
  a060=(a060*a243);
  a260=(a260-a060);
  a086=(a086*a244);
  a260=(a260+a086);
  a077=(a077*a243);
  a260=(a260+a077);
  a075=(a075*a243);
  a260=(a260+a075);
  a087=(a087*a117);
  a260=(a260-a087);
  a226=(a226*a110);
  a260=(a260-a226);
  a131=(a131*a117);
  a260=(a260-a131);
  a049=(a049*a117);
  a260=(a260-a049);
  a237=(a237*a110);
  a260=(a260-a237);
  a006=(a006*a117);
  a260=(a260-a006);
  a054=(a054*a108);
  a054=(a054*a263);
  a054=(a054*a263);
  a260=(a260+a054);
  a054=(a057*a266);
  a006=(a054*a002);
  a260=(a260+a006);
  a054=(a054*a035);
  a260=(a260+a054);
  a057=(a057*a002);
  a057=(a057*a035);
  a260=(a260+a057);
  a057=(a064*a266);
  a054=(a057*a002);
  a260=(a260+a054);
  a057=(a057*a035);
  a260=(a260+a057);
  a064=(a064*a002);
  a064=(a064*a035);
  a260=(a260+a064);
  a059=(a059*a267);
  a059=(a059*a263);
  a059=(a059*a263);
  a260=(a260+a059);
  a059=(a182*a260);
  a064=(a001*a266);
  a064=(a064*a034);
  a064=(a064/a176);
  a064=(a064*a260);
  a059=(a059+a064);
  a064=(a001*a263);
  a064=(a064*a034);
  a064=(a064/a176);
  a024=(a024*a108);
  a057=(a024*a036);
  a046=(a046*a267);
  a036=(a046*a036);
  a057=(a057+a036);
  a036=(a257*a266);
  a054=(a036*a090);
  a006=(a054*a244);
  a057=(a057+a006);
  a006=(a036*a225);
  a237=(a006*a243);
  a057=(a057+a237);
  a036=(a036*a100);
  a237=(a036*a243);
  a057=(a057+a237);
  a237=(a257*a263);
  a049=(a237*a285);
  a131=(a049*a117);
  a057=(a057-a131);
  a131=(a237*a090);
  a226=(a131*a110);
  a057=(a057-a226);
  a237=(a237*a076);
  a226=(a237*a117);
  a057=(a057-a226);
  a226=(a257*a090);
  a226=(a226*a035);
  a087=(a226*a244);
  a057=(a057+a087);
  a087=(a257*a225);
  a087=(a087*a035);
  a075=(a087*a243);
  a057=(a057+a075);
  a257=(a257*a100);
  a257=(a257*a035);
  a075=(a257*a243);
  a057=(a057+a075);
  a075=(a067*a263);
  a077=(a075*a090);
  a086=(a077*a244);
  a057=(a057-a086);
  a225=(a075*a225);
  a086=(a225*a243);
  a057=(a057-a086);
  a075=(a075*a100);
  a100=(a075*a243);
  a057=(a057-a100);
  a100=(a067*a002);
  a086=(a100*a285);
  a060=(a086*a117);
  a057=(a057+a060);
  a060=(a100*a090);
  a068=(a060*a110);
  a057=(a057+a068);
  a100=(a100*a076);
  a068=(a100*a117);
  a057=(a057+a068);
  a285=(a067*a285);
  a285=(a285*a035);
  a068=(a285*a117);
  a057=(a057+a068);
  a090=(a067*a090);
  a090=(a090*a035);
  a068=(a090*a110);
  a057=(a057+a068);
  a067=(a067*a076);
  a067=(a067*a035);
  a076=(a067*a117);
  a057=(a057+a076);
  a054=(a054*a117);
  a057=(a057-a054);
  a006=(a006*a110);
  a057=(a057-a006);
  a036=(a036*a110);
  a057=(a057-a036);
  a049=(a049*a244);
  a057=(a057+a049);
  a131=(a131*a243);
  a057=(a057+a131);
  a237=(a237*a244);
  a057=(a057+a237);
  a226=(a226*a117);
  a057=(a057-a226);
  a087=(a087*a110);
  a057=(a057-a087);
  a257=(a257*a110);
  a057=(a057-a257);
  a077=(a077*a117);
  a057=(a057+a077);
  a225=(a225*a110);
  a057=(a057+a225);
  a075=(a075*a110);
  a057=(a057+a075);
  a086=(a086*a244);
  a057=(a057-a086);
  a060=(a060*a243);
  a057=(a057-a060);
  a100=(a100*a244);
  a057=(a057-a100);
  a285=(a285*a244);
  a057=(a057-a285);
  a090=(a090*a243);
  a057=(a057-a090);
  a067=(a067*a244);
  a057=(a057-a067);
  a067=(a024*a266);
  a244=(a067*a002);
  a057=(a057+a244);
  a067=(a067*a035);
  a057=(a057+a067);
  a024=(a024*a002);
  a024=(a024*a035);
  a057=(a057+a024);
  a078=(a078*a267);
  a078=(a078*a263);
  a078=(a078*a263);
  a057=(a057+a078);
  a092=(a092*a108);
  a092=(a092*a263);
  a092=(a092*a263);
  a057=(a057+a092);
  a266=(a046*a266);
  a092=(a266*a002);
  a057=(a057+a092);
  a266=(a266*a035);
  a057=(a057+a266);
  a046=(a046*a002);
  a046=(a046*a035);
  a057=(a057+a046);
  a046=(a064*a057);
  a059=(a059-a046);
  a059=(a000*a059);
  a059=(a059+a223);
  a059=casadi_sq(a059);
  a182=(a182*a057);
  a064=(a064*a260);
  a182=(a182-a064);
  a002=(a001*a002);
  a002=(a002*a034);
  a002=(a002/a176);
  a002=(a002*a057);
  a182=(a182+a002);
  a000=(a000*a182);
  a000=(a000+a240);
  a000=casadi_sq(a000);
  a059=(a059+a000);
  a059=sqrt(a059);
  a248=(a248*a059);
  a208=(a208*a177);
  a294=(a294+a208);
  a294=(a294+a103);
  a294=casadi_fabs(a294);
  a248=(a248*a294);
  a294=arg[4]? arg[4][15] : 0;
  a101=(a101*a294);
  a248=(a248-a101);
  a146=(a146*a248);
  if (res[1]!=0) res[1][3]=a146;
  if (res[1]!=0) res[1][4]=a177;
  if (res[2]!=0) res[2][0]=a202;
  if (res[3]!=0) res[3][0]=a252;
  a252=(a044*a061);
  a252=(a252*a063);
  a252=(a252/a065);
  a252=(a252*a055);
  a252=(a048+a252);
  a202=(a051*a061);
  a202=(a202*a063);
  a202=(a202/a065);
  a202=(a202*a050);
  a252=(a252+a202);
  a202=(a056*a061);
  a202=(a202*a071);
  a202=(a202/a065);
  a202=(a202*a055);
  a252=(a252+a202);
  a202=(a058*a061);
  a202=(a202*a071);
  a202=(a202/a065);
  a202=(a202*a050);
  a252=(a252+a202);
  if (res[4]!=0) res[4][0]=a252;
  a252=(a008*a018);
  a252=(a252*a012);
  a252=(a022+a252);
  a202=(a040*a252);
  a202=(a039+a202);
  a202=(a004*a202);
  a177=(a043*a202);
  a146=(a177*a045);
  a146=(a146*a047);
  a146=(a146*a050);
  a252=(a027*a252);
  a252=(a026+a252);
  a252=(a004*a252);
  a248=(a003/a033);
  a252=(a252+a248);
  a248=(a043*a252);
  a101=(a248*a045);
  a101=(a101*a053);
  a101=(a101*a055);
  a146=(a146+a101);
  a202=(2.*a202);
  a101=(a202*a045);
  a101=(a101*a053);
  a101=(a101*a050);
  a146=(a146+a101);
  a252=(2.*a252);
  a101=(a252*a045);
  a101=(a101*a047);
  a101=(a101*a055);
  a146=(a146+a101);
  a177=(a177*a061);
  a177=(a177*a063);
  a177=(a177/a065);
  a177=(a177*a055);
  a146=(a146+a177);
  a248=(a248*a061);
  a248=(a248*a063);
  a248=(a248/a065);
  a248=(a248*a050);
  a146=(a146+a248);
  a202=(a202*a061);
  a202=(a202*a071);
  a202=(a202/a065);
  a202=(a202*a055);
  a146=(a146+a202);
  a252=(a252*a061);
  a252=(a252*a071);
  a252=(a252/a065);
  a252=(a252*a050);
  a146=(a146+a252);
  if (res[4]!=0) res[4][1]=a146;
  a146=(a229*a047);
  a265=(a146*a265);
  a191=(a191+a265);
  a265=casadi_sq(a117);
  a252=(a229*a265);
  a252=(a252*a269);
  a191=(a191+a252);
  a252=casadi_sq(a110);
  a202=(a229*a252);
  a202=(a202*a270);
  a191=(a191+a202);
  a202=(a262*a063);
  a271=(a202*a271);
  a191=(a191+a271);
  a191=(a191+a275);
  a191=(a191+a278);
  a191=(a191+a281);
  a281=(a128*a265);
  a116=(a116+a281);
  a128=(a128*a252);
  a116=(a116+a128);
  a116=(a116-a135);
  a116=(a116-a137);
  a116=(a116-a142);
  a142=(a139*a110);
  a135=(a142*a144);
  a116=(a116-a135);
  a105=(a105*a116);
  a121=(a139*a121);
  a150=(a150+a121);
  a150=(a150+a161);
  a159=(a159*a252);
  a150=(a150+a159);
  a159=(a106*a065);
  a159=(a159*a055);
  a150=(a150-a159);
  a125=(a125*a011);
  a150=(a150-a125);
  a159=(a134*a065);
  a159=(a159*a055);
  a150=(a150+a159);
  a140=(a140*a127);
  a150=(a150-a140);
  a140=(a136*a110);
  a159=(a140*a144);
  a150=(a150-a159);
  a016=(a016*a007);
  a016=(a016*a009);
  a016=(a016*a010);
  a016=(a016*a011);
  a159=(a016*a170);
  a150=(a150+a159);
  a038=(a038*a150);
  a105=(a105+a038);
  a136=(a136*a011);
  a175=(a175+a136);
  a175=(a175+a160);
  a181=(a181*a265);
  a175=(a175+a181);
  a106=(a106*a050);
  a106=(a106*a065);
  a175=(a175-a106);
  a175=(a175-a184);
  a139=(a139*a114);
  a175=(a175-a139);
  a184=(a134*a050);
  a184=(a184*a065);
  a175=(a175+a184);
  a142=(a142*a127);
  a175=(a175-a142);
  a140=(a140*a141);
  a175=(a175-a140);
  a140=(a016*a187);
  a175=(a175+a140);
  a005=(a005*a175);
  a105=(a105+a005);
  a005=(a196*a065);
  a005=(a005*a055);
  a192=(a192+a005);
  a005=(a136*a141);
  a192=(a192+a005);
  a005=(a125*a144);
  a192=(a192+a005);
  a005=(a199*a050);
  a005=(a005*a065);
  a192=(a192-a005);
  a005=(a139*a141);
  a192=(a192-a005);
  a005=(a121*a144);
  a192=(a192-a005);
  a005=(a134*a141);
  a140=(a005*a050);
  a140=(a140*a065);
  a192=(a192+a140);
  a140=(a134*a144);
  a142=(a140*a065);
  a142=(a142*a055);
  a192=(a192-a142);
  a188=(a188*a192);
  a105=(a105+a188);
  a196=(a196*a107);
  a196=(a196-a193);
  a196=(a196+a209);
  a196=(a196+a212);
  a196=(a196+a214);
  a196=(a196+a174);
  a196=(a196+a215);
  a196=(a196+a216);
  a196=(a196-a219);
  a219=(a220*a050);
  a219=(a219*a065);
  a196=(a196+a219);
  a139=(a139*a127);
  a196=(a196+a139);
  a139=(a126*a144);
  a196=(a196+a139);
  a140=(a140*a107);
  a196=(a196-a140);
  a136=(a136*a127);
  a196=(a196-a136);
  a144=(a137*a144);
  a196=(a196-a144);
  a134=(a134*a127);
  a144=(a134*a050);
  a144=(a144*a065);
  a196=(a196-a144);
  a001=(a001*a007);
  a001=(a001*a009);
  a001=(a001*a010);
  a001=(a001*a011);
  a001=(a001*a018);
  a001=(a001*a187);
  a196=(a196+a001);
  a015=(a015*a196);
  a105=(a105+a015);
  a218=(a218*a117);
  a190=(a190+a218);
  a190=(a190+a231);
  a190=(a190+a153);
  a190=(a190+a232);
  a199=(a199*a107);
  a190=(a190-a199);
  a190=(a190-a234);
  a211=(a211*a117);
  a190=(a190-a211);
  a178=(a178*a114);
  a190=(a190-a178);
  a005=(a005*a107);
  a190=(a190+a005);
  a121=(a121*a127);
  a190=(a190+a121);
  a137=(a137*a141);
  a190=(a190+a137);
  a220=(a220*a065);
  a220=(a220*a055);
  a190=(a190-a220);
  a125=(a125*a127);
  a190=(a190-a125);
  a126=(a126*a141);
  a190=(a190-a126);
  a134=(a134*a065);
  a134=(a134*a055);
  a190=(a190+a134);
  a016=(a016*a018);
  a016=(a016*a170);
  a190=(a190+a016);
  a016=(a040*a190);
  a105=(a105+a016);
  a016=(a043*a105);
  a170=(a016*a045);
  a170=(a170*a053);
  a170=(a170*a050);
  a191=(a191+a170);
  a283=(a283*a116);
  a025=(a025*a150);
  a283=(a283+a025);
  a041=(a041*a175);
  a283=(a283+a041);
  a180=(a180*a192);
  a283=(a283+a180);
  a042=(a042*a196);
  a283=(a283+a042);
  a190=(a027*a190);
  a283=(a283+a190);
  a190=(a043*a283);
  a042=(a190*a045);
  a042=(a042*a047);
  a042=(a042*a055);
  a191=(a191+a042);
  a042=(a262*a265);
  a042=(a042/a158);
  a042=(a042*a270);
  a191=(a191+a042);
  a042=(a262*a252);
  a042=(a042*a269);
  a042=(a042/a158);
  a191=(a191+a042);
  a105=(2.*a105);
  a042=(a105*a045);
  a042=(a042*a047);
  a042=(a042*a050);
  a191=(a191+a042);
  a283=(2.*a283);
  a042=(a283*a045);
  a042=(a042*a053);
  a042=(a042*a055);
  a191=(a191+a042);
  a191=(a191+a287);
  a016=(a016*a061);
  a016=(a016*a071);
  a016=(a016/a065);
  a016=(a016*a055);
  a191=(a191+a016);
  a190=(a190*a061);
  a190=(a190*a071);
  a190=(a190/a065);
  a190=(a190*a050);
  a191=(a191+a190);
  a229=(a229*a138);
  a190=(a229*a117);
  a190=(a190*a047);
  a190=(a190*a055);
  a191=(a191+a190);
  a229=(a229*a110);
  a229=(a229*a047);
  a229=(a229*a050);
  a191=(a191+a229);
  a229=(a146*a265);
  a229=(a229*a270);
  a229=(a229*a288);
  a191=(a191+a229);
  a146=(a146*a252);
  a146=(a146*a269);
  a146=(a146*a288);
  a191=(a191+a146);
  a105=(a105*a061);
  a105=(a105*a063);
  a105=(a105/a065);
  a105=(a105*a055);
  a191=(a191+a105);
  a283=(a283*a061);
  a283=(a283*a063);
  a283=(a283/a065);
  a283=(a283*a050);
  a191=(a191+a283);
  a273=(a273*a138);
  a283=(a273*a117);
  a283=(a283*a053);
  a283=(a283*a055);
  a191=(a191+a283);
  a273=(a273*a110);
  a273=(a273*a053);
  a273=(a273*a050);
  a191=(a191+a273);
  a273=(a274*a265);
  a273=(a273*a270);
  a273=(a273*a288);
  a191=(a191+a273);
  a274=(a274*a252);
  a274=(a274*a269);
  a274=(a274*a288);
  a191=(a191+a274);
  a286=(a286*a110);
  a274=(a286*a050);
  a274=(a274*a055);
  a191=(a191+a274);
  a191=(a191+a289);
  a282=(a282*a110);
  a282=(a282/a065);
  a282=(a282*a050);
  a191=(a191+a282);
  a191=(a191+a291);
  a291=(a262*a138);
  a282=(a291*a071);
  a282=(a282*a117);
  a282=(a282/a065);
  a282=(a282*a050);
  a191=(a191+a282);
  a291=(a291*a063);
  a291=(a291*a110);
  a291=(a291/a065);
  a291=(a291*a055);
  a191=(a191+a291);
  a138=(a276*a138);
  a291=(a138*a071);
  a291=(a291*a110);
  a291=(a291/a065);
  a291=(a291*a055);
  a191=(a191+a291);
  a138=(a138*a063);
  a138=(a138*a117);
  a138=(a138/a065);
  a138=(a138*a050);
  a191=(a191+a138);
  a280=(a280*a117);
  a280=(a280*a110);
  a280=(a280*a047);
  a280=(a280*a050);
  a280=(a280*a055);
  a280=(a280*a288);
  a191=(a191+a280);
  a262=(a262*a071);
  a280=(a262*a117);
  a280=(a280*a110);
  a280=(a280*a269);
  a138=(a280/a065);
  a138=(a138*a288);
  a191=(a191+a138);
  a280=(a280/a158);
  a280=(a280*a107);
  a191=(a191+a280);
  a262=(a262*a265);
  a280=(a262/a065);
  a280=(a280*a050);
  a280=(a280*a055);
  a280=(a280*a288);
  a191=(a191+a280);
  a262=(a262/a158);
  a262=(a262*a050);
  a262=(a262*a055);
  a262=(a262*a107);
  a191=(a191+a262);
  a262=(a202*a117);
  a262=(a262*a110);
  a280=(a262/a065);
  a280=(a280*a270);
  a280=(a280*a288);
  a191=(a191+a280);
  a262=(a262/a158);
  a262=(a262*a270);
  a262=(a262*a107);
  a191=(a191+a262);
  a202=(a202*a252);
  a262=(a202/a065);
  a262=(a262*a050);
  a262=(a262*a055);
  a262=(a262*a288);
  a191=(a191+a262);
  a202=(a202/a158);
  a202=(a202*a050);
  a202=(a202*a055);
  a202=(a202*a107);
  a191=(a191+a202);
  a202=(a277*a117);
  a202=(a202*a110);
  a262=(a202/a065);
  a262=(a262*a270);
  a262=(a262*a288);
  a191=(a191+a262);
  a202=(a202/a158);
  a202=(a202*a270);
  a202=(a202*a107);
  a191=(a191+a202);
  a277=(a277*a252);
  a252=(a277/a065);
  a252=(a252*a050);
  a252=(a252*a055);
  a252=(a252*a288);
  a191=(a191+a252);
  a277=(a277/a158);
  a277=(a277*a050);
  a277=(a277*a055);
  a277=(a277*a107);
  a191=(a191+a277);
  a276=(a276*a063);
  a117=(a276*a117);
  a117=(a117*a110);
  a117=(a117*a269);
  a269=(a117/a065);
  a269=(a269*a288);
  a191=(a191+a269);
  a117=(a117/a158);
  a117=(a117*a107);
  a191=(a191+a117);
  a276=(a276*a265);
  a265=(a276/a065);
  a265=(a265*a050);
  a265=(a265*a055);
  a265=(a265*a288);
  a191=(a191+a265);
  a276=(a276/a158);
  a276=(a276*a050);
  a276=(a276*a055);
  a276=(a276*a107);
  a191=(a191+a276);
  a286=(a286*a053);
  a286=(a286*a050);
  a286=(a286*a055);
  a286=(a286*a288);
  a191=(a191+a286);
  if (res[5]!=0) res[5][0]=a191;
  a044=(a044*a061);
  a044=(a044*a063);
  a044=(a044/a065);
  a044=(a044*a055);
  a048=(a048+a044);
  a051=(a051*a061);
  a051=(a051*a063);
  a051=(a051/a065);
  a051=(a051*a050);
  a048=(a048+a051);
  a056=(a056*a061);
  a056=(a056*a071);
  a056=(a056/a065);
  a056=(a056*a055);
  a048=(a048+a056);
  a058=(a058*a061);
  a058=(a058*a071);
  a058=(a058/a065);
  a058=(a058*a050);
  a048=(a048+a058);
  a048=casadi_sq(a048);
  a233=(a233+a048);
  a008=(a008*a018);
  a008=(a008*a012);
  a022=(a022+a008);
  a040=(a040*a022);
  a039=(a039+a040);
  a039=(a004*a039);
  a040=(a043*a039);
  a008=(a040*a045);
  a008=(a008*a047);
  a008=(a008*a050);
  a027=(a027*a022);
  a026=(a026+a027);
  a004=(a004*a026);
  a003=(a003/a033);
  a004=(a004+a003);
  a043=(a043*a004);
  a003=(a043*a045);
  a003=(a003*a053);
  a003=(a003*a055);
  a008=(a008+a003);
  a039=(2.*a039);
  a003=(a039*a045);
  a003=(a003*a053);
  a003=(a003*a050);
  a008=(a008+a003);
  a004=(2.*a004);
  a045=(a004*a045);
  a045=(a045*a047);
  a045=(a045*a055);
  a008=(a008+a045);
  a040=(a040*a061);
  a040=(a040*a063);
  a040=(a040/a065);
  a040=(a040*a055);
  a008=(a008+a040);
  a043=(a043*a061);
  a043=(a043*a063);
  a043=(a043/a065);
  a043=(a043*a050);
  a008=(a008+a043);
  a039=(a039*a061);
  a039=(a039*a071);
  a039=(a039/a065);
  a039=(a039*a055);
  a008=(a008+a039);
  a004=(a004*a061);
  a004=(a004*a071);
  a004=(a004/a065);
  a004=(a004*a050);
  a008=(a008+a004);
  a008=casadi_sq(a008);
  a233=(a233+a008);
  a048=(a048/a233);
  a008=(a008/a233);
  a048=(a048+a008);
  if (res[6]!=0) res[6][0]=a048;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_inner(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_inner_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_inner_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_inner_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_inner_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_inner_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_inner_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_inner_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_inner_name_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_inner_name_out(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_inner_sparsity_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_inner_sparsity_out(casadi_int i) {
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

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_inner_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_inner_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_outer:(x[12],delta[2],ref[6],cs[3],gains[41],p[77])->(u[2],cs_dot[3],s,xi,A[2],B,delta_scale) */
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
  casadi_real a168, a169, a170, a171, a172, a173, a174;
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
  a047=arg[5]? arg[5][12] : 0;
  a048=(a047*a014);
  a049=arg[5]? arg[5][20] : 0;
  a050=(a049*a045);
  a051=arg[5]? arg[5][14] : 0;
  a051=(a051*a007);
  a050=(a050+a051);
  a051=(a045*a050);
  a048=(a048-a051);
  a052=arg[5]? arg[5][19] : 0;
  a053=(a052*a043);
  a054=arg[5]? arg[5][15] : 0;
  a054=(a054*a017);
  a053=(a053+a054);
  a054=(a043*a053);
  a048=(a048+a054);
  a055=arg[5]? arg[5][38] : 0;
  a056=arg[1]? arg[1][1] : 0;
  a057=cos(a056);
  a057=(a055*a057);
  a058=arg[1]? arg[1][0] : 0;
  a059=cos(a058);
  a057=(a057*a059);
  a048=(a048+a057);
  a060=arg[5]? arg[5][21] : 0;
  a060=(a060*a020);
  a061=casadi_fabs(a020);
  a060=(a060*a061);
  a048=(a048+a060);
  a061=arg[5]? arg[5][2] : 0;
  a062=(a061*a045);
  a063=(a062*a007);
  a048=(a048+a063);
  a064=arg[5]? arg[5][6] : 0;
  a065=(a061*a064);
  a066=casadi_sq(a043);
  a067=(a065*a066);
  a048=(a048+a067);
  a068=casadi_sq(a045);
  a069=(a065*a068);
  a048=(a048+a069);
  a069=arg[5]? arg[5][1] : 0;
  a069=(a069*a061);
  a070=(a069*a014);
  a048=(a048-a070);
  a070=(a061*a043);
  a071=(a070*a017);
  a048=(a048-a071);
  a072=(a061*a042);
  a073=(a072*a043);
  a074=arg[5]? arg[5][7] : 0;
  a075=(a073*a074);
  a048=(a048-a075);
  a076=(a072*a045);
  a077=arg[5]? arg[5][8] : 0;
  a078=(a076*a077);
  a048=(a048-a078);
  a078=(a013*a048);
  a079=arg[5]? arg[5][42] : 0;
  a080=(a055*a059);
  a081=sin(a056);
  a080=(a080*a081);
  a082=(a042*a053);
  a080=(a080-a082);
  a082=arg[5]? arg[5][13] : 0;
  a083=(a082*a045);
  a083=(a083*a020);
  a080=(a080+a083);
  a083=arg[5]? arg[5][24] : 0;
  a083=(a083*a045);
  a084=casadi_fabs(a045);
  a083=(a083*a084);
  a080=(a080+a083);
  a083=arg[5]? arg[5][31] : 0;
  a083=(a083*a020);
  a083=(a083*a007);
  a080=(a080+a083);
  a083=arg[5]? arg[5][22] : 0;
  a083=(a083*a007);
  a085=casadi_fabs(a007);
  a083=(a083*a085);
  a080=(a080+a083);
  a083=(a072*a017);
  a086=(a080+a083);
  a087=(a061*a074);
  a088=casadi_sq(a042);
  a089=(a087*a088);
  a086=(a086+a089);
  a090=(a087*a068);
  a086=(a086+a090);
  a090=(a047*a022);
  a090=(a090*a011);
  a086=(a086-a090);
  a090=(a062*a020);
  a086=(a086-a090);
  a091=(a069*a022);
  a091=(a091*a011);
  a086=(a086+a091);
  a091=(a073*a064);
  a086=(a086-a091);
  a091=(a070*a045);
  a092=(a091*a077);
  a086=(a086-a092);
  a092=-5.0000000000000000e-01;
  a093=arg[5]? arg[5][37] : 0;
  a092=(a092*a093);
  a094=arg[5]? arg[5][36] : 0;
  a092=(a092*a094);
  a095=arg[5]? arg[5][0] : 0;
  a092=(a092*a095);
  a096=arg[5]? arg[5][35] : 0;
  a097=(a045*a096);
  a097=(a007+a097);
  a097=(a020*a097);
  a098=casadi_sq(a020);
  a056=(a056*a098);
  a097=(a097-a056);
  a056=(a092*a097);
  a086=(a086+a056);
  a099=(a079*a086);
  a078=(a078+a099);
  a099=arg[5]? arg[5][43] : 0;
  a100=sin(a058);
  a101=(a055*a100);
  a102=(a042*a050);
  a101=(a101+a102);
  a102=arg[5]? arg[5][25] : 0;
  a102=(a102*a043);
  a103=casadi_fabs(a043);
  a102=(a102*a103);
  a101=(a101+a102);
  a102=arg[5]? arg[5][32] : 0;
  a102=(a102*a020);
  a102=(a102*a017);
  a101=(a101+a102);
  a102=arg[5]? arg[5][23] : 0;
  a102=(a102*a017);
  a104=casadi_fabs(a017);
  a102=(a102*a104);
  a101=(a101+a102);
  a102=(a070*a020);
  a105=(a101+a102);
  a061=(a061*a077);
  a088=(a061*a088);
  a105=(a105+a088);
  a106=(a061*a066);
  a105=(a105+a106);
  a106=(a047*a010);
  a106=(a106*a022);
  a105=(a105-a106);
  a106=(a082*a043);
  a106=(a106*a020);
  a105=(a105-a106);
  a107=(a072*a007);
  a105=(a105-a107);
  a108=(a069*a010);
  a108=(a108*a022);
  a105=(a105+a108);
  a076=(a076*a064);
  a105=(a105-a076);
  a091=(a091*a074);
  a105=(a105-a091);
  a091=(a043*a096);
  a091=(a017-a091);
  a091=(a020*a091);
  a058=(a058*a098);
  a091=(a091-a058);
  a058=(a092*a091);
  a105=(a105+a058);
  a058=(a099*a105);
  a078=(a078+a058);
  a058=arg[5]? arg[5][44] : 0;
  a098=arg[5]? arg[5][40] : 0;
  a076=arg[5]? arg[5][17] : 0;
  a076=(a076*a043);
  a052=(a052*a017);
  a076=(a076+a052);
  a052=(a045*a076);
  a098=(a098-a052);
  a052=(a050*a017);
  a098=(a098-a052);
  a052=arg[5]? arg[5][18] : 0;
  a052=(a052*a045);
  a049=(a049*a007);
  a052=(a052+a049);
  a049=(a043*a052);
  a098=(a098+a049);
  a049=(a053*a007);
  a098=(a098+a049);
  a049=arg[5]? arg[5][4] : 0;
  a108=(a049*a043);
  a108=(a108*a045);
  a098=(a098+a108);
  a108=arg[5]? arg[5][30] : 0;
  a108=(a108*a042);
  a109=casadi_fabs(a042);
  a108=(a108*a109);
  a098=(a098+a108);
  a108=arg[5]? arg[5][5] : 0;
  a109=(a108*a043);
  a109=(a109*a045);
  a098=(a098-a109);
  a109=arg[5]? arg[5][11] : 0;
  a109=(a047*a109);
  a110=(a109*a022);
  a110=(a110*a011);
  a110=(a098+a110);
  a111=(a102*a074);
  a110=(a110+a111);
  a111=(a090*a077);
  a110=(a110+a111);
  a111=arg[5]? arg[5][10] : 0;
  a111=(a047*a111);
  a112=(a111*a010);
  a112=(a112*a022);
  a110=(a110-a112);
  a112=(a107*a074);
  a110=(a110-a112);
  a112=(a083*a077);
  a110=(a110-a112);
  a112=(a069*a074);
  a113=(a112*a010);
  a113=(a113*a022);
  a110=(a110+a113);
  a113=(a069*a077);
  a114=(a113*a022);
  a114=(a114*a011);
  a110=(a110-a114);
  a114=(a058*a110);
  a078=(a078+a114);
  a114=arg[5]? arg[5][45] : 0;
  a115=(a109*a014);
  a052=(a042*a052);
  a053=(a053*a020);
  a052=(a052+a053);
  a115=(a115-a052);
  a108=(a108*a042);
  a108=(a108*a045);
  a115=(a115+a108);
  a053=arg[5]? arg[5][16] : 0;
  a053=(a053*a042);
  a116=(a053*a045);
  a115=(a115+a116);
  a117=arg[5]? arg[5][28] : 0;
  a117=(a117*a043);
  a117=(a117*a103);
  a115=(a115+a117);
  a103=arg[5]? arg[5][33] : 0;
  a103=(a103*a020);
  a103=(a103*a017);
  a115=(a115+a103);
  a118=arg[5]? arg[5][26] : 0;
  a118=(a118*a017);
  a118=(a118*a104);
  a115=(a115+a118);
  a082=(a082*a020);
  a104=(a082*a017);
  a115=(a115+a104);
  a119=arg[5]? arg[5][3] : 0;
  a119=(a119*a042);
  a120=(a119*a045);
  a115=(a115-a120);
  a121=arg[5]? arg[5][39] : 0;
  a055=(a055*a121);
  a100=(a055*a100);
  a115=(a115-a100);
  a121=arg[5]? arg[5][9] : 0;
  a121=(a047*a121);
  a122=(a121*a010);
  a122=(a122*a022);
  a115=(a115+a122);
  a107=(a107*a064);
  a115=(a115+a107);
  a107=(a063*a077);
  a115=(a115+a107);
  a113=(a113*a014);
  a115=(a115-a113);
  a102=(a102*a064);
  a115=(a115-a102);
  a102=(a071*a077);
  a115=(a115-a102);
  a102=5.0000000000000000e-01;
  a102=(a102*a093);
  a102=(a102*a094);
  a102=(a102*a095);
  a102=(a102*a096);
  a102=(a102*a091);
  a115=(a115+a102);
  a095=(a069*a064);
  a094=(a095*a010);
  a094=(a094*a022);
  a115=(a115-a094);
  a094=(a114*a115);
  a078=(a078+a094);
  a094=arg[5]? arg[5][46] : 0;
  a076=(a042*a076);
  a050=(a050*a020);
  a076=(a076+a050);
  a050=(a119*a043);
  a050=(a076+a050);
  a093=arg[5]? arg[5][29] : 0;
  a093=(a093*a045);
  a093=(a093*a084);
  a050=(a050+a093);
  a084=arg[5]? arg[5][34] : 0;
  a084=(a084*a020);
  a084=(a084*a007);
  a050=(a050+a084);
  a113=arg[5]? arg[5][27] : 0;
  a113=(a113*a007);
  a113=(a113*a085);
  a050=(a050+a113);
  a085=(a111*a014);
  a050=(a050-a085);
  a049=(a049*a042);
  a049=(a049*a043);
  a050=(a050-a049);
  a042=(a053*a043);
  a050=(a050-a042);
  a042=(a082*a007);
  a050=(a050-a042);
  a042=(a055*a059);
  a042=(a042*a081);
  a050=(a050+a042);
  a112=(a112*a014);
  a050=(a050+a112);
  a083=(a083*a064);
  a050=(a050+a083);
  a083=(a071*a074);
  a050=(a050+a083);
  a083=(a121*a022);
  a083=(a083*a011);
  a050=(a050-a083);
  a090=(a090*a064);
  a050=(a050-a090);
  a090=(a063*a074);
  a050=(a050-a090);
  a095=(a095*a022);
  a095=(a095*a011);
  a050=(a050+a095);
  a095=(a092*a096);
  a095=(a095*a097);
  a050=(a050+a095);
  a095=(a094*a050);
  a078=(a078+a095);
  a095=(a078*a014);
  a095=(a041-a095);
  a090=arg[5]? arg[5][47] : 0;
  a083=(a090*a048);
  a112=arg[5]? arg[5][48] : 0;
  a042=(a112*a086);
  a083=(a083+a042);
  a042=arg[5]? arg[5][49] : 0;
  a085=(a042*a105);
  a083=(a083+a085);
  a085=arg[5]? arg[5][50] : 0;
  a107=(a085*a110);
  a083=(a083+a107);
  a107=arg[5]? arg[5][51] : 0;
  a122=(a107*a115);
  a083=(a083+a122);
  a122=arg[5]? arg[5][52] : 0;
  a123=(a122*a050);
  a083=(a083+a123);
  a123=(a083*a022);
  a123=(a123*a011);
  a095=(a095+a123);
  a123=arg[5]? arg[5][53] : 0;
  a048=(a123*a048);
  a124=arg[5]? arg[5][54] : 0;
  a086=(a124*a086);
  a048=(a048+a086);
  a086=arg[5]? arg[5][55] : 0;
  a105=(a086*a105);
  a048=(a048+a105);
  a105=arg[5]? arg[5][56] : 0;
  a110=(a105*a110);
  a048=(a048+a110);
  a110=arg[5]? arg[5][57] : 0;
  a115=(a110*a115);
  a048=(a048+a115);
  a115=arg[5]? arg[5][58] : 0;
  a050=(a115*a050);
  a048=(a048+a050);
  a050=(a048*a010);
  a050=(a050*a022);
  a095=(a095+a050);
  a050=(a040*a095);
  a032=(a032+a050);
  a050=arg[4]? arg[4][24] : 0;
  a125=(a028*a008);
  a126=(a020*a008);
  a126=(a126*a014);
  a125=(a125-a126);
  a030=(a030*a008);
  a125=(a125+a030);
  a030=(2.*a125);
  a127=arg[4]? arg[4][20] : 0;
  a128=(a030*a127);
  a129=arg[0]? arg[0][1] : 0;
  a130=arg[2]? arg[2][0] : 0;
  a129=(a129-a130);
  a128=(a128*a129);
  a130=(-a025);
  a130=(2.*a130);
  a131=arg[4]? arg[4][21] : 0;
  a132=(a130*a131);
  a133=arg[0]? arg[0][2] : 0;
  a134=arg[2]? arg[2][1] : 0;
  a133=(a133-a134);
  a132=(a132*a133);
  a128=(a128+a132);
  a134=(a050*a128);
  a135=(a001-a050);
  a128=(a135*a128);
  a134=(a134+a128);
  a128=arg[4]? arg[4][27] : 0;
  a136=casadi_sq(a134);
  a137=(a128+a136);
  a138=(a039*a127);
  a138=(a138*a129);
  a139=(a050*a138);
  a138=(a135*a138);
  a139=(a139+a138);
  a138=casadi_sq(a139);
  a137=(a137+a138);
  a140=(a134/a137);
  a141=(a035*a127);
  a142=(a018*a014);
  a142=(a019+a142);
  a143=(a007*a142);
  a144=(a016*a014);
  a144=(a144-a012);
  a145=(a017*a144);
  a143=(a143+a145);
  a145=(a021*a008);
  a143=(a143+a145);
  a145=casadi_sq(a143);
  a145=(a141*a145);
  a146=arg[2]? arg[2][2] : 0;
  a147=casadi_sq(a146);
  a148=(a141*a147);
  a145=(a145+a148);
  a148=(a035*a131);
  a149=casadi_sq(a031);
  a149=(a148*a149);
  a145=(a145+a149);
  a149=casadi_sq(a034);
  a150=(a148*a149);
  a145=(a145+a150);
  a150=arg[4]? arg[4][23] : 0;
  a151=(a127*a150);
  a152=casadi_sq(a129);
  a153=(a151*a152);
  a145=(a145-a153);
  a154=(a131*a150);
  a155=casadi_sq(a133);
  a156=(a154*a155);
  a145=(a145-a156);
  a157=(a035*a143);
  a157=(a157*a127);
  a158=(a157*a129);
  a145=(a145+a158);
  a159=(a035*a031);
  a159=(a159*a131);
  a160=(a159*a133);
  a145=(a145+a160);
  a161=(2.*a127);
  a162=arg[2]? arg[2][4] : 0;
  a163=(a161*a162);
  a163=(a163*a129);
  a145=(a145+a163);
  a164=(2.*a131);
  a165=(a164*a038);
  a165=(a165*a133);
  a145=(a145+a165);
  a166=4.;
  a167=(a166*a143);
  a167=(a167*a127);
  a167=(a167*a146);
  a145=(a145+a167);
  a167=(a166*a031);
  a167=(a167*a131);
  a167=(a167*a034);
  a145=(a145+a167);
  a167=arg[4]? arg[4][22] : 0;
  a157=(a157*a167);
  a157=(a157*a129);
  a145=(a145+a157);
  a159=(a159*a167);
  a159=(a159*a133);
  a145=(a145+a159);
  a159=(a161*a167);
  a159=(a159*a146);
  a159=(a159*a129);
  a145=(a145+a159);
  a159=(a164*a167);
  a159=(a159*a034);
  a159=(a159*a133);
  a145=(a145+a159);
  a145=(a050*a145);
  a159=(a127*a167);
  a157=(a159*a152);
  a168=(a131*a167);
  a169=(a168*a155);
  a157=(a157+a169);
  a158=(a158-a157);
  a158=(a158+a160);
  a160=(a161*a146);
  a160=(a160*a129);
  a158=(a158+a160);
  a160=(a164*a034);
  a160=(a160*a133);
  a158=(a158+a160);
  a158=(a135*a158);
  a145=(a145+a158);
  a158=(a140*a145);
  a158=(a158*a015);
  a158=(a158*a025);
  a158=(a158*a004);
  a158=(a158*a006);
  a032=(a032-a158);
  a032=(a005*a032);
  a158=(a015/a026);
  a160=(a034-a031);
  a169=(a140*a025);
  a169=(a145*a169);
  a160=(a160+a169);
  a160=(a006*a160);
  a169=(2.*a037);
  a170=(a038-a095);
  a170=(a169*a170);
  a160=(a160+a170);
  a170=(a158*a160);
  a170=(a027*a170);
  a032=(a032-a170);
  a170=(a003*a032);
  a171=(a136/a137);
  a171=(a001-a171);
  a171=(a171*a002);
  a171=(a171*a032);
  a170=(a170+a171);
  a171=(a134*a139);
  a171=(a171/a137);
  a171=(a171*a002);
  a172=(a125/a026);
  a172=(a172*a160);
  a160=(a146-a143);
  a140=(a140*a125);
  a173=(a139/a137);
  a174=(a173*a015);
  a140=(a140+a174);
  a140=(a145*a140);
  a160=(a160-a140);
  a160=(a004*a160);
  a140=arg[4]? arg[4][28] : 0;
  a174=(2.*a140);
  a083=(a083*a142);
  a048=(a048*a144);
  a083=(a083+a048);
  a048=(a046*a125);
  a083=(a083+a048);
  a144=(a007*a144);
  a142=(a017*a142);
  a144=(a144-a142);
  a144=(a144*a044);
  a083=(a083+a144);
  a144=(a043/a022);
  a144=(a144*a011);
  a142=(a045/a022);
  a142=(a142*a010);
  a144=(a144+a142);
  a144=(a144*a015);
  a083=(a083+a144);
  a078=(a078*a022);
  a078=(a078*a008);
  a083=(a083+a078);
  a078=(a162-a083);
  a078=(a174*a078);
  a160=(a160+a078);
  a160=(a160/a015);
  a172=(a172+a160);
  a172=(a027*a172);
  a160=(a125*a004);
  a160=(a160*a006);
  a160=(a160*a034);
  a078=(a025*a143);
  a078=(a078*a004);
  a078=(a078*a006);
  a160=(a160-a078);
  a078=(a125*a031);
  a078=(a078*a004);
  a078=(a078*a006);
  a160=(a160-a078);
  a078=(a025*a004);
  a078=(a078*a006);
  a078=(a078*a146);
  a160=(a160+a078);
  a125=(a035*a125);
  a125=(a125*a004);
  a125=(a125*a037);
  a125=(a125*a095);
  a160=(a160+a125);
  a125=(a035*a025);
  a125=(a125*a006);
  a125=(a125*a140);
  a125=(a125*a162);
  a160=(a160-a125);
  a030=(a030*a004);
  a030=(a030*a037);
  a030=(a030*a038);
  a160=(a160+a030);
  a030=(a130*a006);
  a030=(a030*a140);
  a030=(a030*a083);
  a160=(a160+a030);
  a173=(a173*a145);
  a173=(a173*a015);
  a173=(a173*a025);
  a173=(a173*a004);
  a173=(a173*a006);
  a160=(a160-a173);
  a160=(a005*a160);
  a172=(a172+a160);
  a160=(a171*a172);
  a170=(a170-a160);
  a170=(a000*a170);
  a160=arg[3]? arg[3][0] : 0;
  a136=(a160+a136);
  a136=(a136+a138);
  a134=(a134/a136);
  a173=(a134*a145);
  a170=(a170+a173);
  a173=arg[4]? arg[4][40] : 0;
  a134=(a134*a173);
  a030=arg[4]? arg[4][35] : 0;
  a083=arg[3]? arg[3][1] : 0;
  a095=casadi_sq(a170);
  a142=(a003*a172);
  a171=(a171*a032);
  a142=(a142-a171);
  a138=(a138/a137);
  a138=(a001-a138);
  a138=(a138*a002);
  a138=(a138*a172);
  a142=(a142+a138);
  a142=(a000*a142);
  a139=(a139/a136);
  a145=(a139*a145);
  a142=(a142+a145);
  a145=casadi_sq(a142);
  a095=(a095+a145);
  a095=sqrt(a095);
  a095=(a083*a095);
  a030=(a030+a095);
  a134=(a134*a030);
  a095=0.;
  a145=arg[4]? arg[4][39] : 0;
  a095=(a095<a145);
  a143=(a143-a146);
  a143=(a161*a143);
  a143=(a143*a129);
  a031=(a031-a034);
  a031=(a164*a031);
  a031=(a031*a133);
  a143=(a143+a031);
  a152=(a127*a152);
  a155=(a131*a155);
  a152=(a152+a155);
  a155=(a167*a152);
  a143=(a143+a155);
  a031=arg[3]? arg[3][2] : 0;
  a150=(a150*a031);
  a143=(a143+a150);
  a143=(a050*a143);
  a031=(a167*a031);
  a136=(a152+a031);
  a138=(a135*a136);
  a143=(a143+a138);
  a138=casadi_fabs(a143);
  a145=(a145+a138);
  a145=(a143/a145);
  a145=(a095?a145:0);
  a095=(!a095);
  a143=casadi_sign(a143);
  a095=(a095?a143:0);
  a145=(a145+a095);
  a134=(a134*a145);
  a170=(a170-a134);
  if (res[0]!=0) res[0][0]=a170;
  a139=(a139*a173);
  a139=(a139*a030);
  a139=(a139*a145);
  a142=(a142-a139);
  if (res[0]!=0) res[0][1]=a142;
  a142=arg[4]? arg[4][25] : 0;
  a139=arg[4]? arg[4][26] : 0;
  a145=casadi_sq(a129);
  a139=(a139+a145);
  a030=casadi_sq(a133);
  a139=(a139+a030);
  a142=(a142/a139);
  a142=(a142-a160);
  if (res[1]!=0) res[1][0]=a142;
  a142=arg[4]? arg[4][38] : 0;
  a139=arg[4]? arg[4][37] : 0;
  a142=(a142*a139);
  a024=(a024*a022);
  a139=(a029+a024);
  a170=(a015*a139);
  a170=(a170*a004);
  a170=(a170*a006);
  a170=(a170-a033);
  a170=(a170+a036);
  a036=(a047*a014);
  a036=(a036-a051);
  a036=(a036+a054);
  a036=(a036+a057);
  a036=(a036+a060);
  a036=(a036+a063);
  a036=(a036+a067);
  a065=(a065*a068);
  a036=(a036+a065);
  a065=(a069*a014);
  a036=(a036-a065);
  a036=(a036-a071);
  a036=(a036-a075);
  a075=(a072*a045);
  a065=(a075*a077);
  a036=(a036-a065);
  a013=(a013*a036);
  a065=(a072*a017);
  a080=(a080+a065);
  a080=(a080+a089);
  a087=(a087*a068);
  a080=(a080+a087);
  a087=(a047*a022);
  a087=(a087*a011);
  a080=(a080-a087);
  a062=(a062*a020);
  a080=(a080-a062);
  a087=(a069*a022);
  a087=(a087*a011);
  a080=(a080+a087);
  a073=(a073*a064);
  a080=(a080-a073);
  a045=(a070*a045);
  a073=(a045*a077);
  a080=(a080-a073);
  a080=(a080+a056);
  a079=(a079*a080);
  a013=(a013+a079);
  a070=(a070*a020);
  a101=(a101+a070);
  a101=(a101+a088);
  a061=(a061*a066);
  a101=(a101+a061);
  a047=(a047*a010);
  a047=(a047*a022);
  a101=(a101-a047);
  a101=(a101-a106);
  a072=(a072*a007);
  a101=(a101-a072);
  a106=(a069*a010);
  a106=(a106*a022);
  a101=(a101+a106);
  a075=(a075*a064);
  a101=(a101-a075);
  a045=(a045*a074);
  a101=(a101-a045);
  a091=(a092*a091);
  a101=(a101+a091);
  a099=(a099*a101);
  a013=(a013+a099);
  a099=(a109*a022);
  a099=(a099*a011);
  a098=(a098+a099);
  a099=(a070*a074);
  a098=(a098+a099);
  a099=(a062*a077);
  a098=(a098+a099);
  a099=(a111*a010);
  a099=(a099*a022);
  a098=(a098-a099);
  a099=(a072*a074);
  a098=(a098-a099);
  a099=(a065*a077);
  a098=(a098-a099);
  a099=(a069*a074);
  a091=(a099*a010);
  a091=(a091*a022);
  a098=(a098+a091);
  a091=(a069*a077);
  a045=(a091*a022);
  a045=(a045*a011);
  a098=(a098-a045);
  a058=(a058*a098);
  a013=(a013+a058);
  a109=(a109*a014);
  a109=(a109-a052);
  a109=(a109+a108);
  a109=(a109+a116);
  a109=(a109+a117);
  a109=(a109+a103);
  a109=(a109+a118);
  a109=(a109+a104);
  a109=(a109-a120);
  a109=(a109-a100);
  a100=(a121*a010);
  a100=(a100*a022);
  a109=(a109+a100);
  a072=(a072*a064);
  a109=(a109+a072);
  a072=(a063*a077);
  a109=(a109+a072);
  a091=(a091*a014);
  a109=(a109-a091);
  a070=(a070*a064);
  a109=(a109-a070);
  a077=(a071*a077);
  a109=(a109-a077);
  a109=(a109+a102);
  a069=(a069*a064);
  a102=(a069*a010);
  a102=(a102*a022);
  a109=(a109-a102);
  a114=(a114*a109);
  a013=(a013+a114);
  a119=(a119*a043);
  a076=(a076+a119);
  a076=(a076+a093);
  a076=(a076+a084);
  a076=(a076+a113);
  a111=(a111*a014);
  a076=(a076-a111);
  a076=(a076-a049);
  a053=(a053*a043);
  a076=(a076-a053);
  a082=(a082*a007);
  a076=(a076-a082);
  a055=(a055*a059);
  a055=(a055*a081);
  a076=(a076+a055);
  a099=(a099*a014);
  a076=(a076+a099);
  a065=(a065*a064);
  a076=(a076+a065);
  a071=(a071*a074);
  a076=(a076+a071);
  a121=(a121*a022);
  a121=(a121*a011);
  a076=(a076-a121);
  a062=(a062*a064);
  a076=(a076-a062);
  a063=(a063*a074);
  a076=(a076-a063);
  a069=(a069*a022);
  a069=(a069*a011);
  a076=(a076+a069);
  a092=(a092*a096);
  a092=(a092*a097);
  a076=(a076+a092);
  a094=(a094*a076);
  a013=(a013+a094);
  a094=(a013*a014);
  a041=(a041-a094);
  a090=(a090*a036);
  a112=(a112*a080);
  a090=(a090+a112);
  a042=(a042*a101);
  a090=(a090+a042);
  a085=(a085*a098);
  a090=(a090+a085);
  a107=(a107*a109);
  a090=(a090+a107);
  a122=(a122*a076);
  a090=(a090+a122);
  a122=(a090*a022);
  a122=(a122*a011);
  a041=(a041+a122);
  a123=(a123*a036);
  a124=(a124*a080);
  a123=(a123+a124);
  a086=(a086*a101);
  a123=(a123+a086);
  a105=(a105*a098);
  a123=(a123+a105);
  a110=(a110*a109);
  a123=(a123+a110);
  a115=(a115*a076);
  a123=(a123+a115);
  a115=(a123*a010);
  a115=(a115*a022);
  a041=(a041+a115);
  a040=(a040*a041);
  a170=(a170+a040);
  a028=(a028*a008);
  a028=(a028-a126);
  a024=(a024*a008);
  a028=(a028+a024);
  a024=(2.*a028);
  a040=(a024*a127);
  a040=(a040*a129);
  a040=(a040+a132);
  a132=(a050*a040);
  a040=(a135*a040);
  a132=(a132+a040);
  a040=casadi_sq(a132);
  a128=(a128+a040);
  a039=(a039*a127);
  a039=(a039*a129);
  a115=(a050*a039);
  a039=(a135*a039);
  a115=(a115+a039);
  a039=casadi_sq(a115);
  a128=(a128+a039);
  a076=(a132/a128);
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
  a021=(a141*a021);
  a012=(a141*a147);
  a021=(a021+a012);
  a012=casadi_sq(a139);
  a012=(a148*a012);
  a021=(a021+a012);
  a012=(a148*a149);
  a021=(a021+a012);
  a151=(a151*a145);
  a021=(a021-a151);
  a154=(a154*a030);
  a021=(a021-a154);
  a154=(a035*a018);
  a154=(a154*a127);
  a151=(a154*a129);
  a021=(a021+a151);
  a012=(a035*a139);
  a012=(a012*a131);
  a110=(a012*a133);
  a021=(a021+a110);
  a021=(a021+a163);
  a021=(a021+a165);
  a109=(a166*a018);
  a109=(a109*a127);
  a109=(a109*a146);
  a021=(a021+a109);
  a109=(a166*a139);
  a109=(a109*a131);
  a109=(a109*a034);
  a021=(a021+a109);
  a154=(a154*a167);
  a154=(a154*a129);
  a021=(a021+a154);
  a012=(a012*a167);
  a012=(a012*a133);
  a021=(a021+a012);
  a012=(a161*a167);
  a012=(a012*a146);
  a012=(a012*a129);
  a021=(a021+a012);
  a012=(a164*a167);
  a012=(a012*a034);
  a012=(a012*a133);
  a021=(a021+a012);
  a021=(a050*a021);
  a159=(a159*a145);
  a168=(a168*a030);
  a159=(a159+a168);
  a151=(a151-a159);
  a151=(a151+a110);
  a110=(a161*a146);
  a110=(a110*a129);
  a151=(a151+a110);
  a110=(a164*a034);
  a110=(a110*a133);
  a151=(a151+a110);
  a151=(a135*a151);
  a021=(a021+a151);
  a151=(a076*a021);
  a151=(a151*a015);
  a151=(a151*a025);
  a151=(a151*a004);
  a151=(a151*a006);
  a170=(a170-a151);
  a170=(a005*a170);
  a151=(a034-a139);
  a110=(a076*a025);
  a110=(a021*a110);
  a151=(a151+a110);
  a151=(a006*a151);
  a110=(a038-a041);
  a169=(a169*a110);
  a151=(a151+a169);
  a158=(a158*a151);
  a158=(a027*a158);
  a170=(a170-a158);
  a158=(a003*a170);
  a169=(a040/a128);
  a169=(a001-a169);
  a169=(a169*a002);
  a169=(a169*a170);
  a158=(a158+a169);
  a169=(a132*a115);
  a169=(a169/a128);
  a169=(a169*a002);
  a026=(a028/a026);
  a026=(a026*a151);
  a151=(a146-a018);
  a076=(a076*a028);
  a110=(a115/a128);
  a159=(a110*a015);
  a076=(a076+a159);
  a076=(a021*a076);
  a151=(a151-a076);
  a151=(a004*a151);
  a090=(a090*a019);
  a123=(a123*a016);
  a090=(a090+a123);
  a046=(a046*a028);
  a090=(a090+a046);
  a016=(a007*a016);
  a019=(a017*a019);
  a016=(a016-a019);
  a016=(a016*a044);
  a090=(a090+a016);
  a090=(a090+a144);
  a013=(a013*a022);
  a013=(a013*a008);
  a090=(a090+a013);
  a162=(a162-a090);
  a174=(a174*a162);
  a151=(a151+a174);
  a151=(a151/a015);
  a026=(a026+a151);
  a027=(a027*a026);
  a026=(a028*a004);
  a026=(a026*a006);
  a026=(a026*a034);
  a151=(a025*a018);
  a151=(a151*a004);
  a151=(a151*a006);
  a026=(a026-a151);
  a151=(a028*a139);
  a151=(a151*a004);
  a151=(a151*a006);
  a026=(a026-a151);
  a026=(a026+a078);
  a028=(a035*a028);
  a028=(a028*a004);
  a028=(a028*a037);
  a028=(a028*a041);
  a026=(a026+a028);
  a026=(a026-a125);
  a024=(a024*a004);
  a024=(a024*a037);
  a024=(a024*a038);
  a026=(a026+a024);
  a130=(a130*a006);
  a130=(a130*a140);
  a130=(a130*a090);
  a026=(a026+a130);
  a110=(a110*a021);
  a110=(a110*a015);
  a110=(a110*a025);
  a110=(a110*a004);
  a110=(a110*a006);
  a026=(a026-a110);
  a005=(a005*a026);
  a027=(a027+a005);
  a005=(a169*a027);
  a158=(a158-a005);
  a158=(a000*a158);
  a040=(a160+a040);
  a040=(a040+a039);
  a132=(a132/a040);
  a132=(a132*a021);
  a158=(a158+a132);
  a158=casadi_sq(a158);
  a003=(a003*a027);
  a169=(a169*a170);
  a003=(a003-a169);
  a039=(a039/a128);
  a039=(a001-a039);
  a039=(a039*a002);
  a039=(a039*a027);
  a003=(a003+a039);
  a000=(a000*a003);
  a115=(a115/a040);
  a115=(a115*a021);
  a000=(a000+a115);
  a000=casadi_sq(a000);
  a158=(a158+a000);
  a158=sqrt(a158);
  a142=(a142*a158);
  a018=(a018-a146);
  a018=(a161*a018);
  a018=(a018*a129);
  a139=(a139-a034);
  a139=(a164*a139);
  a139=(a139*a133);
  a018=(a018+a139);
  a145=(a127*a145);
  a030=(a131*a030);
  a145=(a145+a030);
  a030=(a167*a145);
  a018=(a018+a030);
  a018=(a018+a150);
  a018=(a050*a018);
  a031=(a145+a031);
  a031=(a135*a031);
  a018=(a018+a031);
  a018=casadi_fabs(a018);
  a142=(a142*a018);
  a018=arg[4]? arg[4][36] : 0;
  a083=(a083*a018);
  a142=(a142-a083);
  a173=(a173*a142);
  if (res[1]!=0) res[1][1]=a173;
  if (res[1]!=0) res[1][2]=a145;
  a145=(2.*a127);
  a173=(a010*a009);
  a142=(a011*a008);
  a142=(a142*a014);
  a173=(a173+a142);
  a173=(a007*a173);
  a142=(a010*a008);
  a142=(a142*a014);
  a009=(a009*a011);
  a142=(a142-a009);
  a142=(a017*a142);
  a173=(a173+a142);
  a020=(a020*a022);
  a020=(a020*a008);
  a173=(a173+a020);
  a020=(a173-a146);
  a145=(a145*a020);
  a145=(a145*a129);
  a020=(2.*a131);
  a142=(a017*a010);
  a142=(a142*a022);
  a029=(a029+a142);
  a142=(a029-a034);
  a020=(a020*a142);
  a020=(a020*a133);
  a145=(a145+a020);
  a145=(a145+a155);
  a145=(a145+a150);
  a145=(a050*a145);
  a001=(a001-a050);
  a001=(a001*a136);
  a145=(a145+a001);
  if (res[2]!=0) res[2][0]=a145;
  if (res[3]!=0) res[3][0]=a152;
  a007=(a007*a022);
  a007=(a007*a011);
  a007=(a007*a008);
  a007=(a007-a126);
  a017=(a017*a010);
  a022=(a017*a022);
  a022=(a022*a008);
  a007=(a007+a022);
  a007=(2.*a007);
  a007=(a007*a127);
  a007=(a007*a129);
  a022=(a017*a014);
  a022=(a023+a022);
  a022=(-a022);
  a022=(2.*a022);
  a022=(a022*a131);
  a022=(a022*a133);
  a022=(a007+a022);
  a008=(a050*a022);
  a022=(a135*a022);
  a008=(a008+a022);
  if (res[4]!=0) res[4][0]=a008;
  a015=(2.*a015);
  a015=(a015*a127);
  a015=(a015*a129);
  a008=(a050*a015);
  a015=(a135*a015);
  a008=(a008+a015);
  if (res[4]!=0) res[4][1]=a008;
  a015=casadi_sq(a173);
  a015=(a141*a015);
  a141=(a141*a147);
  a015=(a015+a141);
  a141=casadi_sq(a029);
  a141=(a148*a141);
  a015=(a015+a141);
  a148=(a148*a149);
  a015=(a015+a148);
  a015=(a015-a153);
  a015=(a015-a156);
  a156=(a035*a173);
  a156=(a156*a127);
  a153=(a156*a129);
  a015=(a015+a153);
  a035=(a035*a029);
  a035=(a035*a131);
  a148=(a035*a133);
  a015=(a015+a148);
  a015=(a015+a163);
  a015=(a015+a165);
  a173=(a166*a173);
  a173=(a173*a127);
  a173=(a173*a146);
  a015=(a015+a173);
  a166=(a166*a029);
  a166=(a166*a131);
  a166=(a166*a034);
  a015=(a015+a166);
  a156=(a156*a167);
  a156=(a156*a129);
  a015=(a015+a156);
  a035=(a035*a167);
  a035=(a035*a133);
  a015=(a015+a035);
  a035=(a161*a167);
  a035=(a035*a146);
  a035=(a035*a129);
  a015=(a015+a035);
  a167=(a164*a167);
  a167=(a167*a034);
  a167=(a167*a133);
  a015=(a015+a167);
  a015=(a050*a015);
  a153=(a153-a157);
  a153=(a153+a148);
  a161=(a161*a146);
  a161=(a161*a129);
  a153=(a153+a161);
  a164=(a164*a034);
  a164=(a164*a133);
  a153=(a153+a164);
  a153=(a135*a153);
  a015=(a015+a153);
  if (res[5]!=0) res[5][0]=a015;
  a017=(a017*a014);
  a023=(a023+a017);
  a023=(-a023);
  a023=(2.*a023);
  a023=(a023*a131);
  a023=(a023*a133);
  a007=(a007+a023);
  a050=(a050*a007);
  a135=(a135*a007);
  a050=(a050+a135);
  a050=casadi_sq(a050);
  a160=(a160+a050);
  a008=casadi_sq(a008);
  a160=(a160+a008);
  a050=(a050/a160);
  a008=(a008/a160);
  a050=(a050+a008);
  if (res[6]!=0) res[6][0]=a050;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_outer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_outer_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_outer_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_outer_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_outer_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_outer_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_outer_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_outer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_outer_name_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_outer_name_out(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_outer_sparsity_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_outer_sparsity_out(casadi_int i) {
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

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_outer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_outer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_sample_agdi:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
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
  casadi_real a204, a205, a206, a207, a208, a209, a210;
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
  a014=arg[4]? arg[4][67] : 0;
  a015=arg[4]? arg[4][38] : 0;
  a016=5.0000000000000000e-01;
  a017=arg[4]? arg[4][37] : 0;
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
  a033=(a018*a032);
  a033=(a015+a033);
  a034=(a014*a033);
  a035=arg[4]? arg[4][69] : 0;
  a036=-5.0000000000000000e-01;
  a017=(a036*a017);
  a017=(a017*a019);
  a017=(a017*a020);
  a020=arg[4]? arg[4][35] : 0;
  a019=(a017*a020);
  a037=(a019*a032);
  a038=arg[4]? arg[4][39] : 0;
  a038=(a015*a038);
  a037=(a037-a038);
  a039=(a035*a037);
  a034=(a034+a039);
  a039=cos(a002);
  a040=(a034*a039);
  a041=arg[4]? arg[4][73] : 0;
  a042=(a041*a033);
  a043=arg[4]? arg[4][75] : 0;
  a037=(a043*a037);
  a042=(a042+a037);
  a002=sin(a002);
  a037=(a042*a002);
  a040=(a040-a037);
  a037=arg[0]? arg[0][34] : 0;
  a034=(a034/a026);
  a034=(a034*a002);
  a042=(a042/a026);
  a042=(a042*a039);
  a034=(a034+a042);
  a042=casadi_sq(a034);
  a044=(a037+a042);
  a045=arg[4]? arg[4][66] : 0;
  a046=(a045*a033);
  a047=arg[4]? arg[4][70] : 0;
  a018=(a018*a020);
  a048=(a018*a032);
  a048=(a038+a048);
  a049=(a047*a048);
  a046=(a046+a049);
  a049=(a046/a026);
  a049=(a049*a002);
  a050=arg[4]? arg[4][72] : 0;
  a033=(a050*a033);
  a051=arg[4]? arg[4][76] : 0;
  a048=(a051*a048);
  a033=(a033+a048);
  a048=(a033/a026);
  a048=(a048*a039);
  a049=(a049+a048);
  a048=casadi_sq(a049);
  a044=(a044+a048);
  a052=(a040*a044);
  a053=(a040*a034);
  a046=(a046*a039);
  a033=(a033*a002);
  a046=(a046-a033);
  a033=(a046*a049);
  a053=(a053+a033);
  a033=(a034*a053);
  a052=(a052-a033);
  a033=casadi_sq(a037);
  a054=casadi_sq(a040);
  a055=(a037*a054);
  a033=(a033+a055);
  a055=casadi_sq(a046);
  a056=(a037*a055);
  a033=(a033+a056);
  a056=(a037*a042);
  a033=(a033+a056);
  a056=(a037*a048);
  a033=(a033+a056);
  a048=(a054*a048);
  a033=(a033+a048);
  a042=(a055*a042);
  a033=(a033+a042);
  a042=-2.;
  a042=(a042*a040);
  a042=(a042*a046);
  a042=(a042*a034);
  a042=(a042*a049);
  a033=(a033+a042);
  a042=(a052/a033);
  a048=arg[2]? arg[2][68] : 0;
  a056=casadi_sq(a048);
  a057=arg[3]? arg[3][4] : 0;
  a058=(-a057);
  a059=arg[3]? arg[3][6] : 0;
  a060=1.;
  a061=arg[2]? arg[2][66] : 0;
  a062=(a060-a061);
  a063=(a039*a030);
  a064=(a002*a028);
  a065=(a064*a022);
  a065=(a063+a065);
  a066=(a025*a065);
  a067=(a006-a066);
  a068=(a030*a002);
  a069=(a068*a022);
  a070=(a039*a028);
  a069=(a069-a070);
  a071=(a029*a069);
  a067=(a067-a071);
  a072=(a021*a026);
  a072=(a072*a002);
  a067=(a067-a072);
  a073=(a067*a026);
  a073=(a073*a002);
  a073=(a073*a028);
  a074=(a024*a028);
  a074=(a074*a022);
  a073=(a073-a074);
  a070=(a070*a022);
  a074=(a070-a068);
  a075=(a025*a074);
  a076=(a007-a075);
  a063=(a063*a022);
  a064=(a064+a063);
  a063=(a029*a064);
  a076=(a076-a063);
  a077=(a021*a039);
  a077=(a077*a026);
  a076=(a076-a077);
  a078=(a076*a039);
  a079=(a078*a026);
  a079=(a079*a028);
  a073=(a073+a079);
  a073=(a062*a073);
  a079=(a061*a024);
  a080=(a079*a028);
  a080=(a080*a022);
  a073=(a073-a080);
  a080=arg[0]? arg[0][37] : 0;
  a081=(a024*a026);
  a082=(a067*a002);
  a082=(a082*a022);
  a082=(a081+a082);
  a078=(a078*a022);
  a082=(a082+a078);
  a082=(a062*a082);
  a078=(a079*a026);
  a082=(a082+a078);
  a078=casadi_sq(a082);
  a083=(a080+a078);
  a084=(a073*a083);
  a085=(a073*a082);
  a086=(a082*a085);
  a084=(a084-a086);
  a086=casadi_sq(a080);
  a087=casadi_sq(a073);
  a088=(a080*a087);
  a086=(a086+a088);
  a088=(a064*a076);
  a089=(a069*a067);
  a088=(a088+a089);
  a089=(a024*a030);
  a089=(a089*a026);
  a088=(a088+a089);
  a088=(a062*a088);
  a079=(a079*a030);
  a079=(a079*a026);
  a088=(a088+a079);
  a079=casadi_sq(a088);
  a089=(a080*a079);
  a086=(a086+a089);
  a089=(a080*a078);
  a086=(a086+a089);
  a078=(a079*a078);
  a086=(a086+a078);
  a078=(a084/a086);
  a081=(a081*a028);
  a081=(a025+a081);
  a081=(a061*a081);
  a089=(a025-a081);
  a090=(a006*a065);
  a091=(a007*a074);
  a090=(a090+a091);
  a091=(a005*a026);
  a091=(a091*a028);
  a090=(a090+a091);
  a090=(a062*a090);
  a089=(a089-a090);
  a091=casadi_sq(a067);
  a091=(a032+a091);
  a092=casadi_sq(a076);
  a091=(a091+a092);
  a092=sqrt(a091);
  a093=arg[3]? arg[3][5] : 0;
  a094=sin(a093);
  a095=(a092*a094);
  a096=arg[1]? arg[1][2] : 0;
  a097=(a096-a025);
  a098=arg[2]? arg[2][56] : 0;
  a099=arg[1]? arg[1][0] : 0;
  a000=(a000-a099);
  a099=(a098*a000);
  a100=(a097-a099);
  a101=(-a095);
  a100=casadi_fmax(a100,a101);
  a100=casadi_fmin(a095,a100);
  a089=(a089+a100);
  a100=arg[2]? arg[2][64] : 0;
  a101=arg[0]? arg[0][42] : 0;
  a102=arg[2]? arg[2][59] : 0;
  a103=(a101+a102);
  a104=(a100*a103);
  a105=-1.;
  a106=arg[2]? arg[2][60] : 0;
  a107=(a106/a103);
  a108=arg[0]? arg[0][38] : 0;
  a109=(a108*a098);
  a109=(a000+a109);
  a107=(a107*a109);
  a107=casadi_fmax(a105,a107);
  a107=casadi_fmin(a060,a107);
  a104=(a104*a107);
  a089=(a089-a104);
  a104=(a078*a089);
  a107=(a073*a085);
  a087=(a080+a087);
  a087=(a087+a079);
  a087=(a082*a087);
  a107=(a107-a087);
  a087=(a107/a086);
  a079=(a024*a022);
  a079=(a021-a079);
  a061=(a061*a079);
  a079=(a021-a061);
  a110=(a006*a026);
  a110=(a110*a002);
  a111=(a005*a022);
  a110=(a110-a111);
  a111=(a007*a039);
  a111=(a111*a026);
  a110=(a110+a111);
  a062=(a062*a110);
  a079=(a079-a062);
  a110=sin(a057);
  a092=(a092*a110);
  a110=arg[1]? arg[1][3] : 0;
  a111=(a110-a021);
  a112=arg[1]? arg[1][1] : 0;
  a001=(a001-a112);
  a112=(a098*a001);
  a111=(a111-a112);
  a113=(-a092);
  a111=casadi_fmax(a111,a113);
  a111=casadi_fmin(a092,a111);
  a079=(a079+a111);
  a111=arg[0]? arg[0][43] : 0;
  a113=(a111+a102);
  a114=(a100*a113);
  a115=(a106/a113);
  a116=arg[0]? arg[0][39] : 0;
  a117=(a116*a098);
  a117=(a001+a117);
  a115=(a115*a117);
  a115=casadi_fmax(a105,a115);
  a115=casadi_fmin(a060,a115);
  a114=(a114*a115);
  a079=(a079-a114);
  a114=(a087*a079);
  a104=(a104+a114);
  a114=(-a059);
  a104=casadi_fmax(a104,a114);
  a059=casadi_fmin(a059,a104);
  a104=(a003+a059);
  a058=casadi_fmax(a058,a104);
  a058=casadi_fmin(a057,a058);
  a114=arg[0]? arg[0][16] : 0;
  a115=(a058-a114);
  a115=(a056*a115);
  a048=(2.*a048);
  a118=arg[2]? arg[2][69] : 0;
  a048=(a048*a118);
  a104=casadi_fabs(a104);
  a104=(a104<=a057);
  a057=arg[2]? arg[2][67] : 0;
  a118=(a025-a096);
  a118=(a118+a099);
  a118=casadi_fabs(a118);
  a118=(a118<=a095);
  a095=arg[1]? arg[1][4] : 0;
  a081=(a081-a096);
  a081=(a081+a090);
  a081=(a098*a081);
  a095=(a095-a081);
  a078=(a078*a095);
  a078=(a118?a078:0);
  a081=(a021-a110);
  a081=(a081+a112);
  a081=casadi_fabs(a081);
  a081=(a081<=a092);
  a092=arg[1]? arg[1][5] : 0;
  a061=(a061-a110);
  a061=(a061+a062);
  a098=(a098*a061);
  a092=(a092-a098);
  a087=(a087*a092);
  a087=(a081?a087:0);
  a078=(a078+a087);
  a078=(a057*a078);
  a104=(a104?a078:0);
  a078=arg[0]? arg[0][18] : 0;
  a104=(a104-a078);
  a104=(a048*a104);
  a115=(a115+a104);
  a104=arg[4]? arg[4][71] : 0;
  a087=arg[4]? arg[4][12] : 0;
  a098=(a087*a022);
  a061=(a015+a098);
  a062=arg[4]? arg[4][20] : 0;
  a110=(a062*a010);
  a112=arg[4]? arg[4][14] : 0;
  a090=arg[2]? arg[2][55] : 0;
  a096=(a112*a090);
  a096=(a096*a067);
  a096=(a110+a096);
  a099=(a010*a096);
  a061=(a061-a099);
  a099=arg[4]? arg[4][13] : 0;
  a119=(a066+a071);
  a119=(a119+a072);
  a120=(a010*a119);
  a121=(a075+a063);
  a121=(a121+a077);
  a122=(a009*a121);
  a120=(a120-a122);
  a120=(a099*a120);
  a061=(a061-a120);
  a122=arg[4]? arg[4][19] : 0;
  a123=(a122*a009);
  a124=arg[4]? arg[4][15] : 0;
  a125=(a124*a090);
  a125=(a125*a076);
  a125=(a123+a125);
  a126=(a009*a125);
  a061=(a061+a126);
  a126=arg[4]? arg[4][21] : 0;
  a126=(a126*a024);
  a127=casadi_fabs(a024);
  a126=(a126*a127);
  a061=(a061+a126);
  a127=arg[4]? arg[4][2] : 0;
  a128=(a127*a010);
  a129=(a128*a006);
  a061=(a061+a129);
  a130=arg[4]? arg[4][6] : 0;
  a131=(a127*a130);
  a132=casadi_sq(a009);
  a133=(a131*a132);
  a061=(a061+a133);
  a134=casadi_sq(a010);
  a131=(a131*a134);
  a061=(a061+a131);
  a135=arg[4]? arg[4][1] : 0;
  a135=(a135*a127);
  a136=(a135*a022);
  a061=(a061-a136);
  a137=(a127*a009);
  a138=(a137*a007);
  a061=(a061-a138);
  a139=(a127*a008);
  a140=(a139*a009);
  a141=arg[4]? arg[4][7] : 0;
  a142=(a140*a141);
  a061=(a061-a142);
  a143=(a139*a010);
  a144=arg[4]? arg[4][8] : 0;
  a145=(a143*a144);
  a061=(a061-a145);
  a104=(a104*a061);
  a146=(a099*a010);
  a146=(a146*a024);
  a147=(a008*a125);
  a121=(a008*a121);
  a027=(a027-a023);
  a027=(a027+a031);
  a031=(a010*a027);
  a121=(a121-a031);
  a031=(a112*a121);
  a147=(a147+a031);
  a147=(a146-a147);
  a023=arg[4]? arg[4][24] : 0;
  a023=(a023*a010);
  a148=casadi_fabs(a010);
  a023=(a023*a148);
  a147=(a147+a023);
  a149=(a139*a007);
  a147=(a147+a149);
  a150=(a127*a141);
  a151=casadi_sq(a008);
  a152=(a150*a151);
  a147=(a147+a152);
  a150=(a150*a134);
  a147=(a147+a150);
  a153=(a087*a026);
  a153=(a153*a002);
  a147=(a147-a153);
  a128=(a128*a005);
  a147=(a147-a128);
  a154=arg[4]? arg[4][31] : 0;
  a155=(a154*a090);
  a155=(a155*a024);
  a155=(a155*a067);
  a147=(a147+a155);
  a155=arg[4]? arg[4][22] : 0;
  a156=(a155*a090);
  a156=(a156*a067);
  a157=(a066-a006);
  a157=(a157+a071);
  a157=(a157+a072);
  a158=(a090*a157);
  a158=casadi_fabs(a158);
  a156=(a156*a158);
  a147=(a147+a156);
  a156=(a135*a026);
  a156=(a156*a002);
  a147=(a147+a156);
  a140=(a140*a130);
  a147=(a147-a140);
  a159=(a137*a010);
  a160=(a159*a144);
  a147=(a147-a160);
  a161=(a090*a067);
  a162=(a010*a020);
  a161=(a161+a162);
  a163=(a017*a161);
  a163=(a163*a024);
  a147=(a147+a163);
  a050=(a050*a147);
  a104=(a104+a050);
  a050=(a008*a096);
  a027=(a009*a027);
  a119=(a008*a119);
  a027=(a027-a119);
  a119=(a124*a027);
  a050=(a050-a119);
  a163=arg[4]? arg[4][25] : 0;
  a163=(a163*a009);
  a164=casadi_fabs(a009);
  a163=(a163*a164);
  a050=(a050+a163);
  a137=(a137*a005);
  a050=(a050+a137);
  a127=(a127*a144);
  a151=(a127*a151);
  a050=(a050+a151);
  a127=(a127*a132);
  a050=(a050+a127);
  a165=(a087*a039);
  a165=(a165*a026);
  a050=(a050-a165);
  a166=(a099*a009);
  a166=(a166*a024);
  a050=(a050-a166);
  a139=(a139*a006);
  a050=(a050-a139);
  a167=arg[4]? arg[4][32] : 0;
  a168=(a167*a090);
  a168=(a168*a024);
  a168=(a168*a076);
  a050=(a050+a168);
  a168=arg[4]? arg[4][23] : 0;
  a169=(a168*a090);
  a169=(a169*a076);
  a170=(a063-a007);
  a068=(a068-a070);
  a068=(a025*a068);
  a170=(a170-a068);
  a170=(a170+a077);
  a068=(a090*a170);
  a068=casadi_fabs(a068);
  a169=(a169*a068);
  a050=(a050+a169);
  a169=(a135*a039);
  a169=(a169*a026);
  a050=(a050+a169);
  a143=(a143*a130);
  a050=(a050-a143);
  a159=(a159*a141);
  a050=(a050-a159);
  a070=(a090*a076);
  a020=(a009*a020);
  a070=(a070-a020);
  a171=(a017*a070);
  a171=(a171*a024);
  a050=(a050+a171);
  a041=(a041*a050);
  a104=(a104+a041);
  a041=arg[4]? arg[4][74] : 0;
  a171=arg[4]? arg[4][40] : 0;
  a172=arg[4]? arg[4][17] : 0;
  a172=(a172*a009);
  a173=(a122*a090);
  a173=(a173*a076);
  a173=(a172+a173);
  a174=(a010*a173);
  a174=(a171-a174);
  a175=arg[4]? arg[4][18] : 0;
  a175=(a175*a010);
  a176=(a062*a090);
  a176=(a176*a067);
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
  a180=(a090*a096);
  a180=(a180*a076);
  a174=(a174-a180);
  a180=arg[4]? arg[4][5] : 0;
  a181=(a180*a009);
  a181=(a181*a010);
  a174=(a174-a181);
  a182=(a090*a125);
  a182=(a182*a067);
  a174=(a174+a182);
  a182=arg[4]? arg[4][11] : 0;
  a182=(a087*a182);
  a183=(a182*a026);
  a183=(a183*a002);
  a174=(a174+a183);
  a184=(a137*a141);
  a174=(a174+a184);
  a185=(a128*a144);
  a174=(a174+a185);
  a186=arg[4]? arg[4][10] : 0;
  a186=(a087*a186);
  a187=(a186*a039);
  a187=(a187*a026);
  a174=(a174-a187);
  a188=(a139*a141);
  a174=(a174-a188);
  a189=(a149*a144);
  a174=(a174-a189);
  a190=(a135*a141);
  a191=(a190*a039);
  a191=(a191*a026);
  a174=(a174+a191);
  a192=(a135*a144);
  a193=(a192*a026);
  a193=(a193*a002);
  a174=(a174-a193);
  a041=(a041*a174);
  a104=(a104+a041);
  a182=(a182*a022);
  a176=(a008*a176);
  a125=(a125*a024);
  a176=(a176+a125);
  a027=(a122*a027);
  a176=(a176+a027);
  a176=(a182-a176);
  a180=(a180*a008);
  a180=(a180*a010);
  a176=(a176+a180);
  a125=arg[4]? arg[4][16] : 0;
  a125=(a125*a008);
  a041=(a125*a010);
  a176=(a176+a041);
  a194=arg[4]? arg[4][28] : 0;
  a194=(a194*a009);
  a194=(a194*a164);
  a176=(a176+a194);
  a164=arg[4]? arg[4][3] : 0;
  a164=(a164*a008);
  a195=(a164*a010);
  a176=(a176-a195);
  a196=arg[4]? arg[4][9] : 0;
  a087=(a087*a196);
  a196=(a087*a039);
  a196=(a196*a026);
  a176=(a176+a196);
  a197=arg[4]? arg[4][33] : 0;
  a198=(a197*a090);
  a198=(a198*a024);
  a198=(a198*a076);
  a176=(a176+a198);
  a198=arg[4]? arg[4][26] : 0;
  a199=(a198*a090);
  a199=(a199*a076);
  a199=(a199*a068);
  a176=(a176+a199);
  a199=(a099*a090);
  a199=(a199*a024);
  a068=(a199*a076);
  a176=(a176+a068);
  a068=(a139*a130);
  a176=(a176+a068);
  a200=(a129*a144);
  a176=(a176+a200);
  a192=(a192*a022);
  a176=(a176-a192);
  a201=(a137*a130);
  a176=(a176-a201);
  a144=(a138*a144);
  a176=(a176-a144);
  a135=(a135*a130);
  a202=(a135*a039);
  a202=(a202*a026);
  a176=(a176-a202);
  a070=(a018*a070);
  a070=(a070*a024);
  a176=(a176+a070);
  a043=(a043*a176);
  a104=(a104+a043);
  a173=(a008*a173);
  a121=(a062*a121);
  a173=(a173-a121);
  a096=(a096*a024);
  a173=(a173+a096);
  a164=(a164*a009);
  a173=(a173+a164);
  a096=arg[4]? arg[4][29] : 0;
  a096=(a096*a010);
  a096=(a096*a148);
  a173=(a173+a096);
  a186=(a186*a022);
  a173=(a173-a186);
  a177=(a177*a008);
  a177=(a177*a009);
  a173=(a173-a177);
  a125=(a125*a009);
  a173=(a173-a125);
  a148=arg[4]? arg[4][34] : 0;
  a043=(a148*a090);
  a043=(a043*a024);
  a043=(a043*a067);
  a173=(a173+a043);
  a043=arg[4]? arg[4][27] : 0;
  a090=(a043*a090);
  a090=(a090*a067);
  a090=(a090*a158);
  a173=(a173+a090);
  a190=(a190*a022);
  a173=(a173+a190);
  a090=(a149*a130);
  a173=(a173+a090);
  a158=(a138*a141);
  a173=(a173+a158);
  a087=(a087*a026);
  a087=(a087*a002);
  a173=(a173-a087);
  a199=(a199*a067);
  a173=(a173-a199);
  a130=(a128*a130);
  a173=(a173-a130);
  a141=(a129*a141);
  a173=(a173-a141);
  a135=(a135*a026);
  a135=(a135*a002);
  a173=(a173+a135);
  a161=(a019*a161);
  a161=(a161*a024);
  a173=(a173+a161);
  a051=(a051*a173);
  a104=(a104+a051);
  a051=(a104*a002);
  a051=(a115+a051);
  a161=arg[2]? arg[2][44] : 0;
  a199=(a161*a078);
  a051=(a051+a199);
  a199=arg[2]? arg[2][45] : 0;
  a070=(a199*a114);
  a051=(a051+a070);
  a070=arg[4]? arg[4][65] : 0;
  a070=(a070*a061);
  a045=(a045*a147);
  a070=(a070+a045);
  a014=(a014*a050);
  a070=(a070+a014);
  a014=arg[4]? arg[4][68] : 0;
  a014=(a014*a174);
  a070=(a070+a014);
  a035=(a035*a176);
  a070=(a070+a035);
  a047=(a047*a173);
  a070=(a070+a047);
  a047=(a070*a039);
  a051=(a051-a047);
  a047=(a199*a003);
  a051=(a051-a047);
  a047=(a161*a010);
  a173=(a047*a002);
  a051=(a051+a173);
  a173=(a008*a009);
  a035=(a173*a002);
  a051=(a051+a035);
  a035=(a008*a010);
  a176=(a035*a039);
  a051=(a051+a176);
  a176=casadi_sq(a002);
  a014=(a132*a176);
  a174=tan(a003);
  a014=(a014*a174);
  a051=(a051+a014);
  a014=casadi_sq(a039);
  a050=(a134*a014);
  a050=(a050*a174);
  a051=(a051+a050);
  a050=(a161*a009);
  a045=(a050*a039);
  a051=(a051-a045);
  a045=(2.*a009);
  a045=(a045*a010);
  a045=(a045*a039);
  a045=(a045*a002);
  a045=(a045*a174);
  a051=(a051+a045);
  a045=arg[2]? arg[2][53] : 0;
  a147=arg[0]? arg[0][40] : 0;
  a061=arg[2]? arg[2][48] : 0;
  a203=(a147+a061);
  a204=(a045*a203);
  a205=arg[2]? arg[2][49] : 0;
  a206=(a205/a203);
  a207=(a009*a039);
  a207=(a207-a078);
  a208=(a010*a002);
  a207=(a207-a208);
  a208=arg[0]? arg[0][35] : 0;
  a209=(a208*a199);
  a207=(a207+a209);
  a003=(a003-a114);
  a209=(a161*a003);
  a207=(a207+a209);
  a206=(a206*a207);
  a206=casadi_fmax(a105,a206);
  a206=casadi_fmin(a060,a206);
  a204=(a204*a206);
  a051=(a051-a204);
  a042=(a042*a051);
  a054=(a037+a054);
  a054=(a054+a055);
  a055=(a034*a054);
  a204=(a040*a053);
  a055=(a055-a204);
  a204=(a055/a033);
  a206=(-a094);
  a091=pow(a091,a036);
  a091=(a091*a097);
  a206=casadi_fmax(a206,a091);
  a094=casadi_fmin(a094,a206);
  a094=asin(a094);
  a206=arg[0]? arg[0][17] : 0;
  a091=(a094-a206);
  a097=(-a093);
  a036=(a004-a094);
  a209=arg[3]? arg[3][7] : 0;
  a083=(a088*a083);
  a210=(a083/a086);
  a089=(a210*a089);
  a085=(a088*a085);
  a085=(a085/a086);
  a079=(a085*a079);
  a089=(a089+a079);
  a079=(-a209);
  a089=casadi_fmax(a089,a079);
  a209=casadi_fmin(a209,a089);
  a036=(a036+a209);
  a097=casadi_fmax(a097,a036);
  a097=casadi_fmin(a093,a097);
  a091=(a091+a097);
  a056=(a056*a091);
  a036=casadi_fabs(a036);
  a036=(a036<=a093);
  a210=(a210*a095);
  a118=(a118?a210:0);
  a085=(a085*a092);
  a081=(a081?a085:0);
  a118=(a118+a081);
  a057=(a057*a118);
  a036=(a036?a057:0);
  a057=arg[0]? arg[0][19] : 0;
  a036=(a036-a057);
  a048=(a048*a036);
  a056=(a056+a048);
  a048=(a161*a057);
  a048=(a056+a048);
  a036=(a199*a206);
  a048=(a048+a036);
  a036=(a199*a004);
  a048=(a048-a036);
  a070=(a070/a026);
  a070=(a070*a002);
  a048=(a048-a070);
  a104=(a104/a026);
  a104=(a104*a039);
  a048=(a048-a104);
  a035=(a035/a026);
  a035=(a035*a002);
  a048=(a048+a035);
  a050=(a050/a026);
  a050=(a050*a002);
  a048=(a048-a050);
  a047=(a047/a026);
  a047=(a047*a039);
  a048=(a048-a047);
  a173=(a173/a026);
  a173=(a173*a039);
  a048=(a048-a173);
  a173=(a009*a010);
  a047=(a173/a026);
  a047=(a047*a176);
  a047=(a047*a174);
  a048=(a048+a047);
  a047=casadi_sq(a026);
  a050=(a173/a047);
  a050=(a050*a176);
  a050=(a050*a022);
  a048=(a048+a050);
  a050=(a134/a026);
  a050=(a050*a039);
  a050=(a050*a002);
  a050=(a050*a174);
  a048=(a048+a050);
  a134=(a134/a047);
  a134=(a134*a039);
  a134=(a134*a002);
  a134=(a134*a022);
  a048=(a048+a134);
  a173=(a173*a014);
  a014=(a173/a026);
  a014=(a014*a174);
  a048=(a048-a014);
  a173=(a173/a047);
  a173=(a173*a022);
  a048=(a048-a173);
  a173=(a132/a026);
  a173=(a173*a039);
  a173=(a173*a002);
  a173=(a173*a174);
  a048=(a048-a173);
  a132=(a132/a047);
  a132=(a132*a039);
  a132=(a132*a002);
  a132=(a132*a022);
  a048=(a048-a132);
  a132=arg[0]? arg[0][41] : 0;
  a047=(a132+a061);
  a173=(a045*a047);
  a174=(a205/a047);
  a014=(a009/a026);
  a014=(a014*a002);
  a014=(a014-a057);
  a134=(a010/a026);
  a134=(a134*a039);
  a014=(a014+a134);
  a134=arg[0]? arg[0][36] : 0;
  a199=(a134*a199);
  a014=(a014+a199);
  a004=(a004-a206);
  a161=(a161*a004);
  a014=(a014+a161);
  a174=(a174*a014);
  a105=casadi_fmax(a105,a174);
  a060=casadi_fmin(a060,a105);
  a173=(a173*a060);
  a048=(a048-a173);
  a204=(a204*a048);
  a042=(a042+a204);
  a204=(-a013);
  a042=casadi_fmax(a042,a204);
  a042=casadi_fmin(a013,a042);
  if (res[0]!=0) res[0][14]=a042;
  a044=(a046*a044);
  a042=(a049*a053);
  a044=(a044-a042);
  a042=(a044/a033);
  a042=(a042*a051);
  a054=(a049*a054);
  a053=(a046*a053);
  a054=(a054-a053);
  a053=(a054/a033);
  a053=(a053*a048);
  a042=(a042+a053);
  a042=casadi_fmax(a042,a204);
  a013=casadi_fmin(a013,a042);
  if (res[0]!=0) res[0][15]=a013;
  a013=arg[3]? arg[3][0] : 0;
  a042=(a013*a078);
  a114=(a114+a042);
  a042=(a016*a115);
  a204=casadi_sq(a013);
  a042=(a042*a204);
  a114=(a114+a042);
  if (res[0]!=0) res[0][16]=a114;
  a114=(a013*a057);
  a206=(a206+a114);
  a114=(a016*a056);
  a114=(a114*a204);
  a206=(a206+a114);
  if (res[0]!=0) res[0][17]=a206;
  a115=(a013*a115);
  a078=(a078+a115);
  if (res[0]!=0) res[0][18]=a078;
  a056=(a013*a056);
  a057=(a057+a056);
  if (res[0]!=0) res[0][19]=a057;
  a057=arg[0]? arg[0][20] : 0;
  if (res[0]!=0) res[0][20]=a057;
  a057=arg[0]? arg[0][21] : 0;
  if (res[0]!=0) res[0][21]=a057;
  a057=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][22]=a057;
  a057=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][23]=a057;
  a057=arg[0]? arg[0][24] : 0;
  if (res[0]!=0) res[0][24]=a057;
  a057=arg[0]? arg[0][25] : 0;
  if (res[0]!=0) res[0][25]=a057;
  a057=arg[0]? arg[0][26] : 0;
  if (res[0]!=0) res[0][26]=a057;
  a057=arg[0]? arg[0][27] : 0;
  if (res[0]!=0) res[0][27]=a057;
  a057=arg[0]? arg[0][28] : 0;
  a056=arg[4]? arg[4][41] : 0;
  a112=(a112*a067);
  a110=(a110+a112);
  a112=(a010*a110);
  a098=(a098-a112);
  a098=(a098-a120);
  a124=(a124*a076);
  a123=(a123+a124);
  a124=(a009*a123);
  a098=(a098+a124);
  a124=cos(a012);
  a124=(a015*a124);
  a120=cos(a011);
  a124=(a124*a120);
  a098=(a098+a124);
  a098=(a098+a126);
  a098=(a098+a129);
  a098=(a098+a133);
  a098=(a098+a131);
  a098=(a098-a136);
  a098=(a098-a138);
  a098=(a098-a142);
  a098=(a098-a145);
  a056=(a056*a098);
  a145=arg[4]? arg[4][42] : 0;
  a142=(a015*a120);
  a138=sin(a012);
  a142=(a142*a138);
  a136=(a008*a123);
  a136=(a136+a031);
  a142=(a142-a136);
  a142=(a142+a146);
  a142=(a142+a023);
  a154=(a154*a024);
  a154=(a154*a067);
  a142=(a142+a154);
  a155=(a155*a067);
  a157=casadi_fabs(a157);
  a155=(a155*a157);
  a142=(a142+a155);
  a142=(a142+a149);
  a142=(a142+a152);
  a142=(a142+a150);
  a142=(a142-a153);
  a142=(a142-a128);
  a142=(a142+a156);
  a142=(a142-a140);
  a142=(a142-a160);
  a162=(a006+a162);
  a162=(a162-a066);
  a162=(a162-a071);
  a162=(a162-a072);
  a162=(a024*a162);
  a012=(a012*a032);
  a162=(a162-a012);
  a012=(a017*a162);
  a142=(a142+a012);
  a145=(a145*a142);
  a056=(a056+a145);
  a145=arg[4]? arg[4][43] : 0;
  a012=sin(a011);
  a015=(a015*a012);
  a015=(a015-a119);
  a119=(a008*a110);
  a015=(a015+a119);
  a015=(a015+a163);
  a167=(a167*a024);
  a167=(a167*a076);
  a015=(a015+a167);
  a168=(a168*a076);
  a170=casadi_fabs(a170);
  a168=(a168*a170);
  a015=(a015+a168);
  a015=(a015+a137);
  a015=(a015+a151);
  a015=(a015+a127);
  a015=(a015-a165);
  a015=(a015-a166);
  a015=(a015-a139);
  a015=(a015+a169);
  a015=(a015-a143);
  a015=(a015-a159);
  a020=(a007-a020);
  a020=(a020-a075);
  a020=(a020-a063);
  a020=(a020-a077);
  a020=(a024*a020);
  a011=(a011*a032);
  a020=(a020-a011);
  a017=(a017*a020);
  a015=(a015+a017);
  a145=(a145*a015);
  a056=(a056+a145);
  a145=arg[4]? arg[4][44] : 0;
  a122=(a122*a076);
  a172=(a172+a122);
  a010=(a010*a172);
  a171=(a171-a010);
  a010=(a110*a076);
  a171=(a171-a010);
  a062=(a062*a067);
  a175=(a175+a062);
  a009=(a009*a175);
  a171=(a171+a009);
  a009=(a123*a067);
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
  a145=(a145*a171);
  a056=(a056+a145);
  a145=arg[4]? arg[4][45] : 0;
  a175=(a008*a175);
  a123=(a123*a024);
  a175=(a175+a123);
  a175=(a175+a027);
  a182=(a182-a175);
  a182=(a182+a180);
  a182=(a182+a041);
  a182=(a182+a194);
  a197=(a197*a024);
  a197=(a197*a076);
  a182=(a182+a197);
  a198=(a198*a076);
  a198=(a198*a170);
  a182=(a182+a198);
  a099=(a099*a024);
  a076=(a099*a076);
  a182=(a182+a076);
  a182=(a182-a195);
  a012=(a038*a012);
  a182=(a182-a012);
  a182=(a182+a196);
  a182=(a182+a068);
  a182=(a182+a200);
  a182=(a182-a192);
  a182=(a182-a201);
  a182=(a182-a144);
  a018=(a018*a020);
  a182=(a182+a018);
  a182=(a182-a202);
  a145=(a145*a182);
  a056=(a056+a145);
  a145=arg[4]? arg[4][46] : 0;
  a008=(a008*a172);
  a008=(a008-a121);
  a110=(a110*a024);
  a008=(a008+a110);
  a008=(a008+a164);
  a008=(a008+a096);
  a148=(a148*a024);
  a148=(a148*a067);
  a008=(a008+a148);
  a043=(a043*a067);
  a043=(a043*a157);
  a008=(a008+a043);
  a008=(a008-a186);
  a008=(a008-a177);
  a008=(a008-a125);
  a099=(a099*a067);
  a008=(a008-a099);
  a038=(a038*a120);
  a038=(a038*a138);
  a008=(a008+a038);
  a008=(a008+a190);
  a008=(a008+a090);
  a008=(a008+a158);
  a008=(a008-a087);
  a008=(a008-a130);
  a008=(a008-a141);
  a008=(a008+a135);
  a019=(a019*a162);
  a008=(a008+a019);
  a145=(a145*a008);
  a056=(a056+a145);
  a145=arg[2]? arg[2][41] : 0;
  a005=(a005-a057);
  a019=(a145*a005);
  a056=(a056+a019);
  a056=(a013*a056);
  a057=(a057+a056);
  if (res[0]!=0) res[0][28]=a057;
  a057=arg[0]? arg[0][29] : 0;
  a056=arg[4]? arg[4][47] : 0;
  a056=(a056*a098);
  a019=arg[4]? arg[4][48] : 0;
  a019=(a019*a142);
  a056=(a056+a019);
  a019=arg[4]? arg[4][49] : 0;
  a019=(a019*a015);
  a056=(a056+a019);
  a019=arg[4]? arg[4][50] : 0;
  a019=(a019*a171);
  a056=(a056+a019);
  a019=arg[4]? arg[4][51] : 0;
  a019=(a019*a182);
  a056=(a056+a019);
  a019=arg[4]? arg[4][52] : 0;
  a019=(a019*a008);
  a056=(a056+a019);
  a006=(a006-a057);
  a019=(a145*a006);
  a056=(a056+a019);
  a056=(a013*a056);
  a057=(a057+a056);
  if (res[0]!=0) res[0][29]=a057;
  a057=arg[0]? arg[0][30] : 0;
  a056=arg[4]? arg[4][53] : 0;
  a056=(a056*a098);
  a098=arg[4]? arg[4][54] : 0;
  a098=(a098*a142);
  a056=(a056+a098);
  a098=arg[4]? arg[4][55] : 0;
  a098=(a098*a015);
  a056=(a056+a098);
  a098=arg[4]? arg[4][56] : 0;
  a098=(a098*a171);
  a056=(a056+a098);
  a098=arg[4]? arg[4][57] : 0;
  a098=(a098*a182);
  a056=(a056+a098);
  a098=arg[4]? arg[4][58] : 0;
  a098=(a098*a008);
  a056=(a056+a098);
  a007=(a007-a057);
  a145=(a145*a007);
  a056=(a056+a145);
  a056=(a013*a056);
  a057=(a057+a056);
  if (res[0]!=0) res[0][30]=a057;
  a057=arg[2]? arg[2][42] : 0;
  a056=arg[2]? arg[2][43] : 0;
  a057=(a057*a056);
  a069=(a006*a069);
  a064=(a007*a064);
  a069=(a069+a064);
  a030=(a005*a030);
  a030=(a030*a026);
  a069=(a069+a030);
  a069=(a057*a069);
  a069=(a013*a069);
  a029=(a029+a069);
  if (res[0]!=0) res[0][31]=a029;
  a065=(a006*a065);
  a074=(a007*a074);
  a065=(a065+a074);
  a074=(a005*a026);
  a074=(a074*a028);
  a065=(a065+a074);
  a065=(a057*a065);
  a065=(a013*a065);
  a025=(a025+a065);
  if (res[0]!=0) res[0][32]=a025;
  a006=(a006*a026);
  a006=(a006*a002);
  a005=(a005*a022);
  a006=(a006-a005);
  a007=(a007*a039);
  a007=(a007*a026);
  a006=(a006+a007);
  a057=(a057*a006);
  a057=(a013*a057);
  a021=(a021+a057);
  if (res[0]!=0) res[0][33]=a021;
  a021=arg[2]? arg[2][46] : 0;
  a057=arg[2]? arg[2][47] : 0;
  a006=casadi_sq(a003);
  a057=(a057+a006);
  a006=casadi_sq(a004);
  a057=(a057+a006);
  a021=(a021/a057);
  a021=(a021-a037);
  a021=(a013*a021);
  a037=(a037+a021);
  if (res[0]!=0) res[0][34]=a037;
  a037=casadi_fabs(a207);
  a203=(a203/a205);
  a021=(a037<=a203);
  a003=(a013*a003);
  a021=(a021?a003:0);
  a208=(a208+a021);
  if (res[0]!=0) res[0][35]=a208;
  a208=casadi_fabs(a014);
  a047=(a047/a205);
  a205=(a208<=a047);
  a004=(a013*a004);
  a205=(a205?a004:0);
  a134=(a134+a205);
  if (res[0]!=0) res[0][36]=a134;
  a134=arg[2]? arg[2][57] : 0;
  a205=arg[2]? arg[2][58] : 0;
  a004=casadi_sq(a000);
  a205=(a205+a004);
  a004=casadi_sq(a001);
  a205=(a205+a004);
  a134=(a134/a205);
  a134=(a134-a080);
  a134=(a013*a134);
  a080=(a080+a134);
  if (res[0]!=0) res[0][37]=a080;
  a080=casadi_fabs(a109);
  a103=(a103/a106);
  a134=(a080<=a103);
  a000=(a013*a000);
  a134=(a134?a000:0);
  a108=(a108+a134);
  if (res[0]!=0) res[0][38]=a108;
  a108=casadi_fabs(a117);
  a113=(a113/a106);
  a106=(a108<=a113);
  a001=(a013*a001);
  a106=(a106?a001:0);
  a116=(a116+a106);
  if (res[0]!=0) res[0][39]=a116;
  a116=arg[2]? arg[2][52] : 0;
  a106=0.;
  a001=arg[2]? arg[2][54] : 0;
  a001=(a001*a045);
  a203=(a203<a037);
  a045=arg[2]? arg[2][50] : 0;
  a134=arg[0]? arg[0][44] : 0;
  a134=casadi_fabs(a134);
  a037=(a037-a134);
  a037=(a037/a013);
  a037=(a061+a037);
  a037=casadi_fmax(a106,a037);
  a037=casadi_fmin(a116,a037);
  a037=(a045*a037);
  a203=(a203?a037:0);
  a037=arg[2]? arg[2][51] : 0;
  a134=(a147*a037);
  a203=(a203-a134);
  a203=(a001*a203);
  a203=(a203*a013);
  a147=(a147+a203);
  a147=casadi_fmax(a106,a147);
  a147=casadi_fmin(a116,a147);
  if (res[0]!=0) res[0][40]=a147;
  a047=(a047<a208);
  a147=arg[0]? arg[0][45] : 0;
  a147=casadi_fabs(a147);
  a208=(a208-a147);
  a208=(a208/a013);
  a061=(a061+a208);
  a061=casadi_fmax(a106,a061);
  a061=casadi_fmin(a116,a061);
  a045=(a045*a061);
  a047=(a047?a045:0);
  a037=(a132*a037);
  a047=(a047-a037);
  a001=(a001*a047);
  a001=(a001*a013);
  a132=(a132+a001);
  a132=casadi_fmax(a106,a132);
  a116=casadi_fmin(a116,a132);
  if (res[0]!=0) res[0][41]=a116;
  a116=arg[2]? arg[2][63] : 0;
  a132=arg[2]? arg[2][65] : 0;
  a132=(a132*a100);
  a103=(a103<a080);
  a100=arg[2]? arg[2][61] : 0;
  a001=arg[0]? arg[0][46] : 0;
  a001=casadi_fabs(a001);
  a080=(a080-a001);
  a080=(a080/a013);
  a080=(a102+a080);
  a080=casadi_fmax(a106,a080);
  a080=casadi_fmin(a116,a080);
  a080=(a100*a080);
  a103=(a103?a080:0);
  a080=arg[2]? arg[2][62] : 0;
  a001=(a101*a080);
  a103=(a103-a001);
  a103=(a132*a103);
  a103=(a103*a013);
  a101=(a101+a103);
  a101=casadi_fmax(a106,a101);
  a101=casadi_fmin(a116,a101);
  if (res[0]!=0) res[0][42]=a101;
  a113=(a113<a108);
  a101=arg[0]? arg[0][47] : 0;
  a101=casadi_fabs(a101);
  a108=(a108-a101);
  a108=(a108/a013);
  a102=(a102+a108);
  a102=casadi_fmax(a106,a102);
  a102=casadi_fmin(a116,a102);
  a100=(a100*a102);
  a113=(a113?a100:0);
  a080=(a111*a080);
  a113=(a113-a080);
  a132=(a132*a113);
  a132=(a132*a013);
  a111=(a111+a132);
  a106=casadi_fmax(a106,a111);
  a116=casadi_fmin(a116,a106);
  if (res[0]!=0) res[0][43]=a116;
  if (res[0]!=0) res[0][44]=a207;
  if (res[0]!=0) res[0][45]=a014;
  if (res[0]!=0) res[0][46]=a109;
  if (res[0]!=0) res[0][47]=a117;
  a117=arg[0]? arg[0][48] : 0;
  if (res[0]!=0) res[0][48]=a117;
  a117=arg[0]? arg[0][49] : 0;
  if (res[0]!=0) res[0][49]=a117;
  a117=arg[0]? arg[0][50] : 0;
  if (res[0]!=0) res[0][50]=a117;
  a117=arg[0]? arg[0][51] : 0;
  if (res[0]!=0) res[0][51]=a117;
  if (res[0]!=0) res[0][52]=a059;
  if (res[0]!=0) res[0][53]=a209;
  if (res[0]!=0) res[0][54]=a058;
  a094=(a094+a097);
  if (res[0]!=0) res[0][55]=a094;
  a094=arg[0]? arg[0][56] : 0;
  if (res[0]!=0) res[0][56]=a094;
  a094=arg[0]? arg[0][57] : 0;
  if (res[0]!=0) res[0][57]=a094;
  a094=arg[0]? arg[0][58] : 0;
  if (res[0]!=0) res[0][58]=a094;
  a094=arg[0]? arg[0][59] : 0;
  if (res[0]!=0) res[0][59]=a094;
  a040=(a016*a040);
  a040=(a040/a033);
  a040=(a040*a052);
  a046=(a016*a046);
  a046=(a046/a033);
  a046=(a046*a044);
  a040=(a040+a046);
  a034=(a016*a034);
  a034=(a034/a033);
  a034=(a034*a055);
  a040=(a040+a034);
  a049=(a016*a049);
  a049=(a049/a033);
  a049=(a049*a054);
  a040=(a040+a049);
  if (res[0]!=0) res[0][60]=a040;
  a073=(a016*a073);
  a073=(a073/a086);
  a073=(a073*a084);
  a088=(a016*a088);
  a088=(a088/a086);
  a088=(a088*a083);
  a073=(a073+a088);
  a016=(a016*a082);
  a016=(a016/a086);
  a016=(a016*a107);
  a073=(a073-a016);
  if (res[0]!=0) res[0][61]=a073;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_agdi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_agdi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_agdi_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_agdi_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_agdi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_sample_agdi_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_sample_agdi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_sample_agdi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_sample_agdi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "ref";
    case 2: return "gains";
    case 3: return "loop";
    case 4: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_sample_agdi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_sampled";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_sample_agdi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s10;
    case 2: return casadi_s11;
    case 3: return casadi_s12;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_sample_agdi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_agdi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_agdi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_sample_agdi_printed:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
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
  casadi_real a228, a229, a230, a231, a232, a233, a234, a235, a236, a237, a238, a239;
  casadi_real a240, a241, a242, a243, a244, a245, a246, a247, a248, a249, a250, a251;
  casadi_real a252, a253, a254, a255, a256, a257, a258, a259, a260, a261, a262, a263;
  casadi_real a264, a265, a266, a267, a268, a269;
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
  a019=arg[4]? arg[4][67] : 0;
  a020=arg[4]? arg[4][38] : 0;
  a021=arg[4]? arg[4][37] : 0;
  a022=(a015*a021);
  a023=arg[4]? arg[4][36] : 0;
  a022=(a022*a023);
  a024=arg[4]? arg[4][0] : 0;
  a022=(a022*a024);
  a025=casadi_sq(a005);
  a026=(a022*a025);
  a026=(a020+a026);
  a027=(a019*a026);
  a028=arg[4]? arg[4][69] : 0;
  a029=-5.0000000000000000e-01;
  a029=(a029*a021);
  a029=(a029*a023);
  a029=(a029*a024);
  a030=arg[4]? arg[4][35] : 0;
  a031=(a029*a030);
  a032=(a031*a025);
  a033=arg[4]? arg[4][39] : 0;
  a034=(a020*a033);
  a032=(a032-a034);
  a035=(a028*a032);
  a027=(a027+a035);
  a027=(a018*a027);
  a017=(a020*a017);
  a017=(a017*a033);
  a033=arg[4]? arg[4][4] : 0;
  a035=arg[4]? arg[4][17] : 0;
  a036=(a033-a035);
  a036=(a017/a036);
  a027=(a027-a036);
  a036=arg[4]? arg[4][72] : 0;
  a037=(a036*a026);
  a038=arg[4]? arg[4][76] : 0;
  a039=(a022*a030);
  a040=(a039*a025);
  a040=(a034+a040);
  a041=(a038*a040);
  a037=(a037+a041);
  a037=(a018*a037);
  a041=arg[4]? arg[4][5] : 0;
  a042=arg[4]? arg[4][18] : 0;
  a043=(a041-a042);
  a017=(a017/a043);
  a037=(a037+a017);
  a017=(a027*a037);
  a043=arg[2]? arg[2][9] : 0;
  a044=casadi_sq(a043);
  a045=(a017*a044);
  a046=arg[4]? arg[4][66] : 0;
  a047=(a046*a026);
  a048=arg[4]? arg[4][70] : 0;
  a040=(a048*a040);
  a047=(a047+a040);
  a047=(a018*a047);
  a040=arg[4]? arg[4][73] : 0;
  a026=(a040*a026);
  a049=arg[4]? arg[4][75] : 0;
  a032=(a049*a032);
  a026=(a026+a032);
  a026=(a018*a026);
  a032=(a047*a026);
  a050=(a032*a044);
  a045=(a045-a050);
  a050=-2.;
  a051=(a050*a027);
  a052=arg[2]? arg[2][1] : 0;
  a053=(a051*a052);
  a054=arg[0]? arg[0][16] : 0;
  a055=(a053*a054);
  a056=cos(a002);
  a055=(a055*a056);
  a057=(a050*a026);
  a058=(a057*a052);
  a059=(a058*a003);
  a002=sin(a002);
  a060=(a059*a002);
  a055=(a055+a060);
  a060=(2.*a027);
  a061=(a060*a052);
  a062=(a061*a003);
  a062=(a062*a056);
  a055=(a055+a062);
  a062=(2.*a026);
  a063=(a062*a052);
  a064=(a063*a054);
  a065=(a064*a002);
  a055=(a055+a065);
  a065=arg[2]? arg[2][2] : 0;
  a066=(a051*a065);
  a067=arg[0]? arg[0][17] : 0;
  a068=(a066*a067);
  a069=cos(a003);
  a070=(a068/a069);
  a071=(a070*a002);
  a055=(a055+a071);
  a071=(a057*a065);
  a072=(a071*a067);
  a073=(a072/a069);
  a073=(a073*a056);
  a055=(a055+a073);
  a073=(a060*a065);
  a074=(a073*a004);
  a075=(a074/a069);
  a076=(a075*a002);
  a055=(a055+a076);
  a076=(a062*a065);
  a077=(a076*a004);
  a078=(a077/a069);
  a078=(a078*a056);
  a055=(a055+a078);
  a078=casadi_sq(a055);
  a079=arg[2]? arg[2][7] : 0;
  a079=(a079+a078);
  a080=(a050*a047);
  a081=(a080*a052);
  a082=(a081*a054);
  a082=(a082*a056);
  a083=(a050*a037);
  a084=(a083*a052);
  a085=(a084*a003);
  a086=(a085*a002);
  a082=(a082+a086);
  a086=(2.*a047);
  a087=(a086*a052);
  a088=(a087*a003);
  a088=(a088*a056);
  a082=(a082+a088);
  a088=(2.*a037);
  a089=(a088*a052);
  a090=(a089*a054);
  a091=(a090*a002);
  a082=(a082+a091);
  a091=(a080*a065);
  a092=(a091*a067);
  a093=(a092/a069);
  a094=(a093*a002);
  a082=(a082+a094);
  a094=(a083*a065);
  a095=(a094*a067);
  a096=(a095/a069);
  a096=(a096*a056);
  a082=(a082+a096);
  a096=(a086*a065);
  a097=(a096*a004);
  a098=(a097/a069);
  a099=(a098*a002);
  a082=(a082+a099);
  a099=(a088*a065);
  a100=(a099*a004);
  a101=(a100/a069);
  a101=(a101*a056);
  a082=(a082+a101);
  a101=casadi_sq(a082);
  a079=(a079+a101);
  a102=(a078/a079);
  a102=(a016-a102);
  a103=(a017*a102);
  a104=(a101/a079);
  a104=(a016-a104);
  a105=(a103*a104);
  a045=(a045+a105);
  a103=(a103*a043);
  a045=(a045+a103);
  a103=(a017*a104);
  a103=(a103*a043);
  a045=(a045+a103);
  a103=(a055*a082);
  a103=(a103/a079);
  a105=(a032*a103);
  a105=(a105*a103);
  a045=(a045+a105);
  a017=(a017*a103);
  a017=(a017*a103);
  a045=(a045-a017);
  a017=(a032*a102);
  a105=(a017*a104);
  a045=(a045-a105);
  a017=(a017*a043);
  a045=(a045-a017);
  a032=(a032*a104);
  a032=(a032*a043);
  a045=(a045-a032);
  a032=(a015/a045);
  a017=arg[2]? arg[2][13] : 0;
  a105=(a016-a017);
  a032=(a032*a105);
  a105=arg[4]? arg[4][65] : 0;
  a106=arg[4]? arg[4][12] : 0;
  a107=sin(a003);
  a108=(a106*a107);
  a109=(a020+a108);
  a110=arg[4]? arg[4][20] : 0;
  a111=(a110*a010);
  a112=arg[4]? arg[4][14] : 0;
  a112=(a112*a006);
  a111=(a111+a112);
  a113=(a010*a111);
  a114=(a109-a113);
  a115=arg[4]? arg[4][19] : 0;
  a116=(a115*a009);
  a117=arg[4]? arg[4][15] : 0;
  a117=(a117*a007);
  a116=(a116+a117);
  a118=(a009*a116);
  a114=(a114+a118);
  a119=arg[4]? arg[4][21] : 0;
  a119=(a119*a005);
  a120=casadi_fabs(a005);
  a119=(a119*a120);
  a114=(a114+a119);
  a120=arg[4]? arg[4][2] : 0;
  a121=(a120*a010);
  a122=(a121*a006);
  a114=(a114+a122);
  a123=arg[4]? arg[4][6] : 0;
  a124=(a120*a123);
  a125=casadi_sq(a009);
  a126=(a124*a125);
  a114=(a114+a126);
  a127=casadi_sq(a010);
  a128=(a124*a127);
  a114=(a114+a128);
  a129=arg[4]? arg[4][1] : 0;
  a129=(a129*a120);
  a130=(a129*a107);
  a114=(a114-a130);
  a131=(a120*a009);
  a132=(a131*a007);
  a114=(a114-a132);
  a133=(a120*a008);
  a134=(a133*a009);
  a135=arg[4]? arg[4][7] : 0;
  a136=(a134*a135);
  a114=(a114-a136);
  a137=(a133*a010);
  a138=arg[4]? arg[4][8] : 0;
  a139=(a137*a138);
  a114=(a114-a139);
  a140=(a105*a114);
  a141=arg[4]? arg[4][13] : 0;
  a142=(a141*a010);
  a142=(a142*a005);
  a143=(a008*a116);
  a144=(a142-a143);
  a145=arg[4]? arg[4][24] : 0;
  a146=(a145*a010);
  a147=casadi_fabs(a010);
  a146=(a146*a147);
  a144=(a144+a146);
  a148=arg[4]? arg[4][31] : 0;
  a148=(a148*a005);
  a148=(a148*a006);
  a144=(a144+a148);
  a149=arg[4]? arg[4][22] : 0;
  a149=(a149*a006);
  a150=casadi_fabs(a006);
  a149=(a149*a150);
  a144=(a144+a149);
  a151=(a133*a007);
  a144=(a144+a151);
  a152=(a120*a135);
  a153=casadi_sq(a008);
  a154=(a152*a153);
  a144=(a144+a154);
  a155=(a152*a127);
  a144=(a144+a155);
  a156=(a106*a069);
  a156=(a156*a002);
  a144=(a144-a156);
  a121=(a121*a005);
  a144=(a144-a121);
  a157=(a129*a069);
  a157=(a157*a002);
  a144=(a144+a157);
  a134=(a134*a123);
  a144=(a144-a134);
  a158=(a131*a010);
  a159=(a158*a138);
  a144=(a144-a159);
  a160=(a029*a005);
  a161=(a010*a030);
  a161=(a006+a161);
  a162=(a160*a161);
  a144=(a144+a162);
  a162=(a046*a144);
  a140=(a140+a162);
  a162=(a008*a111);
  a163=arg[4]? arg[4][25] : 0;
  a164=(a163*a009);
  a165=casadi_fabs(a009);
  a164=(a164*a165);
  a166=(a162+a164);
  a167=arg[4]? arg[4][32] : 0;
  a167=(a167*a005);
  a167=(a167*a007);
  a166=(a166+a167);
  a168=arg[4]? arg[4][23] : 0;
  a168=(a168*a007);
  a169=casadi_fabs(a007);
  a168=(a168*a169);
  a166=(a166+a168);
  a131=(a131*a005);
  a166=(a166+a131);
  a170=(a120*a138);
  a153=(a170*a153);
  a166=(a166+a153);
  a171=(a170*a125);
  a166=(a166+a171);
  a172=(a106*a056);
  a172=(a172*a069);
  a166=(a166-a172);
  a173=(a141*a009);
  a173=(a173*a005);
  a166=(a166-a173);
  a174=(a133*a006);
  a166=(a166-a174);
  a175=(a129*a056);
  a175=(a175*a069);
  a166=(a166+a175);
  a137=(a137*a123);
  a166=(a166-a137);
  a158=(a158*a135);
  a166=(a166-a158);
  a176=(a009*a030);
  a176=(a007-a176);
  a177=(a160*a176);
  a166=(a166+a177);
  a177=(a019*a166);
  a140=(a140+a177);
  a177=arg[4]? arg[4][68] : 0;
  a178=arg[4]? arg[4][40] : 0;
  a179=(a035*a009);
  a180=(a115*a007);
  a179=(a179+a180);
  a181=(a010*a179);
  a181=(a178-a181);
  a182=(a007*a111);
  a182=(a181-a182);
  a183=(a042*a010);
  a184=(a110*a006);
  a183=(a183+a184);
  a185=(a009*a183);
  a182=(a182+a185);
  a186=(a006*a116);
  a182=(a182+a186);
  a186=(a033*a009);
  a186=(a186*a010);
  a182=(a182+a186);
  a187=arg[4]? arg[4][30] : 0;
  a187=(a187*a008);
  a188=casadi_fabs(a008);
  a187=(a187*a188);
  a182=(a182+a187);
  a188=(a041*a009);
  a188=(a188*a010);
  a182=(a182-a188);
  a189=arg[4]? arg[4][11] : 0;
  a189=(a106*a189);
  a190=(a189*a069);
  a190=(a190*a002);
  a182=(a182+a190);
  a191=(a131*a135);
  a182=(a182+a191);
  a192=(a121*a138);
  a182=(a182+a192);
  a193=arg[4]? arg[4][10] : 0;
  a193=(a106*a193);
  a194=(a193*a056);
  a194=(a194*a069);
  a182=(a182-a194);
  a195=(a174*a135);
  a182=(a182-a195);
  a196=(a151*a138);
  a182=(a182-a196);
  a197=(a129*a135);
  a198=(a197*a056);
  a198=(a198*a069);
  a182=(a182+a198);
  a199=(a129*a138);
  a200=(a199*a069);
  a200=(a200*a002);
  a182=(a182-a200);
  a201=(a177*a182);
  a140=(a140+a201);
  a189=(a189*a107);
  a183=(a008*a183);
  a201=(a005*a116);
  a201=(a183+a201);
  a201=(a189-a201);
  a202=(a041*a008);
  a203=(a202*a010);
  a201=(a201+a203);
  a204=arg[4]? arg[4][16] : 0;
  a204=(a204*a008);
  a205=(a204*a010);
  a201=(a201+a205);
  a206=arg[4]? arg[4][28] : 0;
  a207=(a206*a009);
  a207=(a207*a165);
  a201=(a201+a207);
  a165=arg[4]? arg[4][33] : 0;
  a165=(a165*a005);
  a165=(a165*a007);
  a201=(a201+a165);
  a208=arg[4]? arg[4][26] : 0;
  a208=(a208*a007);
  a208=(a208*a169);
  a201=(a201+a208);
  a169=(a141*a005);
  a209=(a169*a007);
  a201=(a201+a209);
  a210=arg[4]? arg[4][3] : 0;
  a210=(a210*a008);
  a211=(a210*a010);
  a201=(a201-a211);
  a212=arg[4]? arg[4][9] : 0;
  a106=(a106*a212);
  a212=(a106*a056);
  a212=(a212*a069);
  a213=(a201+a212);
  a214=(a174*a123);
  a213=(a213+a214);
  a215=(a122*a138);
  a213=(a213+a215);
  a199=(a199*a107);
  a213=(a213-a199);
  a216=(a131*a123);
  a213=(a213-a216);
  a217=(a132*a138);
  a213=(a213-a217);
  a129=(a129*a123);
  a218=(a129*a056);
  a218=(a218*a069);
  a213=(a213-a218);
  a022=(a022*a005);
  a022=(a022*a030);
  a219=(a022*a176);
  a213=(a213+a219);
  a219=(a028*a213);
  a140=(a140+a219);
  a179=(a008*a179);
  a219=(a005*a111);
  a219=(a179+a219);
  a220=(a210*a009);
  a219=(a219+a220);
  a221=arg[4]? arg[4][29] : 0;
  a222=(a221*a010);
  a222=(a222*a147);
  a219=(a219+a222);
  a147=arg[4]? arg[4][34] : 0;
  a147=(a147*a005);
  a147=(a147*a006);
  a219=(a219+a147);
  a223=arg[4]? arg[4][27] : 0;
  a223=(a223*a006);
  a223=(a223*a150);
  a219=(a219+a223);
  a193=(a193*a107);
  a219=(a219-a193);
  a150=(a033*a008);
  a224=(a150*a009);
  a219=(a219-a224);
  a225=(a204*a009);
  a219=(a219-a225);
  a169=(a169*a006);
  a219=(a219-a169);
  a197=(a197*a107);
  a226=(a219+a197);
  a227=(a151*a123);
  a226=(a226+a227);
  a228=(a132*a135);
  a226=(a226+a228);
  a106=(a106*a069);
  a106=(a106*a002);
  a226=(a226-a106);
  a229=(a121*a123);
  a226=(a226-a229);
  a230=(a122*a135);
  a226=(a226-a230);
  a129=(a129*a069);
  a129=(a129*a002);
  a226=(a226+a129);
  a231=(a160*a030);
  a232=(a231*a161);
  a226=(a226+a232);
  a232=(a048*a226);
  a140=(a140+a232);
  a232=arg[0]? arg[0][21] : 0;
  a110=(a110*a232);
  a110=(a110+a112);
  a112=(a232*a110);
  a109=(a109-a112);
  a112=arg[0]? arg[0][20] : 0;
  a115=(a115*a112);
  a115=(a115+a117);
  a117=(a112*a115);
  a109=(a109+a117);
  a109=(a109+a119);
  a117=(a120*a232);
  a233=(a117*a006);
  a109=(a109+a233);
  a234=casadi_sq(a112);
  a235=(a124*a234);
  a109=(a109+a235);
  a235=casadi_sq(a232);
  a124=(a124*a235);
  a109=(a109+a124);
  a109=(a109-a130);
  a120=(a120*a112);
  a124=(a120*a007);
  a109=(a109-a124);
  a236=(a133*a112);
  a237=(a236*a135);
  a109=(a109-a237);
  a133=(a133*a232);
  a237=(a133*a138);
  a109=(a109-a237);
  a105=(a105*a109);
  a237=(a141*a232);
  a237=(a237*a005);
  a238=(a008*a115);
  a237=(a237-a238);
  a145=(a145*a232);
  a238=casadi_fabs(a232);
  a145=(a145*a238);
  a237=(a237+a145);
  a237=(a237+a148);
  a237=(a237+a149);
  a237=(a237+a151);
  a237=(a237+a154);
  a152=(a152*a235);
  a237=(a237+a152);
  a237=(a237-a156);
  a117=(a117*a005);
  a237=(a237-a117);
  a237=(a237+a157);
  a236=(a236*a123);
  a237=(a237-a236);
  a236=(a120*a232);
  a152=(a236*a138);
  a237=(a237-a152);
  a152=(a232*a030);
  a152=(a006+a152);
  a145=(a160*a152);
  a237=(a237+a145);
  a145=(a046*a237);
  a105=(a105+a145);
  a145=(a008*a110);
  a163=(a163*a112);
  a239=casadi_fabs(a112);
  a163=(a163*a239);
  a145=(a145+a163);
  a145=(a145+a167);
  a145=(a145+a168);
  a120=(a120*a005);
  a145=(a145+a120);
  a145=(a145+a153);
  a170=(a170*a234);
  a145=(a145+a170);
  a145=(a145-a172);
  a141=(a141*a112);
  a141=(a141*a005);
  a145=(a145-a141);
  a145=(a145-a174);
  a145=(a145+a175);
  a133=(a133*a123);
  a145=(a145-a133);
  a236=(a236*a135);
  a145=(a145-a236);
  a236=(a112*a030);
  a236=(a007-a236);
  a160=(a160*a236);
  a145=(a145+a160);
  a160=(a019*a145);
  a105=(a105+a160);
  a035=(a035*a112);
  a035=(a035+a180);
  a180=(a232*a035);
  a178=(a178-a180);
  a180=(a007*a110);
  a178=(a178-a180);
  a042=(a042*a232);
  a042=(a042+a184);
  a184=(a112*a042);
  a178=(a178+a184);
  a184=(a006*a115);
  a178=(a178+a184);
  a033=(a033*a112);
  a033=(a033*a232);
  a178=(a178+a033);
  a178=(a178+a187);
  a041=(a041*a112);
  a041=(a041*a232);
  a178=(a178-a041);
  a178=(a178+a190);
  a041=(a120*a135);
  a178=(a178+a041);
  a041=(a117*a138);
  a178=(a178+a041);
  a178=(a178-a194);
  a178=(a178-a195);
  a178=(a178-a196);
  a178=(a178+a198);
  a178=(a178-a200);
  a177=(a177*a178);
  a105=(a105+a177);
  a042=(a008*a042);
  a115=(a005*a115);
  a042=(a042+a115);
  a042=(a189-a042);
  a202=(a202*a232);
  a042=(a042+a202);
  a202=(a204*a232);
  a042=(a042+a202);
  a206=(a206*a112);
  a206=(a206*a239);
  a042=(a042+a206);
  a042=(a042+a165);
  a042=(a042+a208);
  a042=(a042+a209);
  a206=(a210*a232);
  a042=(a042-a206);
  a042=(a042+a212);
  a042=(a042+a214);
  a206=(a233*a138);
  a042=(a042+a206);
  a042=(a042-a199);
  a120=(a120*a123);
  a042=(a042-a120);
  a138=(a124*a138);
  a042=(a042-a138);
  a042=(a042-a218);
  a022=(a022*a236);
  a042=(a042+a022);
  a022=(a028*a042);
  a105=(a105+a022);
  a035=(a008*a035);
  a110=(a005*a110);
  a035=(a035+a110);
  a210=(a210*a112);
  a035=(a035+a210);
  a221=(a221*a232);
  a221=(a221*a238);
  a035=(a035+a221);
  a035=(a035+a147);
  a035=(a035+a223);
  a035=(a035-a193);
  a150=(a150*a112);
  a035=(a035-a150);
  a204=(a204*a112);
  a035=(a035-a204);
  a035=(a035-a169);
  a035=(a035+a197);
  a035=(a035+a227);
  a124=(a124*a135);
  a035=(a035+a124);
  a035=(a035-a106);
  a117=(a117*a123);
  a035=(a035-a117);
  a233=(a233*a135);
  a035=(a035-a233);
  a035=(a035+a129);
  a231=(a231*a152);
  a035=(a035+a231);
  a231=(a048*a035);
  a105=(a105+a231);
  a231=(a140-a105);
  a152=arg[2]? arg[2][8] : 0;
  a233=(-a152);
  a135=arg[0]? arg[0][22] : 0;
  a117=(a135+a078);
  a117=(a117+a101);
  a123=(a055/a117);
  a124=(a050*a052);
  a204=arg[0]? arg[0][18] : 0;
  a150=casadi_sq(a204);
  a150=(a124*a150);
  a221=arg[2]? arg[2][3] : 0;
  a238=(a052*a204);
  a210=(a050*a003);
  a110=(2.*a054);
  a210=(a210+a110);
  a238=(a238*a210);
  a210=(a050*a054);
  a110=(2.*a003);
  a210=(a210+a110);
  a210=(a052*a210);
  a110=(a009*a056);
  a022=(a010*a002);
  a110=(a110-a022);
  a022=(a210*a110);
  a022=(a238+a022);
  a236=arg[0]? arg[0][19] : 0;
  a138=(a065*a236);
  a120=(a050*a004);
  a206=(2.*a067);
  a120=(a120+a206);
  a138=(a138*a120);
  a022=(a022+a138);
  a120=(a050*a067);
  a206=(2.*a004);
  a120=(a120+a206);
  a120=(a065*a120);
  a206=(a009/a069);
  a206=(a206*a002);
  a239=(a010/a069);
  a239=(a239*a056);
  a206=(a206+a239);
  a239=(a120*a206);
  a022=(a022+a239);
  a239=(a221*a022);
  a202=arg[2]? arg[2][4] : 0;
  a115=(a003-a054);
  a115=casadi_sq(a115);
  a177=(a052*a115);
  a041=(a004-a067);
  a041=casadi_sq(a041);
  a033=(a065*a041);
  a177=(a177+a033);
  a033=(a202*a177);
  a239=(a239+a033);
  a239=(a150-a239);
  a184=(a050*a065);
  a180=casadi_sq(a236);
  a180=(a184*a180);
  a239=(a239+a180);
  a160=(a124*a054);
  a133=arg[3]? arg[3][8] : 0;
  a141=casadi_sq(a133);
  a170=arg[3]? arg[3][4] : 0;
  a163=(-a170);
  a240=arg[3]? arg[3][6] : 0;
  a241=arg[2]? arg[2][32] : 0;
  a242=arg[2]? arg[2][33] : 0;
  a243=(a016-a242);
  a244=arg[2]? arg[2][30] : 0;
  a245=(1./a244);
  a246=arg[2]? arg[2][31] : 0;
  a245=(a245/a246);
  a247=cos(a004);
  a248=(a247*a002);
  a249=(a248*a107);
  a250=sin(a004);
  a251=(a056*a250);
  a249=(a249-a251);
  a249=(a006*a249);
  a252=(a002*a250);
  a253=(a056*a247);
  a254=(a253*a107);
  a254=(a252+a254);
  a254=(a007*a254);
  a249=(a249+a254);
  a247=(a005*a247);
  a247=(a247*a069);
  a249=(a249+a247);
  a247=(a005*a069);
  a254=(a006*a002);
  a254=(a254*a107);
  a254=(a247+a254);
  a255=(a007*a056);
  a256=(a255*a107);
  a254=(a254+a256);
  a256=(a249*a254);
  a245=(a245/a256);
  a257=arg[2]? arg[2][34] : 0;
  a258=(a016-a257);
  a245=(a245*a258);
  a258=(a006*a069);
  a258=(a258*a002);
  a259=(a005*a107);
  a259=(a258-a259);
  a255=(a255*a069);
  a259=(a259+a255);
  a260=(a249*a259);
  a260=(a260*a244);
  a260=(a260*a246);
  a261=(a249*a244);
  a261=(a261*a246);
  a262=arg[1]? arg[1][3] : 0;
  a261=(a261*a262);
  a260=(a260-a261);
  a261=(a050*a249);
  a261=(a261*a244);
  a263=arg[2]? arg[2][29] : 0;
  a261=(a261*a263);
  a264=arg[1]? arg[1][5] : 0;
  a261=(a261*a264);
  a260=(a260+a261);
  a261=(2.*a249);
  a265=(a261*a244);
  a265=(a265*a263);
  a266=(a006*a056);
  a266=(a266*a069);
  a267=(a007*a069);
  a267=(a267*a002);
  a266=(a266-a267);
  a267=(a009*a002);
  a268=tan(a003);
  a267=(a267*a268);
  a267=(a008+a267);
  a269=(a010*a056);
  a269=(a269*a268);
  a267=(a267+a269);
  a266=(a266*a267);
  a269=(a110*a254);
  a266=(a266-a269);
  a269=arg[4]? arg[4][41] : 0;
  a108=(a108-a113);
  a108=(a108+a118);
  a118=cos(a012);
  a118=(a020*a118);
  a113=cos(a011);
  a118=(a118*a113);
  a108=(a108+a118);
  a108=(a108+a119);
  a108=(a108+a122);
  a108=(a108+a126);
  a108=(a108+a128);
  a108=(a108-a130);
  a108=(a108-a132);
  a108=(a108-a136);
  a108=(a108-a139);
  a269=(a269*a108);
  a139=arg[4]? arg[4][42] : 0;
  a136=(a020*a113);
  a132=sin(a012);
  a136=(a136*a132);
  a136=(a136-a143);
  a136=(a136+a142);
  a136=(a136+a146);
  a136=(a136+a148);
  a136=(a136+a149);
  a136=(a136+a151);
  a136=(a136+a154);
  a136=(a136+a155);
  a136=(a136-a156);
  a136=(a136-a121);
  a136=(a136+a157);
  a136=(a136-a134);
  a136=(a136-a159);
  a161=(a005*a161);
  a012=(a012*a025);
  a161=(a161-a012);
  a012=(a029*a161);
  a136=(a136+a012);
  a139=(a139*a136);
  a269=(a269+a139);
  a139=arg[4]? arg[4][43] : 0;
  a012=sin(a011);
  a020=(a020*a012);
  a020=(a020+a162);
  a020=(a020+a164);
  a020=(a020+a167);
  a020=(a020+a168);
  a020=(a020+a131);
  a020=(a020+a153);
  a020=(a020+a171);
  a020=(a020-a172);
  a020=(a020-a173);
  a020=(a020-a174);
  a020=(a020+a175);
  a020=(a020-a137);
  a020=(a020-a158);
  a176=(a005*a176);
  a011=(a011*a025);
  a176=(a176-a011);
  a029=(a029*a176);
  a020=(a020+a029);
  a139=(a139*a020);
  a269=(a269+a139);
  a139=arg[4]? arg[4][44] : 0;
  a029=(a111*a007);
  a181=(a181-a029);
  a181=(a181+a185);
  a185=(a116*a006);
  a181=(a181+a185);
  a181=(a181+a186);
  a181=(a181+a187);
  a181=(a181-a188);
  a181=(a181+a190);
  a181=(a181+a191);
  a181=(a181+a192);
  a181=(a181-a194);
  a181=(a181-a195);
  a181=(a181-a196);
  a181=(a181+a198);
  a181=(a181-a200);
  a200=(a139*a181);
  a200=(a269+a200);
  a198=arg[4]? arg[4][45] : 0;
  a116=(a116*a005);
  a183=(a183+a116);
  a189=(a189-a183);
  a189=(a189+a203);
  a189=(a189+a205);
  a189=(a189+a207);
  a189=(a189+a165);
  a189=(a189+a208);
  a189=(a189+a209);
  a189=(a189-a211);
  a012=(a034*a012);
  a189=(a189-a012);
  a189=(a189+a212);
  a189=(a189+a214);
  a189=(a189+a215);
  a189=(a189-a199);
  a189=(a189-a216);
  a189=(a189-a217);
  a039=(a039*a176);
  a189=(a189+a039);
  a189=(a189-a218);
  a176=(a198*a189);
  a200=(a200+a176);
  a176=arg[4]? arg[4][46] : 0;
  a111=(a111*a005);
  a179=(a179+a111);
  a179=(a179+a220);
  a179=(a179+a222);
  a179=(a179+a147);
  a179=(a179+a223);
  a179=(a179-a193);
  a179=(a179-a224);
  a179=(a179-a225);
  a179=(a179-a169);
  a034=(a034*a113);
  a034=(a034*a132);
  a179=(a179+a034);
  a179=(a179+a197);
  a179=(a179+a227);
  a179=(a179+a228);
  a179=(a179-a106);
  a179=(a179-a229);
  a179=(a179-a230);
  a179=(a179+a129);
  a031=(a031*a161);
  a179=(a179+a031);
  a161=(a176*a179);
  a200=(a200+a161);
  a161=(a200*a107);
  a266=(a266-a161);
  a161=arg[4]? arg[4][47] : 0;
  a161=(a161*a108);
  a132=arg[4]? arg[4][48] : 0;
  a132=(a132*a136);
  a161=(a161+a132);
  a132=arg[4]? arg[4][49] : 0;
  a132=(a132*a020);
  a161=(a161+a132);
  a132=arg[4]? arg[4][50] : 0;
  a132=(a132*a181);
  a161=(a161+a132);
  a132=arg[4]? arg[4][51] : 0;
  a132=(a132*a189);
  a161=(a161+a132);
  a132=arg[4]? arg[4][52] : 0;
  a132=(a132*a179);
  a161=(a161+a132);
  a132=(a161*a069);
  a132=(a132*a002);
  a266=(a266+a132);
  a132=arg[4]? arg[4][53] : 0;
  a132=(a132*a108);
  a108=arg[4]? arg[4][54] : 0;
  a108=(a108*a136);
  a132=(a132+a108);
  a108=arg[4]? arg[4][55] : 0;
  a108=(a108*a020);
  a132=(a132+a108);
  a108=arg[4]? arg[4][56] : 0;
  a108=(a108*a181);
  a132=(a132+a108);
  a108=arg[4]? arg[4][57] : 0;
  a108=(a108*a189);
  a132=(a132+a108);
  a108=arg[4]? arg[4][58] : 0;
  a108=(a108*a179);
  a132=(a132+a108);
  a108=(a132*a056);
  a108=(a108*a069);
  a266=(a266+a108);
  a265=(a265*a266);
  a260=(a260+a265);
  a265=arg[2]? arg[2][24] : 0;
  a258=(a258*a250);
  a108=(a005*a250);
  a108=(a108*a107);
  a258=(a258-a108);
  a255=(a255*a250);
  a258=(a258+a255);
  a255=(2.*a258);
  a108=arg[2]? arg[2][20] : 0;
  a179=(a255*a108);
  a189=arg[1]? arg[1][0] : 0;
  a000=(a000-a189);
  a179=(a179*a000);
  a189=(-a254);
  a189=(2.*a189);
  a181=arg[2]? arg[2][21] : 0;
  a020=(a189*a181);
  a136=arg[1]? arg[1][1] : 0;
  a001=(a001-a136);
  a020=(a020*a001);
  a179=(a179+a020);
  a020=(a265*a179);
  a136=(a016-a265);
  a179=(a136*a179);
  a020=(a020+a179);
  a179=arg[2]? arg[2][27] : 0;
  a113=casadi_sq(a020);
  a179=(a179+a113);
  a261=(a261*a108);
  a261=(a261*a000);
  a169=(a265*a261);
  a261=(a136*a261);
  a169=(a169+a261);
  a261=casadi_sq(a169);
  a179=(a179+a261);
  a225=(a020/a179);
  a224=(a050*a108);
  a252=(a252*a107);
  a253=(a253+a252);
  a252=(a006*a253);
  a251=(a251*a107);
  a251=(a251-a248);
  a248=(a007*a251);
  a252=(a252+a248);
  a247=(a247*a250);
  a252=(a252+a247);
  a247=casadi_sq(a252);
  a247=(a224*a247);
  a248=arg[1]? arg[1][2] : 0;
  a193=casadi_sq(a248);
  a224=(a224*a193);
  a247=(a247+a224);
  a224=(a050*a181);
  a193=casadi_sq(a259);
  a193=(a224*a193);
  a247=(a247+a193);
  a193=casadi_sq(a262);
  a224=(a224*a193);
  a247=(a247+a224);
  a224=arg[2]? arg[2][23] : 0;
  a193=(a108*a224);
  a223=casadi_sq(a000);
  a193=(a193*a223);
  a247=(a247-a193);
  a193=(a181*a224);
  a147=casadi_sq(a001);
  a193=(a193*a147);
  a247=(a247-a193);
  a193=(a050*a252);
  a193=(a193*a108);
  a222=(a193*a000);
  a247=(a247+a222);
  a220=(a050*a259);
  a220=(a220*a181);
  a111=(a220*a001);
  a247=(a247+a111);
  a211=(2.*a108);
  a209=arg[1]? arg[1][4] : 0;
  a208=(a211*a209);
  a208=(a208*a000);
  a247=(a247+a208);
  a208=(2.*a181);
  a165=(a208*a264);
  a165=(a165*a001);
  a247=(a247+a165);
  a165=4.;
  a207=(a165*a252);
  a207=(a207*a108);
  a207=(a207*a248);
  a247=(a247+a207);
  a207=(a165*a259);
  a207=(a207*a181);
  a207=(a207*a262);
  a247=(a247+a207);
  a207=arg[2]? arg[2][22] : 0;
  a193=(a193*a207);
  a193=(a193*a000);
  a247=(a247+a193);
  a220=(a220*a207);
  a220=(a220*a001);
  a247=(a247+a220);
  a220=(a211*a207);
  a220=(a220*a248);
  a220=(a220*a000);
  a247=(a247+a220);
  a220=(a208*a207);
  a220=(a220*a262);
  a220=(a220*a001);
  a247=(a247+a220);
  a247=(a265*a247);
  a220=(a108*a207);
  a220=(a220*a223);
  a193=(a181*a207);
  a193=(a193*a147);
  a220=(a220+a193);
  a222=(a222-a220);
  a222=(a222+a111);
  a111=(a211*a248);
  a111=(a111*a000);
  a222=(a222+a111);
  a111=(a208*a262);
  a111=(a111*a001);
  a222=(a222+a111);
  a222=(a136*a222);
  a247=(a247+a222);
  a222=(a225*a247);
  a222=(a222*a249);
  a222=(a222*a254);
  a222=(a222*a244);
  a222=(a222*a246);
  a260=(a260-a222);
  a260=(a245*a260);
  a222=(a249/a256);
  a111=(a262-a259);
  a220=(a225*a254);
  a220=(a247*a220);
  a111=(a111+a220);
  a111=(a246*a111);
  a220=(2.*a263);
  a193=(a264-a266);
  a220=(a220*a193);
  a111=(a111+a220);
  a222=(a222*a111);
  a222=(a257*a222);
  a260=(a260-a222);
  a222=(a243*a260);
  a220=(a113/a179);
  a220=(a016-a220);
  a220=(a220*a242);
  a220=(a220*a260);
  a222=(a222+a220);
  a220=(a020*a169);
  a220=(a220/a179);
  a220=(a220*a242);
  a256=(a258/a256);
  a256=(a256*a111);
  a111=(a248-a252);
  a225=(a225*a258);
  a193=(a169/a179);
  a205=(a193*a249);
  a225=(a225+a205);
  a225=(a247*a225);
  a111=(a111-a225);
  a111=(a244*a111);
  a225=arg[2]? arg[2][28] : 0;
  a205=(2.*a225);
  a161=(a161*a253);
  a132=(a132*a251);
  a161=(a161+a132);
  a132=(a110*a258);
  a161=(a161+a132);
  a006=(a006*a251);
  a007=(a007*a253);
  a006=(a006-a007);
  a006=(a006*a267);
  a161=(a161+a006);
  a006=(a206*a249);
  a161=(a161+a006);
  a200=(a200*a069);
  a200=(a200*a250);
  a161=(a161+a200);
  a200=(a209-a161);
  a205=(a205*a200);
  a111=(a111+a205);
  a111=(a111/a249);
  a256=(a256+a111);
  a257=(a257*a256);
  a256=(a258*a244);
  a256=(a256*a246);
  a256=(a256*a262);
  a111=(a254*a252);
  a111=(a111*a244);
  a111=(a111*a246);
  a256=(a256-a111);
  a111=(a258*a259);
  a111=(a111*a244);
  a111=(a111*a246);
  a256=(a256-a111);
  a111=(a254*a244);
  a111=(a111*a246);
  a111=(a111*a248);
  a256=(a256+a111);
  a258=(a050*a258);
  a258=(a258*a244);
  a258=(a258*a263);
  a258=(a258*a266);
  a256=(a256+a258);
  a258=(a050*a254);
  a258=(a258*a246);
  a258=(a258*a225);
  a258=(a258*a209);
  a256=(a256-a258);
  a255=(a255*a244);
  a255=(a255*a263);
  a255=(a255*a264);
  a256=(a256+a255);
  a189=(a189*a246);
  a189=(a189*a225);
  a189=(a189*a161);
  a256=(a256+a189);
  a193=(a193*a247);
  a193=(a193*a249);
  a193=(a193*a254);
  a193=(a193*a244);
  a193=(a193*a246);
  a256=(a256-a193);
  a245=(a245*a256);
  a257=(a257+a245);
  a245=(a220*a257);
  a222=(a222-a245);
  a222=(a241*a222);
  a245=arg[0]? arg[0][25] : 0;
  a256=(a245+a113);
  a256=(a256+a261);
  a020=(a020/a256);
  a193=(a020*a247);
  a222=(a222+a193);
  a193=arg[2]? arg[2][40] : 0;
  a020=(a020*a193);
  a246=arg[2]? arg[2][35] : 0;
  a244=arg[0]? arg[0][26] : 0;
  a254=casadi_sq(a222);
  a243=(a243*a257);
  a220=(a220*a260);
  a243=(a243-a220);
  a179=(a261/a179);
  a016=(a016-a179);
  a016=(a016*a242);
  a016=(a016*a257);
  a243=(a243+a016);
  a241=(a241*a243);
  a169=(a169/a256);
  a247=(a169*a247);
  a241=(a241+a247);
  a247=casadi_sq(a241);
  a254=(a254+a247);
  a254=sqrt(a254);
  a247=(a244*a254);
  a246=(a246+a247);
  a020=(a020*a246);
  a247=0.;
  a243=arg[2]? arg[2][39] : 0;
  a016=(a247<a243);
  a252=(a252-a248);
  a211=(a211*a252);
  a211=(a211*a000);
  a259=(a259-a262);
  a208=(a208*a259);
  a208=(a208*a001);
  a211=(a211+a208);
  a108=(a108*a223);
  a181=(a181*a147);
  a108=(a108+a181);
  a181=(a207*a108);
  a211=(a211+a181);
  a181=arg[0]? arg[0][27] : 0;
  a224=(a224*a181);
  a211=(a211+a224);
  a265=(a265*a211);
  a207=(a207*a181);
  a207=(a108+a207);
  a136=(a136*a207);
  a265=(a265+a136);
  a136=casadi_fabs(a265);
  a243=(a243+a136);
  a243=(a265/a243);
  a243=(a016?a243:0);
  a016=(!a016);
  a207=casadi_sign(a265);
  a016=(a016?a207:0);
  a243=(a243+a016);
  a020=(a020*a243);
  a222=(a222-a020);
  a020=(-a240);
  a222=casadi_fmax(a222,a020);
  a240=casadi_fmin(a240,a222);
  a222=(a003+a240);
  a163=casadi_fmax(a163,a222);
  a170=casadi_fmin(a170,a163);
  a163=(a170-a054);
  a163=(a141*a163);
  a133=(a050*a133);
  a222=arg[3]? arg[3][9] : 0;
  a133=(a133*a222);
  a222=(a133*a204);
  a163=(a163+a222);
  a222=(a160*a163);
  a239=(a239+a222);
  a020=(a124*a125);
  a016=casadi_sq(a056);
  a020=(a020*a016);
  a239=(a239+a020);
  a020=(a124*a127);
  a207=casadi_sq(a002);
  a020=(a020*a207);
  a239=(a239+a020);
  a020=(a184*a067);
  a211=arg[3]? arg[3][5] : 0;
  a224=(-a211);
  a208=arg[3]? arg[3][7] : 0;
  a169=(a169*a193);
  a169=(a169*a246);
  a169=(a169*a243);
  a241=(a241-a169);
  a169=(-a208);
  a241=casadi_fmax(a241,a169);
  a208=casadi_fmin(a208,a241);
  a241=(a004+a208);
  a224=casadi_fmax(a224,a241);
  a211=casadi_fmin(a211,a224);
  a224=(a211-a067);
  a141=(a141*a224);
  a133=(a133*a236);
  a141=(a141+a133);
  a133=(a020*a141);
  a239=(a239+a133);
  a224=(2.*a052);
  a241=(a224*a003);
  a169=(a241*a163);
  a239=(a239+a169);
  a243=(2.*a065);
  a246=(a243*a004);
  a001=(a246*a141);
  a239=(a239+a001);
  a259=-4.;
  a262=(a259*a052);
  a000=(a262*a010);
  a000=(a000*a204);
  a000=(a000*a002);
  a239=(a239+a000);
  a000=(a050*a140);
  a252=(a000*a052);
  a252=(a252*a003);
  a252=(a252*a056);
  a239=(a239+a252);
  a252=arg[4]? arg[4][71] : 0;
  a114=(a252*a114);
  a144=(a036*a144);
  a114=(a114+a144);
  a166=(a040*a166);
  a114=(a114+a166);
  a166=arg[4]? arg[4][74] : 0;
  a144=(a166*a182);
  a114=(a114+a144);
  a213=(a049*a213);
  a114=(a114+a213);
  a226=(a038*a226);
  a114=(a114+a226);
  a226=(a050*a114);
  a213=(a226*a052);
  a213=(a213*a054);
  a213=(a213*a002);
  a239=(a239+a213);
  a213=(a184*a125);
  a144=casadi_sq(a069);
  a213=(a213/a144);
  a213=(a213*a207);
  a239=(a239+a213);
  a213=(a184*a127);
  a213=(a213*a016);
  a213=(a213/a144);
  a239=(a239+a213);
  a140=(2.*a140);
  a213=(a140*a052);
  a213=(a213*a054);
  a213=(a213*a056);
  a239=(a239+a213);
  a213=(2.*a114);
  a248=(a213*a052);
  a248=(a248*a003);
  a248=(a248*a002);
  a239=(a239+a248);
  a248=(a165*a052);
  a257=(a248*a009);
  a242=(a257*a204);
  a242=(a242*a056);
  a239=(a239+a242);
  a000=(a000*a065);
  a000=(a000*a004);
  a000=(a000/a069);
  a000=(a000*a002);
  a239=(a239+a000);
  a226=(a226*a065);
  a226=(a226*a004);
  a226=(a226/a069);
  a226=(a226*a056);
  a239=(a239+a226);
  a226=(a124*a008);
  a000=(a226*a009);
  a000=(a000*a054);
  a000=(a000*a002);
  a239=(a239+a000);
  a000=(a226*a010);
  a000=(a000*a054);
  a000=(a000*a056);
  a239=(a239+a000);
  a000=(a160*a125);
  a000=(a000*a207);
  a000=(a000*a268);
  a239=(a239+a000);
  a000=(a160*a127);
  a000=(a000*a016);
  a000=(a000*a268);
  a239=(a239+a000);
  a140=(a140*a065);
  a140=(a140*a067);
  a140=(a140/a069);
  a140=(a140*a002);
  a239=(a239+a140);
  a213=(a213*a065);
  a213=(a213*a067);
  a213=(a213/a069);
  a213=(a213*a056);
  a239=(a239+a213);
  a213=(a224*a008);
  a140=(a213*a009);
  a140=(a140*a003);
  a140=(a140*a002);
  a239=(a239+a140);
  a140=(a213*a010);
  a140=(a140*a003);
  a140=(a140*a056);
  a239=(a239+a140);
  a140=(a241*a125);
  a140=(a140*a207);
  a140=(a140*a268);
  a239=(a239+a140);
  a140=(a241*a127);
  a140=(a140*a016);
  a140=(a140*a268);
  a239=(a239+a140);
  a257=(a257*a010);
  a140=(a257*a056);
  a140=(a140*a002);
  a239=(a239+a140);
  a165=(a165*a065);
  a165=(a165*a236);
  a140=(a165*a009);
  a140=(a140/a069);
  a140=(a140*a002);
  a239=(a239+a140);
  a140=(a165*a010);
  a140=(a140/a069);
  a140=(a140*a056);
  a239=(a239+a140);
  a259=(a259*a065);
  a140=(a259*a009);
  a140=(a140*a010);
  a140=(a140/a144);
  a140=(a140*a056);
  a140=(a140*a002);
  a239=(a239+a140);
  a140=(a184*a008);
  a000=(a140*a004);
  a242=(a000*a009);
  a242=(a242/a069);
  a242=(a242*a056);
  a239=(a239+a242);
  a140=(a140*a067);
  a242=(a140*a010);
  a242=(a242/a069);
  a242=(a242*a002);
  a239=(a239+a242);
  a008=(a243*a008);
  a242=(a008*a004);
  a179=(a242*a010);
  a179=(a179/a069);
  a179=(a179*a002);
  a239=(a239+a179);
  a008=(a008*a067);
  a179=(a008*a009);
  a179=(a179/a069);
  a179=(a179*a056);
  a239=(a239+a179);
  a179=(a262*a009);
  a179=(a179*a010);
  a179=(a179*a054);
  a179=(a179*a056);
  a179=(a179*a002);
  a179=(a179*a268);
  a239=(a239+a179);
  a179=(a184*a004);
  a220=(a179*a009);
  a220=(a220*a010);
  a220=(a220*a016);
  a260=(a220/a069);
  a260=(a260*a268);
  a239=(a239+a260);
  a220=(a220/a144);
  a220=(a220*a107);
  a239=(a239+a220);
  a220=(a179*a125);
  a260=(a220/a069);
  a260=(a260*a056);
  a260=(a260*a002);
  a260=(a260*a268);
  a239=(a239+a260);
  a220=(a220/a144);
  a220=(a220*a056);
  a220=(a220*a002);
  a220=(a220*a107);
  a239=(a239+a220);
  a220=(a020*a009);
  a220=(a220*a010);
  a260=(a220/a069);
  a260=(a260*a207);
  a260=(a260*a268);
  a239=(a239+a260);
  a220=(a220/a144);
  a220=(a220*a207);
  a220=(a220*a107);
  a239=(a239+a220);
  a220=(a020*a127);
  a260=(a220/a069);
  a260=(a260*a056);
  a260=(a260*a002);
  a260=(a260*a268);
  a239=(a239+a260);
  a220=(a220/a144);
  a220=(a220*a056);
  a220=(a220*a002);
  a220=(a220*a107);
  a239=(a239+a220);
  a220=(a246*a009);
  a220=(a220*a010);
  a260=(a220/a069);
  a260=(a260*a207);
  a260=(a260*a268);
  a239=(a239+a260);
  a220=(a220/a144);
  a220=(a220*a207);
  a220=(a220*a107);
  a239=(a239+a220);
  a127=(a246*a127);
  a220=(a127/a069);
  a220=(a220*a056);
  a220=(a220*a002);
  a220=(a220*a268);
  a239=(a239+a220);
  a127=(a127/a144);
  a127=(a127*a056);
  a127=(a127*a002);
  a127=(a127*a107);
  a239=(a239+a127);
  a243=(a243*a067);
  a127=(a243*a009);
  a127=(a127*a010);
  a127=(a127*a016);
  a220=(a127/a069);
  a220=(a220*a268);
  a239=(a239+a220);
  a127=(a127/a144);
  a127=(a127*a107);
  a239=(a239+a127);
  a125=(a243*a125);
  a127=(a125/a069);
  a127=(a127*a056);
  a127=(a127*a002);
  a127=(a127*a268);
  a239=(a239+a127);
  a125=(a125/a144);
  a125=(a125*a056);
  a125=(a125*a002);
  a125=(a125*a107);
  a239=(a239+a125);
  a257=(a257*a003);
  a257=(a257*a056);
  a257=(a257*a002);
  a257=(a257*a268);
  a239=(a239+a257);
  a257=(a123*a239);
  a125=casadi_fmax(a233,a257);
  a125=casadi_fmin(a152,a125);
  a127=(a027*a125);
  a231=(a231+a127);
  a127=(a082/a117);
  a239=(a127*a239);
  a220=casadi_fmax(a233,a239);
  a220=casadi_fmin(a152,a220);
  a260=(a047*a220);
  a231=(a231+a260);
  a260=(a112*a056);
  a249=(a232*a002);
  a260=(a260-a249);
  a210=(a210*a260);
  a238=(a238+a210);
  a238=(a238+a138);
  a138=(a112/a069);
  a138=(a138*a002);
  a210=(a232/a069);
  a210=(a210*a056);
  a138=(a138+a210);
  a120=(a120*a138);
  a238=(a238+a120);
  a238=(a221*a238);
  a238=(a238+a033);
  a150=(a150-a238);
  a150=(a150+a180);
  a150=(a150+a222);
  a222=(a124*a234);
  a222=(a222*a016);
  a150=(a150+a222);
  a222=(a124*a235);
  a222=(a222*a207);
  a150=(a150+a222);
  a150=(a150+a133);
  a150=(a150+a169);
  a150=(a150+a001);
  a001=(a262*a232);
  a001=(a001*a204);
  a001=(a001*a002);
  a150=(a150+a001);
  a001=(a050*a105);
  a169=(a001*a052);
  a169=(a169*a003);
  a169=(a169*a056);
  a150=(a150+a169);
  a252=(a252*a109);
  a237=(a036*a237);
  a252=(a252+a237);
  a145=(a040*a145);
  a252=(a252+a145);
  a166=(a166*a178);
  a252=(a252+a166);
  a042=(a049*a042);
  a252=(a252+a042);
  a035=(a038*a035);
  a252=(a252+a035);
  a035=(a050*a252);
  a042=(a035*a052);
  a042=(a042*a054);
  a042=(a042*a002);
  a150=(a150+a042);
  a042=(a184*a234);
  a042=(a042/a144);
  a042=(a042*a207);
  a150=(a150+a042);
  a184=(a184*a235);
  a184=(a184*a016);
  a184=(a184/a144);
  a150=(a150+a184);
  a184=(2.*a105);
  a042=(a184*a052);
  a042=(a042*a054);
  a042=(a042*a056);
  a150=(a150+a042);
  a042=(2.*a252);
  a052=(a042*a052);
  a052=(a052*a003);
  a052=(a052*a002);
  a150=(a150+a052);
  a248=(a248*a112);
  a052=(a248*a204);
  a052=(a052*a056);
  a150=(a150+a052);
  a001=(a001*a065);
  a001=(a001*a004);
  a001=(a001/a069);
  a001=(a001*a002);
  a150=(a150+a001);
  a035=(a035*a065);
  a035=(a035*a004);
  a035=(a035/a069);
  a035=(a035*a056);
  a150=(a150+a035);
  a035=(a226*a112);
  a035=(a035*a054);
  a035=(a035*a002);
  a150=(a150+a035);
  a226=(a226*a232);
  a226=(a226*a054);
  a226=(a226*a056);
  a150=(a150+a226);
  a226=(a160*a234);
  a226=(a226*a207);
  a226=(a226*a268);
  a150=(a150+a226);
  a226=(a160*a235);
  a226=(a226*a016);
  a226=(a226*a268);
  a150=(a150+a226);
  a184=(a184*a065);
  a184=(a184*a067);
  a184=(a184/a069);
  a184=(a184*a002);
  a150=(a150+a184);
  a042=(a042*a065);
  a042=(a042*a067);
  a042=(a042/a069);
  a042=(a042*a056);
  a150=(a150+a042);
  a042=(a213*a112);
  a042=(a042*a003);
  a042=(a042*a002);
  a150=(a150+a042);
  a213=(a213*a232);
  a213=(a213*a003);
  a213=(a213*a056);
  a150=(a150+a213);
  a213=(a241*a234);
  a213=(a213*a207);
  a213=(a213*a268);
  a150=(a150+a213);
  a213=(a241*a235);
  a213=(a213*a016);
  a213=(a213*a268);
  a150=(a150+a213);
  a248=(a248*a232);
  a213=(a248*a056);
  a213=(a213*a002);
  a150=(a150+a213);
  a213=(a165*a112);
  a213=(a213/a069);
  a213=(a213*a002);
  a150=(a150+a213);
  a165=(a165*a232);
  a165=(a165/a069);
  a165=(a165*a056);
  a150=(a150+a165);
  a259=(a259*a112);
  a259=(a259*a232);
  a259=(a259/a144);
  a259=(a259*a056);
  a259=(a259*a002);
  a150=(a150+a259);
  a000=(a000*a112);
  a000=(a000/a069);
  a000=(a000*a056);
  a150=(a150+a000);
  a140=(a140*a232);
  a140=(a140/a069);
  a140=(a140*a002);
  a150=(a150+a140);
  a242=(a242*a232);
  a242=(a242/a069);
  a242=(a242*a002);
  a150=(a150+a242);
  a008=(a008*a112);
  a008=(a008/a069);
  a008=(a008*a056);
  a150=(a150+a008);
  a262=(a262*a112);
  a262=(a262*a232);
  a262=(a262*a054);
  a262=(a262*a056);
  a262=(a262*a002);
  a262=(a262*a268);
  a150=(a150+a262);
  a262=(a179*a112);
  a262=(a262*a232);
  a262=(a262*a016);
  a008=(a262/a069);
  a008=(a008*a268);
  a150=(a150+a008);
  a262=(a262/a144);
  a262=(a262*a107);
  a150=(a150+a262);
  a179=(a179*a234);
  a262=(a179/a069);
  a262=(a262*a056);
  a262=(a262*a002);
  a262=(a262*a268);
  a150=(a150+a262);
  a179=(a179/a144);
  a179=(a179*a056);
  a179=(a179*a002);
  a179=(a179*a107);
  a150=(a150+a179);
  a179=(a020*a112);
  a179=(a179*a232);
  a262=(a179/a069);
  a262=(a262*a207);
  a262=(a262*a268);
  a150=(a150+a262);
  a179=(a179/a144);
  a179=(a179*a207);
  a179=(a179*a107);
  a150=(a150+a179);
  a179=(a020*a235);
  a262=(a179/a069);
  a262=(a262*a056);
  a262=(a262*a002);
  a262=(a262*a268);
  a150=(a150+a262);
  a179=(a179/a144);
  a179=(a179*a056);
  a179=(a179*a002);
  a179=(a179*a107);
  a150=(a150+a179);
  a179=(a246*a112);
  a179=(a179*a232);
  a262=(a179/a069);
  a262=(a262*a207);
  a262=(a262*a268);
  a150=(a150+a262);
  a179=(a179/a144);
  a179=(a179*a207);
  a179=(a179*a107);
  a150=(a150+a179);
  a235=(a246*a235);
  a179=(a235/a069);
  a179=(a179*a056);
  a179=(a179*a002);
  a179=(a179*a268);
  a150=(a150+a179);
  a235=(a235/a144);
  a235=(a235*a056);
  a235=(a235*a002);
  a235=(a235*a107);
  a150=(a150+a235);
  a235=(a243*a112);
  a235=(a235*a232);
  a235=(a235*a016);
  a016=(a235/a069);
  a016=(a016*a268);
  a150=(a150+a016);
  a235=(a235/a144);
  a235=(a235*a107);
  a150=(a150+a235);
  a243=(a243*a234);
  a234=(a243/a069);
  a234=(a234*a056);
  a234=(a234*a002);
  a234=(a234*a268);
  a150=(a150+a234);
  a243=(a243/a144);
  a243=(a243*a056);
  a243=(a243*a002);
  a243=(a243*a107);
  a150=(a150+a243);
  a248=(a248*a003);
  a248=(a248*a056);
  a248=(a248*a002);
  a248=(a248*a268);
  a150=(a150+a248);
  a248=(a123*a150);
  a248=casadi_fmax(a233,a248);
  a248=casadi_fmin(a152,a248);
  a268=(a027*a248);
  a231=(a231-a268);
  a150=(a127*a150);
  a233=casadi_fmax(a233,a150);
  a152=casadi_fmin(a152,a233);
  a233=(a047*a152);
  a231=(a231-a233);
  a083=(a083*a231);
  a150=(a083*a044);
  a114=(a114-a252);
  a125=(a026*a125);
  a114=(a114+a125);
  a220=(a037*a220);
  a114=(a114+a220);
  a248=(a026*a248);
  a114=(a114-a248);
  a152=(a037*a152);
  a114=(a114-a152);
  a086=(a086*a114);
  a220=(a086*a044);
  a150=(a150+a220);
  a220=(a047*a102);
  a019=(a021*a019);
  a019=(a019*a023);
  a019=(a019*a024);
  a019=(a019*a005);
  a028=(a021*a028);
  a028=(a028*a023);
  a028=(a028*a024);
  a028=(a028*a005);
  a028=(a028*a030);
  a019=(a019-a028);
  a019=(a018*a019);
  a139=(a139*a182);
  a269=(a269+a139);
  a201=(a201-a012);
  a201=(a201+a212);
  a201=(a201+a214);
  a201=(a201+a215);
  a201=(a201-a199);
  a201=(a201-a216);
  a201=(a201-a217);
  a201=(a201+a039);
  a201=(a201-a218);
  a198=(a198*a201);
  a269=(a269+a198);
  a219=(a219+a034);
  a219=(a219+a197);
  a219=(a219+a227);
  a219=(a219+a228);
  a219=(a219-a106);
  a219=(a219-a229);
  a219=(a219-a230);
  a219=(a219+a129);
  a219=(a219+a031);
  a176=(a176*a219);
  a269=(a269+a176);
  a019=(a019*a269);
  a160=(a160*a056);
  a241=(a241*a056);
  a160=(a160+a241);
  a020=(a020/a069);
  a241=(a020*a002);
  a160=(a160+a241);
  a246=(a246/a069);
  a241=(a246*a002);
  a160=(a160+a241);
  a019=(a019*a160);
  a040=(a021*a040);
  a040=(a040*a023);
  a040=(a040*a024);
  a040=(a040*a005);
  a049=(a021*a049);
  a049=(a049*a023);
  a049=(a049*a024);
  a049=(a049*a005);
  a049=(a049*a030);
  a040=(a040-a049);
  a040=(a018*a040);
  a040=(a040*a269);
  a124=(a124*a003);
  a124=(a124*a002);
  a224=(a224*a054);
  a224=(a224*a002);
  a124=(a124+a224);
  a020=(a020*a056);
  a124=(a124+a020);
  a246=(a246*a056);
  a124=(a124+a246);
  a040=(a040*a124);
  a019=(a019+a040);
  a066=(a066/a069);
  a066=(a066*a002);
  a040=(a071/a069);
  a040=(a040*a056);
  a066=(a066+a040);
  a066=(a236*a066);
  a019=(a019+a066);
  a066=(a053*a056);
  a063=(a063*a002);
  a066=(a066+a063);
  a066=(a204*a066);
  a019=(a019+a066);
  a058=(a058*a002);
  a066=(a061*a056);
  a058=(a058+a066);
  a068=(a068/a144);
  a068=(a068*a002);
  a068=(a068*a107);
  a058=(a058+a068);
  a072=(a072/a144);
  a072=(a072*a056);
  a072=(a072*a107);
  a058=(a058+a072);
  a074=(a074/a144);
  a074=(a074*a002);
  a074=(a074*a107);
  a058=(a058+a074);
  a077=(a077/a144);
  a077=(a077*a056);
  a077=(a077*a107);
  a058=(a058+a077);
  a058=(a110*a058);
  a019=(a019+a058);
  a073=(a073/a069);
  a073=(a073*a002);
  a058=(a076/a069);
  a058=(a058*a056);
  a073=(a073+a058);
  a073=(a206*a073);
  a019=(a019+a073);
  a053=(a053*a003);
  a053=(a053*a002);
  a059=(a059*a056);
  a053=(a053+a059);
  a061=(a061*a054);
  a061=(a061*a002);
  a053=(a053+a061);
  a064=(a064*a056);
  a053=(a053+a064);
  a070=(a070*a056);
  a053=(a053+a070);
  a071=(a071*a004);
  a071=(a071/a069);
  a071=(a071*a002);
  a053=(a053+a071);
  a075=(a075*a056);
  a053=(a053+a075);
  a076=(a076*a067);
  a076=(a076/a069);
  a076=(a076*a002);
  a053=(a053+a076);
  a053=(a267*a053);
  a019=(a019+a053);
  a053=(2.*a082);
  a076=(a053*a078);
  a075=casadi_sq(a079);
  a076=(a076/a075);
  a071=(a082/a079);
  a076=(a076-a071);
  a076=(a019*a076);
  a046=(a021*a046);
  a046=(a046*a023);
  a046=(a046*a024);
  a046=(a046*a005);
  a048=(a021*a048);
  a048=(a048*a023);
  a048=(a048*a024);
  a048=(a048*a005);
  a048=(a048*a030);
  a046=(a046+a048);
  a046=(a018*a046);
  a046=(a046*a269);
  a046=(a046*a160);
  a036=(a021*a036);
  a036=(a036*a023);
  a036=(a036*a024);
  a036=(a036*a005);
  a021=(a021*a038);
  a021=(a021*a023);
  a021=(a021*a024);
  a021=(a021*a005);
  a021=(a021*a030);
  a036=(a036+a021);
  a018=(a018*a036);
  a018=(a018*a269);
  a018=(a018*a124);
  a046=(a046+a018);
  a091=(a091/a069);
  a091=(a091*a002);
  a018=(a094/a069);
  a018=(a018*a056);
  a091=(a091+a018);
  a091=(a236*a091);
  a046=(a046+a091);
  a091=(a081*a056);
  a089=(a089*a002);
  a091=(a091+a089);
  a091=(a204*a091);
  a046=(a046+a091);
  a084=(a084*a002);
  a091=(a087*a056);
  a084=(a084+a091);
  a092=(a092/a144);
  a092=(a092*a002);
  a092=(a092*a107);
  a084=(a084+a092);
  a095=(a095/a144);
  a095=(a095*a056);
  a095=(a095*a107);
  a084=(a084+a095);
  a097=(a097/a144);
  a097=(a097*a002);
  a097=(a097*a107);
  a084=(a084+a097);
  a100=(a100/a144);
  a100=(a100*a056);
  a100=(a100*a107);
  a084=(a084+a100);
  a110=(a110*a084);
  a046=(a046+a110);
  a096=(a096/a069);
  a096=(a096*a002);
  a110=(a099/a069);
  a110=(a110*a056);
  a096=(a096+a110);
  a206=(a206*a096);
  a046=(a046+a206);
  a081=(a081*a003);
  a081=(a081*a002);
  a085=(a085*a056);
  a081=(a081+a085);
  a087=(a087*a054);
  a087=(a087*a002);
  a081=(a081+a087);
  a090=(a090*a056);
  a081=(a081+a090);
  a093=(a093*a056);
  a081=(a081+a093);
  a094=(a094*a004);
  a094=(a094/a069);
  a094=(a094*a002);
  a081=(a081+a094);
  a098=(a098*a056);
  a081=(a081+a098);
  a099=(a099*a067);
  a099=(a099/a069);
  a099=(a099*a002);
  a081=(a081+a099);
  a267=(a267*a081);
  a046=(a046+a267);
  a267=(2.*a055);
  a081=(a267*a101);
  a081=(a081/a075);
  a099=(a055/a079);
  a081=(a081-a099);
  a081=(a046*a081);
  a076=(a076+a081);
  a081=(a220*a076);
  a099=(a081*a009);
  a150=(a150+a099);
  a099=(a050*a082);
  a099=(a099/a079);
  a082=(a101*a082);
  a082=(2.*a082);
  a082=(a082/a075);
  a099=(a099+a082);
  a099=(a046*a099);
  a267=(a267*a019);
  a267=(a267*a101);
  a267=(a267/a075);
  a099=(a099+a267);
  a267=(a220*a099);
  a082=(a267*a010);
  a150=(a150+a082);
  a082=arg[2]? arg[2][11] : 0;
  a220=(a220*a082);
  a002=(a220*a010);
  a150=(a150+a002);
  a002=(a047*a103);
  a050=(a050*a055);
  a050=(a050/a079);
  a055=(a078*a055);
  a055=(2.*a055);
  a055=(a055/a075);
  a050=(a050+a055);
  a019=(a019*a050);
  a053=(a053*a046);
  a053=(a053*a078);
  a053=(a053/a075);
  a019=(a019+a053);
  a053=(a002*a019);
  a075=(a053*a112);
  a150=(a150-a075);
  a075=(a002*a076);
  a046=(a075*a232);
  a150=(a150-a046);
  a046=arg[2]? arg[2][10] : 0;
  a002=(a002*a046);
  a050=(a002*a112);
  a150=(a150-a050);
  a050=(a047*a076);
  a050=(a050*a043);
  a055=(a050*a009);
  a150=(a150+a055);
  a055=(a047*a099);
  a055=(a055*a043);
  a079=(a055*a010);
  a150=(a150+a079);
  a047=(a047*a082);
  a047=(a047*a043);
  a079=(a047*a010);
  a150=(a150+a079);
  a079=(a037*a103);
  a069=(a079*a076);
  a098=(a069*a009);
  a150=(a150-a098);
  a098=(a079*a099);
  a056=(a098*a010);
  a150=(a150-a056);
  a079=(a079*a082);
  a056=(a079*a010);
  a150=(a150-a056);
  a056=(a037*a104);
  a094=(a056*a019);
  a004=(a094*a112);
  a150=(a150+a004);
  a004=(a056*a076);
  a093=(a004*a232);
  a150=(a150+a093);
  a056=(a056*a046);
  a093=(a056*a112);
  a150=(a150+a093);
  a093=(a037*a019);
  a093=(a093*a043);
  a090=(a093*a112);
  a150=(a150+a090);
  a090=(a037*a076);
  a090=(a090*a043);
  a087=(a090*a232);
  a150=(a150+a087);
  a037=(a037*a046);
  a037=(a037*a043);
  a087=(a037*a112);
  a150=(a150+a087);
  a081=(a081*a112);
  a150=(a150-a081);
  a267=(a267*a232);
  a150=(a150-a267);
  a220=(a220*a232);
  a150=(a150-a220);
  a053=(a053*a009);
  a150=(a150+a053);
  a075=(a075*a010);
  a150=(a150+a075);
  a002=(a002*a009);
  a150=(a150+a002);
  a050=(a050*a112);
  a150=(a150-a050);
  a055=(a055*a232);
  a150=(a150-a055);
  a047=(a047*a232);
  a150=(a150-a047);
  a069=(a069*a112);
  a150=(a150+a069);
  a098=(a098*a232);
  a150=(a150+a098);
  a079=(a079*a232);
  a150=(a150+a079);
  a094=(a094*a009);
  a150=(a150-a094);
  a004=(a004*a010);
  a150=(a150-a004);
  a056=(a056*a009);
  a150=(a150-a056);
  a093=(a093*a009);
  a150=(a150-a093);
  a090=(a090*a010);
  a150=(a150-a090);
  a037=(a037*a009);
  a150=(a150-a037);
  a080=(a080*a114);
  a080=(a080*a103);
  a080=(a080*a103);
  a150=(a150+a080);
  a080=(a083*a102);
  a037=(a080*a104);
  a150=(a150+a037);
  a080=(a080*a043);
  a150=(a150+a080);
  a083=(a083*a104);
  a083=(a083*a043);
  a150=(a150+a083);
  a083=(a086*a102);
  a080=(a083*a104);
  a150=(a150+a080);
  a083=(a083*a043);
  a150=(a150+a083);
  a086=(a086*a104);
  a086=(a086*a043);
  a150=(a150+a086);
  a088=(a088*a231);
  a088=(a088*a103);
  a088=(a088*a103);
  a150=(a150+a088);
  a088=(a032*a150);
  a086=(a015*a102);
  a086=(a086*a017);
  a086=(a086/a045);
  a086=(a086*a150);
  a088=(a088+a086);
  a086=(a015*a103);
  a086=(a086*a017);
  a086=(a086/a045);
  a051=(a051*a114);
  a083=(a051*a044);
  a062=(a062*a231);
  a044=(a062*a044);
  a083=(a083+a044);
  a044=(a027*a102);
  a080=(a044*a076);
  a037=(a080*a112);
  a083=(a083+a037);
  a037=(a044*a099);
  a090=(a037*a232);
  a083=(a083+a090);
  a044=(a044*a082);
  a090=(a044*a232);
  a083=(a083+a090);
  a090=(a027*a103);
  a093=(a090*a019);
  a056=(a093*a009);
  a083=(a083-a056);
  a056=(a090*a076);
  a004=(a056*a010);
  a083=(a083-a004);
  a090=(a090*a046);
  a004=(a090*a009);
  a083=(a083-a004);
  a004=(a027*a076);
  a004=(a004*a043);
  a094=(a004*a112);
  a083=(a083+a094);
  a094=(a027*a099);
  a094=(a094*a043);
  a079=(a094*a232);
  a083=(a083+a079);
  a027=(a027*a082);
  a027=(a027*a043);
  a079=(a027*a232);
  a083=(a083+a079);
  a079=(a026*a103);
  a098=(a079*a076);
  a069=(a098*a112);
  a083=(a083-a069);
  a099=(a079*a099);
  a069=(a099*a232);
  a083=(a083-a069);
  a079=(a079*a082);
  a082=(a079*a232);
  a083=(a083-a082);
  a082=(a026*a104);
  a069=(a082*a019);
  a047=(a069*a009);
  a083=(a083+a047);
  a047=(a082*a076);
  a055=(a047*a010);
  a083=(a083+a055);
  a082=(a082*a046);
  a055=(a082*a009);
  a083=(a083+a055);
  a019=(a026*a019);
  a019=(a019*a043);
  a055=(a019*a009);
  a083=(a083+a055);
  a076=(a026*a076);
  a076=(a076*a043);
  a055=(a076*a010);
  a083=(a083+a055);
  a026=(a026*a046);
  a026=(a026*a043);
  a046=(a026*a009);
  a083=(a083+a046);
  a080=(a080*a009);
  a083=(a083-a080);
  a037=(a037*a010);
  a083=(a083-a037);
  a044=(a044*a010);
  a083=(a083-a044);
  a093=(a093*a112);
  a083=(a083+a093);
  a056=(a056*a232);
  a083=(a083+a056);
  a090=(a090*a112);
  a083=(a083+a090);
  a004=(a004*a009);
  a083=(a083-a004);
  a094=(a094*a010);
  a083=(a083-a094);
  a027=(a027*a010);
  a083=(a083-a027);
  a098=(a098*a009);
  a083=(a083+a098);
  a099=(a099*a010);
  a083=(a083+a099);
  a079=(a079*a010);
  a083=(a083+a079);
  a069=(a069*a112);
  a083=(a083-a069);
  a047=(a047*a232);
  a083=(a083-a047);
  a082=(a082*a112);
  a083=(a083-a082);
  a019=(a019*a112);
  a083=(a083-a019);
  a076=(a076*a232);
  a083=(a083-a076);
  a026=(a026*a112);
  a083=(a083-a026);
  a026=(a051*a102);
  a076=(a026*a104);
  a083=(a083+a076);
  a026=(a026*a043);
  a083=(a083+a026);
  a051=(a051*a104);
  a051=(a051*a043);
  a083=(a083+a051);
  a057=(a057*a231);
  a057=(a057*a103);
  a057=(a057*a103);
  a083=(a083+a057);
  a060=(a060*a114);
  a060=(a060*a103);
  a060=(a060*a103);
  a083=(a083+a060);
  a102=(a062*a102);
  a060=(a102*a104);
  a083=(a083+a060);
  a102=(a102*a043);
  a083=(a083+a102);
  a062=(a062*a104);
  a062=(a062*a043);
  a083=(a083+a062);
  a062=(a086*a083);
  a088=(a088-a062);
  a088=(a014*a088);
  a088=(a088+a257);
  a257=arg[2]? arg[2][19] : 0;
  a123=(a123*a257);
  a062=arg[2]? arg[2][14] : 0;
  a043=arg[0]? arg[0][23] : 0;
  a102=casadi_sq(a088);
  a032=(a032*a083);
  a086=(a086*a150);
  a032=(a032-a086);
  a104=(a015*a104);
  a104=(a104*a017);
  a104=(a104/a045);
  a104=(a104*a083);
  a032=(a032+a104);
  a014=(a014*a032);
  a014=(a014+a239);
  a239=casadi_sq(a014);
  a102=(a102+a239);
  a102=sqrt(a102);
  a239=(a043*a102);
  a062=(a062+a239);
  a123=(a123*a062);
  a239=arg[2]? arg[2][18] : 0;
  a247=(a247<a239);
  a221=(a221*a177);
  a022=(a022+a221);
  a221=arg[0]? arg[0][24] : 0;
  a202=(a202*a221);
  a022=(a022+a202);
  a202=casadi_fabs(a022);
  a239=(a239+a202);
  a239=(a022/a239);
  a239=(a247?a239:0);
  a247=(!a247);
  a032=casadi_sign(a022);
  a247=(a247?a032:0);
  a239=(a239+a247);
  a123=(a123*a239);
  a088=(a088-a123);
  a123=(-a013);
  a088=casadi_fmax(a088,a123);
  a088=casadi_fmin(a013,a088);
  if (res[0]!=0) res[0][14]=a088;
  a127=(a127*a257);
  a127=(a127*a062);
  a127=(a127*a239);
  a014=(a014-a127);
  a014=casadi_fmax(a014,a123);
  a013=casadi_fmin(a013,a014);
  if (res[0]!=0) res[0][15]=a013;
  a013=arg[3]? arg[3][0] : 0;
  a014=(a013*a204);
  a054=(a054+a014);
  a014=(a015*a163);
  a123=casadi_sq(a013);
  a014=(a014*a123);
  a054=(a054+a014);
  if (res[0]!=0) res[0][16]=a054;
  a054=(a013*a236);
  a067=(a067+a054);
  a015=(a015*a141);
  a015=(a015*a123);
  a067=(a067+a015);
  if (res[0]!=0) res[0][17]=a067;
  a163=(a013*a163);
  a204=(a204+a163);
  if (res[0]!=0) res[0][18]=a204;
  a141=(a013*a141);
  a236=(a236+a141);
  if (res[0]!=0) res[0][19]=a236;
  a105=(a105+a268);
  a105=(a105+a233);
  a105=(a013*a105);
  a112=(a112+a105);
  if (res[0]!=0) res[0][20]=a112;
  a252=(a252+a248);
  a252=(a252+a152);
  a252=(a013*a252);
  a232=(a232+a252);
  if (res[0]!=0) res[0][21]=a232;
  a232=arg[2]? arg[2][5] : 0;
  a252=arg[2]? arg[2][6] : 0;
  a252=(a252+a115);
  a252=(a252+a041);
  a232=(a232/a252);
  a232=(a232-a135);
  a232=(a013*a232);
  a135=(a135+a232);
  if (res[0]!=0) res[0][22]=a135;
  a135=arg[2]? arg[2][17] : 0;
  a232=arg[2]? arg[2][16] : 0;
  a135=(a135*a232);
  a135=(a135*a102);
  a135=(a135*a202);
  a202=arg[2]? arg[2][15] : 0;
  a202=(a043*a202);
  a135=(a135-a202);
  a257=(a257*a135);
  a257=(a013*a257);
  a043=(a043+a257);
  if (res[0]!=0) res[0][23]=a043;
  a043=(a013*a177);
  a221=(a221+a043);
  if (res[0]!=0) res[0][24]=a221;
  a221=arg[2]? arg[2][25] : 0;
  a043=arg[2]? arg[2][26] : 0;
  a043=(a043+a223);
  a043=(a043+a147);
  a221=(a221/a043);
  a221=(a221-a245);
  a221=(a013*a221);
  a245=(a245+a221);
  if (res[0]!=0) res[0][25]=a245;
  a245=arg[2]? arg[2][38] : 0;
  a221=arg[2]? arg[2][37] : 0;
  a245=(a245*a221);
  a245=(a245*a254);
  a245=(a245*a136);
  a136=arg[2]? arg[2][36] : 0;
  a136=(a244*a136);
  a245=(a245-a136);
  a193=(a193*a245);
  a193=(a013*a193);
  a244=(a244+a193);
  if (res[0]!=0) res[0][26]=a244;
  a013=(a013*a108);
  a181=(a181+a013);
  if (res[0]!=0) res[0][27]=a181;
  a181=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][28]=a181;
  a181=arg[0]? arg[0][29] : 0;
  if (res[0]!=0) res[0][29]=a181;
  a181=arg[0]? arg[0][30] : 0;
  if (res[0]!=0) res[0][30]=a181;
  a181=arg[0]? arg[0][31] : 0;
  if (res[0]!=0) res[0][31]=a181;
  a181=arg[0]? arg[0][32] : 0;
  if (res[0]!=0) res[0][32]=a181;
  a181=arg[0]? arg[0][33] : 0;
  if (res[0]!=0) res[0][33]=a181;
  a181=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][34]=a181;
  a181=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][35]=a181;
  a181=arg[0]? arg[0][36] : 0;
  if (res[0]!=0) res[0][36]=a181;
  a181=arg[0]? arg[0][37] : 0;
  if (res[0]!=0) res[0][37]=a181;
  a181=arg[0]? arg[0][38] : 0;
  if (res[0]!=0) res[0][38]=a181;
  a181=arg[0]? arg[0][39] : 0;
  if (res[0]!=0) res[0][39]=a181;
  a181=arg[0]? arg[0][40] : 0;
  if (res[0]!=0) res[0][40]=a181;
  a181=arg[0]? arg[0][41] : 0;
  if (res[0]!=0) res[0][41]=a181;
  a181=arg[0]? arg[0][42] : 0;
  if (res[0]!=0) res[0][42]=a181;
  a181=arg[0]? arg[0][43] : 0;
  if (res[0]!=0) res[0][43]=a181;
  a181=arg[0]? arg[0][44] : 0;
  if (res[0]!=0) res[0][44]=a181;
  a181=arg[0]? arg[0][45] : 0;
  if (res[0]!=0) res[0][45]=a181;
  a181=arg[0]? arg[0][46] : 0;
  if (res[0]!=0) res[0][46]=a181;
  a181=arg[0]? arg[0][47] : 0;
  if (res[0]!=0) res[0][47]=a181;
  a181=arg[0]? arg[0][48] : 0;
  if (res[0]!=0) res[0][48]=a181;
  a181=arg[0]? arg[0][49] : 0;
  if (res[0]!=0) res[0][49]=a181;
  a181=arg[0]? arg[0][50] : 0;
  if (res[0]!=0) res[0][50]=a181;
  a181=arg[0]? arg[0][51] : 0;
  if (res[0]!=0) res[0][51]=a181;
  if (res[0]!=0) res[0][52]=a240;
  if (res[0]!=0) res[0][53]=a208;
  if (res[0]!=0) res[0][54]=a170;
  if (res[0]!=0) res[0][55]=a211;
  if (res[0]!=0) res[0][56]=a022;
  if (res[0]!=0) res[0][57]=a265;
  if (res[0]!=0) res[0][58]=a177;
  if (res[0]!=0) res[0][59]=a108;
  a078=(a078/a117);
  a101=(a101/a117);
  a078=(a078+a101);
  if (res[0]!=0) res[0][60]=a078;
  a113=(a113/a256);
  a261=(a261/a256);
  a113=(a113+a261);
  if (res[0]!=0) res[0][61]=a113;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_agdi_printed(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_agdi_printed_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_agdi_printed_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_agdi_printed_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_agdi_printed_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_sample_agdi_printed_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_sample_agdi_printed_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_sample_agdi_printed_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_sample_agdi_printed_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "ref";
    case 2: return "gains";
    case 3: return "loop";
    case 4: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_sample_agdi_printed_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_sampled";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_sample_agdi_printed_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s10;
    case 2: return casadi_s11;
    case 3: return casadi_s12;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_sample_agdi_printed_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_agdi_printed_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_agdi_printed_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_sample_pid:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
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

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_pid(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_pid_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_pid_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_pid_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_pid_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_sample_pid_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_sample_pid_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_sample_pid_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_sample_pid_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "ref";
    case 2: return "gains";
    case 3: return "loop";
    case 4: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_sample_pid_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_sampled";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_sample_pid_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s10;
    case 2: return casadi_s11;
    case 3: return casadi_s12;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_sample_pid_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_pid_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_pid_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_sample_open_loop:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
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

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_open_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_open_loop_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_open_loop_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_open_loop_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_sample_open_loop_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_sample_open_loop_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_sample_open_loop_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_sample_open_loop_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_sample_open_loop_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "ref";
    case 2: return "gains";
    case 3: return "loop";
    case 4: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_sample_open_loop_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_sampled";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_sample_open_loop_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s10;
    case 2: return casadi_s11;
    case 3: return casadi_s12;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_sample_open_loop_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_open_loop_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_sample_open_loop_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_advance:(z[62],t,dt,loop[11],env[7],p[77])->(z_next[62]) */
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
  casadi_real a204, a205, a206, a207, a208, a209, a210;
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
  a024=arg[5]? arg[5][12] : 0;
  a025=(a024*a010);
  a026=arg[0]? arg[0][11] : 0;
  a027=arg[5]? arg[5][20] : 0;
  a028=(a027*a026);
  a029=arg[5]? arg[5][14] : 0;
  a030=arg[4]? arg[4][1] : 0;
  a031=6.2831853071795862e+00;
  a032=arg[4]? arg[4][3] : 0;
  a031=(a031*a032);
  a033=arg[4]? arg[4][4] : 0;
  a031=(a031/a033);
  a034=arg[4]? arg[4][6] : 0;
  a035=-6.2831853071795862e+00;
  a036=arg[1]? arg[1][0] : 0;
  a037=(a035*a036);
  a037=(a037/a033);
  a037=(a034+a037);
  a038=3.9478417604357432e+01;
  a039=arg[5]? arg[5][1] : 0;
  a040=(a038/a039);
  a041=casadi_sq(a033);
  a040=(a040/a041);
  a042=arg[4]? arg[4][5] : 0;
  a043=cos(a042);
  a044=(a000*a043);
  a045=arg[0]? arg[0][1] : 0;
  a042=sin(a042);
  a046=(a045*a042);
  a044=(a044+a046);
  a044=(a040*a044);
  a037=(a037+a044);
  a044=cos(a037);
  a046=(a031*a044);
  a047=-3.9478417604357432e+01;
  a047=(a047/a039);
  a047=(a047/a041);
  a048=0.;
  a049=arg[0]? arg[0][2] : 0;
  a050=casadi_fmax(a048,a049);
  a050=(a047*a050);
  a050=exp(a050);
  a046=(a046*a050);
  a046=(a046*a042);
  a046=(a030+a046);
  a017=(a017*a010);
  a018=(a018+a017);
  a017=(a046*a018);
  a051=(a003-a017);
  a052=arg[4]? arg[4][0] : 0;
  a053=(a031*a043);
  a054=(a053*a044);
  a054=(a054*a050);
  a054=(a052+a054);
  a055=(a054*a011);
  a051=(a051-a055);
  a056=arg[4]? arg[4][2] : 0;
  a057=(a035*a032);
  a057=(a057/a033);
  a058=(a057*a050);
  a037=sin(a037);
  a058=(a058*a037);
  a058=(a056+a058);
  a059=(a058*a022);
  a059=(a059*a007);
  a051=(a051-a059);
  a060=(a029*a051);
  a028=(a028+a060);
  a060=(a026*a028);
  a025=(a025-a060);
  a060=arg[5]? arg[5][13] : 0;
  a061=(a017+a055);
  a061=(a061+a059);
  a062=(a026*a061);
  a038=(a038*a032);
  a038=(a038/a041);
  a044=(a038*a044);
  a044=(a044*a050);
  a041=(a044*a010);
  a062=(a062-a041);
  a032=arg[0]? arg[0][10] : 0;
  a014=(a014*a010);
  a063=(a014-a008);
  a064=(a046*a063);
  a065=(a054*a019);
  a066=(a064+a065);
  a067=(a058*a012);
  a067=(a067*a022);
  a066=(a066+a067);
  a068=(a032*a066);
  a062=(a062-a068);
  a068=(a038*a050);
  a068=(a068*a042);
  a068=(a068*a037);
  a069=(a068*a022);
  a069=(a069*a013);
  a062=(a062+a069);
  a070=(a038*a043);
  a050=(a070*a050);
  a050=(a050*a037);
  a037=(a050*a005);
  a037=(a037*a022);
  a062=(a062+a037);
  a062=(a060*a062);
  a025=(a025-a062);
  a062=arg[5]? arg[5][19] : 0;
  a071=(a062*a032);
  a072=arg[5]? arg[5][15] : 0;
  a073=(a016-a064);
  a073=(a073-a065);
  a073=(a073-a067);
  a074=(a072*a073);
  a071=(a071+a074);
  a074=(a032*a071);
  a025=(a025+a074);
  a074=(a024/a039);
  a069=(a069-a041);
  a069=(a069+a037);
  a037=(a074*a069);
  a025=(a025+a037);
  a037=arg[5]? arg[5][38] : 0;
  a041=arg[0]? arg[0][13] : 0;
  a075=cos(a041);
  a075=(a037*a075);
  a076=arg[0]? arg[0][12] : 0;
  a077=cos(a076);
  a075=(a075*a077);
  a025=(a025+a075);
  a075=arg[5]? arg[5][21] : 0;
  a058=(a058*a010);
  a078=(a020+a058);
  a079=(a046*a022);
  a079=(a079*a013);
  a078=(a078-a079);
  a054=(a054*a005);
  a054=(a054*a022);
  a078=(a078-a054);
  a005=(a075*a078);
  a080=casadi_fabs(a078);
  a005=(a005*a080);
  a025=(a025+a005);
  a005=arg[5]? arg[5][2] : 0;
  a080=(a005*a026);
  a081=(a080*a003);
  a025=(a025+a081);
  a082=arg[5]? arg[5][6] : 0;
  a083=(a005*a082);
  a084=casadi_sq(a032);
  a085=(a083*a084);
  a025=(a025+a085);
  a085=casadi_sq(a026);
  a086=(a083*a085);
  a025=(a025+a086);
  a086=(a039*a005);
  a087=(a086*a010);
  a025=(a025-a087);
  a087=(a005*a032);
  a088=(a087*a016);
  a025=(a025-a088);
  a089=arg[0]? arg[0][9] : 0;
  a090=(a005*a089);
  a091=(a090*a032);
  a092=arg[5]? arg[5][7] : 0;
  a093=(a091*a092);
  a025=(a025-a093);
  a093=(a090*a026);
  a094=arg[5]? arg[5][8] : 0;
  a095=(a093*a094);
  a025=(a025-a095);
  a095=(a023*a025);
  a096=arg[5]? arg[5][48] : 0;
  a097=(a068*a018);
  a011=(a050*a011);
  a097=(a097+a011);
  a011=(a044*a022);
  a011=(a011*a007);
  a098=(a097+a011);
  a099=(a074*a098);
  a100=(a089*a071);
  a066=(a089*a066);
  a097=(a097+a066);
  a079=(a079-a058);
  a079=(a079+a054);
  a054=(a026*a079);
  a097=(a097-a054);
  a097=(a097+a011);
  a011=(a029*a097);
  a100=(a100+a011);
  a099=(a099-a100);
  a100=(a037*a077);
  a011=sin(a041);
  a100=(a100*a011);
  a099=(a099+a100);
  a100=(a060*a026);
  a100=(a100*a078);
  a099=(a099+a100);
  a100=arg[5]? arg[5][24] : 0;
  a054=(a100*a026);
  a058=casadi_fabs(a026);
  a054=(a054*a058);
  a099=(a099+a054);
  a054=arg[5]? arg[5][31] : 0;
  a066=(a054*a078);
  a066=(a066*a051);
  a099=(a099+a066);
  a066=arg[5]? arg[5][22] : 0;
  a101=(a066*a051);
  a102=(a017-a003);
  a102=(a102+a055);
  a102=(a102+a059);
  a102=casadi_fabs(a102);
  a101=(a101*a102);
  a099=(a099+a101);
  a101=(a090*a016);
  a099=(a099+a101);
  a103=(a005*a092);
  a104=casadi_sq(a089);
  a105=(a103*a104);
  a099=(a099+a105);
  a085=(a103*a085);
  a099=(a099+a085);
  a085=(a024*a022);
  a085=(a085*a007);
  a099=(a099-a085);
  a080=(a080*a020);
  a099=(a099-a080);
  a085=(a086*a022);
  a085=(a085*a007);
  a099=(a099+a085);
  a091=(a091*a082);
  a099=(a099-a091);
  a091=(a087*a026);
  a085=(a091*a094);
  a099=(a099-a085);
  a085=-5.0000000000000000e-01;
  a105=arg[5]? arg[5][37] : 0;
  a085=(a085*a105);
  a106=arg[5]? arg[5][36] : 0;
  a085=(a085*a106);
  a107=arg[5]? arg[5][0] : 0;
  a085=(a085*a107);
  a108=arg[5]? arg[5][35] : 0;
  a109=(a026*a108);
  a109=(a003+a109);
  a109=(a109-a017);
  a109=(a109-a055);
  a109=(a109-a059);
  a109=(a078*a109);
  a059=casadi_sq(a078);
  a055=(a041*a059);
  a109=(a109-a055);
  a055=(a085*a109);
  a099=(a099+a055);
  a055=(a096*a099);
  a095=(a095+a055);
  a055=arg[5]? arg[5][49] : 0;
  a017=sin(a076);
  a110=(a037*a017);
  a068=(a068*a063);
  a050=(a050*a019);
  a068=(a068+a050);
  a079=(a032*a079);
  a079=(a068+a079);
  a061=(a089*a061);
  a079=(a079-a061);
  a044=(a044*a012);
  a044=(a044*a022);
  a079=(a079+a044);
  a061=(a072*a079);
  a110=(a110-a061);
  a061=(a089*a028);
  a110=(a110+a061);
  a068=(a068+a044);
  a044=(a074*a068);
  a110=(a110+a044);
  a044=arg[5]? arg[5][25] : 0;
  a061=(a044*a032);
  a050=casadi_fabs(a032);
  a061=(a061*a050);
  a110=(a110+a061);
  a061=arg[5]? arg[5][32] : 0;
  a019=(a061*a078);
  a019=(a019*a073);
  a110=(a110+a019);
  a019=arg[5]? arg[5][23] : 0;
  a111=(a019*a073);
  a112=(a065-a016);
  a008=(a008-a014);
  a046=(a046*a008);
  a112=(a112-a046);
  a112=(a112+a067);
  a112=casadi_fabs(a112);
  a111=(a111*a112);
  a110=(a110+a111);
  a087=(a087*a020);
  a110=(a110+a087);
  a111=(a005*a094);
  a104=(a111*a104);
  a110=(a110+a104);
  a084=(a111*a084);
  a110=(a110+a084);
  a084=(a024*a012);
  a084=(a084*a022);
  a110=(a110-a084);
  a084=(a060*a032);
  a084=(a084*a078);
  a110=(a110-a084);
  a090=(a090*a003);
  a110=(a110-a090);
  a084=(a086*a012);
  a084=(a084*a022);
  a110=(a110+a084);
  a093=(a093*a082);
  a110=(a110-a093);
  a091=(a091*a092);
  a110=(a110-a091);
  a091=(a032*a108);
  a091=(a016-a091);
  a091=(a091-a064);
  a091=(a091-a065);
  a091=(a091-a067);
  a091=(a078*a091);
  a059=(a076*a059);
  a091=(a091-a059);
  a059=(a085*a091);
  a110=(a110+a059);
  a059=(a055*a110);
  a095=(a095+a059);
  a059=arg[5]? arg[5][50] : 0;
  a067=arg[5]? arg[5][40] : 0;
  a065=arg[5]? arg[5][17] : 0;
  a064=(a065*a032);
  a093=(a062*a073);
  a064=(a064+a093);
  a093=(a026*a064);
  a093=(a067-a093);
  a084=(a028*a073);
  a093=(a093-a084);
  a084=arg[5]? arg[5][18] : 0;
  a104=(a084*a026);
  a046=(a027*a051);
  a104=(a104+a046);
  a046=(a032*a104);
  a093=(a093+a046);
  a046=(a071*a051);
  a093=(a093+a046);
  a046=arg[5]? arg[5][4] : 0;
  a008=(a046*a032);
  a008=(a008*a026);
  a093=(a093+a008);
  a008=arg[5]? arg[5][30] : 0;
  a014=(a008*a089);
  a113=casadi_fabs(a089);
  a014=(a014*a113);
  a093=(a093+a014);
  a014=arg[5]? arg[5][5] : 0;
  a113=(a014*a032);
  a113=(a113*a026);
  a093=(a093-a113);
  a113=arg[5]? arg[5][10] : 0;
  a113=(a024*a113);
  a114=(a113/a039);
  a115=(a114*a068);
  a093=(a093+a115);
  a115=arg[5]? arg[5][11] : 0;
  a115=(a024*a115);
  a116=(a115*a022);
  a116=(a116*a007);
  a093=(a093+a116);
  a116=(a087*a092);
  a093=(a093+a116);
  a116=(a080*a094);
  a093=(a093+a116);
  a116=(a113*a012);
  a116=(a116*a022);
  a093=(a093-a116);
  a116=(a115/a039);
  a117=(a116*a098);
  a093=(a093-a117);
  a117=(a090*a092);
  a093=(a093-a117);
  a117=(a101*a094);
  a093=(a093-a117);
  a117=(a086*a092);
  a118=(a117*a012);
  a118=(a118*a022);
  a093=(a093+a118);
  a118=(a086*a094);
  a119=(a118*a022);
  a119=(a119*a007);
  a093=(a093-a119);
  a119=(a059*a093);
  a095=(a095+a119);
  a119=arg[5]? arg[5][51] : 0;
  a120=(a115*a010);
  a104=(a089*a104);
  a071=(a071*a078);
  a104=(a104+a071);
  a079=(a062*a079);
  a104=(a104+a079);
  a120=(a120-a104);
  a104=(a014*a089);
  a104=(a104*a026);
  a120=(a120+a104);
  a104=arg[5]? arg[5][16] : 0;
  a079=(a104*a089);
  a071=(a079*a026);
  a120=(a120+a071);
  a071=arg[5]? arg[5][28] : 0;
  a121=(a071*a032);
  a121=(a121*a050);
  a120=(a120+a121);
  a121=arg[5]? arg[5][33] : 0;
  a050=(a121*a078);
  a050=(a050*a073);
  a120=(a120+a050);
  a050=arg[5]? arg[5][26] : 0;
  a122=(a050*a073);
  a122=(a122*a112);
  a120=(a120+a122);
  a122=(a060*a078);
  a073=(a122*a073);
  a120=(a120+a073);
  a073=arg[5]? arg[5][3] : 0;
  a112=(a073*a089);
  a123=(a112*a026);
  a120=(a120-a123);
  a123=arg[5]? arg[5][39] : 0;
  a123=(a037*a123);
  a017=(a123*a017);
  a120=(a120-a017);
  a017=arg[5]? arg[5][9] : 0;
  a017=(a024*a017);
  a124=(a017*a012);
  a124=(a124*a022);
  a120=(a120+a124);
  a124=(a116*a069);
  a120=(a120+a124);
  a090=(a090*a082);
  a120=(a120+a090);
  a090=(a081*a094);
  a120=(a120+a090);
  a039=(a017/a039);
  a068=(a039*a068);
  a120=(a120-a068);
  a068=(a118*a010);
  a120=(a120-a068);
  a087=(a087*a082);
  a120=(a120-a087);
  a087=(a088*a094);
  a120=(a120-a087);
  a087=5.0000000000000000e-01;
  a087=(a087*a105);
  a087=(a087*a106);
  a087=(a087*a107);
  a087=(a087*a108);
  a091=(a087*a091);
  a120=(a120+a091);
  a091=(a086*a082);
  a107=(a091*a012);
  a107=(a107*a022);
  a120=(a120-a107);
  a107=(a119*a120);
  a095=(a095+a107);
  a107=arg[5]? arg[5][52] : 0;
  a064=(a089*a064);
  a097=(a027*a097);
  a064=(a064-a097);
  a028=(a028*a078);
  a064=(a064+a028);
  a112=(a112*a032);
  a064=(a064+a112);
  a112=arg[5]? arg[5][29] : 0;
  a028=(a112*a026);
  a028=(a028*a058);
  a064=(a064+a028);
  a028=arg[5]? arg[5][34] : 0;
  a078=(a028*a078);
  a078=(a078*a051);
  a064=(a064+a078);
  a078=arg[5]? arg[5][27] : 0;
  a058=(a078*a051);
  a058=(a058*a102);
  a064=(a064+a058);
  a058=(a113*a010);
  a064=(a064-a058);
  a058=(a046*a089);
  a058=(a058*a032);
  a064=(a064-a058);
  a079=(a079*a032);
  a064=(a064-a079);
  a122=(a122*a051);
  a064=(a064-a122);
  a098=(a039*a098);
  a064=(a064+a098);
  a077=(a123*a077);
  a077=(a077*a011);
  a064=(a064+a077);
  a077=(a117*a010);
  a064=(a064+a077);
  a101=(a101*a082);
  a064=(a064+a101);
  a088=(a088*a092);
  a064=(a064+a088);
  a088=(a017*a022);
  a088=(a088*a007);
  a064=(a064-a088);
  a069=(a114*a069);
  a064=(a064-a069);
  a080=(a080*a082);
  a064=(a064-a080);
  a081=(a081*a092);
  a064=(a064-a081);
  a081=(a091*a022);
  a081=(a081*a007);
  a064=(a064+a081);
  a081=(a085*a108);
  a109=(a081*a109);
  a064=(a064+a109);
  a109=(a107*a064);
  a095=(a095+a109);
  a109=(a021*a095);
  a109=(a003+a109);
  a080=(a032/a022);
  a080=(a080*a007);
  a069=(a026/a022);
  a069=(a069*a012);
  a080=(a080+a069);
  a069=(a021*a080);
  a069=(a004+a069);
  a088=cos(a069);
  a101=(a032*a007);
  a077=tan(a009);
  a101=(a101*a077);
  a101=(a089+a101);
  a011=(a026*a012);
  a011=(a011*a077);
  a101=(a101+a011);
  a011=(a021*a101);
  a011=(a006+a011);
  a077=sin(a011);
  a098=(a088*a077);
  a122=(a032*a012);
  a051=(a026*a007);
  a122=(a122-a051);
  a051=(a021*a122);
  a051=(a009+a051);
  a079=sin(a051);
  a058=(a098*a079);
  a011=cos(a011);
  a069=sin(a069);
  a102=(a011*a069);
  a058=(a058-a102);
  a097=(a109*a058);
  a106=arg[5]? arg[5][53] : 0;
  a105=(a106*a025);
  a068=arg[5]? arg[5][54] : 0;
  a090=(a068*a099);
  a105=(a105+a090);
  a090=arg[5]? arg[5][55] : 0;
  a124=(a090*a110);
  a105=(a105+a124);
  a124=arg[5]? arg[5][56] : 0;
  a125=(a124*a093);
  a105=(a105+a125);
  a125=arg[5]? arg[5][57] : 0;
  a126=(a125*a120);
  a105=(a105+a126);
  a126=arg[5]? arg[5][58] : 0;
  a127=(a126*a064);
  a105=(a105+a127);
  a127=(a021*a105);
  a127=(a016+a127);
  a128=(a077*a069);
  a129=(a011*a088);
  a130=(a129*a079);
  a130=(a128+a130);
  a131=(a127*a130);
  a097=(a097+a131);
  a131=arg[5]? arg[5][41] : 0;
  a132=(a131*a025);
  a133=arg[5]? arg[5][42] : 0;
  a134=(a133*a099);
  a132=(a132+a134);
  a134=arg[5]? arg[5][43] : 0;
  a135=(a134*a110);
  a132=(a132+a135);
  a135=arg[5]? arg[5][44] : 0;
  a136=(a135*a093);
  a132=(a132+a136);
  a136=arg[5]? arg[5][45] : 0;
  a137=(a136*a120);
  a132=(a132+a137);
  a137=arg[5]? arg[5][46] : 0;
  a138=(a137*a064);
  a132=(a132+a138);
  a138=(a021*a132);
  a138=(a020+a138);
  a139=(a138*a088);
  a140=cos(a051);
  a139=(a139*a140);
  a097=(a097+a139);
  a139=(2.*a097);
  a139=(a015+a139);
  a141=(a024*a079);
  a142=arg[5]? arg[5][71] : 0;
  a143=(a142*a025);
  a144=arg[5]? arg[5][72] : 0;
  a145=(a144*a099);
  a143=(a143+a145);
  a145=arg[5]? arg[5][73] : 0;
  a146=(a145*a110);
  a143=(a143+a146);
  a146=arg[5]? arg[5][74] : 0;
  a147=(a146*a093);
  a143=(a143+a147);
  a147=arg[5]? arg[5][75] : 0;
  a148=(a147*a120);
  a143=(a143+a148);
  a148=arg[5]? arg[5][76] : 0;
  a149=(a148*a064);
  a143=(a143+a149);
  a149=(a021*a143);
  a149=(a026+a149);
  a150=(a027*a149);
  a151=(a036+a021);
  a151=(a035*a151);
  a151=(a151/a033);
  a151=(a034+a151);
  a015=(a021*a015);
  a015=(a000+a015);
  a015=(a015*a043);
  a018=(a003*a018);
  a063=(a016*a063);
  a018=(a018+a063);
  a063=(a020*a022);
  a063=(a063*a013);
  a018=(a018+a063);
  a063=(a021*a018);
  a063=(a045+a063);
  a063=(a063*a042);
  a015=(a015+a063);
  a015=(a040*a015);
  a015=(a151+a015);
  a063=cos(a015);
  a013=(a031*a063);
  a152=(a003*a022);
  a152=(a152*a007);
  a010=(a020*a010);
  a152=(a152-a010);
  a012=(a016*a012);
  a012=(a012*a022);
  a152=(a152+a012);
  a012=(a021*a152);
  a012=(a049+a012);
  a012=casadi_fmax(a048,a012);
  a012=(a047*a012);
  a012=exp(a012);
  a013=(a013*a012);
  a013=(a013*a042);
  a013=(a030+a013);
  a128=(a128*a079);
  a129=(a129+a128);
  a128=(a013*a129);
  a022=(a109-a128);
  a010=(a053*a063);
  a010=(a010*a012);
  a010=(a052+a010);
  a007=(a010*a058);
  a022=(a022-a007);
  a153=(a057*a012);
  a015=sin(a015);
  a153=(a153*a015);
  a153=(a056+a153);
  a154=(a153*a140);
  a154=(a154*a077);
  a022=(a022-a154);
  a155=(a029*a022);
  a150=(a150+a155);
  a155=(a149*a150);
  a141=(a141-a155);
  a155=(a128+a007);
  a155=(a155+a154);
  a156=(a149*a155);
  a063=(a038*a063);
  a063=(a063*a012);
  a157=(a063*a079);
  a156=(a156-a157);
  a158=arg[5]? arg[5][65] : 0;
  a159=(a158*a025);
  a160=arg[5]? arg[5][66] : 0;
  a161=(a160*a099);
  a159=(a159+a161);
  a161=arg[5]? arg[5][67] : 0;
  a162=(a161*a110);
  a159=(a159+a162);
  a162=arg[5]? arg[5][68] : 0;
  a163=(a162*a093);
  a159=(a159+a163);
  a163=arg[5]? arg[5][69] : 0;
  a164=(a163*a120);
  a159=(a159+a164);
  a164=arg[5]? arg[5][70] : 0;
  a165=(a164*a064);
  a159=(a159+a165);
  a165=(a021*a159);
  a165=(a032+a165);
  a102=(a102*a079);
  a166=(a102-a098);
  a167=(a013*a166);
  a168=(a010*a130);
  a169=(a167+a168);
  a170=(a153*a011);
  a170=(a170*a140);
  a169=(a169+a170);
  a171=(a165*a169);
  a156=(a156-a171);
  a171=(a038*a012);
  a171=(a171*a042);
  a171=(a171*a015);
  a172=(a171*a140);
  a172=(a172*a069);
  a156=(a156+a172);
  a012=(a070*a012);
  a012=(a012*a015);
  a015=(a012*a088);
  a015=(a015*a140);
  a156=(a156+a015);
  a156=(a060*a156);
  a141=(a141-a156);
  a156=(a062*a165);
  a173=(a127-a167);
  a173=(a173-a168);
  a173=(a173-a170);
  a174=(a072*a173);
  a156=(a156+a174);
  a174=(a165*a156);
  a141=(a141+a174);
  a172=(a172-a157);
  a172=(a172+a015);
  a015=(a074*a172);
  a141=(a141+a015);
  a015=arg[3]? arg[3][2] : 0;
  a157=(-a015);
  a174=arg[0]? arg[0][15] : 0;
  a175=(a174-a041);
  a176=arg[3]? arg[3][3] : 0;
  a175=(a175/a176);
  a175=casadi_fmax(a157,a175);
  a175=casadi_fmin(a015,a175);
  a177=(a021*a175);
  a177=(a041+a177);
  a178=cos(a177);
  a178=(a037*a178);
  a179=arg[0]? arg[0][14] : 0;
  a180=(a179-a076);
  a180=(a180/a176);
  a180=casadi_fmax(a157,a180);
  a180=casadi_fmin(a015,a180);
  a181=(a021*a180);
  a181=(a076+a181);
  a182=cos(a181);
  a178=(a178*a182);
  a141=(a141+a178);
  a153=(a153*a079);
  a178=(a138+a153);
  a183=(a013*a140);
  a183=(a183*a069);
  a178=(a178-a183);
  a010=(a010*a088);
  a010=(a010*a140);
  a178=(a178-a010);
  a088=(a075*a178);
  a184=casadi_fabs(a178);
  a088=(a088*a184);
  a141=(a141+a088);
  a088=(a005*a149);
  a184=(a088*a109);
  a141=(a141+a184);
  a185=casadi_sq(a165);
  a186=(a083*a185);
  a141=(a141+a186);
  a186=casadi_sq(a149);
  a187=(a083*a186);
  a141=(a141+a187);
  a187=(a086*a079);
  a141=(a141-a187);
  a187=(a005*a165);
  a188=(a187*a127);
  a141=(a141-a188);
  a189=arg[5]? arg[5][59] : 0;
  a025=(a189*a025);
  a190=arg[5]? arg[5][60] : 0;
  a099=(a190*a099);
  a025=(a025+a099);
  a099=arg[5]? arg[5][61] : 0;
  a110=(a099*a110);
  a025=(a025+a110);
  a110=arg[5]? arg[5][62] : 0;
  a093=(a110*a093);
  a025=(a025+a093);
  a093=arg[5]? arg[5][63] : 0;
  a120=(a093*a120);
  a025=(a025+a120);
  a120=arg[5]? arg[5][64] : 0;
  a064=(a120*a064);
  a025=(a025+a064);
  a064=(a021*a025);
  a064=(a089+a064);
  a191=(a005*a064);
  a192=(a191*a165);
  a193=(a192*a092);
  a141=(a141-a193);
  a193=(a191*a149);
  a194=(a193*a094);
  a141=(a141-a194);
  a194=(a023*a141);
  a195=(a171*a129);
  a058=(a012*a058);
  a195=(a195+a058);
  a058=(a063*a140);
  a058=(a058*a077);
  a196=(a195+a058);
  a197=(a074*a196);
  a198=(a064*a156);
  a169=(a064*a169);
  a195=(a195+a169);
  a183=(a183-a153);
  a183=(a183+a010);
  a010=(a149*a183);
  a195=(a195-a010);
  a195=(a195+a058);
  a058=(a029*a195);
  a198=(a198+a058);
  a197=(a197-a198);
  a198=(a037*a182);
  a058=sin(a177);
  a198=(a198*a058);
  a197=(a197+a198);
  a198=(a060*a149);
  a198=(a198*a178);
  a197=(a197+a198);
  a198=(a100*a149);
  a010=casadi_fabs(a149);
  a198=(a198*a010);
  a197=(a197+a198);
  a198=(a054*a178);
  a198=(a198*a022);
  a197=(a197+a198);
  a198=(a066*a022);
  a153=(a128-a109);
  a153=(a153+a007);
  a153=(a153+a154);
  a153=casadi_fabs(a153);
  a198=(a198*a153);
  a197=(a197+a198);
  a198=(a191*a127);
  a197=(a197+a198);
  a169=casadi_sq(a064);
  a199=(a103*a169);
  a197=(a197+a199);
  a186=(a103*a186);
  a197=(a197+a186);
  a186=(a024*a140);
  a186=(a186*a077);
  a197=(a197-a186);
  a088=(a088*a138);
  a197=(a197-a088);
  a186=(a086*a140);
  a186=(a186*a077);
  a197=(a197+a186);
  a192=(a192*a082);
  a197=(a197-a192);
  a192=(a187*a149);
  a186=(a192*a094);
  a197=(a197-a186);
  a186=(a149*a108);
  a186=(a109+a186);
  a186=(a186-a128);
  a186=(a186-a007);
  a186=(a186-a154);
  a186=(a178*a186);
  a154=casadi_sq(a178);
  a007=(a177*a154);
  a186=(a186-a007);
  a007=(a085*a186);
  a197=(a197+a007);
  a007=(a096*a197);
  a194=(a194+a007);
  a007=sin(a181);
  a128=(a037*a007);
  a171=(a171*a166);
  a012=(a012*a130);
  a171=(a171+a012);
  a183=(a165*a183);
  a183=(a171+a183);
  a155=(a064*a155);
  a183=(a183-a155);
  a063=(a063*a011);
  a063=(a063*a140);
  a183=(a183+a063);
  a155=(a072*a183);
  a128=(a128-a155);
  a155=(a064*a150);
  a128=(a128+a155);
  a171=(a171+a063);
  a063=(a074*a171);
  a128=(a128+a063);
  a063=(a044*a165);
  a155=casadi_fabs(a165);
  a063=(a063*a155);
  a128=(a128+a063);
  a063=(a061*a178);
  a063=(a063*a173);
  a128=(a128+a063);
  a063=(a019*a173);
  a012=(a168-a127);
  a098=(a098-a102);
  a013=(a013*a098);
  a012=(a012-a013);
  a012=(a012+a170);
  a012=casadi_fabs(a012);
  a063=(a063*a012);
  a128=(a128+a063);
  a187=(a187*a138);
  a128=(a128+a187);
  a169=(a111*a169);
  a128=(a128+a169);
  a185=(a111*a185);
  a128=(a128+a185);
  a185=(a024*a011);
  a185=(a185*a140);
  a128=(a128-a185);
  a185=(a060*a165);
  a185=(a185*a178);
  a128=(a128-a185);
  a191=(a191*a109);
  a128=(a128-a191);
  a185=(a086*a011);
  a185=(a185*a140);
  a128=(a128+a185);
  a193=(a193*a082);
  a128=(a128-a193);
  a192=(a192*a092);
  a128=(a128-a192);
  a192=(a165*a108);
  a192=(a127-a192);
  a192=(a192-a167);
  a192=(a192-a168);
  a192=(a192-a170);
  a192=(a178*a192);
  a154=(a181*a154);
  a192=(a192-a154);
  a154=(a085*a192);
  a128=(a128+a154);
  a154=(a055*a128);
  a194=(a194+a154);
  a154=(a065*a165);
  a170=(a062*a173);
  a154=(a154+a170);
  a170=(a149*a154);
  a170=(a067-a170);
  a168=(a150*a173);
  a170=(a170-a168);
  a168=(a084*a149);
  a167=(a027*a022);
  a168=(a168+a167);
  a167=(a165*a168);
  a170=(a170+a167);
  a167=(a156*a022);
  a170=(a170+a167);
  a167=(a046*a165);
  a167=(a167*a149);
  a170=(a170+a167);
  a167=(a008*a064);
  a193=casadi_fabs(a064);
  a167=(a167*a193);
  a170=(a170+a167);
  a167=(a014*a165);
  a167=(a167*a149);
  a170=(a170-a167);
  a167=(a114*a171);
  a170=(a170+a167);
  a167=(a115*a140);
  a167=(a167*a077);
  a170=(a170+a167);
  a167=(a187*a092);
  a170=(a170+a167);
  a167=(a088*a094);
  a170=(a170+a167);
  a167=(a113*a011);
  a167=(a167*a140);
  a170=(a170-a167);
  a167=(a116*a196);
  a170=(a170-a167);
  a167=(a191*a092);
  a170=(a170-a167);
  a167=(a198*a094);
  a170=(a170-a167);
  a167=(a117*a011);
  a167=(a167*a140);
  a170=(a170+a167);
  a167=(a118*a140);
  a167=(a167*a077);
  a170=(a170-a167);
  a167=(a059*a170);
  a194=(a194+a167);
  a167=(a115*a079);
  a168=(a064*a168);
  a156=(a156*a178);
  a168=(a168+a156);
  a183=(a062*a183);
  a168=(a168+a183);
  a167=(a167-a168);
  a168=(a014*a064);
  a168=(a168*a149);
  a167=(a167+a168);
  a168=(a104*a064);
  a183=(a168*a149);
  a167=(a167+a183);
  a183=(a071*a165);
  a183=(a183*a155);
  a167=(a167+a183);
  a183=(a121*a178);
  a183=(a183*a173);
  a167=(a167+a183);
  a183=(a050*a173);
  a183=(a183*a012);
  a167=(a167+a183);
  a183=(a060*a178);
  a173=(a183*a173);
  a167=(a167+a173);
  a173=(a073*a064);
  a012=(a173*a149);
  a167=(a167-a012);
  a007=(a123*a007);
  a167=(a167-a007);
  a007=(a017*a011);
  a007=(a007*a140);
  a167=(a167+a007);
  a007=(a116*a172);
  a167=(a167+a007);
  a191=(a191*a082);
  a167=(a167+a191);
  a191=(a184*a094);
  a167=(a167+a191);
  a171=(a039*a171);
  a167=(a167-a171);
  a171=(a118*a079);
  a167=(a167-a171);
  a187=(a187*a082);
  a167=(a167-a187);
  a187=(a188*a094);
  a167=(a167-a187);
  a192=(a087*a192);
  a167=(a167+a192);
  a192=(a091*a011);
  a192=(a192*a140);
  a167=(a167-a192);
  a192=(a119*a167);
  a194=(a194+a192);
  a154=(a064*a154);
  a195=(a027*a195);
  a154=(a154-a195);
  a150=(a150*a178);
  a154=(a154+a150);
  a173=(a173*a165);
  a154=(a154+a173);
  a173=(a112*a149);
  a173=(a173*a010);
  a154=(a154+a173);
  a178=(a028*a178);
  a178=(a178*a022);
  a154=(a154+a178);
  a178=(a078*a022);
  a178=(a178*a153);
  a154=(a154+a178);
  a178=(a113*a079);
  a154=(a154-a178);
  a178=(a046*a064);
  a178=(a178*a165);
  a154=(a154-a178);
  a168=(a168*a165);
  a154=(a154-a168);
  a183=(a183*a022);
  a154=(a154-a183);
  a196=(a039*a196);
  a154=(a154+a196);
  a182=(a123*a182);
  a182=(a182*a058);
  a154=(a154+a182);
  a182=(a117*a079);
  a154=(a154+a182);
  a198=(a198*a082);
  a154=(a154+a198);
  a188=(a188*a092);
  a154=(a154+a188);
  a188=(a017*a140);
  a188=(a188*a077);
  a154=(a154-a188);
  a172=(a114*a172);
  a154=(a154-a172);
  a088=(a088*a082);
  a154=(a154-a088);
  a184=(a184*a092);
  a154=(a154-a184);
  a184=(a091*a140);
  a184=(a184*a077);
  a154=(a154+a184);
  a186=(a081*a186);
  a154=(a154+a186);
  a186=(a107*a154);
  a194=(a194+a186);
  a186=(a021*a194);
  a186=(a003+a186);
  a184=(a165/a140);
  a184=(a184*a077);
  a088=(a149/a140);
  a088=(a088*a011);
  a184=(a184+a088);
  a088=(a021*a184);
  a088=(a004+a088);
  a172=cos(a088);
  a188=(a165*a077);
  a051=tan(a051);
  a188=(a188*a051);
  a064=(a064+a188);
  a188=(a149*a011);
  a188=(a188*a051);
  a064=(a064+a188);
  a188=(a021*a064);
  a188=(a006+a188);
  a051=sin(a188);
  a198=(a172*a051);
  a165=(a165*a011);
  a149=(a149*a077);
  a165=(a165-a149);
  a149=(a021*a165);
  a149=(a009+a149);
  a182=sin(a149);
  a058=(a198*a182);
  a188=cos(a188);
  a088=sin(a088);
  a196=(a188*a088);
  a058=(a058-a196);
  a183=(a186*a058);
  a022=(a106*a141);
  a168=(a068*a197);
  a022=(a022+a168);
  a168=(a090*a128);
  a022=(a022+a168);
  a168=(a124*a170);
  a022=(a022+a168);
  a168=(a125*a167);
  a022=(a022+a168);
  a168=(a126*a154);
  a022=(a022+a168);
  a168=(a021*a022);
  a168=(a016+a168);
  a178=(a051*a088);
  a153=(a188*a172);
  a173=(a153*a182);
  a173=(a178+a173);
  a010=(a168*a173);
  a183=(a183+a010);
  a010=(a131*a141);
  a150=(a133*a197);
  a010=(a010+a150);
  a150=(a134*a128);
  a010=(a010+a150);
  a150=(a135*a170);
  a010=(a010+a150);
  a150=(a136*a167);
  a010=(a010+a150);
  a150=(a137*a154);
  a010=(a010+a150);
  a150=(a021*a010);
  a150=(a020+a150);
  a195=(a150*a172);
  a192=cos(a149);
  a195=(a195*a192);
  a183=(a183+a195);
  a195=(2.*a183);
  a139=(a139+a195);
  a195=(a024*a182);
  a187=(a142*a141);
  a171=(a144*a197);
  a187=(a187+a171);
  a171=(a145*a128);
  a187=(a187+a171);
  a171=(a146*a170);
  a187=(a187+a171);
  a171=(a147*a167);
  a187=(a187+a171);
  a171=(a148*a154);
  a187=(a187+a171);
  a171=(a021*a187);
  a171=(a026+a171);
  a191=(a027*a171);
  a097=(a021*a097);
  a097=(a000+a097);
  a097=(a097*a043);
  a129=(a109*a129);
  a166=(a127*a166);
  a129=(a129+a166);
  a166=(a138*a140);
  a166=(a166*a069);
  a129=(a129+a166);
  a166=(a021*a129);
  a166=(a045+a166);
  a166=(a166*a042);
  a097=(a097+a166);
  a097=(a040*a097);
  a151=(a151+a097);
  a097=cos(a151);
  a166=(a031*a097);
  a109=(a109*a140);
  a109=(a109*a077);
  a138=(a138*a079);
  a109=(a109-a138);
  a127=(a127*a011);
  a127=(a127*a140);
  a109=(a109+a127);
  a127=(a021*a109);
  a127=(a049+a127);
  a127=casadi_fmax(a048,a127);
  a127=(a047*a127);
  a127=exp(a127);
  a166=(a166*a127);
  a166=(a166*a042);
  a166=(a030+a166);
  a178=(a178*a182);
  a153=(a153+a178);
  a178=(a166*a153);
  a140=(a186-a178);
  a011=(a053*a097);
  a011=(a011*a127);
  a011=(a052+a011);
  a138=(a011*a058);
  a140=(a140-a138);
  a079=(a057*a127);
  a151=sin(a151);
  a079=(a079*a151);
  a079=(a056+a079);
  a077=(a079*a192);
  a077=(a077*a051);
  a140=(a140-a077);
  a069=(a029*a140);
  a191=(a191+a069);
  a069=(a171*a191);
  a195=(a195-a069);
  a069=(a178+a138);
  a069=(a069+a077);
  a007=(a171*a069);
  a097=(a038*a097);
  a097=(a097*a127);
  a012=(a097*a182);
  a007=(a007-a012);
  a155=(a158*a141);
  a156=(a160*a197);
  a155=(a155+a156);
  a156=(a161*a128);
  a155=(a155+a156);
  a156=(a162*a170);
  a155=(a155+a156);
  a156=(a163*a167);
  a155=(a155+a156);
  a156=(a164*a154);
  a155=(a155+a156);
  a156=(a021*a155);
  a156=(a032+a156);
  a196=(a196*a182);
  a193=(a196-a198);
  a185=(a166*a193);
  a169=(a011*a173);
  a063=(a185+a169);
  a013=(a079*a188);
  a013=(a013*a192);
  a063=(a063+a013);
  a098=(a156*a063);
  a007=(a007-a098);
  a098=(a038*a127);
  a098=(a098*a042);
  a098=(a098*a151);
  a102=(a098*a192);
  a102=(a102*a088);
  a007=(a007+a102);
  a127=(a070*a127);
  a127=(a127*a151);
  a151=(a127*a172);
  a151=(a151*a192);
  a007=(a007+a151);
  a007=(a060*a007);
  a195=(a195-a007);
  a007=(a062*a156);
  a130=(a168-a185);
  a130=(a130-a169);
  a130=(a130-a013);
  a199=(a072*a130);
  a007=(a007+a199);
  a199=(a156*a007);
  a195=(a195+a199);
  a102=(a102-a012);
  a102=(a102+a151);
  a151=(a074*a102);
  a195=(a195+a151);
  a177=(a174-a177);
  a177=(a177/a176);
  a177=casadi_fmax(a157,a177);
  a177=casadi_fmin(a015,a177);
  a151=(a021*a177);
  a151=(a041+a151);
  a012=cos(a151);
  a012=(a037*a012);
  a181=(a179-a181);
  a181=(a181/a176);
  a181=casadi_fmax(a157,a181);
  a181=casadi_fmin(a015,a181);
  a199=(a021*a181);
  a199=(a076+a199);
  a200=cos(a199);
  a012=(a012*a200);
  a195=(a195+a012);
  a079=(a079*a182);
  a012=(a150+a079);
  a201=(a166*a192);
  a201=(a201*a088);
  a012=(a012-a201);
  a011=(a011*a172);
  a011=(a011*a192);
  a012=(a012-a011);
  a172=(a075*a012);
  a202=casadi_fabs(a012);
  a172=(a172*a202);
  a195=(a195+a172);
  a172=(a005*a171);
  a202=(a172*a186);
  a195=(a195+a202);
  a203=casadi_sq(a156);
  a204=(a083*a203);
  a195=(a195+a204);
  a204=casadi_sq(a171);
  a205=(a083*a204);
  a195=(a195+a205);
  a205=(a086*a182);
  a195=(a195-a205);
  a205=(a005*a156);
  a206=(a205*a168);
  a195=(a195-a206);
  a141=(a189*a141);
  a197=(a190*a197);
  a141=(a141+a197);
  a128=(a099*a128);
  a141=(a141+a128);
  a170=(a110*a170);
  a141=(a141+a170);
  a167=(a093*a167);
  a141=(a141+a167);
  a154=(a120*a154);
  a141=(a141+a154);
  a021=(a021*a141);
  a021=(a089+a021);
  a154=(a005*a021);
  a167=(a154*a156);
  a170=(a167*a092);
  a195=(a195-a170);
  a170=(a154*a171);
  a128=(a170*a094);
  a195=(a195-a128);
  a128=(a023*a195);
  a197=(a098*a153);
  a058=(a127*a058);
  a197=(a197+a058);
  a058=(a097*a192);
  a058=(a058*a051);
  a207=(a197+a058);
  a208=(a074*a207);
  a209=(a021*a007);
  a063=(a021*a063);
  a197=(a197+a063);
  a201=(a201-a079);
  a201=(a201+a011);
  a011=(a171*a201);
  a197=(a197-a011);
  a197=(a197+a058);
  a058=(a029*a197);
  a209=(a209+a058);
  a208=(a208-a209);
  a209=(a037*a200);
  a058=sin(a151);
  a209=(a209*a058);
  a208=(a208+a209);
  a209=(a060*a171);
  a209=(a209*a012);
  a208=(a208+a209);
  a209=(a100*a171);
  a011=casadi_fabs(a171);
  a209=(a209*a011);
  a208=(a208+a209);
  a209=(a054*a012);
  a209=(a209*a140);
  a208=(a208+a209);
  a209=(a066*a140);
  a079=(a178-a186);
  a079=(a079+a138);
  a079=(a079+a077);
  a079=casadi_fabs(a079);
  a209=(a209*a079);
  a208=(a208+a209);
  a209=(a154*a168);
  a208=(a208+a209);
  a063=casadi_sq(a021);
  a210=(a103*a063);
  a208=(a208+a210);
  a204=(a103*a204);
  a208=(a208+a204);
  a204=(a024*a192);
  a204=(a204*a051);
  a208=(a208-a204);
  a172=(a172*a150);
  a208=(a208-a172);
  a204=(a086*a192);
  a204=(a204*a051);
  a208=(a208+a204);
  a167=(a167*a082);
  a208=(a208-a167);
  a167=(a205*a171);
  a204=(a167*a094);
  a208=(a208-a204);
  a204=(a171*a108);
  a204=(a186+a204);
  a204=(a204-a178);
  a204=(a204-a138);
  a204=(a204-a077);
  a204=(a012*a204);
  a077=casadi_sq(a012);
  a138=(a151*a077);
  a204=(a204-a138);
  a138=(a085*a204);
  a208=(a208+a138);
  a138=(a096*a208);
  a128=(a128+a138);
  a138=sin(a199);
  a178=(a037*a138);
  a098=(a098*a193);
  a127=(a127*a173);
  a098=(a098+a127);
  a201=(a156*a201);
  a201=(a098+a201);
  a069=(a021*a069);
  a201=(a201-a069);
  a097=(a097*a188);
  a097=(a097*a192);
  a201=(a201+a097);
  a069=(a072*a201);
  a178=(a178-a069);
  a069=(a021*a191);
  a178=(a178+a069);
  a098=(a098+a097);
  a097=(a074*a098);
  a178=(a178+a097);
  a097=(a044*a156);
  a069=casadi_fabs(a156);
  a097=(a097*a069);
  a178=(a178+a097);
  a097=(a061*a012);
  a097=(a097*a130);
  a178=(a178+a097);
  a097=(a019*a130);
  a127=(a169-a168);
  a198=(a198-a196);
  a166=(a166*a198);
  a127=(a127-a166);
  a127=(a127+a013);
  a127=casadi_fabs(a127);
  a097=(a097*a127);
  a178=(a178+a097);
  a205=(a205*a150);
  a178=(a178+a205);
  a063=(a111*a063);
  a178=(a178+a063);
  a203=(a111*a203);
  a178=(a178+a203);
  a203=(a024*a188);
  a203=(a203*a192);
  a178=(a178-a203);
  a203=(a060*a156);
  a203=(a203*a012);
  a178=(a178-a203);
  a154=(a154*a186);
  a178=(a178-a154);
  a203=(a086*a188);
  a203=(a203*a192);
  a178=(a178+a203);
  a170=(a170*a082);
  a178=(a178-a170);
  a167=(a167*a092);
  a178=(a178-a167);
  a167=(a156*a108);
  a167=(a168-a167);
  a167=(a167-a185);
  a167=(a167-a169);
  a167=(a167-a013);
  a167=(a012*a167);
  a077=(a199*a077);
  a167=(a167-a077);
  a077=(a085*a167);
  a178=(a178+a077);
  a077=(a055*a178);
  a128=(a128+a077);
  a077=(a065*a156);
  a013=(a062*a130);
  a077=(a077+a013);
  a013=(a171*a077);
  a013=(a067-a013);
  a169=(a191*a130);
  a013=(a013-a169);
  a169=(a084*a171);
  a185=(a027*a140);
  a169=(a169+a185);
  a185=(a156*a169);
  a013=(a013+a185);
  a185=(a007*a140);
  a013=(a013+a185);
  a185=(a046*a156);
  a185=(a185*a171);
  a013=(a013+a185);
  a185=(a008*a021);
  a170=casadi_fabs(a021);
  a185=(a185*a170);
  a013=(a013+a185);
  a185=(a014*a156);
  a185=(a185*a171);
  a013=(a013-a185);
  a185=(a114*a098);
  a013=(a013+a185);
  a185=(a115*a192);
  a185=(a185*a051);
  a013=(a013+a185);
  a185=(a205*a092);
  a013=(a013+a185);
  a185=(a172*a094);
  a013=(a013+a185);
  a185=(a113*a188);
  a185=(a185*a192);
  a013=(a013-a185);
  a185=(a116*a207);
  a013=(a013-a185);
  a185=(a154*a092);
  a013=(a013-a185);
  a185=(a209*a094);
  a013=(a013-a185);
  a185=(a117*a188);
  a185=(a185*a192);
  a013=(a013+a185);
  a185=(a118*a192);
  a185=(a185*a051);
  a013=(a013-a185);
  a185=(a059*a013);
  a128=(a128+a185);
  a185=(a115*a182);
  a169=(a021*a169);
  a007=(a007*a012);
  a169=(a169+a007);
  a201=(a062*a201);
  a169=(a169+a201);
  a185=(a185-a169);
  a169=(a014*a021);
  a169=(a169*a171);
  a185=(a185+a169);
  a169=(a104*a021);
  a201=(a169*a171);
  a185=(a185+a201);
  a201=(a071*a156);
  a201=(a201*a069);
  a185=(a185+a201);
  a201=(a121*a012);
  a201=(a201*a130);
  a185=(a185+a201);
  a201=(a050*a130);
  a201=(a201*a127);
  a185=(a185+a201);
  a201=(a060*a012);
  a130=(a201*a130);
  a185=(a185+a130);
  a130=(a073*a021);
  a127=(a130*a171);
  a185=(a185-a127);
  a138=(a123*a138);
  a185=(a185-a138);
  a138=(a017*a188);
  a138=(a138*a192);
  a185=(a185+a138);
  a138=(a116*a102);
  a185=(a185+a138);
  a154=(a154*a082);
  a185=(a185+a154);
  a154=(a202*a094);
  a185=(a185+a154);
  a098=(a039*a098);
  a185=(a185-a098);
  a098=(a118*a182);
  a185=(a185-a098);
  a205=(a205*a082);
  a185=(a185-a205);
  a205=(a206*a094);
  a185=(a185-a205);
  a167=(a087*a167);
  a185=(a185+a167);
  a167=(a091*a188);
  a167=(a167*a192);
  a185=(a185-a167);
  a167=(a119*a185);
  a128=(a128+a167);
  a077=(a021*a077);
  a197=(a027*a197);
  a077=(a077-a197);
  a191=(a191*a012);
  a077=(a077+a191);
  a130=(a130*a156);
  a077=(a077+a130);
  a130=(a112*a171);
  a130=(a130*a011);
  a077=(a077+a130);
  a012=(a028*a012);
  a012=(a012*a140);
  a077=(a077+a012);
  a012=(a078*a140);
  a012=(a012*a079);
  a077=(a077+a012);
  a012=(a113*a182);
  a077=(a077-a012);
  a012=(a046*a021);
  a012=(a012*a156);
  a077=(a077-a012);
  a169=(a169*a156);
  a077=(a077-a169);
  a201=(a201*a140);
  a077=(a077-a201);
  a207=(a039*a207);
  a077=(a077+a207);
  a200=(a123*a200);
  a200=(a200*a058);
  a077=(a077+a200);
  a200=(a117*a182);
  a077=(a077+a200);
  a209=(a209*a082);
  a077=(a077+a209);
  a206=(a206*a092);
  a077=(a077+a206);
  a206=(a017*a192);
  a206=(a206*a051);
  a077=(a077-a206);
  a102=(a114*a102);
  a077=(a077-a102);
  a172=(a172*a082);
  a077=(a077-a172);
  a202=(a202*a092);
  a077=(a077-a202);
  a202=(a091*a192);
  a202=(a202*a051);
  a077=(a077+a202);
  a204=(a081*a204);
  a077=(a077+a204);
  a204=(a107*a077);
  a128=(a128+a204);
  a204=(a001*a128);
  a204=(a003+a204);
  a202=(a156/a192);
  a202=(a202*a051);
  a172=(a171/a192);
  a172=(a172*a188);
  a202=(a202+a172);
  a172=(a001*a202);
  a172=(a004+a172);
  a102=cos(a172);
  a206=(a156*a051);
  a149=tan(a149);
  a206=(a206*a149);
  a021=(a021+a206);
  a206=(a171*a188);
  a206=(a206*a149);
  a021=(a021+a206);
  a206=(a001*a021);
  a206=(a006+a206);
  a149=sin(a206);
  a209=(a102*a149);
  a156=(a156*a188);
  a171=(a171*a051);
  a156=(a156-a171);
  a171=(a001*a156);
  a171=(a009+a171);
  a200=sin(a171);
  a058=(a209*a200);
  a206=cos(a206);
  a172=sin(a172);
  a207=(a206*a172);
  a058=(a058-a207);
  a201=(a204*a058);
  a140=(a106*a195);
  a169=(a068*a208);
  a140=(a140+a169);
  a169=(a090*a178);
  a140=(a140+a169);
  a169=(a124*a013);
  a140=(a140+a169);
  a169=(a125*a185);
  a140=(a140+a169);
  a169=(a126*a077);
  a140=(a140+a169);
  a169=(a001*a140);
  a169=(a016+a169);
  a012=(a149*a172);
  a079=(a206*a102);
  a130=(a079*a200);
  a130=(a012+a130);
  a011=(a169*a130);
  a201=(a201+a011);
  a011=(a131*a195);
  a191=(a133*a208);
  a011=(a011+a191);
  a191=(a134*a178);
  a011=(a011+a191);
  a191=(a135*a013);
  a011=(a011+a191);
  a191=(a136*a185);
  a011=(a011+a191);
  a191=(a137*a077);
  a011=(a011+a191);
  a191=(a001*a011);
  a191=(a020+a191);
  a197=(a191*a102);
  a167=cos(a171);
  a197=(a197*a167);
  a201=(a201+a197);
  a139=(a139+a201);
  a139=(a002*a139);
  a139=(a000+a139);
  if (res[0]!=0) res[0][0]=a139;
  a129=(2.*a129);
  a018=(a018+a129);
  a153=(a186*a153);
  a193=(a168*a193);
  a153=(a153+a193);
  a193=(a150*a192);
  a193=(a193*a088);
  a153=(a153+a193);
  a193=(2.*a153);
  a018=(a018+a193);
  a012=(a012*a200);
  a079=(a079+a012);
  a012=(a204*a079);
  a207=(a207*a200);
  a193=(a207-a209);
  a088=(a169*a193);
  a012=(a012+a088);
  a088=(a191*a167);
  a088=(a088*a172);
  a012=(a012+a088);
  a018=(a018+a012);
  a018=(a002*a018);
  a018=(a045+a018);
  if (res[0]!=0) res[0][1]=a018;
  a109=(2.*a109);
  a152=(a152+a109);
  a186=(a186*a192);
  a186=(a186*a051);
  a150=(a150*a182);
  a186=(a186-a150);
  a168=(a168*a188);
  a168=(a168*a192);
  a186=(a186+a168);
  a168=(2.*a186);
  a152=(a152+a168);
  a168=(a204*a167);
  a168=(a168*a149);
  a192=(a191*a200);
  a168=(a168-a192);
  a192=(a169*a206);
  a192=(a192*a167);
  a168=(a168+a192);
  a152=(a152+a168);
  a152=(a002*a152);
  a152=(a049+a152);
  if (res[0]!=0) res[0][2]=a152;
  a064=(2.*a064);
  a101=(a101+a064);
  a021=(2.*a021);
  a101=(a101+a021);
  a021=(a189*a195);
  a064=(a190*a208);
  a021=(a021+a064);
  a064=(a099*a178);
  a021=(a021+a064);
  a064=(a110*a013);
  a021=(a021+a064);
  a064=(a093*a185);
  a021=(a021+a064);
  a064=(a120*a077);
  a021=(a021+a064);
  a064=(a001*a021);
  a064=(a089+a064);
  a152=(a158*a195);
  a168=(a160*a208);
  a152=(a152+a168);
  a168=(a161*a178);
  a152=(a152+a168);
  a168=(a162*a013);
  a152=(a152+a168);
  a168=(a163*a185);
  a152=(a152+a168);
  a168=(a164*a077);
  a152=(a152+a168);
  a168=(a001*a152);
  a168=(a032+a168);
  a192=(a168*a149);
  a171=tan(a171);
  a192=(a192*a171);
  a192=(a064+a192);
  a195=(a142*a195);
  a208=(a144*a208);
  a195=(a195+a208);
  a178=(a145*a178);
  a195=(a195+a178);
  a013=(a146*a013);
  a195=(a195+a013);
  a185=(a147*a185);
  a195=(a195+a185);
  a077=(a148*a077);
  a195=(a195+a077);
  a077=(a001*a195);
  a077=(a026+a077);
  a185=(a077*a206);
  a185=(a185*a171);
  a192=(a192+a185);
  a101=(a101+a192);
  a101=(a002*a101);
  a006=(a006+a101);
  if (res[0]!=0) res[0][3]=a006;
  a165=(2.*a165);
  a122=(a122+a165);
  a156=(2.*a156);
  a122=(a122+a156);
  a156=(a168*a206);
  a165=(a077*a149);
  a156=(a156-a165);
  a122=(a122+a156);
  a122=(a002*a122);
  a009=(a009+a122);
  if (res[0]!=0) res[0][4]=a009;
  a184=(2.*a184);
  a080=(a080+a184);
  a202=(2.*a202);
  a080=(a080+a202);
  a202=(a168/a167);
  a202=(a202*a149);
  a184=(a077/a167);
  a184=(a184*a206);
  a202=(a202+a184);
  a080=(a080+a202);
  a080=(a002*a080);
  a004=(a004+a080);
  if (res[0]!=0) res[0][5]=a004;
  a010=(2.*a010);
  a132=(a132+a010);
  a011=(2.*a011);
  a132=(a132+a011);
  a011=(a024*a200);
  a010=(a027*a077);
  a036=(a036+a001);
  a035=(a035*a036);
  a035=(a035/a033);
  a034=(a034+a035);
  a183=(a001*a183);
  a000=(a000+a183);
  a000=(a000*a043);
  a153=(a001*a153);
  a045=(a045+a153);
  a045=(a045*a042);
  a000=(a000+a045);
  a040=(a040*a000);
  a034=(a034+a040);
  a040=cos(a034);
  a031=(a031*a040);
  a186=(a001*a186);
  a049=(a049+a186);
  a048=casadi_fmax(a048,a049);
  a047=(a047*a048);
  a047=exp(a047);
  a031=(a031*a047);
  a031=(a031*a042);
  a030=(a030+a031);
  a031=(a030*a079);
  a048=(a204-a031);
  a053=(a053*a040);
  a053=(a053*a047);
  a052=(a052+a053);
  a053=(a052*a058);
  a048=(a048-a053);
  a057=(a057*a047);
  a034=sin(a034);
  a057=(a057*a034);
  a056=(a056+a057);
  a057=(a056*a167);
  a057=(a057*a149);
  a048=(a048-a057);
  a049=(a029*a048);
  a010=(a010+a049);
  a049=(a077*a010);
  a011=(a011-a049);
  a049=(a031+a053);
  a049=(a049+a057);
  a186=(a077*a049);
  a040=(a038*a040);
  a040=(a040*a047);
  a000=(a040*a200);
  a186=(a186-a000);
  a045=(a030*a193);
  a153=(a052*a130);
  a043=(a045+a153);
  a183=(a056*a206);
  a183=(a183*a167);
  a043=(a043+a183);
  a035=(a168*a043);
  a186=(a186-a035);
  a038=(a038*a047);
  a038=(a038*a042);
  a038=(a038*a034);
  a042=(a038*a167);
  a042=(a042*a172);
  a186=(a186+a042);
  a070=(a070*a047);
  a070=(a070*a034);
  a034=(a070*a102);
  a034=(a034*a167);
  a186=(a186+a034);
  a186=(a060*a186);
  a011=(a011-a186);
  a186=(a062*a168);
  a047=(a169-a045);
  a047=(a047-a153);
  a047=(a047-a183);
  a035=(a072*a047);
  a186=(a186+a035);
  a035=(a168*a186);
  a011=(a011+a035);
  a042=(a042-a000);
  a042=(a042+a034);
  a034=(a074*a042);
  a011=(a011+a034);
  a151=(a174-a151);
  a151=(a151/a176);
  a151=casadi_fmax(a157,a151);
  a151=casadi_fmin(a015,a151);
  a034=(a001*a151);
  a034=(a041+a034);
  a000=cos(a034);
  a000=(a037*a000);
  a199=(a179-a199);
  a199=(a199/a176);
  a199=casadi_fmax(a157,a199);
  a199=casadi_fmin(a015,a199);
  a001=(a001*a199);
  a001=(a076+a001);
  a035=cos(a001);
  a000=(a000*a035);
  a011=(a011+a000);
  a056=(a056*a200);
  a000=(a191+a056);
  a033=(a030*a167);
  a033=(a033*a172);
  a000=(a000-a033);
  a052=(a052*a102);
  a052=(a052*a167);
  a000=(a000-a052);
  a075=(a075*a000);
  a102=casadi_fabs(a000);
  a075=(a075*a102);
  a011=(a011+a075);
  a075=(a005*a077);
  a102=(a075*a204);
  a011=(a011+a102);
  a172=casadi_sq(a168);
  a036=(a083*a172);
  a011=(a011+a036);
  a036=casadi_sq(a077);
  a083=(a083*a036);
  a011=(a011+a083);
  a083=(a086*a200);
  a011=(a011-a083);
  a083=(a005*a168);
  a004=(a083*a169);
  a011=(a011-a004);
  a005=(a005*a064);
  a080=(a005*a168);
  a202=(a080*a092);
  a011=(a011-a202);
  a202=(a005*a077);
  a184=(a202*a094);
  a011=(a011-a184);
  a131=(a131*a011);
  a079=(a038*a079);
  a058=(a070*a058);
  a079=(a079+a058);
  a058=(a040*a167);
  a058=(a058*a149);
  a184=(a079+a058);
  a009=(a074*a184);
  a122=(a064*a186);
  a043=(a064*a043);
  a079=(a079+a043);
  a033=(a033-a056);
  a033=(a033+a052);
  a052=(a077*a033);
  a079=(a079-a052);
  a079=(a079+a058);
  a029=(a029*a079);
  a122=(a122+a029);
  a009=(a009-a122);
  a122=(a037*a035);
  a029=sin(a034);
  a122=(a122*a029);
  a009=(a009+a122);
  a122=(a060*a077);
  a122=(a122*a000);
  a009=(a009+a122);
  a100=(a100*a077);
  a122=casadi_fabs(a077);
  a100=(a100*a122);
  a009=(a009+a100);
  a054=(a054*a000);
  a054=(a054*a048);
  a009=(a009+a054);
  a066=(a066*a048);
  a054=(a031-a204);
  a054=(a054+a053);
  a054=(a054+a057);
  a054=casadi_fabs(a054);
  a066=(a066*a054);
  a009=(a009+a066);
  a066=(a005*a169);
  a009=(a009+a066);
  a100=casadi_sq(a064);
  a058=(a103*a100);
  a009=(a009+a058);
  a103=(a103*a036);
  a009=(a009+a103);
  a103=(a024*a167);
  a103=(a103*a149);
  a009=(a009-a103);
  a075=(a075*a191);
  a009=(a009-a075);
  a103=(a086*a167);
  a103=(a103*a149);
  a009=(a009+a103);
  a080=(a080*a082);
  a009=(a009-a080);
  a080=(a083*a077);
  a103=(a080*a094);
  a009=(a009-a103);
  a103=(a077*a108);
  a103=(a204+a103);
  a103=(a103-a031);
  a103=(a103-a053);
  a103=(a103-a057);
  a103=(a000*a103);
  a057=casadi_sq(a000);
  a053=(a034*a057);
  a103=(a103-a053);
  a053=(a085*a103);
  a009=(a009+a053);
  a133=(a133*a009);
  a131=(a131+a133);
  a133=sin(a001);
  a037=(a037*a133);
  a038=(a038*a193);
  a070=(a070*a130);
  a038=(a038+a070);
  a033=(a168*a033);
  a033=(a038+a033);
  a049=(a064*a049);
  a033=(a033-a049);
  a040=(a040*a206);
  a040=(a040*a167);
  a033=(a033+a040);
  a072=(a072*a033);
  a037=(a037-a072);
  a072=(a064*a010);
  a037=(a037+a072);
  a038=(a038+a040);
  a074=(a074*a038);
  a037=(a037+a074);
  a044=(a044*a168);
  a074=casadi_fabs(a168);
  a044=(a044*a074);
  a037=(a037+a044);
  a061=(a061*a000);
  a061=(a061*a047);
  a037=(a037+a061);
  a019=(a019*a047);
  a061=(a153-a169);
  a209=(a209-a207);
  a030=(a030*a209);
  a061=(a061-a030);
  a061=(a061+a183);
  a061=casadi_fabs(a061);
  a019=(a019*a061);
  a037=(a037+a019);
  a083=(a083*a191);
  a037=(a037+a083);
  a100=(a111*a100);
  a037=(a037+a100);
  a111=(a111*a172);
  a037=(a037+a111);
  a024=(a024*a206);
  a024=(a024*a167);
  a037=(a037-a024);
  a024=(a060*a168);
  a024=(a024*a000);
  a037=(a037-a024);
  a005=(a005*a204);
  a037=(a037-a005);
  a086=(a086*a206);
  a086=(a086*a167);
  a037=(a037+a086);
  a202=(a202*a082);
  a037=(a037-a202);
  a080=(a080*a092);
  a037=(a037-a080);
  a108=(a168*a108);
  a169=(a169-a108);
  a169=(a169-a045);
  a169=(a169-a153);
  a169=(a169-a183);
  a169=(a000*a169);
  a057=(a001*a057);
  a169=(a169-a057);
  a085=(a085*a169);
  a037=(a037+a085);
  a134=(a134*a037);
  a131=(a131+a134);
  a065=(a065*a168);
  a134=(a062*a047);
  a065=(a065+a134);
  a134=(a077*a065);
  a067=(a067-a134);
  a134=(a010*a047);
  a067=(a067-a134);
  a084=(a084*a077);
  a134=(a027*a048);
  a084=(a084+a134);
  a134=(a168*a084);
  a067=(a067+a134);
  a134=(a186*a048);
  a067=(a067+a134);
  a134=(a046*a168);
  a134=(a134*a077);
  a067=(a067+a134);
  a008=(a008*a064);
  a134=casadi_fabs(a064);
  a008=(a008*a134);
  a067=(a067+a008);
  a008=(a014*a168);
  a008=(a008*a077);
  a067=(a067-a008);
  a008=(a114*a038);
  a067=(a067+a008);
  a008=(a115*a167);
  a008=(a008*a149);
  a067=(a067+a008);
  a008=(a083*a092);
  a067=(a067+a008);
  a008=(a075*a094);
  a067=(a067+a008);
  a008=(a113*a206);
  a008=(a008*a167);
  a067=(a067-a008);
  a008=(a116*a184);
  a067=(a067-a008);
  a008=(a005*a092);
  a067=(a067-a008);
  a008=(a066*a094);
  a067=(a067-a008);
  a008=(a117*a206);
  a008=(a008*a167);
  a067=(a067+a008);
  a008=(a118*a167);
  a008=(a008*a149);
  a067=(a067-a008);
  a135=(a135*a067);
  a131=(a131+a135);
  a115=(a115*a200);
  a084=(a064*a084);
  a186=(a186*a000);
  a084=(a084+a186);
  a062=(a062*a033);
  a084=(a084+a062);
  a115=(a115-a084);
  a014=(a014*a064);
  a014=(a014*a077);
  a115=(a115+a014);
  a104=(a104*a064);
  a014=(a104*a077);
  a115=(a115+a014);
  a071=(a071*a168);
  a071=(a071*a074);
  a115=(a115+a071);
  a121=(a121*a000);
  a121=(a121*a047);
  a115=(a115+a121);
  a050=(a050*a047);
  a050=(a050*a061);
  a115=(a115+a050);
  a060=(a060*a000);
  a047=(a060*a047);
  a115=(a115+a047);
  a073=(a073*a064);
  a047=(a073*a077);
  a115=(a115-a047);
  a133=(a123*a133);
  a115=(a115-a133);
  a133=(a017*a206);
  a133=(a133*a167);
  a115=(a115+a133);
  a116=(a116*a042);
  a115=(a115+a116);
  a005=(a005*a082);
  a115=(a115+a005);
  a005=(a102*a094);
  a115=(a115+a005);
  a038=(a039*a038);
  a115=(a115-a038);
  a118=(a118*a200);
  a115=(a115-a118);
  a083=(a083*a082);
  a115=(a115-a083);
  a094=(a004*a094);
  a115=(a115-a094);
  a087=(a087*a169);
  a115=(a115+a087);
  a206=(a091*a206);
  a206=(a206*a167);
  a115=(a115-a206);
  a136=(a136*a115);
  a131=(a131+a136);
  a065=(a064*a065);
  a027=(a027*a079);
  a065=(a065-a027);
  a010=(a010*a000);
  a065=(a065+a010);
  a073=(a073*a168);
  a065=(a065+a073);
  a112=(a112*a077);
  a112=(a112*a122);
  a065=(a065+a112);
  a028=(a028*a000);
  a028=(a028*a048);
  a065=(a065+a028);
  a078=(a078*a048);
  a078=(a078*a054);
  a065=(a065+a078);
  a113=(a113*a200);
  a065=(a065-a113);
  a046=(a046*a064);
  a046=(a046*a168);
  a065=(a065-a046);
  a104=(a104*a168);
  a065=(a065-a104);
  a060=(a060*a048);
  a065=(a065-a060);
  a039=(a039*a184);
  a065=(a065+a039);
  a123=(a123*a035);
  a123=(a123*a029);
  a065=(a065+a123);
  a117=(a117*a200);
  a065=(a065+a117);
  a066=(a066*a082);
  a065=(a065+a066);
  a004=(a004*a092);
  a065=(a065+a004);
  a017=(a017*a167);
  a017=(a017*a149);
  a065=(a065-a017);
  a114=(a114*a042);
  a065=(a065-a114);
  a075=(a075*a082);
  a065=(a065-a075);
  a102=(a102*a092);
  a065=(a065-a102);
  a091=(a091*a167);
  a091=(a091*a149);
  a065=(a065+a091);
  a081=(a081*a103);
  a065=(a065+a081);
  a137=(a137*a065);
  a131=(a131+a137);
  a132=(a132+a131);
  a132=(a002*a132);
  a020=(a020+a132);
  if (res[0]!=0) res[0][6]=a020;
  a194=(2.*a194);
  a095=(a095+a194);
  a128=(2.*a128);
  a095=(a095+a128);
  a023=(a023*a011);
  a096=(a096*a009);
  a023=(a023+a096);
  a055=(a055*a037);
  a023=(a023+a055);
  a059=(a059*a067);
  a023=(a023+a059);
  a119=(a119*a115);
  a023=(a023+a119);
  a107=(a107*a065);
  a023=(a023+a107);
  a095=(a095+a023);
  a095=(a002*a095);
  a003=(a003+a095);
  if (res[0]!=0) res[0][7]=a003;
  a022=(2.*a022);
  a105=(a105+a022);
  a140=(2.*a140);
  a105=(a105+a140);
  a106=(a106*a011);
  a068=(a068*a009);
  a106=(a106+a068);
  a090=(a090*a037);
  a106=(a106+a090);
  a124=(a124*a067);
  a106=(a106+a124);
  a125=(a125*a115);
  a106=(a106+a125);
  a126=(a126*a065);
  a106=(a106+a126);
  a105=(a105+a106);
  a105=(a002*a105);
  a016=(a016+a105);
  if (res[0]!=0) res[0][8]=a016;
  a141=(2.*a141);
  a025=(a025+a141);
  a021=(2.*a021);
  a025=(a025+a021);
  a189=(a189*a011);
  a190=(a190*a009);
  a189=(a189+a190);
  a099=(a099*a037);
  a189=(a189+a099);
  a110=(a110*a067);
  a189=(a189+a110);
  a093=(a093*a115);
  a189=(a189+a093);
  a120=(a120*a065);
  a189=(a189+a120);
  a025=(a025+a189);
  a025=(a002*a025);
  a089=(a089+a025);
  if (res[0]!=0) res[0][9]=a089;
  a155=(2.*a155);
  a159=(a159+a155);
  a152=(2.*a152);
  a159=(a159+a152);
  a158=(a158*a011);
  a160=(a160*a009);
  a158=(a158+a160);
  a161=(a161*a037);
  a158=(a158+a161);
  a162=(a162*a067);
  a158=(a158+a162);
  a163=(a163*a115);
  a158=(a158+a163);
  a164=(a164*a065);
  a158=(a158+a164);
  a159=(a159+a158);
  a159=(a002*a159);
  a032=(a032+a159);
  if (res[0]!=0) res[0][10]=a032;
  a187=(2.*a187);
  a143=(a143+a187);
  a195=(2.*a195);
  a143=(a143+a195);
  a142=(a142*a011);
  a144=(a144*a009);
  a142=(a142+a144);
  a145=(a145*a037);
  a142=(a142+a145);
  a146=(a146*a067);
  a142=(a142+a146);
  a147=(a147*a115);
  a142=(a142+a147);
  a148=(a148*a065);
  a142=(a142+a148);
  a143=(a143+a142);
  a143=(a002*a143);
  a026=(a026+a143);
  if (res[0]!=0) res[0][11]=a026;
  a181=(2.*a181);
  a180=(a180+a181);
  a199=(2.*a199);
  a180=(a180+a199);
  a001=(a179-a001);
  a001=(a001/a176);
  a001=casadi_fmax(a157,a001);
  a001=casadi_fmin(a015,a001);
  a180=(a180+a001);
  a180=(a002*a180);
  a076=(a076+a180);
  if (res[0]!=0) res[0][12]=a076;
  a177=(2.*a177);
  a175=(a175+a177);
  a151=(2.*a151);
  a175=(a175+a151);
  a034=(a174-a034);
  a034=(a034/a176);
  a157=casadi_fmax(a157,a034);
  a015=casadi_fmin(a015,a157);
  a175=(a175+a015);
  a002=(a002*a175);
  a041=(a041+a002);
  if (res[0]!=0) res[0][13]=a041;
  if (res[0]!=0) res[0][14]=a179;
  if (res[0]!=0) res[0][15]=a174;
  a174=arg[0]? arg[0][16] : 0;
  if (res[0]!=0) res[0][16]=a174;
  a174=arg[0]? arg[0][17] : 0;
  if (res[0]!=0) res[0][17]=a174;
  a174=arg[0]? arg[0][18] : 0;
  if (res[0]!=0) res[0][18]=a174;
  a174=arg[0]? arg[0][19] : 0;
  if (res[0]!=0) res[0][19]=a174;
  a174=arg[0]? arg[0][20] : 0;
  if (res[0]!=0) res[0][20]=a174;
  a174=arg[0]? arg[0][21] : 0;
  if (res[0]!=0) res[0][21]=a174;
  a174=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][22]=a174;
  a174=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][23]=a174;
  a174=arg[0]? arg[0][24] : 0;
  if (res[0]!=0) res[0][24]=a174;
  a174=arg[0]? arg[0][25] : 0;
  if (res[0]!=0) res[0][25]=a174;
  a174=arg[0]? arg[0][26] : 0;
  if (res[0]!=0) res[0][26]=a174;
  a174=arg[0]? arg[0][27] : 0;
  if (res[0]!=0) res[0][27]=a174;
  a174=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][28]=a174;
  a174=arg[0]? arg[0][29] : 0;
  if (res[0]!=0) res[0][29]=a174;
  a174=arg[0]? arg[0][30] : 0;
  if (res[0]!=0) res[0][30]=a174;
  a174=arg[0]? arg[0][31] : 0;
  if (res[0]!=0) res[0][31]=a174;
  a174=arg[0]? arg[0][32] : 0;
  if (res[0]!=0) res[0][32]=a174;
  a174=arg[0]? arg[0][33] : 0;
  if (res[0]!=0) res[0][33]=a174;
  a174=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][34]=a174;
  a174=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][35]=a174;
  a174=arg[0]? arg[0][36] : 0;
  if (res[0]!=0) res[0][36]=a174;
  a174=arg[0]? arg[0][37] : 0;
  if (res[0]!=0) res[0][37]=a174;
  a174=arg[0]? arg[0][38] : 0;
  if (res[0]!=0) res[0][38]=a174;
  a174=arg[0]? arg[0][39] : 0;
  if (res[0]!=0) res[0][39]=a174;
  a174=arg[0]? arg[0][40] : 0;
  if (res[0]!=0) res[0][40]=a174;
  a174=arg[0]? arg[0][41] : 0;
  if (res[0]!=0) res[0][41]=a174;
  a174=arg[0]? arg[0][42] : 0;
  if (res[0]!=0) res[0][42]=a174;
  a174=arg[0]? arg[0][43] : 0;
  if (res[0]!=0) res[0][43]=a174;
  a174=arg[0]? arg[0][44] : 0;
  if (res[0]!=0) res[0][44]=a174;
  a174=arg[0]? arg[0][45] : 0;
  if (res[0]!=0) res[0][45]=a174;
  a174=arg[0]? arg[0][46] : 0;
  if (res[0]!=0) res[0][46]=a174;
  a174=arg[0]? arg[0][47] : 0;
  if (res[0]!=0) res[0][47]=a174;
  a174=arg[0]? arg[0][48] : 0;
  if (res[0]!=0) res[0][48]=a174;
  a174=arg[0]? arg[0][49] : 0;
  if (res[0]!=0) res[0][49]=a174;
  a174=arg[0]? arg[0][50] : 0;
  if (res[0]!=0) res[0][50]=a174;
  a174=arg[0]? arg[0][51] : 0;
  if (res[0]!=0) res[0][51]=a174;
  a174=arg[0]? arg[0][52] : 0;
  if (res[0]!=0) res[0][52]=a174;
  a174=arg[0]? arg[0][53] : 0;
  if (res[0]!=0) res[0][53]=a174;
  a174=arg[0]? arg[0][54] : 0;
  if (res[0]!=0) res[0][54]=a174;
  a174=arg[0]? arg[0][55] : 0;
  if (res[0]!=0) res[0][55]=a174;
  a174=arg[0]? arg[0][56] : 0;
  if (res[0]!=0) res[0][56]=a174;
  a174=arg[0]? arg[0][57] : 0;
  if (res[0]!=0) res[0][57]=a174;
  a174=arg[0]? arg[0][58] : 0;
  if (res[0]!=0) res[0][58]=a174;
  a174=arg[0]? arg[0][59] : 0;
  if (res[0]!=0) res[0][59]=a174;
  a174=arg[0]? arg[0][60] : 0;
  if (res[0]!=0) res[0][60]=a174;
  a174=arg[0]? arg[0][61] : 0;
  if (res[0]!=0) res[0][61]=a174;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_advance(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_advance_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_advance_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_advance_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_advance_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_advance_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_advance_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_advance_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_advance_name_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_advance_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_advance_sparsity_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_advance_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_advance_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_advance_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_hold:(z[62],ref[8],gains[83],loop[11],p[77])->(z_sampled[62]) */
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

/* agdi_thrust_vector_ring_wing_sample:(i0,i1[62],i2[8],i3[83],i4[11],i5[77])->(o0[62]) */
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

/* agdi_thrust_vector_ring_wing_step:(z[62],t,sample,dt,ref[8],gains[83],loop[11],env[7],p_plant[77],p_ctrl[77])->(z_next[62]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, w0, w1, w3, *w4=w+270, *w8=w+332, *w9=w+394;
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
  /* #10: @8 = agdi_thrust_vector_ring_wing_sample(@0, @4, @5, @6, @2, @7) */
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
  /* #15: @4 = agdi_thrust_vector_ring_wing_advance(@8, @0, @1, @2, @9, @7) */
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

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_step(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_step_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_step_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_step_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_step_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_step_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_step_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_step_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_step_name_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_step_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_step_sparsity_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_step_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_step_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 21;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 401;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_step_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 21*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 401*sizeof(casadi_real);
  return 0;
}

/* agdi_thrust_vector_ring_wing_chunk:(z[62],t[1x256],sample[1x256],dt,ref[8x256],gains[83],loop[11],env[7],p_plant[77],p_ctrl[77])->(z_steps[62x256]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w00=w+583, w02, w04, w05, *w10=w+645, *w13=w+652;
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
  /* #13: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #18: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #23: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #28: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #33: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #38: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #43: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #48: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #53: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #58: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #63: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #68: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #73: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #78: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #83: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #88: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #93: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #98: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #103: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #108: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #113: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #118: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #123: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #128: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #133: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #138: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #143: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #148: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #153: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #158: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #163: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #168: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #173: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #178: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #183: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #188: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #193: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #198: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #203: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #208: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #213: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #218: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #223: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #228: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #233: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #238: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #243: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #248: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #253: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #258: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #263: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #268: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #273: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #278: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #283: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #288: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #293: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #298: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #303: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #308: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #313: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #318: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #323: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #328: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #333: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #338: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #343: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #348: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #353: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #358: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #363: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #368: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #373: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #378: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #383: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #388: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #393: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #398: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #403: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #408: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #413: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #418: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #423: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #428: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #433: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #438: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #443: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #448: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #453: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #458: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #463: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #468: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #473: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #478: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #483: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #488: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #493: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #498: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #503: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #508: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #513: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #518: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #523: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #528: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #533: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #538: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #543: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #548: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #553: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #558: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #563: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #568: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #573: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #578: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #583: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #588: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #593: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #598: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #603: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #608: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #613: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #618: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #623: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #628: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #633: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #638: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #643: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #648: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #653: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #658: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #663: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #668: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #673: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #678: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #683: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #688: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #693: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #698: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #703: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #708: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #713: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #718: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #723: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #728: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #733: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #738: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #743: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #748: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #753: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #758: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #763: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #768: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #773: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #778: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #783: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #788: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #793: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #798: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #803: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #808: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #813: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #818: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #823: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #828: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #833: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #838: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #843: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #848: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #853: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #858: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #863: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #868: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #873: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #878: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #883: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #888: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #893: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #898: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #903: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #908: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #913: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #918: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #923: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #928: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #933: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #938: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #943: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #948: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #953: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #958: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #963: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #968: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #973: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #978: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #983: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #988: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #993: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #998: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1003: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1008: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1013: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1018: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1023: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1028: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1033: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1038: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1043: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1048: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1053: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1058: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1063: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1068: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1073: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1078: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1083: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1088: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1093: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1098: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1103: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1108: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1113: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1118: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1123: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1128: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1133: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1138: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1143: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1148: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1153: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1158: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1163: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1168: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1173: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1178: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1183: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1188: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1193: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1198: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1203: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1208: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1213: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1218: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1223: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1228: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1233: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1238: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1243: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1248: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1253: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1258: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1263: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1268: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1273: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1278: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1283: @13 = agdi_thrust_vector_ring_wing_step(@0, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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
  /* #1288: @0 = agdi_thrust_vector_ring_wing_step(@13, @2, @4, @5, @7, @8, @9, @10, @11, @12) */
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

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_chunk(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_chunk_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_chunk_release(int mem) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_chunk_incref(void) {
}

CASADI_SYMBOL_EXPORT void agdi_thrust_vector_ring_wing_chunk_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_chunk_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int agdi_thrust_vector_ring_wing_chunk_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real agdi_thrust_vector_ring_wing_chunk_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_chunk_name_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const char* agdi_thrust_vector_ring_wing_chunk_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_steps";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_chunk_sparsity_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const casadi_int* agdi_thrust_vector_ring_wing_chunk_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_chunk_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 31;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 714;
  return 0;
}

CASADI_SYMBOL_EXPORT int agdi_thrust_vector_ring_wing_chunk_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 31*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 714*sizeof(casadi_real);
  return 0;
}


