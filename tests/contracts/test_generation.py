"""Deterministic, atomic, checked generation; the loader refuses what does not match its manifest."""

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from railhunt.modelgen.assembly.spec import SPEC_DIR
from railhunt.modelgen.emit import writer as emit
from railhunt.modelgen.options import THESIS
from railhunt.solvers.runtime.model import Model, ModelError, library_hash
from railhunt.tools.cli import main


def test_generation_is_deterministic(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir()
    b.mkdir()
    emit.generate_into("wheelset_conical", THESIS, a)
    emit.generate_into("wheelset_conical", THESIS, b)
    for f in sorted(a.iterdir()):
        assert f.read_bytes() == (b / f.name).read_bytes(), f.name
    # and equal to what is committed
    for f in sorted(a.iterdir()):
        assert f.read_bytes() == (emit.GENERATED / "wheelset_conical" / f.name).read_bytes(), f.name


def test_check_fails_after_a_change_to_the_source(tmp_path, capsys):
    assert main(["regenerate-model", "wheelset_conical", "--check", "--full"]) == 0
    assert main(["regenerate-model", "wheelset_conical", "--check"]) == 0
    # the same model from an edited spec: a changed default damping
    spec = tmp_path / "wheelset_conical.toml"
    spec.write_text((SPEC_DIR / "wheelset_conical.toml").read_text().replace("c_px = 83760.0", "c_px = 1234.5"))
    root = tmp_path / "models"
    shutil.copytree(emit.GENERATED / "wheelset_conical", root / "wheelset_conical")
    for full in ([], ["--full"]):
        assert main(["regenerate-model", "--spec", str(spec), "--check", "--models-dir", str(root), *full]) == 1
        out = capsys.readouterr()
        assert "STALE" in out.out and "wheelset_conical" in out.err


def test_quick_check_detects_a_changed_source_file_and_a_tampered_c_file(tmp_path, monkeypatch):
    emit.regenerate("wheelset_conical", THESIS, target_root=tmp_path, log=lambda s: None)
    assert emit.check("wheelset_conical", THESIS, target_root=tmp_path, full=False) == []
    c = tmp_path / "wheelset_conical" / "wheelset_conical.c"
    c.write_text(c.read_text() + "/* edited */\n")
    assert emit.check("wheelset_conical", THESIS, target_root=tmp_path, full=False) == ["wheelset_conical.c (sha256)"]
    monkeypatch.setattr(emit, "source_hash", lambda spec, opts: "0" * 64)  # as after an edit of modelgen
    assert "manifest.json (source hash)" in emit.check("wheelset_conical", THESIS, target_root=tmp_path, full=False)


def test_regeneration_is_atomic_on_failure(tmp_path, monkeypatch):
    emit.regenerate("wheelset_conical", THESIS, target_root=tmp_path, log=lambda s: None)
    before = {f.name: f.read_bytes() for f in (tmp_path / "wheelset_conical").iterdir()}

    def boom(*a, **k):
        raise RuntimeError("interrupted")

    monkeypatch.setattr(emit, "build_functions", boom)
    with pytest.raises(RuntimeError):
        emit.regenerate("wheelset_conical", THESIS, target_root=tmp_path, log=lambda s: None)
    after = {f.name: f.read_bytes() for f in (tmp_path / "wheelset_conical").iterdir()}
    assert before == after
    assert [p.name for p in tmp_path.iterdir()] == ["wheelset_conical"]


def test_corrupted_library_is_refused(tmp_path):
    bad = tmp_path / "libwheelset_conical.so"
    bad.write_bytes(b"\x7fELF this is not a library")
    with pytest.raises(ModelError, match="corrupted"):
        Model("wheelset_conical", library=bad)


@pytest.mark.skipif(shutil.which("cc") is None and shutil.which("gcc") is None, reason="no C compiler")
def test_hash_mismatched_library_is_refused(tmp_path):
    src = (emit.GENERATED / "wheelset_conical" / "wheelset_conical.c").read_text()
    good = Model("wheelset_conical").source_hash
    src = src.replace(f'return "{good}"', 'return "0000"')
    c = tmp_path / "m.c"
    c.write_text(src)
    lib = tmp_path / "libm.so"
    subprocess.run(["cc", "-O0", "-fPIC", "-shared", str(c), "-o", str(lib), "-lm"], check=True)
    assert library_hash(lib, "wheelset_conical") == "0000"
    with pytest.raises(ModelError, match="refusing"):
        Model("wheelset_conical", library=lib)


def test_stale_c_source_is_refused(tmp_path, monkeypatch):
    root = tmp_path / "gen"
    shutil.copytree(emit.GENERATED / "wheelset_conical", root / "wheelset_conical")
    c = root / "wheelset_conical" / "wheelset_conical.c"
    c.write_text(c.read_text() + "\n/* edited by hand */\n")
    monkeypatch.setenv("RAILHUNT_GENERATED", str(root))
    with pytest.raises(ModelError, match="wheelset_conical.c is damaged: sha256"):
        Model("wheelset_conical")


def test_unknown_model_is_a_clear_error():
    with pytest.raises(ModelError, match="unknown model 'truckk': did you mean truck"):
        Model("truckk")


class TestBadInput:
    def test_unknown_parameter(self, ws):
        with pytest.raises(ValueError, match=r"unknown parameter 'k_pxx'.*did you mean k_px|unknown parameter"):
            ws.parameters(k_pxx=1.0)

    def test_negative_mass(self, ws):
        with pytest.raises(ValueError, match=r"m_w \(wheelset mass\) = -1 kg is out of range; allowed \(0, "):
            ws.parameters(m_w=-1)

    def test_negative_stiffness(self, ws):
        with pytest.raises(ValueError, match=r"k_rail .* N/m is out of range"):
            ws.parameters(k_rail=-5.0)
        with pytest.raises(ValueError, match=r"k_px .* N/m"):
            ws.split_settings({"k_px": -1.0})

    @pytest.mark.parametrize("v", [0.0, -3.0])
    def test_non_positive_speed(self, ws, v):
        with pytest.raises(ValueError, match=r"V \(forward speed\) .* m/s is out of range; allowed \(0, 300\] m/s"):
            ws.parameters(V=v)

    def test_nan(self, ws):
        with pytest.raises(ValueError, match="c_py .* is nan"):
            ws.parameters(c_py=float("nan"))
        with pytest.raises(ValueError, match="non-finite entries: psi_w"):
            ws.rhs([0, np.nan, 0, 0, 0, 0])

    def test_wrong_state_length(self, ws):
        with pytest.raises(ValueError, match=r"must have 6 entries \(y_w1, psi_w1"):
            ws.rhs(np.zeros(5))

    def test_input_passed_as_parameter(self, ws):
        with pytest.raises(ValueError, match="k_px is an input"):
            ws.parameters(k_px=1e6)

    def test_cli_reports_bad_input(self, capsys):
        assert main(["demo", "--set", "V=-2"]) == 2
        assert "forward speed V" in capsys.readouterr().err
        assert main(["demo", "--set", "m_w"]) == 2


def test_demo_prints_equilibrium_eigenvalues_and_timing(capsys):
    assert main(["demo"]) == 0
    out = capsys.readouterr().out
    assert "centred equilibrium" in out and "eigenvalues at V = 30 m/s" in out and "us per call" in out


def test_solvers_does_not_import_sympy_or_modelgen():
    code = ("import sys, pkgutil, importlib, railhunt.solvers as s; "
            "[importlib.import_module('railhunt.solvers.' + m.name) for m in pkgutil.iter_modules(s.__path__)]; "
            "s.load_model('wheelset_conical'); "
            "bad = [k for k in sys.modules if k.split('.')[0] == 'sympy' or k.startswith('railhunt.modelgen')]; "
            "assert not bad, bad")
    subprocess.run([__import__("sys").executable, "-c", code], check=True, cwd=Path(__file__).parents[2])


def test_without_compiler_falls_back_to_the_vm_with_one_warning(tmp_path, monkeypatch):
    import railhunt.solvers.runtime.model as sm

    monkeypatch.setenv("RAILHUNT_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(sm, "_compiler", lambda: None)
    with pytest.warns(UserWarning, match="no C compiler found") as rec:
        m = Model("wheelset_conical")
    assert m.backend == "vm" and len(rec) == 1
    assert np.all(np.isfinite(m.rhs(m.initial_state())))


@pytest.mark.slow
def test_thesis_code_bolster_bug_is_an_option():
    """The single-truck program's bolster yaw uses the frame moment; eq 3.11 (default) uses the bolster's."""
    import sympy as sp

    from railhunt.modelgen.assembly.layouts import TOPOLOGIES, assemble
    from railhunt.modelgen.options import option_set

    fixed = assemble(TOPOLOGIES["truck"], option_set("thesis"))
    buggy = assemble(TOPOLOGIES["truck"], option_set("thesis", truck_bolster_moment="frame"))
    i = [s.name for s in fixed.states].index("psid_b")
    I_bz = sp.Symbol("I_bz", real=True)
    assert sp.expand(fixed.body_rhs[i] * I_bz - fixed.forces["M_SUSPZB1"]) == 0
    assert sp.expand(buggy.body_rhs[i] * I_bz - buggy.forces["M_SUSPZF1"]) == 0


@pytest.mark.parametrize("name", ["wheelset", "vehicle", "vehicle_s1002"])
def test_library_jacobian_computes_exactly_the_blocks_asked_for(name):
    """jac_<m>_rhs (CasADi's derivative of the external <m>_rhs) skips the blocks its caller leaves NULL: each
    block asked alone, or with others, equals jac_x / jac_u / jac_p and CasADi's all-blocks version bit for bit
    (what the skipping saves is measured in benchmarks/bench_jacobian.py)."""
    import casadi as ca

    m = Model(name)
    lib = str(m.library)
    fast, full = ca.external(f"jac_{name}_rhs", lib), ca.external(f"jac_{name}_rhs_all", lib)
    rng = np.random.default_rng(1)
    x = m.initial_state() * rng.uniform(0.5, 1.5, m.nx)
    args = [np.ascontiguousarray(a, dtype=float) for a in (x, m.u_default, m.p_default, np.zeros(m.nx))]
    want = [np.array(m.functions[f](*args[:3])) for f in ("jac_x", "jac_u", "jac_p")]
    assert all(np.array_equal(np.array(a), w) for a, w in zip(full(*args), want, strict=True))
    for asked in ([0], [1], [2], [0, 1, 2], [0, 2]):
        buf, trigger = fast.buffer()
        for i, a in enumerate(args):
            buf.set_arg(i, memoryview(a))
        outs = {i: np.full(fast.nnz_out(i), np.nan) for i in asked}
        for i, o in outs.items():
            buf.set_res(i, memoryview(o))
        trigger()
        assert buf.ret() == 0
        for i, o in outs.items():   # CasADi stores a dense matrix column by column
            assert np.array_equal(o.reshape(want[i].shape, order="F"), want[i])
