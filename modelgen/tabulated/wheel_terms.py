"""A tabulated wheelset contact evaluated wheel by wheel, with only the branches that carry load.

A tabulated wheel has one patch per branch of its table (``modelgen/tabulated/tables.py``), every one of them evaluated
at every call when the contact is one expression (eight patches per wheelset on S1002/UIC60, against the closed
form's two on the tread).  But a tabulated patch's balances are linear in its wheel's normal load, and its
saturation limit does not depend on the normal-force solve (``contact.tabulated_wheel_terms``), so the two
wheels meet only in the 2x2 solve for their loads (eqs 2.14-2.15).  Here each wheel is a CasADi ``Switch`` over
the intervals of its excursion with a constant set of loaded branches (``Tabulated.branch_cases``): only that
interval's patches are evaluated, and its Jacobian is that interval's, exactly.  The Jacobians are assembled by
the chain rule through the roll angle, the wheels' terms and the solve.
"""

from __future__ import annotations

import casadi as ca

from railhunt.modelgen.physics.contact import ROLL_SYMBOLS, WHEEL_TERMS, combine_wheel_terms
from railhunt.modelgen.tabulated.spline_jets import SplineCalls

CSE = {"cse": True}


def _case_index(u: ca.SX, cases: list) -> ca.SX:
    """The interval of ``cases`` ((u_lo, u_hi, ...), ascending) that u (m) lies in, 0-based."""
    k = ca.SX(0)
    for lo, _, _ in cases[1:]:
        k += ca.if_else(u > lo, 1, 0)
    return k


def split_contact_functions(wheel_cases: dict, cname: str, qsyms: list, psyms: list, sx_from_sympy,
                            splines: str = "casadi") -> tuple:
    """(W, (W, dW/dq), dW/dp) of a tabulated wheelset contact, as callables on (q, p) MX like ``assembly``'s
    regime switch: W = (Fy, Mz, F_rail_L, F_rail_R, phi) (N, N m, N, N, rad), q = (y, psi, yd, psid, y_rail_L,
    y_rail_R, rest_L, rest_R); the q-Jacobian's call gives the values too, so that a Jacobian evaluates no
    contact twice.  The functions are generated with CasADi's common-subexpression elimination (``CSE``): the
    sweeps of a Jacobian share most of their work (measured 1.8x faster per wheel here).  ``splines``: the
    backend of the splines' jets (``spline_jets.BACKENDS``).
    ``wheel_cases``: "roll" the (phi, phid) expressions, "loads" the vertical load and
    gyroscopic moments (``contact.tabulated_combination``), "left"/"right" [(u_lo, u_hi, terms)] per interval."""
    q, pc, h = ca.SX.sym("q", 8), ca.SX.sym("p", len(psyms)), ca.SX.sym("h", 2)
    ins = {"q": qsyms, "p": psyms, "h": list(ROLL_SYMBOLS)}

    calls = SplineCalls()
    hv = ca.vertcat(*sx_from_sympy(list(wheel_cases["roll"]), {"q": qsyms, "p": psyms}, q, pc, splines=calls))
    hw, _ = calls.resolve(hv, [], splines)
    hv, (hq, hp) = calls.resolve(hv, [q, pc], splines)
    # the Jacobians with respect to q and to p as separate functions: a call computes every output of its
    # function, and jac_x needs no p-derivatives
    roll = {"w": ca.Function(f"{cname}_roll", [q, pc], [hw], CSE),
            "q": ca.Function(f"{cname}_roll_jq", [q, pc], [hv, ca.densify(hq)], CSE),
            "p": ca.Function(f"{cname}_roll_jp", [q, pc], [hv, ca.densify(hp)], CSE)}

    # the wheels' excursions towards their flanges (as contact.left_regime's u_l, u_r)
    excursion = {"left": q[0] - q[4], "right": q[5] - q[0]}
    sw, index = {}, {}
    for side in ("left", "right"):
        cases = wheel_cases[side]
        fs: dict[str, list] = {"w": [], "q": [], "p": []}
        for i, (_, _, terms) in enumerate(cases):
            calls = SplineCalls()
            tv = ca.vertcat(*sx_from_sympy(terms, ins, q, pc, h, splines=calls))
            tw, _ = calls.resolve(tv, [], splines)
            tv, (tq, th, tp) = calls.resolve(tv, [q, h, pc], splines)
            fs["w"].append(ca.Function(f"{cname}_{side}{i}", [q, pc, h], [tw], CSE))
            fs["q"].append(ca.Function(f"{cname}_{side}{i}_jq", [q, pc, h], [tv, ca.densify(tq), ca.densify(th)], CSE))
            fs["p"].append(ca.Function(f"{cname}_{side}{i}_jp", [q, pc, h], [tv, ca.densify(th), ca.densify(tp)], CSE))
        index[side] = ca.Function(f"{cname}_{side}_case", [q], [_case_index(excursion[side], cases)])
        if len(cases) == 1:
            sw[side] = {kind: (lambda k, qi, pi, hi, f=f[0]: f(qi, pi, hi)) for kind, f in fs.items()}
        else:
            sw[side] = {kind: ca.Function.conditional(f"{cname}_{side}_{kind}", f[:-1], f[-1])
                        for kind, f in fs.items()}

    n_t = 2 * len(WHEEL_TERMS)
    tl, tr = ca.SX.sym("tl", n_t), ca.SX.sym("tr", n_t)
    load, gyro_roll, gyro_yaw = sx_from_sympy(list(wheel_cases["loads"]), ins, q, pc, h)
    w = ca.vertcat(*combine_wheel_terms(ca.vertsplit(tl), ca.vertsplit(tr), load, gyro_roll, gyro_yaw), h[0])
    comb = ca.Function(f"{cname}_wheels", [q, pc, h, tl, tr], [w], CSE)
    # dW/dz = dC/dz + dC/dh dh/dz + sum over the wheels of dC/dt (dt/dz + dt/dh dh/dz), z = q or p, in one SX
    # function (one call instead of a chain of MX products)
    comb_j = {}
    for kind, z in (("q", q), ("p", pc)):
        hz = ca.SX.sym("hz", 2, z.numel())
        tz = [ca.SX.sym(f"t{s}z", n_t, z.numel()) for s in "lr"]
        th = [ca.SX.sym(f"t{s}h", n_t, 2) for s in "lr"]
        jz = ca.jacobian(w, z) + ca.mtimes(ca.jacobian(w, h), hz)
        for t, a, b in zip((tl, tr), tz, th, strict=True):
            jz += ca.mtimes(ca.jacobian(w, t), a + ca.mtimes(b, hz))
        comb_j[kind] = ca.Function(f"{cname}_wheels_j{kind}", [q, pc, h, hz, tl, tz[0], th[0], tr, tz[1], th[1]],
                                   [w, ca.densify(jz)], CSE)

    def W(qi, pi):
        hh = roll["w"](qi, pi)
        return comb(qi, pi, hh, sw["left"]["w"](index["left"](qi), qi, pi, hh),
                    sw["right"]["w"](index["right"](qi), qi, pi, hh))

    def derivative(kind):
        # (W, dW/dz), z = q or p
        def jac(qi, pi):
            hh, hz = roll[kind](qi, pi)
            args = []
            for side in ("left", "right"):
                t, a, b = sw[side][kind](index[side](qi), qi, pi, hh)
                args += [t, a, b] if kind == "q" else [t, b, a]
            return comb_j[kind](qi, pi, hh, hz, *args)
        return jac

    jac_p = derivative("p")
    return W, derivative("q"), lambda qi, pi: jac_p(qi, pi)[1]
