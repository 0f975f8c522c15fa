"""Issue 18: what robot_state_publisher and a world publisher would give a ROS graph (rviz),
published by the sim itself, as real rclpy (Jazzy) sees it, checked against independent
tools rather than against the Rust code:

- `/robot_description` (std_msgs/String, reliable + transient local): urdfdom's `check_urdf`
  and Pinocchio's parser read it, with the links and joints (names, types) of
  urdf/cricket.urdf; it is that file's text.
- `/tf_static` (tf2_msgs/TFMessage, latched): received by a late subscriber; only fixed joints
  of the URDF (it has none today, so the list may be empty).
- `/tf` (reliable, volatile): every message one transform per movable joint (parent link ->
  child link, origin * rotation(axis, q)) and `odom -> base_link` (the /odom pose), stamped
  with its period's /joint_states and /odom stamp, on the first period of each interval of
  `robot_state.tf_publish_frequency_hz` (params/sim.yaml). With the sim driving its tracks and moving
  its legs, the /tf chain odom -> ... -> every link equals Pinocchio's forward kinematics
  (floating base from /odom, joints from /joint_states by name) to 1e-6 m and 1e-6 rad.
  The same per-stamp check on a real negotiation: 40 random instants (fixed seed) of the
  recorded h_t case study bags/ht/ht_0.mcap that have a /tf, a /joint_states and an /odom.
- every frame id is one tf2 takes (BufferCore::setTransform / validateFrameId: non-empty, no
  leading '/', not its own parent), in [A-Za-z0-9_/].
- `world_markers` (visualization_msgs/MarkerArray, latched): the step as a CUBE in `odom`,
  where /step_description says it is.
- one type per topic on the live graph of the four nodes (sim, energy monitor, gait and
  transition nodes), except the one known quirk on /clock (see `test_one_type_per_topic`).

visualization_msgs is a pip Jazzy wheel (scripts/requirements-jazzy.txt); tf2_msgs is not among
them: scripts/jazzy-setup builds it with colcon from its verbatim Jazzy definition in
msgs/std/tf2_msgs. Nothing here is skipped: a sim without these topics fails with a timeout
naming the topic.
"""
import math
import random
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import yaml
from cricket_msgs.msg import LocomotionMode, StepDescription
from geometry_msgs.msg import Twist
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from nav_msgs.msg import Odometry
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
from visualization_msgs.msg import Marker, MarkerArray

from conftest import REPO
from pin_util import pin_q

BIN = "cricket_sim"
URDF_PATH = REPO / "urdf" / "cricket.urdf"
ODOM = "odom"
LEGS = ("FL", "FR", "RL", "RR")
LEG_JOINTS = ("shoulder_abduction", "shoulder_flexion", "knee", "ankle")
# The tolerances of /tf against Pinocchio: translation [m], rotation angle [rad].
POS_TOL = 1e-6
ROT_TOL = 1e-6
# tf2's own check of a quaternion's norm (buffer_core.cpp, QUATERNION_NORMALIZATION_TOLERANCE).
TF2_QUATERNION_TOL = 10e-3
# A frame id as tf2 takes it: non-empty, no leading '/'; ASCII letters, digits, '_' and '/'.
FRAME_ID = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_/]*$")
START_TIMEOUT = 20.0
# How long the driven sim is recorded [s, wall] (the sim runs in real time: ~300 periods).
RECORD_S = 3.0
# Belt speed while recording [m/s] and the leg joints' motion about home: amplitude [rad] and
# frequency [Hz] of a sine per joint (chosen: the body drives, tilts a little, every joint
# moves, nothing nears a joint limit).
DRIVE_SPEED = 0.2
WAVE = {"shoulder_abduction": (0.1, 0.5), "shoulder_flexion": (0.15, 0.4), "knee": (0.2, 0.7), "ankle": (0.15, 0.6)}
COMMAND_HZ = 20.0
# A real negotiation: the recorded h_t case study (decimated to 2 Hz by stamp: a /tf,
# /joint_states and /odom of the same control period every 0.5 s of sim time), and how many of
# the instants present in all three are checked, drawn with random.Random(BAG_SEED).
HT_BAG = REPO / "bags" / "ht" / "ht_0.mcap"
BAG_SAMPLES = 40
BAG_SEED = 18

LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
STREAM = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)

HOME = yaml.safe_load((REPO / "params" / "robot.yaml").read_text())["/**"]["ros__parameters"]["robot"]["home_pose_rad"]


# ---------------------------------------------------------------- the URDF, two readers

def sim_params():
    """The sim node's parameters of params/sim.yaml."""
    return yaml.safe_load((REPO / "params" / "sim.yaml").read_text())["cricket_sim"]["ros__parameters"]


def urdf_structure(text):
    """A URDF text read as plain XML: (robot name, {link}, {joint: (type, parent, child)})."""
    root = ET.fromstring(text)
    assert root.tag == "robot", f"root element <{root.tag}>, not <robot>"
    links = {link.get("name") for link in root.findall("link")}
    joints = {j.get("name"): (j.get("type"), j.find("parent").get("link"), j.find("child").get("link"))
              for j in root.findall("joint")}
    return root.get("name"), links, joints


def pin_joint_kind(jm):
    """The URDF joint type of a Pinocchio joint model: unbounded revolute (cos, sin in q) is
    continuous, other revolute is revolute, prismatic is prismatic."""
    short = jm.shortname()
    if "RUB" in short or "RevoluteUnbounded" in short:
        return "continuous"
    if short.startswith(("JointModelR", "JointModelRevolute")):
        return "revolute"
    if short.startswith(("JointModelP", "JointModelPrismatic")):
        return "prismatic"
    return short


def pinocchio_structure(text):
    """The same URDF text as Pinocchio reads it (its urdfdom-based parser, floating base):
    (robot name, {link: its body frame}, {joint: type}), fixed joints being Pinocchio frames."""
    model = pin.buildModelFromXML(text, pin.JointModelFreeFlyer())
    links = {f.name for f in model.frames if f.type == pin.FrameType.BODY}
    joints = {model.names[i]: pin_joint_kind(model.joints[i]) for i in range(2, model.njoints)}
    joints.update({f.name: "fixed" for f in model.frames if f.type == pin.FrameType.FIXED_JOINT and f.name != "universe"})
    return model.name, links, joints


def check_urdf(text, tmp_path):
    """urdfdom's check_urdf (from the cmeel-urdfdom wheel Pinocchio depends on) on the text."""
    exe = Path(sys.executable).parent / "check_urdf"
    assert exe.exists(), f"{exe} missing: it comes with the cmeel-urdfdom wheel (a dependency of pin)"
    path = tmp_path / "robot_description.urdf"
    path.write_text(text)
    r = subprocess.run([str(exe), str(path)], capture_output=True, text=True, timeout=30)
    assert r.returncode == 0 and "Successfully Parsed XML" in r.stdout, r.stdout + r.stderr
    return r.stdout


def assert_same_robot(text, reference_text):
    """`text` describes the robot of `reference_text`: same links, same joints with the same
    types, parents and children (XML), and Pinocchio reads the same links and joint types."""
    name, links, joints = urdf_structure(text)
    ref_name, ref_links, ref_joints = urdf_structure(reference_text)
    assert name == ref_name, (name, ref_name)
    assert links == ref_links, f"links differ: {sorted(links ^ ref_links)}"
    assert set(joints) == set(ref_joints), f"joints differ: {sorted(set(joints) ^ set(ref_joints))}"
    for j, spec in ref_joints.items():
        assert joints[j] == spec, f"joint {j}: (type, parent, child) {joints[j]} != {spec}"
    pname, plinks, pjoints = pinocchio_structure(text)
    assert pname == ref_name
    assert plinks == ref_links, f"Pinocchio's links differ: {sorted(plinks ^ ref_links)}"
    assert pjoints == {j: spec[0] for j, spec in ref_joints.items()}, f"Pinocchio's joint types {pjoints}"


class Kinematics:
    """The URDF's joints as transforms (numpy, from the XML): T_parent_child(q) = origin
    (xyz, rpy) * rotation(axis, q) for revolute and continuous joints."""

    def __init__(self, text):
        root = ET.fromstring(text)
        self.joints = {}
        for j in root.findall("joint"):
            o = j.find("origin")
            xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
            rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
            a = j.find("axis")
            axis = np.array([float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()])
            origin = np.eye(4)
            origin[:3, :3] = rpy_matrix(*rpy)
            origin[:3, 3] = xyz
            lim = j.find("limit")
            limits = (float(lim.get("lower")), float(lim.get("upper"))) if lim is not None and lim.get("lower") else None
            self.joints[j.get("name")] = dict(type=j.get("type"), parent=j.find("parent").get("link"),
                                              child=j.find("child").get("link"), origin=origin,
                                              axis=axis / np.linalg.norm(axis), limits=limits)
        self.links = {link.get("name") for link in root.findall("link")}
        children = {j["child"] for j in self.joints.values()}
        roots = self.links - children
        assert len(roots) == 1, roots
        self.root = roots.pop()

    def movable(self):
        return {n: j for n, j in self.joints.items() if j["type"] in ("revolute", "continuous", "prismatic")}

    def fixed(self):
        return {n: j for n, j in self.joints.items() if j["type"] == "fixed"}

    def transform(self, name, q):
        j = self.joints[name]
        motion = np.eye(4)
        if j["type"] == "prismatic":
            motion[:3, 3] = q * j["axis"]
        else:
            motion[:3, :3] = axis_angle_matrix(j["axis"], q)
        return j["origin"] @ motion


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def axis_angle_matrix(axis, q):
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(q) * k + (1 - math.cos(q)) * (k @ k)


def quaternion_matrix(x, y, z, w):
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def rigid_matrix(p, q):
    """A translation (x, y, z fields) and a quaternion (x, y, z, w fields) as a 4x4 matrix."""
    m = np.eye(4)
    m[:3, :3] = quaternion_matrix(q.x, q.y, q.z, q.w)
    m[:3, 3] = [p.x, p.y, p.z]
    return m


def transform_matrix(t):
    """geometry_msgs/Transform as a 4x4 matrix."""
    return rigid_matrix(t.translation, t.rotation)


def pose_matrix(p):
    """geometry_msgs/Pose as a 4x4 matrix."""
    return rigid_matrix(p.position, p.orientation)


def rotation_angle(a, b):
    """Angle of the rotation between two rotation matrices [rad], accurate near 0."""
    d = a.T @ b
    s = 0.5 * np.linalg.norm([d[2, 1] - d[1, 2], d[0, 2] - d[2, 0], d[1, 0] - d[0, 1]])
    c = 0.5 * (np.trace(d) - 1.0)
    return math.atan2(s, c)


def errors(a, b):
    """(translation error [m], rotation error [rad]) between two 4x4 transforms."""
    return float(np.linalg.norm(a[:3, 3] - b[:3, 3])), rotation_angle(a[:3, :3], b[:3, :3])


def stamp_ns(t):
    return t.sec * 1_000_000_000 + t.nanosec


# ---------------------------------------------------------------- the running sim

def wait(ros, node, cond, what, timeout=START_TIMEOUT):
    """spin_until with the sim's output in the failure."""
    try:
        ros.spin_until(cond, timeout=timeout, what=what)
    except AssertionError as e:
        raise AssertionError(f"{e}\nsim output:\n{node.output()}") from None


def latched(ros, node, msg_type, topic, what):
    """The message a late transient-local subscriber gets on `topic` (the sim published it once,
    at start-up, well before)."""
    wait(ros, node, lambda: topic in dict(ros.node.get_topic_names_and_types()),
         f"the sim's {topic} ({what}) to appear in the graph")
    ros.spin_for(1.0)
    got = []
    ros.node.create_subscription(msg_type, topic, got.append, LATCHED)
    wait(ros, node, lambda: got, f"the latched {topic} ({what}) on a late transient-local subscription", timeout=10)
    info = ros.node.get_publishers_info_by_topic(topic)
    assert [i.qos_profile.durability for i in info] == [DurabilityPolicy.TRANSIENT_LOCAL], topic
    assert [i.qos_profile.reliability for i in info] == [ReliabilityPolicy.RELIABLE], topic
    return got[0]


class Recorder:
    """Records /tf, /joint_states and /odom, and drives the sim: belt speed DRIVE_SPEED on
    cmd_vel, every leg joint a sine about home on joint_targets (both at COMMAND_HZ, well
    inside the sim's command watchdog)."""

    def __init__(self, ros, sim, kin):
        n = ros.node
        self.ros, self.sim, self.kin = ros, sim, kin
        self.tf, self.js, self.odom = [], [], []
        n.create_subscription(TFMessage, "/tf", self.tf.append, STREAM)
        n.create_subscription(JointState, "/joint_states", self.js.append, STREAM)
        n.create_subscription(Odometry, "/odom", self.odom.append, STREAM)
        self.cmd = n.create_publisher(Twist, "/cmd_vel", 10)
        self.targets = n.create_publisher(JointTrajectory, "/joint_targets", 10)
        self.driving = False
        self.t0 = None
        n.create_timer(1.0 / COMMAND_HZ, self._command)

    def _command(self):
        if not self.driving:
            return
        now = self.ros.node.get_clock().now().nanoseconds * 1e-9
        self.t0 = now if self.t0 is None else self.t0
        t = now - self.t0
        names, positions = [], []
        for k, leg in enumerate(LEGS):
            for i, j in enumerate(LEG_JOINTS):
                amp, hz = WAVE[j]
                name = f"{leg}_{j}"
                q = HOME[i] + amp * math.sin(2 * math.pi * hz * t + 0.9 * k)
                lo, hi = self.kin.joints[name]["limits"]
                names.append(name)
                positions.append(float(min(max(q, lo + 0.05), hi - 0.05)))
        self.targets.publish(JointTrajectory(joint_names=names, points=[JointTrajectoryPoint(positions=positions)]))
        c = Twist()
        c.linear.x = DRIVE_SPEED
        self.cmd.publish(c)

    def record(self, seconds=RECORD_S):
        ros, sim = self.ros, self.sim
        wait(ros, sim, lambda: self.tf, "the sim's /tf (tf2_msgs/msg/TFMessage, issue 18)")
        wait(ros, sim, lambda: self.js and self.odom, "the sim's /joint_states and /odom")
        wait(ros, sim, lambda: self.cmd.get_subscription_count() > 0 and self.targets.get_subscription_count() > 0,
             "the sim's cmd_vel and joint_targets subscriptions")
        self.driving = True
        ros.spin_for(seconds)
        self.driving = False
        ros.spin_for(0.3)  # what was already sent


def start_sim(start_node, *params):
    args = (["--ros-args"] + [a for p in params for a in ("-p", p)]) if params else []
    return start_node(BIN, *args)


def frames_of(messages):
    """(parent, child) of every transform in the messages."""
    return [(t.header.frame_id, t.child_frame_id) for m in messages for t in m.transforms]


def reference_text():
    return URDF_PATH.read_text()


# ---------------------------------------------------------------- a. /robot_description

def test_robot_description_is_the_urdf(ros, start_node, tmp_path):
    sim = start_sim(start_node)
    msg = latched(ros, sim, String, "/robot_description", "std_msgs/msg/String")
    text = msg.data
    assert text.strip(), "/robot_description is empty"
    out = check_urdf(text, tmp_path)
    _, ref_links, _ = urdf_structure(reference_text())
    printed = {line.split(":")[-1].strip() for line in out.splitlines() if "child(" in line and "):" in line}
    root = Kinematics(reference_text()).root
    assert f"root Link: {root}" in out, out
    assert printed == ref_links - {root}, f"check_urdf's tree {sorted(printed)}"
    assert_same_robot(text, reference_text())
    assert text == reference_text(), "/robot_description is not the text of urdf/cricket.urdf"


def test_urdf_readers_agree_on_the_file():
    """The two readers of test (a) on the file itself (no sim): the XML and Pinocchio see the
    same robot, 21 links and 20 movable joints, none fixed."""
    text = reference_text()
    assert_same_robot(text, text)
    _, links, joints = urdf_structure(text)
    assert len(links) == 21 and len(joints) == 20
    assert {t for t, _, _ in joints.values()} == {"revolute", "continuous"}


# ---------------------------------------------------------------- /tf_static

def test_tf_static_is_latched_and_holds_only_fixed_joints(ros, start_node):
    sim = start_sim(start_node)
    msg = latched(ros, sim, TFMessage, "/tf_static", "tf2_msgs/msg/TFMessage")
    kin = Kinematics(reference_text())
    fixed = {(j["parent"], j["child"]): j for j in kin.fixed().values()}
    pairs = frames_of([msg])
    assert len(pairs) == len(set(pairs)), f"a fixed joint twice on /tf_static: {pairs}"
    for t in msg.transforms:
        key = (t.header.frame_id, t.child_frame_id)
        assert key in fixed, f"/tf_static {key} is not a fixed joint of the URDF (fixed: {sorted(fixed)})"
        dp, dr = errors(transform_matrix(t.transform), fixed[key]["origin"])
        assert dp < POS_TOL and dr < ROT_TOL, f"/tf_static {key}: {dp:.3g} m, {dr:.3g} rad from the joint origin"


# ---------------------------------------------------------------- b. /tf against Pinocchio

def check_tf_message(m, kin):
    """One /tf message: a transform per movable joint (parent -> child link) and odom -> root,
    each once, all of one stamp. Returns {child: (parent, 4x4)}."""
    want = {(j["parent"], j["child"]) for j in kin.movable().values()} | {(ODOM, kin.root)}
    pairs = frames_of([m])
    assert len(pairs) == len(set(pairs)) and set(pairs) == want, (
        f"/tf message frames: missing {sorted(want - set(pairs))}, extra {sorted(set(pairs) - want)}, "
        f"{len(pairs)} transforms for {len(want)} edges")
    stamps = {stamp_ns(t.header.stamp) for t in m.transforms}
    assert len(stamps) == 1, f"one /tf message with several stamps {sorted(stamps)}"
    return {t.child_frame_id: (t.header.frame_id, transform_matrix(t.transform)) for t in m.transforms}


def chain(edges, frame):
    """odom -> frame, composed along the /tf edges {child: (parent, T_parent_child)}."""
    t, seen = np.eye(4), []
    while frame != ODOM:
        assert frame in edges, f"/tf has no parent for {frame} (path {seen})"
        assert frame not in seen, f"/tf has a cycle through {frame}"
        seen.append(frame)
        parent, t_pc = edges[frame]
        t = t_pc @ t
        frame = parent
    return t


def pin_configuration(model, odom, js):
    """Pinocchio q: the free flyer from /odom's pose (xyz, quaternion xyzw), the joints from
    /joint_states by name (pin_util.pin_q: (cos, sin) for a continuous joint)."""
    p, o = odom.pose.pose.position, odom.pose.pose.orientation
    return pin_q(model, dict(zip(js.name, js.position)), base=((p.x, p.y, p.z), (o.x, o.y, o.z, o.w)))


def test_tf_is_the_forward_kinematics_of_joint_states_and_odom(ros, start_node):
    kin = Kinematics(reference_text())
    sim = start_sim(start_node)
    rec = Recorder(ros, sim, kin)
    rec.record()
    info = ros.node.get_publishers_info_by_topic("/tf")
    assert [(i.qos_profile.reliability, i.qos_profile.durability) for i in info] == [
        (ReliabilityPolicy.RELIABLE, DurabilityPolicy.VOLATILE)], "/tf: one publisher, reliable volatile"
    check_recording(rec.tf, rec.js, rec.odom, kin)


def check_stamps(stamps, tf, js, odom, kin, model):
    """The per-stamp check of test (b), at each of `stamps`: the /tf message of that stamp
    (tf: {stamp ns: (message, check_tf_message's edges)}) against the /joint_states and /odom
    of the same stamp (js, odom: {stamp ns: message}): odom -> root is /odom's pose, each joint
    edge is origin * rotation(axis, q), and the chain odom -> every link is Pinocchio's forward
    kinematics of `model` (a free flyer) to POS_TOL and ROT_TOL."""
    data = model.createData()
    movable = kin.movable()
    body = {link: model.getFrameId(link, pin.FrameType.BODY) for link in kin.links}
    worst = {"fk": (0.0, 0.0, None), "edge": (0.0, 0.0, None)}
    for s in stamps:
        m, edges = tf[s]
        j, o = js[s], odom[s]
        assert set(movable) <= set(j.name), f"/joint_states lacks {sorted(set(movable) - set(j.name))}"
        q_by_name = dict(zip(j.name, j.position))
        # odom -> base_link is the /odom pose.
        parent, t_root = edges[kin.root]
        dp, dr = errors(t_root, pose_matrix(o.pose.pose))
        assert dp < 1e-12 and dr < 1e-12, f"odom -> {kin.root} at {s} ns: {dp:.3g} m, {dr:.3g} rad from /odom's pose"
        assert o.header.frame_id == ODOM and o.child_frame_id == kin.root, (o.header.frame_id, o.child_frame_id)
        # Each joint edge: origin * rotation(axis, q).
        for name, jt in movable.items():
            dp, dr = errors(edges[jt["child"]][1], kin.transform(name, q_by_name[name]))
            if max(dp / POS_TOL, dr / ROT_TOL) > max(worst["edge"][0] / POS_TOL, worst["edge"][1] / ROT_TOL):
                worst["edge"] = (dp, dr, (s, name))
        # Every link against Pinocchio.
        pin.framesForwardKinematics(model, data, pin_configuration(model, o, j))
        for link in kin.links:
            ref = data.oMf[body[link]]
            dp, dr = errors(chain(edges, link), ref.homogeneous)
            if max(dp / POS_TOL, dr / ROT_TOL) > max(worst["fk"][0] / POS_TOL, worst["fk"][1] / ROT_TOL):
                worst["fk"] = (dp, dr, (s, link))
    for what, (dp, dr, where) in worst.items():
        assert dp < POS_TOL and dr < ROT_TOL, (
            f"/tf {'chain vs Pinocchio' if what == 'fk' else 'edge vs joint origin * rotation(axis, q)'}: "
            f"{dp:.3g} m, {dr:.3g} rad at (stamp ns, frame) {where}")


def check_recording(tf_msgs, js_msgs, odom_msgs, kin):
    """Test (b) on a recording: /tf messages against the /joint_states and /odom of their
    stamps, edge by edge and as chains against Pinocchio; and the recording exercised it."""
    # Every /tf message has the /joint_states and /odom of its stamp (the sim publishes /tf in
    # the period's state, at robot_state.tf_publish_frequency_hz of params/sim.yaml: 20 Hz of the
    # 100 Hz joint states), and within the window recorded it comes as often as that rate says.
    tf = {}
    for m in tf_msgs:
        edges = check_tf_message(m, kin)
        tf[stamp_ns(m.transforms[0].header.stamp)] = (m, edges)
    js = {stamp_ns(m.header.stamp): m for m in js_msgs}
    odom = {stamp_ns(m.header.stamp): m for m in odom_msgs}
    assert len(tf) == len(tf_msgs) and len(js) == len(js_msgs) and len(odom) == len(odom_msgs), "repeated stamps"
    lo = max(min(tf), min(js), min(odom))
    hi = min(max(tf), max(js), max(odom))
    window = [{s for s in d if lo <= s <= hi} for d in (tf, js, odom)]
    assert window[0] <= window[1] and window[0] <= window[2], (
        f"/tf stamps without a /joint_states of that stamp: {sorted(window[0] - window[1])[:5]}, "
        f"without /odom: {sorted(window[0] - window[2])[:5]}")
    assert window[1] == window[2], "/joint_states and /odom of different periods"
    stamps = sorted(window[0])
    rate = sim_params()["robot_state"]["tf_publish_frequency_hz"]
    # The first period of each 1/rate interval of sim time, and no other.
    want = sorted({min(s for s in window[1] if int(s * rate // 1e9) == k) for k in {int(s * rate // 1e9) for s in window[1]}})
    inner = [s for s in want if s > min(window[1]) and s < max(window[1])]
    assert set(inner) <= set(stamps) and set(stamps) <= set(want), (
        f"/tf at {rate} Hz: missing {sorted(set(inner) - set(stamps))[:5]}, extra {sorted(set(stamps) - set(want))[:5]}")
    assert len(stamps) > 20, f"only {len(stamps)} /tf messages recorded with their /joint_states and /odom"

    model = pin.buildModelFromUrdf(str(URDF_PATH), pin.JointModelFreeFlyer())
    check_stamps(stamps, tf, js, odom, kin, model)

    # The recording exercised the check: the body drove, the tracks turned, every leg joint moved.
    movable = kin.movable()
    first, last = odom[stamps[0]].pose.pose.position, odom[stamps[-1]].pose.pose.position
    assert math.hypot(last.x - first.x, last.y - first.y) > 0.05, "the body did not drive"
    for name in movable:
        values = [dict(zip(js[s].name, js[s].position))[name] for s in stamps]
        assert max(values) - min(values) > 0.02, f"{name} did not move ({min(values):.4f} .. {max(values):.4f} rad)"



def read_bag(path, topics):
    """{topic: [decoded message]} of `topics` in an MCAP file, read with mcap-ros2-support
    (which decodes from the ros2msg schemas the file carries, not from our types)."""
    out = {t: [] for t in topics}
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _, channel, _, ros in reader.iter_decoded_messages(topics=list(topics)):
            out[channel.topic].append(ros)
    return out


def test_tf_of_a_recorded_negotiation_is_the_forward_kinematics_of_its_joint_states_and_odom():
    """Test (b) on a real negotiation, bags/ht/ht_0.mcap (h_t: rolls to the step, walks up
    with the whole-body gait, rolls on): BAG_SAMPLES random instants, half rolling and half
    walking, of those present in all of /tf, /joint_states and /odom, each checked as
    check_recording checks the live sim, the robot being the bag's own /robot_description."""
    topics = ("/robot_description", "/tf", "/joint_states", "/odom", "/locomotion_mode")
    msgs = read_bag(HT_BAG, topics)
    (desc,) = msgs["/robot_description"]
    assert_same_robot(desc.data, reference_text())
    kin = Kinematics(desc.data)
    model = pin.buildModelFromXML(desc.data, pin.JointModelFreeFlyer())
    tf = {}
    for m in msgs["/tf"]:
        tf[stamp_ns(m.transforms[0].header.stamp)] = (m, check_tf_message(m, kin))
    js = {stamp_ns(m.header.stamp): m for m in msgs["/joint_states"]}
    odom = {stamp_ns(m.header.stamp): m for m in msgs["/odom"]}
    assert (len(tf), len(js), len(odom)) == tuple(len(msgs[t]) for t in ("/tf", "/joint_states", "/odom")), \
        "repeated stamps in the bag"
    common = sorted(set(tf) & set(js) & set(odom))
    # Nearly every instant kept has all three (the bag thins them by stamp together).
    assert len(common) >= 0.75 * len(tf) and len(common) >= BAG_SAMPLES, (
        f"only {len(common)} instants of {HT_BAG.name} have a /tf, a /joint_states and an /odom "
        f"({len(tf)}, {len(js)}, {len(odom)} messages)")
    # Half the samples while the robot rolls, half while it walks, whatever share of the run
    # each has (a draw from all instants once held no rolling one).
    modes = sorted((stamp_ns(m.header.stamp), m.mode) for m in msgs["/locomotion_mode"])

    def mode_at(s):
        return [mode for t, mode in modes if t <= s][-1]

    rng = random.Random(BAG_SEED)
    stamps = []
    for mode, k in ((LocomotionMode.ROLLING, BAG_SAMPLES // 2), (LocomotionMode.WALKING, BAG_SAMPLES - BAG_SAMPLES // 2)):
        pool = [s for s in common if mode_at(s) == mode]
        assert len(pool) >= k, f"only {len(pool)} instants of {HT_BAG.name} in mode {mode}"
        stamps += rng.sample(pool, k)
    stamps.sort()
    check_stamps(stamps, tf, js, odom, kin, model)

    # The samples exercised the check: the body at places apart, the tracks at different
    # angles and the legs in different poses.
    xs = [odom[s].pose.pose.position.x for s in stamps]
    assert max(xs) - min(xs) > 0.2, f"the body's x spans only {min(xs):.3f} .. {max(xs):.3f} m over the samples"
    q = {name: [dict(zip(js[s].name, js[s].position))[name] for s in stamps] for name in kin.movable()}
    span = {name: max(v) - min(v) for name, v in q.items()}
    legs = {f"{leg}_{j}" for leg in LEGS for j in LEG_JOINTS}
    assert max(span[n] for n in legs) > 0.3, f"no leg joint moved 0.3 rad over the samples: {span}"
    assert max(span[n] for n in set(span) - legs) > 0.3, f"no track turned 0.3 rad over the samples: {span}"

# ---------------------------------------------------------------- c. frame ids

def test_frame_ids_are_valid_tf2_frame_ids(ros, start_node):
    sim = start_sim(start_node)
    static = latched(ros, sim, TFMessage, "/tf_static", "tf2_msgs/msg/TFMessage")
    got = []
    ros.node.create_subscription(TFMessage, "/tf", got.append, STREAM)
    wait(ros, sim, lambda: len(got) >= 50, "50 messages on the sim's /tf (tf2_msgs/msg/TFMessage, issue 18)")
    check_frames(static, got, Kinematics(reference_text()))


def check_frames(static, tf_msgs, kin):
    """Test (c) on a /tf_static message and /tf messages."""
    bad, parents = [], {}
    for topic, msgs in (("/tf_static", [static]), ("/tf", tf_msgs)):
        for m in msgs:
            for t in m.transforms:
                parent, child = t.header.frame_id, t.child_frame_id
                for f in (parent, child):
                    if not FRAME_ID.match(f):
                        bad.append((topic, f))
                assert parent != child, f"{topic}: TF_SELF_TRANSFORM {parent!r}"
                v = [t.transform.translation.x, t.transform.translation.y, t.transform.translation.z,
                     t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w]
                assert all(math.isfinite(x) for x in v), f"{topic} {parent} -> {child}: TF_NAN_INPUT {v}"
                assert abs(sum(x * x for x in v[3:]) - 1.0) < TF2_QUATERNION_TOL, (
                    f"{topic} {parent} -> {child}: TF_DENORMALIZED_QUATERNION {v[3:]}")
                parents.setdefault(child, set()).add(parent)
    assert not bad, f"frame ids tf2 refuses or that are not [A-Za-z0-9_/], no leading '/': {sorted(set(bad))}"
    # One tree: each frame one parent, the URDF's links below odom.
    assert all(len(p) == 1 for p in parents.values()), {c: p for c, p in parents.items() if len(p) > 1}
    assert set(parents) == kin.links, f"frames with a parent {sorted(parents)} != URDF links"
    assert {p for ps in parents.values() for p in ps} <= kin.links | {ODOM}


# ---------------------------------------------------------------- world markers

def test_world_markers_show_the_step(ros, start_node):
    sim = start_sim(start_node, "sim.step.height_m:=0.05")
    step = latched(ros, sim, StepDescription, "/step_description", "cricket_msgs/msg/StepDescription")
    markers = latched(ros, sim, MarkerArray, "/world_markers", "visualization_msgs/msg/MarkerArray")
    cubes = [m for m in markers.markers if m.type == Marker.CUBE and m.header.frame_id == ODOM]
    assert cubes, f"no CUBE marker in {ODOM}: {[(m.type, m.header.frame_id) for m in markers.markers]}"
    for m in markers.markers:
        assert m.action == Marker.ADD, m
        assert FRAME_ID.match(m.header.frame_id), m.header.frame_id

    def extent(m):
        """Axis-aligned bounds of a CUBE marker in its frame: (min xyz, max xyz)."""
        half = np.array([m.scale.x, m.scale.y, m.scale.z]) / 2
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
        pts = (pose_matrix(m.pose)[:3, :3] @ corners.T).T + [m.pose.position.x, m.pose.position.y, m.pose.position.z]
        return pts.min(axis=0), pts.max(axis=0)

    want_lo = np.array([step.riser_x_m, -step.width_m / 2, 0.0])
    want_hi = np.array([step.riser_x_m + step.depth_m, step.width_m / 2, step.height_m])
    fits = [m for m in cubes if np.allclose(extent(m)[0], want_lo, atol=1e-6) and np.allclose(extent(m)[1], want_hi, atol=1e-6)]
    assert fits, (f"no CUBE spans the step of /step_description {want_lo} .. {want_hi}: "
                  f"{[tuple(np.round(np.concatenate(extent(m)), 4)) for m in cubes]}")
    assert all(m.color.a > 0 for m in fits), "the step's marker is transparent"


# ---------------------------------------------------------------- d. one type per topic

# The one exception (ros2-client 0.12.1, src/node.rs, Spinner::spin): every Rust node's spinner
# reads /clock typed builtin_interfaces/msg/Time, beside the rosgraph_msgs/msg/Clock that the sim
# publishes and a use_sim_time node subscribes. Asserted as seen, so this test fails once a new
# ros2-client fixes it: then drop the exception.
CLOCK_QUIRK = {"/clock": {"rosgraph_msgs/msg/Clock", "builtin_interfaces/msg/Time"}}
CLOCK_QUIRK_TYPE = "builtin_interfaces/msg/Time"


def endpoints(node, topic):
    return ([("publisher", i.node_name, i.topic_type) for i in node.get_publishers_info_by_topic(topic)]
            + [("subscription", i.node_name, i.topic_type) for i in node.get_subscriptions_info_by_topic(topic)])


# The whole graph of a negotiation: the four Rust nodes, all on sim time (without lockstep),
# and the topics each offers or reads with their one type (the nodes' module docs).
GRAPH_NODES = ("cricket_sim", "cricket_energy_monitor", "cricket_gait", "cricket_transition")
GRAPH_TOPICS = {
    "/robot_description": "std_msgs/msg/String", "/tf": "tf2_msgs/msg/TFMessage",
    "/tf_static": "tf2_msgs/msg/TFMessage", "/world_markers": "visualization_msgs/msg/MarkerArray",
    "/joint_states": "sensor_msgs/msg/JointState", "/odom": "nav_msgs/msg/Odometry",
    "/motor_states": "cricket_msgs/msg/MotorStates", "/step_description": "cricket_msgs/msg/StepDescription",
    "/negotiation_events": "cricket_msgs/msg/NegotiationEvent", "/energy_state": "cricket_msgs/msg/EnergyState",
    "/joint_targets": "trajectory_msgs/msg/JointTrajectory", "/cmd_vel": "geometry_msgs/msg/Twist",
    "/gait_command": "cricket_msgs/msg/GaitCommand", "/gait_status": "cricket_msgs/msg/GaitStatus",
    "/support_markers": "visualization_msgs/msg/MarkerArray", "/locomotion_mode": "cricket_msgs/msg/LocomotionMode",
}
# Endpoints that show every node is discovered: (topic, publishers, subscriptions) at least
# (by endpoints: rclpy's node list does not always name every ros2-client node). /clock's
# publisher too: the test below reads it, and the nodes' /clock readers can be seen first.
GRAPH_ENDPOINTS = (("/cmd_vel", 2, 1), ("/odom", 1, 2), ("/step_description", 1, 2), ("/gait_status", 1, 1),
                   ("/gait_command", 1, 1), ("/energy_state", 1, 1), ("/motor_states", 1, 1),
                   ("/joint_targets", 1, 1), ("/support_markers", 1, 0), ("/locomotion_mode", 1, 0),
                   ("/clock", 1, 1))


def test_one_type_per_topic(ros, start_node):
    rust_nodes = len(GRAPH_NODES)
    sim = start_sim(start_node)
    for name in GRAPH_NODES[1:]:
        start_node(name, "--ros-args", "-p", "use_sim_time:=true")
    n = ros.node

    def settled():
        topics = dict(n.get_topic_names_and_types())
        return (all(t in topics for t in [*GRAPH_TOPICS, "/clock"])
                and all(n.count_publishers(t) >= p and n.count_subscribers(t) >= q for t, p, q in GRAPH_ENDPOINTS))

    try:
        wait(ros, sim, settled, f"the four nodes {GRAPH_NODES} and their topics on the graph, with the endpoints "
                                f"(topic, publishers, subscriptions at least) {GRAPH_ENDPOINTS}")
    except AssertionError as e:
        topics = dict(n.get_topic_names_and_types())
        raise AssertionError(
            f"{e}\nmissing topics "
            f"{sorted(set(GRAPH_TOPICS) - set(topics))}, endpoints "
            f"{[(t, n.count_publishers(t), n.count_subscribers(t)) for t, _, _ in GRAPH_ENDPOINTS]}") from None
    ros.spin_for(1.5)  # every endpoint discovered
    graph = dict(n.get_topic_names_and_types())
    for topic, ty in GRAPH_TOPICS.items():
        assert graph[topic] == [ty], (topic, graph[topic])

    mixed = {}
    for topic in sorted(graph):
        eps = endpoints(n, topic)
        types = {ty for _, _, ty in eps} | set(graph[topic])
        if len(types) != 1 and topic not in CLOCK_QUIRK:
            mixed[topic] = eps
    assert not mixed, f"topics with more than one type: {mixed}"

    clock = endpoints(n, "/clock")
    types = {ty for _, _, ty in clock}
    assert types == CLOCK_QUIRK["/clock"], (
        f"/clock types {types}: the ros2-client Spinner's builtin_interfaces/msg/Time reader is "
        f"{'gone - remove the /clock exception of this test' if CLOCK_QUIRK_TYPE not in types else 'not the only extra type'}: {clock}")
    quirk = [e for e in clock if e[2] == CLOCK_QUIRK_TYPE]
    assert all(kind == "subscription" for kind, _, _ in quirk), f"a /clock publisher of {CLOCK_QUIRK_TYPE}: {clock}"
    assert 1 <= len(quirk) <= rust_nodes, f"{len(quirk)} {CLOCK_QUIRK_TYPE} readers on /clock for {rust_nodes} Rust nodes"
    assert [e for e in clock if e[0] == "publisher"] and all(
        ty == "rosgraph_msgs/msg/Clock" for kind, _, ty in clock if kind == "publisher"), clock
