//! Parameters of the walking gait (`params/walking.yaml`) and the walking model's errors.

use serde::Deserialize;

use crate::dynamics::DynamicsError;
use crate::motor::MotorParamError;
use crate::trajectory::TrajectoryError;

use super::ik::IkError;

/// The gait's free choices; each field's file comment says why its value.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkingParams {
    /// Hip x in the frame G [m].
    pub hip_x_m: f64,
    /// Forward offset of position 2 from position 1 [m].
    pub lift_forward_m: f64,
    /// Wheel bottom above the step top at position 2 [m].
    pub lift_clearance_m: f64,
    /// Position 3 past the riser [m].
    pub place_past_riser_m: f64,
    /// Share of t_w for the wheel stepping phase, and of that for the lift [-].
    pub stepping_time_share: f64,
    pub lift_time_share: f64,
    /// Body mass moved by this leg in the body moving phase [kg].
    pub body_share_mass_kg: f64,
    /// Samples per segment for Simpson's rule (even) [-].
    pub samples_per_segment: usize,
    /// g [m/s²]: not in the file, [`crate::params::gravity_m_s2`] (set by the loader).
    #[serde(skip)]
    pub gravity_m_per_s2: f64,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WalkingError {
    #[error("walking parameter `{field}` = {value}: {why}")]
    BadParam { field: &'static str, value: f64, why: &'static str },
    #[error("walking model: {0}")]
    Params(String),
    #[error("walking model: {0}")]
    Motor(#[from] MotorParamError),
    #[error("step height {0} m: must be finite and >= 0")]
    BadHeight(f64),
    #[error("walking time {0} s: must be finite and > 0")]
    BadTime(f64),
    #[error("walking model: {0}")]
    Ik(#[from] IkError),
    #[error("walking model: {0}")]
    Trajectory(#[from] TrajectoryError),
    #[error("walking model: {0}")]
    Dynamics(#[from] DynamicsError),
}

impl From<crate::params::ParamError> for WalkingError {
    fn from(e: crate::params::ParamError) -> Self {
        WalkingError::Params(e.to_string())
    }
}

impl WalkingParams {
    pub fn validate(&self) -> Result<(), WalkingError> {
        for (field, value) in [
            ("lift_forward_m", self.lift_forward_m),
            ("lift_clearance_m", self.lift_clearance_m),
            ("place_past_riser_m", self.place_past_riser_m),
            ("body_share_mass_kg", self.body_share_mass_kg),
        ] {
            if !value.is_finite() || value < 0.0 {
                return Err(WalkingError::BadParam { field, value, why: "must be finite and >= 0" });
            }
        }
        if !self.hip_x_m.is_finite() {
            return Err(WalkingError::BadParam { field: "hip_x_m", value: self.hip_x_m, why: "must be finite" });
        }
        for (field, value) in [("stepping_time_share", self.stepping_time_share), ("lift_time_share", self.lift_time_share)] {
            if !(value > 0.0 && value < 1.0) {
                return Err(WalkingError::BadParam { field, value, why: "must be strictly between 0 and 1" });
            }
        }
        if !(self.gravity_m_per_s2.is_finite() && self.gravity_m_per_s2 > 0.0) {
            return Err(WalkingError::BadParam { field: "gravity_m_per_s2", value: self.gravity_m_per_s2, why: "must be > 0" });
        }
        if self.samples_per_segment < 2 || !self.samples_per_segment.is_multiple_of(2) {
            return Err(WalkingError::BadParam {
                field: "samples_per_segment",
                value: self.samples_per_segment as f64,
                why: "must be even and >= 2 (Simpson's rule)",
            });
        }
        Ok(())
    }
}
