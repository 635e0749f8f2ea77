"""The one symbolic model every layout produces (``layouts.py``) and the emitter builds (``emit/functions.py``).

A ``SymbolicModel`` holds the bodies' states (each tagged with its body and coordinate), the inputs, the body
balances G(x, u, p, w) with w the contact outputs of each wheelset, one wheelset contact per distinct profile
(every regime's expressions and eq 2.44's conditions), what each axle reports, and the initial states, mirror
map and axle layout the manifest records.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from railhunt.modelgen import registry
from railhunt.modelgen.assembly.structure import AxleLayout, Body, Tag
from railhunt.modelgen.options import Options
from railhunt.modelgen.physics.contact import (
    SLOTS,
    WheelsetState,
)
from railhunt.modelgen.physics.track import BodyTrack, manifest_block


@dataclass
class Signal:
    """A state, input or output: its name, SI unit and description, and what it is (``Tag``: its body and
    coordinate or role), given where the layout creates it."""

    name: str
    unit: str
    description: str
    tag: Tag | None = None

    def entry(self) -> dict:
        """The manifest's entry of the signal (its index is added by the template)."""
        return {"name": self.name, "unit": self.unit, "description": self.description}


class StateBook:
    """The states of a model as its layout creates them, each tagged with its body and coordinate, and the bodies
    they belong to."""

    #: the structure block lists the wheelsets with their rails, then the trucks' frames and bolsters, then the
    #: carbody, then the elements with a state of their own (a series spring-damper), each group in the order the
    #: layout created it
    ORDER = {"wheelset": 0, "rail": 0, "truck_frame": 1, "bolster": 1, "carbody": 2, "element": 3}

    def __init__(self):
        self.states: list[Signal] = []
        self.symbols: list[sp.Symbol] = []
        self._bodies: list[Body] = []

    def body(self, name: str, kind: str, label: str, wheelset: str | None = None, side: str | None = None) -> str:
        """Register a body (once) and return its name; a rail names the wheelset it lies under and its side."""
        if all(b.name != name for b in self._bodies):
            self._bodies.append(Body(name, kind, label, wheelset, side))
        return name

    def add(self, name: str, unit: str, description: str, body: str, what: str, rate: bool = False) -> sp.Symbol:
        """A new state of ``body``: its coordinate ``what`` (``y``, ``psi``, ``phi``), or that coordinate's rate."""
        sym = sp.Symbol(name, real=True)
        self.states.append(Signal(name, unit, description, Tag(body, what, rate)))
        self.symbols.append(sym)
        return sym

    def bodies(self) -> list[Body]:
        return sorted(self._bodies, key=lambda b: self.ORDER[b.kind])


#: Contact outputs of one wheelset used by the body balances.
CONTACT_OUTPUTS = ("Fy", "Mz", "F_rail_L", "F_rail_R", "phi")


#: Contact quantities reported per axle in the model outputs.
AXLE_REPORT = ("regime", "FN_LT", "FN_LF", "FN_RT", "FN_RF", "Y_L", "Q_L", "Y_R", "Q_R", "YQ_L", "YQ_R", "TG_L",
               "TG_R")


AXLE_REPORT_SIGNALS = tuple(
    (k, registry.DIMENSIONLESS if k in ("regime", "YQ_L", "YQ_R") else "N",
     (f"wear number T gamma (creep force times creepage, N = J/m), wheel {k[-1]}" if k.startswith("TG") else k)
     + " of wheelset {i}") for k in AXLE_REPORT)


#: The single wheelset's outputs (thesis chapter 2): its regime per wheel, excursions and roll, and every
#: patch's normal and creep forces beside each wheel's
WHEELSET_REPORT = (
    ("regime", registry.DIMENSIONLESS, "contact regime index: 0 tread, 1 left two-point, 2 left flange, "
     "3 right two-point, 4 right flange (eq 2.44)"),
    ("regime_L", registry.DIMENSIONLESS, "left wheel: 0 tread, 1 two-point, 2 flange"),
    ("regime_R", registry.DIMENSIONLESS, "right wheel: 0 tread, 1 two-point, 2 flange"),
    ("u_L", "m", "left wheel excursion towards its flange, y_w - y_rail_L"),
    ("u_R", "m", "right wheel excursion towards its flange, y_rail_R - y_w"),
    ("phi", "rad", "wheelset roll angle (eq 2.1)"),
    *((f"FN_{slot}", "N", f"normal force, patch {slot}") for slot in SLOTS),
    *(item for slot in SLOTS for item in ((f"FCX_{slot}", "N", f"longitudinal creep force, patch {slot}"),
                                          (f"FCY_{slot}", "N", f"lateral creep force (track frame), patch {slot}"))),
    *(item for w in ("L", "R") for item in ((f"Y_{w}", "N", f"lateral force of wheel {w} on its rail, positive "
                                                            "outwards"),
                                            (f"Q_{w}", "N", f"vertical wheel load, wheel {w}"),
                                            (f"YQ_{w}", registry.DIMENSIONLESS,
                                             f"derailment quotient Y/Q, wheel {w}"))),
    *((f"TG_{w}", "N", f"wear number T gamma (creep force times creepage), wheel {w}") for w in ("L", "R")),
)


@dataclass
class ContactGroup:
    """The contact of one profile in an assembly whose wheelsets differ (the fields of ``SymbolicModel``)."""

    contact: dict
    contact_state: WheelsetState
    contact_conditions: list
    excursion_conditions: list
    sliding_layers: list
    sliding_rates: list
    wheel_cases: dict


@dataclass
class SymbolicModel:
    name: str
    description: str
    options: Options
    states: list[Signal]
    inputs: list[Signal]
    state_symbols: list[sp.Symbol]
    input_symbols: list[sp.Symbol]
    param_symbols: dict
    body_rhs: list[sp.Expr]                     # G(x, u, p, w)
    w_symbols: list[list[sp.Symbol]]            # contact outputs per axle
    axle_states: list[list[int]]                # indices of (y, psi, yd, psid[, yrL, yrR]) per axle
    contact: dict                               # regime expressions of one wheelset (sympy)
    contact_state: WheelsetState
    contact_conditions: list
    extra_outputs: list[tuple[Signal, sp.Expr]]
    forces: dict = field(default_factory=dict)  # named suspension forces/moments for the tests
    initial_states: dict = field(default_factory=dict)
    mirror: dict = field(default_factory=dict)
    axle_layout: list[AxleLayout] = field(default_factory=list)
    #: the bodies in the structure block's order (each wheelset and its rails, then frames and bolsters, then the
    #: carbody); every state's tag names one of them
    bodies: list[Body] = field(default_factory=list)
    kind: str = "truck"
    tracks: list[BodyTrack] = field(default_factory=list)  # wheelsets first, in axle order
    #: eq 2.44 by the excursions alone, and the layers below y_FC where the sliding-mode rule can change it
    #: (``contact.sliding_layers``); empty when the conditions carry no such rule
    excursion_conditions: list = field(default_factory=list)
    sliding_layers: list = field(default_factory=list)
    #: [(placeholder, value)] of the tread-contact excursion rates in the conditions (``contact.RATE_SYMBOLS``)
    sliding_rates: list = field(default_factory=list)
    #: the contact of each further profile when wheelsets differ (``ContactGroup``), and each axle's group (0: the
    #: contact above); empty: every axle has the contact above
    extra_groups: list = field(default_factory=list)
    #: a tabulated contact wheel by wheel (``_wheel_cases``, ``modelgen/tabulated/wheel_terms.py``); empty otherwise
    wheel_cases: dict = field(default_factory=dict)
    axle_group: list = field(default_factory=list)
    #: each axle's reported contact quantities: [(contact key, unit, description)], description with {i} for the
    #: axle number; the outputs are ``<key>_w<i>``
    report: list = field(default_factory=lambda: list(AXLE_REPORT_SIGNALS))
    #: evaluate a tabulated contact wheel by wheel with its loaded branches only (``split_contact_functions``);
    #: the single wheelset keeps every branch (its functions as derived since the thesis tables were checked)
    split_wheels: bool = True
    #: the contact outputs of each axle the balances use (``w_symbols``): the planar wheelset's, or a
    #: three-dimensional one's (``tabulated/table_contact.SPATIAL_OUTPUTS``)
    contact_outputs: tuple = CONTACT_OUTPUTS
    #: each wheelset's (flange clearance, two-point band, derailment excursion) for the structure block when the
    #: layout knows them (a contact table's, m); empty: from the profiles
    flanges: list = field(default_factory=list)
    #: a three-dimensional vehicle (``spatial.py``): each axle's contact takes its states, then its rails
    spatial: bool = False

    def group_of(self, axle: int):
        """The contact (this model, or one of its ``extra_groups``) of axle ``axle`` (0-based)."""
        k = self.axle_group[axle] if self.axle_group else 0
        return self if k == 0 else self.extra_groups[k - 1]

    def symbolic_rhs(self) -> list[sp.Expr]:
        """The right-hand side as sympy expressions of (x, u, p): the body balances with each axle's contact
        outputs replaced by its regime-selected contact expressions at the axle's coordinates on its track, what
        the emitted functions compute by calling the contact Function per axle (for tests against the
        symbolic model)."""
        x, V = self.state_symbols, self.param_symbols["V"]
        subs = {}
        for a, idx in enumerate(self.axle_states):
            g = self.group_of(a)
            st = g.contact_state
            tr = self.tracks[a]
            if self.spatial:  # a three-dimensional wheelset: its states (absolute yaw rate), then its rails
                vals = [x[i] for i in idx]
                vals[7] = vals[7] + V * tr.get("curvature")
                on_axle = dict(zip(st.coordinates(), vals + [tr.get("rail_left"), tr.get("rail_right")],
                                   strict=True))
                for k, w in zip(self.contact_outputs, self.w_symbols[a], strict=True):
                    subs[w] = sp.sympify(select(g.contact_conditions, g.contact, k)).xreplace(on_axle)
                continue
            rails = (tr.get("rail_left"), tr.get("rail_right")) if len(idx) == 4 else (x[idx[4]], x[idx[5]])
            on_track = {st.y: x[idx[0]], st.psi: x[idx[1]], st.yd: x[idx[2]],
                        st.psid: x[idx[3]] + V * tr.get("curvature"), st.yr_l: rails[0], st.yr_r: rails[1],
                        st.rest_l: tr.get("rail_left"), st.rest_r: tr.get("rail_right")}
            rates = dict(g.sliding_rates)
            for k, w in zip(CONTACT_OUTPUTS, self.w_symbols[a], strict=True):
                e = sp.sympify(select(g.contact_conditions, g.contact, k))
                subs[w] = e.xreplace(rates).xreplace(on_track) if rates else e.xreplace(on_track)
        return [sp.sympify(e).xreplace(subs) for e in self.body_rhs]

    def track_block(self) -> list[dict]:
        return manifest_block(self.tracks, [s.name for s in self.inputs], self.param_symbols)

    def used_parameters(self) -> list[str]:
        free = set()
        for e in self.body_rhs + [e for _, e in self.extra_outputs]:
            free |= sp.sympify(e).free_symbols
        for g in [self, *self.extra_groups]:
            for r in g.contact.values():
                for k in tuple(self.contact_outputs) + tuple(key for key, _, _ in self.report):
                    free |= sp.sympify(r[k]).free_symbols
        ins = {s.name for s in self.input_symbols}
        names = {n for n, s in self.param_symbols.items() if s in free and n not in ins} | {"V"}
        return registry.ordered(names)


def parameter_symbols() -> dict[str, sp.Symbol]:
    return {n: sp.Symbol(n, real=True) for n in registry.PARAMETERS}


def select(conds, per_regime: dict, key: str):
    pieces = [(per_regime[r][key], c) for r, c in conds]
    if len(pieces) == 1:
        return pieces[0][0]
    return sp.Piecewise(*pieces)
