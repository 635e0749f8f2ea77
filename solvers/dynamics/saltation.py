"""Sensitivities of a piecewise-smooth flow across contact-regime switches: saltation matrices.

Between two switches the flow is smooth and CVODES forward sensitivities give its Jacobian exactly.  At a switch
at time t_e, where the trajectory crosses the surface h(x, V) = 0 and the vector field jumps from f- to f+, a
perturbation is carried across by the saltation (jump) matrix (Aizerman & Gantmacher 1958; Leine & Nijmeijer,
*Dynamics and Bifurcations of Non-Smooth Mechanical Systems*, Springer 2004, section 3.3):

    dx+ = S dx- + (f+ - f-) h_V dV / (n' f-),    S = I + (f+ - f-) n' / (n' f-),    n = dh/dx

(the switch time moves by -(n' dx- + h_V dV) / (n' f-)).  The surfaces of the contact regimes (eq 2.44 and the
sliding-mode rule of ``modelgen``'s ``two_point_entry``) are, per wheel with excursion u towards its flange:

* u = y_FC -+ layer (the sliding rule's layer edges) or u = y_FC (eq 2.44 as printed): tread <-> two-point;
* u = y_FC + band: two-point <-> flange;
* inside the layer (sliding rule): the rate of u in tread contact crosses zero, which starts or ends a sliding
  motion; dh/dx is that rate's gradient, from the tread field's Jacobian.

Every other non-smoothness of the models (the centre plate's band edges, bump stops, the flange spring) has a
continuous vector field, whose saltation matrix is the identity.  Switches are found on a dense output grid and
located by bisection in time to ``t_tol`` seconds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from railhunt.solvers.runtime.model import Model
from railhunt.solvers.runtime.quiet import failure_dumps_silenced

#: a three-dimensional vehicle's shooting step caps are this many times a planar one's: its wheels' contact modes
#: (about 270 Hz on the Cooperrider car, undamped in its deck) ring after every flange contact, and CVODES follows
#: them at 3e-5 s steps at rtol 1e-6 (measured; 30 times the thesis vehicle's steps a period)
SPATIAL_STEPS_FACTOR = 30


@dataclass
class Switch:
    t_s: float                 # s, from the start of the flow
    wheelset: int              # 0-based
    before: int                # regime index (eq 2.44: 0 tread, 1/2 left two-point/flange, 3/4 right ...)
    after: int
    surface: str               # "excursion" (u on a regime boundary) or "sliding_exit"
    saltation: np.ndarray = field(repr=False)


@dataclass
class FlowSensitivity:
    x_end: np.ndarray          # state after the flow time
    monodromy: np.ndarray      # d x_end / d x0 (-)
    d_speed: np.ndarray        # d x_end / d V (state units per m/s)
    switches: list[Switch]


class PiecewiseFlow:
    """The flow of ``model`` at fixed inputs ``u`` and parameters ``p`` (speed V free), with its sensitivities
    across regime switches.  ``rtol``/``atol`` are CVODES's; ``dt_detect`` (s) the grid on which switches are
    detected (two switches closer than that on one wheelset are seen as none)."""

    def __init__(self, model: Model, u: np.ndarray, p: np.ndarray, rtol: float = 1e-10, atol: float = 1e-13,
                 dt_detect: float = 2e-4, t_tol: float = 1e-11, sens_rtol: float = 1e-7, sens_atol: float = 1e-10):
        self.model, self.u, self.p = model, np.asarray(u, float), np.asarray(p, float).copy()
        self.dt_detect, self.t_tol = dt_detect, t_tol
        self.iv = model.speed_index
        f = model._vm_functions()["rhs"]  # serialized: forward sensitivities need second derivatives
        n = model.nx
        x, dt, V = ca.MX.sym("x", n), ca.MX.sym("dt"), ca.MX.sym("V")
        pm = ca.vertcat(*[V if i == self.iv else self.p[i] for i in range(model.np)])
        ode = dt * f(x, ca.DM(self.u), pm)   # time scaled to [0, 1]: the length is a parameter
        opts = {"abstol": atol, "reltol": rtol, "max_num_steps": 500000, "disable_internal_warnings": True,
                "stop_at_end": True}
        dae = {"x": x, "p": ca.vertcat(dt, V), "ode": ode}
        x0 = ca.MX.sym("x0", n)
        xf = ca.integrator("segment", "cvodes", dae, 0.0, 1.0, opts)(x0=x0, p=ca.vertcat(dt, V))["xf"]
        self._flow = ca.Function("flow", [x0, dt, V], [xf])
        # CasADi integrates the sensitivities as states of an augmented system under the same error test; at the
        # flow's tolerance that system chatters on the sliding motion, so it gets its own, looser tolerance
        # (the Jacobian only steers Newton and gives the multipliers; the flow itself stays at rtol)
        # (and a step limit: on some Newton iterates' sliding segments the augmented system crawls for minutes
        # where the flow takes milliseconds; the shooting then reports a failed orbit and shortens its step)
        sopts = dict(opts, abstol=sens_atol, reltol=sens_rtol, max_num_steps=20000 * (
            SPATIAL_STEPS_FACTOR if model.spatial else 1))
        xs = ca.integrator("segment_s", "cvodes", dae, 0.0, 1.0, sopts)(x0=x0, p=ca.vertcat(dt, V))["xf"]
        self._sens_fn = ca.Function("flow_sens", [x0, dt, V], [ca.jacobian(xs, x0), ca.jacobian(xs, V)])
        self._dae = dae
        self._grids: dict = {}
        self._regime_rows = [w.regime_output for w in model.structure.wheelsets]
        opt = model.manifest.get("options", {})
        self.sliding = opt.get("two_point_entry") == "sliding"
        self.layer = float(opt.get("sliding_layer_m", 0.0)) if self.sliding else 0.0

    # -- plain flow ------------------------------------------------------------------------------------------
    def _params(self, V: float) -> np.ndarray:
        q = self.p.copy()
        q[self.iv] = V
        return q

    def flow(self, x0, t: float, V: float) -> np.ndarray:
        if t <= 0:
            return np.asarray(x0, float).copy()
        return np.array(self._flow(x0, t, V)).ravel()

    def _sens(self, x0, dt: float, V: float):
        # a sensitivity run at its step limit is a failed orbit for the caller, not a screenful of inputs
        with failure_dumps_silenced():
            return self._sens_fn(x0, dt, V)

    def regimes(self, x: np.ndarray, V: float) -> np.ndarray:
        y = np.array(self.model.functions["outputs"](x, self.u, self._params(V))).ravel()
        return np.rint(y[self._regime_rows]).astype(int)

    def _dense(self, x0, T: float, V: float, n: int) -> np.ndarray:
        if n not in self._grids:   # the segment's DAE on n output points (switch detection, tight tolerance)
            self._grids[n] = ca.integrator("dense", "cvodes", self._dae, 0.0, np.arange(1, n + 1) / n,
                                           {"abstol": 1e-13, "reltol": 1e-10, "max_num_steps": 500000,
                                            "disable_internal_warnings": True})
        # on a diverging Newton iterate the dense pass fails with CasADi's "NaN detected" dumps; the caller
        # turns that failure into a failed orbit, so the dumps would only reach the user as noise
        with failure_dumps_silenced():
            X = np.array(self._grids[n](x0=x0, p=[T, V])["xf"]).T
        return np.vstack([np.asarray(x0, float)[None], X])

    # -- switches --------------------------------------------------------------------------------------------
    def _locate(self, xa, ta: float, tb: float, V: float, ra: np.ndarray) -> tuple[float, float]:
        """Bracket [t_lo, t_hi] (s, absolute) of the first regime change after ta, no wider than t_tol."""
        lo, hi = 0.0, tb - ta
        while hi - lo > self.t_tol:
            mid = 0.5 * (lo + hi)
            if np.array_equal(self.regimes(self.flow(xa, mid, V), V), ra):
                lo = mid
            else:
                hi = mid
        return ta + lo, ta + hi

    def _excursion_gradient(self, w, side: int) -> np.ndarray:
        """d u / dx of the wheel on ``side`` (+1 left: u = y - y_rail,L; -1 right: u = y_rail,R - y)."""
        g = np.zeros(self.model.nx)
        g[w.lateral] = float(side)
        rail = w.rail_left if side > 0 else w.rail_right
        if rail is not None:   # rigid rails sit at their rest positions, which the state does not carry
            g[rail] = -float(side)
        return g

    def _saltation(self, k: int, before: int, after: int, x_lo, x_hi, V: float):
        """(S, dx+/dV jump term, surface) at a switch of wheelset k between the states just before/after it."""
        m = self.model
        w = m.structure.wheelsets[k]
        q = self._params(V)
        f_m, f_p = m.rhs(x_lo, self.u, q), m.rhs(x_hi, self.u, q)
        side = +1 if (before in (1, 2) or after in (1, 2)) else -1   # left regimes 1, 2; right 3, 4
        g_u = self._excursion_gradient(w, side)
        u_val = float(g_u @ x_lo)
        yfc = m.flange_clearance(q)
        two_point = 1 if side > 0 else 3
        tread_side = x_hi if after == 0 else x_lo
        inside = self.layer > 0 and abs(u_val - yfc) < 0.9 * self.layer   # away from the layer's edges
        if self.sliding and {before, after} == {0, two_point} and inside:
            # the sliding rule switched inside its layer: h = rate of u in tread contact
            J = m.jac_x(tread_side, self.u, q)
            Jp = m.jac_p(tread_side, self.u, q)
            n = g_u @ J
            h_v = float(g_u @ Jp[:, self.iv])
            surface = "sliding_exit"
        else:
            n, h_v, surface = g_u, 0.0, "excursion"
        den = float(n @ f_m)
        if abs(den) < 1e-14 * max(1.0, np.abs(n).max() * np.abs(f_m).max()):
            raise RuntimeError(f"grazing switch of wheelset {k + 1} (the flow is tangent to the surface): "
                               "no saltation matrix")
        jump = f_p - f_m
        S = np.eye(m.nx) + np.outer(jump, n) / den
        return S, jump * h_v / den, surface

    def switches_on(self, x0, T: float, V: float) -> bool:
        """Whether the flow over T seconds from x0 at V (m/s) changes any wheel's contact regime (on the
        detection grid)."""
        X = self._dense(x0, T, V, max(20, int(np.ceil(T / self.dt_detect))))
        R = np.array([self.regimes(z, V) for z in X])
        return bool(np.any(R[1:] != R[:-1]))

    # -- sensitivities ---------------------------------------------------------------------------------------
    def sensitivity(self, x0, T: float, V: float) -> FlowSensitivity:
        """The flow over T seconds from x0 at speed V (m/s), its monodromy d x(T) / d x0 and d x(T) / dV with the
        saltation matrices of every regime switch on the way."""
        n_grid = max(20, int(np.ceil(T / self.dt_detect)))
        M = np.eye(self.model.nx)
        sV = np.zeros(self.model.nx)
        x, t = np.asarray(x0, float).copy(), 0.0
        switches: list[Switch] = []
        # one pass of the whole flow on the detection grid; each grid interval whose ends differ in regime is
        # then searched from its start (or from the last switch in it) until its end's regime is reached
        X = self._dense(x, T, V, n_grid)
        ts = T * np.arange(n_grid + 1) / n_grid
        R = np.array([self.regimes(z, V) for z in X])
        for j in np.flatnonzero(np.any(R[1:] != R[:-1], axis=1)):
            xa, ta, ra = X[j], ts[j], R[j]
            while not np.array_equal(ra, R[j + 1]) and ts[j + 1] - ta > self.t_tol:
                if np.array_equal(self.regimes(self.flow(xa, ts[j + 1] - ta, V), V), ra):
                    break   # on this path the interval's rest holds no switch (the grid pass differs by noise)
                t_lo, t_hi = self._locate(xa, ta, ts[j + 1], V, ra)
                # the states either side of the switch on the path that located it (another path can put both
                # on one side: the bracket is 1e-11 s wide)
                x_lo, x_hi = self.flow(xa, t_lo - ta, V), self.flow(xa, t_hi - ta, V)
                Phi, dV = self._sens(x, t_lo - t, V)
                M, sV = np.array(Phi) @ M, np.array(Phi) @ sV + np.array(dV).ravel()
                r_lo, r_hi = self.regimes(x_lo, V), self.regimes(x_hi, V)
                for k in np.flatnonzero(r_hi != r_lo):
                    S, jv, surface = self._saltation(int(k), int(r_lo[k]), int(r_hi[k]), x_lo, x_hi, V)
                    M, sV = S @ M, S @ sV + jv
                    switches.append(Switch(t_lo, int(k), int(r_lo[k]), int(r_hi[k]), surface, S))
                x, t = x_hi, t_hi
                xa, ta, ra = x_hi, t_hi, r_hi
        Phi, dV = self._sens(x, T - t, V)
        M, sV = np.array(Phi) @ M, np.array(Phi) @ sV + np.array(dV).ravel()
        return FlowSensitivity(self.flow(x, T - t, V), M, sV, switches)
