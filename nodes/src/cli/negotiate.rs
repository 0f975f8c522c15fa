//! `cricket negotiate` and `cricket launch`: the four nodes of the transition method
//! (sim, energy monitor, gait, transition) as separate processes on a private DDS domain.
//!
//! `cricket negotiate --step-height H [--no-transition] [--record DIR] [--json]
//! [--confirm-time S | --confirm-distance M] [--thresholds FILE|predicted] [--plot FILE]` runs one
//! step negotiation in lockstep to its end or to failure, stops every node, and prints the
//! summary: the mode timeline with sim times, E_Rw, E_Rr, T_wb, T_rb (thesis 9.2), the
//! trigger, total energy, duration and success. Heights are metres (`0.196`, `0.196m`) or
//! multiples of the track height h_t of `params/robot.yaml` (`2ht`, `2h_t`, `ht`).
//!
//! Before anything moves it loads `params/thresholds.yaml` (or `--thresholds FILE`) and
//! looks the height up (`--thresholds predicted`: the transition node predicts them for the
//! step instead, `locomotion::gait::predict`, and the summary shows what it reported): a missing or malformed table or a height outside it is an error
//! (exit 2). Exit statuses after the run: 0 the step was negotiated; 1 the negotiation
//! failed (stalled, a gait failed, time limit); 3 cannot negotiate (no gait can climb the
//! step: the gait node refused it, the robot stopped safely); 4 a node died (named, the sim
//! told to stop the tracks, the others stopped); 130 interrupted (Ctrl-C).
//!
//! Nodes are children of this process with `PR_SET_PDEATHSIG`, so none outlives it even
//! if it is killed; they are stopped with SIGTERM, then SIGKILL after a grace time. Their
//! stderr and stdout go to `<tmp>/cricket-negotiate-<pid>/<node>.log`, and the last line
//! of a dead node's log is quoted in the fault message.
//!
//! The node binaries are looked up beside the `cricket` binary, or in `$CRICKET_NODE_DIR`.
//!
//! The graph (relative topic names; every node can be remapped through the `*_args`
//! parameters of `params/transition.yaml`):
//! - `cricket_sim`: /clock, `odom`, `step_description` (latched), `negotiation_events`,
//!   `motor_states`, `joint_states`; takes `cmd_vel` (track speed, `linear.x` [m/s]) and
//!   the gait node's joint targets;
//! - `cricket_energy_monitor`: `motor_states` + `negotiation_events` -> `energy_state`;
//! - `cricket_gait`: `gait_command` -> joint targets, `gait_status`;
//! - `cricket_transition`: `energy_state`, `step_description`, `negotiation_events`,
//!   `gait_status`, `odom` -> `locomotion_mode` (latched), `cmd_vel`, `gait_command`.
//!
//! This command listens to /clock, `locomotion_mode`, `energy_state` and
//! `negotiation_events`, and on a fault publishes a zero `cmd_vel` before stopping the nodes.
//!
//! `cricket launch` runs the same graph in real time until Ctrl-C, on `ROS_DOMAIN_ID` (or
//! 0), so rclpy tools can echo, plot and record its topics while it runs.
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use cricket_msgs::cricket::{EnergyState, GaitStatus, LocomotionMode, NegotiationEvent as EventMsg, StepDescription};
use cricket_msgs::geometry_msgs::Twist;
use cricket_msgs::tf2_msgs::TFMessage;
use locomotion::model::RobotModel;
use locomotion::negotiation::NegotiationEvent;
use locomotion::params::{ParamSet, load_default};
use locomotion::thresholds::{ThresholdTable, Thresholds};
use serde::Deserialize;

use super::{CliError, CliResult};
use crate::plot::filmstrip::{Film, FilmOptions, filmstrip};
use crate::ros::codes::WireCode;
use crate::ros::{NodeSpec, RosNode, qos};
use crate::sim::Friction;

mod observed;
mod summary;
mod supervisor;

use observed::{EnergyPoint, Observed, Outcome};
use summary::{ShownThresholds, summary_json, summary_text, write_plot};
use supervisor::Supervisor;

pub const EXIT_FAILED: i32 = 1;
pub const EXIT_CANNOT_NEGOTIATE: i32 = 3;
pub const EXIT_NODE_DIED: i32 = 4;
pub const EXIT_INTERRUPTED: i32 = 130;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Step height: metres (0.196, 0.196m) or multiples of the track height (2ht, 2h_t).
    #[arg(long)]
    step_height: String,
    /// Roll only (no switch to walking), for the thesis's comparison.
    #[arg(long)]
    no_transition: bool,
    /// Record every topic into a bag in this directory (must not exist).
    #[arg(long)]
    record: Option<PathBuf>,
    /// With --record: only these topics (e.g. /energy_state /locomotion_mode, or comma
    /// separated); default all.
    #[arg(long, num_args = 1.., value_delimiter = ',', requires = "record")]
    record_topics: Vec<String>,
    /// Print exactly one JSON object instead of the text summary.
    #[arg(long)]
    json: bool,
    /// Threshold table (default: params/thresholds.yaml; with --friction MU the table
    /// calibrated at MU, params/thresholds_by_friction/mu<MU>.yaml, where there is one), or
    /// `predicted`: the transition node predicts T_wb, T_rb from the model for the step
    /// (`cricket predict`).
    #[arg(long)]
    thresholds: Option<PathBuf>,
    /// Where to write the energy plot (default: out/negotiate_<height>_<mode>.png).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Where to write the side-view filmstrip (default: out/negotiate_<height>_<mode>_filmstrip.png).
    #[arg(long)]
    filmstrip: Option<PathBuf>,
    /// Confirmation window: the threshold crossing must hold this long [s] before the switch
    /// (default: off, as in params/transition.yaml).
    #[arg(long, conflicts_with = "confirm_distance")]
    confirm_time: Option<f64>,
    /// Confirmation window: the crossing must hold while the robot rolls this far [m].
    #[arg(long)]
    confirm_distance: Option<f64>,
    #[command(flatten)]
    friction: super::FrictionArgs,
    /// Write neither the energy plot nor the filmstrip (and do not read /tf for it): for
    /// sweeps such as `cricket decision-map`.
    #[arg(long, conflicts_with_all = ["plot", "filmstrip"])]
    no_figures: bool,
}

/// `-p` arguments of the transition node for a confirmation window from the command line.
fn confirmation_args(time_s: Option<f64>, distance_m: Option<f64>) -> Result<Vec<String>, CliError> {
    let check = |what: &str, v: f64| {
        if v.is_finite() && v > 0.0 { Ok(v) } else { Err(CliError(format!("--confirm-{what} {v}: must be finite and > 0"))) }
    };
    Ok(match (time_s, distance_m) {
        (Some(t), _) => vec![
            "-p".into(),
            "transition.confirmation.kind:=time".into(),
            "-p".into(),
            format!("transition.confirmation.duration_s:={:?}", check("time", t)?),
        ],
        (None, Some(d)) => vec![
            "-p".into(),
            "transition.confirmation.kind:=distance".into(),
            "-p".into(),
            format!("transition.confirmation.distance_m:={:?}", check("distance", d)?),
        ],
        (None, None) => vec![],
    })
}

#[derive(Debug, clap::Args)]
pub struct LaunchArgs {
    /// Step height, as for `negotiate` (default: the sim's parameter file).
    #[arg(long)]
    step_height: Option<String>,
    /// Roll only.
    #[arg(long)]
    no_transition: bool,
    /// Threshold table (default as for `negotiate`: params/thresholds.yaml, or the table
    /// calibrated at --friction MU where there is one), or `predicted`.
    #[arg(long)]
    thresholds: Option<PathBuf>,
    /// Start a node that exits (killed, crashed) again, as `ros2 launch` does with
    /// `respawn=True`: the energy monitor, gait and transition nodes. The sim is not
    /// restarted (a new world would start the run over); its exit still stops the graph.
    #[arg(long)]
    respawn: bool,
    #[command(flatten)]
    friction: super::FrictionArgs,
}

/// `negotiate.*` of `params/transition.yaml` (node `/cricket_negotiate`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NegotiateParams {
    pub sim_time_limit_s: f64,
    pub wall_time_limit_s: f64,
    pub startup_timeout_s: f64,
    pub stop_grace_s: f64,
    pub settle_s: f64,
    pub energy_depth: usize,
    pub sim_args: Vec<String>,
    pub energy_monitor_args: Vec<String>,
    pub gait_args: Vec<String>,
    pub transition_args: Vec<String>,
}

impl NegotiateParams {
    pub fn load() -> Result<Self, CliError> {
        let set = load_default("transition.yaml", "/cricket_negotiate")?;
        let p: Self = set.section("negotiate")?;
        for (n, v) in [
            ("sim_time_limit_s", p.sim_time_limit_s),
            ("wall_time_limit_s", p.wall_time_limit_s),
            ("startup_timeout_s", p.startup_timeout_s),
            ("stop_grace_s", p.stop_grace_s),
            ("settle_s", p.settle_s),
        ] {
            if !v.is_finite() || v <= 0.0 {
                return Err(CliError(format!("parameter `negotiate.{n}` = {v}: must be finite and > 0")));
            }
        }
        if p.energy_depth == 0 {
            return Err(CliError(format!("parameter `negotiate.energy_depth` = {}: must be >= 1", p.energy_depth)));
        }
        Ok(p)
    }
}

/// The track height h_t [m] of `params/robot.yaml`.
pub fn track_height_m() -> Result<f64, CliError> {
    Ok(locomotion::params::track_height_m()?)
}

/// A step height in metres from `0.2`, `0.2m`, `2ht`, `2h_t`, `ht` (h_t = `track_height_m`).
pub fn parse_height(text: &str, track_height_m: f64) -> Result<f64, String> {
    let t = text.trim().to_ascii_lowercase();
    let bad = || format!("step height `{text}` is not metres (0.196, 0.196m) or a multiple of the track height (2ht)");
    let (number, factor) = if let Some(n) = t.strip_suffix("h_t").or_else(|| t.strip_suffix("ht")) {
        (if n.is_empty() { "1" } else { n }, track_height_m)
    } else if let Some(n) = t.strip_suffix('m') {
        (n, 1.0)
    } else {
        (t.as_str(), 1.0)
    };
    let v: f64 = number.trim().parse().map_err(|_| bad())?;
    let h = v * factor;
    if !h.is_finite() || h < 0.0 {
        return Err(format!("step height `{text}` = {h} m: must be finite and >= 0"));
    }
    Ok(h)
}

/// Claim a DDS domain for a private run: 100..=229, away from the default 0 and the low ids
/// people set by hand, and from every other private run on this machine (a lock file per
/// domain, held until this process exits).
pub fn private_domain() -> Result<crate::ros::DomainClaim, CliError> {
    crate::ros::claim_private_domain(100, 229).map_err(|e| CliError(e.to_string()))
}

/// Where the transition node takes its thresholds from.
enum Source {
    /// This table, with the thresholds it gives the step (looked up before anything moves).
    Table { path: PathBuf, thresholds: Thresholds },
    /// Predicted by the node for the step; the summary shows what it reported.
    Predicted,
}

struct Setup {
    height_m: f64,
    source: Source,
    params: NegotiateParams,
    /// The terrain friction given on the command line (`-p` overrides of the sim).
    friction: Friction,
    /// The floor's and the step's friction the sim runs with [-] (the file's where not given).
    friction_used: (f64, f64),
}

impl Setup {
    /// The thresholds the summary shows: the table's, or those the node predicted and
    /// reported on its mode messages.
    fn shown(&self, seen: &Observed) -> ShownThresholds {
        match &self.source {
            Source::Table { thresholds: th, .. } => ShownThresholds { source: "table", t_wb_j: th.t_wb_j(), t_rb_j: th.t_rb_j() },
            Source::Predicted => {
                let (t_wb_j, t_rb_j) = seen.reported_thresholds.unwrap_or((None, None));
                ShownThresholds { source: "predicted", t_wb_j, t_rb_j }
            }
        }
    }
}

fn setup(step_height: &str, thresholds: &Option<PathBuf>, friction: &super::FrictionArgs) -> Result<Setup, CliError> {
    let friction = friction.friction()?;
    let friction_used = friction.resolved()?;
    let h_t = track_height_m()?;
    let height_m = parse_height(step_height, h_t).map_err(CliError)?;
    let source = match thresholds {
        Some(p) if p.as_os_str() == "predicted" => Source::Predicted,
        _ => {
            let path = thresholds.clone().unwrap_or_else(|| {
                locomotion::thresholds::table_for_friction(&locomotion::params::default_params_dir(), friction.uniform())
            });
            let table = ThresholdTable::from_file(&path, "/cricket_transition")?;
            let thresholds = table.lookup(height_m)?;
            Source::Table { path, thresholds }
        }
    };
    Ok(Setup { height_m, source, params: NegotiateParams::load()?, friction, friction_used })
}

/// `--ros-args` of a node. In real time every node follows /clock (`use_sim_time`); in
/// lockstep none does: each acts on the stamps of the messages it gets (see the nodes'
/// docs), so the sim's /clock, still published every period for rclpy tools and this
/// command, is not delivered to four more readers per period.
fn node_args(extra: &[String], more: &[String], lockstep: bool) -> Vec<String> {
    let mut v = vec!["--ros-args".to_string(), "-p".into(), format!("use_sim_time:={}", !lockstep)];
    v.extend(extra.iter().filter(|s| !s.is_empty()).cloned());
    v.extend(more.iter().cloned());
    v
}

/// Where the node binaries are: beside `cricket` (one cargo target directory), or in
/// `CRICKET_NODE_DIR` (an install prefix, or stand-in nodes in tests).
fn node_dir() -> Result<(PathBuf, PathBuf), CliError> {
    let exe = std::env::current_exe().map_err(|e| CliError(format!("cannot find the cricket binary: {e}")))?;
    let dir =
        std::env::var_os("CRICKET_NODE_DIR").map(PathBuf::from).unwrap_or_else(|| exe.parent().map(Path::to_path_buf).unwrap_or_default());
    Ok((exe, dir))
}

/// The matches the lockstep sim waits for before its first period (`lockstep_peers`), so
/// no node of this graph misses a message of the sim: the subscribers of each of its
/// topics (and the recorder, if any), the publishers of its inputs. No node of the lockstep
/// graph follows `/clock` (they act on stamps; this command reads the sim time off the
/// energy states), so it counts only when recorded.
fn lockstep_peers(recorded: &dyn Fn(&str) -> bool) -> String {
    let peers = [
        ("/clock", 0),
        ("odom", 2),               // gait, transition
        ("joint_states", 1),       // gait
        ("motor_states", 2),       // energy monitor, transition (the events count)
        ("negotiation_events", 3), // energy monitor, transition, this command
        ("step_description", 2),   // gait, transition
    ];
    let mut v: Vec<String> =
        peers.iter().map(|(t, n)| (t, n + usize::from(recorded(t)))).filter(|(_, n)| *n > 0).map(|(t, n)| format!("{t}={n}")).collect();
    v.push("cmd_vel=3".into()); // publishers: transition, gait, this command
    v.push("joint_targets=1".into()); // gait
    format!("lockstep_peers:=[{}]", v.join(","))
}

/// The sim runs in lockstep with these arguments.
fn is_lockstep(sim_args: &[String]) -> bool {
    sim_args.iter().any(|a| a.replace(' ', "") == "lockstep:=true")
}

/// Start the sim: in lockstep it waits for its peers' matches (`lockstep_peers`) before the
/// first period, so no early event is missed and the first period is answered; in real
/// time it is started last, once the transition node is heard.
fn start_sim(sup: &mut Supervisor, s: &Setup, domain: u16, sim_extra: &[String], recorded: &dyn Fn(&str) -> bool) -> Result<(), CliError> {
    let (_, dir) = node_dir()?;
    let env = [("ROS_DOMAIN_ID", domain.to_string())];
    let height = format!("sim.step.height_m:={}", s.height_m);
    let mut more = vec!["-p".into(), height];
    more.extend(s.friction.ros_args());
    if is_lockstep(sim_extra) {
        more.extend(["-p".into(), lockstep_peers(recorded)]);
    }
    sup.spawn("cricket_sim", &dir.join("cricket_sim"), &node_args(sim_extra, &more, is_lockstep(sim_extra)), &env)
}

/// The child name of the bag recorder (stopped after the nodes, so it gets everything).
const RECORDER: &str = "bag_recorder";

/// Start the recorder (if any), energy monitor, gait and transition nodes.
fn start_graph(
    sup: &mut Supervisor,
    s: &Setup,
    no_transition: bool,
    domain: u16,
    record: Option<(&Path, &[String])>,
    transition_extra: &[String],
    lockstep: bool,
) -> Result<(), CliError> {
    let (exe, dir) = node_dir()?;
    let env = [("ROS_DOMAIN_ID", domain.to_string())];
    if let Some((bag, topics)) = record {
        // On the sim's time line, like every node of the graph.
        let mut args = vec!["bag".into(), "record".into(), "-o".into(), bag.display().to_string(), "--use-sim-time".into()];
        if topics.is_empty() {
            args.push("--all".into());
        } else {
            args.extend(topics.iter().cloned());
        }
        sup.spawn(RECORDER, &exe, &args, &env)?;
    }
    let p = &s.params;
    // In lockstep the three controllers are the sim's handshake partners (see their docs).
    let ls: Vec<String> = if lockstep { vec!["-p".into(), "lockstep:=true".into()] } else { vec![] };
    sup.spawn("cricket_energy_monitor", &dir.join("cricket_energy_monitor"), &node_args(&p.energy_monitor_args, &ls, lockstep), &env)?;
    let mut gait = ls.clone();
    if lockstep && p.sim_args.iter().any(|a| a.replace(' ', "") == "lockstep_pipelined:=true") {
        // A pipelined sim applies an answer one control period later; the gait's targets
        // are the plan at the time they act.
        let period = load_default("sim.yaml", "/cricket_sim")?.double("sim.control_period_s")?;
        gait.extend(["-p".into(), format!("lockstep_lookahead_s:={period:?}")]);
    }
    sup.spawn("cricket_gait", &dir.join("cricket_gait"), &node_args(&p.gait_args, &gait, lockstep), &env)?;
    let mut tr = ls.clone();
    match &s.source {
        Source::Table { path, .. } => tr.extend(["-p".to_string(), format!("thresholds_file:={}", path.display())]),
        Source::Predicted => tr.extend([
            "-p".to_string(),
            "thresholds_source:=predicted".to_string(),
            // The terrain the sim is given, so the belts' friction bound is the sim's.
            "-p".to_string(),
            format!("prediction_friction:=[{:?}, {:?}]", s.friction_used.0, s.friction_used.1),
        ]),
    }
    if no_transition {
        tr.extend(["-p".to_string(), "transition.enabled:=false".to_string()]);
    }
    tr.extend(transition_extra.iter().cloned());
    sup.spawn("cricket_transition", &dir.join("cricket_transition"), &node_args(&p.transition_args, &tr, lockstep), &env)?;
    Ok(())
}

/// Watch the graph until the negotiation ends; returns the outcome and what was seen.
async fn watch(
    sup: &mut Supervisor,
    p: &NegotiateParams,
    run_to_end: bool,
    respawn: bool,
    mut film: Option<&mut Film>,
    mut sim_start: impl FnMut(&mut Supervisor) -> Result<(), CliError>,
) -> Result<(Outcome, Observed), CliError> {
    // Wall-clock logging: the sim time comes from the energy states' stamps (one per control
    // period in lockstep), so this command adds no /clock reader to the graph's traffic.
    let argv: Vec<String> = ["cricket_negotiate", "--ros-args"].iter().map(|s| s.to_string()).collect();
    let spec = NodeSpec { name: "cricket_negotiate", default_param_files: &[], params: vec![] };
    let mut node = RosNode::start_with_args(spec, &argv)?;
    let modes = node.subscription::<LocomotionMode>("locomotion_mode", qos::latched())?;
    // Deep: the summary takes the state at the end of the negotiation, and the lockstep
    // monitor publishes one per control period.
    let energy_qos = ros2_client::QosProfile { history: ros2_client::qos::History::KeepLast { depth: p.energy_depth }, ..qos::reliable() };
    let energy = node.subscription::<EnergyState>("energy_state", energy_qos)?;
    let events = node.subscription::<EventMsg>("negotiation_events", qos::reliable())?;
    let cmd = node.publisher::<Twist>("cmd_vel", qos::reliable())?;
    // The filmstrip's poses come from the 20 Hz /tf, best effort: the cheapest reader on the
    // lockstep path (README, "Seeing the robot", has the measurements); a lost sample only
    // moves a panel to the next pose. Deep enough for the 10 ms between drains.
    let deep = |q: ros2_client::QosProfile| ros2_client::QosProfile { history: ros2_client::qos::History::KeepLast { depth: 1000 }, ..q };
    let film_subs = match film {
        Some(_) => Some((
            node.subscription::<TFMessage>("/tf", deep(qos::sensor_data()))?,
            node.subscription::<GaitStatus>("gait_status", deep(qos::reliable()))?,
            node.subscription::<StepDescription>("step_description", qos::latched())?,
        )),
        None => None,
    };
    let mut seen = Observed::default();
    let start = Instant::now();
    let mut finished_at: Option<Instant> = None;
    // A STOPPED mode ends the run once the energy state of its stamp is in.
    let mut stopped: Option<(Outcome, Instant)> = None;
    let mut first_mode = false;
    // 10 ms of wall time: about one wake-up per 10 control periods of the lockstep sim, and
    // the end of a run is seen within 10 ms (50 ms cost 4 % of a 1.2 s run).
    let mut tick = tokio::time::interval(Duration::from_millis(10));
    let outcome = loop {
        tokio::select! {
            _ = node.shutdown_requested() => break Outcome::Interrupted,
            m = modes.recv() => {
                if !first_mode {
                    first_mode = true;
                    sim_start(sup)?;
                }
                let t = m.header.stamp.as_secs();
                if let Some(f) = film.as_deref_mut() {
                    f.mode(&m);
                }
                if let Some(o) = seen.heard_mode(&m) && run_to_end && stopped.is_none() {
                    seen.end_s = Some(t);
                    stopped = Some((o, Instant::now()));
                }
                if let Some((o, _)) = &stopped && seen.has_end_state() {
                    break o.clone();
                }
                if finished_at.is_some() && seen.has_end_state() && !seen.gait_under_way() {
                    break Outcome::Succeeded;
                }
            }
            e = events.recv() => {
                // An event code that names nothing is not a milestone of this run.
                if let Some(f) = film.as_deref_mut() {
                    f.event(&e);
                }
                let Some(event) = NegotiationEvent::from_code(e.event) else { continue };
                seen.events.push((e.header.stamp.as_secs(), event));
                if event == NegotiationEvent::Finished && run_to_end && finished_at.is_none() {
                    finished_at = Some(Instant::now());
                    seen.end_s.get_or_insert(e.header.stamp.as_secs());
                    if seen.has_end_state() && !seen.gait_under_way() {
                        break Outcome::Succeeded;
                    }
                }
            }
            _ = tick.tick() => {
                // The energy states are taken here, not as each arrives (one wake-up per
                // ten control periods of the sim, on the cores the graph runs on); the newest
                // stamp is the sim time.
                if let (Some(f), Some(subs)) = (film.as_deref_mut(), &film_subs) {
                    drain_film(f, subs);
                }
                let mut newest = None;
                while let Some(e) = energy.try_recv() {
                    let t = e.header.stamp.as_secs();
                    seen.energy.push(EnergyPoint { t_s: t, e_rw_j: e.whole_energy_j, e_rr_j: e.rear_energy_j, total_j: e.total_energy_j });
                    newest = Some(t);
                }
                // A live graph (`launch`) has no summary or plot to draw from the history,
                // and runs for hours: only the newest state is kept.
                if !run_to_end && seen.energy.len() > 1 {
                    seen.energy.drain(..seen.energy.len() - 1);
                }
                if let Some(t) = newest {
                    seen.sim_time_s = t;
                    if run_to_end && seen.sim_time_s > p.sim_time_limit_s {
                        seen.end_s.get_or_insert(seen.sim_time_s);
                    }
                    let now = start.elapsed().as_secs_f64();
                    if seen.clock_wall_s.is_none() {
                        seen.clock_wall_s = Some((now, seen.sim_time_s, now, seen.sim_time_s));
                    }
                    if let Some(w) = &mut seen.clock_wall_s {
                        (w.2, w.3) = (now, seen.sim_time_s);
                    }
                }
                // The run is over once the state at the end of the negotiation is in.
                if let Some((o, _)) = &stopped && seen.has_end_state() {
                    break o.clone();
                }
                if finished_at.is_some() && seen.has_end_state() && !seen.gait_under_way() {
                    break Outcome::Succeeded;
                }
                if let Some((name, status)) = sup.poll_exited() {
                    // The sim is the world: a new one would start the run over, so it is never
                    // restarted.
                    if respawn && name != "cricket_sim" {
                        eprintln!("cricket launch: {name} exited with {status}; starting it again (--respawn)");
                        sup.respawn(&name)?;
                        continue;
                    }
                    let last = sup.last_log_line(&name).map(|l| format!(" (its last words: {l})")).unwrap_or_default();
                    let msg = format!("{name} exited with {status} during the run{last}");
                    // Safe state: stop the tracks (the sim's watchdog holds the joints when
                    // the commands stop), before the others are stopped.
                    cmd.publish(Twist::default());
                    break Outcome::NodeDied(msg);
                }
                // Fallbacks when the state at the end never came (the monitor lagged or died).
                // A gait under way at the finish is walked to its end (then rolling again).
                if let Some(f) = finished_at
                    && f.elapsed().as_secs_f64() >= p.settle_s
                    && !seen.gait_under_way()
                {
                    break Outcome::Succeeded;
                }
                if let Some((o, at)) = &stopped
                    && at.elapsed().as_secs_f64() >= p.settle_s
                {
                    break o.clone();
                }
                let wall = start.elapsed().as_secs_f64();
                if !first_mode && wall > p.startup_timeout_s {
                    cmd.publish(Twist::default());
                    break Outcome::Failed(format!("the graph did not come up within {} s (no locomotion mode heard)", p.startup_timeout_s));
                }
                if run_to_end && seen.sim_time_s > p.sim_time_limit_s {
                    cmd.publish(Twist::default());
                    break Outcome::Failed(format!("not finished after {} s of simulated time", p.sim_time_limit_s));
                }
                if run_to_end && wall > p.wall_time_limit_s {
                    cmd.publish(Twist::default());
                    break Outcome::Failed(format!("not finished after {} s of wall time", p.wall_time_limit_s));
                }
            }
        }
    };
    // Safe state after a failure: stop the tracks (and give the command time to arrive).
    // A success ends rolling on top, and "cannot negotiate" is the transition node's own
    // STOPPED decision, with its zero belt speed already sent.
    if !matches!(outcome, Outcome::Succeeded | Outcome::CannotNegotiate(_)) {
        cmd.publish(Twist::default());
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    // The run ends on a message of its last instant; the poses and gait status of that instant
    // may still be queued. Take them (up to 200 ms) so the filmstrip ends where the run did.
    if let (Some(f), Some(subs)) = (film.as_deref_mut(), &film_subs) {
        let until = Instant::now() + Duration::from_millis(200);
        loop {
            drain_film(f, subs);
            let last_mark = f.marks().last().map_or(f64::NEG_INFINITY, |m| m.t_s);
            if f.poses().last().is_some_and(|p| p.t_s >= last_mark - 1e-9) || Instant::now() >= until {
                break;
            }
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
    }
    seen.summarize();
    Ok((outcome, seen))
}

type FilmSubs = (crate::ros::Sub<TFMessage>, crate::ros::Sub<GaitStatus>, crate::ros::Sub<StepDescription>);

/// Everything the filmstrip's subscriptions hold, into the film.
fn drain_film(f: &mut Film, (tf, gs, st): &FilmSubs) {
    while let Some(m) = st.try_recv() {
        f.step(&m);
    }
    while let Some(m) = tf.try_recv() {
        f.tf(&m);
    }
    while let Some(m) = gs.try_recv() {
        f.gait_status(&m);
    }
}

fn runtime() -> Result<tokio::runtime::Runtime, CliError> {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .map_err(|e| CliError(format!("cannot start the tokio runtime: {e}")))
}

fn set_domain(domain: u16) {
    // SAFETY: called before any thread of this process is started (the runtime is built
    // after it), so nothing reads the environment concurrently.
    unsafe { std::env::set_var("ROS_DOMAIN_ID", domain.to_string()) };
}

/// The private graph of `negotiate` stays on this machine: DDS on the loopback interface
/// only (`ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`, inherited by every child). With the
/// default range each sample also went to this machine's other interface address: 24 % of
/// the graph's UDP sends (53,000 against 40,500 for the 3 h_t case).
fn set_localhost_only() {
    // SAFETY: as `set_domain`, before any thread of this process is started.
    unsafe { std::env::set_var("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST") };
}

/// No discovery settle in the private graph (`ros::node::DISCOVERY_SETTLE`): the race it
/// avoids needs a Fast DDS participant, and only this graph's own processes are on its
/// domain; the settle cost every run its 0.4 s twice over (docs/negotiation-speed.md).
fn skip_discovery_settle() {
    // SAFETY: as `set_domain`, before any thread of this process is started.
    unsafe { std::env::set_var(crate::ros::SETTLE_ENV, "0") };
}

pub fn run(a: Args) -> CliResult {
    let s = setup(&a.step_height, &a.thresholds, &a.friction)?;
    let confirm = confirmation_args(a.confirm_time, a.confirm_distance)?;
    if let Some(dir) = &a.record
        && dir.exists()
    {
        return Err(CliError(format!("bag directory {} already exists", dir.display())));
    }
    let claim = private_domain()?;
    let domain = claim.domain;
    set_domain(domain);
    set_localhost_only();
    skip_discovery_settle();
    let log_dir = std::env::temp_dir().join(format!("cricket-negotiate-{}", std::process::id()));
    let mut sup = Supervisor::new(log_dir, Duration::from_secs_f64(s.params.stop_grace_s))?;
    let wall = Instant::now();
    let record = a.record.as_deref().map(|d| (d, a.record_topics.as_slice()));
    let lockstep = is_lockstep(&s.params.sim_args);
    start_graph(&mut sup, &s, a.no_transition, domain, record, &confirm, lockstep)?;
    let rt = runtime()?;
    let recorded = |topic: &str| {
        a.record.is_some()
            && (a.record_topics.is_empty() || a.record_topics.iter().any(|t| t.trim_start_matches('/') == topic.trim_start_matches('/')))
    };
    // In lockstep the sim starts with the others: it waits for every peer's match before
    // its first period anyway, and building its world overlaps their discovery. In real
    // time it would run ahead, so it starts once the transition node is heard.
    if lockstep {
        start_sim(&mut sup, &s, domain, &s.params.sim_args, &recorded)?;
    }
    let film_options = FilmOptions::load_default().map_err(CliError)?;
    let mut film = Film::new(RobotModel::from_urdf_file(&locomotion::model::default_urdf_path())?, film_options.pose_frequency_hz)
        .map_err(CliError)?;
    let result = rt.block_on(watch(&mut sup, &s.params, true, false, (!a.no_figures).then_some(&mut film), |sup| {
        if lockstep { Ok(()) } else { start_sim(sup, &s, domain, &s.params.sim_args, &recorded) }
    }));
    // Stop the nodes first (the recorder last, so it gets everything), then report.
    sup.stop_where(|n| n != RECORDER);
    sup.stop_all();
    rt.shutdown_timeout(Duration::from_millis(200));
    let (outcome, seen) = result?;
    let wall_s = wall.elapsed().as_secs_f64();
    // The nodes' logs are for finding out what went wrong: kept (and named) after a
    // failure, removed after a run that ended as the graph decided.
    if matches!(outcome, Outcome::Succeeded | Outcome::CannotNegotiate(_)) {
        let _ = std::fs::remove_dir_all(sup.log_dir());
    } else {
        eprintln!("node logs: {}", sup.log_dir().display());
    }
    let mode = if a.no_transition { "rolling_only" } else { "transition" };
    // A friction given on the command line names the figures, so they do not replace the
    // default terrain's.
    let mode = match (s.friction.floor, s.friction.step, s.friction.uniform()) {
        (None, None, _) => mode.to_string(),
        (_, _, Some(mu)) => format!("{mode}_mu{mu}"),
        _ => format!("{mode}_floor{}_step{}", s.friction_used.0, s.friction_used.1),
    };
    let plot = a.plot.clone().unwrap_or_else(|| PathBuf::from(format!("out/negotiate_{:.3}m_{mode}.png", s.height_m)));
    let made_dir = match plot.parent() {
        Some(d) if !d.as_os_str().is_empty() => std::fs::create_dir_all(d).map_err(|e| format!("cannot create {}: {e}", d.display())),
        _ => Ok(()),
    };
    let th = s.shown(&seen);
    let plot_written = match a.no_figures {
        true => None,
        false => match made_dir.and_then(|()| write_plot(&plot, s.height_m, &th, &seen).map_err(|e| e.to_string())) {
            Ok(()) => Some(plot),
            Err(e) => {
                eprintln!("warning: no plot: {e}");
                None
            }
        },
    };
    let strip = a.filmstrip.clone().unwrap_or_else(|| PathBuf::from(format!("out/negotiate_{:.3}m_{mode}_filmstrip.png", s.height_m)));
    let strip_written = match a.no_figures {
        true => None,
        false => match filmstrip(&strip, &film, &film_options) {
            Ok(_) => Some(strip),
            Err(e) => {
                eprintln!("warning: no filmstrip: {e}");
                None
            }
        },
    };
    if a.json {
        let mut j = summary_json(s.height_m, &th, &outcome, &seen, a.record.as_deref(), wall_s);
        j["filmstrip"] = strip_written.as_ref().map_or(serde_json::Value::Null, |p| p.display().to_string().into());
        (j["floor_friction"], j["step_friction"]) = (s.friction_used.0.into(), s.friction_used.1.into());
        j["thresholds_file"] = match &s.source {
            Source::Table { path, .. } => {
                path.strip_prefix(locomotion::params::default_params_dir()).unwrap_or(path).display().to_string().into()
            }
            Source::Predicted => serde_json::Value::Null,
        };
        j["filmstrip_panels"] =
            film.panels().iter().map(|(m, p)| serde_json::json!({"t_s": m.t_s, "pose_t_s": p.t_s, "label": m.label})).collect();
        println!("{j}");
    } else {
        print!("{}", summary_text(s.height_m, &th, &outcome, &seen, a.record.as_deref(), plot_written.as_deref(), wall_s));
        if let Some(p) = &strip_written {
            println!("filmstrip: {}", p.display());
        }
    }
    if outcome == Outcome::Succeeded {
        return Ok(());
    }
    eprintln!("error: {}", outcome.describe());
    std::process::exit(outcome.exit_code());
}

pub fn launch(a: LaunchArgs) -> CliResult {
    let h = a.step_height.clone().unwrap_or_else(|| {
        ParamSet::from_file(&locomotion::params::default_params_dir().join("sim.yaml"), "/cricket_sim")
            .ok()
            .and_then(|p| p.double("sim.step.height_m").ok())
            .map_or("0".into(), |h| h.to_string())
    });
    let s = setup(&h, &a.thresholds, &a.friction)?;
    let domain = crate::ros::domain_id_from_env()?;
    set_domain(domain);
    let log_dir = std::env::temp_dir().join(format!("cricket-launch-{}", std::process::id()));
    let mut sup = Supervisor::new(log_dir.clone(), Duration::from_secs_f64(s.params.stop_grace_s))?;
    // Real time: the sim's own default mode (no lockstep argument).
    let sim_extra: Vec<String> = vec![];
    start_graph(&mut sup, &s, a.no_transition, domain, None, &[], false)?;
    eprintln!(
        "cricket launch: sim, energy monitor, gait and transition running on ROS_DOMAIN_ID={domain} (logs in {}); Ctrl-C stops them",
        log_dir.display()
    );
    let rt = runtime()?;
    let result =
        rt.block_on(watch(&mut sup, &s.params, false, a.respawn, None, |sup| start_sim(sup, &s, domain, &sim_extra, &|_: &str| false)));
    sup.stop_all();
    rt.shutdown_timeout(Duration::from_millis(200));
    let (outcome, _) = result?;
    match outcome {
        Outcome::Interrupted => Ok(()),
        o => {
            eprintln!("error: {}", o.describe());
            std::process::exit(o.exit_code())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heights_in_metres_and_track_heights() {
        let ht = 0.098;
        assert_eq!(parse_height("0.2", ht).unwrap(), 0.2);
        assert_eq!(parse_height("0.2m", ht).unwrap(), 0.2);
        assert!((parse_height("2ht", ht).unwrap() - 0.196).abs() < 1e-15);
        assert!((parse_height("3h_t", ht).unwrap() - 0.294).abs() < 1e-15);
        assert_eq!(parse_height("ht", ht).unwrap(), 0.098);
        assert_eq!(parse_height(" 1.5HT ", ht).unwrap(), 1.5 * 0.098);
        for bad in ["", "abc", "2 meters", "-1", "nan", "xht", "inf"] {
            assert!(parse_height(bad, ht).is_err(), "{bad}");
        }
    }

    #[test]
    fn shipped_negotiate_parameters_load() {
        let p = NegotiateParams::load().unwrap();
        assert!(p.sim_time_limit_s > 42.0, "longer than the slowest whole-body gait");
        assert!(track_height_m().unwrap() > 0.0);
    }
}
