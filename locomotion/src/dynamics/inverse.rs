//! Recursive inverse dynamics of a fixed-base serial chain, eq. 5.28-5.33.
use nalgebra::{DVector, Vector3};

use super::denoc::{Vec6, b_dot_mul, b_mul, b_t_mul, newton_euler, p_dot, p_dot_times, p_times};
use super::{DynamicsError, DynamicsWorkspace, TipWrench};
use crate::model::SerialChain;

/// Joint torques τ [N·m] that give the joint accelerations `qdd` [rad/s²] at angles `q`
/// [rad] and rates `qd` [rad/s], under `gravity` [m/s², base frame, e.g. (0, 0, −9.81)],
/// with the environment's wrench `tip` on the last link (w_n^W of eq. 5.31), if any.
///
/// Step 1 (eq. 5.28-5.30), i = 1..n: t_i = B_{i,i−1} t_{i−1} + p_i θ̇_i and
/// ṫ_i = B_{i,i−1} ṫ_{i−1} + Ḃ_{i,i−1} t_{i−1} + p_i θ̈_i + ṗ_i θ̇_i, with t_0 = 0 and
/// ṫ_0 = ρ_G = [0; −g] (gravity as an upward acceleration of the base).
/// Step 2 (eq. 5.31-5.33), i = n..1: w_i = M_i ṫ_i + W_i M_i t_i (− w_n^W for i = n),
/// w̃_i = w_i + B_{i+1,i}^T w̃_{i+1}, τ_i = p_i^T w̃_i.
///
/// O(n); allocates nothing. The result lives in the workspace until the next call.
pub fn inverse_dynamics<'w>(
    chain: &SerialChain,
    ws: &'w mut DynamicsWorkspace,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    gravity: Vector3<f64>,
    tip: Option<&TipWrench>,
) -> Result<&'w DVector<f64>, DynamicsError> {
    ws.check_chain(chain)?;
    ws.check_vector(chain, "q", q)?;
    ws.check_vector(chain, "qd", qd)?;
    ws.check_vector(chain, "qdd", qdd)?;
    check_inputs(&gravity, tip)?;
    ws.update_kinematics(chain, q);
    recurse(ws, qd, Some(qdd), gravity, tip);
    for i in 0..ws.n {
        ws.tau[i] = p_dot(&ws.kin[i], &ws.wrench[i]);
    }
    Ok(&ws.tau)
}

/// Gravity and the tip wrench must be finite.
pub(crate) fn check_inputs(gravity: &Vector3<f64>, tip: Option<&TipWrench>) -> Result<(), DynamicsError> {
    if !gravity.iter().all(|x| x.is_finite()) {
        return Err(DynamicsError::NotFiniteVector { name: "gravity" });
    }
    if let Some(w) = tip
        && !(w.force.iter().chain(w.moment.iter()).chain(w.point.iter())).all(|x| x.is_finite())
    {
        return Err(DynamicsError::NotFiniteVector { name: "tip wrench" });
    }
    Ok(())
}

/// Both recursions of eq. 5.28-5.33 on kinematics already updated for q: leaves w̃_i in
/// `ws.wrench`. `qdd = None` means θ̈ = 0 (the convective and gravity terms alone).
pub(crate) fn recurse(ws: &mut DynamicsWorkspace, qd: &[f64], qdd: Option<&[f64]>, gravity: Vector3<f64>, tip: Option<&TipWrench>) {
    let n = ws.n;
    // Step 1: forward recursion (kinematic equations).
    let mut t_prev = Vec6::ZERO;
    let mut t_dot_prev = Vec6::new(Vector3::zeros(), -gravity);
    for i in 0..n {
        let k = &ws.kin[i];
        let rate = qd[i];
        let acc = qdd.map_or(0.0, |a| a[i]);
        let t = b_mul(&k.c, &t_prev) + p_times(k, rate);
        // ċ_{i,i−1} = −(ω_{i−1} × r_{i−1} + ω_i × d_i) (Appendix B eq. Y, Z).
        let c_dot = -(t_prev.ang.cross(&k.r_prev) + t.ang.cross(&k.d));
        let t_dot = b_mul(&k.c, &t_dot_prev) + b_dot_mul(&c_dot, &t_prev) + p_times(k, acc) + p_dot_times(k, &t.ang, rate);
        ws.twist[i] = t;
        ws.twist_rate[i] = t_dot;
        t_prev = t;
        t_dot_prev = t_dot;
    }
    // Step 2: backward recursion (dynamic equations).
    let mut carried = Vec6::ZERO;
    for i in (0..n).rev() {
        let k = &ws.kin[i];
        let mut w = newton_euler(k, &ws.twist[i], &ws.twist_rate[i]);
        if i == n - 1
            && let Some(tw) = tip
        {
            // w_n^W about C_n: the force acts at `point` of the last link.
            let at = k.joint_origin + k.rotation * tw.point;
            w = w - Vec6::new(tw.moment + (at - k.com).cross(&tw.force), tw.force);
        }
        let w_tilde = w + carried;
        ws.wrench[i] = w_tilde;
        carried = b_t_mul(&k.c, &w_tilde);
    }
}
