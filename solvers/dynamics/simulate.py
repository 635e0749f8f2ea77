"""Stiff time integration with exact Jacobians, contact-regime switches, derailment and limits.

Methods:
* ``"cvodes"`` -- SUNDIALS CVODES (BDF, Newton with the exact Jacobian by CasADi AD of the model's
  serialized functions), through ``casadi.integrator``; the output grid is integrated in chunks, and a chunk
  whose Newton iteration fails is retried with a bounded step and then with scipy's Radau.
* ``"radau"`` / ``"bdf"`` -- scipy's implicit methods with the compiled right-hand side and exact Jacobian.

Contact-regime switches (the if_else branches of the model): by default the solver's error test rejects the
steps that straddle a switch (CVODES counts them as error-test failures) so the switch is located to the
tolerance; with ``switch_handling="restart"`` every output interval in which a wheel changes regime is
re-integrated from its start with the step bounded by ``switch_step``.  Sliding along the two-point boundary
(a Filippov motion, MODEL_NOTES.md) is in the models themselves: their regime conditions carry the sliding-mode
rule (``modelgen`` option ``two_point_entry``), so the integrator follows the boundary instead of chattering
across it (the vehicle's 10 s flange-hunting run takes 1.55x fewer steps than with eq 2.44 as printed).  A chunk
whose Newton iteration fails is still retried with the bounded step and then with Radau.  Tests show that the
result converges as the tolerances tighten, including runs in flange contact, with both switch treatments.

Derailment is flange climb beyond the flange region (u > y_FC + y_FCTOL, thesis 2.1.4).  In this model the
massless flanging rail moves with the wheel in two-point contact (eq 2.36), which drives u back to y_FC, so the
flange is climbed only by a state that starts beyond the band; ``SimulationResult.max_yq()`` gives the largest
Y/Q.

Inputs are fixed (vector), a time series ``(t, U)`` held piecewise constant, or a feedback law
``u = control(t, x)`` evaluated at every output instant (zero-order hold over the output interval, s).  The
track (``track=``, ``solvers/track/inputs.py``) is a smooth input along the run: the vehicle reference is at
s = s_start + V t, and the integrator evaluates the track inputs at every step (not held).
"""

from __future__ import annotations

import csv
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np
from scipy.integrate import solve_ivp

from railhunt.solvers.dynamics.stability import start_state
from railhunt.solvers.runtime import batch
from railhunt.solvers.runtime.choices import one_of
from railhunt.solvers.runtime.interrupt import check as check_interrupt
from railhunt.solvers.runtime.interrupt import reraise_interrupt
from railhunt.solvers.runtime.model import Model, shown_unit
from railhunt.solvers.runtime.structure import Structure
from railhunt.solvers.track import ode as track_ode

#: The integrators ``simulate`` offers (module docstring).
METHODS = ("cvodes", "radau", "bdf")
#: how contact-regime switches are crossed (``simulate``)
SWITCH_HANDLING = ("error_control", "restart")


class IntegrationError(RuntimeError):
    """The integration failed or hit a limit; carries the time (s) and the state where it stopped."""

    def __init__(self, message: str, t: float, x: np.ndarray, names: list[str]):
        detail = ", ".join(f"{n}={v:+.4e}" for n, v in zip(names, x, strict=False))
        super().__init__(f"{message} at t = {t:.6f} s; state: {detail}")
        self.t = t
        self.x = x
        self._args = (message, t, x, names)

    def __reduce__(self):  # picklable, so that a study's worker process can report it
        return (type(self), self._args)


@dataclass
class SimulationResult:
    model: str
    t: np.ndarray
    x: np.ndarray                  # (n_t, n_x)
    u: np.ndarray                  # (n_t, n_u), input held over each output interval
    state_names: list[str]
    input_names: list[str]
    output_names: list[str]
    status: str                    # "completed" or "derailed"
    message: str
    method: str
    wall_time_s: float
    parameters: dict
    stats: dict = field(default_factory=dict)
    outputs_fn: Callable | None = field(default=None, repr=False)
    structure: Structure | None = field(default=None, repr=False)
    _y: np.ndarray | None = field(default=None, repr=False)

    @property
    def y(self) -> np.ndarray:
        """(n_t, n_y) model outputs (contact regime, forces, Y/Q), evaluated on first use."""
        if self._y is None:
            self._y = self.outputs_fn(self.x, self.u)
        return self._y

    def max_yq(self) -> float:
        """Largest derailment quotient Y/Q of any wheel over the run (-)."""
        idx = [w.outputs[r] for w in self.structure.wheelsets for r in ("YQ_L", "YQ_R") if r in w.outputs] \
            if self.structure is not None else []
        return float(np.max(self.y[:, idx])) if idx else float("nan")

    def state(self, name: str) -> np.ndarray:
        return self.x[:, self.state_names.index(name)]

    def output(self, name: str) -> np.ndarray:
        return self.y[:, self.output_names.index(name)]

    def to_csv(self, path: str | Path, model: Model | None = None) -> None:
        """Every sample as a CSV row; with the ``model``, each column's unit in its header, ``name (unit)``
        ("-" for a dimensionless one)."""
        if model is not None:
            def named(names, units):
                return [f"{n} ({shown_unit(unit)})" for n, unit in zip(names, units, strict=True)]

            head = (["t (s)"] + named(self.state_names, model.state_units)
                    + named(self.input_names, [q["unit"] for q in model.manifest["inputs"]])
                    + named(self.output_names, [q["unit"] for q in model.manifest["outputs"]]))
        else:
            head = ["t_s"] + self.state_names + self.input_names + self.output_names
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(head)
            for k in range(len(self.t)):
                w.writerow([f"{self.t[k]:.9g}"] + [f"{v:.9g}" for v in self.x[k]] + [f"{v:.9g}" for v in self.u[k]]
                           + [f"{v:.9g}" for v in self.y[k]])

    def to_npz(self, path: str | Path) -> None:
        np.savez(path, t=self.t, x=self.x, u=self.u, y=self.y, state_names=self.state_names,
                 input_names=self.input_names, output_names=self.output_names, status=self.status)


def _input_source(model: Model, inputs, control):
    if control is not None:
        def checked(t, x):
            u = np.asarray(control(t, x), dtype=float).ravel()
            if u.size != model.nu:
                raise ValueError(f"the control law must return {model.nu} inputs of {model.name} "
                                 f"({', '.join(model.input_names)}), got {u.size}")
            return u
        return checked
    if inputs is None:
        u = model.u_default.copy()
        return lambda t, x: u
    if callable(inputs):
        return lambda t, x: np.asarray(inputs(t), dtype=float)
    if isinstance(inputs, tuple) and len(inputs) == 2:
        ts, us = np.asarray(inputs[0], float), np.asarray(inputs[1], float)
        if us.ndim != 2 or us.shape[1] != model.nu or len(ts) != len(us):
            raise ValueError(f"input time series must be (t[n], U[n, {model.nu}]) for inputs "
                             f"{', '.join(model.input_names)}")
        return lambda t, x: us[max(0, np.searchsorted(ts, t, side="right") - 1)]
    u = np.asarray(inputs, dtype=float).ravel()
    if u.size != model.nu:
        raise ValueError(f"inputs of {model.name} must have {model.nu} entries ({', '.join(model.input_names)})")
    return lambda t, x: u


def _on_track(src, track, s0: float, V: float):
    """An input source with the track's inputs at the output instant (for the record and the checks; the
    integrator evaluates the track itself along each chunk), vehicle reference at s0 + V t (m)."""
    return lambda t, x: track.inputs(np.asarray(src(t, x), dtype=float), s0 + V * t)[0]


def _regime_indices(model: Model) -> list[int]:
    """Outputs that give the contact regime of each wheelset (eq 2.44), from the structure block."""
    return [w.regime_output for w in model.structure.wheelsets if w.regime_output is not None]


def _outputs_many(model: Model, Z: np.ndarray, U: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Model outputs at many points in one CasADi call (a Python call costs ~40 us whatever it computes)."""
    return batch.rows(model.functions["outputs"], Z, U, p)


class _Cvodes:
    """CVODES integrators on the model's compiled rhs (differentiable through the generated ``jac_<model>_rhs``;
    on a track, the rhs with the track inputs compiled by ``track_ode``), cached by (number of output intervals,
    step bound)."""

    def __init__(self, model: Model, rtol: float, atol: float, max_steps: int, dt: float, track=None):
        f = model.functions["rhs"] if model.backend == "c" else model._vm_functions()["rhs"]
        nu, npar = model.nu, model.np
        x, up = ca.MX.sym("x", model.nx), ca.MX.sym("up", nu + npar + (1 if track is not None else 0))
        u, p = up[:nu], up[nu: nu + npar]
        if track is None:
            self.dae = {"x": x, "p": up, "ode": f(x, u, p)}
        else:  # the last parameter is the reference position at the chunk's start; s = s_c + V t
            t = ca.MX.sym("t")
            compiled = track_ode.compiled_ode(model, track) if COMPILE_TRACK else None
            ode = compiled(x, t, up) if compiled is not None else track_ode.ode_expression(model, f, track, x, t, up)
            self.dae = {"x": x, "t": t, "p": up, "ode": ode}
        # failures are handled (bounded-step retry, then scipy), so CVODES's own messages are noise
        self.opts = {"abstol": atol, "reltol": rtol, "max_num_steps": max_steps, "disable_internal_warnings": True,
                     "linear_solver": LINEAR_SOLVER}
        self.dt = dt
        self.track = track is not None
        self.cache: dict = {}

    def __call__(self, x0, u, p, n: int, max_step=None, s_chunk: float = 0.0) -> np.ndarray:
        """States at the n output instants after x0 (n x nx); RuntimeError if CVODES fails."""
        key = (n, max_step)
        if key not in self.cache:
            opts = dict(self.opts)
            if max_step is not None:
                opts["max_step_size"] = max_step
            if self.track:  # a failing chunk of a long track run gives up early (see simulate's retry)
                opts["max_num_steps"] = min(opts["max_num_steps"], max(2000, int(TRACK_STEPS_PER_S * n * self.dt)))
            opts["error_on_fail"] = False
            grid = self.dt * np.arange(1, n + 1)
            integ = ca.integrator("sim", "cvodes", self.dae, 0.0, grid, opts)
            # zero-copy buffers: converting a large DM result to numpy costs more than the integration
            buf, trigger = integ.buffer()
            xa, pa = np.zeros(len(x0)), np.zeros(integ.size1_in(integ.index_in("p")))
            out = np.zeros((n, len(x0)))
            buf.set_arg(integ.index_in("x0"), memoryview(xa))
            buf.set_arg(integ.index_in("p"), memoryview(pa))
            buf.set_res(integ.index_out("xf"), memoryview(out))
            self.cache[key] = (integ, buf, trigger, xa, pa, out)
        integ, buf, trigger, xa, pa, out = self.cache[key]
        xa[:] = x0
        pa[: len(u)] = u
        pa[len(u): len(u) + len(p)] = p
        if len(pa) > len(u) + len(p):
            pa[-1] = s_chunk
        trigger()
        check_interrupt()   # an interrupt CVODES met may come back from the buffer only as a return code
        if buf.ret() != 0:
            raise RuntimeError(f"CVODES failed (return code {buf.ret()})")
        return out.copy()


_CVODES: dict = {}
#: CVODES's Newton systems are dense enough (42 states, every wheelset coupled through its frame) that LAPACK's
#: dense LU beats CSparse's sparse one (benchmarks/RESULTS.md: 1.5x on the vehicle's flange run)
LINEAR_SOLVER = "lapacklu"
#: Compile a track run's rhs with the track inputs into one library (``solvers.track_ode``; 1.3x faster on the
#: thesis vehicle, benchmarks/RESULTS.md); False evaluates the same expression in CasADi's VM.
COMPILE_TRACK = True
#: CVODES step budget per simulated second of a track run (ten times what flange hunting takes, 2300 per s)
TRACK_STEPS_PER_S = 20000


class _Shorter(RuntimeError):
    """A chunk of a track run failed: retry it in shorter chunks before the slow fallbacks."""


def _cvodes(model: Model, rtol, atol, max_steps, dt, track=None) -> _Cvodes:
    """Integrators are costly to build (~10 ms each); keep them per model and settings for the process."""
    # the track object itself (hashed by identity) is part of the key: its id alone could be reused by a new
    # track once the old one is freed
    key = (model.name, model.backend, id(model), rtol, atol, max_steps, dt, track)
    if key not in _CVODES:
        if len(_CVODES) > 64:  # each track holds its own integrators: do not keep them for ever
            _CVODES.clear()
        _CVODES[key] = _Cvodes(model, rtol, atol, max_steps, dt, track)
    return _CVODES[key]


#: Largest result a simulation may hold in memory (bytes), about 2 h of the vehicle at 1 ms output.
MAX_RESULT_BYTES = 2 * 2**30


def result_bytes_per_sample(model: Model) -> float:
    """Memory (bytes) one output sample of a simulation of ``model`` takes: states, inputs and outputs, with the
    working copies the integration and the outputs' evaluation hold."""
    return 8.0 * (2 * model.nx + 2 * model.nu + len(model.output_names))


def simulate(model: Model, params: dict | np.ndarray | None = None, x0=None, t_end: float = 10.0,
             inputs=None, control: Callable | None = None, method: str = "cvodes", rtol: float = 1e-6,
             atol: float = 1e-9, dt_out: float = 1e-3, switch_step: float = 2e-5, max_wall_s: float = 300.0,
             max_steps: int = 100000, stop_on_derailment: bool = True, chunk_s: float = 2.0,
             switch_handling: str = "error_control",
             progress: Callable[[float], None] | None = None, track=None,
             s_start: float | None = None) -> SimulationResult:
    """Integrate ``model`` from ``x0`` (default: the thesis initial state) to ``t_end`` (s).

    ``params``: dict of overrides (validated) or a full parameter vector.  ``dt_out`` is the output interval
    (s), ``switch_step`` the step bound (s) used across contact-regime switches, ``chunk_s`` the length (s)
    integrated per solver call with fixed inputs.  ``switch_handling``: "error_control" lets the solver's error
    test reject steps across a contact-regime switch (fast; the default); "restart" additionally restarts the
    integration at every output interval in which a wheel changes regime and crosses it with ``switch_step``.
    ``track`` (``solvers.track_inputs.TrackInputs``) drives the model's track inputs with the vehicle reference
    at s = ``s_start`` (default the track's first position with the whole vehicle on it) + V t (m); the other
    inputs are ``inputs`` (a fixed vector) or the defaults.
    Raises IntegrationError naming the time and state when the solver fails or a wall-clock/step limit is hit.
    """
    if not t_end > 0:
        raise ValueError(f"t_end must be positive (s), got {t_end}")
    if not 0 < dt_out <= t_end:
        raise ValueError(f"dt_out must be in (0, t_end] s, got {dt_out}")
    one_of("switch_handling", switch_handling, SWITCH_HANDLING)
    one_of("method", method, METHODS)
    p = model.parameters(params) if (params is None or isinstance(params, dict)) else np.asarray(params, float)
    x = start_state(model, p) if x0 is None else model.check_state(x0, "initial state").copy()
    src = _input_source(model, inputs, control)
    V = model.speed_of(p)
    s_run0 = 0.0
    if track is not None:
        if callable(inputs) or isinstance(inputs, tuple):
            raise ValueError("a track run takes fixed inputs (a vector) or a control law besides the track, not a "
                             "time series")
        s_run0 = track.s_start if s_start is None else float(s_start)
        if s_run0 + V * t_end > track.s_end + 1e-9:
            over = s_run0 + V * t_end - track.s_end
            raise ValueError(f"the run of {t_end:g} s at {V:g} m/s ends {over:.1f} m beyond the track"
                             f" (its last position with the whole vehicle on it is {track.s_end:g} m)")
        src = _on_track(src, track, s_run0, V)
    n_out = int(round(t_end / dt_out))
    n_bytes = (n_out + 1) * result_bytes_per_sample(model)
    if n_bytes > MAX_RESULT_BYTES:
        raise ValueError(f"t_end / dt_out = {t_end:g} s / {dt_out:g} s gives {n_out + 1:.3g} output samples "
                         f"({n_bytes / 2**30:.1f} GiB); at most {MAX_RESULT_BYTES / 2**30:g} GiB: shorten t_end or "
                         f"lengthen dt_out")
    ts = np.linspace(0.0, n_out * dt_out, n_out + 1)
    X = np.empty((n_out + 1, model.nx))
    U = np.empty((n_out + 1, model.nu))
    X[0] = x
    reg_idx = _regime_indices(model)
    # each wheel against its own wheelset's limit (rail_excursions' columns: u_L, u_R of each wheelset in turn)
    derail = np.repeat(model.derailment_excursions(p), 2)
    runner = _Runner(model, p, method, rtol, atol, max_steps, dt_out, switch_step, track, s_run0, V)
    t_wall = time.perf_counter()
    status, message = "completed", "reached t_end"
    held = control is None and (inputs is None or not (callable(inputs) or isinstance(inputs, tuple)))
    chunk_n = max(1, int(round(chunk_s / dt_out))) if held else 1
    last = n_out
    k = 0
    if stop_on_derailment and reg_idx and np.any(model.rail_excursions(X[:1], src(0.0, X[0])[None]) > derail):
        n_out = 0
        last = 0
        status = "derailed"
        message = "the initial state is beyond the flange region (derailed at t = 0 s)"
    n_cur = chunk_n  # shortened after a switch, so that sliding along a boundary does not waste long chunks
    while k < n_out:
        u = src(ts[k], X[k])
        n = min(n_cur, n_out - k)
        try:
            Z = runner.run(X[k], u, ts[k], n)
        except _Shorter:
            n_cur = max(1, n // 8)
            continue
        except IntegrationError as e:
            # a wheel that climbs its flange leaves the model (and the integrator fails soon after): keep what
            # was integrated, approach the failure in shorter chunks and call it a derailment
            u_e = src(e.t, e.x)
            beyond = stop_on_derailment and reg_idx and np.any(model.rail_excursions(e.x[None], u_e[None]) > derail)
            if not beyond:
                raise
            if n > 1:
                n_cur = max(1, n // 16)
                runner.stats["fallbacks"] += 1
                continue
            status = "derailed"
            message = (f"flange climbed beyond the flange region (u > {1e3 * derail.min():.2f} mm) at t = {e.t:.4f} s, "
                       f"where the integrator stopped")
            last = k
            break
        runner.stats["chunks"] += 1
        if not np.all(np.isfinite(Z)):
            bad = int(np.argmax(~np.all(np.isfinite(Z), axis=1)))
            raise IntegrationError("integration produced non-finite values", ts[k + bad + 1], Z[bad],
                                   model.state_names)
        if reg_idx and switch_handling == "restart":
            Z, n_cur = runner.restart_at_switch(X[k], Z, u, ts, k, n, n_cur, chunk_n)
        elif switch_handling != "restart":
            n_cur = min(chunk_n, 2 * n_cur)
        m_ok = len(Z)
        X[k + 1: k + 1 + m_ok] = Z
        UZ = runner.u_rows(ts[k], m_ok, u)
        if UZ is None:
            U[k: k + m_ok] = u
        else:
            U[k] = u
            U[k + 1: k + m_ok] = UZ[:-1]
        if stop_on_derailment and reg_idx:
            hit = _derailed(model, model.rail_excursions(Z, UZ), derail, ts, k)
            if hit is not None:
                last, message = hit
                status = "derailed"
                break
        k += m_ok
        if time.perf_counter() - t_wall > max_wall_s:
            raise IntegrationError(f"wall-clock limit of {max_wall_s:g} s reached", ts[k], X[k], model.state_names)
        if progress is not None:
            progress(ts[k] / ts[-1])
    U[last] = src(ts[last], X[last])
    ts, X, U = ts[: last + 1], X[: last + 1], U[: last + 1]
    return SimulationResult(model.name, ts, X, U, model.state_names, model.input_names, model.output_names,
                            status, message, method, time.perf_counter() - t_wall, model.parameter_dict(p),
                            runner.stats, outputs_fn=lambda X, U: _outputs_many(model, X, U, p),
                            structure=model.structure)


def _derailed(model: Model, exc: np.ndarray, derail: np.ndarray, ts: np.ndarray, k: int
              ) -> tuple[int, str] | None:
    """(output index, message) of the first output after ``k`` at which a wheel's excursion ``exc`` (m, rows of
    u_L, u_R per wheelset) passes its wheelset's derailment excursion ``derail``; None if none does."""
    hit = np.flatnonzero(np.any(exc > derail, axis=1))
    if not hit.size:
        return None
    kk = k + 1 + int(hit[0])
    j = int(np.argmax(exc[hit[0]] - derail))
    who = model.structure.wheelsets[j // 2].label + (" left" if j % 2 == 0 else " right")
    return kk, (f"flange climbed beyond the flange region ({who} wheel: u = {1e3 * exc[hit[0], j]:.2f} mm > "
                f"{1e3 * derail[j]:.2f} mm) at t = {ts[kk]:.4f} s")


class _Runner:
    """One chunk of integration with fixed inputs: CVODES on the compiled model (with the track's inputs along
    the chunk on a track run), falling back to a bounded step and then to scipy where it fails, or scipy's
    Radau/BDF; with its statistics (chunks, fallbacks, switch restarts)."""

    def __init__(self, model: Model, p: np.ndarray, method: str, rtol: float, atol: float, max_steps: int,
                 dt_out: float, switch_step: float, track, s_run0: float, V: float):
        self.model, self.p, self.method, self.rtol, self.atol = model, p, method, rtol, atol
        self.dt_out, self.switch_step, self.track, self.s_run0, self.V = dt_out, switch_step, track, s_run0, V
        self.cv = _cvodes(model, rtol, atol, max_steps, dt_out, track) if method == "cvodes" else None
        self.fns = model.functions
        self.yfc, self.band = model.flange_clearance(p), model.two_point_band(p)
        self.stats = {"switch_restarts": 0, "fallbacks": 0, "chunks": 0}

    def u_rows(self, t0: float, n: int, u: np.ndarray) -> np.ndarray | None:
        """Inputs at the n output instants after t0: ``u`` with the track's (None without a track)."""
        if self.track is None:
            return None
        return self.track.inputs(u, self.s_run0 + self.V * (t0 + self.dt_out * np.arange(1, n + 1)))

    def scipy_run(self, x0, u, t0, n, max_step=np.inf):
        track, p, fns, dt_out = self.track, self.p, self.fns, self.dt_out

        def u_at(t):
            return u if track is None else track.inputs(u, self.s_run0 + self.V * t)[0]

        name = "BDF" if self.method == "bdf" else "Radau"
        sol = solve_ivp(lambda t, z: np.array(fns["rhs"](z, u_at(t), p)).ravel(), (t0, t0 + n * dt_out), x0,
                        method=name, t_eval=t0 + dt_out * np.arange(1, n + 1),
                        jac=lambda t, z: np.array(fns["jac_x"](z, u_at(t), p)), rtol=self.rtol, atol=self.atol,
                        max_step=max_step)
        if not sol.success:
            # with t_eval and a failure before its first point, solve_ivp returns plain empty lists
            tt, ys = np.asarray(sol.t), np.asarray(sol.y)
            raise IntegrationError(f"scipy {name} failed: {sol.message}", tt[-1] if tt.size else t0,
                                   ys[:, -1] if ys.size else x0, self.model.state_names)
        return sol.y.T

    def run(self, x0, u, t0, n, max_step=None):
        if self.cv is None:
            return self.scipy_run(x0, u, t0, n, np.inf if max_step is None else max_step)
        s_c = 0.0
        if self.track is not None:  # the integrator adds the track's inputs along the chunk itself
            s_c = self.s_run0 + self.V * t0
            u = np.array(u, dtype=float)
            u[self.track.indices] = 0.0
        try:
            return self.cv(x0, u, self.p, n, max_step, s_c)
        except RuntimeError as e:
            reraise_interrupt(e)
            self.stats["fallbacks"] += 1
            if self.track is not None and n > 8:
                raise _Shorter() from None
            try:  # CVODES can fail to converge in flange contact at tight tolerances: bound the step
                return self.cv(x0, u, self.p, n, self.switch_step, s_c)
            except RuntimeError as e2:
                reraise_interrupt(e2)
                return self.scipy_run(x0, u, t0, n, self.switch_step)

    def regimes(self, Z, UZ=None) -> np.ndarray:
        """Contact regime of every wheel (0 tread, 1 two-point, 2 flange) from its excursion (eq 2.44)."""
        e = self.model.rail_excursions(Z, UZ)
        return (e > self.yfc).astype(int) + (e > self.yfc + self.band).astype(int)

    def restart_at_switch(self, x_k, Z, u, ts, k, n, n_cur, chunk_n):
        """``switch_handling`` "restart": keep the chunk ``Z`` up to the interval where a wheel's regime changed
        and re-integrate that interval with a bounded step so the switch is resolved, not stepped over; the
        (kept rows, next chunk length)."""
        UZ = self.u_rows(ts[k] - self.dt_out, n + 1, u)
        R = self.regimes(np.vstack([x_k[None], Z]), UZ)
        changed = np.flatnonzero(np.any(R[1:] != R[:-1], axis=1))
        if not changed.size:
            return Z, min(chunk_n, 2 * n_cur)
        j = int(changed[0])
        Z = Z[:j]
        zj = self.run(x_k if j == 0 else Z[j - 1], u, ts[k + j], 1, self.switch_step)
        self.stats["switch_restarts"] += 1
        return (np.vstack([Z, zj]) if j else zj), max(1, n_cur // 8)
