# Named values of the Cricket robot that tools need besides urdf/cricket.urdf.
# Geometry, masses and limits live in the URDF; the numbers here that the URDF also contains
# are checked against it by tests (locomotion kinematics and model tests), so they cannot drift.
/**:
  ros__parameters:
    robot:
      # Track height h_t [m]: the height of the belt stadium around the distal segment.
      # Thesis Table 5-2: "r_w = 0.098 m based on Cricket's track design", and ch. 6 studies
      # steps of 0..0.392 m = 4 r_w, matching the h_t, 2 h_t, 3 h_t, 4 h_t case steps of
      # ch. 8/9: so h_t = 0.098 m. It is the height of the track collision shapes in the URDF.
      track_height_m: 0.098
      # D-H parameters of the front left leg, thesis Table 7-1 (the other legs are mirror
      # images, see the URDF header). Order: links 1..4 (abduction, flexion, knee, ankle).
      # b_i: joint offset along z_i [m]; a_i: link length along x_(i+1) [m]; alpha_i: link
      # twist [rad]. Transform of eq. 7.2: Rz(theta_i) Tz(b_i) Tx(a_i) Rx(alpha_i).
      dh:
        b_m: [0.0, 0.102, 0.0185, 0.0285]
        a_m: [0.0, 0.133, 0.185, 0.2196]
        alpha_rad: [1.5707963267948966, 0.0, 0.0, 0.0]
      # Home (rolling) configuration, thesis 7.2 / Fig. 7-5: every joint at the centre of its
      # URDF range [rad], the same for every leg (mirror-symmetric joints), order abduction,
      # flexion, knee, ankle: leg plane vertical, thigh 45 deg off vertical, shank vertical,
      # track at right angles to the shank and flat on the ground (theta4 = -pi/2, the
      # Appendix C case). Checked equal to the URDF range centres.
      home_pose_rad: [0.0, -0.7853981633974483, 0.7853981633974483, -1.5707963267948966]
      # Ankle angle of the theta4-fixed inverse kinematics case, Appendix C [rad].
      ik_fixed_ankle_rad: -1.5707963267948966
      # Track pitch theta2 + theta3 + theta4 of the theta1 = 0 inverse kinematics case when the
      # belt is parallel to the ground with the body level [rad] (D-H frame 1 has x1 pointing
      # down, so a horizontal track is at -pi/2 from it: pointing away from the body's centre
      # on every leg, as in the home pose).
      ik_level_track_pitch_rad: -1.5707963267948966
