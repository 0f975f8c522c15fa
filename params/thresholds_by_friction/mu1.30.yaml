# Written by `cricket calibrate` (issue 6). Do not edit by hand: re-run it.
/**:
  ros__parameters:
    thresholds:
      method: cricket calibrate --heights 0.098,0.1225,0.147,0.1715,0.196,0.2205,0.245,0.2695,0.294,0.3185,0.343,0.3675,0.392 -p sim.floor_friction:=1.3 -p sim.step.friction:=1.3 (rapier sim, lockstep, whole-body gait of params/gait.yaml, its rest re-planned from the measured state before the last rear pair of phase 2; rear-body = its phase 3 onwards; energy eq. 6.3)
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
      - 4570.877680506439
      - 5312.7127566719455
      - 5267.591485117235
      - 0.0
      - 4608.325502734161
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_duration_s:
      - 200.9149065125099
      - 209.80709664901246
      - 211.093929821365
      - 0.0
      - 212.48510772144905
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_min_margin_m:
      - 0.0147044259986568
      - 0.01104609036131332
      - 0.01183488298021043
      - 0.0
      - 0.011002094226761424
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_energy_j:
      - 414.43455850987357
      - 573.6537463124841
      - 629.4975776967221
      - 0.0
      - 635.8743692460271
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_duration_s:
      - 21.257778604596126
      - 30.13471404104783
      - 29.51221461045091
      - 0.0
      - 29.592350220845105
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_min_margin_m:
      - 0.0147044259986568
      - 0.01104609036131332
      - 0.01183488298021043
      - 0.0
      - 0.011002094226761424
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
