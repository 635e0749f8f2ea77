"""Optimal primary longitudinal stiffness for curving under a stability constraint ("how stiff, where").

For an operating speed V_op and a curve (radius R, cant), one k_px per wheelset (N/m, per spring): minimise the
steady-curving wear number sum_i (T gamma_L + T gamma_R) of all wheelsets on the curve at V_op (or the sum of
|Sigma Y|, the guiding forces), subject to the linear hunting onset on tangent track being at least
``margin`` x V_op: the largest real part of the eigenvalues at the centred equilibrium <= -sigma_min (1/s) at
speeds from 0.75 to 1 x margin x V_op (the speed schedule's constraint, ``solvers/control/schedule.py``), aggregated
smoothly (Kreisselmeier-Steinhauser).  Variables are
log10 k; IPOPT through CasADi's nlpsol, the objective and constraint as callbacks whose derivatives are central
finite differences (each point is an equilibrium solve or an eigenvalue problem; four variables).  The answer is
verified by the critical-speed calculator and by the steady-curving equilibrium itself.

The steady curve is constant curvature with constant cant along the whole vehicle (``steady_curve_inputs``):
curvature and cant at every body, heading x/R and lateral offset x^2/(2R) of the track at each body.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.stability import EquilibriumError, equilibrium
from railhunt.solvers.runtime.callback import NumpyFunction
from railhunt.solvers.runtime.model import Model
from railhunt.solvers.track.inputs import body_positions

OBJECTIVES = ("wear", "guiding_force")


def steady_curve_inputs(model: Model, p: np.ndarray, u: np.ndarray, radius_m: float, cant_rad: float) -> np.ndarray:
    """``u`` with the track inputs of a constant left-hand curve of ``radius_m`` (m) and cant angle (rad)."""
    out = np.asarray(u, dtype=float).copy()
    xb = body_positions(model, p)
    for t in model.structure.track:
        x = xb[t.body]
        out[t.input] = {"curvature": 1.0 / radius_m, "cant": cant_rad, "heading": x / radius_m,
                        "lateral": x ** 2 / (2 * radius_m)}.get(t.quantity, 0.0)
    return out


#: homotopy steps from tangent track to the curve (Newton from the previous step's equilibrium)
CURVE_STEPS = 8
#: largest plausible steady angle of attack (rad): beyond it Newton has found no curving equilibrium
MAX_ATTACK_RAD = 0.02


def curving_state(model: Model, p: np.ndarray, u: np.ndarray, radius_m: float, cant_rad: float) -> dict:
    """Steady curving: equilibrium, per-wheelset angle of attack (rad), Sigma Y (N) and wear number (N).

    The curve is approached from tangent track in ``CURVE_STEPS`` steps of curvature and cant, each Newton
    started from the last equilibrium; a result outside the model's contact range (a wheel beyond its
    derailment excursion, or an angle of attack above 20 mrad) raises EquilibriumError."""

    x = None
    for f in np.linspace(1.0 / CURVE_STEPS, 1.0, CURVE_STEPS):
        uc = steady_curve_inputs(model, p, u, radius_m / f, cant_rad * f)
        x = equilibrium(model, p, uc, x0=x)
    exc = float(np.max(model.rail_excursions(x, uc)))
    attack = max(abs(x[w.yaw]) for w in model.structure.wheelsets)
    if exc > model.derailment_excursion(p) or attack > MAX_ATTACK_RAD:
        raise EquilibriumError(f"no steady curving on R = {radius_m:g} m within the contact range (wheel excursion "
                               f"{1e3 * exc:.2f} mm, angle of attack {1e3 * attack:.1f} mrad)")
    y = model.outputs(x, uc, p)
    names = model.output_names
    rows = []
    for w in model.structure.wheelsets:
        o = {r: y[names[i]] for r, i in w.outputs.items()}
        rows.append({"wheelset": w.label, "angle_of_attack_rad": float(x[w.yaw]),
                     "sum_Y_N": float(o["Y_L"] - o["Y_R"]), "wear_number_N": float(o["TG_L"] + o["TG_R"])})
    return {"x": x, "wheelsets": rows}


def _objective(model, p, u0, idx, radius, cant, kind):
    def f(z):
        u = np.asarray(u0, dtype=float).copy()
        u[idx] = 10.0 ** np.asarray(z, dtype=float)
        try:
            rows = curving_state(model, p, u, radius, cant)["wheelsets"]
        except EquilibriumError:
            return float("nan")  # IPOPT cuts its step back from a point without a curving equilibrium
        if kind == "wear":
            return sum(r["wear_number_N"] for r in rows)
        return sum(abs(r["sum_Y_N"]) for r in rows)
    return f


#: sharpness (s) of the Kreisselmeier-Steinhauser aggregate of the eigenvalues' real parts
KS_RHO_S = 50.0


def _sigma(model, p, u0, idx, speeds):
    """The KS aggregate (1/rho) log sum exp(rho Re lambda) over every eigenvalue at every check speed: a smooth
    upper bound of the largest real part (by at most log(n)/rho), so that modes taking over from one another as
    k changes do not make the constraint kink (the plain maximum stalls IPOPT; measured)."""
    iv = model.speed_index

    def g(z):
        u = np.asarray(u0, dtype=float).copy()
        u[idx] = 10.0 ** np.asarray(z, dtype=float)
        re = []
        for V in speeds:
            q = p.copy()
            q[iv] = V
            xe = equilibrium(model, q, u)
            re.append(np.linalg.eigvals(model.jac_x(xe, u, q)).real)
        re = np.concatenate(re)
        top = re.max()
        return np.array([top + np.log(np.sum(np.exp(KS_RHO_S * (re - top)))) / KS_RHO_S])
    return g


@dataclass
class CurvingSchedule:
    status: str
    success: bool
    speed_mps: float
    radius_m: float
    cant_rad: float
    objective: str
    k_px: list[float]                   # N/m per wheelset, axle order
    objective_value: float              # N (sum of wear numbers or of |Sigma Y|)
    passive: dict                       # uniform k_px (N/m) -> objective value (N) and onset (m/s), for reference
    linear_onset_mps: float | None      # verified with the optimal k_px
    required_mps: float
    wheelsets: list[dict]
    wall_time_s: float


def curving_schedule(model: Model, p: np.ndarray, u0: np.ndarray, speed_mps: float, radius_m: float,
                     cant_rad: float, margin: float = 1.2, objective: str = "wear", k_min: float = 2.85e4,
                     k_max: float = 2.85e7, sigma_min: float = 1e-3, n_check: int = 4,
                     passive_k: tuple[float, ...] = (2.85e5, 2.85e6)) -> CurvingSchedule:
    """Per-wheelset k_px minimising the steady-curving ``objective`` with the linear onset >= margin x V_op."""


    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {', '.join(OBJECTIVES)}, got {objective!r}")
    t0 = time.perf_counter()
    idx = model.input_indices("k_px")
    q = model.with_speed(p, speed_mps)
    req = margin * speed_mps
    f = _objective(model, q, u0, idx, radius_m, cant_rad, objective)
    g = _sigma(model, p, u0, idx, np.linspace(0.75 * req, req, n_check))
    n = len(idx)
    z0 = np.full(n, np.log10(np.sqrt(k_min * k_max)))
    scale = max(abs(f(z0)), 1e-9)
    F = NumpyFunction("curving_f", lambda z: np.array([f(z) / scale]), n, 1)
    G = NumpyFunction("curving_g", g, n, 1)
    z = ca.MX.sym("z", n)
    solver = ca.nlpsol("curving_schedule", "ipopt", {"x": z, "f": F(z), "g": G(z)},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                        "ipopt.hessian_approximation": "limited-memory", "ipopt.tol": 1e-6,
                        "ipopt.acceptable_tol": 1e-2, "ipopt.acceptable_iter": 5,
                        "ipopt.acceptable_obj_change_tol": 1e-5, "ipopt.max_iter": 100})
    res = solver(x0=z0, lbx=np.log10(k_min), ubx=np.log10(k_max), lbg=-np.inf, ubg=-sigma_min)
    st = solver.stats()
    zk = np.asarray(res["x"]).ravel()
    k = [float(10.0 ** v) for v in zk]
    u = np.asarray(u0, dtype=float).copy()
    u[idx] = k
    lin = critical_speeds(model, p, u, v_max=max(150.0, 1.5 * req), n_grid=120)
    passive = {}
    for kp in passive_k:
        up = np.asarray(u0, dtype=float).copy()
        up[idx] = kp
        passive[f"{kp:g}"] = {"objective_N": f(np.full(n, np.log10(kp))),
                              "linear_onset_mps": critical_speeds(model, p, up, v_max=max(150.0, 1.5 * req),
                                                                  n_grid=120).critical_speed_mps}
    return CurvingSchedule(st.get("return_status", "unknown"), bool(st.get("success", False)), speed_mps, radius_m,
                           cant_rad, objective, k, float(f(zk)), passive, lin.critical_speed_mps, req,
                           curving_state(model, q, u, radius_m, cant_rad)["wheelsets"], time.perf_counter() - t0)
