//! The ROS-free simulated world of Cricket (issue 5), in rapier3d.
//!
//! - [`world`]: the robot from `urdf/cricket.urdf` as multibodies (one per leg) on a floor with an
//!   optional step, 2 ms steps, the floor's and the step's own friction (0.87 by default, thesis 7.4),
//!   home pose of thesis 7.2.
//! - [`control`]: PD + feed-forward joint drivers and track speed loops, ending in the
//!   library's DC motor (`MotorParams::operating_point`, eq. 4.3-4.7).
//! - [`belt`]: the track model.
//! - [`energy`], [`events`], [`watchdog`], [`config`], [`urdf_check`], [`load`],
//!   [`scenario`] (rolling study and bench runs).
//!
//! # Why a conveyor belt and not rollers
//!
//! The thesis modelled each track as five rollers in V-REP (7.1.3). On this engine,
//! measured (see `shared/notes/platform-facts.md`): rollers on velocity-motor joints
//! jammed at a step face with one solver substep and needed four to climb 0.1 m, their
//! motor torques did not add up to the traction (40-70 % off), and they ran at 18-50 k
//! steps/s on a 5-body rig. One conveyor collider per track, whose contacts get the belt's
//! surface velocity, gave the drive force and power exactly from the contact impulses
//! with one substep (drive power = m g v sin α within 0.03 % on slopes), pushes on a step
//! edge with its front face, and ran at 150-190 k steps/s. The energy the transition
//! method decides on must be right, so the belt it is.
//!
//! # Why the leg torques are applied as body torques on a multibody
//!
//! Rapier's multibody joint motors never report the impulse they applied, and impulse
//! joints sag with one substep. A multibody link's external torques enter its dynamics
//! through the body Jacobians, so applying +τ a to the child and −τ a to the parent of a
//! revolute joint with axis a is exactly the generalized force τ on that joint and zero on
//! every other one. The torque the solver applies is then the motor's operating-point
//! torque by construction, and the published current and voltage are the same numbers.

pub mod belt;
pub mod config;
pub mod control;
pub mod energy;
pub mod events;
pub mod load;
pub mod scenario;
pub mod urdf_check;
pub mod watchdog;
pub mod world;

pub use config::{Friction, SimParams};
pub use control::JointTarget;
pub use world::{BodyState, ContactReading, JointReading, MotorReading, SimNotice, World, WorldSpec};

/// A sim failure the user can act on, in one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    #[error("URDF {0}")]
    Urdf(String),
    #[error("sim parameter: {0}")]
    Param(String),
    #[error("command refused: {0}")]
    Command(String),
}
