# A scenario of studies/trolleybus_damper_optimization.yaml (not run on its own: `make run` runs studies/*.yaml):
# the trolleybus at 50 km/h on 100 m of seeded ISO 8608 class C road, comfort at the driver's seat and the
# dynamic tire-load ratio, both in the time domain (a bilinear damper's two sides matter there; the
# frequency-domain method sees only their mean slope). Every trial drives the same road: the designs are
# compared on one road sample (common random numbers), not on the ensemble.
name: trolleybus_class_c_50kmh
title: ŠKODA 21 Tr at 50 km/h on 100 m of an ISO 8608 class C road — comfort and road holding
kind: baseline
vehicle: ../../vehicles/skoda_21tr.yaml
speed: 50 km/h
excitation:
  {kind: random_track, psd: iso8608, profile_class: C, seed: 8608, length: 100 m, fade_in: 20 m,
   shortest_wavelength: 0.5 m, longest_wavelength: 100 m}
channels: [driver_seat, tire_force_front_right, tire_force_front_left, tire_force_rear_right, tire_force_rear_left]
solver: {integrator: runge_kutta3, accuracy: 1.0e-4, max_step: 5 ms, output_step: 5 ms}
verify_kinematics: false
metrics:
  - {name: aw_driver, kind: iso2631, quantity: a_w, weighting: Wk, channels: [driver_seat]}
  - name: load_ratio
    kind: road_holding
    quantity: load_ratio
    channels: [tire_force_front_right, tire_force_front_left, tire_force_rear_right, tire_force_rear_left]
