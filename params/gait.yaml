# Climbing gaits of thesis chapter 8 (whole-body 8.2, rear-body 8.3), read by
# `locomotion::gait::GaitParams` (section `gait`) for every node that plans a gait (the gait
# node, `cricket calibrate`). The thesis gives the gait's structure (phases 1a-c, 2a-e, 3,
# strides counted in units of a front and a rear stride, body first, static stability) but no
# numbers; each number below says why it was chosen. Lengths [m], angles [rad], times [s].
/**:
  ros__parameters:
    gait:
      # Safety margin [m]: a planned body or leg move whose static stability margin (distance
      # of the centre of gravity's ground projection to the nearest support-polygon edge,
      # thesis 8.1 S_SM) would fall below this is not executed. 0.02 m is about 10 % of the
      # body half-width (0.1 m) and several times the ~5 mm a foot slips or a track sags
      # under load in the sim.
      safety_margin_m: 0.01
      # Margin the body move before a lift aims for [m] (thesis 8.2: "the body is always
      # moved first ... to gain more stability margin"). The planner picks the smallest body
      # move reaching it and falls back to the largest margin above `safety_margin_m`.
      target_margin_m: 0.03
      # Stride lengths [m] (thesis 8.2: the unit green (front) and blue (rear) arrows). The
      # sequence moves the front tips 1 + 2 strides in phase 1 (1b, 1c) and 2 + 2 in phase 2
      # (2b, 2d), the rear tips 1 + 1 + 1 (2a, 2c, 2e) before they step up. In phase 1 the
      # rear feet have not moved, so the body can follow the front feet only as far as the
      # rear legs stretch back (about 0.2 m): three phase-1 strides of 0.04 m keep the front
      # tips within reach. The thesis uses one front stride unit throughout; with this URDF's
      # leg proportions one unit cannot serve both phases, so phase 1 has its own.
      # Phase 2 then carries the front tips 4 x 0.12 m and the rear tips 3 x 0.2 m, bringing
      # the rear tips close enough to the riser for their climb.
      front_stride_phase1_m: 0.005
      front_stride_m: 0.05
      rear_stride_m: 0.1
      # Phase 2 moves a front pair only while the front tips stay within the home pose's
      # front-to-rear tip spread (1.03 m) plus this [m]: a longer support polygon is what
      # lets the rear legs lift one at a time in phase 3 with the body between them.
      extra_spread_m: 0.0
      # Where a front / rear track tip first lands on the step top, past the riser [m]: the
      # tip roller radius (h_t/2 = 0.049) plus 0.03 m so the roller is wholly on the top
      # with room for the few millimetres the landing can be off.
      front_landing_past_riser_m: 0.055
      rear_landing_past_riser_m: 0.06
      # Swing clearance [m]: a swinging tip is lifted this much above the highest ground
      # under its start and end before it moves across (the tip roller must clear the step
      # edge with room for the PD lag).
      swing_clearance_m: 0.04
      # Clearance [m] kept between any leg or body point and the terrain (step top, riser,
      # ground) other than a standing foot's own contact.
      terrain_clearance_m: 0.01
      # Largest joint acceleration of a swing [rad/s^2] and largest body acceleration of a
      # body move [m/s^2]: thesis 9.3, "the joint accelerations are held constant between
      # tests", so higher steps (longer moves) take longer. A rest-to-rest quintic over
      # distance D in time T peaks at 10 sqrt(3)/3 D / T^2; these values, with the minimum
      # durations below, give whole-body gaits of roughly the 36-42 s the authors report.
      joint_acceleration_rad_per_s2: 3.0
      body_acceleration_m_per_s2: 0.2
      # Shortest swing segment and body move [s], so small moves are not jerked.
      min_swing_segment_s: 0.12
      min_body_move_s: 0.5
      # Body pitch the planner may use [rad] (nose up > 0) and its search step: the body is
      # a parallel manipulator (thesis 7.3.1) and pitching it is what lets the shoulders
      # follow the feet up a step taller than the legs' vertical reach. 0.35 rad = 20 deg.
      max_body_pitch_rad: 0.35
      pitch_step_rad: 0.05
      # Body translation search [m]: how far a single body move may go along x and z, the
      # sideways reach of the phase 3 shift (thesis 8.2, Fig. 8-13) and the search grid step.
      max_body_shift_x_m: 0.2
      max_body_shift_z_m: 0.2
      max_body_shift_y_m: 0.06
      search_step_m: 0.01
      # Sideways shift in phase 3 only for steps at or above this height [m] (thesis 8.2:
      # "when obstacle height was high (bigger than 3 h_t)"; h_t = 0.098 m).
      sideways_shift_min_height_m: 0.294
      # Validation sampling: every move is checked (IK of every stance leg within limits,
      # margin, terrain clearance) at this time step [s].
      check_step_s: 0.05
      # Highest joint-limit use allowed [rad]: solutions closer than this to a limit are
      # refused so the PD controller has room to correct.
      joint_limit_guard_rad: 0.02
      # Gap [m] between the front track tips' rollers and the riser when the whole-body
      # gait starts (thesis Fig. 8-3: "starts right in the front of the negotiating step").
      # Used by `cricket calibrate` to place the robot; the gait node uses the measured gap.
      start_gap_m: 0.01
      # Calibration (`cricket calibrate`) only. The robot spawns at the sim's step distance;
      # it first rolls in the home configuration at this belt speed [m/s] until its front
      # tip rollers are `start_gap_m` before the riser (slow, so it stops where asked), then
      # stands still this long [s] for the contacts to settle before the gait is planned
      # from the measured state.
      calibration_approach_speed_m_per_s: 0.1
      calibration_settle_s: 0.5
      # After the plan's last move the run goes on this long [s] with the last targets held
      # before "all four tracks on the step top" is checked (the PD loops settle).
      calibration_hold_s: 1.0
      # Give up a run after this much sim time [s] beyond the plan's duration.
      calibration_timeout_s: 60.0
