"""Linear critical speed: every speed interval where the centred equilibrium is unstable.

Each stability change is bracketed on a speed grid, narrowed by Brent's method on the largest real part,
then polished by solving the augmented Hopf system with Newton (CasADi rootfinder on the serialized,
differentiable functions):

    f(x, V) = 0,  J(x, V) v_r = -omega v_i,  J(x, V) v_i = omega v_r,  c.v_r = 1,  c.v_i = 0.

The hunting critical speed is the onset of the instability that persists to the top of the range.
"Stable up to V_max" and "unstable at V_min" are explicit results.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
from scipy.optimize import brentq

from railhunt.solvers.dynamics.stability import EquilibriumError, Mode, equilibrium, modes
from railhunt.solvers.runtime.interrupt import reraise_interrupt
from railhunt.solvers.runtime.model import Model


@dataclass
class Crossing:
    speed_mps: float
    frequency_hz: float
    direction: str  # "destabilising" or "stabilising"
    mode: str
    bracket_mps: tuple[float, float]
    real_part_at_speed: float
    shape: dict = field(default_factory=dict)


@dataclass
class CriticalSpeedResult:
    model: str
    speeds: np.ndarray
    max_real: np.ndarray
    crossings: list[Crossing]
    intervals: list[list[float | None]]
    critical_speed_mps: float | None
    frequency_hz: float | None
    hunting_mode: str | None
    status: str
    parameters: dict
    inputs: dict
    grid_modes: list[Mode] = field(default_factory=list, repr=False)
    #: the least-damped oscillatory mode at every grid speed (None where none is), with ``keep_modes``
    grid_oscillatory: list[Mode | None] = field(default_factory=list, repr=False)

    def to_json(self) -> dict:
        return {
            "model": self.model,
            "critical_speed_mps": self.critical_speed_mps,
            "critical_speed_kmh": None if self.critical_speed_mps is None else self.critical_speed_mps * 3.6,
            "frequency_hz": self.frequency_hz,
            "hunting_mode": self.hunting_mode,
            "status": self.status,
            "instability_intervals_mps": self.intervals,
            "speed_range_mps": [float(self.speeds[0]), float(self.speeds[-1])],
            "grid_points": int(len(self.speeds)),
            "crossings": [{"speed_mps": c.speed_mps, "frequency_hz": c.frequency_hz, "direction": c.direction,
                           "mode": c.mode, "bracket_mps": list(c.bracket_mps),
                           "real_part_at_speed": c.real_part_at_speed} for c in self.crossings],
            "parameters": self.parameters,
            "inputs": self.inputs,
        }


def growth_rate(model: Model, p, u, V, x_guess=None):
    """(largest real part of the eigenvalues (1/s), equilibrium) at speed V (m/s): the cheap scan quantity."""
    q = model.with_speed(p, V)
    x = equilibrium(model, q, u, x_guess)
    return float(np.max(np.linalg.eigvals(model.jac_x(x, u, q)).real)), x


def least_damped(model: Model, p, u, V, x_guess=None):
    """(max real part, mode, equilibrium) at speed V."""
    q = model.with_speed(p, V)
    x = equilibrium(model, q, u, x_guess)
    md = modes(model, model.jac_x(x, u, q))
    top = md[0]
    return top.eigenvalue.real, top, x


def _refuse_free_motion(model: Model, p, u, V: float, x: np.ndarray) -> None:
    """EquilibriumError naming a coordinate nothing restores: a body coordinate (one with a rate) on which no
    right-hand side depends (its Jacobian column is zero).  Its eigenvalue is then zero and its real part
    round-off, whose sign flips at random along the scan: it was once reported as "hunting" at 0 Hz.  (An
    eigenvalue test cannot tell it from a slow, stiffly damped mode: at 1 m/s the thesis vehicle has one of 4e-5
    1/s beside 3e8.)"""
    J = model.jac_x(x, u, model.with_speed(p, V))
    scale = np.abs(J).max()
    free = [model.state_names[k] for b in model.structure.bodies for c, k in b.coordinates.items()
            if c in b.rates and not np.abs(J[:, k]).max() > 1e-14 * scale]
    if free:
        raise EquilibriumError(f"{model.name}: nothing restores {', '.join(free)} (no force or moment depends on "
                               f"it: a free motion with a zero eigenvalue at every speed); give it a stiffness")


_HOPF: dict = {}


def _hopf_system(model: Model, tol: float):
    """Augmented Hopf residual G(z; u, p, c) and its Newton rootfinder, built once per model.

    z = (x, v_r, v_i, omega, V); c = (c_r, c_i) normalises the complex eigenvector: c.(v_r + i v_i) = 1.
    """
    key = (model.name, model.backend, tol)
    if key not in _HOPF:
        vm = model._vm_functions()
        n = model.nx
        iv = model.speed_index
        z = ca.MX.sym("z", 3 * n + 2)
        par = ca.MX.sym("par", model.nu + model.np + 2 * n)
        u, p0 = par[: model.nu], par[model.nu: model.nu + model.np]
        cr, ci = par[model.nu + model.np: model.nu + model.np + n], par[model.nu + model.np + n:]
        x, vr, vi, w, V = z[:n], z[n:2 * n], z[2 * n:3 * n], z[3 * n], z[3 * n + 1]
        e = np.zeros(model.np)
        e[iv] = 1.0
        pm = p0 + ca.DM(e) * (V - p0[iv])
        J = vm["jac_x"](x, u, pm)
        f = vm["rhs"](x, u, pm)
        g = ca.vertcat(f, J @ vr + w * vi, J @ vi - w * vr, ca.dot(cr, vr) - ca.dot(ci, vi) - 1,
                       ca.dot(cr, vi) + ca.dot(ci, vr))
        G = ca.Function("hopf", [z, par], [g])
        rf = ca.rootfinder("hopf_newton", "newton", G, {"abstol": tol, "max_iter": 30, "error_on_fail": False})
        _HOPF[key] = (G, rf)
    return _HOPF[key]


def _hopf_polish(model: Model, p, u, V0, x0, mode: Mode, tol=1e-12):
    """Newton on the augmented Hopf system from (V0, x0, mode); returns (V, omega) or None."""
    lam = mode.eigenvalue
    if abs(lam.imag) < 1e-9:
        return None
    G, rf = _hopf_system(model, tol)
    v = np.array([mode.shape[s] for s in model.state_names])
    c = np.conj(v) / np.vdot(v, v)  # normalisation c . v = 1 with the guess
    par = np.concatenate([u, p, np.real(c), np.imag(c)])
    z0 = np.concatenate([x0, v.real, v.imag, [abs(lam.imag), V0]])
    try:
        sol = np.array(rf(z0, par)).ravel()
    except RuntimeError as e:
        reraise_interrupt(e)
        return None
    if not np.all(np.isfinite(sol)) or np.max(np.abs(np.array(G(sol, par)).ravel())) > 1e-6:
        return None
    return float(sol[-1]), abs(float(sol[-2]))


#: Widest speed step (m/s) of the bracketing grid: an instability interval narrower than this could hide between
#: two grid points; the scan also refines itself where the growth rate peaks just below zero.
MAX_GRID_STEP_MPS = 1.0


def _scan(model: Model, p, u, speeds: np.ndarray, max_refinements: int = 6, progress=None):
    """Growth rate and equilibrium on a speed grid, refined around near-misses.

    A local maximum of the largest real part that stays below zero on the grid but whose parabola through the
    three points peaks above zero may hide a pair of crossings: the cell is refined (10 more points) until the
    maximum is resolved or the refinement limit is reached."""
    pts: list[tuple[float, float, np.ndarray]] = []
    xg = None
    for k, V in enumerate(speeds):
        g, xg = growth_rate(model, p, u, V, xg)
        pts.append((float(V), g, xg))
        if progress is not None and (k % 50 == 0 or k == len(speeds) - 1):
            progress(k + 1, len(speeds))
    for _ in range(max_refinements):
        new = []
        for k in range(1, len(pts) - 1):
            (va, ga, _), (vb, gb, xb), (vc, gc, _) = pts[k - 1], pts[k], pts[k + 1]
            if not (gb < 0 and gb >= ga and gb >= gc):
                continue
            # vertex of the parabola through the three points
            den = (va - vb) * (va - vc) * (vb - vc)
            a = (vc * (gb - ga) + vb * (ga - gc) + va * (gc - gb)) / den
            if a >= 0:
                continue
            b = (vc**2 * (ga - gb) + vb**2 * (gc - ga) + va**2 * (gb - gc)) / den
            c = gb - a * vb**2 - b * vb
            vertex = c - b * b / (4 * a)
            if vertex > 0 and (vc - va) > 1e-4:
                new += [(float(V), xb) for V in np.linspace(va, vc, 12)[1:-1]]
        if not new:
            break
        for V, xguess in new:
            g, x = growth_rate(model, p, u, V, xguess)
            pts.append((V, g, x))
        pts.sort(key=lambda t: t[0])
    return (np.array([t[0] for t in pts]), np.array([t[1] for t in pts]), [t[2] for t in pts])


def critical_speeds(model: Model, p: np.ndarray | None = None, u: np.ndarray | None = None,
                    v_min: float = 1.0, v_max: float = 150.0, n_grid: int = 150, xtol: float = 1e-3,
                    polish: bool = True, keep_modes: bool = False,
                    max_step_mps: float = MAX_GRID_STEP_MPS,
                    progress: Callable[[int, int], None] | None = None) -> CriticalSpeedResult:
    """Every instability interval of the centred equilibrium in [v_min, v_max] (m/s), crossings to ``xtol`` m/s.

    The grid has at least ``n_grid`` speeds and no step wider than ``max_step_mps`` (m/s), and is refined where
    the growth rate nearly touches zero; ``v_min``/``v_max`` must lie in the model's valid range of V.
    ``keep_modes`` stores the least-damped mode at every grid speed (for root-locus plots); ``progress(done,
    total)`` is called along the grid.
    """
    if not (0 < v_min < v_max):
        raise ValueError(f"speed range must satisfy 0 < v_min < v_max (m/s), got [{v_min}, {v_max}]")
    info = model.params["V"]
    if v_max > info.upper:
        raise ValueError(f"v_max = {v_max:g} m/s is above the valid speed range of {model.name} "
                         f"(V <= {info.upper:g} m/s)")
    if n_grid < 2:
        raise ValueError(f"n_grid (speeds in the bracketing grid) must be at least 2, got {n_grid}")
    p = model.p_default if p is None else np.asarray(p, dtype=float)
    u = model.u_default if u is None else np.asarray(u, dtype=float)
    n_grid = max(int(n_grid), int(np.ceil((v_max - v_min) / max_step_mps)) + 1)
    speeds, g, xs = _scan(model, p, u, np.linspace(v_min, v_max, n_grid), progress=progress)
    _refuse_free_motion(model, p, u, speeds[0], xs[0])
    n_grid = len(speeds)
    grid_modes = []
    crossings = []
    for k in range(n_grid - 1):
        if (g[k] > 0) == (g[k + 1] > 0):
            continue
        a, b = speeds[k], speeds[k + 1]
        x_k = xs[k]
        Vc = brentq(lambda V, xk=x_k: growth_rate(model, p, u, V, xk)[0], a, b, xtol=xtol * 1e-3, rtol=1e-12)
        re, top, xc = least_damped(model, p, u, Vc, xs[k])
        freq = top.frequency_hz
        if polish:
            res = _hopf_polish(model, p, u, Vc, xc, top)
            if res is not None and a <= res[0] <= b:
                Vc, w = res
                re, top, xc = least_damped(model, p, u, Vc, xc)
                freq = w / (2 * np.pi)
        crossings.append(Crossing(float(Vc), float(freq), "destabilising" if g[k] <= 0 else "stabilising",
                                  top.dominant, (float(a), float(b)), float(re), top.shape))
    grid_osc = []
    if keep_modes:
        for k, V in enumerate(speeds):
            md = modes(model, model.jac_x(xs[k], u, model.with_speed(p, V)))
            grid_modes.append(md[0])
            grid_osc.append(next((q for q in md if abs(q.eigenvalue.imag) > 1e-9), None))
    # instability intervals: [onset, end], None for an open end of the speed range
    intervals: list[list[float | None]] = []
    lo: float | None = None
    for c in crossings:
        if c.direction == "destabilising":
            lo = c.speed_mps
        else:
            intervals.append([lo, c.speed_mps])
            lo = None
    if g[-1] > 0:
        intervals.append([lo, None])
    if g[-1] > 0:
        last = [c for c in crossings if c.direction == "destabilising"]
        if last:
            hunt = last[-1]
            status = "hunting onset found"
            Vc, f, modename = hunt.speed_mps, hunt.frequency_hz, hunt.mode
        else:
            status = f"unstable at V_min = {v_min:g} m/s"
            top0 = least_damped(model, p, u, speeds[0], xs[0])[1]
            Vc, f, modename = None, top0.frequency_hz, top0.dominant
    elif intervals:
        spans = ", ".join(f"{'V_min' if a is None else f'{a:.3f}'}-{b:.3f}" for a, b in intervals)
        status = (f"no instability persists to V_max = {v_max:g} m/s (stable there); unstable only in the bounded "
                  f"interval(s) {spans} m/s")
        Vc, f, modename = None, None, None
    else:
        status = f"stable up to V_max = {v_max:g} m/s"
        Vc, f, modename = None, None, None
    return CriticalSpeedResult(model.name, speeds, g, crossings, intervals, Vc, f, modename, status,
                               model.parameter_dict(p), dict(zip(model.input_names, u.tolist(), strict=True)),
                               grid_modes, grid_osc)
