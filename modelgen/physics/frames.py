"""Frames, rotations and the small-angle treatment (thesis 2.1, Figure 2-2).

T is the track frame moving along the centre line at V; the wheelset frame W is reached from T by yaw psi
about z_T, then roll phi about the yawed x axis, then pitch theta about the wheelset axle.  Because the wheelset
is axisymmetric, kinematics are written in the non-spinning (Resal) frame W' = Rz(psi) Rx(phi) with the spin
theta_dot about its y axis.
"""

from __future__ import annotations

import sympy as sp

EPS = sp.Symbol("epsilon_order")


def rot_x(q):
    c, s = sp.cos(q), sp.sin(q)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(q):
    c, s = sp.cos(q), sp.sin(q)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def small_angle_trig(expr, angles):
    """sin(q) -> q, cos(q) -> 1 for the given small angles (thesis 2.1.3.3)."""
    rep = {}
    for q in angles:
        rep[sp.sin(q)] = q
        rep[sp.cos(q)] = sp.Integer(1)
    return expr.xreplace(rep) if hasattr(expr, "xreplace") else expr


def truncate(expr, small, order: int = 1):
    """Drop every monomial of total degree > ``order`` in the ``small`` symbols.

    ``small`` may map a symbol to its order (default 1), so that e.g. a creep force known to be O(eps)
    can be treated as such.
    """
    weights = small if isinstance(small, dict) else {s: 1 for s in small}
    scaled = sp.expand(expr.xreplace({s: s * EPS**w for s, w in weights.items()}))
    return sp.Add(*[scaled.coeff(EPS, k) for k in range(order + 1)])


def truncate_matrix(m, small, order: int = 1):
    return m.applyfunc(lambda e: truncate(e, small, order))


def cross(a, b):
    return sp.Matrix(a).cross(sp.Matrix(b))


def resal_frame(psi, phi, small: bool):
    """Unit vectors i', j', k' (columns, T components) of the yaw-roll frame and its angular velocity
    direction of the roll rate, Rz(psi) e_x."""
    R = rot_z(psi) * rot_x(phi)
    yaw_x = rot_z(psi) * sp.Matrix([1, 0, 0])
    if small:
        R = small_angle_trig(R, (psi, phi))
        yaw_x = small_angle_trig(yaw_x, (psi,))
    return R, yaw_x
