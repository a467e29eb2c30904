# What the 2005 paper proposes as its next step (Polach & Hajžman 2005, conclusions): identify a less steep
# rebound characteristic of the rear shock absorbers, so that the simulated rear rebound approaches the measured
# one. Here the rebound sides of the rear and the front dampers' measured characteristics (with silentblocks)
# are scaled; obstacles 1 and 2 of the 43 km/h test drive are fitted and obstacle 3 is held out.
name: trolleybus_43kmh_rear_damper_identification
title: ŠKODA 21 Tr at 43 km/h — rebound characteristics of the dampers identified from the experiment
description: >
  Factors on the rebound forces of the rear and the front shock absorbers (the measured characteristics, in series
  with their silentblocks), fitted by bounded least squares to the 16 extremes measured at obstacles 1 and 2;
  the 8 extremes of obstacle 3 validate the result.
kind: identification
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
reference:
  file: reference/trolleybus_43kmh_experiment.csv
  label: experiment (Polach & Hajžman 2005)
  kind: measurement
  notes: >
    The paper's own alaska models agree with this experiment to a mean absolute difference of 9.8 to 11.6 mm
    over all 24 values, 6.8 to 7.3 mm in compression and 12.8 to 15.9 mm in rebound.
identification:
  relative_step: 0.02
  max_evaluations: 30
  tolerance: 1.0e-3
  stages:
    - name: rebound
      variant: measured_silentblocks
      parameters:
        - {name: rear_rebound, group: Sha_rear, part: rebound, initial: 1.0, lower: 0.1, upper: 2.0}
        - {name: front_rebound, group: Sha_front, part: rebound, initial: 1.0, lower: 0.1, upper: 2.0}
      targets:
        file: reference/trolleybus_43kmh_experiment.csv
        layout: extremes_table
        unit: mm
        fit: {windows: [obstacle_1, obstacle_2]}
        validate: {windows: [obstacle_3]}
