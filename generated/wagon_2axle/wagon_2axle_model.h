/* Named indices of railhunt model "wagon_2axle" -- source sha256: 260a3ba422ed5e045d5fd99567d2c944a2a45afd66124056fa66dc900aa00163 */
#ifndef RAILHUNT_WAGON_2AXLE_MODEL_H
#define RAILHUNT_WAGON_2AXLE_MODEL_H
#define RAILHUNT_WAGON_2AXLE_NX 16
#define RAILHUNT_WAGON_2AXLE_NU 18
#define RAILHUNT_WAGON_2AXLE_NP 28
/* states */
#define RAILHUNT_WAGON_2AXLE_X_Y_W1 0  /* wheelset 1 lateral displacement [m] */
#define RAILHUNT_WAGON_2AXLE_X_PSI_W1 1  /* wheelset 1 yaw angle [rad] */
#define RAILHUNT_WAGON_2AXLE_X_YD_W1 2  /* wheelset 1 lateral velocity [m/s] */
#define RAILHUNT_WAGON_2AXLE_X_PSID_W1 3  /* wheelset 1 yaw rate [rad/s] */
#define RAILHUNT_WAGON_2AXLE_X_Y_RAIL_L1 4  /* left rail displacement under wheelset 1 [m] */
#define RAILHUNT_WAGON_2AXLE_X_Y_RAIL_R1 5  /* right rail displacement under wheelset 1 [m] */
#define RAILHUNT_WAGON_2AXLE_X_Y_W2 6  /* wheelset 2 lateral displacement [m] */
#define RAILHUNT_WAGON_2AXLE_X_PSI_W2 7  /* wheelset 2 yaw angle [rad] */
#define RAILHUNT_WAGON_2AXLE_X_YD_W2 8  /* wheelset 2 lateral velocity [m/s] */
#define RAILHUNT_WAGON_2AXLE_X_PSID_W2 9  /* wheelset 2 yaw rate [rad/s] */
#define RAILHUNT_WAGON_2AXLE_X_Y_RAIL_L2 10  /* left rail displacement under wheelset 2 [m] */
#define RAILHUNT_WAGON_2AXLE_X_Y_RAIL_R2 11  /* right rail displacement under wheelset 2 [m] */
#define RAILHUNT_WAGON_2AXLE_X_Y_C 12  /* carbody lateral displacement [m] */
#define RAILHUNT_WAGON_2AXLE_X_PSI_C 13  /* carbody yaw angle [rad] */
#define RAILHUNT_WAGON_2AXLE_X_YD_C 14  /* carbody lateral velocity [m/s] */
#define RAILHUNT_WAGON_2AXLE_X_PSID_C 15  /* carbody yaw rate [rad/s] */
/* inputs */
#define RAILHUNT_WAGON_2AXLE_U_K_PX1 0  /* primary longitudinal stiffness per spring, wheelset 1 [N/m] */
#define RAILHUNT_WAGON_2AXLE_U_K_PX2 1  /* primary longitudinal stiffness per spring, wheelset 2 [N/m] */
#define RAILHUNT_WAGON_2AXLE_U_K_PY1 2  /* primary lateral stiffness per spring, wheelset 1 [N/m] */
#define RAILHUNT_WAGON_2AXLE_U_K_PY2 3  /* primary lateral stiffness per spring, wheelset 2 [N/m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_YL_W1 4  /* rest position of the left rail at wheelset 1 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_YR_W1 5  /* rest position of the right rail at wheelset 1 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_KAPPA_W1 6  /* track curvature 1/R at wheelset 1, positive for a curve to the left [1/m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_CANT_W1 7  /* cant plus cross-level angle at wheelset 1, positive with the right rail higher [rad] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_Y_W1 8  /* lateral offset of the track centreline at wheelset 1 in the vehicle reference frame [m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_PSI_W1 9  /* heading of the track centreline at wheelset 1 in the vehicle reference frame [rad] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_YL_W2 10  /* rest position of the left rail at wheelset 2 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_YR_W2 11  /* rest position of the right rail at wheelset 2 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_KAPPA_W2 12  /* track curvature 1/R at wheelset 2, positive for a curve to the left [1/m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_CANT_W2 13  /* cant plus cross-level angle at wheelset 2, positive with the right rail higher [rad] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_Y_W2 14  /* lateral offset of the track centreline at wheelset 2 in the vehicle reference frame [m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_PSI_W2 15  /* heading of the track centreline at wheelset 2 in the vehicle reference frame [rad] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_KAPPA_C 16  /* track curvature 1/R at the carbody, positive for a curve to the left [1/m] */
#define RAILHUNT_WAGON_2AXLE_U_TRK_CANT_C 17  /* cant plus cross-level angle at the carbody, positive with the right rail higher [rad] */
/* parameters */
#define RAILHUNT_WAGON_2AXLE_P_V 0  /* forward speed [m/s], default 20.0 */
#define RAILHUNT_WAGON_2AXLE_P_G 1  /* acceleration due to gravity [m/s^2], default 9.81 */
#define RAILHUNT_WAGON_2AXLE_P_F11_T 2  /* lateral creep coefficient, tread [N], default 9430000.0 */
#define RAILHUNT_WAGON_2AXLE_P_F12_T 3  /* lateral/spin creep coefficient, tread [N m], default 1200.0 */
#define RAILHUNT_WAGON_2AXLE_P_F22_T 4  /* spin creep coefficient, tread [N m^2], default 1000.0 */
#define RAILHUNT_WAGON_2AXLE_P_F33_T 5  /* longitudinal creep coefficient, tread [N], default 10230000.0 */
#define RAILHUNT_WAGON_2AXLE_P_F11_F 6  /* lateral creep coefficient, flange [N], default 9430000.0 */
#define RAILHUNT_WAGON_2AXLE_P_F12_F 7  /* lateral/spin creep coefficient, flange [N m], default 1200.0 */
#define RAILHUNT_WAGON_2AXLE_P_F22_F 8  /* spin creep coefficient, flange [N m^2], default 1000.0 */
#define RAILHUNT_WAGON_2AXLE_P_F33_F 9  /* longitudinal creep coefficient, flange [N], default 10230000.0 */
#define RAILHUNT_WAGON_2AXLE_P_LAMBDA_ 10  /* wheel conicity (tread slope; gravitational stiffness term) [-], default 0.125 */
#define RAILHUNT_WAGON_2AXLE_P_MUN 11  /* adhesion limit per contact patch used by the thesis code [N], default 12000.0 */
#define RAILHUNT_WAGON_2AXLE_P_N_AXLE 12  /* vertical axle load carried by the wheelset [N], default 100000.0 */
#define RAILHUNT_WAGON_2AXLE_P_R0 13  /* centred rolling radius [m], default 0.3556 */
#define RAILHUNT_WAGON_2AXLE_P_A 14  /* half track gauge (contact point lateral distance) [m], default 0.716 */
#define RAILHUNT_WAGON_2AXLE_P_D_P 15  /* half lateral spacing of the primary longitudinal springs [m], default 0.61 */
#define RAILHUNT_WAGON_2AXLE_P_L_S 16  /* longitudinal distance from carbody centre of mass to truck centre [m], default 4.5 */
#define RAILHUNT_WAGON_2AXLE_P_Y_FC 17  /* flange clearance [m], default 0.008 */
#define RAILHUNT_WAGON_2AXLE_P_Y_FCTOL 18  /* width of the two-point (tread + flange) contact band [m], default 0.001 */
#define RAILHUNT_WAGON_2AXLE_P_M_W 19  /* wheelset mass [kg], default 1751.0 */
#define RAILHUNT_WAGON_2AXLE_P_I_WY 20  /* wheelset pitch moment of inertia [kg m^2], default 130.0 */
#define RAILHUNT_WAGON_2AXLE_P_I_WZ 21  /* wheelset yaw moment of inertia [kg m^2], default 761.0 */
#define RAILHUNT_WAGON_2AXLE_P_M_C 22  /* carbody mass [kg], default 16000.0 */
#define RAILHUNT_WAGON_2AXLE_P_I_CZ 23  /* carbody yaw moment of inertia [kg m^2], default 220000.0 */
#define RAILHUNT_WAGON_2AXLE_P_K_RAIL 24  /* effective lateral rail stiffness [N/m], default 146000000.0 */
#define RAILHUNT_WAGON_2AXLE_P_C_RAIL 25  /* effective lateral rail damping [N s/m], default 146000.0 */
#define RAILHUNT_WAGON_2AXLE_P_C_PX 26  /* primary longitudinal damping (per damper) [N s/m], default 20000.0 */
#define RAILHUNT_WAGON_2AXLE_P_C_PY 27  /* primary lateral damping (per damper) [N s/m], default 20000.0 */
/* outputs */
#define RAILHUNT_WAGON_2AXLE_Y_REGIME_W1 0  /* regime of wheelset 1 [-] */
#define RAILHUNT_WAGON_2AXLE_Y_FN_LT_W1 1  /* FN_LT of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_FN_LF_W1 2  /* FN_LF of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_FN_RT_W1 3  /* FN_RT of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_FN_RF_W1 4  /* FN_RF of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_Y_L_W1 5  /* Y_L of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_Q_L_W1 6  /* Q_L of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_Y_R_W1 7  /* Y_R of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_Q_R_W1 8  /* Q_R of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_YQ_L_W1 9  /* YQ_L of wheelset 1 [-] */
#define RAILHUNT_WAGON_2AXLE_Y_YQ_R_W1 10  /* YQ_R of wheelset 1 [-] */
#define RAILHUNT_WAGON_2AXLE_Y_TG_L_W1 11  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_TG_R_W1 12  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 1 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_REGIME_W2 13  /* regime of wheelset 2 [-] */
#define RAILHUNT_WAGON_2AXLE_Y_FN_LT_W2 14  /* FN_LT of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_FN_LF_W2 15  /* FN_LF of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_FN_RT_W2 16  /* FN_RT of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_FN_RF_W2 17  /* FN_RF of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_Y_L_W2 18  /* Y_L of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_Q_L_W2 19  /* Q_L of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_Y_R_W2 20  /* Y_R of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_Q_R_W2 21  /* Q_R of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_YQ_L_W2 22  /* YQ_L of wheelset 2 [-] */
#define RAILHUNT_WAGON_2AXLE_Y_YQ_R_W2 23  /* YQ_R of wheelset 2 [-] */
#define RAILHUNT_WAGON_2AXLE_Y_TG_L_W2 24  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 2 [N] */
#define RAILHUNT_WAGON_2AXLE_Y_TG_R_W2 25  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 2 [N] */
#endif
