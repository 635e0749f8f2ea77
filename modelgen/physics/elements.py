"""Suspension elements of a spec between attachment points of two bodies (``[[elements]]``, docs/spec.md).

Each element connects a point of body A to a point of body B; its force follows from the relative motion of
the two points, and its generalised forces on the bodies' coordinates from virtual work (the force times the
derivative of its point's displacement with respect to each coordinate), so that every element is reciprocal
by construction.  The kinematics are those of the thesis's suspensions, to first order in the small
coordinates (eqs 3.1-3.4, 4.1-4.11): a body has lateral y, yaw psi and roll phi
(each possibly absent), the track's lateral offset and heading at the body are added (curved suspension
geometry, ``modelgen/physics/track.py``), and a point at body coordinates (x, y, z) -- x forward, y to the left, z up,
metres from the body's centre of mass -- moves by

    longitudinal  dx = chi z - psi y
    lateral       dy = y_body + psi x - phi z
    vertical      dz = z_body + phi y - chi x

with the bounce z_body and pitch chi of a three-dimensional body (layout "spatial"; a planar body has neither,
and its terms are the thesis's).  A preloaded element (a vertical spring carrying its share of the weight,
``modelgen/assembly/spatial.py``) also needs the second-order vertical displacement of its points, the
-(phi^2 + chi^2) z / 2 of the z row of the yaw-pitch-roll rotation Rz(psi) Ry(chi) Rx(phi): a constant force
at a point that rises or falls as the body rolls or pitches has the geometric stiffness of that potential (a
carbody standing on springs below its centre of mass is an inverted pendulum; ``BodyMotion.rise``).

The thesis's secondary lateral attachment h_cs below the carbody's centre of mass is the point z = -h_cs, and
its secondary vertical springs at +-d_s are two z elements at y = +-d_s (-2 k_sz d_s^2 phi, eq 4.11).

Kinds (their parameters are per element, ``k_e@<name>``):

* ``spring_damper`` along ``axis`` x, y or z: F = -k_e s - c_e s' with s the stretch d_A - d_B (N/m, N s/m);
* ``bump_stop``, lateral: no force within +-d_e of the stretch, then k_e beyond it;
* ``yaw_spring_damper``: moment -k_e_yaw (psi_A - psi_B) - c_e_yaw (psi_A' - psi_B') (N m/rad, N m s/rad);
* ``centre_plate``: the Coulomb-viscous yaw friction of eq 3.8 (T_0, C_0) on the relative yaw rate.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

KINDS = ("spring_damper", "bump_stop", "yaw_spring_damper", "centre_plate")
#: a spring k_e and a damper c_e in series along an axis (a yaw damper with its end stiffness): the damper's
#: extension e is a state of the model, c_e e' = k_e (s - e), and the force on the bodies -k_e (s - e)
#: (three-dimensional specs, ``modelgen/assembly/spatial.py``)
SERIES = "series_spring_damper"
AXES = ("x", "y", "z")
#: the parameters of each kind (registry bases; each element has its own, ``k_e@<name>``)
PARAMETERS = {
    SERIES: ("k_e", "c_e"),
    "spring_damper": ("k_e", "c_e"),
    "bump_stop": ("k_e", "d_e"),
    "yaw_spring_damper": ("k_e_yaw", "c_e_yaw"),
    "centre_plate": ("T_0", "C_0"),
}
#: the element table's key for each parameter
KEYS = {"k_e": "k", "c_e": "c", "d_e": "clearance", "k_e_yaw": "k", "c_e_yaw": "c", "T_0": "T_0", "C_0": "C_0"}


@dataclass(frozen=True)
class Element:
    name: str
    kind: str
    bodies: tuple[str, str]
    points: tuple[tuple[float, float, float], tuple[float, float, float]]  # m, in each body's frame
    axis: str = "y"
    #: (registry base, parameter name) of each parameter named in the spec (a spatial spec's ``k = "k_sy"``);
    #: an absent one is the element's own, ``k_e@<name>``
    parameters: tuple = ()

    def parameter(self, base: str) -> str:
        return dict(self.parameters).get(base, f"{base}@{self.name}")


@dataclass(frozen=True)
class BodyMotion:
    """A body's coordinates (sympy; 0 where it lacks the freedom) and the track's offset and heading at it."""

    y: sp.Expr
    psi: sp.Expr
    phi: sp.Expr
    yd: sp.Expr
    psid: sp.Expr
    phid: sp.Expr
    lateral: sp.Expr = sp.Integer(0)
    heading: sp.Expr = sp.Integer(0)
    #: bounce and pitch of a three-dimensional body, and their rates (0 for a planar one)
    z: sp.Expr = sp.Integer(0)
    chi: sp.Expr = sp.Integer(0)
    zd: sp.Expr = sp.Integer(0)
    chid: sp.Expr = sp.Integer(0)

    def point(self, axis: str, r) -> tuple[sp.Expr, sp.Expr]:
        """Displacement (m) and velocity (m/s) along ``axis`` of the body point ``r`` = (x, y, z), to first order."""
        rx, ry, rz = _coords(r)
        psi = self.psi + self.heading
        if axis == "x":
            return self.chi * rz - psi * ry, self.chid * rz - self.psid * ry
        if axis == "y":
            return self.y + self.lateral + psi * rx - self.phi * rz, self.yd + self.psid * rx - self.phid * rz
        return self.z + self.phi * ry - self.chi * rx, self.zd + self.phid * ry - self.chid * rx

    def rise(self, r) -> sp.Expr:
        """The second-order part of the vertical displacement (m) of the body point ``r``: -(phi^2 + chi^2) z / 2
        (the z row of Rz(psi) Ry(chi) Rx(phi) to second order; yaw does not enter it)."""
        rz = _coords(r)[2]
        return -(self.phi ** 2 + self.chi ** 2) * rz / 2


def _coords(r) -> tuple:
    return tuple(sp.nsimplify(v) if isinstance(v, (int, float)) else sp.sympify(v) for v in r)


FIXED = BodyMotion(*(sp.Integer(0),) * 6)


def _coordinates(m: BodyMotion) -> set:
    return {s for e in (m.y, m.psi, m.phi, m.z, m.chi) for s in sp.sympify(e).free_symbols}


def spring_damper_forces(a: BodyMotion, ra, b: BodyMotion, rb, axis: str, k, c) -> dict:
    """{coordinate: generalised force} of a linear spring-damper along ``axis`` between point ``ra`` of body a and
    ``rb`` of body b (body coordinates (x, y, z), m; symbols allowed): F = -k s - c s' on the stretch
    s = d_a - d_b, and on each coordinate q of either body F times the derivative of its point's displacement
    with respect to q (virtual work)."""
    da, va = a.point(axis, ra)
    db, vb = b.point(axis, rb)
    force = -k * (da - db) - c * (va - vb)
    q: dict = {}
    for body, d, sign in ((a, da, 1), (b, db, -1)):
        for s in _coordinates(body):
            q[s] = q.get(s, 0) + sp.expand(sign * force * sp.diff(d, s))
    return q


def primary_suspension(wheelset: BodyMotion, frame: BodyMotion, k_px, c_px, k_py, c_py, d_p, x_frame) -> dict:
    """{coordinate: generalised force} of a primary suspension (thesis eqs 2.4, 2.5, 3.1-3.4): a longitudinal
    (k_px, c_px) and a lateral (k_py, c_py) spring-damper at each end of the axle, +-d_p (m) from its centre,
    between the wheelset's centre line and the frame (or carbody) at ``x_frame`` (m) ahead of its centre."""
    q: dict = {}
    for side in (1, -1):
        for axis, k, c in (("x", k_px, c_px), ("y", k_py, c_py)):
            for s, f in spring_damper_forces(wheelset, (0, side * d_p, 0), frame, (x_frame, side * d_p, 0),
                                             axis, k, c).items():
                q[s] = q.get(s, 0) + f
    return {s: sp.expand(f) for s, f in q.items()}


def element_stretch(el: Element, bodies: dict[str, BodyMotion]) -> tuple[sp.Expr, sp.Expr]:
    """The stretch s = d_A - d_B (m) of element ``el`` along its axis, and its rate (m/s)."""
    da, va = bodies[el.bodies[0]].point(el.axis, el.points[0])
    db, vb = bodies[el.bodies[1]].point(el.axis, el.points[1])
    return da - db, va - vb


def generalised_forces(elements, bodies: dict[str, BodyMotion], param, centre_plate_torque, law: str,
                       preload=None, rise: bool = False, internal=None) -> dict:
    """{coordinate symbol: generalised force} of ``elements`` (N on a lateral coordinate, N m on an angle).

    ``param(base, element)`` gives an element's parameter symbol; ``centre_plate_torque(rate, T_0, C_0, law)``
    is eq 3.8's law (``assembly.centre_plate_torque``).  ``preload(element)``: the constant force (N) a spring
    carries at the loaded equilibrium, on its first body along its axis (a three-dimensional vehicle's vertical
    springs, ``modelgen/assembly/spatial.py``), or None; with ``rise`` it also acts through the second-order rise
    of the two points (``BodyMotion.rise``), its geometric stiffness.  ``internal(element)``: the damper
    extension state of a series spring-damper (``SERIES``)."""
    q: dict = {}

    def add(sym, f):
        q[sym] = q.get(sym, 0) + f

    for el in elements:
        a, b = bodies[el.bodies[0]], bodies[el.bodies[1]]
        if el.kind in ("yaw_spring_damper", "centre_plate"):
            angle = (a.psi + a.heading) - (b.psi + b.heading)
            rate = a.psid - b.psid
            if el.kind == "yaw_spring_damper":
                moment = -param("k_e_yaw", el) * angle - param("c_e_yaw", el) * rate
            else:
                moment = -centre_plate_torque(rate, param("T_0", el), param("C_0", el), law)
            pairs = ((a, a.psi, 1), (b, b.psi, -1))
            for _, psi, sign in pairs:
                for s in sp.sympify(psi).free_symbols:
                    add(s, sign * moment * sp.diff(psi, s))
            continue
        axis = el.axis
        da, va = a.point(axis, el.points[0])
        db, vb = b.point(axis, el.points[1])
        stretch, rate = da - db, va - vb
        f0 = preload(el) if preload is not None else None
        if f0 is not None and rise and axis == "z":
            lift = a.rise(el.points[0]) - b.rise(el.points[1])
            for s in _coordinates(a) | _coordinates(b):
                add(s, sp.expand(f0 * sp.diff(lift, s)))
        if el.kind == "spring_damper":
            force = -param("k_e", el) * stretch - param("c_e", el) * rate + (f0 if f0 is not None else 0)
        elif el.kind == SERIES:
            force = -param("k_e", el) * (stretch - internal(el))
        else:
            k, d = param("k_e", el), param("d_e", el)
            force = -sp.Piecewise((k * (stretch - d), stretch > d), (k * (stretch + d), stretch < -d), (0, True))
        for s in _coordinates(a):
            add(s, sp.expand(force * sp.diff(da, s)))
        for s in _coordinates(b):
            add(s, sp.expand(-force * sp.diff(db, s)))
    return q
