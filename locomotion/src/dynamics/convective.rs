//! Convective inertia and gravity terms: h = C θ̇ (Appendix B.3, eq. II-OO) plus the
//! joint torques gravity asks for.
use nalgebra::{DVector, Vector3};

use super::denoc::p_dot;
use super::inverse::{check_inputs, recurse};
use super::{DynamicsError, DynamicsWorkspace};
use crate::model::SerialChain;

/// h(q, θ̇) + γ(q) [N·m]: the vector of convective inertia terms h = C θ̇ of eq. 5.26 at
/// angles `q` [rad] and rates `qd` [rad/s], plus the torques γ that hold the chain against
/// `gravity` [m/s², base frame] (−N^T w^E of gravity, eq. 5.27). With `gravity` zero this
/// is the thesis's VCI alone, so that I θ̈ + h + γ = τ (eq. 5.23).
///
/// Appendix B.3: t' is the twist rate with θ̈ = 0 (eq. JJ), w' = M t' + W M t (eq. KK),
/// w̃'_i = w'_i + B_{i+1,i}^T w̃'_{i+1} (eq. MM), h_i = p_i^T w̃'_i (eq. OO). Gravity enters
/// as the base's twist rate ρ_G = [0; −g] of eq. 5.28. O(n), allocates nothing.
pub fn convective<'w>(
    chain: &SerialChain,
    ws: &'w mut DynamicsWorkspace,
    q: &[f64],
    qd: &[f64],
    gravity: Vector3<f64>,
) -> Result<&'w DVector<f64>, DynamicsError> {
    ws.check_chain(chain)?;
    ws.check_vector(chain, "q", q)?;
    ws.check_vector(chain, "qd", qd)?;
    check_inputs(&gravity, None)?;
    ws.update_kinematics(chain, q);
    recurse(ws, qd, None, gravity, None);
    for i in 0..ws.n {
        ws.h[i] = p_dot(&ws.kin[i], &ws.wrench[i]);
    }
    Ok(&ws.h)
}
