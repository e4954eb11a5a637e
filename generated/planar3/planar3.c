/* generated from the function specs of planar3 by codegen/emit.py with the CasADi 3.8.2 code generator, do not edit */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) planar3_ ## ID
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
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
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
CASADI_SYMBOL_EXPORT void planar3_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int planar3_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int planar3_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {3, 1, 1};
static const casadi_int casadi_s1[3] = {4, 4, 1};
static const casadi_int casadi_s2[3] = {6, 3, 1};
static const casadi_int casadi_s3[3] = {30, 1, 1};
static const casadi_int casadi_s4[3] = {3, 3, 1};
static const casadi_int casadi_s5[3] = {3, 30, 1};
static const casadi_int casadi_s6[3] = {3, 9, 1};

/* planar3_fk_casadi:(q[3])->(T[4x4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12;
  a00=arg[0]? arg[0][0] : 0;
  a01=cos(a00);
  a02=arg[0]? arg[0][1] : 0;
  a03=cos(a02);
  a04=(a01*a03);
  a00=sin(a00);
  a02=sin(a02);
  a05=(a00*a02);
  a04=(a04-a05);
  a05=arg[0]? arg[0][2] : 0;
  a06=cos(a05);
  a07=(a04*a06);
  a08=(a01*a02);
  a09=(a00*a03);
  a08=(a08+a09);
  a05=sin(a05);
  a09=(a08*a05);
  a07=(a07-a09);
  if (res[0]!=0) res[0][0]=a07;
  a09=(a04*a05);
  a10=(a08*a06);
  a09=(a09+a10);
  if (res[0]!=0) res[0][1]=a09;
  a10=0.;
  if (res[0]!=0) res[0][2]=a10;
  if (res[0]!=0) res[0][3]=a10;
  a09=(-a09);
  if (res[0]!=0) res[0][4]=a09;
  if (res[0]!=0) res[0][5]=a07;
  if (res[0]!=0) res[0][6]=a10;
  if (res[0]!=0) res[0][7]=a10;
  if (res[0]!=0) res[0][8]=a10;
  if (res[0]!=0) res[0][9]=a10;
  a07=1.;
  if (res[0]!=0) res[0][10]=a07;
  if (res[0]!=0) res[0][11]=a10;
  a09=8.0000000000000004e-01;
  a03=(a09*a03);
  a11=(a01*a03);
  a11=(a01+a11);
  a09=(a09*a02);
  a02=(a00*a09);
  a11=(a11-a02);
  a02=5.9999999999999998e-01;
  a06=(a02*a06);
  a12=(a04*a06);
  a11=(a11+a12);
  a02=(a02*a05);
  a05=(a08*a02);
  a11=(a11-a05);
  if (res[0]!=0) res[0][12]=a11;
  a01=(a01*a09);
  a01=(a00+a01);
  a00=(a00*a03);
  a01=(a01+a00);
  a04=(a04*a02);
  a01=(a01+a04);
  a08=(a08*a06);
  a01=(a01+a08);
  if (res[0]!=0) res[0][13]=a01;
  if (res[0]!=0) res[0][14]=a10;
  if (res[0]!=0) res[0][15]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_fk_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_fk_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_fk_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_fk_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_fk_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_fk_casadi_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int planar3_fk_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_fk_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_fk_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_fk_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_fk_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_fk_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_fk_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_fk_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* planar3_jacobian_casadi:(q[3])->(J[6x3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][0] : 0;
  a01=sin(a00);
  a00=cos(a00);
  a02=8.0000000000000004e-01;
  a03=arg[0]? arg[0][1] : 0;
  a04=sin(a03);
  a05=(a02*a04);
  a06=(a00*a05);
  a06=(a01+a06);
  a03=cos(a03);
  a02=(a02*a03);
  a07=(a01*a02);
  a06=(a06+a07);
  a07=(a00*a03);
  a08=(a01*a04);
  a07=(a07-a08);
  a08=5.9999999999999998e-01;
  a09=arg[0]? arg[0][2] : 0;
  a10=sin(a09);
  a10=(a08*a10);
  a11=(a07*a10);
  a11=(a06+a11);
  a04=(a00*a04);
  a03=(a01*a03);
  a04=(a04+a03);
  a09=cos(a09);
  a08=(a08*a09);
  a09=(a04*a08);
  a11=(a11+a09);
  a09=(-a11);
  if (res[0]!=0) res[0][0]=a09;
  a02=(a00*a02);
  a02=(a00+a02);
  a05=(a01*a05);
  a02=(a02-a05);
  a07=(a07*a08);
  a07=(a02+a07);
  a04=(a04*a10);
  a07=(a07-a04);
  if (res[0]!=0) res[0][1]=a07;
  a04=0.;
  if (res[0]!=0) res[0][2]=a04;
  if (res[0]!=0) res[0][3]=a04;
  if (res[0]!=0) res[0][4]=a04;
  a10=1.;
  if (res[0]!=0) res[0][5]=a10;
  a01=(a01-a11);
  if (res[0]!=0) res[0][6]=a01;
  a00=(a07-a00);
  if (res[0]!=0) res[0][7]=a00;
  if (res[0]!=0) res[0][8]=a04;
  if (res[0]!=0) res[0][9]=a04;
  if (res[0]!=0) res[0][10]=a04;
  if (res[0]!=0) res[0][11]=a10;
  a06=(a06-a11);
  if (res[0]!=0) res[0][12]=a06;
  a07=(a07-a02);
  if (res[0]!=0) res[0][13]=a07;
  if (res[0]!=0) res[0][14]=a04;
  if (res[0]!=0) res[0][15]=a04;
  if (res[0]!=0) res[0][16]=a04;
  if (res[0]!=0) res[0][17]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_jacobian_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_jacobian_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_jacobian_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_jacobian_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_jacobian_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_jacobian_casadi_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int planar3_jacobian_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_jacobian_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_jacobian_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_jacobian_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "J";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_jacobian_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_jacobian_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_jacobian_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_jacobian_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* planar3_inertia_casadi:(q[3],theta[30])->(D[3x3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[1]? arg[1][1] : 0;
  a01=arg[1]? arg[1][11] : 0;
  a02=arg[1]? arg[1][21] : 0;
  a03=5.9999999999999998e-01;
  a04=arg[1]? arg[1][20] : 0;
  a05=(a03*a04);
  a05=(a02+a05);
  a06=arg[0]? arg[0][2] : 0;
  a07=cos(a06);
  a08=(a05*a07);
  a09=arg[1]? arg[1][22] : 0;
  a06=sin(a06);
  a10=(a09*a06);
  a08=(a08-a10);
  a01=(a01+a08);
  a10=8.0000000000000004e-01;
  a11=arg[1]? arg[1][10] : 0;
  a11=(a11+a04);
  a12=(a10*a11);
  a12=(a01+a12);
  a13=arg[0]? arg[0][1] : 0;
  a14=cos(a13);
  a15=(a12*a14);
  a16=arg[1]? arg[1][12] : 0;
  a09=(a09*a07);
  a06=(a05*a06);
  a09=(a09+a06);
  a16=(a16+a09);
  a13=sin(a13);
  a16=(a16*a13);
  a15=(a15-a16);
  a00=(a00+a15);
  a16=arg[1]? arg[1][9] : 0;
  a06=arg[1]? arg[1][19] : 0;
  a07=arg[1]? arg[1][29] : 0;
  a17=3.5999999999999999e-01;
  a17=(a17*a04);
  a17=(a07+a17);
  a04=1.2000000000000000e+00;
  a04=(a04*a02);
  a17=(a17+a04);
  a06=(a06+a17);
  a17=6.4000000000000012e-01;
  a17=(a17*a11);
  a17=(a06+a17);
  a04=1.6000000000000001e+00;
  a04=(a04*a01);
  a17=(a17+a04);
  a16=(a16+a17);
  a16=(a00+a16);
  a17=arg[1]? arg[1][0] : 0;
  a17=(a17+a11);
  a17=(a17+a00);
  a16=(a16+a17);
  if (res[0]!=0) res[0][0]=a16;
  a01=(a10*a01);
  a06=(a06+a01);
  a12=(a10*a12);
  a06=(a06+a12);
  a15=(a15+a06);
  if (res[0]!=0) res[0][1]=a15;
  a02=(a03*a02);
  a07=(a07+a02);
  a03=(a03*a05);
  a07=(a07+a03);
  a10=(a10*a08);
  a10=(a07+a10);
  a08=(a08*a14);
  a09=(a09*a13);
  a08=(a08-a09);
  a08=(a10+a08);
  if (res[0]!=0) res[0][2]=a08;
  if (res[0]!=0) res[0][3]=a15;
  if (res[0]!=0) res[0][4]=a06;
  if (res[0]!=0) res[0][5]=a10;
  if (res[0]!=0) res[0][6]=a08;
  if (res[0]!=0) res[0][7]=a10;
  if (res[0]!=0) res[0][8]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_inertia_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_inertia_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_inertia_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_inertia_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_inertia_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_inertia_casadi_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int planar3_inertia_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_inertia_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_inertia_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "theta";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_inertia_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "D";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_inertia_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_inertia_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_inertia_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_inertia_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* planar3_coriolis_casadi:(q[3],qd[3],theta[30])->(C[3x3]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37;
  a00=5.0000000000000000e-01;
  a01=arg[2]? arg[2][12] : 0;
  a02=8.0000000000000004e-01;
  a03=arg[1]? arg[1][0] : 0;
  a04=(a02*a03);
  a05=arg[1]? arg[1][1] : 0;
  a06=(a02*a05);
  a04=(a04+a06);
  a06=arg[0]? arg[0][1] : 0;
  a07=cos(a06);
  a08=(a03*a07);
  a04=(a04+a08);
  a07=(a02+a07);
  a05=(a03+a05);
  a08=(a07*a05);
  a08=(a04-a08);
  a09=(a01*a08);
  a10=arg[2]? arg[2][11] : 0;
  a11=arg[2]? arg[2][10] : 0;
  a12=(a11*a07);
  a12=(a10+a12);
  a06=sin(a06);
  a03=(a03*a06);
  a13=(a12*a03);
  a09=(a09+a13);
  a13=(a06*a05);
  a13=(a13-a03);
  a14=(a10*a13);
  a09=(a09-a14);
  a14=(a11*a03);
  a15=(a01*a05);
  a14=(a14-a15);
  a16=(a07*a14);
  a09=(a09-a16);
  a16=(a11*a06);
  a16=(a16-a01);
  a17=(a16*a04);
  a09=(a09-a17);
  a17=(a11*a04);
  a18=(a10*a05);
  a17=(a17+a18);
  a18=(a06*a17);
  a09=(a09+a18);
  a18=arg[2]? arg[2][22] : 0;
  a19=5.9999999999999998e-01;
  a20=arg[1]? arg[1][2] : 0;
  a21=(a19*a20);
  a22=(a19*a05);
  a21=(a21+a22);
  a22=arg[0]? arg[0][2] : 0;
  a23=sin(a22);
  a24=(a03*a23);
  a21=(a21-a24);
  a22=cos(a22);
  a24=(a04*a22);
  a21=(a21+a24);
  a24=(a07*a22);
  a24=(a19+a24);
  a25=(a06*a23);
  a24=(a24-a25);
  a20=(a20+a05);
  a25=(a24*a20);
  a25=(a21-a25);
  a26=(a18*a25);
  a27=(a07*a23);
  a28=(a06*a22);
  a27=(a27+a28);
  a28=arg[2]? arg[2][20] : 0;
  a29=(a28*a21);
  a30=arg[2]? arg[2][21] : 0;
  a31=(a30*a20);
  a29=(a29+a31);
  a31=(a27*a29);
  a26=(a26+a31);
  a31=(a28*a24);
  a31=(a30+a31);
  a32=(a03*a22);
  a33=(a04*a23);
  a32=(a32+a33);
  a33=(a31*a32);
  a26=(a26+a33);
  a33=(a27*a20);
  a33=(a33-a32);
  a34=(a30*a33);
  a26=(a26-a34);
  a34=(a28*a32);
  a35=(a18*a20);
  a34=(a34-a35);
  a36=(a24*a34);
  a26=(a26-a36);
  a36=(a28*a27);
  a36=(a36-a18);
  a37=(a36*a21);
  a26=(a26-a37);
  a37=(a09+a26);
  a16=(a16*a05);
  a16=(a14+a16);
  a13=(a11*a13);
  a16=(a16-a13);
  a13=(a07*a16);
  a37=(a37+a13);
  a25=(a28*a25);
  a25=(a29+a25);
  a31=(a31*a20);
  a25=(a25+a31);
  a31=(a27*a25);
  a37=(a37-a31);
  a36=(a36*a20);
  a36=(a34+a36);
  a33=(a28*a33);
  a36=(a36-a33);
  a33=(a24*a36);
  a37=(a37+a33);
  a08=(a11*a08);
  a08=(a17+a08);
  a12=(a12*a05);
  a08=(a08+a12);
  a08=(a08*a06);
  a37=(a37-a08);
  a37=(a00*a37);
  if (res[0]!=0) res[0][0]=a37;
  a09=(a09+a26);
  a16=(a02*a16);
  a09=(a09+a16);
  a16=-8.0000000000000004e-01;
  a37=(a16*a23);
  a25=(a37*a25);
  a09=(a09+a25);
  a25=(a02*a22);
  a25=(a19+a25);
  a08=(a25*a36);
  a09=(a09+a08);
  a09=(a00*a09);
  if (res[0]!=0) res[0][1]=a09;
  a36=(a19*a36);
  a26=(a26+a36);
  a26=(a00*a26);
  if (res[0]!=0) res[0][2]=a26;
  a26=(a16*a14);
  a36=(a01*a04);
  a26=(a26+a36);
  a36=(a02*a11);
  a36=(a10+a36);
  a09=(a36*a03);
  a26=(a26+a09);
  a10=(a10*a03);
  a26=(a26-a10);
  a16=(a16*a05);
  a04=(a04+a16);
  a01=(a01*a04);
  a26=(a26-a01);
  a01=(a37*a20);
  a01=(a32+a01);
  a16=(2.*a04);
  a10=(a16*a23);
  a09=(2.*a03);
  a08=(a09*a22);
  a10=(a10+a08);
  a01=(a01-a10);
  a10=(a30*a01);
  a08=(a37*a29);
  a10=(a10-a08);
  a08=(a28*a25);
  a08=(a30+a08);
  a12=(a08*a32);
  a10=(a10+a12);
  a16=(a16*a22);
  a09=(a09*a23);
  a16=(a16-a09);
  a09=(a25*a20);
  a09=(a21-a09);
  a16=(a16-a09);
  a09=(a18*a16);
  a10=(a10-a09);
  a09=(a25*a34);
  a10=(a10-a09);
  a09=(a28*a37);
  a09=(a18+a09);
  a23=(a09*a21);
  a10=(a10+a23);
  a23=(a26+a10);
  a03=(a11*a03);
  a14=(a14-a03);
  a14=(a14-a15);
  a07=(a07*a14);
  a23=(a23+a07);
  a16=(a28*a16);
  a16=(a16-a29);
  a08=(a08*a20);
  a16=(a16-a08);
  a08=(a27*a16);
  a23=(a23+a08);
  a01=(a28*a01);
  a01=(a34+a01);
  a09=(a09*a20);
  a01=(a01-a09);
  a09=(a24*a01);
  a23=(a23+a09);
  a11=(a11*a04);
  a11=(a11-a17);
  a36=(a36*a05);
  a11=(a11-a36);
  a11=(a11*a06);
  a23=(a23+a11);
  a23=(a00*a23);
  if (res[0]!=0) res[0][3]=a23;
  a26=(a26+a10);
  a02=(a02*a14);
  a26=(a26+a02);
  a16=(a37*a16);
  a26=(a26-a16);
  a16=(a25*a01);
  a26=(a26+a16);
  a26=(a00*a26);
  if (res[0]!=0) res[0][4]=a26;
  a01=(a19*a01);
  a10=(a10+a01);
  a10=(a00*a10);
  if (res[0]!=0) res[0][5]=a10;
  a10=-5.9999999999999998e-01;
  a01=(a10*a34);
  a26=(a18*a21);
  a01=(a01+a26);
  a26=(a19*a28);
  a26=(a30+a26);
  a16=(a26*a32);
  a01=(a01+a16);
  a30=(a30*a32);
  a01=(a01-a30);
  a10=(a10*a20);
  a21=(a21+a10);
  a18=(a18*a21);
  a01=(a01-a18);
  a21=(a28*a21);
  a21=(a21-a29);
  a26=(a26*a20);
  a21=(a21-a26);
  a27=(a27*a21);
  a27=(a01+a27);
  a28=(a28*a32);
  a34=(a34-a28);
  a34=(a34-a35);
  a24=(a24*a34);
  a27=(a27+a24);
  a27=(a00*a27);
  if (res[0]!=0) res[0][6]=a27;
  a37=(a37*a21);
  a37=(a01-a37);
  a25=(a25*a34);
  a37=(a37+a25);
  a37=(a00*a37);
  if (res[0]!=0) res[0][7]=a37;
  a19=(a19*a34);
  a01=(a01+a19);
  a00=(a00*a01);
  if (res[0]!=0) res[0][8]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_coriolis_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_coriolis_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_coriolis_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_coriolis_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_coriolis_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_coriolis_casadi_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int planar3_coriolis_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_coriolis_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_coriolis_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "theta";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_coriolis_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "C";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_coriolis_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_coriolis_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_coriolis_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_coriolis_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* planar3_gravity_casadi:(q[3],theta[30])->(g[3]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[1]? arg[1][21] : 0;
  a01=arg[0]? arg[0][2] : 0;
  a02=cos(a01);
  a03=arg[0]? arg[0][1] : 0;
  a04=cos(a03);
  a05=9.8100000000000005e+00;
  a06=arg[0]? arg[0][0] : 0;
  a07=cos(a06);
  a05=(a05*a07);
  a07=(a04*a05);
  a03=sin(a03);
  a08=-9.8100000000000005e+00;
  a06=sin(a06);
  a08=(a08*a06);
  a06=(a03*a08);
  a07=(a07+a06);
  a06=(a02*a07);
  a01=sin(a01);
  a09=(a03*a05);
  a10=(a04*a08);
  a09=(a09-a10);
  a10=(a01*a09);
  a06=(a06-a10);
  a00=(a00*a06);
  a10=arg[1]? arg[1][22] : 0;
  a11=(a02*a09);
  a12=(a01*a07);
  a11=(a11+a12);
  a10=(a10*a11);
  a00=(a00-a10);
  a10=5.9999999999999998e-01;
  a12=arg[1]? arg[1][20] : 0;
  a06=(a12*a06);
  a10=(a10*a06);
  a00=(a00+a10);
  a10=arg[1]? arg[1][11] : 0;
  a10=(a10*a07);
  a10=(a00+a10);
  a13=arg[1]? arg[1][12] : 0;
  a13=(a13*a09);
  a10=(a10-a13);
  a13=8.0000000000000004e-01;
  a14=arg[1]? arg[1][10] : 0;
  a07=(a14*a07);
  a15=(a02*a06);
  a07=(a07+a15);
  a12=(a12*a11);
  a11=(a01*a12);
  a07=(a07+a11);
  a13=(a13*a07);
  a10=(a10+a13);
  a13=arg[1]? arg[1][1] : 0;
  a13=(a13*a05);
  a13=(a10+a13);
  a11=arg[1]? arg[1][2] : 0;
  a11=(a11*a08);
  a13=(a13+a11);
  a11=arg[1]? arg[1][0] : 0;
  a11=(a11*a05);
  a07=(a07*a04);
  a11=(a11+a07);
  a14=(a14*a09);
  a02=(a02*a12);
  a14=(a14+a02);
  a01=(a01*a06);
  a14=(a14-a01);
  a14=(a14*a03);
  a11=(a11+a14);
  a13=(a13+a11);
  if (res[0]!=0) res[0][0]=a13;
  if (res[0]!=0) res[0][1]=a10;
  if (res[0]!=0) res[0][2]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_gravity_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_gravity_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_gravity_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_gravity_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_gravity_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_gravity_casadi_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int planar3_gravity_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_gravity_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_gravity_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "theta";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_gravity_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "g";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_gravity_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_gravity_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_gravity_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_gravity_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* planar3_inverse_dynamics_casadi:(q[3],qd[3],qdd[3],theta[30])->(tau[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28;
  a00=arg[3]? arg[3][29] : 0;
  a01=arg[2]? arg[2][2] : 0;
  a02=arg[2]? arg[2][0] : 0;
  a03=arg[2]? arg[2][1] : 0;
  a04=(a02+a03);
  a05=(a01+a04);
  a00=(a00*a05);
  a06=arg[3]? arg[3][21] : 0;
  a07=5.9999999999999998e-01;
  a01=(a07*a01);
  a08=(a07*a04);
  a01=(a01+a08);
  a08=arg[1]? arg[1][1] : 0;
  a09=8.0000000000000004e-01;
  a10=arg[1]? arg[1][0] : 0;
  a11=(a09*a10);
  a12=(a09*a08);
  a11=(a11+a12);
  a12=arg[0]? arg[0][1] : 0;
  a13=cos(a12);
  a14=(a10*a13);
  a11=(a11+a14);
  a14=(a08*a11);
  a15=-9.8100000000000005e+00;
  a16=arg[0]? arg[0][0] : 0;
  a17=sin(a16);
  a15=(a15*a17);
  a17=(a13*a15);
  a14=(a14-a17);
  a12=sin(a12);
  a17=9.8100000000000005e+00;
  a16=cos(a16);
  a17=(a17*a16);
  a17=(a02+a17);
  a16=(a12*a17);
  a14=(a14+a16);
  a16=-8.0000000000000004e-01;
  a16=(a16*a08);
  a18=(a10+a08);
  a16=(a16*a18);
  a14=(a14+a16);
  a16=arg[0]? arg[0][2] : 0;
  a19=sin(a16);
  a20=(a14*a19);
  a01=(a01-a20);
  a20=(a09*a02);
  a03=(a09*a03);
  a20=(a20+a03);
  a03=(a13*a17);
  a20=(a20+a03);
  a03=(a12*a15);
  a20=(a20+a03);
  a03=(a10*a12);
  a08=(a08*a03);
  a20=(a20-a08);
  a16=cos(a16);
  a08=(a20*a16);
  a01=(a01+a08);
  a08=arg[1]? arg[1][2] : 0;
  a21=(a03*a16);
  a22=(a11*a19);
  a21=(a21+a22);
  a22=(a08*a21);
  a01=(a01-a22);
  a22=(a06*a01);
  a00=(a00+a22);
  a22=arg[3]? arg[3][20] : 0;
  a23=(a07*a08);
  a24=(a07*a18);
  a23=(a23+a24);
  a24=(a03*a19);
  a23=(a23-a24);
  a24=(a11*a16);
  a23=(a23+a24);
  a24=(a22*a23);
  a25=(a08+a18);
  a26=(a06*a25);
  a24=(a24+a26);
  a26=(a21*a24);
  a00=(a00+a26);
  a26=arg[3]? arg[3][22] : 0;
  a27=(a08*a23);
  a28=(a14*a16);
  a27=(a27+a28);
  a28=(a20*a19);
  a27=(a27+a28);
  a28=-5.9999999999999998e-01;
  a28=(a28*a08);
  a28=(a28*a25);
  a27=(a27+a28);
  a28=(a26*a27);
  a00=(a00-a28);
  a21=(a22*a21);
  a28=(a26*a25);
  a21=(a21-a28);
  a23=(a23*a21);
  a00=(a00-a23);
  a01=(a22*a01);
  a06=(a06*a05);
  a01=(a01+a06);
  a21=(a25*a21);
  a01=(a01+a21);
  a07=(a07*a01);
  a00=(a00+a07);
  a07=arg[3]? arg[3][19] : 0;
  a07=(a07*a04);
  a07=(a00+a07);
  a21=arg[3]? arg[3][11] : 0;
  a06=(a21*a20);
  a07=(a07+a06);
  a06=arg[3]? arg[3][10] : 0;
  a23=(a06*a11);
  a28=(a21*a18);
  a23=(a23+a28);
  a28=(a03*a23);
  a07=(a07+a28);
  a28=arg[3]? arg[3][12] : 0;
  a08=(a28*a14);
  a07=(a07-a08);
  a03=(a06*a03);
  a08=(a28*a18);
  a03=(a03-a08);
  a11=(a11*a03);
  a07=(a07-a11);
  a20=(a06*a20);
  a21=(a21*a04);
  a20=(a20+a21);
  a03=(a18*a03);
  a20=(a20+a03);
  a03=(a16*a01);
  a20=(a20+a03);
  a22=(a22*a27);
  a26=(a26*a05);
  a22=(a22-a26);
  a25=(a25*a24);
  a22=(a22-a25);
  a25=(a22*a19);
  a20=(a20+a25);
  a09=(a09*a20);
  a07=(a07+a09);
  a09=arg[3]? arg[3][9] : 0;
  a09=(a09*a02);
  a09=(a07+a09);
  a25=arg[3]? arg[3][1] : 0;
  a24=(a25*a17);
  a09=(a09+a24);
  a24=arg[3]? arg[3][2] : 0;
  a15=(a24*a15);
  a09=(a09+a15);
  a24=(a24*a10);
  a15=(a10*a24);
  a09=(a09+a15);
  a15=arg[3]? arg[3][0] : 0;
  a15=(a15*a17);
  a25=(a25*a02);
  a15=(a15+a25);
  a10=(a10*a24);
  a15=(a15-a10);
  a13=(a13*a20);
  a15=(a15+a13);
  a06=(a06*a14);
  a16=(a16*a22);
  a06=(a06+a16);
  a01=(a01*a19);
  a06=(a06-a01);
  a28=(a28*a04);
  a06=(a06-a28);
  a18=(a18*a23);
  a06=(a06-a18);
  a12=(a12*a06);
  a15=(a15+a12);
  a09=(a09+a15);
  if (res[0]!=0) res[0][0]=a09;
  if (res[0]!=0) res[0][1]=a07;
  if (res[0]!=0) res[0][2]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_inverse_dynamics_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_inverse_dynamics_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_inverse_dynamics_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_inverse_dynamics_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_inverse_dynamics_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_inverse_dynamics_casadi_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int planar3_inverse_dynamics_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_inverse_dynamics_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_inverse_dynamics_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "qdd";
    case 3: return "theta";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_inverse_dynamics_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_inverse_dynamics_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_inverse_dynamics_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_inverse_dynamics_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_inverse_dynamics_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* planar3_forward_dynamics_casadi:(q[3],qd[3],tau[3],theta[30])->(qdd[3]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[3]? arg[3][21] : 0;
  a02=arg[0]? arg[0][1] : 0;
  a03=cos(a02);
  a04=9.8100000000000005e+00;
  a05=arg[0]? arg[0][0] : 0;
  a06=cos(a05);
  a04=(a04*a06);
  a06=(a03*a04);
  a02=sin(a02);
  a07=-9.8100000000000005e+00;
  a05=sin(a05);
  a07=(a07*a05);
  a05=(a02*a07);
  a06=(a06+a05);
  a05=arg[1]? arg[1][1] : 0;
  a08=arg[1]? arg[1][0] : 0;
  a09=(a08*a02);
  a10=(a05*a09);
  a06=(a06-a10);
  a10=arg[0]? arg[0][2] : 0;
  a11=cos(a10);
  a12=(a06*a11);
  a13=8.0000000000000004e-01;
  a14=(a13*a08);
  a15=(a13*a05);
  a14=(a14+a15);
  a15=(a08*a03);
  a14=(a14+a15);
  a15=(a05*a14);
  a16=(a03*a07);
  a15=(a15-a16);
  a16=(a02*a04);
  a15=(a15+a16);
  a16=-8.0000000000000004e-01;
  a16=(a16*a05);
  a05=(a08+a05);
  a16=(a16*a05);
  a15=(a15+a16);
  a10=sin(a10);
  a16=(a15*a10);
  a12=(a12-a16);
  a16=arg[1]? arg[1][2] : 0;
  a17=(a09*a11);
  a18=(a14*a10);
  a17=(a17+a18);
  a18=(a16*a17);
  a12=(a12-a18);
  a18=(a01*a12);
  a19=arg[3]? arg[3][20] : 0;
  a20=5.9999999999999998e-01;
  a21=(a20*a16);
  a22=(a20*a05);
  a21=(a21+a22);
  a22=(a09*a10);
  a21=(a21-a22);
  a22=(a14*a11);
  a21=(a21+a22);
  a22=(a19*a21);
  a23=(a16+a05);
  a24=(a01*a23);
  a22=(a22+a24);
  a24=(a17*a22);
  a18=(a18+a24);
  a24=arg[3]? arg[3][22] : 0;
  a25=(a16*a21);
  a26=(a15*a11);
  a25=(a25+a26);
  a26=(a06*a10);
  a25=(a25+a26);
  a26=-5.9999999999999998e-01;
  a26=(a26*a16);
  a26=(a26*a23);
  a25=(a25+a26);
  a26=(a24*a25);
  a18=(a18-a26);
  a17=(a19*a17);
  a26=(a24*a23);
  a17=(a17-a26);
  a21=(a21*a17);
  a18=(a18-a21);
  a12=(a19*a12);
  a17=(a23*a17);
  a12=(a12+a17);
  a17=(a20*a12);
  a18=(a18+a17);
  a17=arg[3]? arg[3][11] : 0;
  a21=(a17*a06);
  a21=(a18+a21);
  a26=arg[3]? arg[3][10] : 0;
  a16=(a26*a14);
  a27=(a17*a05);
  a16=(a16+a27);
  a27=(a09*a16);
  a21=(a21+a27);
  a27=arg[3]? arg[3][12] : 0;
  a28=(a27*a15);
  a21=(a21-a28);
  a09=(a26*a09);
  a28=(a27*a05);
  a09=(a09-a28);
  a14=(a14*a09);
  a21=(a21-a14);
  a06=(a26*a06);
  a14=(a12*a11);
  a06=(a06+a14);
  a09=(a05*a09);
  a06=(a06+a09);
  a25=(a19*a25);
  a23=(a23*a22);
  a25=(a25-a23);
  a23=(a25*a10);
  a06=(a06+a23);
  a23=(a13*a06);
  a21=(a21+a23);
  a23=arg[3]? arg[3][1] : 0;
  a22=(a23*a04);
  a22=(a21+a22);
  a09=arg[3]? arg[3][2] : 0;
  a07=(a09*a07);
  a22=(a22+a07);
  a09=(a09*a08);
  a07=(a08*a09);
  a22=(a22+a07);
  a07=arg[3]? arg[3][0] : 0;
  a04=(a07*a04);
  a08=(a08*a09);
  a04=(a04-a08);
  a06=(a03*a06);
  a04=(a04+a06);
  a15=(a26*a15);
  a25=(a25*a11);
  a15=(a15+a25);
  a12=(a12*a10);
  a15=(a15-a12);
  a05=(a05*a16);
  a15=(a15-a05);
  a15=(a15*a02);
  a04=(a04+a15);
  a22=(a22+a04);
  a00=(a00-a22);
  a22=(a20*a19);
  a22=(a01+a22);
  a04=(a22*a11);
  a15=(a24*a10);
  a04=(a04-a15);
  a17=(a17+a04);
  a26=(a26+a19);
  a15=(a13*a26);
  a15=(a17+a15);
  a05=(a15*a03);
  a24=(a24*a11);
  a10=(a22*a10);
  a24=(a24+a10);
  a27=(a27+a24);
  a27=(a27*a02);
  a05=(a05-a27);
  a23=(a23+a05);
  a27=arg[3]? arg[3][9] : 0;
  a10=arg[3]? arg[3][19] : 0;
  a11=arg[3]? arg[3][29] : 0;
  a16=3.5999999999999999e-01;
  a16=(a16*a19);
  a16=(a11+a16);
  a19=1.2000000000000000e+00;
  a19=(a19*a01);
  a16=(a16+a19);
  a10=(a10+a16);
  a16=6.4000000000000012e-01;
  a16=(a16*a26);
  a16=(a10+a16);
  a19=1.6000000000000001e+00;
  a19=(a19*a17);
  a16=(a16+a19);
  a27=(a27+a16);
  a27=(a23+a27);
  a07=(a07+a26);
  a07=(a07+a23);
  a27=(a27+a07);
  a07=(a00/a27);
  a17=(a13*a17);
  a10=(a10+a17);
  a15=(a13*a15);
  a10=(a10+a15);
  a05=(a05+a10);
  a15=(a05/a27);
  a17=arg[2]? arg[2][1] : 0;
  a17=(a17-a21);
  a21=(a00*a15);
  a17=(a17-a21);
  a21=casadi_sq(a15);
  a21=(a27*a21);
  a10=(a10-a21);
  a21=(a17/a10);
  a01=(a20*a01);
  a11=(a11+a01);
  a20=(a20*a22);
  a11=(a11+a20);
  a13=(a13*a04);
  a13=(a11+a13);
  a04=(a04*a03);
  a24=(a24*a02);
  a04=(a04-a24);
  a04=(a13+a04);
  a04=(a04/a27);
  a05=(a05*a04);
  a13=(a13-a05);
  a13=(a13/a10);
  a05=arg[2]? arg[2][2] : 0;
  a05=(a05-a18);
  a00=(a00*a04);
  a05=(a05-a00);
  a17=(a13*a17);
  a05=(a05-a17);
  a17=casadi_sq(a04);
  a27=(a27*a17);
  a11=(a11-a27);
  a27=casadi_sq(a13);
  a10=(a10*a27);
  a11=(a11-a10);
  a05=(a05/a11);
  a13=(a13*a05);
  a21=(a21-a13);
  a15=(a15*a21);
  a07=(a07-a15);
  a04=(a04*a05);
  a07=(a07-a04);
  if (res[0]!=0) res[0][0]=a07;
  if (res[0]!=0) res[0][1]=a21;
  if (res[0]!=0) res[0][2]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_forward_dynamics_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_forward_dynamics_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_forward_dynamics_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_forward_dynamics_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_forward_dynamics_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_forward_dynamics_casadi_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int planar3_forward_dynamics_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_forward_dynamics_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_forward_dynamics_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "tau";
    case 3: return "theta";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_forward_dynamics_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_forward_dynamics_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_forward_dynamics_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_forward_dynamics_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_forward_dynamics_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* planar3_regressor_casadi:(q[3],qd[3],v[3],vd[3])->(Y[3x30]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20;
  a00=arg[3]? arg[3][0] : 0;
  a01=9.8100000000000005e+00;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a01=(a01*a03);
  a01=(a00+a01);
  if (res[0]!=0) res[0][0]=a01;
  a03=0.;
  if (res[0]!=0) res[0][1]=a03;
  if (res[0]!=0) res[0][2]=a03;
  a04=(a00+a01);
  if (res[0]!=0) res[0][3]=a04;
  if (res[0]!=0) res[0][4]=a03;
  if (res[0]!=0) res[0][5]=a03;
  a04=-9.8100000000000005e+00;
  a02=sin(a02);
  a04=(a04*a02);
  if (res[0]!=0) res[0][6]=a04;
  if (res[0]!=0) res[0][7]=a03;
  if (res[0]!=0) res[0][8]=a03;
  if (res[0]!=0) res[0][9]=a03;
  if (res[0]!=0) res[0][10]=a03;
  if (res[0]!=0) res[0][11]=a03;
  if (res[0]!=0) res[0][12]=a03;
  if (res[0]!=0) res[0][13]=a03;
  if (res[0]!=0) res[0][14]=a03;
  if (res[0]!=0) res[0][15]=a03;
  if (res[0]!=0) res[0][16]=a03;
  if (res[0]!=0) res[0][17]=a03;
  if (res[0]!=0) res[0][18]=a03;
  if (res[0]!=0) res[0][19]=a03;
  if (res[0]!=0) res[0][20]=a03;
  if (res[0]!=0) res[0][21]=a03;
  if (res[0]!=0) res[0][22]=a03;
  if (res[0]!=0) res[0][23]=a03;
  if (res[0]!=0) res[0][24]=a03;
  if (res[0]!=0) res[0][25]=a03;
  if (res[0]!=0) res[0][26]=a03;
  if (res[0]!=0) res[0][27]=a00;
  if (res[0]!=0) res[0][28]=a03;
  if (res[0]!=0) res[0][29]=a03;
  a02=8.0000000000000004e-01;
  a05=arg[0]? arg[0][1] : 0;
  a06=cos(a05);
  a07=(a02+a06);
  a08=(a02*a00);
  a09=arg[3]? arg[3][1] : 0;
  a10=(a02*a09);
  a08=(a08+a10);
  a10=(a06*a01);
  a08=(a08+a10);
  a05=sin(a05);
  a10=(a05*a04);
  a08=(a08+a10);
  a10=arg[2]? arg[2][1] : 0;
  a11=arg[1]? arg[1][0] : 0;
  a12=(a11*a05);
  a13=(a10*a12);
  a08=(a08-a13);
  a13=arg[2]? arg[2][0] : 0;
  a13=(a13+a10);
  a14=(a13*a12);
  a14=(a08+a14);
  a15=(a07*a14);
  a16=(a02*a11);
  a17=arg[1]? arg[1][1] : 0;
  a18=(a02*a17);
  a16=(a16+a18);
  a18=(a11*a06);
  a16=(a16+a18);
  a18=(a10*a16);
  a06=(a06*a04);
  a18=(a18-a06);
  a01=(a05*a01);
  a18=(a18+a01);
  a01=-8.0000000000000004e-01;
  a10=(a01*a10);
  a11=(a11+a17);
  a10=(a10*a11);
  a18=(a18+a10);
  a10=(a13*a16);
  a10=(a18-a10);
  a17=(a05*a10);
  a15=(a15+a17);
  if (res[0]!=0) res[0][30]=a15;
  a15=(a02*a14);
  if (res[0]!=0) res[0][31]=a15;
  if (res[0]!=0) res[0][32]=a03;
  a00=(a00+a09);
  a09=(a07*a00);
  a09=(a14+a09);
  a15=(a13*a11);
  a17=(a05*a15);
  a09=(a09-a17);
  if (res[0]!=0) res[0][33]=a09;
  a09=(a02*a00);
  a14=(a14+a09);
  if (res[0]!=0) res[0][34]=a14;
  if (res[0]!=0) res[0][35]=a03;
  a14=(a07*a15);
  a14=(a10+a14);
  a09=(a05*a00);
  a14=(a14+a09);
  a14=(-a14);
  if (res[0]!=0) res[0][36]=a14;
  a15=(a02*a15);
  a10=(a10+a15);
  a10=(-a10);
  if (res[0]!=0) res[0][37]=a10;
  if (res[0]!=0) res[0][38]=a03;
  if (res[0]!=0) res[0][39]=a03;
  if (res[0]!=0) res[0][40]=a03;
  if (res[0]!=0) res[0][41]=a03;
  if (res[0]!=0) res[0][42]=a03;
  if (res[0]!=0) res[0][43]=a03;
  if (res[0]!=0) res[0][44]=a03;
  if (res[0]!=0) res[0][45]=a03;
  if (res[0]!=0) res[0][46]=a03;
  if (res[0]!=0) res[0][47]=a03;
  if (res[0]!=0) res[0][48]=a03;
  if (res[0]!=0) res[0][49]=a03;
  if (res[0]!=0) res[0][50]=a03;
  if (res[0]!=0) res[0][51]=a03;
  if (res[0]!=0) res[0][52]=a03;
  if (res[0]!=0) res[0][53]=a03;
  if (res[0]!=0) res[0][54]=a03;
  if (res[0]!=0) res[0][55]=a03;
  if (res[0]!=0) res[0][56]=a03;
  if (res[0]!=0) res[0][57]=a00;
  if (res[0]!=0) res[0][58]=a00;
  if (res[0]!=0) res[0][59]=a03;
  a10=arg[0]? arg[0][2] : 0;
  a15=sin(a10);
  a14=(a07*a15);
  a10=cos(a10);
  a09=(a05*a10);
  a14=(a14+a09);
  a09=arg[2]? arg[2][2] : 0;
  a17=5.9999999999999998e-01;
  a06=arg[1]? arg[1][2] : 0;
  a04=(a17*a06);
  a19=(a17*a11);
  a04=(a04+a19);
  a19=(a12*a15);
  a04=(a04-a19);
  a19=(a16*a10);
  a04=(a04+a19);
  a19=(a09*a04);
  a20=(a18*a10);
  a19=(a19+a20);
  a20=(a08*a15);
  a19=(a19+a20);
  a20=-5.9999999999999998e-01;
  a20=(a20*a09);
  a06=(a06+a11);
  a20=(a20*a06);
  a19=(a19+a20);
  a13=(a09+a13);
  a04=(a13*a04);
  a19=(a19-a04);
  a04=(a14*a19);
  a07=(a07*a10);
  a07=(a17+a07);
  a05=(a05*a15);
  a07=(a07-a05);
  a05=arg[3]? arg[3][2] : 0;
  a20=(a17*a05);
  a11=(a17*a00);
  a20=(a20+a11);
  a18=(a18*a15);
  a20=(a20-a18);
  a08=(a08*a10);
  a20=(a20+a08);
  a12=(a12*a10);
  a16=(a16*a15);
  a12=(a12+a16);
  a09=(a09*a12);
  a20=(a20-a09);
  a12=(a13*a12);
  a20=(a20+a12);
  a12=(a07*a20);
  a04=(a04+a12);
  if (res[0]!=0) res[0][60]=a04;
  a02=(a02*a10);
  a02=(a17+a02);
  a10=(a02*a20);
  a01=(a01*a15);
  a15=(a01*a19);
  a10=(a10-a15);
  if (res[0]!=0) res[0][61]=a10;
  a10=(a17*a20);
  if (res[0]!=0) res[0][62]=a10;
  a13=(a13*a06);
  a06=(a14*a13);
  a06=(a20-a06);
  a05=(a05+a00);
  a00=(a07*a05);
  a06=(a06+a00);
  if (res[0]!=0) res[0][63]=a06;
  a06=(a01*a13);
  a06=(a20+a06);
  a00=(a02*a05);
  a06=(a06+a00);
  if (res[0]!=0) res[0][64]=a06;
  a06=(a17*a05);
  a20=(a20+a06);
  if (res[0]!=0) res[0][65]=a20;
  a07=(a07*a13);
  a07=(a19+a07);
  a14=(a14*a05);
  a07=(a07+a14);
  a07=(-a07);
  if (res[0]!=0) res[0][66]=a07;
  a01=(a01*a05);
  a02=(a02*a13);
  a02=(a19+a02);
  a01=(a01-a02);
  if (res[0]!=0) res[0][67]=a01;
  a17=(a17*a13);
  a19=(a19+a17);
  a19=(-a19);
  if (res[0]!=0) res[0][68]=a19;
  if (res[0]!=0) res[0][69]=a03;
  if (res[0]!=0) res[0][70]=a03;
  if (res[0]!=0) res[0][71]=a03;
  if (res[0]!=0) res[0][72]=a03;
  if (res[0]!=0) res[0][73]=a03;
  if (res[0]!=0) res[0][74]=a03;
  if (res[0]!=0) res[0][75]=a03;
  if (res[0]!=0) res[0][76]=a03;
  if (res[0]!=0) res[0][77]=a03;
  if (res[0]!=0) res[0][78]=a03;
  if (res[0]!=0) res[0][79]=a03;
  if (res[0]!=0) res[0][80]=a03;
  if (res[0]!=0) res[0][81]=a03;
  if (res[0]!=0) res[0][82]=a03;
  if (res[0]!=0) res[0][83]=a03;
  if (res[0]!=0) res[0][84]=a03;
  if (res[0]!=0) res[0][85]=a03;
  if (res[0]!=0) res[0][86]=a03;
  if (res[0]!=0) res[0][87]=a05;
  if (res[0]!=0) res[0][88]=a05;
  if (res[0]!=0) res[0][89]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_regressor_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_regressor_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_regressor_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_regressor_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_regressor_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_regressor_casadi_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int planar3_regressor_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_regressor_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_regressor_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "v";
    case 3: return "vd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_regressor_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_regressor_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_regressor_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_regressor_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_regressor_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* planar3_base_regressor_casadi:(q[3],qd[3],v[3],vd[3])->(Yb[3x9]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=arg[3]? arg[3][0] : 0;
  a01=9.8100000000000005e+00;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a01=(a01*a03);
  a01=(a00+a01);
  a03=(a00+a01);
  if (res[0]!=0) res[0][0]=a03;
  a03=0.;
  if (res[0]!=0) res[0][1]=a03;
  if (res[0]!=0) res[0][2]=a03;
  a04=-9.8100000000000005e+00;
  a02=sin(a02);
  a04=(a04*a02);
  if (res[0]!=0) res[0][3]=a04;
  if (res[0]!=0) res[0][4]=a03;
  if (res[0]!=0) res[0][5]=a03;
  if (res[0]!=0) res[0][6]=a00;
  if (res[0]!=0) res[0][7]=a03;
  if (res[0]!=0) res[0][8]=a03;
  a02=8.0000000000000004e-01;
  a05=(a02*a00);
  a06=arg[3]? arg[3][1] : 0;
  a07=(a02*a06);
  a05=(a05+a07);
  a07=arg[0]? arg[0][1] : 0;
  a08=cos(a07);
  a09=(a08*a01);
  a05=(a05+a09);
  a07=sin(a07);
  a09=(a07*a04);
  a05=(a05+a09);
  a09=arg[2]? arg[2][1] : 0;
  a10=arg[1]? arg[1][0] : 0;
  a11=(a10*a07);
  a12=(a09*a11);
  a05=(a05-a12);
  a12=arg[2]? arg[2][0] : 0;
  a12=(a12+a09);
  a13=(a12*a11);
  a13=(a05+a13);
  a14=(a02+a08);
  a00=(a00+a06);
  a06=(a14*a00);
  a06=(a13+a06);
  a15=arg[1]? arg[1][1] : 0;
  a16=(a10+a15);
  a17=(a12*a16);
  a18=(a07*a17);
  a06=(a06-a18);
  if (res[0]!=0) res[0][9]=a06;
  a06=(a02*a00);
  a13=(a13+a06);
  if (res[0]!=0) res[0][10]=a13;
  if (res[0]!=0) res[0][11]=a03;
  a13=(a02*a10);
  a15=(a02*a15);
  a13=(a13+a15);
  a10=(a10*a08);
  a13=(a13+a10);
  a10=(a09*a13);
  a08=(a08*a04);
  a10=(a10-a08);
  a01=(a07*a01);
  a10=(a10+a01);
  a01=-8.0000000000000004e-01;
  a09=(a01*a09);
  a09=(a09*a16);
  a10=(a10+a09);
  a09=(a12*a13);
  a09=(a10-a09);
  a08=(a14*a17);
  a08=(a09+a08);
  a04=(a07*a00);
  a08=(a08+a04);
  a08=(-a08);
  if (res[0]!=0) res[0][12]=a08;
  a17=(a02*a17);
  a09=(a09+a17);
  a09=(-a09);
  if (res[0]!=0) res[0][13]=a09;
  if (res[0]!=0) res[0][14]=a03;
  if (res[0]!=0) res[0][15]=a00;
  if (res[0]!=0) res[0][16]=a00;
  if (res[0]!=0) res[0][17]=a03;
  a03=5.9999999999999998e-01;
  a09=arg[3]? arg[3][2] : 0;
  a17=(a03*a09);
  a08=(a03*a00);
  a17=(a17+a08);
  a08=arg[0]? arg[0][2] : 0;
  a04=sin(a08);
  a15=(a10*a04);
  a17=(a17-a15);
  a08=cos(a08);
  a15=(a05*a08);
  a17=(a17+a15);
  a15=arg[2]? arg[2][2] : 0;
  a06=(a11*a08);
  a18=(a13*a04);
  a06=(a06+a18);
  a18=(a15*a06);
  a17=(a17-a18);
  a12=(a15+a12);
  a06=(a12*a06);
  a17=(a17+a06);
  a06=(a14*a04);
  a18=(a07*a08);
  a06=(a06+a18);
  a18=arg[1]? arg[1][2] : 0;
  a19=(a18+a16);
  a20=(a12*a19);
  a21=(a06*a20);
  a21=(a17-a21);
  a14=(a14*a08);
  a14=(a03+a14);
  a07=(a07*a04);
  a14=(a14-a07);
  a09=(a09+a00);
  a00=(a14*a09);
  a21=(a21+a00);
  if (res[0]!=0) res[0][18]=a21;
  a01=(a01*a04);
  a21=(a01*a20);
  a21=(a17+a21);
  a02=(a02*a08);
  a02=(a03+a02);
  a00=(a02*a09);
  a21=(a21+a00);
  if (res[0]!=0) res[0][19]=a21;
  a21=(a03*a09);
  a17=(a17+a21);
  if (res[0]!=0) res[0][20]=a17;
  a18=(a03*a18);
  a16=(a03*a16);
  a18=(a18+a16);
  a11=(a11*a04);
  a18=(a18-a11);
  a13=(a13*a08);
  a18=(a18+a13);
  a13=(a15*a18);
  a10=(a10*a08);
  a13=(a13+a10);
  a05=(a05*a04);
  a13=(a13+a05);
  a05=-5.9999999999999998e-01;
  a05=(a05*a15);
  a05=(a05*a19);
  a13=(a13+a05);
  a12=(a12*a18);
  a13=(a13-a12);
  a14=(a14*a20);
  a14=(a13+a14);
  a06=(a06*a09);
  a14=(a14+a06);
  a14=(-a14);
  if (res[0]!=0) res[0][21]=a14;
  a01=(a01*a09);
  a02=(a02*a20);
  a02=(a13+a02);
  a01=(a01-a02);
  if (res[0]!=0) res[0][22]=a01;
  a03=(a03*a20);
  a13=(a13+a03);
  a13=(-a13);
  if (res[0]!=0) res[0][23]=a13;
  if (res[0]!=0) res[0][24]=a09;
  if (res[0]!=0) res[0][25]=a09;
  if (res[0]!=0) res[0][26]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_base_regressor_casadi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int planar3_base_regressor_casadi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void planar3_base_regressor_casadi_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void planar3_base_regressor_casadi_incref(void) {
}

CASADI_SYMBOL_EXPORT void planar3_base_regressor_casadi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int planar3_base_regressor_casadi_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int planar3_base_regressor_casadi_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real planar3_base_regressor_casadi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_base_regressor_casadi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "v";
    case 3: return "vd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* planar3_base_regressor_casadi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Yb";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_base_regressor_casadi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* planar3_base_regressor_casadi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int planar3_base_regressor_casadi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int planar3_base_regressor_casadi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}
