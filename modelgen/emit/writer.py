"""Emission: sympy -> CasADi SX (custom printer) -> CasADi Functions, C code, header and manifest.

Generation is deterministic (sympy's canonical ordering, a fixed cse symbol stream, no timestamps; the
command line pins PYTHONHASHSEED) and atomic (everything is written to a temporary folder that replaces
``generated/<model>`` only when complete).
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import platform
import shutil
import tempfile
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import casadi as ca
import jinja2
import sympy as sp

from railhunt.modelgen import registry
from railhunt.modelgen.assembly.layouts import Topology, assemble, assemble_single_wheelset, assemble_wagon
from railhunt.modelgen.assembly.model import SymbolicModel
from railhunt.modelgen.assembly.spatial import assemble_spatial
from railhunt.modelgen.assembly.spec import VehicleSpec, load_spec, shipped_specs, spec_hash_blob
from railhunt.modelgen.assembly.structure import structure_block
from railhunt.modelgen.emit.functions import build_functions, derivative_function, uses_splines
from railhunt.modelgen.emit.printer import sx_from_sympy
from railhunt.modelgen.options import Options, option_set
from railhunt.modelgen.physics.elements import PARAMETERS as ELEMENT_PARAMETERS
from railhunt.modelgen.tabulated.profile import Tabulated
from railhunt.modelgen.tabulated.tables import build

GENERATOR_VERSION = "0.1.0"

ROOT = Path(__file__).resolve().parents[2]


#: the modelgen package, every module of which goes into a model's source hash
MODELGEN = Path(__file__).resolve().parents[1]


TEMPLATES = ROOT / "templates"


GENERATED = ROOT / "generated"


#: The files of a generated model folder (``{m}`` = model name).
ARTIFACTS = ("manifest.json", "{m}.c", "{m}.h", "{m}_model.h", "rhs.casadi", "jac_x.casadi", "jac_u.casadi",
             "jac_p.casadi", "outputs.casadi", "rhs_smooth.casadi")


FUNCTIONS = ("rhs", "jac_x", "jac_u", "jac_p", "outputs")


def model_names() -> list[str]:
    """Every shipped spec (``modelgen/specs``), in the order the command line lists them."""
    return list(shipped_specs())


def resolve(model: str | VehicleSpec) -> VehicleSpec:
    """A spec from a shipped spec's name, a spec file, or a spec."""
    if isinstance(model, VehicleSpec):
        return model
    if model in shipped_specs():
        return load_spec(shipped_specs()[model])
    if Path(model).suffix == ".toml":
        return load_spec(model)
    raise ValueError(f"unknown model {model!r}; the generator knows {', '.join(model_names())} (or give a spec "
                     f"file)")


def options_of(spec: VehicleSpec, opts: Options | None = None) -> Options:
    """The derivation options: ``opts`` if given, else the spec's named option set; the spec's ``[derivation]``
    overrides on top of either."""

    base = opts if opts is not None else option_set(spec.options)
    return replace(base, **dict(spec.derivation)) if spec.derivation else base


def profile_of(spec: VehicleSpec, wheelset: int | None = None):
    """The spec's profile (of wheelset ``wheelset``, 0-based, if given): a closed form's name, or the tabulated
    pair's profile object (built once)."""
    name, pair = (spec.profile, spec.contact_pair) if wheelset is None else spec.profile_of_wheelset(wheelset)
    if pair is None:
        return name
    return _tabulated(pair, spec.folder, tuple(sorted(spec.values.items())))


def profiles_of(spec: VehicleSpec):
    """Every wheelset's profile (a list, front first) if they differ, else the one profile."""
    if not spec.wheelset_profiles:
        return profile_of(spec)
    return [profile_of(spec, i) for i in range(spec.n_wheelsets)]


#: flange clearance and two-point band of the closed-form profiles (parameter names in the structure block)
CLOSED_FORM_FLANGE = {"new_wheel": ("y_fc", "y_fctol"), "conical_flange": ("y_fc", None), "conical": (None, None)}


def flange_of(profile) -> tuple:
    """The structure block's (flange clearance, two-point band[, derailment excursion]) of one profile: parameter
    names for a closed form, metres for a table (None where it has none)."""
    if isinstance(profile, str):
        return CLOSED_FORM_FLANGE[profile]
    fc = profile.flange_clearance()
    if fc == float("inf"):
        return (None, None, None)
    climb = profile.derailment_excursion()
    return (fc, profile.two_point_band(), climb if climb != float("inf") else None)


@functools.lru_cache(maxsize=8)
def _tabulated(pair, folder: str, values: tuple):

    p = {n: registry.default(n, dict(values)) for n in ("lambda_", "r0", "y_fc", "y_fctol", "a")}
    return Tabulated(build(pair, p, folder))


def element_entry(e) -> dict:
    """The manifest's description of one spec suspension element (``modelgen/physics/elements.py``): its bodies, its two
    attachment points (m, each in its body's frame), its axis and its parameters' names in the model."""
    return {"name": e.name, "kind": e.kind, "bodies": list(e.bodies), "points_m": [list(pt) for pt in e.points],
            "axis": e.axis, "parameters": {base: e.parameter(base) for base in ELEMENT_PARAMETERS[e.kind]
                                            if not e.parameters or base in dict(e.parameters)}}


def derive(spec: VehicleSpec, opts: Options) -> SymbolicModel:
    """The symbolic model of a spec, whatever its layout (single wheelset, trucks, wagon)."""
    if spec.layout == "spatial":
        return assemble_spatial(spec.name, spec.description, spec.spatial, opts)
    rigid = spec.track == "rigid"
    profile = profiles_of(spec)
    if spec.layout == "single_wheelset":
        return assemble_single_wheelset(spec.name, opts, profile, rigid)
    if spec.layout == "wagon":
        return assemble_wagon(spec.name, spec.description, spec.trucks[0][1], opts, profile, rigid, spec.elements)
    scoped = frozenset(k for k in spec.values if "@" in k and k.partition("@")[0] not in registry.INPUTS)
    axle_sets = {a for _, a in spec.trucks}
    topo = Topology(spec.name, spec.description, tuple(x for x, _ in spec.trucks),
                    axles=spec.trucks[0][1], carbody_free=spec.carbody_free,
                    truck_axles=() if len(axle_sets) == 1 else tuple(a for _, a in spec.trucks), scoped=scoped,
                    rigid_track=rigid, bump_stops=spec.bump_stops, bolster=spec.bolster, elements=spec.elements,
                    carbody_dofs=spec.carbody_dofs)
    return assemble(topo, opts, profile)


def smooth_rhs(vspec: VehicleSpec, opts: Options, funcs: dict[str, ca.Function]):
    """``<model>_rhs_smooth``: the right-hand side with its friction kinks regularised (serialized only, for
    optimisers that need second derivatives), and what was regularised.  The centre plate of eq 3.8 becomes
    T_0 tanh(C_0 rate / T_0) (Options.centre_plate); a model without one gets its ``rhs`` unchanged.  A re-derived
    twin also keeps eq 2.44's two-point switch as printed (Options.two_point_entry "excursion"): the sliding rule
    serves an integrator's step control, while an optimiser's iterates cross the boundary anywhere, and its
    answer is verified on ``rhs``, rule and all (measured: with the rule the vehicle's schedule at 30 m/s ran
    into the CPU limit, without it IPOPT converges in 45 iterations)."""
    regularised = {}
    rhs = funcs["rhs"]
    # centre plates exist only on the bolsters of a trucks layout (a bolsterless truck's T_COUL force is zero)
    plates = (vspec.layout == "trucks" and vspec.bolster) or any(e.kind == "centre_plate" for e in vspec.elements)
    if plates and opts.centre_plate != "tanh":
        smooth_opts = replace(opts, centre_plate="tanh", two_point_entry="excursion")
        rhs = build_functions(derive(vspec, smooth_opts), sx_from_sympy)[0]["rhs"]
        regularised["centre_plate"] = "T_0 tanh(C_0 rate / T_0)"
        if opts.two_point_entry != "excursion":
            regularised["two_point_entry"] = "excursion (eq 2.44 as printed, without the sliding rule)"
    ins = [ca.MX.sym(n, rhs.sparsity_in(i)) for i, n in enumerate(("x", "u", "p"))]
    return ca.Function(f"{vspec.name}_rhs_smooth", ins, [rhs(*ins)], ["x", "u", "p"], ["xdot"]), regularised


def source_hash(spec: VehicleSpec, opts: Options) -> str:
    """sha256 of the model's symbolic source: every modelgen module and template, the spec (its resolved
    content, not its path) and the options."""
    h = hashlib.sha256()
    for path in sorted(MODELGEN.rglob("*.py")) + sorted(TEMPLATES.glob("*.j2")):
        h.update(path.relative_to(path.parents[1] if path.suffix == ".j2" else MODELGEN.parent).as_posix().encode())
        h.update(path.read_bytes())
    h.update(spec.name.encode())
    h.update(spec_hash_blob(spec))
    h.update(json.dumps(opts.to_dict(), sort_keys=True).encode())
    return h.hexdigest()


def _input_scope(name: str) -> str:
    """``k_px3`` -> ``k_px@w3``: the spec key of one wheelset's input default."""
    base = name.rstrip("0123456789")
    return registry.scoped(base, f"w{name[len(base):]}")


def _env() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATES)), keep_trailing_newline=True,
                             undefined=jinja2.StrictUndefined)
    env.filters["tojson"] = lambda v: json.dumps(v, sort_keys=True)
    env.filters["cident"] = lambda s: "".join(ch if ch.isalnum() else "_" for ch in s).upper()
    return env


def generate_into(model: str | VehicleSpec, opts: Options | None, outdir: Path,
                  log: Callable[[str], None] = lambda s: None) -> dict:
    """Generate every artifact of ``model`` (a shipped spec's name, a spec file or a spec) into ``outdir``
    (which must exist), with ``opts`` or else the spec's option set.  Returns timing info (s)."""
    vspec = resolve(model)
    opts = options_of(vspec, opts)
    model = vspec.name
    timing = {}
    t0 = time.perf_counter()
    spec = derive(vspec, opts)
    timing["derive_s"] = time.perf_counter() - t0
    log(f"  derived {model} equations in {timing['derive_s']:.2f} s")
    t0 = time.perf_counter()
    profile = vspec.profile if not vspec.wheelset_profiles else ", ".join(
        f"w{i + 1} {vspec.profile_of_wheelset(i)[0]}" for i in range(vspec.n_wheelsets))
    funcs, pnames, out_signals = build_functions(spec, sx_from_sympy)
    # the tabulated splines' C jets for the generated code (the serialized functions keep CasADi's B-splines,
    # which the virtual machine runs and the optimisers differentiate)
    cfuncs = build_functions(spec, sx_from_sympy, splines="c")[0] if uses_splines(spec) else funcs
    smooth, regularised = smooth_rhs(vspec, opts, funcs)
    timing["casadi_s"] = time.perf_counter() - t0
    n_w = len(spec.axle_layout)
    flanges = spec.flanges
    if not flanges:
        profiles = profiles_of(vspec)
        flanges = [flange_of(prof) for prof in (profiles if isinstance(profiles, list) else [profiles] * n_w)]
    structure = structure_block(spec.bodies, [s.tag for s in spec.states], [s.tag for s in spec.inputs],
                                [s.tag for s in out_signals], spec.axle_layout, spec.kind, flanges)
    structure["track"] = spec.track_block()
    structure["elements"] = [element_entry(e) for e in vspec.elements]
    track_inputs = {s.name for t in spec.tracks for s in t.symbols.values()}
    log(f"  built CasADi functions in {timing['casadi_s']:.2f} s")

    t0 = time.perf_counter()
    shash = source_hash(vspec, opts)
    with tempfile.TemporaryDirectory() as td:
        cg = ca.CodeGenerator(f"{model}_casadi.c", {"with_header": False})
        for name in FUNCTIONS:
            cg.add(cfuncs[name])
        cg.add(derivative_function(model, cfuncs))
        cg.generate(td + os.sep)
        c_body = Path(td, f"{model}_casadi.c").read_text()
    env = _env()
    ctx = {
        "model": model,
        "ident": model.upper(),
        "source_hash": shash,
        "generator_version": GENERATOR_VERSION,
        "casadi_version": ca.__version__,
        "sympy_version": sp.__version__,
        "functions": FUNCTIONS,
        "states": [s.entry() for s in spec.states],
        "inputs": [s.entry() for s in spec.inputs],
        "outputs": [s.entry() for s in out_signals],
        "parameters": [dict(registry.get(n).as_dict(), default=registry.default(n, vspec.values))
                       for n in pnames],
        # the track inputs default to perfect tangent track
        "input_defaults": [0.0 if s.name in track_inputs else registry.default(_input_scope(s.name), vspec.values)
                           for s in spec.inputs],
        "n_x": len(spec.states),
        "n_u": len(spec.inputs),
        "n_p": len(pnames),
    }
    c_text = env.get_template("model.c.j2").render(body=c_body, **ctx)
    (outdir / f"{model}.c").write_text(c_text)
    (outdir / f"{model}.h").write_text(env.get_template("model.h.j2").render(**ctx))
    (outdir / f"{model}_model.h").write_text(env.get_template("model_indices.h.j2").render(**ctx))
    for name in FUNCTIONS:
        funcs[name].save(str(outdir / f"{name}.casadi"))
    smooth.save(str(outdir / "rhs_smooth.casadi"))
    timing["emit_s"] = time.perf_counter() - t0
    ops = {name: int(funcs[name].n_instructions()) for name in FUNCTIONS}
    files = {name: hashlib.sha256((outdir / name).read_bytes()).hexdigest()
             for name in (p.format(m=model) for p in ARTIFACTS) if name != "manifest.json"}
    manifest = env.get_template("manifest.json.j2").render(
        files=files,
        description=spec.description,
        options=opts.to_dict(),
        profile=profile,
        initial_states=spec.initial_states,
        mirror=spec.mirror,
        structure=structure,
        spec_file=vspec.source,
        c_sha256=hashlib.sha256(c_text.encode()).hexdigest(),
        c_bytes=len(c_text.encode()),
        instructions=ops,
        smooth_rhs={"file": "rhs_smooth.casadi", "regularised": regularised},
        **ctx,
    )
    json.loads(manifest)  # a broken template must not write a broken manifest
    (outdir / "manifest.json").write_text(manifest)
    log(f"  wrote C ({len(c_text.encode()) / 1024:.0f} KiB), serialized functions and manifest in "
        f"{timing['emit_s']:.2f} s")
    return timing


def regenerate(model: str | VehicleSpec, opts: Options | None = None, target_root: Path = GENERATED,
               log: Callable[[str], None] = print) -> dict:
    """Regenerate ``<target_root>/<model>`` atomically: build in a temporary sibling folder, then swap."""
    model = resolve(model)
    target_root.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{model.name}-", dir=target_root))
    tmp.chmod(0o755)
    try:
        timing = generate_into(model, opts, tmp, log)
        final = target_root / model.name
        old = target_root / f".{model.name}-old-{os.getpid()}"
        if final.exists():
            final.rename(old)
        tmp.rename(final)
        if old.exists():
            shutil.rmtree(old)
        return timing
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def check(model: str | VehicleSpec, opts: Options | None = None, target_root: Path = GENERATED,
          log: Callable[[str], None] = print, full: bool = True) -> list[str]:
    """Names of the files of ``generated/<model>`` that differ from what the source produces now.

    ``full=False`` is the quick check: every artifact exists, the manifest's source hash equals the hash of the
    current modelgen sources, templates and options (``source_hash``), and every other file matches the sha256
    its manifest records.  Generation is deterministic (tested byte for byte), so equal hashes mean equal
    output; the full check regenerates and compares bytes."""
    vspec = resolve(model)
    opts = options_of(vspec, opts)
    model = vspec.name
    if not full:
        d = target_root / model
        missing = [p.format(m=model) for p in ARTIFACTS if not (d / p.format(m=model)).exists()]
        if missing:
            return missing
        try:
            man = json.loads((d / "manifest.json").read_text())
        except ValueError:
            return ["manifest.json (not valid JSON)"]
        stale = [] if man.get("source_sha256") == source_hash(vspec, opts) else ["manifest.json (source hash)"]
        recorded = man.get("files", {})
        for name in (p.format(m=model) for p in ARTIFACTS):
            if name == "manifest.json":
                continue
            if name not in recorded:
                stale.append(f"{name} (no checksum in the manifest)")
            elif hashlib.sha256((d / name).read_bytes()).hexdigest() != recorded[name]:
                stale.append(f"{name} (sha256)")
        return stale
    with tempfile.TemporaryDirectory() as td:
        generate_into(vspec, opts, Path(td), log)
        stale = []
        for pattern in ARTIFACTS:
            name = pattern.format(m=model)
            fresh = Path(td, name).read_bytes()
            cur = target_root / model / name
            if not cur.exists() or cur.read_bytes() != fresh:
                stale.append(name)
        return stale


def machine() -> str:
    return f"{platform.machine()} {platform.system()} python {platform.python_version()}"
