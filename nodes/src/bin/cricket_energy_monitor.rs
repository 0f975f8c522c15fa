//! Energy-monitor node (thesis 3.3.2, 9.1-9.2): integrates the energy every motor draws,
//! from measured voltage and current (eq. 6.2/6.3), and the two windows the transition
//! rule compares with its thresholds: E_Rw from the front legs reaching the step, E_Rr
//! from the rear legs reaching it, both until the negotiation is finished.
//!
//! Topics (relative names, remappable with `-r`):
//! - in  `motor_states` (cricket_msgs/msg/MotorStates, reliable keep last 200);
//! - in  `negotiation_events` (cricket_msgs/msg/NegotiationEvent, reliable keep last 10);
//! - out `energy_state` (cricket_msgs/msg/EnergyState, reliable keep last
//!   `energy_state_depth`) at `publish_rate_hz` on the node's clock and on every event.
//!
//! Energy is integrated over the motor states' header stamps, whatever the node's clock;
//! with `use_sim_time` the periodic publishing and the stamps of the energy state follow
//! /clock (nothing periodic is published before the first /clock).
//!
//! With `lockstep:=true` the monitor takes its part in the lockstep protocol
//! (`locomotion::lockstep`): it answers every motor state with one energy state of that
//! stamp (`TRIGGER_EVENT` when an event was applied since the previous one). It applies
//! events and motor states in the order the sim sent them, which DDS keeps only within a
//! topic: each motor state counts the events sent up to it (`events_published`), so it waits
//! for those (after `lockstep_input_wait_s` of wall time it warns and goes on) and an event
//! waits for the motor state that counts it. It matches the events writer before the first.
//!
//! Parameters: `params/energy_monitor.yaml`, resistances from `params/motors.yaml`.
//! The logic is `locomotion::energy_monitor`; this file only wires it to topics.
use std::time::Duration;

use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::cricket::{EnergyState, MotorStates, NegotiationEvent as EventMsg};
use cricket_msgs::std_msgs::Header;
use cricket_nodes::ros::codes::WireCode;
use cricket_nodes::ros::{self, NodeSpec, ParamDecl, RosError, RosNode, qos};
use locomotion::energy_monitor::{EnergyMonitor, EventOutcome, MonitorConfig, MotorSample, Snapshot};
use locomotion::lockstep::{EventOrder, InputWait, Next};
use locomotion::negotiation::NegotiationEvent;
use ros2_client::qos::History;

fn main() -> std::process::ExitCode {
    ros::run(energy_monitor)
}

async fn energy_monitor() -> Result<(), RosError> {
    let mut node = RosNode::start(NodeSpec {
        name: "cricket_energy_monitor",
        default_param_files: &["motors.yaml", "energy_monitor.yaml"],
        params: vec![
            ParamDecl::double("publish_rate_hz", "energy state publish rate [Hz]").range(0.1, 10_000.0),
            ParamDecl::double("max_gap_s", "motor-sample gap reported [s]").range(1e-6, 3600.0),
            ParamDecl::double("event_lookback_s", "how late an event may be [s]").range(1e-3, 3600.0),
            ParamDecl::string("track_motor_match", "substring naming track motors"),
            ParamDecl::double("motor.leg.resistance_ohm", "leg motor armature resistance [ohm]").range(1e-6, 1e3),
            ParamDecl::double("motor.track.resistance_ohm", "track motor armature resistance [ohm]").range(1e-6, 1e3),
            ParamDecl::bool("lockstep", "answer every motor state with an energy state stamped with it")
                .default(locomotion::params::ParamValue::Bool(false)),
            ParamDecl::double("lockstep_input_wait_s", "lockstep: wall time to wait for the events a motor state counts [s]")
                .range(1e-3, 3600.0),
            // Default: rclpy's keep-last 10, for a node that is not given params/energy_monitor.yaml.
            ParamDecl::integer("energy_state_depth", "history depth of the energy_state publisher")
                .range(1.0, 100_000.0)
                .default(locomotion::params::ParamValue::Integer(10)),
        ],
    })?;
    let p = node.params();
    let rate_hz = p.double("publish_rate_hz")?;
    let cfg = MonitorConfig {
        resistance_rules: vec![(p.string("track_motor_match")?, p.double("motor.track.resistance_ohm")?)],
        default_resistance_ohm: p.double("motor.leg.resistance_ohm")?,
        max_gap_s: p.double("max_gap_s")?,
        event_lookback_s: p.double("event_lookback_s")?,
    };
    let mut monitor = EnergyMonitor::new(cfg).map_err(|e| RosError::Param(e.to_string()))?;

    let motor_qos = ros2_client::QosProfile { history: History::KeepLast { depth: 200 }, ..qos::reliable() };
    let motors = node.subscription::<MotorStates>("motor_states", motor_qos)?;
    let events = node.subscription::<EventMsg>("negotiation_events", qos::reliable())?;
    let lockstep = node.params().bool("lockstep")?;
    let depth = node.params().integer("energy_state_depth")? as usize;
    let out_qos = ros2_client::QosProfile { history: History::KeepLast { depth }, ..qos::reliable() };
    let out = node.publisher::<EnergyState>("energy_state", out_qos)?;
    let log = node.log().clone();
    log.info(&format!("integrating {} into {} at {rate_hz} Hz", motors.topic(), out.topic()));

    // Lockstep: match the events' writer before the first motor state is answered, so no
    // event sent before the match waits for the writer's resend.
    if lockstep && !events.wait_for_publisher(&node).await {
        return Ok(());
    }
    let input_wait = Duration::from_secs_f64(node.params().double("lockstep_input_wait_s")?);
    let mut timer = node.clock().timer(Duration::from_secs_f64(1.0 / rate_hz));
    let mut event_since_last = false;
    // Lockstep: events and motor states put back in the order the sim sent them.
    let mut held: EventOrder<EventMsg, MotorStates> = EventOrder::new();
    let mut wait = InputWait::new(input_wait);
    loop {
        let deadline = wait.deadline();
        tokio::select! {
            // Events before motor states: the sim publishes a period's events first.
            biased;
            _ = node.shutdown_requested() => break,
            e = events.recv() => {
                if lockstep {
                    held.event(e);
                } else {
                    apply_event(&mut monitor, &e, &log);
                    out.publish(energy_state(node.header(""), &monitor.snapshot(), EnergyState::TRIGGER_EVENT, &motors));
                }
            }
            m = motors.recv() => {
                if lockstep {
                    held.push(m.events_published, m);
                } else {
                    integrate(&mut monitor, &m, &log);
                }
            }
            _ = timer.tick(), if !lockstep => {
                out.publish(energy_state(node.header(""), &monitor.snapshot(), EnergyState::TRIGGER_PERIODIC, &motors));
            }
            _ = tokio::time::sleep_until(deadline.unwrap_or_else(std::time::Instant::now).into()), if deadline.is_some() => {}
        }
        loop {
            match held.pop() {
                Some(Next::Event(e)) => {
                    apply_event(&mut monitor, &e, &log);
                    event_since_last = true;
                }
                // Answered with the energy state of its stamp.
                Some(Next::Message(m)) => {
                    wait.reset();
                    integrate(&mut monitor, &m, &log);
                    let trigger = if event_since_last { EnergyState::TRIGGER_EVENT } else { EnergyState::TRIGGER_PERIODIC };
                    event_since_last = false;
                    out.publish(energy_state(m.header.clone(), &monitor.snapshot(), trigger, &motors));
                }
                None if held.waiting() => {
                    if !wait.expired() {
                        break;
                    }
                    log.warn(&format!(
                        "lockstep: the events counted by the motor state of {:.3} s did not come within {input_wait:?}; going on (this run is not reproducible)",
                        held.front().map_or(f64::NAN, |m| m.header.stamp.as_secs())
                    ));
                    held.give_up();
                }
                None => break,
            }
        }
    }
    Ok(())
}

/// Open or close the windows an event names; an unknown code or an event the monitor
/// cannot place is warned about and ignored.
fn apply_event(monitor: &mut EnergyMonitor, e: &EventMsg, log: &ros::Logger) {
    let Some(ev) = NegotiationEvent::from_code(e.event) else {
        log.warn(&format!("ignored a negotiation event with unknown code {}", e.event));
        return;
    };
    let t = e.header.stamp.as_secs();
    match monitor.event(ev, t) {
        EventOutcome::Ignored(why) => log.warn(&format!("{ev:?} at {t:.3} s ignored: {why}")),
        o => log.info(&format!("{ev:?} at {t:.3} s: {o:?}")),
    }
}

/// Integrate one motor state; a rejected one is counted by the monitor and warned about.
fn integrate(monitor: &mut EnergyMonitor, m: &MotorStates, log: &ros::Logger) {
    let sample = MotorSample {
        stamp_s: m.header.stamp.as_secs(),
        names: &m.name,
        voltage: &m.voltage,
        current: &m.current,
        torque: &m.torque,
        speed: &m.speed,
    };
    match monitor.add_sample(&sample) {
        Ok(a) => {
            if let Some(gap) = a.gap_s {
                log.warn(&format!("no motor state for {gap:.3} s before {:.3} s; integrated across the gap", sample.stamp_s));
            }
        }
        Err(why) => {
            log.warn_throttled("rejected", Duration::from_secs(2), &format!("dropped a motor state at {:.6} s: {why}", sample.stamp_s));
        }
    }
}

fn energy_state(header: Header, s: &Snapshot, trigger: u8, motors: &ros::Sub<MotorStates>) -> EnergyState {
    let t = |secs: f64| Time::from_secs(secs).unwrap_or_default();
    EnergyState {
        header: Header { frame_id: String::new(), ..header },
        trigger,
        negotiation: s.negotiation,
        whole_window_open: s.whole.open,
        whole_window_start: t(s.whole.start_s),
        whole_energy_j: s.whole.energy_j,
        rear_window_open: s.rear.open,
        rear_window_start: t(s.rear.start_s),
        rear_energy_j: s.rear.energy_j,
        total_energy_j: s.total_energy_j,
        power_w: s.power_w,
        motor_names: s.motors.iter().map(|(n, _)| n.clone()).collect(),
        motor_energy_j: s.motors.iter().map(|(_, e)| *e).collect(),
        last_sample: s.last_sample_s.map(t).unwrap_or_default(),
        dropped_messages: u32::try_from(s.dropped + motors.undecodable()).unwrap_or(u32::MAX),
    }
}
