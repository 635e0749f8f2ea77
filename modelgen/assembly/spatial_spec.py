"""The spec of a three-dimensional vehicle (``layout = "spatial"``, docs/spec.md): its bodies with their freedoms
and centres of mass, its suspension elements between attachment points, and the contact table its wheelsets run
on.  Every error names the file and the key and is raised before anything is derived.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from pathlib import Path

from railhunt.modelgen import registry
from railhunt.modelgen.physics import elements
from railhunt.solvers.wheelrail import contact_table

#: the freedoms each kind of body may have: y lateral, z vertical, phi roll, chi pitch, psi yaw; beta the
#: perturbation of a wheelset's spin (its pitch is the spin)
FREEDOMS = {"carbody": ("y", "z", "phi", "chi", "psi"), "truck_frame": ("y", "z", "phi", "chi", "psi"),
            "wheelset": ("y", "z", "phi", "psi", "beta")}
#: what a wheelset's contact needs: its normal forces follow its bounce and roll
WHEELSET_NEEDS = ("y", "z", "phi", "psi")
#: each kind's mass and inertias (registry names): m, I_x (roll), I_y (pitch or spin), I_z (yaw)
MASS_PARAMETERS = {"carbody": ("m_c", "I_cx", "I_cy", "I_cz"), "truck_frame": ("m_f", "I_fx", "I_fy", "I_fz"),
                   "wheelset": ("m_w", "I_wx", "I_wy", "I_wz")}
BODY_KEYS = ("name", "kind", "freedoms", "at", "truck")
KEYS = ("name", "description", "extends", "layout", "options", "derivation", "values", "bodies", "elements",
        "contact_table")
ELEMENT_KEYS = ("name", "kind", "between", "at", "axis", "k", "c", "clearance", "mirror")
SPATIAL_KINDS = ("spring_damper", "bump_stop", elements.SERIES)
#: what an element's name may be (planar and spatial specs)
ELEMENT_NAME = r"[a-z][a-z0-9_]{0,30}"
MAX_BODIES = 40


class SpatialSpecError(ValueError):
    """A spatial spec that cannot be generated (the message names the file and the key)."""


def _err(src: str, key: str, why: str) -> SpatialSpecError:
    return SpatialSpecError(f"{src}: {key}: {why}")


@dataclass(frozen=True)
class SpatialBody:
    name: str
    kind: str
    freedoms: tuple[str, ...]
    at: tuple[float, float, float]   # m, centre of mass in the track frame (x forward, y left, z up)
    truck: str | None = None         # a wheelset: the frame it is suspended from


@dataclass(frozen=True)
class SpatialSpec:
    bodies: tuple[SpatialBody, ...]
    elements: tuple[elements.Element, ...]
    table: str          # the contact table's file
    table_sha256: str

    def body(self, name: str) -> SpatialBody:
        return next(b for b in self.bodies if b.name == name)

    def wheelsets(self) -> list[SpatialBody]:
        return [b for b in self.bodies if b.kind == "wheelset"]


def checked_entry(src: str, key: str, entry, keys, pattern: str, needs: str, err=None) -> tuple[str, str]:
    """(name, its key ``<table>.<name>``) of one ``[[bodies]]`` or ``[[elements]]`` entry ``entry`` (at ``key``,
    ``bodies[3]``): a table of the known ``keys`` whose name matches ``pattern`` (``needs`` says what the table
    needs, for the message).  ``err(src, key, why)`` makes the error (the spec loader's own, or this module's)."""
    err = err or _err
    if not isinstance(entry, dict):
        raise err(src, key, f"must be a table with {needs}, got {entry!r}")
    for k in entry:
        if k not in keys:
            raise err(src, f"{key}.{k}", f"unknown key (known: {', '.join(keys)})")
    name = entry.get("name")
    if not isinstance(name, str) or not re.fullmatch(pattern, name):
        what = "lower-case letters, digits and _" if "_" in pattern else "lower-case letters and digits"
        raise err(src, f"{key}.name", f"missing or not {what}: {name!r}")
    return name, f"{key.partition('[')[0]}.{name}"


def number(src: str, key: str, v, err=None) -> float:
    """A spec's number at ``key`` as a float: finite, not a boolean (``err`` makes the error, as in
    ``checked_entry``)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) or v != v or abs(v) == float("inf"):
        raise (err or _err)(src, key, f"must be a number (SI units, finite), got {v!r}")
    return float(v)


def _point(src: str, key: str, v) -> tuple[float, float, float]:
    if not (isinstance(v, list) and len(v) == 3):
        raise _err(src, key, f"must be a point [x, y, z] (m), got {v!r}")
    return tuple(number(src, key, c) for c in v)


def _bodies(src: str, raw) -> tuple[SpatialBody, ...]:
    if not isinstance(raw, list) or not raw:
        raise _err(src, "bodies", "missing or empty: give [[bodies]] tables with name, kind, freedoms and at")
    if len(raw) > MAX_BODIES:
        raise _err(src, "bodies", f"{len(raw)} bodies; at most {MAX_BODIES}")
    out: list[SpatialBody] = []
    for i, b in enumerate(raw):
        name, key = checked_entry(src, f"bodies[{i}]", b, BODY_KEYS, r"[a-z][a-z0-9]{0,15}",
                                  "name, kind, freedoms and at")
        if any(o.name == name for o in out):
            raise _err(src, f"{key}.name", "two bodies with this name")
        kind = b.get("kind")
        if kind not in FREEDOMS:
            raise _err(src, f"{key}.kind", f"{kind!r}: choose one of {', '.join(FREEDOMS)}")
        free = b.get("freedoms")
        if not isinstance(free, list) or not free or len(set(free)) != len(free):
            raise _err(src, f"{key}.freedoms", f"must be a non-empty list of distinct freedoms from "
                                               f"{', '.join(FREEDOMS[kind])}, got {free!r}")
        bad = [f for f in free if f not in FREEDOMS[kind]]
        if bad:
            raise _err(src, f"{key}.freedoms", f"a {kind} cannot have {', '.join(map(repr, bad))} (its freedoms: "
                                               f"{', '.join(FREEDOMS[kind])})")
        if kind == "wheelset" and not set(WHEELSET_NEEDS) <= set(free):
            raise _err(src, f"{key}.freedoms", f"a wheelset needs {', '.join(WHEELSET_NEEDS)}: its contact "
                                               f"computes the normal forces from its bounce and roll")
        if "at" not in b:
            raise _err(src, f"{key}.at", "missing: the centre of mass [x, y, z] (m, track frame)")
        at = _point(src, f"{key}.at", b["at"])
        truck = b.get("truck")
        if kind == "wheelset":
            if not isinstance(truck, str):
                raise _err(src, f"{key}.truck", "missing: the truck frame (or carbody, or \"ground\") the "
                                                "wheelset is suspended from")
        elif truck is not None:
            raise _err(src, f"{key}.truck", "only a wheelset names the body it is suspended from")
        out.append(SpatialBody(name, kind, tuple(f for f in FREEDOMS[kind] if f in free), at, truck))
    names = {b.name for b in out if b.kind != "wheelset"} | {"ground"}
    for b in out:
        if b.truck is not None and b.truck not in names:
            raise _err(src, f"bodies.{b.name}.truck", f"{b.truck!r} is not a truck frame or carbody of this vehicle "
                                                      f"(nor \"ground\"): {', '.join(sorted(names))}")
    if not any(b.kind == "wheelset" for b in out):
        raise _err(src, "bodies", "no wheelset: a vehicle runs on at least one")
    return tuple(out)


def _parameter(src: str, key: str, base: str, v, name: str, values: dict) -> str:
    """The parameter of an element's ``k``/``c``/``clearance``: a number gives the element its own (``k_e@name``),
    a string names a shared registry parameter (``"k_sy"``) whose value comes from [values] or the registry."""
    if isinstance(v, str):
        try:
            p = registry.get(v)
        except KeyError as e:
            raise _err(src, key, str(e).strip('"')) from None
        if p.unit != registry.get(base).unit:
            raise _err(src, key, f"{v} is in {p.unit}, this key takes {registry.get(base).unit}")
        return v
    val = number(src, key, v)
    try:
        values[registry.scoped(base, name)] = registry.get(base).check(val)
    except ValueError as e:
        raise _err(src, key, str(e)) from None
    return registry.scoped(base, name)


def _elements(src: str, raw, bodies: tuple[SpatialBody, ...], values: dict) -> tuple[elements.Element, ...]:
    if not isinstance(raw, list):
        raise _err(src, "elements", "must be a list of [[elements]] tables")
    by_name = {b.name: b for b in bodies}
    out: list[elements.Element] = []
    for i, e in enumerate(raw):
        name, key = checked_entry(src, f"elements[{i}]", e, ELEMENT_KEYS, ELEMENT_NAME, "name, kind, between and at")
        kind = e.get("kind", "spring_damper")
        if kind not in SPATIAL_KINDS:
            raise _err(src, f"{key}.kind", f"{kind!r}: choose one of {', '.join(SPATIAL_KINDS)}")
        pair = e.get("between")
        if not (isinstance(pair, list) and len(pair) == 2 and all(isinstance(b, str) for b in pair)):
            raise _err(src, f"{key}.between", f"must name two bodies (or \"ground\"), got {pair!r}")
        for b in pair:
            if b not in by_name and b != "ground":
                raise _err(src, f"{key}.between", f"unknown body {b!r} (bodies: {', '.join(by_name)}, ground)")
        if pair[0] == pair[1]:
            raise _err(src, f"{key}.between", f"connects {pair[0]!r} to itself")
        at = e.get("at")
        if not (isinstance(at, list) and len(at) == 2):
            raise _err(src, f"{key}.at", f"must be two points [[x, y, z], [x, y, z]] (m, relative to each body's "
                                         f"centre of mass, in its frame), got {at!r}")
        points = tuple(_point(src, f"{key}.at", r) for r in at)
        axis = e.get("axis")
        if axis not in elements.AXES:
            raise _err(src, f"{key}.axis", f"{axis!r}: choose x (longitudinal), y (lateral) or z (vertical)")
        moves = {"x": ("chi", "psi"), "y": ("y", "phi", "psi"), "z": ("z", "phi", "chi")}[axis]
        if not any(f in by_name[b].freedoms for b in pair if b != "ground" for f in moves):
            raise _err(src, f"{key}.axis", f"an element along {axis} between {pair[0]} and {pair[1]} moves no freedom "
                                           f"of theirs (along {axis} a body needs one of {', '.join(moves)})")
        params = {}
        takes = {"spring_damper": ("k", "c"), "bump_stop": ("k", "clearance"), elements.SERIES: ("k", "c")}[kind]
        for k in ("k", "c", "clearance"):
            if k in e and k not in takes:
                raise _err(src, f"{key}.{k}", f"a {kind} takes {', '.join(takes)}")
        for k in takes:
            if k in e:
                base = {"k": "k_e", "c": "c_e", "clearance": "d_e"}[k]
                params[base] = _parameter(src, f"{key}.{k}", base, e[k], name, values)
        if not any(b in params for b in ("k_e", "c_e")):
            raise _err(src, key, "does nothing: give k (N/m) or c (N s/m), a number or a parameter name")
        if kind == elements.SERIES and len(params) < 2:
            raise _err(src, key, "a series spring-damper needs both k (N/m, its end stiffness) and c (N s/m)")
        if kind == "bump_stop" and "d_e" not in params:
            raise _err(src, key, "a bump stop needs its clearance (m) besides k (N/m)")
        mirror = e.get("mirror", False)
        if not isinstance(mirror, bool):
            raise _err(src, f"{key}.mirror", f"must be true or false, got {mirror!r}")
        names = tuple(sorted(params.items()))
        variants = [(name, points)]
        if mirror:
            variants = [(f"{name}_l", points), (f"{name}_r", tuple((x, -y, z) for x, y, z in points))]
        for n, pts in variants:
            if any(o.name == n for o in out):
                raise _err(src, f"{key}.name", f"two elements named {n!r}")
            out.append(elements.Element(n, kind, (pair[0], pair[1]), pts, axis, names))
    return tuple(out)


def _table(src: str, raw, folder: Path) -> tuple[str, str]:
    if not isinstance(raw, str):
        raise _err(src, "contact_table", "missing: the wheel/rail contact table the wheelsets run on (a file "
                                         "relative to the spec, or a shipped table's name)")
    path = folder / raw
    if not path.is_file():
        path = contact_table.SHIPPED / raw
    if not path.is_file():
        raise _err(src, "contact_table", f"no file {raw!r} beside the spec or among the shipped tables "
                                         f"({', '.join(p.name for p in sorted(contact_table.SHIPPED.glob('*.dat')))})")
    try:
        contact_table.read(path)
    except contact_table.ContactTableError as e:
        raise _err(src, "contact_table", str(e)) from None
    return str(path), hashlib.sha256(path.read_bytes()).hexdigest()


def load_spatial(src: str, data: dict, folder: Path, values: dict) -> SpatialSpec:
    """The bodies, elements and contact table of a spatial spec's table ``data`` (its ``[values]`` already
    checked into ``values``; the elements' own parameters are added to it)."""
    for k in data:
        if k not in KEYS:
            raise _err(src, k, f"not a key of a spatial spec (known: {', '.join(KEYS)})")
    bodies = _bodies(src, data.get("bodies"))
    els = _elements(src, data.get("elements", []), bodies, values)
    table, digest = _table(src, data.get("contact_table"), folder)
    return SpatialSpec(bodies, els, table, digest)
