"""`railhunt track-test`: a simulated on-track test with EN 14363's stability, safety and ride criteria
(solvers/ontrack/run.py)."""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.simulate import MAX_RESULT_BYTES
from railhunt.solvers.ontrack.run import DT_OUT_S, GROUPS, Limits, longest_route_m, run_track_test
from railhunt.solvers.track import irregularity as ir
from railhunt.solvers.track.inputs import track_inputs
from railhunt.solvers.track.irregularity import SPECTRA
from railhunt.solvers.track.route import load_route, tangent
from railhunt.tools import validate as val
from railhunt.tools.output import atomic_text, bar
from railhunt.tools.validate import InputError, number


def add_parsers(sub) -> None:

    t = sub.add_parser("track-test", help="simulated EN 14363 on-track test over a route and/or irregular track")
    t.add_argument("--model", default=val.DEFAULT_MODEL, help=f"model name (default {val.DEFAULT_MODEL})")
    t.add_argument("--route", metavar="FILE", help="route file: TOML segments or CSV points (docs/track.md)")
    t.add_argument("--spectrum", help=f"synthesise irregularities from a spectrum: {', '.join(SPECTRA)}")
    t.add_argument("--irregularities", metavar="FILE", help="measured irregularities, CSV (s_m, alignment_mm, "
                                                            "cross_level_mm, gauge_mm)")
    t.add_argument("--irregularity-unit", choices=["mm", "m"], help="unit of bare column names in --irregularities")
    t.add_argument("--length", type=number("m", 200.0, 1e5), help="track length in m, [200, 1e5] (tangent track; "
                                                                    "default the route's length or 2000)")
    t.add_argument("--speed", type=number("m/s", 0.0, 300.0, lo_open=True), help="forward speed V in m/s")
    t.add_argument("--seed", type=int, default=0, help="random seed of the synthesised track (default 0)")
    t.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter or input (SI units)")
    t.add_argument("--f0", type=number("Hz", 0.5, 20.0), help="hunting frequency f0 in Hz, [0.5, 20] (default: "
                                                               "least-damped mode of the linearised model)")
    t.add_argument("--y-over-q-limit", type=number("", 0.1, 2.0), default=0.8, help="Y/Q limit, [0.1, 2] "
                                                                                    "(default 0.8)")
    t.add_argument("--alpha", type=number("", 0.5, 1.0), default=1.0, help="Prud'homme factor alpha, [0.5, 1] "
                                                                           "(default 1; 0.85 for freight wagons)")
    t.add_argument("--rtol", type=number("", 1e-9, 1e-3), default=1e-6, help="relative tolerance, [1e-9, 1e-3] "
                                                                             "(default 1e-6)")
    t.add_argument("--json", action="store_true", help="print one JSON object")
    t.add_argument("--plot", metavar="FILE", help="write the criteria figure to FILE (PNG, PDF, SVG)")
    t.add_argument("--out", default="out/track_test", help="output folder (signals CSV, criteria JSON, figures)")
    t.set_defaults(func=cmd_track_test)


def _track(args, m, p):
    """(route, irregularities) from the options, checked before any computation."""

    if args.spectrum and args.irregularities:
        raise InputError("--spectrum and --irregularities both give irregularities; choose one")
    if not (args.route or args.spectrum or args.irregularities):
        raise InputError("give --route FILE and/or --spectrum NAME / --irregularities FILE")
    if args.seed < 0:
        raise InputError(f"--seed must be a non-negative integer, got {args.seed}")
    if args.spectrum:
        ir.check_spectrum(args.spectrum)
    route = load_route(args.route) if args.route else None
    if route is not None and args.length is not None:
        raise InputError("--length is the route's own with --route; leave it out")
    irr = None
    if args.irregularities:
        irr = ir.load_irregularities(args.irregularities, args.irregularity_unit)
    length = route.length_m if route is not None else args.length or (irr.length_m if irr is not None else 2000.0)
    if route is None:
        route = tangent(length)
    if args.spectrum:
        irr = ir.synthesise(args.spectrum, length, seed=args.seed)
    return route, irr


def _write_csv(path: Path, res) -> None:
    names = list(res.signals)
    with atomic_text(path) as f:
        w = csv.writer(f)
        w.writerow(names)
        data = np.column_stack([res.signals[n] for n in names])
        w.writerows([[f"{v:.7g}" for v in row] for row in data])


def _write_json(path: Path, obj) -> None:
    with atomic_text(path) as f:
        f.write(json.dumps(obj, indent=2))


def cmd_track_test(args) -> int:
    # deferred: matplotlib (0.4 s) only when a figure is asked for
    from railhunt.tools.figures.ontrack import criteria_figure, histories_figure

    out = val.out_folder(args.out)
    plot = val.figure_file(args.plot)
    m = load_model(args.model)
    if not m.structure.track:
        raise InputError(f"--model {m.name} has no track inputs; regenerate it (railhunt regenerate-model "
                         f"{m.name})")
    u, p, speed = val.speed_and_settings(m, args.speed, args.set)
    route, irr = _track(args, m, p)
    try:
        route.check_speed(speed)
    except ValueError as e:
        raise InputError(str(e)) from None
    longest = longest_route_m(m, speed)
    if route.length_m > longest:
        what = "--route" if args.route else "--length" if args.length else "--irregularities"
        raise InputError(f"{what}: the route is {route.length_m:.0f} m; at {speed:g} m/s {m.name} can run at most "
                         f"{longest:.0f} m (its signals at {1 / DT_OUT_S:g} Hz must fit in "
                         f"{MAX_RESULT_BYTES / 2**30:g} GiB): split the route")
    track = track_inputs(m, p, route, irr)
    limits = Limits(y_over_q=args.y_over_q_limit, alpha=args.alpha, f0_hz=args.f0)

    def progress(f):
        if not args.json:
            bar(f, f"{100 * f:5.1f} % of {track.s_end - track.s_start:.0f} m")

    res = run_track_test(m, p, u, track, limits, rtol=args.rtol, progress=progress)
    if not args.json:
        print(file=sys.stderr)
    out.mkdir(parents=True, exist_ok=True)
    summary = res.as_dict()
    summary["track"] = {"route": route.source, "length_m": route.length_m,
                        "irregularities": None if irr is None else irr.source}
    _write_csv(out / "track_test.csv", res)
    _write_json(out / "criteria.json", summary)
    criteria_figure(res, out / "track_test_criteria.png")
    histories_figure(res, out / "track_test_histories.png")
    if plot is not None:
        criteria_figure(res, plot)
    if args.json:
        print(json.dumps(summary))
        return 0
    print(f"{m.name} at {speed:g} m/s ({3.6 * speed:.0f} km/h) over {route.length_m:.0f} m "
          f"({summary['track']['irregularities'] or 'no irregularities'}): f0 = {res.f0_hz:.2f} Hz ({res.f0_source})")
    for group, keys in GROUPS.items():
        verdict = summary["verdicts"][group]
        print(f"  {group}: {'-' if verdict is None else ('passed' if verdict else 'FAILED')}")
        for k in keys:
            c = res.criteria.get(k)
            if c is None:
                continue
            if c["value"] is None:
                print(f"    {k:18s} n/a ({c['what']})")
                continue
            mark = "" if c["passed"] is None else ("pass" if c["passed"] else "FAIL")
            lim = "" if c["limit"] is None else f" (limit {c['limit']:.4g} {c['unit']})"
            print(f"    {k:18s} {c['value']:10.4g} {c['unit']:6s}{lim} {mark}")
    print(f"  on-track test (stability and safety) {'passed' if summary['passed'] else 'FAILED'}; "
          f"{res.realtime_factor:.1f}x real time ({res.sim.t[-1]:.1f} s simulated in {res.wall_time_s:.1f} s)")
    for n in res.notes:
        print(f"  note: {n}")
    print(f"  wrote {out / 'track_test.csv'}, {out / 'criteria.json'} and figures in {out}")
    return 0
