/* Named indices of railhunt model "wheelset_conical_rigid" -- source sha256: 192929f4687c6fa873343690d2a1e2fd08b0bb1756905c2ef00af89049417dc9 */
#ifndef RAILHUNT_WHEELSET_CONICAL_RIGID_MODEL_H
#define RAILHUNT_WHEELSET_CONICAL_RIGID_MODEL_H
#define RAILHUNT_WHEELSET_CONICAL_RIGID_NX 4
#define RAILHUNT_WHEELSET_CONICAL_RIGID_NU 6
#define RAILHUNT_WHEELSET_CONICAL_RIGID_NP 17
/* states */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_X_Y_W1 0  /* wheelset 1 lateral displacement [m] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_X_PSI_W1 1  /* wheelset 1 yaw angle [rad] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_X_YD_W1 2  /* wheelset 1 lateral velocity [m/s] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_X_PSID_W1 3  /* wheelset 1 yaw rate [rad/s] */
/* inputs */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_U_K_PX1 0  /* primary longitudinal stiffness per spring, wheelset 1 [N/m] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_U_K_PY1 1  /* primary lateral stiffness per spring, wheelset 1 [N/m] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_U_TRK_YL_W1 2  /* rest position of the left rail at wheelset 1 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_U_TRK_YR_W1 3  /* rest position of the right rail at wheelset 1 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_U_TRK_KAPPA_W1 4  /* track curvature 1/R at wheelset 1, positive for a curve to the left [1/m] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_U_TRK_CANT_W1 5  /* cant plus cross-level angle at wheelset 1, positive with the right rail higher [rad] */
/* parameters */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_V 0  /* forward speed [m/s], default 20.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_G 1  /* acceleration due to gravity [m/s^2], default 9.81 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_F11_T 2  /* lateral creep coefficient, tread [N], default 9430000.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_F12_T 3  /* lateral/spin creep coefficient, tread [N m], default 1200.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_F22_T 4  /* spin creep coefficient, tread [N m^2], default 1000.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_F33_T 5  /* longitudinal creep coefficient, tread [N], default 10230000.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_LAMBDA_ 6  /* wheel conicity (tread slope; gravitational stiffness term) [-], default 0.125 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_MUN 7  /* adhesion limit per contact patch used by the thesis code [N], default 12000.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_N_AXLE 8  /* vertical axle load carried by the wheelset [N], default 100000.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_R0 9  /* centred rolling radius [m], default 0.3556 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_A 10  /* half track gauge (contact point lateral distance) [m], default 0.716 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_D_P 11  /* half lateral spacing of the primary longitudinal springs [m], default 0.61 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_M_W 12  /* wheelset mass [kg], default 1751.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_I_WY 13  /* wheelset pitch moment of inertia [kg m^2], default 130.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_I_WZ 14  /* wheelset yaw moment of inertia [kg m^2], default 761.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_C_PX 15  /* primary longitudinal damping (per damper) [N s/m], default 83760.0 */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_P_C_PY 16  /* primary lateral damping (per damper) [N s/m], default 45240.0 */
/* outputs */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_REGIME_W1 0  /* contact regime index: 0 tread, 1 left two-point, 2 left flange, 3 right two-point, 4 right flange (eq 2.44) [-] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_REGIME_L_W1 1  /* left wheel: 0 tread, 1 two-point, 2 flange [-] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_REGIME_R_W1 2  /* right wheel: 0 tread, 1 two-point, 2 flange [-] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_U_L_W1 3  /* left wheel excursion towards its flange, y_w - y_rail_L [m] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_U_R_W1 4  /* right wheel excursion towards its flange, y_rail_R - y_w [m] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_PHI_W1 5  /* wheelset roll angle (eq 2.1) [rad] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FN_LT_W1 6  /* normal force, patch LT [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FN_LF_W1 7  /* normal force, patch LF [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FN_RT_W1 8  /* normal force, patch RT [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FN_RF_W1 9  /* normal force, patch RF [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FCX_LT_W1 10  /* longitudinal creep force, patch LT [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FCY_LT_W1 11  /* lateral creep force (track frame), patch LT [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FCX_LF_W1 12  /* longitudinal creep force, patch LF [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FCY_LF_W1 13  /* lateral creep force (track frame), patch LF [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FCX_RT_W1 14  /* longitudinal creep force, patch RT [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FCY_RT_W1 15  /* lateral creep force (track frame), patch RT [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FCX_RF_W1 16  /* longitudinal creep force, patch RF [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_FCY_RF_W1 17  /* lateral creep force (track frame), patch RF [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_Y_L_W1 18  /* lateral force of wheel L on its rail, positive outwards [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_Q_L_W1 19  /* vertical wheel load, wheel L [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_YQ_L_W1 20  /* derailment quotient Y/Q, wheel L [-] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_Y_R_W1 21  /* lateral force of wheel R on its rail, positive outwards [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_Q_R_W1 22  /* vertical wheel load, wheel R [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_YQ_R_W1 23  /* derailment quotient Y/Q, wheel R [-] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_TG_L_W1 24  /* wear number T gamma (creep force times creepage), wheel L [N] */
#define RAILHUNT_WHEELSET_CONICAL_RIGID_Y_TG_R_W1 25  /* wear number T gamma (creep force times creepage), wheel R [N] */
#endif
