"""The tabulated splines' C jets (``tabulated/spline_jets.py``) against CasADi's B-spline interpolant they stand
for in the generated code: values, first and second derivatives, at knots, between them, at the table's ends,
outside it and on NaN; and the placeholders' chain rule against CasADi differentiating through the spline."""

from __future__ import annotations

import shutil
import subprocess

import casadi as ca
import numpy as np
import pytest

from railhunt.modelgen.tabulated import spline_jets as sj
from railhunt.modelgen.tabulated import tables as tabulated

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None,
                                reason="needs a C compiler")


def _spline(m: int, seed: int = 0) -> str:
    u = np.linspace(-6e-3, 6e-3, 121)
    rng = np.random.default_rng(seed)
    values = np.cumsum(rng.normal(size=(len(u), m)), axis=0) * 1e-2 + np.sin(u[:, None] * 900.0)
    fn = tabulated.interpolant(f"test{m}_{seed}", u, values)[0]
    return fn.__name__.rpartition("__")[0]


def _compiled(tmp_path, fns: list[ca.Function]) -> list[ca.Function]:
    cg = ca.CodeGenerator("jets.c")
    for f in fns:
        cg.add(f)
    cg.generate(str(tmp_path) + "/")
    cc = shutil.which("gcc") or shutil.which("cc")
    subprocess.run([cc, "-O1", "-shared", "-fPIC", str(tmp_path / "jets.c"), "-o", str(tmp_path / "jets.so"), "-lm"],
                   check=True, capture_output=True)
    return [ca.external(f.name(), str(tmp_path / "jets.so")) for f in fns]


def _points(u0: float, u1: float, h: float, rng) -> np.ndarray:
    knots = u0 + h * np.arange(0, round((u1 - u0) / h) + 1)
    return np.concatenate([rng.uniform(u0, u1, 60), knots[::7], knots[[0, 1, -2, -1]],
                           [u0 - 1e-4, u1 + 1e-4, u1 + 1.0, u0 + 1e-15, u1 - 1e-15]])


@pytest.mark.parametrize("m", [1, 33])
def test_c_jet_equals_the_casadi_bspline(tmp_path, m):
    name = _spline(m)
    s = ca.SX.sym("s")
    # each backend's jet inside an SX function, as the generated per-wheel functions call them
    pairs = [tuple(ca.Function(f"jet_{b}_order{k}", [s], list(_tuple(sj.jet(name, k, b)(s)))) for b in sj.BACKENDS)
             for k in range(3)]
    compiled = _compiled(tmp_path, [f for _, f in pairs])
    u, values = tabulated.SPLINE_DATA[name]
    scale = [np.max(np.abs(values)), np.max(np.abs(values)) * 1e3, np.max(np.abs(values)) * 1e6]
    rng = np.random.default_rng(1)
    for (vm, _), c in zip(pairs, compiled, strict=True):
        for x in _points(u[0], u[-1], u[1] - u[0], rng):
            a, b = _tuple(vm(x)), _tuple(c(x))
            for j, (ea, eb) in enumerate(zip(a, b, strict=True)):
                err = np.max(np.abs(np.array(ea) - np.array(eb)))
                assert err <= 1e-11 * scale[j], (x, j, err)
    # outside the table: zero, like the B-spline; a NaN stays NaN
    assert np.all(np.array(compiled[2](u[-1] + 1e-3)[0]) == 0.0)
    assert np.all(np.isnan(np.array(compiled[2](np.nan)[1])))


def _tuple(o):
    return o if isinstance(o, tuple) else (o,)


def test_placeholder_chain_rule_equals_differentiating_through_the_spline():
    name = _spline(3, seed=2)
    f, df = tabulated.INTERPOLANTS[name]
    q = ca.SX.sym("q", 2)
    arg = q[0] - 0.3 * q[1]
    # w uses the values and the slope (as the roll rate uses the roll rise's)
    direct = ca.vertcat(f(arg)[0] * q[1] ** 2 + ca.sin(f(arg)[2]), df(arg)[1] * q[0])
    calls = sj.SplineCalls()
    v, d = calls.value(name, arg), calls.slope(name, arg)
    assert calls.value(name, arg) is v  # one call per (spline, argument)
    held = ca.vertcat(v[0] * q[1] ** 2 + ca.sin(v[2]), d[1] * q[0])
    w, (jq,) = calls.resolve(held, [q])
    fw = ca.Function("fw", [q], [w, jq])
    fd = ca.Function("fd", [q], [direct, ca.jacobian(direct, q)])
    for x in ([1e-3, 2e-3], [-4e-3, 1e-3], [5.5e-3, -1e-3]):
        for a, b in zip(fw(x), fd(x), strict=True):
            np.testing.assert_allclose(np.array(a), np.array(b), rtol=1e-10, atol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["truck_s1002", "vehicle_s1002"])
def test_compiled_tabulated_model_equals_its_serialized_functions(name):
    """The generated C (the splines' C jets) against the serialized functions (CasADi's B-splines) with every
    wheelset somewhere across its excursion range, flange contact included, and one wheel beyond its table."""
    from railhunt.solvers import load_model
    from railhunt.solvers.runtime.model import Model

    c, vm = load_model(name), Model(name, backend="vm")
    assert c.backend == "c"
    rng = np.random.default_rng(4)
    lateral = [w.lateral for w in c.structure.wheelsets]
    for k in range(12):
        x = c.initial_state() + rng.normal(0, 1e-5, c.nx)
        x[lateral] = rng.uniform(-0.009, 0.009, len(lateral)) if k < 11 else 0.0125
        for f in ("rhs", "jac_x", "jac_p"):
            a, b = getattr(c, f)(x), getattr(vm, f)(x)
            # beyond its table a wheel has no contact and the model no answer (NaN), in both alike
            assert np.array_equal(np.isnan(a), np.isnan(b)), (f, k)
            ok = ~np.isnan(b)
            assert np.max(np.abs(a - b)[ok]) <= 1e-11 * np.max(np.abs(b[ok])), (f, k)
