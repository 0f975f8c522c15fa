# Generator of urdf/cricket.urdf: the URDF is its output, byte for byte (the interop suite
# checks that). The URDF's comments carry every number's origin. Run: python3 scripts/gen_urdf.py > urdf/cricket.urdf
import math
PI = math.pi
def g(x):  # a mass or factor as comments show it
    return f'{x:.5g}'
def f(x):
    r = repr(float(x))
    return r
# --- geometry, thesis Table 7-1 (front left leg) ---
b2, b3, b4 = 0.102, 0.0185, 0.0285
a2, a3, a4 = 0.133, 0.185, 0.2196
ht = 0.098           # track height h_t = r_w = 0.098 m (thesis 5.2, Table 5-2; ch. 6 step range 0..0.392 = 4 h_t)
wt = 0.05            # track belt width (chosen)
belt = 0.01          # belt thickness (chosen) -> sprocket radius h_t/2 - belt
rs = ht/2 - belt
# body
BL, BW, BH = 0.50, 0.20, 0.12
SX, SY = 0.20, 0.10
# Masses: the split is the one chosen first (body 10, per leg shoulder 1.0, thigh 1.1, shank 1.1,
# distal 1.6, sprocket 0.2: 30 in all, legs 66.7 %), scaled so the robot weighs 22.334 kg, the
# mass of the thesis author's V-REP model of Cricket (AIM 2016, Fig. 2 label; legs over 60 %
# there too, and in thesis 7.2). See ../shared/notes/authors-papers.md.
M_TOTAL = 22.334
split = dict(body=10.0, sh=1.0, th=1.1, sk=1.1, di=1.6, sp=0.2)
scale = M_TOTAL / (split['body'] + 4 * (split['sh'] + split['th'] + split['sk'] + split['di'] + split['sp']))
BM = split['body'] * scale
m_sh, m_th, m_sk, m_di, m_sp = (split[k] * scale for k in ('sh', 'th', 'sk', 'di', 'sp'))
r_sh, l_sh = 0.025, 0.08      # shoulder flexion motor housing cylinder
th_w, th_t = 0.05, 0.04       # thigh / shank section: 0.05 (in-plane) x 0.04 (lateral)
# Joint ranges: home (thesis 7.2: the centre of every range) and the half-width about it [rad].
HOME = dict(abduction=0.0, flexion=-PI/4, knee=PI/4, ankle=-PI/2)
HALF = dict(abduction=PI/4, flexion=PI/2, knee=PI/2, ankle=PI/2)
def rng(j): return (HOME[j] - HALF[j], HOME[j] + HALF[j])
# motors (params/motors.yaml)
KT = 0.0302; UMAX = 24.0
motors = {
  'shoulder': dict(n=156.0, i=4.5),
  'knee': dict(n=156.0, i=4.5),
  'ankle': dict(n=156.0, i=4.5),
  'track': dict(n=26.0, i=8.0),
}
def eff(k): return motors[k]['n']*KT*motors[k]['i']
def vel(k): return UMAX/(motors[k]['n']*KT)

def box_I(m, x, y, z):
    return (m/12*(y*y+z*z), m/12*(x*x+z*z), m/12*(x*x+y*y))
def cyl_I(m, r, l):  # axis z
    t = m*(3*r*r+l*l)/12
    return (t, t, m*r*r/2)

out = []
w = out.append
w('<?xml version="1.0"?>')
w(f'''<!--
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
  The split is the one first chosen for a 30 kg robot, scaled by 22.334 / 30 = {g(scale)}:
  body 10 of 30, per leg shoulder 1.0 (flexion actuator, Maxon RE 40 + GP 42 C class, plus
  bracket), thigh 1.1, shank 1.1 (structure plus the knee / ankle actuators smeared along the
  segment), distal with track module 1.6 (frame, belt, track actuator), sprocket 0.2, so the
  legs are 66.7 %: body {g(BM)} kg, a leg {g(m_sh + m_th + m_sk + m_di + m_sp)} kg.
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
-->''')
w('<robot name="cricket">')
w('  <material name="body_grey"><color rgba="0.5 0.5 0.55 1"/></material>')
w('  <material name="leg_blue"><color rgba="0.2 0.35 0.7 1"/></material>')
w('  <material name="track_black"><color rgba="0.1 0.1 0.1 1"/></material>')
Ib = box_I(BM, BL, BW, BH)
w(f'''
  <!-- Body: uniform box {BL} x {BW} x {BH} m (chosen: shoulders at its corners), {g(BM)} kg (see
       MASSES in the header); origin at the box centre. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="{f(BM)}"/>
      <!-- box m/12 (y^2+z^2, x^2+z^2, x^2+y^2) -->
      <inertia ixx="{f(Ib[0])}" ixy="0" ixz="0" iyy="{f(Ib[1])}" iyz="0" izz="{f(Ib[2])}"/>
    </inertial>
    <visual>
      <geometry><box size="{f(BL)} {f(BW)} {f(BH)}"/></geometry>
      <material name="body_grey"/>
    </visual>
    <collision>
      <geometry><box size="{f(BL)} {f(BW)} {f(BH)}"/></geometry>
    </collision>
  </link>''')

legs = [('FL', 1, 1), ('FR', 1, -1), ('RL', -1, 1), ('RR', -1, -1)]
for name, fx, sy in legs:
    left = sy > 0
    front = fx > 0
    rpy = f"{f(PI)} {f(PI/2)} 0" if left else f"0 {f(PI/2)} 0"
    flip = (front != left)  # FR and RL: mirrored once -> axes 2..4 along -z
    ax = "0 0 -1" if flip else "0 0 1"
    # track axis: +y_body. In the distal frame at theta1=0, z4 = +y_body for FL/RL mount, -y_body for FR/RR
    tax = "0 0 1" if left else "0 0 -1"
    Ish = cyl_I(m_sh, r_sh, l_sh)
    Ith = box_I(m_th, a2, th_w, th_t)
    Isk = box_I(m_sk, a3, th_w, th_t)
    Idi = box_I(m_di, a4, ht, wt)
    Isp = cyl_I(m_sp, rs, wt)
    lim = lambda lo, hi, k: f'<limit lower="{f(lo)}" upper="{f(hi)}" effort="{f(eff(k))}" velocity="{f(vel(k))}"/>'
    w(f'''
  <!-- ===================== leg {name} ({'front' if front else 'rear'} {'left' if left else 'right'}) ===================== -->
  <!-- Abduction theta1: origin = body -> D-H frame 1, shoulder point at (+-{SX}, +-{SY}, 0) (body
       corners, side faces), rotation {'FL' if left else 'FR'} mount (see header). Axis z1. -->
  <joint name="{name}_shoulder_abduction" type="revolute">
    <origin xyz="{f(fx*SX)} {f(sy*SY)} 0" rpy="{rpy}"/>
    <parent link="base_link"/>
    <child link="{name}_shoulder"/>
    <axis xyz="0 0 1"/>
    {lim(*rng('abduction'), 'shoulder')}
  </joint>
  <!-- Shoulder (D-H link 1): flexion actuator housing, uniform cylinder r {r_sh} m, l {l_sh} m,
       {g(m_sh)} kg, coaxial with the flexion axis (-y here, = z2) and reaching {l_sh} m outboard. -->
  <link name="{name}_shoulder">
    <inertial>
      <origin xyz="0 {f(-l_sh/2)} 0" rpy="{f(PI/2)} 0 0"/>
      <mass value="{f(m_sh)}"/>
      <inertia ixx="{f(Ish[0])}" ixy="0" ixz="0" iyy="{f(Ish[1])}" iyz="0" izz="{f(Ish[2])}"/>
    </inertial>
    <visual>
      <origin xyz="0 {f(-l_sh/2)} 0" rpy="{f(PI/2)} 0 0"/>
      <geometry><cylinder radius="{f(r_sh)}" length="{f(l_sh)}"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Flexion theta2: D-H link 1 -> frame 2, xyz = (a1, 0, b1) = 0, rpy = (alpha1 = pi/2, 0, 0). -->
  <joint name="{name}_shoulder_flexion" type="revolute">
    <origin xyz="0 0 0" rpy="{f(PI/2)} 0 0"/>
    <parent link="{name}_shoulder"/>
    <child link="{name}_thigh"/>
    <axis xyz="{ax}"/>
    {lim(*rng('flexion'), 'shoulder')}
  </joint>
  <!-- Thigh (D-H link 2, "proximal"): from the flexion axis to the knee at (a2, 0, b2); uniform box
       a2 x {th_w} x {th_t} m, {g(m_th)} kg, centred halfway (a2/2, 0, b2/2). -->
  <link name="{name}_thigh">
    <inertial>
      <origin xyz="{f(a2/2)} 0 {f(b2/2)}" rpy="0 0 0"/>
      <mass value="{f(m_th)}"/>
      <inertia ixx="{f(Ith[0])}" ixy="0" ixz="0" iyy="{f(Ith[1])}" iyz="0" izz="{f(Ith[2])}"/>
    </inertial>
    <visual>
      <origin xyz="{f(a2/2)} 0 {f(b2/2)}" rpy="0 0 0"/>
      <geometry><box size="{f(a2)} {f(th_w)} {f(th_t)}"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Knee theta3: xyz = (a2, 0, b2) = (0.133, 0, 0.102), alpha2 = 0. -->
  <joint name="{name}_knee" type="revolute">
    <origin xyz="{f(a2)} 0 {f(b2)}" rpy="0 0 0"/>
    <parent link="{name}_thigh"/>
    <child link="{name}_shank"/>
    <axis xyz="{ax}"/>
    {lim(*rng('knee'), 'knee')}
  </joint>
  <!-- Shank (D-H link 3): knee to ankle at (a3, 0, b3); uniform box a3 x {th_w} x {th_t} m, {g(m_sk)} kg,
       centred (a3/2, 0, b3/2). -->
  <link name="{name}_shank">
    <inertial>
      <origin xyz="{f(a3/2)} 0 {f(b3/2)}" rpy="0 0 0"/>
      <mass value="{f(m_sk)}"/>
      <inertia ixx="{f(Isk[0])}" ixy="0" ixz="0" iyy="{f(Isk[1])}" iyz="0" izz="{f(Isk[2])}"/>
    </inertial>
    <visual>
      <origin xyz="{f(a3/2)} 0 {f(b3/2)}" rpy="0 0 0"/>
      <geometry><box size="{f(a3)} {f(th_w)} {f(th_t)}"/></geometry>
      <material name="leg_blue"/>
    </visual>
  </link>
  <!-- Ankle theta4: xyz = (a3, 0, b3) = (0.185, 0, 0.0185), alpha3 = 0. -->
  <joint name="{name}_ankle" type="revolute">
    <origin xyz="{f(a3)} 0 {f(b3)}" rpy="0 0 0"/>
    <parent link="{name}_shank"/>
    <child link="{name}_distal"/>
    <axis xyz="{ax}"/>
    {lim(*rng('ankle'), 'ankle')}
  </joint>
  <!-- Distal (D-H link 4) with the track module: {g(m_di)} kg as a uniform box a4 x h_t x {wt} m centred
       (a4/2, 0, b4) (the rounded ends are left out of the inertia). Collision = the track's
       stadium: box a4 x h_t x {wt} plus cylinders r = h_t/2 = {ht/2} at x = 0 and x = a4. -->
  <link name="{name}_distal">
    <inertial>
      <origin xyz="{f(a4/2)} 0 {f(b4)}" rpy="0 0 0"/>
      <mass value="{f(m_di)}"/>
      <inertia ixx="{f(Idi[0])}" ixy="0" ixz="0" iyy="{f(Idi[1])}" iyz="0" izz="{f(Idi[2])}"/>
    </inertial>
    <visual>
      <origin xyz="{f(a4/2)} 0 {f(b4)}" rpy="0 0 0"/>
      <geometry><box size="{f(a4)} {f(ht)} {f(wt)}"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 {f(b4)}" rpy="0 0 0"/>
      <geometry><cylinder radius="{f(ht/2)}" length="{f(wt)}"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="{f(a4)} 0 {f(b4)}" rpy="0 0 0"/>
      <geometry><cylinder radius="{f(ht/2)}" length="{f(wt)}"/></geometry>
      <material name="track_black"/>
    </visual>
    <collision name="{name}_track_belt">
      <origin xyz="{f(a4/2)} 0 {f(b4)}" rpy="0 0 0"/>
      <geometry><box size="{f(a4)} {f(ht)} {f(wt)}"/></geometry>
    </collision>
    <collision name="{name}_track_rear_end">
      <origin xyz="0 0 {f(b4)}" rpy="0 0 0"/>
      <geometry><cylinder radius="{f(ht/2)}" length="{f(wt)}"/></geometry>
    </collision>
    <collision name="{name}_track_tip_end">
      <origin xyz="{f(a4)} 0 {f(b4)}" rpy="0 0 0"/>
      <geometry><cylinder radius="{f(ht/2)}" length="{f(wt)}"/></geometry>
    </collision>
  </link>
  <!-- Track drive: continuous joint at D-H frame 5, xyz = (a4, 0, b4) = (0.2196, 0, 0.0285). -->
  <joint name="{name}_track" type="continuous">
    <origin xyz="{f(a4)} 0 {f(b4)}" rpy="0 0 0"/>
    <parent link="{name}_distal"/>
    <child link="{name}_sprocket"/>
    <axis xyz="{tax}"/>
    <limit effort="{f(eff('track'))}" velocity="{f(vel('track'))}"/>
  </joint>
  <!-- Sprocket: uniform cylinder r = h_t/2 - 0.01 m belt = {f(rs)} m, length {wt} m, {g(m_sp)} kg, on its axis. -->
  <link name="{name}_sprocket">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="{f(m_sp)}"/>
      <inertia ixx="{f(Isp[0])}" ixy="0" ixz="0" iyy="{f(Isp[1])}" iyz="0" izz="{f(Isp[2])}"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="{f(rs)}" length="{f(wt)}"/></geometry>
      <material name="body_grey"/>
    </visual>
  </link>''')
w('</robot>')
print("\n".join(out))
