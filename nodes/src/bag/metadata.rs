//! `metadata.yaml` of a rosbag2 bag directory, Jazzy format (version 9).
//!
//! ```yaml
//! rosbag2_bagfile_information:
//!   version: 9
//!   storage_identifier: mcap
//!   duration: {nanoseconds: N}
//!   starting_time: {nanoseconds_since_epoch: N}
//!   message_count: N
//!   topics_with_message_count:
//!     - topic_metadata: {name, type, serialization_format, offered_qos_profiles: [..],
//!                        type_description_hash}
//!       message_count: N
//!   compression_format: ""
//!   compression_mode: ""
//!   relative_file_paths: [bag_0.mcap]
//!   files: [{path, starting_time, duration, message_count}]
//!   custom_data: ~
//!   ros_distro: jazzy
//! ```
//! Reading is lenient the way rosbag2 is: older versions (string QoS, no `files`, no
//! `type_description_hash`) read too.
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::qos::{BagQos, profiles_from_value, profiles_to_value};
use super::{BagError, BagResult};

/// The metadata version Jazzy writes.
pub const METADATA_VERSION: u32 = 9;
/// The file name inside a bag directory.
pub const METADATA_FILE: &str = "metadata.yaml";

/// One topic of the bag, with its message count.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicMetadata {
    pub name: String,
    /// `pkg/msg/Type`.
    pub type_name: String,
    pub serialization_format: String,
    pub offered_qos_profiles: Vec<BagQos>,
    /// RIHS01 hash, or empty when unknown.
    pub type_description_hash: String,
    pub message_count: u64,
}

/// One storage file of the bag.
#[derive(Debug, Clone, PartialEq)]
pub struct FileMetadata {
    pub path: String,
    pub starting_time_ns: u64,
    pub duration_ns: u64,
    pub message_count: u64,
}

/// What `metadata.yaml` says about a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct BagMetadata {
    pub version: u32,
    pub storage_identifier: String,
    pub starting_time_ns: u64,
    pub duration_ns: u64,
    pub message_count: u64,
    pub topics: Vec<TopicMetadata>,
    pub compression_format: String,
    pub compression_mode: String,
    pub relative_file_paths: Vec<String>,
    pub files: Vec<FileMetadata>,
    pub ros_distro: String,
}

#[derive(Serialize, Deserialize)]
struct Root {
    rosbag2_bagfile_information: Info,
}

#[derive(Serialize, Deserialize)]
struct Nanos {
    nanoseconds: u64,
}

#[derive(Serialize, Deserialize)]
struct Epoch {
    nanoseconds_since_epoch: u64,
}

#[derive(Serialize, Deserialize)]
struct TopicMeta {
    name: String,
    #[serde(rename = "type")]
    type_name: String,
    serialization_format: String,
    #[serde(default)]
    offered_qos_profiles: serde_yaml_ng::Value,
    #[serde(default)]
    type_description_hash: String,
}

#[derive(Serialize, Deserialize)]
struct TopicCount {
    topic_metadata: TopicMeta,
    message_count: u64,
}

#[derive(Serialize, Deserialize)]
struct FileInfo {
    path: String,
    starting_time: Epoch,
    duration: Nanos,
    message_count: u64,
}

#[derive(Serialize, Deserialize)]
struct Info {
    version: u32,
    storage_identifier: String,
    duration: Nanos,
    starting_time: Epoch,
    message_count: u64,
    #[serde(default)]
    topics_with_message_count: Vec<TopicCount>,
    #[serde(default)]
    compression_format: String,
    #[serde(default)]
    compression_mode: String,
    #[serde(default)]
    relative_file_paths: Vec<String>,
    #[serde(default)]
    files: Vec<FileInfo>,
    #[serde(default)]
    custom_data: Option<std::collections::BTreeMap<String, String>>,
    #[serde(default)]
    ros_distro: String,
}

impl BagMetadata {
    fn to_info(&self) -> Info {
        Info {
            version: self.version,
            storage_identifier: self.storage_identifier.clone(),
            duration: Nanos { nanoseconds: self.duration_ns },
            starting_time: Epoch { nanoseconds_since_epoch: self.starting_time_ns },
            message_count: self.message_count,
            topics_with_message_count: self
                .topics
                .iter()
                .map(|t| TopicCount {
                    topic_metadata: TopicMeta {
                        name: t.name.clone(),
                        type_name: t.type_name.clone(),
                        serialization_format: t.serialization_format.clone(),
                        offered_qos_profiles: profiles_to_value(&t.offered_qos_profiles),
                        type_description_hash: t.type_description_hash.clone(),
                    },
                    message_count: t.message_count,
                })
                .collect(),
            compression_format: self.compression_format.clone(),
            compression_mode: self.compression_mode.clone(),
            relative_file_paths: self.relative_file_paths.clone(),
            files: self
                .files
                .iter()
                .map(|f| FileInfo {
                    path: f.path.clone(),
                    starting_time: Epoch { nanoseconds_since_epoch: f.starting_time_ns },
                    duration: Nanos { nanoseconds: f.duration_ns },
                    message_count: f.message_count,
                })
                .collect(),
            custom_data: None,
            ros_distro: self.ros_distro.clone(),
        }
    }

    /// The whole `metadata.yaml` text.
    pub fn to_yaml(&self) -> String {
        serde_yaml_ng::to_string(&Root { rosbag2_bagfile_information: self.to_info() }).unwrap_or_default()
    }

    /// The inner map alone: what rosbag2's MCAP plugin stores as `serialized_metadata` in
    /// the file's `rosbag2` metadata record, so that a lone .mcap carries it too.
    pub fn to_inner_yaml(&self) -> String {
        serde_yaml_ng::to_string(&self.to_info()).unwrap_or_default()
    }

    /// Parses `metadata.yaml` text; `source` names it in errors.
    pub fn from_yaml(text: &str, source: &str) -> BagResult<Self> {
        let err = |message: String| BagError::Metadata { path: source.to_string(), message };
        let root: Root = serde_yaml_ng::from_str(text).map_err(|e| err(e.to_string()))?;
        let i = root.rosbag2_bagfile_information;
        let mut topics = Vec::new();
        for t in i.topics_with_message_count {
            let qos = profiles_from_value(&t.topic_metadata.offered_qos_profiles)
                .map_err(|m| err(format!("topic {}: {m}", t.topic_metadata.name)))?;
            topics.push(TopicMetadata {
                name: t.topic_metadata.name,
                type_name: t.topic_metadata.type_name,
                serialization_format: t.topic_metadata.serialization_format,
                offered_qos_profiles: qos,
                type_description_hash: t.topic_metadata.type_description_hash,
                message_count: t.message_count,
            });
        }
        Ok(BagMetadata {
            version: i.version,
            storage_identifier: i.storage_identifier,
            starting_time_ns: i.starting_time.nanoseconds_since_epoch,
            duration_ns: i.duration.nanoseconds,
            message_count: i.message_count,
            topics,
            compression_format: i.compression_format,
            compression_mode: i.compression_mode,
            relative_file_paths: i.relative_file_paths,
            files: i
                .files
                .into_iter()
                .map(|f| FileMetadata {
                    path: f.path,
                    starting_time_ns: f.starting_time.nanoseconds_since_epoch,
                    duration_ns: f.duration.nanoseconds,
                    message_count: f.message_count,
                })
                .collect(),
            ros_distro: i.ros_distro,
        })
    }

    /// Reads `dir/metadata.yaml`.
    pub fn read_dir(dir: &Path) -> BagResult<Self> {
        let path = dir.join(METADATA_FILE);
        let text = std::fs::read_to_string(&path).map_err(super::io_err(&path))?;
        Self::from_yaml(&text, &path.display().to_string())
    }

    /// Writes `dir/metadata.yaml` atomically (temporary file, then rename), so a reader
    /// never sees half of it.
    pub fn write_dir(&self, dir: &Path) -> BagResult<()> {
        let path = dir.join(METADATA_FILE);
        let tmp = dir.join(format!("{METADATA_FILE}.tmp"));
        std::fs::write(&tmp, self.to_yaml()).map_err(super::io_err(&tmp))?;
        std::fs::rename(&tmp, &path).map_err(super::io_err(&path))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> BagMetadata {
        BagMetadata {
            version: METADATA_VERSION,
            storage_identifier: "mcap".into(),
            starting_time_ns: 1_765_000_000_123_456_789,
            duration_ns: 2_500_000_000,
            message_count: 3,
            topics: vec![TopicMetadata {
                name: "/joint_states".into(),
                type_name: "sensor_msgs/msg/JointState".into(),
                serialization_format: "cdr".into(),
                offered_qos_profiles: vec![BagQos::reliable(10)],
                type_description_hash: String::new(),
                message_count: 3,
            }],
            compression_format: String::new(),
            compression_mode: String::new(),
            relative_file_paths: vec!["b_0.mcap".into()],
            files: vec![FileMetadata {
                path: "b_0.mcap".into(),
                starting_time_ns: 1_765_000_000_123_456_789,
                duration_ns: 2_500_000_000,
                message_count: 3,
            }],
            ros_distro: "jazzy".into(),
        }
    }

    #[test]
    fn yaml_round_trip_and_v9_shape() {
        let m = sample();
        let text = m.to_yaml();
        assert!(text.starts_with("rosbag2_bagfile_information:"), "{text}");
        // v9: the QoS profiles are a YAML list, not a string.
        let v: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text).unwrap();
        let q = &v["rosbag2_bagfile_information"]["topics_with_message_count"][0]["topic_metadata"]["offered_qos_profiles"];
        assert!(q.is_sequence(), "{text}");
        assert_eq!(q[0]["reliability"].as_str(), Some("reliable"));
        assert_eq!(BagMetadata::from_yaml(&text, "t").unwrap(), m);
    }

    #[test]
    fn broken_metadata_is_a_one_line_error() {
        let e = BagMetadata::from_yaml("rosbag2_bagfile_information: {version: x}", "m.yaml").unwrap_err().to_string();
        assert!(e.starts_with("m.yaml: metadata.yaml:"), "{e}");
    }
}
