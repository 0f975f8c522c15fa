//! [`RosNode`]: one ROS 2 node on the DDS domain of `ROS_DOMAIN_ID`, with its command line,
//! declared parameters, clock, logger, publishers, subscriptions and shutdown signal.
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use cricket_msgs::RosMessage;
use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::rosgraph_msgs::Clock;
use cricket_msgs::std_msgs::Header;
use locomotion::params::ParamValue;
use ros2_client::{Context, MessageTypeName, Name, NodeName, NodeOptions, QosProfile};
use tokio::sync::watch;

use super::args::NodeArgs;
use super::clock::NodeClock;
use super::log::Logger;
use super::params::{ParamDecl, Params, to_ros2};
use super::{RosError, names, qos};

/// What a node is: its default name, the files of `params/` it reads by default (before
/// any `--params-file`), and the parameters it declares. `use_sim_time` is declared by the
/// layer for every node.
pub struct NodeSpec {
    pub name: &'static str,
    pub default_param_files: &'static [&'static str],
    pub params: Vec<ParamDecl>,
}

/// The DDS domain: `ROS_DOMAIN_ID` (0 when unset), 0-232 as ROS 2 allows.
pub fn domain_id_from_env() -> Result<u16, RosError> {
    parse_domain_id(std::env::var("ROS_DOMAIN_ID").ok().as_deref())
}

/// The value of `ROS_DOMAIN_ID` as a domain (unset or empty: 0).
pub fn parse_domain_id(value: Option<&str>) -> Result<u16, RosError> {
    match value.map(str::trim) {
        None | Some("") => Ok(0),
        Some(s) => match s.parse::<u16>() {
            Ok(d) if d <= 232 => Ok(d),
            _ => Err(RosError::Args(format!("ROS_DOMAIN_ID=`{s}` is not a domain id in 0..=232"))),
        },
    }
}

/// How far DDS discovery reaches, from `ROS_AUTOMATIC_DISCOVERY_RANGE` (ROS 2 Jazzy; the
/// older `ROS_LOCALHOST_ONLY=1` counts as `LOCALHOST`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DiscoveryRange {
    /// `SUBNET` or `SYSTEM_DEFAULT` (or unset): every IPv4 interface.
    Subnet,
    /// `LOCALHOST`: the loopback interface only. On a machine with another interface this
    /// also halves the traffic of a local graph: RustDDS announces, and so sends every sample
    /// to, one locator per interface, and here both lead back to this machine.
    Localhost,
}

/// The discovery range from the environment.
pub fn discovery_range_from_env() -> Result<DiscoveryRange, RosError> {
    parse_discovery_range(
        std::env::var("ROS_AUTOMATIC_DISCOVERY_RANGE").ok().as_deref(),
        std::env::var("ROS_LOCALHOST_ONLY").ok().as_deref(),
    )
}

/// `ROS_AUTOMATIC_DISCOVERY_RANGE` and `ROS_LOCALHOST_ONLY` as a range (the first wins).
pub fn parse_discovery_range(range: Option<&str>, localhost_only: Option<&str>) -> Result<DiscoveryRange, RosError> {
    match range.map(str::trim) {
        None | Some("") => Ok(if localhost_only.map(str::trim) == Some("1") { DiscoveryRange::Localhost } else { DiscoveryRange::Subnet }),
        Some(r) => match r.to_ascii_uppercase().as_str() {
            "SUBNET" | "SYSTEM_DEFAULT" => Ok(DiscoveryRange::Subnet),
            "LOCALHOST" => Ok(DiscoveryRange::Localhost),
            "OFF" => Err(RosError::Args("ROS_AUTOMATIC_DISCOVERY_RANGE=OFF (no discovery at all) is not supported; use LOCALHOST".into())),
            _ => Err(RosError::Args(format!("ROS_AUTOMATIC_DISCOVERY_RANGE=`{r}` is not one of SUBNET, LOCALHOST, OFF, SYSTEM_DEFAULT"))),
        },
    }
}

/// The DDS context of this process: the domain of `ROS_DOMAIN_ID`, discovery as far as
/// `ROS_AUTOMATIC_DISCOVERY_RANGE` says. Every node and `cricket bag` joins DDS through it.
pub fn context_from_env() -> Result<Context, RosError> {
    context_for(domain_id_from_env()?, discovery_range_from_env()?, discovery_settle_from_env()?)
}

/// How long a new participant waits, announced but with no endpoints, before the node
/// creates any. Fast DDS (rclpy's middleware) acknowledges, but never adds to its graph, an
/// endpoint announcement that reaches it by repair after a later one came live; that
/// happens when it meets a participant in the middle of creating endpoints, and the
/// endpoint then stays unmatched for good. 400 ms is four times the slowest answer measured
/// under load (docs/dds-discovery-settle.md has the traces and counts).
pub const DISCOVERY_SETTLE: std::time::Duration = std::time::Duration::from_millis(400);

/// The settle of this process: `CRICKET_DISCOVERY_SETTLE_MS` [ms], [`DISCOVERY_SETTLE`] when
/// unset. `cricket negotiate` sets 0 for its private graph, whose domain no Fast DDS
/// participant joins (the race needs one), so its runs do not pay 0.4 s per node.
pub fn discovery_settle_from_env() -> Result<std::time::Duration, RosError> {
    match std::env::var(SETTLE_ENV) {
        Ok(v) => parse_discovery_settle(Some(&v)),
        Err(std::env::VarError::NotPresent) => parse_discovery_settle(None),
        Err(std::env::VarError::NotUnicode(v)) => Err(RosError::Args(format!("{SETTLE_ENV}={v:?} is not a whole number of milliseconds"))),
    }
}

/// The environment variable of [`discovery_settle_from_env`].
pub const SETTLE_ENV: &str = "CRICKET_DISCOVERY_SETTLE_MS";

/// The value of `CRICKET_DISCOVERY_SETTLE_MS` as a duration (unset or empty: the default).
pub fn parse_discovery_settle(value: Option<&str>) -> Result<std::time::Duration, RosError> {
    match value.map(str::trim) {
        None | Some("") => Ok(DISCOVERY_SETTLE),
        Some(s) => match s.parse::<u64>() {
            Ok(ms) if ms <= 10_000 => Ok(std::time::Duration::from_millis(ms)),
            _ => Err(RosError::Args(format!("{SETTLE_ENV}=`{s}` is not a whole number of milliseconds in 0..=10000"))),
        },
    }
}

/// The DDS context on `domain` with discovery over `range`, `settle` after joining before
/// any endpoint exists.
pub fn context_for(domain: u16, range: DiscoveryRange, settle: std::time::Duration) -> Result<Context, RosError> {
    let mut builder = ros2_client::dds::rustdds::DomainParticipantBuilder::new(domain);
    if range == DiscoveryRange::Localhost {
        builder = builder.with_only_networks([std::net::Ipv4Addr::LOCALHOST]);
    }
    let participant = builder.build().map_err(|e| RosError::Dds(format!("cannot join DDS domain {domain}: {e:?}")))?;
    // Let the participants already on the domain find this one before it announces any
    // endpoint (docs/dds-discovery-settle.md).
    std::thread::sleep(settle);
    Context::from_domain_participant(participant).map_err(|e| RosError::Dds(format!("cannot join DDS domain {domain}: {e:?}")))
}

/// A DDS domain held for a private graph (see [`claim_private_domain`]); released on drop.
pub struct DomainClaim {
    pub domain: u16,
    _lock: std::fs::File,
}

/// Claim a DDS domain in `lo..=hi` that no other private graph on this machine uses: the
/// first, counting from one derived from the process id, whose lock file
/// `<tmp>/cricket-dds-domain-<d>.lock` this process can lock exclusively (`flock`, released
/// when the claim is dropped or the process dies). Two graphs on one domain hear each
/// other's topics (a lockstep run is then neither right nor reproducible); a bare
/// `pid % n` collided when several runs shared the machine.
pub fn claim_private_domain(lo: u16, hi: u16) -> Result<DomainClaim, RosError> {
    use std::os::fd::AsRawFd;
    let n = u32::from(hi.saturating_sub(lo)) + 1;
    let first = std::process::id() % n;
    for i in 0..n {
        let domain = lo + ((first + i) % n) as u16;
        let path = std::env::temp_dir().join(format!("cricket-dds-domain-{domain}.lock"));
        let Ok(f) = std::fs::OpenOptions::new().create(true).truncate(false).write(true).open(&path) else { continue };
        // SAFETY: flock(2) on a descriptor this function owns.
        if unsafe { libc::flock(f.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } == 0 {
            return Ok(DomainClaim { domain, _lock: f });
        }
    }
    Err(RosError::Dds(format!("every DDS domain in {lo}..={hi} is in use by another private graph on this machine")))
}

pub struct RosNode {
    // Field order is drop order: entities before the node, the node before the context.
    tasks: Vec<tokio::task::JoinHandle<()>>,
    node: ros2_client::Node,
    context: Context,
    args: NodeArgs,
    params: Params,
    clock: NodeClock,
    log: Logger,
    shutdown: watch::Receiver<bool>,
    /// Messages each publisher has sent, by topic: logged when the node stops, so a soak or
    /// loss test can hold what subscribers got against what was sent.
    published: Vec<(String, Arc<AtomicU64>)>,
}

impl RosNode {
    /// Start a node from the process's command line. Must run inside a tokio runtime (see
    /// [`super::run`]); spawns the spinner, the /clock follower and the signal handler.
    pub fn start(spec: NodeSpec) -> Result<Self, RosError> {
        let argv: Vec<String> = std::env::args().collect();
        Self::start_with_args(spec, &argv)
    }

    pub fn start_with_args(spec: NodeSpec, argv: &[String]) -> Result<Self, RosError> {
        let signals = super::shutdown::Signals::listen();
        let args = NodeArgs::parse(argv, spec.name)?;
        let given = args.parameters(spec.default_param_files)?;
        let mut decls = spec.params;
        if !decls.iter().any(|d| d.name == "use_sim_time") {
            decls.push(
                ParamDecl::bool("use_sim_time", "follow /clock (rosgraph_msgs/msg/Clock) instead of the system clock")
                    .default(ParamValue::Bool(false)),
            );
        }
        let (params, unknown) = Params::declare(&given, decls)?;
        let (domain, range) = (domain_id_from_env()?, discovery_range_from_env()?);
        let context = context_for(domain, range, discovery_settle_from_env()?)?;

        let mut options = NodeOptions::new().enable_rosout(true);
        for d in params.decls() {
            if let Some(v) = params.get(&d.name) {
                options = options.declare_parameter(&d.name, to_ros2(v));
            }
        }
        let decls_for_check: Vec<(ParamDecl, ParamValue)> =
            params.decls().iter().filter_map(|d| params.get(&d.name).map(|v| (d.clone(), v.clone()))).collect();
        options = options.parameter_validator(Box::new(move |name, value| {
            let Some((d, start)) = decls_for_check.iter().find(|(d, _)| d.name == name) else {
                return Err(format!("parameter `{name}` is not declared by this node"));
            };
            let v = super::params::from_ros2(value).ok_or_else(|| format!("parameter `{name}`: unsupported type"))?;
            let v = d.check(&v).map_err(|why| format!("parameter `{name}`: {why}"))?;
            if &v != start {
                return Err(format!("parameter `{name}` is read when the node starts; restart it with -p {name}:={v}"));
            }
            Ok(())
        }));
        let node_name =
            NodeName::new(&args.namespace, &args.name).map_err(|e| RosError::Name(format!("node name {}: {e:?}", args.fqn())))?;
        let mut node =
            context.new_node(node_name, options).map_err(|e| RosError::Dds(format!("cannot create node {}: {e:?}", args.fqn())))?;

        let mut tasks = Vec::new();
        let spinner = node.spinner().map_err(|e| RosError::Dds(format!("spinner: {e:?}")))?;
        tasks.push(tokio::spawn(async move {
            if let Err(e) = spinner.spin().await {
                eprintln!("[ERROR] ROS spinner stopped: {e:?}");
            }
        }));

        let use_sim_time = params.bool("use_sim_time")?;
        let logger_name = args.fqn().trim_start_matches('/').replace('/', ".");
        let (clock, clock_feed) = if use_sim_time {
            let (c, tx) = NodeClock::simulated();
            (c, Some(tx))
        } else {
            (NodeClock::system(), None)
        };
        let log = Logger::new(Some(node.logging_handle()), &logger_name, clock.clone(), args.log_level);

        let (shutdown_tx, shutdown) = watch::channel(false);
        tasks.push(tokio::spawn(super::shutdown::wait_for_signals(signals, shutdown_tx, log.clone())));

        let mut me = RosNode { tasks, node, context, args, params, clock, log, shutdown, published: Vec::new() };
        if let Some(tx) = clock_feed {
            let sub = me.subscription::<Clock>("/clock", qos::clock_subscription())?;
            me.tasks.push(tokio::spawn(async move {
                loop {
                    let c = sub.recv().await;
                    // rclpy's time source takes every /clock message as the time, even one
                    // going backwards (a bag played in a loop).
                    let _ = tx.send(c.clock);
                }
            }));
        }
        if !unknown.is_empty() {
            me.log.warn(&format!("ignoring {} parameter(s) given that this node does not declare: {}", unknown.len(), unknown.join(", ")));
        }
        me.log.info(&format!(
            "started on domain {domain}{}{}",
            if range == DiscoveryRange::Localhost { " (localhost only)" } else { "" },
            if use_sim_time { ", following /clock" } else { "" }
        ));
        Ok(me)
    }

    pub fn params(&self) -> &Params {
        &self.params
    }
    pub fn clock(&self) -> &NodeClock {
        &self.clock
    }
    pub fn log(&self) -> &Logger {
        &self.log
    }
    pub fn args(&self) -> &NodeArgs {
        &self.args
    }
    /// Fully qualified node name.
    pub fn fqn(&self) -> String {
        self.args.fqn()
    }
    pub fn domain_id(&self) -> u16 {
        self.context.domain_id()
    }
    /// The underlying ros2-client node, for what this layer does not wrap.
    pub fn raw(&mut self) -> &mut ros2_client::Node {
        &mut self.node
    }

    /// A header stamped with the node's clock now.
    pub fn header(&self, frame_id: &str) -> Header {
        Header::new(self.clock.now(), frame_id)
    }

    /// Resolves when SIGINT or SIGTERM arrived.
    pub async fn shutdown_requested(&self) {
        let mut rx = self.shutdown.clone();
        let _ = rx.wait_for(|s| *s).await;
    }
    pub fn is_shutting_down(&self) -> bool {
        *self.shutdown.borrow()
    }

    /// The topic name after expansion in the node's namespace and remapping.
    pub fn resolve(&self, topic: &str) -> Result<String, RosError> {
        names::resolve(topic, &self.args.namespace, &self.args.name, &self.args.remaps)
    }

    fn topic<T: RosMessage>(&self, topic: &str, q: &QosProfile) -> Result<(String, ros2_client::dds::rustdds::Topic), RosError> {
        let full = self.resolve(topic)?;
        let name = Name::parse(&full).map_err(|e| RosError::Name(format!("topic {full}: {e:?}")))?;
        let ty = MessageTypeName::new(T::package(), T::short_name());
        let t = self.node.create_topic(&name, ty, q).map_err(|e| RosError::Dds(format!("topic {full}: {e:?}")))?;
        Ok((full, t))
    }

    pub fn publisher<T: RosMessage>(&mut self, topic: &str, q: QosProfile) -> Result<Pub<T>, RosError> {
        let (full, t) = self.topic::<T>(topic, &q)?;
        let p = self.node.create_publisher::<T>(&t, Some(q)).map_err(|e| RosError::Dds(format!("publisher {full}: {e:?}")))?;
        let sent = Arc::new(AtomicU64::new(0));
        self.published.push((full.clone(), sent.clone()));
        Ok(Pub { inner: p, topic: full, log: self.log.clone(), sent })
    }

    pub fn subscription<T: RosMessage>(&mut self, topic: &str, q: QosProfile) -> Result<Sub<T>, RosError> {
        let (full, t) = self.topic::<T>(topic, &q)?;
        let s = self.node.create_subscription::<T>(&t, Some(q)).map_err(|e| RosError::Dds(format!("subscription {full}: {e:?}")))?;
        Ok(Sub { inner: Arc::new(s), topic: full, log: self.log.clone(), undecodable: Arc::new(AtomicU64::new(0)) })
    }
}

impl RosNode {
    /// `published: /a 120, /b 3` (messages sent on each topic so far, in creation order).
    pub fn published_summary(&self) -> String {
        let parts: Vec<String> = self.published.iter().map(|(t, n)| format!("{t} {}", n.load(Ordering::Relaxed))).collect();
        format!("published: {}", if parts.is_empty() { "nothing".to_string() } else { parts.join(", ") })
    }
}

impl Drop for RosNode {
    fn drop(&mut self) {
        self.log.info(&self.published_summary());
        self.node.stop_spinner();
        for t in &self.tasks {
            t.abort();
        }
    }
}

/// A publisher; a failed send is logged (throttled), never fatal.
pub struct Pub<T: RosMessage> {
    inner: ros2_client::Publisher<T>,
    topic: String,
    log: Logger,
    sent: Arc<AtomicU64>,
}

impl<T: RosMessage> Pub<T> {
    pub fn publish(&self, msg: T) {
        match self.inner.publish(msg) {
            Ok(()) => {
                self.sent.fetch_add(1, Ordering::Relaxed);
            }
            Err(e) => {
                self.log.warn_throttled(
                    &format!("pub {}", self.topic),
                    Duration::from_secs(5),
                    &format!("cannot publish on {}: {e:?}", self.topic),
                );
            }
        }
    }

    pub fn topic(&self) -> &str {
        &self.topic
    }
    /// Subscriptions matched with this publisher now (DDS discovery done on the writer side).
    pub fn matched(&self, node: &RosNode) -> usize {
        self.inner.get_subscription_count(&node.node)
    }
}

/// A subscription. [`Sub::recv`] skips (and counts, and warns about) messages that do not
/// decode as `T`, so garbage on a topic never stops a node.
pub struct Sub<T: RosMessage> {
    inner: Arc<ros2_client::Subscription<T>>,
    topic: String,
    log: Logger,
    undecodable: Arc<AtomicU64>,
}

impl<T: RosMessage> Sub<T> {
    /// The next message that decodes. Cancel safe: use it in `tokio::select!`.
    pub async fn recv(&self) -> T {
        self.recv_with_stamp().await.0
    }

    /// The next message, with its DDS source timestamp (if the writer sent one).
    pub async fn recv_with_stamp(&self) -> (T, Option<Time>) {
        loop {
            match self.inner.async_take().await {
                Ok((m, info)) => {
                    let stamp = info.source_timestamp().map(|t| Time::from_nanos(t.to_nanos()));
                    return (m, stamp);
                }
                Err(e) => self.dropped(&e),
            }
        }
    }

    /// Count and warn about (throttled) a message that did not decode as `T`.
    fn dropped(&self, e: &dyn std::fmt::Debug) {
        let n = self.undecodable.fetch_add(1, Ordering::Relaxed) + 1;
        self.log.warn_throttled(
            &format!("sub {}", self.topic),
            Duration::from_secs(2),
            &format!("dropped a message on {} that is not a valid {} ({n} so far): {e:?}", self.topic, T::TYPE_NAME),
        );
    }

    /// The next message already received, if any (never waits). Undecodable ones are
    /// skipped and counted as in [`Sub::recv`].
    pub fn try_recv(&self) -> Option<T> {
        loop {
            match self.inner.take() {
                Ok(Some((m, _))) => return Some(m),
                Ok(None) => return None,
                Err(e) => self.dropped(&e),
            }
        }
    }

    /// Publishers matched with this subscription now.
    pub fn matched(&self, node: &RosNode) -> usize {
        self.inner.get_publisher_count(&node.node)
    }

    /// Waits until this subscription has matched a publisher on its own side (DDS
    /// discovery done on the reader side too), polling every 10 ms; false if the node is
    /// told to shut down first. Warns once if that takes over a second. A writer that has
    /// matched the reader sends to it at once, but a message that reaches the reader before
    /// the reader has matched that writer is only resent after the writer's next heartbeat:
    /// a lockstep node whose decisions hang on a sparse topic (one that it does not wait
    /// for by stamp) calls this before its first period, so such a message is neither late
    /// nor out of order with the periodic ones.
    pub async fn wait_for_publisher(&self, node: &RosNode) -> bool {
        let t0 = std::time::Instant::now();
        let mut warned = false;
        while self.matched(node) == 0 {
            if !warned && t0.elapsed() > Duration::from_secs(1) {
                self.log.warn(&format!("waiting for a publisher of {}", self.topic));
                warned = true;
            }
            tokio::select! {
                _ = node.shutdown_requested() => return false,
                _ = tokio::time::sleep(Duration::from_millis(10)) => {}
            }
        }
        true
    }

    /// Messages dropped because they did not decode.
    pub fn undecodable(&self) -> u64 {
        self.undecodable.load(Ordering::Relaxed)
    }
    pub fn topic(&self) -> &str {
        &self.topic
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn domain_ids() {
        assert_eq!(parse_domain_id(None).unwrap(), 0);
        assert_eq!(parse_domain_id(Some(" 42 ")).unwrap(), 42);
        assert_eq!(parse_domain_id(Some("")).unwrap(), 0);
        for bad in ["233", "-1", "abc", "1.5"] {
            let e = parse_domain_id(Some(bad)).unwrap_err().to_string();
            assert!(e.contains("ROS_DOMAIN_ID") && e.contains(bad), "{e}");
        }
    }

    #[test]
    fn discovery_ranges() {
        use DiscoveryRange::*;
        assert_eq!(parse_discovery_range(None, None).unwrap(), Subnet);
        assert_eq!(parse_discovery_range(Some("LOCALHOST"), None).unwrap(), Localhost);
        assert_eq!(parse_discovery_range(Some(" localhost "), None).unwrap(), Localhost);
        assert_eq!(parse_discovery_range(Some("SUBNET"), Some("1")).unwrap(), Subnet, "the Jazzy variable wins");
        assert_eq!(parse_discovery_range(Some("SYSTEM_DEFAULT"), None).unwrap(), Subnet);
        assert_eq!(parse_discovery_range(None, Some("1")).unwrap(), Localhost, "ROS_LOCALHOST_ONLY=1");
        assert_eq!(parse_discovery_range(Some(""), Some("0")).unwrap(), Subnet);
        for bad in ["OFF", "everywhere"] {
            let e = parse_discovery_range(Some(bad), None).unwrap_err().to_string();
            assert!(e.contains("ROS_AUTOMATIC_DISCOVERY_RANGE") && e.contains(bad), "{e}");
        }
    }

    #[test]
    fn discovery_settles() {
        use std::time::Duration;
        assert_eq!(parse_discovery_settle(None).unwrap(), DISCOVERY_SETTLE);
        assert_eq!(parse_discovery_settle(Some(" ")).unwrap(), DISCOVERY_SETTLE);
        assert_eq!(parse_discovery_settle(Some("0")).unwrap(), Duration::ZERO);
        assert_eq!(parse_discovery_settle(Some(" 250 ")).unwrap(), Duration::from_millis(250));
        for bad in ["-1", "0.4", "abc", "10001"] {
            let e = parse_discovery_settle(Some(bad)).unwrap_err().to_string();
            assert!(e.contains(SETTLE_ENV) && e.contains(bad), "{e}");
        }
    }
}
