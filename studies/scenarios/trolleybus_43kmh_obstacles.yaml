# A scenario of studies/trolleybus_damper_optimization.yaml (not run on its own): the 2005 paper's three-obstacle
# track at 43 km/h, where the tires leave the road, with the air-spring travel and each tire's time off the road.
name: trolleybus_43kmh_obstacles
title: ŠKODA 21 Tr at 43 km/h over the three obstacles — air-spring travel and time off the road
kind: baseline
vehicle: ../../vehicles/skoda_21tr.yaml
speed: 43 km/h
excitation:
  kind: obstacle_track
  obstacles:
    - {position: 5 m, side: right}
    - {position: 25 m, side: both}
    - {position: 45 m, side: left}
  run_out: 15 m
channels: [right_front, left_front, right_rear, left_rear, tire_force_front_right, tire_force_front_left,
           tire_force_rear_right, tire_force_rear_left]
solver: {integrator: runge_kutta3, accuracy: 1.0e-4, max_step: 2 ms, output_step: 0.5 ms}
verify_kinematics: false
metrics:
  - name: time_off
    kind: road_holding
    quantity: time_off
    channels: [tire_force_front_right, tire_force_front_left, tire_force_rear_right, tire_force_rear_left]
