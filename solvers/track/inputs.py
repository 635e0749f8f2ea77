"""A model's track inputs as functions of the vehicle's position s along the track.

The manifest's ``structure.track`` block says which input is which track quantity at which body, and where
the body is (x ahead of the vehicle's reference, the carbody centre).  From a route and irregularities this
module builds one CasADi Function u_track(s) giving those inputs with the vehicle reference at s (m), so that
the integrator sees a smooth input along the run instead of a piecewise-constant one:

* rails: alignment +- gauge/2 at s + x (``modelgen/physics/track.py`` conventions);
* curvature 1/R at s + x; cant angle: the route's cant plus cross-level / rail spacing at s + x;
* the track centreline's heading Theta(s + x) - Theta(s) and lateral offset
  Yc(s + x) - Yc(s) - x Theta(s) in the reference frame, with Theta = integral of the curvature and
  Yc = integral of Theta (small angles relative to the reference tangent, exact to O(x^2 / R^2)).

All quantities are sampled on one grid (``ds``, m) and interpolated by a cubic B-spline (C2, so the stiff
integrator sees no kinks); the route's linear ramps are resolved to ``ds``.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from railhunt.solvers.runtime import batch
from railhunt.solvers.track.irregularity import Irregularities
from railhunt.solvers.track.irregularity import none as no_irregularities
from railhunt.solvers.track.route import Route

#: columns of the sampled track table
_COLS = ("rail_left", "rail_right", "curvature", "cant", "theta", "yc")


@dataclass(eq=False)  # compared and hashed by identity: integrators are cached per track object
class TrackInputs:
    """The track inputs of one model on one route: ``fn(s) -> values`` of the model inputs ``indices``."""

    indices: np.ndarray          # model input indices the function sets
    fn: ca.Function              # s (m, vehicle reference) -> values at those indices
    s_start: float               # first reference position (m) with the whole vehicle on the track
    s_end: float                 # last one
    x_bodies: dict[str, float]   # body -> x (m) ahead of the reference
    route: Route
    irregularities: Irregularities
    fade_end: float = 0.0        # reference position (m) from which the irregularities are at full amplitude

    def values(self, s) -> np.ndarray:
        """(n, len(indices)) inputs at the reference positions ``s`` (m)."""
        s = np.atleast_1d(np.asarray(s, dtype=float))
        return batch.rows(self.fn, s[:, None])

    def inputs(self, u_base: np.ndarray, s) -> np.ndarray:
        """Full input vectors (n, nu): ``u_base`` with the track inputs at reference positions ``s``."""
        vals = self.values(s)
        out = np.repeat(np.asarray(u_base, float)[None, :], len(vals), axis=0)
        out[:, self.indices] = vals
        return out


def body_positions(model, p: np.ndarray) -> dict[str, float]:
    """Each body's x (m) ahead of the vehicle reference, from the structure block and the parameters ``p``."""
    pd = model.parameter_dict(p)
    out = {}
    for t in model.structure.track:
        out[t.body] = sum(c * (1.0 if n == "" else pd[n]) for n, c in t.x.items())  # "": metres
    return out


def sampled(route: Route, irr: Irregularities, s_lo: float, s_hi: float, ds: float,
            fade: tuple[float, float] = (-np.inf, 0.0)) -> tuple[np.ndarray, dict]:
    """The track table on a grid from s_lo to s_hi (m): rails (m), curvature (1/m), cant (rad), Theta (rad),
    Yc (m).  Irregularities are zero outside their file and faded in by a half-cosine over ``fade`` = (start,
    length) (m); the route is extended by its end values."""
    n = int(np.ceil((s_hi - s_lo) / ds)) + 1
    s = s_lo + ds * np.arange(n)
    kappa, cant = route.at(s)
    ramp = np.ones(n) if fade[1] <= 0 else 0.5 - 0.5 * np.cos(np.pi * np.clip((s - fade[0]) / fade[1], 0.0, 1.0))

    def irr_at(v):
        return ramp * np.interp(s, irr.s, v, left=0.0, right=0.0)

    align, gauge, cross = irr_at(irr.alignment), irr_at(irr.gauge), irr_at(irr.cross_level)
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (kappa[1:] + kappa[:-1]) * ds)])
    yc = np.concatenate([[0.0], np.cumsum(0.5 * (theta[1:] + theta[:-1]) * ds)])
    return s, {"rail_left": align + gauge / 2, "rail_right": align - gauge / 2, "curvature": kappa,
               "cant": cant + cross / route.rail_spacing_m, "theta": theta, "yc": yc}


def track_inputs(model, p: np.ndarray, route: Route, irregularities: Irregularities | None = None,
                 ds: float = 0.25, fade_m: float = 50.0) -> TrackInputs:
    """The CasADi Function of ``model``'s track inputs along ``route`` with ``irregularities`` (m).

    The irregularities fade in over ``fade_m`` (m) ahead of the leading wheelset's start, so that a run started
    centred on the design track does not start with a step."""
    st = model.structure
    if not st.track:
        raise ValueError(f"model {model.name} has no track inputs; regenerate it (railhunt regenerate-model)")
    irr = irregularities if irregularities is not None else no_irregularities(route.length_m)
    xb = body_positions(model, p)
    x_lo, x_hi = min(xb.values()), max(xb.values())
    s0, s1 = float(route.s[0]), float(route.s[-1])
    s_start, s_end = s0 - x_lo, s1 - x_hi
    if s_end <= s_start:
        raise ValueError(f"route {route.source} ({route.length_m:g} m) is shorter than the vehicle "
                         f"({x_hi - x_lo:g} m)")
    grid, table = sampled(route, irr, s0 - 2 * ds, s1 + 2 * ds, ds, (s0 + x_hi - x_lo, fade_m))
    data = np.column_stack([table[c] for c in _COLS])
    # output index fastest, as CasADi's interpolant expects
    G = ca.interpolant("track", "bspline", [grid], data.ravel(order="C"), {"inline": False})
    s = ca.MX.sym("s")
    cache = {}

    def at(x):
        if x not in cache:
            cache[x] = G(s + x)
        return cache[x]

    ref = at(0.0)
    idx, vals = [], []
    col = {c: k for k, c in enumerate(_COLS)}
    for t in st.track:
        x = xb[t.body]
        g = at(x)
        if t.quantity == "heading":
            v = g[col["theta"]] - ref[col["theta"]]
        elif t.quantity == "lateral":
            v = g[col["yc"]] - ref[col["yc"]] - x * ref[col["theta"]]
        else:
            v = g[col[t.quantity]]
        idx.append(t.input)
        vals.append(v)
    fn = ca.Function(f"{model.name}_track", [s], [ca.vertcat(*vals)], ["s"], ["u"])
    return TrackInputs(np.array(idx, dtype=int), fn, s_start, s_end, xb, route, irr,
                       s0 + x_hi - x_lo + fade_m - x_lo)
