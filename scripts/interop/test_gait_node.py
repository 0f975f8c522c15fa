"""Real rclpy (Jazzy, Fast DDS) against the Rust gait node (nodes/src/bin/cricket_gait.rs),
standalone on a private domain: no sim, no transition node. The probe plays the robot: it
publishes a standing robot's joint states and odometry and reads what the node says.

Most tests run the node in real-time mode (`lockstep` false, its default): it handles a
command when it arrives, plans from the last joint state and odometry it got, and answers
every joint state with one joint target and status while a gait runs. The last test runs it in
lockstep (`lockstep:=true`), the probe playing the sim's periods by stamps.

The probe's geometry (leg joint names, the home tip position, the body's home height, the
legs' vertical reach) is computed here from urdf/cricket.urdf and params/*.yaml with a
forward kinematics of its own, not taken from the node."""
import math
import re
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import yaml
from builtin_interfaces.msg import Time
from cricket_msgs.msg import GaitCommand, GaitStatus, LocomotionMode
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import Log
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory

from conftest import REPO

BIN = "cricket_gait"
LEGS = ["FL", "FR", "RL", "RR"]
# Leg joint name suffixes in D-H order (abduction, flexion, knee, ankle), as in the URDF.
LEG_JOINTS = ["shoulder_abduction", "shoulder_flexion", "knee", "ankle"]
# Rate the probe publishes joint states and odometry at [Hz] (the sim's is 100 Hz; 50 is
# enough for a node that answers each one).
FEED_HZ = 50.0


def load_params(name, node="/**"):
    return yaml.safe_load((REPO / "params" / name).read_text())[node]["ros__parameters"]


ROBOT = load_params("robot.yaml")["robot"]
GAIT = load_params("gait.yaml")["gait"]
H_T = ROBOT["track_height_m"]
HOME = ROBOT["home_pose_rad"]


# --- forward kinematics of the URDF (independent of locomotion::gait) --------------------

def _rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


class Urdf:
    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.joints = {j.get("name"): j for j in root.findall("joint")}
        # Track roller radius: the cylinder collisions of the distal link (h_t / 2).
        distal = next(link for link in root.findall("link") if link.get("name") == "FL_distal")
        self.roller_radius = float(distal.find("collision/geometry/cylinder").get("radius"))

    def _origin(self, name):
        o = self.joints[name].find("origin")
        t = np.eye(4)
        t[:3, :3] = _rpy(*[float(v) for v in o.get("rpy").split()])
        t[:3, 3] = [float(v) for v in o.get("xyz").split()]
        return t

    def limits(self, name):
        lim = self.joints[name].find("limit")
        return float(lim.get("lower")), float(lim.get("upper"))

    def tip(self, leg, q):
        """Leg tip (the tip roller's axis: origin of the track joint) in the body frame [m]
        for joint angles q (abduction, flexion, knee, ankle) [rad]; q may be an (N, 4) array
        (then N tips)."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        t = np.broadcast_to(np.eye(4), (len(q), 4, 4))
        for k, j in enumerate(LEG_JOINTS):
            name = f"{leg}_{j}"
            a = np.array([float(v) for v in self.joints[name].find("axis").get("xyz").split()])
            kx = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
            # Rodrigues: rotation by q about the joint axis.
            s, c = np.sin(q[:, k])[:, None, None], np.cos(q[:, k])[:, None, None]
            rot = np.broadcast_to(np.eye(4), (len(q), 4, 4)).copy()
            rot[:, :3, :3] = np.eye(3) + s * kx + (1 - c) * (kx @ kx)
            t = t @ self._origin(name) @ rot
        tips = (t @ self._origin(f"{leg}_track"))[:, :3, 3]
        return tips[0] if len(tips) == 1 else tips


URDF = Urdf(REPO / "urdf" / "cricket.urdf")
JOINT_NAMES = [f"{leg}_{j}" for leg in LEGS for j in LEG_JOINTS]
HOME_TIP = URDF.tip("FL", HOME)
# Body height above flat ground with the tip rollers on it, home pose, body level [m].
HOME_HEIGHT = URDF.roller_radius - HOME_TIP[2]
# Step distance (body origin to riser along x) [m] putting the front tip rollers
# params gait.start_gap_m before the riser, as `cricket calibrate` places the robot.
START_DISTANCE = HOME_TIP[0] + URDF.roller_radius + GAIT["start_gap_m"]


def vertical_reach(n=40):
    """Span of the FL tip's height over the flexion, knee and ankle ranges (abduction 0) on a
    grid of n + 1 values per joint [m]: what the planner compares a step's height with."""
    grids = np.meshgrid(*[np.linspace(*URDF.limits(f"FL_{j}"), n + 1) for j in LEG_JOINTS[1:]])
    q = np.stack([np.zeros(grids[0].size)] + [g.ravel() for g in grids], axis=1)
    z = URDF.tip("FL", q)[:, 2]
    return float(z.max() - z.min())


# --- the probe --------------------------------------------------------------------------

class Probe:
    """Feeds the gait node a standing robot (home pose, body level at home height) and
    records everything it says."""

    def __init__(self, ros, gait_node, joints=None):
        n = ros.node
        self.ros, self.gait_node = ros, gait_node
        self.joints = list(HOME * 4) if joints is None else joints
        self.cmd = n.create_publisher(GaitCommand, "/gait_command", 10)
        self.js = n.create_publisher(JointState, "/joint_states", 10)
        self.odom = n.create_publisher(Odometry, "/odom", 10)
        self.targets, self.status, self.cmd_vel, self.rosout = [], [], [], []
        n.create_subscription(JointTrajectory, "/joint_targets", self.targets.append, 1000)
        n.create_subscription(GaitStatus, "/gait_status", self.status.append, 1000)
        n.create_subscription(Twist, "/cmd_vel", self.cmd_vel.append, 100)
        n.create_subscription(Log, "/rosout", self.rosout.append,
                              QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
        self.feeding = False
        n.create_timer(1.0 / FEED_HZ, self._feed)

    def _feed(self):
        if self.feeding:
            self.publish_state(self.ros.node.get_clock().now().to_msg())

    def publish_state(self, now):
        """A joint state and an odometry stamped `now`: the odometry first (in lockstep the
        node answers a joint state once the odometry of its stamp is in)."""
        js = JointState()
        js.header.stamp = now
        js.name = JOINT_NAMES
        js.position = [float(q) for q in self.joints]
        js.velocity = [0.0] * len(JOINT_NAMES)
        o = Odometry()
        o.header.stamp = now
        o.header.frame_id = "odom"
        o.child_frame_id = "base_link"
        o.pose.pose.position.z = float(HOME_HEIGHT)
        o.pose.pose.orientation.w = 1.0
        self.odom.publish(o)
        self.js.publish(js)

    def wait_matched(self):
        n = self.ros.node
        self.ros.spin_until(
            lambda: self.cmd.get_subscription_count() > 0 and self.js.get_subscription_count() > 0
            and self.odom.get_subscription_count() > 0 and n.count_publishers("/gait_status") > 0
            and n.count_publishers("/joint_targets") > 0,
            timeout=15, what="the gait node to match our topics")
        # Our readers are matched on our side; give the node's writers a moment to match them.
        self.ros.spin_for(0.5)

    def start(self, gait=LocomotionMode.GAIT_WHOLE_BODY, height=H_T, distance=START_DISTANCE,
              command=GaitCommand.START, stamp=None):
        c = GaitCommand(command=command, gait=gait, step_height_m=float(height), step_distance_m=float(distance))
        c.header.stamp = self.ros.node.get_clock().now().to_msg() if stamp is None else stamp
        self.cmd.publish(c)

    def wait_status(self, pred, timeout, what):
        self.ros.spin_until(lambda: any(pred(s) for s in self.status), timeout=timeout,
                            what=f"{what}; statuses {[(s.state, s.message) for s in self.status]}\n"
                                 f"node output:\n{self.gait_node.output()}")
        return next(s for s in self.status if pred(s))

    def warned(self, text):
        """A warning (or worse) containing `text`, on /rosout or on the node's stderr."""
        on_rosout = any(m.level >= Log.WARN and text in m.msg and m.name.endswith("cricket_gait")
                        for m in self.rosout)
        on_stderr = any(line.startswith(("[WARN]", "[ERROR]")) and text in line
                        for line in self.gait_node.output().splitlines())
        return on_rosout or on_stderr


def failed(s):
    return s.state == GaitStatus.STATE_FAILED


@pytest.fixture
def gait(ros, start_node):
    node = start_node(BIN)
    probe = Probe(ros, node)
    probe.wait_matched()
    return probe


# --- tests ------------------------------------------------------------------------------

def test_graph_names_and_types(ros, start_node):
    node = start_node(BIN)
    want_subs = {"/gait_command": "cricket_msgs/msg/GaitCommand", "/joint_states": "sensor_msgs/msg/JointState",
                 "/odom": "nav_msgs/msg/Odometry", "/step_description": "cricket_msgs/msg/StepDescription"}
    want_pubs = {"/joint_targets": "trajectory_msgs/msg/JointTrajectory", "/cmd_vel": "geometry_msgs/msg/Twist",
                 "/gait_status": "cricket_msgs/msg/GaitStatus"}
    n = ros.node

    def by_node(get):
        try:
            return {t: types for t, types in get("cricket_gait", "/")}
        except Exception:  # the node is not discovered yet
            return {}

    def graph_ok():
        subs = by_node(n.get_subscriber_names_and_types_by_node)
        pubs = by_node(n.get_publisher_names_and_types_by_node)
        return (all(subs.get(t) == [ty] for t, ty in want_subs.items())
                and all(pubs.get(t) == [ty] for t, ty in want_pubs.items()))

    try:
        ros.spin_until(graph_ok, timeout=15, what="the gait node's documented topics and types")
    except AssertionError as e:
        raise AssertionError(f"{e}: graph {n.get_node_names_and_namespaces()} {n.get_topic_names_and_types()}\n"
                             f"node output:\n{node.output()}") from None
    assert ("cricket_gait", "/") in n.get_node_names_and_namespaces()
    # QoS as documented: commands, states and outputs reliable; the step description latched.
    for topic in want_pubs:
        info = n.get_publishers_info_by_topic(topic)
        assert [i.qos_profile.reliability for i in info] == [ReliabilityPolicy.RELIABLE], topic
    for topic in ["/gait_command", "/joint_states", "/odom"]:
        info = n.get_subscriptions_info_by_topic(topic)
        assert [i.qos_profile.reliability for i in info] == [ReliabilityPolicy.RELIABLE], topic
    step = n.get_subscriptions_info_by_topic("/step_description")
    assert [i.qos_profile.durability for i in step] == [DurabilityPolicy.TRANSIENT_LOCAL]


# A step above the legs' vertical reach (1.036 m with this URDF: the tip's height spans that
# much over the full joint ranges, so 0.6 m is not above it): refused by the height check
# before any search. The planner refuses 0.6 m too, but only after searching every body pose
# of phase 1a (8 s in a debug build), too slow for this suite.
TOO_HIGH_M = 1.1


def test_step_beyond_the_legs_reach_is_refused_before_any_move(gait):
    reach = vertical_reach()
    assert TOO_HIGH_M > reach, f"the test's step ({TOO_HIGH_M} m) must be above the legs' reach ({reach:.3f} m)"
    gait.feeding = True
    gait.ros.spin_for(0.3)
    for code in [LocomotionMode.GAIT_WHOLE_BODY, LocomotionMode.GAIT_REAR_BODY]:
        gait.start(gait=code, height=TOO_HIGH_M)
        s = gait.wait_status(lambda s: failed(s) and s.gait == code, timeout=10,
                             what=f"a FAILED status for gait {code} at {TOO_HIGH_M} m")
        m = re.search(r"step of ([0-9.]+) m is too high: a leg's tip reaches ([0-9.]+) m", s.message)
        assert m, s.message
        assert float(m.group(1)) == TOO_HIGH_M
        # The reach it reports is the URDF's (our own sampling of the same joint ranges).
        assert abs(float(m.group(2)) - reach) < 1e-3, (s.message, reach)
        assert s.progress == 0.0 and s.phase == ""
        gait.ros.spin_until(lambda: gait.warned("too high"), timeout=3,
                            what=f"a warning of the refusal:\n{gait.gait_node.output()}")
    # Joint states go on; a refused gait answers none of them.
    gait.ros.spin_for(1.0)
    assert gait.targets == [], f"{len(gait.targets)} joint targets after a refused start"
    assert not any(s.state == GaitStatus.STATE_RUNNING for s in gait.status)
    assert gait.cmd_vel == [], "a refused gait stopped the tracks"
    assert gait.gait_node.alive()


def still_idle_and_answering(gait):
    """A later command is still answered (a step above the reach: refused again, so no gait
    starts), and no joint target ever came."""
    gait.status.clear()
    gait.start(height=TOO_HIGH_M)
    s = gait.wait_status(failed, timeout=10, what="the answer to a later command")
    assert "too high" in s.message, s.message
    gait.ros.spin_for(0.3)
    assert gait.targets == [] and not any(s.state == GaitStatus.STATE_RUNNING for s in gait.status)
    assert gait.gait_node.alive()


# Malformed starts the planner's input check refuses, each with a warning.
MALFORMED = [
    (dict(height=float("nan")), "step height must be a positive finite number of metres, got NaN"),
    (dict(height=float("inf")), "step height must be a positive finite number of metres, got inf"),
    (dict(height=-H_T), f"step height must be a positive finite number of metres, got {-H_T}"),
    (dict(height=0.0), "step height must be a positive finite number of metres, got 0"),
    (dict(distance=float("nan")), "riser position must be finite, got NaN"),
]


def test_malformed_start_warns_and_the_node_stays_idle(gait):
    gait.feeding = True
    gait.ros.spin_for(0.3)
    for bad, why in MALFORMED:
        gait.status.clear()
        gait.start(**bad)
        s = gait.wait_status(failed, timeout=10, what=f"a FAILED status for {bad}")
        assert why in s.message, (bad, s.message)
        assert s.gait == LocomotionMode.GAIT_WHOLE_BODY
        gait.ros.spin_until(lambda: gait.warned(why), timeout=3,
                            what=f"a warning containing {why!r}:\n{gait.gait_node.output()}")
    still_idle_and_answering(gait)


@pytest.mark.parametrize("code", [7, LocomotionMode.GAIT_NONE])
def test_unknown_gait_code_warns_and_the_node_stays_idle(gait, code):
    gait.feeding = True
    gait.ros.spin_for(0.3)
    gait.start(gait=code)
    s = gait.wait_status(failed, timeout=10, what=f"a FAILED status for gait code {code}")
    assert f"unknown gait code {code}" in s.message, s.message
    assert s.gait == code
    gait.ros.spin_until(lambda: gait.warned(f"unknown gait code {code}"), timeout=1.5,
                        what=f"a warning of the unknown gait code:\n{gait.gait_node.output()}")
    still_idle_and_answering(gait)


def test_unknown_command_code_is_not_a_start(gait):
    gait.feeding = True
    gait.ros.spin_for(0.3)
    # With a step above the reach, a node that takes code 7 for START answers "too high" at
    # once; one that ignores it answers nothing.
    gait.start(command=7, height=TOO_HIGH_M)
    gait.ros.spin_for(1.0)
    planned = [s.message for s in gait.status if failed(s)]
    assert planned == [], f"command code 7 was planned as a START: {planned}"
    assert gait.warned("command"), gait.gait_node.output()


def test_start_before_any_joint_state_is_refused(gait):
    gait.start()
    s = gait.wait_status(failed, timeout=10, what="a FAILED status without a measured state")
    assert "no joint state or odometry" in s.message, s.message
    gait.feeding = True
    gait.ros.spin_for(0.5)
    assert gait.targets == [] and gait.gait_node.alive()


# A step the planner searches long for: 2 h_t, whose whole-body plan takes about 1 s in a
# debug build and 0.8 s in a release one (the longest of the heights it plans; a refused
# height is refused within 0.01-0.4 s since the leg IK went closed-form), well after the
# ABORT sent 0.3 s in.
LONG_SEARCH_M = 0.196


def test_abort_while_planning_is_heard_and_the_plan_dropped(gait):
    assert LONG_SEARCH_M < vertical_reach()
    gait.feeding = True
    gait.ros.spin_for(0.3)
    gait.start(height=LONG_SEARCH_M)
    gait.ros.spin_for(0.3)
    aborted_at = time.monotonic()
    gait.start(command=GaitCommand.ABORT)
    s = gait.wait_status(failed, timeout=10, what="a FAILED status after the ABORT")
    took = time.monotonic() - aborted_at
    # The first answer is the abort, heard while the planner searched (a node that plans in
    # its loop answers the refusal first, seconds later, and then has nothing to abort).
    assert s.message == "aborted", f"first FAILED: {s.message!r} after {took:.2f} s"
    assert took < 1.0, f"the abort took {took:.2f} s"
    # The search's result, when it comes, is dropped: no plan run, no target, still answering.
    gait.ros.spin_for(3.0)
    assert [x.message for x in gait.status if failed(x)] == ["aborted"], [x.message for x in gait.status]
    still_idle_and_answering(gait)


# --- a whole-body gait at h_t, run once for the tests below -----------------------------

# How long the probe lets the gait run after its first RUNNING status [s]: long enough for
# ~100 joint targets at FEED_HZ, a small part of the ~80 s gait.
RUN_S = 2.0


@pytest.fixture(scope="module")
def whole_body_run(tmp_path_factory):
    """Start the whole-body gait for a step h_t ahead at params gait.start_gap_m, from the
    home pose at home height; record RUN_S s of it, ABORT, record after that, and stop the
    node (the tests below read the recording)."""
    from conftest import RosSide, RustNode, next_domain

    d = next_domain()
    ros = RosSide(d)
    node = RustNode(BIN, d, [], tmp_path_factory.mktemp("gait"))
    try:
        probe = Probe(ros, node)
        probe.wait_matched()
        probe.feeding = True
        ros.spin_for(0.3)
        t_start = time.monotonic()
        probe.start(height=H_T)
        probe.wait_status(lambda s: s.state != GaitStatus.STATE_IDLE, timeout=20, what="the gait's first status")
        first_status_s = time.monotonic() - t_start
        ros.spin_for(RUN_S)
        # The node answers a joint state with a target, then its status: stop feeding and let
        # the last answers arrive, so the recording does not end between the two.
        probe.feeding = False
        ros.spin_for(0.3)
        run = {"alive": node.alive(), "targets": list(probe.targets), "status": list(probe.status),
               "cmd_vel": list(probe.cmd_vel), "first_status_s": first_status_s}
        probe.feeding = True
        probe.start(command=GaitCommand.ABORT)
        probe.wait_status(lambda s: failed(s) and s.message == "aborted", timeout=5, what="the abort")
        ros.spin_for(0.3)
        n_abort = len(probe.targets)
        ros.spin_for(0.5)
        run["after_abort"] = probe.targets[n_abort:]
    finally:
        code = node.stop()
        ros.close()
    run["output"] = node.output()
    assert code == 0, f"cricket_gait exited {code} on SIGINT:\n{run['output']}"
    return run


def test_whole_body_gait_runs_with_the_safety_margin(whole_body_run):
    r = whole_body_run
    assert r["alive"], r["output"]
    assert "whole_body gait planned for a 0.098 m step" in r["output"]
    bad = [s.message for s in r["status"] if failed(s)]
    assert bad == [], bad

    # Joint targets: the 16 leg joints in URDF order, one point, finite, within the URDF's
    # joint limits.
    targets = r["targets"]
    assert len(targets) >= RUN_S * FEED_HZ * 0.8, f"{len(targets)} joint targets in {RUN_S} s"
    limits = [URDF.limits(n) for n in JOINT_NAMES]
    for t in targets:
        assert list(t.joint_names) == JOINT_NAMES
        assert len(t.points) == 1
        p = t.points[0]
        assert len(p.positions) == len(p.velocities) == len(p.accelerations) == 16
        assert all(math.isfinite(x) for x in [*p.positions, *p.velocities, *p.accelerations])
        for q, (lo, hi) in zip(p.positions, limits):
            assert lo <= q <= hi

    # Status: whole-body, running, progress increasing, the margin at or above the safety
    # margin (measured from the joint states and odometry it got: the home pose, level).
    run = [s for s in r["status"] if s.state == GaitStatus.STATE_RUNNING]
    assert len(run) == len(targets), "every joint target comes with its status"
    assert all(s.gait == LocomotionMode.GAIT_WHOLE_BODY and s.phase for s in run)
    prog = [s.progress for s in run]
    assert all(b >= a for a, b in zip(prog, prog[1:])), "progress went back"
    assert 0.0 <= prog[0] < prog[-1] < 1.0, (prog[0], prog[-1])
    safety = GAIT["safety_margin_m"]
    for s in run:
        assert s.stability_margin_m >= safety, (s.phase, s.stability_margin_m)
        assert safety <= s.min_stability_margin_m <= s.stability_margin_m + 1e-12
    mins = [s.min_stability_margin_m for s in run]
    assert all(b <= a + 1e-12 for a, b in zip(mins, mins[1:])), "smallest margin so far grew"

    # Real time: it stops the tracks when the gait starts (belt speed 0 while walking).
    assert r["cmd_vel"], "no cmd_vel"
    assert all(v.linear.x == 0.0 and v.angular.z == 0.0 for v in r["cmd_vel"])
    # ABORT stops it.
    assert r["after_abort"] == [], f"{len(r['after_abort'])} joint targets after the abort"


def test_whole_body_gait_starts_from_the_measured_pose(whole_body_run):
    first = whole_body_run["targets"][0].points[0]
    dev = max(abs(a - b) for a, b in zip(first.positions, HOME * 4))
    planning = f"the first status came {whole_body_run['first_status_s']:.2f} s after the START"
    assert dev < 0.01, f"first target {dev:.3f} rad from the home pose it was given; {planning}"
    assert max(abs(v) for v in first.velocities) < 0.05
    run = [s for s in whole_body_run["status"] if s.state == GaitStatus.STATE_RUNNING]
    assert run[0].progress < 0.002, f"first progress {run[0].progress:.4f}; {planning}"


# --- lockstep ---------------------------------------------------------------------------

def stamp_of(t):
    sec = math.floor(t)
    return Time(sec=sec, nanosec=int(round((t - sec) * 1e9)))


def secs(tm):
    return tm.sec + tm.nanosec * 1e-9


def test_lockstep_answers_every_period_by_its_stamp(ros, start_node):
    """Lockstep (`lockstep:=true`, as `cricket negotiate` runs it): the probe plays the sim,
    one period of control_period_s at a time, sending the next joint state only after the
    gait's status for the last one. The gait's time is the stamps' minus the START's, so the
    plan starts exactly at the home pose it was given, whatever the planning takes."""
    period = load_params("sim.yaml", "cricket_sim")["sim"]["control_period_s"]
    node = start_node(BIN, "--ros-args", "-p", "lockstep:=true")
    probe = Probe(ros, node)
    probe.wait_matched()

    # A refused START is answered FAILED, stamped with its own period, once that period's
    # state is in (here it comes after the command).
    t_refused = 40.0
    probe.start(height=TOO_HIGH_M, stamp=stamp_of(t_refused))
    ros.spin_for(0.2)
    # The IDLE the node sends once it is up may have reached us; nothing else may have.
    answered = [s for s in probe.status if s.state != GaitStatus.STATE_IDLE]
    assert answered == [], "a lockstep START was answered before its period's state"
    probe.publish_state(stamp_of(t_refused))
    s = probe.wait_status(failed, timeout=10, what="the lockstep refusal")
    assert "too high" in s.message and secs(s.header.stamp) == pytest.approx(t_refused, abs=1e-9)

    # The whole-body gait at h_t: START stamped t0 with the state of t0 already sent.
    probe.status.clear()
    t0 = 50.0
    probe.publish_state(stamp_of(t0))
    ros.spin_for(0.1)
    probe.start(height=H_T, stamp=stamp_of(t0))
    n_periods = 40
    sent = []
    for k in range(1, n_periods + 1):
        t = t0 + k * period
        # Periods until the plan is made are answered only after it; the first waits longest.
        probe.publish_state(stamp_of(t))
        sent.append(t)
        probe.wait_status(lambda s, t=t: abs(secs(s.header.stamp) - t) < 1e-9, timeout=20 if k == 1 else 5,
                          what=f"the gait status of period {k} (stamp {t:.2f})")
    ros.spin_for(0.2)

    # One joint target, then one status per period, each stamped with its joint state's stamp.
    assert [round(secs(t.header.stamp), 6) for t in probe.targets] == [round(t, 6) for t in sent]
    assert [round(secs(s.header.stamp), 6) for s in probe.status] == [round(t, 6) for t in sent]
    assert all(s.state == GaitStatus.STATE_RUNNING for s in probe.status), [s.message for s in probe.status]
    assert probe.cmd_vel == [], "cmd_vel in lockstep (the transition node sends it)"
    # Progress is the gait time over the plan's duration (the node logs it, 0.1 s resolution).
    m = re.search(r"whole_body gait planned for a 0\.098 m step: ([0-9.]+) s", node.output())
    assert m, node.output()
    duration = float(m.group(1))
    for t, s in zip(sent, probe.status):
        assert s.progress == pytest.approx((t - t0) / duration, rel=1e-3), (t, s.progress)
    # The first target, one period into the plan, is the home pose it started from.
    first = probe.targets[0].points[0]
    dev = max(abs(a - b) for a, b in zip(first.positions, HOME * 4))
    assert dev < 1e-3, f"first lockstep target {dev:.4f} rad from the home pose"
    safety = GAIT["safety_margin_m"]
    assert all(s.stability_margin_m >= safety for s in probe.status)
