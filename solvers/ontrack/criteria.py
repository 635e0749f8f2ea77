"""The running-behaviour criteria of EN 14363 / UIC 518 and the Sperling ride index, on sampled signals.

Definitions (EN 14363:2016+A1:2018, sections 7.5-7.6 and Annex C, and UIC 518:2009, which it follows):

* **Running stability, full method** (EN 14363 7.6.3.2.2): the sum of guiding forces of each wheelset,
  Sigma Y = Y_left - Y_right (track-shifting force, N), band-pass filtered f0 +- 2 Hz (f0 the frequency of the
  instability), then its rms over a 100 m window sliding in 10 m steps; limit half of the Prud'homme limit,
  (Sigma Y_rms)_lim = (10 + P0/3) / 2 kN, P0 the static axle load in kN.
* **Running stability, simplified method** (7.6.3.2.3): the bogie-frame lateral acceleration, band-pass
  f0 +- 2 Hz, rms over 100 m (10 m steps); limit (12 - m_b / 5) / 2 m/s^2, m_b the bogie mass in t.
* **Safety against derailment** (7.6.3.3): Y/Q of each wheel, low-pass 20 Hz, mean over a 2 m window sliding
  in 0.5 m steps; limit 0.8 (curves of R >= 250 m).
* **Track loading** (7.6.4, Prud'homme): Sigma Y of each wheelset, low-pass 20 Hz, 2 m sliding mean; limit
  alpha (10 + P0/3) kN, alpha = 1 for passenger vehicles and locomotives (0.85 for freight wagons).
* **Ride**: carbody lateral acceleration rms (band 0.4-10 Hz, EN 14363's ride filtering), and Sperling's
  index Wz for lateral vibration (Sperling 1941, as given by Garg and Dukkipati 1984, eq 11.1 and Table 11.1):
  for a harmonic of amplitude a (cm/s^2) at f (Hz), Wz = 0.896 (a^3 F(f) / f)^(1/10) with the lateral
  correction F = 0.8 f^2 (0.5-5.4 Hz), 650 / f^2 (5.4-26 Hz), 1 (above 26 Hz); a spectrum combines as
  Wz = (sum Wz_i^10)^(1/10), evaluated here on consecutive 5 s sections of the record (the maximum is
  reported).

Filters are 4th-order Butterworth (scipy.signal), applied forward and backward so they add no phase lag;
the lower band edge is kept at 0.3 Hz or above.  Windows move along the distance s (m), so the speed does not
change what a window means.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import butter, sosfiltfilt

#: default limits and windows (EN 14363 values)
Y_OVER_Q_LIMIT = 0.8
ALPHA_PRUDHOMME = 1.0
STABILITY_WINDOW_M = 100.0
STABILITY_STEP_M = 10.0
SAFETY_WINDOW_M = 2.0
SAFETY_STEP_M = 0.5
SAFETY_LOWPASS_HZ = 20.0
BAND_HALF_WIDTH_HZ = 2.0
RIDE_BAND_HZ = (0.4, 10.0)
SPERLING_SECTION_S = 5.0


def bandpass(x: np.ndarray, fs: float, lo: float, hi: float) -> np.ndarray:
    """Zero-phase 4th-order Butterworth band-pass of ``x`` sampled at ``fs`` (Hz) between lo and hi (Hz)."""
    lo = max(lo, 0.3)
    hi = min(hi, 0.45 * fs)
    if not lo < hi:
        raise ValueError(f"band {lo:g}-{hi:g} Hz is empty at a sampling rate of {fs:g} Hz")
    sos = butter(4, [lo, hi], btype="bandpass", fs=fs, output="sos")
    return sosfiltfilt(sos, x, axis=0)


def lowpass(x: np.ndarray, fs: float, fc: float) -> np.ndarray:
    """Zero-phase 4th-order Butterworth low-pass at fc (Hz)."""
    if fc >= 0.45 * fs:
        return np.asarray(x, dtype=float)
    sos = butter(4, fc, btype="lowpass", fs=fs, output="sos")
    return sosfiltfilt(sos, x, axis=0)


def sliding(s: np.ndarray, x: np.ndarray, window_m: float, step_m: float, kind: str,
            allow_short: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(window centres (m), mean or rms of ``x`` over each window) for windows of ``window_m`` (m) moved by
    ``step_m`` along the distance ``s`` (m, increasing, evenly sampled); windows lie entirely in the record.
    ``allow_short``: a record shorter than the window gives one window over all of it (a run that ended early)."""
    if len(s) < 2 or s[-1] - s[0] < window_m:
        if not allow_short or len(s) < 2:
            raise ValueError(f"the record covers {s[-1] - s[0] if len(s) else 0:.1f} m, shorter than the "
                             f"{window_m:g} m window")
        window_m = s[-1] - s[0]
    ds = (s[-1] - s[0]) / (len(s) - 1)
    n_win = max(1, int(round(window_m / ds)))
    v = np.asarray(x, dtype=float) ** 2 if kind == "rms" else np.asarray(x, dtype=float)
    c = np.concatenate([[0.0], np.cumsum(v)])
    starts = np.arange(0, len(s) - n_win + 1, max(1, int(round(step_m / ds))))
    vals = (c[starts + n_win] - c[starts]) / n_win
    centres = s[starts] + 0.5 * n_win * ds
    return centres, (np.sqrt(np.maximum(vals, 0.0)) if kind == "rms" else vals)


def prudhomme_limit_n(p0_n: float, alpha: float = ALPHA_PRUDHOMME) -> float:
    """alpha (10 + P0/3) kN, in N, for the static axle load P0 (N)."""
    return alpha * (10e3 + p0_n / 3.0)


def bogie_accel_limit(bogie_mass_kg: float) -> float:
    """(12 - m_b/5)/2 m/s^2 for the bogie mass m_b (kg)."""
    return (12.0 - bogie_mass_kg / 1e3 / 5.0) / 2.0


def sperling_factor(f: np.ndarray) -> np.ndarray:
    """Sperling's lateral frequency correction F(f) (f in Hz)."""
    f = np.asarray(f, dtype=float)
    return np.where(f < 5.4, 0.8 * f ** 2, np.where(f < 26.0, 650.0 / np.maximum(f, 1e-12) ** 2, 1.0))


def sperling_wz(a: np.ndarray, fs: float, section_s: float = SPERLING_SECTION_S) -> float:
    """Largest Sperling lateral ride index Wz of the acceleration ``a`` (m/s^2, sampled at fs Hz) over
    consecutive sections of ``section_s`` (s); frequencies below 0.5 Hz are left out."""
    n = int(round(section_s * fs))
    if len(a) < n:
        n = len(a)
    out = 0.0
    for k in range(0, len(a) - n + 1, n):
        seg = np.asarray(a[k: k + n], dtype=float) * 100.0  # cm/s^2
        spec = np.fft.rfft(seg - seg.mean())
        f = np.fft.rfftfreq(n, 1.0 / fs)
        amp = 2.0 * np.abs(spec) / n
        use = f >= 0.5
        wz10 = 0.896 ** 10 * np.sum(amp[use] ** 3 * sperling_factor(f[use]) / f[use])
        out = max(out, float(wz10 ** 0.1))
    return out


def worst(s: np.ndarray, signals: dict[str, np.ndarray], window_m: float, step_m: float, kind: str,
          absolute: bool = False, allow_short: bool = False) -> tuple[float, float, str, dict]:
    """(largest windowed value, its distance (m), the signal it came from, every signal's windowed series)."""
    best = (-np.inf, float("nan"), "")
    series = {}
    for name, x in signals.items():
        c, v = sliding(s, x, window_m, step_m, kind, allow_short)
        v = np.abs(v) if absolute else v
        series[name] = (c, v)
        k = int(np.argmax(v))
        if v[k] > best[0]:
            best = (float(v[k]), float(c[k]), name)
    return best[0], best[1], best[2], series
