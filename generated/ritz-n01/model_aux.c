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
#define casadi_f18 CASADI_PREFIX(f18)
#define casadi_f19 CASADI_PREFIX(f19)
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
#define casadi_s16 CASADI_PREFIX(s16)
#define casadi_s17 CASADI_PREFIX(s17)
#define casadi_s18 CASADI_PREFIX(s18)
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

static casadi_real casadi_sq(casadi_real x) { return x*x;}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void model_aux_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int model_aux_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int model_aux_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {1, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {24, 1, 1};
static const casadi_int casadi_s3[3] = {16, 1, 1};
static const casadi_int casadi_s4[3] = {3, 1, 1};
static const casadi_int casadi_s5[3] = {2, 2, 1};
static const casadi_int casadi_s6[3] = {2, 16, 1};
static const casadi_int casadi_s7[3] = {3, 5, 1};
static const casadi_int casadi_s8[3] = {8, 8, 1};
static const casadi_int casadi_s9[3] = {9, 1, 1};
static const casadi_int casadi_s10[200] = 
  {64, 9, 0, 0, 0, 0, 35, 74,
  111, 148, 168, 188, 0, 1, 2, 3,
  4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 15, 16, 17, 18, 19, 20,
  21, 22, 24, 25, 26, 32, 33, 34,
  40, 41, 42, 48, 50, 56, 57, 0,
  1, 2, 3, 4, 5, 6, 7, 8,
  9, 10, 11, 12, 13, 14, 15, 16,
  17, 18, 19, 20, 21, 22, 23, 24,
  25, 26, 32, 33, 34, 40, 41, 42,
  48, 49, 50, 56, 57, 58, 0, 1,
  2, 3, 4, 5, 6, 7, 8, 9,
  10, 11, 12, 13, 15, 16, 17, 18,
  19, 20, 21, 22, 23, 24, 25, 26,
  32, 33, 34, 40, 41, 42, 48, 50,
  56, 57, 58, 0, 1, 2, 3, 4,
  5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 18, 19, 20,
  21, 22, 24, 25, 26, 32, 33, 34,
  40, 41, 42, 48, 49, 50, 56, 57,
  3, 5, 11, 13, 19, 21, 24, 25,
  26, 27, 28, 31, 35, 37, 40, 41,
  42, 44, 45, 59, 3, 4, 11, 12,
  19, 20, 24, 25, 26, 27, 29, 30,
  32, 33, 34, 36, 37, 43, 44, 51};
static const casadi_int casadi_s11[263] = 
  {64, 16, 0, 58, 116, 174, 174, 174,
  232, 232, 232, 232, 232, 232, 232, 232,
  241, 242, 244, 0, 1, 2, 3, 4,
  5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 18, 19, 20,
  21, 22, 23, 24, 25, 26, 27, 28,
  29, 30, 31, 32, 33, 34, 35, 36,
  37, 39, 40, 41, 42, 43, 44, 45,
  46, 48, 49, 50, 51, 53, 54, 56,
  57, 58, 59, 60, 63, 0, 1, 2,
  3, 4, 5, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 18,
  19, 20, 21, 22, 23, 24, 25, 26,
  27, 28, 29, 30, 31, 32, 33, 34,
  35, 36, 37, 39, 40, 41, 42, 43,
  44, 45, 46, 48, 49, 50, 51, 53,
  54, 56, 57, 58, 59, 60, 63, 0,
  1, 2, 3, 4, 5, 6, 7, 8,
  9, 10, 11, 12, 13, 14, 15, 16,
  17, 18, 19, 20, 21, 22, 23, 24,
  25, 26, 27, 28, 29, 30, 31, 32,
  33, 34, 35, 36, 37, 39, 40, 41,
  42, 43, 44, 45, 46, 48, 49, 50,
  51, 53, 54, 56, 57, 58, 59, 60,
  63, 0, 1, 2, 3, 4, 5, 6,
  7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 18, 19, 20, 21, 22,
  23, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 33, 34, 35, 36, 37, 39,
  40, 41, 42, 43, 44, 45, 46, 48,
  49, 50, 51, 53, 54, 56, 57, 58,
  59, 60, 63, 0, 1, 2, 8, 9,
  10, 16, 17, 18, 27, 36, 45};
static const casadi_int casadi_s12[3] = {8, 1, 1};
static const casadi_int casadi_s13[3] = {8, 9, 1};
static const casadi_int casadi_s14[3] = {8, 16, 1};
static const casadi_int casadi_s15[3] = {2, 24, 1};
static const casadi_int casadi_s16[3] = {2, 3, 1};
static const casadi_int casadi_s17[3] = {9, 2, 1};
static const casadi_int casadi_s18[3] = {9, 16, 1};

/* residual:(t,q[2],qd[2],qdd[2],b[24],p[16],u[3])->(r[2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36;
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
  a18=arg[2]? arg[2][1] : 0;
  a19=(a00*a18);
  a20=arg[4]? arg[4][15] : 0;
  a19=(a19*a20);
  a21=arg[1]? arg[1][0] : 0;
  a22=casadi_sq(a20);
  a23=(a21*a22);
  a24=arg[4]? arg[4][17] : 0;
  a25=casadi_sq(a24);
  a25=(a21*a25);
  a23=(a23+a25);
  a19=(a19-a23);
  a23=arg[1]? arg[1][1] : 0;
  a25=arg[4]? arg[4][16] : 0;
  a26=(a23*a25);
  a26=(a26*a24);
  a19=(a19+a26);
  a19=(a12*a19);
  a02=(a02+a19);
  a19=6.1496028714886497e-01;
  a19=(a19*a09);
  a19=(a19*a10);
  a19=(a19*a17);
  a26=arg[4]? arg[4][18] : 0;
  a27=(a01*a26);
  a28=arg[4]? arg[4][19] : 0;
  a29=(a04*a28);
  a27=(a27+a29);
  a29=arg[4]? arg[4][20] : 0;
  a30=(a05*a29);
  a27=(a27+a30);
  a27=(a19*a27);
  a02=(a02+a27);
  a27=4.4675469440295157e-01;
  a30=arg[4]? arg[4][23] : 0;
  a30=(a27*a30);
  a30=(a30*a10);
  a31=casadi_sq(a09);
  a30=(a30*a31);
  a30=(a30*a17);
  a02=(a02+a30);
  a30=6.0683609279595496e-01;
  a32=arg[5]? arg[5][3] : 0;
  a30=(a30*a32);
  a32=(a09*a31);
  a30=(a30/a32);
  a32=arg[5]? arg[5][7] : 0;
  a33=(a32*a14);
  a33=(a21+a33);
  a33=(a30*a33);
  a15=casadi_sq(a15);
  a16=casadi_sq(a16);
  a15=(a15-a16);
  a33=(a33*a15);
  a02=(a02+a33);
  a33=-6.1496028714886497e-01;
  a33=(a33*a09);
  a33=(a33*a10);
  a33=(a33*a17);
  a16=arg[5]? arg[5][10] : 0;
  a01=(a01*a16);
  a34=arg[5]? arg[5][11] : 0;
  a04=(a04*a34);
  a01=(a01+a04);
  a04=arg[5]? arg[5][12] : 0;
  a05=(a05*a04);
  a01=(a01+a05);
  a01=(a33*a01);
  a02=(a02+a01);
  a27=(a27*a10);
  a27=(a27*a20);
  a01=(a27*a25);
  a01=(a01*a31);
  a01=(a01*a17);
  a02=(a02+a01);
  a01=-7.8539816339744828e-01;
  a01=(a01*a09);
  a09=arg[4]? arg[4][21] : 0;
  a01=(a01*a09);
  a01=(a01*a23);
  a01=(a01*a10);
  a01=(a01*a17);
  a02=(a02+a01);
  if (res[0]!=0) res[0][0]=a02;
  a02=arg[4]? arg[4][5] : 0;
  a01=(a00*a02);
  a01=(a01*a03);
  a03=arg[4]? arg[4][8] : 0;
  a05=(a00*a03);
  a05=(a05*a06);
  a01=(a01+a05);
  a05=arg[4]? arg[4][11] : 0;
  a06=(a00*a05);
  a06=(a06*a08);
  a01=(a01+a06);
  a06=arg[5]? arg[5][8] : 0;
  a00=(a00*a06);
  a06=0.;
  a08=arg[0]? arg[0][0] : 0;
  a35=arg[5]? arg[5][9] : 0;
  a08=(a08-a35);
  a35=(a06<a08);
  a36=1.;
  a36=(a35?a36:0);
  a35=(!a35);
  a08=(a08<a06);
  a08=(!a08);
  a06=5.0000000000000000e-01;
  a08=(a08?a06:0);
  a35=(a35?a08:0);
  a36=(a36+a35);
  a00=(a00*a36);
  a01=(a01+a00);
  a00=arg[3]? arg[3][1] : 0;
  a13=(a13*a18);
  a00=(a00+a13);
  a11=(a11*a00);
  a11=(a11*a17);
  a01=(a01+a11);
  a14=(2.*a14);
  a14=(a14*a20);
  a22=(a23*a22);
  a20=casadi_sq(a25);
  a20=(a23*a20);
  a22=(a22+a20);
  a14=(a14-a22);
  a25=(a21*a25);
  a25=(a25*a24);
  a14=(a14+a25);
  a12=(a12*a14);
  a01=(a01+a12);
  a26=(a02*a26);
  a28=(a03*a28);
  a26=(a26+a28);
  a29=(a05*a29);
  a26=(a26+a29);
  a19=(a19*a26);
  a01=(a01+a19);
  a32=(a32*a18);
  a23=(a23+a32);
  a30=(a30*a23);
  a30=(a30*a15);
  a01=(a01+a30);
  a02=(a02*a16);
  a03=(a03*a34);
  a02=(a02+a03);
  a05=(a05*a04);
  a02=(a02+a05);
  a33=(a33*a02);
  a01=(a01+a33);
  a33=-4.4675469440295157e-01;
  a02=arg[4]? arg[4][22] : 0;
  a33=(a33*a02);
  a33=(a33*a10);
  a33=(a33*a31);
  a33=(a33*a17);
  a01=(a01+a33);
  a07=(a07*a09);
  a07=(a07*a21);
  a07=(a07*a10);
  a07=(a07*a17);
  a01=(a01+a07);
  a27=(a27*a24);
  a27=(a27*a31);
  a27=(a27*a17);
  a01=(a01+a27);
  if (res[0]!=0) res[0][1]=a01;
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

/* residual_jac_q:(t,q[2],qd[2],qdd[2],b[24],p[16],u[3])->(dr_dq[2x2]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=arg[5]? arg[5][1] : 0;
  a0=casadi_sq(a0);
  a1=casadi_sq(a0);
  a2=arg[5]? arg[5][2] : 0;
  a2=casadi_sq(a2);
  a3=casadi_sq(a2);
  a1=(a1-a3);
  a3=6.0683609279595496e-01;
  a4=arg[5]? arg[5][3] : 0;
  a3=(a3*a4);
  a4=arg[5]? arg[5][0] : 0;
  a5=casadi_sq(a4);
  a5=(a4*a5);
  a3=(a3/a5);
  a1=(a1*a3);
  a3=7.8539816339744828e-01;
  a3=(a3*a4);
  a5=arg[5]? arg[5][5] : 0;
  a6=(a3*a5);
  a0=(a0-a2);
  a6=(a6*a0);
  a2=arg[4]? arg[4][15] : 0;
  a2=casadi_sq(a2);
  a7=arg[4]? arg[4][17] : 0;
  a8=casadi_sq(a7);
  a8=(a2+a8);
  a8=(a6*a8);
  a8=(a1-a8);
  if (res[0]!=0) res[0][0]=a8;
  a8=arg[4]? arg[4][16] : 0;
  a7=(a7*a8);
  a7=(a6*a7);
  a9=arg[4]? arg[4][21] : 0;
  a3=(a3*a9);
  a3=(a5*a3);
  a3=(a0*a3);
  a3=(a7+a3);
  if (res[0]!=0) res[0][1]=a3;
  a3=-7.8539816339744828e-01;
  a3=(a3*a4);
  a3=(a3*a9);
  a5=(a5*a3);
  a0=(a0*a5);
  a7=(a7+a0);
  if (res[0]!=0) res[0][2]=a7;
  a8=casadi_sq(a8);
  a2=(a2+a8);
  a6=(a6*a2);
  a1=(a1-a6);
  if (res[0]!=0) res[0][3]=a1;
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

/* residual_jac_qd:(t,q[2],qd[2],qdd[2],b[24],p[16],u[3])->(dr_dqd[2x2]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[5]? arg[5][1] : 0;
  a0=casadi_sq(a0);
  a1=arg[5]? arg[5][2] : 0;
  a1=casadi_sq(a1);
  a2=(a0-a1);
  a3=7.8539816339744828e-01;
  a4=arg[5]? arg[5][0] : 0;
  a3=(a3*a4);
  a5=arg[5]? arg[5][5] : 0;
  a3=(a3*a5);
  a5=arg[5]? arg[5][6] : 0;
  a5=(a3*a5);
  a5=(a2*a5);
  a0=casadi_sq(a0);
  a1=casadi_sq(a1);
  a0=(a0-a1);
  a1=6.0683609279595496e-01;
  a6=arg[5]? arg[5][3] : 0;
  a1=(a1*a6);
  a6=casadi_sq(a4);
  a4=(a4*a6);
  a1=(a1/a4);
  a4=arg[5]? arg[5][7] : 0;
  a1=(a1*a4);
  a0=(a0*a1);
  a5=(a5+a0);
  if (res[0]!=0) res[0][0]=a5;
  a3=(a3*a2);
  a2=arg[4]? arg[4][15] : 0;
  a0=(2.*a2);
  a0=(a3*a0);
  if (res[0]!=0) res[0][1]=a0;
  a0=-2.;
  a0=(a0*a2);
  a3=(a3*a0);
  if (res[0]!=0) res[0][2]=a3;
  if (res[0]!=0) res[0][3]=a5;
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

/* residual_jac_qdd:(t,q[2],qd[2],qdd[2],b[24],p[16],u[3])->(dr_dqdd[2x2]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2;
  a0=arg[5]? arg[5][1] : 0;
  a0=casadi_sq(a0);
  a1=arg[5]? arg[5][2] : 0;
  a1=casadi_sq(a1);
  a0=(a0-a1);
  a1=7.8539816339744828e-01;
  a2=arg[5]? arg[5][0] : 0;
  a1=(a1*a2);
  a2=arg[5]? arg[5][5] : 0;
  a1=(a1*a2);
  a0=(a0*a1);
  if (res[0]!=0) res[0][0]=a0;
  a1=0.;
  if (res[0]!=0) res[0][1]=a1;
  if (res[0]!=0) res[0][2]=a1;
  if (res[0]!=0) res[0][3]=a0;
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

/* residual_jac_p:(t,q[2],qd[2],qdd[2],b[24],p[16],u[3])->(dr_dp[2x16]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61;
  a00=-7.8539816339744828e-01;
  a01=arg[4]? arg[4][21] : 0;
  a02=arg[1]? arg[1][1] : 0;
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
  a20=(a11*a20);
  a10=(a10+a20);
  a20=arg[5]? arg[5][0] : 0;
  a21=casadi_sq(a20);
  a22=6.0683609279595496e-01;
  a23=arg[5]? arg[5][3] : 0;
  a23=(a22*a23);
  a24=(a20*a21);
  a23=(a23/a24);
  a25=(a23/a24);
  a26=arg[1]? arg[1][0] : 0;
  a27=arg[5]? arg[5][7] : 0;
  a28=arg[2]? arg[2][0] : 0;
  a29=(a27*a28);
  a29=(a26+a29);
  a30=casadi_sq(a05);
  a31=casadi_sq(a07);
  a30=(a30-a31);
  a31=(a29*a30);
  a32=(a25*a31);
  a33=(a21*a32);
  a10=(a10-a33);
  a33=(2.*a20);
  a32=(a20*a32);
  a32=(a33*a32);
  a10=(a10-a32);
  a32=4.4675469440295157e-01;
  a34=(a32*a03);
  a35=arg[4]? arg[4][15] : 0;
  a34=(a34*a35);
  a36=arg[4]? arg[4][16] : 0;
  a37=(a34*a36);
  a38=(a37*a08);
  a39=arg[4]? arg[4][23] : 0;
  a39=(a32*a39);
  a40=(a39*a03);
  a41=(a40*a08);
  a38=(a38+a41);
  a38=(a33*a38);
  a10=(a10+a38);
  a38=6.1496028714886497e-01;
  a41=arg[4]? arg[4][18] : 0;
  a42=(a12*a41);
  a43=arg[4]? arg[4][19] : 0;
  a44=(a15*a43);
  a42=(a42+a44);
  a44=arg[4]? arg[4][20] : 0;
  a45=(a17*a44);
  a42=(a42+a45);
  a45=(a08*a42);
  a46=(a03*a45);
  a46=(a38*a46);
  a10=(a10+a46);
  a46=7.8539816339744828e-01;
  a47=-2.;
  a48=arg[2]? arg[2][1] : 0;
  a49=(a47*a48);
  a49=(a49*a35);
  a50=casadi_sq(a35);
  a51=(a26*a50);
  a52=arg[4]? arg[4][17] : 0;
  a53=casadi_sq(a52);
  a53=(a26*a53);
  a51=(a51+a53);
  a49=(a49-a51);
  a51=(a02*a36);
  a51=(a51*a52);
  a49=(a49+a51);
  a51=(a08*a49);
  a53=(a03*a51);
  a53=(a46*a53);
  a10=(a10+a53);
  a53=arg[3]? arg[3][0] : 0;
  a54=arg[5]? arg[5][6] : 0;
  a55=(a54*a28);
  a53=(a53+a55);
  a55=(a53*a08);
  a56=(a03*a55);
  a56=(a46*a56);
  a10=(a10+a56);
  if (res[0]!=0) res[0][0]=a10;
  a09=(a26*a09);
  a09=(a01*a09);
  a09=(a46*a09);
  a10=arg[4]? arg[4][5] : 0;
  a13=(a10*a13);
  a56=arg[4]? arg[4][8] : 0;
  a16=(a56*a16);
  a13=(a13+a16);
  a16=arg[4]? arg[4][11] : 0;
  a18=(a16*a18);
  a13=(a13+a18);
  a18=(a08*a13);
  a57=(a03*a18);
  a57=(a11*a57);
  a09=(a09+a57);
  a41=(a10*a41);
  a43=(a56*a43);
  a41=(a41+a43);
  a44=(a16*a44);
  a41=(a41+a44);
  a44=(a08*a41);
  a43=(a03*a44);
  a43=(a38*a43);
  a09=(a09+a43);
  a43=(2.*a28);
  a43=(a43*a35);
  a50=(a02*a50);
  a57=casadi_sq(a36);
  a57=(a02*a57);
  a50=(a50+a57);
  a43=(a43-a50);
  a50=(a26*a36);
  a50=(a50*a52);
  a43=(a43+a50);
  a50=(a08*a43);
  a57=(a03*a50);
  a57=(a46*a57);
  a09=(a09+a57);
  a57=arg[3]? arg[3][1] : 0;
  a54=(a54*a48);
  a57=(a57+a54);
  a54=(a57*a08);
  a58=(a03*a54);
  a58=(a46*a58);
  a09=(a09+a58);
  a27=(a27*a48);
  a27=(a02+a27);
  a58=(a27*a30);
  a25=(a25*a58);
  a59=(a21*a25);
  a09=(a09-a59);
  a25=(a20*a25);
  a25=(a33*a25);
  a09=(a09-a25);
  a34=(a34*a52);
  a25=(a34*a08);
  a59=-4.4675469440295157e-01;
  a60=arg[4]? arg[4][22] : 0;
  a59=(a59*a60);
  a60=(a59*a03);
  a61=(a60*a08);
  a25=(a25+a61);
  a33=(a33*a25);
  a09=(a09+a33);
  if (res[0]!=0) res[0][1]=a09;
  a04=(2.*a04);
  a05=(2.*a05);
  a29=(a23*a29);
  a09=(a05*a29);
  a09=(a04*a09);
  a00=(a00*a20);
  a00=(a00*a01);
  a00=(a00*a02);
  a02=(a00*a03);
  a37=(a37*a21);
  a02=(a02+a37);
  a11=(a11*a20);
  a37=(a11*a03);
  a14=(a37*a14);
  a02=(a02+a14);
  a40=(a40*a21);
  a02=(a02+a40);
  a38=(a38*a20);
  a40=(a38*a03);
  a42=(a40*a42);
  a02=(a02+a42);
  a46=(a46*a20);
  a20=(a46*a03);
  a49=(a20*a49);
  a02=(a02+a49);
  a53=(a20*a53);
  a02=(a02+a53);
  a53=(a04*a02);
  a09=(a09+a53);
  if (res[0]!=0) res[0][2]=a09;
  a27=(a23*a27);
  a05=(a05*a27);
  a05=(a04*a05);
  a34=(a34*a21);
  a01=(a46*a01);
  a01=(a01*a26);
  a03=(a01*a03);
  a34=(a34+a03);
  a60=(a60*a21);
  a34=(a34+a60);
  a13=(a37*a13);
  a34=(a34+a13);
  a40=(a40*a41);
  a34=(a34+a40);
  a43=(a20*a43);
  a34=(a34+a43);
  a57=(a20*a57);
  a34=(a34+a57);
  a04=(a04*a34);
  a05=(a05+a04);
  if (res[0]!=0) res[0][3]=a05;
  a06=(2.*a06);
  a07=(2.*a07);
  a29=(a07*a29);
  a29=(a06*a29);
  a02=(a06*a02);
  a29=(a29+a02);
  a29=(-a29);
  if (res[0]!=0) res[0][4]=a29;
  a07=(a07*a27);
  a07=(a06*a07);
  a06=(a06*a34);
  a07=(a07+a06);
  a07=(-a07);
  if (res[0]!=0) res[0][5]=a07;
  a31=(a31/a24);
  a31=(a22*a31);
  if (res[0]!=0) res[0][6]=a31;
  a58=(a58/a24);
  a22=(a22*a58);
  if (res[0]!=0) res[0][7]=a22;
  a22=0.;
  if (res[0]!=0) res[0][8]=a22;
  if (res[0]!=0) res[0][9]=a22;
  a00=(a00*a08);
  a21=(a21*a08);
  a36=(a36*a21);
  a36=(a35*a36);
  a36=(a32*a36);
  a00=(a00+a36);
  a19=(a11*a19);
  a00=(a00+a19);
  a39=(a39*a21);
  a00=(a00+a39);
  a45=(a38*a45);
  a00=(a00+a45);
  a51=(a46*a51);
  a00=(a00+a51);
  a55=(a46*a55);
  a00=(a00+a55);
  if (res[0]!=0) res[0][10]=a00;
  a52=(a52*a21);
  a35=(a35*a52);
  a32=(a32*a35);
  a01=(a01*a08);
  a32=(a32+a01);
  a59=(a59*a21);
  a32=(a32+a59);
  a11=(a11*a18);
  a32=(a32+a11);
  a38=(a38*a44);
  a32=(a32+a38);
  a50=(a46*a50);
  a32=(a32+a50);
  a46=(a46*a54);
  a32=(a32+a46);
  if (res[0]!=0) res[0][11]=a32;
  a20=(a20*a08);
  a32=(a28*a20);
  if (res[0]!=0) res[0][12]=a32;
  a20=(a48*a20);
  if (res[0]!=0) res[0][13]=a20;
  a23=(a23*a30);
  a28=(a28*a23);
  if (res[0]!=0) res[0][14]=a28;
  a48=(a48*a23);
  if (res[0]!=0) res[0][15]=a48;
  if (res[0]!=0) res[0][16]=a22;
  a48=arg[0]? arg[0][0] : 0;
  a23=arg[5]? arg[5][9] : 0;
  a48=(a48-a23);
  a23=(a22<a48);
  a28=1.;
  a28=(a23?a28:0);
  a23=(!a23);
  a48=(a48<a22);
  a48=(!a48);
  a30=5.0000000000000000e-01;
  a48=(a48?a30:0);
  a23=(a23?a48:0);
  a28=(a28+a23);
  a47=(a47*a28);
  if (res[0]!=0) res[0][17]=a47;
  if (res[0]!=0) res[0][18]=a22;
  if (res[0]!=0) res[0][19]=a22;
  a37=(a37*a08);
  a12=(a12*a37);
  if (res[0]!=0) res[0][20]=a12;
  a10=(a10*a37);
  if (res[0]!=0) res[0][21]=a10;
  a15=(a15*a37);
  if (res[0]!=0) res[0][22]=a15;
  a56=(a56*a37);
  if (res[0]!=0) res[0][23]=a56;
  a17=(a17*a37);
  if (res[0]!=0) res[0][24]=a17;
  a16=(a16*a37);
  if (res[0]!=0) res[0][25]=a16;
  if (res[0]!=0) res[0][26]=a22;
  if (res[0]!=0) res[0][27]=a22;
  if (res[0]!=0) res[0][28]=a22;
  if (res[0]!=0) res[0][29]=a22;
  if (res[0]!=0) res[0][30]=a22;
  if (res[0]!=0) res[0][31]=a22;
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

/* reaction:(t,q[2],qd[2],qdd[2],b[24],p[16],u[3])->(F[3],M[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75;
  a00=arg[4]? arg[4][3] : 0;
  a01=arg[4]? arg[4][16] : 0;
  a02=-3.9269908169872414e-01;
  a03=arg[5]? arg[5][5] : 0;
  a04=(a02*a03);
  a05=(a04*a01);
  a06=arg[5]? arg[5][0] : 0;
  a07=casadi_sq(a06);
  a05=(a05*a07);
  a08=arg[5]? arg[5][1] : 0;
  a08=casadi_sq(a08);
  a09=arg[5]? arg[5][2] : 0;
  a09=casadi_sq(a09);
  a10=(a08-a09);
  a05=(a05*a10);
  a11=6.1496028714886497e-01;
  a11=(a11*a06);
  a12=arg[1]? arg[1][0] : 0;
  a13=(a11*a12);
  a13=(a13*a03);
  a14=arg[4]? arg[4][15] : 0;
  a15=(a13*a14);
  a15=(a15*a10);
  a05=(a05+a15);
  a15=(a01*a05);
  a16=arg[5]? arg[5][13] : 0;
  a17=7.8539816339744828e-01;
  a17=(a17*a06);
  a18=(a17*a03);
  a19=(a18*a10);
  a20=(a16+a19);
  a21=arg[4]? arg[4][18] : 0;
  a22=(a00*a21);
  a23=arg[4]? arg[4][6] : 0;
  a24=arg[4]? arg[4][19] : 0;
  a25=(a23*a24);
  a22=(a22+a25);
  a25=arg[4]? arg[4][9] : 0;
  a26=arg[4]? arg[4][20] : 0;
  a27=(a25*a26);
  a22=(a22+a27);
  a27=(a20*a22);
  a15=(a15+a27);
  a27=arg[6]? arg[6][0] : 0;
  a28=(a00*a27);
  a15=(a15-a28);
  a29=arg[6]? arg[6][1] : 0;
  a30=(a23*a29);
  a15=(a15-a30);
  a31=arg[6]? arg[6][2] : 0;
  a32=(a25*a31);
  a15=(a15-a32);
  a33=arg[5]? arg[5][10] : 0;
  a34=(a00*a33);
  a35=arg[5]? arg[5][11] : 0;
  a36=(a23*a35);
  a37=(a34+a36);
  a38=arg[5]? arg[5][12] : 0;
  a39=(a25*a38);
  a37=(a37+a39);
  a40=(a16*a37);
  a15=(a15-a40);
  a40=arg[4]? arg[4][17] : 0;
  a41=3.9269908169872414e-01;
  a42=(a41*a03);
  a43=(a42*a40);
  a43=(a43*a07);
  a43=(a43*a10);
  a44=-6.1496028714886497e-01;
  a44=(a44*a06);
  a45=arg[1]? arg[1][1] : 0;
  a46=(a44*a45);
  a46=(a46*a03);
  a47=(a46*a14);
  a47=(a47*a10);
  a43=(a43+a47);
  a47=(a40*a43);
  a15=(a15-a47);
  a47=-7.8539816339744828e-01;
  a47=(a47*a06);
  a48=(a47*a03);
  a48=(a48*a10);
  a37=(a48*a37);
  a15=(a15+a37);
  a37=arg[4]? arg[4][22] : 0;
  a49=(a11*a37);
  a49=(a49*a45);
  a49=(a49*a03);
  a49=(a49*a10);
  a15=(a15+a49);
  a49=1.2299205742977299e+00;
  a49=(a49*a06);
  a50=arg[2]? arg[2][1] : 0;
  a51=(a49*a50);
  a51=(a51*a03);
  a51=(a51*a01);
  a51=(a51*a10);
  a15=(a15+a51);
  a51=arg[4]? arg[4][23] : 0;
  a52=(a44*a51);
  a52=(a52*a12);
  a52=(a52*a03);
  a52=(a52*a10);
  a15=(a15+a52);
  a52=-1.2299205742977299e+00;
  a52=(a52*a06);
  a53=arg[2]? arg[2][0] : 0;
  a54=(a52*a53);
  a54=(a54*a03);
  a54=(a54*a40);
  a54=(a54*a10);
  a15=(a15+a54);
  a54=(a00*a15);
  a55=arg[4]? arg[4][4] : 0;
  a56=(a11*a45);
  a56=(a56*a03);
  a57=(a56*a01);
  a57=(a57*a10);
  a58=(a44*a12);
  a58=(a58*a03);
  a59=(a58*a40);
  a59=(a59*a10);
  a57=(a57+a59);
  a59=(a40*a57);
  a60=(a55*a21);
  a61=arg[4]? arg[4][7] : 0;
  a62=(a61*a24);
  a60=(a60+a62);
  a62=arg[4]? arg[4][10] : 0;
  a63=(a62*a26);
  a60=(a60+a63);
  a63=(a20*a60);
  a59=(a59+a63);
  a63=(a55*a27);
  a59=(a59-a63);
  a64=(a61*a29);
  a59=(a59-a64);
  a65=(a62*a31);
  a59=(a59-a65);
  a66=(a55*a33);
  a67=(a61*a35);
  a68=(a66+a67);
  a69=(a62*a38);
  a68=(a68+a69);
  a70=(a16*a68);
  a59=(a59-a70);
  a05=(a14*a05);
  a59=(a59-a05);
  a05=(a48*a68);
  a59=(a59+a05);
  a41=(a41*a51);
  a41=(a41*a03);
  a41=(a41*a07);
  a41=(a41*a10);
  a59=(a59+a41);
  a41=arg[3]? arg[3][0] : 0;
  a05=(a11*a41);
  a05=(a05*a03);
  a05=(a05*a10);
  a59=(a59+a05);
  a05=arg[4]? arg[4][21] : 0;
  a70=(a44*a05);
  a70=(a70*a45);
  a70=(a70*a03);
  a70=(a70*a10);
  a59=(a59+a70);
  a52=(a52*a50);
  a52=(a52*a03);
  a52=(a52*a14);
  a52=(a52*a10);
  a59=(a59+a52);
  a52=(a55*a59);
  a54=(a54+a52);
  a52=arg[4]? arg[4][5] : 0;
  a43=(a14*a43);
  a21=(a52*a21);
  a70=arg[4]? arg[4][8] : 0;
  a24=(a70*a24);
  a21=(a21+a24);
  a24=arg[4]? arg[4][11] : 0;
  a26=(a24*a26);
  a21=(a21+a26);
  a20=(a20*a21);
  a43=(a43+a20);
  a27=(a52*a27);
  a43=(a43-a27);
  a29=(a70*a29);
  a43=(a43-a29);
  a31=(a24*a31);
  a43=(a43-a31);
  a20=arg[5]? arg[5][8] : 0;
  a26=0.;
  a71=arg[0]? arg[0][0] : 0;
  a72=arg[5]? arg[5][9] : 0;
  a71=(a71-a72);
  a72=(a26<a71);
  a73=1.;
  a73=(a72?a73:0);
  a72=(!a72);
  a71=(a71<a26);
  a71=(!a71);
  a26=5.0000000000000000e-01;
  a71=(a71?a26:0);
  a72=(a72?a71:0);
  a73=(a73+a72);
  a72=(a20*a73);
  a43=(a43-a72);
  a33=(a52*a33);
  a35=(a70*a35);
  a72=(a33+a35);
  a38=(a24*a38);
  a72=(a72+a38);
  a16=(a16*a72);
  a43=(a43-a16);
  a57=(a01*a57);
  a43=(a43-a57);
  a48=(a48*a72);
  a43=(a43+a48);
  a02=(a02*a37);
  a02=(a02*a03);
  a02=(a02*a07);
  a02=(a02*a10);
  a43=(a43+a02);
  a02=arg[3]? arg[3][1] : 0;
  a48=(a11*a02);
  a48=(a48*a03);
  a48=(a48*a10);
  a43=(a43+a48);
  a11=(a11*a05);
  a11=(a11*a12);
  a11=(a11*a03);
  a11=(a11*a10);
  a43=(a43+a11);
  a49=(a49*a53);
  a49=(a49*a03);
  a49=(a49*a14);
  a49=(a49*a10);
  a43=(a43+a49);
  a49=(a52*a43);
  a54=(a54+a49);
  if (res[0]!=0) res[0][0]=a54;
  a54=(a23*a15);
  a49=(a61*a59);
  a54=(a54+a49);
  a49=(a70*a43);
  a54=(a54+a49);
  if (res[0]!=0) res[0][1]=a54;
  a15=(a25*a15);
  a59=(a62*a59);
  a15=(a15+a59);
  a43=(a24*a43);
  a15=(a15+a43);
  if (res[0]!=0) res[0][2]=a15;
  a15=arg[5]? arg[5][14] : 0;
  a43=9.8174770424681035e-02;
  a43=(a43*a06);
  a43=(a43*a03);
  a08=casadi_sq(a08);
  a09=casadi_sq(a09);
  a08=(a08-a09);
  a43=(a43*a08);
  a15=(a15+a43);
  a43=(a05*a15);
  a09=2.6179938779914941e-01;
  a09=(a09*a03);
  a59=(a06*a07);
  a54=(a09*a59);
  a54=(a54*a10);
  a49=casadi_sq(a12);
  a11=(a18*a49);
  a11=(a11*a10);
  a54=(a54+a11);
  a11=casadi_sq(a45);
  a48=(a18*a11);
  a48=(a48*a10);
  a54=(a54+a48);
  a48=(a05*a54);
  a43=(a43+a48);
  a48=(a18*a01);
  a48=(a48*a49);
  a48=(a48*a10);
  a57=4.4675469440295157e-01;
  a16=(a57*a12);
  a16=(a16*a03);
  a71=(a16*a14);
  a71=(a71*a07);
  a71=(a71*a10);
  a48=(a48+a71);
  a71=(a17*a12);
  a26=(a71*a45);
  a26=(a26*a03);
  a74=(a26*a40);
  a74=(a74*a10);
  a48=(a48+a74);
  a74=(a40*a48);
  a43=(a43+a74);
  a18=(a18*a40);
  a18=(a18*a11);
  a18=(a18*a10);
  a74=(a57*a45);
  a74=(a74*a03);
  a75=(a74*a14);
  a75=(a75*a07);
  a75=(a75*a10);
  a18=(a18+a75);
  a26=(a26*a01);
  a26=(a26*a10);
  a18=(a18+a26);
  a26=(a01*a18);
  a43=(a43-a26);
  a26=(2.*a14);
  a71=(a71*a53);
  a71=(a71*a03);
  a71=(a71*a10);
  a17=(a17*a45);
  a17=(a17*a50);
  a17=(a17*a03);
  a17=(a17*a10);
  a71=(a71+a17);
  a26=(a26*a71);
  a43=(a43+a26);
  a26=(2.*a45);
  a63=(a63+a64);
  a63=(a63+a65);
  a26=(a26*a63);
  a43=(a43+a26);
  a26=-2.;
  a65=(a26*a12);
  a27=(a27+a29);
  a27=(a27+a31);
  a65=(a65*a27);
  a43=(a43+a65);
  a65=(a26*a20);
  a65=(a65*a12);
  a65=(a65*a73);
  a43=(a43+a65);
  a65=-2.6179938779914941e-01;
  a65=(a65*a05);
  a65=(a65*a03);
  a65=(a65*a59);
  a65=(a65*a10);
  a43=(a43+a65);
  a65=(a12*a02);
  a31=(a45*a41);
  a65=(a65-a31);
  a19=(a19*a65);
  a43=(a43+a19);
  a44=(a44*a03);
  a44=(a44*a10);
  a33=(a33*a12);
  a35=(a35*a12);
  a33=(a33+a35);
  a38=(a38*a12);
  a33=(a33+a38);
  a66=(a66*a45);
  a33=(a33-a66);
  a67=(a67*a45);
  a33=(a33-a67);
  a69=(a69*a45);
  a33=(a33-a69);
  a33=(a44*a33);
  a43=(a43+a33);
  a13=(a13*a10);
  a13=(a13*a21);
  a43=(a43+a13);
  a46=(a46*a10);
  a46=(a46*a60);
  a43=(a43+a46);
  a46=-4.4675469440295157e-01;
  a13=(a46*a37);
  a13=(a13*a12);
  a13=(a13*a03);
  a13=(a13*a07);
  a13=(a13*a10);
  a43=(a43+a13);
  a13=(a46*a51);
  a13=(a13*a45);
  a13=(a13*a03);
  a13=(a13*a07);
  a13=(a13*a10);
  a43=(a43+a13);
  a00=(a00*a43);
  a27=(a06*a27);
  a13=arg[5]? arg[5][15] : 0;
  a33=4.9087385212340517e-02;
  a33=(a33*a06);
  a33=(a33*a03);
  a33=(a33*a08);
  a13=(a13+a33);
  a33=(a37*a13);
  a27=(a27+a33);
  a33=(a37*a54);
  a27=(a27+a33);
  a18=(a14*a18);
  a27=(a27+a18);
  a09=(a09*a14);
  a09=(a09*a59);
  a09=(a09*a10);
  a16=(a16*a01);
  a16=(a16*a07);
  a16=(a16*a10);
  a09=(a09+a16);
  a74=(a74*a40);
  a74=(a74*a07);
  a74=(a74*a10);
  a09=(a09+a74);
  a74=(a40*a09);
  a27=(a27-a74);
  a74=(2.*a01);
  a74=(a74*a71);
  a27=(a27+a74);
  a26=(a26*a45);
  a28=(a28+a30);
  a28=(a28+a32);
  a26=(a26*a28);
  a27=(a27+a26);
  a20=(a20*a06);
  a20=(a20*a73);
  a27=(a27+a20);
  a20=(a14*a40);
  a73=(a20*a15);
  a27=(a27+a73);
  a20=(a20*a13);
  a27=(a27-a20);
  a04=(a04*a07);
  a04=(a04*a10);
  a21=(a04*a21);
  a27=(a27+a21);
  a72=(a04*a72);
  a27=(a27-a72);
  a72=(a34*a45);
  a21=(a36*a45);
  a72=(a72+a21);
  a21=(a39*a45);
  a72=(a72+a21);
  a72=(a44*a72);
  a27=(a27+a72);
  a02=(a46*a02);
  a02=(a02*a03);
  a02=(a02*a07);
  a02=(a02*a10);
  a27=(a27+a02);
  a56=(a56*a10);
  a56=(a56*a22);
  a27=(a27+a56);
  a37=(a47*a37);
  a56=(a37*a03);
  a56=(a56*a49);
  a56=(a56*a10);
  a27=(a27+a56);
  a46=(a46*a05);
  a05=(a46*a12);
  a05=(a05*a03);
  a05=(a05*a07);
  a05=(a05*a10);
  a27=(a27+a05);
  a05=-8.9350938880590314e-01;
  a56=(a05*a53);
  a56=(a56*a03);
  a56=(a56*a14);
  a56=(a56*a07);
  a56=(a56*a10);
  a27=(a27+a56);
  a47=(a47*a51);
  a56=(a47*a12);
  a56=(a56*a45);
  a56=(a56*a03);
  a56=(a56*a10);
  a27=(a27+a56);
  a56=-1.5707963267948966e+00;
  a56=(a56*a06);
  a49=(a56*a12);
  a02=(a49*a53);
  a02=(a02*a03);
  a02=(a02*a01);
  a02=(a02*a10);
  a27=(a27+a02);
  a56=(a56*a45);
  a53=(a56*a53);
  a53=(a53*a03);
  a53=(a53*a40);
  a53=(a53*a10);
  a27=(a27+a53);
  a55=(a55*a27);
  a00=(a00+a55);
  a55=(a51*a13);
  a51=(a51*a54);
  a55=(a55+a51);
  a09=(a01*a09);
  a55=(a55+a09);
  a06=(a06*a63);
  a55=(a55-a06);
  a48=(a14*a48);
  a55=(a55-a48);
  a48=(2.*a40);
  a48=(a48*a71);
  a55=(a55+a48);
  a48=(2.*a12);
  a48=(a48*a28);
  a55=(a55+a48);
  a48=(a14*a01);
  a13=(a48*a13);
  a55=(a55+a13);
  a48=(a48*a15);
  a55=(a55-a48);
  a04=(a04*a68);
  a55=(a55+a04);
  a42=(a42*a07);
  a42=(a42*a10);
  a42=(a42*a60);
  a55=(a55+a42);
  a57=(a57*a41);
  a57=(a57*a03);
  a57=(a57*a07);
  a57=(a57*a10);
  a55=(a55+a57);
  a34=(a34*a12);
  a36=(a36*a12);
  a34=(a34+a36);
  a39=(a39*a12);
  a34=(a34+a39);
  a44=(a44*a34);
  a55=(a55-a44);
  a47=(a47*a03);
  a47=(a47*a11);
  a47=(a47*a10);
  a55=(a55+a47);
  a58=(a58*a10);
  a58=(a58*a22);
  a55=(a55+a58);
  a46=(a46*a45);
  a46=(a46*a03);
  a46=(a46*a07);
  a46=(a46*a10);
  a55=(a55+a46);
  a05=(a05*a50);
  a05=(a05*a03);
  a05=(a05*a14);
  a05=(a05*a07);
  a05=(a05*a10);
  a55=(a55+a05);
  a37=(a37*a12);
  a37=(a37*a45);
  a37=(a37*a03);
  a37=(a37*a10);
  a55=(a55+a37);
  a49=(a49*a50);
  a49=(a49*a03);
  a49=(a49*a01);
  a49=(a49*a10);
  a55=(a55+a49);
  a56=(a56*a50);
  a56=(a56*a03);
  a56=(a56*a40);
  a56=(a56*a10);
  a55=(a55+a56);
  a52=(a52*a55);
  a00=(a00+a52);
  if (res[1]!=0) res[1][0]=a00;
  a23=(a23*a43);
  a61=(a61*a27);
  a23=(a23+a61);
  a70=(a70*a55);
  a23=(a23+a70);
  if (res[1]!=0) res[1][1]=a23;
  a25=(a25*a43);
  a62=(a62*a27);
  a25=(a25+a62);
  a24=(a24*a55);
  a25=(a25+a24);
  if (res[1]!=0) res[1][2]=a25;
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

/* centreline:(q[2],p[16])->(u[3x5]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4;
  a0=0.;
  if (res[0]!=0) res[0][0]=a0;
  if (res[0]!=0) res[0][1]=a0;
  if (res[0]!=0) res[0][2]=a0;
  a0=2.5000000000000000e-01;
  a1=arg[1]? arg[1][0] : 0;
  a0=(a0*a1);
  if (res[0]!=0) res[0][3]=a0;
  a0=1.9457161670742362e-01;
  a2=arg[0]? arg[0][0] : 0;
  a3=(a0*a2);
  if (res[0]!=0) res[0][4]=a3;
  a3=arg[0]? arg[0][1] : 0;
  a0=(a0*a3);
  if (res[0]!=0) res[0][5]=a0;
  a0=5.0000000000000000e-01;
  a0=(a0*a1);
  if (res[0]!=0) res[0][6]=a0;
  a0=6.7904622573064777e-01;
  a4=(a0*a2);
  if (res[0]!=0) res[0][7]=a4;
  a0=(a0*a3);
  if (res[0]!=0) res[0][8]=a0;
  a0=7.5000000000000000e-01;
  a0=(a0*a1);
  if (res[0]!=0) res[0][9]=a0;
  a0=1.3154946086017087e+00;
  a4=(a0*a2);
  if (res[0]!=0) res[0][10]=a4;
  a0=(a0*a3);
  if (res[0]!=0) res[0][11]=a0;
  if (res[0]!=0) res[0][12]=a1;
  a2=(2.*a2);
  if (res[0]!=0) res[0][13]=a2;
  a3=(2.*a3);
  if (res[0]!=0) res[0][14]=a3;
  return 0;
}

CASADI_SYMBOL_EXPORT int centreline(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int centreline_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void centreline_release(int mem) {
}

CASADI_SYMBOL_EXPORT void centreline_incref(void) {
}

CASADI_SYMBOL_EXPORT void centreline_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int centreline_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int centreline_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real centreline_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* centreline_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* centreline_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* centreline_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* centreline_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int centreline_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int centreline_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* energy:(q[2],qd[2],b[24],p[16])->(T,V) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41;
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
  a37=arg[1]? arg[1][1] : 0;
  a38=casadi_sq(a37);
  a36=(a36+a38);
  a38=arg[0]? arg[0][0] : 0;
  a39=casadi_sq(a38);
  a40=(a39*a10);
  a36=(a36+a40);
  a20=(a39*a20);
  a36=(a36+a20);
  a20=arg[0]? arg[0][1] : 0;
  a40=casadi_sq(a20);
  a10=(a40*a10);
  a36=(a36+a10);
  a12=(a40*a12);
  a36=(a36+a12);
  a12=(a33*a20);
  a10=(a12*a19);
  a10=(a10*a07);
  a36=(a36+a10);
  a10=(2.*a38);
  a10=(a10*a37);
  a10=(a10*a07);
  a36=(a36+a10);
  a10=(a33*a38);
  a41=(a10*a20);
  a41=(a41*a11);
  a41=(a41*a13);
  a36=(a36+a41);
  a00=(a00*a36);
  a02=(a02+a00);
  a00=3.0748014357443249e-01;
  a00=(a00*a14);
  a00=(a00*a15);
  a00=(a00*a16);
  a09=(a09*a19);
  a28=(a28*a03);
  a36=(a28*a37);
  a09=(a09+a36);
  a30=(a30*a19);
  a09=(a09+a30);
  a31=(a31*a05);
  a30=(a31*a37);
  a09=(a09+a30);
  a35=(a35*a19);
  a09=(a09+a35);
  a35=(2.*a26);
  a35=(a35*a08);
  a30=(a35*a37);
  a09=(a09+a30);
  a30=(a33*a18);
  a30=(a30*a03);
  a30=(a30*a38);
  a30=(a30*a13);
  a09=(a09+a30);
  a30=(a33*a21);
  a30=(a30*a03);
  a30=(a30*a20);
  a30=(a30*a07);
  a09=(a09+a30);
  a30=(a33*a23);
  a30=(a30*a05);
  a30=(a30*a38);
  a30=(a30*a13);
  a09=(a09+a30);
  a30=(a33*a04);
  a30=(a30*a05);
  a30=(a30*a20);
  a30=(a30*a07);
  a09=(a09+a30);
  a30=(a33*a25);
  a30=(a30*a08);
  a30=(a30*a38);
  a30=(a30*a13);
  a09=(a09+a30);
  a30=(a33*a06);
  a30=(a30*a08);
  a30=(a30*a20);
  a30=(a30*a07);
  a09=(a09+a30);
  a27=(a27*a03);
  a27=(a27*a20);
  a27=(a27*a11);
  a09=(a09+a27);
  a28=(a28*a38);
  a28=(a28*a07);
  a09=(a09+a28);
  a29=(a29*a05);
  a29=(a29*a20);
  a29=(a29*a11);
  a09=(a09+a29);
  a31=(a31*a38);
  a31=(a31*a07);
  a09=(a09+a31);
  a31=(2.*a25);
  a31=(a31*a08);
  a31=(a31*a20);
  a31=(a31*a11);
  a09=(a09+a31);
  a35=(a35*a38);
  a35=(a35*a07);
  a09=(a09+a35);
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
  a10=(a10*a07);
  a10=(a10*a11);
  a33=(a33+a10);
  a12=(a12*a07);
  a12=(a12*a13);
  a33=(a33+a12);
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
  a01=3.0341804639797748e-01;
  a18=arg[3]? arg[3][3] : 0;
  a01=(a01*a18);
  a01=(a01/a34);
  a39=(a01*a39);
  a39=(a39*a17);
  a02=(a02+a39);
  a01=(a01*a40);
  a01=(a01*a17);
  a02=(a02+a01);
  a01=-6.1496028714886497e-01;
  a01=(a01*a14);
  a01=(a01*a15);
  a01=(a01*a16);
  a21=(a21*a32);
  a21=(a21*a38);
  a22=(a22*a32);
  a22=(a22*a20);
  a21=(a21+a22);
  a04=(a04*a00);
  a04=(a04*a38);
  a21=(a21+a04);
  a24=(a24*a00);
  a24=(a24*a20);
  a21=(a21+a24);
  a06=(a06*a23);
  a06=(a06*a38);
  a21=(a21+a06);
  a26=(a26*a23);
  a26=(a26*a20);
  a21=(a21+a26);
  a01=(a01*a21);
  a02=(a02+a01);
  if (res[1]!=0) res[1][0]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int energy(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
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

/* elastic_matrices:(q[2],p[16])->(Mff[2x2],Cff[2x2],Kff[2x2]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=7.8539816339744828e-01;
  a1=arg[1]? arg[1][0] : 0;
  a0=(a0*a1);
  a2=arg[1]? arg[1][5] : 0;
  a3=(a0*a2);
  a4=arg[1]? arg[1][1] : 0;
  a4=casadi_sq(a4);
  a5=arg[1]? arg[1][2] : 0;
  a5=casadi_sq(a5);
  a6=(a4-a5);
  a3=(a3*a6);
  if (res[0]!=0) res[0][0]=a3;
  a7=0.;
  if (res[0]!=0) res[0][1]=a7;
  if (res[0]!=0) res[0][2]=a7;
  if (res[0]!=0) res[0][3]=a3;
  a3=arg[1]? arg[1][6] : 0;
  a0=(a0*a3);
  a0=(a0*a2);
  a0=(a0*a6);
  a6=6.0683609279595496e-01;
  a2=arg[1]? arg[1][3] : 0;
  a6=(a6*a2);
  a2=arg[1]? arg[1][7] : 0;
  a2=(a6*a2);
  a3=casadi_sq(a1);
  a1=(a1*a3);
  a2=(a2/a1);
  a4=casadi_sq(a4);
  a5=casadi_sq(a5);
  a4=(a4-a5);
  a2=(a2*a4);
  a0=(a0+a2);
  if (res[1]!=0) res[1][0]=a0;
  if (res[1]!=0) res[1][1]=a7;
  if (res[1]!=0) res[1][2]=a7;
  if (res[1]!=0) res[1][3]=a0;
  a6=(a6/a1);
  a6=(a6*a4);
  if (res[2]!=0) res[2][0]=a6;
  if (res[2]!=0) res[2][1]=a7;
  if (res[2]!=0) res[2][2]=a7;
  if (res[2]!=0) res[2][3]=a6;
  return 0;
}

CASADI_SYMBOL_EXPORT int elastic_matrices(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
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

/* mass_f:(q[2],p[16])->(M[8x8]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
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
  a10=6.1496028714886497e-01;
  a10=(a10*a02);
  a11=arg[0]? arg[0][1] : 0;
  a12=(a10*a11);
  a12=(a12*a03);
  a12=(a12*a07);
  if (res[0]!=0) res[0][4]=a12;
  a13=-6.1496028714886497e-01;
  a13=(a13*a02);
  a14=arg[0]? arg[0][0] : 0;
  a15=(a13*a14);
  a15=(a15*a03);
  a15=(a15*a07);
  if (res[0]!=0) res[0][5]=a15;
  if (res[0]!=0) res[0][6]=a09;
  if (res[0]!=0) res[0][7]=a09;
  if (res[0]!=0) res[0][8]=a09;
  if (res[0]!=0) res[0][9]=a00;
  if (res[0]!=0) res[0][10]=a09;
  a13=(a13*a11);
  a13=(a13*a03);
  a13=(a13*a07);
  if (res[0]!=0) res[0][11]=a13;
  if (res[0]!=0) res[0][12]=a09;
  a16=3.9269908169872414e-01;
  a16=(a16*a03);
  a17=casadi_sq(a02);
  a16=(a16*a17);
  a16=(a16*a07);
  if (res[0]!=0) res[0][13]=a16;
  a18=(a10*a03);
  a18=(a18*a07);
  if (res[0]!=0) res[0][14]=a18;
  if (res[0]!=0) res[0][15]=a09;
  if (res[0]!=0) res[0][16]=a09;
  if (res[0]!=0) res[0][17]=a09;
  if (res[0]!=0) res[0][18]=a00;
  a10=(a10*a14);
  a10=(a10*a03);
  a10=(a10*a07);
  if (res[0]!=0) res[0][19]=a10;
  a00=-3.9269908169872414e-01;
  a00=(a00*a03);
  a00=(a00*a17);
  a00=(a00*a07);
  if (res[0]!=0) res[0][20]=a00;
  if (res[0]!=0) res[0][21]=a09;
  if (res[0]!=0) res[0][22]=a09;
  if (res[0]!=0) res[0][23]=a18;
  if (res[0]!=0) res[0][24]=a09;
  if (res[0]!=0) res[0][25]=a13;
  if (res[0]!=0) res[0][26]=a10;
  a10=arg[1]? arg[1][14] : 0;
  a13=9.8174770424681035e-02;
  a13=(a13*a02);
  a13=(a13*a03);
  a05=casadi_sq(a05);
  a06=casadi_sq(a06);
  a05=(a05-a06);
  a13=(a13*a05);
  a10=(a10+a13);
  a13=casadi_sq(a14);
  a06=casadi_sq(a11);
  a19=(a13+a06);
  a19=(a08*a19);
  a10=(a10+a19);
  if (res[0]!=0) res[0][27]=a10;
  a10=-4.4675469440295157e-01;
  a19=(a10*a14);
  a19=(a19*a03);
  a19=(a19*a17);
  a19=(a19*a07);
  if (res[0]!=0) res[0][28]=a19;
  a20=(a10*a11);
  a20=(a20*a03);
  a20=(a20*a17);
  a20=(a20*a07);
  if (res[0]!=0) res[0][29]=a20;
  a21=-7.8539816339744828e-01;
  a21=(a21*a02);
  a22=(a21*a11);
  a22=(a22*a03);
  a22=(a22*a07);
  if (res[0]!=0) res[0][30]=a22;
  a01=(a01*a14);
  a01=(a01*a03);
  a01=(a01*a07);
  if (res[0]!=0) res[0][31]=a01;
  if (res[0]!=0) res[0][32]=a12;
  if (res[0]!=0) res[0][33]=a09;
  if (res[0]!=0) res[0][34]=a00;
  if (res[0]!=0) res[0][35]=a19;
  a19=arg[1]? arg[1][15] : 0;
  a00=2.6179938779914941e-01;
  a00=(a00*a03);
  a12=(a02*a17);
  a00=(a00*a12);
  a00=(a00*a07);
  a19=(a19+a00);
  a00=4.9087385212340517e-02;
  a00=(a00*a02);
  a00=(a00*a03);
  a00=(a00*a05);
  a19=(a19+a00);
  a06=(a04*a06);
  a06=(a06*a07);
  a06=(a19+a06);
  if (res[0]!=0) res[0][36]=a06;
  a21=(a21*a14);
  a21=(a21*a11);
  a21=(a21*a03);
  a21=(a21*a07);
  if (res[0]!=0) res[0][37]=a21;
  if (res[0]!=0) res[0][38]=a09;
  a10=(a10*a03);
  a10=(a10*a17);
  a10=(a10*a07);
  if (res[0]!=0) res[0][39]=a10;
  if (res[0]!=0) res[0][40]=a15;
  if (res[0]!=0) res[0][41]=a16;
  if (res[0]!=0) res[0][42]=a09;
  if (res[0]!=0) res[0][43]=a20;
  if (res[0]!=0) res[0][44]=a21;
  a04=(a04*a13);
  a04=(a04*a07);
  a19=(a19+a04);
  if (res[0]!=0) res[0][45]=a19;
  a19=4.4675469440295157e-01;
  a19=(a19*a03);
  a19=(a19*a17);
  a19=(a19*a07);
  if (res[0]!=0) res[0][46]=a19;
  if (res[0]!=0) res[0][47]=a09;
  if (res[0]!=0) res[0][48]=a09;
  if (res[0]!=0) res[0][49]=a18;
  if (res[0]!=0) res[0][50]=a09;
  if (res[0]!=0) res[0][51]=a22;
  if (res[0]!=0) res[0][52]=a09;
  if (res[0]!=0) res[0][53]=a19;
  if (res[0]!=0) res[0][54]=a08;
  if (res[0]!=0) res[0][55]=a09;
  if (res[0]!=0) res[0][56]=a09;
  if (res[0]!=0) res[0][57]=a09;
  if (res[0]!=0) res[0][58]=a18;
  if (res[0]!=0) res[0][59]=a01;
  if (res[0]!=0) res[0][60]=a10;
  if (res[0]!=0) res[0][61]=a09;
  if (res[0]!=0) res[0][62]=a09;
  if (res[0]!=0) res[0][63]=a08;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_f(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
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
    case 0: return casadi_s8;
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

/* ode_jac:(t,q[2],qd[2],b[24],p[16],u[3])->(dqdd_dq[2x2],dqdd_dqd[2x2]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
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
  a04=arg[4]? arg[4][0] : 0;
  a05=casadi_sq(a04);
  a05=(a04*a05);
  a03=(a03/a05);
  a05=(a01*a03);
  a06=7.8539816339744828e-01;
  a06=(a06*a04);
  a07=arg[4]? arg[4][5] : 0;
  a08=(a06*a07);
  a00=(a00-a02);
  a02=(a08*a00);
  a09=arg[3]? arg[3][15] : 0;
  a10=casadi_sq(a09);
  a11=arg[3]? arg[3][17] : 0;
  a12=casadi_sq(a11);
  a12=(a10+a12);
  a12=(a02*a12);
  a12=(a05-a12);
  a13=(a00*a08);
  a12=(a12/a13);
  a12=(-a12);
  if (res[0]!=0) res[0][0]=a12;
  a12=arg[3]? arg[3][16] : 0;
  a11=(a11*a12);
  a11=(a02*a11);
  a14=arg[3]? arg[3][21] : 0;
  a06=(a06*a14);
  a06=(a07*a06);
  a06=(a00*a06);
  a06=(a11+a06);
  a06=(a06/a13);
  a06=(-a06);
  if (res[0]!=0) res[0][1]=a06;
  a06=-7.8539816339744828e-01;
  a06=(a06*a04);
  a06=(a06*a14);
  a07=(a07*a06);
  a07=(a00*a07);
  a11=(a11+a07);
  a11=(a11/a13);
  a11=(-a11);
  if (res[0]!=0) res[0][2]=a11;
  a12=casadi_sq(a12);
  a10=(a10+a12);
  a02=(a02*a10);
  a05=(a05-a02);
  a05=(a05/a13);
  a05=(-a05);
  if (res[0]!=0) res[0][3]=a05;
  a05=arg[4]? arg[4][6] : 0;
  a08=(a08*a05);
  a00=(a00*a08);
  a08=arg[4]? arg[4][7] : 0;
  a03=(a03*a08);
  a01=(a01*a03);
  a00=(a00+a01);
  a00=(a00/a13);
  a00=(-a00);
  if (res[1]!=0) res[1][0]=a00;
  a13=(2.*a09);
  a13=(-a13);
  if (res[1]!=0) res[1][1]=a13;
  a13=-2.;
  a13=(a13*a09);
  a13=(-a13);
  if (res[1]!=0) res[1][2]=a13;
  if (res[1]!=0) res[1][3]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int ode_jac(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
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

/* mass:(q[9],p[16])->(M[8x8]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37;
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
  a16=-6.1496028714886497e-01;
  a16=(a16*a08);
  a27=arg[0]? arg[0][8] : 0;
  a02=(a16*a27);
  a02=(a02*a09);
  a02=(a02*a13);
  a29=(a02*a21);
  a30=6.1496028714886497e-01;
  a30=(a30*a08);
  a31=arg[0]? arg[0][7] : 0;
  a32=(a30*a31);
  a32=(a32*a09);
  a32=(a32*a13);
  a33=(a32*a25);
  a29=(a29+a33);
  if (res[0]!=0) res[0][3]=a29;
  a29=(a30*a27);
  a29=(a29*a09);
  a29=(a29*a13);
  a33=(a29*a05);
  a34=-3.9269908169872414e-01;
  a34=(a34*a09);
  a35=casadi_sq(a08);
  a34=(a34*a35);
  a34=(a34*a13);
  a36=(a34*a25);
  a33=(a33+a36);
  if (res[0]!=0) res[0][4]=a33;
  a16=(a16*a31);
  a16=(a16*a09);
  a16=(a16*a13);
  a33=(a16*a05);
  a36=3.9269908169872414e-01;
  a36=(a36*a09);
  a36=(a36*a35);
  a36=(a36*a13);
  a37=(a36*a21);
  a33=(a33+a37);
  if (res[0]!=0) res[0][5]=a33;
  a30=(a30*a09);
  a30=(a30*a13);
  a33=(a30*a21);
  if (res[0]!=0) res[0][6]=a33;
  a33=(a30*a25);
  if (res[0]!=0) res[0][7]=a33;
  a33=(a15*a18);
  a37=(a22*a04);
  a33=(a33+a37);
  a37=(a26*a17);
  a33=(a33+a37);
  if (res[0]!=0) res[0][8]=a33;
  a33=(a20*a18);
  a37=(a28*a04);
  a33=(a33+a37);
  a37=(a03*a17);
  a33=(a33+a37);
  if (res[0]!=0) res[0][9]=a33;
  a33=(a24*a18);
  a37=(a19*a04);
  a33=(a33+a37);
  a37=(a06*a17);
  a33=(a33+a37);
  if (res[0]!=0) res[0][10]=a33;
  a33=(a02*a04);
  a37=(a32*a17);
  a33=(a33+a37);
  if (res[0]!=0) res[0][11]=a33;
  a33=(a29*a18);
  a37=(a34*a17);
  a33=(a33+a37);
  if (res[0]!=0) res[0][12]=a33;
  a33=(a16*a18);
  a37=(a36*a04);
  a33=(a33+a37);
  if (res[0]!=0) res[0][13]=a33;
  a33=(a30*a04);
  if (res[0]!=0) res[0][14]=a33;
  a33=(a30*a17);
  if (res[0]!=0) res[0][15]=a33;
  a15=(a15*a23);
  a22=(a22*a01);
  a15=(a15+a22);
  a26=(a26*a00);
  a15=(a15+a26);
  if (res[0]!=0) res[0][16]=a15;
  a20=(a20*a23);
  a28=(a28*a01);
  a20=(a20+a28);
  a03=(a03*a00);
  a20=(a20+a03);
  if (res[0]!=0) res[0][17]=a20;
  a24=(a24*a23);
  a19=(a19*a01);
  a24=(a24+a19);
  a06=(a06*a00);
  a24=(a24+a06);
  if (res[0]!=0) res[0][18]=a24;
  a24=(a02*a01);
  a06=(a32*a00);
  a24=(a24+a06);
  if (res[0]!=0) res[0][19]=a24;
  a24=(a29*a23);
  a06=(a34*a00);
  a24=(a24+a06);
  if (res[0]!=0) res[0][20]=a24;
  a24=(a16*a23);
  a06=(a36*a01);
  a24=(a24+a06);
  if (res[0]!=0) res[0][21]=a24;
  a24=(a30*a01);
  if (res[0]!=0) res[0][22]=a24;
  a24=(a30*a00);
  if (res[0]!=0) res[0][23]=a24;
  a24=(a21*a02);
  a06=(a25*a32);
  a24=(a24+a06);
  if (res[0]!=0) res[0][24]=a24;
  a24=(a04*a02);
  a06=(a17*a32);
  a24=(a24+a06);
  if (res[0]!=0) res[0][25]=a24;
  a02=(a01*a02);
  a32=(a00*a32);
  a02=(a02+a32);
  if (res[0]!=0) res[0][26]=a02;
  a02=arg[1]? arg[1][14] : 0;
  a32=9.8174770424681035e-02;
  a32=(a32*a08);
  a32=(a32*a09);
  a11=casadi_sq(a11);
  a12=casadi_sq(a12);
  a11=(a11-a12);
  a32=(a32*a11);
  a02=(a02+a32);
  a32=casadi_sq(a31);
  a12=casadi_sq(a27);
  a24=(a32+a12);
  a24=(a14*a24);
  a02=(a02+a24);
  if (res[0]!=0) res[0][27]=a02;
  a02=-4.4675469440295157e-01;
  a24=(a02*a31);
  a24=(a24*a09);
  a24=(a24*a35);
  a24=(a24*a13);
  if (res[0]!=0) res[0][28]=a24;
  a06=(a02*a27);
  a06=(a06*a09);
  a06=(a06*a35);
  a06=(a06*a13);
  if (res[0]!=0) res[0][29]=a06;
  a19=-7.8539816339744828e-01;
  a19=(a19*a08);
  a20=(a19*a27);
  a20=(a20*a09);
  a20=(a20*a13);
  if (res[0]!=0) res[0][30]=a20;
  a07=(a07*a31);
  a07=(a07*a09);
  a07=(a07*a13);
  if (res[0]!=0) res[0][31]=a07;
  a03=(a05*a29);
  a28=(a25*a34);
  a03=(a03+a28);
  if (res[0]!=0) res[0][32]=a03;
  a03=(a18*a29);
  a28=(a17*a34);
  a03=(a03+a28);
  if (res[0]!=0) res[0][33]=a03;
  a29=(a23*a29);
  a34=(a00*a34);
  a29=(a29+a34);
  if (res[0]!=0) res[0][34]=a29;
  if (res[0]!=0) res[0][35]=a24;
  a24=arg[1]? arg[1][15] : 0;
  a29=2.6179938779914941e-01;
  a29=(a29*a09);
  a34=(a08*a35);
  a29=(a29*a34);
  a29=(a29*a13);
  a24=(a24+a29);
  a29=4.9087385212340517e-02;
  a29=(a29*a08);
  a29=(a29*a09);
  a29=(a29*a11);
  a24=(a24+a29);
  a12=(a10*a12);
  a12=(a12*a13);
  a12=(a24+a12);
  if (res[0]!=0) res[0][36]=a12;
  a19=(a19*a31);
  a19=(a19*a27);
  a19=(a19*a09);
  a19=(a19*a13);
  if (res[0]!=0) res[0][37]=a19;
  a27=0.;
  if (res[0]!=0) res[0][38]=a27;
  a02=(a02*a09);
  a02=(a02*a35);
  a02=(a02*a13);
  if (res[0]!=0) res[0][39]=a02;
  a05=(a05*a16);
  a31=(a21*a36);
  a05=(a05+a31);
  if (res[0]!=0) res[0][40]=a05;
  a18=(a18*a16);
  a05=(a04*a36);
  a18=(a18+a05);
  if (res[0]!=0) res[0][41]=a18;
  a23=(a23*a16);
  a36=(a01*a36);
  a23=(a23+a36);
  if (res[0]!=0) res[0][42]=a23;
  if (res[0]!=0) res[0][43]=a06;
  if (res[0]!=0) res[0][44]=a19;
  a10=(a10*a32);
  a10=(a10*a13);
  a24=(a24+a10);
  if (res[0]!=0) res[0][45]=a24;
  a24=4.4675469440295157e-01;
  a24=(a24*a09);
  a24=(a24*a35);
  a24=(a24*a13);
  if (res[0]!=0) res[0][46]=a24;
  if (res[0]!=0) res[0][47]=a27;
  a21=(a21*a30);
  if (res[0]!=0) res[0][48]=a21;
  a04=(a04*a30);
  if (res[0]!=0) res[0][49]=a04;
  a01=(a01*a30);
  if (res[0]!=0) res[0][50]=a01;
  if (res[0]!=0) res[0][51]=a20;
  if (res[0]!=0) res[0][52]=a27;
  if (res[0]!=0) res[0][53]=a24;
  if (res[0]!=0) res[0][54]=a14;
  if (res[0]!=0) res[0][55]=a27;
  a25=(a25*a30);
  if (res[0]!=0) res[0][56]=a25;
  a17=(a17*a30);
  if (res[0]!=0) res[0][57]=a17;
  a00=(a00*a30);
  if (res[0]!=0) res[0][58]=a00;
  if (res[0]!=0) res[0][59]=a07;
  if (res[0]!=0) res[0][60]=a02;
  if (res[0]!=0) res[0][61]=a27;
  if (res[0]!=0) res[0][62]=a27;
  if (res[0]!=0) res[0][63]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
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
    case 0: return casadi_s9;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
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

/* mass_jac_q:(q[9],p[16])->(dM_dq[64x9,188nz]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  casadi_real a96, a97, a98;
  a00=arg[0]? arg[0][4] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=(a00*a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a05=(a03*a04);
  a06=(a02-a05);
  a06=(2.*a06);
  a07=arg[1]? arg[1][13] : 0;
  a08=7.8539816339744828e-01;
  a09=arg[1]? arg[1][0] : 0;
  a08=(a08*a09);
  a10=arg[1]? arg[1][5] : 0;
  a11=(a08*a10);
  a12=arg[1]? arg[1][1] : 0;
  a12=casadi_sq(a12);
  a13=arg[1]? arg[1][2] : 0;
  a13=casadi_sq(a13);
  a12=(a12-a13);
  a13=(a11*a12);
  a07=(a07+a13);
  a14=(-a04);
  a14=(2.*a14);
  a15=(a07*a14);
  a16=(a06*a15);
  a17=(a06*a07);
  a18=(a17*a14);
  a16=(a16+a18);
  a18=(a00*a04);
  a19=(a03*a01);
  a20=(a18+a19);
  a20=(2.*a20);
  a21=(2.*a01);
  a22=(a07*a21);
  a23=(a20*a22);
  a24=(a20*a07);
  a25=(a24*a21);
  a26=(a23+a25);
  a16=(a16+a26);
  if (res[0]!=0) res[0][0]=a16;
  a16=1.;
  a26=casadi_sq(a01);
  a27=casadi_sq(a04);
  a28=(a26+a27);
  a28=(2.*a28);
  a28=(a16-a28);
  a29=(2.*a04);
  a30=(a07*a29);
  a31=(a28*a30);
  a32=casadi_sq(a00);
  a27=(a32+a27);
  a27=(2.*a27);
  a27=(a16-a27);
  a33=(a27*a07);
  a34=(a33*a14);
  a34=(a31+a34);
  a35=(-a00);
  a35=(2.*a35);
  a36=(a07*a35);
  a37=(a20*a36);
  a38=(a01*a04);
  a39=(a03*a00);
  a40=(a38-a39);
  a40=(2.*a40);
  a41=(a40*a07);
  a42=(a41*a21);
  a37=(a37+a42);
  a34=(a34+a37);
  if (res[0]!=0) res[0][1]=a34;
  a34=(-a01);
  a34=(2.*a34);
  a37=(a07*a34);
  a43=(a28*a37);
  a44=(2.*a00);
  a45=(a07*a44);
  a46=(a06*a45);
  a38=(a38+a39);
  a38=(2.*a38);
  a39=(a38*a07);
  a47=(a39*a14);
  a47=(a46+a47);
  a43=(a43+a47);
  a32=(a32+a26);
  a32=(2.*a32);
  a16=(a16-a32);
  a32=(a16*a07);
  a26=(a32*a21);
  a43=(a43+a26);
  if (res[0]!=0) res[0][2]=a43;
  a43=-6.1496028714886497e-01;
  a43=(a43*a09);
  a47=arg[0]? arg[0][8] : 0;
  a48=(a43*a47);
  a48=(a48*a10);
  a48=(a48*a12);
  a49=(a48*a14);
  a50=6.1496028714886497e-01;
  a50=(a50*a09);
  a51=arg[0]? arg[0][7] : 0;
  a52=(a50*a51);
  a52=(a52*a10);
  a52=(a52*a12);
  a53=(a52*a21);
  a49=(a49+a53);
  if (res[0]!=0) res[0][3]=a49;
  a54=-3.9269908169872414e-01;
  a54=(a54*a10);
  a55=casadi_sq(a09);
  a54=(a54*a55);
  a54=(a54*a12);
  a56=(a54*a21);
  if (res[0]!=0) res[0][4]=a56;
  a57=3.9269908169872414e-01;
  a57=(a57*a10);
  a57=(a57*a55);
  a57=(a57*a12);
  a58=(a57*a14);
  if (res[0]!=0) res[0][5]=a58;
  a59=(a50*a10);
  a59=(a59*a12);
  a14=(a59*a14);
  if (res[0]!=0) res[0][6]=a14;
  a60=(a59*a21);
  if (res[0]!=0) res[0][7]=a60;
  a61=(a28*a07);
  a62=(a61*a29);
  a63=(a27*a15);
  a63=(a62+a63);
  a64=(a40*a22);
  a65=(a24*a35);
  a65=(a64+a65);
  a63=(a63+a65);
  if (res[0]!=0) res[0][8]=a63;
  a02=(a02+a05);
  a02=(2.*a02);
  a05=(a02*a30);
  a63=(a02*a07);
  a65=(a63*a29);
  a66=(a05+a65);
  a67=(a40*a36);
  a68=(a41*a35);
  a67=(a67+a68);
  a66=(a66+a67);
  if (res[0]!=0) res[0][9]=a66;
  a66=(a02*a37);
  a18=(a18-a19);
  a18=(2.*a18);
  a19=(a18*a07);
  a67=(a19*a29);
  a66=(a66+a67);
  a68=(a27*a45);
  a66=(a66+a68);
  a69=(a32*a35);
  a66=(a66+a69);
  if (res[0]!=0) res[0][10]=a66;
  a66=(a52*a35);
  if (res[0]!=0) res[0][11]=a66;
  a69=(a50*a47);
  a69=(a69*a10);
  a69=(a69*a12);
  a70=(a69*a29);
  a71=(a54*a35);
  a71=(a70+a71);
  if (res[0]!=0) res[0][12]=a71;
  a72=(a43*a51);
  a72=(a72*a10);
  a72=(a72*a12);
  a73=(a72*a29);
  if (res[0]!=0) res[0][13]=a73;
  a35=(a59*a35);
  if (res[0]!=0) res[0][14]=a35;
  a74=(a61*a34);
  a15=(a38*a15);
  a75=(a17*a44);
  a15=(a15+a75);
  a74=(a74+a15);
  a15=(a16*a22);
  a74=(a74+a15);
  if (res[0]!=0) res[0][15]=a74;
  a74=(a18*a30);
  a76=(a63*a34);
  a76=(a74+a76);
  a77=(a33*a44);
  a76=(a76+a77);
  a36=(a16*a36);
  a76=(a76+a36);
  if (res[0]!=0) res[0][16]=a76;
  a37=(a18*a37);
  a76=(a19*a34);
  a37=(a37+a76);
  a76=(a38*a45);
  a36=(a39*a44);
  a78=(a76+a36);
  a37=(a37+a78);
  if (res[0]!=0) res[0][17]=a37;
  a37=(a48*a44);
  if (res[0]!=0) res[0][18]=a37;
  a78=(a69*a34);
  if (res[0]!=0) res[0][19]=a78;
  a34=(a72*a34);
  a79=(a57*a44);
  a34=(a34+a79);
  if (res[0]!=0) res[0][20]=a34;
  a80=(a59*a44);
  if (res[0]!=0) res[0][21]=a80;
  if (res[0]!=0) res[0][22]=a49;
  if (res[0]!=0) res[0][23]=a66;
  if (res[0]!=0) res[0][24]=a37;
  if (res[0]!=0) res[0][25]=a56;
  if (res[0]!=0) res[0][26]=a71;
  if (res[0]!=0) res[0][27]=a78;
  if (res[0]!=0) res[0][28]=a58;
  if (res[0]!=0) res[0][29]=a73;
  if (res[0]!=0) res[0][30]=a34;
  if (res[0]!=0) res[0][31]=a14;
  if (res[0]!=0) res[0][32]=a80;
  if (res[0]!=0) res[0][33]=a60;
  if (res[0]!=0) res[0][34]=a35;
  a35=(a06*a22);
  a14=(a17*a21);
  a34=(a35+a14);
  a58=(a20*a30);
  a78=(a24*a29);
  a71=(a58+a78);
  a34=(a34+a71);
  if (res[0]!=0) res[0][35]=a34;
  a34=(a28*a22);
  a71=(a33*a21);
  a66=4.;
  a00=(a66*a00);
  a49=(a07*a00);
  a81=(a06*a49);
  a81=(a71-a81);
  a34=(a34+a81);
  a81=(-a03);
  a81=(2.*a81);
  a82=(a07*a81);
  a83=(a20*a82);
  a84=(a41*a29);
  a83=(a83+a84);
  a34=(a34+a83);
  if (res[0]!=0) res[0][36]=a34;
  a03=(2.*a03);
  a34=(a07*a03);
  a83=(a06*a34);
  a85=(a39*a21);
  a83=(a83+a85);
  a31=(a31+a83);
  a83=(a32*a29);
  a86=(a20*a49);
  a86=(a83-a86);
  a31=(a31+a86);
  if (res[0]!=0) res[0][37]=a31;
  a31=(a48*a21);
  a86=(a52*a29);
  a87=(a31+a86);
  if (res[0]!=0) res[0][38]=a87;
  a88=(a54*a29);
  if (res[0]!=0) res[0][39]=a88;
  a89=(a57*a21);
  if (res[0]!=0) res[0][40]=a89;
  if (res[0]!=0) res[0][41]=a60;
  a90=(a59*a29);
  if (res[0]!=0) res[0][42]=a90;
  a91=(a61*a21);
  a92=(a27*a22);
  a93=(a17*a00);
  a93=(a92-a93);
  a91=(a91+a93);
  a93=(a40*a30);
  a94=(a24*a81);
  a94=(a93+a94);
  a91=(a91+a94);
  if (res[0]!=0) res[0][43]=a91;
  a91=(a02*a22);
  a94=(a63*a21);
  a91=(a91+a94);
  a94=(a27*a49);
  a95=(a33*a00);
  a94=(a94+a95);
  a91=(a91-a94);
  a94=(a40*a82);
  a95=(a41*a81);
  a94=(a94+a95);
  a91=(a91+a94);
  if (res[0]!=0) res[0][44]=a91;
  a91=(a19*a21);
  a05=(a05+a91);
  a91=(a27*a34);
  a94=(a39*a00);
  a91=(a91-a94);
  a05=(a05+a91);
  a91=(a32*a81);
  a94=(a40*a49);
  a91=(a91-a94);
  a05=(a05+a91);
  if (res[0]!=0) res[0][45]=a05;
  a05=(a52*a81);
  a91=(a48*a00);
  a05=(a05-a91);
  if (res[0]!=0) res[0][46]=a05;
  a91=(a69*a21);
  a94=(a54*a81);
  a91=(a91+a94);
  if (res[0]!=0) res[0][47]=a91;
  a21=(a72*a21);
  a94=(a57*a00);
  a21=(a21-a94);
  if (res[0]!=0) res[0][48]=a21;
  a94=(a59*a00);
  a94=(-a94);
  if (res[0]!=0) res[0][49]=a94;
  a95=(a59*a81);
  if (res[0]!=0) res[0][50]=a95;
  a96=(a38*a22);
  a97=(a17*a03);
  a97=(a96+a97);
  a62=(a62+a97);
  a97=(a16*a30);
  a98=(a24*a00);
  a98=(a97-a98);
  a62=(a62+a98);
  if (res[0]!=0) res[0][51]=a62;
  a22=(a18*a22);
  a22=(a22+a65);
  a65=(a33*a03);
  a62=(a38*a49);
  a65=(a65-a62);
  a22=(a22+a65);
  a65=(a16*a82);
  a62=(a41*a00);
  a65=(a65-a62);
  a22=(a22+a65);
  if (res[0]!=0) res[0][52]=a22;
  a74=(a74+a67);
  a67=(a38*a34);
  a22=(a39*a03);
  a67=(a67+a22);
  a74=(a74+a67);
  a49=(a16*a49);
  a67=(a32*a00);
  a49=(a49+a67);
  a74=(a74-a49);
  if (res[0]!=0) res[0][53]=a74;
  a74=(a48*a03);
  a49=(a52*a00);
  a74=(a74-a49);
  if (res[0]!=0) res[0][54]=a74;
  a00=(a54*a00);
  a70=(a70-a00);
  if (res[0]!=0) res[0][55]=a70;
  a00=(a57*a03);
  a73=(a73+a00);
  if (res[0]!=0) res[0][56]=a73;
  a00=(a59*a03);
  if (res[0]!=0) res[0][57]=a00;
  if (res[0]!=0) res[0][58]=a94;
  if (res[0]!=0) res[0][59]=a87;
  if (res[0]!=0) res[0][60]=a05;
  if (res[0]!=0) res[0][61]=a74;
  if (res[0]!=0) res[0][62]=a88;
  if (res[0]!=0) res[0][63]=a91;
  if (res[0]!=0) res[0][64]=a70;
  if (res[0]!=0) res[0][65]=a89;
  if (res[0]!=0) res[0][66]=a21;
  if (res[0]!=0) res[0][67]=a73;
  if (res[0]!=0) res[0][68]=a60;
  if (res[0]!=0) res[0][69]=a94;
  if (res[0]!=0) res[0][70]=a00;
  if (res[0]!=0) res[0][71]=a90;
  if (res[0]!=0) res[0][72]=a95;
  if (res[0]!=0) res[0][73]=a94;
  a46=(a46+a75);
  a01=(a66*a01);
  a75=(a07*a01);
  a94=(a28*a75);
  a73=(a61*a01);
  a94=(a94+a73);
  a46=(a46-a94);
  a94=(a20*a34);
  a73=(a24*a03);
  a94=(a94+a73);
  a46=(a46+a94);
  if (res[0]!=0) res[0][74]=a46;
  a46=(a28*a45);
  a94=(a63*a01);
  a94=(a46-a94);
  a94=(a94+a77);
  a77=(a41*a03);
  a58=(a58+a77);
  a94=(a94+a58);
  if (res[0]!=0) res[0][75]=a94;
  a94=(a28*a82);
  a58=(a19*a01);
  a94=(a94-a58);
  a58=(a06*a30);
  a58=(a58+a36);
  a94=(a94+a58);
  a58=(a32*a03);
  a36=(a20*a75);
  a58=(a58-a36);
  a94=(a94+a58);
  if (res[0]!=0) res[0][76]=a94;
  a94=(a52*a03);
  a37=(a37+a94);
  if (res[0]!=0) res[0][77]=a37;
  a94=(a54*a03);
  a58=(a69*a01);
  a94=(a94-a58);
  if (res[0]!=0) res[0][78]=a94;
  a58=(a72*a01);
  a79=(a79-a58);
  if (res[0]!=0) res[0][79]=a79;
  if (res[0]!=0) res[0][80]=a80;
  if (res[0]!=0) res[0][81]=a00;
  a58=(a61*a44);
  a36=(a02*a75);
  a36=(a58-a36);
  a36=(a36+a68);
  a68=(a40*a34);
  a68=(a68+a78);
  a36=(a36+a68);
  if (res[0]!=0) res[0][82]=a36;
  a36=(a02*a45);
  a68=(a63*a44);
  a78=(a36+a68);
  a93=(a93+a84);
  a78=(a78+a93);
  if (res[0]!=0) res[0][83]=a78;
  a78=(a02*a82);
  a93=(a19*a44);
  a78=(a78+a93);
  a84=(a27*a30);
  a78=(a78+a84);
  a84=(a40*a75);
  a83=(a83-a84);
  a78=(a78+a83);
  if (res[0]!=0) res[0][84]=a78;
  if (res[0]!=0) res[0][85]=a86;
  a78=(a69*a44);
  a88=(a78+a88);
  if (res[0]!=0) res[0][86]=a88;
  a83=(a72*a44);
  if (res[0]!=0) res[0][87]=a83;
  if (res[0]!=0) res[0][88]=a90;
  a84=(a61*a81);
  a77=(a18*a75);
  a84=(a84-a77);
  a77=(a17*a29);
  a76=(a76+a77);
  a84=(a84+a76);
  a76=(a16*a34);
  a77=(a24*a01);
  a76=(a76-a77);
  a84=(a84+a76);
  if (res[0]!=0) res[0][89]=a84;
  a84=(a18*a45);
  a76=(a63*a81);
  a76=(a84+a76);
  a77=(a33*a29);
  a76=(a76+a77);
  a77=(a41*a01);
  a97=(a97-a77);
  a76=(a76+a97);
  if (res[0]!=0) res[0][90]=a76;
  a76=(a18*a82);
  a97=(a19*a81);
  a76=(a76+a97);
  a30=(a38*a30);
  a97=(a39*a29);
  a30=(a30+a97);
  a76=(a76+a30);
  a75=(a16*a75);
  a30=(a32*a01);
  a75=(a75+a30);
  a76=(a76-a75);
  if (res[0]!=0) res[0][91]=a76;
  a76=(a48*a29);
  a75=(a52*a01);
  a76=(a76-a75);
  if (res[0]!=0) res[0][92]=a76;
  a75=(a69*a81);
  a30=(a54*a01);
  a75=(a75-a30);
  if (res[0]!=0) res[0][93]=a75;
  a30=(a72*a81);
  a29=(a57*a29);
  a30=(a30+a29);
  if (res[0]!=0) res[0][94]=a30;
  if (res[0]!=0) res[0][95]=a90;
  a01=(a59*a01);
  a01=(-a01);
  if (res[0]!=0) res[0][96]=a01;
  if (res[0]!=0) res[0][97]=a37;
  if (res[0]!=0) res[0][98]=a86;
  if (res[0]!=0) res[0][99]=a76;
  if (res[0]!=0) res[0][100]=a94;
  if (res[0]!=0) res[0][101]=a88;
  if (res[0]!=0) res[0][102]=a75;
  if (res[0]!=0) res[0][103]=a79;
  if (res[0]!=0) res[0][104]=a83;
  if (res[0]!=0) res[0][105]=a30;
  if (res[0]!=0) res[0][106]=a80;
  if (res[0]!=0) res[0][107]=a90;
  if (res[0]!=0) res[0][108]=a00;
  if (res[0]!=0) res[0][109]=a90;
  if (res[0]!=0) res[0][110]=a01;
  a01=(a06*a82);
  a90=(a17*a81);
  a01=(a01+a90);
  a66=(a66*a04);
  a07=(a07*a66);
  a04=(a28*a07);
  a90=(a61*a66);
  a04=(a04+a90);
  a01=(a01-a04);
  a04=(a20*a45);
  a24=(a24*a44);
  a04=(a04+a24);
  a01=(a01+a04);
  if (res[0]!=0) res[0][111]=a01;
  a01=(a28*a34);
  a04=(a63*a66);
  a01=(a01-a04);
  a04=(a33*a81);
  a24=(a06*a07);
  a04=(a04-a24);
  a01=(a01+a04);
  a41=(a41*a44);
  a23=(a23+a41);
  a01=(a01+a23);
  if (res[0]!=0) res[0][112]=a01;
  a01=(a19*a66);
  a46=(a46-a01);
  a01=(a39*a81);
  a35=(a35+a01);
  a46=(a46+a35);
  a32=(a32*a44);
  a46=(a46+a32);
  if (res[0]!=0) res[0][113]=a46;
  a46=(a48*a81);
  a52=(a52*a44);
  a46=(a46+a52);
  if (res[0]!=0) res[0][114]=a46;
  a54=(a54*a44);
  a44=(a69*a66);
  a54=(a54-a44);
  if (res[0]!=0) res[0][115]=a54;
  a81=(a57*a81);
  a44=(a72*a66);
  a81=(a81-a44);
  if (res[0]!=0) res[0][116]=a81;
  if (res[0]!=0) res[0][117]=a95;
  if (res[0]!=0) res[0][118]=a80;
  a61=(a61*a03);
  a44=(a02*a07);
  a61=(a61-a44);
  a44=(a27*a82);
  a17=(a17*a66);
  a44=(a44-a17);
  a61=(a61+a44);
  a44=(a40*a45);
  a44=(a44+a25);
  a61=(a61+a44);
  if (res[0]!=0) res[0][119]=a61;
  a61=(a02*a34);
  a63=(a63*a03);
  a61=(a61+a63);
  a63=(a27*a07);
  a33=(a33*a66);
  a63=(a63+a33);
  a61=(a61-a63);
  a64=(a64+a42);
  a61=(a61+a64);
  if (res[0]!=0) res[0][120]=a61;
  a19=(a19*a03);
  a36=(a36+a19);
  a39=(a39*a66);
  a92=(a92-a39);
  a36=(a36+a92);
  a36=(a36+a26);
  if (res[0]!=0) res[0][121]=a36;
  a48=(a48*a66);
  a53=(a53-a48);
  if (res[0]!=0) res[0][122]=a53;
  a69=(a69*a03);
  a69=(a69+a56);
  if (res[0]!=0) res[0][123]=a69;
  a72=(a72*a03);
  a57=(a57*a66);
  a72=(a72-a57);
  if (res[0]!=0) res[0][124]=a72;
  a59=(a59*a66);
  a59=(-a59);
  if (res[0]!=0) res[0][125]=a59;
  if (res[0]!=0) res[0][126]=a60;
  a66=(a18*a07);
  a58=(a58-a66);
  a82=(a38*a82);
  a82=(a82+a14);
  a58=(a58+a82);
  a45=(a16*a45);
  a58=(a58+a45);
  if (res[0]!=0) res[0][127]=a58;
  a34=(a18*a34);
  a34=(a34+a68);
  a07=(a38*a07);
  a71=(a71-a07);
  a34=(a34+a71);
  a34=(a34+a15);
  if (res[0]!=0) res[0][128]=a34;
  a84=(a84+a93);
  a96=(a96+a85);
  a84=(a84+a96);
  if (res[0]!=0) res[0][129]=a84;
  if (res[0]!=0) res[0][130]=a31;
  if (res[0]!=0) res[0][131]=a78;
  a83=(a83+a89);
  if (res[0]!=0) res[0][132]=a83;
  if (res[0]!=0) res[0][133]=a60;
  if (res[0]!=0) res[0][134]=a46;
  if (res[0]!=0) res[0][135]=a53;
  if (res[0]!=0) res[0][136]=a31;
  if (res[0]!=0) res[0][137]=a54;
  if (res[0]!=0) res[0][138]=a69;
  if (res[0]!=0) res[0][139]=a78;
  if (res[0]!=0) res[0][140]=a81;
  if (res[0]!=0) res[0][141]=a72;
  if (res[0]!=0) res[0][142]=a83;
  if (res[0]!=0) res[0][143]=a95;
  if (res[0]!=0) res[0][144]=a59;
  if (res[0]!=0) res[0][145]=a60;
  if (res[0]!=0) res[0][146]=a80;
  if (res[0]!=0) res[0][147]=a60;
  a50=(a10*a50);
  a50=(a12*a50);
  a20=(a20*a50);
  if (res[0]!=0) res[0][148]=a20;
  a43=(a10*a43);
  a43=(a12*a43);
  a60=(a28*a43);
  if (res[0]!=0) res[0][149]=a60;
  a40=(a40*a50);
  if (res[0]!=0) res[0][150]=a40;
  a80=(a02*a43);
  if (res[0]!=0) res[0][151]=a80;
  a16=(a16*a50);
  if (res[0]!=0) res[0][152]=a16;
  a59=(a18*a43);
  if (res[0]!=0) res[0][153]=a59;
  if (res[0]!=0) res[0][154]=a20;
  if (res[0]!=0) res[0][155]=a40;
  if (res[0]!=0) res[0][156]=a16;
  a16=(2.*a51);
  a40=(a13*a16);
  if (res[0]!=0) res[0][157]=a40;
  a40=-4.4675469440295157e-01;
  a40=(a40*a10);
  a55=(a55*a40);
  a55=(a12*a55);
  if (res[0]!=0) res[0][158]=a55;
  a08=(a10*a08);
  a08=(a12*a08);
  if (res[0]!=0) res[0][159]=a08;
  if (res[0]!=0) res[0][160]=a55;
  a40=-7.8539816339744828e-01;
  a40=(a40*a09);
  a09=(a47*a40);
  a09=(a10*a09);
  a09=(a12*a09);
  if (res[0]!=0) res[0][161]=a09;
  if (res[0]!=0) res[0][162]=a60;
  if (res[0]!=0) res[0][163]=a80;
  if (res[0]!=0) res[0][164]=a59;
  if (res[0]!=0) res[0][165]=a09;
  a16=(a11*a16);
  a16=(a12*a16);
  if (res[0]!=0) res[0][166]=a16;
  if (res[0]!=0) res[0][167]=a08;
  a06=(a06*a43);
  if (res[0]!=0) res[0][168]=a06;
  a28=(a28*a50);
  if (res[0]!=0) res[0][169]=a28;
  a27=(a27*a43);
  if (res[0]!=0) res[0][170]=a27;
  a02=(a02*a50);
  if (res[0]!=0) res[0][171]=a02;
  a38=(a38*a43);
  if (res[0]!=0) res[0][172]=a38;
  a18=(a18*a50);
  if (res[0]!=0) res[0][173]=a18;
  if (res[0]!=0) res[0][174]=a06;
  if (res[0]!=0) res[0][175]=a27;
  if (res[0]!=0) res[0][176]=a38;
  a47=(2.*a47);
  a13=(a13*a47);
  if (res[0]!=0) res[0][177]=a13;
  if (res[0]!=0) res[0][178]=a55;
  a13=(a10*a40);
  a13=(a12*a13);
  if (res[0]!=0) res[0][179]=a13;
  if (res[0]!=0) res[0][180]=a28;
  if (res[0]!=0) res[0][181]=a02;
  if (res[0]!=0) res[0][182]=a18;
  a11=(a11*a47);
  a11=(a12*a11);
  if (res[0]!=0) res[0][183]=a11;
  a40=(a40*a51);
  a10=(a10*a40);
  a12=(a12*a10);
  if (res[0]!=0) res[0][184]=a12;
  if (res[0]!=0) res[0][185]=a55;
  if (res[0]!=0) res[0][186]=a12;
  if (res[0]!=0) res[0][187]=a13;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_jac_q(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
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
    case 0: return casadi_s9;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_jac_q_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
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

/* mass_jac_p:(q[9],p[16])->(dM_dp[64x16,244nz]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79;
  a00=1.;
  a01=arg[0]? arg[0][5] : 0;
  a02=casadi_sq(a01);
  a03=arg[0]? arg[0][6] : 0;
  a04=casadi_sq(a03);
  a05=(a02+a04);
  a05=(2.*a05);
  a05=(a00-a05);
  a06=arg[1]? arg[1][1] : 0;
  a07=casadi_sq(a06);
  a08=arg[1]? arg[1][2] : 0;
  a09=casadi_sq(a08);
  a10=(a07-a09);
  a11=7.8539816339744828e-01;
  a12=arg[1]? arg[1][5] : 0;
  a13=(a11*a12);
  a14=(a10*a13);
  a15=(a05*a14);
  a16=(a05*a15);
  a17=arg[0]? arg[0][4] : 0;
  a18=(a17*a01);
  a19=arg[0]? arg[0][3] : 0;
  a20=(a19*a03);
  a21=(a18-a20);
  a21=(2.*a21);
  a22=(a21*a14);
  a23=(a21*a22);
  a16=(a16+a23);
  a23=(a17*a03);
  a24=(a19*a01);
  a25=(a23+a24);
  a25=(2.*a25);
  a26=(a25*a14);
  a27=(a25*a26);
  a16=(a16+a27);
  if (res[0]!=0) res[0][0]=a16;
  a18=(a18+a20);
  a18=(2.*a18);
  a20=(a18*a14);
  a16=(a05*a20);
  a27=casadi_sq(a17);
  a04=(a27+a04);
  a04=(2.*a04);
  a04=(a00-a04);
  a28=(a04*a14);
  a29=(a21*a28);
  a16=(a16+a29);
  a01=(a01*a03);
  a19=(a19*a17);
  a17=(a01-a19);
  a17=(2.*a17);
  a03=(a17*a14);
  a29=(a25*a03);
  a16=(a16+a29);
  if (res[0]!=0) res[0][1]=a16;
  a23=(a23-a24);
  a23=(2.*a23);
  a24=(a23*a14);
  a16=(a05*a24);
  a01=(a01+a19);
  a01=(2.*a01);
  a19=(a01*a14);
  a29=(a21*a19);
  a16=(a16+a29);
  a27=(a27+a02);
  a27=(2.*a27);
  a27=(a00-a27);
  a02=(a27*a14);
  a29=(a25*a02);
  a16=(a16+a29);
  if (res[0]!=0) res[0][2]=a16;
  a16=-6.1496028714886497e-01;
  a29=arg[0]? arg[0][8] : 0;
  a30=(a16*a29);
  a30=(a12*a30);
  a30=(a10*a30);
  a31=(a21*a30);
  a32=6.1496028714886497e-01;
  a33=arg[0]? arg[0][7] : 0;
  a34=(a32*a33);
  a34=(a12*a34);
  a34=(a10*a34);
  a35=(a25*a34);
  a31=(a31+a35);
  if (res[0]!=0) res[0][3]=a31;
  a35=(a32*a29);
  a35=(a12*a35);
  a35=(a10*a35);
  a36=(a05*a35);
  a37=-3.9269908169872414e-01;
  a38=(a37*a12);
  a39=arg[1]? arg[1][0] : 0;
  a40=(2.*a39);
  a41=(a38*a40);
  a41=(a10*a41);
  a42=(a25*a41);
  a36=(a36+a42);
  if (res[0]!=0) res[0][4]=a36;
  a42=(a16*a33);
  a42=(a12*a42);
  a42=(a10*a42);
  a43=(a05*a42);
  a44=3.9269908169872414e-01;
  a45=(a44*a12);
  a46=(a45*a40);
  a46=(a10*a46);
  a47=(a21*a46);
  a43=(a43+a47);
  if (res[0]!=0) res[0][5]=a43;
  a47=(a32*a12);
  a47=(a10*a47);
  a48=(a21*a47);
  if (res[0]!=0) res[0][6]=a48;
  a49=(a25*a47);
  if (res[0]!=0) res[0][7]=a49;
  a50=(a18*a15);
  a51=(a04*a22);
  a50=(a50+a51);
  a51=(a17*a26);
  a50=(a50+a51);
  if (res[0]!=0) res[0][8]=a50;
  a50=(a18*a20);
  a51=(a04*a28);
  a50=(a50+a51);
  a51=(a17*a03);
  a50=(a50+a51);
  if (res[0]!=0) res[0][9]=a50;
  a50=(a18*a24);
  a51=(a04*a19);
  a50=(a50+a51);
  a51=(a17*a02);
  a50=(a50+a51);
  if (res[0]!=0) res[0][10]=a50;
  a50=(a04*a30);
  a51=(a17*a34);
  a50=(a50+a51);
  if (res[0]!=0) res[0][11]=a50;
  a51=(a18*a35);
  a52=(a17*a41);
  a51=(a51+a52);
  if (res[0]!=0) res[0][12]=a51;
  a52=(a18*a42);
  a53=(a04*a46);
  a52=(a52+a53);
  if (res[0]!=0) res[0][13]=a52;
  a53=(a04*a47);
  if (res[0]!=0) res[0][14]=a53;
  a54=(a17*a47);
  if (res[0]!=0) res[0][15]=a54;
  a15=(a23*a15);
  a22=(a01*a22);
  a15=(a15+a22);
  a26=(a27*a26);
  a15=(a15+a26);
  if (res[0]!=0) res[0][16]=a15;
  a20=(a23*a20);
  a28=(a01*a28);
  a20=(a20+a28);
  a03=(a27*a03);
  a20=(a20+a03);
  if (res[0]!=0) res[0][17]=a20;
  a24=(a23*a24);
  a19=(a01*a19);
  a24=(a24+a19);
  a02=(a27*a02);
  a24=(a24+a02);
  if (res[0]!=0) res[0][18]=a24;
  a30=(a01*a30);
  a34=(a27*a34);
  a30=(a30+a34);
  if (res[0]!=0) res[0][19]=a30;
  a35=(a23*a35);
  a41=(a27*a41);
  a35=(a35+a41);
  if (res[0]!=0) res[0][20]=a35;
  a42=(a23*a42);
  a46=(a01*a46);
  a42=(a42+a46);
  if (res[0]!=0) res[0][21]=a42;
  a46=(a01*a47);
  if (res[0]!=0) res[0][22]=a46;
  a47=(a27*a47);
  if (res[0]!=0) res[0][23]=a47;
  if (res[0]!=0) res[0][24]=a31;
  if (res[0]!=0) res[0][25]=a50;
  if (res[0]!=0) res[0][26]=a30;
  a30=casadi_sq(a07);
  a50=casadi_sq(a09);
  a30=(a30-a50);
  a50=9.8174770424681035e-02;
  a31=(a50*a12);
  a31=(a30*a31);
  a41=casadi_sq(a33);
  a34=casadi_sq(a29);
  a24=(a41+a34);
  a02=(a24*a14);
  a31=(a31+a02);
  if (res[0]!=0) res[0][27]=a31;
  a31=-4.4675469440295157e-01;
  a02=(a31*a33);
  a19=(a02*a12);
  a20=(a19*a40);
  a20=(a10*a20);
  if (res[0]!=0) res[0][28]=a20;
  a03=(a31*a29);
  a28=(a03*a12);
  a15=(a28*a40);
  a15=(a10*a15);
  if (res[0]!=0) res[0][29]=a15;
  a26=-7.8539816339744828e-01;
  a22=(a26*a29);
  a22=(a12*a22);
  a22=(a10*a22);
  if (res[0]!=0) res[0][30]=a22;
  a55=(a11*a33);
  a55=(a12*a55);
  a55=(a10*a55);
  if (res[0]!=0) res[0][31]=a55;
  if (res[0]!=0) res[0][32]=a36;
  if (res[0]!=0) res[0][33]=a51;
  if (res[0]!=0) res[0][34]=a35;
  if (res[0]!=0) res[0][35]=a20;
  a20=2.6179938779914941e-01;
  a35=(a20*a12);
  a51=casadi_sq(a39);
  a36=(a39*a40);
  a36=(a51+a36);
  a36=(a35*a36);
  a36=(a10*a36);
  a56=4.9087385212340517e-02;
  a57=(a56*a12);
  a57=(a30*a57);
  a36=(a36+a57);
  a57=(a34*a13);
  a57=(a10*a57);
  a57=(a36+a57);
  if (res[0]!=0) res[0][36]=a57;
  a57=(a26*a33);
  a57=(a29*a57);
  a57=(a12*a57);
  a57=(a10*a57);
  if (res[0]!=0) res[0][37]=a57;
  a58=(a31*a12);
  a59=(a58*a40);
  a59=(a10*a59);
  if (res[0]!=0) res[0][38]=a59;
  if (res[0]!=0) res[0][39]=a43;
  if (res[0]!=0) res[0][40]=a52;
  if (res[0]!=0) res[0][41]=a42;
  if (res[0]!=0) res[0][42]=a15;
  if (res[0]!=0) res[0][43]=a57;
  a13=(a41*a13);
  a13=(a10*a13);
  a36=(a36+a13);
  if (res[0]!=0) res[0][44]=a36;
  a36=4.4675469440295157e-01;
  a13=(a36*a12);
  a40=(a13*a40);
  a40=(a10*a40);
  if (res[0]!=0) res[0][45]=a40;
  if (res[0]!=0) res[0][46]=a48;
  if (res[0]!=0) res[0][47]=a53;
  if (res[0]!=0) res[0][48]=a46;
  if (res[0]!=0) res[0][49]=a22;
  if (res[0]!=0) res[0][50]=a40;
  if (res[0]!=0) res[0][51]=a14;
  if (res[0]!=0) res[0][52]=a49;
  if (res[0]!=0) res[0][53]=a54;
  if (res[0]!=0) res[0][54]=a47;
  if (res[0]!=0) res[0][55]=a55;
  if (res[0]!=0) res[0][56]=a59;
  if (res[0]!=0) res[0][57]=a14;
  a11=(a11*a39);
  a14=(a11*a12);
  a06=(2.*a06);
  a59=(a14*a06);
  a55=(a05*a59);
  a47=(a05*a55);
  a54=(a21*a59);
  a49=(a21*a54);
  a47=(a47+a49);
  a49=(a25*a59);
  a40=(a25*a49);
  a47=(a47+a40);
  if (res[0]!=0) res[0][58]=a47;
  a47=(a18*a59);
  a40=(a05*a47);
  a22=(a04*a59);
  a46=(a21*a22);
  a40=(a40+a46);
  a46=(a17*a59);
  a53=(a25*a46);
  a40=(a40+a53);
  if (res[0]!=0) res[0][59]=a40;
  a40=(a23*a59);
  a53=(a05*a40);
  a48=(a01*a59);
  a57=(a21*a48);
  a53=(a53+a57);
  a57=(a27*a59);
  a15=(a25*a57);
  a53=(a53+a15);
  if (res[0]!=0) res[0][60]=a53;
  a16=(a16*a39);
  a53=(a16*a29);
  a15=(a53*a12);
  a42=(a15*a06);
  a52=(a21*a42);
  a32=(a32*a39);
  a43=(a32*a33);
  a60=(a43*a12);
  a61=(a60*a06);
  a62=(a25*a61);
  a52=(a52+a62);
  if (res[0]!=0) res[0][61]=a52;
  a62=(a32*a29);
  a63=(a62*a12);
  a64=(a63*a06);
  a65=(a05*a64);
  a38=(a38*a51);
  a66=(a38*a06);
  a67=(a25*a66);
  a65=(a65+a67);
  if (res[0]!=0) res[0][62]=a65;
  a16=(a16*a33);
  a67=(a16*a12);
  a68=(a67*a06);
  a69=(a05*a68);
  a45=(a45*a51);
  a70=(a45*a06);
  a71=(a21*a70);
  a69=(a69+a71);
  if (res[0]!=0) res[0][63]=a69;
  a71=(a32*a12);
  a72=(a71*a06);
  a73=(a21*a72);
  if (res[0]!=0) res[0][64]=a73;
  a74=(a25*a72);
  if (res[0]!=0) res[0][65]=a74;
  a75=(a18*a55);
  a76=(a04*a54);
  a75=(a75+a76);
  a76=(a17*a49);
  a75=(a75+a76);
  if (res[0]!=0) res[0][66]=a75;
  a75=(a18*a47);
  a76=(a04*a22);
  a75=(a75+a76);
  a76=(a17*a46);
  a75=(a75+a76);
  if (res[0]!=0) res[0][67]=a75;
  a75=(a18*a40);
  a76=(a04*a48);
  a75=(a75+a76);
  a76=(a17*a57);
  a75=(a75+a76);
  if (res[0]!=0) res[0][68]=a75;
  a75=(a04*a42);
  a76=(a17*a61);
  a75=(a75+a76);
  if (res[0]!=0) res[0][69]=a75;
  a76=(a18*a64);
  a77=(a17*a66);
  a76=(a76+a77);
  if (res[0]!=0) res[0][70]=a76;
  a77=(a18*a68);
  a78=(a04*a70);
  a77=(a77+a78);
  if (res[0]!=0) res[0][71]=a77;
  a78=(a04*a72);
  if (res[0]!=0) res[0][72]=a78;
  a79=(a17*a72);
  if (res[0]!=0) res[0][73]=a79;
  a55=(a23*a55);
  a54=(a01*a54);
  a55=(a55+a54);
  a49=(a27*a49);
  a55=(a55+a49);
  if (res[0]!=0) res[0][74]=a55;
  a47=(a23*a47);
  a22=(a01*a22);
  a47=(a47+a22);
  a46=(a27*a46);
  a47=(a47+a46);
  if (res[0]!=0) res[0][75]=a47;
  a40=(a23*a40);
  a48=(a01*a48);
  a40=(a40+a48);
  a57=(a27*a57);
  a40=(a40+a57);
  if (res[0]!=0) res[0][76]=a40;
  a42=(a01*a42);
  a61=(a27*a61);
  a42=(a42+a61);
  if (res[0]!=0) res[0][77]=a42;
  a64=(a23*a64);
  a66=(a27*a66);
  a64=(a64+a66);
  if (res[0]!=0) res[0][78]=a64;
  a68=(a23*a68);
  a70=(a01*a70);
  a68=(a68+a70);
  if (res[0]!=0) res[0][79]=a68;
  a70=(a01*a72);
  if (res[0]!=0) res[0][80]=a70;
  a72=(a27*a72);
  if (res[0]!=0) res[0][81]=a72;
  if (res[0]!=0) res[0][82]=a52;
  if (res[0]!=0) res[0][83]=a75;
  if (res[0]!=0) res[0][84]=a42;
  a50=(a50*a39);
  a42=(a50*a12);
  a07=(2.*a07);
  a07=(a07*a06);
  a75=(a42*a07);
  a52=(a24*a59);
  a75=(a75+a52);
  if (res[0]!=0) res[0][85]=a75;
  a19=(a19*a51);
  a75=(a19*a06);
  if (res[0]!=0) res[0][86]=a75;
  a28=(a28*a51);
  a52=(a28*a06);
  if (res[0]!=0) res[0][87]=a52;
  a26=(a26*a39);
  a66=(a26*a29);
  a61=(a66*a12);
  a40=(a61*a06);
  if (res[0]!=0) res[0][88]=a40;
  a57=(a11*a33);
  a48=(a57*a12);
  a47=(a48*a06);
  if (res[0]!=0) res[0][89]=a47;
  if (res[0]!=0) res[0][90]=a65;
  if (res[0]!=0) res[0][91]=a76;
  if (res[0]!=0) res[0][92]=a64;
  if (res[0]!=0) res[0][93]=a75;
  a75=(a39*a51);
  a35=(a35*a75);
  a64=(a35*a06);
  a56=(a56*a39);
  a39=(a56*a12);
  a07=(a39*a07);
  a64=(a64+a07);
  a07=(a14*a34);
  a76=(a07*a06);
  a76=(a64+a76);
  if (res[0]!=0) res[0][94]=a76;
  a26=(a26*a33);
  a26=(a26*a29);
  a12=(a26*a12);
  a29=(a12*a06);
  if (res[0]!=0) res[0][95]=a29;
  a58=(a58*a51);
  a33=(a58*a06);
  if (res[0]!=0) res[0][96]=a33;
  if (res[0]!=0) res[0][97]=a69;
  if (res[0]!=0) res[0][98]=a77;
  if (res[0]!=0) res[0][99]=a68;
  if (res[0]!=0) res[0][100]=a52;
  if (res[0]!=0) res[0][101]=a29;
  a29=(a14*a41);
  a52=(a29*a06);
  a64=(a64+a52);
  if (res[0]!=0) res[0][102]=a64;
  a13=(a13*a51);
  a06=(a13*a06);
  if (res[0]!=0) res[0][103]=a06;
  if (res[0]!=0) res[0][104]=a73;
  if (res[0]!=0) res[0][105]=a78;
  if (res[0]!=0) res[0][106]=a70;
  if (res[0]!=0) res[0][107]=a40;
  if (res[0]!=0) res[0][108]=a06;
  if (res[0]!=0) res[0][109]=a59;
  if (res[0]!=0) res[0][110]=a74;
  if (res[0]!=0) res[0][111]=a79;
  if (res[0]!=0) res[0][112]=a72;
  if (res[0]!=0) res[0][113]=a47;
  if (res[0]!=0) res[0][114]=a33;
  if (res[0]!=0) res[0][115]=a59;
  a08=(2.*a08);
  a14=(a14*a08);
  a59=(a05*a14);
  a33=(a05*a59);
  a47=(a21*a14);
  a72=(a21*a47);
  a33=(a33+a72);
  a72=(a25*a14);
  a79=(a25*a72);
  a33=(a33+a79);
  a33=(-a33);
  if (res[0]!=0) res[0][116]=a33;
  a33=(a18*a14);
  a79=(a05*a33);
  a74=(a04*a14);
  a06=(a21*a74);
  a79=(a79+a06);
  a06=(a17*a14);
  a40=(a25*a06);
  a79=(a79+a40);
  a79=(-a79);
  if (res[0]!=0) res[0][117]=a79;
  a79=(a23*a14);
  a40=(a05*a79);
  a70=(a01*a14);
  a78=(a21*a70);
  a40=(a40+a78);
  a78=(a27*a14);
  a73=(a25*a78);
  a40=(a40+a73);
  a40=(-a40);
  if (res[0]!=0) res[0][118]=a40;
  a15=(a15*a08);
  a40=(a21*a15);
  a60=(a60*a08);
  a73=(a25*a60);
  a40=(a40+a73);
  a40=(-a40);
  if (res[0]!=0) res[0][119]=a40;
  a63=(a63*a08);
  a73=(a05*a63);
  a38=(a38*a08);
  a64=(a25*a38);
  a73=(a73+a64);
  a73=(-a73);
  if (res[0]!=0) res[0][120]=a73;
  a67=(a67*a08);
  a64=(a05*a67);
  a45=(a45*a08);
  a52=(a21*a45);
  a64=(a64+a52);
  a64=(-a64);
  if (res[0]!=0) res[0][121]=a64;
  a71=(a71*a08);
  a52=(a21*a71);
  a52=(-a52);
  if (res[0]!=0) res[0][122]=a52;
  a68=(a25*a71);
  a68=(-a68);
  if (res[0]!=0) res[0][123]=a68;
  a77=(a18*a59);
  a69=(a04*a47);
  a77=(a77+a69);
  a69=(a17*a72);
  a77=(a77+a69);
  a77=(-a77);
  if (res[0]!=0) res[0][124]=a77;
  a77=(a18*a33);
  a69=(a04*a74);
  a77=(a77+a69);
  a69=(a17*a06);
  a77=(a77+a69);
  a77=(-a77);
  if (res[0]!=0) res[0][125]=a77;
  a77=(a18*a79);
  a69=(a04*a70);
  a77=(a77+a69);
  a69=(a17*a78);
  a77=(a77+a69);
  a77=(-a77);
  if (res[0]!=0) res[0][126]=a77;
  a77=(a04*a15);
  a69=(a17*a60);
  a77=(a77+a69);
  a77=(-a77);
  if (res[0]!=0) res[0][127]=a77;
  a69=(a18*a63);
  a76=(a17*a38);
  a69=(a69+a76);
  a69=(-a69);
  if (res[0]!=0) res[0][128]=a69;
  a76=(a18*a67);
  a65=(a04*a45);
  a76=(a76+a65);
  a76=(-a76);
  if (res[0]!=0) res[0][129]=a76;
  a65=(a04*a71);
  a65=(-a65);
  if (res[0]!=0) res[0][130]=a65;
  a46=(a17*a71);
  a46=(-a46);
  if (res[0]!=0) res[0][131]=a46;
  a59=(a23*a59);
  a47=(a01*a47);
  a59=(a59+a47);
  a72=(a27*a72);
  a59=(a59+a72);
  a59=(-a59);
  if (res[0]!=0) res[0][132]=a59;
  a33=(a23*a33);
  a74=(a01*a74);
  a33=(a33+a74);
  a06=(a27*a06);
  a33=(a33+a06);
  a33=(-a33);
  if (res[0]!=0) res[0][133]=a33;
  a79=(a23*a79);
  a70=(a01*a70);
  a79=(a79+a70);
  a78=(a27*a78);
  a79=(a79+a78);
  a79=(-a79);
  if (res[0]!=0) res[0][134]=a79;
  a15=(a01*a15);
  a60=(a27*a60);
  a15=(a15+a60);
  a15=(-a15);
  if (res[0]!=0) res[0][135]=a15;
  a63=(a23*a63);
  a38=(a27*a38);
  a63=(a63+a38);
  a63=(-a63);
  if (res[0]!=0) res[0][136]=a63;
  a67=(a23*a67);
  a45=(a01*a45);
  a67=(a67+a45);
  a67=(-a67);
  if (res[0]!=0) res[0][137]=a67;
  a45=(a01*a71);
  a45=(-a45);
  if (res[0]!=0) res[0][138]=a45;
  a71=(a27*a71);
  a71=(-a71);
  if (res[0]!=0) res[0][139]=a71;
  if (res[0]!=0) res[0][140]=a40;
  if (res[0]!=0) res[0][141]=a77;
  if (res[0]!=0) res[0][142]=a15;
  a09=(2.*a09);
  a09=(a09*a08);
  a42=(a42*a09);
  a15=(a24*a14);
  a42=(a42+a15);
  a42=(-a42);
  if (res[0]!=0) res[0][143]=a42;
  a19=(a19*a08);
  a19=(-a19);
  if (res[0]!=0) res[0][144]=a19;
  a28=(a28*a08);
  a28=(-a28);
  if (res[0]!=0) res[0][145]=a28;
  a61=(a61*a08);
  a61=(-a61);
  if (res[0]!=0) res[0][146]=a61;
  a48=(a48*a08);
  a48=(-a48);
  if (res[0]!=0) res[0][147]=a48;
  if (res[0]!=0) res[0][148]=a73;
  if (res[0]!=0) res[0][149]=a69;
  if (res[0]!=0) res[0][150]=a63;
  if (res[0]!=0) res[0][151]=a19;
  a35=(a35*a08);
  a39=(a39*a09);
  a35=(a35+a39);
  a07=(a07*a08);
  a07=(a35+a07);
  a07=(-a07);
  if (res[0]!=0) res[0][152]=a07;
  a12=(a12*a08);
  a12=(-a12);
  if (res[0]!=0) res[0][153]=a12;
  a58=(a58*a08);
  a58=(-a58);
  if (res[0]!=0) res[0][154]=a58;
  if (res[0]!=0) res[0][155]=a64;
  if (res[0]!=0) res[0][156]=a76;
  if (res[0]!=0) res[0][157]=a67;
  if (res[0]!=0) res[0][158]=a28;
  if (res[0]!=0) res[0][159]=a12;
  a29=(a29*a08);
  a35=(a35+a29);
  a35=(-a35);
  if (res[0]!=0) res[0][160]=a35;
  a13=(a13*a08);
  a13=(-a13);
  if (res[0]!=0) res[0][161]=a13;
  if (res[0]!=0) res[0][162]=a52;
  if (res[0]!=0) res[0][163]=a65;
  if (res[0]!=0) res[0][164]=a45;
  if (res[0]!=0) res[0][165]=a61;
  if (res[0]!=0) res[0][166]=a13;
  a14=(-a14);
  if (res[0]!=0) res[0][167]=a14;
  if (res[0]!=0) res[0][168]=a68;
  if (res[0]!=0) res[0][169]=a46;
  if (res[0]!=0) res[0][170]=a71;
  if (res[0]!=0) res[0][171]=a48;
  if (res[0]!=0) res[0][172]=a58;
  if (res[0]!=0) res[0][173]=a14;
  a14=(a10*a11);
  a58=(a05*a14);
  a48=(a05*a58);
  a71=(a21*a14);
  a46=(a21*a71);
  a48=(a48+a46);
  a46=(a25*a14);
  a68=(a25*a46);
  a48=(a48+a68);
  if (res[0]!=0) res[0][174]=a48;
  a48=(a18*a14);
  a68=(a05*a48);
  a13=(a04*a14);
  a61=(a21*a13);
  a68=(a68+a61);
  a61=(a17*a14);
  a45=(a25*a61);
  a68=(a68+a45);
  if (res[0]!=0) res[0][175]=a68;
  a68=(a23*a14);
  a45=(a05*a68);
  a65=(a01*a14);
  a52=(a21*a65);
  a45=(a45+a52);
  a52=(a27*a14);
  a08=(a25*a52);
  a45=(a45+a08);
  if (res[0]!=0) res[0][176]=a45;
  a53=(a10*a53);
  a45=(a21*a53);
  a43=(a10*a43);
  a08=(a25*a43);
  a45=(a45+a08);
  if (res[0]!=0) res[0][177]=a45;
  a62=(a10*a62);
  a08=(a05*a62);
  a37=(a37*a51);
  a37=(a10*a37);
  a35=(a25*a37);
  a08=(a08+a35);
  if (res[0]!=0) res[0][178]=a08;
  a16=(a10*a16);
  a35=(a05*a16);
  a44=(a44*a51);
  a44=(a10*a44);
  a29=(a21*a44);
  a35=(a35+a29);
  if (res[0]!=0) res[0][179]=a35;
  a32=(a10*a32);
  a29=(a21*a32);
  if (res[0]!=0) res[0][180]=a29;
  a12=(a25*a32);
  if (res[0]!=0) res[0][181]=a12;
  a28=(a18*a58);
  a67=(a04*a71);
  a28=(a28+a67);
  a67=(a17*a46);
  a28=(a28+a67);
  if (res[0]!=0) res[0][182]=a28;
  a28=(a18*a48);
  a67=(a04*a13);
  a28=(a28+a67);
  a67=(a17*a61);
  a28=(a28+a67);
  if (res[0]!=0) res[0][183]=a28;
  a28=(a18*a68);
  a67=(a04*a65);
  a28=(a28+a67);
  a67=(a17*a52);
  a28=(a28+a67);
  if (res[0]!=0) res[0][184]=a28;
  a28=(a04*a53);
  a67=(a17*a43);
  a28=(a28+a67);
  if (res[0]!=0) res[0][185]=a28;
  a67=(a18*a62);
  a76=(a17*a37);
  a67=(a67+a76);
  if (res[0]!=0) res[0][186]=a67;
  a76=(a18*a16);
  a64=(a04*a44);
  a76=(a76+a64);
  if (res[0]!=0) res[0][187]=a76;
  a64=(a04*a32);
  if (res[0]!=0) res[0][188]=a64;
  a07=(a17*a32);
  if (res[0]!=0) res[0][189]=a07;
  a58=(a23*a58);
  a71=(a01*a71);
  a58=(a58+a71);
  a46=(a27*a46);
  a58=(a58+a46);
  if (res[0]!=0) res[0][190]=a58;
  a48=(a23*a48);
  a13=(a01*a13);
  a48=(a48+a13);
  a61=(a27*a61);
  a48=(a48+a61);
  if (res[0]!=0) res[0][191]=a48;
  a68=(a23*a68);
  a65=(a01*a65);
  a68=(a68+a65);
  a52=(a27*a52);
  a68=(a68+a52);
  if (res[0]!=0) res[0][192]=a68;
  a53=(a01*a53);
  a43=(a27*a43);
  a53=(a53+a43);
  if (res[0]!=0) res[0][193]=a53;
  a62=(a23*a62);
  a37=(a27*a37);
  a62=(a62+a37);
  if (res[0]!=0) res[0][194]=a62;
  a16=(a23*a16);
  a44=(a01*a44);
  a16=(a16+a44);
  if (res[0]!=0) res[0][195]=a16;
  a44=(a01*a32);
  if (res[0]!=0) res[0][196]=a44;
  a32=(a27*a32);
  if (res[0]!=0) res[0][197]=a32;
  if (res[0]!=0) res[0][198]=a45;
  if (res[0]!=0) res[0][199]=a28;
  if (res[0]!=0) res[0][200]=a53;
  a50=(a30*a50);
  a24=(a24*a14);
  a50=(a50+a24);
  if (res[0]!=0) res[0][201]=a50;
  a02=(a51*a02);
  a02=(a10*a02);
  if (res[0]!=0) res[0][202]=a02;
  a03=(a51*a03);
  a03=(a10*a03);
  if (res[0]!=0) res[0][203]=a03;
  a66=(a10*a66);
  if (res[0]!=0) res[0][204]=a66;
  a57=(a10*a57);
  if (res[0]!=0) res[0][205]=a57;
  if (res[0]!=0) res[0][206]=a08;
  if (res[0]!=0) res[0][207]=a67;
  if (res[0]!=0) res[0][208]=a62;
  if (res[0]!=0) res[0][209]=a02;
  a20=(a20*a75);
  a20=(a10*a20);
  a30=(a30*a56);
  a20=(a20+a30);
  a34=(a34*a11);
  a34=(a10*a34);
  a34=(a20+a34);
  if (res[0]!=0) res[0][210]=a34;
  a26=(a10*a26);
  if (res[0]!=0) res[0][211]=a26;
  a31=(a31*a51);
  a31=(a10*a31);
  if (res[0]!=0) res[0][212]=a31;
  if (res[0]!=0) res[0][213]=a35;
  if (res[0]!=0) res[0][214]=a76;
  if (res[0]!=0) res[0][215]=a16;
  if (res[0]!=0) res[0][216]=a03;
  if (res[0]!=0) res[0][217]=a26;
  a41=(a41*a11);
  a41=(a10*a41);
  a20=(a20+a41);
  if (res[0]!=0) res[0][218]=a20;
  a36=(a36*a51);
  a10=(a10*a36);
  if (res[0]!=0) res[0][219]=a10;
  if (res[0]!=0) res[0][220]=a29;
  if (res[0]!=0) res[0][221]=a64;
  if (res[0]!=0) res[0][222]=a44;
  if (res[0]!=0) res[0][223]=a66;
  if (res[0]!=0) res[0][224]=a10;
  if (res[0]!=0) res[0][225]=a14;
  if (res[0]!=0) res[0][226]=a12;
  if (res[0]!=0) res[0][227]=a07;
  if (res[0]!=0) res[0][228]=a32;
  if (res[0]!=0) res[0][229]=a57;
  if (res[0]!=0) res[0][230]=a31;
  if (res[0]!=0) res[0][231]=a14;
  a14=casadi_sq(a05);
  a31=casadi_sq(a21);
  a14=(a14+a31);
  a31=casadi_sq(a25);
  a14=(a14+a31);
  if (res[0]!=0) res[0][232]=a14;
  a14=(a05*a18);
  a31=(a21*a04);
  a14=(a14+a31);
  a31=(a25*a17);
  a14=(a14+a31);
  if (res[0]!=0) res[0][233]=a14;
  a14=(a05*a23);
  a31=(a21*a01);
  a14=(a14+a31);
  a31=(a25*a27);
  a14=(a14+a31);
  if (res[0]!=0) res[0][234]=a14;
  a14=(a18*a05);
  a31=(a04*a21);
  a14=(a14+a31);
  a31=(a17*a25);
  a14=(a14+a31);
  if (res[0]!=0) res[0][235]=a14;
  a14=casadi_sq(a18);
  a31=casadi_sq(a04);
  a14=(a14+a31);
  a31=casadi_sq(a17);
  a14=(a14+a31);
  if (res[0]!=0) res[0][236]=a14;
  a14=(a18*a23);
  a31=(a04*a01);
  a14=(a14+a31);
  a31=(a17*a27);
  a14=(a14+a31);
  if (res[0]!=0) res[0][237]=a14;
  a05=(a23*a05);
  a21=(a01*a21);
  a05=(a05+a21);
  a25=(a27*a25);
  a05=(a05+a25);
  if (res[0]!=0) res[0][238]=a05;
  a18=(a23*a18);
  a04=(a01*a04);
  a18=(a18+a04);
  a17=(a27*a17);
  a18=(a18+a17);
  if (res[0]!=0) res[0][239]=a18;
  a23=casadi_sq(a23);
  a01=casadi_sq(a01);
  a23=(a23+a01);
  a27=casadi_sq(a27);
  a23=(a23+a27);
  if (res[0]!=0) res[0][240]=a23;
  if (res[0]!=0) res[0][241]=a00;
  if (res[0]!=0) res[0][242]=a00;
  if (res[0]!=0) res[0][243]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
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
    case 0: return casadi_s9;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_jac_p_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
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

/* force:(t,q[9],v[8],p[16],u[3])->(f[8]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65;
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
  a23=6.1496028714886497e-01;
  a23=(a23*a28);
  a23=(a23*a29);
  a23=(a23*a33);
  a34=-2.;
  a35=arg[2]? arg[2][6] : 0;
  a36=(a34*a35);
  a37=arg[2]? arg[2][5] : 0;
  a38=(a36*a37);
  a39=arg[2]? arg[2][7] : 0;
  a40=(2.*a39);
  a41=arg[2]? arg[2][4] : 0;
  a40=(a40*a41);
  a38=(a38+a40);
  a40=arg[1]? arg[1][7] : 0;
  a42=arg[2]? arg[2][3] : 0;
  a43=(a40*a42);
  a44=(a43*a41);
  a38=(a38+a44);
  a44=arg[1]? arg[1][8] : 0;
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
  a26=(a26-a38);
  a05=(a05*a26);
  a09=(a09-a11);
  a11=(2.*a09);
  a38=(a11*a06);
  a51=casadi_sq(a08);
  a04=(a51+a04);
  a04=(2.*a04);
  a04=(a00-a04);
  a52=(a04*a13);
  a38=(a38+a52);
  a01=(a01*a03);
  a10=(a10*a08);
  a08=(a01+a10);
  a03=(2.*a08);
  a52=(a03*a17);
  a38=(a38+a52);
  a52=(a11*a19);
  a53=(a04*a21);
  a54=(a52+a53);
  a55=(a03*a24);
  a54=(a54+a55);
  a56=(a18*a54);
  a56=(a38+a56);
  a57=(a30*a54);
  a56=(a56+a57);
  a57=(a34*a39);
  a57=(a57*a42);
  a58=casadi_sq(a42);
  a59=(a40*a58);
  a60=(a40*a50);
  a60=(a59+a60);
  a60=(a57-a60);
  a61=(a44*a41);
  a61=(a61*a37);
  a60=(a60+a61);
  a62=(a23*a60);
  a46=(a46*a42);
  a63=(a46*a41);
  a63=(a63*a47);
  a63=(a63*a33);
  a62=(a62+a63);
  a56=(a56-a62);
  a11=(a11*a56);
  a05=(a05+a11);
  a14=(a14+a15);
  a15=(2.*a14);
  a11=(a15*a06);
  a01=(a01-a10);
  a10=(2.*a01);
  a62=(a10*a13);
  a11=(a11+a62);
  a51=(a51+a02);
  a51=(2.*a51);
  a51=(a00-a51);
  a02=(a51*a17);
  a11=(a11+a02);
  a02=arg[3]? arg[3][8] : 0;
  a62=0.;
  a63=arg[0]? arg[0][0] : 0;
  a64=arg[3]? arg[3][9] : 0;
  a63=(a63-a64);
  a64=(a62<a63);
  a00=(a64?a00:0);
  a64=(!a64);
  a63=(a63<a62);
  a63=(!a63);
  a62=5.0000000000000000e-01;
  a63=(a63?a62:0);
  a64=(a64?a63:0);
  a00=(a00+a64);
  a64=(a02*a00);
  a64=(a11+a64);
  a19=(a15*a19);
  a21=(a10*a21);
  a63=(a19+a21);
  a24=(a51*a24);
  a63=(a63+a24);
  a18=(a18*a63);
  a64=(a64+a18);
  a18=(a30*a63);
  a64=(a64+a18);
  a18=(2.*a35);
  a18=(a18*a42);
  a58=(a44*a58);
  a62=(a44*a49);
  a62=(a58+a62);
  a18=(a18-a62);
  a62=(a40*a41);
  a62=(a62*a37);
  a18=(a18+a62);
  a65=(a23*a18);
  a46=(a46*a37);
  a46=(a46*a47);
  a46=(a46*a33);
  a65=(a65+a46);
  a64=(a64-a65);
  a15=(a15*a64);
  a05=(a05+a15);
  if (res[0]!=0) res[0][0]=a05;
  a12=(a12*a26);
  a05=(a04*a56);
  a12=(a12+a05);
  a10=(a10*a64);
  a12=(a12+a10);
  if (res[0]!=0) res[0][1]=a12;
  a16=(a16*a26);
  a03=(a03*a56);
  a16=(a16+a03);
  a64=(a51*a64);
  a16=(a16+a64);
  if (res[0]!=0) res[0][2]=a16;
  a16=(2.*a40);
  a64=(a16*a11);
  a03=(a34*a44);
  a56=(a03*a38);
  a64=(a64+a56);
  a56=(2.*a02);
  a26=(a56*a40);
  a26=(a26*a00);
  a64=(a64+a26);
  a19=(a19*a40);
  a21=(a21*a40);
  a19=(a19+a21);
  a24=(a24*a40);
  a19=(a19+a24);
  a52=(a52*a44);
  a19=(a19-a52);
  a53=(a53*a44);
  a19=(a19-a53);
  a55=(a55*a44);
  a19=(a19-a55);
  a19=(a23*a19);
  a64=(a64+a19);
  a19=(a40*a44);
  a55=(a19*a50);
  a53=(a41*a37);
  a52=casadi_sq(a40);
  a24=(a53*a52);
  a55=(a55+a24);
  a24=(a19*a49);
  a55=(a55-a24);
  a24=casadi_sq(a44);
  a53=(a53*a24);
  a55=(a55-a53);
  a16=(a16*a35);
  a53=(a16*a42);
  a55=(a55+a53);
  a53=(2.*a44);
  a21=(a53*a39);
  a26=(a21*a42);
  a55=(a55+a26);
  a55=(a30*a55);
  a26=4.4675469440295157e-01;
  a26=(a26*a29);
  a12=(a26*a47);
  a12=(a12*a33);
  a43=(a43*a37);
  a45=(a45*a41);
  a43=(a43-a45);
  a43=(a12*a43);
  a55=(a55+a43);
  a64=(a64-a55);
  if (res[0]!=0) res[0][3]=a64;
  a53=(a53*a07);
  a11=(a28*a11);
  a53=(a53-a11);
  a02=(a02*a28);
  a02=(a02*a00);
  a53=(a53-a02);
  a02=(a48*a63);
  a53=(a53-a02);
  a02=(a20*a44);
  a11=(a22*a44);
  a02=(a02+a11);
  a11=(a25*a44);
  a02=(a02+a11);
  a02=(a23*a02);
  a53=(a53+a02);
  a02=(a42*a37);
  a11=arg[3]? arg[3][14] : 0;
  a64=9.8174770424681035e-02;
  a64=(a64*a28);
  a64=(a64*a29);
  a31=casadi_sq(a31);
  a32=casadi_sq(a32);
  a31=(a31-a32);
  a64=(a64*a31);
  a11=(a11+a64);
  a64=(a02*a11);
  a32=arg[3]? arg[3][15] : 0;
  a55=4.9087385212340517e-02;
  a55=(a55*a28);
  a55=(a55*a29);
  a55=(a55*a31);
  a32=(a32+a55);
  a55=(a02*a32);
  a64=(a64-a55);
  a02=(a02*a24);
  a03=(a03*a35);
  a03=(a03*a37);
  a02=(a02+a03);
  a21=(a21*a41);
  a02=(a02+a21);
  a19=(a19*a42);
  a21=(a19*a41);
  a02=(a02+a21);
  a02=(a30*a02);
  a64=(a64+a02);
  a50=(a44*a50);
  a58=(a58-a50);
  a36=(a36*a42);
  a58=(a58+a36);
  a58=(a58-a62);
  a58=(a12*a58);
  a64=(a64+a58);
  a58=-2.6179938779914941e-01;
  a58=(a58*a29);
  a58=(a58*a42);
  a58=(a58*a37);
  a62=(a28*a47);
  a58=(a58*a62);
  a58=(a58*a33);
  a64=(a64+a58);
  a53=(a53-a64);
  if (res[0]!=0) res[0][4]=a53;
  a28=(a28*a38);
  a34=(a34*a40);
  a07=(a34*a07);
  a28=(a28+a07);
  a48=(a48*a54);
  a28=(a28+a48);
  a20=(a20*a40);
  a22=(a22*a40);
  a20=(a20+a22);
  a25=(a25*a40);
  a20=(a20+a25);
  a20=(a23*a20);
  a28=(a28-a20);
  a20=(a42*a41);
  a32=(a20*a32);
  a11=(a20*a11);
  a32=(a32-a11);
  a34=(a34*a39);
  a34=(a34*a41);
  a20=(a20*a52);
  a34=(a34-a20);
  a16=(a16*a37);
  a34=(a34+a16);
  a19=(a19*a37);
  a34=(a34-a19);
  a34=(a30*a34);
  a32=(a32+a34);
  a49=(a40*a49);
  a49=(a49-a59);
  a49=(a49+a57);
  a49=(a49+a61);
  a12=(a12*a49);
  a32=(a32+a12);
  a12=2.6179938779914941e-01;
  a12=(a12*a29);
  a12=(a12*a42);
  a12=(a12*a41);
  a12=(a12*a62);
  a12=(a12*a33);
  a32=(a32+a12);
  a28=(a28-a32);
  if (res[0]!=0) res[0][5]=a28;
  a28=4.;
  a09=(a28*a09);
  a09=(a09*a06);
  a04=(2.*a04);
  a04=(a04*a13);
  a09=(a09+a04);
  a08=(a28*a08);
  a08=(a08*a17);
  a09=(a09+a08);
  a54=(a23*a54);
  a09=(a09+a54);
  a60=(a30*a60);
  a26=(a26*a42);
  a41=(a26*a41);
  a41=(a41*a47);
  a41=(a41*a33);
  a60=(a60+a41);
  a09=(a09-a60);
  a60=arg[3]? arg[3][6] : 0;
  a27=(a27*a60);
  a27=(a27*a29);
  a27=(a27*a33);
  a29=6.0683609279595496e-01;
  a60=arg[3]? arg[3][3] : 0;
  a29=(a29*a60);
  a60=arg[3]? arg[3][7] : 0;
  a60=(a29*a60);
  a60=(a60/a62);
  a60=(a60*a31);
  a27=(a27+a60);
  a35=(a27*a35);
  a29=(a29/a62);
  a29=(a29*a31);
  a40=(a29*a40);
  a35=(a35+a40);
  a09=(a09-a35);
  if (res[0]!=0) res[0][6]=a09;
  a14=(a28*a14);
  a14=(a14*a06);
  a28=(a28*a01);
  a28=(a28*a13);
  a14=(a14+a28);
  a51=(2.*a51);
  a51=(a51*a17);
  a14=(a14+a51);
  a56=(a56*a00);
  a14=(a14+a56);
  a23=(a23*a63);
  a14=(a14+a23);
  a30=(a30*a18);
  a26=(a26*a37);
  a26=(a26*a47);
  a26=(a26*a33);
  a30=(a30+a26);
  a14=(a14-a30);
  a27=(a27*a39);
  a29=(a29*a44);
  a27=(a27+a29);
  a14=(a14-a27);
  if (res[0]!=0) res[0][7]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f14(arg, res, iw, w, mem);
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
    case 1: return casadi_s9;
    case 2: return casadi_s12;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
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

/* force_jac_q:(t,q[9],v[8],p[16],u[3])->(df_dq[8x9]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  casadi_real a96;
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
  a01=1.;
  a02=arg[1]? arg[1][5] : 0;
  a03=casadi_sq(a02);
  a04=arg[1]? arg[1][6] : 0;
  a05=casadi_sq(a04);
  a06=(a03+a05);
  a06=(2.*a06);
  a06=(a01-a06);
  a07=arg[4]? arg[4][1] : 0;
  a08=(2.*a04);
  a09=(a07*a08);
  a10=arg[4]? arg[4][2] : 0;
  a11=(-a02);
  a11=(2.*a11);
  a12=(a10*a11);
  a12=(a09+a12);
  a13=arg[3]? arg[3][13] : 0;
  a14=arg[3]? arg[3][11] : 0;
  a15=(a14*a08);
  a16=arg[3]? arg[3][12] : 0;
  a17=(a16*a11);
  a18=(a15+a17);
  a19=(a13*a18);
  a19=(a12+a19);
  a20=7.8539816339744828e-01;
  a21=arg[3]? arg[3][0] : 0;
  a20=(a20*a21);
  a22=arg[3]? arg[3][5] : 0;
  a20=(a20*a22);
  a23=arg[3]? arg[3][1] : 0;
  a23=casadi_sq(a23);
  a24=arg[3]? arg[3][2] : 0;
  a24=casadi_sq(a24);
  a25=(a23-a24);
  a20=(a20*a25);
  a18=(a20*a18);
  a19=(a19+a18);
  a18=(a06*a19);
  a26=arg[1]? arg[1][4] : 0;
  a27=(a26*a02);
  a28=arg[1]? arg[1][3] : 0;
  a29=(a28*a04);
  a30=(a27-a29);
  a30=(2.*a30);
  a31=arg[4]? arg[4][0] : 0;
  a32=(a30*a31);
  a33=casadi_sq(a26);
  a05=(a33+a05);
  a05=(2.*a05);
  a05=(a01-a05);
  a34=(a05*a07);
  a32=(a32+a34);
  a34=(a02*a04);
  a35=(a28*a26);
  a36=(a34+a35);
  a36=(2.*a36);
  a37=(a36*a10);
  a32=(a32+a37);
  a37=arg[3]? arg[3][10] : 0;
  a38=(a30*a37);
  a39=(a05*a14);
  a38=(a38+a39);
  a39=(a36*a16);
  a38=(a38+a39);
  a39=(a13*a38);
  a39=(a32+a39);
  a40=(a20*a38);
  a39=(a39+a40);
  a40=6.1496028714886497e-01;
  a40=(a40*a21);
  a40=(a40*a22);
  a40=(a40*a25);
  a41=-2.;
  a42=arg[2]? arg[2][7] : 0;
  a43=(a41*a42);
  a44=arg[2]? arg[2][3] : 0;
  a45=(a43*a44);
  a46=arg[1]? arg[1][7] : 0;
  a47=casadi_sq(a44);
  a48=(a46*a47);
  a49=arg[2]? arg[2][5] : 0;
  a50=casadi_sq(a49);
  a51=(a46*a50);
  a48=(a48+a51);
  a45=(a45-a48);
  a48=arg[1]? arg[1][8] : 0;
  a51=arg[2]? arg[2][4] : 0;
  a52=(a48*a51);
  a52=(a52*a49);
  a45=(a45+a52);
  a45=(a40*a45);
  a52=3.9269908169872414e-01;
  a52=(a52*a22);
  a53=(a52*a44);
  a54=(a53*a51);
  a55=casadi_sq(a21);
  a54=(a54*a55);
  a54=(a54*a25);
  a45=(a45+a54);
  a39=(a39-a45);
  a45=(-a04);
  a45=(2.*a45);
  a54=(a39*a45);
  a56=(a31*a45);
  a57=(2.*a26);
  a58=(a10*a57);
  a56=(a56+a58);
  a45=(a37*a45);
  a59=(a16*a57);
  a60=(a45+a59);
  a61=(a13*a60);
  a61=(a56+a61);
  a62=(a20*a60);
  a61=(a61+a62);
  a62=(a30*a61);
  a54=(a54+a62);
  a18=(a18+a54);
  a54=(a26*a04);
  a62=(a28*a02);
  a63=(a54+a62);
  a63=(2.*a63);
  a64=(a63*a31);
  a34=(a34-a35);
  a34=(2.*a34);
  a35=(a34*a07);
  a64=(a64+a35);
  a33=(a33+a03);
  a33=(2.*a33);
  a33=(a01-a33);
  a03=(a33*a10);
  a64=(a64+a03);
  a03=arg[3]? arg[3][8] : 0;
  a35=arg[0]? arg[0][0] : 0;
  a65=arg[3]? arg[3][9] : 0;
  a35=(a35-a65);
  a65=(a00<a35);
  a01=(a65?a01:0);
  a65=(!a65);
  a35=(a35<a00);
  a35=(!a35);
  a00=5.0000000000000000e-01;
  a35=(a35?a00:0);
  a65=(a65?a35:0);
  a01=(a01+a65);
  a65=(a03*a01);
  a65=(a64+a65);
  a35=(a63*a37);
  a00=(a34*a14);
  a35=(a35+a00);
  a00=(a33*a16);
  a35=(a35+a00);
  a00=(a13*a35);
  a65=(a65+a00);
  a00=(a20*a35);
  a65=(a65+a00);
  a00=arg[2]? arg[2][6] : 0;
  a66=(2.*a00);
  a67=(a66*a44);
  a68=(a48*a47);
  a69=casadi_sq(a51);
  a70=(a48*a69);
  a68=(a68+a70);
  a67=(a67-a68);
  a68=(a46*a51);
  a68=(a68*a49);
  a67=(a67+a68);
  a67=(a40*a67);
  a53=(a53*a49);
  a53=(a53*a55);
  a53=(a53*a25);
  a67=(a67+a53);
  a65=(a65-a67);
  a67=(2.*a02);
  a53=(a65*a67);
  a68=(a31*a67);
  a70=(-a26);
  a70=(2.*a70);
  a71=(a07*a70);
  a71=(a68+a71);
  a72=(a37*a67);
  a73=(a14*a70);
  a74=(a72+a73);
  a75=(a13*a74);
  a75=(a71+a75);
  a76=(a20*a74);
  a75=(a75+a76);
  a76=(a63*a75);
  a76=(a53+a76);
  a18=(a18+a76);
  if (res[0]!=0) res[0][24]=a18;
  a18=(a06*a31);
  a27=(a27+a29);
  a27=(2.*a27);
  a29=(a27*a07);
  a18=(a18+a29);
  a54=(a54-a62);
  a54=(2.*a54);
  a62=(a54*a10);
  a18=(a18+a62);
  a62=(a06*a37);
  a29=(a27*a14);
  a62=(a62+a29);
  a29=(a54*a16);
  a62=(a62+a29);
  a29=(a13*a62);
  a29=(a18+a29);
  a76=(a20*a62);
  a29=(a29+a76);
  a00=(a41*a00);
  a76=(a00*a49);
  a42=(2.*a42);
  a77=(a42*a51);
  a76=(a76+a77);
  a77=(a46*a44);
  a77=(a77*a51);
  a76=(a76+a77);
  a77=(a48*a44);
  a77=(a77*a49);
  a76=(a76+a77);
  a76=(a40*a76);
  a52=(a52*a55);
  a52=(a52*a25);
  a77=(a69+a50);
  a77=(a52*a77);
  a76=(a76-a77);
  a29=(a29-a76);
  a76=(a29*a08);
  a77=(a27*a19);
  a77=(a76+a77);
  a78=(a05*a61);
  a77=(a77+a78);
  a70=(a65*a70);
  a78=(a34*a75);
  a70=(a70+a78);
  a77=(a77+a70);
  if (res[0]!=0) res[0][25]=a77;
  a11=(a29*a11);
  a19=(a54*a19);
  a11=(a11+a19);
  a19=(a39*a57);
  a61=(a36*a61);
  a61=(a19+a61);
  a11=(a11+a61);
  a75=(a33*a75);
  a11=(a11+a75);
  if (res[0]!=0) res[0][26]=a11;
  a11=(2.*a46);
  a75=(a11*a71);
  a61=(a41*a48);
  a77=(a61*a56);
  a75=(a75+a77);
  a77=(a46*a72);
  a73=(a46*a73);
  a77=(a77+a73);
  a45=(a48*a45);
  a77=(a77-a45);
  a45=(a48*a59);
  a77=(a77-a45);
  a77=(a40*a77);
  a75=(a75+a77);
  if (res[0]!=0) res[0][27]=a75;
  a75=(2.*a48);
  a77=(a75*a12);
  a71=(a21*a71);
  a77=(a77-a71);
  a71=(a52*a74);
  a77=(a77-a71);
  a71=(a48*a15);
  a73=(a48*a17);
  a71=(a71+a73);
  a71=(a40*a71);
  a77=(a77+a71);
  if (res[0]!=0) res[0][28]=a77;
  a56=(a21*a56);
  a77=(a41*a46);
  a12=(a77*a12);
  a56=(a56+a12);
  a12=(a52*a60);
  a56=(a56+a12);
  a12=(a46*a15);
  a17=(a46*a17);
  a17=(a12+a17);
  a17=(a40*a17);
  a56=(a56-a17);
  if (res[0]!=0) res[0][29]=a56;
  a56=4.;
  a26=(a56*a26);
  a17=(a10*a26);
  a04=(a56*a04);
  a71=(a31*a04);
  a73=(a17-a71);
  a60=(a40*a60);
  a73=(a73+a60);
  if (res[0]!=0) res[0][30]=a73;
  a02=(a56*a02);
  a73=(a31*a02);
  a60=(a07*a26);
  a70=(a73-a60);
  a74=(a40*a74);
  a70=(a70+a74);
  if (res[0]!=0) res[0][31]=a70;
  a70=(a07*a67);
  a74=(a10*a08);
  a78=(a70+a74);
  a79=(a14*a67);
  a80=(a16*a08);
  a81=(a79+a80);
  a82=(a13*a81);
  a82=(a78+a82);
  a81=(a20*a81);
  a82=(a82+a81);
  a81=(a06*a82);
  a83=(a39*a67);
  a68=(a68-a60);
  a60=(2.*a28);
  a84=(a10*a60);
  a68=(a68+a84);
  a84=(a14*a26);
  a85=(a72-a84);
  a86=(a16*a60);
  a85=(a85+a86);
  a87=(a13*a85);
  a87=(a68+a87);
  a88=(a20*a85);
  a87=(a87+a88);
  a88=(a30*a87);
  a88=(a83+a88);
  a81=(a81+a88);
  a88=(a65*a08);
  a89=(a31*a08);
  a90=(-a28);
  a90=(2.*a90);
  a91=(a07*a90);
  a89=(a89+a91);
  a89=(a89-a17);
  a17=(a37*a08);
  a91=(a14*a90);
  a92=(a17+a91);
  a93=(a16*a26);
  a92=(a92-a93);
  a94=(a13*a92);
  a94=(a89+a94);
  a95=(a20*a92);
  a94=(a94+a95);
  a95=(a63*a94);
  a95=(a88+a95);
  a81=(a81+a95);
  if (res[0]!=0) res[0][32]=a81;
  a81=(a29*a67);
  a95=(a27*a82);
  a81=(a81+a95);
  a95=(a05*a87);
  a96=(a39*a26);
  a95=(a95-a96);
  a81=(a81+a95);
  a95=(a65*a90);
  a96=(a34*a94);
  a95=(a95+a96);
  a81=(a81+a95);
  if (res[0]!=0) res[0][33]=a81;
  a82=(a54*a82);
  a76=(a76+a82);
  a82=(a39*a60);
  a87=(a36*a87);
  a82=(a82+a87);
  a76=(a76+a82);
  a94=(a33*a94);
  a82=(a65*a26);
  a94=(a94-a82);
  a76=(a76+a94);
  if (res[0]!=0) res[0][34]=a76;
  a76=(a11*a89);
  a94=(a61*a68);
  a76=(a76+a94);
  a17=(a46*a17);
  a91=(a46*a91);
  a17=(a17+a91);
  a93=(a46*a93);
  a17=(a17-a93);
  a72=(a48*a72);
  a17=(a17-a72);
  a84=(a48*a84);
  a17=(a17+a84);
  a86=(a48*a86);
  a17=(a17-a86);
  a17=(a40*a17);
  a76=(a76+a17);
  if (res[0]!=0) res[0][35]=a76;
  a76=(a75*a78);
  a89=(a21*a89);
  a76=(a76-a89);
  a89=(a52*a92);
  a76=(a76-a89);
  a89=(a48*a79);
  a17=(a48*a80);
  a89=(a89+a17);
  a89=(a40*a89);
  a76=(a76+a89);
  if (res[0]!=0) res[0][36]=a76;
  a68=(a21*a68);
  a78=(a77*a78);
  a68=(a68+a78);
  a78=(a52*a85);
  a68=(a68+a78);
  a78=(a46*a79);
  a76=(a46*a80);
  a76=(a78+a76);
  a76=(a40*a76);
  a68=(a68-a76);
  if (res[0]!=0) res[0][37]=a68;
  a68=(-a26);
  a68=(2.*a68);
  a76=(a07*a68);
  a76=(a73+a76);
  a56=(a56*a28);
  a28=(a10*a56);
  a76=(a76+a28);
  a85=(a40*a85);
  a76=(a76+a85);
  if (res[0]!=0) res[0][38]=a76;
  a76=(a07*a56);
  a76=(a71-a76);
  a68=(a10*a68);
  a76=(a76+a68);
  a92=(a40*a92);
  a76=(a76+a92);
  if (res[0]!=0) res[0][39]=a76;
  a76=(a07*a57);
  a76=(a76-a73);
  a73=(a10*a90);
  a76=(a76+a73);
  a73=(a14*a57);
  a92=(a37*a02);
  a68=(a73-a92);
  a85=(a16*a90);
  a68=(a68+a85);
  a28=(a13*a68);
  a28=(a76+a28);
  a68=(a20*a68);
  a28=(a28+a68);
  a68=(a06*a28);
  a89=(a29*a02);
  a68=(a68-a89);
  a89=(a31*a57);
  a74=(a89+a74);
  a86=(a37*a57);
  a80=(a86+a80);
  a84=(a13*a80);
  a84=(a74+a84);
  a72=(a20*a80);
  a84=(a84+a72);
  a72=(a30*a84);
  a19=(a19+a72);
  a68=(a68+a19);
  a19=(a65*a60);
  a72=(a31*a60);
  a72=(a72+a09);
  a09=(a10*a02);
  a72=(a72-a09);
  a93=(a37*a60);
  a15=(a93+a15);
  a91=(a16*a02);
  a15=(a15-a91);
  a94=(a13*a15);
  a94=(a72+a94);
  a82=(a20*a15);
  a94=(a94+a82);
  a82=(a63*a94);
  a19=(a19+a82);
  a68=(a68+a19);
  if (res[0]!=0) res[0][40]=a68;
  a68=(a29*a57);
  a19=(a27*a28);
  a19=(a68+a19);
  a82=(a05*a84);
  a19=(a19+a82);
  a82=(a34*a94);
  a88=(a88+a82);
  a19=(a19+a88);
  if (res[0]!=0) res[0][41]=a19;
  a19=(a29*a90);
  a28=(a54*a28);
  a19=(a19+a28);
  a08=(a39*a08);
  a84=(a36*a84);
  a08=(a08+a84);
  a19=(a19+a08);
  a94=(a33*a94);
  a08=(a65*a02);
  a94=(a94-a08);
  a19=(a19+a94);
  if (res[0]!=0) res[0][42]=a19;
  a19=(a11*a72);
  a94=(a61*a74);
  a19=(a19+a94);
  a93=(a46*a93);
  a93=(a93+a12);
  a91=(a46*a91);
  a93=(a93-a91);
  a91=(a48*a86);
  a93=(a93-a91);
  a93=(a93-a17);
  a93=(a40*a93);
  a19=(a19+a93);
  if (res[0]!=0) res[0][43]=a19;
  a19=(a75*a76);
  a72=(a21*a72);
  a19=(a19-a72);
  a72=(a52*a15);
  a19=(a19-a72);
  a72=(a48*a73);
  a93=(a48*a92);
  a72=(a72-a93);
  a93=(a48*a85);
  a72=(a72+a93);
  a72=(a40*a72);
  a19=(a19+a72);
  if (res[0]!=0) res[0][44]=a19;
  a74=(a21*a74);
  a76=(a77*a76);
  a74=(a74+a76);
  a76=(a52*a80);
  a74=(a74+a76);
  a73=(a46*a73);
  a92=(a46*a92);
  a73=(a73-a92);
  a85=(a46*a85);
  a73=(a73+a85);
  a73=(a40*a73);
  a74=(a74-a73);
  if (res[0]!=0) res[0][45]=a74;
  a26=(a31*a26);
  a74=(a10*a04);
  a74=(a26+a74);
  a80=(a40*a80);
  a74=(a74+a80);
  if (res[0]!=0) res[0][46]=a74;
  a56=(a31*a56);
  a74=(a07*a04);
  a80=(a56+a74);
  a73=(-a02);
  a73=(2.*a73);
  a73=(a10*a73);
  a80=(a80+a73);
  a15=(a40*a15);
  a80=(a80+a15);
  if (res[0]!=0) res[0][47]=a80;
  a80=(a07*a60);
  a80=(a80-a71);
  a80=(a80+a58);
  a58=(a14*a60);
  a71=(a37*a04);
  a15=(a58-a71);
  a15=(a15+a59);
  a73=(a13*a15);
  a73=(a80+a73);
  a15=(a20*a15);
  a73=(a73+a15);
  a15=(a06*a73);
  a85=(a29*a04);
  a15=(a15-a85);
  a85=(a39*a90);
  a31=(a31*a90);
  a31=(a31-a74);
  a10=(a10*a67);
  a31=(a31+a10);
  a37=(a37*a90);
  a14=(a14*a04);
  a90=(a37-a14);
  a16=(a16*a67);
  a90=(a90+a16);
  a67=(a13*a90);
  a67=(a31+a67);
  a10=(a20*a90);
  a67=(a67+a10);
  a10=(a30*a67);
  a85=(a85+a10);
  a15=(a15+a85);
  a65=(a65*a57);
  a89=(a89+a70);
  a79=(a86+a79);
  a13=(a13*a79);
  a13=(a89+a13);
  a70=(a20*a79);
  a13=(a13+a70);
  a70=(a63*a13);
  a65=(a65+a70);
  a15=(a15+a65);
  if (res[0]!=0) res[0][48]=a15;
  a29=(a29*a60);
  a60=(a27*a73);
  a29=(a29+a60);
  a60=(a05*a67);
  a39=(a39*a04);
  a60=(a60-a39);
  a29=(a29+a60);
  a60=(a34*a13);
  a53=(a53+a60);
  a29=(a29+a53);
  if (res[0]!=0) res[0][49]=a29;
  a73=(a54*a73);
  a68=(a68+a73);
  a67=(a36*a67);
  a83=(a83+a67);
  a68=(a68+a83);
  a13=(a33*a13);
  a68=(a68+a13);
  if (res[0]!=0) res[0][50]=a68;
  a68=(a11*a89);
  a61=(a61*a31);
  a68=(a68+a61);
  a86=(a46*a86);
  a86=(a86+a78);
  a37=(a48*a37);
  a86=(a86-a37);
  a14=(a48*a14);
  a86=(a86+a14);
  a16=(a48*a16);
  a86=(a86-a16);
  a86=(a40*a86);
  a68=(a68+a86);
  if (res[0]!=0) res[0][51]=a68;
  a68=(a75*a80);
  a89=(a21*a89);
  a68=(a68-a89);
  a89=(a52*a79);
  a68=(a68-a89);
  a89=(a48*a58);
  a86=(a48*a71);
  a89=(a89-a86);
  a89=(a89+a45);
  a89=(a40*a89);
  a68=(a68+a89);
  if (res[0]!=0) res[0][52]=a68;
  a31=(a21*a31);
  a77=(a77*a80);
  a31=(a31+a77);
  a52=(a52*a90);
  a31=(a31+a52);
  a58=(a46*a58);
  a71=(a46*a71);
  a58=(a58-a71);
  a59=(a46*a59);
  a58=(a58+a59);
  a58=(a40*a58);
  a31=(a31-a58);
  if (res[0]!=0) res[0][53]=a31;
  a04=(-a04);
  a04=(2.*a04);
  a04=(a07*a04);
  a04=(a04-a56);
  a04=(a04+a09);
  a90=(a40*a90);
  a04=(a04+a90);
  if (res[0]!=0) res[0][54]=a04;
  a07=(a07*a02);
  a26=(a26+a07);
  a79=(a40*a79);
  a26=(a26+a79);
  if (res[0]!=0) res[0][55]=a26;
  a26=(a47+a50);
  a79=(a40*a26);
  a07=(a30*a79);
  a02=(a51*a44);
  a04=(a40*a02);
  a90=(a06*a04);
  a07=(a07-a90);
  a90=(a49*a51);
  a09=(a40*a90);
  a56=(a63*a09);
  a07=(a07-a56);
  if (res[0]!=0) res[0][56]=a07;
  a07=(a05*a79);
  a56=(a27*a04);
  a07=(a07-a56);
  a56=(a34*a09);
  a07=(a07-a56);
  if (res[0]!=0) res[0][57]=a07;
  a79=(a36*a79);
  a04=(a54*a04);
  a79=(a79-a04);
  a04=(a33*a09);
  a79=(a79-a04);
  if (res[0]!=0) res[0][58]=a79;
  a64=(2.*a64);
  a03=(2.*a03);
  a01=(a01*a03);
  a64=(a64+a01);
  a35=(a40*a35);
  a64=(a64+a35);
  a35=(a50*a48);
  a01=(a51*a49);
  a03=(a01*a11);
  a35=(a35+a03);
  a03=(a69*a48);
  a35=(a35-a03);
  a03=(a44*a66);
  a35=(a35+a03);
  a35=(a20*a35);
  a03=4.4675469440295157e-01;
  a03=(a03*a22);
  a03=(a03*a55);
  a03=(a03*a25);
  a25=(a49*a44);
  a22=(a03*a25);
  a35=(a35+a22);
  a64=(a64-a35);
  if (res[0]!=0) res[0][59]=a64;
  a48=(a44*a48);
  a64=(a51*a48);
  a64=(a20*a64);
  a35=(a03*a90);
  a64=(a64-a35);
  a64=(-a64);
  if (res[0]!=0) res[0][60]=a64;
  a64=(a41*a18);
  a62=(a40*a62);
  a64=(a64-a62);
  a43=(a51*a43);
  a22=(a44*a51);
  a22=(a22*a11);
  a43=(a43-a22);
  a66=(a49*a66);
  a43=(a43+a66);
  a48=(a49*a48);
  a43=(a43-a48);
  a43=(a20*a43);
  a48=(a69-a47);
  a48=(a03*a48);
  a43=(a43+a48);
  a64=(a64-a43);
  if (res[0]!=0) res[0][61]=a64;
  a26=(a20*a26);
  a64=6.0683609279595496e-01;
  a43=arg[3]? arg[3][3] : 0;
  a64=(a64*a43);
  a21=(a21*a55);
  a64=(a64/a21);
  a23=casadi_sq(a23);
  a24=casadi_sq(a24);
  a23=(a23-a24);
  a64=(a64*a23);
  a26=(a26-a64);
  if (res[0]!=0) res[0][62]=a26;
  a90=(a20*a90);
  a90=(-a90);
  if (res[0]!=0) res[0][63]=a90;
  a26=(a47+a69);
  a23=(a40*a26);
  a63=(a63*a23);
  a25=(a40*a25);
  a06=(a06*a25);
  a30=(a30*a09);
  a06=(a06+a30);
  a63=(a63-a06);
  if (res[0]!=0) res[0][64]=a63;
  a34=(a34*a23);
  a27=(a27*a25);
  a05=(a05*a09);
  a27=(a27+a05);
  a34=(a34-a27);
  if (res[0]!=0) res[0][65]=a34;
  a33=(a33*a23);
  a54=(a54*a25);
  a36=(a36*a09);
  a54=(a54+a36);
  a33=(a33-a54);
  if (res[0]!=0) res[0][66]=a33;
  a41=(a41*a32);
  a40=(a40*a38);
  a41=(a41-a40);
  a40=(a50*a46);
  a69=(a69*a46);
  a40=(a40-a69);
  a01=(a01*a75);
  a40=(a40-a01);
  a01=(a44*a42);
  a40=(a40+a01);
  a40=(a20*a40);
  a02=(a03*a02);
  a40=(a40-a02);
  a41=(a41-a40);
  if (res[0]!=0) res[0][67]=a41;
  a18=(2.*a18);
  a18=(a18+a62);
  a62=(a44*a49);
  a62=(a62*a75);
  a00=(a49*a00);
  a62=(a62+a00);
  a42=(a51*a42);
  a62=(a62+a42);
  a44=(a44*a46);
  a51=(a51*a44);
  a62=(a62+a51);
  a62=(a20*a62);
  a47=(a47-a50);
  a03=(a03*a47);
  a62=(a62+a03);
  a18=(a18-a62);
  if (res[0]!=0) res[0][68]=a18;
  a49=(a49*a44);
  a49=(a20*a49);
  a35=(a35-a49);
  a35=(-a35);
  if (res[0]!=0) res[0][69]=a35;
  if (res[0]!=0) res[0][70]=a90;
  a20=(a20*a26);
  a20=(a20-a64);
  if (res[0]!=0) res[0][71]=a20;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_q(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f15(arg, res, iw, w, mem);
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
    case 1: return casadi_s9;
    case 2: return casadi_s12;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_q_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s13;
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

/* force_jac_v:(t,q[9],v[8],p[16],u[3])->(df_dv[8x8]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53;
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
  a00=1.;
  a01=arg[1]? arg[1][5] : 0;
  a02=casadi_sq(a01);
  a03=arg[1]? arg[1][6] : 0;
  a04=casadi_sq(a03);
  a05=(a02+a04);
  a05=(2.*a05);
  a05=(a00-a05);
  a06=6.1496028714886497e-01;
  a07=arg[3]? arg[3][0] : 0;
  a06=(a06*a07);
  a08=arg[3]? arg[3][5] : 0;
  a06=(a06*a08);
  a09=arg[3]? arg[3][1] : 0;
  a09=casadi_sq(a09);
  a10=arg[3]? arg[3][2] : 0;
  a10=casadi_sq(a10);
  a11=(a09-a10);
  a06=(a06*a11);
  a12=arg[2]? arg[2][4] : 0;
  a13=arg[1]? arg[1][7] : 0;
  a14=(a12*a13);
  a15=arg[2]? arg[2][5] : 0;
  a16=arg[1]? arg[1][8] : 0;
  a17=(a15*a16);
  a14=(a14+a17);
  a14=(a06*a14);
  a18=(a05*a14);
  a19=arg[1]? arg[1][4] : 0;
  a20=(a19*a01);
  a21=arg[1]? arg[1][3] : 0;
  a22=(a21*a03);
  a23=(a20-a22);
  a23=(2.*a23);
  a24=-2.;
  a25=arg[2]? arg[2][7] : 0;
  a26=(a24*a25);
  a27=arg[2]? arg[2][3] : 0;
  a28=(2.*a27);
  a29=(a13*a28);
  a26=(a26-a29);
  a29=(a06*a26);
  a30=casadi_sq(a07);
  a31=3.9269908169872414e-01;
  a31=(a31*a08);
  a32=(a12*a31);
  a32=(a30*a32);
  a32=(a11*a32);
  a29=(a29+a32);
  a32=(a23*a29);
  a18=(a18+a32);
  a32=(a19*a03);
  a33=(a21*a01);
  a34=(a32+a33);
  a34=(2.*a34);
  a35=arg[2]? arg[2][6] : 0;
  a36=(2.*a35);
  a37=(a16*a28);
  a36=(a36-a37);
  a38=(a06*a36);
  a39=(a15*a31);
  a39=(a30*a39);
  a39=(a11*a39);
  a38=(a38+a39);
  a39=(a34*a38);
  a18=(a18+a39);
  a18=(-a18);
  if (res[0]!=0) res[0][24]=a18;
  a20=(a20+a22);
  a20=(2.*a20);
  a22=(a20*a14);
  a18=casadi_sq(a19);
  a04=(a18+a04);
  a04=(2.*a04);
  a04=(a00-a04);
  a39=(a04*a29);
  a22=(a22+a39);
  a01=(a01*a03);
  a21=(a21*a19);
  a19=(a01-a21);
  a19=(2.*a19);
  a03=(a19*a38);
  a22=(a22+a03);
  a22=(-a22);
  if (res[0]!=0) res[0][25]=a22;
  a32=(a32-a33);
  a32=(2.*a32);
  a14=(a32*a14);
  a01=(a01+a21);
  a01=(2.*a01);
  a29=(a01*a29);
  a14=(a14+a29);
  a18=(a18+a02);
  a18=(2.*a18);
  a00=(a00-a18);
  a38=(a00*a38);
  a14=(a14+a38);
  a14=(-a14);
  if (res[0]!=0) res[0][26]=a14;
  a14=7.8539816339744828e-01;
  a14=(a14*a07);
  a38=(a14*a08);
  a38=(a38*a11);
  a18=(2.*a13);
  a02=(a18*a35);
  a29=(2.*a16);
  a21=(a29*a25);
  a33=(a02+a21);
  a33=(a38*a33);
  a22=4.4675469440295157e-01;
  a22=(a22*a08);
  a03=(a22*a30);
  a03=(a03*a11);
  a39=(a15*a13);
  a40=(a12*a16);
  a40=(a39-a40);
  a40=(a03*a40);
  a33=(a33+a40);
  a33=(-a33);
  if (res[0]!=0) res[0][27]=a33;
  a33=arg[3]? arg[3][14] : 0;
  a40=9.8174770424681035e-02;
  a40=(a40*a07);
  a40=(a40*a08);
  a09=casadi_sq(a09);
  a10=casadi_sq(a10);
  a09=(a09-a10);
  a40=(a40*a09);
  a33=(a33+a40);
  a40=(a33*a15);
  a10=arg[3]? arg[3][15] : 0;
  a41=4.9087385212340517e-02;
  a41=(a41*a07);
  a41=(a41*a08);
  a41=(a41*a09);
  a10=(a10+a41);
  a41=(a10*a15);
  a40=(a40-a41);
  a41=casadi_sq(a16);
  a42=(a41*a15);
  a43=(a13*a16);
  a44=(a12*a43);
  a44=(a42+a44);
  a44=(a38*a44);
  a40=(a40+a44);
  a44=(a24*a35);
  a37=(a37+a44);
  a37=(a03*a37);
  a40=(a40+a37);
  a07=(a07*a30);
  a37=-2.6179938779914941e-01;
  a37=(a37*a08);
  a45=(a15*a37);
  a45=(a07*a45);
  a45=(a11*a45);
  a40=(a40+a45);
  a40=(-a40);
  if (res[0]!=0) res[0][28]=a40;
  a40=(a10*a12);
  a45=(a33*a12);
  a40=(a40-a45);
  a45=casadi_sq(a13);
  a46=(a45*a12);
  a47=(a15*a43);
  a47=(a46+a47);
  a47=(a38*a47);
  a40=(a40-a47);
  a47=(a03*a26);
  a40=(a40+a47);
  a47=2.6179938779914941e-01;
  a47=(a47*a08);
  a48=(a12*a47);
  a48=(a07*a48);
  a48=(a11*a48);
  a40=(a40+a48);
  a40=(-a40);
  if (res[0]!=0) res[0][29]=a40;
  a26=(a38*a26);
  a40=(a12*a22);
  a40=(a30*a40);
  a40=(a11*a40);
  a26=(a26+a40);
  a26=(-a26);
  if (res[0]!=0) res[0][30]=a26;
  a36=(a38*a36);
  a26=(a15*a22);
  a26=(a30*a26);
  a26=(a11*a26);
  a36=(a36+a26);
  a36=(-a36);
  if (res[0]!=0) res[0][31]=a36;
  a36=(2.*a25);
  a26=(a13*a27);
  a36=(a36+a26);
  a36=(a06*a36);
  a40=(a31*a30);
  a40=(a40*a11);
  a48=(2.*a12);
  a49=(a40*a48);
  a36=(a36-a49);
  a49=(a05*a36);
  a50=(a06*a17);
  a31=(a31*a27);
  a31=(a30*a31);
  a31=(a11*a31);
  a50=(a50+a31);
  a51=(a23*a50);
  a49=(a49+a51);
  a51=(a16*a48);
  a51=(a39-a51);
  a52=(a06*a51);
  a53=(a34*a52);
  a49=(a49+a53);
  a49=(-a49);
  if (res[0]!=0) res[0][32]=a49;
  a49=(a20*a36);
  a53=(a04*a50);
  a49=(a49+a53);
  a53=(a19*a52);
  a49=(a49+a53);
  a49=(-a49);
  if (res[0]!=0) res[0][33]=a49;
  a36=(a32*a36);
  a50=(a01*a50);
  a36=(a36+a50);
  a52=(a00*a52);
  a36=(a36+a52);
  a36=(-a36);
  if (res[0]!=0) res[0][34]=a36;
  a36=(a45*a15);
  a52=(a43*a48);
  a36=(a36-a52);
  a36=(a36-a42);
  a36=(a38*a36);
  a42=(a16*a27);
  a52=(a03*a42);
  a36=(a36-a52);
  a36=(-a36);
  if (res[0]!=0) res[0][35]=a36;
  a36=(a43*a27);
  a21=(a21+a36);
  a21=(a38*a21);
  a39=(a03*a39);
  a21=(a21-a39);
  a21=(-a21);
  if (res[0]!=0) res[0][36]=a21;
  a10=(a10*a27);
  a33=(a33*a27);
  a21=(a10-a33);
  a39=(a24*a13);
  a25=(a39*a25);
  a45=(a45*a27);
  a25=(a25-a45);
  a25=(a38*a25);
  a21=(a21+a25);
  a25=(a13*a48);
  a25=(a25+a17);
  a25=(a03*a25);
  a21=(a21+a25);
  a47=(a47*a27);
  a47=(a07*a47);
  a47=(a11*a47);
  a21=(a21+a47);
  a21=(-a21);
  if (res[0]!=0) res[0][37]=a21;
  a17=(a38*a17);
  a22=(a22*a27);
  a30=(a30*a22);
  a30=(a11*a30);
  a17=(a17+a30);
  a17=(-a17);
  if (res[0]!=0) res[0][38]=a17;
  a51=(a38*a51);
  a51=(-a51);
  if (res[0]!=0) res[0][39]=a51;
  a44=(a44+a42);
  a44=(a06*a44);
  a42=(2.*a15);
  a40=(a40*a42);
  a44=(a44-a40);
  a40=(a05*a44);
  a51=(a16*a12);
  a17=(a13*a42);
  a17=(a51-a17);
  a22=(a06*a17);
  a21=(a23*a22);
  a40=(a40+a21);
  a13=(a13*a12);
  a21=(a06*a13);
  a21=(a21+a31);
  a31=(a34*a21);
  a40=(a40+a31);
  a40=(-a40);
  if (res[0]!=0) res[0][40]=a40;
  a40=(a20*a44);
  a31=(a04*a22);
  a40=(a40+a31);
  a31=(a19*a21);
  a40=(a40+a31);
  a40=(-a40);
  if (res[0]!=0) res[0][41]=a40;
  a44=(a32*a44);
  a22=(a01*a22);
  a44=(a44+a22);
  a21=(a00*a21);
  a44=(a44+a21);
  a44=(-a44);
  if (res[0]!=0) res[0][42]=a44;
  a43=(a43*a42);
  a43=(a43+a46);
  a46=(a41*a12);
  a43=(a43-a46);
  a43=(a38*a43);
  a26=(a03*a26);
  a43=(a43+a26);
  a43=(-a43);
  if (res[0]!=0) res[0][43]=a43;
  a33=(a33-a10);
  a41=(a41*a27);
  a10=(a24*a16);
  a35=(a10*a35);
  a41=(a41+a35);
  a41=(a38*a41);
  a33=(a33+a41);
  a16=(a16*a42);
  a16=(a16+a13);
  a16=(a03*a16);
  a33=(a33-a16);
  a37=(a37*a27);
  a37=(a07*a37);
  a37=(a11*a37);
  a33=(a33+a37);
  a33=(-a33);
  if (res[0]!=0) res[0][44]=a33;
  a02=(a02-a36);
  a02=(a38*a02);
  a51=(a03*a51);
  a02=(a02+a51);
  a02=(-a02);
  if (res[0]!=0) res[0][45]=a02;
  a17=(a38*a17);
  a17=(-a17);
  if (res[0]!=0) res[0][46]=a17;
  a13=(a38*a13);
  a13=(a13+a30);
  a13=(-a13);
  if (res[0]!=0) res[0][47]=a13;
  a13=(a24*a15);
  a13=(a06*a13);
  a30=(a05*a13);
  a17=(a06*a28);
  a34=(a34*a17);
  a30=(a30+a34);
  a30=(-a30);
  if (res[0]!=0) res[0][48]=a30;
  a30=(a20*a13);
  a19=(a19*a17);
  a30=(a30+a19);
  a30=(-a30);
  if (res[0]!=0) res[0][49]=a30;
  a13=(a32*a13);
  a00=(a00*a17);
  a13=(a13+a00);
  a13=(-a13);
  if (res[0]!=0) res[0][50]=a13;
  a13=(a27*a18);
  a13=(a38*a13);
  a13=(-a13);
  if (res[0]!=0) res[0][51]=a13;
  a10=(a15*a10);
  a10=(a38*a10);
  a24=(a24*a27);
  a03=(a03*a24);
  a10=(a10+a03);
  a10=(-a10);
  if (res[0]!=0) res[0][52]=a10;
  a15=(a15*a18);
  a15=(a38*a15);
  a15=(-a15);
  if (res[0]!=0) res[0][53]=a15;
  a15=arg[3]? arg[3][6] : 0;
  a14=(a14*a15);
  a14=(a14*a08);
  a14=(a14*a11);
  a11=6.0683609279595496e-01;
  a08=arg[3]? arg[3][3] : 0;
  a11=(a11*a08);
  a08=arg[3]? arg[3][7] : 0;
  a11=(a11*a08);
  a11=(a11/a07);
  a11=(a11*a09);
  a14=(a14+a11);
  a14=(-a14);
  if (res[0]!=0) res[0][54]=a14;
  a28=(a38*a28);
  a28=(-a28);
  if (res[0]!=0) res[0][55]=a28;
  a48=(a06*a48);
  a05=(a05*a48);
  a06=(a06*a24);
  a23=(a23*a06);
  a05=(a05+a23);
  a05=(-a05);
  if (res[0]!=0) res[0][56]=a05;
  a20=(a20*a48);
  a04=(a04*a06);
  a20=(a20+a04);
  a20=(-a20);
  if (res[0]!=0) res[0][57]=a20;
  a32=(a32*a48);
  a01=(a01*a06);
  a32=(a32+a01);
  a32=(-a32);
  if (res[0]!=0) res[0][58]=a32;
  a27=(a27*a29);
  a27=(a38*a27);
  a27=(-a27);
  if (res[0]!=0) res[0][59]=a27;
  a29=(a12*a29);
  a29=(a38*a29);
  a29=(-a29);
  if (res[0]!=0) res[0][60]=a29;
  a12=(a12*a39);
  a12=(a38*a12);
  a12=(a12+a03);
  a12=(-a12);
  if (res[0]!=0) res[0][61]=a12;
  a38=(a38*a24);
  a38=(-a38);
  if (res[0]!=0) res[0][62]=a38;
  if (res[0]!=0) res[0][63]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_v(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f16(arg, res, iw, w, mem);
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
    case 1: return casadi_s9;
    case 2: return casadi_s12;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_v_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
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

/* force_jac_p:(t,q[9],v[8],p[16],u[3])->(df_dp[8x16]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80;
  a00=1.;
  a01=arg[1]? arg[1][5] : 0;
  a02=casadi_sq(a01);
  a03=arg[1]? arg[1][6] : 0;
  a04=casadi_sq(a03);
  a05=(a02+a04);
  a05=(2.*a05);
  a05=(a00-a05);
  a06=arg[3]? arg[3][10] : 0;
  a07=(a05*a06);
  a08=arg[1]? arg[1][4] : 0;
  a09=(a08*a01);
  a10=arg[1]? arg[1][3] : 0;
  a11=(a10*a03);
  a12=(a09+a11);
  a12=(2.*a12);
  a13=arg[3]? arg[3][11] : 0;
  a14=(a12*a13);
  a15=(a07+a14);
  a16=(a08*a03);
  a17=(a10*a01);
  a18=(a16-a17);
  a18=(2.*a18);
  a19=arg[3]? arg[3][12] : 0;
  a20=(a18*a19);
  a15=(a15+a20);
  a21=arg[3]? arg[3][1] : 0;
  a22=casadi_sq(a21);
  a23=arg[3]? arg[3][2] : 0;
  a24=casadi_sq(a23);
  a25=(a22-a24);
  a26=7.8539816339744828e-01;
  a27=arg[3]? arg[3][5] : 0;
  a28=(a26*a27);
  a28=(a25*a28);
  a29=(a15*a28);
  a30=-2.;
  a31=arg[2]? arg[2][6] : 0;
  a32=(a30*a31);
  a33=arg[2]? arg[2][5] : 0;
  a34=(a32*a33);
  a35=arg[2]? arg[2][7] : 0;
  a36=(2.*a35);
  a37=arg[2]? arg[2][4] : 0;
  a36=(a36*a37);
  a34=(a34+a36);
  a36=arg[1]? arg[1][7] : 0;
  a38=arg[2]? arg[2][3] : 0;
  a39=(a36*a38);
  a40=(a39*a37);
  a34=(a34+a40);
  a40=arg[1]? arg[1][8] : 0;
  a41=(a40*a38);
  a42=(a41*a33);
  a34=(a34+a42);
  a42=6.1496028714886497e-01;
  a43=(a42*a27);
  a43=(a25*a43);
  a44=(a34*a43);
  a45=casadi_sq(a37);
  a46=casadi_sq(a33);
  a47=(a45+a46);
  a48=3.9269908169872414e-01;
  a49=(a48*a27);
  a50=arg[3]? arg[3][0] : 0;
  a51=(2.*a50);
  a52=(a49*a51);
  a52=(a25*a52);
  a53=(a47*a52);
  a44=(a44-a53);
  a29=(a29-a44);
  a44=(a05*a29);
  a09=(a09-a11);
  a09=(2.*a09);
  a11=(a09*a06);
  a53=casadi_sq(a08);
  a04=(a53+a04);
  a04=(2.*a04);
  a04=(a00-a04);
  a54=(a04*a13);
  a55=(a11+a54);
  a01=(a01*a03);
  a10=(a10*a08);
  a08=(a01+a10);
  a08=(2.*a08);
  a03=(a08*a19);
  a55=(a55+a03);
  a56=(a55*a28);
  a57=(a30*a35);
  a57=(a57*a38);
  a58=casadi_sq(a38);
  a59=(a36*a58);
  a60=(a36*a46);
  a60=(a59+a60);
  a60=(a57-a60);
  a61=(a40*a37);
  a61=(a61*a33);
  a60=(a60+a61);
  a62=(a60*a43);
  a63=(a49*a38);
  a64=(a63*a37);
  a65=(a64*a51);
  a65=(a25*a65);
  a62=(a62+a65);
  a56=(a56-a62);
  a62=(a09*a56);
  a44=(a44+a62);
  a16=(a16+a17);
  a16=(2.*a16);
  a06=(a16*a06);
  a01=(a01-a10);
  a01=(2.*a01);
  a13=(a01*a13);
  a10=(a06+a13);
  a53=(a53+a02);
  a53=(2.*a53);
  a53=(a00-a53);
  a19=(a53*a19);
  a10=(a10+a19);
  a02=(a10*a28);
  a17=(2.*a31);
  a17=(a17*a38);
  a58=(a40*a58);
  a62=(a40*a45);
  a62=(a58+a62);
  a17=(a17-a62);
  a62=(a36*a37);
  a62=(a62*a33);
  a17=(a17+a62);
  a65=(a17*a43);
  a63=(a63*a33);
  a66=(a63*a51);
  a66=(a25*a66);
  a65=(a65+a66);
  a02=(a02-a65);
  a65=(a16*a02);
  a44=(a44+a65);
  if (res[0]!=0) res[0][0]=a44;
  a44=(a12*a29);
  a65=(a04*a56);
  a44=(a44+a65);
  a65=(a01*a02);
  a44=(a44+a65);
  if (res[0]!=0) res[0][1]=a44;
  a29=(a18*a29);
  a56=(a08*a56);
  a29=(a29+a56);
  a02=(a53*a02);
  a29=(a29+a02);
  if (res[0]!=0) res[0][2]=a29;
  a06=(a06*a36);
  a13=(a13*a36);
  a06=(a06+a13);
  a19=(a19*a36);
  a06=(a06+a19);
  a11=(a11*a40);
  a06=(a06-a11);
  a54=(a54*a40);
  a06=(a06-a54);
  a03=(a03*a40);
  a06=(a06-a03);
  a03=(a06*a43);
  a54=(a36*a40);
  a11=(a54*a46);
  a19=(a37*a33);
  a13=casadi_sq(a36);
  a29=(a19*a13);
  a11=(a11+a29);
  a29=(a54*a45);
  a11=(a11-a29);
  a29=casadi_sq(a40);
  a19=(a19*a29);
  a11=(a11-a19);
  a19=(2.*a36);
  a02=(a19*a31);
  a56=(a02*a38);
  a11=(a11+a56);
  a56=(2.*a40);
  a56=(a56*a35);
  a44=(a56*a38);
  a11=(a11+a44);
  a44=(a11*a28);
  a39=(a39*a33);
  a41=(a41*a37);
  a39=(a39-a41);
  a41=4.4675469440295157e-01;
  a65=(a41*a27);
  a66=(a65*a51);
  a66=(a25*a66);
  a67=(a39*a66);
  a44=(a44+a67);
  a03=(a03-a44);
  if (res[0]!=0) res[0][3]=a03;
  a03=(a07*a40);
  a44=(a14*a40);
  a03=(a03+a44);
  a44=(a20*a40);
  a03=(a03+a44);
  a44=(a03*a43);
  a67=arg[4]? arg[4][0] : 0;
  a68=(a16*a67);
  a69=arg[4]? arg[4][1] : 0;
  a70=(a01*a69);
  a68=(a68+a70);
  a70=arg[4]? arg[4][2] : 0;
  a71=(a53*a70);
  a68=(a68+a71);
  a71=0.;
  a72=arg[0]? arg[0][0] : 0;
  a73=arg[3]? arg[3][9] : 0;
  a72=(a72-a73);
  a73=(a71<a72);
  a00=(a73?a00:0);
  a73=(!a73);
  a72=(a72<a71);
  a72=(!a72);
  a74=5.0000000000000000e-01;
  a72=(a72?a74:0);
  a73=(a73?a72:0);
  a00=(a00+a73);
  a73=arg[3]? arg[3][8] : 0;
  a73=(a00*a73);
  a68=(a68+a73);
  a73=(a10*a52);
  a68=(a68+a73);
  a44=(a44-a68);
  a68=(a38*a33);
  a73=casadi_sq(a22);
  a72=casadi_sq(a24);
  a73=(a73-a72);
  a72=9.8174770424681035e-02;
  a74=(a72*a27);
  a74=(a73*a74);
  a75=(a68*a74);
  a76=4.9087385212340517e-02;
  a77=(a76*a27);
  a77=(a73*a77);
  a78=(a68*a77);
  a75=(a75-a78);
  a29=(a68*a29);
  a78=(a30*a40);
  a78=(a78*a31);
  a78=(a78*a33);
  a29=(a29+a78);
  a56=(a56*a37);
  a29=(a29+a56);
  a54=(a54*a38);
  a56=(a54*a37);
  a29=(a29+a56);
  a56=(a29*a28);
  a75=(a75+a56);
  a46=(a40*a46);
  a58=(a58-a46);
  a32=(a32*a38);
  a58=(a58+a32);
  a58=(a58-a62);
  a62=(a58*a66);
  a75=(a75+a62);
  a62=-2.6179938779914941e-01;
  a32=(a62*a27);
  a32=(a32*a38);
  a32=(a32*a33);
  a46=casadi_sq(a50);
  a56=(a50*a51);
  a56=(a46+a56);
  a78=(a32*a56);
  a78=(a25*a78);
  a75=(a75+a78);
  a44=(a44-a75);
  if (res[0]!=0) res[0][4]=a44;
  a67=(a09*a67);
  a69=(a04*a69);
  a67=(a67+a69);
  a70=(a08*a70);
  a67=(a67+a70);
  a52=(a55*a52);
  a67=(a67+a52);
  a07=(a07*a36);
  a14=(a14*a36);
  a07=(a07+a14);
  a20=(a20*a36);
  a07=(a07+a20);
  a20=(a07*a43);
  a67=(a67-a20);
  a20=(a38*a37);
  a77=(a20*a77);
  a74=(a20*a74);
  a77=(a77-a74);
  a30=(a30*a36);
  a30=(a30*a35);
  a30=(a30*a37);
  a13=(a20*a13);
  a30=(a30-a13);
  a02=(a02*a33);
  a30=(a30+a02);
  a54=(a54*a33);
  a30=(a30-a54);
  a54=(a30*a28);
  a77=(a77+a54);
  a45=(a36*a45);
  a45=(a45-a59);
  a45=(a45+a57);
  a45=(a45+a61);
  a66=(a45*a66);
  a77=(a77+a66);
  a66=2.6179938779914941e-01;
  a61=(a66*a27);
  a61=(a61*a38);
  a61=(a61*a37);
  a57=(a61*a56);
  a57=(a25*a57);
  a77=(a77+a57);
  a67=(a67-a77);
  if (res[0]!=0) res[0][5]=a67;
  a67=(a55*a43);
  a77=(a60*a28);
  a57=(a65*a38);
  a59=(a57*a37);
  a54=(a59*a51);
  a54=(a25*a54);
  a77=(a77+a54);
  a67=(a67-a77);
  a77=arg[3]? arg[3][6] : 0;
  a54=(a26*a77);
  a54=(a27*a54);
  a54=(a25*a54);
  a02=6.0683609279595496e-01;
  a13=arg[3]? arg[3][3] : 0;
  a13=(a02*a13);
  a74=arg[3]? arg[3][7] : 0;
  a14=(a13*a74);
  a52=(a50*a46);
  a14=(a14/a52);
  a70=(a14/a52);
  a70=(a70*a56);
  a70=(a73*a70);
  a54=(a54-a70);
  a70=(a31*a54);
  a13=(a13/a52);
  a69=(a13/a52);
  a69=(a69*a56);
  a69=(a73*a69);
  a56=(a36*a69);
  a70=(a70-a56);
  a67=(a67-a70);
  if (res[0]!=0) res[0][6]=a67;
  a43=(a10*a43);
  a28=(a17*a28);
  a57=(a57*a33);
  a51=(a57*a51);
  a51=(a25*a51);
  a28=(a28+a51);
  a43=(a43-a28);
  a54=(a35*a54);
  a69=(a40*a69);
  a54=(a54-a69);
  a43=(a43-a54);
  if (res[0]!=0) res[0][7]=a43;
  a26=(a26*a50);
  a43=(a26*a27);
  a21=(2.*a21);
  a54=(a43*a21);
  a69=(a15*a54);
  a42=(a42*a50);
  a28=(a42*a27);
  a51=(a28*a21);
  a67=(a34*a51);
  a49=(a49*a46);
  a70=(a49*a21);
  a56=(a47*a70);
  a67=(a67-a56);
  a69=(a69-a67);
  a67=(a05*a69);
  a56=(a55*a54);
  a44=(a60*a51);
  a64=(a64*a46);
  a75=(a64*a21);
  a44=(a44+a75);
  a56=(a56-a44);
  a44=(a09*a56);
  a67=(a67+a44);
  a44=(a10*a54);
  a75=(a17*a51);
  a63=(a63*a46);
  a78=(a63*a21);
  a75=(a75+a78);
  a44=(a44-a75);
  a75=(a16*a44);
  a67=(a67+a75);
  if (res[0]!=0) res[0][8]=a67;
  a67=(a12*a69);
  a75=(a04*a56);
  a67=(a67+a75);
  a75=(a01*a44);
  a67=(a67+a75);
  if (res[0]!=0) res[0][9]=a67;
  a69=(a18*a69);
  a56=(a08*a56);
  a69=(a69+a56);
  a44=(a53*a44);
  a69=(a69+a44);
  if (res[0]!=0) res[0][10]=a69;
  a69=(a06*a51);
  a44=(a11*a54);
  a65=(a65*a46);
  a56=(a65*a21);
  a67=(a39*a56);
  a44=(a44+a67);
  a69=(a69-a44);
  if (res[0]!=0) res[0][11]=a69;
  a69=(a03*a51);
  a44=(a10*a70);
  a69=(a69-a44);
  a72=(a72*a50);
  a44=(a72*a27);
  a22=(2.*a22);
  a22=(a22*a21);
  a67=(a44*a22);
  a75=(a68*a67);
  a76=(a76*a50);
  a78=(a76*a27);
  a79=(a78*a22);
  a80=(a68*a79);
  a75=(a75-a80);
  a80=(a29*a54);
  a75=(a75+a80);
  a80=(a58*a56);
  a75=(a75+a80);
  a32=(a32*a52);
  a80=(a32*a21);
  a75=(a75+a80);
  a69=(a69-a75);
  if (res[0]!=0) res[0][12]=a69;
  a70=(a55*a70);
  a69=(a07*a51);
  a70=(a70-a69);
  a79=(a20*a79);
  a67=(a20*a67);
  a79=(a79-a67);
  a67=(a30*a54);
  a79=(a79+a67);
  a56=(a45*a56);
  a79=(a79+a56);
  a61=(a61*a52);
  a56=(a61*a21);
  a79=(a79+a56);
  a70=(a70-a79);
  if (res[0]!=0) res[0][13]=a70;
  a70=(a55*a51);
  a79=(a60*a54);
  a59=(a59*a46);
  a56=(a59*a21);
  a79=(a79+a56);
  a70=(a70-a79);
  a77=(a26*a77);
  a79=(a77*a27);
  a56=(a79*a21);
  a67=(a14*a22);
  a56=(a56+a67);
  a67=(a31*a56);
  a22=(a13*a22);
  a69=(a36*a22);
  a67=(a67+a69);
  a70=(a70-a67);
  if (res[0]!=0) res[0][14]=a70;
  a51=(a10*a51);
  a54=(a17*a54);
  a57=(a57*a46);
  a21=(a57*a21);
  a54=(a54+a21);
  a51=(a51-a54);
  a56=(a35*a56);
  a22=(a40*a22);
  a56=(a56+a22);
  a51=(a51-a56);
  if (res[0]!=0) res[0][15]=a51;
  a23=(2.*a23);
  a51=(a28*a23);
  a56=(a60*a51);
  a64=(a64*a23);
  a56=(a56+a64);
  a64=(a43*a23);
  a22=(a55*a64);
  a56=(a56-a22);
  a22=(a09*a56);
  a54=(a15*a64);
  a21=(a49*a23);
  a70=(a47*a21);
  a67=(a34*a51);
  a70=(a70-a67);
  a54=(a54+a70);
  a70=(a05*a54);
  a22=(a22-a70);
  a70=(a17*a51);
  a63=(a63*a23);
  a70=(a70+a63);
  a63=(a10*a64);
  a70=(a70-a63);
  a63=(a16*a70);
  a22=(a22+a63);
  if (res[0]!=0) res[0][16]=a22;
  a22=(a04*a56);
  a63=(a12*a54);
  a22=(a22-a63);
  a63=(a01*a70);
  a22=(a22+a63);
  if (res[0]!=0) res[0][17]=a22;
  a56=(a08*a56);
  a54=(a18*a54);
  a56=(a56-a54);
  a70=(a53*a70);
  a56=(a56+a70);
  if (res[0]!=0) res[0][18]=a56;
  a56=(a11*a64);
  a65=(a65*a23);
  a70=(a39*a65);
  a56=(a56+a70);
  a70=(a06*a51);
  a56=(a56-a70);
  if (res[0]!=0) res[0][19]=a56;
  a56=(a10*a21);
  a70=(a03*a51);
  a56=(a56-a70);
  a24=(2.*a24);
  a24=(a24*a23);
  a78=(a78*a24);
  a70=(a68*a78);
  a44=(a44*a24);
  a54=(a68*a44);
  a70=(a70-a54);
  a54=(a29*a64);
  a70=(a70-a54);
  a54=(a58*a65);
  a70=(a70-a54);
  a32=(a32*a23);
  a70=(a70-a32);
  a56=(a56-a70);
  if (res[0]!=0) res[0][20]=a56;
  a56=(a07*a51);
  a21=(a55*a21);
  a56=(a56-a21);
  a44=(a20*a44);
  a78=(a20*a78);
  a44=(a44-a78);
  a78=(a30*a64);
  a44=(a44-a78);
  a65=(a45*a65);
  a44=(a44-a65);
  a61=(a61*a23);
  a44=(a44-a61);
  a56=(a56-a44);
  if (res[0]!=0) res[0][21]=a56;
  a56=(a60*a64);
  a59=(a59*a23);
  a56=(a56+a59);
  a59=(a55*a51);
  a56=(a56-a59);
  a79=(a79*a23);
  a14=(a14*a24);
  a79=(a79+a14);
  a14=(a31*a79);
  a24=(a13*a24);
  a59=(a36*a24);
  a14=(a14+a59);
  a56=(a56+a14);
  if (res[0]!=0) res[0][22]=a56;
  a64=(a17*a64);
  a57=(a57*a23);
  a64=(a64+a57);
  a51=(a10*a51);
  a64=(a64-a51);
  a79=(a35*a79);
  a24=(a40*a24);
  a79=(a79+a24);
  a64=(a64+a79);
  if (res[0]!=0) res[0][23]=a64;
  if (res[0]!=0) res[0][24]=a71;
  if (res[0]!=0) res[0][25]=a71;
  if (res[0]!=0) res[0][26]=a71;
  if (res[0]!=0) res[0][27]=a71;
  if (res[0]!=0) res[0][28]=a71;
  if (res[0]!=0) res[0][29]=a71;
  a74=(a02*a74);
  a74=(a74/a52);
  a74=(a73*a74);
  a64=(a31*a74);
  a02=(a02/a52);
  a02=(a73*a02);
  a79=(a36*a02);
  a64=(a64+a79);
  a64=(-a64);
  if (res[0]!=0) res[0][30]=a64;
  a74=(a35*a74);
  a02=(a40*a02);
  a74=(a74+a02);
  a74=(-a74);
  if (res[0]!=0) res[0][31]=a74;
  if (res[0]!=0) res[0][32]=a71;
  if (res[0]!=0) res[0][33]=a71;
  if (res[0]!=0) res[0][34]=a71;
  if (res[0]!=0) res[0][35]=a71;
  if (res[0]!=0) res[0][36]=a71;
  if (res[0]!=0) res[0][37]=a71;
  if (res[0]!=0) res[0][38]=a71;
  if (res[0]!=0) res[0][39]=a71;
  a74=(a25*a26);
  a02=(a15*a74);
  a42=(a25*a42);
  a34=(a34*a42);
  a64=(a48*a46);
  a64=(a25*a64);
  a47=(a47*a64);
  a34=(a34-a47);
  a02=(a02-a34);
  a34=(a05*a02);
  a47=(a55*a74);
  a79=(a60*a42);
  a48=(a48*a38);
  a24=(a37*a48);
  a24=(a46*a24);
  a24=(a25*a24);
  a79=(a79+a24);
  a47=(a47-a79);
  a79=(a09*a47);
  a34=(a34+a79);
  a79=(a10*a74);
  a24=(a17*a42);
  a48=(a33*a48);
  a48=(a46*a48);
  a48=(a25*a48);
  a24=(a24+a48);
  a79=(a79-a24);
  a24=(a16*a79);
  a34=(a34+a24);
  if (res[0]!=0) res[0][40]=a34;
  a34=(a12*a02);
  a24=(a04*a47);
  a34=(a34+a24);
  a24=(a01*a79);
  a34=(a34+a24);
  if (res[0]!=0) res[0][41]=a34;
  a02=(a18*a02);
  a47=(a08*a47);
  a02=(a02+a47);
  a79=(a53*a79);
  a02=(a02+a79);
  if (res[0]!=0) res[0][42]=a02;
  a06=(a06*a42);
  a11=(a11*a74);
  a02=(a41*a46);
  a02=(a25*a02);
  a39=(a39*a02);
  a11=(a11+a39);
  a06=(a06-a11);
  if (res[0]!=0) res[0][43]=a06;
  a03=(a03*a42);
  a06=(a10*a64);
  a03=(a03-a06);
  a72=(a73*a72);
  a06=(a68*a72);
  a76=(a73*a76);
  a11=(a68*a76);
  a06=(a06-a11);
  a29=(a29*a74);
  a06=(a06+a29);
  a58=(a58*a02);
  a06=(a06+a58);
  a62=(a62*a38);
  a62=(a33*a62);
  a62=(a52*a62);
  a62=(a25*a62);
  a06=(a06+a62);
  a03=(a03-a06);
  if (res[0]!=0) res[0][44]=a03;
  a64=(a55*a64);
  a07=(a07*a42);
  a64=(a64-a07);
  a76=(a20*a76);
  a72=(a20*a72);
  a76=(a76-a72);
  a30=(a30*a74);
  a76=(a76+a30);
  a45=(a45*a02);
  a76=(a76+a45);
  a66=(a66*a38);
  a66=(a37*a66);
  a52=(a52*a66);
  a52=(a25*a52);
  a76=(a76+a52);
  a64=(a64-a76);
  if (res[0]!=0) res[0][45]=a64;
  a64=(a55*a42);
  a60=(a60*a74);
  a41=(a41*a38);
  a37=(a37*a41);
  a37=(a46*a37);
  a37=(a25*a37);
  a60=(a60+a37);
  a64=(a64-a60);
  a77=(a25*a77);
  a60=(a31*a77);
  a64=(a64-a60);
  if (res[0]!=0) res[0][46]=a64;
  a42=(a10*a42);
  a17=(a17*a74);
  a33=(a33*a41);
  a46=(a46*a33);
  a46=(a25*a46);
  a17=(a17+a46);
  a42=(a42-a17);
  a77=(a35*a77);
  a42=(a42-a77);
  if (res[0]!=0) res[0][47]=a42;
  if (res[0]!=0) res[0][48]=a71;
  if (res[0]!=0) res[0][49]=a71;
  if (res[0]!=0) res[0][50]=a71;
  if (res[0]!=0) res[0][51]=a71;
  if (res[0]!=0) res[0][52]=a71;
  if (res[0]!=0) res[0][53]=a71;
  a27=(a27*a26);
  a27=(a25*a27);
  a26=(a31*a27);
  a26=(-a26);
  if (res[0]!=0) res[0][54]=a26;
  a27=(a35*a27);
  a27=(-a27);
  if (res[0]!=0) res[0][55]=a27;
  if (res[0]!=0) res[0][56]=a71;
  if (res[0]!=0) res[0][57]=a71;
  if (res[0]!=0) res[0][58]=a71;
  if (res[0]!=0) res[0][59]=a71;
  if (res[0]!=0) res[0][60]=a71;
  if (res[0]!=0) res[0][61]=a71;
  a73=(a73*a13);
  a31=(a31*a73);
  a31=(-a31);
  if (res[0]!=0) res[0][62]=a31;
  a35=(a35*a73);
  a35=(-a35);
  if (res[0]!=0) res[0][63]=a35;
  a35=(a16*a00);
  if (res[0]!=0) res[0][64]=a35;
  a35=(a01*a00);
  if (res[0]!=0) res[0][65]=a35;
  a35=(a53*a00);
  if (res[0]!=0) res[0][66]=a35;
  a19=(a00*a19);
  if (res[0]!=0) res[0][67]=a19;
  a50=(a00*a50);
  a50=(-a50);
  if (res[0]!=0) res[0][68]=a50;
  if (res[0]!=0) res[0][69]=a71;
  if (res[0]!=0) res[0][70]=a71;
  a00=(2.*a00);
  if (res[0]!=0) res[0][71]=a00;
  if (res[0]!=0) res[0][72]=a71;
  if (res[0]!=0) res[0][73]=a71;
  if (res[0]!=0) res[0][74]=a71;
  if (res[0]!=0) res[0][75]=a71;
  if (res[0]!=0) res[0][76]=a71;
  if (res[0]!=0) res[0][77]=a71;
  if (res[0]!=0) res[0][78]=a71;
  if (res[0]!=0) res[0][79]=a71;
  a00=arg[3]? arg[3][13] : 0;
  a50=(a00*a05);
  a43=(a43*a25);
  a19=(a43*a05);
  a50=(a50+a19);
  a19=(a05*a50);
  a35=(a00*a09);
  a73=(a43*a09);
  a35=(a35+a73);
  a73=(a09*a35);
  a19=(a19+a73);
  a73=(a00*a16);
  a31=(a43*a16);
  a73=(a73+a31);
  a31=(a16*a73);
  a19=(a19+a31);
  if (res[0]!=0) res[0][80]=a19;
  a19=(a12*a50);
  a31=(a04*a35);
  a19=(a19+a31);
  a31=(a01*a73);
  a19=(a19+a31);
  if (res[0]!=0) res[0][81]=a19;
  a50=(a18*a50);
  a35=(a08*a35);
  a50=(a50+a35);
  a73=(a53*a73);
  a50=(a50+a73);
  if (res[0]!=0) res[0][82]=a50;
  a28=(a28*a25);
  a50=(a36*a16);
  a73=(a40*a09);
  a50=(a50-a73);
  a50=(a28*a50);
  if (res[0]!=0) res[0][83]=a50;
  a50=(a40*a05);
  a50=(a28*a50);
  a49=(a49*a25);
  a25=(a49*a16);
  a50=(a50-a25);
  if (res[0]!=0) res[0][84]=a50;
  a50=(a49*a09);
  a25=(a36*a05);
  a25=(a28*a25);
  a50=(a50-a25);
  if (res[0]!=0) res[0][85]=a50;
  a50=(a28*a09);
  if (res[0]!=0) res[0][86]=a50;
  a50=(a28*a16);
  if (res[0]!=0) res[0][87]=a50;
  a50=(a00*a12);
  a25=(a43*a12);
  a50=(a50+a25);
  a25=(a05*a50);
  a73=(a00*a04);
  a35=(a43*a04);
  a73=(a73+a35);
  a35=(a09*a73);
  a25=(a25+a35);
  a35=(a00*a01);
  a19=(a43*a01);
  a35=(a35+a19);
  a19=(a16*a35);
  a25=(a25+a19);
  if (res[0]!=0) res[0][88]=a25;
  a25=(a12*a50);
  a19=(a04*a73);
  a25=(a25+a19);
  a19=(a01*a35);
  a25=(a25+a19);
  if (res[0]!=0) res[0][89]=a25;
  a50=(a18*a50);
  a73=(a08*a73);
  a50=(a50+a73);
  a35=(a53*a35);
  a50=(a50+a35);
  if (res[0]!=0) res[0][90]=a50;
  a50=(a36*a01);
  a35=(a40*a04);
  a50=(a50-a35);
  a50=(a28*a50);
  if (res[0]!=0) res[0][91]=a50;
  a50=(a40*a12);
  a50=(a28*a50);
  a35=(a49*a01);
  a50=(a50-a35);
  if (res[0]!=0) res[0][92]=a50;
  a50=(a49*a04);
  a35=(a36*a12);
  a35=(a28*a35);
  a50=(a50-a35);
  if (res[0]!=0) res[0][93]=a50;
  a50=(a28*a04);
  if (res[0]!=0) res[0][94]=a50;
  a50=(a28*a01);
  if (res[0]!=0) res[0][95]=a50;
  a50=(a00*a18);
  a35=(a43*a18);
  a50=(a50+a35);
  a35=(a05*a50);
  a73=(a00*a08);
  a25=(a43*a08);
  a73=(a73+a25);
  a25=(a09*a73);
  a35=(a35+a25);
  a00=(a00*a53);
  a43=(a43*a53);
  a00=(a00+a43);
  a43=(a16*a00);
  a35=(a35+a43);
  if (res[0]!=0) res[0][96]=a35;
  a35=(a12*a50);
  a43=(a04*a73);
  a35=(a35+a43);
  a43=(a01*a00);
  a35=(a35+a43);
  if (res[0]!=0) res[0][97]=a35;
  a50=(a18*a50);
  a73=(a08*a73);
  a50=(a50+a73);
  a00=(a53*a00);
  a50=(a50+a00);
  if (res[0]!=0) res[0][98]=a50;
  a50=(a36*a53);
  a00=(a40*a08);
  a50=(a50-a00);
  a50=(a28*a50);
  if (res[0]!=0) res[0][99]=a50;
  a40=(a40*a18);
  a40=(a28*a40);
  a50=(a49*a53);
  a40=(a40-a50);
  if (res[0]!=0) res[0][100]=a40;
  a49=(a49*a08);
  a36=(a36*a18);
  a36=(a28*a36);
  a49=(a49-a36);
  if (res[0]!=0) res[0][101]=a49;
  a49=(a28*a08);
  if (res[0]!=0) res[0][102]=a49;
  a28=(a28*a53);
  if (res[0]!=0) res[0][103]=a28;
  a05=(a05*a15);
  a09=(a09*a55);
  a05=(a05+a09);
  a16=(a16*a10);
  a05=(a05+a16);
  if (res[0]!=0) res[0][104]=a05;
  a12=(a12*a15);
  a04=(a04*a55);
  a12=(a12+a04);
  a01=(a01*a10);
  a12=(a12+a01);
  if (res[0]!=0) res[0][105]=a12;
  a18=(a18*a15);
  a08=(a08*a55);
  a18=(a18+a08);
  a53=(a53*a10);
  a18=(a18+a53);
  if (res[0]!=0) res[0][106]=a18;
  if (res[0]!=0) res[0][107]=a71;
  if (res[0]!=0) res[0][108]=a71;
  if (res[0]!=0) res[0][109]=a71;
  if (res[0]!=0) res[0][110]=a71;
  if (res[0]!=0) res[0][111]=a71;
  if (res[0]!=0) res[0][112]=a71;
  if (res[0]!=0) res[0][113]=a71;
  if (res[0]!=0) res[0][114]=a71;
  if (res[0]!=0) res[0][115]=a71;
  a18=(-a68);
  if (res[0]!=0) res[0][116]=a18;
  if (res[0]!=0) res[0][117]=a20;
  if (res[0]!=0) res[0][118]=a71;
  if (res[0]!=0) res[0][119]=a71;
  if (res[0]!=0) res[0][120]=a71;
  if (res[0]!=0) res[0][121]=a71;
  if (res[0]!=0) res[0][122]=a71;
  if (res[0]!=0) res[0][123]=a71;
  if (res[0]!=0) res[0][124]=a68;
  a20=(-a20);
  if (res[0]!=0) res[0][125]=a20;
  if (res[0]!=0) res[0][126]=a71;
  if (res[0]!=0) res[0][127]=a71;
  return 0;
}

CASADI_SYMBOL_EXPORT int force_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f17(arg, res, iw, w, mem);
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
    case 1: return casadi_s9;
    case 2: return casadi_s12;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* force_jac_p_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s14;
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

/* exp_forcing:(t,b[24],p[16],u[3])->(f[2],df_db[2x24],df_du[2x3]) */
static int casadi_f18(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37;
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
  a16=(a11*a16);
  a04=(a04+a16);
  a16=4.4675469440295157e-01;
  a19=arg[1]? arg[1][23] : 0;
  a19=(a16*a19);
  a19=(a19*a13);
  a20=casadi_sq(a12);
  a19=(a19*a20);
  a19=(a19*a14);
  a04=(a04+a19);
  a19=-6.1496028714886497e-01;
  a19=(a19*a12);
  a19=(a19*a13);
  a19=(a19*a14);
  a12=arg[2]? arg[2][10] : 0;
  a21=(a01*a12);
  a22=arg[2]? arg[2][11] : 0;
  a23=(a05*a22);
  a21=(a21+a23);
  a23=arg[2]? arg[2][12] : 0;
  a24=(a08*a23);
  a21=(a21+a24);
  a21=(a19*a21);
  a04=(a04+a21);
  a21=(a16*a13);
  a24=arg[1]? arg[1][15] : 0;
  a24=(a21*a24);
  a25=arg[1]? arg[1][16] : 0;
  a26=(a24*a25);
  a26=(a26*a20);
  a26=(a26*a14);
  a04=(a04+a26);
  a04=(-a04);
  if (res[0]!=0) res[0][0]=a04;
  a04=arg[1]? arg[1][5] : 0;
  a26=(a00*a04);
  a27=(a26*a03);
  a28=arg[1]? arg[1][8] : 0;
  a29=(a00*a28);
  a30=(a29*a07);
  a27=(a27+a30);
  a30=arg[1]? arg[1][11] : 0;
  a31=(a00*a30);
  a32=(a31*a10);
  a27=(a27+a32);
  a32=arg[2]? arg[2][8] : 0;
  a32=(a00*a32);
  a33=0.;
  a34=arg[0]? arg[0][0] : 0;
  a35=arg[2]? arg[2][9] : 0;
  a34=(a34-a35);
  a35=(a33<a34);
  a36=1.;
  a36=(a35?a36:0);
  a35=(!a35);
  a34=(a34<a33);
  a34=(!a34);
  a37=5.0000000000000000e-01;
  a34=(a34?a37:0);
  a35=(a35?a34:0);
  a36=(a36+a35);
  a32=(a32*a36);
  a27=(a27+a32);
  a32=(a04*a15);
  a36=(a28*a17);
  a32=(a32+a36);
  a36=(a30*a18);
  a32=(a32+a36);
  a32=(a11*a32);
  a27=(a27+a32);
  a32=(a04*a12);
  a36=(a28*a22);
  a32=(a32+a36);
  a36=(a30*a23);
  a32=(a32+a36);
  a32=(a19*a32);
  a27=(a27+a32);
  a32=-4.4675469440295157e-01;
  a36=arg[1]? arg[1][22] : 0;
  a36=(a32*a36);
  a36=(a36*a13);
  a36=(a36*a20);
  a36=(a36*a14);
  a27=(a27+a36);
  a36=arg[1]? arg[1][17] : 0;
  a35=(a24*a36);
  a35=(a35*a20);
  a35=(a35*a14);
  a27=(a27+a35);
  a27=(-a27);
  if (res[0]!=0) res[0][1]=a27;
  if (res[1]!=0) res[1][0]=a33;
  if (res[1]!=0) res[1][1]=a33;
  if (res[1]!=0) res[1][2]=a33;
  if (res[1]!=0) res[1][3]=a33;
  if (res[1]!=0) res[1][4]=a33;
  if (res[1]!=0) res[1][5]=a33;
  if (res[1]!=0) res[1][6]=a33;
  if (res[1]!=0) res[1][7]=a33;
  a12=(a12*a19);
  a15=(a15*a11);
  a12=(a12+a15);
  a03=(a00*a03);
  a12=(a12+a03);
  a12=(-a12);
  if (res[1]!=0) res[1][8]=a12;
  if (res[1]!=0) res[1][9]=a33;
  if (res[1]!=0) res[1][10]=a33;
  if (res[1]!=0) res[1][11]=a12;
  if (res[1]!=0) res[1][12]=a33;
  if (res[1]!=0) res[1][13]=a33;
  a22=(a22*a19);
  a17=(a17*a11);
  a22=(a22+a17);
  a07=(a00*a07);
  a22=(a22+a07);
  a22=(-a22);
  if (res[1]!=0) res[1][14]=a22;
  if (res[1]!=0) res[1][15]=a33;
  if (res[1]!=0) res[1][16]=a33;
  if (res[1]!=0) res[1][17]=a22;
  if (res[1]!=0) res[1][18]=a33;
  if (res[1]!=0) res[1][19]=a33;
  a23=(a23*a19);
  a18=(a18*a11);
  a23=(a23+a18);
  a00=(a00*a10);
  a23=(a23+a00);
  a23=(-a23);
  if (res[1]!=0) res[1][20]=a23;
  if (res[1]!=0) res[1][21]=a33;
  if (res[1]!=0) res[1][22]=a33;
  if (res[1]!=0) res[1][23]=a23;
  if (res[1]!=0) res[1][24]=a33;
  if (res[1]!=0) res[1][25]=a33;
  if (res[1]!=0) res[1][26]=a33;
  if (res[1]!=0) res[1][27]=a33;
  if (res[1]!=0) res[1][28]=a33;
  if (res[1]!=0) res[1][29]=a33;
  a20=(a20*a14);
  a25=(a25*a20);
  a25=(a21*a25);
  a25=(-a25);
  if (res[1]!=0) res[1][30]=a25;
  a36=(a36*a20);
  a21=(a21*a36);
  a21=(-a21);
  if (res[1]!=0) res[1][31]=a21;
  a24=(a24*a20);
  a24=(-a24);
  if (res[1]!=0) res[1][32]=a24;
  if (res[1]!=0) res[1][33]=a33;
  if (res[1]!=0) res[1][34]=a33;
  if (res[1]!=0) res[1][35]=a24;
  a01=(a01*a11);
  a01=(-a01);
  if (res[1]!=0) res[1][36]=a01;
  a04=(a04*a11);
  a04=(-a04);
  if (res[1]!=0) res[1][37]=a04;
  a05=(a05*a11);
  a05=(-a05);
  if (res[1]!=0) res[1][38]=a05;
  a28=(a28*a11);
  a28=(-a28);
  if (res[1]!=0) res[1][39]=a28;
  a08=(a08*a11);
  a08=(-a08);
  if (res[1]!=0) res[1][40]=a08;
  a30=(a30*a11);
  a30=(-a30);
  if (res[1]!=0) res[1][41]=a30;
  if (res[1]!=0) res[1][42]=a33;
  if (res[1]!=0) res[1][43]=a33;
  if (res[1]!=0) res[1][44]=a33;
  a13=(a13*a20);
  a32=(a32*a13);
  a32=(-a32);
  if (res[1]!=0) res[1][45]=a32;
  a16=(a16*a13);
  a16=(-a16);
  if (res[1]!=0) res[1][46]=a16;
  if (res[1]!=0) res[1][47]=a33;
  a02=(-a02);
  if (res[2]!=0) res[2][0]=a02;
  a26=(-a26);
  if (res[2]!=0) res[2][1]=a26;
  a06=(-a06);
  if (res[2]!=0) res[2][2]=a06;
  a29=(-a29);
  if (res[2]!=0) res[2][3]=a29;
  a09=(-a09);
  if (res[2]!=0) res[2][4]=a09;
  a31=(-a31);
  if (res[2]!=0) res[2][5]=a31;
  return 0;
}

CASADI_SYMBOL_EXPORT int exp_forcing(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f18(arg, res, iw, w, mem);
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
    case 1: return casadi_s15;
    case 2: return casadi_s16;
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

/* exp_out_jac:(t,q[2],qd[2],qdd[2],b[24],p[16],u[3])->(dy_dq[9x2],dy_dqd[9x2],dy_dqdd[9x2],dy_dp[9x16]) */
static int casadi_f19(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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
  casadi_real a156, a157, a158, a159, a160, a161, a162;
  a000=arg[4]? arg[4][3] : 0;
  a001=arg[4]? arg[4][16] : 0;
  a002=arg[5]? arg[5][1] : 0;
  a003=casadi_sq(a002);
  a004=arg[5]? arg[5][2] : 0;
  a005=casadi_sq(a004);
  a006=(a003-a005);
  a007=arg[4]? arg[4][15] : 0;
  a008=arg[5]? arg[5][5] : 0;
  a009=6.1496028714886497e-01;
  a010=arg[5]? arg[5][0] : 0;
  a011=(a009*a010);
  a012=(a008*a011);
  a013=(a007*a012);
  a013=(a006*a013);
  a014=(a001*a013);
  a015=-6.1496028714886497e-01;
  a016=(a015*a010);
  a017=arg[4]? arg[4][23] : 0;
  a018=(a016*a017);
  a019=(a008*a018);
  a019=(a006*a019);
  a014=(a014+a019);
  a019=(a000*a014);
  a020=arg[4]? arg[4][4] : 0;
  a021=arg[4]? arg[4][17] : 0;
  a022=(a008*a016);
  a023=(a021*a022);
  a023=(a006*a023);
  a024=(a021*a023);
  a013=(a007*a013);
  a024=(a024-a013);
  a013=(a020*a024);
  a019=(a019+a013);
  a013=arg[4]? arg[4][5] : 0;
  a025=arg[4]? arg[4][21] : 0;
  a026=(a011*a025);
  a027=(a008*a026);
  a027=(a006*a027);
  a023=(a001*a023);
  a027=(a027-a023);
  a023=(a013*a027);
  a019=(a019+a023);
  if (res[0]!=0) res[0][0]=a019;
  a019=arg[4]? arg[4][6] : 0;
  a023=(a019*a014);
  a028=arg[4]? arg[4][7] : 0;
  a029=(a028*a024);
  a023=(a023+a029);
  a029=arg[4]? arg[4][8] : 0;
  a030=(a029*a027);
  a023=(a023+a030);
  if (res[0]!=0) res[0][1]=a023;
  a023=arg[4]? arg[4][9] : 0;
  a014=(a023*a014);
  a030=arg[4]? arg[4][10] : 0;
  a024=(a030*a024);
  a014=(a014+a024);
  a024=arg[4]? arg[4][11] : 0;
  a027=(a024*a027);
  a014=(a014+a027);
  if (res[0]!=0) res[0][2]=a014;
  a014=7.8539816339744828e-01;
  a027=(a014*a010);
  a031=(a027*a008);
  a032=arg[1]? arg[1][0] : 0;
  a033=(2.*a032);
  a034=(a031*a033);
  a034=(a006*a034);
  a035=(a025*a034);
  a036=(a031*a001);
  a037=(a036*a033);
  a037=(a006*a037);
  a038=casadi_sq(a010);
  a039=4.4675469440295157e-01;
  a040=(a039*a008);
  a041=(a007*a040);
  a041=(a038*a041);
  a041=(a006*a041);
  a037=(a037+a041);
  a042=arg[1]? arg[1][1] : 0;
  a043=(a042*a027);
  a043=(a008*a043);
  a044=(a021*a043);
  a044=(a006*a044);
  a037=(a037+a044);
  a044=(a021*a037);
  a035=(a035+a044);
  a043=(a001*a043);
  a043=(a006*a043);
  a044=(a001*a043);
  a035=(a035-a044);
  a044=(2.*a007);
  a045=arg[2]? arg[2][0] : 0;
  a046=(a045*a027);
  a046=(a008*a046);
  a046=(a006*a046);
  a047=(a044*a046);
  a035=(a035+a047);
  a047=-2.;
  a048=arg[6]? arg[6][0] : 0;
  a049=(a013*a048);
  a050=arg[6]? arg[6][1] : 0;
  a051=(a029*a050);
  a049=(a049+a051);
  a051=arg[6]? arg[6][2] : 0;
  a052=(a024*a051);
  a049=(a049+a052);
  a052=(a047*a049);
  a035=(a035+a052);
  a052=0.;
  a053=arg[0]? arg[0][0] : 0;
  a054=arg[5]? arg[5][9] : 0;
  a053=(a053-a054);
  a054=(a052<a053);
  a055=1.;
  a055=(a054?a055:0);
  a054=(!a054);
  a053=(a053<a052);
  a053=(!a053);
  a056=5.0000000000000000e-01;
  a053=(a053?a056:0);
  a054=(a054?a053:0);
  a055=(a055+a054);
  a054=arg[5]? arg[5][8] : 0;
  a053=(a047*a054);
  a053=(a055*a053);
  a035=(a035+a053);
  a053=(a031*a006);
  a056=arg[3]? arg[3][1] : 0;
  a057=(a053*a056);
  a035=(a035+a057);
  a057=(a016*a008);
  a058=(a057*a006);
  a059=arg[5]? arg[5][10] : 0;
  a060=(a013*a059);
  a061=arg[5]? arg[5][11] : 0;
  a062=(a029*a061);
  a063=(a060+a062);
  a064=arg[5]? arg[5][12] : 0;
  a065=(a024*a064);
  a063=(a063+a065);
  a066=(a058*a063);
  a035=(a035+a066);
  a066=arg[4]? arg[4][18] : 0;
  a067=(a013*a066);
  a068=arg[4]? arg[4][19] : 0;
  a069=(a029*a068);
  a067=(a067+a069);
  a069=arg[4]? arg[4][20] : 0;
  a070=(a024*a069);
  a067=(a067+a070);
  a070=(a006*a012);
  a071=(a067*a070);
  a035=(a035+a071);
  a071=-4.4675469440295157e-01;
  a072=arg[4]? arg[4][22] : 0;
  a073=(a071*a072);
  a074=(a008*a073);
  a074=(a038*a074);
  a074=(a006*a074);
  a035=(a035+a074);
  a074=(a000*a035);
  a075=(a072*a034);
  a043=(a007*a043);
  a075=(a075+a043);
  a043=(a001*a040);
  a043=(a038*a043);
  a043=(a006*a043);
  a076=(a021*a043);
  a075=(a075-a076);
  a076=(2.*a001);
  a077=(a076*a046);
  a075=(a075+a077);
  a077=-7.8539816339744828e-01;
  a078=(a077*a010);
  a079=(a078*a072);
  a080=(a079*a008);
  a033=(a080*a033);
  a033=(a006*a033);
  a075=(a075+a033);
  a033=(a071*a025);
  a081=(a008*a033);
  a081=(a038*a081);
  a081=(a006*a081);
  a075=(a075+a081);
  a082=(a078*a017);
  a083=(a042*a082);
  a083=(a008*a083);
  a083=(a006*a083);
  a075=(a075+a083);
  a083=-1.5707963267948966e+00;
  a084=(a083*a010);
  a085=(a045*a084);
  a085=(a008*a085);
  a086=(a001*a085);
  a086=(a006*a086);
  a075=(a075+a086);
  a086=(a020*a075);
  a074=(a074+a086);
  a034=(a017*a034);
  a043=(a001*a043);
  a034=(a034+a043);
  a037=(a007*a037);
  a034=(a034-a037);
  a037=(2.*a021);
  a046=(a037*a046);
  a034=(a034+a046);
  a046=(a000*a048);
  a043=(a019*a050);
  a046=(a046+a043);
  a043=(a023*a051);
  a046=(a046+a043);
  a043=(2.*a046);
  a034=(a034+a043);
  a043=(a000*a059);
  a086=(a019*a061);
  a087=(a043+a086);
  a088=(a023*a064);
  a087=(a087+a088);
  a089=(a058*a087);
  a034=(a034-a089);
  a090=(a000*a066);
  a091=(a019*a068);
  a090=(a090+a091);
  a091=(a023*a069);
  a090=(a090+a091);
  a091=(a006*a022);
  a092=(a090*a091);
  a034=(a034+a092);
  a092=(a042*a079);
  a092=(a008*a092);
  a092=(a006*a092);
  a034=(a034+a092);
  a092=arg[2]? arg[2][1] : 0;
  a093=(a092*a084);
  a093=(a008*a093);
  a094=(a001*a093);
  a094=(a006*a094);
  a034=(a034+a094);
  a094=(a013*a034);
  a074=(a074+a094);
  if (res[0]!=0) res[0][3]=a074;
  a074=(a019*a035);
  a094=(a028*a075);
  a074=(a074+a094);
  a094=(a029*a034);
  a074=(a074+a094);
  if (res[0]!=0) res[0][4]=a074;
  a035=(a023*a035);
  a075=(a030*a075);
  a035=(a035+a075);
  a034=(a024*a034);
  a035=(a035+a034);
  if (res[0]!=0) res[0][5]=a035;
  a035=(2.*a020);
  if (res[0]!=0) res[0][6]=a035;
  a035=(2.*a028);
  if (res[0]!=0) res[0][7]=a035;
  a035=(2.*a030);
  if (res[0]!=0) res[0][8]=a035;
  a035=(a011*a072);
  a034=(a008*a035);
  a034=(a006*a034);
  a022=(a007*a022);
  a022=(a006*a022);
  a075=(a021*a022);
  a034=(a034-a075);
  a075=(a000*a034);
  a012=(a001*a012);
  a012=(a006*a012);
  a074=(a021*a012);
  a094=(a016*a025);
  a095=(a008*a094);
  a095=(a006*a095);
  a074=(a074+a095);
  a095=(a020*a074);
  a075=(a075+a095);
  a022=(a007*a022);
  a012=(a001*a012);
  a022=(a022-a012);
  a012=(a013*a022);
  a075=(a075+a012);
  if (res[0]!=0) res[0][9]=a075;
  a075=(a019*a034);
  a012=(a028*a074);
  a075=(a075+a012);
  a012=(a029*a022);
  a075=(a075+a012);
  if (res[0]!=0) res[0][10]=a075;
  a034=(a023*a034);
  a074=(a030*a074);
  a034=(a034+a074);
  a022=(a024*a022);
  a034=(a034+a022);
  if (res[0]!=0) res[0][11]=a034;
  a034=(2.*a042);
  a022=(a031*a034);
  a022=(a006*a022);
  a074=(a025*a022);
  a075=(a027*a032);
  a012=(a008*a075);
  a095=(a021*a012);
  a095=(a006*a095);
  a096=(a021*a095);
  a074=(a074+a096);
  a096=(a031*a021);
  a097=(a096*a034);
  a097=(a006*a097);
  a097=(a097+a041);
  a041=(a001*a012);
  a041=(a006*a041);
  a097=(a097+a041);
  a041=(a001*a097);
  a074=(a074-a041);
  a041=(a092*a027);
  a041=(a008*a041);
  a041=(a006*a041);
  a098=(a044*a041);
  a074=(a074+a098);
  a048=(a020*a048);
  a050=(a028*a050);
  a048=(a048+a050);
  a051=(a030*a051);
  a048=(a048+a051);
  a051=(2.*a048);
  a074=(a074+a051);
  a051=arg[3]? arg[3][0] : 0;
  a050=(a053*a051);
  a074=(a074-a050);
  a059=(a020*a059);
  a061=(a028*a061);
  a050=(a059+a061);
  a064=(a030*a064);
  a050=(a050+a064);
  a098=(a058*a050);
  a074=(a074-a098);
  a066=(a020*a066);
  a068=(a028*a068);
  a066=(a066+a068);
  a069=(a030*a069);
  a066=(a066+a069);
  a091=(a066*a091);
  a074=(a074+a091);
  a091=(a071*a017);
  a069=(a008*a091);
  a069=(a038*a069);
  a069=(a006*a069);
  a074=(a074+a069);
  a069=(a000*a074);
  a068=(a072*a022);
  a097=(a007*a097);
  a068=(a068+a097);
  a097=(a021*a040);
  a097=(a038*a097);
  a097=(a006*a097);
  a098=(a021*a097);
  a068=(a068-a098);
  a098=(a076*a041);
  a068=(a068+a098);
  a046=(a047*a046);
  a068=(a068+a046);
  a068=(a068+a089);
  a089=(a090*a070);
  a068=(a068+a089);
  a089=(a082*a032);
  a046=(a008*a089);
  a046=(a006*a046);
  a068=(a068+a046);
  a085=(a021*a085);
  a085=(a006*a085);
  a068=(a068+a085);
  a085=(a020*a068);
  a069=(a069+a085);
  a022=(a017*a022);
  a097=(a001*a097);
  a022=(a022+a097);
  a095=(a007*a095);
  a022=(a022-a095);
  a041=(a037*a041);
  a022=(a022+a041);
  a041=(a082*a008);
  a034=(a041*a034);
  a034=(a006*a034);
  a022=(a022+a034);
  a022=(a022+a081);
  a081=(a079*a032);
  a034=(a008*a081);
  a034=(a006*a034);
  a022=(a022+a034);
  a093=(a021*a093);
  a093=(a006*a093);
  a022=(a022+a093);
  a093=(a013*a022);
  a069=(a069+a093);
  if (res[0]!=0) res[0][12]=a069;
  a069=(a019*a074);
  a093=(a028*a068);
  a069=(a069+a093);
  a093=(a029*a022);
  a069=(a069+a093);
  if (res[0]!=0) res[0][13]=a069;
  a074=(a023*a074);
  a068=(a030*a068);
  a074=(a074+a068);
  a022=(a024*a022);
  a074=(a074+a022);
  if (res[0]!=0) res[0][14]=a074;
  a074=(2.*a013);
  if (res[0]!=0) res[0][15]=a074;
  a074=(2.*a029);
  if (res[0]!=0) res[0][16]=a074;
  a074=(2.*a024);
  if (res[0]!=0) res[0][17]=a074;
  a074=-1.2299205742977299e+00;
  a022=(a074*a010);
  a068=(a008*a022);
  a069=(a021*a068);
  a069=(a006*a069);
  a093=(a000*a069);
  a034=1.2299205742977299e+00;
  a095=(a034*a010);
  a097=(a008*a095);
  a085=(a007*a097);
  a085=(a006*a085);
  a046=(a013*a085);
  a093=(a093+a046);
  if (res[1]!=0) res[1][0]=a093;
  a093=(a019*a069);
  a046=(a029*a085);
  a093=(a093+a046);
  if (res[1]!=0) res[1][1]=a093;
  a069=(a023*a069);
  a085=(a024*a085);
  a069=(a069+a085);
  if (res[1]!=0) res[1][2]=a069;
  a012=(a006*a012);
  a069=(a044*a012);
  a085=(a000*a069);
  a093=(a076*a012);
  a046=-8.9350938880590314e-01;
  a098=(a046*a008);
  a098=(a007*a098);
  a098=(a038*a098);
  a098=(a006*a098);
  a093=(a093+a098);
  a099=(a084*a032);
  a100=(a008*a099);
  a100=(a001*a100);
  a100=(a006*a100);
  a093=(a093+a100);
  a084=(a084*a042);
  a101=(a008*a084);
  a101=(a021*a101);
  a101=(a006*a101);
  a093=(a093+a101);
  a102=(a020*a093);
  a085=(a085+a102);
  a012=(a037*a012);
  a102=(a013*a012);
  a085=(a085+a102);
  if (res[1]!=0) res[1][3]=a085;
  a085=(a019*a069);
  a102=(a028*a093);
  a085=(a085+a102);
  a102=(a029*a012);
  a085=(a085+a102);
  if (res[1]!=0) res[1][4]=a085;
  a069=(a023*a069);
  a093=(a030*a093);
  a069=(a069+a093);
  a012=(a024*a012);
  a069=(a069+a012);
  if (res[1]!=0) res[1][5]=a069;
  if (res[1]!=0) res[1][6]=a052;
  if (res[1]!=0) res[1][7]=a052;
  if (res[1]!=0) res[1][8]=a052;
  a097=(a001*a097);
  a097=(a006*a097);
  a069=(a000*a097);
  a068=(a007*a068);
  a068=(a006*a068);
  a012=(a020*a068);
  a069=(a069+a012);
  if (res[1]!=0) res[1][9]=a069;
  a069=(a019*a097);
  a012=(a028*a068);
  a069=(a069+a012);
  if (res[1]!=0) res[1][10]=a069;
  a097=(a023*a097);
  a068=(a030*a068);
  a097=(a097+a068);
  if (res[1]!=0) res[1][11]=a097;
  a097=(a027*a042);
  a068=(a008*a097);
  a068=(a006*a068);
  a069=(a044*a068);
  a012=(a000*a069);
  a093=(a076*a068);
  a085=(a020*a093);
  a012=(a012+a085);
  a068=(a037*a068);
  a068=(a068+a098);
  a068=(a068+a100);
  a068=(a068+a101);
  a101=(a013*a068);
  a012=(a012+a101);
  if (res[1]!=0) res[1][12]=a012;
  a012=(a019*a069);
  a101=(a028*a093);
  a012=(a012+a101);
  a101=(a029*a068);
  a012=(a012+a101);
  if (res[1]!=0) res[1][13]=a012;
  a069=(a023*a069);
  a093=(a030*a093);
  a069=(a069+a093);
  a068=(a024*a068);
  a069=(a069+a068);
  if (res[1]!=0) res[1][14]=a069;
  if (res[1]!=0) res[1][15]=a052;
  if (res[1]!=0) res[1][16]=a052;
  if (res[1]!=0) res[1][17]=a052;
  a069=(a020*a070);
  if (res[2]!=0) res[2][0]=a069;
  a069=(a028*a070);
  if (res[2]!=0) res[2][1]=a069;
  a069=(a030*a070);
  if (res[2]!=0) res[2][2]=a069;
  a040=(a038*a040);
  a040=(a006*a040);
  a069=(a013*a040);
  a068=(a053*a042);
  a093=(a000*a068);
  a069=(a069-a093);
  if (res[2]!=0) res[2][3]=a069;
  a069=(a029*a040);
  a093=(a019*a068);
  a069=(a069-a093);
  if (res[2]!=0) res[2][4]=a069;
  a040=(a024*a040);
  a068=(a023*a068);
  a040=(a040-a068);
  if (res[2]!=0) res[2][5]=a040;
  if (res[2]!=0) res[2][6]=a052;
  if (res[2]!=0) res[2][7]=a052;
  if (res[2]!=0) res[2][8]=a052;
  a040=(a013*a070);
  if (res[2]!=0) res[2][9]=a040;
  a040=(a029*a070);
  if (res[2]!=0) res[2][10]=a040;
  a070=(a024*a070);
  if (res[2]!=0) res[2][11]=a070;
  a053=(a053*a032);
  a070=(a000*a053);
  a040=(a071*a008);
  a040=(a038*a040);
  a040=(a006*a040);
  a068=(a020*a040);
  a070=(a070+a068);
  if (res[2]!=0) res[2][12]=a070;
  a070=(a019*a053);
  a068=(a028*a040);
  a070=(a070+a068);
  if (res[2]!=0) res[2][13]=a070;
  a053=(a023*a053);
  a040=(a030*a040);
  a053=(a053+a040);
  if (res[2]!=0) res[2][14]=a053;
  if (res[2]!=0) res[2][15]=a052;
  if (res[2]!=0) res[2][16]=a052;
  if (res[2]!=0) res[2][17]=a052;
  a053=-3.9269908169872414e-01;
  a040=(a053*a008);
  a070=(a040*a001);
  a068=(2.*a010);
  a069=(a070*a068);
  a069=(a006*a069);
  a093=(a009*a032);
  a093=(a008*a093);
  a012=(a007*a093);
  a012=(a006*a012);
  a069=(a069+a012);
  a012=(a001*a069);
  a101=(a014*a008);
  a100=(a006*a101);
  a098=(a090*a100);
  a012=(a012+a098);
  a098=3.9269908169872414e-01;
  a085=(a098*a008);
  a102=(a085*a021);
  a103=(a102*a068);
  a103=(a006*a103);
  a104=(a015*a042);
  a104=(a008*a104);
  a105=(a007*a104);
  a105=(a006*a105);
  a103=(a103+a105);
  a105=(a021*a103);
  a012=(a012-a105);
  a105=(a077*a008);
  a105=(a006*a105);
  a106=(a087*a105);
  a012=(a012+a106);
  a106=(a009*a072);
  a106=(a042*a106);
  a106=(a008*a106);
  a106=(a006*a106);
  a012=(a012+a106);
  a106=(a034*a092);
  a106=(a008*a106);
  a106=(a001*a106);
  a106=(a006*a106);
  a012=(a012+a106);
  a106=(a015*a017);
  a106=(a032*a106);
  a106=(a008*a106);
  a106=(a006*a106);
  a012=(a012+a106);
  a106=(a074*a045);
  a106=(a008*a106);
  a106=(a021*a106);
  a106=(a006*a106);
  a012=(a012+a106);
  a106=(a000*a012);
  a107=(a009*a042);
  a107=(a008*a107);
  a108=(a001*a107);
  a108=(a006*a108);
  a109=(a015*a032);
  a109=(a008*a109);
  a110=(a021*a109);
  a110=(a006*a110);
  a108=(a108+a110);
  a110=(a021*a108);
  a111=(a066*a100);
  a110=(a110+a111);
  a069=(a007*a069);
  a110=(a110-a069);
  a069=(a050*a105);
  a110=(a110+a069);
  a069=(a098*a017);
  a111=(a069*a008);
  a112=(a111*a068);
  a112=(a006*a112);
  a110=(a110+a112);
  a112=(a009*a051);
  a112=(a008*a112);
  a112=(a006*a112);
  a110=(a110+a112);
  a112=(a015*a025);
  a112=(a042*a112);
  a112=(a008*a112);
  a112=(a006*a112);
  a110=(a110+a112);
  a074=(a074*a092);
  a074=(a008*a074);
  a074=(a007*a074);
  a074=(a006*a074);
  a110=(a110+a074);
  a074=(a020*a110);
  a106=(a106+a074);
  a103=(a007*a103);
  a074=(a067*a100);
  a103=(a103+a074);
  a108=(a001*a108);
  a103=(a103-a108);
  a105=(a063*a105);
  a103=(a103+a105);
  a105=(a053*a072);
  a108=(a105*a008);
  a074=(a108*a068);
  a074=(a006*a074);
  a103=(a103+a074);
  a074=(a009*a056);
  a074=(a008*a074);
  a074=(a006*a074);
  a103=(a103+a074);
  a009=(a009*a025);
  a009=(a032*a009);
  a009=(a008*a009);
  a009=(a006*a009);
  a103=(a103+a009);
  a034=(a034*a045);
  a034=(a008*a034);
  a034=(a007*a034);
  a034=(a006*a034);
  a103=(a103+a034);
  a034=(a013*a103);
  a106=(a106+a034);
  if (res[3]!=0) res[3][0]=a106;
  a106=(a019*a012);
  a034=(a028*a110);
  a106=(a106+a034);
  a034=(a029*a103);
  a106=(a106+a034);
  if (res[3]!=0) res[3][1]=a106;
  a012=(a023*a012);
  a110=(a030*a110);
  a012=(a012+a110);
  a103=(a024*a103);
  a012=(a012+a103);
  if (res[3]!=0) res[3][2]=a012;
  a012=casadi_sq(a003);
  a103=casadi_sq(a005);
  a012=(a012-a103);
  a103=9.8174770424681035e-02;
  a110=(a103*a008);
  a110=(a012*a110);
  a106=(a025*a110);
  a034=2.6179938779914941e-01;
  a009=(a034*a008);
  a074=(a010*a068);
  a074=(a038+a074);
  a112=(a009*a074);
  a112=(a006*a112);
  a113=casadi_sq(a032);
  a114=(a113*a101);
  a114=(a006*a114);
  a112=(a112+a114);
  a114=casadi_sq(a042);
  a115=(a114*a101);
  a115=(a006*a115);
  a112=(a112+a115);
  a115=(a025*a112);
  a106=(a106+a115);
  a115=(a001*a101);
  a115=(a113*a115);
  a115=(a006*a115);
  a116=(a039*a032);
  a117=(a116*a008);
  a118=(a117*a007);
  a119=(a118*a068);
  a119=(a006*a119);
  a115=(a115+a119);
  a119=(a014*a032);
  a120=(a042*a119);
  a120=(a008*a120);
  a121=(a021*a120);
  a121=(a006*a121);
  a115=(a115+a121);
  a121=(a021*a115);
  a106=(a106+a121);
  a101=(a021*a101);
  a101=(a114*a101);
  a101=(a006*a101);
  a121=(a039*a042);
  a122=(a121*a008);
  a123=(a122*a007);
  a124=(a123*a068);
  a124=(a006*a124);
  a101=(a101+a124);
  a120=(a001*a120);
  a120=(a006*a120);
  a101=(a101+a120);
  a120=(a001*a101);
  a106=(a106-a120);
  a119=(a045*a119);
  a119=(a008*a119);
  a119=(a006*a119);
  a014=(a014*a042);
  a014=(a092*a014);
  a014=(a008*a014);
  a014=(a006*a014);
  a119=(a119+a014);
  a014=(a044*a119);
  a106=(a106+a014);
  a014=-2.6179938779914941e-01;
  a014=(a014*a025);
  a120=(a014*a008);
  a124=(a120*a074);
  a124=(a006*a124);
  a106=(a106+a124);
  a124=(a032*a056);
  a125=(a042*a051);
  a124=(a124-a125);
  a100=(a124*a100);
  a106=(a106+a100);
  a060=(a060*a032);
  a062=(a062*a032);
  a060=(a060+a062);
  a065=(a065*a032);
  a060=(a060+a065);
  a059=(a059*a042);
  a060=(a060-a059);
  a061=(a061*a042);
  a060=(a060-a061);
  a064=(a064*a042);
  a060=(a060-a064);
  a015=(a015*a008);
  a015=(a006*a015);
  a064=(a060*a015);
  a106=(a106+a064);
  a093=(a006*a093);
  a093=(a067*a093);
  a106=(a106+a093);
  a104=(a006*a104);
  a104=(a066*a104);
  a106=(a106+a104);
  a073=(a073*a032);
  a104=(a073*a008);
  a093=(a104*a068);
  a093=(a006*a093);
  a106=(a106+a093);
  a091=(a091*a042);
  a093=(a091*a008);
  a064=(a093*a068);
  a064=(a006*a064);
  a106=(a106+a064);
  a064=(a000*a106);
  a061=4.9087385212340517e-02;
  a059=(a061*a008);
  a059=(a012*a059);
  a065=(a072*a059);
  a049=(a049+a065);
  a065=(a072*a112);
  a049=(a049+a065);
  a101=(a007*a101);
  a049=(a049+a101);
  a101=(a009*a007);
  a074=(a101*a074);
  a074=(a006*a074);
  a117=(a117*a001);
  a065=(a117*a068);
  a065=(a006*a065);
  a074=(a074+a065);
  a122=(a122*a021);
  a065=(a122*a068);
  a065=(a006*a065);
  a074=(a074+a065);
  a065=(a021*a074);
  a049=(a049-a065);
  a065=(a076*a119);
  a049=(a049+a065);
  a054=(a055*a054);
  a049=(a049+a054);
  a054=(a007*a021);
  a065=(a054*a110);
  a049=(a049+a065);
  a065=(a054*a059);
  a049=(a049-a065);
  a065=(a040*a068);
  a065=(a006*a065);
  a062=(a067*a065);
  a049=(a049+a062);
  a062=(a063*a065);
  a049=(a049-a062);
  a062=(a043*a042);
  a100=(a086*a042);
  a062=(a062+a100);
  a100=(a088*a042);
  a062=(a062+a100);
  a100=(a062*a015);
  a049=(a049+a100);
  a071=(a071*a056);
  a100=(a071*a008);
  a125=(a100*a068);
  a125=(a006*a125);
  a049=(a049+a125);
  a107=(a006*a107);
  a107=(a090*a107);
  a049=(a049+a107);
  a107=(a077*a072);
  a125=(a008*a107);
  a125=(a113*a125);
  a125=(a006*a125);
  a049=(a049+a125);
  a125=(a033*a032);
  a126=(a125*a008);
  a127=(a126*a068);
  a127=(a006*a127);
  a049=(a049+a127);
  a127=(a046*a045);
  a128=(a127*a008);
  a128=(a128*a007);
  a129=(a128*a068);
  a129=(a006*a129);
  a049=(a049+a129);
  a077=(a077*a017);
  a129=(a032*a077);
  a129=(a042*a129);
  a129=(a008*a129);
  a129=(a006*a129);
  a049=(a049+a129);
  a129=(a083*a032);
  a130=(a045*a129);
  a130=(a008*a130);
  a130=(a001*a130);
  a130=(a006*a130);
  a049=(a049+a130);
  a083=(a083*a042);
  a130=(a045*a083);
  a130=(a008*a130);
  a130=(a021*a130);
  a130=(a006*a130);
  a049=(a049+a130);
  a130=(a020*a049);
  a064=(a064+a130);
  a130=(a017*a059);
  a112=(a017*a112);
  a130=(a130+a112);
  a074=(a001*a074);
  a130=(a130+a074);
  a130=(a130-a048);
  a115=(a007*a115);
  a130=(a130-a115);
  a119=(a037*a119);
  a130=(a130+a119);
  a119=(a007*a001);
  a059=(a119*a059);
  a130=(a130+a059);
  a110=(a119*a110);
  a130=(a130-a110);
  a065=(a050*a065);
  a130=(a130+a065);
  a065=(a085*a068);
  a065=(a006*a065);
  a065=(a066*a065);
  a130=(a130+a065);
  a039=(a039*a051);
  a065=(a039*a008);
  a110=(a065*a068);
  a110=(a006*a110);
  a130=(a130+a110);
  a043=(a043*a032);
  a086=(a086*a032);
  a043=(a043+a086);
  a088=(a088*a032);
  a043=(a043+a088);
  a015=(a043*a015);
  a130=(a130-a015);
  a077=(a008*a077);
  a077=(a114*a077);
  a077=(a006*a077);
  a130=(a130+a077);
  a109=(a006*a109);
  a109=(a090*a109);
  a130=(a130+a109);
  a033=(a033*a042);
  a109=(a033*a008);
  a077=(a109*a068);
  a077=(a006*a077);
  a130=(a130+a077);
  a046=(a046*a092);
  a077=(a046*a008);
  a077=(a077*a007);
  a068=(a077*a068);
  a068=(a006*a068);
  a130=(a130+a068);
  a107=(a032*a107);
  a107=(a042*a107);
  a107=(a008*a107);
  a107=(a006*a107);
  a130=(a130+a107);
  a129=(a092*a129);
  a129=(a008*a129);
  a129=(a001*a129);
  a129=(a006*a129);
  a130=(a130+a129);
  a083=(a092*a083);
  a083=(a008*a083);
  a083=(a021*a083);
  a083=(a006*a083);
  a130=(a130+a083);
  a083=(a013*a130);
  a064=(a064+a083);
  if (res[3]!=0) res[3][3]=a064;
  a064=(a019*a106);
  a083=(a028*a049);
  a064=(a064+a083);
  a083=(a029*a130);
  a064=(a064+a083);
  if (res[3]!=0) res[3][4]=a064;
  a106=(a023*a106);
  a049=(a030*a049);
  a106=(a106+a049);
  a130=(a024*a130);
  a106=(a106+a130);
  if (res[3]!=0) res[3][5]=a106;
  if (res[3]!=0) res[3][6]=a052;
  if (res[3]!=0) res[3][7]=a052;
  if (res[3]!=0) res[3][8]=a052;
  a070=(a070*a038);
  a002=(2.*a002);
  a106=(a070*a002);
  a130=(a011*a032);
  a049=(a130*a008);
  a064=(a049*a007);
  a083=(a064*a002);
  a106=(a106+a083);
  a083=(a001*a106);
  a129=(a031*a002);
  a107=(a090*a129);
  a083=(a083+a107);
  a102=(a102*a038);
  a107=(a102*a002);
  a068=(a016*a042);
  a015=(a068*a008);
  a088=(a015*a007);
  a086=(a088*a002);
  a107=(a107+a086);
  a086=(a021*a107);
  a083=(a083-a086);
  a086=(a078*a008);
  a110=(a086*a002);
  a059=(a087*a110);
  a083=(a083+a059);
  a035=(a035*a042);
  a059=(a035*a008);
  a115=(a059*a002);
  a083=(a083+a115);
  a115=(a095*a092);
  a048=(a115*a008);
  a048=(a048*a001);
  a074=(a048*a002);
  a083=(a083+a074);
  a018=(a018*a032);
  a074=(a018*a008);
  a112=(a074*a002);
  a083=(a083+a112);
  a112=(a022*a045);
  a131=(a112*a008);
  a131=(a131*a021);
  a132=(a131*a002);
  a083=(a083+a132);
  a132=(a000*a083);
  a133=(a011*a042);
  a134=(a133*a008);
  a135=(a134*a001);
  a136=(a135*a002);
  a137=(a016*a032);
  a138=(a137*a008);
  a139=(a138*a021);
  a140=(a139*a002);
  a136=(a136+a140);
  a140=(a021*a136);
  a141=(a066*a129);
  a140=(a140+a141);
  a106=(a007*a106);
  a140=(a140-a106);
  a106=(a050*a110);
  a140=(a140+a106);
  a111=(a111*a038);
  a106=(a111*a002);
  a140=(a140+a106);
  a051=(a011*a051);
  a106=(a051*a008);
  a141=(a106*a002);
  a140=(a140+a141);
  a094=(a094*a042);
  a141=(a094*a008);
  a142=(a141*a002);
  a140=(a140+a142);
  a022=(a022*a092);
  a142=(a022*a008);
  a142=(a142*a007);
  a143=(a142*a002);
  a140=(a140+a143);
  a143=(a020*a140);
  a132=(a132+a143);
  a107=(a007*a107);
  a143=(a067*a129);
  a107=(a107+a143);
  a136=(a001*a136);
  a107=(a107-a136);
  a110=(a063*a110);
  a107=(a107+a110);
  a108=(a108*a038);
  a110=(a108*a002);
  a107=(a107+a110);
  a011=(a011*a056);
  a056=(a011*a008);
  a110=(a056*a002);
  a107=(a107+a110);
  a026=(a026*a032);
  a110=(a026*a008);
  a136=(a110*a002);
  a107=(a107+a136);
  a095=(a095*a045);
  a136=(a095*a008);
  a136=(a136*a007);
  a143=(a136*a002);
  a107=(a107+a143);
  a143=(a013*a107);
  a132=(a132+a143);
  if (res[3]!=0) res[3][9]=a132;
  a132=(a019*a083);
  a143=(a028*a140);
  a132=(a132+a143);
  a143=(a029*a107);
  a132=(a132+a143);
  if (res[3]!=0) res[3][10]=a132;
  a083=(a023*a083);
  a140=(a030*a140);
  a083=(a083+a140);
  a107=(a024*a107);
  a083=(a083+a107);
  if (res[3]!=0) res[3][11]=a083;
  a103=(a103*a010);
  a083=(a103*a008);
  a003=(2.*a003);
  a003=(a003*a002);
  a107=(a083*a003);
  a140=(a025*a107);
  a132=(a010*a038);
  a009=(a009*a132);
  a143=(a009*a002);
  a144=(a031*a113);
  a145=(a144*a002);
  a143=(a143+a145);
  a145=(a031*a114);
  a146=(a145*a002);
  a143=(a143+a146);
  a146=(a025*a143);
  a140=(a140+a146);
  a036=(a036*a113);
  a146=(a036*a002);
  a118=(a118*a038);
  a147=(a118*a002);
  a146=(a146+a147);
  a147=(a075*a042);
  a148=(a147*a008);
  a149=(a148*a021);
  a150=(a149*a002);
  a146=(a146+a150);
  a150=(a021*a146);
  a140=(a140+a150);
  a096=(a096*a114);
  a150=(a096*a002);
  a123=(a123*a038);
  a151=(a123*a002);
  a150=(a150+a151);
  a148=(a148*a001);
  a151=(a148*a002);
  a150=(a150+a151);
  a151=(a001*a150);
  a140=(a140-a151);
  a075=(a075*a045);
  a151=(a075*a008);
  a152=(a151*a002);
  a097=(a097*a092);
  a153=(a097*a008);
  a154=(a153*a002);
  a152=(a152+a154);
  a154=(a044*a152);
  a140=(a140+a154);
  a120=(a120*a132);
  a154=(a120*a002);
  a140=(a140+a154);
  a129=(a124*a129);
  a140=(a140+a129);
  a129=(a057*a002);
  a154=(a060*a129);
  a140=(a140+a154);
  a154=(a049*a002);
  a154=(a067*a154);
  a140=(a140+a154);
  a154=(a015*a002);
  a154=(a066*a154);
  a140=(a140+a154);
  a104=(a104*a038);
  a154=(a104*a002);
  a140=(a140+a154);
  a093=(a093*a038);
  a154=(a093*a002);
  a140=(a140+a154);
  a154=(a000*a140);
  a061=(a061*a010);
  a155=(a061*a008);
  a003=(a155*a003);
  a156=(a072*a003);
  a157=(a072*a143);
  a156=(a156+a157);
  a150=(a007*a150);
  a156=(a156+a150);
  a101=(a101*a132);
  a150=(a101*a002);
  a117=(a117*a038);
  a157=(a117*a002);
  a150=(a150+a157);
  a122=(a122*a038);
  a157=(a122*a002);
  a150=(a150+a157);
  a157=(a021*a150);
  a156=(a156-a157);
  a157=(a076*a152);
  a156=(a156+a157);
  a157=(a054*a107);
  a156=(a156+a157);
  a157=(a054*a003);
  a156=(a156-a157);
  a040=(a040*a038);
  a157=(a040*a002);
  a158=(a067*a157);
  a156=(a156+a158);
  a158=(a063*a157);
  a156=(a156-a158);
  a158=(a062*a129);
  a156=(a156+a158);
  a100=(a100*a038);
  a158=(a100*a002);
  a156=(a156+a158);
  a158=(a134*a002);
  a158=(a090*a158);
  a156=(a156+a158);
  a080=(a080*a113);
  a158=(a080*a002);
  a156=(a156+a158);
  a126=(a126*a038);
  a158=(a126*a002);
  a156=(a156+a158);
  a128=(a128*a038);
  a158=(a128*a002);
  a156=(a156+a158);
  a089=(a089*a042);
  a158=(a089*a008);
  a159=(a158*a002);
  a156=(a156+a159);
  a159=(a099*a045);
  a160=(a159*a008);
  a160=(a160*a001);
  a161=(a160*a002);
  a156=(a156+a161);
  a045=(a084*a045);
  a161=(a045*a008);
  a161=(a161*a021);
  a162=(a161*a002);
  a156=(a156+a162);
  a162=(a020*a156);
  a154=(a154+a162);
  a162=(a017*a003);
  a143=(a017*a143);
  a162=(a162+a143);
  a150=(a001*a150);
  a162=(a162+a150);
  a146=(a007*a146);
  a162=(a162-a146);
  a152=(a037*a152);
  a162=(a162+a152);
  a003=(a119*a003);
  a162=(a162+a003);
  a107=(a119*a107);
  a162=(a162-a107);
  a157=(a050*a157);
  a162=(a162+a157);
  a085=(a085*a038);
  a157=(a085*a002);
  a157=(a066*a157);
  a162=(a162+a157);
  a065=(a065*a038);
  a157=(a065*a002);
  a162=(a162+a157);
  a129=(a043*a129);
  a162=(a162-a129);
  a041=(a041*a114);
  a129=(a041*a002);
  a162=(a162+a129);
  a129=(a138*a002);
  a129=(a090*a129);
  a162=(a162+a129);
  a109=(a109*a038);
  a129=(a109*a002);
  a162=(a162+a129);
  a077=(a077*a038);
  a129=(a077*a002);
  a162=(a162+a129);
  a081=(a081*a042);
  a129=(a081*a008);
  a157=(a129*a002);
  a162=(a162+a157);
  a099=(a099*a092);
  a157=(a099*a008);
  a157=(a157*a001);
  a107=(a157*a002);
  a162=(a162+a107);
  a084=(a084*a092);
  a008=(a084*a008);
  a008=(a008*a021);
  a002=(a008*a002);
  a162=(a162+a002);
  a002=(a013*a162);
  a154=(a154+a002);
  if (res[3]!=0) res[3][12]=a154;
  a154=(a019*a140);
  a002=(a028*a156);
  a154=(a154+a002);
  a002=(a029*a162);
  a154=(a154+a002);
  if (res[3]!=0) res[3][13]=a154;
  a140=(a023*a140);
  a156=(a030*a156);
  a140=(a140+a156);
  a162=(a024*a162);
  a140=(a140+a162);
  if (res[3]!=0) res[3][14]=a140;
  if (res[3]!=0) res[3][15]=a052;
  if (res[3]!=0) res[3][16]=a052;
  if (res[3]!=0) res[3][17]=a052;
  a004=(2.*a004);
  a102=(a102*a004);
  a088=(a088*a004);
  a102=(a102+a088);
  a088=(a021*a102);
  a070=(a070*a004);
  a064=(a064*a004);
  a070=(a070+a064);
  a064=(a001*a070);
  a031=(a031*a004);
  a140=(a090*a031);
  a064=(a064+a140);
  a088=(a088-a064);
  a064=(a086*a004);
  a140=(a087*a064);
  a088=(a088-a140);
  a059=(a059*a004);
  a088=(a088-a059);
  a048=(a048*a004);
  a088=(a088-a048);
  a074=(a074*a004);
  a088=(a088-a074);
  a131=(a131*a004);
  a088=(a088-a131);
  a131=(a000*a088);
  a070=(a007*a070);
  a135=(a135*a004);
  a139=(a139*a004);
  a135=(a135+a139);
  a139=(a021*a135);
  a074=(a066*a031);
  a139=(a139+a074);
  a070=(a070-a139);
  a139=(a050*a064);
  a070=(a070-a139);
  a111=(a111*a004);
  a070=(a070-a111);
  a106=(a106*a004);
  a070=(a070-a106);
  a141=(a141*a004);
  a070=(a070-a141);
  a142=(a142*a004);
  a070=(a070-a142);
  a142=(a020*a070);
  a131=(a131+a142);
  a135=(a001*a135);
  a102=(a007*a102);
  a142=(a067*a031);
  a102=(a102+a142);
  a135=(a135-a102);
  a064=(a063*a064);
  a135=(a135-a064);
  a108=(a108*a004);
  a135=(a135-a108);
  a056=(a056*a004);
  a135=(a135-a056);
  a110=(a110*a004);
  a135=(a135-a110);
  a136=(a136*a004);
  a135=(a135-a136);
  a136=(a013*a135);
  a131=(a131+a136);
  if (res[3]!=0) res[3][18]=a131;
  a131=(a019*a088);
  a136=(a028*a070);
  a131=(a131+a136);
  a136=(a029*a135);
  a131=(a131+a136);
  if (res[3]!=0) res[3][19]=a131;
  a088=(a023*a088);
  a070=(a030*a070);
  a088=(a088+a070);
  a135=(a024*a135);
  a088=(a088+a135);
  if (res[3]!=0) res[3][20]=a088;
  a096=(a096*a004);
  a123=(a123*a004);
  a096=(a096+a123);
  a148=(a148*a004);
  a096=(a096+a148);
  a148=(a001*a096);
  a005=(2.*a005);
  a005=(a005*a004);
  a083=(a083*a005);
  a123=(a025*a083);
  a009=(a009*a004);
  a144=(a144*a004);
  a009=(a009+a144);
  a145=(a145*a004);
  a009=(a009+a145);
  a145=(a025*a009);
  a123=(a123+a145);
  a036=(a036*a004);
  a118=(a118*a004);
  a036=(a036+a118);
  a149=(a149*a004);
  a036=(a036+a149);
  a149=(a021*a036);
  a123=(a123+a149);
  a148=(a148-a123);
  a151=(a151*a004);
  a153=(a153*a004);
  a151=(a151+a153);
  a153=(a044*a151);
  a148=(a148-a153);
  a120=(a120*a004);
  a148=(a148-a120);
  a031=(a124*a031);
  a148=(a148-a031);
  a057=(a057*a004);
  a031=(a060*a057);
  a148=(a148-a031);
  a049=(a049*a004);
  a049=(a067*a049);
  a148=(a148-a049);
  a015=(a015*a004);
  a015=(a066*a015);
  a148=(a148-a015);
  a104=(a104*a004);
  a148=(a148-a104);
  a093=(a093*a004);
  a148=(a148-a093);
  a093=(a000*a148);
  a101=(a101*a004);
  a117=(a117*a004);
  a101=(a101+a117);
  a122=(a122*a004);
  a101=(a101+a122);
  a122=(a021*a101);
  a155=(a155*a005);
  a005=(a072*a155);
  a117=(a072*a009);
  a005=(a005+a117);
  a096=(a007*a096);
  a005=(a005+a096);
  a122=(a122-a005);
  a005=(a076*a151);
  a122=(a122-a005);
  a005=(a054*a083);
  a122=(a122-a005);
  a005=(a054*a155);
  a122=(a122+a005);
  a005=(a040*a004);
  a096=(a067*a005);
  a122=(a122-a096);
  a096=(a063*a005);
  a122=(a122+a096);
  a096=(a062*a057);
  a122=(a122-a096);
  a100=(a100*a004);
  a122=(a122-a100);
  a134=(a134*a004);
  a134=(a090*a134);
  a122=(a122-a134);
  a080=(a080*a004);
  a122=(a122-a080);
  a126=(a126*a004);
  a122=(a122-a126);
  a128=(a128*a004);
  a122=(a122-a128);
  a158=(a158*a004);
  a122=(a122-a158);
  a160=(a160*a004);
  a122=(a122-a160);
  a161=(a161*a004);
  a122=(a122-a161);
  a161=(a020*a122);
  a093=(a093+a161);
  a036=(a007*a036);
  a161=(a017*a155);
  a009=(a017*a009);
  a161=(a161+a009);
  a101=(a001*a101);
  a161=(a161+a101);
  a036=(a036-a161);
  a151=(a037*a151);
  a036=(a036-a151);
  a155=(a119*a155);
  a036=(a036-a155);
  a083=(a119*a083);
  a036=(a036+a083);
  a005=(a050*a005);
  a036=(a036-a005);
  a085=(a085*a004);
  a085=(a066*a085);
  a036=(a036-a085);
  a065=(a065*a004);
  a036=(a036-a065);
  a057=(a043*a057);
  a036=(a036+a057);
  a041=(a041*a004);
  a036=(a036-a041);
  a138=(a138*a004);
  a138=(a090*a138);
  a036=(a036-a138);
  a109=(a109*a004);
  a036=(a036-a109);
  a077=(a077*a004);
  a036=(a036-a077);
  a129=(a129*a004);
  a036=(a036-a129);
  a157=(a157*a004);
  a036=(a036-a157);
  a008=(a008*a004);
  a036=(a036-a008);
  a008=(a013*a036);
  a093=(a093+a008);
  if (res[3]!=0) res[3][21]=a093;
  a093=(a019*a148);
  a008=(a028*a122);
  a093=(a093+a008);
  a008=(a029*a036);
  a093=(a093+a008);
  if (res[3]!=0) res[3][22]=a093;
  a148=(a023*a148);
  a122=(a030*a122);
  a148=(a148+a122);
  a036=(a024*a036);
  a148=(a148+a036);
  if (res[3]!=0) res[3][23]=a148;
  if (res[3]!=0) res[3][24]=a052;
  if (res[3]!=0) res[3][25]=a052;
  if (res[3]!=0) res[3][26]=a052;
  if (res[3]!=0) res[3][27]=a052;
  if (res[3]!=0) res[3][28]=a052;
  if (res[3]!=0) res[3][29]=a052;
  if (res[3]!=0) res[3][30]=a052;
  if (res[3]!=0) res[3][31]=a052;
  if (res[3]!=0) res[3][32]=a052;
  if (res[3]!=0) res[3][33]=a052;
  if (res[3]!=0) res[3][34]=a052;
  if (res[3]!=0) res[3][35]=a052;
  if (res[3]!=0) res[3][36]=a052;
  if (res[3]!=0) res[3][37]=a052;
  if (res[3]!=0) res[3][38]=a052;
  if (res[3]!=0) res[3][39]=a052;
  if (res[3]!=0) res[3][40]=a052;
  if (res[3]!=0) res[3][41]=a052;
  if (res[3]!=0) res[3][42]=a052;
  if (res[3]!=0) res[3][43]=a052;
  if (res[3]!=0) res[3][44]=a052;
  a148=(a053*a001);
  a148=(a038*a148);
  a148=(a006*a148);
  a036=(a007*a130);
  a036=(a006*a036);
  a148=(a148+a036);
  a036=(a001*a148);
  a122=(a006*a027);
  a093=(a090*a122);
  a036=(a036+a093);
  a093=(a098*a021);
  a093=(a038*a093);
  a093=(a006*a093);
  a008=(a007*a068);
  a008=(a006*a008);
  a093=(a093+a008);
  a008=(a021*a093);
  a036=(a036-a008);
  a078=(a006*a078);
  a008=(a087*a078);
  a036=(a036+a008);
  a035=(a006*a035);
  a036=(a036+a035);
  a115=(a001*a115);
  a115=(a006*a115);
  a036=(a036+a115);
  a018=(a006*a018);
  a036=(a036+a018);
  a112=(a021*a112);
  a112=(a006*a112);
  a036=(a036+a112);
  a112=(a000*a036);
  a018=(a001*a133);
  a018=(a006*a018);
  a115=(a021*a137);
  a115=(a006*a115);
  a018=(a018+a115);
  a115=(a021*a018);
  a035=(a066*a122);
  a115=(a115+a035);
  a148=(a007*a148);
  a115=(a115-a148);
  a148=(a050*a078);
  a115=(a115+a148);
  a069=(a038*a069);
  a069=(a006*a069);
  a115=(a115+a069);
  a051=(a006*a051);
  a115=(a115+a051);
  a094=(a006*a094);
  a115=(a115+a094);
  a022=(a007*a022);
  a022=(a006*a022);
  a115=(a115+a022);
  a022=(a020*a115);
  a112=(a112+a022);
  a093=(a007*a093);
  a022=(a067*a122);
  a093=(a093+a022);
  a018=(a001*a018);
  a093=(a093-a018);
  a078=(a063*a078);
  a093=(a093+a078);
  a105=(a038*a105);
  a105=(a006*a105);
  a093=(a093+a105);
  a011=(a006*a011);
  a093=(a093+a011);
  a026=(a006*a026);
  a093=(a093+a026);
  a095=(a007*a095);
  a095=(a006*a095);
  a093=(a093+a095);
  a095=(a013*a093);
  a112=(a112+a095);
  if (res[3]!=0) res[3][45]=a112;
  a112=(a019*a036);
  a095=(a028*a115);
  a112=(a112+a095);
  a095=(a029*a093);
  a112=(a112+a095);
  if (res[3]!=0) res[3][46]=a112;
  a036=(a023*a036);
  a115=(a030*a115);
  a036=(a036+a115);
  a093=(a024*a093);
  a036=(a036+a093);
  if (res[3]!=0) res[3][47]=a036;
  a103=(a012*a103);
  a036=(a025*a103);
  a093=(a034*a132);
  a093=(a006*a093);
  a115=(a113*a027);
  a115=(a006*a115);
  a093=(a093+a115);
  a115=(a114*a027);
  a115=(a006*a115);
  a093=(a093+a115);
  a115=(a025*a093);
  a036=(a036+a115);
  a115=(a001*a027);
  a115=(a113*a115);
  a115=(a006*a115);
  a112=(a007*a116);
  a112=(a038*a112);
  a112=(a006*a112);
  a115=(a115+a112);
  a112=(a021*a147);
  a112=(a006*a112);
  a115=(a115+a112);
  a112=(a021*a115);
  a036=(a036+a112);
  a027=(a021*a027);
  a027=(a114*a027);
  a027=(a006*a027);
  a112=(a007*a121);
  a112=(a038*a112);
  a112=(a006*a112);
  a027=(a027+a112);
  a147=(a001*a147);
  a147=(a006*a147);
  a027=(a027+a147);
  a147=(a001*a027);
  a036=(a036-a147);
  a075=(a006*a075);
  a097=(a006*a097);
  a075=(a075+a097);
  a044=(a044*a075);
  a036=(a036+a044);
  a014=(a132*a014);
  a014=(a006*a014);
  a036=(a036+a014);
  a124=(a124*a122);
  a036=(a036+a124);
  a016=(a006*a016);
  a060=(a060*a016);
  a036=(a036+a060);
  a130=(a006*a130);
  a130=(a067*a130);
  a036=(a036+a130);
  a068=(a006*a068);
  a068=(a066*a068);
  a036=(a036+a068);
  a073=(a038*a073);
  a073=(a006*a073);
  a036=(a036+a073);
  a091=(a038*a091);
  a091=(a006*a091);
  a036=(a036+a091);
  a091=(a000*a036);
  a012=(a012*a061);
  a061=(a072*a012);
  a073=(a072*a093);
  a061=(a061+a073);
  a027=(a007*a027);
  a061=(a061+a027);
  a034=(a034*a007);
  a132=(a132*a034);
  a132=(a006*a132);
  a116=(a001*a116);
  a116=(a038*a116);
  a116=(a006*a116);
  a132=(a132+a116);
  a121=(a021*a121);
  a121=(a038*a121);
  a121=(a006*a121);
  a132=(a132+a121);
  a121=(a021*a132);
  a061=(a061-a121);
  a076=(a076*a075);
  a061=(a061+a076);
  a076=(a054*a103);
  a061=(a061+a076);
  a076=(a054*a012);
  a061=(a061-a076);
  a053=(a053*a038);
  a053=(a006*a053);
  a076=(a067*a053);
  a061=(a061+a076);
  a076=(a063*a053);
  a061=(a061-a076);
  a062=(a062*a016);
  a061=(a061+a062);
  a071=(a038*a071);
  a071=(a006*a071);
  a061=(a061+a071);
  a133=(a006*a133);
  a133=(a090*a133);
  a061=(a061+a133);
  a113=(a113*a079);
  a113=(a006*a113);
  a061=(a061+a113);
  a125=(a038*a125);
  a125=(a006*a125);
  a061=(a061+a125);
  a127=(a007*a127);
  a127=(a038*a127);
  a127=(a006*a127);
  a061=(a061+a127);
  a089=(a006*a089);
  a061=(a061+a089);
  a159=(a001*a159);
  a159=(a006*a159);
  a061=(a061+a159);
  a045=(a021*a045);
  a045=(a006*a045);
  a061=(a061+a045);
  a045=(a020*a061);
  a091=(a091+a045);
  a045=(a017*a012);
  a093=(a017*a093);
  a045=(a045+a093);
  a132=(a001*a132);
  a045=(a045+a132);
  a115=(a007*a115);
  a045=(a045-a115);
  a037=(a037*a075);
  a045=(a045+a037);
  a012=(a119*a012);
  a045=(a045+a012);
  a103=(a119*a103);
  a045=(a045-a103);
  a053=(a050*a053);
  a045=(a045+a053);
  a098=(a098*a038);
  a098=(a006*a098);
  a098=(a066*a098);
  a045=(a045+a098);
  a039=(a038*a039);
  a039=(a006*a039);
  a045=(a045+a039);
  a043=(a043*a016);
  a045=(a045-a043);
  a114=(a114*a082);
  a114=(a006*a114);
  a045=(a045+a114);
  a137=(a006*a137);
  a137=(a090*a137);
  a045=(a045+a137);
  a033=(a038*a033);
  a033=(a006*a033);
  a045=(a045+a033);
  a007=(a007*a046);
  a038=(a038*a007);
  a038=(a006*a038);
  a045=(a045+a038);
  a081=(a006*a081);
  a045=(a045+a081);
  a001=(a001*a099);
  a001=(a006*a001);
  a045=(a045+a001);
  a021=(a021*a084);
  a021=(a006*a021);
  a045=(a045+a021);
  a021=(a013*a045);
  a091=(a091+a021);
  if (res[3]!=0) res[3][48]=a091;
  a091=(a019*a036);
  a021=(a028*a061);
  a091=(a091+a021);
  a021=(a029*a045);
  a091=(a091+a021);
  if (res[3]!=0) res[3][49]=a091;
  a036=(a023*a036);
  a061=(a030*a061);
  a036=(a036+a061);
  a045=(a024*a045);
  a036=(a036+a045);
  if (res[3]!=0) res[3][50]=a036;
  if (res[3]!=0) res[3][51]=a052;
  if (res[3]!=0) res[3][52]=a052;
  if (res[3]!=0) res[3][53]=a052;
  if (res[3]!=0) res[3][54]=a052;
  if (res[3]!=0) res[3][55]=a052;
  if (res[3]!=0) res[3][56]=a052;
  if (res[3]!=0) res[3][57]=a052;
  if (res[3]!=0) res[3][58]=a052;
  if (res[3]!=0) res[3][59]=a052;
  if (res[3]!=0) res[3][60]=a052;
  if (res[3]!=0) res[3][61]=a052;
  if (res[3]!=0) res[3][62]=a052;
  if (res[3]!=0) res[3][63]=a052;
  if (res[3]!=0) res[3][64]=a052;
  if (res[3]!=0) res[3][65]=a052;
  if (res[3]!=0) res[3][66]=a052;
  if (res[3]!=0) res[3][67]=a052;
  if (res[3]!=0) res[3][68]=a052;
  if (res[3]!=0) res[3][69]=a052;
  if (res[3]!=0) res[3][70]=a052;
  if (res[3]!=0) res[3][71]=a052;
  a036=(a013*a055);
  a036=(-a036);
  if (res[3]!=0) res[3][72]=a036;
  a036=(a029*a055);
  a036=(-a036);
  if (res[3]!=0) res[3][73]=a036;
  a036=(a024*a055);
  a036=(-a036);
  if (res[3]!=0) res[3][74]=a036;
  a047=(a047*a032);
  a047=(a055*a047);
  a036=(a000*a047);
  a055=(a055*a010);
  a010=(a020*a055);
  a036=(a036+a010);
  if (res[3]!=0) res[3][75]=a036;
  a036=(a019*a047);
  a010=(a028*a055);
  a036=(a036+a010);
  if (res[3]!=0) res[3][76]=a036;
  a047=(a023*a047);
  a055=(a030*a055);
  a047=(a047+a055);
  if (res[3]!=0) res[3][77]=a047;
  if (res[3]!=0) res[3][78]=a052;
  if (res[3]!=0) res[3][79]=a052;
  if (res[3]!=0) res[3][80]=a052;
  if (res[3]!=0) res[3][81]=a052;
  if (res[3]!=0) res[3][82]=a052;
  if (res[3]!=0) res[3][83]=a052;
  if (res[3]!=0) res[3][84]=a052;
  if (res[3]!=0) res[3][85]=a052;
  if (res[3]!=0) res[3][86]=a052;
  if (res[3]!=0) res[3][87]=a052;
  if (res[3]!=0) res[3][88]=a052;
  if (res[3]!=0) res[3][89]=a052;
  a086=(a086*a006);
  a047=(a086*a000);
  a055=arg[5]? arg[5][13] : 0;
  a036=(a055*a000);
  a047=(a047-a036);
  a036=(a000*a047);
  a010=(a086*a020);
  a045=(a055*a020);
  a010=(a010-a045);
  a045=(a020*a010);
  a036=(a036+a045);
  a045=(a086*a013);
  a061=(a055*a013);
  a045=(a045-a061);
  a061=(a013*a045);
  a036=(a036+a061);
  if (res[3]!=0) res[3][90]=a036;
  a036=(a019*a047);
  a061=(a028*a010);
  a036=(a036+a061);
  a061=(a029*a045);
  a036=(a036+a061);
  if (res[3]!=0) res[3][91]=a036;
  a047=(a023*a047);
  a010=(a030*a010);
  a047=(a047+a010);
  a045=(a024*a045);
  a047=(a047+a045);
  if (res[3]!=0) res[3][92]=a047;
  a047=(a032*a013);
  a045=(a042*a020);
  a047=(a047-a045);
  a047=(a058*a047);
  a045=(a000*a047);
  a010=(a042*a000);
  a010=(a058*a010);
  a040=(a040*a006);
  a006=(a040*a013);
  a010=(a010-a006);
  a006=(a020*a010);
  a045=(a045+a006);
  a006=(a040*a020);
  a036=(a032*a000);
  a036=(a058*a036);
  a006=(a006-a036);
  a036=(a013*a006);
  a045=(a045+a036);
  if (res[3]!=0) res[3][93]=a045;
  a045=(a019*a047);
  a036=(a028*a010);
  a045=(a045+a036);
  a036=(a029*a006);
  a045=(a045+a036);
  if (res[3]!=0) res[3][94]=a045;
  a047=(a023*a047);
  a010=(a030*a010);
  a047=(a047+a010);
  a006=(a024*a006);
  a047=(a047+a006);
  if (res[3]!=0) res[3][95]=a047;
  if (res[3]!=0) res[3][96]=a052;
  if (res[3]!=0) res[3][97]=a052;
  if (res[3]!=0) res[3][98]=a052;
  a047=(a086*a019);
  a006=(a055*a019);
  a047=(a047-a006);
  a006=(a000*a047);
  a010=(a086*a028);
  a045=(a055*a028);
  a010=(a010-a045);
  a045=(a020*a010);
  a006=(a006+a045);
  a045=(a086*a029);
  a036=(a055*a029);
  a045=(a045-a036);
  a036=(a013*a045);
  a006=(a006+a036);
  if (res[3]!=0) res[3][99]=a006;
  a006=(a019*a047);
  a036=(a028*a010);
  a006=(a006+a036);
  a036=(a029*a045);
  a006=(a006+a036);
  if (res[3]!=0) res[3][100]=a006;
  a047=(a023*a047);
  a010=(a030*a010);
  a047=(a047+a010);
  a045=(a024*a045);
  a047=(a047+a045);
  if (res[3]!=0) res[3][101]=a047;
  a047=(a032*a029);
  a045=(a042*a028);
  a047=(a047-a045);
  a047=(a058*a047);
  a045=(a000*a047);
  a010=(a042*a019);
  a010=(a058*a010);
  a006=(a040*a029);
  a010=(a010-a006);
  a006=(a020*a010);
  a045=(a045+a006);
  a006=(a040*a028);
  a036=(a032*a019);
  a036=(a058*a036);
  a006=(a006-a036);
  a036=(a013*a006);
  a045=(a045+a036);
  if (res[3]!=0) res[3][102]=a045;
  a045=(a019*a047);
  a036=(a028*a010);
  a045=(a045+a036);
  a036=(a029*a006);
  a045=(a045+a036);
  if (res[3]!=0) res[3][103]=a045;
  a047=(a023*a047);
  a010=(a030*a010);
  a047=(a047+a010);
  a006=(a024*a006);
  a047=(a047+a006);
  if (res[3]!=0) res[3][104]=a047;
  if (res[3]!=0) res[3][105]=a052;
  if (res[3]!=0) res[3][106]=a052;
  if (res[3]!=0) res[3][107]=a052;
  a047=(a086*a023);
  a006=(a055*a023);
  a047=(a047-a006);
  a006=(a000*a047);
  a010=(a086*a030);
  a045=(a055*a030);
  a010=(a010-a045);
  a045=(a020*a010);
  a006=(a006+a045);
  a086=(a086*a024);
  a055=(a055*a024);
  a086=(a086-a055);
  a055=(a013*a086);
  a006=(a006+a055);
  if (res[3]!=0) res[3][108]=a006;
  a006=(a019*a047);
  a055=(a028*a010);
  a006=(a006+a055);
  a055=(a029*a086);
  a006=(a006+a055);
  if (res[3]!=0) res[3][109]=a006;
  a047=(a023*a047);
  a010=(a030*a010);
  a047=(a047+a010);
  a086=(a024*a086);
  a047=(a047+a086);
  if (res[3]!=0) res[3][110]=a047;
  a047=(a032*a024);
  a086=(a042*a030);
  a047=(a047-a086);
  a047=(a058*a047);
  a086=(a000*a047);
  a042=(a042*a023);
  a042=(a058*a042);
  a010=(a040*a024);
  a042=(a042-a010);
  a010=(a020*a042);
  a086=(a086+a010);
  a040=(a040*a030);
  a032=(a032*a023);
  a058=(a058*a032);
  a040=(a040-a058);
  a058=(a013*a040);
  a086=(a086+a058);
  if (res[3]!=0) res[3][111]=a086;
  a086=(a019*a047);
  a058=(a028*a042);
  a086=(a086+a058);
  a058=(a029*a040);
  a086=(a086+a058);
  if (res[3]!=0) res[3][112]=a086;
  a047=(a023*a047);
  a042=(a030*a042);
  a047=(a047+a042);
  a040=(a024*a040);
  a047=(a047+a040);
  if (res[3]!=0) res[3][113]=a047;
  if (res[3]!=0) res[3][114]=a052;
  if (res[3]!=0) res[3][115]=a052;
  if (res[3]!=0) res[3][116]=a052;
  a090=(a090-a087);
  a087=(a000*a090);
  a066=(a066-a050);
  a050=(a020*a066);
  a087=(a087+a050);
  a067=(a067-a063);
  a063=(a013*a067);
  a087=(a087+a063);
  if (res[3]!=0) res[3][117]=a087;
  a087=(a019*a090);
  a063=(a028*a066);
  a087=(a087+a063);
  a063=(a029*a067);
  a087=(a087+a063);
  if (res[3]!=0) res[3][118]=a087;
  a090=(a023*a090);
  a066=(a030*a066);
  a090=(a090+a066);
  a067=(a024*a067);
  a090=(a090+a067);
  if (res[3]!=0) res[3][119]=a090;
  if (res[3]!=0) res[3][120]=a052;
  if (res[3]!=0) res[3][121]=a052;
  if (res[3]!=0) res[3][122]=a052;
  if (res[3]!=0) res[3][123]=a052;
  if (res[3]!=0) res[3][124]=a052;
  if (res[3]!=0) res[3][125]=a052;
  if (res[3]!=0) res[3][126]=a052;
  if (res[3]!=0) res[3][127]=a052;
  if (res[3]!=0) res[3][128]=a052;
  a000=(a000*a025);
  a090=(a020*a054);
  a000=(a000+a090);
  a090=(a013*a119);
  a000=(a000-a090);
  if (res[3]!=0) res[3][129]=a000;
  a019=(a019*a025);
  a000=(a028*a054);
  a019=(a019+a000);
  a000=(a029*a119);
  a019=(a019-a000);
  if (res[3]!=0) res[3][130]=a019;
  a023=(a023*a025);
  a025=(a030*a054);
  a023=(a023+a025);
  a025=(a024*a119);
  a023=(a023-a025);
  if (res[3]!=0) res[3][131]=a023;
  if (res[3]!=0) res[3][132]=a052;
  if (res[3]!=0) res[3][133]=a052;
  if (res[3]!=0) res[3][134]=a052;
  if (res[3]!=0) res[3][135]=a052;
  if (res[3]!=0) res[3][136]=a052;
  if (res[3]!=0) res[3][137]=a052;
  a072=(a072-a054);
  a020=(a020*a072);
  a017=(a017+a119);
  a013=(a013*a017);
  a020=(a020+a013);
  if (res[3]!=0) res[3][138]=a020;
  a028=(a028*a072);
  a029=(a029*a017);
  a028=(a028+a029);
  if (res[3]!=0) res[3][139]=a028;
  a030=(a030*a072);
  a024=(a024*a017);
  a030=(a030+a024);
  if (res[3]!=0) res[3][140]=a030;
  if (res[3]!=0) res[3][141]=a052;
  if (res[3]!=0) res[3][142]=a052;
  if (res[3]!=0) res[3][143]=a052;
  return 0;
}

CASADI_SYMBOL_EXPORT int exp_out_jac(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f19(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int exp_out_jac_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void exp_out_jac_release(int mem) {
}

CASADI_SYMBOL_EXPORT void exp_out_jac_incref(void) {
}

CASADI_SYMBOL_EXPORT void exp_out_jac_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int exp_out_jac_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int exp_out_jac_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real exp_out_jac_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* exp_out_jac_name_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const char* exp_out_jac_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dy_dq";
    case 1: return "dy_dqd";
    case 2: return "dy_dqdd";
    case 3: return "dy_dp";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* exp_out_jac_sparsity_in(casadi_int i) {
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

CASADI_SYMBOL_EXPORT const casadi_int* exp_out_jac_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s17;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    case 3: return casadi_s18;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int exp_out_jac_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int exp_out_jac_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


