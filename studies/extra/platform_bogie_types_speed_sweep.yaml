# Beyond the 2017 paper's tables: the container platform, empty and laden, on its 18-9945 bogies (vertical
# viscous dampers at the file's 70 kN s/m) and on standard 18-100 bogies (friction wedges in
# the spring sets, no viscous dampers): the coefficient of vertical dynamics over speed on random vertical rail
# irregularities (FRA class 6 PSD, seeded), as in platform_empty_beta_speed_sweep.yaml. The loadings and bogie
# types combine as variants ('laden+bogie_18_100').
name: platform_bogie_types_speed_sweep
title: Container platform — coefficient of vertical dynamics over speed, 18-9945 against 18-100 bogies
description: >
  Variants empty, empty+bogie_18_100, laden, laden+bogie_18_100 × speed 40 ... 120 km/h by 20; the 18-9945's
  dampers at the file's 70 kN s/m.
kind: sweep
vehicle: ../../vehicles/container_platform_18-9945.yaml
excitation: {kind: random_track, psd: fra, profile_class: 6, seed: 2017, length: 200 m, fade_in: 30 m}
channels: [wheel_force_1_left, wheel_force_1_right, wheel_force_2_left, wheel_force_2_right,
           wheel_force_3_left, wheel_force_3_right, wheel_force_4_left, wheel_force_4_right, deck_over_front_bogie]
solver: {integrator: runge_kutta3, accuracy: 1.0e-3, max_step: 5 ms, output_step: 2 ms}
verify_kinematics: false
metrics:
  - name: kdv
    kind: dynamic_coefficient
    channels: [wheel_force_1_left, wheel_force_1_right, wheel_force_2_left, wheel_force_2_right,
               wheel_force_3_left, wheel_force_3_right, wheel_force_4_left, wheel_force_4_right]
  - {name: wz, kind: sperling, channels: [deck_over_front_bogie]}
sweep:
  axes:
    - kind: variant
      label: vehicle
      values: [empty, empty+bogie_18_100, laden, laden+bogie_18_100]
    - kind: speed
      label: speed
      unit: km/h
      values: [40 km/h, 60 km/h, 80 km/h, 100 km/h, 120 km/h]
