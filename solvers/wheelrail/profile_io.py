"""Wheel and rail profile files: reading, orientation and checks.

Every profile is returned in one convention, whatever its file's (docs/profiles.md):

* lateral coordinate ``y`` in m, positive towards the **field side** (away from the track centre), so a wheel's
  flange and a rail's gauge face are at negative y; the points are ordered by increasing y;
* vertical coordinate ``z`` in m, positive **up**; a wheel's z is relative to its taping line (z = 0 at y = 0,
  the rolling radius is r0 - z), a rail's as in its file.

Formats:

* SIMPACK ``.prw`` (wheel) / ``.prr`` (rail): the header's ``mirror.y``, ``mirror.z``, ``shift.y``, ``shift.z`` and
  ``units.len.f`` are applied as SIMPACK documents them; SIMPACK's z points down.  With ``mirror.y`` applied, the
  Manchester benchmark's wheel and rail both have their flange / gauge face at negative y (checked by the rail's
  1:40 cant), which is railhunt's convention.
* MiniProf ``.ban`` (rail): ``X`` positive towards the gauge face, ``Y`` down, mm (the benchmark's ``.ban`` and ``.prr``
  of UIC60 describe the same rail in these two conventions).
* Plain text (any other suffix): two columns y z, whitespace or comma separated, ``#`` or ``!`` comments, in
  railhunt's convention (the EN 15302 reference files' own); the unit from a header line ``# unit: mm`` or given by
  the caller.
"""

from __future__ import annotations

import math
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

#: Folder of the shipped profiles and their catalogue.
SHIPPED = Path(__file__).resolve().parent / "profiles"
UNITS = {"m": 1.0, "mm": 1e-3}
#: A real profile turns gradually; a sharper turn between two consecutive segments is a spike (degrees).
MAX_TURN_DEG = 45.0
#: Largest gap between consecutive points (m); coarser data cannot resolve a contact point.
MAX_GAP_M = 5e-3
MIN_POINTS = 20
#: Plausible lateral extent of a profile (m): a narrow rail head to a wide wheel.
SPAN_M = (0.03, 0.25)


class ProfileError(ValueError):
    """A profile file that cannot be used; the message names the file and what is wrong."""


@dataclass(frozen=True)
class Profile:
    """A wheel or rail profile in railhunt's convention (module docstring): y, z in m."""

    name: str
    kind: str
    y: np.ndarray
    z: np.ndarray
    source: str
    #: rail: inclination (tan) already built into the coordinates
    inclination: float = 0.0
    #: rail: "first" if the first point is the file's gauge point, else "" (gauge measured below the top)
    gauge_point: str = ""
    notes: tuple[str, ...] = field(default=())

    @property
    def points(self) -> np.ndarray:
        return np.column_stack([self.y, self.z])


# -- catalogue -----------------------------------------------------------------------------------------------

def catalogue() -> dict[str, dict]:
    """The shipped profiles by name (``catalogue.toml``)."""
    with open(SHIPPED / "catalogue.toml", "rb") as f:
        return tomllib.load(f)


def load(name_or_path: str | Path, kind: str, unit: str | None = None) -> Profile:
    """A shipped profile by name (``S1002``) or a file; ``kind`` is "wheel" or "rail"; ``unit`` ("mm" or "m") for
    plain-text files without a unit header."""
    cat = catalogue()
    key = str(name_or_path)
    if key in cat:
        entry = cat[key]
        if entry["kind"] != kind:
            raise ProfileError(f"{key} is a shipped {entry['kind']} profile, not a {kind} profile")
        return read(SHIPPED / entry["file"], kind, unit=entry.get("unit", unit), name=key,
                    inclination=float(entry.get("inclination", 0.0)), gauge_point=entry.get("gauge_point", ""))
    path = Path(name_or_path)
    if path.is_dir():
        raise ProfileError(f"{key}: is a folder, not a profile file")
    if not path.is_file():
        names = ", ".join(k for k, v in cat.items() if v["kind"] == kind)
        raise ProfileError(f"{key}: no such file, and not a shipped {kind} profile ({names})")
    return read(path, kind, unit=unit)


# -- formats ---------------------------------------------------------------------------------------------------

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?"


#: a line of numbers written with decimal commas ("12,5  -3,25" or "12,5;-3,25"), as spreadsheets in much of
#: Europe export them
_DECIMAL_COMMA = re.compile(r"\s*[-+]?\d+,\d+(?:[eE][-+]?\d+)?(?:(?:\s+|\s*;\s*)[-+]?\d+,\d+(?:[eE][-+]?\d+)?)+\s*")


def _floats(line: str) -> list[float] | None:
    if _DECIMAL_COMMA.fullmatch(line):
        line = line.replace(",", ".")
    parts = re.split(r"[\s,;]+", line.strip())
    try:
        return [float(p.replace("D", "e").replace("d", "e")) for p in parts if p]
    except ValueError:
        return None


def _simpack(path: Path, text: str) -> tuple[np.ndarray, dict, list[str]]:
    head, sep, rest = text.partition("point.begin")
    if not sep or "point.end" not in rest:
        raise ProfileError(f"{path}: SIMPACK profile without a point.begin ... point.end block")
    body = rest.partition("point.end")[0]
    keys: dict[str, str] = {}
    for line in head.splitlines():
        line = line.split("!", 1)[0].strip()
        if "=" in line:
            k, v = (s.strip() for s in line.split("=", 1))
            keys[k] = v.strip("'\"")
    rows = []
    for no, line in enumerate(body.splitlines(), 1):
        line = line.split("!", 1)[0].strip()
        if not line:
            continue
        vals = _floats(line)
        if vals is None or len(vals) < 2:
            raise ProfileError(f"{path}: point line {no} of the point block is not 'y z [weight]': {line!r}")
        rows.append(vals[:2])
    pts = np.array(rows, dtype=float).reshape(-1, 2)
    notes = []

    def num(k, default):
        try:
            return float(keys.get(k, default))
        except ValueError:
            raise ProfileError(f"{path}: header key {k} = {keys[k]!r} is not a number") from None

    factor = num("units.len.f", 1.0)  # user length units per metre
    if factor <= 0:
        raise ProfileError(f"{path}: header key units.len.f = {factor:g} must be positive (length units per m)")
    if num("rotate", 0.0) != 0.0:
        raise ProfileError(f"{path}: header key rotate = {keys['rotate']} is not supported (give 0 and incline "
                           f"the rail with --inclination)")
    for k in ("mirror.y", "mirror.z"):
        if num(k, 0) not in (0.0, 1.0):
            raise ProfileError(f"{path}: header key {k} = {keys[k]} must be 0 or 1 (no mirror, mirror)")
    pts = pts + [num("shift.y", 0.0), num("shift.z", 0.0)]
    if num("mirror.y", 0) >= 1:
        pts[:, 0] = -pts[:, 0]
        notes.append("mirrored in y (header mirror.y)")
    if num("mirror.z", 0) >= 1:
        pts[:, 1] = -pts[:, 1]
        notes.append("mirrored in z (header mirror.z)")
    pts[:, 1] = -pts[:, 1]  # SIMPACK z points down
    notes.append(f"SIMPACK z down -> up; {factor:g} length units per m")
    return pts / factor, keys, notes


def _miniprof(path: Path, text: str) -> tuple[np.ndarray, list[str]]:
    rows = []
    for no, line in enumerate(text.splitlines(), 1):
        s = line.strip().strip('"').strip()
        if not s or "=" in s:
            continue
        vals = _floats(s)
        if vals is None or len(vals) != 2:
            raise ProfileError(f"{path}: line {no} is neither a key=value header line nor an 'X Y' point: {line!r}")
        rows.append(vals)
    pts = np.array(rows, dtype=float).reshape(-1, 2)
    pts = -pts  # MiniProf X towards the gauge face and Y down
    return pts * 1e-3, ["MiniProf X towards the gauge face -> y towards the field; Y down -> z up; mm"]


def _plain(path: Path, text: str, unit: str | None) -> tuple[np.ndarray, list[str]]:
    rows = []
    header_unit = None
    for no, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if not s:
            continue
        if s[0] in "#!%":
            m = re.search(r"unit\w*\s*[:=]\s*(mm|m)\b", s, re.I)
            if m:
                header_unit = m.group(1).lower()
            continue
        vals = _floats(s)
        if vals is None or len(vals) < 2:
            if not rows:  # a column-name header line
                m = re.search(r"\[(mm|m)\]", s)
                header_unit = header_unit or (m.group(1) if m else None)
                continue
            raise ProfileError(f"{path}: line {no} is not two numbers 'y z': {line!r}")
        rows.append(vals[:2])
    if not rows:
        raise ProfileError(f"{path}: no points found (expected lines of two numbers 'y z', the unit in a header "
                           f"line '# unit: mm')")
    if unit and header_unit and unit != header_unit:
        raise ProfileError(f"{path}: the header says the unit is {header_unit} but {unit} was given")
    u = unit or header_unit
    if u is None:
        raise ProfileError(f"{path}: the length unit is not stated; give it (--wheel-unit / --rail-unit mm or m) "
                           f"or add a header line '# unit: mm'")
    if u not in UNITS:
        raise ProfileError(f"{path}: unknown length unit {u!r}; use mm or m")
    return np.array(rows, dtype=float).reshape(-1, 2) * UNITS[u], [f"plain y z columns in {u}"]


def read(path: str | Path, kind: str, unit: str | None = None, name: str | None = None,
         inclination: float = 0.0, gauge_point: str = "") -> Profile:
    """Read and check one profile file (module docstring for the formats); raises ProfileError."""
    if kind not in ("wheel", "rail"):
        raise ValueError(f"profile kind must be 'wheel' or 'rail', not {kind!r}")
    path = Path(path)
    if path.is_dir():
        raise ProfileError(f"{path}: is a folder, not a profile file")
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise ProfileError(f"{path}: cannot read ({e.strerror})") from None
    try:
        if b"\x00" in raw:
            raise UnicodeDecodeError("utf-8", raw, raw.index(b"\x00"), raw.index(b"\x00") + 1, "NUL byte")
        text = raw.decode("utf-8-sig")  # a byte-order mark is no part of the first line
    except UnicodeDecodeError as e:
        raise ProfileError(f"{path}: not a text profile (byte {e.start} is not UTF-8 text); railhunt reads SIMPACK "
                           f".prw/.prr, MiniProf .ban and plain 'y z' text") from None
    suffix = path.suffix.lower()
    if suffix in (".prw", ".prr"):
        pts, keys, notes = _simpack(path, text)
        m = re.search(r"header\.begin(.*?)header\.end", text, re.S)
        tm = re.search(r"^\s*type\s*=\s*(\d)", m.group(1), re.M) if m else None
        file_kind = {"0": "rail", "1": "wheel"}.get(tm.group(1) if tm else "")
        if file_kind and file_kind != kind:
            raise ProfileError(f"{path}: the header says type = {tm.group(1)} ({file_kind} profile); a {kind} "
                               f"profile was asked for")
    elif suffix == ".ban":
        if kind != "rail":
            raise ProfileError(f"{path}: a MiniProf .ban file is a rail profile; a {kind} profile was asked for")
        pts, notes = _miniprof(path, text)
    else:
        pts, notes = _plain(path, text, unit)
    pts, more = _orient(path, pts, kind)
    return Profile(name or path.stem, kind, pts[:, 0].copy(), pts[:, 1].copy(), str(path), inclination,
                   gauge_point, tuple(notes + more))


def _orient(path: Path, pts: np.ndarray, kind: str) -> tuple[np.ndarray, list[str]]:
    """Check the points and order them by increasing y; a wheel's z is shifted to zero at its taping line."""
    notes: list[str] = []
    if len(pts) < MIN_POINTS:
        raise ProfileError(f"{path}: {len(pts)} points; a profile needs at least {MIN_POINTS}")
    bad = ~np.isfinite(pts).all(axis=1)
    if bad.any():
        raise ProfileError(f"{path}: point {int(np.argmax(bad)) + 1} is not a finite number")
    if pts[-1, 0] < pts[0, 0]:
        pts = pts[::-1]
        notes.append("point order reversed to increasing y")
    dy = np.diff(pts[:, 0])
    if (dy <= 0).any():
        i = int(np.argmax(dy <= 0))
        raise ProfileError(f"{path}: the lateral coordinate is not strictly monotone at points {i + 1}-{i + 2} "
                           f"(y = {pts[i, 0] * 1e3:.4f}, {pts[i + 1, 0] * 1e3:.4f} mm); a profile must be a "
                           f"single-valued function of y, without repeated points")
    span = pts[-1, 0] - pts[0, 0]
    if not SPAN_M[0] <= span <= SPAN_M[1]:
        hint = " (is the unit mm rather than m, or m rather than mm?)"
        raise ProfileError(f"{path}: lateral extent {span * 1e3:.4g} mm is implausible for a {kind} profile; "
                           f"allowed {SPAN_M[0] * 1e3:g}-{SPAN_M[1] * 1e3:g} mm{hint}")
    seg = np.diff(pts, axis=0)
    length = np.hypot(seg[:, 0], seg[:, 1])
    if length.max() > MAX_GAP_M:
        i = int(np.argmax(length))
        raise ProfileError(f"{path}: a gap of {length[i] * 1e3:.3g} mm between points {i + 1} and {i + 2}; at "
                           f"most {MAX_GAP_M * 1e3:g} mm is allowed (a contact point there would be guessed)")
    ang = np.arctan2(seg[:, 1], seg[:, 0])
    turn = np.degrees(np.abs(np.angle(np.exp(1j * np.diff(ang)))))
    if turn.size and turn.max() > MAX_TURN_DEG:
        i = int(np.argmax(turn)) + 1
        raise ProfileError(f"{path}: spike at point {i + 1} (y = {pts[i, 0] * 1e3:.3f} mm, z = "
                           f"{pts[i, 1] * 1e3:.3f} mm): the profile turns by {turn.max():.0f} degrees there; at "
                           f"most {MAX_TURN_DEG:g} degrees between consecutive segments is allowed")
    z = pts[:, 1]
    inner = slice(1, -1)
    if kind == "wheel":
        tip = int(np.argmin(z))
        top = int(np.argmax(z[inner])) + 1
        if z[top] - max(z[0], z[-1]) > 5e-3 and not (z[tip] < min(z[0], z[-1]) - 5e-3):
            raise ProfileError(f"{path}: the flange points up; railhunt expects z positive up (a wheel's flange tip "
                               f"is its lowest point)")
        if not z[tip] < min(z[0], z[-1]) - 5e-3:
            raise ProfileError(f"{path}: no flange found (no point 5 mm below both ends); is this a wheel profile?")
        if pts[tip, 0] > 0:
            raise ProfileError(f"{path}: the flange is at positive y ({pts[tip, 0] * 1e3:.1f} mm); railhunt expects "
                               f"y positive towards the field side with the taping line at y = 0 (mirror the file)")
        if not pts[0, 0] < 0.0 < pts[-1, 0]:
            raise ProfileError(f"{path}: the taping line y = 0 is outside the profile ({pts[0, 0] * 1e3:.1f} to "
                               f"{pts[-1, 0] * 1e3:.1f} mm); wheel profiles are given relative to the taping line")
        z0 = float(np.interp(0.0, pts[:, 0], z))
        if abs(z0) > 1e-6:
            notes.append(f"z shifted by {-z0 * 1e3:.4g} mm to zero at the taping line")
        pts = np.column_stack([pts[:, 0], z - z0])
    else:
        top = int(np.argmax(z))
        if not (z[top] > z[0] + 5e-3 and z[top] > z[-1] + 5e-3):
            if np.argmin(z) not in (0, len(z) - 1):
                raise ProfileError(f"{path}: the rail head points down; railhunt expects z positive up")
            raise ProfileError(f"{path}: no rail head found (the highest point is not 5 mm above both ends)")
    return pts, notes


def parse_inclination(text: str) -> float:
    """A rail inclination: '1:40', '1/40' or a tangent such as 0.025 (0 for upright rails), tan 0 to 0.1."""
    t = str(text).strip()
    try:
        if ":" in t or "/" in t:
            a, b = (float(s) for s in t.replace("/", ":").split(":"))
            v = a / b
        else:
            v = float(t)
    except (ValueError, ZeroDivisionError):
        raise ValueError(f"{text!r} is not an inclination; give 1:40, 1:20, 0.025 or 0") from None
    if not (math.isfinite(v) and 0.0 <= v <= 0.1):
        raise ValueError(f"{text} is out of range; allowed tan 0 to 0.1 (upright to 1:10)")
    return v


def describe(p: Profile) -> str:
    """One line: what was read."""
    return (f"{p.kind} {p.name}: {len(p.y)} points, y {p.y[0] * 1e3:.1f} to {p.y[-1] * 1e3:.1f} mm"
            + (f", built-in inclination 1:{1 / p.inclination:.0f}" if p.inclination else "")
            + (f" ({'; '.join(p.notes)})" if p.notes else ""))


def resample(p: Profile, spacing_m: float) -> Profile:
    """The same profile through its points, at a uniform arc-length spacing (m); for resolution studies."""

    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(p.y), np.diff(p.z)))])
    n = max(int(math.ceil(s[-1] / spacing_m)), 2)
    t = np.linspace(0.0, s[-1], n + 1)
    y = CubicSpline(s, p.y)(t)
    z = CubicSpline(s, p.z)(t)
    return Profile(p.name, p.kind, y, z, p.source, p.inclination, p.gauge_point,
                   p.notes + (f"resampled at {spacing_m * 1e3:g} mm",))
