"""The derived wheelset equations against the thesis's own (hand transcription in thesis_reference.py)."""

import numpy as np
import pytest
import thesis_reference as ref
from conftest import ref_params, regime_states

REGIME_INDEX = {"tread": 0, "left_two_point": 1, "left_flange": 2, "right_two_point": 3, "right_flange": 4}


@pytest.mark.parametrize("regime", list(REGIME_INDEX))
def test_thesis_set_equals_thesis_equations(ws, regime):
    rng = np.random.default_rng(1)
    P = ref_params(ws)
    for V in (15.0, 40.0):
        p = ws.parameters(V=V)
        for x in regime_states(rng)[regime]:
            assert ws.outputs(x, None, p)["regime_w1"] == REGIME_INDEX[regime]
            got = ws.rhs(x, None, p)
            want = ref.rhs(x, dict(P, V=V))
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.max(np.abs(want)))


@pytest.fixture(scope="module")
def consistent_ws():
    """The generated ``wheelset_consistent`` (derived with the ``consistent`` set; CI's ``regenerate-model
    --check`` proves it is what the current sources derive, and test_compiled_vm_and_sympy_agree that generated
    code equals the sympy expressions), so this test need not re-derive it (75 s)."""
    from railhunt.solvers import load_model

    return load_model("wheelset_consistent")


@pytest.mark.parametrize("regime", list(REGIME_INDEX))
def test_consistent_differs_exactly_by_named_terms(ws, consistent_ws, regime):
    """consistent = thesis + text-form yaw terms (-phi*sum M_CY, all M_CZ) + adhesion mu*F_N, nothing else."""
    m = consistent_ws
    rng = np.random.default_rng(2)
    P = ref_params(ws)
    P["mu"] = ref.DEFAULTS["mu"]
    pv = m.parameters({n: P[n] for n in m.params if n in P})
    variant = {"text_yaw": True, "adhesion": "normal_force"}
    for x in regime_states(rng)[regime]:
        got = m.rhs(x, ws.u_default, pv)
        want = ref.rhs(x, P, variant)
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.max(np.abs(want)))
        # and the named terms are not zero: the sets really differ here
        assert np.max(np.abs(want - ref.rhs(x, P))) > 1e-6 * np.max(np.abs(want))


def test_option_sets_differ_in_named_fields_only():
    from railhunt.modelgen.options import CONSISTENT, THESIS

    assert set(THESIS.differences(CONSISTENT)) == {"adhesion_limit", "spin_moment_on_wheelset_axis",
                                                   "two_point_all_spin_moments", "reciprocal_suspension"}


@pytest.mark.slow
def test_compiled_vm_and_sympy_agree(ws, ws_vm):
    import gc

    import sympy as sp

    from railhunt.modelgen.assembly.layouts import assemble_single_wheelset
    from railhunt.modelgen.options import THESIS

    spec = assemble_single_wheelset("wheelset", THESIS, "new_wheel")
    pn = spec.used_parameters()
    syms = spec.state_symbols + spec.input_symbols + [spec.param_symbols[n] for n in pn]
    f_sym = sp.lambdify(syms, spec.symbolic_rhs(), modules="math", cse=True)
    del spec
    gc.collect()
    rng = np.random.default_rng(3)
    for xs in regime_states(rng, 2).values():
        for x in xs:
            c = ws.rhs(x)
            v = ws_vm.rhs(x)
            s = np.array(f_sym(*x, *ws.u_default, *ws.p_default), dtype=float)
            scale = np.max(np.abs(s))
            np.testing.assert_allclose(c, v, rtol=1e-12, atol=1e-12 * scale)
            np.testing.assert_allclose(c, s, rtol=1e-9, atol=1e-10 * scale)


def test_jacobians_match_central_differences(ws):
    rng = np.random.default_rng(4)
    for reg, xs in regime_states(rng, 2).items():
        for x in xs:
            J = ws.jac_x(x)
            Jfd = np.zeros_like(J)
            for j in range(ws.nx):
                h = 1e-7 * max(1e-3, abs(x[j])) if j in (0, 4, 5) else 1e-7 * max(1e-2, abs(x[j]))
                e = np.zeros(ws.nx)
                e[j] = h
                Jfd[:, j] = (ws.rhs(x + e) - ws.rhs(x - e)) / (2 * h)
            np.testing.assert_allclose(J, Jfd, rtol=2e-5, atol=2e-5 * np.max(np.abs(J)), err_msg=reg)
            Ju = ws.jac_u(x)
            for j in ws.input_indices("k_px") + ws.input_indices("k_py"):  # the track inputs: test_track.py
                du = np.zeros(ws.nu)
                du[j] = 1.0
                fd = (ws.rhs(x, ws.u_default + du) - ws.rhs(x, ws.u_default - du)) / 2
                np.testing.assert_allclose(Ju[:, j], fd, rtol=1e-6, atol=1e-9)
            Jp = ws.jac_p(x)
            iv = ws.param_names.index("V")
            dp = np.zeros(ws.np)
            dp[iv] = 1e-5
            fd = (ws.rhs(x, None, ws.p_default + dp) - ws.rhs(x, None, ws.p_default - dp)) / 2e-5
            np.testing.assert_allclose(Jp[:, iv], fd, rtol=1e-5, atol=1e-6 * np.max(np.abs(fd)))


def test_two_point_normal_forces_match_closed_form_2_35(ws):
    x = np.array([0.0085, 1e-3, 0.02, -0.01, 2e-5, -3e-5])
    o = ws.outputs(x)
    P = ref_params(ws)
    _, _, _, _, det = ref._left_side(x, P, "two_point", {})
    np.testing.assert_allclose([o["FN_LT_w1"], o["FN_LF_w1"], o["FN_RT_w1"]], det["FN"], rtol=1e-10)
    assert o["FN_LF_w1"] > 0 and o["FN_LT_w1"] > 0
