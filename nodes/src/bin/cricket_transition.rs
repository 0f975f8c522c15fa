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
//! - in  `motor_states` (cricket_msgs/msg/MotorStates, reliable), in lockstep only: how many
//!   negotiation events the sim sent up to each period;
//! - out `locomotion_mode` (cricket_msgs/msg/LocomotionMode, latched): on every switch,
//!   with the trigger and stop kind as codes, the reason in words and the numbers behind it;
//! - out `cmd_vel` (geometry_msgs/msg/Twist, reliable): `linear.x` the track (belt) speed
//!   [m/s] while rolling, preparing or stopped (0), sent on every odometry message (one
//!   answer per control period, for the sim's lockstep), on every switch, and again after
//!   `cmd_keepalive_s` of wall time without one; nothing while walking (the gait node
//!   drives the tracks then);
//! - out `gait_command` (cricket_msgs/msg/GaitCommand, reliable): START one gait cycle.
//!
//! Lockstep (`lockstep:=true`): the node closes every control period of the sim by the
//! lockstep protocol (`locomotion::lockstep`, whose `Scheduler` holds its inputs): each
//! odometry message gets exactly one `cmd_vel` (0 while walking) once the period's events,
//! the energy state of the period before and, while the gait walks, its status of the
//! period are in, or after
//! `lockstep_input_wait_s` of wall time with a warning. The keepalive is off in lockstep.
//!
//! Parameters: `params/transition.yaml` (section `transition`), `thresholds_source` (`table`:
//! `thresholds_file`, empty for `params/thresholds.yaml`; `predicted`: the gait's energy
//! predicted from the model when the step is known, `locomotion::gait::predict`, on terrain of
//! `prediction_friction` [floor, step], empty for `params/sim.yaml`'s), `lockstep`,
//! `lockstep_input_wait_s`. The logic is
//! `locomotion::transition`; this file only wires it.
use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::cricket::{
    EnergyState, GaitCommand, GaitStatus, LocomotionMode, MotorStates, NegotiationEvent as EventMsg, StepDescription,
};
use cricket_msgs::geometry_msgs::Twist;
use cricket_msgs::nav_msgs::Odometry;
use cricket_msgs::std_msgs::Header;
use cricket_nodes::ros::codes::{OptionalCode, WireCode};
use cricket_nodes::ros::{self, NodeSpec, ParamDecl, RosError, RosNode, qos};
use locomotion::gait::predict::PredictedThresholds;
use locomotion::lockstep::{InputWait, Scheduler};
use locomotion::negotiation::{Gait, NegotiationEvent};
use locomotion::params::ParamValue;
use locomotion::thresholds::{ThresholdSource, ThresholdTable};
use locomotion::transition::{EnergySample, GaitState, Input, ModeReport, StopKind, TransitionMachine, TransitionParams, Trigger};

fn main() -> std::process::ExitCode {
    ros::run(transition)
}

fn stamp(t_s: f64) -> Time {
    Time::from_secs(t_s).unwrap_or_default()
}

fn mode_msg(r: &ModeReport) -> LocomotionMode {
    LocomotionMode {
        header: Header::new(stamp(r.t_s), "base_link"),
        mode: r.mode.kind().code(),
        gait: Gait::code_of(r.mode.gait()),
        trigger: Trigger::code_of(r.trigger),
        stop_kind: StopKind::code_of(r.mode.stop_kind()),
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

/// The machine's input from a gait status, and whether it ends the gait; a gait code that
/// names no gait is refused (`Err(code)`).
fn gait_input(g: &GaitStatus) -> Result<(Input, bool), u8> {
    let gait = Gait::optional_from_code(g.gait)?;
    let state = match g.state {
        GaitStatus::STATE_RUNNING => GaitState::Running { progress: g.progress },
        GaitStatus::STATE_DONE => GaitState::Done,
        GaitStatus::STATE_FAILED => GaitState::Failed { progress: g.progress, message: g.message.clone() },
        _ => GaitState::Idle,
    };
    let terminal = matches!(state, GaitState::Done | GaitState::Failed { .. });
    Ok((Input::Gait { gait, state }, terminal))
}

fn energy_input(e: &EnergyState) -> Input {
    Input::Energy(EnergySample {
        whole_open: e.whole_window_open,
        e_rw_j: e.whole_energy_j,
        rear_open: e.rear_window_open,
        e_rr_j: e.rear_energy_j,
    })
}

fn event_input(e: &EventMsg) -> Result<Input, u8> {
    NegotiationEvent::from_code(e.event).map(Input::Event).ok_or(e.event)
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
            ParamDecl::double("cmd_keepalive_s", "repeat the track command after this wall time without one [s]").range(1e-3, 60.0),
            ParamDecl::string("thresholds_source", "where the thresholds come from: table or predicted"),
            ParamDecl::string("thresholds_file", "threshold table (empty: params/thresholds.yaml)")
                .default(ParamValue::String(String::new())),
            ParamDecl::double_array("prediction_friction", "predicted: floor and step friction [-] (empty: params/sim.yaml's)")
                .range(0.0, 1e6)
                .default(ParamValue::DoubleArray(vec![])),
            ParamDecl::bool("lockstep", "act on stamps as the lockstep sim's partner").default(ParamValue::Bool(false)),
            ParamDecl::double("lockstep_input_wait_s", "lockstep: wall time to wait for a period's inputs [s]").range(1e-3, 3600.0),
        ],
    })?;
    let lockstep = node.params().bool("lockstep")?;
    let input_wait = std::time::Duration::from_secs_f64(node.params().double("lockstep_input_wait_s")?);
    let params = TransitionParams::from_params(node.params().set()).map_err(|e| RosError::Param(e.to_string()))?;
    let file = node.params().string("thresholds_file")?;
    let source = match node.params().string("thresholds_source")?.as_str() {
        "table" if file.is_empty() => ThresholdTable::load_default().map(ThresholdSource::from),
        "table" => ThresholdTable::from_file(std::path::Path::new(&file), &node.fqn()).map(ThresholdSource::from),
        "predicted" => {
            let friction = node.params().double_array("prediction_friction")?;
            let predictor = match friction.as_slice() {
                [] => PredictedThresholds::load_default(),
                &[floor, step] => PredictedThresholds::load_default().and_then(|p| p.with_friction(floor, step)),
                other => return Err(RosError::Param(format!("prediction_friction {other:?}: give [floor, step] or nothing"))),
            };
            match predictor {
                Ok(p) => Ok(ThresholdSource::Predicted(Box::new(p))),
                Err(e) => return Err(RosError::Param(format!("thresholds_source predicted: {e}"))),
            }
        }
        other => return Err(RosError::Param(format!("thresholds_source `{other}`: must be `table` or `predicted`"))),
    }
    .map_err(|e| RosError::Param(e.to_string()))?;
    let describe = source.describe();
    let t_start = if lockstep { 0.0 } else { node.clock().now().as_secs() };
    let mut machine = TransitionMachine::new(params, source, t_start);

    let energy = node.subscription::<EnergyState>("energy_state", qos::reliable())?;
    let step = node.subscription::<StepDescription>("step_description", qos::latched())?;
    let events = node.subscription::<EventMsg>("negotiation_events", qos::reliable())?;
    let gait_status = node.subscription::<GaitStatus>("gait_status", qos::reliable())?;
    let odom = node.subscription::<Odometry>("odom", qos::reliable())?;
    let mode_pub = node.publisher::<LocomotionMode>("locomotion_mode", qos::latched())?;
    let cmd = node.publisher::<Twist>("cmd_vel", qos::reliable())?;
    let gait_cmd = node.publisher::<GaitCommand>("gait_command", qos::reliable())?;
    let log = node.log().clone();
    log.info(&format!(
        "{describe}; switching {}{}",
        if machine.params().enabled { "on" } else { "off (rolling only)" },
        if lockstep { "; lockstep" } else { "" }
    ));
    mode_pub.publish(mode_msg(&machine.history()[0]));

    let send_speed = |v: f64| {
        let mut t = Twist::default();
        t.linear.x = v;
        cmd.publish(t);
    };
    // Handle one input at `t_s`: publish the switch and the gait request it causes (stamped
    // `period_s`, the period it is decided in). Returns whether it switched and whether it
    // asked for a gait.
    let feed = |machine: &mut TransitionMachine, t_s: f64, period_s: f64, input: Input| -> (bool, bool) {
        let out = machine.handle(t_s, input);
        if let Some(r) = &out.report {
            log.info(&format!("{} at {:.3} s: {}", r.mode.name(), r.t_s, r.reason));
            mode_pub.publish(mode_msg(r));
        }
        let started = out.start_gait.is_some();
        if let Some(req) = out.start_gait {
            gait_cmd.publish(GaitCommand {
                header: Header::new(stamp(period_s), "base_link"),
                command: GaitCommand::START,
                gait: req.gait.code(),
                step_height_m: req.step_height_m,
                step_distance_m: req.step_distance_m,
            });
        }
        (out.report.is_some(), started)
    };

    if !lockstep {
        if let Some(v) = machine.track_speed_m_per_s() {
            send_speed(v);
        }
        let keepalive = std::time::Duration::from_secs_f64(node.params().double("cmd_keepalive_s")?);
        let mut last_cmd = std::time::Instant::now();
        loop {
            let input = tokio::select! {
                _ = node.shutdown_requested() => break,
                _ = tokio::time::sleep_until((last_cmd + keepalive).into()) => {
                    if let Some(v) = machine.track_speed_m_per_s() {
                        send_speed(v);
                    }
                    last_cmd = std::time::Instant::now();
                    continue;
                }
                e = energy.recv() => energy_input(&e),
                s = step.recv() => Input::Step { height_m: s.height_m, riser_x_m: s.riser_x_m },
                e = events.recv() => match event_input(&e) {
                    Ok(i) => i,
                    Err(other) => {
                        log.warn(&format!("ignored a negotiation event with unknown code {other}"));
                        continue;
                    }
                },
                g = gait_status.recv() => match gait_input(&g) {
                    Ok((i, _)) => i,
                    Err(other) => {
                        log.warn(&format!("ignored a gait status with unknown gait code {other}"));
                        continue;
                    }
                },
                o = odom.recv() => Input::Odometry { x_m: o.pose.pose.position.x },
            };
            let is_odom = matches!(input, Input::Odometry { .. });
            let now = node.clock().now().as_secs();
            let (switched, _) = feed(&mut machine, now, now, input);
            if is_odom || switched {
                if let Some(v) = machine.track_speed_m_per_s() {
                    send_speed(v);
                }
                last_cmd = std::time::Instant::now();
            }
        }
    } else {
        // The period's events are waited for by the count its motor state carries; matching
        // their writer first keeps one sent before the match from waiting for a resend.
        let motors = node.subscription::<MotorStates>("motor_states", qos::reliable())?;
        if !events.wait_for_publisher(&node).await {
            return Ok(());
        }
        let mut inputs = Scheduler::new();
        let mut wait = InputWait::new(input_wait);
        loop {
            let deadline = wait.deadline();
            tokio::select! {
                biased;
                _ = node.shutdown_requested() => break,
                s = step.recv() => inputs.step(Input::Step { height_m: s.height_m, riser_x_m: s.riser_x_m }),
                e = events.recv() => match event_input(&e) {
                    Ok(i) => inputs.event(e.header.stamp.as_secs(), i),
                    Err(other) => {
                        inputs.event_refused();
                        log.warn(&format!("ignored a negotiation event with unknown code {other}"));
                    }
                },
                g = gait_status.recv() => match gait_input(&g) {
                    Ok((i, terminal)) => inputs.gait(g.header.stamp.as_secs(), i, terminal),
                    Err(other) => log.warn(&format!("ignored a gait status with unknown gait code {other}")),
                },
                e = energy.recv() => inputs.energy(e.header.stamp.as_secs(), energy_input(&e)),
                m = motors.recv() => inputs.events_published(m.header.stamp.as_secs(), m.events_published),
                o = odom.recv() => inputs.odometry(o.header.stamp.as_secs(), o.pose.pose.position.x),
                _ = tokio::time::sleep_until(deadline.unwrap_or_else(std::time::Instant::now).into()), if deadline.is_some() => {}
            }
            while inputs.has_period() {
                if !inputs.ready() {
                    if !wait.expired() {
                        break;
                    }
                    log.warn(&format!(
                        "lockstep: {} did not come within {input_wait:?}; going on (this run is not reproducible)",
                        inputs.missing().join(", ")
                    ));
                }
                wait.reset();
                inputs.close_period(|t, t_k, input| feed(&mut machine, t, t_k, input).1);
                // Close the period: the track speed, 0 while walking.
                send_speed(machine.track_speed_m_per_s().unwrap_or(0.0));
            }
        }
    }
    // Leave the robot still.
    send_speed(0.0);
    Ok(())
}
