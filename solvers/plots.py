"""Figures (matplotlib, Agg backend: no display needed)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def damping_vs_speed(result, path: str) -> None:
    """Least-damped mode's damping ratio and root locus versus speed, crossings marked."""
    zeta = [m.damping_ratio for m in result.grid_modes]
    lam = np.array([m.eigenvalue for m in result.grid_modes])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    a1.plot(result.speeds, zeta, "b-")
    a1.axhline(0, color="k", lw=0.8)
    for c in result.crossings:
        a1.axvline(c.speed_mps, color="r", ls="--", lw=0.8)
        a1.annotate(f"{c.speed_mps:.2f} m/s", (c.speed_mps, 0), rotation=90, va="bottom", fontsize=8)
    a1.set_xlabel("speed V (m/s)")
    a1.set_ylabel("damping ratio of least-damped mode (-)")
    a1.set_title(f"{result.model}: linear stability")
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
