# ŠKODA 21 Tr-like 12 m two-axle low-floor trolleybus, empty: a 10-DOF vertical-dynamics model after the
# alaska model of Polach & Hajžman (2005, 2008; ../shared/PAPERS.md section A).
#
# What is modelled as in the paper: bodywork split into a front and a rear part joined by a spherical joint
# with torsional stiffnesses (vertical bending, torsion, lateral bending); divided front axle (left and right
# half-axle on radius arms, here one trailing pivot per half-axle); rigid rear axle with bounce and roll,
# guided by radius rods (parallel guidance, so no axle pitch); four rear air bellows; dual rear tires;
# nonlinear air springs; asymmetric nonlinear (bilinear) dampers in series with their rubber mounting
# bushings (the 2008 paper's "Bush"); point-contact tires that can lift off.
# Simplified: no longitudinal or lateral DOF (moving-road formulation), no anti-roll bars (the papers do not
# mention them), rigid-body parts instead of the 2008 paper's
# flexible superelements (the joint stiffnesses stand for the body's first bending and torsion modes).
#
# Vehicle frame: x forward, y left, z up, origin on the road under the front axle. Masses and geometry are
# estimates from public data of 12 m low-floor trolleybuses (length 12 m, width 2.55 m, wheelbase about
# 5.9 m, empty mass about 11 t); every estimate says so in its `source:`. Calibration: docs/calibration.md.
name: skoda_21tr
description: ŠKODA 21 Tr-like low-floor trolleybus, empty, 10 DOF, bilinear dampers
source: "Polach & Hajžman 2005/2008 (model structure); values estimated where marked"
bodies:
  - name: front_body
    mass: 4100 kg
    center_of_mass: [-1.0 m, 0 m, 1.15 m]
    inertia: {ixx: 5300 kg m^2, iyy: 14200 kg m^2, izz: 13300 kg m^2}
    source: "estimated: front 5.7 m of the bodywork (x from +2.7 to -3.0 m) with the driver's cab and roof equipment; box inertia of 5.7 x 2.55 x 3.0 m"
  - name: rear_body
    mass: 5100 kg
    center_of_mass: [-6.0 m, 0 m, 1.2 m]
    inertia: {ixx: 6600 kg m^2, iyy: 20700 kg m^2, izz: 19600 kg m^2}
    source: "estimated: rear 6.3 m of the bodywork with traction motor, converter and roof equipment; box inertia of 6.3 x 2.55 x 3.0 m"
  - name: front_axle_right
    mass: 310 kg
    center_of_mass: [0 m, -0.9 m, 0.48 m]
    inertia: {ixx: 30 kg m^2, iyy: 40 kg m^2, izz: 40 kg m^2}
    source: "estimated: half of a low-floor independent front axle (ZF RL 82 EC class, about 400 kg) plus wheel, tire and brake"
  - name: front_axle_left
    mass: 310 kg
    center_of_mass: [0 m, 0.9 m, 0.48 m]
    inertia: {ixx: 30 kg m^2, iyy: 40 kg m^2, izz: 40 kg m^2}
    source: "estimated: as front_axle_right"
  - name: rear_axle
    mass: 1250 kg
    center_of_mass: [-5.9 m, 0 m, 0.48 m]
    inertia: {ixx: 700 kg m^2, iyy: 80 kg m^2, izz: 700 kg m^2}
    source: "estimated: portal low-floor drive axle (ZF AV 132 class, about 900 kg) plus four wheels and tires"
joints:
  - name: front_body_motion
    kind: vertical_motion
    parent: world
    child: front_body
    location: [-1.0 m, 0 m, 1.15 m]
    dofs: [bounce, roll, pitch]
  - name: body_joint
    kind: spherical
    parent: front_body
    child: rear_body
    location: [-3.0 m, 0 m, 1.0 m]
    source: "the papers' split of the bodywork; the location is estimated at mid-wheelbase, floor-frame height"
  - name: front_arm_right
    kind: revolute
    parent: front_body
    child: front_axle_right
    location: [0.65 m, -0.9 m, 0.45 m]
    axis: [0, 1, 0]
    source: "estimated: radius-arm pivot 0.65 m ahead of the wheel centre"
  - name: front_arm_left
    kind: revolute
    parent: front_body
    child: front_axle_left
    location: [0.65 m, 0.9 m, 0.45 m]
    axis: [0, 1, 0]
    source: "estimated: as front_arm_right"
  - name: rear_axle_guidance
    kind: vertical_motion
    parent: rear_body
    child: rear_axle
    location: [-5.9 m, 0 m, 0.48 m]
    dofs: [bounce, roll]
    source: "radius rods in parallel guidance: the axle bounces and rolls but does not pitch"
force_elements:
  # --- body flexibility -------------------------------------------------------------------------------------
  - name: body_torsion
    kind: joint_spring
    joint: body_joint
    coordinate: roll
    stiffness: {kind: linear, rate: 6.0e6 N m/rad}
    damping: {kind: linear, rate: 5.0e3 N m s/rad}
    source: "estimated: first torsion of a 12 m low-floor body near 7 Hz; 2 % structural damping"
  - name: body_vertical_bending
    kind: joint_spring
    joint: body_joint
    coordinate: pitch
    stiffness: {kind: linear, rate: 4.0e7 N m/rad}
    damping: {kind: linear, rate: 3.6e4 N m s/rad}
    source: "estimated: first vertical bending near 9 Hz; 2 % structural damping"
  - name: body_lateral_bending
    kind: joint_spring
    joint: body_joint
    coordinate: yaw
    stiffness: {kind: linear, rate: 4.0e7 N m/rad}
    damping: {kind: linear, rate: 3.6e4 N m s/rad}
    source: "estimated: first lateral bending; not excited by this vertical model, kept for completeness"
  # --- front axle -------------------------------------------------------------------------------------------
  - name: air_spring_front_right
    kind: spring
    a: {body: front_axle_right, point: [0 m, -0.75 m, 0.75 m]}
    b: {body: front_body, point: [0 m, -0.75 m, 0.75 m]}
    direction: [0, 0, 1]
    stiffness: {kind: table, file: data/skoda_21tr_front_air_spring.csv}
  - name: air_spring_front_left
    kind: spring
    a: {body: front_axle_left, point: [0 m, 0.75 m, 0.75 m]}
    b: {body: front_body, point: [0 m, 0.75 m, 0.75 m]}
    direction: [0, 0, 1]
    stiffness: {kind: table, file: data/skoda_21tr_front_air_spring.csv}
  - name: damper_front_right
    kind: bushing_in_series_with_damper
    a: {body: front_axle_right, point: [-0.15 m, -0.85 m, 0.5 m]}
    b: {body: front_body, point: [-0.15 m, -0.85 m, 0.9 m]}
    bushing: &front_bushings {kind: table, file: data/skoda_21tr_damper_bushings_front.csv}
    damping: &front_damper
      kind: bilinear
      compression: {knee: {x: -0.05 m/s, force: -0.70 kN}, reference: {x: -0.5 m/s, force: -3.19 kN}}
      rebound: {knee: {x: 0.05 m/s, force: 1.42 kN}, reference: {x: 0.5 m/s, force: 7.09 kN}}
      source: "estimated: city-bus front damper with the significant point at 0.05 m/s; forces calibrated against the 2008 paper's Table 1 (docs/calibration.md)"
  - name: damper_front_left
    kind: bushing_in_series_with_damper
    a: {body: front_axle_left, point: [-0.15 m, 0.85 m, 0.5 m]}
    b: {body: front_body, point: [-0.15 m, 0.85 m, 0.9 m]}
    bushing: *front_bushings
    damping: *front_damper
  - name: tire_front_right
    kind: tire_contact
    body: front_axle_right
    wheel_center: [0 m, -1.05 m, 0.48 m]
    free_radius: 0.5 m
    stiffness: &tire_stiffness {kind: table, file: data/michelin_xzu_275_70r22_5_radial.csv}
    damping: {kind: linear, rate: 2.68 kN s/m, source: "estimated: radial damping of a bus tire, calibrated (docs/calibration.md)"}
    source: "front track 2.10 m (estimated); free radius 0.50 m of a 275/70 R22.5"
  - name: tire_front_left
    kind: tire_contact
    body: front_axle_left
    wheel_center: [0 m, 1.05 m, 0.48 m]
    free_radius: 0.5 m
    stiffness: *tire_stiffness
    damping: {kind: linear, rate: 2.68 kN s/m, source: "as tire_front_right"}
  # --- rear axle --------------------------------------------------------------------------------------------
  - name: air_spring_rear_right_fore
    kind: spring
    a: {body: rear_axle, point: [-5.55 m, -0.62 m, 0.75 m]}
    b: {body: rear_body, point: [-5.55 m, -0.62 m, 0.75 m]}
    direction: [0, 0, 1]
    stiffness: &rear_air_spring {kind: table, file: data/skoda_21tr_rear_air_spring.csv}
  - name: air_spring_rear_right_aft
    kind: spring
    a: {body: rear_axle, point: [-6.25 m, -0.62 m, 0.75 m]}
    b: {body: rear_body, point: [-6.25 m, -0.62 m, 0.75 m]}
    direction: [0, 0, 1]
    stiffness: *rear_air_spring
  - name: air_spring_rear_left_fore
    kind: spring
    a: {body: rear_axle, point: [-5.55 m, 0.62 m, 0.75 m]}
    b: {body: rear_body, point: [-5.55 m, 0.62 m, 0.75 m]}
    direction: [0, 0, 1]
    stiffness: *rear_air_spring
  - name: air_spring_rear_left_aft
    kind: spring
    a: {body: rear_axle, point: [-6.25 m, 0.62 m, 0.75 m]}
    b: {body: rear_body, point: [-6.25 m, 0.62 m, 0.75 m]}
    direction: [0, 0, 1]
    stiffness: *rear_air_spring
  - name: damper_rear_right
    kind: bushing_in_series_with_damper
    a: {body: rear_axle, point: [-5.75 m, -0.7 m, 0.5 m]}
    b: {body: rear_body, point: [-5.75 m, -0.7 m, 0.95 m]}
    bushing: &rear_bushings {kind: table, file: data/skoda_21tr_damper_bushings_rear.csv}
    damping: &rear_damper
      kind: bilinear
      compression: {knee: {x: -0.05 m/s, force: -0.37 kN}, reference: {x: -0.5 m/s, force: -1.61 kN}}
      rebound: {knee: {x: 0.05 m/s, force: 1.84 kN}, reference: {x: 0.5 m/s, force: 9.45 kN}}
      source: "estimated: two city-bus dampers per side lumped into one; forces calibrated against the 2008 paper's Table 1 (docs/calibration.md)"
  - name: damper_rear_left
    kind: bushing_in_series_with_damper
    a: {body: rear_axle, point: [-5.75 m, 0.7 m, 0.5 m]}
    b: {body: rear_body, point: [-5.75 m, 0.7 m, 0.95 m]}
    bushing: *rear_bushings
    damping: *rear_damper
  - name: tire_rear_right_outer
    kind: tire_contact
    body: rear_axle
    wheel_center: [-5.9 m, -1.06 m, 0.48 m]
    free_radius: 0.5 m
    stiffness: *tire_stiffness
    damping: &rear_tire_damping {kind: linear, rate: 2.99 kN s/m, source: "estimated: radial damping of a bus tire, calibrated (docs/calibration.md)"}
    source: "dual tires at 0.90 m ± 0.16 m from the centre line (estimated)"
  - name: tire_rear_right_inner
    kind: tire_contact
    body: rear_axle
    wheel_center: [-5.9 m, -0.74 m, 0.48 m]
    free_radius: 0.5 m
    stiffness: *tire_stiffness
    damping: *rear_tire_damping
  - name: tire_rear_left_inner
    kind: tire_contact
    body: rear_axle
    wheel_center: [-5.9 m, 0.74 m, 0.48 m]
    free_radius: 0.5 m
    stiffness: *tire_stiffness
    damping: *rear_tire_damping
  - name: tire_rear_left_outer
    kind: tire_contact
    body: rear_axle
    wheel_center: [-5.9 m, 1.06 m, 0.48 m]
    free_radius: 0.5 m
    stiffness: *tire_stiffness
    damping: *rear_tire_damping
channels:
  - {name: right_front, kind: element_deflection, element: air_spring_front_right, unit: mm, label: right front}
  - {name: left_front, kind: element_deflection, element: air_spring_front_left, unit: mm, label: left front}
  - name: right_rear
    kind: relative_displacement
    a: {body: rear_axle, point: [-5.9 m, -0.62 m, 0.75 m]}
    b: {body: rear_body, point: [-5.9 m, -0.62 m, 0.75 m]}
    unit: mm
    label: right rear
  - name: left_rear
    kind: relative_displacement
    a: {body: rear_axle, point: [-5.9 m, 0.62 m, 0.75 m]}
    b: {body: rear_body, point: [-5.9 m, 0.62 m, 0.75 m]}
    unit: mm
    label: left rear
  - {name: tire_force_front_right, kind: element_force, element: tire_front_right, unit: kN, label: right front tire}
  - {name: tire_force_rear_right, kind: element_force, element: tire_rear_right_outer, unit: kN, label: right rear outer tire}
  - {name: tire_force_front_left, kind: element_force, element: tire_front_left, unit: kN, label: left front tire}
  - {name: tire_force_rear_left, kind: element_force, element: tire_rear_left_outer, unit: kN, label: left rear outer tire}
  # Accelerations for ride comfort (ISO 2631-1, EN 12299), vertical in world axes.
  - name: driver_seat
    kind: acceleration
    at: {body: front_body, point: [1.9 m, 0.75 m, 1.3 m]}
    unit: m/s^2
    label: driver's seat
    source: "estimated: driver's seat of a 12 m low-floor bus, left of the centre line behind the front door"
  - name: rear_seat
    kind: acceleration
    at: {body: rear_body, point: [-8.4 m, -0.7 m, 1.6 m]}
    unit: m/s^2
    label: rear passenger seat
    source: "estimated: a seat on the raised rear platform, 2.5 m behind the rear axle"
  - name: floor_rear_x
    kind: acceleration
    at: {body: rear_body, point: [-5.9 m, 0 m, 0.9 m]}
    direction: [1, 0, 0]
    unit: m/s^2
    label: floor over the rear axle, longitudinal
  - name: floor_rear_y
    kind: acceleration
    at: {body: rear_body, point: [-5.9 m, 0 m, 0.9 m]}
    direction: [0, 1, 0]
    unit: m/s^2
    label: floor over the rear axle, lateral
  - name: floor_rear_z
    kind: acceleration
    at: {body: rear_body, point: [-5.9 m, 0 m, 0.9 m]}
    unit: m/s^2
    label: floor over the rear axle, vertical
parameter_groups:
  - name: Sha_front
    description: front shock absorbers' force-velocity laws
    members: [{element: damper_front_right, law: damping}, {element: damper_front_left, law: damping}]
  - name: Sha_rear
    description: rear shock absorbers' force-velocity laws
    members: [{element: damper_rear_right, law: damping}, {element: damper_rear_left, law: damping}]
  - name: Spr_front
    description: front air springs' force-deflection laws
    members: [{element: air_spring_front_right, law: stiffness}, {element: air_spring_front_left, law: stiffness}]
  - name: Spr_rear
    description: rear air springs' force-deflection laws
    members:
      - {element: air_spring_rear_right_fore, law: stiffness}
      - {element: air_spring_rear_right_aft, law: stiffness}
      - {element: air_spring_rear_left_fore, law: stiffness}
      - {element: air_spring_rear_left_aft, law: stiffness}
  - name: Bush_front
    description: front damper bushings' force-deformation laws
    members: [{element: damper_front_right, law: bushing}, {element: damper_front_left, law: bushing}]
  - name: Bush_rear
    description: rear damper bushings' force-deformation laws
    members: [{element: damper_rear_right, law: bushing}, {element: damper_rear_left, law: bushing}]
  - name: Tst_front
    description: front tires' radial force-deflection laws
    members: [{element: tire_front_right, law: stiffness}, {element: tire_front_left, law: stiffness}]
  - name: Tst_rear
    description: rear tires' radial force-deflection laws
    members:
      - {element: tire_rear_right_outer, law: stiffness}
      - {element: tire_rear_right_inner, law: stiffness}
      - {element: tire_rear_left_inner, law: stiffness}
      - {element: tire_rear_left_outer, law: stiffness}
  - name: Tdm_front
    description: front tires' radial damping
    members: [{element: tire_front_right, law: damping}, {element: tire_front_left, law: damping}]
  - name: Tdm_rear
    description: rear tires' radial damping
    members:
      - {element: tire_rear_right_outer, law: damping}
      - {element: tire_rear_right_inner, law: damping}
      - {element: tire_rear_left_inner, law: damping}
      - {element: tire_rear_left_outer, law: damping}
# The three shock-absorber models of Polach & Hajžman (2005), as variants of this file (the file itself is the
# 2008 model: bilinear dampers on bushings).
variants:
  - name: bilinear
    description: bilinear dampers from the datasheet points, linearly extrapolated; no bushings
    elements:
      damper_front_right: &bilinear_front {kind: damper, damping: *front_damper}
      damper_front_left: *bilinear_front
      damper_rear_right: &bilinear_rear {kind: damper, damping: *rear_damper}
      damper_rear_left: *bilinear_rear
  - name: measured
    description: dampers with the characteristic measured to high velocity; no bushings
    elements:
      damper_front_right: &measured_front
        kind: damper
        damping: &front_damper_measured {kind: table, file: data/skoda_21tr_front_damper_measured.csv}
      damper_front_left: *measured_front
      damper_rear_right: &measured_rear
        kind: damper
        damping: &rear_damper_measured {kind: table, file: data/skoda_21tr_rear_damper_measured.csv}
      damper_rear_left: *measured_rear
  - name: measured_silentblocks
    description: measured dampers in series with the rubber silentblocks of their mounts
    elements:
      damper_front_right: &silentblock_front
        {kind: bushing_in_series_with_damper, damping: *front_damper_measured, bushing: *front_bushings}
      damper_front_left: *silentblock_front
      damper_rear_right: &silentblock_rear
        {kind: bushing_in_series_with_damper, damping: *rear_damper_measured, bushing: *rear_bushings}
      damper_rear_left: *silentblock_rear
