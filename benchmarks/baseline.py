"""Plain numpy right-hand sides, written as a user would from the thesis (appendix code and eqs 3.x, 4.x),
with a forward-difference Jacobian: the baseline the generated code is measured against."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
import thesis_reference as ref  # noqa: E402

P0 = dict(ref.DEFAULTS, b=1.295, m_f=4041.0, m_b=365.0, I_fz=3371.0, I_bz=337.0, k_sy=3.5e5, c_sy=1.75e4,
          k_spsi=3.8e8, c_spsi=2.5e7, T_0=10168.0, C_0=3.5e7, m_c=31900.0, I_cx=1.185e5, I_cz=2.414e6, k_sz=3.8e5,
          c_sz=2.5e4, d_s=1.13, l_s=7.239, h_cs=0.88)


def wheelset_rhs(x, P=P0):
    return ref.rhs(x, P)


def _wheelset(xw, Fs, Ms, P):
    Fy, Mz, rl, rr, phi = ref.contact(xw, P)
    grav = -P["m_w"] * P["g"] * P["lambda_"] * xw[0] / P["a"]
    return np.array([xw[2], xw[3], (Fy + Fs + grav) / P["m_w"], (Mz + Ms) / P["I_wz"],
                     (rl - P["k_rail"] * xw[4]) / P["c_rail"], (rr - P["k_rail"] * xw[5]) / P["c_rail"]]), phi


def _truck(x, car, sgn, P):
    """x: 18 truck states (eq 3.12); car: (y_c, psi_c, phi_c, yd_c, psid_c, phid_c); sgn = +1 front, -1 rear."""
    kpx, kpy, cpx, cpy, dp, b = P["k_px"], P["k_py"], P["c_px"], P["c_py"], P["d_p"], P["b"]
    yF, pF, ydF, pdF, pB, pdB = x[12:18]
    out = np.zeros(18)
    phis = []
    for i, s in ((0, 1), (6, -1)):
        w = x[i:i + 6]
        Fs = (-2 * kpy * w[0] + 2 * kpy * yF + s * 2 * b * kpy * pF - 2 * cpy * w[2] + 2 * cpy * ydF
              + s * 2 * b * cpy * pdF)
        Ms = -2 * dp**2 * kpx * (w[1] - pF) - 2 * dp**2 * cpx * (w[3] - pdF)
        out[i:i + 6], phi = _wheelset(w, Fs, Ms, P)
        phis.append(phi)
    rel = pdF - pdB
    T = P["T_0"] if rel >= P["T_0"] / P["C_0"] else (-P["T_0"] if rel <= -P["T_0"] / P["C_0"] else P["C_0"] * rel)
    yC, pC, _, ydC, pdC, _ = car
    ls = sgn * P["l_s"]
    w1, w2 = x[0:6], x[6:12]
    F = (2 * kpy * (w1[0] + w2[0]) - 4 * kpy * yF + 2 * cpy * (w1[2] + w2[2]) - 4 * cpy * ydF
         + 2 * P["k_sy"] * (yC + ls * pC - yF) + 2 * P["c_sy"] * (ydC + ls * pdC - ydF))
    M = (2 * b * kpy * (w1[0] - w2[0]) + 2 * dp**2 * kpx * (w1[1] + w2[1]) - (4 * dp**2 * kpx + 4 * b**2 * kpy) * pF
         + 2 * b * cpy * (w1[2] - w2[2]) + 2 * dp**2 * cpx * (w1[3] + w2[3]) - (4 * dp**2 * cpx + 4 * b**2 * cpy) * pdF
         - T)
    MB = -P["k_spsi"] * (pB - pC) - P["c_spsi"] * (pdB - pdC) + T
    mfb = P["m_f"] + P["m_b"]
    out[12:18] = [ydF, pdF, (-0.5 * mfb * P["g"] * (phis[0] + phis[1]) + F) / mfb, M / P["I_fz"], pdB, MB / P["I_bz"]]
    return out


def truck_rhs(x, P=P0):
    return _truck(x, np.zeros(6), 0.0, P)


def vehicle_rhs(x, P=P0):
    car = x[36:42]
    yC, pC, phC, ydC, pdC, phdC = car[0], car[1], car[2], car[3], car[4], car[5]
    car6 = (yC, pC, phC, ydC, pdC, phdC)
    out = np.zeros(42)
    out[0:18] = _truck(x[0:18], car6, 1.0, P)
    out[18:36] = _truck(x[18:36], car6, -1.0, P)
    ksy, csy, hcs, ls = P["k_sy"], P["c_sy"], P["h_cs"], P["l_s"]
    F = Mz = Mx = 0.0
    for j, s in ((0, 1), (18, -1)):
        yF, ydF, pB, pdB = x[j + 12], x[j + 14], x[j + 16], x[j + 17]
        Fc = 2 * ksy * (yF - yC) + 2 * csy * (ydF - ydC) - 2 * hcs * (ksy * phC + csy * phdC)
        F += Fc
        Mz += (s * 2 * ls * (ksy * yF + csy * ydF) + P["k_spsi"] * (pB - pC) + P["c_spsi"] * (pdB - pdC)
               - 2 * ls**2 * (ksy * pC + csy * pdC))
        Mx += Fc * hcs - 2 * P["d_s"] ** 2 * (P["k_sz"] * phC + P["c_sz"] * phdC)
    out[36:42] = [ydC, pdC, phdC, (-P["m_c"] * P["g"] * phC + F) / P["m_c"], Mz / P["I_cz"], Mx / P["I_cx"]]
    return out


def fd_jacobian(f, x, f0=None, rel=1e-7):
    f0 = f(x) if f0 is None else f0
    J = np.empty((f0.size, x.size))
    for j in range(x.size):
        h = rel * max(1e-3, abs(x[j]))
        e = x.copy()
        e[j] += h
        J[:, j] = (f(e) - f0) / h
    return J


BASELINES = {"wheelset": wheelset_rhs, "truck": truck_rhs, "vehicle": vehicle_rhs}
