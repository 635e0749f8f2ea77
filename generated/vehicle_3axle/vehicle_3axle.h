/* railhunt generated model "vehicle_3axle" -- source sha256: 9d13a6e4febb379e0189d933a2b6c4b658db4258e9f5c14ed21e17a3a72ce0b8 */
#ifndef RAILHUNT_VEHICLE_3AXLE_H
#define RAILHUNT_VEHICLE_3AXLE_H
#include "vehicle_3axle_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[54], u[58], p[44]) */
int vehicle_3axle_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_3axle_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[54], u[58], p[44]) */
int vehicle_3axle_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_3axle_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[54], u[58], p[44]) */
int vehicle_3axle_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_3axle_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[54], u[58], p[44]) */
int vehicle_3axle_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_3axle_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[54], u[58], p[44]) */
int vehicle_3axle_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int vehicle_3axle_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_vehicle_3axle_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
