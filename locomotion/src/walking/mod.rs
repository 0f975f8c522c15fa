//! Walking model of thesis 5.2: the 3-link leg with a wheel (Table 5-2) climbing a step with
//! the peristaltic gait ([`gait`]), joint paths from inverse kinematics ([`ik`]) and quintics
//! (eq. 5.41-5.52), joint torques from the DeNOC inverse dynamics
//! ([`crate::dynamics::inverse_dynamics`], eq. 5.28-5.33) and the energy of every motor by
//! eq. 6.3, E = ∫ f(τ θ̇) + τ² R / K_t² dt, for a given cycle duration t_w (chapter 6 sets
//! t_w = t_r of the rolling model).
//!
//! Motors: every joint is `motor.leg` (`params/motors.yaml`). The model's wheel stands for
//! Cricket's track segment, which the ankle (a leg joint, Table 7-1) joins to the shank: in
//! the body moving phase the leg pivots about the planted segment, and that pivot torque is
//! the ankle motor's. (With the track drive, `motor.track`, 26:1, holding it instead, its
//! Joule heat alone was 200 W and dominated every cycle.) The energy is what eq. 6.3 gives for the torques the motion needs;
//! as in the thesis the motors' limits do not cut it, but [`WalkingRun::within_limits`] says
//! whether the real motors could deliver it (at the chapter 6 times, well under a second,
//! they cannot: the leg motor's no-load speed is 5.1 rad/s).
//!
//! Why walking energy first falls and then rises as t_w shortens (Fig. 6-6): a slow cycle
//! holds the leg and body against gravity for long, and the Joule heat of the holding
//! current grows with t_w; a fast one needs inertial torques that grow like 1/t_w², whose
//! Joule heat grows like 1/t_w³. (The thesis names back-EMF: in eq. 6.3 back-EMF is what
//! makes the mechanical term τ θ̇ part of the electrical energy.)
//!
//! Where this model departs from Fig. 6-4 (energy rising with height at equal time): for
//! cycles shorter than about a second, low steps cost more than middle ones. Position 3 is
//! one r_w past the riser for every height, so over a low step the leg reaches 5.7 r_w of its
//! 6 r_w length, close to stretched, where the Jacobian is near singular and the joint rates
//! and inertial torques of a fast cycle are large. Over slow cycles gravity dominates and
//! the energy rises with height, as in the thesis.

pub mod gait;
pub mod ik;
pub mod params;

use nalgebra::Vector3;

pub use gait::GaitPlan;
pub use params::{WalkingError, WalkingParams};

use crate::chains::walking_leg::WalkingLegParams;
use crate::dynamics::{DynamicsWorkspace, inverse_dynamics};
use crate::model::SerialChain;
use crate::motor::MotorParams;
use crate::params::{ParamSet, load_default};

/// Segments of the leg cycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Segment {
    /// Wheel stepping phase, position 1 → 2.
    Lift = 0,
    /// Wheel stepping phase, position 2 → 3.
    Forward = 1,
    /// Body moving phase.
    Body = 2,
}

/// One sample of a walking run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WalkingSample {
    /// Time from the cycle start [s].
    pub t: f64,
    pub segment: Segment,
    /// Joint angles [rad], rates [rad/s], torques [N m] of the segment's chain (stepping:
    /// hip, knee, wheel; body: ankle, knee, hip).
    pub q: [f64; 3],
    pub qd: [f64; 3],
    pub tau: [f64; 3],
    /// Drawn power of all the leg's motors, eq. 6.3 [W].
    pub power: f64,
    /// Wheel centre and hip in the frame G [m].
    pub wheel: [f64; 2],
    pub hip: [f64; 2],
}

/// Result of one leg cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct WalkingRun {
    pub height: f64,
    /// Cycle duration t_w [s].
    pub time: f64,
    /// Drawn energy of the leg's motors over the cycle, eq. 6.3 [J].
    pub energy: f64,
    /// Per segment (lift, forward, body) [J].
    pub segment_energy: [f64; 3],
    /// ∫ Σ τ θ̇ dt over the cycle (signed mechanical work of the joints) [J].
    pub mechanical_work: f64,
    /// Largest |τ| [N m] and |θ̇| [rad/s] asked of hip, knee or ankle, and largest |τ| of the
    /// wheel joint in the stepping phase (it carries the wheel's inertia).
    pub peak_leg_torque: f64,
    pub peak_leg_speed: f64,
    pub peak_wheel_torque: f64,
    /// Could the motors deliver every sample (torque within the current limit, voltage
    /// K_emf θ̇ + I R within the voltage limit)?
    pub within_limits: bool,
    /// Smallest clearance between wheel and step during the stepping phase [m].
    pub min_clearance: f64,
    pub plan: GaitPlan,
    pub trajectory: Vec<WalkingSample>,
}

/// The leg, its gait parameters and motors.
#[derive(Debug, Clone)]
pub struct WalkingModel {
    pub gait: WalkingParams,
    pub leg: WalkingLegParams,
    pub leg_motor: MotorParams,
    stepping_chain: SerialChain,
    body_chain: SerialChain,
}

impl WalkingModel {
    pub fn new(gait: WalkingParams, leg: WalkingLegParams, leg_motor: MotorParams) -> Result<Self, WalkingError> {
        gait.validate()?;
        leg_motor.validate()?;
        Ok(WalkingModel { stepping_chain: leg.chain(), body_chain: gait::body_chain(&leg, gait.body_share_mass_kg), gait, leg, leg_motor })
    }

    /// From `params/walking.yaml`, `params/walking_leg.yaml` and `params/motors.yaml`.
    pub fn load_default() -> Result<Self, WalkingError> {
        let mut gait: WalkingParams = load_default("walking.yaml", "/cricket")?.section("walking")?;
        gait.gravity_m_per_s2 = crate::params::gravity_m_s2()?;
        let leg = WalkingLegParams::load_default()?;
        let motors: ParamSet = load_default("motors.yaml", "/cricket")?;
        Self::new(gait, leg, motors.section("motor.leg")?)
    }

    /// One leg cycle over a step of height `height` [m] in `t_w` seconds; with `record`,
    /// every sample is kept.
    pub fn simulate(&self, height: f64, t_w: f64, record: bool) -> Result<WalkingRun, WalkingError> {
        if !height.is_finite() || height < 0.0 {
            return Err(WalkingError::BadHeight(height));
        }
        if !t_w.is_finite() || t_w <= 0.0 {
            return Err(WalkingError::BadTime(t_w));
        }
        let g = &self.gait;
        let plan = gait::plan(&self.leg, g, height)?;
        let t_step = t_w * g.stepping_time_share;
        let durations = [t_step * g.lift_time_share, t_step * (1.0 - g.lift_time_share), t_w - t_step];
        let gravity = Vector3::new(0.0, 0.0, -g.gravity_m_per_s2);
        let (l1, l2) = (self.leg.link1_length(), self.leg.link2_length());
        let rw = self.leg.wheel_radius_m;
        let mut run = WalkingRun {
            height,
            time: t_w,
            energy: 0.0,
            segment_energy: [0.0; 3],
            mechanical_work: 0.0,
            peak_leg_torque: 0.0,
            peak_leg_speed: 0.0,
            peak_wheel_torque: 0.0,
            within_limits: true,
            min_clearance: f64::INFINITY,
            plan,
            trajectory: vec![],
        };
        let mut ws_step = DynamicsWorkspace::new(&self.stepping_chain)?;
        let mut ws_body = DynamicsWorkspace::new(&self.body_chain)?;
        let mut t0 = 0.0;
        for (si, seg) in [Segment::Lift, Segment::Forward, Segment::Body].into_iter().enumerate() {
            let dur = durations[si];
            let (chain, ws, motors, line) = match seg {
                Segment::Lift | Segment::Forward => {
                    (&self.stepping_chain, &mut ws_step, [self.leg_motor; 3], gait::Line::new(plan.wheel[si], plan.wheel[si + 1], dur)?)
                }
                Segment::Body => (&self.body_chain, &mut ws_body, [self.leg_motor; 3], gait::Line::new(plan.hip_start, plan.hip_end, dur)?),
            };
            let n = g.samples_per_segment;
            let h = dur / n as f64;
            let (mut e_seg, mut w_seg) = (0.0, 0.0);
            for k in 0..=n {
                let t = k as f64 * h;
                let [pos, vel, acc] = line.at(t)?;
                let (q, qd, qdd) = match seg {
                    // Stepping: the wheel centre follows the line; hip and knee from the IK, the
                    // wheel joint holds still.
                    Segment::Lift | Segment::Forward => {
                        let rel = [pos[0] - plan.hip_start[0], pos[1] - plan.hip_start[1]];
                        let q = ik::inverse_branch(l1, l2, rel[0], rel[1], plan.knee_sign)?;
                        let (qd, qdd) = ik::rates(l1, l2, q, vel, acc);
                        ([q[0], q[1], 0.0], [qd[0], qd[1], 0.0], [qdd[0], qdd[1], 0.0])
                    }
                    // Body: the hip follows the line, the wheel stands still; the reversed
                    // chain's angles (ankle, knee, hip) keep the body level.
                    Segment::Body => {
                        let w = plan.wheel[2];
                        let rel = [w[0] - pos[0], w[1] - pos[1]];
                        let q = ik::inverse_branch(l1, l2, rel[0], rel[1], plan.knee_sign)?;
                        let (qd, qdd) = ik::rates(l1, l2, q, [-vel[0], -vel[1]], [-acc[0], -acc[1]]);
                        (gait::reversed(q), gait::reversed(qd), gait::reversed(qdd))
                    }
                };
                let tau = inverse_dynamics(chain, ws, &q, &qd, &qdd, gravity, None)?;
                let tau = [tau[0], tau[1], tau[2]];
                let mut power = 0.0;
                let mut work = 0.0;
                for j in 0..3 {
                    let m = &motors[j];
                    power += m.drawn_power(tau[j], qd[j]);
                    work += tau[j] * qd[j];
                    let u = m.voltage(m.current_for_torque(tau[j]), qd[j]);
                    if tau[j].abs() > m.torque_limit() * (1.0 + 1e-12) || u.abs() > m.voltage_limit_v {
                        run.within_limits = false;
                    }
                    let is_wheel = seg != Segment::Body && j == 2;
                    if is_wheel {
                        run.peak_wheel_torque = run.peak_wheel_torque.max(tau[j].abs());
                    } else {
                        run.peak_leg_torque = run.peak_leg_torque.max(tau[j].abs());
                        run.peak_leg_speed = run.peak_leg_speed.max(qd[j].abs());
                    }
                }
                // Simpson weights 1, 4, 2, ..., 4, 1.
                let wk = if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                e_seg += wk * power;
                w_seg += wk * work;
                let (wheel, hip) = match seg {
                    Segment::Lift | Segment::Forward => {
                        run.min_clearance = run.min_clearance.min(gait::step_clearance(pos, self.leg.step_distance(), height, rw));
                        (pos, plan.hip_start)
                    }
                    Segment::Body => (plan.wheel[2], pos),
                };
                if record {
                    run.trajectory.push(WalkingSample { t: t0 + t, segment: seg, q, qd, tau, power, wheel, hip });
                }
            }
            run.segment_energy[si] = e_seg * h / 3.0;
            run.mechanical_work += w_seg * h / 3.0;
            t0 += dur;
        }
        run.energy = run.segment_energy.iter().sum();
        Ok(run)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> WalkingModel {
        WalkingModel::load_default().expect("params")
    }

    #[test]
    fn joint_work_equals_the_potential_energy_gained() {
        // Rest to rest, so Σ ∫ τ θ̇ dt over the cycle is the potential energy gained: the leg
        // (links 1, 2, wheel) and the body share end h higher (the leg has its start shape
        // again, translated by (d + r_w − x_hip... , h)). An independent check of the inverse
        // dynamics, the quintics and the integration together.
        let m = model();
        let g = m.gait.gravity_m_per_s2;
        let leg_mass = m.leg.link1_mass_kg + m.leg.link2_mass_kg + m.leg.wheel_mass_kg;
        for h in [0.0, 0.1, 0.196, 0.392] {
            let r = m.simulate(h, 2.0, false).unwrap();
            let want = (leg_mass + m.gait.body_share_mass_kg) * g * h;
            assert!((r.mechanical_work - want).abs() < 1e-4 * want.max(1.0), "h = {h}: {} vs {want}", r.mechanical_work);
        }
    }

    #[test]
    fn static_torques_are_the_moments_of_the_weights() {
        // Long cycle: the torques at the start are the gravity moments about the joints,
        // computed here by hand from the link centres of position 1.
        let m = model();
        let r = m.simulate(0.2, 1e3, true).unwrap();
        let s = r.trajectory[0];
        let (l1, l2) = (m.leg.link1_length(), m.leg.link2_length());
        let q = [s.q[0], s.q[1]];
        let knee_x = -l1 * q[0].sin();
        let c1x = knee_x / 2.0;
        let wheel_x = ik::forward(l1, l2, q)[0];
        let c2x = (knee_x + wheel_x) / 2.0;
        let g = m.gait.gravity_m_per_s2;
        let (m1, m2, mw) = (m.leg.link1_mass_kg, m.leg.link2_mass_kg, m.leg.wheel_mass_kg);
        // Moment about +y of weight −m g z at x: τ_y = z·F_x − x·F_z = x m g; the joint holds −that.
        let hip = -(m1 * c1x + m2 * c2x + mw * wheel_x) * g;
        let knee = -(m2 * (c2x - knee_x) + mw * (wheel_x - knee_x)) * g;
        assert!((s.tau[0] - hip).abs() < 1e-6 * hip.abs().max(1.0), "hip {} vs {hip}", s.tau[0]);
        assert!((s.tau[1] - knee).abs() < 1e-6 * knee.abs().max(1.0), "knee {} vs {knee}", s.tau[1]);
    }

    #[test]
    fn energy_first_falls_then_rises_as_time_shortens() {
        // Fig. 6-6.
        let m = model();
        for h in [0.1, 0.392] {
            let times: Vec<f64> = (0..40).map(|i| 0.05 * 1.25f64.powi(i)).collect();
            let e: Vec<f64> = times.iter().map(|&t| m.simulate(h, t, false).unwrap().energy).collect();
            let (imin, _) = e.iter().enumerate().fold((0, f64::INFINITY), |b, (i, &v)| if v < b.1 { (i, v) } else { b });
            assert!(imin > 0 && imin < e.len() - 1, "h = {h}: minimum at the end of the range: {e:?}");
            assert!(e[..imin].windows(2).all(|w| w[1] < w[0]), "h = {h}: not falling before the minimum");
            assert!(e[imin..].windows(2).all(|w| w[1] > w[0]), "h = {h}: not rising after the minimum");
        }
    }

    #[test]
    fn energy_integral_converged_and_wheel_clears_the_step() {
        let m = model();
        let mut fine = m.clone();
        fine.gait.samples_per_segment *= 2;
        for h in [0.0, 0.05, 0.2, 0.3, 0.392] {
            let a = m.simulate(h, 0.3, false).unwrap();
            let b = fine.simulate(h, 0.3, false).unwrap();
            assert!((a.energy - b.energy).abs() < 1e-3 * b.energy, "h = {h}: {} vs {}", a.energy, b.energy);
            assert!(b.min_clearance > -1e-9, "h = {h}: wheel enters the step by {}", -b.min_clearance);
        }
    }

    #[test]
    fn higher_steps_cost_more_at_equal_time() {
        // Fig. 6-4, where it holds in this model: cycles of a second or more (see the module
        // doc for why short cycles over low steps cost more).
        let m = model();
        let e: Vec<f64> = [0.0, 0.1, 0.2, 0.3, 0.392].iter().map(|&h| m.simulate(h, 2.0, false).unwrap().energy).collect();
        assert!(e.windows(2).all(|w| w[1] > w[0]), "{e:?}");
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let m = model();
        assert!(matches!(m.simulate(-0.1, 1.0, false), Err(WalkingError::BadHeight(_))));
        assert!(matches!(m.simulate(0.1, 0.0, false), Err(WalkingError::BadTime(_))));
        assert!(matches!(m.simulate(0.1, f64::NAN, false), Err(WalkingError::BadTime(_))));
        // A step the leg cannot reach onto.
        assert!(matches!(m.simulate(5.0, 1.0, false), Err(WalkingError::Ik(_))));
        let mut g = m.gait;
        g.samples_per_segment = 3;
        assert!(WalkingModel::new(g, m.leg, m.leg_motor).is_err());
    }
}
