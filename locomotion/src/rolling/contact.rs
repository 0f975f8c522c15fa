//! Wheel-terrain point contact: the spring-damper normal force (eq. 4.9-4.11) and the
//! maximum-friction rule with a static or dynamic coefficient chosen by the contact slip
//! (eq. 4.12-4.13), for one contact with a rigid surface feature (ground, riser, corner arc,
//! step top).
//!
//! Geometry in the plane of motion (x forward, y up, angles counter-clockwise): a contact has
//! a unit normal `n` pointing from the surface to the wheel centre P, a deflection
//! δ = r_w − (distance from P to the surface) [m] and its rate δ̇ [m/s]. The contact point is
//! P − ρ n with lever ρ = r_w − δ (the deformed radius, as in eq. 4.16 `r_w − d_comp`). The
//! tangent is t = (−n_y, n_x) and the slip is the contact point's velocity along t,
//! s = t·v_P − ρ θ̇ [m/s] (eq. 4.19, 4.28, 4.45 are its per-surface forms).
//!
//! Two choices where the thesis is not explicit, both standard:
//! - The contact only pushes: N = max(k δ + c δ̇, 0) while δ > 0 (a damper cannot pull the
//!   wheel onto the ground as it leaves).
//! - The friction is the maximum one, μ N, but its direction is regularised over the slip
//!   scale v_s (the thesis's 0.001 m/s): F_t = −μ(s) N s / max(|s|, v_s). Inside |s| < v_s
//!   it acts as a very stiff viscous stick; outside it is exactly ∓μ N. The coefficient blends
//!   from static to dynamic with the same scale, μ(s) = μ_d + (μ_s − μ_d) exp(−(s/v_s)²),
//!   instead of jumping at |s| = 0.001: a jump would be a discontinuity of the right-hand
//!   side at every stick-slip change, where no error-controlled integrator converges.

/// Spring-damper-friction law of one contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLaw {
    /// k [N/m].
    pub stiffness: f64,
    /// c [N s/m].
    pub damping: f64,
    /// μ_static [-].
    pub mu_static: f64,
    /// μ_dynamic [-].
    pub mu_dynamic: f64,
    /// v_s [m/s].
    pub slip_speed: f64,
}

/// Where a contact is and how it moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactKinematics {
    /// Unit normal from the surface to the wheel centre.
    pub normal: [f64; 2],
    /// Deflection δ [m] (> 0 in contact).
    pub depth: f64,
    /// δ̇ [m/s].
    pub depth_rate: f64,
    /// Lever ρ = r_w − δ from the wheel centre to the contact point [m].
    pub lever: f64,
    /// Slip s of the contact point along t = (−n_y, n_x) [m/s].
    pub slip: f64,
}

/// Force of one contact on the wheel and its energy terms.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactForce {
    /// Normal force N ≥ 0 [N].
    pub normal: f64,
    /// Friction force along the tangent t [N].
    pub friction: f64,
    /// Force on the wheel, N n + F_t t [N].
    pub force: [f64; 2],
    /// Moment about the wheel centre, −ρ F_t [N m] (counter-clockwise positive).
    pub torque: f64,
    /// Elastic energy ½ k δ² [J].
    pub spring_energy: f64,
    /// Power dissipated by the damper, (N − k δ) δ̇ ≥ 0 [W].
    pub damper_power: f64,
    /// Power dissipated by friction, −F_t s ≥ 0 [W].
    pub friction_power: f64,
}

impl ContactLaw {
    /// μ(s): static at zero slip, dynamic once sliding (eq. 4.13, blended over v_s).
    pub fn friction_coefficient(&self, slip: f64) -> f64 {
        let q = slip / self.slip_speed;
        self.mu_dynamic + (self.mu_static - self.mu_dynamic) * (-q * q).exp()
    }

    /// Forces of a contact (eq. 4.11-4.13); zero when not in contact (δ ≤ 0).
    pub fn evaluate(&self, k: &ContactKinematics) -> ContactForce {
        if k.depth <= 0.0 {
            return ContactForce::default();
        }
        let spring = self.stiffness * k.depth;
        let normal = (spring + self.damping * k.depth_rate).max(0.0);
        let mu = self.friction_coefficient(k.slip);
        let friction = -mu * normal * k.slip / k.slip.abs().max(self.slip_speed);
        let [nx, ny] = k.normal;
        let (tx, ty) = (-ny, nx);
        ContactForce {
            normal,
            friction,
            force: [normal * nx + friction * tx, normal * ny + friction * ty],
            torque: -k.lever * friction,
            spring_energy: 0.5 * spring * k.depth,
            damper_power: (normal - spring) * k.depth_rate,
            friction_power: -friction * k.slip,
        }
    }
}

/// Kinematics of a contact with a flat surface through `point` with unit normal `normal`, for
/// a wheel of radius r_w [m] at centre `p` [m] with velocity `v` [m/s] and spin ω [rad/s].
pub fn plane_contact(normal: [f64; 2], point: [f64; 2], r_w: f64, p: [f64; 2], v: [f64; 2], omega: f64) -> ContactKinematics {
    let dist = (p[0] - point[0]) * normal[0] + (p[1] - point[1]) * normal[1];
    kinematics(normal, r_w - dist, r_w, v, omega)
}

/// Kinematics of a contact with a convex arc of radius r_c [m] about `centre` (the rounded
/// step corner of ch. 4): the normal is along C→P, δ = r_w + r_c − |CP| (eq. 4.27).
pub fn arc_contact(centre: [f64; 2], r_c: f64, r_w: f64, p: [f64; 2], v: [f64; 2], omega: f64) -> ContactKinematics {
    let (dx, dy) = (p[0] - centre[0], p[1] - centre[1]);
    let dist = dx.hypot(dy).max(1e-12);
    kinematics([dx / dist, dy / dist], r_w + r_c - dist, r_w, v, omega)
}

fn kinematics(n: [f64; 2], depth: f64, r_w: f64, v: [f64; 2], omega: f64) -> ContactKinematics {
    let lever = r_w - depth;
    let (tx, ty) = (-n[1], n[0]);
    ContactKinematics { normal: n, depth, depth_rate: -(v[0] * n[0] + v[1] * n[1]), lever, slip: v[0] * tx + v[1] * ty - lever * omega }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> ContactLaw {
        ContactLaw { stiffness: 1e4, damping: 100.0, mu_static: 0.9, mu_dynamic: 0.6, slip_speed: 1e-3 }
    }

    #[test]
    fn ground_slip_is_thesis_contact_velocity() {
        // Eq. 4.19 on flat ground: v_contact_x = ẋ + θ̇ (r_w − d_comp). Our slip is along
        // t = (−1, 0), so s = −v_contact_x.
        let (rw, x_dot, w) = (0.1, 2.0, -15.0);
        let k = plane_contact([0.0, 1.0], [0.0, 0.0], rw, [0.0, 0.095], [x_dot, 0.0], w);
        assert!((k.depth - 0.005).abs() < 1e-15);
        assert!((k.slip + (x_dot + w * 0.095)).abs() < 1e-12);
    }

    #[test]
    fn friction_opposes_slip_and_dissipates() {
        let l = law();
        for slip in [-1.0, -1e-4, 0.0, 3e-4, 0.5] {
            let k = ContactKinematics { normal: [0.0, 1.0], depth: 0.004, depth_rate: 0.01, lever: 0.096, slip };
            let f = l.evaluate(&k);
            assert!(f.friction_power >= 0.0 && f.damper_power >= 0.0);
            assert!(f.friction * slip <= 0.0);
            assert!(f.friction.abs() <= l.mu_static * f.normal + 1e-12);
        }
        // Sliding fast: exactly the dynamic maximum friction, eq. 4.12.
        let k = ContactKinematics { normal: [0.0, 1.0], depth: 0.004, depth_rate: 0.0, lever: 0.096, slip: 1.0 };
        let f = l.evaluate(&k);
        assert!((f.friction + 0.6 * 40.0).abs() < 1e-9, "{}", f.friction);
    }

    #[test]
    fn contact_never_pulls() {
        let l = law();
        // Leaving fast: k δ + c δ̇ < 0, so N = 0 and the damper still only dissipates.
        let k = ContactKinematics { normal: [0.0, 1.0], depth: 0.001, depth_rate: -1.0, lever: 0.099, slip: 0.0 };
        let f = l.evaluate(&k);
        assert_eq!(f.normal, 0.0);
        assert!(f.damper_power > 0.0);
    }

    #[test]
    fn power_of_contact_forces_is_minus_storage_rate_minus_dissipation() {
        // Work of the contact on the wheel, F·v + M ω, must equal −d(½kδ²)/dt − P_damper −
        // P_friction: the identity the model's energy balance rests on.
        let l = law();
        let (rw, p, v, w) = (0.1, [0.03, 0.04], [1.3, -0.4], -7.0);
        let c = [0.0, 0.0];
        let k = arc_contact(c, 0.002, rw, p, v, w);
        let f = l.evaluate(&k);
        let work = f.force[0] * v[0] + f.force[1] * v[1] + f.torque * w;
        let storage_rate = l.stiffness * k.depth * k.depth_rate;
        assert!((work + storage_rate + f.damper_power + f.friction_power).abs() < 1e-9);
    }
}
