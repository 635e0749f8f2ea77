"""Loading generated models: manifest, compiled C in a per-user cache, parameter handling and validation.

Everything known about a model comes from ``generated/<model>/manifest.json``; nothing here imports sympy or
``modelgen``.  The generated C is compiled once into ``$RAILHUNT_CACHE`` (default ``~/.cache/railhunt``) in a
folder keyed by the C source's sha256, and loaded only if the library reports the manifest's source hash.
Without a C compiler the serialized CasADi functions are used instead, with one warning.
"""

from __future__ import annotations

import ctypes
import hashlib
import json
import math
import os
import shutil
import subprocess
import tempfile
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
FUNCTIONS = ("rhs", "jac_x", "jac_u", "jac_p", "outputs")
#: Optimisation level for the generated C; see benchmarks/RESULTS.md for the measured trade-off.
CFLAGS = ("-O1", "-fPIC", "-shared")


class ModelError(RuntimeError):
    """A generated model cannot be used (missing, stale, corrupted or hash-mismatched)."""


def generated_root() -> Path:
    return Path(os.environ.get("RAILHUNT_GENERATED", ROOT / "generated"))


def cache_root() -> Path:
    return Path(os.environ.get("RAILHUNT_CACHE", Path.home() / ".cache" / "railhunt"))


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


def compile_library(c_file: Path, c_sha: str, model: str) -> Path | None:
    """Compile ``c_file`` into the cache (atomic rename); None when no compiler is available."""
    target_dir = cache_root() / f"{model}-{c_sha[:20]}"
    lib = target_dir / f"lib{model}.so"
    if lib.exists():
        return lib
    cc = _compiler()
    if cc is None:
        return None
    target_dir.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".so", dir=target_dir)
    os.close(fd)
    try:
        subprocess.run([cc, *CFLAGS, str(c_file), "-o", tmp, "-lm"], check=True, capture_output=True, text=True)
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
        folder = generated_root() / name
        mpath = folder / "manifest.json"
        if not mpath.exists():
            known = sorted(p.name for p in generated_root().iterdir() if (p / "manifest.json").exists()) \
                if generated_root().exists() else []
            raise ModelError(f"no generated model {name!r} in {generated_root()} (available: {known}); run "
                             f"`railhunt regenerate-model {name}`")
        self.manifest = json.loads(mpath.read_text())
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
    def _load(self, backend: str, library: Path | None):
        c_file = self.folder / f"{self.name}.c"
        if backend in ("auto", "c"):
            if library is None:
                data = c_file.read_bytes()
                sha = hashlib.sha256(data).hexdigest()
                if sha != self.manifest["c_sha256"]:
                    raise ModelError(f"{c_file} does not match its manifest (sha256 {sha[:12]} != "
                                     f"{self.manifest['c_sha256'][:12]}); run `railhunt regenerate-model {self.name}`")
                library = compile_library(c_file, sha, self.name)
            if library is not None:
                got = library_hash(Path(library), self.name)
                if got != self.source_hash:
                    raise ModelError(f"library {library} was built from model source {got[:12]}, the manifest "
                                     f"says {self.source_hash[:12]}: refusing to load it; delete it or rebuild")
                return {f: ca.external(f"{self.name}_{f}", str(library)) for f in FUNCTIONS}, "c"
            if backend == "c":
                raise ModelError("backend 'c' requested but no C compiler is available")
            warnings.warn(f"no C compiler found: model {self.name} runs on the CasADi virtual machine "
                          f"(slower); install gcc or clang for compiled evaluation", stacklevel=3)
        funcs = {}
        for f in FUNCTIONS:
            try:
                funcs[f] = ca.Function.load(str(self.folder / f"{f}.casadi"))
            except RuntimeError as e:
                raise ModelError(f"serialized function {f} of {self.name} cannot be read: {e}") from None
        return funcs, "vm"

    def _vm_functions(self) -> dict[str, ca.Function]:
        """The serialized (differentiable) CasADi functions, for analyses that need derivatives of Jacobians."""
        if self.backend == "vm":
            return self.functions
        if not hasattr(self, "_vm"):
            self._vm = {f: ca.Function.load(str(self.folder / f"{f}.casadi")) for f in FUNCTIONS}
        return self._vm

    # -- parameters and validation --------------------------------------------------------------------
    def parameters(self, overrides: dict | None = None, **kw) -> np.ndarray:
        """Parameter vector with named overrides (SI units); unknown names and bad values raise ValueError."""
        p = self.p_default.copy()
        for name, value in {**(overrides or {}), **kw}.items():
            if name in self.input_names:
                raise ValueError(f"{name} is an input of {self.name} (time-varying), not a parameter; pass it "
                                 f"as an input")
            if name not in self.params:
                import difflib

                close = difflib.get_close_matches(name, self.param_names, n=3)
                hint = f"; did you mean {', '.join(close)}?" if close else ""
                raise ValueError(f"unknown parameter {name!r} for model {self.name}{hint} "
                                 f"(known: {', '.join(self.param_names)})")
            p[self.params[name].index] = self.params[name].check(value)
        return p

    def split_settings(self, settings: dict) -> tuple[np.ndarray, np.ndarray]:
        """(u, p) from one dict that may name parameters and inputs (e.g. from ``--set``)."""
        u = self.u_default.copy()
        rest = {}
        for k, v in settings.items():
            if k in self.input_names:
                info = ParamInfo(0, k, self.manifest["inputs"][self.input_names.index(k)]["description"],
                                 self.manifest["inputs"][self.input_names.index(k)]["unit"], 0.0, 0.0, 1e12, False)
                u[self.input_names.index(k)] = info.check(v)
            else:
                rest[k] = v
        return u, self.parameters(rest)

    def parameter_dict(self, p: np.ndarray) -> dict:
        return {n: float(p[i]) for i, n in enumerate(self.param_names)}

    def input_indices(self, base: str) -> list[int]:
        """Positions of every wheelset's copy of input ``base`` (``k_px`` -> k_px1, k_px2, ...; the single
        wheelset's own ``k_px``), in axle order."""
        return [i for i, n in enumerate(self.input_names) if n.rstrip("0123456789") == base]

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
        try:
            return np.array(self.manifest["initial_states"][name], dtype=float)
        except KeyError:
            raise ValueError(f"model {self.name} has no initial state {name!r} "
                             f"(has {sorted(self.manifest['initial_states'])})") from None

    def mirror(self, x) -> np.ndarray:
        """S x: lateral motion and yaw negated, rails exchanged (MODEL_NOTES.md)."""
        m = self.manifest["mirror"]
        x = np.asarray(x, dtype=float)
        return np.array(m["sign"]) * x[np.array(m["perm"])]

    def timing(self, fn: str = "rhs+jac_x", repeat: int = 2000) -> float:
        """Mean wall time (s) of one evaluation from Python, using the buffered call path."""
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
    key = (name, backend, str(generated_root()))
    if key not in _CACHE:
        _CACHE[key] = Model(name, backend)
    return _CACHE[key]
