# Written by `cricket calibrate` (issue 6). Do not edit by hand: re-run it.
/**:
  ros__parameters:
    thresholds:
      method: cricket calibrate --heights 0.098,0.1225,0.147,0.1715,0.196,0.2205,0.245,0.2695,0.294,0.3185,0.343,0.3675,0.392 -p sim.floor_friction:=0.6 -p sim.step.friction:=0.6 (rapier sim, lockstep, whole-body gait of params/gait.yaml, its rest re-planned from the measured state before the last rear pair of phase 2; rear-body = its phase 3 onwards; energy eq. 6.3)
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
      - 2536.132277702133
      - 2819.5601083316183
      - 2796.648905883617
      - 0.0
      - 2557.968620304233
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_duration_s:
      - 200.35248562729836
      - 210.95172972012742
      - 213.1538340061111
      - 0.0
      - 212.21200938458463
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_min_margin_m:
      - 0.012251126676769234
      - 0.008686557655495517
      - 0.008751703095882834
      - 0.0
      - 0.010390026565869324
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_energy_j:
      - 269.9593582400139
      - 435.07305001202167
      - 380.10310435598785
      - 0.0
      - 404.7919083739921
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_duration_s:
      - 20.918461904155322
      - 30.60439332823816
      - 31.044312315119186
      - 0.0
      - 30.60406020750517
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_min_margin_m:
      - 0.012251126676769234
      - 0.008686557655495517
      - 0.008751703095882834
      - 0.0
      - 0.010390026565869324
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
      - 'both gaits: plan refused: phase 2a: no safe move for body before RL to (-0.736, 0.249, 0.049): FL flexion would be at -2.336 rad, outside [-2.356, 0.785] rad less the guard'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 1a: no safe move for FR to (0.355, -0.249, 0.441): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
