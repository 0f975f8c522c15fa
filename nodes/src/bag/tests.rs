//! Tests of the bag storage layer against the `mcap` crate's own summary/index reader
//! (an independent second reading of what the writer produced).
use std::path::{Path, PathBuf};

use super::metadata::{BagMetadata, METADATA_FILE};
use super::*;

fn tmp(name: &str) -> PathBuf {
    let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap().as_nanos();
    std::env::temp_dir().join(format!("cricket_bag_{name}_{}_{nanos}", std::process::id()))
}

/// Small chunks so that a few thousand messages span many chunks.
fn small_chunks() -> WriterOptions {
    WriterOptions {
        chunk_size_bytes: 4096,
        max_loss_s: 1.0e3,
        max_loss_bytes: 1 << 30,
        flush_check_period_s: 0.05,
        compression: "zstd".into(),
        compression_threads: 0,
    }
}

fn float64_topic() -> TopicSpec {
    TopicSpec {
        name: "/energy".into(),
        type_name: "std_msgs/msg/Float64".into(),
        schema_text: "float64 data\n".into(),
        qos: vec![BagQos::reliable(10)],
        type_hash: String::new(),
    }
}

fn clock_topic() -> TopicSpec {
    let sep = "=".repeat(80);
    TopicSpec {
        name: "/clock".into(),
        type_name: "rosgraph_msgs/msg/Clock".into(),
        schema_text: format!("builtin_interfaces/Time clock\n{sep}\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"),
        qos: vec![BagQos::reliable(1)],
        type_hash: String::new(),
    }
}

/// CDR (little endian, 4-byte encapsulation header) of std_msgs/Float64.
fn cdr_f64(x: f64) -> Vec<u8> {
    let mut v = vec![0, 1, 0, 0];
    v.extend_from_slice(&x.to_le_bytes());
    v
}

/// CDR of rosgraph_msgs/Clock.
fn cdr_clock(ns: u64) -> Vec<u8> {
    let mut v = vec![0, 1, 0, 0];
    v.extend_from_slice(&((ns / 1_000_000_000) as i32).to_le_bytes());
    v.extend_from_slice(&((ns % 1_000_000_000) as u32).to_le_bytes());
    v
}

const T0: u64 = 1_765_000_000_000_000_000;

/// What was written: (topic name, log time, bytes).
type Written = Vec<(String, u64, Vec<u8>)>;

/// 3000 Float64 at 1 kHz and a Clock every 100 ms.
fn write_sample(dir: &Path, opts: &WriterOptions) -> (BagWriter, Written) {
    let mut w = BagWriter::create(dir, opts).unwrap();
    let e = w.add_topic(&float64_topic()).unwrap();
    let c = w.add_topic(&clock_topic()).unwrap();
    let mut written = Vec::new();
    for i in 0..3000u64 {
        let t = T0 + i * 1_000_000;
        let d = cdr_f64(i as f64 * 0.25);
        w.write(e, t, t, &d).unwrap();
        written.push(("/energy".to_string(), t, d));
        if i % 100 == 0 {
            let d = cdr_clock(t);
            w.write(c, t, t, &d).unwrap();
            written.push(("/clock".to_string(), t, d));
        }
    }
    (w, written)
}

fn read_all(path: &Path) -> (Vec<BagMessage>, Vec<ReadDamage>) {
    let bag = BagReader::open(path).unwrap();
    let mut it = bag.messages();
    let msgs: Vec<BagMessage> = it.by_ref().collect();
    (msgs, it.damage().to_vec())
}

fn assert_prefix(got: &[BagMessage], written: &Written) {
    assert!(got.len() <= written.len());
    for (g, w) in got.iter().zip(written) {
        assert_eq!((&g.topic.name, g.log_time_ns, &g.data), (&w.0, w.1, &w.2));
    }
}

/// Messages in each chunk (from the MCAP summary's chunk and message indexes): (end offset
/// of the chunk record, messages in it).
fn chunk_extents(mcap_bytes: &[u8]) -> Vec<(u64, u64, u64)> {
    let s = mcap::read::Summary::read(mcap_bytes).unwrap().expect("finished file has a summary");
    s.chunk_indexes
        .iter()
        .map(|ci| {
            let idx = s.read_message_indexes(mcap_bytes, ci).unwrap();
            let n: usize = idx.values().map(|v| v.len()).sum();
            (ci.chunk_start_offset, ci.chunk_start_offset + ci.chunk_length, n as u64)
        })
        .collect()
}

#[test]
fn round_trip_matches_what_was_written_and_the_summary_agrees() {
    let dir = tmp("roundtrip");
    let (w, written) = write_sample(&dir, &small_chunks());
    let meta = w.finish().unwrap();
    let (msgs, damage) = read_all(&dir);
    assert!(damage.is_empty(), "{damage:?}");
    assert_eq!(msgs.len(), written.len());
    assert_prefix(&msgs, &written);
    let clock = msgs.iter().find(|m| m.topic.name == "/clock").unwrap();
    assert!(clock.topic.schema_text.contains(&format!("{}\nMSG: builtin_interfaces/Time\n", "=".repeat(80))));
    assert_eq!(clock.topic.schema_encoding, "ros2msg");
    assert_eq!(clock.topic.message_encoding, "cdr");
    assert_eq!(clock.topic.qos, vec![BagQos::reliable(1)]);

    // metadata.yaml as written and as read back.
    let on_disk = BagMetadata::read_dir(&dir).unwrap();
    assert_eq!(on_disk, meta);
    assert_eq!(on_disk.version, 9);
    assert_eq!(on_disk.message_count, written.len() as u64);
    assert_eq!(on_disk.duration_ns, 2999 * 1_000_000);
    assert_eq!(on_disk.topics.iter().map(|t| t.message_count).sum::<u64>(), written.len() as u64);

    // The mcap crate's summary reader: Statistics, chunk indexes, message indexes, metadata.
    let path = dir.join(&on_disk.relative_file_paths[0]);
    let bytes = std::fs::read(&path).unwrap();
    let s = mcap::read::Summary::read(&bytes).unwrap().unwrap();
    let stats = s.stats.clone().unwrap();
    assert_eq!(stats.message_count, written.len() as u64);
    assert_eq!(stats.message_start_time, T0);
    assert_eq!(stats.message_end_time, T0 + 2999 * 1_000_000);
    assert_eq!(stats.chunk_count as usize, s.chunk_indexes.len());
    assert!(s.chunk_indexes.len() > 5, "small chunks: {}", s.chunk_indexes.len());
    let per_chunk: u64 = chunk_extents(&bytes).iter().map(|c| c.2).sum();
    assert_eq!(per_chunk, written.len() as u64);
    assert_eq!(s.metadata_indexes.iter().filter(|m| m.name == "rosbag2").count(), 1);
    let md = mcap::read::metadata(&bytes, &s.metadata_indexes[0]).unwrap();
    assert_eq!(md.metadata["ROS_DISTRO"], "jazzy");
    assert!(md.metadata["serialized_metadata"].contains("topics_with_message_count"));
    for ch in s.channels.values() {
        assert!(ch.metadata.contains_key("offered_qos_profiles"));
        assert!(ch.metadata.contains_key("topic_type_hash"));
    }
    match mcap::read::LinearReader::new(&bytes).unwrap().next().unwrap().unwrap() {
        mcap::records::Record::Header(h) => assert_eq!(h.profile, "ros2"),
        r => panic!("first record {r:?}"),
    }
    // The info summary reads the same numbers.
    let info = BagInfo::read(&dir).unwrap();
    assert!(info.problems.is_empty(), "{:?}", info.problems);
    assert!(info.finished);
    assert_eq!(info.messages, written.len() as u64);
    assert_eq!(info.duration_ns(), 2999 * 1_000_000);
    let energy = info.topics.iter().find(|t| t.name == "/energy").unwrap();
    assert_eq!((energy.count, energy.qos[0].as_str()), (3000, "reliable, volatile, keep_last 10"));
    let text = info.to_string();
    assert!(text.contains("Topic: /energy | Type: std_msgs/msg/Float64 | Count: 3000 | Serialization Format: cdr"), "{text}");
    // A lone .mcap reads the same.
    assert_eq!(read_all(&path).0.len(), written.len());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn truncated_files_read_up_to_the_last_complete_chunk() {
    let dir = tmp("trunc");
    let (w, written) = write_sample(&dir, &small_chunks());
    let meta = w.finish().unwrap();
    let full = std::fs::read(dir.join(&meta.relative_file_paths[0])).unwrap();
    let chunks = chunk_extents(&full);
    let data_end = chunks.last().unwrap().1;
    let len = full.len() as u64;
    let mid_chunk = (chunks[3].0 + chunks[3].1) / 2;
    let cuts = [0, 5, 8, 12, chunks[0].1, mid_chunk, chunks[3].1, data_end / 2, data_end * 3 / 4, data_end, len - 20, len - 1];
    for &cut in &cuts {
        let p = tmp("cut").with_extension("mcap");
        std::fs::write(&p, &full[..cut as usize]).unwrap();
        let (msgs, damage) = read_all(&p);
        // Independent expectation: every chunk whose record lies wholly before the cut.
        let expected: u64 = chunks.iter().filter(|c| c.1 <= cut).map(|c| c.2).sum();
        assert_eq!(msgs.len() as u64, expected, "cut at {cut} of {len}");
        assert_prefix(&msgs, &written);
        assert!(!damage.is_empty(), "cut at {cut}: damage must be reported");
        let d = &damage[0];
        assert_eq!(d.messages_before, expected);
        assert_eq!(d.file_len, cut);
        let info = BagInfo::read(&p).unwrap();
        assert!(!info.finished && !info.problems.is_empty());
        assert_eq!(info.messages, expected);
        std::fs::remove_file(&p).unwrap();
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn killed_recorder_leaves_a_bag_readable_up_to_its_last_flushed_chunk() {
    let dir = tmp("sigkill");
    let (mut w, mut written) = write_sample(&dir, &small_chunks());
    w.flush().unwrap();
    let flushed = written.len();
    let e = w.add_topic(&float64_topic()).unwrap();
    // Enough after the flush that the write buffer spills a partial chunk into the file.
    for i in 0..5000u64 {
        let t = T0 + 10_000_000_000 + i * 1_000_000;
        let d = cdr_f64(-(i as f64));
        w.write(e, t, t, &d).unwrap();
        written.push(("/energy".into(), t, d));
    }
    let mcap_path = w.mcap_path().to_path_buf();
    w.abandon_like_sigkill();
    assert!(!dir.join(METADATA_FILE).exists());
    let (msgs, damage) = read_all(&dir);
    assert!(msgs.len() >= flushed && msgs.len() < written.len(), "{} of {}", msgs.len(), written.len());
    assert_prefix(&msgs, &written);
    assert_eq!(damage.len(), 1, "{damage:?}");
    assert!(!damage[0].skipped);
    let info = BagInfo::read(&dir).unwrap();
    assert_eq!(info.messages as usize, msgs.len());
    assert!(info.problems.iter().any(|p| p.contains("no metadata.yaml")), "{:?}", info.problems);
    assert!(info.problems.iter().any(|p| p.contains(&mcap_path.display().to_string())), "{:?}", info.problems);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_corrupted_chunk_is_skipped_and_the_rest_is_read() {
    let dir = tmp("corrupt");
    let (w, written) = write_sample(&dir, &small_chunks());
    let meta = w.finish().unwrap();
    let path = dir.join(&meta.relative_file_paths[0]);
    let mut bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_extents(&bytes);
    let (start, end, lost) = chunks[2];
    // Flip bytes well inside the compressed data of the third chunk.
    for b in &mut bytes[((start + end) / 2) as usize..((start + end) / 2 + 8) as usize] {
        *b ^= 0xA5;
    }
    std::fs::write(&path, &bytes).unwrap();
    let (msgs, damage) = read_all(&dir);
    assert_eq!(msgs.len() as u64, written.len() as u64 - lost);
    let before: u64 = chunks[..2].iter().map(|c| c.2).sum();
    assert_prefix(&msgs[..before as usize], &written);
    assert_eq!(damage.len(), 1, "{damage:?}");
    assert!(damage[0].skipped && damage[0].offset == start, "{damage:?}");
    let info = BagInfo::read(&dir).unwrap();
    // metadata.yaml still counts the lost messages: info says so.
    assert!(info.problems.iter().any(|p| p.contains("metadata.yaml counts")), "{:?}", info.problems);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_chunk_header_claiming_terabytes_is_damage_not_an_allocation() {
    let dir = tmp("huge");
    let (w, written) = write_sample(&dir, &small_chunks());
    let meta = w.finish().unwrap();
    let path = dir.join(&meta.relative_file_paths[0]);
    let mut bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_extents(&bytes);
    // Chunk record: opcode, length (u64), start time, end time, then uncompressed_size.
    let at = (chunks[1].0 + 1 + 8 + 16) as usize;
    bytes[at..at + 8].copy_from_slice(&(1u64 << 42).to_le_bytes());
    std::fs::write(&path, &bytes).unwrap();
    let (msgs, damage) = read_all(&path);
    assert_eq!(msgs.len() as u64, written.len() as u64 - chunks[1].2);
    assert_eq!(damage.len(), 1);
    assert!(damage[0].skipped && damage[0].what.contains("uncompressed"), "{damage:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn garbage_and_missing_inputs_give_errors_not_panics() {
    let p = tmp("garbage").with_extension("mcap");
    for content in [Vec::new(), b"hello".to_vec(), (0..5000u32).map(|i| (i * 7919 % 251) as u8).collect()] {
        std::fs::write(&p, &content).unwrap();
        let (msgs, damage) = read_all(&p);
        assert!(msgs.is_empty() && damage.len() == 1, "{damage:?}");
    }
    // Valid magic, then a record claiming an absurd length.
    let mut b = mcap::MAGIC.to_vec();
    b.push(0x06);
    b.extend_from_slice(&(1u64 << 60).to_le_bytes());
    b.extend_from_slice(&[0; 16]);
    std::fs::write(&p, &b).unwrap();
    let (_, damage) = read_all(&p);
    assert!(damage[0].what.contains("cut off"), "{damage:?}");
    std::fs::remove_file(&p).unwrap();

    let empty_dir = tmp("emptydir");
    std::fs::create_dir_all(&empty_dir).unwrap();
    assert!(matches!(BagReader::open(&empty_dir), Err(BagError::NotABag(_))));
    std::fs::write(empty_dir.join(METADATA_FILE), "rosbag2_bagfile_information: [").unwrap();
    std::fs::write(empty_dir.join("x.mcap"), b"").unwrap();
    let bag = BagReader::open(&empty_dir).unwrap();
    assert!(bag.metadata_problem.as_deref().unwrap().contains("metadata.yaml"));
    std::fs::remove_dir_all(&empty_dir).unwrap();
    assert!(BagReader::open(&tmp("nothing")).is_err());
}

#[test]
fn chunks_close_by_age_so_quiet_topics_reach_the_disk() {
    let dir = tmp("age");
    // Closed at 0.3 - 2 x 0.05 = 0.2 s.
    let opts = WriterOptions { chunk_size_bytes: 1 << 20, max_loss_s: 0.3, ..small_chunks() };
    let mut w = BagWriter::create(&dir, &opts).unwrap();
    let e = w.add_topic(&float64_topic()).unwrap();
    // Five bursts of 10 messages, 0.25 s apart (wall clock): each burst's chunk is older than
    // 0.2 s when the next burst starts, whatever the log times say (here 1 ms apart).
    for burst in 0..5u64 {
        for i in 0..10u64 {
            let t = T0 + (burst * 10 + i) * 1_000_000;
            w.write(e, t, t, &cdr_f64(i as f64)).unwrap();
        }
        std::thread::sleep(std::time::Duration::from_millis(250));
    }
    // A stale chunk is flushed without a new message too (the recorder's timer).
    let before = std::fs::metadata(w.mcap_path()).unwrap().len();
    w.flush_if_stale().unwrap();
    assert!(std::fs::metadata(w.mcap_path()).unwrap().len() > before);
    let meta = w.finish().unwrap();
    let bytes = std::fs::read(dir.join(&meta.relative_file_paths[0])).unwrap();
    let s = mcap::read::Summary::read(&bytes).unwrap().unwrap();
    assert_eq!(s.chunk_indexes.len(), 5);
    for (k, ci) in s.chunk_indexes.iter().enumerate() {
        assert_eq!(ci.message_start_time, T0 + k as u64 * 10_000_000);
        assert_eq!(ci.message_end_time - ci.message_start_time, 9_000_000);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn writer_refuses_existing_output_conflicting_topics_and_bad_options() {
    let dir = tmp("refuse");
    let mut w = BagWriter::create(&dir, &small_chunks()).unwrap();
    assert!(matches!(BagWriter::create(&dir, &small_chunks()), Err(BagError::Exists(_))));
    w.add_topic(&float64_topic()).unwrap();
    let mut other = float64_topic();
    other.type_name = "std_msgs/msg/Float32".into();
    assert!(matches!(w.add_topic(&other), Err(BagError::TopicConflict(_))));
    w.finish().unwrap();
    let bad = WriterOptions { compression: "gzip".into(), ..small_chunks() };
    assert!(BagWriter::create(&tmp("bad"), &bad).err().unwrap().to_string().contains("gzip"));
    for bad in [
        WriterOptions { max_loss_s: f64::NAN, ..small_chunks() },
        WriterOptions { max_loss_s: 0.1, flush_check_period_s: 0.05, ..small_chunks() },
        WriterOptions { flush_check_period_s: 0.0, ..small_chunks() },
        WriterOptions { max_loss_bytes: 0, ..small_chunks() },
    ] {
        assert!(BagWriter::create(&tmp("bad"), &bad).is_err(), "{bad:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn default_options_come_from_params_bag_yaml() {
    let o = WriterOptions::load_default().unwrap();
    assert!(o.chunk_size_bytes > 0 && o.max_loss_s > 0.0);
    // Issue 20: a SIGKILL loses at most 1 s or 1 MB.
    assert!(o.max_loss_s <= 1.0 && o.chunk_byte_limit() <= 1_000_000, "{o:?}");
}

/// Every message of a file as (topic, sequence, log time, publish time, data).
fn contents(path: &Path) -> Vec<(String, u32, u64, u64, Vec<u8>)> {
    read_all(path).0.into_iter().map(|m| (m.topic.name.clone(), m.sequence, m.log_time_ns, m.publish_time_ns, m.data)).collect()
}

#[test]
fn reindex_makes_a_killed_bag_complete_and_keeps_every_readable_message() {
    let dir = tmp("reindex");
    let (mut w, _) = write_sample(&dir, &small_chunks());
    w.flush().unwrap();
    let e = w.add_topic(&float64_topic()).unwrap();
    for i in 0..5000u64 {
        let t = T0 + 10_000_000_000 + i * 1_000_000;
        w.write(e, t, t, &cdr_f64(-(i as f64))).unwrap();
    }
    let file = w.mcap_path().to_path_buf();
    w.abandon_like_sigkill();
    let before = contents(&dir);
    let info = BagInfo::read(&dir).unwrap();
    assert!(info.needs_reindex && !info.finished);
    assert!(format!("{info}").contains("cricket bag reindex"));

    let report = reindex(&dir, &WriterOptions::load_default().unwrap()).unwrap();
    assert_eq!(report.files.len(), 1);
    assert!(report.files[0].rewritten && !report.replaced_metadata, "{report:?}");
    assert_eq!(report.messages as usize, before.len());
    // The same messages, numbered as before, now in a complete file.
    assert_eq!(contents(&dir), before);
    let info = BagInfo::read(&dir).unwrap();
    assert!(info.finished && !info.needs_reindex && info.problems.is_empty(), "{:?}", info.problems);
    // The mcap crate's own summary reader: indexes and Statistics agree with the data.
    let bytes = std::fs::read(&file).unwrap();
    let s = mcap::read::Summary::read(&bytes).unwrap().expect("summary");
    assert_eq!(s.stats.as_ref().unwrap().message_count as usize, before.len());
    let indexed: u64 = chunk_extents(&bytes).iter().map(|c| c.2).sum();
    assert_eq!(indexed as usize, before.len());
    let meta = BagMetadata::read_dir(&dir).unwrap();
    assert_eq!(meta.message_count as usize, before.len());
    let energy = before.iter().filter(|m| m.0 == "/energy").count() as u64;
    assert_eq!(meta.topics.iter().find(|t| t.name == "/energy").unwrap().message_count, energy);
    assert_eq!(meta.files[0].path, file.file_name().unwrap().to_string_lossy());
    // The damaged original is kept, byte for byte what the reader saw before.
    let kept = dir.join(report.files[0].damaged_copy.as_ref().unwrap());
    assert_eq!(contents(&kept), before);

    // A complete bag is left as it is; only metadata.yaml is written again.
    let again = reindex(&dir, &WriterOptions::load_default().unwrap()).unwrap();
    assert!(!again.files[0].rewritten && again.replaced_metadata);
    assert_eq!(std::fs::read(&file).unwrap(), bytes);
    assert_eq!(BagMetadata::read_dir(&dir).unwrap(), meta);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn reindex_refuses_what_is_not_a_bag_directory() {
    let dir = tmp("reindex_refuse");
    std::fs::create_dir_all(&dir).unwrap();
    assert!(matches!(reindex(&dir, &small_chunks()), Err(BagError::NotABag(_))));
    let f = dir.join("x.mcap");
    std::fs::write(&f, b"junk").unwrap();
    assert!(reindex(&f, &small_chunks()).unwrap_err().to_string().contains("not a bag directory"));
    // Garbage in a .mcap is damage: an empty but complete bag comes out, the junk is kept.
    let r = reindex(&dir, &small_chunks()).unwrap();
    assert_eq!(r.messages, 0);
    assert_eq!(std::fs::read(dir.join("x.mcap.damaged")).unwrap(), b"junk");
    assert!(BagInfo::read(&dir).unwrap().finished);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Writes `n` Float64 (log time T0 + i * `dt_ns`) with `opts`, calling `between` after each,
/// kills the writer as SIGKILL would, reindexes, and returns the wall time of each write,
/// the kill's, and the log times kept.
fn kill_after(
    name: &str,
    opts: &WriterOptions,
    n: u64,
    dt_ns: u64,
    between: impl Fn(),
) -> (Vec<std::time::Instant>, std::time::Instant, Vec<u64>) {
    let dir = tmp(name);
    let mut w = BagWriter::create(&dir, opts).unwrap();
    let e = w.add_topic(&float64_topic()).unwrap();
    let mut written = Vec::new();
    for i in 0..n {
        let t = T0 + i * dt_ns;
        w.write(e, t, t, &cdr_f64(i as f64)).unwrap();
        written.push(std::time::Instant::now());
        between();
    }
    let killed = std::time::Instant::now();
    w.abandon_like_sigkill();
    reindex(&dir, opts).unwrap();
    let kept = contents(&dir).iter().map(|m| m.2).collect();
    std::fs::remove_dir_all(&dir).unwrap();
    (written, killed, kept)
}

#[test]
fn a_kill_loses_at_most_max_loss_bytes_of_messages() {
    let opts = WriterOptions { chunk_size_bytes: 1 << 20, max_loss_bytes: 10_000, ..small_chunks() };
    let n = 7_777u64;
    let (_, _, kept) = kill_after("loss_bytes", &opts, n, 1_000_000, || {});
    // What is kept is the oldest messages, in order; what is lost fits in one open chunk.
    assert!(kept.iter().enumerate().all(|(i, t)| *t == T0 + i as u64 * 1_000_000));
    let record = 31 + cdr_f64(0.0).len() as u64;
    let lost = n - kept.len() as u64;
    assert!(lost > 0 && lost * record <= 10_000, "lost {lost} records of {record} bytes");
}

#[test]
fn a_kill_loses_at_most_max_loss_s_of_messages() {
    // Chunks close 0.3 - 2 x 0.05 = 0.2 s after their first message.
    let opts = WriterOptions { chunk_size_bytes: 1 << 30, max_loss_s: 0.3, ..small_chunks() };
    let (written, killed, kept) = kill_after("loss_time", &opts, 120, 1, || std::thread::sleep(std::time::Duration::from_millis(10)));
    let kept = kept.len();
    assert!(kept > 0 && kept < written.len(), "{kept} of {}", written.len());
    let oldest_lost = killed.duration_since(written[kept]).as_secs_f64();
    assert!(oldest_lost <= 0.3, "lost a message written {oldest_lost:.3} s before the kill");
}
