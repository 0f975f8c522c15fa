//! The motor drivers of the sim: a PD position loop with velocity and acceleration
//! feed-forward for each leg joint, a proportional speed loop for each track, both ending
//! in the DC motor model of the library (`MotorParams::operating_point`, eq. 4.3-4.7), so
//! the torque the physics receives, the current and the voltage are one operating point.

use locomotion::motor::{MotorParams, OperatingPoint};

/// What a leg joint is asked to do: position [rad], velocity [rad/s] and acceleration
/// [rad/s²] feed-forward.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointTarget {
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

impl JointTarget {
    pub fn hold(position: f64) -> Self {
        Self { position, velocity: 0.0, acceleration: 0.0 }
    }

    pub fn is_finite(&self) -> bool {
        self.position.is_finite() && self.velocity.is_finite() && self.acceleration.is_finite()
    }
}

/// Joint PD law with feed-forward:
/// τ_req = K_p (q* − q) + K_d (q̇* − q̇) + M_jj q̈* , then the motor's operating point at
/// the joint speed q̇ (current and voltage limits).
///
/// Inputs: `q` [rad], `qd` [rad/s] the measured state; `inertia` M_jj [kg·m²] the joint's
/// own diagonal of the mass matrix (composite inertia about its axis plus the reflected
/// rotor), which turns the acceleration feed-forward into a torque.
pub fn joint_drive(motor: &MotorParams, kp: f64, kd: f64, target: &JointTarget, q: f64, qd: f64, inertia: f64) -> OperatingPoint {
    let requested = kp * (target.position - q) + kd * (target.velocity - qd) + inertia * target.acceleration;
    motor.operating_point(requested, qd)
}

/// Stiff track speed loop, solved after the contacts of the step are known.
///
/// The belt + sprocket + rotor (inertia `inertia` J_b [kg·m²]) turned at ω [rad/s] during
/// the step of `dt` [s], and the ground gave it the angular impulse `load_impulse`
/// L = R Σ P·ê [N·m·s]. The loop asks for the torque that brings the belt to the target
/// speed ω* at the end of the step, τ_req = (J_b (ω* − ω) − L) / dt; the motor delivers
/// its operating point for τ_req at ω (current and voltage limits). Returns the operating
/// point and the belt speed after the step from J_b ω⁺ = J_b ω + τ dt + L, which is ω*
/// whenever the motor is not at a limit.
///
/// Why not the usual explicit loop (τ from the speed error, belt speed from the contact
/// reaction one step later): with the belts sticking to the ground, four tracks on one body
/// form a loop the solver makes infinitely stiff, and that update chatters at ±μN per track
/// (measured: docs/gait-tuning.md). Solved with this step's load the belts stay consistent;
/// only at a motor limit the belt speed falls back to the explicit momentum balance, then
/// bounded by the motor's torque.
pub fn track_drive(motor: &MotorParams, inertia: f64, speed_target: f64, speed: f64, load_impulse: f64, dt: f64) -> (OperatingPoint, f64) {
    let requested = (inertia * (speed_target - speed) - load_impulse) / dt;
    // The torque acts while the speed goes from ω to ω⁺: the operating point is taken at
    // the mean speed (ω + ω⁺)/2, so U I dt is the work τ (ω + ω⁺)/2 dt that changes the
    // belt's kinetic energy plus the Joule heat. ω⁺ depends on τ: a fixed point; each pass
    // shrinks the change of ω⁺ by at most dt (n K_t)(n K_emf) / (2 R J_b) (0.2 for Cricket's
    // tracks at 2 ms), so it converges to rounding in a few tens of passes.
    let mut op = motor.operating_point(requested, speed);
    let mut next = speed + (op.torque * dt + load_impulse) / inertia;
    for _ in 0..60 {
        op = motor.operating_point(requested, 0.5 * (speed + next));
        let again = speed + (op.torque * dt + load_impulse) / inertia;
        let done = (again - next).abs() <= 1e-13 * (1.0 + again.abs());
        next = again;
        if done {
            break;
        }
    }
    (op, next)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn motor() -> MotorParams {
        MotorParams {
            resistance_ohm: 0.5,
            torque_constant_nm_per_a: 0.02,
            back_emf_v_s_per_rad: 0.02,
            gear_ratio: 100.0,
            voltage_limit_v: 24.0,
            current_limit_a: 5.0,
        }
    }

    #[test]
    fn pd_law_and_limits() {
        let m = motor();
        // Small error: unsaturated, τ = kp e exactly, and U = K_emf ω + I R.
        let p = joint_drive(&m, 100.0, 5.0, &JointTarget::hold(0.01), 0.0, 0.0, 0.2);
        assert!((p.torque - 1.0).abs() < 1e-12);
        assert!((p.voltage - p.current * m.resistance_ohm).abs() < 1e-12);
        // Feed-forward adds M q̈.
        let t = JointTarget { position: 0.0, velocity: 0.0, acceleration: 2.0 };
        assert!((joint_drive(&m, 100.0, 5.0, &t, 0.0, 0.0, 0.2).torque - 0.4).abs() < 1e-12);
        // Large error: the current limit binds (torque limit n K_t I_max = 10 N·m).
        let p = joint_drive(&m, 100.0, 5.0, &JointTarget::hold(1.0), 0.0, 0.0, 0.2);
        assert!((p.torque - 10.0).abs() < 1e-12);
        // Track loop: reaches the target within one step when the motor can, and the
        // belt's momentum balance J ω⁺ = J ω + τ dt + L holds either way.
        let (p, next) = track_drive(&m, 0.01, 5.0, 4.99, -0.001, 0.002);
        assert!((next - 5.0).abs() < 1e-12);
        assert!((0.01 * next - (0.01 * 4.99 + p.torque * 0.002 - 0.001)).abs() < 1e-15);
        // Far from the target: current-limited (10 N·m), the speed only ramps.
        let (p, next) = track_drive(&m, 0.01, 20.0, 0.0, 0.0, 0.002);
        assert!((p.torque - 10.0).abs() < 1e-12 && (next - 2.0).abs() < 1e-12);
        // At speed the voltage limit binds, and the point still satisfies U = K_emf ω + I R.
        let (p, next) = track_drive(&m, 0.05, 20.0, 11.0, 0.0, 0.002);
        assert!(p.voltage <= m.voltage_limit_v + 1e-12);
        assert!((m.voltage(p.current, p.speed) - p.voltage).abs() < 1e-12);
        // Taken at the mean speed of the step.
        assert!((p.speed - 0.5 * (11.0 + next)).abs() < 1e-9);
    }
}
