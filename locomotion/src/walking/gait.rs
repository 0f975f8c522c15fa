//! The peristaltic step-climbing gait of one leg, thesis 5.2 (Fig. 5-3):
//! - wheel stepping phase (body fixed, Fig. 5-3b): the wheel goes from position 1 (on the
//!   ground under the hip) up to position 2 (its bottom at the step height, plus a small
//!   clearance) and forward to position 3 (standing on the step); the chain is the leg on the
//!   fixed body, [`crate::chains::walking_leg`];
//! - body moving phase (wheel fixed, Fig. 5-3c): the wheel is the fixed base, and the hip,
//!   carrying this leg's share of the body, moves up by h and forward until it is above the
//!   wheel again in the leg's starting shape; the chain is the same leg reversed (wheel axle
//!   → knee → hip → body share), the body kept level.
//!
//! Paths: the thesis gives the end positions by inverse kinematics and joins them by
//! quintics (eq. 5.41-5.52). Interpolating the joint angles directly made the wheel sag
//! 3 cm below the straight line between positions 2 and 3 (into the step top) and, at
//! h = 4 r_w, swing 24 cm into the riser. So each segment here is a straight line in
//! Cartesian space (wheel centre in the stepping phase, hip in the body phase) travelled
//! with a rest-to-rest quintic time scaling s(t) from 0 to 1 (eq. 5.41-5.52 on s), and the
//! joint angles, rates and accelerations come from the inverse kinematics and its Jacobian
//! at every instant ([`super::ik::rates`]). The joints still start and stop at rest with
//! zero acceleration, as the quintics of 5.2 make them. The knee stays on the branch it
//! starts on (behind the hip-wheel line), so the angles are continuous.

use nalgebra::{Isometry3, Matrix3, Unit, Vector3};

use super::ik::{self, LegAngles};
use super::params::WalkingParams;
use crate::chains::walking_leg::WalkingLegParams;
use crate::model::{ChainLink, JointKind, SerialChain};

/// Wheel-centre positions of the stepping phase and hip positions of the body phase, in
/// the frame G (x forward, z up, ground at z = 0) [m], with the joint angles there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitPlan {
    /// Step height h [m].
    pub height: f64,
    /// Hip at the start and at the end of the cycle [m].
    pub hip_start: [f64; 2],
    pub hip_end: [f64; 2],
    /// Wheel centre at positions 1, 2, 3 [m].
    pub wheel: [[f64; 2]; 3],
    /// (q_hip, q_knee) at positions 1, 2, 3 (body fixed) [rad].
    pub q: [LegAngles; 3],
    /// Sign of q_knee on the branch the gait uses (±1).
    pub knee_sign: f64,
    /// Reversed-chain angles (ankle, knee, hip) at the start and end of the body phase [rad].
    pub body_start: [f64; 3],
    pub body_end: [f64; 3],
}

/// Angles of the reversed chain for forward-chain angles `q` with the body level:
/// the link-2 absolute angle, then the relative angles back up the leg.
pub fn reversed(q: LegAngles) -> [f64; 3] {
    [q[0] + q[1], -q[1], -q[0]]
}

/// Plan the gait for a step of height `height` [m].
pub fn plan(leg: &WalkingLegParams, p: &WalkingParams, height: f64) -> Result<GaitPlan, ik::IkError> {
    let rw = leg.wheel_radius_m;
    let (l1, l2) = (leg.link1_length(), leg.link2_length());
    let hip_start = [p.hip_x_m, leg.body_height()];
    let w1 = [p.hip_x_m, rw];
    let w2 = [p.hip_x_m + p.lift_forward_m, height + rw + p.lift_clearance_m];
    let w3 = [leg.step_distance() + p.place_past_riser_m, height + rw];
    // The hip ends where the leg has its starting shape again, now on the step.
    let hip_end = [w3[0] + (hip_start[0] - w1[0]), w3[1] + (hip_start[1] - w1[1])];
    let knee_sign = ik::inverse(l1, l2, w1[0] - hip_start[0], w1[1] - hip_start[1])?[1].signum();
    let rel = |w: [f64; 2], hip: [f64; 2]| ik::inverse_branch(l1, l2, w[0] - hip[0], w[1] - hip[1], knee_sign);
    let q = [rel(w1, hip_start)?, rel(w2, hip_start)?, rel(w3, hip_start)?];
    let q_end = rel(w3, hip_end)?;
    Ok(GaitPlan { height, hip_start, hip_end, wheel: [w1, w2, w3], q, knee_sign, body_start: reversed(q[2]), body_end: reversed(q_end) })
}

/// The reversed leg of the body moving phase: base at the wheel axle (the wheel stands
/// still on the step), joint `ankle` turns link 2 about the axle (the wheel motor holds it),
/// then `knee`, then `hip` carrying the body share as a point mass at the hip (the body does
/// not rotate, so its inertia does no work). Same link masses, lengths and inertias as
/// [`WalkingLegParams::chain`]; all axes +y, links along +z at zero angles.
pub fn body_chain(leg: &WalkingLegParams, body_mass: f64) -> SerialChain {
    let up = Vector3::z();
    let y = Unit::new_normalize(Vector3::y());
    let (l1, l2) = (leg.link1_length(), leg.link2_length());
    let rod = |joint: &str, link: &str, origin_z: f64, length: f64, mass: f64| leg.rod(joint, link, origin_z, length, mass, up);
    SerialChain {
        base_link: "wheel_on_step".into(),
        links: vec![
            rod("ankle", "link2", 0.0, l2, leg.link2_mass_kg),
            rod("knee", "link1", l2, l1, leg.link1_mass_kg),
            ChainLink {
                joint_name: "hip".into(),
                link_name: "body_share".into(),
                kind: JointKind::Continuous,
                origin: Isometry3::translation(0.0, 0.0, l1),
                axis: y,
                mass: body_mass,
                com: Vector3::zeros(),
                inertia: Matrix3::zeros(),
            },
        ],
    }
}

/// Distance from the wheel centre `c` [m] to the step block {x ≥ d, 0 ≤ z ≤ h} minus the
/// wheel radius [m]: negative when the wheel would cut into the step.
pub fn step_clearance(c: [f64; 2], riser_x: f64, height: f64, rw: f64) -> f64 {
    let dx = (riser_x - c[0]).max(0.0);
    let dz = (c[1] - height).max(0.0);
    let inside = c[0] >= riser_x && c[1] <= height;
    if inside { -rw - (c[0] - riser_x).min(height - c[1]) } else { dx.hypot(dz) - rw }
}

/// A straight line from `from` to `to` [m] travelled in `duration` [s] with the
/// rest-to-rest quintic time scaling of eq. 5.41-5.52.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    pub from: [f64; 2],
    pub to: [f64; 2],
    pub scaling: crate::trajectory::Quintic,
}

impl Line {
    pub fn new(from: [f64; 2], to: [f64; 2], duration: f64) -> Result<Self, crate::trajectory::TrajectoryError> {
        use crate::trajectory::{JointState, Quintic};
        Ok(Line { from, to, scaling: Quintic::new(JointState::at_rest(0.0), JointState::at_rest(1.0), duration)? })
    }

    /// Position [m], velocity [m/s], acceleration [m/s²] at local time `t` [s].
    pub fn at(&self, t: f64) -> Result<[[f64; 2]; 3], crate::trajectory::TrajectoryError> {
        let s = self.scaling.at(t.clamp(0.0, self.scaling.duration))?;
        let d = [self.to[0] - self.from[0], self.to[1] - self.from[1]];
        Ok([[self.from[0] + s.pos * d[0], self.from[1] + s.pos * d[1]], [s.vel * d[0], s.vel * d[1]], [s.acc * d[0], s.acc * d[1]]])
    }
}
