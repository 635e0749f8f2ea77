"""A route: the design track's curvature and cant along the distance s, with speed limits.

Two file formats (docs/track.md):

* TOML, a list of ``[[segment]]`` tables in running order: ``type = "tangent"`` (length_m), ``"curve"``
  (length_m, radius_m, cant_mm, direction "left" or "right") and ``"transition"`` (length_m: curvature and
  cant ramp linearly from the segment before to the one after, the usual clothoid with a linear cant ramp);
  each may give ``speed_limit_kmh``.  Top level: ``rail_spacing_m`` (distance of the rails' contact points,
  default 1.5 m), for the cant angle phi_t = cant / spacing.
* CSV with a header naming each column and its unit: ``s_m``, ``curvature_1/m``, ``cant_mm`` (or ``cant_m``),
  and optionally ``speed_limit_kmh`` (or ``speed_limit_m/s``); values between rows are interpolated linearly.

Sign conventions as in ``modelgen/physics/track.py``: a curve to the left has positive curvature and the cant raises
its outer (right) rail, so cant angle and curvature have the same sign in a curve.  Every error is one line
naming the file, the key or row, its unit and the allowed range.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from railhunt.solvers.runtime.structure import MIN_RADIUS_M

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

#: Largest cant accepted (mm); EN 13803 allows up to 180-200 mm on passenger lines.
MAX_CANT_MM = 250.0
SEGMENT_TYPES = ("tangent", "curve", "transition")


@dataclass(frozen=True)
class Route:
    """Curvature (1/m), cant angle (rad) and speed limit (m/s, inf when none) at the points ``s`` (m),
    linearly interpolated between them."""

    s: np.ndarray
    curvature: np.ndarray
    cant: np.ndarray
    speed_limit: np.ndarray
    rail_spacing_m: float = 1.5
    source: str = ""

    @property
    def length_m(self) -> float:
        return float(self.s[-1] - self.s[0])

    def at(self, s) -> tuple[np.ndarray, np.ndarray]:
        """(curvature 1/m, cant angle rad) at the distances ``s`` (m); constant beyond the ends."""
        return np.interp(s, self.s, self.curvature), np.interp(s, self.s, self.cant)

    def speed_limit_at(self, s) -> np.ndarray:
        return np.interp(s, self.s, self.speed_limit)

    def check_speed(self, speed: float) -> None:
        """Refuse a speed (m/s) above the route's lowest speed limit."""
        lim = float(np.min(self.speed_limit))
        if speed > lim + 1e-9:
            raise ValueError(f"--speed {speed:g} m/s exceeds the speed limit {lim:g} m/s "
                             f"({lim * 3.6:g} km/h) of route {self.source}")

    def cant_deficiency_mm(self, speed: float) -> np.ndarray:
        """Cant deficiency (mm) at speed (m/s) at the route points: spacing * V^2/(g R) - cant."""
        return 1e3 * self.rail_spacing_m * (speed ** 2 * np.abs(self.curvature) / 9.81 - np.abs(self.cant))


def tangent(length_m: float, speed_limit: float = math.inf) -> Route:
    """A perfect tangent track of ``length_m`` (m)."""
    if not length_m > 0:
        raise ValueError(f"--length must be positive (m), got {length_m:g}")
    return Route(np.array([0.0, length_m]), np.zeros(2), np.zeros(2), np.full(2, speed_limit), source="tangent")


def _num(where: str, table: dict, key: str, unit: str, lo: float, hi: float, default=None, open_lo=False) -> float:
    if key not in table:
        if default is not None:
            return default
        raise ValueError(f"{where}: missing {key} ({unit})")
    v = table[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ValueError(f"{where}: {key} must be a number in {unit}, got {v!r}")
    if (v <= lo if open_lo else v < lo) or v > hi:
        raise ValueError(f"{where}: {key} = {v:g} {unit} is out of range; allowed {'(' if open_lo else '['}{lo:g}, "
                         f"{hi:g}] {unit}")
    return float(v)


def _from_toml(path: Path) -> Route:
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"route {path}: not valid TOML ({e})") from None
    known = {"segment", "rail_spacing_m", "description"}
    extra = sorted(set(data) - known)
    if extra:
        raise ValueError(f"route {path}: unknown key {extra[0]!r} (known: {', '.join(sorted(known))})")
    spacing = _num(f"route {path}", data, "rail_spacing_m", "m", 0.5, 2.5, default=1.5)
    segs = data.get("segment")
    if not isinstance(segs, list) or not segs:
        raise ValueError(f"route {path}: no [[segment]] tables (tangent, curve, transition)")
    # the curvature, cant and limit each segment holds (a transition's come from its neighbours)
    levels = []
    for k, seg in enumerate(segs):
        where = f"route {path}, segment {k + 1}"
        typ = seg.get("type")
        if typ not in SEGMENT_TYPES:
            raise ValueError(f"{where}: type must be one of {', '.join(SEGMENT_TYPES)}, got {typ!r}")
        allowed = {"type", "length_m", "speed_limit_kmh"} | ({"radius_m", "cant_mm", "direction"} if typ == "curve"
                                                             else set())
        bad = sorted(set(seg) - allowed)
        if bad:
            raise ValueError(f"{where}: key {bad[0]!r} does not belong to a {typ} segment "
                             f"(allowed: {', '.join(sorted(allowed))})")
        length = _num(where, seg, "length_m", "m", 0.0, 1e6, open_lo=True)
        limit = _num(where, seg, "speed_limit_kmh", "km/h", 0.0, 1000.0, default=math.inf, open_lo=True) / 3.6
        kappa = cant = 0.0
        if typ == "curve":
            radius = _num(where, seg, "radius_m", "m", MIN_RADIUS_M, 1e6)
            cant_mm = _num(where, seg, "cant_mm", "mm", 0.0, MAX_CANT_MM, default=0.0)
            direction = seg.get("direction", "left")
            if direction not in ("left", "right"):
                raise ValueError(f"{where}: direction must be 'left' or 'right', got {direction!r}")
            sign = 1.0 if direction == "left" else -1.0
            kappa, cant = sign / radius, sign * cant_mm * 1e-3 / spacing
        levels.append((typ, length, kappa, cant, limit))
    for k, (typ, *_rest) in enumerate(levels):
        if typ == "transition" and (k == 0 or k == len(levels) - 1 or "transition" in (levels[k - 1][0],
                                                                                        levels[k + 1][0])):
            raise ValueError(f"route {path}, segment {k + 1}: a transition needs a tangent or curve on both sides")
    s, kap, cnt, lim = [0.0], [], [], []
    pos = 0.0
    for k, (typ, length, kappa, cant, limit) in enumerate(levels):
        if typ == "transition":
            a, b = levels[k - 1], levels[k + 1]
            start, end = (a[2], a[3]), (b[2], b[3])
        else:
            start = end = (kappa, cant)
        if k == 0:
            kap.append(start[0])
            cnt.append(start[1])
            lim.append(limit)
        else:  # the segment's start replaces the previous end at the same s (a step only between tangent/curve)
            s.append(pos)
            kap.append(start[0])
            cnt.append(start[1])
            lim.append(limit)
        pos += length
        s.append(pos)
        kap.append(end[0])
        cnt.append(end[1])
        lim.append(limit)
    s = np.array(s)
    # a jump of curvature between touching segments sits on two equal s values: keep it a steep ramp of 1 mm
    for k in range(1, len(s)):
        if s[k] <= s[k - 1]:
            s[k] = s[k - 1] + 1e-3
    return Route(s, np.array(kap), np.array(cnt), np.array(lim), spacing, str(path))


#: CSV column name -> (quantity, factor to SI)
_CSV_COLUMNS = {"s_m": ("s", 1.0), "curvature_1/m": ("curvature", 1.0), "cant_mm": ("cant", 1e-3),
                "cant_m": ("cant", 1.0), "speed_limit_kmh": ("limit", 1 / 3.6), "speed_limit_km/h": ("limit", 1 / 3.6),
                "speed_limit_m/s": ("limit", 1.0)}


def _from_csv(path: Path, spacing: float = 1.5) -> Route:
    with open(path, newline="") as fh:
        rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith("#")]
    if len(rows) < 3:
        raise ValueError(f"route {path}: needs a header and at least two rows")
    header = [h.strip().lower() for h in rows[0]]
    cols = {}
    for i, h in enumerate(header):
        if h not in _CSV_COLUMNS:
            raise ValueError(f"route {path}: unknown column {h!r}; name each column with its unit: "
                             f"{', '.join(_CSV_COLUMNS)}")
        cols[_CSV_COLUMNS[h][0]] = (i, _CSV_COLUMNS[h][1], h)
    for need in ("s", "curvature"):
        if need not in cols:
            raise ValueError(f"route {path}: missing column {'s_m' if need == 's' else 'curvature_1/m'}")
    data = np.empty((len(rows) - 1, len(header)))
    for k, r in enumerate(rows[1:]):
        if len(r) != len(header):
            raise ValueError(f"route {path}, row {k + 2}: {len(r)} values for {len(header)} columns")
        try:
            data[k] = [float(v) for v in r]
        except ValueError:
            raise ValueError(f"route {path}, row {k + 2}: not numbers: {','.join(r)}") from None
    if not np.all(np.isfinite(data)):
        k = int(np.argmax(~np.all(np.isfinite(data), axis=1)))
        raise ValueError(f"route {path}, row {k + 2}: NaN or infinite value")

    def col(q, default=0.0):
        if q not in cols:
            return np.full(len(data), default)
        i, f, _ = cols[q]
        return data[:, i] * f

    s = col("s")
    if np.any(np.diff(s) <= 0):
        k = int(np.argmax(np.diff(s) <= 0))
        raise ValueError(f"route {path}, row {k + 3}: s_m must increase strictly (got {s[k + 1]:g} m after "
                         f"{s[k]:g} m)")
    kappa = col("curvature")
    if np.max(np.abs(kappa)) > 1 / MIN_RADIUS_M:
        k = int(np.argmax(np.abs(kappa)))
        raise ValueError(f"route {path}, row {k + 2}: curvature_1/m = {kappa[k]:g} is out of range; allowed "
                         f"|1/R| <= {1 / MIN_RADIUS_M:g} 1/m (R >= {MIN_RADIUS_M:g} m)")
    cant_m = col("cant")
    if np.max(np.abs(cant_m)) > MAX_CANT_MM * 1e-3:
        k = int(np.argmax(np.abs(cant_m)))
        name = cols["cant"][2]
        raise ValueError(f"route {path}, row {k + 2}: {name} = {data[k, cols['cant'][0]]:g} is out of range; "
                         f"allowed |cant| <= {MAX_CANT_MM:g} mm (is the unit right?)")
    limit = col("limit", math.inf)
    if np.any(limit <= 0):
        raise ValueError(f"route {path}: speed limits must be positive")
    return Route(s, kappa, cant_m / spacing, limit, spacing, str(path))


def load_route(path: str | Path) -> Route:
    """A route from a TOML (segments) or CSV (points) file; ValueError with a one-line message if it is bad."""
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"--route {path}: is a folder, not a route file (TOML or CSV)")
    if not path.is_file():
        raise ValueError(f"--route {path}: no such file")
    if path.suffix.lower() == ".toml":
        return _from_toml(path)
    if path.suffix.lower() == ".csv":
        return _from_csv(path)
    raise ValueError(f"--route {path}: unknown format {path.suffix!r}; use .toml (segments) or .csv (points)")
