/* railhunt generated model "wheelset_s1002" -- source sha256: 41d19df125a8c47aa7635d6997d12d9f521c2b6823901b5b651d7eba652c3466 */
#ifndef RAILHUNT_WHEELSET_S1002_H
#define RAILHUNT_WHEELSET_S1002_H
#include "wheelset_s1002_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[6], u[6], p[14]) */
int wheelset_s1002_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_s1002_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[6], u[6], p[14]) */
int wheelset_s1002_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_s1002_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[6], u[6], p[14]) */
int wheelset_s1002_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_s1002_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[6], u[6], p[14]) */
int wheelset_s1002_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_s1002_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[6], u[6], p[14]) */
int wheelset_s1002_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_s1002_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_wheelset_s1002_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
