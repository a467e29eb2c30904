"""Frequency weightings of whole-body vibration: their analog definition and their realisation on sampled signals.

Each weighting is the product of the standard's analog transfer functions (ISO 2631-1:1997, Annex A, Table A.2;
Wb: ISO 2631-4:2001, Annex A, the same as BS 6841:1987), s = j 2π f, ω_i = 2π f_i:

- band limiting, a second-order Butterworth high pass at f1 and low pass at f2:
  H_h = 1 / (1 + √2 ω1/s + (ω1/s)²),  H_l = 1 / (1 + √2 s/ω2 + (s/ω2)²);
- acceleration-velocity transition: H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + (s/ω4)²)  (f3 = ∞ for Wf: numerator 1);
- upward step: H_s = (1 + s/(Q5 ω5) + (s/ω5)²) / (1 + s/(Q6 ω6) + (s/ω6)²) · (ω5/ω6)²  (Wk, Wf, Wb only).

A sampled signal is weighted in the frequency domain (`weigh`): its discrete Fourier transform, zero-padded to at
least `PADDING` s beyond the signal so that the filter's response to the samples does not wrap around, is
multiplied by the analog H at every bin. The magnitude of the realisation is that of the analog definition at
every bin, at any sampling rate (no bilinear warping), and the output starts from rest like the simulated run.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Weighting:
    """The analog parameters of one weighting [Hz]; None where the standard has no such stage."""

    title: str
    f1: float
    f2: float
    f3: float | None
    f4: float
    q4: float
    f5: float | None = None
    q5: float | None = None
    f6: float | None = None
    q6: float | None = None

    def response(self, frequency) -> np.ndarray:
        """The complex transfer function H(j 2π f) at `frequency` [Hz] (an array; H(0) = 0)."""
        f = np.asarray(frequency, dtype=float)
        s = 2j * np.pi * np.where(f > 0, f, 1.0)  # f = 0 is set to 0 below: every weighting is a high pass
        w1, w2, w4 = (2 * np.pi * x for x in (self.f1, self.f2, self.f4))
        h = 1 / (1 + np.sqrt(2) * w1 / s + (w1 / s) ** 2) / (1 + np.sqrt(2) * s / w2 + (s / w2) ** 2)
        numerator = 1 if self.f3 is None else 1 + s / (2 * np.pi * self.f3)
        h = h * numerator / (1 + s / (self.q4 * w4) + (s / w4) ** 2)
        if self.f5 is not None:
            w5, w6 = 2 * np.pi * self.f5, 2 * np.pi * self.f6
            h = h * (1 + s / (self.q5 * w5) + (s / w5) ** 2) / (1 + s / (self.q6 * w6) + (s / w6) ** 2) * (w5 / w6) ** 2
        return np.where(f > 0, h, 0.0)


WEIGHTINGS: dict[str, Weighting] = {
    "Wk": Weighting(
        "vertical, seated, standing and recumbent (ISO 2631-1)", 0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91
    ),
    "Wd": Weighting("horizontal, seated, standing and recumbent (ISO 2631-1)", 0.4, 100, 2.0, 2.0, 0.63),
    "Wc": Weighting("seat back, fore-and-aft (ISO 2631-1)", 0.4, 100, 8.0, 8.0, 0.63),
    "We": Weighting("rotational, all axes (ISO 2631-1)", 0.4, 100, 1.0, 1.0, 0.63),
    "Wf": Weighting("vertical, motion sickness (ISO 2631-1)", 0.08, 0.63, None, 0.25, 0.86, 0.0625, 0.80, 0.1, 0.80),
    "Wb": Weighting("vertical, rail vehicles (ISO 2631-4, EN 12299)", 0.4, 100, 16.0, 16.0, 0.55, 2.5, 0.9, 4.0, 0.95),
}

PADDING = 60.0  # [s] of zeros after the signal: the slowest weighting (Wf, 0.08 Hz high pass) has decayed by then


def weigh(signal: np.ndarray, step: float, name: str) -> np.ndarray:
    """The signal `signal` (samples every `step` [s], from rest) weighted by WEIGHTINGS[name], same length."""
    n = signal.size
    size = 1 << int(np.ceil(np.log2(n + PADDING / step)))  # a power of two for the transform's speed
    frequency = np.fft.rfftfreq(size, step)
    spectrum = np.fft.rfft(signal, size) * WEIGHTINGS[name].response(frequency)
    return np.fft.irfft(spectrum, size)[:n]
