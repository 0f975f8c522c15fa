//! The DeNOC building blocks of eq. 5.1-5.6 and 5.14, applied without forming 6 × 6 matrices.
//!
//! A 6-vector is split into an angular and a linear half: a twist t = [ω; v] (eq. 5.1,
//! v at the mass centre) or a wrench w = [n; f] (n about the mass centre). The matrices
//! of the thesis are applied through their block structure:
//! - B_{i,i−1} = [1 0; c_{i,i−1}×1 1] (eq. 5.6): [`b_mul`], its transpose [`b_t_mul`],
//!   its congruence B^T M B on a 6 × 6 inertia: [`Inertia6::congruence_b`];
//! - Ḃ_{i,i−1} = [0 0; ċ_{i,i−1}×1 0] (Appendix B eq. Y): [`b_dot_mul`];
//! - p_i = [e_i; e_i × d_i] (eq. 5.6): [`p_times`], p_i^T w: [`p_dot`];
//! - M_i ṫ_i + W_i M_i t_i (eq. 5.14): [`newton_euler`].
use nalgebra::{Matrix3, Vector3};

/// A 6-vector of the DeNOC formulation: twist [ω; v], twist rate, or wrench [n; f].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Vec6 {
    /// Angular half: ω [rad/s], ω̇ [rad/s²] or moment n [N·m].
    pub ang: Vector3<f64>,
    /// Linear half: v [m/s], v̇ [m/s²] or force f [N].
    pub lin: Vector3<f64>,
}

impl Vec6 {
    pub const ZERO: Vec6 = Vec6 { ang: Vector3::new(0.0, 0.0, 0.0), lin: Vector3::new(0.0, 0.0, 0.0) };

    pub fn new(ang: Vector3<f64>, lin: Vector3<f64>) -> Self {
        Vec6 { ang, lin }
    }

    /// Dot product of the two halves: a^T b for 6-vectors.
    #[inline]
    pub fn dot(&self, o: &Vec6) -> f64 {
        self.ang.dot(&o.ang) + self.lin.dot(&o.lin)
    }

    #[inline]
    pub fn scale(&self, s: f64) -> Vec6 {
        Vec6 { ang: self.ang * s, lin: self.lin * s }
    }
}

impl std::ops::Add for Vec6 {
    type Output = Vec6;
    #[inline]
    fn add(self, o: Vec6) -> Vec6 {
        Vec6 { ang: self.ang + o.ang, lin: self.lin + o.lin }
    }
}

impl std::ops::Sub for Vec6 {
    type Output = Vec6;
    #[inline]
    fn sub(self, o: Vec6) -> Vec6 {
        Vec6 { ang: self.ang - o.ang, lin: self.lin - o.lin }
    }
}

/// Where link i is at the current joint angles, in the base frame (the geometry of
/// Fig. 5-2). Filled by [`super::DynamicsWorkspace`]'s kinematic pass.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LinkKinematics {
    /// Orientation of the link frame in the base frame.
    pub rotation: Matrix3<f64>,
    /// O_i: origin of joint i (and of the link frame) [m].
    pub joint_origin: Vector3<f64>,
    /// e_i: unit vector of joint i.
    pub axis: Vector3<f64>,
    /// C_i: mass centre of link i [m].
    pub com: Vector3<f64>,
    /// d_i = C_i − O_i [m].
    pub d: Vector3<f64>,
    /// r_{i−1} = O_i − C_{i−1} [m] (for link 1, C_0 is the base frame origin).
    pub r_prev: Vector3<f64>,
    /// c_{i,i−1} = −d_i − r_{i−1} = C_{i−1} − C_i [m].
    pub c: Vector3<f64>,
    /// I_i: inertia tensor about C_i in the base frame [kg·m²].
    pub inertia: Matrix3<f64>,
    /// m_i [kg].
    pub mass: f64,
}

/// B_{i,i−1} t: carries a twist (or twist rate) of link i−1 to the mass centre of link i
/// (eq. 5.5-5.6): [ω; v + c × ω].
#[inline]
pub fn b_mul(c: &Vector3<f64>, t: &Vec6) -> Vec6 {
    Vec6 { ang: t.ang, lin: t.lin + c.cross(&t.ang) }
}

/// B_{i,i−1}^T w: carries a wrench about C_i back to C_{i−1} (eq. 5.32):
/// [n − c × f; f], since (c × 1)^T = −c × 1.
#[inline]
pub fn b_t_mul(c: &Vector3<f64>, w: &Vec6) -> Vec6 {
    Vec6 { ang: w.ang - c.cross(&w.lin), lin: w.lin }
}

/// Ḃ_{i,i−1} t = [0; ċ × ω] (Appendix B eq. Y), ċ_{i,i−1} = −(ṙ_{i−1} + ḋ_i) [m/s].
#[inline]
pub fn b_dot_mul(c_dot: &Vector3<f64>, t: &Vec6) -> Vec6 {
    Vec6 { ang: Vector3::zeros(), lin: c_dot.cross(&t.ang) }
}

/// p_i s = [e_i s; (e_i × d_i) s] for a joint rate or acceleration s.
#[inline]
pub fn p_times(k: &LinkKinematics, s: f64) -> Vec6 {
    Vec6 { ang: k.axis * s, lin: k.axis.cross(&k.d) * s }
}

/// p_i^T w = e_i · n + (e_i × d_i) · f: the part of a wrench that joint i must carry.
#[inline]
pub fn p_dot(k: &LinkKinematics, w: &Vec6) -> f64 {
    k.axis.dot(&w.ang) + k.axis.cross(&k.d).dot(&w.lin)
}

/// ṗ_i θ̇_i, with ė_i = ω_i × e_i and ḋ_i = ω_i × d_i (e_i and d_i are fixed in link i):
/// [ω_i × e_i; (ω_i × e_i) × d_i + e_i × (ω_i × d_i)] θ̇_i.
#[inline]
pub fn p_dot_times(k: &LinkKinematics, omega: &Vector3<f64>, rate: f64) -> Vec6 {
    let e_dot = omega.cross(&k.axis);
    let d_dot = omega.cross(&k.d);
    Vec6 { ang: e_dot * rate, lin: (e_dot.cross(&k.d) + k.axis.cross(&d_dot)) * rate }
}

/// Uncoupled Newton-Euler equations of one link, eq. 5.12-5.14:
/// w = M_i ṫ_i + W_i M_i t_i = [I_i ω̇ + ω × I_i ω; m_i v̇].
#[inline]
pub fn newton_euler(k: &LinkKinematics, t: &Vec6, t_dot: &Vec6) -> Vec6 {
    let i_omega = k.inertia * t.ang;
    Vec6 { ang: k.inertia * t_dot.ang + t.ang.cross(&i_omega), lin: t_dot.lin * k.mass }
}

/// A symmetric 6 × 6 inertia [A S; S^T D] acting on [ω; v]: the link mass matrix M_i of
/// eq. 5.2, the composite-body M̃_i of Appendix B eq. (T), or the articulated-body M̂_i of
/// eq. 5.37 [kg·m², kg·m, kg].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia6 {
    pub a: Matrix3<f64>,
    pub s: Matrix3<f64>,
    pub d: Matrix3<f64>,
}

impl Default for Inertia6 {
    fn default() -> Self {
        Inertia6 { a: Matrix3::zeros(), s: Matrix3::zeros(), d: Matrix3::zeros() }
    }
}

impl Inertia6 {
    /// M_i = [I_i 0; 0 m_i 1] (eq. 5.2).
    #[inline]
    pub fn of_link(k: &LinkKinematics) -> Self {
        Inertia6 { a: k.inertia, s: Matrix3::zeros(), d: Matrix3::from_diagonal_element(k.mass) }
    }

    /// M t.
    #[inline]
    pub fn mul(&self, t: &Vec6) -> Vec6 {
        Vec6 { ang: self.a * t.ang + self.s * t.lin, lin: self.s.tr_mul(&t.ang) + self.d * t.lin }
    }

    /// B^T M B with B = [1 0; X 1], X = c × 1 (so X^T = −X): moves the inertia from
    /// the mass centre C_i to C_{i−1}, as eq. 5.37 and Appendix B eq. (T) do.
    #[inline]
    pub fn congruence_b(&self, c: &Vector3<f64>) -> Self {
        let x = c.cross_matrix();
        let sx = self.s * x;
        let xd = x * self.d;
        Inertia6 { a: self.a + sx + sx.transpose() - xd * x, s: self.s - xd, d: self.d }
    }

    #[inline]
    pub fn add_assign(&mut self, o: &Inertia6) {
        self.a += o.a;
        self.s += o.s;
        self.d += o.d;
    }

    /// M − u u^T / m for a 6-vector u (eq. 5.37, M̄ = M̂ − ψ̂ ψ̂^T / m̂).
    #[inline]
    pub fn sub_outer_scaled(&mut self, u: &Vec6, inv_m: f64) {
        self.a -= u.ang * u.ang.transpose() * inv_m;
        self.s -= u.ang * u.lin.transpose() * inv_m;
        self.d -= u.lin * u.lin.transpose() * inv_m;
    }

    /// A size of this inertia, to judge when p^T M p is numerically zero.
    #[inline]
    pub fn norm(&self) -> f64 {
        (self.a.norm_squared() + 2.0 * self.s.norm_squared() + self.d.norm_squared()).sqrt()
    }
}
