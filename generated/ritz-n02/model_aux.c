/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) model_aux_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f14 CASADI_PREFIX(f14)
#define casadi_f15 CASADI_PREFIX(f15)
#define casadi_f16 CASADI_PREFIX(f16)
#define casadi_f17 CASADI_PREFIX(f17)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s11 CASADI_PREFIX(s11)
#define casadi_s12 CASADI_PREFIX(s12)
#define casadi_s13 CASADI_PREFIX(s13)
#define casadi_s14 CASADI_PREFIX(s14)
#define casadi_s15 CASADI_PREFIX(s15)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
#define casadi_sq CASADI_PREFIX(sq)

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

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void model_aux_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int model_aux_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int model_aux_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {1, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {24, 1, 1};
static const casadi_int casadi_s3[3] = {16, 1, 1};
static const casadi_int casadi_s4[3] = {3, 1, 1};
static const casadi_int casadi_s5[3] = {4, 4, 1};
static const casadi_int casadi_s6[3] = {4, 16, 1};
static const casadi_int casadi_s7[3] = {10, 10, 1};
static const casadi_int casadi_s8[3] = {11, 1, 1};
static const casadi_int casadi_s9[282] = 
  {100, 11, 0, 0, 0, 0, 43, 94,
  141, 188, 208, 228, 248, 268, 0, 1,
  2, 3, 4, 5, 6, 7, 8, 9,
  10, 11, 12, 13, 14, 15, 18, 19,
  20, 21, 22, 23, 24, 25, 26, 27,
  30, 31, 32, 40, 41, 42, 50, 51,
  52, 60, 62, 70, 72, 80, 81, 90,
  91, 0, 1, 2, 3, 4, 5, 6,
  7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 18, 19, 20, 21, 22,
  23, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 40, 41, 42, 50, 51, 52,
  60, 61, 62, 70, 71, 72, 80, 81,
  82, 90, 91, 92, 0, 1, 2, 3,
  4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 18, 19, 20, 21,
  22, 23, 24, 25, 26, 27, 28, 29,
  30, 31, 32, 40, 41, 42, 50, 51,
  52, 60, 62, 70, 72, 80, 81, 82,
  90, 91, 92, 0, 1, 2, 3, 4,
  5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 18, 19, 20,
  21, 22, 23, 24, 25, 26, 27, 30,
  31, 32, 40, 41, 42, 50, 51, 52,
  60, 61, 62, 70, 71, 72, 80, 81,
  90, 91, 3, 5, 13, 15, 23, 25,
  30, 31, 32, 33, 34, 38, 43, 45,
  50, 51, 52, 54, 55, 83, 3, 5,
  13, 15, 23, 25, 30, 31, 32, 33,
  34, 39, 43, 45, 50, 51, 52, 54,
  55, 93, 3, 4, 13, 14, 23, 24,
  30, 31, 32, 33, 35, 36, 40, 41,
  42, 44, 45, 53, 54, 63, 3, 4,
  13, 14, 23, 24, 30, 31, 32, 33,
  35, 37, 40, 41, 42, 44, 45, 53,
  54, 73};
static const casadi_int casadi_s10[351] = 
  {100, 16, 0, 80, 160, 240, 240, 240,
  320, 320, 320, 320, 320, 320, 320, 320,
  329, 330, 332, 0, 1, 2, 3, 4,
  5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 18, 19, 20,
  21, 22, 23, 24, 25, 26, 27, 28,
  29, 30, 31, 32, 33, 34, 35, 36,
  37, 38, 39, 40, 41, 42, 43, 44,
  45, 48, 49, 50, 51, 52, 53, 54,
  55, 56, 57, 60, 61, 62, 63, 65,
  66, 70, 71, 72, 73, 75, 77, 80,
  81, 82, 83, 84, 88, 90, 91, 92,
  93, 94, 99, 0, 1, 2, 3, 4,
  5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 18, 19, 20,
  21, 22, 23, 24, 25, 26, 27, 28,
  29, 30, 31, 32, 33, 34, 35, 36,
  37, 38, 39, 40, 41, 42, 43, 44,
  45, 48, 49, 50, 51, 52, 53, 54,
  55, 56, 57, 60, 61, 62, 63, 65,
  66, 70, 71, 72, 73, 75, 77, 80,
  81, 82, 83, 84, 88, 90, 91, 92,
  93, 94, 99, 0, 1, 2, 3, 4,
  5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 18, 19, 20,
  21, 22, 23, 24, 25, 26, 27, 28,
  29, 30, 31, 32, 33, 34, 35, 36,
  37, 38, 39, 40, 41, 42, 43, 44,
  45, 48, 49, 50, 51, 52, 53, 54,
  55, 56, 57, 60, 61, 62, 63, 65,
  66, 70, 71, 72, 73, 75, 77, 80,
  81, 82, 83, 84, 88, 90, 91, 92,
  93, 94, 99, 0, 1, 2, 3, 4,
  5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 18, 19, 20,
  21, 22, 23, 24, 25, 26, 27, 28,
  29, 30, 31, 32, 33, 34, 35, 36,
  37, 38, 39, 40, 41, 42, 43, 44,
  45, 48, 49, 50, 51, 52, 53, 54,
  55, 56, 57, 60, 61, 62, 63, 65,
  66, 70, 71, 72, 73, 75, 77, 80,
  81, 82, 83, 84, 88, 90, 91, 92,
  93, 94, 99, 0, 1, 2, 10, 11,
  12, 20, 21, 22, 33, 44, 55};
static const casadi_int casadi_s11[3] = {10, 1, 1};
static const casadi_int casadi_s12[3] = {10, 11, 1};
static const casadi_int casadi_s13[3] = {10, 16, 1};
static const casadi_int casadi_s14[3] = {4, 24, 1};
static const casadi_int casadi_s15[3] = {4, 3, 1};

/* residual:(t,q[4],qd[4],qdd[4],b[24],p[16],u[3])->(r[4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52;
  a00=-2.;
  a01=arg[4]? arg[4][4] : 0;
  a02=(a00*a01);
  a03=arg[6]? arg[6][0] : 0;
  a02=(a02*a03);
  a04=arg[4]? arg[4][7] : 0;
  a05=(a00*a04);
  a06=arg[6]? arg[6][1] : 0;
  a05=(a05*a06);
  a02=(a02+a05);
  a05=arg[4]? arg[4][10] : 0;
  a07=(a00*a05);
  a08=arg[6]? arg[6][2] : 0;
  a07=(a07*a08);
  a02=(a02+a07);
  a07=7.8539816339744828e-01;
  a09=arg[5]? arg[5][0] : 0;
  a07=(a07*a09);
  a10=arg[5]? arg[5][5] : 0;
  a11=(a07*a10);
  a12=arg[3]? arg[3][0] : 0;
  a13=arg[5]? arg[5][6] : 0;
  a14=arg[2]? arg[2][0] : 0;
  a15=(a13*a14);
  a12=(a12+a15);
  a12=(a11*a12);
  a15=arg[5]? arg[5][1] : 0;
  a15=casadi_sq(a15);
  a16=arg[5]? arg[5][2] : 0;
  a16=casadi_sq(a16);
  a17=(a15-a16);
  a12=(a12*a17);
  a02=(a02+a12);
  a12=(a11*a17);
  a18=arg[2]? arg[2][2] : 0;
  a19=(a00*a18);
  a20=arg[4]? arg[4][15] : 0;
  a19=(a19*a20);
  a21=arg[1]? arg[1][0] : 0;
  a22=casadi_sq(a20);
  a23=(a21*a22);
  a24=arg[4]? arg[4][17] : 0;
  a25=casadi_sq(a24);
  a26=(a21*a25);
  a23=(a23+a26);
  a19=(a19-a23);
  a23=arg[1]? arg[1][2] : 0;
  a26=arg[4]? arg[4][16] : 0;
  a27=(a23*a26);
  a27=(a27*a24);
  a19=(a19+a27);
  a19=(a12*a19);
  a02=(a02+a19);
  a19=6.1496028714886497e-01;
  a19=(a19*a09);
  a19=(a19*a10);
  a19=(a19*a17);
  a27=arg[4]? arg[4][18] : 0;
  a28=(a01*a27);
  a29=arg[4]? arg[4][19] : 0;
  a30=(a04*a29);
  a28=(a28+a30);
  a30=arg[4]? arg[4][20] : 0;
  a31=(a05*a30);
  a28=(a28+a31);
  a31=(a19*a28);
  a02=(a02+a31);
  a31=4.4675469440295157e-01;
  a32=arg[4]? arg[4][23] : 0;
  a33=(a31*a32);
  a33=(a33*a10);
  a34=casadi_sq(a09);
  a33=(a33*a34);
  a33=(a33*a17);
  a02=(a02+a33);
  a33=6.0683609279595496e-01;
  a35=arg[5]? arg[5][3] : 0;
  a33=(a33*a35);
  a36=(a09*a34);
  a33=(a33/a36);
  a37=arg[5]? arg[5][7] : 0;
  a38=(a37*a14);
  a38=(a21+a38);
  a38=(a33*a38);
  a15=casadi_sq(a15);
  a16=casadi_sq(a16);
  a15=(a15-a16);
  a38=(a38*a15);
  a02=(a02+a38);
  a38=-6.1496028714886497e-01;
  a38=(a38*a09);
  a38=(a38*a10);
  a38=(a38*a17);
  a16=arg[5]? arg[5][10] : 0;
  a39=(a01*a16);
  a40=arg[5]? arg[5][11] : 0;
  a41=(a04*a40);
  a39=(a39+a41);
  a41=arg[5]? arg[5][12] : 0;
  a42=(a05*a41);
  a39=(a39+a42);
  a42=(a38*a39);
  a02=(a02+a42);
  a31=(a31*a10);
  a31=(a31*a20);
  a42=(a31*a26);
  a42=(a42*a34);
  a42=(a42*a17);
  a02=(a02+a42);
  a42=-7.8539816339744828e-01;
  a42=(a42*a09);
  a43=arg[4]? arg[4][21] : 0;
  a42=(a42*a43);
  a42=(a42*a23);
  a42=(a42*a10);
  a42=(a42*a17);
  a02=(a02+a42);
  if (res[0]!=0) res[0][0]=a02;
  a02=2.0000000000000009e+00;
  a01=(a02*a01);
  a01=(a01*a03);
  a04=(a02*a04);
  a04=(a04*a06);
  a01=(a01+a04);
  a05=(a02*a05);
  a05=(a05*a08);
  a01=(a01+a05);
  a05=2.3832849272206293e+01;
  a05=(a05*a35);
  a05=(a05/a36);
  a36=arg[1]? arg[1][1] : 0;
  a35=arg[2]? arg[2][1] : 0;
  a04=(a37*a35);
  a04=(a36+a04);
  a04=(a05*a04);
  a04=(a04*a15);
  a01=(a01+a04);
  a04=7.1288067718055778e-02;
  a32=(a04*a32);
  a32=(a32*a10);
  a32=(a32*a34);
  a32=(a32*a17);
  a01=(a01+a32);
  a32=3.4081245505218649e-01;
  a32=(a32*a09);
  a32=(a32*a10);
  a32=(a32*a17);
  a28=(a32*a28);
  a01=(a01+a28);
  a28=7.8539816339744861e-01;
  a28=(a28*a09);
  a42=(a28*a10);
  a44=arg[3]? arg[3][1] : 0;
  a45=(a13*a35);
  a44=(a44+a45);
  a44=(a42*a44);
  a44=(a44*a17);
  a01=(a01+a44);
  a44=(a42*a17);
  a45=arg[2]? arg[2][3] : 0;
  a46=(a00*a45);
  a46=(a46*a20);
  a47=(a36*a22);
  a25=(a36*a25);
  a47=(a47+a25);
  a46=(a46-a47);
  a47=arg[1]? arg[1][3] : 0;
  a25=(a47*a26);
  a25=(a25*a24);
  a46=(a46+a25);
  a46=(a44*a46);
  a01=(a01+a46);
  a46=-3.4081245505218649e-01;
  a46=(a46*a09);
  a46=(a46*a10);
  a46=(a46*a17);
  a39=(a46*a39);
  a01=(a01+a39);
  a04=(a04*a10);
  a04=(a04*a20);
  a39=(a04*a26);
  a39=(a39*a34);
  a39=(a39*a17);
  a01=(a01+a39);
  a39=-7.8539816339744861e-01;
  a39=(a39*a09);
  a39=(a39*a43);
  a39=(a39*a47);
  a39=(a39*a10);
  a39=(a39*a17);
  a01=(a01+a39);
  if (res[0]!=0) res[0][1]=a01;
  a01=arg[4]? arg[4][5] : 0;
  a39=(a00*a01);
  a39=(a39*a03);
  a09=arg[4]? arg[4][8] : 0;
  a25=(a00*a09);
  a25=(a25*a06);
  a39=(a39+a25);
  a25=arg[4]? arg[4][11] : 0;
  a48=(a00*a25);
  a48=(a48*a08);
  a39=(a39+a48);
  a48=arg[5]? arg[5][8] : 0;
  a00=(a00*a48);
  a49=0.;
  a50=arg[0]? arg[0][0] : 0;
  a51=arg[5]? arg[5][9] : 0;
  a50=(a50-a51);
  a51=(a49<a50);
  a52=1.;
  a52=(a51?a52:0);
  a51=(!a51);
  a50=(a50<a49);
  a50=(!a50);
  a49=5.0000000000000000e-01;
  a50=(a50?a49:0);
  a51=(a51?a50:0);
  a52=(a52+a51);
  a00=(a00*a52);
  a39=(a39+a00);
  a00=arg[3]? arg[3][2] : 0;
  a51=(a13*a18);
  a00=(a00+a51);
  a11=(a11*a00);
  a11=(a11*a17);
  a39=(a39+a11);
  a14=(2.*a14);
  a14=(a14*a20);
  a11=(a23*a22);
  a00=casadi_sq(a26);
  a51=(a23*a00);
  a11=(a11+a51);
  a14=(a14-a11);
  a11=(a21*a26);
  a11=(a11*a24);
  a14=(a14+a11);
  a12=(a12*a14);
  a39=(a39+a12);
  a27=(a01*a27);
  a29=(a09*a29);
  a27=(a27+a29);
  a30=(a25*a30);
  a27=(a27+a30);
  a19=(a19*a27);
  a39=(a39+a19);
  a18=(a37*a18);
  a23=(a23+a18);
  a33=(a33*a23);
  a33=(a33*a15);
  a39=(a39+a33);
  a16=(a01*a16);
  a40=(a09*a40);
  a16=(a16+a40);
  a41=(a25*a41);
  a16=(a16+a41);
  a38=(a38*a16);
  a39=(a39+a38);
  a38=-4.4675469440295157e-01;
  a41=arg[4]? arg[4][22] : 0;
  a38=(a38*a41);
  a38=(a38*a10);
  a38=(a38*a34);
  a38=(a38*a17);
  a39=(a39+a38);
  a07=(a07*a43);
  a07=(a07*a21);
  a07=(a07*a10);
  a07=(a07*a17);
  a39=(a39+a07);
  a31=(a31*a24);
  a31=(a31*a34);
  a31=(a31*a17);
  a39=(a39+a31);
  if (res[0]!=0) res[0][2]=a39;
  a01=(a02*a01);
  a01=(a01*a03);
  a09=(a02*a09);
  a09=(a09*a06);
  a01=(a01+a09);
  a25=(a02*a25);
  a25=(a25*a08);
  a01=(a01+a25);
  a02=(a02*a48);
  a02=(a02*a52);
  a01=(a01+a02);
  a37=(a37*a45);
  a37=(a47+a37);
  a05=(a05*a37);
  a05=(a05*a15);
  a01=(a01+a05);
  a32=(a32*a27);
  a01=(a01+a32);
  a32=arg[3]? arg[3][3] : 0;
  a13=(a13*a45);
  a32=(a32+a13);
  a42=(a42*a32);
  a42=(a42*a17);
  a01=(a01+a42);
  a35=(2.*a35);
  a35=(a35*a20);
  a22=(a47*a22);
  a47=(a47*a00);
  a22=(a22+a47);
  a35=(a35-a22);
  a26=(a36*a26);
  a26=(a26*a24);
  a35=(a35+a26);
  a44=(a44*a35);
  a01=(a01+a44);
  a44=-7.1288067718055778e-02;
  a44=(a44*a41);
  a44=(a44*a10);
  a44=(a44*a34);
  a44=(a44*a17);
  a01=(a01+a44);
  a46=(a46*a16);
  a01=(a01+a46);
  a04=(a04*a24);
  a04=(a04*a34);
  a04=(a04*a17);
  a01=(a01+a04);
  a28=(a28*a43);
  a28=(a28*a36);
  a28=(a28*a10);
  a28=(a28*a17);
  a01=(a01+a28);
  if (res[0]!=0) res[0][3]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int residual_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void residual_release(int mem) {
}

CASADI_SYMBOL_EXPORT void residual_incref(void) {
}

CASADI_SYMBOL_EXPORT void residual_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int residual_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int residual_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real residual_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "qd";
    case 3: return "qdd";
    case 4: return "b";
    case 5: return "p";
    case 6: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_name_out(casadi_int i) {
  switch (i) {
    case 0: return "r";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int residual_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* residual_jac_q:(t,q[4],qd[4],qdd[4],b[24],p[16],u[3])->(dr_dq[4x4]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[5]? arg[5][1] : 0;
  a00=casadi_sq(a00);
  a01=casadi_sq(a00);
  a02=arg[5]? arg[5][2] : 0;
  a02=casadi_sq(a02);
  a03=casadi_sq(a02);
  a01=(a01-a03);
  a03=6.0683609279595496e-01;
  a04=arg[5]? arg[5][3] : 0;
  a03=(a03*a04);
  a05=arg[5]? arg[5][0] : 0;
  a06=casadi_sq(a05);
  a06=(a05*a06);
  a03=(a03/a06);
  a03=(a01*a03);
  a07=7.8539816339744828e-01;
  a07=(a07*a05);
  a08=arg[5]? arg[5][5] : 0;
  a09=(a07*a08);
  a00=(a00-a02);
  a09=(a09*a00);
  a02=arg[4]? arg[4][15] : 0;
  a02=casadi_sq(a02);
  a10=arg[4]? arg[4][17] : 0;
  a11=casadi_sq(a10);
  a11=(a02+a11);
  a12=(a09*a11);
  a12=(a03-a12);
  if (res[0]!=0) res[0][0]=a12;
  a12=0.;
  if (res[0]!=0) res[0][1]=a12;
  a13=arg[4]? arg[4][16] : 0;
  a10=(a10*a13);
  a14=(a09*a10);
  a15=arg[4]? arg[4][21] : 0;
  a07=(a07*a15);
  a07=(a08*a07);
  a07=(a00*a07);
  a07=(a14+a07);
  if (res[0]!=0) res[0][2]=a07;
  if (res[0]!=0) res[0][3]=a12;
  if (res[0]!=0) res[0][4]=a12;
  a07=2.3832849272206293e+01;
  a07=(a07*a04);
  a07=(a07/a06);
  a01=(a01*a07);
  a07=7.8539816339744861e-01;
  a07=(a07*a05);
  a06=(a07*a08);
  a06=(a06*a00);
  a11=(a06*a11);
  a11=(a01-a11);
  if (res[0]!=0) res[0][5]=a11;
  if (res[0]!=0) res[0][6]=a12;
  a10=(a06*a10);
  a07=(a07*a15);
  a07=(a08*a07);
  a07=(a00*a07);
  a07=(a10+a07);
  if (res[0]!=0) res[0][7]=a07;
  a07=-7.8539816339744828e-01;
  a07=(a07*a05);
  a07=(a07*a15);
  a07=(a08*a07);
  a07=(a00*a07);
  a14=(a14+a07);
  if (res[0]!=0) res[0][8]=a14;
  if (res[0]!=0) res[0][9]=a12;
  a13=casadi_sq(a13);
  a02=(a02+a13);
  a09=(a09*a02);
  a03=(a03-a09);
  if (res[0]!=0) res[0][10]=a03;
  if (res[0]!=0) res[0][11]=a12;
  if (res[0]!=0) res[0][12]=a12;
  a03=-7.8539816339744861e-01;
  a03=(a03*a05);
  a03=(a03*a15);
  a08=(a08*a03);
  a00=(a00*a08);
  a10=(a10+a00);
  if (res[0]!=0) res[0][13]=a10;
  if (res[0]!=0) res[0][14]=a12;
  a06=(a06*a02);
  a01=(a01-a06);
  if (res[0]!=0) res[0][15]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_jac_q(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int residual_jac_q_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void residual_jac_q_release(int mem) {
}

CASADI_SYMBOL_EXPORT void residual_jac_q_incref(void) {
}

CASADI_SYMBOL_EXPORT void residual_jac_q_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int residual_jac_q_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int residual_jac_q_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real residual_jac_q_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_jac_q_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "qd";
    case 3: return "qdd";
    case 4: return "b";
    case 5: return "p";
    case 6: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_jac_q_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dr_dq";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_jac_q_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_jac_q_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int residual_jac_q_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_jac_q_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* residual_jac_qd:(t,q[4],qd[4],qdd[4],b[24],p[16],u[3])->(dr_dqd[4x4]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[5]? arg[5][1] : 0;
  a00=casadi_sq(a00);
  a01=arg[5]? arg[5][2] : 0;
  a01=casadi_sq(a01);
  a02=(a00-a01);
  a03=7.8539816339744828e-01;
  a04=arg[5]? arg[5][0] : 0;
  a03=(a03*a04);
  a05=arg[5]? arg[5][5] : 0;
  a03=(a03*a05);
  a06=arg[5]? arg[5][6] : 0;
  a07=(a03*a06);
  a07=(a02*a07);
  a00=casadi_sq(a00);
  a01=casadi_sq(a01);
  a00=(a00-a01);
  a01=6.0683609279595496e-01;
  a08=arg[5]? arg[5][3] : 0;
  a01=(a01*a08);
  a09=casadi_sq(a04);
  a09=(a04*a09);
  a01=(a01/a09);
  a10=arg[5]? arg[5][7] : 0;
  a01=(a01*a10);
  a01=(a00*a01);
  a07=(a07+a01);
  if (res[0]!=0) res[0][0]=a07;
  a01=0.;
  if (res[0]!=0) res[0][1]=a01;
  a03=(a03*a02);
  a11=arg[4]? arg[4][15] : 0;
  a12=(2.*a11);
  a13=(a03*a12);
  if (res[0]!=0) res[0][2]=a13;
  if (res[0]!=0) res[0][3]=a01;
  if (res[0]!=0) res[0][4]=a01;
  a13=2.3832849272206293e+01;
  a13=(a13*a08);
  a13=(a13/a09);
  a13=(a13*a10);
  a00=(a00*a13);
  a13=7.8539816339744861e-01;
  a13=(a13*a04);
  a13=(a13*a05);
  a06=(a13*a06);
  a06=(a02*a06);
  a00=(a00+a06);
  if (res[0]!=0) res[0][5]=a00;
  if (res[0]!=0) res[0][6]=a01;
  a13=(a13*a02);
  a12=(a13*a12);
  if (res[0]!=0) res[0][7]=a12;
  a12=-2.;
  a12=(a12*a11);
  a03=(a03*a12);
  if (res[0]!=0) res[0][8]=a03;
  if (res[0]!=0) res[0][9]=a01;
  if (res[0]!=0) res[0][10]=a07;
  if (res[0]!=0) res[0][11]=a01;
  if (res[0]!=0) res[0][12]=a01;
  a13=(a13*a12);
  if (res[0]!=0) res[0][13]=a13;
  if (res[0]!=0) res[0][14]=a01;
  if (res[0]!=0) res[0][15]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_jac_qd(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int residual_jac_qd_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void residual_jac_qd_release(int mem) {
}

CASADI_SYMBOL_EXPORT void residual_jac_qd_incref(void) {
}

CASADI_SYMBOL_EXPORT void residual_jac_qd_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int residual_jac_qd_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int residual_jac_qd_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real residual_jac_qd_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_jac_qd_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "qd";
    case 3: return "qdd";
    case 4: return "b";
    case 5: return "p";
    case 6: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_jac_qd_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dr_dqd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_jac_qd_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_jac_qd_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int residual_jac_qd_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_jac_qd_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* residual_jac_qdd:(t,q[4],qd[4],qdd[4],b[24],p[16],u[3])->(dr_dqdd[4x4]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=arg[5]? arg[5][1] : 0;
  a0=casadi_sq(a0);
  a1=arg[5]? arg[5][2] : 0;
  a1=casadi_sq(a1);
  a0=(a0-a1);
  a1=7.8539816339744828e-01;
  a2=arg[5]? arg[5][0] : 0;
  a1=(a1*a2);
  a3=arg[5]? arg[5][5] : 0;
  a1=(a1*a3);
  a1=(a0*a1);
  if (res[0]!=0) res[0][0]=a1;
  a4=0.;
  if (res[0]!=0) res[0][1]=a4;
  if (res[0]!=0) res[0][2]=a4;
  if (res[0]!=0) res[0][3]=a4;
  if (res[0]!=0) res[0][4]=a4;
  a5=7.8539816339744861e-01;
  a5=(a5*a2);
  a5=(a5*a3);
  a0=(a0*a5);
  if (res[0]!=0) res[0][5]=a0;
  if (res[0]!=0) res[0][6]=a4;
  if (res[0]!=0) res[0][7]=a4;
  if (res[0]!=0) res[0][8]=a4;
  if (res[0]!=0) res[0][9]=a4;
  if (res[0]!=0) res[0][10]=a1;
  if (res[0]!=0) res[0][11]=a4;
  if (res[0]!=0) res[0][12]=a4;
  if (res[0]!=0) res[0][13]=a4;
  if (res[0]!=0) res[0][14]=a4;
  if (res[0]!=0) res[0][15]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_jac_qdd(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int residual_jac_qdd_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void residual_jac_qdd_release(int mem) {
}

CASADI_SYMBOL_EXPORT void residual_jac_qdd_incref(void) {
}

CASADI_SYMBOL_EXPORT void residual_jac_qdd_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int residual_jac_qdd_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int residual_jac_qdd_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real residual_jac_qdd_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_jac_qdd_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "qd";
    case 3: return "qdd";
    case 4: return "b";
    case 5: return "p";
    case 6: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_jac_qdd_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dr_dqdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_jac_qdd_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_jac_qdd_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int residual_jac_qdd_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_jac_qdd_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* residual_jac_p:(t,q[4],qd[4],qdd[4],b[24],p[16],u[3])->(dr_dp[4x16]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91;
  a00=-7.8539816339744828e-01;
  a01=arg[4]? arg[4][21] : 0;
  a02=arg[1]? arg[1][2] : 0;
  a03=arg[5]? arg[5][5] : 0;
  a04=arg[5]? arg[5][1] : 0;
  a05=casadi_sq(a04);
  a06=arg[5]? arg[5][2] : 0;
  a07=casadi_sq(a06);
  a08=(a05-a07);
  a09=(a03*a08);
  a10=(a02*a09);
  a10=(a01*a10);
  a10=(a00*a10);
  a11=-6.1496028714886497e-01;
  a12=arg[4]? arg[4][4] : 0;
  a13=arg[5]? arg[5][10] : 0;
  a14=(a12*a13);
  a15=arg[4]? arg[4][7] : 0;
  a16=arg[5]? arg[5][11] : 0;
  a17=(a15*a16);
  a14=(a14+a17);
  a17=arg[4]? arg[4][10] : 0;
  a18=arg[5]? arg[5][12] : 0;
  a19=(a17*a18);
  a14=(a14+a19);
  a19=(a08*a14);
  a20=(a03*a19);
  a21=(a11*a20);
  a10=(a10+a21);
  a21=arg[5]? arg[5][0] : 0;
  a22=casadi_sq(a21);
  a23=6.0683609279595496e-01;
  a24=arg[5]? arg[5][3] : 0;
  a25=(a23*a24);
  a26=(a21*a22);
  a25=(a25/a26);
  a27=(a25/a26);
  a28=arg[1]? arg[1][0] : 0;
  a29=arg[5]? arg[5][7] : 0;
  a30=arg[2]? arg[2][0] : 0;
  a31=(a29*a30);
  a31=(a28+a31);
  a32=casadi_sq(a05);
  a33=casadi_sq(a07);
  a32=(a32-a33);
  a33=(a31*a32);
  a34=(a27*a33);
  a35=(a22*a34);
  a10=(a10-a35);
  a35=(2.*a21);
  a34=(a21*a34);
  a34=(a35*a34);
  a10=(a10-a34);
  a34=4.4675469440295157e-01;
  a36=(a34*a03);
  a37=arg[4]? arg[4][15] : 0;
  a36=(a36*a37);
  a38=arg[4]? arg[4][16] : 0;
  a39=(a36*a38);
  a40=(a39*a08);
  a41=arg[4]? arg[4][23] : 0;
  a42=(a34*a41);
  a43=(a42*a03);
  a44=(a43*a08);
  a40=(a40+a44);
  a40=(a35*a40);
  a10=(a10+a40);
  a40=6.1496028714886497e-01;
  a44=arg[4]? arg[4][18] : 0;
  a45=(a12*a44);
  a46=arg[4]? arg[4][19] : 0;
  a47=(a15*a46);
  a45=(a45+a47);
  a47=arg[4]? arg[4][20] : 0;
  a48=(a17*a47);
  a45=(a45+a48);
  a48=(a08*a45);
  a49=(a03*a48);
  a50=(a40*a49);
  a10=(a10+a50);
  a50=7.8539816339744828e-01;
  a51=-2.;
  a52=arg[2]? arg[2][2] : 0;
  a53=(a51*a52);
  a53=(a53*a37);
  a54=casadi_sq(a37);
  a55=(a28*a54);
  a56=arg[4]? arg[4][17] : 0;
  a57=casadi_sq(a56);
  a58=(a28*a57);
  a55=(a55+a58);
  a53=(a53-a55);
  a55=(a02*a38);
  a55=(a55*a56);
  a53=(a53+a55);
  a55=(a08*a53);
  a58=(a03*a55);
  a58=(a50*a58);
  a10=(a10+a58);
  a58=arg[3]? arg[3][0] : 0;
  a59=arg[5]? arg[5][6] : 0;
  a60=(a59*a30);
  a58=(a58+a60);
  a60=(a58*a08);
  a61=(a03*a60);
  a61=(a50*a61);
  a10=(a10+a61);
  if (res[0]!=0) res[0][0]=a10;
  a10=-7.8539816339744861e-01;
  a61=arg[1]? arg[1][3] : 0;
  a62=(a61*a09);
  a62=(a01*a62);
  a62=(a10*a62);
  a63=-3.4081245505218649e-01;
  a20=(a63*a20);
  a62=(a62+a20);
  a20=7.8539816339744861e-01;
  a64=arg[2]? arg[2][3] : 0;
  a65=(a51*a64);
  a65=(a65*a37);
  a66=arg[1]? arg[1][1] : 0;
  a67=(a66*a54);
  a57=(a66*a57);
  a67=(a67+a57);
  a65=(a65-a67);
  a67=(a61*a38);
  a67=(a67*a56);
  a65=(a65+a67);
  a67=(a08*a65);
  a57=(a03*a67);
  a57=(a20*a57);
  a62=(a62+a57);
  a57=arg[3]? arg[3][1] : 0;
  a68=arg[2]? arg[2][1] : 0;
  a69=(a59*a68);
  a57=(a57+a69);
  a69=(a57*a08);
  a70=(a03*a69);
  a70=(a20*a70);
  a62=(a62+a70);
  a70=3.4081245505218649e-01;
  a49=(a70*a49);
  a62=(a62+a49);
  a49=2.3832849272206293e+01;
  a24=(a49*a24);
  a24=(a24/a26);
  a71=(a24/a26);
  a72=(a29*a68);
  a72=(a66+a72);
  a73=(a72*a32);
  a74=(a71*a73);
  a75=(a22*a74);
  a62=(a62-a75);
  a74=(a21*a74);
  a74=(a35*a74);
  a62=(a62-a74);
  a74=7.1288067718055778e-02;
  a75=(a74*a03);
  a75=(a75*a37);
  a76=(a75*a38);
  a77=(a76*a08);
  a41=(a74*a41);
  a78=(a41*a03);
  a79=(a78*a08);
  a77=(a77+a79);
  a77=(a35*a77);
  a62=(a62+a77);
  if (res[0]!=0) res[0][1]=a62;
  a62=(a28*a09);
  a62=(a01*a62);
  a62=(a50*a62);
  a77=arg[4]? arg[4][5] : 0;
  a13=(a77*a13);
  a79=arg[4]? arg[4][8] : 0;
  a16=(a79*a16);
  a13=(a13+a16);
  a16=arg[4]? arg[4][11] : 0;
  a18=(a16*a18);
  a13=(a13+a18);
  a18=(a08*a13);
  a80=(a03*a18);
  a81=(a11*a80);
  a62=(a62+a81);
  a44=(a77*a44);
  a46=(a79*a46);
  a44=(a44+a46);
  a47=(a16*a47);
  a44=(a44+a47);
  a47=(a08*a44);
  a46=(a03*a47);
  a81=(a40*a46);
  a62=(a62+a81);
  a81=(2.*a30);
  a81=(a81*a37);
  a82=(a02*a54);
  a83=casadi_sq(a38);
  a84=(a02*a83);
  a82=(a82+a84);
  a81=(a81-a82);
  a82=(a28*a38);
  a82=(a82*a56);
  a81=(a81+a82);
  a82=(a08*a81);
  a84=(a03*a82);
  a84=(a50*a84);
  a62=(a62+a84);
  a84=arg[3]? arg[3][2] : 0;
  a85=(a59*a52);
  a84=(a84+a85);
  a85=(a84*a08);
  a86=(a03*a85);
  a86=(a50*a86);
  a62=(a62+a86);
  a86=(a29*a52);
  a86=(a02+a86);
  a87=(a86*a32);
  a27=(a27*a87);
  a88=(a22*a27);
  a62=(a62-a88);
  a27=(a21*a27);
  a27=(a35*a27);
  a62=(a62-a27);
  a36=(a36*a56);
  a27=(a36*a08);
  a88=-4.4675469440295157e-01;
  a89=arg[4]? arg[4][22] : 0;
  a88=(a88*a89);
  a90=(a88*a03);
  a91=(a90*a08);
  a27=(a27+a91);
  a27=(a35*a27);
  a62=(a62+a27);
  if (res[0]!=0) res[0][2]=a62;
  a09=(a66*a09);
  a09=(a01*a09);
  a09=(a20*a09);
  a80=(a63*a80);
  a09=(a09+a80);
  a80=(2.*a68);
  a80=(a80*a37);
  a54=(a61*a54);
  a83=(a61*a83);
  a54=(a54+a83);
  a80=(a80-a54);
  a54=(a66*a38);
  a54=(a54*a56);
  a80=(a80+a54);
  a54=(a08*a80);
  a83=(a03*a54);
  a83=(a20*a83);
  a09=(a09+a83);
  a83=arg[3]? arg[3][3] : 0;
  a59=(a59*a64);
  a83=(a83+a59);
  a59=(a83*a08);
  a62=(a03*a59);
  a62=(a20*a62);
  a09=(a09+a62);
  a46=(a70*a46);
  a09=(a09+a46);
  a29=(a29*a64);
  a29=(a61+a29);
  a46=(a29*a32);
  a71=(a71*a46);
  a62=(a22*a71);
  a09=(a09-a62);
  a71=(a21*a71);
  a71=(a35*a71);
  a09=(a09-a71);
  a75=(a75*a56);
  a71=(a75*a08);
  a62=-7.1288067718055778e-02;
  a62=(a62*a89);
  a89=(a62*a03);
  a27=(a89*a08);
  a71=(a71+a27);
  a35=(a35*a71);
  a09=(a09+a35);
  if (res[0]!=0) res[0][3]=a09;
  a04=(2.*a04);
  a05=(2.*a05);
  a31=(a25*a31);
  a09=(a05*a31);
  a09=(a04*a09);
  a00=(a00*a21);
  a00=(a00*a01);
  a00=(a00*a02);
  a02=(a00*a03);
  a39=(a39*a22);
  a02=(a02+a39);
  a11=(a11*a21);
  a39=(a11*a03);
  a35=(a39*a14);
  a02=(a02+a35);
  a43=(a43*a22);
  a02=(a02+a43);
  a40=(a40*a21);
  a43=(a40*a03);
  a35=(a43*a45);
  a02=(a02+a35);
  a50=(a50*a21);
  a35=(a50*a03);
  a53=(a35*a53);
  a02=(a02+a53);
  a58=(a35*a58);
  a02=(a02+a58);
  a58=(a04*a02);
  a09=(a09+a58);
  if (res[0]!=0) res[0][4]=a09;
  a72=(a24*a72);
  a09=(a05*a72);
  a09=(a04*a09);
  a10=(a10*a21);
  a10=(a10*a01);
  a10=(a10*a61);
  a61=(a10*a03);
  a76=(a76*a22);
  a61=(a61+a76);
  a63=(a63*a21);
  a76=(a63*a03);
  a14=(a76*a14);
  a61=(a61+a14);
  a20=(a20*a21);
  a14=(a20*a03);
  a65=(a14*a65);
  a61=(a61+a65);
  a57=(a14*a57);
  a61=(a61+a57);
  a70=(a70*a21);
  a21=(a70*a03);
  a45=(a21*a45);
  a61=(a61+a45);
  a78=(a78*a22);
  a61=(a61+a78);
  a78=(a04*a61);
  a09=(a09+a78);
  if (res[0]!=0) res[0][5]=a09;
  a86=(a25*a86);
  a09=(a05*a86);
  a09=(a04*a09);
  a36=(a36*a22);
  a78=(a50*a01);
  a78=(a78*a28);
  a28=(a78*a03);
  a36=(a36+a28);
  a90=(a90*a22);
  a36=(a36+a90);
  a90=(a39*a13);
  a36=(a36+a90);
  a43=(a43*a44);
  a36=(a36+a43);
  a81=(a35*a81);
  a36=(a36+a81);
  a84=(a35*a84);
  a36=(a36+a84);
  a84=(a04*a36);
  a09=(a09+a84);
  if (res[0]!=0) res[0][6]=a09;
  a29=(a24*a29);
  a05=(a05*a29);
  a05=(a04*a05);
  a01=(a20*a01);
  a01=(a01*a66);
  a03=(a01*a03);
  a75=(a75*a22);
  a03=(a03+a75);
  a13=(a76*a13);
  a03=(a03+a13);
  a89=(a89*a22);
  a03=(a03+a89);
  a80=(a14*a80);
  a03=(a03+a80);
  a83=(a14*a83);
  a03=(a03+a83);
  a21=(a21*a44);
  a03=(a03+a21);
  a04=(a04*a03);
  a05=(a05+a04);
  if (res[0]!=0) res[0][7]=a05;
  a06=(2.*a06);
  a07=(2.*a07);
  a31=(a07*a31);
  a31=(a06*a31);
  a02=(a06*a02);
  a31=(a31+a02);
  a31=(-a31);
  if (res[0]!=0) res[0][8]=a31;
  a72=(a07*a72);
  a72=(a06*a72);
  a61=(a06*a61);
  a72=(a72+a61);
  a72=(-a72);
  if (res[0]!=0) res[0][9]=a72;
  a86=(a07*a86);
  a86=(a06*a86);
  a36=(a06*a36);
  a86=(a86+a36);
  a86=(-a86);
  if (res[0]!=0) res[0][10]=a86;
  a07=(a07*a29);
  a07=(a06*a07);
  a06=(a06*a03);
  a07=(a07+a06);
  a07=(-a07);
  if (res[0]!=0) res[0][11]=a07;
  a33=(a33/a26);
  a33=(a23*a33);
  if (res[0]!=0) res[0][12]=a33;
  a73=(a73/a26);
  a73=(a49*a73);
  if (res[0]!=0) res[0][13]=a73;
  a87=(a87/a26);
  a23=(a23*a87);
  if (res[0]!=0) res[0][14]=a23;
  a46=(a46/a26);
  a49=(a49*a46);
  if (res[0]!=0) res[0][15]=a49;
  a49=0.;
  if (res[0]!=0) res[0][16]=a49;
  if (res[0]!=0) res[0][17]=a49;
  if (res[0]!=0) res[0][18]=a49;
  if (res[0]!=0) res[0][19]=a49;
  a00=(a00*a08);
  a22=(a22*a08);
  a38=(a38*a22);
  a38=(a37*a38);
  a46=(a34*a38);
  a00=(a00+a46);
  a46=(a11*a19);
  a00=(a00+a46);
  a42=(a42*a22);
  a00=(a00+a42);
  a42=(a40*a48);
  a00=(a00+a42);
  a55=(a50*a55);
  a00=(a00+a55);
  a60=(a50*a60);
  a00=(a00+a60);
  if (res[0]!=0) res[0][20]=a00;
  a10=(a10*a08);
  a38=(a74*a38);
  a10=(a10+a38);
  a19=(a63*a19);
  a10=(a10+a19);
  a67=(a20*a67);
  a10=(a10+a67);
  a69=(a20*a69);
  a10=(a10+a69);
  a48=(a70*a48);
  a10=(a10+a48);
  a41=(a41*a22);
  a10=(a10+a41);
  if (res[0]!=0) res[0][21]=a10;
  a56=(a56*a22);
  a37=(a37*a56);
  a34=(a34*a37);
  a78=(a78*a08);
  a34=(a34+a78);
  a88=(a88*a22);
  a34=(a34+a88);
  a11=(a11*a18);
  a34=(a34+a11);
  a40=(a40*a47);
  a34=(a34+a40);
  a82=(a50*a82);
  a34=(a34+a82);
  a50=(a50*a85);
  a34=(a34+a50);
  if (res[0]!=0) res[0][22]=a34;
  a01=(a01*a08);
  a74=(a74*a37);
  a01=(a01+a74);
  a63=(a63*a18);
  a01=(a01+a63);
  a62=(a62*a22);
  a01=(a01+a62);
  a54=(a20*a54);
  a01=(a01+a54);
  a20=(a20*a59);
  a01=(a01+a20);
  a70=(a70*a47);
  a01=(a01+a70);
  if (res[0]!=0) res[0][23]=a01;
  a35=(a35*a08);
  a01=(a30*a35);
  if (res[0]!=0) res[0][24]=a01;
  a14=(a14*a08);
  a01=(a68*a14);
  if (res[0]!=0) res[0][25]=a01;
  a35=(a52*a35);
  if (res[0]!=0) res[0][26]=a35;
  a14=(a64*a14);
  if (res[0]!=0) res[0][27]=a14;
  a25=(a25*a32);
  a30=(a30*a25);
  if (res[0]!=0) res[0][28]=a30;
  a24=(a24*a32);
  a68=(a68*a24);
  if (res[0]!=0) res[0][29]=a68;
  a52=(a52*a25);
  if (res[0]!=0) res[0][30]=a52;
  a64=(a64*a24);
  if (res[0]!=0) res[0][31]=a64;
  if (res[0]!=0) res[0][32]=a49;
  if (res[0]!=0) res[0][33]=a49;
  a64=arg[0]? arg[0][0] : 0;
  a24=arg[5]? arg[5][9] : 0;
  a64=(a64-a24);
  a24=(a49<a64);
  a52=1.;
  a52=(a24?a52:0);
  a24=(!a24);
  a64=(a64<a49);
  a64=(!a64);
  a25=5.0000000000000000e-01;
  a64=(a64?a25:0);
  a24=(a24?a64:0);
  a52=(a52+a24);
  a51=(a51*a52);
  if (res[0]!=0) res[0][34]=a51;
  a51=2.0000000000000009e+00;
  a51=(a51*a52);
  if (res[0]!=0) res[0][35]=a51;
  if (res[0]!=0) res[0][36]=a49;
  if (res[0]!=0) res[0][37]=a49;
  if (res[0]!=0) res[0][38]=a49;
  if (res[0]!=0) res[0][39]=a49;
  a39=(a39*a08);
  a51=(a12*a39);
  if (res[0]!=0) res[0][40]=a51;
  a76=(a76*a08);
  a12=(a12*a76);
  if (res[0]!=0) res[0][41]=a12;
  a12=(a77*a39);
  if (res[0]!=0) res[0][42]=a12;
  a77=(a77*a76);
  if (res[0]!=0) res[0][43]=a77;
  a77=(a15*a39);
  if (res[0]!=0) res[0][44]=a77;
  a15=(a15*a76);
  if (res[0]!=0) res[0][45]=a15;
  a15=(a79*a39);
  if (res[0]!=0) res[0][46]=a15;
  a79=(a79*a76);
  if (res[0]!=0) res[0][47]=a79;
  a79=(a17*a39);
  if (res[0]!=0) res[0][48]=a79;
  a17=(a17*a76);
  if (res[0]!=0) res[0][49]=a17;
  a39=(a16*a39);
  if (res[0]!=0) res[0][50]=a39;
  a16=(a16*a76);
  if (res[0]!=0) res[0][51]=a16;
  if (res[0]!=0) res[0][52]=a49;
  if (res[0]!=0) res[0][53]=a49;
  if (res[0]!=0) res[0][54]=a49;
  if (res[0]!=0) res[0][55]=a49;
  if (res[0]!=0) res[0][56]=a49;
  if (res[0]!=0) res[0][57]=a49;
  if (res[0]!=0) res[0][58]=a49;
  if (res[0]!=0) res[0][59]=a49;
  if (res[0]!=0) res[0][60]=a49;
  if (res[0]!=0) res[0][61]=a49;
  if (res[0]!=0) res[0][62]=a49;
  if (res[0]!=0) res[0][63]=a49;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int residual_jac_p_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void residual_jac_p_release(int mem) {
}

CASADI_SYMBOL_EXPORT void residual_jac_p_incref(void) {
}

CASADI_SYMBOL_EXPORT void residual_jac_p_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int residual_jac_p_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int residual_jac_p_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real residual_jac_p_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_jac_p_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "qd";
    case 3: return "qdd";
    case 4: return "b";
    case 5: return "p";
    case 6: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* residual_jac_p_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dr_dp";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_jac_p_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* residual_jac_p_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int residual_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int residual_jac_p_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* reaction:(t,q[4],qd[4],qdd[4],b[24],p[16],u[3])->(F[3],M[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89;
  a00=arg[4]? arg[4][3] : 0;
  a01=arg[4]? arg[4][22] : 0;
  a02=3.4081245505218649e-01;
  a03=arg[5]? arg[5][0] : 0;
  a02=(a02*a03);
  a04=arg[1]? arg[1][3] : 0;
  a05=(a02*a04);
  a06=arg[5]? arg[5][5] : 0;
  a05=(a05*a06);
  a07=arg[5]? arg[5][1] : 0;
  a07=casadi_sq(a07);
  a08=arg[5]? arg[5][2] : 0;
  a08=casadi_sq(a08);
  a09=(a07-a08);
  a05=(a05*a09);
  a10=6.1496028714886497e-01;
  a10=(a10*a03);
  a11=arg[1]? arg[1][2] : 0;
  a12=(a10*a11);
  a12=(a12*a06);
  a12=(a12*a09);
  a05=(a05+a12);
  a12=(a01*a05);
  a13=arg[4]? arg[4][16] : 0;
  a14=arg[4]? arg[4][15] : 0;
  a15=arg[1]? arg[1][1] : 0;
  a16=(a02*a15);
  a16=(a16*a06);
  a16=(a16*a09);
  a17=arg[1]? arg[1][0] : 0;
  a18=(a10*a17);
  a18=(a18*a06);
  a18=(a18*a09);
  a16=(a16+a18);
  a18=(a14*a16);
  a19=-3.9269908169872414e-01;
  a20=(a19*a06);
  a21=(a20*a13);
  a22=casadi_sq(a03);
  a21=(a21*a22);
  a21=(a21*a09);
  a18=(a18+a21);
  a21=(a13*a18);
  a12=(a12+a21);
  a21=arg[5]? arg[5][13] : 0;
  a23=7.8539816339744828e-01;
  a23=(a23*a03);
  a24=(a23*a06);
  a25=(a24*a09);
  a26=(a21+a25);
  a27=arg[4]? arg[4][18] : 0;
  a28=(a00*a27);
  a29=arg[4]? arg[4][6] : 0;
  a30=arg[4]? arg[4][19] : 0;
  a31=(a29*a30);
  a28=(a28+a31);
  a31=arg[4]? arg[4][9] : 0;
  a32=arg[4]? arg[4][20] : 0;
  a33=(a31*a32);
  a28=(a28+a33);
  a33=(a26*a28);
  a12=(a12+a33);
  a33=arg[6]? arg[6][0] : 0;
  a34=(a00*a33);
  a12=(a12-a34);
  a35=arg[6]? arg[6][1] : 0;
  a36=(a29*a35);
  a12=(a12-a36);
  a37=arg[6]? arg[6][2] : 0;
  a38=(a31*a37);
  a12=(a12-a38);
  a39=arg[4]? arg[4][23] : 0;
  a40=(a39*a16);
  a12=(a12-a40);
  a40=arg[5]? arg[5][10] : 0;
  a41=(a00*a40);
  a42=arg[5]? arg[5][11] : 0;
  a43=(a29*a42);
  a44=(a41+a43);
  a45=arg[5]? arg[5][12] : 0;
  a46=(a31*a45);
  a44=(a44+a46);
  a47=(a21*a44);
  a12=(a12-a47);
  a47=arg[4]? arg[4][17] : 0;
  a48=3.9269908169872414e-01;
  a49=(a48*a06);
  a50=(a49*a47);
  a50=(a50*a22);
  a50=(a50*a09);
  a51=(a14*a05);
  a50=(a50-a51);
  a51=(a47*a50);
  a12=(a12-a51);
  a51=-2.;
  a52=(a51*a47);
  a53=arg[2]? arg[2][1] : 0;
  a54=(a02*a53);
  a54=(a54*a06);
  a54=(a54*a09);
  a55=arg[2]? arg[2][0] : 0;
  a56=(a10*a55);
  a56=(a56*a06);
  a56=(a56*a09);
  a54=(a54+a56);
  a56=(a52*a54);
  a12=(a12+a56);
  a56=(2.*a13);
  a57=arg[2]? arg[2][3] : 0;
  a58=(a02*a57);
  a58=(a58*a06);
  a58=(a58*a09);
  a59=arg[2]? arg[2][2] : 0;
  a60=(a10*a59);
  a60=(a60*a06);
  a60=(a60*a09);
  a58=(a58+a60);
  a60=(a56*a58);
  a12=(a12+a60);
  a60=-7.8539816339744828e-01;
  a60=(a60*a03);
  a60=(a60*a06);
  a60=(a60*a09);
  a44=(a60*a44);
  a12=(a12+a44);
  a44=(a00*a12);
  a61=arg[4]? arg[4][4] : 0;
  a62=(a13*a05);
  a63=(a47*a16);
  a62=(a62-a63);
  a63=(a47*a62);
  a64=(a61*a27);
  a65=arg[4]? arg[4][7] : 0;
  a66=(a65*a30);
  a64=(a64+a66);
  a66=arg[4]? arg[4][10] : 0;
  a67=(a66*a32);
  a64=(a64+a67);
  a67=(a26*a64);
  a63=(a63+a67);
  a67=(a61*a33);
  a63=(a63-a67);
  a68=(a65*a35);
  a63=(a63-a68);
  a69=(a66*a37);
  a63=(a63-a69);
  a70=arg[4]? arg[4][21] : 0;
  a71=(a70*a05);
  a63=(a63-a71);
  a71=(a61*a40);
  a72=(a65*a42);
  a73=(a71+a72);
  a74=(a66*a45);
  a73=(a73+a74);
  a75=(a21*a73);
  a63=(a63-a75);
  a18=(a14*a18);
  a63=(a63-a18);
  a18=(a51*a14);
  a58=(a18*a58);
  a63=(a63+a58);
  a58=(a60*a73);
  a63=(a63+a58);
  a48=(a48*a39);
  a48=(a48*a06);
  a48=(a48*a22);
  a48=(a48*a09);
  a63=(a63+a48);
  a48=arg[3]? arg[3][1] : 0;
  a58=(a02*a48);
  a58=(a58*a06);
  a58=(a58*a09);
  a63=(a63+a58);
  a58=arg[3]? arg[3][0] : 0;
  a75=(a10*a58);
  a75=(a75*a06);
  a75=(a75*a09);
  a63=(a63+a75);
  a75=(a61*a63);
  a44=(a44+a75);
  a75=arg[4]? arg[4][5] : 0;
  a76=(a70*a16);
  a50=(a14*a50);
  a76=(a76+a50);
  a27=(a75*a27);
  a50=arg[4]? arg[4][8] : 0;
  a30=(a50*a30);
  a27=(a27+a30);
  a30=arg[4]? arg[4][11] : 0;
  a32=(a30*a32);
  a27=(a27+a32);
  a26=(a26*a27);
  a76=(a76+a26);
  a33=(a75*a33);
  a76=(a76-a33);
  a35=(a50*a35);
  a76=(a76-a35);
  a37=(a30*a37);
  a76=(a76-a37);
  a26=arg[5]? arg[5][8] : 0;
  a32=0.;
  a77=arg[0]? arg[0][0] : 0;
  a78=arg[5]? arg[5][9] : 0;
  a77=(a77-a78);
  a78=(a32<a77);
  a79=1.;
  a79=(a78?a79:0);
  a78=(!a78);
  a77=(a77<a32);
  a77=(!a77);
  a32=5.0000000000000000e-01;
  a77=(a77?a32:0);
  a78=(a78?a77:0);
  a79=(a79+a78);
  a78=(a26*a79);
  a76=(a76-a78);
  a40=(a75*a40);
  a42=(a50*a42);
  a78=(a40+a42);
  a45=(a30*a45);
  a78=(a78+a45);
  a21=(a21*a78);
  a76=(a76-a21);
  a62=(a13*a62);
  a76=(a76-a62);
  a62=(2.*a14);
  a54=(a62*a54);
  a76=(a76+a54);
  a60=(a60*a78);
  a76=(a76+a60);
  a19=(a19*a01);
  a19=(a19*a06);
  a19=(a19*a22);
  a19=(a19*a09);
  a76=(a76+a19);
  a19=arg[3]? arg[3][3] : 0;
  a02=(a02*a19);
  a02=(a02*a06);
  a02=(a02*a09);
  a76=(a76+a02);
  a02=arg[3]? arg[3][2] : 0;
  a10=(a10*a02);
  a10=(a10*a06);
  a10=(a10*a09);
  a76=(a76+a10);
  a10=(a75*a76);
  a44=(a44+a10);
  if (res[0]!=0) res[0][0]=a44;
  a44=(a29*a12);
  a10=(a65*a63);
  a44=(a44+a10);
  a10=(a50*a76);
  a44=(a44+a10);
  if (res[0]!=0) res[0][1]=a44;
  a12=(a31*a12);
  a63=(a66*a63);
  a12=(a12+a63);
  a76=(a30*a76);
  a12=(a12+a76);
  if (res[0]!=0) res[0][2]=a12;
  a12=arg[5]? arg[5][14] : 0;
  a76=9.8174770424681035e-02;
  a76=(a76*a03);
  a76=(a76*a06);
  a07=casadi_sq(a07);
  a08=casadi_sq(a08);
  a07=(a07-a08);
  a76=(a76*a07);
  a12=(a12+a76);
  a76=(a70*a12);
  a08=2.6179938779914941e-01;
  a08=(a08*a06);
  a63=(a03*a22);
  a44=(a08*a63);
  a44=(a44*a09);
  a10=casadi_sq(a17);
  a10=(a24*a10);
  a10=(a10*a09);
  a44=(a44+a10);
  a60=casadi_sq(a11);
  a24=(a24*a60);
  a24=(a24*a09);
  a44=(a44+a24);
  a60=7.8539816339744861e-01;
  a60=(a60*a03);
  a54=(a60*a06);
  a21=casadi_sq(a15);
  a21=(a54*a21);
  a21=(a21*a09);
  a44=(a44+a21);
  a77=casadi_sq(a04);
  a77=(a54*a77);
  a77=(a77*a09);
  a44=(a44+a77);
  a32=(a70*a44);
  a76=(a76+a32);
  a32=7.1288067718055778e-02;
  a80=(a32*a15);
  a80=(a80*a06);
  a80=(a80*a22);
  a80=(a80*a09);
  a81=4.4675469440295157e-01;
  a82=(a81*a17);
  a82=(a82*a06);
  a82=(a82*a22);
  a82=(a82*a09);
  a80=(a80+a82);
  a82=(a14*a80);
  a10=(a10+a21);
  a21=(a13*a10);
  a82=(a82+a21);
  a21=(a23*a17);
  a83=(a21*a11);
  a83=(a83*a06);
  a83=(a83*a09);
  a84=(a60*a15);
  a85=(a84*a04);
  a85=(a85*a06);
  a85=(a85*a09);
  a83=(a83+a85);
  a85=(a47*a83);
  a82=(a82+a85);
  a85=(a47*a82);
  a76=(a76+a85);
  a85=(a16*a27);
  a76=(a76+a85);
  a85=(a01*a80);
  a76=(a76-a85);
  a85=(a32*a04);
  a85=(a85*a06);
  a85=(a85*a22);
  a85=(a85*a09);
  a86=(a81*a11);
  a86=(a86*a06);
  a86=(a86*a22);
  a86=(a86*a09);
  a85=(a85+a86);
  a86=(a39*a85);
  a76=(a76-a86);
  a86=(a14*a85);
  a87=(a13*a83);
  a86=(a86+a87);
  a24=(a24+a77);
  a77=(a47*a24);
  a86=(a86+a77);
  a77=(a13*a86);
  a76=(a76-a77);
  a77=(2.*a17);
  a87=-2.0000000000000009e+00;
  a88=(a87*a15);
  a77=(a77+a88);
  a33=(a33+a35);
  a33=(a33+a37);
  a37=(a77*a33);
  a76=(a76-a37);
  a37=2.0000000000000009e+00;
  a35=(a37*a04);
  a88=(a51*a11);
  a35=(a35+a88);
  a67=(a67+a68);
  a67=(a67+a69);
  a35=(a35*a67);
  a76=(a76-a35);
  a35=(a05*a64);
  a76=(a76-a35);
  a35=(a21*a55);
  a35=(a35*a06);
  a35=(a35*a09);
  a23=(a23*a11);
  a69=(a23*a59);
  a69=(a69*a06);
  a69=(a69*a09);
  a68=(a35+a69);
  a88=(a84*a53);
  a88=(a88*a06);
  a88=(a88*a09);
  a68=(a68+a88);
  a60=(a60*a04);
  a89=(a60*a57);
  a89=(a89*a06);
  a89=(a89*a09);
  a68=(a68+a89);
  a62=(a62*a68);
  a76=(a76+a62);
  a77=(a26*a77);
  a77=(a77*a79);
  a76=(a76-a77);
  a77=-2.6179938779914941e-01;
  a77=(a77*a70);
  a77=(a77*a06);
  a77=(a77*a63);
  a77=(a77*a09);
  a76=(a76+a77);
  a77=(a17*a02);
  a62=(a11*a58);
  a77=(a77-a62);
  a25=(a25*a77);
  a76=(a76+a25);
  a54=(a54*a09);
  a25=(a15*a19);
  a77=(a04*a48);
  a25=(a25-a77);
  a54=(a54*a25);
  a76=(a76+a54);
  a54=-3.4081245505218649e-01;
  a54=(a54*a03);
  a54=(a54*a06);
  a54=(a54*a09);
  a25=(a40*a15);
  a77=(a42*a15);
  a25=(a25+a77);
  a77=(a45*a15);
  a25=(a25+a77);
  a77=(a71*a04);
  a25=(a25-a77);
  a77=(a72*a04);
  a25=(a25-a77);
  a77=(a74*a04);
  a25=(a25-a77);
  a25=(a54*a25);
  a76=(a76+a25);
  a25=-6.1496028714886497e-01;
  a25=(a25*a03);
  a25=(a25*a06);
  a25=(a25*a09);
  a40=(a40*a17);
  a42=(a42*a17);
  a40=(a40+a42);
  a45=(a45*a17);
  a40=(a40+a45);
  a71=(a71*a11);
  a40=(a40-a71);
  a72=(a72*a11);
  a40=(a40-a72);
  a74=(a74*a11);
  a40=(a40-a74);
  a40=(a25*a40);
  a76=(a76+a40);
  a00=(a00*a76);
  a33=(a03*a33);
  a40=arg[5]? arg[5][15] : 0;
  a74=4.9087385212340517e-02;
  a74=(a74*a03);
  a74=(a74*a06);
  a74=(a74*a07);
  a40=(a40+a74);
  a74=(a01*a40);
  a33=(a33+a74);
  a74=(a01*a44);
  a33=(a33+a74);
  a86=(a14*a86);
  a33=(a33+a86);
  a05=(a05*a28);
  a33=(a33+a05);
  a05=(a70*a80);
  a33=(a33-a05);
  a10=(a01*a10);
  a33=(a33-a10);
  a10=(a39*a83);
  a33=(a33-a10);
  a80=(a13*a80);
  a10=(a47*a85);
  a80=(a80+a10);
  a08=(a08*a14);
  a08=(a08*a63);
  a08=(a08*a09);
  a80=(a80+a08);
  a08=(a47*a80);
  a33=(a33-a08);
  a08=(2.*a11);
  a87=(a87*a04);
  a08=(a08+a87);
  a34=(a34+a36);
  a34=(a34+a38);
  a08=(a08*a34);
  a33=(a33-a08);
  a08=(a32*a53);
  a08=(a08*a06);
  a08=(a08*a22);
  a08=(a08*a09);
  a38=(a81*a55);
  a38=(a38*a06);
  a38=(a38*a22);
  a38=(a38*a09);
  a08=(a08+a38);
  a08=(a18*a08);
  a33=(a33+a08);
  a08=(a51*a13);
  a35=(a35+a88);
  a35=(a08*a35);
  a33=(a33+a35);
  a23=(a23*a55);
  a23=(a23*a06);
  a23=(a23*a09);
  a60=(a60*a53);
  a60=(a60*a06);
  a60=(a60*a09);
  a23=(a23+a60);
  a23=(a52*a23);
  a33=(a33+a23);
  a56=(a56*a68);
  a33=(a33+a56);
  a26=(a26*a03);
  a26=(a26*a79);
  a33=(a33+a26);
  a26=(a14*a47);
  a79=(a26*a12);
  a33=(a33+a79);
  a26=(a26*a40);
  a33=(a33-a26);
  a20=(a20*a22);
  a20=(a20*a09);
  a27=(a20*a27);
  a33=(a33+a27);
  a78=(a20*a78);
  a33=(a33-a78);
  a78=-7.1288067718055778e-02;
  a78=(a78*a19);
  a78=(a78*a06);
  a78=(a78*a22);
  a78=(a78*a09);
  a33=(a33+a78);
  a78=(a41*a04);
  a19=(a43*a04);
  a78=(a78+a19);
  a04=(a46*a04);
  a78=(a78+a04);
  a78=(a54*a78);
  a33=(a33+a78);
  a78=(a41*a11);
  a04=(a43*a11);
  a78=(a78+a04);
  a11=(a46*a11);
  a78=(a78+a11);
  a78=(a25*a78);
  a33=(a33+a78);
  a78=-4.4675469440295157e-01;
  a78=(a78*a02);
  a78=(a78*a06);
  a78=(a78*a22);
  a78=(a78*a09);
  a33=(a33+a78);
  a61=(a61*a33);
  a00=(a00+a61);
  a61=(a39*a40);
  a44=(a39*a44);
  a61=(a61+a44);
  a80=(a13*a80);
  a61=(a61+a80);
  a03=(a03*a67);
  a61=(a61-a03);
  a70=(a70*a85);
  a61=(a61-a70);
  a01=(a01*a83);
  a61=(a61-a01);
  a39=(a39*a24);
  a61=(a61-a39);
  a82=(a14*a82);
  a61=(a61-a82);
  a37=(a37*a15);
  a51=(a51*a17);
  a37=(a37+a51);
  a37=(a37*a34);
  a61=(a61-a37);
  a16=(a16*a28);
  a61=(a61-a16);
  a16=(a32*a57);
  a16=(a16*a06);
  a16=(a16*a22);
  a16=(a16*a09);
  a28=(a81*a59);
  a28=(a28*a06);
  a28=(a28*a22);
  a28=(a28*a09);
  a16=(a16+a28);
  a18=(a18*a16);
  a61=(a61+a18);
  a21=(a21*a59);
  a21=(a21*a06);
  a21=(a21*a09);
  a84=(a84*a57);
  a84=(a84*a06);
  a84=(a84*a09);
  a21=(a21+a84);
  a08=(a08*a21);
  a61=(a61+a08);
  a69=(a69+a89);
  a52=(a52*a69);
  a61=(a61+a52);
  a47=(2.*a47);
  a47=(a47*a68);
  a61=(a61+a47);
  a14=(a14*a13);
  a40=(a14*a40);
  a61=(a61+a40);
  a14=(a14*a12);
  a61=(a61-a14);
  a20=(a20*a73);
  a61=(a61+a20);
  a49=(a49*a22);
  a49=(a49*a09);
  a49=(a49*a64);
  a61=(a61+a49);
  a32=(a32*a48);
  a32=(a32*a06);
  a32=(a32*a22);
  a32=(a32*a09);
  a61=(a61+a32);
  a81=(a81*a58);
  a81=(a81*a06);
  a81=(a81*a22);
  a81=(a81*a09);
  a61=(a61+a81);
  a81=(a41*a15);
  a09=(a43*a15);
  a81=(a81+a09);
  a15=(a46*a15);
  a81=(a81+a15);
  a54=(a54*a81);
  a61=(a61-a54);
  a41=(a41*a17);
  a43=(a43*a17);
  a41=(a41+a43);
  a46=(a46*a17);
  a41=(a41+a46);
  a25=(a25*a41);
  a61=(a61-a25);
  a75=(a75*a61);
  a00=(a00+a75);
  if (res[1]!=0) res[1][0]=a00;
  a29=(a29*a76);
  a65=(a65*a33);
  a29=(a29+a65);
  a50=(a50*a61);
  a29=(a29+a50);
  if (res[1]!=0) res[1][1]=a29;
  a31=(a31*a76);
  a66=(a66*a33);
  a31=(a31+a66);
  a30=(a30*a61);
  a31=(a31+a30);
  if (res[1]!=0) res[1][2]=a31;
  return 0;
}

CASADI_SYMBOL_EXPORT int reaction(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reaction_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reaction_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reaction_incref(void) {
}

CASADI_SYMBOL_EXPORT void reaction_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reaction_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int reaction_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real reaction_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reaction_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "qd";
    case 3: return "qdd";
    case 4: return "b";
    case 5: return "p";
    case 6: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reaction_name_out(casadi_int i) {
  switch (i) {
    case 0: return "F";
    case 1: return "M";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reaction_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reaction_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reaction_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reaction_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* energy:(q[4],qd[4],b[24],p[16])->(T,V) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57;
  a00=5.0000000000000000e-01;
  a01=arg[3]? arg[3][13] : 0;
  a02=(a00*a01);
  a03=arg[2]? arg[2][12] : 0;
  a04=casadi_sq(a03);
  a05=arg[2]? arg[2][13] : 0;
  a06=casadi_sq(a05);
  a07=(a04+a06);
  a08=arg[2]? arg[2][14] : 0;
  a09=casadi_sq(a08);
  a07=(a07+a09);
  a02=(a02*a07);
  a07=arg[2]? arg[2][15] : 0;
  a10=casadi_sq(a07);
  a11=(a00*a10);
  a12=arg[3]? arg[3][14] : 0;
  a13=9.8174770424681035e-02;
  a14=arg[3]? arg[3][0] : 0;
  a13=(a13*a14);
  a15=arg[3]? arg[3][5] : 0;
  a13=(a13*a15);
  a16=arg[3]? arg[3][1] : 0;
  a16=casadi_sq(a16);
  a17=casadi_sq(a16);
  a18=arg[3]? arg[3][2] : 0;
  a18=casadi_sq(a18);
  a19=casadi_sq(a18);
  a17=(a17-a19);
  a13=(a13*a17);
  a12=(a12+a13);
  a11=(a11*a12);
  a02=(a02+a11);
  a11=arg[2]? arg[2][16] : 0;
  a12=casadi_sq(a11);
  a13=(a00*a12);
  a19=arg[3]? arg[3][15] : 0;
  a20=4.9087385212340517e-02;
  a20=(a20*a14);
  a20=(a20*a15);
  a20=(a20*a17);
  a19=(a19+a20);
  a13=(a13*a19);
  a02=(a02+a13);
  a13=arg[2]? arg[2][17] : 0;
  a20=casadi_sq(a13);
  a00=(a00*a20);
  a00=(a00*a19);
  a02=(a02+a00);
  a00=3.9269908169872414e-01;
  a00=(a00*a14);
  a00=(a00*a15);
  a16=(a16-a18);
  a00=(a00*a16);
  a18=arg[2]? arg[2][3] : 0;
  a19=casadi_sq(a18);
  a19=(a19*a04);
  a21=arg[2]? arg[2][4] : 0;
  a22=casadi_sq(a21);
  a22=(a22*a04);
  a19=(a19+a22);
  a22=arg[2]? arg[2][5] : 0;
  a23=casadi_sq(a22);
  a23=(a23*a04);
  a19=(a19+a23);
  a23=arg[2]? arg[2][6] : 0;
  a04=casadi_sq(a23);
  a04=(a04*a06);
  a19=(a19+a04);
  a04=arg[2]? arg[2][7] : 0;
  a24=casadi_sq(a04);
  a24=(a24*a06);
  a19=(a19+a24);
  a24=arg[2]? arg[2][8] : 0;
  a25=casadi_sq(a24);
  a25=(a25*a06);
  a19=(a19+a25);
  a25=arg[2]? arg[2][9] : 0;
  a06=casadi_sq(a25);
  a06=(a06*a09);
  a19=(a19+a06);
  a06=arg[2]? arg[2][10] : 0;
  a26=casadi_sq(a06);
  a26=(a26*a09);
  a19=(a19+a26);
  a26=arg[2]? arg[2][11] : 0;
  a27=casadi_sq(a26);
  a27=(a27*a09);
  a19=(a19+a27);
  a27=(2.*a18);
  a09=(a27*a23);
  a09=(a09*a03);
  a09=(a09*a05);
  a19=(a19+a09);
  a09=(a27*a25);
  a09=(a09*a03);
  a09=(a09*a08);
  a19=(a19+a09);
  a09=(2.*a21);
  a28=(a09*a04);
  a28=(a28*a03);
  a28=(a28*a05);
  a19=(a19+a28);
  a28=(a09*a06);
  a28=(a28*a03);
  a28=(a28*a08);
  a19=(a19+a28);
  a28=(2.*a22);
  a29=(a28*a24);
  a29=(a29*a03);
  a29=(a29*a05);
  a19=(a19+a29);
  a29=(a28*a26);
  a29=(a29*a03);
  a29=(a29*a08);
  a19=(a19+a29);
  a29=(2.*a23);
  a30=(a29*a25);
  a30=(a30*a05);
  a30=(a30*a08);
  a19=(a19+a30);
  a30=(2.*a04);
  a31=(a30*a06);
  a31=(a31*a05);
  a31=(a31*a08);
  a19=(a19+a31);
  a31=(2.*a24);
  a32=(a31*a26);
  a32=(a32*a05);
  a32=(a32*a08);
  a19=(a19+a32);
  a19=(a00*a19);
  a02=(a02+a19);
  a19=1.9634954084936207e-01;
  a19=(a19*a15);
  a32=casadi_sq(a14);
  a19=(a19*a32);
  a19=(a19*a16);
  a33=-2.;
  a34=(a33*a22);
  a34=(a34*a03);
  a34=(a34*a11);
  a35=(a33*a24);
  a35=(a35*a05);
  a35=(a35*a11);
  a34=(a34+a35);
  a35=(a33*a26);
  a35=(a35*a08);
  a35=(a35*a11);
  a34=(a34+a35);
  a09=(a09*a03);
  a35=(a09*a13);
  a34=(a34+a35);
  a30=(a30*a05);
  a35=(a30*a13);
  a34=(a34+a35);
  a35=(2.*a06);
  a35=(a35*a08);
  a36=(a35*a13);
  a34=(a34+a36);
  a19=(a19*a34);
  a02=(a02+a19);
  a19=1.3089969389957470e-01;
  a19=(a19*a15);
  a34=(a14*a32);
  a19=(a19*a34);
  a19=(a19*a16);
  a36=(a12+a20);
  a19=(a19*a36);
  a02=(a02+a19);
  a19=arg[1]? arg[1][0] : 0;
  a36=casadi_sq(a19);
  a37=arg[1]? arg[1][2] : 0;
  a38=casadi_sq(a37);
  a36=(a36+a38);
  a38=arg[0]? arg[0][0] : 0;
  a39=casadi_sq(a38);
  a40=(a39*a10);
  a36=(a36+a40);
  a40=(a39*a20);
  a36=(a36+a40);
  a40=arg[0]? arg[0][2] : 0;
  a41=casadi_sq(a40);
  a42=(a41*a10);
  a36=(a36+a42);
  a42=(a41*a12);
  a36=(a36+a42);
  a42=(a33*a40);
  a43=(a42*a19);
  a43=(a43*a07);
  a36=(a36+a43);
  a43=(2.*a38);
  a43=(a43*a37);
  a43=(a43*a07);
  a36=(a36+a43);
  a43=(a33*a38);
  a44=(a43*a40);
  a44=(a44*a11);
  a44=(a44*a13);
  a36=(a36+a44);
  a00=(a00*a36);
  a02=(a02+a00);
  a00=3.5644033859027889e-02;
  a00=(a00*a15);
  a00=(a00*a32);
  a00=(a00*a16);
  a36=arg[1]? arg[1][3] : 0;
  a44=(a33*a36);
  a44=(a44*a11);
  a45=arg[1]? arg[1][1] : 0;
  a46=(2.*a45);
  a46=(a46*a13);
  a44=(a44+a46);
  a46=arg[0]? arg[0][1] : 0;
  a47=(a33*a46);
  a48=(a47*a07);
  a48=(a48*a11);
  a44=(a44+a48);
  a48=arg[0]? arg[0][3] : 0;
  a49=(a33*a48);
  a50=(a49*a07);
  a50=(a50*a13);
  a44=(a44+a50);
  a00=(a00*a44);
  a02=(a02+a00);
  a00=1.7040622752609325e-01;
  a00=(a00*a14);
  a00=(a00*a15);
  a00=(a00*a16);
  a44=(a09*a45);
  a28=(a28*a03);
  a50=(a28*a36);
  a44=(a44+a50);
  a50=(a30*a45);
  a44=(a44+a50);
  a31=(a31*a05);
  a50=(a31*a36);
  a44=(a44+a50);
  a50=(a35*a45);
  a44=(a44+a50);
  a50=(2.*a26);
  a50=(a50*a08);
  a51=(a50*a36);
  a44=(a44+a51);
  a51=(a33*a18);
  a51=(a51*a03);
  a52=(a51*a46);
  a52=(a52*a13);
  a44=(a44+a52);
  a52=(a33*a21);
  a52=(a52*a03);
  a53=(a52*a48);
  a53=(a53*a07);
  a44=(a44+a53);
  a53=(a33*a23);
  a53=(a53*a05);
  a54=(a53*a46);
  a54=(a54*a13);
  a44=(a44+a54);
  a54=(a33*a04);
  a54=(a54*a05);
  a55=(a54*a48);
  a55=(a55*a07);
  a44=(a44+a55);
  a55=(a33*a25);
  a55=(a55*a08);
  a56=(a55*a46);
  a56=(a56*a13);
  a44=(a44+a56);
  a56=(a33*a06);
  a56=(a56*a08);
  a57=(a56*a48);
  a57=(a57*a07);
  a44=(a44+a57);
  a27=(a27*a03);
  a03=(a27*a48);
  a03=(a03*a11);
  a44=(a44+a03);
  a03=(a28*a46);
  a03=(a03*a07);
  a44=(a44+a03);
  a29=(a29*a05);
  a05=(a29*a48);
  a05=(a05*a11);
  a44=(a44+a05);
  a05=(a31*a46);
  a05=(a05*a07);
  a44=(a44+a05);
  a05=(2.*a25);
  a05=(a05*a08);
  a08=(a05*a48);
  a08=(a08*a11);
  a44=(a44+a08);
  a08=(a50*a46);
  a08=(a08*a07);
  a44=(a44+a08);
  a00=(a00*a44);
  a02=(a02+a00);
  a00=3.9269908169872431e-01;
  a00=(a00*a14);
  a00=(a00*a15);
  a00=(a00*a16);
  a44=casadi_sq(a45);
  a08=casadi_sq(a36);
  a44=(a44+a08);
  a08=casadi_sq(a46);
  a03=(a08*a10);
  a44=(a44+a03);
  a20=(a08*a20);
  a44=(a44+a20);
  a20=casadi_sq(a48);
  a10=(a20*a10);
  a44=(a44+a10);
  a12=(a20*a12);
  a44=(a44+a12);
  a49=(a49*a45);
  a49=(a49*a07);
  a44=(a44+a49);
  a49=(2.*a46);
  a49=(a49*a36);
  a49=(a49*a07);
  a44=(a44+a49);
  a47=(a47*a48);
  a47=(a47*a11);
  a47=(a47*a13);
  a44=(a44+a47);
  a00=(a00*a44);
  a02=(a02+a00);
  a00=3.0748014357443249e-01;
  a00=(a00*a14);
  a00=(a00*a15);
  a00=(a00*a16);
  a09=(a09*a19);
  a44=(a28*a37);
  a09=(a09+a44);
  a30=(a30*a19);
  a09=(a09+a30);
  a30=(a31*a37);
  a09=(a09+a30);
  a35=(a35*a19);
  a09=(a09+a35);
  a35=(a50*a37);
  a09=(a09+a35);
  a51=(a51*a38);
  a51=(a51*a13);
  a09=(a09+a51);
  a52=(a52*a40);
  a52=(a52*a07);
  a09=(a09+a52);
  a53=(a53*a38);
  a53=(a53*a13);
  a09=(a09+a53);
  a54=(a54*a40);
  a54=(a54*a07);
  a09=(a09+a54);
  a55=(a55*a38);
  a55=(a55*a13);
  a09=(a09+a55);
  a56=(a56*a40);
  a56=(a56*a07);
  a09=(a09+a56);
  a27=(a27*a40);
  a27=(a27*a11);
  a09=(a09+a27);
  a28=(a28*a38);
  a28=(a28*a07);
  a09=(a09+a28);
  a29=(a29*a40);
  a29=(a29*a11);
  a09=(a09+a29);
  a31=(a31*a38);
  a31=(a31*a07);
  a09=(a09+a31);
  a05=(a05*a40);
  a05=(a05*a11);
  a09=(a09+a05);
  a50=(a50*a38);
  a50=(a50*a07);
  a09=(a09+a50);
  a00=(a00*a09);
  a02=(a02+a00);
  a00=2.2337734720147578e-01;
  a00=(a00*a15);
  a00=(a00*a32);
  a00=(a00*a16);
  a33=(a33*a37);
  a33=(a33*a11);
  a19=(2.*a19);
  a19=(a19*a13);
  a33=(a33+a19);
  a43=(a43*a07);
  a43=(a43*a11);
  a33=(a33+a43);
  a42=(a42*a07);
  a42=(a42*a13);
  a33=(a33+a42);
  a00=(a00*a33);
  a02=(a02+a00);
  if (res[0]!=0) res[0][0]=a02;
  a02=-3.9269908169872414e-01;
  a02=(a02*a15);
  a02=(a02*a32);
  a02=(a02*a16);
  a32=arg[3]? arg[3][10] : 0;
  a18=(a18*a32);
  a00=arg[3]? arg[3][11] : 0;
  a23=(a23*a00);
  a18=(a18+a23);
  a23=arg[3]? arg[3][12] : 0;
  a25=(a25*a23);
  a18=(a18+a25);
  a02=(a02*a18);
  a18=7.8539816339744828e-01;
  a18=(a18*a14);
  a18=(a18*a15);
  a18=(a18*a16);
  a01=(a01+a18);
  a18=arg[2]? arg[2][0] : 0;
  a18=(a18*a32);
  a25=arg[2]? arg[2][1] : 0;
  a25=(a25*a00);
  a18=(a18+a25);
  a25=arg[2]? arg[2][2] : 0;
  a25=(a25*a23);
  a18=(a18+a25);
  a01=(a01*a18);
  a02=(a02-a01);
  a01=1.1916424636103146e+01;
  a18=arg[3]? arg[3][3] : 0;
  a01=(a01*a18);
  a01=(a01/a34);
  a08=(a01*a08);
  a08=(a08*a17);
  a02=(a02+a08);
  a01=(a01*a20);
  a01=(a01*a17);
  a02=(a02+a01);
  a01=3.0341804639797748e-01;
  a01=(a01*a18);
  a01=(a01/a34);
  a39=(a01*a39);
  a39=(a39*a17);
  a02=(a02+a39);
  a01=(a01*a41);
  a01=(a01*a17);
  a02=(a02+a01);
  a01=-3.4081245505218649e-01;
  a01=(a01*a14);
  a01=(a01*a15);
  a01=(a01*a16);
  a21=(a21*a32);
  a17=(a21*a46);
  a22=(a22*a32);
  a32=(a22*a48);
  a17=(a17+a32);
  a04=(a04*a00);
  a32=(a04*a46);
  a17=(a17+a32);
  a24=(a24*a00);
  a00=(a24*a48);
  a17=(a17+a00);
  a06=(a06*a23);
  a46=(a06*a46);
  a17=(a17+a46);
  a26=(a26*a23);
  a48=(a26*a48);
  a17=(a17+a48);
  a01=(a01*a17);
  a02=(a02+a01);
  a01=-6.1496028714886497e-01;
  a01=(a01*a14);
  a01=(a01*a15);
  a01=(a01*a16);
  a21=(a21*a38);
  a22=(a22*a40);
  a21=(a21+a22);
  a04=(a04*a38);
  a21=(a21+a04);
  a24=(a24*a40);
  a21=(a21+a24);
  a06=(a06*a38);
  a21=(a21+a06);
  a26=(a26*a40);
  a21=(a21+a26);
  a01=(a01*a21);
  a02=(a02+a01);
  if (res[1]!=0) res[1][0]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int energy(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int energy_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void energy_release(int mem) {
}

CASADI_SYMBOL_EXPORT void energy_incref(void) {
}

CASADI_SYMBOL_EXPORT void energy_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int energy_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int energy_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real energy_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* energy_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "b";
    case 3: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* energy_name_out(casadi_int i) {
  switch (i) {
    case 0: return "T";
    case 1: return "V";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* energy_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* energy_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int energy_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int energy_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* elastic_matrices:(q[4],p[16])->(Mff[4x4],Cff[4x4],Kff[4x4]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=7.8539816339744828e-01;
  a01=arg[1]? arg[1][0] : 0;
  a00=(a00*a01);
  a02=arg[1]? arg[1][5] : 0;
  a03=(a00*a02);
  a04=arg[1]? arg[1][1] : 0;
  a04=casadi_sq(a04);
  a05=arg[1]? arg[1][2] : 0;
  a05=casadi_sq(a05);
  a06=(a04-a05);
  a03=(a03*a06);
  if (res[0]!=0) res[0][0]=a03;
  a07=0.;
  if (res[0]!=0) res[0][1]=a07;
  if (res[0]!=0) res[0][2]=a07;
  if (res[0]!=0) res[0][3]=a07;
  if (res[0]!=0) res[0][4]=a07;
  a08=7.8539816339744861e-01;
  a08=(a08*a01);
  a09=(a08*a02);
  a09=(a09*a06);
  if (res[0]!=0) res[0][5]=a09;
  if (res[0]!=0) res[0][6]=a07;
  if (res[0]!=0) res[0][7]=a07;
  if (res[0]!=0) res[0][8]=a07;
  if (res[0]!=0) res[0][9]=a07;
  if (res[0]!=0) res[0][10]=a03;
  if (res[0]!=0) res[0][11]=a07;
  if (res[0]!=0) res[0][12]=a07;
  if (res[0]!=0) res[0][13]=a07;
  if (res[0]!=0) res[0][14]=a07;
  if (res[0]!=0) res[0][15]=a09;
  a09=arg[1]? arg[1][6] : 0;
  a00=(a00*a09);
  a00=(a00*a02);
  a00=(a00*a06);
  a03=6.0683609279595496e-01;
  a10=arg[1]? arg[1][3] : 0;
  a03=(a03*a10);
  a11=arg[1]? arg[1][7] : 0;
  a12=(a03*a11);
  a13=casadi_sq(a01);
  a01=(a01*a13);
  a12=(a12/a01);
  a04=casadi_sq(a04);
  a05=casadi_sq(a05);
  a04=(a04-a05);
  a12=(a12*a04);
  a00=(a00+a12);
  if (res[1]!=0) res[1][0]=a00;
  if (res[1]!=0) res[1][1]=a07;
  if (res[1]!=0) res[1][2]=a07;
  if (res[1]!=0) res[1][3]=a07;
  if (res[1]!=0) res[1][4]=a07;
  a12=2.3832849272206293e+01;
  a12=(a12*a10);
  a11=(a12*a11);
  a11=(a11/a01);
  a11=(a11*a04);
  a08=(a08*a09);
  a08=(a08*a02);
  a08=(a08*a06);
  a11=(a11+a08);
  if (res[1]!=0) res[1][5]=a11;
  if (res[1]!=0) res[1][6]=a07;
  if (res[1]!=0) res[1][7]=a07;
  if (res[1]!=0) res[1][8]=a07;
  if (res[1]!=0) res[1][9]=a07;
  if (res[1]!=0) res[1][10]=a00;
  if (res[1]!=0) res[1][11]=a07;
  if (res[1]!=0) res[1][12]=a07;
  if (res[1]!=0) res[1][13]=a07;
  if (res[1]!=0) res[1][14]=a07;
  if (res[1]!=0) res[1][15]=a11;
  a03=(a03/a01);
  a03=(a03*a04);
  if (res[2]!=0) res[2][0]=a03;
  if (res[2]!=0) res[2][1]=a07;
  if (res[2]!=0) res[2][2]=a07;
  if (res[2]!=0) res[2][3]=a07;
  if (res[2]!=0) res[2][4]=a07;
  a12=(a12/a01);
  a12=(a12*a04);
  if (res[2]!=0) res[2][5]=a12;
  if (res[2]!=0) res[2][6]=a07;
  if (res[2]!=0) res[2][7]=a07;
  if (res[2]!=0) res[2][8]=a07;
  if (res[2]!=0) res[2][9]=a07;
  if (res[2]!=0) res[2][10]=a03;
  if (res[2]!=0) res[2][11]=a07;
  if (res[2]!=0) res[2][12]=a07;
  if (res[2]!=0) res[2][13]=a07;
  if (res[2]!=0) res[2][14]=a07;
  if (res[2]!=0) res[2][15]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int elastic_matrices(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int elastic_matrices_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void elastic_matrices_release(int mem) {
}

CASADI_SYMBOL_EXPORT void elastic_matrices_incref(void) {
}

CASADI_SYMBOL_EXPORT void elastic_matrices_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int elastic_matrices_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int elastic_matrices_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real elastic_matrices_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* elastic_matrices_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* elastic_matrices_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Mff";
    case 1: return "Cff";
    case 2: return "Kff";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* elastic_matrices_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* elastic_matrices_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s5;
    case 2: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int elastic_matrices_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int elastic_matrices_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* mass_f:(q[4],p[16])->(M[10x10]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33;
  a00=arg[1]? arg[1][13] : 0;
  a01=7.8539816339744828e-01;
  a02=arg[1]? arg[1][0] : 0;
  a01=(a01*a02);
  a03=arg[1]? arg[1][5] : 0;
  a04=(a01*a03);
  a05=arg[1]? arg[1][1] : 0;
  a05=casadi_sq(a05);
  a06=arg[1]? arg[1][2] : 0;
  a06=casadi_sq(a06);
  a07=(a05-a06);
  a08=(a04*a07);
  a00=(a00+a08);
  if (res[0]!=0) res[0][0]=a00;
  a09=0.;
  if (res[0]!=0) res[0][1]=a09;
  if (res[0]!=0) res[0][2]=a09;
  if (res[0]!=0) res[0][3]=a09;
  a10=3.4081245505218649e-01;
  a10=(a10*a02);
  a11=arg[0]? arg[0][3] : 0;
  a12=(a10*a11);
  a12=(a12*a03);
  a12=(a12*a07);
  a13=6.1496028714886497e-01;
  a13=(a13*a02);
  a14=arg[0]? arg[0][2] : 0;
  a15=(a13*a14);
  a15=(a15*a03);
  a15=(a15*a07);
  a12=(a12+a15);
  if (res[0]!=0) res[0][4]=a12;
  a15=-3.4081245505218649e-01;
  a15=(a15*a02);
  a16=arg[0]? arg[0][1] : 0;
  a17=(a15*a16);
  a17=(a17*a03);
  a17=(a17*a07);
  a18=-6.1496028714886497e-01;
  a18=(a18*a02);
  a19=arg[0]? arg[0][0] : 0;
  a20=(a18*a19);
  a20=(a20*a03);
  a20=(a20*a07);
  a17=(a17+a20);
  if (res[0]!=0) res[0][5]=a17;
  if (res[0]!=0) res[0][6]=a09;
  if (res[0]!=0) res[0][7]=a09;
  if (res[0]!=0) res[0][8]=a09;
  if (res[0]!=0) res[0][9]=a09;
  if (res[0]!=0) res[0][10]=a09;
  if (res[0]!=0) res[0][11]=a00;
  if (res[0]!=0) res[0][12]=a09;
  a15=(a15*a11);
  a15=(a15*a03);
  a15=(a15*a07);
  a18=(a18*a14);
  a18=(a18*a03);
  a18=(a18*a07);
  a15=(a15+a18);
  if (res[0]!=0) res[0][13]=a15;
  if (res[0]!=0) res[0][14]=a09;
  a18=3.9269908169872414e-01;
  a18=(a18*a03);
  a20=casadi_sq(a02);
  a18=(a18*a20);
  a18=(a18*a07);
  if (res[0]!=0) res[0][15]=a18;
  a21=(a13*a03);
  a21=(a21*a07);
  if (res[0]!=0) res[0][16]=a21;
  a22=(a10*a03);
  a22=(a22*a07);
  if (res[0]!=0) res[0][17]=a22;
  if (res[0]!=0) res[0][18]=a09;
  if (res[0]!=0) res[0][19]=a09;
  if (res[0]!=0) res[0][20]=a09;
  if (res[0]!=0) res[0][21]=a09;
  if (res[0]!=0) res[0][22]=a00;
  a10=(a10*a16);
  a10=(a10*a03);
  a10=(a10*a07);
  a13=(a13*a19);
  a13=(a13*a03);
  a13=(a13*a07);
  a10=(a10+a13);
  if (res[0]!=0) res[0][23]=a10;
  a13=-3.9269908169872414e-01;
  a13=(a13*a03);
  a13=(a13*a20);
  a13=(a13*a07);
  if (res[0]!=0) res[0][24]=a13;
  if (res[0]!=0) res[0][25]=a09;
  if (res[0]!=0) res[0][26]=a09;
  if (res[0]!=0) res[0][27]=a09;
  if (res[0]!=0) res[0][28]=a21;
  if (res[0]!=0) res[0][29]=a22;
  if (res[0]!=0) res[0][30]=a09;
  if (res[0]!=0) res[0][31]=a15;
  if (res[0]!=0) res[0][32]=a10;
  a10=arg[1]? arg[1][14] : 0;
  a15=9.8174770424681035e-02;
  a15=(a15*a02);
  a15=(a15*a03);
  a05=casadi_sq(a05);
  a06=casadi_sq(a06);
  a05=(a05-a06);
  a15=(a15*a05);
  a10=(a10+a15);
  a15=casadi_sq(a19);
  a06=casadi_sq(a14);
  a00=(a15+a06);
  a00=(a08*a00);
  a10=(a10+a00);
  a00=7.8539816339744861e-01;
  a00=(a00*a02);
  a23=(a00*a03);
  a24=(a23*a07);
  a25=casadi_sq(a16);
  a26=casadi_sq(a11);
  a27=(a25+a26);
  a27=(a24*a27);
  a10=(a10+a27);
  if (res[0]!=0) res[0][33]=a10;
  a10=-7.1288067718055778e-02;
  a27=(a10*a16);
  a27=(a27*a03);
  a27=(a27*a20);
  a27=(a27*a07);
  a28=-4.4675469440295157e-01;
  a29=(a28*a19);
  a29=(a29*a03);
  a29=(a29*a20);
  a29=(a29*a07);
  a27=(a27+a29);
  if (res[0]!=0) res[0][34]=a27;
  a29=(a10*a11);
  a29=(a29*a03);
  a29=(a29*a20);
  a29=(a29*a07);
  a30=(a28*a14);
  a30=(a30*a03);
  a30=(a30*a20);
  a30=(a30*a07);
  a29=(a29+a30);
  if (res[0]!=0) res[0][35]=a29;
  a30=-7.8539816339744828e-01;
  a30=(a30*a02);
  a31=(a30*a14);
  a31=(a31*a03);
  a31=(a31*a07);
  if (res[0]!=0) res[0][36]=a31;
  a32=-7.8539816339744861e-01;
  a32=(a32*a02);
  a33=(a32*a11);
  a33=(a33*a03);
  a33=(a33*a07);
  if (res[0]!=0) res[0][37]=a33;
  a01=(a01*a19);
  a01=(a01*a03);
  a01=(a01*a07);
  if (res[0]!=0) res[0][38]=a01;
  a00=(a00*a16);
  a00=(a00*a03);
  a00=(a00*a07);
  if (res[0]!=0) res[0][39]=a00;
  if (res[0]!=0) res[0][40]=a12;
  if (res[0]!=0) res[0][41]=a09;
  if (res[0]!=0) res[0][42]=a13;
  if (res[0]!=0) res[0][43]=a27;
  a27=arg[1]? arg[1][15] : 0;
  a13=2.6179938779914941e-01;
  a13=(a13*a03);
  a12=(a02*a20);
  a13=(a13*a12);
  a13=(a13*a07);
  a27=(a27+a13);
  a13=4.9087385212340517e-02;
  a13=(a13*a02);
  a13=(a13*a03);
  a13=(a13*a05);
  a27=(a27+a13);
  a06=(a04*a06);
  a06=(a06*a07);
  a06=(a27+a06);
  a26=(a23*a26);
  a26=(a26*a07);
  a06=(a06+a26);
  if (res[0]!=0) res[0][44]=a06;
  a30=(a30*a19);
  a30=(a30*a14);
  a30=(a30*a03);
  a30=(a30*a07);
  a32=(a32*a16);
  a32=(a32*a11);
  a32=(a32*a03);
  a32=(a32*a07);
  a30=(a30+a32);
  if (res[0]!=0) res[0][45]=a30;
  if (res[0]!=0) res[0][46]=a09;
  if (res[0]!=0) res[0][47]=a09;
  a28=(a28*a03);
  a28=(a28*a20);
  a28=(a28*a07);
  if (res[0]!=0) res[0][48]=a28;
  a10=(a10*a03);
  a10=(a10*a20);
  a10=(a10*a07);
  if (res[0]!=0) res[0][49]=a10;
  if (res[0]!=0) res[0][50]=a17;
  if (res[0]!=0) res[0][51]=a18;
  if (res[0]!=0) res[0][52]=a09;
  if (res[0]!=0) res[0][53]=a29;
  if (res[0]!=0) res[0][54]=a30;
  a04=(a04*a15);
  a04=(a04*a07);
  a27=(a27+a04);
  a23=(a23*a25);
  a23=(a23*a07);
  a27=(a27+a23);
  if (res[0]!=0) res[0][55]=a27;
  a27=4.4675469440295157e-01;
  a27=(a27*a03);
  a27=(a27*a20);
  a27=(a27*a07);
  if (res[0]!=0) res[0][56]=a27;
  a23=7.1288067718055778e-02;
  a23=(a23*a03);
  a23=(a23*a20);
  a23=(a23*a07);
  if (res[0]!=0) res[0][57]=a23;
  if (res[0]!=0) res[0][58]=a09;
  if (res[0]!=0) res[0][59]=a09;
  if (res[0]!=0) res[0][60]=a09;
  if (res[0]!=0) res[0][61]=a21;
  if (res[0]!=0) res[0][62]=a09;
  if (res[0]!=0) res[0][63]=a31;
  if (res[0]!=0) res[0][64]=a09;
  if (res[0]!=0) res[0][65]=a27;
  if (res[0]!=0) res[0][66]=a08;
  if (res[0]!=0) res[0][67]=a09;
  if (res[0]!=0) res[0][68]=a09;
  if (res[0]!=0) res[0][69]=a09;
  if (res[0]!=0) res[0][70]=a09;
  if (res[0]!=0) res[0][71]=a22;
  if (res[0]!=0) res[0][72]=a09;
  if (res[0]!=0) res[0][73]=a33;
  if (res[0]!=0) res[0][74]=a09;
  if (res[0]!=0) res[0][75]=a23;
  if (res[0]!=0) res[0][76]=a09;
  if (res[0]!=0) res[0][77]=a24;
  if (res[0]!=0) res[0][78]=a09;
  if (res[0]!=0) res[0][79]=a09;
  if (res[0]!=0) res[0][80]=a09;
  if (res[0]!=0) res[0][81]=a09;
  if (res[0]!=0) res[0][82]=a21;
  if (res[0]!=0) res[0][83]=a01;
  if (res[0]!=0) res[0][84]=a28;
  if (res[0]!=0) res[0][85]=a09;
  if (res[0]!=0) res[0][86]=a09;
  if (res[0]!=0) res[0][87]=a09;
  if (res[0]!=0) res[0][88]=a08;
  if (res[0]!=0) res[0][89]=a09;
  if (res[0]!=0) res[0][90]=a09;
  if (res[0]!=0) res[0][91]=a09;
  if (res[0]!=0) res[0][92]=a22;
  if (res[0]!=0) res[0][93]=a00;
  if (res[0]!=0) res[0][94]=a10;
  if (res[0]!=0) res[0][95]=a09;
  if (res[0]!=0) res[0][96]=a09;
  if (res[0]!=0) res[0][97]=a09;
  if (res[0]!=0) res[0][98]=a09;
  if (res[0]!=0) res[0][99]=a24;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_f(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int mass_f_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void mass_f_release(int mem) {
}

CASADI_SYMBOL_EXPORT void mass_f_incref(void) {
}

CASADI_SYMBOL_EXPORT void mass_f_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int mass_f_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int mass_f_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real mass_f_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_f_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_f_name_out(casadi_int i) {
  switch (i) {
    case 0: return "M";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_f_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_f_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int mass_f_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_f_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* ode_jac:(t,q[4],qd[4],b[24],p[16],u[3])->(dqdd_dq[4x4],dqdd_dqd[4x4]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[4]? arg[4][1] : 0;
  a00=casadi_sq(a00);
  a01=casadi_sq(a00);
  a02=arg[4]? arg[4][2] : 0;
  a02=casadi_sq(a02);
  a03=casadi_sq(a02);
  a01=(a01-a03);
  a03=6.0683609279595496e-01;
  a04=arg[4]? arg[4][3] : 0;
  a03=(a03*a04);
  a05=arg[4]? arg[4][0] : 0;
  a06=casadi_sq(a05);
  a06=(a05*a06);
  a03=(a03/a06);
  a07=(a01*a03);
  a08=7.8539816339744828e-01;
  a08=(a08*a05);
  a09=arg[4]? arg[4][5] : 0;
  a10=(a08*a09);
  a00=(a00-a02);
  a02=(a10*a00);
  a11=arg[3]? arg[3][15] : 0;
  a12=casadi_sq(a11);
  a13=arg[3]? arg[3][17] : 0;
  a14=casadi_sq(a13);
  a14=(a12+a14);
  a15=(a02*a14);
  a15=(a07-a15);
  a16=(a00*a10);
  a15=(a15/a16);
  a15=(-a15);
  if (res[0]!=0) res[0][0]=a15;
  a15=0.;
  if (res[0]!=0) res[0][1]=a15;
  a17=arg[3]? arg[3][16] : 0;
  a13=(a13*a17);
  a18=(a02*a13);
  a19=arg[3]? arg[3][21] : 0;
  a08=(a08*a19);
  a08=(a09*a08);
  a08=(a00*a08);
  a08=(a18+a08);
  a08=(a08/a16);
  a08=(-a08);
  if (res[0]!=0) res[0][2]=a08;
  if (res[0]!=0) res[0][3]=a15;
  if (res[0]!=0) res[0][4]=a15;
  a08=2.3832849272206293e+01;
  a08=(a08*a04);
  a08=(a08/a06);
  a06=(a01*a08);
  a04=7.8539816339744861e-01;
  a04=(a04*a05);
  a20=(a04*a09);
  a21=(a20*a00);
  a14=(a21*a14);
  a14=(a06-a14);
  a22=(a00*a20);
  a14=(a14/a22);
  a14=(-a14);
  if (res[0]!=0) res[0][5]=a14;
  if (res[0]!=0) res[0][6]=a15;
  a13=(a21*a13);
  a04=(a04*a19);
  a04=(a09*a04);
  a04=(a00*a04);
  a04=(a13+a04);
  a04=(a04/a22);
  a04=(-a04);
  if (res[0]!=0) res[0][7]=a04;
  a04=-7.8539816339744828e-01;
  a04=(a04*a05);
  a04=(a04*a19);
  a04=(a09*a04);
  a04=(a00*a04);
  a18=(a18+a04);
  a18=(a18/a16);
  a18=(-a18);
  if (res[0]!=0) res[0][8]=a18;
  if (res[0]!=0) res[0][9]=a15;
  a17=casadi_sq(a17);
  a12=(a12+a17);
  a02=(a02*a12);
  a07=(a07-a02);
  a07=(a07/a16);
  a07=(-a07);
  if (res[0]!=0) res[0][10]=a07;
  if (res[0]!=0) res[0][11]=a15;
  if (res[0]!=0) res[0][12]=a15;
  a07=-7.8539816339744861e-01;
  a07=(a07*a05);
  a07=(a07*a19);
  a09=(a09*a07);
  a09=(a00*a09);
  a13=(a13+a09);
  a13=(a13/a22);
  a13=(-a13);
  if (res[0]!=0) res[0][13]=a13;
  if (res[0]!=0) res[0][14]=a15;
  a21=(a21*a12);
  a06=(a06-a21);
  a06=(a06/a22);
  a06=(-a06);
  if (res[0]!=0) res[0][15]=a06;
  a06=arg[4]? arg[4][6] : 0;
  a10=(a10*a06);
  a10=(a00*a10);
  a21=arg[4]? arg[4][7] : 0;
  a03=(a03*a21);
  a03=(a01*a03);
  a10=(a10+a03);
  a10=(a10/a16);
  a10=(-a10);
  if (res[1]!=0) res[1][0]=a10;
  if (res[1]!=0) res[1][1]=a15;
  a16=(2.*a11);
  a16=(-a16);
  if (res[1]!=0) res[1][2]=a16;
  if (res[1]!=0) res[1][3]=a15;
  if (res[1]!=0) res[1][4]=a15;
  a08=(a08*a21);
  a01=(a01*a08);
  a20=(a20*a06);
  a00=(a00*a20);
  a01=(a01+a00);
  a01=(a01/a22);
  a01=(-a01);
  if (res[1]!=0) res[1][5]=a01;
  if (res[1]!=0) res[1][6]=a15;
  if (res[1]!=0) res[1][7]=a16;
  a16=-2.;
  a16=(a16*a11);
  a16=(-a16);
  if (res[1]!=0) res[1][8]=a16;
  if (res[1]!=0) res[1][9]=a15;
  if (res[1]!=0) res[1][10]=a10;
  if (res[1]!=0) res[1][11]=a15;
  if (res[1]!=0) res[1][12]=a15;
  if (res[1]!=0) res[1][13]=a16;
  if (res[1]!=0) res[1][14]=a15;
  if (res[1]!=0) res[1][15]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int ode_jac(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int ode_jac_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void ode_jac_release(int mem) {
}

CASADI_SYMBOL_EXPORT void ode_jac_incref(void) {
}

CASADI_SYMBOL_EXPORT void ode_jac_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int ode_jac_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int ode_jac_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real ode_jac_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* ode_jac_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "qd";
    case 3: return "b";
    case 4: return "p";
    case 5: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* ode_jac_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dqdd_dq";
    case 1: return "dqdd_dqd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* ode_jac_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s3;
    case 5: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* ode_jac_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int ode_jac_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int ode_jac_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* mass:(q[11],p[16])->(M[10x10]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=1.;
  a01=arg[0]? arg[0][5] : 0;
  a02=casadi_sq(a01);
  a03=arg[0]? arg[0][6] : 0;
  a04=casadi_sq(a03);
  a05=(a02+a04);
  a05=(2.*a05);
  a05=(a00-a05);
  a06=arg[1]? arg[1][13] : 0;
  a07=7.8539816339744828e-01;
  a08=arg[1]? arg[1][0] : 0;
  a07=(a07*a08);
  a09=arg[1]? arg[1][5] : 0;
  a10=(a07*a09);
  a11=arg[1]? arg[1][1] : 0;
  a11=casadi_sq(a11);
  a12=arg[1]? arg[1][2] : 0;
  a12=casadi_sq(a12);
  a13=(a11-a12);
  a14=(a10*a13);
  a06=(a06+a14);
  a15=(a05*a06);
  a16=(a15*a05);
  a17=arg[0]? arg[0][4] : 0;
  a18=(a17*a01);
  a19=arg[0]? arg[0][3] : 0;
  a20=(a19*a03);
  a21=(a18-a20);
  a21=(2.*a21);
  a22=(a21*a06);
  a23=(a22*a21);
  a16=(a16+a23);
  a23=(a17*a03);
  a24=(a19*a01);
  a25=(a23+a24);
  a25=(2.*a25);
  a26=(a25*a06);
  a27=(a26*a25);
  a16=(a16+a27);
  if (res[0]!=0) res[0][0]=a16;
  a18=(a18+a20);
  a18=(2.*a18);
  a20=(a18*a06);
  a16=(a20*a05);
  a27=casadi_sq(a17);
  a04=(a27+a04);
  a04=(2.*a04);
  a04=(a00-a04);
  a28=(a04*a06);
  a29=(a28*a21);
  a16=(a16+a29);
  a01=(a01*a03);
  a19=(a19*a17);
  a17=(a01-a19);
  a17=(2.*a17);
  a03=(a17*a06);
  a29=(a03*a25);
  a16=(a16+a29);
  if (res[0]!=0) res[0][1]=a16;
  a23=(a23-a24);
  a23=(2.*a23);
  a24=(a23*a06);
  a16=(a24*a05);
  a01=(a01+a19);
  a01=(2.*a01);
  a19=(a01*a06);
  a29=(a19*a21);
  a16=(a16+a29);
  a27=(a27+a02);
  a27=(2.*a27);
  a00=(a00-a27);
  a06=(a00*a06);
  a27=(a06*a25);
  a16=(a16+a27);
  if (res[0]!=0) res[0][2]=a16;
  a16=-3.4081245505218649e-01;
  a16=(a16*a08);
  a27=arg[0]? arg[0][10] : 0;
  a02=(a16*a27);
  a02=(a02*a09);
  a02=(a02*a13);
  a29=-6.1496028714886497e-01;
  a29=(a29*a08);
  a30=arg[0]? arg[0][9] : 0;
  a31=(a29*a30);
  a31=(a31*a09);
  a31=(a31*a13);
  a02=(a02+a31);
  a31=(a02*a21);
  a32=3.4081245505218649e-01;
  a32=(a32*a08);
  a33=arg[0]? arg[0][8] : 0;
  a34=(a32*a33);
  a34=(a34*a09);
  a34=(a34*a13);
  a35=6.1496028714886497e-01;
  a35=(a35*a08);
  a36=arg[0]? arg[0][7] : 0;
  a37=(a35*a36);
  a37=(a37*a09);
  a37=(a37*a13);
  a34=(a34+a37);
  a37=(a34*a25);
  a31=(a31+a37);
  if (res[0]!=0) res[0][3]=a31;
  a31=(a32*a27);
  a31=(a31*a09);
  a31=(a31*a13);
  a37=(a35*a30);
  a37=(a37*a09);
  a37=(a37*a13);
  a31=(a31+a37);
  a37=(a31*a05);
  a38=-3.9269908169872414e-01;
  a38=(a38*a09);
  a39=casadi_sq(a08);
  a38=(a38*a39);
  a38=(a38*a13);
  a40=(a38*a25);
  a37=(a37+a40);
  if (res[0]!=0) res[0][4]=a37;
  a16=(a16*a33);
  a16=(a16*a09);
  a16=(a16*a13);
  a29=(a29*a36);
  a29=(a29*a09);
  a29=(a29*a13);
  a16=(a16+a29);
  a29=(a16*a05);
  a37=3.9269908169872414e-01;
  a37=(a37*a09);
  a37=(a37*a39);
  a37=(a37*a13);
  a40=(a37*a21);
  a29=(a29+a40);
  if (res[0]!=0) res[0][5]=a29;
  a35=(a35*a09);
  a35=(a35*a13);
  a29=(a35*a21);
  if (res[0]!=0) res[0][6]=a29;
  a32=(a32*a09);
  a32=(a32*a13);
  a29=(a32*a21);
  if (res[0]!=0) res[0][7]=a29;
  a29=(a35*a25);
  if (res[0]!=0) res[0][8]=a29;
  a29=(a32*a25);
  if (res[0]!=0) res[0][9]=a29;
  a29=(a15*a18);
  a40=(a22*a04);
  a29=(a29+a40);
  a40=(a26*a17);
  a29=(a29+a40);
  if (res[0]!=0) res[0][10]=a29;
  a29=(a20*a18);
  a40=(a28*a04);
  a29=(a29+a40);
  a40=(a03*a17);
  a29=(a29+a40);
  if (res[0]!=0) res[0][11]=a29;
  a29=(a24*a18);
  a40=(a19*a04);
  a29=(a29+a40);
  a40=(a06*a17);
  a29=(a29+a40);
  if (res[0]!=0) res[0][12]=a29;
  a29=(a02*a04);
  a40=(a34*a17);
  a29=(a29+a40);
  if (res[0]!=0) res[0][13]=a29;
  a29=(a31*a18);
  a40=(a38*a17);
  a29=(a29+a40);
  if (res[0]!=0) res[0][14]=a29;
  a29=(a16*a18);
  a40=(a37*a04);
  a29=(a29+a40);
  if (res[0]!=0) res[0][15]=a29;
  a29=(a35*a04);
  if (res[0]!=0) res[0][16]=a29;
  a29=(a32*a04);
  if (res[0]!=0) res[0][17]=a29;
  a29=(a35*a17);
  if (res[0]!=0) res[0][18]=a29;
  a29=(a32*a17);
  if (res[0]!=0) res[0][19]=a29;
  a15=(a15*a23);
  a22=(a22*a01);
  a15=(a15+a22);
  a26=(a26*a00);
  a15=(a15+a26);
  if (res[0]!=0) res[0][20]=a15;
  a20=(a20*a23);
  a28=(a28*a01);
  a20=(a20+a28);
  a03=(a03*a00);
  a20=(a20+a03);
  if (res[0]!=0) res[0][21]=a20;
  a24=(a24*a23);
  a19=(a19*a01);
  a24=(a24+a19);
  a06=(a06*a00);
  a24=(a24+a06);
  if (res[0]!=0) res[0][22]=a24;
  a24=(a02*a01);
  a06=(a34*a00);
  a24=(a24+a06);
  if (res[0]!=0) res[0][23]=a24;
  a24=(a31*a23);
  a06=(a38*a00);
  a24=(a24+a06);
  if (res[0]!=0) res[0][24]=a24;
  a24=(a16*a23);
  a06=(a37*a01);
  a24=(a24+a06);
  if (res[0]!=0) res[0][25]=a24;
  a24=(a35*a01);
  if (res[0]!=0) res[0][26]=a24;
  a24=(a32*a01);
  if (res[0]!=0) res[0][27]=a24;
  a24=(a35*a00);
  if (res[0]!=0) res[0][28]=a24;
  a24=(a32*a00);
  if (res[0]!=0) res[0][29]=a24;
  a24=(a21*a02);
  a06=(a25*a34);
  a24=(a24+a06);
  if (res[0]!=0) res[0][30]=a24;
  a24=(a04*a02);
  a06=(a17*a34);
  a24=(a24+a06);
  if (res[0]!=0) res[0][31]=a24;
  a02=(a01*a02);
  a34=(a00*a34);
  a02=(a02+a34);
  if (res[0]!=0) res[0][32]=a02;
  a02=arg[1]? arg[1][14] : 0;
  a34=9.8174770424681035e-02;
  a34=(a34*a08);
  a34=(a34*a09);
  a11=casadi_sq(a11);
  a12=casadi_sq(a12);
  a11=(a11-a12);
  a34=(a34*a11);
  a02=(a02+a34);
  a34=casadi_sq(a36);
  a12=casadi_sq(a30);
  a24=(a34+a12);
  a24=(a14*a24);
  a02=(a02+a24);
  a24=7.8539816339744861e-01;
  a24=(a24*a08);
  a06=(a24*a09);
  a19=(a06*a13);
  a20=casadi_sq(a33);
  a03=casadi_sq(a27);
  a28=(a20+a03);
  a28=(a19*a28);
  a02=(a02+a28);
  if (res[0]!=0) res[0][33]=a02;
  a02=-7.1288067718055778e-02;
  a28=(a02*a33);
  a28=(a28*a09);
  a28=(a28*a39);
  a28=(a28*a13);
  a15=-4.4675469440295157e-01;
  a26=(a15*a36);
  a26=(a26*a09);
  a26=(a26*a39);
  a26=(a26*a13);
  a28=(a28+a26);
  if (res[0]!=0) res[0][34]=a28;
  a26=(a02*a27);
  a26=(a26*a09);
  a26=(a26*a39);
  a26=(a26*a13);
  a22=(a15*a30);
  a22=(a22*a09);
  a22=(a22*a39);
  a22=(a22*a13);
  a26=(a26+a22);
  if (res[0]!=0) res[0][35]=a26;
  a22=-7.8539816339744828e-01;
  a22=(a22*a08);
  a29=(a22*a30);
  a29=(a29*a09);
  a29=(a29*a13);
  if (res[0]!=0) res[0][36]=a29;
  a40=-7.8539816339744861e-01;
  a40=(a40*a08);
  a41=(a40*a27);
  a41=(a41*a09);
  a41=(a41*a13);
  if (res[0]!=0) res[0][37]=a41;
  a07=(a07*a36);
  a07=(a07*a09);
  a07=(a07*a13);
  if (res[0]!=0) res[0][38]=a07;
  a24=(a24*a33);
  a24=(a24*a09);
  a24=(a24*a13);
  if (res[0]!=0) res[0][39]=a24;
  a42=(a05*a31);
  a43=(a25*a38);
  a42=(a42+a43);
  if (res[0]!=0) res[0][40]=a42;
  a42=(a18*a31);
  a43=(a17*a38);
  a42=(a42+a43);
  if (res[0]!=0) res[0][41]=a42;
  a31=(a23*a31);
  a38=(a00*a38);
  a31=(a31+a38);
  if (res[0]!=0) res[0][42]=a31;
  if (res[0]!=0) res[0][43]=a28;
  a28=arg[1]? arg[1][15] : 0;
  a31=2.6179938779914941e-01;
  a31=(a31*a09);
  a38=(a08*a39);
  a31=(a31*a38);
  a31=(a31*a13);
  a28=(a28+a31);
  a31=4.9087385212340517e-02;
  a31=(a31*a08);
  a31=(a31*a09);
  a31=(a31*a11);
  a28=(a28+a31);
  a12=(a10*a12);
  a12=(a12*a13);
  a12=(a28+a12);
  a03=(a06*a03);
  a03=(a03*a13);
  a12=(a12+a03);
  if (res[0]!=0) res[0][44]=a12;
  a22=(a22*a36);
  a22=(a22*a30);
  a22=(a22*a09);
  a22=(a22*a13);
  a40=(a40*a33);
  a40=(a40*a27);
  a40=(a40*a09);
  a40=(a40*a13);
  a22=(a22+a40);
  if (res[0]!=0) res[0][45]=a22;
  a40=0.;
  if (res[0]!=0) res[0][46]=a40;
  if (res[0]!=0) res[0][47]=a40;
  a15=(a15*a09);
  a15=(a15*a39);
  a15=(a15*a13);
  if (res[0]!=0) res[0][48]=a15;
  a02=(a02*a09);
  a02=(a02*a39);
  a02=(a02*a13);
  if (res[0]!=0) res[0][49]=a02;
  a05=(a05*a16);
  a27=(a21*a37);
  a05=(a05+a27);
  if (res[0]!=0) res[0][50]=a05;
  a18=(a18*a16);
  a05=(a04*a37);
  a18=(a18+a05);
  if (res[0]!=0) res[0][51]=a18;
  a23=(a23*a16);
  a37=(a01*a37);
  a23=(a23+a37);
  if (res[0]!=0) res[0][52]=a23;
  if (res[0]!=0) res[0][53]=a26;
  if (res[0]!=0) res[0][54]=a22;
  a10=(a10*a34);
  a10=(a10*a13);
  a28=(a28+a10);
  a06=(a06*a20);
  a06=(a06*a13);
  a28=(a28+a06);
  if (res[0]!=0) res[0][55]=a28;
  a28=4.4675469440295157e-01;
  a28=(a28*a09);
  a28=(a28*a39);
  a28=(a28*a13);
  if (res[0]!=0) res[0][56]=a28;
  a06=7.1288067718055778e-02;
  a06=(a06*a09);
  a06=(a06*a39);
  a06=(a06*a13);
  if (res[0]!=0) res[0][57]=a06;
  if (res[0]!=0) res[0][58]=a40;
  if (res[0]!=0) res[0][59]=a40;
  a13=(a21*a35);
  if (res[0]!=0) res[0][60]=a13;
  a13=(a04*a35);
  if (res[0]!=0) res[0][61]=a13;
  a13=(a01*a35);
  if (res[0]!=0) res[0][62]=a13;
  if (res[0]!=0) res[0][63]=a29;
  if (res[0]!=0) res[0][64]=a40;
  if (res[0]!=0) res[0][65]=a28;
  if (res[0]!=0) res[0][66]=a14;
  if (res[0]!=0) res[0][67]=a40;
  if (res[0]!=0) res[0][68]=a40;
  if (res[0]!=0) res[0][69]=a40;
  a21=(a21*a32);
  if (res[0]!=0) res[0][70]=a21;
  a04=(a04*a32);
  if (res[0]!=0) res[0][71]=a04;
  a01=(a01*a32);
  if (res[0]!=0) res[0][72]=a01;
  if (res[0]!=0) res[0][73]=a41;
  if (res[0]!=0) res[0][74]=a40;
  if (res[0]!=0) res[0][75]=a06;
  if (res[0]!=0) res[0][76]=a40;
  if (res[0]!=0) res[0][77]=a19;
  if (res[0]!=0) res[0][78]=a40;
  if (res[0]!=0) res[0][79]=a40;
  a06=(a25*a35);
  if (res[0]!=0) res[0][80]=a06;
  a06=(a17*a35);
  if (res[0]!=0) res[0][81]=a06;
  a35=(a00*a35);
  if (res[0]!=0) res[0][82]=a35;
  if (res[0]!=0) res[0][83]=a07;
  if (res[0]!=0) res[0][84]=a15;
  if (res[0]!=0) res[0][85]=a40;
  if (res[0]!=0) res[0][86]=a40;
  if (res[0]!=0) res[0][87]=a40;
  if (res[0]!=0) res[0][88]=a14;
  if (res[0]!=0) res[0][89]=a40;
  a25=(a25*a32);
  if (res[0]!=0) res[0][90]=a25;
  a17=(a17*a32);
  if (res[0]!=0) res[0][91]=a17;
  a00=(a00*a32);
  if (res[0]!=0) res[0][92]=a00;
  if (res[0]!=0) res[0][93]=a24;
  if (res[0]!=0) res[0][94]=a02;
  if (res[0]!=0) res[0][95]=a40;
  if (res[0]!=0) res[0][96]=a40;
  if (res[0]!=0) res[0][97]=a40;
  if (res[0]!=0) res[0][98]=a40;
  if (res[0]!=0) res[0][99]=a19;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int mass_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void mass_release(int mem) {
}

CASADI_SYMBOL_EXPORT void mass_incref(void) {
}

CASADI_SYMBOL_EXPORT void mass_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int mass_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int mass_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real mass_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_name_out(casadi_int i) {
  switch (i) {
    case 0: return "M";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int mass_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* mass_jac_q:(q[11],p[16])->(dM_dq[100x11,268nz]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108;
  a000=arg[0]? arg[0][4] : 0;
  a001=arg[0]? arg[0][5] : 0;
  a002=(a000*a001);
  a003=arg[0]? arg[0][3] : 0;
  a004=arg[0]? arg[0][6] : 0;
  a005=(a003*a004);
  a006=(a002-a005);
  a006=(2.*a006);
  a007=arg[1]? arg[1][13] : 0;
  a008=7.8539816339744828e-01;
  a009=arg[1]? arg[1][0] : 0;
  a008=(a008*a009);
  a010=arg[1]? arg[1][5] : 0;
  a011=(a008*a010);
  a012=arg[1]? arg[1][1] : 0;
  a012=casadi_sq(a012);
  a013=arg[1]? arg[1][2] : 0;
  a013=casadi_sq(a013);
  a012=(a012-a013);
  a013=(a011*a012);
  a007=(a007+a013);
  a014=(-a004);
  a014=(2.*a014);
  a015=(a007*a014);
  a016=(a006*a015);
  a017=(a006*a007);
  a018=(a017*a014);
  a016=(a016+a018);
  a018=(a000*a004);
  a019=(a003*a001);
  a020=(a018+a019);
  a020=(2.*a020);
  a021=(2.*a001);
  a022=(a007*a021);
  a023=(a020*a022);
  a024=(a020*a007);
  a025=(a024*a021);
  a026=(a023+a025);
  a016=(a016+a026);
  if (res[0]!=0) res[0][0]=a016;
  a016=1.;
  a026=casadi_sq(a001);
  a027=casadi_sq(a004);
  a028=(a026+a027);
  a028=(2.*a028);
  a028=(a016-a028);
  a029=(2.*a004);
  a030=(a007*a029);
  a031=(a028*a030);
  a032=casadi_sq(a000);
  a027=(a032+a027);
  a027=(2.*a027);
  a027=(a016-a027);
  a033=(a027*a007);
  a034=(a033*a014);
  a034=(a031+a034);
  a035=(-a000);
  a035=(2.*a035);
  a036=(a007*a035);
  a037=(a020*a036);
  a038=(a001*a004);
  a039=(a003*a000);
  a040=(a038-a039);
  a040=(2.*a040);
  a041=(a040*a007);
  a042=(a041*a021);
  a037=(a037+a042);
  a034=(a034+a037);
  if (res[0]!=0) res[0][1]=a034;
  a034=(-a001);
  a034=(2.*a034);
  a037=(a007*a034);
  a043=(a028*a037);
  a044=(2.*a000);
  a045=(a007*a044);
  a046=(a006*a045);
  a038=(a038+a039);
  a038=(2.*a038);
  a039=(a038*a007);
  a047=(a039*a014);
  a047=(a046+a047);
  a043=(a043+a047);
  a032=(a032+a026);
  a032=(2.*a032);
  a016=(a016-a032);
  a032=(a016*a007);
  a026=(a032*a021);
  a043=(a043+a026);
  if (res[0]!=0) res[0][2]=a043;
  a043=-3.4081245505218649e-01;
  a043=(a043*a009);
  a047=arg[0]? arg[0][10] : 0;
  a048=(a043*a047);
  a048=(a048*a010);
  a048=(a048*a012);
  a049=-6.1496028714886497e-01;
  a049=(a049*a009);
  a050=arg[0]? arg[0][9] : 0;
  a051=(a049*a050);
  a051=(a051*a010);
  a051=(a051*a012);
  a048=(a048+a051);
  a051=(a048*a014);
  a052=3.4081245505218649e-01;
  a052=(a052*a009);
  a053=arg[0]? arg[0][8] : 0;
  a054=(a052*a053);
  a054=(a054*a010);
  a054=(a054*a012);
  a055=6.1496028714886497e-01;
  a055=(a055*a009);
  a056=arg[0]? arg[0][7] : 0;
  a057=(a055*a056);
  a057=(a057*a010);
  a057=(a057*a012);
  a054=(a054+a057);
  a057=(a054*a021);
  a051=(a051+a057);
  if (res[0]!=0) res[0][3]=a051;
  a058=-3.9269908169872414e-01;
  a058=(a058*a010);
  a059=casadi_sq(a009);
  a058=(a058*a059);
  a058=(a058*a012);
  a060=(a058*a021);
  if (res[0]!=0) res[0][4]=a060;
  a061=3.9269908169872414e-01;
  a061=(a061*a010);
  a061=(a061*a059);
  a061=(a061*a012);
  a062=(a061*a014);
  if (res[0]!=0) res[0][5]=a062;
  a063=(a055*a010);
  a063=(a063*a012);
  a064=(a063*a014);
  if (res[0]!=0) res[0][6]=a064;
  a065=(a052*a010);
  a065=(a065*a012);
  a014=(a065*a014);
  if (res[0]!=0) res[0][7]=a014;
  a066=(a063*a021);
  if (res[0]!=0) res[0][8]=a066;
  a067=(a065*a021);
  if (res[0]!=0) res[0][9]=a067;
  a068=(a028*a007);
  a069=(a068*a029);
  a070=(a027*a015);
  a070=(a069+a070);
  a071=(a040*a022);
  a072=(a024*a035);
  a072=(a071+a072);
  a070=(a070+a072);
  if (res[0]!=0) res[0][10]=a070;
  a002=(a002+a005);
  a002=(2.*a002);
  a005=(a002*a030);
  a070=(a002*a007);
  a072=(a070*a029);
  a073=(a005+a072);
  a074=(a040*a036);
  a075=(a041*a035);
  a074=(a074+a075);
  a073=(a073+a074);
  if (res[0]!=0) res[0][11]=a073;
  a073=(a002*a037);
  a018=(a018-a019);
  a018=(2.*a018);
  a019=(a018*a007);
  a074=(a019*a029);
  a073=(a073+a074);
  a075=(a027*a045);
  a073=(a073+a075);
  a076=(a032*a035);
  a073=(a073+a076);
  if (res[0]!=0) res[0][12]=a073;
  a073=(a054*a035);
  if (res[0]!=0) res[0][13]=a073;
  a076=(a052*a047);
  a076=(a076*a010);
  a076=(a076*a012);
  a077=(a055*a050);
  a077=(a077*a010);
  a077=(a077*a012);
  a076=(a076+a077);
  a077=(a076*a029);
  a078=(a058*a035);
  a078=(a077+a078);
  if (res[0]!=0) res[0][14]=a078;
  a079=(a043*a053);
  a079=(a079*a010);
  a079=(a079*a012);
  a080=(a049*a056);
  a080=(a080*a010);
  a080=(a080*a012);
  a079=(a079+a080);
  a080=(a079*a029);
  if (res[0]!=0) res[0][15]=a080;
  a081=(a063*a035);
  if (res[0]!=0) res[0][16]=a081;
  a035=(a065*a035);
  if (res[0]!=0) res[0][17]=a035;
  a082=(a068*a034);
  a015=(a038*a015);
  a083=(a017*a044);
  a015=(a015+a083);
  a082=(a082+a015);
  a015=(a016*a022);
  a082=(a082+a015);
  if (res[0]!=0) res[0][18]=a082;
  a082=(a018*a030);
  a084=(a070*a034);
  a084=(a082+a084);
  a085=(a033*a044);
  a084=(a084+a085);
  a036=(a016*a036);
  a084=(a084+a036);
  if (res[0]!=0) res[0][19]=a084;
  a037=(a018*a037);
  a084=(a019*a034);
  a037=(a037+a084);
  a084=(a038*a045);
  a036=(a039*a044);
  a086=(a084+a036);
  a037=(a037+a086);
  if (res[0]!=0) res[0][20]=a037;
  a037=(a048*a044);
  if (res[0]!=0) res[0][21]=a037;
  a086=(a076*a034);
  if (res[0]!=0) res[0][22]=a086;
  a034=(a079*a034);
  a087=(a061*a044);
  a034=(a034+a087);
  if (res[0]!=0) res[0][23]=a034;
  a088=(a063*a044);
  if (res[0]!=0) res[0][24]=a088;
  a089=(a065*a044);
  if (res[0]!=0) res[0][25]=a089;
  if (res[0]!=0) res[0][26]=a051;
  if (res[0]!=0) res[0][27]=a073;
  if (res[0]!=0) res[0][28]=a037;
  if (res[0]!=0) res[0][29]=a060;
  if (res[0]!=0) res[0][30]=a078;
  if (res[0]!=0) res[0][31]=a086;
  if (res[0]!=0) res[0][32]=a062;
  if (res[0]!=0) res[0][33]=a080;
  if (res[0]!=0) res[0][34]=a034;
  if (res[0]!=0) res[0][35]=a064;
  if (res[0]!=0) res[0][36]=a088;
  if (res[0]!=0) res[0][37]=a014;
  if (res[0]!=0) res[0][38]=a089;
  if (res[0]!=0) res[0][39]=a066;
  if (res[0]!=0) res[0][40]=a081;
  if (res[0]!=0) res[0][41]=a067;
  if (res[0]!=0) res[0][42]=a035;
  a035=(a006*a022);
  a081=(a017*a021);
  a014=(a035+a081);
  a064=(a020*a030);
  a034=(a024*a029);
  a062=(a064+a034);
  a014=(a014+a062);
  if (res[0]!=0) res[0][43]=a014;
  a014=(a028*a022);
  a062=(a033*a021);
  a086=4.;
  a000=(a086*a000);
  a078=(a007*a000);
  a073=(a006*a078);
  a073=(a062-a073);
  a014=(a014+a073);
  a073=(-a003);
  a073=(2.*a073);
  a051=(a007*a073);
  a090=(a020*a051);
  a091=(a041*a029);
  a090=(a090+a091);
  a014=(a014+a090);
  if (res[0]!=0) res[0][44]=a014;
  a003=(2.*a003);
  a014=(a007*a003);
  a090=(a006*a014);
  a092=(a039*a021);
  a090=(a090+a092);
  a031=(a031+a090);
  a090=(a032*a029);
  a093=(a020*a078);
  a093=(a090-a093);
  a031=(a031+a093);
  if (res[0]!=0) res[0][45]=a031;
  a031=(a048*a021);
  a093=(a054*a029);
  a094=(a031+a093);
  if (res[0]!=0) res[0][46]=a094;
  a095=(a058*a029);
  if (res[0]!=0) res[0][47]=a095;
  a096=(a061*a021);
  if (res[0]!=0) res[0][48]=a096;
  if (res[0]!=0) res[0][49]=a066;
  if (res[0]!=0) res[0][50]=a067;
  a097=(a063*a029);
  if (res[0]!=0) res[0][51]=a097;
  a098=(a065*a029);
  if (res[0]!=0) res[0][52]=a098;
  a099=(a068*a021);
  a100=(a027*a022);
  a101=(a017*a000);
  a101=(a100-a101);
  a099=(a099+a101);
  a101=(a040*a030);
  a102=(a024*a073);
  a102=(a101+a102);
  a099=(a099+a102);
  if (res[0]!=0) res[0][53]=a099;
  a099=(a002*a022);
  a102=(a070*a021);
  a099=(a099+a102);
  a102=(a027*a078);
  a103=(a033*a000);
  a102=(a102+a103);
  a099=(a099-a102);
  a102=(a040*a051);
  a103=(a041*a073);
  a102=(a102+a103);
  a099=(a099+a102);
  if (res[0]!=0) res[0][54]=a099;
  a099=(a019*a021);
  a005=(a005+a099);
  a099=(a027*a014);
  a102=(a039*a000);
  a099=(a099-a102);
  a005=(a005+a099);
  a099=(a032*a073);
  a102=(a040*a078);
  a099=(a099-a102);
  a005=(a005+a099);
  if (res[0]!=0) res[0][55]=a005;
  a005=(a054*a073);
  a099=(a048*a000);
  a005=(a005-a099);
  if (res[0]!=0) res[0][56]=a005;
  a099=(a076*a021);
  a102=(a058*a073);
  a099=(a099+a102);
  if (res[0]!=0) res[0][57]=a099;
  a021=(a079*a021);
  a102=(a061*a000);
  a021=(a021-a102);
  if (res[0]!=0) res[0][58]=a021;
  a102=(a063*a000);
  a102=(-a102);
  if (res[0]!=0) res[0][59]=a102;
  a103=(a065*a000);
  a103=(-a103);
  if (res[0]!=0) res[0][60]=a103;
  a104=(a063*a073);
  if (res[0]!=0) res[0][61]=a104;
  a105=(a065*a073);
  if (res[0]!=0) res[0][62]=a105;
  a106=(a038*a022);
  a107=(a017*a003);
  a107=(a106+a107);
  a069=(a069+a107);
  a107=(a016*a030);
  a108=(a024*a000);
  a108=(a107-a108);
  a069=(a069+a108);
  if (res[0]!=0) res[0][63]=a069;
  a022=(a018*a022);
  a022=(a022+a072);
  a072=(a033*a003);
  a069=(a038*a078);
  a072=(a072-a069);
  a022=(a022+a072);
  a072=(a016*a051);
  a069=(a041*a000);
  a072=(a072-a069);
  a022=(a022+a072);
  if (res[0]!=0) res[0][64]=a022;
  a082=(a082+a074);
  a074=(a038*a014);
  a022=(a039*a003);
  a074=(a074+a022);
  a082=(a082+a074);
  a078=(a016*a078);
  a074=(a032*a000);
  a078=(a078+a074);
  a082=(a082-a078);
  if (res[0]!=0) res[0][65]=a082;
  a082=(a048*a003);
  a078=(a054*a000);
  a082=(a082-a078);
  if (res[0]!=0) res[0][66]=a082;
  a000=(a058*a000);
  a077=(a077-a000);
  if (res[0]!=0) res[0][67]=a077;
  a000=(a061*a003);
  a080=(a080+a000);
  if (res[0]!=0) res[0][68]=a080;
  a000=(a063*a003);
  if (res[0]!=0) res[0][69]=a000;
  a078=(a065*a003);
  if (res[0]!=0) res[0][70]=a078;
  if (res[0]!=0) res[0][71]=a102;
  if (res[0]!=0) res[0][72]=a103;
  if (res[0]!=0) res[0][73]=a094;
  if (res[0]!=0) res[0][74]=a005;
  if (res[0]!=0) res[0][75]=a082;
  if (res[0]!=0) res[0][76]=a095;
  if (res[0]!=0) res[0][77]=a099;
  if (res[0]!=0) res[0][78]=a077;
  if (res[0]!=0) res[0][79]=a096;
  if (res[0]!=0) res[0][80]=a021;
  if (res[0]!=0) res[0][81]=a080;
  if (res[0]!=0) res[0][82]=a066;
  if (res[0]!=0) res[0][83]=a102;
  if (res[0]!=0) res[0][84]=a000;
  if (res[0]!=0) res[0][85]=a067;
  if (res[0]!=0) res[0][86]=a103;
  if (res[0]!=0) res[0][87]=a078;
  if (res[0]!=0) res[0][88]=a097;
  if (res[0]!=0) res[0][89]=a104;
  if (res[0]!=0) res[0][90]=a102;
  if (res[0]!=0) res[0][91]=a098;
  if (res[0]!=0) res[0][92]=a105;
  if (res[0]!=0) res[0][93]=a103;
  a046=(a046+a083);
  a001=(a086*a001);
  a083=(a007*a001);
  a103=(a028*a083);
  a102=(a068*a001);
  a103=(a103+a102);
  a046=(a046-a103);
  a103=(a020*a014);
  a102=(a024*a003);
  a103=(a103+a102);
  a046=(a046+a103);
  if (res[0]!=0) res[0][94]=a046;
  a046=(a028*a045);
  a103=(a070*a001);
  a103=(a046-a103);
  a103=(a103+a085);
  a085=(a041*a003);
  a064=(a064+a085);
  a103=(a103+a064);
  if (res[0]!=0) res[0][95]=a103;
  a103=(a028*a051);
  a064=(a019*a001);
  a103=(a103-a064);
  a064=(a006*a030);
  a064=(a064+a036);
  a103=(a103+a064);
  a064=(a032*a003);
  a036=(a020*a083);
  a064=(a064-a036);
  a103=(a103+a064);
  if (res[0]!=0) res[0][96]=a103;
  a103=(a054*a003);
  a037=(a037+a103);
  if (res[0]!=0) res[0][97]=a037;
  a103=(a058*a003);
  a064=(a076*a001);
  a103=(a103-a064);
  if (res[0]!=0) res[0][98]=a103;
  a064=(a079*a001);
  a087=(a087-a064);
  if (res[0]!=0) res[0][99]=a087;
  if (res[0]!=0) res[0][100]=a088;
  if (res[0]!=0) res[0][101]=a089;
  if (res[0]!=0) res[0][102]=a000;
  if (res[0]!=0) res[0][103]=a078;
  a064=(a068*a044);
  a036=(a002*a083);
  a036=(a064-a036);
  a036=(a036+a075);
  a075=(a040*a014);
  a075=(a075+a034);
  a036=(a036+a075);
  if (res[0]!=0) res[0][104]=a036;
  a036=(a002*a045);
  a075=(a070*a044);
  a034=(a036+a075);
  a101=(a101+a091);
  a034=(a034+a101);
  if (res[0]!=0) res[0][105]=a034;
  a034=(a002*a051);
  a101=(a019*a044);
  a034=(a034+a101);
  a091=(a027*a030);
  a034=(a034+a091);
  a091=(a040*a083);
  a090=(a090-a091);
  a034=(a034+a090);
  if (res[0]!=0) res[0][106]=a034;
  if (res[0]!=0) res[0][107]=a093;
  a034=(a076*a044);
  a095=(a034+a095);
  if (res[0]!=0) res[0][108]=a095;
  a090=(a079*a044);
  if (res[0]!=0) res[0][109]=a090;
  if (res[0]!=0) res[0][110]=a097;
  if (res[0]!=0) res[0][111]=a098;
  a091=(a068*a073);
  a085=(a018*a083);
  a091=(a091-a085);
  a085=(a017*a029);
  a084=(a084+a085);
  a091=(a091+a084);
  a084=(a016*a014);
  a085=(a024*a001);
  a084=(a084-a085);
  a091=(a091+a084);
  if (res[0]!=0) res[0][112]=a091;
  a091=(a018*a045);
  a084=(a070*a073);
  a084=(a091+a084);
  a085=(a033*a029);
  a084=(a084+a085);
  a085=(a041*a001);
  a107=(a107-a085);
  a084=(a084+a107);
  if (res[0]!=0) res[0][113]=a084;
  a084=(a018*a051);
  a107=(a019*a073);
  a084=(a084+a107);
  a030=(a038*a030);
  a107=(a039*a029);
  a030=(a030+a107);
  a084=(a084+a030);
  a083=(a016*a083);
  a030=(a032*a001);
  a083=(a083+a030);
  a084=(a084-a083);
  if (res[0]!=0) res[0][114]=a084;
  a084=(a048*a029);
  a083=(a054*a001);
  a084=(a084-a083);
  if (res[0]!=0) res[0][115]=a084;
  a083=(a076*a073);
  a030=(a058*a001);
  a083=(a083-a030);
  if (res[0]!=0) res[0][116]=a083;
  a030=(a079*a073);
  a029=(a061*a029);
  a030=(a030+a029);
  if (res[0]!=0) res[0][117]=a030;
  if (res[0]!=0) res[0][118]=a097;
  if (res[0]!=0) res[0][119]=a098;
  a029=(a063*a001);
  a029=(-a029);
  if (res[0]!=0) res[0][120]=a029;
  a001=(a065*a001);
  a001=(-a001);
  if (res[0]!=0) res[0][121]=a001;
  if (res[0]!=0) res[0][122]=a037;
  if (res[0]!=0) res[0][123]=a093;
  if (res[0]!=0) res[0][124]=a084;
  if (res[0]!=0) res[0][125]=a103;
  if (res[0]!=0) res[0][126]=a095;
  if (res[0]!=0) res[0][127]=a083;
  if (res[0]!=0) res[0][128]=a087;
  if (res[0]!=0) res[0][129]=a090;
  if (res[0]!=0) res[0][130]=a030;
  if (res[0]!=0) res[0][131]=a088;
  if (res[0]!=0) res[0][132]=a097;
  if (res[0]!=0) res[0][133]=a089;
  if (res[0]!=0) res[0][134]=a098;
  if (res[0]!=0) res[0][135]=a000;
  if (res[0]!=0) res[0][136]=a097;
  if (res[0]!=0) res[0][137]=a029;
  if (res[0]!=0) res[0][138]=a078;
  if (res[0]!=0) res[0][139]=a098;
  if (res[0]!=0) res[0][140]=a001;
  a001=(a006*a051);
  a098=(a017*a073);
  a001=(a001+a098);
  a086=(a086*a004);
  a007=(a007*a086);
  a004=(a028*a007);
  a098=(a068*a086);
  a004=(a004+a098);
  a001=(a001-a004);
  a004=(a020*a045);
  a024=(a024*a044);
  a004=(a004+a024);
  a001=(a001+a004);
  if (res[0]!=0) res[0][141]=a001;
  a001=(a028*a014);
  a004=(a070*a086);
  a001=(a001-a004);
  a004=(a033*a073);
  a024=(a006*a007);
  a004=(a004-a024);
  a001=(a001+a004);
  a041=(a041*a044);
  a023=(a023+a041);
  a001=(a001+a023);
  if (res[0]!=0) res[0][142]=a001;
  a001=(a019*a086);
  a046=(a046-a001);
  a001=(a039*a073);
  a035=(a035+a001);
  a046=(a046+a035);
  a032=(a032*a044);
  a046=(a046+a032);
  if (res[0]!=0) res[0][143]=a046;
  a046=(a048*a073);
  a054=(a054*a044);
  a046=(a046+a054);
  if (res[0]!=0) res[0][144]=a046;
  a058=(a058*a044);
  a044=(a076*a086);
  a058=(a058-a044);
  if (res[0]!=0) res[0][145]=a058;
  a073=(a061*a073);
  a044=(a079*a086);
  a073=(a073-a044);
  if (res[0]!=0) res[0][146]=a073;
  if (res[0]!=0) res[0][147]=a104;
  if (res[0]!=0) res[0][148]=a105;
  if (res[0]!=0) res[0][149]=a088;
  if (res[0]!=0) res[0][150]=a089;
  a068=(a068*a003);
  a044=(a002*a007);
  a068=(a068-a044);
  a044=(a027*a051);
  a017=(a017*a086);
  a044=(a044-a017);
  a068=(a068+a044);
  a044=(a040*a045);
  a044=(a044+a025);
  a068=(a068+a044);
  if (res[0]!=0) res[0][151]=a068;
  a068=(a002*a014);
  a070=(a070*a003);
  a068=(a068+a070);
  a070=(a027*a007);
  a033=(a033*a086);
  a070=(a070+a033);
  a068=(a068-a070);
  a071=(a071+a042);
  a068=(a068+a071);
  if (res[0]!=0) res[0][152]=a068;
  a019=(a019*a003);
  a036=(a036+a019);
  a039=(a039*a086);
  a100=(a100-a039);
  a036=(a036+a100);
  a036=(a036+a026);
  if (res[0]!=0) res[0][153]=a036;
  a048=(a048*a086);
  a057=(a057-a048);
  if (res[0]!=0) res[0][154]=a057;
  a076=(a076*a003);
  a076=(a076+a060);
  if (res[0]!=0) res[0][155]=a076;
  a079=(a079*a003);
  a061=(a061*a086);
  a079=(a079-a061);
  if (res[0]!=0) res[0][156]=a079;
  a063=(a063*a086);
  a063=(-a063);
  if (res[0]!=0) res[0][157]=a063;
  a065=(a065*a086);
  a065=(-a065);
  if (res[0]!=0) res[0][158]=a065;
  if (res[0]!=0) res[0][159]=a066;
  if (res[0]!=0) res[0][160]=a067;
  a086=(a018*a007);
  a064=(a064-a086);
  a051=(a038*a051);
  a051=(a051+a081);
  a064=(a064+a051);
  a045=(a016*a045);
  a064=(a064+a045);
  if (res[0]!=0) res[0][161]=a064;
  a014=(a018*a014);
  a014=(a014+a075);
  a007=(a038*a007);
  a062=(a062-a007);
  a014=(a014+a062);
  a014=(a014+a015);
  if (res[0]!=0) res[0][162]=a014;
  a091=(a091+a101);
  a106=(a106+a092);
  a091=(a091+a106);
  if (res[0]!=0) res[0][163]=a091;
  if (res[0]!=0) res[0][164]=a031;
  if (res[0]!=0) res[0][165]=a034;
  a090=(a090+a096);
  if (res[0]!=0) res[0][166]=a090;
  if (res[0]!=0) res[0][167]=a066;
  if (res[0]!=0) res[0][168]=a067;
  if (res[0]!=0) res[0][169]=a046;
  if (res[0]!=0) res[0][170]=a057;
  if (res[0]!=0) res[0][171]=a031;
  if (res[0]!=0) res[0][172]=a058;
  if (res[0]!=0) res[0][173]=a076;
  if (res[0]!=0) res[0][174]=a034;
  if (res[0]!=0) res[0][175]=a073;
  if (res[0]!=0) res[0][176]=a079;
  if (res[0]!=0) res[0][177]=a090;
  if (res[0]!=0) res[0][178]=a104;
  if (res[0]!=0) res[0][179]=a063;
  if (res[0]!=0) res[0][180]=a066;
  if (res[0]!=0) res[0][181]=a105;
  if (res[0]!=0) res[0][182]=a065;
  if (res[0]!=0) res[0][183]=a067;
  if (res[0]!=0) res[0][184]=a088;
  if (res[0]!=0) res[0][185]=a066;
  if (res[0]!=0) res[0][186]=a089;
  if (res[0]!=0) res[0][187]=a067;
  a055=(a010*a055);
  a055=(a012*a055);
  a067=(a020*a055);
  if (res[0]!=0) res[0][188]=a067;
  a049=(a010*a049);
  a049=(a012*a049);
  a089=(a028*a049);
  if (res[0]!=0) res[0][189]=a089;
  a066=(a040*a055);
  if (res[0]!=0) res[0][190]=a066;
  a088=(a002*a049);
  if (res[0]!=0) res[0][191]=a088;
  a065=(a016*a055);
  if (res[0]!=0) res[0][192]=a065;
  a105=(a018*a049);
  if (res[0]!=0) res[0][193]=a105;
  if (res[0]!=0) res[0][194]=a067;
  if (res[0]!=0) res[0][195]=a066;
  if (res[0]!=0) res[0][196]=a065;
  a065=(2.*a056);
  a066=(a013*a065);
  if (res[0]!=0) res[0][197]=a066;
  a066=-4.4675469440295157e-01;
  a066=(a066*a010);
  a066=(a059*a066);
  a066=(a012*a066);
  if (res[0]!=0) res[0][198]=a066;
  a008=(a010*a008);
  a008=(a012*a008);
  if (res[0]!=0) res[0][199]=a008;
  if (res[0]!=0) res[0][200]=a066;
  a067=-7.8539816339744828e-01;
  a067=(a067*a009);
  a063=(a050*a067);
  a063=(a010*a063);
  a063=(a012*a063);
  if (res[0]!=0) res[0][201]=a063;
  if (res[0]!=0) res[0][202]=a089;
  if (res[0]!=0) res[0][203]=a088;
  if (res[0]!=0) res[0][204]=a105;
  if (res[0]!=0) res[0][205]=a063;
  a065=(a011*a065);
  a065=(a012*a065);
  if (res[0]!=0) res[0][206]=a065;
  if (res[0]!=0) res[0][207]=a008;
  a052=(a010*a052);
  a052=(a012*a052);
  a020=(a020*a052);
  if (res[0]!=0) res[0][208]=a020;
  a043=(a010*a043);
  a043=(a012*a043);
  a008=(a028*a043);
  if (res[0]!=0) res[0][209]=a008;
  a040=(a040*a052);
  if (res[0]!=0) res[0][210]=a040;
  a065=(a002*a043);
  if (res[0]!=0) res[0][211]=a065;
  a016=(a016*a052);
  if (res[0]!=0) res[0][212]=a016;
  a063=(a018*a043);
  if (res[0]!=0) res[0][213]=a063;
  if (res[0]!=0) res[0][214]=a020;
  if (res[0]!=0) res[0][215]=a040;
  if (res[0]!=0) res[0][216]=a016;
  a016=7.8539816339744861e-01;
  a016=(a016*a009);
  a040=(a016*a010);
  a020=(a040*a012);
  a105=(2.*a053);
  a088=(a020*a105);
  if (res[0]!=0) res[0][217]=a088;
  a088=-7.1288067718055778e-02;
  a088=(a088*a010);
  a059=(a059*a088);
  a059=(a012*a059);
  if (res[0]!=0) res[0][218]=a059;
  a016=(a010*a016);
  a016=(a012*a016);
  if (res[0]!=0) res[0][219]=a016;
  if (res[0]!=0) res[0][220]=a059;
  a088=-7.8539816339744861e-01;
  a088=(a088*a009);
  a009=(a047*a088);
  a009=(a010*a009);
  a009=(a012*a009);
  if (res[0]!=0) res[0][221]=a009;
  if (res[0]!=0) res[0][222]=a008;
  if (res[0]!=0) res[0][223]=a065;
  if (res[0]!=0) res[0][224]=a063;
  if (res[0]!=0) res[0][225]=a009;
  a105=(a040*a105);
  a105=(a012*a105);
  if (res[0]!=0) res[0][226]=a105;
  if (res[0]!=0) res[0][227]=a016;
  a016=(a006*a049);
  if (res[0]!=0) res[0][228]=a016;
  a105=(a028*a055);
  if (res[0]!=0) res[0][229]=a105;
  a009=(a027*a049);
  if (res[0]!=0) res[0][230]=a009;
  a063=(a002*a055);
  if (res[0]!=0) res[0][231]=a063;
  a049=(a038*a049);
  if (res[0]!=0) res[0][232]=a049;
  a055=(a018*a055);
  if (res[0]!=0) res[0][233]=a055;
  if (res[0]!=0) res[0][234]=a016;
  if (res[0]!=0) res[0][235]=a009;
  if (res[0]!=0) res[0][236]=a049;
  a050=(2.*a050);
  a013=(a013*a050);
  if (res[0]!=0) res[0][237]=a013;
  if (res[0]!=0) res[0][238]=a066;
  a013=(a010*a067);
  a013=(a012*a013);
  if (res[0]!=0) res[0][239]=a013;
  if (res[0]!=0) res[0][240]=a105;
  if (res[0]!=0) res[0][241]=a063;
  if (res[0]!=0) res[0][242]=a055;
  a011=(a011*a050);
  a011=(a012*a011);
  if (res[0]!=0) res[0][243]=a011;
  a067=(a067*a056);
  a067=(a010*a067);
  a067=(a012*a067);
  if (res[0]!=0) res[0][244]=a067;
  if (res[0]!=0) res[0][245]=a066;
  if (res[0]!=0) res[0][246]=a067;
  if (res[0]!=0) res[0][247]=a013;
  a006=(a006*a043);
  if (res[0]!=0) res[0][248]=a006;
  a028=(a028*a052);
  if (res[0]!=0) res[0][249]=a028;
  a027=(a027*a043);
  if (res[0]!=0) res[0][250]=a027;
  a002=(a002*a052);
  if (res[0]!=0) res[0][251]=a002;
  a038=(a038*a043);
  if (res[0]!=0) res[0][252]=a038;
  a018=(a018*a052);
  if (res[0]!=0) res[0][253]=a018;
  if (res[0]!=0) res[0][254]=a006;
  if (res[0]!=0) res[0][255]=a027;
  if (res[0]!=0) res[0][256]=a038;
  a047=(2.*a047);
  a020=(a020*a047);
  if (res[0]!=0) res[0][257]=a020;
  if (res[0]!=0) res[0][258]=a059;
  a020=(a010*a088);
  a020=(a012*a020);
  if (res[0]!=0) res[0][259]=a020;
  if (res[0]!=0) res[0][260]=a028;
  if (res[0]!=0) res[0][261]=a002;
  if (res[0]!=0) res[0][262]=a018;
  a040=(a040*a047);
  a040=(a012*a040);
  if (res[0]!=0) res[0][263]=a040;
  a088=(a088*a053);
  a010=(a010*a088);
  a012=(a012*a010);
  if (res[0]!=0) res[0][264]=a012;
  if (res[0]!=0) res[0][265]=a059;
  if (res[0]!=0) res[0][266]=a012;
  if (res[0]!=0) res[0][267]=a020;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_jac_q(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int mass_jac_q_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void mass_jac_q_release(int mem) {
}

CASADI_SYMBOL_EXPORT void mass_jac_q_incref(void) {
}

CASADI_SYMBOL_EXPORT void mass_jac_q_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int mass_jac_q_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int mass_jac_q_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real mass_jac_q_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_jac_q_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_jac_q_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dM_dq";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_jac_q_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_jac_q_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int mass_jac_q_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_jac_q_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* mass_jac_p:(q[11],p[16])->(dM_dp[100x16,332nz]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114;
  a000=1.;
  a001=arg[0]? arg[0][5] : 0;
  a002=casadi_sq(a001);
  a003=arg[0]? arg[0][6] : 0;
  a004=casadi_sq(a003);
  a005=(a002+a004);
  a005=(2.*a005);
  a005=(a000-a005);
  a006=arg[1]? arg[1][1] : 0;
  a007=casadi_sq(a006);
  a008=arg[1]? arg[1][2] : 0;
  a009=casadi_sq(a008);
  a010=(a007-a009);
  a011=7.8539816339744828e-01;
  a012=arg[1]? arg[1][5] : 0;
  a013=(a011*a012);
  a014=(a010*a013);
  a015=(a005*a014);
  a016=(a005*a015);
  a017=arg[0]? arg[0][4] : 0;
  a018=(a017*a001);
  a019=arg[0]? arg[0][3] : 0;
  a020=(a019*a003);
  a021=(a018-a020);
  a021=(2.*a021);
  a022=(a021*a014);
  a023=(a021*a022);
  a016=(a016+a023);
  a023=(a017*a003);
  a024=(a019*a001);
  a025=(a023+a024);
  a025=(2.*a025);
  a026=(a025*a014);
  a027=(a025*a026);
  a016=(a016+a027);
  if (res[0]!=0) res[0][0]=a016;
  a018=(a018+a020);
  a018=(2.*a018);
  a020=(a018*a014);
  a016=(a005*a020);
  a027=casadi_sq(a017);
  a004=(a027+a004);
  a004=(2.*a004);
  a004=(a000-a004);
  a028=(a004*a014);
  a029=(a021*a028);
  a016=(a016+a029);
  a001=(a001*a003);
  a019=(a019*a017);
  a017=(a001-a019);
  a017=(2.*a017);
  a003=(a017*a014);
  a029=(a025*a003);
  a016=(a016+a029);
  if (res[0]!=0) res[0][1]=a016;
  a023=(a023-a024);
  a023=(2.*a023);
  a024=(a023*a014);
  a016=(a005*a024);
  a001=(a001+a019);
  a001=(2.*a001);
  a019=(a001*a014);
  a029=(a021*a019);
  a016=(a016+a029);
  a027=(a027+a002);
  a027=(2.*a027);
  a027=(a000-a027);
  a002=(a027*a014);
  a029=(a025*a002);
  a016=(a016+a029);
  if (res[0]!=0) res[0][2]=a016;
  a016=-3.4081245505218649e-01;
  a029=arg[0]? arg[0][10] : 0;
  a030=(a016*a029);
  a030=(a012*a030);
  a030=(a010*a030);
  a031=-6.1496028714886497e-01;
  a032=arg[0]? arg[0][9] : 0;
  a033=(a031*a032);
  a033=(a012*a033);
  a033=(a010*a033);
  a030=(a030+a033);
  a033=(a021*a030);
  a034=3.4081245505218649e-01;
  a035=arg[0]? arg[0][8] : 0;
  a036=(a034*a035);
  a036=(a012*a036);
  a036=(a010*a036);
  a037=6.1496028714886497e-01;
  a038=arg[0]? arg[0][7] : 0;
  a039=(a037*a038);
  a039=(a012*a039);
  a039=(a010*a039);
  a036=(a036+a039);
  a039=(a025*a036);
  a033=(a033+a039);
  if (res[0]!=0) res[0][3]=a033;
  a039=(a034*a029);
  a039=(a012*a039);
  a039=(a010*a039);
  a040=(a037*a032);
  a040=(a012*a040);
  a040=(a010*a040);
  a039=(a039+a040);
  a040=(a005*a039);
  a041=-3.9269908169872414e-01;
  a042=(a041*a012);
  a043=arg[1]? arg[1][0] : 0;
  a044=(2.*a043);
  a045=(a042*a044);
  a045=(a010*a045);
  a046=(a025*a045);
  a040=(a040+a046);
  if (res[0]!=0) res[0][4]=a040;
  a046=(a016*a035);
  a046=(a012*a046);
  a046=(a010*a046);
  a047=(a031*a038);
  a047=(a012*a047);
  a047=(a010*a047);
  a046=(a046+a047);
  a047=(a005*a046);
  a048=3.9269908169872414e-01;
  a049=(a048*a012);
  a050=(a049*a044);
  a050=(a010*a050);
  a051=(a021*a050);
  a047=(a047+a051);
  if (res[0]!=0) res[0][5]=a047;
  a051=(a037*a012);
  a051=(a010*a051);
  a052=(a021*a051);
  if (res[0]!=0) res[0][6]=a052;
  a053=(a034*a012);
  a053=(a010*a053);
  a054=(a021*a053);
  if (res[0]!=0) res[0][7]=a054;
  a055=(a025*a051);
  if (res[0]!=0) res[0][8]=a055;
  a056=(a025*a053);
  if (res[0]!=0) res[0][9]=a056;
  a057=(a018*a015);
  a058=(a004*a022);
  a057=(a057+a058);
  a058=(a017*a026);
  a057=(a057+a058);
  if (res[0]!=0) res[0][10]=a057;
  a057=(a018*a020);
  a058=(a004*a028);
  a057=(a057+a058);
  a058=(a017*a003);
  a057=(a057+a058);
  if (res[0]!=0) res[0][11]=a057;
  a057=(a018*a024);
  a058=(a004*a019);
  a057=(a057+a058);
  a058=(a017*a002);
  a057=(a057+a058);
  if (res[0]!=0) res[0][12]=a057;
  a057=(a004*a030);
  a058=(a017*a036);
  a057=(a057+a058);
  if (res[0]!=0) res[0][13]=a057;
  a058=(a018*a039);
  a059=(a017*a045);
  a058=(a058+a059);
  if (res[0]!=0) res[0][14]=a058;
  a059=(a018*a046);
  a060=(a004*a050);
  a059=(a059+a060);
  if (res[0]!=0) res[0][15]=a059;
  a060=(a004*a051);
  if (res[0]!=0) res[0][16]=a060;
  a061=(a004*a053);
  if (res[0]!=0) res[0][17]=a061;
  a062=(a017*a051);
  if (res[0]!=0) res[0][18]=a062;
  a063=(a017*a053);
  if (res[0]!=0) res[0][19]=a063;
  a015=(a023*a015);
  a022=(a001*a022);
  a015=(a015+a022);
  a026=(a027*a026);
  a015=(a015+a026);
  if (res[0]!=0) res[0][20]=a015;
  a020=(a023*a020);
  a028=(a001*a028);
  a020=(a020+a028);
  a003=(a027*a003);
  a020=(a020+a003);
  if (res[0]!=0) res[0][21]=a020;
  a024=(a023*a024);
  a019=(a001*a019);
  a024=(a024+a019);
  a002=(a027*a002);
  a024=(a024+a002);
  if (res[0]!=0) res[0][22]=a024;
  a030=(a001*a030);
  a036=(a027*a036);
  a030=(a030+a036);
  if (res[0]!=0) res[0][23]=a030;
  a039=(a023*a039);
  a045=(a027*a045);
  a039=(a039+a045);
  if (res[0]!=0) res[0][24]=a039;
  a046=(a023*a046);
  a050=(a001*a050);
  a046=(a046+a050);
  if (res[0]!=0) res[0][25]=a046;
  a050=(a001*a051);
  if (res[0]!=0) res[0][26]=a050;
  a045=(a001*a053);
  if (res[0]!=0) res[0][27]=a045;
  a051=(a027*a051);
  if (res[0]!=0) res[0][28]=a051;
  a053=(a027*a053);
  if (res[0]!=0) res[0][29]=a053;
  if (res[0]!=0) res[0][30]=a033;
  if (res[0]!=0) res[0][31]=a057;
  if (res[0]!=0) res[0][32]=a030;
  a030=casadi_sq(a007);
  a057=casadi_sq(a009);
  a030=(a030-a057);
  a057=9.8174770424681035e-02;
  a033=(a057*a012);
  a033=(a030*a033);
  a036=casadi_sq(a038);
  a024=casadi_sq(a032);
  a002=(a036+a024);
  a019=(a002*a014);
  a033=(a033+a019);
  a019=casadi_sq(a035);
  a020=casadi_sq(a029);
  a003=(a019+a020);
  a028=7.8539816339744861e-01;
  a015=(a028*a012);
  a026=(a010*a015);
  a022=(a003*a026);
  a033=(a033+a022);
  if (res[0]!=0) res[0][33]=a033;
  a033=-7.1288067718055778e-02;
  a022=(a033*a035);
  a064=(a022*a012);
  a065=(a064*a044);
  a065=(a010*a065);
  a066=-4.4675469440295157e-01;
  a067=(a066*a038);
  a068=(a067*a012);
  a069=(a068*a044);
  a069=(a010*a069);
  a065=(a065+a069);
  if (res[0]!=0) res[0][34]=a065;
  a069=(a033*a029);
  a070=(a069*a012);
  a071=(a070*a044);
  a071=(a010*a071);
  a072=(a066*a032);
  a073=(a072*a012);
  a074=(a073*a044);
  a074=(a010*a074);
  a071=(a071+a074);
  if (res[0]!=0) res[0][35]=a071;
  a074=-7.8539816339744828e-01;
  a075=(a074*a032);
  a075=(a012*a075);
  a075=(a010*a075);
  if (res[0]!=0) res[0][36]=a075;
  a076=-7.8539816339744861e-01;
  a077=(a076*a029);
  a077=(a012*a077);
  a077=(a010*a077);
  if (res[0]!=0) res[0][37]=a077;
  a078=(a011*a038);
  a078=(a012*a078);
  a078=(a010*a078);
  if (res[0]!=0) res[0][38]=a078;
  a079=(a028*a035);
  a079=(a012*a079);
  a079=(a010*a079);
  if (res[0]!=0) res[0][39]=a079;
  if (res[0]!=0) res[0][40]=a040;
  if (res[0]!=0) res[0][41]=a058;
  if (res[0]!=0) res[0][42]=a039;
  if (res[0]!=0) res[0][43]=a065;
  a065=2.6179938779914941e-01;
  a039=(a065*a012);
  a058=casadi_sq(a043);
  a040=(a043*a044);
  a040=(a058+a040);
  a040=(a039*a040);
  a040=(a010*a040);
  a080=4.9087385212340517e-02;
  a081=(a080*a012);
  a081=(a030*a081);
  a040=(a040+a081);
  a081=(a024*a013);
  a081=(a010*a081);
  a081=(a040+a081);
  a082=(a020*a015);
  a082=(a010*a082);
  a081=(a081+a082);
  if (res[0]!=0) res[0][44]=a081;
  a081=(a074*a038);
  a081=(a032*a081);
  a081=(a012*a081);
  a081=(a010*a081);
  a082=(a076*a035);
  a082=(a029*a082);
  a082=(a012*a082);
  a082=(a010*a082);
  a081=(a081+a082);
  if (res[0]!=0) res[0][45]=a081;
  a082=(a066*a012);
  a083=(a082*a044);
  a083=(a010*a083);
  if (res[0]!=0) res[0][46]=a083;
  a084=(a033*a012);
  a085=(a084*a044);
  a085=(a010*a085);
  if (res[0]!=0) res[0][47]=a085;
  if (res[0]!=0) res[0][48]=a047;
  if (res[0]!=0) res[0][49]=a059;
  if (res[0]!=0) res[0][50]=a046;
  if (res[0]!=0) res[0][51]=a071;
  if (res[0]!=0) res[0][52]=a081;
  a013=(a036*a013);
  a013=(a010*a013);
  a040=(a040+a013);
  a015=(a019*a015);
  a015=(a010*a015);
  a040=(a040+a015);
  if (res[0]!=0) res[0][53]=a040;
  a040=4.4675469440295157e-01;
  a015=(a040*a012);
  a013=(a015*a044);
  a013=(a010*a013);
  if (res[0]!=0) res[0][54]=a013;
  a081=7.1288067718055778e-02;
  a071=(a081*a012);
  a044=(a071*a044);
  a044=(a010*a044);
  if (res[0]!=0) res[0][55]=a044;
  if (res[0]!=0) res[0][56]=a052;
  if (res[0]!=0) res[0][57]=a060;
  if (res[0]!=0) res[0][58]=a050;
  if (res[0]!=0) res[0][59]=a075;
  if (res[0]!=0) res[0][60]=a013;
  if (res[0]!=0) res[0][61]=a014;
  if (res[0]!=0) res[0][62]=a054;
  if (res[0]!=0) res[0][63]=a061;
  if (res[0]!=0) res[0][64]=a045;
  if (res[0]!=0) res[0][65]=a077;
  if (res[0]!=0) res[0][66]=a044;
  if (res[0]!=0) res[0][67]=a026;
  if (res[0]!=0) res[0][68]=a055;
  if (res[0]!=0) res[0][69]=a062;
  if (res[0]!=0) res[0][70]=a051;
  if (res[0]!=0) res[0][71]=a078;
  if (res[0]!=0) res[0][72]=a083;
  if (res[0]!=0) res[0][73]=a014;
  if (res[0]!=0) res[0][74]=a056;
  if (res[0]!=0) res[0][75]=a063;
  if (res[0]!=0) res[0][76]=a053;
  if (res[0]!=0) res[0][77]=a079;
  if (res[0]!=0) res[0][78]=a085;
  if (res[0]!=0) res[0][79]=a026;
  a011=(a011*a043);
  a026=(a011*a012);
  a006=(2.*a006);
  a085=(a026*a006);
  a079=(a005*a085);
  a053=(a005*a079);
  a063=(a021*a085);
  a056=(a021*a063);
  a053=(a053+a056);
  a056=(a025*a085);
  a014=(a025*a056);
  a053=(a053+a014);
  if (res[0]!=0) res[0][80]=a053;
  a053=(a018*a085);
  a014=(a005*a053);
  a083=(a004*a085);
  a078=(a021*a083);
  a014=(a014+a078);
  a078=(a017*a085);
  a051=(a025*a078);
  a014=(a014+a051);
  if (res[0]!=0) res[0][81]=a014;
  a014=(a023*a085);
  a051=(a005*a014);
  a062=(a001*a085);
  a055=(a021*a062);
  a051=(a051+a055);
  a055=(a027*a085);
  a044=(a025*a055);
  a051=(a051+a044);
  if (res[0]!=0) res[0][82]=a051;
  a016=(a016*a043);
  a051=(a016*a029);
  a044=(a051*a012);
  a077=(a044*a006);
  a031=(a031*a043);
  a045=(a031*a032);
  a061=(a045*a012);
  a054=(a061*a006);
  a077=(a077+a054);
  a054=(a021*a077);
  a034=(a034*a043);
  a013=(a034*a035);
  a075=(a013*a012);
  a050=(a075*a006);
  a037=(a037*a043);
  a060=(a037*a038);
  a052=(a060*a012);
  a046=(a052*a006);
  a050=(a050+a046);
  a046=(a025*a050);
  a054=(a054+a046);
  if (res[0]!=0) res[0][83]=a054;
  a046=(a034*a029);
  a059=(a046*a012);
  a047=(a059*a006);
  a086=(a037*a032);
  a087=(a086*a012);
  a088=(a087*a006);
  a047=(a047+a088);
  a088=(a005*a047);
  a042=(a042*a058);
  a089=(a042*a006);
  a090=(a025*a089);
  a088=(a088+a090);
  if (res[0]!=0) res[0][84]=a088;
  a016=(a016*a035);
  a090=(a016*a012);
  a091=(a090*a006);
  a031=(a031*a038);
  a092=(a031*a012);
  a093=(a092*a006);
  a091=(a091+a093);
  a093=(a005*a091);
  a049=(a049*a058);
  a094=(a049*a006);
  a095=(a021*a094);
  a093=(a093+a095);
  if (res[0]!=0) res[0][85]=a093;
  a095=(a037*a012);
  a096=(a095*a006);
  a097=(a021*a096);
  if (res[0]!=0) res[0][86]=a097;
  a098=(a034*a012);
  a099=(a098*a006);
  a100=(a021*a099);
  if (res[0]!=0) res[0][87]=a100;
  a101=(a025*a096);
  if (res[0]!=0) res[0][88]=a101;
  a102=(a025*a099);
  if (res[0]!=0) res[0][89]=a102;
  a103=(a018*a079);
  a104=(a004*a063);
  a103=(a103+a104);
  a104=(a017*a056);
  a103=(a103+a104);
  if (res[0]!=0) res[0][90]=a103;
  a103=(a018*a053);
  a104=(a004*a083);
  a103=(a103+a104);
  a104=(a017*a078);
  a103=(a103+a104);
  if (res[0]!=0) res[0][91]=a103;
  a103=(a018*a014);
  a104=(a004*a062);
  a103=(a103+a104);
  a104=(a017*a055);
  a103=(a103+a104);
  if (res[0]!=0) res[0][92]=a103;
  a103=(a004*a077);
  a104=(a017*a050);
  a103=(a103+a104);
  if (res[0]!=0) res[0][93]=a103;
  a104=(a018*a047);
  a105=(a017*a089);
  a104=(a104+a105);
  if (res[0]!=0) res[0][94]=a104;
  a105=(a018*a091);
  a106=(a004*a094);
  a105=(a105+a106);
  if (res[0]!=0) res[0][95]=a105;
  a106=(a004*a096);
  if (res[0]!=0) res[0][96]=a106;
  a107=(a004*a099);
  if (res[0]!=0) res[0][97]=a107;
  a108=(a017*a096);
  if (res[0]!=0) res[0][98]=a108;
  a109=(a017*a099);
  if (res[0]!=0) res[0][99]=a109;
  a079=(a023*a079);
  a063=(a001*a063);
  a079=(a079+a063);
  a056=(a027*a056);
  a079=(a079+a056);
  if (res[0]!=0) res[0][100]=a079;
  a053=(a023*a053);
  a083=(a001*a083);
  a053=(a053+a083);
  a078=(a027*a078);
  a053=(a053+a078);
  if (res[0]!=0) res[0][101]=a053;
  a014=(a023*a014);
  a062=(a001*a062);
  a014=(a014+a062);
  a055=(a027*a055);
  a014=(a014+a055);
  if (res[0]!=0) res[0][102]=a014;
  a077=(a001*a077);
  a050=(a027*a050);
  a077=(a077+a050);
  if (res[0]!=0) res[0][103]=a077;
  a047=(a023*a047);
  a089=(a027*a089);
  a047=(a047+a089);
  if (res[0]!=0) res[0][104]=a047;
  a091=(a023*a091);
  a094=(a001*a094);
  a091=(a091+a094);
  if (res[0]!=0) res[0][105]=a091;
  a094=(a001*a096);
  if (res[0]!=0) res[0][106]=a094;
  a089=(a001*a099);
  if (res[0]!=0) res[0][107]=a089;
  a096=(a027*a096);
  if (res[0]!=0) res[0][108]=a096;
  a099=(a027*a099);
  if (res[0]!=0) res[0][109]=a099;
  if (res[0]!=0) res[0][110]=a054;
  if (res[0]!=0) res[0][111]=a103;
  if (res[0]!=0) res[0][112]=a077;
  a057=(a057*a043);
  a077=(a057*a012);
  a007=(2.*a007);
  a007=(a007*a006);
  a103=(a077*a007);
  a054=(a002*a085);
  a103=(a103+a054);
  a028=(a028*a043);
  a054=(a028*a012);
  a050=(a054*a006);
  a014=(a003*a050);
  a103=(a103+a014);
  if (res[0]!=0) res[0][113]=a103;
  a064=(a064*a058);
  a103=(a064*a006);
  a068=(a068*a058);
  a014=(a068*a006);
  a103=(a103+a014);
  if (res[0]!=0) res[0][114]=a103;
  a070=(a070*a058);
  a014=(a070*a006);
  a073=(a073*a058);
  a055=(a073*a006);
  a014=(a014+a055);
  if (res[0]!=0) res[0][115]=a014;
  a074=(a074*a043);
  a055=(a074*a032);
  a062=(a055*a012);
  a053=(a062*a006);
  if (res[0]!=0) res[0][116]=a053;
  a076=(a076*a043);
  a078=(a076*a029);
  a083=(a078*a012);
  a079=(a083*a006);
  if (res[0]!=0) res[0][117]=a079;
  a056=(a011*a038);
  a063=(a056*a012);
  a110=(a063*a006);
  if (res[0]!=0) res[0][118]=a110;
  a111=(a028*a035);
  a112=(a111*a012);
  a113=(a112*a006);
  if (res[0]!=0) res[0][119]=a113;
  if (res[0]!=0) res[0][120]=a088;
  if (res[0]!=0) res[0][121]=a104;
  if (res[0]!=0) res[0][122]=a047;
  if (res[0]!=0) res[0][123]=a103;
  a103=(a043*a058);
  a039=(a039*a103);
  a047=(a039*a006);
  a080=(a080*a043);
  a043=(a080*a012);
  a007=(a043*a007);
  a047=(a047+a007);
  a007=(a026*a024);
  a104=(a007*a006);
  a104=(a047+a104);
  a088=(a054*a020);
  a114=(a088*a006);
  a104=(a104+a114);
  if (res[0]!=0) res[0][124]=a104;
  a074=(a074*a038);
  a074=(a074*a032);
  a032=(a074*a012);
  a038=(a032*a006);
  a076=(a076*a035);
  a076=(a076*a029);
  a012=(a076*a012);
  a029=(a012*a006);
  a038=(a038+a029);
  if (res[0]!=0) res[0][125]=a038;
  a082=(a082*a058);
  a029=(a082*a006);
  if (res[0]!=0) res[0][126]=a029;
  a084=(a084*a058);
  a035=(a084*a006);
  if (res[0]!=0) res[0][127]=a035;
  if (res[0]!=0) res[0][128]=a093;
  if (res[0]!=0) res[0][129]=a105;
  if (res[0]!=0) res[0][130]=a091;
  if (res[0]!=0) res[0][131]=a014;
  if (res[0]!=0) res[0][132]=a038;
  a038=(a026*a036);
  a014=(a038*a006);
  a047=(a047+a014);
  a014=(a054*a019);
  a091=(a014*a006);
  a047=(a047+a091);
  if (res[0]!=0) res[0][133]=a047;
  a015=(a015*a058);
  a047=(a015*a006);
  if (res[0]!=0) res[0][134]=a047;
  a071=(a071*a058);
  a006=(a071*a006);
  if (res[0]!=0) res[0][135]=a006;
  if (res[0]!=0) res[0][136]=a097;
  if (res[0]!=0) res[0][137]=a106;
  if (res[0]!=0) res[0][138]=a094;
  if (res[0]!=0) res[0][139]=a053;
  if (res[0]!=0) res[0][140]=a047;
  if (res[0]!=0) res[0][141]=a085;
  if (res[0]!=0) res[0][142]=a100;
  if (res[0]!=0) res[0][143]=a107;
  if (res[0]!=0) res[0][144]=a089;
  if (res[0]!=0) res[0][145]=a079;
  if (res[0]!=0) res[0][146]=a006;
  if (res[0]!=0) res[0][147]=a050;
  if (res[0]!=0) res[0][148]=a101;
  if (res[0]!=0) res[0][149]=a108;
  if (res[0]!=0) res[0][150]=a096;
  if (res[0]!=0) res[0][151]=a110;
  if (res[0]!=0) res[0][152]=a029;
  if (res[0]!=0) res[0][153]=a085;
  if (res[0]!=0) res[0][154]=a102;
  if (res[0]!=0) res[0][155]=a109;
  if (res[0]!=0) res[0][156]=a099;
  if (res[0]!=0) res[0][157]=a113;
  if (res[0]!=0) res[0][158]=a035;
  if (res[0]!=0) res[0][159]=a050;
  a008=(2.*a008);
  a026=(a026*a008);
  a050=(a005*a026);
  a035=(a005*a050);
  a113=(a021*a026);
  a099=(a021*a113);
  a035=(a035+a099);
  a099=(a025*a026);
  a109=(a025*a099);
  a035=(a035+a109);
  a035=(-a035);
  if (res[0]!=0) res[0][160]=a035;
  a035=(a018*a026);
  a109=(a005*a035);
  a102=(a004*a026);
  a085=(a021*a102);
  a109=(a109+a085);
  a085=(a017*a026);
  a029=(a025*a085);
  a109=(a109+a029);
  a109=(-a109);
  if (res[0]!=0) res[0][161]=a109;
  a109=(a023*a026);
  a029=(a005*a109);
  a110=(a001*a026);
  a096=(a021*a110);
  a029=(a029+a096);
  a096=(a027*a026);
  a108=(a025*a096);
  a029=(a029+a108);
  a029=(-a029);
  if (res[0]!=0) res[0][162]=a029;
  a044=(a044*a008);
  a061=(a061*a008);
  a044=(a044+a061);
  a061=(a021*a044);
  a075=(a075*a008);
  a052=(a052*a008);
  a075=(a075+a052);
  a052=(a025*a075);
  a061=(a061+a052);
  a061=(-a061);
  if (res[0]!=0) res[0][163]=a061;
  a059=(a059*a008);
  a087=(a087*a008);
  a059=(a059+a087);
  a087=(a005*a059);
  a042=(a042*a008);
  a052=(a025*a042);
  a087=(a087+a052);
  a087=(-a087);
  if (res[0]!=0) res[0][164]=a087;
  a090=(a090*a008);
  a092=(a092*a008);
  a090=(a090+a092);
  a092=(a005*a090);
  a049=(a049*a008);
  a052=(a021*a049);
  a092=(a092+a052);
  a092=(-a092);
  if (res[0]!=0) res[0][165]=a092;
  a095=(a095*a008);
  a052=(a021*a095);
  a052=(-a052);
  if (res[0]!=0) res[0][166]=a052;
  a098=(a098*a008);
  a029=(a021*a098);
  a029=(-a029);
  if (res[0]!=0) res[0][167]=a029;
  a108=(a025*a095);
  a108=(-a108);
  if (res[0]!=0) res[0][168]=a108;
  a101=(a025*a098);
  a101=(-a101);
  if (res[0]!=0) res[0][169]=a101;
  a006=(a018*a050);
  a079=(a004*a113);
  a006=(a006+a079);
  a079=(a017*a099);
  a006=(a006+a079);
  a006=(-a006);
  if (res[0]!=0) res[0][170]=a006;
  a006=(a018*a035);
  a079=(a004*a102);
  a006=(a006+a079);
  a079=(a017*a085);
  a006=(a006+a079);
  a006=(-a006);
  if (res[0]!=0) res[0][171]=a006;
  a006=(a018*a109);
  a079=(a004*a110);
  a006=(a006+a079);
  a079=(a017*a096);
  a006=(a006+a079);
  a006=(-a006);
  if (res[0]!=0) res[0][172]=a006;
  a006=(a004*a044);
  a079=(a017*a075);
  a006=(a006+a079);
  a006=(-a006);
  if (res[0]!=0) res[0][173]=a006;
  a079=(a018*a059);
  a089=(a017*a042);
  a079=(a079+a089);
  a079=(-a079);
  if (res[0]!=0) res[0][174]=a079;
  a089=(a018*a090);
  a107=(a004*a049);
  a089=(a089+a107);
  a089=(-a089);
  if (res[0]!=0) res[0][175]=a089;
  a107=(a004*a095);
  a107=(-a107);
  if (res[0]!=0) res[0][176]=a107;
  a100=(a004*a098);
  a100=(-a100);
  if (res[0]!=0) res[0][177]=a100;
  a047=(a017*a095);
  a047=(-a047);
  if (res[0]!=0) res[0][178]=a047;
  a053=(a017*a098);
  a053=(-a053);
  if (res[0]!=0) res[0][179]=a053;
  a050=(a023*a050);
  a113=(a001*a113);
  a050=(a050+a113);
  a099=(a027*a099);
  a050=(a050+a099);
  a050=(-a050);
  if (res[0]!=0) res[0][180]=a050;
  a035=(a023*a035);
  a102=(a001*a102);
  a035=(a035+a102);
  a085=(a027*a085);
  a035=(a035+a085);
  a035=(-a035);
  if (res[0]!=0) res[0][181]=a035;
  a109=(a023*a109);
  a110=(a001*a110);
  a109=(a109+a110);
  a096=(a027*a096);
  a109=(a109+a096);
  a109=(-a109);
  if (res[0]!=0) res[0][182]=a109;
  a044=(a001*a044);
  a075=(a027*a075);
  a044=(a044+a075);
  a044=(-a044);
  if (res[0]!=0) res[0][183]=a044;
  a059=(a023*a059);
  a042=(a027*a042);
  a059=(a059+a042);
  a059=(-a059);
  if (res[0]!=0) res[0][184]=a059;
  a090=(a023*a090);
  a049=(a001*a049);
  a090=(a090+a049);
  a090=(-a090);
  if (res[0]!=0) res[0][185]=a090;
  a049=(a001*a095);
  a049=(-a049);
  if (res[0]!=0) res[0][186]=a049;
  a042=(a001*a098);
  a042=(-a042);
  if (res[0]!=0) res[0][187]=a042;
  a095=(a027*a095);
  a095=(-a095);
  if (res[0]!=0) res[0][188]=a095;
  a098=(a027*a098);
  a098=(-a098);
  if (res[0]!=0) res[0][189]=a098;
  if (res[0]!=0) res[0][190]=a061;
  if (res[0]!=0) res[0][191]=a006;
  if (res[0]!=0) res[0][192]=a044;
  a009=(2.*a009);
  a009=(a009*a008);
  a077=(a077*a009);
  a044=(a002*a026);
  a077=(a077+a044);
  a054=(a054*a008);
  a044=(a003*a054);
  a077=(a077+a044);
  a077=(-a077);
  if (res[0]!=0) res[0][193]=a077;
  a064=(a064*a008);
  a068=(a068*a008);
  a064=(a064+a068);
  a064=(-a064);
  if (res[0]!=0) res[0][194]=a064;
  a070=(a070*a008);
  a073=(a073*a008);
  a070=(a070+a073);
  a070=(-a070);
  if (res[0]!=0) res[0][195]=a070;
  a062=(a062*a008);
  a062=(-a062);
  if (res[0]!=0) res[0][196]=a062;
  a083=(a083*a008);
  a083=(-a083);
  if (res[0]!=0) res[0][197]=a083;
  a063=(a063*a008);
  a063=(-a063);
  if (res[0]!=0) res[0][198]=a063;
  a112=(a112*a008);
  a112=(-a112);
  if (res[0]!=0) res[0][199]=a112;
  if (res[0]!=0) res[0][200]=a087;
  if (res[0]!=0) res[0][201]=a079;
  if (res[0]!=0) res[0][202]=a059;
  if (res[0]!=0) res[0][203]=a064;
  a039=(a039*a008);
  a043=(a043*a009);
  a039=(a039+a043);
  a007=(a007*a008);
  a007=(a039+a007);
  a088=(a088*a008);
  a007=(a007+a088);
  a007=(-a007);
  if (res[0]!=0) res[0][204]=a007;
  a032=(a032*a008);
  a012=(a012*a008);
  a032=(a032+a012);
  a032=(-a032);
  if (res[0]!=0) res[0][205]=a032;
  a082=(a082*a008);
  a082=(-a082);
  if (res[0]!=0) res[0][206]=a082;
  a084=(a084*a008);
  a084=(-a084);
  if (res[0]!=0) res[0][207]=a084;
  if (res[0]!=0) res[0][208]=a092;
  if (res[0]!=0) res[0][209]=a089;
  if (res[0]!=0) res[0][210]=a090;
  if (res[0]!=0) res[0][211]=a070;
  if (res[0]!=0) res[0][212]=a032;
  a038=(a038*a008);
  a039=(a039+a038);
  a014=(a014*a008);
  a039=(a039+a014);
  a039=(-a039);
  if (res[0]!=0) res[0][213]=a039;
  a015=(a015*a008);
  a015=(-a015);
  if (res[0]!=0) res[0][214]=a015;
  a071=(a071*a008);
  a071=(-a071);
  if (res[0]!=0) res[0][215]=a071;
  if (res[0]!=0) res[0][216]=a052;
  if (res[0]!=0) res[0][217]=a107;
  if (res[0]!=0) res[0][218]=a049;
  if (res[0]!=0) res[0][219]=a062;
  if (res[0]!=0) res[0][220]=a015;
  a026=(-a026);
  if (res[0]!=0) res[0][221]=a026;
  if (res[0]!=0) res[0][222]=a029;
  if (res[0]!=0) res[0][223]=a100;
  if (res[0]!=0) res[0][224]=a042;
  if (res[0]!=0) res[0][225]=a083;
  if (res[0]!=0) res[0][226]=a071;
  a054=(-a054);
  if (res[0]!=0) res[0][227]=a054;
  if (res[0]!=0) res[0][228]=a108;
  if (res[0]!=0) res[0][229]=a047;
  if (res[0]!=0) res[0][230]=a095;
  if (res[0]!=0) res[0][231]=a063;
  if (res[0]!=0) res[0][232]=a082;
  if (res[0]!=0) res[0][233]=a026;
  if (res[0]!=0) res[0][234]=a101;
  if (res[0]!=0) res[0][235]=a053;
  if (res[0]!=0) res[0][236]=a098;
  if (res[0]!=0) res[0][237]=a112;
  if (res[0]!=0) res[0][238]=a084;
  if (res[0]!=0) res[0][239]=a054;
  a054=(a010*a011);
  a084=(a005*a054);
  a112=(a005*a084);
  a098=(a021*a054);
  a053=(a021*a098);
  a112=(a112+a053);
  a053=(a025*a054);
  a101=(a025*a053);
  a112=(a112+a101);
  if (res[0]!=0) res[0][240]=a112;
  a112=(a018*a054);
  a101=(a005*a112);
  a026=(a004*a054);
  a082=(a021*a026);
  a101=(a101+a082);
  a082=(a017*a054);
  a063=(a025*a082);
  a101=(a101+a063);
  if (res[0]!=0) res[0][241]=a101;
  a101=(a023*a054);
  a063=(a005*a101);
  a095=(a001*a054);
  a047=(a021*a095);
  a063=(a063+a047);
  a047=(a027*a054);
  a108=(a025*a047);
  a063=(a063+a108);
  if (res[0]!=0) res[0][242]=a063;
  a051=(a010*a051);
  a045=(a010*a045);
  a051=(a051+a045);
  a045=(a021*a051);
  a013=(a010*a013);
  a060=(a010*a060);
  a013=(a013+a060);
  a060=(a025*a013);
  a045=(a045+a060);
  if (res[0]!=0) res[0][243]=a045;
  a046=(a010*a046);
  a086=(a010*a086);
  a046=(a046+a086);
  a086=(a005*a046);
  a041=(a041*a058);
  a041=(a010*a041);
  a060=(a025*a041);
  a086=(a086+a060);
  if (res[0]!=0) res[0][244]=a086;
  a016=(a010*a016);
  a031=(a010*a031);
  a016=(a016+a031);
  a031=(a005*a016);
  a048=(a048*a058);
  a048=(a010*a048);
  a060=(a021*a048);
  a031=(a031+a060);
  if (res[0]!=0) res[0][245]=a031;
  a037=(a010*a037);
  a060=(a021*a037);
  if (res[0]!=0) res[0][246]=a060;
  a034=(a010*a034);
  a063=(a021*a034);
  if (res[0]!=0) res[0][247]=a063;
  a108=(a025*a037);
  if (res[0]!=0) res[0][248]=a108;
  a071=(a025*a034);
  if (res[0]!=0) res[0][249]=a071;
  a083=(a018*a084);
  a042=(a004*a098);
  a083=(a083+a042);
  a042=(a017*a053);
  a083=(a083+a042);
  if (res[0]!=0) res[0][250]=a083;
  a083=(a018*a112);
  a042=(a004*a026);
  a083=(a083+a042);
  a042=(a017*a082);
  a083=(a083+a042);
  if (res[0]!=0) res[0][251]=a083;
  a083=(a018*a101);
  a042=(a004*a095);
  a083=(a083+a042);
  a042=(a017*a047);
  a083=(a083+a042);
  if (res[0]!=0) res[0][252]=a083;
  a083=(a004*a051);
  a042=(a017*a013);
  a083=(a083+a042);
  if (res[0]!=0) res[0][253]=a083;
  a042=(a018*a046);
  a100=(a017*a041);
  a042=(a042+a100);
  if (res[0]!=0) res[0][254]=a042;
  a100=(a018*a016);
  a029=(a004*a048);
  a100=(a100+a029);
  if (res[0]!=0) res[0][255]=a100;
  a029=(a004*a037);
  if (res[0]!=0) res[0][256]=a029;
  a015=(a004*a034);
  if (res[0]!=0) res[0][257]=a015;
  a062=(a017*a037);
  if (res[0]!=0) res[0][258]=a062;
  a049=(a017*a034);
  if (res[0]!=0) res[0][259]=a049;
  a084=(a023*a084);
  a098=(a001*a098);
  a084=(a084+a098);
  a053=(a027*a053);
  a084=(a084+a053);
  if (res[0]!=0) res[0][260]=a084;
  a112=(a023*a112);
  a026=(a001*a026);
  a112=(a112+a026);
  a082=(a027*a082);
  a112=(a112+a082);
  if (res[0]!=0) res[0][261]=a112;
  a101=(a023*a101);
  a095=(a001*a095);
  a101=(a101+a095);
  a047=(a027*a047);
  a101=(a101+a047);
  if (res[0]!=0) res[0][262]=a101;
  a051=(a001*a051);
  a013=(a027*a013);
  a051=(a051+a013);
  if (res[0]!=0) res[0][263]=a051;
  a046=(a023*a046);
  a041=(a027*a041);
  a046=(a046+a041);
  if (res[0]!=0) res[0][264]=a046;
  a016=(a023*a016);
  a048=(a001*a048);
  a016=(a016+a048);
  if (res[0]!=0) res[0][265]=a016;
  a048=(a001*a037);
  if (res[0]!=0) res[0][266]=a048;
  a041=(a001*a034);
  if (res[0]!=0) res[0][267]=a041;
  a037=(a027*a037);
  if (res[0]!=0) res[0][268]=a037;
  a034=(a027*a034);
  if (res[0]!=0) res[0][269]=a034;
  if (res[0]!=0) res[0][270]=a045;
  if (res[0]!=0) res[0][271]=a083;
  if (res[0]!=0) res[0][272]=a051;
  a057=(a030*a057);
  a002=(a002*a054);
  a057=(a057+a002);
  a002=(a010*a028);
  a003=(a003*a002);
  a057=(a057+a003);
  if (res[0]!=0) res[0][273]=a057;
  a022=(a058*a022);
  a022=(a010*a022);
  a067=(a058*a067);
  a067=(a010*a067);
  a022=(a022+a067);
  if (res[0]!=0) res[0][274]=a022;
  a069=(a058*a069);
  a069=(a010*a069);
  a072=(a058*a072);
  a072=(a010*a072);
  a069=(a069+a072);
  if (res[0]!=0) res[0][275]=a069;
  a055=(a010*a055);
  if (res[0]!=0) res[0][276]=a055;
  a078=(a010*a078);
  if (res[0]!=0) res[0][277]=a078;
  a056=(a010*a056);
  if (res[0]!=0) res[0][278]=a056;
  a111=(a010*a111);
  if (res[0]!=0) res[0][279]=a111;
  if (res[0]!=0) res[0][280]=a086;
  if (res[0]!=0) res[0][281]=a042;
  if (res[0]!=0) res[0][282]=a046;
  if (res[0]!=0) res[0][283]=a022;
  a065=(a065*a103);
  a065=(a010*a065);
  a030=(a030*a080);
  a065=(a065+a030);
  a024=(a024*a011);
  a024=(a010*a024);
  a024=(a065+a024);
  a020=(a020*a028);
  a020=(a010*a020);
  a024=(a024+a020);
  if (res[0]!=0) res[0][284]=a024;
  a074=(a010*a074);
  a076=(a010*a076);
  a074=(a074+a076);
  if (res[0]!=0) res[0][285]=a074;
  a066=(a066*a058);
  a066=(a010*a066);
  if (res[0]!=0) res[0][286]=a066;
  a033=(a033*a058);
  a033=(a010*a033);
  if (res[0]!=0) res[0][287]=a033;
  if (res[0]!=0) res[0][288]=a031;
  if (res[0]!=0) res[0][289]=a100;
  if (res[0]!=0) res[0][290]=a016;
  if (res[0]!=0) res[0][291]=a069;
  if (res[0]!=0) res[0][292]=a074;
  a036=(a036*a011);
  a036=(a010*a036);
  a065=(a065+a036);
  a019=(a019*a028);
  a019=(a010*a019);
  a065=(a065+a019);
  if (res[0]!=0) res[0][293]=a065;
  a040=(a040*a058);
  a040=(a010*a040);
  if (res[0]!=0) res[0][294]=a040;
  a081=(a081*a058);
  a010=(a010*a081);
  if (res[0]!=0) res[0][295]=a010;
  if (res[0]!=0) res[0][296]=a060;
  if (res[0]!=0) res[0][297]=a029;
  if (res[0]!=0) res[0][298]=a048;
  if (res[0]!=0) res[0][299]=a055;
  if (res[0]!=0) res[0][300]=a040;
  if (res[0]!=0) res[0][301]=a054;
  if (res[0]!=0) res[0][302]=a063;
  if (res[0]!=0) res[0][303]=a015;
  if (res[0]!=0) res[0][304]=a041;
  if (res[0]!=0) res[0][305]=a078;
  if (res[0]!=0) res[0][306]=a010;
  if (res[0]!=0) res[0][307]=a002;
  if (res[0]!=0) res[0][308]=a108;
  if (res[0]!=0) res[0][309]=a062;
  if (res[0]!=0) res[0][310]=a037;
  if (res[0]!=0) res[0][311]=a056;
  if (res[0]!=0) res[0][312]=a066;
  if (res[0]!=0) res[0][313]=a054;
  if (res[0]!=0) res[0][314]=a071;
  if (res[0]!=0) res[0][315]=a049;
  if (res[0]!=0) res[0][316]=a034;
  if (res[0]!=0) res[0][317]=a111;
  if (res[0]!=0) res[0][318]=a033;
  if (res[0]!=0) res[0][319]=a002;
  a002=casadi_sq(a005);
  a033=casadi_sq(a021);
  a002=(a002+a033);
  a033=casadi_sq(a025);
  a002=(a002+a033);
  if (res[0]!=0) res[0][320]=a002;
  a002=(a005*a018);
  a033=(a021*a004);
  a002=(a002+a033);
  a033=(a025*a017);
  a002=(a002+a033);
  if (res[0]!=0) res[0][321]=a002;
  a002=(a005*a023);
  a033=(a021*a001);
  a002=(a002+a033);
  a033=(a025*a027);
  a002=(a002+a033);
  if (res[0]!=0) res[0][322]=a002;
  a002=(a018*a005);
  a033=(a004*a021);
  a002=(a002+a033);
  a033=(a017*a025);
  a002=(a002+a033);
  if (res[0]!=0) res[0][323]=a002;
  a002=casadi_sq(a018);
  a033=casadi_sq(a004);
  a002=(a002+a033);
  a033=casadi_sq(a017);
  a002=(a002+a033);
  if (res[0]!=0) res[0][324]=a002;
  a002=(a018*a023);
  a033=(a004*a001);
  a002=(a002+a033);
  a033=(a017*a027);
  a002=(a002+a033);
  if (res[0]!=0) res[0][325]=a002;
  a005=(a023*a005);
  a021=(a001*a021);
  a005=(a005+a021);
  a025=(a027*a025);
  a005=(a005+a025);
  if (res[0]!=0) res[0][326]=a005;
  a018=(a023*a018);
  a004=(a001*a004);
  a018=(a018+a004);
  a017=(a027*a017);
  a018=(a018+a017);
  if (res[0]!=0) res[0][327]=a018;
  a023=casadi_sq(a023);
  a001=casadi_sq(a001);
  a023=(a023+a001);
  a027=casadi_sq(a027);
  a023=(a023+a027);
  if (res[0]!=0) res[0][328]=a023;
  if (res[0]!=0) res[0][329]=a000;
  if (res[0]!=0) res[0][330]=a000;
  if (res[0]!=0) res[0][331]=a000;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int mass_jac_p_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void mass_jac_p_release(int mem) {
}

CASADI_SYMBOL_EXPORT void mass_jac_p_incref(void) {
}

CASADI_SYMBOL_EXPORT void mass_jac_p_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int mass_jac_p_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int mass_jac_p_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real mass_jac_p_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_jac_p_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_jac_p_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dM_dp";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_jac_p_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_jac_p_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int mass_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_jac_p_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* force:(t,q[11],v[10],p[16],u[3])->(f[10]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  a00=1.;
  a01=arg[1]? arg[1][5] : 0;
  a02=casadi_sq(a01);
  a03=arg[1]? arg[1][6] : 0;
  a04=casadi_sq(a03);
  a05=(a02+a04);
  a05=(2.*a05);
  a05=(a00-a05);
  a06=arg[4]? arg[4][0] : 0;
  a07=(a05*a06);
  a08=arg[1]? arg[1][4] : 0;
  a09=(a08*a01);
  a10=arg[1]? arg[1][3] : 0;
  a11=(a10*a03);
  a12=(a09+a11);
  a12=(2.*a12);
  a13=arg[4]? arg[4][1] : 0;
  a14=(a12*a13);
  a07=(a07+a14);
  a14=(a08*a03);
  a15=(a10*a01);
  a16=(a14-a15);
  a16=(2.*a16);
  a17=arg[4]? arg[4][2] : 0;
  a18=(a16*a17);
  a07=(a07+a18);
  a18=arg[3]? arg[3][13] : 0;
  a19=arg[3]? arg[3][10] : 0;
  a20=(a05*a19);
  a21=arg[3]? arg[3][11] : 0;
  a22=(a12*a21);
  a23=(a20+a22);
  a24=arg[3]? arg[3][12] : 0;
  a25=(a16*a24);
  a23=(a23+a25);
  a26=(a18*a23);
  a26=(a07+a26);
  a27=7.8539816339744828e-01;
  a28=arg[3]? arg[3][0] : 0;
  a27=(a27*a28);
  a29=arg[3]? arg[3][5] : 0;
  a30=(a27*a29);
  a31=arg[3]? arg[3][1] : 0;
  a31=casadi_sq(a31);
  a32=arg[3]? arg[3][2] : 0;
  a32=casadi_sq(a32);
  a33=(a31-a32);
  a30=(a30*a33);
  a23=(a30*a23);
  a26=(a26+a23);
  a23=3.4081245505218649e-01;
  a23=(a23*a28);
  a23=(a23*a29);
  a23=(a23*a33);
  a34=-2.;
  a35=arg[2]? arg[2][7] : 0;
  a36=(a34*a35);
  a37=arg[2]? arg[2][5] : 0;
  a38=(a36*a37);
  a39=arg[2]? arg[2][9] : 0;
  a40=(2.*a39);
  a41=arg[2]? arg[2][4] : 0;
  a40=(a40*a41);
  a38=(a38+a40);
  a40=arg[1]? arg[1][8] : 0;
  a42=arg[2]? arg[2][3] : 0;
  a43=(a40*a42);
  a44=(a43*a41);
  a38=(a38+a44);
  a44=arg[1]? arg[1][10] : 0;
  a45=(a44*a42);
  a46=(a45*a37);
  a38=(a38+a46);
  a38=(a23*a38);
  a46=3.9269908169872414e-01;
  a46=(a46*a29);
  a47=casadi_sq(a28);
  a48=(a46*a47);
  a48=(a48*a33);
  a49=casadi_sq(a41);
  a50=casadi_sq(a37);
  a51=(a49+a50);
  a51=(a48*a51);
  a38=(a38-a51);
  a51=6.1496028714886497e-01;
  a51=(a51*a28);
  a51=(a51*a29);
  a51=(a51*a33);
  a52=arg[2]? arg[2][6] : 0;
  a53=(a34*a52);
  a54=(a53*a37);
  a55=arg[2]? arg[2][8] : 0;
  a56=(2.*a55);
  a56=(a56*a41);
  a54=(a54+a56);
  a56=arg[1]? arg[1][7] : 0;
  a57=(a56*a42);
  a58=(a57*a41);
  a54=(a54+a58);
  a58=arg[1]? arg[1][9] : 0;
  a59=(a58*a42);
  a60=(a59*a37);
  a54=(a54+a60);
  a54=(a51*a54);
  a38=(a38+a54);
  a26=(a26-a38);
  a05=(a05*a26);
  a09=(a09-a11);
  a11=(2.*a09);
  a38=(a11*a06);
  a54=casadi_sq(a08);
  a04=(a54+a04);
  a04=(2.*a04);
  a04=(a00-a04);
  a60=(a04*a13);
  a38=(a38+a60);
  a01=(a01*a03);
  a10=(a10*a08);
  a08=(a01+a10);
  a03=(2.*a08);
  a60=(a03*a17);
  a38=(a38+a60);
  a60=(a11*a19);
  a61=(a04*a21);
  a62=(a60+a61);
  a63=(a03*a24);
  a62=(a62+a63);
  a64=(a18*a62);
  a64=(a38+a64);
  a65=(a30*a62);
  a64=(a64+a65);
  a65=(a34*a39);
  a65=(a65*a42);
  a66=casadi_sq(a42);
  a67=(a40*a66);
  a68=(a40*a50);
  a68=(a67+a68);
  a68=(a65-a68);
  a69=(a44*a41);
  a69=(a69*a37);
  a68=(a68+a69);
  a70=(a23*a68);
  a71=(a34*a55);
  a71=(a71*a42);
  a72=(a56*a66);
  a73=(a56*a50);
  a73=(a72+a73);
  a73=(a71-a73);
  a74=(a58*a41);
  a74=(a74*a37);
  a73=(a73+a74);
  a75=(a51*a73);
  a70=(a70+a75);
  a46=(a46*a42);
  a75=(a46*a41);
  a75=(a75*a47);
  a75=(a75*a33);
  a70=(a70+a75);
  a64=(a64-a70);
  a11=(a11*a64);
  a05=(a05+a11);
  a14=(a14+a15);
  a15=(2.*a14);
  a11=(a15*a06);
  a01=(a01-a10);
  a10=(2.*a01);
  a70=(a10*a13);
  a11=(a11+a70);
  a54=(a54+a02);
  a54=(2.*a54);
  a54=(a00-a54);
  a02=(a54*a17);
  a11=(a11+a02);
  a02=arg[3]? arg[3][8] : 0;
  a70=0.;
  a75=arg[0]? arg[0][0] : 0;
  a76=arg[3]? arg[3][9] : 0;
  a75=(a75-a76);
  a76=(a70<a75);
  a00=(a76?a00:0);
  a76=(!a76);
  a75=(a75<a70);
  a75=(!a75);
  a70=5.0000000000000000e-01;
  a75=(a75?a70:0);
  a76=(a76?a75:0);
  a00=(a00+a76);
  a76=(a02*a00);
  a76=(a11+a76);
  a19=(a15*a19);
  a21=(a10*a21);
  a75=(a19+a21);
  a24=(a54*a24);
  a75=(a75+a24);
  a18=(a18*a75);
  a76=(a76+a18);
  a18=(a30*a75);
  a76=(a76+a18);
  a18=(2.*a35);
  a18=(a18*a42);
  a70=(a44*a66);
  a77=(a44*a49);
  a77=(a70+a77);
  a18=(a18-a77);
  a77=(a40*a41);
  a77=(a77*a37);
  a18=(a18+a77);
  a78=(a23*a18);
  a79=(2.*a52);
  a79=(a79*a42);
  a66=(a58*a66);
  a80=(a58*a49);
  a80=(a66+a80);
  a79=(a79-a80);
  a80=(a56*a41);
  a80=(a80*a37);
  a79=(a79+a80);
  a81=(a51*a79);
  a78=(a78+a81);
  a46=(a46*a37);
  a46=(a46*a47);
  a46=(a46*a33);
  a78=(a78+a46);
  a76=(a76-a78);
  a15=(a15*a76);
  a05=(a05+a15);
  if (res[0]!=0) res[0][0]=a05;
  a12=(a12*a26);
  a05=(a04*a64);
  a12=(a12+a05);
  a10=(a10*a76);
  a12=(a12+a10);
  if (res[0]!=0) res[0][1]=a12;
  a16=(a16*a26);
  a03=(a03*a64);
  a16=(a16+a03);
  a76=(a54*a76);
  a16=(a16+a76);
  if (res[0]!=0) res[0][2]=a16;
  a16=(2.*a56);
  a76=-2.0000000000000009e+00;
  a03=(a76*a40);
  a03=(a16+a03);
  a64=(a03*a11);
  a26=2.0000000000000009e+00;
  a12=(a26*a44);
  a10=(a34*a58);
  a12=(a12+a10);
  a12=(a12*a38);
  a64=(a64+a12);
  a03=(a02*a03);
  a03=(a03*a00);
  a64=(a64+a03);
  a03=(a19*a40);
  a12=(a21*a40);
  a03=(a03+a12);
  a12=(a24*a40);
  a03=(a03+a12);
  a12=(a60*a44);
  a03=(a03-a12);
  a12=(a61*a44);
  a03=(a03-a12);
  a12=(a63*a44);
  a03=(a03-a12);
  a03=(a23*a03);
  a64=(a64+a03);
  a19=(a19*a56);
  a21=(a21*a56);
  a19=(a19+a21);
  a24=(a24*a56);
  a19=(a19+a24);
  a60=(a60*a58);
  a19=(a19-a60);
  a61=(a61*a58);
  a19=(a19-a61);
  a63=(a63*a58);
  a19=(a19-a63);
  a19=(a51*a19);
  a64=(a64+a19);
  a19=(a56*a58);
  a63=(a19*a50);
  a61=(a41*a37);
  a60=casadi_sq(a56);
  a24=(a61*a60);
  a63=(a63+a24);
  a24=(a19*a49);
  a63=(a63-a24);
  a24=casadi_sq(a58);
  a21=(a61*a24);
  a63=(a63-a21);
  a16=(a16*a52);
  a21=(a16*a42);
  a63=(a63+a21);
  a21=(2.*a58);
  a03=(a21*a55);
  a12=(a03*a42);
  a63=(a63+a12);
  a63=(a30*a63);
  a12=7.1288067718055778e-02;
  a12=(a12*a29);
  a05=(a12*a47);
  a05=(a05*a33);
  a43=(a43*a37);
  a45=(a45*a41);
  a43=(a43-a45);
  a43=(a05*a43);
  a63=(a63+a43);
  a43=7.8539816339744861e-01;
  a43=(a43*a28);
  a45=(a43*a29);
  a45=(a45*a33);
  a15=(a40*a44);
  a78=(a15*a50);
  a46=casadi_sq(a40);
  a81=(a61*a46);
  a78=(a78+a81);
  a81=(a15*a49);
  a78=(a78-a81);
  a81=casadi_sq(a44);
  a61=(a61*a81);
  a78=(a78-a61);
  a61=(2.*a40);
  a61=(a61*a35);
  a82=(a61*a42);
  a78=(a78+a82);
  a82=(2.*a44);
  a82=(a82*a39);
  a83=(a82*a42);
  a78=(a78+a83);
  a78=(a45*a78);
  a63=(a63+a78);
  a78=4.4675469440295157e-01;
  a78=(a78*a29);
  a83=(a78*a47);
  a83=(a83*a33);
  a57=(a57*a37);
  a59=(a59*a41);
  a57=(a57-a59);
  a57=(a83*a57);
  a63=(a63+a57);
  a64=(a64-a63);
  if (res[0]!=0) res[0][3]=a64;
  a64=(a76*a44);
  a21=(a21+a64);
  a21=(a21*a07);
  a11=(a28*a11);
  a21=(a21-a11);
  a11=(a02*a28);
  a11=(a11*a00);
  a21=(a21-a11);
  a11=(a48*a75);
  a21=(a21-a11);
  a11=(a20*a44);
  a64=(a22*a44);
  a11=(a11+a64);
  a64=(a25*a44);
  a11=(a11+a64);
  a11=(a23*a11);
  a21=(a21+a11);
  a11=(a20*a58);
  a64=(a22*a58);
  a11=(a11+a64);
  a64=(a25*a58);
  a11=(a11+a64);
  a11=(a51*a11);
  a21=(a21+a11);
  a11=(a42*a37);
  a64=arg[3]? arg[3][14] : 0;
  a63=9.8174770424681035e-02;
  a63=(a63*a28);
  a63=(a63*a29);
  a31=casadi_sq(a31);
  a32=casadi_sq(a32);
  a31=(a31-a32);
  a63=(a63*a31);
  a64=(a64+a63);
  a63=(a11*a64);
  a32=arg[3]? arg[3][15] : 0;
  a57=4.9087385212340517e-02;
  a57=(a57*a28);
  a57=(a57*a29);
  a57=(a57*a31);
  a32=(a32+a57);
  a57=(a11*a32);
  a63=(a63-a57);
  a24=(a11*a24);
  a10=(a10*a52);
  a10=(a10*a37);
  a24=(a24+a10);
  a03=(a03*a41);
  a24=(a24+a03);
  a19=(a19*a42);
  a03=(a19*a41);
  a24=(a24+a03);
  a24=(a30*a24);
  a63=(a63+a24);
  a24=(a44*a50);
  a70=(a70-a24);
  a36=(a36*a42);
  a70=(a70+a36);
  a70=(a70-a77);
  a70=(a05*a70);
  a63=(a63+a70);
  a11=(a11*a81);
  a81=(a34*a44);
  a81=(a81*a35);
  a81=(a81*a37);
  a11=(a11+a81);
  a82=(a82*a41);
  a11=(a11+a82);
  a15=(a15*a42);
  a82=(a15*a41);
  a11=(a11+a82);
  a11=(a45*a11);
  a63=(a63+a11);
  a50=(a58*a50);
  a66=(a66-a50);
  a53=(a53*a42);
  a66=(a66+a53);
  a66=(a66-a80);
  a66=(a83*a66);
  a63=(a63+a66);
  a66=-2.6179938779914941e-01;
  a66=(a66*a29);
  a66=(a66*a42);
  a66=(a66*a37);
  a80=(a28*a47);
  a66=(a66*a80);
  a66=(a66*a33);
  a63=(a63+a66);
  a21=(a21-a63);
  if (res[0]!=0) res[0][4]=a21;
  a28=(a28*a38);
  a26=(a26*a40);
  a38=(a34*a56);
  a26=(a26+a38);
  a26=(a26*a07);
  a28=(a28+a26);
  a48=(a48*a62);
  a28=(a28+a48);
  a48=(a20*a40);
  a26=(a22*a40);
  a48=(a48+a26);
  a26=(a25*a40);
  a48=(a48+a26);
  a48=(a23*a48);
  a28=(a28-a48);
  a20=(a20*a56);
  a22=(a22*a56);
  a20=(a20+a22);
  a25=(a25*a56);
  a20=(a20+a25);
  a20=(a51*a20);
  a28=(a28-a20);
  a20=(a42*a41);
  a32=(a20*a32);
  a64=(a20*a64);
  a32=(a32-a64);
  a38=(a38*a55);
  a38=(a38*a41);
  a60=(a20*a60);
  a38=(a38-a60);
  a16=(a16*a37);
  a38=(a38+a16);
  a19=(a19*a37);
  a38=(a38-a19);
  a38=(a30*a38);
  a32=(a32+a38);
  a38=(a40*a49);
  a38=(a38-a67);
  a38=(a38+a65);
  a38=(a38+a69);
  a05=(a05*a38);
  a32=(a32+a05);
  a34=(a34*a40);
  a34=(a34*a39);
  a34=(a34*a41);
  a20=(a20*a46);
  a34=(a34-a20);
  a61=(a61*a37);
  a34=(a34+a61);
  a15=(a15*a37);
  a34=(a34-a15);
  a34=(a45*a34);
  a32=(a32+a34);
  a49=(a56*a49);
  a49=(a49-a72);
  a49=(a49+a71);
  a49=(a49+a74);
  a83=(a83*a49);
  a32=(a32+a83);
  a83=2.6179938779914941e-01;
  a83=(a83*a29);
  a83=(a83*a42);
  a83=(a83*a41);
  a83=(a83*a80);
  a83=(a83*a33);
  a32=(a32+a83);
  a28=(a28-a32);
  if (res[0]!=0) res[0][5]=a28;
  a28=4.;
  a32=(a28*a09);
  a32=(a32*a06);
  a83=(2.*a04);
  a83=(a83*a13);
  a32=(a32+a83);
  a83=(a28*a08);
  a83=(a83*a17);
  a32=(a32+a83);
  a83=(a51*a62);
  a32=(a32+a83);
  a73=(a30*a73);
  a78=(a78*a42);
  a83=(a78*a41);
  a83=(a83*a47);
  a83=(a83*a33);
  a73=(a73+a83);
  a32=(a32-a73);
  a73=arg[3]? arg[3][6] : 0;
  a27=(a27*a73);
  a27=(a27*a29);
  a27=(a27*a33);
  a83=6.0683609279595496e-01;
  a49=arg[3]? arg[3][3] : 0;
  a83=(a83*a49);
  a74=arg[3]? arg[3][7] : 0;
  a71=(a83*a74);
  a71=(a71/a80);
  a71=(a71*a31);
  a27=(a27+a71);
  a52=(a27*a52);
  a83=(a83/a80);
  a83=(a83*a31);
  a56=(a83*a56);
  a52=(a52+a56);
  a32=(a32-a52);
  if (res[0]!=0) res[0][6]=a32;
  a32=-4.0000000000000018e+00;
  a09=(a32*a09);
  a09=(a09*a06);
  a04=(a76*a04);
  a04=(a04*a13);
  a09=(a09+a04);
  a08=(a32*a08);
  a08=(a08*a17);
  a09=(a09+a08);
  a62=(a23*a62);
  a09=(a09+a62);
  a68=(a45*a68);
  a12=(a12*a42);
  a41=(a12*a41);
  a41=(a41*a47);
  a41=(a41*a33);
  a68=(a68+a41);
  a09=(a09-a68);
  a68=2.3832849272206293e+01;
  a68=(a68*a49);
  a74=(a68*a74);
  a74=(a74/a80);
  a74=(a74*a31);
  a43=(a43*a73);
  a43=(a43*a29);
  a43=(a43*a33);
  a74=(a74+a43);
  a35=(a74*a35);
  a68=(a68/a80);
  a68=(a68*a31);
  a40=(a68*a40);
  a35=(a35+a40);
  a09=(a09-a35);
  if (res[0]!=0) res[0][7]=a09;
  a09=(a28*a14);
  a09=(a09*a06);
  a28=(a28*a01);
  a28=(a28*a13);
  a09=(a09+a28);
  a28=(2.*a54);
  a28=(a28*a17);
  a09=(a09+a28);
  a28=(2.*a02);
  a28=(a28*a00);
  a09=(a09+a28);
  a51=(a51*a75);
  a09=(a09+a51);
  a30=(a30*a79);
  a78=(a78*a37);
  a78=(a78*a47);
  a78=(a78*a33);
  a30=(a30+a78);
  a09=(a09-a30);
  a27=(a27*a55);
  a83=(a83*a58);
  a27=(a27+a83);
  a09=(a09-a27);
  if (res[0]!=0) res[0][8]=a09;
  a14=(a32*a14);
  a14=(a14*a06);
  a32=(a32*a01);
  a32=(a32*a13);
  a14=(a14+a32);
  a54=(a76*a54);
  a54=(a54*a17);
  a14=(a14+a54);
  a76=(a76*a02);
  a76=(a76*a00);
  a14=(a14+a76);
  a23=(a23*a75);
  a14=(a14+a23);
  a45=(a45*a18);
  a12=(a12*a37);
  a12=(a12*a47);
  a12=(a12*a33);
  a45=(a45+a12);
  a14=(a14-a45);
  a74=(a74*a39);
  a68=(a68*a44);
  a74=(a74+a68);
  a14=(a14-a74);
  if (res[0]!=0) res[0][9]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void force_incref(void) {
}

CASADI_SYMBOL_EXPORT void force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int force_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "v";
    case 3: return "p";
    case 4: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "f";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s8;
    case 2: return casadi_s11;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* force_jac_q:(t,q[11],v[10],p[16],u[3])->(df_dq[10x11]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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
  a000=0.;
  if (res[0]!=0) res[0][0]=a000;
  if (res[0]!=0) res[0][1]=a000;
  if (res[0]!=0) res[0][2]=a000;
  if (res[0]!=0) res[0][3]=a000;
  if (res[0]!=0) res[0][4]=a000;
  if (res[0]!=0) res[0][5]=a000;
  if (res[0]!=0) res[0][6]=a000;
  if (res[0]!=0) res[0][7]=a000;
  if (res[0]!=0) res[0][8]=a000;
  if (res[0]!=0) res[0][9]=a000;
  if (res[0]!=0) res[0][10]=a000;
  if (res[0]!=0) res[0][11]=a000;
  if (res[0]!=0) res[0][12]=a000;
  if (res[0]!=0) res[0][13]=a000;
  if (res[0]!=0) res[0][14]=a000;
  if (res[0]!=0) res[0][15]=a000;
  if (res[0]!=0) res[0][16]=a000;
  if (res[0]!=0) res[0][17]=a000;
  if (res[0]!=0) res[0][18]=a000;
  if (res[0]!=0) res[0][19]=a000;
  if (res[0]!=0) res[0][20]=a000;
  if (res[0]!=0) res[0][21]=a000;
  if (res[0]!=0) res[0][22]=a000;
  if (res[0]!=0) res[0][23]=a000;
  if (res[0]!=0) res[0][24]=a000;
  if (res[0]!=0) res[0][25]=a000;
  if (res[0]!=0) res[0][26]=a000;
  if (res[0]!=0) res[0][27]=a000;
  if (res[0]!=0) res[0][28]=a000;
  if (res[0]!=0) res[0][29]=a000;
  a001=1.;
  a002=arg[1]? arg[1][5] : 0;
  a003=casadi_sq(a002);
  a004=arg[1]? arg[1][6] : 0;
  a005=casadi_sq(a004);
  a006=(a003+a005);
  a006=(2.*a006);
  a006=(a001-a006);
  a007=arg[4]? arg[4][1] : 0;
  a008=(2.*a004);
  a009=(a007*a008);
  a010=arg[4]? arg[4][2] : 0;
  a011=(-a002);
  a011=(2.*a011);
  a012=(a010*a011);
  a012=(a009+a012);
  a013=arg[3]? arg[3][13] : 0;
  a014=arg[3]? arg[3][11] : 0;
  a015=(a014*a008);
  a016=arg[3]? arg[3][12] : 0;
  a017=(a016*a011);
  a018=(a015+a017);
  a019=(a013*a018);
  a019=(a012+a019);
  a020=7.8539816339744828e-01;
  a021=arg[3]? arg[3][0] : 0;
  a020=(a020*a021);
  a022=arg[3]? arg[3][5] : 0;
  a020=(a020*a022);
  a023=arg[3]? arg[3][1] : 0;
  a023=casadi_sq(a023);
  a024=arg[3]? arg[3][2] : 0;
  a024=casadi_sq(a024);
  a025=(a023-a024);
  a020=(a020*a025);
  a018=(a020*a018);
  a019=(a019+a018);
  a018=(a006*a019);
  a026=arg[1]? arg[1][4] : 0;
  a027=(a026*a002);
  a028=arg[1]? arg[1][3] : 0;
  a029=(a028*a004);
  a030=(a027-a029);
  a030=(2.*a030);
  a031=arg[4]? arg[4][0] : 0;
  a032=(a030*a031);
  a033=casadi_sq(a026);
  a005=(a033+a005);
  a005=(2.*a005);
  a005=(a001-a005);
  a034=(a005*a007);
  a032=(a032+a034);
  a034=(a002*a004);
  a035=(a028*a026);
  a036=(a034+a035);
  a036=(2.*a036);
  a037=(a036*a010);
  a032=(a032+a037);
  a037=arg[3]? arg[3][10] : 0;
  a038=(a030*a037);
  a039=(a005*a014);
  a038=(a038+a039);
  a039=(a036*a016);
  a038=(a038+a039);
  a039=(a013*a038);
  a039=(a032+a039);
  a040=(a020*a038);
  a039=(a039+a040);
  a040=3.4081245505218649e-01;
  a040=(a040*a021);
  a040=(a040*a022);
  a040=(a040*a025);
  a041=-2.;
  a042=arg[2]? arg[2][9] : 0;
  a043=(a041*a042);
  a044=arg[2]? arg[2][3] : 0;
  a045=(a043*a044);
  a046=arg[1]? arg[1][8] : 0;
  a047=casadi_sq(a044);
  a048=(a046*a047);
  a049=arg[2]? arg[2][5] : 0;
  a050=casadi_sq(a049);
  a051=(a046*a050);
  a048=(a048+a051);
  a045=(a045-a048);
  a048=arg[1]? arg[1][10] : 0;
  a051=arg[2]? arg[2][4] : 0;
  a052=(a048*a051);
  a052=(a052*a049);
  a045=(a045+a052);
  a045=(a040*a045);
  a052=6.1496028714886497e-01;
  a052=(a052*a021);
  a052=(a052*a022);
  a052=(a052*a025);
  a053=arg[2]? arg[2][8] : 0;
  a054=(a041*a053);
  a055=(a054*a044);
  a056=arg[1]? arg[1][7] : 0;
  a057=(a056*a047);
  a058=(a056*a050);
  a057=(a057+a058);
  a055=(a055-a057);
  a057=arg[1]? arg[1][9] : 0;
  a058=(a057*a051);
  a058=(a058*a049);
  a055=(a055+a058);
  a055=(a052*a055);
  a045=(a045+a055);
  a055=3.9269908169872414e-01;
  a055=(a055*a022);
  a058=(a055*a044);
  a059=(a058*a051);
  a060=casadi_sq(a021);
  a059=(a059*a060);
  a059=(a059*a025);
  a045=(a045+a059);
  a039=(a039-a045);
  a045=(-a004);
  a045=(2.*a045);
  a059=(a039*a045);
  a061=(a031*a045);
  a062=(2.*a026);
  a063=(a010*a062);
  a061=(a061+a063);
  a045=(a037*a045);
  a064=(a016*a062);
  a065=(a045+a064);
  a066=(a013*a065);
  a066=(a061+a066);
  a067=(a020*a065);
  a066=(a066+a067);
  a067=(a030*a066);
  a059=(a059+a067);
  a018=(a018+a059);
  a059=(a026*a004);
  a067=(a028*a002);
  a068=(a059+a067);
  a068=(2.*a068);
  a069=(a068*a031);
  a034=(a034-a035);
  a034=(2.*a034);
  a035=(a034*a007);
  a069=(a069+a035);
  a033=(a033+a003);
  a033=(2.*a033);
  a033=(a001-a033);
  a003=(a033*a010);
  a069=(a069+a003);
  a003=arg[3]? arg[3][8] : 0;
  a035=arg[0]? arg[0][0] : 0;
  a070=arg[3]? arg[3][9] : 0;
  a035=(a035-a070);
  a070=(a000<a035);
  a001=(a070?a001:0);
  a070=(!a070);
  a035=(a035<a000);
  a035=(!a035);
  a071=5.0000000000000000e-01;
  a035=(a035?a071:0);
  a070=(a070?a035:0);
  a001=(a001+a070);
  a070=(a003*a001);
  a070=(a069+a070);
  a035=(a068*a037);
  a071=(a034*a014);
  a035=(a035+a071);
  a071=(a033*a016);
  a035=(a035+a071);
  a071=(a013*a035);
  a070=(a070+a071);
  a071=(a020*a035);
  a070=(a070+a071);
  a071=arg[2]? arg[2][7] : 0;
  a072=(2.*a071);
  a073=(a072*a044);
  a074=(a048*a047);
  a075=casadi_sq(a051);
  a076=(a048*a075);
  a074=(a074+a076);
  a073=(a073-a074);
  a074=(a046*a051);
  a074=(a074*a049);
  a073=(a073+a074);
  a073=(a040*a073);
  a074=arg[2]? arg[2][6] : 0;
  a076=(2.*a074);
  a077=(a076*a044);
  a078=(a057*a047);
  a079=(a057*a075);
  a078=(a078+a079);
  a077=(a077-a078);
  a078=(a056*a051);
  a078=(a078*a049);
  a077=(a077+a078);
  a077=(a052*a077);
  a073=(a073+a077);
  a058=(a058*a049);
  a058=(a058*a060);
  a058=(a058*a025);
  a073=(a073+a058);
  a070=(a070-a073);
  a073=(2.*a002);
  a058=(a070*a073);
  a077=(a031*a073);
  a078=(-a026);
  a078=(2.*a078);
  a079=(a007*a078);
  a079=(a077+a079);
  a080=(a037*a073);
  a081=(a014*a078);
  a082=(a080+a081);
  a083=(a013*a082);
  a083=(a079+a083);
  a084=(a020*a082);
  a083=(a083+a084);
  a084=(a068*a083);
  a084=(a058+a084);
  a018=(a018+a084);
  if (res[0]!=0) res[0][30]=a018;
  a018=(a006*a031);
  a027=(a027+a029);
  a027=(2.*a027);
  a029=(a027*a007);
  a018=(a018+a029);
  a059=(a059-a067);
  a059=(2.*a059);
  a067=(a059*a010);
  a018=(a018+a067);
  a067=(a006*a037);
  a029=(a027*a014);
  a067=(a067+a029);
  a029=(a059*a016);
  a067=(a067+a029);
  a029=(a013*a067);
  a029=(a018+a029);
  a084=(a020*a067);
  a029=(a029+a084);
  a071=(a041*a071);
  a084=(a071*a049);
  a042=(2.*a042);
  a085=(a042*a051);
  a084=(a084+a085);
  a085=(a046*a044);
  a085=(a085*a051);
  a084=(a084+a085);
  a085=(a048*a044);
  a085=(a085*a049);
  a084=(a084+a085);
  a084=(a040*a084);
  a055=(a055*a060);
  a055=(a055*a025);
  a085=(a075+a050);
  a085=(a055*a085);
  a084=(a084-a085);
  a074=(a041*a074);
  a085=(a074*a049);
  a053=(2.*a053);
  a086=(a053*a051);
  a085=(a085+a086);
  a086=(a056*a044);
  a086=(a086*a051);
  a085=(a085+a086);
  a086=(a057*a044);
  a086=(a086*a049);
  a085=(a085+a086);
  a085=(a052*a085);
  a084=(a084+a085);
  a029=(a029-a084);
  a084=(a029*a008);
  a085=(a027*a019);
  a085=(a084+a085);
  a086=(a005*a066);
  a085=(a085+a086);
  a078=(a070*a078);
  a086=(a034*a083);
  a078=(a078+a086);
  a085=(a085+a078);
  if (res[0]!=0) res[0][31]=a085;
  a011=(a029*a011);
  a019=(a059*a019);
  a011=(a011+a019);
  a019=(a039*a062);
  a066=(a036*a066);
  a066=(a019+a066);
  a011=(a011+a066);
  a083=(a033*a083);
  a011=(a011+a083);
  if (res[0]!=0) res[0][32]=a011;
  a011=(2.*a056);
  a083=-2.0000000000000009e+00;
  a066=(a083*a046);
  a066=(a011+a066);
  a085=(a066*a079);
  a078=2.0000000000000009e+00;
  a086=(a078*a048);
  a087=(a041*a057);
  a086=(a086+a087);
  a087=(a086*a061);
  a085=(a085+a087);
  a087=(a046*a080);
  a088=(a046*a081);
  a087=(a087+a088);
  a088=(a048*a045);
  a087=(a087-a088);
  a088=(a048*a064);
  a087=(a087-a088);
  a087=(a040*a087);
  a085=(a085+a087);
  a087=(a056*a080);
  a081=(a056*a081);
  a087=(a087+a081);
  a045=(a057*a045);
  a087=(a087-a045);
  a045=(a057*a064);
  a087=(a087-a045);
  a087=(a052*a087);
  a085=(a085+a087);
  if (res[0]!=0) res[0][33]=a085;
  a085=(2.*a057);
  a087=(a083*a048);
  a087=(a085+a087);
  a081=(a087*a012);
  a079=(a021*a079);
  a081=(a081-a079);
  a079=(a055*a082);
  a081=(a081-a079);
  a079=(a048*a015);
  a089=(a048*a017);
  a079=(a079+a089);
  a079=(a040*a079);
  a081=(a081+a079);
  a079=(a057*a015);
  a089=(a057*a017);
  a079=(a079+a089);
  a079=(a052*a079);
  a081=(a081+a079);
  if (res[0]!=0) res[0][34]=a081;
  a061=(a021*a061);
  a081=(a078*a046);
  a079=(a041*a056);
  a081=(a081+a079);
  a012=(a081*a012);
  a061=(a061+a012);
  a012=(a055*a065);
  a061=(a061+a012);
  a012=(a046*a015);
  a079=(a046*a017);
  a079=(a012+a079);
  a079=(a040*a079);
  a061=(a061-a079);
  a079=(a056*a015);
  a017=(a056*a017);
  a017=(a079+a017);
  a017=(a052*a017);
  a061=(a061-a017);
  if (res[0]!=0) res[0][35]=a061;
  a061=4.;
  a017=(a061*a026);
  a089=(a010*a017);
  a090=(a061*a004);
  a091=(a031*a090);
  a092=(a089-a091);
  a093=(a052*a065);
  a092=(a092+a093);
  if (res[0]!=0) res[0][36]=a092;
  a092=-4.0000000000000018e+00;
  a093=(a092*a026);
  a094=(a010*a093);
  a095=(a092*a004);
  a096=(a031*a095);
  a094=(a094-a096);
  a065=(a040*a065);
  a094=(a094+a065);
  if (res[0]!=0) res[0][37]=a094;
  a094=(a061*a002);
  a065=(a031*a094);
  a097=(a007*a017);
  a098=(a065-a097);
  a099=(a052*a082);
  a098=(a098+a099);
  if (res[0]!=0) res[0][38]=a098;
  a098=(a092*a002);
  a099=(a031*a098);
  a100=(a007*a093);
  a100=(a099-a100);
  a082=(a040*a082);
  a100=(a100+a082);
  if (res[0]!=0) res[0][39]=a100;
  a100=(a007*a073);
  a082=(a010*a008);
  a101=(a100+a082);
  a102=(a014*a073);
  a103=(a016*a008);
  a104=(a102+a103);
  a105=(a013*a104);
  a105=(a101+a105);
  a104=(a020*a104);
  a105=(a105+a104);
  a104=(a006*a105);
  a106=(a039*a073);
  a077=(a077-a097);
  a097=(2.*a028);
  a107=(a010*a097);
  a077=(a077+a107);
  a107=(a014*a017);
  a108=(a080-a107);
  a109=(a016*a097);
  a108=(a108+a109);
  a110=(a013*a108);
  a110=(a077+a110);
  a111=(a020*a108);
  a110=(a110+a111);
  a111=(a030*a110);
  a111=(a106+a111);
  a104=(a104+a111);
  a111=(a070*a008);
  a112=(a031*a008);
  a113=(-a028);
  a113=(2.*a113);
  a114=(a007*a113);
  a112=(a112+a114);
  a112=(a112-a089);
  a089=(a037*a008);
  a114=(a014*a113);
  a115=(a089+a114);
  a116=(a016*a017);
  a115=(a115-a116);
  a117=(a013*a115);
  a117=(a112+a117);
  a118=(a020*a115);
  a117=(a117+a118);
  a118=(a068*a117);
  a118=(a111+a118);
  a104=(a104+a118);
  if (res[0]!=0) res[0][40]=a104;
  a104=(a029*a073);
  a118=(a027*a105);
  a104=(a104+a118);
  a118=(a005*a110);
  a119=(a039*a017);
  a118=(a118-a119);
  a104=(a104+a118);
  a118=(a070*a113);
  a119=(a034*a117);
  a118=(a118+a119);
  a104=(a104+a118);
  if (res[0]!=0) res[0][41]=a104;
  a105=(a059*a105);
  a084=(a084+a105);
  a105=(a039*a097);
  a110=(a036*a110);
  a105=(a105+a110);
  a084=(a084+a105);
  a117=(a033*a117);
  a105=(a070*a017);
  a117=(a117-a105);
  a084=(a084+a117);
  if (res[0]!=0) res[0][42]=a084;
  a084=(a066*a112);
  a117=(a086*a077);
  a084=(a084+a117);
  a117=(a046*a089);
  a105=(a046*a114);
  a117=(a117+a105);
  a105=(a046*a116);
  a117=(a117-a105);
  a105=(a048*a080);
  a117=(a117-a105);
  a105=(a048*a107);
  a117=(a117+a105);
  a105=(a048*a109);
  a117=(a117-a105);
  a117=(a040*a117);
  a084=(a084+a117);
  a089=(a056*a089);
  a114=(a056*a114);
  a089=(a089+a114);
  a116=(a056*a116);
  a089=(a089-a116);
  a080=(a057*a080);
  a089=(a089-a080);
  a107=(a057*a107);
  a089=(a089+a107);
  a109=(a057*a109);
  a089=(a089-a109);
  a089=(a052*a089);
  a084=(a084+a089);
  if (res[0]!=0) res[0][43]=a084;
  a084=(a087*a101);
  a112=(a021*a112);
  a084=(a084-a112);
  a112=(a055*a115);
  a084=(a084-a112);
  a112=(a048*a102);
  a089=(a048*a103);
  a112=(a112+a089);
  a112=(a040*a112);
  a084=(a084+a112);
  a112=(a057*a102);
  a109=(a057*a103);
  a112=(a112+a109);
  a112=(a052*a112);
  a084=(a084+a112);
  if (res[0]!=0) res[0][44]=a084;
  a077=(a021*a077);
  a101=(a081*a101);
  a077=(a077+a101);
  a101=(a055*a108);
  a077=(a077+a101);
  a101=(a046*a102);
  a084=(a046*a103);
  a084=(a101+a084);
  a084=(a040*a084);
  a077=(a077-a084);
  a084=(a056*a102);
  a112=(a056*a103);
  a112=(a084+a112);
  a112=(a052*a112);
  a077=(a077-a112);
  if (res[0]!=0) res[0][45]=a077;
  a077=(-a017);
  a077=(2.*a077);
  a112=(a007*a077);
  a112=(a065+a112);
  a061=(a061*a028);
  a107=(a010*a061);
  a112=(a112+a107);
  a107=(a052*a108);
  a112=(a112+a107);
  if (res[0]!=0) res[0][46]=a112;
  a112=-8.0000000000000036e+00;
  a026=(a112*a026);
  a107=(a007*a026);
  a099=(a099-a107);
  a092=(a092*a028);
  a028=(a010*a092);
  a099=(a099+a028);
  a108=(a040*a108);
  a099=(a099+a108);
  if (res[0]!=0) res[0][47]=a099;
  a099=(a007*a061);
  a099=(a091-a099);
  a077=(a010*a077);
  a099=(a099+a077);
  a077=(a052*a115);
  a099=(a099+a077);
  if (res[0]!=0) res[0][48]=a099;
  a099=(a007*a092);
  a096=(a096-a099);
  a026=(a010*a026);
  a096=(a096-a026);
  a115=(a040*a115);
  a096=(a096+a115);
  if (res[0]!=0) res[0][49]=a096;
  a096=(a007*a062);
  a096=(a096-a065);
  a065=(a010*a113);
  a096=(a096+a065);
  a065=(a014*a062);
  a115=(a037*a094);
  a026=(a065-a115);
  a099=(a016*a113);
  a026=(a026+a099);
  a077=(a013*a026);
  a077=(a096+a077);
  a026=(a020*a026);
  a077=(a077+a026);
  a026=(a006*a077);
  a108=(a029*a094);
  a026=(a026-a108);
  a108=(a031*a062);
  a082=(a108+a082);
  a028=(a037*a062);
  a103=(a028+a103);
  a107=(a013*a103);
  a107=(a082+a107);
  a080=(a020*a103);
  a107=(a107+a080);
  a080=(a030*a107);
  a019=(a019+a080);
  a026=(a026+a019);
  a019=(a070*a097);
  a080=(a031*a097);
  a080=(a080+a009);
  a009=(a010*a094);
  a080=(a080-a009);
  a116=(a037*a097);
  a015=(a116+a015);
  a114=(a016*a094);
  a015=(a015-a114);
  a117=(a013*a015);
  a117=(a080+a117);
  a105=(a020*a015);
  a117=(a117+a105);
  a105=(a068*a117);
  a019=(a019+a105);
  a026=(a026+a019);
  if (res[0]!=0) res[0][50]=a026;
  a026=(a029*a062);
  a019=(a027*a077);
  a019=(a026+a019);
  a105=(a005*a107);
  a019=(a019+a105);
  a105=(a034*a117);
  a111=(a111+a105);
  a019=(a019+a111);
  if (res[0]!=0) res[0][51]=a019;
  a019=(a029*a113);
  a077=(a059*a077);
  a019=(a019+a077);
  a008=(a039*a008);
  a107=(a036*a107);
  a008=(a008+a107);
  a019=(a019+a008);
  a117=(a033*a117);
  a008=(a070*a094);
  a117=(a117-a008);
  a019=(a019+a117);
  if (res[0]!=0) res[0][52]=a019;
  a019=(a066*a080);
  a117=(a086*a082);
  a019=(a019+a117);
  a117=(a046*a116);
  a117=(a117+a012);
  a012=(a046*a114);
  a117=(a117-a012);
  a012=(a048*a028);
  a117=(a117-a012);
  a117=(a117-a089);
  a117=(a040*a117);
  a019=(a019+a117);
  a116=(a056*a116);
  a116=(a116+a079);
  a114=(a056*a114);
  a116=(a116-a114);
  a114=(a057*a028);
  a116=(a116-a114);
  a116=(a116-a109);
  a116=(a052*a116);
  a019=(a019+a116);
  if (res[0]!=0) res[0][53]=a019;
  a019=(a087*a096);
  a080=(a021*a080);
  a019=(a019-a080);
  a080=(a055*a015);
  a019=(a019-a080);
  a080=(a048*a065);
  a116=(a048*a115);
  a080=(a080-a116);
  a116=(a048*a099);
  a080=(a080+a116);
  a080=(a040*a080);
  a019=(a019+a080);
  a080=(a057*a065);
  a116=(a057*a115);
  a080=(a080-a116);
  a116=(a057*a099);
  a080=(a080+a116);
  a080=(a052*a080);
  a019=(a019+a080);
  if (res[0]!=0) res[0][54]=a019;
  a082=(a021*a082);
  a096=(a081*a096);
  a082=(a082+a096);
  a096=(a055*a103);
  a082=(a082+a096);
  a096=(a046*a065);
  a019=(a046*a115);
  a096=(a096-a019);
  a019=(a046*a099);
  a096=(a096+a019);
  a096=(a040*a096);
  a082=(a082-a096);
  a065=(a056*a065);
  a115=(a056*a115);
  a065=(a065-a115);
  a099=(a056*a099);
  a065=(a065+a099);
  a065=(a052*a065);
  a082=(a082-a065);
  if (res[0]!=0) res[0][55]=a082;
  a017=(a031*a017);
  a082=(a010*a090);
  a082=(a017+a082);
  a065=(a052*a103);
  a082=(a082+a065);
  if (res[0]!=0) res[0][56]=a082;
  a093=(a031*a093);
  a082=(a010*a095);
  a082=(a093+a082);
  a103=(a040*a103);
  a082=(a082+a103);
  if (res[0]!=0) res[0][57]=a082;
  a061=(a031*a061);
  a082=(a007*a090);
  a103=(a061+a082);
  a065=(-a094);
  a065=(2.*a065);
  a065=(a010*a065);
  a103=(a103+a065);
  a065=(a052*a015);
  a103=(a103+a065);
  if (res[0]!=0) res[0][58]=a103;
  a092=(a031*a092);
  a095=(a007*a095);
  a095=(a092+a095);
  a002=(a112*a002);
  a002=(a010*a002);
  a095=(a095-a002);
  a015=(a040*a015);
  a095=(a095+a015);
  if (res[0]!=0) res[0][59]=a095;
  a095=(a007*a097);
  a095=(a095-a091);
  a095=(a095+a063);
  a063=(a014*a097);
  a091=(a037*a090);
  a015=(a063-a091);
  a015=(a015+a064);
  a002=(a013*a015);
  a002=(a095+a002);
  a015=(a020*a015);
  a002=(a002+a015);
  a015=(a006*a002);
  a103=(a029*a090);
  a015=(a015-a103);
  a103=(a039*a113);
  a031=(a031*a113);
  a031=(a031-a082);
  a082=(a010*a073);
  a031=(a031+a082);
  a037=(a037*a113);
  a014=(a014*a090);
  a113=(a037-a014);
  a016=(a016*a073);
  a113=(a113+a016);
  a073=(a013*a113);
  a073=(a031+a073);
  a082=(a020*a113);
  a073=(a073+a082);
  a082=(a030*a073);
  a103=(a103+a082);
  a015=(a015+a103);
  a070=(a070*a062);
  a108=(a108+a100);
  a102=(a028+a102);
  a013=(a013*a102);
  a013=(a108+a013);
  a100=(a020*a102);
  a013=(a013+a100);
  a100=(a068*a013);
  a070=(a070+a100);
  a015=(a015+a070);
  if (res[0]!=0) res[0][60]=a015;
  a029=(a029*a097);
  a097=(a027*a002);
  a029=(a029+a097);
  a097=(a005*a073);
  a039=(a039*a090);
  a097=(a097-a039);
  a029=(a029+a097);
  a097=(a034*a013);
  a058=(a058+a097);
  a029=(a029+a058);
  if (res[0]!=0) res[0][61]=a029;
  a002=(a059*a002);
  a026=(a026+a002);
  a073=(a036*a073);
  a106=(a106+a073);
  a026=(a026+a106);
  a013=(a033*a013);
  a026=(a026+a013);
  if (res[0]!=0) res[0][62]=a026;
  a066=(a066*a108);
  a086=(a086*a031);
  a066=(a066+a086);
  a086=(a046*a028);
  a086=(a086+a101);
  a101=(a048*a037);
  a086=(a086-a101);
  a101=(a048*a014);
  a086=(a086+a101);
  a101=(a048*a016);
  a086=(a086-a101);
  a086=(a040*a086);
  a066=(a066+a086);
  a028=(a056*a028);
  a028=(a028+a084);
  a037=(a057*a037);
  a028=(a028-a037);
  a014=(a057*a014);
  a028=(a028+a014);
  a016=(a057*a016);
  a028=(a028-a016);
  a028=(a052*a028);
  a066=(a066+a028);
  if (res[0]!=0) res[0][63]=a066;
  a087=(a087*a095);
  a108=(a021*a108);
  a087=(a087-a108);
  a108=(a055*a102);
  a087=(a087-a108);
  a108=(a048*a063);
  a066=(a048*a091);
  a108=(a108-a066);
  a108=(a108+a088);
  a108=(a040*a108);
  a087=(a087+a108);
  a108=(a057*a063);
  a088=(a057*a091);
  a108=(a108-a088);
  a108=(a108+a045);
  a108=(a052*a108);
  a087=(a087+a108);
  if (res[0]!=0) res[0][64]=a087;
  a031=(a021*a031);
  a081=(a081*a095);
  a031=(a031+a081);
  a055=(a055*a113);
  a031=(a031+a055);
  a055=(a046*a063);
  a081=(a046*a091);
  a055=(a055-a081);
  a081=(a046*a064);
  a055=(a055+a081);
  a055=(a040*a055);
  a031=(a031-a055);
  a063=(a056*a063);
  a091=(a056*a091);
  a063=(a063-a091);
  a064=(a056*a064);
  a063=(a063+a064);
  a063=(a052*a063);
  a031=(a031-a063);
  if (res[0]!=0) res[0][65]=a031;
  a090=(-a090);
  a090=(2.*a090);
  a090=(a007*a090);
  a090=(a090-a061);
  a090=(a090+a009);
  a009=(a052*a113);
  a090=(a090+a009);
  if (res[0]!=0) res[0][66]=a090;
  a010=(a010*a098);
  a112=(a112*a004);
  a112=(a007*a112);
  a092=(a092+a112);
  a010=(a010-a092);
  a113=(a040*a113);
  a010=(a010+a113);
  if (res[0]!=0) res[0][67]=a010;
  a094=(a007*a094);
  a017=(a017+a094);
  a094=(a052*a102);
  a017=(a017+a094);
  if (res[0]!=0) res[0][68]=a017;
  a007=(a007*a098);
  a093=(a093+a007);
  a102=(a040*a102);
  a093=(a093+a102);
  if (res[0]!=0) res[0][69]=a093;
  a093=(a047+a050);
  a102=(a052*a093);
  a007=(a030*a102);
  a098=(a051*a044);
  a017=(a052*a098);
  a094=(a006*a017);
  a007=(a007-a094);
  a094=(a049*a051);
  a010=(a052*a094);
  a113=(a068*a010);
  a007=(a007-a113);
  if (res[0]!=0) res[0][70]=a007;
  a007=(a005*a102);
  a113=(a027*a017);
  a007=(a007-a113);
  a113=(a034*a010);
  a007=(a007-a113);
  if (res[0]!=0) res[0][71]=a007;
  a102=(a036*a102);
  a017=(a059*a017);
  a102=(a102-a017);
  a017=(a033*a010);
  a102=(a102-a017);
  if (res[0]!=0) res[0][72]=a102;
  a102=(2.*a069);
  a017=(2.*a003);
  a017=(a001*a017);
  a102=(a102+a017);
  a017=(a052*a035);
  a102=(a102+a017);
  a017=(a050*a057);
  a007=(a051*a049);
  a113=(a007*a011);
  a017=(a017+a113);
  a113=(a075*a057);
  a017=(a017-a113);
  a113=(a044*a076);
  a017=(a017+a113);
  a017=(a020*a017);
  a113=4.4675469440295157e-01;
  a113=(a113*a022);
  a113=(a113*a060);
  a113=(a113*a025);
  a092=(a049*a044);
  a112=(a113*a092);
  a017=(a017+a112);
  a102=(a102-a017);
  if (res[0]!=0) res[0][73]=a102;
  a057=(a044*a057);
  a102=(a051*a057);
  a102=(a020*a102);
  a017=(a113*a094);
  a102=(a102-a017);
  a102=(-a102);
  if (res[0]!=0) res[0][74]=a102;
  a102=(a041*a018);
  a112=(a052*a067);
  a102=(a102-a112);
  a054=(a051*a054);
  a004=(a044*a051);
  a011=(a004*a011);
  a054=(a054-a011);
  a076=(a049*a076);
  a054=(a054+a076);
  a057=(a049*a057);
  a054=(a054-a057);
  a054=(a020*a054);
  a057=(a075-a047);
  a076=(a113*a057);
  a054=(a054+a076);
  a102=(a102-a054);
  if (res[0]!=0) res[0][75]=a102;
  a102=(a020*a093);
  a054=6.0683609279595496e-01;
  a076=arg[3]? arg[3][3] : 0;
  a054=(a054*a076);
  a011=(a021*a060);
  a054=(a054/a011);
  a023=casadi_sq(a023);
  a024=casadi_sq(a024);
  a023=(a023-a024);
  a054=(a054*a023);
  a102=(a102-a054);
  if (res[0]!=0) res[0][76]=a102;
  if (res[0]!=0) res[0][77]=a000;
  a102=(a020*a094);
  a102=(-a102);
  if (res[0]!=0) res[0][78]=a102;
  if (res[0]!=0) res[0][79]=a000;
  a024=(a040*a093);
  a090=(a030*a024);
  a009=(a040*a098);
  a061=(a006*a009);
  a090=(a090-a061);
  a061=(a040*a094);
  a031=(a068*a061);
  a090=(a090-a031);
  if (res[0]!=0) res[0][80]=a090;
  a090=(a005*a024);
  a031=(a027*a009);
  a090=(a090-a031);
  a031=(a034*a061);
  a090=(a090-a031);
  if (res[0]!=0) res[0][81]=a090;
  a024=(a036*a024);
  a009=(a059*a009);
  a024=(a024-a009);
  a009=(a033*a061);
  a024=(a024-a009);
  if (res[0]!=0) res[0][82]=a024;
  a069=(a083*a069);
  a003=(a083*a003);
  a001=(a001*a003);
  a069=(a069+a001);
  a035=(a040*a035);
  a069=(a069+a035);
  a035=7.1288067718055778e-02;
  a035=(a035*a022);
  a035=(a035*a060);
  a035=(a035*a025);
  a060=(a035*a092);
  a001=7.8539816339744861e-01;
  a001=(a001*a021);
  a001=(a001*a022);
  a001=(a001*a025);
  a025=(a050*a048);
  a022=(2.*a046);
  a021=(a007*a022);
  a025=(a025+a021);
  a021=(a075*a048);
  a025=(a025-a021);
  a021=(a044*a072);
  a025=(a025+a021);
  a025=(a001*a025);
  a060=(a060+a025);
  a069=(a069-a060);
  if (res[0]!=0) res[0][83]=a069;
  a069=(a044*a048);
  a060=(a051*a069);
  a060=(a001*a060);
  a025=(a035*a094);
  a060=(a060-a025);
  a060=(-a060);
  if (res[0]!=0) res[0][84]=a060;
  a060=(a078*a018);
  a067=(a040*a067);
  a060=(a060-a067);
  a057=(a035*a057);
  a043=(a051*a043);
  a004=(a004*a022);
  a043=(a043-a004);
  a072=(a049*a072);
  a043=(a043+a072);
  a069=(a049*a069);
  a043=(a043-a069);
  a043=(a001*a043);
  a057=(a057+a043);
  a060=(a060-a057);
  if (res[0]!=0) res[0][85]=a060;
  if (res[0]!=0) res[0][86]=a000;
  a093=(a001*a093);
  a060=2.3832849272206293e+01;
  a060=(a060*a076);
  a060=(a060/a011);
  a060=(a060*a023);
  a093=(a093-a060);
  if (res[0]!=0) res[0][87]=a093;
  if (res[0]!=0) res[0][88]=a000;
  a094=(a001*a094);
  a094=(-a094);
  if (res[0]!=0) res[0][89]=a094;
  a093=(a047+a075);
  a023=(a052*a093);
  a011=(a068*a023);
  a076=(a052*a092);
  a057=(a006*a076);
  a043=(a030*a010);
  a057=(a057+a043);
  a011=(a011-a057);
  if (res[0]!=0) res[0][90]=a011;
  a011=(a034*a023);
  a057=(a027*a076);
  a043=(a005*a010);
  a057=(a057+a043);
  a011=(a011-a057);
  if (res[0]!=0) res[0][91]=a011;
  a023=(a033*a023);
  a076=(a059*a076);
  a010=(a036*a010);
  a076=(a076+a010);
  a023=(a023-a076);
  if (res[0]!=0) res[0][92]=a023;
  a041=(a041*a032);
  a052=(a052*a038);
  a041=(a041-a052);
  a052=(a050*a056);
  a023=(a075*a056);
  a052=(a052-a023);
  a023=(a007*a085);
  a052=(a052-a023);
  a023=(a044*a053);
  a052=(a052+a023);
  a052=(a020*a052);
  a023=(a113*a098);
  a052=(a052-a023);
  a041=(a041-a052);
  if (res[0]!=0) res[0][93]=a041;
  a041=(2.*a018);
  a041=(a041+a112);
  a112=(a044*a049);
  a085=(a112*a085);
  a074=(a049*a074);
  a085=(a085+a074);
  a053=(a051*a053);
  a085=(a085+a053);
  a056=(a044*a056);
  a053=(a051*a056);
  a085=(a085+a053);
  a085=(a020*a085);
  a047=(a047-a050);
  a113=(a113*a047);
  a085=(a085+a113);
  a041=(a041-a085);
  if (res[0]!=0) res[0][94]=a041;
  a056=(a049*a056);
  a056=(a020*a056);
  a017=(a017-a056);
  a017=(-a017);
  if (res[0]!=0) res[0][95]=a017;
  if (res[0]!=0) res[0][96]=a102;
  if (res[0]!=0) res[0][97]=a000;
  a020=(a020*a093);
  a020=(a020-a054);
  if (res[0]!=0) res[0][98]=a020;
  if (res[0]!=0) res[0][99]=a000;
  a020=(a040*a093);
  a068=(a068*a020);
  a092=(a040*a092);
  a006=(a006*a092);
  a030=(a030*a061);
  a006=(a006+a030);
  a068=(a068-a006);
  if (res[0]!=0) res[0][100]=a068;
  a034=(a034*a020);
  a027=(a027*a092);
  a005=(a005*a061);
  a027=(a027+a005);
  a034=(a034-a027);
  if (res[0]!=0) res[0][101]=a034;
  a033=(a033*a020);
  a059=(a059*a092);
  a036=(a036*a061);
  a059=(a059+a036);
  a033=(a033-a059);
  if (res[0]!=0) res[0][102]=a033;
  a078=(a078*a032);
  a040=(a040*a038);
  a078=(a078-a040);
  a050=(a050*a046);
  a075=(a075*a046);
  a050=(a050-a075);
  a048=(2.*a048);
  a007=(a007*a048);
  a050=(a050-a007);
  a007=(a044*a042);
  a050=(a050+a007);
  a050=(a001*a050);
  a098=(a035*a098);
  a050=(a050-a098);
  a078=(a078-a050);
  if (res[0]!=0) res[0][103]=a078;
  a083=(a083*a018);
  a083=(a083+a067);
  a035=(a035*a047);
  a112=(a112*a048);
  a071=(a049*a071);
  a112=(a112+a071);
  a042=(a051*a042);
  a112=(a112+a042);
  a044=(a044*a046);
  a051=(a051*a044);
  a112=(a112+a051);
  a112=(a001*a112);
  a035=(a035+a112);
  a083=(a083-a035);
  if (res[0]!=0) res[0][104]=a083;
  a049=(a049*a044);
  a049=(a001*a049);
  a025=(a025-a049);
  a025=(-a025);
  if (res[0]!=0) res[0][105]=a025;
  if (res[0]!=0) res[0][106]=a000;
  if (res[0]!=0) res[0][107]=a094;
  if (res[0]!=0) res[0][108]=a000;
  a001=(a001*a093);
  a001=(a001-a060);
  if (res[0]!=0) res[0][109]=a001;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_q(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f14(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int force_jac_q_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void force_jac_q_release(int mem) {
}

CASADI_SYMBOL_EXPORT void force_jac_q_incref(void) {
}

CASADI_SYMBOL_EXPORT void force_jac_q_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int force_jac_q_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int force_jac_q_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real force_jac_q_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* force_jac_q_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "v";
    case 3: return "p";
    case 4: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* force_jac_q_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dq";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_q_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s8;
    case 2: return casadi_s11;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_q_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int force_jac_q_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_q_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* force_jac_v:(t,q[11],v[10],p[16],u[3])->(df_dv[10x10]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77;
  a00=0.;
  if (res[0]!=0) res[0][0]=a00;
  if (res[0]!=0) res[0][1]=a00;
  if (res[0]!=0) res[0][2]=a00;
  if (res[0]!=0) res[0][3]=a00;
  if (res[0]!=0) res[0][4]=a00;
  if (res[0]!=0) res[0][5]=a00;
  if (res[0]!=0) res[0][6]=a00;
  if (res[0]!=0) res[0][7]=a00;
  if (res[0]!=0) res[0][8]=a00;
  if (res[0]!=0) res[0][9]=a00;
  if (res[0]!=0) res[0][10]=a00;
  if (res[0]!=0) res[0][11]=a00;
  if (res[0]!=0) res[0][12]=a00;
  if (res[0]!=0) res[0][13]=a00;
  if (res[0]!=0) res[0][14]=a00;
  if (res[0]!=0) res[0][15]=a00;
  if (res[0]!=0) res[0][16]=a00;
  if (res[0]!=0) res[0][17]=a00;
  if (res[0]!=0) res[0][18]=a00;
  if (res[0]!=0) res[0][19]=a00;
  if (res[0]!=0) res[0][20]=a00;
  if (res[0]!=0) res[0][21]=a00;
  if (res[0]!=0) res[0][22]=a00;
  if (res[0]!=0) res[0][23]=a00;
  if (res[0]!=0) res[0][24]=a00;
  if (res[0]!=0) res[0][25]=a00;
  if (res[0]!=0) res[0][26]=a00;
  if (res[0]!=0) res[0][27]=a00;
  if (res[0]!=0) res[0][28]=a00;
  if (res[0]!=0) res[0][29]=a00;
  a01=1.;
  a02=arg[1]? arg[1][5] : 0;
  a03=casadi_sq(a02);
  a04=arg[1]? arg[1][6] : 0;
  a05=casadi_sq(a04);
  a06=(a03+a05);
  a06=(2.*a06);
  a06=(a01-a06);
  a07=3.4081245505218649e-01;
  a08=arg[3]? arg[3][0] : 0;
  a07=(a07*a08);
  a09=arg[3]? arg[3][5] : 0;
  a07=(a07*a09);
  a10=arg[3]? arg[3][1] : 0;
  a10=casadi_sq(a10);
  a11=arg[3]? arg[3][2] : 0;
  a11=casadi_sq(a11);
  a12=(a10-a11);
  a07=(a07*a12);
  a13=arg[2]? arg[2][4] : 0;
  a14=arg[1]? arg[1][8] : 0;
  a15=(a13*a14);
  a16=arg[2]? arg[2][5] : 0;
  a17=arg[1]? arg[1][10] : 0;
  a18=(a16*a17);
  a15=(a15+a18);
  a15=(a07*a15);
  a19=6.1496028714886497e-01;
  a19=(a19*a08);
  a19=(a19*a09);
  a19=(a19*a12);
  a20=arg[1]? arg[1][7] : 0;
  a21=(a13*a20);
  a22=arg[1]? arg[1][9] : 0;
  a23=(a16*a22);
  a21=(a21+a23);
  a21=(a19*a21);
  a15=(a15+a21);
  a21=(a06*a15);
  a24=arg[1]? arg[1][4] : 0;
  a25=(a24*a02);
  a26=arg[1]? arg[1][3] : 0;
  a27=(a26*a04);
  a28=(a25-a27);
  a28=(2.*a28);
  a29=-2.;
  a30=arg[2]? arg[2][9] : 0;
  a31=(a29*a30);
  a32=arg[2]? arg[2][3] : 0;
  a33=(2.*a32);
  a34=(a14*a33);
  a31=(a31-a34);
  a34=(a07*a31);
  a35=arg[2]? arg[2][8] : 0;
  a36=(a29*a35);
  a37=(a20*a33);
  a36=(a36-a37);
  a37=(a19*a36);
  a34=(a34+a37);
  a37=casadi_sq(a08);
  a38=3.9269908169872414e-01;
  a38=(a38*a09);
  a39=(a13*a38);
  a39=(a37*a39);
  a39=(a12*a39);
  a34=(a34+a39);
  a39=(a28*a34);
  a21=(a21+a39);
  a39=(a24*a04);
  a40=(a26*a02);
  a41=(a39+a40);
  a41=(2.*a41);
  a42=arg[2]? arg[2][7] : 0;
  a43=(2.*a42);
  a44=(a17*a33);
  a43=(a43-a44);
  a45=(a07*a43);
  a46=arg[2]? arg[2][6] : 0;
  a47=(2.*a46);
  a48=(a22*a33);
  a47=(a47-a48);
  a49=(a19*a47);
  a45=(a45+a49);
  a49=(a16*a38);
  a49=(a37*a49);
  a49=(a12*a49);
  a45=(a45+a49);
  a49=(a41*a45);
  a21=(a21+a49);
  a21=(-a21);
  if (res[0]!=0) res[0][30]=a21;
  a25=(a25+a27);
  a25=(2.*a25);
  a27=(a25*a15);
  a21=casadi_sq(a24);
  a05=(a21+a05);
  a05=(2.*a05);
  a05=(a01-a05);
  a49=(a05*a34);
  a27=(a27+a49);
  a02=(a02*a04);
  a26=(a26*a24);
  a24=(a02-a26);
  a24=(2.*a24);
  a04=(a24*a45);
  a27=(a27+a04);
  a27=(-a27);
  if (res[0]!=0) res[0][31]=a27;
  a39=(a39-a40);
  a39=(2.*a39);
  a15=(a39*a15);
  a02=(a02+a26);
  a02=(2.*a02);
  a34=(a02*a34);
  a15=(a15+a34);
  a21=(a21+a03);
  a21=(2.*a21);
  a01=(a01-a21);
  a45=(a01*a45);
  a15=(a15+a45);
  a15=(-a15);
  if (res[0]!=0) res[0][32]=a15;
  a15=7.8539816339744828e-01;
  a15=(a15*a08);
  a45=(a15*a09);
  a45=(a45*a12);
  a21=(2.*a20);
  a03=(a21*a46);
  a34=(2.*a22);
  a26=(a34*a35);
  a40=(a03+a26);
  a40=(a45*a40);
  a27=7.1288067718055778e-02;
  a27=(a27*a09);
  a04=(a27*a37);
  a04=(a04*a12);
  a49=(a16*a14);
  a50=(a13*a17);
  a50=(a49-a50);
  a50=(a04*a50);
  a40=(a40+a50);
  a50=7.8539816339744861e-01;
  a50=(a50*a08);
  a51=(a50*a09);
  a51=(a51*a12);
  a52=(2.*a14);
  a53=(a52*a42);
  a54=(2.*a17);
  a55=(a54*a30);
  a56=(a53+a55);
  a56=(a51*a56);
  a40=(a40+a56);
  a56=4.4675469440295157e-01;
  a56=(a56*a09);
  a57=(a56*a37);
  a57=(a57*a12);
  a58=(a16*a20);
  a59=(a13*a22);
  a59=(a58-a59);
  a59=(a57*a59);
  a40=(a40+a59);
  a40=(-a40);
  if (res[0]!=0) res[0][33]=a40;
  a40=arg[3]? arg[3][14] : 0;
  a59=9.8174770424681035e-02;
  a59=(a59*a08);
  a59=(a59*a09);
  a10=casadi_sq(a10);
  a11=casadi_sq(a11);
  a10=(a10-a11);
  a59=(a59*a10);
  a40=(a40+a59);
  a59=(a40*a16);
  a11=arg[3]? arg[3][15] : 0;
  a60=4.9087385212340517e-02;
  a60=(a60*a08);
  a60=(a60*a09);
  a60=(a60*a10);
  a11=(a11+a60);
  a60=(a11*a16);
  a59=(a59-a60);
  a60=casadi_sq(a22);
  a61=(a60*a16);
  a62=(a20*a22);
  a63=(a13*a62);
  a63=(a61+a63);
  a63=(a45*a63);
  a59=(a59+a63);
  a63=(a29*a42);
  a44=(a44+a63);
  a44=(a04*a44);
  a59=(a59+a44);
  a44=casadi_sq(a17);
  a64=(a44*a16);
  a65=(a14*a17);
  a66=(a13*a65);
  a66=(a64+a66);
  a66=(a51*a66);
  a59=(a59+a66);
  a66=(a29*a46);
  a48=(a48+a66);
  a48=(a57*a48);
  a59=(a59+a48);
  a08=(a08*a37);
  a48=-2.6179938779914941e-01;
  a48=(a48*a09);
  a67=(a16*a48);
  a67=(a08*a67);
  a67=(a12*a67);
  a59=(a59+a67);
  a59=(-a59);
  if (res[0]!=0) res[0][34]=a59;
  a59=(a11*a13);
  a67=(a40*a13);
  a59=(a59-a67);
  a67=casadi_sq(a20);
  a68=(a67*a13);
  a69=(a16*a62);
  a69=(a68+a69);
  a69=(a45*a69);
  a59=(a59-a69);
  a69=(a04*a31);
  a59=(a59+a69);
  a69=casadi_sq(a14);
  a70=(a69*a13);
  a71=(a16*a65);
  a71=(a70+a71);
  a71=(a51*a71);
  a59=(a59-a71);
  a71=(a57*a36);
  a59=(a59+a71);
  a71=2.6179938779914941e-01;
  a71=(a71*a09);
  a72=(a13*a71);
  a72=(a08*a72);
  a72=(a12*a72);
  a59=(a59+a72);
  a59=(-a59);
  if (res[0]!=0) res[0][35]=a59;
  a36=(a45*a36);
  a59=(a13*a56);
  a59=(a37*a59);
  a59=(a12*a59);
  a36=(a36+a59);
  a36=(-a36);
  if (res[0]!=0) res[0][36]=a36;
  a31=(a51*a31);
  a36=(a13*a27);
  a36=(a37*a36);
  a36=(a12*a36);
  a31=(a31+a36);
  a31=(-a31);
  if (res[0]!=0) res[0][37]=a31;
  a47=(a45*a47);
  a31=(a16*a56);
  a31=(a37*a31);
  a31=(a12*a31);
  a47=(a47+a31);
  a47=(-a47);
  if (res[0]!=0) res[0][38]=a47;
  a43=(a51*a43);
  a47=(a16*a27);
  a47=(a37*a47);
  a47=(a12*a47);
  a43=(a43+a47);
  a43=(-a43);
  if (res[0]!=0) res[0][39]=a43;
  a43=(2.*a30);
  a47=(a14*a32);
  a43=(a43+a47);
  a43=(a07*a43);
  a31=(a38*a37);
  a31=(a31*a12);
  a36=(2.*a13);
  a59=(a31*a36);
  a43=(a43-a59);
  a59=(2.*a35);
  a72=(a20*a32);
  a59=(a59+a72);
  a59=(a19*a59);
  a43=(a43+a59);
  a59=(a06*a43);
  a73=(a07*a18);
  a74=(a19*a23);
  a73=(a73+a74);
  a38=(a38*a32);
  a38=(a37*a38);
  a38=(a12*a38);
  a73=(a73+a38);
  a74=(a28*a73);
  a59=(a59+a74);
  a74=(a17*a36);
  a74=(a49-a74);
  a75=(a07*a74);
  a76=(a22*a36);
  a76=(a58-a76);
  a77=(a19*a76);
  a75=(a75+a77);
  a77=(a41*a75);
  a59=(a59+a77);
  a59=(-a59);
  if (res[0]!=0) res[0][40]=a59;
  a59=(a25*a43);
  a77=(a05*a73);
  a59=(a59+a77);
  a77=(a24*a75);
  a59=(a59+a77);
  a59=(-a59);
  if (res[0]!=0) res[0][41]=a59;
  a43=(a39*a43);
  a73=(a02*a73);
  a43=(a43+a73);
  a75=(a01*a75);
  a43=(a43+a75);
  a43=(-a43);
  if (res[0]!=0) res[0][42]=a43;
  a43=(a67*a16);
  a75=(a62*a36);
  a43=(a43-a75);
  a43=(a43-a61);
  a43=(a45*a43);
  a61=(a17*a32);
  a75=(a04*a61);
  a43=(a43-a75);
  a75=(a69*a16);
  a73=(a65*a36);
  a75=(a75-a73);
  a75=(a75-a64);
  a75=(a51*a75);
  a43=(a43+a75);
  a75=(a22*a32);
  a64=(a57*a75);
  a43=(a43-a64);
  a43=(-a43);
  if (res[0]!=0) res[0][43]=a43;
  a43=(a62*a32);
  a26=(a26+a43);
  a26=(a45*a26);
  a49=(a04*a49);
  a26=(a26-a49);
  a49=(a65*a32);
  a55=(a55+a49);
  a55=(a51*a55);
  a26=(a26+a55);
  a58=(a57*a58);
  a26=(a26-a58);
  a26=(-a26);
  if (res[0]!=0) res[0][44]=a26;
  a11=(a11*a32);
  a40=(a40*a32);
  a26=(a11-a40);
  a58=(a29*a20);
  a35=(a58*a35);
  a67=(a67*a32);
  a35=(a35-a67);
  a35=(a45*a35);
  a26=(a26+a35);
  a35=(a14*a36);
  a35=(a35+a18);
  a35=(a04*a35);
  a26=(a26+a35);
  a35=(a29*a14);
  a30=(a35*a30);
  a69=(a69*a32);
  a30=(a30-a69);
  a30=(a51*a30);
  a26=(a26+a30);
  a30=(a20*a36);
  a30=(a30+a23);
  a30=(a57*a30);
  a26=(a26+a30);
  a71=(a71*a32);
  a71=(a08*a71);
  a71=(a12*a71);
  a26=(a26+a71);
  a26=(-a26);
  if (res[0]!=0) res[0][45]=a26;
  a23=(a45*a23);
  a56=(a56*a32);
  a56=(a37*a56);
  a56=(a12*a56);
  a23=(a23+a56);
  a23=(-a23);
  if (res[0]!=0) res[0][46]=a23;
  a18=(a51*a18);
  a27=(a27*a32);
  a37=(a37*a27);
  a37=(a12*a37);
  a18=(a18+a37);
  a18=(-a18);
  if (res[0]!=0) res[0][47]=a18;
  a76=(a45*a76);
  a76=(-a76);
  if (res[0]!=0) res[0][48]=a76;
  a74=(a51*a74);
  a74=(-a74);
  if (res[0]!=0) res[0][49]=a74;
  a63=(a63+a61);
  a63=(a07*a63);
  a61=(2.*a16);
  a31=(a31*a61);
  a63=(a63-a31);
  a66=(a66+a75);
  a66=(a19*a66);
  a63=(a63+a66);
  a66=(a06*a63);
  a75=(a17*a13);
  a31=(a14*a61);
  a31=(a75-a31);
  a74=(a07*a31);
  a76=(a22*a13);
  a18=(a20*a61);
  a18=(a76-a18);
  a27=(a19*a18);
  a74=(a74+a27);
  a27=(a28*a74);
  a66=(a66+a27);
  a14=(a14*a13);
  a27=(a07*a14);
  a20=(a20*a13);
  a23=(a19*a20);
  a27=(a27+a23);
  a27=(a27+a38);
  a38=(a41*a27);
  a66=(a66+a38);
  a66=(-a66);
  if (res[0]!=0) res[0][50]=a66;
  a66=(a25*a63);
  a38=(a05*a74);
  a66=(a66+a38);
  a38=(a24*a27);
  a66=(a66+a38);
  a66=(-a66);
  if (res[0]!=0) res[0][51]=a66;
  a63=(a39*a63);
  a74=(a02*a74);
  a63=(a63+a74);
  a27=(a01*a27);
  a63=(a63+a27);
  a63=(-a63);
  if (res[0]!=0) res[0][52]=a63;
  a62=(a62*a61);
  a62=(a62+a68);
  a68=(a60*a13);
  a62=(a62-a68);
  a62=(a45*a62);
  a47=(a04*a47);
  a62=(a62+a47);
  a65=(a65*a61);
  a65=(a65+a70);
  a70=(a44*a13);
  a65=(a65-a70);
  a65=(a51*a65);
  a62=(a62+a65);
  a72=(a57*a72);
  a62=(a62+a72);
  a62=(-a62);
  if (res[0]!=0) res[0][53]=a62;
  a40=(a40-a11);
  a60=(a60*a32);
  a11=(a29*a22);
  a46=(a11*a46);
  a60=(a60+a46);
  a60=(a45*a60);
  a40=(a40+a60);
  a60=(a17*a61);
  a60=(a60+a14);
  a60=(a04*a60);
  a40=(a40-a60);
  a44=(a44*a32);
  a17=(a29*a17);
  a42=(a17*a42);
  a44=(a44+a42);
  a44=(a51*a44);
  a40=(a40+a44);
  a22=(a22*a61);
  a22=(a22+a20);
  a22=(a57*a22);
  a40=(a40-a22);
  a48=(a48*a32);
  a48=(a08*a48);
  a48=(a12*a48);
  a40=(a40+a48);
  a40=(-a40);
  if (res[0]!=0) res[0][54]=a40;
  a03=(a03-a43);
  a03=(a45*a03);
  a75=(a04*a75);
  a03=(a03+a75);
  a53=(a53-a49);
  a53=(a51*a53);
  a03=(a03+a53);
  a76=(a57*a76);
  a03=(a03+a76);
  a03=(-a03);
  if (res[0]!=0) res[0][55]=a03;
  a18=(a45*a18);
  a18=(-a18);
  if (res[0]!=0) res[0][56]=a18;
  a31=(a51*a31);
  a31=(-a31);
  if (res[0]!=0) res[0][57]=a31;
  a20=(a45*a20);
  a20=(a20+a56);
  a20=(-a20);
  if (res[0]!=0) res[0][58]=a20;
  a14=(a51*a14);
  a14=(a14+a37);
  a14=(-a14);
  if (res[0]!=0) res[0][59]=a14;
  a14=(a29*a16);
  a37=(a19*a14);
  a20=(a06*a37);
  a56=(a19*a33);
  a31=(a41*a56);
  a20=(a20+a31);
  a20=(-a20);
  if (res[0]!=0) res[0][60]=a20;
  a20=(a25*a37);
  a31=(a24*a56);
  a20=(a20+a31);
  a20=(-a20);
  if (res[0]!=0) res[0][61]=a20;
  a37=(a39*a37);
  a56=(a01*a56);
  a37=(a37+a56);
  a37=(-a37);
  if (res[0]!=0) res[0][62]=a37;
  a37=(a32*a21);
  a37=(a45*a37);
  a37=(-a37);
  if (res[0]!=0) res[0][63]=a37;
  a11=(a16*a11);
  a11=(a45*a11);
  a29=(a29*a32);
  a57=(a57*a29);
  a11=(a11+a57);
  a11=(-a11);
  if (res[0]!=0) res[0][64]=a11;
  a21=(a16*a21);
  a21=(a45*a21);
  a21=(-a21);
  if (res[0]!=0) res[0][65]=a21;
  a21=arg[3]? arg[3][6] : 0;
  a15=(a15*a21);
  a15=(a15*a09);
  a15=(a15*a12);
  a11=6.0683609279595496e-01;
  a37=arg[3]? arg[3][3] : 0;
  a11=(a11*a37);
  a56=arg[3]? arg[3][7] : 0;
  a11=(a11*a56);
  a11=(a11/a08);
  a11=(a11*a10);
  a15=(a15+a11);
  a15=(-a15);
  if (res[0]!=0) res[0][66]=a15;
  if (res[0]!=0) res[0][67]=a00;
  a11=(a45*a33);
  a11=(-a11);
  if (res[0]!=0) res[0][68]=a11;
  if (res[0]!=0) res[0][69]=a00;
  a14=(a07*a14);
  a11=(a06*a14);
  a20=(a07*a33);
  a41=(a41*a20);
  a11=(a11+a41);
  a11=(-a11);
  if (res[0]!=0) res[0][70]=a11;
  a11=(a25*a14);
  a24=(a24*a20);
  a11=(a11+a24);
  a11=(-a11);
  if (res[0]!=0) res[0][71]=a11;
  a14=(a39*a14);
  a01=(a01*a20);
  a14=(a14+a01);
  a14=(-a14);
  if (res[0]!=0) res[0][72]=a14;
  a14=(a32*a52);
  a14=(a51*a14);
  a14=(-a14);
  if (res[0]!=0) res[0][73]=a14;
  a04=(a04*a29);
  a17=(a16*a17);
  a17=(a51*a17);
  a17=(a04+a17);
  a17=(-a17);
  if (res[0]!=0) res[0][74]=a17;
  a16=(a16*a52);
  a16=(a51*a16);
  a16=(-a16);
  if (res[0]!=0) res[0][75]=a16;
  if (res[0]!=0) res[0][76]=a00;
  a16=2.3832849272206293e+01;
  a16=(a16*a37);
  a16=(a16*a56);
  a16=(a16/a08);
  a16=(a16*a10);
  a50=(a50*a21);
  a50=(a50*a09);
  a50=(a50*a12);
  a16=(a16+a50);
  a16=(-a16);
  if (res[0]!=0) res[0][77]=a16;
  if (res[0]!=0) res[0][78]=a00;
  a33=(a51*a33);
  a33=(-a33);
  if (res[0]!=0) res[0][79]=a33;
  a33=(a19*a36);
  a50=(a06*a33);
  a19=(a19*a29);
  a12=(a28*a19);
  a50=(a50+a12);
  a50=(-a50);
  if (res[0]!=0) res[0][80]=a50;
  a50=(a25*a33);
  a12=(a05*a19);
  a50=(a50+a12);
  a50=(-a50);
  if (res[0]!=0) res[0][81]=a50;
  a33=(a39*a33);
  a19=(a02*a19);
  a33=(a33+a19);
  a33=(-a33);
  if (res[0]!=0) res[0][82]=a33;
  a33=(a32*a34);
  a33=(a45*a33);
  a33=(-a33);
  if (res[0]!=0) res[0][83]=a33;
  a34=(a13*a34);
  a34=(a45*a34);
  a34=(-a34);
  if (res[0]!=0) res[0][84]=a34;
  a58=(a13*a58);
  a58=(a45*a58);
  a58=(a58+a57);
  a58=(-a58);
  if (res[0]!=0) res[0][85]=a58;
  a45=(a45*a29);
  a45=(-a45);
  if (res[0]!=0) res[0][86]=a45;
  if (res[0]!=0) res[0][87]=a00;
  if (res[0]!=0) res[0][88]=a15;
  if (res[0]!=0) res[0][89]=a00;
  a36=(a07*a36);
  a06=(a06*a36);
  a07=(a07*a29);
  a28=(a28*a07);
  a06=(a06+a28);
  a06=(-a06);
  if (res[0]!=0) res[0][90]=a06;
  a25=(a25*a36);
  a05=(a05*a07);
  a25=(a25+a05);
  a25=(-a25);
  if (res[0]!=0) res[0][91]=a25;
  a39=(a39*a36);
  a02=(a02*a07);
  a39=(a39+a02);
  a39=(-a39);
  if (res[0]!=0) res[0][92]=a39;
  a32=(a32*a54);
  a32=(a51*a32);
  a32=(-a32);
  if (res[0]!=0) res[0][93]=a32;
  a54=(a13*a54);
  a54=(a51*a54);
  a54=(-a54);
  if (res[0]!=0) res[0][94]=a54;
  a13=(a13*a35);
  a13=(a51*a13);
  a04=(a04+a13);
  a04=(-a04);
  if (res[0]!=0) res[0][95]=a04;
  if (res[0]!=0) res[0][96]=a00;
  a51=(a51*a29);
  a51=(-a51);
  if (res[0]!=0) res[0][97]=a51;
  if (res[0]!=0) res[0][98]=a00;
  if (res[0]!=0) res[0][99]=a16;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_v(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f15(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int force_jac_v_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void force_jac_v_release(int mem) {
}

CASADI_SYMBOL_EXPORT void force_jac_v_incref(void) {
}

CASADI_SYMBOL_EXPORT void force_jac_v_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int force_jac_v_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int force_jac_v_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real force_jac_v_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* force_jac_v_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "v";
    case 3: return "p";
    case 4: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* force_jac_v_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dv";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_v_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s8;
    case 2: return casadi_s11;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_v_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int force_jac_v_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_v_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* force_jac_p:(t,q[11],v[10],p[16],u[3])->(df_dp[10x16]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111;
  a000=1.;
  a001=arg[1]? arg[1][5] : 0;
  a002=casadi_sq(a001);
  a003=arg[1]? arg[1][6] : 0;
  a004=casadi_sq(a003);
  a005=(a002+a004);
  a005=(2.*a005);
  a005=(a000-a005);
  a006=arg[3]? arg[3][10] : 0;
  a007=(a005*a006);
  a008=arg[1]? arg[1][4] : 0;
  a009=(a008*a001);
  a010=arg[1]? arg[1][3] : 0;
  a011=(a010*a003);
  a012=(a009+a011);
  a012=(2.*a012);
  a013=arg[3]? arg[3][11] : 0;
  a014=(a012*a013);
  a015=(a007+a014);
  a016=(a008*a003);
  a017=(a010*a001);
  a018=(a016-a017);
  a018=(2.*a018);
  a019=arg[3]? arg[3][12] : 0;
  a020=(a018*a019);
  a015=(a015+a020);
  a021=arg[3]? arg[3][1] : 0;
  a022=casadi_sq(a021);
  a023=arg[3]? arg[3][2] : 0;
  a024=casadi_sq(a023);
  a025=(a022-a024);
  a026=7.8539816339744828e-01;
  a027=arg[3]? arg[3][5] : 0;
  a028=(a026*a027);
  a028=(a025*a028);
  a029=(a015*a028);
  a030=-2.;
  a031=arg[2]? arg[2][7] : 0;
  a032=(a030*a031);
  a033=arg[2]? arg[2][5] : 0;
  a034=(a032*a033);
  a035=arg[2]? arg[2][9] : 0;
  a036=(2.*a035);
  a037=arg[2]? arg[2][4] : 0;
  a036=(a036*a037);
  a034=(a034+a036);
  a036=arg[1]? arg[1][8] : 0;
  a038=arg[2]? arg[2][3] : 0;
  a039=(a036*a038);
  a040=(a039*a037);
  a034=(a034+a040);
  a040=arg[1]? arg[1][10] : 0;
  a041=(a040*a038);
  a042=(a041*a033);
  a034=(a034+a042);
  a042=3.4081245505218649e-01;
  a043=(a042*a027);
  a043=(a025*a043);
  a044=(a034*a043);
  a045=casadi_sq(a037);
  a046=casadi_sq(a033);
  a047=(a045+a046);
  a048=3.9269908169872414e-01;
  a049=(a048*a027);
  a050=arg[3]? arg[3][0] : 0;
  a051=(2.*a050);
  a052=(a049*a051);
  a052=(a025*a052);
  a053=(a047*a052);
  a044=(a044-a053);
  a053=arg[2]? arg[2][6] : 0;
  a054=(a030*a053);
  a055=(a054*a033);
  a056=arg[2]? arg[2][8] : 0;
  a057=(2.*a056);
  a057=(a057*a037);
  a055=(a055+a057);
  a057=arg[1]? arg[1][7] : 0;
  a058=(a057*a038);
  a059=(a058*a037);
  a055=(a055+a059);
  a059=arg[1]? arg[1][9] : 0;
  a060=(a059*a038);
  a061=(a060*a033);
  a055=(a055+a061);
  a061=6.1496028714886497e-01;
  a062=(a061*a027);
  a062=(a025*a062);
  a063=(a055*a062);
  a044=(a044+a063);
  a029=(a029-a044);
  a044=(a005*a029);
  a009=(a009-a011);
  a009=(2.*a009);
  a011=(a009*a006);
  a063=casadi_sq(a008);
  a004=(a063+a004);
  a004=(2.*a004);
  a004=(a000-a004);
  a064=(a004*a013);
  a065=(a011+a064);
  a001=(a001*a003);
  a010=(a010*a008);
  a008=(a001+a010);
  a008=(2.*a008);
  a003=(a008*a019);
  a065=(a065+a003);
  a066=(a065*a028);
  a067=(a030*a035);
  a067=(a067*a038);
  a068=casadi_sq(a038);
  a069=(a036*a068);
  a070=(a036*a046);
  a070=(a069+a070);
  a070=(a067-a070);
  a071=(a040*a037);
  a071=(a071*a033);
  a070=(a070+a071);
  a072=(a070*a043);
  a073=(a030*a056);
  a073=(a073*a038);
  a074=(a057*a068);
  a075=(a057*a046);
  a075=(a074+a075);
  a075=(a073-a075);
  a076=(a059*a037);
  a076=(a076*a033);
  a075=(a075+a076);
  a077=(a075*a062);
  a072=(a072+a077);
  a077=(a049*a038);
  a078=(a077*a037);
  a079=(a078*a051);
  a079=(a025*a079);
  a072=(a072+a079);
  a066=(a066-a072);
  a072=(a009*a066);
  a044=(a044+a072);
  a016=(a016+a017);
  a016=(2.*a016);
  a006=(a016*a006);
  a001=(a001-a010);
  a001=(2.*a001);
  a013=(a001*a013);
  a010=(a006+a013);
  a063=(a063+a002);
  a063=(2.*a063);
  a063=(a000-a063);
  a019=(a063*a019);
  a010=(a010+a019);
  a002=(a010*a028);
  a017=(2.*a031);
  a017=(a017*a038);
  a072=(a040*a068);
  a079=(a040*a045);
  a079=(a072+a079);
  a017=(a017-a079);
  a079=(a036*a037);
  a079=(a079*a033);
  a017=(a017+a079);
  a080=(a017*a043);
  a081=(2.*a053);
  a081=(a081*a038);
  a068=(a059*a068);
  a082=(a059*a045);
  a082=(a068+a082);
  a081=(a081-a082);
  a082=(a057*a037);
  a082=(a082*a033);
  a081=(a081+a082);
  a083=(a081*a062);
  a080=(a080+a083);
  a077=(a077*a033);
  a083=(a077*a051);
  a083=(a025*a083);
  a080=(a080+a083);
  a002=(a002-a080);
  a080=(a016*a002);
  a044=(a044+a080);
  if (res[0]!=0) res[0][0]=a044;
  a044=(a012*a029);
  a080=(a004*a066);
  a044=(a044+a080);
  a080=(a001*a002);
  a044=(a044+a080);
  if (res[0]!=0) res[0][1]=a044;
  a029=(a018*a029);
  a066=(a008*a066);
  a029=(a029+a066);
  a002=(a063*a002);
  a029=(a029+a002);
  if (res[0]!=0) res[0][2]=a029;
  a029=(a006*a036);
  a002=(a013*a036);
  a029=(a029+a002);
  a002=(a019*a036);
  a029=(a029+a002);
  a002=(a011*a040);
  a029=(a029-a002);
  a002=(a064*a040);
  a029=(a029-a002);
  a002=(a003*a040);
  a029=(a029-a002);
  a002=(a029*a043);
  a006=(a006*a057);
  a013=(a013*a057);
  a006=(a006+a013);
  a019=(a019*a057);
  a006=(a006+a019);
  a011=(a011*a059);
  a006=(a006-a011);
  a064=(a064*a059);
  a006=(a006-a064);
  a003=(a003*a059);
  a006=(a006-a003);
  a003=(a006*a062);
  a002=(a002+a003);
  a003=(a057*a059);
  a064=(a003*a046);
  a011=(a037*a033);
  a019=casadi_sq(a057);
  a013=(a011*a019);
  a064=(a064+a013);
  a013=(a003*a045);
  a064=(a064-a013);
  a013=casadi_sq(a059);
  a066=(a011*a013);
  a064=(a064-a066);
  a066=(2.*a057);
  a044=(a066*a053);
  a080=(a044*a038);
  a064=(a064+a080);
  a080=(2.*a059);
  a080=(a080*a056);
  a083=(a080*a038);
  a064=(a064+a083);
  a083=(a064*a028);
  a039=(a039*a033);
  a041=(a041*a037);
  a039=(a039-a041);
  a041=7.1288067718055778e-02;
  a084=(a041*a027);
  a085=(a084*a051);
  a085=(a025*a085);
  a086=(a039*a085);
  a083=(a083+a086);
  a086=(a036*a040);
  a087=(a086*a046);
  a088=casadi_sq(a036);
  a089=(a011*a088);
  a087=(a087+a089);
  a089=(a086*a045);
  a087=(a087-a089);
  a089=casadi_sq(a040);
  a011=(a011*a089);
  a087=(a087-a011);
  a011=(2.*a036);
  a011=(a011*a031);
  a090=(a011*a038);
  a087=(a087+a090);
  a090=(2.*a040);
  a090=(a090*a035);
  a091=(a090*a038);
  a087=(a087+a091);
  a091=7.8539816339744861e-01;
  a092=(a091*a027);
  a092=(a025*a092);
  a093=(a087*a092);
  a083=(a083+a093);
  a058=(a058*a033);
  a060=(a060*a037);
  a058=(a058-a060);
  a060=4.4675469440295157e-01;
  a093=(a060*a027);
  a094=(a093*a051);
  a094=(a025*a094);
  a095=(a058*a094);
  a083=(a083+a095);
  a002=(a002-a083);
  if (res[0]!=0) res[0][3]=a002;
  a002=(a007*a040);
  a083=(a014*a040);
  a002=(a002+a083);
  a083=(a020*a040);
  a002=(a002+a083);
  a083=(a002*a043);
  a095=arg[4]? arg[4][0] : 0;
  a096=(a016*a095);
  a097=arg[4]? arg[4][1] : 0;
  a098=(a001*a097);
  a096=(a096+a098);
  a098=arg[4]? arg[4][2] : 0;
  a099=(a063*a098);
  a096=(a096+a099);
  a099=0.;
  a100=arg[0]? arg[0][0] : 0;
  a101=arg[3]? arg[3][9] : 0;
  a100=(a100-a101);
  a101=(a099<a100);
  a000=(a101?a000:0);
  a101=(!a101);
  a100=(a100<a099);
  a100=(!a100);
  a102=5.0000000000000000e-01;
  a100=(a100?a102:0);
  a101=(a101?a100:0);
  a000=(a000+a101);
  a101=arg[3]? arg[3][8] : 0;
  a101=(a000*a101);
  a096=(a096+a101);
  a101=(a010*a052);
  a096=(a096+a101);
  a083=(a083-a096);
  a096=(a007*a059);
  a101=(a014*a059);
  a096=(a096+a101);
  a101=(a020*a059);
  a096=(a096+a101);
  a101=(a096*a062);
  a083=(a083+a101);
  a101=(a038*a033);
  a100=casadi_sq(a022);
  a102=casadi_sq(a024);
  a100=(a100-a102);
  a102=9.8174770424681035e-02;
  a103=(a102*a027);
  a103=(a100*a103);
  a104=(a101*a103);
  a105=4.9087385212340517e-02;
  a106=(a105*a027);
  a106=(a100*a106);
  a107=(a101*a106);
  a104=(a104-a107);
  a013=(a101*a013);
  a107=(a030*a059);
  a107=(a107*a053);
  a107=(a107*a033);
  a013=(a013+a107);
  a080=(a080*a037);
  a013=(a013+a080);
  a003=(a003*a038);
  a080=(a003*a037);
  a013=(a013+a080);
  a080=(a013*a028);
  a104=(a104+a080);
  a080=(a040*a046);
  a072=(a072-a080);
  a032=(a032*a038);
  a072=(a072+a032);
  a072=(a072-a079);
  a079=(a072*a085);
  a104=(a104+a079);
  a089=(a101*a089);
  a079=(a030*a040);
  a079=(a079*a031);
  a079=(a079*a033);
  a089=(a089+a079);
  a090=(a090*a037);
  a089=(a089+a090);
  a086=(a086*a038);
  a090=(a086*a037);
  a089=(a089+a090);
  a090=(a089*a092);
  a104=(a104+a090);
  a046=(a059*a046);
  a068=(a068-a046);
  a054=(a054*a038);
  a068=(a068+a054);
  a068=(a068-a082);
  a082=(a068*a094);
  a104=(a104+a082);
  a082=-2.6179938779914941e-01;
  a054=(a082*a027);
  a054=(a054*a038);
  a054=(a054*a033);
  a046=casadi_sq(a050);
  a090=(a050*a051);
  a090=(a046+a090);
  a079=(a054*a090);
  a079=(a025*a079);
  a104=(a104+a079);
  a083=(a083-a104);
  if (res[0]!=0) res[0][4]=a083;
  a095=(a009*a095);
  a097=(a004*a097);
  a095=(a095+a097);
  a098=(a008*a098);
  a095=(a095+a098);
  a052=(a065*a052);
  a095=(a095+a052);
  a052=(a007*a036);
  a098=(a014*a036);
  a052=(a052+a098);
  a098=(a020*a036);
  a052=(a052+a098);
  a098=(a052*a043);
  a095=(a095-a098);
  a007=(a007*a057);
  a014=(a014*a057);
  a007=(a007+a014);
  a020=(a020*a057);
  a007=(a007+a020);
  a020=(a007*a062);
  a095=(a095-a020);
  a020=(a038*a037);
  a106=(a020*a106);
  a103=(a020*a103);
  a106=(a106-a103);
  a103=(a030*a057);
  a103=(a103*a056);
  a103=(a103*a037);
  a019=(a020*a019);
  a103=(a103-a019);
  a044=(a044*a033);
  a103=(a103+a044);
  a003=(a003*a033);
  a103=(a103-a003);
  a003=(a103*a028);
  a106=(a106+a003);
  a003=(a036*a045);
  a003=(a003-a069);
  a003=(a003+a067);
  a003=(a003+a071);
  a085=(a003*a085);
  a106=(a106+a085);
  a030=(a030*a036);
  a030=(a030*a035);
  a030=(a030*a037);
  a088=(a020*a088);
  a030=(a030-a088);
  a011=(a011*a033);
  a030=(a030+a011);
  a086=(a086*a033);
  a030=(a030-a086);
  a086=(a030*a092);
  a106=(a106+a086);
  a045=(a057*a045);
  a045=(a045-a074);
  a045=(a045+a073);
  a045=(a045+a076);
  a094=(a045*a094);
  a106=(a106+a094);
  a094=2.6179938779914941e-01;
  a076=(a094*a027);
  a076=(a076*a038);
  a076=(a076*a037);
  a073=(a076*a090);
  a073=(a025*a073);
  a106=(a106+a073);
  a095=(a095-a106);
  if (res[0]!=0) res[0][5]=a095;
  a095=(a065*a062);
  a106=(a075*a028);
  a073=(a093*a038);
  a074=(a073*a037);
  a086=(a074*a051);
  a086=(a025*a086);
  a106=(a106+a086);
  a095=(a095-a106);
  a106=arg[3]? arg[3][6] : 0;
  a086=(a026*a106);
  a086=(a027*a086);
  a086=(a025*a086);
  a011=6.0683609279595496e-01;
  a088=arg[3]? arg[3][3] : 0;
  a085=(a011*a088);
  a071=arg[3]? arg[3][7] : 0;
  a067=(a085*a071);
  a069=(a050*a046);
  a067=(a067/a069);
  a044=(a067/a069);
  a044=(a044*a090);
  a044=(a100*a044);
  a086=(a086-a044);
  a044=(a053*a086);
  a085=(a085/a069);
  a019=(a085/a069);
  a019=(a019*a090);
  a019=(a100*a019);
  a014=(a057*a019);
  a044=(a044-a014);
  a095=(a095-a044);
  if (res[0]!=0) res[0][6]=a095;
  a095=(a065*a043);
  a044=(a070*a092);
  a014=(a084*a038);
  a098=(a014*a037);
  a097=(a098*a051);
  a097=(a025*a097);
  a044=(a044+a097);
  a095=(a095-a044);
  a044=(a091*a106);
  a044=(a027*a044);
  a044=(a025*a044);
  a097=2.3832849272206293e+01;
  a088=(a097*a088);
  a083=(a088*a071);
  a083=(a083/a069);
  a104=(a083/a069);
  a104=(a104*a090);
  a104=(a100*a104);
  a044=(a044-a104);
  a104=(a031*a044);
  a088=(a088/a069);
  a079=(a088/a069);
  a079=(a079*a090);
  a079=(a100*a079);
  a090=(a036*a079);
  a104=(a104-a090);
  a095=(a095-a104);
  if (res[0]!=0) res[0][7]=a095;
  a062=(a010*a062);
  a028=(a081*a028);
  a073=(a073*a033);
  a095=(a073*a051);
  a095=(a025*a095);
  a028=(a028+a095);
  a062=(a062-a028);
  a086=(a056*a086);
  a019=(a059*a019);
  a086=(a086-a019);
  a062=(a062-a086);
  if (res[0]!=0) res[0][8]=a062;
  a043=(a010*a043);
  a092=(a017*a092);
  a014=(a014*a033);
  a051=(a014*a051);
  a051=(a025*a051);
  a092=(a092+a051);
  a043=(a043-a092);
  a044=(a035*a044);
  a079=(a040*a079);
  a044=(a044-a079);
  a043=(a043-a044);
  if (res[0]!=0) res[0][9]=a043;
  a026=(a026*a050);
  a043=(a026*a027);
  a021=(2.*a021);
  a044=(a043*a021);
  a079=(a015*a044);
  a042=(a042*a050);
  a092=(a042*a027);
  a051=(a092*a021);
  a062=(a034*a051);
  a049=(a049*a046);
  a086=(a049*a021);
  a019=(a047*a086);
  a062=(a062-a019);
  a061=(a061*a050);
  a019=(a061*a027);
  a028=(a019*a021);
  a095=(a055*a028);
  a062=(a062+a095);
  a079=(a079-a062);
  a062=(a005*a079);
  a095=(a065*a044);
  a104=(a070*a051);
  a090=(a075*a028);
  a104=(a104+a090);
  a078=(a078*a046);
  a090=(a078*a021);
  a104=(a104+a090);
  a095=(a095-a104);
  a104=(a009*a095);
  a062=(a062+a104);
  a104=(a010*a044);
  a090=(a017*a051);
  a032=(a081*a028);
  a090=(a090+a032);
  a077=(a077*a046);
  a032=(a077*a021);
  a090=(a090+a032);
  a104=(a104-a090);
  a090=(a016*a104);
  a062=(a062+a090);
  if (res[0]!=0) res[0][10]=a062;
  a062=(a012*a079);
  a090=(a004*a095);
  a062=(a062+a090);
  a090=(a001*a104);
  a062=(a062+a090);
  if (res[0]!=0) res[0][11]=a062;
  a079=(a018*a079);
  a095=(a008*a095);
  a079=(a079+a095);
  a104=(a063*a104);
  a079=(a079+a104);
  if (res[0]!=0) res[0][12]=a079;
  a079=(a029*a051);
  a104=(a006*a028);
  a079=(a079+a104);
  a104=(a064*a044);
  a084=(a084*a046);
  a095=(a084*a021);
  a062=(a039*a095);
  a104=(a104+a062);
  a091=(a091*a050);
  a062=(a091*a027);
  a090=(a062*a021);
  a032=(a087*a090);
  a104=(a104+a032);
  a093=(a093*a046);
  a032=(a093*a021);
  a080=(a058*a032);
  a104=(a104+a080);
  a079=(a079-a104);
  if (res[0]!=0) res[0][13]=a079;
  a079=(a002*a051);
  a104=(a010*a086);
  a079=(a079-a104);
  a104=(a096*a028);
  a079=(a079+a104);
  a102=(a102*a050);
  a104=(a102*a027);
  a022=(2.*a022);
  a022=(a022*a021);
  a080=(a104*a022);
  a107=(a101*a080);
  a105=(a105*a050);
  a108=(a105*a027);
  a109=(a108*a022);
  a110=(a101*a109);
  a107=(a107-a110);
  a110=(a013*a044);
  a107=(a107+a110);
  a110=(a072*a095);
  a107=(a107+a110);
  a110=(a089*a090);
  a107=(a107+a110);
  a110=(a068*a032);
  a107=(a107+a110);
  a054=(a054*a069);
  a110=(a054*a021);
  a107=(a107+a110);
  a079=(a079-a107);
  if (res[0]!=0) res[0][14]=a079;
  a086=(a065*a086);
  a079=(a052*a051);
  a086=(a086-a079);
  a079=(a007*a028);
  a086=(a086-a079);
  a109=(a020*a109);
  a080=(a020*a080);
  a109=(a109-a080);
  a080=(a103*a044);
  a109=(a109+a080);
  a095=(a003*a095);
  a109=(a109+a095);
  a095=(a030*a090);
  a109=(a109+a095);
  a032=(a045*a032);
  a109=(a109+a032);
  a076=(a076*a069);
  a032=(a076*a021);
  a109=(a109+a032);
  a086=(a086-a109);
  if (res[0]!=0) res[0][15]=a086;
  a086=(a065*a028);
  a109=(a075*a044);
  a074=(a074*a046);
  a032=(a074*a021);
  a109=(a109+a032);
  a086=(a086-a109);
  a109=(a026*a106);
  a032=(a109*a027);
  a095=(a032*a021);
  a080=(a067*a022);
  a095=(a095+a080);
  a080=(a053*a095);
  a079=(a085*a022);
  a107=(a057*a079);
  a080=(a080+a107);
  a086=(a086-a080);
  if (res[0]!=0) res[0][16]=a086;
  a086=(a065*a051);
  a080=(a070*a090);
  a098=(a098*a046);
  a107=(a098*a021);
  a080=(a080+a107);
  a086=(a086-a080);
  a080=(a083*a022);
  a106=(a091*a106);
  a107=(a106*a027);
  a110=(a107*a021);
  a080=(a080+a110);
  a110=(a031*a080);
  a022=(a088*a022);
  a111=(a036*a022);
  a110=(a110+a111);
  a086=(a086-a110);
  if (res[0]!=0) res[0][17]=a086;
  a028=(a010*a028);
  a044=(a081*a044);
  a073=(a073*a046);
  a086=(a073*a021);
  a044=(a044+a086);
  a028=(a028-a044);
  a095=(a056*a095);
  a079=(a059*a079);
  a095=(a095+a079);
  a028=(a028-a095);
  if (res[0]!=0) res[0][18]=a028;
  a051=(a010*a051);
  a090=(a017*a090);
  a014=(a014*a046);
  a021=(a014*a021);
  a090=(a090+a021);
  a051=(a051-a090);
  a080=(a035*a080);
  a022=(a040*a022);
  a080=(a080+a022);
  a051=(a051-a080);
  if (res[0]!=0) res[0][19]=a051;
  a023=(2.*a023);
  a051=(a092*a023);
  a080=(a070*a051);
  a022=(a019*a023);
  a090=(a075*a022);
  a080=(a080+a090);
  a078=(a078*a023);
  a080=(a080+a078);
  a078=(a043*a023);
  a090=(a065*a078);
  a080=(a080-a090);
  a090=(a009*a080);
  a021=(a015*a078);
  a028=(a049*a023);
  a095=(a047*a028);
  a079=(a034*a051);
  a095=(a095-a079);
  a079=(a055*a022);
  a095=(a095-a079);
  a021=(a021+a095);
  a095=(a005*a021);
  a090=(a090-a095);
  a095=(a017*a051);
  a079=(a081*a022);
  a095=(a095+a079);
  a077=(a077*a023);
  a095=(a095+a077);
  a077=(a010*a078);
  a095=(a095-a077);
  a077=(a016*a095);
  a090=(a090+a077);
  if (res[0]!=0) res[0][20]=a090;
  a090=(a004*a080);
  a077=(a012*a021);
  a090=(a090-a077);
  a077=(a001*a095);
  a090=(a090+a077);
  if (res[0]!=0) res[0][21]=a090;
  a080=(a008*a080);
  a021=(a018*a021);
  a080=(a080-a021);
  a095=(a063*a095);
  a080=(a080+a095);
  if (res[0]!=0) res[0][22]=a080;
  a080=(a064*a078);
  a084=(a084*a023);
  a095=(a039*a084);
  a080=(a080+a095);
  a062=(a062*a023);
  a095=(a087*a062);
  a080=(a080+a095);
  a093=(a093*a023);
  a095=(a058*a093);
  a080=(a080+a095);
  a095=(a029*a051);
  a021=(a006*a022);
  a095=(a095+a021);
  a080=(a080-a095);
  if (res[0]!=0) res[0][23]=a080;
  a080=(a010*a028);
  a095=(a002*a051);
  a080=(a080-a095);
  a095=(a096*a022);
  a080=(a080-a095);
  a024=(2.*a024);
  a024=(a024*a023);
  a108=(a108*a024);
  a095=(a101*a108);
  a104=(a104*a024);
  a021=(a101*a104);
  a095=(a095-a021);
  a021=(a013*a078);
  a095=(a095-a021);
  a021=(a072*a084);
  a095=(a095-a021);
  a021=(a089*a062);
  a095=(a095-a021);
  a021=(a068*a093);
  a095=(a095-a021);
  a054=(a054*a023);
  a095=(a095-a054);
  a080=(a080-a095);
  if (res[0]!=0) res[0][24]=a080;
  a080=(a052*a051);
  a028=(a065*a028);
  a080=(a080-a028);
  a028=(a007*a022);
  a080=(a080+a028);
  a104=(a020*a104);
  a108=(a020*a108);
  a104=(a104-a108);
  a108=(a103*a078);
  a104=(a104-a108);
  a084=(a003*a084);
  a104=(a104-a084);
  a084=(a030*a062);
  a104=(a104-a084);
  a093=(a045*a093);
  a104=(a104-a093);
  a076=(a076*a023);
  a104=(a104-a076);
  a080=(a080-a104);
  if (res[0]!=0) res[0][25]=a080;
  a080=(a075*a078);
  a074=(a074*a023);
  a080=(a080+a074);
  a074=(a065*a022);
  a080=(a080-a074);
  a032=(a032*a023);
  a067=(a067*a024);
  a032=(a032+a067);
  a067=(a053*a032);
  a074=(a085*a024);
  a104=(a057*a074);
  a067=(a067+a104);
  a080=(a080+a067);
  if (res[0]!=0) res[0][26]=a080;
  a080=(a070*a062);
  a098=(a098*a023);
  a080=(a080+a098);
  a098=(a065*a051);
  a080=(a080-a098);
  a083=(a083*a024);
  a107=(a107*a023);
  a083=(a083+a107);
  a107=(a031*a083);
  a024=(a088*a024);
  a098=(a036*a024);
  a107=(a107+a098);
  a080=(a080+a107);
  if (res[0]!=0) res[0][27]=a080;
  a078=(a081*a078);
  a073=(a073*a023);
  a078=(a078+a073);
  a022=(a010*a022);
  a078=(a078-a022);
  a032=(a056*a032);
  a074=(a059*a074);
  a032=(a032+a074);
  a078=(a078+a032);
  if (res[0]!=0) res[0][28]=a078;
  a062=(a017*a062);
  a014=(a014*a023);
  a062=(a062+a014);
  a051=(a010*a051);
  a062=(a062-a051);
  a083=(a035*a083);
  a024=(a040*a024);
  a083=(a083+a024);
  a062=(a062+a083);
  if (res[0]!=0) res[0][29]=a062;
  if (res[0]!=0) res[0][30]=a099;
  if (res[0]!=0) res[0][31]=a099;
  if (res[0]!=0) res[0][32]=a099;
  if (res[0]!=0) res[0][33]=a099;
  if (res[0]!=0) res[0][34]=a099;
  if (res[0]!=0) res[0][35]=a099;
  a062=(a011*a071);
  a062=(a062/a069);
  a062=(a100*a062);
  a083=(a053*a062);
  a011=(a011/a069);
  a011=(a100*a011);
  a024=(a057*a011);
  a083=(a083+a024);
  a083=(-a083);
  if (res[0]!=0) res[0][36]=a083;
  a071=(a097*a071);
  a071=(a071/a069);
  a071=(a100*a071);
  a083=(a031*a071);
  a097=(a097/a069);
  a097=(a100*a097);
  a024=(a036*a097);
  a083=(a083+a024);
  a083=(-a083);
  if (res[0]!=0) res[0][37]=a083;
  a062=(a056*a062);
  a011=(a059*a011);
  a062=(a062+a011);
  a062=(-a062);
  if (res[0]!=0) res[0][38]=a062;
  a071=(a035*a071);
  a097=(a040*a097);
  a071=(a071+a097);
  a071=(-a071);
  if (res[0]!=0) res[0][39]=a071;
  if (res[0]!=0) res[0][40]=a099;
  if (res[0]!=0) res[0][41]=a099;
  if (res[0]!=0) res[0][42]=a099;
  if (res[0]!=0) res[0][43]=a099;
  if (res[0]!=0) res[0][44]=a099;
  if (res[0]!=0) res[0][45]=a099;
  if (res[0]!=0) res[0][46]=a099;
  if (res[0]!=0) res[0][47]=a099;
  if (res[0]!=0) res[0][48]=a099;
  if (res[0]!=0) res[0][49]=a099;
  a071=(a025*a026);
  a097=(a015*a071);
  a042=(a025*a042);
  a034=(a034*a042);
  a062=(a048*a046);
  a062=(a025*a062);
  a047=(a047*a062);
  a034=(a034-a047);
  a061=(a025*a061);
  a055=(a055*a061);
  a034=(a034+a055);
  a097=(a097-a034);
  a034=(a005*a097);
  a055=(a065*a071);
  a047=(a070*a042);
  a011=(a075*a061);
  a047=(a047+a011);
  a048=(a048*a038);
  a011=(a037*a048);
  a011=(a046*a011);
  a011=(a025*a011);
  a047=(a047+a011);
  a055=(a055-a047);
  a047=(a009*a055);
  a034=(a034+a047);
  a047=(a010*a071);
  a011=(a017*a042);
  a083=(a081*a061);
  a011=(a011+a083);
  a048=(a033*a048);
  a048=(a046*a048);
  a048=(a025*a048);
  a011=(a011+a048);
  a047=(a047-a011);
  a011=(a016*a047);
  a034=(a034+a011);
  if (res[0]!=0) res[0][50]=a034;
  a034=(a012*a097);
  a011=(a004*a055);
  a034=(a034+a011);
  a011=(a001*a047);
  a034=(a034+a011);
  if (res[0]!=0) res[0][51]=a034;
  a097=(a018*a097);
  a055=(a008*a055);
  a097=(a097+a055);
  a047=(a063*a047);
  a097=(a097+a047);
  if (res[0]!=0) res[0][52]=a097;
  a029=(a029*a042);
  a006=(a006*a061);
  a029=(a029+a006);
  a064=(a064*a071);
  a006=(a041*a046);
  a006=(a025*a006);
  a039=(a039*a006);
  a064=(a064+a039);
  a039=(a025*a091);
  a087=(a087*a039);
  a064=(a064+a087);
  a087=(a060*a046);
  a087=(a025*a087);
  a058=(a058*a087);
  a064=(a064+a058);
  a029=(a029-a064);
  if (res[0]!=0) res[0][53]=a029;
  a002=(a002*a042);
  a029=(a010*a062);
  a002=(a002-a029);
  a096=(a096*a061);
  a002=(a002+a096);
  a102=(a100*a102);
  a096=(a101*a102);
  a105=(a100*a105);
  a029=(a101*a105);
  a096=(a096-a029);
  a013=(a013*a071);
  a096=(a096+a013);
  a072=(a072*a006);
  a096=(a096+a072);
  a089=(a089*a039);
  a096=(a096+a089);
  a068=(a068*a087);
  a096=(a096+a068);
  a082=(a082*a038);
  a082=(a033*a082);
  a082=(a069*a082);
  a082=(a025*a082);
  a096=(a096+a082);
  a002=(a002-a096);
  if (res[0]!=0) res[0][54]=a002;
  a062=(a065*a062);
  a052=(a052*a042);
  a062=(a062-a052);
  a007=(a007*a061);
  a062=(a062-a007);
  a105=(a020*a105);
  a102=(a020*a102);
  a105=(a105-a102);
  a103=(a103*a071);
  a105=(a105+a103);
  a003=(a003*a006);
  a105=(a105+a003);
  a030=(a030*a039);
  a105=(a105+a030);
  a045=(a045*a087);
  a105=(a105+a045);
  a094=(a094*a038);
  a094=(a037*a094);
  a069=(a069*a094);
  a069=(a025*a069);
  a105=(a105+a069);
  a062=(a062-a105);
  if (res[0]!=0) res[0][55]=a062;
  a062=(a065*a061);
  a075=(a075*a071);
  a060=(a060*a038);
  a105=(a037*a060);
  a105=(a046*a105);
  a105=(a025*a105);
  a075=(a075+a105);
  a062=(a062-a075);
  a109=(a025*a109);
  a075=(a053*a109);
  a062=(a062-a075);
  if (res[0]!=0) res[0][56]=a062;
  a062=(a065*a042);
  a070=(a070*a039);
  a041=(a041*a038);
  a037=(a037*a041);
  a037=(a046*a037);
  a037=(a025*a037);
  a070=(a070+a037);
  a062=(a062-a070);
  a106=(a025*a106);
  a070=(a031*a106);
  a062=(a062-a070);
  if (res[0]!=0) res[0][57]=a062;
  a061=(a010*a061);
  a081=(a081*a071);
  a060=(a033*a060);
  a060=(a046*a060);
  a060=(a025*a060);
  a081=(a081+a060);
  a061=(a061-a081);
  a109=(a056*a109);
  a061=(a061-a109);
  if (res[0]!=0) res[0][58]=a061;
  a042=(a010*a042);
  a017=(a017*a039);
  a033=(a033*a041);
  a046=(a046*a033);
  a046=(a025*a046);
  a017=(a017+a046);
  a042=(a042-a017);
  a106=(a035*a106);
  a042=(a042-a106);
  if (res[0]!=0) res[0][59]=a042;
  if (res[0]!=0) res[0][60]=a099;
  if (res[0]!=0) res[0][61]=a099;
  if (res[0]!=0) res[0][62]=a099;
  if (res[0]!=0) res[0][63]=a099;
  if (res[0]!=0) res[0][64]=a099;
  if (res[0]!=0) res[0][65]=a099;
  a026=(a027*a026);
  a026=(a025*a026);
  a042=(a053*a026);
  a042=(-a042);
  if (res[0]!=0) res[0][66]=a042;
  a027=(a027*a091);
  a027=(a025*a027);
  a091=(a031*a027);
  a091=(-a091);
  if (res[0]!=0) res[0][67]=a091;
  a026=(a056*a026);
  a026=(-a026);
  if (res[0]!=0) res[0][68]=a026;
  a027=(a035*a027);
  a027=(-a027);
  if (res[0]!=0) res[0][69]=a027;
  if (res[0]!=0) res[0][70]=a099;
  if (res[0]!=0) res[0][71]=a099;
  if (res[0]!=0) res[0][72]=a099;
  if (res[0]!=0) res[0][73]=a099;
  if (res[0]!=0) res[0][74]=a099;
  if (res[0]!=0) res[0][75]=a099;
  a085=(a100*a085);
  a053=(a053*a085);
  a053=(-a053);
  if (res[0]!=0) res[0][76]=a053;
  a100=(a100*a088);
  a031=(a031*a100);
  a031=(-a031);
  if (res[0]!=0) res[0][77]=a031;
  a056=(a056*a085);
  a056=(-a056);
  if (res[0]!=0) res[0][78]=a056;
  a035=(a035*a100);
  a035=(-a035);
  if (res[0]!=0) res[0][79]=a035;
  a035=(a016*a000);
  if (res[0]!=0) res[0][80]=a035;
  a035=(a001*a000);
  if (res[0]!=0) res[0][81]=a035;
  a035=(a063*a000);
  if (res[0]!=0) res[0][82]=a035;
  a035=-2.0000000000000009e+00;
  a100=(a035*a036);
  a066=(a066+a100);
  a066=(a000*a066);
  if (res[0]!=0) res[0][83]=a066;
  a050=(a000*a050);
  a050=(-a050);
  if (res[0]!=0) res[0][84]=a050;
  if (res[0]!=0) res[0][85]=a099;
  if (res[0]!=0) res[0][86]=a099;
  if (res[0]!=0) res[0][87]=a099;
  a050=(2.*a000);
  if (res[0]!=0) res[0][88]=a050;
  a035=(a035*a000);
  if (res[0]!=0) res[0][89]=a035;
  if (res[0]!=0) res[0][90]=a099;
  if (res[0]!=0) res[0][91]=a099;
  if (res[0]!=0) res[0][92]=a099;
  if (res[0]!=0) res[0][93]=a099;
  if (res[0]!=0) res[0][94]=a099;
  if (res[0]!=0) res[0][95]=a099;
  if (res[0]!=0) res[0][96]=a099;
  if (res[0]!=0) res[0][97]=a099;
  if (res[0]!=0) res[0][98]=a099;
  if (res[0]!=0) res[0][99]=a099;
  a035=arg[3]? arg[3][13] : 0;
  a000=(a035*a005);
  a043=(a043*a025);
  a050=(a043*a005);
  a000=(a000+a050);
  a050=(a005*a000);
  a066=(a035*a009);
  a100=(a043*a009);
  a066=(a066+a100);
  a100=(a009*a066);
  a050=(a050+a100);
  a100=(a035*a016);
  a056=(a043*a016);
  a100=(a100+a056);
  a056=(a016*a100);
  a050=(a050+a056);
  if (res[0]!=0) res[0][100]=a050;
  a050=(a012*a000);
  a056=(a004*a066);
  a050=(a050+a056);
  a056=(a001*a100);
  a050=(a050+a056);
  if (res[0]!=0) res[0][101]=a050;
  a000=(a018*a000);
  a066=(a008*a066);
  a000=(a000+a066);
  a100=(a063*a100);
  a000=(a000+a100);
  if (res[0]!=0) res[0][102]=a000;
  a092=(a092*a025);
  a000=(a036*a016);
  a100=(a040*a009);
  a000=(a000-a100);
  a000=(a092*a000);
  a019=(a019*a025);
  a100=(a057*a016);
  a066=(a059*a009);
  a100=(a100-a066);
  a100=(a019*a100);
  a000=(a000+a100);
  if (res[0]!=0) res[0][103]=a000;
  a000=(a040*a005);
  a000=(a092*a000);
  a049=(a049*a025);
  a025=(a049*a016);
  a000=(a000-a025);
  a025=(a059*a005);
  a025=(a019*a025);
  a000=(a000+a025);
  if (res[0]!=0) res[0][104]=a000;
  a000=(a049*a009);
  a025=(a036*a005);
  a025=(a092*a025);
  a000=(a000-a025);
  a025=(a057*a005);
  a025=(a019*a025);
  a000=(a000-a025);
  if (res[0]!=0) res[0][105]=a000;
  a000=(a019*a009);
  if (res[0]!=0) res[0][106]=a000;
  a000=(a092*a009);
  if (res[0]!=0) res[0][107]=a000;
  a000=(a019*a016);
  if (res[0]!=0) res[0][108]=a000;
  a000=(a092*a016);
  if (res[0]!=0) res[0][109]=a000;
  a000=(a035*a012);
  a025=(a043*a012);
  a000=(a000+a025);
  a025=(a005*a000);
  a100=(a035*a004);
  a066=(a043*a004);
  a100=(a100+a066);
  a066=(a009*a100);
  a025=(a025+a066);
  a066=(a035*a001);
  a050=(a043*a001);
  a066=(a066+a050);
  a050=(a016*a066);
  a025=(a025+a050);
  if (res[0]!=0) res[0][110]=a025;
  a025=(a012*a000);
  a050=(a004*a100);
  a025=(a025+a050);
  a050=(a001*a066);
  a025=(a025+a050);
  if (res[0]!=0) res[0][111]=a025;
  a000=(a018*a000);
  a100=(a008*a100);
  a000=(a000+a100);
  a066=(a063*a066);
  a000=(a000+a066);
  if (res[0]!=0) res[0][112]=a000;
  a000=(a036*a001);
  a066=(a040*a004);
  a000=(a000-a066);
  a000=(a092*a000);
  a066=(a057*a001);
  a100=(a059*a004);
  a066=(a066-a100);
  a066=(a019*a066);
  a000=(a000+a066);
  if (res[0]!=0) res[0][113]=a000;
  a000=(a040*a012);
  a000=(a092*a000);
  a066=(a049*a001);
  a000=(a000-a066);
  a066=(a059*a012);
  a066=(a019*a066);
  a000=(a000+a066);
  if (res[0]!=0) res[0][114]=a000;
  a000=(a049*a004);
  a066=(a036*a012);
  a066=(a092*a066);
  a000=(a000-a066);
  a066=(a057*a012);
  a066=(a019*a066);
  a000=(a000-a066);
  if (res[0]!=0) res[0][115]=a000;
  a000=(a019*a004);
  if (res[0]!=0) res[0][116]=a000;
  a000=(a092*a004);
  if (res[0]!=0) res[0][117]=a000;
  a000=(a019*a001);
  if (res[0]!=0) res[0][118]=a000;
  a000=(a092*a001);
  if (res[0]!=0) res[0][119]=a000;
  a000=(a035*a018);
  a066=(a043*a018);
  a000=(a000+a066);
  a066=(a005*a000);
  a100=(a035*a008);
  a025=(a043*a008);
  a100=(a100+a025);
  a025=(a009*a100);
  a066=(a066+a025);
  a035=(a035*a063);
  a043=(a043*a063);
  a035=(a035+a043);
  a043=(a016*a035);
  a066=(a066+a043);
  if (res[0]!=0) res[0][120]=a066;
  a066=(a012*a000);
  a043=(a004*a100);
  a066=(a066+a043);
  a043=(a001*a035);
  a066=(a066+a043);
  if (res[0]!=0) res[0][121]=a066;
  a000=(a018*a000);
  a100=(a008*a100);
  a000=(a000+a100);
  a035=(a063*a035);
  a000=(a000+a035);
  if (res[0]!=0) res[0][122]=a000;
  a000=(a036*a063);
  a035=(a040*a008);
  a000=(a000-a035);
  a000=(a092*a000);
  a035=(a057*a063);
  a100=(a059*a008);
  a035=(a035-a100);
  a035=(a019*a035);
  a000=(a000+a035);
  if (res[0]!=0) res[0][123]=a000;
  a040=(a040*a018);
  a040=(a092*a040);
  a000=(a049*a063);
  a040=(a040-a000);
  a059=(a059*a018);
  a059=(a019*a059);
  a040=(a040+a059);
  if (res[0]!=0) res[0][124]=a040;
  a049=(a049*a008);
  a036=(a036*a018);
  a036=(a092*a036);
  a049=(a049-a036);
  a057=(a057*a018);
  a057=(a019*a057);
  a049=(a049-a057);
  if (res[0]!=0) res[0][125]=a049;
  a049=(a019*a008);
  if (res[0]!=0) res[0][126]=a049;
  a049=(a092*a008);
  if (res[0]!=0) res[0][127]=a049;
  a019=(a019*a063);
  if (res[0]!=0) res[0][128]=a019;
  a092=(a092*a063);
  if (res[0]!=0) res[0][129]=a092;
  a005=(a005*a015);
  a009=(a009*a065);
  a005=(a005+a009);
  a016=(a016*a010);
  a005=(a005+a016);
  if (res[0]!=0) res[0][130]=a005;
  a012=(a012*a015);
  a004=(a004*a065);
  a012=(a012+a004);
  a001=(a001*a010);
  a012=(a012+a001);
  if (res[0]!=0) res[0][131]=a012;
  a018=(a018*a015);
  a008=(a008*a065);
  a018=(a018+a008);
  a063=(a063*a010);
  a018=(a018+a063);
  if (res[0]!=0) res[0][132]=a018;
  if (res[0]!=0) res[0][133]=a099;
  if (res[0]!=0) res[0][134]=a099;
  if (res[0]!=0) res[0][135]=a099;
  if (res[0]!=0) res[0][136]=a099;
  if (res[0]!=0) res[0][137]=a099;
  if (res[0]!=0) res[0][138]=a099;
  if (res[0]!=0) res[0][139]=a099;
  if (res[0]!=0) res[0][140]=a099;
  if (res[0]!=0) res[0][141]=a099;
  if (res[0]!=0) res[0][142]=a099;
  if (res[0]!=0) res[0][143]=a099;
  a018=(-a101);
  if (res[0]!=0) res[0][144]=a018;
  if (res[0]!=0) res[0][145]=a020;
  if (res[0]!=0) res[0][146]=a099;
  if (res[0]!=0) res[0][147]=a099;
  if (res[0]!=0) res[0][148]=a099;
  if (res[0]!=0) res[0][149]=a099;
  if (res[0]!=0) res[0][150]=a099;
  if (res[0]!=0) res[0][151]=a099;
  if (res[0]!=0) res[0][152]=a099;
  if (res[0]!=0) res[0][153]=a099;
  if (res[0]!=0) res[0][154]=a101;
  a020=(-a020);
  if (res[0]!=0) res[0][155]=a020;
  if (res[0]!=0) res[0][156]=a099;
  if (res[0]!=0) res[0][157]=a099;
  if (res[0]!=0) res[0][158]=a099;
  if (res[0]!=0) res[0][159]=a099;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f16(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int force_jac_p_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void force_jac_p_release(int mem) {
}

CASADI_SYMBOL_EXPORT void force_jac_p_incref(void) {
}

CASADI_SYMBOL_EXPORT void force_jac_p_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int force_jac_p_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int force_jac_p_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real force_jac_p_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* force_jac_p_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "q";
    case 2: return "v";
    case 3: return "p";
    case 4: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* force_jac_p_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dp";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_p_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s8;
    case 2: return casadi_s11;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_p_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int force_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_p_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* exp_forcing:(t,b[24],p[16],u[3])->(f[4],df_db[4x24],df_du[4x3]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52;
  a00=-2.;
  a01=arg[1]? arg[1][4] : 0;
  a02=(a00*a01);
  a03=arg[3]? arg[3][0] : 0;
  a04=(a02*a03);
  a05=arg[1]? arg[1][7] : 0;
  a06=(a00*a05);
  a07=arg[3]? arg[3][1] : 0;
  a08=(a06*a07);
  a04=(a04+a08);
  a08=arg[1]? arg[1][10] : 0;
  a09=(a00*a08);
  a10=arg[3]? arg[3][2] : 0;
  a11=(a09*a10);
  a04=(a04+a11);
  a11=6.1496028714886497e-01;
  a12=arg[2]? arg[2][0] : 0;
  a11=(a11*a12);
  a13=arg[2]? arg[2][5] : 0;
  a11=(a11*a13);
  a14=arg[2]? arg[2][1] : 0;
  a14=casadi_sq(a14);
  a15=arg[2]? arg[2][2] : 0;
  a15=casadi_sq(a15);
  a14=(a14-a15);
  a11=(a11*a14);
  a15=arg[1]? arg[1][18] : 0;
  a16=(a01*a15);
  a17=arg[1]? arg[1][19] : 0;
  a18=(a05*a17);
  a16=(a16+a18);
  a18=arg[1]? arg[1][20] : 0;
  a19=(a08*a18);
  a16=(a16+a19);
  a19=(a11*a16);
  a04=(a04+a19);
  a19=4.4675469440295157e-01;
  a20=arg[1]? arg[1][23] : 0;
  a21=(a19*a20);
  a21=(a21*a13);
  a22=casadi_sq(a12);
  a21=(a21*a22);
  a21=(a21*a14);
  a04=(a04+a21);
  a21=-6.1496028714886497e-01;
  a21=(a21*a12);
  a21=(a21*a13);
  a21=(a21*a14);
  a23=arg[2]? arg[2][10] : 0;
  a24=(a01*a23);
  a25=arg[2]? arg[2][11] : 0;
  a26=(a05*a25);
  a24=(a24+a26);
  a26=arg[2]? arg[2][12] : 0;
  a27=(a08*a26);
  a24=(a24+a27);
  a27=(a21*a24);
  a04=(a04+a27);
  a27=(a19*a13);
  a28=arg[1]? arg[1][15] : 0;
  a29=(a27*a28);
  a30=arg[1]? arg[1][16] : 0;
  a31=(a29*a30);
  a31=(a31*a22);
  a31=(a31*a14);
  a04=(a04+a31);
  a04=(-a04);
  if (res[0]!=0) res[0][0]=a04;
  a04=2.0000000000000009e+00;
  a31=(a04*a01);
  a32=(a31*a03);
  a33=(a04*a05);
  a34=(a33*a07);
  a32=(a32+a34);
  a34=(a04*a08);
  a35=(a34*a10);
  a32=(a32+a35);
  a35=7.1288067718055778e-02;
  a20=(a35*a20);
  a20=(a20*a13);
  a20=(a20*a22);
  a20=(a20*a14);
  a32=(a32+a20);
  a20=3.4081245505218649e-01;
  a20=(a20*a12);
  a20=(a20*a13);
  a20=(a20*a14);
  a16=(a20*a16);
  a32=(a32+a16);
  a16=-3.4081245505218649e-01;
  a16=(a16*a12);
  a16=(a16*a13);
  a16=(a16*a14);
  a24=(a16*a24);
  a32=(a32+a24);
  a24=(a35*a13);
  a28=(a24*a28);
  a12=(a28*a30);
  a12=(a12*a22);
  a12=(a12*a14);
  a32=(a32+a12);
  a32=(-a32);
  if (res[0]!=0) res[0][1]=a32;
  a32=arg[1]? arg[1][5] : 0;
  a12=(a00*a32);
  a36=(a12*a03);
  a37=arg[1]? arg[1][8] : 0;
  a38=(a00*a37);
  a39=(a38*a07);
  a36=(a36+a39);
  a39=arg[1]? arg[1][11] : 0;
  a40=(a00*a39);
  a41=(a40*a10);
  a36=(a36+a41);
  a41=arg[2]? arg[2][8] : 0;
  a42=(a00*a41);
  a43=0.;
  a44=arg[0]? arg[0][0] : 0;
  a45=arg[2]? arg[2][9] : 0;
  a44=(a44-a45);
  a45=(a43<a44);
  a46=1.;
  a46=(a45?a46:0);
  a45=(!a45);
  a44=(a44<a43);
  a44=(!a44);
  a47=5.0000000000000000e-01;
  a44=(a44?a47:0);
  a45=(a45?a44:0);
  a46=(a46+a45);
  a42=(a42*a46);
  a36=(a36+a42);
  a42=(a32*a15);
  a45=(a37*a17);
  a42=(a42+a45);
  a45=(a39*a18);
  a42=(a42+a45);
  a45=(a11*a42);
  a36=(a36+a45);
  a45=(a32*a23);
  a44=(a37*a25);
  a45=(a45+a44);
  a44=(a39*a26);
  a45=(a45+a44);
  a44=(a21*a45);
  a36=(a36+a44);
  a44=-4.4675469440295157e-01;
  a47=arg[1]? arg[1][22] : 0;
  a48=(a44*a47);
  a48=(a48*a13);
  a48=(a48*a22);
  a48=(a48*a14);
  a36=(a36+a48);
  a48=arg[1]? arg[1][17] : 0;
  a49=(a29*a48);
  a49=(a49*a22);
  a49=(a49*a14);
  a36=(a36+a49);
  a36=(-a36);
  if (res[0]!=0) res[0][2]=a36;
  a36=(a04*a32);
  a49=(a36*a03);
  a50=(a04*a37);
  a51=(a50*a07);
  a49=(a49+a51);
  a51=(a04*a39);
  a52=(a51*a10);
  a49=(a49+a52);
  a41=(a04*a41);
  a41=(a41*a46);
  a49=(a49+a41);
  a42=(a20*a42);
  a49=(a49+a42);
  a42=-7.1288067718055778e-02;
  a47=(a42*a47);
  a47=(a47*a13);
  a47=(a47*a22);
  a47=(a47*a14);
  a49=(a49+a47);
  a45=(a16*a45);
  a49=(a49+a45);
  a45=(a28*a48);
  a45=(a45*a22);
  a45=(a45*a14);
  a49=(a49+a45);
  a49=(-a49);
  if (res[0]!=0) res[0][3]=a49;
  if (res[1]!=0) res[1][0]=a43;
  if (res[1]!=0) res[1][1]=a43;
  if (res[1]!=0) res[1][2]=a43;
  if (res[1]!=0) res[1][3]=a43;
  if (res[1]!=0) res[1][4]=a43;
  if (res[1]!=0) res[1][5]=a43;
  if (res[1]!=0) res[1][6]=a43;
  if (res[1]!=0) res[1][7]=a43;
  if (res[1]!=0) res[1][8]=a43;
  if (res[1]!=0) res[1][9]=a43;
  if (res[1]!=0) res[1][10]=a43;
  if (res[1]!=0) res[1][11]=a43;
  if (res[1]!=0) res[1][12]=a43;
  if (res[1]!=0) res[1][13]=a43;
  if (res[1]!=0) res[1][14]=a43;
  if (res[1]!=0) res[1][15]=a43;
  a49=(a23*a21);
  a45=(a15*a11);
  a49=(a49+a45);
  a45=(a00*a03);
  a49=(a49+a45);
  a49=(-a49);
  if (res[1]!=0) res[1][16]=a49;
  a03=(a04*a03);
  a23=(a23*a16);
  a03=(a03+a23);
  a15=(a15*a20);
  a03=(a03+a15);
  a03=(-a03);
  if (res[1]!=0) res[1][17]=a03;
  if (res[1]!=0) res[1][18]=a43;
  if (res[1]!=0) res[1][19]=a43;
  if (res[1]!=0) res[1][20]=a43;
  if (res[1]!=0) res[1][21]=a43;
  if (res[1]!=0) res[1][22]=a49;
  if (res[1]!=0) res[1][23]=a03;
  if (res[1]!=0) res[1][24]=a43;
  if (res[1]!=0) res[1][25]=a43;
  if (res[1]!=0) res[1][26]=a43;
  if (res[1]!=0) res[1][27]=a43;
  a03=(a25*a21);
  a49=(a17*a11);
  a03=(a03+a49);
  a49=(a00*a07);
  a03=(a03+a49);
  a03=(-a03);
  if (res[1]!=0) res[1][28]=a03;
  a07=(a04*a07);
  a25=(a25*a16);
  a07=(a07+a25);
  a17=(a17*a20);
  a07=(a07+a17);
  a07=(-a07);
  if (res[1]!=0) res[1][29]=a07;
  if (res[1]!=0) res[1][30]=a43;
  if (res[1]!=0) res[1][31]=a43;
  if (res[1]!=0) res[1][32]=a43;
  if (res[1]!=0) res[1][33]=a43;
  if (res[1]!=0) res[1][34]=a03;
  if (res[1]!=0) res[1][35]=a07;
  if (res[1]!=0) res[1][36]=a43;
  if (res[1]!=0) res[1][37]=a43;
  if (res[1]!=0) res[1][38]=a43;
  if (res[1]!=0) res[1][39]=a43;
  a21=(a26*a21);
  a07=(a18*a11);
  a21=(a21+a07);
  a00=(a00*a10);
  a21=(a21+a00);
  a21=(-a21);
  if (res[1]!=0) res[1][40]=a21;
  a04=(a04*a10);
  a26=(a26*a16);
  a04=(a04+a26);
  a18=(a18*a20);
  a04=(a04+a18);
  a04=(-a04);
  if (res[1]!=0) res[1][41]=a04;
  if (res[1]!=0) res[1][42]=a43;
  if (res[1]!=0) res[1][43]=a43;
  if (res[1]!=0) res[1][44]=a43;
  if (res[1]!=0) res[1][45]=a43;
  if (res[1]!=0) res[1][46]=a21;
  if (res[1]!=0) res[1][47]=a04;
  if (res[1]!=0) res[1][48]=a43;
  if (res[1]!=0) res[1][49]=a43;
  if (res[1]!=0) res[1][50]=a43;
  if (res[1]!=0) res[1][51]=a43;
  if (res[1]!=0) res[1][52]=a43;
  if (res[1]!=0) res[1][53]=a43;
  if (res[1]!=0) res[1][54]=a43;
  if (res[1]!=0) res[1][55]=a43;
  if (res[1]!=0) res[1][56]=a43;
  if (res[1]!=0) res[1][57]=a43;
  if (res[1]!=0) res[1][58]=a43;
  if (res[1]!=0) res[1][59]=a43;
  a22=(a22*a14);
  a30=(a30*a22);
  a14=(a27*a30);
  a14=(-a14);
  if (res[1]!=0) res[1][60]=a14;
  a30=(a24*a30);
  a30=(-a30);
  if (res[1]!=0) res[1][61]=a30;
  a48=(a48*a22);
  a27=(a27*a48);
  a27=(-a27);
  if (res[1]!=0) res[1][62]=a27;
  a24=(a24*a48);
  a24=(-a24);
  if (res[1]!=0) res[1][63]=a24;
  a29=(a29*a22);
  a29=(-a29);
  if (res[1]!=0) res[1][64]=a29;
  a28=(a28*a22);
  a28=(-a28);
  if (res[1]!=0) res[1][65]=a28;
  if (res[1]!=0) res[1][66]=a43;
  if (res[1]!=0) res[1][67]=a43;
  if (res[1]!=0) res[1][68]=a43;
  if (res[1]!=0) res[1][69]=a43;
  if (res[1]!=0) res[1][70]=a29;
  if (res[1]!=0) res[1][71]=a28;
  a28=(a01*a11);
  a28=(-a28);
  if (res[1]!=0) res[1][72]=a28;
  a01=(a01*a20);
  a01=(-a01);
  if (res[1]!=0) res[1][73]=a01;
  a01=(a32*a11);
  a01=(-a01);
  if (res[1]!=0) res[1][74]=a01;
  a32=(a32*a20);
  a32=(-a32);
  if (res[1]!=0) res[1][75]=a32;
  a32=(a05*a11);
  a32=(-a32);
  if (res[1]!=0) res[1][76]=a32;
  a05=(a05*a20);
  a05=(-a05);
  if (res[1]!=0) res[1][77]=a05;
  a05=(a37*a11);
  a05=(-a05);
  if (res[1]!=0) res[1][78]=a05;
  a37=(a37*a20);
  a37=(-a37);
  if (res[1]!=0) res[1][79]=a37;
  a37=(a08*a11);
  a37=(-a37);
  if (res[1]!=0) res[1][80]=a37;
  a08=(a08*a20);
  a08=(-a08);
  if (res[1]!=0) res[1][81]=a08;
  a11=(a39*a11);
  a11=(-a11);
  if (res[1]!=0) res[1][82]=a11;
  a39=(a39*a20);
  a39=(-a39);
  if (res[1]!=0) res[1][83]=a39;
  if (res[1]!=0) res[1][84]=a43;
  if (res[1]!=0) res[1][85]=a43;
  if (res[1]!=0) res[1][86]=a43;
  if (res[1]!=0) res[1][87]=a43;
  if (res[1]!=0) res[1][88]=a43;
  if (res[1]!=0) res[1][89]=a43;
  a13=(a13*a22);
  a44=(a44*a13);
  a44=(-a44);
  if (res[1]!=0) res[1][90]=a44;
  a42=(a42*a13);
  a42=(-a42);
  if (res[1]!=0) res[1][91]=a42;
  a19=(a19*a13);
  a19=(-a19);
  if (res[1]!=0) res[1][92]=a19;
  a35=(a35*a13);
  a35=(-a35);
  if (res[1]!=0) res[1][93]=a35;
  if (res[1]!=0) res[1][94]=a43;
  if (res[1]!=0) res[1][95]=a43;
  a02=(-a02);
  if (res[2]!=0) res[2][0]=a02;
  a31=(-a31);
  if (res[2]!=0) res[2][1]=a31;
  a12=(-a12);
  if (res[2]!=0) res[2][2]=a12;
  a36=(-a36);
  if (res[2]!=0) res[2][3]=a36;
  a06=(-a06);
  if (res[2]!=0) res[2][4]=a06;
  a33=(-a33);
  if (res[2]!=0) res[2][5]=a33;
  a38=(-a38);
  if (res[2]!=0) res[2][6]=a38;
  a50=(-a50);
  if (res[2]!=0) res[2][7]=a50;
  a09=(-a09);
  if (res[2]!=0) res[2][8]=a09;
  a34=(-a34);
  if (res[2]!=0) res[2][9]=a34;
  a40=(-a40);
  if (res[2]!=0) res[2][10]=a40;
  a51=(-a51);
  if (res[2]!=0) res[2][11]=a51;
  return 0;
}

CASADI_SYMBOL_EXPORT int exp_forcing(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f17(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int exp_forcing_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void exp_forcing_release(int mem) {
}

CASADI_SYMBOL_EXPORT void exp_forcing_incref(void) {
}

CASADI_SYMBOL_EXPORT void exp_forcing_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int exp_forcing_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int exp_forcing_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real exp_forcing_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* exp_forcing_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "b";
    case 2: return "p";
    case 3: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* exp_forcing_name_out(casadi_int i) {
  switch (i) {
    case 0: return "f";
    case 1: return "df_db";
    case 2: return "df_du";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* exp_forcing_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    case 2: return casadi_s3;
    case 3: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* exp_forcing_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s14;
    case 2: return casadi_s15;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int exp_forcing_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int exp_forcing_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


