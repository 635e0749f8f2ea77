"""Vehicle spec files: the thesis models as specs equal the Python topologies, bad specs are one-line errors
naming file and key, and the new vehicles pass the invariants that hold by construction."""

from __future__ import annotations

import os
import shutil

import casadi as ca
import numpy as np
import pytest

from railhunt.modelgen.assembly.layouts import TOPOLOGIES, assemble
from railhunt.modelgen.assembly.spec import SPEC_DIR, SpecError, load_spec
from railhunt.modelgen.emit.functions import build_functions
from railhunt.modelgen.emit.printer import sx_from_sympy
from railhunt.modelgen.emit.writer import _input_scope, derive, generate_into, resolve
from railhunt.modelgen.options import CONSISTENT, THESIS
from railhunt.solvers import load_model
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.stability import equilibrium
from railhunt.solvers.runtime.model import Model
from railhunt.solvers.runtime.paths import PACKAGED_MODELS
from railhunt.tools.cli import main


def _regime_states(m: Model, rng, n=3):
    """States with every wheelset in tread, two-point and flange contact on either side (eq 2.44 bands)."""
    y_fc, band = m.flange_clearance(), m.two_point_band() or 1e-3
    xs = []
    for u in (0.002, y_fc + 0.5 * band, y_fc + 1.5 * band):
        for sign in (1, -1):
            for _ in range(n):
                x = np.zeros(m.nx)
                x += rng.normal(0, 1e-4, m.nx)
                for w in m.structure.wheelsets:
                    x[w.lateral] = sign * (u + rng.uniform(-1e-4, 1e-4))
                    if w.rail_left is not None:
                        x[w.rail_left] = x[w.rail_right] = 0.0
                    x[w.yaw] = rng.normal(0, 1e-3)
                xs.append(x)
    return xs


@pytest.mark.parametrize("name", ["truck", pytest.param("vehicle", marks=pytest.mark.slow)])
def test_thesis_spec_equals_the_python_topology(name):
    """The generated model (from its spec file) and the thesis topology written in Python give the same rhs and
    Jacobians to 1e-12 at random states in every contact regime."""
    funcs, _, _ = build_functions(assemble(TOPOLOGIES[name], THESIS), sx_from_sympy)
    m = load_model(name)
    rng = np.random.default_rng(3)
    p = m.p_default
    for x in _regime_states(m, rng):
        u = m.u_default * rng.uniform(0.5, 2.0, m.nu)
        for f in ("rhs", "jac_x", "jac_p", "jac_u"):
            a = np.array(funcs[f](x, u, p))
            b = np.array(m._vm_functions()[f](x, u, p))
            assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, np.max(np.abs(a))), f


@pytest.mark.slow
def test_equivalent_attachment_geometry_gives_the_same_model(tmp_path):
    """Axles at +-2 half-wheelbases of a truck with b halved are the thesis vehicle's axles at +-b."""
    spec = tmp_path / "vehicle_b2.toml"
    spec.write_text('extends = "vehicle"\nname = "vehicle_b2"\n[[trucks]]\nx = 1.0\naxles = [2.0, -2.0]\n'
                    '[[trucks]]\nx = -1.0\naxles = [2.0, -2.0]\n[values]\nb = 0.6475\n')
    funcs, pnames, _ = build_functions(derive(load_spec(spec), THESIS), sx_from_sympy)
    m = load_model("vehicle")
    assert pnames == m.param_names
    p2 = m.p_default.copy()
    p2[m.params["b"].index] = 0.6475
    rng = np.random.default_rng(5)
    for x in _regime_states(m, rng, n=1):
        np.testing.assert_allclose(np.array(funcs["rhs"](x, m.u_default, p2)).ravel(), m.rhs(x), rtol=1e-11,
                                   atol=1e-12)


def _element(name, kind, between, at=None, axis=None, **values) -> str:
    lines = ["[[elements]]", f'name = "{name}"', f'kind = "{kind}"', f"between = {list(between)!r}".replace("'", '"')]
    if axis:
        lines.append(f'axis = "{axis}"')
    if at:
        lines.append(f"at = {[list(map(float, r)) for r in at]!r}")
    lines += [f"{k} = {v!r}" for k, v in values.items()]
    return "\n".join(lines) + "\n"


def test_elements_at_the_thesis_attachment_points_are_the_thesis_suspension(tmp_path):
    """The thesis's suspension of the vehicle (consistent option set: reciprocal forces; a cone, so that the
    derivation is quick), written as [[elements]] at its attachment points with the built-in elements switched
    off: the primary springs and dampers of wheelset 1 (four at +-d_p), the secondary yaw of truck 1 as two
    longitudinal spring-dampers at +-1 m (k = k_spsi / 2), of truck 2 as a yaw spring-damper, truck 1's
    secondary lateral at h_cs below the carbody's centre of mass, every secondary vertical spring (at +-d_s),
    truck 1's centre plate and a bump stop, gives the same rhs and Jacobian at random states on a curved,
    irregular track (so with the track's offsets and headings at every body)."""
    from railhunt.modelgen import registry

    d = {n: registry.get(n).default for n in ("d_p", "b", "l_s", "h_cs", "d_s", "k_px", "c_px", "k_py", "c_py",
                                              "k_spsi", "c_spsi", "k_sy", "c_sy", "k_sz", "c_sz", "T_0", "C_0")}
    k_bs, d_bs = 2.0e6, 0.01
    base = 'extends = "vehicle_consistent"\nprofile = "conical"\nbump_stops = true\n'
    ref = tmp_path / "ref.toml"
    ref.write_text(base + f'name = "ref"\n[values]\nk_bs = {k_bs}\nd_bs = {d_bs}\n')
    text = base + ('name = "el"\n[values]\n"c_px@w1" = 0.0\n"c_py@w1" = 0.0\n"k_spsi@f1" = 0.0\n"c_spsi@f1" = 0.0\n'
                   '"k_spsi@f2" = 0.0\n"c_spsi@f2" = 0.0\n"k_sy@f1" = 0.0\n"c_sy@f1" = 0.0\nk_sz = 0.0\nc_sz = 0.0\n'
                   f'"T_0@f1" = 0.0\n"k_bs@f1" = 0.0\nk_bs = {k_bs}\nd_bs = {d_bs}\n')
    X = d["l_s"]
    for s, side in ((1, "l"), (-1, "r")):
        y = s * d["d_p"]
        text += _element(f"px_{side}", "spring_damper", ("w1", "f1"), [(0, y, 0), (d["b"], y, 0)], "x",
                         k=d["k_px"], c=d["c_px"])
        text += _element(f"py_{side}", "spring_damper", ("f1", "w1"), [(d["b"], y, 0), (0, y, 0)], "y",
                         k=d["k_py"], c=d["c_py"])
        text += _element(f"sx_{side}", "spring_damper", ("b1", "c"), [(0, s, 0), (X, s, 0)], "x",
                         k=d["k_spsi"] / 2, c=d["c_spsi"] / 2)
        for j, xt in ((1, X), (2, -X)):
            text += _element(f"sz{j}_{side}", "spring_damper", ("c", f"f{j}"), [(xt, s * d["d_s"], 0),
                             (0, s * d["d_s"], 0)], "z", k=d["k_sz"], c=d["c_sz"])
    text += _element("yaw2", "yaw_spring_damper", ("c", "b2"), k=d["k_spsi"], c=d["c_spsi"])
    text += _element("sy1", "spring_damper", ("f1", "c"), [(0, 0, 0), (X, 0, -d["h_cs"])], "y", k=2 * d["k_sy"],
                     c=2 * d["c_sy"])
    text += _element("cp1", "centre_plate", ("f1", "b1"), T_0=d["T_0"], C_0=d["C_0"])
    text += _element("bs1", "bump_stop", ("c", "f1"), [(X, 0, -d["h_cs"]), (0, 0, 0)], k=k_bs, clearance=d_bs)
    el = tmp_path / "el.toml"
    el.write_text(text)
    a_spec, b_spec = load_spec(ref), load_spec(el)
    assert len(b_spec.elements) == 14
    fa, pa, _ = build_functions(derive(a_spec, CONSISTENT), sx_from_sympy)
    fb, pb, _ = build_functions(derive(b_spec, CONSISTENT), sx_from_sympy)
    ma = load_model("vehicle_consistent")
    assert {"k_e@px_l", "T_0@cp1", "d_e@bs1", "k_e_yaw@yaw2"} <= set(pb)
    vals = {**{n: registry.default(n, a_spec.values) for n in pa}, **{n: registry.default(n, b_spec.values)
                                                                      for n in pb}}
    va = np.array([registry.default(n, a_spec.values) for n in pa])
    vb = np.array([vals[n] for n in pb])
    rng = np.random.default_rng(17)
    names = [s for s in ma.input_names]
    track = [i for i, n in enumerate(names) if n.startswith("trk_")]
    for trial in range(6):
        x = rng.normal(0, 2e-3, ma.nx)
        ua = ma.u_default.copy()
        ua[track] = rng.normal(0, 2e-3, len(track))
        ub = ua.copy()
        ub[ma.input_indices("k_px")[0]] = ub[ma.input_indices("k_py")[0]] = 0.0
        if trial % 2:  # the bump stop and the centre plate's slipping branch
            x[ma.structure.bodies_of("truck_frame")[0].coordinates["y"]] = 0.02 * (1 if trial % 4 == 1 else -1)
        for f in ("rhs", "jac_x"):
            a, b = np.array(fa[f](x, ua, va)), np.array(fb[f](x, ub, vb))
            assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, np.max(np.abs(a))), (f, trial)


BAD = [
    ("unknown-key", 'name = "v"\nwheels = 4\n', "wheels: unknown key"),
    ("missing-name", 'layout = "trucks"\n', "name: missing"),
    ("bad-name", 'name = "My Vehicle"\n', "name: 'My Vehicle' must be"),
    ("unknown-layout", 'name = "v"\nlayout = "tram"\n', "layout: 'tram'"),
    ("unknown-profile", 'name = "v"\nprofile = "s1002x"\n[[trucks]]\nx = 0.0\naxles = [1.0, -1.0]\n', "profile"),
    ("unknown-options", 'name = "v"\noptions = "fast"\n', "options: 'fast'"),
    ("no-trucks", 'name = "v"\nlayout = "trucks"\n', "trucks: missing or empty"),
    ("axles-empty", 'name = "v"\n[[trucks]]\nx = 0.0\naxles = []\n', "trucks[0].axles"),
    ("duplicate-axles", 'name = "v"\n[[trucks]]\nx = 0.0\naxles = [1.0, 1.0]\n', "two axles at the same position"),
    ("duplicate-trucks", 'name = "v"\n[carbody]\nfree = true\n[[trucks]]\nx = 1.0\naxles = [1.0, -1.0]\n'
     '[[trucks]]\nx = 1.0\naxles = [1.0, -1.0]\n', "two trucks at the same position"),
    ("truck-key", 'name = "v"\n[[trucks]]\nx = 0.0\naxles = [1.0, -1.0]\nwheelbase = 2.5\n', "trucks[0].wheelbase"),
    ("unknown-parameter", 'extends = "truck"\nname = "v"\n[values]\nm_frame = 4000.0\n', "values.m_frame"),
    ("non-positive-mass", 'extends = "truck"\nname = "v"\n[values]\nm_f = 0.0\n', "values.m_f"),
    ("negative-stiffness", 'extends = "truck"\nname = "v"\n[values]\nk_sy = -1.0\n', "values.k_sy"),
    ("unknown-body", 'extends = "truck"\nname = "v"\n[values]\n"m_f@f3" = 4000.0\n', "unknown body 'f3'"),
    ("not-per-body", 'extends = "truck"\nname = "v"\n[values]\n"m_c@f1" = 4000.0\n', "cannot differ per truck"),
    ("not-a-number", 'extends = "truck"\nname = "v"\n[values]\nm_f = "heavy"\n', "must be a number"),
    ("no-restoring", 'extends = "vehicle"\nname = "v"\n[values]\nk_sy = 0.0\nc_sy = 0.0\n',
     "no restoring connection"),
    ("extends-missing", 'extends = "tram"\nname = "v"\n', "extends: no shipped spec or file 'tram'"),
    ("not-toml", 'name = "v\n', "not valid TOML"),
    ("fixed-carbody-two-trucks", 'extends = "vehicle"\nname = "v"\n[carbody]\nfree = false\n', "carbody.free"),
    ("wagon-with-trucks", 'extends = "vehicle"\nname = "v"\nlayout = "wagon"\n', "a wagon has no trucks"),
    ("wagon-one-axle", 'name = "v"\nlayout = "wagon"\naxles = [0.0]\n', "at least two axles"),
    ("wagon-per-body", 'extends = "wagon_2axle"\nname = "v"\n[values]\n"c_px@w1" = 1.0\n', "per-body values need"),
    ("profile-table-key", 'extends = "wheelset"\nname = "v"\nprofile = { wheel = "S1002", rail = "UIC60", '
     'gage = 1.4 }\n', "profile.gage: unknown key"),
    ("profile-table-no-rail", 'extends = "wheelset"\nname = "v"\nprofile = { wheel = "S1002" }\n', "profile.rail"),
    ("profile-table-creep", 'extends = "wheelset"\nname = "v"\nprofile = { wheel = "S1002", rail = "UIC60", '
     'creep = "polach" }\n', "profile.creep"),
    ("profile-table-range", 'extends = "wheelset"\nname = "v"\nprofile = { wheel = "S1002", rail = "UIC60", '
     'gauge = 3.0 }\n', "profile.gauge"),
    ("profile-table-inclination", 'extends = "wheelset"\nname = "v"\nprofile = { wheel = "S1002", rail = "UIC60", '
     'inclination = "1:0" }\n', "profile.inclination"),
    ("profile-table-missing-file", 'extends = "wheelset"\nname = "v"\nprofile = { wheel = "nowhere.prw", '
     'rail = "UIC60" }\n', "profile.wheel"),
    ("derivation-unknown", 'extends = "wheelset"\nname = "v"\n[derivation]\ngravity = "none"\n',
     "derivation.gravity"),
    ("derivation-type", 'extends = "wheelset"\nname = "v"\n[derivation]\nsmall_angles = "yes"\n',
     "derivation.small_angles"),
    ("derivation-choice", 'extends = "wheelset"\nname = "v"\n[derivation]\ncreep_law = "kalker"\n',
     "derivation.creep_law"),
    ("element-unknown-body", 'extends = "vehicle"\nname = "v"\n[[elements]]\nname = "yd"\nkind = "spring_damper"\n'
     'axis = "x"\nbetween = ["f3", "c"]\nc = 1e5\n', "elements.yd.between: unknown body 'f3'"),
    ("element-itself", 'extends = "vehicle"\nname = "v"\n[[elements]]\nname = "yd"\nkind = "spring_damper"\n'
     'between = ["f1", "f1"]\nc = 1e5\n', "connects 'f1' to itself"),
    ("element-kind", 'extends = "vehicle"\nname = "v"\n[[elements]]\nname = "yd"\nkind = "damper"\n'
     'between = ["f1", "c"]\n', "elements.yd.kind: 'damper'"),
    ("element-negative", 'extends = "vehicle"\nname = "v"\n[[elements]]\nname = "yd"\nkind = "spring_damper"\n'
     'between = ["f1", "c"]\nc = -1e5\n', "elements.yd.c"),
    ("element-duplicate", 'extends = "vehicle"\nname = "v"\n[[elements]]\nname = "f1"\nkind = "spring_damper"\n'
     'between = ["f1", "c"]\nc = 1e5\n', "'f1' is already a body or element name"),
    ("element-vertical-no-roll", 'extends = "wagon_2axle"\nname = "v"\n[[elements]]\nname = "z1"\n'
     'kind = "spring_damper"\naxis = "z"\nbetween = ["w1", "c"]\nk = 1e5\n', "needs a body that rolls"),
    ("element-does-nothing", 'extends = "vehicle"\nname = "v"\n[[elements]]\nname = "yd"\n'
     'kind = "yaw_spring_damper"\nbetween = ["b1", "c"]\n', "does nothing"),
    ("element-points", 'extends = "vehicle"\nname = "v"\n[[elements]]\nname = "yd"\nkind = "spring_damper"\n'
     'between = ["f1", "c"]\nat = [[0.0, 1.2], [7.2, 1.2, 0.0]]\nc = 1e5\n', "elements.yd.at"),
    ("carbody-dofs", 'extends = "vehicle"\nname = "v"\n[carbody]\ndofs = ["lateral", "pitch"]\n', "carbody.dofs"),
    ("wheelset-profile-body", 'extends = "truck"\nname = "v"\n[wheelset_profiles]\nw3 = "conical"\n',
     "wheelset_profiles.w3: unknown wheelset"),
    ("wheelset-profile-table", 'extends = "truck"\nname = "v"\n[wheelset_profiles]\nw2 = { wheel = "S1002" }\n',
     "wheelset_profiles.w2.rail"),
    ("element-key", 'extends = "vehicle"\nname = "v"\n[[elements]]\nname = "yd"\nkind = "spring_damper"\n'
     'between = ["f1", "c"]\ndamping = 1e5\n', "elements[0].damping: unknown key"),
]


@pytest.mark.parametrize("text, culprit", [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_spec_is_one_line_naming_file_and_key(tmp_path, monkeypatch, capsys, text, culprit):
    f = tmp_path / "my_vehicle.toml"
    f.write_text(text)
    out = tmp_path / "models"
    monkeypatch.chdir(tmp_path)
    assert main(["regenerate-model", "--spec", str(f), "--models-dir", str(out)]) == 2
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert len(err) == 1 and "my_vehicle.toml" in err[0] and culprit in err[0], err
    assert not out.exists()
    with pytest.raises(SpecError):
        load_spec(f)


def test_at_least_twelve_kinds_of_bad_spec():
    assert len(BAD) >= 12


def test_every_shipped_spec_is_generated_and_named_in_its_manifest():
    for path in sorted(SPEC_DIR.glob("*.toml")):
        m = load_model(path.stem)
        assert m.manifest["spec"] == path.name
        assert resolve(path.stem).name == path.stem


def test_per_body_values_and_names(capsys):
    m = load_model("vehicle_mixed")
    assert {"m_f", "m_f@f1", "I_fz@f1", "c_px@w1", "c_px@w2"} <= set(m.param_names)
    assert m.p_default[m.params["m_f@f1"].index] == 6500.0 and m.p_default[m.params["m_f"].index] == 4041.0
    k = m.input_indices("k_px")
    assert list(m.u_default[k]) == [2.85e6, 2.85e6, 9.12e5, 9.12e5]
    p = m.parameters({"m_f": 5000.0})  # the model-wide name sets every body's value
    assert p[m.params["m_f@f1"].index] == p[m.params["m_f"].index] == 5000.0
    p = m.parameters({"m_f@f1": 7000.0})
    assert p[m.params["m_f@f1"].index] == 7000.0 and p[m.params["m_f"].index] == 4041.0
    # the same vehicle with equal bogies is the thesis vehicle
    veh = load_model("vehicle")
    q = m.parameters({"m_f@f1": 4041.0, "I_fz@f1": 3371.0, "c_px@w1": 8376.9, "c_px@w2": 8376.9})
    u = veh.u_default
    x = veh.initial_state()
    pv = veh.p_default
    np.testing.assert_allclose(m.rhs(x, u, q), veh.rhs(x, u, pv), rtol=1e-12, atol=1e-12)
    assert main(["parameters", "--model", "vehicle_mixed"]) == 0
    assert "m_f@f1" in capsys.readouterr().out


NEW = ["vehicle_3axle", "vehicle_mixed", "wagon_2axle", "bogie_bumpstops", "vehicle_bolsterless",
       "vehicle_yaw_dampers"]


@pytest.mark.parametrize("name", NEW)
def test_new_vehicle_invariants(name):
    m = load_model(name)
    p, u = m.p_default, m.u_default
    xe = equilibrium(m, p, u)
    assert np.max(np.abs(m.rhs(xe, u, p))) < 1e-9
    np.testing.assert_allclose(m.mirror(xe), xe, atol=1e-12)  # the centred equilibrium is symmetric
    rng = np.random.default_rng(11)
    for x in _regime_states(m, rng, n=1):
        np.testing.assert_allclose(m.rhs(m.mirror(x), u, p), m.mirror(m.rhs(x, u, p)), rtol=1e-9, atol=1e-9)
    x = xe + rng.normal(0, 1e-4, m.nx)
    J = m.jac_x(x, u, p)
    h = 1e-7
    fd = np.column_stack([(m.rhs(x + h * e, u, p) - m.rhs(x - h * e, u, p)) / (2 * h) for e in np.eye(m.nx)])
    assert np.max(np.abs(J - fd)) <= 1e-5 * max(1.0, np.max(np.abs(J)))
    r = critical_speeds(m, p, u)
    assert r.critical_speed_mps is not None and 5 < r.critical_speed_mps < 150


def test_the_manifest_lists_a_specs_elements_with_their_parameters():
    """vehicle_yaw_dampers' four dampers, as its spec file gives them, from the model's structure alone."""
    import tomllib

    raw = tomllib.loads((SPEC_DIR / "vehicle_yaw_dampers.toml").read_text())["elements"]
    m = load_model("vehicle_yaw_dampers")
    els = {e.name: e for e in m.structure.elements}
    assert sorted(els) == sorted(e["name"] for e in raw)
    for e in raw:
        got = els[e["name"]]
        assert (got.kind, got.axis, got.bodies) == (e["kind"], e["axis"], tuple(e["between"]))
        np.testing.assert_allclose(np.array(got.points_m), np.array(e["at"]))
        assert got.parameters["c_e"] == f"c_e@{e['name']}"
        info = m.params[got.parameters["c_e"]]
        assert m.p_default[info.index] == e["c"] and f"element {e['name']}" in info.meaning
    assert load_model("vehicle").structure.elements == ()


@pytest.mark.slow
@pytest.mark.parametrize("name", ["vehicle_3axle", "wagon_2axle", "bogie_bumpstops", "vehicle_mixed"])
def test_new_vehicle_through_the_nonlinear_analyses(name, tmp_path, capsys):
    """A bifurcation start, a thesis-method run each side of the linear onset, a semi-active run and the speed
    schedule, each through the same entry points as the thesis's vehicles."""
    import json

    from railhunt.solvers.control.laws import SwitchingLaw
    from railhunt.solvers.control.semiactive import run_law
    from railhunt.solvers.dynamics.continuation import continue_orbits
    from railhunt.solvers.dynamics.nonlinear import classify

    m = load_model(name)
    vc = critical_speeds(m).critical_speed_mps
    # the branch's start (the command's ramp fallback for a subcritical branch is tested on the thesis models)
    b = continue_orbits(m, n_points=1)
    assert b.hopf_speed_mps == pytest.approx(vc, rel=1e-6) and len(b.points) >= 1, b.status
    # the first orbit is as small as asked on the wheelset that hunts (vehicle_mixed: the rear bogie's w3)
    assert b.points[0].amplitude_m == pytest.approx(2e-4, rel=0.05)
    assert b.amplitude_wheelset == ("w3" if name == "vehicle_mixed" else "w1")
    q = m.p_default.copy()
    q[m.speed_index] = 0.7 * vc
    low = classify(m, q, m.u_default, t_end=4.0)
    assert low.verdict == "decaying", low
    q[m.speed_index] = 1.3 * vc   # above the onset the centred equilibrium is unstable
    assert classify(m, q, m.u_default).verdict != "decaying"
    law = SwitchingLaw("relative_yaw", 2.85e5, 2.85e6, threshold=0.001)
    run = run_law(m, m.p_default, m.u_default, law, 0.9 * vc, t_end=2.0)
    assert 0.0 <= run.fraction_stiff <= 1.0 and run.switches_per_s >= 0.0
    assert main(["schedule-stiffness", "speed", "--model", name, "--speeds", "20", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["points"][0]["k_px"] > 0


@pytest.mark.slow
def test_time_schedules_on_new_vehicles(capsys):
    """``schedule-stiffness time`` on the two-axle wagon converges (IPOPT Solve_Succeeded) and its answer decays on
    the exact model; on the bump-stop bogie, whose rigid rails have no states, the tread constraints take the
    rails' rest positions from the track inputs (they indexed a missing rail state and stopped).  The wagon runs
    with k_py = 5.84e5 N/m: with its own 1.2e6 it is in its carbody instability at 30 m/s (19-39.5 m/s), where
    no k_px schedule decays and the command says the problem is infeasible."""
    import json

    assert main(["schedule-stiffness", "time", "--model", "wagon_2axle", "--control-dt", "0.2", "--set",
                 "k_py=5.84e5", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["success"] and d["ipopt_status"] == "Solve_Succeeded", d["ipopt_status"]
    assert d["comparison"][0]["name"] == "optimal schedule" and d["comparison"][0]["decayed"]
    assert d["verified"] and d["comparison"][0]["decay_ratio"] <= 1.1
    rc = main(["schedule-stiffness", "time", "--model", "bogie_bumpstops", "--control-dt", "0.2", "--max-iter", "5",
               "--json"])
    d = json.loads(capsys.readouterr().out)
    assert d["ipopt_iterations"] <= 5 and d["comparison"][0]["name"] == "optimal schedule"
    # the exit status says whether the exact model confirmed the (here unfinished) answer
    assert rc == (0 if d["verified"] else 1)


@pytest.mark.slow
def test_a_vehicle_whose_rear_bogie_hunts_is_measured_on_the_rear_bogie():
    """vehicle_mixed's heavier, stiffer front bogie stays nearly still in the hunting mode (its leading wheelset
    moves 1.3 % as much as the rear bogie's), so the analyses measure the wheelset that hunts.  Above the linear
    onset the centred equilibrium is unstable: the response to the thesis disturbance cannot be called decaying
    (watching the leading wheelset, below the 10 um floor, it was, up to 35.9 m/s); and the branch's first orbit
    is the small one asked for, 0.2 mm on that wheelset (normalised on the leading wheelset it was 15 mm on the
    rear bogie, in flange contact, and CVODES gave up on it)."""
    from railhunt.solvers.dynamics.nonlinear import classify
    from railhunt.solvers.dynamics.stability import hunting_wheelset

    m = load_model("vehicle_mixed")
    vc = critical_speeds(m).critical_speed_mps
    q = m.p_default.copy()
    q[m.speed_index] = 1.05 * vc
    assert hunting_wheelset(m, q, m.u_default).body == "w3"
    assert classify(m, q, m.u_default).verdict == "sustained"
    # the branch's first orbit: test_new_vehicle_through_the_nonlinear_analyses
    # the thesis's vehicle keeps its leading wheelset
    veh = load_model("vehicle")
    assert hunting_wheelset(veh, veh.parameters(V=31.0), veh.u_default).body == "w1"


@pytest.mark.slow
def test_a_failed_shooting_integration_is_a_result_not_a_crash(capfd, monkeypatch):
    """A shooting integration that hits CVODES's step cap (forced here by a cap of 200, far below one hunting
    period's 1-3 thousand steps): the command reports it in the branch status with exit status 0, and CasADi's
    dump of the failed call's inputs stays off the terminal."""
    import json

    from railhunt.solvers.dynamics import shooting

    monkeypatch.setattr(shooting, "SHOOTING_MAX_STEPS", 200)
    assert main(["bifurcation", "--model", "vehicle_mixed", "--points", "1", "--json"]) == 0
    out, err = capfd.readouterr()
    assert "Input 0 (x0)" not in err
    b = json.loads(out)
    assert b["linear_critical_speed_mps"] == pytest.approx(critical_speeds(load_model("vehicle_mixed"))
                                                           .critical_speed_mps, rel=1e-6)
    assert not b["branch"] and "shooting integration failed" in b["status"]


@pytest.mark.slow
def test_a_spec_vehicle_generates_into_a_folder(tmp_path):
    # how long it takes is measured in benchmarks/bench_specs.py, not asserted (a loaded machine stretches it)
    generate_into("vehicle_3axle", None, tmp_path)
    assert (tmp_path / "manifest.json").exists()
    assert ca.Function.load(str(tmp_path / "rhs.casadi")).size_in(0) == (6 * 6 + 2 * 6 + 6, 1)  # 6 axles, 2 trucks


@pytest.mark.parametrize("rigid_name, flexible_spec", [
    ("wheelset_conical_rigid", None),
    ("truck_conical_rigid", 'extends = "truck"\nname = "truck_conical_flexible"\nprofile = "conical"\n'),
])
def test_rigid_track_is_the_limit_of_ever_stiffer_rails(rigid_name, flexible_spec, tmp_path, monkeypatch):
    """The rigid-track model (no rail states) is what the flexible-rail model tends to as k_rail grows: the
    rail's deflection, and with it its effect on the critical speed, falls as 1/k_rail."""
    rigid = Model(rigid_name)
    if flexible_spec is None:
        flex = load_model("wheelset_conical")
    else:
        spec = tmp_path / "flex.toml"
        spec.write_text(flexible_spec)
        out = tmp_path / "models" / "truck_conical_flexible"
        out.mkdir(parents=True)
        generate_into(str(spec), None, out)
        shutil.copytree(PACKAGED_MODELS / rigid_name, tmp_path / "models" / rigid_name)
        monkeypatch.setenv("RAILHUNT_GENERATED", str(tmp_path / "models"))
        flex = load_model("truck_conical_flexible")
    assert rigid.nx == flex.nx - 2 * len(flex.structure.wheelsets)
    assert all(w.rail_left is None for w in rigid.structure.wheelsets)
    v_rigid = critical_speeds(rigid).critical_speed_mps
    gaps = [abs(critical_speeds(flex, flex.parameters(k_rail=k)).critical_speed_mps / v_rigid - 1)
            for k in (1e10, 1e12)]
    assert gaps[1] < 1e-4 and gaps[1] < 0.1 * gaps[0], gaps


def test_rigid_track_with_two_point_contact_is_refused(tmp_path):
    f = tmp_path / "x.toml"
    f.write_text('extends = "truck"\nname = "x"\ntrack = "rigid"\n')
    with pytest.raises(SpecError, match="x.toml: track: rigid track needs a profile without two-point contact"):
        load_spec(f)


def _generate(tmp_path, text: str):
    """A model generated from a spec text into its own folder, loaded from there (VM functions: exact)."""
    spec = tmp_path / "spec.toml"
    spec.write_text(text)
    name = load_spec(spec).name
    out = tmp_path / "models" / name
    out.mkdir(parents=True)
    generate_into(str(spec), None, out)
    old = os.environ.get("RAILHUNT_GENERATED")
    os.environ["RAILHUNT_GENERATED"] = str(tmp_path / "models")
    try:
        return Model(name, backend="vm")
    finally:
        if old is None:
            del os.environ["RAILHUNT_GENERATED"]
        else:
            os.environ["RAILHUNT_GENERATED"] = old


def _params_like(m: Model, ref: Model) -> np.ndarray:
    """m's parameter vector with every value ``ref`` shares taken from ``ref``."""
    p = m.p_default.copy()
    for n in m.param_names:
        if n in ref.params:
            p[m.params[n].index] = ref.p_default[ref.params[n].index]
    return p


def test_flange_spring_adds_exactly_its_force_beyond_the_clearance(tmp_path):
    cone = load_model("wheelset_conical")
    fl = _generate(tmp_path, 'extends = "wheelset_conical"\nname = "cone_flange"\nprofile = "conical_flange"\n')
    p = _params_like(fl, cone)
    k_fl, y_fc = p[fl.params["k_fl"].index], p[fl.params["y_fc"].index]
    m_w, c_rail = p[fl.params["m_w"].index], p[fl.params["c_rail"].index]
    s = fl.structure.wheelsets[0]
    for y, yrl, yrr in ((0.004, 1e-5, -2e-5), (0.0095, 3e-5, 1e-5), (-0.011, -1e-5, -4e-5)):
        x = np.array([y, 1e-3, 0.02, -0.01, yrl, yrr])
        d = fl.rhs(x, cone.u_default, p) - cone.rhs(x, cone.u_default, cone.p_default)
        u_l, u_r = y - yrl, yrr - y
        f = k_fl * (max(u_l - y_fc, 0.0) - max(u_r - y_fc, 0.0))  # pushes the wheelset away from the flange
        expect = np.zeros(6)
        expect[s.lateral_rate] = -f / m_w
        expect[s.rail_left] = k_fl * max(u_l - y_fc, 0.0) / c_rail
        expect[s.rail_right] = -k_fl * max(u_r - y_fc, 0.0) / c_rail
        np.testing.assert_allclose(d, expect, rtol=1e-9, atol=1e-9 * max(1.0, abs(f)))
        regime = fl.outputs(x, cone.u_default, p)["regime_w1"]
        assert regime == (2 if u_l > y_fc else 4 if u_r > y_fc else 0)


def test_bump_stop_acts_only_beyond_its_clearance(tmp_path):
    bb = load_model("bogie_bumpstops")
    free = _generate(tmp_path, 'extends = "bogie_bumpstops"\nname = "bogie_nostops"\nbump_stops = false\n')
    p = _params_like(free, bb)
    k_bs, d_bs = bb.p_default[bb.params["k_bs"].index], bb.p_default[bb.params["d_bs"].index]
    mass = bb.p_default[bb.params["m_f"].index] + bb.p_default[bb.params["m_b"].index]
    frame = bb.structure.bodies_of("truck_frame")[0]
    for y_f in (0.01, 0.025, -0.031):
        x = np.zeros(bb.nx)
        x[frame.coordinates["y"]] = y_f
        d = bb.rhs(x) - free.rhs(x, free.u_default, p)
        f = k_bs * (max(y_f - d_bs, 0.0) + min(y_f + d_bs, 0.0))
        expect = np.zeros(bb.nx)
        expect[frame.rates["y"]] = -f / mass
        np.testing.assert_allclose(d, expect, rtol=1e-9, atol=1e-9)


def test_a_locked_centre_plate_is_the_bolsterless_bogie():
    """With the centre plate never breaking away (T_0 huge) and its viscous band ever stiffer (C_0), the bolster
    yaws with the frame: the thesis vehicle then is the bolsterless one whose frames carry the bolsters' mass and
    yaw inertia."""
    veh, bl = load_model("vehicle"), load_model("vehicle_bolsterless")
    assert bl.nx == veh.nx - 2 * 2 and not bl.structure.bodies_of("bolster")
    p = bl.parameters(m_f=4041.0 + 365.0, I_fz=3371.0 + 337.0)
    v_bl = critical_speeds(bl, p).critical_speed_mps
    gaps = [abs(critical_speeds(veh, veh.parameters(T_0=1e8, C_0=c0)).critical_speed_mps / v_bl - 1)
            for c0 in (1e9, 1e11)]
    assert gaps[1] < 1e-5 and gaps[1] < gaps[0], gaps


@pytest.mark.slow
def test_a_three_axle_bogie_with_its_middle_axle_uncoupled_keeps_free_wheelsets_and_nears_the_two_axle_one(
        tmp_path):
    """vehicle_3axle with the thesis vehicle's carbody and frames, and the middle axle's primary springs and
    dampers set to zero (k_px, k_py inputs; c_px, c_py per body).  The middle wheelsets then feel nothing of
    their frames, so the Jacobian is block-triangular and its spectrum holds, exactly and twice, that of a
    wheelset without suspension on the same flexible rails.  The frames still feel the middle wheelsets: a
    frame rolls with the mean of its wheelsets' rolls (the gravity term of its lateral balance), so the rest
    of the spectrum is close to the thesis vehicle's, not equal (1/3 instead of 1/2 of each outer roll)."""
    from scipy.optimize import linear_sum_assignment

    from railhunt.modelgen import registry

    def linear(spec_text, name, zero_inputs, V=30.0):
        path = tmp_path / f"{name}.toml"
        path.write_text(spec_text)
        vspec = load_spec(path)
        aspec = derive(vspec, THESIS)
        funcs, pnames, _ = build_functions(aspec, sx_from_sympy)
        p = np.array([V if n == "V" else registry.default(n, vspec.values) for n in pnames])
        track = {s.name for t in aspec.tracks for s in t.symbols.values()}   # perfect track: zero inputs
        u = np.array([0.0 if s.name in track or s.name in zero_inputs
                      else registry.default(_input_scope(s.name), vspec.values) for s in aspec.inputs])
        x = np.zeros(len(aspec.states))
        for _ in range(30):   # the centred equilibrium (the rails sit a few um out), by Newton
            f = np.array(funcs["rhs"](x, u, p)).ravel()
            x = x - np.linalg.solve(np.array(funcs["jac_x"](x, u, p)), f)
        assert np.max(np.abs(np.array(funcs["rhs"](x, u, p)))) < 1e-8
        return np.linalg.eigvals(np.array(funcs["jac_x"](x, u, p)))

    def match(a, b):
        """Pairs (i, j) of a[i] and b[j] nearest overall, and their relative distances."""
        cost = np.abs(a[:, None] - b[None, :]) / (1.0 + np.abs(b[None, :]))
        rows, cols = linear_sum_assignment(cost)
        return rows, cols, cost[rows, cols]

    thesis = 'm_c = 31900.0\nm_f = 4041.0\nI_fz = 3371.0\n'
    three = linear('extends = "vehicle_3axle"\nname = "v3_uncoupled"\n[values]\n' + thesis +
                   '"c_px@w2" = 0.0\n"c_py@w2" = 0.0\n"c_px@w5" = 0.0\n"c_py@w5" = 0.0\n', "v3_uncoupled",
                   {"k_px2", "k_py2", "k_px5", "k_py5"})
    ws = load_model("wheelset")     # the same contact and parameters; its suspension to ground set to zero
    p = ws.parameters({"V": 30.0, "c_px": 0.0, "c_py": 0.0})
    u = ws.u_default.copy()
    u[ws.input_indices("k_px") + ws.input_indices("k_py")] = 0.0
    free = np.linalg.eigvals(ws.jac_x(equilibrium(ws, p, u), u, p))
    rows, _, err = match(three, np.concatenate([free, free]))
    assert err.max() < 1e-9, err.max()
    rest = np.delete(three, rows)
    veh = load_model("vehicle")
    pv = veh.parameters({"V": 30.0})
    two = np.linalg.eigvals(veh.jac_x(equilibrium(veh, pv, veh.u_default), veh.u_default, pv))
    assert len(rest) == len(two)
    _, _, err = match(rest, two)
    assert err.max() < 1e-3, err.max()


@pytest.mark.slow
def test_a_carbody_without_roll_is_the_limit_of_ever_stiffer_roll_springs(tmp_path):
    """``[carbody] dofs`` without roll holds the carbody's roll at zero: what the free carbody tends to as its
    secondary vertical springs (the roll stiffness 2 k_sz d_s^2 per truck) stiffen, the gap in the linear critical
    speed falling as 1/k_sz (a cone, so that the derivation is quick)."""
    base = 'extends = "vehicle"\nprofile = "conical"\n'
    no_roll = _generate(tmp_path, base + 'name = "cone_noroll"\n[carbody]\nfree = true\ndofs = ["yaw", "lateral"]\n')
    roll = _generate(tmp_path, base + 'name = "cone_roll"\n')
    assert roll.nx == no_roll.nx + 2 and "phi" not in no_roll.structure.carbody.coordinates
    assert set(no_roll.structure.carbody.coordinates) == {"y", "psi"}
    v0 = critical_speeds(no_roll).critical_speed_mps
    gaps = [abs(critical_speeds(roll, roll.parameters(k_sz=k)).critical_speed_mps / v0 - 1) for k in (3.8e7, 3.8e9)]
    assert gaps[1] < 1e-3 and gaps[1] < 0.03 * gaps[0], gaps


@pytest.mark.slow
def test_wheelsets_with_their_own_profiles(tmp_path):
    """``wheelset_profiles``: a truck whose leading wheelset has a cone and whose trailing one the thesis's new wheel.
    Each wheelset's balances (and the rails under it) are those of the truck with that profile on every axle, the
    frame's yaw balance (suspension only) that of both; the structure gives each wheelset its own flange."""
    mixed = _generate(tmp_path, 'extends = "truck"\nname = "truck_mixed_profiles"\n'
                                '[wheelset_profiles]\nw1 = "conical"\n')
    cone_spec = tmp_path / "cone.toml"
    cone_spec.write_text('extends = "truck"\nname = "truck_cone"\nprofile = "conical"\n')
    cone_f, cone_p, _ = build_functions(derive(load_spec(cone_spec), THESIS), sx_from_sympy)
    new = load_model("truck")
    w1, w2 = mixed.structure.wheelsets
    assert w1.flange_clearance is None and w2.flange_clearance == "y_fc"
    assert mixed.flange_clearance() == pytest.approx(new.flange_clearance())
    assert mixed.param_names == new.param_names
    rows = {"cone": [w1.lateral_rate, w1.yaw_rate, w1.rail_left, w1.rail_right],
            "new": [w2.lateral_rate, w2.yaw_rate, w2.rail_left, w2.rail_right]}
    frame_yaw = mixed.structure.bodies_of("truck_frame")[0].rates["psi"]
    rng = np.random.default_rng(23)
    pc = np.array([new.p_default[new.params[n].index] for n in cone_p])
    for x in _regime_states(new, rng, n=1):
        u = new.u_default
        a = mixed.rhs(x, u)
        b = np.array(cone_f["rhs"](x, u, pc)).ravel()
        c = new.rhs(x, u)
        np.testing.assert_allclose(a[rows["cone"]], b[rows["cone"]], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(a[rows["new"]], c[rows["new"]], rtol=1e-12, atol=1e-12)
        assert a[frame_yaw] == pytest.approx(c[frame_yaw], rel=1e-12, abs=1e-12)
        assert mixed.outputs(x, u)["regime_w1"] == 0  # a cone knows no flange
    J = mixed.jac_x(x, u)
    h = 1e-7
    fd = np.column_stack([(mixed.rhs(x + h * e, u) - mixed.rhs(x - h * e, u)) / (2 * h) for e in np.eye(mixed.nx)])
    assert np.max(np.abs(J - fd)) <= 1e-5 * max(1.0, np.max(np.abs(J)))
