"""The thesis-5-2 style report of a semi-active study: threshold table, passive yardstick, the 35 m/s case."""

from __future__ import annotations

import json as _json

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.control.laws import SwitchingLaw, controller
from railhunt.solvers.control.semiactive import passive_tradeoff
from railhunt.solvers.dynamics.simulate import simulate


def report_semi_active(st, rows, out, wall_s: float) -> int:
    """thesis-5-2 style report: the threshold table, the passive yardstick and the 35 m/s case (Figs 5-1/5-2)."""
    # deferred: matplotlib (0.4 s) only when a figure is asked for
    from railhunt.tools.figures.dynamics import semi_active_figure, simulation_figures

    m = load_model(st.model)
    fixed = st.fixed
    u, p = m.split_settings({"k_py": fixed["k_py"]})
    trade = passive_tradeoff(m, p, u, fixed["k_lo"], fixed["k_hi"])
    (out / "passive_tradeoff.json").write_text(_json.dumps(trade, indent=1))
    semi_active_figure(rows, trade, str(out / "semi_active.png"))
    law = SwitchingLaw("relative_yaw", fixed["k_lo"], fixed["k_hi"], threshold=0.003)
    q = m.with_speed(p, 35.0)
    r = simulate(m, q, t_end=10.0, control=controller(m, law, u))
    figs = simulation_figures(r, out / "fig5-1_35mps_3mrad")
    failed = [r for r in rows if r["error"]]
    print(f"{st.name}: {len(rows)} cases ({len(failed)} failed) in {wall_s:.1f} s -> {out / 'results.csv'}, "
          f"{out / 'semi_active.png'}, {len(figs)} figures of the 35 m/s case")

    def f(v, scale=1.0, unit=""):
        return "-" if v is None or v != v else f"{scale * v:.2f}{unit}"

    def yardstick(frac):
        # the passive onset at the same fraction of time stiff (the trade-off curve, interpolated)
        if frac is None or frac == "" or frac != frac:
            return None
        return float(np.interp(frac, [t["fraction_stiff"] for t in trade], [t["onset_speed_mps"] for t in trade]))

    print(f"  {'law':13s} {'threshold':>10s} {'onset':>8s} {'flange':>8s} {'amplitude':>10s} {'stiff':>6s} "
          f"{'passive at same stiff share':>28s}")
    for row in rows:
        thr = row["threshold_rad"] if row["threshold_rad"] != "" else row["threshold_m"]
        on_kpx = row.get("target", "k_px") == "k_px"
        name = row["law"] if on_kpx else f"{row['law']} ({row['target']})"
        print(f"  {name:13s} {thr!s:>10s} {f(row['onset_speed_mps']):>8s} "
              f"{f(row['flange_hunting_speed_mps']):>8s} {f(row['bounded_amplitude_m'], 1e3, ' mm'):>10s} "
              f"{f(row['fraction_stiff']):>6s} {f(yardstick(row['fraction_stiff']) if on_kpx else None):>28s}"
              + (f"  ERROR {row['error']}" if row["error"] else ""))
    print("  passive trade-off (fraction stiff -> linear onset m/s): "
          + ", ".join(f"{t['fraction_stiff']:.2f}->{f(t['onset_speed_mps'])}" for t in trade))
    return 1 if failed else 0
