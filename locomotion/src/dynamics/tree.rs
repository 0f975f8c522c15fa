//! The dynamics of a whole robot tree on a fixed root (the body): the tree is cut into the
//! serial chains that hang from the root, each handled by the DeNOC routines.
//!
//! With the root held, chains that share no movable joint do not interact, so the robot's
//! GIM is block diagonal (one block per leg for the Cricket) and its ID and FD are those of
//! the chains. A tree that branches below a movable joint (two movable chains on one moving
//! link) couples its branches and is refused.
use nalgebra::{DMatrix, DVector, Vector3};

use super::{DynamicsError, DynamicsWorkspace, forward_dynamics, inverse_dynamics, mass_matrix};
use crate::model::{RobotModel, SerialChain};

struct Part {
    chain: SerialChain,
    ws: DynamicsWorkspace,
    /// Position of each chain joint in the robot's movable-joint order.
    index: Vec<usize>,
    q: Vec<f64>,
    qd: Vec<f64>,
    x: Vec<f64>,
}

/// Whole-robot ID, FD and GIM with the root fixed. Joint vectors are in
/// [`RobotModel::movable_joints`] order.
pub struct TreeDynamics {
    names: Vec<String>,
    parts: Vec<Part>,
    out: DVector<f64>,
    mass: DMatrix<f64>,
}

impl TreeDynamics {
    /// One chain from the root to every link whose parent joint is movable and below which
    /// no joint is movable (what hangs from it by fixed joints is lumped in).
    pub fn new(model: &RobotModel) -> Result<Self, DynamicsError> {
        let names: Vec<String> = model.movable_joints().iter().map(|j| j.name.clone()).collect();
        let n = names.len();
        if n == 0 {
            return Err(DynamicsError::EmptyChain);
        }
        let links = model.links();
        let joints = model.joints();
        fn has_movable_below(model: &RobotModel, link: usize) -> bool {
            model.links()[link].child_joints.iter().any(|&j| {
                let joint = &model.joints()[j];
                joint.is_movable() || has_movable_below(model, joint.child)
            })
        }
        let mut owner: Vec<Option<usize>> = vec![None; n];
        let mut parts = Vec::new();
        for (li, link) in links.iter().enumerate() {
            let Some(pj) = link.parent_joint else { continue };
            if !joints[pj].is_movable() || has_movable_below(model, li) {
                continue;
            }
            let chain = model.chain(&model.root().name, &link.name)?;
            let mut index = Vec::with_capacity(chain.dof());
            for name in chain.joint_names() {
                let k = model.movable_position(name)?;
                if let Some(other) = owner[k] {
                    let other_tip: &Part = &parts[other];
                    return Err(DynamicsError::Branch {
                        joint: name.to_string(),
                        first: other_tip.chain.links.last().map(|l| l.link_name.clone()).unwrap_or_default(),
                        second: link.name.clone(),
                    });
                }
                owner[k] = Some(parts.len());
                index.push(k);
            }
            let m = chain.dof();
            let ws = DynamicsWorkspace::new(&chain)?;
            parts.push(Part { chain, ws, index, q: vec![0.0; m], qd: vec![0.0; m], x: vec![0.0; m] });
        }
        Ok(TreeDynamics { names, parts, out: DVector::zeros(n), mass: DMatrix::zeros(n, n) })
    }

    /// Movable joint names, in the order of every joint vector here.
    pub fn joint_names(&self) -> &[String] {
        &self.names
    }

    /// The serial chains the tree was cut into.
    pub fn chains(&self) -> impl Iterator<Item = &SerialChain> {
        self.parts.iter().map(|p| &p.chain)
    }

    fn check(&self, name: &'static str, v: &[f64]) -> Result<(), DynamicsError> {
        if v.len() != self.names.len() {
            return Err(DynamicsError::Length { name, got: v.len(), expected: self.names.len() });
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(DynamicsError::NotFinite { name, joint: self.names[i].clone(), value: v[i] });
        }
        Ok(())
    }

    /// Joint torques [N·m] for angles `q` [rad], rates `qd` [rad/s], accelerations `qdd`
    /// [rad/s²] under `gravity` [m/s², root frame]: [`inverse_dynamics`] of every chain.
    pub fn inverse(&mut self, q: &[f64], qd: &[f64], qdd: &[f64], gravity: Vector3<f64>) -> Result<&DVector<f64>, DynamicsError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("qdd", qdd)?;
        for p in &mut self.parts {
            for (k, &g) in p.index.iter().enumerate() {
                p.q[k] = q[g];
                p.qd[k] = qd[g];
                p.x[k] = qdd[g];
            }
            let tau = inverse_dynamics(&p.chain, &mut p.ws, &p.q, &p.qd, &p.x, gravity, None)?;
            for (k, &g) in p.index.iter().enumerate() {
                self.out[g] = tau[k];
            }
        }
        Ok(&self.out)
    }

    /// Joint accelerations [rad/s²] under torques `tau` [N·m]: [`forward_dynamics`] of
    /// every chain.
    pub fn forward(&mut self, q: &[f64], qd: &[f64], tau: &[f64], gravity: Vector3<f64>) -> Result<&DVector<f64>, DynamicsError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("tau", tau)?;
        for p in &mut self.parts {
            for (k, &g) in p.index.iter().enumerate() {
                p.q[k] = q[g];
                p.qd[k] = qd[g];
                p.x[k] = tau[g];
            }
            let qdd = forward_dynamics(&p.chain, &mut p.ws, &p.q, &p.qd, &p.x, gravity, None)?;
            for (k, &g) in p.index.iter().enumerate() {
                self.out[g] = qdd[k];
            }
        }
        Ok(&self.out)
    }

    /// The robot's GIM [kg·m²] at angles `q` [rad]: block diagonal, one [`mass_matrix`]
    /// block per chain.
    pub fn mass_matrix(&mut self, q: &[f64]) -> Result<&DMatrix<f64>, DynamicsError> {
        self.check("q", q)?;
        self.mass.fill(0.0);
        for p in &mut self.parts {
            for (k, &g) in p.index.iter().enumerate() {
                p.q[k] = q[g];
            }
            let m = mass_matrix(&p.chain, &mut p.ws, &p.q)?;
            for (a, &ga) in p.index.iter().enumerate() {
                for (b, &gb) in p.index.iter().enumerate() {
                    self.mass[(ga, gb)] = m[(a, b)];
                }
            }
        }
        Ok(&self.mass)
    }
}
