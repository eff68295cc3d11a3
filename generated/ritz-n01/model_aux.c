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
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {24, 1, 1};
static const casadi_int casadi_s3[3] = {16, 1, 1};
static const casadi_int casadi_s4[3] = {3, 1, 1};
static const casadi_int casadi_s5[3] = {2, 2, 1};
static const casadi_int casadi_s6[3] = {2, 16, 1};
static const casadi_int casadi_s7[3] = {8, 8, 1};
static const casadi_int casadi_s8[3] = {9, 1, 1};
static const casadi_int casadi_s9[200] = 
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
static const casadi_int casadi_s10[263] = 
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
static const casadi_int casadi_s11[3] = {8, 1, 1};
static const casadi_int casadi_s12[3] = {8, 9, 1};
static const casadi_int casadi_s13[3] = {8, 16, 1};
static const casadi_int casadi_s14[3] = {2, 24, 1};
static const casadi_int casadi_s15[3] = {2, 3, 1};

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

/* energy:(q[2],qd[2],b[24],p[16])->(T,V) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* elastic_matrices:(q[2],p[16])->(Mff[2x2],Cff[2x2],Kff[2x2]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* mass_f:(q[2],p[16])->(M[8x8]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* ode_jac:(t,q[2],qd[2],b[24],p[16],u[3])->(dqdd_dq[2x2],dqdd_dqd[2x2]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* mass:(q[9],p[16])->(M[8x8]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* mass_jac_q:(q[9],p[16])->(dM_dq[64x9,188nz]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* mass_jac_p:(q[9],p[16])->(dM_dp[64x16,244nz]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* force:(t,q[9],v[8],p[16],u[3])->(f[8]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* force_jac_q:(t,q[9],v[8],p[16],u[3])->(df_dq[8x9]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* force_jac_v:(t,q[9],v[8],p[16],u[3])->(df_dv[8x8]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* force_jac_p:(t,q[9],v[8],p[16],u[3])->(df_dp[8x16]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

/* exp_forcing:(t,b[24],p[16],u[3])->(f[2],df_db[2x24],df_du[2x3]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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


