//! The planar 2-link arm (two revolute joints about z, moving in the x-y plane) and its
//! textbook closed-form dynamics, M(q) q̈ + C(q, q̇) q̇ + g(q) = τ (Spong, Hutchinson and
//! Vidyasagar, "Robot Modeling and Control", 2006, sec. 7.4.1): the independent check of
//! the DeNOC recursions. Angles from the x axis, gravity along −y.
use nalgebra::{Isometry3, Matrix2, Matrix3, Unit, Vector2, Vector3};

use crate::model::{ChainLink, JointKind, SerialChain};

/// Geometry and mass of the arm [m, kg, kg·m²].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarArm {
    /// l_1: joint 1 to joint 2 [m].
    pub l1: f64,
    /// l_c1, l_c2: joint i to the mass centre of link i, along the link [m].
    pub lc1: f64,
    pub lc2: f64,
    /// m_1, m_2 [kg].
    pub m1: f64,
    pub m2: f64,
    /// I_1, I_2: moment of inertia of link i about the z axis through its mass centre [kg·m²].
    pub i1: f64,
    pub i2: f64,
}

impl PlanarArm {
    /// The arm as a [`SerialChain`]: joint 1 at the base origin, joint 2 at (l_1, 0, 0) of
    /// link 1, both axes +z. Each link's inertia about x and y is `i_k` too (a valid tensor
    /// with z principal, so it does not enter planar motion).
    pub fn chain(&self) -> SerialChain {
        let link = |name: &str, x: f64, lc: f64, m: f64, i: f64| ChainLink {
            joint_name: format!("{name}_joint"),
            link_name: name.to_string(),
            kind: JointKind::Continuous,
            origin: Isometry3::translation(x, 0.0, 0.0),
            axis: Unit::new_normalize(Vector3::z()),
            mass: m,
            com: Vector3::new(lc, 0.0, 0.0),
            inertia: Matrix3::from_diagonal_element(i),
        };
        SerialChain {
            base_link: "base".into(),
            links: vec![link("link1", 0.0, self.lc1, self.m1, self.i1), link("link2", self.l1, self.lc2, self.m2, self.i2)],
        }
    }

    /// M(q) [kg·m²]: d11 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos q2) + I1 + I2,
    /// d12 = m2 (lc2² + l1 lc2 cos q2) + I2, d22 = m2 lc2² + I2.
    pub fn mass_matrix(&self, q: &Vector2<f64>) -> Matrix2<f64> {
        let c2 = q[1].cos();
        let d11 =
            self.m1 * self.lc1.powi(2) + self.m2 * (self.l1.powi(2) + self.lc2.powi(2) + 2.0 * self.l1 * self.lc2 * c2) + self.i1 + self.i2;
        let d12 = self.m2 * (self.lc2.powi(2) + self.l1 * self.lc2 * c2) + self.i2;
        let d22 = self.m2 * self.lc2.powi(2) + self.i2;
        Matrix2::new(d11, d12, d12, d22)
    }

    /// C(q, q̇) q̇ [N·m], with h = −m2 l1 lc2 sin q2:
    /// [h q̇2 (2 q̇1 + q̇2); −h q̇1²].
    pub fn coriolis(&self, q: &Vector2<f64>, qd: &Vector2<f64>) -> Vector2<f64> {
        let h = -self.m2 * self.l1 * self.lc2 * q[1].sin();
        Vector2::new(h * qd[1] * (2.0 * qd[0] + qd[1]), -h * qd[0] * qd[0])
    }

    /// g(q) [N·m] for gravity of magnitude `g` [m/s²] along −y:
    /// [(m1 lc1 + m2 l1) g cos q1 + m2 lc2 g cos(q1 + q2); m2 lc2 g cos(q1 + q2)].
    pub fn gravity(&self, q: &Vector2<f64>, g: f64) -> Vector2<f64> {
        let c12 = (q[0] + q[1]).cos();
        Vector2::new((self.m1 * self.lc1 + self.m2 * self.l1) * g * q[0].cos() + self.m2 * self.lc2 * g * c12, self.m2 * self.lc2 * g * c12)
    }
}
