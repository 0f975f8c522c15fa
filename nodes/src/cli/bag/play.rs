//! `cricket bag play`: republishes a bag's messages (raw CDR, never decoded) with the
//! recorded timing, scaled by `--rate`, and publishes /clock as rosgraph_msgs/msg/Clock so
//! that nodes with `use_sim_time` run on the bag's time.
//!
//! /clock: when the played topics include /clock (a bag recorded from a simulation), that
//! recorded clock is replayed as it was; otherwise /clock is synthesized at
//! `bag_player.clock_rate_hz` from the bag's receive times, as `ros2 bag play --clock` does.
//! A damaged bag plays what is readable, after saying what is wrong.
use std::collections::HashMap;
use std::time::Duration;

use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::rosgraph_msgs::Clock;
use ros2_client::dds::rustdds::{self, QosPolicyBuilder, RTPSEntity, TopicKind, no_key};
use serde::Deserialize;
use tokio::signal::unix::{SignalKind, signal};
use tokio::time::Instant;

use super::raw::{self, RawAdapter, RawCdr};
use super::record::start_node;
use super::{PlayArgs, load_params};
use crate::bag::{BagInfo, BagReader};
use crate::cli::{CliError, CliResult};

#[derive(Debug, Deserialize)]
struct PlayerParams {
    history_depth: i32,
    clock_rate_hz: f64,
    wait_for_subscribers_timeout_s: f64,
}

type RawWriter = no_key::DataWriter<RawCdr, RawAdapter>;
type ClockWriter = no_key::DataWriter<Clock, rustdds::CDRSerializerAdapter<Clock>>;

fn clock_msg(ns: u64) -> Clock {
    Clock { clock: Time { sec: (ns / 1_000_000_000) as i32, nanosec: (ns % 1_000_000_000) as u32 } }
}

pub fn run(a: PlayArgs) -> CliResult {
    let params = load_params(&a.params_file)?;
    let pp: PlayerParams = params.section("bag_player")?;
    if pp.history_depth < 1
        || !(pp.clock_rate_hz.is_finite() && pp.clock_rate_hz >= 0.0)
        || !(pp.wait_for_subscribers_timeout_s.is_finite() && pp.wait_for_subscribers_timeout_s >= 0.0)
    {
        return Err(CliError(format!("bag_player parameters out of range: {pp:?}")));
    }
    if !(a.rate.is_finite() && a.rate > 0.0) {
        return Err(CliError(format!("--rate must be a positive number, got {}", a.rate)));
    }
    if !(a.delay.is_finite() && a.delay >= 0.0) {
        return Err(CliError(format!("--delay must be a non-negative number of seconds, got {}", a.delay)));
    }
    let clock_rate = a.clock_rate.unwrap_or(pp.clock_rate_hz);
    if !(clock_rate.is_finite() && clock_rate >= 0.0) {
        return Err(CliError(format!("--clock-rate must be >= 0 Hz, got {clock_rate}")));
    }
    let info = BagInfo::read(&a.bag)?;
    if info.messages == 0 {
        let why = info.problems.first().map(|p| format!(": {p}")).unwrap_or_default();
        return Err(CliError(format!("{}: no readable messages to play{why}", a.bag.display())));
    }
    for p in &info.problems {
        eprintln!("warning: {p}");
    }
    for t in &a.topics {
        if !info.topics.iter().any(|i| &i.name == t) {
            return Err(CliError(format!("topic {t} is not in {}", a.bag.display())));
        }
    }
    let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build()?;
    let result = rt.block_on(play(a, info, pp, clock_rate));
    rt.shutdown_timeout(Duration::from_millis(200));
    result
}

async fn play(a: PlayArgs, info: BagInfo, pp: PlayerParams, clock_rate: f64) -> CliResult {
    // Before joining DDS, which takes a moment: a signal meanwhile is kept for these.
    let mut sigint = signal(SignalKind::interrupt())?;
    let mut sigterm = signal(SignalKind::terminate())?;
    let (ctx, _node, spinner) = start_node("cricket_bag_player")?;
    let dp = ctx.domain_participant();
    let publisher = dp.create_publisher(&QosPolicyBuilder::new().build()).map_err(|e| CliError(format!("DDS publisher: {e:?}")))?;
    let selected = |name: &str| a.topics.is_empty() || a.topics.iter().any(|t| t == name);
    let mut writers: HashMap<String, RawWriter> = HashMap::new();
    for t in info.records.iter().filter(|t| selected(&t.name)) {
        if writers.contains_key(&t.name) {
            continue;
        }
        let Some(dds_type) = raw::dds_type_name(&t.type_name) else {
            eprintln!("warning: {}: type `{}` is not a ROS type name; not played", t.name, t.type_name);
            continue;
        };
        if t.message_encoding != "cdr" {
            eprintln!("warning: {}: message encoding `{}` is not cdr; not played", t.name, t.message_encoding);
            continue;
        }
        let qos = raw::publisher_qos(&t.qos, pp.history_depth);
        let topic = dp
            .create_topic(raw::dds_topic_name(&t.name), dds_type, &qos, TopicKind::NoKey)
            .map_err(|e| CliError(format!("topic {}: {e:?}", t.name)))?;
        let w = publisher
            .create_datawriter_no_key::<RawCdr, RawAdapter>(&topic, Some(qos))
            .map_err(|e| CliError(format!("publisher {}: {e:?}", t.name)))?;
        writers.insert(t.name.clone(), w);
    }
    let replays_clock = writers.contains_key("/clock");
    let clock: Option<ClockWriter> = if replays_clock || clock_rate == 0.0 {
        None
    } else {
        let qos = QosPolicyBuilder::new()
            .history(rustdds::policy::History::KeepLast { depth: 1 })
            .reliable(rustdds::Duration::from_millis(100))
            .build();
        let topic = dp
            .create_topic("rt/clock".into(), "rosgraph_msgs::msg::dds_::Clock_".into(), &qos, TopicKind::NoKey)
            .map_err(|e| CliError(format!("topic /clock: {e:?}")))?;
        Some(
            publisher
                .create_datawriter_no_key::<Clock, rustdds::CDRSerializerAdapter<Clock>>(&topic, Some(qos))
                .map_err(|e| CliError(format!("publisher /clock: {e:?}")))?,
        )
    };

    if a.wait_for_subscribers {
        let until = Instant::now() + Duration::from_secs_f64(pp.wait_for_subscribers_timeout_s);
        loop {
            // A subscriber is known through discovery (readers of other participants on the
            // topic); RustDDS has no per-writer match count.
            let own = dp.guid().prefix;
            let readers: Vec<String> = dp
                .discovered_readers()
                .into_iter()
                .filter(|r| r.reader_proxy.remote_reader_guid.prefix != own)
                .map(|r| r.subscription_topic_data.topic_name().clone())
                .collect();
            let missing: Vec<&String> = writers.keys().filter(|n| !readers.contains(&raw::dds_topic_name(n))).collect();
            if missing.is_empty() {
                break;
            }
            if Instant::now() >= until {
                eprintln!("warning: no subscriber on {missing:?} after {} s; playing anyway", pp.wait_for_subscribers_timeout_s);
                break;
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    }
    if a.delay > 0.0 {
        tokio::time::sleep(Duration::from_secs_f64(a.delay)).await;
    }

    let bag = BagReader::open(&a.bag)?;
    let clock_period = if clock_rate > 0.0 { Duration::from_secs_f64(1.0 / clock_rate) } else { Duration::MAX };
    let (mut published, mut failed, mut unplayable, mut clocks) = (0u64, 0u64, 0u64, 0u64);
    let started = Instant::now();
    let mut interrupted = false;
    'outer: loop {
        let mut it = bag.messages();
        let wall0 = Instant::now();
        let mut bag0: Option<u64> = None;
        let mut next_clock = wall0;
        for m in it.by_ref() {
            let Some(w) = writers.get(&m.topic.name) else { continue };
            let t0 = *bag0.get_or_insert(m.log_time_ns);
            let offset = Duration::from_secs_f64(m.log_time_ns.saturating_sub(t0) as f64 / 1e9 / a.rate);
            let target = wall0 + offset;
            if let Some(c) = &clock {
                while next_clock <= target {
                    tokio::select! {
                        _ = tokio::time::sleep_until(next_clock) => {}
                        _ = sigint.recv() => { interrupted = true; break 'outer; }
                        _ = sigterm.recv() => { interrupted = true; break 'outer; }
                    }
                    let bag_ns = t0 + ((next_clock - wall0).as_secs_f64() * a.rate * 1e9) as u64;
                    if c.write(clock_msg(bag_ns), None).is_ok() {
                        clocks += 1;
                    }
                    next_clock += clock_period;
                }
            }
            tokio::select! {
                _ = tokio::time::sleep_until(target) => {}
                _ = sigint.recv() => { interrupted = true; break 'outer; }
                _ = sigterm.recv() => { interrupted = true; break 'outer; }
            }
            if !raw::playable(&m.data) {
                unplayable += 1;
                continue;
            }
            match w.write(RawCdr(m.data), None) {
                Ok(()) => published += 1,
                Err(e) => {
                    failed += 1;
                    if failed == 1 {
                        eprintln!("warning: {}: publish failed: {e:?}", m.topic.name);
                    }
                }
            }
        }
        for d in it.damage() {
            if it.summary().messages > 0 && !a.repeat {
                eprintln!("warning: stopped at damage: {d}");
            }
        }
        if !a.repeat {
            break;
        }
    }
    // Let reliable subscribers receive the last messages before the writers go away.
    for w in writers.values() {
        let _ = w.wait_for_acknowledgments(Duration::from_secs(2));
    }
    if unplayable > 0 {
        eprintln!("warning: {unplayable} messages were not little-endian CDR and were not played");
    }
    spinner.abort();
    println!(
        "{}",
        serde_json::json!({
            "bag": a.bag.display().to_string(),
            "published": published,
            "failed": failed,
            "unplayable": unplayable,
            "clock_messages": clocks,
            "clock": if replays_clock { "replayed from the bag" } else if clock.is_some() { "synthesized" } else { "off" },
            "seconds": started.elapsed().as_secs_f64(),
            "interrupted": interrupted,
        })
    );
    Ok(())
}
