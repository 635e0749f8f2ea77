"""Linear stability: centred equilibrium, eigenvalues with frequency, damping and mode shapes.

The centred equilibrium is not x = 0: the lateral components of the tread normal forces push each rail
outwards by a few tens of micrometres (MODEL_NOTES.md), so it is solved for by Newton's method with the
exact Jacobian.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from railhunt.solvers.runtime.model import Model


class EquilibriumError(RuntimeError):
    pass


def free_motion(model: Model, J: np.ndarray) -> str:
    """The names of the states (up to three) that make up the null space of ``J``: a motion nothing restores."""
    vt = np.linalg.svd(J)[2]
    v = np.abs(vt[-1])
    big = [k for k in np.argsort(v)[::-1] if v[k] > 0.3 * v.max()][:3]
    return ", ".join(model.state_names[k] for k in big)


def equilibrium(model: Model, p: np.ndarray, u: np.ndarray | None = None, x0=None, tol: float = 1e-12,
                max_iter: int = 50) -> np.ndarray:
    """Centred equilibrium x* with rhs(x*) = 0, by Newton from x0 (default 0) with the exact Jacobian.

    A three-dimensional vehicle (``Model.spatial``) without ``x0`` starts with its wheels on the rails:
    each wheelset on its rails' centre line, its vertical coordinates settled; and its track inputs are reached
    in ``INPUT_STAGES`` steps from the design track, each solved from the last (one Newton step from the centred
    state into a curve would leave a wheel lifted, where its contact has no stiffness to guide the next).
    Raises EquilibriumError naming the residual if Newton does not converge.
    """
    if x0 is None and model.spatial:
        u_end = model.u_default if u is None else np.asarray(u, dtype=float)
        x = settled(model, np.zeros(model.nx), None, p)
        stages = INPUT_STAGES if np.any(u_end != model.u_default) else 1
        for k in range(1, stages + 1):
            us = model.u_default + (u_end - model.u_default) * k / stages
            x = _newton(model, p, us, settled(model, _on_rails(model, x, us), us, p) if k == 1 else x, tol, max_iter)
        return x
    x = np.zeros(model.nx) if x0 is None else model.check_state(x0, "initial guess").copy()
    return _newton(model, p, u, x, tol, max_iter)


#: the steps in which a three-dimensional vehicle's equilibrium is carried from the design track to its inputs
INPUT_STAGES = 10


def _newton(model: Model, p: np.ndarray, u, x: np.ndarray, tol: float, max_iter: int) -> np.ndarray:
    scale = 1.0
    for _ in range(max_iter):
        f = model.rhs(x, u, p)
        res = np.max(np.abs(f))
        if res < tol * scale:
            return x
        J = model.jac_x(x, u, p)
        try:
            dx = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            raise EquilibriumError(f"{model.name} has no equilibrium: {free_motion(model, J)} is free (the "
                                   f"Jacobian is singular: nothing restores it; give it a stiffness)") from None
        x = x + dx
        scale = max(1.0, np.max(np.abs(J)) * 1e-6)
        # at the round-off floor the residual stops falling while the step is already negligible: converged (a
        # three-dimensional vehicle's floor is about 1e-11: its vertical balances cancel forces of 1e5 N, and its
        # nearly free whole-vehicle motion turns that noise into steps of 1e-14)
        if np.max(np.abs(dx)) <= 1e-12 * max(1.0, np.max(np.abs(x))) and res < 1e-9 * scale and np.all(
                np.abs(x) < 10.0):  # (not on a diverging iterate: equilibrium states are metres and radians)
            return x
    raise EquilibriumError(f"Newton did not converge in {max_iter} iterations (residual {res:.3e})")


def settled(model: Model, x, u=None, p=None, stages: int = 10, max_iter: int = 30) -> np.ndarray:
    """``x`` with the vertical coordinates and spin perturbations (``Model.vertical_states``) at rest and in
    balance for its other coordinates, by Newton with the exact Jacobian: a lateral disturbance of a
    three-dimensional vehicle starts with its wheels on the rails, not millimetres into them or above them (a
    wheel's penetration is tens of micrometres).  The lateral state (and the track inputs ``u``) are reached in
    ``stages`` steps from the centred one, each settled from the last: from the centred heights a wheel
    millimetres out would be lifted off its rail, where its contact has no stiffness to guide Newton."""
    unknowns, rows = model.vertical_states()
    target = model.check_state(x).copy()
    target[[r for r in rows if r not in unknowns]] = 0.0
    held = np.ones(model.nx, dtype=bool)
    held[unknowns] = False
    x = np.zeros(model.nx)
    u_end = model.u_default if u is None else np.asarray(u, dtype=float)
    for stage in range(1, stages + 1):
        x[held] = target[held] * stage / stages
        us = model.u_default + (u_end - model.u_default) * stage / stages
        for _ in range(max_iter):
            f = model.rhs(x, us, p)[rows]
            dx = np.linalg.solve(model.jac_x(x, us, p)[np.ix_(rows, unknowns)], -f)
            x[unknowns] += dx
            if np.max(np.abs(dx)) < 1e-11:  # (the spin's balance has a round-off floor of about 1e-12 rad/s)
                break
        else:
            raise EquilibriumError(f"{model.name}: the vertical coordinates do not settle for this lateral state "
                                   f"(residual {np.max(np.abs(f)):.3g}): a wheel off its rail?")
    return x


def start_state(model: Model, p: np.ndarray | None = None, name: str = "thesis") -> np.ndarray:
    """The manifest's initial state ``name`` (the thesis disturbance) as a run starts from it at parameters ``p``:
    a three-dimensional model's with its vertical coordinates settled (``settled``)."""
    x = model.initial_state(name)
    return settled(model, x, None, p) if model.spatial else x


def _on_rails(model: Model, x: np.ndarray, u: np.ndarray | None) -> np.ndarray:
    """``x`` with each wheelset's lateral coordinate on the centre line of its rails (the track inputs ``u``)."""
    x = x.copy()
    exc = model.rail_excursions(x, u)
    for k, w in enumerate(model.structure.wheelsets):
        x[w.lateral] -= 0.5 * (exc[2 * k] - exc[2 * k + 1])
    return x


@dataclass
class Mode:
    eigenvalue: complex
    frequency_hz: float
    damping_ratio: float
    shape: dict[str, complex]
    dominant: str

    def describe(self) -> str:
        lam = self.eigenvalue
        return (f"{lam.real:+11.4f} {lam.imag:+11.4f}j  f = {self.frequency_hz:7.3f} Hz  "
                f"zeta = {self.damping_ratio:+.4f}  ({self.dominant})")


def body_of(model: Model, index: int) -> str:
    """Label of the body that state ``index`` belongs to (from the structure block)."""
    b = model.structure.body_of_state(index)
    return b.label if b is not None else "state"


def modes(model: Model, J: np.ndarray) -> list[Mode]:
    """Eigenvalues of J sorted by decreasing real part, with frequency (Hz), damping ratio and mode shape.

    The shape is normalised on the largest displacement-type state (metres and radians are compared as they
    are, as engineers read them: 1 mrad yaw against 1 mm lateral).
    """
    lam, vec = np.linalg.eig(J)
    order = np.argsort(-lam.real)
    out = []
    disp_idx = sorted({k for b in model.structure.bodies for k in b.coordinates.values()})
    for k in order:
        l_k, v = lam[k], vec[:, k]
        if l_k.imag < -1e-9:
            continue  # report each complex pair once
        w = abs(l_k)
        zeta = -l_k.real / w if w > 0 else 1.0
        ref = disp_idx[int(np.argmax(np.abs(v[disp_idx])))] if disp_idx else int(np.argmax(np.abs(v)))
        v = v / v[ref] if abs(v[ref]) > 0 else v
        shape = {n: complex(v[i]) for i, n in enumerate(model.state_names)}
        out.append(Mode(complex(l_k), abs(l_k.imag) / (2 * np.pi), float(zeta), shape,
                        body_of(model, ref) + " " + model.state_names[ref]))
    return out


#: the leading wheelset measures a motion (as in the thesis) unless the mode moves it less than this share of the
#: wheelset that moves most: in the thesis's trucks and vehicles every wheelset moves at least 90 % as much as the
#: largest (tested), so their measures stay the thesis's; vehicle_mixed's rear bogie hunts and its leading wheelset
#: moves 1.3 % as much, and on a coach with stiffer leading axles (tests/contracts/test_anyone.py) the leading wheelset
#: moves
#: 0.3x the rear bogie's trailing one, which reaches its flange first
REFERENCE_SHARE = 0.9


def reference_wheelset(model: Model, mode: np.ndarray):
    """The wheelset (``model.structure.wheelsets`` entry) whose lateral displacement measures a motion of the
    shape ``mode`` (complex, over the states): the leading one, unless another moves more than 1/REFERENCE_SHARE
    as much; then the one that moves most, which reaches its flange first."""
    ws = model.structure.wheelsets
    amps = [abs(mode[w.lateral]) for w in ws]
    if amps[0] >= REFERENCE_SHARE * max(amps):
        return ws[0]
    return ws[int(np.argmax(amps))]


def moves_wheelsets(model: Model, shape) -> bool:
    """Whether a mode of ``shape`` (complex, over the states; a vector or ``Mode.shape``) moves the wheelsets
    laterally, as hunting does: a three-dimensional vehicle's vertical modes do not (the Cooperrider car's bogie
    pitch, undamped in its deck, is the least-damped mode below its critical speed); every mode of a planar
    model does."""
    v = np.array([shape[n] for n in model.state_names]) if isinstance(shape, dict) else np.asarray(shape)
    disp = sorted({k for b in model.structure.bodies for k in b.coordinates.values()})
    lat = [w.lateral for w in model.structure.wheelsets]
    return bool(np.max(np.abs(v[lat])) > LATERAL_SHARE * np.max(np.abs(v[disp])))


#: the share of a mode's largest displacement below which its wheelsets' lateral motion counts as none
#: (``moves_wheelsets``; a vertical mode's is round-off, 1e-16)
LATERAL_SHARE = 1e-6


def hunting_wheelset(model: Model, p: np.ndarray, u: np.ndarray | None = None, x: np.ndarray | None = None):
    """``reference_wheelset`` of the least-damped oscillatory mode that moves the wheelsets laterally
    (``moves_wheelsets``) about the centred equilibrium (or ``x``)."""
    if len(model.structure.wheelsets) == 1:
        return model.structure.wheelsets[0]
    x = equilibrium(model, p, u) if x is None else x
    lam, vec = np.linalg.eig(model.jac_x(x, u, p))
    osc = [k for k in range(len(lam)) if lam[k].imag > 1e-9 and moves_wheelsets(model, vec[:, k])]
    if not osc:
        return model.structure.wheelsets[0]
    k = max(osc, key=lambda k: lam[k].real)
    return reference_wheelset(model, vec[:, k])


def linearise(model: Model, p: np.ndarray, u: np.ndarray | None = None):
    """(x*, J(x*), modes) at the centred equilibrium."""
    x = equilibrium(model, p, u)
    J = model.jac_x(x, u, p)
    return x, J, modes(model, J)
