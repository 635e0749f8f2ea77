"""Optimal primary-stiffness schedules through CasADi's nlpsol (IPOPT).

**Time schedule** (thesis section 5.4's question: the best path for raising the stiffness).  At a speed above
the passive onset, k_px of every wheelset is piecewise constant on a control grid within [k_lo, k_hi] (N/m).
The optimiser uses the full nonlinear model, not a linearisation: the centre-plate Coulomb friction slips at
yaw rates above T_0/C_0 = 0.3 mrad/s, far below hunting rates, so the locked-bolster linearisation mispredicts
the motion even at 0.3 mm amplitude (measured).  Two transcriptions:

* ``collocation`` (default): Radau IIA direct collocation (solvers/control/collocation.py, 3 points per 0.02 s) of the
  model's smooth right-hand side, in which the centre plate's kinked law (eq 3.8) is T_0 tanh(C_0 r / T_0)
  (``Model.smooth_rhs``); IPOPT with the exact Hessian.  On the full vehicle this converges where shooting on
  the exact model does not: the band edge of eq 3.8 is a kink in the dynamics that makes CVODES's forward
  sensitivities fail and leaves IPOPT without a usable derivative there (benchmarks/RESULTS.md).
* ``shooting``: direct multiple shooting, one CVODES integration of the exact rhs per control interval with
  exact first derivatives from forward sensitivities (IPOPT with a limited-memory Hessian).

The contact is kept in the tread regime at the nodes by constraint.  Objective: stiffness use
int sum_i (k_i - k_lo)/(k_hi - k_lo) dt (s) plus ``ride_weight`` times int (a_c / 1 m s^-2)^2 dt (carbody
lateral acceleration); constraints: every wheel excursion below y_FC and every wheelset's lateral displacement
and yaw below ``decay_fraction`` of their initial values over the last 0.3 s of the horizon.  The answer is then
re-simulated with the full nonlinear model (time-series input) to verify it.

**Speed schedule**.  For operating speeds V_op on a grid, the smallest uniform k_px (optionally k_py) such that
the linear onset speed is at least ``margin`` x V_op: minimise log k subject to the largest real part of the
eigenvalues of the centred-equilibrium Jacobian being <= -``sigma_min`` (1/s) at speeds from 0.75 to 1 x margin x V_op,
with the exact eigenvalue sensitivity d sigma / d k = Re(w^H (dA/dk) v) / (w^H v) as the constraint gradient.
Every point is verified by the critical-speed calculator.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
import scipy.linalg as sla

from railhunt.solvers.control.collocation import defects, point_times, radau
from railhunt.solvers.control.laws import controller, metrics, relative_yaw
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.simulate import IntegrationError, simulate
from railhunt.solvers.dynamics.stability import equilibrium
from railhunt.solvers.runtime.callback import NumpyFunction
from railhunt.solvers.runtime.choices import one_of
from railhunt.solvers.runtime.interrupt import requested as interrupt_requested
from railhunt.solvers.runtime.interrupt import reraise_interrupt
from railhunt.solvers.runtime.model import Model

#: Transcriptions of the time schedule's optimal control problem: Radau collocation of the smooth model, or
#: multiple shooting with CVODES on the exact one
TRANSCRIPTIONS = ("collocation", "shooting")
#: The decay condition on the horizon's last 0.3 s: every node within the fraction, or the rms
DECAY_NORMS = ("peak", "rms")
#: IPOPT's initial guess: every k_px stiff, or halfway between soft and stiff
STARTS = ("stiff", "half")
#: The stiffness-schedule problems of ``railhunt schedule-stiffness``
PROBLEMS = ("time", "speed", "curving")


def affine_jacobians(model: Model, p: np.ndarray, u0: np.ndarray, idx: list[int], k_lo: float):
    """x*, A_0 = df/dx at k = k_lo and A_i = d(df/dx)/dk_i (1/(N/m) per entry) for the inputs ``idx``."""
    u = np.asarray(u0, dtype=float).copy()
    u[idx] = k_lo
    xe = equilibrium(model, p, u)
    A0 = model.jac_x(xe, u, p)
    Ai = []
    for i in idx:
        du = u.copy()
        du[i] = k_lo + 1e5
        xe_i = equilibrium(model, p, du)
        if np.max(np.abs(xe_i - xe)) > 1e-12:
            raise ValueError(f"the centred equilibrium moves with {model.input_names[i]}: not affine")
        Ai.append((model.jac_x(xe, du, p) - A0) / 1e5)
    return xe, A0, Ai


@dataclass
class TimeSchedule:
    status: str                       # IPOPT's return status
    success: bool
    speed_mps: float
    t_control_s: np.ndarray           # start of each control interval (s)
    k_px: np.ndarray                  # (n_intervals, n_wheelsets) N/m
    stiffness_use_s: float            # int sum_i (k_i - k_lo)/(k_hi - k_lo) dt (s), optimiser's model
    objective: float
    wall_time_s: float
    #: the optimiser's node trajectory: t (s), every wheelset's lateral displacement (m, by label) and the leading
    #: one's (``lead_lateral_m``)
    predicted: dict = field(default_factory=dict)
    method: str = "collocation"       # "collocation" (smooth rhs) or "shooting" (exact rhs)
    iterations: int = 0
    # the always-stiff run's decay measure over its bound (``stiff_decay_ratio``): above 1 even k_hi on every
    # wheelset misses the decay condition, and the problem is likely infeasible
    stiff_decay_ratio: float = float("nan")


def _state_scale(model: Model) -> np.ndarray:
    """Node scaling (1 mm, 1 mrad, 10 mm/s; rails 10 um) that keeps the NLP's rows O(1)."""
    d = np.full(model.nx, 1e-3)
    for b in model.structure.bodies:
        for k in b.rates.values():
            d[k] = 1e-2
        if b.kind == "rail":
            for k in b.coordinates.values():
                d[k] = 1e-5
    return d


#: the exact model's re-simulation verifies a schedule when it meets the optimiser's decay condition within this
#: factor (``decay_ratio``): the optimiser's smooth centre plate differs from the exact one (at 25 m/s the exact
#: run meets it to 1.2 %, at 55 m/s it misses by 1.8x: the soft phases amplify the difference, measured)
VERIFY_RATIO = 1.1


def _decay_amplitudes(model: Model, dx0: np.ndarray) -> dict[int, float]:
    """The initial amplitude (m or rad) each wheelset's lateral displacement and yaw must decay from: the largest
    initial deviation of any wheelset (a wheelset may start centred; on the thesis's disturbance the leading
    wheelset's, as before)."""
    ws = model.structure.wheelsets
    lat = max(abs(dx0[w.lateral]) for w in ws)
    yaw = max(abs(dx0[w.yaw]) for w in ws)
    out = {}
    for w in ws:
        out[w.lateral] = lat
        out[w.yaw] = yaw
    return out


def decay_ratio(model: Model, t: np.ndarray, x: np.ndarray, xe: np.ndarray, dx0: np.ndarray, horizon_s: float,
                decay_fraction: float = 0.1, decay_norm: str = "rms") -> float:
    """The time problem's decay condition (``_node_constraints``) on a run sampled at times ``t`` (s, states
    ``x``, one row per sample) about the equilibrium ``xe``: the largest, over every wheelset's lateral
    displacement and yaw, of the measure over the last 0.3 s of ``horizon_s`` divided by its bound.  At most 1
    meets the condition; "rms": root mean square against ``decay_fraction`` / sqrt(2) of the initial amplitude,
    "peak": largest deviation against ``decay_fraction`` of it."""
    late = (t > horizon_s - 0.3 + 1e-9) & (t <= horizon_s + 1e-9)
    worst = 0.0
    for k, a in _decay_amplitudes(model, dx0).items():
        dev = x[late, k] - xe[k]
        meas = np.sqrt(np.mean(dev ** 2)) * np.sqrt(2) if decay_norm == "rms" else np.abs(dev).max()
        worst = max(worst, float(meas / (decay_fraction * a)) if a > 0 else 0.0)
    return worst


def stiff_decay_ratio(model: Model, p: np.ndarray, u0: np.ndarray, x0: np.ndarray, k_lo: float, k_hi: float,
                      horizon_s: float = 2.0, decay_fraction: float = 0.1, decay_norm: str = "rms",
                      run=None) -> float:
    """``decay_ratio`` of the exact model's run from ``x0`` with k_px at ``k_hi`` (N/m) on every wheelset over
    ``horizon_s`` (s), about the equilibrium at ``k_lo`` (the time problem's): above 1 the stiffest passive
    vehicle misses the decay condition (the vehicle at 60 m/s over 2 s: 1.7, measured), so the time problem is
    likely infeasible (longer horizon or a larger decay fraction).  ``run``: that run, if already simulated."""

    idx = model.input_indices("k_px")
    u_lo = np.asarray(u0, dtype=float).copy()
    u_lo[idx] = k_lo
    xe = equilibrium(model, p, u_lo)
    if run is None:
        u_hi = u_lo.copy()
        u_hi[idx] = k_hi
        run = simulate(model, p, x0=x0, t_end=horizon_s, inputs=u_hi, dt_out=min(0.005, horizon_s / 100),
                       stop_on_derailment=False)
    return decay_ratio(model, run.t, run.x, xe, np.asarray(x0, dtype=float) - xe, horizon_s, decay_fraction,
                       decay_norm)


def _node_constraints(model: Model, p: np.ndarray, u: np.ndarray, Xn, Zn, t_nodes: np.ndarray, dx0: np.ndarray,
                      d: np.ndarray, horizon_s: float, decay_fraction: float, decay_nodes: range,
                      decay_norm: str = "peak"):
    """Tread regime at every node (each wheel's excursion towards its flange below y_FC, eq 2.44) and decay:
    every wheelset's lateral displacement and yaw within ``decay_fraction`` of the initial ones at the nodes of
    the last 0.3 s (about half a hunting period, so that a bound at one node cannot be met by passing through
    zero).  ``Xn`` are the node states, ``Zn`` the scaled ones, ``t_nodes`` their times (s); the decay is checked
    at those of ``decay_nodes`` that lie in the last 0.3 s.  Returns [(is_decay, g, lbg, ubg)] in the order the
    NLP takes them (per wheelset its two excursions, then its two decays): IPOPT's path on the vehicle depends on
    the row order (a reordering turned Solve_Succeeded at 30 m/s into Error_In_Step_Computation, measured).
    ``decay_norm``: "peak" bounds each late node; "rms" bounds the root mean square over the late nodes by
    ``decay_fraction`` / sqrt(2) of the initial amplitude (what a sinusoid with that peak has), one row per
    wheelset and coordinate instead of one per node."""
    yfc = model.flange_clearance(p)
    late = [k for k in decay_nodes if t_nodes[k] > horizon_s - 0.3 + 1e-9]
    rest = list(range(1, len(t_nodes)))
    rows = []
    st = model.structure
    amplitude = _decay_amplitudes(model, dx0)

    def rail(axle, side, state):
        if state is not None:
            return Xn[state, rest]
        i = st.track_input(axle.body, side)  # rigid rails sit at their rest positions, the track inputs
        return float(u[i]) if i is not None else 0.0

    for axle in st.wheelsets:
        iy, ipsi = axle.lateral, axle.yaw
        rows += [(False, ca.vec(Xn[iy, rest] - rail(axle, "rail_left", axle.rail_left)) / yfc,
                  -np.inf * np.ones(len(rest)), np.ones(len(rest))),
                 (False, ca.vec(rail(axle, "rail_right", axle.rail_right) - Xn[iy, rest]) / yfc,
                  -np.inf * np.ones(len(rest)), np.ones(len(rest)))]
        for k in (iy, ipsi):
            a = amplitude[k] / d[k]
            if decay_norm == "rms":
                ms = ca.sumsqr(Zn[k, late]) / len(late) / (decay_fraction * a) ** 2
                rows.append((True, ms, np.array([-np.inf]), np.array([0.5])))
            else:
                rows.append((True, ca.vec(Zn[k, late]), -decay_fraction * a * np.ones(len(late)),
                             decay_fraction * a * np.ones(len(late))))
    return rows


def optimal_time_schedule(model: Model, p: np.ndarray, u0: np.ndarray, x0: np.ndarray, k_lo: float = 2.85e5,
                          k_hi: float = 2.85e6, horizon_s: float = 2.0, control_dt_s: float = 0.1,
                          ride_weight: float = 1.0, decay_fraction: float = 0.1, max_iter: int = 500,
                          max_cpu_s: float = 600.0, ipopt_options: dict | None = None, warm_law=None,
                          threads: int = 2, method: str = "collocation",
                          collocation_dt_s: float = 0.02, degree: int = 3,
                          plate_band_factor: float = 1.0, switch_weight: float = 0.0,
                          start: str = "stiff", start_schedule: TimeSchedule | None = None,
                          decay_penalty: float = 0.0, decay_norm: str = "rms") -> TimeSchedule:
    """Solve the time-schedule NLP (module docstring) from ``x0`` at the speed in ``p``; stiffness in N/m.

    ``method``: "collocation" (default) transcribes the model's smooth right-hand side (``Model.smooth_rhs``:
    the centre plate regularised) by Radau IIA collocation on a ``collocation_dt_s`` (s) grid of ``degree``
    points, with IPOPT's exact Hessian; "shooting" integrates the exact rhs with CVODES per control interval
    (first derivatives by forward sensitivities, limited-memory Hessian).  Either answer is an input schedule
    that ``compare_on_case`` re-simulates on the exact model.  ``warm_law`` (a SwitchingLaw) starts IPOPT from
    that law's simulated trajectory and stiffness pattern; without it, from the passive run with every k_px at
    ``k_hi`` (``start="stiff"``, default) or halfway (``"half"``).  The stiff run is a feasible point that stays
    on the tread, so the start does not depend on how an integrator resolves flange contact: from the half-stiff
    run, which reaches the flange, IPOPT's answer changed with integration details (benchmarks/RESULTS.md).
    ``decay_penalty`` > 0 makes the decay bounds elastic (slacks at that cost per unit of scaled state in the
    objective): an exact penalty once it exceeds the bounds' multipliers, which otherwise grow without limit
    where several bounds are active with dependent gradients.
    ``decay_norm`` (``_node_constraints``): "rms" (default) bounds the late nodes' root mean square, one row per
    wheelset and coordinate; "peak" bounds every late node, on which IPOPT stalls above 30 m/s on the vehicle at
    feasible points where several node bounds are active with dependent gradients (benchmarks/RESULTS.md).
    ``start_schedule`` (a TimeSchedule on the same control grid, say the answer at a neighbouring speed) starts
    IPOPT from that stiffness pattern and the exact model's run under it instead.
    ``plate_band_factor`` widens the regularised centre plate's viscous band (C_0 divided by it in the smooth
    rhs; collocation only); ``switch_weight`` adds ``switch_weight`` dt sum (w_k+1 - w_k)^2 to the objective
    (w the stiffness share, 0..1).  Both default to off: neither helped convergence (benchmarks/RESULTS.md)."""
    one_of("method", method, TRANSCRIPTIONS)
    one_of("decay_norm", decay_norm, DECAY_NORMS)
    one_of("start", start, STARTS)
    t0 = time.perf_counter()
    g = _grid(model, p, u0, x0, k_lo, k_hi, horizon_s, control_dt_s, method, collocation_dt_s, degree)
    guess, w0 = _initial_guess(model, p, x0, g, start, start_schedule, warm_law)
    ratio = stiff_decay_ratio(model, p, u0, x0, k_lo, k_hi, horizon_s, decay_fraction, decay_norm,
                              run=guess if start_schedule is None and warm_law is None and start == "stiff" else None)
    xg = np.array([np.interp(g.t_nodes, guess.t, guess.x[:, k]) for k in range(g.n)])
    z_start = np.concatenate([((xg - g.xe[:, None]) / g.d[:, None]).ravel(order="F"), w0.ravel(order="F")])
    settings = dict(ride_weight=ride_weight, decay_fraction=decay_fraction, max_iter=max_iter, max_cpu_s=max_cpu_s,
                    ipopt_options=ipopt_options, threads=threads, plate_band_factor=plate_band_factor,
                    switch_weight=switch_weight, decay_penalty=decay_penalty, decay_norm=decay_norm)
    sol, st, tight, n_s = _solve(model, p, x0, g, z_start, settings)
    xs = np.array(sol["x"]).ravel()
    n, m, nc, n_nodes = g.n, g.m, g.nc, g.n_nodes
    Zv = xs[: n * n_nodes].reshape((n, n_nodes), order="F")
    Wv = xs[n * n_nodes: n * n_nodes + m * nc].reshape((m, nc), order="F")
    slack = float(xs[n * n_nodes + m * nc:].max()) if n_s else 0.0
    lateral = {w.label: Zv[w.lateral] * g.d[w.lateral] + g.xe[w.lateral] for w in model.structure.wheelsets}
    pred = {"t": g.t_nodes, "lateral_m": lateral, "lead_lateral_m": lateral[model.structure.wheelsets[0].label]}
    status = st.get("return_status", "unknown") + (" (after a retry with 100x tighter integration)" if tight else "")
    if slack > 1e-6:   # the elastic decay bounds were not met: say by how much (scaled state, 1 = 1 mm or 1 mrad)
        status += f" (decay bounds exceeded by up to {slack:.2g} mm or mrad)"
    return TimeSchedule(status, bool(st.get("success", False)), model.speed_of(p), control_dt_s * np.arange(nc),
                        (k_lo + g.scale * Wv).T, float(control_dt_s * Wv.sum()), float(sol["f"]),
                        time.perf_counter() - t0, pred, method, int(st.get("iter_count", 0)), ratio)


@dataclass
class _Grid:
    """The time schedule's discretisation and scaling: states n, controlled wheelsets m (inputs ``idx``), control
    intervals nc of ``control_dt_s`` (s); collocation intervals of ``collocation_dt_s`` (s), ``per`` to a
    control interval, with the Radau scheme ``rad``; node times ``t_nodes`` (s); the soft inputs ``u_lo`` and
    their equilibrium ``xe``, the state scale ``d`` and the start's offset ``dx0`` from it."""

    n: int
    m: int
    nc: int
    idx: list
    u_lo: np.ndarray
    xe: np.ndarray
    k_lo: float
    scale: float                  # k_hi - k_lo (N/m)
    d: np.ndarray
    dx0: np.ndarray
    iac: int | None               # the carbody's lateral velocity (ride), if the model has a carbody
    method: str
    control_dt_s: float
    horizon_s: float
    t_nodes: np.ndarray
    n_nodes: int
    collocation_dt_s: float = 0.0
    degree: int = 0
    per: int = 0
    n_int: int = 0
    rad: object = None


def _grid(model: Model, p, u0, x0, k_lo, k_hi, horizon_s, control_dt_s, method, collocation_dt_s, degree) -> _Grid:
    idx = model.input_indices("k_px")
    nc = int(round(horizon_s / control_dt_s))
    u_lo = np.asarray(u0, dtype=float).copy()
    u_lo[idx] = k_lo
    xe = equilibrium(model, p, u_lo)
    car = model.structure.carbody
    g = _Grid(model.nx, len(idx), nc, idx, u_lo, xe, k_lo, k_hi - k_lo, _state_scale(model),
              np.asarray(x0, dtype=float) - xe, car.rates.get("y") if car is not None else None, method,
              control_dt_s, horizon_s, control_dt_s * np.arange(nc + 1), nc + 1)
    if method == "collocation":
        per = int(round(control_dt_s / collocation_dt_s))
        if per < 1 or abs(per * collocation_dt_s - control_dt_s) > 1e-9 * control_dt_s:
            raise ValueError(f"the control interval {control_dt_s:g} s must be a whole number of collocation "
                             f"intervals of {collocation_dt_s:g} s")
        g.rad, g.per, g.n_int, g.degree, g.collocation_dt_s = radau(degree), per, nc * per, degree, collocation_dt_s
        g.t_nodes = point_times(g.rad, collocation_dt_s, g.n_int)
        g.n_nodes = len(g.t_nodes)
    return g


def _collocation(model: Model, p, g: _Grid, Xn, W, plate_band_factor: float):
    """The defects, their bounds, the ride term and IPOPT's options of Radau collocation of the smooth rhs."""
    n, degree, n_int = g.n, g.degree, g.n_int
    f = model.smooth_rhs()
    # the input of every collocation point: its control interval's stiffness
    Wp = ca.horzcat(*[W[:, (k // g.per)] for k in range(n_int) for _ in range(degree)])
    U = ca.MX(ca.repmat(ca.DM(g.u_lo), 1, n_int * degree))
    for j, i in enumerate(g.idx):
        U[i, :] = g.k_lo + g.scale * Wp[j, :]
    ps = np.asarray(p, dtype=float).copy()
    for name, par in model.params.items():
        if name.partition("@")[0] == "C_0":
            ps[par.index] /= plate_band_factor
    # serial: the evaluations are ~1 % of the solve (MUMPS dominates); threads only add overhead
    F = f.map(n_int * degree, "serial")(Xn[:, 1:], U, ca.repmat(ca.DM(ps), 1, n_int * degree))
    defect_rows = [ca.vec(ca.diag(ca.DM(1.0 / g.d)) @ r) for r in defects(g.rad, Xn, F, g.collocation_dt_s, n_int)]
    zeros = [np.zeros(n * n_int)] * degree
    ride = (g.collocation_dt_s * ca.sum2(ca.repmat(ca.DM(g.rad.b).T, 1, n_int) * F[g.iac, :] ** 2)
            if g.iac is not None else ca.MX(0))
    # exact Hessian (the smooth rhs is twice differentiable); the adaptive barrier update and AMD ordering cut
    # IPOPT's iterations and MUMPS's factorisation time on this banded KKT system, and a pivot tolerance of 1e-4
    # (MUMPS's default 1e-6) keeps its factorisation accurate enough for IPOPT's steps: with 1e-6 the vehicle at
    # 25 m/s ended in Error_In_Step_Computation and at 30 m/s at the CPU limit, with 1e-4 both converge (measured,
    # benchmarks/RESULTS.md)
    opts = {"ipopt.mu_strategy": "adaptive", "ipopt.mumps_pivot_order": 0, "ipopt.mumps_pivtol": 1e-4}
    return defect_rows, zeros, list(zeros), ride, opts


def _shooting(model: Model, p, g: _Grid, Xn, W, tight: bool, threads: int):
    """The interval defects, their bounds, the ride term and IPOPT's options of multiple shooting with CVODES
    on the exact rhs; ``tight``: the retry's 100x tighter, staggered integration."""
    n, m, nc = g.n, g.m, g.nc
    f = model._vm_functions()["rhs"]  # twice differentiable: CVODES forward sensitivities need d(jac)/dx
    x = ca.MX.sym("x", n)
    w = ca.MX.sym("w", m)
    u = ca.MX(ca.DM(g.u_lo))
    for j, i in enumerate(g.idx):
        u[i] = g.k_lo + g.scale * w[j]
    xdot = f(x, u, ca.DM(p))
    quad = xdot[g.iac] ** 2 if g.iac is not None else ca.MX(0)
    # CVODES can fail its error test at the centre plate's friction band edge (T0/C0 ~ 0.3 mrad/s, a stick mode
    # with a ~1e-5 s time constant) at some iterate; the retry integrates 100x tighter, staggered
    o = {"abstol": 1e-8, "reltol": 1e-5, "max_num_steps": 100000, "disable_internal_warnings": True}
    if tight:
        o.update(abstol=1e-10, reltol=1e-7, sensitivity_method="staggered", fsens_err_con=False)
    Fi = ca.integrator("interval", "cvodes", {"x": x, "p": w, "ode": xdot, "quad": quad}, 0.0, g.control_dt_s, o)
    res = Fi.map(nc, "thread", threads)(x0=Xn[:, :nc], p=W)  # independent intervals, in parallel
    rows = [ca.vec(ca.diag(ca.DM(1.0 / g.d)) @ (res["xf"] - Xn[:, 1:]))]
    return rows, [np.zeros(n * nc)], [np.zeros(n * nc)], ca.sum2(res["qf"]), {
        "ipopt.hessian_approximation": "limited-memory"}


def _nlp(model: Model, p, g: _Grid, tight: bool, s: dict):
    """(solver, lbg, ubg, number of slacks) of the time-schedule NLP in the transcription ``g.method``."""
    n, m, nc, n_nodes = g.n, g.m, g.nc, g.n_nodes
    Z = ca.MX.sym("Z", n, n_nodes)
    W = ca.MX.sym("W", m, nc)
    Xn = ca.repmat(ca.DM(g.xe), 1, n_nodes) + ca.diag(ca.DM(g.d)) @ Z
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.max_iter": s["max_iter"],
            "ipopt.tol": 1e-6, "ipopt.acceptable_tol": 1e-4, "ipopt.max_cpu_time": s["max_cpu_s"]}
    if g.method == "collocation":
        gs, lbg, ubg, ride, extra = _collocation(model, p, g, Xn, W, s["plate_band_factor"])
    else:
        gs, lbg, ubg, ride, extra = _shooting(model, p, g, Xn, W, tight, s["threads"])
    opts.update(extra)
    # collocation: the decay at one point per interval, the first Radau point; checked at the interval ends or at
    # every point instead, IPOPT stalled on the vehicle at 30 m/s (500 iterations, measured)
    decay_nodes = range(1, n_nodes, g.degree) if g.method == "collocation" else range(1, n_nodes)
    rows = _node_constraints(model, p, g.u_lo, Xn, Z, g.t_nodes, g.dx0, g.d, g.horizon_s, s["decay_fraction"],
                             decay_nodes, s["decay_norm"])
    elastic = s["decay_penalty"] > 0
    hard = [r for r in rows if not (elastic and r[0])]   # in their order (see _node_constraints)
    gn, lbn, ubn = ([r[k] for r in hard] for k in (1, 2, 3))
    gd, lbd, ubd = ([r[k] for r in rows if r[0]] for k in (1, 2, 3))
    obj = g.control_dt_s * ca.sum1(ca.sum2(W)) + s["ride_weight"] * ride
    if nc > 1 and s["switch_weight"] > 0:
        obj += s["switch_weight"] * g.control_dt_s * ca.sumsqr(W[:, 1:] - W[:, :-1])
    gd_all, lbd_all, ubd_all = ca.vertcat(*gd), np.concatenate(lbd), np.concatenate(ubd)
    S = ca.MX.sym("S", gd_all.numel() if elastic else 0)
    if elastic:
        # elastic decay bounds: lb - s <= g <= ub + s, s >= 0, at decay_penalty per unit of s (scaled state); the
        # bounds' multipliers are then at most decay_penalty, where several active bounds with dependent gradients
        # otherwise drive them (and IPOPT's regularisation) without limit
        gn = gn + [gd_all - S, gd_all + S]
        lbn = lbn + [np.full(S.numel(), -np.inf), lbd_all]
        ubn = ubn + [ubd_all, np.full(S.numel(), np.inf)]
        obj += s["decay_penalty"] * ca.sum1(S)
    nlp = {"x": ca.vertcat(ca.vec(Z), ca.vec(W), S), "f": obj, "g": ca.vertcat(*(gs + gn))}
    opts.update({f"ipopt.{k}": v for k, v in (s["ipopt_options"] or {}).items()})
    return ca.nlpsol("time_schedule", "ipopt", nlp, opts), lbg + lbn, ubg + ubn, S.numel()


def _initial_guess(model: Model, p, x0, g: _Grid, start: str, start_schedule, warm_law):
    """IPOPT's start: a simulated run and its stiffness shares (m x nc): under ``start_schedule``, under the
    switching law ``warm_law``, or with every k_px at the ``start`` share ("stiff" 1, "half" 0.5)."""
    m, nc, horizon_s, control_dt_s = g.m, g.nc, g.horizon_s, g.control_dt_s
    if start_schedule is not None:
        if start_schedule.k_px.shape != (nc, m):
            raise ValueError(f"start_schedule has {start_schedule.k_px.shape} controls, this problem {(nc, m)} "
                             f"(intervals x wheelsets); give one on the same {control_dt_s:g} s grid")
        guess = simulate(model, p, x0=x0, t_end=horizon_s, inputs=schedule_inputs(model, g.u_lo, start_schedule,
                                                                                  horizon_s),
                         dt_out=min(control_dt_s, 0.005), stop_on_derailment=False)
        return guess, np.clip((start_schedule.k_px.T - g.k_lo) / g.scale, 0, 1)
    if warm_law is not None:
        ctrl = controller(model, warm_law, g.u_lo)
        guess = simulate(model, p, x0=x0, t_end=horizon_s, control=ctrl, stop_on_derailment=False)
        per_out = int(round(control_dt_s / (guess.t[1] - guess.t[0])))
        w0 = np.clip((guess.u[:-1, g.idx] - g.k_lo) / g.scale, 0, 1)[: nc * per_out].reshape(nc, per_out, m)
        return guess, w0.mean(axis=1).T
    share = {"half": 0.5, "stiff": 1.0}[start]
    const = g.u_lo.copy()
    const[g.idx] += share * g.scale
    guess = simulate(model, p, x0=x0, t_end=horizon_s, inputs=const, dt_out=min(control_dt_s, 0.005),
                     stop_on_derailment=False)
    return guess, share * np.ones((m, nc))


def _solve(model: Model, p, x0, g: _Grid, z_start: np.ndarray, s: dict):
    """IPOPT from ``z_start`` (scaled nodes, then shares), the start state fixed; shooting retries once with 100x
    tighter integration where an evaluation failed.  (solution, stats, retried, number of slacks)."""
    n, m, nc, n_nodes = g.n, g.m, g.nc, g.n_nodes
    lbx = np.concatenate([np.full(n * n_nodes, -np.inf), np.zeros(m * nc)])
    ubx = np.concatenate([np.full(n * n_nodes, np.inf), np.ones(m * nc)])
    lbx[:n] = ubx[:n] = g.dx0 / g.d
    for tight in (False, True) if g.method == "shooting" else (False,):
        solver, lbg, ubg, n_s = _nlp(model, p, g, tight, s)
        zs = np.concatenate([z_start[: n * n_nodes + m * nc], np.zeros(n_s)])
        lbs, ubs = np.concatenate([lbx, np.zeros(n_s)]), np.concatenate([ubx, np.full(n_s, np.inf)])
        try:
            sol = solver(x0=zs, lbx=lbs, ubx=ubs, lbg=np.concatenate(lbg), ubg=np.concatenate(ubg))
            st = solver.stats()
            if interrupt_requested():  # IPOPT may turn Ctrl-C into a "user requested stop" status
                raise KeyboardInterrupt
        except RuntimeError as e:   # an evaluation error IPOPT could not recover from (also after the retry)
            reraise_interrupt(e)
            sol, st = {"x": zs, "f": np.nan}, {"return_status": f"Evaluation_Error: {str(e)[-200:]}"}
        if st.get("success") or not st.get("return_status", "").startswith(("Invalid_Number", "Evaluation_Error")):
            break
        z_start = np.array(sol["x"]).ravel()   # the iterate where the integration failed
    return sol, st, tight, n_s


def verified_time_schedule(model: Model, p: np.ndarray, u0: np.ndarray, x0: np.ndarray, k_lo: float = 2.85e5,
                           k_hi: float = 2.85e6, passes: int = 3, progress=None, **kw
                           ) -> tuple[TimeSchedule, list[dict]]:
    """``optimal_time_schedule`` (keywords ``kw``), then verified on the exact model: while its re-simulation
    misses the decay condition by more than VERIFY_RATIO (``decay_ratio``, against the fraction asked for), solve
    again from that answer with the optimiser's decay fraction divided by the miss, up to ``passes`` times.  The
    optimiser's smooth centre plate lets its motion decay where the exact one does not, above all late in the
    horizon where the amplitudes are small (the vehicle at 55 m/s: the smooth model's re-run meets the
    prediction, the exact model misses by 1.74x; three tighter passes, fractions 0.057, 0.033, 0.021, meet it
    with 4.78 instead of 4.11 wheelset-s, measured).  Returns the last schedule and one record per solve
    (decay fraction given to the optimiser, exact ratio, IPOPT status, iterations, wall time s).
    ``progress(record)`` after each solve."""
    fraction = kw.pop("decay_fraction", 0.1)
    norm = kw.get("decay_norm", "rms")
    horizon = kw.get("horizon_s", 2.0)
    asked, history, sched = fraction, [], None
    for k in range(passes + 1):
        sched = optimal_time_schedule(model, p, u0, x0, k_lo, k_hi, decay_fraction=fraction, **kw)
        run = compare_on_case(model, p, u0, x0, horizon, k_lo, k_hi, sched, decay_fraction=asked,
                              decay_norm=norm)[0]
        rec = {"decay_fraction": fraction, "exact_decay_ratio": run["decay_ratio"], "ipopt_status": sched.status,
               "iterations": sched.iterations, "wall_time_s": sched.wall_time_s}
        history.append(rec)
        if progress:
            progress(rec)
        if run["decay_ratio"] <= VERIFY_RATIO or k == passes or not sched.success:
            break
        fraction /= run["decay_ratio"]
        kw["start_schedule"] = sched
        kw.pop("warm_law", None)
    return sched, history


def schedule_inputs(model: Model, u0: np.ndarray, sched: TimeSchedule, t_end: float):
    """The schedule as a (t, U) time series for ``simulate`` (k_lo after the horizon)."""
    idx = model.input_indices("k_px")
    U = np.tile(np.asarray(u0, dtype=float), (len(sched.t_control_s) + 1, 1))
    U[:-1, idx] = sched.k_px
    U[-1, idx] = sched.k_px.min()
    t = np.append(sched.t_control_s, sched.t_control_s[-1] + (sched.t_control_s[1] - sched.t_control_s[0]))
    return t, U


def stiffness_use_s(model: Model, result, k_lo: float, k_hi: float) -> float:
    """int sum_i (k_px,i - k_lo)/(k_hi - k_lo) dt (s) of a simulation result (inputs held per interval)."""
    idx = model.input_indices("k_px")
    dt = np.diff(result.t)
    return float(((result.u[:-1, idx] - k_lo) / (k_hi - k_lo)).sum(axis=1) @ dt)


# ---------------------------------------------------------------------------------------------- speed schedule

def _sigma_and_grad(model: Model, p: np.ndarray, u0: np.ndarray, idx: list[int], k: float, speeds: np.ndarray):
    """Largest real eigenvalue part (1/s) at each speed and its exact derivative with respect to k (N/m)."""
    iv = model.speed_index
    sig, grad = [], []
    for V in speeds:
        q = p.copy()
        q[iv] = V
        u = np.asarray(u0, dtype=float).copy()
        u[idx] = k
        xe = equilibrium(model, q, u)
        A = model.jac_x(xe, u, q)
        du = u.copy()
        du[idx] = k + 1.0
        dA = model.jac_x(xe, du, q) - A        # exact: the Jacobian is affine in the stiffness inputs
        lam, vl, vr = sla.eig(A, left=True, right=True)
        j = int(np.argmax(lam.real))
        w, v = vl[:, j], vr[:, j]
        sig.append(lam[j].real)
        grad.append(float((np.conj(w) @ dA @ v / (np.conj(w) @ v)).real))
    return np.array(sig), np.array(grad)


def _stability_function(model: Model, p: np.ndarray, u0: np.ndarray, idx, speeds) -> NumpyFunction:
    """g(z) = sigma_max (1/s) at each speed, z = log10(k / 1 N/m); with its exact Jacobian."""

    def value(z):
        return _sigma_and_grad(model, p, u0, idx, 10.0 ** float(z[0]), speeds)[0]

    def jacobian(z):
        k = 10.0 ** float(z[0])
        return _sigma_and_grad(model, p, u0, idx, k, speeds)[1] * k * np.log(10.0)

    return NumpyFunction("stab", value, 1, len(speeds), jacobian=jacobian)


@dataclass
class SpeedSchedulePoint:
    operating_speed_mps: float
    k_px: float | None                # N/m
    status: str                       # IPOPT's return status, or "infeasible"
    linear_onset_mps: float | None    # verified by critical_speeds with this k_px
    required_mps: float


def speed_schedule(model: Model, p: np.ndarray, u0: np.ndarray, speeds_mps, margin: float = 1.2,
                   k_min: float = 2.85e4, k_max: float = 2.85e7, sigma_min: float = 1e-3,
                   n_check: int = 6) -> list[SpeedSchedulePoint]:
    """Smallest uniform k_px (N/m) keeping the linear onset >= margin x V_op for each V_op (m/s)."""

    idx = model.input_indices("k_px")
    out = []
    z0 = np.log10(k_min)
    for V in speeds_mps:
        req = margin * float(V)
        # hunting, once begun, persists above its onset, so checks from 0.75 req to req guard the onset; lower
        # speeds are left out on purpose: the soft vehicle's bounded low-speed interval (MODEL_NOTES.md; ~7 m/s
        # at k_px 2.85e5..6.5e5 N/m) is reported by critical_speeds but is not hunting and must not set k_px
        checks = np.linspace(0.75 * req, req, n_check)
        g = _stability_function(model, np.asarray(p, float), np.asarray(u0, float), idx, checks)
        z = ca.MX.sym("z")
        nlp = {"x": z, "f": z, "g": g(z)}
        solver = ca.nlpsol("speed_schedule", "ipopt", nlp,
                           {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                            "ipopt.hessian_approximation": "limited-memory", "ipopt.tol": 1e-8,
                            "ipopt.max_iter": 100})
        res = solver(x0=max(z0, np.log10(k_min)), lbx=np.log10(k_min), ubx=np.log10(k_max),
                     lbg=-np.inf, ubg=-sigma_min)
        st = solver.stats()
        status = st.get("return_status", "unknown")
        if not st.get("success", False):
            out.append(SpeedSchedulePoint(float(V), None, status, None, req))
            continue
        z0 = float(res["x"])
        k = 10.0 ** z0
        u = np.asarray(u0, float).copy()
        u[idx] = k
        lin = critical_speeds(model, p, u, v_max=max(150.0, 1.5 * req), n_grid=120)
        out.append(SpeedSchedulePoint(float(V), k, status, lin.critical_speed_mps, req))
    return out


def away_share(model: Model, result, k_lo: float) -> float:
    """Share of the stiffness use (k_px - k_lo) spent while each wheelset's yaw relative to its frame moves away
    from zero (s ds/dt > 0): 1 = stiffens only on the way out (the yaw-work law), 0.5 = phase-blind."""

    num = den = 0.0
    for w in model.structure.wheelsets:
        if "k_px" not in w.inputs:
            continue
        s, sd = relative_yaw(w, result.x)
        extra = result.u[:, w.inputs["k_px"]] - k_lo
        num += float((extra * (s * sd > 0)).sum())
        den += float(extra.sum())
    return num / den if den > 0 else float("nan")


def compare_on_case(model: Model, p: np.ndarray, u0: np.ndarray, x0: np.ndarray, t_end: float, k_lo: float,
                    k_hi: float, schedule: TimeSchedule | None = None, laws=(), decay_fraction: float = 0.1,
                    decay_norm: str = "rms") -> list[dict]:
    """Full-model runs of the schedule and of each law from ``x0`` over ``t_end`` s: stiffness use (s), peak
    carbody lateral acceleration (m/s^2), decay time (s), end amplitude (the largest |y - y*| of any wheelset over
    the last tenth, m), share stiff on the way out;
    "decayed": the end amplitude within ``decay_fraction`` of the initial one (5 % leeway); "decay_ratio": the
    time problem's own decay condition on every wheelset (``decay_ratio``, ``t_end`` the horizon; <= 1 meets it).

    With a schedule, the passive yardstick runs too: a constant k_px = k_lo + s (k_hi - k_lo) on every wheelset
    with the schedule's share s = use / (t_end n_wheelsets), the same stiffness use spent without switching."""

    u_lo = np.asarray(u0, dtype=float).copy()
    u_lo[model.input_indices("k_px")] = k_lo
    xe = equilibrium(model, p, u_lo)
    runs = []
    if schedule is not None:
        runs.append(("optimal schedule", None, simulate(model, p, x0=x0, t_end=t_end,
                                                        inputs=schedule_inputs(model, u_lo, schedule, t_end))))
        share = float(np.clip(stiffness_use_s(model, runs[0][2], k_lo, k_hi)
                              / (t_end * len(model.input_indices("k_px"))), 0.0, 1.0))
        passive = u_lo.copy()
        passive[model.input_indices("k_px")] = k_lo + share * (k_hi - k_lo)
        runs.append((f"passive, same share ({share:.2f})", None,
                     simulate(model, p, x0=x0, t_end=t_end, inputs=passive)))
    for law in laws:
        c = controller(model, law, u_lo)
        name = f"{law.kind} {law.label.split(' ', 1)[1]}"
        try:
            runs.append((name, c, simulate(model, p, x0=x0, t_end=t_end, control=c)))
        except IntegrationError as e:  # a law that lets the motion run wild is no yardstick; the schedule is
            warnings.warn(f"the run under {name} failed ({str(e).split(' at t = ')[0]}); it is left out of the "
                          f"comparison", stacklevel=2)
    out = []
    lat = [w.lateral for w in model.structure.wheelsets]
    y0 = float(np.abs(np.asarray(x0)[lat] - xe[lat]).max())
    for name, c, r in runs:
        mt = metrics(model, r, c, xe)
        # every wheelset: the largest |y - y*| of any of them over the last tenth of the run
        y = np.abs(r.x[:, lat] - xe[lat]).max(axis=1)
        end = float(y[-int(0.1 * len(y)) - 1:].max())
        out.append({"name": name, "stiffness_use_s": stiffness_use_s(model, r, k_lo, k_hi),
                    "peak_carbody_accel_mps2": mt.peak_carbody_accel_mps2, "decay_time_s": mt.decay_time_s,
                    "end_amplitude_m": end, "decayed": bool(end <= decay_fraction * y0 * 1.05), "status": r.status,
                    "away_share": away_share(model, r, k_lo), "max_excursion_m": mt.max_excursion_m,
                    "decay_ratio": decay_ratio(model, r.t, r.x, xe, np.asarray(x0, dtype=float) - xe, t_end,
                                               decay_fraction, decay_norm),
                    "_result": r})
    return out
