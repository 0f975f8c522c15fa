# Written by `cricket calibrate` (issue 6). Do not edit by hand: re-run it.
/**:
  ros__parameters:
    thresholds:
      method: cricket calibrate --heights 0.098,0.1225,0.147,0.1715,0.196,0.2205,0.245,0.2695,0.294,0.3185,0.343,0.3675,0.392 -p sim.floor_friction:=1.1 -p sim.step.friction:=1.1 (rapier sim, lockstep, whole-body gait of params/gait.yaml, its rest re-planned from the measured state before the last rear pair of phase 2; rear-body = its phase 3 onwards; energy eq. 6.3)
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
      - 3811.3354333786388
      - 4252.376224455933
      - 4493.395028123546
      - 0.0
      - 3942.827553769792
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_duration_s:
      - 200.91032639682146
      - 202.14649552094374
      - 214.07594479896653
      - 0.0
      - 213.0794483210421
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      whole_body_min_margin_m:
      - 0.01450010415300675
      - 0.007998382979806724
      - 0.0038534950453972686
      - 0.0
      - 0.008818432130146301
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_energy_j:
      - 351.1428531927204
      - 400.35530434338943
      - 683.4400506695274
      - 0.0
      - 505.1910687260106
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_duration_s:
      - 21.26236806991608
      - 22.442644493401474
      - 30.681192353436444
      - 0.0
      - 30.248824699452143
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      rear_body_min_margin_m:
      - 0.01450010415300675
      - 0.007998382979806724
      - 0.0038534950453972686
      - 0.0
      - 0.008818432130146301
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
