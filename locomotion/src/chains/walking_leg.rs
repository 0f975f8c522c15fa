//! The 3-link leg with a wheel of thesis 5.2 (Fig. 5-3a), with the dimensions of Table 5-2
//! relative to the wheel radius r_w; numbers in `params/walking_leg.yaml`.
//!
//! Frames: x forward, y left, z up. Joint 1 (hip) sits at the body's frame origin, link 1
//! (length l_1) hangs along −z at θ = 0, joint 2 (knee) at its end, link 2 (length l_2),
//! joint 3 (wheel axle) at its end, and the wheel (link 3) turns about it. All axes +y, so
//! a positive angle swings the leg's end forward (+x) and the wheel rolls forward for a
//! positive rate when it stands on the ground.
use nalgebra::{Isometry3, Unit, Vector3};
use serde::Deserialize;

use super::solid_cylinder_inertia;
use crate::model::{ChainLink, JointKind, SerialChain};
use crate::params::{ParamError, ParamSet, load_default};

/// Table 5-2 plus the chosen masses, as `params/walking_leg.yaml` holds them.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkingLegParams {
    /// r_w [m].
    pub wheel_radius_m: f64,
    /// l_1 / r_w, l_2 / r_w, h_B / r_w, d / r_w, h / r_w [-].
    pub link1_length_rw: f64,
    pub link2_length_rw: f64,
    pub body_height_rw: f64,
    pub step_distance_rw: f64,
    pub step_height_rw: f64,
    /// Masses [kg].
    pub link1_mass_kg: f64,
    pub link2_mass_kg: f64,
    pub wheel_mass_kg: f64,
    /// Radius of the cylindrical links and width of the wheel disc [m].
    pub link_radius_m: f64,
    pub wheel_width_m: f64,
}

impl WalkingLegParams {
    /// Read the `walking_leg` section of a parameter set.
    pub fn from_params(p: &ParamSet) -> Result<Self, ParamError> {
        let w: Self = p.section("walking_leg")?;
        w.validate()?;
        Ok(w)
    }

    /// The repository's `params/walking_leg.yaml`.
    pub fn load_default() -> Result<Self, ParamError> {
        Self::from_params(&load_default("walking_leg.yaml", "/cricket")?)
    }

    fn validate(&self) -> Result<(), ParamError> {
        let fields = [
            ("wheel_radius_m", self.wheel_radius_m),
            ("link1_length_rw", self.link1_length_rw),
            ("link2_length_rw", self.link2_length_rw),
            ("body_height_rw", self.body_height_rw),
            ("step_distance_rw", self.step_distance_rw),
            ("step_height_rw", self.step_height_rw),
            ("link1_mass_kg", self.link1_mass_kg),
            ("link2_mass_kg", self.link2_mass_kg),
            ("wheel_mass_kg", self.wheel_mass_kg),
            ("link_radius_m", self.link_radius_m),
            ("wheel_width_m", self.wheel_width_m),
        ];
        for (name, v) in fields {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamError::Invalid {
                    name: format!("walking_leg.{name}"),
                    message: format!("must be a positive number, got {v}"),
                });
            }
        }
        Ok(())
    }

    /// l_1 [m].
    pub fn link1_length(&self) -> f64 {
        self.link1_length_rw * self.wheel_radius_m
    }
    /// l_2 [m].
    pub fn link2_length(&self) -> f64 {
        self.link2_length_rw * self.wheel_radius_m
    }
    /// h_B [m].
    pub fn body_height(&self) -> f64 {
        self.body_height_rw * self.wheel_radius_m
    }
    /// d [m].
    pub fn step_distance(&self) -> f64 {
        self.step_distance_rw * self.wheel_radius_m
    }
    /// h [m].
    pub fn step_height(&self) -> f64 {
        self.step_height_rw * self.wheel_radius_m
    }

    /// One of the leg's two links as a chain link: a solid rod of the leg's link radius, its
    /// joint at height `origin_z` [m] in the parent frame (axis +y, continuous), the rod
    /// `length` [m] long along the unit vector `along` from its joint, of `mass` [kg].
    pub fn rod(&self, joint: &str, link: &str, origin_z: f64, length: f64, mass: f64, along: Vector3<f64>) -> ChainLink {
        ChainLink {
            joint_name: joint.into(),
            link_name: link.into(),
            kind: JointKind::Continuous,
            origin: Isometry3::translation(0.0, 0.0, origin_z),
            axis: Unit::new_normalize(Vector3::y()),
            mass,
            com: along * (length / 2.0),
            inertia: solid_cylinder_inertia(mass, self.link_radius_m, length, &along),
        }
    }

    /// The leg as a fixed-base chain (body fixed: the wheel stepping phase of Fig. 5-3b).
    /// Joints `hip`, `knee`, `wheel`; Table 5-2 gives no joint limits, so all are continuous.
    pub fn chain(&self) -> SerialChain {
        let down = -Vector3::z();
        let y = Unit::new_normalize(Vector3::y());
        let rod = |joint: &str, link: &str, origin_z: f64, length: f64, mass: f64| self.rod(joint, link, origin_z, length, mass, down);
        let l1 = self.link1_length();
        let l2 = self.link2_length();
        let wheel = ChainLink {
            joint_name: "wheel".into(),
            link_name: "wheel_link".into(),
            kind: JointKind::Continuous,
            origin: Isometry3::translation(0.0, 0.0, -l2),
            axis: y,
            mass: self.wheel_mass_kg,
            com: Vector3::zeros(),
            inertia: solid_cylinder_inertia(self.wheel_mass_kg, self.wheel_radius_m, self.wheel_width_m, &Vector3::y()),
        };
        SerialChain {
            base_link: "body".into(),
            links: vec![rod("hip", "link1", 0.0, l1, self.link1_mass_kg), rod("knee", "link2", -l1, l2, self.link2_mass_kg), wheel],
        }
    }
}
