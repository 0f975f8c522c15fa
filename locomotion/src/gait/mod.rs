//! The climbing gaits of thesis chapter 8, ROS-free: from the step (height, riser position)
//! and the robot model, a validated, timed sequence of body moves and leg swings.
//!
//! - [`params`]: `params/gait.yaml` (strides, margins, accelerations, search ranges).
//! - [`leg`]: one leg's tip FK / IK with the ankle held (7.3.1, Appendix C).
//! - [`robot`]: body pose, gait state, whole-robot centre of mass, terrain clearance.
//! - the static stability margin S_SM (8.1) is [`crate::stability`]'s.
//! - [`terrain`]: the step.
//! - [`planner`]: body-first move building with validation and the body-pose search.
//! - [`plan`]: the timed plan and its sampling (quintic swings, eq. 5.41-5.52).
//! - [`swing`]: a swing's timing, one time law over its path at the joint acceleration limit.
//! - [`climbing`]: the whole-body (8.2) and rear-body (8.3) sequences.
//! - [`statics`]: contact forces and joint torques of a stance, their use of the leg motors.
//! - [`predict`]: the energy a plan will draw, from the model alone (statics, DeNOC, eq. 6.3).
//! - [`control`]: joint targets from a plan, and the gait state / margin measured back.
//! - [`walk`]: walking a plan with its one closed-loop point (the rest re-planned from the
//!   measured state before phase 2's last rear pair).
//! - [`run`]: a walk under supervision, the gait node's and the calibration's shared rules
//!   (targets, measured margin, fail, done, re-plan).
//! - [`zmp`]: how far a plan's accelerations move the centre of pressure off the static one.
pub mod climbing;
pub mod control;
pub mod leg;
pub mod params;
pub mod plan;
pub mod planner;
pub mod predict;
pub mod robot;
pub mod run;
pub mod statics;
pub mod swing;
pub mod terrain;
pub mod walk;
pub mod zmp;

pub use climbing::{plan_rear_body, plan_whole_body, plan_whole_body_rest, rear_body_start, whole_body_start};
pub use params::GaitParams;
pub use plan::{GaitSample, Plan};
pub use robot::{BodyPose, GaitRobot, GaitState, TrackHold};
pub use run::{GaitRun, Verdict};
pub use terrain::Step;
pub use walk::Walk;

use crate::model::{Leg, ModelError};
use crate::params::ParamError;
use crate::trajectory::TrajectoryError;

/// Why a gait cannot be planned or sampled. Every planning error happens before the robot
/// moves: a plan is validated whole before it is handed out.
#[derive(Debug, thiserror::Error)]
pub enum GaitError {
    #[error("gait parameters: {0}")]
    Param(ParamError),
    #[error("robot model: {0}")]
    Model(ModelError),
    #[error("robot geometry: {0}")]
    Geometry(String),
    #[error("{0} is not finite")]
    NotFinite(&'static str),
    #[error("bad step: {0}")]
    BadStep(String),
    #[error("cannot start the gait: {0}")]
    BadStart(String),
    #[error("step of {height_m:.3} m is too high: a leg's tip reaches {reach_m:.3} m vertically at most")]
    StepTooHigh { height_m: f64, reach_m: f64 },
    #[error("{leg} tip target ({:.3}, {:.3}, {:.3}) m is out of reach", target[0], target[1], target[2])]
    Unreachable { leg: Leg, target: [f64; 3] },
    #[error("{leg} {joint} would be at {value:.3} rad, outside [{lower:.3}, {upper:.3}] rad less the guard")]
    JointLimit { leg: Leg, joint: &'static str, value: f64, lower: f64, upper: f64 },
    #[error("phase {phase}: no safe move for {what}")]
    NoSafeMove { phase: &'static str, what: String },
    #[error("trajectory: {0}")]
    Trajectory(TrajectoryError),
}

/// The robot, the parameters and the whole-body plan for an h_t step 1 m ahead, from the
/// shipped URDF and `params/gait.yaml` (the tests' common start).
#[cfg(test)]
pub(crate) fn ht_plan() -> (GaitRobot, GaitParams, Plan) {
    let robot = GaitRobot::load_default().unwrap();
    let params = GaitParams::load_default().unwrap();
    let plan = plan_at_ht(&robot, &params);
    (robot, params, plan)
}

/// The whole-body plan with `params` for an h_t step 1 m ahead, from the nominal start.
#[cfg(test)]
pub(crate) fn plan_at_ht(robot: &GaitRobot, params: &GaitParams) -> Plan {
    plan_whole_body(robot, params, whole_body_start(robot, params, 1.0), Step::new(0.098, 1.0).unwrap()).unwrap()
}

/// `params` with the front-on-end sequence off (`front_tip_rise` 0): the level-track sequence
/// the steps above 1.25 h_t walk, with its re-plan point, at any height.
#[cfg(test)]
pub(crate) fn level_tracks(params: GaitParams) -> GaitParams {
    GaitParams { front_tip_rise: 0.0, ..params }
}

/// [`ht_plan`] of the level-track sequence ([`level_tracks`]).
#[cfg(test)]
pub(crate) fn ht_level_plan() -> (GaitRobot, GaitParams, Plan) {
    let robot = GaitRobot::load_default().unwrap();
    let params = level_tracks(GaitParams::load_default().unwrap());
    let plan = plan_at_ht(&robot, &params);
    (robot, params, plan)
}
