"""Bags of `cricket bag` against independent ROS 2 tooling (issue 8).

- Bags recorded by `cricket bag record` from rclpy publishers read with the `rosbags`
  package and with `mcap` + `mcap-ros2-support`, every message decoding to the values sent;
  1 kHz joint states recorded with no loss.
- A bag written by the `rosbags` writer plays through `cricket bag play` into an rclpy
  subscriber: values, order, timing and /clock.
- Truncated, SIGKILLed and garbage bags: `info` and `play` say what is wrong and how much is
  readable (checked against the `mcap` stream reader), nothing panics.

Needs rclpy (Jazzy wheels), rosbags, mcap, mcap-ros2-support, and the `cricket` binary
(in `CRICKET_BIN_DIR`, default target/debug).
"""
from __future__ import annotations

import json
import os
import random
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

rclpy = pytest.importorskip("rclpy")
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from std_msgs.msg import Float64  # noqa: E402

from mcap.reader import make_reader  # noqa: E402
from mcap.stream_reader import StreamReader  # noqa: E402
from mcap.records import Message as McapMessage  # noqa: E402
from mcap_ros2.decoder import DecoderFactory  # noqa: E402
from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime  # noqa: E402
from rosbags.rosbag2 import Reader, StoragePlugin, Writer  # noqa: E402
from rosbags.typesys import Stores, get_typestore  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CRICKET = Path(os.environ.get("CRICKET_BIN_DIR", ROOT / "target" / "debug")) / "cricket"
TYPESTORE = get_typestore(Stores.ROS2_JAZZY)
JOINTS = [f"j{k}" for k in range(12)]


@pytest.fixture(scope="module", autouse=True)
def bag_domain():
    """A DDS domain of our own, so parallel suites do not hear each other."""
    old = os.environ.get("ROS_DOMAIN_ID")
    os.environ["ROS_DOMAIN_ID"] = str(random.Random(os.getpid()).randint(60, 99))
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    rclpy.init()
    yield
    rclpy.shutdown()
    if old is None:
        os.environ.pop("ROS_DOMAIN_ID", None)
    else:
        os.environ["ROS_DOMAIN_ID"] = old


def cricket(*args, **kw):
    return subprocess.run([str(CRICKET), *map(str, args)], capture_output=True, text=True, timeout=120, **kw)


def joint_state(i: int) -> JointState:
    m = JointState()
    m.header.stamp.sec, m.header.stamp.nanosec = i // 1000, (i % 1000) * 1_000_000
    m.header.frame_id = "base_link"
    m.name = JOINTS
    m.position = [i + 0.5 * k for k in range(12)]
    m.velocity = [0.1 * k - i for k in range(12)]
    m.effort = [float(i) * 1e-3] * 12
    return m


def check_joint_state(i: int, position, velocity, effort, stamp_sec, stamp_nsec, names):
    assert (stamp_sec, stamp_nsec) == (i // 1000, (i % 1000) * 1_000_000)
    assert list(names) == JOINTS
    assert list(position) == [i + 0.5 * k for k in range(12)]
    assert list(velocity) == [0.1 * k - i for k in range(12)]
    assert list(effort) == [float(i) * 1e-3] * 12


def mcap_file(bag: Path) -> Path:
    return next(bag.glob("*.mcap")) if bag.is_dir() else bag


def spin_until(node, cond, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end and not cond():
        rclpy.spin_once(node, timeout_sec=0.01)
    return cond()


def start_recorder(out: Path, *topics):
    return subprocess.Popen([str(CRICKET), "bag", "record", "-o", str(out), *topics],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def publish_joint_states(node, n: int, rate_hz: float, recorder_topics=("/joint_states", "/energy")):
    """Wait for the recorder's subscriptions, then publish n JointState at rate_hz and a
    Float64 every 100th."""
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
    js = node.create_publisher(JointState, "/joint_states", qos)
    en = node.create_publisher(Float64, "/energy", 10)
    assert spin_until(node, lambda: js.get_subscription_count() > 0 and en.get_subscription_count() > 0, 20.0), \
        "recorder never subscribed"
    time.sleep(0.5)  # the first samples after matching can take ~100 ms (platform facts)
    t0 = time.monotonic()
    for i in range(n):
        js.publish(joint_state(i))
        if i % 100 == 0:
            en.publish(Float64(data=i * 0.25))
        target = t0 + (i + 1) / rate_hz
        while time.monotonic() < target:
            pass
    return time.monotonic() - t0


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """3000 JointState at 1 kHz and 30 Float64, recorded by `cricket bag record`."""
    out = tmp_path_factory.mktemp("rec") / "neg"
    rec = start_recorder(out, "/joint_states", "/energy")
    node = rclpy.create_node("bag_test_publisher")
    try:
        elapsed = publish_joint_states(node, 3000, 1000.0)
        time.sleep(1.0)
    finally:
        rec.send_signal(signal.SIGINT)
        stdout, stderr = rec.communicate(timeout=30)
        node.destroy_node()
    assert rec.returncode == 0, stderr
    stats = json.loads(stdout)
    print(f"\nrecorded {stats['messages']} messages; publisher took {elapsed:.3f} s for 3000 at 1 kHz; {stats}")
    return out, stats


def test_recorder_keeps_up_with_1khz_and_writes_jazzy_metadata(recorded):
    bag, stats = recorded
    assert stats["stopped_by"] == "SIGINT"
    assert stats["topics"] == {"/joint_states": 3000, "/energy": 30}, "no loss at 1 kHz, reliable"
    import yaml
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["version"] == 9 and meta["storage_identifier"] == "mcap" and meta["ros_distro"] == "jazzy"
    assert meta["message_count"] == 3030
    topics = {t["topic_metadata"]["name"]: t for t in meta["topics_with_message_count"]}
    assert topics["/joint_states"]["message_count"] == 3000
    assert topics["/joint_states"]["topic_metadata"]["type"] == "sensor_msgs/msg/JointState"
    qos = topics["/joint_states"]["topic_metadata"]["offered_qos_profiles"]
    assert isinstance(qos, list) and qos[0]["reliability"] == "reliable"
    # The RIHS01 hash the rclpy publisher announced, as rosbags computes it independently.
    for name, ty in (("/joint_states", "sensor_msgs/msg/JointState"), ("/energy", "std_msgs/msg/Float64")):
        assert topics[name]["topic_metadata"]["type_description_hash"] == TYPESTORE.hash_rihs01(ty)


def test_rosbags_reads_every_value(recorded):
    bag, _ = recorded
    with Reader(bag) as r:
        assert r.message_count == 3030
        conns = {c.topic: c for c in r.connections}
        assert conns["/joint_states"].msgtype == "sensor_msgs/msg/JointState"
        q = conns["/joint_states"].ext.offered_qos_profiles[0]
        assert q.reliability == QosReliability.RELIABLE and q.durability == QosDurability.VOLATILE
        i = e = 0
        last_t = 0
        for conn, t, raw in r.messages():
            assert t >= last_t
            last_t = t
            m = TYPESTORE.deserialize_cdr(raw, conn.msgtype)
            if conn.topic == "/joint_states":
                check_joint_state(i, m.position, m.velocity, m.effort, m.header.stamp.sec, m.header.stamp.nanosec, m.name)
                assert m.header.frame_id == "base_link"
                i += 1
            else:
                assert m.data == e * 100 * 0.25
                e += 1
        assert (i, e) == (3000, 30)
    # A lone .mcap (no metadata.yaml beside it) reads the same: the file carries its own.
    with Reader(mcap_file(bag)) as r:
        assert r.message_count == 3030
        assert {c.topic: c.msgcount for c in r.connections} == {"/joint_states": 3000, "/energy": 30}


def test_mcap_ros2_support_decodes_every_value_and_the_file_has_indexes(recorded):
    bag, _ = recorded
    with open(mcap_file(bag), "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        assert reader.get_header().profile == "ros2"
        summary = reader.get_summary()
        assert summary.statistics.message_count == 3030
        assert summary.chunk_indexes, "chunk indexes in the summary"
        schemas = {s.name: s for s in summary.schemas.values()}
        js = schemas["sensor_msgs/msg/JointState"]
        assert js.encoding == "ros2msg"
        assert "=" * 80 + "\nMSG: std_msgs/Header\n" in js.data.decode()
        assert "MSG: builtin_interfaces/Time" in js.data.decode()
        for ch in summary.channels.values():
            assert ch.message_encoding == "cdr"
            assert "offered_qos_profiles" in ch.metadata
            assert ch.metadata["topic_type_hash"] == TYPESTORE.hash_rihs01(summary.schemas[ch.schema_id].name)
        i = 0
        for schema, channel, message, ros in reader.iter_decoded_messages(topics=["/joint_states"]):
            check_joint_state(i, ros.position, ros.velocity, ros.effort, ros.header.stamp.sec,
                              ros.header.stamp.nanosec, ros.name)
            i += 1
        assert i == 3000


def test_cricket_info_matches_rosbags(recorded):
    bag, _ = recorded
    r = cricket("bag", "info", bag, "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    with Reader(bag) as rb:
        assert info["messages"] == rb.message_count
        assert info["start_ns"] == rb.start_time and info["end_ns"] == rb.end_time - 1 or info["end_ns"] == rb.end_time
        counts = {c.topic: c.msgcount for c in rb.connections}
    assert {t["name"]: t["count"] for t in info["topics"]} == counts
    assert info["problems"] == [] and info["finished"]
    text = cricket("bag", "info", bag).stdout
    assert "Topic: /joint_states | Type: sensor_msgs/msg/JointState | Count: 3000 | Serialization Format: cdr" in text


def rosbags_bag(path: Path, n: int, period_ns: int) -> int:
    """A bag written by the rosbags writer (rclpy-side tooling): n JointState, period_ns apart."""
    t0 = 1_700_000_000_000_000_000
    JS = TYPESTORE.types["sensor_msgs/msg/JointState"]
    Header = TYPESTORE.types["std_msgs/msg/Header"]
    Time = TYPESTORE.types["builtin_interfaces/msg/Time"]
    import numpy as np
    qos = Qos(QosHistory.KEEP_LAST, 10, QosReliability.RELIABLE, QosDurability.VOLATILE, QosTime(0, 0),
              QosTime(0, 0), QosLiveliness.AUTOMATIC, QosTime(0, 0), False)
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as w:
        conn = w.add_connection("/joint_states", "sensor_msgs/msg/JointState", typestore=TYPESTORE,
                                offered_qos_profiles=[qos])
        for i in range(n):
            m = JS(header=Header(stamp=Time(sec=i // 1000, nanosec=(i % 1000) * 1_000_000), frame_id="base_link"),
                   name=JOINTS, position=np.array([i + 0.5 * k for k in range(12)]),
                   velocity=np.array([0.1 * k - i for k in range(12)]), effort=np.array([float(i) * 1e-3] * 12))
            w.write(conn, t0 + i * period_ns, TYPESTORE.serialize_cdr(m, "sensor_msgs/msg/JointState"))
    return t0


def test_a_rosbags_written_bag_plays_into_rclpy_with_timing_and_clock(tmp_path):
    bag = tmp_path / "from_rosbags"
    n, period = 200, 10_000_000  # 100 Hz for 2 s
    t0 = rosbags_bag(bag, n, period)
    node = rclpy.create_node("bag_test_listener")
    got, arrivals, clocks = [], [], []
    node.create_subscription(JointState, "/joint_states",
                             lambda m: (got.append(m), arrivals.append(time.monotonic())),
                             QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
    node.create_subscription(Clock, "/clock", lambda c: clocks.append(c.clock.sec * 10**9 + c.clock.nanosec), 10)
    player = subprocess.Popen([str(CRICKET), "bag", "play", str(bag), "--wait-for-subscribers", "--delay", "1.0"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        spin_until(node, lambda: player.poll() is not None and len(got) >= n, 30.0)
        spin_until(node, lambda: False, 0.3)
    finally:
        stdout, stderr = player.communicate(timeout=30)
        node.destroy_node()
    assert player.returncode == 0, stderr
    assert "panicked" not in stderr
    out = json.loads(stdout)
    assert out["published"] == n and out["clock"] == "synthesized"
    assert len(got) == n
    for i, m in enumerate(got):
        check_joint_state(i, m.position, m.velocity, m.effort, m.header.stamp.sec, m.header.stamp.nanosec, m.name)
    # Recorded timing: 199 periods of 10 ms.
    span = arrivals[-1] - arrivals[0]
    assert abs(span - (n - 1) * period / 1e9) < 0.25, span
    # /clock on the bag's time line, never backwards, near the 40 Hz default.
    assert clocks and all(b >= a for a, b in zip(clocks, clocks[1:]))
    assert t0 <= clocks[0] and clocks[-1] <= t0 + (n - 1) * period
    assert 40 <= len(clocks) <= 120, len(clocks)


def complete_chunk_messages(data: bytes) -> int:
    """Messages the python mcap stream reader gets out of a (possibly cut) file before it
    fails: every message of every complete chunk (a chunk is only decompressed whole)."""
    import io
    n = 0
    try:
        for rec in StreamReader(io.BytesIO(data)).records:
            if isinstance(rec, McapMessage):
                n += 1
    except Exception:  # noqa: BLE001 - the cut, in whatever form the reader meets it
        pass
    return n


def test_truncated_bag_info_and_play_say_what_is_readable(recorded, tmp_path):
    bag, _ = recorded
    data = mcap_file(bag).read_bytes()
    for frac in (0.3, 0.6, 0.95):
        cut = tmp_path / f"cut_{int(frac * 100)}.mcap"
        cut.write_bytes(data[: int(len(data) * frac)])
        expected = complete_chunk_messages(cut.read_bytes())
        r = cricket("bag", "info", cut, "--json")
        assert "panicked" not in r.stderr
        if expected == 0:
            assert r.returncode == 2 and r.stderr.startswith("error: ")
            continue
        assert r.returncode == 0, r.stderr
        info = json.loads(r.stdout)
        assert info["messages"] == expected, (frac, info["messages"], expected)
        assert not info["finished"] and any("readable before it" in p for p in info["problems"])
        text = cricket("bag", "info", cut).stdout
        assert "DAMAGED or UNFINISHED" in text
        p = cricket("bag", "play", cut, "--rate", "50", "--clock-rate", "0")
        assert p.returncode == 0 and "warning:" in p.stderr and "panicked" not in p.stderr
        assert json.loads(p.stdout)["published"] == expected


def test_garbage_and_missing_bags_are_one_line_errors(tmp_path):
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(bytes(random.Random(1).randrange(256) for _ in range(4096)))
    for target in (junk, tmp_path / "missing", tmp_path):
        for sub in ("info", "play"):
            r = cricket("bag", sub, target)
            assert r.returncode == 2, (sub, target, r.stdout, r.stderr)
            assert r.stderr.startswith("error: ") and len(r.stderr.strip().splitlines()) == 1, r.stderr
            assert "panicked" not in r.stderr


def test_sigkilled_recorder_leaves_a_bag_readable_to_its_last_chunk(tmp_path):
    out = tmp_path / "killed"
    rec = start_recorder(out, "/joint_states", "/energy")
    node = rclpy.create_node("bag_test_killer")
    try:
        publish_joint_states(node, 2500, 1000.0)
        time.sleep(0.3)
    finally:
        rec.send_signal(signal.SIGKILL)
        rec.communicate(timeout=30)
        node.destroy_node()
    assert not (out / "metadata.yaml").exists()
    expected = complete_chunk_messages(mcap_file(out).read_bytes())
    assert expected >= 1000, "chunks close before their first message is bag_writer.max_loss_s (1 s) old"
    r = cricket("bag", "info", out, "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["messages"] == expected
    assert any("no metadata.yaml" in p for p in info["problems"])


def big_state(i: int, width: int) -> JointState:
    """A JointState of `width` joints (24 width bytes of arrays), stamped with its index."""
    m = JointState()
    m.header.stamp.sec, m.header.stamp.nanosec = i // 1000, (i % 1000) * 1_000_000
    m.header.frame_id = "big"
    m.name = []
    m.position = [float(i)] * width
    m.velocity = [0.5] * width
    m.effort = [-0.5] * width
    return m


def stamp_index(m) -> int:
    return m.header.stamp.sec * 1000 + m.header.stamp.nanosec // 1_000_000


def test_sigkill_at_a_random_moment_loses_at_most_the_bound_and_reindex_makes_it_whole(tmp_path):
    """Issue 20: a recorder killed with SIGKILL at a random moment loses at most
    bag_writer.max_loss_s or max_loss_bytes of messages (params/bag.yaml), counted against
    what an rclpy subscriber received over the same interval; after `cricket bag reindex`
    the standard `mcap` reader and `rosbags` read the whole bag and agree with metadata.yaml.
    Two streams: 200 Hz small joint states (the time bound acts) and 40 Hz states of
    48 KB (about 2 MB/s: the byte bound acts)."""
    import yaml
    writer = yaml.safe_load((ROOT / "params" / "bag.yaml").read_text())["/**"]["ros__parameters"]["bag_writer"]
    max_loss_s, max_loss_bytes = writer["max_loss_s"], writer["max_loss_bytes"]
    rng = random.Random()
    kill_after = rng.uniform(2.0, 6.0)
    out = tmp_path / "killed"
    rec = start_recorder(out, "/joint_states", "/big")
    node = rclpy.create_node("bag_test_sigkill")
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
    small = node.create_publisher(JointState, "/joint_states", qos)
    big = node.create_publisher(JointState, "/big", qos)
    received = {"/joint_states": {}, "/big": {}}  # index -> (receive time, CDR bytes)
    from rclpy.serialization import serialize_message

    def listen(topic):
        def cb(m):
            received[topic][stamp_index(m)] = (time.monotonic(), len(serialize_message(m)))
        return cb

    node.create_subscription(JointState, "/joint_states", listen("/joint_states"), qos)
    node.create_subscription(JointState, "/big", listen("/big"), qos)
    try:
        assert spin_until(node, lambda: small.get_subscription_count() >= 2 and big.get_subscription_count() >= 2, 20.0), \
            "recorder never subscribed"
        spin_until(node, lambda: False, 0.5)
        t0 = time.monotonic()
        killed_at = None
        i = 0
        while time.monotonic() - t0 < kill_after + 1.0:
            small.publish(joint_state(i))
            if i % 5 == 0:
                big.publish(big_state(i, 2000))
            i += 1
            if killed_at is None and time.monotonic() - t0 >= kill_after:
                rec.send_signal(signal.SIGKILL)
                killed_at = time.monotonic()
            target = t0 + i / 200.0
            while time.monotonic() < target:
                rclpy.spin_once(node, timeout_sec=max(0.0, target - time.monotonic()))
        spin_until(node, lambda: False, 0.5)
    finally:
        if rec.poll() is None:
            rec.send_signal(signal.SIGKILL)
        rec.communicate(timeout=30)
        node.destroy_node()
    assert not (out / "metadata.yaml").exists()

    r = cricket("bag", "info", out, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["needs_reindex"]
    r = cricket("bag", "reindex", out, "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["files"][0]["rewritten"], report

    # Both standard readers read the reindexed bag through, and agree with metadata.yaml.
    in_mcap = {"/joint_states": set(), "/big": set()}
    with open(mcap_file(out), "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        assert summary is not None and summary.chunk_indexes and summary.statistics is not None
        for _, channel, _, msg in reader.iter_decoded_messages():
            in_mcap[channel.topic].add(stamp_index(msg))
    in_rosbags = {"/joint_states": set(), "/big": set()}
    with Reader(out) as rb:
        meta_counts = {c.topic: c.msgcount for c in rb.connections}
        for conn, _, raw in rb.messages():
            in_rosbags[conn.topic].add(stamp_index(TYPESTORE.deserialize_cdr(raw, conn.msgtype)))
    assert in_mcap == in_rosbags
    assert meta_counts == {t: len(v) for t, v in in_mcap.items()}
    assert summary.statistics.message_count == report["messages"] == sum(meta_counts.values())

    # Lost: received by rclpy after the recorder's first message and before the kill, but not
    # in the bag. Each is younger than max_loss_s at the kill, and together within max_loss_bytes.
    lost, lost_bytes, oldest = 0, 0, 0.0
    for topic, got in received.items():
        kept = in_mcap[topic]
        assert kept, f"nothing of {topic} in the bag"
        assert kept <= set(got), f"{topic}: the bag has messages rclpy never saw"
        first = min(kept)
        for k, (t, size) in got.items():
            if k >= first and t <= killed_at and k not in kept:
                lost += 1
                lost_bytes += size
                oldest = max(oldest, killed_at - t)
    print(f"\nSIGKILL {kill_after:.2f} s into the run: kept {report['messages']} messages, lost {lost} "
          f"({lost_bytes} bytes), the oldest lost received {oldest:.3f} s before the kill")
    assert oldest <= max_loss_s, f"lost a message received {oldest:.3f} s before the kill"
    assert lost_bytes <= max_loss_bytes, lost_bytes


ENERGY_FIELDS = ("trigger", "negotiation", "whole_window_open", "whole_window_start", "whole_energy_j",
                 "rear_window_open", "rear_window_start", "rear_energy_j", "total_energy_j", "power_w",
                 "motor_names", "motor_energy_j", "last_sample", "dropped_messages")


def energy_key(s):
    """Every field of an EnergyState but its header (stamped by the node's clock)."""
    def norm(v):
        if hasattr(v, "sec") and hasattr(v, "nanosec"):
            return (v.sec, v.nanosec)
        if isinstance(v, (list, tuple)) or type(v).__name__ == "array":
            return tuple(v)
        return v
    return tuple(norm(getattr(s, f)) for f in ENERGY_FIELDS)


def test_replay_into_a_fresh_energy_monitor_reproduces_its_energy_states(ros, start_node, domain, tmp_path):
    """Record a negotiation's inputs and the energy monitor's output; play the inputs into a
    fresh monitor: its event-triggered states and its final state equal the recorded ones."""
    msgs = pytest.importorskip("cricket_msgs.msg")
    from rclpy.serialization import deserialize_message
    from std_msgs.msg import Header
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    pf = tmp_path / "monitor.yaml"
    pf.write_text("/**:\n  ros__parameters:\n    motor:\n      leg: {resistance_ohm: 0.5}\n"
                  "      track: {resistance_ohm: 0.2}\n")
    names = ["FL_knee", "FL_track", "RR_knee", "RR_track"]
    first = start_node("cricket_energy_monitor", "--ros-args", "--params-file", str(pf))
    bag = tmp_path / "negotiation"
    topics = ["/motor_states", "/negotiation_events", "/energy_state"]
    rec = subprocess.Popen([str(CRICKET), "bag", "record", "-o", str(bag), *topics], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    n = ros.node
    motors = n.create_publisher(msgs.MotorStates, "/motor_states", QoSProfile(depth=1000))
    events = n.create_publisher(msgs.NegotiationEvent, "/negotiation_events", 10)
    try:
        ros.spin_until(lambda: motors.get_subscription_count() >= 2 and events.get_subscription_count() >= 2
                       and n.count_subscribers("/energy_state") >= 1 and n.count_publishers("/energy_state") >= 1,
                       timeout=20, what="the monitor and the recorder on every topic")
        ros.spin_for(1.0)  # the recorder subscribes to /energy_state at its next discovery tick
        rng = random.Random(8)
        dt, count = 0.005, 400
        plan = {100: msgs.NegotiationEvent.FRONT_REACHED, 200: msgs.NegotiationEvent.REAR_REACHED,
                360: msgs.NegotiationEvent.FINISHED}
        t0 = time.monotonic()
        for k in range(count):
            t = 20.0 + k * dt
            m = msgs.MotorStates()
            m.header.stamp.sec, m.header.stamp.nanosec = int(t), int(round((t - int(t)) * 1e9))
            m.name = names
            m.voltage = [rng.uniform(-24, 24) for _ in names]
            m.current = [rng.uniform(-3, 3) for _ in names]
            motors.publish(m)
            if k in plan:
                # Events well apart from samples in the recording and so in the replay: DDS
                # does not order messages across topics, and the monitor takes whichever is
                # pending first. 15 ms after the sample, then 30 ms before the next one.
                time.sleep(0.015)
                e = msgs.NegotiationEvent(header=Header(), event=plan[k], detail="bag test")
                e.header.stamp.sec, e.header.stamp.nanosec = int(t), int(round((t - int(t)) * 1e9)) + 1000
                events.publish(e)
                time.sleep(0.03)
                t0 += 0.045
            while time.monotonic() < t0 + (k + 1) * dt:
                pass
        ros.spin_for(1.5)
    finally:
        rec.send_signal(signal.SIGINT)
        out, err = rec.communicate(timeout=30)
    assert rec.returncode == 0, err
    first.stop()
    recorded = []
    with Reader(bag) as r:
        for conn, t, raw in r.messages():
            if conn.topic == "/energy_state":
                recorded.append(deserialize_message(raw, msgs.EnergyState))
    assert json.loads(out)["topics"]["/motor_states"] == 400
    rec_events = [energy_key(s) for s in recorded if s.trigger == msgs.EnergyState.TRIGGER_EVENT]
    assert len(rec_events) == 3, rec_events
    final = energy_key(recorded[-1])

    got = []
    n.create_subscription(msgs.EnergyState, "/energy_state", got.append, 100)
    start_node("cricket_energy_monitor", "--ros-args", "--params-file", str(pf))
    ros.spin_until(lambda: len(got) > 0, timeout=15, what="the fresh monitor")
    player = subprocess.Popen([str(CRICKET), "bag", "play", str(bag), "--topics", "/motor_states",
                               "/negotiation_events", "--wait-for-subscribers", "--delay", "0.5"],
                              env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ros.spin_until(lambda: player.poll() is not None, timeout=60, what="the player to finish")
    ros.spin_for(1.5)
    out, err = player.communicate(timeout=10)
    assert player.returncode == 0, err
    assert json.loads(out)["published"] == 403
    replayed_events = [energy_key(s) for s in got if s.trigger == msgs.EnergyState.TRIGGER_EVENT]
    assert replayed_events == rec_events
    assert energy_key(got[-1])[1:] == final[1:]


def test_record_with_sim_time_logs_on_the_clock_timeline(tmp_path):
    out = tmp_path / "simtime"
    rec = subprocess.Popen([str(CRICKET), "bag", "record", "-o", str(out), "--use-sim-time", "/energy"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    node = rclpy.create_node("bag_test_sim")
    clock = node.create_publisher(Clock, "/clock", 10)
    energy = node.create_publisher(Float64, "/energy", 100)
    sent = []
    try:
        assert spin_until(node, lambda: energy.get_subscription_count() > 0 and clock.get_subscription_count() > 0, 20.0)
        time.sleep(0.5)
        for k in range(200):
            ns = 100 * 10**9 + k * 10_000_000
            c = Clock()
            c.clock.sec, c.clock.nanosec = ns // 10**9, ns % 10**9
            clock.publish(c)
            time.sleep(0.002)
            energy.publish(Float64(data=float(k)))
            sent.append(ns)
            time.sleep(0.003)
        time.sleep(0.5)
    finally:
        rec.send_signal(signal.SIGTERM)  # as `cricket negotiate` stops it
        stdout, stderr = rec.communicate(timeout=30)
        node.destroy_node()
    assert rec.returncode == 0, stderr
    assert json.loads(stdout)["stopped_by"] == "SIGTERM"
    assert (out / "metadata.yaml").exists()
    with Reader(out) as r:
        got = [(t, TYPESTORE.deserialize_cdr(raw, c.msgtype).data) for c, t, raw in r.messages()]
    assert len(got) == 200
    on_time = 0
    for t, k in got:
        k = int(k)
        # The clock current when the message arrived: its own (published 2 ms before it),
        # never a later one; DDS does not order the two topics, so under load a clock may
        # arrive after the message and the one before it is current (at most a few ticks).
        assert t in sent[max(0, k - 3): k + 1], (k, t, sent[k])
        on_time += t == sent[k]
    assert on_time >= 150, on_time


def play_into_listener(bag: Path, n_expected: int, *args, stop_after=None):
    node = rclpy.create_node("bag_test_play_listener")
    got, arrivals = [], []
    node.create_subscription(JointState, "/joint_states",
                             lambda m: (got.append(m.position[0]), arrivals.append(time.monotonic())),
                             QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
    player = subprocess.Popen([str(CRICKET), "bag", "play", str(bag), "--wait-for-subscribers", "--delay", "1.0", *args],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        if stop_after is None:
            spin_until(node, lambda: player.poll() is not None and len(got) >= n_expected, 30.0)
        else:
            spin_until(node, lambda: len(got) >= stop_after, 30.0)
            player.send_signal(signal.SIGINT)
            spin_until(node, lambda: player.poll() is not None, 10.0)
        spin_until(node, lambda: False, 0.3)
    finally:
        stdout, stderr = player.communicate(timeout=30)
        node.destroy_node()
    assert player.returncode == 0, stderr
    return got, arrivals, json.loads(stdout)


def test_play_rate_scales_the_recorded_timing(tmp_path):
    bag = tmp_path / "rate"
    rosbags_bag(bag, 200, 10_000_000)  # 1.99 s of bag time
    got, arrivals, out = play_into_listener(bag, 200, "--rate", "4")
    assert got == [float(i) for i in range(200)]
    span = arrivals[-1] - arrivals[0]
    assert abs(span - 1.99 / 4) < 0.15, span


def test_play_loop_starts_again_until_interrupted(tmp_path):
    bag = tmp_path / "loop"
    rosbags_bag(bag, 50, 10_000_000)  # 0.49 s a pass
    got, _, out = play_into_listener(bag, 0, "--loop", stop_after=120)
    assert out["interrupted"] and out["published"] >= 120
    # Every pass is the whole bag in order: 0..49, 0..49, ...
    assert got[: 100] == [float(i % 50) for i in range(100)]


MODE_FIELDS = ("mode", "gait", "trigger", "stop_kind", "reason", "e_rw_j", "e_rr_j", "t_wb_j", "t_rb_j", "step_height_m")


def test_replay_into_a_fresh_transition_node_reproduces_its_mode_messages(ros, start_node, domain, tmp_path):
    """Record a negotiation's inputs to the transition node and its locomotion modes; play the
    inputs into a fresh transition node: it publishes the same modes with the same numbers."""
    msgs = pytest.importorskip("cricket_msgs.msg")
    from nav_msgs.msg import Odometry
    from rclpy.qos import DurabilityPolicy
    from rclpy.serialization import deserialize_message
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    th = tmp_path / "thresholds.yaml"
    th.write_text("/**:\n  ros__parameters:\n    thresholds:\n      method: \"bag test\"\n"
                  "      heights_m: [0.1, 0.3]\n      whole_body_energy_j: [500.0, 500.0]\n"
                  "      whole_body_duration_s: [40.0, 40.0]\n      whole_body_min_margin_m: [0.02, 0.02]\n"
                  "      rear_body_energy_j: [8.0, 12.0]\n      rear_body_duration_s: [15.0, 15.0]\n"
                  "      rear_body_min_margin_m: [0.02, 0.02]\n")
    args = ("--ros-args", "-p", f"thresholds_file:={th}")
    first = start_node("cricket_transition", *args)
    bag = tmp_path / "transition"
    inputs = ["/step_description", "/energy_state", "/negotiation_events", "/odom"]
    rec = subprocess.Popen([str(CRICKET), "bag", "record", "-o", str(bag), *inputs, "/locomotion_mode"], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    n = ros.node
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
    step = n.create_publisher(msgs.StepDescription, "/step_description", latched)
    energy = n.create_publisher(msgs.EnergyState, "/energy_state", 10)
    events = n.create_publisher(msgs.NegotiationEvent, "/negotiation_events", 10)
    odom = n.create_publisher(Odometry, "/odom", 10)
    pubs = (step, energy, events, odom)
    try:
        ros.spin_until(lambda: all(p.get_subscription_count() >= 2 for p in pubs)
                       and n.count_publishers("/locomotion_mode") >= 1, timeout=20,
                       what="the transition node and the recorder on every topic")
        ros.spin_for(1.0)  # the recorder subscribes to /locomotion_mode at its next discovery tick
        step.publish(msgs.StepDescription(height_m=0.2, riser_x_m=1.0, depth_m=1.0, width_m=1.0))
        ros.spin_for(0.2)
        for k in range(60):
            o = Odometry()
            o.pose.pose.position.x = 0.5 + 0.01 * k
            odom.publish(o)
            if k == 5:
                events.publish(msgs.NegotiationEvent(event=msgs.NegotiationEvent.FRONT_REACHED, detail="bag test"))
            if k == 15:
                events.publish(msgs.NegotiationEvent(event=msgs.NegotiationEvent.REAR_REACHED, detail="bag test"))
            e = msgs.EnergyState(trigger=msgs.EnergyState.TRIGGER_PERIODIC, negotiation=1)
            e.whole_window_open = k >= 5
            e.whole_energy_j = 0.5 * max(0, k - 5)
            e.rear_window_open = k >= 15
            e.rear_energy_j = 0.4 * max(0, k - 15)
            energy.publish(e)
            ros.spin_for(0.02)
        ros.spin_for(1.0)
    finally:
        rec.send_signal(signal.SIGINT)
        out, err = rec.communicate(timeout=30)
    assert rec.returncode == 0, err
    first.stop()
    with Reader(bag) as r:
        recorded = [deserialize_message(raw, msgs.LocomotionMode) for c, t, raw in r.messages()
                    if c.topic == "/locomotion_mode"]
    key = lambda m: tuple(getattr(m, f) for f in MODE_FIELDS)  # noqa: E731
    assert [m.mode for m in recorded][:2] == [msgs.LocomotionMode.ROLLING, msgs.LocomotionMode.PREPARING], \
        [key(m) for m in recorded]
    # E_Rr reaches T_rb(0.2 m) = 10 J long before E_Rw nears 500 J: the typed trigger says so.
    L = msgs.LocomotionMode
    assert [(m.trigger, m.stop_kind) for m in recorded[:2]] == [(L.TRIGGER_NONE, L.STOP_NONE), (L.TRIGGER_REAR_BODY, L.STOP_NONE)]

    got = []
    n.create_subscription(msgs.LocomotionMode, "/locomotion_mode", got.append, latched)
    start_node("cricket_transition", *args)
    ros.spin_until(lambda: len(got) > 0, timeout=15, what="the fresh transition node")
    player = subprocess.Popen([str(CRICKET), "bag", "play", str(bag), "--topics", *inputs,
                               "--wait-for-subscribers", "--delay", "0.5"],
                              env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ros.spin_until(lambda: player.poll() is not None, timeout=60, what="the player to finish")
    ros.spin_for(1.0)
    pout, perr = player.communicate(timeout=10)
    assert player.returncode == 0, perr
    assert [key(m) for m in got] == [key(m) for m in recorded]


def test_a_bag_with_its_own_clock_replays_that_clock(tmp_path):
    """A bag recorded from a simulation carries /clock: play republishes it as recorded
    (sim time), interleaved with the other topics, instead of synthesizing one."""
    bag = tmp_path / "with_clock"
    t0 = 1_700_000_000_000_000_000
    JS = TYPESTORE.types["sensor_msgs/msg/JointState"]
    ClockT = TYPESTORE.types["rosgraph_msgs/msg/Clock"]
    Time = TYPESTORE.types["builtin_interfaces/msg/Time"]
    Header = TYPESTORE.types["std_msgs/msg/Header"]
    import numpy as np
    with Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP) as w:
        cc = w.add_connection("/clock", "rosgraph_msgs/msg/Clock", typestore=TYPESTORE)
        jc = w.add_connection("/joint_states", "sensor_msgs/msg/JointState", typestore=TYPESTORE)
        for k in range(50):
            sim = Time(sec=7, nanosec=k * 10_000_000)
            w.write(cc, t0 + k * 20_000_000, TYPESTORE.serialize_cdr(ClockT(clock=sim), "rosgraph_msgs/msg/Clock"))
            m = JS(header=Header(stamp=sim, frame_id=""), name=["a"], position=np.array([float(k)]),
                   velocity=np.array([], dtype=np.float64), effort=np.array([], dtype=np.float64))
            w.write(jc, t0 + k * 20_000_000 + 5_000_000, TYPESTORE.serialize_cdr(m, "sensor_msgs/msg/JointState"))
    node = rclpy.create_node("bag_test_clock_listener")
    seen = []
    node.create_subscription(Clock, "/clock", lambda c: seen.append(("clock", c.clock.nanosec)), 100)
    node.create_subscription(JointState, "/joint_states", lambda m: seen.append(("js", m.header.stamp.nanosec)),
                             QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
    player = subprocess.Popen([str(CRICKET), "bag", "play", str(bag), "--wait-for-subscribers", "--delay", "1.0"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        spin_until(node, lambda: player.poll() is not None and len(seen) >= 100, 30.0)
        spin_until(node, lambda: False, 0.3)
    finally:
        stdout, stderr = player.communicate(timeout=30)
        node.destroy_node()
    assert player.returncode == 0, stderr
    out = json.loads(stdout)
    assert out["clock"] == "replayed from the bag" and out["published"] == 100 and out["clock_messages"] == 0
    clocks = [v for kind, v in seen if kind == "clock"]
    assert clocks == [k * 10_000_000 for k in range(50)]
    # Every joint state arrives after the clock tick recorded just before it.
    for i, (kind, v) in enumerate(seen):
        if kind == "js":
            assert ("clock", v) in seen[:i]
