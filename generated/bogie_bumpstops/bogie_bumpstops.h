/* railhunt generated model "bogie_bumpstops" -- source sha256: b7f4d2f5df8eb6c3b69a851e9401f87aa99781ec6c7bca31dd51dd3aae6cc87b */
#ifndef RAILHUNT_BOGIE_BUMPSTOPS_H
#define RAILHUNT_BOGIE_BUMPSTOPS_H
#include "bogie_bumpstops_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[14], u[18], p[32]) */
int bogie_bumpstops_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int bogie_bumpstops_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[14], u[18], p[32]) */
int bogie_bumpstops_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int bogie_bumpstops_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[14], u[18], p[32]) */
int bogie_bumpstops_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int bogie_bumpstops_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[14], u[18], p[32]) */
int bogie_bumpstops_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int bogie_bumpstops_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[14], u[18], p[32]) */
int bogie_bumpstops_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int bogie_bumpstops_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_bogie_bumpstops_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
