//! `cricket bag record`: generic (raw CDR) subscriptions written into a bag.
//!
//! Publishers are found through DDS discovery every `bag_recorder.discovery_period_s`; each
//! new topic gets a schema (the type's full `.msg` definition from `cricket_msgs`) and a
//! subscription whose QoS matches all its publishers (reliable when they all are, so nothing
//! is lost). Received samples go through a bounded queue to the bag writer, which closes
//! chunks by size and age. SIGINT, SIGTERM or `--duration` finish the bag; a SIGKILL leaves
//! it readable up to its last complete chunk, which is at most `bag_writer.max_loss_s` and
//! `max_loss_bytes` old (params/bag.yaml), and `cricket bag reindex` makes it whole.
use std::collections::{BTreeMap, HashMap, HashSet};
use std::sync::Arc;
use std::time::{Duration, Instant};

use futures::{StreamExt, pin_mut};
use ros2_client::dds::rustdds::{self, QosPolicyBuilder, RTPSEntity, TopicKind};
use ros2_client::{Context, NodeName, NodeOptions};
use serde::Deserialize;
use tokio::signal::unix::{SignalKind, signal};

use super::raw::{self, RawAdapter, RawCdr};
use super::{RecordArgs, load_params};
use crate::bag::writer::TopicId;
use crate::bag::{BagQos, BagWriter, TopicSpec, WriterOptions};
use crate::cli::{CliError, CliResult};

#[derive(Debug, Deserialize)]
struct RecorderParams {
    history_depth: i32,
    discovery_period_s: f64,
    queue_capacity: usize,
    sim_clock_history: usize,
}

/// /clock as received: (DDS receive stamp, sim time) pairs, newest last, so that a sample
/// gets the sim time that was current when it arrived, however late its task handles it.
struct SimClock {
    /// The pairs, and whether older ones were dropped.
    history: std::sync::Mutex<(std::collections::VecDeque<(u64, u64)>, bool)>,
    capacity: usize,
}

impl SimClock {
    fn update(&self, received_ns: u64, sim_ns: u64) {
        if let Ok(mut h) = self.history.lock() {
            if h.0.len() >= self.capacity {
                h.0.pop_front();
                h.1 = true;
            }
            h.0.push_back((received_ns, sim_ns));
        }
    }

    /// Sim time current at `received_ns`: the last /clock received at or before it (0 before
    /// the first one, as rosbag2 records before /clock starts).
    fn at(&self, received_ns: u64) -> u64 {
        let Ok(h) = self.history.lock() else { return 0 };
        let (entries, dropped) = &*h;
        match entries.iter().rev().find(|(r, _)| *r <= received_ns) {
            Some((_, sim)) => *sim,
            // Before every clock kept: no clock yet if nothing was ever dropped, else the
            // oldest one known is the closest.
            None if !dropped => 0,
            None => entries.front().map(|(_, sim)| *sim).unwrap_or(0),
        }
    }
}

struct Incoming {
    topic: TopicId,
    log_ns: u64,
    publish_ns: u64,
    data: Vec<u8>,
}

/// A DDS context and a node (spinner running) named `name`.
pub(super) fn start_node(name: &str) -> Result<(Context, ros2_client::Node, tokio::task::JoinHandle<()>), CliError> {
    let ctx = crate::ros::context_from_env().map_err(|e| CliError(e.to_string()))?;
    let node_name = NodeName::new("/", name).map_err(|e| CliError(format!("node name {name}: {e:?}")))?;
    let mut node = ctx
        .new_node(node_name, NodeOptions::new().enable_rosout(false))
        .map_err(|e| CliError(format!("cannot create node {name}: {e:?}")))?;
    let spinner = node.spinner().map_err(|e| CliError(format!("spinner: {e:?}")))?;
    let task = tokio::spawn(async move {
        if let Err(e) = spinner.spin().await {
            eprintln!("warning: ROS spinner stopped: {e:?}");
        }
    });
    Ok((ctx, node, task))
}

/// `rosbag2_YYYY_MM_DD-HH_MM_SS` (UTC), as `ros2 bag record` names its output.
fn default_output() -> std::path::PathBuf {
    let stamp = crate::bag::info::format_time(raw::now_ns());
    // "Mon DD YYYY HH:MM:SS.nnnnnnnnn UTC (...)"
    let parts: Vec<&str> = stamp.split_whitespace().collect();
    let months = ["Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"];
    let month = months.iter().position(|m| *m == parts[0]).unwrap_or(0) + 1;
    let hms: Vec<&str> = parts[3].split(['.', ':']).collect();
    format!("rosbag2_{}_{:02}_{}-{}_{}_{}", parts[2], month, parts[1], hms[0], hms[1], hms[2]).into()
}

/// A topic as its publishers (other than ours) offer it now.
struct Offered {
    type_name: String,
    qos: Vec<BagQos>,
    /// RIHS01 hash announced by a publisher (Jazzy rmw), empty if none did.
    type_hash: String,
}

/// Topics that publishers (other than ours) offer now, by name.
fn discovered(dp: &rustdds::DomainParticipant) -> BTreeMap<String, Offered> {
    let own = dp.guid().prefix;
    let mut out: BTreeMap<String, Offered> = BTreeMap::new();
    for w in dp.discovered_writers() {
        let p = &w.publication_topic_data;
        if p.key.prefix == own {
            continue;
        }
        let (Some(topic), Some(ty)) = (raw::ros_topic_name(&p.topic_name), raw::ros_type_name(&p.type_name)) else {
            continue;
        };
        let e = out.entry(topic).or_insert_with(|| Offered { type_name: ty.clone(), qos: Vec::new(), type_hash: String::new() });
        if e.type_name == ty {
            e.qos.push(raw::offered_qos(p));
            if e.type_hash.is_empty()
                && let Some(h) = raw::type_hash_from_user_data(&w.user_data)
            {
                e.type_hash = h;
            }
        }
    }
    out
}

pub fn run(a: RecordArgs) -> CliResult {
    let params = load_params(&a.params_file)?;
    let wopts = WriterOptions::from_params(&params)?;
    let rp: RecorderParams = params.section("bag_recorder")?;
    if rp.history_depth < 1
        || rp.queue_capacity < 1
        || rp.sim_clock_history < 1
        || !(rp.discovery_period_s.is_finite() && rp.discovery_period_s > 0.0)
    {
        return Err(CliError(format!("bag_recorder parameters must be positive: {rp:?}")));
    }
    if a.topics.is_empty() && !a.all {
        return Err(CliError("name the topics to record, or give --all".into()));
    }
    if let Some(d) = a.duration
        && !(d.is_finite() && d > 0.0)
    {
        return Err(CliError(format!("--duration must be a positive number of seconds, got {d}")));
    }
    let wanted: Vec<String> = a.topics.iter().map(|t| if t.starts_with('/') { t.clone() } else { format!("/{t}") }).collect();
    let out = a.output.clone().unwrap_or_else(default_output);
    let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build()?;
    let result = rt.block_on(record(out, wanted, a.all, a.duration, a.use_sim_time, wopts, rp));
    rt.shutdown_timeout(Duration::from_millis(200));
    result
}

async fn record(
    out: std::path::PathBuf,
    wanted: Vec<String>,
    all: bool,
    duration: Option<f64>,
    use_sim_time: bool,
    wopts: WriterOptions,
    rp: RecorderParams,
) -> CliResult {
    // Before joining DDS, which takes a moment: a signal meanwhile is kept for these.
    let mut sigint = signal(SignalKind::interrupt())?;
    let mut sigterm = signal(SignalKind::terminate())?;
    let (ctx, _node, spinner) = start_node("cricket_bag_recorder")?;
    let dp = ctx.domain_participant();
    let subscriber = dp.create_subscriber(&QosPolicyBuilder::new().build()).map_err(|e| CliError(format!("DDS subscriber: {e:?}")))?;
    let mut writer = BagWriter::create(&out, &wopts)?;
    eprintln!("recording to {} (SIGINT or SIGTERM to stop)", out.display());

    let (tx, mut rx) = tokio::sync::mpsc::channel::<Incoming>(rp.queue_capacity);
    // Log times: the system clock, or with --use-sim-time the latest /clock (0 before the
    // first one, as rosbag2 does).
    let sim_clock: Option<Arc<SimClock>> = if use_sim_time {
        let clock = Arc::new(SimClock {
            history: std::sync::Mutex::new((std::collections::VecDeque::with_capacity(rp.sim_clock_history), false)),
            capacity: rp.sim_clock_history,
        });
        let qos = QosPolicyBuilder::new().history(rustdds::policy::History::KeepLast { depth: rp.history_depth }).best_effort().build();
        let t = dp
            .create_topic("rt/clock".into(), "rosgraph_msgs::msg::dds_::Clock_".into(), &qos, TopicKind::NoKey)
            .map_err(|e| CliError(format!("topic /clock: {e:?}")))?;
        let reader = subscriber
            .create_simple_datareader_no_key::<RawCdr, RawAdapter>(&t, Some(qos))
            .map_err(|e| CliError(format!("subscription /clock: {e:?}")))?;
        let feed = clock.clone();
        tokio::spawn(async move {
            let stream = reader.as_async_stream();
            pin_mut!(stream);
            while let Some(r) = stream.next().await {
                if let Ok(s) = r {
                    let received = raw::timestamp_ns(s.receive_instant);
                    if let Some(ns) = raw::clock_ns(&s.into_value().0) {
                        feed.update(received, ns);
                    }
                }
            }
        });
        Some(clock)
    } else {
        None
    };
    let mut subscribed: HashMap<String, TopicId> = HashMap::new();
    let mut warned: HashSet<String> = HashSet::new();
    let mut tasks = Vec::new();
    let mut tick = tokio::time::interval(Duration::from_secs_f64(rp.discovery_period_s));
    // The writer's loss bound holds only if it is asked this often (see params/bag.yaml).
    let mut flush_check = tokio::time::interval(wopts.flush_check_period());
    flush_check.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let started = Instant::now();
    let deadline = tokio::time::Instant::now() + Duration::from_secs_f64(duration.unwrap_or(1.0e9));
    let mut bytes = 0u64;
    let reason;
    loop {
        tokio::select! {
            Some(m) = rx.recv() => {
                bytes += m.data.len() as u64;
                writer.write(m.topic, m.log_ns, m.publish_ns, &m.data)?;
            }
            _ = flush_check.tick() => writer.flush_if_stale()?,
            _ = tick.tick() => {
                for (topic, Offered { type_name: ty, qos: offered, type_hash }) in discovered(&dp) {
                    if subscribed.contains_key(&topic) || (!all && !wanted.contains(&topic)) {
                        continue;
                    }
                    let schema = cricket_msgs::definition_of(&ty);
                    if schema.is_none() {
                        if all {
                            if warned.insert(topic.clone()) {
                                eprintln!("warning: {topic}: type {ty} has no known schema; not recorded (name it to record it without one)");
                            }
                            continue;
                        }
                        eprintln!("warning: {topic}: type {ty} has no known schema; recorded without a definition");
                    }
                    let spec = TopicSpec {
                        name: topic.clone(),
                        type_name: ty.clone(),
                        schema_text: schema.unwrap_or_default(),
                        qos: offered.clone(),
                        type_hash,
                    };
                    let id = writer.add_topic(&spec)?;
                    let qos = raw::subscription_qos(&offered, rp.history_depth);
                    let dds_type = raw::dds_type_name(&ty).unwrap_or_default();
                    let t = dp
                        .create_topic(raw::dds_topic_name(&topic), dds_type, &qos, TopicKind::NoKey)
                        .map_err(|e| CliError(format!("topic {topic}: {e:?}")))?;
                    let reader = subscriber
                        .create_simple_datareader_no_key::<RawCdr, RawAdapter>(&t, Some(qos))
                        .map_err(|e| CliError(format!("subscription {topic}: {e:?}")))?;
                    let tx = tx.clone();
                    let name = topic.clone();
                    let sim_clock = sim_clock.clone();
                    tasks.push(tokio::spawn(async move {
                        let stream = reader.as_async_stream();
                        pin_mut!(stream);
                        while let Some(r) = stream.next().await {
                            match r {
                                Ok(s) => {
                                    // Receive time as the DDS receiver thread stamped it on
                                    // arrival (not when this task got to it, which under load
                                    // can reorder topics), or the latest /clock.
                                    let received = raw::timestamp_ns(s.receive_instant);
                                    let log_ns = match &sim_clock {
                                        Some(c) => c.at(received),
                                        None => received,
                                    };
                                    let publish_ns = s.source_timestamp().map(raw::timestamp_ns).unwrap_or(log_ns);
                                    let m = Incoming { topic: id, log_ns, publish_ns, data: s.into_value().0 };
                                    if tx.send(m).await.is_err() {
                                        break;
                                    }
                                }
                                Err(e) => eprintln!("warning: {name}: {e:?}"),
                            }
                        }
                    }));
                    eprintln!("subscribed to {topic} ({ty}, {})", offered.iter().map(|q| q.summary()).collect::<Vec<_>>().join("; "));
                    subscribed.insert(topic, id);
                }
            }
            _ = sigint.recv() => { reason = "SIGINT"; break; }
            _ = sigterm.recv() => { reason = "SIGTERM"; break; }
            _ = tokio::time::sleep_until(deadline) => { reason = "duration reached"; break; }
        }
    }
    // Stop taking new samples, then write what is already queued.
    for t in &tasks {
        t.abort();
    }
    drop(tx);
    while let Some(m) = rx.recv().await {
        bytes += m.data.len() as u64;
        writer.write(m.topic, m.log_ns, m.publish_ns, &m.data)?;
    }
    for w in &wanted {
        if !subscribed.contains_key(w) {
            eprintln!("warning: {w}: no publisher was found; not in the bag");
        }
    }
    let meta = writer.finish()?;
    spinner.abort();
    let secs = started.elapsed().as_secs_f64();
    println!(
        "{}",
        serde_json::json!({
            "bag": out.display().to_string(),
            "stopped_by": reason,
            "messages": meta.message_count,
            "topics": meta.topics.iter().map(|t| (t.name.clone(), t.message_count)).collect::<BTreeMap<_, _>>(),
            "seconds": secs,
            "messages_per_s": meta.message_count as f64 / secs,
            "cdr_megabytes": bytes as f64 / 1e6,
            "cdr_megabytes_per_s": bytes as f64 / 1e6 / secs,
        })
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::SimClock;

    fn clock(capacity: usize) -> SimClock {
        SimClock { history: std::sync::Mutex::new(Default::default()), capacity }
    }

    #[test]
    fn a_sample_gets_the_sim_time_current_when_it_arrived() {
        let c = clock(3);
        assert_eq!(c.at(5), 0, "before any /clock");
        c.update(10, 1000);
        c.update(20, 2000);
        c.update(30, 3000);
        assert_eq!(c.at(9), 0);
        assert_eq!(c.at(10), 1000);
        assert_eq!(c.at(25), 2000, "a late task still gets the clock of its arrival");
        assert_eq!(c.at(99), 3000);
        c.update(40, 4000); // drops (10, 1000)
        assert_eq!(c.at(12), 2000, "older than the history: the oldest kept");
        assert_eq!(c.at(45), 4000);
    }
}
