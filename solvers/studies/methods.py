"""One case of a study: what each analysis method computes from a model and a case's settings, and the
key a finished case is stored under.
"""

from __future__ import annotations

import hashlib
import json
import traceback

from railhunt.solvers import load_model
from railhunt.solvers.control.laws import SwitchingLaw
from railhunt.solvers.control.semiactive import law_speeds
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.nonlinear_speed import nonlinear_critical_speed
from railhunt.solvers.ontrack.run import GROUPS, run_track_test
from railhunt.solvers.runtime.interrupt import reraise_interrupt
from railhunt.solvers.studies.schema import LAW_KEYS, TRACK_KEYS
from railhunt.solvers.track.inputs import track_inputs
from railhunt.solvers.track.irregularity import synthesise
from railhunt.solvers.track.route import tangent

#: Bumped when an analysis method changes its answer, so stored cases of the old method are not reused.
ANALYSIS_VERSION = 4


def case_key(model_hash: str, settings: dict, method: str, options: dict | None = None) -> str:
    blob = json.dumps({"model": model_hash, "settings": settings, "method": method, "options": options or {},
                       "analysis": ANALYSIS_VERSION}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:24]


def run_case(model_name: str, settings: dict, method: str, options: dict) -> dict:
    """One case, in any process: load the generated model by name and compute its critical speed (m/s)."""

    m = load_model(model_name)
    if method == "semi-active":
        return _semi_active_case(m, settings, options)
    if method == "track-test":
        return _track_case(m, settings, options)
    u, p = m.split_settings(settings)
    lin = critical_speeds(m, p, u, v_max=options.get("v_max", 150.0), n_grid=options.get("n_grid", 120))
    out = {"linear_critical_speed_mps": lin.critical_speed_mps, "frequency_hz": lin.frequency_hz,
           "instability_intervals_mps": lin.intervals}
    vc = lin.critical_speed_mps
    if method == "linear":
        out["critical_speed_mps"] = vc
    elif vc is None:
        out["critical_speed_mps"] = None
        out["nonlinear_status"] = f"no linear hunting onset below {options.get('v_max', 150.0):g} m/s"
    else:
        nl = nonlinear_critical_speed(m, p, u, method, vc, options)
        out["critical_speed_mps"] = nl.speed_mps
        out["nonlinear_status"] = nl.status
        out["wheelset"] = nl.wheelset
        if method == "continuation":
            out["hopf"] = nl.hopf
            out["folds_mps"] = nl.folds_mps
    return out


def _semi_active_case(m, settings: dict, options: dict) -> dict:

    law_set = {k: settings[k] for k in LAW_KEYS if k in settings}
    u, p = m.split_settings({k: v for k, v in settings.items() if k not in LAW_KEYS})
    kind = law_set.pop("law")
    k_lo, k_hi = law_set.get("k_lo", 2.85e5), law_set.get("k_hi", 2.85e6)
    if kind.startswith("passive"):
        u[m.input_indices("k_px")] = k_lo if kind == "passive_lo" else k_hi
        law = None
    else:
        law = SwitchingLaw(kind, **{k: (v if k == "target" else float(v)) for k, v in law_set.items()})
    out = law_speeds(m, p, u, law, tol_rel=options.get("tol_rel", 0.02),
                     amplitude_speed_mps=options.get("amplitude_speed_mps", 30.0))
    out["law"] = kind
    out["critical_speed_mps"] = out["flange_hunting_speed_mps"]
    return out


def _track_case(m, settings: dict, options: dict) -> dict:
    """The lowest speed (m/s) of a sweep at which the simulated EN 14363 test fails its stability criterion
    (Sigma Y rms or bogie-frame acceleration, or the run leaves the flange region), beside the linear critical
    speed."""

    track = {k: settings[k] for k in TRACK_KEYS if k in settings}
    u, p = m.split_settings({k: v for k, v in settings.items() if k not in TRACK_KEYS})
    length = float(track.get("length_m", 2000.0))
    irr = synthesise(track["spectrum"], length, seed=int(track.get("seed", 0)))
    lin = critical_speeds(m, p, u, v_max=options.get("v_max", 150.0), n_grid=options.get("n_grid", 120))
    v, v_max, dv = options.get("v_start", 20.0), options.get("v_max", 80.0), options.get("v_step", 5.0)
    runs, fail = [], None
    i_v = m.speed_index
    while v <= v_max + 1e-9:
        q = p.copy()
        q[i_v] = v
        r = run_track_test(m, q, u, track_inputs(m, q, tangent(length), irr), rtol=options.get("rtol", 1e-6))
        c = r.criteria
        stab = [c[k]["passed"] for k in GROUPS["stability"] if c[k]["passed"] is not None]
        runs.append({"speed_mps": v, "status": r.sim.status, "sum_Y_rms_kN": c["sum_Y_rms"]["value"],
                     "sum_Y_rms_ratio": c["sum_Y_rms"]["value"] / c["sum_Y_rms"]["limit"],
                     "bogie_accel_rms_mps2": c["bogie_accel_rms"]["value"], "stable_by_standard": all(stab)})
        if not all(stab):
            fail = v
            break
        v += dv
    return {"linear_critical_speed_mps": lin.critical_speed_mps, "frequency_hz": lin.frequency_hz,
            "critical_speed_mps": fail, "runs": runs,
            "nonlinear_status": (f"fails the stability criterion at {fail:g} m/s" if fail is not None
                                 else f"passes up to {v_max:g} m/s")}


def run_case_safely(model_name, settings, method, options):
    try:
        return {"ok": True, **run_case(model_name, settings, method, options)}
    except Exception as e:  # noqa: BLE001 - a failed case is recorded, not fatal
        reraise_interrupt(e)  # CasADi reports Ctrl-C as a RuntimeError: that is not a failed case
        return {"ok": False, "error": f"{type(e).__name__}: {e}", "traceback": traceback.format_exc()[-2000:]}
