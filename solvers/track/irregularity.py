"""Track irregularities: measured files and synthetic tracks from standard spectra.

Quantities (m): **alignment** (lateral position of the track centreline, positive to the left), **cross-level**
(height of the right rail above the left; an angle cross_level / rail spacing adds to the cant), **gauge**
deviation (positive when wider: the left rail moves left, the right rail right, by half of it each).

Spectra are one-sided power spectral densities S(Omega) in m^2/(rad/m) over the spatial angular frequency
Omega = 2 pi / wavelength (rad/m), so that the variance is the integral of S over Omega > 0.

* **FRA classes 1-6** (US Federal Railroad Administration, as tabulated by Garg and Dukkipati, *Dynamics of
  Railway Vehicle Systems*, 1984, Table 10.2, after Hamid and Yang 1981): alignment
  S_a = k A_a Omega_c^2 / (Omega^2 (Omega^2 + Omega_c^2)); cross-level and gauge
  S_c = S_g = 4 k A_v Omega_c^2 / ((Omega^2 + Omega_c^2)(Omega^2 + Omega_s^2)), k = 0.25, A in cm^2 rad/m and
  S in cm^2/(rad/m) (converted here to m^2/(rad/m)); the cross-level is the rails' height difference.
* **ERRI B176 low / high** (the "German" spectra; ORE B176 report, as used by Claus and Schiehlen 1998 and in
  SIMPACK/GENSYS): alignment S_a = A_a Omega_c^2 / ((Omega^2 + Omega_r^2)(Omega^2 + Omega_c^2)); gauge
  S_g = A_g Omega_c^2 Omega^2 / ((Omega^2 + Omega_r^2)(Omega^2 + Omega_c^2)(Omega^2 + Omega_s^2)); cross-level
  angle S_phi = (A_v / b^2) Omega_c^2 Omega^2 / ((Omega^2 + Omega_r^2)(Omega^2 + Omega_c^2)(Omega^2 + Omega_s^2))
  in rad^2/(rad/m), b = 0.75 m, with Omega_c = 0.8246, Omega_r = 0.0206, Omega_s = 0.4380 rad/m; the height
  difference is 2 b times the angle.

Synthesis is a sum of harmonics with the spectrum's amplitudes sqrt(2 S(Omega_k) dOmega) on the FFT grid of the
track and independent uniform random phases from ``numpy.random.default_rng(seed)`` (Shinozuka's spectral
representation), restricted to the wavelength band (3-150 m by default, EN 13848-2's D1+D2 range); the same
seed gives the same track bit for bit on every machine.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.signal import welch

from railhunt.solvers.runtime.structure import MAX_IRREGULARITY_M

QUANTITIES = ("alignment", "cross_level", "gauge")
#: FRA class -> (A_v, A_a in cm^2 rad/m, Omega_s, Omega_c in rad/m); Garg and Dukkipati 1984, Table 10.2
FRA = {1: (1.2107, 3.3634, 0.6046, 0.8245), 2: (1.0181, 1.2107, 0.9308, 0.8245),
       3: (0.6816, 0.4128, 0.8520, 0.8245), 4: (0.5376, 0.3027, 1.1312, 0.8245),
       5: (0.2095, 0.0762, 0.8209, 0.8245), 6: (0.0339, 0.0339, 0.4380, 0.8245)}
FRA_K = 0.25
#: ERRI B176 level -> (A_a, A_v, A_g in m rad)
ERRI = {"low": (2.119e-7, 4.032e-7, 5.32e-8), "high": (6.125e-7, 1.080e-6, 1.032e-7)}
ERRI_OMEGA = {"c": 0.8246, "r": 0.0206, "s": 0.4380}
ERRI_B = 0.75
SPECTRA = tuple(f"fra{k}" for k in FRA) + ("erri_low", "erri_high")
RAIL_SPACING_M = 1.5
#: Rows of a measured irregularity file: the track-test's longest route (``MAX_ROUTE_M``) at 0.25 m spacing
MAX_IRREGULARITY_ROWS = 200_000


@dataclass(frozen=True)
class Irregularities:
    """Alignment, cross-level and gauge deviation (m) at the points ``s`` (m), interpolated between them."""

    s: np.ndarray
    alignment: np.ndarray
    cross_level: np.ndarray
    gauge: np.ndarray
    source: str = ""

    @property
    def length_m(self) -> float:
        return float(self.s[-1] - self.s[0])

    def shifted(self, ds: float) -> Irregularities:
        return Irregularities(self.s + ds, self.alignment, self.cross_level, self.gauge, self.source)


def psd(spectrum: str, quantity: str, omega) -> np.ndarray:
    """One-sided PSD (m^2/(rad/m)) of ``quantity`` in ``spectrum`` at Omega (rad/m); cross-level as the rails'
    height difference."""
    w2 = np.asarray(omega, dtype=float) ** 2
    if spectrum.startswith("fra"):
        A_v, A_a, Om_s, Om_c = FRA[int(spectrum[3:])]
        with np.errstate(divide="ignore"):
            if quantity == "alignment":
                s = FRA_K * A_a * Om_c ** 2 / (w2 * (w2 + Om_c ** 2))
            else:
                s = 4 * FRA_K * A_v * Om_c ** 2 / ((w2 + Om_c ** 2) * (w2 + Om_s ** 2))
        return s * 1e-4
    if spectrum.startswith("erri_"):
        A_a, A_v, A_g = ERRI[spectrum[5:]]
        c, r, s_ = (ERRI_OMEGA[k] ** 2 for k in ("c", "r", "s"))
        if quantity == "alignment":
            return A_a * c / ((w2 + r) * (w2 + c))
        shape = c * w2 / ((w2 + r) * (w2 + c) * (w2 + s_))
        if quantity == "gauge":
            return A_g * shape
        return (2 * ERRI_B) ** 2 * (A_v / ERRI_B ** 2) * shape
    raise ValueError(f"--spectrum {spectrum!r} is unknown; choose one of {', '.join(SPECTRA)}")


def check_spectrum(name: str) -> str:
    if name not in SPECTRA:
        raise ValueError(f"--spectrum {name!r} is unknown; choose one of {', '.join(SPECTRA)}")
    return name


def synthesise(spectrum: str, length_m: float, seed: int = 0, ds: float = 0.25,
               band_m: tuple[float, float] = (3.0, 150.0)) -> Irregularities:
    """A random track of ``length_m`` (m) sampled every ``ds`` (m) with the spectrum's PSD over the wavelength
    band ``band_m`` (m); reproducible from ``seed``."""
    check_spectrum(spectrum)
    if not 10.0 <= length_m <= 1e6:
        raise ValueError(f"--length {length_m:g} m is out of range; allowed [10, 1e6] m")
    if not 0 < band_m[0] < band_m[1]:
        raise ValueError(f"wavelength band {band_m} m must be increasing and positive")
    if not 0 < ds <= band_m[0] / 4:
        raise ValueError(f"sample spacing {ds:g} m must be in (0, {band_m[0] / 4:g}] m (four per shortest wavelength)")
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"--seed must be a non-negative integer, got {seed!r}")
    n = int(math.ceil(length_m / ds)) + 1
    n_fft = 1 << int(math.ceil(math.log2(max(n, 16))))  # the record's FFT grid, its period longer than the track
    omega = 2 * np.pi * np.fft.rfftfreq(n_fft, ds)
    d_omega = omega[1] - omega[0]
    inside = (omega >= 2 * np.pi / band_m[1]) & (omega <= 2 * np.pi / band_m[0])
    rng = np.random.default_rng(seed)
    out = {}
    for q in QUANTITIES:
        phase = rng.uniform(0.0, 2 * np.pi, omega.size)  # drawn for every line, so bands do not shift the stream
        amp = np.zeros(omega.size)
        amp[inside] = np.sqrt(2 * psd(spectrum, q, omega[inside]) * d_omega)
        # sum_k amp_k cos(omega_k s + phase_k) by the inverse real FFT
        spec = amp * np.exp(1j * phase) * (n_fft / 2)
        out[q] = np.fft.irfft(spec, n_fft)[:n]
    s = ds * np.arange(n)
    return Irregularities(s, out["alignment"], out["cross_level"], out["gauge"], f"{spectrum} seed {seed}")


def periodogram(values: np.ndarray, ds: float) -> tuple[np.ndarray, np.ndarray]:
    """(Omega rad/m, one-sided PSD m^2/(rad/m)) of a sampled irregularity by Welch's method (scipy.signal)."""

    f, pxx = welch(values, fs=1.0 / ds, nperseg=min(len(values), 4096), detrend="constant")
    return 2 * np.pi * f, pxx / (2 * np.pi)


def _column(name: str, unit_default: str | None):
    """(quantity, factor to m) of a measured file's column name (``alignment_mm``), None if unknown."""
    for q in ("s",) + QUANTITIES:
        for u, f in (("mm", 1e-3), ("m", 1.0)):
            if name == f"{q}_{u}":
                return q, f
        if name == q and unit_default is not None:
            return q, {"mm": 1e-3, "m": 1.0}[unit_default]
    return None


def load_irregularities(path: str | Path, unit: str | None = None) -> Irregularities:
    """Measured irregularities from a CSV file: columns ``s_m`` and any of ``alignment``, ``cross_level``,
    ``gauge`` with their unit in the name (``alignment_mm``) or, for bare names, from ``unit`` ("mm" or "m")."""
    path = Path(path)
    if unit not in (None, "mm", "m"):
        raise ValueError(f"--irregularity-unit must be mm or m, got {unit!r}")
    if path.is_dir():
        raise ValueError(f"--irregularities {path}: is a folder, not a CSV file")
    if not path.is_file():
        raise ValueError(f"--irregularities {path}: no such file")
    try:
        rows = []
        with open(path, newline="", encoding="utf-8-sig") as fh:  # a spreadsheet's byte-order mark is no column
            for r in csv.reader(fh):
                if r and not r[0].lstrip().startswith("#"):
                    rows.append(r)
                    if len(rows) - 1 > MAX_IRREGULARITY_ROWS:  # said at once, not after reading it all
                        raise ValueError(f"irregularities {path}: more than {MAX_IRREGULARITY_ROWS} rows (a "
                                         f"{MAX_IRREGULARITY_ROWS // 4000} km route at 0.25 m spacing); split it")
    except UnicodeDecodeError as e:
        raise ValueError(f"irregularities {path}: not a text CSV file (byte {e.start} is not UTF-8)") from None
    except csv.Error as e:
        raise ValueError(f"irregularities {path}: not a CSV file ({e})") from None
    if len(rows) < 3:
        raise ValueError(f"irregularities {path}: needs a header and at least two rows")
    header = [h.strip().lower() for h in rows[0]]
    cols = {}
    for i, h in enumerate(header):
        c = _column(h, unit)
        if c is None:
            hint = " (or give --irregularity-unit)" if h in QUANTITIES else ""
            raise ValueError(f"irregularities {path}: column {h!r} must be s_m or one of alignment, cross_level, "
                             f"gauge with its unit, e.g. alignment_mm{hint}")
        cols[c[0]] = (i, c[1])
    if "s" not in cols:
        raise ValueError(f"irregularities {path}: missing column s_m")
    if len(cols) == 1:
        raise ValueError(f"irregularities {path}: only the column s_m; give at least one of alignment, cross_level, "
                         f"gauge with its unit, e.g. alignment_mm")
    try:
        data = np.array([[float(v) for v in r] for r in rows[1:]])
    except ValueError:
        raise ValueError(f"irregularities {path}: a row is not numbers (or has a missing value)") from None
    if data.ndim != 2 or data.shape[1] != len(header):
        raise ValueError(f"irregularities {path}: every row needs {len(header)} values")
    if not np.all(np.isfinite(data)):
        k = int(np.argmax(~np.all(np.isfinite(data), axis=1)))
        raise ValueError(f"irregularities {path}, row {k + 2}: NaN or infinite value")
    s = data[:, cols["s"][0]] * cols["s"][1]
    ds = np.diff(s)
    if np.any(ds <= 0):
        k = int(np.argmax(ds <= 0))
        raise ValueError(f"irregularities {path}, row {k + 3}: s must increase strictly ({s[k + 1]:g} m after "
                         f"{s[k]:g} m)")
    if ds.max() > 1.0:
        k = int(np.argmax(ds))
        raise ValueError(f"irregularities {path}, row {k + 3}: a gap of {ds[k]:g} m; samples must be at most 1 m "
                         f"apart (wavelengths down to 3 m)")
    vals = {}
    for q in QUANTITIES:
        if q in cols:
            v = data[:, cols[q][0]] * cols[q][1]
            if np.max(np.abs(v)) > MAX_IRREGULARITY_M:
                raise ValueError(f"irregularities {path}: {q} reaches {np.max(np.abs(v)):g} m; at most "
                                 f"{MAX_IRREGULARITY_M:g} m (is the unit right? mm read as m?)")
            vals[q] = v
        else:
            vals[q] = np.zeros(len(s))
    return Irregularities(s, vals["alignment"], vals["cross_level"], vals["gauge"], str(path))


def none(length_m: float) -> Irregularities:
    return Irregularities(np.array([0.0, length_m]), np.zeros(2), np.zeros(2), np.zeros(2), "none")
