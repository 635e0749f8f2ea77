"""The figure of a parameter study: critical speed against the first grid parameter."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.studies.schema import Study, is_number
from railhunt.tools.figures.agg import plt


def plot_study(study: Study, rows: list[dict], path: str | Path) -> None:
    """Critical speed versus the study's first grid parameter, one curve per combination of the others (thesis
    Figures 2-27, 2-33, 2-43, 3-9, 3-13, 3-17, 3-20, 4-15); the thesis's printed values dotted."""
    keys = list(study.grid)
    numeric = [k for k in keys if all(is_number(v) for v in study.grid[k])]
    if not numeric:
        return  # nothing to put on an axis (a study over names only): results.csv holds everything
    xkey = numeric[0]
    others = [k for k in keys if k != xkey]
    model = load_model(study.model)

    def unit_of(k):
        u = model.unit_of(k)
        return f" {u}" if u not in (None, "-") else ""

    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in others), []).append(r)
    xs_all = [r[xkey] for r in rows]
    logx = min(xs_all) > 0 and max(xs_all) / min(xs_all) > 10
    plot = ax.semilogx if logx else ax.plot
    has_thesis = False
    for g, sub in groups.items():
        label = ", ".join(f"{k} = {v:g}{unit_of(k)}" if is_number(v) else f"{v}"
                          for k, v in zip(others, g, strict=True)) or None
        vals = [np.nan if r["critical_speed_mps"] in (None, "") else r["critical_speed_mps"] for r in sub]
        line = plot([r[xkey] for r in sub], vals, "o-", label=label)[0]
        if rows[0]["method"] == "track-test":  # the theory's answer beside the standard's
            plot([r[xkey] for r in sub], [np.nan if r["linear_critical_speed_mps"] is None
                                          else r["linear_critical_speed_mps"] for r in sub], "--",
                 color=line.get_color(), alpha=0.5)
        th = [r["thesis_critical_speed_mps"] for r in sub]
        if any(t is not None and t == t for t in th):
            has_thesis = True
            plot([r[xkey] for r in sub], [np.nan if t is None else t for t in th], "s:", color=line.get_color(),
                 alpha=0.6)
    ax.set_xlabel(f"{xkey} ({model.unit_of(xkey) or '-'})")
    # the line styles' meaning in the legend itself, and only for what is drawn
    ax.plot([], [], "ko-", label=f"{rows[0]['method']} method")
    if has_thesis:
        ax.plot([], [], "ks:", alpha=0.6, label="the thesis's printed value")
    if rows[0]["method"] == "track-test":
        ax.plot([], [], "k--", alpha=0.5, label="linear critical speed")
        ax.set_ylabel("speed failing the EN 14363 stability criterion (m/s)")
    else:
        ax.set_ylabel("critical speed (m/s)")
    ax.set_title(f"{study.name}: {study.model}", fontsize=10)
    ax.grid(True, which="both")
    ax.legend(fontsize=6 if len(groups) > 8 else 8, ncol=2 if len(groups) > 8 else 1, loc="upper left",
              bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
