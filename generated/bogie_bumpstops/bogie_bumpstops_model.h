/* Named indices of railhunt model "bogie_bumpstops" -- source sha256: b7f4d2f5df8eb6c3b69a851e9401f87aa99781ec6c7bca31dd51dd3aae6cc87b */
#ifndef RAILHUNT_BOGIE_BUMPSTOPS_MODEL_H
#define RAILHUNT_BOGIE_BUMPSTOPS_MODEL_H
#define RAILHUNT_BOGIE_BUMPSTOPS_NX 14
#define RAILHUNT_BOGIE_BUMPSTOPS_NU 18
#define RAILHUNT_BOGIE_BUMPSTOPS_NP 32
/* states */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_Y_W1 0  /* wheelset 1 lateral displacement [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_PSI_W1 1  /* wheelset 1 yaw angle [rad] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_YD_W1 2  /* wheelset 1 lateral velocity [m/s] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_PSID_W1 3  /* wheelset 1 yaw rate [rad/s] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_Y_W2 4  /* wheelset 2 lateral displacement [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_PSI_W2 5  /* wheelset 2 yaw angle [rad] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_YD_W2 6  /* wheelset 2 lateral velocity [m/s] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_PSID_W2 7  /* wheelset 2 yaw rate [rad/s] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_Y_F 8  /* truck frame  lateral displacement (bolster moves with it) [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_PSI_F 9  /* truck frame  yaw angle [rad] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_YD_F 10  /* truck frame  lateral velocity [m/s] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_PSID_F 11  /* truck frame  yaw rate [rad/s] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_PSI_B 12  /* bolster  yaw angle [rad] */
#define RAILHUNT_BOGIE_BUMPSTOPS_X_PSID_B 13  /* bolster  yaw rate [rad/s] */
/* inputs */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_K_PX1 0  /* primary longitudinal stiffness per spring, wheelset 1 [N/m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_K_PX2 1  /* primary longitudinal stiffness per spring, wheelset 2 [N/m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_K_PY1 2  /* primary lateral stiffness per spring, wheelset 1 [N/m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_K_PY2 3  /* primary lateral stiffness per spring, wheelset 2 [N/m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_YL_W1 4  /* rest position of the left rail at wheelset 1 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_YR_W1 5  /* rest position of the right rail at wheelset 1 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_KAPPA_W1 6  /* track curvature 1/R at wheelset 1, positive for a curve to the left [1/m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_CANT_W1 7  /* cant plus cross-level angle at wheelset 1, positive with the right rail higher [rad] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_Y_W1 8  /* lateral offset of the track centreline at wheelset 1 in the vehicle reference frame [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_PSI_W1 9  /* heading of the track centreline at wheelset 1 in the vehicle reference frame [rad] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_YL_W2 10  /* rest position of the left rail at wheelset 2 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_YR_W2 11  /* rest position of the right rail at wheelset 2 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_KAPPA_W2 12  /* track curvature 1/R at wheelset 2, positive for a curve to the left [1/m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_CANT_W2 13  /* cant plus cross-level angle at wheelset 2, positive with the right rail higher [rad] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_Y_W2 14  /* lateral offset of the track centreline at wheelset 2 in the vehicle reference frame [m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_PSI_W2 15  /* heading of the track centreline at wheelset 2 in the vehicle reference frame [rad] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_KAPPA_F1 16  /* track curvature 1/R at truck frame 1, positive for a curve to the left [1/m] */
#define RAILHUNT_BOGIE_BUMPSTOPS_U_TRK_CANT_F1 17  /* cant plus cross-level angle at truck frame 1, positive with the right rail higher [rad] */
/* parameters */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_V 0  /* forward speed [m/s], default 20.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_G 1  /* acceleration due to gravity [m/s^2], default 9.81 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_F11_T 2  /* lateral creep coefficient, tread [N], default 9430000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_F12_T 3  /* lateral/spin creep coefficient, tread [N m], default 1200.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_F22_T 4  /* spin creep coefficient, tread [N m^2], default 1000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_F33_T 5  /* longitudinal creep coefficient, tread [N], default 10230000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_LAMBDA_ 6  /* wheel conicity (tread slope; gravitational stiffness term) [-], default 0.1 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_MUN 7  /* adhesion limit per contact patch used by the thesis code [N], default 12000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_N_AXLE 8  /* vertical axle load carried by the wheelset [N], default 100000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_R0 9  /* centred rolling radius [m], default 0.3556 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_A 10  /* half track gauge (contact point lateral distance) [m], default 0.716 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_D_P 11  /* half lateral spacing of the primary longitudinal springs [m], default 0.61 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_B 12  /* half wheelbase of the truck [m], default 1.295 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_Y_FC 13  /* flange clearance [m], default 0.0091 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_M_W 14  /* wheelset mass [kg], default 1751.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_I_WY 15  /* wheelset pitch moment of inertia [kg m^2], default 130.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_I_WZ 16  /* wheelset yaw moment of inertia [kg m^2], default 761.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_M_F 17  /* truck frame mass [kg], default 4041.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_M_B 18  /* bolster mass [kg], default 365.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_I_FZ 19  /* truck frame yaw moment of inertia [kg m^2], default 3371.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_I_BZ 20  /* bolster yaw moment of inertia [kg m^2], default 337.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_C_PX 21  /* primary longitudinal damping (per damper) [N s/m], default 8376.9 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_C_PY 22  /* primary lateral damping (per damper) [N s/m], default 9048.2 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_K_SY 23  /* secondary lateral stiffness (per side) [N/m], default 350000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_C_SY 24  /* secondary lateral damping (per side) [N s/m], default 17500.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_K_SPSI 25  /* secondary torsional (yaw) stiffness [N m/rad], default 380000000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_C_SPSI 26  /* secondary torsional (yaw) damping [N m s/rad], default 25000000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_T_0 27  /* centre-plate breakaway torque [N m], default 10168.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_K_FL 28  /* flange contact stiffness beyond the flange clearance (conical_flange profile) [N/m], default 14600000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_K_BS 29  /* lateral bump-stop stiffness between truck frame and carbody (per truck) [N/m], default 2000000.0 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_D_BS 30  /* lateral bump-stop clearance between truck frame and carbody [m], default 0.02 */
#define RAILHUNT_BOGIE_BUMPSTOPS_P_C_0 31  /* centre-plate viscous yaw damping of the Coulomb band [N m s/rad], default 35000000.0 */
/* outputs */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_REGIME_W1 0  /* regime of wheelset 1 [-] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_FN_LT_W1 1  /* FN_LT of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_FN_LF_W1 2  /* FN_LF of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_FN_RT_W1 3  /* FN_RT of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_FN_RF_W1 4  /* FN_RF of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_Y_L_W1 5  /* Y_L of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_Q_L_W1 6  /* Q_L of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_Y_R_W1 7  /* Y_R of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_Q_R_W1 8  /* Q_R of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_YQ_L_W1 9  /* YQ_L of wheelset 1 [-] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_YQ_R_W1 10  /* YQ_R of wheelset 1 [-] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_TG_L_W1 11  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_TG_R_W1 12  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 1 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_REGIME_W2 13  /* regime of wheelset 2 [-] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_FN_LT_W2 14  /* FN_LT of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_FN_LF_W2 15  /* FN_LF of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_FN_RT_W2 16  /* FN_RT of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_FN_RF_W2 17  /* FN_RF of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_Y_L_W2 18  /* Y_L of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_Q_L_W2 19  /* Q_L of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_Y_R_W2 20  /* Y_R of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_Q_R_W2 21  /* Q_R of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_YQ_L_W2 22  /* YQ_L of wheelset 2 [-] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_YQ_R_W2 23  /* YQ_R of wheelset 2 [-] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_TG_L_W2 24  /* wear number T gamma (creep force times creepage, N = J/m), wheel L of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_TG_R_W2 25  /* wear number T gamma (creep force times creepage, N = J/m), wheel R of wheelset 2 [N] */
#define RAILHUNT_BOGIE_BUMPSTOPS_Y_T_COUL1 26  /* centre-plate torque on bolster 1 (eq 3.8) [N m] */
#endif
