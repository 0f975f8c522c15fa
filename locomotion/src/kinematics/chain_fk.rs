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
    pub fn compute(
        &mut self,
        chain: &SerialChain,
        base_pose: &Isometry3<f64>,
        q: &[f64],
    ) -> Result<&[Isometry3<f64>], KinematicsError> {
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
