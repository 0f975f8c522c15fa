//! Gait parameters, `params/gait.yaml` section `gait`. Every number is documented there.

use serde::Deserialize;

use crate::params::{ParamError, load_default};

use super::GaitError;

/// Parameters of the climbing gaits (thesis chapter 8). Lengths [m], angles [rad], times [s].
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitParams {
    pub safety_margin_m: f64,
    pub target_margin_m: f64,
    pub front_stride_phase1_m: f64,
    pub front_stride_m: f64,
    pub rear_stride_m: f64,
    pub extra_spread_m: f64,
    pub front_landing_past_riser_m: f64,
    pub rear_landing_past_riser_m: f64,
    pub rear_swing_outward_m: f64,
    pub rear_tilt_rad: f64,
    pub front_tip_rise: f64,
    pub rear_stride_front_on_end_m: f64,
    pub front_on_end_max_height_m: f64,
    pub swing_clearance_m: f64,
    pub terrain_clearance_m: f64,
    pub joint_acceleration_rad_per_s2: f64,
    pub body_acceleration_m_per_s2: f64,
    pub min_body_move_s: f64,
    pub max_body_pitch_rad: f64,
    pub pitch_step_rad: f64,
    pub max_body_shift_x_m: f64,
    pub max_body_shift_z_m: f64,
    pub max_body_shift_y_m: f64,
    pub search_step_m: f64,
    pub sideways_shift_min_height_m: f64,
    pub check_step_s: f64,
    pub joint_limit_guard_rad: f64,
    pub start_gap_m: f64,
    pub calibration_approach_speed_m_per_s: f64,
    pub calibration_settle_s: f64,
    pub calibration_hold_s: f64,
    pub calibration_timeout_s: f64,
    pub calibration_leg_saturation_warn_share: f64,
    pub planning_threads: usize,
}

impl GaitParams {
    /// `params/gait.yaml` of this repository.
    pub fn load_default() -> Result<Self, GaitError> {
        let set = load_default("gait.yaml", "/cricket_gait").map_err(GaitError::Param)?;
        let p: GaitParams = set.section("gait").map_err(GaitError::Param)?;
        p.validate()?;
        Ok(p)
    }

    /// Every value finite; lengths, times and steps positive where zero makes no sense.
    pub fn validate(&self) -> Result<(), GaitError> {
        if self.planning_threads == 0 {
            return Err(GaitError::Param(ParamError::Invalid {
                name: "gait.planning_threads".into(),
                message: "must be at least 1, got 0".into(),
            }));
        }
        if !self.extra_spread_m.is_finite() {
            return Err(GaitError::Param(ParamError::Invalid {
                name: "gait.extra_spread_m".into(),
                message: format!("must be a finite number, got {}", self.extra_spread_m),
            }));
        }
        let positive = [
            ("safety_margin_m", self.safety_margin_m),
            ("front_stride_phase1_m", self.front_stride_phase1_m),
            ("front_stride_m", self.front_stride_m),
            ("rear_stride_m", self.rear_stride_m),
            ("rear_stride_front_on_end_m", self.rear_stride_front_on_end_m),
            ("front_landing_past_riser_m", self.front_landing_past_riser_m),
            ("rear_landing_past_riser_m", self.rear_landing_past_riser_m),
            ("swing_clearance_m", self.swing_clearance_m),
            ("joint_acceleration_rad_per_s2", self.joint_acceleration_rad_per_s2),
            ("body_acceleration_m_per_s2", self.body_acceleration_m_per_s2),
            ("min_body_move_s", self.min_body_move_s),
            ("pitch_step_rad", self.pitch_step_rad),
            ("search_step_m", self.search_step_m),
            ("check_step_s", self.check_step_s),
            ("calibration_approach_speed_m_per_s", self.calibration_approach_speed_m_per_s),
            ("calibration_timeout_s", self.calibration_timeout_s),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(GaitError::Param(ParamError::Invalid {
                    name: format!("gait.{name}"),
                    message: format!("must be a positive finite number, got {v}"),
                }));
            }
        }
        let non_negative = [
            ("target_margin_m", self.target_margin_m),
            ("rear_swing_outward_m", self.rear_swing_outward_m),
            ("rear_tilt_rad", self.rear_tilt_rad),
            ("front_tip_rise", self.front_tip_rise),
            ("front_on_end_max_height_m", self.front_on_end_max_height_m),
            ("terrain_clearance_m", self.terrain_clearance_m),
            ("max_body_pitch_rad", self.max_body_pitch_rad),
            ("max_body_shift_x_m", self.max_body_shift_x_m),
            ("max_body_shift_z_m", self.max_body_shift_z_m),
            ("max_body_shift_y_m", self.max_body_shift_y_m),
            ("sideways_shift_min_height_m", self.sideways_shift_min_height_m),
            ("joint_limit_guard_rad", self.joint_limit_guard_rad),
            ("start_gap_m", self.start_gap_m),
            ("calibration_settle_s", self.calibration_settle_s),
            ("calibration_hold_s", self.calibration_hold_s),
            ("calibration_leg_saturation_warn_share", self.calibration_leg_saturation_warn_share),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(GaitError::Param(ParamError::Invalid {
                    name: format!("gait.{name}"),
                    message: format!("must be a finite number >= 0, got {v}"),
                }));
            }
        }
        if self.front_tip_rise >= 1.0 {
            return Err(GaitError::Param(ParamError::Invalid {
                name: "gait.front_tip_rise".into(),
                message: format!("is the sine of a slope, below 1, got {}", self.front_tip_rise),
            }));
        }
        Ok(())
    }
}
