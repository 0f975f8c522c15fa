//! Makes a bag whose recorder died (SIGKILL, OOM, power cut) whole again, as
//! `ros2 bag reindex` and `mcap recover` do: every message of the complete chunks of each
//! damaged `.mcap` is rewritten into a complete file (summary, chunk indexes, Statistics,
//! footer), and `metadata.yaml` is written anew from what the files hold.
//!
//! Each file is read once through [`super::BagReader`] and written to `<file>.reindex` as it
//! is read. A file that was already complete keeps its bytes (the copy is dropped); a
//! damaged one is kept as `<file>.damaged` and the copy takes its name, so nothing that was
//! on disk is lost. Times, sequence numbers, schemas, QoS and type hashes are kept.
use std::collections::HashMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::metadata::{BagMetadata, METADATA_FILE, TopicMetadata};
use super::reader::{BagReader, TopicRecord};
use super::writer::{TopicId, TopicSpec};
use super::{BagError, BagResult, BagWriter, WriterOptions, io_err};

/// What reindexing did to one file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FileReport {
    /// File name inside the bag directory.
    pub file: String,
    /// Whether the file was damaged and rewritten.
    pub rewritten: bool,
    /// Where the damaged original was kept, if rewritten.
    pub damaged_copy: Option<String>,
    /// Messages the file holds now.
    pub messages: u64,
    /// What was wrong with it, one line each.
    pub damage: Vec<String>,
}

/// What reindexing did to a bag.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReindexReport {
    pub bag: String,
    pub files: Vec<FileReport>,
    /// Messages in the bag now (= `metadata.yaml`'s count).
    pub messages: u64,
    /// Whether a `metadata.yaml` was there before (and replaced).
    pub replaced_metadata: bool,
}

/// Reindexes the bag directory `dir`: every `.mcap` in it (sorted by name, as rosbag2's
/// reindex finds them; an existing `metadata.yaml` is not trusted).
pub fn reindex(dir: &Path, options: &WriterOptions) -> BagResult<ReindexReport> {
    let shown = dir.display().to_string();
    if !dir.is_dir() {
        return Err(BagError::Invalid {
            path: shown,
            message: "not a bag directory (reindex rewrites a directory's .mcap files and its metadata.yaml)".into(),
        });
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io_err(dir))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "mcap"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(BagError::NotABag(shown));
    }
    let replaced_metadata = dir.join(METADATA_FILE).exists();
    let mut reports = Vec::new();
    let mut metas = Vec::new();
    for f in &files {
        let (report, meta) = reindex_file(dir, f, options)?;
        reports.push(report);
        metas.push(meta);
    }
    let meta = merge(&metas);
    meta.write_dir(dir)?;
    Ok(ReindexReport { bag: shown, files: reports, messages: meta.message_count, replaced_metadata })
}

/// Reads `file` through, writing its messages to a copy; keeps the copy only if the file
/// was damaged.
fn reindex_file(dir: &Path, file: &Path, options: &WriterOptions) -> BagResult<(FileReport, BagMetadata)> {
    let name = file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let copy_name = format!("{name}.reindex");
    let copy_path = dir.join(&copy_name);
    let mut writer = BagWriter::create_file(dir, &copy_name, options)?;
    let bag = BagReader::open(file)?;
    let mut it = bag.messages();
    // Channel ids are per file: a topic is known here by name and type.
    let mut ids: HashMap<(String, String), TopicId> = HashMap::new();
    let result = (|| -> BagResult<()> {
        while let Some(m) = it.next() {
            let id = topic_id(&mut writer, &mut ids, &m.topic)?;
            writer.write_numbered(id, m.sequence, m.log_time_ns, m.publish_time_ns, &m.data)?;
        }
        // Topics declared but without a readable message still belong in the bag.
        for t in it.topics().to_vec() {
            topic_id(&mut writer, &mut ids, &t)?;
        }
        Ok(())
    })();
    if let Err(e) = result {
        drop(writer);
        let _ = std::fs::remove_file(&copy_path);
        return Err(e);
    }
    let damaged = it.summary().finished_files != 1 || !it.damage().is_empty();
    let mut damage: Vec<String> = it.damage().iter().map(|d| d.to_string()).collect();
    if let Some(p) = it.profile_problem() {
        damage.push(p.to_string());
    }
    let mut meta = writer.finish_file()?;
    for f in &mut meta.files {
        f.path = name.clone();
    }
    meta.relative_file_paths = vec![name.clone()];
    let messages = meta.message_count;
    let damaged_copy = if damaged {
        // Never over an earlier damaged copy.
        let kept = (0..)
            .map(|k| if k == 0 { format!("{name}.damaged") } else { format!("{name}.damaged.{k}") })
            .find(|n| !dir.join(n).exists())
            .unwrap_or_default();
        std::fs::rename(file, dir.join(&kept)).map_err(io_err(file))?;
        std::fs::rename(&copy_path, file).map_err(io_err(&copy_path))?;
        Some(kept)
    } else {
        std::fs::remove_file(&copy_path).map_err(io_err(&copy_path))?;
        None
    };
    Ok((FileReport { file: name, rewritten: damaged, damaged_copy, messages, damage }, meta))
}

/// The writer's topic for a topic record read from the file, added on first sight.
fn topic_id(writer: &mut BagWriter, ids: &mut HashMap<(String, String), TopicId>, t: &TopicRecord) -> BagResult<TopicId> {
    let key = (t.name.clone(), t.type_name.clone());
    if let Some(id) = ids.get(&key) {
        return Ok(*id);
    }
    let spec = TopicSpec {
        name: t.name.clone(),
        type_name: t.type_name.clone(),
        schema_text: t.schema_text.clone(),
        qos: t.qos.clone(),
        type_hash: t.type_hash.clone(),
    };
    let id = writer.add_topic(&spec)?;
    ids.insert(key, id);
    Ok(id)
}

/// One `metadata.yaml` for a bag of several files: counts summed by topic, times spanning
/// every file.
fn merge(metas: &[BagMetadata]) -> BagMetadata {
    let mut out = metas[0].clone();
    out.relative_file_paths.clear();
    out.files.clear();
    out.topics.clear();
    out.message_count = 0;
    let (mut start, mut end) = (u64::MAX, 0u64);
    for m in metas {
        out.relative_file_paths.extend(m.relative_file_paths.iter().cloned());
        out.files.extend(m.files.iter().cloned());
        out.message_count += m.message_count;
        if m.message_count > 0 {
            start = start.min(m.starting_time_ns);
            end = end.max(m.starting_time_ns + m.duration_ns);
        }
        for t in &m.topics {
            match out.topics.iter_mut().find(|o: &&mut TopicMetadata| o.name == t.name && o.type_name == t.type_name) {
                Some(o) => o.message_count += t.message_count,
                None => out.topics.push(t.clone()),
            }
        }
    }
    if out.message_count == 0 {
        (start, end) = (0, 0);
    }
    out.starting_time_ns = start;
    out.duration_ns = end - start;
    out
}
