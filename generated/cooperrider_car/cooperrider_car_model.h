/* Named indices of railhunt model "cooperrider_car" -- source sha256: b9fae14beb8c371ee316fff6682c148fafa26b70e99c52af9ce3625d5164e4bc */
#ifndef RAILHUNT_COOPERRIDER_CAR_MODEL_H
#define RAILHUNT_COOPERRIDER_CAR_MODEL_H
#define RAILHUNT_COOPERRIDER_CAR_NX 66
#define RAILHUNT_COOPERRIDER_CAR_NU 42
#define RAILHUNT_COOPERRIDER_CAR_NP 24
/* states */
#define RAILHUNT_COOPERRIDER_CAR_X_Y_W1 0  /* wheelset w1 lateral displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_Z_W1 1  /* wheelset w1 vertical displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHI_W1 2  /* wheelset w1 roll angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSI_W1 3  /* wheelset w1 yaw angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_YD_W1 4  /* wheelset w1 lateral velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_ZD_W1 5  /* wheelset w1 vertical velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHID_W1 6  /* wheelset w1 roll rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSID_W1 7  /* wheelset w1 yaw rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_BETA_W1 8  /* wheelset w1 spin perturbation (spin V/r_c + beta) [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_Y_W2 9  /* wheelset w2 lateral displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_Z_W2 10  /* wheelset w2 vertical displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHI_W2 11  /* wheelset w2 roll angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSI_W2 12  /* wheelset w2 yaw angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_YD_W2 13  /* wheelset w2 lateral velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_ZD_W2 14  /* wheelset w2 vertical velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHID_W2 15  /* wheelset w2 roll rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSID_W2 16  /* wheelset w2 yaw rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_BETA_W2 17  /* wheelset w2 spin perturbation (spin V/r_c + beta) [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_Y_W3 18  /* wheelset w3 lateral displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_Z_W3 19  /* wheelset w3 vertical displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHI_W3 20  /* wheelset w3 roll angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSI_W3 21  /* wheelset w3 yaw angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_YD_W3 22  /* wheelset w3 lateral velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_ZD_W3 23  /* wheelset w3 vertical velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHID_W3 24  /* wheelset w3 roll rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSID_W3 25  /* wheelset w3 yaw rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_BETA_W3 26  /* wheelset w3 spin perturbation (spin V/r_c + beta) [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_Y_W4 27  /* wheelset w4 lateral displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_Z_W4 28  /* wheelset w4 vertical displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHI_W4 29  /* wheelset w4 roll angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSI_W4 30  /* wheelset w4 yaw angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_YD_W4 31  /* wheelset w4 lateral velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_ZD_W4 32  /* wheelset w4 vertical velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHID_W4 33  /* wheelset w4 roll rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSID_W4 34  /* wheelset w4 yaw rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_BETA_W4 35  /* wheelset w4 spin perturbation (spin V/r_c + beta) [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_Y_F1 36  /* truck frame f1 lateral displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_Z_F1 37  /* truck frame f1 vertical displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHI_F1 38  /* truck frame f1 roll angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_CHI_F1 39  /* truck frame f1 pitch angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSI_F1 40  /* truck frame f1 yaw angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_YD_F1 41  /* truck frame f1 lateral velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_ZD_F1 42  /* truck frame f1 vertical velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHID_F1 43  /* truck frame f1 roll rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_CHID_F1 44  /* truck frame f1 pitch rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSID_F1 45  /* truck frame f1 yaw rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_Y_F2 46  /* truck frame f2 lateral displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_Z_F2 47  /* truck frame f2 vertical displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHI_F2 48  /* truck frame f2 roll angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_CHI_F2 49  /* truck frame f2 pitch angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSI_F2 50  /* truck frame f2 yaw angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_YD_F2 51  /* truck frame f2 lateral velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_ZD_F2 52  /* truck frame f2 vertical velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHID_F2 53  /* truck frame f2 roll rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_CHID_F2 54  /* truck frame f2 pitch rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSID_F2 55  /* truck frame f2 yaw rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_Y_C 56  /* carbody c lateral displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_Z_C 57  /* carbody c vertical displacement [m] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHI_C 58  /* carbody c roll angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_CHI_C 59  /* carbody c pitch angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSI_C 60  /* carbody c yaw angle [rad] */
#define RAILHUNT_COOPERRIDER_CAR_X_YD_C 61  /* carbody c lateral velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_ZD_C 62  /* carbody c vertical velocity [m/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PHID_C 63  /* carbody c roll rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_CHID_C 64  /* carbody c pitch rate [rad/s] */
#define RAILHUNT_COOPERRIDER_CAR_X_PSID_C 65  /* carbody c yaw rate [rad/s] */
/* inputs */
#define RAILHUNT_COOPERRIDER_CAR_U_K_PX1 0  /* primary longitudinal stiffness (per spring), wheelset 1 [N/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_K_PX2 1  /* primary longitudinal stiffness (per spring), wheelset 2 [N/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_K_PX3 2  /* primary longitudinal stiffness (per spring), wheelset 3 [N/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_K_PX4 3  /* primary longitudinal stiffness (per spring), wheelset 4 [N/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_K_PY1 4  /* primary lateral stiffness (per spring), wheelset 1 [N/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_K_PY2 5  /* primary lateral stiffness (per spring), wheelset 2 [N/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_K_PY3 6  /* primary lateral stiffness (per spring), wheelset 3 [N/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_K_PY4 7  /* primary lateral stiffness (per spring), wheelset 4 [N/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_YL_W1 8  /* rest position of the left rail at wheelset w1 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_YR_W1 9  /* rest position of the right rail at wheelset w1 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_KAPPA_W1 10  /* track curvature 1/R at wheelset w1, positive for a curve to the left [1/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_CANT_W1 11  /* cant plus cross-level angle at wheelset w1, positive with the right rail higher [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_Y_W1 12  /* lateral offset of the track centreline at wheelset w1 in the vehicle reference frame [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_PSI_W1 13  /* heading of the track centreline at wheelset w1 in the vehicle reference frame [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_YL_W2 14  /* rest position of the left rail at wheelset w2 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_YR_W2 15  /* rest position of the right rail at wheelset w2 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_KAPPA_W2 16  /* track curvature 1/R at wheelset w2, positive for a curve to the left [1/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_CANT_W2 17  /* cant plus cross-level angle at wheelset w2, positive with the right rail higher [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_Y_W2 18  /* lateral offset of the track centreline at wheelset w2 in the vehicle reference frame [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_PSI_W2 19  /* heading of the track centreline at wheelset w2 in the vehicle reference frame [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_YL_W3 20  /* rest position of the left rail at wheelset w3 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_YR_W3 21  /* rest position of the right rail at wheelset w3 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_KAPPA_W3 22  /* track curvature 1/R at wheelset w3, positive for a curve to the left [1/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_CANT_W3 23  /* cant plus cross-level angle at wheelset w3, positive with the right rail higher [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_Y_W3 24  /* lateral offset of the track centreline at wheelset w3 in the vehicle reference frame [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_PSI_W3 25  /* heading of the track centreline at wheelset w3 in the vehicle reference frame [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_YL_W4 26  /* rest position of the left rail at wheelset w4 (alignment plus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_YR_W4 27  /* rest position of the right rail at wheelset w4 (alignment minus half the gauge deviation), positive to the left [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_KAPPA_W4 28  /* track curvature 1/R at wheelset w4, positive for a curve to the left [1/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_CANT_W4 29  /* cant plus cross-level angle at wheelset w4, positive with the right rail higher [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_Y_W4 30  /* lateral offset of the track centreline at wheelset w4 in the vehicle reference frame [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_PSI_W4 31  /* heading of the track centreline at wheelset w4 in the vehicle reference frame [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_KAPPA_C 32  /* track curvature 1/R at carbody c, positive for a curve to the left [1/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_CANT_C 33  /* cant plus cross-level angle at carbody c, positive with the right rail higher [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_KAPPA_F1 34  /* track curvature 1/R at truck frame f1, positive for a curve to the left [1/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_CANT_F1 35  /* cant plus cross-level angle at truck frame f1, positive with the right rail higher [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_Y_F1 36  /* lateral offset of the track centreline at truck frame f1 in the vehicle reference frame [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_PSI_F1 37  /* heading of the track centreline at truck frame f1 in the vehicle reference frame [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_KAPPA_F2 38  /* track curvature 1/R at truck frame f2, positive for a curve to the left [1/m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_CANT_F2 39  /* cant plus cross-level angle at truck frame f2, positive with the right rail higher [rad] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_Y_F2 40  /* lateral offset of the track centreline at truck frame f2 in the vehicle reference frame [m] */
#define RAILHUNT_COOPERRIDER_CAR_U_TRK_PSI_F2 41  /* heading of the track centreline at truck frame f2 in the vehicle reference frame [rad] */
/* parameters */
#define RAILHUNT_COOPERRIDER_CAR_P_V 0  /* forward speed [m/s], default 20.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_G 1  /* acceleration due to gravity [m/s^2], default 9.81 */
#define RAILHUNT_COOPERRIDER_CAR_P_MU 2  /* wheel/rail coefficient of friction [-], default 0.15 */
#define RAILHUNT_COOPERRIDER_CAR_P_M_W 3  /* wheelset mass [kg], default 1022.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_WY 4  /* wheelset pitch moment of inertia [kg m^2], default 80.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_WZ 5  /* wheelset yaw moment of inertia [kg m^2], default 678.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_M_F 6  /* truck frame mass [kg], default 2918.9 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_FZ 7  /* truck frame yaw moment of inertia [kg m^2], default 6780.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_M_C 8  /* carbody mass [kg], default 44388.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_CZ 9  /* carbody yaw moment of inertia [kg m^2], default 500000.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_CX 10  /* carbody roll moment of inertia [kg m^2], default 280000.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_WX 11  /* wheelset roll moment of inertia [kg m^2], default 678.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_FX 12  /* truck frame roll moment of inertia [kg m^2], default 6780.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_FY 13  /* truck frame pitch moment of inertia [kg m^2], default 6780.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_I_CY 14  /* carbody pitch moment of inertia [kg m^2], default 500000.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_E_WR 15  /* Young's modulus of wheel and rail steel [Pa], default 210000000000.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_NU_WR 16  /* Poisson's ratio of wheel and rail steel [-], default 0.27 */
#define RAILHUNT_COOPERRIDER_CAR_P_K_SY 17  /* secondary lateral stiffness (per side) [N/m], default 182300.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_C_SY 18  /* secondary lateral damping (per side) [N s/m], default 29200.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_K_PZ 19  /* primary vertical stiffness (per spring) [N/m], default 3646000.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_K_SX 20  /* secondary longitudinal stiffness (per side) [N/m], default 903350.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_C_SX 21  /* secondary longitudinal damping (per side) [N s/m], default 166669.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_K_SZ 22  /* secondary vertical stiffness (per side) [N/m], default 333300.0 */
#define RAILHUNT_COOPERRIDER_CAR_P_C_SZ 23  /* secondary vertical damping (per side) [N s/m], default 20000.0 */
/* outputs */
#define RAILHUNT_COOPERRIDER_CAR_Y_REGIME_W1 0  /* contact regime of wheelset 1: 0 tread, 2 left flange, 4 right flange (contact angle above 30 degrees) [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_N_L_W1 1  /* normal force of the left wheel of wheelset 1 (Hertz, from its penetration) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Y_L_W1 2  /* lateral force of the left wheel of wheelset 1 on its rail, positive outwards [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q_L_W1 3  /* vertical force (wheel load) of the left wheel of wheelset 1 on its rail [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_YQ_L_W1 4  /* derailment quotient Y/Q of the left wheel of wheelset 1 [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_TG_L_W1 5  /* wear number T gamma (creep force times creepage), left wheel of wheelset 1 [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_N_R_W1 6  /* normal force of the right wheel of wheelset 1 (Hertz, from its penetration) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Y_R_W1 7  /* lateral force of the right wheel of wheelset 1 on its rail, positive outwards [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q_R_W1 8  /* vertical force (wheel load) of the right wheel of wheelset 1 on its rail [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_YQ_R_W1 9  /* derailment quotient Y/Q of the right wheel of wheelset 1 [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_TG_R_W1 10  /* wear number T gamma (creep force times creepage), right wheel of wheelset 1 [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_REGIME_W2 11  /* contact regime of wheelset 2: 0 tread, 2 left flange, 4 right flange (contact angle above 30 degrees) [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_N_L_W2 12  /* normal force of the left wheel of wheelset 2 (Hertz, from its penetration) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Y_L_W2 13  /* lateral force of the left wheel of wheelset 2 on its rail, positive outwards [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q_L_W2 14  /* vertical force (wheel load) of the left wheel of wheelset 2 on its rail [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_YQ_L_W2 15  /* derailment quotient Y/Q of the left wheel of wheelset 2 [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_TG_L_W2 16  /* wear number T gamma (creep force times creepage), left wheel of wheelset 2 [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_N_R_W2 17  /* normal force of the right wheel of wheelset 2 (Hertz, from its penetration) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Y_R_W2 18  /* lateral force of the right wheel of wheelset 2 on its rail, positive outwards [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q_R_W2 19  /* vertical force (wheel load) of the right wheel of wheelset 2 on its rail [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_YQ_R_W2 20  /* derailment quotient Y/Q of the right wheel of wheelset 2 [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_TG_R_W2 21  /* wear number T gamma (creep force times creepage), right wheel of wheelset 2 [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_REGIME_W3 22  /* contact regime of wheelset 3: 0 tread, 2 left flange, 4 right flange (contact angle above 30 degrees) [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_N_L_W3 23  /* normal force of the left wheel of wheelset 3 (Hertz, from its penetration) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Y_L_W3 24  /* lateral force of the left wheel of wheelset 3 on its rail, positive outwards [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q_L_W3 25  /* vertical force (wheel load) of the left wheel of wheelset 3 on its rail [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_YQ_L_W3 26  /* derailment quotient Y/Q of the left wheel of wheelset 3 [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_TG_L_W3 27  /* wear number T gamma (creep force times creepage), left wheel of wheelset 3 [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_N_R_W3 28  /* normal force of the right wheel of wheelset 3 (Hertz, from its penetration) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Y_R_W3 29  /* lateral force of the right wheel of wheelset 3 on its rail, positive outwards [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q_R_W3 30  /* vertical force (wheel load) of the right wheel of wheelset 3 on its rail [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_YQ_R_W3 31  /* derailment quotient Y/Q of the right wheel of wheelset 3 [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_TG_R_W3 32  /* wear number T gamma (creep force times creepage), right wheel of wheelset 3 [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_REGIME_W4 33  /* contact regime of wheelset 4: 0 tread, 2 left flange, 4 right flange (contact angle above 30 degrees) [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_N_L_W4 34  /* normal force of the left wheel of wheelset 4 (Hertz, from its penetration) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Y_L_W4 35  /* lateral force of the left wheel of wheelset 4 on its rail, positive outwards [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q_L_W4 36  /* vertical force (wheel load) of the left wheel of wheelset 4 on its rail [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_YQ_L_W4 37  /* derailment quotient Y/Q of the left wheel of wheelset 4 [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_TG_L_W4 38  /* wear number T gamma (creep force times creepage), left wheel of wheelset 4 [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_N_R_W4 39  /* normal force of the right wheel of wheelset 4 (Hertz, from its penetration) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Y_R_W4 40  /* lateral force of the right wheel of wheelset 4 on its rail, positive outwards [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q_R_W4 41  /* vertical force (wheel load) of the right wheel of wheelset 4 on its rail [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_YQ_R_W4 42  /* derailment quotient Y/Q of the right wheel of wheelset 4 [-] */
#define RAILHUNT_COOPERRIDER_CAR_Y_TG_R_W4 43  /* wear number T gamma (creep force times creepage), right wheel of wheelset 4 [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q0_W1_L 44  /* static vertical load of the left wheel of w1 at rest (the balances' share of the weight) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q0_W1_R 45  /* static vertical load of the right wheel of w1 at rest (the balances' share of the weight) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q0_W2_L 46  /* static vertical load of the left wheel of w2 at rest (the balances' share of the weight) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q0_W2_R 47  /* static vertical load of the right wheel of w2 at rest (the balances' share of the weight) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q0_W3_L 48  /* static vertical load of the left wheel of w3 at rest (the balances' share of the weight) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q0_W3_R 49  /* static vertical load of the right wheel of w3 at rest (the balances' share of the weight) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q0_W4_L 50  /* static vertical load of the left wheel of w4 at rest (the balances' share of the weight) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_Q0_W4_R 51  /* static vertical load of the right wheel of w4 at rest (the balances' share of the weight) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_SZ1_L 52  /* preload of vertical spring sz1_l at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_SZ1_R 53  /* preload of vertical spring sz1_r at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_SZ2_L 54  /* preload of vertical spring sz2_l at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_SZ2_R 55  /* preload of vertical spring sz2_r at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_PZ1_L 56  /* preload of vertical spring pz1_l at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_PZ1_R 57  /* preload of vertical spring pz1_r at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_PZ2_L 58  /* preload of vertical spring pz2_l at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_PZ2_R 59  /* preload of vertical spring pz2_r at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_PZ3_L 60  /* preload of vertical spring pz3_l at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_PZ3_R 61  /* preload of vertical spring pz3_r at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_PZ4_L 62  /* preload of vertical spring pz4_l at rest (on its first body, up) [N] */
#define RAILHUNT_COOPERRIDER_CAR_Y_F0_PZ4_R 63  /* preload of vertical spring pz4_r at rest (on its first body, up) [N] */
#endif
