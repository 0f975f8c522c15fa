//! Transition node (thesis 9.2, Fig. 9-2): rolls by default, and when the rolling energy of
//! the step at hand exceeds the pre-studied walking energy (E_Rw > T_wb or E_Rr > T_rb)
//! backs up, has the gait node walk one climbing-gait cycle, then rolls again.
//!
//! Topics (relative names, remappable with `-r`):
//! - in  `energy_state` (cricket_msgs/msg/EnergyState, reliable): E_Rw, E_Rr;
//! - in  `step_description` (cricket_msgs/msg/StepDescription, latched): the step height;
//! - in  `negotiation_events` (cricket_msgs/msg/NegotiationEvent, reliable);
//! - in  `gait_status` (cricket_msgs/msg/GaitStatus, reliable);
//! - in  `odom` (nav_msgs/msg/Odometry, reliable): body x along the path;
//! - out `locomotion_mode` (cricket_msgs/msg/LocomotionMode, latched): on every switch,
//!   with the reason and the numbers behind it;
//! - out `cmd_vel` (geometry_msgs/msg/Twist, reliable): `linear.x` the track (belt) speed
//!   [m/s] while rolling, preparing or stopped (0), sent on every odometry message (one
//!   answer per control period, for the sim's lockstep), on every switch, and again after
//!   `cmd_keepalive_s` of wall time without one; nothing while walking (the gait node
//!   drives the tracks then);
//! - out `gait_command` (cricket_msgs/msg/GaitCommand, reliable): START one gait cycle.
//!
//! Parameters: `params/transition.yaml` (section `transition`), `thresholds_file` (empty:
//! `params/thresholds.yaml`). The logic is `locomotion::transition`; this file only wires it.
use cricket_msgs::cricket::{EnergyState, GaitCommand, GaitStatus, LocomotionMode, NegotiationEvent, StepDescription};
use cricket_msgs::geometry_msgs::Twist;
use cricket_msgs::nav_msgs::Odometry;
use cricket_nodes::ros::{self, NodeSpec, ParamDecl, RosError, RosNode, qos};
use locomotion::params::ParamValue;
use locomotion::thresholds::ThresholdTable;
use locomotion::transition::{
    EnergySample, Gait, GaitState, Input, Mode, ModeReport, NegotiationEvent as Ev, TransitionMachine, TransitionParams,
};

fn main() -> std::process::ExitCode {
    ros::run(transition)
}

fn gait_code(g: Option<Gait>) -> u8 {
    match g {
        None => LocomotionMode::GAIT_NONE,
        Some(Gait::WholeBody) => LocomotionMode::GAIT_WHOLE_BODY,
        Some(Gait::RearBody) => LocomotionMode::GAIT_REAR_BODY,
    }
}

fn mode_msg(node: &RosNode, r: &ModeReport) -> LocomotionMode {
    LocomotionMode {
        header: node.header("base_link"),
        mode: match r.mode {
            Mode::Rolling => LocomotionMode::ROLLING,
            Mode::Preparing(_) => LocomotionMode::PREPARING,
            Mode::Walking(_) => LocomotionMode::WALKING,
            Mode::Stopped(_) => LocomotionMode::STOPPED,
        },
        gait: gait_code(r.mode.gait()),
        reason: r.reason.clone(),
        e_rw_j: r.e_rw_j,
        e_rr_j: r.e_rr_j,
        // 0 where no threshold applies (no step known, rear-body gait not applicable); the
        // reason says so in words.
        t_wb_j: r.t_wb_j.unwrap_or(0.0),
        t_rb_j: r.t_rb_j.unwrap_or(0.0),
        step_height_m: r.step_height_m,
    }
}

async fn transition() -> Result<(), RosError> {
    let d = |name: &str, what: &str| ParamDecl::double(name, what).range(0.0, 1e6);
    let mut node = RosNode::start(NodeSpec {
        name: "cricket_transition",
        default_param_files: &["transition.yaml"],
        params: vec![
            ParamDecl::bool("transition.enabled", "switch to walking when the energy rule says so"),
            d("transition.rolling_speed_m_per_s", "track speed while rolling [m/s]"),
            d("transition.preparation_speed_m_per_s", "backing-up speed [m/s]"),
            d("transition.preparation_distance_m", "distance backed up before walking [m]"),
            d("transition.preparation_timeout_s", "backing-up time limit [s]"),
            d("transition.preparation_settle_s", "standing still before the gait starts [s]"),
            d("transition.gait_start_timeout_s", "time for the gait node to start [s]"),
            d("transition.stall_distance_m", "progress that is not a stall [m]"),
            d("transition.stall_time_s", "time without progress that is a stall [s]"),
            ParamDecl::string("transition.confirmation.kind", "confirmation window: off, time or distance"),
            d("transition.confirmation.duration_s", "time confirmation window [s]"),
            d("transition.confirmation.distance_m", "distance confirmation window [m]"),
            ParamDecl::double("cmd_keepalive_s", "repeat the track command after this wall time without one [s]")
                .range(1e-3, 60.0),
            ParamDecl::string("thresholds_file", "threshold table (empty: params/thresholds.yaml)")
                .default(ParamValue::String(String::new())),
        ],
    })?;
    let params = TransitionParams::from_params(node.params().set()).map_err(|e| RosError::Param(e.to_string()))?;
    let file = node.params().string("thresholds_file")?;
    let table = if file.is_empty() {
        ThresholdTable::load_default()
    } else {
        ThresholdTable::from_file(std::path::Path::new(&file), &node.fqn())
    }
    .map_err(|e| RosError::Param(e.to_string()))?;
    let (lo, hi) = table.range_m();
    let mut machine = TransitionMachine::new(params, table, node.clock().now().as_secs());

    let energy = node.subscription::<EnergyState>("energy_state", qos::reliable())?;
    let step = node.subscription::<StepDescription>("step_description", qos::latched())?;
    let events = node.subscription::<NegotiationEvent>("negotiation_events", qos::reliable())?;
    let gait_status = node.subscription::<GaitStatus>("gait_status", qos::reliable())?;
    let odom = node.subscription::<Odometry>("odom", qos::reliable())?;
    let mode_pub = node.publisher::<LocomotionMode>("locomotion_mode", qos::latched())?;
    let cmd = node.publisher::<Twist>("cmd_vel", qos::reliable())?;
    let gait_cmd = node.publisher::<GaitCommand>("gait_command", qos::reliable())?;
    let log = node.log().clone();
    log.info(&format!(
        "thresholds for steps of {lo} m to {hi} m; switching {}",
        if machine.params().enabled { "on" } else { "off (rolling only)" }
    ));
    mode_pub.publish(mode_msg(&node, &machine.history()[0]));

    let send_speed = |m: &TransitionMachine| {
        if let Some(v) = m.track_speed_m_per_s() {
            let mut t = Twist::default();
            t.linear.x = v;
            cmd.publish(t);
        }
    };
    send_speed(&machine);
    let keepalive = std::time::Duration::from_secs_f64(node.params().double("cmd_keepalive_s")?);
    let mut last_cmd = std::time::Instant::now();
    loop {
        let input = tokio::select! {
            _ = node.shutdown_requested() => break,
            _ = tokio::time::sleep_until((last_cmd + keepalive).into()) => {
                send_speed(&machine);
                last_cmd = std::time::Instant::now();
                continue;
            }
            e = energy.recv() => Input::Energy(EnergySample {
                whole_open: e.whole_window_open,
                e_rw_j: e.whole_energy_j,
                rear_open: e.rear_window_open,
                e_rr_j: e.rear_energy_j,
            }),
            s = step.recv() => Input::Step { height_m: s.height_m, riser_x_m: s.riser_x_m },
            e = events.recv() => match e.event {
                NegotiationEvent::FRONT_REACHED => Input::Event(Ev::FrontReached),
                NegotiationEvent::REAR_REACHED => Input::Event(Ev::RearReached),
                NegotiationEvent::FINISHED => Input::Event(Ev::Finished),
                NegotiationEvent::RESET => Input::Event(Ev::Reset),
                other => {
                    log.warn(&format!("ignored a negotiation event with unknown code {other}"));
                    continue;
                }
            },
            g = gait_status.recv() => {
                let gait = match g.gait {
                    LocomotionMode::GAIT_WHOLE_BODY => Some(Gait::WholeBody),
                    LocomotionMode::GAIT_REAR_BODY => Some(Gait::RearBody),
                    _ => None,
                };
                let state = match g.state {
                    GaitStatus::STATE_RUNNING => GaitState::Running { progress: g.progress },
                    GaitStatus::STATE_DONE => GaitState::Done,
                    GaitStatus::STATE_FAILED => GaitState::Failed { progress: g.progress, message: g.message.clone() },
                    _ => GaitState::Idle,
                };
                Input::Gait { gait, state }
            }
            o = odom.recv() => Input::Odometry { x_m: o.pose.pose.position.x },
        };
        let is_odom = matches!(input, Input::Odometry { .. });
        let out = machine.handle(node.clock().now().as_secs(), input);
        if let Some(r) = &out.report {
            log.info(&format!("{} at {:.3} s: {}", r.mode.name(), r.t_s, r.reason));
            mode_pub.publish(mode_msg(&node, r));
        }
        if let Some(req) = out.start_gait {
            gait_cmd.publish(GaitCommand {
                header: node.header("base_link"),
                command: GaitCommand::START,
                gait: gait_code(Some(req.gait)),
                step_height_m: req.step_height_m,
                step_distance_m: req.step_distance_m,
            });
        }
        if is_odom || out.report.is_some() {
            send_speed(&machine);
            last_cmd = std::time::Instant::now();
        }
    }
    // Leave the robot still.
    let mut t = Twist::default();
    t.linear.x = 0.0;
    cmd.publish(t);
    Ok(())
}
