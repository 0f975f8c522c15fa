//! A serial chain of joints on a fixed base, in the form the dynamics algorithms take.
//!
//! It is built from the URDF by [`super::RobotModel`] (one leg on the fixed body, or any
//! path from one link to another) or by hand (the 3-link leg of Table 5-2, a 2-link arm).
//! Conventions are the URDF's: each link's frame is its parent joint's frame, rotated by
//! the joint angle about `axis`.

use nalgebra::{Isometry3, Matrix3, Unit, Vector3};

/// What a joint of the chain does to its link.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointKind {
    /// Rotation about `axis` by q [rad], with limits [rad].
    Revolute { lower: f64, upper: f64 },
    /// Rotation about `axis` without limits (the track drive).
    Continuous,
}

/// One joint and the rigid link it moves.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainLink {
    /// Joint name, from the URDF.
    pub joint_name: String,
    /// Name of the child link the joint moves.
    pub link_name: String,
    pub kind: JointKind,
    /// Pose of the joint frame in the previous link's frame at q = 0 (URDF `<origin>`) [m, rad].
    pub origin: Isometry3<f64>,
    /// Joint axis in the joint frame, unit length (URDF `<axis>`).
    pub axis: Unit<Vector3<f64>>,
    /// Link mass [kg].
    pub mass: f64,
    /// Centre of mass in the link frame [m].
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, in the link frame [kg·m²].
    pub inertia: Matrix3<f64>,
}

/// A fixed-base serial chain: `links[0]` hangs on the base, `links[i]` on `links[i-1]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SerialChain {
    /// Name of the fixed base link.
    pub base_link: String,
    pub links: Vec<ChainLink>,
}

impl SerialChain {
    /// Number of joints (degrees of freedom) n.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    pub fn joint_names(&self) -> impl Iterator<Item = &str> {
        self.links.iter().map(|l| l.joint_name.as_str())
    }

    /// Index of a joint by name.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.joint_name == name)
    }
}
