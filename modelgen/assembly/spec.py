"""Vehicle spec files (TOML): a vehicle described in one file becomes a generated model.

A spec names the layout (one wheelset on a fixed frame, or trucks with their axles under a fixed or free
carbody), the wheel profile, the derivation option set and the value of any registry parameter, model-wide
(``m_f = 4500.0``) or for one body (``"m_f@f2" = 5200.0``, ``"k_px@w3" = 2.85e6``).  Positions are given as in
the thesis's parameterisation, so that a change of ``b`` or ``l_s`` moves them: truck centres in units of
``l_s``, axles in units of the half wheelbase ``b`` of their truck.  ``extends`` starts from another spec (a
shipped one by name or a file relative to this one) and overrides its keys; tables merge, lists are replaced.
The reference, with every key, unit and default, is ``docs/spec.md``.

Every error names the file, the key and the reason, and is raised before anything is derived or written.
"""

from __future__ import annotations

import difflib
import hashlib
import json
import re
import sys
from dataclasses import dataclass, replace
from dataclasses import fields as _fields
from pathlib import Path

from railhunt.modelgen import registry
from railhunt.modelgen.assembly.spatial_spec import ELEMENT_NAME, SpatialSpecError, checked_entry, load_spatial, number
from railhunt.modelgen.options import CHOICES, OPTION_SETS, Options
from railhunt.modelgen.physics import elements
from railhunt.modelgen.tabulated.tables import check_files, check_pair, source_digest

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

#: The specs shipped with railhunt (the thesis's models and the example vehicles).
SPEC_DIR = Path(__file__).resolve().parents[1] / "specs"
LAYOUTS = ("single_wheelset", "trucks", "wagon", "spatial")
PROFILES = ("new_wheel", "conical", "conical_flange")
#: Flexible rails (eq 2.36, the thesis's) or rigid ones; the new wheel's flange contact needs the moving rail.
TRACKS = ("flexible", "rigid")
KEYS = {"name": str, "description": str, "extends": str, "layout": str, "profile": (str, dict), "options": str,
        "carbody": dict, "trucks": list, "axles": list, "track": str, "bump_stops": bool, "bolster": bool,
        "values": dict, "derivation": dict, "elements": list,
        "wheelset_profiles": dict, "bodies": list, "contact_table": str}
TRUCK_KEYS = {"x": (int, float), "axles": list}
CARBODY_KEYS = {"free": bool, "dofs": list}
#: a free carbody's degrees of freedom (the thesis's, chapter 4: all three)
CARBODY_DOFS = ("lateral", "yaw", "roll")
MAX_AXLES_PER_TRUCK = 6
MAX_TRUCKS = 4
#: a wagon's axles sit on its carbody: two or three in practice; more is a bogie vehicle (and each axle adds a
#: wheelset to derive: 500 ran for minutes)
MAX_WAGON_AXLES = 6
#: positions in their units: a truck centre and a wagon axle within this many l_s of the carbody centre, a truck's
#: axle within this many b of its centre (the thesis vehicle: +-1 in both)
MAX_POSITION_UNITS = {"l_s": 2.0, "b": 4.0}


class SpecError(ValueError):
    """A spec file that cannot be generated; the message names the file and the key."""


@dataclass(frozen=True)
class VehicleSpec:
    name: str
    description: str
    layout: str
    profile: str
    options: str
    carbody_free: bool
    trucks: tuple[tuple[float, tuple[float, ...]], ...]   # (x / l_s, axle x / b ...) per truck
    values: dict[str, float]
    source: str                                          # file name (no folder: the hash must not see paths)
    text_sha256: str                                     # of the resolved spec (extends chain merged)
    track: str = "flexible"
    bump_stops: bool = False
    bolster: bool = True
    #: the profile pair of a tabulated profile (modelgen/tabulated/tables.py PairSpec), else None
    contact_pair: object = None
    #: derivation options overriding the named option set, as sorted (name, value) pairs
    derivation: tuple = ()
    #: folder of the spec file, for profile files named relative to it (not hashed: the content is)
    folder: str = ""
    #: the spec's own suspension elements ([[elements]], modelgen/physics/elements.py)
    elements: tuple = ()
    #: the free carbody's degrees of freedom, a subset of CARBODY_DOFS in that order
    carbody_dofs: tuple = CARBODY_DOFS
    #: wheelsets with another profile than ``profile``: (wheelset, profile name, tabulated pair or None), sorted
    wheelset_profiles: tuple = ()
    #: a three-dimensional vehicle's bodies, elements and contact table (``spatial_spec.SpatialSpec``), else None
    spatial: object = None

    def profile_of_wheelset(self, i: int) -> tuple[str, object]:
        """(profile name, tabulated pair or None) of wheelset ``i`` (0-based, from the front)."""
        for w, name, pair in self.wheelset_profiles:
            if w == f"w{i + 1}":
                return name, pair
        return self.profile, self.contact_pair

    @property
    def n_wheelsets(self) -> int:
        if self.spatial is not None:
            return len(self.spatial.wheelsets())
        return 1 if self.layout == "single_wheelset" else sum(len(a) for _, a in self.trucks)

    def bodies(self) -> dict[str, str]:
        """Body name -> kind, in the structure block's naming (w1.., f1..), and the elements (kind "element"):
        the names ``[values]`` may scope a parameter to."""
        out = {f"w{i + 1}": "wheelset" for i in range(self.n_wheelsets)}
        if self.layout == "trucks":
            out.update({f"f{j + 1}": "truck" for j in range(len(self.trucks))})
        out.update({e.name: "element" for e in self.elements})
        return out

    def attachable(self) -> dict[str, str]:
        """Bodies an element may connect (name -> what it is): the wheelsets, truck frames and bolsters, and the
        carbody (a fixed one in the truck model of chapter 3 is the ground)."""
        out = {f"w{i + 1}": "wheelset" for i in range(self.n_wheelsets)}
        if self.layout == "trucks":
            for j in range(len(self.trucks)):
                out[f"f{j + 1}"] = "truck frame"
                if self.bolster:
                    out[f"b{j + 1}"] = "bolster"
        if self.layout != "single_wheelset":
            out["c"] = "carbody" if self.carbody_free else "fixed carbody (ground)"
        return out


def shipped_specs() -> dict[str, Path]:
    return {p.stem: p for p in sorted(SPEC_DIR.glob("*.toml"))}


def _err(src: str, key: str, why: str) -> SpecError:
    return SpecError(f"{src}: {key}: {why}")


def _read(path: Path, seen: tuple[Path, ...] = ()) -> tuple[dict, list[str]]:
    """The spec's table with its ``extends`` chain merged, and the texts read (for the hash)."""
    src = path.name
    if path in seen:
        raise _err(src, "extends", f"cycle through {', '.join(p.name for p in seen)}")
    if path.is_dir():
        raise SpecError(f"{path}: is a folder, not a spec file (TOML)")
    try:
        text = path.read_text(encoding="utf-8-sig")  # a byte-order mark from a Windows editor is no error
    except OSError as e:
        raise SpecError(f"{path}: cannot be read ({e.strerror})") from None
    except UnicodeDecodeError as e:
        raise SpecError(f"{path}: not a text file (UTF-8 TOML expected; byte {e.start} cannot be decoded)") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SpecError(f"{src}: not valid TOML: {e}") from None
    texts = [text]
    base = data.get("extends")
    if base is None:
        return data, texts
    if not isinstance(base, str):
        raise _err(src, "extends", f"must be a spec name or file, got {base!r}")
    target = shipped_specs().get(base) or (path.parent / base)
    if not target.is_file():
        raise _err(src, "extends", f"no shipped spec or file {base!r} (shipped: {', '.join(shipped_specs())})")
    parent, ptexts = _read(target, (*seen, path))
    merged = dict(parent)
    for k, v in data.items():
        if k == "extends":
            continue
        merged[k] = {**parent[k], **v} if isinstance(v, dict) and isinstance(parent.get(k), dict) else v
    merged.pop("extends", None)
    return merged, ptexts + texts


def _profile(src: str, key: str, value, folder: Path) -> tuple[str, object]:
    """(profile name, tabulated pair or None) of a spec's ``profile`` (or one wheelset's)."""
    if isinstance(value, dict):

        def err(k, why):
            return _err(src, key + k[len("profile"):], why)

        pair = check_pair(src, value, err)
        check_files(pair, str(folder), err)
        return "tabulated", pair
    if value not in PROFILES:
        raise _err(src, key, f"{value!r}: choose one of {', '.join(PROFILES)}, or a table naming a wheel and a rail "
                             f"profile (docs/spec.md)")
    return value, None


def _position(src: str, key: str, v, unit: str) -> float:
    """A truck or axle position in units of ``unit`` (``l_s`` or ``b``), within ``MAX_POSITION_UNITS``."""
    x, lim = _number(src, key, v), MAX_POSITION_UNITS[unit]
    if abs(x) > lim:
        raise _err(src, key, f"{x:g} (units of {unit}) is outside [-{lim:g}, {lim:g}]: positions are in units of "
                             f"{unit}, not metres")
    return x


def _check_axle_spacing(spec: VehicleSpec, src: str) -> None:
    """Neighbouring axles at least a wheel diameter (2 r0, m) apart, with the spec's own l_s and b."""
    def val(base, body=None):
        return registry.default(registry.scoped(base, body) if body else base, spec.values)

    l_s = val("l_s")
    xs = []
    for j, (xt, axles) in enumerate(spec.trucks):
        b = 1.0 if spec.layout == "wagon" else val("b", f"f{j + 1}")
        scale = l_s if spec.layout == "wagon" else b
        xs += [(xt * l_s + a * scale, f"trucks[{j}]" if spec.layout == "trucks" else "axles") for a in axles]
    for i in range(len(xs) - 1):
        gap = xs[i][0] - xs[i + 1][0]
        need = val("r0", f"w{i + 1}") + val("r0", f"w{i + 2}")
        if gap < need:
            raise _err(src, xs[i + 1][1], f"axles w{i + 1} and w{i + 2} are {gap:.6g} m apart (with l_s = {l_s:g} m"
                                          f"{'' if spec.layout == 'wagon' else ', b'}), less than a wheel diameter "
                                          f"({need:.4g} m): list them from the front, at least 2 r0 apart")


def _number(src: str, key: str, v) -> float:
    return number(src, key, v, _err)


def load_spec(path: str | Path) -> VehicleSpec:
    """Read and check a spec file (or a shipped spec by name)."""
    path = Path(path)
    if not path.suffix and path.name in shipped_specs():
        path = shipped_specs()[path.name]
    if path.is_dir():
        raise SpecError(f"{path}: is a folder, not a spec file (TOML)")
    if not path.is_file():
        raise SpecError(f"{path}: no such spec file (shipped specs: {', '.join(shipped_specs())})")
    data, texts = _read(path)
    src = path.name
    if "name" not in tomllib.loads(texts[-1]):  # inherited through `extends`, it would take over the parent's model
        raise _err(src, "name", "missing: every spec names its own model (e.g. name = \"my_vehicle\"); an "
                                "inherited name would replace the model it extends")
    for k, v in data.items():
        if k not in KEYS:

            close = difflib.get_close_matches(k, list(KEYS), n=2)
            raise _err(src, k, "unknown key" + (f"; did you mean {', '.join(close)}?" if close else "")
                       + f" (known: {', '.join(KEYS)})")
        if not isinstance(v, KEYS[k]):
            kinds = KEYS[k] if isinstance(KEYS[k], tuple) else (KEYS[k],)
            raise _err(src, k, f"must be a {' or '.join(t.__name__ for t in kinds)}, got {v!r}")
    if "name" not in data:
        raise _err(src, "name", "missing (the model's name, e.g. name = \"my_vehicle\")")
    name = data["name"]
    if not re.fullmatch(r"[a-z][a-z0-9_]{0,40}", name):
        raise _err(src, "name", f"{name!r} must be lower-case letters, digits and _ (a folder and C identifier)")
    layout = data.get("layout", "trucks")
    if layout not in LAYOUTS:
        raise _err(src, "layout", f"{layout!r}: choose {' or '.join(LAYOUTS)}")
    if layout == "spatial":
        return _load_spatial(src, data, texts, path.parent)
    profile, pair = _profile(src, "profile", data.get("profile", "new_wheel"), path.parent)
    derivation = data.get("derivation", {})
    _check_derivation(src, derivation)
    per_wheelset = []
    for w, v in sorted(data.get("wheelset_profiles", {}).items()):
        if layout == "single_wheelset":
            raise _err(src, "wheelset_profiles", "a single wheelset has one profile: give it as profile")
        per_wheelset.append((w, *_profile(src, f"wheelset_profiles.{w}", v, path.parent)))
    track = data.get("track", "flexible")
    if track not in TRACKS:
        raise _err(src, "track", f"{track!r}: choose {' or '.join(TRACKS)}")
    for prof, prof_pair in [(profile, pair)] + [(n, q) for _, n, q in per_wheelset]:
        two_point = prof == "new_wheel" or (prof_pair is not None and prof_pair.get("closed_form") == "new_wheel")
        if track == "rigid" and two_point:
            raise _err(src, "track", "rigid track needs a profile without two-point contact (profile = "
                                     "\"conical\"): the new wheel's flange contact moves the rail (eq 2.36)")
    options = data.get("options", "thesis")
    if options not in OPTION_SETS:
        raise _err(src, "options", f"{options!r}: choose one of {', '.join(sorted(OPTION_SETS))}")
    car = data.get("carbody", {})
    for k, v in car.items():
        if k not in CARBODY_KEYS:
            raise _err(src, f"carbody.{k}", f"unknown key (known: {', '.join(CARBODY_KEYS)})")
        if not isinstance(v, CARBODY_KEYS[k]):
            raise _err(src, f"carbody.{k}", "must be true or false" if k == "free" else
                       f"must be a list of {', '.join(CARBODY_DOFS)}" + f", got {v!r}")
    free = bool(car.get("free", False))
    dofs = CARBODY_DOFS
    if "dofs" in car:
        given = car["dofs"]
        if layout != "trucks" or not free:
            raise _err(src, "carbody.dofs", "only a free carbody of a trucks layout chooses its degrees of freedom")
        bad = [d for d in given if d not in CARBODY_DOFS]
        if bad or not given or len(set(given)) != len(given):
            raise _err(src, "carbody.dofs", f"{given!r}: a non-empty list of distinct names from "
                                            f"{', '.join(CARBODY_DOFS)}")
        dofs = tuple(d for d in CARBODY_DOFS if d in given)
    trucks: list[tuple[float, tuple[float, ...]]] = []
    if "axles" in data and layout != "wagon":
        raise _err(src, "axles", "only a wagon layout lists axles directly; trucks list theirs in [[trucks]]")
    if layout == "wagon":
        if "trucks" in data:
            raise _err(src, "trucks", "a wagon has no trucks: list its axles with axles = [...] (units of l_s)")
        axles = data.get("axles")
        if not axles:
            raise _err(src, "axles", "missing or empty: give the axle positions in units of l_s, front first")
        if len(axles) > MAX_WAGON_AXLES:
            raise _err(src, "axles", f"{len(axles)} axles; a wagon takes at most {MAX_WAGON_AXLES} (more is a bogie "
                                     f"vehicle: layout = \"trucks\")")
        xs = tuple(_position(src, f"axles[{i}]", a, "l_s") for i, a in enumerate(axles))
        if len(set(xs)) != len(xs) or list(xs) != sorted(xs, reverse=True):
            raise _err(src, "axles", f"axle positions must be distinct and listed from the front, got {list(xs)}")
        if len(xs) < 2:
            raise _err(src, "axles", "a wagon needs at least two axles (one axle cannot hold the carbody in yaw)")
        free = True
        trucks.append((0.0, xs))
    elif layout == "single_wheelset":
        if "trucks" in data or "carbody" in data:
            raise _err(src, "trucks" if "trucks" in data else "carbody",
                       "a single_wheelset layout has no trucks or carbody")
    else:
        raw = data.get("trucks")
        if not raw:
            raise _err(src, "trucks", "missing or empty: give [[trucks]] tables with x and axles")
        if len(raw) > MAX_TRUCKS:
            raise _err(src, "trucks", f"{len(raw)} trucks; at most {MAX_TRUCKS}")
        for j, t in enumerate(raw):
            key = f"trucks[{j}]"
            if not isinstance(t, dict):
                raise _err(src, key, f"must be a table with x and axles, got {t!r}")
            for k in t:
                if k not in TRUCK_KEYS:
                    raise _err(src, f"{key}.{k}", f"unknown key (known: {', '.join(TRUCK_KEYS)})")
            if "x" not in t or "axles" not in t:
                raise _err(src, key, "needs x (truck centre, units of l_s) and axles (units of b)")
            x = _position(src, f"{key}.x", t["x"], "l_s")
            axles = t["axles"]
            if not isinstance(axles, list) or not axles:
                raise _err(src, f"{key}.axles", "must be a non-empty list of axle positions (units of b)")
            if len(axles) > MAX_AXLES_PER_TRUCK:
                raise _err(src, f"{key}.axles", f"{len(axles)} axles; at most {MAX_AXLES_PER_TRUCK} per truck")
            xs = tuple(_position(src, f"{key}.axles[{i}]", a, "b") for i, a in enumerate(axles))
            if len(set(xs)) != len(xs):
                raise _err(src, f"{key}.axles", f"two axles at the same position ({list(xs)})")
            if list(xs) != sorted(xs, reverse=True):
                raise _err(src, f"{key}.axles", f"list the axles from the front (decreasing x), got {list(xs)}")
            trucks.append((x, xs))
        pos = [x for x, _ in trucks]
        if len(set(pos)) != len(pos):
            raise _err(src, "trucks", f"two trucks at the same position ({pos})")
        if pos != sorted(pos, reverse=True):
            raise _err(src, "trucks", f"list the trucks from the front (decreasing x), got {pos}")
        if not free and len(trucks) > 1:
            raise _err(src, "carbody.free", "several trucks under a fixed carbody would not interact; set free = true")
    bolster = bool(data.get("bolster", True))
    if not bolster and layout != "trucks":
        raise _err(src, "bolster", f"bolsters belong to trucks; the {layout} layout has none")
    bump = bool(data.get("bump_stops", False))
    if bump and layout != "trucks":
        raise _err(src, "bump_stops", f"bump stops sit between truck frames and the carbody; the {layout} layout "
                                      f"has no truck")
    extra = dict(contact_pair=pair, derivation=tuple(sorted(derivation.items())), folder=str(path.parent),
                 carbody_dofs=dofs, wheelset_profiles=tuple(per_wheelset))
    spec = VehicleSpec(name, data.get("description", name), layout, profile, options, free, tuple(trucks), {},
                       src, hashlib.sha256("\n".join(texts).encode()).hexdigest(), track, bump, bolster, **extra)
    wheelsets = {f"w{i + 1}" for i in range(spec.n_wheelsets)}
    for w, _, _ in per_wheelset:
        if w not in wheelsets:
            raise _err(src, f"wheelset_profiles.{w}", f"unknown wheelset (this vehicle has "
                                                      f"{', '.join(sorted(wheelsets))})")
    elements, element_values = _check_elements(spec, data.get("elements", []), src)
    spec = replace(spec, elements=elements)
    spec = replace(spec, values={**element_values, **_check_values(spec, data.get("values", {}), src)})
    _check_restoring(spec, src)
    _check_axle_spacing(spec, src)
    return spec


def _check_derivation(src: str, derivation: dict) -> None:
    valid = {f.name: f for f in _fields(Options)}
    for k, v in derivation.items():
        if k not in valid:
            raise _err(src, f"derivation.{k}", f"unknown derivation option (known: {', '.join(sorted(valid))})")
        default = getattr(Options(), k)
        if type(v) is not type(default):
            raise _err(src, f"derivation.{k}", f"must be a {type(default).__name__} like the default {default!r}")
        if k in CHOICES and v not in CHOICES[k]:
            raise _err(src, f"derivation.{k}", f"{v!r}: choose one of {', '.join(CHOICES[k])}")


def _load_spatial(src: str, data: dict, texts: list[str], folder: Path) -> VehicleSpec:
    """A three-dimensional vehicle (``spatial_spec.py``): model-wide [values], the bodies, elements and table."""
    derivation = data.get("derivation", {})
    _check_derivation(src, derivation)
    options = data.get("options", "thesis")
    if options not in OPTION_SETS:
        raise _err(src, "options", f"{options!r}: choose one of {', '.join(sorted(OPTION_SETS))}")
    values = {}
    for k, v in data.get("values", {}).items():
        key = f"values.{k}"
        if "@" in k:
            raise _err(src, key, "a spatial spec takes model-wide values; give an element its own k or c in "
                                 "[[elements]]")
        try:
            values[k] = registry.get(k).check(_number(src, key, v))
        except (KeyError, ValueError) as e:
            raise _err(src, key, str(e).strip('"')) from None
    try:
        spatial = load_spatial(src, data, folder, values)
    except SpatialSpecError as e:
        raise SpecError(str(e)) from None
    return VehicleSpec(data["name"], data.get("description", data["name"]), "spatial", "table", options, True, (),
                       values, src, hashlib.sha256("\n".join(texts).encode()).hexdigest(),
                       derivation=tuple(sorted(derivation.items())), folder=str(folder),
                       elements=spatial.elements, spatial=spatial)


def _check_values(spec: VehicleSpec, raw: dict, src: str) -> dict[str, float]:
    bodies = spec.bodies()
    out = {}
    for k, v in raw.items():
        key = f"values.{k}"
        base, _, body = k.partition("@")
        if base not in registry.PARAMETERS:
            try:
                registry.get(base)
            except KeyError as e:
                raise _err(src, key, str(e).strip('"')) from None
        if body:
            if spec.layout != "trucks" and bodies.get(body) != "element":
                raise _err(src, key, f"per-body values need the trucks layout; the {spec.layout} layout takes "
                                     f"model-wide values only")
            if body not in bodies:
                raise _err(src, key, f"unknown body {body!r} (this layout has {', '.join(bodies)})")
            allowed = registry.PER_BODY.get(bodies[body], ()) + (registry.INPUTS if bodies[body] == "wheelset"
                                                                  else ())
            if base not in allowed:
                raise _err(src, key, f"{base} cannot differ per {bodies[body]} (per-{bodies[body]} parameters: "
                                     f"{', '.join(allowed) or 'none'})")
        val = _number(src, key, v)
        try:
            registry.get(base).check(val)
        except ValueError as e:
            raise _err(src, key, str(e)) from None
        out[k] = val
    return out


ELEMENT_KEYS = ("name", "kind", "between", "at", "axis", "k", "c", "clearance", "T_0", "C_0")
#: how far from a body's centre an attachment point may be (m)
MAX_ARM = 50.0


def _check_elements(spec: VehicleSpec, raw: list, src: str) -> tuple[tuple, dict[str, float]]:
    """The ``[[elements]]`` list as ``elements.Element`` objects, and their parameter values (``k_e@<name>``)."""

    if raw and spec.layout == "single_wheelset":
        raise _err(src, "elements", "the single_wheelset layout has one body on a fixed frame; elements connect "
                                    "the bodies of a trucks or wagon layout")
    bodies = spec.attachable()
    taken = set(spec.bodies()) | set(bodies)
    out, values = [], {}
    for i, e in enumerate(raw):
        name, key = checked_entry(src, f"elements[{i}]", e, ELEMENT_KEYS, ELEMENT_NAME,
                                  "name, kind and between ([[elements]])", _err)
        if name in taken:
            raise _err(src, f"{key}.name", f"{name!r} is already a body or element name")
        taken.add(name)
        kind = e.get("kind")
        if kind not in elements.KINDS:
            raise _err(src, f"{key}.kind", f"{kind!r}: choose one of {', '.join(elements.KINDS)}")
        pair = e.get("between")
        if not (isinstance(pair, list) and len(pair) == 2 and all(isinstance(b, str) for b in pair)):
            raise _err(src, f"{key}.between", f"must name two bodies, e.g. [\"f1\", \"c\"], got {pair!r}")
        for b in pair:
            if b not in bodies:
                raise _err(src, f"{key}.between", f"unknown body {b!r} (this vehicle has {', '.join(bodies)})")
        if pair[0] == pair[1]:
            raise _err(src, f"{key}.between", f"connects {pair[0]!r} to itself")
        at = e.get("at", [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
        if not (isinstance(at, list) and len(at) == 2 and all(isinstance(r, list) and len(r) == 3 for r in at)):
            raise _err(src, f"{key}.at", f"must be two points [[x, y, z], [x, y, z]] (m, in each body's frame), "
                                         f"got {at!r}")
        points = tuple(tuple(_number(src, f"{key}.at", v) for v in r) for r in at)
        if any(abs(v) > MAX_ARM for r in points for v in r):
            raise _err(src, f"{key}.at", f"attachment points must lie within {MAX_ARM:g} m of the body's centre")
        axis = e.get("axis", "y")
        if kind != "spring_damper" and "axis" in e and not (kind == "bump_stop" and axis == "y"):
            raise _err(src, f"{key}.axis", f"a {kind} has no axis to choose" + (" (bump stops are lateral, axis "
                                                                                 "\"y\")" if kind == "bump_stop"
                                                                                 else ""))
        if axis not in elements.AXES:
            raise _err(src, f"{key}.axis", f"{axis!r}: choose x (longitudinal), y (lateral) or z (vertical)")
        if axis == "z" and not (spec.layout == "trucks" and spec.carbody_free and "roll" in spec.carbody_dofs
                                and "c" in pair):
            raise _err(src, f"{key}.axis", "a vertical element needs a body that rolls (only the free carbody "
                                           "of a trucks layout does)")
        given = {}
        for base in elements.PARAMETERS[kind]:
            k = elements.KEYS[base]
            if k in e:
                try:
                    given[base] = registry.get(base).check(_number(src, f"{key}.{k}", e[k]))
                except ValueError as err:
                    raise _err(src, f"{key}.{k}", str(err)) from None
        for k in set(elements.KEYS.values()):
            if k in e and k not in {elements.KEYS[b] for b in elements.PARAMETERS[kind]}:
                takes = ", ".join(elements.KEYS[b] for b in elements.PARAMETERS[kind])
                raise _err(src, f"{key}.{k}", f"a {kind} takes {takes}")
        if kind == "centre_plate" and len(given) < 2:
            raise _err(src, key, "a centre_plate needs T_0 (N m) and C_0 (N m s/rad)")
        if not any(given.get(b, 0.0) > 0 for b in elements.PARAMETERS[kind] if b != "d_e"):
            units = " / ".join(f"{elements.KEYS[b]} ({registry.get(b).unit})" for b in elements.PARAMETERS[kind]
                               if b != "d_e")
            raise _err(src, key, f"does nothing: give a positive {units}")
        values.update({registry.scoped(b, name): v for b, v in given.items()})
        out.append(elements.Element(name, kind, (pair[0], pair[1]), points, axis))
    return tuple(out), values


def _check_restoring(spec: VehicleSpec, src: str) -> None:
    """A body with nothing holding it laterally or in yaw has a singular equilibrium."""
    if spec.layout != "trucks":
        return

    def val(base, body=None):
        return registry.default(registry.scoped(base, body) if body else base, spec.values)

    def held(body, dof, stiff=False):
        """An element on ``body`` that acts in ``dof`` ("lateral" or "yaw"); ``stiff``: with a stiffness."""
        for e in spec.elements:
            if body not in e.bodies or e.kind == "bump_stop":
                continue
            r = e.points[e.bodies.index(body)]
            if e.kind == "spring_damper":
                acts = e.axis == "y" if dof == "lateral" else (e.axis == "x" and r[1] != 0) or (
                    e.axis == "y" and r[0] != 0)
                force = val("k_e", e.name) if stiff else val("k_e", e.name) + val("c_e", e.name)
            else:
                acts = dof == "yaw"
                force = 1.0 if e.kind == "centre_plate" else val("k_e_yaw", e.name) + (
                    0 if stiff else val("c_e_yaw", e.name))
            if acts and force > 0:
                return True
        return False

    for j in range(len(spec.trucks)):
        f = f"f{j + 1}"
        lateral = spec.carbody_free and "lateral" in spec.carbody_dofs
        if lateral and val("k_sy", f) == 0 and val("c_sy", f) == 0 and not held(f, "lateral"):
            raise _err(src, f"values.k_sy@{f}", "truck frame and carbody are not connected laterally (k_sy = c_sy = "
                                                 "0): the carbody has no restoring connection")
        if spec.bolster and val("k_spsi", f) == 0 and not held(f"b{j + 1}", "yaw", stiff=True):
            # damping (c_spsi) and the centre plate's friction (T_0, C_0) act on the yaw rate: the yaw angle itself
            # would be free (a zero eigenvalue, singular equilibrium)
            raise _err(src, f"values.k_spsi@{f}", "the bolster's yaw has no stiffness (k_spsi = 0 N m/rad and no yaw "
                                                   "spring element): its yaw angle is free (singular equilibrium)")
    unheld = all(val("k_sy", f"f{j + 1}") == 0 for j in range(len(spec.trucks))) and not held("c", "lateral", True)
    if spec.carbody_free and "lateral" in spec.carbody_dofs and unheld:
        raise _err(src, "values.k_sy", "k_sy = 0 on every truck: the free carbody has no lateral stiffness "
                                       "(singular equilibrium)")


def spec_hash_blob(spec: VehicleSpec) -> bytes:
    """What of a spec enters the model's source hash: its resolved content (and the content of the profile files
    and contact-geometry code a tabulated profile is built from), not where the files live."""
    blob = {"text": spec.text_sha256, "values": spec.values}

    if spec.contact_pair is not None:
        blob["contact"] = source_digest(spec.contact_pair, spec.folder)
    if spec.spatial is not None:
        blob["contact_table"] = spec.spatial.table_sha256
    for w, _, pair in spec.wheelset_profiles:
        if pair is not None:
            blob[f"contact@{w}"] = source_digest(pair, spec.folder)
    return json.dumps(blob, sort_keys=True).encode()
