"""A tabulated contact evaluated wheel by wheel with its loaded branches only (modelgen/tabulated/wheel_terms.py) is the
contact that evaluates every branch: equal values and Jacobians across every interval of S1002/UIC60, its
Jacobian against finite differences, and no branch that carries load is ever left out."""

from __future__ import annotations

import functools

import casadi as ca
import numpy as np
import pytest

from railhunt.modelgen import registry
from railhunt.modelgen.assembly.layouts import _shared_contact
from railhunt.modelgen.assembly.model import CONTACT_OUTPUTS, parameter_symbols
from railhunt.modelgen.assembly.spec import SPEC_DIR, load_spec
from railhunt.modelgen.emit.printer import sx_from_sympy
from railhunt.modelgen.emit.writer import options_of, profiles_of
from railhunt.modelgen.tabulated.tables import BRANCH_CUT
from railhunt.modelgen.tabulated.wheel_terms import split_contact_functions


@functools.lru_cache(maxsize=1)
def _functions():
    """The split and the every-branch contact of truck_s1002's S1002/UIC60 pair, (q, p) -> (W, dW/dq)."""
    vs = load_spec(SPEC_DIR / "truck_s1002.toml")
    profile = profiles_of(vs)
    opts = options_of(vs)
    p = parameter_symbols()
    st, contact, _, rule = _shared_contact(p, profile, opts)
    qsyms = [st.y, st.psi, st.yd, st.psid, st.yr_l, st.yr_r, st.rest_l, st.rest_r]
    free = set()
    for k in CONTACT_OUTPUTS:
        free |= contact["tread"][k].free_symbols
    names = sorted(n for n, s in p.items() if s in free)
    psyms = [p[n] for n in names]
    W, Wq, _ = split_contact_functions(rule["wheel_cases"], "t", qsyms, psyms, sx_from_sympy)
    qm, pm = ca.MX.sym("q", 8), ca.MX.sym("p", len(psyms))
    split = ca.Function("split", [qm, pm], [W(qm, pm), Wq(qm, pm)[1]])
    q, pc = ca.SX.sym("q", 8), ca.SX.sym("p", len(psyms))
    # the reference: every branch, its splines CasADi's B-splines differentiated by CasADi (no jets)
    w = ca.vertcat(*sx_from_sympy([contact["tread"][k] for k in CONTACT_OUTPUTS], {"q": qsyms, "p": psyms}, q, pc))
    full = ca.Function("full", [q, pc], [w, ca.jacobian(w, q)])
    pv = np.array([registry.default(n, dict(vs.values)) for n in names], dtype=float)
    return split, full, pv, profile, rule["wheel_cases"]


def _q(y, rng):
    return np.array([y, rng.normal(0, 2e-3), rng.normal(0, 0.05), rng.normal(0, 0.05), rng.normal(0, 2e-5),
                     rng.normal(0, 2e-5), 0.0, 0.0])


@pytest.mark.slow
def test_wheel_by_wheel_contact_equals_every_branch():
    split, full, p, _, cases = _functions()
    rng = np.random.default_rng(11)
    edges = sorted({e for side in ("left", "right") for lo, _, _ in cases[side][1:] for e in (lo,)})
    # inside every interval of either wheel (as y and -y), and just either side of every interval edge
    ys = list(rng.uniform(-0.0105, 0.0105, 40)) + [s * (e + d) for e in edges for d in (-2e-6, 2e-6) for s in (1, -1)]
    for y in ys:
        q = _q(y, rng)
        w_s, j_s = (np.array(v) for v in split(q, p))
        w_f, j_f = (np.array(v) for v in full(q, p))
        scale = np.max(np.abs(w_f[:4]))
        # the branches left out carry less than BRANCH_CUT of the load: the forces they drop are within 1e-8 of
        # the largest (measured 2.7e-9 just outside an interval edge, 1e-13 inside), their slopes (the spline's
        # ringing) within 1e-5 of the largest Jacobian entry (measured 1.2e-6); a loaded branch left out would be
        # off by its share
        np.testing.assert_allclose(w_s, w_f, rtol=1e-8, atol=1e-8 * scale, err_msg=f"y = {y}")
        np.testing.assert_allclose(j_s, j_f, rtol=1e-5, atol=1e-5 * np.max(np.abs(j_f)), err_msg=f"y = {y}")


@pytest.mark.slow
def test_wheel_by_wheel_jacobian_matches_finite_differences():
    split, _, p, _, cases = _functions()
    rng = np.random.default_rng(12)
    mids = [(lo + hi) / 2 for lo, hi, _ in cases["left"][1:-1]] + [-0.002, 0.009]
    for y in mids:
        q = _q(y, rng)
        J = np.array(split(q, p)[1])
        h = 1e-8
        fd = np.column_stack([(np.array(split(q + h * e, p)[0]) - np.array(split(q - h * e, p)[0])).ravel()
                              / (2 * h) for e in np.eye(8)])
        assert np.max(np.abs(J - fd)) <= 1e-5 * np.max(np.abs(J)), y


@pytest.mark.slow
def test_no_loaded_branch_is_left_out():
    """Wherever a branch's share (or a creep coefficient, relative to its largest) exceeds BRANCH_CUT, the
    interval of that excursion evaluates it; and S1002/UIC60 needs at most three patches per wheel."""
    _, _, _, profile, _ = _functions()
    for side in ("left", "right"):
        t = profile.tables[side]
        grid = np.linspace(t.u[0], t.u[-1], 7919)   # not the 4-per-step grid the intervals were found on
        share, creep = profile.spline_values(side, grid)
        cases = profile.branch_cases(side)
        assert max(len(a) for _, _, a in cases) <= 3
        for k in range(share.shape[0]):
            for j, v in enumerate([share[k], *creep[k]]):
                v = np.abs(v)
                level = BRANCH_CUT if j == 0 else BRANCH_CUT * v.max()
                for u in grid[v > level]:
                    active = next(a for lo, hi, a in cases if lo <= u <= hi)
                    assert k in active, (side, k, u)
