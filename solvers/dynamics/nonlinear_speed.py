"""The nonlinear critical speed by a chosen method: the thesis method, the ramp, or continuation (with its
checks: a run below a fold, the ramp where the branch gives no answer, contradictions between the methods)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from railhunt.solvers.dynamics import nonlinear
from railhunt.solvers.dynamics.continuation import Branch, continue_orbits
from railhunt.solvers.runtime.choices import one_of
from railhunt.solvers.runtime.model import Model

#: ``nonlinear_critical_speed``'s methods
NONLINEAR_METHODS = ("thesis", "ramp", "continuation")


#: ``critical-speed --method``: the linear onset alone, or with one of the nonlinear methods
CRITICAL_METHODS = ("linear", *NONLINEAR_METHODS)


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
    if branch.origin == "run" and branch.folds_mps:
        # the run's branch turned back at its fold: its lowest stable cycle is the speed down to which that hunting
        # lasts (whatever the Hopf branch does, which this branch was not followed from), unless a run from it
        # just below the fold settles onto another cycle
        return _below_fold(model, p, u, branch, v_linear, rate_mps2, dwell_s, progress, skip_ramp)
    if branch.origin == "run" and branch.ends_at_grazing:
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
