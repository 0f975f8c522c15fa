//! QoS profiles as rosbag2 stores them (`offered_qos_profiles`).
//!
//! Jazzy (metadata version 9) writes each profile as a map with lower-case enum names
//! (`keep_last`, `reliable`, `volatile`, `automatic`) and durations as `{sec, nsec}`;
//! versions up to 8 wrote the enums as integers (rmw enum values). Both are read; the
//! version 9 form is written. In `metadata.yaml` v9 the profiles are a YAML list; in the
//! MCAP channel metadata they are that list serialized as a YAML string.
use serde::{Deserialize, Serialize};

/// A duration as rmw stores it: seconds and nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct QosTime {
    pub sec: i64,
    pub nsec: u32,
}

impl QosTime {
    /// `RMW_DURATION_INFINITE` as Jazzy's rmw writes it (i64::MAX nanoseconds split in
    /// seconds and nanoseconds): what `ros2 bag` stores for "no deadline/lifespan/lease".
    pub const INFINITE: QosTime = QosTime { sec: 9_223_372_036, nsec: 854_775_807 };

    pub fn is_infinite(&self) -> bool {
        *self == Self::INFINITE || (self.sec == 0 && self.nsec == 0)
    }
}

/// A QoS enum value: written as the Jazzy lower-case name, read also from the integer form.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
enum EnumField {
    Name(String),
    Int(i64),
}

/// History policy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum History {
    SystemDefault,
    KeepLast,
    KeepAll,
    Unknown,
}

/// Reliability policy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reliability {
    SystemDefault,
    Reliable,
    BestEffort,
    Unknown,
    BestAvailable,
}

/// Durability policy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Durability {
    SystemDefault,
    TransientLocal,
    Volatile,
    Unknown,
    BestAvailable,
}

/// Liveliness policy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Liveliness {
    SystemDefault,
    Automatic,
    ManualByNode,
    ManualByTopic,
    Unknown,
    BestAvailable,
}

macro_rules! qos_enum {
    ($ty:ident { $($var:ident = $int:literal, $name:literal;)* }) => {
        impl $ty {
            /// The lower-case name rosbag2 v9 writes.
            pub fn name(self) -> &'static str {
                match self { $($ty::$var => $name,)* }
            }
            fn from_field(f: &EnumField) -> Self {
                match f {
                    $(EnumField::Int($int) => $ty::$var,)*
                    $(EnumField::Name(s) if s.eq_ignore_ascii_case($name) => $ty::$var,)*
                    _ => $ty::Unknown,
                }
            }
        }
    };
}

qos_enum!(History {
    SystemDefault = 0, "system_default";
    KeepLast = 1, "keep_last";
    KeepAll = 2, "keep_all";
    Unknown = 3, "unknown";
});
qos_enum!(Reliability {
    SystemDefault = 0, "system_default";
    Reliable = 1, "reliable";
    BestEffort = 2, "best_effort";
    Unknown = 3, "unknown";
    BestAvailable = 4, "best_available";
});
qos_enum!(Durability {
    SystemDefault = 0, "system_default";
    TransientLocal = 1, "transient_local";
    Volatile = 2, "volatile";
    Unknown = 3, "unknown";
    BestAvailable = 4, "best_available";
});
qos_enum!(Liveliness {
    SystemDefault = 0, "system_default";
    Automatic = 1, "automatic";
    ManualByNode = 2, "manual_by_node";
    ManualByTopic = 3, "manual_by_topic";
    Unknown = 4, "unknown";
    BestAvailable = 5, "best_available";
});

/// One offered QoS profile of a topic's publisher, as a bag records it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BagQos {
    pub history: History,
    pub depth: u32,
    pub reliability: Reliability,
    pub durability: Durability,
    pub deadline: QosTime,
    pub lifespan: QosTime,
    pub liveliness: Liveliness,
    pub liveliness_lease_duration: QosTime,
    pub avoid_ros_namespace_conventions: bool,
}

/// The serialized map, one to one with rosbag2's YAML.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct QosYaml {
    history: EnumField,
    depth: u32,
    reliability: EnumField,
    durability: EnumField,
    deadline: QosTime,
    lifespan: QosTime,
    liveliness: EnumField,
    liveliness_lease_duration: QosTime,
    avoid_ros_namespace_conventions: bool,
}

impl BagQos {
    /// Reliable, volatile, keep-last `depth`, no deadline/lifespan, automatic liveliness:
    /// rclpy's default publisher profile with the given depth.
    pub fn reliable(depth: u32) -> Self {
        BagQos {
            history: History::KeepLast,
            depth,
            reliability: Reliability::Reliable,
            durability: Durability::Volatile,
            deadline: QosTime::INFINITE,
            lifespan: QosTime::INFINITE,
            liveliness: Liveliness::Automatic,
            liveliness_lease_duration: QosTime::INFINITE,
            avoid_ros_namespace_conventions: false,
        }
    }

    /// One-line summary, e.g. `reliable, volatile, keep_last 10`.
    pub fn summary(&self) -> String {
        let history = match self.history {
            History::KeepLast => format!("keep_last {}", self.depth),
            h => h.name().to_string(),
        };
        format!("{}, {}, {}", self.reliability.name(), self.durability.name(), history)
    }

    fn to_yaml(&self) -> QosYaml {
        QosYaml {
            history: EnumField::Name(self.history.name().into()),
            depth: self.depth,
            reliability: EnumField::Name(self.reliability.name().into()),
            durability: EnumField::Name(self.durability.name().into()),
            deadline: self.deadline,
            lifespan: self.lifespan,
            liveliness: EnumField::Name(self.liveliness.name().into()),
            liveliness_lease_duration: self.liveliness_lease_duration,
            avoid_ros_namespace_conventions: self.avoid_ros_namespace_conventions,
        }
    }

    fn from_yaml(y: &QosYaml) -> Self {
        BagQos {
            history: History::from_field(&y.history),
            depth: y.depth,
            reliability: Reliability::from_field(&y.reliability),
            durability: Durability::from_field(&y.durability),
            deadline: y.deadline,
            lifespan: y.lifespan,
            liveliness: Liveliness::from_field(&y.liveliness),
            liveliness_lease_duration: y.liveliness_lease_duration,
            avoid_ros_namespace_conventions: y.avoid_ros_namespace_conventions,
        }
    }
}

/// A list of profiles in the YAML value form (`metadata.yaml` v9).
pub(crate) fn profiles_to_value(profiles: &[BagQos]) -> serde_yaml_ng::Value {
    let list: Vec<QosYaml> = profiles.iter().map(BagQos::to_yaml).collect();
    serde_yaml_ng::to_value(list).unwrap_or(serde_yaml_ng::Value::Null)
}

/// A list of profiles as the YAML string of MCAP channel metadata and v8 `metadata.yaml`.
pub fn profiles_to_string(profiles: &[BagQos]) -> String {
    if profiles.is_empty() {
        return String::new();
    }
    let list: Vec<QosYaml> = profiles.iter().map(BagQos::to_yaml).collect();
    serde_yaml_ng::to_string(&list).map(|s| s.trim_end().to_string()).unwrap_or_default()
}

/// Parses profiles from a YAML string (empty string: none).
pub fn profiles_from_str(text: &str) -> Result<Vec<BagQos>, String> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    let list: Vec<QosYaml> = serde_yaml_ng::from_str(text).map_err(|e| format!("offered_qos_profiles: {e}"))?;
    Ok(list.iter().map(BagQos::from_yaml).collect())
}

/// Parses profiles from either form: a YAML list (v9) or a YAML string (v8 and older).
pub(crate) fn profiles_from_value(v: &serde_yaml_ng::Value) -> Result<Vec<BagQos>, String> {
    match v {
        serde_yaml_ng::Value::Null => Ok(Vec::new()),
        serde_yaml_ng::Value::String(s) => profiles_from_str(s),
        other => {
            let list: Vec<QosYaml> = serde_yaml_ng::from_value(other.clone()).map_err(|e| format!("offered_qos_profiles: {e}"))?;
            Ok(list.iter().map(BagQos::from_yaml).collect())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn string_form_round_trips_and_names_are_jazzy_lowercase() {
        let mut q = BagQos::reliable(10);
        q.durability = Durability::TransientLocal;
        let s = profiles_to_string(&[q.clone(), BagQos::reliable(1000)]);
        assert!(s.contains("history: keep_last"), "{s}");
        assert!(s.contains("durability: transient_local"), "{s}");
        assert_eq!(profiles_from_str(&s).unwrap(), vec![q, BagQos::reliable(1000)]);
    }

    #[test]
    fn integer_form_of_older_bags_reads() {
        // rosbag2 <= v8 (Humble) wrote rmw enum integers.
        let text = "- history: 1\n  depth: 5\n  reliability: 2\n  durability: 1\n  \
                    deadline: {sec: 0, nsec: 0}\n  lifespan: {sec: 0, nsec: 0}\n  liveliness: 1\n  \
                    liveliness_lease_duration: {sec: 0, nsec: 0}\n  avoid_ros_namespace_conventions: false";
        let q = &profiles_from_str(text).unwrap()[0];
        assert_eq!(q.history, History::KeepLast);
        assert_eq!(q.reliability, Reliability::BestEffort);
        assert_eq!(q.durability, Durability::TransientLocal);
        assert_eq!(q.summary(), "best_effort, transient_local, keep_last 5");
    }

    #[test]
    fn bad_yaml_is_an_error_not_a_panic() {
        assert!(profiles_from_str("- history: [").is_err());
        assert!(profiles_from_str("- {depth: -3}").is_err());
    }
}
