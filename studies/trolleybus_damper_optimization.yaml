# Beyond the papers: the trolleybus's shock-absorber settings (rebound and compression sides of the front and the
# rear dampers, each a factor on the bilinear characteristic of Polach & Hajžman 2005) that trade ride comfort
# against road holding on ISO 8608 class B and C roads at 50 km/h, with the air springs off their stops and the
# tires no longer off the road than the vehicle's own over the 2005 paper's obstacles at 43 km/h (at that speed
# all three damper models of the paper lift every tire, for 0.11 - 0.14 s: the limit is the vehicle's own
# longest time off, 0.072 s per obstacle, plus 3 ms, not zero). The stops are assumed, as in
# trolleybus_43kmh_uncertainty: -70 mm compression, +60 mm rebound from static.
name: trolleybus_damper_optimization
title: ŠKODA 21 Tr — shock-absorber settings, comfort against road holding (Pareto front)
description: >
  Multi-objective TPE over four damper factors: a_w at the driver's seat (mean of the class B and C roads)
  against the dynamic tire-load ratio (worst of the two), subject to the air-spring travel and the time off the
  road over the obstacles at 43 km/h; the Pareto front, the baseline beside the best designs, the chosen
  compromise's characteristics.
kind: optimization
vehicle: ../vehicles/skoda_21tr.yaml
optimization:
  variables:
    - {group: Sha_front, part: rebound, low: 0.5, high: 2.0}
    - {group: Sha_front, part: compression, low: 0.5, high: 2.0}
    - {group: Sha_rear, part: rebound, low: 0.5, high: 2.0}
    - {group: Sha_rear, part: compression, low: 0.5, high: 2.0}
  scenarios:
    - {name: class_b, study: scenarios/trolleybus_class_b_50kmh.yaml}
    - {name: class_c, study: scenarios/trolleybus_class_c_50kmh.yaml}
    - {name: obstacles, study: scenarios/trolleybus_43kmh_obstacles.yaml}
  objectives:
    - {name: a_w driver, metric: aw_driver, scenarios: [class_b, class_c], aggregate: mean}
    - {name: tire-load ratio, metric: load_ratio, scenarios: [class_b, class_c]}
  constraints:
    - {name: compression stop, metric: min, channels: [right_front, left_front, right_rear, left_rear],
       scenarios: [obstacles], at_least: -70 mm}
    - {name: rebound stop, metric: max, channels: [right_front, left_front, right_rear, left_rear],
       scenarios: [obstacles], at_most: 60 mm}
    - {name: time off the road, metric: time_off, scenarios: [obstacles], at_most: 0.075 s}
  sampler: tpe
  startup_trials: 8
  trials: 24
  batch: 4
  seed: 2005
