//! Reads rosbag2 MCAP bags: a bag directory (`metadata.yaml` + .mcap files) or a lone .mcap.
//!
//! Messages are streamed record by record, one decompressed chunk in memory at a time.
//! Reading never trusts the file: a record whose length runs past the end of the file, a
//! chunk that fails to decompress or its CRC, a missing footer (a recorder killed with
//! SIGKILL) each become a [`ReadDamage`] that says what is wrong, where, and how much was
//! readable. A damaged chunk with an intact frame is skipped and reading goes on after it;
//! broken framing ends the file there. Every message of every complete, valid chunk before
//! the damage is delivered.
use std::collections::{HashMap, VecDeque};
use std::fs::File;
use std::io::{BufReader, ErrorKind, Read};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use mcap::records::Record;

use super::metadata::{BagMetadata, METADATA_FILE};
use super::qos::{BagQos, profiles_from_str};
use super::writer::PROFILE;
use super::{BagError, BagResult, io_err};

/// Largest uncompressed chunk the reader accepts. rosbag2 and our writer make chunks of
/// about 1 MiB (`params/bag.yaml`); a header claiming more than 1 GiB is taken as corrupt
/// rather than allocated (a flipped bit there could otherwise ask for terabytes).
pub const MAX_CHUNK_BYTES: u64 = 1 << 30;

/// A topic (MCAP channel with its schema) found in a bag file.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicRecord {
    pub channel_id: u16,
    pub name: String,
    /// `pkg/msg/Type` (the schema name).
    pub type_name: String,
    /// `ros2msg`, `ros2idl`, or empty for a schemaless channel.
    pub schema_encoding: String,
    pub schema_text: String,
    /// `cdr` for ROS 2.
    pub message_encoding: String,
    pub qos: Vec<BagQos>,
    /// Set when the channel's `offered_qos_profiles` could not be parsed.
    pub qos_problem: Option<String>,
    pub type_hash: String,
}

/// One message read from a bag.
#[derive(Debug, Clone)]
pub struct BagMessage {
    pub topic: Arc<TopicRecord>,
    pub sequence: u32,
    /// Receive time, ns (since the epoch, or sim time if the bag was recorded so).
    pub log_time_ns: u64,
    pub publish_time_ns: u64,
    /// Serialized message: CDR with its 4-byte encapsulation header.
    pub data: Vec<u8>,
}

impl BagMessage {
    /// Whether the topic's type is `T` (`pkg/msg/Type` or `pkg/Type`).
    pub fn is<T: cricket_msgs::RosMessage>(&self) -> bool {
        self.topic.type_name.replacen("/msg/", "/", 1) == T::TYPE_NAME.replacen("/msg/", "/", 1)
    }

    /// The message as `T`: its CDR after the 4-byte encapsulation header (little or big
    /// endian plain CDR, what rosbag2 stores). An error in one line when the type is not the
    /// topic's or the bytes are cut short.
    pub fn decode<T: cricket_msgs::RosMessage>(&self) -> Result<T, String> {
        let bad = |why: String| format!("{} message {} as {}: {why}", self.topic.name, self.sequence, T::TYPE_NAME);
        if !self.is::<T>() {
            return Err(bad(format!("the topic's type is {}", self.topic.type_name)));
        }
        let (head, body) = self.data.split_at_checked(4).ok_or_else(|| bad("shorter than its CDR header".into()))?;
        let r = match head[..2] {
            [0, 1] => cdr_encoding::from_bytes::<T, byteorder::LittleEndian>(body),
            [0, 0] => cdr_encoding::from_bytes::<T, byteorder::BigEndian>(body),
            _ => return Err(bad(format!("encapsulation {:02x}{:02x} is not plain CDR", head[0], head[1]))),
        };
        r.map(|(m, _)| m).map_err(|e| bad(e.to_string()))
    }
}

/// What is wrong with a bag file and how much of it was readable.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadDamage {
    pub file: PathBuf,
    /// Byte offset where the damage starts.
    pub offset: u64,
    pub file_len: u64,
    pub what: String,
    /// Whether reading went on after the damage (a bad chunk with intact framing).
    pub skipped: bool,
    /// Complete chunks and messages read from this file before the damage.
    pub chunks_before: u64,
    pub messages_before: u64,
}

impl std::fmt::Display for ReadDamage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let pct = if self.file_len > 0 { 100.0 * self.offset as f64 / self.file_len as f64 } else { 0.0 };
        write!(
            f,
            "{}: {} at byte {} of {}; readable before it: {} messages in {} complete chunks ({:.1} % of the file){}",
            self.file.display(),
            self.what,
            self.offset,
            self.file_len,
            self.messages_before,
            self.chunks_before,
            pct,
            if self.skipped { "; skipped it and read on" } else { "" }
        )
    }
}

/// An opened bag: where its files are and what its `metadata.yaml` says.
#[derive(Debug, Clone)]
pub struct BagReader {
    /// What the user named: a directory or a file.
    pub path: PathBuf,
    pub mcap_files: Vec<PathBuf>,
    /// `metadata.yaml`, when there is one and it parses.
    pub metadata: Option<BagMetadata>,
    /// Why `metadata.yaml` is missing or unusable (a bag directory only).
    pub metadata_problem: Option<String>,
}

impl BagReader {
    /// Opens a bag directory or a lone .mcap file. Fails only when there is nothing that
    /// could be a bag; damage inside the files shows up while reading.
    pub fn open(path: &Path) -> BagResult<Self> {
        let shown = path.display().to_string();
        if path.is_file() {
            return Ok(BagReader { path: path.into(), mcap_files: vec![path.into()], metadata: None, metadata_problem: None });
        }
        if !path.is_dir() {
            return Err(BagError::Io { path: shown, source: std::io::Error::new(ErrorKind::NotFound, "no such file or directory") });
        }
        let (metadata, metadata_problem) = if path.join(METADATA_FILE).exists() {
            match BagMetadata::read_dir(path) {
                Ok(m) => (Some(m), None),
                Err(e) => (None, Some(e.to_string())),
            }
        } else {
            (None, Some(format!("{shown}: no {METADATA_FILE} (recording did not finish?); reading the .mcap files directly")))
        };
        let mut files = Vec::new();
        if let Some(m) = &metadata {
            let rel: Vec<&String> = if m.relative_file_paths.is_empty() {
                m.files.iter().map(|f| &f.path).collect()
            } else {
                m.relative_file_paths.iter().collect()
            };
            for r in rel {
                let p = path.join(r);
                if !p.is_file() {
                    return Err(BagError::Invalid { path: shown, message: format!("metadata.yaml lists {r}, which is missing") });
                }
                files.push(p);
            }
            if m.storage_identifier != "mcap" {
                return Err(BagError::Invalid {
                    path: shown,
                    message: format!("storage `{}` is not supported, only mcap", m.storage_identifier),
                });
            }
        } else {
            let mut found: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(io_err(path))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
                .collect();
            found.sort();
            files = found;
        }
        if files.is_empty() {
            return Err(BagError::NotABag(shown));
        }
        Ok(BagReader { path: path.into(), mcap_files: files, metadata, metadata_problem })
    }

    /// Streams every readable message, file after file, in file order.
    pub fn messages(&self) -> MessageIter {
        MessageIter::new(self.mcap_files.clone())
    }
}

/// How reading a file ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum FileState {
    Records,
    Done,
}

struct FileScan {
    path: PathBuf,
    input: BufReader<File>,
    file_len: u64,
    pos: u64,
    chunks: u64,
    messages: u64,
    state: FileState,
    saw_data_end: bool,
}

/// Iterator over the messages of a bag; after it ends, [`MessageIter::damage`] tells what
/// was wrong and [`MessageIter::summary`] what was read.
pub struct MessageIter {
    pending_files: VecDeque<PathBuf>,
    current: Option<FileScan>,
    schemas: HashMap<u16, (String, String, String)>,
    channels: HashMap<u16, Arc<TopicRecord>>,
    queue: VecDeque<BagMessage>,
    damage: Vec<ReadDamage>,
    profile_problem: Option<String>,
    read: ReadSummary,
    /// Topics seen, by first appearance, across files (channel ids are per file).
    topics_seen: Vec<Arc<TopicRecord>>,
}

/// Totals of what was read.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReadSummary {
    pub files: u64,
    pub bytes: u64,
    pub chunks: u64,
    pub messages: u64,
    /// Files whose summary section and footer were present (finished properly).
    pub finished_files: u64,
    /// Messages on channels never declared (dropped).
    pub orphan_messages: u64,
}

impl MessageIter {
    fn new(files: Vec<PathBuf>) -> Self {
        MessageIter {
            pending_files: files.into(),
            current: None,
            schemas: HashMap::new(),
            channels: HashMap::new(),
            queue: VecDeque::new(),
            damage: Vec::new(),
            profile_problem: None,
            read: ReadSummary::default(),
            topics_seen: Vec::new(),
        }
    }

    /// Damage found so far (all of it once the iterator has ended).
    pub fn damage(&self) -> &[ReadDamage] {
        &self.damage
    }

    /// Totals read so far.
    pub fn summary(&self) -> &ReadSummary {
        &self.read
    }

    /// Topics found so far, in order of first appearance.
    pub fn topics(&self) -> &[Arc<TopicRecord>] {
        &self.topics_seen
    }

    /// A file whose MCAP profile is not `ros2` (read anyway; ROS tools refuse it).
    pub fn profile_problem(&self) -> Option<&str> {
        self.profile_problem.as_deref()
    }

    fn open_next_file(&mut self) -> Option<()> {
        let path = self.pending_files.pop_front()?;
        self.schemas.clear();
        self.channels.clear();
        self.read.files += 1;
        let file = match File::open(&path) {
            Ok(f) => f,
            Err(e) => {
                self.damage.push(ReadDamage {
                    file: path.clone(),
                    offset: 0,
                    file_len: 0,
                    what: format!("cannot open: {e}"),
                    skipped: false,
                    chunks_before: 0,
                    messages_before: 0,
                });
                return Some(());
            }
        };
        let file_len = file.metadata().map(|m| m.len()).unwrap_or(0);
        self.read.bytes += file_len;
        let mut scan = FileScan {
            path,
            input: BufReader::with_capacity(1 << 16, file),
            file_len,
            pos: 0,
            chunks: 0,
            messages: 0,
            state: FileState::Records,
            saw_data_end: false,
        };
        let mut magic = [0u8; 8];
        match read_full(&mut scan.input, &mut magic) {
            Ok(8) if magic == mcap::MAGIC => scan.pos = 8,
            _ => {
                let what =
                    if file_len < 8 { "file too short to be MCAP".to_string() } else { "not an MCAP file (bad magic bytes)".to_string() };
                self.push_damage(&scan, 0, what, false);
                scan.state = FileState::Done;
            }
        }
        self.current = Some(scan);
        Some(())
    }

    fn push_damage(&mut self, scan: &FileScan, offset: u64, what: String, skipped: bool) {
        self.damage.push(ReadDamage {
            file: scan.path.clone(),
            offset,
            file_len: scan.file_len,
            what,
            skipped,
            chunks_before: scan.chunks,
            messages_before: scan.messages,
        });
    }

    /// Reads the next top-level record of the current file, queueing any messages.
    fn step(&mut self) {
        let Some(mut scan) = self.current.take() else { return };
        if scan.state == FileState::Done {
            return;
        }
        let start = scan.pos;
        let mut head = [0u8; 9];
        match read_full(&mut scan.input, &mut head) {
            Ok(0) => {
                let what = if scan.saw_data_end {
                    "file ends after the data section, without summary and footer".to_string()
                } else {
                    "file ends without a footer (the recorder did not finish: killed?)".to_string()
                };
                self.push_damage(&scan, start, what, false);
                scan.state = FileState::Done;
                self.current = Some(scan);
                return;
            }
            Ok(9) => {}
            Ok(n) => {
                self.push_damage(&scan, start, format!("file cut inside a record header ({n} of 9 bytes)"), false);
                scan.state = FileState::Done;
                self.current = Some(scan);
                return;
            }
            Err(e) => {
                self.push_damage(&scan, start, format!("read error: {e}"), false);
                scan.state = FileState::Done;
                self.current = Some(scan);
                return;
            }
        }
        let opcode = head[0];
        let len = u64::from_le_bytes(head[1..9].try_into().unwrap_or([0; 8]));
        let body_start = start + 9;
        let remaining = scan.file_len.saturating_sub(body_start);
        if opcode == 0x06 && len == u64::MAX {
            let what = "unfinished chunk (placeholder header: the writer stopped while filling it)".to_string();
            self.push_damage(&scan, start, what, false);
            scan.state = FileState::Done;
            self.current = Some(scan);
            return;
        }
        if len > remaining {
            let what = format!("{} record of {len} bytes cut off ({remaining} bytes of it in the file)", record_name(opcode));
            self.push_damage(&scan, start, what, false);
            scan.state = FileState::Done;
            self.current = Some(scan);
            return;
        }
        let mut body = vec![0u8; len as usize];
        if let Err(e) = scan.input.read_exact(&mut body) {
            self.push_damage(&scan, start, format!("read error: {e}"), false);
            scan.state = FileState::Done;
            self.current = Some(scan);
            return;
        }
        scan.pos = body_start + len;
        match mcap::read::parse_record(opcode, &body) {
            Err(e) => {
                // The frame is intact (length fits), so reading can go on after it.
                self.push_damage(&scan, start, format!("corrupt {} record: {e}", record_name(opcode)), true);
            }
            Ok(Record::Header(h)) => {
                if h.profile != PROFILE {
                    self.profile_problem =
                        Some(format!("{}: MCAP profile is `{}`, not `ros2`: ROS 2 tools will refuse it", scan.path.display(), h.profile));
                }
            }
            Ok(Record::Chunk { header, data }) => match self.read_chunk(header, &data) {
                Ok(msgs) => {
                    scan.chunks += 1;
                    scan.messages += msgs.len() as u64;
                    self.read.chunks += 1;
                    self.read.messages += msgs.len() as u64;
                    self.queue.extend(msgs);
                }
                Err(what) => self.push_damage(&scan, start, format!("corrupt chunk: {what}"), true),
            },
            Ok(Record::DataEnd(_)) => scan.saw_data_end = true,
            Ok(Record::Footer(_)) => {
                let mut magic = [0u8; 8];
                match read_full(&mut scan.input, &mut magic) {
                    Ok(8) if magic == mcap::MAGIC => self.read.finished_files += 1,
                    _ => self.push_damage(&scan, scan.pos, "footer not followed by the closing magic bytes".into(), false),
                }
                scan.state = FileState::Done;
            }
            Ok(rec) => {
                if let Some(m) = self.absorb(rec) {
                    scan.messages += 1;
                    self.read.messages += 1;
                    self.queue.push_back(m);
                }
            }
        }
        self.current = Some(scan);
    }

    /// Decompresses and checks a chunk; all of its messages, or an error.
    fn read_chunk(&mut self, header: mcap::records::ChunkHeader, data: &[u8]) -> Result<Vec<BagMessage>, String> {
        if header.uncompressed_size > MAX_CHUNK_BYTES {
            return Err(format!(
                "header claims {} bytes uncompressed (more than the {MAX_CHUNK_BYTES} accepted)",
                header.uncompressed_size
            ));
        }
        let reader = mcap::read::ChunkReader::new(header, data).map_err(|e| e.to_string())?;
        let mut records = Vec::new();
        for r in reader {
            records.push(r.map_err(|e| e.to_string())?);
        }
        let mut msgs: Vec<BagMessage> = records.into_iter().filter_map(|r| self.absorb(r)).collect();
        msgs.sort_by_key(|m| m.log_time_ns);
        Ok(msgs)
    }

    /// Takes in a schema, channel or message record; returns the message, if one.
    fn absorb(&mut self, rec: Record<'_>) -> Option<BagMessage> {
        match rec {
            Record::Schema { header, data } => {
                self.schemas.insert(header.id, (header.name.clone(), header.encoding.clone(), String::from_utf8_lossy(&data).into_owned()));
                None
            }
            Record::Channel(c) => {
                if self.channels.contains_key(&c.id) {
                    return None;
                }
                let (type_name, schema_encoding, schema_text) = self.schemas.get(&c.schema_id).cloned().unwrap_or_default();
                let qos_text = c.metadata.get("offered_qos_profiles").cloned().unwrap_or_default();
                let (qos, qos_problem) = match profiles_from_str(&qos_text) {
                    Ok(q) => (q, None),
                    Err(e) => (Vec::new(), Some(e)),
                };
                let topic = Arc::new(TopicRecord {
                    channel_id: c.id,
                    name: c.topic.clone(),
                    type_name,
                    schema_encoding,
                    schema_text,
                    message_encoding: c.message_encoding.clone(),
                    qos,
                    qos_problem,
                    type_hash: c.metadata.get("topic_type_hash").cloned().unwrap_or_default(),
                });
                if !self.topics_seen.iter().any(|t| t.name == topic.name && t.type_name == topic.type_name) {
                    self.topics_seen.push(topic.clone());
                }
                self.channels.insert(c.id, topic);
                None
            }
            Record::Message { header, data } => match self.channels.get(&header.channel_id) {
                Some(topic) => Some(BagMessage {
                    topic: topic.clone(),
                    sequence: header.sequence,
                    log_time_ns: header.log_time,
                    publish_time_ns: header.publish_time,
                    data: data.into_owned(),
                }),
                None => {
                    self.read.orphan_messages += 1;
                    None
                }
            },
            _ => None,
        }
    }
}

impl Iterator for MessageIter {
    type Item = BagMessage;

    fn next(&mut self) -> Option<BagMessage> {
        loop {
            if let Some(m) = self.queue.pop_front() {
                return Some(m);
            }
            match &self.current {
                Some(s) if s.state != FileState::Done => self.step(),
                _ => {
                    self.current = None;
                    self.open_next_file()?;
                }
            }
        }
    }
}

/// Reads until `buf` is full or the input ends; returns how many bytes were read.
fn read_full(r: &mut impl Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut n = 0;
    while n < buf.len() {
        match r.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(n)
}

fn record_name(op: u8) -> String {
    match op {
        0x01 => "header".into(),
        0x02 => "footer".into(),
        0x03 => "schema".into(),
        0x04 => "channel".into(),
        0x05 => "message".into(),
        0x06 => "chunk".into(),
        0x07 => "message index".into(),
        0x08 => "chunk index".into(),
        0x09 => "attachment".into(),
        0x0A => "attachment index".into(),
        0x0B => "statistics".into(),
        0x0C => "metadata".into(),
        0x0D => "metadata index".into(),
        0x0E => "summary offset".into(),
        0x0F => "data end".into(),
        o => format!("opcode 0x{o:02x}"),
    }
}
