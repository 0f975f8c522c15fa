//! rosgraph_msgs: Clock, the type of /clock that `use_sim_time` nodes (rclpy too) follow.
use crate::builtin_interfaces::Time;
use crate::ros_message;

ros_message! {
    pub struct Clock = ("rosgraph_msgs/msg/Clock", "../std/rosgraph_msgs/msg/Clock.msg") {
        pub clock: Time,
    }
    consts {}
}
