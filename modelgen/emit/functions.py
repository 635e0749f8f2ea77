"""CasADi functions of a symbolic model: one wheelset contact Function per profile, called once per axle
(nested, not inlined), the body balances in SX, and the Jacobians assembled by the chain rule,
J = dG/dx + dG/dw * blockdiag(dW_i/dq_i) * S_i.
"""

from __future__ import annotations

import casadi as ca
import sympy as sp

from railhunt.modelgen.assembly.model import CONTACT_OUTPUTS, Signal, SymbolicModel, select
from railhunt.modelgen.assembly.structure import Tag
from railhunt.modelgen.physics.contact import (
    RATE_SYMBOLS,
    tread_excursion_rates,
)
from railhunt.modelgen.tabulated.spline_jets import SplineCalls
from railhunt.modelgen.tabulated.wheel_terms import split_contact_functions


def build_functions(spec: SymbolicModel, sx_from_sympy, split_wheels: bool = True, splines: str = "casadi"
                    ) -> tuple[dict[str, ca.Function], list[str], list[Signal]]:
    """CasADi Functions of an assembly: nested contact Function per axle, chain-rule Jacobians.

    ``sx_from_sympy(exprs, inputs) -> list[SX]`` is the emitter's printer (sympy -> SX).  ``split_wheels``: a
    tabulated contact is evaluated wheel by wheel with its loaded branches only (``modelgen/tabulated/wheel_terms.py``);
    False evaluates every branch (the reference the split is tested against).  ``splines``: how the tabulated
    splines are evaluated (``spline_jets.jet``): "casadi" for the serialized functions, "c" for the generated C.
    """
    name = spec.name
    pnames = spec.used_parameters()
    psyms = [spec.param_symbols[n] for n in pnames]
    groups = [_contact_functions(spec, g, f"{name}_contact" + (str(i + 1) if i else ""), pnames, psyms,
                                 sx_from_sympy, split_wheels, splines)
              for i, g in enumerate([spec, *spec.extra_groups])]
    G, G_x, G_u, G_p = _body_functions(spec, psyms, sx_from_sympy)
    n, nu, na = len(spec.state_symbols), len(spec.input_symbols), len(spec.axle_states)
    # MX assembly
    x, u, p = ca.MX.sym("x", n), ca.MX.sym("u", nu), ca.MX.sym("p", len(psyms))
    w_list, wq_list, dwq, dwp, reps, dqu, dqp = [], [], [], [], [], [], []
    i_V = pnames.index("V")
    for a in range(na):
        qi, Du, Dp = _axle_coordinates(spec, a, x, u, p, i_V, len(psyms))
        dqu.append(Du)
        dqp.append(Dp)
        W, Wq, Wp, Wr = groups[spec.axle_group[a] if spec.axle_group else 0]
        w_list.append(W(qi, p))
        w_q, j_q = Wq(qi, p)
        wq_list.append(w_list[-1] if w_q is None else w_q)
        dwq.append(j_q)
        dwp.append(Wp(qi, p))
        reps.append(Wr(qi, p))
    wv = ca.vertcat(*w_list)
    # the Jacobians take the contact values from the Jacobian's own call where it gives them (a wheel-by-wheel
    # contact, ``wheel_terms``), so that jac_x evaluates no contact twice
    wv_q = ca.vertcat(*wq_list)
    g_, ex = G(x, u, p, wv)
    gx, gw = G_x(x, u, p, wv_q)
    gp, gw_p = G_p(x, u, p, wv_q)
    gu = G_u(x, u, p, wv_q)
    nw = len(spec.contact_outputs)
    # dw/dx is block-sparse: the contact outputs of axle i depend only on its own states
    blocks = []
    for i, idx in enumerate(spec.axle_states):
        lo, width = idx[0], len(idx)
        blocks.append(ca.horzcat(ca.MX(nw, lo), dwq[i][:, :width], ca.MX(nw, n - lo - width)))
    jx = gx + ca.mtimes(gw, ca.vertcat(*blocks))
    jp = gp + ca.mtimes(gw_p, ca.vertcat(*[dwp[i] + ca.mtimes(dwq[i], dqp[i]) for i in range(na)]))
    ju = gu + ca.mtimes(gw, ca.vertcat(*[ca.mtimes(dwq[i], dqu[i]) for i in range(na)]))
    io = ["x", "u", "p"]
    funcs = {
        "rhs": ca.Function(f"{name}_rhs", [x, u, p], [g_], io, ["xdot"]),
        "jac_x": ca.Function(f"{name}_jac_x", [x, u, p], [ca.densify(jx)], io, ["J"]),
        "jac_u": ca.Function(f"{name}_jac_u", [x, u, p], [ca.densify(ju)], io, ["J"]),
        "jac_p": ca.Function(f"{name}_jac_p", [x, u, p], [ca.densify(jp)], io, ["J"]),
        "outputs": ca.Function(f"{name}_outputs", [x, u, p], [ca.vertcat(*reps, ex)], io, ["y"]),
    }
    out_signals = [Signal(f"{k}_w{i + 1}", unit, what.format(i=i + 1), Tag(spec.axle_layout[i].body, k))
                   for i in range(na) for k, unit, what in spec.report]
    out_signals += [s for s, _ in spec.extra_outputs]
    return funcs, pnames, out_signals


def _contact_functions(spec: SymbolicModel, g, cname: str, pnames: list[str], psyms: list, sx_from_sympy,
                       split_wheels: bool, splines: str):
    """(W, dW/dq, dW/dp, report) of one profile's contact (``g``: the model, or one of its
    ``extra_groups``), its CasADi Functions named ``cname``..."""
    st = g.contact_state
    qsyms = st.coordinates()
    # One wheelset's contact, shared by every axle: one Function per contact regime, selected by a Switch on
    # the regime index of eq 2.44, so that only the active regime is evaluated (an if_else over the five regimes
    # would evaluate all of them, and their Jacobians, at every call).
    q = ca.SX.sym("q", len(qsyms))
    pc = ca.SX.sym("p", len(psyms))
    order = [r for r, _ in g.contact_conditions]  # right flange, right two-point, left flange, ..., tread
    split = split_wheels and spec.split_wheels and bool(g.wheel_cases)

    branches = {kind: [] for kind in ("w", "jq", "jp")}
    for r in ([] if split else order):
        calls = SplineCalls()
        vals = ca.vertcat(*sx_from_sympy([g.contact[r][k] for k in spec.contact_outputs], {"q": qsyms, "p": psyms},
                                         q, pc, splines=calls))
        w_r, _ = calls.resolve(vals, [], splines)
        _, (jq, jp) = calls.resolve(vals, [q, pc], splines)
        branches["w"].append(ca.Function(f"{cname}_{r}", [q, pc], [w_r]))
        branches["jq"].append(ca.Function(f"{cname}_{r}_jq", [q, pc], [ca.densify(jq)]))
        branches["jp"].append(ca.Function(f"{cname}_{r}_jp", [q, pc], [ca.densify(jp)]))
    # the sliding rule's rates (tread contact), bound to the placeholders of the conditions: from the tread
    # branch's rail forces (eq 2.36), not converted from sympy a second time
    rsyms = [s for s, _ in g.sliding_rates]
    rates = ca.SX(0, 1)
    if rsyms:
        w_tread = branches["w"][order.index("tread")](q, pc)
        tread = [w_tread[CONTACT_OUTPUTS.index(k)] for k in ("F_rail_L", "F_rail_R")]
        k_r, c_r = (pc[pnames.index(k)] for k in ("k_rail", "c_rail"))
        qv = {s: q[i] for i, s in enumerate(qsyms)}
        r_l, r_r = tread_excursion_rates(qv[st.yd], *tread, qv[st.yr_l], qv[st.yr_r], qv[st.rest_l], qv[st.rest_r],
                                         k_r, c_r)
        rate = {RATE_SYMBOLS["left_two_point"]: r_l, RATE_SYMBOLS["right_two_point"]: r_r}
        rates = ca.vertcat(*[rate[s] for s in rsyms])

    def with_rates(exprs):
        return sx_from_sympy(exprs, {"q": qsyms, "p": psyms, "r": rsyms}, q, pc, rates)

    def index_fn(fname, conds):
        k = with_rates([sp.Piecewise(*[(sp.Integer(j), c) for j, (_, c) in enumerate(conds)])])[0]
        return ca.Function(fname, [q, pc], [k], ["q", "p"], ["k"])

    regime_fn = index_fn(f"{cname}_regime", g.contact_conditions)
    if g.sliding_layers:
        # the sliding-mode rule needs the tread contact's rail force, but only inside the thin layers about y_FC;
        # elsewhere it is eq 2.44 by the excursions, so that a call outside them evaluates no contact twice
        inside = sx_from_sympy([sp.Piecewise((sp.Integer(1), sp.Or(*g.sliding_layers)), (sp.Integer(0), True))],
                               {"q": qsyms, "p": psyms}, q, pc)[0]
        pick = ca.Function.conditional(f"{cname}_regime_rule",
                                       [index_fn(f"{cname}_regime_excursion", g.excursion_conditions)],
                                       regime_fn)
        qm, pm = ca.MX.sym("q", len(qsyms)), ca.MX.sym("p", len(psyms))
        in_layer = ca.Function(f"{cname}_in_layer", [q, pc], [inside])
        regime_fn = ca.Function(f"{cname}_regime_sliding", [qm, pm], [pick(in_layer(qm, pm), qm, pm)],
                                ["q", "p"], ["k"])
    if split:
        switch = None
    elif len(order) == 1:  # a profile with one regime (the cone): no switch to build
        switch = {kind: (lambda k, q, p, f=fs[0]: f(q, p)) for kind, fs in branches.items()}
    else:
        switch = {kind: ca.Function.conditional(f"{cname}_{kind}", fs[:-1], fs[-1])
                  for kind, fs in branches.items()}
    r_exprs = [select(g.contact_conditions, g.contact, k) for k, _, _ in spec.report]
    Wr = ca.Function(f"{cname}_report", [q, pc], [ca.vertcat(*with_rates(r_exprs))], ["q", "p"], ["y"])
    if split:
        return (*split_contact_functions(g.wheel_cases, cname, qsyms, psyms, sx_from_sympy, splines), Wr)

    def W(qi, pi):
        return switch["w"](regime_fn(qi, pi), qi, pi)

    def Wq(qi, pi):  # (contact values if the Jacobian gives them, else None; the Jacobian)
        return None, switch["jq"](regime_fn(qi, pi), qi, pi)

    def Wp(qi, pi):
        return switch["jp"](regime_fn(qi, pi), qi, pi)
    return W, Wq, Wp, Wr


def _body_functions(spec: SymbolicModel, psyms: list, sx_from_sympy):
    """The body balances G(x, u, p, w) in SX (and the extra outputs beside them), with their Jacobians with
    respect to x and w, u, and p and w."""
    name = spec.name
    n, nu, na = len(spec.state_symbols), len(spec.input_symbols), len(spec.axle_states)
    xs, us, ps = ca.SX.sym("x", n), ca.SX.sym("u", nu), ca.SX.sym("p", len(psyms))
    ws = ca.SX.sym("w", na * len(spec.contact_outputs))
    wsyms = [s for group in spec.w_symbols for s in group]
    gvals = sx_from_sympy(spec.body_rhs + [e for _, e in spec.extra_outputs],
                          {"x": spec.state_symbols, "u": spec.input_symbols, "p": psyms, "w": wsyms}, xs, us, ps, ws)
    g = ca.vertcat(*gvals[:n])
    extra = ca.vertcat(*gvals[n:])
    gargs = [xs, us, ps, ws]
    G = ca.Function(f"{name}_bodies", gargs, [g, extra])
    G_x = ca.Function(f"{name}_bodies_jx", gargs, [ca.jacobian(g, xs), ca.jacobian(g, ws)])
    G_u = ca.Function(f"{name}_bodies_ju", gargs, [ca.jacobian(g, us)])
    G_p = ca.Function(f"{name}_bodies_jp", gargs, [ca.jacobian(g, ps), ca.jacobian(g, ws)])
    return G, G_x, G_u, G_p


def _axle_coordinates(spec: SymbolicModel, a: int, x, u, p, i_V: int, n_p: int):
    """(q, dq/du, dq/dp) of axle ``a``: its contact's coordinates (y, psi, yd, psid, y_rail_L, y_rail_R, rest_L,
    rest_R) on the actual track, the absolute yaw rate psi_dot + V kappa, the rails' positions (rigid rails: at
    their rest positions) and rest positions, and the map's derivatives for jac_u and jac_p by the chain rule."""
    idx, tr = spec.axle_states[a], spec.tracks[a]
    nu = u.numel()
    # (a model built without track inputs sees the design track: zero curvature, rails at rest)
    iu = {qn: spec.input_symbols.index(tr.symbols[qn]) for qn in ("curvature", "rail_left", "rail_right")
          if qn in tr.symbols}

    def track_u(qn):
        return u[iu[qn]] if qn in iu else ca.MX(0)

    if spec.spatial:  # a three-dimensional wheelset: its states (absolute yaw rate), then its rigid rails
        n = len(idx)
        q = [x[k] for k in idx]
        q[7] = q[7] + p[i_V] * track_u("curvature")
        qi = ca.vertcat(*q, track_u("rail_left"), track_u("rail_right"))
        Du, Dp = ca.MX(n + 2, nu), ca.MX(n + 2, n_p)
        for row, qn in ((7, "curvature"), (n, "rail_left"), (n + 1, "rail_right")):
            if qn in iu:
                Du[row, iu[qn]] = p[i_V] if qn == "curvature" else 1.0
        Dp[7, i_V] = track_u("curvature")
        return qi, Du, Dp

    rigid = len(idx) == 4
    rails = [track_u("rail_left"), track_u("rail_right")] if rigid else [x[idx[4]], x[idx[5]]]
    qi = ca.vertcat(*[x[k] for k in idx[:3]], x[idx[3]] + p[i_V] * track_u("curvature"), rails[0], rails[1],
                    track_u("rail_left"), track_u("rail_right"))
    Du = ca.MX(8, nu)
    for row, qn, on in ((3, "curvature", True), (6, "rail_left", True), (7, "rail_right", True),
                        (4, "rail_left", rigid), (5, "rail_right", rigid)):
        if on and qn in iu:
            Du[row, iu[qn]] = p[i_V] if qn == "curvature" else 1.0
    Dp = ca.MX(8, n_p)
    Dp[3, i_V] = track_u("curvature")
    return qi, Du, Dp


def derivative_function(model: str, funcs: dict[str, ca.Function]) -> ca.Function:
    """``jac_<model>_rhs_all(x, u, p, xdot) -> (dxdot/dx, dxdot/du, dxdot/dp)``, whose signature, sparsity and
    work sizes the template's ``jac_<model>_rhs`` reuses: that is CasADi's naming convention for the Jacobian of
    an external function, so that ``casadi.external('<model>_rhs', lib)`` is differentiable (CVODES then runs on
    compiled code with the exact Jacobian).  The template's version computes only the blocks its caller asks
    for; this one, as CasADi generates it, computes all three whatever the caller needs."""
    rhs = funcs["rhs"]
    x, u, p = (ca.MX.sym(n, rhs.sparsity_in(i)) for i, n in enumerate(("x", "u", "p")))
    out = ca.MX.sym("out_xdot", rhs.sparsity_out(0))
    return ca.Function(f"jac_{model}_rhs_all", [x, u, p, out],
                       [funcs["jac_x"](x, u, p), funcs["jac_u"](x, u, p), funcs["jac_p"](x, u, p)],
                       ["x", "u", "p", "out_xdot"], ["jac_xdot_x", "jac_xdot_u", "jac_xdot_p"])


def uses_splines(spec) -> bool:
    """Whether an assembly's contact calls tabulated splines (whose C jets then need a build of their own)."""
    return any(str(f.func).startswith("tab_") for g in [spec, *spec.extra_groups] for r in g.contact.values()
               for e in r.values() for f in sp.sympify(e).atoms(sp.Function))
