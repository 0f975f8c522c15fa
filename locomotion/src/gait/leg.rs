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
//! A track may also stand on its ankle-end roller, tip raised (as the AIM 2016 gait pictures
//! show tracks on end): [`WalkingLeg::solve_on_ankle_roller`] holds that roller instead of
//! the tip, the track's slope in the world given.
//!
//! The forward kinematics are the URDF chain of [`RobotModel::leg_locked_track`] (so this
//! file holds no geometry of its own). The inverse kinematics are the closed forms of
//! Appendix C ([`crate::kinematics::ik`]): the held ankle is its θ4-fixed case, a level or
//! sloped track its [`IkCase::TrackSlope`] generalisation; of their up to 8 branches the one
//! nearest the starting guess (the previous solution along a motion) is taken, the branch
//! continuous with the motion. Where the guess is far from every branch (a planner trying
//! body poses from the present angles), Levenberg-Marquardt iterations from it decide, as
//! before the closed form was used: they find the branch a motion from the guess reaches.
//! The D-H table of the closed form (`params/robot.yaml`) is checked against the URDF chain
//! when the leg is built. A solution outside a joint's range (less a guard) is refused.

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};

use crate::kinematics::dh::{DhLeg, DhParams};
use crate::kinematics::ik::{self, IkCase};
use crate::model::{JointKind, Leg, LegJoint, ModelError, RobotModel, SerialChain};

use super::GaitError;

/// Iteration limit and tolerance [m] of the Levenberg-Marquardt tip IK.
const IK_MAX_ITER: usize = 100;
const IK_TOL_M: f64 = 1e-8;
/// A closed-form solution this close to the guess in every joint [rad] is taken without
/// iterating: it is where the iterations from the guess converge, bar a singular pose
/// (where any point of a family within their tolerance is as good). Chosen and checked in
/// `docs/gait-tuning.md`, "Planning speed": every plan the same to 1e-4 s with or without it.
const DIRECT_RAD: f64 = 0.05;
/// Passes of the ankle-roller-anchored IK ([`WalkingLeg::solve_on_ankle_roller`]) before it
/// iterates on the roller instead: at a miss shrinking by a few tenths a pass, 40 take a 1 cm
/// miss far below [`IK_TOL_M`].
const ANKLE_ANCHOR_PASSES: usize = 40;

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

/// World up in the frame of a body pitched by `pitch` [rad] (nose up > 0):
/// R_y(−pitch)ᵀ ẑ = (sin pitch, 0, cos pitch).
fn world_up(pitch: f64) -> Vector3<f64> {
    Vector3::new(pitch.sin(), 0.0, pitch.cos())
}

/// What a closure's residual needs that does not change along one solve: world up in the
/// body frame ([`world_up`]); the held ankle [rad]; the track length [m].
struct ClosureTerms {
    closure: Closure,
    up: Vector3<f64>,
    held: f64,
    track_len: f64,
    /// The point placed on the target is the ankle roller, not the tip.
    on_ankle: bool,
}

impl ClosureTerms {
    fn new(closure: Closure, held: f64, track_len: f64) -> Self {
        let up = match closure {
            Closure::Level { body_pitch } | Closure::Sloped { body_pitch, .. } => world_up(body_pitch),
            Closure::HeldAnkle => Vector3::zeros(),
        };
        ClosureTerms { closure, up, held, track_len, on_ankle: false }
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
    /// The leg through Table 7-1, for the closed-form IK; and body -> D-H frame 1.
    dh: DhLeg,
    shoulder_from_body: Isometry3<f64>,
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
    /// The leg `leg` of `model`, its inverse kinematics through the D-H table `dh` (thesis
    /// Table 7-1, `robot.dh` of `params/robot.yaml`), which must describe the same chain.
    pub fn new(model: &RobotModel, leg: Leg, dh: DhParams) -> Result<Self, GaitError> {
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
        // The closed form must invert this chain.
        let dh = DhLeg::from_model(model, leg, dh)
            .and_then(|d| d.check_against(model).map(|()| d))
            .map_err(|e| GaitError::Geometry(format!("{leg}: the D-H table of params/robot.yaml does not fit the URDF: {e}")))?;
        let shoulder_from_body = dh.mount.inverse();
        Ok(WalkingLeg { leg, chain, tip_in_distal, limits, home, dh, shoulder_from_body })
    }

    /// The chain (for masses and centres of mass).
    pub fn chain(&self) -> &SerialChain {
        &self.chain
    }

    /// Link frames and tip in the body frame for angles `q` [rad].
    pub fn frames(&self, q: &LegAngles) -> LegFrames {
        let mut links = [Isometry3::identity(); 4];
        let mut t = Isometry3::identity();
        for (i, l) in self.chain.links.iter().enumerate().take(4) {
            t = t * l.origin * UnitQuaternion::from_axis_angle(&l.axis, q[i]);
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
        let e = if k.on_ankle { f.ankle() } else { f.tip } - target;
        let c = match k.closure {
            // Scaled by the track length so both parts are metres.
            Closure::Level { .. } => k.track_len * (f.links[3].rotation * Vector3::x()).dot(&k.up),
            // The distal axis points from the ankle to the tip: down by the rise.
            Closure::Sloped { ankle_rise, .. } => k.track_len * ((f.links[3].rotation * Vector3::x()).dot(&k.up) + ankle_rise),
            Closure::HeldAnkle => 0.2 * (q[3] - k.held),
        };
        nalgebra::Vector4::new(e.x, e.y, e.z, c)
    }

    /// [`Self::residual`] at `q`, with the frames it was computed from.
    fn residual_at(&self, q: &LegAngles, target: &Point3<f64>, k: &ClosureTerms) -> (nalgebra::Vector4<f64>, LegFrames) {
        let f = self.frames(q);
        (self.residual(&f, q, target, k), f)
    }

    /// The residual's Jacobian in the joint angles at frames `f` (4×4; rows as
    /// [`Self::residual`]). Joint i turns everything after it about its axis a_i through its
    /// origin p_i (both in the body frame): the tip moves by a_i × (tip − p_i) per radian and
    /// the distal axis d by a_i × d, so the track's closure changes by (a_i × d) · up.
    fn jacobian(&self, f: &LegFrames, k: &ClosureTerms) -> nalgebra::Matrix4<f64> {
        let d = f.links[3].rotation * Vector3::x();
        let mut j = nalgebra::Matrix4::zeros();
        let point = if k.on_ankle { f.ankle() } else { f.tip };
        for (i, l) in self.chain.links.iter().enumerate().take(4) {
            let a = f.links[i].rotation * l.axis.into_inner();
            let dtip = a.cross(&(point - f.links[i].translation.vector).coords);
            let dc = match k.closure {
                Closure::Level { .. } | Closure::Sloped { .. } => k.track_len * a.cross(&d).dot(&k.up),
                Closure::HeldAnkle => {
                    if i == 3 {
                        0.2
                    } else {
                        0.0
                    }
                }
            };
            j.set_column(i, &nalgebra::Vector4::new(dtip.x, dtip.y, dtip.z, dc));
        }
        j
    }

    /// Levenberg-Marquardt iterations on the four conditions from `guess` [rad] with the
    /// analytic Jacobian: where they converge is the solution a motion from `guess`
    /// continues to, also when `guess` is far from every solution.
    fn iterate(&self, target: &Point3<f64>, guess: &LegAngles, closure: Closure, on_ankle: bool) -> Result<LegAngles, GaitError> {
        let k = ClosureTerms { on_ankle, ..ClosureTerms::new(closure, guess[3], self.tip_in_distal.norm()) };
        let mut q = *guess;
        let mut converged = false;
        // Levenberg-Marquardt on the 4 conditions: robust near the workspace boundary, where
        // plain Newton steps overshoot.
        let (mut r, mut f) = self.residual_at(&q, target, &k);
        let mut lambda = 1e-4;
        for _ in 0..IK_MAX_ITER {
            if r.norm() < IK_TOL_M {
                converged = true;
                break;
            }
            let j = self.jacobian(&f, &k);
            let jt = j.transpose();
            let (jtj, g) = (jt * j, -(jt * r));
            let mut improved = false;
            for _ in 0..8 {
                // J^T J + λ I is symmetric positive definite for λ > 0.
                let Some(dq) = (jtj + nalgebra::Matrix4::identity() * lambda).cholesky().map(|c| c.solve(&g)) else { break };
                let scale = (0.3 / dq.amax().max(1e-300)).min(1.0);
                let mut qn = q;
                for k in 0..4 {
                    qn[k] += scale * dq[k];
                }
                let (rn, fnew) = self.residual_at(&qn, target, &k);
                if rn.iter().all(|v| v.is_finite()) && rn.norm() < r.norm() {
                    q = qn;
                    r = rn;
                    f = fnew;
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
        Ok(q)
    }

    /// Angles that put the tip at `target` (body frame) [m] under `closure`, continuing
    /// from `guess` [rad]. The closed form first: no branch, no solution (refused without
    /// iterating, as most poses a planner's grid search tries are); its branch nearest the
    /// guess, if within [`DIRECT_RAD`]; else the iterations from the guess decide. Refused
    /// when out of reach or when the solution is within `guard` [rad] of a joint limit.
    pub fn solve(&self, target: &Point3<f64>, guess: &LegAngles, closure: Closure, guard: f64) -> Result<LegAngles, GaitError> {
        if !(target.coords.iter().all(|v| v.is_finite())) {
            return Err(GaitError::NotFinite("tip target"));
        }
        let case = match closure {
            Closure::Level { body_pitch } => IkCase::TrackSlope { up: world_up(body_pitch), rise: 0.0 },
            Closure::Sloped { body_pitch, ankle_rise } => IkCase::TrackSlope { up: world_up(body_pitch), rise: ankle_rise },
            Closure::HeldAnkle => IkCase::FixedAnkle { ankle: guess[3] },
        };
        let p = (self.shoulder_from_body * target).coords;
        let near = ik::nearest(&self.dh, &p, case, guess)
            .map_err(|_| GaitError::Unreachable { leg: self.leg, target: [target.x, target.y, target.z] })?;
        let q = if (0..4).all(|k| (near[k] - guess[k]).abs() <= DIRECT_RAD) { near } else { self.iterate(target, guess, closure, false)? };
        self.check_limits(&q, guard)?;
        Ok(q)
    }

    /// Refuses angles within `guard` [rad] of a joint limit (or beyond it).
    fn check_limits(&self, q: &LegAngles, guard: f64) -> Result<(), GaitError> {
        for k in 0..4 {
            let (lo, hi) = self.limits[k];
            if !(q[k] >= lo + guard && q[k] <= hi - guard) {
                return Err(GaitError::JointLimit {
                    leg: self.leg,
                    joint: ["abduction", "flexion", "knee", "ankle"][k],
                    value: q[k],
                    lower: lo,
                    upper: hi,
                });
            }
        }
        Ok(())
    }

    /// Angles that put the ankle-end roller's axis point ([`LegFrames::ankle`]) at `target`
    /// (body frame) [m], the track standing on that roller with its tip end raised in the
    /// world by `tip_rise` [-] (the sine of its slope) times the track length, continuing
    /// from `guess` [rad]; the body's pitch is `body_pitch` [rad]. The tip is then `target`
    /// plus the track vector, whose direction turns with the abduction alone: the
    /// tip-anchored [`Self::solve`] under [`Closure::Sloped`] (the ankle end below the tip)
    /// at the tip this asks for, the tip moved by the roller's miss until the roller is within
    /// the IK tolerance (each pass shrinks the miss by about the track length times the
    /// cosine of its slope over the leg's reach); where the passes stall, Levenberg-Marquardt
    /// on the roller point itself from `guess`. Refusals as [`Self::solve`].
    pub fn solve_on_ankle_roller(
        &self,
        target: &Point3<f64>,
        guess: &LegAngles,
        body_pitch: f64,
        tip_rise: f64,
        guard: f64,
    ) -> Result<LegAngles, GaitError> {
        if !(target.coords.iter().all(|v| v.is_finite()) && tip_rise.is_finite()) {
            return Err(GaitError::NotFinite("ankle roller target"));
        }
        let closure = Closure::Sloped { body_pitch, ankle_rise: -tip_rise };
        // First tip: the guess's track turned to the slope about the horizontal.
        let f = self.frames(guess);
        let (track, up) = (f.tip - f.ankle(), world_up(body_pitch));
        let level = track - up * track.dot(&up);
        let mut tip = target + track.norm() * (level.normalize() * (1.0 - tip_rise * tip_rise).max(0.0).sqrt() + up * tip_rise);
        let mut q = *guess;
        let mut last = f64::INFINITY;
        for _ in 0..ANKLE_ANCHOR_PASSES {
            let Ok(next) = self.solve(&tip, &q, closure, guard) else { break };
            let miss = self.frames(&next).ankle() - target;
            if miss.norm() < IK_TOL_M {
                return Ok(next);
            }
            if miss.norm() > 0.8 * last {
                break;
            }
            (q, last) = (next, miss.norm());
            tip -= miss;
        }
        // The passes stalled (a strongly abducted leg, where the track's direction turns fast
        // with the tip): the iterations on the roller itself from the guess decide.
        let q = self.iterate(target, guess, closure, true)?;
        self.check_limits(&q, guard)?;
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

    fn dh() -> DhParams {
        DhParams::load_default().unwrap()
    }

    /// A random pose 0.05 rad inside every range, and a guess within 0.02 rad of it.
    fn pose_and_guess(w: &WalkingLeg, rng: &mut rand::rngs::StdRng) -> (LegAngles, LegAngles) {
        let q: LegAngles = std::array::from_fn(|k| rand::Rng::random_range(rng, w.limits[k].0 + 0.05..w.limits[k].1 - 0.05));
        let guess = std::array::from_fn(|k| q[k] + rand::Rng::random_range(rng, -0.02..0.02));
        (q, guess)
    }

    #[test]
    fn from_a_nearby_guess_the_ik_returns_the_pose_that_made_the_target() {
        // Second method: targets made by the URDF chain's forward kinematics at random
        // poses across the ranges, seeded a little off each pose, under each closure the
        // pose satisfies. The answer must reach the target under the closure (by the chain's
        // FK) and be no farther from the guess than the pose that made it; it is that pose
        // unless another branch is as near (two track slopes meet where the track is as
        // steep as the leg plane allows).
        let m = model();
        let mut rng = <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(21);
        let (mut same, mut all) = (0, 0);
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg, dh()).unwrap();
            for _ in 0..200 {
                let (q, guess) = pose_and_guess(&w, &mut rng);
                let f = w.frames(&q);
                let d = f.links[3].rotation * Vector3::x();
                // The body pitch at which this track is level: d · (sin p, 0, cos p) = 0.
                let pitch = (-d.z).atan2(d.x);
                let up = world_up;
                let rise = -d.dot(&up(0.1));
                let held = [guess[0], guess[1], guess[2], q[3]];
                for (closure, g, u, r) in [
                    (Closure::Level { body_pitch: pitch }, guess, up(pitch), 0.0),
                    (Closure::Sloped { body_pitch: 0.1, ankle_rise: rise }, guess, up(0.1), rise),
                    (Closure::HeldAnkle, held, Vector3::zeros(), 0.0),
                ] {
                    let s = w.solve(&f.tip, &g, closure, 0.0).unwrap();
                    let fs = w.frames(&s);
                    assert!((fs.tip - f.tip).norm() < 1e-9, "{leg} {closure:?}: tip off by {}", (fs.tip - f.tip).norm());
                    match closure {
                        Closure::HeldAnkle => assert_eq!(s[3], q[3]),
                        _ => assert!(((fs.links[3].rotation * Vector3::x()).dot(&u) + r).abs() < 1e-12, "{leg} {closure:?}"),
                    }
                    let dist = |a: &LegAngles| (0..4).map(|k| (a[k] - g[k]).powi(2)).sum::<f64>();
                    assert!(dist(&s) <= dist(&q) + 1e-12, "{leg} {closure:?}: {s:?} farther than {q:?}");
                    all += 1;
                    same += s.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9) as usize;
                }
            }
        }
        assert!(same as f64 > 0.98 * all as f64, "{same} of {all} returned the pose that made the target");
    }

    #[test]
    fn on_its_ankle_roller_the_ik_returns_the_pose_that_made_the_roller_point() {
        // Second method: the URDF chain's forward kinematics at random poses whose track
        // points up from its ankle end (tip raised), seeded a little off each pose. The answer
        // must put the ankle roller on the target and the track at the pose's slope, and be
        // the pose that made them.
        let m = model();
        let mut rng = <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(33);
        let (mut same, mut all) = (0, 0);
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg, dh()).unwrap();
            while all < 150 * (Leg::ALL.iter().position(|l| *l == leg).unwrap() + 1) {
                let (q, guess) = pose_and_guess(&w, &mut rng);
                let f = w.frames(&q);
                let pitch = 0.1;
                let d = f.links[3].rotation * Vector3::x();
                let tip_rise = d.dot(&world_up(pitch));
                if !(0.1..0.95).contains(&tip_rise) {
                    continue;
                }
                let s = w.solve_on_ankle_roller(&f.ankle(), &guess, pitch, tip_rise, 0.0).unwrap();
                let fs = w.frames(&s);
                assert!((fs.ankle() - f.ankle()).norm() < 1e-8, "{leg}: roller off by {}", (fs.ankle() - f.ankle()).norm());
                let ds = fs.links[3].rotation * Vector3::x();
                // The IK tolerance (1e-8 m) over the track length, where the iterations decide.
                assert!(
                    (ds.dot(&world_up(pitch)) - tip_rise).abs() < 1e-7,
                    "{leg}: slope off by {:e}",
                    ds.dot(&world_up(pitch)) - tip_rise
                );
                let dist = |a: &LegAngles| (0..4).map(|k| (a[k] - guess[k]).powi(2)).sum::<f64>().sqrt();
                assert!(dist(&s) <= dist(&q) + 1e-4, "{leg}: {s:?} farther from the guess than {q:?}");
                all += 1;
                // Where the iterations decide near a steep track, the angles are the pose's
                // within their tolerance's reach, about 1e-5 rad.
                same += s.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-4) as usize;
            }
        }
        assert!(same as f64 > 0.95 * all as f64, "{same} of {all} returned the pose that made the roller point");
    }

    #[test]
    fn a_dh_table_off_the_urdf_is_refused() {
        // The closed form would put the tip 1 mm off where the chain's FK says it is.
        let mut p = dh();
        p.a[2] += 1e-3;
        let e = WalkingLeg::new(&model(), Leg::RL, p).unwrap_err().to_string();
        assert!(e.contains("RL") && e.contains("off the URDF chain"), "{e}");
    }

    #[test]
    fn out_of_reach_and_out_of_range_targets_are_refused() {
        let m = model();
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg, dh()).unwrap();
            let shoulder = Point3::from(w.dh.mount.translation.vector);
            // Beyond the stretched leg.
            let out = shoulder + (w.tip(&w.home) - shoulder).normalize() * 0.7;
            for closure in [Closure::HeldAnkle, Closure::Level { body_pitch: 0.0 }] {
                assert!(matches!(w.solve(&out, &w.home, closure, 0.0), Err(GaitError::Unreachable { .. })), "{leg} {closure:?}");
            }
            // Steeper than any track can stand: no direction in the leg plane has the slope.
            assert!(matches!(
                w.solve(&w.tip(&w.home), &w.home, Closure::Sloped { body_pitch: 0.0, ankle_rise: 1.5 }, 0.0),
                Err(GaitError::Unreachable { .. })
            ));
            // Reachable, but only with the knee within the guard of its limit.
            let mut q = w.home;
            q[2] = w.limits[2].1 - 0.01;
            let e = w.solve(&w.tip(&q), &q, Closure::HeldAnkle, 0.02).unwrap_err();
            assert!(matches!(e, GaitError::JointLimit { joint: "knee", .. }), "{leg}: {e}");
        }
    }

    #[test]
    fn the_analytic_jacobian_is_the_central_difference_of_the_residual() {
        // Second method: central differences of the residual (error O(h²) ≈ 1e-12), for every
        // closure, at poses away from home on every leg.
        let m = model();
        let target = Point3::new(0.3, -0.2, -0.25);
        for leg in Leg::ALL {
            let w = WalkingLeg::new(&m, leg, dh()).unwrap();
            for q in [[0.2, w.home[1] - 0.3, w.home[2] + 0.4, w.home[3] - 0.2], [-0.35, w.home[1] + 0.5, w.home[2] - 0.7, w.home[3] + 0.6]]
            {
                for closure in
                    [Closure::Level { body_pitch: 0.15 }, Closure::Sloped { body_pitch: -0.2, ankle_rise: 0.4 }, Closure::HeldAnkle]
                {
                    let k = ClosureTerms::new(closure, q[3] - 0.1, w.tip_in_distal.norm());
                    let j = w.jacobian(&w.frames(&q), &k);
                    let h = 1e-6;
                    for c in 0..4 {
                        let (mut qp, mut qm) = (q, q);
                        qp[c] += h;
                        qm[c] -= h;
                        let col = (w.residual_at(&qp, &target, &k).0 - w.residual_at(&qm, &target, &k).0) / (2.0 * h);
                        let err = (col - j.column(c)).amax();
                        assert!(err < 1e-8, "{leg} {closure:?} joint {c}: {err:e} ({col} vs {})", j.column(c));
                    }
                }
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
            let w = WalkingLeg::new(&m, leg, dh()).unwrap();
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
            let w = WalkingLeg::new(&m, leg, dh()).unwrap();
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
            let w = WalkingLeg::new(&m, leg, dh()).unwrap();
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
            let w = WalkingLeg::new(&m, leg, dh()).unwrap();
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
