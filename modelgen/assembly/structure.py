"""The manifest's ``structure`` block: what each state, input and output of a generated model is.

The generator knows the bodies it assembled; it writes them down here so that the runtime never has to
recognise a state by its name (``solvers/runtime/structure.py`` reads the block).  Indices are 0-based positions in
the model's state, input and output vectors.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Thesis run lengths of the nonlinear method (s): sections 2.3.2.1 (wheelset), 3.3.1 and 4.3.1.
RUN_LENGTH_S = {"wheelset": 50.0, "truck": 10.0, "vehicle": 10.0}


@dataclass(frozen=True)
class AxleLayout:
    """One wheelset as the generator named it: its state/input/output tag and its truck's tag."""

    tag: str                  # "1", "2", ... in axle order
    truck_tag: str | None     # tag of its truck frame ("" for a single truck), None for a fixed frame
    leading: bool             # leading axle of its truck
    on_carbody: bool = False  # suspended from the carbody itself (a wagon without bogies)


def _index(names: list[str], name: str) -> int | None:
    return names.index(name) if name in names else None


def _body(name, kind, label, coords: dict, rates: dict, states: list[str]) -> dict:
    c = {k: states.index(v) for k, v in coords.items() if v in states}
    r = {k: states.index(v) for k, v in rates.items() if v in states}
    return {"name": name, "kind": kind, "label": label, "coordinates": c, "rates": r}


def structure_block(states: list[str], inputs: list[str], outputs: list[str], params: list[str],
                    axles: list[AxleLayout], kind: str, flanges: list[tuple]) -> dict:
    """The structure of a model whose states, inputs and outputs follow the generator's naming (``y_w1``,
    ``k_px1``, ``regime_w1``, ...).  ``kind`` ("wheelset", "truck", "vehicle") chooses the thesis run length;
    ``flanges`` gives each wheelset's (flange clearance, two-point band[, derailment excursion]): parameter names
    (y_fc, y_fctol) for a closed-form profile, metres for a tabulated one, None where the profile has none."""
    bodies, wheelsets = [], []
    trucks = []
    for k, ax in enumerate(axles):
        t = ax.tag
        n = k + 1
        bodies.append(_body(f"w{n}", "wheelset", f"wheelset {n}", {"y": f"y_w{t}", "psi": f"psi_w{t}"},
                            {"y": f"yd_w{t}", "psi": f"psid_w{t}"}, states))
        for side in ("L", "R"):
            if f"y_rail_{side}{t}" in states:
                bodies.append(_body(f"rail_{side}{n}", "rail", f"{'left' if side == 'L' else 'right'} rail under "
                                    f"wheelset {n}", {"y": f"y_rail_{side}{t}"}, {}, states))
        if ax.truck_tag is not None and not ax.on_carbody and ax.truck_tag not in trucks:
            trucks.append(ax.truck_tag)

        def out(role, t=t):
            return _index(outputs, f"{role}_w{t}")

        truck_name = None if ax.truck_tag is None else f"f{trucks.index(ax.truck_tag) + 1}"
        yaw_of_parent = None if ax.truck_tag is None else f"psi_f{ax.truck_tag}"
        if ax.on_carbody:
            truck_name, yaw_of_parent = "c", "psi_c"
        wheelsets.append({
            "index": k, "body": f"w{n}", "label": f"wheelset {n}", "truck": truck_name, "leading": ax.leading,
            "lateral": states.index(f"y_w{t}"), "yaw": states.index(f"psi_w{t}"),
            "lateral_rate": states.index(f"yd_w{t}"), "yaw_rate": states.index(f"psid_w{t}"),
            "rail_left": _index(states, f"y_rail_L{t}"), "rail_right": _index(states, f"y_rail_R{t}"),
            "truck_yaw": None if yaw_of_parent is None else _index(states, yaw_of_parent),
            "truck_yaw_rate": None if yaw_of_parent is None else _index(states, yaw_of_parent.replace("psi_",
                                                                                                     "psid_")),
            "regime_output": out("regime"),
            "outputs": {r: out(r) for r in ("Y_L", "Q_L", "Y_R", "Q_R", "YQ_L", "YQ_R", "TG_L", "TG_R")
                        if out(r) is not None},
            "inputs": {r: i for r in ("k_px", "k_py") if (i := _index(inputs, f"{r}{t}")) is not None},
            "flange_clearance": flanges[k][0],
            "two_point_band": flanges[k][1],
            **({"derailment_excursion": flanges[k][2]} if len(flanges[k]) == 3 else {}),
        })
    for j, ft in enumerate(trucks):
        bodies.append(_body(f"f{j + 1}", "truck_frame", f"truck frame {j + 1}", {"y": f"y_f{ft}", "psi": f"psi_f{ft}"},
                            {"y": f"yd_f{ft}", "psi": f"psid_f{ft}"}, states))
        if f"psi_b{ft}" in states:
            bodies.append(_body(f"b{j + 1}", "bolster", f"bolster {j + 1}", {"psi": f"psi_b{ft}"},
                                {"psi": f"psid_b{ft}"}, states))
    if {"y_c", "psi_c", "phi_c"} & set(states):
        bodies.append(_body("c", "carbody", "carbody", {"y": "y_c", "psi": "psi_c", "phi": "phi_c"},
                            {"y": "yd_c", "psi": "psid_c", "phi": "phid_c"}, states))
    covered = set()
    for b in bodies:
        covered |= set(b["coordinates"].values()) | set(b["rates"].values())
    missing = [s for i, s in enumerate(states) if i not in covered]
    if missing:
        raise ValueError(f"states {missing} belong to no body of the structure block")
    return {"bodies": bodies, "wheelsets": wheelsets, "initial_disturbance": "thesis",
            "run_length_s": RUN_LENGTH_S[kind]}
