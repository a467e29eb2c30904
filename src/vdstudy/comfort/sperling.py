"""Sperling's ride index Wz of a rail vehicle from an acceleration a(t) [m/s²], sampled every `step` [s].

For one harmonic of amplitude b [cm/s²] at f [Hz] Sperling's index is Wz = (b B(f))^0.3 with the weighting
(in the form of Garg & Dukkipati, Dynamics of Railway Vehicle Systems, 1984)

    B(f) = 0.588 √((1.911 f² + (0.25 f²)²) / ((1 − 0.2777 f²)² + (1.563 f − 0.0368 f³)²))   vertical,
    1.25 B(f)                                                                          lateral;

Sperling combined several harmonics by Wz = (Σ Wz_i^10)^(1/10), which depends on how a random signal is cut into
harmonics; for random vibration the index is taken from the r.m.s. a_B [m/s²] of the B-weighted acceleration,
Wz = 100^0.3 · 2^0.15 · a_B^0.3 = 4.417 a_B^0.3, exact for one harmonic (b in cm/s² an amplitude, a_B in m/s² an
r.m.s.; Forstberg, Ride comfort and motion sickness in tilting trains, KTH 2000, eq. 3.1, rounds it to 4.42).
B is a magnitude without a phase: it is applied to the signal's transform (Parseval), which an r.m.s. allows.
`ride_quality`: the words of Sperling's ride-quality scale.
"""

from __future__ import annotations

import numpy as np

QUALITY = (
    (1.0, "very good"),
    (2.0, "good"),
    (3.0, "satisfactory"),
    (4.0, "acceptable for running"),
    (4.5, "not acceptable for running"),
)
LATERAL = 1.25  # the lateral weighting is this many times the vertical one
SCALE = 100.0**0.3 * 2.0**0.15  # Wz = SCALE · a_B^0.3 with a_B in m/s² (Sperling's b in cm/s², an amplitude)


def weighting(frequency, lateral: bool = False) -> np.ndarray:
    """Sperling's B(f) [-] at `frequency` [Hz] (vertical, or lateral)."""
    f = np.asarray(frequency, dtype=float)
    numerator = 1.911 * f**2 + (0.25 * f**2) ** 2
    denominator = (1 - 0.2777 * f**2) ** 2 + (1.563 * f - 0.0368 * f**3) ** 2
    return 0.588 * np.sqrt(numerator / denominator) * (LATERAL if lateral else 1.0)


def ride_index(a: np.ndarray, step: float, lateral: bool = False) -> float:
    """Wz [-] of the acceleration samples `a` [m/s²]: 4.417 a_B^0.3 with a_B the r.m.s. of the B-weighted signal
    (Parseval over the transform's bins; the mean is removed, B(0) = 0)."""
    spectrum = np.fft.rfft(a)
    frequency = np.fft.rfftfreq(a.size, step)
    power = np.abs(spectrum * weighting(frequency, lateral)) ** 2
    power[1:] *= 2  # one-sided: each bin but the mean and (for an even length) the last stands for two
    if a.size % 2 == 0:
        power[-1] /= 2
    return float(SCALE * (np.sqrt(power.sum()) / a.size) ** 0.3)


def ride_quality(wz: float) -> str:
    """Sperling's ride-quality words for `wz`."""
    return next((word for limit, word in QUALITY if wz < limit), "dangerous")
