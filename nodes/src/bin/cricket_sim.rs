//! Sim node (issue 5): Cricket in rapier (`cricket_nodes::sim`, ROS-free) on topics.
//!
//! Topics (relative names, remappable with `-r`):
//! - out `/clock` (rosgraph_msgs/msg/Clock): the sim time, every control period;
//! - out `joint_states` (sensor_msgs/msg/JointState): position, velocity, effort of every leg
//!   joint and track (track position = sprocket angle, effort = motor torque);
//! - out `motor_states` (cricket_msgs/msg/MotorStates): voltage, current, torque, speed of
//!   every motor, the operating point the physics applied, and the count of events sent;
//! - out `odom` (nav_msgs/msg/Odometry): the body (root link) pose and twist in `odom`;
//! - out `step_description` (cricket_msgs/msg/StepDescription, latched);
//! - out `robot_description` (std_msgs/msg/String, latched): the URDF text;
//! - out `/tf_static` (latched) and `/tf` (tf2_msgs/msg/TFMessage): the frame tree, with the
//!   `joint_states` stamp, at most `robot_state.tf_publish_frequency_hz` on sim time
//!   (`cricket_nodes::ros::robot_state`);
//! - out `world_markers` (visualization_msgs/msg/MarkerArray, latched): the step as a box;
//! - out `negotiation_events` (cricket_msgs/msg/NegotiationEvent): FRONT_REACHED,
//!   REAR_REACHED, FINISHED (whole robot on top);
//! - in  `cmd_vel` (geometry_msgs/msg/Twist): `linear.x` = belt speed of all tracks [m/s];
//! - in  `joint_targets` (trajectory_msgs/msg/JointTrajectory): `joint_names` and the first
//!   point's positions [rad] with velocities and accelerations as feed-forward (missing
//!   velocity/acceleration arrays mean 0).
//!
//! Modes: real time at `real_time_rate` (default 1.0), commands applied as they arrive; or
//! `lockstep:=true`, the sim's part of the lockstep protocol (`locomotion::lockstep`): it
//! waits for the peers of `lockstep_peers` (`"topic=N"`: that publisher has N matched
//! subscriptions, or that subscription N matched publishers) and `lockstep_settle_s`,
//! publishes each period's events first and /clock last, and steps only on the `cmd_vel`
//! answering the period (joint targets are applied when they arrive, with a warning when
//! they are stamped for a period already stepped; every command still queued is taken
//! before stepping), or after `lockstep_wait_s` of wall time with a warning
//! (the watchdog, on sim time, then stops the tracks). With `lockstep_pipelined:=true` the
//! answer to t_k drives the period after, so stepping and the DDS round trip overlap (a
//! one-period actuation delay the gait node compensates). The first period runs on the
//! initial commands (tracks still, joints home).
//!
//! Parameters: every `sim.*` of `params/sim.yaml`, `motor.*` of `params/motors.yaml` and
//! `robot.track_height_m` of `params/robot.yaml`, overridable with `-p`, plus `lockstep`,
//! `real_time_rate`, `lockstep_wait_s`, `lockstep_peers`, `lockstep_peers_timeout_s`,
//! `lockstep_settle_s`, `lockstep_pipelined`, `urdf_path` (empty: `urdf/cricket.urdf`).
use std::time::{Duration, Instant};

use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::cricket::{MotorStates, NegotiationEvent as EventMsg, StepDescription};
use cricket_msgs::geometry_msgs::{Point, Pose, PoseWithCovariance, Quaternion, Twist, TwistWithCovariance, Vector3};
use cricket_msgs::nav_msgs::Odometry;
use cricket_msgs::rosgraph_msgs::Clock;
use cricket_msgs::sensor_msgs::JointState;
use cricket_msgs::std_msgs::{Header, StringMsg};
use cricket_msgs::tf2_msgs::TFMessage;
use cricket_msgs::trajectory_msgs::JointTrajectory;
use cricket_msgs::visualization_msgs::MarkerArray;
use cricket_nodes::ros::codes::WireCode;
use cricket_nodes::ros::robot_state::{RobotState, Throttle, isometry, step_markers};
use cricket_nodes::ros::{self, NodeSpec, ParamDecl, ParamType, RosError, RosNode, qos};
use cricket_nodes::sim::events::detected;
use cricket_nodes::sim::load::{default_param_sets, default_urdf_path, spec_from};
use cricket_nodes::sim::watchdog::WatchdogChange;
use cricket_nodes::sim::{JointTarget, SimNotice, World};
use locomotion::params::{ParamSet, ParamValue};

fn main() -> std::process::ExitCode {
    ros::run(sim_node)
}

/// Declarations for every parameter of the sim's files, typed and defaulted from them.
fn declarations() -> Result<Vec<ParamDecl>, RosError> {
    let (sim, motors, robot) = default_param_sets().map_err(|e| RosError::Param(e.to_string()))?;
    let mut decls = vec![
        ParamDecl::bool("lockstep", "advance only when the controllers answered").default(ParamValue::Bool(false)),
        ParamDecl::double("real_time_rate", "sim seconds per wall second in real-time mode")
            .range(1e-3, 1e3)
            .default(ParamValue::Double(1.0)),
        ParamDecl::double("lockstep_wait_s", "wall time a lockstep period waits for an answer [s]")
            .range(1e-3, 3600.0)
            .default(ParamValue::Double(2.0)),
        ParamDecl::string("urdf_path", "robot description (empty: urdf/cricket.urdf)").default(ParamValue::String(String::new())),
        ParamDecl::string_array("lockstep_peers", "lockstep: `topic=N` matches to wait for before the first period")
            .default(ParamValue::StringArray(vec![])),
        ParamDecl::double("lockstep_peers_timeout_s", "lockstep: wall time to wait for the peers [s]")
            .range(0.0, 3600.0)
            .default(ParamValue::Double(30.0)),
        ParamDecl::bool("lockstep_pipelined", "lockstep: a period runs on the answer to the state before it")
            .default(ParamValue::Bool(false)),
        ParamDecl::double("lockstep_settle_s", "lockstep: wall time after the peers matched, before the first state [s]")
            .range(0.0, 60.0)
            .default(ParamValue::Double(0.3)),
    ];
    for set in [&sim, &motors, &robot] {
        for (name, v) in set.iter() {
            if decls.iter().any(|d| &d.name == name) || name == "use_sim_time" {
                continue;
            }
            let ty = match v {
                ParamValue::Bool(_) => ParamType::Bool,
                ParamValue::Integer(_) => ParamType::Integer,
                ParamValue::Double(_) => ParamType::Double,
                ParamValue::String(_) => ParamType::String,
                ParamValue::BoolArray(_) => ParamType::BoolArray,
                ParamValue::IntegerArray(_) => ParamType::IntegerArray,
                ParamValue::DoubleArray(_) => ParamType::DoubleArray,
                ParamValue::StringArray(_) => ParamType::StringArray,
            };
            decls.push(ParamDecl::new(name, ty, "see params/*.yaml").default(v.clone()));
        }
    }
    Ok(decls)
}

fn stamp(t: f64) -> Time {
    Time::from_secs(t).unwrap_or_default()
}

/// Apply one joint-target message; bad entries are refused with a warning each.
fn apply_targets(w: &mut World, m: &JointTrajectory) -> Vec<String> {
    let mut warnings = vec![];
    let Some(p) = m.points.first() else {
        return vec!["joint_targets without a point: ignored".into()];
    };
    if p.positions.len() != m.joint_names.len() {
        return vec![format!("joint_targets: {} names but {} positions: ignored", m.joint_names.len(), p.positions.len())];
    }
    for (i, name) in m.joint_names.iter().enumerate() {
        let t = JointTarget {
            position: p.positions[i],
            velocity: p.velocities.get(i).copied().unwrap_or(0.0),
            acceleration: p.accelerations.get(i).copied().unwrap_or(0.0),
        };
        if let Err(e) = w.set_joint_target(name, t) {
            warnings.push(e.to_string());
        }
    }
    warnings
}

async fn sim_node() -> Result<(), RosError> {
    let mut node = RosNode::start(NodeSpec {
        name: "cricket_sim",
        default_param_files: &["sim.yaml", "motors.yaml", "robot.yaml"],
        params: declarations()?,
    })?;
    let p = node.params();
    let lockstep = p.bool("lockstep")?;
    let rate = p.double("real_time_rate")?;
    let wait = Duration::from_secs_f64(p.double("lockstep_wait_s")?);
    let pipelined = lockstep && p.bool("lockstep_pipelined")?;
    let urdf = p.string("urdf_path")?;
    let urdf = if urdf.is_empty() { default_urdf_path() } else { urdf.into() };
    let given: ParamSet = p.set().clone();
    let spec = spec_from(&urdf, &given, &given, &given).map_err(|e| RosError::Param(e.to_string()))?;
    let mut world = World::new(&spec).map_err(|e| RosError::Param(e.to_string()))?;
    let mut tf_rate = Throttle::new(p.double("robot_state.tf_publish_frequency_hz")?)
        .map_err(|e| RosError::Param(format!("robot_state.tf_publish_frequency_hz: {e}")))?;
    let js_names: Vec<String> = world.joint_states().into_iter().map(|j| j.name).collect();
    let mut robot =
        RobotState::new(&spec.urdf, &js_names).map_err(|e| RosError::Param(format!("robot_description {}: {e}", spec.urdf_source)))?;

    let clock_pub = node.publisher::<Clock>("/clock", qos::clock_publisher())?;
    let js_pub = node.publisher::<JointState>("joint_states", qos::reliable())?;
    let ms_pub = node.publisher::<MotorStates>("motor_states", qos::reliable())?;
    let odom_pub = node.publisher::<Odometry>("odom", qos::reliable())?;
    let step_pub = node.publisher::<StepDescription>("step_description", qos::latched())?;
    let ev_pub = node.publisher::<EventMsg>("negotiation_events", qos::reliable())?;
    let desc_pub = node.publisher::<StringMsg>("robot_description", qos::latched())?;
    let tf_static_pub = node.publisher::<TFMessage>("/tf_static", qos::latched())?;
    let tf_pub = node.publisher::<TFMessage>("/tf", qos::tf())?;
    let markers_pub = node.publisher::<MarkerArray>("world_markers", qos::latched())?;
    let cmd_sub = node.subscription::<Twist>("cmd_vel", qos::reliable())?;
    let tgt_sub = node.subscription::<JointTrajectory>("joint_targets", qos::reliable())?;
    let log = node.log().clone();

    let dt = spec.sim.time_step_s;
    let per_period = ((spec.sim.control_period_s / dt).round() as u64).max(1);
    let (riser_x, height, depth) = world.step_geometry();
    step_pub.publish(StepDescription {
        header: Header::new(stamp(0.0), "odom"),
        height_m: height,
        riser_x_m: riser_x,
        depth_m: depth,
        width_m: spec.sim.step.width_m,
    });
    desc_pub.publish(robot.description());
    tf_static_pub.publish(robot.tf_static(stamp(0.0)));
    markers_pub.publish(step_markers(stamp(0.0), riser_x, height, depth, spec.sim.step.width_m));
    log.info(&format!(
        "{} mode, step {height:.3} m at x = {riser_x:.3} m, {per_period} steps of {dt} s per control period",
        if lockstep { "lockstep".to_string() } else { format!("real-time (rate {rate})") }
    ));

    if lockstep {
        let peers = node.params().string_array("lockstep_peers")?;
        let timeout = Duration::from_secs_f64(node.params().double("lockstep_peers_timeout_s")?);
        let settle = Duration::from_secs_f64(node.params().double("lockstep_settle_s")?);
        let mut wanted = vec![];
        for p in &peers {
            let bad = || RosError::Param(format!("lockstep_peers entry `{p}` is not `topic=N`"));
            let (topic, n) = p.split_once('=').ok_or_else(bad)?;
            let n: usize = n.trim().parse().map_err(|_| bad())?;
            wanted.push((topic.trim().to_string(), n));
        }
        let matched = |topic: &str| -> Option<usize> {
            let t = topic.trim_start_matches('/');
            Some(match t {
                "clock" => clock_pub.matched(&node),
                "joint_states" => js_pub.matched(&node),
                "motor_states" => ms_pub.matched(&node),
                "odom" => odom_pub.matched(&node),
                "step_description" => step_pub.matched(&node),
                "negotiation_events" => ev_pub.matched(&node),
                "tf" => tf_pub.matched(&node),
                "robot_description" => desc_pub.matched(&node),
                "cmd_vel" => cmd_sub.matched(&node),
                "joint_targets" => tgt_sub.matched(&node),
                _ => return None,
            })
        };
        for (t, _) in &wanted {
            if matched(t).is_none() {
                return Err(RosError::Param(format!("lockstep_peers: `{t}` is not a topic of the sim")));
            }
        }
        let t0 = Instant::now();
        loop {
            let missing: Vec<String> = wanted
                .iter()
                .filter_map(|(t, n)| {
                    let m = matched(t).unwrap_or(0);
                    (m < *n).then(|| format!("{t} {m}/{n}"))
                })
                .collect();
            if missing.is_empty() {
                break;
            }
            if t0.elapsed() >= timeout {
                log.warn(&format!("lockstep peers not all matched after {timeout:?} ({}); starting anyway", missing.join(", ")));
                break;
            }
            tokio::select! {
                _ = node.shutdown_requested() => return Ok(()),
                _ = tokio::time::sleep(Duration::from_millis(10)) => {}
            }
        }
        tokio::select! {
            _ = node.shutdown_requested() => return Ok(()),
            _ = tokio::time::sleep(settle) => {}
        }
    }

    let wall0 = Instant::now();
    // Where the wall time of the run goes (logged at the end): publishing a period's state,
    // waiting for its answer, stepping the world [s]; periods.
    let (mut t_pub, mut t_wait, mut t_step, mut periods) = (0.0f64, 0.0f64, 0.0f64, 0u64);
    let report = |t_pub: f64, t_wait: f64, t_step: f64, periods: u64| {
        if periods > 0 {
            let per = |x: f64| 1e3 * x / periods as f64;
            log.info(&format!(
                "{periods} periods in {:.2} s wall: publishing {:.3} ms, waiting for the answer {:.3} ms, stepping {:.3} ms per period",
                wall0.elapsed().as_secs_f64(),
                per(t_pub),
                per(t_wait),
                per(t_step)
            ));
        }
    };
    // Events sent so far, told with every motor state (lockstep readers wait for them).
    let mut events_published = 0u32;
    loop {
        // Checked every period too: a real-time sim running behind its rate never waits
        // below, so it would not see SIGINT/SIGTERM there.
        if node.is_shutting_down() {
            report(t_pub, t_wait, t_step, periods);
            return Ok(());
        }
        let p0 = Instant::now();
        // Publish the state of this period boundary: events first (the energy monitor
        // applies them before the motor state of the same period), /clock last.
        let t = world.time_s();
        let header = Header::new(stamp(t), "odom");
        for n in world.drain_notices() {
            match n {
                SimNotice::Negotiation { event, time_s } => {
                    log.info(&format!("{} at {time_s:.3} s", detected(event)));
                    ev_pub.publish(EventMsg {
                        header: Header::new(stamp(time_s), "odom"),
                        event: event.code(),
                        detail: detected(event).into(),
                    });
                    events_published += 1;
                }
                SimNotice::Watchdog(WatchdogChange::Tripped { silent_s }) => {
                    log.warn(&format!("no command for {silent_s:.2} s: tracks stopped, joints holding"))
                }
                SimNotice::Watchdog(WatchdogChange::Resumed) => log.info("commands resumed"),
                SimNotice::BadCommand(m) | SimNotice::Clamped(m) => log.warn(&m),
            }
        }
        let js = world.joint_states();
        let js_msg = JointState {
            header: header.clone(),
            name: js.iter().map(|j| j.name.clone()).collect(),
            position: js.iter().map(|j| j.position).collect(),
            velocity: js.iter().map(|j| j.velocity).collect(),
            effort: js.iter().map(|j| j.effort).collect(),
        };
        let b = world.body_state();
        // /tf from the same positions, published after the joint state it belongs to.
        let tf = tf_rate.due(t).then(|| robot.tf(header.stamp.clone(), &js_msg.position, &isometry(b.position, b.orientation)).cloned());
        js_pub.publish(js_msg);
        match tf {
            Some(Ok(tf)) => tf_pub.publish(tf),
            Some(Err(e)) => {
                log.warn_throttled("tf", Duration::from_secs(5), &format!("no /tf: {e}"));
            }
            None => {}
        }
        let ms = world.motor_states();
        ms_pub.publish(MotorStates {
            header: header.clone(),
            name: ms.iter().map(|m| m.name.clone()).collect(),
            voltage: ms.iter().map(|m| m.voltage).collect(),
            current: ms.iter().map(|m| m.current).collect(),
            torque: ms.iter().map(|m| m.torque).collect(),
            speed: ms.iter().map(|m| m.speed).collect(),
            events_published,
        });
        odom_pub.publish(Odometry {
            header: header.clone(),
            child_frame_id: "base_link".into(),
            pose: PoseWithCovariance {
                pose: Pose {
                    position: Point { x: b.position[0], y: b.position[1], z: b.position[2] },
                    orientation: Quaternion { x: b.orientation[0], y: b.orientation[1], z: b.orientation[2], w: b.orientation[3] },
                },
                ..Default::default()
            },
            twist: TwistWithCovariance {
                twist: Twist {
                    linear: Vector3 { x: b.linear_velocity[0], y: b.linear_velocity[1], z: b.linear_velocity[2] },
                    angular: Vector3 { x: b.angular_velocity[0], y: b.angular_velocity[1], z: b.angular_velocity[2] },
                },
                ..Default::default()
            },
        });
        clock_pub.publish(Clock { clock: stamp(t) });

        let mut p1 = Instant::now();
        t_pub += (p1 - p0).as_secs_f64();
        if pipelined {
            // The period [t, t + T] runs on the answer to the state of t - T, while the
            // controllers answer the state just published.
            for _ in 0..per_period {
                world.step();
            }
            let p = Instant::now();
            t_step += (p - p1).as_secs_f64();
            p1 = p;
        }
        // Wait for the controllers (lockstep) or for the wall clock (real time).
        let mut answered = false;
        // In lockstep the gait node answers the state of t with targets stamped t, before the
        // transition node's cmd_vel that closes the period; older targets come from a period
        // already stepped (a message on another topic overtook them), so the run does not repeat.
        let warn_if_late = |m: &JointTrajectory| {
            let s = m.header.stamp.as_secs();
            if lockstep && s < t - 0.5 * spec.sim.control_period_s {
                log.warn_throttled(
                    "late targets",
                    Duration::from_secs(5),
                    &format!(
                        "lockstep: joint targets for {s:.3} s came in the period of {t:.3} s and act late; this run is not reproducible"
                    ),
                );
            }
        };
        let deadline =
            if lockstep { Instant::now() + wait } else { wall0 + Duration::from_secs_f64((t + spec.sim.control_period_s) / rate) };
        if !lockstep && Instant::now() > deadline + Duration::from_secs_f64(spec.sim.control_period_s / rate) {
            log.warn_throttled(
                "behind",
                Duration::from_secs(5),
                &format!("more than a control period behind real_time_rate {rate}: running as fast as the machine allows"),
            );
        }
        loop {
            let remaining = deadline.saturating_duration_since(Instant::now());
            if (lockstep && answered) || (!lockstep && remaining.is_zero()) {
                break;
            }
            if lockstep && remaining.is_zero() {
                log.warn_throttled("lockstep", Duration::from_secs(5), "no controller answered within lockstep_wait_s; advancing");
                break;
            }
            tokio::select! {
                biased;
                _ = node.shutdown_requested() => {
                    report(t_pub, t_wait, t_step, periods);
                    return Ok(());
                }
                // Joint targets first: a period's targets are sent before its cmd_vel.
                m = tgt_sub.recv() => {
                    // In lockstep only a cmd_vel closes the period.
                    answered |= !lockstep;
                    warn_if_late(&m);
                    for w in apply_targets(&mut world, &m) {
                        log.warn(&w);
                    }
                }
                c = cmd_sub.recv() => {
                    answered = true;
                    if let Err(e) = world.set_belt_speed_all(c.linear.x) {
                        log.warn(&e.to_string());
                    }
                }
                _ = tokio::time::sleep(remaining) => {}
            }
        }
        // In lockstep, take every command already queued too, so the inputs of a period
        // do not depend on arrival timing within it.
        if lockstep {
            while let Some(m) = tgt_sub.try_recv() {
                warn_if_late(&m);
                for w in apply_targets(&mut world, &m) {
                    log.warn(&w);
                }
            }
            while let Some(c) = cmd_sub.try_recv() {
                if let Err(e) = world.set_belt_speed_all(c.linear.x) {
                    log.warn(&e.to_string());
                }
            }
        }
        let p2 = Instant::now();
        t_wait += (p2 - p1).as_secs_f64();
        if !pipelined {
            for _ in 0..per_period {
                world.step();
            }
            t_step += p2.elapsed().as_secs_f64();
        }
        periods += 1;
    }
}
