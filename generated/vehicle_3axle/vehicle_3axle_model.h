/* Named indices of railhunt model "vehicle_3axle" -- source sha256: 9d13a6e4febb379e0189d933a2b6c4b658db4258e9f5c14ed21e17a3a72ce0b8 */
#ifndef RAILHUNT_VEHICLE_3AXLE_MODEL_H
#define RAILHUNT_VEHICLE_3AXLE_MODEL_H
#define RAILHUNT_VEHICLE_3AXLE_NX 54
#define RAILHUNT_VEHICLE_3AXLE_NU 58
#define RAILHUNT_VEHICLE_3AXLE_NP 44
/* states */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_W1 0  /* wheelset 1 lateral displacement [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_W1 1  /* wheelset 1 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_W1 2  /* wheelset 1 lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_W1 3  /* wheelset 1 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_L1 4  /* left rail displacement under wheelset 1 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_R1 5  /* right rail displacement under wheelset 1 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_W2 6  /* wheelset 2 lateral displacement [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_W2 7  /* wheelset 2 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_W2 8  /* wheelset 2 lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_W2 9  /* wheelset 2 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_L2 10  /* left rail displacement under wheelset 2 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_R2 11  /* right rail displacement under wheelset 2 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_W3 12  /* wheelset 3 lateral displacement [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_W3 13  /* wheelset 3 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_W3 14  /* wheelset 3 lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_W3 15  /* wheelset 3 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_L3 16  /* left rail displacement under wheelset 3 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_R3 17  /* right rail displacement under wheelset 3 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_F1 18  /* truck frame 1 lateral displacement (bolster moves with it) [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_F1 19  /* truck frame 1 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_F1 20  /* truck frame 1 lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_F1 21  /* truck frame 1 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_B1 22  /* bolster 1 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_B1 23  /* bolster 1 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_W4 24  /* wheelset 4 lateral displacement [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_W4 25  /* wheelset 4 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_W4 26  /* wheelset 4 lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_W4 27  /* wheelset 4 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_L4 28  /* left rail displacement under wheelset 4 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_R4 29  /* right rail displacement under wheelset 4 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_W5 30  /* wheelset 5 lateral displacement [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_W5 31  /* wheelset 5 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_W5 32  /* wheelset 5 lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_W5 33  /* wheelset 5 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_L5 34  /* left rail displacement under wheelset 5 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_R5 35  /* right rail displacement under wheelset 5 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_W6 36  /* wheelset 6 lateral displacement [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_W6 37  /* wheelset 6 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_W6 38  /* wheelset 6 lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_W6 39  /* wheelset 6 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_L6 40  /* left rail displacement under wheelset 6 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_RAIL_R6 41  /* right rail displacement under wheelset 6 [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_F2 42  /* truck frame 2 lateral displacement (bolster moves with it) [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_F2 43  /* truck frame 2 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_F2 44  /* truck frame 2 lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_F2 45  /* truck frame 2 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_B2 46  /* bolster 2 yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_B2 47  /* bolster 2 yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_Y_C 48  /* carbody lateral displacement [m] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSI_C 49  /* carbody yaw angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_PHI_C 50  /* carbody roll angle [rad] */
#define RAILHUNT_VEHICLE_3AXLE_X_YD_C 51  /* carbody lateral velocity [m/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PSID_C 52  /* carbody yaw rate [rad/s] */
#define RAILHUNT_VEHICLE_3AXLE_X_PHID_C 53  /* carbody roll rate [rad/s] */
/* inputs */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PX1 0  /* primary longitudinal stiffness per spring, wheelset 1 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PX2 1  /* primary longitudinal stiffness per spring, wheelset 2 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PX3 2  /* primary longitudinal stiffness per spring, wheelset 3 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PX4 3  /* primary longitudinal stiffness per spring, wheelset 4 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PX5 4  /* primary longitudinal stiffness per spring, wheelset 5 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PX6 5  /* primary longitudinal stiffness per spring, wheelset 6 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PY1 6  /* primary lateral stiffness per spring, wheelset 1 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PY2 7  /* primary lateral stiffness per spring, wheelset 2 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PY3 8  /* primary lateral stiffness per spring, wheelset 3 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PY4 9  /* primary lateral stiffness per spring, wheelset 4 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PY5 10  /* primary lateral stiffness per spring, wheelset 5 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_K_PY6 11  /* primary lateral stiffness per spring, wheelset 6 [N/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YL_W1 12  /* rest position of the left rail at wheelset 1 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YR_W1 13  /* rest position of the right rail at wheelset 1 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_W1 14  /* track curvature 1/R at wheelset 1, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_W1 15  /* cant plus cross-level angle at wheelset 1, positive with the right rail higher [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_Y_W1 16  /* lateral offset of the track centreline at wheelset 1 in the vehicle reference frame [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_PSI_W1 17  /* heading of the track centreline at wheelset 1 in the vehicle reference frame [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YL_W2 18  /* rest position of the left rail at wheelset 2 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YR_W2 19  /* rest position of the right rail at wheelset 2 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_W2 20  /* track curvature 1/R at wheelset 2, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_W2 21  /* cant plus cross-level angle at wheelset 2, positive with the right rail higher [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_Y_W2 22  /* lateral offset of the track centreline at wheelset 2 in the vehicle reference frame [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_PSI_W2 23  /* heading of the track centreline at wheelset 2 in the vehicle reference frame [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YL_W3 24  /* rest position of the left rail at wheelset 3 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YR_W3 25  /* rest position of the right rail at wheelset 3 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_W3 26  /* track curvature 1/R at wheelset 3, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_W3 27  /* cant plus cross-level angle at wheelset 3, positive with the right rail higher [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_Y_W3 28  /* lateral offset of the track centreline at wheelset 3 in the vehicle reference frame [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_PSI_W3 29  /* heading of the track centreline at wheelset 3 in the vehicle reference frame [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YL_W4 30  /* rest position of the left rail at wheelset 4 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YR_W4 31  /* rest position of the right rail at wheelset 4 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_W4 32  /* track curvature 1/R at wheelset 4, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_W4 33  /* cant plus cross-level angle at wheelset 4, positive with the right rail higher [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_Y_W4 34  /* lateral offset of the track centreline at wheelset 4 in the vehicle reference frame [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_PSI_W4 35  /* heading of the track centreline at wheelset 4 in the vehicle reference frame [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YL_W5 36  /* rest position of the left rail at wheelset 5 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YR_W5 37  /* rest position of the right rail at wheelset 5 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_W5 38  /* track curvature 1/R at wheelset 5, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_W5 39  /* cant plus cross-level angle at wheelset 5, positive with the right rail higher [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_Y_W5 40  /* lateral offset of the track centreline at wheelset 5 in the vehicle reference frame [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_PSI_W5 41  /* heading of the track centreline at wheelset 5 in the vehicle reference frame [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YL_W6 42  /* rest position of the left rail at wheelset 6 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_YR_W6 43  /* rest position of the right rail at wheelset 6 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_W6 44  /* track curvature 1/R at wheelset 6, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_W6 45  /* cant plus cross-level angle at wheelset 6, positive with the right rail higher [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_Y_W6 46  /* lateral offset of the track centreline at wheelset 6 in the vehicle reference frame [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_PSI_W6 47  /* heading of the track centreline at wheelset 6 in the vehicle reference frame [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_F1 48  /* track curvature 1/R at truck frame 1, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_F1 49  /* cant plus cross-level angle at truck frame 1, positive with the right rail higher [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_Y_F1 50  /* lateral offset of the track centreline at truck frame 1 in the vehicle reference frame [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_PSI_F1 51  /* heading of the track centreline at truck frame 1 in the vehicle reference frame [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_F2 52  /* track curvature 1/R at truck frame 2, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_F2 53  /* cant plus cross-level angle at truck frame 2, positive with the right rail higher [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_Y_F2 54  /* lateral offset of the track centreline at truck frame 2 in the vehicle reference frame [m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_PSI_F2 55  /* heading of the track centreline at truck frame 2 in the vehicle reference frame [rad] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_KAPPA_C 56  /* track curvature 1/R at the carbody, positive for a curve to the left [1/m] */
#define RAILHUNT_VEHICLE_3AXLE_U_TRK_CANT_C 57  /* cant plus cross-level angle at the carbody, positive with the right rail higher [rad] */
/* parameters */
#define RAILHUNT_VEHICLE_3AXLE_P_V 0  /* forward speed [m/s], default 20.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_G 1  /* acceleration due to gravity [m/s^2], default 9.81 */
#define RAILHUNT_VEHICLE_3AXLE_P_F11_T 2  /* lateral creep coefficient, tread [N], default 9430000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_F12_T 3  /* lateral/spin creep coefficient, tread [N m], default 1200.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_F22_T 4  /* spin creep coefficient, tread [N m^2], default 1000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_F33_T 5  /* longitudinal creep coefficient, tread [N], default 10230000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_F11_F 6  /* lateral creep coefficient, flange [N], default 9430000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_F12_F 7  /* lateral/spin creep coefficient, flange [N m], default 1200.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_F22_F 8  /* spin creep coefficient, flange [N m^2], default 1000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_F33_F 9  /* longitudinal creep coefficient, flange [N], default 10230000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_LAMBDA_ 10  /* wheel conicity (tread slope; gravitational stiffness term) [-], default 0.125 */
#define RAILHUNT_VEHICLE_3AXLE_P_MUN 11  /* adhesion limit per contact patch used by the thesis code [N], default 12000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_N_AXLE 12  /* vertical axle load carried by the wheelset [N], default 100000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_R0 13  /* centred rolling radius [m], default 0.3556 */
#define RAILHUNT_VEHICLE_3AXLE_P_A 14  /* half track gauge (contact point lateral distance) [m], default 0.716 */
#define RAILHUNT_VEHICLE_3AXLE_P_D_P 15  /* half lateral spacing of the primary longitudinal springs [m], default 0.61 */
#define RAILHUNT_VEHICLE_3AXLE_P_B 16  /* half wheelbase of the truck [m], default 1.295 */
#define RAILHUNT_VEHICLE_3AXLE_P_D_S 17  /* half lateral spacing of the secondary vertical springs [m], default 1.13 */
#define RAILHUNT_VEHICLE_3AXLE_P_H_CS 18  /* height of the carbody centre of mass above the secondary lateral suspension [m], default 0.88 */
#define RAILHUNT_VEHICLE_3AXLE_P_L_S 19  /* longitudinal distance from carbody centre of mass to truck centre [m], default 7.239 */
#define RAILHUNT_VEHICLE_3AXLE_P_Y_FC 20  /* flange clearance [m], default 0.008 */
#define RAILHUNT_VEHICLE_3AXLE_P_Y_FCTOL 21  /* width of the two-point (tread + flange) contact band [m], default 0.001 */
#define RAILHUNT_VEHICLE_3AXLE_P_M_W 22  /* wheelset mass [kg], default 1751.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_I_WY 23  /* wheelset pitch moment of inertia [kg m^2], default 130.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_I_WZ 24  /* wheelset yaw moment of inertia [kg m^2], default 761.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_M_F 25  /* truck frame mass [kg], default 5500.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_M_B 26  /* bolster mass [kg], default 365.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_I_FZ 27  /* truck frame yaw moment of inertia [kg m^2], default 6000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_I_BZ 28  /* bolster yaw moment of inertia [kg m^2], default 337.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_M_C 29  /* carbody mass [kg], default 47850.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_I_CZ 30  /* carbody yaw moment of inertia [kg m^2], default 2414000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_I_CX 31  /* carbody roll moment of inertia [kg m^2], default 118500.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_K_RAIL 32  /* effective lateral rail stiffness [N/m], default 146000000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_C_RAIL 33  /* effective lateral rail damping [N s/m], default 146000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_C_PX 34  /* primary longitudinal damping (per damper) [N s/m], default 8376.9 */
#define RAILHUNT_VEHICLE_3AXLE_P_C_PY 35  /* primary lateral damping (per damper) [N s/m], default 9048.2 */
#define RAILHUNT_VEHICLE_3AXLE_P_K_SY 36  /* secondary lateral stiffness (per side) [N/m], default 350000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_C_SY 37  /* secondary lateral damping (per side) [N s/m], default 17500.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_K_SPSI 38  /* secondary torsional (yaw) stiffness [N m/rad], default 380000000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_C_SPSI 39  /* secondary torsional (yaw) damping [N m s/rad], default 25000000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_K_SZ 40  /* secondary vertical stiffness (per side) [N/m], default 380000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_C_SZ 41  /* secondary vertical damping (per side) [N s/m], default 25000.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_T_0 42  /* centre-plate breakaway torque [N m], default 10168.0 */
#define RAILHUNT_VEHICLE_3AXLE_P_C_0 43  /* centre-plate viscous yaw damping of the Coulomb band [N m s/rad], default 35000000.0 */
/* outputs */
#define RAILHUNT_VEHICLE_3AXLE_Y_REGIME_W1 0  /* regime of wheelset 1 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LT_W1 1  /* FN_LT of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LF_W1 2  /* FN_LF of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RT_W1 3  /* FN_RT of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RF_W1 4  /* FN_RF of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_L_W1 5  /* Y_L of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_L_W1 6  /* Q_L of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_R_W1 7  /* Y_R of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_R_W1 8  /* Q_R of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_L_W1 9  /* YQ_L of wheelset 1 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_R_W1 10  /* YQ_R of wheelset 1 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_L_W1 11  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_R_W1 12  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 1 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_REGIME_W2 13  /* regime of wheelset 2 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LT_W2 14  /* FN_LT of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LF_W2 15  /* FN_LF of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RT_W2 16  /* FN_RT of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RF_W2 17  /* FN_RF of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_L_W2 18  /* Y_L of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_L_W2 19  /* Q_L of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_R_W2 20  /* Y_R of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_R_W2 21  /* Q_R of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_L_W2 22  /* YQ_L of wheelset 2 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_R_W2 23  /* YQ_R of wheelset 2 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_L_W2 24  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_R_W2 25  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 2 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_REGIME_W3 26  /* regime of wheelset 3 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LT_W3 27  /* FN_LT of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LF_W3 28  /* FN_LF of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RT_W3 29  /* FN_RT of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RF_W3 30  /* FN_RF of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_L_W3 31  /* Y_L of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_L_W3 32  /* Q_L of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_R_W3 33  /* Y_R of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_R_W3 34  /* Q_R of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_L_W3 35  /* YQ_L of wheelset 3 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_R_W3 36  /* YQ_R of wheelset 3 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_L_W3 37  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_R_W3 38  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 3 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_REGIME_W4 39  /* regime of wheelset 4 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LT_W4 40  /* FN_LT of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LF_W4 41  /* FN_LF of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RT_W4 42  /* FN_RT of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RF_W4 43  /* FN_RF of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_L_W4 44  /* Y_L of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_L_W4 45  /* Q_L of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_R_W4 46  /* Y_R of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_R_W4 47  /* Q_R of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_L_W4 48  /* YQ_L of wheelset 4 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_R_W4 49  /* YQ_R of wheelset 4 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_L_W4 50  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_R_W4 51  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 4 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_REGIME_W5 52  /* regime of wheelset 5 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LT_W5 53  /* FN_LT of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LF_W5 54  /* FN_LF of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RT_W5 55  /* FN_RT of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RF_W5 56  /* FN_RF of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_L_W5 57  /* Y_L of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_L_W5 58  /* Q_L of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_R_W5 59  /* Y_R of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_R_W5 60  /* Q_R of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_L_W5 61  /* YQ_L of wheelset 5 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_R_W5 62  /* YQ_R of wheelset 5 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_L_W5 63  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_R_W5 64  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 5 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_REGIME_W6 65  /* regime of wheelset 6 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LT_W6 66  /* FN_LT of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_LF_W6 67  /* FN_LF of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RT_W6 68  /* FN_RT of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_FN_RF_W6 69  /* FN_RF of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_L_W6 70  /* Y_L of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_L_W6 71  /* Q_L of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Y_R_W6 72  /* Y_R of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_Q_R_W6 73  /* Q_R of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_L_W6 74  /* YQ_L of wheelset 6 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_YQ_R_W6 75  /* YQ_R of wheelset 6 [-] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_L_W6 76  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_TG_R_W6 77  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 6 [N] */
#define RAILHUNT_VEHICLE_3AXLE_Y_T_COUL1 78  /* centre-plate torque on bolster 1 (eq 3.8) [N m] */
#define RAILHUNT_VEHICLE_3AXLE_Y_T_COUL2 79  /* centre-plate torque on bolster 2 (eq 3.8) [N m] */
#endif
