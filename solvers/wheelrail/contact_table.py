"""Precomputed wheel/rail contact tables: one contact point per wheel against the wheelset's lateral displacement.

The format is the one of DTU's open simulator DYTSI (its ``RSGEO.dat``; the Cooperrider car's S1002/UIC60 1:40
table ships as ``tables/RSGEO_1o40.dat`` with its licence): a ``#`` line, a line of quoted column names, then one
whitespace-separated row per displacement, SI units throughout:

====  ========  =====================================================================================
 #    field     meaning
====  ========  =====================================================================================
 1    y_m       wheelset lateral displacement towards this wheel's flange (m), uniform steps, increasing
 2    N0_N      static normal force at this displacement (N), > 0
 3    delta     contact angle (rad)
 4-5  a0_m b0_m semi-axes of the Hertz ellipse at N0, longitudinal and lateral (m), > 0
 6    a_w_m     lateral distance of the wheel's contact point from the wheelset centre (m)
 7    r_m       rolling radius (m), > 0
 8-10 C11 C22 C23  Kalker's creep coefficients (-)
 11   z_rail_m  vertical coordinate of the rail contact point (m)
 12   q0_m      the penetration that gives N0 (m), > 0
 13   (derived) a_w + y, as the table's generator writes it; checked, not stored
====  ========  =====================================================================================

With the penetration change dq of the wheel into the rail, the normal force is N = N0 (1 + dq/q0)^(3/2) and the
ellipse scales as (N/N0)^(1/3) (Hertz; the 3-D contact of issue 31).  Every check of ``read`` raises
``ContactTableError`` with one line naming the file, the row (1-based, counting the file's lines) and the column.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: Folder of the shipped contact tables, their sources and licences.
SHIPPED = Path(__file__).resolve().parent / "tables"
#: the table's columns in file order (the 13th, a_w + y, is derived and only checked)
COLUMNS = ("y_m", "N0_N", "delta", "a0_m", "b0_m", "a_w_m", "r_m", "C11", "C22", "C23", "z_rail_m", "q0_m")
#: columns that must be positive, with their unit
POSITIVE = {"N0_N": "N", "a0_m": "m", "b0_m": "m", "r_m": "m", "q0_m": "m"}
#: how far (relative to the step) a displacement may stray from the uniform grid
GRID_TOL = 1e-6
#: fewest rows a usable table has
MIN_ROWS = 10


class ContactTableError(ValueError):
    """A contact table that cannot be used; the message names the file, the row and the column."""


@dataclass(frozen=True)
class ContactTable:
    """One wheel's contact against the wheelset's displacement towards its flange; arrays in SI units, one entry
    per row (``COLUMNS``)."""

    source: str
    y_m: np.ndarray
    N0_N: np.ndarray
    delta: np.ndarray
    a0_m: np.ndarray
    b0_m: np.ndarray
    a_w_m: np.ndarray
    r_m: np.ndarray
    C11: np.ndarray
    C22: np.ndarray
    C23: np.ndarray
    z_rail_m: np.ndarray
    q0_m: np.ndarray

    @property
    def step_m(self) -> float:
        """The displacement step (m)."""
        return float((self.y_m[-1] - self.y_m[0]) / (len(self.y_m) - 1))

    def columns(self) -> np.ndarray:
        """The table as (rows x 12), in ``COLUMNS`` order."""
        return np.column_stack([getattr(self, c) for c in COLUMNS])


def _err(path, row: int | None, what: str) -> ContactTableError:
    where = f"{path}" + (f", row {row}" if row is not None else "")
    return ContactTableError(f"contact table {where}: {what}")


def read(path: str | Path) -> ContactTable:
    """The contact table in ``path`` (the format of the module docstring), checked before anything uses it:
    13 numeric columns per row, no NaN or infinity, displacements increasing in uniform steps without gaps,
    positive loads, semi-axes, radii and penetrations, and the derived 13th column equal to a_w + y."""
    path = Path(path)
    if not path.is_file():
        raise _err(path, None, "no such file")
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise _err(path, None, "not a text file") from None
    rows, lines = [], []
    for k, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        if not s or s.startswith("#") or s.startswith('"'):
            continue
        parts = s.split()
        if len(parts) != len(COLUMNS) + 1:
            raise _err(path, k, f"{len(parts)} columns, expected {len(COLUMNS) + 1} ({', '.join(COLUMNS)}, a_w + y)")
        try:
            vals = [float(v) for v in parts]
        except ValueError:
            bad = next(i for i, v in enumerate(parts) if not _is_float(v))
            raise _err(path, k, f"column {bad + 1} ({_name(bad)}) is not a number: {parts[bad]!r}") from None
        bad = next((i for i, v in enumerate(vals) if not math.isfinite(v)), None)
        if bad is not None:
            raise _err(path, k, f"column {bad + 1} ({_name(bad)}) is {parts[bad]}")
        rows.append(vals)
        lines.append(k)
    if len(rows) < MIN_ROWS:
        raise _err(path, None, f"{len(rows)} rows of data, at least {MIN_ROWS} needed")
    data = np.array(rows)
    _check_grid(path, data[:, 0], lines)
    for c, unit in POSITIVE.items():
        j = COLUMNS.index(c)
        bad = np.flatnonzero(data[:, j] <= 0)
        if bad.size:
            i = int(bad[0])
            raise _err(path, lines[i], f"{c} = {data[i, j]:g} {unit}; it must be positive")
    derived = data[:, COLUMNS.index("a_w_m")] + data[:, 0]
    off = np.abs(data[:, -1] - derived) > 1e-9 + 1e-6 * np.abs(derived)
    # (a generator may leave the derived column at zero; only a written value that disagrees is an error)
    off &= data[:, -1] != 0
    if off.any():
        i = int(np.flatnonzero(off)[0])
        raise _err(path, lines[i], f"column 13 (a_w + y) is {data[i, -1]:g} m, a_w + y is {derived[i]:g} m")
    return ContactTable(str(path), *(data[:, j].copy() for j in range(len(COLUMNS))))


def _check_grid(path, y: np.ndarray, lines: list[int]) -> None:
    """Displacements strictly increasing in one uniform step: a gap or a repeat is an error at its row."""
    dy = np.diff(y)
    if np.any(dy <= 0):
        i = int(np.flatnonzero(dy <= 0)[0]) + 1
        raise _err(path, lines[i], f"y_m = {y[i]:g} m does not increase (previous row {y[i - 1]:g} m)")
    step = (y[-1] - y[0]) / (len(y) - 1)
    off = np.abs(dy - step) > GRID_TOL * step + 1e-12
    if off.any():
        i = int(np.flatnonzero(off)[0]) + 1
        raise _err(path, lines[i], f"y_m jumps by {dy[i - 1]:g} m from the previous row; the table's step is "
                                   f"{step:g} m (a gap or an uneven grid)")


def _is_float(v: str) -> bool:
    try:
        float(v)
    except ValueError:
        return False
    return True


def _name(i: int) -> str:
    return COLUMNS[i] if i < len(COLUMNS) else "a_w + y"


def text(table: ContactTable) -> str:
    """``table`` in the format ``read`` reads (the derived 13th column included)."""
    data = table.columns()
    header = "#\n" + "\t".join(f'"{c}"' for c in (*COLUMNS, "a_w_m+y_m")) + "\n"
    body = "\n".join(" ".join(f"{v:.10e}" for v in (*row, row[5] + row[0])) for row in data)
    return header + body + "\n"


def write(table: ContactTable, path: str | Path) -> None:
    """Write ``table`` to ``path`` (``text``)."""
    Path(path).write_text(text(table))


def from_contact_steps(steps: list, source: str) -> ContactTable:
    """A table from the project's own contact search (``contact_geometry.table`` of a symmetric pair, at the
    displacements of ``steps``, uniform and symmetric about 0): at each displacement the patch that carries most
    of the load of the wheel a positive displacement moves towards its flange (the one on the positive side of
    the contact search's track frame), with its Hertz ellipse, Kalker coefficients and approach at that load
    (N0, q0).  ContactTableError where that patch is not Hertzian (a conformal contact has no ellipse)."""
    side = "right" if steps and max(steps[0].right, key=lambda pt: pt.normal_force_n).y_track_m > 0 else "left"
    rows = []
    for st in steps:
        c = max(getattr(st, side), key=lambda pt: pt.normal_force_n)
        if c.a_m is None or c.approach_m is None:
            raise _err(source, None, f"the left wheel's contact at y = {1e3 * st.y_m:.3f} mm is not Hertzian "
                                     f"(conformal): a contact table needs its ellipse")
        rows.append((st.y_m, c.normal_force_n, c.angle_rad, c.a_m, c.b_m, c.y_track_m - st.y_m, c.radius_m, c.c11,
                     c.c22, c.c23, c.z_track_m, c.approach_m))
    cols = np.array(rows, dtype=float).T
    return ContactTable(source, *cols)


def shipped(name: str = "RSGEO_1o40.dat") -> ContactTable:
    """A shipped contact table by file name (``tables/``)."""
    return read(SHIPPED / name)

