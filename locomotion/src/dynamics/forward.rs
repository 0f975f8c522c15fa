//! O(n) forward dynamics by the UDU^T factorization of the GIM, eq. 5.34-5.40.
use nalgebra::{DVector, Vector3};

use super::denoc::{Inertia6, Vec6, b_mul, b_t_mul, p_dot, p_times};
use super::inverse::{check_inputs, recurse};
use super::{DynamicsError, DynamicsWorkspace, TipWrench};
use crate::model::SerialChain;

/// Relative size under which the articulated inertia about a joint axis, m̂_i, counts as
/// zero (numerical round-off allowance; a real link gives values near 1).
const SINGULAR_TOLERANCE: f64 = 1e-12;

/// Joint accelerations θ̈ [rad/s²] under joint torques `tau` [N·m] at angles `q` [rad]
/// and rates `qd` [rad/s], with `gravity` [m/s², base frame] and the environment's wrench
/// `tip` on the last link: the solution of I θ̈ = φ, φ = τ − h − γ (eq. 5.23).
///
/// φ comes from one inverse-dynamics pass with θ̈ = 0 (eq. 5.28-5.33). Then, with
/// I = U D U^T (reverse Gaussian elimination):
/// - Step 1 (eq. 5.34-5.37), i = n..1: the articulated-body inertia
///   M̂_i = M_i + B_{i+1,i}^T M̄_{i+1} B_{i+1,i}, M̄_i = M̂_i − ψ̂_i ψ_i^T, ψ̂_i = M̂_i p_i,
///   m̂_i = p_i^T ψ̂_i, ψ_i = ψ̂_i / m̂_i; φ̂_i = φ_i − p_i^T η_{i,i+1},
///   η_i = ψ_i φ̂_i + η_{i,i+1}, η_{i−1,i} = B_{i,i−1}^T η_i, η_{n,n+1} = 0.
/// - Step 2 (eq. 5.38): φ̃_i = φ̂_i / m̂_i (the diagonal D is m̂_i).
/// - Step 3 (eq. 5.39-5.40), i = 1..n: θ̈_i = φ̃_i − ψ_i^T μ̃_{i,i−1},
///   μ̃_i = p_i θ̈_i + μ̃_{i,i−1}, μ̃_{i+1,i} = B_{i+1,i} μ̃_i, μ̃_{1,0} = 0.
///
/// Eq. 5.39 as printed reads θ̈_i = φ̂_i − ψ̂_i^T μ̃; the consistent form (θ̈ = U^{−T} φ̃,
/// U_ij = ψ_i^T B_ij p_j, and θ̈_1 = φ̃_1 as the thesis states) is the one above.
///
/// An error if a joint moves no mass (m̂_i = 0). O(n), allocates nothing.
pub fn forward_dynamics<'w>(
    chain: &SerialChain,
    ws: &'w mut DynamicsWorkspace,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    gravity: Vector3<f64>,
    tip: Option<&TipWrench>,
) -> Result<&'w DVector<f64>, DynamicsError> {
    ws.check_chain(chain)?;
    ws.check_vector(chain, "q", q)?;
    ws.check_vector(chain, "qd", qd)?;
    ws.check_vector(chain, "tau", tau)?;
    check_inputs(&gravity, tip)?;
    ws.update_kinematics(chain, q);
    recurse(ws, qd, None, gravity, tip);
    let n = ws.n;
    for (i, t) in tau.iter().enumerate() {
        ws.bias[i] = t - p_dot(&ws.kin[i], &ws.wrench[i]);
    }
    // Step 1 and 2: backward over the articulated bodies.
    let mut m_carried = Inertia6::default();
    let mut eta_carried = Vec6::ZERO;
    for i in (0..n).rev() {
        let k = &ws.kin[i];
        let mut m_hat = Inertia6::of_link(k);
        if i + 1 < n {
            m_hat.add_assign(&m_carried);
        }
        let p = p_times(k, 1.0);
        let psi_hat = m_hat.mul(&p);
        let m_hat_scalar = p.dot(&psi_hat);
        let scale = m_hat.norm() * p.dot(&p);
        if m_hat_scalar.is_nan() || m_hat_scalar <= SINGULAR_TOLERANCE * scale {
            return Err(DynamicsError::Singular { joint: chain.links[i].joint_name.clone(), value: m_hat_scalar });
        }
        let inv_m = 1.0 / m_hat_scalar;
        let phi_hat = ws.bias[i] - p.dot(&eta_carried);
        let psi = psi_hat.scale(inv_m);
        let eta = psi.scale(phi_hat) + eta_carried;
        ws.psi[i] = psi;
        ws.phi_tilde[i] = phi_hat * inv_m;
        if i > 0 {
            m_hat.sub_outer_scaled(&psi_hat, inv_m);
            m_carried = m_hat.congruence_b(&k.c);
            eta_carried = b_t_mul(&k.c, &eta);
        }
    }
    // Step 3: forward over the links.
    let mut mu_carried = Vec6::ZERO;
    for i in 0..n {
        let k = &ws.kin[i];
        let acc = ws.phi_tilde[i] - ws.psi[i].dot(&mu_carried);
        ws.qdd[i] = acc;
        if i + 1 < n {
            let mu = p_times(k, acc) + mu_carried;
            mu_carried = b_mul(&ws.kin[i + 1].c, &mu);
        }
    }
    Ok(&ws.qdd)
}
