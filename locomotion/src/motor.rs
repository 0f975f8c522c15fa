//! Brushed DC motor behind a gearbox, and the energy it draws (thesis eq. 4.3-4.7, 6.1-6.3).
//!
//! All quantities are on the joint (output) side of the gearbox: a motor with shaft torque
//! constant `k_t` and gear ratio `n` gives joint torque `τ = n k_t I`, and its shaft speed is
//! `n ω` for joint speed `ω`. Gear losses are not modelled (the thesis has none); the gearbox
//! only scales torque and speed. Signs: positive current drives positive torque.

use serde::{Deserialize, Serialize};

/// Constants of one motor + gearbox. Values live in `params/motors.yaml`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorParams {
    /// Armature resistance R_a [Ω].
    pub resistance_ohm: f64,
    /// Torque constant of the motor shaft K_t [N·m/A].
    pub torque_constant_nm_per_a: f64,
    /// Back-EMF constant of the motor shaft K_emf [V·s/rad] (equal to K_t in SI units for an
    /// ideal motor).
    pub back_emf_v_s_per_rad: f64,
    /// Gear ratio n (motor turns per output turn) [-].
    pub gear_ratio: f64,
    /// Largest |U_a| the driver can apply [V].
    pub voltage_limit_v: f64,
    /// Largest |I_a| the driver allows [A].
    pub current_limit_a: f64,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("motor parameter `{field}` = {value}: {why}")]
pub struct MotorParamError {
    pub field: &'static str,
    pub value: f64,
    pub why: &'static str,
}

impl MotorParams {
    /// Every constant finite and strictly positive.
    pub fn validate(&self) -> Result<(), MotorParamError> {
        for (field, value) in [
            ("resistance_ohm", self.resistance_ohm),
            ("torque_constant_nm_per_a", self.torque_constant_nm_per_a),
            ("back_emf_v_s_per_rad", self.back_emf_v_s_per_rad),
            ("gear_ratio", self.gear_ratio),
            ("voltage_limit_v", self.voltage_limit_v),
            ("current_limit_a", self.current_limit_a),
        ] {
            if !value.is_finite() || value <= 0.0 {
                return Err(MotorParamError { field, value, why: "must be finite and > 0" });
            }
        }
        Ok(())
    }

    /// Joint-side torque per ampere, n K_t [N·m/A].
    pub fn joint_torque_constant(&self) -> f64 {
        self.gear_ratio * self.torque_constant_nm_per_a
    }

    /// Joint-side back-EMF per joint speed, n K_emf [V·s/rad].
    pub fn joint_back_emf_constant(&self) -> f64 {
        self.gear_ratio * self.back_emf_v_s_per_rad
    }

    /// Joint speed at which the back-EMF equals the voltage limit, U_max / (n K_emf) [rad/s]:
    /// the fastest the motor turns the joint, unloaded.
    pub fn no_load_speed(&self) -> f64 {
        self.voltage_limit_v / self.joint_back_emf_constant()
    }

    /// Largest joint torque the current limit allows [N·m].
    pub fn torque_limit(&self) -> f64 {
        self.joint_torque_constant() * self.current_limit_a
    }

    /// Armature current for a joint torque, eq. 4.5 / 6.1: I = τ / (n K_t) [A].
    pub fn current_for_torque(&self, joint_torque: f64) -> f64 {
        joint_torque / self.joint_torque_constant()
    }

    /// Armature voltage, eq. 4.4: U = K_emf θ̇ + I R, with θ̇ = n ω [V].
    pub fn voltage(&self, current: f64, joint_speed: f64) -> f64 {
        self.joint_back_emf_constant() * joint_speed + current * self.resistance_ohm
    }

    /// Joint torque for an applied voltage, eq. 4.7: τ = n K_t (U − K_emf θ̇) / R [N·m].
    pub fn torque_for_voltage(&self, voltage: f64, joint_speed: f64) -> f64 {
        self.joint_torque_constant() * (voltage - self.joint_back_emf_constant() * joint_speed) / self.resistance_ohm
    }

    /// The operating point the driver can deliver for a requested joint torque at a joint
    /// speed: the current is clamped to ±`current_limit_a`, then the voltage to
    /// ±`voltage_limit_v` (which lowers the current again). The returned torque is the one
    /// the motor really applies, and `voltage`/`current` are the same numbers.
    pub fn operating_point(&self, requested_torque: f64, joint_speed: f64) -> OperatingPoint {
        let mut current = self.current_for_torque(requested_torque).clamp(-self.current_limit_a, self.current_limit_a);
        let mut voltage = self.voltage(current, joint_speed);
        if voltage.abs() > self.voltage_limit_v {
            voltage = voltage.clamp(-self.voltage_limit_v, self.voltage_limit_v);
            current = (voltage - self.joint_back_emf_constant() * joint_speed) / self.resistance_ohm;
            current = current.clamp(-self.current_limit_a, self.current_limit_a);
        }
        OperatingPoint { torque: current * self.joint_torque_constant(), current, voltage, speed: joint_speed }
    }

    /// Power drawn by the thesis's rule, eq. 6.3: f(τω) + τ² R / (n K_t)² [W], where
    /// f(x) = max(x, 0): braking (negative mechanical power) is not recovered.
    pub fn drawn_power(&self, joint_torque: f64, joint_speed: f64) -> f64 {
        let i = self.current_for_torque(joint_torque);
        counted_mechanical_power_w(joint_torque * joint_speed) + i * i * self.resistance_ohm
    }
}

/// What a motor applies at one instant: joint torque [N·m], current [A], voltage [V] and
/// joint speed [rad/s], all consistent with eq. 4.4-4.5.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OperatingPoint {
    pub torque: f64,
    pub current: f64,
    pub voltage: f64,
    pub speed: f64,
}

/// The mechanical power a motor is charged for, eq. 6.3's f(τω) = max(τω, 0) [W]: a DC motor
/// does not store the energy of braking.
pub fn counted_mechanical_power_w(mechanical_w: f64) -> f64 {
    mechanical_w.max(0.0)
}

/// Power drawn from measured armature voltage U [V] and current I [A], by eq. 4.6 / 6.2:
/// the mechanical part U I − I² R = K_emf θ̇ I = τ θ̇ counts only when positive, the Joule
/// part I² R always [W]. This is what the energy monitor integrates (thesis 3.3.2: energy is
/// measured from the motors' voltage and current).
pub fn drawn_power_from_measurement(voltage: f64, current: f64, resistance_ohm: f64) -> f64 {
    let joule = current * current * resistance_ohm;
    let mechanical = voltage * current - joule;
    counted_mechanical_power_w(mechanical) + joule
}

/// Energy integral ∫ P dt over timestamped power samples, by the trapezoidal rule.
/// A sample whose time does not advance is ignored (its power still becomes the new left
/// end), so a repeated or backwards stamp never adds negative or infinite energy.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EnergyIntegrator {
    last: Option<(f64, f64)>,
    energy_j: f64,
}

impl EnergyIntegrator {
    pub fn new() -> Self {
        Self::default()
    }

    /// Add a sample of power `power_w` [W] at time `t_s` [s]. Returns false (and adds
    /// nothing) when the time is not after the previous sample's.
    pub fn add(&mut self, t_s: f64, power_w: f64) -> bool {
        match self.last {
            Some((t0, p0)) if t_s > t0 => {
                self.energy_j += 0.5 * (p0 + power_w) * (t_s - t0);
                self.last = Some((t_s, power_w));
                true
            }
            Some(_) => false,
            None => {
                self.last = Some((t_s, power_w));
                true
            }
        }
    }

    /// Energy so far [J].
    pub fn energy(&self) -> f64 {
        self.energy_j
    }

    /// Time of the last accepted sample [s].
    pub fn last_time(&self) -> Option<f64> {
        self.last.map(|(t, _)| t)
    }

    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

/// Whether a motor is at its driver's current limit. [`MotorParams::operating_point`] clamps
/// the current to the limit exactly, so "at" is equality within 1 nA; a voltage-limited
/// motor (lower current) is not counted.
pub fn at_current_limit(current_a: f64, limit_a: f64) -> bool {
    current_a.abs() >= limit_a - 1e-9
}

/// How hard one motor was driven over a run: its largest |I_a| [A] and the time [s] it spent
/// at the driver's current limit (issue 16: a gait must not rely on a saturated leg motor).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotorUse {
    pub name: String,
    pub current_limit_a: f64,
    pub peak_current_a: f64,
    pub at_limit_s: f64,
}

/// Every motor's [`MotorUse`] over a run, fed one set of currents per time step.
#[derive(Debug, Clone, PartialEq)]
pub struct MotorUseLog {
    motors: Vec<MotorUse>,
    any_at_limit_s: f64,
    logged_s: f64,
}

impl MotorUseLog {
    /// Motors by name and current limit [A], in the order [`Self::record`] is given them.
    pub fn new(motors: impl IntoIterator<Item = (String, f64)>) -> Self {
        let motors = motors
            .into_iter()
            .map(|(name, current_limit_a)| MotorUse { name, current_limit_a, peak_current_a: 0.0, at_limit_s: 0.0 })
            .collect();
        Self { motors, any_at_limit_s: 0.0, logged_s: 0.0 }
    }

    /// One time step of `dt_s` [s] in which the motors drew `currents_a` [A] (in the order of
    /// [`Self::new`]; extra values are ignored, missing ones leave their motors unchanged).
    pub fn record(&mut self, currents_a: impl IntoIterator<Item = f64>, dt_s: f64) {
        let mut any = false;
        for (m, i) in self.motors.iter_mut().zip(currents_a) {
            m.peak_current_a = m.peak_current_a.max(i.abs());
            if at_current_limit(i, m.current_limit_a) {
                m.at_limit_s += dt_s;
                any = true;
            }
        }
        if any {
            self.any_at_limit_s += dt_s;
        }
        self.logged_s += dt_s;
    }

    pub fn motors(&self) -> &[MotorUse] {
        &self.motors
    }

    /// Time [s] at least one motor was at its limit.
    pub fn any_at_limit_s(&self) -> f64 {
        self.any_at_limit_s
    }

    /// Time [s] recorded so far.
    pub fn logged_s(&self) -> f64 {
        self.logged_s
    }

    /// The motor (of those `which` accepts by name) at its limit for the largest share of the
    /// recorded time, with that share [-]; `None` when none is accepted or nothing was recorded.
    pub fn most_saturated(&self, which: impl Fn(&str) -> bool) -> Option<(&MotorUse, f64)> {
        if self.logged_s <= 0.0 {
            return None;
        }
        self.motors
            .iter()
            .filter(|m| which(&m.name))
            .max_by(|a, b| a.at_limit_s.total_cmp(&b.at_limit_s))
            .map(|m| (m, m.at_limit_s / self.logged_s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn motor() -> MotorParams {
        MotorParams {
            resistance_ohm: 0.3,
            torque_constant_nm_per_a: 0.03,
            back_emf_v_s_per_rad: 0.03,
            gear_ratio: 100.0,
            voltage_limit_v: 24.0,
            current_limit_a: 10.0,
        }
    }

    #[test]
    fn voltage_law_and_torque_law_invert_each_other() {
        let m = motor();
        for (tau, w) in [(1.0, 0.5), (-2.0, 1.0), (0.0, -3.0), (15.0, 0.0)] {
            let i = m.current_for_torque(tau);
            let u = m.voltage(i, w);
            assert!((m.torque_for_voltage(u, w) - tau).abs() < 1e-12);
        }
    }

    #[test]
    fn measured_power_equals_thesis_power() {
        // U I with braking removed must equal f(τω) + τ²R/K_t² (eq. 6.3) at any point.
        let m = motor();
        for (tau, w) in [(1.0, 0.5), (-2.0, 1.0), (2.0, -1.0), (-1.0, -1.0), (0.0, 2.0)] {
            let i = m.current_for_torque(tau);
            let u = m.voltage(i, w);
            let a = drawn_power_from_measurement(u, i, m.resistance_ohm);
            let b = m.drawn_power(tau, w);
            assert!((a - b).abs() < 1e-12, "{tau} {w}: {a} vs {b}");
        }
    }

    #[test]
    fn limits_hold_and_stay_consistent() {
        let m = motor();
        let p = m.operating_point(1000.0, 0.0);
        assert_eq!(p.current, m.current_limit_a);
        // At high speed the voltage limit binds; the point still satisfies U = K_emf θ̇ + I R.
        let p = m.operating_point(30.0, 7.0);
        assert!(p.voltage.abs() <= m.voltage_limit_v + 1e-12);
        assert!((m.voltage(p.current, p.speed) - p.voltage).abs() < 1e-12);
        assert!((p.torque - p.current * m.joint_torque_constant()).abs() < 1e-12);
    }

    #[test]
    fn trapezoid_is_exact_for_linear_power_and_ignores_backwards_stamps() {
        let mut e = EnergyIntegrator::new();
        for k in 0..=10 {
            let t = k as f64 * 0.1;
            assert!(e.add(t, 2.0 + 3.0 * t));
        }
        assert!(!e.add(0.5, 100.0));
        // ∫0^1 (2 + 3t) dt = 3.5
        assert!((e.energy() - 3.5).abs() < 1e-12);
    }

    #[test]
    fn validation_rejects_nan_and_nonpositive() {
        let mut m = motor();
        m.resistance_ohm = f64::NAN;
        assert!(m.validate().is_err());
        m.resistance_ohm = 0.0;
        assert_eq!(m.validate().unwrap_err().field, "resistance_ohm");
    }

    #[test]
    fn motor_use_counts_the_time_a_torque_ramp_spends_at_the_current_limit() {
        // The request ramps from 0 to twice the stall torque over 1 s at standstill: the
        // current is clamped from t = 0.5 s on (closed form), so 0.5 s at the limit; a motor
        // asked a tenth as much never saturates and peaks at its own I = tau / (n K_t).
        let m = motor();
        let tau_max = m.joint_torque_constant() * m.current_limit_a;
        let mut log = MotorUseLog::new([("a".to_string(), m.current_limit_a), ("b".to_string(), m.current_limit_a)]);
        let (n, dt) = (10_000, 1e-4);
        for k in 0..n {
            let tau = 2.0 * tau_max * (k as f64 + 0.5) / n as f64;
            let (a, b) = (m.operating_point(tau, 0.0), m.operating_point(-0.1 * tau, 0.0));
            log.record([a.current, b.current], dt);
        }
        let [a, b] = log.motors() else { panic!("two motors") };
        assert!((a.at_limit_s - 0.5).abs() <= 1.5 * dt, "{a:?}");
        assert_eq!(a.peak_current_a, m.current_limit_a);
        assert_eq!(b.at_limit_s, 0.0);
        assert!((b.peak_current_a - 0.2 * m.current_limit_a).abs() < 1e-3, "{b:?}");
        assert!((log.any_at_limit_s() - a.at_limit_s).abs() < 1e-12 && (log.logged_s() - 1.0).abs() < 1e-9);
        let (worst, share) = log.most_saturated(|_| true).unwrap();
        assert_eq!(worst.name, "a");
        assert!((share - 0.5).abs() < 2e-4);
        assert!(log.most_saturated(|n| n == "b").is_some_and(|(_, s)| s == 0.0));
        // Voltage-limited at speed: less than the limit current, not counted.
        let v = m.operating_point(30.0, 7.5);
        assert!(v.current.abs() < m.current_limit_a && !at_current_limit(v.current, m.current_limit_a));
        assert!(MotorUseLog::new([]).most_saturated(|_| true).is_none());
    }
}
