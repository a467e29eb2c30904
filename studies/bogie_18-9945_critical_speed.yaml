# Beyond the 2017 paper: the hunting (critical) speed of the 18-9945 bogie in its three identification stages
# (Igembayev et al. 2017, Table 1: without ties and leashes, with leashes, with leashes and diagonal ties). A
# three-piece bogie's stability rises with its warp (angular) stiffness in plan, which is what the 18-9945's
# leashes and diagonal ties are for. Laden wagon on straight track; free runs from a 1 mm lateral
# offset of car body and bogie check the eigenvalues in the time domain.
name: bogie_18-9945_critical_speed
title: 18-9945 bogie, laden — critical (hunting) speed of the three identification stages
description: >
  Linearized eigenvalues over 20-450 km/h, bisected to 0.1 km/h, per stage; free runs at 50, 120, 160 and 200 km/h.
kind: critical_speed
vehicle: ../vehicles/bogie_18-9945_running.yaml
channels: [wheelset_front_lateral, wheelset_front_yaw, warp, creep_front_left_lateral]
solver: {integrator: runge_kutta3, accuracy: 1.0e-4, max_step: 2 ms, output_step: 2 ms}
verify_kinematics: false
critical_speed:
  variants: [stage1, stage2, base]
  search: [20 km/h, 450 km/h]
  tolerance: 0.1 km/h
  speeds: [50 km/h, 120 km/h, 160 km/h, 200 km/h]
  offsets:  # the car body and the whole bogie 1 mm to the left of the track's centre line
    - {joint: car_body_sway, offset: 1 mm}
    - {joint: bolster_plan, coordinate: lateral, offset: 1 mm}
    - {joint: side_frame_left_plan, coordinate: lateral, offset: 1 mm}
    - {joint: side_frame_right_plan, coordinate: lateral, offset: 1 mm}
    - {joint: wheelset_front_plan, coordinate: lateral, offset: 1 mm}
    - {joint: wheelset_rear_plan, coordinate: lateral, offset: 1 mm}
  channel: wheelset_front_lateral
  linear_amplitude: 2 mm
  duration: 3 s
