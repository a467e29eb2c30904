"""What a force-element family is: the inputs it reads and the description of its force and internal states."""

from __future__ import annotations

from dataclasses import dataclass

from vdstudy.model.network import Expression


@dataclass(frozen=True)
class ElementInputs:
    """The network inputs one element reads, as expressions."""

    argument: Expression  # s [m or rad]
    rate: Expression  # ṡ [m/s or rad/s]
    internal: tuple[Expression, ...]  # z, the element's internal states
    road: tuple[Expression, Expression] | None  # (height [m], rate [m/s]) of the road under a contact point
    load_factor: Expression  # λ [-]


@dataclass(frozen=True)
class Family:
    """A kind of force element: `force(element, inputs, network)` → (T, [ż, …]); with internal states,
    `at_rest(element)` → the offsets d with z = s − d force-free."""

    force: object
    internal_states: int = 0
    touches_road: bool = False
    at_rest: object = None


def table_of(law):
    """The law's (x, f) table, None for a missing law."""
    return None if law is None else law.as_table()
