# Beyond the 2017 paper: the 18-9945 bogie, laden, in steady curving through the paper's tighter curve (radius
# 350 m, 100 mm cant; Igembayev et al. 2017 ran their wagons through curves of 350 m and 650 m), in its three
# identification stages, at 40-120 km/h. A warp-stiff bogie steers its wheelsets: with leashes and diagonal ties
# (stage 3, the file itself) the leading wheelset's angle of attack at 40 km/h is about a third of stage 1's.
name: bogie_18-9945_curving_350m
title: 18-9945 bogie, laden — steady curving, R = 350 m, 100 mm cant, three stages
description: >
  Each wheelset's lateral position and angle of attack, its wheels' lateral forces, the derailment quotient Y/Q
  with Nadal's limit, and the work of friction in the curving equilibrium; a run in the curve from it per case.
kind: curving
vehicle: ../vehicles/bogie_18-9945_running.yaml
excitation: {kind: curve, radius: 350 m, side: left, cant: 100 mm, duration: 0.5 s}
channels: [wheelset_front_lateral, wheelset_front_yaw, warp, wheelset_rear_lateral, wheelset_rear_yaw,
           creep_front_left_lateral, creep_front_right_lateral]
solver: {integrator: runge_kutta3, accuracy: 1.0e-4, max_step: 2 ms, output_step: 2 ms}
verify_kinematics: false
curving:
  variants: [stage1, stage2, base]
  speeds: [40 km/h, 60 km/h, 80 km/h, 100 km/h, 120 km/h]
