"""The cycle a simulated run settles on, as a first guess for the shooting: its period, a section to start from
and how far the run still drifts from one period to the next."""

from __future__ import annotations

import numpy as np

from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.runtime.interrupt import check as interrupt_check
from railhunt.solvers.runtime.model import Model


def mean_period(t: np.ndarray, y: np.ndarray, n: int = 4) -> float | None:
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


def section_drift(t: np.ndarray, X: np.ndarray, k: int, c: float, rising: bool) -> float:
    """max |x_j+1 - x_j| between the run's last two crossings of the section x[k] = c in one direction (the
    states linearly interpolated to each crossing); inf with fewer than two."""
    y = X[:, k] - c if rising else c - X[:, k]
    i = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    if len(i) < 2:
        return np.inf
    w = (y[i] / (y[i] - y[i + 1]))[-2:, None]
    Xc = X[i[-2:]] + w * (X[i[-2:] + 1] - X[i[-2:]])
    return float(np.abs(Xc[1] - Xc[0]).max())


def cycle_from_run(model: Model, p: np.ndarray, u: np.ndarray, x: np.ndarray, V: float, iyd: int,
                    t_run: float = 60.0, report: dict | None = None) -> tuple[np.ndarray, tuple[int, float]]:
    """z = (x0, T, V) of the cycle a run from state ``x`` at ``V`` (m/s) settles on, and the phase condition
    (k, c), x0[k] = c, it is to be continued with.  The run goes on ``t_run`` s at a time until it has settled
    (``CYCLE_SETTLED``) or for CYCLE_RUN_MAX_S.  T (s) is the mean of its last four periods (``mean_period``).
    A starting guess for Newton, not an orbit.  ``report`` (a dict) receives the last period-to-period drift and
    the time run, ``settle_drift`` = (drift, s)."""

    q = np.asarray(p, dtype=float).copy()
    q[model.speed_index] = V
    xs, t_done = np.asarray(x, dtype=float), 0.0
    while True:
        r = simulate(model, q, x0=xs, t_end=t_run, inputs=u, dt_out=1e-3, stop_on_derailment=False)
        t_done += t_run
        z, (k, c), i0 = cycle_in_run(model, r, V, iyd, t_done)
        drift = section_drift(r.t, r.x, k, c, rising=bool(r.x[min(i0 + 1, len(r.t) - 1), k] >= r.x[i0, k]))
        if drift < CYCLE_SETTLED or t_done >= CYCLE_RUN_MAX_S:
            if report is not None:
                report["settle_drift"] = (drift, t_done)
            return z, (k, c)
        xs = r.x[-1]
        interrupt_check()


def cycle_in_run(model: Model, r, V: float, iyd: int, t_done: float) -> tuple[np.ndarray, tuple[int, float], int]:
    """(z, (k, c), index of x0 in the run) of ``cycle_from_run`` from one stretch of the run, ``r``.

    On a model with contact regimes x0 is the middle of the longest stretch of the last period on which every wheel
    is in tread contact, and k the lateral displacement of the wheelset crossing it fastest (relative to its
    amplitude): at a turning point the leading wheel slides on the two-point boundary, where the flow map is not
    differentiable, and a shooting from there fails (Table 4-3's (2.85e6, 5.84e5) vehicle cell: Newton failed
    below 44.0 m/s, once the rear bogie's wheelset was sliding at the start too).  Without regimes x0 is the last
    turning point, k = ``iyd``, c = 0, as from the Hopf point."""
    wheelsets = model.structure.wheelsets
    iy = next((ws.lateral for ws in wheelsets if ws.lateral_rate == iyd), None)
    T = mean_period(r.t, r.x[:, iyd if iy is None else iy])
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
