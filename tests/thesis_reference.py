"""Hand transcription of the thesis's single-wheelset code (appendix, `wheelset.m` and its functions) with the
OCR damage repaired as MODEL_NOTES.md says, and the right two-point contact as a true mirror.  Used only by the
tests, to check the *derived* equations against the thesis's own.

`variant` flags switch on the terms that the `consistent` option set changes, written out by hand from the
text's equations 2.19/2.39 and the adhesion limit mu*F_N.
"""

from __future__ import annotations

import math

import numpy as np

DEFAULTS = dict(V=20.0, lambda_=0.125, a=0.716, r0=0.3556, y_fc=0.008, y_fctol=0.001, m_w=1751.0, I_wz=761.0,
                I_wy=130.0, k_rail=14.6e7, c_rail=14.6e4, g=9.81, muN=12000.0, f11=9.43e6, f12=1.2e3, f22=1e3,
                f33=10.23e6, k_px=9.12e5, c_px=8376.9, k_py=5.84e5, c_py=9048.2, d_p=0.61, N_axle=100000.0,
                mu=0.15)


def rolling_radius(u, P):
    """(tread radius, flange radius) at excursion u towards the flange (rolling_radius.m, labels repaired)."""
    rt = P["r0"] + 0.125 * u
    if u <= P["y_fc"]:
        return rt, 0.0
    if u < P["y_fc"] + P["y_fctol"]:
        return rt, 0.3566 + 13700 * (u - 0.008) ** 2
    return rt, 0.3703 + 2.5833 * (u - 0.009)


def contact_angle(u, P):
    dt = math.atan(0.125)
    if u <= P["y_fc"]:
        return dt, 0.0
    if u < P["y_fc"] + P["y_fctol"]:
        return dt, math.atan(0.125 + 2648 * (u - 0.008))
    return dt, math.atan(2.748)


def saturate(fx, fy, mz, limit):
    beta = math.hypot(fx, fy) / limit
    eps = 1 - beta / 3 + beta**2 / 27 if beta < 3 else 1 / beta
    return eps * fx, eps * fy, eps * mz


def creepages(side, r, delta, phi, dphi, x, P):
    """etax, etay, etasp of a patch (side +1 left, -1 right) as `wheelset.m` writes them."""
    V, a, r0 = P["V"], P["a"], P["r0"]
    etax = -side * a * (x[3] / V) + (1 - r / r0)
    etay = ((x[2] / V) - x[1] * (r / r0) + r * dphi / V) / math.cos(delta)
    etasp = ((x[3] / V) + (phi / r0)) * math.cos(delta) - side * (1 / r0) * math.sin(delta)
    return etax, etay, etasp


def patch_forces(side, eta, delta, P, limit):
    fx = -P["f33"] * eta[0]
    fy = -P["f11"] * eta[1] - P["f12"] * eta[2]
    mz = P["f12"] * eta[1] - P["f22"] * eta[2]
    Fx, Fy, Mz = saturate(fx, fy, mz, limit)
    # (Fcx, Fcy, Fcz, Mcy, Mcz) resolved in the track frame, eqs 2.12 / 2.13
    return (Fx, Fy * math.cos(delta), side * Fy * math.sin(delta), -side * Mz * math.sin(delta),
            Mz * math.cos(delta))


def onept_normal(x, dl, dr, rl, rr, cl, cr, P):
    F = -cl[2] - cr[2] + P["m_w"] * P["g"] + P["N_axle"]
    M = (P["a"] * (cr[2] - cl[2]) - rl * (cl[1] - x[1] * cl[0]) - rr * (cr[1] - x[1] * cr[0])
         - x[1] * (cl[3] + cr[3]) - P["I_wy"] * (P["V"] / P["r0"]) * x[3])
    a = P["a"]
    vl = F * (a * math.cos(dr) - rr * math.sin(dr)) + M * math.cos(dr)
    vr = F * (a * math.cos(dl) - rl * math.sin(dl)) - M * math.cos(dl)
    d = 2 * a * math.cos(dl) * math.cos(dr) - rr * math.cos(dl) * math.sin(dr) - rl * math.sin(dl) * math.cos(dr)
    return vl / d, vr / d


def twopt_normal(x, d1, d2, d3, r1, r2, r3, c1, c2, c3, P):
    """Closed form 2.34-2.36 with the lost line F1 = F_Y'' restored (left two-point contact)."""
    a = P["a"]
    F1 = -c1[1] - c2[1] - P["c_rail"] * x[2] - P["k_rail"] * (x[0] - P["y_fc"])
    F2 = -c1[2] - c2[2] - c3[2] + P["N_axle"] + P["m_w"] * P["g"]
    M1 = (-a * (c1[2] + c2[2] - c3[2]) - r1 * (c1[1] - x[1] * c1[0]) - r2 * (c2[1] - x[1] * c2[0])
          - r3 * (c3[1] - x[1] * c3[0]) - x[1] * (c1[3] + c2[3] + c3[3]) - P["I_wy"] * (P["V"] / P["r0"]) * x[3])
    s, c = math.sin, math.cos
    vt = (F1 * (2 * a * c(d2) * c(d3) - r2 * s(d2) * c(d3) - r3 * c(d2) * s(d3))
          + F2 * (s(d2) * (a * c(d3) - r3 * s(d3))) + M1 * s(d2) * c(d3))
    vf = (F1 * (-2 * a * c(d1) * c(d3) + r1 * s(d1) * c(d3) + r3 * c(d1) * s(d3))
          - F2 * (s(d1) * (a * c(d3) - r3 * s(d3))) - M1 * s(d1) * c(d3))
    v = (F1 * (r2 * c(d1) * s(d2) - r1 * s(d1) * c(d2))
         + F2 * (a * (c(d1) * s(d2) - s(d1) * c(d2)) + (r2 - r1) * s(d1) * s(d2))
         - M1 * (c(d1) * s(d2) - s(d1) * c(d2)))
    del2 = ((2 * a * c(d3) - r3 * s(d3)) * (c(d1) * s(d2) - s(d1) * c(d2))
            + (r2 - r1) * s(d1) * s(d2) * c(d3))
    return vt / del2, vf / del2, v / del2


def _left_side(x, P, regime, variant):
    """Left-wheel regimes ('tread', 'two_point', 'flange'); returns (xdot[2:6], details)."""
    a, V, r0 = P["a"], P["V"], P["r0"]
    ul, ur = x[0] - x[4], x[5] - x[0]
    rlt, rlf = rolling_radius(ul, P)
    dlt, dlf = contact_angle(ul, P)
    rr, _ = rolling_radius(ur, P)
    drt, _ = contact_angle(ur, P)
    lim = P["muN"]
    if regime in ("tread", "flange"):
        rl, dl0 = (rlt, dlt) if regime == "tread" else (rlf, dlf)
        phi = (rl - rr) / (2 * a)
        dphi = (math.tan(dl0) + math.tan(drt)) * x[2] / (2 * a)
        dl, dr = dl0 + phi, drt - phi
        el = creepages(1, rl, dl, phi, dphi, x, P)
        er = creepages(-1, rr, dr, phi, dphi, x, P)
        if variant.get("adhesion") == "normal_force":
            cl0 = patch_forces(1, el, dl, P, 1e30)
            cr0 = patch_forces(-1, er, dr, P, 1e30)
            fnl0, fnr0 = onept_normal(x, dl, dr, rl, rr, cl0, cr0, P)
            lims = (P["mu"] * fnl0, P["mu"] * fnr0)
        else:
            lims = (lim, lim)
        cl = patch_forces(1, el, dl, P, lims[0])
        cr = patch_forces(-1, er, dr, P, lims[1])
        fnl, fnr = onept_normal(x, dl, dr, rl, rr, cl, cr, P)
        fnyl, fnyr = -fnl * math.sin(dl), fnr * math.sin(dr)
        Fy = cl[1] + cr[1] + fnyl + fnyr
        Mz = (-P["I_wy"] * V / r0 * dphi - a * (cl[0] - cr[0])
              - x[1] * ((a - rl * math.tan(dl)) * (cl[1] + fnyl) - (a - rr * math.tan(dr)) * (cr[1] + fnyr))
              + cl[4] + cr[4])
        if variant.get("text_yaw"):
            Mz += -phi * (cl[3] + cr[3])
        rail_l, rail_r = -fnyl - cl[1], -fnyr - cr[1]
        return Fy, Mz, rail_l, rail_r, {"FN": (fnl, fnr), "phi": phi}
    # left two-point
    phi = (rlt - rr) / (2 * a)
    dphi = (math.tan(dlf) + math.tan(drt)) * x[2] / (2 * a)
    dtl, dfl, dr = dlt + phi, dlf + phi, drt - phi
    et = creepages(1, rlt, dtl, phi, dphi, x, P)
    ef = creepages(1, rlf, dfl, phi, dphi, x, P)
    er = creepages(-1, rr, dr, phi, dphi, x, P)
    if variant.get("adhesion") == "normal_force":
        c0 = [patch_forces(1, et, dtl, P, 1e30), patch_forces(1, ef, dfl, P, 1e30),
              patch_forces(-1, er, dr, P, 1e30)]
        lims = [P["mu"] * f for f in twopt_normal(x, dtl, dfl, dr, rlt, rlf, rr, *c0, P)]
    else:
        lims = [lim] * 3
    ct = patch_forces(1, et, dtl, P, lims[0])
    cf = patch_forces(1, ef, dfl, P, lims[1])
    cr = patch_forces(-1, er, dr, P, lims[2])
    fnt, fnf, fnr = twopt_normal(x, dtl, dfl, dr, rlt, rlf, rr, ct, cf, cr, P)
    fnyt, fnyf, fnyr = -fnt * math.sin(dtl), -fnf * math.sin(dfl), fnr * math.sin(dr)
    Fy = ct[1] + cf[1] + cr[1] + fnyt + fnyf + fnyr
    Mz = (-P["I_wy"] * V / r0 * dphi - a * (ct[0] + cf[0] - cr[0])
          - x[1] * ((a - rlt * math.tan(dtl)) * (ct[1] + fnyt) + (a - rlf * math.tan(dfl)) * (cf[1] + fnyf)
                    - (a - rr * math.tan(dr)) * (cr[1] + fnyr))
          + ct[4] + cf[4])
    if variant.get("text_yaw"):
        Mz += cr[4] - phi * (ct[3] + cf[3] + cr[3])
    rail_l, rail_r = -fnyt - fnyf - ct[1] - cf[1], -fnyr - cr[1]
    return Fy, Mz, rail_l, rail_r, {"FN": (fnt, fnf, fnr), "phi": phi}


def contact(x, P, variant=None):
    """(F_y, M_z, force on left rail, force on right rail, roll angle) of one wheelset, regime by eq 2.44."""
    variant = variant or {}
    ul, ur = x[0] - x[4], x[5] - x[0]
    yfc, tol = P["y_fc"], P["y_fctol"]
    if ur > yfc:  # right regimes: mirror image of the left ones (eqs 2.42, 2.43)
        xm = np.array([-x[0], -x[1], -x[2], -x[3], -x[5], -x[4]])
        Fy, Mz, rl, rr, d = _left_side(xm, P, "flange" if ur > yfc + tol else "two_point", variant)
        return -Fy, -Mz, -rr, -rl, -d["phi"]
    reg = "flange" if ul > yfc + tol else ("two_point" if ul > yfc else "tread")
    Fy, Mz, rail_l, rail_r, d = _left_side(x, P, reg, variant)
    return Fy, Mz, rail_l, rail_r, d["phi"]


def rhs(x, P=None, variant=None):
    """xdot of the single wheelset, states of eq 2.45, choosing the regime by eq 2.44 as `wheelset.m`."""
    P = dict(DEFAULTS, **(P or {}))
    variant = variant or {}
    x = np.asarray(x, dtype=float)
    ul, ur = x[0] - x[4], x[5] - x[0]
    yfc, tol = P["y_fc"], P["y_fctol"]
    if ur > yfc:  # right regimes: mirror image of the left ones (eqs 2.42, 2.43)
        xm = np.array([-x[0], -x[1], -x[2], -x[3], -x[5], -x[4]])
        Fy, Mz, rl, rr, _ = _left_side(xm, P, "flange" if ur > yfc + tol else "two_point", variant)
        Fy, Mz, rail_l, rail_r = -Fy, -Mz, -rr, -rl
    else:
        reg = "flange" if ul > yfc + tol else ("two_point" if ul > yfc else "tread")
        Fy, Mz, rail_l, rail_r, _ = _left_side(x, P, reg, variant)
    Fs = -2 * P["k_py"] * x[0] - 2 * P["c_py"] * x[2]
    Ms = -2 * P["d_p"] ** 2 * P["k_px"] * x[1] - 2 * P["d_p"] ** 2 * P["c_px"] * x[3]
    grav = -P["m_w"] * P["g"] * P["lambda_"] * x[0] / P["a"]
    return np.array([
        x[2], x[3],
        (Fy + Fs + grav) / P["m_w"],
        (Mz + Ms) / P["I_wz"],
        (rail_l - P["k_rail"] * x[4]) / P["c_rail"],
        (rail_r - P["k_rail"] * x[5]) / P["c_rail"],
    ])
