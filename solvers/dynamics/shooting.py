"""Shooting for periodic orbits (hunting limit cycles): the flow over one period and its Jacobian, an orbit's
measures, and ``Corrector``, Newton on the shooting equations with its statistics.

Unknowns z = (x0, T, V): a point of the orbit, its period (s) and the speed (m/s).  Equations

    phi(x0, T; V) - x0 = 0        (periodicity; phi = flow over one period, CVODES on the compiled model)
    x0[k] = c                     (phase: from the Hopf point a turning point of the lateral motion, k = yd, c = 0)

plus an extra condition (an amplitude, a speed, or the pseudo-arclength plane).  The Jacobian of phi with
respect to x0, T and V comes from CVODES forward sensitivities (CasADi AD through the integrator on the model's
serialized, twice-differentiable functions), on an orbit that switches contact regimes segment by segment with
saltation matrices (``saltation.PiecewiseFlow``), or from central differences of the flow.  Floquet multipliers
are the eigenvalues of the monodromy matrix d phi / d x0; the orbit is stable when all but the trivial
multiplier lie inside the unit circle.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np

from railhunt.solvers.dynamics.saltation import SPATIAL_STEPS_FACTOR, PiecewiseFlow
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.dynamics.stability import equilibrium
from railhunt.solvers.runtime.interrupt import check as interrupt_check
from railhunt.solvers.runtime.interrupt import reraise_interrupt
from railhunt.solvers.runtime.model import Model
from railhunt.solvers.runtime.quiet import failure_dumps_silenced

#: Newton on the shooting equations has converged when its residual (m, rad, m/s, rad/s of the periodicity
#: defect) is below this, whatever its step: the shooting integrates at rtol 1e-9, and on a branch that stands
#: vertical in speed (condition ~2e5) that noise keeps Newton's steps at ~1e-8 in the state and ~3e-6 m/s in V
#: forever (measured on the thesis wheelset's Table 2-4 cells), above the step tolerance
RESIDUAL_FLOOR = 1e-8


#: CVODES step cap of one shooting integration: a hunting period takes 1-3 thousand steps at rtol 1e-9; an
#: orbit that needs several times that is reported as a failed shooting (vehicle_mixed's first orbit did, 24 s
#: with 10000, while it was normalised on a leading wheelset that barely moves: 15 mm on its rear bogie)
SHOOTING_MAX_STEPS = 10000
def step_cap(model: Model) -> int:
    """The CVODES step cap of one shooting integration of ``model``: ``SHOOTING_MAX_STEPS`` for a planar one, a
    three-dimensional one ``SPATIAL_STEPS_FACTOR`` times that."""
    # (the module's cap read when called: a test lowers it to force a failure)
    return SHOOTING_MAX_STEPS * (SPATIAL_STEPS_FACTOR if model.spatial else 1)


#: central-difference steps of the flow Jacobian by differences (``Shooting.jac_differences``): 1e-6 in each
#: state (m, rad, m/s, rad/s) and in the period (s), 1e-4 m/s in the speed, so that the flow's integration error
#: (FD_RTOL, below) over the step stays well below 1e-3 of each column (with 1e-6 m/s the speed column was 1.5 %
#: off at rtol 1e-9)
FD_STEP = 1e-6


FD_STEP_V = 1e-4


#: CVODES tolerances of the flows that the differences (and the Newton residuals beside them) are taken from.
#: At the sensitivities' rtol 1e-9 the vehicle's flange orbit (Table 4-3's (2.85e6, 5.84e5) cell, 55 m/s) came
#: out 8e-9 off the rtol 1e-12 flow, 1e-2 of the 1e-6 differences: its multipliers near 1 wandered by 0.05 from one
#: Newton iterate to the next and Newton stalled at residuals of 1e-7 (10 Jacobians an orbit).  At 1e-11 the flow
#: is within 6e-11, a flow costs 1.25x, and Newton converges quadratically to 1e-10 in 4 iterations
FD_RTOL, FD_ATOL = 1e-11, 1e-14


#: the step cap of those flows, in SHOOTING_MAX_STEPS: at FD_RTOL a period takes about twice the steps it takes at
#: rtol 1e-9 (Table 4-3's (2.85e6, 1.84e6) vehicle cell at 52 m/s, 32 contact switches a period: 9694 steps
#: against 5114, so the SHOOTING_MAX_STEPS cap failed Newton's first iterate)
FD_MAX_STEPS_FACTOR = 3


#: above this many states a switching orbit's Jacobian comes from differences of the flow rather than from
#: segment sensitivities and saltation matrices (``monodromy="auto"``): the vehicle's (42 states, about 16
#: switches per period) took minutes per Jacobian, its differences 3-6 s
FD_ABOVE_STATES = 20


#: the first orbits of a branch decide its Hopf type (``hopf_kind``); their multipliers sit within about 1e-4 of
#: the unit circle, so their Jacobians come from CVODES sensitivities, and only the later tread orbits of a
#: large model take differences (``monodromy="auto"``; 7x faster on a 2 mm vehicle orbit, equal to 3e-5)
CLASSIFY_ORBITS = 4


#: the multipliers' resolution by Jacobian source: CVODES sensitivities (with saltation matrices) resolve the
#: unit circle to the integration tolerance; central differences of the flow carry about rtol / FD_STEP = 1e-3
#: per column, and a complex pair that close to the circle flickered across it from orbit to orbit (14 spurious
#: "torus" crossings on Table 4-3's (2.85e6, 1.84e6) vehicle branch with the sensitivities' 1e-6)
MULTIPLIER_TOL = {"sensitivities": 1e-6, "differences": 2e-3}


@dataclass
class OrbitPoint:
    speed_mps: float
    period_s: float
    amplitude_m: float
    stable: bool
    multipliers: np.ndarray
    x0: np.ndarray
    #: how far from the unit circle a multiplier must be to count as inside or outside it: the resolution of the
    #: Jacobian the multipliers came from (``MULTIPLIER_TOL``)
    multiplier_tol: float = 1e-6
    #: time per period (s) each wheelset spends off the tread (two-point contact, on its boundary, or flange), in
    #: the manifest's wheelset order; None on a model without contact regimes
    contact_s: np.ndarray | None = None
    #: every wheelset's largest |y_w - y_w*| over the orbit (m), in the manifest's wheelset order
    wheelset_amplitudes_m: np.ndarray | None = None


def _orbit_integrator(name: str, model: Model, rhs: ca.Function, u: np.ndarray, p: np.ndarray, rtol: float,
                      atol: float, steps_factor: int = 1) -> ca.Function:
    """CVODES over the unit time interval of x' = T f(x, u, p(V)), with parameters (T, V) (s, m/s), capped at
    ``steps_factor`` x ``step_cap(model)`` steps (read when called)."""
    x = ca.MX.sym("x", model.nx)
    par = ca.MX.sym("par", 2)  # T, V
    iv = model.speed_index
    pm = ca.vertcat(*[par[1] if i == iv else p[i] for i in range(model.np)])
    ode = par[0] * rhs(x, ca.DM(u), pm)
    return ca.integrator(name, "cvodes", {"x": x, "p": par, "ode": ode}, 0.0, 1.0,
                         {"abstol": atol, "reltol": rtol, "max_num_steps": steps_factor * step_cap(model)})


class Shooting:
    def __init__(self, model: Model, u: np.ndarray, p: np.ndarray, rtol: float = 1e-9, atol: float = 1e-12,
                 fd_tol: tuple[float, float] = (FD_RTOL, FD_ATOL)):
        n = model.nx
        # the serialized functions: CVODES forward sensitivities need second derivatives of the rhs
        integ = _orbit_integrator("orbit", model, model._vm_functions()["rhs"], u, p, rtol, atol)
        x0 = ca.MX.sym("x0", n)
        T = ca.MX.sym("T")
        V = ca.MX.sym("V")
        xf = integ(x0=x0, p=ca.vertcat(T, V))["xf"]
        z = ca.vertcat(x0, T, V)
        self.phi = ca.Function("phi", [z], [xf])
        self.jac = ca.Function("phi_jac", [z], [xf, ca.jacobian(xf, z)])
        self.n = n
        self._model, self._u, self._p, self._fd_tol = model, u, p, fd_tol
        self._fd = self._fd1 = None

    def phi_fine(self, z: np.ndarray) -> np.ndarray:
        """phi(z) at the tolerances of the differences (``FD_RTOL``): the residual that goes with their
        Jacobian."""
        if self._fd1 is None:
            m = self._model
            self._fd1 = _orbit_integrator("orbit_fine", m, m.functions["rhs"], self._u, self._p, *self._fd_tol,
                                          FD_MAX_STEPS_FACTOR)
        return np.array(self._fd1(x0=z[:self.n], p=z[self.n:])["xf"]).ravel()

    def jac_differences(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """phi(z) and its Jacobian by central differences of the plain flow (steps FD_STEP in x0 and T,
        FD_STEP_V in V of z = (x0, T, V)), the 2 (n + 2) flows mapped on two threads through the compiled rhs.
        The flow is continuous across contact switches, so the differences see the saltation without locating
        any switch; their error is about rtol / h (within 5e-3 of the largest entry of the saltation
        sensitivities on the wheelset's flange orbit, ``tests/dynamics/test_saltation.py``; the flows at
        ``FD_RTOL``)."""
        n = self.n
        if self._fd is None:
            m = self._model
            integ = _orbit_integrator("orbit_fd", m, m.functions["rhs"], self._u, self._p, *self._fd_tol,
                                      FD_MAX_STEPS_FACTOR)
            self._fd = integ.map(2 * (n + 2) + 1, "thread", 2)
        h = np.full(n + 2, FD_STEP)
        h[n + 1] = FD_STEP_V
        H = np.diag(h)
        Z = np.hstack([z[:, None], z[:, None] + H, z[:, None] - H])
        with failure_dumps_silenced():
            X = np.array(self._fd(x0=Z[:n], p=Z[n:])["xf"])
        interrupt_check()
        return X[:, 0], (X[:, 1:n + 3] - X[:, n + 3:]) / (2 * h)


#: output points per period of the re-integration that measures an orbit (``orbit_measures``): the contact
#: times of a grazing orbit are 1-3 ms of a 0.25 s period (the vehicle), which 200 points missed by 30 %; with
#: 4000 (0.06 ms) the grazing speed extrapolated from orbits at 43.46 and 43.27 m/s came out 42.72 m/s, 0.12 m/s
#: above the 42.60 from contact times resolved to 0.013 ms (the difference of their squares is what counts)
MEASURE_POINTS = 10000


def orbit_measures(model: Model, p: np.ndarray, u: np.ndarray, z: np.ndarray, k: int,
                    xe: np.ndarray, points: int = MEASURE_POINTS) -> tuple[float, np.ndarray | None, np.ndarray]:
    """max |x_k - x*_k| over the orbit z = (x0, T, V), the time (s) each wheelset spends off the tread on it
    (None without contact regimes), and every wheelset's max |y_w - y_w*| (m, axle order), from a dense
    re-integration with parameters p."""

    n = model.nx
    T, V = z[n], z[n + 1]
    q = model.with_speed(p, V)
    r = simulate(model, q, x0=z[:n], t_end=T, inputs=u, dt_out=T / points, stop_on_derailment=False)
    rows = [w.regime_output for w in model.structure.wheelsets]
    contact = None
    if rows and all(row is not None for row in rows):
        contact = (T / points) * np.sum(np.rint(r.y[1:, rows]) != 0, axis=0).astype(float)
    lat = [w.lateral for w in model.structure.wheelsets]
    return float(np.abs(r.x[:, k] - xe[k]).max()), contact, np.abs(r.x[:, lat] - xe[lat]).max(axis=0)


def orbit_amplitude(model: Model, p: np.ndarray, u: np.ndarray, z: np.ndarray, k: int, xe: np.ndarray) -> float:
    """max |x_k - x*_k| over the orbit z = (x0, T, V) (``orbit_measures``, on 200 points)."""
    return orbit_measures(model, p, u, z, k, xe, points=200)[0]


@dataclass
class CorrectorStats:
    """What the last Newton solve and the orbits so far cost and met."""

    iterations: int = 0                 # Newton iterations of the last converged solve
    jacobians: int = 0                  # flow Jacobians it computed
    orbits: int = 0                     # orbits measured (``Corrector.point``)
    switching: bool = False             # the last flow crossed contact-regime switches
    jacobian: str = "sensitivities"     # the source of the last Jacobian: "sensitivities" | "differences"
    difference_fallbacks: int = 0       # tread orbits whose sensitivities failed and took differences
    integration_error: str = ""         # the CVODES message of an integration that failed an iterate
    settle_drift: tuple[float, float] = (0.0, 0.0)   # the run a first orbit came from: (drift, s run)


class Corrector:
    """Newton on the shooting equations of one model and case (parameters ``p``, inputs ``u``), with its
    statistics: R(z) = (phi(x0, T; V) - x0, x0[k] - c, g(z)) for z = (x0, T, V), the phase condition (k, c) and
    an extra condition g (an amplitude, a speed, or the pseudo-arclength plane).

    ``iy`` and ``iyd`` are the lateral displacement and rate of the wheelset that measures the branch; the phase
    condition starts as (``iyd``, 0), a turning point.  ``switching``: orbits may cross
    contact-regime switches, whose Jacobians then come from segment sensitivities with saltation matrices
    (``PiecewiseFlow``) or from ``differences``; tread orbits take differences after the first
    ``tread_differences_after`` orbits when ``differences`` is set."""

    def __init__(self, model: Model, p: np.ndarray, u: np.ndarray, iy: int, iyd: int, newton_tol: float,
                 switching: bool, differences: bool, tread_differences_after: int):
        self.model, self.p, self.u = model, p, u
        self.n, self.iy, self.iyd = model.nx, iy, iyd
        self.phase: tuple[int, float] = (iyd, 0.0)
        self.newton_tol = newton_tol
        self.sh = Shooting(model, u, p)
        # saltation matrices only on the way through the flange (a vehicle's monodromy across its 16 switches per
        # period costs minutes); pseudo-arclength alone stops at the flange clearance
        self.pw = PiecewiseFlow(model, u, p, rtol=1e-9, atol=1e-12) if switching else None
        self.differences, self.tread_differences_after = differences, tread_differences_after
        self.stats = CorrectorStats()

    # -- the flow and its Jacobian -------------------------------------------------------------------------
    def flow_jacobian(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """phi(x0, T, V) and its Jacobian (n x (n+2)) with respect to (x0, T, V): CVODES sensitivities over the
        whole period on a tread orbit; on one that switches, segment by segment with saltation matrices, or by
        differences of the flow."""
        n, st = self.n, self.stats
        st.switching = self.pw is not None and self.pw.switches_on(z[:n], z[n], z[n + 1])
        st.jacobian = "differences"
        if not st.switching and self.differences and st.orbits >= self.tread_differences_after:
            return self.sh.jac_differences(z)
        if not st.switching:
            try:
                with failure_dumps_silenced():   # a failed integration is reported as a failed orbit
                    xf, J = self.sh.jac(z)
                st.jacobian = "sensitivities"
                return np.array(xf).ravel(), np.array(J)
            except RuntimeError as e:
                # the vehicle's sensitivities can fail where the plain flow does not (CV_TOO_MUCH_WORK at the
                # centre plate's band edges, measured on Table 4-3's (2.85e6, 1.84e6) cell at 49 m/s: 25 s to
                # fail, its differences 3-6 s)
                reraise_interrupt(e)
                if not self.differences:
                    raise
                st.difference_fallbacks += 1
                return self.sh.jac_differences(z)
        if self.differences:
            return self.sh.jac_differences(z)
        s = self.pw.sensitivity(z[:n], z[n], z[n + 1])
        st.jacobian = "sensitivities"
        q = self.model.with_speed(self.p, z[n + 1])
        return s.x_end, np.hstack([s.monodromy, self.model.rhs(s.x_end, self.u, q)[:, None], s.d_speed[:, None]])

    def eq_at(self, V: float) -> np.ndarray:
        """The centred equilibrium at speed ``V`` (m/s)."""
        return equilibrium(self.model, self.model.with_speed(self.p, V), self.u)

    # -- the shooting equations --------------------------------------------------------------------------
    def defect(self, xf: np.ndarray, z: np.ndarray, g: float) -> np.ndarray:
        """R = (periodicity defect, phase condition, extra condition ``g``)."""
        return np.concatenate([xf - z[:self.n], [z[self.phase[0]] - self.phase[1], g]])

    def periodic_jacobian(self, J: np.ndarray) -> np.ndarray:
        """d (periodicity defect, phase condition) / d (x0, T, V) from the flow's Jacobian J."""
        n = self.n
        return np.vstack([J - np.hstack([np.eye(n), np.zeros((n, 2))]), np.eye(n + 2)[self.phase[0]][None]])

    def residual(self, z: np.ndarray, extra: Callable) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        xf, J = self.flow_jacobian(z)
        g, dg = extra(z)
        return self.defect(xf, z, g), np.vstack([self.periodic_jacobian(J), dg[None]]), J

    def residual_only(self, z: np.ndarray, extra: Callable) -> np.ndarray:
        """R from the plain flow (no sensitivities): for the line search and the chord steps, at the tolerance of
        the Jacobian in use."""
        with failure_dumps_silenced():
            xf = self.sh.phi_fine(z) if self.stats.jacobian == "differences" else np.array(self.sh.phi(z)).ravel()
        return self.defect(xf, z, extra(z)[0])

    # -- Newton ------------------------------------------------------------------------------------------
    def newton(self, z: np.ndarray, extra: Callable, it: int = 25, guard: bool = False,
               J0: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray | None, bool]:
        """(orbit, flow Jacobian at it, converged) from the guess ``z`` with the extra condition ``extra``
        (z -> (g, dg/dz)); ``guard`` gives up early on a diverging fresh step; ``J0`` (the last orbit's flow
        Jacobian) allows chord steps on a switching orbit."""
        try:
            return self._newton(z, extra, it, guard, J0)
        except RuntimeError as e:  # CVODES failing on an iterate's orbit (stiff stick-slip, flange): no orbit
            reraise_interrupt(e)
            self.stats.integration_error = str(e).split("CVode returned")[-1].strip()[:80]
            return z, None, False

    def _newton(self, z, extra, it, guard, J0):
        n, st = self.n, self.stats
        r_prev = np.inf
        DR = J = None
        fresh = refresh = True
        if J0 is not None and st.switching:
            # chord steps from the last orbit's Jacobian: a step along a switching branch moves its Jacobian little,
            # and one by differences costs 45 flows on each of two threads (9 s on the vehicle, its plain flow 0.2 s)
            DR, J, refresh = np.vstack([self.periodic_jacobian(J0), extra(z)[1][None]]), J0, False
        st.jacobians = 0
        for k in range(it):
            if DR is None or refresh or not st.switching:
                R, DR, J = self.residual(z, extra)
                fresh = True
                st.jacobians += 1
            else:
                # chord step on an orbit that switches: the last Jacobian with the plain flow's residual (a
                # switching orbit's Jacobian is segment sensitivities and saltation matrices: about a minute on
                # the vehicle, a plain flow a second)
                R, fresh = self.residual_only(z, extra), False
            r = float(np.linalg.norm(R))
            converged, n_it = k >= 1 and np.max(np.abs(R)) < RESIDUAL_FLOOR, k
            if not converged and guard and k >= 2 and r > r_prev and fresh:
                return z, J, False   # diverging with a fresh Jacobian: give up early, the caller shortens the step
            if not converged:
                refresh = r > 0.5 * r_prev   # the chord contracts too slowly (or diverges): a new Jacobian
                r_prev = min(r, r_prev)
                dz = np.linalg.solve(DR, -R)
                lam = 1.0
                if self.pw is not None and r > 100 * RESIDUAL_FLOOR:
                    # backtracking: a full step from a tread orbit into flange contact (or across a grazing
                    # orbit, where the flow is not differentiable) can overshoot by metres per second in V
                    while lam > 1 / 16 and np.linalg.norm(self.residual_only(z + lam * dz, extra)) >= r:
                        lam *= 0.5
                z = z + lam * dz
                # 1e-6 m/s on V: near the Hopf point the branch is flat in V and the shooting's integration
                # noise (rtol 1e-9) leaves Newton's V steps at ~1e-7 m/s (measured on wheelset_conical)
                converged, n_it = np.max(np.abs(dz[:n])) < self.newton_tol and abs(dz[n + 1]) < 1e-6, k + 1
            if converged:
                st.iterations = n_it
                if not fresh:   # the multipliers need the Jacobian at the orbit itself
                    _, _, J = self.residual(z, extra)
                return z, J, True
        return z, J, False

    # -- extra conditions --------------------------------------------------------------------------------
    def at_speed(self, v: float) -> Callable:
        """The extra condition V = v (m/s): a first orbit at a run's speed."""
        n = self.n

        def cond(zz):
            dg = np.zeros(n + 2)
            dg[n + 1] = 1.0
            return zz[n + 1] - v, dg
        return cond

    def at_amplitude(self, a: float) -> Callable:
        """The extra condition x0[y] - x*[y](V) = a (m): the turning-point amplitude of the measuring wheelset."""
        n, iy = self.n, self.iy

        def cond(zz):
            dg = np.zeros(n + 2)
            dg[iy] = 1.0
            return zz[iy] - self.eq_at(zz[n + 1])[iy] - a, dg
        return cond

    def on_branch(self, zz: np.ndarray, a_prev: float) -> bool:
        """Newton's orbit keeps at least half the amplitude (m) of the last: a long step past a fold, or a hop,
        can land on the equilibrium, a "cycle" of any period (measured from a simulated flange cycle of the thesis
        wheelset: 8.1 mm at 45.5 m/s, then 0 mm): not this branch."""
        return orbit_amplitude(self.model, self.p, self.u, zz, self.iy, self.eq_at(zz[self.n + 1])) >= 0.5 * a_prev

    # -- what an orbit is --------------------------------------------------------------------------------
    def point(self, z: np.ndarray, J: np.ndarray) -> OrbitPoint:
        """The orbit z with its Floquet multipliers (from J) and measures."""
        n = self.n
        self.stats.orbits += 1
        mult = np.linalg.eigvals(J[:, :n])
        nontriv = np.delete(mult, np.argmin(np.abs(mult - 1)))
        tol = MULTIPLIER_TOL[self.stats.jacobian]
        stable = bool(np.all(np.abs(nontriv) < 1 - tol))
        V = z[n + 1]
        a, contact, per = orbit_measures(self.model, self.p, self.u, z, self.iy, self.eq_at(V))
        return OrbitPoint(float(V), float(z[n]), a, stable, mult, z[:n].copy(), tol, contact, per)

    def tangent(self, J: np.ndarray, sign_of: Callable) -> np.ndarray:
        """The null vector of the (n+1) x (n+2) Jacobian at the orbit (Newton's last), oriented so that
        ``sign_of`` of it is positive."""
        t = np.linalg.svd(self.periodic_jacobian(J))[2][-1]
        return -t if sign_of(t) < 0 else t
