/* railhunt generated model "wheelset_consistent" -- source sha256: 857c7307ee2da986ee78f329568e24d5c6c994b4ebecf5b70c8a56010759975c */
#ifndef RAILHUNT_WHEELSET_CONSISTENT_H
#define RAILHUNT_WHEELSET_CONSISTENT_H
#include "wheelset_consistent_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[6], u[6], p[25]) */
int wheelset_consistent_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_consistent_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[6], u[6], p[25]) */
int wheelset_consistent_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_consistent_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[6], u[6], p[25]) */
int wheelset_consistent_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_consistent_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[6], u[6], p[25]) */
int wheelset_consistent_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_consistent_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[6], u[6], p[25]) */
int wheelset_consistent_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_consistent_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_wheelset_consistent_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
