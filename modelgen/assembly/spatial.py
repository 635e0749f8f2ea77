"""The three-dimensional layout (``layout = "spatial"``): rigid bodies with any subset of lateral y, vertical z,
roll phi, pitch chi and yaw psi (wheelsets: y, z, phi, psi and the spin perturbation beta), suspension elements
between attachment points (``physics/elements.py``), the static preloads of the vertical springs, and wheelsets
on a contact table (``tabulated/table_contact.py``).  docs/model.md, "Three-dimensional vehicles".

Balances (small angles, track-following frame, coordinates measured from the loaded equilibrium): for every
body and freedom, m q'' = Q (y, z) or I q'' = Q (phi, chi, psi) with Q the elements' generalised forces by virtual
work, gravity -m g on z, and on a wheelset its contact.  The spinning wheelset's angular momentum
H = I_wx phi' e_x + I_wz psi' e_z + I_wy Omega (-psi, 1, phi) (spin Omega = V/r_c + beta about the yawed and
rolled axle) gives, with dH/dt = M to first order,

    I_wx phi'' = M_x + I_wy Omega psi',    I_wz psi'' = M_z - I_wy Omega phi',    I_wy beta' = M . axle.

Preloads: each vertical spring carries a constant force F0 at zero deflection such that the vehicle at rest with
every coordinate zero is in equilibrium.  The F0 and the wheels' vertical loads are the least-squares
(minimum-norm) solution of the bodies' vertical, roll and pitch balances at rest (of every body, whether or not the
model gives it those freedoms: a body held vertically still hands its weight on), linear in the masses times g:
unique for a statically determinate vehicle (the Cooperrider car: each secondary spring m_c g / 4, each
primary (m_c + 2 m_f) g / 8); for an indeterminate one the minimum-norm share.  A body the balances cannot hold
(no element carries it in some vertical freedom) is named.  The wheelsets' heights follow from their contact
(the table's load N0 at the centre; the runtime's equilibrium absorbs the difference, micrometres).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import sympy as sp

from railhunt.modelgen import registry
from railhunt.modelgen.assembly.model import Signal, StateBook, SymbolicModel, parameter_symbols
from railhunt.modelgen.assembly.spatial_spec import MASS_PARAMETERS, SpatialSpec, SpatialSpecError
from railhunt.modelgen.assembly.structure import AxleLayout, Tag, thesis_disturbance
from railhunt.modelgen.options import Options
from railhunt.modelgen.physics.elements import FIXED, SERIES, BodyMotion, element_stretch, generalised_forces
from railhunt.modelgen.physics.track import body_track, unbalanced_force
from railhunt.modelgen.physics.track import signals as track_signals
from railhunt.modelgen.tabulated import table_contact
from railhunt.modelgen.tabulated.table_contact import SPATIAL_OUTPUTS, SPATIAL_REPORT, SpatialWheelset
from railhunt.solvers.wheelrail import contact_table

#: freedom -> (unit, rate unit, what, what its rate is, which inertia: index into MASS_PARAMETERS' (m, I_x, I_y,
#: I_z))
FREEDOM_INFO = {"y": ("m", "m/s", "lateral displacement", "lateral velocity", 0),
                "z": ("m", "m/s", "vertical displacement", "vertical velocity", 0),
                "phi": ("rad", "rad/s", "roll angle", "roll rate", 1),
                "chi": ("rad", "rad/s", "pitch angle", "pitch rate", 2),
                "psi": ("rad", "rad/s", "yaw angle", "yaw rate", 3)}
#: the freedoms whose balances the preloads and wheel loads must satisfy at rest
VERTICAL = ("z", "phi", "chi")
#: the state order of a wheelset: its contact Function's coordinates (``SpatialWheelset``)
WHEELSET_ORDER = ("y", "z", "phi", "psi")
#: a static imbalance above this share of the vehicle's weight means the balances cannot hold a body
STATIC_TOL = 1e-9

def _states(spec: SpatialSpec, book: StateBook) -> tuple[dict, dict, dict]:
    """Create the states (each wheelset contiguous in its contact's order, then the other bodies) and return
    each body's ``BodyMotion`` (on its track: the track's lateral offset and heading at it), per wheelset its
    ``SpatialWheelset`` of state symbols and rails, and each body's track inputs (``physics/track.py``; the
    carbody, or else the ground, is the reference frame)."""
    motions, wheelsets, tracks = {"ground": FIXED}, {}, {}
    reference = next((b.name for b in spec.bodies if b.kind == "carbody"), None)
    label = {"wheelset": "wheelset", "truck_frame": "truck frame", "carbody": "carbody"}
    ordered = spec.wheelsets() + [b for b in spec.bodies if b.kind == "truck_frame"] + [
        b for b in spec.bodies if b.kind == "carbody"]
    for b in ordered:
        book.body(b.name, b.kind, f"{label[b.kind]} {b.name}")
        free = [f for f in (WHEELSET_ORDER if b.kind == "wheelset" else b.freedoms) if f in b.freedoms]
        coords, rates = {}, {}
        for f in free:
            unit, _, what, _, _ = FREEDOM_INFO[f]
            coords[f] = book.add(f"{f}_{b.name}", unit, f"{label[b.kind]} {b.name} {what}", b.name, f)
        for f in free:
            _, unit, _, what, _ = FREEDOM_INFO[f]
            rates[f] = book.add(f"{f}d_{b.name}", unit, f"{label[b.kind]} {b.name} {what}", b.name, f, rate=True)
        beta = sp.Integer(0)
        if "beta" in b.freedoms:
            beta = book.add(f"beta_{b.name}", "rad/s", f"{label[b.kind]} {b.name} spin perturbation (spin V/r_c + "
                                                        f"beta)", b.name, "beta", rate=True)
        zero = sp.Integer(0)
        tr = tracks[b.name] = body_track(b.name, f"{label[b.kind]} {b.name}", sp.Float(b.at[0], 15), b.kind,
                                         moving=b.name != reference)
        motions[b.name] = BodyMotion(coords.get("y", zero), coords.get("psi", zero), coords.get("phi", zero),
                                     rates.get("y", zero), rates.get("psi", zero), rates.get("phi", zero),
                                     tr.get("lateral"), tr.get("heading"), z=coords.get("z", zero),
                                     chi=coords.get("chi", zero), zd=rates.get("z", zero), chid=rates.get("chi", zero))
        if b.kind == "wheelset":
            wheelsets[b.name] = SpatialWheelset(coords["y"], coords["z"], coords["phi"], coords["psi"], rates["y"],
                                                rates["z"], rates["phi"], rates["psi"], beta,
                                                tr.get("rail_left"), tr.get("rail_right"))
    return motions, wheelsets, tracks


class _Parameters:
    """The symbols of a spatial model's parameters: the registry's, each element's own (``k_e@<name>``) and the
    primary stiffnesses k_px, k_py of each wheelset as its inputs (the semi-active laws' handle)."""

    def __init__(self, spec: SpatialSpec):
        self.p = parameter_symbols()
        self.inputs: dict[tuple[str, str], sp.Symbol] = {}  # (k_px or k_py, wheelset) -> its input
        self.signals: list[Signal] = []
        index = {w.name: i + 1 for i, w in enumerate(spec.wheelsets())}
        for base in registry.INPUTS:
            for w in spec.wheelsets():
                name = f"{base}{index[w.name]}"
                if any(e.parameter("k_e") == base and w.name in e.bodies for e in spec.elements):
                    self.inputs[(base, w.name)] = sp.Symbol(name, real=True)
                    self.signals.append(Signal(name, "N/m", f"{registry.get(base).meaning}, wheelset "
                                                            f"{index[w.name]}", Tag(w.name, base)))

    def __call__(self, base: str, el):
        # a spatial element names every parameter it has (its own ones as k_e@<name>, spatial_spec.py)
        if not _given(el, base):
            return sp.Integer(0)
        name = el.parameter(base)
        for w in el.bodies:
            if (name, w) in self.inputs:
                return self.inputs[(name, w)]
        # (a Python identifier for the CasADi printer, as the planar layouts' scoped parameters)
        return self.p.setdefault(name, sp.Symbol(name.replace("@", "__"), real=True))


def _given(el, base: str) -> bool:
    return base in dict(el.parameters)


def _static_loads(spec: SpatialSpec, table: contact_table.ContactTable, p: dict) -> tuple[dict, dict]:
    """({element name: preload F0 (sympy, N)}, {(wheelset, side): static vertical wheel load (sympy, N)}) from
    the balances at rest (module docstring)."""
    preloaded = [e for e in spec.elements if e.kind == "spring_damper" and e.axis == "z" and _given(e, "k_e")]
    a0 = float(np.interp(0.0, table.y_m, table.a_w_m))
    # every body's balances, whether or not it has the freedom: a body held vertically still hands its weight on
    # (the preloads are those of the vehicle with every vertical freedom; the planar limit keeps them)
    rows = [(b, f) for b in spec.bodies for f in VERTICAL if not (b.kind == "wheelset" and f == "chi")]
    wheels = [(w.name, s) for w in spec.wheelsets() for s in ("left", "right")]
    masses = sorted({MASS_PARAMETERS[b.kind][0] for b in spec.bodies})
    A = np.zeros((len(rows), len(preloaded) + len(wheels)))
    B = np.zeros((len(rows), len(masses)))
    for r, (b, f) in enumerate(rows):
        for j, e in enumerate(preloaded):
            for end, sign in ((0, 1.0), (1, -1.0)):
                if e.bodies[end] == b.name:
                    x, y, _ = e.points[end]
                    A[r, j] += sign * {"z": 1.0, "phi": y, "chi": -x}[f]
        for k, (w, s) in enumerate(wheels):
            if w == b.name:
                A[r, len(preloaded) + k] = {"z": 1.0, "phi": a0 if s == "left" else -a0, "chi": 0.0}[f]
        if f == "z":
            B[r, masses.index(MASS_PARAMETERS[b.kind][0])] = 1.0
    P = np.linalg.lstsq(A, B, rcond=None)[0] if A.size else np.zeros((0, len(masses)))
    weight = {m: registry.default(m, {}) for m in masses}
    res = (A @ P - B) @ np.array([weight[m] for m in masses])
    total = sum(weight[MASS_PARAMETERS[b.kind][0]] for b in spec.bodies)
    if res.size and np.max(np.abs(res)) > STATIC_TOL * total:
        b, f = rows[int(np.argmax(np.abs(res)))]
        raise SpatialSpecError(f"{b.name}: the vehicle has no static equilibrium: body {b.name} sinks in {f} (no "
                               f"vertical spring carries it there; give it a z element to another body or drop "
                               f"the freedom)")
    g = p["g"]

    def share(c: float):
        # the least-squares shares of a determinate vehicle are simple fractions (1/4, 1/8): exact where they are
        f = Fraction(c).limit_denominator(10_000)
        return sp.Rational(f.numerator, f.denominator) if abs(float(f) - c) < 1e-12 else sp.Float(c, 17)

    def load(row):
        return g * sum(share(c) * p[m] for c, m in zip(row, masses, strict=True) if abs(c) > 1e-15)

    preload = {e.name: load(P[j]) for j, e in enumerate(preloaded)}
    wheel = {wk: load(P[len(preloaded) + k]) for k, wk in enumerate(wheels)}
    return preload, wheel


def _balances(spec: SpatialSpec, motions: dict, wheelsets: dict, tracks: dict, Q: dict, w: dict, p: dict,
              r_c: float) -> dict:
    """{state: its rate} of every body (module docstring); ``w[wheelset]``: its contact output symbols.  The cant
    deficiency -m (V^2 / R - g phi_t) acts laterally on every body (``physics/track.py``); a wheelset's
    gyroscopic roll moment takes its absolute yaw rate psi' + V / R."""
    xdot = {}
    for b in spec.bodies:
        m = motions[b.name]
        inertia = [p[n] for n in MASS_PARAMETERS[b.kind]]
        coord = {"y": (m.y, m.yd), "z": (m.z, m.zd), "phi": (m.phi, m.phid), "chi": (m.chi, m.chid),
                 "psi": (m.psi, m.psid)}
        force = {f: Q.get(coord[f][0], 0) for f in coord}
        force["z"] = force["z"] - inertia[0] * p["g"]
        force["y"] = force["y"] + unbalanced_force(inertia[0], tracks[b.name], p)
        if b.kind == "wheelset":
            st, c = wheelsets[b.name], w[b.name]
            omega = p["V"] / sp.Float(r_c) + st.beta
            force["y"] += c["Fy"]
            force["z"] += c["Fz"]
            force["phi"] += c["Mx"] + p["I_wy"] * omega * (st.psid + p["V"] * tracks[b.name].get("curvature"))
            force["psi"] += c["Mz"] - p["I_wy"] * omega * st.phid
            if isinstance(st.beta, sp.Symbol):
                xdot[st.beta] = c["M_axle"] / p["I_wy"]
        for f in b.freedoms:
            if f == "beta":
                continue
            q, qd = coord[f]
            xdot[q] = qd
            xdot[qd] = force[f] / inertia[FREEDOM_INFO[f][4]]
    return xdot


def _series_states(spec: SpatialSpec, book: StateBook) -> dict:
    """The damper extension state (m) of each series spring-damper, on a body of kind "element" of its own."""
    out = {}
    for el in spec.elements:
        if el.kind == SERIES:
            book.body(el.name, "element", f"series spring-damper {el.name}")
            out[el.name] = book.add(f"e_{el.name}", "m", f"extension of the damper of series spring-damper "
                                                         f"{el.name} (along {el.axis})", el.name, "e")
    return out


def _mirror(spec: SpatialSpec, book: StateBook, series: dict) -> dict:
    """S: lateral, roll and yaw coordinates and their rates negated (bounce, pitch and spin kept); a series
    spring-damper's extension goes to its mirror twin's (points at -y), negated along y."""
    states = book.states
    index = {s.name: i for i, s in enumerate(states)}
    perm = list(range(len(states)))
    sign = [1 if s.tag.what in ("z", "chi", "beta") else -1 for s in states]
    for el in spec.elements:
        if el.kind != SERIES:
            continue
        twin = next((o for o in spec.elements if o.kind == SERIES and o.bodies == el.bodies and o.axis == el.axis
                     and all(np.allclose(a, (b[0], -b[1], b[2])) for a, b in zip(o.points, el.points, strict=True))),
                    el)
        i = index[series[el.name].name]
        perm[i] = index[series[twin.name].name]
        sign[i] = -1 if el.axis == "y" else 1
    return {"perm": perm, "sign": sign}


def assemble_spatial(name: str, description: str, spec: SpatialSpec, opts: Options) -> SymbolicModel:
    """The symbolic model of a three-dimensional vehicle."""
    table = contact_table.read(spec.table)
    geo = table_contact.geometry(table)
    book = StateBook()
    motions, wheelsets, tracks = _states(spec, book)
    params = _Parameters(spec)
    p = params.p
    preload, wheel_loads = _static_loads(spec, table, p)
    series = _series_states(spec, book)
    Q = generalised_forces(spec.elements, motions, params, None, "", preload=lambda e: preload.get(e.name),
                           rise=opts.preload_geometry == "second_order", internal=lambda e: series[e.name])
    spins = {isinstance(ws.beta, sp.Symbol) for ws in wheelsets.values()}
    if len(spins) > 1:
        raise SpatialSpecError(f"{name}: give every wheelset the spin freedom beta, or none (they share one "
                               f"contact)")
    st = SpatialWheelset.symbols(spin=spins.pop())
    contact = table_contact.spatial_contact(st, p, table, opts)
    w_syms = {wn: {k: sp.Symbol(f"w{i + 1}_{k}", real=True) for k in SPATIAL_OUTPUTS}
              for i, wn in enumerate(wheelsets)}
    xdot = _balances(spec, motions, wheelsets, tracks, Q, w_syms, p, geo.r_c)
    for el in spec.elements:
        if el.kind == SERIES:  # the damper carries the spring's force: c e' = k (s - e)
            xdot[series[el.name]] = params("k_e", el) * (element_stretch(el, motions)[0] - series[el.name]) / params(
                "c_e", el)
    syms = book.symbols
    index = {s: i for i, s in enumerate(syms)}
    axle_states = [[index[s] for s in ws.states()] for ws in wheelsets.values()]
    track_list = [tracks[wn] for wn in wheelsets] + [tracks[b.name] for b in spec.bodies if b.kind != "wheelset"]
    t_sig, t_syms = track_signals(track_list, Signal)
    layout = []
    for wn in wheelsets:
        body = spec.body(wn)
        mates = [b for b in spec.wheelsets() if b.truck == body.truck]
        layout.append(AxleLayout(wn, None if body.truck == "ground" else body.truck,
                                 body.at[0] == max(b.at[0] for b in mates)))
    x0 = [0.0] * len(syms)
    for ax, idx in zip(layout, axle_states, strict=True):  # (idx: y, z, phi, psi, yd, ...)
        x0[idx[0]], x0[idx[3]], x0[idx[4]] = thesis_disturbance(ax.leading)
    mirror = _mirror(spec, book, series)
    statics = [(Signal(f"Q0_{wn}_{side[0].upper()}", "N", f"static vertical load of the {side} wheel of "
                       f"{wn} at rest (the balances' share of the weight)"), load)
               for (wn, side), load in wheel_loads.items()]
    statics += [(Signal(f"F0_{en}", "N", f"preload of vertical spring {en} at rest (on its first body, up)"), f0)
                for en, f0 in preload.items()]
    return SymbolicModel(
        name=name, description=description, options=opts, states=book.states, inputs=params.signals + t_sig,
        state_symbols=syms, input_symbols=list(params.inputs.values()) + t_syms, param_symbols=p,
        body_rhs=[xdot[s] for s in syms], w_symbols=[list(w_syms[wn].values()) for wn in wheelsets],
        axle_states=axle_states, contact={"tread": contact}, contact_state=st,
        contact_conditions=[("tread", sp.true)], extra_outputs=statics, forces={},
        initial_states={"thesis": x0}, mirror=mirror,
        axle_layout=layout, bodies=book.bodies(), kind="vehicle", tracks=track_list, spatial=True,
        report=list(SPATIAL_REPORT), split_wheels=False, contact_outputs=SPATIAL_OUTPUTS,
        flanges=[(geo.flange_clearance, None, geo.end)] * len(wheelsets))
