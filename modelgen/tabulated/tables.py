"""Tabulated contact: a wheel/rail profile pair (or a closed-form profile sampled) as functions of the wheel's
excursion u towards its flange, entering the generated model as CasADi B-spline interpolants.

The table is the rigid-profile contact search of ``wheelrail/cg.py`` with each wheel lowered onto its
own rail (no roll), so that each wheel's contact depends on its own excursion u only, as the thesis's profile
functions R(u), delta(u) do: u = y for the right wheel of the table, u = -y for the left one.

Every contact point the search reports (a gap minimum that carries load) is followed across u as a **branch**;
a contact jump is a branch ending and another beginning, and two-point contact is two branches at once, so that
jumps stay jumps (separate contact points) instead of being smoothed.  Each branch k carries, as functions of u:

* its rolling radius R_k (m), contact angle delta_k (rad), lateral distance a_k (m) from the wheelset centre;
* its share w_k of the wheel's normal load (the elastic split of the search at the table's wheel load;
  the shares add up to 1 at every u, and so do their splines, which are linear in the data);
* its creep coefficients (thesis naming of eq 2.9: f11 lateral, f12 lateral/spin, f22 spin, f33 longitudinal),
  from Kalker's table for its Hertz ellipse at its load (``creep = "kalker"``), or the thesis's tread/flange
  parameters scaled with the share by the exponents of eq 2.8 (``creep = "parameters"``).

Outside its range a branch's share and creep coefficients are zero and its geometry is continued (linearly for
0.5 mm, then constant), so the splines stay smooth where the branch carries nothing.  The wheel's roll radius
(the height of its centre above its rail, continuous across jumps) gives the wheelset roll of eq 2.1.

Interpolants are registered by the sha256 of their data, so that a derivation is deterministic and equal tables
share one function.
"""

from __future__ import annotations

import copy
import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np
import sympy as sp
from scipy.ndimage import gaussian_filter1d

from railhunt.modelgen.physics.profiles import FLANGE_CURVATURE, FLANGE_RADIUS_SLOPE, FLANGE_SLOPE_RATE
from railhunt.solvers.wheelrail import contact_geometry as cg
from railhunt.solvers.wheelrail import hertz, kalker
from railhunt.solvers.wheelrail import profile_io as pio
from railhunt.solvers.wheelrail.profile_io import parse_inclination

#: Registered interpolants: sympy function name -> (CasADi Function, its derivative Function).
INTERPOLANTS: dict[str, tuple[ca.Function, ca.Function]] = {}
#: Their data: name -> (u (m), values (n_u x m)), for ``spline_jets``.
SPLINE_DATA: dict[str, tuple[np.ndarray, np.ndarray]] = {}

KEYS = {"wheel": str, "rail": str, "wheel_left": str, "wheel_right": str, "rail_left": str, "rail_right": str,
        "wheel_unit": str, "rail_unit": str, "inclination": (str, float, int), "gauge": (float, int),
        "gauge_depth": (float, int), "gauge_point": str, "back_to_back": (float, int), "inner_face": (float, int),
        "radius": (float, int), "load": (float, int), "young": (float, int), "poisson": (float, int),
        "creep": str, "creep_factor": (float, int), "u_max": (float, int), "u_step": (float, int),
        "closed_form": str}
CREEP_MODES = ("kalker", "parameters")
#: ranges of the tabulation's own keys (the set-up's are ``SETUP_KEYS``'): (lo, hi, unit)
TABLE_RANGES = {"creep_factor": (0.0, 1.0, "-"), "u_max": (0.002, 0.03, "m"), "u_step": (1e-5, 5e-4, "m")}
CLOSED_FORMS = ("new_wheel", "conical")
#: eq 2.8's load exponents of f11, f12, f22, f33 (thesis naming)
LOAD_EXPONENTS = (2.0 / 3.0, 1.0, 4.0 / 3.0, 1.0)
#: Branch points further apart than this on the wheel (m), plus BRANCH_RATE times the step in u, are separate.
BRANCH_GAP_M = 1.0e-3
BRANCH_RATE = 10.0
#: Contact points of one step closer than this on the wheel (m) are one conformal patch: on a nearly conformal
#: pair the gap has several shallow minima a millimetre or two apart that share the load and trade it back and
#: forth (R-UIC519-A on S-UIC519-A); one patch at their load-weighted mean stands for them.
CLUSTER_M = 3.0e-3
#: Width (standard deviation, grid steps) of the Gaussian that spreads a branch's load share and creep coefficients
#: before the spline: a jump hands the load over within one step of the table, and a cubic spline through that
#: step rings (shares of -0.08 measured on R-UIC519-B, a negative normal force); spread over about 0.1 mm, the
#: hand-over is resolved and the shares still add up to 1 (the smoothing is linear).  The geometry is not smoothed.
SHARE_SMOOTHING_STEPS = 1.0
EXTEND_M = 5e-4
#: A branch whose spline values (share, and creep coefficients relative to their largest) are all below this is
#: left out of its wheel's evaluation (``branch_cases``): an interpolating cubic spline through a branch's zeros
#: is not exactly zero, its ringing decays by about 0.27 per knot, and cut at 1e-9 the force it drops is below
#: 1e-9 of the wheel load (0.03 mN on a 29 kN wheel).  Evaluating only the loaded branches is what makes a
#: tabulated model about as cheap as the closed form (benchmarks/RESULTS.md).
BRANCH_CUT = 1.0e-9
FLANGE_ANGLE_RAD = math.radians(30.0)


def interpolant(tag: str, u: np.ndarray, values: np.ndarray) -> list:
    """Sympy functions ``f_j(u)``, one per column of ``values`` (n_u x m), standing for the components of one
    vector-valued cubic B-spline through (u, values) (one lookup serves every column: about 12x faster than m
    scalar splines in the compiled code); registered for the printer as ``<name>__<j>``."""
    values = np.asarray(values, dtype=float).reshape(len(u), -1)
    data = np.ascontiguousarray(np.concatenate([u, values.ravel()]), dtype=float)
    name = f"tab_{tag}_{hashlib.sha256(data.tobytes()).hexdigest()[:12]}"
    if name not in INTERPOLANTS:
        f = ca.interpolant(name, "bspline", [u.tolist()], values.ravel().tolist())
        x = ca.SX.sym("u")
        df = ca.Function(f"{name}_d", [x], [ca.jacobian(f(x), x)])
        INTERPOLANTS[name] = (f, df)
        SPLINE_DATA[name] = (np.array(u, dtype=float), values.copy())
    return [sp.Function(f"{name}__{j}") for j in range(values.shape[1])]


@dataclass(frozen=True)
class Branch:
    """One contact point's track across u (arrays on the table's u grid; see module docstring)."""

    kind: str              # "tread" or "flange" (its largest contact angle above 30 degrees)
    radius: np.ndarray     # m
    angle: np.ndarray      # rad
    lateral: np.ndarray    # m
    share: np.ndarray      # -
    creep: tuple[np.ndarray, ...] | None  # f11, f12, f22, f33 (thesis naming), or None for "parameters"
    first: int = 0
    last: int = 0


@dataclass(frozen=True)
class WheelTable:
    """One wheel's contact as functions of its excursion u (m) towards its flange."""

    u: np.ndarray
    roll_rise: np.ndarray          # m, its centre's rise above its rail relative to u = 0
    radius0: float                 # m, rolling radius of its first contact point at u = 0
    branches: tuple[Branch, ...]
    flange_clearance: float        # m, first u (> 0) where a flange branch carries load
    flange_full: float             # m, first u (> 0) where flange branches carry half the load
    climb: float = float("inf")    # m, u of the flange's steepest loaded contact: beyond it the wheel climbs
    digest: str = field(default="")


# -- building ----------------------------------------------------------------------------------------------------

def branch_cases(u: np.ndarray, share, creep, cut: float = BRANCH_CUT) -> list[tuple[float, float, tuple]]:
    """The intervals of a wheel's excursion (m) with the branches that carry anything there: [(u_lo, u_hi,
    branch indices)], the first from -inf and the last to +inf.  ``share(u)``, ``creep(u)``: per branch the
    spline values on a grid (arrays n_branch x n_u; creep None or n_branch x 4 x n_u).  A branch is kept on the
    hull of where any of its values exceeds ``cut`` (``BRANCH_CUT``), widened by one grid step."""
    du = float(u[1] - u[0])
    spans = []
    for k in range(share.shape[0]):
        # without tabulated creep coefficients a patch's come from its share to the power 2/3 (eq 2.8's f11):
        # the cut applies to that
        on = np.abs(share[k]) > (cut if creep is not None else cut**1.5)
        if creep is not None:
            c = np.abs(creep[k])
            on |= np.any(c > cut * np.maximum(c.max(axis=1, keepdims=True), 1e-300), axis=0)
        idx = np.flatnonzero(on)
        if idx.size == 0:
            continue
        lo = -math.inf if idx[0] == 0 else float(u[idx[0]]) - du
        hi = math.inf if idx[-1] == len(u) - 1 else float(u[idx[-1]]) + du
        spans.append((k, lo, hi))
    edges = sorted({e for _, lo, hi in spans for e in (lo, hi) if math.isfinite(e)})
    bounds = [-math.inf, *edges, math.inf]
    # a point inside each interval (1 m beyond the outermost edges, 0 when there are none)
    inside = [(lo + hi) / 2 for lo, hi in zip(edges[:-1], edges[1:], strict=True)]
    inside = [edges[0] - 1.0, *inside, edges[-1] + 1.0] if edges else [0.0]
    cases: list[tuple[float, float, tuple]] = []
    for lo, hi, mid in zip(bounds[:-1], bounds[1:], inside, strict=True):
        active = tuple(k for k, a, b in spans if a <= mid <= b)
        if cases and cases[-1][2] == active:
            cases[-1] = (cases[-1][0], hi, active)
        else:
            cases.append((lo, hi, active))
    return cases


def _extend(values: np.ndarray, first: int, last: int, u: np.ndarray) -> np.ndarray:
    out = values.copy()
    du = u[1] - u[0]
    n_lin = max(int(round(EXTEND_M / du)), 1)
    if first > 0:
        slope = (values[min(first + 1, last)] - values[first]) / du if last > first else 0.0
        for j in range(first - 1, -1, -1):
            k = min(first - j, n_lin)
            out[j] = values[first] - slope * k * du
    if last < len(u) - 1:
        slope = (values[last] - values[max(last - 1, first)]) / du if last > first else 0.0
        for j in range(last + 1, len(u)):
            k = min(j - last, n_lin)
            out[j] = values[last] + slope * k * du
    return out


def track_branches(u: np.ndarray, points: list[list], creep: str) -> list[Branch]:
    """Follow the contact points (per u, ContactPoint lists) as branches (module docstring)."""
    du = float(u[1] - u[0])
    tol = BRANCH_GAP_M + BRANCH_RATE * du
    tracks: list[dict] = []
    active: list[int] = []
    for j, pts in enumerate(points):
        pairs = sorted((abs(pt.y_wheel_m - tracks[b]["yw"][-1]), b, i) for b in active for i, pt in enumerate(pts))
        used_b, used_i, nxt = set(), set(), []
        for d, b, i in pairs:
            if d > tol or b in used_b or i in used_i:
                continue
            used_b.add(b)
            used_i.add(i)
            tracks[b]["idx"].append(j)
            tracks[b]["yw"].append(pts[i].y_wheel_m)
            tracks[b]["pts"].append(pts[i])
            nxt.append(b)
        for i, pt in enumerate(pts):
            if i not in used_i:
                tracks.append({"idx": [j], "yw": [pt.y_wheel_m], "pts": [pt]})
                nxt.append(len(tracks) - 1)
        active = nxt
    n = len(u)
    out = []

    def spread(a):
        return gaussian_filter1d(a, SHARE_SMOOTHING_STEPS, mode="nearest") if SHARE_SMOOTHING_STEPS else a

    for t in tracks:
        first, last = t["idx"][0], t["idx"][-1]
        if last - first < 1:
            continue  # a point seen at one step only carries no resolvable load
        totals = {}
        for j, pt in zip(t["idx"], t["pts"], strict=True):
            totals[j] = pt
        geo = {k: np.zeros(n) for k in ("radius", "angle", "lateral")}
        share = np.zeros(n)
        fs = [np.zeros(n) for _ in range(4)]
        for j, pt in totals.items():
            geo["radius"][j] = pt.radius_m
            geo["angle"][j] = pt.angle_rad
            geo["lateral"][j] = pt.lateral
            share[j] = pt.share
            if creep == "kalker" and pt.f11_n is not None:
                # thesis naming: f11 lateral, f12 lateral/spin, f22 spin, f33 longitudinal
                for k, v in enumerate((pt.f22_n, pt.f23_nm, pt.f33_nm2, pt.f11_n)):
                    fs[k][j] = v
        kind = "flange" if np.max(np.abs(geo["angle"][first:last + 1])) > FLANGE_ANGLE_RAD else "tread"
        out.append(Branch(kind, _extend(geo["radius"], first, last, u), _extend(geo["angle"], first, last, u),
                          _extend(geo["lateral"], first, last, u), spread(share),
                          tuple(spread(f) for f in fs) if creep == "kalker" else None, first, last))
    return out


def _cluster(points: list) -> list:
    """Merge the points of one step closer than CLUSTER_M on the wheel into one patch: load-weighted position,
    radius, angle and lateral position, summed load and creep coefficients (parallel patches)."""

    pts = sorted(points, key=lambda c: c.y_wheel_m)
    groups = [[pts[0]]]
    for c in pts[1:]:
        if c.y_wheel_m - groups[-1][-1].y_wheel_m < CLUSTER_M:
            groups[-1].append(c)
        else:
            groups.append([c])
    out = []
    for g in groups:
        if len(g) == 1:
            out.append(g[0])
            continue
        n = sum(c.normal_force_n for c in g)
        w = [c.normal_force_n / n if n > 0 else 1.0 / len(g) for c in g]
        m = copy.copy(min(g, key=lambda c: c.gap_m))
        for attr in ("y_wheel_m", "y_track_m", "radius_m", "angle_rad"):
            setattr(m, attr, sum(wi * getattr(c, attr) for wi, c in zip(w, g, strict=True)))
        m.normal_force_n = n
        for attr in ("f11_n", "f22_n", "f23_nm", "f33_nm2"):
            vals = [getattr(c, attr) for c in g if getattr(c, attr) is not None]
            setattr(m, attr, sum(vals) if vals else None)
        out.append(m)
    return out


def _annotate(step_points, y: float, side: str):
    """One wheel's points at one step, close ones merged (``_cluster``), with their lateral distance from the
    wheelset centre and their share of the wheel's load."""
    step_points = _cluster(step_points)
    total = sum(c.normal_force_n for c in step_points)
    for c in step_points:
        c.lateral = abs(c.y_track_m - y)
        c.share = c.normal_force_n / total if total > 0 else 1.0 / len(step_points)
    return step_points


def _wheel_tables(pair, u: np.ndarray, creep: str, creep_factor: float) -> dict[str, WheelTable]:

    ys = u.copy()
    steps = cg.table(pair, ys)
    out = {}
    s = pair.setup
    symmetric = pair.symmetric and s.radius_left_m == s.radius_right_m
    for side in (("right",) if symmetric else ("left", "right")):
        order = range(len(ys)) if side == "right" else range(len(ys) - 1, -1, -1)
        pts, rise = [], []
        for j in order:
            s = steps[j]
            pts.append(_annotate(getattr(s, side), s.y_m, side))
            rise.append(s.lift_right_m if side == "right" else s.lift_left_m)
        i0 = int(np.argmin(np.abs(u)))
        r0 = min(pts[i0], key=lambda c: c.gap_m).radius_m
        branches = track_branches(u, pts, creep)
        if creep == "kalker" and creep_factor != 1.0:
            branches = [Branch(b.kind, b.radius, b.angle, b.lateral, b.share,
                               tuple(creep_factor * f for f in b.creep), b.first, b.last) for b in branches]
        out[side] = _finish(u, np.array(rise), r0, branches)
    if symmetric:  # mirror images: one table (and one set of interpolants) serves both wheels
        out["left"] = out["right"]
    return out


def _finish(u, rise, r0, branches) -> WheelTable:
    # the load carried at contact angles above 30 degrees, per u (a branch can run from the tread onto the flange)
    fl_share = np.sum([b.share * (np.abs(b.angle) > FLANGE_ANGLE_RAD) for b in branches], axis=0) \
        if branches else np.zeros_like(u)
    flange = [b for b in branches if b.kind == "flange"]
    pos = u > 0
    touch = np.flatnonzero(pos & (fl_share > 1e-3))
    full = np.flatnonzero(pos & (fl_share > 0.5))
    yfc = float(u[touch[0]]) if touch.size else float("inf")
    yfull = float(u[full[0]]) if full.size else float("inf")
    climb = float("inf")
    steep = -1.0
    for b in flange:
        on = pos & (b.share > 0.05) & (np.abs(b.angle) > FLANGE_ANGLE_RAD)
        if on.any():
            j = int(np.argmax(np.where(on, b.angle, -np.inf)))
            if b.angle[j] > steep and j < len(u) - 1:
                steep, climb = float(b.angle[j]), float(u[j])
    h = hashlib.sha256()
    for a in [u, rise] + [x for b in branches for x in (b.radius, b.angle, b.lateral, b.share) + (b.creep or ())]:
        h.update(np.ascontiguousarray(a, dtype=float).tobytes())
    return WheelTable(u, rise, r0, tuple(branches), yfc, yfull, climb, h.hexdigest())


def closed_form_table(name: str, u: np.ndarray, p: dict) -> WheelTable:
    """The thesis's profile ``name`` sampled (thesis 2.1, `rolling_radius.m`): the new wheel's tread and flange as two
    branches sharing the load linearly across the two-point band y_FC .. y_FC + y_FCTOL; the cone as one."""

    lam, r0, yfc, tol, a = (float(p[k]) for k in ("lambda_", "r0", "y_fc", "y_fctol", "a"))
    n = len(u)
    tread = Branch("tread", r0 + lam * u, np.full(n, math.atan(lam)), np.full(n, a), np.ones(n), None, 0, n - 1)
    if name == "conical":
        return _finish(u, lam * u, r0, [tread])
    if name != "new_wheel":
        raise ValueError(f"closed_form must be one of {', '.join(CLOSED_FORMS)}, not {name!r}")
    r_fc = r0 + lam * yfc
    d = u - yfc
    band = r_fc + float(FLANGE_CURVATURE) * d**2
    flank = r_fc + float(FLANGE_CURVATURE) * tol**2 + float(FLANGE_RADIUS_SLOPE) * (d - tol)
    r_f = np.where(d <= tol, band, flank)
    r_f = np.where(d < 0, r_fc, r_f)
    tan_f = np.where(d <= tol, lam + float(FLANGE_SLOPE_RATE) * np.maximum(d, 0.0), 2.748)
    w_f = np.clip(d / tol, 0.0, 1.0)
    tread = Branch("tread", r0 + lam * u, np.full(n, math.atan(lam)), np.full(n, a), 1.0 - w_f, None, 0, n - 1)
    flange = Branch("flange", r_f, np.arctan(tan_f), np.full(n, a), w_f, None, 0, n - 1)
    # the wheel rides on its tread until the flange takes the whole load (knife-edge rail)
    rise = np.where(d <= tol, lam * u, r_f - r0)
    return _finish(u, rise, r0, [tread, flange])


# -- the spec's profile table -------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PairSpec:
    """A spec's ``[profile]`` table, checked (lengths m, forces N, moduli Pa)."""

    values: tuple

    def get(self, key, default=None):
        return dict(self.values).get(key, default)


def check_pair(src: str, raw: dict, err) -> PairSpec:
    """Check a spec's ``[profile]`` table; ``err(key, why)`` makes the spec error."""
    for k, v in raw.items():
        if k not in KEYS:
            raise err(f"profile.{k}", f"unknown key (known: {', '.join(KEYS)})")
        if isinstance(v, bool) or not isinstance(v, KEYS[k]):
            raise err(f"profile.{k}", f"must be {'a name or file' if KEYS[k] is str else 'a number'}, got {v!r}")
    closed = raw.get("closed_form")
    if closed is not None and closed not in CLOSED_FORMS:
        raise err("profile.closed_form", f"{closed!r}: choose {' or '.join(CLOSED_FORMS)}")
    if closed is None and not (raw.get("wheel") or (raw.get("wheel_left") and raw.get("wheel_right"))):
        raise err("profile.wheel", "missing: name the wheel profile (a shipped name such as S1002 or a file)")
    if closed is None and not (raw.get("rail") or (raw.get("rail_left") and raw.get("rail_right"))):
        raise err("profile.rail", "missing: name the rail profile (a shipped name such as UIC60 or a file)")
    creep = raw.get("creep", "kalker" if closed is None else "parameters")
    if creep not in CREEP_MODES:
        raise err("profile.creep", f"{creep!r}: choose {' or '.join(CREEP_MODES)}")
    # (the inclination may be written 1:40; it is parsed below)
    ranges = {k.key: (k.lo, k.hi, k.unit) for k in cg.SETUP_KEYS
              if k.lo is not None and k.key in KEYS and k.key != "inclination"}
    ranges.update(TABLE_RANGES)
    for k, (lo, hi, unit) in ranges.items():
        if k in raw and not lo <= float(raw[k]) <= hi:
            raise err(f"profile.{k}", f"{raw[k]} {unit} is outside [{lo:g}, {hi:g}] {unit}")
    if "creep_factor" in raw and float(raw["creep_factor"]) <= 0:
        raise err("profile.creep_factor", "must be positive (a reduction of Kalker's coefficients, 0-1)")
    out = dict(raw)
    out["creep"] = creep
    if "inclination" in out:

        try:
            out["inclination"] = parse_inclination(str(out["inclination"]))
        except ValueError as e:
            raise err("profile.inclination", str(e)) from None
    return PairSpec(tuple(sorted(out.items())))


def _profile_path(pair: PairSpec, kind: str, side: str, base_dir):


    src = pair.get(f"{kind}_{side}") or pair.get(kind)
    if src in pio.catalogue():
        return src
    path = Path(src)
    if base_dir and not path.is_absolute():
        path = Path(base_dir) / path
    return str(path)


def check_files(pair: PairSpec, base_dir, err) -> None:
    """Read every profile the pair names (before anything is derived); a bad one is the spec error of its key."""
    if pair.get("closed_form"):
        return

    for kind in ("wheel", "rail"):
        for side in ("left", "right"):
            key = f"{kind}_{side}" if pair.get(f"{kind}_{side}") else kind
            try:
                pio.load(_profile_path(pair, kind, side, base_dir), kind, unit=pair.get(f"{kind}_unit"))
            except pio.ProfileError as e:
                raise err(f"profile.{key}", str(e)) from None


def source_digest(pair: PairSpec, base_dir) -> str:
    """sha256 of what a tabulated profile is computed from: the pair's values, the profile files' bytes and the
    contact-geometry code (so a changed file or search regenerates the model)."""


    h = hashlib.sha256(repr(pair.values).encode())
    if not pair.get("closed_form"):
        for kind in ("wheel", "rail"):
            for side in ("left", "right"):
                src = _profile_path(pair, kind, side, base_dir)
                entry = pio.catalogue().get(src)
                path = pio.SHIPPED / entry["file"] if entry else Path(src)
                h.update(path.read_bytes() if path.is_file() else b"missing")
        for mod in (cg, hertz, kalker, pio):
            h.update(Path(mod.__file__).read_bytes())
    return h.hexdigest()


def build(pair: PairSpec, p: dict, base_dir=None) -> dict[str, WheelTable]:
    """The left and right wheel tables of a spec's profile table; ``p`` the parameter defaults (closed forms)."""
    u_max = float(pair.get("u_max", 0.012))
    du = float(pair.get("u_step", 5e-5))
    n = int(round(u_max / du))
    u = np.linspace(-n * du, n * du, 2 * n + 1)
    closed = pair.get("closed_form")
    if closed:
        t = closed_form_table(closed, u, p)
        return {"left": t, "right": t}

    def prof(kind, side):
        return pio.load(_profile_path(pair, kind, side, base_dir), kind, unit=pair.get(f"{kind}_unit"))

    # each wheel lowered onto its own rail (no roll) at the spec's rolling radius r0 unless the table names one
    given = {k.key: pair.get(k.key) for k in cg.SETUP_KEYS}
    setup = cg.Setup.from_keys(given | {"radius": pair.get("radius", p["r0"])}, roll=False)
    pr = cg.pair(prof("wheel", "left"), prof("wheel", "right"), prof("rail", "left"), prof("rail", "right"), setup)
    return _wheel_tables(pr, u, pair.get("creep", "kalker"), float(pair.get("creep_factor", 1.0)))
