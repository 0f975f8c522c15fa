//! Wire types (serde structs in ROS IDL field order) of every message Cricket puts on ROS 2
//! topics: our own `cricket_msgs` (the `.msg` files in `msgs/msg/`, built for rclpy by
//! colcon from this same folder) and the standard ones we use (their Jazzy `.msg` files are
//! copied verbatim in `msgs/std/`).
//!
//! Every type implements [`RosMessage`]: its ROS type name (`cricket_msgs/msg/MotorStates`),
//! its `.msg` text, its field list as the Rust struct has it, and the full definition with
//! nested types that MCAP `ros2msg` schemas need. The structs are declared with the
//! [`ros_message!`] macro, which generates the field list from the struct itself; a test
//! parses every `.msg` file and compares it field by field with that list, so the `.msg`
//! and the struct cannot drift apart.
//!
//! ```
//! use cricket_msgs::{RosMessage, cricket::MotorStates};
//! assert_eq!(MotorStates::TYPE_NAME, "cricket_msgs/msg/MotorStates");
//! assert!(MotorStates::full_definition().contains("MSG: std_msgs/Header"));
//! ```
use std::fmt::Debug;

use serde::{Serialize, de::DeserializeOwned};

pub mod fixed;
pub mod idl;

pub mod builtin_interfaces;
pub mod cricket;
pub mod geometry_msgs;
pub mod nav_msgs;
pub mod rcl_interfaces;
pub mod rosgraph_msgs;
pub mod sensor_msgs;
pub mod std_msgs;
pub mod tf2_msgs;
pub mod trajectory_msgs;
pub mod visualization_msgs;

pub use fixed::FixedArray;

/// The type of one field as a `.msg` file writes it: a primitive (`float64`), a message
/// (`std_msgs/Header`), or an array of either (`string[]`, `float64[36]`).
pub trait RosFieldType {
    /// The type as written in a `.msg` file, with the package for message types.
    fn ros_type() -> String;
    /// Push every message type this field needs (itself if it is a message, then its
    /// dependencies), once each, in depth-first field order: `(type name, definition)`.
    fn collect_dependencies(_out: &mut Vec<(&'static str, &'static str)>) {}
}

/// One message type on the wire.
pub trait RosMessage: Serialize + DeserializeOwned + Clone + Debug + Default + Send + 'static {
    /// Full ROS type name, `pkg/msg/Type`.
    const TYPE_NAME: &'static str;
    /// The text of its `.msg` file.
    const DEFINITION: &'static str;

    /// `(type as a .msg writes it, field name)` for every field, in struct (= IDL) order.
    fn fields() -> Vec<(String, &'static str)>;
    /// `(type, name, value)` of every constant.
    fn constants() -> Vec<(String, &'static str, String)>;

    /// Package name, e.g. `cricket_msgs`.
    fn package() -> &'static str {
        Self::TYPE_NAME.split('/').next().unwrap_or_default()
    }
    /// Type name without package, e.g. `MotorStates`.
    fn short_name() -> &'static str {
        Self::TYPE_NAME.rsplit('/').next().unwrap_or_default()
    }
    /// Every nested message type, once, depth first: `(pkg/msg/Type, definition)`.
    fn dependencies() -> Vec<(&'static str, &'static str)>;

    /// The definition rosbag2 writes as an MCAP `ros2msg` schema: this type's text, then for
    /// each dependency a line of 80 `=`, `MSG: pkg/Type` and its text.
    fn full_definition() -> String {
        let mut s = Self::DEFINITION.trim_end().to_string();
        s.push('\n');
        for (name, def) in Self::dependencies() {
            s.push_str(&"=".repeat(80));
            s.push_str("\nMSG: ");
            s.push_str(&name.replacen("/msg/", "/", 1));
            s.push('\n');
            s.push_str(def.trim_end());
            s.push('\n');
        }
        s
    }
}

macro_rules! primitive {
    ($($t:ty => $n:literal),* $(,)?) => {
        $(impl RosFieldType for $t {
            fn ros_type() -> String { $n.to_string() }
        })*
    };
}
primitive!(bool => "bool", i8 => "int8", u8 => "uint8", i16 => "int16", u16 => "uint16",
    i32 => "int32", u32 => "uint32", i64 => "int64", u64 => "uint64",
    f32 => "float32", f64 => "float64", String => "string");

impl<T: RosFieldType> RosFieldType for Vec<T> {
    fn ros_type() -> String {
        format!("{}[]", T::ros_type())
    }
    fn collect_dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        T::collect_dependencies(out)
    }
}

/// Declare a message struct and its [`RosMessage`] implementation in one go.
///
/// ```ignore
/// ros_message! {
///     /// doc
///     pub struct Clock = ("rosgraph_msgs/msg/Clock", "../std/rosgraph_msgs/msg/Clock.msg") {
///         pub clock: Time,
///     }
///     consts { }
/// }
/// ```
#[macro_export]
macro_rules! ros_message {
    (
        $(#[$meta:meta])*
        pub struct $name:ident = ($type_name:literal, $file:literal) {
            $( $(#[$fmeta:meta])* pub $field:ident : $fty:ty ),* $(,)?
        }
        consts { $( $(#[$cmeta:meta])* $cname:ident : $cty:ty = $cval:expr ),* $(,)? }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
        pub struct $name {
            $( $(#[$fmeta])* pub $field: $fty, )*
        }

        #[allow(dead_code)]
        impl $name {
            $( $(#[$cmeta])* pub const $cname: $cty = $cval; )*
        }

        impl $crate::RosMessage for $name {
            const TYPE_NAME: &'static str = $type_name;
            const DEFINITION: &'static str = include_str!($file);
            fn fields() -> Vec<(String, &'static str)> {
                // `r#type` is the field `type` (a Rust keyword).
                vec![ $( (<$fty as $crate::RosFieldType>::ros_type(), stringify!($field).trim_start_matches("r#")), )* ]
            }
            fn constants() -> Vec<(String, &'static str, String)> {
                vec![ $( (<$cty as $crate::RosFieldType>::ros_type(), stringify!($cname),
                          ($cval).to_string()), )* ]
            }
            fn dependencies() -> Vec<(&'static str, &'static str)> {
                let mut out = Vec::new();
                $( <$fty as $crate::RosFieldType>::collect_dependencies(&mut out); )*
                out
            }
        }

        impl $crate::RosFieldType for $name {
            fn ros_type() -> String {
                <$name as $crate::RosMessage>::TYPE_NAME.replacen("/msg/", "/", 1)
            }
            fn collect_dependencies(out: &mut Vec<(&'static str, &'static str)>) {
                use $crate::RosMessage;
                if !out.iter().any(|(n, _)| *n == $name::TYPE_NAME) {
                    out.push(($name::TYPE_NAME, $name::DEFINITION));
                    for d in $name::dependencies() {
                        if !out.iter().any(|(n, _)| *n == d.0) {
                            out.push(d);
                        }
                    }
                }
            }
        }
    };
}

/// Calls macro `$m` with every message type of the crate, comma separated: the one list of
/// them, used by [`all_types`] and by the test that checks each against its `.msg` file.
#[macro_export]
macro_rules! for_all_types {
    ($m:ident) => {
        $m!(
            $crate::builtin_interfaces::Time,
            $crate::builtin_interfaces::Duration,
            $crate::std_msgs::Header,
            $crate::std_msgs::Float64,
            $crate::std_msgs::StringMsg,
            $crate::std_msgs::MultiArrayDimension,
            $crate::std_msgs::MultiArrayLayout,
            $crate::std_msgs::Float64MultiArray,
            $crate::std_msgs::ColorRGBA,
            $crate::geometry_msgs::Point,
            $crate::geometry_msgs::Quaternion,
            $crate::geometry_msgs::Pose,
            $crate::geometry_msgs::PoseWithCovariance,
            $crate::geometry_msgs::PoseStamped,
            $crate::geometry_msgs::Vector3,
            $crate::geometry_msgs::Twist,
            $crate::geometry_msgs::TwistWithCovariance,
            $crate::geometry_msgs::TwistStamped,
            $crate::geometry_msgs::Transform,
            $crate::geometry_msgs::TransformStamped,
            $crate::tf2_msgs::TFMessage,
            $crate::sensor_msgs::JointState,
            $crate::sensor_msgs::CompressedImage,
            $crate::visualization_msgs::UVCoordinate,
            $crate::visualization_msgs::MeshFile,
            $crate::visualization_msgs::Marker,
            $crate::visualization_msgs::MarkerArray,
            $crate::nav_msgs::Odometry,
            $crate::trajectory_msgs::JointTrajectoryPoint,
            $crate::trajectory_msgs::JointTrajectory,
            $crate::rosgraph_msgs::Clock,
            $crate::rcl_interfaces::Log,
            $crate::cricket::MotorStates,
            $crate::cricket::EnergyState,
            $crate::cricket::NegotiationEvent,
            $crate::cricket::LocomotionMode,
            $crate::cricket::GaitStatus,
            $crate::cricket::GaitCommand,
            $crate::cricket::StepDescription
        )
    };
}

/// Every message type of the crate, as `(type name, full definition)`: what a generic
/// recorder needs to write schemas without knowing the Rust types.
pub fn all_types() -> Vec<(&'static str, String)> {
    macro_rules! list {
        ($($t:ty),* $(,)?) => { vec![ $( (<$t>::TYPE_NAME, <$t>::full_definition()), )* ] };
    }
    for_all_types!(list)
}

/// Full definition of a type by its name (`pkg/msg/Type` or `pkg/Type`), if the crate has it.
pub fn definition_of(type_name: &str) -> Option<String> {
    let want = type_name.replacen("/msg/", "/", 1);
    all_types().into_iter().find(|(n, _)| n.replacen("/msg/", "/", 1) == want).map(|(_, d)| d)
}
