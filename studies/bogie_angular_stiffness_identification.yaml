# The bench test of the 2017 paper (Igembayev et al. 2017, Table 1): the angular stiffness in plan of the
# 18-9945 bogie, identified in three stages. Stage 1: the bogie without leashes and ties (its wedge and spring-set
# yaw resistance); stage 2: with the longitudinal leashes; stage 3: with leashes and diagonal ties. Each stage
# fits one stiffness factor to the measured K_phi = M / phi under the stage's bench moment M. The measured
# rotation phi and side-frame displacement X are compared, not fitted, but they are not held out: phi = M / K_phi
# and X ≈ 2B·phi follow from the fitted K_phi, so they check the table's consistency, not the model.
name: bogie_angular_stiffness_identification
title: Bogie 18-9945 in plan — link stiffnesses identified stage by stage from the bench test
description: >
  Static bench model of the bogie in plan (bolster, side frames, wheelsets, longitudinal leashes, diagonal ties)
  under a moment about the vertical axis on the bolster. The stiffness factors of the wedges, the leashes and the
  ties are identified one stage at a time, each stage keeping the factors found before it.
kind: identification
vehicle: ../vehicles/bogie_18-9945_plan.yaml
excitation: {kind: static_load, steps: 5}
channels: [bolster_yaw, side_frame_shift]
verify_accuracy: false
identification:
  relative_step: 0.01
  max_evaluations: 20
  tolerance: 1.0e-6
  stages:
    - name: "1"
      variant: stage1
      parameters: [{name: wedges, group: wedges, initial: 1.0, lower: 0.05, upper: 20.0}]
      targets: &bench
        file: reference/railcar_bogie_angular_stiffness_identification.csv
        layout: columns
        rows: {stage: 1, source: experiment}
        weighting: relative
        columns:
          - column: K_phi_kNm_per_rad
            label: K_φ
            unit: kN m/rad
            channel: bolster_yaw
            extreme: max
            load: {column: M_kNm, unit: kN m, label: M}
          - {column: X_mm, label: X, unit: mm, channel: side_frame_shift, extreme: max}
          - {column: phi_rad, label: φ, unit: rad, channel: bolster_yaw, extreme: max}
        fit: {columns: [K_phi_kNm_per_rad]}
        validate:
          columns: [X_mm, phi_rad]
          derived: "φ = M / K_φ and X ≈ 2B·φ follow from the fitted K_φ"
    - name: "2"
      variant: stage2
      parameters: [{name: leashes, group: leashes, initial: 1.0, lower: 0.05, upper: 20.0}]
      targets: {<<: *bench, rows: {stage: 2, source: experiment}}
    - name: "3"
      variant: stage3
      parameters: [{name: ties, group: ties, initial: 1.0, lower: 0.05, upper: 20.0}]
      targets: {<<: *bench, rows: {stage: 3, source: experiment}}
