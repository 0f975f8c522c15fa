"""Real rclpy (Jazzy, Fast DDS) against the Rust energy monitor."""
import math
import os
import random
import signal
import time

import pytest
from builtin_interfaces.msg import Time
from cricket_msgs.msg import EnergyState, MotorStates, NegotiationEvent
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Header

from energy_reference import Reference

BIN = "cricket_energy_monitor"
MOTORS = ["FL_knee", "FL_track", "RR_knee", "RR_track"]
# Resistances of the test parameter file, different for legs and tracks so the naming
# rule (params/energy_monitor.yaml: track_motor_match) is exercised.
R_LEG, R_TRACK = 0.5, 0.2


def resistance_of(name):
    return R_TRACK if "_track" in name else R_LEG


def stamp(t):
    sec = math.floor(t)
    return Time(sec=sec, nanosec=int(round((t - sec) * 1e9)))


def secs(tm):
    return tm.sec + tm.nanosec * 1e-9


def params_file(tmp_path, extra=""):
    p = tmp_path / "monitor.yaml"
    p.write_text(
        "/**:\n  ros__parameters:\n    motor:\n"
        f"      leg: {{resistance_ohm: {R_LEG}}}\n      track: {{resistance_ohm: {R_TRACK}}}\n" + extra
    )
    return str(p)


class Probe:
    """Publishers of motor states and events, a subscriber of the energy state."""

    def __init__(self, ros, energy_topic="/energy_state"):
        n = ros.node
        self.ros = ros
        self.motors = n.create_publisher(MotorStates, "/motor_states", QoSProfile(depth=1000))
        self.events = n.create_publisher(NegotiationEvent, "/negotiation_events", 10)
        self.states = []
        n.create_subscription(EnergyState, energy_topic, self.states.append, 100)

    def wait_matched(self):
        self.ros.spin_until(
            lambda: self.motors.get_subscription_count() > 0
            and self.events.get_subscription_count() > 0
            and len(self.states) > 0,
            timeout=15,
            what="the energy monitor to match our topics and publish",
        )

    def event(self, code, t):
        self.events.publish(NegotiationEvent(header=Header(stamp=stamp(t)), event=code, detail="interop"))

    def sample(self, t, names, u, i):
        m = MotorStates()
        m.header.stamp = stamp(t)
        m.name = names
        m.voltage = [float(x) for x in u]
        m.current = [float(x) for x in i]
        m.torque = []
        m.speed = []
        self.motors.publish(m)


def test_energies_match_an_independent_python_integration(ros, start_node, tmp_path):
    node = start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path))
    probe = Probe(ros)
    probe.wait_matched()

    rng = random.Random(4)
    ref = Reference(resistance_of)
    t0, dt, n = 10.0, 0.002, 600
    events = [(NegotiationEvent.FRONT_REACHED, 10.1003), (NegotiationEvent.REAR_REACHED, 10.5001),
              (NegotiationEvent.FINISHED, 11.0005)]
    pending = list(events)
    for k in range(n):
        t = t0 + k * dt
        # Currents of both signs and voltages that sometimes brake (U I < I^2 R).
        i = [rng.uniform(-3, 3) for _ in MOTORS]
        u = [rng.uniform(-24, 24) for _ in MOTORS]
        probe.sample(t, MOTORS, u, i)
        ref.add(round(secs(stamp(t)), 9), MOTORS, u, i)
        while pending and t > pending[0][1]:
            probe.event(*pending.pop(0))
        if k % 20 == 0:
            ros.spin_for(0.005)
    t_last = ref.t[-1]
    ros.spin_until(
        lambda: any(abs(secs(s.last_sample) - t_last) < 1e-9 and not s.whole_window_open for s in probe.states),
        timeout=15, what="an energy state covering the last sample")
    s = [s for s in probe.states if abs(secs(s.last_sample) - t_last) < 1e-9][-1]

    e_rw = ref.window(events[0][1], events[2][1])
    e_rr = ref.window(events[1][1], events[2][1])
    total = ref.energy_until(t_last)

    def rel(a, b):
        return abs(a - b) / abs(b)

    assert s.negotiation == 1 and s.dropped_messages == 0
    assert not s.whole_window_open and not s.rear_window_open
    assert abs(secs(s.whole_window_start) - events[0][1]) < 1e-9
    assert abs(secs(s.rear_window_start) - events[1][1]) < 1e-9
    assert rel(s.whole_energy_j, e_rw) < 1e-9, (s.whole_energy_j, e_rw)
    assert rel(s.rear_energy_j, e_rr) < 1e-9, (s.rear_energy_j, e_rr)
    assert rel(s.total_energy_j, total) < 1e-9, (s.total_energy_j, total)
    assert list(s.motor_names) == MOTORS
    for name, e in zip(s.motor_names, s.motor_energy_j):
        assert rel(e, ref.per_motor[name]) < 1e-9, (name, e, ref.per_motor[name])
    # Event-triggered states were published too.
    assert any(s.trigger == EnergyState.TRIGGER_EVENT for s in probe.states)
    assert node.alive()


def test_graph_names_types_and_remapping(ros, start_node, tmp_path):
    start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path))
    # A renamed node does not get the `cricket_energy_monitor:` section of
    # params/energy_monitor.yaml (as in ROS); give it its own.
    second = tmp_path / "second.yaml"
    second.write_text("/robot/second_monitor:\n  ros__parameters:\n    publish_rate_hz: 10.0\n    max_gap_s: 0.1\n"
                      "    event_lookback_s: 1.0\n    track_motor_match: _track\n    lockstep_input_wait_s: 10.0\n")
    start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path), "--params-file", str(second),
               "-r", "__node:=second_monitor", "-r", "__ns:=/robot", "-r", "energy_state:=/custom/energy")

    def graph_ok():
        names = set(ros.node.get_node_names_and_namespaces())
        topics = dict(ros.node.get_topic_names_and_types())
        return (("cricket_energy_monitor", "/") in names and ("second_monitor", "/robot") in names
                and topics.get("/energy_state") == ["cricket_msgs/msg/EnergyState"]
                and topics.get("/motor_states") == ["cricket_msgs/msg/MotorStates"]
                and topics.get("/negotiation_events") == ["cricket_msgs/msg/NegotiationEvent"]
                and topics.get("/custom/energy") == ["cricket_msgs/msg/EnergyState"]
                and topics.get("/robot/motor_states") == ["cricket_msgs/msg/MotorStates"])

    # 30 s: once, under an outside load average of 9 on the 2 cores, two starting nodes and
    # their topics were not all discovered within 15 s (they were on every rerun).
    ros.spin_until(graph_ok, timeout=30, what=f"our nodes and topics in the graph: "
                   f"{ros.node.get_node_names_and_namespaces()} {ros.node.get_topic_names_and_types()}")
    pubs = ros.node.get_publishers_info_by_topic("/energy_state")
    assert pubs and pubs[0].node_name == "cricket_energy_monitor"
    q = pubs[0].qos_profile
    assert q.reliability == ReliabilityPolicy.RELIABLE and q.durability == DurabilityPolicy.VOLATILE


def test_params_file_value_is_honoured_and_visible(ros, start_node, tmp_path):
    from rcl_interfaces.srv import GetParameters

    start_node(BIN, "--ros-args", "--params-file",
               params_file(tmp_path, "cricket_energy_monitor:\n  ros__parameters:\n    publish_rate_hz: 4.0\n"))
    probe = Probe(ros)
    probe.wait_matched()
    probe.states.clear()
    t_start = time.monotonic()
    ros.spin_for(2.5)
    elapsed = time.monotonic() - t_start
    periodic = [s for s in probe.states if s.trigger == EnergyState.TRIGGER_PERIODIC]
    rate = len(periodic) / elapsed
    assert 2.5 < rate < 6.0, f"{len(periodic)} periodic states in {elapsed:.2f} s: not the file's 4 Hz"

    cli = ros.node.create_client(GetParameters, "/cricket_energy_monitor/get_parameters")
    ros.spin_until(cli.service_is_ready, timeout=10, what="the parameter service")
    fut = cli.call_async(GetParameters.Request(names=["publish_rate_hz", "motor.track.resistance_ohm"]))
    ros.spin_until(fut.done, timeout=10, what="get_parameters")
    values = [v.double_value for v in fut.result().values]
    assert values == [4.0, R_TRACK]

    # `ros2 param set` is checked against the declaration; values are read at start-up.
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import SetParameters

    setp = ros.node.create_client(SetParameters, "/cricket_energy_monitor/set_parameters")
    ros.spin_until(setp.service_is_ready, timeout=10, what="the set_parameters service")

    def set_rate(value):
        v = (ParameterValue(type=ParameterType.PARAMETER_STRING, string_value=value) if isinstance(value, str)
             else ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=value))
        f = setp.call_async(SetParameters.Request(parameters=[Parameter(name="publish_rate_hz", value=v)]))
        ros.spin_until(f.done, timeout=10, what="set_parameters")
        return f.result().results[0]

    for value, why in [("fast", ""), (50000.0, "out of range"), (8.0, "restart it with -p publish_rate_hz:=8")]:
        r = set_rate(value)
        assert not r.successful and why in r.reason, (value, r.reason)


@pytest.mark.parametrize("arg,expect", [
    ("publish_rate_hz:=fast", "expected double"),
    ("publish_rate_hz:=0.0", "out of range"),
    ("max_gap_s:=-1.0", "out of range"),
])
def test_bad_parameters_are_refused_with_one_clear_line(start_node, tmp_path, arg, expect):
    node = start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path), "-p", arg)
    code = node.proc.wait(timeout=10)
    out = node.output()
    assert code == 2, out
    errors = [line for line in out.splitlines() if line.startswith("error: ")]
    assert len(errors) == 1 and expect in errors[0] and arg.split(":=")[0] in errors[0], out


def test_nodes_on_different_domains_do_not_hear_each_other(ros, start_node, tmp_path, domain):
    other = 100 + (domain - 100 + 50) % 101
    start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path), on_domain=other)
    probe = Probe(ros)
    ros.spin_for(4.0)
    names = [n for n, _ in ros.node.get_node_names_and_namespaces()]
    assert "cricket_energy_monitor" not in names
    assert probe.states == [] and probe.motors.get_subscription_count() == 0
    # The same node on our domain is seen at once.
    start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path))
    probe.wait_matched()


def test_garbage_does_not_kill_the_node(ros, start_node, tmp_path):
    node = start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path))
    probe = Probe(ros)
    probe.wait_matched()
    good = MotorStates(name=["FL_knee"], voltage=[12.0], current=[1.0])
    good.header.stamp = stamp(1.0)
    raw = serialize_message(good)
    # Wrong-size CDR: truncated, padded with junk, and only the encapsulation header.
    for bad in (raw[: len(raw) // 2], raw[:6], raw + b"\xff" * 13, raw[:4], b"\x00\x01\x00\x00" + b"\xff" * 40):
        probe.motors.publish(bad)
    probe.events.publish(b"\x00\x01\x00\x00\x01")
    # Semantically bad: NaN, mismatched sizes, stamp going backwards.
    probe.sample(1.0, ["FL_knee"], [12.0], [1.0])
    probe.sample(1.1, ["FL_knee"], [float("nan")], [1.0])
    probe.sample(1.2, ["FL_knee", "FL_track"], [12.0], [1.0, 1.0])
    probe.sample(0.5, ["FL_knee"], [12.0], [1.0])
    probe.sample(2.0, ["FL_knee"], [12.0], [1.0])
    # Knee R = 0.5: 12 V x 1 A (mechanical 11.5 W + Joule 0.5 W) = 12 W for 1 s.
    ros.spin_until(lambda: any(abs(secs(s.last_sample) - 2.0) < 1e-9 for s in probe.states),
                   timeout=10, what="the node to go on after garbage")
    s = [s for s in probe.states if abs(secs(s.last_sample) - 2.0) < 1e-9][-1]
    assert abs(s.total_energy_j - 12.0) < 1e-9
    assert s.dropped_messages >= 3, s.dropped_messages
    assert node.alive()
    assert "dropped" in node.output()


def test_sim_time_from_clock_and_rosout(ros, start_node, tmp_path):
    from rcl_interfaces.msg import Log

    node = start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path), "-p", "use_sim_time:=true",
                      "-p", "publish_rate_hz:=10.0")
    clock = ros.node.create_publisher(Clock, "/clock", 10)
    logs = []
    ros.node.create_subscription(Log, "/rosout", logs.append,
                                 QoSProfile(depth=100, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    probe = Probe(ros)
    ros.spin_until(lambda: clock.get_subscription_count() > 0 and probe.events.get_subscription_count() > 0,
                   timeout=15, what="the node to subscribe /clock")
    sent = []
    for k in range(1, 301):  # 3 s of sim time in 10 ms steps, published in about 1.5 s
        t = 100.0 + k * 0.01
        clock.publish(Clock(clock=stamp(t)))
        sent.append(round(t, 9))
        ros.spin_for(0.005)
    ros.spin_for(0.5)
    periodic = [s for s in probe.states if s.trigger == EnergyState.TRIGGER_PERIODIC]
    stamps = [round(secs(s.header.stamp), 9) for s in periodic]
    assert stamps and all(s in sent for s in stamps), stamps[:10]
    # 10 Hz of sim time over 3 s: about 30 states, not the ~15 that 10 Hz of wall time gives.
    assert 20 <= len(stamps) <= 32, len(stamps)
    # A log line on /rosout, stamped with sim time.
    probe.event(NegotiationEvent.FRONT_REACHED, 103.0)
    ros.spin_until(lambda: any(l.name == "cricket_energy_monitor" and "FrontReached" in l.msg for l in logs),
                   timeout=10, what="the node's log on /rosout")
    line = [l for l in logs if "FrontReached" in l.msg][-1]
    assert line.level == Log.INFO and abs(secs(line.stamp) - 103.0) < 0.05
    assert node.alive()


def test_sigterm_shuts_down_cleanly(ros, start_node, tmp_path):
    node = start_node(BIN, "--ros-args", "--params-file", params_file(tmp_path))
    probe = Probe(ros)
    probe.wait_matched()
    assert node.stop(signal.SIGTERM) == 0
    assert "SIGTERM" in node.output()
    ros.spin_until(lambda: "cricket_energy_monitor" not in [n for n, _ in ros.node.get_node_names_and_namespaces()],
                   timeout=10, what="the node to leave the graph")


def test_bad_domain_id_is_one_clear_line(tmp_path):
    import subprocess

    from conftest import BIN_DIR

    env = dict(os.environ, ROS_DOMAIN_ID="999")
    r = subprocess.run([str(BIN_DIR / BIN), "--ros-args", "--params-file", params_file(tmp_path)],
                       env=env, capture_output=True, text=True, timeout=10)
    assert r.returncode == 2
    assert r.stderr.strip().splitlines()[-1].startswith("error: ") and "ROS_DOMAIN_ID" in r.stderr
