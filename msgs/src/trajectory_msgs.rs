//! trajectory_msgs: JointTrajectory and its points (joint targets with feed-forward).
use crate::builtin_interfaces::Duration;
use crate::ros_message;
use crate::std_msgs::Header;

ros_message! {
    /// Positions [rad], velocities [rad/s], accelerations [rad/s²], efforts [N m] of every
    /// joint of the trajectory at `time_from_start`.
    pub struct JointTrajectoryPoint = ("trajectory_msgs/msg/JointTrajectoryPoint", "../std/trajectory_msgs/msg/JointTrajectoryPoint.msg") {
        pub positions: Vec<f64>,
        pub velocities: Vec<f64>,
        pub accelerations: Vec<f64>,
        pub effort: Vec<f64>,
        pub time_from_start: Duration,
    }
    consts {}
}

ros_message! {
    pub struct JointTrajectory = ("trajectory_msgs/msg/JointTrajectory", "../std/trajectory_msgs/msg/JointTrajectory.msg") {
        pub header: Header,
        pub joint_names: Vec<String>,
        pub points: Vec<JointTrajectoryPoint>,
    }
    consts {}
}
