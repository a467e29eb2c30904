# Beyond the 2017 paper: the 18-9945 bogie, laden, in steady curving through the paper's tighter curve (radius
# 350 m, 100 mm cant) at 80 km/h, in its three identification stages. The displacements are from the
# straight-track equilibrium, so they are the curving offsets; the lateral forces include the flange's. A
# warp-stiff bogie (stage 3: leashes and diagonal ties) steers its wheelsets: the leading wheelset's angle of
# attack (its yaw less the track's turn at x = 0.925 m, 2.64 mrad) is about a third of stage 1's.
name: bogie_18-9945_curving_350m
title: 18-9945 bogie, laden — steady curving, R = 350 m, 100 mm cant, 80 km/h, three stages
description: >
  The leading and trailing wheelsets' lateral position and yaw and the leading wheels' creep and flange forces in
  the curving equilibrium, for the bogie without leashes and ties (stage1), with leashes (stage2) and with both.
kind: variants
vehicle: ../vehicles/bogie_18-9945_running.yaml
speed: 80 km/h
excitation: {kind: curve, radius: 350 m, side: left, cant: 100 mm, duration: 0.5 s}
solver: {integrator: runge_kutta3, accuracy: 1.0e-4, max_step: 2 ms, output_step: 2 ms}
variants:
  cases: [stage1, stage2, base]
  groups:
    - {title: wheelsets, channels: [wheelset_front_lateral, wheelset_front_yaw, wheelset_rear_lateral, wheelset_rear_yaw]}
    - {title: leading wheels, channels: [creep_front_left_lateral, creep_front_right_lateral, creep_front_left_longitudinal, creep_front_right_longitudinal]}
