//! The robot as the gait planner sees it: four [`WalkingLeg`]s on a body whose pose is free
//! (the parallel-manipulator view of thesis 7.3.1), the whole-robot centre of mass from the
//! URDF inertials, and the collision sizes the terrain checks need (track roller radius,
//! body box) read from the URDF's collision shapes.

use std::path::Path;

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::model::{Leg, RobotModel};
use crate::motor::MotorParams;

use super::GaitError;
use super::leg::{Closure, LegAngles, LegFrames, WalkingLeg};
use super::terrain::Step;
use crate::stability::stability_margin;

/// An end roller this close to the terrain [m] counts as a support contact.
const ANKLE_CONTACT_TOL_M: f64 = 1e-3;

/// Body pose in the world [m, rad]: position of the body frame origin, and pitch about the
/// body's lateral axis (nose up positive). Roll and yaw stay zero in these gaits.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyPose {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub pitch: f64,
}

impl BodyPose {
    pub fn isometry(&self) -> Isometry3<f64> {
        Isometry3::from_parts(Translation3::new(self.x, self.y, self.z), UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -self.pitch))
    }

    /// Linear blend a + s (b − a).
    pub fn lerp(&self, b: &BodyPose, s: f64) -> BodyPose {
        BodyPose {
            x: self.x + s * (b.x - self.x),
            y: self.y + s * (b.y - self.y),
            z: self.z + s * (b.z - self.z),
            pitch: self.pitch + s * (b.pitch - self.pitch),
        }
    }
}

/// Everything that defines the robot's configuration during a static gait.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitState {
    pub body: BodyPose,
    /// Abduction, flexion, knee, ankle of FL, FR, RL, RR ([`Leg::ALL`] order) [rad].
    pub q: [LegAngles; 4],
    /// Which legs stand (their tips fixed in the world).
    pub stance: [bool; 4],
    /// How each leg's track is held while the body moves.
    pub track: [TrackHold; 4],
}

/// How a leg's track is held while the body moves: the fourth condition of its IK.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrackHold {
    /// Level in the world ([`Closure::Level`]; thesis 8.2: "the track belt face are always
    /// parallel to the ground").
    Level,
    /// At a slope in the world, the ankle end above the tip by this share of the track
    /// length [-] ([`Closure::Sloped`]): a rear track that rolling left tilted and that its leg
    /// cannot lay level (`climbing::lay_rear_tracks_level`).
    Sloped(f64),
    /// The ankle joint held ([`Closure::HeldAnkle`]).
    Ankle,
    /// Standing on its ankle-end roller, the tip end raised in the world by this share of
    /// the track length [-]: the leg's anchor is that roller, not the tip
    /// ([`WalkingLeg::solve_on_ankle_roller`]). The AIM 2016 gait pictures show tracks so
    /// on end; a front track so standing has its contact a track length nearer the rear.
    OnAnkleRoller(f64),
}

impl TrackHold {
    /// The fourth condition of the tip IK for this hold at body pitch `pitch` [rad].
    pub fn closure(self, pitch: f64) -> Closure {
        match self {
            TrackHold::Level => Closure::Level { body_pitch: pitch },
            TrackHold::Sloped(ankle_rise) => Closure::Sloped { body_pitch: pitch, ankle_rise },
            TrackHold::Ankle => Closure::HeldAnkle,
            // The tip seen from the ankle end: that end below it.
            TrackHold::OnAnkleRoller(tip_rise) => Closure::Sloped { body_pitch: pitch, ankle_rise: -tip_rise },
        }
    }
}

impl GaitState {
    /// The IK closure of leg `i` at body pitch `pitch` [rad].
    pub fn closure(&self, i: usize, pitch: f64) -> Closure {
        self.track[i].closure(pitch)
    }

    /// Leg `i` keeps its track level.
    pub fn level(&self, i: usize) -> bool {
        self.track[i] == TrackHold::Level
    }
}

/// Planner's view of Cricket.
#[derive(Debug, Clone)]
pub struct GaitRobot {
    pub legs: [WalkingLeg; 4],
    body_mass: f64,
    body_com: Vector3<f64>,
    /// The body's inertia tensor about its centre of mass, in its own axes [kg m^2].
    body_inertia: Matrix3<f64>,
    total_mass: f64,
    /// Radius of the track's end rollers [m] (collision cylinders of `<leg>_distal`).
    pub roller_radius_m: f64,
    /// Half extents of the body box [m] (collision box of the root link).
    pub body_half_extents: Vector3<f64>,
    /// Body height above flat ground in the home pose with the tip rollers on the ground [m].
    pub home_body_height_m: f64,
    /// The leg joints' motor (`motor.leg` of `params/motors.yaml`): its torque limit is what
    /// [`super::statics::utilisation`] measures the static joint torques against.
    pub leg_motor: MotorParams,
    /// Gravity [m/s^2]: the sim's (`sim.gravity_m_s2` of `params/sim.yaml`), the loads of
    /// [`super::statics`].
    pub gravity_m_s2: f64,
}

fn urdf_collision_sizes(path: &Path, root: &str, distal: &str) -> Result<(f64, Vector3<f64>), GaitError> {
    let bad = |why: String| GaitError::Geometry(format!("{}: {why}", path.display()));
    let robot = urdf_rs::read_file(path).map_err(|e| bad(e.to_string().lines().next().unwrap_or("").to_string()))?;
    let mut radius = None;
    let mut half = None;
    for link in &robot.links {
        for c in &link.collision {
            match (&c.geometry, link.name.as_str()) {
                (urdf_rs::Geometry::Cylinder { radius: r, .. }, n) if n == distal => radius = Some(*r),
                (urdf_rs::Geometry::Box { size }, n) if n == root => {
                    half = Some(Vector3::new(size.0[0] / 2.0, size.0[1] / 2.0, size.0[2] / 2.0))
                }
                _ => {}
            }
        }
    }
    match (radius, half) {
        (Some(r), Some(h)) if r > 0.0 => Ok((r, h)),
        _ => Err(bad(format!("needs a cylinder collision on `{distal}` (track roller) and a box collision on `{root}` (body)"))),
    }
}

impl GaitRobot {
    /// Build from a URDF file (the model and its collision sizes).
    pub fn from_urdf_file(path: &Path) -> Result<Self, GaitError> {
        let model = RobotModel::from_urdf_file(path).map_err(GaitError::Model)?;
        let (roller, half) = urdf_collision_sizes(path, &model.root().name, &Leg::FL.link_name("distal"))?;
        let dh = crate::kinematics::dh::DhParams::load_default().map_err(|e| GaitError::Geometry(format!("params/robot.yaml: {e}")))?;
        let legs = [Leg::FL, Leg::FR, Leg::RL, Leg::RR].map(|l| WalkingLeg::new(&model, l, dh));
        let [a, b, c, d] = legs;
        let legs = [a?, b?, c?, d?];
        let root = model.root();
        let body_mass = root.inertial.mass;
        let body_com = root.inertial.com;
        let leg_mass: f64 = legs.iter().flat_map(|l| l.chain().links.iter().map(|k| k.mass)).sum();
        let tip_z = legs[0].tip(&legs[0].home).z;
        let motors = crate::params::load_default("motors.yaml", "/cricket").map_err(GaitError::Param)?;
        let leg_motor: MotorParams = motors.section("motor.leg").map_err(GaitError::Param)?;
        leg_motor.validate().map_err(|e| GaitError::Geometry(format!("params/motors.yaml: {e}")))?;
        let gravity_m_s2 = crate::params::gravity_m_s2().map_err(GaitError::Param)?;
        Ok(GaitRobot {
            leg_motor,
            gravity_m_s2,
            legs,
            body_mass,
            body_com,
            body_inertia: root.inertial.inertia,
            total_mass: body_mass + leg_mass,
            roller_radius_m: roller,
            body_half_extents: half,
            home_body_height_m: roller - tip_z,
        })
    }

    /// `urdf/cricket.urdf` of this repository.
    pub fn load_default() -> Result<Self, GaitError> {
        Self::from_urdf_file(&crate::model::default_urdf_path())
    }

    pub fn total_mass(&self) -> f64 {
        self.total_mass
    }

    /// How far leg `i`'s track's ankle end stands above its tip in the world, over the
    /// track length [-] (the sine of its slope; 0 level): [`Closure::Sloped`]'s `ankle_rise`.
    pub fn ankle_rise(&self, s: &GaitState, i: usize) -> f64 {
        let iso = s.body.isometry();
        let f = self.legs[i].frames(&s.q[i]);
        let (a, t) = (iso * f.ankle(), iso * f.tip);
        (a.z - t.z) / (a - t).norm()
    }

    /// The home state on flat ground: home joints, body level at the home height, body
    /// origin at world x = `x` [m], all four legs standing.
    pub fn home_state(&self, x: f64) -> GaitState {
        GaitState {
            body: BodyPose { x, y: 0.0, z: self.home_body_height_m, pitch: 0.0 },
            q: [0, 1, 2, 3].map(|i| self.legs[i].home),
            stance: [true; 4],
            track: [TrackHold::Level; 4],
        }
    }

    /// Link frames of every leg in the body frame.
    pub fn frames(&self, q: &[LegAngles; 4]) -> [LegFrames; 4] {
        [0, 1, 2, 3].map(|i| self.legs[i].frames(&q[i]))
    }

    /// Tips in the world [m].
    pub fn tips_world(&self, s: &GaitState) -> [Point3<f64>; 4] {
        let t = s.body.isometry();
        [0, 1, 2, 3].map(|i| t * self.legs[i].tip(&s.q[i]))
    }

    /// Where each leg stands in the world [m]: the point its stance IK holds, the tip, or the
    /// ankle roller of a track standing on it ([`TrackHold::OnAnkleRoller`]).
    pub fn anchors_world(&self, s: &GaitState) -> [Point3<f64>; 4] {
        let t = s.body.isometry();
        [0, 1, 2, 3].map(|i| {
            let f = self.legs[i].frames(&s.q[i]);
            t * if matches!(s.track[i], TrackHold::OnAnkleRoller(_)) { f.ankle() } else { f.tip }
        })
    }

    /// Angles of standing leg `i`, held as `hold`, with its anchor ([`Self::anchors_world`])
    /// at `anchor` [m, body frame] and the body pitched by `pitch` [rad], by IK from `guess`
    /// [rad].
    pub fn solve_stance(
        &self,
        i: usize,
        hold: TrackHold,
        anchor: &Point3<f64>,
        pitch: f64,
        guess: &LegAngles,
        guard: f64,
    ) -> Result<LegAngles, GaitError> {
        let leg = &self.legs[i];
        match hold {
            TrackHold::OnAnkleRoller(tip_rise) => leg.solve_on_ankle_roller(anchor, guess, pitch, tip_rise, guard),
            _ => leg.solve(anchor, guess, hold.closure(pitch), guard),
        }
    }

    /// Whole-robot centre of mass in the world [m] (body + every leg link of the URDF).
    pub fn center_of_mass(&self, body: &BodyPose, frames: &[LegFrames; 4]) -> Point3<f64> {
        self.center_of_mass_iso(&body.isometry(), frames)
    }

    /// Same, for any body pose (roll and yaw included).
    pub fn center_of_mass_iso(&self, t: &Isometry3<f64>, frames: &[LegFrames; 4]) -> Point3<f64> {
        let mut c = Vector3::zeros();
        self.for_each_link(frames, |_, mass, com, _, _| c += mass * com.coords);
        t * Point3::from(c / self.total_mass)
    }

    /// The body and the four links of every leg (`LegFrames::links`): mass [kg], centre of
    /// mass and orientation in the body frame [m], inertia tensor about the centre of mass in
    /// the link's own axes [kg m^2].
    pub fn rigid_bodies(&self, frames: &[LegFrames; 4]) -> [(f64, Point3<f64>, UnitQuaternion<f64>, Matrix3<f64>); 17] {
        let mut out = [(0.0, Point3::origin(), UnitQuaternion::identity(), Matrix3::zeros()); 17];
        self.for_each_link(frames, |k, mass, com, rot, inertia| out[k] = (mass, com, rot, inertia));
        out
    }

    /// Body first, then each leg's four links in order: the one list of the robot's masses.
    fn for_each_link(&self, frames: &[LegFrames; 4], mut f: impl FnMut(usize, f64, Point3<f64>, UnitQuaternion<f64>, Matrix3<f64>)) {
        f(0, self.body_mass, Point3::from(self.body_com), UnitQuaternion::identity(), self.body_inertia);
        for (i, (leg, fr)) in self.legs.iter().zip(frames).enumerate() {
            for (k, link) in leg.chain().links.iter().take(4).enumerate() {
                let t = &fr.links[k];
                f(1 + 4 * i + k, link.mass, t * Point3::from(link.com), t.rotation, link.inertia);
            }
        }
    }

    /// Stability margin S_SM [m] of a state: support polygon of the standing tips.
    pub fn margin(&self, s: &GaitState, step: &Step) -> f64 {
        let frames = self.frames(&s.q);
        self.margin_with(&s.body, &frames, &s.stance, step)
    }

    /// Stability margin with the support polygon of the standing legs' contacts: each end
    /// roller (tip, ankle) of a standing track that rests on the terrain (a level track on
    /// flat ground stands on its whole length; one overhanging a step edge on the roller
    /// over the top) [m].
    pub fn margin_with(&self, body: &BodyPose, frames: &[LegFrames; 4], stance: &[bool; 4], step: &Step) -> f64 {
        let feet: Vec<Point3<f64>> = self.contacts(body, frames, stance, step).into_iter().map(|(_, p)| p).collect();
        let c = self.center_of_mass(body, frames);
        // No contacts or a non-finite point: not statically stable.
        stability_margin(&nalgebra::Point2::new(c.x, c.y), &feet).unwrap_or(f64::NEG_INFINITY)
    }

    /// Support contacts of the standing legs in the world [m], with their leg index: each end
    /// roller (tip, ankle) of a standing track that rests on the terrain (within 1 mm).
    pub fn contacts(&self, body: &BodyPose, frames: &[LegFrames; 4], stance: &[bool; 4], step: &Step) -> Vec<(usize, Point3<f64>)> {
        let t = body.isometry();
        let r = self.roller_radius_m;
        let mut feet = Vec::with_capacity(8);
        for i in (0..4).filter(|&i| stance[i]) {
            let p = t * frames[i].tip;
            if (step.distance(p.x, p.z) - r).abs() < ANKLE_CONTACT_TOL_M {
                feet.push((i, p));
            }
            let a = t * frames[i].ankle();
            if (step.distance(a.x, a.z) - r).abs() < ANKLE_CONTACT_TOL_M {
                feet.push((i, a));
            }
        }
        feet
    }

    /// Smallest terrain clearance [m] of the state, and what it is: body box points must
    /// keep `body_clearance`; every leg's knee, ankle roller, belt and tip roller must not
    /// penetrate the terrain by more than `contact_tolerance` (standing tracks touch it).
    pub fn terrain_violation(
        &self,
        body: &BodyPose,
        frames: &[LegFrames; 4],
        step: &Step,
        body_clearance: f64,
        contact_tolerance: f64,
    ) -> Option<String> {
        let t = body.isometry();
        let h = self.body_half_extents;
        for ix in [-1.0f64, -0.5, 0.0, 0.5, 1.0] {
            for iy in [-1.0, 1.0] {
                for iz in [-1.0, 0.0, 1.0] {
                    if iz > -1.0 && ix.abs() < 1.0 {
                        continue; // only the bottom face and the end faces
                    }
                    let p = t * Point3::new(ix * h.x, iy * h.y, iz * h.z);
                    if step.distance(p.x, p.z) < body_clearance {
                        return Some(format!("body point ({:.3}, {:.3}) within {body_clearance} m of the terrain", p.x, p.z));
                    }
                }
            }
        }
        let r = self.roller_radius_m;
        for (leg, f) in self.legs.iter().zip(frames) {
            let knee = t * f.knee();
            if step.distance(knee.x, knee.z) < -contact_tolerance {
                return Some(format!("{} knee hits the terrain", leg.leg));
            }
            let a = t * f.ankle();
            let b = t * f.tip;
            for k in 0..=4 {
                let s = k as f64 / 4.0;
                let p = a + (b - a) * s;
                if step.distance(p.x, p.z) - r < -contact_tolerance {
                    return Some(format!("{} track hits the terrain at ({:.3}, {:.3})", leg.leg, p.x, p.z));
                }
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn center_of_mass_matches_the_whole_tree_model() {
        // Second method: RobotModel::center_of_mass over all links at the same pose.
        let robot = GaitRobot::load_default().unwrap();
        let model = RobotModel::from_urdf_file(&crate::model::default_urdf_path()).unwrap();
        let mut s = robot.home_state(0.3);
        s.body.pitch = 0.1;
        s.q[0][1] += 0.3;
        s.q[3][2] -= 0.2;
        s.q[2][3] += 0.1;
        let mut q = model.home_pose();
        for (i, leg) in Leg::ALL.iter().enumerate() {
            for (k, j) in [
                crate::model::LegJoint::ShoulderAbduction,
                crate::model::LegJoint::ShoulderFlexion,
                crate::model::LegJoint::Knee,
                crate::model::LegJoint::Ankle,
            ]
            .iter()
            .enumerate()
            {
                q[model.movable_position(&leg.joint_name(*j)).unwrap()] = s.q[i][k];
            }
        }
        let expected = model.center_of_mass(&q, &s.body.isometry()).unwrap();
        let got = robot.center_of_mass(&s.body, &robot.frames(&s.q));
        assert!((got.coords - expected).norm() < 1e-12, "{got} vs {expected}");
        assert!((robot.total_mass() - model.total_mass()).abs() < 1e-12);
    }

    #[test]
    fn home_stance_is_symmetric_and_stable() {
        let robot = GaitRobot::load_default().unwrap();
        let s = robot.home_state(0.0);
        let tips = robot.tips_world(&s);
        for p in tips {
            assert!((p.z - robot.roller_radius_m).abs() < 1e-12);
        }
        // COM on the centre line: the margin is the half-width between the tips' rows.
        let far = Step::new(0.1, 100.0).unwrap();
        let m = robot.margin(&s, &far);
        assert!((m - tips[0].y).abs() < 1e-9, "margin {m}, half track {}", tips[0].y);
    }
}
