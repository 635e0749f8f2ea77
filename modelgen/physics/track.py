"""The track as model inputs: rail positions, curvature, cant and the track's own geometry at every body.

Every generated model takes, besides the primary stiffnesses, the track it runs on as time-varying inputs
evaluated at each body's position along the track (the runtime computes them from a route and irregularities,
``solvers/track/``).  Coordinates stay track-following (thesis section 2.1: y and psi of a body are measured
from the design track centreline and its tangent at the body), and the track enters in four ways:

* **Rails** (per wheelset): the rest position of each rail, the design position plus alignment and half the
  gauge deviation.  The contact sees each wheel's excursion from its actual rail (u_L = y - y_rail,L of
  `contact.left_regime`).  With the thesis's flexible rails the rail states stay the rails' positions and the
  rail spring of eq 2.36 acts about the rest position, C y_rail' + K (y_rail - y_rest) = F; in two-point contact
  the flanging rail moves with the wheel (eq 2.35 with the same spring).  The rail follows its moving rest
  position with the lag C/K times its rate (1 ms for the thesis's rail: 45 um at 45 m/s over a 1 mm/m slope).
  Rigid rails sit at their rest positions.
* **Curvature in the creepages** (per wheelset): the wheelset's absolute yaw rate is psi_dot + V/R, so the
  contact is evaluated with that yaw rate; this gives the rolling-radius offset -+ a/R in the longitudinal
  creepages and the V/R term of the spin (Garg and Dukkipati, *Dynamics of Railway Vehicle Systems*, 1984,
  section 7.4; Wickens, *Fundamentals of Rail Vehicle Dynamics*, 2003, section 5.2).
* **Cant deficiency** (per body): the lateral force -m (V^2/R - g phi_t) on every body of mass m in the
  track-following frame (centrifugal outwards, gravity's component in the canted track plane inwards).
* **Curved suspension geometry** (per body): in a curve the bodies' reference tangents differ, so the
  suspension between two bodies sees the track's lateral offset Y_t and heading psi_t at each body, measured in
  the vehicle's reference frame (the tangent at the carbody centre, or at the fixed frame of a truck or single
  wheelset).  A suspension point's absolute displacement is Y_t + y + x psi: a radial wheelset on a curve yaws
  by b/R against its frame, which the primary longitudinal springs resist (the stability/curving compromise).

Sign conventions: y positive to the left; a curve to the left has positive curvature; cant and cross-level
are positive when the right rail is higher (the outer rail of a left-hand curve).  Not modelled: the rates of
the track geometry in the suspension dampers (of order V x / R over a transition, not in a steady curve), the
yaw inertia term I V^2 d(1/R)/ds in transitions, and the quasi-static wheel-load transfer of the carbody's
cant-deficiency force (the wheel loads Q come from the wheelset's own balance, eqs 2.14-2.17).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

#: quantity -> (unit, description template, which bodies carry it)
QUANTITIES: dict[str, tuple[str, str, str]] = {
    "rail_left": ("m", "rest position of the left rail at {label} (alignment plus half the gauge deviation), "
                  "positive to the left", "wheelset"),
    "rail_right": ("m", "rest position of the right rail at {label} (alignment minus half the gauge deviation), "
                   "positive to the left", "wheelset"),
    "curvature": ("1/m", "track curvature 1/R at {label}, positive for a curve to the left", "all"),
    "cant": ("rad", "cant plus cross-level angle at {label}, positive with the right rail higher", "all"),
    "lateral": ("m", "lateral offset of the track centreline at {label} in the vehicle reference frame",
                "moving"),
    "heading": ("rad", "heading of the track centreline at {label} in the vehicle reference frame", "moving"),
}
SHORT = {"rail_left": "yL", "rail_right": "yR", "curvature": "kappa", "cant": "cant", "lateral": "y",
         "heading": "psi"}


@dataclass
class BodyTrack:
    """The track input symbols of one body; ``x`` its longitudinal position (m) in the reference frame as a
    sympy expression of parameters (a sum of coefficient * parameter)."""

    body: str
    label: str
    x: sp.Expr
    symbols: dict[str, sp.Symbol]

    def get(self, quantity: str):
        return self.symbols.get(quantity, sp.Integer(0))


def body_track(body: str, label: str, x, kind: str, moving: bool = True) -> BodyTrack:
    """The input symbols of body ``body`` (structure name such as ``w1``): kind "wheelset" adds the rails;
    ``moving`` False for the body that defines the reference frame (its offset and heading are zero)."""
    syms = {}
    for q, (_, _, who) in QUANTITIES.items():
        if who == "wheelset" and kind != "wheelset":
            continue
        if who == "moving" and not moving:
            continue
        syms[q] = sp.Symbol(f"trk_{SHORT[q]}_{body}", real=True)
    return BodyTrack(body, label, sp.sympify(x), syms)


def signals(tracks: list[BodyTrack], signal_cls) -> tuple[list, list[sp.Symbol]]:
    """(input signals, input symbols) of the bodies' track inputs, in body order."""
    sig, syms = [], []
    for t in tracks:
        for q, s in t.symbols.items():
            unit, desc, _ = QUANTITIES[q]
            sig.append(signal_cls(s.name, unit, desc.format(label=t.label)))
            syms.append(s)
    return sig, syms


def unbalanced_force(mass, track: BodyTrack, p: dict):
    """Lateral force (N) of the cant deficiency on a body of mass ``mass`` (kg): -m (V^2 / R - g phi_t)."""
    return -mass * (p["V"] ** 2 * track.get("curvature") - p["g"] * track.get("cant"))


def manifest_block(tracks: list[BodyTrack], inputs: list[str], param_symbols: dict) -> list[dict]:
    """The structure block's ``track`` list: which input is which track quantity at which body, and the body's
    position x (m) as {parameter name: coefficient} (evaluated with the model's parameter values; the name ""
    is a constant in metres)."""
    names = {s: n for n, s in param_symbols.items()}
    out = []
    for t in tracks:
        terms = {}
        for term in sp.Add.make_args(sp.expand(t.x)):
            if term == 0:
                continue
            coeff, rest = term.as_coeff_Mul()
            if rest == 1:  # a position given in metres (a three-dimensional spec's body): the key ""
                terms[""] = terms.get("", 0.0) + float(coeff)
                continue
            if rest not in names:
                raise ValueError(f"position of {t.body} is not linear in parameters: {t.x}")
            terms[names[rest]] = terms.get(names[rest], 0.0) + float(coeff)
        for q, s in t.symbols.items():
            out.append({"input": inputs.index(s.name), "quantity": q, "body": t.body, "x": terms})
    return out
