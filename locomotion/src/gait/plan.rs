//! A planned gait: a timed sequence of body moves and swing moves, validated when it was
//! built, and sampled at any time for joint targets (position, velocity, acceleration).
//!
//! - Body move: the body pose follows a rest-to-rest quintic time law
//!   s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (τ = t / T) between two poses, every standing leg's angles
//!   solved by inverse kinematics at each instant with its anchor (the tip, or the ankle roller
//!   of a track standing on it) fixed in the world (thesis 7.3.1, the robot as a parallel
//!   manipulator).
//! - Swing move: one leg's joints follow quintic trajectories (eq. 5.41-5.52) through knots
//!   (lift, carry, place), at rest at each knot; the body and the other legs hold.

use crate::negotiation::Gait;
use crate::trajectory::{JointState, Quintic};

use super::GaitError;
use super::leg::LegAngles;
use super::robot::{BodyPose, GaitRobot, GaitState};
use super::terrain::Step;

/// What a segment does.
#[derive(Debug, Clone, PartialEq)]
pub enum Motion {
    Body {
        from: BodyPose,
        to: BodyPose,
    },
    /// `in_contact`: the leg keeps its contact while it moves (a track turning about an end
    /// roller that stays down): it counts as standing, and its rollers that touch the
    /// terrain as support.
    Swing {
        leg: usize,
        knots: Vec<LegAngles>,
        durations: Vec<f64>,
        trajectories: Vec<[Quintic; 4]>,
        in_contact: bool,
    },
}

/// One move of the plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Thesis phase label: "1a" .. "1c", "1d" (the front-on-end sequence's front steps onto
    /// their ankle rollers), "2a" .. "2e", "3", "end".
    pub phase: &'static str,
    pub description: String,
    pub start_s: f64,
    pub duration_s: f64,
    pub start: GaitState,
    pub end: GaitState,
    pub motion: Motion,
    /// Smallest stability margin over the validation samples [m].
    pub min_margin_m: f64,
    /// Validation samples (local time [s], angles) of a body move: IK warm starts.
    pub(crate) samples: Vec<(f64, [LegAngles; 4])>,
}

impl Segment {
    /// A leg move (the other kind is a body move).
    pub fn is_swing(&self) -> bool {
        matches!(self.motion, Motion::Swing { .. })
    }
}

/// The gait's state at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitSample {
    pub t_s: f64,
    pub body: BodyPose,
    /// Angles [rad], rates [rad/s], accelerations [rad/s²] of (abduction, flexion, knee, ankle) per leg.
    pub q: [LegAngles; 4],
    pub qd: [LegAngles; 4],
    pub qdd: [LegAngles; 4],
    pub stance: [bool; 4],
    pub segment: usize,
    pub phase: &'static str,
    /// Fraction of the plan's duration done.
    pub progress: f64,
}

/// A validated gait.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub gait: Gait,
    pub step: Step,
    pub segments: Vec<Segment>,
    pub duration_s: f64,
    pub min_margin_m: f64,
    /// Time the rear legs start to negotiate the step (start of phase 3) [s]; the
    /// rear-body energy window (thesis 9.1) starts here.
    pub rear_start_s: f64,
    /// Whole-body gait: where the rest is planned again from the measured state [s], the
    /// start of phase 2's last rear pair (see [`super::Walk`]). Walked open loop, the
    /// robot slides a few millimetres on its tracks over the minutes of phases 1 and 2
    /// (2 h_t from the state after a long push: 7.6 mm forward by phase 3), and the rear
    /// tracks, whose ankle rollers stop `terrain_clearance_m` short of the riser, then rub
    /// up the riser and catch its edge in phase 3.
    pub replan_at_s: Option<f64>,
}

/// s(τ), s'(τ), s''(τ) of the rest-to-rest quintic time law.
pub fn time_law(tau: f64) -> (f64, f64, f64) {
    let t = tau.clamp(0.0, 1.0);
    let s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
    let ds = 30.0 * t * t * (1.0 - t) * (1.0 - t);
    let dds = 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t);
    (s, ds, dds)
}

/// Peak of |s''| of the time law: 10 √3 / 3 (at τ = 1/2 ∓ √3/6).
pub const TIME_LAW_PEAK_ACC: f64 = 5.773502691896258;

impl Plan {
    /// Body pose and angles at local time `t` of a body move, stance legs by IK.
    fn body_at(&self, robot: &GaitRobot, seg: &Segment, t: f64, guard: f64) -> Result<(BodyPose, [LegAngles; 4]), GaitError> {
        let Motion::Body { from, to } = &seg.motion else { unreachable!() };
        let (s, _, _) = time_law(t / seg.duration_s);
        let pose = from.lerp(to, s);
        let guess = seg.samples.iter().rev().find(|(ts, _)| *ts <= t).map(|(_, q)| *q).unwrap_or(seg.start.q);
        let anchors = robot.anchors_world(&seg.start);
        let inv = pose.isometry().inverse();
        let mut q = seg.start.q;
        for i in 0..4 {
            if seg.start.stance[i] {
                match robot.solve_stance(i, seg.start.track[i], &(inv * anchors[i]), pose.pitch, &guess[i], guard) {
                    Ok(v) => q[i] = v,
                    // Between two validated samples the solver may stall where a leg is
                    // nearly stretched: blend the two validated neighbours (they are one
                    // `check_step_s` apart) rather than stop the gait.
                    Err(_) => q[i] = Self::blend_samples(seg, t)[i],
                }
            }
        }
        Ok((pose, q))
    }

    /// Linear blend of the validation samples around local time `t`.
    fn blend_samples(seg: &Segment, t: f64) -> [LegAngles; 4] {
        let k = seg.samples.iter().position(|(ts, _)| *ts > t).unwrap_or(seg.samples.len() - 1).max(1);
        let (ta, qa) = seg.samples[k - 1];
        let (tb, qb) = seg.samples[k];
        let s = if tb > ta { ((t - ta) / (tb - ta)).clamp(0.0, 1.0) } else { 0.0 };
        let mut q = qa;
        for i in 0..4 {
            for j in 0..4 {
                q[i][j] += s * (qb[i][j] - qa[i][j]);
            }
        }
        q
    }

    /// The gait at time `t` [s] (clamped to the plan).
    pub fn sample(&self, robot: &GaitRobot, t: f64) -> Result<GaitSample, GaitError> {
        if !t.is_finite() {
            return Err(GaitError::NotFinite("sample time"));
        }
        let t = t.clamp(0.0, self.duration_s);
        let k = self.segments.iter().position(|s| t < s.start_s + s.duration_s).unwrap_or(self.segments.len() - 1);
        let seg = &self.segments[k];
        let local = (t - seg.start_s).clamp(0.0, seg.duration_s);
        let zero = [[0.0; 4]; 4];
        let (body, q, qd, qdd) = match &seg.motion {
            Motion::Body { .. } => {
                let (body, q) = self.body_at(robot, seg, local, -0.01)?;
                // Rates by central differences of the IK along the time law (h = 2 ms).
                let h = 2e-3;
                let (_, qm) = self.body_at(robot, seg, (local - h).max(0.0), -0.01)?;
                let (_, qp) = self.body_at(robot, seg, (local + h).min(seg.duration_s), -0.01)?;
                let (tm, tp) = ((local - h).max(0.0), (local + h).min(seg.duration_s));
                let mut qd = zero;
                let mut qdd = zero;
                for i in 0..4 {
                    for j in 0..4 {
                        qd[i][j] = (qp[i][j] - qm[i][j]) / (tp - tm);
                        qdd[i][j] = (qp[i][j] - 2.0 * q[i][j] + qm[i][j]) / (h * h);
                    }
                }
                if local < h || local > seg.duration_s - h {
                    qdd = zero; // the time law starts and ends at rest with zero acceleration
                }
                (body, q, qd, qdd)
            }
            Motion::Swing { leg, durations, trajectories, .. } => {
                let mut q = seg.start.q;
                let mut qd = zero;
                let mut qdd = zero;
                let mut t0 = 0.0;
                for (d, traj) in durations.iter().zip(trajectories) {
                    if local <= t0 + d || std::ptr::eq(traj, trajectories.last().unwrap()) {
                        let tl = (local - t0).clamp(0.0, *d);
                        for j in 0..4 {
                            let JointState { pos, vel, acc } = traj[j].at(tl).map_err(GaitError::Trajectory)?;
                            q[*leg][j] = pos;
                            qd[*leg][j] = vel;
                            qdd[*leg][j] = acc;
                        }
                        break;
                    }
                    t0 += d;
                }
                (seg.start.body, q, qd, qdd)
            }
        };
        let stance = match &seg.motion {
            Motion::Swing { leg, in_contact, .. } => {
                let mut s = seg.start.stance;
                s[*leg] = *in_contact;
                s
            }
            _ => seg.start.stance,
        };
        Ok(GaitSample {
            t_s: t,
            body,
            q,
            qd,
            qdd,
            stance,
            segment: k,
            phase: seg.phase,
            progress: if self.duration_s > 0.0 { t / self.duration_s } else { 1.0 },
        })
    }

    /// The state at the end of the plan.
    pub fn final_state(&self) -> GaitState {
        self.segments.last().map(|s| s.end).expect("a plan has segments")
    }

    /// Duration of each thesis phase label, in order of first appearance [s].
    pub fn phase_durations(&self) -> Vec<(&'static str, f64)> {
        let mut out: Vec<(&'static str, f64)> = Vec::new();
        for s in &self.segments {
            match out.iter_mut().find(|(p, _)| *p == s.phase) {
                Some((_, d)) => *d += s.duration_s,
                None => out.push((s.phase, s.duration_s)),
            }
        }
        out
    }
}
