//! Leg kinematics of Cricket (thesis 7.3.1, Appendix C), one algorithm per file:
//! - [`dh`]: D-H forward kinematics, the generic transform of eq. 7.2, their product and the
//!   closed form of eq. 7.7 / 7.8, and [`dh::DhLeg`] tying the D-H table to a URDF leg;
//! - [`chain_fk`]: forward kinematics along any [`crate::model::SerialChain`], every link's
//!   pose, allocation-free with a preallocated workspace;
//! - [`frames`]: every joint's child-in-parent pose for a joint state (the tf tree);
//! - [`ik`]: closed-form inverse kinematics of Appendix C (θ4 fixed, θ1 = 0) and its
//!   generalisation to a track at a given world slope (the gait's level belt), all branches.
pub mod chain_fk;
pub mod dh;
pub mod frames;
pub mod ik;

use crate::model::ModelError;
use crate::params::ParamError;

/// What can go wrong in the kinematics; every message is one line.
#[derive(Debug, thiserror::Error)]
pub enum KinematicsError {
    #[error("{given} joint values given, the chain has {expected} joints")]
    WrongLength { given: usize, expected: usize },
    #[error("joint `{joint}`: value {value} is not finite")]
    NotFinite { joint: String, value: f64 },
    #[error("target {0} is not finite")]
    NonFiniteTarget(String),
    #[error("D-H parameters: {0}")]
    BadDh(String),
    #[error("joint `{joint}` does not follow the D-H table: {why}")]
    NotDh { joint: String, why: String },
    #[error("{0}")]
    Model(#[from] ModelError),
    #[error("{0}")]
    Params(#[from] ParamError),
    #[error("target out of the leg's workspace: {0}")]
    Unreachable(String),
    #[error("target is at a singular configuration: {0}")]
    Singular(String),
    #[error("no inverse kinematics solution within the joint limits: {0}")]
    OutsideLimits(String),
}
