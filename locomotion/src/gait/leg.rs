//! One walking leg: tip forward kinematics and tip inverse kinematics with the ankle held.
//!
//! The foot is the track tip (D-H frame 5, the sprocket axis): thesis 8.2, "the foot-ground
//! contact positions are always assumed to be the track tip positions". Four joints
//! (abduction θ1, flexion θ2, knee θ3, ankle θ4) and four conditions: the tip's three
//! coordinates and one of the two closures of thesis 7.3.1 / Appendix C:
//! - [`Closure::Level`]: the track belt parallel to the ground ("in the proposed walking
//!   gaits the track belt face are always parallel to the ground"): the distal axis has no
//!   vertical component in the world, whatever the body pitch;
//! - [`Closure::HeldAnkle`]: θ4 known and held (Appendix C's θ4 = −π/2 case, generalised to
//!   the value the ankle has when the closure is taken), the track pivoting on its tip.
//!
//! The forward kinematics are the URDF chain of [`RobotModel::leg_locked_track`] (so this
//! file holds no geometry of its own). The inverse kinematics are solved by damped Newton
//! iterations on that chain from a starting guess (the previous solution along a motion),
//! which picks the branch continuous with the motion; the closed form of Appendix C gives
//! the same points (its branches are the other solutions). A solution outside a joint's
//! range (less a guard) is refused.

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};

use crate::model::{JointKind, Leg, LegJoint, ModelError, RobotModel, SerialChain};

use super::GaitError;

/// Newton iteration limit and tolerance [m] of the tip IK.
const IK_MAX_ITER: usize = 100;
const IK_TOL_M: f64 = 1e-8;

/// The four joints (abduction, flexion, knee, ankle) of a leg [rad].
pub type LegAngles = [f64; 4];

/// The fourth condition of the tip IK.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Closure {
    /// Track level in the world; the body's pitch [rad] (nose up > 0) is given.
    Level { body_pitch: f64 },
    /// Ankle held at the guess's value.
    HeldAnkle,
    /// Track at a slope in the world, its ankle end above its tip by `ankle_rise` [-] (the
    /// sine of the slope) times the track length; the body's pitch [rad] is given. A rear
    /// track (its tip at the back) so tilted stands on its tip roller with the ankle roller
    /// up, nearer to a riser in front of it. `ankle_rise` 0 is [`Closure::Level`].
    Sloped { body_pitch: f64, ankle_rise: f64 },
}

/// What a closure's residual needs that does not change along one solve: world up in the
/// body frame, R_y(−pitch)ᵀ ẑ = (sin pitch, 0, cos pitch); the held ankle [rad]; the track
/// length [m].
struct ClosureTerms {
    closure: Closure,
    up: Vector3<f64>,
    held: f64,
    track_len: f64,
}

impl ClosureTerms {
    fn new(closure: Closure, held: f64, track_len: f64) -> Self {
        let up = match closure {
            Closure::Level { body_pitch } | Closure::Sloped { body_pitch, .. } => Vector3::new(body_pitch.sin(), 0.0, body_pitch.cos()),
            Closure::HeldAnkle => Vector3::zeros(),
        };
        ClosureTerms { closure, up, held, track_len }
    }
}

/// A leg of the model, as the gait uses it.
#[derive(Debug, Clone)]
pub struct WalkingLeg {
    pub leg: Leg,
    chain: SerialChain,
    /// Tip (sprocket axis point) in the distal link frame [m].
    tip_in_distal: Vector3<f64>,
    /// Limits of abduction, flexion, knee, ankle [rad].
    pub limits: [(f64, f64); 4],
    /// Home values [rad] (centre of every range, thesis 7.2).
    pub home: LegAngles,
    /// The abduction joint's origin in the body frame [m] and a bound on the tip's distance
    /// from it [m]: every link offset after it plus the tip's (triangle inequality; rotations
    /// keep lengths). A target further away is refused before the iterations.
    reach: (Point3<f64>, f64),
}

/// Frames of a leg for given angles, in the body frame.
#[derive(Debug, Clone, Copy)]
pub struct LegFrames {
    /// Link frames: shoulder, thigh, shank, distal.
    pub links: [Isometry3<f64>; 4],
    /// Tip (sprocket axis) [m].
    pub tip: Point3<f64>,
    /// Ankle-end roller axis point in the sprocket plane [m] (see [`LegFrames::ankle`]).
    ankle_roller: Point3<f64>,
}

impl LegFrames {
    /// Knee point (origin of the shank frame) [m].
    pub fn knee(&self) -> Point3<f64> {
        self.links[2] * Point3::origin()
    }
    /// The ankle-end roller's axis point [m]: on the ankle axis, in the sprocket plane
    /// (distal frame (0, 0, b4), where the URDF puts the roller's collision cylinder), so
    /// the two end rollers are at the same height whenever the track is level, whatever the
    /// abduction. (The distal frame's origin, b4 = 0.0285 m inboard on the same axis, drops
    /// b4 sin θ1 below the roller when the leg is abducted by θ1.)
    pub fn ankle(&self) -> Point3<f64> {
        self.ankle_roller
    }
}

impl WalkingLeg {
    pub fn new(model: &RobotModel, leg: Leg) -> Result<Self, GaitError> {
        let chain = model.leg_locked_track(leg).map_err(GaitError::Model)?;
        if chain.dof() != 4 {
            return Err(GaitError::Model(ModelError::NotAChain {
                base: chain.base_link.clone(),
                tip: leg.link_name("distal"),
                why: format!("expected the 4 joints abduction, flexion, knee, ankle, found {}", chain.dof()),
            }));
        }
        let track = model.joint(&leg.joint_name(LegJoint::Track)).map_err(GaitError::Model)?;
        let tip_in_distal = track.origin.translation.vector;
        let mut limits = [(0.0, 0.0); 4];
        for (i, l) in chain.links.iter().take(4).enumerate() {
            limits[i] = match l.kind {
                JointKind::Revolute { lower, upper } => (lower, upper),
                JointKind::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
            };
        }
        let home = [0, 1, 2, 3].map(|i| match chain.links[i].kind {
            JointKind::Revolute { lower, upper } => 0.5 * (lower + upper),
            JointKind::Continuous => 0.0,
        });
        let base = Point3::from(chain.links[0].origin.translation.vector);
        let span = chain.links.iter().skip(1).map(|l| l.origin.translation.vector.norm()).sum::<f64>() + tip_in_distal.norm();
        Ok(WalkingLeg { leg, chain, tip_in_distal, limits, home, reach: (base, span) })
    }

    /// The chain (for masses and centres of mass).
    pub fn chain(&self) -> &SerialChain {
        &self.chain
    }

    /// Link frames and tip in the body frame for angles `q` [rad].
    pub fn frames(&self, q: &LegAngles) -> LegFrames {
        self.frames_from(0, &[Isometry3::identity(); 4], &self.rotations(q))
    }

    /// Each joint's rotation for angles `q` [rad].
    fn rotations(&self, q: &LegAngles) -> [UnitQuaternion<f64>; 4] {
        std::array::from_fn(|i| UnitQuaternion::from_axis_angle(&self.chain.links[i].axis, q[i]))
    }

    /// Frames with joint rotations `rots`, the links before `first` taken as they are in
    /// `prefix` (link frames of an earlier evaluation; unused for `first` = 0): the IK's
    /// Jacobian columns redo only the links a joint moves, with the same products as
    /// [`Self::frames`].
    fn frames_from(&self, first: usize, prefix: &[Isometry3<f64>; 4], rots: &[UnitQuaternion<f64>; 4]) -> LegFrames {
        let mut links = *prefix;
        let mut t = if first == 0 { Isometry3::identity() } else { prefix[first - 1] };
        for (i, l) in self.chain.links.iter().enumerate().skip(first) {
            t = t * l.origin * rots[i];
            links[i] = t;
        }
        let tip = links[3] * Point3::from(self.tip_in_distal);
        let ankle_roller = links[3] * Point3::new(0.0, 0.0, self.tip_in_distal.z);
        LegFrames { links, tip, ankle_roller }
    }

    /// Tip position in the body frame [m].
    pub fn tip(&self, q: &LegAngles) -> Point3<f64> {
        self.frames(q).tip
    }

    /// Residual of the four conditions for angles `q` with frames `f`: tip error [m] and the
    /// closure's error (`k`: the closure's constants, [`ClosureTerms`]).
    fn residual(&self, f: &LegFrames, q: &LegAngles, target: &Point3<f64>, k: &ClosureTerms) -> nalgebra::Vector4<f64> {
        let e = f.tip - target;
        let c = match k.closure {
            // Scaled by the track length so both parts are metres.
            Closure::Level { .. } => k.track_len * (f.links[3].rotation * Vector3::x()).dot(&k.up),
            // The distal axis points from the ankle to the tip: down by the rise.
            Closure::Sloped { ankle_rise, .. } => k.track_len * ((f.links[3].rotation * Vector3::x()).dot(&k.up) + ankle_rise),
            Closure::HeldAnkle => 0.2 * (q[3] - k.held),
        };
        nalgebra::Vector4::new(e.x, e.y, e.z, c)
    }

    /// [`Self::residual`] at `q`, its frames computed.
    fn residual_at(&self, q: &LegAngles, target: &Point3<f64>, k: &ClosureTerms) -> nalgebra::Vector4<f64> {
        self.residual(&self.frames(q), q, target, k)
    }

    /// Angles that put the tip at `target` (body frame) [m] under `closure`, starting from
    /// `guess` [rad] (Newton iterations with a forward-difference Jacobian). Refused when
    /// out of reach or when the solution is within `guard` [rad] of a joint limit.
    pub fn solve(&self, target: &Point3<f64>, guess: &LegAngles, closure: Closure, guard: f64) -> Result<LegAngles, GaitError> {
        if !(target.coords.iter().all(|v| v.is_finite())) {
            return Err(GaitError::NotFinite("tip target"));
        }
        // Out of the chain's span no iteration can converge: the same refusal, without them
        // (most body poses a planner's grid search tries are such).
        if (target - self.reach.0).norm() > self.reach.1 {
            return Err(GaitError::Unreachable { leg: self.leg, target: [target.x, target.y, target.z] });
        }
        let k = ClosureTerms::new(closure, guess[3], self.tip_in_distal.norm());
        let mut q = *guess;
        let mut converged = false;
        let h = 1e-6;
        // Levenberg-Marquardt on the 4 conditions: robust near the workspace boundary, where
        // plain Newton steps overshoot.
        let mut r = self.residual_at(&q, target, &k);
        let mut lambda = 1e-4;
        for _ in 0..IK_MAX_ITER {
            if r.norm() < IK_TOL_M {
                converged = true;
                break;
            }
            // Forward differences: column c moves joint c only, so the links before it and
            // the other joints' rotations are those of `q`.
            let mut j = nalgebra::Matrix4::zeros();
            let rots = self.rotations(&q);
            let base = self.frames_from(0, &[Isometry3::identity(); 4], &rots);
            for c in 0..4 {
                let mut qc = q;
                qc[c] += h;
                let mut rc = rots;
                rc[c] = UnitQuaternion::from_axis_angle(&self.chain.links[c].axis, qc[c]);
                let fc = self.frames_from(c, &base.links, &rc);
                j.set_column(c, &((self.residual(&fc, &qc, target, &k) - r) / h));
            }
            let jt = j.transpose();
            let mut improved = false;
            for _ in 0..8 {
                let a = jt * j + nalgebra::Matrix4::identity() * lambda;
                let Some(dq) = a.lu().solve(&(-(jt * r))) else { break };
                let scale = (0.3 / dq.amax().max(1e-300)).min(1.0);
                let mut qn = q;
                for k in 0..4 {
                    qn[k] += scale * dq[k];
                }
                let rn = self.residual_at(&qn, target, &k);
                if rn.iter().all(|v| v.is_finite()) && rn.norm() < r.norm() {
                    q = qn;
                    r = rn;
                    lambda = (lambda / 3.0).max(1e-12);
                    improved = true;
                    break;
                }
                lambda *= 4.0;
            }
            if !improved {
                break;
            }
        }
        if r.norm() < IK_TOL_M {
            converged = true;
        }
        if !converged {
            return Err(GaitError::Unreachable { leg: self.leg, target: [target.x, target.y, target.z] });
        }
        for k in 0..4 {
            let (lo, hi) = self.limits[k];
            if q[k] < lo + guard || q[k] > hi - guard {
                return Err(GaitError::JointLimit {
                    leg: self.leg,
                    joint: ["abduction", "flexion", "knee", "ankle"][k],
                    value: q[k],
                    lower: lo,
                    upper: hi,
                });
            }
        }
        Ok(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::default_urdf_path;

    fn model() -> RobotModel {
        RobotModel::from_urdf_file(&default_urdf_path()).unwrap()
    }

    #[test]
    fn the_reach_bound_holds_every_tip_and_refuses_only_beyond_it() {
        // Soundness of the early refusal: over a grid of joint values across every range
        // (including the straightened leg, where the bound is nearly met), no tip lies beyond
        // the bound; a target just beyond it is refused as unreachable.
        let m = model();
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg).unwrap();
            let (base, span) = w.reach;
            let mut far: f64 = 0.0;
            let at = |k: usize, i: usize| w.limits[k].0 + (w.limits[k].1 - w.limits[k].0) * i as f64 / 8.0;
            for a in 0..=8 {
                for b in 0..=8 {
                    for c in 0..=8 {
                        for d in 0..=8 {
                            far = far.max((w.tip(&[at(0, a), at(1, b), at(2, c), at(3, d)]) - base).norm());
                        }
                    }
                }
            }
            assert!(far <= span && far > 0.9 * span, "{leg}: farthest tip {far} m, bound {span} m");
            let out = base + (w.tip(&w.home) - base).normalize() * (span + 1e-3);
            assert!(matches!(w.solve(&out, &w.home, Closure::HeldAnkle, 0.0), Err(GaitError::Unreachable { .. })));
        }
    }

    #[test]
    fn frames_redone_from_a_joint_on_equal_the_full_forward_kinematics() {
        // The IK's Jacobian columns reuse the links before the moved joint: every link frame
        // (not only the tip) must be the one the full chain gives.
        let m = model();
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg).unwrap();
            let q = [0.2, w.home[1] - 0.3, w.home[2] + 0.4, w.home[3] - 0.2];
            let base = w.frames(&q);
            for first in 0..4 {
                let mut q2 = q;
                for k in first..4 {
                    q2[k] += 0.1 * (k + 1) as f64;
                }
                let got = w.frames_from(first, &base.links, &w.rotations(&q2));
                let want = w.frames(&q2);
                for i in 0..4 {
                    assert!((got.links[i].to_homogeneous() - want.links[i].to_homogeneous()).norm() < 1e-12, "{leg} from {first}: link {i}");
                }
                assert!((got.tip - want.tip).norm() < 1e-12 && (got.ankle() - want.ankle()).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn tip_matches_the_whole_robot_forward_kinematics() {
        // Second method: the model's whole-tree link poses at the home pose.
        let m = model();
        let q = m.home_pose();
        let poses = m.link_poses(&q, &Isometry3::identity()).unwrap();
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg).unwrap();
            let sprocket = m.link_idx(&leg.link_name("sprocket")).unwrap();
            let expected = poses[sprocket] * Point3::origin();
            let got = w.tip(&w.home);
            assert!((got - expected).norm() < 1e-12, "{leg}: {got} vs {expected}");
        }
    }

    #[test]
    fn home_tip_is_where_the_urdf_header_says() {
        // Header of urdf/cricket.urdf: track bottoms 0.3281 m below the shoulders, i.e. the
        // tip axis h_t/2 = 0.049 above that; tip x = 0.2 + a2 sin(pi/4) + a4.
        let m = model();
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg).unwrap();
            let p = w.tip(&w.home);
            let x = leg.longitudinal_sign() * (0.2 + 0.133 * std::f64::consts::FRAC_1_SQRT_2 + 0.2196);
            assert!((p.x - x).abs() < 1e-9, "{leg} x {}", p.x);
            assert!((p.z + (0.3281 - 0.049)).abs() < 2e-4, "{leg} z {}", p.z);
            assert!((p.y - leg.lateral_sign() * (0.1 + 0.102 + 0.0185 + 0.0285)).abs() < 1e-9);
        }
    }

    #[test]
    fn a_level_track_has_both_end_rollers_at_one_height_whatever_the_abduction() {
        // Second method: the URDF's collision cylinders of the distal link (ankle end at
        // (0, 0, b4), tip end at (a4, 0, b4)) placed by the whole-tree link poses.
        let m = model();
        let robot = urdf_rs::read_file(default_urdf_path()).unwrap();
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg).unwrap();
            let distal = leg.link_name("distal");
            let cyl: Vec<Vector3<f64>> = robot
                .links
                .iter()
                .find(|l| l.name == distal)
                .unwrap()
                .collision
                .iter()
                .filter(|c| matches!(c.geometry, urdf_rs::Geometry::Cylinder { .. }))
                .map(|c| Vector3::new(c.origin.xyz.0[0], c.origin.xyz.0[1], c.origin.xyz.0[2]))
                .collect();
            let ankle_cyl = cyl.iter().find(|v| v.x.abs() < 1e-9).unwrap();
            // An abducted leg (0.3 rad) with its track level at a pitched body.
            let pitch = 0.1;
            let mut g = w.home;
            g[0] = 0.3;
            let p = w.tip(&g) + Vector3::new(0.02, 0.0, 0.03);
            let q = w.solve(&p, &g, Closure::Level { body_pitch: pitch }, 0.0).unwrap();
            assert!(q[0].abs() > 0.1, "{leg}: abduction {}", q[0]);
            let f = w.frames(&q);
            assert!((f.ankle() - f.links[3] * Point3::from(*ankle_cyl)).norm() < 1e-12);
            let world = Isometry3::from_parts(
                nalgebra::Translation3::identity(),
                nalgebra::UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -pitch),
            );
            let (a, t) = (world * f.ankle(), world * f.tip);
            assert!((a.z - t.z).abs() < 1e-7, "{leg}: ankle roller z {} vs tip z {}", a.z, t.z);
            assert!(((t - a).norm() - 0.2196).abs() < 1e-9);
            // The distal frame origin (the old "ankle") is b4 sin(abduction) off level.
            let o = world * (f.links[3] * Point3::origin());
            assert!((o.z - t.z).abs() > 0.0285 * q[0].abs().sin() * 0.5);
        }
    }

    #[test]
    fn ik_inverts_fk_and_refuses_what_is_out_of_reach() {
        let m = model();
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg).unwrap();
            // Held ankle: a pose with the ankle off home is recovered from a guess holding it.
            let q = [0.1, w.home[1] + 0.2, w.home[2] - 0.15, w.home[3] + 0.1];
            let p = w.tip(&q);
            let guess = [w.home[0], w.home[1], w.home[2], q[3]];
            let s = w.solve(&p, &guess, Closure::HeldAnkle, 0.0).unwrap();
            assert!((w.tip(&s) - p).norm() < 1e-7);
            for k in 0..4 {
                assert!((s[k] - q[k]).abs() < 1e-5, "{leg} joint {k}: {} vs {}", s[k], q[k]);
            }
            // Level track at a pitched body: the distal axis is horizontal in the world.
            let pitch = 0.1;
            let p = w.tip(&w.home) + Vector3::new(0.03, 0.0, 0.02);
            let s = w.solve(&p, &w.home, Closure::Level { body_pitch: pitch }, 0.0).unwrap();
            let f = w.frames(&s);
            let axis_body = f.links[3].rotation * Vector3::x();
            let world = nalgebra::UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -pitch) * axis_body;
            assert!(world.z.abs() < 1e-7, "{leg}: {world}");
            assert!((f.tip - p).norm() < 1e-7);
            // Sloped track at a pitched body: the ankle end above the tip by the asked sine
            // of the slope times the track length, in the world.
            let rise = 0.6;
            let s = w.solve(&p, &w.home, Closure::Sloped { body_pitch: pitch, ankle_rise: rise }, 0.0).unwrap();
            let f = w.frames(&s);
            let world = nalgebra::UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -pitch);
            let (a, t) = (world * f.ankle(), world * f.tip);
            assert!(((a.z - t.z) / (a - t).norm() - rise).abs() < 1e-7, "{leg}: slope {}", (a.z - t.z) / (a - t).norm());
            assert!((f.tip - p).norm() < 1e-7);
            let far = Point3::new(p.x, p.y, p.z - 1.0);
            assert!(w.solve(&far, &w.home, Closure::HeldAnkle, 0.0).is_err());
        }
    }
}
