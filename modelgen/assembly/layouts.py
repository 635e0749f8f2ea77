"""The layouts: a single wheelset, trucks under a fixed or free carbody, a wagon; each assembled from the same
components into one ``SymbolicModel`` (thesis chapters 2, 3 and 4).

A ``Topology`` lists trucks (longitudinal position in the carbody, m, as a multiple of l_s) and the axles of
each truck (position in the frame, as a multiple of b), and whether the carbody is free.  `truck` and
`vehicle` are two such topologies; another number of axles or trucks needs no new equations.

The generated code is compact: the wheel/rail contact of one wheelset is one CasADi Function called once per
axle (nested, not inlined), and the Jacobian is assembled from that Function's own exact Jacobian by the
chain rule, J = dG/dx + dG/dw * blockdiag(dW_i/dq_i) * S_i, where G holds the (cheap) suspension and body
balances and w_i are the contact outputs of axle i.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from railhunt.modelgen import registry
from railhunt.modelgen.assembly.model import (
    CONTACT_OUTPUTS,
    WHEELSET_REPORT,
    ContactGroup,
    Signal,
    StateBook,
    SymbolicModel,
    parameter_symbols,
)
from railhunt.modelgen.assembly.structure import AxleLayout, Tag, thesis_disturbance
from railhunt.modelgen.options import Options
from railhunt.modelgen.physics.bodies import gravity_force
from railhunt.modelgen.physics.contact import (
    REGIMES,
    WheelsetState,
    regime_conditions,
    regime_expressions,
    sliding_layers,
    sliding_rates,
    tabulated_combination,
    tabulated_regime_outputs,
    tabulated_roll,
    tabulated_wheel_terms,
)
from railhunt.modelgen.physics.elements import FIXED, BodyMotion, generalised_forces, primary_suspension
from railhunt.modelgen.physics.profiles import profile_object
from railhunt.modelgen.physics.track import BodyTrack, body_track, unbalanced_force
from railhunt.modelgen.physics.track import signals as track_signals


@dataclass(frozen=True)
class Topology:
    name: str
    description: str
    trucks: tuple[float, ...]          # truck centre x in the carbody, in units of l_s
    axles: tuple[float, ...] = (1.0, -1.0)  # axle x in the truck frame, in units of b (default for every truck)
    carbody_free: bool = False
    #: axle positions per truck when they differ (units of b); empty: ``axles`` for every truck
    truck_axles: tuple[tuple[float, ...], ...] = ()
    #: per-body parameters with their own symbol (``m_f@f2``); every other body uses the model-wide one
    scoped: frozenset[str] = frozenset()
    #: rails that do not move (no rail states; profiles without two-point contact only)
    rigid_track: bool = False
    #: lateral bump stops between each truck frame and the carbody (k_bs beyond the clearance d_bs)
    bump_stops: bool = False
    #: trucks with a bolster and the Coulomb centre plate of eq 3.8 (the thesis's); without, the secondary yaw
    #: spring-damper k_spsi, c_spsi acts between frame and carbody directly (a bolsterless bogie)
    bolster: bool = True
    #: the spec's own suspension elements (``modelgen/physics/elements.py``), on top of the layout's
    elements: tuple = ()
    #: the free carbody's degrees of freedom (a dropped one is held at zero)
    carbody_dofs: tuple = ("lateral", "yaw", "roll")

    def axles_of(self, j: int) -> tuple[float, ...]:
        return self.truck_axles[j] if self.truck_axles else self.axles


TOPOLOGIES = {
    "truck": Topology("truck", "single truck with bolster on a fixed carbody, thesis chapter 3", (0.0,)),
    "vehicle": Topology("vehicle", "full vehicle: two trucks with bolsters and a free carbody, thesis chapter 4",
                        (1.0, -1.0), carbody_free=True),
    "vehicle_consistent": Topology("vehicle_consistent", "full vehicle derived with the consistent option set "
                                   "(reciprocal suspension, mu F_N adhesion, text-form yaw terms)", (1.0, -1.0),
                                   carbody_free=True),
}


def centre_plate_torque(rel_rate, T0, C0, law: str = "coulomb"):
    """Centre-plate torque on the bolster (N m) at the relative yaw rate ``rel_rate`` (rad/s).

    "coulomb": Coulomb-viscous, eq 3.8 (viscous band |rate| < T0/C0, then +-T0).  "tanh": T0 tanh(C0 rate / T0),
    the usual regularisation of a friction law (same slope at zero, same asymptote), smooth for optimisers."""
    if law == "tanh":
        return T0 * sp.tanh(C0 * rel_rate / T0)
    # "coulomb"
    return sp.Piecewise((T0, rel_rate >= T0 / C0), (-T0, rel_rate <= -T0 / C0), (C0 * rel_rate, True))


def _wheelset_states(book: StateBook, i: int, rigid_track: bool = False) -> list[sp.Symbol]:
    """The states of wheelset ``i``: lateral, yaw, their rates, and the rails under it (eq 2.45) unless the track
    is rigid."""
    w = book.body(f"w{i}", "wheelset", f"wheelset {i}")
    q = [book.add(f"y_w{i}", "m", f"wheelset {i} lateral displacement", w, "y"),
         book.add(f"psi_w{i}", "rad", f"wheelset {i} yaw angle", w, "psi"),
         book.add(f"yd_w{i}", "m/s", f"wheelset {i} lateral velocity", w, "y", rate=True),
         book.add(f"psid_w{i}", "rad/s", f"wheelset {i} yaw rate", w, "psi", rate=True)]
    if rigid_track:
        return q
    rails = []
    for side, name in (("L", "left"), ("R", "right")):
        r = book.body(f"rail_{side}{i}", "rail", f"{name} rail under wheelset {i}", wheelset=w, side=name)
        rails.append(book.add(f"y_rail_{side}{i}", "m", f"{name} rail displacement under wheelset {i}", r, "y"))
    return q + rails


def _stiffness_inputs(n: int):
    k_px = [sp.Symbol(f"k_px{i + 1}", real=True) for i in range(n)]
    k_py = [sp.Symbol(f"k_py{i + 1}", real=True) for i in range(n)]
    inputs = ([Signal(f"k_px{i + 1}", "N/m", f"primary longitudinal stiffness per spring, wheelset {i + 1}",
                      Tag(f"w{i + 1}", "k_px")) for i in range(n)]
              + [Signal(f"k_py{i + 1}", "N/m", f"primary lateral stiffness per spring, wheelset {i + 1}",
                        Tag(f"w{i + 1}", "k_py")) for i in range(n)])
    return k_px, k_py, inputs


def _wheelset_balances(xdot: dict, q, w: dict, Fw, Mw, p: dict, opts: Options, track: BodyTrack) -> None:
    """Eqs 2.18-2.21 and 2.36 of one wheelset in an assembly: contact outputs ``w`` plus suspension ``Fw, Mw``,
    and the cant deficiency of ``track`` (``modelgen/physics/track.py``)."""
    y_track = (track.get("rail_left") + track.get("rail_right")) / 2
    grav = gravity_force(p, q[0] - y_track, w["phi"], opts)
    xdot[q[0]] = q[2]
    xdot[q[1]] = q[3]
    xdot[q[2]] = (w["Fy"] + Fw + grav + unbalanced_force(p["m_w"], track, p)) / p["m_w"]
    xdot[q[3]] = (w["Mz"] + Mw) / p["I_wz"]
    if len(q) == 6:  # flexible rails (eq 2.36) about their rest positions; rigid rails stay at them
        xdot[q[4]] = (w["F_rail_L"] - p["k_rail"] * (q[4] - track.get("rail_left"))) / p["c_rail"]
        xdot[q[5]] = (w["F_rail_R"] - p["k_rail"] * (q[5] - track.get("rail_right"))) / p["c_rail"]


#: each wheel's regime (0 tread, 1 two-point, 2 flange) in each of eq 2.44's regimes of the pair: (left, right)
WHEEL_REGIME_CODES = {"tread": (0, 0), "left_two_point": (1, 0), "left_flange": (2, 0), "right_two_point": (0, 1),
                      "right_flange": (0, 2)}


def _shared_contact(p: dict, profile_name, opts: Options):
    """One wheelset's contact (every regime), shared by all axles: (state symbols, expressions, conditions)."""
    st = WheelsetState(*sp.symbols("y_w psi_w yd_w psid_w y_rail_L y_rail_R y_rest_L y_rest_R", real=True))
    profile = profile_object(profile_name)
    contact = regime_expressions(st, p, profile, opts)
    for name, r in contact.items():
        r["regime"] = sp.Integer(REGIMES.index(name))
        r["regime_L"], r["regime_R"] = (sp.Integer(c) for c in WHEEL_REGIME_CODES[name])
        if profile.name == "tabulated":
            r.update(tabulated_regime_outputs(st, profile))
        r["u_L"], r["u_R"] = st.y - st.yr_l, st.yr_r - st.y
        r["YQ_L"] = r["Y_L"] / r["Q_L"]
        r["YQ_R"] = r["Y_R"] / r["Q_R"]
    layers = [layer for _, layer, _ in sliding_layers(st, p, profile, opts, contact["tread"])]
    return (st, contact, regime_conditions(st, p, profile, opts, contact["tread"]),
            {"excursion_conditions": regime_conditions(st, p, profile) if layers else [], "sliding_layers": layers,
             "sliding_rates": sliding_rates(st, p, profile, opts, contact["tread"]),
             "wheel_cases": _wheel_cases(st, p, profile, opts)})


def _wheel_cases(st: WheelsetState, p: dict, profile, opts: Options) -> dict:
    """A tabulated contact wheel by wheel (``modelgen/tabulated/wheel_terms.py``): per wheel its intervals of excursion
    with the terms of their loaded branches; empty for a closed form, or where the patches' adhesion limits need
    the normal-force solve (load-scaled creep coefficients)."""
    if profile.name != "tabulated" or opts.creep_load_scaling:
        return {}
    out = {"roll": tabulated_roll(st, p, profile), "loads": tabulated_combination(st, p, opts)}
    for side in ("left", "right"):
        out[side] = [(lo, hi, tabulated_wheel_terms(side, list(active), st, p, profile, opts))
                     for lo, hi, active in profile.branch_cases(side)]
    return out


def _contact_groups(p: dict, profiles, n_axles: int, opts: Options) -> tuple:
    """(state, contact, conditions, rule) of the first axle's profile as ``_shared_contact`` gives them, and the
    ``extra_groups`` and ``axle_group`` of the others: one contact per distinct profile, shared by its axles.
    ``profiles``: one profile for every axle, or a list with each axle's."""
    profiles = profiles if isinstance(profiles, list) else [profiles] * n_axles
    distinct: list = []
    for prof in profiles:
        if prof not in distinct:
            distinct.append(prof)
    axle_group = [distinct.index(prof) for prof in profiles]
    first = _shared_contact(p, distinct[0], opts)
    extra = []
    for prof in distinct[1:]:
        st, contact, conditions, rule = _shared_contact(p, prof, opts)
        extra.append(ContactGroup(contact, st, conditions, **rule))
    return first, (extra, axle_group if extra else [])


def _track_inputs(tracks: list[BodyTrack]) -> tuple[list[Signal], list[sp.Symbol]]:
    return track_signals(tracks, Signal)


def _wheelset_motions(wheelsets: list, tracks: list[BodyTrack]) -> dict[str, BodyMotion]:
    """The elements' view of each wheelset (``w1``, ...): lateral and yaw, no roll, on its track."""
    zero = sp.Integer(0)
    return {f"w{a + 1}": BodyMotion(q[0], q[1], zero, q[2], q[3], zero, tracks[a].get("lateral"),
                                    tracks[a].get("heading")) for a, q in enumerate(wheelsets)}


def _element_forces(elements, motions: dict[str, BodyMotion], p: dict, opts: Options) -> dict:
    """Generalised forces of a spec's elements on the state coordinates; each element's parameters get their own
    symbols (``k_e@<element>``)."""
    if not elements:
        return {}

    def param(base, el):
        name = registry.scoped(base, el.name)
        if name not in p:
            p[name] = sp.Symbol(f"{base}__{el.name}", real=True)  # a Python identifier for the CasADi printer
        return p[name]

    return generalised_forces(elements, motions, param, centre_plate_torque, opts.centre_plate)


def _mirror(n_states: int, axle_states: list[list[int]]) -> dict:
    """S: every coordinate negated and each wheelset's rails exchanged (MODEL_NOTES.md)."""
    perm, sign = list(range(n_states)), [-1] * n_states
    for idx in axle_states:
        if len(idx) == 6:
            perm[idx[4]], perm[idx[5]] = idx[5], idx[4]
    return {"perm": perm, "sign": sign}


def assemble_single_wheelset(name: str, opts: Options, profile_name="new_wheel", rigid_track: bool = False,
                             track_inputs: bool = True) -> SymbolicModel:
    """A single wheelset on a fixed truck frame (thesis chapter 2), states of eq 2.45: the assembly of one axle
    whose primary suspension (eqs 2.4, 2.5) acts against the frame, which follows the track.

    ``rigid_track``: the rails do not move (their states and eq 2.36 are dropped; the contact sees the rails at
    their rest positions); only for profiles without two-point contact, whose flange contact needs the moving
    rail.  ``track_inputs`` False builds the model without the track inputs (for the equivalence test)."""
    p = parameter_symbols()
    book = StateBook()
    states, syms = book.states, book.symbols

    k_px, k_py, inputs = _stiffness_inputs(1)
    track = body_track("w1", "wheelset 1", 0, "wheelset", moving=False) if track_inputs else \
        BodyTrack("w1", "wheelset 1", sp.Integer(0), {})
    t_sig, t_syms = _track_inputs([track])
    q = _wheelset_states(book, 1, rigid_track)
    w_syms = [sp.Symbol(f"w1_{k}", real=True) for k in CONTACT_OUTPUTS]
    w = dict(zip(CONTACT_OUTPUTS, w_syms, strict=True))
    ws = _wheelset_motions([q], [track])["w1"]
    Qp = primary_suspension(ws, FIXED, k_px[0], p["c_px"], k_py[0], p["c_py"], p["d_p"], 0)
    Fw, Mw = Qp.get(q[0], 0), Qp.get(q[1], 0)
    xdot: dict[sp.Symbol, sp.Expr] = {}
    _wheelset_balances(xdot, q, w, Fw, Mw, p, opts, track)
    (st, contact, conditions, rule), _ = _contact_groups(p, profile_name, 1, opts)
    profile = profile_object(profile_name).name
    # sections 2.3.2.1: y = 6.35 mm, y_dot = 0.01 m/s, psi = 1 mrad (the text's values, MODEL_NOTES.md)
    x0 = list(thesis_disturbance(True)) + [0.0] * (len(syms) - 3)
    description = ("single wheelset on a fixed frame, thesis chapter 2 ("
                   + {"new_wheel": "new wheel with flange", "tabulated": "tabulated wheel/rail contact"}.get(
                       profile, "constant conicity, no flange") + ")")
    return SymbolicModel(
        name=name, description=description, options=opts, states=states, inputs=inputs + t_sig, state_symbols=syms,
        input_symbols=k_px + k_py + t_syms, param_symbols=p, tracks=[track], body_rhs=[xdot[s] for s in syms],
        w_symbols=[w_syms], axle_states=[list(range(len(syms)))], contact=contact, contact_state=st,
        contact_conditions=conditions, **rule, extra_outputs=[], initial_states={"thesis": x0},
        mirror=_mirror(len(syms), [list(range(len(syms)))]), axle_layout=[AxleLayout("w1", None, True)],
        bodies=book.bodies(), kind="wheelset", report=list(WHEELSET_REPORT), split_wheels=False)


def assemble_wagon(name: str, description: str, axles: tuple[float, ...], opts: Options,
                   profile_name="new_wheel", rigid_track: bool = False, elements: tuple = ()) -> SymbolicModel:
    """Wheelsets suspended from the carbody itself (a two-axle wagon without bogies).

    The carbody has lateral and yaw motion; each wheelset's primary suspension (the spring-dampers of eqs
    3.1-3.4 at +-d_p) acts between the wheelset and the carbody at x = x_a l_s, ``axles`` giving x_a (front
    first).  As for a truck frame (eq 3.5), the carbody's weight has a lateral component when the wheelsets it
    rests on roll: -m_c g times their mean roll angle.  Carbody roll is not modelled (there is no secondary
    suspension to carry it)."""
    p = parameter_symbols()
    book = StateBook()
    states, syms = book.states, book.symbols

    n = len(axles)
    k_px, k_py, inputs = _stiffness_inputs(n)
    tracks = [body_track(f"w{a + 1}", f"wheelset {a + 1}", xa * p["l_s"], "wheelset") for a, xa in enumerate(axles)]
    tracks.append(body_track("c", "the carbody", 0, "carbody", moving=False))
    t_sig, t_syms = _track_inputs(tracks)
    wheelsets, axle_states, w_syms = [], [], []
    for a in range(n):
        i = a + 1
        idx0 = len(syms)
        wheelsets.append(_wheelset_states(book, i, rigid_track))
        axle_states.append(list(range(idx0, len(syms))))
        w_syms.append([sp.Symbol(f"w{i}_{k}", real=True) for k in CONTACT_OUTPUTS])
    c = book.body("c", "carbody", "carbody")
    yC = book.add("y_c", "m", "carbody lateral displacement", c, "y")
    psiC = book.add("psi_c", "rad", "carbody yaw angle", c, "psi")
    ydC = book.add("yd_c", "m/s", "carbody lateral velocity", c, "y", rate=True)
    psidC = book.add("psid_c", "rad/s", "carbody yaw rate", c, "psi", rate=True)
    motions = _wheelset_motions(wheelsets, tracks)
    motions["c"] = BodyMotion(yC, psiC, sp.Integer(0), ydC, psidC, sp.Integer(0))
    Q = _element_forces(elements, motions, p, opts)
    xdot: dict[sp.Symbol, sp.Expr] = {}
    forces: dict[str, sp.Expr] = {}
    F_c = M_c = 0
    phis = []
    for a, xa in enumerate(axles):
        q = wheelsets[a]
        i = a + 1
        w = dict(zip(CONTACT_OUTPUTS, w_syms[a], strict=True))
        Qp = primary_suspension(motions[f"w{i}"], motions["c"], k_px[a], p["c_px"], k_py[a], p["c_py"], p["d_p"],
                                xa * p["l_s"])
        Fw, Mw, Fc, Mc = (Qp.get(s, 0) for s in (q[0], q[1], yC, psiC))
        forces[f"F_SUSPYW{i}"], forces[f"M_SUSPZW{i}"] = Fw, Mw
        F_c += Fc
        M_c += Mc
        _wheelset_balances(xdot, q, w, Fw + Q.get(q[0], 0), Mw + Q.get(q[1], 0), p, opts, tracks[a])
        phis.append(w["phi"])
    forces["F_SUSPYC"], forces["M_SUSPZC"] = F_c, M_c
    xdot[yC] = ydC
    xdot[psiC] = psidC
    xdot[ydC] = (-p["m_c"] * p["g"] * sum(phis) / n + F_c + Q.get(yC, 0) + unbalanced_force(p["m_c"], tracks[-1], p)
                 ) / p["m_c"]
    xdot[psidC] = (M_c + Q.get(psiC, 0)) / p["I_cz"]
    (st, contact, conditions, rule), (extra_groups, axle_group) = _contact_groups(p, profile_name, n, opts)
    x0 = [0.0] * len(syms)
    for a, idx in enumerate(axle_states):  # the thesis's disturbance on the leading axle, 3 mm on the others
        x0[idx[0]], x0[idx[1]], x0[idx[2]] = thesis_disturbance(a == 0)
    layout = [AxleLayout(f"w{a + 1}", "c", a == 0) for a in range(n)]
    return SymbolicModel(
        name=name, description=description, options=opts, states=states, inputs=inputs + t_sig, state_symbols=syms,
        input_symbols=k_px + k_py + t_syms, param_symbols=p, tracks=tracks, body_rhs=[xdot[s] for s in syms],
        w_symbols=w_syms,
        axle_states=axle_states, contact=contact, contact_state=st, contact_conditions=conditions, **rule,
        extra_groups=extra_groups, axle_group=axle_group,
        extra_outputs=[], forces=forces, initial_states={"thesis": x0}, mirror=_mirror(len(syms), axle_states),
        axle_layout=layout, bodies=book.bodies(), kind="vehicle")


class _ScopedParameters:
    """Parameter ``base`` of ``body``: its own symbol where the spec gives one (``topo.scoped``), else the
    model-wide one; a body's own symbol is added to ``p`` the first time it is asked for."""

    def __init__(self, p: dict, scoped: frozenset):
        self.p, self.scoped = p, scoped

    def __call__(self, base: str, body: str) -> sp.Symbol:
        name = registry.scoped(base, body)
        if name not in self.scoped:
            return self.p[base]
        if name not in self.p:
            self.p[name] = sp.Symbol(f"{base}__{body}", real=True)  # a Python identifier for the CasADi printer
        return self.p[name]


def _truck_tracks(topo: Topology, p: dict, pb: _ScopedParameters) -> list[BodyTrack]:
    """The track inputs of every wheelset (in axle order), every truck frame and the free carbody."""
    tracks = []
    for j, xt in enumerate(topo.trucks):
        for xa in topo.axles_of(j):
            n_w = len(tracks) + 1
            tracks.append(body_track(f"w{n_w}", f"wheelset {n_w}", xt * p["l_s"] + xa * pb("b", f"f{j + 1}"),
                                     "wheelset"))
    for j, xt in enumerate(topo.trucks):
        tracks.append(body_track(f"f{j + 1}", f"truck frame {j + 1}", xt * p["l_s"], "truck_frame", moving=xt != 0))
    if topo.carbody_free:
        tracks.append(body_track("c", "the carbody", 0, "carbody", moving=False))
    return tracks


def _truck_states(book: StateBook, topo: Topology):
    """The states of ``topo`` in the thesis's order (each truck's wheelsets, its frame and bolster; then the free
    carbody): (wheelsets' coordinates, frames, bolsters' (yaw, rate), each axle's state indices, each axle's contact
    output symbols, the carbody's motion)."""
    syms = book.symbols
    wheelsets, frames, bolsters, axle_states, w_syms = [], [], [], [], []
    axle = 0
    for j, _xt in enumerate(topo.trucks):
        tag = str(j + 1) if len(topo.trucks) > 1 else ""
        for _ in topo.axles_of(j):
            i = axle + 1
            idx0 = len(syms)
            wheelsets.append(_wheelset_states(book, i, topo.rigid_track))
            axle_states.append(list(range(idx0, len(syms))))
            w_syms.append([sp.Symbol(f"w{i}_{k}", real=True) for k in CONTACT_OUTPUTS])
            axle += 1
        f = book.body(f"f{j + 1}", "truck_frame", f"truck frame {j + 1}")
        yF = book.add(f"y_f{tag}", "m", f"truck frame {tag} lateral displacement (bolster moves with it)", f, "y")
        psiF = book.add(f"psi_f{tag}", "rad", f"truck frame {tag} yaw angle", f, "psi")
        ydF = book.add(f"yd_f{tag}", "m/s", f"truck frame {tag} lateral velocity", f, "y", rate=True)
        psidF = book.add(f"psid_f{tag}", "rad/s", f"truck frame {tag} yaw rate", f, "psi", rate=True)
        if topo.bolster:
            b = book.body(f"b{j + 1}", "bolster", f"bolster {j + 1}")
            psiB = book.add(f"psi_b{tag}", "rad", f"bolster {tag} yaw angle", b, "psi")
            psidB = book.add(f"psid_b{tag}", "rad/s", f"bolster {tag} yaw rate", b, "psi", rate=True)
        else:  # the secondary yaw connection sees the frame itself
            psiB, psidB = psiF, psidF
        frames.append(BodyMotion(yF, psiF, sp.Integer(0), ydF, psidF, sp.Integer(0)))
        bolsters.append((psiB, psidB))
    car = FIXED
    if topo.carbody_free:
        has = topo.carbody_dofs
        zero = sp.Integer(0)
        c = book.body("c", "carbody", "carbody")
        yC = book.add("y_c", "m", "carbody lateral displacement", c, "y") if "lateral" in has else zero
        psiC = book.add("psi_c", "rad", "carbody yaw angle", c, "psi") if "yaw" in has else zero
        phiC = book.add("phi_c", "rad", "carbody roll angle", c, "phi") if "roll" in has else zero
        ydC = book.add("yd_c", "m/s", "carbody lateral velocity", c, "y", rate=True) if "lateral" in has else zero
        psidC = book.add("psid_c", "rad/s", "carbody yaw rate", c, "psi", rate=True) if "yaw" in has else zero
        phidC = book.add("phid_c", "rad/s", "carbody roll rate", c, "phi", rate=True) if "roll" in has else zero
        car = BodyMotion(yC, psiC, phiC, ydC, psidC, phidC)
    return wheelsets, frames, bolsters, axle_states, w_syms, car


def assemble(topo: Topology, opts: Options, profile_name="new_wheel") -> SymbolicModel:
    """Trucks under a fixed or free carbody (thesis chapters 3 and 4): the states and track of ``topo``, the
    primary suspension by virtual work, the secondary suspension with the thesis's non-reciprocal terms unless
    ``opts.reciprocal_suspension``, the centre plates (eq 3.8), bump stops and the spec's elements."""
    p = parameter_symbols()
    pb = _ScopedParameters(p, topo.scoped)
    book = StateBook()
    states, syms = book.states, book.symbols
    n_axles = sum(len(topo.axles_of(j)) for j in range(len(topo.trucks)))
    k_px, k_py, inputs = _stiffness_inputs(n_axles)
    tracks = _truck_tracks(topo, p, pb)
    t_sig, t_syms = _track_inputs(tracks)
    frame_track = tracks[n_axles: n_axles + len(topo.trucks)]
    wheelsets, frames, bolsters, axle_states, w_syms, car = _truck_states(book, topo)
    motions = _wheelset_motions(wheelsets, tracks)
    motions["c"] = car
    for j, fr in enumerate(frames):
        ft = frame_track[j]
        motions[f"f{j + 1}"] = BodyMotion(fr.y, fr.psi, sp.Integer(0), fr.yd, fr.psid, sp.Integer(0),
                                          ft.get("lateral"), ft.get("heading"))
        if topo.bolster:
            motions[f"b{j + 1}"] = BodyMotion(fr.y, bolsters[j][0], sp.Integer(0), fr.yd, bolsters[j][1],
                                              sp.Integer(0), ft.get("lateral"), ft.get("heading"))
    Q = _element_forces(topo.elements, motions, p, opts)

    xdot: dict[sp.Symbol, sp.Expr] = {}
    forces: dict[str, sp.Expr] = {}
    car_F = car_Mz = car_Mx = 0
    axle = 0
    for j, xt in enumerate(topo.trucks):
        fr = frames[j]
        psiB, psidB = bolsters[j]
        ft = frame_track[j]
        F_f = M_f = 0
        phis = []
        fb = f"f{j + 1}"
        for xa in topo.axles_of(j):
            q = wheelsets[axle]
            i = axle + 1
            wb = f"w{i}"
            w = dict(zip(CONTACT_OUTPUTS, w_syms[axle], strict=True))
            Qp = primary_suspension(motions[wb], motions[fb], k_px[axle], pb("c_px", wb), k_py[axle], pb("c_py", wb),
                                    pb("d_p", wb), xa * pb("b", fb))
            Fw, Mw, Ff, Mf = (Qp.get(s, 0) for s in (q[0], q[1], fr.y, fr.psi))
            forces[f"F_SUSPYW{i}"], forces[f"M_SUSPZW{i}"] = Fw, Mw
            F_f += Ff
            M_f += Mf
            _wheelset_balances(xdot, q, w, Fw + Q.get(q[0], 0), Mw + Q.get(q[1], 0), p, opts, tracks[axle])
            phis.append(w["phi"])
            axle += 1
        # secondary lateral: frame centre <-> carbody point (x_t l_s, 0, -h_cs), two springs/dampers
        X = xt * p["l_s"]
        car_pt_y = car.y + X * car.psi + p["h_cs"] * car.phi
        car_pt_v = car.yd + X * car.psid + p["h_cs"] * car.phid
        f_on_car = 2 * pb("k_sy", fb) * (fr.y + ft.get("lateral") - car_pt_y) + 2 * pb("c_sy", fb) * (fr.yd - car_pt_v)
        if opts.reciprocal_suspension:
            f_on_frame = -f_on_car
            f_car_lat, f_car_yaw = f_on_car, f_on_car
        else:
            # thesis eqs 4.1/4.3 drop the carbody roll on the frame side; 4.8/4.9 drop the carbody yaw and
            # 4.10/4.11 the carbody lateral and roll motion on the carbody side.
            f_on_frame = (-f_on_car).subs({car.phi: 0, car.phid: 0})
            f_car_lat = f_on_car.subs({car.psi: 0, car.psid: 0})
            f_car_yaw = f_on_car.subs({car.y: 0, car.yd: 0, car.phi: 0, car.phid: 0})
        T = (centre_plate_torque(fr.psid - psidB, pb("T_0", fb), pb("C_0", fb), opts.centre_plate) if topo.bolster
             else sp.Integer(0))
        forces[f"T_COUL{j + 1}"] = T
        if topo.bump_stops:
            # a dead band of +-d_bs in the frame's lateral motion relative to the carbody, then k_bs: equal and
            # opposite on frame and carbody (applied at the secondary's attachment point)
            rel = fr.y + ft.get("lateral") - car_pt_y
            k_bs, d_bs = pb("k_bs", fb), pb("d_bs", fb)
            f_bs = sp.Piecewise((k_bs * (rel - d_bs), rel > d_bs), (k_bs * (rel + d_bs), rel < -d_bs), (0, True))
            forces[f"F_BUMP{j + 1}"] = f_bs
            f_on_frame = f_on_frame - f_bs
            f_car_lat = f_car_lat + f_bs
            f_car_yaw = f_car_yaw + f_bs
        F_frame = sp.expand(F_f + f_on_frame)
        k_spsi, c_spsi = pb("k_spsi", fb), pb("c_spsi", fb)
        psiB_abs = psiB + ft.get("heading")  # the bolster's yaw counts from the track at its truck
        M_bolster = -k_spsi * (psiB_abs - car.psi) - c_spsi * (psidB - car.psid) + T
        M_frame = sp.expand(M_f) - T if topo.bolster else sp.expand(M_f + M_bolster)
        forces[f"F_SUSPYF{j + 1}"], forces[f"M_SUSPZF{j + 1}"] = F_frame, M_frame
        forces[f"M_SUSPZB{j + 1}"] = M_bolster
        mfb = pb("m_f", fb) + pb("m_b", fb) if topo.bolster else pb("m_f", fb)
        xdot[fr.y] = fr.yd
        xdot[fr.psi] = fr.psid
        xdot[fr.yd] = (-mfb * p["g"] * sum(phis) / len(phis) + F_frame + Q.get(fr.y, 0)
                       + unbalanced_force(mfb, ft, p)) / mfb
        xdot[fr.psid] = (M_frame + Q.get(fr.psi, 0)) / pb("I_fz", fb)
        if topo.bolster:
            xdot[psiB] = psidB
            bolster_moment = M_frame if opts.truck_bolster_moment == "frame" else M_bolster
            xdot[psidB] = (bolster_moment + Q.get(psiB, 0)) / pb("I_bz", fb)
        # carbody side
        Fc = sp.expand(f_car_lat)
        Mzc = sp.expand(X * f_car_yaw + k_spsi * (psiB_abs - car.psi) + c_spsi * (psidB - car.psid))
        Mxc = sp.expand(p["h_cs"] * Fc - 2 * p["k_sz"] * p["d_s"] ** 2 * car.phi - 2 * p["c_sz"] * p["d_s"] ** 2
                        * car.phid)
        forces[f"F_SUSPYC{j + 1}"], forces[f"M_SUSPZC{j + 1}"], forces[f"M_SUSPXC{j + 1}"] = Fc, Mzc, Mxc
        car_F += Fc
        car_Mz += Mzc
        car_Mx += Mxc
    if topo.carbody_free:  # (a dropped degree of freedom's balance is left out: it is held at zero)
        xdot[car.y] = car.yd
        xdot[car.psi] = car.psid
        xdot[car.phi] = car.phid
        xdot[car.yd] = (-p["m_c"] * p["g"] * car.phi + car_F + Q.get(car.y, 0)
                        + unbalanced_force(p["m_c"], tracks[-1], p)) / p["m_c"]
        xdot[car.psid] = (car_Mz + Q.get(car.psi, 0)) / p["I_cz"]
        xdot[car.phid] = (car_Mx + Q.get(car.phi, 0)) / p["I_cx"]

    body_rhs = [xdot[s] for s in syms]
    (st, contact, conditions, rule), (extra_groups, axle_group) = _contact_groups(p, profile_name, n_axles, opts)
    extra = [(Signal(f"T_coul{j + 1}", "N m", f"centre-plate torque on bolster {j + 1} (eq 3.8)"),
              forces[f"T_COUL{j + 1}"]) for j in range(len(topo.trucks))] if topo.bolster else []

    layout = []
    for j, _xt in enumerate(topo.trucks):
        for k, _xa in enumerate(topo.axles_of(j)):
            layout.append(AxleLayout(f"w{len(layout) + 1}", f"f{j + 1}", k == 0))
    layout_lead = [ax.leading for ax in layout]
    x0 = [0.0] * len(syms)
    # sections 3.3.1 / 4.3.1: leading wheelset of each truck 6.35 mm, 0.01 m/s, 1 mrad; trailing 3 mm, 0.01, 1 mrad
    for a, idx in enumerate(axle_states):
        x0[idx[0]], x0[idx[1]], x0[idx[2]] = thesis_disturbance(layout_lead[a])
    return SymbolicModel(
        name=topo.name, description=topo.description, options=opts, states=states, inputs=inputs + t_sig,
        state_symbols=syms, input_symbols=k_px + k_py + t_syms, param_symbols=p, body_rhs=body_rhs, w_symbols=w_syms,
        tracks=tracks,
        axle_states=axle_states, contact=contact, contact_state=st, contact_conditions=conditions, **rule,
        extra_groups=extra_groups, axle_group=axle_group, extra_outputs=extra, forces=forces,
        initial_states={"thesis": x0}, mirror=_mirror(len(syms), axle_states),
        axle_layout=layout, bodies=book.bodies(),
        kind="vehicle" if topo.carbody_free else "truck",
    )
