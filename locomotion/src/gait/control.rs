//! Running a plan on a robot (sim or real): the joint targets at a time, and the gait's
//! state measured back from joint readings and the body pose, so the gait node and
//! `cricket calibrate` drive the robot with the same code.

use std::collections::HashMap;

use nalgebra::{Isometry3, Point2, Point3, UnitQuaternion, Vector3};

use crate::model::LegJoint;

use super::GaitError;
use super::leg::LegAngles;
use super::plan::GaitSample;
use super::robot::{BodyPose, GaitRobot, GaitState, TrackHold};
use super::terrain::Step;

/// Tolerance [m] for "this end roller rests on the terrain" in a measured state (the sim's
/// tracks sink a few millimetres into the ground under load).
const MEASURED_CONTACT_TOL_M: f64 = 0.01;
/// A track whose axis rises less than this [-] (sine of its slope) counts as level.
const LEVEL_TOL: f64 = 0.02;

/// The 16 leg joints the gait drives, FL FR RL RR × (abduction, flexion, knee, ankle).
pub fn joint_names(robot: &GaitRobot) -> Vec<String> {
    let mut v = Vec::with_capacity(16);
    for l in &robot.legs {
        for j in LegJoint::DH {
            v.push(l.leg.joint_name(j));
        }
    }
    v
}

/// Joint targets of a plan sample in [`joint_names`] order: positions [rad], rates [rad/s],
/// accelerations [rad/s²].
pub fn targets(sample: &GaitSample) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let flat = |a: &[LegAngles; 4]| a.iter().flat_map(|l| l.iter().copied()).collect::<Vec<f64>>();
    (flat(&sample.q), flat(&sample.qd), flat(&sample.qdd))
}

/// A measured robot state: joint positions by name [rad] and the body pose in the world.
pub struct Measured<'a> {
    pub joints: &'a HashMap<String, f64>,
    pub body: Isometry3<f64>,
}

fn angles(robot: &GaitRobot, m: &Measured) -> Result<[LegAngles; 4], GaitError> {
    let mut q = [[0.0; 4]; 4];
    for (i, l) in robot.legs.iter().enumerate() {
        for (k, j) in LegJoint::DH.iter().enumerate() {
            let name = l.leg.joint_name(*j);
            q[i][k] = *m.joints.get(&name).ok_or_else(|| GaitError::BadStart(format!("no reading of joint {name}")))?;
            if !q[i][k].is_finite() {
                return Err(GaitError::NotFinite("joint reading"));
            }
        }
    }
    Ok(q)
}

/// Pitch [rad] (nose up > 0) of a body orientation.
pub fn pitch_of(r: &UnitQuaternion<f64>) -> f64 {
    let x = r * Vector3::x();
    x.z.atan2((x.x * x.x + x.y * x.y).sqrt())
}

/// The gait state of a measured robot: every leg standing, each track's closure level if
/// its track is level in the world. Roll and yaw of the body are dropped (the gaits keep
/// them zero).
pub fn measured_state(robot: &GaitRobot, m: &Measured) -> Result<GaitState, GaitError> {
    let q = angles(robot, m)?;
    let t = m.body.translation.vector;
    let body = BodyPose { x: t.x, y: t.y, z: t.z, pitch: pitch_of(&m.body.rotation) };
    let mut s = GaitState { body, q, stance: [true; 4], track: [TrackHold::Ankle; 4] };
    for i in 0..4 {
        if robot.ankle_rise(&s, i).abs() < LEVEL_TOL {
            s.track[i] = TrackHold::Level;
        }
    }
    Ok(s)
}

/// What a measured robot stands on: every end roller that rests on the terrain (within 1 cm)
/// among the legs `stance` says stand, and the robot's centre of mass [m, world].
#[derive(Debug, Clone, PartialEq)]
pub struct Support {
    pub contacts: Vec<Point3<f64>>,
    pub center_of_mass: Point3<f64>,
}

impl Support {
    /// Static stability margin S_SM [m] (-inf without contacts).
    pub fn margin(&self) -> f64 {
        let c = &self.center_of_mass;
        crate::stability::stability_margin(&Point2::new(c.x, c.y), &self.contacts).unwrap_or(f64::NEG_INFINITY)
    }
}

/// The support of a measured robot: the full measured body pose, the robot's centre of mass,
/// and the contacts of [`Support`].
pub fn measured_support(robot: &GaitRobot, m: &Measured, stance: &[bool; 4], step: &Step) -> Result<Support, GaitError> {
    let q = angles(robot, m)?;
    let frames = robot.frames(&q);
    let r = robot.roller_radius_m;
    let mut contacts: Vec<Point3<f64>> = Vec::new();
    for i in (0..4).filter(|&i| stance[i]) {
        for p in [m.body * frames[i].tip, m.body * frames[i].ankle()] {
            if (step.distance(p.x, p.z) - r).abs() < MEASURED_CONTACT_TOL_M {
                contacts.push(p);
            }
        }
    }
    Ok(Support { contacts, center_of_mass: robot.center_of_mass_iso(&m.body, &frames) })
}

/// Static stability margin S_SM [m] of a measured robot ([`measured_support`]).
pub fn measured_margin(robot: &GaitRobot, m: &Measured, stance: &[bool; 4], step: &Step) -> Result<f64, GaitError> {
    Ok(measured_support(robot, m, stance, step)?.margin())
}
