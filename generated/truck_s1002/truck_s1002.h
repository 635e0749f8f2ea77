/* railhunt generated model "truck_s1002" -- source sha256: 40c6f81f0813b22d2c927ea7644c810931c1257015954ed9fa424893d45bfc31 */
#ifndef RAILHUNT_TRUCK_S1002_H
#define RAILHUNT_TRUCK_S1002_H
#include "truck_s1002_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[18], u[18], p[25]) */
int truck_s1002_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_s1002_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[18], u[18], p[25]) */
int truck_s1002_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_s1002_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[18], u[18], p[25]) */
int truck_s1002_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_s1002_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[18], u[18], p[25]) */
int truck_s1002_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_s1002_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[18], u[18], p[25]) */
int truck_s1002_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_s1002_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_truck_s1002_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
