"""Continuation of periodic orbits (hunting limit cycles) in speed: pseudo-arclength or amplitude steps on the
shooting equations (``shooting.py``), started from the Hopf point or from a simulated run (``cycles.py``),
with the branch's folds, grazings, secondary bifurcations and Hopf type.

A fold is an extremum of V along the branch.  Orbits that touch the flange cross contact-regime switches: their
Jacobians take the saltation matrices there, so Newton converges and the multipliers are right through two-point
and flange contact; on the two-point boundary the orbit follows the models' sliding motion (``modelgen`` option
``two_point_entry``).  A period doubling (a real multiplier through -1) and a torus (a complex pair through the
unit circle) are reported between the two orbits they lie between.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.cycles import CYCLE_SETTLED, cycle_from_run
from railhunt.solvers.dynamics.shooting import (
    CLASSIFY_ORBITS,
    FD_ABOVE_STATES,
    Corrector,
    CorrectorStats,
    OrbitPoint,
)
from railhunt.solvers.dynamics.stability import equilibrium, modes, moves_wheelsets, reference_wheelset
from railhunt.solvers.runtime.choices import one_of
from railhunt.solvers.runtime.model import Model

#: an extremum of V along a branch is a fold only where V turns back from it by more than this (m/s) on both
#: sides (``folds_of``): on a branch that stands vertical in speed, V changes between orbits by 1e-5 m/s and less,
#: the shooting's noise in V (about 3e-6 m/s, above) flips its sign, and three such orbits made "folds" at equal
#: speeds (Table 4-3's soft cells on the vehicle, benchmarks/RESULTS.md); a turn that shallow is no critical speed
FOLD_DV_MPS = 1e-3


#: Continuation step parametrisations: pseudo-arclength in (orbit, period, speed), or steps in amplitude
PARAMETRISATIONS = ("arclength", "amplitude")


#: How orbit Jacobians (monodromy matrices) are found: auto, CVODES sensitivities with saltation, or differences
MONODROMY = ("auto", "saltation", "differences")


@dataclass
class Branch:
    model: str
    hopf_speed_mps: float
    hopf: str                       # "subcritical" | "supercritical" | "undetermined"; "unknown" from a run
    points: list[OrbitPoint] = field(default_factory=list)
    folds_mps: list[float] = field(default_factory=list)
    #: secondary bifurcations: (speed m/s, "period_doubling" | "torus"), at the later of the two orbits
    secondary: list[tuple[float, str]] = field(default_factory=list)
    nonlinear_critical_speed_mps: float | None = None
    status: str = ""
    #: body name of the wheelset whose lateral motion sets the amplitudes and the phase condition
    #: (``stability.reference_wheelset`` of the Hopf mode)
    amplitude_wheelset: str = ""
    #: the branch stopped because it left its amplitude or speed range (not because its steps ran out or failed)
    left_range: bool = False
    #: the last grazing-sliding bifurcation (m/s) a branch followed from a run met: the speed at which the contact
    #: time of the wheelset whose contact is vanishing reaches zero (``grazing_speed``)
    grazing_mps: float | None = None
    #: the branch ends there (a run just below the grazing left the cycle: a non-smooth fold); else the cycle
    #: persisted on the tread and the branch goes on past it
    ends_at_grazing: bool = False
    #: label of the wheelset that decided the ramp's answer where ``nonlinear_speed`` fell back on it
    decided_by: str = ""
    #: where the branch was started: "hopf" (the Hopf point) or "run" (the cycle a simulated run settled on)
    origin: str = "hopf"


#: this close (relative, of the speed) above its extrapolated grazing speed (``grazing_speed``) a branch followed
#: from a run hops across the grazing by a run just below it (``continue_orbits``): the steps there crawl (on the
#: vehicle's flange branch, Table 4-3's (2.85e6, 5.84e5) cell, 0.25 m/s at 45 m/s, 0.01-0.05 m/s and 1-2 minutes
#: each below 43.3 m/s, with the estimate settled at 42.52-42.55 m/s).  There the cycle persists on the tread: runs
#: on from the last orbit, 60 s at each speed, keep a 7.8-8.1 mm cycle down to 40.5 m/s and decay at 40.0
GRAZING_STOP_REL = 0.015


def grazing_speed(before: OrbitPoint, after: OrbitPoint, earlier: OrbitPoint | None = None) -> float | None:
    """Where the branch through the orbits ``before`` and ``after`` loses a wheelset's off-tread contact (m/s): a
    grazing-sliding bifurcation, in which the sliding segment on the two-point boundary shrinks to nothing as the
    orbit's turning point comes off the boundary.  Near it the segment's duration t goes as the square root of the
    distance to the bifurcation (the flow near the boundary's fold is parabolic: di Bernardo, Budd, Champneys &
    Kowalczyk, *Piecewise-smooth Dynamical Systems*, Springer 2008, ch. 8), so t^2 is linear in V and is
    extrapolated to zero.  With an ``earlier`` orbit whose contact time is larger still, t^2 = a (V - V_g) +
    b (V - V_g)^2, the law with its next term, goes through all three: the orbits the estimate comes from are
    10-20 ms from the grazing, where the law alone is rough.  (On Table 4-3's vehicle cells the line through the
    last two put the grazing at 40.24 m/s where the unstable orbit at 40.38 had already lost the contact and runs
    keep the cycle at 40.5, and at 37.12 beside a ramp's 37.19-37.28; the parabola through three: 40.34 and
    37.20.)  The parabola's root is taken only beyond ``after`` and no further than 4x the line's.  Of the
    wheelsets whose contact time falls from ``before`` to ``after``, the speed met first beyond ``after``; None
    when none falls."""
    if before.contact_s is None or after.contact_s is None:
        return None
    v1, v2 = before.speed_mps, after.speed_mps
    three = earlier is not None and earlier.contact_s is not None and (earlier.speed_mps - v1) * (v1 - v2) > 0
    best = None
    for w, (t1, t2) in enumerate(zip(before.contact_s, after.contact_s, strict=True)):
        if t2 <= 0 or t2 >= t1 or v1 == v2:
            continue
        vg = v2 - t2 ** 2 * (v2 - v1) / (t2 ** 2 - t1 ** 2)
        if three and earlier.contact_s[w] > t1:
            V = np.array([earlier.speed_mps, v1, v2])
            roots = np.roots(np.polyfit(V - v2, np.array([earlier.contact_s[w], t1, t2]) ** 2, 2))
            d = vg - v2   # the direction of travel, and the line's distance
            beyond = [r.real for r in roots if abs(r.imag) < 1e-12 and 0 < r.real / d <= 4]
            if beyond:
                vg = v2 + min(beyond, key=abs)
        if best is None or abs(vg - v2) < abs(best - v2):
            best = vg
    return None if best is None else float(best)


def continue_orbits(model: Model, p: np.ndarray | None = None, u: np.ndarray | None = None,
                    amplitude0: float = 2e-4, ds: float = 5e-4, n_points: int = 40, v_range=(1.0, 200.0),
                    max_amplitude: float | None = None, newton_tol: float = 1e-9, ds_max: float = 1.0,
                    progress: Callable[[OrbitPoint, int, int], None] | None = None,
                    parametrisation: str = "arclength", da_max: float = 1e-3, monodromy: str = "auto",
                    da_min: float = 1e-7, start: tuple[np.ndarray, float] | None = None) -> Branch:
    """Follow the branch of limit cycles born at the (hunting) Hopf point; amplitudes in m, speeds in m/s.

    ``progress(point, step, n_points)`` is called after every orbit found.  ``parametrisation``: "arclength"
    (pseudo-arclength in (x0, T, V), steps ``ds`` up to ``ds_max``) or "amplitude" (natural continuation in the
    turning-point amplitude of the branch's wheelset, ``stability.reference_wheelset``, steps up to ``da_max``
    m): the latter is well posed where the branch stands vertical in speed (a conical tread's family of cycles,
    on which pseudo-arclength steps shrink to nothing) and through the flange, but cannot pass a fold in
    amplitude.

    ``monodromy``: how the Jacobian of an orbit that switches contact regimes is found: "saltation" (CVODES
    sensitivities between the switches, saltation matrices at them), "differences" (central differences of the
    flow, ``Shooting.jac_differences``, for every orbit), or "auto": differences above FD_ABOVE_STATES states, for
    switching orbits and for tread orbits after the first CLASSIFY_ORBITS.  With differences, a tread orbit whose
    CVODES sensitivities fail gets its Jacobian by differences too.  ``da_min`` (m): amplitude steps that fail
    below it hand over to pseudo-arclength (where the measured wheelset's amplitude turns back).

    ``start`` = (x, V): begin instead on the cycle that a run from state x at speed V (m/s) settles on
    (``cycles.cycle_from_run``, 60 s: on the vehicle 20 s from the hunting motion at 88.9 m/s left Newton no orbit
    at 60 m/s), and follow it by pseudo-arclength (with the flange's saltation sensitivities) towards lower
    speeds, through its fold: the flange-hunting branch, which on stiff cells is not reached from the Hopf point
    (Table 4-3's (2.85e6, 5.84e5) vehicle cell: its Hopf branch folds on the tread at 68.2 m/s, while the
    flange-hunting motion lasts down to about 40 m/s).  The phase condition is then a section in tread contact
    and the steps' guesses parabolic (``_predictor``).  Where a stable branch's flange contact vanishes (a
    grazing-sliding bifurcation, ``grazing_speed``: ``grazing_mps``) the steps crawl; within ``GRAZING_STOP_REL``
    of it a run from the last orbit just below it decides (``_grazing_hop``).  The branch's ``origin`` is then
    "run"."""
    one_of("parametrisation", parametrisation, PARAMETRISATIONS)
    one_of("monodromy", monodromy, MONODROMY)
    p = model.p_default.copy() if p is None else np.asarray(p, dtype=float).copy()
    u = model.u_default.copy() if u is None else np.asarray(u, dtype=float)
    lin = critical_speeds(model, p, u, n_grid=80, v_max=v_range[1])
    if lin.critical_speed_mps is None:
        return Branch(model.name, float("nan"), "none", status=lin.status)
    Vh = lin.critical_speed_mps
    n = model.nx
    through = parametrisation == "amplitude" or start is not None
    if max_amplitude is None:  # through two-point contact: the band is 1 mm of rail deflection (146 kN) here
        y_fc = model.flange_clearance(p)
        max_amplitude = (y_fc + (model.two_point_band(p) if through else 0.0)) if np.isfinite(y_fc) else 0.02
    z, ref = _hopf_guess(model, p, u, Vh, amplitude0)
    differences = monodromy == "differences" or (monodromy == "auto" and n > FD_ABOVE_STATES)
    # the phase condition x0[k] = c: from the Hopf point the lateral rate of the branch's wheelset, c = 0 (a
    # turning point); from a run a section in tread contact (``cycles.cycle_from_run``)
    c = Corrector(model, p, u, ref.lateral, ref.lateral_rate, newton_tol,
                  switching=through and any(w.regime_output is not None for w in model.structure.wheelsets),
                  differences=differences, tread_differences_after=0 if monodromy == "differences" else CLASSIFY_ORBITS)
    branch = Branch(model.name, Vh, "unknown", amplitude_wheelset=ref.body, origin="hopf" if start is None else "run")
    first = c.at_amplitude(amplitude0)
    if start is not None:
        report: dict = {}
        z, c.phase = cycle_from_run(model, p, u, start[0], float(start[1]), ref.lateral_rate, report=report)
        c.stats.settle_drift = report.get("settle_drift", (0.0, 0.0))
        first = c.at_speed(z[n + 1])   # the first orbit at the run's speed; pseudo-arclength from there
    z, J, ok = c.newton(z, first)
    if not ok:
        branch.status = _first_orbit_failure(c.stats, start)
        return branch
    branch.points.append(c.point(z, J))
    if progress:
        progress(branch.points[-1], 0, n_points)
    step0 = 0
    if parametrisation == "amplitude" and start is None:
        # amplitude steps up the (near-vertical) tread part of the branch and on, in shorter steps, through the
        # flange, where the branch bends in speed and may fold; pseudo-arclength from where they fail
        z, step0, go_on = _amplitude_steps(branch, c, z, amplitude0, max_amplitude, (da_min, da_max), n_points,
                                           v_range, progress, model.flange_clearance(p))
        if not go_on or step0 >= n_points:
            return _finished(branch, Vh)
        J = c.residual(z, first)[2]   # at the amplitude steps' last orbit
    _arclength_steps(branch, c, z, J, step0, n_points, ds, ds_max, max_amplitude, v_range, progress)
    return _finished(branch, Vh)


def _hopf_guess(model: Model, p: np.ndarray, u: np.ndarray, Vh: float, amplitude0: float):
    """The first guess from the Hopf point at ``Vh`` (m/s), z = (x* + a Re(v e^{i theta}), 2 pi / omega, Vh) with
    the phase chosen so that the lateral rate of the branch's wheelset is 0 at x0, and that wheelset (the one the
    Hopf mode moves most, ``stability.reference_wheelset``)."""
    q = model.with_speed(p, Vh)
    xe = equilibrium(model, q, u)
    md = modes(model, model.jac_x(xe, u, q))
    # the lateral mode nearest the imaginary axis (a 3-D vehicle's undamped bogie pitch lies nearer, 1e-8 1/s)
    hop = min((m for m in md if m.frequency_hz > 0 and moves_wheelsets(model, m.shape)),
              key=lambda m: abs(m.eigenvalue.real))
    v = np.array([hop.shape[s] for s in model.state_names])
    ref = reference_wheelset(model, v)
    theta = -np.angle(v[ref.lateral_rate]) + np.pi / 2
    w = (v * np.exp(1j * theta)).real
    w = w / w[ref.lateral]
    return np.concatenate([xe + amplitude0 * w, [2 * np.pi / abs(hop.eigenvalue.imag), Vh]]), ref


def _first_orbit_failure(stats: CorrectorStats, start) -> str:
    """The status of a branch whose first orbit Newton could not find."""
    why = stats.integration_error
    drift, t_run = stats.settle_drift
    # a run that never settles has no periodic orbit to start on: the bogies' motions beat (the coach at 45 m/s,
    # both bogies in flange contact, its section drifting 1e-3 per period after 240 s), and Newton cannot
    # converge; that is the answer, not a numerical failure
    unsettled = (f" (the run did not settle on a periodic cycle: its section still moves {drift:.1e} per "
                 f"period after {t_run:g} s, so the hunting there is quasi-periodic or chaotic; start from a "
                 f"lower speed)") if drift >= CYCLE_SETTLED else ""
    return ("Newton failed on the first orbit " + ("near the Hopf point" if start is None else
                                                   f"from the run at {start[1]:g} m/s")
            + (f" (the shooting integration failed: CVODES {why})" if why else "") + unsettled)


def _finished(branch: Branch, Vh: float) -> Branch:
    """The branch's Hopf type (from the Hopf point only) and its lowest stable cycle."""
    if branch.origin == "hopf":
        branch.hopf = hopf_kind(branch.points, Vh)
    stable = [q.speed_mps for q in branch.points if q.stable]
    branch.nonlinear_critical_speed_mps = min(stable) if stable else None
    return branch


def _record(branch: Branch, pt: OrbitPoint, step: int, n_points: int, progress) -> None:
    """Append an orbit, report it and update the folds and secondary bifurcations."""
    branch.points.append(pt)
    if progress:
        progress(pt, step, n_points)
    branch.folds_mps = folds_of(branch.points)
    for kind in secondary_bifurcations(branch.points[-2], pt):
        branch.secondary.append((pt.speed_mps, kind))


def _arclength_steps(branch: Branch, c: Corrector, z: np.ndarray, J: np.ndarray, step0: int, n_points: int,
                     ds: float, ds_max: float, max_amplitude: float, v_range, progress) -> None:
    """Pseudo-arclength steps from the orbit z (its flow Jacobian J) until the steps run out, shrink to nothing,
    leave the range or end at a grazing; the branch's status says which."""
    n = c.n

    def downwards(t):
        return -t[n + 1]   # from a simulated cycle: towards lower speeds, where its fold lies

    # towards growing amplitude from the Hopf point
    tan = c.tangent(J, downwards if branch.origin == "run" else (lambda t: t[c.iy]))
    J_orbit = J
    zs = [z]   # this stretch's orbits, for the predictor
    last_grazing = None   # the last grazing hopped or stopped at (m/s, through two orbits)
    for step in range(step0, n_points):
        zp = _predictor(zs, ds, tan)

        def arc(zz, zp=zp, tan=tan):
            return float(np.dot(tan, zz - zp)), tan

        zn, J, ok = c.newton(zp, arc, it=15, J0=J_orbit)
        ok = ok and c.on_branch(zn, branch.points[-1].amplitude_m)
        if not ok:
            ds *= 0.5
            if ds < 1e-6:
                branch.status = f"{len(branch.points)} orbits; stopped: step size underflow"
                return
            continue
        z, J_orbit = zn, J
        zs.append(z)
        if c.stats.iterations <= 3 or c.stats.jacobians <= 1:
            # easy step: lengthen the next one.  On a switching orbit "easy" is chord steps with at most one new
            # Jacobian: its cost, not the plain flows', sets the step's (on the vehicle's flange branch the steps
            # stayed at 0.17 m/s, 25 s each, under the iteration count alone)
            ds = min(ds_max, 1.5 * ds)
        tan = c.tangent(J, lambda t, prev=tan: np.dot(t, prev))
        pt = c.point(z, J)
        _record(branch, pt, step + 1, n_points, progress)
        if pt.amplitude_m > max_amplitude or not (v_range[0] < pt.speed_mps < v_range[1]):
            branch.status = f"{len(branch.points)} orbits; stopped: left the range (amplitude or speed)"
            branch.left_range = True
            return
        vg = grazing_speed(branch.points[-2], pt) if branch.origin == "run" else None
        if (vg is not None and pt.stable and 0 <= pt.speed_mps - vg < GRAZING_STOP_REL * pt.speed_mps
                and (last_grazing is None or vg < last_grazing - GRAZING_STOP_REL * pt.speed_mps)):
            # (each grazing once: on the vehicle the leading wheelset's at 42.5 m/s, the second's at 40.2-40.8)
            last_grazing = vg
            hop = _grazing_hop(branch, c, z, vg, step + 1, n_points, progress)
            if hop is None:
                return
            z, J_orbit = hop
            zs = [z]
            tan = c.tangent(J_orbit, downwards)
    branch.status = f"{len(branch.points)} orbits in {n_points} continuation steps"


def _grazing_hop(branch: Branch, c: Corrector, z: np.ndarray, vg: float, step: int, n_points: int, progress
                 ) -> tuple[np.ndarray, np.ndarray] | None:
    """Across a grazing at ``vg`` (m/s), extrapolated, where the steps crawl as the sliding segment vanishes:
    whether the cycle persists past it (on the tread) or ends there (a non-smooth fold) is decided by a run just
    below it from the last orbit z.  The (orbit, flow Jacobian) the branch goes on from, or None where it ends
    (``ends_at_grazing``)."""
    pt = branch.points[-1]
    # the speed itself through the last three orbits; the decision and the run's speed stay with the line through
    # two, steadier where the contact times change little (through three, the estimate jumped 42.97 -> 42.12 ->
    # 42.70 m/s over consecutive orbits on Table 4-3's (2.85e6, 5.84e5) cell)
    branch.grazing_mps = grazing_speed(branch.points[-2], pt, branch.points[-3] if len(branch.points) > 2 else None)
    v_hop = vg - max(pt.speed_mps - vg, 0.005 * vg)
    try:
        z_hop, phase_hop = cycle_from_run(c.model, c.p, c.u, z[:c.n], v_hop, c.iyd)
    except ValueError:
        z_hop = None
    if z_hop is not None:
        phase_prev, c.phase = c.phase, phase_hop
        z_new, J_new, ok = c.newton(z_hop, c.at_speed(v_hop))
        if ok and c.on_branch(z_new, pt.amplitude_m):
            new = c.point(z_new, J_new)
            branch.points.append(new)
            if progress:
                progress(new, step, n_points)
            return z_new, J_new
        c.phase = phase_prev
    branch.ends_at_grazing = True
    branch.status = (f"{len(branch.points)} orbits; ends where a wheelset's flange contact vanishes "
                     f"(grazing-sliding, extrapolated: {branch.grazing_mps:.2f} m/s; a run at {v_hop:.2f} m/s "
                     "from the last orbit leaves the cycle)")
    return None


def _amplitude_steps(branch: Branch, c: Corrector, z: np.ndarray, a0: float, a_max: float, da_range, n_points: int,
                     v_range, progress, a_flange: float = np.inf) -> tuple[np.ndarray, int, bool]:
    """Natural continuation in the turning-point amplitude a = x0[y] - x*[y](V) (m) from the first orbit z, until
    the amplitude steps fail: then (last orbit, steps taken, True) for pseudo-arclength to go on from; (.., False)
    when the branch left the range or the steps ran out.  No step jumps past ``a_flange`` (m, the flange
    clearance) by more than 10 um, and from there, or from the first orbit that switches contact regimes, steps
    are at most ``da_max`` / 20: in flange contact the whole branch lies within the two-point band (about 1 mm)
    while its speed changes by metres per second.  Amplitude is a good parameter there (V(a) has its folds as
    extrema, found by the vertex of a parabola through three orbits); where the amplitude itself turns back the
    steps fail and pseudo-arclength takes over."""
    n = c.n
    da_min, da_max = da_range
    a, da = a0, min(da_max, max(a0, 1e-5))
    z_prev = a_prev = None
    cap = da_max
    for step in range(1, n_points + 1):
        while True:
            a_new = min(a + min(da, cap), a_max, a_flange + 1e-5 if a < a_flange else np.inf)
            zp = z if z_prev is None else z + (z - z_prev) * (a_new - a) / (a - a_prev)   # secant predictor
            zn, J, ok = c.newton(zp, c.at_amplitude(a_new), it=15, guard=True)
            if ok:
                break
            da = 0.5 * min(da, cap)
            if da < da_min:
                return z, step - 1, True
        z_prev, a_prev, z, a = z, a, zn, a_new
        if c.stats.iterations <= 3:
            da = min(da_max, 1.5 * da)
        pt = c.point(z, J)
        _record(branch, pt, step, n_points, progress)
        if a >= a_max or not (v_range[0] < pt.speed_mps < v_range[1]):
            branch.status = f"{len(branch.points)} orbits; stopped: reached the amplitude limit or left the speed range"
            branch.left_range = True
            return z, step, False
        if cap == da_max and (a >= a_flange or (c.pw is not None and c.pw.switches_on(z[:n], z[n], z[n + 1]))):
            cap = da_max / 20
    branch.status = f"{len(branch.points)} orbits in {n_points} amplitude steps"
    return z, n_points, False


def _predictor(zs: list[np.ndarray], ds: float, tan: np.ndarray) -> np.ndarray:
    """The next orbit's guess ``ds`` beyond the last of ``zs`` along the branch: the tangent step from one orbit,
    and from three or more the parabola through the last three in their chord length.  On the vehicle's flange
    branch (Table 4-3's (2.85e6, 5.84e5) cell, 45-43.4 m/s), where Newton converges only from within about 1e-4 (a
    rate's guess off by 1e-3 diverged even with the exact Jacobian), the parabola's guess was 4-9x closer than the
    secant's at steps of 0.1-0.25 m/s."""
    if len(zs) < 3:
        return zs[-1] + ds * tan
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(zs[-3:], axis=0), axis=1))])
    t = s[-1] + ds
    w = [np.prod([(t - s[j]) / (s[i] - s[j]) for j in range(3) if j != i]) for i in range(3)]
    return sum(wi * zi for wi, zi in zip(w, zs[-3:], strict=True))


def folds_of(points: list[OrbitPoint], dv: float = FOLD_DV_MPS) -> list[float]:
    """The folds (m/s) of a branch, in order along it: the extrema of V from which V turns back by more than
    ``dv`` (m/s) on either side (a zigzag filter over the orbits' speeds, ``FOLD_DV_MPS``), each at the vertex of
    the parabola V(a) through the extreme orbit and its neighbours where their amplitudes are monotone (amplitude
    steps), else at the extreme orbit's speed.  The vertex is taken only where it moves the fold by at most half
    the larger of the two speed steps beside it (on a parabola through evenly spaced orbits it moves it by at
    most a quarter): where V(a) kinks, as where a branch turns on reaching the flange, the parabola through the
    kink extrapolates far past the orbits (30.50 m/s from orbits at 30.764, 30.764 and 30.995 m/s, the vehicle
    of Table 4-3's (9.12e5, 5.84e5) cell), and the extreme orbit is the fold."""
    v = [q.speed_mps for q in points]
    folds: list[float] = []
    d, k = 0, 0
    for i in range(1, len(v)):
        if d == 0:
            if abs(v[i] - v[0]) > dv:
                d, k = (1 if v[i] > v[0] else -1), i
        elif d * (v[i] - v[k]) > 0:
            k = i
        elif d * (v[k] - v[i]) > dv:
            a = [q.amplitude_m for q in points[k - 1:k + 2]]
            monotone = len(a) == 3 and (a[0] - a[1]) * (a[1] - a[2]) > 0
            vt = _vertex(a, v[k - 1:k + 2]) if monotone else v[k]
            if abs(vt - v[k]) > 0.5 * max(abs(v[k - 1] - v[k]), abs(v[k + 1] - v[k])):
                vt = v[k]
            folds.append(vt)
            d, k = -d, i
    return folds


def _vertex(a: list[float], v: list[float]) -> float:
    """Extreme value (m/s) of the parabola through three (amplitude, speed) points."""
    c = np.polyfit(np.asarray(a) - a[1], v, 2)
    if c[0] == 0:
        return float(v[1])
    return float(np.polyval(c, -c[1] / (2 * c[0])))


def _unstable_counts(mult: np.ndarray, tol: float = 1e-6) -> tuple[int, int]:
    """(real multipliers below -1, complex multipliers outside the unit circle) among the nontrivial ones."""
    nontriv = np.delete(mult, np.argmin(np.abs(mult - 1)))
    real = np.abs(nontriv.imag) <= tol * np.maximum(1.0, np.abs(nontriv))
    out = np.abs(nontriv) > 1 + tol
    return int(np.sum(real & out & (nontriv.real < 0))), int(np.sum(~real & out))


def secondary_bifurcations(before: OrbitPoint, after: OrbitPoint) -> list[str]:
    """Secondary bifurcations between two orbits from their Floquet multipliers: "period_doubling" when a real
    multiplier crosses -1, "torus" (Neimark-Sacker) when a complex pair crosses the unit circle, each by more than
    the coarser of the two orbits' multiplier resolutions."""
    tol = max(before.multiplier_tol, after.multiplier_tol)
    (pd0, ns0) = _unstable_counts(np.asarray(before.multipliers), tol)
    (pd1, ns1) = _unstable_counts(np.asarray(after.multipliers), tol)
    return (["period_doubling"] if pd0 != pd1 else []) + (["torus"] if ns0 != ns1 else [])


def hopf_kind(points: list[OrbitPoint], v_hopf: float) -> str:
    """Sub- or supercritical, from the branch's own first orbits: a supercritical Hopf bends towards higher
    speed with stable orbits, a subcritical one towards lower speed with unstable orbits.  Orbits that say
    otherwise (say, towards higher speed but unstable) give "undetermined" rather than a verdict the data
    contradict."""
    first = points[: min(CLASSIFY_ORBITS, len(points))]
    if len(first) < 2:
        return "undetermined"
    forward = first[-1].speed_mps > v_hopf
    stable = sum(q.stable for q in first[1:]) > (len(first) - 1) / 2
    if forward and stable:
        return "supercritical"
    if not forward and not stable:
        return "subcritical"
    return "undetermined"
