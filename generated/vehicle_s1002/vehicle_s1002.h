/* railhunt generated model "vehicle_s1002" -- source sha256: 5cdc1986d9586075c37b0caf206b8bb9844aed2d828d3beb876f8ff55d20ac2c */
#ifndef RAILHUNT_VEHICLE_S1002_H
#define RAILHUNT_VEHICLE_S1002_H
#include "vehicle_s1002_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[42], u[42], p[33]) */
int vehicle_s1002_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_s1002_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[42], u[42], p[33]) */
int vehicle_s1002_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_s1002_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[42], u[42], p[33]) */
int vehicle_s1002_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_s1002_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[42], u[42], p[33]) */
int vehicle_s1002_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_s1002_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[42], u[42], p[33]) */
int vehicle_s1002_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_s1002_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_vehicle_s1002_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
