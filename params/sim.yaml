# Parameters of the Cricket simulator (crate cricket_nodes, module sim; node cricket_sim).
# Robot geometry and masses are in urdf/cricket.urdf, motor constants in params/motors.yaml,
# the track height h_t in params/robot.yaml; this file holds only what the sim adds.
cricket_sim:
  ros__parameters:
    sim:
      # Thesis 9.5: the simulations used a 2 ms step.
      time_step_s: 0.002
      # One solver substep: with more, rapier only lets the last substep's contact impulses be
      # read back, and the belt drive force and contact dissipation would be wrong
      # (platform-facts.md, "Track as a conveyor").
      solver_substeps: 1
      # Stabilization passes per substep: rapier's default, 1. Measured on the 60 s standstill
      # (nodes/tests/sim_physics.rs: peak-to-peak holding current over the last 10 s, 1 % of
      # the largest allowed), the legs as separate multibodies (leg_mount_mass_fraction):
      #   every roller contact kept, floor box: 1 pass 16 mA (2 %), 2 passes 3.3 mA (0.4 %),
      #     so 2 were used until the contacts below changed;
      #   covered roller contacts dropped, floor box: 1 pass 3.9 mA, 2 passes 6.8 mA;
      #   dropped, floor half-space (now): 1 pass 2.7 mA (0.34 %), 2 passes 13.8 mA (fails),
      #     3 passes 17.0 mA.
      # Where the contact forces are not unique (duplicate contacts; four tracks sharing the
      # lateral load) extra bias-free passes wander in that freedom instead of settling it.
      # Steps/s measured the same for 1 and 2 within the +-5 % of the bench.
      solver_stabilization_iterations: 1
      # Standard gravity [m/s^2]; also the g of the chapter 4/5 models (rolling.yaml,
      # walking.yaml) and of the gait planner's statics (locomotion::params::gravity_m_s2).
      gravity_m_s2: 9.81
      # Coulomb friction of the floor's contacts with the robot [-]. Thesis 7.4: track-terrain
      # friction tuned to 0.87 (a track stays still on a slope of atan(0.87)). Friction is the
      # terrain's: the terrain colliders carry it with rapier's Multiply rule and every robot
      # collider carries 1.0, so a track on the floor has exactly this value (issue 21;
      # `--floor-friction` / `--friction` of the CLI set it per run).
      floor_friction: 0.87
      # Rotor inertia of the Maxon RE 40 (148877, 24 V) named in urdf/cricket.urdf:
      # 142 g cm^2 (Maxon datasheet). Reflected through the gearbox as n^2 J: 0.35 kg m^2 on a
      # 156:1 leg joint (the multibody's armature), 0.0096 kg m^2 on a 26:1 track sprocket.
      rotor_inertia_kg_m2: 1.42e-5
      # Gap between the robot's lowest point and the floor at spawn [m]: it settles in the
      # first ~0.1 s (chosen: small enough not to bounce).
      spawn_clearance_m: 0.002
      # 0 = the robot is one multibody (6 + 16 dofs). > 0: each leg is a multibody of its own
      # (4 x 10 dofs; rapier's multibody cost is dense in the dofs), rooted at a mount body glued
      # to base_link by a fixed joint, each mount taking this share of base_link's mass and
      # inertia (same centre of mass; body + mounts = the URDF body). Chosen 0.1 (1 kg per
      # mount, the body keeps 6 kg). Measured (cricket sim bench, CPU time): 1.7x the steps/s of
      # one multibody; torque read-back, energy balance and standstill still pass (the glue
      # joint is the only approximation: a stiff constraint solved by the solver instead of
      # reduced coordinates).
      leg_mount_mass_fraction: 0.1
      # > 0: each track (URDF: a box between two end cylinders, r 0.049 m) becomes one convex
      # collider, the hull of those shapes, the end cylinders as polygons of this many sides
      # (chord error r (1 - cos(pi/n)); 32: 0.24 mm): one contact manifold per track and ground
      # instead of three. Measured with 32 on the one multibody: 19.0x real time flat (14.3x
      # without), no gain on the step, but the energy balance of nodes/tests/sim_physics.rs
      # missed by 4.2 % (the check allows 2 %; the tracks' Joule heat rose from 53 to 73 J),
      # so 0 keeps the URDF shapes.
      track_hull_segments: 0
      # A track's end rollers (cylinders of the box's height at its ends) touch the terrain
      # on their bottom tangent line exactly where the belt box's bottom face does, so on
      # flat ground every roller contact duplicates a box contact: 10 contact points a track
      # instead of 4 (three solver rows each, every row a solve against its leg's multibody
      # mass matrix). true: the contact hook (nodes/src/sim/belt.rs, BoxSpan) drops a roller's
      # contact whose point lies within the box's span along the track, or at most
      # covered_roller_tolerance_m beyond its end; the box's contact carries that point.
      # A roller on a step edge, or below the box corner of a tilted track, keeps its contacts.
      # Measured (cricket sim bench, this machine): 12.0k -> 14.9k steps/s flat, 12.2k ->
      # 14.5k on the step; the energy balance of nodes/tests/sim_physics.rs unchanged
      # (residual -0.127 % either way, Joule 52.6 -> 52.2 J). 0.001 m beyond the end: a roller
      # point that far out is on a track tilted by asin(0.001 / 0.049) = 1.2 deg, whose
      # lowest roller point is then r (1 - cos) = 10 um below the box corner (chosen: well
      # under the ~5 mm a track sinks in).
      drop_covered_roller_contacts: true
      covered_roller_tolerance_m: 0.001
      # Every leg joint has the range of urdf/cricket.urdf as a rapier joint limit. rapier
      # 0.36 builds that limit's solver row in every step (one solve against the leg's
      # multibody mass matrix, as for a contact row), but lets it push only in a step that
      # starts with the joint outside its range: inside, its impulse bounds are [0, 0]
      # (rapier3d unit_multibody_joint.rs, unit_joint_limit_constraint). true: the limit
      # is handed to the solver only in such a step, so 16 rows that cannot act are not
      # built; the motion is bit-for-bit the same (nodes/tests/sim_physics.rs).
      prune_idle_limit_rows: true
      # Which motor (section motor.<kind> of params/motors.yaml) drives each joint kind.
      motor_of_joint_kind:
        shoulder_abduction: leg
        shoulder_flexion: leg
        knee: leg
        ankle: leg
        track: track
      # Commands older than this (sim time) trip the watchdog: tracks stop, joints hold.
      # Chosen: 25 control periods, long enough for the first DDS messages (~100 ms,
      # platform-facts.md) and short enough to stop within ~5 cm at 0.1 m/s.
      watchdog_timeout_s: 0.5
      # Control period of the controllers; lockstep mode advances this much per answer.
      # Chosen 10 ms (100 Hz), the JointState rate measured in platform-facts.md.
      control_period_s: 0.01
      # The floor is the plane z = 0, unbounded (a half-space collider, nodes/src/sim/world.rs:
      # its contacts with the tracks are closed forms; measured, cricket sim bench: 15.0k ->
      # 16.7k steps/s flat against the 20 m x 6 m floor box it replaces, 14.5k -> 15.0k on
      # the step; the robot never left that box, so nothing else changes).
      step:
        # 0 = flat ground. The case studies use h_t .. 4 h_t (thesis 9.3, 9.5).
        height_m: 0.0
        # Gap from the robot's front-most point at spawn to the riser [m] (chosen).
        distance_m: 0.3
        # Step top length along x [m] (chosen: the whole robot fits on it).
        depth_m: 3.0
        # Step width across the path [m] (chosen: the width of the floor box it had before,
        # far wider than the robot, whose tracks run at y = +-0.25 m).
        width_m: 6.0
        # Coulomb friction of the step's contacts (riser, edge, top) with the robot [-]: the
        # thesis's 0.87 as for the floor (see floor_friction; `--step-friction`).
        friction: 0.87
      joint_control:
        # Leg joint PD gains (chosen). With the 0.35 kg m^2 reflected rotor inertia:
        # natural frequency sqrt(kp/J) = 53 rad/s, damping ratio kd / (2 sqrt(kp J)) = 1.1;
        # explicit-step margins dt^2 kp/J = 0.011, dt kd/J = 0.23 (both << 2). A 7 N m
        # gravity load deflects a joint 7 mrad.
        kp_nm_per_rad: 1000.0
        kd_nm_s_per_rad: 40.0
      events:
        # A track counts as "on the step top" when its lowest point is above the step
        # height minus this margin [m] (chosen: belt contact skin and settling).
        on_top_margin_m: 0.01
      study:
        # Rolling study (README table): belt speed of all tracks (chosen: the 0.25 m/s of the
        # climbing rig in platform-facts.md; the motors allow 1.5 m/s), the thesis's step
        # heights h_t, 2h_t, 3h_t (9.3, 9.5) and 4h_t (above what rolling climbed there), and
        # the sim time after which a run counts as failed (chosen: 8x the ~2.5 s a run-up
        # and climb take at that speed).
        speed_m_s: 0.25
        heights_in_track_heights: [1.0, 2.0, 3.0, 4.0]
        timeout_s: 20.0
        # Rolling holds the home configuration (thesis 7.2); a leg joint further than this
        # from home [rad] flags a climb as "legs left home", not a clean roll. A leg motor
        # within its current limit deflects its joint at most 21.2 N m / kp = 21 mrad under
        # the PD gains above; 0.05 rad (2.9 deg) is more than twice that, a joint that gave way.
        home_deviation_limit_rad: 0.05
    # What the node publishes for RViz and Foxglove beside the physics (issue 18; read by
    # nodes/src/bin/cricket_sim.rs, not part of the world).
    robot_state:
      # /tf at most this often on sim time [Hz], on control periods; 0 turns /tf off. 20 Hz is
      # robot_state_publisher's default publish_frequency. robot_description, /tf_static and
      # the markers are latched and always published.
      tf_publish_frequency_hz: 20.0
