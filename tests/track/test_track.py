"""The track as model input (issue 13): equivalence on perfect track, steady curving, cant deficiency, mirror
symmetry with track inputs, Jacobians, the curving compromise, spectra and the EN 14363 criteria."""


import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.stability import equilibrium
from railhunt.solvers.studies.tables import uniform_inputs
from railhunt.solvers.track import irregularity as ir
from railhunt.solvers.track.inputs import track_inputs
from railhunt.solvers.track.route import load_route, tangent

MIRROR = {"rail_left": ("rail_right", -1), "rail_right": ("rail_left", -1), "curvature": ("curvature", -1),
          "cant": ("cant", -1), "lateral": ("lateral", -1), "heading": ("heading", -1)}


def _track_u(m, rng, scale=1.0):
    """Inputs with every track quantity random (rails mm, curvature 1/1000 m, cant tens of mrad)."""
    u = m.u_default.copy()
    size = {"rail_left": 2e-3, "rail_right": 2e-3, "curvature": 1e-3, "cant": 0.05, "lateral": 5e-3,
            "heading": 5e-3}
    for t in m.structure.track:
        u[t.input] = scale * rng.normal(0, size[t.quantity])
    return u


def _mirror_u(m, u):
    st = m.structure
    out = u.copy()
    for t in st.track:
        q, sign = MIRROR[t.quantity]
        out[t.input] = sign * u[st.track_input(t.body, q)]
    return out


@pytest.mark.parametrize("name", ["wheelset", "vehicle", "wagon_2axle", "truck_conical_rigid"])
def test_mirror_symmetry_with_track_inputs(name):
    """S f(x, u) = f(S x, S u): the track mirrored (rails exchanged, every quantity negated) mirrors the motion."""
    m = load_model(name)
    rng = np.random.default_rng(3)
    for _ in range(3):
        x = rng.normal(0, 1e-3, m.nx)
        u = _track_u(m, rng)
        f = m.rhs(x, u)
        fs = m.rhs(m.mirror(x), _mirror_u(m, u))
        np.testing.assert_allclose(fs, m.mirror(f), rtol=1e-9, atol=1e-9 * np.max(np.abs(f)))


@pytest.mark.parametrize("name", ["wheelset", "vehicle", "truck_conical_rigid", "wheelset_s1002"])
def test_jacobians_against_finite_differences_with_track_inputs(name):
    m = load_model(name)
    rng = np.random.default_rng(7)
    x = rng.normal(0, 5e-4, m.nx)
    u = _track_u(m, rng, 0.3)
    p = m.parameters()
    for jac, arg, v in (("jac_u", 1, u), ("jac_x", 0, x)):
        J = getattr(m, jac)(x, u, p)
        Jf = np.zeros_like(J)
        for i in range(len(v)):
            h = 1e-7 * max(1.0, abs(v[i]))
            vp, vm = v.copy(), v.copy()
            vp[i] += h
            vm[i] -= h
            args_p = [x, u, p]
            args_m = [x, u, p]
            args_p[arg], args_m[arg] = vp, vm
            Jf[:, i] = (m.rhs(*args_p) - m.rhs(*args_m)) / (2 * h)
        scale = np.abs(J).max(axis=1, keepdims=True) + 1e-12
        assert np.max(np.abs(J - Jf) / scale) < 2e-5, jac


@pytest.mark.slow
def test_zero_track_inputs_equal_the_model_without_track():
    """The generated wheelset at zero track inputs against the same derivation without any track input."""
    from railhunt.modelgen.assembly.layouts import assemble_single_wheelset
    from railhunt.modelgen.emit.functions import build_functions
    from railhunt.modelgen.emit.printer import sx_from_sympy
    from railhunt.modelgen.emit.writer import options_of, resolve

    m = load_model("wheelset")
    spec = assemble_single_wheelset("wheelset_notrack", options_of(resolve("wheelset")), "new_wheel",
                                    track_inputs=False)
    funcs, pnames, _ = build_functions(spec, sx_from_sympy)
    f = funcs["rhs"]
    pd = m.parameter_dict(m.parameters())
    pv = np.array([pd[n] for n in pnames])
    rng = np.random.default_rng(11)
    for _ in range(20):
        xs = rng.normal(0, 4e-3, m.nx)
        xs[4:] = rng.normal(0, 5e-5, 2)
        ug = m.u_default.copy()
        ref = np.asarray(f(xs, ug[:2], pv)).ravel()
        np.testing.assert_allclose(m.rhs(xs, ug), ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())


def test_steady_curving_of_a_free_conical_wheelset_is_pure_rolling():
    """No suspension, no cant deficiency force that matters at 5 m/s: the wheelset rolls out to
    y = a r0 / (lambda R) (rolling-radius difference balancing the curve), outwards, without yaw."""
    m = load_model("wheelset_conical_rigid")
    st = m.structure
    for R in (1000.0, 3000.0):
        p = m.parameters(V=5.0)
        pd = m.parameter_dict(p)
        u = uniform_inputs(m, 0.0, 0.0)
        u[st.track_input("w1", "curvature")] = 1.0 / R
        u[st.track_input("w1", "cant")] = 5.0 ** 2 / (9.81 * R)  # balanced: no net lateral force
        x = equilibrium(m, p, u)
        y = x[st.wheelsets[0].lateral]
        expected = -pd["a"] * pd["r0"] / (pd["lambda_"] * R)  # to the right, the outside of a left curve
        # the gravity term of the rolled-out wheelset (m g r0 / R) needs a small creep force, so a small yaw angle
        assert y == pytest.approx(expected, rel=5e-3)
        assert abs(x[st.wheelsets[0].yaw]) < 0.05 * abs(y)


def test_balanced_cant_leaves_no_steady_lateral_creep_force():
    """A free conical wheelset on a curve: at balanced cant (V^2/R = g phi_t) the steady lateral force of the
    wheelset on the track, Sigma Y = Y_L - Y_R, is only the thesis's gravity term of the rolled-out wheelset
    (m g lambda y / a = m g r0 / R, a few N); at zero cant it is the whole m_w V^2 / R, outwards."""
    m = load_model("wheelset_conical_rigid")
    st = m.structure
    V, R = 30.0, 1500.0
    p = m.parameters(V=V)
    pd = m.parameter_dict(p)
    centrifugal = pd["m_w"] * V ** 2 / R
    for cant, expect in ((V ** 2 / (9.81 * R), 0.0), (0.0, -centrifugal)):
        u = uniform_inputs(m, 0.0, 0.0)
        u[st.track_input("w1", "curvature")] = 1.0 / R
        u[st.track_input("w1", "cant")] = cant
        x = equilibrium(m, p, u)
        out = m.outputs(x, u, p)
        sum_y = out["Y_L_w1"] - out["Y_R_w1"]
        gravity = -pd["m_w"] * pd["g"] * pd["lambda_"] * x[st.wheelsets[0].lateral] / pd["a"]
        assert sum_y == pytest.approx(expect + gravity, abs=5e-3 * centrifugal)


def test_soft_primary_yaw_lets_wheelsets_steer_radially():
    """On a steady curve a soft k_px lets the wheelsets of a truck take a smaller angle of attack than a stiff
    one (the compromise the thesis's switched stiffness is about)."""
    m = load_model("truck")
    p = m.parameters(V=20.0)
    R = 600.0
    attack = {}
    for kpx in (2e5, 2e7):
        u = uniform_inputs(m, kpx, m.u_default[m.input_indices("k_py")[0]])
        u = _constant_curve_inputs(m, p, u, R, 20.0 ** 2 / (9.81 * R))
        x = equilibrium(m, p, u)
        attack[kpx] = abs(x[m.structure.wheelsets[0].yaw])
    assert attack[2e5] < 0.5 * attack[2e7]


def _constant_curve_inputs(m, p, u, R, cant):
    route = tangent(400.0)
    route = type(route)(route.s, np.full(2, 1.0 / R), np.full(2, cant), route.speed_limit)
    tr = track_inputs(m, p, route, None, fade_m=0.0)
    return tr.inputs(u, 200.0)[0]


def test_track_inputs_on_a_curve_follow_the_geometry(tmp_path):
    """Heading and lateral offset of each body on a constant curve: x / R and x^2 / (2 R)."""
    path = tmp_path / "c.toml"
    path.write_text('[[segment]]\ntype = "curve"\nlength_m = 500\nradius_m = 800\ncant_mm = 120\n'
                    'direction = "right"\n')
    route = load_route(path)
    m = load_model("vehicle")
    p = m.parameters()
    tr = track_inputs(m, p, route, None)
    u = tr.inputs(m.u_default, 250.0)[0]
    st = m.structure
    for body, x in tr.x_bodies.items():
        kap = u[st.track_input(body, "curvature")]
        assert kap == pytest.approx(-1 / 800.0)
        assert u[st.track_input(body, "cant")] == pytest.approx(-0.12 / 1.5)
        if st.track_input(body, "heading") is not None:
            assert u[st.track_input(body, "heading")] == pytest.approx(-x / 800.0, rel=1e-6, abs=1e-9)
            assert u[st.track_input(body, "lateral")] == pytest.approx(-x ** 2 / 1600.0, rel=1e-4, abs=1e-9)


def test_synthesis_is_reproducible_bit_for_bit():
    a = ir.synthesise("erri_high", 500.0, seed=4)
    b = ir.synthesise("erri_high", 500.0, seed=4)
    c = ir.synthesise("erri_high", 500.0, seed=5)
    assert a.alignment.tobytes() == b.alignment.tobytes() and a.gauge.tobytes() == b.gauge.tobytes()
    assert not np.allclose(a.alignment, c.alignment)


@pytest.mark.parametrize("spectrum", ["erri_low", "erri_high", "fra5", "fra6"])
@pytest.mark.parametrize("quantity", ["alignment", "cross_level", "gauge"])
def test_periodogram_matches_its_spectrum(spectrum, quantity):
    """Welch periodogram of 40 km of synthesised track against the PSD, wavelengths 5-100 m (inside the 3-150 m
    band, away from its edges): the band-averaged ratio within 10 %, every third-octave average within 30 %
    (the spread of ~20 averaged segments)."""
    t = ir.synthesise(spectrum, 40000.0, seed=1)
    w, pxx = ir.periodogram(getattr(t, quantity), 0.25)
    band = (w > 2 * np.pi / 100) & (w < 2 * np.pi / 5)
    ratio = pxx[band] / ir.psd(spectrum, quantity, w[band])
    assert np.mean(ratio) == pytest.approx(1.0, rel=0.1)
    edges = 2 * np.pi / 100 * 2 ** (np.arange(0, 14) / 3)
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        sel = (w[band] >= lo) & (w[band] < hi)
        if sel.sum() >= 3:
            assert np.mean(ratio[sel]) == pytest.approx(1.0, rel=0.3)


@pytest.mark.parametrize("content, message", [
    ("s_m,curvature_1/m,cant_mm\n0,0,0\n100,0.001,50\n90,0.001,50\n", "must increase strictly"),
    ("s_m,curvature_1/m,cant_mm\n0,0,0\n100,nan,50\n", "NaN"),
    ("s_m,curvature_1/m,cant_mm\n0,0,0\n100,0.001,150000\n", "is the unit right"),
    ("s_m,curvature,cant_mm\n0,0,0\n100,0.001,50\n", "unknown column"),
    ("s_m,curvature_1/m,cant_mm\n0,0,0\n100,0.05,50\n", "R >= 150"),
])
def test_bad_route_files_give_one_line_errors(tmp_path, content, message, track_cli):
    path = tmp_path / "r.csv"
    path.write_text(content)
    rc, out, err = track_cli(tmp_path, ["--route", str(path), "--speed", "20"])
    assert rc == 2 and message in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


@pytest.mark.parametrize("content, message", [
    ("s_m,alignment_mm\n0,1\n0.25,1\n3.0,1\n", "a gap of"),
    ("s_m,alignment_mm\n0,1\n0.25,1\n0.2,1\n", "must increase strictly"),
    ("s_m,alignment_m\n0,1\n0.25,2\n0.5,1\n", "mm read as m"),
    ("s_m,alignment_mm\n0,1\n0.25,nan\n0.5,1\n", "NaN"),
    ("s_m,alignment\n0,1\n0.25,2\n0.5,1\n", "--irregularity-unit"),
])
def test_bad_irregularity_files_give_one_line_errors(tmp_path, content, message, track_cli):
    path = tmp_path / "i.csv"
    path.write_text(content)
    rc, out, err = track_cli(tmp_path, ["--irregularities", str(path), "--speed", "20"])
    assert rc == 2 and message in err and len(err.strip().splitlines()) == 1


def test_bad_toml_route_and_spectrum_names(tmp_path, track_cli):
    path = tmp_path / "r.toml"
    path.write_text('[[segment]]\ntype = "curve"\nlength_m = 100\nradius_m = 50\n')
    rc, _, err = track_cli(tmp_path, ["--route", str(path), "--speed", "20"])
    assert rc == 2 and "radius_m" in err and "[150" in err
    rc, _, err = track_cli(tmp_path, ["--spectrum", "fra9", "--length", "500", "--speed", "20"])
    assert rc == 2 and "fra9" in err and "erri_high" in err
    path.write_text('[[segment]]\ntype = "tangent"\nlength_m = 1000\nspeed_limit_kmh = 100\n')
    rc, _, err = track_cli(tmp_path, ["--route", str(path), "--speed", "40"])
    assert rc == 2 and "speed limit" in err


@pytest.mark.slow
def test_curving_schedule_meets_the_stability_constraint_and_beats_the_stiff_spring():
    """schedule-stiffness curving: the per-wheelset optimum keeps the verified linear onset above margin x V_op
    and wears less on the curve than the uniformly stiff spring that also meets it."""
    from railhunt.solvers.control.curving_schedule import curving_schedule

    m = load_model("vehicle")
    u = uniform_inputs(m, 2.85e5, 5.84e5)
    r = curving_schedule(m, m.parameters(), u, 35.0, 1200.0, 0.1 / 1.5)
    assert r.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level")
    assert r.linear_onset_mps >= r.required_mps - 1e-6
    stiff = r.passive["2.85e+06"]
    assert stiff["linear_onset_mps"] >= r.required_mps
    assert r.objective_value < stiff["objective_N"]


def test_track_inputs_have_their_own_ranges(capsys):
    from railhunt.tools.cli import main

    assert main(["demo", "--set", "trk_kappa_w1=0.5"]) == 2
    err = capsys.readouterr().err
    assert "trk_kappa_w1" in err and "1/m" in err and "0.00666667" in err
    m = load_model("wheelset")
    u, _ = m.split_settings({"trk_yL_w1": -0.004})  # negative offsets are valid track inputs
    assert u[m.structure.track_input("w1", "rail_left")] == -0.004


def test_compiled_track_ode_is_the_mx_graph_and_refuses_derivatives_it_does_not_provide():
    """solvers.track_ode: the track's inputs and the model's rhs in one compiled library.  Its rhs and its d/dx
    are the MX graph's bit for bit (the same operations in C); d/dt and d/d(inputs, parameters) are not in the
    library, and asking for them is an error, never a number."""
    import casadi as ca

    from railhunt.solvers.runtime import batch
    from railhunt.solvers.track import ode as track_ode

    m = load_model("vehicle")
    p = m.parameters({"V": 30.0})
    track = track_inputs(m, p, tangent(400.0), ir.synthesise("erri_high", 400.0, seed=2))
    f = track_ode.compiled_ode(m, track)
    assert f is not None
    x, t, up = ca.MX.sym("x", m.nx), ca.MX.sym("t"), ca.MX.sym("up", m.nu + m.np + 1)
    mx = track_ode.ode_expression(m, m.functions["rhs"], track, x, t, up)
    rng = np.random.default_rng(4)
    n = 50
    X = m.initial_state() * rng.uniform(-1.0, 1.0, (n, m.nx))
    T = rng.uniform(0.0, 2.0, (n, 1))
    u = m.u_default.copy()
    u[track.indices] = 0.0
    P = np.concatenate([u, p, [track.s_start + 50.0]])
    for a, b in ((f(x, t, up), mx), (ca.jacobian(f(x, t, up), x), ca.jacobian(mx, x))):
        fa = ca.Function("fa", [x, t, up], [ca.vec(ca.densify(a))])
        fb = ca.Function("fb", [x, t, up], [ca.vec(ca.densify(b))])
        np.testing.assert_array_equal(batch.rows(fa, X, T, P), batch.rows(fb, X, T, P))
    dp = ca.Function("dp", [x, t, up], [ca.jacobian(f(x, t, up), up)])
    with pytest.raises(RuntimeError):
        dp(X[0], T[0], P)


def test_a_track_run_gives_the_same_answer_compiled_or_in_the_vm(monkeypatch):
    from railhunt.solvers.dynamics import simulate as S
    from railhunt.solvers.ontrack.run import run_track_test

    m = load_model("vehicle")
    p = m.parameters({"V": 30.0})
    track = track_inputs(m, p, tangent(300.0), ir.synthesise("erri_high", 300.0, seed=3))
    runs = []
    for compiled in (True, False):
        monkeypatch.setattr(S, "COMPILE_TRACK", compiled)
        S._CVODES.clear()
        runs.append(run_track_test(m, p, m.u_default.copy(), track))
    np.testing.assert_array_equal(runs[0].sim.x, runs[1].sim.x)
    assert runs[0].criteria == runs[1].criteria
