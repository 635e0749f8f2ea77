"""The one registry of physical parameters (symbol, meaning, SI unit, default, valid range).

Sources: thesis Tables 2-1, 3-1, 4-1 and the appendix main files (`single_wheelset.m`,
`single_truck.m`, `rail_vehicle.m`).  Where the tables say "Various" the default is the value of
the main file.  The generator writes the subset a model uses into its manifest; the runtime and the
command line read it from there (``solvers`` never imports this module), so every layer validates
against the same table.

This module is pure Python on purpose: no sympy, so it is cheap to import anywhere.
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class Parameter:
    """One model constant.

    ``lower``/``upper`` bound the valid range; ``lower_open`` excludes the lower bound itself (for
    quantities that must be strictly positive, such as the speed or a mass).
    """

    name: str
    latex: str
    meaning: str
    unit: str
    default: float
    lower: float
    upper: float
    lower_open: bool = False
    source: str = ""

    def check(self, value: float) -> float:
        """Return ``value`` as float or raise ``ValueError`` naming the parameter, unit and range."""
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"parameter {self.name} ({self.meaning}) must be a number in {self.unit}, "
                             f"got {value!r}") from None
        if math.isnan(v) or math.isinf(v):
            raise ValueError(f"parameter {self.name} ({self.meaning}) is {v}; allowed range "
                             f"{self.range_text()}")
        low_bad = v <= self.lower if self.lower_open else v < self.lower
        if low_bad or v > self.upper:
            raise ValueError(f"parameter {self.name} ({self.meaning}) = {v:g} {self.unit} is out of range; "
                             f"allowed {self.range_text()}")
        return v

    def range_text(self) -> str:
        lo = "(" if self.lower_open else "["
        return f"{lo}{self.lower:g}, {self.upper:g}] {self.unit}"

    def as_dict(self) -> dict:
        return asdict(self)


#: the unit written for a dimensionless quantity (a ratio, an index): "-", as engineers write it in tables
DIMENSIONLESS = "-"


def _p(name, latex, meaning, unit, default, lower, upper, lower_open=False, source=""):
    return Parameter(name, latex, meaning, unit, float(default), float(lower), float(upper), lower_open,
                     source)


_BIG = 1e12

PARAMETERS: dict[str, Parameter] = {p.name: p for p in [
    # operating condition
    _p("V", "V", "forward speed", "m/s", 20.0, 0.0, 300.0, True, "main files (V=20)"),
    _p("g", "g", "acceleration due to gravity", "m/s^2", 9.81, 0.0, 100.0, True, "main files"),
    # wheel/rail (Table 2-1; tread and flange values are equal in the thesis)
    _p("f11_t", "f_{11T}", "lateral creep coefficient, tread", "N", 9.43e6, 0.0, 1e9, False, "Table 2-1"),
    _p("f12_t", "f_{12T}", "lateral/spin creep coefficient, tread", "N m", 1.20e3, 0.0, 1e8, False, "Table 2-1"),
    _p("f22_t", "f_{22T}", "spin creep coefficient, tread", "N m^2", 1.00e3, 0.0, 1e8, False, "Table 2-1"),
    _p("f33_t", "f_{33T}", "longitudinal creep coefficient, tread", "N", 10.23e6, 0.0, 1e9, False, "Table 2-1"),
    _p("f11_f", "f_{11F}", "lateral creep coefficient, flange", "N", 9.43e6, 0.0, 1e9, False, "Table 2-1"),
    _p("f12_f", "f_{12F}", "lateral/spin creep coefficient, flange", "N m", 1.20e3, 0.0, 1e8, False,
       "Table 2-1"),
    _p("f22_f", "f_{22F}", "spin creep coefficient, flange", "N m^2", 1.00e3, 0.0, 1e8, False, "Table 2-1"),
    _p("f33_f", "f_{33F}", "longitudinal creep coefficient, flange", "N", 10.23e6, 0.0, 1e9, False,
       "Table 2-1"),
    _p("F_N_star", "F_N^*", "nominal normal load of the creep coefficients (eq 2.8)", "N", 66800.0, 0.0, 1e7,
       True, "section 2.1.3.1"),
    _p("lambda_", "\\lambda", "wheel conicity (tread slope; gravitational stiffness term)", DIMENSIONLESS, 0.125, 0.0,
       1.0, True, "Table 2-1"),
    _p("mu", "\\mu", "wheel/rail coefficient of friction", DIMENSIONLESS, 0.15, 0.0, 2.0, True, "Table 2-1"),
    _p("k_A", "k_A", "Polach's reduction factor in the area of adhesion (creep_law = polach)", DIMENSIONLESS, 1.0,
       0.0, 1.0, True, "Polach, Wear 258 (2005) 992-1000: 1 is Kalker's slope"),
    _p("k_S", "k_S", "Polach's reduction factor in the area of slip (creep_law = polach)", DIMENSIONLESS, 1.0,
       0.0, 1.0, True, "Polach 2005: dry rail about 0.4-1; 1 is Kalker's slope"),
    _p("muN", "\\mu N", "adhesion limit per contact patch used by the thesis code", "N", 12000.0, 0.0, 1e8,
       True, "main files (muN=12000)"),
    _p("N_axle", "N", "vertical axle load carried by the wheelset", "N", 100000.0, 0.0, 1e8, False,
       "main files (N=100000)"),
    # geometry
    _p("r0", "R_0", "centred rolling radius", "m", 0.3556, 0.0, 2.0, True, "Table 2-1"),
    _p("a", "a", "half track gauge (contact point lateral distance)", "m", 0.716, 0.0, 2.0, True, "Table 2-1"),
    _p("d_p", "d_p", "half lateral spacing of the primary longitudinal springs", "m", 0.61, 0.0, 5.0, True,
       "Table 2-1"),
    _p("b", "b", "half wheelbase of the truck", "m", 1.295, 0.0, 10.0, True, "Table 3-1"),
    _p("d_s", "d_s", "half lateral spacing of the secondary vertical springs", "m", 1.13, 0.0, 5.0, True,
       "Table 4-1"),
    _p("h_cs", "h_{cs}", "height of the carbody centre of mass above the secondary lateral suspension", "m",
       0.88, 0.0, 5.0, False, "Table 4-1"),
    _p("l_s", "l_s", "longitudinal distance from carbody centre of mass to truck centre", "m", 7.239, 0.0,
       50.0, True, "Table 4-1"),
    _p("y_fc", "y_{FC}", "flange clearance", "m", 0.008, 0.0, 0.05, True, "section 2.1, main files"),
    _p("y_fctol", "y_{FCTOL}", "width of the two-point (tread + flange) contact band", "m", 0.001, 0.0, 0.01,
       True, "section 2.2, main files"),
    # masses and inertias
    _p("m_w", "m_w", "wheelset mass", "kg", 1751.0, 0.0, 1e5, True, "Table 2-1"),
    _p("I_wy", "I_{wY}", "wheelset pitch moment of inertia", "kg m^2", 130.0, 0.0, 1e5, True, "Table 2-1"),
    _p("I_wz", "I_{wZ}", "wheelset yaw moment of inertia", "kg m^2", 761.0, 0.0, 1e5, True, "Table 2-1"),
    _p("m_f", "m_F", "truck frame mass", "kg", 4041.0, 0.0, 1e6, True, "Table 3-1"),
    _p("m_b", "m_B", "bolster mass", "kg", 365.0, 0.0, 1e6, True, "Table 3-1"),
    _p("I_fz", "I_{FZ}", "truck frame yaw moment of inertia", "kg m^2", 3371.0, 0.0, 1e7, True, "Table 3-1"),
    _p("I_bz", "I_{BZ}", "bolster yaw moment of inertia", "kg m^2", 337.0, 0.0, 1e7, True, "Table 3-1"),
    _p("m_c", "m_C", "carbody mass", "kg", 31900.0, 0.0, 1e7, True, "Table 4-1"),
    _p("I_cz", "I_{CZ}", "carbody yaw moment of inertia", "kg m^2", 2.414e6, 0.0, 1e10, True, "Table 4-1"),
    _p("I_cx", "I_{CX}", "carbody roll moment of inertia", "kg m^2", 1.185e5, 0.0, 1e10, True, "Table 4-1"),
    # three-dimensional bodies (layout "spatial", modelgen/assembly/spatial.py): roll and pitch inertias
    _p("I_wx", "I_{wX}", "wheelset roll moment of inertia", "kg m^2", 678.0, 0.0, 1e5, True,
       "Cooperrider car (shared/data/vehicles/cooperrider_car)"),
    _p("I_fx", "I_{FX}", "truck frame roll moment of inertia", "kg m^2", 6780.0, 0.0, 1e7, True,
       "Cooperrider car"),
    _p("I_fy", "I_{FY}", "truck frame pitch moment of inertia", "kg m^2", 6780.0, 0.0, 1e7, True,
       "Cooperrider car"),
    _p("I_cy", "I_{CY}", "carbody pitch moment of inertia", "kg m^2", 5.0e5, 0.0, 1e10, True, "Cooperrider car"),
    # elastic wheel/rail contact (a contact table's Hertz ellipses and Kalker coefficients)
    _p("E_wr", "E", "Young's modulus of wheel and rail steel", "Pa", 2.1e11, 0.0, 1e13, True,
       "Cooperrider car; Kalker's coefficients scale with G = E / (2 (1 + nu))"),
    _p("nu_wr", "\\nu", "Poisson's ratio of wheel and rail steel", DIMENSIONLESS, 0.27, 0.0, 0.5, False,
       "Cooperrider car"),
    # track
    _p("k_rail", "K_{RAIL}", "effective lateral rail stiffness", "N/m", 14.6e7, 0.0, _BIG, True,
       "section 2.1.1"),
    _p("c_rail", "C_{RAIL}", "effective lateral rail damping", "N s/m", 14.6e4, 0.0, _BIG, True,
       "section 2.1.1"),
    # primary suspension (per spring; k_px and k_py are time-varying inputs of every model)
    _p("k_px", "K_{PX}", "primary longitudinal stiffness (per spring)", "N/m", 9.12e5, 0.0, _BIG, False,
       "main files (kpx=9.12e5)"),
    _p("k_py", "K_{PY}", "primary lateral stiffness (per spring)", "N/m", 5.84e5, 0.0, _BIG, False,
       "main files (kpy=5.84e5)"),
    _p("c_px", "C_{PX}", "primary longitudinal damping (per damper)", "N s/m", 8376.9, 0.0, _BIG, False,
       "main files"),
    _p("c_py", "C_{PY}", "primary lateral damping (per damper)", "N s/m", 9048.2, 0.0, _BIG, False,
       "main files"),
    # secondary suspension and centre plate
    _p("k_sy", "K_{SY}", "secondary lateral stiffness (per side)", "N/m", 3.5e5, 0.0, _BIG, False, "Table 3-1"),
    _p("c_sy", "C_{SY}", "secondary lateral damping (per side)", "N s/m", 1.75e4, 0.0, _BIG, False, "Table 3-1"),
    _p("k_spsi", "K_{S\\psi}", "secondary torsional (yaw) stiffness", "N m/rad", 3.8e8, 0.0, _BIG, False,
       "Table 3-1"),
    _p("c_spsi", "C_{S\\psi}", "secondary torsional (yaw) damping", "N m s/rad", 2.5e7, 0.0, _BIG, False,
       "Table 3-1"),
    _p("k_pz", "K_{PZ}", "primary vertical stiffness (per spring)", "N/m", 3.646e6, 0.0, _BIG, False,
       "Cooperrider car (k3)"),
    _p("c_pz", "C_{PZ}", "primary vertical damping (per damper)", "N s/m", 0.0, 0.0, _BIG, False,
       "Cooperrider car (none)"),
    _p("k_sx", "K_{SX}", "secondary longitudinal stiffness (per side)", "N/m", 9.0335e5, 0.0, _BIG, False,
       "Cooperrider car (k6)"),
    _p("c_sx", "C_{SX}", "secondary longitudinal damping (per side)", "N s/m", 1.66669e5, 0.0, _BIG, False,
       "Cooperrider car (D6)"),
    _p("k_sz", "K_{SZ}", "secondary vertical stiffness (per side)", "N/m", 3.8e5, 0.0, _BIG, False, "Table 4-1"),
    _p("c_sz", "C_{SZ}", "secondary vertical damping (per side)", "N s/m", 2.5e4, 0.0, _BIG, False, "Table 4-1"),
    _p("T_0", "T_0", "centre-plate breakaway torque", "N m", 10168.0, 0.0, 1e8, False, "Table 3-1"),
    # flange as a spring (profile conical_flange) and lateral bump stops (spec bump_stops = true)
    _p("k_fl", "k_{FL}", "flange contact stiffness beyond the flange clearance (conical_flange profile)", "N/m",
       14.6e7, 0.0, _BIG, False, "default: the thesis's K_RAIL (section 2.1.1), a flange as stiff as the rail"),
    _p("k_bs", "k_{BS}", "lateral bump-stop stiffness between truck frame and carbody (per truck)", "N/m", 5.0e6,
       0.0, _BIG, False, "spec bump_stops; default a typical rubber stop"),
    _p("d_bs", "d_{BS}", "lateral bump-stop clearance between truck frame and carbody", "m", 0.03, 0.0, 0.5,
       False, "spec bump_stops"),
    _p("C_0", "C_0", "centre-plate viscous yaw damping of the Coulomb band", "N m s/rad", 3.5e7, 0.0, _BIG, True,
       "Table 3-1"),
    # a spec's own suspension elements ([[elements]], modelgen/physics/elements.py); each has its own, k_e@<element>
    _p("k_e", "k_e", "stiffness of a spec suspension element (spring-damper, bump stop)", "N/m", 0.0, 0.0, _BIG,
       False, "spec [[elements]]"),
    _p("c_e", "c_e", "damping of a spec suspension element (spring-damper)", "N s/m", 0.0, 0.0, _BIG, False,
       "spec [[elements]]"),
    _p("k_e_yaw", "k_{e\\psi}", "yaw stiffness of a spec suspension element (yaw spring-damper)", "N m/rad", 0.0, 0.0,
       _BIG, False, "spec [[elements]]"),
    _p("c_e_yaw", "c_{e\\psi}", "yaw damping of a spec suspension element (yaw spring-damper)", "N m s/rad", 0.0,
       0.0, _BIG, False, "spec [[elements]]"),
    _p("d_e", "d_e", "clearance of a spec bump stop (dead band either side)", "m", 0.0, 0.0, 0.5, False,
       "spec [[elements]]"),
]}

#: Parameters a spec may give per body: (body kind, names).  ``m_f@f2`` is the frame mass of truck 2 only.
PER_BODY = {
    # the wheelset's mass and inertias also enter its contact (normal forces, gyroscopic terms), which all axles
    # share: they stay one value per model
    "wheelset": ("c_px", "c_py", "d_p"),
    "truck": ("m_f", "m_b", "I_fz", "I_bz", "b", "k_sy", "c_sy", "k_spsi", "c_spsi", "T_0", "C_0", "k_bs", "d_bs"),
    # a spec's [[elements]] (modelgen/physics/elements.py): every element has its own
    "element": ("k_e", "c_e", "k_e_yaw", "c_e_yaw", "d_e", "T_0", "C_0"),
}
#: Time-varying inputs of every wheelset (their defaults may be given per wheelset: ``k_px@w3``).
INPUTS = ("k_px", "k_py")


def ordered(names) -> list[str]:
    """``names`` in registry order, each per-body name (``m_f@f2``) right after its base name."""
    names = set(names)
    out = []
    for n in PARAMETERS:
        if n in names:
            out.append(n)
        out += sorted(k for k in names if k.partition("@")[0] == n and "@" in k)
    return out


def scoped(base: str, body: str) -> str:
    """The name of parameter ``base`` of one body (``m_f``, ``f2`` -> ``m_f@f2``)."""
    return f"{base}@{body}"


def get(name: str) -> Parameter:
    """Look a parameter up by name (``m_f`` or a per-body ``m_f@f2``); unknown names raise ``KeyError`` listing
    the close matches."""
    base, _, body = name.partition("@")
    if body:
        p = get(base)
        # bodies are named w<i>, f<j>, b<j> and c (the structure block's naming); any other scope is a spec's
        # suspension element
        what = "body" if re.fullmatch(r"[wfb]\d+|c", body) else "element"
        return Parameter(name, f"{p.latex}^{{({body})}}", f"{p.meaning}, {what} {body}", p.unit, p.default,
                         p.lower, p.upper, p.lower_open, p.source)
    try:
        return PARAMETERS[name]
    except KeyError:

        close = difflib.get_close_matches(name, PARAMETERS, n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise KeyError(f"unknown parameter {name!r}{hint}") from None


def default(name: str, values: dict[str, float] | None = None) -> float:
    """Default value of ``name``: a spec's ``values`` first (a per-body name, then its base name), then the
    registry."""
    values = values or {}
    base = name.partition("@")[0]
    for key in (name, base):
        if key in values:
            return float(values[key])
    return get(base).default
