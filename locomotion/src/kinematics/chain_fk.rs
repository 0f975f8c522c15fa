//! Forward kinematics along a [`SerialChain`]: the pose of every link frame, by the URDF
//! convention (link i = link i−1 · origin_i · Rot(axis_i, q_i)).
//!
//! It is the second, independent route to the leg tip next to the D-H product of
//! [`super::dh`]: it reads only the URDF's joint origins and axes.

use nalgebra::{Isometry3, UnitQuaternion};

use super::KinematicsError;
use crate::model::SerialChain;

/// Preallocated poses of one chain: [`ChainFk::compute`] does not allocate.
#[derive(Debug, Clone)]
pub struct ChainFk {
    poses: Vec<Isometry3<f64>>,
}

impl ChainFk {
    /// A workspace for chains with `chain.dof()` joints.
    pub fn new(chain: &SerialChain) -> Self {
        ChainFk { poses: vec![Isometry3::identity(); chain.dof()] }
    }

    /// Poses of the chain's links in the frame where the base sits at `base_pose`, for joint
    /// values `q` [rad] in chain order: `poses()[i]` is the frame of `chain.links[i]` [m, rad].
    pub fn compute(&mut self, chain: &SerialChain, base_pose: &Isometry3<f64>, q: &[f64]) -> Result<&[Isometry3<f64>], KinematicsError> {
        if q.len() != chain.dof() {
            return Err(KinematicsError::WrongLength { given: q.len(), expected: chain.dof() });
        }
        if self.poses.len() != chain.dof() {
            // A workspace made for another chain; resizing keeps it correct (it allocates once).
            self.poses.resize(chain.dof(), Isometry3::identity());
        }
        let mut t = *base_pose;
        for (i, (link, &qi)) in chain.links.iter().zip(q).enumerate() {
            if !qi.is_finite() {
                return Err(KinematicsError::NotFinite { joint: link.joint_name.clone(), value: qi });
            }
            t = t * link.origin * UnitQuaternion::from_axis_angle(&link.axis, qi);
            self.poses[i] = t;
        }
        Ok(&self.poses)
    }

    /// Poses of the last [`Self::compute`].
    pub fn poses(&self) -> &[Isometry3<f64>] {
        &self.poses
    }

    /// Pose of the last link of the last [`Self::compute`].
    pub fn tip(&self) -> Option<&Isometry3<f64>> {
        self.poses.last()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ChainLink, JointKind};
    use nalgebra::{Matrix3, Translation3, Unit, Vector3};

    fn planar_arm(l1: f64, l2: f64) -> SerialChain {
        let link = |name: &str, x: f64| ChainLink {
            joint_name: name.into(),
            link_name: format!("{name}_link"),
            kind: JointKind::Revolute { lower: -3.0, upper: 3.0 },
            origin: Isometry3::from_parts(Translation3::new(x, 0.0, 0.0), Default::default()),
            axis: Unit::new_normalize(Vector3::z()),
            mass: 1.0,
            com: Vector3::zeros(),
            inertia: Matrix3::identity() * 1e-3,
        };
        SerialChain { base_link: "base".into(), links: vec![link("j1", 0.0), link("j2", l1), link("tip", l2)] }
    }

    /// Planar 2R arm: tip = (l1 c1 + l2 c12, l1 s1 + l2 s12), orientation q1 + q2.
    #[test]
    fn planar_two_link_closed_form() {
        let (l1, l2) = (0.4, 0.3);
        let chain = planar_arm(l1, l2);
        let mut fk = ChainFk::new(&chain);
        for (q1, q2) in [(0.0, 0.0), (0.7, -1.2), (-2.0, 2.5), (3.0, 0.1)] {
            let base = Isometry3::translation(1.0, -2.0, 0.5);
            let poses = fk.compute(&chain, &base, &[q1, q2, 0.25]).unwrap();
            let want = Vector3::new(1.0 + l1 * q1.cos() + l2 * (q1 + q2).cos(), -2.0 + l1 * q1.sin() + l2 * (q1 + q2).sin(), 0.5);
            assert!((poses[2].translation.vector - want).norm() < 1e-15);
            assert!((poses[1].rotation.angle() - wrap(q1 + q2).abs()).abs() < 1e-12);
        }
        assert_eq!(fk.tip().unwrap(), &fk.poses()[2]);
    }

    fn wrap(a: f64) -> f64 {
        (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
    }

    #[test]
    fn wrong_length_and_nan_are_errors() {
        let chain = planar_arm(1.0, 1.0);
        let mut fk = ChainFk::new(&chain);
        let e = fk.compute(&chain, &Isometry3::identity(), &[0.0]).unwrap_err();
        assert!(matches!(e, KinematicsError::WrongLength { given: 1, expected: 3 }));
        let e = fk.compute(&chain, &Isometry3::identity(), &[0.0, f64::NAN, 0.0]).unwrap_err();
        assert!(e.to_string().contains("`j2`"), "{e}");
    }
}
