/* railhunt generated model "vehicle_bolsterless" -- source sha256: 0fb43ca76afe1dcc9b947773105a7a368f279c34ded198bd0d1c2474f050ee24 */
#ifndef RAILHUNT_VEHICLE_BOLSTERLESS_H
#define RAILHUNT_VEHICLE_BOLSTERLESS_H
#include "vehicle_bolsterless_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[38], u[42], p[40]) */
int vehicle_bolsterless_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_bolsterless_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[38], u[42], p[40]) */
int vehicle_bolsterless_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_bolsterless_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[38], u[42], p[40]) */
int vehicle_bolsterless_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_bolsterless_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[38], u[42], p[40]) */
int vehicle_bolsterless_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_bolsterless_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[38], u[42], p[40]) */
int vehicle_bolsterless_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_bolsterless_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_vehicle_bolsterless_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
