"""All force elements of a vehicle as one vectorized computation, and the Drake LeafSystem around it.

Element i has an argument s_i (deflection, positive in extension; tire compression; joint coordinate) and its
rate ṡ_i. Its force T_i = stiffness_i(s_i) + damping_i(ṡ_i) is conjugate to s_i, so the generalized force on
the plant is Q = −R_vᵀ T. Tire elements carry T_i = max(0, T_i) while compressed and 0 otherwise (lift-off,
never tensile); their argument includes the road height under the contact point (moving road).

An applied load has no argument: its force T_i is the load factor λ (1 unless a static-load case steps it)
and its velocity row maps the load to generalized forces (see `vdstudy.model.kinematics.LoadMeasure`).

A bushing in series with a damper has a first-order internal state z (the damper's own deflection): its force
is T = bushing(s − z) and ż = damping⁻¹(T). The internal states follow the plant state in the diagram's
continuous state, so the full state is x = [q; v; z].
"""

from __future__ import annotations

from bisect import bisect_right

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from vdstudy.characteristics import LawBank
from vdstudy.excitations.obstacle_track import TrackRoad
from vdstudy.excitations.tracks import TRACK_SHIFT, shifted, track_of
from vdstudy.schema.elements import AppliedLoad, BushingInSeriesWithDamper, TireContact
from vdstudy.schema.vehicle import Vehicle


class ElementForces:
    """Arguments, rates and forces of all force elements at (t, x = [q; v; z]); plain numpy, no Drake."""

    def __init__(self, vehicle: Vehicle, kinematics, road: TrackRoad | None, speed: float, nq: int):
        """`kinematics`: a LinearizedKinematics or ExactKinematics of the vehicle's element measures."""
        self.kinematics = kinematics
        self.names = [e.name for e in vehicle.force_elements]
        n = len(self.names)
        self.size = n
        self._nq = nq
        series = [isinstance(e, BushingInSeriesWithDamper) for e in vehicle.force_elements]
        # Stiffness laws act on the deflections s, damping laws on the rates ṡ: one bank of 2n laws. Elements in
        # series have their own path (bushing of s − z), so they are zero in this bank.
        self._laws = LawBank(
            [
                None if in_series else _table(getattr(e, "stiffness", None))
                for e, in_series in zip(vehicle.force_elements, series, strict=True)
            ]
            + [
                None if in_series else _table(getattr(e, "damping", None))
                for e, in_series in zip(vehicle.force_elements, series, strict=True)
            ]
        )
        in_series = [e for e in vehicle.force_elements if isinstance(e, BushingInSeriesWithDamper)]
        self.series_index = np.array([i for i, flag in enumerate(series) if flag], dtype=int)
        self.internal_size = self.series_index.size
        self._bushings = LawBank([e.bushing.as_table() for e in in_series])
        self._inverse_dampers = LawBank([e.damping.as_table()[::-1] for e in in_series])
        self._bushing_at_rest = np.array([np.interp(0.0, f, x) for x, f in (e.bushing.as_table() for e in in_series)])
        tires = [i for i, e in enumerate(vehicle.force_elements) if isinstance(e, TireContact)]
        self.tire_index = np.array(tires, dtype=int)
        self.load_index = np.array(
            [i for i, e in enumerate(vehicle.force_elements) if isinstance(e, AppliedLoad)], dtype=int
        )
        self._load_factor = 1.0
        self._tire_rate_index = self.tire_index + n
        self.road = road
        self.speed = speed
        centers = [vehicle.force_elements[i].wheel_center for i in tires]
        x_front = max((c[0] for c in centers), default=0.0)
        sides = np.array([track_of(c[1]) for c in centers], dtype=int)
        self._tire_lookup_x = shifted(sides, np.array([c[0] - x_front for c in centers]))
        # times at which some tire is on an obstacle; a random profile is everywhere
        if isinstance(road, TrackRoad):
            self._busy = _obstacle_contact_times(road, self._tire_lookup_x, speed)
        else:
            self._busy = [] if road is None else [-np.inf, np.inf]
        self._last_key = None

    @property
    def load_factor(self) -> float:
        """λ, the factor on every applied load (1: the file's loads)."""
        return self._load_factor

    @load_factor.setter
    def load_factor(self, factor: float) -> None:
        self._load_factor = factor
        self._last_key = None  # the remembered forces were for the old factor

    def road_under_tires(self, t: float | np.ndarray) -> tuple[np.ndarray | None, np.ndarray | None]:
        """Road height [m] and its time rate [m/s] under every tire at time(s) t [s]: shape (tires, ...).

        (None, None) when every tire is on the flat road.
        """
        t = np.asarray(t, dtype=float)
        shape = (self.tire_index.size,) + t.shape
        if self.road is None or self.tire_index.size == 0:
            return np.zeros(shape), np.zeros(shape)
        column = (slice(None),) + (None,) * t.ndim
        z, slope = self.road.height_and_slope(self.speed * t[None, ...] + self._tire_lookup_x[column])
        return (None, None) if z is None else (z, slope * self.speed)

    def _stacked_arguments(self, t, plant_state: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """([s; ṡ] with the road under the tires, −R_vᵀ) at time t and plant state [q; v] (or samples of both)."""
        arguments, minus_rows_v_transposed = self.kinematics.evaluate(plant_state)
        if plant_state.ndim == 1 and bisect_right(self._busy, t) % 2 == 0:
            return arguments, minus_rows_v_transposed  # no tire on an obstacle at this time
        if self.road is not None and self.tire_index.size:
            z, zd = self.road_under_tires(t)
            if z is not None:
                arguments[self.tire_index] += z
                arguments[self._tire_rate_index] += zd
        return arguments, minus_rows_v_transposed

    def _element_forces(self, arguments: np.ndarray, internal: np.ndarray) -> np.ndarray:
        laws = self._laws(arguments)
        force = laws[: self.size] + laws[self.size :]
        if self.tire_index.size:
            i = self.tire_index
            force[i] = np.maximum(force[i], 0.0) * (arguments[i] > 0.0)
        if self.internal_size:
            force[self.series_index] = self._bushings(arguments[self.series_index] - internal)
        if self.load_index.size:
            force[self.load_index] = self._load_factor
        return force

    def _split(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        plant_size = x.shape[0] - self.internal_size
        return x[:plant_size], x[plant_size:]

    def evaluate(self, t, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(arguments s, rates ṡ, forces T [N or N m]) at time t and full state x (or times t, states x)."""
        plant_state, internal = self._split(x)
        arguments, _ = self._stacked_arguments(t, plant_state)
        force = self._element_forces(arguments, internal)
        return arguments[: self.size], arguments[self.size :], force

    def _forces_at(self, t: float, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(T, −R_vᵀ) at (t, x), remembered for the last state: the plant's forces and the internal rates of
        one derivative evaluation both need them."""
        key = (t, x.tobytes())
        if key != self._last_key:
            plant_state, internal = self._split(x)
            arguments, minus_rows_v_transposed = self._stacked_arguments(t, plant_state)
            self._last = (self._element_forces(arguments, internal), minus_rows_v_transposed)
            self._last_key = key
        return self._last

    def generalized_force(self, t: float, x: np.ndarray) -> np.ndarray:
        """Q = −R_vᵀ T at time t [s] and full state x = [q; v; z]."""
        force, minus_rows_v_transposed = self._forces_at(t, x)
        return minus_rows_v_transposed @ force

    def internal_rates(self, t: float, x: np.ndarray) -> np.ndarray:
        """ż = damping⁻¹(bushing(s − z)) of the dampers in series with bushings [m/s]."""
        force, _ = self._forces_at(t, x)
        return self._inverse_dampers(force[self.series_index])

    def internal_at_rest(self, q: np.ndarray) -> np.ndarray:
        """Internal states z [m] at which every series element carries no force, for coordinates q."""
        if not self.internal_size:
            return np.zeros(0)
        arguments, _ = self.kinematics.evaluate(np.concatenate([q, np.zeros(q.size)]))
        return arguments[self.series_index] - self._bushing_at_rest


def _obstacle_contact_times(road: TrackRoad, lookup_x: np.ndarray, speed: float) -> list[float]:
    """Sorted [start, end, start, end, ...] times [s] during which some tire is on some obstacle."""
    intervals = []
    for x in lookup_x:
        same_track = np.abs(road.starts - x) < TRACK_SHIFT / 2
        for start, length in zip(road.starts[same_track], road.lengths[same_track], strict=True):
            intervals.append(((start - x) / speed, (start + length - x) / speed))
    merged: list[list[float]] = []
    for begin, end in sorted(intervals):
        if merged and begin <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], end)
        else:
            merged.append([begin, end])
    return [time for interval in merged for time in interval]


def _table(law):
    return None if law is None else law.as_table()


class ForceSystem(LeafSystem):
    """Drake system: input port `state` (plant state [q; v]) → output port `generalized_force` (nv).

    Its continuous state is the internal deflections z of the dampers in series with bushings (may be empty).
    """

    def __init__(self, forces: ElementForces, nq: int, nv: int):
        super().__init__()
        self._forces = forces
        self._state_port = self.DeclareVectorInputPort("state", nq + nv)
        if forces.internal_size:
            self.DeclareContinuousState(forces.internal_size)
        self.DeclareVectorOutputPort("generalized_force", nv, self._calc_generalized_force)

    def state_port(self):
        return self._state_port

    def _full_state(self, context) -> np.ndarray:
        plant_state = self._state_port.Eval(context)
        if not self._forces.internal_size:
            return plant_state
        return np.concatenate([plant_state, context.get_continuous_state_vector().CopyToVector()])

    def _calc_generalized_force(self, context, output: BasicVector):
        output.SetFromVector(self._forces.generalized_force(context.get_time(), self._full_state(context)))


class ForceSystemWithInternalStates(ForceSystem):
    """A ForceSystem whose elements include dampers in series with bushings (continuous state z).

    A separate class because Drake calls a Python DoCalcTimeDerivatives on every evaluation whenever it is
    defined, which costs about 10 µs even for an empty state.
    """

    def DoCalcTimeDerivatives(self, context, derivatives):
        rates = self._forces.internal_rates(context.get_time(), self._full_state(context))
        derivatives.get_mutable_vector().SetFromVector(rates)


def force_system(forces: ElementForces, nq: int, nv: int) -> ForceSystem:
    """The force system of `forces`, with internal states only if some element needs them."""
    return (ForceSystemWithInternalStates if forces.internal_size else ForceSystem)(forces, nq, nv)
