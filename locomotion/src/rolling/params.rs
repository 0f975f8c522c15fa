//! Parameters of the one-wheel rolling model (thesis ch. 4), read from `params/rolling.yaml`,
//! and the typed errors of the model.

use std::path::Path;

use serde::Deserialize;

use crate::motor::{MotorParamError, MotorParams};
use crate::ode::OdeError;
use crate::params::{ParamError, ParamSet};

/// Every constant of the one-wheel model. SI units; each field's file comment says where the
/// number comes from.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollingParams {
    /// Wheel radius r_w [m].
    pub wheel_radius_m: f64,
    /// One wheel's share M of the vehicle mass [kg].
    pub mass_kg: f64,
    /// Wheel inertia I about its axle [kg m²].
    pub wheel_inertia_kg_m2: f64,
    /// Contact spring k [N/m].
    pub stiffness_n_per_m: f64,
    /// Contact damper c [N s/m].
    pub damping_n_s_per_m: f64,
    /// μ_static [-].
    pub friction_static: f64,
    /// μ_dynamic [-].
    pub friction_dynamic: f64,
    /// Slip speed scale of the friction law [m/s].
    pub slip_speed_m_per_s: f64,
    /// K_p of eq. 4.2 [V s/m].
    pub speed_gain_v_s_per_m: f64,
    /// The 300 of eq. 4.2's 300 h² [V s/m³].
    pub height_gain_v_s_per_m3: f64,
    /// r_c / h [-].
    pub corner_radius_per_height: f64,
    /// d, start frame to riser [m].
    pub step_distance_m: f64,
    /// End of the negotiation: wheel centre this far past the riser [m].
    pub end_past_riser_m: f64,
    /// Number of other wheels in eq. 4.8 [-].
    pub other_wheels: f64,
    /// g [m/s²]: not in the file, [`crate::params::gravity_m_s2`] (set by `from_set`).
    #[serde(skip)]
    pub gravity_m_per_s2: f64,
    /// Largest step height accepted [m].
    pub max_step_height_m: f64,
    /// Desired speed range accepted [m/s].
    pub min_speed_m_per_s: f64,
    pub max_speed_m_per_s: f64,
    /// Give up (stuck) after this time [s].
    pub time_limit_s: f64,
    /// Integrator tolerances [-], [state units] and largest step [s].
    pub rtol: f64,
    pub atol: f64,
    pub max_step_s: f64,
    /// The wheel's drive motor (joint side of the gearbox).
    pub motor: MotorParams,
}

/// What can go wrong building or running the rolling model. One line each.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RollingError {
    #[error("rolling parameter `{field}` = {value}: {why}")]
    BadParam { field: &'static str, value: f64, why: &'static str },
    #[error("rolling model: {0}")]
    Motor(#[from] MotorParamError),
    #[error("rolling model: {0}")]
    Params(String),
    #[error("step height {0} m: must be finite, >= 0 and <= {1} m")]
    BadHeight(f64, f64),
    #[error("desired speed {0} m/s: must be within {1}..{2} m/s (the study's range)")]
    BadSpeed(f64, f64, f64),
    #[error("the wheel did not negotiate the {height} m step within {time_limit} s (stuck at x = {x:.3} m, y = {y:.3} m)")]
    Stuck { height: f64, time_limit: f64, x: f64, y: f64 },
    #[error("rolling model: {0}")]
    Integrator(#[from] OdeError),
}

impl From<ParamError> for RollingError {
    fn from(e: ParamError) -> Self {
        RollingError::Params(e.to_string())
    }
}

impl RollingParams {
    /// Read the `rolling` section of a parameter file (for any node).
    pub fn from_file(path: &Path) -> Result<Self, RollingError> {
        let set = ParamSet::from_file(path, "/cricket")?;
        Self::from_set(&set)
    }

    /// The repository's `params/rolling.yaml`.
    pub fn load_default() -> Result<Self, RollingError> {
        Self::from_file(&crate::params::default_params_dir().join("rolling.yaml"))
    }

    pub fn from_set(set: &ParamSet) -> Result<Self, RollingError> {
        let mut p: RollingParams = set.section("rolling")?;
        p.gravity_m_per_s2 = crate::params::gravity_m_s2()?;
        p.validate()?;
        Ok(p)
    }

    /// Every value finite and in its physical range.
    pub fn validate(&self) -> Result<(), RollingError> {
        let positive = [
            ("wheel_radius_m", self.wheel_radius_m),
            ("mass_kg", self.mass_kg),
            ("wheel_inertia_kg_m2", self.wheel_inertia_kg_m2),
            ("stiffness_n_per_m", self.stiffness_n_per_m),
            ("friction_static", self.friction_static),
            ("friction_dynamic", self.friction_dynamic),
            ("slip_speed_m_per_s", self.slip_speed_m_per_s),
            ("speed_gain_v_s_per_m", self.speed_gain_v_s_per_m),
            ("corner_radius_per_height", self.corner_radius_per_height),
            ("step_distance_m", self.step_distance_m),
            ("end_past_riser_m", self.end_past_riser_m),
            ("gravity_m_per_s2", self.gravity_m_per_s2),
            ("max_step_height_m", self.max_step_height_m),
            ("min_speed_m_per_s", self.min_speed_m_per_s),
            ("max_speed_m_per_s", self.max_speed_m_per_s),
            ("time_limit_s", self.time_limit_s),
            ("rtol", self.rtol),
            ("atol", self.atol),
            ("max_step_s", self.max_step_s),
        ];
        for (field, value) in positive {
            if !value.is_finite() || value <= 0.0 {
                return Err(RollingError::BadParam { field, value, why: "must be finite and > 0" });
            }
        }
        for (field, value) in [
            ("damping_n_s_per_m", self.damping_n_s_per_m),
            ("height_gain_v_s_per_m3", self.height_gain_v_s_per_m3),
            ("other_wheels", self.other_wheels),
        ] {
            if !value.is_finite() || value < 0.0 {
                return Err(RollingError::BadParam { field, value, why: "must be finite and >= 0" });
            }
        }
        if self.friction_dynamic > self.friction_static {
            return Err(RollingError::BadParam {
                field: "friction_dynamic",
                value: self.friction_dynamic,
                why: "must not exceed friction_static",
            });
        }
        if self.corner_radius_per_height >= 1.0 {
            return Err(RollingError::BadParam {
                field: "corner_radius_per_height",
                value: self.corner_radius_per_height,
                why: "the corner arc must be smaller than the step (< 1)",
            });
        }
        if self.static_deflection() >= 0.5 * self.wheel_radius_m {
            return Err(RollingError::BadParam {
                field: "stiffness_n_per_m",
                value: self.stiffness_n_per_m,
                why: "static deflection M g / k must be under half the wheel radius",
            });
        }
        if self.min_speed_m_per_s > self.max_speed_m_per_s {
            return Err(RollingError::BadParam {
                field: "min_speed_m_per_s",
                value: self.min_speed_m_per_s,
                why: "must not exceed max_speed_m_per_s",
            });
        }
        if self.step_distance_m <= 2.0 * self.wheel_radius_m {
            return Err(RollingError::BadParam {
                field: "step_distance_m",
                value: self.step_distance_m,
                why: "the wheel (starting at x = r_w) must start clear of the riser: d > 2 r_w",
            });
        }
        self.motor.validate()?;
        Ok(())
    }

    /// Static deflection M g / k, eq. 4.1 [m].
    pub fn static_deflection(&self) -> f64 {
        self.mass_kg * self.gravity_m_per_s2 / self.stiffness_n_per_m
    }

    /// Effective rolling radius r_w − M g / k, used by eq. 4.1 (θ̇(0)) and 4.8 [m].
    pub fn rolling_radius(&self) -> f64 {
        self.wheel_radius_m - self.static_deflection()
    }

    /// Check a step height h [m] and desired speed ẋ_d [m/s] against the study's ranges.
    pub fn check_inputs(&self, height: f64, speed: f64) -> Result<(), RollingError> {
        if !height.is_finite() || height < 0.0 || height > self.max_step_height_m * (1.0 + 1e-12) {
            return Err(RollingError::BadHeight(height, self.max_step_height_m));
        }
        if !speed.is_finite() || speed < self.min_speed_m_per_s * (1.0 - 1e-12) || speed > self.max_speed_m_per_s * (1.0 + 1e-12) {
            return Err(RollingError::BadSpeed(speed, self.min_speed_m_per_s, self.max_speed_m_per_s));
        }
        Ok(())
    }
}
