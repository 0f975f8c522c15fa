//! One-wheel rolling model of a step negotiation, thesis chapter 4 (eq. 4.1-4.45).
//!
//! A wheel of radius r_w carrying a quarter of the vehicle, M, rolls at a desired speed ẋ_d
//! towards a step of height h at distance d, crosses the corner (rounded by an arc of radius
//! r_c = 0.01 h) and rolls on top. Point contacts are spring-dampers (eq. 4.9-4.11) with the
//! maximum-friction rule (4.12-4.13); the wheel's DC motor follows the voltage law (4.2,
//! 4.4-4.7) and the three other wheels push through the body (4.8). Stages (Fig. 4-2):
//! approach, corner (polar coordinates about the arc centre), top; their hand-overs
//! (4.30-4.39) and every contact change are events of an adaptive Dormand-Prince 5(4)
//! integration ([`crate::ode`]).
//!
//! Files: [`params`] (constants, errors), [`contact`] (contact and friction law),
//! [`stages`] (equations of motion of each stage), [`events`] (hand-over maps), [`run`]
//! (the driver, energy balance, trajectory).
//!
//! Output: the time to negotiate t_r [s], the drawn energy of eq. 6.3 [J] (of the modelled
//! wheel's motor, and of all four), an energy balance and the trajectory.
//!
//! Behaviour worth knowing when reading the chapter 6 maps:
//! - On flat ground (h = 0) the only rolling resistance of the model, the contact damper,
//!   does no work once the wheel has settled, so the steady state needs no torque: the
//!   voltage law settles at v = K_p ẋ_d / (K_p + n K_emf/(r_w − M g/k)), below ẋ_d, and the
//!   energy drawn is the Joule heat of the first transient (the motor brakes the wheel from
//!   ẋ_d down to that speed; braking power is not recovered, eq. 4.6).
//! - A step higher than the rolling radius is climbed by friction on the riser: the other
//!   wheels press the wheel against it and its spin drives it up, sliding. This needs the
//!   wheel torque to lift the wheel's own load, τ/(r_w − M g/k) > M g (see the motor in
//!   `params/rolling.yaml`).
//! - Where the thesis's Fig. 6-3 shows t_r falling as the desired speed rises, this model
//!   agrees only for steps the wheel rolls over (h below the rolling radius). On higher
//!   steps the wheel hits the riser square on and rebounds (the contact is a spring-damper
//!   with 0.2 of critical damping, a restitution of about 0.5), and a faster approach
//!   rebounds further and climbs later: t_r grows with speed there, while the energy still
//!   grows with speed and with height. Nothing was tuned to change this.

pub mod contact;
pub mod events;
pub mod params;
pub mod run;
pub mod stages;

pub use params::{RollingError, RollingParams};
pub use run::{EnergyBalance, Handover, RollingRun, Sample, simulate};
pub use stages::Stage;

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> RollingParams {
        RollingParams::load_default().expect("params/rolling.yaml")
    }

    #[test]
    fn energy_balance_closes_within_one_percent() {
        let p = params();
        for (h, v) in [(0.0, 4.0), (0.03, 3.0), (0.08, 5.0), (0.15, 4.0), (0.25, 3.0), (0.392, 5.0)] {
            let r = simulate(&p, h, v, false).unwrap();
            let b = r.balance;
            assert!(b.relative_error() < 0.01, "h = {h}, v = {v}: {b:?}");
            // And the dissipations are all dissipations.
            assert!(b.damper >= 0.0 && b.friction >= 0.0 && b.resistance >= 0.0);
        }
    }

    #[test]
    fn flat_ground_is_the_closed_form_motor_transient() {
        // h = 0: rolling without slip, (M + I/ρ²) ẍ = −4 τ/ρ with τ from eq. 4.2 and 4.7 is a
        // first-order system: v relaxes from ẋ_d to v_ss = K_p ẋ_d/(K_p + K_e/ρ) with time
        // constant T = (M + I/ρ²) ρ R / (4 K (K_p + K_e/ρ)), K = n K_t = n K_emf, and the
        // energy drawn is the Joule heat R ∫ I² dt (the torque brakes, so f(τω) = 0).
        // The closed form is for a driver that never limits the current.
        let mut p = params();
        p.motor.current_limit_a = 1e3;
        let v0 = 3.0;
        let r = simulate(&p, 0.0, v0, true).unwrap();
        let rho = p.rolling_radius();
        let k = p.motor.joint_torque_constant();
        let ke = p.motor.joint_back_emf_constant();
        let kp = p.speed_gain_v_s_per_m;
        let res = p.motor.resistance_ohm;
        let v_ss = kp * v0 / (kp + ke / rho);
        let m_eff = p.mass_kg + p.wheel_inertia_kg_m2 / (rho * rho);
        let tc = m_eff * rho * res / (4.0 * k * (kp + ke / rho));
        // The run must not hit the current limit for the closed form to hold.
        assert!(k * ke * v0 / rho / res / k < p.motor.current_limit_a);
        for s in r.trajectory.iter().filter(|s| s.t > 0.2 * tc) {
            let want = v_ss + (v0 - v_ss) * (-s.t / tc).exp();
            assert!((s.vx - want).abs() < 2e-3 * v0, "t = {}: v = {} vs {want}", s.t, s.vx);
            assert!(s.vy.abs() < 1e-3 && (s.y - rho).abs() < 1e-5, "{s:?}");
        }
        // Joule energy: I = τ/K, τ = (K/R)(K_p + K_e/ρ)(v − v_ss) ⇒ E = R (c (v0 − v_ss))² T/2 (1 − e^{−2t/T}).
        let c = (kp + ke / rho) / res;
        let e_closed = res * (c * (v0 - v_ss)).powi(2) * tc / 2.0 * (1.0 - (-2.0 * r.time / tc).exp());
        assert!((r.energy - e_closed).abs() < 0.02 * e_closed, "{} vs {e_closed}", r.energy);
        assert_eq!(r.max_stage, Stage::Approach);
    }

    #[test]
    fn converged_halving_tolerances_moves_results_little() {
        let p = params();
        let mut fine = p.clone();
        fine.rtol /= 2.0;
        fine.atol /= 2.0;
        for (h, v) in [(0.06, 4.0), (0.3, 3.5)] {
            let a = simulate(&p, h, v, false).unwrap();
            let b = simulate(&fine, h, v, false).unwrap();
            assert!((a.time - b.time).abs() < 1e-3 * b.time, "t_r {} vs {}", a.time, b.time);
            assert!((a.energy - b.energy).abs() < 1e-3 * b.energy, "E {} vs {}", a.energy, b.energy);
        }
    }

    #[test]
    fn hand_overs_are_continuous() {
        let p = params();
        for (h, v) in [(0.05, 4.0), (0.2, 4.0), (0.392, 3.0)] {
            let r = simulate(&p, h, v, false).unwrap();
            assert!(r.handovers.len() >= 2, "h = {h}: {:?}", r.handovers);
            assert_eq!(r.max_stage, Stage::Top);
            for ho in &r.handovers {
                for i in 0..6 {
                    assert!((ho.before[i] - ho.after[i]).abs() < 1e-9, "h = {h} {ho:?}");
                }
                // On a low step the first hand-over is the first touch of the arc: the damper's
                // c δ̇ starts there, so only position and velocity are continuous.
                if r.low_step && ho.from == Stage::Approach {
                    continue;
                }
                for i in 0..3 {
                    let scale = ho.accel_before[i].abs().max(1.0);
                    assert!((ho.accel_before[i] - ho.accel_after[i]).abs() < 1e-6 * scale, "h = {h} {ho:?}");
                }
            }
        }
    }

    #[test]
    fn low_steps_go_straight_to_stage_two() {
        let p = params();
        let limit = p.rolling_radius() / (1.0 - p.corner_radius_per_height);
        for f in [0.2, 0.6, 0.95] {
            let low = simulate(&p, f * limit, 4.0, false).unwrap();
            assert!(low.low_step && !low.touched_riser, "h = {}", f * limit);
            assert_eq!((low.handovers[0].from, low.handovers[0].to), (Stage::Approach, Stage::Corner));
        }
        for f in [1.05, 1.5, 3.0] {
            let high = simulate(&p, f * limit, 4.0, false).unwrap();
            assert!(!high.low_step && high.touched_riser, "h = {}", f * limit);
        }
    }

    #[test]
    fn rolling_energy_trends_of_fig_6_3_and_6_5() {
        let p = params();
        // Fixed height: a faster desired speed costs more energy (Fig. 6-3), and on a low
        // step (rolled over, not climbed) it also takes less time.
        for h in [0.05, 0.1, 0.3, 0.392] {
            let runs: Vec<_> = [3.0, 4.0, 5.0].iter().map(|&v| simulate(&p, h, v, false).unwrap()).collect();
            for w in runs.windows(2) {
                assert!(w[1].energy > w[0].energy, "h = {h}: E {} then {}", w[0].energy, w[1].energy);
                if h < p.rolling_radius() {
                    assert!(w[1].time < w[0].time, "h = {h}: t_r {} then {}", w[0].time, w[1].time);
                }
            }
        }
        // Fixed speed: a higher step costs more energy (Fig. 6-5).
        for v in [3.0, 5.0] {
            let e: Vec<f64> = [0.0, 0.05, 0.15, 0.25, 0.392].iter().map(|&h| simulate(&p, h, v, false).unwrap().energy).collect();
            assert!(e.windows(2).all(|w| w[1] > w[0]), "v = {v}: {e:?}");
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let p = params();
        assert!(matches!(simulate(&p, -0.1, 4.0, false), Err(RollingError::BadHeight(..))));
        assert!(matches!(simulate(&p, f64::NAN, 4.0, false), Err(RollingError::BadHeight(..))));
        assert!(matches!(simulate(&p, 1.0, 4.0, false), Err(RollingError::BadHeight(..))));
        assert!(matches!(simulate(&p, 0.1, 9.0, false), Err(RollingError::BadSpeed(..))));
        let mut q = p.clone();
        q.mass_kg = 0.0;
        let e = simulate(&q, 0.1, 4.0, false).unwrap_err();
        assert!(matches!(e, RollingError::BadParam { field: "mass_kg", .. }), "{e}");
        assert!(!e.to_string().contains('\n'));
        let mut q = p.clone();
        q.friction_dynamic = 2.0;
        assert!(matches!(simulate(&q, 0.1, 4.0, false), Err(RollingError::BadParam { .. })));
    }
}
