/* railhunt generated model "vehicle_mixed" -- source sha256: 1417730295a8671a5d16e12ebaa2b08c0c1295d856bb2a6009545546e790f68d */
#ifndef RAILHUNT_VEHICLE_MIXED_H
#define RAILHUNT_VEHICLE_MIXED_H
#include "vehicle_mixed_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[42], u[42], p[48]) */
int vehicle_mixed_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_mixed_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[42], u[42], p[48]) */
int vehicle_mixed_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_mixed_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[42], u[42], p[48]) */
int vehicle_mixed_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_mixed_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[42], u[42], p[48]) */
int vehicle_mixed_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_mixed_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[42], u[42], p[48]) */
int vehicle_mixed_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_mixed_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_vehicle_mixed_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
