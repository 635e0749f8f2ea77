"""Figures of a profile pair's contact geometry and equivalent conicity (matplotlib, Agg)."""

from __future__ import annotations

import math

import numpy as np

from railhunt.solvers.wheelrail import contact_geometry as cg
from railhunt.tools.figures.agg import plt


def _series(steps, side, attr):
    return np.array([getattr(cg.first_point(s, side), attr) for s in steps])


def contact_geometry_figure(p: cg.Pair, steps: list[cg.Step], events: list[cg.Event], title: str,
                            path: str) -> None:
    """The right wheel on its rail with the contact points across y; Delta r(y); contact angle and rolling radius
    versus y; jumps marked."""
    y_mm = np.array([s.y_m for s in steps]) * 1e3
    fig, ax = plt.subplots(2, 2, figsize=(12, 8.5))
    a = ax[0, 0]
    rail, wheel = p.rails["right"], p.wheels["right"]
    c0 = min(steps, key=lambda s: abs(s.y_m))
    a.plot(rail.Y * 1e3, rail.Z * 1e3, "k-", lw=1.2, label="right rail (inclined, placed)")
    _, Yp, Zp = cg.effective_wheel(wheel, c0.yaw_rad)
    h = cg.first_point(c0, "right")
    zw = Zp - np.interp(h.y_track_m - c0.y_m, Yp, Zp) + h.z_track_m
    a.plot((Yp + c0.y_m) * 1e3, zw * 1e3, "b-", lw=1.0, label=f"right wheel at y = {c0.y_m * 1e3:.2f} mm")
    pts = [(s.y_m, c) for s in steps for c in s.right]
    sc = a.scatter([c.y_track_m * 1e3 for _, c in pts], [c.z_track_m * 1e3 for _, c in pts],
                   c=[y * 1e3 for y, _ in pts], cmap="coolwarm", s=9, zorder=3, label="contact points on the rail")
    fig.colorbar(sc, ax=a, label="wheelset lateral displacement y (mm)")
    a.set_xlim(rail.Y.min() * 1e3 - 5, rail.Y.max() * 1e3 + 5)
    a.set_ylim(rail.Z.min() * 1e3 - 2, rail.Z.max() * 1e3 + 12)
    a.set_aspect("equal", adjustable="box")
    a.set_xlabel("track lateral coordinate Y (mm, towards the right rail)")
    a.set_ylabel("height Z (mm)")
    a.set_title("right wheel and rail, contact points across y")
    a.legend(fontsize=7, loc="upper left")
    a.grid(True, lw=0.4)

    a = ax[0, 1]
    a.plot(y_mm, np.array([s.delta_r_m for s in steps]) * 1e3, "b.-", ms=3, lw=1, label="Δr = r_right − r_left")
    for e in events:
        if e.kind == "jump":
            a.axvline(e.y_m * 1e3, color="r", ls=":", lw=0.8)
    a.plot([], [], "r:", lw=0.8, label="contact-point jump")
    a.set_xlabel("wheelset lateral displacement y (mm)")
    a.set_ylabel("rolling-radius difference Δr (mm)")
    a.set_title("rolling-radius difference")
    a.legend(fontsize=8)
    a.grid(True, lw=0.4)

    a = ax[1, 0]
    for side, style in (("right", "b.-"), ("left", "g.-")):
        a.plot(y_mm, np.degrees(_series(steps, side, "angle_rad")), style, ms=3, lw=1, label=f"{side} wheel")
    two = [(s.y_m * 1e3, math.degrees(c.angle_rad)) for s in steps for side in ("left", "right")
           for c in getattr(s, side) if len(getattr(s, side)) > 1]
    if two:
        a.plot(*zip(*two, strict=True), "o", mfc="none", color="m", ms=5, label="patch of a two-point contact")
    a.set_xlabel("wheelset lateral displacement y (mm)")
    a.set_ylabel("contact angle δ (degrees)")
    a.set_title("contact angle (first contact point)")
    a.legend(fontsize=8)
    a.grid(True, lw=0.4)

    a = ax[1, 1]
    for side, style in (("right", "b.-"), ("left", "g.-")):
        a.plot(y_mm, _series(steps, side, "radius_m") * 1e3, style, ms=3, lw=1, label=f"{side} wheel")
    a.set_xlabel("wheelset lateral displacement y (mm)")
    a.set_ylabel("rolling radius r (mm)")
    a.set_title("rolling radius (first contact point)")
    a.legend(fontsize=8)
    a.grid(True, lw=0.4)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def conicity_figure(y: np.ndarray, dr: np.ndarray, results, at_3mm: float | None, title: str, path: str) -> None:
    """tan(gamma_e) versus amplitude by both methods with the 3 mm value marked; Delta r(y) beside it."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.6))
    amp = np.array([r.amplitude_m for r in results]) * 1e3
    a1.plot(amp, [r.tan_gamma_e for r in results], "bo-", ms=4, label="kinematic wheelset (EN 15302 Annex B)")
    a1.plot(amp, [r.tan_gamma_e_regression for r in results], "gs--", ms=4,
            label="linear regression of Δr (EN 15302 Annex C)")
    if at_3mm is not None:
        a1.plot([3.0], [at_3mm], "r*", ms=14, label=f"tan γe(ŷ = 3 mm) = {at_3mm:.4f}")
    a1.set_xlabel("amplitude of the wheelset's lateral motion ŷ (mm)")
    a1.set_ylabel("equivalent conicity tan γe (-)")
    a1.set_title("equivalent conicity")
    a1.legend(fontsize=8)
    a1.grid(True, lw=0.4)
    a2.plot(y * 1e3, dr * 1e3, "b-", lw=1.2, label="Δr(y)")
    if at_3mm is not None:
        a2.plot(y * 1e3, 2 * at_3mm * y * 1e3, "r--", lw=0.8, label="2 tan γe(3 mm) y")
    a2.set_xlabel("wheelset lateral displacement y (mm)")
    a2.set_ylabel("rolling-radius difference Δr (mm)")
    a2.set_title("rolling-radius difference")
    a2.legend(fontsize=8)
    a2.grid(True, lw=0.4)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
