"""Figures (matplotlib, Agg backend: no display needed)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
from pathlib import Path

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np


def damping_vs_speed(result, path: str) -> None:
    """Least-damped mode's damping ratio and root locus versus speed, crossings marked.

    A damping ratio exists only for an oscillatory mode: where the least-damped mode is non-oscillatory (a real
    eigenvalue) the left panel marks the speed separately instead of plotting it as zeta = 1."""
    lam = np.array([m.eigenvalue for m in result.grid_modes])
    osc = np.abs(lam.imag) > 1e-9
    z_osc = np.array([np.nan if q is None else q.damping_ratio for q in result.grid_oscillatory])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.8))
    # the least-damped *oscillatory* mode (the hunting mode near V_c) on its own line: where a real eigenvalue is
    # the least damped, plotting the least-damped mode alone hid the hunting mode's approach to zero damping
    a1.plot(result.speeds, z_osc, "b-", label="least-damped oscillatory mode")
    if np.any(~osc):
        a1.plot(result.speeds[~osc], np.zeros((~osc).sum()), "x", color="0.4", ms=4,
                label="a real eigenvalue is the least damped there (no damping ratio)")
    a1.axhline(0, color="k", lw=0.8)
    for c in result.crossings:
        a1.axvline(c.speed_mps, color="r", ls="--", lw=0.8)
        a1.annotate(f"{c.speed_mps:.2f} m/s", (c.speed_mps, 0), rotation=90, va="bottom", fontsize=8)
    if result.critical_speed_mps is not None:
        a1.plot([], [], "r--", lw=0.8, label=f"V_c = {result.critical_speed_mps:.2f} m/s "
                                             f"({3.6 * result.critical_speed_mps:.0f} km/h), "
                                             f"{result.frequency_hz:.2f} Hz")
    a1.set_xlabel("speed V (m/s)")
    a1.set_ylabel("damping ratio zeta (-)")
    a1.set_title(f"{result.model}: linear stability")
    # below the axes: a legend inside covered the curve near V_c
    a1.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=1)
    a1.grid(True)
    sc = a2.scatter(lam.real, lam.imag / (2 * np.pi), c=result.speeds, cmap="viridis", s=10)
    a2.axvline(0, color="k", lw=0.8)
    a2.set_xlabel("real part (1/s)")
    a2.set_ylabel("frequency (Hz)")
    a2.set_title("root locus of the least-damped mode")
    fig.colorbar(sc, ax=a2, label="V (m/s)")
    a2.grid(True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def simulation_figures(res, outdir) -> list[str]:
    """Thesis-style figures of a simulation: lateral and yaw time histories, phase portraits, rail
    displacements and (for the vehicle) the carbody response.  Returns the files written."""

    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    files = []
    structure = res.structure
    wheelsets = structure.wheelsets

    def save(fig, name):
        fig.tight_layout()
        p = out / name
        fig.savefig(p, dpi=100)
        plt.close(fig)
        files.append(str(p))

    title = f"{res.model}, V = {res.parameters['V']:g} m/s ({res.status})"
    fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for w in wheelsets:
        axs[0].plot(res.t, 1e3 * res.x[:, w.lateral], label=w.label)
        axs[1].plot(res.t, 1e3 * res.x[:, w.yaw], label=w.label)
    for b, ls in zip(structure.bodies_of("truck_frame"), ("--", ":", "-.", (0, (5, 1, 1, 1))), strict=False):
        if "y" in b.coordinates:  # each frame its own dash, so the legend tells them apart
            axs[0].plot(res.t, 1e3 * res.x[:, b.coordinates["y"]], color="k", ls=ls, lw=0.8, label=b.label)
    clearances = {w.flange_clearance for w in wheelsets if w.flange_clearance}
    y_fc = clearances.pop() if len(clearances) == 1 else None
    y_fc = res.parameters.get(y_fc) if isinstance(y_fc, str) else y_fc  # a parameter's name, or metres
    if y_fc:
        for s in (1, -1):
            axs[0].axhline(s * 1e3 * y_fc, color="r", lw=0.6, ls=":",
                           label=f"flange clearance +-{1e3 * y_fc:.3g} mm" if s == 1 else None)
    _two_panels(axs, "lateral displacement (mm)", "yaw angle (mrad)", title)
    save(fig, "time_histories.png")

    fig, axs = plt.subplots(1, 2, figsize=(10, 4.5))
    for w in wheelsets:
        axs[0].plot(1e3 * res.x[:, w.lateral], res.x[:, w.lateral_rate], lw=0.7, label=w.label)
        axs[1].plot(1e3 * res.x[:, w.yaw], res.x[:, w.yaw_rate], lw=0.7, label=w.label)
    axs[0].set_xlabel("lateral displacement (mm)")
    axs[0].set_ylabel("lateral velocity (m/s)")
    axs[1].set_xlabel("yaw angle (mrad)")
    axs[1].set_ylabel("yaw rate (rad/s)")
    axs[0].set_title("lateral phase portrait")
    axs[1].set_title("yaw phase portrait")
    for a in axs:
        a.grid(True)
        a.legend(fontsize=7, loc="best")
    save(fig, "phase_portraits.png")

    on_rails = [w for w in wheelsets if w.rail_left is not None]
    if on_rails:
        fig, axs = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
        for w in on_rails:
            axs[0].plot(res.t, 1e6 * res.x[:, w.rail_left], lw=0.7, label=f"under {w.label}")
            axs[1].plot(res.t, 1e6 * res.x[:, w.rail_right], lw=0.7)
        axs[0].set_ylabel("left rail lateral displacement (um)")
        axs[1].set_ylabel("right rail lateral displacement (um)")
        axs[1].set_xlabel("time (s)")
        axs[0].legend(fontsize=7)
        for a in axs:
            a.grid(True)
        save(fig, "rail_displacements.png")

    car = structure.carbody
    if car is not None and {"y", "psi", "phi"} <= set(car.coordinates):
        fig, axs = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        axs[0].plot(res.t, 1e3 * res.x[:, car.coordinates["y"]])
        axs[1].plot(res.t, 1e3 * res.x[:, car.coordinates["psi"]])
        axs[2].plot(res.t, 1e3 * res.x[:, car.coordinates["phi"]])
        axs[0].set_ylabel("carbody lateral (mm)")
        axs[1].set_ylabel("carbody yaw (mrad)")
        axs[2].set_ylabel("carbody roll (mrad)")
        axs[2].set_xlabel("time (s)")
        for a in axs:
            a.grid(True)
        save(fig, "carbody.png")
    if any("z" in b.coordinates for b in structure.bodies):
        _vertical_figure(res, save, title)
    return files


def _vertical_figure(res, save, title: str) -> None:
    """A three-dimensional vehicle's vertical response: every wheel's load Q (kN) and the bodies' bounce (mm)."""
    structure = res.structure
    fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for w in structure.wheelsets:
        for side, ls in (("L", "-"), ("R", "--")):
            k = w.outputs.get(f"Q_{side}")
            if k is not None:
                axs[0].plot(res.t, 1e-3 * res.y[:, k], ls=ls, lw=0.7, label=f"{w.label} {side}")
    for b in structure.bodies:
        if "z" in b.coordinates and b.kind != "wheelset":
            axs[1].plot(res.t, 1e3 * res.x[:, b.coordinates["z"]], lw=0.8, label=b.label)
    _two_panels(axs, "wheel load Q (kN)", "bounce from the loaded equilibrium (mm)", title)
    save(fig, "vertical.png")


def _two_panels(axs, upper: str, lower: str, title: str) -> None:
    """Labels, grid and legends of two time histories one above the other."""
    axs[0].set_ylabel(upper)
    axs[1].set_ylabel(lower)
    axs[1].set_xlabel("time (s)")
    axs[0].set_title(title)
    for a in axs:
        a.grid(True)
        # beside the axes: inside, a legend hides the curves it names
        a.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))


def bifurcation_diagram(branch, path: str, answer: tuple[float | None, str] | None = None) -> None:
    """Limit-cycle amplitude versus speed: stable solid, unstable dashed; Hopf, folds and a grazing end marked;
    ``answer`` (speed m/s, how): the command's nonlinear critical speed, marked where it is not the branch's own
    (the ramp's, below a fold a run did not stop at)."""
    fig, ax = plt.subplots(figsize=(10, 4.8))
    V = np.array([q.speed_mps for q in branch.points])
    A = np.array([1e3 * q.amplitude_m for q in branch.points])
    st = np.array([q.stable for q in branch.points])
    for k in range(len(V) - 1):
        ax.plot(V[k:k + 2], A[k:k + 2], "b-" if st[k] and st[k + 1] else "r--", lw=1.6)
    ax.plot([min(V.min(), branch.hopf_speed_mps) * 0.95, branch.hopf_speed_mps], [0, 0], "b-", lw=1.6)
    ax.plot([branch.hopf_speed_mps, max(V.max(), branch.hopf_speed_mps) * 1.02], [0, 0], "r--", lw=1.6)
    # a branch followed from a run does not start at the Hopf point, whose type it then does not know
    kind = "linear critical speed" if branch.origin == "run" else branch.hopf
    ax.plot(branch.hopf_speed_mps, 0, "ko", label=f"Hopf ({kind}) {branch.hopf_speed_mps:.2f} m/s")
    for f in branch.folds_mps:
        ax.axvline(f, color="g", ls=":", label=f"fold {f:.2f} m/s")
    if getattr(branch, "grazing_mps", None) is not None:
        # a grazing the cycle survived (it goes on in tread contact) is not where the branch ends
        what = ("branch ends: flange contact lost" if getattr(branch, "ends_at_grazing", False)
                else "a wheel's flange contact ends, cycle persists")
        ax.axvline(branch.grazing_mps, color="darkorange", ls="-.",
                   label=f"{what} (grazing, extrapolated) {branch.grazing_mps:.2f} m/s")
    marks = {"period_doubling": ("s", "period doubling"), "torus": ("D", "torus (Neimark-Sacker)")}
    for v, kind in getattr(branch, "secondary", []):
        k = int(np.argmin(np.abs(V - v)))
        sym, name = marks[kind]
        ax.plot(V[k], A[k], sym, color="m", ms=7, label=f"{name} {v:.2f} m/s")
    per = [q.wheelset_amplitudes_m for q in branch.points]
    if per and all(a is not None for a in per) and len(per[0]) > 1:
        W = 1e3 * np.array(per)
        for j in range(W.shape[1]):  # every wheelset's amplitude, thin, to see which one hunts most
            ax.plot(V, W[:, j], lw=0.7, alpha=0.7, marker=".", ms=3, label=f"w{j + 1}, its own amplitude")
    ax.plot([], [], "b-", lw=1.6, label="stable: cycles, and the centred equilibrium at 0")
    ax.plot([], [], "r--", lw=1.6, label="unstable")
    if branch.nonlinear_critical_speed_mps is not None:
        v = branch.nonlinear_critical_speed_mps
        k = int(np.argmin(np.abs(V - v)))
        ax.plot(V[k], A[k], "*", color="k", ms=11, label=f"lowest stable cycle {v:.2f} m/s")
    if answer is not None and answer[0] is not None and answer[0] != branch.nonlinear_critical_speed_mps:
        ax.axvline(answer[0], color="k", lw=1.6, label=f"nonlinear critical speed {answer[0]:.2f} m/s "
                                                       f"({answer[1]})")
    ax.set_xlabel("speed V (m/s)")
    ax.set_ylabel(f"limit-cycle amplitude of {branch.amplitude_wheelset or 'w1'}, lateral (mm)")
    ax.set_title(f"{branch.model}: periodic orbits", fontsize=10)
    ax.grid(True)
    # beside the axes: inside, the legend covered the branch
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def semi_active_figure(rows: list[dict], tradeoff: list[dict], path: str) -> None:
    """Left: onset and flange-hunting speeds versus the yaw threshold of eq 5.2 (thesis Table 5-2).  Right: the
    yardstick -- the passive trade-off curve (linear onset vs constant k_px, plotted against the fraction of
    time stiff it corresponds to) with every law placed at its measured fraction of time stiff."""
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.6))
    rows = [r for r in rows if r.get("target", "k_px") == "k_px"]   # the yardstick is a k_px curve
    yaw = [r for r in rows if r["law"] == "relative_yaw"]
    th = [1e3 * float(r["threshold_rad"]) for r in yaw]
    for key, style, label in (("onset_speed_mps", "o-", "onset (centre unstable)"),
                              ("flange_hunting_speed_mps", "s-", "flange hunting")):
        axs[0].plot(th, [np.nan if r[key] is None else r[key] for r in yaw], style, label=label)
    for r in rows:
        if r["law"].startswith("passive"):
            axs[0].axhline(r["onset_speed_mps"] or np.nan, ls=":", lw=0.8, color="gray")
    axs[0].set_xlabel("yaw threshold |psi_w - psi_f| (mrad)")
    axs[0].set_ylabel("speed (m/s)")
    axs[0].set_title("eq 5.2: k_px 2.85e5 -> 2.85e6 N/m above the threshold (dotted: passive)")
    axs[0].legend(fontsize=8)
    axs[0].grid(True)
    f = [t["fraction_stiff"] for t in tradeoff]
    axs[1].plot(f, [t["onset_speed_mps"] for t in tradeoff], "k-", lw=2, label="passive constant k_px (linear onset)")
    style = {"relative_yaw": ("o", "C0", "eq 5.2"), "lateral": ("^", "C1", "eq 5.1"),
             "yaw_work": ("D", "C2", "yaw work")}
    for r in rows:
        frac = r["fraction_stiff"]
        if r["law"] not in style or frac is None or frac != frac:
            continue
        mk, col, short = style[r["law"]]
        thr = r["threshold_rad"] if r["threshold_rad"] not in ("", None) else r["threshold_m"]
        unit = " mm" if r["law"] == "lateral" else " mrad"
        axs[1].plot(frac, r["onset_speed_mps"] or np.nan, mk, color=col, mfc="none")
        axs[1].plot(frac, r["flange_hunting_speed_mps"] or np.nan, mk, color=col)
        axs[1].annotate(f"{short} {1e3 * float(thr):g}{unit}", (frac, r["flange_hunting_speed_mps"] or np.nan),
                        fontsize=6, xytext=(4, 2), textcoords="offset points")
    for mk, col, short in style.values():
        axs[1].plot([], [], mk, color=col, label=f"{short}: flange hunting (open: onset)")
    axs[1].set_xlabel("fraction of time stiff (-)")
    axs[1].set_ylabel("speed (m/s)")
    axs[1].set_title("yardstick: laws against the passive trade-off")
    axs[1].legend(fontsize=7, loc="lower right")
    axs[1].grid(True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
