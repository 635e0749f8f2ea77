"""A simulated on-track test: the vehicle over a route with irregularities, and EN 14363's criteria.

The run starts from the centred equilibrium on the design track with the whole vehicle on it; the
irregularities fade in over the first 50 m ahead of the leading wheelset (``track_inputs``), and the criteria
are evaluated from the end of that fade.  Every signal comes from the model's structure block (which output is
whose Y, Q, Y/Q, T gamma; which state is a frame's lateral velocity), so any model with track inputs runs.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from railhunt.solvers.dynamics.simulate import MAX_RESULT_BYTES, SimulationResult, result_bytes_per_sample, simulate
from railhunt.solvers.dynamics.stability import equilibrium, modes, moves_wheelsets
from railhunt.solvers.ontrack import criteria as crit
from railhunt.solvers.runtime import batch
from railhunt.solvers.runtime.model import Model
from railhunt.solvers.track.inputs import TrackInputs

CRITERIA = ("sum_Y_rms", "bogie_accel_rms", "Y_over_Q_2m", "sum_Y_2m", "sperling_Wz")
#: Which of the standard's questions each criterion answers: running stability (EN 14363 7.6.3.2.5, the
#: "stability" criteria), running safety (derailment and track shifting, 7.6.3.2.2-7.6.3.2.3) and ride comfort;
#: each group has its own verdict, so that a ride index does not fail a run whose stability criteria pass.
GROUPS = {"stability": ("sum_Y_rms", "bogie_accel_rms"), "safety": ("Y_over_Q_2m", "sum_Y_2m"),
          "ride": ("sperling_Wz", "carbody_accel_rms")}


def group_verdicts(criteria: dict[str, dict]) -> dict[str, bool | None]:
    """Per group: False if any of its criteria failed, True if they all passed, None if none could be judged."""
    out: dict[str, bool | None] = {}
    for g, keys in GROUPS.items():
        judged = [criteria[k]["passed"] for k in keys if k in criteria and criteria[k]["passed"] is not None]
        out[g] = None if not judged else all(judged)
    return out


@dataclass
class Limits:
    """The criteria's limits and constants (EN 14363 defaults; see ``criteria``)."""

    y_over_q: float = crit.Y_OVER_Q_LIMIT
    alpha: float = crit.ALPHA_PRUDHOMME
    sperling: float = 2.5          # Sperling's "good" (2.5) as a passenger-coach target
    f0_hz: float | None = None     # hunting frequency; None: the least-damped mode of the linearised model


@dataclass
class TrackTestResult:
    model: str
    speed_mps: float
    f0_hz: float
    f0_source: str
    criteria: dict[str, dict]
    signals: dict[str, np.ndarray]          # name (with unit) -> samples, all at ``s``
    windows: dict[str, dict]                # criterion -> {signal name: (centres m, values)}
    sim: SimulationResult
    wall_time_s: float
    evaluated_from_m: float
    static_axle_load_n: float
    bogie_mass_kg: float | None
    notes: list[str] = field(default_factory=list)

    @property
    def realtime_factor(self) -> float:
        return float(self.sim.t[-1] / self.wall_time_s) if self.wall_time_s > 0 else float("inf")

    def as_dict(self) -> dict:
        return {"model": self.model, "speed_mps": self.speed_mps, "speed_kmh": 3.6 * self.speed_mps,
                "f0_hz": self.f0_hz, "f0_source": self.f0_source, "criteria": self.criteria,
                "verdicts": group_verdicts(self.criteria),
                # the on-track test passes on stability and safety; ride comfort is reported beside it
                "passed": all(v is not False for g, v in group_verdicts(self.criteria).items() if g != "ride"),
                "realtime_factor": self.realtime_factor, "wall_time_s": self.wall_time_s,
                "simulated_time_s": float(self.sim.t[-1]), "status": self.sim.status,
                "evaluated_from_m": self.evaluated_from_m, "static_axle_load_kN": self.static_axle_load_n / 1e3,
                "bogie_mass_t": None if self.bogie_mass_kg is None else self.bogie_mass_kg / 1e3,
                "curving": self.curving_summary(), "notes": self.notes}

    def curving_summary(self) -> dict:
        """Mean over the curve (where |1/R| is at its largest on the route) of each wheelset's angle of attack
        (mrad), guiding force Sigma Y (kN) and wear numbers (N); empty on tangent track."""
        kappa = self.signals.get("curvature_1/m")
        if kappa is None or np.max(np.abs(kappa)) == 0:
            return {}
        full = np.abs(kappa) >= 0.98 * np.max(np.abs(kappa))
        out = {"radius_m": float(1 / np.median(np.abs(kappa[full]))), "length_m": float(full.sum() * self._ds()),
               "wheelsets": {}}
        for ws in self.sim.structure.wheelsets:
            w = ws.body
            out["wheelsets"][w] = {
                "angle_of_attack_mrad": float(1e3 * np.mean(self.sim.x[full, ws.yaw])),
                "sum_Y_kN": float(np.mean(self.signals[f"sum_Y_{w}_N"][full]) / 1e3),
                "wear_number_N": float(np.mean(self.signals[f"Tgamma_{w}_L_N"][full]
                                               + self.signals[f"Tgamma_{w}_R_N"][full])),
            }
        return out

    def _ds(self) -> float:
        s = self.signals["s_m"]
        return float(s[1] - s[0]) if len(s) > 1 else 0.0


def _param(pd: dict, name: str, body: str) -> float:
    return pd.get(f"{name}@{body}", pd.get(name, 0.0))


def static_axle_load(model: Model, p: np.ndarray) -> float:
    """P0 (N): the load a wheelset puts on the rails, N_axle + m_w g (eqs 2.14-2.15); on a three-dimensional
    vehicle, whose wheel loads come from its dynamics, Q_L + Q_R at its loaded equilibrium, the least over its
    wheelsets (the strictest Prud'homme limit)."""
    if model.spatial:
        out = model.outputs(equilibrium(model, p), None, p)
        names = model.output_names
        return float(min(out[names[w.outputs["Q_L"]]] + out[names[w.outputs["Q_R"]]]
                         for w in model.structure.wheelsets))
    pd = model.parameter_dict(p)
    return float(pd.get("N_axle", 0.0) + pd.get("m_w", 0.0) * pd.get("g", 9.81))


def bogie_mass(model: Model, p: np.ndarray) -> float | None:
    """Mass (kg) of the first bogie: frame, bolster and its wheelsets; None for a model without a truck frame."""
    frames = model.structure.bodies_of("truck_frame")
    if not frames:
        return None
    f = frames[0]
    pd = model.parameter_dict(p)
    n_w = sum(1 for w in model.structure.wheelsets if w.truck == f.name)
    bolster = model.structure.bodies_of("bolster")
    return float(_param(pd, "m_f", f.name) + (_param(pd, "m_b", f.name) if bolster else 0.0)
                 + n_w * pd.get("m_w", 0.0))


def hunting_frequency(model: Model, p: np.ndarray, u: np.ndarray, speed: float) -> float:
    """Frequency (Hz) of the hunting mode of the linearised model at ``speed`` (m/s): the least-damped
    oscillatory mode (above 0.5 Hz) in which the wheelsets move laterally at least as much as any other body
    (the carbody's sway modes are not hunting) and do move (``stability.moves_wheelsets``: a vertical mode does
    not); else the least-damped oscillatory mode."""

    q = model.with_speed(p, speed)
    x = equilibrium(model, q, u)
    st = model.structure
    names = model.state_names
    ws = [names[w.lateral] for w in st.wheelsets]
    others = [names[b.coordinates["y"]] for b in st.bodies if b.kind in ("truck_frame", "carbody")
              and "y" in b.coordinates]
    osc = [md for md in modes(model, model.jac_x(x, u, q)) if md.frequency_hz > 0.5]
    if not osc:
        raise ValueError(f"{model.name} has no oscillatory mode above 0.5 Hz at {speed:g} m/s; give --f0 (Hz)")
    for md in osc:
        w_amp = max(abs(md.shape[n]) for n in ws)
        o_amp = max((abs(md.shape[n]) for n in others), default=0.0)
        if w_amp >= o_amp and moves_wheelsets(model, md.shape):
            return float(md.frequency_hz)
    return float(osc[0].frequency_hz)


def state_rates(model: Model, sim: SimulationResult) -> np.ndarray:
    """(n_t, n_x) right-hand side at every output sample, in one mapped CasADi call."""
    p = np.array([sim.parameters[n] for n in model.param_names])
    return batch.rows(model.functions["rhs"], sim.x, sim.u, p)


def lateral_acceleration(model: Model, sim: SimulationResult, body, xd: np.ndarray) -> np.ndarray:
    """Lateral acceleration an accelerometer on ``body`` measures in the track plane (m/s^2): the
    track-following acceleration (from the state rates ``xd``) plus the unbalanced V^2/R - g phi_t at the body."""
    a = xd[:, body.rates["y"]].copy()
    st = model.structure
    ik, ic = st.track_input(body.name, "curvature"), st.track_input(body.name, "cant")
    if ik is not None:
        V = sim.parameters["V"]
        a += V ** 2 * sim.u[:, ik] - sim.parameters["g"] * sim.u[:, ic]
    return a


#: output interval of the on-track test's signals (s): 500 Hz, above the criteria's band limits (the 10 Hz low-pass
#: of Sigma Y, the bogie acceleration's f0 + 2 Hz)
DT_OUT_S = 2e-3


def longest_route_m(model: Model, speed_mps: float, dt_out: float = DT_OUT_S) -> float:
    """The longest route (m) a track test of ``model`` at ``speed_mps`` (m/s) can run: its signals, sampled every
    ``dt_out`` s, must fit in the simulation's memory bound (``simulate.MAX_RESULT_BYTES``)."""
    return speed_mps * dt_out * (MAX_RESULT_BYTES / result_bytes_per_sample(model) - 1)


def run_track_test(model: Model, p: np.ndarray, u: np.ndarray, track: TrackInputs, limits: Limits | None = None,
                   dt_out: float = DT_OUT_S, rtol: float = 1e-6, progress: Callable[[float], None] | None = None,
                   max_wall_s: float = 3600.0, control: Callable | None = None) -> TrackTestResult:
    """Run ``model`` (parameters ``p``, speed p[V], inputs ``u``, or a feedback ``control(t, x) -> u`` such as a
    semi-active law of ``solvers.control``) over ``track`` and evaluate the criteria."""
    limits = limits or Limits()
    st = model.structure
    V = model.speed_of(p)
    t_end = (track.s_end - track.s_start) / V
    t_end = dt_out * np.floor(t_end / dt_out)
    if not track.s_end - track.fade_end > crit.STABILITY_WINDOW_M:
        raise ValueError(f"the track leaves {track.s_end - track.fade_end:.0f} m after the fade-in; at least "
                         f"{crit.STABILITY_WINDOW_M:g} m are needed for the 100 m windows (lengthen --length)")
    u0 = track.inputs(u, track.s_start)[0]
    x0 = equilibrium(model, p, u0)
    wall = time.perf_counter()
    sim = simulate(model, p, x0=x0, t_end=t_end, inputs=None if control is not None else u, control=control,
                   track=track, dt_out=dt_out, rtol=rtol, atol=rtol * 1e-3, progress=progress, max_wall_s=max_wall_s)
    wall = time.perf_counter() - wall
    s = track.s_start + V * sim.t
    fs = 1.0 / dt_out
    sig: dict[str, np.ndarray] = {"s_m": s, "t_s": sim.t}
    ik = st.track_input(st.wheelsets[0].body, "curvature")
    if ik is not None:
        sig["curvature_1/m"] = sim.u[:, ik]
    Y = sim.y
    sumY, yq = {}, {}
    for w in st.wheelsets:
        o = w.outputs
        tag = w.body
        for side in ("L", "R"):
            sig[f"Y_{tag}_{side}_N"] = Y[:, o[f"Y_{side}"]]
            sig[f"Q_{tag}_{side}_N"] = Y[:, o[f"Q_{side}"]]
            sig[f"YQ_{tag}_{side}_-"] = Y[:, o[f"YQ_{side}"]]
            if f"TG_{side}" in o:
                sig[f"Tgamma_{tag}_{side}_N"] = Y[:, o[f"TG_{side}"]]
            yq[f"{w.label}, {'left' if side == 'L' else 'right'} wheel"] = sig[f"YQ_{tag}_{side}_-"]
        sig[f"sum_Y_{tag}_N"] = sig[f"Y_{tag}_L_N"] - sig[f"Y_{tag}_R_N"]
        sig[f"angle_of_attack_{tag}_rad"] = sim.x[:, w.yaw]
        sumY[w.label] = sig[f"sum_Y_{tag}_N"]
    frames = st.bodies_of("truck_frame")
    acc = {}
    car = st.carbody
    xd = state_rates(model, sim) if frames or car is not None else None
    for f in frames:
        acc[f.label] = sig[f"accel_{f.name}_m/s2"] = lateral_acceleration(model, sim, f, xd)
    if car is not None:
        sig["accel_carbody_m/s2"] = lateral_acceleration(model, sim, car, xd)
    # evaluate from the end of the fade-in (a run that derailed before it: all of it)
    short = sim.status != "completed"
    keep = s >= track.fade_end
    if keep.sum() < 2:
        keep = np.ones(len(s), dtype=bool)
    sk = s[keep]
    if limits.f0_hz is not None:
        f0, f0_src = float(limits.f0_hz), "given"
    else:
        f0, f0_src = hunting_frequency(model, p, u0, V), "least-damped mode of the linearised model"
    lo, hi = f0 - crit.BAND_HALF_WIDTH_HZ, f0 + crit.BAND_HALF_WIDTH_HZ
    P0 = static_axle_load(model, p)
    mb = bogie_mass(model, p)
    out: dict[str, dict] = {}
    windows: dict[str, dict] = {}

    def record(key, value, limit, unit, where, what, series):
        group = next(g for g, keys in GROUPS.items() if key in keys)
        out[key] = {"value": value, "limit": limit, "unit": unit, "group": group,
                    "passed": None if value is None else bool(value <= limit), "at_m": where, "what": what}
        windows[key] = series

    band = {k: crit.bandpass(v, fs, lo, hi)[keep] for k, v in sumY.items()}
    v, at, who, ser = crit.worst(sk, band, crit.STABILITY_WINDOW_M, crit.STABILITY_STEP_M, "rms", allow_short=short)
    record("sum_Y_rms", v / 1e3, crit.prudhomme_limit_n(P0, 1.0) / 2e3, "kN", at,
           f"{who}: Sigma Y band-passed {max(lo, 0.3):.2f}-{hi:.2f} Hz, rms over 100 m", ser)
    if acc and mb is not None:
        band = {k: crit.bandpass(a, fs, lo, hi)[keep] for k, a in acc.items()}
        v, at, who, ser = crit.worst(sk, band, crit.STABILITY_WINDOW_M, crit.STABILITY_STEP_M, "rms", allow_short=short)
        record("bogie_accel_rms", v, crit.bogie_accel_limit(mb), "m/s^2", at,
               f"{who}: lateral acceleration band-passed {max(lo, 0.3):.2f}-{hi:.2f} Hz, rms over 100 m", ser)
    else:
        record("bogie_accel_rms", None, None, "m/s^2", None, "the model has no bogie frame", {})
    low = {k: crit.lowpass(x, fs, crit.SAFETY_LOWPASS_HZ)[keep] for k, x in yq.items()}
    v, at, who, ser = crit.worst(sk, low, crit.SAFETY_WINDOW_M, crit.SAFETY_STEP_M, "mean", allow_short=short)
    record("Y_over_Q_2m", v, limits.y_over_q, "-", at, f"{who}: Y/Q low-passed 20 Hz, mean over 2 m", ser)
    low = {k: crit.lowpass(x, fs, crit.SAFETY_LOWPASS_HZ)[keep] for k, x in sumY.items()}
    v, at, who, ser = crit.worst(sk, low, crit.SAFETY_WINDOW_M, crit.SAFETY_STEP_M, "mean", absolute=True,
                                 allow_short=short)
    record("sum_Y_2m", v / 1e3, crit.prudhomme_limit_n(P0, limits.alpha) / 1e3, "kN", at,
           f"{who}: |Sigma Y| low-passed 20 Hz, mean over 2 m", ser)
    notes = []
    if car is not None:
        a = sig["accel_carbody_m/s2"][keep]
        wz = crit.sperling_wz(a, fs) if len(a) > fs else None
        record("sperling_Wz", wz, limits.sperling, "-", None, "carbody lateral acceleration, worst 5 s section", {})
        ride = crit.bandpass(a, fs, *crit.RIDE_BAND_HZ) if len(a) > 3 * fs else a
        out["carbody_accel_rms"] = {"value": float(np.sqrt(np.mean(ride ** 2))), "limit": None, "unit": "m/s^2",
                                    "group": "ride", "passed": None, "at_m": None,
                                    "what": "carbody lateral acceleration 0.4-10 Hz, rms over the run"}
    else:
        record("sperling_Wz", None, None, "-", None, "the model has no carbody", {})
    if sim.status != "completed":
        notes.append(f"the run stopped early ({sim.status}): {sim.message}; every criterion fails, windows longer "
                     f"than the record cover what there is")
        for c in out.values():
            if c["passed"] is not None:
                c["passed"] = False
    if not model.spatial:  # a three-dimensional vehicle's wheel loads come from its dynamics
        notes.append("wheel loads Q exclude the quasi-static load transfer of the carbody's cant-deficiency force "
                     "(modelgen/physics/track.py)")
    return TrackTestResult(model.name, V, f0, f0_src, out, sig, windows, sim, wall, float(track.fade_end),
                           P0, mb, notes)
