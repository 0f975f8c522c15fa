<?xml version="1.0"?>
<!--
  Cricket: track-legged quadruped of J. Wang's thesis "Autonomous Locomotion Mode Transition of
  Ground Hybrid Robots" (University of Calgary). Standard URDF tags only (box, cylinder), no meshes.
  Units SI (m, kg, kg m^2, rad, N m, rad/s). Z up, base_link x forward, y left.

  KINEMATICS (thesis 7.3.1, Table 7-1, eq. 7.2): each leg follows the D-H table of the front left
  leg,  iT(i+1) = Rz(theta_i) Tz(b_i) Tx(a_i) Rx(alpha_i):
      link 1: b1 = 0       a1 = 0        alpha1 = pi/2   (shoulder abduction theta1)
      link 2: b2 = 0.102   a2 = 0.133    alpha2 = 0      (shoulder flexion theta2)
      link 3: b3 = 0.0185  a3 = 0.185    alpha3 = 0      (knee theta3)
      link 4: b4 = 0.0285  a4 = 0.2196   alpha4 = 0      (ankle theta4)
  URDF form: the link moved by joint i has the frame of D-H frame i rotated by theta_i about z_i,
  so joint i+1 has origin xyz = (a_i, 0, b_i), rpy = (alpha_i, 0, 0), axis z. Joint 1's origin is
  the fixed transform body -> D-H frame 1 (the shoulder point, z1 on the abduction axis).
  The track joint sits at D-H frame 5 (origin (a4, 0, b4) in the distal link): the sprocket
  link's origin is the leg tip whose position D-H forward kinematics (eq. 7.7) gives.

  MIRRORING. Front left (FL): z1 = -x_body (abduction axis along the body, pointing back),
  x1 = -z_body (down), y1 = -y_body, so z2 = z3 = z4 = +y_body and the offsets b2+b3+b4 point
  outward; mount rpy = (pi, pi/2, 0). FR: z1 = +x_body, x1 = -z_body, y1 = +y_body, rpy =
  (0, pi/2, 0). RL uses FL's rotation and RR uses FR's, at the mirrored shoulder points.
  A reflection reverses the sense of a rotation about an axis lying in the mirror plane, so FR
  and RL have their flexion, knee and ankle axes along -z (the D-H angle is minus the joint
  value there). Net effect: EQUAL JOINT VALUES GIVE MIRROR-SYMMETRIC POSES on all four legs
  (left-right and front-back), the limits and the home pose are the same numbers for every leg.
  Positive abduction moves the foot towards the body's mid-plane (adduction); positive flexion
  swings a front leg's foot backward and a rear leg's forward (mirror images).
  Track joints: axis along +y_body on every leg, so a positive track speed drives the robot
  forward (the belt under the sprocket moves backward) whichever side it is on.

  HOME POSE = centre of every joint range (thesis 7.2, Fig. 7-5), the rolling stance:
      abduction 0 (leg plane vertical), flexion -pi/4 (thigh 45 deg forward of vertical on the
      front legs, backward on the rear), knee +pi/4 (shank vertical), ankle -pi/2 (track at
      right angles to the shank: parallel to the ground, the theta4 = -pi/2 case of Appendix C;
      front tracks point forward from the ankle, rear tracks backward).
  In it the four track bottoms lie in one plane a2 cos(pi/4) + a3 + h_t/2 = 0.3281 m below the
  shoulders (body mid-height): the body box (0.12 m high) clears the ground by 0.268 m.
  Ranges (chosen, +-pi/4 abduction, +-pi/2 elsewhere about the home value): flexion
  [-3pi/4, pi/4] lets a front thigh point 45 deg above horizontal to put a track on a 4 h_t
  step; knee [-pi/4, 3pi/4]; ankle [-pi, 0].

  MASSES: 22.334 kg in all, the mass of the thesis author's V-REP model of Cricket (AIM 2016,
  Fig. 2; the thesis gives none, and says in 7.2 that the legs are over 60 % of the robot).
  The split is the one first chosen for a 30 kg robot, scaled by 22.334 / 30 = 0.74447:
  body 10 of 30, per leg shoulder 1.0 (flexion actuator, Maxon RE 40 + GP 42 C class, plus
  bracket), thigh 1.1, shank 1.1 (structure plus the knee / ankle actuators smeared along the
  segment), distal with track module 1.6 (frame, belt, track actuator), sprocket 0.2, so the
  legs are 66.7 %: body 7.4447 kg, a leg 3.7223 kg.
  Every inertia is the closed form of a uniform solid of the link's chosen shape, about its
  centre of mass: box m/12 (y^2+z^2, x^2+z^2, x^2+y^2), cylinder (axis z) m(3r^2+l^2)/12,
  m(3r^2+l^2)/12, m r^2/2. Both are positive and satisfy the triangle inequality.

  TRACK (thesis 1.2: a drivable track encircling the outermost segment): a stadium of height
  h_t = 0.098 m (= r_w of thesis Table 5-2 "based on Cricket's track design", so the case steps
  h_t..4 h_t span the thesis's 0..0.392 m) around the distal segment: one box a4 x h_t x 0.05
  plus one cylinder of radius h_t/2 at each end (ankle end and tip sprocket), all in the
  sprocket plane z = b4 of the distal link. 0.05 m belt width chosen. Overall 0.318 m long,
  close to the 0.32 m x 0.1 m track of the rig in platform-facts.md. These three collision
  shapes form the conveyor track of the simulator (belt direction = contact normal x z axis).

  LIMITS (effort, velocity) come from params/motors.yaml: effort = n K_t I_max, velocity =
  U_max / (n K_emf). Leg joints: RE 40 24 V (K_t = 0.0302 N m/A) on GP 42 C 156:1 limited to
  4.5 A: 21.2004 N m, 5.0942 rad/s. Track: same motor on 26:1 limited to 8 A: 6.2816 N m,
  30.5652 rad/s. A test checks these against params/motors.yaml.
-->
<robot name="cricket">
  <material name="body_grey"><color rgba="0.5 0.5 0.55 1"/></material>
  <material name="leg_blue"><color rgba="0.2 0.35 0.7 1"/></material>
  <material name="track_black"><color rgba="0.1 0.1 0.1 1"/></material>

  <!-- Body: uniform box 0.5 x 0.2 x 0.12 m (chosen: shoulders at its corners), 7.4447 kg (see
       MASSES in the header); origin at the box centre. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="7.4446666666666665"/>
      <!-- box m/12 (y^2+z^2, x^2+z^2, x^2+y^2) -->
      <inertia ixx="0.033749155555555556" ixy="0" ixz="0" iyy="0.16403082222222223" iyz="0" izz="0.1799127777777778"/>
    </inertial>
    <visual>
      <geometry><box size="0.5 0.2 0.12"/></geometry>
      <material name="body_grey"/>
    </visual>
    <collision>
      <geometry><box size="0.5 0.2 0.12"/></geometry>
    </collision>
  </link>

  <!-- ===================== leg FL (front left) ===================== -->
  <!-- Abduction theta1: origin = body -> D-H frame 1, shoulder point at (+-0.2, +-0.1, 0) (body
       corners, side faces), rotation FL mount (see header). Axis z1. -->
  <joint name="FL_shoulder_abduction" type="revolute">
    <origin xyz="0.2 0.1 0" rpy="3.141592653589793 1.5707963267948966 0"/>
    <parent link="base_link"/>
    <child link="FL_shoulder"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Shoulder (D-H link 1): flexion actuator housing, uniform cylinder r 0.025 m, l 0.08 m,
       0.74447 kg, coaxial with the flexion axis (-y here, = z2) and reaching 0.08 m outboard. -->
  <link name="FL_shoulder">
    <inertial>
      <origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.7444666666666666"/>
      <inertia ixx="0.0005133718055555556" ixy="0" ixz="0" iyy="0.0005133718055555556" iyz="0" izz="0.00023264583333333332"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.08"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Flexion theta2: D-H link 1 -> frame 2, xyz = (a1, 0, b1) = 0, rpy = (alpha1 = pi/2, 0, 0). -->
  <joint name="FL_shoulder_flexion" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="FL_shoulder"/>
    <child link="FL_thigh"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.356194490192345" upper="0.7853981633974483" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Thigh (D-H link 2, "proximal"): from the flexion axis to the knee at (a2, 0, b2); uniform box
       a2 x 0.05 x 0.04 m, 0.81891 kg, centred halfway (a2/2, 0, b2/2). -->
  <link name="FL_thigh">
    <inertial>
      <origin xyz="0.0665 0 0.051" rpy="0 0 0"/>
      <mass value="0.8189133333333334"/>
      <inertia ixx="0.0002797953888888889" ixy="0" ixz="0" iyy="0.001316334940555556" iyz="0" izz="0.001377753440555556"/>
    </inertial>
    <visual>
      <origin xyz="0.0665 0 0.051" rpy="0 0 0"/>
      <geometry><box size="0.133 0.05 0.04"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Knee theta3: xyz = (a2, 0, b2) = (0.133, 0, 0.102), alpha2 = 0. -->
  <joint name="FL_knee" type="revolute">
    <origin xyz="0.133 0 0.102" rpy="0 0 0"/>
    <parent link="FL_thigh"/>
    <child link="FL_shank"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="2.356194490192345" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Shank (D-H link 3): knee to ankle at (a3, 0, b3); uniform box a3 x 0.05 x 0.04 m, 0.81891 kg,
       centred (a3/2, 0, b3/2). -->
  <link name="FL_shank">
    <inertial>
      <origin xyz="0.0925 0 0.00925" rpy="0 0 0"/>
      <mass value="0.8189133333333334"/>
      <inertia ixx="0.0002797953888888889" ixy="0" ixz="0" iyy="0.0024447975138888888" iyz="0" izz="0.002506216013888889"/>
    </inertial>
    <visual>
      <origin xyz="0.0925 0 0.00925" rpy="0 0 0"/>
      <geometry><box size="0.185 0.05 0.04"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Ankle theta4: xyz = (a3, 0, b3) = (0.185, 0, 0.0185), alpha3 = 0. -->
  <joint name="FL_ankle" type="revolute">
    <origin xyz="0.185 0 0.0185" rpy="0 0 0"/>
    <parent link="FL_shank"/>
    <child link="FL_distal"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="0.0" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Distal (D-H link 4) with the track module: 1.1911 kg as a uniform box a4 x h_t x 0.05 m centred
       (a4/2, 0, b4) (the rounded ends are left out of the inertia). Collision = the track's
       stadium: box a4 x h_t x 0.05 plus cylinders r = h_t/2 = 0.049 at x = 0 and x = a4. -->
  <link name="FL_distal">
    <inertial>
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <mass value="1.1911466666666666"/>
      <inertia ixx="0.0012014699377777779" ixy="0" ixz="0" iyy="0.005034992841955555" iyz="0" izz="0.005740151668622222"/>
    </inertial>
    <visual>
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.2196 0.098 0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <collision name="FL_track_belt">
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.2196 0.098 0.05"/></geometry>
    </collision>
    <collision name="FL_track_rear_end">
      <origin xyz="0 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
    </collision>
    <collision name="FL_track_tip_end">
      <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- Track drive: continuous joint at D-H frame 5, xyz = (a4, 0, b4) = (0.2196, 0, 0.0285). -->
  <joint name="FL_track" type="continuous">
    <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
    <parent link="FL_distal"/>
    <child link="FL_sprocket"/>
    <axis xyz="0 0 1"/>
    <limit effort="6.2816" velocity="30.565461029037188"/>
  </joint>
  <!-- Sprocket: uniform cylinder r = h_t/2 - 0.01 m belt = 0.039 m, length 0.05 m, 0.14889 kg, on its axis. -->
  <link name="FL_sprocket">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.14889333333333332"/>
      <inertia ixx="8.763613444444444e-05" ixy="0" ixz="0" iyy="8.763613444444444e-05" iyz="0" izz="0.00011323337999999999"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.039" length="0.05"/></geometry>
      <material name="body_grey"/>
    </visual>
  </link>

  <!-- ===================== leg FR (front right) ===================== -->
  <!-- Abduction theta1: origin = body -> D-H frame 1, shoulder point at (+-0.2, +-0.1, 0) (body
       corners, side faces), rotation FR mount (see header). Axis z1. -->
  <joint name="FR_shoulder_abduction" type="revolute">
    <origin xyz="0.2 -0.1 0" rpy="0 1.5707963267948966 0"/>
    <parent link="base_link"/>
    <child link="FR_shoulder"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Shoulder (D-H link 1): flexion actuator housing, uniform cylinder r 0.025 m, l 0.08 m,
       0.74447 kg, coaxial with the flexion axis (-y here, = z2) and reaching 0.08 m outboard. -->
  <link name="FR_shoulder">
    <inertial>
      <origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.7444666666666666"/>
      <inertia ixx="0.0005133718055555556" ixy="0" ixz="0" iyy="0.0005133718055555556" iyz="0" izz="0.00023264583333333332"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.08"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Flexion theta2: D-H link 1 -> frame 2, xyz = (a1, 0, b1) = 0, rpy = (alpha1 = pi/2, 0, 0). -->
  <joint name="FR_shoulder_flexion" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="FR_shoulder"/>
    <child link="FR_thigh"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.356194490192345" upper="0.7853981633974483" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Thigh (D-H link 2, "proximal"): from the flexion axis to the knee at (a2, 0, b2); uniform box
       a2 x 0.05 x 0.04 m, 0.81891 kg, centred halfway (a2/2, 0, b2/2). -->
  <link name="FR_thigh">
    <inertial>
      <origin xyz="0.0665 0 0.051" rpy="0 0 0"/>
      <mass value="0.8189133333333334"/>
      <inertia ixx="0.0002797953888888889" ixy="0" ixz="0" iyy="0.001316334940555556" iyz="0" izz="0.001377753440555556"/>
    </inertial>
    <visual>
      <origin xyz="0.0665 0 0.051" rpy="0 0 0"/>
      <geometry><box size="0.133 0.05 0.04"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Knee theta3: xyz = (a2, 0, b2) = (0.133, 0, 0.102), alpha2 = 0. -->
  <joint name="FR_knee" type="revolute">
    <origin xyz="0.133 0 0.102" rpy="0 0 0"/>
    <parent link="FR_thigh"/>
    <child link="FR_shank"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.7853981633974483" upper="2.356194490192345" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Shank (D-H link 3): knee to ankle at (a3, 0, b3); uniform box a3 x 0.05 x 0.04 m, 0.81891 kg,
       centred (a3/2, 0, b3/2). -->
  <link name="FR_shank">
    <inertial>
      <origin xyz="0.0925 0 0.00925" rpy="0 0 0"/>
      <mass value="0.8189133333333334"/>
      <inertia ixx="0.0002797953888888889" ixy="0" ixz="0" iyy="0.0024447975138888888" iyz="0" izz="0.002506216013888889"/>
    </inertial>
    <visual>
      <origin xyz="0.0925 0 0.00925" rpy="0 0 0"/>
      <geometry><box size="0.185 0.05 0.04"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Ankle theta4: xyz = (a3, 0, b3) = (0.185, 0, 0.0185), alpha3 = 0. -->
  <joint name="FR_ankle" type="revolute">
    <origin xyz="0.185 0 0.0185" rpy="0 0 0"/>
    <parent link="FR_shank"/>
    <child link="FR_distal"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.141592653589793" upper="0.0" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Distal (D-H link 4) with the track module: 1.1911 kg as a uniform box a4 x h_t x 0.05 m centred
       (a4/2, 0, b4) (the rounded ends are left out of the inertia). Collision = the track's
       stadium: box a4 x h_t x 0.05 plus cylinders r = h_t/2 = 0.049 at x = 0 and x = a4. -->
  <link name="FR_distal">
    <inertial>
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <mass value="1.1911466666666666"/>
      <inertia ixx="0.0012014699377777779" ixy="0" ixz="0" iyy="0.005034992841955555" iyz="0" izz="0.005740151668622222"/>
    </inertial>
    <visual>
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.2196 0.098 0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <collision name="FR_track_belt">
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.2196 0.098 0.05"/></geometry>
    </collision>
    <collision name="FR_track_rear_end">
      <origin xyz="0 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
    </collision>
    <collision name="FR_track_tip_end">
      <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- Track drive: continuous joint at D-H frame 5, xyz = (a4, 0, b4) = (0.2196, 0, 0.0285). -->
  <joint name="FR_track" type="continuous">
    <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
    <parent link="FR_distal"/>
    <child link="FR_sprocket"/>
    <axis xyz="0 0 -1"/>
    <limit effort="6.2816" velocity="30.565461029037188"/>
  </joint>
  <!-- Sprocket: uniform cylinder r = h_t/2 - 0.01 m belt = 0.039 m, length 0.05 m, 0.14889 kg, on its axis. -->
  <link name="FR_sprocket">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.14889333333333332"/>
      <inertia ixx="8.763613444444444e-05" ixy="0" ixz="0" iyy="8.763613444444444e-05" iyz="0" izz="0.00011323337999999999"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.039" length="0.05"/></geometry>
      <material name="body_grey"/>
    </visual>
  </link>

  <!-- ===================== leg RL (rear left) ===================== -->
  <!-- Abduction theta1: origin = body -> D-H frame 1, shoulder point at (+-0.2, +-0.1, 0) (body
       corners, side faces), rotation FL mount (see header). Axis z1. -->
  <joint name="RL_shoulder_abduction" type="revolute">
    <origin xyz="-0.2 0.1 0" rpy="3.141592653589793 1.5707963267948966 0"/>
    <parent link="base_link"/>
    <child link="RL_shoulder"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Shoulder (D-H link 1): flexion actuator housing, uniform cylinder r 0.025 m, l 0.08 m,
       0.74447 kg, coaxial with the flexion axis (-y here, = z2) and reaching 0.08 m outboard. -->
  <link name="RL_shoulder">
    <inertial>
      <origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.7444666666666666"/>
      <inertia ixx="0.0005133718055555556" ixy="0" ixz="0" iyy="0.0005133718055555556" iyz="0" izz="0.00023264583333333332"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.08"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Flexion theta2: D-H link 1 -> frame 2, xyz = (a1, 0, b1) = 0, rpy = (alpha1 = pi/2, 0, 0). -->
  <joint name="RL_shoulder_flexion" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="RL_shoulder"/>
    <child link="RL_thigh"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.356194490192345" upper="0.7853981633974483" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Thigh (D-H link 2, "proximal"): from the flexion axis to the knee at (a2, 0, b2); uniform box
       a2 x 0.05 x 0.04 m, 0.81891 kg, centred halfway (a2/2, 0, b2/2). -->
  <link name="RL_thigh">
    <inertial>
      <origin xyz="0.0665 0 0.051" rpy="0 0 0"/>
      <mass value="0.8189133333333334"/>
      <inertia ixx="0.0002797953888888889" ixy="0" ixz="0" iyy="0.001316334940555556" iyz="0" izz="0.001377753440555556"/>
    </inertial>
    <visual>
      <origin xyz="0.0665 0 0.051" rpy="0 0 0"/>
      <geometry><box size="0.133 0.05 0.04"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Knee theta3: xyz = (a2, 0, b2) = (0.133, 0, 0.102), alpha2 = 0. -->
  <joint name="RL_knee" type="revolute">
    <origin xyz="0.133 0 0.102" rpy="0 0 0"/>
    <parent link="RL_thigh"/>
    <child link="RL_shank"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.7853981633974483" upper="2.356194490192345" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Shank (D-H link 3): knee to ankle at (a3, 0, b3); uniform box a3 x 0.05 x 0.04 m, 0.81891 kg,
       centred (a3/2, 0, b3/2). -->
  <link name="RL_shank">
    <inertial>
      <origin xyz="0.0925 0 0.00925" rpy="0 0 0"/>
      <mass value="0.8189133333333334"/>
      <inertia ixx="0.0002797953888888889" ixy="0" ixz="0" iyy="0.0024447975138888888" iyz="0" izz="0.002506216013888889"/>
    </inertial>
    <visual>
      <origin xyz="0.0925 0 0.00925" rpy="0 0 0"/>
      <geometry><box size="0.185 0.05 0.04"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Ankle theta4: xyz = (a3, 0, b3) = (0.185, 0, 0.0185), alpha3 = 0. -->
  <joint name="RL_ankle" type="revolute">
    <origin xyz="0.185 0 0.0185" rpy="0 0 0"/>
    <parent link="RL_shank"/>
    <child link="RL_distal"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.141592653589793" upper="0.0" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Distal (D-H link 4) with the track module: 1.1911 kg as a uniform box a4 x h_t x 0.05 m centred
       (a4/2, 0, b4) (the rounded ends are left out of the inertia). Collision = the track's
       stadium: box a4 x h_t x 0.05 plus cylinders r = h_t/2 = 0.049 at x = 0 and x = a4. -->
  <link name="RL_distal">
    <inertial>
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <mass value="1.1911466666666666"/>
      <inertia ixx="0.0012014699377777779" ixy="0" ixz="0" iyy="0.005034992841955555" iyz="0" izz="0.005740151668622222"/>
    </inertial>
    <visual>
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.2196 0.098 0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <collision name="RL_track_belt">
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.2196 0.098 0.05"/></geometry>
    </collision>
    <collision name="RL_track_rear_end">
      <origin xyz="0 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
    </collision>
    <collision name="RL_track_tip_end">
      <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- Track drive: continuous joint at D-H frame 5, xyz = (a4, 0, b4) = (0.2196, 0, 0.0285). -->
  <joint name="RL_track" type="continuous">
    <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
    <parent link="RL_distal"/>
    <child link="RL_sprocket"/>
    <axis xyz="0 0 1"/>
    <limit effort="6.2816" velocity="30.565461029037188"/>
  </joint>
  <!-- Sprocket: uniform cylinder r = h_t/2 - 0.01 m belt = 0.039 m, length 0.05 m, 0.14889 kg, on its axis. -->
  <link name="RL_sprocket">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.14889333333333332"/>
      <inertia ixx="8.763613444444444e-05" ixy="0" ixz="0" iyy="8.763613444444444e-05" iyz="0" izz="0.00011323337999999999"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.039" length="0.05"/></geometry>
      <material name="body_grey"/>
    </visual>
  </link>

  <!-- ===================== leg RR (rear right) ===================== -->
  <!-- Abduction theta1: origin = body -> D-H frame 1, shoulder point at (+-0.2, +-0.1, 0) (body
       corners, side faces), rotation FR mount (see header). Axis z1. -->
  <joint name="RR_shoulder_abduction" type="revolute">
    <origin xyz="-0.2 -0.1 0" rpy="0 1.5707963267948966 0"/>
    <parent link="base_link"/>
    <child link="RR_shoulder"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Shoulder (D-H link 1): flexion actuator housing, uniform cylinder r 0.025 m, l 0.08 m,
       0.74447 kg, coaxial with the flexion axis (-y here, = z2) and reaching 0.08 m outboard. -->
  <link name="RR_shoulder">
    <inertial>
      <origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.7444666666666666"/>
      <inertia ixx="0.0005133718055555556" ixy="0" ixz="0" iyy="0.0005133718055555556" iyz="0" izz="0.00023264583333333332"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.08"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Flexion theta2: D-H link 1 -> frame 2, xyz = (a1, 0, b1) = 0, rpy = (alpha1 = pi/2, 0, 0). -->
  <joint name="RR_shoulder_flexion" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="RR_shoulder"/>
    <child link="RR_thigh"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.356194490192345" upper="0.7853981633974483" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Thigh (D-H link 2, "proximal"): from the flexion axis to the knee at (a2, 0, b2); uniform box
       a2 x 0.05 x 0.04 m, 0.81891 kg, centred halfway (a2/2, 0, b2/2). -->
  <link name="RR_thigh">
    <inertial>
      <origin xyz="0.0665 0 0.051" rpy="0 0 0"/>
      <mass value="0.8189133333333334"/>
      <inertia ixx="0.0002797953888888889" ixy="0" ixz="0" iyy="0.001316334940555556" iyz="0" izz="0.001377753440555556"/>
    </inertial>
    <visual>
      <origin xyz="0.0665 0 0.051" rpy="0 0 0"/>
      <geometry><box size="0.133 0.05 0.04"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Knee theta3: xyz = (a2, 0, b2) = (0.133, 0, 0.102), alpha2 = 0. -->
  <joint name="RR_knee" type="revolute">
    <origin xyz="0.133 0 0.102" rpy="0 0 0"/>
    <parent link="RR_thigh"/>
    <child link="RR_shank"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="2.356194490192345" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Shank (D-H link 3): knee to ankle at (a3, 0, b3); uniform box a3 x 0.05 x 0.04 m, 0.81891 kg,
       centred (a3/2, 0, b3/2). -->
  <link name="RR_shank">
    <inertial>
      <origin xyz="0.0925 0 0.00925" rpy="0 0 0"/>
      <mass value="0.8189133333333334"/>
      <inertia ixx="0.0002797953888888889" ixy="0" ixz="0" iyy="0.0024447975138888888" iyz="0" izz="0.002506216013888889"/>
    </inertial>
    <visual>
      <origin xyz="0.0925 0 0.00925" rpy="0 0 0"/>
      <geometry><box size="0.185 0.05 0.04"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Ankle theta4: xyz = (a3, 0, b3) = (0.185, 0, 0.0185), alpha3 = 0. -->
  <joint name="RR_ankle" type="revolute">
    <origin xyz="0.185 0 0.0185" rpy="0 0 0"/>
    <parent link="RR_shank"/>
    <child link="RR_distal"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="0.0" effort="21.2004" velocity="5.094243504839532"/>
  </joint>
  <!-- Distal (D-H link 4) with the track module: 1.1911 kg as a uniform box a4 x h_t x 0.05 m centred
       (a4/2, 0, b4) (the rounded ends are left out of the inertia). Collision = the track's
       stadium: box a4 x h_t x 0.05 plus cylinders r = h_t/2 = 0.049 at x = 0 and x = a4. -->
  <link name="RR_distal">
    <inertial>
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <mass value="1.1911466666666666"/>
      <inertia ixx="0.0012014699377777779" ixy="0" ixz="0" iyy="0.005034992841955555" iyz="0" izz="0.005740151668622222"/>
    </inertial>
    <visual>
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.2196 0.098 0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
      <material name="track_black"/>
    </visual>
    <collision name="RR_track_belt">
      <origin xyz="0.1098 0 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.2196 0.098 0.05"/></geometry>
    </collision>
    <collision name="RR_track_rear_end">
      <origin xyz="0 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
    </collision>
    <collision name="RR_track_tip_end">
      <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- Track drive: continuous joint at D-H frame 5, xyz = (a4, 0, b4) = (0.2196, 0, 0.0285). -->
  <joint name="RR_track" type="continuous">
    <origin xyz="0.2196 0 0.0285" rpy="0 0 0"/>
    <parent link="RR_distal"/>
    <child link="RR_sprocket"/>
    <axis xyz="0 0 -1"/>
    <limit effort="6.2816" velocity="30.565461029037188"/>
  </joint>
  <!-- Sprocket: uniform cylinder r = h_t/2 - 0.01 m belt = 0.039 m, length 0.05 m, 0.14889 kg, on its axis. -->
  <link name="RR_sprocket">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.14889333333333332"/>
      <inertia ixx="8.763613444444444e-05" ixy="0" ixz="0" iyy="8.763613444444444e-05" iyz="0" izz="0.00011323337999999999"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.039" length="0.05"/></geometry>
      <material name="body_grey"/>
    </visual>
  </link>
</robot>
