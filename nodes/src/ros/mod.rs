//! The one ROS 2 layer every Cricket node stands on (over ros2-client / RustDDS), filling
//! the gaps between ros2-client 0.12 and a Jazzy rclpy graph:
//!
//! - DDS domain from `ROS_DOMAIN_ID`; node name and namespace, overridable with
//!   `-r __node:=` / `-r __ns:=` ([`args`], [`names`]);
//! - `--ros-args` with `-r from:=to`, `-p name:=value`, `--params-file FILE` (the ROS 2
//!   YAML format, read by `locomotion::params`); parameters declared with types, ranges
//!   and defaults, a wrong type or out-of-range value refused with a clear message
//!   ([`params`]);
//! - QoS presets with rclpy's meaning ([`qos`]): `reliable()` (rclpy's default: reliable,
//!   volatile, keep last 10), `sensor_data()`, `latched()` (transient local);
//! - `use_sim_time` with /clock as rosgraph_msgs/msg/Clock; stamps and timers from the
//!   node's clock ([`clock`]);
//! - the one conversion of the library's negotiation vocabulary to and from message codes
//!   ([`codes`]);
//! - logging to stderr and /rosout, `--log-level` ([`log`]); clean shutdown on SIGINT/SIGTERM
//!   ([`shutdown`]); a tokio runtime with the node's spinner running ([`run`]).
//!
//! Known issue: ros2-client 0.12.1's spinner always declares its own reader of /clock typed
//! builtin_interfaces/msg/Time (it cannot be turned off), so the graph shows that type on
//! /clock beside rosgraph_msgs/msg/Clock. The bytes of the two types are the same, so nothing
//! here misreads a clock; `docs/ros2-client-clock-type.md` has the symptoms, the routes
//! weighed and an upstream patch.
//!
//! A node is one small file read top to bottom:
//!
//! ```no_run
//! use cricket_msgs::std_msgs::Float64;
//! use cricket_nodes::ros::{self, NodeSpec, ParamDecl, RosError, qos};
//!
//! fn main() -> std::process::ExitCode {
//!     ros::run(talker)
//! }
//!
//! async fn talker() -> Result<(), RosError> {
//!     let mut node = ros::RosNode::start(NodeSpec {
//!         name: "talker",
//!         default_param_files: &["talker.yaml"],
//!         params: vec![ParamDecl::double("rate_hz", "how often to publish").range(0.1, 1000.0)],
//!     })?;
//!     let rate = node.params().double("rate_hz")?;
//!     let out = node.publisher::<Float64>("value", qos::reliable())?;
//!     let mut timer = node.clock().timer(std::time::Duration::from_secs_f64(1.0 / rate));
//!     loop {
//!         tokio::select! {
//!             _ = node.shutdown_requested() => break,
//!             t = timer.tick() => out.publish(Float64 { data: t.as_secs() }),
//!         }
//!     }
//!     Ok(())
//! }
//! ```
use std::future::Future;
use std::process::ExitCode;

pub mod args;
pub mod clock;
pub mod codes;
pub mod log;
pub mod names;
pub mod node;
pub mod params;
pub mod qos;
pub mod robot_state;
pub mod shutdown;

pub use clock::{NodeClock, Timer};
pub use log::Logger;
pub use node::{
    DiscoveryRange, DomainClaim, NodeSpec, Pub, RosNode, SETTLE_ENV, Sub, claim_private_domain, context_from_env, discovery_range_from_env,
    domain_id_from_env,
};
pub use params::{ParamDecl, ParamType, Params};

/// Why a node cannot start or run: printed as one line `error: ...`, exit status 2.
#[derive(Debug, thiserror::Error)]
pub enum RosError {
    #[error("command line: {0}")]
    Args(String),
    #[error("{0}")]
    Param(String),
    #[error(transparent)]
    ParamFile(#[from] locomotion::params::ParamError),
    #[error("name: {0}")]
    Name(String),
    #[error("DDS: {0}")]
    Dds(String),
    #[error("{0}")]
    Node(String),
}

/// Run a node's async main on a tokio runtime (two worker threads: DDS I/O and the node's
/// loop). An error is printed as one line `error: ...` and gives exit status 2.
pub fn run<F, Fut>(main: F) -> ExitCode
where
    F: FnOnce() -> Fut,
    Fut: Future<Output = Result<(), RosError>>,
{
    // Measured in the lockstep graph (`cricket negotiate`, 3 h_t rolling only, three runs
    // each): a current-thread runtime, one worker or two gave the same speed within the
    // run-to-run spread (6.0-8.1 x real time); two workers keep a long computation (the
    // gait planner) from holding up the node's DDS spinner.
    let rt = match tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build() {
        Ok(rt) => rt,
        Err(e) => {
            eprintln!("error: cannot start the tokio runtime: {e}");
            return ExitCode::from(2);
        }
    };
    let result = rt.block_on(main());
    // Give the DDS threads a moment to send the "participant gone" messages.
    rt.shutdown_timeout(std::time::Duration::from_millis(200));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", e.to_string().lines().next().unwrap_or("unknown error"));
            ExitCode::from(2)
        }
    }
}
