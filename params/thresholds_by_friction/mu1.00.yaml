# Written by `cricket calibrate` (issue 6). Do not edit by hand: re-run it.
/**:
  ros__parameters:
    thresholds:
      method: cricket calibrate --heights 0.098,0.1225,0.147,0.1715,0.196,0.2205,0.245,0.2695,0.294,0.3185,0.343,0.3675,0.392 -p sim.floor_friction:=1 -p sim.step.friction:=1 (rapier sim, lockstep, whole-body gait of params/gait.yaml, its rest re-planned from the measured state before the last rear pair of phase 2; rear-body = its phase 3 onwards; energy eq. 6.3)
      heights_m:
      - 0.098
      - 0.1225
      - 0.147
      - 0.1715
      - 0.196
      - 0.2205
      - 0.245
      - 0.2695
      - 0.294
      - 0.3185
      - 0.343
      - 0.3675
      - 0.392
      whole_body_energy_j:
      - 3464.5221548958925
      - 3774.2482587661875
      - 3980.1533343050965
      - 0.0
      - 3653.4513332019733
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_duration_s:
      - 200.91079211091846
      - 202.12518650133268
      - 214.10659667514412
      - 0.0
      - 215.3071201886334
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_min_margin_m:
      - 0.014100518626346929
      - 0.011276303568994034
      - 0.0036980210899185983
      - 0.0
      - 0.011096887700805037
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_energy_j:
      - 326.6987331877108
      - 338.58738009041554
      - 520.3140707779808
      - 0.0
      - 482.8879678550711
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_duration_s:
      - 21.330069176982164
      - 22.43307888462823
      - 29.535241040306914
      - 0.0
      - 30.643211656907056
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_min_margin_m:
      - 0.014100518626346929
      - 0.011276303568994034
      - 0.0036980210899185983
      - 0.0
      - 0.011096887700805037
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_applies:
      - true
      - true
      - true
      - false
      - true
      - false
      - false
      - false
      - false
      - false
      - false
      - false
      - false
      whole_body_applies:
      - true
      - true
      - true
      - false
      - true
      - false
      - false
      - false
      - false
      - false
      - false
      - false
      - false
      notes:
      - ''
      - ''
      - ''
      - 'both gaits: plan refused: phase 3: no safe move for RR to (0.140, -0.249, 0.221): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - ''
      - 'both gaits: plan refused: phase 3: no safe move for RL to (0.092, 0.249, 0.049): RL track hits the terrain at (0.253, 0.180)'
      - 'both gaits: plan refused: phase 2a: no safe move for RR to (-0.736, -0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for RR to (-0.736, -0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for body before RL to (-0.736, 0.249, 0.049): FL flexion would be at -2.340 rad, outside [-2.356, 0.785] rad less the guard'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 1a: no safe move for FR to (0.355, -0.249, 0.441): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
