"""A model's structure, read from its manifest: bodies, wheelsets and which state, input and output is what.

The generator writes the ``structure`` block (``modelgen/assembly/structure.py``); analyses ask it for "the lateral
displacement of wheelset 2" or "the carbody's lateral velocity" and never look a state up by its name, so a
model with other names (another vehicle, another naming scheme) runs through every analysis unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Largest irregularity accepted from a file (m): 50 mm is beyond any track in service (a file in mm read as m);
#: the track wing checks its files against it and a model's rail inputs range over it
MAX_IRREGULARITY_M = 0.05
#: Smallest curve radius accepted (m): below it the small-angle track-following frame is not adequate
MIN_RADIUS_M = 150.0


@dataclass(frozen=True)
class Body:
    name: str
    kind: str                         # "wheelset", "truck_frame", "bolster", "carbody", "rail"
    label: str                        # for figure legends, e.g. "wheelset 1"
    coordinates: dict[str, int]       # coordinate ("y", "psi", "phi") -> state index
    rates: dict[str, int]             # coordinate -> state index of its rate (absent for first-order states)


@dataclass(frozen=True)
class Wheelset:
    index: int                        # 0-based, in axle order from the front
    body: str
    label: str
    truck: str | None                 # body name of its truck frame, None when suspended from a fixed frame/carbody
    leading: bool                     # leading axle of its truck (the thesis's larger initial disturbance)
    lateral: int                      # state indices
    yaw: int
    lateral_rate: int
    yaw_rate: int
    rail_left: int | None
    rail_right: int | None
    truck_yaw: int | None
    truck_yaw_rate: int | None
    regime_output: int | None         # output index of the contact regime (eq 2.44)
    outputs: dict[str, int]           # role ("Y_L", "Q_L", "Y_R", "Q_R", "YQ_L", "YQ_R", "TG_L", "TG_R") -> output
    inputs: dict[str, int]            # role ("k_px", "k_py") -> input index
    flange_clearance: str | float | None  # a parameter name, or the value (m) of a tabulated profile
    two_point_band: str | float | None
    derailment_excursion: float | None = None  # m, a tabulated profile's flange-climbing excursion


#: Valid range of each track quantity (unit as in TrackInput): the largest irregularity and smallest radius the
#: track files accept, 0.2 rad of cant plus cross-level (300 mm on 1.5 m), and the lateral offset and heading of
#: a body 30 m from the reference on the smallest radius.
TRACK_RANGES = {"rail_left": (-MAX_IRREGULARITY_M, MAX_IRREGULARITY_M),
                "rail_right": (-MAX_IRREGULARITY_M, MAX_IRREGULARITY_M),
                "curvature": (-1 / MIN_RADIUS_M, 1 / MIN_RADIUS_M), "cant": (-0.2, 0.2),
                "lateral": (-30.0 ** 2 / (2 * MIN_RADIUS_M), 30.0 ** 2 / (2 * MIN_RADIUS_M)),
                "heading": (-30.0 / MIN_RADIUS_M, 30.0 / MIN_RADIUS_M)}


@dataclass(frozen=True)
class TrackInput:
    """One track input of the model (``modelgen/physics/track.py``): ``quantity`` ("rail_left", "rail_right" m;
    "curvature" 1/m; "cant" rad; "lateral" m, "heading" rad of the track in the vehicle reference frame) at
    ``body``, whose position along the track is x = sum(coefficient * parameter) m ahead of the reference."""

    input: int
    quantity: str
    body: str
    x: dict[str, float]


@dataclass(frozen=True)
class Element:
    """A spec's suspension element (``modelgen/physics/elements.py``): ``kind`` ("spring_damper", "bump_stop",
    "yaw_spring_damper", "centre_plate") between ``bodies`` (body names), attached at ``points_m`` (m, each in its
    body's frame), along ``axis``; ``parameters`` maps each of its parameters (k_e, c_e, ...) to its name in the
    model (k_e@<name>)."""

    name: str
    kind: str
    bodies: tuple[str, str]
    points_m: tuple[tuple[float, ...], tuple[float, ...]]
    axis: str
    parameters: dict[str, str]


@dataclass(frozen=True)
class Structure:
    bodies: tuple[Body, ...]
    wheelsets: tuple[Wheelset, ...]
    carbody: Body | None
    initial_disturbance: str
    run_length_s: float
    track: tuple[TrackInput, ...] = ()
    elements: tuple[Element, ...] = ()

    @classmethod
    def from_manifest(cls, manifest: dict) -> Structure:
        s = manifest.get("structure")
        if s is None:
            raise ValueError(f"manifest of {manifest.get('model')!r} has no structure block; regenerate the model")
        bodies = tuple(Body(b["name"], b["kind"], b["label"], dict(b["coordinates"]), dict(b.get("rates", {})))
                       for b in s["bodies"])
        wheelsets = tuple(Wheelset(**w) for w in s["wheelsets"])
        car = [b for b in bodies if b.kind == "carbody"]
        track = tuple(TrackInput(t["input"], t["quantity"], t["body"], dict(t["x"])) for t in s.get("track", []))
        elements = tuple(Element(e["name"], e["kind"], tuple(e["bodies"]), tuple(tuple(p) for p in e["points_m"]),
                                 e["axis"], dict(e["parameters"])) for e in s.get("elements", []))
        return cls(bodies, wheelsets, car[0] if car else None, s["initial_disturbance"], float(s["run_length_s"]),
                   track, elements)

    def bodies_of(self, kind: str) -> list[Body]:
        return [b for b in self.bodies if b.kind == kind]

    def body_of_state(self, index: int) -> Body | None:
        for b in self.bodies:
            if index in b.coordinates.values() or index in b.rates.values():
                return b
        return None

    def track_input(self, body: str, quantity: str) -> int | None:
        """Input index of a track quantity at a body (None if the model has no such input)."""
        for t in self.track:
            if t.body == body and t.quantity == quantity:
                return t.input
        return None

    def input_range(self, index: int) -> tuple[float, float]:
        """Valid range of input ``index``: a track quantity's, else a stiffness's [0, 1e12] N/m."""
        for t in self.track:
            if t.input == index:
                return TRACK_RANGES[t.quantity]
        return (0.0, 1e12)

    def inputs_of(self, role: str) -> list[int]:
        """Input index of ``role`` ("k_px", "k_py") on every wheelset that has it, in axle order."""
        return [w.inputs[role] for w in self.wheelsets if role in w.inputs]
