"""The manifest's ``structure`` block: what each state, input and output of a generated model is.

The generator knows the bodies it assembled: every state is tagged with its body and coordinate when the layout
creates it, every per-wheelset input and output with its wheelset and role, and this block is written from
those tags (``solvers/runtime/structure.py`` reads it), never decoded from names.  Indices are 0-based positions
in the model's state, input and output vectors.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Thesis run lengths of the nonlinear method (s): sections 2.3.2.1 (wheelset), 3.3.1 and 4.3.1.
RUN_LENGTH_S = {"wheelset": 50.0, "truck": 10.0, "vehicle": 10.0}
#: The thesis disturbance of a hunting run (sections 2.3.2.1, 3.3.1, 4.3.1; MODEL_NOTES.md): lateral 6.35 mm on a
#: truck's leading wheelset (the single wheelset's), 3 mm on the others, with 1 mrad of yaw and 0.01 m/s lateral
#: velocity on each
THESIS_DISTURBANCE = {"lead_m": 0.00635, "trail_m": 0.003, "yaw_rad": 0.001, "rate_mps": 0.01}


def thesis_disturbance(leading: bool) -> tuple[float, float, float]:
    """(lateral m, yaw rad, lateral velocity m/s) of one wheelset in the thesis disturbance."""
    d = THESIS_DISTURBANCE
    return d["lead_m"] if leading else d["trail_m"], d["yaw_rad"], d["rate_mps"]


#: the per-wheelset outputs the runtime looks up by role
WHEELSET_OUTPUT_ROLES = ("Y_L", "Q_L", "Y_R", "Q_R", "YQ_L", "YQ_R", "TG_L", "TG_R")


@dataclass(frozen=True)
class Body:
    """A body of the assembly as the structure names it: ``w1``, ``rail_L1``, ``f1``, ``b1``, ``c``."""

    name: str
    kind: str                 # "wheelset", "rail", "truck_frame", "bolster", "carbody"
    label: str                # for figure legends, e.g. "wheelset 1"
    wheelset: str | None = None   # a rail: the wheelset it lies under
    side: str | None = None       # a rail: "left" or "right"


@dataclass(frozen=True)
class AxleLayout:
    """One wheelset: its body, the body it is suspended from (its truck frame, "c" for the carbody, None for a
    fixed frame), and whether it leads its truck."""

    body: str
    parent: str | None
    leading: bool


@dataclass(frozen=True)
class Tag:
    """What one state, input or output is: its body, and its coordinate (``y``, ``psi``, ``phi``; ``rate`` for
    that coordinate's rate) or its role (``k_px``, ``regime``, ``Y_L`` ...)."""

    body: str
    what: str
    rate: bool = False


def _find(tags: list[Tag | None], body: str | None, what: str, rate: bool = False) -> int | None:
    return next((i for i, t in enumerate(tags) if t is not None and (t.body, t.what, t.rate) == (body, what, rate)),
                None)


def structure_block(bodies: list[Body], states: list[Tag], inputs: list[Tag | None], outputs: list[Tag | None],
                    axles: list[AxleLayout], kind: str, flanges: list[tuple]) -> dict:
    """The structure of a model from its bodies and the tags of its states, inputs and outputs (in vector
    order).  ``kind`` ("wheelset", "truck", "vehicle") chooses the thesis run length; ``flanges`` gives each
    wheelset's (flange clearance, two-point band[, derailment excursion]): parameter names (y_fc, y_fctol) for a
    closed-form profile, metres for a tabulated one, None where the profile has none."""
    out_bodies = []
    for b in bodies:
        coords = {t.what: i for i, t in enumerate(states) if t.body == b.name and not t.rate}
        rates = {t.what: i for i, t in enumerate(states) if t.body == b.name and t.rate}
        out_bodies.append({"name": b.name, "kind": b.kind, "label": b.label, "coordinates": coords, "rates": rates})
    missing = [i for i, t in enumerate(states) if t.body not in {b.name for b in bodies}]
    if missing:
        raise ValueError(f"states {missing} belong to no body of the structure block")
    labels = {b.name: b.label for b in bodies}
    rails = {(b.wheelset, b.side): b.name for b in bodies if b.kind == "rail"}
    wheelsets = []
    for k, ax in enumerate(axles):
        w = ax.body

        def out(role, w=w):
            return _find(outputs, w, role)

        wheelsets.append({
            "index": k, "body": w, "label": labels[w], "truck": ax.parent, "leading": ax.leading,
            "lateral": _find(states, w, "y"), "yaw": _find(states, w, "psi"),
            "lateral_rate": _find(states, w, "y", True), "yaw_rate": _find(states, w, "psi", True),
            "rail_left": _find(states, rails.get((w, "left")), "y"),
            "rail_right": _find(states, rails.get((w, "right")), "y"),
            "truck_yaw": None if ax.parent is None else _find(states, ax.parent, "psi"),
            "truck_yaw_rate": None if ax.parent is None else _find(states, ax.parent, "psi", True),
            "regime_output": out("regime"),
            "outputs": {r: out(r) for r in WHEELSET_OUTPUT_ROLES if out(r) is not None},
            "inputs": {r: i for r in ("k_px", "k_py") if (i := _find(inputs, w, r)) is not None},
            "flange_clearance": flanges[k][0],
            "two_point_band": flanges[k][1],
            **({"derailment_excursion": flanges[k][2]} if len(flanges[k]) == 3 else {}),
        })
    return {"bodies": out_bodies, "wheelsets": wheelsets, "initial_disturbance": "thesis",
            "run_length_s": RUN_LENGTH_S[kind]}
