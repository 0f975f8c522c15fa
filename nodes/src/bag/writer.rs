//! Writes a rosbag2 bag directory (Jazzy `metadata.yaml` v9 + one MCAP file, `ros2` profile).
//!
//! Memory is bounded by one chunk: messages go into the current MCAP chunk, which is closed
//! and handed to the OS (with its message indexes) before it would pass `chunk_size_bytes`
//! or `max_loss_bytes` of message records, and once its first message is
//! [`WriterOptions::chunk_age_limit`] old (wall clock, whether log times are system or sim
//! time; the recorder polls [`BagWriter::flush_if_stale`] every `flush_check_period_s`). A
//! process killed without a chance to finish (SIGKILL) thus loses at most the open chunk:
//! less than `max_loss_s` and `max_loss_bytes` of the newest messages. Every chunk before it
//! is complete on disk; [`super::BagReader`] reads it and [`super::reindex`] rewrites the
//! file into a complete bag. [`BagWriter::finish`] writes the `rosbag2` metadata record, the
//! summary (schemas, channels, Statistics, chunk indexes, summary offsets) and then
//! `metadata.yaml`.
use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use locomotion::params::ParamSet;
use serde::Deserialize;

use super::metadata::{BagMetadata, FileMetadata, METADATA_VERSION, TopicMetadata};
use super::qos::{BagQos, profiles_to_string};
use super::{BagError, BagResult, io_err, mcap_err};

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
    /// Bytes of message records (uncompressed) a chunk holds at most.
    pub chunk_size_bytes: u64,
    /// A SIGKILL loses at most the messages of this many seconds (wall clock) before it.
    pub max_loss_s: f64,
    /// ... and at most this many bytes of message records.
    pub max_loss_bytes: u64,
    /// How often (s) the owner calls [`BagWriter::flush_if_stale`]; the age bound holds
    /// only if it does.
    pub flush_check_period_s: f64,
    /// `zstd`, `lz4` or `none`.
    pub compression: String,
    /// Worker threads of zstd (0: compress on the writing thread).
    pub compression_threads: u32,
}

impl WriterOptions {
    /// Reads the `bag_writer.*` parameters.
    pub fn from_params(params: &ParamSet) -> BagResult<Self> {
        let o: WriterOptions =
            params.section("bag_writer").map_err(|e| BagError::Option { name: "bag_writer".into(), message: e.to_string() })?;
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
        if self.max_loss_bytes == 0 {
            return Err(bad("max_loss_bytes", "must be > 0".into()));
        }
        if !(self.flush_check_period_s.is_finite() && self.flush_check_period_s > 0.0) {
            return Err(bad("flush_check_period_s", format!("must be a positive number, got {}", self.flush_check_period_s)));
        }
        if !(self.max_loss_s.is_finite() && self.max_loss_s > 2.0 * self.flush_check_period_s) {
            return Err(bad(
                "max_loss_s",
                format!("must be a number above 2 x flush_check_period_s ({} s), got {}", 2.0 * self.flush_check_period_s, self.max_loss_s),
            ));
        }
        self.mcap_compression()?;
        Ok(())
    }

    /// Age of its first message at which the open chunk is closed: `max_loss_s` less two
    /// check periods, one for the timer's granularity and one for the scheduling and DDS
    /// delivery of the messages around the kill.
    pub fn chunk_age_limit(&self) -> Duration {
        Duration::from_secs_f64(self.max_loss_s - 2.0 * self.flush_check_period_s)
    }

    /// Bytes of message records after which the open chunk is closed.
    pub fn chunk_byte_limit(&self) -> u64 {
        self.chunk_size_bytes.min(self.max_loss_bytes)
    }

    /// The period of [`BagWriter::flush_if_stale`] calls the age bound needs.
    pub fn flush_check_period(&self) -> Duration {
        Duration::from_secs_f64(self.flush_check_period_s)
    }

    fn mcap_compression(&self) -> BagResult<Option<mcap::Compression>> {
        match self.compression.as_str() {
            "zstd" => Ok(Some(mcap::Compression::Zstd)),
            "lz4" => Ok(Some(mcap::Compression::Lz4)),
            "none" | "" => Ok(None),
            other => Err(BagError::Option { name: "compression".into(), message: format!("`{other}` is not one of zstd, lz4, none") }),
        }
    }
}

struct TopicState {
    spec: TopicSpec,
    channel_id: u16,
    count: u64,
}

/// Bytes of an MCAP message record besides its data: opcode, length, channel id, sequence,
/// log time, publish time.
const MESSAGE_RECORD_OVERHEAD: u64 = 1 + 8 + 2 + 4 + 8 + 8;

/// Writes one bag directory. Call [`BagWriter::finish`] to close it properly.
pub struct BagWriter {
    dir: PathBuf,
    file_name: String,
    mcap_path: PathBuf,
    mcap: Option<mcap::Writer<BufWriter<File>>>,
    topics: Vec<TopicState>,
    by_name: HashMap<String, usize>,
    bounds: Option<(u64, u64)>,
    /// When the open chunk got its first message, and its message-record bytes.
    chunk_opened: Option<Instant>,
    chunk_bytes: u64,
    chunk_age_limit: Duration,
    chunk_byte_limit: u64,
    sequence: u32,
    /// Whether this writer made the bag directory (and so writes its `metadata.yaml`).
    owns_dir: bool,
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
        let stem = dir.file_name().map(|s| s.to_string_lossy().into_owned()).filter(|s| !s.is_empty()).unwrap_or_else(|| "bag".into());
        let mut w = Self::create_file(dir, &format!("{stem}_0.mcap"), options)?;
        w.owns_dir = true;
        Ok(w)
    }

    /// Creates (or truncates) the MCAP file `file_name` in the existing directory `dir`.
    pub(crate) fn create_file(dir: &Path, file_name: &str, options: &WriterOptions) -> BagResult<Self> {
        options.validate()?;
        let mcap_path = dir.join(file_name);
        let file = File::create(&mcap_path).map_err(io_err(&mcap_path))?;
        // The writer cuts chunks itself (size, loss bounds), so the crate's own size rule is off.
        let mcap = mcap::WriteOptions::new()
            .profile(PROFILE)
            .library(format!("cricket {}", env!("CARGO_PKG_VERSION")))
            .compression(options.mcap_compression()?)
            .compression_threads(options.compression_threads)
            .chunk_size(None)
            .create(BufWriter::new(file))
            .map_err(mcap_err(&mcap_path))?;
        Ok(BagWriter {
            dir: dir.to_path_buf(),
            file_name: file_name.to_string(),
            mcap_path,
            mcap: Some(mcap),
            topics: Vec::new(),
            by_name: HashMap::new(),
            bounds: None,
            chunk_opened: None,
            chunk_bytes: 0,
            chunk_age_limit: options.chunk_age_limit(),
            chunk_byte_limit: options.chunk_byte_limit(),
            sequence: 0,
            owns_dir: false,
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
        let schema_id = w.add_schema(&spec.type_name, SCHEMA_ENCODING, spec.schema_text.as_bytes()).map_err(mcap_err(&path))?;
        let mut meta = BTreeMap::new();
        meta.insert("offered_qos_profiles".to_string(), profiles_to_string(&spec.qos));
        meta.insert("topic_type_hash".to_string(), spec.type_hash.clone());
        let channel_id = w.add_channel(schema_id, &spec.name, MESSAGE_ENCODING, &meta).map_err(mcap_err(&path))?;
        self.topics.push(TopicState { spec: spec.clone(), channel_id, count: 0 });
        self.by_name.insert(spec.name.clone(), self.topics.len() - 1);
        Ok(TopicId(self.topics.len() - 1))
    }

    /// Writes one serialized message (CDR with its 4-byte encapsulation header), received at
    /// `log_time_ns` and published at `publish_time_ns` (ns since the epoch, or sim time),
    /// numbered by the writer.
    pub fn write(&mut self, topic: TopicId, log_time_ns: u64, publish_time_ns: u64, cdr: &[u8]) -> BagResult<()> {
        let sequence = self.sequence;
        self.write_numbered(topic, sequence, log_time_ns, publish_time_ns, cdr)?;
        self.sequence = self.sequence.wrapping_add(1);
        Ok(())
    }

    /// [`BagWriter::write`] with the message's sequence number given (a rewritten bag keeps
    /// the numbers of the original).
    pub fn write_numbered(&mut self, topic: TopicId, sequence: u32, log_time_ns: u64, publish_time_ns: u64, cdr: &[u8]) -> BagResult<()> {
        let path = self.mcap_path.clone();
        let channel_id = self
            .topics
            .get(topic.0)
            .map(|t| t.channel_id)
            .ok_or(BagError::Invalid { path: path.display().to_string(), message: format!("unknown topic id {}", topic.0) })?;
        let record_bytes = MESSAGE_RECORD_OVERHEAD + cdr.len() as u64;
        if self.chunk_bytes > 0 && self.chunk_bytes + record_bytes > self.chunk_byte_limit {
            self.flush()?;
        }
        self.flush_if_stale()?;
        let w = self.writer()?;
        let header = mcap::records::MessageHeader { channel_id, sequence, log_time: log_time_ns, publish_time: publish_time_ns };
        w.write_to_known_channel(&header, cdr).map_err(mcap_err(&path))?;
        self.topics[topic.0].count += 1;
        self.bounds = Some(match self.bounds {
            None => (log_time_ns, log_time_ns),
            Some((a, b)) => (a.min(log_time_ns), b.max(log_time_ns)),
        });
        self.chunk_opened.get_or_insert_with(Instant::now);
        self.chunk_bytes += record_bytes;
        Ok(())
    }

    /// Closes the open chunk and hands it to the OS if its first message was written
    /// [`WriterOptions::chunk_age_limit`] ago or more (wall clock, whatever time base the log
    /// times use). Recorders call this every `flush_check_period_s`, so that neither a quiet
    /// topic nor a kill keeps more than `max_loss_s` of messages from the disk.
    pub fn flush_if_stale(&mut self) -> BagResult<()> {
        if self.chunk_opened.is_some_and(|t| t.elapsed() >= self.chunk_age_limit) {
            self.flush()?;
        }
        Ok(())
    }

    /// Closes the open chunk and writes everything buffered to the file.
    pub fn flush(&mut self) -> BagResult<()> {
        let path = self.mcap_path.clone();
        self.writer()?.flush().map_err(mcap_err(&path))?;
        self.chunk_opened = None;
        self.chunk_bytes = 0;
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
        let meta = self.finish_file_inner()?;
        meta.write_dir(&self.dir)?;
        Ok(meta)
    }

    /// Finishes the MCAP file but writes no `metadata.yaml` (the caller writes one for a bag
    /// of several files). Returns this file's metadata.
    pub(crate) fn finish_file(mut self) -> BagResult<BagMetadata> {
        self.finish_file_inner()
    }

    fn finish_file_inner(&mut self) -> BagResult<BagMetadata> {
        let meta = self.metadata();
        let path = self.mcap_path.clone();
        let Some(mut w) = self.mcap.take() else {
            return Ok(meta);
        };
        let mut record = BTreeMap::new();
        record.insert("serialized_metadata".to_string(), meta.to_inner_yaml());
        record.insert("ROS_DISTRO".to_string(), ROS_DISTRO.to_string());
        w.write_metadata(&mcap::records::Metadata { name: "rosbag2".into(), metadata: record }).map_err(mcap_err(&path))?;
        w.finish().map_err(mcap_err(&path))?;
        let mut file = w.into_inner();
        std::io::Write::flush(&mut file).map_err(io_err(&path))?;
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
    /// leaves a complete bag (a complete file, if it does not own the directory); errors
    /// here have nowhere to go and are ignored.
    fn drop(&mut self) {
        if self.mcap.is_some()
            && let Ok(meta) = self.finish_file_inner()
            && self.owns_dir
        {
            let _ = meta.write_dir(&self.dir);
        }
    }
}
