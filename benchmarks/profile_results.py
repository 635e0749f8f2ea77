"""Results (not a test): the thesis's wheelset, truck and vehicle on real profiles (issue 12, step 5).

For each profile pair the models are generated from the shipped S1002 specs with the pair changed (into a
temporary models folder), then: the linear critical speed, the thesis method's nonlinear critical speed, and the
pair's equivalent conicity at 1 and 3 mm (EN 15302 Annex B, rolling wheelset, the models' wheel radius and load).
Prints a markdown table and the V_c * sqrt(tan gamma_e) check (Klingel: V_c ~ tan(gamma_e)^-1/2 for a wheelset).

Usage: python benchmarks/profile_results.py [--no-nonlinear]
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

PAIRS = {
    "S1002 / UIC60 1:40": 'wheel = "S1002", rail = "UIC60", inclination = "1:40"',
    "S1002 / UIC60 1:20": 'wheel = "S1002", rail = "UIC60", inclination = "1:20"',
    "R-UIC519-A / S-UIC519-A 1:20": 'wheel = "R-UIC519-A", rail = "S-UIC519-A", inclination = "1:20"',
    "R-UIC519-B / S-UIC519-A 1:20": 'wheel = "R-UIC519-B", rail = "S-UIC519-A", inclination = "1:20"',
    "R-UIC519-H / S-UIC519-A 1:20": 'wheel = "R-UIC519-H", rail = "S-UIC519-A", inclination = "1:20"',
    "R-UIC519-I / S-UIC519-A 1:20": 'wheel = "R-UIC519-I", rail = "S-UIC519-A", inclination = "1:20"',
}
COMMON = 'gauge = 1.435, back_to_back = 1.360, radius = 0.3556, load = 58600.0, creep = "kalker"'
KINDS = ("wheelset", "truck", "vehicle")


def _generate(args):
    from railhunt.modelgen.emit import writer as emit

    spec_file, root = args
    emit.regenerate(spec_file, None, target_root=Path(root), log=lambda s: None)
    return spec_file


def _analyse(args):
    name, nonlinear = args
    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics.critical import critical_speeds
    from railhunt.solvers.dynamics.nonlinear import thesis_method

    m = load_model(name)
    lin = critical_speeds(m, m.p_default, m.u_default)
    vc = lin.critical_speed_mps
    vn = None
    if nonlinear and vc is not None:
        try:
            vn = thesis_method(m, m.p_default, m.u_default, guess=vc).critical_speed_mps
        except Exception as e:  # noqa: BLE001 - reported in the table, the other models go on
            vn = f"failed ({type(e).__name__})"
    return name, vc, vn


def _conicity(pair_text: str) -> tuple[float, float]:
    from railhunt.solvers.wheelrail import conicity as co
    from railhunt.solvers.wheelrail import contact_geometry as cg
    from railhunt.solvers.wheelrail import profile_io as pio

    kv = dict(item.split(" = ") for item in pair_text.split(", "))
    w = pio.load(kv["wheel"].strip('"'), "wheel")
    r = pio.load(kv["rail"].strip('"'), "rail")
    incl = pio.parse_inclination(kv["inclination"].strip('"'))
    p = cg.pair(w, w, r, r, cg.Setup(inclination=incl, radius_left_m=0.3556, radius_right_m=0.3556, load_n=58600.0))
    ys = np.arange(-0.01, 0.01 + 1e-9, 5e-5)
    dr = np.array([s.delta_r_m for s in cg.table(p, ys)])
    res = co.conicity(ys, dr, [0.001, 0.003])
    return res[0].tan_gamma_e, res[1].tan_gamma_e


def main() -> None:
    nonlinear = "--no-nonlinear" not in sys.argv
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as td:
        root = Path(td) / "models"
        root.mkdir()
        specs, names = [], {}
        for k, (label, text) in enumerate(PAIRS.items()):
            for kind in KINDS:
                name = f"{kind}_p{k}"
                f = Path(td) / f"{name}.toml"
                f.write_text(f'extends = "{kind}_s1002"\nname = "{name}"\nprofile = {{ {text}, {COMMON} }}\n')
                specs.append(str(f))
                names[(label, kind)] = name
        os.environ["RAILHUNT_MODELS"] = str(root)
        with ProcessPoolExecutor(2) as ex:
            list(ex.map(_generate, [(s, str(root)) for s in specs]))
        t_gen = time.perf_counter() - t0
        todo = [(n, nonlinear) for n in names.values()] + [(k, nonlinear) for k in KINDS]
        with ProcessPoolExecutor(2) as ex:
            res = {n: (vc, vn) for n, vc, vn in ex.map(_analyse, todo)}
    cones = {label: _conicity(text) for label, text in PAIRS.items()}
    print(f"generated {len(specs)} models in {t_gen:.0f} s; total {time.perf_counter() - t0:.0f} s")
    print()
    print("| profile pair | tan ge 1 mm | tan ge 3 mm | wheelset V_c lin / thesis (m/s) | truck | vehicle |")
    print("|---|---|---|---|---|---|")

    def cell(v):
        vc, vn = v
        a = "-" if vc is None else f"{vc:.2f}"
        b = "-" if vn is None else vn if isinstance(vn, str) else f"{vn:.2f}"
        return f"{a} / {b}"

    print(f"| thesis new wheel (closed form, 1:8 tread) | 0.125 | 0.125 | {cell(res['wheelset'])} | "
          f"{cell(res['truck'])} | {cell(res['vehicle'])} |")
    for label in PAIRS:
        c1, c3 = cones[label]
        print(f"| {label} | {c1:.4f} | {c3:.4f} | {cell(res[names[(label, 'wheelset')]])} | "
              f"{cell(res[names[(label, 'truck')]])} | {cell(res[names[(label, 'vehicle')]])} |")
    print()
    print("V_c * sqrt(tan ge(3 mm)) of the wheelset (constant if V_c ~ tan ge^-1/2):")
    for label in PAIRS:
        vc = res[names[(label, "wheelset")]][0]
        if vc:
            print(f"  {label}: {vc * np.sqrt(cones[label][1]):.2f} m/s (1 mm: {vc * np.sqrt(cones[label][0]):.2f})")
    print(f"  thesis new wheel: {res['wheelset'][0] * np.sqrt(0.125):.2f}")


if __name__ == "__main__":
    main()
