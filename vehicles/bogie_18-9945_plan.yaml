# Bench model of the 18-9945 three-piece freight bogie in plan: the angular-stiffness test of Igembayev et al.
# 2017, Table 1 (../shared/reference/railcar_bogie_angular_stiffness_identification.csv).
#
# The bench clamps the right side frame and turns the bolster by a moment M about the vertical axis; the bogie
# warps as a parallelogram: the bolster and the wheelsets yaw by phi, the side frames stay parallel and the
# left one shifts back by X = 2b phi relative to the right one (b = 1.018 m, half the spacing of the side-frame
# axes). The angular stiffness in plan is K_phi = M / phi. Identification stages of the paper, as variants:
# 1 without ties and leashes (stage1), 2 with the longitudinal leashes (stage2), 3 with leashes and diagonal
# ties (stage3 = the file as it is, with the stage-3 moment).
#
# Every body moves in plan only (planar joints: longitudinal, lateral, yaw); gravity along z does no work.
# Connections (all linear springs, directions fixed in the vehicle frame):
# - spring sets: a stiff longitudinal and a stiff lateral spring at each bolster end (0, +-b);
# - friction wedges: the yaw resistance of the bolster end in the side-frame window, a pair of longitudinal
#   springs at e_w = 0.15 m inboard and outboard of each side-frame axis (0, +-b +- e_w);
# - axle boxes: a stiff longitudinal and a stiff lateral spring at every wheelset end (+-a, +-b), a = 0.925 m;
#   no yaw stiffness of their own;
# - leashes: one longitudinal bar per side between bolster and side frame, e_l = 0.3 m inboard of its axis;
# - diagonal ties: two crossed bars between the side frames, from (+-c, b) to (-+c, -b), c = 0.75 m.
# With rigid spring sets and axle boxes the parallelogram is the only motion, and
#   K_phi = 4 k_w e_w^2 + 2 k_l e_l^2 + 2 k_t (2c/L)^2 (2b)^2,  L = 2 sqrt(c^2 + b^2)
# (docs/vehicle-models.md). The stiffnesses of wedges, leashes and ties are FIRST ESTIMATES, to be identified
# (parameter groups wedges, leashes, ties): with them K_phi = 720, 1530 and 10280 kN m/rad for stages 1-3
# (rigid connections; the paper measured 748, 1545, 10750).
#
# Vehicle frame: x forward, y left, z up, origin at the bogie centre (centre plate); all bodies at z = 0.5 m.
name: bogie_18-9945_plan
description: 18-9945 bogie on the angular-stiffness bench, in plan; right side frame clamped, moment on the bolster
source: "Igembayev et al. 2017, Table 1 (test and stages); geometry of the 18-100 family; stiffnesses estimated"
bodies:
  - name: bolster
    mass: 500 kg
    center_of_mass: [0 m, 0 m, 0.5 m]
    inertia: {ixx: 17 kg m^2, iyy: 288 kg m^2, izz: 292 kg m^2}
    source: "estimated: 18-100-family bolster, about 0.5 t; inertia of a 2.6 x 0.5 x 0.4 m beam"
  - name: side_frame_left
    mass: 400 kg
    center_of_mass: [0 m, 1.018 m, 0.5 m]
    inertia: &side_frame_inertia {ixx: 11 kg m^2, iyy: 251 kg m^2, izz: 246 kg m^2}
    source: &side_frame_source >-
      estimated: cast side frame of the 18-100 family, about 0.4 t; inertia of a 2.7 x 0.3 x 0.5 m beam; axes
      2.036 m apart (2b)
  - name: side_frame_right
    mass: 400 kg
    center_of_mass: [0 m, -1.018 m, 0.5 m]
    inertia: *side_frame_inertia
    source: *side_frame_source
  - name: wheelset_front
    mass: 1200 kg
    center_of_mass: [0.925 m, 0 m, 0.5 m]
    inertia: &wheelset_inertia {ixx: 650 kg m^2, iyy: 100 kg m^2, izz: 650 kg m^2}
    source: &wheelset_source "estimated: RU1Sh-950 freight wheelset with axle boxes, about 1.2 t; wheelbase 1.85 m"
  - name: wheelset_rear
    mass: 1200 kg
    center_of_mass: [-0.925 m, 0 m, 0.5 m]
    inertia: *wheelset_inertia
    source: *wheelset_source
joints:
  - name: bench_clamp
    kind: weld
    parent: world
    child: side_frame_right
    location: [0 m, -1.018 m, 0.5 m]
    source: "Igembayev et al. 2017: the bench holds one side frame"
  - {name: bolster_plan, kind: planar, parent: world, child: bolster, location: [0 m, 0 m, 0.5 m]}
  - {name: side_frame_left_plan, kind: planar, parent: world, child: side_frame_left, location: [0 m, 1.018 m, 0.5 m]}
  - {name: wheelset_front_plan, kind: planar, parent: world, child: wheelset_front, location: [0.925 m, 0 m, 0.5 m]}
  - {name: wheelset_rear_plan, kind: planar, parent: world, child: wheelset_rear, location: [-0.925 m, 0 m, 0.5 m]}
force_elements:
  # --- the bench load ----------------------------------------------------------------------------------------
  - name: bench_moment
    kind: applied_load
    body: bolster
    point: [0 m, 0 m, 0.5 m]
    moment: [0 kN m, 0 kN m, 22.6 kN m]
    source: "Igembayev et al. 2017, Table 1: stage 1 moment; the variants set each stage's moment"
  # --- spring sets: stiff in plan, so that the bolster ends follow the side frames ---------------------------
  - name: spring_set_left_longitudinal
    kind: spring
    a: {body: side_frame_left, point: [0 m, 1.018 m, 0.5 m]}
    b: {body: bolster, point: [0 m, 1.018 m, 0.5 m]}
    direction: [1, 0, 0]
    stiffness: &connection
      kind: linear
      rate: 1.0e6 kN/m
      source: >-
        estimated: stiff (gibs and columns of the side-frame window, pedestal jaws on the adapters), so that
        the bench warps the bogie as a parallelogram
  - {name: spring_set_left_lateral, kind: spring, a: {body: side_frame_left, point: [0 m, 1.018 m, 0.5 m]}, b: {body: bolster, point: [0 m, 1.018 m, 0.5 m]}, direction: [0, 1, 0], stiffness: *connection}
  - {name: spring_set_right_longitudinal, kind: spring, a: {body: side_frame_right, point: [0 m, -1.018 m, 0.5 m]}, b: {body: bolster, point: [0 m, -1.018 m, 0.5 m]}, direction: [1, 0, 0], stiffness: *connection}
  - {name: spring_set_right_lateral, kind: spring, a: {body: side_frame_right, point: [0 m, -1.018 m, 0.5 m]}, b: {body: bolster, point: [0 m, -1.018 m, 0.5 m]}, direction: [0, 1, 0], stiffness: *connection}
  # --- friction wedges: yaw resistance of each bolster end, a pair of longitudinal springs at +-e_w ----------
  - name: wedge_left_outer
    kind: spring
    a: {body: side_frame_left, point: [0 m, 1.168 m, 0.5 m]}
    b: {body: bolster, point: [0 m, 1.168 m, 0.5 m]}
    direction: [1, 0, 0]
    stiffness: &wedge
      kind: linear
      rate: 8000 kN/m
      source: >-
        estimated (first estimate, to be identified): 4 k_w e_w^2 = 720 kN m/rad with e_w = 0.15 m, near the
        paper's 748 kN m/rad of the bogie without ties and leashes
  - {name: wedge_left_inner, kind: spring, a: {body: side_frame_left, point: [0 m, 0.868 m, 0.5 m]}, b: {body: bolster, point: [0 m, 0.868 m, 0.5 m]}, direction: [1, 0, 0], stiffness: *wedge}
  - {name: wedge_right_outer, kind: spring, a: {body: side_frame_right, point: [0 m, -1.168 m, 0.5 m]}, b: {body: bolster, point: [0 m, -1.168 m, 0.5 m]}, direction: [1, 0, 0], stiffness: *wedge}
  - {name: wedge_right_inner, kind: spring, a: {body: side_frame_right, point: [0 m, -0.868 m, 0.5 m]}, b: {body: bolster, point: [0 m, -0.868 m, 0.5 m]}, direction: [1, 0, 0], stiffness: *wedge}
  # --- axle boxes: stiff longitudinally and laterally, free in yaw -------------------------------------------
  - {name: axle_box_front_left_longitudinal, kind: spring, a: {body: side_frame_left, point: [0.925 m, 1.018 m, 0.5 m]}, b: {body: wheelset_front, point: [0.925 m, 1.018 m, 0.5 m]}, direction: [1, 0, 0], stiffness: *connection}
  - {name: axle_box_front_left_lateral, kind: spring, a: {body: side_frame_left, point: [0.925 m, 1.018 m, 0.5 m]}, b: {body: wheelset_front, point: [0.925 m, 1.018 m, 0.5 m]}, direction: [0, 1, 0], stiffness: *connection}
  - {name: axle_box_front_right_longitudinal, kind: spring, a: {body: side_frame_right, point: [0.925 m, -1.018 m, 0.5 m]}, b: {body: wheelset_front, point: [0.925 m, -1.018 m, 0.5 m]}, direction: [1, 0, 0], stiffness: *connection}
  - {name: axle_box_front_right_lateral, kind: spring, a: {body: side_frame_right, point: [0.925 m, -1.018 m, 0.5 m]}, b: {body: wheelset_front, point: [0.925 m, -1.018 m, 0.5 m]}, direction: [0, 1, 0], stiffness: *connection}
  - {name: axle_box_rear_left_longitudinal, kind: spring, a: {body: side_frame_left, point: [-0.925 m, 1.018 m, 0.5 m]}, b: {body: wheelset_rear, point: [-0.925 m, 1.018 m, 0.5 m]}, direction: [1, 0, 0], stiffness: *connection}
  - {name: axle_box_rear_left_lateral, kind: spring, a: {body: side_frame_left, point: [-0.925 m, 1.018 m, 0.5 m]}, b: {body: wheelset_rear, point: [-0.925 m, 1.018 m, 0.5 m]}, direction: [0, 1, 0], stiffness: *connection}
  - {name: axle_box_rear_right_longitudinal, kind: spring, a: {body: side_frame_right, point: [-0.925 m, -1.018 m, 0.5 m]}, b: {body: wheelset_rear, point: [-0.925 m, -1.018 m, 0.5 m]}, direction: [1, 0, 0], stiffness: *connection}
  - {name: axle_box_rear_right_lateral, kind: spring, a: {body: side_frame_right, point: [-0.925 m, -1.018 m, 0.5 m]}, b: {body: wheelset_rear, point: [-0.925 m, -1.018 m, 0.5 m]}, direction: [0, 1, 0], stiffness: *connection}
  # --- longitudinal leashes: bolster to side frame, e_l = 0.3 m inboard of the side-frame axis --------------
  - name: leash_left
    kind: spring
    a: {body: bolster, point: [0.25 m, 0.718 m, 0.5 m]}
    b: {body: side_frame_left, point: [0.75 m, 0.718 m, 0.5 m]}
    stiffness: &leash
      kind: linear
      rate: 4500 kN/m
      source: >-
        estimated (first estimate, to be identified): 2 k_l e_l^2 = 810 kN m/rad with e_l = 0.3 m, near the
        paper's 1545 - 748 kN m/rad that the leashes add
  - {name: leash_right, kind: spring, a: {body: bolster, point: [0.25 m, -0.718 m, 0.5 m]}, b: {body: side_frame_right, point: [0.75 m, -0.718 m, 0.5 m]}, stiffness: *leash}
  # --- diagonal ties between the side frames, crossed under the bolster ---------------------------------------
  - name: tie_left_front_right_rear
    kind: spring
    a: {body: side_frame_right, point: [-0.75 m, -1.018 m, 0.5 m]}
    b: {body: side_frame_left, point: [0.75 m, 1.018 m, 0.5 m]}
    stiffness: &tie
      kind: linear
      rate: 3000 kN/m
      source: >-
        estimated (first estimate, to be identified): 2 k_t (2c/L)^2 (2b)^2 = 8750 kN m/rad with c = 0.75 m,
        L = 2.529 m, near the paper's 10750 - 1545 kN m/rad that the ties add
  - {name: tie_left_rear_right_front, kind: spring, a: {body: side_frame_right, point: [0.75 m, -1.018 m, 0.5 m]}, b: {body: side_frame_left, point: [-0.75 m, 1.018 m, 0.5 m]}, stiffness: *tie}
channels:
  - {name: bolster_yaw, kind: joint_coordinate, joint: bolster_plan, coordinate: yaw, unit: rad, label: bolster rotation phi}
  - name: side_frame_shift
    kind: relative_displacement
    a: {body: side_frame_right, point: [0 m, -1.018 m, 0.5 m]}
    b: {body: side_frame_left, point: [0 m, 1.018 m, 0.5 m]}
    direction: [-1, 0, 0]
    unit: mm
    label: side-frame shift X (left frame back)
  - {name: leash_force_left, kind: element_force, element: leash_left, unit: kN, label: left leash force}
  - {name: leash_force_right, kind: element_force, element: leash_right, unit: kN, label: right leash force}
  - {name: tie_force_left_front, kind: element_force, element: tie_left_front_right_rear, unit: kN, label: tie from the left front}
  - {name: tie_force_left_rear, kind: element_force, element: tie_left_rear_right_front, unit: kN, label: tie from the left rear}
parameter_groups:
  - name: wedges
    description: the yaw resistance of the bolster ends in the side frames (friction wedges, spring sets)
    members: [{element: wedge_left_outer, law: stiffness}, {element: wedge_left_inner, law: stiffness}, {element: wedge_right_outer, law: stiffness}, {element: wedge_right_inner, law: stiffness}]
  - name: leashes
    description: both longitudinal leashes
    members: [{element: leash_left, law: stiffness}, {element: leash_right, law: stiffness}]
  - name: ties
    description: both diagonal ties
    members: [{element: tie_left_front_right_rear, law: stiffness}, {element: tie_left_rear_right_front, law: stiffness}]
  - name: connections
    description: the stiff spring-set and axle-box springs (scaled up, the bogie tends to the rigid parallelogram)
    members:
      - {element: spring_set_left_longitudinal, law: stiffness}
      - {element: spring_set_left_lateral, law: stiffness}
      - {element: spring_set_right_longitudinal, law: stiffness}
      - {element: spring_set_right_lateral, law: stiffness}
      - {element: axle_box_front_left_longitudinal, law: stiffness}
      - {element: axle_box_front_left_lateral, law: stiffness}
      - {element: axle_box_front_right_longitudinal, law: stiffness}
      - {element: axle_box_front_right_lateral, law: stiffness}
      - {element: axle_box_rear_left_longitudinal, law: stiffness}
      - {element: axle_box_rear_left_lateral, law: stiffness}
      - {element: axle_box_rear_right_longitudinal, law: stiffness}
      - {element: axle_box_rear_right_lateral, law: stiffness}
variants:
  - name: stage1
    description: "stage 1: the bogie without ties and leashes, M = 22.6 kN m"
    source: "Igembayev et al. 2017, Table 1"
    remove: [leash_left, leash_right, tie_left_front_right_rear, tie_left_rear_right_front]
    elements:
      bench_moment: {moment: [0 kN m, 0 kN m, 22.6 kN m]}
  - name: stage2
    description: "stage 2: with the longitudinal leashes, no ties, M = 39.46 kN m"
    source: "Igembayev et al. 2017, Table 1"
    remove: [tie_left_front_right_rear, tie_left_rear_right_front]
    elements:
      bench_moment: {moment: [0 kN m, 0 kN m, 39.46 kN m]}
  - name: stage3
    description: "stage 3: with leashes and diagonal ties, M = 31.68 kN m"
    source: "Igembayev et al. 2017, Table 1"
    elements:
      bench_moment: {moment: [0 kN m, 0 kN m, 31.68 kN m]}
