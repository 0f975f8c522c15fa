//! DeNOC dynamics of a fixed-base serial chain (thesis 5.1, Appendix B).
//!
//! # How the thesis's quantities map onto this code
//!
//! Every vector is expressed in the frame of the fixed base (link #0), as in the thesis,
//! where all vectors of eq. 5.3-5.40 live in one common frame.
//!
//! | thesis | here | units |
//! |---|---|---|
//! | link #i, joint i (i = 1..n) | `chain.links[i-1]` and its joint | |
//! | θ_i, θ̇_i, θ̈_i | `q[i-1]`, `qd[i-1]`, `qdd[i-1]` | rad, rad/s, rad/s² |
//! | O_i: origin of joint i | URDF joint frame origin of `links[i-1]` | m |
//! | C_i: mass centre of link i | `origin · R(axis, θ) · com` | m |
//! | e_i: unit vector of joint i | URDF `<axis>` turned into the base frame | - |
//! | d_i = C_i − O_i, r_{i−1} = O_i − C_{i−1}, c_{i,i−1} = −d_i − r_{i−1} | [`denoc::LinkKinematics`] | m |
//! | t_i = [ω_i; v_i] (5.1), v_i at C_i | [`denoc::Vec6`] `ang`, `lin` (workspace `twist[i]`, ṫ_i in `twist_rate[i]`) | rad/s, m/s |
//! | w_i = [n_i; f_i], n_i about C_i; w̃_i of eq. 5.31-5.33 | [`denoc::Vec6`] (workspace `wrench[i]` holds w̃_i) | N·m, N |
//! | M̃_i (App. B eq. T), M̂_i (eq. 5.37) | [`denoc::Inertia6`] | kg·m², kg·m, kg |
//! | M_i = diag(I_i, m_i 1), W_i = diag(ω_i×1, 0) (5.2) | applied by [`denoc::newton_euler`] | kg·m², kg |
//! | B_{i,i−1} = [1 0; c_{i,i−1}×1 1], p_i = [e_i; e_i×d_i] (5.6) | [`denoc::b_mul`], [`denoc::b_t_mul`], [`denoc::p_dot`] | |
//! | N = N_l N_d (5.10-5.11) | never formed: N_d is the p_i, N_l the products of B, applied by the recursions | |
//! | ρ_G = [0; −g] (5.28) | twist rate of the base, `-gravity` | m/s² |
//! | w_n^W (5.31) | [`TipWrench`] on the last link | N, N·m |
//!
//! The matrices N, N_l, N_d, M (6n × 6n) are never built: the recursions of 5.1.5, 5.1.6
//! and Appendix B apply them link by link, which is what makes ID and FD O(n).
//!
//! # Algorithms, one a file
//! - [`inverse`]: recursive inverse dynamics, eq. 5.28-5.33.
//! - [`forward`]: O(n) forward dynamics by the UDU^T (articulated-body) recursion, eq. 5.34-5.40.
//! - [`mass_matrix`]: generalized inertia matrix by composite bodies, Appendix B.1 eq. (T), (V).
//! - [`convective`]: the vector of convective inertia terms h = C θ̇ (B.3) plus gravity.
//! - [`workspace`]: the preallocated buffers and the kinematic pass all of them share.
//! - [`tree`]: a whole URDF tree on a fixed body, cut into its serial chains (the legs).
pub mod convective;
pub mod denoc;
pub mod forward;
pub mod inverse;
pub mod mass_matrix;
pub mod tree;
pub mod workspace;

pub use convective::convective;
pub use forward::forward_dynamics;
pub use inverse::inverse_dynamics;
pub use mass_matrix::mass_matrix;
pub use tree::TreeDynamics;
pub use workspace::DynamicsWorkspace;

use nalgebra::Vector3;

/// A wrench the environment exerts on the last link of the chain (the wheel or track):
/// the thesis's w_n^W of eq. 5.31.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TipWrench {
    /// Force on the link, base frame [N].
    pub force: Vector3<f64>,
    /// Pure moment on the link, base frame [N·m] (in addition to the force's own moment).
    pub moment: Vector3<f64>,
    /// Where the force acts, in the last link's own frame [m] (e.g. the wheel contact point).
    pub point: Vector3<f64>,
}

/// Bad input to a dynamics routine; the message is one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    #[error("the chain has no joints")]
    EmptyChain,
    #[error("link `{link}`: {message}")]
    BadLink { link: String, message: String },
    #[error("`{name}` has {got} values, the chain has {expected} joints")]
    Length { name: &'static str, got: usize, expected: usize },
    #[error("`{name}` of joint `{joint}` is not finite ({value})")]
    NotFinite { name: &'static str, joint: String, value: f64 },
    #[error("`{name}` is not finite")]
    NotFiniteVector { name: &'static str },
    #[error("the workspace was built for a chain of {expected} joints, this chain has {got}")]
    Workspace { expected: usize, got: usize },
    #[error("{0}")]
    Model(#[from] crate::model::ModelError),
    #[error(
        "the tree branches below movable joint `{joint}` (towards `{first}` and `{second}`): its branches are coupled, not serial chains"
    )]
    Branch { joint: String, first: String, second: String },
    #[error("joint `{joint}` moves no mass or inertia (articulated inertia {value:e} about its axis): forward dynamics is singular")]
    Singular { joint: String, value: f64 },
}
