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
