"""The sliding mode on the two-point boundary u = y_FC (Options.two_point_entry = "sliding", MODEL_NOTES.md).

A single wheelset at 10 m/s (far below hunting) on rails displaced 10 mm to the right of its fixed frame is
pulled onto its left flange by a stiff lateral primary spring (1e7 N/m: a constant lateral force of some 18 kN,
more than the creep forces can hold) and then released (the spring softened to 1e4 N/m).  While pressed, the
wheel must slide along the boundary: the known Filippov motion u = y_FC, at rest, with the flanging rail moving
with the wheel (eq 2.36).  Released, it must leave by the rule (when its tread field points away from the
flange) within a few milliseconds, without the integrator stalling on the boundary.
"""

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.simulate import simulate

RAIL_OFFSET_M = -0.010
RELEASE_S, END_S = 1.5, 1.6


@pytest.fixture(scope="module")
def pressed():
    m = load_model("wheelset")
    w = m.structure.wheelsets[0]
    u = m.u_default.copy()
    for q in ("rail_left", "rail_right"):
        u[m.structure.track_input(w.body, q)] = RAIL_OFFSET_M
    held, free = u.copy(), u.copy()
    held[w.inputs["k_py"]], free[w.inputs["k_py"]] = 1.0e7, 1.0e4
    p = m.parameters(V=10.0)
    x0 = np.zeros(m.nx)
    x0[[w.lateral, w.rail_left, w.rail_right]] = RAIL_OFFSET_M     # centred on the displaced rails
    r = simulate(m, p, x0=x0, t_end=END_S, inputs=(np.array([0.0, RELEASE_S]), np.vstack([held, free])),
                 dt_out=1e-3)
    return m, w, p, r, free


def _excursion_left(w, x):
    return x[..., w.lateral] - x[..., w.rail_left]


def _tread_rate_left(m, w, x, u, p, below):
    """The rate (m/s) of the left wheel's excursion if it were on the tread: the rhs at the state moved just
    below the sliding layer (the tread contact there differs from the one at x by O(layer) only)."""
    z = x.copy()
    z[w.lateral] += below - _excursion_left(w, z)        # shift the wheelset so that u_L = below
    f = m.rhs(z, u, p)
    return f[w.lateral] - f[w.rail_left]


def test_a_pressed_wheel_slides_on_the_boundary_and_leaves_it_when_released(pressed):
    m, w, p, r, u_free = pressed
    assert r.status == "completed" and r.stats["fallbacks"] == 0
    yfc = m.flange_clearance(p)
    layer = m.manifest["options"]["sliding_layer_m"]
    uL = _excursion_left(w, r.x)
    t = r.t
    regime = r.y[:, w.regime_output]
    hold = (t > 0.3) & (t <= RELEASE_S)
    # sliding: on the boundary to within the layer, in two-point contact (index 1: left), the wheel at rest
    assert np.all(np.abs(uL[hold] - yfc) < layer), np.abs(uL[hold] - yfc).max()
    assert np.all(regime[hold] == 1)
    assert np.abs(r.x[hold, w.lateral_rate]).max() < 1e-4
    assert r.x[hold, w.lateral].max() - r.x[hold, w.lateral].min() < 1e-5
    for k in np.flatnonzero(hold)[::100]:
        f = m.rhs(r.x[k], r.u[k], p)
        # the known sliding motion: the two-point field is tangent to the boundary (u_dot = 0 on it) ...
        assert abs(f[w.lateral] - f[w.rail_left]) < 1e3 * layer        # k_rail / c_rail = 1000 1/s
        # ... and it is held by the rule: the tread field would carry the wheel into the flange
        assert _tread_rate_left(m, w, r.x[k], r.u[k], p, yfc - 3 * layer) > 0
    # released: the wheel leaves the boundary within 5 ms and does not come back
    gone = t > RELEASE_S + 0.005
    assert np.all(uL[gone] < yfc - layer) and not np.any(np.isin(regime[gone], (1, 2)))
    # and it left by the rule: at the first instant off the boundary the tread field points away from it
    k_exit = np.flatnonzero((t > RELEASE_S) & (regime != 1))[0]
    assert _tread_rate_left(m, w, r.x[k_exit], u_free, p, yfc - 3 * layer) < 0
    assert r.x[k_exit, w.lateral_rate] < 0


def test_the_excursion_rule_without_the_layer_is_the_printed_eq_2_44():
    import sympy as sp

    from railhunt.modelgen.assembly.model import parameter_symbols
    from railhunt.modelgen.options import THESIS, option_set
    from railhunt.modelgen.physics.contact import WheelsetState, regime_conditions, sliding_layers, sliding_rates
    from railhunt.modelgen.physics.profiles import profile_object

    st = WheelsetState(*sp.symbols("y psi yd psid yrl yrr", real=True))
    p = parameter_symbols()
    prof = profile_object("new_wheel")
    tread = {"F_rail_L": sp.Symbol("FL"), "F_rail_R": sp.Symbol("FR")}
    printed = regime_conditions(st, p, prof)
    assert regime_conditions(st, p, prof, option_set("thesis", two_point_entry="excursion"), tread) == printed
    assert sliding_layers(st, p, prof, option_set("thesis", two_point_entry="excursion"), tread) == []
    rates = dict(sliding_rates(st, p, prof, THESIS, tread))
    ruled = {r: c.xreplace(rates) for r, c in regime_conditions(st, p, prof, THESIS, tread)}
    yfc, d = p["y_fc"], THESIS.sliding_layer_m
    at = {p["y_fc"]: 0.008, p["y_fctol"]: 0.001, p["k_rail"]: 1.0e7, p["c_rail"]: 1.0e4, st.yr_l: 0.0, st.yr_r: 0.0}
    inside = {**at, st.y: 0.008 - d / 2}
    lt = ruled["left_two_point"]
    # inside the layer: two-point while the tread field approaches (rate = yd - FL/c_rail > 0), else tread
    assert bool(lt.subs({**inside, st.yd: 0.01, sp.Symbol("FL"): 0.0}))
    assert not bool(lt.subs({**inside, st.yd: -0.01, sp.Symbol("FL"): 0.0}))
    # the layer straddles y_FC: just above it the rule still decides
    assert not bool(lt.subs({**at, st.y: 0.008 + d / 2, st.yd: -0.01, sp.Symbol("FL"): 0.0}))
    # below the layer never, beyond it always
    assert not bool(lt.subs({**at, st.y: 0.008 - 2 * d, st.yd: 0.01, sp.Symbol("FL"): 0.0}))
    assert bool(lt.subs({**at, st.y: 0.008 + 2 * d, st.yd: -0.01, sp.Symbol("FL"): 0.0}))
    assert yfc in lt.free_symbols
    with pytest.raises(ValueError, match="two_point_entry"):
        sliding_layers(st, p, prof, option_set("thesis", two_point_entry="hysteresis"), tread)
    with pytest.raises(ValueError, match="sliding_layer_m"):
        sliding_layers(st, p, prof, option_set("thesis", sliding_layer_m=0.0), tread)
