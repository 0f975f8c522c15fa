//! Energy bookkeeping of the sim, for the checks and for the energy monitor.
//!
//! Per physics step of length dt, each motor at operating point (U, I, τ, ω) adds
//! - signed electrical energy U I dt (what the supply gives, negative when braking);
//! - the thesis's drawn energy (eq. 6.3): (max(τω, 0) + I² R) dt, braking not recovered;
//! - Joule heat I² R dt and mechanical work τ ω dt (U I = τ ω + I² R, eq. 4.4-4.5).
//! The contacts add the energy they dissipate, −Σ_c P_c · (v⁻_c + v⁺_c)/2, with P_c the
//! impulse on the robot at contact c and v⁻_c, v⁺_c the robot's surface velocity there (the
//! belt's included) at the start and the end of the step, relative to the ground: the work
//! of an impulse that takes a velocity from v⁻ to v⁺ (with only v⁺ or only v⁻ the sliding
//! phases of a leg motion were off by ±50 %, measured).
//!
//! The balance the checks close: signed electrical energy = Δ(kinetic + potential energy
//! of bodies, rotors and belts) + Joule heat + contact dissipation + residual. The residual
//! is what the integrator and the solver add or lose; the tests bound it.

use locomotion::motor::{OperatingPoint, drawn_power_from_measurement};

/// Running energy totals [J].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnergyLedger {
    /// ∫ U I dt over all motors.
    pub electrical_j: f64,
    /// ∫ (max(τω, 0) + I²R) dt over all motors: the thesis's consumption (eq. 6.3).
    pub drawn_j: f64,
    /// ∫ I² R dt.
    pub joule_j: f64,
    /// ∫ τ ω dt.
    pub mechanical_j: f64,
    /// −∫ Σ P·v over contacts.
    pub contact_dissipation_j: f64,
    /// Of `drawn_j`: the leg joints' part and the tracks' part.
    pub drawn_legs_j: f64,
    pub drawn_tracks_j: f64,
}

impl EnergyLedger {
    /// Add one motor's operating point held for `dt` [s]; `resistance_ohm` R [Ω].
    pub fn add_motor(&mut self, p: &OperatingPoint, resistance_ohm: f64, dt: f64, is_track: bool) {
        let ui = p.voltage * p.current;
        let joule = p.current * p.current * resistance_ohm;
        let drawn = drawn_power_from_measurement(p.voltage, p.current, resistance_ohm);
        self.electrical_j += ui * dt;
        self.joule_j += joule * dt;
        self.mechanical_j += p.torque * p.speed * dt;
        self.drawn_j += drawn * dt;
        if is_track {
            self.drawn_tracks_j += drawn * dt;
        } else {
            self.drawn_legs_j += drawn * dt;
        }
    }
}

/// Mechanical energy of the whole system at one instant [J].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MechanicalEnergy {
    /// Rigid bodies: ½ m v² + ½ ωᵀ I ω.
    pub bodies_kinetic_j: f64,
    /// Rotors of the leg motors, ½ n² J q̇², and of the belts, ½ J_b ω².
    pub rotors_kinetic_j: f64,
    /// m g z of every body (floor at z = 0).
    pub potential_j: f64,
}

impl MechanicalEnergy {
    pub fn total(&self) -> f64 {
        self.bodies_kinetic_j + self.rotors_kinetic_j + self.potential_j
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use locomotion::motor::MotorParams;

    #[test]
    fn electrical_is_mechanical_plus_joule_and_drawn_drops_braking() {
        let m = MotorParams {
            resistance_ohm: 0.4,
            torque_constant_nm_per_a: 0.03,
            back_emf_v_s_per_rad: 0.03,
            gear_ratio: 50.0,
            voltage_limit_v: 24.0,
            current_limit_a: 8.0,
        };
        let mut l = EnergyLedger::default();
        let drive = m.operating_point(3.0, 2.0);
        let brake = m.operating_point(-3.0, 2.0);
        l.add_motor(&drive, m.resistance_ohm, 0.01, false);
        l.add_motor(&brake, m.resistance_ohm, 0.01, true);
        assert!((l.electrical_j - (l.mechanical_j + l.joule_j)).abs() < 1e-12);
        // Equal and opposite mechanical work: signed electrical is only the Joule heat,
        // the thesis's drawn energy keeps the driving half.
        assert!(l.mechanical_j.abs() < 1e-12);
        assert!((l.drawn_j - (6.0 * 0.01 + l.joule_j)).abs() < 1e-12);
        assert!((l.drawn_legs_j + l.drawn_tracks_j - l.drawn_j).abs() < 1e-12);
    }
}
