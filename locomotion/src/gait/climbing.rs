//! The two climbing gaits of thesis chapter 8, as sequences of "body first, then leg" moves
//! handed to the [`Planner`].
//!
//! Whole-body climbing (8.2, Fig. 8-3 to 8-14), from the home configuration with the front
//! tracks just before the riser, strides counted in front (s_f) and rear (s_r) stride units:
//! - 1a body (backward), front right then front left tips up onto the step top;
//! - 1b body forward, front tips forward s_f; 1c body up and forward, front tips 2 s_f;
//! - 2a body forward, rear tips s_r; 2b body backward, front tips 2 s_f; 2c rear s_r;
//!   2d front 2 s_f; 2e rear s_r;
//! - 3 body forward, rear left tip up onto the step, (body sideways for high steps, Fig.
//!   8-13), rear right up; then the body settles level over the four tracks on the top.
//!   Which way the body goes before each lift is not imposed: the planner finds the
//!   smallest body move that gives the margin, which is the thesis's forward/backward
//!   pattern where that is what the geometry needs.
//!
//! Rear-body climbing (8.3): the front legs and the body are already on the step (by
//! rolling); only phase 3 and the settle remain. It starts from whatever state it is given
//! (the gait node: the measured one; calibration: the whole-body gait's state at the start
//! of its phase 3, thesis 9.3: "the rear body climbing can be considered as the rear
//! portion of the whole body climbing gait").

use nalgebra::Point3;

use super::GaitError;
use super::params::GaitParams;
use super::plan::{GaitKind, Plan};
use super::planner::Planner;
use super::robot::{GaitRobot, GaitState};
use super::terrain::Step;

const FL: usize = 0;
const FR: usize = 1;
const RL: usize = 2;
const RR: usize = 3;

/// Tolerance on "a standing tip is on the terrain" for a start state [m].
const START_CONTACT_TOL_M: f64 = 0.005;

/// Vertical reach of one leg's tip [m]: the span between the highest and lowest tip height
/// over the flexion, knee and ankle ranges (abduction 0; sampled on a grid of 41 values per
/// joint). A step taller than this cannot have one foot on the ground and one on the top at
/// any body pose.
pub fn leg_vertical_reach(robot: &GaitRobot) -> f64 {
    let leg = &robot.legs[0];
    let n = 40;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let at = |k: usize, i: usize| leg.limits[k].0 + (leg.limits[k].1 - leg.limits[k].0) * i as f64 / n as f64;
    for i in 0..=n {
        for j in 0..=n {
            for k in 0..=n {
                let z = leg.tip(&[0.0, at(1, i), at(2, j), at(3, k)]).z;
                lo = lo.min(z);
                hi = hi.max(z);
            }
        }
    }
    hi - lo
}

fn check_height(robot: &GaitRobot, step: &Step) -> Result<(), GaitError> {
    let reach = leg_vertical_reach(robot);
    if step.height_m > reach {
        return Err(GaitError::StepTooHigh { height_m: step.height_m, reach_m: reach });
    }
    Ok(())
}

fn check_start(robot: &GaitRobot, start: &GaitState, step: &Step, front_on_top: bool) -> Result<(), GaitError> {
    let tips = robot.tips_world(start);
    let r = robot.roller_radius_m;
    for (i, p) in tips.iter().enumerate() {
        let name = robot.legs[i].leg;
        if !start.stance[i] {
            return Err(GaitError::BadStart(format!("{name} is not standing")));
        }
        let on_top = i < 2 && front_on_top;
        let want_z = if on_top { step.height_m + r } else { r };
        if (p.z - want_z).abs() > START_CONTACT_TOL_M {
            return Err(GaitError::BadStart(format!(
                "{name} tip axis at z = {:.3} m, expected {:.3} m ({})",
                p.z,
                want_z,
                if on_top { "on the step top" } else { "on the ground" }
            )));
        }
        if on_top && p.x < step.riser_x_m + r {
            return Err(GaitError::BadStart(format!("{name} tip is not on the step top (x = {:.3} m)", p.x)));
        }
        if !on_top && p.x > step.riser_x_m - r {
            return Err(GaitError::BadStart(format!(
                "{name} tip roller at x = {:.3} m touches or passes the riser at {:.3} m",
                p.x, step.riser_x_m
            )));
        }
    }
    Ok(())
}

fn moved(p: Point3<f64>, dx: f64, step: &Step, r: f64) -> Point3<f64> {
    let x = p.x + dx;
    Point3::new(x, p.y, step.ground_z(x) + r)
}

/// Plan the whole-body climbing gait (8.2) from `start` (all four tips on the ground before
/// the riser) over `step`.
pub fn plan_whole_body(robot: &GaitRobot, params: &GaitParams, start: GaitState, step: Step) -> Result<Plan, GaitError> {
    check_height(robot, &step)?;
    check_start(robot, &start, &step, false)?;
    let mut pl = Planner::new(robot, params, step, start);
    let r = robot.roller_radius_m;
    let (sf, sr) = (params.front_stride_m, params.rear_stride_m);
    let up_front = |pl: &Planner, leg: usize| {
        let p = robot.tips_world(&pl.state)[leg];
        Point3::new(step.riser_x_m + params.front_landing_past_riser_m, p.y, step.height_m + r)
    };
    // Phase 1: front legs up.
    for leg in [FR, FL] {
        let t = up_front(&pl, leg);
        pl.body_then_swing("1a", leg, t, false)?;
    }
    for (phase, strides) in [("1b", 1.0), ("1c", 2.0)] {
        for leg in [FR, FL] {
            let t = moved(robot.tips_world(&pl.state)[leg], strides * sf, &step, r);
            pl.body_then_swing(phase, leg, t, false)?;
        }
    }
    // Phase 2: moving forward.
    for (phase, front, strides) in [("2a", false, 1.0), ("2b", true, 2.0), ("2c", false, 1.0), ("2d", true, 2.0), ("2e", false, 1.0)] {
        let legs = if front { [FR, FL] } else { [RL, RR] };
        let s = if front { sf } else { sr };
        for leg in legs {
            let t = moved(robot.tips_world(&pl.state)[leg], strides * s, &step, r);
            pl.body_then_swing(phase, leg, t, false)?;
        }
    }
    let rear_start_s = pl.t;
    let rear_state = pl.state;
    phase_three(&mut pl)?;
    Ok(finish(pl, GaitKind::WholeBody, rear_start_s, rear_state))
}

/// Phase 3 of 8.2: rear legs up, sideways body shift allowed for high steps.
fn phase_three(pl: &mut Planner) -> Result<(), GaitError> {
    let (robot, params, step) = (pl.robot, pl.params, pl.step);
    let r = robot.roller_radius_m;
    let sideways = step.height_m >= params.sideways_shift_min_height_m;
    // The rear legs stand on their tips from here, ankles held (Appendix C), so the rear
    // shoulders can rise higher than a level track allows.
    pl.state.level[RL] = false;
    pl.state.level[RR] = false;
    for leg in [RL, RR] {
        let p = robot.tips_world(&pl.state)[leg];
        let t = Point3::new(step.riser_x_m + params.rear_landing_past_riser_m, p.y, step.height_m + r);
        pl.body_then_swing("3", leg, t, sideways)?;
    }
    pl.settle("end")
}

fn finish(pl: Planner, gait: GaitKind, rear_start_s: f64, _rear_state: GaitState) -> Plan {
    let min_margin = pl.segments.iter().map(|s| s.min_margin_m).fold(f64::INFINITY, f64::min);
    Plan { gait, step: pl.step, segments: pl.segments, duration_s: pl.t, min_margin_m: min_margin, rear_start_s }
}

/// The state of a whole-body plan when its phase 3 starts (front on the step, rear at the
/// riser): the start state of the rear-body gait in calibration.
pub fn rear_body_start(plan: &Plan) -> Option<GaitState> {
    plan.segments.iter().find(|s| s.phase == "3").map(|s| s.start)
}

/// Plan the rear-body climbing gait (8.3) from `start` (front tips on the step top, rear tips
/// on the ground before the riser).
pub fn plan_rear_body(robot: &GaitRobot, params: &GaitParams, start: GaitState, step: Step) -> Result<Plan, GaitError> {
    check_height(robot, &step)?;
    check_start(robot, &start, &step, true)?;
    let mut pl = Planner::new(robot, params, step, start);
    phase_three(&mut pl)?;
    Ok(finish(pl, GaitKind::RearBody, 0.0, start))
}

/// The whole-body start of calibration: home pose, level, the front tip rollers
/// `params.start_gap_m` before a riser at world x = `riser_x`.
pub fn whole_body_start(robot: &GaitRobot, params: &GaitParams, riser_x: f64) -> GaitState {
    let s = robot.home_state(0.0);
    let front_tip_x = robot.tips_world(&s)[FL].x;
    robot.home_state(riser_x - params.start_gap_m - robot.roller_radius_m - front_tip_x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn setup() -> (GaitRobot, GaitParams) {
        (GaitRobot::load_default().unwrap(), GaitParams::load_default().unwrap())
    }

    #[test]
    #[ignore]
    fn explore_heights() {
        let (robot, params) = setup();
        for k in [1.0, 2.0, 3.0, 4.0] {
            let h = 0.098 * k;
            let step = Step::new(h, 1.0).unwrap();
            let start = whole_body_start(&robot, &params, 1.0);
            let t0 = std::time::Instant::now();
            match plan_whole_body(&robot, &params, start, step) {
                Ok(p) => println!("h {h:.3}: {:.1} s, min margin {:.4}, {} segments, phases {:?} ({:?})", p.duration_s, p.min_margin_m, p.segments.len(), p.phase_durations(), t0.elapsed()),
                Err(e) => println!("h {h:.3}: {e} ({:?})", t0.elapsed()),
            }
        }
    }
}
