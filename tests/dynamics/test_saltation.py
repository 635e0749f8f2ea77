"""Monodromy across contact-regime switches: saltation matrices against finite differences of the flow.

The single wheelset hunting at 1.15 x its linear critical speed touches both flanges every cycle: over 0.2 s its
flow enters two-point contact on each wheel (tread -> two-point at the sliding layer's edge) and leaves it by the
sliding-mode rule.  The sensitivities assembled from CVODES between the switches and the saltation matrices at
them must match central differences of the flow (whose own accuracy, judged by changing the step from 1e-7 to
1e-6 m, is about 1e-3 of the largest entry), and the plain sensitivities through the switches must not.
"""

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.saltation import PiecewiseFlow
from railhunt.solvers.dynamics.simulate import simulate

V = 51.9   # m/s, 1.15 x the wheelset's linear critical speed (45.2 m/s)
T = 0.2    # s, about one hunting period


@pytest.fixture(scope="module")
def flange_orbit():
    m = load_model("wheelset")
    p = m.parameters(V=V)
    r = simulate(m, p, t_end=2.5, rtol=1e-9, atol=1e-12)
    pf = PiecewiseFlow(m, m.u_default, p)
    return m, pf, r.x[-1], pf.sensitivity(r.x[-1], T, V)


def test_monodromy_across_flange_switches_matches_finite_differences(flange_orbit):
    m, pf, x0, s = flange_orbit
    kinds = {(sw.before, sw.after, sw.surface) for sw in s.switches}
    # both wheels enter two-point contact at the layer's edge and leave it by the sliding rule
    assert {(0, 1, "excursion"), (1, 0, "sliding_exit"), (0, 3, "excursion"), (3, 0, "sliding_exit")} <= kinds
    assert np.abs(s.x_end - pf.flow(x0, T, V)).max() < 1e-9
    h = 1e-7
    fd = np.column_stack([(pf.flow(x0 + h * e, T, V) - pf.flow(x0 - h * e, T, V)) / (2 * h) for e in np.eye(m.nx)])
    scale = np.abs(fd).max()
    assert np.abs(s.monodromy - fd).max() < 5e-3 * scale
    plain, plain_v = (np.array(a) for a in pf._sens(x0, T, V))        # CVODES through the switches, no jumps
    assert np.abs(plain - fd).max() > 5e-2 * scale
    dv = 1e-4
    fd_v = (pf.flow(x0, T, V + dv) - pf.flow(x0, T, V - dv)) / (2 * dv)
    assert np.abs(s.d_speed - fd_v).max() < 1e-3 * np.abs(fd_v).max()
    assert np.abs(plain_v.ravel() - fd_v).max() > 1e-2 * np.abs(fd_v).max()


def test_saltation_matrix_of_a_transversal_entry_is_the_textbook_one(flange_orbit):
    """S = I + (f+ - f-) n' / (n' f-): it maps the field before the switch onto the field after it, and leaves
    directions within the surface (n' v = 0) unchanged."""
    m, pf, x0, s = flange_orbit
    sw = next(q for q in s.switches if q.surface == "excursion")
    w = m.structure.wheelsets[sw.wheelset]
    rail = w.rail_left if sw.after in (1, 2) else w.rail_right
    n = np.zeros(m.nx)
    n[w.lateral], n[rail] = (1.0, -1.0) if sw.after in (1, 2) else (-1.0, 1.0)
    q = m.parameters(V=V)
    x_e = pf.flow(x0, sw.t_s - 1e-7, V)          # 1e-7 s before the switch: 1e-8 m of u on the tread side
    f_minus = m.rhs(x_e, m.u_default, q)
    rng = np.random.default_rng(3)
    v = rng.normal(size=m.nx)
    v -= n * (n @ v) / (n @ n)
    np.testing.assert_allclose(sw.saltation @ v, v, atol=1e-12 * np.abs(v).max())
    # S f- = f+: after the entry u creeps towards y_FC at k_rail/c_rail times its distance (eq 2.36), the layer
    layer = m.manifest["options"]["sliding_layer_m"]
    relax = q[m.params["k_rail"].index] / q[m.params["c_rail"].index]
    assert n @ f_minus > 100 * relax * layer
    assert n @ (sw.saltation @ f_minus) == pytest.approx(relax * layer, rel=0.15)


def test_jacobian_by_differences_of_the_flow_matches_the_saltation_sensitivities(flange_orbit):
    """The shooting's Jacobian by central differences of the compiled flow (``monodromy="differences"``, the
    vehicle's default), against the saltation sensitivities on the same switching orbit: d x_end / d x0, the
    field at the end (d / dT) and d x_end / dV."""
    from railhunt.solvers.dynamics.shooting import Shooting

    m, pf, x0, s = flange_orbit
    sh = Shooting(m, m.u_default, m.parameters(V=V))
    xf, J = sh.jac_differences(np.concatenate([x0, [T, V]]))
    assert np.abs(xf - s.x_end).max() < 1e-7 * np.abs(s.x_end).max()   # FD_RTOL 1e-11 against 1e-10
    scale = np.abs(s.monodromy).max()
    assert np.abs(J[:, :m.nx] - s.monodromy).max() < 5e-3 * scale
    f_end = m.rhs(s.x_end, m.u_default, m.parameters(V=V))
    assert np.abs(J[:, m.nx] - f_end).max() < 1e-3 * np.abs(f_end).max()
    assert np.abs(J[:, m.nx + 1] - s.d_speed).max() < 5e-3 * np.abs(s.d_speed).max()
