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
      # thesis 8.1 S_SM) would fall below this is not executed. 0.01 m: twice the ~5 mm a
      # track sinks or a foot lags in the sim (the h_t run measured 0.014 m at worst against
      # a planned 0.0148 m). 0.02 m was tried first; with this URDF's leg reach the rear
      # lifts of phase 2 then found no body pose even at h_t.
      safety_margin_m: 0.01
      # Margin the body move before a lift aims for [m] (thesis 8.2: "the body is always
      # moved first ... to gain more stability margin"). The planner picks the smallest body
      # move reaching it and falls back to the largest margin above `safety_margin_m`.
      # 3 x the safety margin where the geometry allows it.
      target_margin_m: 0.03
      # Stride lengths [m] (thesis 8.2: the unit green (front) and blue (rear) arrows). The
      # sequence moves the front tips 1 + 2 phase-1 strides (1b, 1c), then phase 2 alternates
      # rear pairs (1 rear stride) and front pairs (2 front strides), repeating 2a-2e until the
      # rear tracks reach the riser (see locomotion/src/gait/climbing.rs). In phase 1 the rear
      # feet have not moved, so the body can follow the front feet only as far as the rear
      # legs stretch back; with this URDF the first touchdown (0.12 m forward) already uses
      # that up, so the phase-1 strides are nominal (5 mm): larger ones left no body pose for
      # the phase 2a rear lifts (searched: 0.04 and 0.02 m failed at h_t). Phase-2 strides:
      # 0.05 m front, 0.1 m rear; 0.12 / 0.2 m left no safe pose for the rear lifts of 2a.
      # A rear pair whose stride leaves no safe pose for one of its two lifts is planned
      # again at half the stride (climbing.rs): the second rear lift must keep the centre of
      # gravity ahead of the diagonal from the first rear track to the opposite front one,
      # and the first track's full stride moves that diagonal forward (2 h_t: the RR lift of
      # 2a, best margin 0.0096 m at 0.1 m; h_t never needs the half stride).
      front_stride_phase1_m: 0.005
      front_stride_m: 0.05
      rear_stride_m: 0.1
      # Phase 2 moves a front pair only while the front tips stay within the home pose's
      # front-to-rear tip spread (1.03 m) plus this [m] (signed: < 0 keeps the front tracks
      # closer). 0: a longer spread moves the diagonal the centre of gravity must stay ahead
      # of in phase 3 forward (0.15 m tried: the rear right lift's best margin fell from
      # -0.02 to -0.05 m); -0.1 to -0.4 m did not make the 2 h_t phase 3 plan either (the
      # rear swing paths fail) and lower the h_t margin (-0.3: 0.0101 m). The static scan of
      # the phase 3 lifts (climbing.rs `scan_phase_three`, no swing path) finds body poses
      # for both 2 h_t rear lifts with level, unrolled landings only with the front tracks
      # closer (-0.35: RR margin up to 0.06 m); at 0 only with ~0.7 rad abducted landings.
      # 2 h_t plans at 0 with the tilted rear steps (`rear_tilt_rad`) and the sideways shift.
      extra_spread_m: 0.0
      # Where a track first rests on the step top, past the riser [m]: front, the tip roller
      # axis; rear, the front (ankle) roller axis (a rear track points backward from its
      # ankle, so its back end may overhang the edge). The roller radius (h_t/2 = 0.049)
      # plus 6 / 11 mm so the roller is wholly on the top; the front value is as small as
      # that allows, since every millimetre of the first touchdown stretches the rear legs.
      # Rear 0.16 / 0.22 / 0.28 m (the whole track on the top at 0.28) were tried at 2 h_t
      # with level rear tracks on the ground: phase 3 fails there too (RR lift, or RL at 0.28
      # with the sideways excursion; also with the sideways body shift and the front tracks
      # 0.15 / 0.35 m closer). 0.06 plans at 2 h_t after the tilted steps (`rear_tilt_rad`).
      front_landing_past_riser_m: 0.055
      rear_landing_past_riser_m: 0.06
      # Sideways excursion of the phase 3 rear swings [m]: the tip rises and is carried
      # this much outward of its landing line, then comes back in over the target. Rolling
      # the leg outward about its abduction axis lifts the foot by about w sin(theta1)
      # (w = b2 + b3 + b4 = 0.149 m, the track plane's offset from that axis), so a foot
      # that would come closer to its shoulder than the folded knee allows (0.131 m at the
      # 135 deg knee limit) can pass beside it; the track still lands level and unrolled on
      # its line. 0 (off): at h_t it is not needed, and 0.03 / 0.06 m did not make the 2 h_t
      # phase 3 plan (its RR lift: no body pose with the margin lets the ankle roller rise
      # beside the riser and carry over the edge; 0.1 / 0.15 m with the sideways shift: no
      # pose for the RL lift); kept as the documented lever.
      rear_swing_outward_m: 0.0
      # Slope [rad] of the rear tracks' tilted step, phase 3 (climbing.rs `phase_three`): only
      # where the level rear lifts find no safe move (2 h_t and up; h_t never uses it). Each
      # rear track first steps towards the riser on its tip roller with its ankle end raised
      # by this slope, the ankle roller the swing clearance short of the riser, the ankle
      # then held while it stands; then the tracks lift onto the top and land level. A level
      # rear track on the ground keeps its tip a track length (0.22 m) behind the riser, and
      # at 2 h_t the body pose that gives the rear right lift its margin left that foot out
      # of reach (swing IK: tip 0.5 m behind the body centre); tilted by 1.0 rad the tip is
      # 0.1 m nearer. 2 h_t (with the sideways shift below): 0.7, 0.8 and 0.9 rad leave no
      # safe pose for the rear right lift, 1.0 plans (min margin 0.0115 m; in the sim 0.0111
      # m measured, all four tracks on the top), 1.1 rad: the rear left track comes within a
      # roller radius of the riser in its tilted step (a narrow window).
      rear_tilt_rad: 1.0
      # Swing clearance [m]: a swinging tip is lifted this much above the highest ground
      # under its start and end before it moves across (the tip roller must clear the step
      # edge with room for the PD lag).
      swing_clearance_m: 0.04
      # Clearance [m] kept between any leg or body point and the terrain (step top, riser,
      # ground) other than a standing foot's own contact. Phase 2 also stops the rear tracks'
      # ankle rollers this much short of the riser; the robot slides more than that on its
      # tracks over a walk (2 h_t after a long push: 7.6 mm by phase 3), which is why the rest
      # of a whole-body gait is re-planned from the measured state before phase 2's last rear
      # pair (locomotion/src/gait/walk.rs).
      terrain_clearance_m: 0.01
      # Largest joint acceleration of a swing [rad/s^2] and largest body acceleration of a
      # body move [m/s^2]: thesis 9.3, "the joint accelerations are held constant between
      # tests", so higher steps (longer moves) take longer. A rest-to-rest quintic over
      # distance D in time T peaks at 10 sqrt(3)/3 D / T^2. Chosen as fast as the sim's PD
      # joints follow with the margin kept (h_t: planned 0.0148 m, measured 0.014 m); the
      # gait has 77 moves at h_t (the thesis's has about 22), so it still takes 201 s, not
      # the authors' 36 s. 0.5 rad/s^2 and 0.02 m/s^2 (first try) gave 502 s.
      joint_acceleration_rad_per_s2: 3.0
      body_acceleration_m_per_s2: 0.2
      # Shortest swing piece (between two IK knots 4 cm apart) and body move [s], so small
      # moves are not jerked.
      min_swing_segment_s: 0.12
      min_body_move_s: 0.5
      # Body pitch the planner may use [rad] (nose up > 0) and its search step: the body is
      # a parallel manipulator (thesis 7.3.1) and pitching it is what lets the shoulders
      # follow the feet up a step taller than the legs' vertical reach. 0.35 rad = 20 deg.
      max_body_pitch_rad: 0.35
      pitch_step_rad: 0.05
      # Body translation search [m]: how far a single body move may go along x and z, the
      # sideways reach of the phase 3 shift (thesis 8.2, Fig. 8-13) and the search grid step.
      # A lift's body pose is searched on a grid of 2 x search_step_m around the current pose
      # first; only if no pose on it works, at search_step_m (the coarse grid is anchored at
      # the start pose: from the state measured after 33 s against the h_t riser, joints a
      # few mrad off home, no coarse pose served the phase 2a rear lift; a finer one did).
      max_body_shift_x_m: 0.2
      max_body_shift_z_m: 0.2
      max_body_shift_y_m: 0.06
      search_step_m: 0.01
      # Sideways shift in phase 3 only for steps at or above this height [m]. Thesis 8.2
      # says both "the body can't move forward the same length when negotiating step height
      # of 2h_t and 3h_t ... So in this case, the body moves sideways after stepping the rear
      # left leg" (the Phase 3 paragraph) and "bigger than 3h_t" (the summary); 0.19 m takes
      # the first: 2 h_t = 0.196 m and up (less 6 mm for a measured height). At 2 h_t the
      # phase 3 lifts plan only with it (without: the tilted steps' rear right lift finds no
      # safe pose); h_t (0.098 m) is below it, its plan unchanged. 0.294 (3 h_t) before.
      sideways_shift_min_height_m: 0.19
      # Validation sampling: every move is checked (IK of every stance leg within limits,
      # margin, terrain clearance) at this time step [s].
      check_step_s: 0.05
      # Highest joint-limit use allowed [rad]: solutions closer than this to a limit are
      # refused so the PD controller has room to correct.
      joint_limit_guard_rad: 0.02
      # Static joint torques (locomotion/src/gait/statics.rs): every validated sample's
      # holding torques (gravity only; contact forces of least joint-spring energy, tau =
      # -J^T F plus the links' weights) are computed and each segment records their largest
      # fraction of the leg motor's torque at its current limit (params/motors.yaml
      # motor.leg, 21.2 N m). Measured, not enforced: the h_t plan, which the sim walks,
      # needs 1.23 x that limit by this model (phase 2e), so a limit would refuse h_t.
      # Its gravity is the sim's (params/sim.yaml sim.gravity_m_s2).
      # Gap [m] between the front track tips' rollers and the riser when the whole-body
      # gait starts (thesis Fig. 8-3: "starts right in the front of the negotiating step").
      # Used by `cricket calibrate` to place the robot; the gait node uses the measured gap.
      # 0.01 m: as close as the approach stops (at 0.1 m/s it coasts a few mm); every mm of
      # gap is a mm more the first touchdown stretches the rear legs.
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
      # Give up the approach roll after this much sim time [s] (it takes ~3 s from the sim's
      # spawn point).
      calibration_timeout_s: 60.0
