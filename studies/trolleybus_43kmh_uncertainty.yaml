# Beyond the papers: the trolleybus of the 2005 paper's test drive at 43 km/h (Polach & Hajžman 2005, three
# obstacles, where the tires leave the road) with its dampers and tires scattered as in production and service:
# shock-absorber forces ±15 % (2 standard deviations), tire radial stiffness ±10 % (a tire pressure off by about
# 10 %), tire damping uniform ±20 %. 64 Latin-hypercube cases: the distribution of every air-spring extreme, and
# the probability of each air spring reaching a travel stop. The stops are assumed, not from the papers (the
# paper gives no travel limits): 70 mm of compression and 60 mm of rebound from the static position.
name: trolleybus_43kmh_uncertainty
title: ŠKODA 21 Tr at 43 km/h — scatter of the air-spring extremes under damper and tire tolerances
description: >
  Monte Carlo propagation (Latin hypercube) of damper-force and tire tolerances to the extreme relative
  axle-frame displacements at the four air springs per obstacle: mean, standard deviation and percentiles with
  bootstrap intervals, and the probability of each air spring beyond an assumed travel stop.
kind: uncertainty
vehicle: ../vehicles/skoda_21tr.yaml
speed: 43 km/h
excitation:
  kind: obstacle_track
  obstacles:
    - {position: 5 m, side: right}
    - {position: 25 m, side: both}
    - {position: 45 m, side: left}
  run_out: 15 m
channels: [right_front, left_front, right_rear, left_rear]
solver: {integrator: runge_kutta3, accuracy: 1.0e-4, max_step: 2 ms, output_step: 0.5 ms}
verify_kinematics: false
uncertainty:
  sampling: latin_hypercube
  samples: 64
  seed: 2005
  factors:
    - {group: Sha_front, distribution: normal, mean: 1.0, std: 0.075}
    - {group: Sha_rear, distribution: normal, mean: 1.0, std: 0.075}
    - {group: Tst_front, distribution: normal, mean: 1.0, std: 0.05}
    - {group: Tst_rear, distribution: normal, mean: 1.0, std: 0.05}
    - {group: Tdm_front, low: 0.8, high: 1.2}
    - {group: Tdm_rear, low: 0.8, high: 1.2}
  outputs:
    - {metric: min}
    - {metric: max}
  limits:
    - {label: compression stop right front (assumed), metric: min, channels: [right_front], below: -70 mm}
    - {label: compression stop left front (assumed), metric: min, channels: [left_front], below: -70 mm}
    - {label: compression stop right rear (assumed), metric: min, channels: [right_rear], below: -70 mm}
    - {label: compression stop left rear (assumed), metric: min, channels: [left_rear], below: -70 mm}
    - {label: "rebound stop, any air spring (assumed)", metric: max, above: 60 mm}
