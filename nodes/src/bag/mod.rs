//! rosbag2 bags (Jazzy, MCAP storage) without ROS: the storage layer of `cricket bag`.
//!
//! A bag is a directory holding `metadata.yaml` (root key `rosbag2_bagfile_information`,
//! version 9 as Jazzy writes it) and one MCAP file with the `ros2` profile:
//! channels with `cdr` message encoding, `ros2msg` schemas named `pkg/msg/Type` whose text
//! carries every nested definition, channel metadata `offered_qos_profiles` (a YAML string)
//! and `topic_type_hash`, a `rosbag2` metadata record, chunk and message indexes and a
//! Statistics record in the summary. Any ROS 2 tool (`ros2 bag`, `rosbags`, the `mcap`
//! Python readers) reads it.
//!
//! - [`writer`]: [`BagWriter`] writes chunked (memory bounded by one chunk) and closes
//!   chunks by size or age, so a recorder killed with SIGKILL leaves a file readable up to
//!   its last complete chunk.
//! - [`reader`]: [`BagReader`] opens a bag directory or a lone `.mcap`, streams messages
//!   chunk by chunk, and on a truncated or corrupted file stops at the damage and says what
//!   is wrong and how much was readable ([`ReadDamage`]) instead of failing or panicking.
//! - [`info`]: the summary `ros2 bag info` prints, and whether the bag needs a reindex.
//! - [`reindex`]: rewrites a bag whose recorder died into a complete one (`ros2 bag reindex`).
//! - [`qos`], [`metadata`]: the QoS and `metadata.yaml` formats.
pub mod info;
pub mod metadata;
pub mod qos;
pub mod reader;
pub mod reindex;
#[cfg(test)]
mod tests;
pub mod writer;

pub use info::BagInfo;
pub use metadata::BagMetadata;
pub use qos::BagQos;
pub use reader::{BagMessage, BagReader, ReadDamage, TopicRecord};
pub use reindex::{ReindexReport, reindex};
pub use writer::{BagWriter, TopicSpec, WriterOptions};

/// What can go wrong reading or writing a bag: one line each, for the `cricket` command.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: MCAP: {source}")]
    Mcap {
        path: String,
        #[source]
        source: mcap::McapError,
    },
    #[error("{path}: metadata.yaml: {message}")]
    Metadata { path: String, message: String },
    #[error("{0}: neither a bag directory (metadata.yaml or .mcap inside) nor an .mcap file")]
    NotABag(String),
    #[error("{0}: output already exists; choose another -o DIR")]
    Exists(String),
    #[error("{path}: not a ROS 2 bag: MCAP profile is `{profile}`, expected `ros2`")]
    Profile { path: String, profile: String },
    #[error("{path}: {message}")]
    Invalid { path: String, message: String },
    #[error("topic {0} added twice with different types or QoS")]
    TopicConflict(String),
    #[error("bag writer option {name}: {message}")]
    Option { name: String, message: String },
}

pub type BagResult<T> = Result<T, BagError>;

pub(crate) fn io_err(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> BagError + '_ {
    move |source| BagError::Io { path: path.display().to_string(), source }
}

pub(crate) fn mcap_err(path: &std::path::Path) -> impl FnOnce(mcap::McapError) -> BagError + '_ {
    move |source| BagError::Mcap { path: path.display().to_string(), source }
}
