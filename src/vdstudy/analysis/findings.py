"""Claims a study states about its results (its `findings:`), checked against this model's numbers."""

from __future__ import annotations


def verdict(finding, larger: float, smaller: float) -> dict:
    """A finding's claim with both sides' values and whether larger > factor × smaller holds."""
    return {
        "claim": finding.claim,
        "larger": larger,
        "smaller": smaller,
        "factor": finding.factor,
        "holds": bool(larger > finding.factor * smaller),
    }
