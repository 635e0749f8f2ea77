/* railhunt generated model "cooperrider_car" -- source sha256: b9fae14beb8c371ee316fff6682c148fafa26b70e99c52af9ce3625d5164e4bc */
#ifndef RAILHUNT_COOPERRIDER_CAR_H
#define RAILHUNT_COOPERRIDER_CAR_H
#include "cooperrider_car_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[66], u[42], p[24]) */
int cooperrider_car_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int cooperrider_car_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[66], u[42], p[24]) */
int cooperrider_car_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int cooperrider_car_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[66], u[42], p[24]) */
int cooperrider_car_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int cooperrider_car_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[66], u[42], p[24]) */
int cooperrider_car_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int cooperrider_car_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[66], u[42], p[24]) */
int cooperrider_car_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int cooperrider_car_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_cooperrider_car_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
