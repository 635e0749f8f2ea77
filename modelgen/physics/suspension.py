"""Suspension elements derived from attachment-point geometry.

A linear spring-damper along a fixed track axis connects a point of body A to a point of body B.  Its
elongation is the relative displacement of the two attachment points along the axis, computed from each
body's planar motion (lateral y, yaw psi) to first order; the force acts on both bodies and its moment about
each body's centre follows from the attachment position.  The primary suspension of thesis eqs 2.4, 2.5 and
3.1-3.4 is two longitudinal and two lateral elements at lateral offsets +-d_p.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class PlanarBody:
    """Planar rigid-body motion of a body centre at longitudinal position x0 (m) in the track frame."""

    y: sp.Expr
    psi: sp.Expr
    yd: sp.Expr
    psid: sp.Expr
    x0: sp.Expr = sp.Integer(0)

    def point(self, rx, ry):
        """Displacement (dx, dy) and velocity of the body point at body coordinates (rx, ry), first order."""
        disp = sp.Matrix([-self.psi * ry, self.y + self.psi * rx])
        vel = sp.Matrix([-self.psid * ry, self.yd + self.psid * rx])
        return disp, vel


GROUND = PlanarBody(sp.Integer(0), sp.Integer(0), sp.Integer(0), sp.Integer(0))


def spring_damper(axis: int, k, c, body_a: PlanarBody, ra, body_b: PlanarBody, rb):
    """Force on A (fx, fy) and yaw moment on A about its centre, and the same on B.

    ``axis`` 0 = longitudinal, 1 = lateral; ra, rb are the attachment coordinates (x, y) in each body.
    """
    da, va = body_a.point(*ra)
    db, vb = body_b.point(*rb)
    stretch = da[axis] - db[axis]
    rate = va[axis] - vb[axis]
    f = -k * stretch - c * rate
    fa = [0, 0]
    fa[axis] = f
    m_a = ra[0] * fa[1] - ra[1] * fa[0]
    m_b = -(rb[0] * fa[1] - rb[1] * fa[0])
    return (fa[0], fa[1], m_a), (-fa[0], -fa[1], m_b)


def primary_suspension(wheelset: PlanarBody, frame: PlanarBody, k_px, c_px, k_py, c_py, d_p, x_frame):
    """Lateral force (N) and yaw moment (N m) on the wheelset and on the frame from the primary suspension.

    Two longitudinal and two lateral spring-dampers at lateral offsets +-d_p of the axle; ``x_frame`` is the
    axle's longitudinal position in the frame body (m).
    """
    fy_w = m_w = fy_f = m_f = 0
    for side in (1, -1):
        for axis, k, c in ((0, k_px, c_px), (1, k_py, c_py)):
            (_, fyw, mw), (_, fyf, mf) = spring_damper(axis, k, c, wheelset, (0, side * d_p), frame,
                                                       (x_frame, side * d_p))
            fy_w += fyw
            m_w += mw
            fy_f += fyf
            m_f += mf
    return sp.expand(fy_w), sp.expand(m_w), sp.expand(fy_f), sp.expand(m_f)
