"""Newton-Euler balances of the bodies (thesis 2.1.3.3, 2.1.4.3; truck and carbody in later topologies)."""

from __future__ import annotations

import sympy as sp

from railhunt.modelgen.options import Options
from railhunt.modelgen.physics.frames import resal_frame, truncate_matrix


def wheelset_gyroscopic(st, phi, phid, p, opts: Options):
    """Gyroscopic moments of the spinning wheelset from its angular momentum in the yaw-roll (Resal) frame.

    H' = diag(I_x, I_y, I_z) (Omega' + theta_dot e_y) with Omega = psi_dot e_z + phi_dot i_psi the frame's
    rotation; dH/dt = dH'/dt + Omega' x H'.  Returns (roll, yaw): the roll balance of the contact moments
    equals ``roll`` (= -I_wy theta_dot psi_dot, the term of eq 2.16) when the roll acceleration is neglected,
    and I_wz psi_ddot = sum M_z - ``yaw`` (``yaw`` = I_wy theta_dot phi_dot, eq 2.19 as the code has it).
    I_x = I_wz by the wheelset's symmetry (section 2.1).
    """
    psi, psid = st.psi, st.psid
    R, yaw_x = resal_frame(psi, phi, small=opts.small_angles)
    Omega = psid * sp.Matrix([0, 0, 1]) + phid * yaw_x
    Om_b = R.T * Omega
    theta_d = p["V"] / p["r0"]
    w_b = Om_b + sp.Matrix([0, theta_d, 0])
    H = sp.diag(p["I_wz"], p["I_wy"], p["I_wz"]) * w_b
    gyro = truncate_matrix(Om_b.cross(H), [psi, phi, psid, phid], order=1)
    return gyro[0], gyro[2]


def gravity_force(p, dy, phi, opts: Options):
    """Lateral gravitational force on a wheelset (N), ``Options.gravity_term``: "conicity" = -m_w g lambda dy / a
    with dy (m) its excursion from the track centreline, on top of what the normal forces carry (code); "roll" =
    -m_w g phi with phi (rad) its roll (text eq 2.18); "none" = 0."""
    return {"conicity": lambda: -p["m_w"] * p["g"] * p["lambda_"] * dy / p["a"],
            "roll": lambda: -p["m_w"] * p["g"] * phi,
            "none": lambda: 0}[opts.gravity_term]()


def wheelset_balances(contact: dict, st, F_susp, M_susp, p, opts: Options, y_track=0, rest=(0, 0)):
    """(y_ddot, psi_ddot, y_rail_L_dot, y_rail_R_dot) of a wheelset from its contact forces and the
    suspension force (N) and moment (N m) acting on it (``F_susp`` includes any other applied lateral force);
    ``y_track`` (m) is the track centreline's lateral position, from which the conicity gravity term counts, and
    ``rest`` the rails' rest positions (m), about which their springs act (``modelgen/physics/track.py``).

    Lateral (2.18/2.38): m_w y_ddot = F_contact + F_susp + gravity term.
    Yaw (2.19/2.39):     I_wz psi_ddot = M_contact + M_susp (contact moment includes the gyroscopic term).
    Massless rails (2.20, 2.21, 2.40, 2.41): C_rail y_rail_dot + K_rail y_rail = force on the rail.
    """
    grav = gravity_force(p, st.y - y_track, contact["phi"], opts)
    ydd = (contact["Fy"] + F_susp + grav) / p["m_w"]
    psidd = (contact["Mz"] + M_susp) / p["I_wz"]
    yrl_d = (contact["F_rail_L"] - p["k_rail"] * (st.yr_l - rest[0])) / p["c_rail"]
    yrr_d = (contact["F_rail_R"] - p["k_rail"] * (st.yr_r - rest[1])) / p["c_rail"]
    return ydd, psidd, yrl_d, yrr_d
