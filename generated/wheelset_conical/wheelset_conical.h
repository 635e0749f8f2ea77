/* railhunt generated model "wheelset_conical" -- source sha256: f6b50ae6c9d9ae5e258bf946ff95e0748012fcd2a9f9b44936c19e6eeb7cb124 */
#ifndef RAILHUNT_WHEELSET_CONICAL_H
#define RAILHUNT_WHEELSET_CONICAL_H
#include "wheelset_conical_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[6], u[6], p[19]) */
int wheelset_conical_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[6], u[6], p[19]) */
int wheelset_conical_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[6], u[6], p[19]) */
int wheelset_conical_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[6], u[6], p[19]) */
int wheelset_conical_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[6], u[6], p[19]) */
int wheelset_conical_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_conical_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_wheelset_conical_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
