//! Equations of motion of the wheel in the three stages of ch. 4 (Fig. 4-2), as ODE systems.
//!
//! - Stage 1, approach (eq. 4.14-4.19): Cartesian state, contacts with the ground (y = 0) and
//!   the riser (x = d, below the corner arc).
//! - Stage 2, crossing the corner (eq. 4.20-4.29): polar state (r, φ) about the arc centre
//!   C = (d + r_c, h − r_c), with r along C→P and φ measured from the local x_c axis, which
//!   points backwards (−x_G), towards +y_G (eq. 4.31: r_cx = −(x − d − r_c)). Contacts with the
//!   arc and, for low steps (h ≤ r_w − M g/k + r_c, Fig. 4-3), with the ground still under the
//!   wheel (eq. 4.22-4.25). The polar equations are eq. 4.20-4.21:
//!   M (r̈ − r φ̇²) = F_r, M (r φ̈ + 2 ṙ φ̇) = F_φ.
//! - Stage 3, on top (eq. 4.40-4.45): Cartesian, contact with the top surface y = h.
//!
//! In every stage the wheel is pushed by the other three wheels through the body (eq. 4.8),
//! F = −3 τ / (r_w − M g/k) along +x_G, driven by its own motor (eq. 4.2-4.7), and pulled by
//! gravity. Forces are summed as vectors in the global frame and, in stage 2, projected on
//! (e_r, e_φ): this is what eq. 4.22-4.23 write out term by term, without their sign slips.
//!
//! The wheel angle θ (counter-clockwise positive, so forward rolling has θ̇ < 0) is kept in the
//! global frame in every stage; eq. 4.36/4.39 flip its sign only because the local frame of
//! stage 2 is mirrored, so here θ and θ̇ carry over unchanged.
//!
//! Beyond the thesis's state, each system integrates seven energy accumulators (electrical
//! input, Joule heat, drawn energy of eq. 6.3, work of the push, damper and friction
//! dissipation, the other wheels' drawn energy), so that the energy balance can be checked on
//! the integrated solution rather than on sampled powers.

use super::contact::{ContactForce, ContactKinematics, ContactLaw, arc_contact, plane_contact};
use super::params::RollingParams;
use crate::ode::{Direction, OdeSystem};

/// State layout (all stages): position/angle, rates, then accumulators.
/// Stage 1 and 3: [x, y, θ, ẋ, ẏ, θ̇, ...]; stage 2: [r, φ, θ, ṙ, φ̇, θ̇, ...].
pub const Q0: usize = 0;
pub const Q1: usize = 1;
pub const THETA: usize = 2;
pub const V0: usize = 3;
pub const V1: usize = 4;
pub const OMEGA: usize = 5;
/// ∫ U I dt of the modelled wheel's motor [J].
pub const E_IN: usize = 6;
/// ∫ I² R dt of the modelled wheel's motor [J].
pub const E_JOULE: usize = 7;
/// Drawn energy of the modelled wheel's motor, eq. 6.3 [J].
pub const E_DRAWN: usize = 8;
/// Work of the other wheels' push, ∫ F ẋ dt [J].
pub const W_PUSH: usize = 9;
/// Energy dissipated in the contact dampers [J].
pub const E_DAMPER: usize = 10;
/// Energy dissipated by contact friction [J].
pub const E_FRICTION: usize = 11;
/// Drawn energy (eq. 6.3) of the other wheels' motors, which carry the same torque (eq. 4.8)
/// and roll at the body speed: Σ f(τ ω') + I² R with ω' = −ẋ/(r_w − M g/k) [J].
pub const E_OTHERS: usize = 12;
/// Length of the state.
pub const DIM: usize = 13;

/// Slack on the extent of a surface feature [m], far above the event location's overshoot
/// (time tolerance 1e-13 of a step) and far below any deflection of the model.
const EXTENT_TOLERANCE_M: f64 = 1e-9;

/// The three stages of Fig. 4-2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Stage {
    Approach = 1,
    Corner = 2,
    Top = 3,
}

/// The step and the run's goal, in the global frame [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepGeometry {
    /// Step height h.
    pub height: f64,
    /// Horizontal distance d from G to the riser.
    pub riser_x: f64,
    /// Corner arc radius r_c = 0.01 h.
    pub corner_radius: f64,
    /// Wheel-centre x at which the negotiation is over.
    pub end_x: f64,
    /// h = 0: no step at all, flat ground everywhere (no stage 2 or 3).
    pub flat: bool,
}

impl StepGeometry {
    /// Centre C of the corner arc, (d + r_c, h − r_c) (eq. 4.31).
    pub fn corner_centre(&self) -> [f64; 2] {
        [self.riser_x + self.corner_radius, self.height - self.corner_radius]
    }
}

/// The motor's state at an instant: voltage [V], current [A], joint torque [N m].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Drive {
    pub voltage: f64,
    pub current: f64,
    pub torque: f64,
}

/// Everything the right-hand side computes at one state, in the global frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Snapshot {
    /// Wheel centre P [m], velocity [m/s], spin θ̇ [rad/s].
    pub p: [f64; 2],
    pub v: [f64; 2],
    pub omega: f64,
    /// Linear acceleration [m/s²] and angular acceleration [rad/s²].
    pub a: [f64; 2],
    pub alpha: f64,
    pub drive: Drive,
    /// Push of the other wheels, eq. 4.8 [N].
    pub push: f64,
    /// Sum of the contacts' normal forces [N], stored spring energy [J], damper and friction
    /// power [W].
    pub normal_sum: f64,
    pub spring_energy: f64,
    pub damper_power: f64,
    pub friction_power: f64,
    /// Number of contacts with δ > 0.
    pub contacts: usize,
}

/// The one-wheel model for one step height and desired speed.
#[derive(Debug, Clone)]
pub struct WheelModel {
    pub p: RollingParams,
    pub law: ContactLaw,
    pub step: StepGeometry,
    /// Desired speed ẋ_d [m/s].
    pub speed: f64,
    /// Voltage-law gain K_p + 300 h² [V s/m] (eq. 4.2).
    pub gain: f64,
}

impl WheelModel {
    /// Model for step height `height` [m] and desired speed `speed` [m/s]; inputs are assumed
    /// checked by [`RollingParams::check_inputs`].
    pub fn new(p: &RollingParams, height: f64, speed: f64) -> Self {
        let r_c = p.corner_radius_per_height * height;
        WheelModel {
            law: ContactLaw {
                stiffness: p.stiffness_n_per_m,
                damping: p.damping_n_s_per_m,
                mu_static: p.friction_static,
                mu_dynamic: p.friction_dynamic,
                slip_speed: p.slip_speed_m_per_s,
            },
            step: StepGeometry {
                height,
                riser_x: p.step_distance_m,
                corner_radius: r_c,
                end_x: p.step_distance_m + p.end_past_riser_m,
                flat: height == 0.0,
            },
            speed,
            gain: p.speed_gain_v_s_per_m + p.height_gain_v_s_per_m3 * height * height,
            p: p.clone(),
        }
    }

    /// Low step of Fig. 4-3: h ≤ r_w − M g/k + r_c, the wheel meets the corner arc, not the
    /// riser, so stage 1 hands over to stage 2 on first touch.
    pub fn is_low_step(&self) -> bool {
        self.step.height <= self.p.rolling_radius() + self.step.corner_radius
    }

    /// Initial state of eq. 4.1: x = r_w, y = r_w − M g/k, θ = 0, ẋ = ẋ_d, ẏ = 0,
    /// θ̇ = −ẋ_d/(r_w − M g/k); accumulators zero.
    pub fn initial_state(&self) -> [f64; DIM] {
        let mut y = [0.0; DIM];
        y[Q0] = self.p.wheel_radius_m;
        y[Q1] = self.p.rolling_radius();
        y[V0] = self.speed;
        y[OMEGA] = -self.speed / self.p.rolling_radius();
        y
    }

    /// Wheel centre position and velocity in the global frame for a stage's state.
    pub fn cartesian(&self, stage: Stage, y: &[f64]) -> ([f64; 2], [f64; 2]) {
        match stage {
            Stage::Approach | Stage::Top => ([y[Q0], y[Q1]], [y[V0], y[V1]]),
            Stage::Corner => {
                let c = self.step.corner_centre();
                let (r, phi, rd, phid) = (y[Q0], y[Q1], y[V0], y[V1]);
                let (s, co) = phi.sin_cos();
                // e_r = (−cos φ, sin φ), e_φ = (sin φ, cos φ).
                ([c[0] - r * co, c[1] + r * s], [-rd * co + r * phid * s, rd * s + r * phid * co])
            }
        }
    }

    /// The motor under the voltage law, eq. 4.2, through eq. 4.4-4.7: the driver applies
    /// U = −(K_p + 300 h²)(ẋ_d − |v|) clamped to its voltage limit; if the resulting current
    /// I = (U − K_emf θ̇)/R exceeds the current limit the driver limits it (and U follows,
    /// U = K_emf θ̇ + I R). `speed` |v| [m/s], `omega` θ̇ [rad/s].
    pub fn drive(&self, speed: f64, omega: f64) -> Drive {
        let m = &self.p.motor;
        let ke = m.joint_back_emf_constant();
        let u_cmd = -self.gain * (self.speed - speed);
        let mut u = u_cmd.clamp(-m.voltage_limit_v, m.voltage_limit_v);
        let mut i = (u - ke * omega) / m.resistance_ohm;
        if i.abs() > m.current_limit_a {
            i = i.clamp(-m.current_limit_a, m.current_limit_a);
            u = ke * omega + i * m.resistance_ohm;
        }
        Drive { voltage: u, current: i, torque: m.joint_torque_constant() * i }
    }

    /// The contacts active in a stage at wheel centre `p` [m], velocity `v` [m/s], spin
    /// `omega` [rad/s] (eq. 4.9-4.10 and the stage rules): at most two.
    pub fn contacts(&self, stage: Stage, p: [f64; 2], v: [f64; 2], omega: f64) -> ([Option<ContactKinematics>; 2], usize) {
        let rw = self.p.wheel_radius_m;
        let st = &self.step;
        let ground = || plane_contact([0.0, 1.0], [0.0, 0.0], rw, p, v, omega);
        let mut out = [None, None];
        let mut n = 0;
        let mut push = |k: ContactKinematics, out: &mut [Option<ContactKinematics>; 2]| {
            if k.depth > 0.0 {
                out[n] = Some(k);
                n += 1;
            }
        };
        match stage {
            Stage::Approach => {
                push(ground(), &mut out);
                // The riser ends where the arc begins; the tolerance covers the event
                // location's overshoot, so the stage-1 side of a hand-over still sees it.
                if !st.flat && p[1] <= st.height - st.corner_radius + EXTENT_TOLERANCE_M {
                    push(plane_contact([-1.0, 0.0], [st.riser_x, 0.0], rw, p, v, omega), &mut out);
                }
            }
            Stage::Corner => {
                push(arc_contact(st.corner_centre(), st.corner_radius, rw, p, v, omega), &mut out);
                if p[0] <= st.riser_x {
                    push(ground(), &mut out);
                }
            }
            Stage::Top => push(plane_contact([0.0, 1.0], [0.0, st.height], rw, p, v, omega), &mut out),
        }
        (out, n)
    }

    /// Forces, accelerations and powers at a state of `stage`.
    pub fn snapshot(&self, stage: Stage, y: &[f64]) -> Snapshot {
        let (p, v) = self.cartesian(stage, y);
        let omega = y[OMEGA];
        let pr = &self.p;
        let drive = self.drive(v[0].hypot(v[1]), omega);
        let push = -pr.other_wheels * drive.torque / pr.rolling_radius();
        let mut s = Snapshot { p, v, omega, drive, push, ..Default::default() };
        let mut f = [push, -pr.mass_kg * pr.gravity_m_per_s2];
        let mut torque = drive.torque;
        let (cs, n) = self.contacts(stage, p, v, omega);
        for k in cs.iter().take(n).flatten() {
            let c: ContactForce = self.law.evaluate(k);
            f[0] += c.force[0];
            f[1] += c.force[1];
            torque += c.torque;
            s.normal_sum += c.normal;
            s.spring_energy += c.spring_energy;
            s.damper_power += c.damper_power;
            s.friction_power += c.friction_power;
        }
        s.contacts = n;
        s.a = [f[0] / pr.mass_kg, f[1] / pr.mass_kg];
        s.alpha = torque / pr.wheel_inertia_kg_m2;
        s
    }

    /// Kinetic + gravitational + elastic energy at a state [J].
    pub fn stored_energy(&self, stage: Stage, y: &[f64]) -> f64 {
        let s = self.snapshot(stage, y);
        let pr = &self.p;
        0.5 * pr.mass_kg * (s.v[0] * s.v[0] + s.v[1] * s.v[1])
            + 0.5 * pr.wheel_inertia_kg_m2 * s.omega * s.omega
            + pr.mass_kg * pr.gravity_m_per_s2 * s.p[1]
            + s.spring_energy
    }

    /// Event functions of a stage, in the order [`StageEvent::of`] names them.
    fn event_values(&self, stage: Stage, y: &[f64], g: &mut [f64]) {
        let (p, v) = self.cartesian(stage, y);
        let st = &self.step;
        let rw = self.p.wheel_radius_m;
        let omega = y[OMEGA];
        match stage {
            Stage::Approach => {
                let arc = arc_contact(st.corner_centre(), st.corner_radius, rw, p, v, omega).depth;
                g[0] = if st.flat { -1.0 } else { (p[1] - (st.height - st.corner_radius)).min(arc) };
                g[1] = rw - p[1];
                g[2] = if st.flat { -1.0 } else { rw - (st.riser_x - p[0]) };
                g[3] = if st.flat { p[0] - st.end_x } else { -1.0 };
                g[4] = if st.flat { -1.0 } else { p[1] - (st.height - st.corner_radius) };
            }
            Stage::Corner => {
                g[0] = p[0] - (st.riser_x + st.corner_radius);
                g[1] = p[1] - (st.height - st.corner_radius);
                g[2] = rw - p[1];
                g[3] = p[0] - st.riser_x;
                g[4] = rw + st.corner_radius - y[Q0];
            }
            Stage::Top => {
                g[0] = p[0] - st.end_x;
                g[1] = p[0] - (st.riser_x + st.corner_radius);
                g[2] = rw - (p[1] - st.height);
            }
        }
    }
}

/// Index of the stage-1 event "riser contact starts or ends".
pub const RISER_EVENT: usize = 2;

/// What an event of a stage means.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StageEvent {
    /// Hand over to another stage (eq. 4.30-4.39).
    Enter(Stage),
    /// The wheel centre passed the end: the step is negotiated.
    Finish,
    /// A contact started, ended or left its surface: the right-hand side changes form, so
    /// integration restarts here (no change of state).
    Restart,
}

impl StageEvent {
    /// Meaning and direction of event `i` of `stage`.
    pub fn of(stage: Stage, i: usize) -> (StageEvent, Direction) {
        use Direction::*;
        use StageEvent::*;
        match (stage, i) {
            (Stage::Approach, 0) => (Enter(Stage::Corner), Rising),
            (Stage::Approach, 3) => (Finish, Rising),
            (Stage::Approach, _) => (Restart, Either),
            (Stage::Corner, 0) => (Enter(Stage::Top), Rising),
            (Stage::Corner, 1) => (Enter(Stage::Approach), Falling),
            (Stage::Corner, _) => (Restart, Either),
            (Stage::Top, 0) => (Finish, Rising),
            (Stage::Top, 1) => (Enter(Stage::Corner), Falling),
            (Stage::Top, _) => (Restart, Either),
        }
    }

    pub fn count(stage: Stage) -> usize {
        match stage {
            Stage::Approach | Stage::Corner => 5,
            Stage::Top => 3,
        }
    }
}

/// One stage of the model as an ODE system for [`crate::ode::integrate`].
pub struct StageSystem<'a> {
    pub model: &'a WheelModel,
    pub stage: Stage,
}

impl OdeSystem for StageSystem<'_> {
    fn dim(&self) -> usize {
        DIM
    }

    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        let m = self.model;
        let s = m.snapshot(self.stage, y);
        match self.stage {
            Stage::Approach | Stage::Top => {
                d[Q0] = y[V0];
                d[Q1] = y[V1];
                d[V0] = s.a[0];
                d[V1] = s.a[1];
            }
            Stage::Corner => {
                let (r, phi, rd, phid) = (y[Q0], y[Q1], y[V0], y[V1]);
                let (sn, co) = phi.sin_cos();
                let a_r = -s.a[0] * co + s.a[1] * sn;
                let a_phi = s.a[0] * sn + s.a[1] * co;
                d[Q0] = rd;
                d[Q1] = phid;
                // Eq. 4.20-4.21 solved for r̈ and φ̈.
                d[V0] = a_r + r * phid * phid;
                d[V1] = (a_phi - 2.0 * rd * phid) / r;
            }
        }
        d[THETA] = y[OMEGA];
        d[OMEGA] = s.alpha;
        let mp = &m.p.motor;
        let (u, i, tau, w) = (s.drive.voltage, s.drive.current, s.drive.torque, y[OMEGA]);
        let joule = i * i * mp.resistance_ohm;
        d[E_IN] = u * i;
        d[E_JOULE] = joule;
        d[E_DRAWN] = (tau * w).max(0.0) + joule;
        d[W_PUSH] = s.push * s.v[0];
        d[E_DAMPER] = s.damper_power;
        d[E_FRICTION] = s.friction_power;
        d[E_OTHERS] = (s.push * s.v[0]).max(0.0) + m.p.other_wheels * joule;
    }

    fn n_events(&self) -> usize {
        StageEvent::count(self.stage)
    }

    fn events(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        self.model.event_values(self.stage, y, g);
    }

    fn event_direction(&self, i: usize) -> Direction {
        StageEvent::of(self.stage, i).1
    }
}
