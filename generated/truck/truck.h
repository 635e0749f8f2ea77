/* railhunt generated model "truck" -- source sha256: 4f623659f221b9b33e41657cc9331b1023ca9e4ed20fea10fca7c944d5c353a6 */
#ifndef RAILHUNT_TRUCK_H
#define RAILHUNT_TRUCK_H
#include "truck_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[18], u[18], p[36]) */
int truck_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[18], u[18], p[36]) */
int truck_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[18], u[18], p[36]) */
int truck_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[18], u[18], p[36]) */
int truck_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[18], u[18], p[36]) */
int truck_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_truck_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
