//! Preallocated buffers of the DeNOC recursions, and the kinematic pass they share.
//!
//! [`DynamicsWorkspace::new`] checks the chain once and allocates everything; after that
//! [`super::inverse_dynamics`], [`super::forward_dynamics`], [`super::mass_matrix`] and
//! [`super::convective`] allocate nothing.
use nalgebra::{DMatrix, DVector, Rotation3, Vector3};

use super::DynamicsError;
use super::denoc::{Inertia6, LinkKinematics, Vec6};
use crate::model::SerialChain;

/// Relative tolerance for the inertia checks of [`DynamicsWorkspace::new`]: a numerical
/// round-off allowance (of a sum of three moments), not a physical quantity.
const INERTIA_TOLERANCE: f64 = 1e-9;

/// Buffers for one chain (one per thread; cheap to build, reuse it between calls).
#[derive(Debug, Clone)]
pub struct DynamicsWorkspace {
    pub(crate) n: usize,
    pub(crate) kin: Vec<LinkKinematics>,
    /// t_i = [ω_i; v_i] (eq. 5.1).
    pub(crate) twist: Vec<Vec6>,
    /// ṫ_i (eq. 5.28-5.30).
    pub(crate) twist_rate: Vec<Vec6>,
    /// w̃_i, the wrench joint i carries (eq. 5.31-5.33).
    pub(crate) wrench: Vec<Vec6>,
    /// ψ_i = ψ̂_i / m̂_i (eq. 5.36).
    pub(crate) psi: Vec<Vec6>,
    /// φ̃_i (eq. 5.38).
    pub(crate) phi_tilde: Vec<f64>,
    pub(crate) tau: DVector<f64>,
    pub(crate) bias: DVector<f64>,
    pub(crate) qdd: DVector<f64>,
    pub(crate) h: DVector<f64>,
    pub(crate) mass: DMatrix<f64>,
    pub(crate) composite: Inertia6,
}

impl DynamicsWorkspace {
    /// Check the chain (positive finite masses, symmetric positive semi-definite inertia
    /// tensors that satisfy the triangle inequality, finite geometry) and allocate.
    pub fn new(chain: &SerialChain) -> Result<Self, DynamicsError> {
        let n = chain.dof();
        if n == 0 {
            return Err(DynamicsError::EmptyChain);
        }
        for l in &chain.links {
            check_link(l)?;
        }
        Ok(DynamicsWorkspace {
            n,
            kin: vec![LinkKinematics::default(); n],
            twist: vec![Vec6::ZERO; n],
            twist_rate: vec![Vec6::ZERO; n],
            wrench: vec![Vec6::ZERO; n],
            psi: vec![Vec6::ZERO; n],
            phi_tilde: vec![0.0; n],
            tau: DVector::zeros(n),
            bias: DVector::zeros(n),
            qdd: DVector::zeros(n),
            h: DVector::zeros(n),
            mass: DMatrix::zeros(n, n),
            composite: Inertia6::default(),
        })
    }

    /// Number of joints of the chain this workspace was built for.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// Where each link was at the joint angles of the last call (base frame).
    pub fn link_kinematics(&self) -> &[LinkKinematics] {
        &self.kin
    }

    /// Check the chain matches and a joint-space vector is whole and finite.
    pub(crate) fn check_vector(&self, chain: &SerialChain, name: &'static str, v: &[f64]) -> Result<(), DynamicsError> {
        if v.len() != self.n {
            return Err(DynamicsError::Length { name, got: v.len(), expected: self.n });
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(DynamicsError::NotFinite { name, joint: chain.links[i].joint_name.clone(), value: v[i] });
        }
        Ok(())
    }

    pub(crate) fn check_chain(&self, chain: &SerialChain) -> Result<(), DynamicsError> {
        if chain.dof() != self.n {
            return Err(DynamicsError::Workspace { expected: self.n, got: chain.dof() });
        }
        Ok(())
    }

    /// The position pass: for i = 1..n, the pose of link i from that of link i−1 (URDF
    /// joint origin, then rotation θ_i about the axis), and the DeNOC vectors of Fig. 5-2:
    /// e_i, d_i, r_{i−1}, c_{i,i−1}, and I_i turned into the base frame. `q` in rad.
    pub(crate) fn update_kinematics(&mut self, chain: &SerialChain, q: &[f64]) {
        let mut rot_prev = nalgebra::Matrix3::identity();
        let mut pos_prev = Vector3::zeros();
        let mut com_prev = Vector3::zeros();
        for (i, link) in chain.links.iter().enumerate() {
            let rot_joint = rot_prev * link.origin.rotation.to_rotation_matrix().into_inner();
            let joint_origin = pos_prev + rot_prev * link.origin.translation.vector;
            let axis = rot_joint * link.axis.into_inner();
            let rotation = rot_joint * Rotation3::from_axis_angle(&link.axis, q[i]).into_inner();
            let d = rotation * link.com;
            let com = joint_origin + d;
            let r_prev = joint_origin - com_prev;
            self.kin[i] = LinkKinematics {
                rotation,
                joint_origin,
                axis,
                com,
                d,
                r_prev,
                c: -d - r_prev,
                inertia: rotation * link.inertia * rotation.transpose(),
                mass: link.mass,
            };
            rot_prev = rotation;
            pos_prev = joint_origin;
            com_prev = com;
        }
    }
}

fn check_link(l: &crate::model::ChainLink) -> Result<(), DynamicsError> {
    let bad = |message: String| DynamicsError::BadLink { link: l.link_name.clone(), message };
    if !(l.mass.is_finite() && l.mass >= 0.0) {
        return Err(bad(format!("mass {} kg is not a finite non-negative number", l.mass)));
    }
    let finite = l.inertia.iter().all(|x| x.is_finite())
        && l.com.iter().all(|x| x.is_finite())
        && l.origin.translation.vector.iter().all(|x| x.is_finite())
        && l.origin.rotation.coords.iter().all(|x| x.is_finite())
        && l.axis.iter().all(|x| x.is_finite());
    if !finite {
        return Err(bad("origin, axis, centre of mass or inertia is not finite".into()));
    }
    let scale = l.inertia.trace().abs().max(f64::MIN_POSITIVE);
    if (l.inertia - l.inertia.transpose()).norm() > INERTIA_TOLERANCE * scale {
        return Err(bad("inertia tensor is not symmetric".into()));
    }
    let mut ev: Vec<f64> = l.inertia.symmetric_eigenvalues().iter().copied().collect();
    ev.sort_by(f64::total_cmp);
    let tol = INERTIA_TOLERANCE * scale;
    if ev[0] < -tol {
        return Err(bad(format!("inertia tensor has a negative principal moment {:e} kg·m²", ev[0])));
    }
    if ev[0] + ev[1] < ev[2] - tol {
        return Err(bad(format!("principal moments {:e}, {:e}, {:e} kg·m² break the triangle inequality", ev[0], ev[1], ev[2])));
    }
    Ok(())
}
