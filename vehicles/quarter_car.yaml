# A 2-DOF quarter-car: sprung and unsprung mass on vertical guides, linear suspension and tire.
# Used by the verification tests against closed forms and as the schema's smallest complete example.
name: quarter_car
description: Quarter of a passenger car, linear suspension, point-contact tire that can lift off.
source: "estimated: textbook quarter-car values (sprung 250 kg, unsprung 35 kg, 1.2 Hz body, 11 Hz wheel hop)"
bodies:
  - name: sprung_mass
    mass: 250 kg
    center_of_mass: [0 m, 0 m, 0.6 m]
  - name: unsprung_mass
    mass: 35 kg
    center_of_mass: [0 m, 0 m, 0.3 m]
joints:
  - name: sprung_bounce
    kind: prismatic
    parent: world
    child: sprung_mass
    location: [0 m, 0 m, 0.6 m]
    axis: [0, 0, 1]
  - name: unsprung_bounce
    kind: prismatic
    parent: world
    child: unsprung_mass
    location: [0 m, 0 m, 0.3 m]
    axis: [0, 0, 1]
force_elements:
  - name: suspension
    kind: spring_damper
    a: {body: unsprung_mass, point: [0 m, 0 m, 0.3 m]}
    b: {body: sprung_mass, point: [0 m, 0 m, 0.6 m]}
    stiffness: {kind: linear, rate: 16 kN/m, preload: -2.4525 kN}
    damping: {kind: linear, rate: 1.2 kN s/m}
  - name: tire
    kind: tire_contact
    body: unsprung_mass
    wheel_center: [0 m, 0 m, 0.3 m]
    free_radius: 0.3 m
    stiffness: {kind: linear, rate: 180 kN/m}
    damping: {kind: linear, rate: 0.1 kN s/m}
channels:
  - {name: suspension_deflection, kind: element_deflection, element: suspension, unit: mm, label: suspension}
  - {name: tire_force, kind: element_force, element: tire, unit: kN, label: tire force}
  - name: body_displacement
    kind: relative_displacement
    a: {body: world, point: [0 m, 0 m, 0.6 m]}
    b: {body: sprung_mass, point: [0 m, 0 m, 0.6 m]}
    unit: mm
    label: body
parameter_groups:
  - name: suspension_stiffness
    members: [{element: suspension, law: stiffness}]
  - name: suspension_damping
    members: [{element: suspension, law: damping}]
  - name: tire_stiffness
    members: [{element: tire, law: stiffness}]
