//! `cricket calibrate`: the thresholds of the transition rule (thesis 9.3-9.4) measured in the
//! sim. For each step height of a grid (default h_t to 4 h_t in quarter steps, h_t the track
//! height), in its own ROS-free world stepped in lockstep by this process (deterministic):
//! roll up to the step, plan the whole-body climbing gait (`locomotion::gait`) from the
//! measured state, drive the plan's joint targets with the same code the gait node uses
//! (`locomotion::gait::control`), and read the drawn energy (eq. 6.3) the sim integrates
//! with `locomotion::motor::drawn_power_from_measurement`, the formula the energy monitor
//! uses. The rear-body energy is that of the same run from the start of phase 3 (the rear
//! legs start to negotiate) to the end (thesis 9.1 / 9.3: the rear-body gait is the rear
//! portion of the whole-body gait).
//!
//! Writes `params/thresholds.yaml` (format of `locomotion::thresholds`) only when every
//! height succeeded; otherwise prints each height's outcome and fails with the first reason,
//! writing nothing (no made-up numbers). Heights run in parallel worlds (`--jobs`, default 2
//! = both cores); a progress bar counts them. With `--plot` a PNG of the two energy curves.
use std::collections::HashMap;
use std::path::PathBuf;

use clap::Parser;
use indicatif::{ProgressBar, ProgressStyle};
use locomotion::gait::control::{self, Measured};
use locomotion::gait::predict::{PredictConfig, predict_walk};
use locomotion::gait::run::{GaitRun, Verdict};
use locomotion::gait::{GaitParams, GaitRobot, GaitState, Step, plan_whole_body};
use locomotion::motor::{MotorUse, MotorUseLog};
use locomotion::thresholds::{GaitEntry, ThresholdTable};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use serde::Serialize;

use super::{CliError, CliResult};
use crate::plot::{LinePlot, Mark, Series, SeriesLabelPosition, line_plot};
use crate::sim::scenario::world_with_step;
use crate::sim::{Friction, World};

#[derive(Debug, Parser)]
pub struct Args {
    /// Step heights, comma separated, in metres (0.196) or multiples of the track height
    /// (2ht, 2.5h_t) as for `negotiate` (default: h_t to 4 h_t in quarter steps).
    #[arg(long, value_delimiter = ',')]
    pub heights: Option<Vec<String>>,
    /// Output threshold table.
    #[arg(long, default_value = "params/thresholds.yaml")]
    pub output: PathBuf,
    /// PNG plot of the energies over height (not written when omitted).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Parallel worlds.
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    #[command(flatten)]
    pub friction: super::FrictionArgs,
}

/// What one height gave.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeightResult {
    pub height_m: f64,
    pub ok: bool,
    /// Why it failed (plan refused, tipped over, not on the top), or empty.
    pub message: String,
    pub whole_energy_j: f64,
    pub whole_duration_s: f64,
    pub rear_energy_j: f64,
    pub rear_duration_s: f64,
    /// Of `whole_energy_j` and `rear_energy_j`: the track motors' part (holding the belts;
    /// the rest is the leg motors'), for comparing with the prediction's terms.
    pub whole_tracks_j: f64,
    pub rear_tracks_j: f64,
    /// The same walk (first plan and re-planned rest, move for move) predicted from the
    /// model (`locomotion::gait::predict::predict_walk`): total, rear part, and their
    /// tracks' parts [J]. How far the model is off, with the plan taken out of the question.
    pub predicted_whole_j: f64,
    pub predicted_rear_j: f64,
    pub predicted_whole_tracks_j: f64,
    pub predicted_rear_tracks_j: f64,
    /// Leg moves (swings) walked, first plan and re-planned rest (AIM 2016 counts 11).
    pub leg_moves: usize,
    /// Largest summed leg-joint mechanical power over the walk, each joint's max(τ ω, 0)
    /// (`World::leg_joint_power_w`; AIM 2016: about 15 W) [W].
    pub peak_leg_power_w: f64,
    /// Smallest stability margin measured from the sim state while walking [m].
    pub min_margin_m: f64,
    /// Smallest margin of the plan [m].
    pub planned_min_margin_m: f64,
    pub sim_time_s: f64,
    /// Every motor over the walk and the hold after it: peak |I| and time at the current
    /// limit (issue 16 item 5).
    pub motors: Vec<MotorUse>,
    /// The leg motor at its current limit for the largest share of that time, and the share
    /// [-] (empty and 0 when the walk did not run).
    pub most_saturated_leg_motor: String,
    pub most_saturated_leg_share: f64,
}

fn measured(world: &World) -> (HashMap<String, f64>, Isometry3<f64>) {
    let joints = world.joint_states().into_iter().map(|j| (j.name, j.position)).collect();
    let b = world.body_state();
    let [x, y, z] = b.position;
    let [qx, qy, qz, qw] = b.orientation;
    let iso = Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_quaternion(Quaternion::new(qw, qx, qy, qz)));
    (joints, iso)
}

fn failed(h: f64, why: String, t: f64) -> HeightResult {
    HeightResult {
        height_m: h,
        ok: false,
        message: why,
        whole_energy_j: 0.0,
        whole_duration_s: 0.0,
        rear_energy_j: 0.0,
        rear_duration_s: 0.0,
        whole_tracks_j: 0.0,
        rear_tracks_j: 0.0,
        predicted_whole_j: 0.0,
        predicted_rear_j: 0.0,
        predicted_whole_tracks_j: 0.0,
        predicted_rear_tracks_j: 0.0,
        leg_moves: 0,
        peak_leg_power_w: 0.0,
        min_margin_m: 0.0,
        planned_min_margin_m: 0.0,
        sim_time_s: t,
        motors: Vec::new(),
        most_saturated_leg_motor: String::new(),
        most_saturated_leg_share: 0.0,
    }
}

/// What driving a plan gave: drawn energy at its start and at the start of phase 3 [J]
/// (all motors, and the tracks' part), smallest measured margin [m], and every motor's use
/// over the walk and the hold.
pub struct Driven {
    pub e0: f64,
    pub e_rear: Option<f64>,
    pub tracks0: f64,
    pub tracks_rear: Option<f64>,
    pub min_margin: f64,
    pub motors: MotorUseLog,
    /// Largest [`World::leg_joint_power_w`] while the plan moved [W].
    pub peak_leg_power_w: f64,
}

/// Walk `run` in `w` from now, one control period at a time (lockstep: this process
/// steps the world), by the rules the gait node follows ([`GaitRun`]: the rest planned
/// again at the walk's re-plan point, a measured margin below zero stops it), then hold the
/// last targets for `calibration_hold_s`. Inner `Err`: the robot tipped, or the rest could
/// not be planned.
pub fn drive(w: &mut World, robot: &GaitRobot, params: &GaitParams, run: &mut GaitRun) -> Result<Result<Driven, String>, CliError> {
    let dt = w.params().time_step_s;
    let every = ((w.params().control_period_s / dt).round() as u64).max(1);
    let names = control::joint_names(robot);
    let t0 = w.time_s();
    let (e0, tracks0) = (w.energy().drawn_j, w.energy().drawn_tracks_j);
    let (mut e_rear, mut tracks_rear) = (None, None);
    let mut motors = MotorUseLog::new(w.motor_states().into_iter().zip(w.motor_params()).map(|(m, p)| (m.name, p.current_limit_a)));
    let mut peak_leg_power_w: f64 = 0.0;
    while w.time_s() - t0 < run.walk().duration_s() + params.calibration_hold_s {
        let t = w.time_s() - t0;
        if w.steps() % every == 0 {
            let (j, b) = measured(w);
            let now = Measured { joints: &j, body: b };
            if run.replan_due(t) {
                match run.plan_rest(robot, params, &now) {
                    Ok(rest) => run.go_on(t, rest),
                    Err(e) => return Ok(Err(format!("the rest of the gait could not be planned at {t:.2} s: {e}"))),
                }
            }
            let a = run.answer(robot, t, Some(&now))?;
            if let Verdict::Failed(why) = &a.verdict {
                return Ok(Err(format!("{why} at {t:.2} s")));
            }
            let (p, v, acc) = control::targets(&a.sample);
            let moving = t < run.walk().duration_s();
            for (i, n) in names.iter().enumerate() {
                let (vel, acc) = if moving { (v[i], acc[i]) } else { (0.0, 0.0) };
                w.set_joint_target(n, crate::sim::JointTarget { position: p[i], velocity: vel, acceleration: acc })?;
            }
            w.set_belt_speed_all(0.0)?;
            if e_rear.is_none() && t >= run.walk().rear_start_s() {
                e_rear = Some(w.energy().drawn_j);
                tracks_rear = Some(w.energy().drawn_tracks_j);
            }
        }
        w.step();
        motors.record(w.motor_currents(), dt);
        if w.time_s() - t0 <= run.walk().duration_s() {
            peak_leg_power_w = peak_leg_power_w.max(w.leg_joint_power_w());
        }
    }
    Ok(Ok(Driven { e0, e_rear, tracks0, tracks_rear, min_margin: run.min_margin_m(), motors, peak_leg_power_w }))
}

/// Roll the robot of a fresh world up to the step (front tip rollers `start_gap_m` before
/// the riser), settle, and return the world with the measured start state.
pub fn approach(
    h: f64,
    friction: Friction,
    robot: &GaitRobot,
    params: &GaitParams,
) -> Result<Result<(World, GaitState, Step), String>, CliError> {
    let mut w = world_with_step(h, friction)?;
    let dt = w.params().time_step_s;
    let every = ((w.params().control_period_s / dt).round() as u64).max(1);
    let (riser_x, height, _) = w.step_geometry();
    let step = Step::new(height, riser_x)?;
    let front_limit = riser_x - robot.roller_radius_m - params.start_gap_m;
    let mut settle_until = None;
    while settle_until.is_none_or(|t| w.time_s() < t) {
        if w.steps() % every == 0 {
            let (j, b) = measured(&w);
            let s = control::measured_state(robot, &Measured { joints: &j, body: b })?;
            let tips = robot.tips_world(&s);
            let front = tips[0].x.max(tips[1].x);
            w.hold_joints();
            if settle_until.is_none() && front >= front_limit {
                settle_until = Some(w.time_s() + params.calibration_settle_s);
            }
            w.set_belt_speed_all(if settle_until.is_some() { 0.0 } else { params.calibration_approach_speed_m_per_s })?;
        }
        w.step();
        if w.time_s() > params.calibration_timeout_s {
            return Ok(Err("the approach did not reach the step".into()));
        }
    }
    let (j, b) = measured(&w);
    let mut start = control::measured_state(robot, &Measured { joints: &j, body: b })?;
    start.track = [locomotion::gait::TrackHold::Level; 4];
    Ok(Ok((w, start, step)))
}

/// Run the whole-body gait for one height in a fresh world.
pub fn run_height(
    robot: &GaitRobot,
    params: &GaitParams,
    predict_cfg: &PredictConfig,
    h: f64,
    friction: Friction,
) -> Result<HeightResult, CliError> {
    let (mut w, start, step) = match approach(h, friction, robot, params)? {
        Ok(v) => v,
        Err(why) => return Ok(failed(h, why, 0.0)),
    };
    let (riser_x, height, r) = (step.riser_x_m, step.height_m, robot.roller_radius_m);
    let plan = match plan_whole_body(robot, params, start, step) {
        Ok(p) => p,
        Err(e) => return Ok(failed(h, format!("plan refused: {e}"), w.time_s())),
    };
    let mut run = GaitRun::new(plan, 0.0);
    let d = match drive(&mut w, robot, params, &mut run)? {
        Ok(d) => d,
        Err(why) => return Ok(failed(h, why, w.time_s())),
    };
    let (e0, e_rear, min_margin) = (d.e0, d.e_rear, d.min_margin);
    let (e1, tracks1) = (w.energy().drawn_j, w.energy().drawn_tracks_j);
    // All four tracks on the step top: each track rests on the top with at least one end
    // roller (its axis over the top, at h + r within 2 cm); a rear track may overhang the
    // edge with its back end (see the gait's phase 3).
    let (j, b) = measured(&w);
    let s = control::measured_state(robot, &Measured { joints: &j, body: b })?;
    let frames = robot.frames(&s.q);
    let iso = s.body.isometry();
    for (i, f) in frames.iter().enumerate() {
        let on_top = [iso * f.tip, iso * f.ankle()].iter().any(|p| p.x >= riser_x && (p.z - (height + r)).abs() <= 0.02);
        if !on_top {
            let p = iso * f.tip;
            return Ok(failed(h, format!("track {i} did not end on the step top (tip at x {:.3}, z {:.3} m)", p.x, p.z), w.time_s()));
        }
    }
    let predicted = predict_walk(robot, run.walk(), predict_cfg)?;
    let legs = w.leg_joint_names();
    let (worst, share) =
        d.motors.most_saturated(|n| legs.iter().any(|l| l == n)).map_or((String::new(), 0.0), |(m, s)| (m.name.clone(), s));
    Ok(HeightResult {
        height_m: h,
        ok: true,
        message: String::new(),
        whole_energy_j: e1 - e0,
        whole_duration_s: run.walk().duration_s(),
        rear_energy_j: e1 - e_rear.unwrap_or(e0),
        rear_duration_s: run.walk().duration_s() - run.walk().rear_start_s(),
        whole_tracks_j: tracks1 - d.tracks0,
        rear_tracks_j: tracks1 - d.tracks_rear.unwrap_or(d.tracks0),
        predicted_whole_j: predicted.total_j,
        predicted_rear_j: predicted.rear_j,
        predicted_whole_tracks_j: predicted.tracks_j,
        predicted_rear_tracks_j: predicted.rear_tracks_j,
        leg_moves: run.walk().leg_moves(),
        peak_leg_power_w: d.peak_leg_power_w,
        min_margin_m: min_margin,
        planned_min_margin_m: run.walk().planned_min_margin_m(),
        sim_time_s: w.time_s(),
        motors: d.motors.motors().to_vec(),
        most_saturated_leg_motor: worst,
        most_saturated_leg_share: share,
    })
}

pub fn run(a: Args) -> CliResult {
    let robot = GaitRobot::load_default()?;
    let params = GaitParams::load_default()?;
    let ht = super::negotiate::track_height_m()?;
    let heights: Vec<f64> = match &a.heights {
        Some(list) => list
            .iter()
            .map(|t| super::negotiate::parse_height(t, ht).map_err(|e| CliError(format!("--heights: {e}"))))
            .collect::<Result<_, _>>()?,
        // Rounded to 0.1 mm so the table reads 0.147, not 0.14700000000000002.
        None => (4..=16).map(|k| (ht * k as f64 / 4.0 * 1e4).round() / 1e4).collect(),
    };
    if heights.is_empty() || heights.iter().any(|h| *h <= 0.0) {
        return Err(CliError("--heights must be step heights above zero".into()));
    }
    let mut sorted = heights.clone();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    if a.jobs == 0 {
        return Err(CliError("--jobs must be at least 1".into()));
    }
    let bar = if a.quiet { ProgressBar::hidden() } else { ProgressBar::new(sorted.len() as u64) };
    bar.set_style(
        ProgressStyle::with_template("calibrating [{bar:40}] {pos}/{len} heights, {elapsed} elapsed, ~{eta} left")
            .map_err(|e| CliError(e.to_string()))?
            .progress_chars("=> "),
    );
    let friction = a.friction.friction()?;
    let mut predict_cfg = PredictConfig::load_default(&params)?;
    // The prediction beside each measurement assumes the terrain the sim walked on.
    (predict_cfg.floor_friction, predict_cfg.step_friction) = friction.resolved()?;
    let run = |i: usize| run_height(&robot, &params, &predict_cfg, sorted[i], friction).map_err(|e| e.0);
    let results = locomotion::parallel::map_indexed(sorted.len(), a.jobs, &run, &|| bar.inc(1));
    bar.finish_and_clear();
    let results: Vec<HeightResult> = results.into_iter().collect::<Result<_, _>>().map_err(CliError)?;
    println!("{}", serde_json::to_string_pretty(&results)?);
    // A refused height is a measurement too ("no gait climbs this"): it is written as a row
    // whose gaits do not apply, with the reason. Only a run where every height failed (more
    // likely a broken setup than a finding) writes nothing.
    let failed: Vec<&HeightResult> = results.iter().filter(|r| !r.ok).collect();
    if failed.len() == results.len() {
        return Err(CliError(format!(
            "all {} heights failed, nothing written; first: {:.3} m: {}",
            results.len(),
            failed[0].height_m,
            failed[0].message
        )));
    }
    for r in &failed {
        eprintln!("warning: {:.4} m: no gait measured, written as not applying: {}", r.height_m, r.message);
    }
    for r in results.iter().filter(|r| r.ok && r.most_saturated_leg_share > params.calibration_leg_saturation_warn_share) {
        eprintln!(
            "warning: {:.4} m: {} at its current limit for {:.1} % of the walk (more than {:.0} %: the gait leans on a saturated leg motor)",
            r.height_m,
            r.most_saturated_leg_motor,
            100.0 * r.most_saturated_leg_share,
            100.0 * params.calibration_leg_saturation_warn_share
        );
    }
    let method = format!(
        "cricket calibrate --heights {}{} (rapier sim, lockstep, whole-body gait of params/gait.yaml, the level-track sequence's rest re-planned from the measured state before the last rear pair of phase 2, the front-on-end one's walked as planned; rear-body = from its rear start, the rear lifts of phase 3, onwards; energy eq. 6.3)",
        sorted.iter().map(|h| format!("{h}")).collect::<Vec<_>>().join(","),
        friction.overrides().iter().map(|(name, mu)| format!(" -p {name}:={mu}")).collect::<String>()
    );
    let whole = results
        .iter()
        .map(|r| r.ok.then_some(GaitEntry { energy_j: r.whole_energy_j, duration_s: r.whole_duration_s, min_margin_m: r.min_margin_m }))
        .collect();
    // The rear-body gait is measured as the whole-body gait's phase 3 onwards, so it exists
    // exactly where the whole-body run succeeded.
    let rear = results
        .iter()
        .map(|r| r.ok.then_some(GaitEntry { energy_j: r.rear_energy_j, duration_s: r.rear_duration_s, min_margin_m: r.min_margin_m }))
        .collect();
    let notes = results.iter().map(|r| if r.ok { String::new() } else { format!("both gaits: {}", r.message) }).collect();
    let table = ThresholdTable::new(method, sorted.clone(), whole, rear, notes, "cricket calibrate")?;
    std::fs::write(&a.output, table.to_yaml("Written by `cricket calibrate` (issue 6). Do not edit by hand: re-run it."))?;
    if let Some(p) = &a.plot {
        // A refused height is a gap in the curves (NaN breaks a line), as the table never
        // interpolates across it.
        let curve = |e: fn(&HeightResult) -> f64| results.iter().map(|r| (r.height_m, if r.ok { e(r) } else { f64::NAN })).collect();
        let plot = LinePlot::new("Walking energy of the climbing gaits (thesis Fig. 9-4, 9-5)", "step height [m]", "energy [J]")
            .legend_at(SeriesLabelPosition::MiddleRight)
            .with(Series::line("whole-body", curve(|r| r.whole_energy_j)).mark(Mark::LineAndPoints))
            .with(Series::line("rear-body", curve(|r| r.rear_energy_j)).mark(Mark::LineAndPoints))
            .with(
                Series::points("refused: no gait (at 0 J)", results.iter().filter(|r| !r.ok).map(|r| (r.height_m, 0.0)).collect()).color(3),
            );
        line_plot(p, &plot)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use locomotion::gait::planner::Planner;
    use locomotion::negotiation::Gait;
    use nalgebra::Point3;

    /// In the sim, lockstep: the first phase of the whole-body gait at h_t (both front
    /// tracks up onto the step), planned from the measured state after the approach.
    /// Checks from the sim state: the robot never tips (measured margin > 0 all along),
    /// the front tracks end resting on the top, the rear ones did not move.
    #[test]
    fn front_legs_step_up_in_the_sim_without_tipping() {
        let robot = GaitRobot::load_default().unwrap();
        let params = GaitParams::load_default().unwrap();
        let (mut w, start, step) = approach(0.098, Friction::default(), &robot, &params).unwrap().unwrap();
        let r = robot.roller_radius_m;
        let rear_before = robot.tips_world(&start);
        let mut pl = Planner::new(&robot, &params, step, start);
        for leg in [1, 0] {
            let p = robot.tips_world(&pl.state)[leg];
            let t = Point3::new(step.riser_x_m + params.front_landing_past_riser_m, p.y, step.height_m + r);
            pl.body_then_swing("1a", leg, t, false).unwrap();
        }
        let plan = pl.into_plan(Gait::WholeBody, f64::INFINITY);
        let (t0, duration) = (w.time_s(), plan.duration_s);
        let d = drive(&mut w, &robot, &params, &mut GaitRun::new(plan, 0.0)).unwrap().unwrap();
        assert!(d.min_margin > 0.0, "measured margin {}", d.min_margin);
        // The motor log covers every physics step of the walk and the hold, and a motor's
        // peak is its limit exactly when it spent time there (the driver clamps to it).
        assert!((d.motors.logged_s() - (w.time_s() - t0)).abs() < 1e-9 && w.time_s() - t0 >= duration);
        assert_eq!(d.motors.motors().len(), w.motor_states().len());
        for m in d.motors.motors() {
            assert!(m.peak_current_a <= m.current_limit_a + 1e-9 && m.at_limit_s <= d.motors.logged_s(), "{m:?}");
            assert_eq!(m.at_limit_s > 0.0, m.peak_current_a >= m.current_limit_a - 1e-9, "{m:?}");
        }
        // Lifting a front leg loads its shoulder flexion motor.
        let fr_flexion = locomotion::model::Leg::FR.joint_name(locomotion::model::LegJoint::ShoulderFlexion);
        let flexion = d.motors.motors().iter().find(|m| m.name == fr_flexion);
        assert!(flexion.is_some_and(|m| m.peak_current_a > 0.1), "{:?}", d.motors.motors());
        let (j, b) = measured(&w);
        let s = control::measured_state(&robot, &Measured { joints: &j, body: b }).unwrap();
        // Work-energy: with the belts held, the leg joints' positive work over the drive is at
        // least the robot's potential energy gain (M g Δz of the centre of mass, measured), so
        // the peak summed power times the drive's time is too; each joint's power is at most
        // its torque limit times its no-load speed.
        let com = |st: &locomotion::gait::GaitState| robot.center_of_mass(&st.body, &robot.frames(&st.q)).z;
        let gain = robot.total_mass() * robot.gravity_m_s2 * (com(&s) - com(&start));
        assert!(gain > 1.0, "the front legs rose onto the step: {gain} J");
        assert!(
            d.peak_leg_power_w * (w.time_s() - t0) >= gain,
            "peak {} W over {} s against {gain} J",
            d.peak_leg_power_w,
            w.time_s() - t0
        );
        let bound: f64 = w.motor_params().iter().take(w.leg_joint_names().len()).map(|m| m.torque_limit() * m.no_load_speed()).sum();
        assert!(d.peak_leg_power_w < bound, "peak {} W, bound {bound} W", d.peak_leg_power_w);
        let tips = robot.tips_world(&s);
        for i in [0, 1] {
            assert!(tips[i].x > step.riser_x_m, "front tip {i} at x {}", tips[i].x);
            assert!((tips[i].z - (step.height_m + r)).abs() < 0.02, "front tip {i} at z {}", tips[i].z);
        }
        for i in [2, 3] {
            assert!((tips[i].x - rear_before[i].x).abs() < 0.02, "rear tip {i} slid to {}", tips[i].x);
        }
        assert!(w.energy().drawn_j > d.e0);
    }
}
