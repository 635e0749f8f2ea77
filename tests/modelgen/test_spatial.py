"""Three-dimensional vehicles (layout "spatial", issue 31): the Cooperrider car's generated functions against
finite differences and the symbolic model, its static equilibrium, mirror symmetry, energy, the planar limit,
Klingel's formula on a conical table, and the spec's bad-input errors."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from railhunt.modelgen.assembly.spec import SpecError, load_spec
from railhunt.solvers import load_model
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.stability import equilibrium, modes, settled
from railhunt.solvers.wheelrail import contact_table
from railhunt.tools.cli import main

CAR = "cooperrider_car"


@pytest.fixture(scope="module")
def car():
    return load_model(CAR)


def _state(m, y, psi=0.0, rng=None, p=None):
    """A state with every wheelset at lateral ``y`` (m) and yaw ``psi`` (rad), small random rates, the vertical
    coordinates settled (its wheels on the rails)."""
    x = np.zeros(m.nx)
    for w in m.structure.wheelsets:
        x[w.lateral], x[w.yaw] = y, psi
    x = settled(m, x, None, p)
    if rng is not None:
        for b in m.structure.bodies:
            for k in b.rates.values():
                x[k] += 0.01 * rng.standard_normal()
    return x


def _mass(m, p):
    """The diagonal mass matrix entry (kg, kg m^2) of each rate state, from the model's own parameters."""
    par = m.parameter_dict(p)
    kind_names = {"carbody": ("m_c", "I_cx", "I_cy", "I_cz"), "truck_frame": ("m_f", "I_fx", "I_fy", "I_fz"),
                  "wheelset": ("m_w", "I_wx", "I_wy", "I_wz")}
    which = {"y": 0, "z": 0, "phi": 1, "chi": 2, "psi": 3, "beta": 2}
    out = np.zeros(m.nx)
    for b in m.structure.bodies:
        names = kind_names[b.kind]
        for c, k in b.rates.items():
            out[k] = par[names[which[c]]]
    return out


@pytest.mark.parametrize("y", [0.0, 0.004, -0.004, 0.0095, -0.0095])  # tread, both flanges
def test_the_cars_jacobian_matches_finite_differences_in_every_contact_regime(car, y):
    rng = np.random.default_rng(7)
    p = car.with_speed(car.p_default, 40.0)
    x = _state(car, y, 0.002, rng, p)
    regimes = {car.outputs(x, None, p)[f"regime_{w.body}"] for w in car.structure.wheelsets}
    assert regimes == ({0.0} if abs(y) < 0.005 else {2.0 if y > 0 else 4.0})
    J = car.jac_x(x, None, p)
    h = 1e-7 * np.maximum(1.0, np.abs(x))
    fd = np.column_stack([(car.rhs(x + h[k] * e, None, p) - car.rhs(x - h[k] * e, None, p)) / (2 * h[k])
                          for k, e in enumerate(np.eye(car.nx))])
    scale = np.abs(J).max(axis=1, keepdims=True) + 1e-9
    assert np.max(np.abs(J - fd) / scale) < 2e-5


def test_the_loaded_equilibrium_carries_the_vehicles_weight_on_its_wheels(car):
    p = car.with_speed(car.p_default, 30.0)
    x = equilibrium(car, p)
    o = car.outputs(x, None, p)
    par = car.parameter_dict(p)
    weight = (par["m_c"] + 2 * par["m_f"] + 4 * par["m_w"]) * par["g"]
    q = [o[f"Q_{s}_{w.body}"] for w in car.structure.wheelsets for s in "LR"]
    assert sum(q) == pytest.approx(weight, rel=1e-9)
    # each wheel its share (the car is symmetric), and the balances' static loads say the same
    assert np.allclose(q, weight / 8, rtol=1e-9)
    assert np.allclose([o[f"Q0_{w.body}_{s}"] for w in car.structure.wheelsets for s in "LR"], weight / 8,
                       rtol=1e-12)
    # the preloads of the Cooperrider car's deck: each secondary spring m_c g / 4, each primary
    # (m_c + 2 m_f) g / 8
    assert o["F0_sz1_l"] == pytest.approx(par["m_c"] * par["g"] / 4, rel=1e-12)
    assert o["F0_pz3_r"] == pytest.approx((par["m_c"] + 2 * par["m_f"]) * par["g"] / 8, rel=1e-12)
    # and the bodies sit within micrometres of their design heights (the table's N0 is the load to 0.1 %)
    assert np.max(np.abs(x)) < 1e-6


def test_the_car_is_mirror_symmetric(car):
    rng = np.random.default_rng(3)
    p = car.with_speed(car.p_default, 50.0)
    x = _state(car, 0.006, -0.003, rng, p)
    x += 1e-4 * rng.standard_normal(car.nx)
    assert np.allclose(car.rhs(car.mirror(x), None, p), car.mirror(car.rhs(x, None, p)), rtol=1e-9,
                       atol=1e-9 * np.abs(car.rhs(x, None, p)).max())


def test_the_cars_vertical_modes_are_those_of_its_springs_and_masses(car):
    """Carbody bounce on the secondary and primary springs in series, and the undamped bogie pitch on the
    primary vertical springs (the deck has no primary dampers): hand formulas."""
    p = car.with_speed(car.p_default, 30.0)
    par = car.parameter_dict(p)
    md = modes(car, car.jac_x(equilibrium(car, p), None, p))
    k_series = 1 / (1 / (4 * par["k_sz"]) + 1 / (8 * par["k_pz"]))
    bounce = np.sqrt(k_series / par["m_c"]) / (2 * np.pi)
    pitch = np.sqrt(4 * par["k_pz"] * 1.074 ** 2 / par["I_fy"]) / (2 * np.pi)
    freq = {m.dominant: m.frequency_hz for m in md if m.frequency_hz > 0}
    assert freq["carbody c z_c"] == pytest.approx(bounce, rel=0.02)
    pitches = [m for m in md if m.dominant.endswith("chi_f1")]
    assert pitches[0].frequency_hz == pytest.approx(pitch, rel=1e-3)
    assert abs(pitches[0].damping_ratio) < 1e-6


def _write_spec(path, text):
    path.write_text(text)
    return path


def _generate(tmp_path, monkeypatch, *specs):
    models = tmp_path / "models"
    for spec in specs:
        assert main(["regenerate-model", "--spec", str(spec), "--models-dir", str(models)]) == 0
    monkeypatch.setenv("RAILHUNT_GENERATED", str(models))


@pytest.mark.slow
def test_a_free_vertical_vibration_without_creep_and_damping_conserves_energy(tmp_path, monkeypatch):
    """Creep off (E tiny: Kalker's forces scale with G, the normal forces do not), dampers off: a bounce and pitch
    disturbance keeps T + U, U by integrating the generalised forces from the equilibrium (they derive from the
    springs', preloads', gravity's and Hertz's potentials)."""
    spec = _write_spec(tmp_path / "conservative.toml", 'extends = "cooperrider_car"\nname = "conservative"\n'
                       "[values]\nE_wr = 1e-3\nc_sy = 0.0\nc_sz = 0.0\nc_sx = 0.0\n")
    _generate(tmp_path, monkeypatch, spec)
    m = load_model("conservative")
    p = m.with_speed(m.p_default, 20.0)
    xe = equilibrium(m, p)
    M = _mass(m, p)
    coords = [k for b in m.structure.bodies for c, k in b.coordinates.items() if c in ("z", "chi")]
    rates = {b.coordinates[c]: b.rates[c] for b in m.structure.bodies for c in b.coordinates}

    def energy(x):
        d = x - xe
        T = 0.5 * np.sum(M * x ** 2)
        nodes, weights = np.polynomial.legendre.leggauss(8)
        U = 0.0
        for s, wgt in zip(0.5 * (nodes + 1), 0.5 * weights, strict=True):
            xs = xe + s * np.where(np.isin(np.arange(m.nx), list(rates)), d, 0.0)
            a = m.rhs(xs, None, p)
            U -= wgt * sum(M[rates[k]] * a[rates[k]] * d[k] for k in rates)
        return T + U

    x0 = xe.copy()
    x0[coords[0]] += 2e-5                     # a wheelset 20 um down
    x0[m.structure.bodies[-1].coordinates["z"]] += 5e-3   # the carbody 5 mm up
    x0[m.structure.bodies[-1].coordinates["chi"]] += 1e-3
    sol = solve_ivp(lambda t, x: m.rhs(x, None, p), (0, 0.5), x0, method="Radau", rtol=1e-10, atol=1e-13,
                    jac=lambda t, x: m.jac_x(x, None, p), t_eval=np.linspace(0, 0.5, 6))
    e = [energy(x) for x in sol.y.T]
    assert e[0] > 10.0  # joules: a real vibration
    assert np.max(np.abs(np.array(e) - e[0])) < 1e-4 * e[0]
    # it stays vertical: no lateral, roll or yaw motion is excited by symmetry
    odd = [k for b in m.structure.bodies for c, k in b.coordinates.items() if c in ("y", "phi", "psi")]
    assert np.max(np.abs(sol.y[odd])) < 1e-12


@pytest.mark.slow
def test_ever_stiffer_vertical_springs_tend_to_the_planar_car(tmp_path, monkeypatch):
    """The 3-D car and its planar twin (frames in y and yaw only, the carbody in y, roll and yaw: the thesis's
    freedoms) approach each other as their vertical springs (primary and secondary) are made ever stiffer: the
    linear critical speeds converge (scanned 60-300 m/s: the stiff cars hunt above 200)."""
    def vc(m):
        return critical_speeds(m, v_min=60.0, v_max=300.0, n_grid=60).critical_speed_mps

    v = {"car1": vc(load_model(CAR))}
    text = open(load_spec(CAR).folder + "/cooperrider_car.toml").read()
    frames = text.split("[[bodies]]")
    frames[1] = frames[1].replace('["y", "z", "phi", "chi", "psi"]', '["y", "phi", "psi"]')
    frames[2] = frames[2].replace('["y", "z", "phi", "chi", "psi"]', '["y", "psi"]')
    frames[3] = frames[3].replace('["y", "z", "phi", "chi", "psi"]', '["y", "psi"]')
    (tmp_path / "planar1.toml").write_text("[[bodies]]".join(frames).replace('name = "cooperrider_car"',
                                                                             'name = "planar1"'))
    specs = [tmp_path / "planar1.toml"]
    for base, stem in ((CAR, "car"), ("planar1.toml", "planar")):
        s = tmp_path / f"{stem}1000.toml"
        s.write_text(f'extends = "{base}"\nname = "{stem}1000"\n[values]\nk_sz = {3.333e5 * 1000}\n'
                     f"k_pz = {3.646e6 * 1000}\n")
        specs.append(s)
    _generate(tmp_path, monkeypatch, *specs)
    v.update({s.stem: vc(load_model(s.stem)) for s in specs})
    gaps = [abs(v[f"car{f}"] - v[f"planar{f}"]) for f in (1, 1000)]
    # at the deck's stiffnesses the vertical freedoms matter; a thousand times stiffer, they do not
    assert gaps[0] > 10 * gaps[1] and gaps[1] < 1e-3 * v["planar1000"]


CONE_WHEELSET = '''name = "{name}"
layout = "spatial"
contact_table = "cone.dat"
[values]
m_w = 1000.0
[[bodies]]
name = "w1"
kind = "wheelset"
truck = "ground"
freedoms = {freedoms}
at = [0.0, 0.0, 0.45]
'''


def _conical_table(path, lam=0.05, r0=0.45, a=0.75, n0=50000.0, q0=8e-5):
    y = np.round(np.arange(-0.012, 0.012 + 5e-6, 1e-5), 7)
    one = np.ones_like(y)
    t = contact_table.ContactTable(str(path), y, n0 * one, np.arctan(lam) * one, 6e-3 * one, 6e-3 * one, a * one,
                                   r0 + lam * y, 4.0 * one, 3.6 * one, 1.4 * one, 0.0 * y, q0 * one)
    contact_table.write(t, path)


@pytest.fixture(scope="module")
def cones(tmp_path_factory):
    """A free conical wheelset with and without the spin freedom, generated once: (their models folder)."""
    folder = tmp_path_factory.mktemp("cones")
    _conical_table(folder / "cone.dat")
    models = folder / "models"
    for name, free in (("cone3d", '["y", "z", "phi", "psi", "beta"]'), ("cone3d_nospin", '["y", "z", "phi", "psi"]')):
        _write_spec(folder / f"{name}.toml", CONE_WHEELSET.format(name=name, freedoms=free))
        assert main(["regenerate-model", "--spec", str(folder / f"{name}.toml"), "--models-dir", str(models)]) == 0
    return models


def test_a_conical_wheelset_in_three_dimensions_hunts_at_klingels_frequency(cones, monkeypatch):
    """A free wheelset on a pure cone (a table with constant contact angle, r = r0 + lambda y): its kinematic
    mode's frequency is Klingel's V / (2 pi) sqrt(lambda / (a r0)) at low speed, where inertia is negligible --
    with the one term Klingel leaves out in three dimensions: the wheelset rolls with the cone's kinematic roll
    phi = lambda y / a, and its contact points move laterally at y' + r0 phi' (the lateral creepage,
    tabulated/table_contact.py), so pure rolling gives (1 + r0 lambda / a) y' = V psi and the frequency is
    Klingel's divided by sqrt(1 + r0 lambda / a) (1.5 % here)."""
    monkeypatch.setenv("RAILHUNT_GENERATED", str(cones))
    m = load_model("cone3d")
    for V in (2.0, 5.0):
        p = m.with_speed(m.p_default, V)
        md = modes(m, m.jac_x(equilibrium(m, p), None, p))
        kin = min((mo for mo in md if 0 < mo.frequency_hz < 5), key=lambda mo: abs(mo.damping_ratio))
        klingel = V / (2 * np.pi) * np.sqrt(0.05 / (0.75 * 0.45))
        assert kin.frequency_hz == pytest.approx(klingel / np.sqrt(1 + 0.45 * 0.05 / 0.75), rel=2e-3)
        assert kin.frequency_hz == pytest.approx(klingel, rel=0.02)


def _bad(tmp_path, old, new):
    text = open(load_spec(CAR).folder + "/cooperrider_car.toml").read()
    assert old in text
    spec = tmp_path / "bad.toml"
    spec.write_text(text.replace(old, new, 1))
    with pytest.raises(SpecError) as e:
        load_spec(spec)
    msg = str(e.value)
    assert msg.startswith("bad.toml: ") and "\n" not in msg
    return msg


def test_a_body_given_a_freedom_it_cannot_have_is_refused(tmp_path):
    msg = _bad(tmp_path, 'freedoms = ["y", "z", "phi", "psi", "beta"]', 'freedoms = ["y", "z", "phi", "chi", "psi"]')
    assert "bodies.w1.freedoms" in msg and "'chi'" in msg


def test_a_wheelset_without_bounce_is_refused(tmp_path):
    msg = _bad(tmp_path, 'freedoms = ["y", "z", "phi", "psi", "beta"]', 'freedoms = ["y", "psi"]')
    assert "bodies.w1.freedoms" in msg and "bounce" in msg


def test_a_vertical_element_between_planar_bodies_is_refused(tmp_path):
    text = open(load_spec(CAR).folder + "/cooperrider_car.toml").read()
    text = text.replace('freedoms = ["y", "z", "phi", "chi", "psi"]', 'freedoms = ["y", "psi"]')
    spec = tmp_path / "bad.toml"
    spec.write_text(text)
    with pytest.raises(SpecError, match=r"bad.toml: elements.sz1.axis: an element along z between c and f1 moves "
                                        r"no freedom"):
        load_spec(spec)


def test_a_body_nothing_carries_vertically_is_named(tmp_path, capsys):
    """The leading bogie's secondary vertical springs turned lateral: the carbody's front has nothing to stand on."""
    text = open(load_spec(CAR).folder + "/cooperrider_car.toml").read()
    start = text.index('name = "sz1"')
    spec = tmp_path / "sinks.toml"
    text = text.replace('name = "cooperrider_car"', 'name = "sinking_car"')
    start = text.index('name = "sz1"')
    spec.write_text(text[:start] + text[start:].replace('axis = "z"', 'axis = "y"', 1))
    models = tmp_path / "models"
    assert main(["regenerate-model", "--spec", str(spec), "--models-dir", str(models)]) != 0
    err = capsys.readouterr().err
    assert "no static equilibrium: body" in err and "sinks in" in err and len(err.strip().splitlines()) == 1
    assert not (models / "sinking_car").exists()


def test_an_unknown_parameter_and_a_missing_table_are_named(tmp_path):
    assert "elements.sy1.k" in _bad(tmp_path, 'k = "k_sy"', 'k = "k_syy"')
    assert "contact_table" in _bad(tmp_path, 'contact_table = "RSGEO_1o40.dat"', 'contact_table = "none.dat"')


def _car_text(name: str) -> str:
    """The Cooperrider car's spec under another name, to append elements to (``extends`` replaces lists)."""
    text = open(load_spec(CAR).folder + "/cooperrider_car.toml").read()
    return text.replace('name = "cooperrider_car"', f'name = "{name}"') + "\n"


def _track_input(m, quantity, body="w1"):
    return next(t.input for t in m.structure.track if t.quantity == quantity and t.body == body)


def test_a_free_conical_wheelset_follows_its_rails_and_curves_on_its_pure_rolling_line(cones, monkeypatch):
    """Steady curving without suspension: the wheelset sits outwards where its rolling-radius difference steers
    it round the curve, |y| = a r0 / (lambda R) (the cant balances the centrifugal force); and shifted rails carry its
    equilibrium with them exactly.  Also a wheelset without the spin freedom (beta) is a model of its own."""
    monkeypatch.setenv("RAILHUNT_GENERATED", str(cones))
    for name in ("cone3d", "cone3d_nospin"):
        m = load_model(name)
        assert m.nx == (9 if name == "cone3d" else 8)
        p = m.with_speed(m.p_default, 5.0)
        w = m.structure.wheelsets[0]
        u = m.u_default.copy()
        u[_track_input(m, "rail_left")] = u[_track_input(m, "rail_right")] = 0.002
        assert equilibrium(m, p, u)[w.lateral] == pytest.approx(0.002, abs=1e-9)
        kappa = 1e-3
        u = m.u_default.copy()
        u[_track_input(m, "curvature")] = kappa
        u[_track_input(m, "cant")] = 5.0 ** 2 * kappa / 9.81
        y = equilibrium(m, p, u)[w.lateral]
        # outwards (a curve to the left is positive curvature; its outer rail is the right one, y < 0)
        assert y == pytest.approx(-0.75 * 0.45 * kappa / 0.05, rel=0.01)


def _damper_car(folder, name: str, kind: str, k: float | None = None):
    """The car with yaw dampers between carbody and frames (x, at +-1.3 m, 200 kN s/m; ``kind`` plain or in
    series with an end stiffness ``k``) and a lateral and a vertical bump stop between carbody and frame 1."""
    body = [_car_text(name)]
    for j, x in ((1, 7.5), (2, -7.5)):
        body.append(f'[[elements]]\nname = "yd{j}"\nkind = "{kind}"\naxis = "x"\nbetween = ["c", "f{j}"]\n'
                    f"at = [[{x}, 1.3, -1.2], [0.0, 1.3, 0.0]]\nc = 2.0e5\nmirror = true\n"
                    + (f"k = {k}\n" if k else ""))
    for axis, clear in (("y", 0.03), ("z", 0.04)):
        body.append(f'[[elements]]\nname = "bs{axis}"\nkind = "bump_stop"\naxis = "{axis}"\nbetween = ["c", "f1"]\n'
                    f"at = [[7.5, 0.0, -0.9], [0.0, 0.0, 0.6]]\nk = 1.0e7\nclearance = {clear}\n")
    spec = folder / f"{name}.toml"
    spec.write_text("\n".join(body))
    return spec


@pytest.fixture(scope="module")
def damper_cars(tmp_path_factory):
    """(models folder, the packaged car) with the plain yaw dampers and with them in series with stiff ends."""
    base = load_model(CAR)
    folder = tmp_path_factory.mktemp("dampers")
    for spec in (_damper_car(folder, "yd_plain", "spring_damper"),
                 _damper_car(folder, "yd_stiff", "series_spring_damper", 1e10)):
        assert main(["regenerate-model", "--spec", str(spec), "--models-dir", str(folder / "models")]) == 0
    return folder / "models", base


@pytest.mark.slow
def test_a_series_spring_damper_tends_to_its_damper_as_its_spring_stiffens(damper_cars, monkeypatch):
    """Stiff ends give the plain damper's critical speed; the series elements' states (one each) are mirrored
    onto their twins'."""
    monkeypatch.setenv("RAILHUNT_GENERATED", str(damper_cars[0]))
    v = {n: critical_speeds(load_model(n), v_min=60.0, v_max=300.0, n_grid=60).critical_speed_mps
         for n in ("yd_plain", "yd_stiff")}
    assert v["yd_stiff"] == pytest.approx(v["yd_plain"], rel=1e-4)
    m = load_model("yd_stiff")
    assert m.nx == 66 + 4
    rng = np.random.default_rng(5)
    p = m.with_speed(m.p_default, 50.0)
    x = _state(m, 0.003, 0.001, rng, p)
    x[-4:] = 1e-9 * rng.standard_normal(4)
    assert np.allclose(m.rhs(m.mirror(x), None, p), m.mirror(m.rhs(x, None, p)), rtol=1e-9,
                       atol=1e-9 * np.abs(m.rhs(x, None, p)).max())


@pytest.mark.slow
def test_lateral_and_vertical_bump_stops_act_beyond_their_clearance(damper_cars, monkeypatch):
    """A lateral and a vertical bump stop between carbody and a frame: nothing within their clearance, then
    their stiffness, equal and opposite on the two bodies (the dampers beside them carry nothing at rest)."""
    monkeypatch.setenv("RAILHUNT_GENERATED", str(damper_cars[0]))
    m, base = load_model("yd_plain"), damper_cars[1]
    p, pb = m.with_speed(m.p_default, 30.0), base.with_speed(base.p_default, 30.0)
    c = next(b for b in m.structure.bodies if b.name == "c")
    par = m.parameter_dict(p)
    for coord, clear in (("y", 0.03), ("z", 0.04)):
        for d, force in ((0.5 * clear, 0.0), (clear + 0.01, -1.0e7 * 0.01)):
            x = np.zeros(m.nx)
            x[c.coordinates[coord]] = d
            acc = m.rhs(x, None, p)[c.rates[coord]] - base.rhs(x, None, pb)[c.rates[coord]]
            assert acc == pytest.approx(force / par["m_c"], abs=1e-9)


@pytest.mark.slow
def test_a_semi_active_law_switches_the_three_dimensional_cars_primary_stiffness(car):
    """The relative-yaw law on the car's k_px inputs (one per wheelset, from its spec's k = "k_px" elements):
    above its threshold a wheelset goes stiff, below it soft, and the run says how often and how long."""
    from railhunt.solvers.control.laws import SwitchingLaw
    from railhunt.solvers.control.semiactive import run_law

    law = SwitchingLaw("relative_yaw", k_lo=1.0e6, k_hi=3.646e6, threshold=0.001)
    r = run_law(car, car.p_default, car.u_default, law, 141.0, t_end=2.0)
    assert 0.0 < r.fraction_stiff < 1.0 and r.switches_per_s > 0.0
    assert len(car.input_indices("k_px")) == 4
