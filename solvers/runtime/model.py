"""Loading generated models: manifest, compiled C in a per-user cache, parameter handling and validation.

Everything known about a model comes from ``<models folder>/<model>/manifest.json`` (``paths.py`` says which
folders); nothing here imports sympy or ``modelgen``.  Every generated file is checked against the sha256 its
manifest records before it is read.  The generated C is compiled once into the user's cache folder, in a folder
keyed by the C source's sha256, with the library's own sha256 beside it: a damaged or truncated library (which
would crash the process if loaded) is detected before loading and rebuilt.  It is loaded only if it reports the
manifest's source hash.  Without a C compiler the serialized CasADi functions are used instead, with one warning.
"""

from __future__ import annotations

import ctypes
import difflib
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from railhunt.solvers.runtime.paths import available_models, cache_root, find_model_folder, model_folders
from railhunt.solvers.runtime.structure import Structure

FUNCTIONS = ("rhs", "jac_x", "jac_u", "jac_p", "outputs")
#: Optimisation level for the generated C; see benchmarks/RESULTS.md for the measured trade-off.
CFLAGS = ("-O1", "-fPIC", "-shared")


def shown_unit(unit: str) -> str:
    """A unit as tables and CSV headers show it: "-" for a dimensionless quantity (manifests before the
    generator wrote "-" said "1" or nothing)."""
    return unit if unit not in ("", "1") else "-"


def _broadcasts_first(settings: dict, is_broadcast) -> list[tuple[str, float]]:
    """The settings with every model-wide name before every per-body one (stable otherwise), so that applying
    them in turn lets a per-body value win over a broadcast one whichever was given first."""
    return sorted(settings.items(), key=lambda kv: 0 if is_broadcast(kv[0]) else 1)


class ModelError(RuntimeError):
    """A generated model cannot be used (missing, stale, corrupted or hash-mismatched)."""


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@dataclass(frozen=True)
class ParamInfo:
    index: int
    name: str
    meaning: str
    unit: str
    default: float
    lower: float
    upper: float
    lower_open: bool

    def check(self, value) -> float:
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"parameter {self.name} ({self.meaning}) must be a number in {self.unit}, "
                             f"got {value!r}") from None
        lo = "(" if self.lower_open else "["
        allowed = f"{lo}{self.lower:g}, {self.upper:g}] {self.unit}"
        if math.isnan(v) or math.isinf(v):
            raise ValueError(f"parameter {self.name} ({self.meaning}) is {v}; allowed {allowed}")
        if (v <= self.lower if self.lower_open else v < self.lower) or v > self.upper:
            raise ValueError(f"parameter {self.name} ({self.meaning}) = {v:g} {self.unit} is out of range; "
                             f"allowed {allowed}")
        return v


def _compiler() -> str | None:
    for cc in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if cc and shutil.which(cc):
            return cc
    return None


def cached_library_ok(lib: Path) -> bool:
    """True if ``lib`` exists and equals the sha256 recorded when it was built; a damaged one is removed."""
    sums = lib.with_name(lib.name + ".sha256")
    if not lib.exists():
        return False
    try:
        ok = sums.read_text().strip() == _sha256(lib)
    except OSError:
        ok = False
    if not ok:
        warnings.warn(f"cached library {lib} is damaged or has no checksum; rebuilding it", stacklevel=4)
        for f in (lib, sums):
            try:
                f.unlink()
            except OSError:
                pass
    return ok


def library_path(c_sha: str, model: str) -> Path:
    """Where the compile cache keeps the library of ``model`` built from the C source of sha256 ``c_sha``."""
    return cache_root() / f"{model}-{c_sha[:20]}" / f"lib{model}.so"


def compile_library(c_file: Path, c_sha: str, model: str, link: tuple[str, ...] = ()) -> Path | None:
    """Compile ``c_file`` into the cache (atomic renames, checksum beside it); None without a compiler.
    ``link``: further libraries (paths) the code calls into."""
    lib = library_path(c_sha, model)
    target_dir = lib.parent
    if cached_library_ok(lib):
        return lib
    cc = _compiler()
    if cc is None:
        return None
    target_dir.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".so", dir=target_dir)
    os.close(fd)
    # 10-25 s of silence on a model's first use looked like a hang: say what happens (on a terminal only, so that
    # piped output and the one-line errors stay as they are)
    tell = sys.stderr.isatty()
    if tell:
        print(f"compiling {model} ({c_file.stat().st_size // 1024} KiB of C, once; cached in {target_dir}) ...",
              end="", file=sys.stderr, flush=True)
    t0 = time.perf_counter()
    try:
        subprocess.run([cc, *CFLAGS, str(c_file), *link, "-o", tmp, "-lm"], check=True, capture_output=True,
                       text=True)
        if tell:
            print(f" {time.perf_counter() - t0:.1f} s", file=sys.stderr)
        # the checksum goes first: a library without a valid one is never trusted
        sums_tmp = Path(tmp + ".sha256")
        sums_tmp.write_text(_sha256(Path(tmp)) + "\n")
        os.replace(sums_tmp, lib.with_name(lib.name + ".sha256"))
        os.replace(tmp, lib)
    except subprocess.CalledProcessError as e:
        os.unlink(tmp)
        warnings.warn(f"compiling {c_file.name} failed ({e.stderr.strip()[:300]}); using the CasADi VM",
                      stacklevel=3)
        return None
    return lib


def library_hash(lib: Path, model: str) -> str:
    try:
        handle = ctypes.CDLL(str(lib))
        fn = getattr(handle, f"railhunt_{model}_source_hash")
    except (OSError, AttributeError) as e:
        raise ModelError(f"library {lib} is corrupted or not a railhunt {model} library ({e}); delete it "
                         f"(it is rebuilt on the next load)") from None
    fn.restype = ctypes.c_char_p
    return fn().decode()


class Model:
    """A generated model: named states, inputs, parameters and outputs; numpy evaluation of rhs, Jacobians
    and outputs.  ``backend`` is "c" (compiled) or "vm" (serialized CasADi functions)."""

    def __init__(self, name: str, backend: str = "auto", library: Path | None = None):
        folder = find_model_folder(name)
        if folder is None:

            known = available_models()
            close = difflib.get_close_matches(name, known, n=3)
            hint = f"did you mean {', '.join(close)}? " if close else ""
            raise ModelError(f"unknown model {name!r}: {hint}available: {', '.join(known) or 'none'} "
                             f"(searched {', '.join(str(f) for f in model_folders())})")
        mpath = folder / "manifest.json"
        try:
            self.manifest = json.loads(mpath.read_text())
        except (OSError, ValueError) as e:
            raise ModelError(f"manifest {mpath} cannot be read ({e}); run `railhunt regenerate-model {name}`") \
                from None
        self.name = name
        self.folder = folder
        self.state_names = [s["name"] for s in self.manifest["states"]]
        self.state_units = [s["unit"] for s in self.manifest["states"]]
        self.input_names = [s["name"] for s in self.manifest["inputs"]]
        self.output_names = [s["name"] for s in self.manifest["outputs"]]
        self.params = {q["name"]: ParamInfo(q["index"], q["name"], q["meaning"], q["unit"], q["default"],
                                            q["lower"], q["upper"], q["lower_open"])
                       for q in self.manifest["parameters"]}
        self.param_names = list(self.params)
        self.nx, self.nu, self.np = len(self.state_names), len(self.input_names), len(self.param_names)
        self.u_default = np.array([s["default"] for s in self.manifest["inputs"]], dtype=float)
        self.p_default = np.array([self.params[n].default for n in self.param_names], dtype=float)
        self.source_hash = self.manifest["source_sha256"]
        self.functions, self.backend = self._load(backend, library)

    # -- loading ---------------------------------------------------------------------------------------
    def verify_file(self, filename: str) -> Path:
        """The path of generated file ``filename`` after checking it against the manifest's sha256."""
        path = self.folder / filename
        want = self.manifest.get("files", {}).get(filename)
        if filename == f"{self.name}.c":
            want = self.manifest["c_sha256"]
        if want is None:
            raise ModelError(f"manifest of {self.name} records no checksum for {filename}; run "
                             f"`railhunt regenerate-model {self.name}`")
        try:
            got = _sha256(path)
        except OSError as e:
            raise ModelError(f"{path} cannot be read ({e}); run `railhunt regenerate-model {self.name}`") from None
        if got != want:
            raise ModelError(f"{path} is damaged: sha256 {got[:12]} != {want[:12]} recorded in its manifest; run "
                             f"`railhunt regenerate-model {self.name}`")
        return path

    def _load_serialized(self) -> dict[str, ca.Function]:
        funcs = {}
        for f in FUNCTIONS:
            path = self.verify_file(f"{f}.casadi")
            try:
                funcs[f] = ca.Function.load(str(path))
            except RuntimeError as e:
                raise ModelError(f"serialized function {f} of {self.name} cannot be read: {e}") from None
        return funcs

    def _load(self, backend: str, library: Path | None):
        #: the compiled library the functions come from (None on the VM): code compiled against the model
        #: (``track_ode``) links to it
        self.library: Path | None = None
        c_file = self.folder / f"{self.name}.c"
        if backend in ("auto", "c"):
            if library is None:
                self.verify_file(c_file.name)
                library = compile_library(c_file, self.manifest["c_sha256"], self.name)
            if library is not None:
                got = library_hash(Path(library), self.name)
                if got != self.source_hash:
                    raise ModelError(f"library {library} was built from model source {got[:12]}, the manifest "
                                     f"says {self.source_hash[:12]}: refusing to load it; delete it or rebuild")
                self.library = Path(library)
                return {f: ca.external(f"{self.name}_{f}", str(library)) for f in FUNCTIONS}, "c"
            if backend == "c":
                raise ModelError("backend 'c' requested but no C compiler is available")
            warnings.warn(f"no C compiler found: model {self.name} runs on the CasADi virtual machine "
                          f"(slower); install gcc or clang for compiled evaluation", stacklevel=3)
        return self._load_serialized(), "vm"

    @property
    def structure(self) -> Structure:
        """Bodies, wheelsets and the role of each state, input and output (from the manifest)."""
        if not hasattr(self, "_structure"):
            try:
                self._structure = Structure.from_manifest(self.manifest)
            except (KeyError, TypeError, ValueError) as e:
                raise ModelError(f"model {self.name}: its manifest's structure block is missing or damaged ({e}); "
                                 f"run `railhunt regenerate-model {self.name}`") from None
        return self._structure

    def _flange_value(self, v, p: np.ndarray, missing: float) -> float:
        """A structure entry: metres (a tabulated profile), a parameter's name (a closed form), or None."""
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            return float(v)
        return float(p[self.params[v].index]) if v else missing

    def _flange_wheelsets(self, p: np.ndarray | None):
        """(clearance, band, wheelset) of every wheelset, nearest flange first (m; inf without a flange)."""
        p = self.p_default if p is None else p
        rows = [(self._flange_value(w.flange_clearance, p, float("inf")), self._flange_value(w.two_point_band, p, 0.0),
                 w) for w in self.structure.wheelsets]
        return sorted(rows, key=lambda r: r[0])

    def flange_clearances(self, p: np.ndarray | None = None) -> np.ndarray:
        """Flange clearance (m) of every wheelset, in axle order; inf for flangeless profiles."""
        p = self.p_default if p is None else p
        return np.array([self._flange_value(w.flange_clearance, p, float("inf")) for w in self.structure.wheelsets])

    def flange_clearance(self, p: np.ndarray | None = None) -> float:
        """Flange clearance (m): the smallest of the wheelsets' (they differ only when a spec gives wheelsets
        their own profiles); inf for flangeless profiles."""
        return self._flange_wheelsets(p)[0][0]

    def two_point_band(self, p: np.ndarray | None = None) -> float:
        """Width (m) of the two-point band beyond the flange clearance, of the wheelset with the smallest
        clearance; 0 without one."""
        return self._flange_wheelsets(p)[0][1]

    @property
    def speed_index(self) -> int:
        """Index of the forward speed V (m/s) in the parameter vector."""
        return self.params["V"].index

    def speed_of(self, p: np.ndarray) -> float:
        """The forward speed V (m/s) of the parameter vector ``p``."""
        return float(p[self.speed_index])

    def with_speed(self, p: np.ndarray, V: float) -> np.ndarray:
        """A copy of the parameter vector ``p`` at forward speed ``V`` (m/s)."""
        q = np.array(p, dtype=float)
        q[self.speed_index] = V
        return q

    def rail_excursions(self, x: np.ndarray, u: np.ndarray | None = None) -> np.ndarray:
        """u_L, u_R of every wheelset (m), in axle order along the last axis: each wheel's excursion towards its
        flange, from its rail's position (the rail state; rigid rails at their rest positions, the track inputs
        ``u``, default the design track).  ``x`` (and ``u``) may be one state or rows of states."""
        out = []
        st = self.structure
        for w in st.wheelsets:
            y = x[..., w.lateral]
            rails = []
            for side, state in (("rail_left", w.rail_left), ("rail_right", w.rail_right)):
                i = st.track_input(w.body, side)
                if state is not None:
                    r = x[..., state]
                else:
                    r = u[..., i] if u is not None and i is not None else 0.0
                rails.append(r)
            out.append(y - rails[0])
            out.append(rails[1] - y)
        return np.stack(out, axis=-1)

    def derailment_excursions(self, p: np.ndarray | None = None) -> np.ndarray:
        """``derailment_excursion`` of every wheelset, in axle order (m; inf where the flange is a spring or
        absent): each wheel is judged against its own profile's."""
        p = self.p_default if p is None else p
        out = []
        for w in self.structure.wheelsets:
            fc = self._flange_value(w.flange_clearance, p, float("inf"))
            band = self._flange_value(w.two_point_band, p, 0.0)
            out.append(float(w.derailment_excursion) if w.derailment_excursion is not None
                       else fc + band if band > 0 else float("inf"))
        return np.array(out)

    def derailment_excursion(self, p: np.ndarray | None = None) -> float:
        """Wheel excursion (m) beyond which the model no longer describes the wheel on its rail: the end of the
        new wheel's flange region (y_FC + y_FCTOL, eq 2.44), a tabulated profile's flange-climbing excursion (its
        steepest flange contact); inf for profiles whose flange is a spring or absent.  The smallest of the
        wheelsets'."""
        return float(self.derailment_excursions(p).min())

    def smooth_rhs(self) -> ca.Function:
        """The serialized right-hand side with the friction kinks regularised (manifest ``smooth_rhs``: which
        elements and how), xdot = f(x, u, p) like ``rhs``; for optimisers needing second derivatives, whose
        answers are then verified on the exact model."""
        if not hasattr(self, "_smooth"):
            entry = self.manifest.get("smooth_rhs")
            if not entry:
                raise ModelError(f"model {self.name} has no smooth right-hand side; run "
                                 f"`railhunt regenerate-model {self.name}`")
            path = self.verify_file(entry["file"])
            try:
                self._smooth = ca.Function.load(str(path))
            except RuntimeError as e:
                raise ModelError(f"serialized function rhs_smooth of {self.name} cannot be read: {e}") from None
        return self._smooth

    def _vm_functions(self) -> dict[str, ca.Function]:
        """The serialized (differentiable) CasADi functions, for analyses that need derivatives of Jacobians."""
        if self.backend == "vm":
            return self.functions
        if not hasattr(self, "_vm"):
            self._vm = self._load_serialized()
        return self._vm

    # -- parameters and validation --------------------------------------------------------------------
    def parameters(self, overrides: dict | None = None, **kw) -> np.ndarray:
        """Parameter vector with named overrides (SI units); unknown names and bad values raise ValueError.

        A model-wide name (``m_f``) also sets every per-body value of it (``m_f@f1``, ``m_f@f2``); a per-body
        name sets that body's only, and wins over the model-wide one whatever their order."""
        p = self.p_default.copy()
        for name, value in _broadcasts_first({**(overrides or {}), **kw}, lambda n: "@" not in n):
            if name in self.input_names or self.input_targets(name):
                raise ValueError(f"{name} is an input of {self.name} (time-varying), not a parameter; pass it "
                                 f"as an input")
            scoped = [n for n in self.param_names if "@" not in name and n.partition("@")[0] == name and n != name]
            for n in scoped:
                p[self.params[n].index] = self.params[n].check(value)
            if scoped and name not in self.params:
                continue
            if name not in self.params:

                close = difflib.get_close_matches(name, self.param_names + self.input_names, n=3)
                hint = f"; did you mean {', '.join(close)}?" if close else ""
                raise ValueError(f"unknown parameter {name!r} for model {self.name}{hint} "
                                 f"(known: {', '.join(self.param_names)})")
            p[self.params[name].index] = self.params[name].check(value)
        return p

    def unit_of(self, name: str) -> str | None:
        """The SI unit (``shown_unit``) of a settings name (a parameter, per-body or not, or an input or input
        role as in ``input_targets``); None for a name that is neither (a law, a spectrum)."""
        if name in self.params:
            return shown_unit(self.params[name].unit)
        try:
            targets = self.input_targets(name)
        except ValueError:
            targets = None
        return shown_unit(self.manifest["inputs"][targets[0]]["unit"]) if targets else None

    def input_targets(self, name: str) -> list[int] | None:
        """Input indices a settings name addresses, None if it names no input.

        ``k_px`` (a wheelset role) addresses that input on every wheelset that has it, ``k_px@w2`` the one of
        wheelset 2 (the label of the body in the structure block, ``w1``, ``w2``, ...), and an input's own name
        (``k_px2``) just that input."""
        if name in self.input_names:
            return [self.input_names.index(name)]
        role, _, body = name.partition("@")
        wheelsets = self.structure.wheelsets
        if role not in {r for w in wheelsets for r in w.inputs}:
            return None
        if body:
            hit = [w.inputs[role] for w in wheelsets if w.body == body and role in w.inputs]
            if not hit:
                known = ", ".join(w.body for w in wheelsets)
                raise ValueError(f"{name!r}: no input {role!r} on body {body!r} of {self.name} (wheelsets: {known})")
            return hit
        hit = self.structure.inputs_of(role)
        return hit or None

    def split_settings(self, settings: dict) -> tuple[np.ndarray, np.ndarray]:
        """(u, p) from one dict that may name parameters and inputs (e.g. from ``--set``), SI units; see
        ``input_targets`` for the input names (a role such as ``k_px`` sets every wheelset's; a wheelset's own,
        ``k_px@w1`` or ``k_px1``, wins over it whatever their order)."""
        u = self.u_default.copy()
        rest = {}
        for k, v in _broadcasts_first(settings, lambda n: "@" not in n and n not in self.input_names):
            targets = self.input_targets(k)
            if targets is None:
                rest[k] = v
                continue
            for i in targets:
                spec = self.manifest["inputs"][i]
                lo, hi = self.structure.input_range(i)
                info = ParamInfo(0, k, spec["description"], spec["unit"], 0.0, lo, hi, False)
                u[i] = info.check(v)
        return u, self.parameters(rest)

    def parameter_dict(self, p: np.ndarray) -> dict:
        return {n: float(p[i]) for i, n in enumerate(self.param_names)}

    def input_indices(self, role: str) -> list[int]:
        """Input index of ``role`` ("k_px", "k_py") on every wheelset that has it, in axle order (from the
        manifest's structure block)."""
        return self.structure.inputs_of(role)

    def check_state(self, x, what: str = "state") -> np.ndarray:
        x = np.asarray(x, dtype=float).ravel()
        if x.size != self.nx:
            raise ValueError(f"{what} of model {self.name} must have {self.nx} entries "
                             f"({', '.join(self.state_names)}), got {x.size}")
        if not np.all(np.isfinite(x)):
            bad = [self.state_names[i] for i in np.flatnonzero(~np.isfinite(x))]
            raise ValueError(f"{what} has non-finite entries: {', '.join(bad)}")
        return x

    def _args(self, x, u, p):
        x = self.check_state(x)
        u = self.u_default if u is None else np.asarray(u, dtype=float).ravel()
        p = self.p_default if p is None else np.asarray(p, dtype=float).ravel()
        if u.size != self.nu:
            raise ValueError(f"input of model {self.name} must have {self.nu} entries ({', '.join(self.input_names)})")
        if p.size != self.np:
            raise ValueError(f"parameter vector of model {self.name} must have {self.np} entries")
        return x, u, p

    # -- evaluation -----------------------------------------------------------------------------------
    def rhs(self, x, u=None, p=None) -> np.ndarray:
        return np.array(self.functions["rhs"](*self._args(x, u, p))).ravel()

    def jac_x(self, x, u=None, p=None) -> np.ndarray:
        return np.array(self.functions["jac_x"](*self._args(x, u, p)))

    def jac_u(self, x, u=None, p=None) -> np.ndarray:
        return np.array(self.functions["jac_u"](*self._args(x, u, p)))

    def jac_p(self, x, u=None, p=None) -> np.ndarray:
        return np.array(self.functions["jac_p"](*self._args(x, u, p)))

    def outputs(self, x, u=None, p=None) -> dict[str, float]:
        y = np.array(self.functions["outputs"](*self._args(x, u, p))).ravel()
        return dict(zip(self.output_names, y.tolist(), strict=True))

    def initial_state(self, name: str = "thesis") -> np.ndarray:
        """The manifest's initial state ``name`` (a three-dimensional model's with its vertical coordinates at
        zero: ``stability.start_state`` puts its wheels on the rails)."""
        try:
            return np.array(self.manifest["initial_states"][name], dtype=float)
        except KeyError:
            raise ValueError(f"model {self.name} has no initial state {name!r} "
                             f"(has {sorted(self.manifest['initial_states'])})") from None

    @property
    def spatial(self) -> bool:
        """Whether the model is three-dimensional: some body has vertical freedoms (``vertical_states``)."""
        return any("z" in b.coordinates for b in self.structure.bodies)

    def vertical_states(self) -> tuple[list[int], list[int]]:
        """(coordinates, their balances' rows) of the vertical freedoms of a three-dimensional model: bounce, roll
        and pitch of every body that has bounce, and the wheelsets' spin perturbations; empty for a planar one."""
        bodies = [b for b in self.structure.bodies if "z" in b.coordinates]
        coords = [b.coordinates[c] for b in bodies for c in ("z", "phi", "chi") if c in b.coordinates]
        rows = [b.rates[c] for b in bodies for c in ("z", "phi", "chi") if c in b.coordinates]
        spins = [b.rates["beta"] for b in bodies if "beta" in b.rates]
        return (coords + spins, rows + spins) if bodies else ([], [])

    def mirror(self, x) -> np.ndarray:
        """S x: lateral motion and yaw negated, rails exchanged (MODEL_NOTES.md)."""
        m = self.manifest["mirror"]
        x = np.asarray(x, dtype=float)
        return np.array(m["sign"]) * x[np.array(m["perm"])]

    def timing(self, fn: str = "rhs+jac_x", repeat: int = 2000, x: np.ndarray | None = None) -> float:
        """Mean wall time (s) of one evaluation from Python, using the buffered call path, at state ``x`` (default
        the thesis disturbance where the model has one, else zero)."""
        if x is None:
            x = self.initial_state() if "thesis" in self.manifest["initial_states"] else np.zeros(self.nx)
        names = ["rhs", "jac_x"] if fn == "rhs+jac_x" else [fn]
        calls = []
        for n in names:
            f = self.functions[n]
            buf, trigger = f.buffer()
            for i, a in enumerate((x, self.u_default, self.p_default)):
                arr = np.ascontiguousarray(a, dtype=float)
                calls.append(arr)
                buf.set_arg(i, memoryview(arr))
            out = np.zeros(f.size_out(0))
            calls.append(out)
            buf.set_res(0, memoryview(out))
            calls.append((buf, trigger))
        triggers = [c[1] for c in calls if isinstance(c, tuple)]
        for t in triggers:
            t()
        t0 = time.perf_counter()
        for _ in range(repeat):
            for t in triggers:
                t()
        return (time.perf_counter() - t0) / repeat


_CACHE: dict[tuple, Model] = {}


def load_model(name: str, backend: str = "auto") -> Model:
    """Load (once per process) the generated model ``name`` ("wheelset", "wheelset_conical", ...)."""
    key = (name, backend, str(find_model_folder(name)))
    if key not in _CACHE:
        _CACHE[key] = Model(name, backend)
    return _CACHE[key]
