"""`railhunt contact-geometry` and `railhunt conicity`: a wheel/rail profile pair's contact geometry and equivalent
conicity (solvers/wheelrail/contact_geometry.py, solvers/wheelrail/conicity.py).

Options may also come from a case file (``--case``: a shipped case's name or a TOML file of the same keys, with
underscores, e.g. ``yaw_per_displacement = 2.4``); options given on the command line win over the case file."""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from dataclasses import asdict
from pathlib import Path

import numpy as np

from railhunt.solvers.wheelrail import conicity as co
from railhunt.solvers.wheelrail import contact_geometry as cg
from railhunt.solvers.wheelrail import contact_table
from railhunt.solvers.wheelrail.contact_geometry import SETUP_KEYS, Setup
from railhunt.solvers.wheelrail.profile_io import SHIPPED, ProfileError, catalogue, load, parse_inclination, tomllib
from railhunt.tools import validate as val
from railhunt.tools.output import atomic_text
from railhunt.tools.validate import InputError, number

CASES = SHIPPED / "cases"


def inclination(text: str) -> float:
    """--inclination: '1:40', '1/40' or a tangent such as 0.025 (0 for upright rails)."""

    try:
        return parse_inclination(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def _setup_options() -> list[tuple[str, dict]]:
    """The set-up's options, from ``SETUP_KEYS`` (the table the spec checks read too)."""
    out = []
    for k in SETUP_KEYS:
        if k.key == "inclination":
            continue  # its own type: 1:40, 1/40 or a tangent
        shown = f"{k.default:g}" if isinstance(k.default, float) else k.default
        if k.choices:
            out.append((k.key, dict(choices=list(k.choices), help=f"{k.meaning} (default {shown})")))
        else:
            out.append((k.key, dict(type=number("" if k.unit == "-" else k.unit, k.lo, k.hi),
                                    help=f"{k.meaning}, {k.unit}, [{k.lo:g}, {k.hi:g}] (default {shown})")))
    return out


#: (dest, argparse kwargs): the options of both commands; a case file uses the dest names as keys.
def _options() -> list[tuple[str, dict]]:
    return [
        ("wheel", dict(help="wheel profile of both wheels: a shipped name (S1002, R-UIC519-A, ...) or a file "
                            "(.prw, or y z columns)")),
        ("wheel_left", dict(help="left wheel's profile if it differs")),
        ("wheel_right", dict(help="right wheel's profile if it differs")),
        ("rail", dict(help="rail profile of both rails: a shipped name (UIC60, S-UIC519-A) or a file (.prr, .ban, "
                           "or y z columns)")),
        ("rail_left", dict(help="left rail's profile if it differs")),
        ("rail_right", dict(help="right rail's profile if it differs")),
        ("wheel_unit", dict(choices=["mm", "m"], help="length unit of a plain-text wheel file without a unit header")),
        ("rail_unit", dict(choices=["mm", "m"], help="length unit of a plain-text rail file without a unit header")),
        ("inclination", dict(type=inclination, help="rail inclination of the track, 1:40 (default), 1:20, or a "
                                                    "tangent; a file's own built-in inclination is taken off")),
        *_setup_options(),
        ("radius_left", dict(type=number("m", 0.2, 0.8), help="left wheel's radius at its taping line, m")),
        ("radius_right", dict(type=number("m", 0.2, 0.8), help="right wheel's radius at its taping line, m")),
        ("no_roll", dict(action="store_true", default=None,
                         help="lower each wheel vertically onto its rail without wheelset roll (EN 15302 Annex E); "
                              "default: a rigid wheelset that rolls")),
        ("y_min", dict(type=number("m", -0.03, 0.03), help="smallest lateral displacement, m (default -y_max)")),
        ("y_max", dict(type=number("m", 0.0, 0.03, lo_open=True), help="largest lateral displacement, m "
                                                                       "(default 0.012)")),
        ("y_step", dict(type=number("m", 1e-6, 0.002), help="step of the lateral displacement, m")),
    ]


DEFAULTS = {k.key: k.default for k in SETUP_KEYS} | dict(no_roll=False, y_max=0.012)


def add_options(p, y_step_default: float) -> None:
    opts = _options()
    p.add_argument("--case", help="case file (TOML, keys as the options with underscores) or a shipped case: "
                                  + ", ".join(sorted(f.stem for f in CASES.glob("*.toml"))))
    for dest, kw in opts:
        p.add_argument("--" + dest.replace("_", "-"), dest=dest, **kw)
    p.set_defaults(y_step_default=y_step_default)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--plot", help="write the figure to this file (.png, .pdf, .svg)")


def _case(args) -> dict:
    """The case file's values, checked with the options' own types."""
    if not args.case:
        return {}
    path = Path(args.case)
    if not path.is_file():
        shipped = CASES / f"{args.case}.toml"
        if not shipped.is_file():
            raise InputError(f"--case {args.case}: no such file and no shipped case of that name (shipped: "
                             f"{', '.join(sorted(f.stem for f in CASES.glob('*.toml')))})")
        path = shipped

    try:
        data = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise InputError(f"--case {path}: not a readable TOML file ({e})") from None
    kinds = dict(_options())
    out = {}
    for k, v in data.items():
        if k in ("description", "source"):
            continue
        if k not in kinds:
            raise InputError(f"--case {path}: unknown key {k!r}; known keys: {', '.join(sorted(kinds))}")
        kw = kinds[k]
        try:
            if kw.get("action") == "store_true":
                if not isinstance(v, bool):
                    raise argparse.ArgumentTypeError(f"{v!r} is not true or false")
            elif "type" in kw:
                v = kw["type"](str(v))
            elif "choices" in kw and v not in kw["choices"]:
                raise argparse.ArgumentTypeError(f"{v!r} is not one of {', '.join(kw['choices'])}")
            elif not isinstance(v, str):
                raise argparse.ArgumentTypeError(f"{v!r} is not a name or file")
        except argparse.ArgumentTypeError as e:
            raise InputError(f"--case {path}: key {k}: {e}") from None
        if k in ("wheel", "wheel_left", "wheel_right", "rail", "rail_left", "rail_right") and not (
                v in _shipped_names() or Path(v).is_absolute()):
            v = str(path.parent / v) if (path.parent / v).is_file() else v
        out[k] = v
    return out


def _shipped_names() -> set[str]:

    return set(catalogue())


def resolve(args) -> dict:
    """Command line over case file over defaults."""
    merged = dict(DEFAULTS)
    merged.update(_case(args))
    for dest, _ in _options():
        v = getattr(args, dest)
        if v is not None:
            merged[dest] = v
    merged.setdefault("y_step", args.y_step_default)
    return merged


def _profiles(o: dict):
    if not (o.get("wheel") or (o.get("wheel_left") and o.get("wheel_right"))):
        raise InputError("--wheel is required (a shipped wheel profile such as S1002, or a file)")
    if not (o.get("rail") or (o.get("rail_left") and o.get("rail_right"))):
        raise InputError("--rail is required (a shipped rail profile such as UIC60, or a file)")
    out = {}
    for side in ("left", "right"):
        for kind in ("wheel", "rail"):
            src = o.get(f"{kind}_{side}") or o.get(kind)
            try:
                out[f"{kind}_{side}"] = load(src, kind, unit=o.get(f"{kind}_unit"))
            except ProfileError as e:
                raise InputError(f"--{kind}{'-' + side if o.get(f'{kind}_{side}') else ''}: {e}") from None
    return out


def setup(o: dict) -> Setup:
    return Setup.from_keys(o, roll=not o["no_roll"])


def _displacements(o: dict) -> np.ndarray:
    hi = o["y_max"]
    lo = o.get("y_min", -hi)
    if lo is None:
        lo = -hi
    if not lo < hi:
        raise InputError(f"--y-min {lo:g} m must be below --y-max {hi:g} m")
    n = int(round((hi - lo) / o["y_step"]))
    if n > 20000:
        raise InputError(f"--y-step {o['y_step']:g} m gives {n} steps over {lo:g} to {hi:g} m; at most 20000")
    return np.linspace(lo, lo + n * o["y_step"], n + 1)


def _pair(o: dict):
    prof = _profiles(o)
    s = setup(o)
    try:
        p = cg.pair(prof["wheel_left"], prof["wheel_right"], prof["rail_left"], prof["rail_right"], s)
    except ValueError as e:
        raise InputError(str(e)) from None
    return p, prof


def _title(prof, s) -> str:
    w = prof["wheel_right"].name if prof["wheel_left"].name == prof["wheel_right"].name else \
        f"{prof['wheel_left'].name} (left) / {prof['wheel_right'].name} (right)"
    r = prof["rail_right"].name
    incl = f"1:{1 / s.inclination:.0f}" if s.inclination else "upright"
    return (f"{w} on {r} {incl}, gauge {s.gauge_m * 1e3:.2f} mm, back-to-back {s.back_to_back_m * 1e3:.1f} mm, "
            f"r0 {s.radius_left_m * 1e3:.1f}/{s.radius_right_m * 1e3:.1f} mm"
            + ("" if s.roll else ", no roll") + (f", yaw {s.yaw_per_m:g} rad/m" if s.yaw_per_m else ""))


def _progress(k: int, n: int) -> None:
    if sys.stderr.isatty() and (k == n or k % 50 == 0):
        print(f"\r  contact search {k}/{n} steps", end="\n" if k == n else "", file=sys.stderr, flush=True)


def cmd_contact_geometry(args) -> int:

    val.figure_file(args.plot)
    csv_path = val.output_file(args.csv, "--csv", (".csv",))
    table_path = val.output_file(args.table, "--table", (".dat",))
    o = resolve(args)
    ys = _displacements(o)
    p, prof = _pair(o)
    if table_path:
        _check_table_case(prof, ys)
    try:
        steps = cg.table(p, ys, progress=None if args.json else _progress)
    except ValueError as e:
        raise InputError(f"{e}; reduce --y-max") from None
    ev = cg.events(p, steps)
    title = _title(prof, p.setup)
    if args.plot:
        # deferred: matplotlib (0.4 s) only when a figure is asked for
        from railhunt.tools.figures.wheelrail import contact_geometry_figure

        contact_geometry_figure(p, steps, ev, title, args.plot)
    if csv_path:
        _write_csv(csv_path, steps)
    if table_path:
        try:
            table = contact_table.from_contact_steps(steps, str(table_path))
        except contact_table.ContactTableError as e:
            raise InputError(str(e)) from None
        with atomic_text(table_path) as f:
            f.write(contact_table.text(table))
    if args.json:
        print(json.dumps({"setup": asdict(p.setup), "profiles": {k: v.source for k, v in prof.items()},
                          "steps": [s.as_dict() for s in steps], "events": [asdict(e) for e in ev]}, indent=1))
        return 0
    print(title)
    print(f"{'y':>7} {'yaw':>6} {'roll':>7} {'lift':>6} {'dr':>7} | right: {'wheel':>6} {'rail':>6} {'r':>8} "
          f"{'delta':>6} {'a':>5} {'b':>5} n | left: {'wheel':>6} {'rail':>6} {'r':>8} {'delta':>6} n")
    print(f"{'mm':>7} {'mrad':>6} {'mrad':>7} {'mm':>6} {'mm':>7} |        {'mm':>6} {'mm':>6} {'mm':>8} "
          f"{'deg':>6} {'mm':>5} {'mm':>5}   |       {'mm':>6} {'mm':>6} {'mm':>8} {'deg':>6}")
    for s in steps:
        R, L = cg.first_point(s, "right"), cg.first_point(s, "left")
        ab = (f"{R.a_m * 1e3:5.2f} {R.b_m * 1e3:5.2f}" if R.a_m else "    -     -")
        print(f"{s.y_m * 1e3:7.2f} {s.yaw_rad * 1e3:6.2f} {s.roll_rad * 1e3:7.3f} {s.lift_m * 1e3:6.3f} "
              f"{s.delta_r_m * 1e3:7.3f} |        {R.y_wheel_m * 1e3:6.2f} {R.y_rail_m * 1e3:6.2f} "
              f"{R.radius_m * 1e3:8.3f} {math.degrees(R.angle_rad):6.2f} {ab} {len(s.right)} |       "
              f"{L.y_wheel_m * 1e3:6.2f} {L.y_rail_m * 1e3:6.2f} {L.radius_m * 1e3:8.3f} "
              f"{math.degrees(L.angle_rad):6.2f} {len(s.left)}")
    for e in ev:
        print(f"{e.kind.replace('_', ' ')} on the {e.side} wheel at y = {e.y_m * 1e3:.3f} mm (wheel contact "
              f"{e.from_y_wheel_m * 1e3:.2f} -> {e.to_y_wheel_m * 1e3:.2f} mm)")
    for f in (args.plot, csv_path, table_path):
        if f:
            print(f"wrote {f}")
    return 0


def _check_table_case(prof: dict, ys: np.ndarray) -> None:
    """A contact table holds one wheel (the other reads it mirrored) on a symmetric, uniform grid."""
    if prof["wheel_left"].source != prof["wheel_right"].source or prof["rail_left"].source != prof["rail_right"].source:
        raise InputError("--table: a contact table describes one wheel and mirrors it; give the same profile to "
                         "both wheels and both rails")
    if not np.isclose(ys[0], -ys[-1], atol=1e-12):
        raise InputError(f"--table: the displacements must be symmetric about 0 (--y-min = -(--y-max)), got "
                         f"{ys[0]:g} to {ys[-1]:g} m")


CSV_COLUMNS = [("y_m", "y_m"), ("yaw_rad", "yaw_rad"), ("roll_rad", "roll_rad"), ("lift_m", "lift_m"),
               ("delta_r_m", "delta_r_m")]
POINT_COLUMNS = ["y_track_m", "z_track_m", "x_track_m", "y_rail_m", "z_rail_m", "y_wheel_m", "radius_m",
                 "angle_rad", "gap_m", "normal_force_n", "a_m", "b_m", "p0_pa", "c11", "c22", "c23", "c33",
                 "f11_n", "f22_n", "f23_nm", "f33_nm2"]


def _write_csv(path: Path, steps) -> None:
    """One row per contact patch; the column names carry the units (m, rad, N, Pa; C_ij dimensionless)."""
    with atomic_text(path) as f:
        w = csv.writer(f)
        w.writerow([c for c, _ in CSV_COLUMNS] + ["side", "patch"] + POINT_COLUMNS)
        for s in steps:
            for side in ("left", "right"):
                for k, c in enumerate(getattr(s, side)):
                    w.writerow([getattr(s, a) for _, a in CSV_COLUMNS] + [side, k + 1]
                               + ["" if getattr(c, a) is None else getattr(c, a) for a in POINT_COLUMNS])


def cmd_conicity(args) -> int:

    val.figure_file(args.plot)
    o = resolve(args)
    lo, hi, step = args.amplitude_min, args.amplitude_max, args.amplitude_step
    if not lo <= hi:
        raise InputError(f"--amplitude-min {lo:g} m must not exceed --amplitude-max {hi:g} m")
    amps = np.arange(lo, hi + 0.5 * step, step)
    if o["y_max"] < hi + 0.002:
        o["y_max"] = hi + 0.002
    ys = _displacements(o)
    p, prof = _pair(o)
    try:
        steps = cg.table(p, ys, progress=None if args.json else _progress)
    except ValueError as e:
        raise InputError(f"{e}; reduce --amplitude-max") from None
    dr = np.array([s.delta_r_m for s in steps])
    e0r0 = (p.setup.back_to_back_m / 2 + p.setup.inner_face_m) * 0.5 * (p.setup.radius_left_m +
                                                                          p.setup.radius_right_m)
    try:
        res = co.conicity(ys, dr, amps, e0r0)
    except ValueError as e:
        raise InputError(str(e)) from None
    at3 = co.at_amplitude(res, 0.003)
    at3r = co.at_amplitude(res, 0.003, "tan_gamma_e_regression")
    title = _title(prof, p.setup)
    if args.plot:
        # deferred: matplotlib (0.4 s) only when a figure is asked for
        from railhunt.tools.figures.wheelrail import conicity_figure

        conicity_figure(ys, dr, res, at3, title, args.plot)
    if args.json:
        print(json.dumps({
            "setup": asdict(p.setup), "profiles": {k: v.source for k, v in prof.items()},
            "method": "EN 15302 Annex B (kinematic wheelset); regression: Annex C (harmonically weighted)",
            "amplitude_m": [r.amplitude_m for r in res], "tan_gamma_e": [r.tan_gamma_e for r in res],
            "tan_gamma_e_regression": [r.tan_gamma_e_regression for r in res],
            "centre_m": [r.centre_m for r in res],
            "wavelength_m": [None if not math.isfinite(r.wavelength_m) else r.wavelength_m for r in res],
            "tan_gamma_e_3mm": at3, "tan_gamma_e_3mm_regression": at3r,
            "y_m": ys.tolist(), "delta_r_m": dr.tolist()}, indent=1))
        return 0
    print(title)
    print(f"{'amplitude':>10} {'tan ge':>8} {'tan ge':>10} {'centre':>8} {'wavelength':>11}")
    print(f"{'(mm)':>10} {'Annex B':>8} {'Annex C':>10} {'(mm)':>8} {'(m)':>11}")
    for r in res:
        wl = f"{r.wavelength_m:11.2f}" if math.isfinite(r.wavelength_m) else f"{'inf':>11}"
        print(f"{r.amplitude_m * 1e3:10.2f} {r.tan_gamma_e:8.4f} {r.tan_gamma_e_regression:10.4f} "
              f"{r.centre_m * 1e3:8.3f} {wl}")
    if at3 is not None:
        print(f"equivalent conicity at 3 mm: tan ge = {at3:.4f} (Annex B), {at3r:.4f} (Annex C)")
    if args.plot:
        print(f"wrote {args.plot}")
    return 0


def add_parsers(sub) -> None:
    cgp = sub.add_parser("contact-geometry", help="contact points, rolling radii, angles, Hertz patches and Kalker "
                                                  "coefficients of a wheel/rail profile pair across y")
    add_options(cgp, 0.0005)
    cgp.add_argument("--csv", help="write one row per contact patch to this .csv file (units in the column names)")
    cgp.add_argument("--table", help="write a contact table (.dat, the format a spatial spec's contact_table reads, "
                                     "docs/profiles.md): each wheel's main patch, its Hertz ellipse and Kalker "
                                     "coefficients at --load (N per wheel); symmetric profiles and y range")
    cgp.set_defaults(func=cmd_contact_geometry)
    co = sub.add_parser("conicity", help="equivalent conicity of a wheel/rail profile pair (EN 15302 Annex B and C)")
    add_options(co, 0.00005)
    amp = number("m", 0.0, 0.015, lo_open=True)
    co.add_argument("--amplitude-min", type=amp, default=0.001, help="smallest amplitude, m (default 0.001)")
    co.add_argument("--amplitude-max", type=amp, default=0.007, help="largest amplitude, m (default 0.007)")
    co.add_argument("--amplitude-step", type=number("m", 1e-5, 0.005), default=0.0005,
                    help="amplitude step, m (default 0.0005)")
    co.set_defaults(func=cmd_conicity)
