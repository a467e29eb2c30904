# Opt-in (not in `make run`, 18 min on 2 cores): Sobol indices of the Morris study's ten factors in
# studies/, on Saltelli's design of 64 base points: 64 × 12 = 768 cases, with the nominal point and its ten steps
# 779. S1 and ST with bootstrap intervals; the convergence table shows them at 2, 4, … 64 base points.
name: trolleybus_10kmh_sobol
title: ŠKODA 21 Tr at 10 km/h — Sobol indices of the air-spring extremes over ±10 % of ten characteristics
description: >
  Sobol indices (S1, ST) of the compression (min) and rebound (max) extreme of each monitored air
  spring, per obstacle, over factors 0.9 … 1.1 of the ten characteristics of Polach & Hajžman (2008), with the
  global ranking beside the one-at-a-time ranking of eq. 5 at the nominal point.
kind: global_sensitivity
vehicle: ../../vehicles/skoda_21tr.yaml
speed: 10 km/h
excitation:
  kind: obstacle_track
  obstacles:
    - {position: 3 m, side: right}
    - {position: 23 m, side: both}
    - {position: 43 m, side: left}
  run_out: 8 m
channels: [right_front, left_front, right_rear, left_rear]
solver: {integrator: runge_kutta3, accuracy: 1.0e-4, max_step: 5 ms, output_step: 1 ms}
verify_kinematics: false
global_sensitivity:
  method: sobol
  samples: 64
  seed: 2008
  factors:
    - {group: Sha_front, low: 0.9, high: 1.1}
    - {group: Sha_rear, low: 0.9, high: 1.1}
    - {group: Spr_front, low: 0.9, high: 1.1}
    - {group: Spr_rear, low: 0.9, high: 1.1}
    - {group: Bush_front, low: 0.9, high: 1.1}
    - {group: Bush_rear, low: 0.9, high: 1.1}
    - {group: Tst_front, low: 0.9, high: 1.1}
    - {group: Tst_rear, low: 0.9, high: 1.1}
    - {group: Tdm_front, low: 0.9, high: 1.1}
    - {group: Tdm_rear, low: 0.9, high: 1.1}
  outputs:
    - {metric: min}
    - {metric: max}
  near_zero: 1 mm
  # the paper's findings, as the sensitivity study checks them one at a time
  findings:
    - claim: dampers and air springs matter more than tires
      larger: {parameters: [Sha_front, Sha_rear, Spr_front, Spr_rear]}
      smaller: {parameters: [Tst_front, Tst_rear, Tdm_front, Tdm_rear]}
    - claim: "front springs: the air spring matters more than the damper (Spr > Sha)"
      larger: {parameters: [Spr_front], channels: [right_front, left_front]}
      smaller: {parameters: [Sha_front], channels: [right_front, left_front]}
    - claim: "rear springs: the damper matters more than the air spring (Sha > Spr)"
      larger: {parameters: [Sha_rear], channels: [right_rear, left_rear]}
      smaller: {parameters: [Spr_rear], channels: [right_rear, left_rear]}
    - claim: the damper bushings are minor (less than half the influence of the dampers)
      larger: {parameters: [Sha_front, Sha_rear]}
      smaller: {parameters: [Bush_front, Bush_rear]}
      factor: 2
    - claim: "tire stiffness and tire damping are of similar influence: Tst at least half of Tdm"
      larger: {parameters: [Tst_front, Tst_rear]}
      smaller: {parameters: [Tdm_front, Tdm_rear]}
      factor: 0.5
    - claim: "tire stiffness and tire damping are of similar influence: Tdm at least half of Tst"
      larger: {parameters: [Tdm_front, Tdm_rear]}
      smaller: {parameters: [Tst_front, Tst_rear]}
      factor: 0.5
    - claim: the rear tire stiffness affects even the front extremes (at least half as much as the front tires do)
      larger: {parameters: [Tst_rear], channels: [right_front, left_front]}
      smaller: {parameters: [Tst_front], channels: [right_front, left_front]}
      factor: 0.5
