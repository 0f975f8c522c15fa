"""Soak benchmark of the live graph (issue 20), run by `scripts/soak`.

The graph runs in real time (`cricket launch --respawn`) with `cricket bag record --all`
beside it and two rclpy subscribers, on /joint_states and /energy_state. Halfway through,
the energy monitor is killed with SIGKILL; `launch` starts it again. At the end it reports:
- per topic, messages published (each node logs `published: ...` when it stops) against
  those the rclpy subscribers and the recorder received, and the messages missing between
  the first and last one received from each publisher (gaps in the DDS publication sequence
  numbers for rclpy, in the sim-time stamps for the bag's periodic topics);
- peak RSS (VmHWM) of every process a minute after it started and at the end;
- the re-match time of the restarted energy monitor: from its process start to its first
  /energy_state at rclpy, and to its first one computed from the sim's motor states.

Targets (issue 20): no loss on reliable topics, RSS growth under 5 %, re-match under 2 s.
Writes `<out>/soak.json` and prints a Markdown table. Exits 1 if a target is missed.
"""
from __future__ import annotations

import argparse
import json
import os
import random
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile, ReliabilityPolicy

from cricket_msgs.msg import EnergyState
from sensor_msgs.msg import JointState

ROOT = Path(__file__).resolve().parents[1]
NODES = ("cricket_sim", "cricket_energy_monitor", "cricket_gait", "cricket_transition")
RECORDER = "bag_recorder"
WARMUP_S = 60.0


def proc_status(pid: int) -> dict[str, int]:
    """VmRSS and VmHWM of a process, in KiB (empty once it is gone)."""
    out = {}
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            key, _, value = line.partition(":")
            if key in ("VmRSS", "VmHWM"):
                out[key] = int(value.split()[0])
    except OSError:
        pass
    return out


def children(pid: int) -> dict[str, int]:
    """Children of `pid` by program name (the recorder is `cricket bag record`)."""
    found = {}
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            kids = (task / "children").read_text().split()
        except OSError:
            continue
        for k in kids:
            try:
                argv = Path(f"/proc/{k}/cmdline").read_bytes().split(b"\0")
            except OSError:
                continue
            name = Path(argv[0].decode()).name
            if name == "cricket" and b"record" in argv:
                name = RECORDER
            found[name] = int(k)
    return found


def start_time(pid: int) -> float:
    """When `pid` started, on time.monotonic()'s clock (CLOCK_MONOTONIC, as /proc counts)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return int(fields[19]) / os.sysconf("SC_CLK_TCK")


class Stream:
    """Messages of one topic at rclpy, by publisher: count and gaps in the publication
    sequence numbers (what DDS sent that never arrived). rclpy's message info names no
    publisher, so a new one is told by its numbers starting again (a restarted node)."""

    def __init__(self):
        self.writers: list[dict] = []
        self.times: list[float] = []
        self.lock = threading.Lock()

    def add(self, info, now):
        seq = info.get("publication_sequence_number") or 0
        with self.lock:
            if not self.writers or seq <= self.writers[-1]["last"]:
                self.writers.append({"first": seq, "last": seq - 1, "count": 0, "missing": 0})
            w = self.writers[-1]
            if seq > w["last"] + 1:
                w["missing"] += seq - w["last"] - 1
            w["last"] = seq
            w["count"] += 1
            self.times.append(now)

    def count(self):
        return sum(w["count"] for w in self.writers)

    def missing(self):
        return sum(w["missing"] for w in self.writers)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=30.0, help="length of the run (default 30)")
    ap.add_argument("--kill-at", type=float, default=0.5, help="when to kill the energy monitor, as a fraction of the run")
    ap.add_argument("--step-height", default="1ht", help="step of the live graph (default 1ht)")
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "soak", help="where the bag and soak.json go")
    ap.add_argument("--bin-dir", type=Path, default=ROOT / "target" / "release")
    a = ap.parse_args()
    length = a.minutes * 60.0
    if not (length > 2 * WARMUP_S and 0.0 < a.kill_at < 1.0):
        ap.error(f"--minutes must be over {2 * WARMUP_S / 60:.0f} and --kill-at in (0, 1)")
    cricket = a.bin_dir / "cricket"
    if not cricket.exists():
        ap.error(f"{cricket} is missing: cargo build --release --bins")
    domain = int(os.environ.get("ROS_DOMAIN_ID") or random.randint(201, 232))
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    os.environ.update(env)
    a.out.mkdir(parents=True, exist_ok=True)
    bag = a.out / f"bag-{int(time.time())}"

    rclpy.init(domain_id=domain)
    node = rclpy.create_node("soak_probe")
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
    streams = {"/joint_states": Stream(), "/energy_state": Stream()}
    energy_first_live: list[float] = []  # receive times of states computed from motor samples

    def listen(topic, msg_type):
        def cb(msg, info):
            now = time.monotonic()
            streams[topic].add(info, now)
            if msg_type is EnergyState and msg.last_sample.sec + msg.last_sample.nanosec > 0:
                energy_first_live.append(now)
        node.create_subscription(msg_type, topic, cb, qos)

    listen("/joint_states", JointState)
    listen("/energy_state", EnergyState)
    ex = SingleThreadedExecutor()
    ex.add_node(node)
    spinner = threading.Thread(target=ex.spin, daemon=True)
    spinner.start()

    launch_log = open(a.out / "launch.log", "w")
    launch = subprocess.Popen([str(cricket), "launch", "--respawn", "--step-height", a.step_height],
                              env=env, stdout=launch_log, stderr=subprocess.STDOUT)
    rec = subprocess.Popen([str(cricket), "bag", "record", "-o", str(bag), "--all", "--use-sim-time"],
                           env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    print(f"soak: {a.minutes:g} min on ROS_DOMAIN_ID={domain}, energy monitor killed at {a.kill_at * a.minutes:.1f} min",
          file=sys.stderr)
    rss: dict[str, dict] = {}
    series: list[dict] = []  # VmRSS of each process, KiB, every minute
    kill = {}
    next_report = t0 + 60.0
    try:
        while time.monotonic() - t0 < length:
            time.sleep(0.05)
            now = time.monotonic()
            procs = children(launch.pid)
            procs[RECORDER] = rec.pid
            procs["cricket launch"] = launch.pid
            for name, pid in procs.items():
                st = proc_status(pid)
                if not st:
                    continue
                r = rss.setdefault(name, {"pid": pid})
                if r["pid"] != pid:  # a restarted process: measured afresh
                    r.clear()
                    r["pid"] = pid
                if "start_kib" not in r and now - start_time(pid) >= WARMUP_S:
                    r["start_kib"] = st["VmHWM"]
                r["end_kib"] = st["VmHWM"]
                r["rss_end_kib"] = st["VmRSS"]
            if not kill and now - t0 >= a.kill_at * length:
                victim = procs.get("cricket_energy_monitor")
                if victim:
                    os.kill(victim, signal.SIGKILL)
                    kill = {"pid": victim, "at": time.monotonic()}
            if kill and "new_pid" not in kill:
                new = procs.get("cricket_energy_monitor")
                if new and new != kill["pid"]:
                    kill["new_pid"] = new
                    kill["started"] = start_time(new)
            if launch.poll() is not None:
                raise RuntimeError(f"cricket launch exited with {launch.returncode}: see {a.out / 'launch.log'}")
            if now >= next_report:
                series.append({"t_s": round(now - t0, 1), **{n: r.get("rss_end_kib") for n, r in rss.items()}})
                print(f"soak: {(now - t0) / 60:.1f} of {a.minutes:g} min, "
                      f"{streams['/joint_states'].count()} joint states received", file=sys.stderr)
                next_report += 60.0
    finally:
        # The nodes first (each logs what it published), then the recorder, as negotiate does.
        launch.send_signal(signal.SIGINT)
        try:
            launch.wait(30)
        except subprocess.TimeoutExpired:
            launch.kill()
        time.sleep(1.0)
        rec.send_signal(signal.SIGINT)
        rec_out, rec_err = rec.communicate(timeout=60)
        time.sleep(0.5)
        ex.shutdown()
        node.destroy_node()
        rclpy.shutdown()
        launch_log.close()

    log_dir = re.search(r"logs in (\S+)\)", (a.out / "launch.log").read_text())
    published: dict[str, dict[str, int]] = {}
    if log_dir:
        for n in NODES:
            path = Path(log_dir.group(1)) / f"{n}.log"
            lines = [l for l in path.read_text(errors="replace").splitlines() if "]: published: " in l] if path.exists() else []
            if lines:  # the last instance's (a SIGKILLed one logs nothing)
                for part in lines[-1].split("]: published: ", 1)[1].split(", "):
                    topic, _, count = part.rpartition(" ")
                    published.setdefault(topic, {})[n] = int(count)
    recorded = json.loads(rec_out.strip().splitlines()[-1]).get("topics", {}) if rec_out.strip() else {}
    bag_gaps = periodic_gaps(a.bin_dir, bag)

    energy = streams["/energy_state"]
    after_kill = [t for t in energy.times if kill and t > kill["at"]]
    live_after = [t for t in energy_first_live if kill and t > kill["at"]]
    rematch = {}
    if kill.get("started") and after_kill:
        rematch = {
            "first_state_s": after_kill[0] - kill["started"],
            "first_live_state_s": (live_after[0] - kill["started"]) if live_after else None,
            "outage_s": after_kill[0] - kill["at"],
        }
    topics = {}
    for topic, s in streams.items():
        pub = published.get(topic, {})
        topics[topic] = {
            "published_by_last_instance": pub,
            "received_rclpy": s.count(),
            "received_rclpy_from_last_instance": s.writers[-1]["count"] if s.writers else 0,
            "first_sequence_number_of_each_publisher": [w["first"] for w in s.writers],
            "missing_rclpy": s.missing(),
            "publishers_seen": len(s.writers),
            "recorded": recorded.get(topic),
        }
    for topic, t in topics.items():
        # Every message the last publisher sent is accounted for: sent before rclpy matched
        # it (its first number less one), received, or missing.
        w = streams[topic].writers[-1] if streams[topic].writers else None
        sent = sum(t["published_by_last_instance"].values())
        t["unaccounted_last_instance"] = (sent - (w["first"] - 1) - w["count"] - w["missing"]) if w and sent else None
    growth = {n: (r["end_kib"] - r["start_kib"]) / r["start_kib"] for n, r in rss.items() if r.get("start_kib")}
    result = {
        "minutes": a.minutes,
        "domain": domain,
        "topics": topics,
        "recorded": recorded,
        "bag_periodic_gaps": bag_gaps,
        "published": published,
        "rss": rss,
        "rss_growth": growth,
        "rss_series_kib": series,
        "rematch": rematch,
        "bag": str(bag),
    }
    (a.out / "soak.json").write_text(json.dumps(result, indent=2))
    missing = sum(t["missing_rclpy"] + abs(t["unaccounted_last_instance"] or 0) for t in topics.values()) + sum(bag_gaps.values())
    ok = missing == 0 and all(g < 0.05 for g in growth.values()) and rematch and \
        (rematch["first_live_state_s"] or rematch["first_state_s"]) < 2.0
    print(markdown(result))
    print(f"soak: {'all targets met' if ok else 'TARGET MISSED'}; {a.out / 'soak.json'}")
    return 0 if ok else 1


def periodic_gaps(bin_dir: Path, bag: Path) -> dict[str, int]:
    """Missing stamps, per periodic sim topic of the bag: consecutive header stamps that
    differ by more than one control period (the sim stamps each period's state)."""
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore

    import yaml
    doc = yaml.safe_load((ROOT / "params" / "sim.yaml").read_text())
    period = next(iter(doc.values()))["ros__parameters"]["sim"]["control_period_s"]
    store = get_typestore(Stores.ROS2_JAZZY)
    gaps: dict[str, int] = {}
    with Reader(bag) as r:
        conns = [c for c in r.connections if c.topic in ("/joint_states", "/odom")]
        last: dict[str, int] = {}
        for conn, _, raw in r.messages(connections=conns):
            m = store.deserialize_cdr(raw, conn.msgtype)
            ns = m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec
            if conn.topic in last:
                steps = round((ns - last[conn.topic]) / (period * 1e9))
                gaps[conn.topic] = gaps.get(conn.topic, 0) + max(0, steps - 1)
            else:
                gaps.setdefault(conn.topic, 0)
            last[conn.topic] = ns
    return gaps


def markdown(r: dict) -> str:
    lines = ["| topic | published (last instance) | rclpy received | rclpy missing | recorded | bag stamp gaps |",
             "|---|---|---|---|---|---|"]
    for topic, t in r["topics"].items():
        pub = ", ".join(f"{n} {c}" for n, c in t["published_by_last_instance"].items()) or "-"
        lines.append(f"| {topic} | {pub} | {t['received_rclpy']} ({t['publishers_seen']} publishers) | "
                     f"{t['missing_rclpy']} | {t['recorded']} | {r['bag_periodic_gaps'].get(topic, '-')} |")
    lines += ["", "| process | peak RSS after 1 min [MiB] | peak RSS at the end [MiB] | growth |", "|---|---|---|---|"]
    for n, x in sorted(r["rss"].items()):
        g = r["rss_growth"].get(n)
        lines.append(f"| {n} | {x.get('start_kib', 0) / 1024:.1f} | {x.get('end_kib', 0) / 1024:.1f} | "
                     f"{'-' if g is None else f'{100 * g:+.2f} %'} |")
    m = r["rematch"]
    if m:
        live = m["first_live_state_s"]
        lines += ["", f"Energy monitor killed and restarted: first /energy_state {m['first_state_s']:.3f} s after the new "
                      f"process started, first one from motor samples {'-' if live is None else f'{live:.3f}'} s; "
                      f"{m['outage_s']:.3f} s from the kill."]
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
