"""Models as assemblies of components.  This issue's topology: one wheelset on a fixed frame.

A ``ModelSpec`` is everything the emitter needs: named states (thesis order), inputs, the symbolic right-hand
side and outputs, and the thesis's initial states.  The truck and vehicle topologies add bodies and
connections around the same wheelset contact component.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from railhunt.modelgen import registry
from railhunt.modelgen.assembly.structure import AxleLayout
from railhunt.modelgen.options import Options
from railhunt.modelgen.physics.bodies import wheelset_balances
from railhunt.modelgen.physics.contact import (
    REGIMES,
    SLOTS,
    WheelsetState,
    regime_conditions,
    regime_expressions,
    sliding_rates,
    tabulated_regime_outputs,
)
from railhunt.modelgen.physics.profiles import profile_object
from railhunt.modelgen.physics.suspension import GROUND, PlanarBody, primary_suspension
from railhunt.modelgen.physics.track import BodyTrack, body_track, manifest_block, unbalanced_force
from railhunt.modelgen.physics.track import signals as track_signals


@dataclass
class Signal:
    name: str
    unit: str
    description: str


@dataclass
class ModelSpec:
    name: str
    description: str
    options: Options
    profile: str
    states: list[Signal]
    inputs: list[Signal]
    rhs: list[sp.Expr]
    outputs: list[tuple[Signal, sp.Expr]]
    state_symbols: list[sp.Symbol]
    input_symbols: list[sp.Symbol]
    param_symbols: dict[str, sp.Symbol]
    initial_states: dict[str, list[float]] = field(default_factory=dict)
    mirror: dict = field(default_factory=dict)
    axle_layout: list[AxleLayout] = field(default_factory=lambda: [AxleLayout("1", None, True)])
    kind: str = "wheelset"
    tracks: list[BodyTrack] = field(default_factory=list)
    #: [(symbol, value)] standing in rhs and outputs for large shared subexpressions (the sliding rule's rates,
    #: ``contact.RATE_SYMBOLS``); ``bound`` substitutes them
    placeholders: list = field(default_factory=list)

    def bound(self, e):
        """``e`` with the placeholders replaced by their values."""
        return sp.sympify(e).xreplace(dict(self.placeholders)) if self.placeholders else e

    def track_block(self) -> list[dict]:
        return manifest_block(self.tracks, [s.name for s in self.inputs], self.param_symbols)

    def used_parameters(self) -> list[str]:
        """Registry parameters the model depends on, in registry order (V always included)."""
        free = set()
        for e in list(self.rhs) + [e for _, e in self.outputs]:
            free |= sp.sympify(e).free_symbols
        inputs = {s.name for s in self.input_symbols}
        names = {n for n, s in self.param_symbols.items() if s in free and n not in inputs} | {"V"}
        return [n for n in registry.PARAMETERS if n in names]


def parameter_symbols() -> dict[str, sp.Symbol]:
    return {n: sp.Symbol(n, real=True) for n in registry.PARAMETERS}


def _select(conds, per_regime: dict, key: str):
    pieces = [(per_regime[r][key], c) for r, c in conds]
    if len(pieces) == 1:
        return pieces[0][0]
    return sp.Piecewise(*pieces)


def on_track(st: WheelsetState, track: BodyTrack, p: dict) -> dict:
    """The substitution that puts a wheelset's contact on the actual track (``modelgen/physics/track.py``): the rails'
    rest positions, and the absolute yaw rate psi_dot + V/R in the creepages (the rail states are the rails'
    positions)."""
    return {st.psid: st.psid + p["V"] * track.get("curvature"), st.rest_l: track.get("rail_left"),
            st.rest_r: track.get("rail_right")}


def wheelset_model(name: str, opts: Options, profile_name, rigid_track: bool = False,
                   track_inputs: bool = True) -> ModelSpec:
    """Single wheelset on a fixed truck frame (thesis chapter 2), states of eq 2.45.

    ``rigid_track``: the rails do not move (their states and eq 2.36 are dropped, y_rail = 0 in the contact);
    only for profiles without two-point contact, whose flange contact needs the moving rail.  The frame follows
    the track; ``track_inputs`` False builds the model without the track inputs (for the equivalence test)."""
    p = parameter_symbols()
    y, psi, yd, psid, yrl, yrr = sp.symbols("y_w psi_w yd_w psid_w y_rail_L y_rail_R", real=True)
    k_px, k_py = sp.symbols("k_px k_py", real=True)
    st = WheelsetState(y, psi, yd, psid, yrl, yrr, *sp.symbols("y_rest_L y_rest_R", real=True))
    profile = profile_object(profile_name)
    profile_name = profile.name
    track = body_track("w1", "wheelset 1", 0, "wheelset", moving=False) if track_inputs else \
        BodyTrack("w1", "wheelset 1", sp.Integer(0), {})
    sub = on_track(st, track, p)
    raw = regime_expressions(st, p, profile, opts)
    per_regime = {r: {k: sp.sympify(e).xreplace(sub) for k, e in v.items()} for r, v in raw.items()}
    conds = [(r, sp.sympify(c).xreplace(sub)) for r, c in regime_conditions(st, p, profile, opts, raw["tread"])]
    rates = [(s, sp.sympify(e).xreplace(sub)) for s, e in sliding_rates(st, p, profile, opts, raw["tread"])]

    ws = PlanarBody(y, psi, yd, psid)
    F_susp, M_susp, _, _ = primary_suspension(ws, GROUND, k_px, p["c_px"], k_py, p["c_py"], p["d_p"], 0)
    y_track = (track.get("rail_left") + track.get("rail_right")) / 2
    for r in per_regime.values():
        r["_bal"] = wheelset_balances(r, st, F_susp + unbalanced_force(p["m_w"], track, p), M_susp, p, opts,
                                      y_track, (track.get("rail_left"), track.get("rail_right")))
        for i, key in enumerate(("ydd", "psidd", "yrl_d", "yrr_d")):
            r[key] = r["_bal"][i]
    rhs = [yd, psid] + [_select(conds, per_regime, k) for k in ("ydd", "psidd", "yrl_d", "yrr_d")]

    wheel_code = {"tread": (0, 0), "left_two_point": (1, 0), "left_flange": (2, 0),
                  "right_two_point": (0, 1), "right_flange": (0, 2)}
    for r, rr in per_regime.items():
        rr["regime"] = sp.Integer(REGIMES.index(r))
        rr["regime_L"] = sp.Integer(wheel_code[r][0])
        rr["regime_R"] = sp.Integer(wheel_code[r][1])
        if profile_name == "tabulated":
            rr.update({k: sp.sympify(e).xreplace(sub) for k, e in tabulated_regime_outputs(st, profile).items()})
        rr["YQ_L"] = rr["Y_L"] / rr["Q_L"]
        rr["YQ_R"] = rr["Y_R"] / rr["Q_R"]
    outs: list[tuple[Signal, sp.Expr]] = [
        (Signal("regime_w1", registry.DIMENSIONLESS, "contact regime index: 0 tread, 1 left two-point, 2 left flange, "
                "3 right two-point, 4 right flange (eq 2.44)"), _select(conds, per_regime, "regime")),
        (Signal("regime_L_w1", registry.DIMENSIONLESS, "left wheel: 0 tread, 1 two-point, 2 flange"),
         _select(conds, per_regime, "regime_L")),
        (Signal("regime_R_w1", registry.DIMENSIONLESS, "right wheel: 0 tread, 1 two-point, 2 flange"),
         _select(conds, per_regime, "regime_R")),
        (Signal("u_L_w1", "m", "left wheel excursion towards its flange, y_w - y_rail_L"), y - yrl),
        (Signal("u_R_w1", "m", "right wheel excursion towards its flange, y_rail_R - y_w"), yrr - y),
        (Signal("phi_w1", "rad", "wheelset roll angle (eq 2.1)"), _select(conds, per_regime, "phi")),
    ]
    for slot in SLOTS:
        outs.append((Signal(f"FN_{slot}_w1", "N", f"normal force, patch {slot}"),
                     _select(conds, per_regime, f"FN_{slot}")))
    for slot in SLOTS:
        outs.append((Signal(f"FCX_{slot}_w1", "N", f"longitudinal creep force, patch {slot}"),
                     _select(conds, per_regime, f"FCX_{slot}")))
        outs.append((Signal(f"FCY_{slot}_w1", "N", f"lateral creep force (track frame), patch {slot}"),
                     _select(conds, per_regime, f"FCY_{slot}")))
    for w in ("L", "R"):
        outs.append((Signal(f"Y_{w}_w1", "N", f"lateral force of wheel {w} on its rail, positive outwards"),
                     _select(conds, per_regime, f"Y_{w}")))
        outs.append((Signal(f"Q_{w}_w1", "N", f"vertical wheel load, wheel {w}"), _select(conds, per_regime, f"Q_{w}")))
        outs.append((Signal(f"YQ_{w}_w1", registry.DIMENSIONLESS, f"derailment quotient Y/Q, wheel {w}"),
                     _select(conds, per_regime, f"YQ_{w}")))
    for w in ("L", "R"):
        outs.append((Signal(f"TG_{w}_w1", "N", f"wear number T gamma (creep force times creepage), wheel {w}"),
                     _select(conds, per_regime, f"TG_{w}")))

    # the naming scheme of every assembly (wheelset 1 of one), so that one structure serves all models; the
    # sympy symbols keep their short names (the generated code does not depend on names)
    states = [
        Signal("y_w1", "m", "wheelset 1 lateral displacement"),
        Signal("psi_w1", "rad", "wheelset 1 yaw angle"),
        Signal("yd_w1", "m/s", "wheelset 1 lateral velocity"),
        Signal("psid_w1", "rad/s", "wheelset 1 yaw rate"),
        Signal("y_rail_L1", "m", "left rail displacement under wheelset 1"),
        Signal("y_rail_R1", "m", "right rail displacement under wheelset 1"),
    ]
    inputs = [Signal("k_px1", "N/m", "primary longitudinal stiffness per spring, wheelset 1"),
              Signal("k_py1", "N/m", "primary lateral stiffness per spring, wheelset 1")]
    t_sig, t_syms = track_signals([track], Signal)
    state_symbols = [y, psi, yd, psid, yrl, yrr]
    initial = [0.00635, 0.001, 0.010, 0.0, 0.0, 0.0]
    mirror_map = {"perm": [0, 1, 2, 3, 5, 4], "sign": [-1, -1, -1, -1, -1, -1]}
    if rigid_track:  # the rails stay at their rest positions
        fixed = {yrl: track.get("rail_left"), yrr: track.get("rail_right")}
        rhs = [sp.sympify(e).subs(fixed) for e in rhs[:4]]
        outs = [(sig, sp.sympify(e).subs(fixed)) for sig, e in outs]
        states, state_symbols, initial = states[:4], state_symbols[:4], initial[:4]
        mirror_map = {"perm": [0, 1, 2, 3], "sign": [-1, -1, -1, -1]}
    return ModelSpec(
        name=name,
        description=("single wheelset on a fixed frame, thesis chapter 2 ("
                     + {"new_wheel": "new wheel with flange", "tabulated": "tabulated wheel/rail contact"}.get(
                         profile_name, "constant conicity, no flange")
                     + ")"),
        options=opts,
        profile=profile_name,
        states=states,
        inputs=inputs + t_sig,
        rhs=rhs,
        outputs=outs,
        state_symbols=state_symbols,
        input_symbols=[k_px, k_py] + t_syms,
        param_symbols=p,
        # sections 2.3.2.1: y = 6.35 mm, y_dot = 0.01 m/s, psi = 1 mrad (the text's values, MODEL_NOTES.md)
        initial_states={"thesis": initial},
        # S: negate lateral/yaw, exchange rails (index map with signs)
        mirror=mirror_map,
        tracks=[track],
        placeholders=rates,
    )


MODELS = {
    "wheelset": lambda opts: wheelset_model("wheelset", opts, "new_wheel"),
    "wheelset_conical": lambda opts: wheelset_model("wheelset_conical", opts, "conical"),
    "wheelset_consistent": lambda opts: wheelset_model("wheelset_consistent", opts, "new_wheel"),
}
