"""Nonlinear critical speed by time simulation: the thesis method (bisection on decaying vs sustained).

Classification rule (stated, and tested on clear cases).  After the thesis's initial disturbance (sections
2.3.2.1, 3.3.1, 4.3.1) the model runs for the thesis's run length (``THESIS_RUN_S``: 50 s for the wheelset as in
its main file, 10 s for the vehicle as in its main file, 10 s for the truck, whose main file's 1.5 s is too short
to judge a 1 Hz motion).  Let B1 and B2 be the largest |y_w - y_w*| (y_w* the centred equilibrium) in the third
and the fourth quarter of the run, for every wheelset w (the thesis watched the leading one; on its
vehicles every wheelset moves at least 90 % as much, but on a vehicle whose rear bogie hunts the leading wheelset
may decay slowly while the rear one is in flange contact).  The motion is

* "decaying" when the wheelset that moves most in the last quarter (largest B2) has B2 < ``decay_ratio`` * B1
  (still shrinking over the second half; 0.995 by default) or B2 < ``floor_m`` (settled at the centre), and no
  wheel is off its tread in the last quarter;
* "sustained" otherwise: growing, settled on a limit cycle of any amplitude, or flange hunting (any wheel in
  two-point or flange contact, by its contact regime, in the last quarter, including a wheel that slides along
  the two-point boundary: the peaks of flange impacts are irregular, so reaching the flange is hunting outright);
* "derailed" when a wheel climbs beyond the flange region (counts as not decaying).

The classification names the wheelset that decides it (``Classification.wheelset``): the one in flange contact
with the largest B2, else the one with the largest B2.  Judging the largest rather than each wheelset keeps a
slowly decaying small motion elsewhere (a carbody mode at low speed, 0.1 % per second: B2/B1 above 0.995) from
calling a decaying hunting motion sustained.

Comparing quarter-run maxima rather than single peaks makes the rule insensitive to the irregular peaks of
flange hunting, and comparing the end with the middle of the run (not with the disturbance) lets a stable
small-amplitude limit cycle count as hunting while a slow decay (a few 0.1 % per second) does not.  This is what
reading the thesis's time histories by eye does; it reproduces the sharp transitions seen in its tables.

The critical speed is bisected between a decaying and a sustained speed to ``tol_rel`` of the speed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.dynamics.stability import equilibrium, start_state
from railhunt.solvers.runtime.model import Model


def run_length_s(model: Model) -> float:
    """The run length (s) of the thesis method for ``model``, from its manifest (sections 2.3.2.1, 3.3.1, 4.3.1:
    50 s for the single wheelset, 10 s for the truck and the vehicle)."""
    return model.structure.run_length_s


def quarter_peaks(y: np.ndarray) -> tuple[float, float]:
    """B1, B2: the largest |y - y*| in the third and in the fourth quarter of a run (the module's rule); for a
    2-D ``y`` (samples x wheelsets), one pair of arrays, a value per column."""
    q = len(y) // 4
    return y[2 * q:3 * q].max(axis=0), y[3 * q:].max(axis=0)


def lateral_motion(model: Model, x: np.ndarray, xe: np.ndarray) -> np.ndarray:
    """|y_w - y_w*| (m) of every wheelset (columns, in axle order) over the samples of ``x``."""
    idx = [w.lateral for w in model.structure.wheelsets]
    return np.abs(x[:, idx] - xe[idx])


def off_tread(model: Model, r, start: int = 0) -> np.ndarray:
    """Per wheelset (axle order): was either wheel in two-point or flange contact from sample ``start`` of the
    simulation ``r`` on?  Judged by the contact regime output (eq 2.44; with the sliding-mode rule a wheel that
    slides along the two-point boundary is in the two-point regime, although its excursion hovers at y_FC);
    models without regime outputs by the excursion reaching the wheelset's flange clearance."""
    ws = model.structure.wheelsets
    rows = [w.regime_output for w in ws]
    if rows and all(k is not None for k in rows):
        return np.any(np.rint(r.y[start:, rows]) != 0, axis=0)
    p = np.array([r.parameters[n] for n in model.param_names])
    exc = model.rail_excursions(r.x[start:], r.u[start:] if r.u.size else None)
    if not exc.size:
        return np.zeros(len(ws), bool)
    return exc.max(axis=0).reshape(len(ws), 2).max(axis=1) >= model.flange_clearances(p)


@dataclass(frozen=True)
class Judgement:
    """The module's rule applied to every wheelset of a run."""

    decaying: bool
    deciding: int                     # index (axle order) of the wheelset that decides the verdict
    b1_m: np.ndarray                  # per wheelset, m
    b2_m: np.ndarray
    off_tread: np.ndarray             # per wheelset, bool: two-point or flange contact in the last quarter


def judge(model: Model, r, xe: np.ndarray, floor_m: float, decay_ratio: float = 0.995) -> Judgement:
    """The module's rule on every wheelset of the simulation ``r`` about the equilibrium ``xe``."""
    y = lateral_motion(model, r.x, xe)
    b1, b2 = quarter_peaks(y)
    flange = off_tread(model, r, start=3 * (len(y) // 4))
    pool = np.flatnonzero(flange) if flange.any() else np.arange(len(b2))
    k = int(pool[np.argmax(b2[pool])])
    decaying = not flange.any() and shrinking(float(b1[k]), float(b2[k]), floor_m, decay_ratio)
    return Judgement(decaying, k, b1, b2, flange)


def shrinking(b1: float, b2: float, floor_m: float, decay_ratio: float = 0.995) -> bool:
    """The module's decay test on the quarter peaks: still shrinking (B2 < ratio x B1) or already negligible."""
    return b2 < decay_ratio * b1 or b2 < floor_m


@dataclass
class Classification:
    speed_mps: float
    verdict: str           # "decaying" | "sustained" | "derailed"
    amplitudes_m: list[float]   # largest |y - y*| per window (m)
    final_amplitude_m: float    # largest |y - y*| in the last quarter of the run (m)
    end_state: np.ndarray | None = None  # state at the end of the run (to continue from it)
    wheelset: str = ""          # label of the wheelset that decides the verdict
    wheelset_amplitudes_m: dict[str, float] = field(default_factory=dict)  # B2 of every wheelset (m)
    flange_contact: bool = False  # a wheel in two-point or flange contact in the last quarter


@dataclass
class NonlinearResult:
    model: str
    method: str
    critical_speed_mps: float | None
    status: str
    bracket_mps: tuple[float | None, float | None]
    runs: list[Classification] = field(default_factory=list)
    #: label of the wheelset that decided the lowest sustained run (the one that hunts there)
    wheelset: str = ""


def classify(model: Model, p: np.ndarray, u: np.ndarray | None = None, t_end: float | None = None,
             window_s: float = 0.5, decay_ratio: float = 0.995, floor_m: float = 1e-5,
             state: int | None = None, x0=None) -> Classification:
    """Simulate from the thesis's initial disturbance (or ``x0``) for ``t_end`` s (default ``run_length_s``) and
    classify the motion of every wheelset by the module's rule (``judge``); with ``state`` (a state index) that
    one state's |x - x*| alone, with the flange judged on every wheelset all the same."""
    t_end = run_length_s(model) if t_end is None else float(t_end)
    r = simulate(model, p, x0=x0, t_end=t_end, inputs=u)
    V = model.speed_of(p)
    if r.status == "derailed":
        return Classification(V, "derailed", [], float("nan"), None)
    xe = equilibrium(model, p, u)
    n_w = max(1, int(round(window_s / (r.t[1] - r.t[0]))))
    if len(r.t) // 4 < 2 * n_w:
        raise ValueError(f"t_end = {t_end} s is too short: a quarter of the run must hold two {window_s} s windows")
    ws = model.structure.wheelsets
    if state is None:
        j = judge(model, r, xe, floor_m, decay_ratio)
        env = lateral_motion(model, r.x, xe).max(axis=1)
        decaying, label = j.decaying, ws[j.deciding].label
        final, per = float(j.b2_m.max()), {w.label: float(b) for w, b in zip(ws, j.b2_m, strict=True)}
        flange = bool(j.off_tread.any())
    else:
        env = np.abs(r.x[:, int(state)] - xe[int(state)])
        b1, b2 = quarter_peaks(env)
        flange = bool(off_tread(model, r, start=3 * (len(env) // 4)).any())
        decaying = not flange and shrinking(float(b1), float(b2), floor_m, decay_ratio)
        body = model.structure.body_of_state(int(state))
        label, final, per = (body.label if body else model.state_names[int(state)]), float(b2), {}
    amps = [float(env[k:k + n_w].max()) for k in range(0, len(env) - n_w + 1, n_w)]
    return Classification(V, "decaying" if decaying else "sustained", amps, final, r.x[-1].copy(), label, per,
                          flange)


def thesis_method(model: Model, p: np.ndarray | None = None, u: np.ndarray | None = None,
                  v_lo: float = 5.0, v_hi: float = 150.0, tol_rel: float = 0.01, guess: float | None = None,
                  tol_mps: float | None = None, **classify_kw) -> NonlinearResult:
    """Bisect the speed (m/s) at which the response to the thesis disturbance stops decaying, to ``tol_rel`` of
    the speed (or ``tol_mps`` m/s).  ``guess`` (m/s, e.g. the linear hunting onset) brackets the search from
    there, so that a separate low-speed instability interval is not mistaken for the hunting onset."""
    p = model.p_default if p is None else np.asarray(p, dtype=float)
    iv = model.speed_index
    runs: list[Classification] = []

    def at(V):
        q = p.copy()
        q[iv] = V
        c = classify(model, q, u, **classify_kw)
        runs.append(c)
        return c.verdict != "decaying"

    lo, hi = v_lo, v_hi
    if guess is not None and v_lo < guess < v_hi:
        hi = min(v_hi, 1.05 * guess)
        for _ in range(12):
            if at(hi) or hi >= v_hi:
                break
            hi = min(v_hi, 1.1 * hi)
        lo = max(v_lo, 0.95 * guess)
        for _ in range(12):
            if not at(lo) or lo <= v_lo:
                break
            hi, lo = lo, max(v_lo, lo / 1.1)
    if at(lo):
        return NonlinearResult(model.name, "thesis", None, f"sustained already at {lo:g} m/s", (None, lo), runs)
    if not at(hi):
        return NonlinearResult(model.name, "thesis", None, f"decaying up to {hi:g} m/s", (hi, None), runs)
    while hi - lo > (tol_mps if tol_mps is not None else tol_rel * hi):
        mid = 0.5 * (lo + hi)
        if at(mid):
            hi = mid
        else:
            lo = mid
    deciding = next((c.wheelset for c in reversed(runs) if c.speed_mps == hi), "")
    return NonlinearResult(model.name, "thesis", 0.5 * (lo + hi), "bracketed", (lo, hi),
                           runs, deciding)


@dataclass
class RampResult:
    model: str
    critical_speed_mps: float | None
    status: str
    speeds_mps: np.ndarray      # speed of each dwell (m/s), in the order run
    amplitudes_m: np.ndarray    # largest |y - y*| in the last quarter of each dwell (m)
    rate_mps2: float
    #: label of the wheelset that decided the lowest sustained dwell (the one that hunts there)
    wheelset: str = ""


def ramp_method(model: Model, p: np.ndarray | None = None, u: np.ndarray | None = None, v_start: float = 80.0,
                v_stop: float = 5.0, rate_mps2: float = 0.25, dwell_s: float | None = None, tol_rel: float = 0.01,
                state: int | None = None, progress: Callable[[str], None] | None = None,
                x_start: np.ndarray | None = None, **classify_kw) -> RampResult:
    """Deceleration method: settle on the hunting motion at ``v_start`` (m/s), then lower the speed in steps
    of ``rate_mps2 * dwell_s`` (m/s), each held for ``dwell_s`` s (default the thesis run length) and started
    from the end state of the previous one, so the speed is a slowly decreasing staircase input with mean
    deceleration ``rate_mps2`` (m/s^2).  Each dwell is classified by the module's rule; the oscillation has
    died at the first decaying dwell.  The last step is then bisected (every trial starting from the state on
    the limit cycle at the last sustained speed) to ``tol_rel``, so the answer is the lowest speed with a
    stable limit cycle reached from the hunting branch, to within the tolerance and independent of the rate.

    Just below a fold the motion decays slowly (it passes the fold's ghost), and a dwell too short to see it
    calls it sustained: the answer is then low by an amount that shrinks with a longer ``dwell_s``.  On Table
    4-3's (9.12e5, *) vehicle cells (``benchmarks/RESULTS.md``) the thesis's 10 s dwell left the ramp 4.1-4.8 %
    below the continuation's fold on three of the four (0.5 % above on the fourth), a 60 s dwell (longer than the
    wheelset's 50 s) 0.6-1.1 % below on all four.
    """
    p = model.p_default if p is None else np.asarray(p, dtype=float)
    iv = model.speed_index
    dwell = run_length_s(model) if dwell_s is None else float(dwell_s)
    dv = rate_mps2 * dwell
    if not dv > 0:
        raise ValueError(f"rate_mps2 and dwell_s must be positive (m/s^2, s), got {rate_mps2}, {dwell}")
    q = p.copy()
    deciding: list[str] = []

    def dwell_at(V, x0):
        q[iv] = V
        c = classify(model, q, u, t_end=dwell, x0=x0, state=state, **classify_kw)
        if c.verdict == "derailed":
            raise _Derailed(V)
        if c.verdict == "sustained":
            deciding.append(c.wheelset)
        # died = still shrinking at the end and lost more than half of the amplitude it entered with; settling
        # from a larger onto a smaller stable cycle (slow near a supercritical Hopf) is not dying
        if c.verdict == "decaying" and x0 is not None and c.final_amplitude_m > 0.5 * c.amplitudes_m[0]:
            c.verdict = "settling"
        if progress is not None:
            progress(f"ramp: {V:.3f} m/s {c.verdict}, {1e3 * c.final_amplitude_m:.3f} mm on {c.wheelset}")
        return c, c.end_state

    speeds, amps = [], []
    derailed_at = []
    for _ in range(START_RETREATS + 1):
        try:
            res = _ramp(model, dwell_at, v_start, v_stop, dv, tol_rel, rate_mps2, speeds, amps, x_start)
            res.wheelset = deciding[-1] if deciding else ""
            if derailed_at:
                res.status += f" (started at {v_start:.4g} m/s: derailed at {', '.join(derailed_at)} m/s)"
            return res
        except _Derailed as e:
            v_derailed = e.args[0]
            if x_start is not None:  # a ramp from a given state: its derailment is the answer
                break
            # the hunting climbs off the rails (beyond a contact table's end, the Cooperrider car above 1.15 V_c):
            # start again below the speed where it did
            derailed_at.append(f"{v_derailed:.4g}")
            v_start = min(v_start, v_derailed) * START_RETREAT
            speeds.clear()
            amps.clear()
            deciding.clear()
    return RampResult(model.name, None, f"derailed at {v_derailed:g} m/s", np.array(speeds), np.array(amps),
                      rate_mps2)


#: where the hunting derails the vehicle on the ramp (the Cooperrider car at 1.3 V_c climbs its flange beyond the
#: contact table), the ramp starts again this much below the speed where it did, up to START_RETREATS times
START_RETREAT = 0.9
START_RETREATS = 4


#: consecutive "settling" dwells after which the ramp takes the motion for a slow decay (``_slow_decay``):
#: settling onto a smaller cycle takes a dwell or two, a decay goes on
SLOW_DECAY_DWELLS = 4


class _Derailed(Exception):
    pass


def _ramp(model, dwell_at, v_start, v_stop, dv, tol_rel, rate_mps2, speeds, amps, x_start=None) -> RampResult:
    c, x = dwell_at(v_start, x_start)
    if c.verdict == "decaying":
        return RampResult(model.name, None, f"no hunting at {v_start:g} m/s", np.array([v_start]),
                          np.array([c.final_amplitude_m]), rate_mps2)
    V = v_start
    settling_from, n_settling = None, 0    # the run of dwells, each shrinking, since the last sustained one
    while V - dv >= v_stop:
        c_new, x_new = dwell_at(V - dv, x)
        speeds.append(V - dv)
        amps.append(c_new.final_amplitude_m)
        if c_new.verdict == "settling":
            settling_from, n_settling = settling_from or V - dv, n_settling + 1
        elif c_new.verdict != "decaying":
            settling_from, n_settling = None, 0
        if c_new.verdict == "decaying" and n_settling >= SLOW_DECAY_DWELLS:
            return _slow_decay(model, settling_from, n_settling, dv, speeds, amps, rate_mps2, "died")
        if c_new.verdict == "decaying":
            lo, hi, x_hi = V - dv, V, x
            while hi - lo > tol_rel * hi:
                mid = 0.5 * (lo + hi)
                cm, xm = dwell_at(mid, x_hi)
                speeds.append(mid)
                amps.append(cm.final_amplitude_m)
                if cm.verdict == "decaying":
                    lo = mid
                else:
                    hi, x_hi = mid, xm
            return RampResult(model.name, 0.5 * (lo + hi), "oscillation died", np.array(speeds), np.array(amps),
                              rate_mps2)
        V, x = V - dv, x_new
    if n_settling >= SLOW_DECAY_DWELLS:
        return _slow_decay(model, settling_from, n_settling, dv, speeds, amps, rate_mps2, "still shrinking")
    return RampResult(model.name, None, f"still oscillating at {V:g} m/s", np.array(speeds), np.array(amps),
                      rate_mps2)


def _slow_decay(model, v_first, n, dv, speeds, amps, rate_mps2, end: str) -> RampResult:
    """The ramp's answer where its motion shrank in each of ``n`` dwells from ``v_first`` (m/s) on: each kept more
    than half of its amplitude, so the dwell rule called it settling onto a smaller cycle, but one dwell after
    another it was a slow decay, and the hunting ended between the last sustained dwell (``v_first`` + ``dv``)
    and the first shrinking one; the answer is their midpoint, to +-dv/2.  Bisecting further would need the
    dwell rule to tell a slow decay from a settle, which it cannot within one dwell.  Measured on Table 4-3's
    (2.85e5, 5.84e4) cell on the vehicle: 8.06 mm at 19.43 m/s, then shrinking in each of 13 dwells to 0.002 mm
    at 12.4 m/s, where the rule first saw a decay; 120 s runs decay at every speed up to 19.1 m/s and the
    continuation's fold is 19.14 m/s."""
    v = v_first + 0.5 * dv
    return RampResult(model.name, v, f"oscillation died slowly (shrinking in each of {n} dwells from {v_first:g} "
                      f"m/s, {end} at {speeds[-1]:g} m/s): between {v_first:g} and {v_first + dv:g} m/s",
                      np.array(speeds), np.array(amps), rate_mps2)


def hunting_state(model: Model, p: np.ndarray, u: np.ndarray, t_s: float = 20.0) -> np.ndarray:
    """A state on the hunting motion: the end of a ``t_s`` s run at 1.3 x the linear critical speed (capped at the
    speed's upper bound) from the thesis disturbance, where the ramp method starts.  ValueError when the model has
    no linear critical speed in the speed range (no hunting to start from)."""

    vc = critical_speeds(model, p, u).critical_speed_mps
    if vc is None:
        raise ValueError(f"{model.name} has no linear critical speed in the speed range, so no hunting motion")
    q = np.asarray(p, dtype=float).copy()
    V = min(1.3 * vc, model.params["V"].upper)
    derail = np.repeat(model.derailment_excursions(p), 2)
    for _ in range(START_RETREATS + 1):
        q[model.speed_index] = V
        x = simulate(model, q, x0=start_state(model, q), t_end=t_s, inputs=u, stop_on_derailment=False).x[-1]
        if not np.any(model.rail_excursions(x, u) > derail):
            return x
        V *= START_RETREAT  # climbed off its rails (beyond a contact table's end): start lower, as the ramp does
    raise ValueError(f"{model.name}: the thesis disturbance derails the vehicle from {min(1.3 * vc, 1e9):.4g} m/s "
                     f"down to {V / START_RETREAT:.4g} m/s: no hunting motion to start from")
