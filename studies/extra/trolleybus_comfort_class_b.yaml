# Opt-in (not in `make run`, about 3 min on 2 cores): the class C study of studies/ on a class B road.
# Beyond the papers: ride comfort and road holding of the trolleybus on a random road, for the three
# shock-absorber models of Polach & Hajžman (2005). ISO 8608 class B ("good") road, independent wheel
# tracks, at 30, 50 and 70 km/h; comfort at the driver's seat and a rear passenger seat (ISO 2631-1:1997, Wk),
# EN 12299:2009 mean comfort N_MV on the floor over the rear axle, the dynamic tire-load ratio and the
# suspension travel, in the time domain and (a_w, load ratio) by the frequency-domain method.
name: trolleybus_comfort_class_b
title: ŠKODA 21 Tr on an ISO 8608 class B road — ride comfort and road holding of three damper models
description: >
  Full-factorial grid of the three damper models and three speeds on 300 m of seeded ISO 8608 class B road
  (wavelengths 0.5 - 100 m): weighted r.m.s. acceleration and vibration dose at two seats, N_MV, tire-load ratio
  and air-spring travel; the frequency-domain values beside the simulated ones.
kind: sweep
vehicle: ../../vehicles/skoda_21tr.yaml
excitation:
  {kind: random_track, psd: iso8608, profile_class: B, seed: 8608, length: 300 m, fade_in: 20 m,
   shortest_wavelength: 0.5 m, longest_wavelength: 100 m}
channels: [driver_seat, rear_seat, floor_rear_x, floor_rear_y, floor_rear_z, tire_force_front_right,
           tire_force_front_left, tire_force_rear_right, tire_force_rear_left, right_front, left_front, right_rear,
           left_rear]
solver: {integrator: runge_kutta3, accuracy: 1.0e-4, max_step: 5 ms, output_step: 5 ms}
verify_kinematics: false
metrics:
  - {name: aw_driver, kind: iso2631, quantity: a_w, weighting: Wk, channels: [driver_seat]}
  - {name: vdv_driver, kind: iso2631, quantity: vdv, weighting: Wk, channels: [driver_seat]}
  - {name: aw_rear, kind: iso2631, quantity: a_w, weighting: Wk, channels: [rear_seat]}
  - {name: vdv_rear, kind: iso2631, quantity: vdv, weighting: Wk, channels: [rear_seat]}
  - {name: nmv_rear, kind: en12299, channels: [floor_rear_x, floor_rear_y, floor_rear_z]}
  - name: load_ratio
    kind: road_holding
    quantity: load_ratio
    channels: &tires [tire_force_front_right, tire_force_front_left, tire_force_rear_right, tire_force_rear_left]
  - name: travel_rms
    kind: road_holding
    quantity: travel_rms
    channels: [right_front, left_front, right_rear, left_rear]
  - {name: aw_driver_spectral, kind: spectral, quantity: a_w, weighting: Wk, channels: [driver_seat]}
  - {name: load_ratio_spectral, kind: spectral, quantity: load_ratio, channels: *tires}
sweep:
  axes:
    - {kind: variant, label: damper, values: [bilinear, measured, measured_silentblocks]}
    - {kind: speed, label: speed, unit: km/h, values: [30 km/h, 50 km/h, 70 km/h]}
  trade_off: {x: load_ratio, y: aw_driver}
