# DC motors + gearboxes of Cricket, one section per motor kind, read as
# `locomotion::motor::MotorParams` (section `motor.<kind>`). All constants are motor-shaft
# constants; the gear ratio moves them to the joint side (locomotion/src/motor.rs).
#
# The thesis names no motor. The class chosen is a 24 V Maxon RE 40 (150 W, graphite brushes,
# order no. 148877) on a Maxon GP 42 C planetary gearbox: a common choice for 20-30 kg legged
# robots, and strong enough that a leg joint holds a stretched leg horizontal with margin:
# the flexion joint holding the whole stretched leg (thigh 0.819 kg, shank 0.819 kg, distal
# 1.191 kg, sprocket 0.149 kg of urdf/cricket.urdf) horizontally needs
#   g (0.819*0.0665 + 0.819*0.2255 + 1.191*0.4278 + 0.149*0.5376) = 8.13 N m,
# the leg kind below gives 21.2 N m at its current limit (x2.6). A test checks the figure
# against the URDF (test `urdf_limits_come_from_the_motors_and_hold_a_stretched_leg` in
# locomotion/src/kinematics/dh.rs).
#
# urdf/cricket.urdf repeats the derived limits (URDF needs them): effort = n K_t I_max,
# velocity = U_max / (n K_emf); a test checks they agree with this file.
/**:
  ros__parameters:
    motor:
      # Every leg joint: abduction, flexion, knee, ankle (params/sim.yaml maps joint kinds
      # to motor kinds). RE 40 148877 datasheet: terminal resistance 0.299 ohm, torque
      # constant 30.2 mN m/A, speed constant 317 rpm/V (K_emf = 60 / (2 pi 317) =
      # 0.0302 V s/rad), nominal voltage 24 V. Gearbox GP 42 C, 3 stages, 156:1 (its
      # intermittent output torque rating is 22.5 N m).
      leg:
        resistance_ohm: 0.299
        torque_constant_nm_per_a: 0.0302
        back_emf_v_s_per_rad: 0.0302
        gear_ratio: 156.0
        # Supply / driver output voltage: the motor's nominal 24 V.
        voltage_limit_v: 24.0
        # Driver current limit: 4.5 A (below the motor's 5.77 A nominal current, so it can
        # hold it indefinitely) gives 156 * 0.0302 * 4.5 = 21.2 N m, inside the gearbox's
        # 22.5 N m intermittent rating. No-load joint speed 24 / (156 * 0.0302) = 5.09 rad/s.
        current_limit_a: 4.5
      # Track drive (sprocket of radius 0.039 m, belt pitch line at h_t / 2 = 0.049 m).
      # Same RE 40 on a 2-stage GP 42 C 26:1: no-load sprocket speed 24 / (26 * 0.0302) =
      # 30.6 rad/s, about 1.5 m/s of belt; current limit 8 A (short-term above the nominal
      # 5.77 A, climbing is intermittent) gives 6.28 N m, 128 N of belt pull at 0.049 m, so
      # the four tracks (513 N) exceed the 0.87 friction limit of the 22.3 kg robot (191 N):
      # traction, not the motors, limits climbing (thesis 9.3).
      track:
        resistance_ohm: 0.299
        torque_constant_nm_per_a: 0.0302
        back_emf_v_s_per_rad: 0.0302
        gear_ratio: 26.0
        voltage_limit_v: 24.0
        current_limit_a: 8.0
