/* railhunt generated model "wagon_2axle" -- source sha256: 260a3ba422ed5e045d5fd99567d2c944a2a45afd66124056fa66dc900aa00163 */
#ifndef RAILHUNT_WAGON_2AXLE_H
#define RAILHUNT_WAGON_2AXLE_H
#include "wagon_2axle_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[16], u[18], p[28]) */
int wagon_2axle_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wagon_2axle_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[16], u[18], p[28]) */
int wagon_2axle_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wagon_2axle_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[16], u[18], p[28]) */
int wagon_2axle_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wagon_2axle_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[16], u[18], p[28]) */
int wagon_2axle_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wagon_2axle_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[16], u[18], p[28]) */
int wagon_2axle_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wagon_2axle_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_wagon_2axle_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
