//! The summary `ros2 bag info` prints, computed by reading the whole bag (so that it is
//! true of a truncated or damaged bag too), with what is wrong with it.
use std::path::Path;

use serde::Serialize;

use super::BagResult;
use super::reader::BagReader;

/// One topic in a [`BagInfo`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TopicInfo {
    pub name: String,
    pub type_name: String,
    pub serialization_format: String,
    pub count: u64,
    /// One line per offered QoS profile, e.g. `reliable, volatile, keep_last 10`.
    pub qos: Vec<String>,
}

/// What is in a bag and what is wrong with it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BagInfo {
    pub files: Vec<String>,
    pub size_bytes: u64,
    pub storage_id: String,
    pub ros_distro: String,
    /// First and last message receive time, ns; 0 when there are no messages.
    pub start_ns: u64,
    pub end_ns: u64,
    pub messages: u64,
    pub chunks: u64,
    pub topics: Vec<TopicInfo>,
    /// Whether every file ended with its summary and footer (finished recording).
    pub finished: bool,
    /// Problems, one line each: damage, missing metadata.yaml, disagreements between
    /// metadata.yaml and the data. Empty for a healthy bag.
    pub problems: Vec<String>,
    /// Whether `cricket bag reindex` would make the bag whole: a file without its summary
    /// and footer, or a `metadata.yaml` that is missing or disagrees with the data.
    pub needs_reindex: bool,
    /// The topics as the files declare them (schema, QoS), for players.
    #[serde(skip)]
    pub records: Vec<std::sync::Arc<super::reader::TopicRecord>>,
}

impl BagInfo {
    /// Reads the bag at `path` (directory or .mcap) through.
    pub fn read(path: &Path) -> BagResult<Self> {
        let bag = BagReader::open(path)?;
        let mut it = bag.messages();
        let mut counts: Vec<u64> = Vec::new();
        let (mut start, mut end) = (u64::MAX, 0u64);
        let mut n = 0u64;
        while let Some(m) = it.next() {
            let i = match it.topics().iter().position(|t| t.name == m.topic.name && t.type_name == m.topic.type_name) {
                Some(i) => i,
                None => continue,
            };
            if counts.len() <= i {
                counts.resize(i + 1, 0);
            }
            counts[i] += 1;
            start = start.min(m.log_time_ns);
            end = end.max(m.log_time_ns);
            n += 1;
        }
        if n == 0 {
            start = 0;
        }
        let topics: Vec<TopicInfo> = it
            .topics()
            .iter()
            .enumerate()
            .map(|(i, t)| TopicInfo {
                name: t.name.clone(),
                type_name: t.type_name.clone(),
                serialization_format: t.message_encoding.clone(),
                count: counts.get(i).copied().unwrap_or(0),
                qos: t.qos.iter().map(|q| q.summary()).collect(),
            })
            .collect();
        let mut problems: Vec<String> = Vec::new();
        if let Some(p) = &bag.metadata_problem {
            problems.push(p.clone());
        }
        if let Some(p) = it.profile_problem() {
            problems.push(p.to_string());
        }
        problems.extend(it.damage().iter().map(|d| d.to_string()));
        for t in it.topics() {
            if let Some(q) = &t.qos_problem {
                problems.push(format!("topic {}: {q}", t.name));
            }
        }
        if it.summary().orphan_messages > 0 {
            problems.push(format!("{} messages on undeclared channels were dropped", it.summary().orphan_messages));
        }
        let problems_before_metadata = problems.len();
        if let Some(meta) = &bag.metadata {
            if meta.message_count != n {
                problems.push(format!("metadata.yaml counts {} messages, the data holds {} readable ones", meta.message_count, n));
            }
            for tm in &meta.topics {
                let found = topics.iter().find(|t| t.name == tm.name);
                match found {
                    Some(t) if t.count != tm.message_count => {
                        problems.push(format!("topic {}: metadata.yaml counts {}, the data holds {}", tm.name, tm.message_count, t.count))
                    }
                    Some(t) if t.type_name != tm.type_name => {
                        problems.push(format!("topic {}: metadata.yaml says type {}, the data {}", tm.name, tm.type_name, t.type_name))
                    }
                    None if tm.message_count > 0 => problems.push(format!("topic {} of metadata.yaml is not in the data", tm.name)),
                    _ => {}
                }
            }
        }
        let summary = it.summary().clone();
        let finished = summary.finished_files == summary.files && it.damage().is_empty();
        let metadata_wrong = problems.len() > problems_before_metadata || (path.is_dir() && bag.metadata.is_none());
        Ok(BagInfo {
            files: bag.mcap_files.iter().map(|p| p.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default()).collect(),
            size_bytes: summary.bytes,
            storage_id: "mcap".into(),
            ros_distro: bag.metadata.as_ref().map(|m| m.ros_distro.clone()).unwrap_or_default(),
            start_ns: start,
            end_ns: end,
            messages: n,
            chunks: summary.chunks,
            topics,
            finished,
            problems,
            needs_reindex: !finished || metadata_wrong,
            records: it.topics().to_vec(),
        })
    }

    /// Duration between first and last message, ns.
    pub fn duration_ns(&self) -> u64 {
        self.end_ns.saturating_sub(self.start_ns)
    }
}

impl std::fmt::Display for BagInfo {
    /// The layout of `ros2 bag info` (times in UTC), plus QoS per topic and problems.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let pad = " ".repeat(19);
        writeln!(f)?;
        writeln!(f, "Files:             {}", self.files.join(&format!("\n{pad}")))?;
        writeln!(f, "Bag size:          {}", human_size(self.size_bytes))?;
        writeln!(f, "Storage id:        {}", self.storage_id)?;
        writeln!(f, "ROS Distro:        {}", if self.ros_distro.is_empty() { "unknown" } else { &self.ros_distro })?;
        let d = self.duration_ns();
        writeln!(f, "Duration:          {}.{:09}s", d / 1_000_000_000, d % 1_000_000_000)?;
        writeln!(f, "Start:             {}", format_time(self.start_ns))?;
        writeln!(f, "End:               {}", format_time(self.end_ns))?;
        writeln!(f, "Messages:          {}", self.messages)?;
        write!(f, "Topic information: ")?;
        for (i, t) in self.topics.iter().enumerate() {
            if i > 0 {
                write!(f, "{pad}")?;
            }
            writeln!(
                f,
                "Topic: {} | Type: {} | Count: {} | Serialization Format: {} | QoS: {}",
                t.name,
                t.type_name,
                t.count,
                t.serialization_format,
                if t.qos.is_empty() { "unknown".to_string() } else { t.qos.join("; ") }
            )?;
        }
        if self.topics.is_empty() {
            writeln!(f)?;
        }
        writeln!(f, "Service:           0")?;
        writeln!(f, "Service information: ")?;
        if self.problems.is_empty() {
            writeln!(f, "Status:            complete ({} chunks)", self.chunks)?;
        } else {
            writeln!(
                f,
                "Status:            {} ({} complete chunks readable)",
                if self.finished { "problems" } else { "DAMAGED or UNFINISHED" },
                self.chunks
            )?;
            for p in &self.problems {
                writeln!(f, "  - {p}")?;
            }
            if self.needs_reindex {
                writeln!(f, "  Run `cricket bag reindex <bag directory>` to rewrite it as a complete bag of what is readable.")?;
            }
        }
        Ok(())
    }
}

/// Bytes in the units `ros2 bag info` uses.
pub fn human_size(bytes: u64) -> String {
    let units = ["B", "KiB", "MiB", "GiB", "TiB"];
    let mut v = bytes as f64;
    let mut u = 0;
    while v >= 1024.0 && u + 1 < units.len() {
        v /= 1024.0;
        u += 1;
    }
    if u == 0 { format!("{bytes} B") } else { format!("{v:.1} {}", units[u]) }
}

/// `Mon DD YYYY HH:MM:SS.nnnnnnnnn (sec.nsec)` in UTC.
pub fn format_time(ns: u64) -> String {
    let secs = ns / 1_000_000_000;
    let frac = ns % 1_000_000_000;
    let days = (secs / 86_400) as i64;
    let tod = secs % 86_400;
    let (y, m, d) = civil_from_days(days);
    const MONTHS: [&str; 12] = ["Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"];
    format!(
        "{} {:02} {} {:02}:{:02}:{:02}.{:09} UTC ({}.{:09})",
        MONTHS[(m - 1) as usize],
        d,
        y,
        tod / 3600,
        (tod / 60) % 60,
        tod % 60,
        frac,
        secs,
        frac
    )
}

/// Proleptic Gregorian date of a day count since 1970-01-01 (H. Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = yoe + era * 400 + if m <= 2 { 1 } else { 0 };
    (y, m, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_match_known_epochs() {
        // Independent anchors: the epoch, a leap day, and 2000-03-01 (after a century leap).
        assert!(format_time(0).starts_with("Jan 01 1970 00:00:00.000000000"));
        assert!(format_time(951_782_400_000_000_000).starts_with("Feb 29 2000 00:00:00"));
        assert!(format_time(951_868_800_000_000_001).starts_with("Mar 01 2000 00:00:00.000000001"));
        assert!(format_time(1_700_000_000_000_000_000).starts_with("Nov 14 2023 22:13:20"));
    }

    #[test]
    fn sizes_scale_by_1024() {
        assert_eq!(human_size(1000), "1000 B");
        assert_eq!(human_size(1536), "1.5 KiB");
        assert_eq!(human_size(3 * 1024 * 1024), "3.0 MiB");
    }
}
