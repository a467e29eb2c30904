"""ISO 2631-1:1997 evaluation of a frequency-weighted acceleration a_w(t) [m/s²], sampled every `step` [s].

- weighted r.m.s. a_w = (1/T ∫ a_w² dt)^½, the basic evaluation method (clause 6.1);
- running r.m.s. with linear integration over the last τ = 1 s (clause 6.3.1) and its maximum, the maximum
  transient vibration value MTVV; before τ has passed the window is the run so far;
- vibration dose value VDV = (∫ a_w⁴ dt)^¼ [m/s^1.75] (clause 6.3.2);
- crest factor = max |a_w| / a_w (clause 6.2);
- several axes combine as a_v = (Σ k² a_w²)^½, the vibration total value (clause 8.2, with its k for comfort),
  and VDV_total = (Σ (k VDV)⁴)^¼;
- `comfort_reaction`: the likely reactions of Annex C to the vibration total value a_v in public transport.
Integrals are sums of samples × step (the rectangle rule); the samples start and end at the run's own ends.
"""

from __future__ import annotations

import numpy as np

TAU = 1.0  # [s] the integration time of the running r.m.s. that ISO 2631-1 recommends for MTVV

# Annex C: the bands overlap, so a value may fall in two of them (then both words are given).
REACTIONS = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, np.inf, "extremely uncomfortable"),
)


def weighted_rms(a: np.ndarray) -> float:
    """a_w [m/s²]: the r.m.s. of the weighted samples `a` [m/s²]."""
    return float(np.sqrt(np.mean(np.square(a))))


def running_rms(a: np.ndarray, step: float, tau: float = TAU) -> np.ndarray:
    """The running r.m.s. [m/s²] at every sample: over the last `tau` [s] (fewer samples before tau has passed)."""
    width = max(1, int(round(tau / step)))
    total = np.concatenate([[0.0], np.cumsum(np.square(a))])
    end = np.arange(1, a.size + 1)
    start = np.maximum(end - width, 0)
    return np.sqrt((total[end] - total[start]) / (end - start))


def mtvv(a: np.ndarray, step: float, tau: float = TAU) -> float:
    """Maximum transient vibration value [m/s²]: the largest running r.m.s. once `tau` has passed (the whole run
    when it is shorter)."""
    width = max(1, int(round(tau / step)))
    running = running_rms(a, step, tau)
    return float(running[min(width, a.size) - 1 :].max())


def vibration_dose(a: np.ndarray, step: float) -> float:
    """VDV [m/s^1.75]: (∫ a_w⁴ dt)^¼."""
    return float((np.sum(np.power(a, 4)) * step) ** 0.25)


def crest_factor(a: np.ndarray) -> float:
    """Peak over r.m.s. of the weighted samples [-]."""
    return float(np.max(np.abs(a)) / weighted_rms(a))


def combined(values, factors, power: int) -> float:
    """(Σ (k v)^power)^(1/power) over the axes: power 2 gives a_v from a_w, power 4 the total VDV."""
    return float(np.sum(np.power(np.multiply(factors, values), power)) ** (1.0 / power))


def comfort_reaction(a_v: float) -> str:
    """The reaction of Annex C to `a_v` [m/s²], both words where its bands overlap ('a little uncomfortable
    / fairly uncomfortable')."""
    return " / ".join(word for low, high, word in REACTIONS if low <= a_v < high)
