"""Wheel/rail contact of a three-dimensional wheelset from a precomputed contact table (one contact point per
wheel, ``solvers/wheelrail/contact_table.py``): elastic normal forces, Hertz ellipses scaled with the load, and
Kalker's creep forces saturated at mu N with the dynamic N (docs/model.md, "Three-dimensional vehicles").

The wheelset has lateral y, bounce z, roll phi, yaw psi and the perturbation beta of its spin Omega = V/r_c +
beta (r_c the table's centred rolling radius, so that beta = 0 rolls freely).  Each wheel reads the table at its
own excursion towards its flange from its rail, u = y - y_rail,L (left) and u = y_rail,R - y (right; symmetric
profiles; the rails are rigid, at the track's rest positions), for the rolling radius
r(u), contact angle delta(u) in the track frame, the contact point's lateral distance a_w(u) from the wheelset
centre, the rail contact point's height z_rail(u), the Hertz ellipse a0, b0 and the penetration q0 at the
tabulated load N0, and Kalker's C11, C22, C23.

Kinematics (small angles, first order in y, z, phi, psi and their rates; the table's functions of u exact; psi'
is the absolute yaw rate, psi' + V / R in a curve, as in the planar contact):

* the wheel's contact point sits at rho = (-s a_w psi, s a_w, s a_w phi - r) from the wheelset centre (s = +1
  left, -1 right): the lowest point of the yawed and rolled wheel circle;
* its penetration into the rail, along the contact normal, is the vertical interference times cos delta,
  q = (z_rail + r - Z_c - s a_w phi) cos delta, with Z_c the centre's height (Z_ref + z; Z_ref the height at
  which the centred wheel carries the table's N0 at u = 0).  Hertz (Johnson, *Contact Mechanics*, 1985, eq
  4.23): N = N0 (q / q0)^(3/2), zero when q < 0 (the wheel lifts); the semi-axes a = a0 (N/N0)^(1/3),
  b = b0 (N/N0)^(1/3), so a b = a0 b0 q/q0;
* the slip of the wheel's material point over the rail, divided by V, with the wheelset's angular velocity
  omega = (phi', 0, psi') + Omega (-psi, 1, phi) (the spin about the yawed and rolled axle):
  xi_x = (V - Omega r - s a_w psi') / V, the lateral slip v_y = y' + r phi' - Omega r psi and the vertical
  v_z = z' + s a_w phi' projected on the contact plane's lateral direction t = (0, cos delta, s sin delta),
  xi_t = (v_y cos delta + s v_z sin delta) / V, and the spin xi_sp = omega . n / V with the normal
  n = (0, -s sin delta, cos delta): xi_sp = (psi' cos delta - s Omega sin(delta - s phi)) / V;
* Kalker's linear theory (Kalker, *Three-dimensional elastic bodies in rolling contact*, 1990, with the
  table's coefficients): F_x = -G a b C11 xi_x, F_t = -G a b (C22 xi_t + sqrt(a b) C23 xi_sp), no spin moment,
  G = E / (2 (1 + nu)); saturated on their resultant by ``Options.creep_law`` (``physics/creep.py``) with the
  limit mu N;
* the forces on the wheel in the track frame F = F_x e_x + F_t t + N n and their moments rho x F about the
  wheelset centre; the spin balance takes the moment about the axle, M . (-psi, 1, phi).

Beyond the table's range (the wheelset has derailed) the splines are zero and so is every force.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import sympy as sp

from railhunt.modelgen import registry
from railhunt.modelgen.options import Options
from railhunt.modelgen.physics.creep import FORCE_FLOOR_N, saturate
from railhunt.modelgen.tabulated.tables import FLANGE_ANGLE_RAD, interpolant
from railhunt.solvers.wheelrail.contact_table import ContactTable

#: the contact outputs of one wheelset used by the body balances: its generalised forces on y, z, phi and psi
#: (N, N, N m, N m) and the moment about its axle (N m)
SPATIAL_OUTPUTS = ("Fy", "Fz", "Mx", "Mz", "M_axle")
#: the table columns the contact reads, in the spline's column order
COLUMNS = ("N0_N", "delta", "a0_m", "b0_m", "a_w_m", "r_m", "C11", "C22", "C23", "z_rail_m", "q0_m")
#: (m) floor of q0 in the penetration ratio: beyond the table's range its spline is zero (and so is N0)
Q0_FLOOR_M = 1e-9


@dataclass(frozen=True)
class SpatialWheelset:
    """The coordinates of one three-dimensional wheelset, in the order its contact Function takes them."""

    y: sp.Symbol
    z: sp.Symbol
    phi: sp.Symbol
    psi: sp.Symbol
    yd: sp.Symbol
    zd: sp.Symbol
    phid: sp.Symbol
    psid: sp.Symbol
    beta: sp.Expr                  # 0 for a wheelset without the spin freedom
    #: the rails' lateral positions under the wheelset (m; rigid rails: their rest positions, track inputs)
    yr_l: sp.Expr = sp.Integer(0)
    yr_r: sp.Expr = sp.Integer(0)

    @classmethod
    def symbols(cls, spin: bool = True) -> SpatialWheelset:
        syms = {f.name: sp.Symbol(f"{f.name}_w", real=True) for f in fields(cls)}
        if not spin:
            syms["beta"] = sp.Integer(0)
        return cls(**syms)

    def states(self) -> list[sp.Symbol]:
        """The wheelset's own states, in the order of its contact Function's first arguments."""
        return [getattr(self, f.name) for f in fields(self)[:9] if isinstance(getattr(self, f.name), sp.Symbol)]

    def coordinates(self) -> list[sp.Symbol]:
        """What its contact Function takes: its states, then the rails' positions."""
        return self.states() + [r for r in (self.yr_l, self.yr_r) if isinstance(r, sp.Symbol)]


@dataclass(frozen=True)
class TableGeometry:
    """What the layout needs of a table besides its splines: the centred rolling radius r_c (m), the reference
    height Z_ref (m) of the wheelset centre above the rails' reference, the flange clearance (the first
    excursion whose contact angle exceeds 30 degrees, m) and the table's end (m)."""

    r_c: float
    z_ref: float
    flange_clearance: float
    end: float


def geometry(table: ContactTable) -> TableGeometry:
    c = {k: np.interp(0.0, table.y_m, getattr(table, k)) for k in ("r_m", "z_rail_m", "q0_m", "delta")}
    flange = table.y_m[(table.y_m > 0) & (table.delta > FLANGE_ANGLE_RAD)]
    return TableGeometry(float(c["r_m"]), float(c["z_rail_m"] + c["r_m"] - c["q0_m"] / np.cos(c["delta"])),
                         float(flange[0]) if flange.size else float("inf"),
                         float(min(table.y_m[-1], -table.y_m[0])))


def _wheel(side: int, st: SpatialWheelset, col, geo: TableGeometry, p: dict, opts: Options) -> dict:
    """Forces (track frame, N), moments about the wheelset centre (N m) and the reported quantities of one
    wheel (``side`` +1 left, -1 right), ``col[k](u)`` the table's splines."""
    s = sp.Integer(side)
    # the wheel's excursion towards its flange from its own rail: u_L = y - y_rail,L, u_R = y_rail,R - y
    t = {k: col[k](s * (st.y - (st.yr_l if side == 1 else st.yr_r))) for k in COLUMNS}
    cd, sd = sp.cos(t["delta"]), sp.sin(t["delta"])
    V = p["V"]
    omega = V / sp.Float(geo.r_c) + st.beta
    rho_y = s * t["a_w_m"]
    rho = (-rho_y * st.psi, rho_y, rho_y * st.phi - t["r_m"])
    q = (t["z_rail_m"] + t["r_m"] - (sp.Float(geo.z_ref) + st.z) - rho_y * st.phi) * cd
    ratio = sp.Max(q / sp.Max(t["q0_m"], sp.Float(Q0_FLOOR_M)), 0)
    N = t["N0_N"] * ratio ** sp.Rational(3, 2)
    G = p["E_wr"] / (2 * (1 + p["nu_wr"]))
    ab = t["a0_m"] * t["b0_m"] * ratio
    xi_x = (V - omega * t["r_m"] - rho_y * st.psid) / V
    v_y = st.yd + t["r_m"] * st.phid - omega * t["r_m"] * st.psi
    v_z = st.zd + rho_y * st.phid
    xi_t = (v_y * cd + s * v_z * sd) / V
    xi_sp = (st.psid * cd - s * omega * sp.sin(t["delta"] - s * st.phi)) / V
    fx = -G * ab * t["C11"] * xi_x
    # (a b)^(3/2) written as (a0 b0)^(3/2) (q/q0)^(3/2): its derivative stays finite where the wheel lifts
    ft = -G * (ab * t["C22"] * xi_t + (t["a0_m"] * t["b0_m"]) ** sp.Rational(3, 2) * ratio ** sp.Rational(3, 2)
               * t["C23"] * xi_sp)
    fx, ft, _ = saturate(opts.creep_law, fx, ft, 0, p["mu"] * N + FORCE_FLOOR_N, p.get("k_A"), p.get("k_S"),
                         floor_n=FORCE_FLOOR_N)
    F = (fx, ft * cd - s * N * sd, s * ft * sd + N * cd)
    M = (rho[1] * F[2] - rho[2] * F[1], rho[2] * F[0] - rho[0] * F[2], rho[0] * F[1] - rho[1] * F[0])
    return {"F": F, "M": M, "N": N, "delta": t["delta"], "TG": sp.Abs(fx * xi_x) + sp.Abs(ft * xi_t)}


def spatial_contact(st: SpatialWheelset, p: dict, table: ContactTable, opts: Options) -> dict:
    """The contact outputs (``SPATIAL_OUTPUTS``) and the per-wheel report of one wheelset on ``table``, as sympy
    expressions of its coordinates and the parameters (every regime in one: a table has one contact point per
    wheel, its flange contact included)."""
    geo = geometry(table)
    splines = interpolant("rsgeo", table.y_m, np.column_stack([getattr(table, k) for k in COLUMNS]))
    col = dict(zip(COLUMNS, splines, strict=True))
    left, right = (_wheel(s, st, col, geo, p, opts) for s in (1, -1))
    F = [left["F"][k] + right["F"][k] for k in range(3)]
    M = [left["M"][k] + right["M"][k] for k in range(3)]
    out = {"Fy": F[1], "Fz": F[2], "Mx": M[0], "Mz": M[2], "M_axle": M[1] - st.psi * M[0] + st.phi * M[2]}
    flange = sp.Float(FLANGE_ANGLE_RAD)
    out["regime"] = sp.Piecewise((sp.Integer(2), left["delta"] > flange), (sp.Integer(4), right["delta"] > flange),
                                 (sp.Integer(0), True))
    for w, wheel, outward in (("L", left, -1), ("R", right, 1)):
        out[f"N_{w}"] = wheel["N"]
        out[f"Q_{w}"] = wheel["F"][2]
        out[f"Y_{w}"] = outward * wheel["F"][1]
        # a lifted wheel carries nothing: its quotient reads 0, not 0/0
        out[f"YQ_{w}"] = out[f"Y_{w}"] / sp.Max(out[f"Q_{w}"], sp.Integer(1))
        out[f"TG_{w}"] = wheel["TG"]
    return out


#: the per-axle report of a three-dimensional wheelset: (key, unit, description with {i} for the axle)
SPATIAL_REPORT = (
    ("regime", registry.DIMENSIONLESS, "contact regime of wheelset {i}: 0 tread, 2 left flange, 4 right flange "
     "(contact angle above 30 degrees)"),
    *(item for w, name in (("L", "left"), ("R", "right")) for item in (
        (f"N_{w}", "N", f"normal force of the {name} wheel of wheelset {{i}} (Hertz, from its penetration)"),
        (f"Y_{w}", "N", f"lateral force of the {name} wheel of wheelset {{i}} on its rail, positive outwards"),
        (f"Q_{w}", "N", f"vertical force (wheel load) of the {name} wheel of wheelset {{i}} on its rail"),
        (f"YQ_{w}", registry.DIMENSIONLESS, f"derailment quotient Y/Q of the {name} wheel of wheelset {{i}}"),
        (f"TG_{w}", "N", f"wear number T gamma (creep force times creepage), {name} wheel of wheelset {{i}}"))),
)
