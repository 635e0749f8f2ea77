"""Mirror symmetry, the centred equilibrium and the kinematic (Klingel) frequency."""

import numpy as np
import pytest
from conftest import regime_states

from railhunt.solvers import load_model
from railhunt.solvers.dynamics import stability
from railhunt.solvers.studies.tables import uniform_inputs


@pytest.mark.parametrize("regime", ["tread", "left_two_point", "left_flange", "right_two_point", "right_flange"])
def test_mirror_symmetry_every_regime(ws, regime):
    rng = np.random.default_rng(5)
    for x in regime_states(rng)[regime]:
        f = ws.rhs(x)
        fs = ws.rhs(ws.mirror(x))
        np.testing.assert_allclose(fs, ws.mirror(f), rtol=1e-10, atol=1e-10 * np.max(np.abs(f)))


def test_minus_x_is_not_the_symmetry(ws):
    """rhs(-x) = -rhs(x) is false because the rails are not exchanged (MODEL_NOTES.md)."""
    x = np.array([0.002, 1e-3, 0.01, 0.0, 4e-5, -5e-5])
    assert np.max(np.abs(ws.rhs(-x) + ws.rhs(x))) > 1e-3


def test_centred_equilibrium_is_s_invariant_with_rails_pushed_out(ws):
    for V in (10.0, 30.0, 60.0):
        p = ws.parameters(V=V)
        x = stability.equilibrium(ws, p)
        assert np.max(np.abs(ws.rhs(x, None, p))) < 1e-9
        np.testing.assert_allclose(ws.mirror(x), x, atol=1e-15)
        yl, yr = x[ws.state_names.index("y_rail_L1")], x[ws.state_names.index("y_rail_R1")]
        # tread normal force N/2 + m g/2 times sin(atan 0.125) over K_rail: tens of micrometres outwards
        expected = (100000 + 1751 * 9.81) / 2 * np.sin(np.arctan(0.125)) / 14.6e7
        assert yl > 0 > yr
        np.testing.assert_allclose(yl, expected, rtol=0.05)
        assert not np.allclose(x, 0.0, atol=1e-7)


def test_klingel_kinematic_frequency():
    """Weak suspension, constant conicity, low speed: omega -> V sqrt(lambda/(a r0)) / sqrt(1 + r0 lambda / a)."""
    m = load_model("wheelset_conical")
    for lam in (0.05, 0.125, 0.25):
        V = 4.0
        p = m.parameters(V=V, lambda_=lam, c_px=0.0, c_py=0.0)
        u = uniform_inputs(m, 1.0, 1.0)
        x = stability.equilibrium(m, p, u)
        md = [q for q in stability.modes(m, m.jac_x(x, u, p)) if q.frequency_hz > 0]
        least = max(md, key=lambda q: q.eigenvalue.real)
        a, r0 = 0.716, 0.3556
        w_k = V * np.sqrt(lam / (a * r0)) / np.sqrt(1 + r0 * lam / a)
        klingel = V * np.sqrt(lam / (a * r0))
        np.testing.assert_allclose(2 * np.pi * least.frequency_hz, w_k, rtol=0.01)
        # and it is really the corrected formula, not Klingel's own, that the model follows
        assert abs(2 * np.pi * least.frequency_hz - w_k) < abs(2 * np.pi * least.frequency_hz - klingel)
