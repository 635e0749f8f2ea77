"""Wheel/rail contact of one wheelset: regimes, roll, creepages, creep and normal forces, mirror map.

Derivation (thesis 2.1.3-2.1.4, MODEL_NOTES.md):

* Every patch sits on a side s = +1 (left) or -1 (right) with rolling radius R and profile angle delta; the
  wheelset roll phi tilts its contact plane to the effective angle delta_e = delta + s*phi (eqs 2.12, 2.13).
  Patch normal n = (0, -s sin delta_e, cos delta_e), lateral tangent t = (0, cos delta_e, s sin delta_e).
* The contact point on a yawed coned wheel is found from tangency of the wheel surface to the contact plane:
  at angular position alpha = s psi tan(delta_e) ahead of the bottom, so that it lies at
  x = -s psi (a - R tan delta_e) -- the moment arm of eqs 2.19/2.39.
* Creepages are the velocity of the wheel's material point at the contact relative to the rail, divided by V,
  resolved in the patch (eqs 2.6, 2.7 as the code computes them): omega = psi_dot e_z + phi_dot i_psi +
  theta_dot j' with theta_dot = V/r0, material point r = s a j' - R k' + R alpha i'.
* Normal forces come from the quasi-static vertical and roll balances (eqs 2.14-2.17), plus, in two-point
  contact, the lateral balance of the flanging rail which then moves with the wheel (eqs 2.34-2.37).
* The right-wheel regimes are the mirror images of the left ones (eqs 2.42, 2.43): the left-regime equations
  evaluated on the mirrored state S x, with lateral forces and yaw moments mirrored back.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from railhunt.modelgen.options import Options
from railhunt.modelgen.physics import creep
from railhunt.modelgen.physics.bodies import wheelset_gyroscopic
from railhunt.modelgen.physics.frames import cross, resal_frame, small_angle_trig, truncate, truncate_matrix

#: Order of the five contact regimes (eq 2.44, checked in this order as in `wheelset.m`).
REGIMES = ("tread", "left_two_point", "left_flange", "right_two_point", "right_flange")
#: Patch slots reported in the outputs.
SLOTS = ("LT", "LF", "RT", "RF")
#: The wheelset roll angle (rad) and rate (rad/s) as symbols, in which the patch balances are written before the
#: profile's roll is substituted (``_PatchTerms``; a tabulated wheel's terms keep them, ``tabulated/wheel_terms.py``).
ROLL_SYMBOLS = (sp.Symbol("phi_w"), sp.Symbol("phid_w"))


@dataclass
class WheelsetState:
    """sympy symbols of one wheelset's contact-relevant state."""

    y: sp.Symbol
    psi: sp.Symbol
    yd: sp.Symbol
    psid: sp.Symbol
    yr_l: sp.Symbol
    yr_r: sp.Symbol
    #: the rails' rest positions (m, ``modelgen/physics/track.py``); yr_l, yr_r are the rails' actual positions
    rest_l: sp.Expr = sp.Integer(0)
    rest_r: sp.Expr = sp.Integer(0)

    def coordinates(self) -> list:
        """The coordinates the wheelset's contact Function takes, in its order."""
        return [self.y, self.psi, self.yd, self.psid, self.yr_l, self.yr_r, self.rest_l, self.rest_r]

    def mirror_map(self) -> dict:
        """S: lateral motion and yaw negated, rails exchanged (y_rail,L <-> -y_rail,R)."""
        m = {self.y: -self.y, self.psi: -self.psi, self.yd: -self.yd, self.psid: -self.psid,
             self.yr_l: -self.yr_r, self.yr_r: -self.yr_l}
        if isinstance(self.rest_l, sp.Symbol):
            m.update({self.rest_l: -self.rest_r, self.rest_r: -self.rest_l})
        return m


def _patch_kinematics(side: int, R, de, st: WheelsetState, phi, phid, p, opts: Options, a=None):
    """Creepages (xi_x, xi_y, xi_sp) and geometry (normal, tangent, moment arm) of one patch.

    R, de (effective angle) and a (lateral distance of the patch from the wheelset centre, default the parameter a)
    are plain symbols here; the profile is substituted by the caller.
    """
    a = p["a"] if a is None else a
    psi, psid, yd, V = st.psi, st.psid, st.yd, p["V"]
    alpha = sp.Symbol("alpha")
    small = [psi, phi, psid, phid, yd, alpha]
    Rres, yaw_x = resal_frame(psi, phi, small=opts.small_angles)
    i1, j1, k1 = Rres[:, 0], Rres[:, 1], Rres[:, 2]
    ez = sp.Matrix([0, 0, 1])
    # Contact point from tangency: the wheel surface normal has no longitudinal component there.
    Ryaw, _ = resal_frame(psi, 0, small=opts.small_angles)
    iy, jy = Ryaw[:, 0], Ryaw[:, 1]
    e_r = sp.sin(alpha) * iy - sp.cos(alpha) * ez
    n_wheel = sp.cos(de) * e_r + side * sp.sin(de) * jy
    tangency = truncate(small_angle_trig(n_wheel[0], (alpha,)), [psi, alpha])
    alpha_c = sp.solve(tangency, alpha)[0]

    theta_d = V / p["r0"] if opts.pitch_rate == "nominal" else sp.Symbol("theta_dot")
    omega = psid * ez + phid * yaw_x + theta_d * j1
    r_mat = side * a * j1 - R * k1 + R * alpha * i1
    v_rel = sp.Matrix([V, yd, 0]) + cross(omega, r_mat)
    v_rel = truncate_matrix(v_rel, small).subs(alpha, alpha_c)
    v_rel = truncate_matrix(v_rel, small)
    omega_t = truncate_matrix(omega, small)
    n = sp.Matrix([0, -side * sp.sin(de), sp.cos(de)])
    t = sp.Matrix([0, sp.cos(de), side * sp.sin(de)])
    xi_x = v_rel[0] / V
    if opts.lateral_creepage == "tangent":
        xi_y = v_rel[1] / (V * sp.cos(de))
    else:  # "projection"
        xi_y = (v_rel.T * t)[0] / V
    xi_sp = (omega_t.T * n)[0] / V

    if opts.roll_in_moment_arms:
        arm = r_mat
    else:
        arm = side * a * jy + R * (sp.sin(alpha) * iy - sp.cos(alpha) * ez)
        arm = small_angle_trig(arm, (alpha,))
    arm = truncate_matrix(arm.subs(alpha, alpha_c), [psi, phi, alpha])
    return (xi_x, xi_y, xi_sp), n, t, arm


def _solve_linear(eqs, unknowns) -> dict:
    """Solve a small linear system by Cramer's rule on placeholder coefficients, then substitute them back.

    Keeps the closed form compact (eqs 2.15, 2.35 are exactly this) instead of letting sympy expand and cancel
    the full trigonometric coefficients.
    """
    A, b = sp.linear_eq_to_matrix([e.lhs - e.rhs for e in eqs], list(unknowns))
    n = len(unknowns)
    a_sym = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"A_{i}{j}"))
    b_sym = sp.Matrix(n, 1, lambda i, j: sp.Symbol(f"b_{i}"))
    det = a_sym.det(method="berkowitz")
    back = {a_sym[i, j]: A[i, j] for i in range(n) for j in range(n)}
    back.update({b_sym[i]: b[i] for i in range(n)})
    sol = {}
    for k, x in enumerate(unknowns):
        ak = a_sym.copy()
        ak[:, k] = b_sym
        sol[x] = (ak.det(method="berkowitz") / det).xreplace(back)
    return sol


def _coefficients(kind: str, p):
    sfx = "t" if kind == "tread" else "f"
    return tuple(p[f"{c}_{sfx}"] for c in ("f11", "f12", "f22", "f33"))


class _PatchTerms:
    """The balances of a set of patches in symbols (thesis 2.1.3): per patch its normal force FN_k, creep force
    (Cx, Cy, Cz)_k and spin moment (My, Mz)_k as placeholders, their sums in the vertical, roll and yaw balances
    and the lateral forces, with the wheelset roll phi and its rate phid as the symbols ``phi``, ``phid``;
    ``geo`` binds each patch's radius, effective angle and lateral position to the profile's expressions."""

    def __init__(self, patches: list, st: WheelsetState, p, opts: Options):
        self.patches, self.st, self.p, self.opts = patches, st, p, opts
        phi, phid = self.phi, self.phid = ROLL_SYMBOLS
        n_p = len(patches)
        Rs = sp.symbols(f"R_0:{n_p}")
        Ds = sp.symbols(f"de_0:{n_p}")
        As = [sp.Symbol(f"A_{k}") if pt.lateral is not None else None for k, (_, pt, _) in enumerate(patches)]
        self.FN = sp.symbols(f"FN_0:{n_p}")
        # creep force components (track frame) and spin moment components of each patch, as symbols
        self.Cx = sp.symbols(f"Cx_0:{n_p}")
        self.Cy = sp.symbols(f"Cy_0:{n_p}")
        self.Cz = sp.symbols(f"Cz_0:{n_p}")
        self.My = sp.symbols(f"My_0:{n_p}")
        self.Mz = sp.symbols(f"Mz_0:{n_p}")

        self.gyro_roll, self.gyro_yaw = wheelset_gyroscopic(st, phi, phid, p, opts)
        Rres, _ = resal_frame(st.psi, phi, small=opts.small_angles)
        i1, k1 = Rres[:, 0], Rres[:, 2]
        ez = sp.Matrix([0, 0, 1])

        self.kin = []
        self.roll = self.yaw = self.vert = 0
        self.lat = []
        for k, (side, _pt, _u) in enumerate(patches):
            xis, n, t, arm = _patch_kinematics(side, Rs[k], Ds[k], st, phi, phid, p, opts, As[k])
            self.kin.append((xis, n, t))
            F = self.FN[k] * n + sp.Matrix([self.Cx[k], self.Cy[k], self.Cz[k]])
            Mspin = sp.Matrix([0, self.My[k], self.Mz[k]])
            m = cross(arm, F)
            self.roll += truncate((i1.T * (m + Mspin))[0], [st.psi, phi])
            spin_axis = k1 if opts.spin_moment_on_wheelset_axis else ez
            self.yaw += truncate(m[2] + (spin_axis.T * Mspin)[0], [st.psi, phi])
            self.vert += F[2]
            self.lat.append(F[1])

        self.geo = {}
        for k, (side, pt, _u) in enumerate(patches):
            self.geo[Rs[k]] = pt.radius
            self.geo[Ds[k]] = pt.angle + side * phi
            if As[k] is not None:
                self.geo[As[k]] = pt.lateral

    def creep(self, k: int, scale, fn0=None, tabulated: bool = False):
        """Patch k's creep substitutions {Cx_k: ..} and its (fx, fy, mz) (N, N m), saturated at ``scale[k]`` (N)
        unless ``scale`` is None; ``fn0`` the patches' normal forces for eq 2.8's load scaling."""
        p, opts = self.p, self.opts
        (xi_x, xi_y, xi_sp), n, t = self.kin[k]
        pt = self.patches[k][1]
        f11, f12, f22, f33 = pt.creep if pt.creep is not None else _coefficients(pt.kind, p)
        if opts.creep_load_scaling and pt.creep is None and fn0 is not None:
            # (the normal forces fn0 come from the unscaled coefficients: eq 2.8 by one fixed-point step)
            f11, f12, f22, f33 = creep.load_scaled_coefficients(f11, f12, f22, f33, fn0[k], p["F_N_star"])
        fx, fy, mz = creep.kalker_linear(xi_x, xi_y, xi_sp, f11, f12, f22, f33)
        if scale is not None:
            # a tabulated patch can carry nothing (outside its branch): keep the saturation finite and smooth there
            lim = sp.Max(scale[k], 1) if tabulated else scale[k]
            floor = 1e-3 if tabulated else creep.FORCE_FLOOR_N
            polach = opts.creep_law == "polach"
            fx, fy, mz = creep.saturate(opts.creep_law, fx, fy, mz, lim, p["k_A"] if polach else None,
                                        p["k_S"] if polach else None, floor_n=floor)
        vec = fx * sp.Matrix([1, 0, 0]) + fy * t
        mvec = mz * n
        return ({self.Cx[k]: vec[0], self.Cy[k]: vec[1], self.Cz[k]: vec[2], self.My[k]: mvec[1],
                 self.Mz[k]: mvec[2]}, (fx, fy, mz))

    def static_limits(self):
        """Adhesion limits that need no normal-force solve (N), or None: "constant" muN, or, for a tabulated
        patch, mu times its tabulated share of the wheel's static load.  The one fixed-point step through the
        normal balance would couple every patch's limit to every patch's creep force, which grows as n_patch^3
        in the symbolic derivation of a multi-branch table."""
        p = self.p
        if self.opts.adhesion_limit == "constant":
            return [p["muN"]] * len(self.patches)
        if self.opts.adhesion_limit == "normal_force" and all(pt.share is not None for _, pt, _ in self.patches):
            q_static = (p["N_axle"] + p["m_w"] * p["g"]) / 2
            return [p["mu"] * pt.share * q_static for _, pt, _ in self.patches]
        return None


def left_regime(wheel_regime: str, st: WheelsetState, p, profile, opts: Options, yfc_sign: int = 1) -> dict:
    """Contact forces of one wheelset with the left wheel in ``wheel_regime`` and the right wheel on its tread.

    Returns sympy expressions: ``Fy`` (lateral contact force on the wheelset, N), ``Mz`` (yaw moment of the
    contact forces about the wheelset centre, N m), ``F_rail_L``/``F_rail_R`` (lateral force on each rail, N),
    ``phi``/``phid`` (roll angle rad, roll rate rad/s), gyroscopic terms and per-slot patch forces.
    """
    y, yd = st.y, st.yd
    a = p["a"]
    u_l = y - st.yr_l
    u_r = st.yr_r - y
    tabulated = hasattr(profile, "roll_radius")
    if tabulated:
        left = profile.patches(wheel_regime, u_l, p, side="left")
        right = profile.patches("tread", u_r, p, side="right")
    else:
        left = profile.patches(wheel_regime, u_l, p)
        right = profile.patches("tread", u_r, p)
    patches = [(+1, pt, u_l) for pt in left] + [(-1, pt, u_r) for pt in right]

    # Roll angle and rate (eqs 2.1, 2.2): the first patch of a wheel carries its radius (the tread in two-point
    # contact), the last its slope (the flange in two-point contact), as the code does.
    def slope(pt, u):
        if opts.roll_rate_slope == "contact_angle":
            return sp.tan(pt.angle)
        return sp.diff(pt.radius, u)  # "radius_derivative"

    if tabulated:
        phi_expr, phid_expr = tabulated_roll(st, p, profile)
    else:
        phi_expr = (left[0].radius - right[0].radius) / (2 * a)
        phid_expr = (slope(left[-1], u_l) + slope(right[-1], u_r)) * yd / (2 * a)

    T = _PatchTerms(patches, st, p, opts)
    phi, phid = T.phi, T.phid
    FN, Cx, Cy, Mz, lat = T.FN, T.Cx, T.Cy, T.Mz, T.lat
    n_p = len(patches)

    # Unknown normal forces: vertical and roll balances (+ the flanging rail in two-point contact).
    eqs = [sp.Eq(T.vert, p["N_axle"] + p["m_w"] * p["g"]), sp.Eq(T.roll, T.gyro_roll)]
    if wheel_regime == "two_point":
        left_lat = sum(lat[k] for k, (side, _, _) in enumerate(patches) if side > 0)
        # the flanging rail moves with the wheel (eq 2.36): its deflection from its rest position
        eqs.append(sp.Eq(-left_lat, p["c_rail"] * yd + p["k_rail"] * (y - st.rest_l - yfc_sign * p["y_fc"])))
    if tabulated:
        # each patch carries its tabulated share of its wheel's normal load: two unknowns, the wheels' loads
        wheel_fn = {+1: sp.Symbol("FN_wheel_L"), -1: sp.Symbol("FN_wheel_R")}
        shares = {FN[k]: pt.share * wheel_fn[side] for k, (side, pt, _) in enumerate(patches)}
        wsol = _solve_linear([sp.Eq(e.lhs.xreplace(shares), e.rhs) for e in eqs], list(wheel_fn.values()))
        sol = {FN[k]: shares[FN[k]].xreplace(wsol) for k in range(n_p)}
    else:
        sol = _solve_linear(eqs, FN)

    fn0 = None
    limits = T.static_limits()
    if limits is None or opts.creep_load_scaling:
        raw = {}
        for k in range(n_p):
            raw.update(T.creep(k, None)[0])
        fn0 = [sol[FN[k]].xreplace(raw) for k in range(n_p)]
    if limits is None:
        limits = [p["mu"] * f for f in fn0]

    comp = {}
    patch_forces = []
    for k in range(n_p):
        c, cp = T.creep(k, limits, fn0, tabulated)
        comp.update(c)
        patch_forces.append(cp)

    def finish(e):
        return sp.sympify(e).xreplace(sol).xreplace(comp).xreplace(T.geo).xreplace({phi: phi_expr, phid: phid_expr})

    # Yaw: the code drops the non-flanging wheel's spin moment in two-point contact.
    yaw_total = T.yaw
    if wheel_regime == "two_point" and not opts.two_point_all_spin_moments:
        for k, (side, _, _) in enumerate(patches):
            if side < 0:
                yaw_total = yaw_total.subs(Mz[k], 0)

    fy_total = sum(lat)
    out = {
        "Fy": finish(fy_total),
        "Mz": finish(yaw_total - T.gyro_yaw),
        "F_rail_L": finish(-sum(lat[k] for k, (s, _, _) in enumerate(patches) if s > 0)),
        "F_rail_R": finish(-sum(lat[k] for k, (s, _, _) in enumerate(patches) if s < 0)),
        "phi": phi_expr,
        "phid": phid_expr,
    }
    # per-slot patch outputs
    for slot in SLOTS:
        out[f"FN_{slot}"] = sp.Integer(0)
        out[f"FCX_{slot}"] = sp.Integer(0)
        out[f"FCY_{slot}"] = sp.Integer(0)
    q_l = q_r = y_l = y_r = sp.Integer(0)
    wear = {+1: sp.Integer(0), -1: sp.Integer(0)}
    for k, (side, pt, _u) in enumerate(patches):
        # wear number T gamma = Tx gamma_x + Ty gamma_y of the patch (J/m = N; Pearce and Sherratt 1991), the
        # creep forces on the wheel opposing the creepages
        (xi_x, xi_y, _), (fx, fy, _) = T.kin[k][0], patch_forces[k]
        wear[side] = wear[side] - finish(fx * xi_x + fy * xi_y)
        slot = ("L" if side > 0 else "R") + ("T" if pt.kind == "tread" else "F")
        n = T.kin[k][1]
        # a tabulated wheel can have several patches of one kind: their forces add up in its slot
        out[f"FN_{slot}"] = out[f"FN_{slot}"] + finish(FN[k])
        out[f"FCX_{slot}"] = out[f"FCX_{slot}"] + finish(Cx[k])
        out[f"FCY_{slot}"] = out[f"FCY_{slot}"] + finish(Cy[k])
        fz = finish(FN[k] * n[2] + T.Cz[k])
        fyk = finish(lat[k])
        if side > 0:
            q_l, y_l = q_l + fz, y_l - fyk
        else:
            q_r, y_r = q_r + fz, y_r + fyk
    out["Y_L"], out["Q_L"], out["Y_R"], out["Q_R"] = y_l, q_l, y_r, q_r
    out["TG_L"], out["TG_R"] = wear[+1], wear[-1]
    return out


def tabulated_roll(st: WheelsetState, p, profile) -> tuple:
    """Roll angle (rad) and rate (rad/s) of a wheelset on a tabulated pair (eqs 2.1, 2.2): from each wheel's centre
    height over its rail, continuous across contact jumps."""
    u_l, u_r = st.y - st.yr_l, st.yr_r - st.y
    phi = (profile.roll_radius(u_l, p, "left") - profile.roll_radius(u_r, p, "right")) / (2 * p["a"])
    phid = (profile.roll_slope(u_l, p, "left") + profile.roll_slope(u_r, p, "right")) * st.yd / (2 * p["a"])
    return phi, phid


#: The per-wheel balance terms of a tabulated wheel (``tabulated_wheel_terms``): each is linear in the wheel's
#: normal load FN_w (N), given as its coefficient ``_a`` and its value at FN_w = 0 ``_b``.
WHEEL_TERMS = ("vert", "roll", "yaw", "lat")


def tabulated_wheel_terms(side: str, branches: list[int], st: WheelsetState, p, profile, opts: Options) -> list:
    """One wheel's contribution to the balances of ``left_regime`` (tabulated pair, thesis 2.1.3), with only its
    branches ``branches`` as patches: [vert_a, vert_b, roll_a, roll_b, yaw_a, yaw_b, lat_a, lat_b] (N, N m per N
    of the wheel's load FN_w for ``_a``; N, N m for ``_b``), in the wheelset state and the roll symbols
    ``phi_w``, ``phid_w``.

    A tabulated patch carries its share of FN_w and saturates at a limit independent of the normal-force solve
    (``_PatchTerms.static_limits``), so every balance is linear in FN_w and the two wheels are coupled only by the
    2x2 solve of eqs 2.14-2.15 for their loads (``tabulated_combination``): a wheel whose other branches carry
    nothing can be evaluated with its loaded ones alone."""
    s = +1 if side == "left" else -1
    u = st.y - st.yr_l if side == "left" else st.yr_r - st.y
    pts = profile.patches("tread", u, p, side=side)
    patches = [(s, pts[b], u) for b in branches]
    T = _PatchTerms(patches, st, p, opts)
    limits = T.static_limits()
    if limits is None or opts.creep_load_scaling:
        raise ValueError("per-wheel tabulated contact needs normal-force-free adhesion limits and no load scaling")
    fn_w = sp.Symbol("FN_wheel")
    sub = {T.FN[k]: pt.share * fn_w for k, (_, pt, _) in enumerate(patches)}
    comp = {}
    for k in range(len(patches)):
        comp.update(T.creep(k, limits, None, True)[0])
    balance = {"vert": T.vert, "roll": T.roll, "yaw": T.yaw, "lat": sum(T.lat)}
    out = []
    for name in WHEEL_TERMS:
        full = sp.sympify(balance[name]).xreplace(sub).xreplace(comp).xreplace(T.geo)
        out += [sp.diff(full, fn_w), full.xreplace({fn_w: 0})]
    return out


def tabulated_combination(st: WheelsetState, p, opts: Options) -> tuple:
    """What ``combine_wheel_terms`` needs besides the wheels' terms: the wheelset's vertical load (N) and its
    gyroscopic roll and yaw moments (N m, ``bodies.wheelset_gyroscopic``) in the roll symbols ``phi_w``,
    ``phid_w``."""
    gyro_roll, gyro_yaw = wheelset_gyroscopic(st, *ROLL_SYMBOLS, p, opts)
    load = p["N_axle"] + p["m_w"] * p["g"]
    return load, gyro_roll, gyro_yaw


def combine_wheel_terms(tl, tr, load, gyro_roll, gyro_yaw) -> tuple:
    """(Fy, Mz, F_rail_L, F_rail_R) (N, N m, N, N) from the two wheels' terms (``tabulated_wheel_terms``) and the
    wheelset's vertical load (N) and gyroscopic moments (N m): the wheel loads from the vertical and roll balances
    (eqs 2.14-2.15, Cramer's rule), then every balance at them; for sympy and CasADi expressions alike."""
    va_l, vb_l, ra_l, rb_l, ya_l, yb_l, la_l, lb_l = tl
    va_r, vb_r, ra_r, rb_r, ya_r, yb_r, la_r, lb_r = tr
    b0, b1 = load - vb_l - vb_r, gyro_roll - rb_l - rb_r
    det = va_l * ra_r - va_r * ra_l
    fn_l = (b0 * ra_r - va_r * b1) / det
    fn_r = (va_l * b1 - b0 * ra_l) / det
    lat_l, lat_r = la_l * fn_l + lb_l, la_r * fn_r + lb_r
    return lat_l + lat_r, ya_l * fn_l + yb_l + ya_r * fn_r + yb_r - gyro_yaw, -lat_l, -lat_r


#: How each output transforms under the mirror map: (name it comes from, sign).
def _mirror_rule(name: str):
    if name in ("Fy", "Mz", "phi", "phid"):
        return name, -1
    if name == "F_rail_L":
        return "F_rail_R", -1
    if name == "F_rail_R":
        return "F_rail_L", -1
    for a, b in (("_L", "_R"), ("_R", "_L")):
        if name.endswith(a) and (name[:2] in ("Y_", "Q_") or name.startswith("TG_")):
            return name[: -2] + b, 1
    if name[-2:] in SLOTS:
        other = {"L": "R", "R": "L"}[name[-2]] + name[-1]
        return name[:-2] + other, (-1 if name.startswith("FCY") else 1)
    raise KeyError(name)


def mirror(result: dict, st: WheelsetState) -> dict:
    """The right-wheel regime derived from a left-wheel one: evaluate on S x and map the outputs back."""
    smap = st.mirror_map()
    mirrored = {k: sp.sympify(v).xreplace(smap) for k, v in result.items()}
    out = {}
    for name in result:
        src, sign = _mirror_rule(name)
        out[name] = sign * mirrored[src]
    return out


def flange_spring_regime(tread: dict, st: WheelsetState, p) -> dict:
    """The left wheel against its flange modelled as a spring: the tread's forces plus F = k_fl (u_L - y_FC),
    pushing the wheelset away from the left rail and the rail outwards (reported as the flange patch's normal
    force and in Y_L)."""
    f = p["k_fl"] * (st.y - st.yr_l - p["y_fc"])
    out = dict(tread)
    out["Fy"] = tread["Fy"] - f
    out["F_rail_L"] = tread["F_rail_L"] + f
    out["Y_L"] = tread["Y_L"] + f
    out["FN_LF"] = f  # the spring does no creep work: the wear numbers stay the tread's
    return out


def regime_expressions(st: WheelsetState, p, profile, opts: Options) -> dict[str, dict]:
    """Contact expressions for every regime the profile allows, keyed by the names in ``REGIMES``."""
    res = {"tread": left_regime("tread", st, p, profile, opts)}
    if "flange_spring" in profile.regimes:
        res["left_flange"] = flange_spring_regime(res["tread"], st, p)
        res["right_flange"] = mirror(res["left_flange"], st)
    if "two_point" in profile.regimes:
        res["left_two_point"] = left_regime("two_point", st, p, profile, opts)
        res["left_flange"] = left_regime("flange", st, p, profile, opts)
        sign = -1 if opts.right_two_point == "thesis_bug" else 1
        base = res["left_two_point"] if sign == 1 else left_regime("two_point", st, p, profile, opts, yfc_sign=-1)
        res["right_two_point"] = mirror(base, st)
        res["right_flange"] = mirror(res["left_flange"], st)
    return res


def tabulated_regime_outputs(st: WheelsetState, profile) -> dict:
    """Regime outputs of a tabulated profile (it has one set of equations; the outputs report where its flange
    branches carry load): per wheel 0 tread, 1 two-point (a flange branch touches), 2 flange (flange branches carry
    half the load or more); the pair coded as eq 2.44's regimes."""
    yfc = profile.flange_clearance()
    full = yfc + profile.two_point_band()
    out = {}
    for w, u in (("L", st.y - st.yr_l), ("R", st.yr_r - st.y)):
        if yfc == float("inf"):
            out[f"regime_{w}"] = sp.Integer(0)
        else:
            out[f"regime_{w}"] = sp.Piecewise((2, u > full), (1, u > yfc), (0, True))
    out["regime"] = sp.Piecewise((4, sp.Eq(out["regime_R"], 2)), (3, sp.Eq(out["regime_R"], 1)),
                                 (2, sp.Eq(out["regime_L"], 2)), (1, sp.Eq(out["regime_L"], 1)), (0, True)) \
        if yfc != float("inf") else sp.Integer(0)
    return out


def tread_excursion_rates(yd, F_rail_L, F_rail_R, yr_l, yr_r, rest_l, rest_r, k_rail, c_rail):
    """Eq 2.36 with the tread contact's rail forces: how fast each wheel's excursion towards its flange grows
    (m/s), (d/dt (y - y_rail,L), d/dt (y_rail,R - y)); for sympy and CasADi expressions alike."""
    return (yd - (F_rail_L - k_rail * (yr_l - rest_l)) / c_rail,
            (F_rail_R - k_rail * (yr_r - rest_r)) / c_rail - yd)


def sliding_layers(st: WheelsetState, p, profile, opts: Options | None, tread: dict | None) -> list:
    """The sliding-mode rule at the two-point boundary (``Options.two_point_entry``): per wheel
    [(two-point regime, layer condition, rate of the excursion in tread contact (m/s))]; empty for the printed
    eq 2.44, for profiles without two-point contact, or without the tread regime's expressions."""
    if opts is None:
        return []
    if opts.two_point_entry != "sliding" or "two_point" not in profile.regimes or tread is None:
        return []
    u_l, u_r = st.y - st.yr_l, st.yr_r - st.y
    yfc, d = p["y_fc"], sp.Float(opts.sliding_layer_m)
    rate_l, rate_r = tread_excursion_rates(st.yd, tread["F_rail_L"], tread["F_rail_R"], st.yr_l, st.yr_r,
                                           st.rest_l, st.rest_r, p["k_rail"], p["c_rail"])
    # the layer straddles y_FC: a sliding motion approaches y_FC asymptotically (eq 2.36 with u_dot = -k/c (u -
    # y_FC)), from either side within an integrator's error, and must be able to leave from either side
    return [("left_two_point", sp.And(u_l > yfc - d, u_l <= yfc + d), rate_l),
            ("right_two_point", sp.And(u_r > yfc - d, u_r <= yfc + d), rate_r)]


#: Placeholders for the tread-contact excursion rates in the sliding rule's conditions: the rates are large
#: expressions, which sympy's Piecewise would otherwise canonicalise in every condition (minutes for the
#: consistent contact); the code generator binds them to their values (``sliding_rates``).
RATE_SYMBOLS = {"left_two_point": sp.Symbol("rate_tread_L", real=True),
                "right_two_point": sp.Symbol("rate_tread_R", real=True)}


def sliding_rates(st: WheelsetState, p, profile, opts: Options | None, tread: dict | None) -> list:
    """[(placeholder, its value)] for the conditions of ``regime_conditions`` (empty without the rule)."""
    return [(RATE_SYMBOLS[r], rate) for r, _, rate in sliding_layers(st, p, profile, opts, tread)]


def regime_conditions(st: WheelsetState, p, profile, opts: Options | None = None, tread: dict | None = None):
    """Conditions of eq 2.44 in the order of `wheelset.m`: [(regime, condition)], the last is 'otherwise'.

    With ``opts`` and the tread regime's expressions ``tread``, the two-point conditions carry the sliding-mode
    rule of ``sliding_layers``, with the rates as the placeholders of ``RATE_SYMBOLS``."""
    u_l = st.y - st.yr_l
    u_r = st.yr_r - st.y
    if "flange_spring" in profile.regimes:
        return [("right_flange", u_r > p["y_fc"]), ("left_flange", u_l > p["y_fc"]), ("tread", sp.true)]
    if "two_point" not in profile.regimes:
        return [("tread", sp.true)]
    yfc, tol = p["y_fc"], p["y_fctol"]
    layers = sliding_layers(st, p, profile, opts, tread)
    top = sp.Float(opts.sliding_layer_m) if layers else sp.Integer(0)
    held = {r: sp.And(layer, RATE_SYMBOLS[r] > 0) for r, layer, _ in layers}
    return [
        ("right_flange", u_r > yfc + tol),
        ("right_two_point", sp.Or(u_r > yfc + top, held.get("right_two_point", sp.false))),
        ("left_flange", u_l > yfc + tol),
        ("left_two_point", sp.Or(u_l > yfc + top, held.get("left_two_point", sp.false))),
        ("tread", sp.true),
    ]
