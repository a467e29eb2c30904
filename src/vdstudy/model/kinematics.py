"""Element arguments (deflection, tire compression, joint coordinate) and their Jacobians.

Two formulations, chosen per study (`kinematics:`):
- linearized (default): the rows r are the Jacobians of the attachment points at the design configuration,
  so s = r_q · q + s0 and ṡ = r_v · v with constant rows. Exact for prismatic guides, a small-angle
  approximation for rotating bodies; one matrix product for all elements.
- exact: positions and Jacobians of the attachment points at the current q (Drake kinematics, one call per
  body), deflections from the actual geometry, assembled by a compiled kernel (vdstudy.model.exact_kernel): a
  derivative evaluation of the trolleybus costs 3.8 times the linearized one.

A measured quantity is one of: the distance change of two points along a fixed world direction or along the
line between them (`PointPair`), the compression of a point-contact tire (`TireCompression`), a joint
coordinate (`JointCoordinate`), or a constant applied load (`LoadMeasure`: no argument, its row maps the load to
generalized forces). All are zero (tires: the design compression) in the design configuration.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from vdstudy.model.exact_kernel import element_arguments
from vdstudy.model.plant import PlantModel
from vdstudy.schema.elements import AppliedLoad, Attachment, JointSpring, TireContact, WheelRailContact
from vdstudy.schema.vehicle import WORLD, Vehicle


@dataclass(frozen=True)
class PointPair:
    """Change of the distance of b from a along `direction` (world, fixed) or, if None, along the line a → b."""

    a: Attachment
    b: Attachment
    direction: tuple[float, float, float] | None


@dataclass(frozen=True)
class TireCompression:
    """free_radius − height of the wheel centre (road height added by the force system)."""

    center: Attachment
    free_radius: float


@dataclass(frozen=True)
class JointCoordinate:
    """A joint coordinate q_i (its rate is q̇_i, which for spherical joints differs from v_i away from zero)."""

    q_index: int
    v_index: int


@dataclass(frozen=True)
class LoadMeasure:
    """A constant force [N] at a point and moment [N m] on its body, vehicle frame.

    Its argument is 0 and its velocity row −(forceᵀ J_v + momentᵀ J_ω), minus the load's power per unit velocity:
    with the element force T = the load factor, Q = −R_vᵀ T is the load's generalized force.
    """

    point: Attachment
    force: tuple[float, float, float]
    moment: tuple[float, float, float]


Measure = PointPair | TireCompression | JointCoordinate | LoadMeasure


def _contact_points(contact: WheelRailContact) -> list[PointPair]:
    """The contact points' displacements from the rails, in WheelRailContact.PARTS order: lateral (y) left and
    right, longitudinal (x) left and right; the points ± b beside the wheelset centre, r0 below it (on the rails)."""
    x, y, z = contact.center
    b, z = contact.contact_half_distance, z - contact.rolling_radius
    sides = {"left": (x, y + b, z), "right": (x, y - b, z)}
    axes = {"lateral": (0.0, 1.0, 0.0), "longitudinal": (1.0, 0.0, 0.0)}
    pairs = []
    for part in contact.PARTS:
        axis, side = part.split("_")
        a = Attachment.model_construct(body=WORLD, point=sides[side])
        pairs.append(PointPair(a, Attachment.model_construct(body=contact.body, point=sides[side]), axes[axis]))
    return pairs


def element_measures(vehicle: Vehicle, model: PlantModel) -> list[Measure]:
    """The arguments of every force element, in the vehicle file's order (a wheel-rail contact has four)."""
    measures: list[Measure] = []
    for e in vehicle.force_elements:
        if isinstance(e, TireContact):
            measures.append(
                TireCompression(Attachment.model_construct(body=e.body, point=e.wheel_center), e.free_radius)
            )
        elif isinstance(e, JointSpring):
            measures.append(JointCoordinate(*model.coordinate_index[(e.joint, e.coordinate)]))
        elif isinstance(e, AppliedLoad):
            measures.append(LoadMeasure(Attachment.model_construct(body=e.body, point=e.point), e.force, e.moment))
        elif isinstance(e, WheelRailContact):
            measures.extend(_contact_points(e))
        else:
            measures.append(PointPair(e.a, e.b, e.direction))
    return measures


class _PointKinematics:
    """World positions and translational velocity Jacobians of a fixed set of body points, at any q."""

    def __init__(self, model: PlantModel, points: list[Attachment]):
        self._model = model
        plant = model.plant
        self._context = plant.CreateDefaultContext()
        self._nv = plant.num_velocities()
        world_points = [i for i, p in enumerate(points) if p.body == WORLD]
        world_positions = np.array([points[i].point for i in world_points], dtype=float).reshape(-1, 3).T
        self.spherical = [  # (first q index, first v index) of each spherical (BallRpy) joint
            (joint.position_start(), joint.velocity_start())
            for joint in (plant.get_joint(index) for index in plant.GetJointIndices())
            if joint.type_name() == "ball_rpy"
        ]
        self._per_body = []  # (frame, body-frame positions 3 × k, the k points' indices)
        for body in dict.fromkeys(p.body for p in points if p.body != WORLD):
            index = np.array([i for i, p in enumerate(points) if p.body == body], dtype=int)
            p_BoP_B = np.column_stack([np.asarray(points[i].point) - model.origin(body) for i in index])
            self._per_body.append((model.frame(body), p_BoP_B, index))
        self._positions = np.zeros((3, len(points)))
        self._positions[:, world_points] = world_positions
        self._jacobians = np.zeros((len(points), 3, self._nv))  # a world point's stays zero

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(positions 3 × m [m], Jacobians m × 3 × nv) at joint coordinates q: arrays this object fills again at its
        next call."""
        plant, world, context = self._model.plant, self._model.plant.world_frame(), self._context
        plant.SetPositions(context, q)
        for frame, p_BoP_B, index in self._per_body:
            self._positions[:, index] = plant.CalcPointsPositions(context, frame, p_BoP_B, world)
            jacobian = plant.CalcJacobianTranslationalVelocity(
                context, JacobianWrtVariable.kV, frame, p_BoP_B, world, world
            )
            self._jacobians[index] = jacobian.reshape(index.size, 3, self._nv)
        return self._positions, self._jacobians

    def angular_jacobian(self, q: np.ndarray, body: str) -> np.ndarray:
        """Jacobian of the body's angular velocity with respect to v (3 × nv) at q."""
        plant, world = self._model.plant, self._model.plant.world_frame()
        plant.SetPositions(self._context, q)
        return plant.CalcJacobianAngularVelocity(
            self._context, JacobianWrtVariable.kV, self._model.frame(body), world, world
        )

    def evaluate_q_rates(self, q: np.ndarray) -> np.ndarray:
        """Jacobians with respect to q̇ (m × 3 × nq) at q."""
        plant, world = self._model.plant, self._model.plant.world_frame()
        plant.SetPositions(self._context, q)
        nq = plant.num_positions()
        jacobians = np.zeros((self._jacobians.shape[0], 3, nq))
        for frame, p_BoP_B, index in self._per_body:
            jacobian = plant.CalcJacobianTranslationalVelocity(
                self._context, JacobianWrtVariable.kQDot, frame, p_BoP_B, world, world
            )
            jacobians[index] = jacobian.reshape(index.size, 3, nq)
        return jacobians


class ExactKinematics:
    """Arguments and velocity rows of the measures from the geometry at the current configuration."""

    def __init__(self, measures: list[Measure], model: PlantModel):
        self.size = len(measures)
        nq = model.plant.num_positions()
        points: list[Attachment] = []

        def add(attachment):
            points.append(attachment)
            return len(points) - 1

        pairs = [(k, add(m.a), add(m.b), m.direction) for k, m in enumerate(measures) if isinstance(m, PointPair)]
        tires = [(k, add(m.center), m.free_radius) for k, m in enumerate(measures) if isinstance(m, TireCompression)]
        coordinates = [(k, m.q_index, m.v_index) for k, m in enumerate(measures) if isinstance(m, JointCoordinate)]
        self._loads = [
            (k, add(m.point), m.point.body, np.asarray(m.force), np.asarray(m.moment))
            for k, m in enumerate(measures)
            if isinstance(m, LoadMeasure)
        ]
        # one array per column of each kind: the arguments of the compiled kernel (vdstudy.model.exact_kernel)
        self._pair_element, self._pair_a, self._pair_b = (np.array([p[i] for p in pairs], dtype=int) for i in range(3))
        directions = [p[3] if p[3] is not None else (np.nan,) * 3 for p in pairs]
        self._pair_direction = np.ascontiguousarray(np.array(directions, dtype=float).reshape(-1, 3).T)
        self._tire_element, self._tire_center = (np.array([t[i] for t in tires], dtype=int) for i in range(2))
        self._free_radius = np.array([t[2] for t in tires], dtype=float)
        self._coordinate_element, self._coordinate_q, self._coordinate_v = (
            np.array([c[i] for c in coordinates], dtype=int) for i in range(3)
        )
        self._points = _PointKinematics(model, points)
        self._nq = nq
        need_map = bool(coordinates) and not model.plant.IsVelocityEqualToQDot()
        # a coordinate's rate on a spherical joint is a row of its roll-pitch-yaw map (q index = v index there)
        self._spherical_q = np.array([q for q, _ in self._points.spherical] if need_map else [], dtype=int)
        self._no_spherical = np.zeros(0, dtype=int)  # for the rows w.r.t. q̇
        self._design_lengths = np.zeros(len(pairs))  # while the kernel computes them: lengths at q = 0
        design, jacobians = self._points.evaluate(np.zeros(nq))
        lengths, _ = self._assemble(design, jacobians, np.zeros(nq), velocity_rows=False)  # (rows unused)
        self._design_lengths = lengths[self._pair_element]  # (or the position along a fixed direction)

    def _assemble(self, positions, jacobians, q, velocity_rows: bool) -> tuple[np.ndarray, np.ndarray]:
        """Arguments and their rows from point positions and Jacobians (w.r.t. v, or w.r.t. q̇), by the compiled
        kernel (vdstudy.model.exact_kernel); the loads' rows here."""
        s, rows = element_arguments(
            positions,
            jacobians,
            q,
            self.size,
            self._pair_element,
            self._pair_a,
            self._pair_b,
            self._pair_direction,
            self._design_lengths,
            self._tire_element,
            self._tire_center,
            self._free_radius,
            self._coordinate_element,
            self._coordinate_q,
            self._coordinate_v if velocity_rows else self._coordinate_q,
            self._spherical_q if velocity_rows else self._no_spherical,
        )
        for k, ip, body, force, moment in self._loads if velocity_rows else ():  # no argument: zero q rows
            rows[k] = -(force @ jacobians[ip] + moment @ self._points.angular_jacobian(q, body))
        return s, rows

    def values_and_rows(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(arguments s (m,), velocity rows R_v (m × nv) with ṡ = R_v v) at q."""
        positions, jacobians = self._points.evaluate(q)
        return self._assemble(positions, jacobians, q, velocity_rows=True)

    def design_rows(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(s0, R_q, R_v) at the design configuration q = 0: s ≈ s0 + R_q q, ṡ ≈ R_v v."""
        design = np.zeros(self._nq)
        offset, v_rows = self.values_and_rows(design)
        positions, _ = self._points.evaluate(design)
        _, q_rows = self._assemble(positions, self._points.evaluate_q_rates(design), design, velocity_rows=False)
        return offset, q_rows, v_rows

    def evaluate(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """Stacked [s; ṡ] at state x = [q; v] (or x of shape (2nq, samples)), and −R_vᵀ for a single x."""
        if x.ndim == 2:
            return np.column_stack([self.evaluate(column)[0] for column in x.T]), None
        s, rows = self.values_and_rows(x[: self._nq])
        return np.concatenate([s, rows @ x[self._nq :]]), -rows.T


class LinearizedKinematics:
    """Constant rows from the design configuration: [s; ṡ] = R x + offset."""

    def __init__(self, measures: list[Measure], model: PlantModel):
        self.size = len(measures)
        nq, nv = model.plant.num_positions(), model.plant.num_velocities()
        offset, q_rows, v_rows = ExactKinematics(measures, model).design_rows()
        self.q_rows, self.v_rows, self.offset = q_rows, v_rows, offset
        self._rows = np.block([[q_rows, np.zeros((self.size, nv))], [np.zeros((self.size, nq)), v_rows]])
        self._offset = np.concatenate([offset, np.zeros(self.size)])
        self._minus_rows_v_transposed = -v_rows.T.copy()

    def evaluate(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Stacked [s; ṡ] at state x = [q; v] (or x of shape (2nq, samples)), and the constant −R_vᵀ."""
        return self._rows @ x + (self._offset if x.ndim == 1 else self._offset[:, None]), self._minus_rows_v_transposed


KINEMATICS = {"linearized": LinearizedKinematics, "exact": ExactKinematics}
