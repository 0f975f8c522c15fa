"""Fixtures for the Jazzy interop suite: a private DDS domain per test, an rclpy node on it,
and the Rust nodes built by cargo started as subprocesses (stopped with SIGINT at the end,
which must exit them cleanly)."""
import os
import random
import signal
import subprocess
import time
from pathlib import Path

import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor

# rclpy in this process discovers on the loopback only, like the nodes it starts.
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"

REPO = Path(__file__).resolve().parents[2]
BIN_DIR = Path(os.environ.get("CRICKET_BIN_DIR", REPO / "target" / "debug"))

# One run's domains: 100-200, offset by the pid so parallel runs rarely collide, and a
# different domain for every test so a slow node of one test never talks to the next.
_BASE = 100 + (os.getpid() % 50) * 2
_counter = [0]


def next_domain():
    _counter[0] += 1
    return 100 + (_BASE - 100 + _counter[0] * 7 + random.randint(0, 3)) % 101


class RosSide:
    """An rclpy node on its own context and domain, with a helper to spin until a
    condition holds."""

    def __init__(self, domain):
        self.domain = domain
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.node = rclpy.create_node("interop_probe", context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def spin_until(self, cond, timeout=10.0, what="condition"):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.02)
            if cond():
                return
        raise AssertionError(f"timed out after {timeout} s waiting for {what}")

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.01)

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.context)


class RustNode:
    """A Cricket node binary running on a domain."""

    def __init__(self, binary, domain, args, tmp_path):
        exe = BIN_DIR / binary
        assert exe.exists(), f"{exe} is missing: build it with cargo build -p cricket_nodes --bins"
        env = dict(os.environ)
        env["ROS_DOMAIN_ID"] = str(domain)
        env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        self.log_path = tmp_path / f"{binary}-{domain}-{len(list(tmp_path.glob('*.log')))}.log"
        self.log = open(self.log_path, "wb")
        self.proc = subprocess.Popen([str(exe), *args], env=env, stdout=self.log, stderr=subprocess.STDOUT)

    def output(self):
        if not self.log.closed:
            self.log.flush()
        return self.log_path.read_text(errors="replace")

    def alive(self):
        return self.proc.poll() is None

    def stop(self, sig=signal.SIGINT, timeout=5.0):
        if self.alive():
            self.proc.send_signal(sig)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
                raise AssertionError(f"node did not exit {timeout} s after {sig!r}:\n{self.output()}")
        self.log.close()
        return self.proc.returncode


@pytest.fixture
def domain():
    return next_domain()


@pytest.fixture
def ros(domain):
    side = RosSide(domain)
    yield side
    side.close()


@pytest.fixture
def start_node(domain, tmp_path):
    started = []

    def start(binary, *args, on_domain=None):
        n = RustNode(binary, domain if on_domain is None else on_domain, list(args), tmp_path)
        started.append(n)
        return n

    yield start
    for n in started:
        if n.alive():
            code = n.stop()
            assert code == 0, f"{n.proc.args[0]} exited {code} on SIGINT:\n{n.output()}"
