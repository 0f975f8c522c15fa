//! Test helpers for the dynamics checks: random chains (fixed seeds) and kinematics
//! computed independently of the DeNOC code (nalgebra isometries, finite differences).
#![allow(dead_code)]
use locomotion::model::{ChainLink, JointKind, SerialChain};
use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

pub fn unit(rng: &mut StdRng) -> Unit<Vector3<f64>> {
    loop {
        let v = Vector3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        if v.norm() > 0.1 && v.norm() < 1.0 {
            return Unit::new_normalize(v);
        }
    }
}

pub fn rotation(rng: &mut StdRng) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&unit(rng), rng.random_range(-3.1..3.1))
}

/// A random link: a uniform box of random size (a valid inertia tensor by construction)
/// in a random orientation, its centre somewhere near the joint.
pub fn random_link(rng: &mut StdRng, i: usize) -> ChainLink {
    let mass = rng.random_range(0.2..3.0);
    let (x, y, z) = (rng.random_range(0.02..0.4), rng.random_range(0.02..0.4), rng.random_range(0.02..0.4));
    let principal = Matrix3::from_diagonal(&Vector3::new(y * y + z * z, x * x + z * z, x * x + y * y)) * (mass / 12.0);
    let r = rotation(rng).to_rotation_matrix().into_inner();
    let t = Vector3::new(rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3));
    ChainLink {
        joint_name: format!("j{i}"),
        link_name: format!("l{i}"),
        kind: JointKind::Continuous,
        origin: Isometry3::from_parts(Translation3::from(t), rotation(rng)),
        axis: unit(rng),
        mass,
        com: Vector3::new(rng.random_range(-0.2..0.2), rng.random_range(-0.2..0.2), rng.random_range(-0.2..0.2)),
        inertia: r * principal * r.transpose(),
    }
}

pub fn random_chain(rng: &mut StdRng, n: usize) -> SerialChain {
    SerialChain { base_link: "base".into(), links: (0..n).map(|i| random_link(rng, i)).collect() }
}

pub fn random_vec(rng: &mut StdRng, n: usize, span: f64) -> Vec<f64> {
    (0..n).map(|_| rng.random_range(-span..span)).collect()
}

/// Link frames in the base frame: T_i = T_{i−1} · origin_i · Rot(axis_i, q_i).
pub fn link_poses(chain: &SerialChain, q: &[f64]) -> Vec<Isometry3<f64>> {
    let mut t = Isometry3::identity();
    chain
        .links
        .iter()
        .zip(q)
        .map(|(l, &qi)| {
            t = t * l.origin * UnitQuaternion::from_axis_angle(&l.axis, qi);
            t
        })
        .collect()
}

/// Angular and mass-centre velocity of every link from the joint axes and origins of
/// [`link_poses`] (v_C = Σ_j e_j × (C − O_j) q̇_j, ω = Σ_j e_j q̇_j).
pub fn link_velocities(chain: &SerialChain, q: &[f64], qd: &[f64]) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    let poses = link_poses(chain, q);
    let axes: Vec<Vector3<f64>> = poses.iter().zip(&chain.links).map(|(p, l)| p.rotation * l.axis.into_inner()).collect();
    (0..chain.dof())
        .map(|i| {
            let c = poses[i] * nalgebra::Point3::from(chain.links[i].com);
            let mut w = Vector3::zeros();
            let mut v = Vector3::zeros();
            for j in 0..=i {
                let o = poses[j].translation.vector;
                w += axes[j] * qd[j];
                v += axes[j].cross(&(c.coords - o)) * qd[j];
            }
            (w, v)
        })
        .collect()
}

/// Kinetic plus potential energy [J] (potential −m g·C, zero at the base origin).
pub fn energy(chain: &SerialChain, q: &[f64], qd: &[f64], gravity: &Vector3<f64>) -> f64 {
    let poses = link_poses(chain, q);
    let vel = link_velocities(chain, q, qd);
    let mut e = 0.0;
    for (i, l) in chain.links.iter().enumerate() {
        let r = poses[i].rotation.to_rotation_matrix().into_inner();
        let inertia = r * l.inertia * r.transpose();
        let (w, v) = vel[i];
        let c = poses[i] * nalgebra::Point3::from(l.com);
        e += 0.5 * (l.mass * v.norm_squared() + w.dot(&(inertia * w))) - l.mass * gravity.dot(&c.coords);
    }
    e
}

/// Jacobians of a point fixed in the last link (given in that link's frame): linear part
/// by central differences of [`link_poses`], angular part from the joint axes.
pub fn tip_jacobian(chain: &SerialChain, q: &[f64], point: &Vector3<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = chain.dof();
    let at = |q: &[f64]| (link_poses(chain, q)[n - 1] * nalgebra::Point3::from(*point)).coords;
    let step = 1e-6;
    let mut jv = DMatrix::zeros(3, n);
    let mut jw = DMatrix::zeros(3, n);
    let poses = link_poses(chain, q);
    for j in 0..n {
        let mut qp = q.to_vec();
        let mut qm = q.to_vec();
        qp[j] += step;
        qm[j] -= step;
        let d = (at(&qp) - at(&qm)) / (2.0 * step);
        jv.set_column(j, &d);
        jw.set_column(j, &(poses[j].rotation * chain.links[j].axis.into_inner()));
    }
    (jv, jw)
}

pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

pub fn dvec(v: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(v)
}
