"""Truck and vehicle: suspension forces as printed, symmetry, reductions, centre plate, code agreement."""

import numpy as np
import pytest
import sympy as sp

from railhunt.modelgen.assembly.layouts import TOPOLOGIES, assemble, centre_plate_torque
from railhunt.modelgen.options import THESIS
from railhunt.solvers import load_model
from railhunt.solvers.dynamics import stability
from railhunt.solvers.runtime.model import Model


@pytest.fixture(scope="module")
def truck_spec():
    return assemble(TOPOLOGIES["truck"], THESIS)


@pytest.fixture(scope="module")
def vehicle_spec():
    return assemble(TOPOLOGIES["vehicle"], THESIS)


def S(*names):
    return sp.symbols(names, real=True)


def tangent(e):
    """The expression on perfect tangent track (the thesis's equations): every track input at zero."""
    e = sp.sympify(e)
    return e.subs({s: 0 for s in e.free_symbols if s.name.startswith("trk_")})


def same(a, b):
    return sp.expand(tangent(a) - tangent(b)) == 0


def test_truck_suspension_forces_equal_eqs_3_1_to_3_7(truck_spec):
    f = truck_spec.forces
    kpx, kpy = S("k_px1", "k_py1")
    kpx2, kpy2 = S("k_px2", "k_py2")
    cpx, cpy, dp, b, ksy, csy, ksp, csp = S("c_px", "c_py", "d_p", "b", "k_sy", "c_sy", "k_spsi", "c_spsi")
    y1, p1, yd1, pd1, y2, p2, yd2, pd2 = S("y_w1", "psi_w1", "yd_w1", "psid_w1", "y_w2", "psi_w2", "yd_w2", "psid_w2")
    yF, pF, ydF, pdF, pB, pdB = S("y_f", "psi_f", "yd_f", "psid_f", "psi_b", "psid_b")
    T = f["T_COUL1"]
    assert same(f["F_SUSPYW1"], -2 * kpy * y1 + 2 * kpy * yF + 2 * b * kpy * pF - 2 * cpy * yd1 + 2 * cpy * ydF
                + 2 * b * cpy * pdF)                                                              # 3.1
    assert same(f["M_SUSPZW1"], -2 * dp**2 * kpx * p1 + 2 * dp**2 * kpx * pF - 2 * dp**2 * cpx * pd1
                + 2 * dp**2 * cpx * pdF)                                                          # 3.2
    assert same(f["F_SUSPYW2"], -2 * kpy2 * y2 + 2 * kpy2 * yF - 2 * b * kpy2 * pF - 2 * cpy * yd2 + 2 * cpy * ydF
                - 2 * b * cpy * pdF)                                                              # 3.3
    assert same(f["M_SUSPZW2"], -2 * dp**2 * kpx2 * p2 + 2 * dp**2 * kpx2 * pF - 2 * dp**2 * cpx * pd2
                + 2 * dp**2 * cpx * pdF)                                                          # 3.4
    # 3.5 and 3.6 with per-axle stiffnesses (equal stiffnesses give the printed form)
    assert same(f["F_SUSPYF1"], 2 * kpy * y1 + 2 * kpy2 * y2 - 2 * (kpy + kpy2) * yF - 2 * ksy * yF + 2 * cpy * yd1
                + 2 * cpy * yd2 - 4 * cpy * ydF - 2 * csy * ydF + 2 * b * (kpy2 - kpy) * pF)
    printed_36 = (2 * b * kpy * y1 + 2 * dp**2 * kpx * p1 - 2 * b * kpy * y2 + 2 * dp**2 * kpx * p2
                  + (-4 * dp**2 * kpx - 4 * b**2 * kpy) * pF + 2 * b * cpy * yd1 + 2 * dp**2 * cpx * pd1
                  - 2 * b * cpy * yd2 + 2 * dp**2 * cpx * pd2 + (-4 * dp**2 * cpx - 4 * b**2 * cpy) * pdF - T)
    assert same(f["M_SUSPZF1"].subs({kpx2: kpx, kpy2: kpy}), printed_36)
    assert same(f["M_SUSPZB1"], -ksp * pB - csp * pdB + T)                                        # 3.7
    assert T.equals(centre_plate_torque(pdF - pdB, *S("T_0", "C_0")))


def test_vehicle_suspension_forces_equal_eqs_4_1_to_4_13(vehicle_spec):
    f = vehicle_spec.forces
    kp = {i: S(f"k_px{i}", f"k_py{i}") for i in range(1, 5)}
    cpx, cpy, dp, b, ksy, csy, ksp, csp, ls, hcs, ksz, csz, ds = S(
        "c_px", "c_py", "d_p", "b", "k_sy", "c_sy", "k_spsi", "c_spsi", "l_s", "h_cs", "k_sz", "c_sz", "d_s")
    yC, pC, phC, ydC, pdC, phdC = S("y_c", "psi_c", "phi_c", "yd_c", "psid_c", "phid_c")
    uni = {kp[i][0]: sp.Symbol("k_px", real=True) for i in kp} | {kp[i][1]: sp.Symbol("k_py", real=True) for i in kp}
    kpx, kpy = S("k_px", "k_py")
    for j, sgn, (wa, wb) in ((1, 1, (1, 2)), (2, -1, (3, 4))):
        ya, pa, yda, pda = S(f"y_w{wa}", f"psi_w{wa}", f"yd_w{wa}", f"psid_w{wa}")
        yb, pb, ydb, pdb = S(f"y_w{wb}", f"psi_w{wb}", f"yd_w{wb}", f"psid_w{wb}")
        yF, pF, ydF, pdF, pB, pdB = S(f"y_f{j}", f"psi_f{j}", f"yd_f{j}", f"psid_f{j}", f"psi_b{j}", f"psid_b{j}")
        T = f[f"T_COUL{j}"]
        assert same(f[f"F_SUSPYF{j}"].subs(uni),                                                  # 4.1, 4.3
                    2 * kpy * ya + 2 * kpy * yb - 4 * kpy * yF - 2 * ksy * yF + 2 * ksy * yC + sgn * 2 * ksy * ls * pC
                    + 2 * cpy * yda + 2 * cpy * ydb - 4 * cpy * ydF - 2 * csy * ydF + 2 * csy * ydC
                    + sgn * 2 * csy * ls * pdC)
        assert same(f[f"M_SUSPZF{j}"].subs(uni),                                                  # 4.2, 4.4
                    2 * b * kpy * ya + 2 * dp**2 * kpx * pa - 2 * b * kpy * yb + 2 * dp**2 * kpx * pb
                    + (-4 * dp**2 * kpx - 4 * b**2 * kpy) * pF + 2 * b * cpy * yda + 2 * dp**2 * cpx * pda
                    - 2 * b * cpy * ydb + 2 * dp**2 * cpx * pdb + (-4 * dp**2 * cpx - 4 * b**2 * cpy) * pdF - T)
        assert same(f[f"M_SUSPZB{j}"], -ksp * pB + ksp * pC - csp * pdB + csp * pdC + T)          # 4.5, 4.6
        Fc = 2 * ksy * yF - 2 * ksy * yC + 2 * csy * ydF - 2 * csy * ydC - 2 * hcs * ksy * phC - 2 * hcs * csy * phdC
        assert same(f[f"F_SUSPYC{j}"], Fc)                                                         # 4.8, 4.9
        assert same(f[f"M_SUSPZC{j}"], sgn * 2 * ls * ksy * yF + ksp * pB + (-2 * ls**2 * ksy - ksp) * pC
                    + sgn * 2 * ls * csy * ydF + csp * pdB + (-2 * ls**2 * csy - csp) * pdC)     # 4.10, 4.11
        assert same(f[f"M_SUSPXC{j}"], Fc * hcs - 2 * ksz * ds**2 * phC - 2 * csz * ds**2 * phdC)  # 4.12, 4.13


def test_consistent_secondary_forces_are_reciprocal():
    from railhunt.modelgen.options import CONSISTENT

    # the suspension forces do not depend on the wheel profile: the conical one derives in 1 s, the new wheel's
    # consistent contact in 30 s
    f = assemble(TOPOLOGIES["vehicle"], CONSISTENT, profile_name="conical").forces
    ksy, csy = S("k_sy", "c_sy")
    yF, ydF = S("y_f1", "yd_f1")
    # the secondary lateral force on frame 1 is minus the one on the carbody
    sec_frame = f["F_SUSPYF1"] - f["F_SUSPYF1"].subs({ksy: 0, csy: 0})
    assert same(sec_frame, -f["F_SUSPYC1"])
    assert f["F_SUSPYF1"].has(sp.Symbol("phi_c", real=True))


def test_centre_plate_torque():
    T0, C0 = 10168.0, 3.5e7
    f = sp.lambdify(sp.Symbol("r"), centre_plate_torque(sp.Symbol("r"), T0, C0))
    edge = T0 / C0
    for e in (edge, -edge):
        assert f(e * (1 - 1e-9)) == pytest.approx(f(e * (1 + 1e-9)), rel=1e-6)   # continuous at the band edges
    assert f(10 * edge) == T0 and f(-10 * edge) == -T0                            # saturates at T0
    assert f(0.5 * edge) == pytest.approx(0.5 * T0) and f(-0.3 * edge) < 0         # sign follows the rate


@pytest.mark.parametrize("name", ["truck", "vehicle"])
def test_mirror_symmetry_and_symmetric_equilibrium(name):
    m = load_model(name)
    rng = np.random.default_rng(6)
    for u_lat in (0.002, 0.0085, 0.0095, -0.0085, -0.0097):
        x = rng.normal(0, 1e-3, m.nx)
        n_w = len(m.structure.wheelsets)
        for idx in [[m.state_names.index(f"{k}{i}") for k in ("y_w", "psi_w", "yd_w", "psid_w", "y_rail_L",
                                                            "y_rail_R")] for i in range(1, n_w + 1)]:
            x[idx[4]], x[idx[5]] = rng.normal(0, 3e-5, 2)
            x[idx[0]] = u_lat + (x[idx[4]] if u_lat > 0 else x[idx[5]])
        f = m.rhs(x)
        np.testing.assert_allclose(m.rhs(m.mirror(x)), m.mirror(f), rtol=1e-9, atol=1e-9 * np.max(np.abs(f)))
    xe = stability.equilibrium(m, m.p_default)
    np.testing.assert_allclose(m.mirror(xe), xe, atol=1e-15)


def test_vehicle_with_fixed_carbody_and_one_truck_is_the_truck():
    veh, tr = load_model("vehicle"), load_model("truck")
    rng = np.random.default_rng(7)
    xt = rng.normal(0, 1e-3, tr.nx)
    xv = np.zeros(veh.nx)
    xv[:18] = xt
    xv[18:36] = rng.normal(0, 1e-3, 18)  # the rear truck must not matter to the front one
    pv = veh.parameters()
    pt = tr.parameters()
    uv = veh.u_default.copy()
    ix, iy = veh.input_indices("k_px"), veh.input_indices("k_py")
    uv[ix[2:]], uv[iy[2:]] = [3e5, 4e5], [7e5, 8e5]  # the rear truck's stiffnesses must not matter either
    ut = tr.u_default.copy()
    ut[tr.input_indices("k_px")], ut[tr.input_indices("k_py")] = uv[ix[:2]], uv[iy[:2]]
    np.testing.assert_allclose(veh.rhs(xv, uv, pv)[:18], tr.rhs(xt, ut, pt), rtol=1e-12, atol=1e-12)


def test_truck_with_fixed_frame_is_the_wheelset(ws):
    tr = load_model("truck")
    rng = np.random.default_rng(8)
    for u_lat in (0.003, 0.0085, -0.0095):
        xw = np.array([u_lat, 1e-3, 0.02, -0.01, 2e-5, -3e-5])
        xt = np.zeros(tr.nx)
        xt[:6] = xw
        xt[6:12] = rng.normal(0, 1e-3, 6)
        ut = tr.u_default.copy()
        ut[tr.input_indices("k_px")] = [ws.u_default[ws.input_indices("k_px")[0]], 1.0]
        ut[tr.input_indices("k_py")] = [ws.u_default[ws.input_indices("k_py")[0]], 1.0]
        np.testing.assert_allclose(tr.rhs(xt, ut)[:6], ws.rhs(xw), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", ["truck", "vehicle"])
def test_compiled_vm_and_fd_jacobians_agree(name):
    c, vm = load_model(name), Model(name, backend="vm")
    rng = np.random.default_rng(9)
    x = c.initial_state() + rng.normal(0, 1e-4, c.nx)
    np.testing.assert_allclose(c.rhs(x), vm.rhs(x), rtol=1e-12, atol=1e-12)
    J = c.jac_x(x)
    np.testing.assert_allclose(J, vm.jac_x(x), rtol=1e-12, atol=1e-9)
    Jfd = np.zeros_like(J)
    for j in range(c.nx):
        h = 1e-7 * max(1e-3, abs(x[j]))
        e = np.zeros(c.nx)
        e[j] = h
        Jfd[:, j] = (c.rhs(x + e) - c.rhs(x - e)) / (2 * h)
    np.testing.assert_allclose(J, Jfd, rtol=1e-5, atol=1e-6 * np.max(np.abs(J)))
    Ju, Jp = c.jac_u(x), c.jac_p(x)
    du = np.zeros(c.nu)
    du[0] = 10.0
    np.testing.assert_allclose(Ju[:, 0], (c.rhs(x, c.u_default + du) - c.rhs(x, c.u_default - du)) / 20, rtol=1e-6,
                               atol=1e-10)
    iv = c.param_names.index("V")
    dp = np.zeros(c.np)
    dp[iv] = 1e-5
    fd = (c.rhs(x, None, c.p_default + dp) - c.rhs(x, None, c.p_default - dp)) / 2e-5
    np.testing.assert_allclose(Jp[:, iv], fd, rtol=1e-5, atol=1e-6 * np.max(np.abs(fd)))


def test_kpx_input_changes_the_frame_reaction():
    tr = load_model("truck")
    x = tr.initial_state()
    x[tr.state_names.index("psi_w1")] = 2e-3
    u2 = tr.u_default.copy()
    u2[0] *= 10
    i = tr.state_names.index("psid_f")
    assert abs(tr.rhs(x, u2)[i] - tr.rhs(x)[i]) > 1e-3


@pytest.mark.parametrize("name", ["truck", "vehicle"])
def test_generated_equals_hand_transcription_of_thesis_code(name):
    """The assembled models against an independent numpy transcription of the thesis's truck/vehicle code
    (benchmarks/baseline.py), at random states with the wheelsets in every contact regime."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from baseline import BASELINES

    m = load_model(name)
    rng = np.random.default_rng(10)
    for u_lat in (0.002, 0.0085, 0.0097, -0.0085, -0.0097, -0.004):
        x = m.initial_state() + rng.normal(0, 1e-3, m.nx)
        for i in range(1, len(m.structure.wheelsets) + 1):
            iy, il, ir = (m.state_names.index(f"{k}{i}") for k in ("y_w", "y_rail_L", "y_rail_R"))
            x[il], x[ir] = rng.normal(0, 3e-5, 2)
            x[iy] = u_lat + (x[il] if u_lat > 0 else x[ir])
        x[m.state_names.index("psid_f" if name == "truck" else "psid_f1")] = rng.choice([-1e-3, 1e-5])
        want = BASELINES[name](x)
        np.testing.assert_allclose(m.rhs(x), want, rtol=1e-9, atol=1e-9 * np.max(np.abs(want)))
