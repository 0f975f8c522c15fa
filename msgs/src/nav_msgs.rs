//! nav_msgs: Odometry.
use crate::geometry_msgs::{PoseWithCovariance, TwistWithCovariance};
use crate::ros_message;
use crate::std_msgs::Header;

ros_message! {
    /// Pose of `child_frame_id` in `header.frame_id`, twist in `child_frame_id`.
    pub struct Odometry = ("nav_msgs/msg/Odometry", "../std/nav_msgs/msg/Odometry.msg") {
        pub header: Header,
        pub child_frame_id: String,
        pub pose: PoseWithCovariance,
        pub twist: TwistWithCovariance,
    }
    consts {}
}
