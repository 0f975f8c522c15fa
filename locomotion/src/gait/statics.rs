//! Static joint torques of a stance: can the leg motors hold it?
//!
//! Quasi-static, gravity only (no velocities, no accelerations: the static gaits of thesis
//! chapter 8 move slowly and every planned state is meant to be held).
//!
//! 1. Ground reaction forces. The standing legs touch the terrain at the contact points of
//!    [`GaitRobot::contacts`] (a standing track's end rollers that rest on the terrain, the
//!    same points the stability margin S_SM uses). Each carries a force F_k [N] (world x, y,
//!    z; the ground can push, f_z ≥ 0, and hold by friction); the robot of mass m [kg] with
//!    its centre of mass c [m] is in equilibrium when
//!
//!    Σ F_k = (0, 0, m g),   Σ (p_k − c) × F_k = 0                        (A f = b, 6 × 3n)
//!
//!    Three contacts or more: statically indeterminate (the more so as a track on both
//!    rollers counts twice), and the vertical-only split of the support (3 contacts: the
//!    lever rule) is not what the legs feel: with the legs held by position-controlled
//!    joints of equal stiffness k and rigid links, the forces that arise are those of least
//!    complementary energy Σ τ_j² / 2k among the statically admissible ones (Menabrea /
//!    Castigliano), τ = τ₀ + G f the joint torques (τ₀: the links' weights; G: each contact
//!    force component's torques, step 2). So: f = argmin |τ₀ + G f|² subject to A f = b and
//!    f_z ≥ 0 ([`distribute`]; a contact that would pull is dropped). This also the
//!    least-squares smallest torques the motors can get away with if they all stiffen
//!    alike. Friction is not bounded here (the sim's μ = 0.87 is not checked; the energy
//!    prediction bounds each belt's pull by it afterwards, `gait/predict.rs`) and the belt
//!    resting on a step edge is not a contact here (the end rollers only, as for S_SM).
//!    With G = I, τ₀ = 0 the rule is the minimum-norm split ([`min_norm_forces`], tested
//!    against the equal split and the lever rule).
//!
//! 2. Joint torques. The torque τ_j [N m] motor j of a leg must give to hold its distal
//!    part still balances the moments about its axis a_j (unit, world) through its origin
//!    o_j [m] of every external force on the links beyond it: the contact forces F_k =
//!    (0, 0, f_k) at the leg's contact points p_k (on the track, beyond every joint) and the
//!    weights −m_i g ẑ of the links i ≥ j at their centres of mass c_i:
//!
//!    τ_j = − a_j · [ Σ_k (p_k − o_j) × F_k + Σ_{i ≥ j} (c_i − o_j) × (−m_i g ẑ) ]
//!
//!    which is τ = −Jᵀ F for the contacts (J's column j at p is a_j × (p − o_j)) plus the
//!    gravity term of the inverse dynamics at zero velocity and acceleration. A swinging leg
//!    carries only its links' weights.
//!
//! 3. Utilisation |τ_j| / τ_max with τ_max = n K_t I_max the leg motor's joint torque at its
//!    current limit ([`MotorParams::torque_limit`], eq. 4.5, `params/motors.yaml` via
//!    [`GaitRobot::leg_motor`]), gravity the robot's (`params/sim.yaml`). The planner
//!    records the utilisation of every segment but does not refuse on it: the model misses
//!    the load a level track's belt puts on the step edge, and it asked more than the limit
//!    of a plan the sim walked within it (docs/gait-tuning.md, "Static torques").

use nalgebra::{DMatrix, DVector, Point3, Vector3};

use super::leg::LegFrames;
use super::plan::Plan;
use super::robot::{BodyPose, GaitRobot};
use super::terrain::Step;

/// Why a stance's static load cannot be computed or held.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StaticsError {
    #[error("the {n} support contacts do not hold the robot statically (fewer than 3, or all on one line)")]
    Degenerate { n: usize },
    #[error("{0} is not finite")]
    NotFinite(&'static str),
}

/// Contact forces [N] (world x, y, z per contact) holding weight `weight_n` [N] acting
/// downwards through `com` [m], at contacts `points` [m], that minimise |τ₀ + G f|²
/// (`g`: m × 3n, columns contact by contact x, y, z; `tau0`: m) with every vertical
/// component f_z ≥ 0 (module doc, step 1). G = I, τ₀ = 0: the minimum-norm split.
///
/// The equality-constrained least squares is solved through its KKT system, its
/// minimum-norm solution ([`MinNormSolver`]: the internal force between a track's two
/// rollers, which no joint feels, comes out zero); a
/// contact whose vertical force comes out negative (pull) is dropped, the most negative
/// first, and the rest solved again (active set without re-entry).
pub fn distribute(
    points: &[[f64; 3]],
    com: [f64; 3],
    weight_n: f64,
    g: &DMatrix<f64>,
    tau0: &DVector<f64>,
) -> Result<Vec<[f64; 3]>, StaticsError> {
    distribute_cached(points, com, weight_n, g, tau0, &mut StaticsCache::default())
}

/// What successive solves on one stance share ([`distribute_cached`]). While only a swinging
/// leg moves, the contacts and G stay the same to the bit and only the centre of mass and
/// the swinging leg's own τ₀ change (its G rows are zero), so each active set's KKT system
/// is decomposed once. Any other stance clears it.
#[derive(Debug, Clone, Default)]
pub struct StaticsCache {
    /// The contacts and G the systems are of.
    key: Vec<f64>,
    /// Per active set tried: its KKT matrix and solver.
    systems: Vec<(Vec<usize>, DMatrix<f64>, MinNormSolver)>,
}

/// [`distribute`] reusing what `cache` holds of the same stance. The moment balance is
/// taken about the contacts' mean o, Σ (p − o) × F = (c − o) × (0, 0, W), so the KKT
/// matrix does not depend on the centre of mass c (the same admissible forces as about c,
/// so the same minimum-norm solution).
pub fn distribute_cached(
    points: &[[f64; 3]],
    com: [f64; 3],
    weight_n: f64,
    g: &DMatrix<f64>,
    tau0: &DVector<f64>,
    cache: &mut StaticsCache,
) -> Result<Vec<[f64; 3]>, StaticsError> {
    if !(weight_n.is_finite() && com.iter().all(|v| v.is_finite())) {
        return Err(StaticsError::NotFinite("the weight or the centre of mass"));
    }
    if points.iter().flatten().any(|v| !v.is_finite()) || g.iter().chain(tau0.iter()).any(|v| !v.is_finite()) {
        return Err(StaticsError::NotFinite("a contact point or lever arm"));
    }
    let n = points.len();
    if n == 0 {
        return Err(StaticsError::Degenerate { n });
    }
    let same = cache.key.len() == 3 * n + g.len()
        && cache.key.iter().zip(points.iter().flatten().chain(g.iter())).all(|(a, b)| a.to_bits() == b.to_bits());
    if !same {
        cache.key = points.iter().flatten().chain(g.iter()).copied().collect();
        cache.systems.clear();
    }
    let o: Vector3<f64> = points.iter().map(|p| Vector3::new(p[0], p[1], p[2])).sum::<Vector3<f64>>() / n as f64;
    let arm = Vector3::new(com[0], com[1], com[2]) - o;
    let moment = arm.cross(&Vector3::new(0.0, 0.0, weight_n));
    let mut active: Vec<usize> = (0..n).collect();
    let tol = 1e-9 * weight_n.abs().max(1.0);
    loop {
        let m = active.len();
        if m < 3 {
            return Err(StaticsError::Degenerate { n });
        }
        let u = 3 * m;
        // KKT: [GᵀG Aᵀ; A 0] [f; λ] = [−Gᵀ τ₀; b]; A: Σ F = (0, 0, W), Σ (p − o) × F = (c − o) × W ẑ.
        let ga = DMatrix::from_fn(g.nrows(), u, |r, c| g[(r, 3 * active[c / 3] + c % 3)]);
        let gtt = ga.transpose() * tau0;
        let k = match cache.systems.iter().position(|(a, _, _)| *a == active) {
            Some(k) => k,
            None => {
                let mut kkt = DMatrix::zeros(u + 6, u + 6);
                kkt.view_mut((0, 0), (u, u)).copy_from(&(ga.transpose() * &ga));
                for (c, &k) in active.iter().enumerate() {
                    let r = Vector3::new(points[k][0], points[k][1], points[k][2]) - o;
                    for d in 0..3 {
                        let mut e = Vector3::zeros();
                        e[d] = 1.0;
                        let mom = r.cross(&e);
                        let col = [e.x, e.y, e.z, mom.x, mom.y, mom.z];
                        for (row, v) in col.iter().enumerate() {
                            kkt[(u + row, 3 * c + d)] = *v;
                            kkt[(3 * c + d, u + row)] = *v;
                        }
                    }
                }
                let scale = kkt.amax().max(1.0);
                let solver = MinNormSolver::new(&kkt, 1e-12 * scale).ok_or(StaticsError::Degenerate { n })?;
                cache.systems.push((active.clone(), kkt, solver));
                cache.systems.len() - 1
            }
        };
        let (_, kkt, solver) = &cache.systems[k];
        let mut rhs = DVector::zeros(u + 6);
        rhs.rows_mut(0, u).copy_from(&(-gtt));
        rhs[u + 2] = weight_n;
        rhs.rows_mut(u + 3, 3).copy_from(&moment);
        let x = solver.solve(&rhs);
        // Equilibrium must hold (collinear contacts leave A rank-deficient).
        let resid = (kkt.rows(u, 6) * &x - rhs.rows(u, 6)).amax();
        if !(resid <= tol) {
            return Err(StaticsError::Degenerate { n });
        }
        let (worst, fmin) = (0..m).map(|c| (c, x[3 * c + 2])).min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        if fmin >= -tol {
            let mut f = vec![[0.0; 3]; n];
            for (c, &k) in active.iter().enumerate() {
                f[k] = [x[3 * c], x[3 * c + 1], x[3 * c + 2].max(0.0)];
            }
            return Ok(f);
        }
        active.remove(worst);
    }
}

/// The minimum-norm solutions K⁺ r of a symmetric system K x = r, eigenvalues of magnitude at
/// most `eps` taken as zero: the pseudo-inverse an SVD gives (a symmetric matrix's singular
/// values are its eigenvalues' magnitudes), from the cheaper symmetric eigen decomposition,
/// kept for every right-hand side.
#[derive(Debug, Clone)]
pub struct MinNormSolver {
    vectors: DMatrix<f64>,
    /// 1/λ, or 0 where |λ| ≤ eps.
    inverse_values: DVector<f64>,
}

impl MinNormSolver {
    /// None if the decomposition does not converge (with no iteration cap nalgebra iterates
    /// until it does, so that is a guard, not a path seen).
    pub fn new(k: &DMatrix<f64>, eps: f64) -> Option<Self> {
        let e = nalgebra::SymmetricEigen::try_new(k.clone(), f64::EPSILON, 0)?;
        let inverse_values = e.eigenvalues.map(|l| if l.abs() > eps { 1.0 / l } else { 0.0 });
        Some(MinNormSolver { vectors: e.eigenvectors, inverse_values })
    }

    pub fn solve(&self, r: &DVector<f64>) -> DVector<f64> {
        let c = self.vectors.tr_mul(r).component_mul(&self.inverse_values);
        &self.vectors * c
    }
}

/// The minimum-norm split ([`distribute`] with G = I, τ₀ = 0).
pub fn min_norm_forces(points: &[[f64; 3]], com: [f64; 3], weight_n: f64) -> Result<Vec<[f64; 3]>, StaticsError> {
    let n = 3 * points.len();
    distribute(points, com, weight_n, &DMatrix::identity(n, n), &DVector::zeros(n))
}

/// One standing contact and the vertical force it carries.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactForce {
    /// Leg index ([`crate::model::Leg::ALL`] order).
    pub leg: usize,
    /// Contact point in the world [m].
    pub point: Point3<f64>,
    /// Ground reaction in the world [N]; its z component ≥ 0 (pushing up).
    pub force: Vector3<f64>,
}

/// The static load of a state: contact forces and every joint's holding torque.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticLoad {
    pub contacts: Vec<ContactForce>,
    /// τ [N m] of abduction, flexion, knee, ankle of FL, FR, RL, RR.
    pub torques: [[f64; 4]; 4],
}

/// Static load of the robot at body pose `body` with leg frames `frames`, legs `stance`
/// standing on `step`, gravity `g` [m/s^2] along world −z.
pub fn static_load(
    robot: &GaitRobot,
    body: &BodyPose,
    frames: &[LegFrames; 4],
    stance: &[bool; 4],
    step: &Step,
    g: f64,
) -> Result<StaticLoad, StaticsError> {
    static_load_cached(robot, body, frames, stance, step, g, &mut StaticsCache::default())
}

/// [`static_load`] reusing `cache` across states of one stance (a swing; [`StaticsCache`]).
pub fn static_load_cached(
    robot: &GaitRobot,
    body: &BodyPose,
    frames: &[LegFrames; 4],
    stance: &[bool; 4],
    step: &Step,
    g: f64,
    cache: &mut StaticsCache,
) -> Result<StaticLoad, StaticsError> {
    let found = robot.contacts(body, frames, stance, step);
    let com = robot.center_of_mass(body, frames);
    let pts: Vec<[f64; 3]> = found.iter().map(|(_, p)| [p.x, p.y, p.z]).collect();
    // τ₀: the links' weights alone; column k of G: the torques of a unit force at contact k.
    let axes = joint_axes(robot, body, frames);
    let tau0 = torques_about(robot, body, frames, &axes, &[], g);
    let tau0 = DVector::from_iterator(16, tau0.iter().flatten().copied());
    // A unit force e_d at p on leg i gives τ_j = −a_j · ((p − o_j) × e_d) on that leg's
    // joints only (step 2 with no weights): G's column, component d of −a_j × (p − o_j).
    let mut gm = DMatrix::zeros(16, 3 * found.len());
    for (k, &(leg, point)) in found.iter().enumerate() {
        for (j, (o, a)) in axes[leg].iter().enumerate() {
            let col = (point - o).cross(a);
            for d in 0..3 {
                gm[(4 * leg + j, 3 * k + d)] = col[d];
            }
        }
    }
    let f = distribute_cached(&pts, [com.x, com.y, com.z], robot.total_mass() * g, &gm, &tau0, cache)?;
    let contacts: Vec<ContactForce> =
        found.iter().zip(&f).map(|(&(leg, point), f)| ContactForce { leg, point, force: Vector3::new(f[0], f[1], f[2]) }).collect();
    let torques = torques_about(robot, body, frames, &axes, &contacts, g);
    Ok(StaticLoad { contacts, torques })
}

/// Joint torques [N m] holding every leg against its contact forces and link weights
/// (module doc, step 2).
pub fn leg_torques(robot: &GaitRobot, body: &BodyPose, frames: &[LegFrames; 4], contacts: &[ContactForce], g: f64) -> [[f64; 4]; 4] {
    torques_about(robot, body, frames, &joint_axes(robot, body, frames), contacts, g)
}

/// [`leg_torques`] about the joint axes `axes` of [`joint_axes`].
fn torques_about(
    robot: &GaitRobot,
    body: &BodyPose,
    frames: &[LegFrames; 4],
    axes: &JointAxes,
    contacts: &[ContactForce],
    g: f64,
) -> [[f64; 4]; 4] {
    let t = body.isometry();
    let down = Vector3::new(0.0, 0.0, -g);
    let mut out = [[0.0; 4]; 4];
    for (i, leg) in robot.legs.iter().enumerate() {
        let links = &leg.chain().links;
        for j in 0..4 {
            let (o, a) = axes[i][j];
            let mut moment = Vector3::zeros();
            for c in contacts.iter().filter(|c| c.leg == i) {
                moment += (c.point - o).cross(&c.force);
            }
            for (k, link) in links.iter().enumerate().skip(j) {
                let ck = t * frames[i].links[k] * Point3::from(link.com);
                moment += (ck - o).cross(&(link.mass * down));
            }
            out[i][j] = -a.dot(&moment);
        }
    }
    out
}

/// Origin o_j [m] and unit axis a_j (world) of every leg joint, FL, FR, RL, RR.
type JointAxes = [[(Point3<f64>, Vector3<f64>); 4]; 4];

fn joint_axes(robot: &GaitRobot, body: &BodyPose, frames: &[LegFrames; 4]) -> JointAxes {
    let t = body.isometry();
    std::array::from_fn(|i| {
        let links = &robot.legs[i].chain().links;
        std::array::from_fn(|j| {
            let frame = t * frames[i].links[j];
            (frame * Point3::origin(), frame.rotation * links[j].axis.into_inner())
        })
    })
}

/// Largest |τ_j| / τ_max of a state over every joint of the four legs [-]: the static load
/// ([`static_load`], under the robot's gravity) against the leg motor's torque at its
/// current limit.
pub fn utilisation(
    robot: &GaitRobot,
    body: &BodyPose,
    frames: &[LegFrames; 4],
    stance: &[bool; 4],
    step: &Step,
) -> Result<f64, StaticsError> {
    let load = static_load(robot, body, frames, stance, step, robot.gravity_m_s2)?;
    let limit = robot.leg_motor.torque_limit();
    let mut worst: f64 = 0.0;
    for v in load.torques.iter().flatten() {
        if !v.is_finite() {
            return Err(StaticsError::NotFinite("a joint torque"));
        }
        worst = worst.max(v.abs() / limit);
    }
    Ok(worst)
}

/// Largest [`utilisation`] of each thesis phase of `plan`, in plan order, sampled every
/// `dt_s` [s] (a diagnostic: the planner does not refuse on it). States whose load cannot be
/// computed (fewer than three contacts) are skipped.
pub fn utilisation_by_phase(robot: &GaitRobot, plan: &Plan, dt_s: f64) -> Result<Vec<(&'static str, f64)>, super::GaitError> {
    let mut out: Vec<(&'static str, f64)> = Vec::new();
    let n = (plan.duration_s / dt_s).ceil() as usize;
    for k in 0..=n {
        let s = plan.sample(robot, (k as f64 * dt_s).min(plan.duration_s))?;
        let Ok(u) = utilisation(robot, &s.body, &robot.frames(&s.q), &s.stance, &plan.step) else { continue };
        match out.iter_mut().find(|(ph, _)| *ph == s.phase) {
            Some((_, m)) => *m = m.max(u),
            None => out.push((s.phase, u)),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_four_contacts_share_the_weight_equally() {
        let f = min_norm_forces(&[[0.5, 0.3, 0.0], [0.5, -0.3, 0.0], [-0.5, 0.3, 0.0], [-0.5, -0.3, 0.0]], [0.0, 0.0, 0.0], 400.0).unwrap();
        for v in &f {
            assert!((v[2] - 100.0).abs() < 1e-9 && v[0].abs() < 1e-9 && v[1].abs() < 1e-9, "{f:?}");
        }
    }

    #[test]
    fn three_contacts_give_the_lever_rule() {
        // Contacts (0,0), (1,0), (0,1); the weight at (0.2, 0.3): f1 = W x, f2 = W y,
        // f0 = W (1 − x − y) (barycentric coordinates).
        // Centre of mass in the contacts' plane: the horizontal forces are not needed and the
        // minimum-norm split has none.
        let f = min_norm_forces(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [0.2, 0.3, 0.0], 10.0).unwrap();
        assert!((f[0][2] - 5.0).abs() < 1e-9 && (f[1][2] - 2.0).abs() < 1e-9 && (f[2][2] - 3.0).abs() < 1e-9, "{f:?}");
    }

    #[test]
    fn the_eigen_solve_is_the_svds_pseudo_inverse() {
        // Second method: nalgebra's SVD solve. A singular symmetric KKT-like system (rank 4
        // of 6) with a consistent right-hand side.
        let b = DMatrix::from_fn(6, 4, |r, c| ((r * 7 + c * 3) % 5) as f64 - 2.0 + 0.1 * r as f64);
        let k = &b * b.transpose();
        let rhs = &b * DVector::from_vec(vec![1.0, -2.0, 0.5, 3.0]);
        let x = MinNormSolver::new(&k, 1e-10).unwrap().solve(&rhs);
        let y = k.clone().svd(true, true).solve(&rhs, 1e-10).unwrap();
        assert!((&x - &y).amax() < 1e-9 * y.amax(), "{x} vs {y}");
        assert!((&k * &x - &rhs).amax() < 1e-9 * rhs.amax());
    }

    #[test]
    fn a_cache_shared_over_a_swing_and_other_stances_gives_the_fresh_solves_forces() {
        // Second method: each state solved on its own. One cache is passed through a swing's
        // samples (its stance unchanged: the systems are reused) with a body move's samples
        // in between (other stances: the cache must be cleared, not misapplied).
        let (robot, _, plan) = crate::gait::ht_plan();
        let swing = plan.segments.iter().find(|s| s.is_swing() && s.phase == "2a").unwrap();
        let body = plan.segments.iter().find(|s| !s.is_swing() && s.phase == "2a").unwrap();
        let mut cache = StaticsCache::default();
        let mut reused = 0;
        for k in 0..12 {
            let seg = if k % 4 == 3 { body } else { swing };
            let t = seg.start_s + seg.duration_s * (k as f64 + 0.5) / 12.0;
            let s = plan.sample(&robot, t).unwrap();
            let frames = robot.frames(&s.q);
            let fresh = static_load(&robot, &s.body, &frames, &s.stance, &plan.step, 9.81).unwrap();
            let before = cache.systems.len();
            let cached = static_load_cached(&robot, &s.body, &frames, &s.stance, &plan.step, 9.81, &mut cache).unwrap();
            if k % 4 != 0 && k % 4 != 3 && cache.systems.len() == before {
                reused += 1;
            }
            for (a, b) in fresh.contacts.iter().zip(&cached.contacts) {
                assert!((a.force - b.force).norm() < 1e-9 * (1.0 + a.force.norm()), "t {t}: {} vs {}", a.force, b.force);
            }
            assert_eq!(fresh.contacts.len(), cached.contacts.len());
        }
        assert!(reused >= 4, "the swing's systems were reused {reused} times");
    }

    #[test]
    fn collinear_contacts_are_refused() {
        // Centre of mass off the contacts' line: no equilibrium.
        let e = min_norm_forces(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]], [0.5, 0.1, 0.2], 10.0).unwrap_err();
        assert_eq!(e, StaticsError::Degenerate { n: 3 });
        assert!(min_norm_forces(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], [0.5, 0.0, 0.0], 10.0).is_err());
        assert!(min_norm_forces(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, f64::NAN, 0.0]], [0.5, 0.0, 0.0], 10.0).is_err());
    }

    fn robot() -> GaitRobot {
        GaitRobot::load_default().unwrap()
    }

    /// Forces sum to m g and balance the moments about the centre of mass, for the home
    /// stance (eight contacts) and a three-leg stance.
    #[test]
    fn forces_balance_the_weight_in_real_stances() {
        let r = robot();
        let g = 9.81;
        let step = Step::new(0.1, 100.0).unwrap();
        let s = r.home_state(0.0);
        for stance in [[true; 4], [true, true, true, false]] {
            let frames = r.frames(&s.q);
            let load = static_load(&r, &s.body, &frames, &stance, &step, g).unwrap();
            let c = r.center_of_mass(&s.body, &frames);
            let sum: Vector3<f64> = load.contacts.iter().map(|c| c.force).sum();
            let w = r.total_mass() * g;
            assert!((sum - Vector3::new(0.0, 0.0, w)).norm() < 1e-9 * w, "sum {sum}");
            let m: Vector3<f64> = load.contacts.iter().map(|k| (k.point - c).cross(&k.force)).sum();
            assert!(m.norm() < 1e-9 * w, "moment {m}");
            assert!(load.contacts.iter().all(|k| k.force.z >= 0.0));
            assert!(load.contacts.iter().all(|k| stance[k.leg]));
        }
    }

    /// Second method: virtual work. With V(q) the links' potential energy and F the contact
    /// force at p(q), the holding torque is τ = ∂V/∂q − Jᵀ F, J = ∂p/∂q by central
    /// differences of the leg's forward kinematics.
    #[test]
    fn torques_match_virtual_work() {
        let r = robot();
        let g = 9.81;
        let mut s = r.home_state(0.0);
        s.q[0] = [0.2, -0.5, 1.0, -1.2];
        s.body.pitch = 0.1;
        let leg = 0;
        let t = s.body.isometry();
        let w = &r.legs[leg];
        let f = 57.0;
        let p_of = |q: &[f64; 4]| t * w.frames(q).tip;
        let v_of = |q: &[f64; 4]| {
            let fr = w.frames(q);
            w.chain().links.iter().enumerate().map(|(k, l)| l.mass * g * (t * fr.links[k] * Point3::from(l.com)).z).sum::<f64>()
        };
        let frames = r.frames(&s.q);
        let force = Vector3::new(11.0, -7.0, f);
        let contacts = [ContactForce { leg, point: p_of(&s.q[leg]), force }];
        let tau = leg_torques(&r, &s.body, &frames, &contacts, g)[leg];
        let h = 1e-6;
        for j in 0..4 {
            let (mut qp, mut qm) = (s.q[leg], s.q[leg]);
            qp[j] += h;
            qm[j] -= h;
            let dv = (v_of(&qp) - v_of(&qm)) / (2.0 * h);
            let dp = (p_of(&qp) - p_of(&qm)) / (2.0 * h);
            let expected = dv - dp.dot(&force);
            assert!((tau[j] - expected).abs() < 1e-6, "joint {j}: {} vs {expected}", tau[j]);
        }
    }

    /// Closed form of a planar leg: abduction 0, body level, the flexion, knee and ankle axes
    /// horizontal and parallel. A vertical force f at the tip and no weights: the knee holds
    /// f times the horizontal distance from the knee axis to the tip, the ankle f times the
    /// track's horizontal length.
    #[test]
    fn planar_leg_knee_torque_is_force_times_lever_arm() {
        let r = robot();
        let s = r.home_state(0.0);
        let frames = r.frames(&s.q);
        let t = s.body.isometry();
        let leg = 0;
        let tip = t * frames[leg].tip;
        let contacts = [ContactForce { leg, point: tip, force: Vector3::new(0.0, 0.0, 80.0) }];
        let tau = leg_torques(&r, &s.body, &frames, &contacts, 0.0)[leg];
        let knee = t * frames[leg].knee();
        let ankle = t * (frames[leg].links[3] * Point3::origin());
        assert!((tau[2].abs() - 80.0 * (tip.x - knee.x).abs()).abs() < 1e-9, "knee {} vs {}", tau[2], 80.0 * (tip.x - knee.x).abs());
        assert!((tau[3].abs() - 80.0 * (tip.x - ankle.x).abs()).abs() < 1e-9);
        // The abduction axis (body x) passes at the tip's lateral offset: f times that.
        let shoulder = t * (frames[leg].links[0] * Point3::origin());
        assert!((tau[0].abs() - 80.0 * (tip.y - shoulder.y).abs()).abs() < 1e-9);
    }

    #[test]
    fn utilisation_is_the_worst_joint_over_the_motor_limit_and_linear_in_gravity() {
        let r = robot();
        let step = Step::new(0.1, 100.0).unwrap();
        let s = r.home_state(0.0);
        let frames = r.frames(&s.q);
        let u = utilisation(&r, &s.body, &frames, &s.stance, &step).unwrap();
        let load = static_load(&r, &s.body, &frames, &s.stance, &step, r.gravity_m_s2).unwrap();
        let worst = load.torques.iter().flatten().fold(0.0f64, |m, t| m.max(t.abs()));
        assert!(u > 0.0 && (u - worst / r.leg_motor.torque_limit()).abs() < 1e-12, "{u} vs {worst}");
        // Contact forces and link weights both scale with g, so every torque does.
        let mut heavy = r.clone();
        heavy.gravity_m_s2 *= 2.0;
        let u2 = utilisation(&heavy, &s.body, &frames, &s.stance, &step).unwrap();
        assert!((u2 - 2.0 * u).abs() < 1e-9 * u, "{u2} vs 2 x {u}");
    }
}
