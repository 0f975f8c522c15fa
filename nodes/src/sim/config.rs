//! Parameters of the simulated world (`params/sim.yaml`, section `sim`), typed.
//!
//! Every number here is documented where it lives, in `params/sim.yaml`. This file only
//! gives them types and checks them; a bad value is a [`SimError::Param`] naming it.

use std::collections::BTreeMap;

use serde::Deserialize;

use super::SimError;

/// The step in front of the robot: a box on the floor whose near face (the riser) is at
/// `distance_m` ahead of the spawn point along +x. Height 0 means flat ground.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepParams {
    /// Step height above the floor [m]; 0 = flat ground, negative is an error.
    pub height_m: f64,
    /// Distance from the robot's spawn x to the riser [m].
    pub distance_m: f64,
    /// Extent of the step top along x [m].
    pub depth_m: f64,
    /// Extent of the step across the robot's path (y) [m].
    pub width_m: f64,
    /// Coulomb friction of the step's contacts with the robot [-].
    pub friction: f64,
}

/// Leg joint position controllers (PD with velocity and acceleration feed-forward).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointControlParams {
    /// Proportional gain [N·m/rad].
    pub kp_nm_per_rad: f64,
    /// Derivative gain [N·m·s/rad].
    pub kd_nm_s_per_rad: f64,
}

/// How the negotiation events are detected.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventParams {
    /// A body is "on top" when its lowest point is at least this far above the floor [m].
    pub on_top_margin_m: f64,
}

/// The rolling study of the README (`cricket sim rolling-study`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyParams {
    /// Commanded belt speed of all tracks [m/s].
    pub speed_m_s: f64,
    /// Step heights as multiples of the track height h_t [-].
    pub heights_in_track_heights: Vec<f64>,
    /// Sim time after which a run counts as failed [s].
    pub timeout_s: f64,
    /// A leg joint further than this from home flags the run's legs as off home [rad].
    pub home_deviation_limit_rad: f64,
}

/// Everything under `sim.` in `params/sim.yaml`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimParams {
    /// Physics step [s].
    pub time_step_s: f64,
    /// Solver substeps per step [-].
    pub solver_substeps: usize,
    /// Stabilization (position-correction) passes per solver substep [-].
    pub solver_stabilization_iterations: usize,
    /// Gravity magnitude, along −z [m/s²].
    pub gravity_m_s2: f64,
    /// Coulomb friction of the floor's contacts with the robot [-].
    pub floor_friction: f64,
    /// Rotor inertia of every motor on its own shaft [kg·m²]; reflected to the joint as n² J.
    pub rotor_inertia_kg_m2: f64,
    /// Gap between the robot's lowest point and the ground at spawn [m].
    pub spawn_clearance_m: f64,
    /// Share of the root link's mass properties given to each leg's mount body (the root
    /// of that leg's multibody, glued to the root link) [-].
    pub leg_mount_mass_fraction: f64,
    /// Sides of the polygon a track's end cylinders become in its one convex collider;
    /// 0 keeps the URDF's shapes as separate colliders [-].
    pub track_hull_segments: usize,
    /// Drop an end roller's contacts where the belt box covers the same point (`belt::BoxSpan`).
    pub drop_covered_roller_contacts: bool,
    /// How far beyond the box's ends [m] a roller contact still counts as covered.
    pub covered_roller_tolerance_m: f64,
    /// Give the solver a leg joint's limit row only in a step that starts with the joint
    /// outside its range, the only steps in which rapier lets that row push (`World::step`).
    pub prune_idle_limit_rows: bool,
    /// Motor kind (a section `motor.<kind>` of `params/motors.yaml`) of each joint kind:
    /// the joint-name suffix after `<leg>_` (e.g. `knee`, `track`).
    pub motor_of_joint_kind: BTreeMap<String, String>,
    /// Optional start positions [rad] of named joints; the others start at the centre of
    /// their range (the home configuration of thesis 7.2).
    #[serde(default)]
    pub initial_positions_rad: BTreeMap<String, f64>,
    /// Commands older than this [s of sim time] trip the watchdog.
    pub watchdog_timeout_s: f64,
    /// Control period of the node (lockstep advances this much per answer) [s].
    pub control_period_s: f64,
    pub step: StepParams,
    pub joint_control: JointControlParams,
    pub events: EventParams,
    pub study: StudyParams,
}

fn positive(name: &str, v: f64) -> Result<(), SimError> {
    if !v.is_finite() || v <= 0.0 {
        return Err(SimError::Param(format!("`sim.{name}` = {v}: must be finite and > 0")));
    }
    Ok(())
}

impl SimParams {
    /// Every value finite and in its range; a negative step height is an error.
    pub fn validate(&self) -> Result<(), SimError> {
        positive("time_step_s", self.time_step_s)?;
        positive("gravity_m_s2", self.gravity_m_s2)?;
        positive("rotor_inertia_kg_m2", self.rotor_inertia_kg_m2)?;
        positive("watchdog_timeout_s", self.watchdog_timeout_s)?;
        positive("control_period_s", self.control_period_s)?;
        positive("step.depth_m", self.step.depth_m)?;
        positive("step.width_m", self.step.width_m)?;
        positive("joint_control.kp_nm_per_rad", self.joint_control.kp_nm_per_rad)?;
        positive("joint_control.kd_nm_s_per_rad", self.joint_control.kd_nm_s_per_rad)?;
        positive("events.on_top_margin_m", self.events.on_top_margin_m)?;
        positive("study.speed_m_s", self.study.speed_m_s)?;
        positive("study.timeout_s", self.study.timeout_s)?;
        positive("study.home_deviation_limit_rad", self.study.home_deviation_limit_rad)?;
        for h in &self.study.heights_in_track_heights {
            if !h.is_finite() || *h < 0.0 {
                return Err(SimError::Param(format!("`sim.study.heights_in_track_heights` has {h}: need finite >= 0")));
            }
        }
        if self.solver_substeps == 0 {
            return Err(SimError::Param("`sim.solver_substeps` = 0: must be at least 1".into()));
        }
        Friction { floor: Some(self.floor_friction), step: Some(self.step.friction) }.validate()?;
        if !self.covered_roller_tolerance_m.is_finite() || self.covered_roller_tolerance_m < 0.0 {
            return Err(SimError::Param(format!(
                "`sim.covered_roller_tolerance_m` = {}: must be finite and >= 0",
                self.covered_roller_tolerance_m
            )));
        }
        if !self.spawn_clearance_m.is_finite() || self.spawn_clearance_m < 0.0 {
            return Err(SimError::Param(format!("`sim.spawn_clearance_m` = {}: must be finite and >= 0", self.spawn_clearance_m)));
        }
        let h = self.step.height_m;
        if !h.is_finite() || h < 0.0 {
            return Err(SimError::Param(format!("`sim.step.height_m` = {h}: a step height must be finite and >= 0")));
        }
        if !self.step.distance_m.is_finite() {
            return Err(SimError::Param("`sim.step.distance_m` is not finite".into()));
        }
        for (name, v) in &self.initial_positions_rad {
            if !v.is_finite() {
                return Err(SimError::Param(format!("`sim.initial_positions_rad.{name}` = {v}: not finite")));
            }
        }
        Ok(())
    }
}

/// The terrain friction of one run, over `params/sim.yaml`'s (issue 21: friction is a
/// property of the terrain a user varies). `None` keeps the file's value.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Friction {
    /// `sim.floor_friction` [-].
    pub floor: Option<f64>,
    /// `sim.step.friction` [-].
    pub step: Option<f64>,
}

impl Friction {
    /// The same coefficient for floor and step.
    pub fn both(mu: f64) -> Self {
        Friction { floor: Some(mu), step: Some(mu) }
    }

    /// The one coefficient of floor and step when both are given and equal (a uniform
    /// terrain, which a friction's threshold table and figure names are keyed by).
    pub fn uniform(&self) -> Option<f64> {
        match (self.floor, self.step) {
            (Some(a), Some(b)) if a == b => Some(a),
            _ => None,
        }
    }

    /// The coefficients in force, (floor, step) [-]: those set, else `params/sim.yaml`'s.
    pub fn resolved(&self) -> Result<(f64, f64), SimError> {
        let (floor, step) = locomotion::params::terrain_friction().map_err(|e| SimError::Param(e.to_string()))?;
        Ok((self.floor.unwrap_or(floor), self.step.unwrap_or(step)))
    }

    /// `(parameter name, value)` of each coefficient set.
    pub fn overrides(&self) -> Vec<(&'static str, f64)> {
        let mut v = vec![];
        if let Some(mu) = self.floor {
            v.push(("sim.floor_friction", mu));
        }
        if let Some(mu) = self.step {
            v.push(("sim.step.friction", mu));
        }
        v
    }

    /// Every coefficient set is finite and >= 0; one line naming the bad one otherwise.
    pub fn validate(&self) -> Result<(), SimError> {
        for (name, mu) in self.overrides() {
            if !mu.is_finite() || mu < 0.0 {
                return Err(SimError::Param(format!("`{name}` = {mu}: a friction coefficient must be finite and >= 0")));
            }
        }
        Ok(())
    }

    /// Merge into a parameter set (e.g. the overrides of [`super::load::default_spec_with`]).
    pub fn apply(&self, set: &mut locomotion::params::ParamSet) {
        for (name, mu) in self.overrides() {
            set.set(name, locomotion::params::ParamValue::Double(mu));
        }
    }

    /// `-p name:=value` arguments for the sim node.
    pub fn ros_args(&self) -> Vec<String> {
        self.overrides().into_iter().flat_map(|(name, mu)| ["-p".to_string(), format!("{name}:={mu:?}")]).collect()
    }
}
