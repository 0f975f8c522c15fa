"""rclpy tools for Cricket's topics; run through scripts/ros-tool (which sets up Jazzy)."""
import argparse
import math
import random
import sys
import time

import rclpy
from rclpy.qos import QoSProfile


def get_message(type_name):
    """The Python class of `pkg/msg/Type`."""
    import importlib

    pkg, _, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


def message_to_yaml(msg, indent=""):
    """A message as YAML-ish text, like `ros2 topic echo` prints it."""
    out = []
    for field in msg.get_fields_and_field_types():
        v = getattr(msg, field)
        if hasattr(v, "get_fields_and_field_types"):
            out.append(f"{indent}{field}:\n" + message_to_yaml(v, indent + "  "))
        elif isinstance(v, (list, tuple)) or type(v).__name__ == "array" or hasattr(v, "tolist"):
            items = list(v.tolist() if hasattr(v, "tolist") else v)
            if items and hasattr(items[0], "get_fields_and_field_types"):
                out.append(f"{indent}{field}:\n" + "".join(
                    f"{indent}- \n" + message_to_yaml(i, indent + "  ") for i in items))
            else:
                out.append(f"{indent}{field}: {items}\n")
        else:
            out.append(f"{indent}{field}: {v!r}\n" if isinstance(v, str) else f"{indent}{field}: {v}\n")
    return "".join(out)


def stamp(t):
    from builtin_interfaces.msg import Time

    sec = math.floor(t)
    return Time(sec=sec, nanosec=int(round((t - sec) * 1e9)))


def echo(node, args):
    deadline = time.monotonic() + 10
    types = []
    while time.monotonic() < deadline and not types:
        types = dict(node.get_topic_names_and_types()).get(args.topic, [])
        rclpy.spin_once(node, timeout_sec=0.1)
    if not types:
        sys.exit(f"error: no publisher of {args.topic} seen in 10 s")
    if len(types) > 1:
        # Rust nodes (ros2-client) declare a reader of /clock typed builtin_interfaces/Time;
        # take the type someone publishes.
        published = [i.topic_type for i in node.get_publishers_info_by_topic(args.topic)]
        types = [t for t in types if t in published] or types
    cls = get_message(types[0])
    seen = [0]

    def show(msg):
        print(message_to_yaml(msg), end="---\n", flush=True)
        seen[0] += 1

    node.create_subscription(cls, args.topic, show, QoSProfile(depth=100))
    while rclpy.ok() and (args.count is None or seen[0] < args.count):
        rclpy.spin_once(node, timeout_sec=0.1)


def graph(node, _args):
    time.sleep(1.0)
    rclpy.spin_once(node, timeout_sec=0.5)
    for name, ns in sorted(node.get_node_names_and_namespaces()):
        print(f"node  {ns.rstrip('/')}/{name}")
    for topic, types in sorted(node.get_topic_names_and_types()):
        print(f"topic {topic}  {', '.join(types)}")


def motors(node, args):
    from cricket_msgs.msg import MotorStates

    pub = node.create_publisher(MotorStates, "/motor_states", QoSProfile(depth=1000))
    names = [f"{leg}_{j}" for leg in ("FL", "FR", "RL", "RR")
             for j in ("shoulder_abduction", "shoulder_flexion", "knee", "ankle", "track")]
    rng = random.Random(1)
    dt = 1.0 / args.rate
    t0 = time.time()
    for k in range(int(args.seconds * args.rate)):
        m = MotorStates(name=names)
        m.header.stamp = stamp(t0 + k * dt)
        m.current = [rng.uniform(-2, 2) for _ in names]
        m.voltage = [rng.uniform(-24, 24) for _ in names]
        m.torque = [0.0] * len(names)
        m.speed = [0.0] * len(names)
        pub.publish(m)
        rclpy.spin_once(node, timeout_sec=dt)


def event(node, args):
    from cricket_msgs.msg import NegotiationEvent
    from std_msgs.msg import Header

    code = {"front": NegotiationEvent.FRONT_REACHED, "rear": NegotiationEvent.REAR_REACHED,
            "finished": NegotiationEvent.FINISHED, "reset": NegotiationEvent.RESET}[args.kind]
    pub = node.create_publisher(NegotiationEvent, "/negotiation_events", 10)
    deadline = time.monotonic() + 5
    while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
    t = args.stamp if args.stamp is not None else time.time()
    pub.publish(NegotiationEvent(header=Header(stamp=stamp(t)), event=code, detail="ros-tool"))
    rclpy.spin_once(node, timeout_sec=0.5)


def clock(node, args):
    from rosgraph_msgs.msg import Clock

    pub = node.create_publisher(Clock, "/clock", 10)
    t = 0.0
    dt = 1.0 / args.rate
    while rclpy.ok():
        pub.publish(Clock(clock=stamp(t)))
        t += dt * args.factor
        rclpy.spin_once(node, timeout_sec=dt)


def main():
    p = argparse.ArgumentParser(prog="scripts/ros-tool")
    sub = p.add_subparsers(dest="cmd", required=True)
    e = sub.add_parser("echo")
    e.add_argument("topic")
    e.add_argument("--count", type=int)
    sub.add_parser("graph")
    m = sub.add_parser("motors")
    m.add_argument("--rate", type=float, default=500.0)
    m.add_argument("--seconds", type=float, default=5.0)
    ev = sub.add_parser("event")
    ev.add_argument("kind", choices=["front", "rear", "finished", "reset"])
    ev.add_argument("--stamp", type=float)
    c = sub.add_parser("clock")
    c.add_argument("--rate", type=float, default=100.0)
    c.add_argument("--factor", type=float, default=1.0)
    args = p.parse_args()
    rclpy.init()
    node = rclpy.create_node("cricket_ros_tool")
    try:
        {"echo": echo, "graph": graph, "motors": motors, "event": event, "clock": clock}[args.cmd](node, args)
    except KeyboardInterrupt:
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
