"""Commands beyond what the robot can do (issue 20): the sim clamps them and says so on
/rosout at warn level, once per burst of clamped commands, naming what was clamped."""
import yaml
from geometry_msgs.msg import Twist
from rcl_interfaces.msg import Log
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from conftest import REPO


def target(name, position):
    m = JointTrajectory()
    m.joint_names = [name]
    m.points = [JointTrajectoryPoint(positions=[position])]
    return m


def warnings_about(logs, text):
    return [l for l in logs if l.name == "cricket_sim" and l.level == Log.WARN and text in l.msg]


def test_clamped_joint_targets_and_belt_speeds_are_warned_once_per_burst(ros, start_node):
    start_node("cricket_sim")
    logs = []
    ros.node.create_subscription(Log, "/rosout", logs.append,
                                 QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                                            durability=DurabilityPolicy.TRANSIENT_LOCAL))
    targets = ros.node.create_publisher(JointTrajectory, "/joint_targets", QoSProfile(depth=100))
    cmd = ros.node.create_publisher(Twist, "/cmd_vel", QoSProfile(depth=100))
    ros.spin_until(lambda: targets.get_subscription_count() > 0 and cmd.get_subscription_count() > 0,
                   timeout=20, what="the sim's command subscriptions")
    ros.spin_for(0.5)

    def burst(pub, msg, n=5):
        for _ in range(n):
            pub.publish(msg)
            ros.spin_for(0.02)

    # The knee's URDF range is [-0.785, 2.356] rad: 10 rad is far outside it.
    burst(targets, target("FL_knee", 10.0))
    burst(targets, target("FL_knee", 0.0))        # back in range: the burst is over
    burst(targets, target("FL_knee", -10.0))      # a second burst
    ros.spin_until(lambda: len(warnings_about(logs, "FL_knee")) >= 2, timeout=10,
                   what="two warnings about the clamped knee target")
    ros.spin_for(0.5)
    knee = warnings_about(logs, "FL_knee")
    assert len(knee) == 2, [l.msg for l in knee]
    assert "10.0000 rad" in knee[0].msg and "clamped to 2.3562 rad" in knee[0].msg, knee[0].msg
    assert "-10.0000 rad" in knee[1].msg and "clamped to -0.7854 rad" in knee[1].msg, knee[1].msg

    # The belt's limit is the track motor's no-load speed, U / (n K_emf) at the sprocket.
    motor = yaml.safe_load((REPO / "params" / "motors.yaml").read_text())["/**"]["ros__parameters"]["motor"]["track"]
    limit = motor["voltage_limit_v"] / (motor["gear_ratio"] * motor["back_emf_v_s_per_rad"])
    fast = Twist()
    fast.linear.x = 5.0
    burst(cmd, fast, n=10)
    ros.spin_until(lambda: warnings_about(logs, "track `"), timeout=10, what="a warning about the belt speed")
    ros.spin_for(0.5)
    tracks = warnings_about(logs, "track `")
    # One per track, once for the whole burst of ten commands.
    assert len(tracks) == 4, [l.msg for l in tracks]
    assert all(f"no-load speed {limit:.3f} rad/s" in l.msg for l in tracks), tracks[0].msg
    # In range again: nothing more is said.
    slow = Twist()
    slow.linear.x = 0.2
    burst(cmd, slow)
    ros.spin_for(0.5)
    assert len(warnings_about(logs, "track `")) == 4
