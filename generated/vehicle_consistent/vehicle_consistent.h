/* railhunt generated model "vehicle_consistent" -- source sha256: aa4f5f7522c49bcd379a2e71e852c78594242939e776ed497efeee0a8b30d917 */
#ifndef RAILHUNT_VEHICLE_CONSISTENT_H
#define RAILHUNT_VEHICLE_CONSISTENT_H
#include "vehicle_consistent_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[42], u[42], p[44]) */
int vehicle_consistent_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_consistent_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[42], u[42], p[44]) */
int vehicle_consistent_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_consistent_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[42], u[42], p[44]) */
int vehicle_consistent_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_consistent_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[42], u[42], p[44]) */
int vehicle_consistent_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_consistent_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[42], u[42], p[44]) */
int vehicle_consistent_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_consistent_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_vehicle_consistent_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
