# Climbing gaits of thesis chapter 8 (whole-body 8.2, rear-body 8.3), read by
# `locomotion::gait::GaitParams` (section `gait`) for every node that plans a gait (the gait
# node, `cricket calibrate`). The thesis gives the gait's structure (phases 1a-c, 2a-e, 3,
# strides counted in units of a front and a rear stride, body first, static stability) but no
# numbers; each number below says why it was chosen, and docs/gait-tuning.md tells what was
# tried on the way. Lengths [m], angles [rad], times [s].
/**:
  ros__parameters:
    gait:
      # Safety margin [m]: a planned move whose static stability margin (thesis 8.1 S_SM)
      # would fall below this is not executed. Twice the ~5 mm a track sinks or a foot lags
      # in the sim.
      safety_margin_m: 0.01
      # Margin the body move before a lift aims for [m] (thesis 8.2: the body moves first
      # "to gain more stability margin"); 3 x the safety margin where the geometry allows.
      target_margin_m: 0.03
      # Stride lengths [m] (thesis 8.2: the unit front and rear arrows). In phase 1 the rear
      # feet stay put and the first touchdown already stretches the rear legs, so the
      # phase-1 strides are nominal; the phase-2 rear stride is the largest that plans and
      # walks h_t and 2 h_t through the node graph, from the state the robot is in after
      # pushing at the riser (docs/gait-tuning.md, "Strides"). A rear pair with no safe pose
      # for its second lift is planned again at half the stride (climbing.rs).
      front_stride_phase1_m: 0.005
      front_stride_m: 0.05
      rear_stride_m: 0.1
      # Phase 2 moves a front pair only while the front-to-rear tip spread stays within the
      # home pose's (1.03 m) plus this [m]: a longer spread moves forward the diagonal the
      # centre of gravity must stay ahead of in phase 3.
      extra_spread_m: 0.0
      # Where a track first rests on the step top, past the riser [m] (front: the tip roller
      # axis; rear: the ankle roller axis): the roller radius (0.049) plus 6 / 11 mm, so the
      # roller is wholly on the top and the first touchdown stretches the rear legs least.
      front_landing_past_riser_m: 0.055
      rear_landing_past_riser_m: 0.06
      # Sideways excursion of the phase 3 rear swings [m], the tip carried outward of its
      # landing line and back (lets a foot pass beside the folded knee). 0: off; kept as a
      # lever, no height needs it with the tilted rear steps below.
      rear_swing_outward_m: 0.0
      # Slope [rad] of the rear tracks' tilted step in phase 3, used only where the level rear
      # lifts find no safe move (1.5 h_t and up): the track steps to the riser on its tip roller
      # with its ankle end raised, which brings the tip 0.1 m nearer the body than a level
      # track, then lifts onto the top and lands level.
      rear_tilt_rad: 1.0
      # Front tracks on end [-], 0: off. Above 0, after phase 1 each front track steps forward
      # on the top until its ankle roller is front_landing_past_riser_m past the riser, then
      # stands on that roller with its tip end raised by this share of the track length (the
      # AIM 2016 pictures' tracks on end): its contact a track length nearer the rear, so
      # phase 2 takes rear pairs of rear_stride_front_on_end_m (the largest that plans) and
      # no front moves; the front tracks are laid level again before phase 3. Used where it
      # plans (h_t, 1.25 h_t), the level-track sequence elsewhere. 0.4 is the value with the
      # largest planned minimum margin at both (its plans and walks: docs/gait-tuning.md,
      # "Front tracks standing on their ankle rollers"). 0 turns it off.
      front_tip_rise: 0.4
      rear_stride_front_on_end_m: 0.2
      # Highest step the front-on-end sequence is tried at [m]. It plans h_t and 1.25 h_t and
      # is refused in phase 3 at every quarter step from 1.5 h_t to 4 h_t, where the refusal
      # only costs planning time (at 2 h_t past issue 16's 2 s a cycle; measured in
      # docs/gait-tuning.md, "Front tracks standing on their ankle rollers"). Chosen: between 1.25 h_t (0.1225 m), the highest
      # quarter step it plans, and 1.375 h_t (0.13475 m), halfway to 1.5 h_t, the lowest it is
      # refused at. 0: never tried.
      front_on_end_max_height_m: 0.13
      # Swing clearance [m]: a swinging tip is lifted this much above the highest ground
      # under its start and end before it moves across (the tip roller must clear the step
      # edge with room for the PD lag).
      swing_clearance_m: 0.04
      # Clearance [m] kept between any leg or body point and the terrain other than a
      # standing foot's own contact; phase 2 also stops the rear ankle rollers this much short
      # of the riser. The robot slides more than this on its tracks over a walk, which is why
      # the rest of the level-track sequence is re-planned from the measured state
      # (gait/walk.rs; the front-on-end sequence is walked as planned).
      terrain_clearance_m: 0.01
      # Largest joint acceleration of a swing [rad/s^2] (anywhere along it: one time law along
      # each straight leg of its path, gait/swing.rs) and body acceleration of a body move [m/s^2]:
      # thesis 9.3 holds the joint accelerations constant between tests, so higher steps take
      # longer. The gait is planned quasi-statically (S_SM, thesis 8.1), and the robot's
      # inertia moves the zero-moment point off the centre of gravity (gait/zmp.rs): these are
      # the largest values (0.5 rad/s^2 and 0.1 m/s^2 apart) whose shift stays within the
      # safety margin at every height that plans, so the static check keeps the dynamic point
      # inside the support (the shifts measured: docs/gait-tuning.md, "Accelerations").
      joint_acceleration_rad_per_s2: 6.0
      body_acceleration_m_per_s2: 0.2
      # Shortest body move [s], so small moves are not jerked.
      min_body_move_s: 0.5
      # Body pitch the planner may use [rad] (nose up > 0) and its search step: the body is
      # a parallel manipulator (thesis 7.3.1) and pitching it is what lets the shoulders
      # follow the feet up a step taller than the legs' vertical reach. 0.35 rad = 20 deg.
      max_body_pitch_rad: 0.35
      pitch_step_rad: 0.05
      # Body translation search [m]: how far one body move may go along x and z, the sideways
      # reach of the phase 3 shift (thesis 8.2, Fig. 8-13), and the grid step. A lift's pose
      # is searched on a grid of 2 x search_step_m first, then at search_step_m: a measured
      # start a few mrad off home can need the finer grid.
      max_body_shift_x_m: 0.2
      max_body_shift_z_m: 0.2
      max_body_shift_y_m: 0.06
      search_step_m: 0.01
      # Sideways shift in phase 3 only for steps at or above this height [m]: thesis 8.2's
      # Phase 3 paragraph has the body move sideways at 2 h_t and 3 h_t (0.196 m, less 6 mm
      # for a measured height).
      sideways_shift_min_height_m: 0.19
      # Validation sampling: every move is checked (IK of every stance leg within limits,
      # margin, terrain clearance) at this time step [s].
      check_step_s: 0.05
      # Threads the body-pose search runs on: the 2 cores of the machines this runs on (the
      # gait node plans while the lockstep graph waits for it). The plan does not depend on it.
      planning_threads: 2
      # Highest joint-limit use allowed [rad]: solutions closer than this to a limit are
      # refused so the PD controller has room to correct.
      joint_limit_guard_rad: 0.02
      # Static joint torques (gait/statics.rs) are computed for every validated sample and
      # recorded, not enforced: the model misses belt loads on the step edge and has asked
      # more than the limit of a plan the sim walked (docs/gait-tuning.md, "Static torques").
      # Its gravity is the sim's (params/sim.yaml sim.gravity_m_s2).
      # Gap [m] between the front track tips' rollers and the riser when the whole-body gait
      # starts (thesis Fig. 8-3: "right in the front of the negotiating step"). `cricket
      # calibrate` places the robot so; the gait node uses the measured gap. As close as the
      # approach stops: every mm of gap stretches the rear legs a mm more at the first
      # touchdown.
      start_gap_m: 0.01
      # Calibration (`cricket calibrate`) only: the robot rolls in the home configuration at
      # this belt speed [m/s] until its front tip rollers are `start_gap_m` before the riser
      # (slow, so it stops where asked), then stands this long [s] for the contacts to settle
      # before the gait is planned from the measured state.
      calibration_approach_speed_m_per_s: 0.1
      calibration_settle_s: 0.5
      # After the plan's last move the run goes on this long [s] with the last targets held
      # before "all four tracks on the step top" is checked (the PD loops settle).
      calibration_hold_s: 1.0
      # Give up the approach roll after this much sim time [s] (it takes ~3 s from the sim's
      # spawn point).
      calibration_timeout_s: 60.0
      # `cricket calibrate` warns when a leg motor sat at its current limit for more than this
      # share of a walk [-]: issue 16 item 5's bound on a gait that leans on a saturated motor.
      calibration_leg_saturation_warn_share: 0.02
