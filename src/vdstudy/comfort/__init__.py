"""Ride comfort: frequency weightings of whole-body vibration (weighting) and the ISO 2631-1 evaluation of a
weighted acceleration (iso2631), used by the metric kind `iso2631` (vdstudy.metrics.iso2631)."""
