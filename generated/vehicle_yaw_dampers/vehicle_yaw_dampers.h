/* railhunt generated model "vehicle_yaw_dampers" -- source sha256: aa2e26b10c9d1c3d0703e89c917764e0bd90fbe6580c8b9b1b7ed8e0a098aba8 */
#ifndef RAILHUNT_VEHICLE_YAW_DAMPERS_H
#define RAILHUNT_VEHICLE_YAW_DAMPERS_H
#include "vehicle_yaw_dampers_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[42], u[42], p[52]) */
int vehicle_yaw_dampers_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_yaw_dampers_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[42], u[42], p[52]) */
int vehicle_yaw_dampers_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_yaw_dampers_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[42], u[42], p[52]) */
int vehicle_yaw_dampers_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_yaw_dampers_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[42], u[42], p[52]) */
int vehicle_yaw_dampers_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_yaw_dampers_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[42], u[42], p[52]) */
int vehicle_yaw_dampers_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_yaw_dampers_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_vehicle_yaw_dampers_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
