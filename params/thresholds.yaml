# Written by `cricket calibrate` (issue 6). Do not edit by hand: re-run it.
/**:
  ros__parameters:
    thresholds:
      method: "cricket calibrate --heights 0.098 (rapier sim, lockstep, whole-body gait of params/gait.yaml; rear-body = its phase 3 onwards; energy eq. 6.3)"
      heights_m: [0.098]
      whole_body_energy_j: [2919.531582703377]
      whole_body_duration_s: [196.27883477455464]
      whole_body_min_margin_m: [0.014009061371034349]
      rear_body_energy_j: [272.61082149845697]
      rear_body_duration_s: [19.094575175717438]
      rear_body_min_margin_m: [0.014009061371034349]
      rear_body_applies: [true]
