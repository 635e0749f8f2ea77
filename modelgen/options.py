"""Options of the derivation and the two named option sets of MODEL_NOTES.md.

Every shortcut the thesis takes is one field here, so that a derived model says exactly which
simplifications it carries.  ``thesis`` reproduces the appendix code (OCR damage repaired, the two
genuine bugs fixed); ``consistent`` drops the shortcuts that break physics:

* the adhesion limit of each patch is mu * F_N from the normal-force balance instead of the constant
  muN = 12 kN (``adhesion_limit``);
* the text-form yaw terms of eqs 2.19/2.39: the patch spin moments are projected on the wheelset's
  rolled yaw axis (giving -phi * sum M_CY) and the non-flanging wheel's spin moment M_CZ is kept in
  two-point contact (``spin_moment_on_wheelset_axis``, ``two_point_all_spin_moments``);
* reciprocal suspension forces between bodies (``reciprocal_suspension``; truck and vehicle).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, fields, replace

#: The values each string option accepts (a spec's [derivation] table is checked against them before anything
#: is derived).
CHOICES: dict[str, tuple[str, ...]] = {
    "pitch_rate": ("nominal",),
    "lateral_creepage": ("tangent", "projection"),
    "roll_rate_slope": ("contact_angle", "radius_derivative"),
    "adhesion_limit": ("constant", "normal_force"),
    "creep_law": ("vermeulen_johnson", "shen_hedrick_elkins", "polach"),
    "gravity_term": ("conicity", "roll", "none"),
    "right_two_point": ("mirror", "thesis_bug"),
    "truck_bolster_moment": ("bolster", "frame"),
    "centre_plate": ("coulomb", "tanh"),
    "two_point_entry": ("sliding", "excursion"),
    "preload_geometry": ("second_order", "first_order"),
}
#: (m) the open interval sliding_layer_m may take
SLIDING_LAYER_RANGE_M = (0.0, 1e-4)

@dataclass(frozen=True)
class Options:
    #: Replace sin/cos of yaw and roll by their first-order values and drop products of two small
    #: kinematic quantities (y_dot, psi, psi_dot, phi, phi_dot, rail rates) -- thesis 2.1.3.3.
    small_angles: bool = True
    #: Pitch rate of the wheelset.  "nominal": theta_dot = V/r0 (appendix code); the thesis text has a free
    #: theta_dot, which needs a pitch degree of freedom this model does not carry.
    pitch_rate: str = "nominal"
    #: Moment arms of the contact forces: False (code) locates the contact point in the yawed, unrolled wheelset
    #: frame, so that roll enters the balances only through the effective contact angles delta +- phi; True uses
    #: the rolled frame (adds the first-order roll products R*phi*F_z, a*phi*F_y to the roll and yaw balances).
    roll_in_moment_arms: bool = False
    #: Lateral creepage from the lateral relative velocity divided by cos(delta + phi): the relative velocity
    #: lies in the contact plane (code and eq 2.6).  "projection" takes the dot product with the patch's
    #: lateral tangent instead.
    lateral_creepage: str = "tangent"
    #: Profile slope in the roll rate phi_dot = sum(slope * u_dot)/(2a): "contact_angle" uses tan(delta) of the
    #: patch (code, eq 2.2); "radius_derivative" uses dR/du.
    roll_rate_slope: str = "contact_angle"
    #: Adhesion limit of a patch: "constant" = muN for every patch (code); "normal_force" = mu * F_N of the patch,
    #: with F_N from the normal balance evaluated with the unsaturated creep forces (one fixed-point step; the
    #: thesis notes the exact coupling needs iteration).
    adhesion_limit: str = "constant"
    #: Creep-force saturation (``creep.saturate``): "vermeulen_johnson" (eqs 2.10, 2.11, the thesis's),
    #: "shen_hedrick_elkins" (the same cubic scaling the two forces only; the spin moment stays Kalker's linear
    #: one) or "polach" (Polach 2005: F = 2 mu N / pi (k_A e / (1 + (k_A e)^2) + atan(k_S e)) on the resultant of
    #: Kalker's linear forces, with the stress gradient e = pi |F_Kalker| / (4 mu N); the spin moment scaled alike).
    creep_law: str = "vermeulen_johnson"
    #: Scale the creep coefficients with the patch load (eq 2.8); the code keeps them constant.
    creep_load_scaling: bool = False
    #: Project patch spin moments on the wheelset's rolled yaw axis: adds -phi * sum(M_CY) (text eq 2.19).
    spin_moment_on_wheelset_axis: bool = False
    #: Keep the non-flanging wheel's spin moment M_CZ in two-point contact (text 2.39; the code drops it).
    two_point_all_spin_moments: bool = False
    #: Lateral gravitational term of the wheelset balance: "conicity" = -m_w g lambda y / a in every regime on top
    #: of what the normal forces carry (code); "roll" = -m_w g phi (text eq 2.18); "none".
    gravity_term: str = "conicity"
    #: Reciprocal suspension forces between bodies (truck/vehicle issue); thesis keeps its non-reciprocal carbody
    #: coupling.
    reciprocal_suspension: bool = False
    #: Right-wheel two-point contact: "mirror" derives it as the mirror image of the left (eqs 2.42, 2.43);
    #: "thesis_bug" reproduces the code's `yfc = -yfc` that is never restored (flanging right rail at y - y_FC
    #: for the normal-force balance).
    right_two_point: str = "mirror"

    #: Bolster yaw balance: "bolster" uses the bolster moment M_SUSPZB (eq 3.11 and the vehicle code); "frame"
    #: reproduces the single-truck code's `ydot18 = 1/Ibz*Msuspzf` (the frame's moment), a bug of that program.
    truck_bolster_moment: str = "bolster"
    #: Centre-plate friction torque: "coulomb" is eq 3.8 (viscous band |rate| < T_0/C_0, then +-T_0, a kink at
    #: the band edges); "tanh" is the regularised T_0 tanh(C_0 rate / T_0), with the same viscous slope at zero
    #: and the same breakaway asymptote.  Every generated model's ``rhs_smooth`` is derived with "tanh", for
    #: optimisers that need a twice-differentiable right-hand side (their answers are verified on ``rhs``).
    centre_plate: str = "coulomb"
    #: Entering and leaving two-point contact.  In two-point contact the flanging rail moves with the wheel (eq
    #: 2.36), which drives the excursion u back to y_FC, while on the tread below y_FC the wheel may be driven up
    #: to it: trajectories slide along u = y_FC (a Filippov motion, MODEL_NOTES.md).  "excursion" is eq 2.44 as
    #: printed (two-point whenever u > y_FC); "sliding" adds the sliding-mode rule: a wheel within
    #: ``sliding_layer_m`` of y_FC stays in (or enters) two-point contact while its tread field would carry
    #: it towards the flange, and leaves when that field points away.  On the boundary the two-point field is
    #: tangent to it, so the sliding motion is the two-point field itself; the rule only stops an integrator
    #: from chattering across the boundary (the solution it converges to is the same).
    two_point_entry: str = "sliding"
    #: Half-width of the sliding layer about y_FC (m): larger than an integrator's error in u, small against the
    #: profile (1e-7 m is 0.1 um; the flange force it can shift is k_rail times that).
    sliding_layer_m: float = 1e-7
    #: A three-dimensional vehicle's preloaded vertical springs (layout "spatial"): "second_order" keeps the
    #: second-order rise of their attachment points as a body rolls or pitches (``BodyMotion.rise``), the
    #: geometric stiffness of the weight they carry (a body on springs below its centre of mass is an inverted
    #: pendulum); "first_order" drops it, the preload then only balances the weight.
    preload_geometry: str = "second_order"

    def __post_init__(self) -> None:
        # options are checked once, here; the derivation's use sites rely on it and restate no allowed values
        for name, allowed in CHOICES.items():
            if getattr(self, name) not in allowed:
                raise ValueError(f"derivation option {name} = {getattr(self, name)!r}: choose one of "
                                 f"{', '.join(allowed)}")
        lo, hi = SLIDING_LAYER_RANGE_M
        if not lo < self.sliding_layer_m < hi:
            raise ValueError(f"derivation option sliding_layer_m must be in ({lo:g}, {hi:g}) m, "
                             f"not {self.sliding_layer_m!r}")

    def to_dict(self) -> dict:
        return asdict(self)

    def digest(self) -> str:
        return hashlib.sha256(json.dumps(self.to_dict(), sort_keys=True).encode()).hexdigest()[:12]

    def differences(self, other: Options) -> dict:
        """Fields where ``other`` differs from ``self``: {name: (self value, other value)}."""
        return {f.name: (getattr(self, f.name), getattr(other, f.name)) for f in fields(self)
                if getattr(self, f.name) != getattr(other, f.name)}

THESIS = Options()
CONSISTENT = replace(
    THESIS,
    adhesion_limit="normal_force",
    spin_moment_on_wheelset_axis=True,
    two_point_all_spin_moments=True,
    reciprocal_suspension=True,
)

OPTION_SETS: dict[str, Options] = {"thesis": THESIS, "consistent": CONSISTENT}

#: Generated variants derived with another option set than ``thesis`` (so both can be compared side by side).

def option_set(name: str, **overrides) -> Options:
    """Named option set with individual fields overridden; unknown names raise ``ValueError``."""
    if name not in OPTION_SETS:
        raise ValueError(f"unknown option set {name!r}; choose one of {sorted(OPTION_SETS)}")
    valid = {f.name for f in fields(Options)}
    bad = set(overrides) - valid
    if bad:
        raise ValueError(f"unknown derivation option(s) {sorted(bad)}; valid: {sorted(valid)}")
    return replace(OPTION_SETS[name], **overrides)
