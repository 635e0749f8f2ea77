"""Semi-active primary stiffness laws (thesis chapter 5) as runtime feedback on the per-wheelset inputs.

Each wheelset's stiffness input (``k_px<i>``, or ``k_py<i>``) switches between ``k_lo`` and ``k_hi`` (N/m) on
its own measured signal:

* ``lateral`` -- eq 5.1: stiff while |y_w| > threshold (m);
* ``relative_yaw`` -- eq 5.2: stiff while |psi_w - psi_f| > threshold (rad), the yaw of the wheelset relative
  to its truck frame (the thesis's measurable quantity; psi_f = 0 for the single wheelset);
* ``yaw_work`` -- stiff while the relative yaw moves away from zero, s * ds/dt > 0 with s = psi_w - psi_f, soft
  while it returns (and, optionally, only once |s| > threshold).  Its switching condition does not vanish at
  small amplitude: the law is homogeneous of degree one in the state, so it acts on the linear onset itself.

Options: a hysteresis band (the law switches on above ``threshold + hysteresis/2`` and off below
``threshold - hysteresis/2``) and a minimum dwell time (s) between switches of one axle.  The controller is
sampled at the simulation's output interval (``dt_out``, 1 ms by default: a 1 kHz valve) with the inputs held
in between.  Laws are values (frozen dataclasses); a simulation gets a fresh controller state from
``controller``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from railhunt.solvers.runtime import batch
from railhunt.solvers.runtime.model import Model

KINDS = ("lateral", "relative_yaw", "yaw_work")


@dataclass(frozen=True)
class SwitchingLaw:
    kind: str
    k_lo: float = 2.85e5          # N/m, soft level
    k_hi: float = 2.85e6          # N/m, stiff level
    threshold: float = 0.0        # m (lateral) or rad (relative_yaw, yaw_work)
    hysteresis: float = 0.0       # width of the switching band, same unit as threshold
    min_dwell_s: float = 0.0      # s, shortest time between two switches of one axle
    target: str = "k_px"          # the input switched: "k_px" or "k_py"

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"unknown law kind {self.kind!r}; choose one of {', '.join(KINDS)}")
        if self.target not in ("k_px", "k_py"):
            raise ValueError(f"law target must be k_px or k_py (N/m), got {self.target!r}")
        for name in ("k_lo", "k_hi"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive stiffness in N/m, got {v}")
        if not self.k_hi >= self.k_lo:
            raise ValueError(f"k_hi ({self.k_hi} N/m) must not be below k_lo ({self.k_lo} N/m)")
        for name, unit in (("threshold", "m or rad"), ("hysteresis", "m or rad"), ("min_dwell_s", "s")):
            v = getattr(self, name)
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"{name} must be >= 0 ({unit}), got {v}")

    @property
    def label(self) -> str:
        extra = f", dwell {1e3 * self.min_dwell_s:g} ms" if self.min_dwell_s else ""
        unit = "mm" if self.kind == "lateral" else "mrad"
        return f"{self.kind} > {1e3 * self.threshold:g} {unit}{extra}"


def relative_yaw(w, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Yaw (rad) and yaw rate (rad/s) of wheelset ``w`` (a structure ``Wheelset``) relative to its truck frame,
    for a state vector or an (n_t, n_x) history; a wheelset on a fixed frame is measured against zero."""
    s = x[..., w.yaw] - (x[..., w.truck_yaw] if w.truck_yaw is not None else 0.0)
    sd = x[..., w.yaw_rate] - (x[..., w.truck_yaw_rate] if w.truck_yaw_rate is not None else 0.0)
    return s, sd


@dataclass
class Controller:
    """State of one law on one model during one simulation: call it as ``control(t, x) -> u``."""

    model: Model
    law: SwitchingLaw
    u_base: np.ndarray
    axles: list
    inputs: list[int]
    stiff: np.ndarray
    last_switch: np.ndarray
    switches: np.ndarray
    log_t: list[float] = field(default_factory=list)
    log_stiff: list[np.ndarray] = field(default_factory=list)

    def signal(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        s = np.empty(len(self.axles))
        sd = np.empty(len(self.axles))
        for j, w in enumerate(self.axles):
            if self.law.kind == "lateral":
                s[j], sd[j] = x[w.lateral], 0.0
            else:
                s[j], sd[j] = relative_yaw(w, x)
        return s, sd

    def __call__(self, t: float, x: np.ndarray) -> np.ndarray:
        law = self.law
        s, sd = self.signal(x)
        h = 0.5 * law.hysteresis
        if law.kind == "yaw_work":
            want_on = (s * sd > 0) & (np.abs(s) > law.threshold + h)
            want_off = (s * sd <= 0) | (np.abs(s) < law.threshold - h)
        else:
            want_on = np.abs(s) > law.threshold + h
            want_off = np.abs(s) <= max(law.threshold - h, 0.0)
        new = np.where(self.stiff, ~want_off, want_on)
        may = (t - self.last_switch) >= law.min_dwell_s
        change = (new != self.stiff) & may
        self.stiff = np.where(change, new, self.stiff)
        self.last_switch = np.where(change, t, self.last_switch)
        self.switches += change
        self.log_t.append(t)
        self.log_stiff.append(self.stiff.copy())
        u = self.u_base.copy()
        u[self.inputs] = np.where(self.stiff, law.k_hi, law.k_lo)
        return u


def controller(model: Model, law: SwitchingLaw, u_base: np.ndarray | None = None) -> Controller:
    """A fresh controller of ``law`` on ``model``; ``u_base`` (N/m) gives the inputs the law does not switch."""
    axles = list(model.structure.wheelsets)
    u = model.u_default.copy() if u_base is None else np.asarray(u_base, dtype=float).copy()
    missing = [w.label for w in axles if law.target not in w.inputs]
    if missing:
        raise ValueError(f"law target {law.target!r}: {', '.join(missing)} of {model.name} have no such input")
    inputs = [w.inputs[law.target] for w in axles]
    u[inputs] = law.k_lo
    n = len(axles)
    return Controller(model, law, u, axles, inputs, np.zeros(n, bool), np.full(n, -np.inf), np.zeros(n, int))


@dataclass
class LawMetrics:
    fraction_stiff: float            # time-average share of axles at k_hi (-)
    switches_per_s: float            # switches per axle per second (1/s)
    peak_carbody_accel_mps2: float | None   # largest carbody lateral acceleration (m/s^2), None without a carbody
    decay_time_s: float | None       # last time any wheelset's |y - y*| exceeds 10 % of the largest peak (s)
    final_amplitude_m: float         # largest |y - y*| of any wheelset over the last quarter of the run (m)
    max_excursion_m: float           # largest wheel excursion towards a flange (m)


def metrics(model: Model, result, ctrl: Controller | None, xe: np.ndarray) -> LawMetrics:
    """Measures of a controlled (or passive, ``ctrl=None``) simulation ``result`` about the equilibrium ``xe``."""
    t = result.t
    T = t[-1] - t[0]
    if ctrl is not None and ctrl.log_stiff:
        S = np.array(ctrl.log_stiff)
        frac = float(S.mean())
        sw = float(ctrl.switches.mean() / max(T, 1e-12))
    else:
        frac, sw = float("nan"), 0.0
    acc = None
    car = model.structure.carbody
    if car is not None and "y" in car.rates:
        k = car.rates["y"]
        p = np.array([result.parameters[n] for n in model.param_names])
        acc = float(np.abs(batch.rows(model.functions["rhs"], result.x, result.u, p)[:, k]).max())
    idx = [w.lateral for w in model.structure.wheelsets]
    y = np.abs(result.x[:, idx] - xe[idx]).max(axis=1)
    above = np.flatnonzero(y > 0.1 * y.max())
    q = len(y) // 4
    final = float(y[3 * q:].max())
    decay = None if above.size == 0 or above[-1] >= len(y) - q else float(t[above[-1]])
    exc = model.rail_excursions(result.x)
    return LawMetrics(frac, sw, acc, decay, final, float(exc.max()) if exc.size else float("nan"))
