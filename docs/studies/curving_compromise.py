"""Issue 13, step 5: the stability/curving compromise of the primary longitudinal stiffness, on real track.

Two routes, each 600 m of tangent then a transition and a curve with its cant, on ERRI-low irregularities
(seed 0): R = 1200 m, 150 mm cant at 45 m/s (162 km/h, 108 mm cant deficiency) and R = 600 m, 150 mm at
30 m/s (108 km/h, 79 mm deficiency).  For passive soft (2.85e5 N/m) and stiff (2.85e6 N/m) k_px and the
eq 5.2 law (relative yaw, threshold 3 mrad, switching between the two) on the thesis vehicle: the stability
criteria on the whole run, and on the full curve the mean angle of attack, guiding force Sigma Y and wear
number T gamma of the leading wheelset.

Usage: python docs/studies/curving_compromise.py [OUT.md]
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from railhunt.solvers import load_model
from railhunt.solvers.control.laws import SwitchingLaw, controller
from railhunt.solvers.ontrack.run import run_track_test
from railhunt.solvers.track.inputs import track_inputs
from railhunt.solvers.track.irregularity import synthesise
from railhunt.solvers.track.route import load_route

ROUTE = """
[[segment]]
type = "tangent"
length_m = 600
[[segment]]
type = "transition"
length_m = 120
[[segment]]
type = "curve"
length_m = 500
radius_m = {radius}
cant_mm = 150
direction = "left"
"""
CASES = {"R 1200 m at 45 m/s": (1200.0, 45.0), "R 600 m at 30 m/s": (600.0, 30.0)}
K_LO, K_HI = 2.85e5, 2.85e6


def main() -> None:
    m = load_model("vehicle")
    lines = ["| route | k_px | sum_Y_rms kN (limit) | bogie accel m/s^2 | Y/Q 2 m | curve: angle of attack w1 mrad | "
             "curve: Sigma Y w1 kN | curve: T gamma w1 N | x real time |", "|---|---|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as td:
        for name, (radius, speed) in CASES.items():
            path = Path(td) / "route.toml"
            path.write_text(ROUTE.format(radius=radius))
            route = load_route(path)
            irr = synthesise("erri_low", route.length_m, seed=0)
            p = m.parameters({"V": speed})
            track = track_inputs(m, p, route, irr)
            for label in ("passive soft", "passive stiff", "eq 5.2 (3 mrad)"):
                u = m.u_default.copy()
                ctrl = None
                if label == "passive soft":
                    u[m.input_indices("k_px")] = K_LO
                elif label == "passive stiff":
                    u[m.input_indices("k_px")] = K_HI
                else:
                    ctrl = controller(m, SwitchingLaw("relative_yaw", K_LO, K_HI, threshold=3e-3), u)
                r = run_track_test(m, p, u, track, control=ctrl)
                c = r.criteria
                cs = r.curving_summary()["wheelsets"]["w1"]
                lines.append(f"| {name} | {label} | {c['sum_Y_rms']['value']:.2f} ({c['sum_Y_rms']['limit']:.1f}) | "
                             f"{c['bogie_accel_rms']['value']:.2f} | {c['Y_over_Q_2m']['value']:.3f} | "
                             f"{cs['angle_of_attack_mrad']:.2f} | {cs['sum_Y_kN']:.2f} | {cs['wear_number_N']:.1f} | "
                             f"{r.realtime_factor:.1f} |")
                print(lines[-1], flush=True)
    if len(sys.argv) > 1:
        Path(sys.argv[1]).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
