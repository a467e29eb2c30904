"""Ride comfort (vdstudy.comfort): the frequency weightings against the tables of ISO 2631-1:1997 and against a
second evaluation of their analog definition, their sampled realisation, and the ISO 2631-1 quantities of a sine
against their closed forms."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from vdstudy.comfort import iso2631
from vdstudy.comfort.weighting import WEIGHTINGS, weigh

# ISO 2631-1:1997 Table 3 (Wk, Wd, Wf) and Table 4 (Wc, We): weighting factors × 1000 at the one-third octave
# band centres [Hz]. Wd at 10 Hz is 202 (the factor falls by about 0.8 from band to band there: 253, 202, 161).
# the nominal one-third-octave band centres from 0.02 to 80 Hz
THIRD_OCTAVES = [0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08] + [
    round(m * 10.0**e, 4) for e in (-1, 0, 1) for m in (1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0)
]
BANDS = THIRD_OCTAVES[THIRD_OCTAVES.index(0.1) :]  # 0.1 ... 80 Hz
TABLES = {
    "Wk": [
        31.2,
        48.6,
        79.0,
        121,
        182,
        263,
        352,
        418,
        459,
        477,
        482,
        484,
        494,
        531,
        631,
        804,
        967,
        1039,
        1054,
        1036,
        988,
        902,
        768,
        636,
        513,
        405,
        314,
        246,
        186,
        132,
    ],
    "Wd": [
        62.4,
        97.3,
        158,
        243,
        365,
        530,
        713,
        853,
        944,
        992,
        1011,
        1008,
        968,
        890,
        776,
        642,
        512,
        409,
        323,
        253,
        202,
        161,
        125,
        100,
        80.0,
        63.2,
        49.4,
        38.8,
        29.5,
        21.1,
    ],
    "Wc": [
        62.4,
        97.2,
        158,
        243,
        364,
        527,
        708,
        843,
        929,
        972,
        991,
        1000,
        1007,
        1012,
        1017,
        1022,
        1024,
        1013,
        974,
        891,
        776,
        647,
        512,
        409,
        325,
        256,
        199,
        156,
        118,
        84.4,
    ],
    "We": [
        62.5,
        97.5,
        159,
        245,
        368,
        536,
        723,
        862,
        939,
        941,
        880,
        772,
        632,
        512,
        409,
        323,
        253,
        202,
        160,
        125,
        100,
        80.1,
        62.5,
        50.0,
        39.9,
        31.6,
        24.7,
        19.4,
        14.8,
        10.5,
    ],
}
WF_BANDS = THIRD_OCTAVES[: THIRD_OCTAVES.index(4.0) + 1]  # 0.02 ... 4 Hz
WF_TABLE = [
    24.2,
    37.7,
    59.7,
    97.1,
    157,
    267,
    461,
    695,
    895,
    1006,
    992,
    854,
    619,
    384,
    224,
    116,
    53.0,
    23.5,
    9.98,
    3.77,
    1.55,
    0.64,
    0.25,
    0.097,
]


def _tabulated():
    yield from ((name, BANDS, values) for name, values in TABLES.items())
    yield "Wf", WF_BANDS, WF_TABLE


def _half_unit(value: float) -> float:
    """Half a unit of the last of the three significant digits the table prints (two below 1)."""
    digits = 2 if value < 1 else 3
    return 0.5 * 10.0 ** (np.floor(np.log10(value)) - digits + 1)


@pytest.mark.parametrize(("name", "bands", "table"), list(_tabulated()), ids=lambda x: x if isinstance(x, str) else "")
def test_each_weighting_matches_the_standards_table(name, bands, table):
    """|H| at every band centre within the table's rounding (plus 0.1 %): the parameters and the formulas are the
    standard's. Largest deviations: Wk 0.28 % (80 Hz), Wd 0.33 % (16 Hz), Wc 0.39 % (63 Hz), We 0.36 % (8 Hz),
    Wf 0.9 % at 3.15 Hz, where the table prints 0.25 (two digits)."""
    magnitude = np.abs(WEIGHTINGS[name].response(np.array(bands))) * 1000
    for band, value, ours in zip(bands, table, magnitude, strict=True):
        assert abs(ours - value) <= _half_unit(value) + 1e-3 * value, f"{name} at {band} Hz: {ours:.4g} vs {value}"


def _polynomial_response(name: str, frequency: np.ndarray) -> np.ndarray:
    """The weighting's analog response as a ratio of polynomials in s multiplied out by numpy (scipy.signal.freqs),
    a second evaluation of the definition."""
    w = WEIGHTINGS[name]
    omega = {k: 2 * np.pi * getattr(w, k) for k in ("f1", "f2", "f4", "f5", "f6") if getattr(w, k) is not None}
    num = np.polymul([1, 0, 0], [omega["f2"] ** 2])  # s² ω2²
    den = np.polymul([1, np.sqrt(2) * omega["f1"], omega["f1"] ** 2], [1, np.sqrt(2) * omega["f2"], omega["f2"] ** 2])
    num = np.polymul(num, [1 / (2 * np.pi * w.f3), 1] if w.f3 else [1])
    den = np.polymul(den, [1 / omega["f4"] ** 2, 1 / (w.q4 * omega["f4"]), 1])
    if w.f5 is not None:
        num = np.polymul(
            num, np.array([1 / omega["f5"] ** 2, 1 / (w.q5 * omega["f5"]), 1]) * (omega["f5"] / omega["f6"]) ** 2
        )
        den = np.polymul(den, [1 / omega["f6"] ** 2, 1 / (w.q6 * omega["f6"]), 1])
    return signal.freqs(num, den, 2 * np.pi * frequency)[1]


@pytest.mark.parametrize("name", list(WEIGHTINGS))
def test_each_weighting_matches_its_definition_multiplied_out(name):
    frequency = np.logspace(-2, np.log10(400), 200)
    ours = WEIGHTINGS[name].response(frequency)
    assert ours == pytest.approx(_polynomial_response(name, frequency), rel=1e-9)


@pytest.mark.parametrize("name", list(WEIGHTINGS))
def test_the_sampled_weighting_has_the_analog_magnitude_up_to_80_hz(name):
    """Sines sampled at 1 kHz (the default output step), weighted from rest: the steady amplitude is A |H(f)|
    within 0.1 % (the r.m.s. of the last 15 s; measured: 8e-5 for Wf, whose start-up is slowest, 3e-9 for the
    others). Wf up to 4 Hz, where its table ends (beyond it Wf is below 1e-4)."""
    step, duration = 1e-3, 40.0
    time = np.arange(0.0, duration, step)
    for frequency in [0.5, 1.0, 4.0] + ([16.0, 50.0, 80.0] if name != "Wf" else []):
        weighted = weigh(2.0 * np.sin(2 * np.pi * frequency * time), step, name)
        late = weighted[time >= duration - 15.0]
        expected = 2.0 * abs(WEIGHTINGS[name].response(np.array([frequency]))[0]) / np.sqrt(2)
        assert iso2631.weighted_rms(late) == pytest.approx(expected, rel=1e-3), f"{frequency} Hz"


def test_a_weighted_sine_gives_the_closed_forms():
    """a(t) = A sin(2π f t) with A |Wk(f)| = a: a_w = a/√2, MTVV = a/√2, VDV = a (3T/8)^¼, crest factor √2; the
    weighting is applied by hand to a whole number of periods so no start-up transient enters."""
    step, duration, frequency, amplitude = 1e-3, 20.0, 5.0, 1.3
    time = np.arange(0.0, duration, step)
    a = amplitude * np.sin(2 * np.pi * frequency * time)
    assert iso2631.weighted_rms(a) == pytest.approx(amplitude / np.sqrt(2), rel=1e-9)
    assert iso2631.mtvv(a, step) == pytest.approx(amplitude / np.sqrt(2), rel=1e-6)
    assert iso2631.vibration_dose(a, step) == pytest.approx(amplitude * (3 * duration / 8) ** 0.25, rel=1e-9)
    assert iso2631.crest_factor(a) == pytest.approx(np.sqrt(2), rel=1e-6)


def test_the_running_rms_sees_a_burst_that_the_overall_rms_averages_away():
    """1 s of a 2 m/s² sine in 20 s of rest: MTVV = 2/√2, a_w = 2/√2 · √(1/20), VDV = 2 (3/8)^¼."""
    step = 1e-3
    time = np.arange(0.0, 20.0, step)
    a = np.where((time >= 5.0) & (time < 6.0), 2.0 * np.sin(2 * np.pi * 4.0 * time), 0.0)
    assert iso2631.mtvv(a, step) == pytest.approx(np.sqrt(2), rel=1e-3)
    assert iso2631.weighted_rms(a) == pytest.approx(np.sqrt(2) * np.sqrt(1 / 20), rel=1e-6)
    assert iso2631.vibration_dose(a, step) == pytest.approx(2.0 * (3 / 8) ** 0.25, rel=1e-6)


def test_axes_combine_with_their_factors():
    assert iso2631.combined([0.3, 0.4, 1.0], [1.4, 1.4, 1.0], 2) == pytest.approx(np.sqrt(0.42**2 + 0.56**2 + 1.0))
    assert iso2631.combined([1.0, 2.0], [1.0, 1.0], 4) == pytest.approx(17**0.25)


@pytest.mark.parametrize(
    ("a_v", "words"),
    [
        (0.2, "not uncomfortable"),
        (0.4, "a little uncomfortable"),
        (0.55, "a little uncomfortable / fairly uncomfortable"),
        (0.9, "fairly uncomfortable / uncomfortable"),
        (1.4, "uncomfortable / very uncomfortable"),
        (3.0, "extremely uncomfortable"),
    ],
)
def test_comfort_reactions_of_annex_c(a_v, words):
    assert iso2631.comfort_reaction(a_v) == words


@pytest.mark.parametrize("frequency", [1.0, 2.0, 4.0])
def test_sperlings_index_of_a_harmonic(frequency):
    """b = 50 cm/s² at f: Wz = (b B(f))^0.3 exactly (the r.m.s. form 4.417 a_B^0.3 is the same), and within 2 % of
    Sperling's original 0.896 (b³ F(f) / f)^0.1 with F = 0.325 f² (vertical, 0.5-5.9 Hz); lateral 1.25^0.3 times
    the vertical."""
    from vdstudy.comfort.sperling import ride_index, weighting

    step = 1e-3
    time = np.arange(0.0, 20.0, step)  # whole periods
    a = 0.5 * np.sin(2 * np.pi * frequency * time)  # 50 cm/s²
    b = 50.0
    assert ride_index(a, step) == pytest.approx((b * weighting(frequency)) ** 0.3, rel=1e-9)
    assert ride_index(a, step) == pytest.approx(0.896 * (b**3 * 0.325 * frequency**2 / frequency) ** 0.1, rel=0.02)
    assert ride_index(a, step, lateral=True) == pytest.approx(1.25**0.3 * ride_index(a, step), rel=1e-12)


def test_sperlings_index_of_two_harmonics_is_that_of_their_weighted_rms():
    """Two harmonics: a_B² = Σ (A_i B_i)² / 2, Wz = 4.417 a_B^0.3 (not Sperling's tenth-power sum of the two, which
    differs: that rule depends on how a random signal is cut into harmonics)."""
    from vdstudy.comfort.sperling import SCALE, ride_index, ride_quality, weighting

    step = 1e-3
    time = np.arange(0.0, 20.0, step)
    first, second = 0.4 * np.sin(2 * np.pi * 1.5 * time), 0.3 * np.sin(2 * np.pi * 6.0 * time)
    a_b = np.sqrt(((0.4 * weighting(1.5)) ** 2 + (0.3 * weighting(6.0)) ** 2) / 2)
    assert ride_index(first + second, step) == pytest.approx(SCALE * a_b**0.3, rel=1e-9)
    tenth_power = (ride_index(first, step) ** 10 + ride_index(second, step) ** 10) ** 0.1
    assert abs(ride_index(first + second, step) / tenth_power - 1) > 0.01
    assert [ride_quality(w) for w in (0.5, 1.5, 2.5, 3.5, 4.2, 5.0)] == [
        "very good",
        "good",
        "satisfactory",
        "acceptable for running",
        "not acceptable for running",
        "dangerous",
    ]
