//! Gait node (thesis chapter 8, issue 6): plans and walks one climbing-gait cycle when asked.
//!
//! Topics (relative names, remappable with `-r`):
//! - in  `gait_command` (cricket_msgs/msg/GaitCommand, reliable): START a gait (which, for
//!   which step) or ABORT;
//! - in  `joint_states` (sensor_msgs/msg/JointState, reliable): the measured joints; while a
//!   gait runs every message is answered with one `joint_targets` (lockstep-friendly);
//! - in  `odom` (nav_msgs/msg/Odometry, reliable): the body pose;
//! - in  `step_description` (cricket_msgs/msg/StepDescription, latched): the step;
//! - out `joint_targets` (trajectory_msgs/msg/JointTrajectory, reliable): the 16 leg joints'
//!   positions, rates and accelerations of the plan now;
//! - out `cmd_vel` (geometry_msgs/msg/Twist, reliable): belt speed 0 while walking (the
//!   tracks stand still in stance);
//! - out `gait_status` (cricket_msgs/msg/GaitStatus, reliable): gait, state, phase,
//!   move, progress, stability margin now (measured: joints + odometry) and smallest so far;
//! - out `support_markers` (visualization_msgs/msg/MarkerArray, reliable): while walking, the
//!   measured support polygon and the centre of gravity's projection in `odom`, green while
//!   the margin is positive (for RViz and Foxglove).
//!
//! On START the whole gait is planned from the measured state before anything moves
//! (`locomotion::gait`): a plan that cannot be made (step too high for the legs, no body
//! pose keeping the safety margin, bad start) is reported FAILED with the reason and the
//! robot does not move. A gait is walked as a `locomotion::gait::GaitRun`, by the rules
//! `cricket calibrate` follows too: at the start of phase 2's last rear pair of a
//! whole-body gait it holds and its rest is planned again from the measured state (the
//! robot slides a few mm on its tracks while walking); a rest that cannot be planned stops
//! the gait (FAILED), and so does a measured margin below zero.
//! Planning (seconds) runs beside the node's loop, so an ABORT (FAILED "aborted", the plan
//! is dropped), a new START or SIGTERM is heard while it plans.
//!
//! Lockstep (`lockstep:=true`): the gait node's part of the lockstep protocol
//! (`locomotion::lockstep`). A START stamped t is planned from the joint state and odometry
//! stamped t (it waits for them), and the gait's time is the joint states' stamps minus t.
//! Every later joint state (once the odometry of its stamp is in) is answered with its joint
//! targets, then the gait status, both of its stamp, up to DONE or FAILED; a refused plan
//! is answered with FAILED stamped t. The transition node closes the periods, so the gait
//! sends no `cmd_vel` in lockstep. With `lockstep_lookahead_s` L > 0 (a pipelined sim) the
//! targets answering the state of t are the plan at t + L (`GaitRun`).
//!
//! Parameters: `gait_params_file` (empty: `params/gait.yaml`), `urdf_path` (empty:
//! `urdf/cricket.urdf`), `lockstep` (default false), `lockstep_lookahead_s` (default 0).
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

use cricket_msgs::builtin_interfaces::{Duration as RosDuration, Time};
use cricket_msgs::cricket::{GaitCommand, GaitStatus, LocomotionMode, StepDescription};
use cricket_msgs::geometry_msgs::Twist;
use cricket_msgs::nav_msgs::Odometry;
use cricket_msgs::sensor_msgs::JointState;
use cricket_msgs::std_msgs::Header;
use cricket_msgs::trajectory_msgs::{JointTrajectory, JointTrajectoryPoint};
use cricket_msgs::visualization_msgs::MarkerArray;
use cricket_nodes::ros::codes::WireCode;
use cricket_nodes::ros::robot_state::support_markers;
use cricket_nodes::ros::{self, NodeSpec, ParamDecl, RosError, RosNode, qos};
use locomotion::gait::control::{self, Measured};
use locomotion::gait::run::{plan_rest, plan_start};
use locomotion::gait::{GaitError, GaitParams, GaitRobot, GaitRun, Plan, Step, Verdict};
use locomotion::lockstep::StateHistory;
use locomotion::negotiation::Gait;
use locomotion::params::ParamValue;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};

fn main() -> std::process::ExitCode {
    ros::run(gait_node)
}

struct Running {
    run: GaitRun,
    t0: f64,
}

/// A plan being made beside the node's loop.
struct Planning {
    job: tokio::task::JoinHandle<Result<Plan, String>>,
    req: PlanRequest,
}

/// What a plan being made is for.
struct PlanRequest {
    kind: Gait,
    /// The START's (or the re-plan point's) time [s] and stamp (lockstep: its header; real
    /// time: when it came).
    t_c: f64,
    stamp_c: Time,
    purpose: Purpose,
}

/// A new gait, or the rest of the running walk.
enum Purpose {
    /// A START's gait.
    Gait,
    /// The rest of the running walk, planned at its re-plan point; `from_s`: in lockstep
    /// the walk time it starts at (real time: None, it starts when it is planned).
    Rest { from_s: Option<f64> },
}

impl PlanRequest {
    fn is_rest(&self) -> bool {
        matches!(self.purpose, Purpose::Rest { .. })
    }
}

/// A walk that ended (done or failed) while its rest was being planned: drop that job, so
/// a later ABORT or START does not take it for a gait under way.
fn drop_rest(planning: &mut Option<Planning>) {
    if let Some(p) = planning.take_if(|p| p.req.is_rest()) {
        p.job.abort();
    }
}

/// Joint states and odometry kept for lockstep (a period's pair is looked up by stamp).
const HISTORY: usize = 64;

fn joints_of(js: &JointState) -> HashMap<String, f64> {
    js.name.iter().zip(&js.position).map(|(n, p)| (n.clone(), *p)).collect()
}

fn pose_of(o: &Odometry) -> Isometry3<f64> {
    let p = &o.pose.pose.position;
    let q = &o.pose.pose.orientation;
    Isometry3::from_parts(Translation3::new(p.x, p.y, p.z), UnitQuaternion::from_quaternion(Quaternion::new(q.w, q.x, q.y, q.z)))
}

async fn gait_node() -> Result<(), RosError> {
    let mut node = RosNode::start(NodeSpec {
        name: "cricket_gait",
        default_param_files: &[],
        params: vec![
            ParamDecl::string("gait_params_file", "gait parameter file (empty: params/gait.yaml)")
                .default(ParamValue::String(String::new())),
            ParamDecl::string("urdf_path", "robot URDF (empty: urdf/cricket.urdf)").default(ParamValue::String(String::new())),
            ParamDecl::bool("lockstep", "answer by stamps as the sim's lockstep partner").default(ParamValue::Bool(false)),
            ParamDecl::double("lockstep_lookahead_s", "lockstep: targets answering a state act this much later [s]")
                .range(0.0, 1.0)
                .default(ParamValue::Double(0.0)),
        ],
    })?;
    let lockstep = node.params().bool("lockstep")?;
    let lookahead = if lockstep { node.params().double("lockstep_lookahead_s")? } else { 0.0 };
    let file = node.params().string("gait_params_file")?;
    let params = if file.is_empty() {
        GaitParams::load_default()
    } else {
        locomotion::params::ParamSet::from_file(Path::new(&file), &node.fqn())
            .map_err(locomotion::gait::GaitError::Param)
            .and_then(|s| s.section::<GaitParams>("gait").map_err(locomotion::gait::GaitError::Param))
            .and_then(|p| p.validate().map(|_| p))
    }
    .map_err(|e| RosError::Param(e.to_string()))?;
    let urdf = node.params().string("urdf_path")?;
    let robot = if urdf.is_empty() { GaitRobot::load_default() } else { GaitRobot::from_urdf_file(Path::new(&urdf)) }
        .map_err(|e| RosError::Param(e.to_string()))?;
    let names = control::joint_names(&robot);
    let robot = Arc::new(robot);

    let commands = node.subscription::<GaitCommand>("gait_command", qos::reliable())?;
    let joints_sub = node.subscription::<JointState>("joint_states", qos::reliable())?;
    let odom_sub = node.subscription::<Odometry>("odom", qos::reliable())?;
    let step_sub = node.subscription::<StepDescription>("step_description", qos::latched())?;
    let targets_pub = node.publisher::<JointTrajectory>("joint_targets", qos::reliable())?;
    let cmd_pub = node.publisher::<Twist>("cmd_vel", qos::reliable())?;
    let status_pub = node.publisher::<GaitStatus>("gait_status", qos::reliable())?;
    let support_pub = node.publisher::<MarkerArray>("support_markers", qos::reliable())?;
    let log = node.log().clone();

    let mut joints: HashMap<String, f64> = HashMap::new();
    let mut body: Option<Isometry3<f64>> = None;
    // Lockstep: the last joint states and body poses by stamp.
    let mut history: StateHistory<JointState, Isometry3<f64>> = StateHistory::new(HISTORY);
    let mut pending_start: Option<GaitCommand> = None;
    let mut step_msg: Option<StepDescription> = None;
    let mut running: Option<(Running, Gait)> = None;
    let mut planning: Option<Planning> = None;
    // `at`: the phase and the move under way.
    let status = |stamp: Time, gait: u8, state: u8, at: (&str, &str), progress: f64, m: f64, min: f64, message: String| GaitStatus {
        header: Header::new(stamp, "base_link"),
        gait,
        state,
        phase: at.0.into(),
        r#move: at.1.into(),
        progress,
        stability_margin_m: m,
        min_stability_margin_m: min,
        message,
    };
    // A FAILED status before or without a walk's phase: `min` the smallest margin seen [m].
    let fail = |stamp: Time, gait: u8, min: f64, why: String| {
        status_pub.publish(status(stamp, gait, GaitStatus::STATE_FAILED, ("", ""), 0.0, 0.0, min, why));
    };
    let stop_tracks = || cmd_pub.publish(Twist::default());
    status_pub.publish(status(
        node.clock().now(),
        LocomotionMode::GAIT_NONE,
        GaitStatus::STATE_IDLE,
        ("", ""),
        0.0,
        0.0,
        0.0,
        String::new(),
    ));
    loop {
        // What arrived: a command to handle now (real time), or new joint states to answer.
        let mut now_cmd: Option<GaitCommand> = None;
        let mut new_js: Option<JointState> = None;
        // Lockstep, idle: the joint states and odometry wait in their readers (the last 10,
        // while the transition node holds the sim within a period of a START), not taken
        // one wake-up per control period.
        let follow = !lockstep || running.is_some() || pending_start.is_some() || planning.is_some();
        let mut planned: Option<(Result<Plan, String>, PlanRequest)> = None;
        tokio::select! {
            biased;
            _ = node.shutdown_requested() => break,
            r = async {
                match planning.as_mut() {
                    Some(p) => (&mut p.job).await,
                    None => std::future::pending().await,
                }
            }, if planning.is_some() => {
                if let Some(p) = planning.take() {
                    let r = r.unwrap_or_else(|e| Err(format!("the planner stopped: {e}")));
                    planned = Some((r, p.req));
                }
            }
            s = step_sub.recv() => step_msg = Some(s),
            c = commands.recv() => {
                if c.command != GaitCommand::START && c.command != GaitCommand::ABORT {
                    log.warn(&format!("ignored a gait command with unknown command code {} (START {}, ABORT {})", c.command, GaitCommand::START, GaitCommand::ABORT));
                } else if lockstep && c.command == GaitCommand::START {
                    pending_start = Some(c);
                } else {
                    now_cmd = Some(c);
                }
            }
            o = odom_sub.recv(), if follow => {
                let b = pose_of(&o);
                body = Some(b);
                history.body(o.header.stamp.as_secs(), b);
            }
            js = joints_sub.recv(), if follow => {
                for (i, n) in js.name.iter().enumerate() {
                    if let Some(p) = js.position.get(i) {
                        joints.insert(n.clone(), *p);
                    }
                }
                if lockstep {
                    history.joints(js.header.stamp.as_secs(), js);
                } else {
                    new_js = Some(js);
                }
            }
        }
        // A plan made: walk it (from the START's period in lockstep, from now in real time).
        if let Some((result, PlanRequest { kind, stamp_c, purpose: Purpose::Rest { from_s }, .. })) = planned.take_if(|(_, q)| q.is_rest())
        {
            // The rest of the running walk: go on with it (lockstep: from the walk time of
            // the joint state waiting for its answer; real time: from now, the robot held).
            match (result, running.as_mut()) {
                (Ok(plan), Some((r, _))) => {
                    log.info(&format!(
                        "rest of the {} gait planned from the measured state: {:.1} s, {} moves, planned min margin {:.3} m",
                        kind.name(),
                        plan.duration_s,
                        plan.segments.len(),
                        plan.min_margin_m
                    ));
                    let t = from_s.unwrap_or_else(|| node.clock().now().as_secs() - r.t0);
                    r.run.go_on(t, plan);
                }
                (Err(e), Some((r, _))) => {
                    log.warn(&format!("{} gait stopped: the rest could not be planned: {e}", kind.name()));
                    // Phase and progress of the point the walk held at.
                    let held = r.run.walk().first().replan_at_s.and_then(|tr| r.run.walk().sample(&robot, tr).ok());
                    let (phase, progress) = held.map_or(("", 0.0), |s| (s.phase, s.progress));
                    status_pub.publish(status(
                        stamp_c,
                        kind.code(),
                        GaitStatus::STATE_FAILED,
                        (phase, ""),
                        progress,
                        0.0,
                        r.run.min_margin_m(),
                        format!("the rest could not be planned: {e}"),
                    ));
                    running = None;
                }
                (_, None) => {}
            }
        }
        if let Some((result, PlanRequest { kind, t_c, stamp_c, .. })) = planned {
            match result {
                Ok(plan) => {
                    log.info(&format!(
                        "{} gait planned for a {:.3} m step: {:.1} s, {} moves, planned min margin {:.3} m",
                        kind.name(),
                        plan.step.height_m,
                        plan.duration_s,
                        plan.segments.len(),
                        plan.min_margin_m
                    ));
                    if !lockstep {
                        stop_tracks();
                    }
                    // Lockstep: the START's own period is closed already; answer the next.
                    // Real time: the gait's time starts now that it is planned (planning
                    // takes seconds; starting at the command would skip into the plan).
                    let t0 = if lockstep { t_c } else { node.clock().now().as_secs() };
                    running = Some((Running { run: GaitRun::new(plan, lookahead), t0 }, kind));
                    history.answer_after(t_c);
                }
                Err(e) => {
                    log.warn(&format!("{} gait refused: {e}", kind.name()));
                    fail(stamp_c, kind.code(), 0.0, e);
                }
            }
        }
        // Lockstep: a START is handled once the state of its period is in.
        if pending_start.as_ref().is_some_and(|c| history.period_in(c.header.stamp.as_secs())) {
            now_cmd = pending_start.take();
        }
        if let Some(c) = now_cmd {
            let t_c = if lockstep { c.header.stamp.as_secs() } else { node.clock().now().as_secs() };
            let stamp_c = if lockstep { c.header.stamp.clone() } else { node.clock().now() };
            if c.command == GaitCommand::ABORT {
                if let Some((r, g)) = running.take() {
                    drop_rest(&mut planning);
                    fail(stamp_c, g.code(), r.run.min_margin_m(), "aborted".into());
                } else if let Some(p) = planning.take() {
                    // The planner thread finishes on its own; its plan is never used.
                    p.job.abort();
                    fail(stamp_c, p.req.kind.code(), 0.0, "aborted".into());
                }
                continue;
            }
            // The measured state the plan starts from: of the command's period in lockstep.
            let (start_joints, start_body) = if lockstep {
                let (j, b) = history.state_at(t_c);
                (j.map(joints_of), b.copied())
            } else {
                (Some(joints.clone()), body)
            };
            let Some(kind) = Gait::from_code(c.gait) else {
                let why = format!("unknown gait code {}", c.gait);
                log.warn(&format!("gait command refused: {why}"));
                fail(stamp_c, c.gait, 0.0, why);
                continue;
            };
            let (Some(sj), Some(b)) = (start_joints, start_body) else {
                fail(stamp_c, kind.code(), 0.0, "no joint state or odometry yet".into());
                continue;
            };
            let riser = match &step_msg {
                Some(s) if s.height_m > 0.0 => s.riser_x_m,
                _ => b.translation.vector.x + c.step_distance_m,
            };
            if planning.is_some() || running.is_some() {
                log.warn(&format!("a new {} START replaces the gait under way", kind.name()));
                running = None;
            }
            let (robot_p, params_p) = (Arc::clone(&robot), params);
            let (height, measured_joints) = (c.step_height_m, sj);
            let job = tokio::task::spawn_blocking(move || {
                Step::new(height, riser)
                    .and_then(|step| plan_start(kind, &robot_p, &params_p, step, &Measured { joints: &measured_joints, body: b }))
                    .map_err(|e: GaitError| e.to_string())
            });
            if let Some(old) = planning.replace(Planning { job, req: PlanRequest { kind, t_c, stamp_c, purpose: Purpose::Gait } }) {
                old.job.abort();
            }
        }
        // The joint states to answer now: in lockstep every one not yet answered whose
        // period's odometry is in, in stamp order.
        let mut to_answer: Vec<(JointState, Option<Isometry3<f64>>)> = vec![];
        // Lockstep: nothing is answered while the rest of the walk is planned (the sim
        // waits for the answer, as for the first plan).
        let replanning = planning.as_ref().is_some_and(|p| p.req.is_rest());
        if running.is_some() && !(lockstep && replanning) {
            if lockstep {
                to_answer = history.due().into_iter().map(|(_, js, b)| (js, b)).collect();
            } else if let Some(js) = new_js.take() {
                to_answer.push((js, body));
            }
        }
        for (js, b) in to_answer {
            let Some((r, kind)) = running.as_mut() else { break };
            let kind = *kind;
            let stamp_js = js.header.stamp.clone();
            let t_js = stamp_js.as_secs();
            history.answer_after(t_js);
            let (stamp, t) = if lockstep { (stamp_js, t_js - r.t0) } else { (node.clock().now(), node.clock().now().as_secs() - r.t0) };
            // The walk's re-plan point (`locomotion::gait::GaitRun`): plan the rest from this
            // measured state beside the loop. Lockstep: this joint state is answered once
            // the rest is planned; real time: the walk holds meanwhile.
            if r.run.replan_due(t) && planning.is_none() {
                let Some(b) = b else {
                    history.answer_from(t_js); // no body pose yet: this state is answered later
                    break;
                };
                let (robot_p, params_p, first) = (Arc::clone(&robot), params, r.run.walk().first().clone());
                let measured_joints = joints_of(&js);
                let job = tokio::task::spawn_blocking(move || {
                    plan_rest(&first, &robot_p, &params_p, &Measured { joints: &measured_joints, body: b })
                        .map_err(|e: GaitError| e.to_string())
                });
                let from_s = if lockstep { Some(r.run.acting_time(t)) } else { None };
                planning =
                    Some(Planning { job, req: PlanRequest { kind, t_c: t, stamp_c: stamp.clone(), purpose: Purpose::Rest { from_s } } });
                if lockstep {
                    history.answer_from(t_js); // answer this state after the re-plan
                    break;
                }
            }
            // The targets are the plan at the time they act (a pipelined sim applies them
            // one period later); the margin is checked for the stance of the measured time.
            let js_joints = joints_of(&js);
            let measured = b.map(|b| Measured { joints: &js_joints, body: b });
            let a = match r.run.answer(&robot, t, measured.as_ref()) {
                Ok(a) => a,
                Err(e) => {
                    fail(stamp, kind.code(), r.run.min_margin_m(), e.to_string());
                    running = None;
                    drop_rest(&mut planning);
                    break;
                }
            };
            let (pos, vel, acc) = control::targets(&a.sample);
            targets_pub.publish(JointTrajectory {
                header: Header::new(stamp.clone(), "base_link"),
                joint_names: names.clone(),
                points: vec![JointTrajectoryPoint {
                    positions: pos,
                    velocities: vel,
                    accelerations: acc,
                    effort: vec![],
                    time_from_start: RosDuration::default(),
                }],
            });
            let (state, message) = match a.verdict {
                Verdict::Running => (GaitStatus::STATE_RUNNING, String::new()),
                Verdict::Done => (GaitStatus::STATE_DONE, String::new()),
                Verdict::Failed(why) => (GaitStatus::STATE_FAILED, why),
            };
            if let Some(sp) = &a.support {
                support_pub.publish(support_markers(stamp.clone(), &sp.contacts, &sp.center_of_mass, a.margin_m));
            }
            let at = (a.sample.phase, r.run.walk().move_at(a.sample.t_s));
            status_pub.publish(status(stamp, kind.code(), state, at, a.sample.progress, a.margin_m, r.run.min_margin_m(), message));
            if state != GaitStatus::STATE_RUNNING {
                running = None;
                drop_rest(&mut planning);
            }
        }
    }
    Ok(())
}
