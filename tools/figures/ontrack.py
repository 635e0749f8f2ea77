"""Figures of a simulated on-track test (matplotlib, Agg): the criteria along the track with their limits, and
the time histories behind them."""

from __future__ import annotations

import numpy as np

from railhunt.tools.figures.agg import plt

_PANELS = (("sum_Y_rms", "Sigma Y rms, f0 +- 2 Hz, 100 m (kN)", 1e-3),
           ("bogie_accel_rms", "bogie-frame accel. rms, f0 +- 2 Hz, 100 m (m/s^2)", 1.0),
           ("Y_over_Q_2m", "Y/Q, 2 m mean (-)", 1.0),
           ("sum_Y_2m", "|Sigma Y|, 2 m mean (kN)", 1e-3))


def criteria_figure(res, path) -> None:
    """One panel per EN 14363 criterion: every wheel's/axle's/bogie's windowed value along the track, the limit,
    and the worst value marked; pass/fail in each title; the ride panel: the carbody lateral acceleration along
    the track with Sperling's Wz and its limit; each group's verdict in the title."""
    fig, axes = plt.subplots(3, 2, figsize=(12, 10))
    for ax, (key, label, scale) in zip(axes.ravel()[:4], _PANELS, strict=True):
        c = res.criteria[key]
        series = res.windows.get(key, {})
        for name, (x, v) in series.items():
            ax.plot(x, v * scale, lw=0.9, label=name)
        if c["value"] is None:
            ax.text(0.5, 0.5, c["what"], ha="center", va="center", transform=ax.transAxes)
        else:
            ax.axhline(c["limit"], color="r", ls="--", lw=1.2, label=f"limit {c['limit']:.3g} {c['unit']}")
            if c["at_m"] is not None:
                ax.plot([c["at_m"]], [c["value"]], "kv", ms=8, label=f"worst {c['value']:.3g} {c['unit']}")
        verdict = "" if c["passed"] is None else (" - passed" if c["passed"] else " - FAILED")
        ax.set_title(f"{c.get('group', '')}: {key}{verdict}", fontsize=10,
                     color="k" if c["passed"] is not False else "r")
        ax.set_ylabel(label, fontsize=8)
        ax.set_xlabel("distance along the track s (m)", fontsize=8)
        ax.grid(True)
        if series or c["value"] is not None:
            ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(0.0, -0.18), ncol=3)
    _ride_panel(axes[2, 0], res)
    axes[2, 1].axis("off")
    verdicts = res.as_dict()["verdicts"]
    axes[2, 1].text(0.0, 0.9, "\n".join(f"{g}: {'-' if v is None else ('passed' if v else 'FAILED')}"
                                        for g, v in verdicts.items()), va="top", fontsize=11,
                    transform=axes[2, 1].transAxes)
    fig.suptitle(f"{res.model} at {res.speed_mps:.2f} m/s ({3.6 * res.speed_mps:.0f} km/h), f0 = {res.f0_hz:.2f} Hz: "
                 f"EN 14363 running behaviour", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _ride_panel(ax, res) -> None:
    """Carbody lateral acceleration (m/s^2) along the track, Sperling's Wz (-) against its limit in the title."""
    c = res.criteria.get("sperling_Wz", {"value": None, "what": "no ride index"})
    sig = res.signals
    if "accel_carbody_m/s2" in sig:
        ax.plot(sig["s_m"], sig["accel_carbody_m/s2"], lw=0.5, color="0.3", label="carbody lateral acceleration")
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(0.0, -0.18))
    if c["value"] is None:
        ax.set_title(f"ride: {c['what']}", fontsize=10)
    else:
        verdict = "passed" if c["passed"] else "FAILED"
        ax.set_title(f"ride: sperling_Wz {c['value']:.2f} (limit {c['limit']:.2f}) - {verdict}", fontsize=10,
                     color="k" if c["passed"] else "r")
    ax.set_xlabel("distance along the track s (m)", fontsize=8)
    ax.set_ylabel("carbody lateral acceleration (m/s^2)", fontsize=8)
    ax.grid(True)


def histories_figure(res, path) -> None:
    """Per wheelset: lateral displacement relative to the track centreline, Y/Q of both wheels, Sigma Y; and the
    frame/carbody lateral accelerations, against the distance s (m)."""
    sig = res.signals
    s = sig["s_m"]
    sim = res.sim
    st = sim.structure
    fig, axes = plt.subplots(4, 1, figsize=(11, 10), sharex=True)
    for w in st.wheelsets:
        axes[0].plot(s, 1e3 * sim.x[:, w.lateral], lw=0.7, label=w.label)
        axes[1].plot(s, sig[f"YQ_{w.body}_L_-"], lw=0.6, label=f"{w.label} left")
        axes[1].plot(s, sig[f"YQ_{w.body}_R_-"], lw=0.6, ls=":", label=f"{w.label} right")
        axes[2].plot(s, 1e-3 * sig[f"sum_Y_{w.body}_N"], lw=0.7, label=w.label)
    for k in sig:
        if k.startswith("accel_"):
            axes[3].plot(s, sig[k], lw=0.6, label=k[len("accel_"):-len("_m/s2")])
    c = res.criteria["Y_over_Q_2m"]
    axes[1].axhline(c["limit"], color="r", ls="--", lw=1, label=f"Y/Q limit {c['limit']:g}")
    axes[0].set_ylabel("lateral displacement y (mm)")
    axes[1].set_ylabel("Y/Q (-)")
    axes[2].set_ylabel("Sigma Y (kN)")
    axes[3].set_ylabel("lateral acceleration (m/s^2)")
    axes[3].set_xlabel("distance along the track s (m)")
    for ax in axes:
        ax.grid(True)
        ax.legend(fontsize=6, loc="upper right", ncol=2)
        ax.axvline(res.evaluated_from_m, color="0.5", lw=0.8)
    axes[0].set_title(f"{res.model} at {res.speed_mps:.2f} m/s: time histories (grey line: start of evaluation, "
                      f"after the fade-in)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def speed_sweep_figure(rows: list[dict], path, linear_mps: float | None = None) -> None:
    """Stability criterion value / limit against speed for each track, the linear critical speed marked."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for track in dict.fromkeys(r["track"] for r in rows):
        rr = [r for r in rows if r["track"] == track]
        v = np.array([r["speed_mps"] for r in rr])
        q = np.array([r["sum_Y_rms_ratio"] for r in rr])
        ax.plot(v, q, "o-", label=track)
    ax.axhline(1.0, color="r", ls="--", label="limit (ratio 1)")
    if linear_mps is not None:
        ax.axvline(linear_mps, color="k", ls=":", label=f"linear critical speed {linear_mps:.1f} m/s")
    ax.set_xlabel("speed V (m/s)")
    ax.set_ylabel("Sigma Y rms / limit (-)")
    ax.grid(True)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
