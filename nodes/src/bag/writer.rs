//! Writes a rosbag2 bag directory (Jazzy `metadata.yaml` v9 + one MCAP file, `ros2` profile).
//!
//! Memory is bounded by one chunk: messages go into the current MCAP chunk, which is closed
//! and written out (with its message indexes) when it reaches `chunk_size_bytes` of
//! uncompressed data or when its first message was written `max_chunk_age_s` ago (wall
//! clock, whether log times are system or sim time). A process killed
//! without a chance to finish (SIGKILL) thus loses at most the open chunk; every chunk before
//! it is complete on disk and [`super::BagReader`] reads it. [`BagWriter::finish`] writes the
//! `rosbag2` metadata record, the summary (schemas, channels, Statistics, chunk indexes,
//! summary offsets) and then `metadata.yaml`.
use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use locomotion::params::ParamSet;
use serde::Deserialize;

use super::metadata::{BagMetadata, FileMetadata, TopicMetadata, METADATA_VERSION};
use super::qos::{profiles_to_string, BagQos};
use super::{io_err, mcap_err, BagError, BagResult};

/// MCAP schema encoding of ROS 2 `.msg` definitions.
pub const SCHEMA_ENCODING: &str = "ros2msg";
/// MCAP message encoding of ROS 2 serialized messages.
pub const MESSAGE_ENCODING: &str = "cdr";
/// MCAP header profile of ROS 2 bags.
pub const PROFILE: &str = "ros2";
/// ROS distribution named in the bag (what our wire types and QoS follow).
pub const ROS_DISTRO: &str = "jazzy";

/// A topic as the bag stores it.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicSpec {
    /// Topic name, e.g. `/joint_states`.
    pub name: String,
    /// ROS type name `pkg/msg/Type`.
    pub type_name: String,
    /// `ros2msg` schema: the type's `.msg` text followed, for each nested type, by a line of
    /// 80 `=`, `MSG: pkg/msg/Type` and that type's text.
    pub schema_text: String,
    /// QoS profiles the topic's publishers offer.
    pub qos: Vec<BagQos>,
    /// RIHS01 type hash, empty when not known.
    pub type_hash: String,
}

/// How the writer chunks and compresses; read from `params/bag.yaml` (node `/cricket_bag`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct WriterOptions {
    /// Uncompressed bytes after which a chunk is closed.
    pub chunk_size_bytes: u64,
    /// A chunk whose first message was written this long ago (wall clock, s) is closed and
    /// handed to the OS.
    pub max_chunk_age_s: f64,
    /// `zstd`, `lz4` or `none`.
    pub compression: String,
    /// Worker threads of zstd (0: compress on the writing thread).
    pub compression_threads: u32,
}

impl WriterOptions {
    /// Reads the `bag_writer.*` parameters.
    pub fn from_params(params: &ParamSet) -> BagResult<Self> {
        let o: WriterOptions = params
            .section("bag_writer")
            .map_err(|e| BagError::Option { name: "bag_writer".into(), message: e.to_string() })?;
        o.validate()?;
        Ok(o)
    }

    /// The defaults of `params/bag.yaml`.
    pub fn load_default() -> BagResult<Self> {
        let p = locomotion::params::load_default("bag.yaml", "/cricket_bag")
            .map_err(|e| BagError::Option { name: "params/bag.yaml".into(), message: e.to_string() })?;
        Self::from_params(&p)
    }

    fn validate(&self) -> BagResult<()> {
        let bad = |name: &str, message: String| BagError::Option { name: name.into(), message };
        if self.chunk_size_bytes == 0 {
            return Err(bad("chunk_size_bytes", "must be > 0".into()));
        }
        if !(self.max_chunk_age_s.is_finite() && self.max_chunk_age_s > 0.0) {
            return Err(bad("max_chunk_age_s", format!("must be a positive number, got {}", self.max_chunk_age_s)));
        }
        self.mcap_compression()?;
        Ok(())
    }

    fn mcap_compression(&self) -> BagResult<Option<mcap::Compression>> {
        match self.compression.as_str() {
            "zstd" => Ok(Some(mcap::Compression::Zstd)),
            "lz4" => Ok(Some(mcap::Compression::Lz4)),
            "none" | "" => Ok(None),
            other => Err(BagError::Option {
                name: "compression".into(),
                message: format!("`{other}` is not one of zstd, lz4, none"),
            }),
        }
    }
}

struct TopicState {
    spec: TopicSpec,
    channel_id: u16,
    count: u64,
}

/// Writes one bag directory. Call [`BagWriter::finish`] to close it properly.
pub struct BagWriter {
    dir: PathBuf,
    file_name: String,
    mcap_path: PathBuf,
    mcap: Option<mcap::Writer<BufWriter<File>>>,
    topics: Vec<TopicState>,
    by_name: HashMap<String, usize>,
    bounds: Option<(u64, u64)>,
    chunk_opened: Option<std::time::Instant>,
    max_chunk_age: std::time::Duration,
    sequence: u32,
}

/// Index of a topic added to a [`BagWriter`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct TopicId(usize);

impl BagWriter {
    /// Creates the bag directory `dir` (which must not exist, as with `ros2 bag record -o`)
    /// and its MCAP file `<dir name>_0.mcap`.
    pub fn create(dir: &Path, options: &WriterOptions) -> BagResult<Self> {
        options.validate()?;
        if dir.exists() {
            return Err(BagError::Exists(dir.display().to_string()));
        }
        std::fs::create_dir_all(dir).map_err(io_err(dir))?;
        let stem = dir
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .filter(|s| !s.is_empty())
            .unwrap_or_else(|| "bag".into());
        let file_name = format!("{stem}_0.mcap");
        let mcap_path = dir.join(&file_name);
        let file = File::create(&mcap_path).map_err(io_err(&mcap_path))?;
        let mcap = mcap::WriteOptions::new()
            .profile(PROFILE)
            .library(format!("cricket {}", env!("CARGO_PKG_VERSION")))
            .compression(options.mcap_compression()?)
            .compression_threads(options.compression_threads)
            .chunk_size(Some(options.chunk_size_bytes))
            .create(BufWriter::new(file))
            .map_err(mcap_err(&mcap_path))?;
        Ok(BagWriter {
            dir: dir.to_path_buf(),
            file_name,
            mcap_path,
            mcap: Some(mcap),
            topics: Vec::new(),
            by_name: HashMap::new(),
            bounds: None,
            chunk_opened: None,
            max_chunk_age: std::time::Duration::from_secs_f64(options.max_chunk_age_s),
            sequence: 0,
        })
    }

    /// The bag directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The MCAP file being written.
    pub fn mcap_path(&self) -> &Path {
        &self.mcap_path
    }

    fn writer(&mut self) -> BagResult<&mut mcap::Writer<BufWriter<File>>> {
        let path = self.mcap_path.display().to_string();
        self.mcap.as_mut().ok_or(BagError::Invalid { path, message: "bag already finished".into() })
    }

    /// Adds a topic (schema and channel). Adding the same topic again returns the same id; the
    /// same name with another type, schema or QoS is an error.
    pub fn add_topic(&mut self, spec: &TopicSpec) -> BagResult<TopicId> {
        if let Some(&i) = self.by_name.get(&spec.name) {
            if self.topics[i].spec != *spec {
                return Err(BagError::TopicConflict(spec.name.clone()));
            }
            return Ok(TopicId(i));
        }
        let path = self.mcap_path.clone();
        let w = self.writer()?;
        let schema_id = w
            .add_schema(&spec.type_name, SCHEMA_ENCODING, spec.schema_text.as_bytes())
            .map_err(mcap_err(&path))?;
        let mut meta = BTreeMap::new();
        meta.insert("offered_qos_profiles".to_string(), profiles_to_string(&spec.qos));
        meta.insert("topic_type_hash".to_string(), spec.type_hash.clone());
        let channel_id = w
            .add_channel(schema_id, &spec.name, MESSAGE_ENCODING, &meta)
            .map_err(mcap_err(&path))?;
        self.topics.push(TopicState { spec: spec.clone(), channel_id, count: 0 });
        self.by_name.insert(spec.name.clone(), self.topics.len() - 1);
        Ok(TopicId(self.topics.len() - 1))
    }

    /// Writes one serialized message (CDR with its 4-byte encapsulation header), received at
    /// `log_time_ns` and published at `publish_time_ns` (ns since the epoch, or sim time).
    pub fn write(&mut self, topic: TopicId, log_time_ns: u64, publish_time_ns: u64, cdr: &[u8]) -> BagResult<()> {
        let path = self.mcap_path.clone();
        let channel_id = self
            .topics
            .get(topic.0)
            .map(|t| t.channel_id)
            .ok_or(BagError::Invalid { path: path.display().to_string(), message: format!("unknown topic id {}", topic.0) })?;
        self.flush_if_stale()?;
        let sequence = self.sequence;
        let w = self.writer()?;
        let header = mcap::records::MessageHeader { channel_id, sequence, log_time: log_time_ns, publish_time: publish_time_ns };
        w.write_to_known_channel(&header, cdr).map_err(mcap_err(&path))?;
        self.sequence = self.sequence.wrapping_add(1);
        self.topics[topic.0].count += 1;
        self.bounds = Some(match self.bounds {
            None => (log_time_ns, log_time_ns),
            Some((a, b)) => (a.min(log_time_ns), b.max(log_time_ns)),
        });
        self.chunk_opened.get_or_insert_with(std::time::Instant::now);
        Ok(())
    }

    /// Closes the open chunk and hands it to the OS if its first message was written
    /// `max_chunk_age_s` ago or more (wall clock, whatever time base the log times use).
    /// Recorders call this on a timer so that a quiet topic does not keep data in memory.
    pub fn flush_if_stale(&mut self) -> BagResult<()> {
        if self.chunk_opened.is_some_and(|t| t.elapsed() >= self.max_chunk_age) {
            self.flush()?;
        }
        Ok(())
    }

    /// Closes the open chunk and writes everything buffered to the file.
    pub fn flush(&mut self) -> BagResult<()> {
        let path = self.mcap_path.clone();
        self.writer()?.flush().map_err(mcap_err(&path))?;
        self.chunk_opened = None;
        Ok(())
    }

    /// Messages written so far.
    pub fn message_count(&self) -> u64 {
        self.topics.iter().map(|t| t.count).sum()
    }

    /// The metadata of what has been written so far.
    pub fn metadata(&self) -> BagMetadata {
        let (start, end) = self.bounds.unwrap_or((0, 0));
        let count = self.message_count();
        BagMetadata {
            version: METADATA_VERSION,
            storage_identifier: "mcap".into(),
            starting_time_ns: start,
            duration_ns: end - start,
            message_count: count,
            topics: self
                .topics
                .iter()
                .map(|t| TopicMetadata {
                    name: t.spec.name.clone(),
                    type_name: t.spec.type_name.clone(),
                    serialization_format: MESSAGE_ENCODING.into(),
                    offered_qos_profiles: t.spec.qos.clone(),
                    type_description_hash: t.spec.type_hash.clone(),
                    message_count: t.count,
                })
                .collect(),
            compression_format: String::new(),
            compression_mode: String::new(),
            relative_file_paths: vec![self.file_name.clone()],
            files: vec![FileMetadata {
                path: self.file_name.clone(),
                starting_time_ns: start,
                duration_ns: end - start,
                message_count: count,
            }],
            ros_distro: ROS_DISTRO.into(),
        }
    }

    /// Finishes the MCAP file (metadata record, summary with Statistics and chunk indexes)
    /// and writes `metadata.yaml`. Returns the metadata written.
    pub fn finish(mut self) -> BagResult<BagMetadata> {
        self.finish_inner()
    }

    fn finish_inner(&mut self) -> BagResult<BagMetadata> {
        let meta = self.metadata();
        let path = self.mcap_path.clone();
        let Some(mut w) = self.mcap.take() else {
            return Ok(meta);
        };
        let mut record = BTreeMap::new();
        record.insert("serialized_metadata".to_string(), meta.to_inner_yaml());
        record.insert("ROS_DISTRO".to_string(), ROS_DISTRO.to_string());
        w.write_metadata(&mcap::records::Metadata { name: "rosbag2".into(), metadata: record })
            .map_err(mcap_err(&path))?;
        w.finish().map_err(mcap_err(&path))?;
        let mut file = w.into_inner();
        std::io::Write::flush(&mut file).map_err(io_err(&path))?;
        meta.write_dir(&self.dir)?;
        Ok(meta)
    }
}

impl BagWriter {
    /// Stops without finishing and without flushing buffered bytes, as a process killed
    /// with SIGKILL would (for tests of the readers' recovery; leaks the file handle).
    #[doc(hidden)]
    pub fn abandon_like_sigkill(mut self) {
        if let Some(w) = self.mcap.take() {
            std::mem::forget(w);
        }
    }
}

impl Drop for BagWriter {
    /// A writer dropped without [`BagWriter::finish`] (an early return on error) still
    /// leaves a complete bag; errors here have nowhere to go and are ignored.
    fn drop(&mut self) {
        let _ = self.finish_inner();
    }
}
