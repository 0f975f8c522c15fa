//! Closed-form inverse kinematics of one Cricket leg (thesis 7.3.1 and Appendix C): the tip
//! position (3 equations, eq. 7.10 / TT) for 4 joints, made solvable by fixing one more
//! quantity:
//!
//! - [`IkCase::FixedAnkle`]: θ4 known (Appendix C, Cricket θ4 = −π/2). Eq. UU,
//!   p_x sin θ1 − p_y cos θ1 = b2 + b3 + b4, gives two θ1; with θ1, eq. ZZ gives the in-plane
//!   reach R = p_x cos θ1 + p_y sin θ1 and eq. VV(3) the height p_z; the shank and the
//!   track with θ4 fixed form one rigid link of length L = |a3 + a4 e^{iθ4}|, so (R, p_z) is
//!   a planar two-link problem (eq. XX-CCC) with two elbow branches: up to 4 solutions.
//! - [`IkCase::ZeroAbduction`]: θ1 = 0 and the track pitch θ2 + θ3 + θ4 given (7.3.1: with
//!   the belt parallel to the ground θ1 = 0). Then the tip must lie in the plane
//!   p_y = −(b2 + b3 + b4) of frame 1, the ankle is a4 back along the track, and the
//!   thigh and shank solve a planar two-link problem: up to 2 solutions.
//! - [`IkCase::TrackSlope`]: the track's direction d (ankle to tip, D-H x5 =
//!   (c1 c234, s1 c234, s234) in frame 1) at a given slope to a given "up" u, d · u = −rise:
//!   the gait's level track ("the track belt face are always parallel to the ground", 8.2;
//!   rise 0) with the abduction free. θ1 comes from eq. UU as in the first case (the
//!   lateral offsets lie along the parallel axes, whatever the other joints); with θ1 known
//!   the condition reads A cos ψ + B sin ψ = −rise in ψ = θ2 + θ3 + θ4 (A = c1 u_x + s1 u_y,
//!   B = u_z), two roots; each puts the ankle a4 back along the track and leaves the planar
//!   two-link problem of the second case: up to 8 solutions.
//!
//! The thesis's printed formulas (θ1 = 2 atan(...), θ2 = atan(k / ±√...) − atan(m / n)) are
//! the same solutions; here every angle comes from `atan2` so that all quadrants are right and
//! no branch divides by zero. Two printed formulas of Appendix C have typos, found by the
//! tests (which check the solutions against UU, XX and CCC): in XX, m = ±2 a2 √(p_x² + p_y² −
//! B²) (the factor a2 is missing), and in BBB / CCC the a4 term is + a4 sin θ3, not − a4 sin θ3. Targets and angles are in the body frame and in URDF joint values
//! (the D-H angles are derived through [`DhLeg`]); lengths in metres, angles in radians.
//! A target that no joint values reach is [`KinematicsError::Unreachable`], never NaN.

use std::f64::consts::PI;

use nalgebra::{Point3, Vector3};

use super::KinematicsError;
use super::dh::DhLeg;

/// Slack on the reach tests and on the θ1 = 0 plane [m]: round-off of a target computed by
/// forward kinematics, far below any mechanical tolerance.
const REACH_TOL: f64 = 1e-9;
/// Two solutions closer than this in every joint are one [rad].
const SAME_TOL: f64 = 1e-10;
/// Slack on the joint limits when classifying a solution [rad].
const LIMIT_TOL: f64 = 1e-12;

/// Which extra condition makes the 4-joint leg's IK well posed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum IkCase {
    /// The ankle joint is held at `ankle` (joint value, rad); Appendix C uses −π/2.
    FixedAnkle { ankle: f64 },
    /// Abduction at 0 and the track pitch q2 + q3 + q4 = `track_pitch` (joint values, rad);
    /// −π/2 is a track parallel to the ground with the body level (`params/robot.yaml`).
    ZeroAbduction { track_pitch: f64 },
    /// The track (ankle to tip) has d · `up` = −`rise` [-], `up` a unit vector in the body
    /// frame (world up for a pitched body): rise 0 is a track level in the world, rise > 0 a
    /// track whose ankle end is higher than its tip.
    TrackSlope { up: Vector3<f64>, rise: f64 },
}

/// Why a target has no closed-form solution: cheap to make (the gait's body-pose search
/// meets it at most poses it tries); [`solve`] words it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NoSolution {
    /// Distance [m] from the flexion axis beyond the stretched reach `max` [m].
    TooFar { d: f64, max: f64 },
    /// Distance [m] from the flexion axis inside the folded reach `min` [m].
    TooNear { d: f64, min: f64 },
    /// The wrist on the flexion axis: any flexion reaches it.
    OnFlexionAxis,
    /// Distance [m] from the abduction axis less than the lateral offset b2 + b3 + b4 [m].
    InsideOffset { rho: f64, offset: f64 },
    /// With abduction 0 the tip stays `offset` [m] off the abduction axis's plane; the
    /// target is `off` [m] off it.
    OffPlane { offset: f64, off: f64 },
    /// No track direction in the leg plane has the asked slope: |rise| above the largest
    /// `max` [-] the plane allows.
    NoSlope { rise: f64, max: f64 },
    /// A link of the planar pair has no length [m].
    ZeroLink { l1: f64, l2: f64 },
    /// A non-finite target, ankle, pitch or direction.
    NotFinite,
    /// The D-H table lacks Table 7-1's structure or the axes' signs do not allow the case.
    Structure,
}

impl NoSolution {
    fn into_error(self, leg: &DhLeg, target: &Vector3<f64>, case: IkCase) -> KinematicsError {
        use KinematicsError as E;
        match self {
            NoSolution::TooFar { d, max } => E::Unreachable(format!("{d:.6} m from the flexion axis, the leg reaches {max:.6} m")),
            NoSolution::TooNear { d, min } => {
                E::Unreachable(format!("{d:.6} m from the flexion axis, the leg folds no closer than {min:.6} m"))
            }
            NoSolution::OnFlexionAxis => E::Singular("the target is on the flexion axis: any flexion reaches it".into()),
            NoSolution::ZeroLink { l1, l2 } => E::Singular(format!("a link of the planar pair has length {l1} / {l2}")),
            NoSolution::InsideOffset { rho, offset } => {
                E::Unreachable(format!("{rho:.6} m from the abduction axis, less than the leg's lateral offset {offset:.6} m"))
            }
            NoSolution::OffPlane { offset, off } => E::Unreachable(format!(
                "with abduction 0 the tip stays {offset:.6} m off the abduction axis's plane, the target is {off:.6} m off"
            )),
            NoSolution::NoSlope { rise, max } => {
                E::Unreachable(format!("no track direction in the leg plane has slope {rise:.6}, at most {max:.6}"))
            }
            NoSolution::NotFinite => E::NonFiniteTarget(format!("[{}, {}, {}] with {case:?}", target.x, target.y, target.z)),
            NoSolution::Structure => match leg.params.check_cricket_structure() {
                Err(e) => e,
                Ok(()) => E::NotDh {
                    joint: leg.joint_names[1].clone(),
                    why: "flexion, knee and ankle axes must point the same way for a track pitch".into(),
                },
            },
        }
    }
}

/// At most this many solutions: 2 abduction roots × 2 track directions × 2 knee signs.
pub const MAX_SOLUTIONS: usize = 8;

/// A branch's name parts: abduction root, track direction (only [`IkCase::TrackSlope`]),
/// knee sign (D-H: + or − relative bend).
type BranchParts = (&'static str, &'static str, usize);

/// Every branch's D-H angles θ1..θ4 for the tip at `p` in D-H frame 1 [m], without
/// allocating; returns how many of `out` are filled.
fn branches(leg: &DhLeg, p: &Vector3<f64>, case: IkCase, out: &mut [([f64; 4], BranchParts); MAX_SOLUTIONS]) -> Result<usize, NoSolution> {
    if !p.iter().all(|v| v.is_finite()) {
        return Err(NoSolution::NotFinite);
    }
    if leg.params.check_cricket_structure().is_err() {
        return Err(NoSolution::Structure);
    }
    let (a2, a3, a4) = (leg.params.a[1], leg.params.a[2], leg.params.a[3]);
    let bsum = leg.params.lateral_offset();
    let mut n = 0;
    // Eq. UU: ρ sin(θ1 − φ) = b2 + b3 + b4 with ρ, φ the polar form of (p_x, p_y).
    let abduction_roots = || -> Result<[(&'static str, f64); 2], NoSolution> {
        let rho = p.x.hypot(p.y);
        if rho < bsum - REACH_TOL {
            return Err(NoSolution::InsideOffset { rho, offset: bsum });
        }
        let phi = p.y.atan2(p.x);
        let delta = (bsum / rho).clamp(-1.0, 1.0).asin();
        Ok([("A", phi + delta), ("B", phi + PI - delta)])
    };
    match case {
        IkCase::FixedAnkle { ankle } => {
            if !ankle.is_finite() {
                return Err(NoSolution::NotFinite);
            }
            let t4 = leg.signs[3] * ankle;
            // Shank + track as one link: a3 + a4 e^{iθ4} = L e^{iβ}.
            let (lx, ly) = (a3 + a4 * t4.cos(), a4 * t4.sin());
            let l = lx.hypot(ly);
            let beta = ly.atan2(lx);
            for (name, t1) in abduction_roots()? {
                // Eq. ZZ: in-plane reach; eq. VV row 3: height.
                let reach = p.x * t1.cos() + p.y * t1.sin();
                for (knee, (t2, g)) in two_link(reach, p.z, a2, l)?.into_iter().enumerate() {
                    out[n] = ([t1, t2, g - beta, t4], (name, "", knee));
                    n += 1;
                }
            }
        }
        IkCase::ZeroAbduction { track_pitch } => {
            if !track_pitch.is_finite() {
                return Err(NoSolution::NotFinite);
            }
            if leg.signs[1] != leg.signs[2] || leg.signs[2] != leg.signs[3] {
                return Err(NoSolution::Structure);
            }
            // Eq. TT with θ1 = 0: p_y = −(b2 + b3 + b4), p_x = R, p_z = Z.
            if (p.y + bsum).abs() > REACH_TOL {
                return Err(NoSolution::OffPlane { offset: bsum, off: -p.y });
            }
            let psi = leg.signs[1] * track_pitch;
            let (wx, wz) = (p.x - a4 * psi.cos(), p.z - a4 * psi.sin());
            for (knee, (t2, t3)) in two_link(wx, wz, a2, a3)?.into_iter().enumerate() {
                out[n] = ([0.0, t2, t3, psi - t2 - t3], ("0", "", knee));
                n += 1;
            }
        }
        IkCase::TrackSlope { up, rise } => {
            if !(up.iter().all(|v| v.is_finite()) && rise.is_finite()) {
                return Err(NoSolution::NotFinite);
            }
            let u = leg.mount.rotation.inverse() * up;
            let mut last = None;
            for (name, t1) in abduction_roots()? {
                let (s1, c1) = t1.sin_cos();
                // A cos ψ + B sin ψ = ρ cos(ψ − φ) = −rise.
                let (a, b) = (c1 * u.x + s1 * u.y, u.z);
                let rho = a.hypot(b);
                if rho < rise.abs() - REACH_TOL || rho < REACH_TOL {
                    last = Some(NoSolution::NoSlope { rise, max: rho });
                    continue;
                }
                let (phi, gap) = (b.atan2(a), (-rise / rho).clamp(-1.0, 1.0).acos());
                let reach = p.x * c1 + p.y * s1;
                for (track, psi) in [("1", phi + gap), ("2", phi - gap)] {
                    let (wx, wz) = (reach - a4 * psi.cos(), p.z - a4 * psi.sin());
                    match two_link(wx, wz, a2, a3) {
                        Ok(sols) => {
                            for (knee, (t2, t3)) in sols.into_iter().enumerate() {
                                out[n] = ([t1, t2, t3, psi - t2 - t3], (name, track, knee));
                                n += 1;
                            }
                        }
                        Err(e) => last = Some(e),
                    }
                }
            }
            if n == 0 {
                return Err(last.unwrap_or(NoSolution::NotFinite));
            }
        }
    }
    Ok(n)
}

/// One inverse kinematics solution.
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// URDF joint values abduction, flexion, knee, ankle [rad], each brought into its range by
    /// ±2π when that is possible.
    pub q: [f64; 4],
    /// Every joint within its URDF limits.
    pub within_limits: bool,
    /// Which branch: e.g. "abduction A, knee +". A and B are the two roots of eq. UU (A: the
    /// in-plane reach p_x cos θ1 + p_y sin θ1 ≥ 0, B: ≤ 0); ± the sign of the knee's bend
    /// relative to the straight (shank + track) link, in joint values.
    pub branch: String,
}

fn wrap(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI { w - 2.0 * PI } else { w }
}

/// Planar two-link: find (φ1, γ) with x + i y = l1 e^{iφ1} + l2 e^{i(φ1+γ)}, both signs of γ.
fn two_link(x: f64, y: f64, l1: f64, l2: f64) -> Result<[(f64, f64); 2], NoSolution> {
    if l1 <= 0.0 || l2 <= 0.0 {
        return Err(NoSolution::ZeroLink { l1, l2 });
    }
    let d2 = x * x + y * y;
    let d = d2.sqrt();
    if d > l1 + l2 + REACH_TOL {
        return Err(NoSolution::TooFar { d, max: l1 + l2 });
    }
    if d < (l1 - l2).abs() - REACH_TOL {
        return Err(NoSolution::TooNear { d, min: (l1 - l2).abs() });
    }
    if d < REACH_TOL {
        return Err(NoSolution::OnFlexionAxis);
    }
    let c = ((d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let g = c.acos();
    let sol = |g: f64| {
        let phi1 = y.atan2(x) - (l2 * g.sin()).atan2(l1 + l2 * g.cos());
        (phi1, g)
    };
    Ok([sol(g), sol(-g)])
}

/// Bring each joint value into its limits by ±2π when possible, else to (−π, π].
fn into_range(leg: &DhLeg, q: [f64; 4]) -> ([f64; 4], bool) {
    let mut ok = true;
    let mut out = q;
    for k in 0..4 {
        let (lo, hi) = leg.limits[k];
        let w = wrap(q[k]);
        let found = [w, w - 2.0 * PI, w + 2.0 * PI].into_iter().find(|v| *v >= lo - LIMIT_TOL && *v <= hi + LIMIT_TOL);
        match found {
            Some(v) => out[k] = v.clamp(lo, hi),
            None => {
                out[k] = w;
                ok = false;
            }
        }
    }
    (out, ok)
}

/// Branch names of the two elbow solutions (positive, negative relative knee angle in D-H
/// terms), in joint-value terms so that mirrored legs name mirrored branches alike.
fn knee_labels(leg: &DhLeg) -> [&'static str; 2] {
    if leg.signs[2] > 0.0 { ["+", "-"] } else { ["-", "+"] }
}

/// Every solution for the tip (D-H frame 5 origin) at `target` in the body frame [m].
/// Solutions outside the joint limits are returned too, flagged; an unreachable or singular
/// target is an error.
pub fn solve(leg: &DhLeg, target: &Vector3<f64>, case: IkCase) -> Result<Vec<IkSolution>, KinematicsError> {
    let p = (leg.mount.inverse() * Point3::from(*target)).coords;
    let mut raw = [([0.0; 4], ("", "", 0)); MAX_SOLUTIONS];
    let n = branches(leg, &p, case, &mut raw).map_err(|e| e.into_error(leg, target, case))?;
    let labels = knee_labels(leg);
    let mut out: Vec<IkSolution> = Vec::new();
    for (theta, (abduction, track, knee)) in &raw[..n] {
        let (q, within_limits) = into_range(leg, leg.joint_values(theta));
        let dup = out.iter().any(|s| s.q.iter().zip(&q).all(|(a, b)| wrap(a - b).abs() < SAME_TOL));
        if !dup {
            let track = if track.is_empty() { String::new() } else { format!(", track {track}") };
            out.push(IkSolution { q, within_limits, branch: format!("abduction {abduction}{track}, knee {}", labels[*knee]) });
        }
    }
    Ok(out)
}

/// The solution nearest to `seed` (joint values [rad]; the Euclidean norm of the wrapped
/// differences), each joint value within π of the seed's: the branch a motion that started
/// at `seed` continues on. Limits are not applied; `target` is in D-H frame 1 [m] (the body
/// frame target through `leg.mount`'s inverse). Allocation-free.
pub fn nearest(leg: &DhLeg, target_in_shoulder: &Vector3<f64>, case: IkCase, seed: &[f64; 4]) -> Result<[f64; 4], NoSolution> {
    let mut raw = [([0.0; 4], ("", "", 0)); MAX_SOLUTIONS];
    let n = branches(leg, target_in_shoulder, case, &mut raw)?;
    let mut best = (f64::INFINITY, *seed);
    for (theta, _) in &raw[..n] {
        let v = leg.joint_values(theta);
        let q: [f64; 4] = std::array::from_fn(|k| seed[k] + wrap(v[k] - seed[k]));
        let d: f64 = (0..4).map(|k| (q[k] - seed[k]).powi(2)).sum();
        if d < best.0 {
            best = (d, q);
        }
    }
    Ok(best.1)
}

/// The solution within the joint limits nearest to `seed` (joint values, rad; distance is the
/// Euclidean norm of the wrapped differences), or an error naming why none fits.
pub fn choose<'a>(solutions: &'a [IkSolution], seed: &[f64; 4]) -> Result<&'a IkSolution, KinematicsError> {
    let dist = |s: &IkSolution| s.q.iter().zip(seed).map(|(a, b)| wrap(a - b).powi(2)).sum::<f64>();
    solutions.iter().filter(|s| s.within_limits).min_by(|a, b| dist(a).total_cmp(&dist(b))).ok_or_else(|| {
        KinematicsError::OutsideLimits(format!("{} solution(s) reach the target but each breaks a joint limit", solutions.len()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::chain_fk::ChainFk;
    use crate::kinematics::dh::DhParams;
    use crate::model::{Leg, RobotModel, default_urdf_path};
    use nalgebra::Isometry3;
    use rand::{Rng, SeedableRng, rngs::StdRng};
    use std::f64::consts::FRAC_PI_2;

    fn setup() -> (RobotModel, DhParams) {
        (RobotModel::from_urdf_file(&default_urdf_path()).unwrap(), DhParams::load_default().unwrap())
    }

    /// Tip by the URDF chain (the route IK was not derived from).
    fn urdf_tip(m: &RobotModel, leg: Leg, q: &[f64; 4]) -> Vector3<f64> {
        let chain = m.leg(leg).unwrap();
        let mut fk = ChainFk::new(&chain);
        let poses = fk.compute(&chain, &Isometry3::identity(), &[q[0], q[1], q[2], q[3], 0.0]).unwrap();
        poses[4].translation.vector
    }

    fn random_q(rng: &mut StdRng, leg: &DhLeg) -> [f64; 4] {
        std::array::from_fn(|k| rng.random_range(leg.limits[k].0..=leg.limits[k].1))
    }

    fn close(a: &[f64; 4], b: &[f64; 4]) -> bool {
        a.iter().zip(b).all(|(x, y)| wrap(x - y).abs() < 1e-7)
    }

    #[test]
    fn fixed_ankle_every_branch_returns_the_target() {
        let (m, p) = setup();
        let mut rng = StdRng::seed_from_u64(11);
        let mut counts = [0usize; 5];
        let mut worst: f64 = 0.0;
        for leg in Leg::ALL {
            let dh = DhLeg::from_model(&m, leg, p).unwrap();
            for _ in 0..300 {
                let mut q = random_q(&mut rng, &dh);
                q[3] = -FRAC_PI_2; // Appendix C
                let target = urdf_tip(&m, leg, &q);
                let sols = solve(&dh, &target, IkCase::FixedAnkle { ankle: -FRAC_PI_2 }).unwrap();
                counts[sols.len()] += 1;
                for s in &sols {
                    worst = worst.max((urdf_tip(&m, leg, &s.q) - target).norm());
                    assert!((s.q[3] + FRAC_PI_2).abs() < 1e-12 || (wrap(s.q[3] + FRAC_PI_2)).abs() < 1e-12);
                }
                assert!(sols.iter().any(|s| close(&s.q, &q)), "{leg}: {q:?} not among {sols:?}");
                // Seeded at the generating pose, the chooser returns it.
                let c = choose(&sols, &q).unwrap();
                assert!(close(&c.q, &q) && c.within_limits);
            }
        }
        assert!(worst < 1e-9, "FK(IK(p)) off by {worst} m");
        // Generic targets have four distinct solutions (2 abduction roots x 2 knee signs).
        assert!(counts[4] > 1000, "{counts:?}");
    }

    /// The solutions satisfy Appendix C's own equations for θ4 = −π/2 (D-H angles, frame 1):
    /// UU, the thesis's θ1 = 2 atan((p_x ± √(p_x² + p_y² − B²)) / (B − p_y)), XX, and CCC.
    /// XX as printed has m = ±2√(p_x² + p_y² − B²); squaring ZZ and VV(3) gives
    /// m = ±2 a2 √(...), so the printed m lacks the factor a2 (a second typo, like eq. 7.7's).
    /// BBB / CCC as printed read a3 cos θ3 − a4 sin θ3; ZZ·cos θ2 + VV(3)·sin θ2 gives
    /// a2 + a3 cos θ3 + a4 sin θ3 (sign typo): the corrected form holds, the printed does not.
    #[test]
    fn solutions_satisfy_the_appendix_c_equations() {
        let (m, p) = setup();
        let (a2, a3, a4, b) = (p.a[1], p.a[2], p.a[3], p.lateral_offset());
        let mut rng = StdRng::seed_from_u64(13);
        let mut printed_ccc_differs = false;
        // FL and RR have D-H angles = joint values (axes +z), so θ4 = −π/2 there.
        for leg in [Leg::FL, Leg::RR] {
            let dh = DhLeg::from_model(&m, leg, p).unwrap();
            for _ in 0..200 {
                let mut q = random_q(&mut rng, &dh);
                q[3] = -FRAC_PI_2;
                let target = urdf_tip(&m, leg, &q);
                let pt = (dh.mount.inverse() * nalgebra::Point3::from(target)).coords;
                let (px, py, pz) = (pt.x, pt.y, pt.z);
                let root = (px * px + py * py - b * b).sqrt();
                let thesis_t1 = [1.0, -1.0].map(|sg: f64| 2.0 * ((px + sg * root) / (b - py)).atan());
                for s in solve(&dh, &target, IkCase::FixedAnkle { ankle: -FRAC_PI_2 }).unwrap() {
                    let [t1, t2, t3, _] = dh.dh_angles(&s.q);
                    let (s1, c1, s2, c2) = (t1.sin(), t1.cos(), t2.sin(), t2.cos());
                    assert!((px * s1 - py * c1 - b).abs() < 1e-12, "UU");
                    assert!(thesis_t1.iter().any(|t| wrap(t - t1).abs() < 1e-9), "θ1 {t1} vs {thesis_t1:?}");
                    let reach = px * c1 + py * s1;
                    let k = px * px + py * py + pz * pz + a2 * a2 - a3 * a3 - a4 * a4 - b * b;
                    assert!((2.0 * a2 * reach * c2 + 2.0 * pz * a2 * s2 - k).abs() < 1e-12, "XX");
                    assert!((reach.abs() - root).abs() < 1e-12, "m = ±2 a2 sqrt(...)");
                    let rhs = px * c1 * c2 + py * s1 * c2 + pz * s2 - a2;
                    assert!((a3 * t3.cos() + a4 * t3.sin() - rhs).abs() < 1e-12, "CCC");
                    printed_ccc_differs |= (a3 * t3.cos() - a4 * t3.sin() - rhs).abs() > 1e-3;
                }
            }
        }
        assert!(printed_ccc_differs);
    }

    #[test]
    fn zero_abduction_every_branch_returns_the_target() {
        let (m, p) = setup();
        let mut rng = StdRng::seed_from_u64(12);
        let mut worst: f64 = 0.0;
        let mut two = 0;
        for leg in Leg::ALL {
            let dh = DhLeg::from_model(&m, leg, p).unwrap();
            for _ in 0..300 {
                let mut q = random_q(&mut rng, &dh);
                q[0] = 0.0;
                let pitch = q[1] + q[2] + q[3];
                let target = urdf_tip(&m, leg, &q);
                let sols = solve(&dh, &target, IkCase::ZeroAbduction { track_pitch: pitch }).unwrap();
                two += (sols.len() == 2) as usize;
                for s in &sols {
                    worst = worst.max((urdf_tip(&m, leg, &s.q) - target).norm());
                    assert_eq!(s.q[0], 0.0);
                    assert!(wrap(s.q[1] + s.q[2] + s.q[3] - pitch).abs() < 1e-12);
                }
                assert!(sols.iter().any(|s| close(&s.q, &q)), "{leg}: {q:?} not among {sols:?}");
            }
        }
        assert!(worst < 1e-9, "FK(IK(p)) off by {worst} m");
        assert!(two > 1100);
    }

    #[test]
    fn track_slope_every_branch_returns_the_target_at_its_slope() {
        // Targets and slopes made by the URDF chain at random poses, "up" a pitched body's
        // world up: every branch reaches the target with the track (the distal link's x) at
        // the slope, and the generating pose is among them.
        let (m, p) = setup();
        let mut rng = StdRng::seed_from_u64(14);
        let mut worst: f64 = 0.0;
        let mut counts = [0usize; MAX_SOLUTIONS + 1];
        for leg in Leg::ALL {
            let dh = DhLeg::from_model(&m, leg, p).unwrap();
            let chain = m.leg(leg).unwrap();
            let mut fk = ChainFk::new(&chain);
            let mut distal_x = |q: &[f64; 4]| {
                let poses = fk.compute(&chain, &Isometry3::identity(), &[q[0], q[1], q[2], q[3], 0.0]).unwrap();
                poses[3].rotation * Vector3::x()
            };
            for _ in 0..300 {
                let q = random_q(&mut rng, &dh);
                let pitch: f64 = rng.random_range(-0.4..0.4);
                let up = Vector3::new(pitch.sin(), 0.0, pitch.cos());
                let rise = -distal_x(&q).dot(&up);
                let target = urdf_tip(&m, leg, &q);
                let sols = solve(&dh, &target, IkCase::TrackSlope { up, rise }).unwrap();
                counts[sols.len()] += 1;
                for s in &sols {
                    worst = worst.max((urdf_tip(&m, leg, &s.q) - target).norm());
                    assert!((distal_x(&s.q).dot(&up) + rise).abs() < 1e-12, "{leg} {}", s.branch);
                }
                assert!(sols.iter().any(|s| close(&s.q, &q)), "{leg}: {q:?} not among {sols:?}");
                let p1 = (dh.mount.inverse() * Point3::from(target)).coords;
                assert!(close(&nearest(&dh, &p1, IkCase::TrackSlope { up, rise }, &q).unwrap(), &q));
            }
        }
        assert!(worst < 1e-9, "FK(IK(p)) off by {worst} m");
        // Generic targets have several branches (abduction roots x track directions x knees).
        assert!(counts[..2].iter().sum::<usize>() == 0 && counts[4..].iter().sum::<usize>() > 600, "{counts:?}");
    }

    #[test]
    fn home_pose_tip_is_solved_by_both_cases() {
        // The home pose has abduction 0 and ankle −π/2: both cases must find it.
        let (m, p) = setup();
        let robot = crate::params::load_default("robot.yaml", "/cricket").unwrap();
        let pitch = robot.double("robot.ik_level_track_pitch_rad").unwrap();
        let ankle = robot.double("robot.ik_fixed_ankle_rad").unwrap();
        let home = [0.0, -std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_4, -FRAC_PI_2];
        for leg in Leg::ALL {
            let dh = DhLeg::from_model(&m, leg, p).unwrap();
            let target = urdf_tip(&m, leg, &home);
            for case in [IkCase::FixedAnkle { ankle }, IkCase::ZeroAbduction { track_pitch: pitch }] {
                let sols = solve(&dh, &target, case).unwrap();
                assert!(close(&choose(&sols, &home).unwrap().q, &home), "{leg} {case:?}");
            }
        }
    }

    #[test]
    fn unreachable_singular_and_limit_breaking_targets_are_errors() {
        let (m, p) = setup();
        let dh = DhLeg::from_model(&m, Leg::FL, p).unwrap();
        let shoulder = dh.mount.translation.vector;
        let fixed = IkCase::FixedAnkle { ankle: -FRAC_PI_2 };
        let far = shoulder + Vector3::new(0.0, 0.3, -2.0);
        assert!(matches!(solve(&dh, &far, fixed), Err(KinematicsError::Unreachable(_))));
        let level = IkCase::TrackSlope { up: Vector3::z(), rise: 0.0 };
        assert!(matches!(solve(&dh, &far, level), Err(KinematicsError::Unreachable(_))));
        // Steeper than vertical: no track direction has it.
        let e = solve(&dh, &urdf_tip(&m, Leg::FL, &[0.0, -0.7, 0.7, -FRAC_PI_2]), IkCase::TrackSlope { up: Vector3::z(), rise: 1.2 })
            .unwrap_err();
        assert!(e.to_string().contains("no track direction"), "{e}");
        // On the abduction axis: closer than the lateral offset b2 + b3 + b4.
        let on_axis = shoulder + Vector3::new(0.05, 0.0, 0.0);
        let e = solve(&dh, &on_axis, fixed).unwrap_err();
        assert!(matches!(e, KinematicsError::Unreachable(_)) && e.to_string().contains("lateral offset"), "{e}");
        let e = solve(&dh, &Vector3::new(f64::NAN, 0.0, 0.0), fixed).unwrap_err();
        assert!(matches!(e, KinematicsError::NonFiniteTarget(_)));
        // θ1 = 0 keeps the tip in one plane.
        let home = [0.0, -0.7, 0.7, -FRAC_PI_2];
        let off = urdf_tip(&m, Leg::FL, &home) + Vector3::new(0.0, 0.01, 0.0);
        let e = solve(&dh, &off, IkCase::ZeroAbduction { track_pitch: -FRAC_PI_2 }).unwrap_err();
        assert!(e.to_string().contains("abduction 0"), "{e}");
        // A reachable point that every branch reaches only beyond the limits: the tip straight
        // above the shoulder at full stretch needs flexion −π (limit −3π/4) or abduction ±π.
        let q = [0.0, -PI, 0.0, -FRAC_PI_2];
        let t = {
            let th = dh.dh_angles(&q);
            let tip = crate::kinematics::dh::dh_chain_fk(&p, &th);
            (dh.mount * nalgebra::Point3::new(tip[(0, 3)], tip[(1, 3)], tip[(2, 3)])).coords
        };
        let sols = solve(&dh, &t, fixed).unwrap();
        assert!(!sols.is_empty() && sols.iter().all(|s| !s.within_limits), "{sols:?}");
        assert!(matches!(choose(&sols, &q), Err(KinematicsError::OutsideLimits(_))));
    }
}
