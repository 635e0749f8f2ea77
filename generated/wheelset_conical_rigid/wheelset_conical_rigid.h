/* railhunt generated model "wheelset_conical_rigid" -- source sha256: 192929f4687c6fa873343690d2a1e2fd08b0bb1756905c2ef00af89049417dc9 */
#ifndef RAILHUNT_WHEELSET_CONICAL_RIGID_H
#define RAILHUNT_WHEELSET_CONICAL_RIGID_H
#include "wheelset_conical_rigid_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[4], u[6], p[17]) */
int wheelset_conical_rigid_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_rigid_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[4], u[6], p[17]) */
int wheelset_conical_rigid_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_rigid_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[4], u[6], p[17]) */
int wheelset_conical_rigid_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_rigid_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[4], u[6], p[17]) */
int wheelset_conical_rigid_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_rigid_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[4], u[6], p[17]) */
int wheelset_conical_rigid_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_rigid_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_wheelset_conical_rigid_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
