"""Continuation of periodic orbits (hunting limit cycles) in speed: shooting + pseudo-arclength + Floquet.

Unknowns z = (x0, T, V): a point of the orbit, its period (s) and the speed (m/s).  Equations

    phi(x0, T; V) - x0 = 0        (periodicity; phi = flow over one period, CVODES on the compiled model)
    x0[yd] = 0                    (phase: the orbit starts at a turning point of the lateral motion)

plus, for the first point, the amplitude condition x0[y] - x*[y](V) = a (started from the Hopf point with the
linear eigenvector), and afterwards the pseudo-arclength condition.  The Jacobian of phi with respect to x0,
T and V comes from CVODES forward sensitivities (CasADi AD through the integrator on the model's serialized,
twice-differentiable functions).  Floquet multipliers are the eigenvalues of the monodromy matrix
d phi / d x0; the orbit is stable when all but the trivial multiplier lie inside the unit circle.  A fold is a
sign change of dV/ds along the branch.

Orbits that touch the flange cross contact-regime switches: there the Jacobian is assembled segment by segment
from CVODES sensitivities between the switches and the saltation matrices at them (``solvers/dynamics/saltation.py``),
so Newton converges and the multipliers are right through two-point and flange contact; on the two-point
boundary the orbit follows the models' sliding motion (``modelgen`` option ``two_point_entry``).  A period
doubling (a real multiplier through -1) and a torus (a complex pair through the unit circle) are reported
between the two orbits they lie between.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from railhunt.solvers.dynamics import nonlinear
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.saltation import PiecewiseFlow
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.dynamics.stability import equilibrium, modes, reference_wheelset
from railhunt.solvers.runtime.choices import one_of
from railhunt.solvers.runtime.interrupt import check as interrupt_check
from railhunt.solvers.runtime.interrupt import reraise_interrupt
from railhunt.solvers.runtime.model import Model
from railhunt.solvers.runtime.quiet import failure_dumps_silenced

#: Newton on the shooting equations has converged when its residual (m, rad, m/s, rad/s of the periodicity
#: defect) is below this, whatever its step: the shooting integrates at rtol 1e-9, and on a branch that stands
#: vertical in speed (condition ~2e5) that noise keeps Newton's steps at ~1e-8 in the state and ~3e-6 m/s in V
#: forever (measured on the thesis wheelset's Table 2-4 cells), above the step tolerance
RESIDUAL_FLOOR = 1e-8
#: an extremum of V along a branch is a fold only where V turns back from it by more than this (m/s) on both
#: sides (``folds_of``): on a branch that stands vertical in speed, V changes between orbits by 1e-5 m/s and less,
#: the shooting's noise in V (about 3e-6 m/s, above) flips its sign, and three such orbits made "folds" at equal
#: speeds (Table 4-3's soft cells on the vehicle, benchmarks/RESULTS.md); a turn that shallow is no critical speed
FOLD_DV_MPS = 1e-3

#: Continuation step parametrisations: pseudo-arclength in (orbit, period, speed), or steps in amplitude
PARAMETRISATIONS = ("arclength", "amplitude")
#: How orbit Jacobians (monodromy matrices) are found: auto, CVODES sensitivities with saltation, or differences
MONODROMY = ("auto", "saltation", "differences")
#: ``nonlinear_critical_speed``'s methods
NONLINEAR_METHODS = ("thesis", "ramp", "continuation")
#: ``critical-speed --method``: the linear onset alone, or with one of the nonlinear methods
CRITICAL_METHODS = ("linear", *NONLINEAR_METHODS)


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


@dataclass
class Branch:
    model: str
    hopf_speed_mps: float
    hopf: str                       # "subcritical" | "supercritical"
    points: list[OrbitPoint] = field(default_factory=list)
    folds_mps: list[float] = field(default_factory=list)
    #: secondary bifurcations: (speed m/s, "period_doubling" | "torus"), at the later of the two orbits
    secondary: list[tuple[float, str]] = field(default_factory=list)
    nonlinear_critical_speed_mps: float | None = None
    status: str = ""
    #: body name of the wheelset whose lateral motion sets the amplitudes and the phase condition
    #: (``stability.reference_wheelset`` of the Hopf mode)
    amplitude_wheelset: str = ""
    #: the branch stopped because it left its amplitude or speed range (not because its steps ran out or failed)
    left_range: bool = False
    #: the last grazing-sliding bifurcation (m/s) a branch followed from a run met: the speed at which the contact
    #: time of the wheelset whose contact is vanishing reaches zero (``grazing_speed``)
    grazing_mps: float | None = None
    #: the branch ends there (a run just below the grazing left the cycle: a non-smooth fold); else the cycle
    #: persisted on the tread and the branch goes on past it
    ends_at_grazing: bool = False
    #: label of the wheelset that decided the ramp's answer where ``nonlinear_speed`` fell back on it
    decided_by: str = ""


#: CVODES step cap of one shooting integration: a hunting period takes 1-3 thousand steps at rtol 1e-9; an
#: orbit that needs several times that is reported as a failed shooting (vehicle_mixed's first orbit did, 24 s
#: with 10000, while it was normalised on a leading wheelset that barely moves: 15 mm on its rear bogie)
SHOOTING_MAX_STEPS = 10000
#: central-difference steps of the flow Jacobian by differences (``_Shooting.jac_differences``): 1e-6 in each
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


def _orbit_integrator(name: str, model: Model, rhs: ca.Function, u: np.ndarray, p: np.ndarray, rtol: float,
                      atol: float, steps_factor: int = 1) -> ca.Function:
    """CVODES over the unit time interval of x' = T f(x, u, p(V)), with parameters (T, V) (s, m/s), capped at
    ``steps_factor`` x SHOOTING_MAX_STEPS steps (read when called)."""
    x = ca.MX.sym("x", model.nx)
    par = ca.MX.sym("par", 2)  # T, V
    iv = model.speed_index
    pm = ca.vertcat(*[par[1] if i == iv else p[i] for i in range(model.np)])
    ode = par[0] * rhs(x, ca.DM(u), pm)
    return ca.integrator(name, "cvodes", {"x": x, "p": par, "ode": ode}, 0.0, 1.0,
                         {"abstol": atol, "reltol": rtol, "max_num_steps": steps_factor * SHOOTING_MAX_STEPS})


class _Shooting:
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
        sensitivities on the wheelset's flange orbit, ``tests/dynamics/test_saltation.py``; the flows at ``FD_RTOL``)."""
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


#: output points per period of the re-integration that measures an orbit (``_orbit_measures``): the contact
#: times of a grazing orbit are 1-3 ms of a 0.25 s period (the vehicle), which 200 points missed by 30 %; with
#: 4000 (0.06 ms) the grazing speed extrapolated from orbits at 43.46 and 43.27 m/s came out 42.72 m/s, 0.12 m/s
#: above the 42.60 from contact times resolved to 0.013 ms (the difference of their squares is what counts)
MEASURE_POINTS = 10000


def _orbit_measures(model: Model, p: np.ndarray, u: np.ndarray, z: np.ndarray, k: int,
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


def _amplitude(model: Model, p: np.ndarray, u: np.ndarray, z: np.ndarray, k: int, xe: np.ndarray) -> float:
    """max |x_k - x*_k| over the orbit z = (x0, T, V) (``_orbit_measures``, on 200 points)."""
    return _orbit_measures(model, p, u, z, k, xe, points=200)[0]


#: this close (relative, of the speed) above its extrapolated grazing speed (``grazing_speed``) a branch followed
#: from a run hops across the grazing by a run just below it (``continue_orbits``): the steps there crawl (on the
#: vehicle's flange branch, Table 4-3's (2.85e6, 5.84e5) cell, 0.25 m/s at 45 m/s, 0.01-0.05 m/s and 1-2 minutes
#: each below 43.3 m/s, with the estimate settled at 42.52-42.55 m/s).  There the cycle persists on the tread: runs
#: on from the last orbit, 60 s at each speed, keep a 7.8-8.1 mm cycle down to 40.5 m/s and decay at 40.0
GRAZING_STOP_REL = 0.015


def grazing_speed(before: OrbitPoint, after: OrbitPoint, earlier: OrbitPoint | None = None) -> float | None:
    """Where the branch through the orbits ``before`` and ``after`` loses a wheelset's off-tread contact (m/s): a
    grazing-sliding bifurcation, in which the sliding segment on the two-point boundary shrinks to nothing as the
    orbit's turning point comes off the boundary.  Near it the segment's duration t goes as the square root of the
    distance to the bifurcation (the flow near the boundary's fold is parabolic: di Bernardo, Budd, Champneys &
    Kowalczyk, *Piecewise-smooth Dynamical Systems*, Springer 2008, ch. 8), so t^2 is linear in V and is
    extrapolated to zero.  With an ``earlier`` orbit whose contact time is larger still, t^2 = a (V - V_g) +
    b (V - V_g)^2, the law with its next term, goes through all three: the orbits the estimate comes from are
    10-20 ms from the grazing, where the law alone is rough.  (On Table 4-3's vehicle cells the line through the
    last two put the grazing at 40.24 m/s where the unstable orbit at 40.38 had already lost the contact and runs
    keep the cycle at 40.5, and at 37.12 beside a ramp's 37.19-37.28; the parabola through three: 40.34 and
    37.20.)  The parabola's root is taken only beyond ``after`` and no further than 4x the line's.  Of the
    wheelsets whose contact time falls from ``before`` to ``after``, the speed met first beyond ``after``; None
    when none falls."""
    if before.contact_s is None or after.contact_s is None:
        return None
    v1, v2 = before.speed_mps, after.speed_mps
    three = earlier is not None and earlier.contact_s is not None and (earlier.speed_mps - v1) * (v1 - v2) > 0
    best = None
    for w, (t1, t2) in enumerate(zip(before.contact_s, after.contact_s, strict=True)):
        if t2 <= 0 or t2 >= t1 or v1 == v2:
            continue
        vg = v2 - t2 ** 2 * (v2 - v1) / (t2 ** 2 - t1 ** 2)
        if three and earlier.contact_s[w] > t1:
            V = np.array([earlier.speed_mps, v1, v2])
            roots = np.roots(np.polyfit(V - v2, np.array([earlier.contact_s[w], t1, t2]) ** 2, 2))
            d = vg - v2   # the direction of travel, and the line's distance
            beyond = [r.real for r in roots if abs(r.imag) < 1e-12 and 0 < r.real / d <= 4]
            if beyond:
                vg = v2 + min(beyond, key=abs)
        if best is None or abs(vg - v2) < abs(best - v2):
            best = vg
    return None if best is None else float(best)


def continue_orbits(model: Model, p: np.ndarray | None = None, u: np.ndarray | None = None,
                    amplitude0: float = 2e-4, ds: float = 5e-4, n_points: int = 40, v_range=(1.0, 200.0),
                    max_amplitude: float | None = None, newton_tol: float = 1e-9, ds_max: float = 1.0,
                    progress: Callable[[OrbitPoint, int, int], None] | None = None,
                    parametrisation: str = "arclength", da_max: float = 1e-3, monodromy: str = "auto",
                    da_min: float = 1e-7, start: tuple[np.ndarray, float] | None = None) -> Branch:
    """Follow the branch of limit cycles born at the (hunting) Hopf point; amplitudes in m, speeds in m/s.

    ``progress(point, step, n_points)`` is called after every orbit found.  ``parametrisation``: "arclength"
    (pseudo-arclength in (x0, T, V), steps ``ds`` up to ``ds_max``) or "amplitude" (natural continuation in the
    turning-point amplitude of the branch's wheelset, ``stability.reference_wheelset``, steps up to ``da_max``
    m): the latter is well posed where the
    branch stands vertical in speed (a conical tread's family of cycles, on which pseudo-arclength steps
    shrink to nothing) and through the flange, but cannot pass a fold in amplitude.

    ``monodromy``: how the Jacobian of an orbit that switches contact regimes is found: "saltation" (CVODES
    sensitivities between the switches, saltation matrices at them), "differences" (central differences of the
    flow, ``_Shooting.jac_differences``, for every orbit), or "auto": differences above FD_ABOVE_STATES states, for
    switching orbits and for tread orbits after the first CLASSIFY_ORBITS.  With differences, a tread orbit whose
    CVODES sensitivities fail gets its Jacobian by differences too.  ``da_min`` (m): amplitude steps that fail
    below it hand over to pseudo-arclength (where the measured wheelset's amplitude turns back).

    ``start`` = (x, V): begin instead on the cycle that a run from state x at speed V (m/s) settles on
    (``_cycle_from_run``, 60 s: on the vehicle 20 s from the hunting motion at 88.9 m/s left Newton no orbit at
    60 m/s), and follow it by pseudo-arclength (with the flange's saltation sensitivities) towards
    lower speeds, through its fold: the flange-hunting branch, which on stiff cells is not reached from the Hopf
    point (Table 4-3's (2.85e6, 5.84e5) vehicle cell: its Hopf branch folds on the tread at 68.2 m/s, while the
    flange-hunting motion lasts down to about 40 m/s).  The phase condition is then a section in tread contact
    (``_cycle_from_run``) and the steps' guesses parabolic (``_predictor``).  Where a stable branch's flange
    contact vanishes (a grazing-sliding bifurcation, ``grazing_speed``: ``grazing_mps``) the steps crawl; within
    ``GRAZING_STOP_REL`` of it a run from the last orbit just below it decides: if it keeps the cycle, the branch
    goes on from that run's cycle on the tread; if not, it ends there (``ends_at_grazing``, a non-smooth fold).
    The branch's ``hopf`` is then "from a simulated cycle"."""
    one_of("parametrisation", parametrisation, PARAMETRISATIONS)
    one_of("monodromy", monodromy, MONODROMY)
    p = model.p_default.copy() if p is None else np.asarray(p, dtype=float).copy()
    u = model.u_default.copy() if u is None else np.asarray(u, dtype=float)
    lin = critical_speeds(model, p, u, n_grid=80, v_max=v_range[1])
    if lin.critical_speed_mps is None:
        return Branch(model.name, float("nan"), "none", status=lin.status)
    Vh = lin.critical_speed_mps
    n = model.nx
    iv = model.speed_index
    through = parametrisation == "amplitude" or start is not None
    if max_amplitude is None:  # through two-point contact: the band is 1 mm of rail deflection (146 kN) here
        y_fc = model.flange_clearance(p)
        max_amplitude = (y_fc + (model.two_point_band(p) if through else 0.0)) if np.isfinite(y_fc) else 0.02
    sh = _Shooting(model, u, p)
    # saltation matrices only on the way through the flange (a vehicle's monodromy across its 16 switches per
    # period costs minutes); pseudo-arclength alone stops at the flange clearance, as before
    switching = through and any(w.regime_output is not None for w in model.structure.wheelsets)
    pw = PiecewiseFlow(model, u, p, rtol=1e-9, atol=1e-12) if switching else None
    differences = monodromy == "differences" or (monodromy == "auto" and n > FD_ABOVE_STATES)
    tread_differences_after = 0 if monodromy == "differences" else CLASSIFY_ORBITS

    def flow_jacobian(z):
        """phi(x0, T, V) and its Jacobian (n x (n+2)) with respect to (x0, T, V): CVODES sensitivities over the
        whole period on a tread orbit; on one that switches, segment by segment with saltation matrices, or by
        differences of the flow (``monodromy``)."""
        stats["switching"] = pw is not None and pw.switches_on(z[:n], z[n], z[n + 1])
        stats["jacobian"] = "differences"
        if not stats["switching"] and differences and stats["orbits"] >= tread_differences_after:
            return sh.jac_differences(z)
        if not stats["switching"]:
            try:
                with failure_dumps_silenced():   # a failed integration is reported as a failed orbit
                    xf, J = sh.jac(z)
                stats["jacobian"] = "sensitivities"
                return np.array(xf).ravel(), np.array(J)
            except RuntimeError as e:
                # the vehicle's sensitivities can fail where the plain flow does not (CV_TOO_MUCH_WORK at the
                # centre plate's band edges, measured on Table 4-3's (2.85e6, 1.84e6) cell at 49 m/s: 25 s to
                # fail, its differences 3-6 s)
                reraise_interrupt(e)
                if not differences:
                    raise
                stats["difference_fallbacks"] = stats.get("difference_fallbacks", 0) + 1
                return sh.jac_differences(z)
        if differences:
            return sh.jac_differences(z)
        s = pw.sensitivity(z[:n], z[n], z[n + 1])
        stats["jacobian"] = "sensitivities"
        q = p.copy()
        q[iv] = z[n + 1]
        return s.x_end, np.hstack([s.monodromy, model.rhs(s.x_end, u, q)[:, None], s.d_speed[:, None]])

    def eq_at(V):
        q = p.copy()
        q[iv] = V
        return equilibrium(model, q, u)

    # Hopf start: x0 = x* + a Re(v e^{i theta}) with the phase chosen so that yd = 0 at x0
    q = p.copy()
    q[iv] = Vh
    xe = equilibrium(model, q, u)
    md = modes(model, model.jac_x(xe, u, q))
    hop = min((m for m in md if m.frequency_hz > 0), key=lambda m: abs(m.eigenvalue.real))
    v = np.array([hop.shape[s] for s in model.state_names])
    ref = reference_wheelset(model, v)
    iy, iyd = ref.lateral, ref.lateral_rate
    theta = -np.angle(v[iyd]) + np.pi / 2
    w = (v * np.exp(1j * theta)).real
    w = w / w[iy]
    z = np.concatenate([xe + amplitude0 * w, [2 * np.pi / abs(hop.eigenvalue.imag), Vh]])

    # the phase condition x0[k] = c: (k, c).  From the Hopf point the lateral rate of the branch's wheelset, c = 0
    # (a turning point); from a run a section in tread contact (``_cycle_from_run``)
    phase = [iyd, 0.0]

    def defect(xf, z, g) -> np.ndarray:
        """R = (periodicity defect, phase condition, extra condition ``g``)."""
        return np.concatenate([xf - z[:n], [z[phase[0]] - phase[1], g]])

    def periodic_jacobian(J):
        """d (periodicity defect, phase condition) / d (x0, T, V) from the flow's Jacobian J."""
        return np.vstack([J - np.hstack([np.eye(n), np.zeros((n, 2))]), np.eye(n + 2)[phase[0]][None]])

    def residual(z, extra):
        xf, J = flow_jacobian(z)
        g, dg = extra(z)
        return defect(xf, z, g), np.vstack([periodic_jacobian(J), dg[None]]), J

    def residual_only(z, extra) -> np.ndarray:
        """R from the plain flow (no sensitivities): for the line search and the chord steps, at the tolerance of
        the Jacobian in use."""
        with failure_dumps_silenced():
            xf = sh.phi_fine(z) if stats["jacobian"] == "differences" else np.array(sh.phi(z)).ravel()
        return defect(xf, z, extra(z)[0])

    stats = {"iterations": 0, "switching": False, "orbits": 0, "jacobian": "sensitivities"}

    def newton(z, extra, it=25, guard=False, J0=None):
        try:
            return _newton(z, extra, it, guard, J0)
        except RuntimeError as e:  # CVODES failing on an iterate's orbit (stiff stick-slip, flange): no orbit
            reraise_interrupt(e)
            stats["integration_error"] = str(e).split("CVode returned")[-1].strip()[:80]
            return z, None, False

    def _newton(z, extra, it, guard, J0):
        r_prev = np.inf
        DR = J = None
        fresh = refresh = True
        if J0 is not None and stats["switching"]:
            # chord steps from the last orbit's Jacobian: a step along a switching branch moves its Jacobian little,
            # and one by differences costs 45 flows on each of two threads (9 s on the vehicle, its plain flow 0.2 s)
            DR, J, refresh = np.vstack([periodic_jacobian(J0), extra(z)[1][None]]), J0, False
        stats["jacobians"] = 0
        for k in range(it):
            if DR is None or refresh or not stats["switching"]:
                R, DR, J = residual(z, extra)
                fresh = True
                stats["jacobians"] += 1
            else:
                # chord step on an orbit that switches: the last Jacobian with the plain flow's residual (a
                # switching orbit's Jacobian is segment sensitivities and saltation matrices: about a minute on
                # the vehicle, a plain flow a second)
                R, fresh = residual_only(z, extra), False
            r = float(np.linalg.norm(R))
            converged, n_it = k >= 1 and np.max(np.abs(R)) < RESIDUAL_FLOOR, k
            if not converged and guard and k >= 2 and r > r_prev and fresh:
                return z, J, False   # diverging with a fresh Jacobian: give up early, the caller shortens the step
            if not converged:
                refresh = r > 0.5 * r_prev   # the chord contracts too slowly (or diverges): a new Jacobian
                r_prev = min(r, r_prev)
                dz = np.linalg.solve(DR, -R)
                lam = 1.0
                if pw is not None and r > 100 * RESIDUAL_FLOOR:
                    # backtracking: a full step from a tread orbit into flange contact (or across a grazing
                    # orbit, where the flow is not differentiable) can overshoot by metres per second in V
                    while lam > 1 / 16 and np.linalg.norm(residual_only(z + lam * dz, extra)) >= r:
                        lam *= 0.5
                z = z + lam * dz
                # 1e-6 m/s on V: near the Hopf point the branch is flat in V and the shooting's integration
                # noise (rtol 1e-9) leaves Newton's V steps at ~1e-7 m/s (measured on wheelset_conical)
                converged, n_it = np.max(np.abs(dz[:n])) < newton_tol and abs(dz[n + 1]) < 1e-6, k + 1
            if converged:
                stats["iterations"] = n_it
                if not fresh:   # the multipliers need the Jacobian at the orbit itself
                    _, _, J = residual(z, extra)
                return z, J, True
        return z, J, False

    def at_speed(v):
        """The extra condition V = v (m/s): a first orbit at a run's speed."""
        def cond(zz):
            dg = np.zeros(n + 2)
            dg[n + 1] = 1.0
            return zz[n + 1] - v, dg
        return cond

    def on_branch(zz, a_prev):
        """Newton's orbit keeps at least half the amplitude (m) of the last: a long step past a fold, or a hop,
        can land on the equilibrium, a "cycle" of any period (measured from a simulated flange cycle of the thesis
        wheelset: 8.1 mm at 45.5 m/s, then 0 mm): not this branch."""
        return _amplitude(model, p, u, zz, iy, eq_at(zz[n + 1])) >= 0.5 * a_prev

    def amp_cond(z):
        xe_v = eq_at(z[n + 1])
        dg = np.zeros(n + 2)
        dg[iy] = 1.0
        return z[iy] - xe_v[iy] - amplitude0, dg

    if start is not None:
        z, phase[:] = _cycle_from_run(model, p, u, start[0], float(start[1]), iyd, report=stats)
        amp_cond = at_speed(z[n + 1])   # the first orbit at the run's speed; pseudo-arclength from there

    z, J, ok = newton(z, amp_cond)
    branch = Branch(model.name, Vh, "unknown", amplitude_wheelset=ref.body)
    if not ok:
        why = stats.get("integration_error")
        drift, t_run = stats.get("settle_drift", (0.0, 0.0))
        # a run that never settles has no periodic orbit to start on: the bogies' motions beat (the coach at 45 m/s,
        # both bogies in flange contact, its section drifting 1e-3 per period after 240 s), and Newton cannot
        # converge; that is the answer, not a numerical failure
        unsettled = (f" (the run did not settle on a periodic cycle: its section still moves {drift:.1e} per "
                     f"period after {t_run:g} s, so the hunting there is quasi-periodic or chaotic; start from a "
                     f"lower speed)") if drift >= CYCLE_SETTLED else ""
        branch.status = ("Newton failed on the first orbit " + ("near the Hopf point" if start is None else
                                                                 f"from the run at {start[1]:g} m/s")
                         + (f" (the shooting integration failed: CVODES {why})" if why else "") + unsettled)
        return branch

    def point(z, J):
        stats["orbits"] += 1
        mult = np.linalg.eigvals(J[:, :n])
        nontriv = np.delete(mult, np.argmin(np.abs(mult - 1)))
        tol = MULTIPLIER_TOL[stats["jacobian"]]
        stable = bool(np.all(np.abs(nontriv) < 1 - tol))
        V = z[n + 1]
        a, contact, per = _orbit_measures(model, p, u, z, iy, eq_at(V))
        return OrbitPoint(float(V), float(z[n]), a, stable, mult, z[:n].copy(), tol, contact, per)

    branch.points.append(point(z, J))
    if progress:
        progress(branch.points[-1], 0, n_points)
    step0 = 0
    if parametrisation == "amplitude" and start is None:
        # amplitude steps up the (near-vertical) tread part of the branch and on, in shorter steps, through the
        # flange, where the branch bends in speed and may fold; pseudo-arclength from where they fail
        def touches(zz):
            return pw is not None and pw.switches_on(zz[:n], zz[n], zz[n + 1])

        z, step0, go_on = _amplitude_steps(branch, z, n, iy, iv, amplitude0, max_amplitude, (da_min, da_max),
                                           n_points, v_range, eq_at, newton, point, stats, progress, touches,
                                           model.flange_clearance(p))
        if not go_on or step0 >= n_points:
            branch.hopf = hopf_kind(branch.points, Vh)
            stable = [q.speed_mps for q in branch.points if q.stable]
            branch.nonlinear_critical_speed_mps = min(stable) if stable else None
            return branch
        J = residual(z, amp_cond)[2]   # at the amplitude steps' last orbit
    def tangent(J, sign_of):
        """The null vector of the (n+1) x (n+2) Jacobian at the orbit (Newton's last), oriented so that its
        component ``sign_of`` is positive."""
        t = np.linalg.svd(periodic_jacobian(J))[2][-1]
        return -t if sign_of(t) < 0 else t

    def downwards(t):
        return -t[n + 1]   # from a simulated cycle: towards lower speeds, where its fold lies

    # towards growing amplitude from the Hopf point
    tan = tangent(J, downwards if start is not None else (lambda t: t[iy]))
    J_orbit = J
    zs = [z]   # this stretch's orbits, for the predictor
    last_grazing = None   # the last grazing hopped or stopped at (m/s, through two orbits)
    for step in range(step0, n_points):
        zp = _predictor(zs, ds, tan)

        def arc(zz, zp=zp, tan=tan):
            return float(np.dot(tan, zz - zp)), tan

        zn, J, ok = newton(zp, arc, it=15, J0=J_orbit)
        ok = ok and on_branch(zn, branch.points[-1].amplitude_m)
        if not ok:
            ds *= 0.5
            if ds < 1e-6:
                branch.status = f"{len(branch.points)} orbits; stopped: step size underflow"
                break
            continue
        z, J_orbit = zn, J
        zs.append(z)
        if stats["iterations"] <= 3 or stats["jacobians"] <= 1:
            # easy step: lengthen the next one.  On a switching orbit "easy" is chord steps with at most one new
            # Jacobian: its cost, not the plain flows', sets the step's (on the vehicle's flange branch the steps
            # stayed at 0.17 m/s, 25 s each, under the iteration count alone)
            ds = min(ds_max, 1.5 * ds)
        tan = tangent(J, lambda t, prev=tan: np.dot(t, prev))
        pt = point(z, J)
        branch.points.append(pt)
        if progress:
            progress(pt, step + 1, n_points)
        branch.folds_mps = folds_of(branch.points)
        for kind in secondary_bifurcations(branch.points[-2], pt):
            branch.secondary.append((pt.speed_mps, kind))
        if pt.amplitude_m > max_amplitude or not (v_range[0] < pt.speed_mps < v_range[1]):
            branch.status = f"{len(branch.points)} orbits; stopped: left the range (amplitude or speed)"
            branch.left_range = True
            break
        vg = grazing_speed(branch.points[-2], pt) if start is not None else None
        if (vg is not None and pt.stable and 0 <= pt.speed_mps - vg < GRAZING_STOP_REL * pt.speed_mps
                and (last_grazing is None or vg < last_grazing - GRAZING_STOP_REL * pt.speed_mps)):
            # (each grazing once: on the vehicle the leading wheelset's at 42.5 m/s, the second's at 40.2-40.8)
            # the steps crawl as the sliding segment vanishes; whether the cycle persists past the grazing (on the
            # tread) or ends there (a non-smooth fold) is decided by a run just below it from this orbit
            last_grazing = vg
            # the speed itself through the last three orbits; the decision and the run's speed stay with the line
            # through two, steadier where the contact times change little (through three, the estimate jumped
            # 42.97 -> 42.12 -> 42.70 m/s over consecutive orbits on Table 4-3's (2.85e6, 5.84e5) cell)
            branch.grazing_mps = grazing_speed(branch.points[-2], pt,
                                               branch.points[-3] if len(branch.points) > 2 else None)
            v_hop = vg - max(pt.speed_mps - vg, 0.005 * vg)
            try:
                z_hop, phase_hop = _cycle_from_run(model, p, u, z[:n], v_hop, iyd)
            except ValueError:
                z_hop = None
            if z_hop is not None:
                phase_prev = list(phase)
                phase[:] = phase_hop
                z_new, J_new, ok = newton(z_hop, at_speed(v_hop))
                if ok and on_branch(z_new, pt.amplitude_m):
                    z, J_orbit, zs = z_new, J_new, [z_new]
                    tan = tangent(J_new, downwards)
                    pt = point(z, J_new)
                    branch.points.append(pt)
                    if progress:
                        progress(pt, step + 1, n_points)
                    continue
                phase[:] = phase_prev
            branch.ends_at_grazing = True
            branch.status = (f"{len(branch.points)} orbits; ends where a wheelset's flange contact vanishes "
                             f"(grazing-sliding, extrapolated: {branch.grazing_mps:.2f} m/s; a run at {v_hop:.2f} m/s "
                             "from the last orbit leaves the cycle)")
            break
    else:
        branch.status = f"{len(branch.points)} orbits in {n_points} continuation steps"
    branch.hopf = hopf_kind(branch.points, Vh) if start is None else "from a simulated cycle"
    stable = [q.speed_mps for q in branch.points if q.stable]
    branch.nonlinear_critical_speed_mps = min(stable) if stable else None
    return branch


def _predictor(zs: list[np.ndarray], ds: float, tan: np.ndarray) -> np.ndarray:
    """The next orbit's guess ``ds`` beyond the last of ``zs`` along the branch: the tangent step from one orbit,
    and from three or more the parabola through the last three in their chord length.  On the vehicle's flange
    branch (Table 4-3's (2.85e6, 5.84e5) cell, 45-43.4 m/s), where Newton converges only from within about 1e-4 (a
    rate's guess off by 1e-3 diverged even with the exact Jacobian), the parabola's guess was 4-9x closer than the
    secant's at steps of 0.1-0.25 m/s."""
    if len(zs) < 3:
        return zs[-1] + ds * tan
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(zs[-3:], axis=0), axis=1))])
    t = s[-1] + ds
    w = [np.prod([(t - s[j]) / (s[i] - s[j]) for j in range(3) if j != i]) for i in range(3)]
    return sum(wi * zi for wi, zi in zip(w, zs[-3:], strict=True))


def _mean_period(t: np.ndarray, y: np.ndarray, n: int = 4) -> float | None:
    """Mean of the last ``n`` periods (s) of the oscillation y(t) in the run's second half: the spacing of its
    rising crossings through its mean, each counted only after y has been below the mean by a quarter of the
    half range.  None with fewer than n + 1 such crossings.  Not the lateral rate's zeros: in flange contact
    the wheel bounces off the flange, and the rate changes sign several times in one period (Table 4-3's
    (2.85e6, 1.84e6) vehicle cell at 52 m/s: three falls through zero per period)."""
    h = t >= 0.5 * (t[0] + t[-1])
    t, y = t[h], y[h] - y[h].mean()
    band = 0.25 * 0.5 * np.ptp(y)
    if not band > 0:
        return None
    crossings, armed = [], False
    for i in range(1, len(y)):
        armed = armed or y[i - 1] < -band
        if armed and y[i - 1] < 0 <= y[i]:
            crossings.append(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]))
            armed = False
    return float(np.diff(crossings[-n - 1:]).mean()) if len(crossings) > n else None


#: a run that a first orbit is taken from goes on, ``t_run`` s at a time up to CYCLE_RUN_MAX_S, until its state at
#: the section comes back within CYCLE_SETTLED (max norm, SI units) from one period to the next.  On Table 4-3's
#: (2.85e6, 1.84e6) vehicle cell at 52 m/s a multiplier of about 0.983 drifts the rear wheelsets' offsets for
#: minutes: after 60 s the section state still moved 1.8e-4 a period and Newton diverged from it; after 120 s, 5e-6
CYCLE_SETTLED = 1e-5
CYCLE_RUN_MAX_S = 240.0


def _section_drift(t: np.ndarray, X: np.ndarray, k: int, c: float, rising: bool) -> float:
    """max |x_j+1 - x_j| between the run's last two crossings of the section x[k] = c in one direction (the
    states linearly interpolated to each crossing); inf with fewer than two."""
    y = X[:, k] - c if rising else c - X[:, k]
    i = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    if len(i) < 2:
        return np.inf
    w = (y[i] / (y[i] - y[i + 1]))[-2:, None]
    Xc = X[i[-2:]] + w * (X[i[-2:] + 1] - X[i[-2:]])
    return float(np.abs(Xc[1] - Xc[0]).max())


def _cycle_from_run(model: Model, p: np.ndarray, u: np.ndarray, x: np.ndarray, V: float, iyd: int,
                    t_run: float = 60.0, report: dict | None = None) -> tuple[np.ndarray, tuple[int, float]]:
    """z = (x0, T, V) of the cycle a run from state ``x`` at ``V`` (m/s) settles on, and the phase condition
    (k, c), x0[k] = c, it is to be continued with.  The run goes on ``t_run`` s at a time until it has settled
    (``CYCLE_SETTLED``) or for CYCLE_RUN_MAX_S.  T (s) is the mean of its last four periods (``_mean_period``).
    A starting guess for Newton, not an orbit.  ``report`` (a dict) receives the last period-to-period drift and
    the time run, ``settle_drift`` = (drift, s)."""

    q = np.asarray(p, dtype=float).copy()
    q[model.speed_index] = V
    xs, t_done = np.asarray(x, dtype=float), 0.0
    while True:
        r = simulate(model, q, x0=xs, t_end=t_run, inputs=u, dt_out=1e-3, stop_on_derailment=False)
        t_done += t_run
        z, (k, c), i0 = _cycle_in_run(model, r, V, iyd, t_done)
        drift = _section_drift(r.t, r.x, k, c, rising=bool(r.x[min(i0 + 1, len(r.t) - 1), k] >= r.x[i0, k]))
        if drift < CYCLE_SETTLED or t_done >= CYCLE_RUN_MAX_S:
            if report is not None:
                report["settle_drift"] = (drift, t_done)
            return z, (k, c)
        xs = r.x[-1]
        interrupt_check()


def _cycle_in_run(model: Model, r, V: float, iyd: int, t_done: float) -> tuple[np.ndarray, tuple[int, float], int]:
    """(z, (k, c), index of x0 in the run) of ``_cycle_from_run`` from one stretch of the run, ``r``.

    On a model with contact regimes x0 is the middle of the longest stretch of the last period on which every wheel
    is in tread contact, and k the lateral displacement of the wheelset crossing it fastest (relative to its
    amplitude): at a turning point the leading wheel slides on the two-point boundary, where the flow map is not
    differentiable, and a shooting from there fails (Table 4-3's (2.85e6, 5.84e5) vehicle cell: Newton failed
    below 44.0 m/s, once the rear bogie's wheelset was sliding at the start too).  Without regimes x0 is the last
    turning point, k = ``iyd``, c = 0, as from the Hopf point."""
    wheelsets = model.structure.wheelsets
    iy = next((ws.lateral for ws in wheelsets if ws.lateral_rate == iyd), None)
    T = _mean_period(r.t, r.x[:, iyd if iy is None else iy])
    if T is None:
        raise ValueError(f"the run at {V:g} m/s settles on no oscillation (fewer than 5 periods in the last "
                         f"half of {t_done:g} s); start from a state on a hunting cycle")
    rows = [ws.regime_output for ws in wheelsets]
    if any(row is None for row in rows):
        yd = r.x[:, iyd]
        k = np.flatnonzero((yd[:-1] > 0) & (yd[1:] <= 0))[-1]
        w = yd[k] / (yd[k] - yd[k + 1])          # linear interpolation to the zero of the rate
        return np.concatenate([r.x[k] + w * (r.x[k + 1] - r.x[k]), [T, V]]), (iyd, 0.0), int(k)
    last = np.flatnonzero(r.t >= r.t[-1] - T)          # the last period, on the output grid
    X = r.x[last]
    tread = np.all(np.rint(r.y[np.ix_(last, rows)]) == 0, axis=1)
    if not tread.any():
        raise ValueError(f"the cycle at {V:g} m/s is never in tread contact on every wheel; no section to start on")
    run = best = end = 0
    for i, t in enumerate(np.concatenate([tread, tread])):   # twice round: a stretch across the period's ends
        run = run + 1 if t else 0
        if run > best:
            best, end = run, i
    i_mid = (end - min(best, len(last)) // 2) % len(last)
    x0 = X[i_mid]
    spread = np.ptp(X[:, [ws.lateral for ws in wheelsets]], axis=0)
    speed = np.abs(x0[[ws.lateral_rate for ws in wheelsets]]) / np.maximum(spread, 1e-12)
    ks = wheelsets[int(np.argmax(speed))].lateral
    return np.concatenate([x0, [T, V]]), (ks, float(x0[ks])), int(last[i_mid])


def _amplitude_steps(branch: Branch, z, n, iy, iv, a0, a_max, da_range, n_points, v_range, eq_at, newton, point,
                     stats, progress, handover, a_flange=np.inf) -> tuple[np.ndarray, int, bool]:
    """Natural continuation in the turning-point amplitude a = x0[y] - x*[y](V) (m) from the first orbit z, until
    the amplitude steps fail: then (last orbit, steps taken, True) for pseudo-arclength to go on from; (.., False)
    when the branch left the range or the steps ran out.  No step jumps past ``a_flange`` (m, the flange
    clearance) by more than 10 um, and from there, or from the first orbit that ``handover(z)`` says switches
    contact regimes, steps are at most ``da_max`` / 20: in flange contact the whole branch lies within the
    two-point band (about 1 mm) while its speed changes by metres per second.  Amplitude is a good parameter
    there (V(a) has its folds as extrema, found by the vertex of a parabola through three orbits); where the
    amplitude itself turns back the steps fail and pseudo-arclength takes over."""
    da_min, da_max = da_range
    a, da = a0, min(da_max, max(a0, 1e-5))
    z_prev = a_prev = None
    cap = da_max
    for step in range(1, n_points + 1):
        while True:
            a_new = min(a + min(da, cap), a_max, a_flange + 1e-5 if a < a_flange else np.inf)
            zp = z if z_prev is None else z + (z - z_prev) * (a_new - a) / (a - a_prev)   # secant predictor

            def cond(zz, a_new=a_new):
                dg = np.zeros(n + 2)
                dg[iy] = 1.0
                return zz[iy] - eq_at(zz[n + 1])[iy] - a_new, dg

            zn, J, ok = newton(zp, cond, it=15, guard=True)
            if ok:
                break
            da = 0.5 * min(da, cap)
            if da < da_min:
                return z, step - 1, True
        z_prev, a_prev, z, a = z, a, zn, a_new
        if stats["iterations"] <= 3:
            da = min(da_max, 1.5 * da)
        pt = point(z, J)
        branch.points.append(pt)
        if progress:
            progress(pt, step, n_points)
        pts = branch.points
        branch.folds_mps = folds_of(pts)
        for kind in secondary_bifurcations(pts[-2], pt):
            branch.secondary.append((pt.speed_mps, kind))
        if a >= a_max or not (v_range[0] < pt.speed_mps < v_range[1]):
            branch.status = f"{len(pts)} orbits; stopped: reached the amplitude limit or left the speed range"
            branch.left_range = True
            return z, step, False
        if cap == da_max and (a >= a_flange or handover(z)):
            cap = da_max / 20
    branch.status = f"{len(branch.points)} orbits in {n_points} amplitude steps"
    return z, n_points, False


def folds_of(points: list[OrbitPoint], dv: float = FOLD_DV_MPS) -> list[float]:
    """The folds (m/s) of a branch, in order along it: the extrema of V from which V turns back by more than
    ``dv`` (m/s) on either side (a zigzag filter over the orbits' speeds, ``FOLD_DV_MPS``), each at the vertex of
    the parabola V(a) through the extreme orbit and its neighbours where their amplitudes are monotone (amplitude
    steps), else at the extreme orbit's speed.  The vertex is taken only where it moves the fold by at most half
    the larger of the two speed steps beside it (on a parabola through evenly spaced orbits it moves it by at
    most a quarter): where V(a) kinks, as where a branch turns on reaching the flange, the parabola through the
    kink extrapolates far past the orbits (30.50 m/s from orbits at 30.764, 30.764 and 30.995 m/s, the vehicle
    of Table 4-3's (9.12e5, 5.84e5) cell), and the extreme orbit is the fold."""
    v = [q.speed_mps for q in points]
    folds: list[float] = []
    d, k = 0, 0
    for i in range(1, len(v)):
        if d == 0:
            if abs(v[i] - v[0]) > dv:
                d, k = (1 if v[i] > v[0] else -1), i
        elif d * (v[i] - v[k]) > 0:
            k = i
        elif d * (v[k] - v[i]) > dv:
            a = [q.amplitude_m for q in points[k - 1:k + 2]]
            monotone = len(a) == 3 and (a[0] - a[1]) * (a[1] - a[2]) > 0
            vt = _vertex(a, v[k - 1:k + 2]) if monotone else v[k]
            if abs(vt - v[k]) > 0.5 * max(abs(v[k - 1] - v[k]), abs(v[k + 1] - v[k])):
                vt = v[k]
            folds.append(vt)
            d, k = -d, i
    return folds


def _vertex(a: list[float], v: list[float]) -> float:
    """Extreme value (m/s) of the parabola through three (amplitude, speed) points."""
    c = np.polyfit(np.asarray(a) - a[1], v, 2)
    if c[0] == 0:
        return float(v[1])
    return float(np.polyval(c, -c[1] / (2 * c[0])))


def _unstable_counts(mult: np.ndarray, tol: float = 1e-6) -> tuple[int, int]:
    """(real multipliers below -1, complex multipliers outside the unit circle) among the nontrivial ones."""
    nontriv = np.delete(mult, np.argmin(np.abs(mult - 1)))
    real = np.abs(nontriv.imag) <= tol * np.maximum(1.0, np.abs(nontriv))
    out = np.abs(nontriv) > 1 + tol
    return int(np.sum(real & out & (nontriv.real < 0))), int(np.sum(~real & out))


def secondary_bifurcations(before: OrbitPoint, after: OrbitPoint) -> list[str]:
    """Secondary bifurcations between two orbits from their Floquet multipliers: "period_doubling" when a real
    multiplier crosses -1, "torus" (Neimark-Sacker) when a complex pair crosses the unit circle, each by more than
    the coarser of the two orbits' multiplier resolutions."""
    tol = max(before.multiplier_tol, after.multiplier_tol)
    (pd0, ns0) = _unstable_counts(np.asarray(before.multipliers), tol)
    (pd1, ns1) = _unstable_counts(np.asarray(after.multipliers), tol)
    return (["period_doubling"] if pd0 != pd1 else []) + (["torus"] if ns0 != ns1 else [])


def hopf_kind(points: list[OrbitPoint], v_hopf: float) -> str:
    """Sub- or supercritical, from the branch's own first orbits: a supercritical Hopf bends towards higher
    speed with stable orbits, a subcritical one towards lower speed with unstable orbits.  Orbits that say
    otherwise (say, towards higher speed but unstable) give "undetermined" rather than a verdict the data
    contradict."""
    first = points[: min(CLASSIFY_ORBITS, len(points))]
    if len(first) < 2:
        return "undetermined"
    forward = first[-1].speed_mps > v_hopf
    stable = sum(q.stable for q in first[1:]) > (len(first) - 1) / 2
    if forward and stable:
        return "supercritical"
    if not forward and not stable:
        return "subcritical"
    return "undetermined"


def nonlinear_speed(model: Model, p: np.ndarray, u: np.ndarray, branch: Branch, v_linear: float,
                    rate_mps2: float = 0.05, dwell_s: float | None = None, skip_ramp: bool = False,
                    progress: Callable[[str], None] | None = None) -> tuple[float | None, str, str]:
    """The nonlinear critical speed (m/s) from a branch, the method that gave it ("continuation" or "ramp")
    and that method's status.

    A supercritical branch, or one that folds, gives it directly (lowest stable cycle). A subcritical branch that
    ends without a fold (the continuation stopped, or left its amplitude range before turning) does not: the stable
    large-amplitude cycle is then found by the ramp method from 1.3 x ``v_linear`` (m/s) at ``rate_mps2`` (m/s^2),
    dwelling ``dwell_s`` s at each speed (``ramp_method``), instead. Nor does a branch whose steps ran out on
    unstable orbits before it left its range: further folds may bring stable cycles at lower speeds (Table 4-3's
    (2.85e6, 1.84e6) vehicle cell folds at 49.37, 50.22 and 47.40 m/s within 4.3 mm, the thesis method hunts down to
    46.6); the ramp runs too, and the lower speed is the answer. Nor, on a profile with a flange, does a subcritical
    branch whose steps ran out on stable tread cycles, short of the flange: the flange-hunting cycle may be a branch
    of its own reaching far lower (Table 4-3's (2.85e6, 5.84e5) vehicle cell folds on the tread at 68.23 m/s within
    1 mm, while runs from the hunting motion at 88.9 m/s keep hunting in flange contact at 50 m/s; the ramp says
    40.25, measured)."""
    v_cont = branch.nonlinear_critical_speed_mps
    if branch.hopf == "from a simulated cycle" and branch.folds_mps:
        # the run's branch turned back at its fold: its lowest stable cycle is the speed down to which that hunting
        # lasts (whatever the Hopf branch does, which this branch was not followed from), unless a run from it
        # just below the fold settles onto another cycle
        return _below_fold(model, p, u, branch, v_linear, rate_mps2, dwell_s, progress, skip_ramp)
    if branch.hopf == "from a simulated cycle" and branch.ends_at_grazing:
        # stable to its end, where the flange contact that carries the cycle vanishes: a non-smooth fold
        return branch.grazing_mps, "continuation", branch.status
    y_fc = model.flange_clearance(p)
    short_of_flange = (branch.hopf == "subcritical" and np.isfinite(y_fc) and bool(branch.points)
                       and max(q.amplitude_m for q in branch.points) < y_fc)
    if branch.hopf == "supercritical" or branch.folds_mps:
        if branch.left_range or not branch.points or (branch.points[-1].stable and not short_of_flange):
            if branch.folds_mps and branch.points:
                return _below_fold(model, p, u, branch, v_linear, rate_mps2, dwell_s, progress, skip_ramp)
            return _checked(branch, v_linear, v_cont, "continuation", branch.status)
    if skip_ramp:
        return None, "continuation", (f"{branch.status}; no nonlinear critical speed from the branch, and the ramp "
                                      f"method was skipped")
    if progress is not None:
        progress(f"{branch.hopf} branch {'without a fold' if not branch.folds_mps else 'not settled'}: the ramp "
                 f"method from {1.3 * v_linear:.2f} m/s for the nonlinear speed")
    r = nonlinear.ramp_method(model, p, u, v_start=1.3 * v_linear, rate_mps2=rate_mps2, dwell_s=dwell_s,
                              progress=progress)
    if v_cont is not None and (r.critical_speed_mps is None or v_cont <= r.critical_speed_mps):
        return _checked(branch, v_linear, v_cont, "continuation", f"{branch.status}; the ramp method: {r.status}")
    branch.decided_by = r.wheelset
    return _checked(branch, v_linear, r.critical_speed_mps, "ramp", r.status)


#: a run from a branch's lowest stable cycle, this far (relative) below it, says whether the hunting ends there: a
#: fold ends one branch of cycles, and below it the motion may settle onto another (the coach's branch from a run
#: at 40 m/s, both bogies hunting, folds at 39.80 m/s, while below it the rear bogie alone goes on hunting in flange
#: contact, 30 s runs at 39.0 m/s included)
FOLD_CHECK_REL = 0.01
#: the length of that run (s): the ramp's longest settle (``SLOW_DECAY_DWELLS`` vehicle dwells) and more
FOLD_CHECK_S = 60.0


def _below_fold(model: Model, p, u, branch: Branch, v_linear: float, rate_mps2: float, dwell_s: float | None,
                progress, skip_ramp: bool) -> tuple[float | None, str, str]:
    """The answer of a branch that folds, its lowest stable cycle, checked by a run from that cycle
    ``FOLD_CHECK_REL`` below it for ``FOLD_CHECK_S`` s: where the run decays, the hunting ends at the fold; where
    it keeps hunting, it has settled onto another cycle, and the ramp from that run's end gives the speed down to
    which the hunting lasts."""
    v_cont = branch.nonlinear_critical_speed_mps
    low = min((q for q in branch.points if q.stable), key=lambda q: q.speed_mps, default=None)
    if low is None:
        return _checked(branch, v_linear, v_cont, "continuation", branch.status)
    below = (1 - FOLD_CHECK_REL) * low.speed_mps
    q = model.with_speed(p, below)
    if progress is not None:
        progress(f"checking the fold: {FOLD_CHECK_S:g} s from the lowest stable cycle at {below:.3f} m/s")
    c = nonlinear.classify(model, q, u, t_end=FOLD_CHECK_S, x0=low.x0)
    if c.verdict == "decaying":
        return _checked(branch, v_linear, v_cont, "continuation",
                        f"{branch.status}; a run from the lowest stable cycle decays at {below:.3f} m/s")
    seen = f"a run from the lowest stable cycle keeps hunting at {below:.3f} m/s on {c.wheelset} ({c.verdict})"
    if skip_ramp:
        return None, "continuation", f"{branch.status}; {seen}: the fold is not the end of the hunting, and the " \
                                     f"ramp method was skipped"
    r = nonlinear.ramp_method(model, p, u, v_start=below, rate_mps2=rate_mps2, dwell_s=dwell_s,
                              progress=progress, x_start=c.end_state)
    branch.decided_by = r.wheelset or c.wheelset
    if r.critical_speed_mps is None:
        return None, "ramp", f"{seen}; the ramp from there: {r.status}"
    return _checked(branch, v_linear, r.critical_speed_mps, "ramp", f"{seen}; the ramp from there: {r.status}")


#: a subcritical branch's nonlinear critical speed may lie at most this far (relative) above its Hopf point: the
#: methods' own resolution (the ramp's and the thesis method's bisection to 1 %)
SUBCRITICAL_EXCESS_REL = 0.01


def _checked(branch: Branch, v_linear: float, v: float | None, how: str, status: str
             ) -> tuple[float | None, str, str]:
    """A subcritical branch has unstable cycles below its Hopf point, so its nonlinear critical speed cannot lie
    above the linear one: such an answer is a contradiction between the methods (one of them watched the wrong
    motion), reported as the status, never returned as the speed."""
    if v is not None and branch.hopf == "subcritical" and v > v_linear * (1 + SUBCRITICAL_EXCESS_REL):
        return None, how, (f"contradiction: the Hopf at {v_linear:.3f} m/s is subcritical, yet the {how} method "
                           f"gives {v:.3f} m/s above it ({status}); no nonlinear critical speed is reported")
    return v, how, status


@dataclass
class NonlinearSpeed:
    """A nonlinear critical speed by one method (``nonlinear_critical_speed``)."""

    speed_mps: float | None
    status: str
    wheelset: str                   # label of the wheelset that decides ("" where none does)
    hopf: str = ""                  # continuation: the Hopf type
    folds_mps: list[float] = field(default_factory=list)


def nonlinear_critical_speed(model: Model, p: np.ndarray, u: np.ndarray, method: str, v_linear: float,
                             options: dict | None = None, progress: Callable[[str], None] | None = None
                             ) -> NonlinearSpeed:
    """The nonlinear critical speed (m/s) of one case by ``method``: "thesis" (``thesis_method`` bracketed from
    the linear critical speed ``v_linear``), "ramp" (``ramp_method`` from ``ramp_start_factor`` x ``v_linear``) or
    "continuation" (the branch from the Hopf point, ``nonlinear_speed``).  ``options``: the study options of
    these methods (``tol_rel``, ``rate_mps2``, ``dwell_s``, ``ramp_start_factor``, ``n_points``, ``ds``,
    ``amplitude0``); the command line and the studies both call this."""
    o = options or {}
    if method == "thesis":
        r = nonlinear.thesis_method(model, p, u, guess=v_linear, tol_rel=o.get("tol_rel", 0.01))
        return NonlinearSpeed(r.critical_speed_mps, r.status, r.wheelset)
    if method == "ramp":
        r = nonlinear.ramp_method(model, p, u, v_start=o.get("ramp_start_factor", 1.3) * v_linear,
                                  rate_mps2=o.get("rate_mps2", 0.05), tol_rel=o.get("tol_rel", 0.01),
                                  dwell_s=o.get("dwell_s"), progress=progress)
        return NonlinearSpeed(r.critical_speed_mps, r.status, r.wheelset)
    one_of("nonlinear method", method, NONLINEAR_METHODS)

    def step(pt, k, n):
        if progress is not None:
            progress(f"orbit {k}/{n}: {pt.speed_mps:.3f} m/s, {1e3 * pt.amplitude_m:.3f} mm")

    b = continue_orbits(model, p, u, n_points=o.get("n_points", 30), ds=o.get("ds", 1e-2),
                        amplitude0=o.get("amplitude0", 3e-4), progress=step)
    v, how, status = nonlinear_speed(model, p, u, b, v_linear, rate_mps2=o.get("rate_mps2", 0.05),
                                     dwell_s=o.get("dwell_s"), progress=progress)
    label = b.decided_by if how == "ramp" else next(
        (w.label for w in model.structure.wheelsets if w.body == b.amplitude_wheelset), "")
    text = f"continuation: {status}" if how == "continuation" else f"continuation, then the ramp: {status}"
    return NonlinearSpeed(v, text, label, b.hopf, list(b.folds_mps))
