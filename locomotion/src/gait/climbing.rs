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
//!   Where those level lifts find no safe move (2 h_t), each rear track first steps to the
//!   riser tilted on its tip roller (ankle end up), then both lift and land level: not in
//!   the thesis, whose rear legs reach further; see `tilted_rear_steps`.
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

use crate::negotiation::Gait;

use super::GaitError;
use super::params::GaitParams;
use super::plan::Plan;
use super::planner::Planner;
use super::robot::{GaitRobot, GaitState, TrackHold};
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
/// the riser) over `step`: the front-on-end sequence ([`front_on_end`]) where it is on
/// (`front_tip_rise` > 0), the step no higher than `front_on_end_max_height_m`, and it plans;
/// else the level-track sequence, with its re-plan point.
pub fn plan_whole_body(robot: &GaitRobot, params: &GaitParams, start: GaitState, step: Step) -> Result<Plan, GaitError> {
    check_height(robot, &step)?;
    check_start(robot, &start, &step, false)?;
    if params.front_tip_rise > 0.0 && step.height_m <= params.front_on_end_max_height_m {
        let mut on_end = Planner::new(robot, params, step, start);
        if let Ok(rear_start_s) = front_on_end(&mut on_end) {
            return Ok(on_end.into_plan(Gait::WholeBody, rear_start_s));
        }
    }
    let mut pl = Planner::new(robot, params, step, start);
    let last_rear_pair_s = phases_one_two(&mut pl)?;
    let rear_start_s = pl.t;
    phase_three(&mut pl)?;
    let mut plan = pl.into_plan(Gait::WholeBody, rear_start_s);
    plan.replan_at_s = last_rear_pair_s;
    Ok(plan)
}

/// The rest of a whole-body gait (8.2) from `start`, a state measured where a plan had
/// reached a phase 2 rear pair (front tips on the step top, rear tips on the ground before
/// the riser): phase 2 on from its sub-phase `label` ("2a" .. "2e"), then phase 3. The
/// strides are measured from where the tips are, so the rear tracks stop at the distance
/// from the riser the gait needs whatever the robot slid on the way (see
/// [`Plan::replan_at_s`]).
pub fn plan_whole_body_rest(robot: &GaitRobot, params: &GaitParams, start: GaitState, step: Step, label: &str) -> Result<Plan, GaitError> {
    check_height(robot, &step)?;
    check_start(robot, &start, &step, true)?;
    let i = PHASE_TWO_LABELS
        .iter()
        .position(|l| *l == label)
        .ok_or_else(|| GaitError::BadStart(format!("phase {label} is not a phase 2 sub-phase")))?;
    // The rest starts with a rear pair: the first even move with that label.
    let first = if i % 2 == 0 { i } else { i + 5 };
    let mut pl = Planner::new(robot, params, step, start);
    phase_two(&mut pl, first)?;
    let rear_start_s = pl.t;
    phase_three(&mut pl)?;
    Ok(pl.into_plan(Gait::WholeBody, rear_start_s))
}

/// The sub-phases of phase 2 in their order (thesis 8.2, Fig. 8-7 to 8-11).
const PHASE_TWO_LABELS: [&str; 5] = ["2a", "2b", "2c", "2d", "2e"];

/// Phases 1 (front legs up) and 2 (moving forward) of 8.2; the start time of phase 2's
/// last rear pair (None if phase 2 moved no rear leg).
fn phases_one_two(pl: &mut Planner) -> Result<Option<f64>, GaitError> {
    phase_one(pl)?;
    phase_two(pl, 0)
}

/// Where phase 2 stops the rear tips [m, world x]: each whole rear track stays the terrain
/// clearance short of the riser while the rear legs walk on the ground (a rear track lies
/// forward of its tip, the tip being its back end).
fn rear_stop(pl: &Planner) -> f64 {
    let (robot, params, step) = (pl.robot, pl.params, pl.step);
    step.riser_x_m - robot.roller_radius_m - params.terrain_clearance_m - track_len(robot)
}

/// The next rear pair stride [m] with `remaining` [m] to the rear stop, `stride` [m] a full
/// one: none within a tenth of a stride of the stop; the last one ends at the stop, and a
/// full one that would leave less than a quarter stride is stretched to it instead, so a
/// rest re-planned after a few mm of slide (`Walk`) adds no pair of 1-2 cm strides
/// (docs/gait-tuning.md).
fn next_rear_stride(remaining: f64, stride: f64) -> Option<f64> {
    let dx = if remaining < 1.25 * stride { remaining } else { stride };
    (dx >= 0.1 * stride).then_some(dx)
}

/// The whole-body gait with the front tracks on end (`front_tip_rise` > 0): phase 1 as
/// [`phase_one`]; "1d" each front track steps forward on the top until its ankle roller is
/// `front_landing_past_riser_m` past the riser and stands on that roller, tip raised
/// ([`Planner::stand_on_ankle_roller`]); phase 2 of rear pairs of
/// `rear_stride_front_on_end_m` only, to the rear stop of [`phase_two`]; the front tracks
/// laid level again ([`lay_front_tracks_level`]: laid level, their contacts reach forward,
/// which the rear lifts need); phase 3. Not re-planned from a measured state (the measured
/// state does not yet tell a track on its ankle roller from one held by its tip). Returns the
/// start time of phase 3.
fn front_on_end(pl: &mut Planner) -> Result<f64, GaitError> {
    let (robot, params, step) = (pl.robot, pl.params, pl.step);
    let (r, len) = (robot.roller_radius_m, track_len(robot));
    phase_one(pl)?;
    for leg in [FR, FL] {
        let p = robot.tips_world(&pl.state)[leg];
        let x = step.riser_x_m + params.front_landing_past_riser_m + len;
        pl.body_then_swing("1d", leg, Point3::new(x, p.y, step.height_m + r), false)?;
        let name = robot.legs[leg].leg;
        pl.stand_on_ankle_roller("1d", format!("stand the {name} track on its ankle roller"), leg, params.front_tip_rise)?;
    }
    let stop = rear_stop(pl);
    for k in 0usize.. {
        let tips = robot.tips_world(&pl.state);
        let Some(dx) = next_rear_stride(stop - tips[RL].x.max(tips[RR].x), params.rear_stride_front_on_end_m) else { break };
        if k >= 20 {
            return Err(GaitError::NoSafeMove { phase: "2", what: "phase 2 does not bring the rear tips to the riser".into() });
        }
        // The thesis's rear sub-phases of phase 2, in turn.
        rear_pair(pl, ["2a", "2c", "2e"][k % 3], dx)?;
    }
    lay_front_tracks_level(pl)?;
    let rear_start_s = pl.t;
    phase_three(pl)?;
    Ok(rear_start_s)
}

/// Phase 1 of 8.2: front legs up.
fn phase_one(pl: &mut Planner) -> Result<(), GaitError> {
    let (robot, params, step) = (pl.robot, pl.params, pl.step);
    let r = robot.roller_radius_m;
    let up_front = |pl: &Planner, leg: usize| {
        let p = robot.tips_world(&pl.state)[leg];
        Point3::new(step.riser_x_m + params.front_landing_past_riser_m, p.y, step.height_m + r)
    };
    // Phase 1: front legs up.
    for leg in [FR, FL] {
        let t = up_front(pl, leg);
        pl.body_then_swing("1a", leg, t, false)?;
    }
    for (phase, strides) in [("1b", 1.0), ("1c", 2.0)] {
        for leg in [FR, FL] {
            let t = moved(robot.tips_world(&pl.state)[leg], strides * params.front_stride_phase1_m, &step, r);
            pl.body_then_swing(phase, leg, t, false)?;
        }
    }
    Ok(())
}

/// Phase 2 of 8.2 from move `first` (0 = 2a; move k is a rear pair for even k, a front pair
/// for odd k, labelled `PHASE_TWO_LABELS[k % 5]`); returns the start time of its last rear
/// pair.
fn phase_two(pl: &mut Planner, first: usize) -> Result<Option<f64>, GaitError> {
    let (robot, params, step) = (pl.robot, pl.params, pl.step);
    let r = robot.roller_radius_m;
    let (sf, sr) = (params.front_stride_m, params.rear_stride_m);
    // Phase 2: moving forward, rear and front pairs in turn (2a rear, 2b front, 2c rear,
    // 2d front, 2e rear). The thesis's five sub-phases are one pass; the pattern repeats
    // (labels cycling) while the rear tips are still more than a rear stride short of the
    // riser, since this URDF's rear legs cannot reach as far as the thesis's. A front move is
    // skipped when it would spread the tips further apart than in the home pose plus
    // `extra_spread_m`.
    let home_spread = {
        let h = robot.home_state(0.0);
        let t = robot.tips_world(&h);
        t[FL].x - t[RL].x + params.extra_spread_m
    };
    let stop = rear_stop(pl);
    let mut k = first;
    let mut last_rear_pair_s = None;
    loop {
        let phase = PHASE_TWO_LABELS[k % 5];
        let tips = robot.tips_world(&pl.state);
        if k % 2 == 0 {
            let Some(dx) = next_rear_stride(stop - tips[RL].x.max(tips[RR].x), sr) else { break };
            // A pair stride that leaves no safe body pose for one of the two lifts is
            // planned again at half the length (once): a rear lift must keep the centre of
            // gravity ahead of the support diagonal from the other rear track to the
            // opposite front one, and a shorter stride of the first rear leg leaves that
            // diagonal further back for the second.
            let saved = (pl.state, pl.t, pl.segments.len());
            if let Err(e) = rear_pair(pl, phase, dx) {
                // Half a stride at most, also after a stretched one (the half that 2 h_t's
                // 2a needs is half of a full stride).
                let half = 0.5 * dx.min(sr);
                if half < 0.1 * sr {
                    return Err(e);
                }
                (pl.state, pl.t) = (saved.0, saved.1);
                pl.segments.truncate(saved.2);
                rear_pair(pl, phase, half)?;
            }
            last_rear_pair_s = Some(saved.1);
        } else {
            for leg in [FR, FL] {
                let now = robot.tips_world(&pl.state);
                let rear = now[RL].x.min(now[RR].x);
                let dx = (2.0 * sf).min(rear + home_spread - now[leg].x);
                if dx > 0.25 * sf {
                    let t = moved(now[leg], dx, &step, r);
                    pl.body_then_swing(phase, leg, t, false)?;
                }
            }
        }
        k += 1;
        if k > first + 40 {
            return Err(GaitError::NoSafeMove { phase, what: "phase 2 does not bring the rear tips to the riser".into() });
        }
    }
    Ok(last_rear_pair_s)
}

/// A rear pair of phase 2: RL, then RR, each `dx` [m] forward along the terrain, each with
/// its body shift before it, labelled `phase`.
fn rear_pair(pl: &mut Planner, phase: &'static str, dx: f64) -> Result<(), GaitError> {
    let (robot, step, r) = (pl.robot, pl.step, pl.robot.roller_radius_m);
    for leg in [RL, RR] {
        let t = moved(robot.tips_world(&pl.state)[leg], dx, &step, r);
        pl.body_then_swing(phase, leg, t, false)?;
    }
    Ok(())
}

/// Phase 3 of 8.2: rear legs up, sideways body shift allowed for high steps. The level lifts
/// of [`rear_lifts`] first (all h_t needs); where they find no safe move, the same after
/// [`tilted_rear_steps`].
fn phase_three(pl: &mut Planner) -> Result<(), GaitError> {
    let saved = (pl.state, pl.t, pl.segments.len());
    let Err(level_err) = rear_lifts(pl, false) else { return Ok(()) };
    (pl.state, pl.t) = (saved.0, saved.1);
    pl.segments.truncate(saved.2);
    tilted_rear_steps(pl).and_then(|()| rear_lifts(pl, true)).map_err(|e| {
        if std::env::var_os("CRICKET_GAIT_DEBUG").is_some() {
            eprintln!("phase 3 with level lifts: {level_err}; after tilted steps: {e}");
        }
        e
    })
}

/// Length of a track between its end roller axes [m] (the four are alike; read from RL).
fn track_len(robot: &GaitRobot) -> f64 {
    let f = robot.legs[RL].frames(&robot.legs[RL].home);
    (f.tip - f.ankle()).norm()
}

/// The rear lifts of phase 3 (rear left, rear right onto the top, each after its body
/// move), then the settle. A rear track lands level with its front (ankle) roller
/// `rear_landing_past_riser_m` past the riser; its back end (the tip) may overhang the edge,
/// the track then resting on the ankle roller and the edge (the rolling that follows takes
/// it the rest of the way). `after_tilt`: the tracks stand tilted (`tilted_rear_steps`) and
/// land level (otherwise each keeps its own closure, as every other swing).
fn rear_lifts(pl: &mut Planner, after_tilt: bool) -> Result<(), GaitError> {
    let (robot, params, step) = (pl.robot, pl.params, pl.step);
    let r = robot.roller_radius_m;
    let sideways = step.height_m >= params.sideways_shift_min_height_m;
    let len = track_len(robot);
    for leg in [RL, RR] {
        let p = robot.tips_world(&pl.state)[leg];
        let x = step.riser_x_m + params.rear_landing_past_riser_m - len;
        let t = Point3::new(x, p.y, step.height_m + r);
        pl.swing_outward_m = params.rear_swing_outward_m;
        if after_tilt {
            pl.land_ankle_rise = Some(0.0);
        }
        let done = pl.body_then_swing("3", leg, t, sideways);
        pl.swing_outward_m = 0.0;
        pl.land_ankle_rise = None;
        done?;
    }
    pl.settle("end")
}

/// Phase 3 preparation where the level lifts find no safe move (2 h_t): each rear track
/// steps towards the riser on its tip roller, its ankle end raised by `rear_tilt_rad` and
/// the ankle roller the swing clearance short of the riser, and stands so (ankle held). A
/// level rear track keeps its tip a track length behind the riser; tilted, the tip is
/// `track_len (1 - cos tilt)` nearer, so the body pose that gives the other rear lift its
/// margin can still reach the foot.
fn tilted_rear_steps(pl: &mut Planner) -> Result<(), GaitError> {
    let (robot, params, step) = (pl.robot, pl.params, pl.step);
    let r = robot.roller_radius_m;
    let (sin_t, cos_t) = params.rear_tilt_rad.sin_cos();
    let x = step.riser_x_m - r - params.swing_clearance_m - track_len(robot) * cos_t;
    pl.ground_step = true;
    pl.land_ankle_rise = Some(sin_t);
    let mut done = Ok(());
    for leg in [RL, RR] {
        let p = robot.tips_world(&pl.state)[leg];
        if x > p.x {
            done = pl.body_then_swing("3", leg, Point3::new(x, p.y, r), false);
            if done.is_err() {
                break;
            }
        }
    }
    pl.ground_step = false;
    pl.land_ankle_rise = None;
    done
}

/// The state of a whole-body plan when its rear-body part starts, at `rear_start_s` (front on
/// the step, rear at the riser; after the front-on-end sequence has laid its front tracks
/// level): the start state of the rear-body gait in calibration.
pub fn rear_body_start(plan: &Plan) -> Option<GaitState> {
    plan.segments.iter().find(|s| (s.start_s - plan.rear_start_s).abs() < 1e-9).map(|s| s.start)
}

/// Plan the rear-body climbing gait (8.3) from `start` (front tips on the step top, rear tips
/// on the ground before the riser).
///
/// Tracks that rolling left tilted are laid level first: a front track nose-up on the top
/// (the body pitched over the rear tracks at the riser, the track resting on its ankle
/// roller; [`lay_front_tracks_level`]), then a rear track on its tip roller with its ankle
/// end pushed up the riser ([`lay_rear_tracks_level`]).
pub fn plan_rear_body(robot: &GaitRobot, params: &GaitParams, start: GaitState, step: Step) -> Result<Plan, GaitError> {
    check_height(robot, &step)?;
    let mut pl = Planner::new(robot, params, step, start);
    lay_front_tracks_level(&mut pl)?;
    check_start(robot, &pl.state, &step, true)?;
    lay_rear_tracks_level(&mut pl);
    phase_three(&mut pl)?;
    Ok(pl.into_plan(Gait::RearBody, 0.0))
}

/// Each rear track that stands on its tip roller on the ground with its ankle end raised
/// more than `TILT_TOL` (rolling leaves them so, ankle rollers pushed up the foot of the
/// riser) turns about the tip roller until it lies level, as the rear tracks of the
/// whole-body gait's phase 3 do. Standing tilted, the rear legs hold their ankles, and every
/// body move before a rear lift then swings those raised ankle ends down into the ground.
fn lay_rear_tracks_level(pl: &mut Planner) {
    /// Ankle end above the tip by more than this share of the track length [-] (0.6 deg).
    const TILT_TOL: f64 = 0.01;
    /// IK knots along the turn: a few degrees in eight parts.
    const KNOTS: usize = 8;
    let robot = pl.robot;
    for leg in [RL, RR] {
        let rise = robot.ankle_rise(&pl.state, leg);
        if pl.state.level(leg) || rise <= TILT_TOL {
            continue;
        }
        let name = robot.legs[leg].leg;
        if let Err(e) = pl.level_about_tip("3", format!("lay the {name} track level on the ground"), leg, KNOTS) {
            // Out of the leg's reach with the tip held (the body stands too high and too
            // pitched): the track keeps its slope in the world while the body moves.
            pl.state.track[leg] = TrackHold::Sloped(rise);
            if std::env::var_os("CRICKET_GAIT_DEBUG").is_some() {
                eprintln!("rear track left tilted at slope {rise:.3}: {e}");
            }
        }
    }
}

/// Each front track whose ankle roller rests on the step top (axis within
/// `START_CONTACT_TOL_M` of it) with its tip roller above it turns about that roller, by
/// its ankle joint, until the tip roller is on the top too: the state the rear-body gait
/// starts from (front tracks on the top, thesis 8.3). Rolling leaves the front tracks so:
/// tilted with the body, which the rear tracks at the foot of the riser pitch nose-up.
/// Other front tracks are left as they are (the start check then names what is wrong).
fn lay_front_tracks_level(pl: &mut Planner) -> Result<(), GaitError> {
    let (robot, step) = (pl.robot, pl.step);
    let r = robot.roller_radius_m;
    let top = step.height_m + r;
    // World height of `leg`'s tip roller axis with its ankle at `a` [m].
    let tip_z = |pl: &Planner, leg: usize, a: f64| {
        let mut q = pl.state.q[leg];
        q[3] = a;
        (pl.state.body.isometry() * robot.legs[leg].frames(&q).tip).z
    };
    for leg in [FL, FR] {
        let iso = pl.state.body.isometry();
        let f = robot.legs[leg].frames(&pl.state.q[leg]);
        let (ankle, tip) = (iso * f.ankle(), iso * f.tip);
        let on_top = (ankle.z - top).abs() <= START_CONTACT_TOL_M && ankle.x > step.riser_x_m + r;
        if !on_top || tip.z - top <= START_CONTACT_TOL_M {
            continue;
        }
        // Secant on the ankle angle for tip_z = top: the tip's height is close to linear in
        // the ankle angle over the few degrees of a body pitch.
        let (lo, hi) = robot.legs[leg].limits[3];
        let (mut a0, mut a1) = (pl.state.q[leg][3], pl.state.q[leg][3] + 0.01);
        let (mut z0, mut z1) = (tip_z(pl, leg, a0) - top, tip_z(pl, leg, a1) - top);
        for _ in 0..20 {
            if z1.abs() < 1e-6 || (z1 - z0).abs() < 1e-15 {
                break;
            }
            let a2 = (a1 - z1 * (a1 - a0) / (z1 - z0)).clamp(lo, hi);
            (a0, z0, a1) = (a1, z1, a2);
            z1 = tip_z(pl, leg, a1) - top;
        }
        if z1.abs() > 1e-4 {
            return Err(GaitError::BadStart(format!(
                "{} track stands on its ankle roller on the top, and no ankle angle in its range lays its tip on the top",
                robot.legs[leg].leg
            )));
        }
        let name = robot.legs[leg].leg;
        pl.turn_ankle_to_level("3", format!("lay the {name} track level on the top"), leg, a1)?;
    }
    Ok(())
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
    use crate::gait::planner::Planner;
    use crate::model::{LegJoint, RobotModel};

    fn setup() -> (GaitRobot, GaitParams) {
        (GaitRobot::load_default().unwrap(), GaitParams::load_default().unwrap())
    }

    /// Phase 1a of the whole-body gait at h_t (front right, then front left up), as far as
    /// it plans: the moves that the full sequence starts with.
    fn phase_1a(robot: &GaitRobot, params: &GaitParams) -> Plan {
        let step = Step::new(0.098, 1.0).unwrap();
        let start = whole_body_start(robot, params, 1.0);
        let mut pl = Planner::new(robot, params, step, start);
        let r = robot.roller_radius_m;
        for leg in [FR, FL] {
            let p = robot.tips_world(&pl.state)[leg];
            let t = Point3::new(step.riser_x_m + params.front_landing_past_riser_m, p.y, step.height_m + r);
            pl.body_then_swing("1a", leg, t, false).unwrap();
        }
        pl.into_plan(Gait::WholeBody, 0.0)
    }

    #[test]
    fn a_step_beyond_the_legs_reach_is_refused_before_any_move() {
        let (robot, params) = setup();
        let reach = leg_vertical_reach(&robot);
        // Closed-form bound: no tip can be further from the shoulder than a2 + a3 + a4.
        assert!(reach > 0.3 && reach < 2.0 * (0.133 + 0.185 + 0.2196), "reach {reach}");
        let step = Step::new(reach + 0.01, 1.0).unwrap();
        let start = whole_body_start(&robot, &params, 1.0);
        match plan_whole_body(&robot, &params, start, step) {
            Err(GaitError::StepTooHigh { height_m, reach_m }) => {
                assert_eq!(height_m, reach + 0.01);
                assert_eq!(reach_m, reach);
            }
            other => panic!("expected StepTooHigh, got {other:?}"),
        }
        assert!(matches!(plan_rear_body(&robot, &params, start, step), Err(GaitError::StepTooHigh { .. })));
    }

    #[test]
    fn front_tracks_left_nose_up_are_laid_level_about_their_ankle_rollers() {
        use crate::gait::plan::Motion;
        let (robot, params, plan) = crate::gait::ht_level_plan();
        let level = rear_body_start(&plan).unwrap();
        let top = plan.step.height_m + robot.roller_radius_m;
        // The state rolling leaves: each front track turned 0.12 rad nose-up about its ankle
        // roller, the roller on the top and the tip above it.
        let tip_z = |s: &GaitState, leg: usize| robot.tips_world(s)[leg].z;
        let mut tilted = level;
        for leg in [FL, FR] {
            let mut up = level;
            up.q[leg][3] += 0.12;
            tilted.q[leg][3] += if tip_z(&up, leg) > tip_z(&level, leg) { 0.12 } else { -0.12 };
            tilted.track[leg] = TrackHold::Ankle;
            assert!(tip_z(&tilted, leg) > top + 0.02, "tip lifted {}", tip_z(&tilted, leg) - top);
        }
        let p = plan_rear_body(&robot, &params, tilted, plan.step).unwrap();
        let ankle = |s: &crate::gait::GaitSample, leg: usize| s.body.isometry() * robot.legs[leg].frames(&s.q[leg]).ankle();
        for (k, leg) in [FL, FR].into_iter().enumerate() {
            let seg = &p.segments[k];
            assert!(matches!(seg.motion, Motion::Swing { leg: l, in_contact: true, .. } if l == leg), "{:?}", seg.description);
            assert!(seg.min_margin_m >= params.safety_margin_m, "{}", seg.min_margin_m);
            // A pivot about the ankle roller: the roller stays where it is, the leg stands.
            let at = |f: f64| p.sample(&robot, seg.start_s + f * seg.duration_s).unwrap();
            let a0 = ankle(&at(0.0), leg);
            for i in 1..=20 {
                // (The segment's last instant is the next segment's first.)
                let s = at((i as f64 / 20.0).min(1.0 - 1e-9));
                assert!(s.stance[leg]);
                assert!((ankle(&s, leg) - a0).norm() < 1e-9, "ankle roller moved {}", (ankle(&s, leg) - a0).norm());
            }
            assert!((tip_z(&seg.end, leg) - top).abs() < 1e-4, "tip {} above the top", tip_z(&seg.end, leg) - top);
            assert!(seg.end.level(leg));
        }
        // Then the gait goes on as from the front tracks lying on the top.
        let from_level = plan_rear_body(&robot, &params, level, plan.step).unwrap();
        assert_eq!(p.segments.len(), from_level.segments.len() + 2);
        // Not laid: a front track whose ankle roller is off the top too is refused by the start check.
        let mut off = tilted;
        off.body.z += 0.02;
        assert!(matches!(plan_rear_body(&robot, &params, off, plan.step), Err(GaitError::BadStart(_))));
    }

    #[test]
    fn rear_tracks_left_tilted_are_laid_level_about_their_tip_rollers() {
        use crate::gait::leg::Closure;
        use crate::gait::plan::Motion;
        let (robot, params, plan) = crate::gait::ht_level_plan();
        let level = rear_body_start(&plan).unwrap();
        // Rolling's rear tracks: each stands on its tip roller, its ankle end raised 0.08 of
        // the track length (4.6 deg), the tip where the level one's is.
        let mut tilted = level;
        let inv = level.body.isometry().inverse();
        for leg in [RL, RR] {
            let tip = inv * robot.tips_world(&level)[leg];
            let closure = Closure::Sloped { body_pitch: level.body.pitch, ankle_rise: 0.08 };
            tilted.q[leg] = robot.legs[leg].solve(&tip, &level.q[leg], closure, params.joint_limit_guard_rad).unwrap();
            tilted.track[leg] = TrackHold::Ankle;
        }
        let p = plan_rear_body(&robot, &params, tilted, plan.step).unwrap();
        for (k, leg) in [RL, RR].into_iter().enumerate() {
            let seg = &p.segments[k];
            assert!(matches!(seg.motion, Motion::Swing { leg: l, in_contact: true, .. } if l == leg), "{:?}", seg.description);
            assert!(seg.min_margin_m >= params.safety_margin_m, "{}", seg.min_margin_m);
            let tip0 = robot.tips_world(&seg.start)[leg];
            let mut worst: f64 = 0.0;
            for i in 0..=40 {
                let s = p.sample(&robot, seg.start_s + (i as f64 / 40.0).min(1.0 - 1e-9) * seg.duration_s).unwrap();
                assert!(s.stance[leg]);
                let tip = s.body.isometry() * robot.legs[leg].frames(&s.q[leg]).tip;
                worst = worst.max((tip - tip0).norm());
            }
            // IK at the knots, joint-space quintics between them: the tip roller keeps its
            // contact to micrometres, well inside the margin's 1 mm contact tolerance.
            assert!(worst < 2e-5, "tip moved {worst} m");
            let e = &seg.end;
            let f = robot.legs[leg].frames(&e.q[leg]);
            let (a, t) = (e.body.isometry() * f.ankle(), e.body.isometry() * f.tip);
            assert!((a.z - t.z).abs() < 1e-6 && e.level(leg), "ankle end {} above the tip", a.z - t.z);
        }
        let from_level = plan_rear_body(&robot, &params, level, plan.step).unwrap();
        assert_eq!(p.segments.len(), from_level.segments.len() + 2);
    }

    #[test]
    fn a_rear_track_left_at_a_slope_keeps_it_while_the_body_moves() {
        use crate::gait::leg::Closure;
        let (robot, params, plan) = crate::gait::ht_level_plan();
        let level = rear_body_start(&plan).unwrap();
        let slope = 0.1;
        let mut start = level;
        let inv = level.body.isometry().inverse();
        for leg in [RL, RR] {
            let tip = inv * robot.tips_world(&level)[leg];
            let closure = Closure::Sloped { body_pitch: level.body.pitch, ankle_rise: slope };
            start.q[leg] = robot.legs[leg].solve(&tip, &level.q[leg], closure, params.joint_limit_guard_rad).unwrap();
            start.track[leg] = TrackHold::Sloped(slope);
        }
        assert_eq!(start.closure(RL, 0.2), Closure::Sloped { body_pitch: 0.2, ankle_rise: slope });
        let mut pl = Planner::new(&robot, &params, plan.step, start);
        let to = crate::gait::BodyPose { z: start.body.z - 0.02, pitch: start.body.pitch - 0.05, ..start.body };
        pl.body_move("3", "lower and pitch down".into(), to).unwrap();
        let p = pl.into_plan(Gait::RearBody, 0.0);
        let seg = &p.segments[0];
        for i in 0..=10 {
            let s = p.sample(&robot, (i as f64 / 10.0) * seg.duration_s).unwrap();
            for leg in [RL, RR] {
                let f = robot.legs[leg].frames(&s.q[leg]);
                let (a, t) = (s.body.isometry() * f.ankle(), s.body.isometry() * f.tip);
                assert!(((a.z - t.z) / (a - t).norm() - slope).abs() < 1e-6, "slope {} at {i}", (a.z - t.z) / (a - t).norm());
                assert!((t - robot.tips_world(&start)[leg]).norm() < 1e-6, "tip moved at {i}");
            }
        }
        // The next move starts from the same slopes.
        assert_eq!(seg.end.track, start.track);
    }

    #[test]
    fn a_start_with_a_track_against_the_riser_is_refused() {
        let (robot, params) = setup();
        let mut start = whole_body_start(&robot, &params, 1.0);
        start.body.x += 0.05; // front tip rollers now inside the riser
        let e = plan_whole_body(&robot, &params, start, Step::new(0.098, 1.0).unwrap()).unwrap_err();
        assert!(matches!(e, GaitError::BadStart(_)), "{e}");
    }

    /// The stability margin of a plan sample by a second method: the URDF model's whole-tree
    /// centre of mass and `crate::stability` over the standing legs' end rollers that touch
    /// the terrain [m].
    fn second_method_margin(model: &RobotModel, robot: &GaitRobot, s: &crate::gait::plan::GaitSample, step: &Step) -> f64 {
        let mut q = model.home_pose();
        for (i, leg) in crate::model::Leg::ALL.iter().enumerate() {
            for (k, j) in LegJoint::DH.iter().enumerate() {
                q[model.movable_position(&leg.joint_name(*j)).unwrap()] = s.q[i][k];
            }
        }
        let contacts: Vec<_> = (0..4)
            .filter(|&i| s.stance[i])
            .flat_map(|i| {
                let f = robot.legs[i].frames(&s.q[i]);
                let iso = s.body.isometry();
                [iso * f.tip, iso * f.ankle()]
            })
            .filter(|p| (step.distance(p.x, p.z) - robot.roller_radius_m).abs() < 1e-3)
            .collect();
        crate::stability::robot_stability_margin(model, &q, &s.body.isometry(), &contacts).unwrap()
    }

    #[test]
    fn planned_moves_keep_feet_fixed_margin_safe_and_are_deterministic() {
        let (robot, params) = setup();
        let plan = phase_1a(&robot, &params);
        assert!(plan.segments.len() >= 2);
        assert!(plan.min_margin_m >= params.safety_margin_m);
        // Same input, same plan.
        assert_eq!(plan, phase_1a(&robot, &params));
        // Second method for the margin: RobotModel's whole-tree CoM and crate::stability.
        let model = RobotModel::from_urdf_file(&crate::model::default_urdf_path()).unwrap();
        let step = plan.step;
        let start_tips = robot.tips_world(&plan.segments[0].start);
        let mut t = 0.0;
        while t <= plan.duration_s {
            let s = plan.sample(&robot, t).unwrap();
            let state = GaitState { body: s.body, q: s.q, stance: s.stance, track: [TrackHold::Level; 4] };
            let tips = robot.tips_world(&state);
            let m = second_method_margin(&model, &robot, &s, &step);
            assert!(m >= params.safety_margin_m - 1e-6, "t {t}: margin {m}");
            // Standing feet do not move (the body moves as a parallel manipulator), and the
            // legs that already swung stand where they landed.
            for i in 0..4 {
                if s.stance[i] && plan.segments[s.segment].start.stance[i] {
                    let seg_tips = robot.tips_world(&plan.segments[s.segment].start);
                    assert!((tips[i] - seg_tips[i]).norm() < 1e-6, "t {t}: leg {i} slid");
                }
            }
            t += 0.1;
        }
        // The two front tips ended on the step top, the rear ones where they started.
        let end = robot.tips_world(&plan.final_state());
        for i in [FL, FR] {
            assert!((end[i].z - (step.height_m + robot.roller_radius_m)).abs() < 1e-6);
            assert!(end[i].x > step.riser_x_m + robot.roller_radius_m);
        }
        for i in [RL, RR] {
            assert!((end[i] - start_tips[i]).norm() < 1e-9);
        }
    }

    #[test]
    fn swings_start_and_end_at_rest() {
        let (robot, params) = setup();
        let plan = phase_1a(&robot, &params);
        for seg in plan.segments.iter().filter(|s| s.is_swing()) {
            for t in [seg.start_s + 1e-9, seg.start_s + seg.duration_s - 1e-9] {
                let s = plan.sample(&robot, t).unwrap();
                for leg in s.qd {
                    for v in leg {
                        assert!(v.abs() < 1e-5, "rate {v} at {t}");
                    }
                }
            }
        }
    }

    #[test]
    fn joint_rates_stay_below_what_a_leg_motor_turns_at_its_current_limit() {
        // The swing timing bounds accelerations only; the chosen limit must leave every rate
        // of the plan under (U_max − R I_max) / (n K_emf), where the driver still gives full
        // torque (eq. 4.4), or the sim's motors would lag the targets. A quintic over D peaks
        // at 0.78 sqrt(a D): this fails once the accelerations are raised past ~15 rad/s².
        let (robot, _, plan) = crate::gait::ht_plan();
        let m = &robot.leg_motor;
        let full_torque_speed = (m.voltage_limit_v - m.resistance_ohm * m.current_limit_a) / m.joint_back_emf_constant();
        let mut peak: f64 = 0.0;
        let n = (plan.duration_s / 0.01) as usize;
        for k in 0..=n {
            let s = plan.sample(&robot, k as f64 * 0.01).unwrap();
            peak = s.qd.iter().flatten().fold(peak, |p, v| p.max(v.abs()));
        }
        assert!(peak > 0.1 && peak < full_torque_speed, "peak joint rate {peak} rad/s against {full_torque_speed} rad/s");
    }

    #[test]
    fn whole_body_gait_at_track_height_ends_with_all_tracks_on_the_top() {
        // The level-track gait (the one above 1.25 h_t); the front-on-end variant that h_t
        // walks by default has its own test below.
        let (robot, params) = setup();
        let params = crate::gait::level_tracks(params);
        let step = Step::new(0.098, 1.0).unwrap();
        let start = whole_body_start(&robot, &params, 1.0);
        let plan = plan_whole_body(&robot, &params, start, step).unwrap();
        assert!(plan.min_margin_m >= params.safety_margin_m);
        assert!(plan.segments.iter().all(|s| s.min_margin_m >= params.safety_margin_m));
        // Each track rests on the top with an end roller (rear ones may overhang the edge).
        let end = plan.final_state();
        let frames = robot.frames(&end.q);
        let iso = end.body.isometry();
        let r = robot.roller_radius_m;
        for f in &frames {
            let on_top =
                [iso * f.tip, iso * f.ankle()].iter().any(|p| p.x >= step.riser_x_m + r - 1e-9 && (p.z - (step.height_m + r)).abs() < 1e-6);
            assert!(on_top);
        }
        // Phases in the thesis's order, rear-body window inside the plan.
        let phases: Vec<&str> = plan.phase_durations().iter().map(|(p, _)| *p).collect();
        assert_eq!(&phases[..3], &["1a", "1b", "1c"]);
        assert_eq!(phases[phases.len() - 2..], ["3", "end"]);
        assert!(plan.rear_start_s > 0.0 && plan.rear_start_s < plan.duration_s);
        // h_t needs no tilted rear step: every track stands level all along.
        assert!(plan.segments.iter().all(|s| s.end.track == [TrackHold::Level; 4]));
        // The rear-body gait from the state at phase 3 is the whole-body gait's tail.
        let rear_start = rear_body_start(&plan).unwrap();
        let rear = plan_rear_body(&robot, &params, rear_start, step).unwrap();
        assert!((rear.duration_s - (plan.duration_s - plan.rear_start_s)).abs() < 1e-9);
        assert_eq!(rear.final_state(), plan.final_state());
        // Deterministic, and the body-pose search's thread count plays no part.
        let threads = if params.planning_threads == 1 { 3 } else { 1 };
        assert_eq!(plan, plan_whole_body(&robot, &GaitParams { planning_threads: threads, ..params }, start, step).unwrap());
    }

    #[test]
    fn at_twice_track_height_the_rear_tracks_reach_the_riser_then_step_tilted_onto_the_top() {
        // 2 h_t, phases 1 and 2: the full rear stride leaves no safe pose for the RR lift of
        // 2a (the support diagonal RL-FR is too far forward); the halved stride does.
        // Then phase 3 as `phase_three` plans it once the level lifts have found no safe move
        // (that search is left out here for the test's time; `explore_heights` runs the
        // whole gait): the tilted steps, then the rear lifts landing level, then the settle.
        let (robot, params) = setup();
        let step = Step::new(0.196, 1.0).unwrap();
        let start = whole_body_start(&robot, &params, 1.0);
        let mut pl = Planner::new(&robot, &params, step, start);
        phases_one_two(&mut pl).unwrap();
        let r = robot.roller_radius_m;
        let tips = robot.tips_world(&pl.state);
        for i in [FL, FR] {
            assert!((tips[i].z - (step.height_m + r)).abs() < 1e-6 && tips[i].x > step.riser_x_m + r);
        }
        // Rear tracks (ankle roller ahead of the tip) on the ground, within a tenth of a
        // rear stride of the stop short of the riser.
        let limit = step.riser_x_m - r - params.terrain_clearance_m;
        for i in [RL, RR] {
            let a = pl.state.body.isometry() * robot.legs[i].frames(&pl.state.q[i]).ankle();
            assert!((tips[i].z - r).abs() < 1e-6);
            assert!(a.x <= limit + 1e-9 && a.x > limit - 0.1 * params.rear_stride_m, "leg {i} ankle at {}", a.x);
        }
        assert!(pl.segments.iter().any(|s| s.phase == "2a"));
        assert!(pl.segments.iter().all(|s| s.min_margin_m >= params.safety_margin_m));

        let n12 = pl.segments.len();
        tilted_rear_steps(&mut pl).unwrap();
        let len = track_len(&robot);
        // Both rear tracks stand on their tip rollers on the ground, tilted by rear_tilt_rad
        // (ankle end up), the ankle roller clear of the riser, the ankle held.
        let iso = pl.state.body.isometry();
        for i in [RL, RR] {
            let f = robot.legs[i].frames(&pl.state.q[i]);
            let (tip, ankle) = (iso * f.tip, iso * f.ankle());
            assert!((tip.z - r).abs() < 1e-6, "leg {i} tip z {}", tip.z);
            assert!(((ankle.z - tip.z) / len - params.rear_tilt_rad.sin()).abs() < 1e-6, "leg {i} slope");
            assert!(ankle.x <= step.riser_x_m - r, "leg {i} ankle roller at {}", ankle.x);
            assert!(!pl.state.level(i) && pl.state.stance[i]);
        }
        rear_lifts(&mut pl, true).unwrap();
        let plan = pl.into_plan(Gait::WholeBody, 0.0);
        assert!(plan.segments.len() > n12 + 4);
        assert!(plan.segments.iter().all(|s| s.min_margin_m >= params.safety_margin_m));
        // Second method for the margin along phase 3: the URDF model's whole-tree centre of
        // mass and crate::stability over the standing legs' end rollers that touch the terrain.
        let model = RobotModel::from_urdf_file(&crate::model::default_urdf_path()).unwrap();
        let t3 = plan.segments[n12].start_s;
        let mut t = t3;
        while t <= plan.duration_s {
            let s = plan.sample(&robot, t).unwrap();
            let m = second_method_margin(&model, &robot, &s, &step);
            assert!(m >= params.safety_margin_m - 1e-6, "t {t}: margin {m}");
            t += 0.1;
        }
        // All four tracks end level on the top, each with an end roller past the edge.
        let end = plan.final_state();
        assert_eq!(end.track, [TrackHold::Level; 4]);
        let frames = robot.frames(&end.q);
        let iso = end.body.isometry();
        for (i, f) in frames.iter().enumerate() {
            let (a, b) = (iso * f.tip, iso * f.ankle());
            assert!((a.z - (step.height_m + r)).abs() < 1e-6 && (b.z - (step.height_m + r)).abs() < 1e-6, "leg {i} not level on the top");
            assert!(a.x.max(b.x) >= step.riser_x_m + r - 1e-9, "leg {i} not over the top");
        }
    }

    /// The state the gait node measured in the sim (`cricket negotiate --step-height 1ht`,
    /// calibrated T_wb) after the robot had pushed on the h_t riser for 33 s, backed up
    /// 0.011 m and settled 0.5 s: all four tracks on the ground, joints a few mrad off the
    /// home pose (PD lag under load), the body 31 mm to the left (the tracks slid sideways
    /// while pushing). Riser at x = 0.300 m (front left tip roller 10.7 mm short of it).
    fn pushed_start(robot: &GaitRobot) -> GaitState {
        use crate::gait::control::{Measured, measured_state};
        use nalgebra::{Isometry3, Translation3, UnitQuaternion};
        let q: [[f64; 4]; 4] = [
            [-0.0005802925443276763, -0.7857717871665955, 0.786095142364502, -1.5703965425491333],
            [-0.0007797306170687079, -0.782433807849884, 0.7895826697349548, -1.5769340991973877],
            [-0.004476998466998339, -0.7854955792427063, 0.7881787419319153, -1.574167251586914],
            [-0.0037010405212640762, -0.7835162878036499, 0.7863163948059082, -1.5743188858032227],
        ];
        let mut joints = std::collections::HashMap::new();
        for (i, l) in robot.legs.iter().enumerate() {
            for (k, j) in LegJoint::DH.iter().enumerate() {
                joints.insert(l.leg.joint_name(*j), q[i][k]);
            }
        }
        // Nose up (> 0) is a rotation about -y (`control::pitch_of`).
        let rot = UnitQuaternion::from_euler_angles(0.0, -0.0007884748005377839, 0.0);
        let body = Isometry3::from_parts(Translation3::new(-0.27349868416786194, 0.03141246363520622, 0.32785969972610474), rot);
        measured_state(robot, &Measured { joints: &joints, body }).unwrap()
    }

    #[test]
    fn whole_body_gait_plans_from_the_state_measured_after_a_long_push() {
        let (robot, params) = setup();
        let start = pushed_start(&robot);
        assert!((crate::gait::control::pitch_of(&start.body.isometry().rotation) - 0.0007884748005377839).abs() < 1e-9);
        let step = Step::new(0.098, 0.300).unwrap();
        let plan = plan_whole_body(&robot, &params, start, step).unwrap_or_else(|e| panic!("refused: {e}"));
        assert!(plan.min_margin_m >= params.safety_margin_m);
        let end = plan.final_state();
        let frames = robot.frames(&end.q);
        let iso = end.body.isometry();
        let r = robot.roller_radius_m;
        // Within 1 mm: the measured start's joints are not exactly the home pose, so a track
        // kept level in the body frame lands within a fraction of a mm of level.
        for (i, f) in frames.iter().enumerate() {
            let ends = [iso * f.tip, iso * f.ankle()];
            assert!(
                ends.iter().any(|p| p.x >= step.riser_x_m + r - 1e-9 && (p.z - (step.height_m + r)).abs() < 1e-3),
                "leg {i} not on the top: {ends:?}"
            );
        }
    }

    /// params/gait.yaml with CRICKET_EXPLORE_SET="name=value,..." applied (exploration only).
    fn explore_params() -> GaitParams {
        let mut set = crate::params::load_default("gait.yaml", "/cricket_gait").unwrap();
        if let Ok(v) = std::env::var("CRICKET_EXPLORE_SET") {
            for kv in v.split(',').filter(|s| !s.is_empty()) {
                let (k, x) = kv.split_once('=').unwrap();
                set.set(&format!("gait.{k}"), crate::params::ParamValue::Double(x.parse().unwrap()));
            }
        }
        set.section("gait").unwrap()
    }

    /// Static feasibility of the phase 3 lifts (no swing path): from the phase 3 start state
    /// of CRICKET_EXPLORE_K (one height), for rear landings at several distances past the
    /// riser and sideways offsets, how many body poses let the three standing legs reach
    /// their feet, the lifted leg reach both its lift-off and landing points with a level
    /// track, with the margin of the three standing feet >= the safety margin (~1-2 min).
    #[test]
    #[ignore]
    fn scan_phase_three() {
        use super::super::leg::Closure;
        use super::super::robot::BodyPose;
        let robot = GaitRobot::load_default().unwrap();
        let params = explore_params();
        let k: f64 = std::env::var("CRICKET_EXPLORE_K").map(|v| v.parse().unwrap()).unwrap_or(2.0);
        let step = Step::new(0.098 * k, 1.0).unwrap();
        let start = whole_body_start(&robot, &params, 1.0);
        let mut pl = Planner::new(&robot, &params, step, start);
        phases_one_two(&mut pl).unwrap();
        let s0 = pl.state;
        let tips0 = robot.tips_world(&s0);
        println!("phase 3 start body {:?}", s0.body);
        for (i, t) in tips0.iter().enumerate() {
            println!("  tip {i} ({:.3}, {:.3}, {:.3})", t.x, t.y, t.z);
        }
        let r = robot.roller_radius_m;
        let a4 = 0.2196;
        let guard = params.joint_limit_guard_rad;
        let land = |leg: usize, past: f64, out: f64| {
            let p = tips0[leg];
            Point3::new(step.riser_x_m + past - a4, p.y + p.y.signum() * out, step.height_m + r)
        };
        let pasts = [0.06, 0.16, 0.28];
        let outs = [0.0, 0.06];
        // feet: world tips of the 4 legs; lifted leg; its landing. Returns (count, best margin).
        let scan = |feet: [Point3<f64>; 4], lifted: usize, landing: Point3<f64>| -> (usize, f64, Option<(BodyPose, [[f64; 4]; 4])>) {
            let c = s0.body;
            let (mut n, mut best, mut bp) = (0, f64::NEG_INFINITY, None);
            let mut stance = [true; 4];
            stance[lifted] = false;
            for ip in -3i64..=3 {
                for iy in -5i64..=5 {
                    for ix in -10i64..=15 {
                        for iz in -8i64..=8 {
                            let pose = BodyPose {
                                x: c.x + 0.02 * ix as f64,
                                y: 0.02 * iy as f64,
                                z: c.z + 0.02 * iz as f64,
                                pitch: 0.1 * ip as f64,
                            };
                            let inv = pose.isometry().inverse();
                            let mut q = s0.q;
                            let mut ok = true;
                            for i in 0..4 {
                                match robot.legs[i].solve(&(inv * feet[i]), &s0.q[i], Closure::Level { body_pitch: pose.pitch }, guard) {
                                    Ok(v) => q[i] = v,
                                    Err(_) => {
                                        ok = false;
                                        break;
                                    }
                                }
                            }
                            if !ok {
                                continue;
                            }
                            let frames = robot.frames(&q);
                            let m = robot.margin_with(&pose, &frames, &stance, &step);
                            if m < params.safety_margin_m {
                                continue;
                            }
                            let mut ql = s0.q;
                            ql[lifted] = match robot.legs[lifted].solve(
                                &(inv * landing),
                                &q[lifted],
                                Closure::Level { body_pitch: pose.pitch },
                                guard,
                            ) {
                                Ok(v) => v,
                                Err(_) => continue,
                            };
                            n += 1;
                            if m > best {
                                best = m;
                                let mut qq = q;
                                qq[lifted] = ql[lifted];
                                bp = Some((pose, qq));
                            }
                        }
                    }
                }
            }
            (n, best, bp)
        };
        for &past in &pasts {
            for &out in &outs {
                let l = land(RL, past, out);
                let (n, best, bp) = scan(tips0, RL, l);
                println!("RL landing ankle {past:.2} past the riser, {out:.2} out: {n} poses, best margin {best:.4} at {bp:?}");
                if n == 0 {
                    continue;
                }
                for &past2 in &pasts {
                    for &out2 in &outs {
                        let mut feet = tips0;
                        feet[RL] = l;
                        let (n2, best2, bp2) = scan(feet, RR, land(RR, past2, out2));
                        if n2 > 0 {
                            println!("    then RR {past2:.2} past, {out2:.2} out: {n2} poses, best margin {best2:.4} at {bp2:?}");
                        }
                    }
                }
            }
        }
    }

    /// Largest static torque utilisation (|tau| / motor limit) of each phase, in plan order,
    /// sampled every 0.05 s (the planner's check step).
    fn torque_by_phase(robot: &GaitRobot, p: &Plan) -> Vec<(&'static str, f64)> {
        let u = crate::gait::statics::utilisation_by_phase(robot, p, 0.05).unwrap();
        u.iter().map(|&(ph, u)| (ph, (u * 1000.0).round() / 1000.0)).collect()
    }

    #[test]
    #[ignore]
    fn explore_heights() {
        let robot = GaitRobot::load_default().unwrap();
        let params = explore_params();
        let ks: Vec<f64> = match std::env::var("CRICKET_EXPLORE_K") {
            Ok(v) => v.split(',').map(|x| x.parse().unwrap()).collect(),
            Err(_) => vec![1.0, 2.0, 3.0, 4.0],
        };
        for k in ks {
            let h = 0.098 * k;
            let step = Step::new(h, 1.0).unwrap();
            let start = whole_body_start(&robot, &params, 1.0);
            let t0 = std::time::Instant::now();
            match plan_whole_body(&robot, &params, start, step) {
                Ok(p) => {
                    println!(
                        "h {h:.3}: {:.1} s, min margin {:.4}, {} segments, phases {:?} ({:?})",
                        p.duration_s,
                        p.min_margin_m,
                        p.segments.len(),
                        p.phase_durations(),
                        t0.elapsed()
                    );
                    println!("  max static torque / motor limit by phase: {:?}", torque_by_phase(&robot, &p));
                    let t1 = std::time::Instant::now();
                    match plan_rear_body(&robot, &params, rear_body_start(&p).unwrap(), step) {
                        Ok(r) => println!(
                            "  rear-body: {:.1} s, min margin {:.4}, {} segments, max torque use {:?} ({:?})",
                            r.duration_s,
                            r.min_margin_m,
                            r.segments.len(),
                            torque_by_phase(&robot, &r),
                            t1.elapsed()
                        ),
                        Err(e) => println!("  rear-body: {e}"),
                    }
                }
                Err(e) => println!("h {h:.3}: {e} ({:?})", t0.elapsed()),
            }
        }
    }

    /// Probe of [`front_on_end`] (planning only) over CRICKET_EXPLORE_K heights [h_t],
    /// CRICKET_EXPLORE_TIP_RISE front tip rises and CRICKET_EXPLORE_STRIDE rear strides [m]:
    /// moves, time and margin, or the refusal.
    #[test]
    #[ignore]
    fn explore_front_tracks_on_end() {
        let robot = GaitRobot::load_default().unwrap();
        let list = |name: &str, default: &str| -> Vec<f64> {
            std::env::var(name).unwrap_or(default.into()).split(',').map(|x| x.parse().unwrap()).collect()
        };
        for k in list("CRICKET_EXPLORE_K", "1,1.25,1.5,2,3") {
            for tip_rise in list("CRICKET_EXPLORE_TIP_RISE", "0.4") {
                for stride in list("CRICKET_EXPLORE_STRIDE", "0.2") {
                    let params = GaitParams { front_tip_rise: tip_rise, rear_stride_front_on_end_m: stride, ..explore_params() };
                    let step = Step::new(0.098 * k, 1.0).unwrap();
                    let mut pl = Planner::new(&robot, &params, step, whole_body_start(&robot, &params, 1.0));
                    let out = front_on_end(&mut pl);
                    let moves = pl.segments.iter().filter(|s| s.is_swing()).count();
                    let margin = pl.segments.iter().map(|s| s.min_margin_m).fold(f64::INFINITY, f64::min);
                    match out {
                        Ok(_) => println!(
                            "k {k} tip_rise {tip_rise} stride {stride}: planned, {moves} leg moves, {:.1} s, min margin {margin:.4}",
                            pl.t
                        ),
                        Err(e) => println!("k {k} tip_rise {tip_rise} stride {stride}: after {moves} moves ({:.1} s): {e}", pl.t),
                    }
                }
            }
        }
    }

    #[test]
    fn above_its_height_cap_the_front_on_end_sequence_is_not_tried() {
        // At h_t the variant plans (test below); with the cap under h_t the plan must be the
        // level-track sequence's, re-plan point and all.
        let (robot, params) = setup();
        let plan = |p: &GaitParams| crate::gait::plan_at_ht(&robot, p);
        let level = plan(&crate::gait::level_tracks(params));
        let on = plan(&params);
        let capped = plan(&GaitParams { front_on_end_max_height_m: 0.05, ..params });
        // At the cap itself (the h_t step) it is still tried.
        let at_cap = plan(&GaitParams { front_on_end_max_height_m: 0.098, ..params });
        assert!(params.front_tip_rise > 0.0 && on.segments.len() < level.segments.len());
        assert!(on.replan_at_s.is_none() && level.replan_at_s.is_some());
        assert_eq!(capped, level);
        assert_eq!(at_cap, on);
    }

    #[test]
    fn with_the_front_tracks_on_end_track_height_plans_in_fewer_moves() {
        // The variant against the level-track gait at h_t: it must plan, stand both front
        // tracks on their ankle rollers through phase 2 (their contacts there, tips up), keep
        // every sample's margin at the safety margin, need fewer leg moves and less time, and
        // end with every track resting on the top.
        let (robot, params) = setup();
        let step = Step::new(0.098, 1.0).unwrap();
        let today = crate::gait::plan_at_ht(&robot, &crate::gait::level_tracks(params));
        let on_end = GaitParams { front_tip_rise: 0.4, ..params };
        let p = crate::gait::plan_at_ht(&robot, &on_end);
        let swings = |p: &Plan| p.segments.iter().filter(|s| s.is_swing()).count();
        assert!(
            swings(&p) < swings(&today) && p.duration_s < today.duration_s,
            "{} moves {:.1} s against {} moves {:.1} s",
            swings(&p),
            p.duration_s,
            swings(&today),
            today.duration_s
        );
        assert!(p.min_margin_m >= params.safety_margin_m, "{}", p.min_margin_m);
        let phase2: Vec<_> = p.segments.iter().filter(|s| s.phase.starts_with('2')).collect();
        assert!(!phase2.is_empty());
        for s in phase2 {
            for leg in [FL, FR] {
                assert_eq!(s.start.track[leg], TrackHold::OnAnkleRoller(0.4), "{} {}", s.phase, s.description);
                let f = robot.legs[leg].frames(&s.start.q[leg]);
                let iso = s.start.body.isometry();
                let (roller, tip) = (iso * f.ankle(), iso * f.tip);
                assert!(
                    (roller.z - step.height_m - robot.roller_radius_m).abs() < 1e-6 && roller.x > step.riser_x_m + robot.roller_radius_m,
                    "{}: roller at {roller}",
                    s.description
                );
                assert!(tip.z > roller.z + 0.05, "{}: tip at {tip}", s.description);
            }
        }
        assert!(p.segments.last().unwrap().end.track.iter().all(|h| *h == TrackHold::Level || *h == TrackHold::Ankle));
        // The rear-body gait from the state at its rear start is the plan's tail (calibration's
        // T_rb window).
        let rear = plan_rear_body(&robot, &on_end, rear_body_start(&p).unwrap(), step).unwrap();
        assert!(
            (rear.duration_s - (p.duration_s - p.rear_start_s)).abs() < 1e-9,
            "{} vs {}",
            rear.duration_s,
            p.duration_s - p.rear_start_s
        );
        let end = p.final_state();
        let iso = end.body.isometry();
        let r = robot.roller_radius_m;
        for f in &robot.frames(&end.q) {
            let on_top =
                [iso * f.tip, iso * f.ankle()].iter().any(|p| p.x >= step.riser_x_m + r - 1e-9 && (p.z - (step.height_m + r)).abs() < 1e-6);
            assert!(on_top);
        }
    }
}
