//! Building a static gait move by move (thesis 8.1-8.2): before a leg lifts, the body moves
//! so that the centre of gravity lies inside the support polygon of the other three feet
//! with at least the target margin; then the leg swings. Every move is validated at
//! `check_step_s` before it is accepted: all standing legs' IK solvable within their limits
//! (less a guard), the stability margin never below the safety margin, no leg or body point
//! in the terrain. A move that fails is not added: the plan fails with a [`GaitError`],
//! before anything has moved. Static joint torques are not checked here: by the model of
//! [`super::statics`] even the h_t plan the sim walks would be refused (see its module doc);
//! [`super::statics::utilisation_by_phase`] measures them on a finished plan.
//!
//! Body pose choice: a grid search around the current pose (x, z and pitch; y as well in the
//! phase 3 sideways shift), pitch first held, candidates reaching the target margin ranked
//! by how little the body moves (|Δx| + |Δy| + |Δz| + 0.3 m/rad |Δpitch|), otherwise by
//! margin. Deterministic: same inputs, same plan.
//!
//! With `CRICKET_GAIT_DEBUG` set in the environment, a failed move prints the state and
//! why the candidate poses were rejected on stderr (for tuning `params/gait.yaml`).

use nalgebra::Point3;

use super::GaitError;
use super::leg::{Closure, LegAngles};
use super::params::GaitParams;
use super::plan::{Motion, Segment, TIME_LAW_PEAK_ACC, time_law};
use super::robot::{BodyPose, GaitRobot, GaitState, TrackHold};
use super::terrain::Step;

/// Weight of pitch against translation in the body-move cost [m/rad]: about the distance
/// from the body centre to a shoulder (0.2 m) plus margin, so a pitch moves the shoulders
/// about as much as its cost says.
const PITCH_COST_M_PER_RAD: f64 = 0.3;
/// Weight of the body height's distance from the nominal height (the home height above the
/// mean ground under the four tips) in the body-move cost [-]: keeps the body from sinking
/// move by move, which would take the legs' reach away from the next moves.
const HEIGHT_COST: f64 = 1.0;
/// Longest piece of a swing's Cartesian path between two IK knots [m].
const SWING_PIECE_M: f64 = 0.04;
/// Via points closer than this [m] are one: the tip of a leg solved by iterations sits up
/// to their tolerance (1e-8 m) off its target, and a via point that repeats the start must
/// not add a piece and a rest to the swing.
const SAME_POINT_M: f64 = 1e-6;
/// A path leg within this of a whole number of pieces is that many pieces [-]: the lift is
/// the swing clearance, equal to the piece length, and round-off in the start tip must not
/// decide whether it is cut in one piece or two.
const SWING_PIECE_ROUNDING: f64 = 1e-6;
/// How many ranked candidates are fully validated before a move is declared impossible.
const MAX_VALIDATED_CANDIDATES: usize = 40;

/// One (pitch, y, x) column of the body-pose grid: its accepted candidates and, for
/// `CRICKET_GAIT_DEBUG`, why the others were rejected.
struct Column {
    out: Vec<(f64, f64, BodyPose)>,
    why: [usize; 4],
    via_fail: Vec<usize>,
    best_margin: f64,
}

/// Incremental builder of a plan.
pub struct Planner<'a> {
    pub robot: &'a GaitRobot,
    pub params: &'a GaitParams,
    pub step: Step,
    pub state: GaitState,
    pub segments: Vec<Segment>,
    pub t: f64,
    /// Sideways excursion of the swings [m] (see [`Planner::swing_via`]): 0 but in phase 3.
    pub swing_outward_m: f64,
    /// Slope of the swinging track at touchdown: `Some(s)`: its ankle end `s` track lengths
    /// (the sine of the slope) above its tip, the leg then standing with that slope
    /// (`s` = 0: level) and its ankle held while it stands if `s` > 0 (the track pivots on
    /// its tip roller); `None`: the leg's own closure (see [`Planner::solve_knot`]).
    pub land_ankle_rise: Option<f64>,
    /// The next swing sets its track down on its ankle roller, the tip end raised by this
    /// share of the track length [-], and the leg stands on that roller from then on
    /// ([`TrackHold::OnAnkleRoller`]); its target is still the tip's.
    pub land_on_ankle_roller: Option<f64>,
    /// The swing stays on the ground it starts on (no carry over the riser): phase 3's
    /// tilted step of a rear track towards the riser, its ankle roller rising beside it.
    pub ground_step: bool,
}

impl<'a> Planner<'a> {
    pub fn new(robot: &'a GaitRobot, params: &'a GaitParams, step: Step, start: GaitState) -> Self {
        Planner {
            robot,
            params,
            step,
            state: start,
            segments: Vec::new(),
            t: 0.0,
            swing_outward_m: 0.0,
            land_ankle_rise: None,
            land_on_ankle_roller: None,
            ground_step: false,
        }
    }

    fn world_tips(&self) -> [Point3<f64>; 4] {
        self.robot.tips_world(&self.state)
    }

    /// Angles of every standing leg for a body pose, by IK from `guess` [rad].
    fn stance_ik(&self, pose: &BodyPose, guess: &[LegAngles; 4], guard: f64) -> Result<[LegAngles; 4], GaitError> {
        let anchors = self.robot.anchors_world(&self.state);
        let inv = pose.isometry().inverse();
        let mut q = *guess;
        for i in 0..4 {
            if self.state.stance[i] {
                q[i] = self.robot.solve_stance(i, self.state.track[i], &(inv * anchors[i]), pose.pitch, &guess[i], guard)?;
            }
        }
        Ok(q)
    }

    /// IK of a swing knot (body frame target): the leg's own closure first (a level track
    /// where the state keeps it level), then the ankle held at values across its range,
    /// nearest to the previous knot's first (13 values): a swinging track may point where it
    /// needs to, the landing is checked against the terrain like every other sample.
    /// `landing`: the touchdown knot of a leg that keeps its track level must be level.
    fn solve_knot(
        &self,
        leg: usize,
        target: &Point3<f64>,
        prev: &LegAngles,
        pose: &BodyPose,
        landing: bool,
    ) -> Result<LegAngles, GaitError> {
        let w = &self.robot.legs[leg];
        let guard = self.params.joint_limit_guard_rad;
        let clear = |q: &LegAngles| {
            let f = w.frames(q);
            let t = pose.isometry();
            let r = self.robot.roller_radius_m;
            let (a, b) = (t * f.ankle(), t * f.tip);
            let knee = t * f.knee();
            self.step.distance(knee.x, knee.z) > 0.0
                && (0..=4).all(|k| {
                    let p = a + (b - a) * (k as f64 / 4.0);
                    self.step.distance(p.x, p.z) - r > -1e-3
                })
        };
        if landing {
            if let Some(tip_rise) = self.land_on_ankle_roller {
                return w.solve(target, prev, TrackHold::OnAnkleRoller(tip_rise).closure(pose.pitch), guard);
            }
            if let Some(ankle_rise) = self.land_ankle_rise {
                return w.solve(target, prev, Closure::Sloped { body_pitch: pose.pitch, ankle_rise }, guard);
            }
        }
        let first = w.solve(target, prev, self.state.closure(leg, pose.pitch), guard);
        if let Ok(q) = &first {
            if clear(q) {
                return first;
            }
        }
        if landing && self.state.level(leg) {
            return first;
        }
        let (lo, hi) = w.limits[3];
        let mut values: Vec<f64> = (0..13).map(|k| lo + guard + (hi - lo - 2.0 * guard) * k as f64 / 12.0).collect();
        values.sort_by(|a, b| (a - prev[3]).abs().total_cmp(&(b - prev[3]).abs()));
        for a in values {
            let mut g = *prev;
            g[3] = a;
            if let Ok(q) = w.solve(target, &g, Closure::HeldAnkle, guard) {
                if clear(&q) {
                    return Ok(q);
                }
            }
        }
        first
    }

    fn duration_for(&self, joint_delta: f64, body_delta: f64) -> f64 {
        let p = self.params;
        let tq = (TIME_LAW_PEAK_ACC * joint_delta / p.joint_acceleration_rad_per_s2).sqrt();
        let tb = (TIME_LAW_PEAK_ACC * body_delta / p.body_acceleration_m_per_s2).sqrt();
        tq.max(tb)
    }

    /// Validate and add a body move to `to`. Returns the segment's smallest margin.
    pub fn body_move(&mut self, phase: &'static str, description: String, to: BodyPose) -> Result<(), GaitError> {
        let seg = self.try_body_move(phase, description, to)?;
        self.accept(seg);
        Ok(())
    }

    /// Append a validated segment: the plan goes on from its end.
    fn accept(&mut self, s: Segment) {
        self.t += s.duration_s;
        self.state = s.end;
        self.segments.push(s);
    }

    fn try_body_move(&self, phase: &'static str, description: String, to: BodyPose) -> Result<Segment, GaitError> {
        let p = self.params;
        let from = self.state.body;
        let q_end = self.stance_ik(&to, &self.state.q, p.joint_limit_guard_rad)?;
        let dq =
            (0..4).flat_map(|i| (0..4).map(move |j| (i, j))).map(|(i, j)| (q_end[i][j] - self.state.q[i][j]).abs()).fold(0.0, f64::max);
        let dpos = ((to.x - from.x).powi(2) + (to.y - from.y).powi(2) + (to.z - from.z).powi(2)).sqrt();
        let dur = self.duration_for(dq.max((to.pitch - from.pitch).abs()), dpos).max(p.min_body_move_s);
        let n = ((dur / p.check_step_s).ceil() as usize).max(2);
        let mut q = self.state.q;
        let mut samples = Vec::with_capacity(n + 1);
        let mut min_margin = f64::INFINITY;
        for k in 0..=n {
            let tl = dur * k as f64 / n as f64;
            let (s, _, _) = time_law(tl / dur);
            let pose = from.lerp(&to, s);
            // Warm start from the previous sample; if the solver stalls, from the blend of
            // the two ends' solutions.
            let mut blend = self.state.q;
            for i in 0..4 {
                for j in 0..4 {
                    blend[i][j] += s * (q_end[i][j] - self.state.q[i][j]);
                }
            }
            q = match self.stance_ik(&pose, &q, p.joint_limit_guard_rad) {
                Ok(v) => v,
                Err(_) => self
                    .stance_ik(&pose, &blend, p.joint_limit_guard_rad)
                    .map_err(|e| GaitError::NoSafeMove { phase, what: format!("{description}: {e}") })?,
            };
            let frames = self.robot.frames(&q);
            let m = self.robot.margin_with(&pose, &frames, &self.state.stance, &self.step);
            if m < p.safety_margin_m {
                return Err(GaitError::NoSafeMove {
                    phase,
                    what: format!("{description}: stability margin {m:.4} m below the safety margin {} m", p.safety_margin_m),
                });
            }
            if let Some(v) = self.robot.terrain_violation(&pose, &frames, &self.step, p.terrain_clearance_m, 1e-3) {
                return Err(GaitError::NoSafeMove { phase, what: format!("{description}: {v}") });
            }
            min_margin = min_margin.min(m);
            samples.push((tl, q));
        }
        let end = GaitState { body: to, q, ..self.state };
        Ok(Segment {
            phase,
            description,
            start_s: self.t,
            duration_s: dur,
            start: self.state,
            end,
            motion: Motion::Body { from, to },
            min_margin_m: min_margin,
            samples,
        })
    }

    /// Swing knots in the world for leg `leg` from its tip now to `target`: lift off
    /// straight up by the swing clearance (track attitude kept); if the track's forward end
    /// must pass over the riser (the tip on a front track, the ankle roller on a rear one,
    /// which points backward from its ankle), back off until that end is a roller radius
    /// plus the clearance short of the riser and rise to the clearance above the step top,
    /// carry level until that end is the clearance past the edge (or above the target, if
    /// that comes first), then go straight to the target (the track is over the top all
    /// the way down); otherwise rise to the clearance above the ground under the swing,
    /// carry level to above the target and place. The rise and carry go
    /// `swing_outward_m` outward of the target's line (phase 3), the leg abducting.
    fn swing_via(&self, leg: usize, target: &Point3<f64>) -> Vec<Point3<f64>> {
        let start = self.world_tips()[leg];
        let r = self.robot.roller_radius_m;
        let c = self.params.swing_clearance_m;
        let f = self.robot.legs[leg].frames(&self.state.q[leg]);
        let iso = self.state.body.isometry();
        let fwd = ((iso * f.ankle()).x - (iso * f.tip).x).max(0.0);
        let riser = self.step.riser_x_m;
        let crosses = !self.ground_step && (start.x + fwd < riser) != (target.x + fwd < riser);
        let top = self.step.ground_z(start.x).max(self.step.ground_z(target.x)).max(if crosses { self.step.height_m } else { 0.0 });
        let z = (top + r + c).max(start.z).max(target.z);
        let y_out = target.y + target.y.signum() * self.swing_outward_m;
        let mut via = vec![Point3::new(start.x, start.y, start.z + c)];
        if crosses {
            let x = start.x.min(riser - r - c - fwd);
            via.push(Point3::new(x, y_out, z));
            let x_carry = target.x.min(riser + r + c - fwd);
            via.push(Point3::new(x_carry, y_out, z.max(target.z + c)));
            if x_carry < target.x {
                // Straight down to the target from here, but through the target's line.
                if y_out != target.y {
                    let mid = Point3::new(0.5 * (x_carry + target.x), target.y, 0.5 * (z.max(target.z + c) + target.z));
                    via.push(mid);
                }
                via.push(*target);
                return via;
            }
        } else {
            if z > start.z + c {
                via.push(Point3::new(start.x, y_out, z));
            }
            via.push(Point3::new(target.x, y_out, z.max(target.z + c)));
        }
        let above = z.max(target.z + c);
        if y_out != target.y {
            via.push(Point3::new(target.x, target.y, above));
        }
        via.push(*target);
        via
    }

    /// Validate a swing of `leg` to world `target` from the current state.
    fn try_swing(&self, phase: &'static str, description: &str, leg: usize, target: &Point3<f64>) -> Result<Segment, GaitError> {
        let no = |what: String| GaitError::NoSafeMove { phase, what: format!("{description}: {what}") };
        let via = self.swing_via(leg, target);
        let inv = self.state.body.isometry().inverse();
        // The Cartesian path through the via points, cut into pieces of at most
        // SWING_PIECE_M so the joint-space quintics between knots stay close to it.
        // The swing rests at each via point (the corners of the path); a via point on the
        // previous one adds nothing.
        let mut points = Vec::new();
        let mut rests = Vec::new();
        let mut last = self.world_tips()[leg];
        for v in &via {
            if (v - last).norm() < SAME_POINT_M {
                continue;
            }
            let n = ((v - last).norm() / SWING_PIECE_M - SWING_PIECE_ROUNDING).ceil().max(1.0) as usize;
            for k in 1..=n {
                points.push(last + (v - last) * (k as f64 / n as f64));
            }
            rests.push(points.len());
            last = *v;
        }
        let mut knots = vec![self.state.q[leg]];
        for (k, v) in points.iter().enumerate() {
            let prev = *knots.last().unwrap();
            let landing = k + 1 == points.len();
            knots.push(self.solve_knot(leg, &(inv * v), &prev, &self.state.body, landing).map_err(|e| no(e.to_string()))?);
        }
        self.swing_segment(phase, description, leg, knots, &rests, false)
    }

    /// The validated segment of `leg` moving through joint-space `knots` (the first is its
    /// present angles), resting at the knots listed in `rests`, the body and the other legs
    /// holding: timed by [`super::swing::timed_swing`], every `check_step_s` within the joint
    /// ranges, the margin at least the safety margin, nothing in the terrain. The margin is
    /// the other legs' contacts', and with `in_contact` also those of the moving leg's end
    /// rollers that touch the terrain (a track turning about a roller that stays down).
    fn swing_segment(
        &self,
        phase: &'static str,
        description: &str,
        leg: usize,
        knots: Vec<LegAngles>,
        rests: &[usize],
        in_contact: bool,
    ) -> Result<Segment, GaitError> {
        let p = self.params;
        let no = |what: String| GaitError::NoSafeMove { phase, what: format!("{description}: {what}") };
        // One time law between corners, its peak joint acceleration the gait's limit (knot k of
        // `knots` is point k - 1: the first knot is the start).
        let (durations, trajectories) =
            super::swing::timed_swing(&knots, rests, p.joint_acceleration_rad_per_s2).map_err(|e| no(e.to_string()))?;
        let mut stance = self.state.stance;
        stance[leg] = in_contact;
        let total: f64 = durations.iter().sum();
        let mut min_margin = f64::INFINITY;
        let mut q = self.state.q;
        let mut t0 = 0.0;
        for (d, tr) in durations.iter().zip(&trajectories) {
            let n = ((d / p.check_step_s).ceil() as usize).max(2);
            for k in 0..=n {
                let tl = (d * k as f64 / n as f64).min(*d);
                for j in 0..4 {
                    q[leg][j] = tr[j].at(tl).map_err(GaitError::Trajectory)?.pos;
                    let (lo, hi) = self.robot.legs[leg].limits[j];
                    if q[leg][j] < lo || q[leg][j] > hi {
                        return Err(no(format!("joint {j} leaves its range during the swing")));
                    }
                }
                let frames = self.robot.frames(&q);
                let m = self.robot.margin_with(&self.state.body, &frames, &stance, &self.step);
                if m < p.safety_margin_m {
                    return Err(no(format!("stability margin {m:.4} m below the safety margin {} m", p.safety_margin_m)));
                }
                if let Some(v) = self.robot.terrain_violation(&self.state.body, &frames, &self.step, p.terrain_clearance_m, 1e-3) {
                    return Err(no(v));
                }
                min_margin = min_margin.min(m);
            }
            t0 += d;
        }
        debug_assert!((t0 - total).abs() < 1e-9);
        let mut q_end = self.state.q;
        q_end[leg] = *knots.last().unwrap();
        let mut end = GaitState { q: q_end, ..self.state };
        // A track set down at a slope holds its ankle from there (on its ankle roller: that
        // roller); one set down level stays level.
        end.track[leg] = match (self.land_on_ankle_roller, self.land_ankle_rise, end.track[leg]) {
            (Some(tip_rise), _, _) => TrackHold::OnAnkleRoller(tip_rise),
            (None, Some(rise), _) if rise == 0.0 => TrackHold::Level,
            (None, Some(_), _) | (None, None, TrackHold::Sloped(_) | TrackHold::OnAnkleRoller(_)) => TrackHold::Ankle,
            (None, None, hold) => hold,
        };
        Ok(Segment {
            phase,
            description: description.to_string(),
            start_s: self.t,
            duration_s: total,
            start: self.state,
            end,
            motion: Motion::Swing { leg, knots, durations, trajectories, in_contact },
            min_margin_m: min_margin,
            samples: Vec::new(),
        })
    }

    /// `leg` turns its ankle to `ankle_rad` [rad], the body and the other legs holding. The
    /// track pivots about its ankle roller, whose axis is the ankle joint's, so a track
    /// resting on that roller keeps its contact, and the margin counts it (the tip roller
    /// too once it touches). The track ends level.
    pub fn turn_ankle_to_level(&mut self, phase: &'static str, description: String, leg: usize, ankle_rad: f64) -> Result<(), GaitError> {
        let mut to = self.state.q[leg];
        to[3] = ankle_rad;
        let mut s = self.swing_segment(phase, &description, leg, vec![self.state.q[leg], to], &[1], true)?;
        s.end.track[leg] = TrackHold::Level;
        self.accept(s);
        Ok(())
    }

    /// `leg`'s track, resting on its ankle roller, turns about that roller by its ankle joint
    /// (the roller's axis is the ankle's) until its tip end stands `tip_rise` [-] times the
    /// track length above the ankle end in the world, the body and the other legs holding.
    /// From then on the leg stands on that roller: body moves hold the roller and the slope
    /// ([`TrackHold::OnAnkleRoller`]), and the margin counts the roller as the contact.
    pub fn stand_on_ankle_roller(&mut self, phase: &'static str, description: String, leg: usize, tip_rise: f64) -> Result<(), GaitError> {
        let w = &self.robot.legs[leg];
        let roller = w.frames(&self.state.q[leg]).ankle();
        let to = w
            .solve_on_ankle_roller(&roller, &self.state.q[leg], self.state.body.pitch, tip_rise, self.params.joint_limit_guard_rad)
            .map_err(|e| GaitError::NoSafeMove { phase, what: format!("{description}: {e}") })?;
        let mut s = self.swing_segment(phase, &description, leg, vec![self.state.q[leg], to], &[1], true)?;
        s.end.track[leg] = TrackHold::OnAnkleRoller(tip_rise);
        self.accept(s);
        Ok(())
    }

    /// `leg`'s track, standing on its tip roller with its ankle end raised, turns about that
    /// roller until it lies level, the body and the other legs holding: the leg's angles by
    /// IK with the tip held where it is and the ankle end's rise taken down in `knots` equal
    /// parts, so the tip stays within micrometres of its contact between them (the margin
    /// counts it all along).
    pub fn level_about_tip(&mut self, phase: &'static str, description: String, leg: usize, knots: usize) -> Result<(), GaitError> {
        let w = &self.robot.legs[leg];
        let pitch = self.state.body.pitch;
        let tip = self.state.body.isometry().inverse() * self.world_tips()[leg];
        let rise = self.robot.ankle_rise(&self.state, leg);
        let guard = self.params.joint_limit_guard_rad;
        let n = knots.max(1);
        let mut path = vec![self.state.q[leg]];
        for k in 1..=n {
            let ankle_rise = rise * (1.0 - k as f64 / n as f64);
            let prev = *path.last().unwrap();
            let closure = if k == n { Closure::Level { body_pitch: pitch } } else { Closure::Sloped { body_pitch: pitch, ankle_rise } };
            path.push(
                w.solve(&tip, &prev, closure, guard).map_err(|e| GaitError::NoSafeMove { phase, what: format!("{description}: {e}") })?,
            );
        }
        let mut s = self.swing_segment(phase, &description, leg, path, &[n], true)?;
        s.end.track[leg] = TrackHold::Level;
        self.accept(s);
        Ok(())
    }

    /// Candidate body poses around the current one, with their quick checks: stance IK,
    /// swing knots reachable, margin of the other three feet, terrain. Returns (cost,
    /// margin, pose) in grid order (pitch, y, x, z). The grid's (pitch, y, x) columns are
    /// independent jobs on `planning_threads` threads, joined in that order, so the result
    /// does not depend on the thread count.
    fn candidates(&self, leg: usize, target: &Point3<f64>, sideways: bool, pitch_free: bool, fine: bool) -> Vec<(f64, f64, BodyPose)> {
        let p = self.params;
        let c = self.state.body;
        let step = if fine { p.search_step_m } else { p.search_step_m * 2.0 };
        let nx = (p.max_body_shift_x_m / step).round() as i64;
        let nz = (p.max_body_shift_z_m / step).round() as i64;
        let ny = if sideways { (p.max_body_shift_y_m / p.search_step_m / 2.0).round() as i64 } else { 0 };
        let np = if pitch_free { (p.max_body_pitch_rad / p.pitch_step_rad).round() as i64 } else { 0 };
        let via = self.swing_via(leg, target);
        let feet = self.robot.anchors_world(&self.state);
        let z_nominal = feet.iter().map(|t| t.z).sum::<f64>() / 4.0 - self.robot.roller_radius_m + self.robot.home_body_height_m;
        let mut stance3 = self.state.stance;
        stance3[leg] = false;
        let mut columns = Vec::new();
        for ip in -np..=np {
            let pitch = if pitch_free { ip as f64 * p.pitch_step_rad } else { c.pitch };
            if pitch.abs() > p.max_body_pitch_rad + 1e-12 && pitch_free {
                continue;
            }
            for iy in -ny..=ny {
                for ix in -nx..=nx {
                    columns.push((pitch, iy, ix));
                }
            }
        }
        let column = |k: usize| {
            let (pitch, iy, ix) = columns[k];
            let mut col = Column { out: Vec::new(), why: [0; 4], via_fail: vec![0; via.len()], best_margin: f64::NEG_INFINITY };
            for iz in -nz..=nz {
                let pose = BodyPose {
                    x: c.x + ix as f64 * step,
                    y: if sideways { iy as f64 * p.search_step_m * 2.0 } else { c.y },
                    z: c.z + iz as f64 * step,
                    pitch,
                };
                let Ok(q) = self.stance_ik(&pose, &self.state.q, p.joint_limit_guard_rad) else {
                    col.why[0] += 1;
                    continue;
                };
                let inv = pose.isometry().inverse();
                let mut prev = q[leg];
                let mut ok = true;
                for (k, v) in via.iter().enumerate() {
                    match self.solve_knot(leg, &(inv * v), &prev, &pose, k + 1 == via.len()) {
                        Ok(s) => prev = s,
                        Err(_) => {
                            col.via_fail[k] += 1;
                            ok = false;
                            break;
                        }
                    }
                }
                let frames = self.robot.frames(&q);
                let m = self.robot.margin_with(&pose, &frames, &stance3, &self.step);
                col.best_margin = col.best_margin.max(m);
                if !ok {
                    col.why[1] += 1;
                    continue;
                }
                if m < p.safety_margin_m {
                    col.why[2] += 1;
                    continue;
                }
                if self.robot.terrain_violation(&pose, &frames, &self.step, p.terrain_clearance_m, 1e-3).is_some() {
                    col.why[3] += 1;
                    continue;
                }
                let cost = (pose.x - c.x).abs()
                    + (pose.y - c.y).abs()
                    + (pose.z - c.z).abs()
                    + PITCH_COST_M_PER_RAD * (pose.pitch - c.pitch).abs()
                    + HEIGHT_COST * (pose.z - z_nominal).abs();
                col.out.push((cost, m, pose));
            }
            col
        };
        let cols = crate::parallel::map_indexed(columns.len(), p.planning_threads, &column, &|| {});
        if std::env::var_os("CRICKET_GAIT_DEBUG").is_some() {
            let (mut why, mut via_fail, mut best_margin, mut n) = ([0usize; 4], vec![0usize; via.len()], f64::NEG_INFINITY, 0);
            for col in &cols {
                (0..4).for_each(|k| why[k] += col.why[k]);
                via_fail.iter_mut().zip(&col.via_fail).for_each(|(a, b)| *a += b);
                best_margin = best_margin.max(col.best_margin);
                n += col.out.len();
            }
            eprintln!(
                "  search (sideways {sideways}, pitch free {pitch_free}): {n} ok; rejected: stance IK {}, swing IK {}, margin {} (by via point {via_fail:?}), terrain {}; best margin {best_margin:.4}",
                why[0], why[1], why[2], why[3]
            );
        }
        cols.into_iter().flat_map(|col| col.out).collect()
    }

    /// Move the body so `leg` can lift safely, then swing it to the world point `target`
    /// (thesis 8.2: "the body is always moved first").
    pub fn body_then_swing(&mut self, phase: &'static str, leg: usize, target: Point3<f64>, sideways: bool) -> Result<(), GaitError> {
        let name = self.robot.legs[leg].leg;
        let description = format!("{name} to ({:.3}, {:.3}, {:.3})", target.x, target.y, target.z);
        let mut last_err = None;
        // Coarse grid (twice `search_step_m`) first, pitch held then free; only if no pose
        // on it works, the same range at `search_step_m`. The coarse grid is anchored at
        // the current pose, so a start a few mm or mrad off the nominal one (a measured
        // state: PD lag under load, a robot backed up from a riser) can put every coarse
        // pose just outside the legs' reach where a pose between them is safe.
        for (pitch_free, fine) in [(false, false), (true, false), (false, true), (true, true)] {
            let mut cands = self.candidates(leg, &target, sideways, pitch_free, fine);
            if cands.is_empty() {
                continue;
            }
            let target_m = self.params.target_margin_m;
            cands.sort_by(|a, b| {
                let (ga, gb) = (a.1 >= target_m, b.1 >= target_m);
                gb.cmp(&ga).then_with(|| if ga { a.0.total_cmp(&b.0) } else { b.1.total_cmp(&a.1) })
            });
            for (cost, _, pose) in cands.into_iter().take(MAX_VALIDATED_CANDIDATES) {
                let body = if cost > 0.0 {
                    match self.try_body_move(phase, format!("body before {description}"), pose) {
                        Ok(s) => Some(s),
                        Err(e) => {
                            if std::env::var_os("CRICKET_GAIT_DEBUG").is_some() {
                                eprintln!("  candidate {pose:?} cost {cost:.3}: {e}");
                            }
                            last_err = Some(e);
                            continue;
                        }
                    }
                } else {
                    None
                };
                // Try the swing from the state after the body move.
                let saved = (self.state, self.t);
                if let Some(s) = &body {
                    self.state = s.end;
                    self.t += s.duration_s;
                }
                match self.try_swing(phase, &description, leg, &target) {
                    Ok(sw) => {
                        if let Some(s) = body {
                            self.segments.push(s);
                        }
                        self.accept(sw);
                        return Ok(());
                    }
                    Err(e) => {
                        if std::env::var_os("CRICKET_GAIT_DEBUG").is_some() {
                            eprintln!("  candidate {pose:?} cost {cost:.3} swing: {e}");
                        }
                        (self.state, self.t) = saved;
                        last_err = Some(e);
                    }
                }
            }
        }
        if std::env::var_os("CRICKET_GAIT_DEBUG").is_some() {
            let tips = self.world_tips();
            eprintln!("gait debug: phase {phase} {description} failed at body {:?}", self.state.body);
            for (i, t) in tips.iter().enumerate() {
                eprintln!(
                    "  {} tip ({:.3}, {:.3}, {:.3}) q {:?} track {:?}",
                    self.robot.legs[i].leg, t.x, t.y, t.z, self.state.q[i], self.state.track[i]
                );
            }
            let mut counts = std::collections::BTreeMap::new();
            for pitch_free in [false, true] {
                for fine in [false, true] {
                    let n = self.candidates(leg, &target, sideways, pitch_free, fine).len();
                    counts.insert((pitch_free, fine), n);
                }
            }
            eprintln!("  candidates ((pitch free, fine grid) -> count): {counts:?}");
        }
        Err(last_err.unwrap_or(GaitError::NoSafeMove {
            phase,
            what: format!(
                "{description}: no body pose within the search range keeps every leg in reach with a margin of at least {} m",
                self.params.safety_margin_m
            ),
        }))
    }

    /// The plan of the moves built so far.
    pub fn into_plan(self, gait: crate::negotiation::Gait, rear_start_s: f64) -> super::plan::Plan {
        let min_margin = self.segments.iter().map(|s| s.min_margin_m).fold(f64::INFINITY, f64::min);
        super::plan::Plan {
            gait,
            step: self.step,
            segments: self.segments,
            duration_s: self.t,
            min_margin_m: min_margin,
            rear_start_s,
            replan_at_s: None,
        }
    }

    /// Final body move: level, centred over the four feet (tips, or ankle rollers a track
    /// stands on), at the home height above the ground under the body; the closest valid pose
    /// on the search grid if that is not valid.
    pub fn settle(&mut self, phase: &'static str) -> Result<(), GaitError> {
        let tips = self.robot.anchors_world(&self.state);
        let cx = tips.iter().map(|p| p.x).sum::<f64>() / 4.0;
        let cy = tips.iter().map(|p| p.y).sum::<f64>() / 4.0;
        let ground = tips.iter().map(|p| p.z).sum::<f64>() / 4.0 - self.robot.roller_radius_m;
        let ideal = BodyPose { x: cx, y: cy, z: ground + self.robot.home_body_height_m, pitch: 0.0 };
        let p = self.params;
        let step = p.search_step_m;
        let mut cands = Vec::new();
        for ix in -10i64..=10 {
            for iz in -10i64..=10 {
                let pose = BodyPose { x: ideal.x + ix as f64 * step, z: ideal.z + iz as f64 * step, ..ideal };
                let cost = (ix.abs() + iz.abs()) as f64;
                cands.push((cost, pose));
            }
        }
        cands.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut last = None;
        let mut tried = 0;
        for (_, pose) in cands {
            if self.stance_ik(&pose, &self.state.q, p.joint_limit_guard_rad).is_err() {
                continue;
            }
            tried += 1;
            match self.try_body_move(phase, "settle the body over the four tracks".into(), pose) {
                Ok(s) => {
                    self.accept(s);
                    return Ok(());
                }
                Err(e) => last = Some(e),
            }
            if tried >= MAX_VALIDATED_CANDIDATES {
                break;
            }
        }
        Err(last.unwrap_or(GaitError::NoSafeMove { phase, what: "no level body pose over the four tracks is reachable".into() }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::robot::TrackHold;
    use crate::negotiation::Gait;

    #[test]
    fn a_track_stood_on_its_ankle_roller_keeps_that_roller_and_its_slope_while_the_body_moves() {
        // Second method: the legs' chain FK of the plan's samples, every 10 ms. The roller the
        // rear left track stands on must not move in the world, neither while the track turns
        // onto it nor while the body moves after; the track's slope must stay what was asked;
        // the margin must count that roller as the leg's contact, not the raised tip.
        let robot = GaitRobot::load_default().unwrap();
        let params = GaitParams::load_default().unwrap();
        let step = Step::new(0.098, 5.0).unwrap();
        let mut pl = Planner::new(&robot, &params, step, robot.home_state(0.0));
        let leg = 2; // RL
        let tip_rise = 0.5;
        let roller0 = pl.state.body.isometry() * robot.legs[leg].frames(&pl.state.q[leg]).ankle();
        pl.stand_on_ankle_roller("t", "RL onto its ankle roller".into(), leg, tip_rise).unwrap();
        assert_eq!(pl.state.track[leg], TrackHold::OnAnkleRoller(tip_rise));
        let to = BodyPose { x: 0.03, z: pl.state.body.z - 0.01, pitch: 0.05, ..pl.state.body };
        pl.body_move("t", "body forward, down and nose up".into(), to).unwrap();
        let plan = pl.into_plan(Gait::WholeBody, 0.0);
        let r = robot.roller_radius_m;
        let mut n = 0;
        let mut t = 0.0;
        while t <= plan.duration_s {
            let s = plan.sample(&robot, t).unwrap();
            let f = robot.legs[leg].frames(&s.q[leg]);
            let iso = s.body.isometry();
            let (roller, tip) = (iso * f.ankle(), iso * f.tip);
            assert!((roller - roller0).norm() < 1e-6, "t {t:.2}: roller moved {:.2e} m", (roller - roller0).norm());
            if t >= plan.segments[0].duration_s {
                let rise = (tip.z - roller.z) / (tip - roller).norm();
                assert!((rise - tip_rise).abs() < 1e-6, "t {t:.2}: slope {rise}");
                assert!(tip.z > r + 0.05, "t {t:.2}: tip at {:.3} m", tip.z);
                let contacts = robot.contacts(&s.body, &robot.frames(&s.q), &s.stance, &step);
                let of_leg: Vec<_> = contacts.iter().filter(|(i, _)| *i == leg).map(|(_, p)| *p).collect();
                assert!(of_leg.len() == 1 && (of_leg[0] - roller).norm() < 1e-9, "t {t:.2}: RL contacts {of_leg:?}");
            }
            n += 1;
            t += 0.01;
        }
        assert!(n > 100, "{n} samples");
    }
}
