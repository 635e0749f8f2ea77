/* railhunt generated model "wheelset_cone_table" -- source sha256: 44967b7d417d8d5f5b79f650646b2bb39490e42311ad6cf8f3236a091d161ab9 */
#ifndef RAILHUNT_WHEELSET_CONE_TABLE_H
#define RAILHUNT_WHEELSET_CONE_TABLE_H
#include "wheelset_cone_table_model.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

/* rhs(x[6], u[6], p[19]) */
int wheelset_cone_table_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_cone_table_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_x(x[6], u[6], p[19]) */
int wheelset_cone_table_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_cone_table_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_u(x[6], u[6], p[19]) */
int wheelset_cone_table_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_cone_table_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* jac_p(x[6], u[6], p[19]) */
int wheelset_cone_table_jac_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_cone_table_jac_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* outputs(x[6], u[6], p[19]) */
int wheelset_cone_table_outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int wheelset_cone_table_outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);

const char* railhunt_wheelset_cone_table_source_hash(void);
#ifdef __cplusplus
}
#endif
#endif
