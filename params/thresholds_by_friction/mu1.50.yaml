# Written by `cricket calibrate` (issue 6). Do not edit by hand: re-run it.
/**:
  ros__parameters:
    thresholds:
      method: cricket calibrate --heights 0.098,0.1225,0.147,0.1715,0.196,0.2205,0.245,0.2695,0.294,0.3185,0.343,0.3675,0.392 -p sim.floor_friction:=1.5 -p sim.step.friction:=1.5 (rapier sim, lockstep, whole-body gait of params/gait.yaml, its rest re-planned from the measured state before the last rear pair of phase 2; rear-body = its phase 3 onwards; energy eq. 6.3)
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
      - 1699.8590320569776
      - 1932.0498065121433
      - 0.0
      - 0.0
      - 1903.143939188933
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_duration_s:
      - 116.49749428628412
      - 120.69869802842041
      - 0.0
      - 0.0
      - 137.13090724605595
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_min_margin_m:
      - 0.014559104099238848
      - 0.011259446986662596
      - 0.0
      - 0.0
      - 0.008918103566898804
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_energy_j:
      - 222.4838695614451
      - 226.83391289385077
      - 0.0
      - 0.0
      - 280.1330119655672
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_duration_s:
      - 14.22625348785543
      - 13.616867870422865
      - 0.0
      - 0.0
      - 22.876461823306727
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_min_margin_m:
      - 0.014559104099238848
      - 0.011259446986662596
      - 0.0
      - 0.0
      - 0.008918103566898804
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
      - false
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
      - false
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
      - 'both gaits: the rest of the gait could not be planned at 100.39 s: phase 3: no safe move for body before RR to (0.140, -0.245, 0.196): FL knee would be at 2.408 rad, outside [-0.785, 2.356] rad less the guard'
      - 'both gaits: plan refused: phase 3: no safe move for RR to (0.140, -0.249, 0.221): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - ''
      - 'both gaits: plan refused: phase 3: no safe move for RL to (0.092, 0.249, 0.049): RL track hits the terrain at (0.253, 0.195)'
      - 'both gaits: plan refused: phase 2a: no safe move for RR to (-0.736, -0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for RR to (-0.736, -0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for body before RL to (-0.736, 0.249, 0.049): FL tip target (0.698, 0.249, 0.000) m is out of reach'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 2a: no safe move for RL to (-0.736, 0.249, 0.049): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
      - 'both gaits: plan refused: phase 1a: no safe move for FR to (0.355, -0.249, 0.441): no body pose within the search range keeps every leg in reach with a margin of at least 0.01 m'
