"""The shared ROS layer's latched preset (transient local) as rclpy sees it, on a node that
uses it: the sim publishes its step description once, at start-up."""
from cricket_msgs.msg import StepDescription
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy


def test_late_transient_local_subscriber_gets_the_latched_message(ros, start_node):
    start_node("cricket_sim", "--ros-args", "-p", "sim.step.height_m:=0.05")
    ros.spin_until(lambda: "/step_description" in dict(ros.node.get_topic_names_and_types()),
                   timeout=15, what="the sim's /step_description")
    ros.spin_for(1.0)  # well after the one publication
    got = []
    ros.node.create_subscription(
        StepDescription, "/step_description", got.append,
        QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    ros.spin_until(lambda: got, timeout=10, what="the latched step description")
    assert abs(got[0].height_m - 0.05) < 1e-12
    info = ros.node.get_publishers_info_by_topic("/step_description")[0]
    assert info.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL


def test_sim_motor_states_through_the_energy_monitor(ros, start_node):
    """The sim's motor states as rclpy sees them, integrated in Python, equal the energy
    monitor's increments between two of its states (both nodes from params/, sim time)."""
    from cricket_msgs.msg import EnergyState, MotorStates

    from energy_reference import Reference

    start_node("cricket_sim")
    start_node("cricket_energy_monitor", "--ros-args", "-p", "use_sim_time:=true")
    samples, states = [], []
    ros.node.create_subscription(MotorStates, "/motor_states", samples.append, QoSProfile(depth=1000))
    ros.node.create_subscription(EnergyState, "/energy_state", states.append, QoSProfile(depth=100))
    ros.spin_until(lambda: len(states) > 5 and len(samples) > 50, timeout=20, what="sim motor states and energy states")
    ros.spin_for(2.0)

    def secs(t):
        return t.sec + t.nanosec * 1e-9

    stamps = [round(secs(m.header.stamp), 9) for m in samples]
    # States whose last sample rclpy also received, with every sample between them received.
    known = {t: k for k, t in enumerate(stamps)}
    usable = [s for s in states if round(secs(s.last_sample), 9) in known and s.motor_names]
    assert len(usable) >= 2, "no two energy states over samples rclpy saw"
    a, b = usable[0], usable[-1]
    ka, kb = known[round(secs(a.last_sample), 9)], known[round(secs(b.last_sample), 9)]
    steps = {round(stamps[k + 1] - stamps[k], 9) for k in range(ka, kb)}
    assert len(steps) == 1 and kb - ka > 100, f"rclpy missed samples between the states: steps {steps}"

    import yaml

    from conftest import REPO

    motor = yaml.safe_load((REPO / "params" / "motors.yaml").read_text())["/**"]["ros__parameters"]["motor"]
    r = {kind: motor[kind]["resistance_ohm"] for kind in ("leg", "track")}
    ref = Reference(lambda n: r["track"] if "_track" in n else r["leg"])
    for k in range(ka, kb + 1):
        m = samples[k]
        ref.add(stamps[k], list(m.name), list(m.voltage), list(m.current))
    expected = ref.energy_until(stamps[kb])
    got = b.total_energy_j - a.total_energy_j
    assert expected > 0
    assert abs(got - expected) / expected < 1e-9, (got, expected)
