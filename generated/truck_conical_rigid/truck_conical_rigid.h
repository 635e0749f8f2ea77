/* railhunt generated model "truck_conical_rigid" -- source sha256: 01c55e65fb60deb035f73ddcbc231b4954067ac72f23ed2a053b3baf3d723804 */
#ifndef RAILHUNT_TRUCK_CONICAL_RIGID_H
#define RAILHUNT_TRUCK_CONICAL_RIGID_H
#include "truck_conical_rigid_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[14], u[18], p[28]) */
int truck_conical_rigid_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_conical_rigid_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[14], u[18], p[28]) */
int truck_conical_rigid_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_conical_rigid_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[14], u[18], p[28]) */
int truck_conical_rigid_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_conical_rigid_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[14], u[18], p[28]) */
int truck_conical_rigid_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_conical_rigid_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[14], u[18], p[28]) */
int truck_conical_rigid_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int truck_conical_rigid_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_truck_conical_rigid_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
