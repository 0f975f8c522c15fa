//! Generalized inertia matrix (GIM) by composite bodies, Appendix B.1.
use nalgebra::DMatrix;

use super::denoc::{Inertia6, b_t_mul, p_dot};
use super::{DynamicsError, DynamicsWorkspace};
use crate::model::SerialChain;

/// The n × n GIM I = N^T M N (eq. 5.24) at joint angles `q` [rad]; entries in kg·m².
///
/// Composite mass matrices M̃_i = M_i + B_{i+1,i}^T M̃_{i+1} B_{i+1,i}, i = n..1
/// (Appendix B eq. T: links i..n welded together, about C_i), then
/// i_ij = p_i^T M̃_i B_ij p_j for j ≤ i (eq. V), with B_ij^T = B_{j+1,j}^T ⋯ B_{i,i−1}^T
/// applied to the wrench M̃_i p_i one link at a time. O(n²), allocates nothing.
pub fn mass_matrix<'w>(chain: &SerialChain, ws: &'w mut DynamicsWorkspace, q: &[f64]) -> Result<&'w DMatrix<f64>, DynamicsError> {
    ws.check_chain(chain)?;
    ws.check_vector(chain, "q", q)?;
    ws.update_kinematics(chain, q);
    let n = ws.n;
    ws.composite = Inertia6::default();
    for i in (0..n).rev() {
        let k = &ws.kin[i];
        let mut m_tilde = Inertia6::of_link(k);
        if i + 1 < n {
            m_tilde.add_assign(&ws.composite);
        }
        let mut f = m_tilde.mul(&super::denoc::p_times(k, 1.0));
        ws.mass[(i, i)] = p_dot(k, &f);
        for j in (0..i).rev() {
            f = b_t_mul(&ws.kin[j + 1].c, &f);
            let v = p_dot(&ws.kin[j], &f);
            ws.mass[(i, j)] = v;
            ws.mass[(j, i)] = v;
        }
        ws.composite = m_tilde.congruence_b(&k.c);
    }
    Ok(&ws.mass)
}
