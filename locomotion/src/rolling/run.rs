//! Running the one-wheel model through its stages: the integrator (Dormand-Prince 5(4) of
//! [`crate::ode`]) integrates one stage until an event, the event is acted on (hand-over of
//! eq. 4.30-4.39, restart after a contact change, or the end), and so on until the wheel
//! centre is past the end of the step. Produces t_r, the energy, the energy balance and,
//! on request, the trajectory.

use super::events::{to_cartesian, to_polar};
use super::params::{RollingError, RollingParams};
use super::stages::*;
use crate::ode::{Options, Stats, Stop, integrate};

/// One recorded instant of a run (at every accepted integrator step and at every event).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time [s].
    pub t: f64,
    pub stage: Stage,
    /// Wheel centre [m], angle [rad], velocity [m/s], spin [rad/s] (global frame).
    pub x: f64,
    pub y: f64,
    pub theta: f64,
    pub vx: f64,
    pub vy: f64,
    pub omega: f64,
    /// Motor voltage [V], current [A], joint torque [N m].
    pub voltage: f64,
    pub current: f64,
    pub torque: f64,
    /// Drawn power of the modelled wheel's motor, eq. 6.3 [W].
    pub power: f64,
    /// Drawn energy of the modelled wheel's motor so far [J].
    pub energy: f64,
    /// Sum of contact normal forces [N].
    pub normal: f64,
}

/// A stage hand-over and the global-frame state on both sides of it:
/// [x, y, ẋ, ẏ, θ, θ̇] before and after.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Handover {
    pub t: f64,
    pub from: Stage,
    pub to: Stage,
    pub before: [f64; 6],
    pub after: [f64; 6],
    /// Acceleration [ẍ, ÿ, θ̈] computed by the old and by the new stage's equations at the
    /// hand-over: equal when the contact forces are continuous across it.
    pub accel_before: [f64; 3],
    pub accel_after: [f64; 3],
}

/// Energy balance of a run [J]: what went in against where it went.
///
/// Input is the electrical energy of all four motors: the modelled wheel's ∫ U I dt, plus the
/// other three, which by eq. 4.8 carry the same torque (hence the same current and Joule heat)
/// and deliver the push's work ∫ F ẋ dt. Out: change of kinetic energy (translation and
/// spin), of potential energy (gravity and contact springs), and what the dampers, friction
/// and the four armature resistances dissipated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyBalance {
    pub electrical_in: f64,
    pub stored_change: f64,
    pub damper: f64,
    pub friction: f64,
    pub resistance: f64,
    /// electrical_in − (stored_change + damper + friction + resistance).
    pub residual: f64,
}

impl EnergyBalance {
    /// |residual| relative to the largest term of the balance.
    pub fn relative_error(&self) -> f64 {
        let scale = [self.electrical_in, self.stored_change, self.damper, self.friction, self.resistance]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        if scale == 0.0 { 0.0 } else { self.residual.abs() / scale }
    }
}

/// Result of negotiating one step.
#[derive(Debug, Clone, PartialEq)]
pub struct RollingRun {
    /// Step height h [m] and desired speed ẋ_d [m/s].
    pub height: f64,
    pub speed: f64,
    /// Time to negotiate t_r [s].
    pub time: f64,
    /// Drawn energy of the modelled wheel's motor, eq. 6.3 [J]: the rolling energy of the
    /// chapter 6 comparison (one wheel against one leg).
    pub energy: f64,
    /// Drawn energy of all four wheel motors, eq. 6.3 [J].
    pub vehicle_energy: f64,
    pub balance: EnergyBalance,
    /// Low step of Fig. 4-3, h ≤ r_w − M g/k + r_c: the wheel can meet the corner arc
    /// without touching the riser.
    pub low_step: bool,
    /// The wheel pressed on the riser face during stage 1.
    pub touched_riser: bool,
    pub handovers: Vec<Handover>,
    /// Largest stage reached.
    pub max_stage: Stage,
    /// Integrator work, and number of events handled.
    pub stats: Stats,
    pub events: usize,
    /// Empty unless recording was asked for.
    pub trajectory: Vec<Sample>,
}

/// Too many events means contact chatter the model cannot resolve.
const MAX_EVENTS: usize = 10_000;

/// Negotiate a step of height `height` [m] at desired speed `speed` [m/s]. With `record`,
/// the trajectory is kept.
pub fn simulate(p: &RollingParams, height: f64, speed: f64, record: bool) -> Result<RollingRun, RollingError> {
    p.validate()?;
    p.check_inputs(height, speed)?;
    let model = WheelModel::new(p, height, speed);
    let opts = Options { rtol: p.rtol, atol: p.atol, h_max: p.max_step_s, h_init: 0.0, max_steps: 2_000_000 };
    let mut stage = Stage::Approach;
    let mut y: [f64; DIM] = model.initial_state();
    let y_start = y;
    let mut t = 0.0;
    let mut stats = Stats::default();
    let mut events = 0;
    let mut handovers = vec![];
    let mut trajectory = vec![];
    let mut max_stage = stage;
    let mut touched_riser = false;
    let mut h_init = 0.0;
    loop {
        let sys = StageSystem { model: &model, stage };
        let o = Options { h_init, ..opts };
        let out = integrate(&sys, t, &y, p.time_limit_s, &o, |tt, yy| {
            if record {
                trajectory.push(sample(&model, stage, tt, yy));
            }
        })?;
        stats += out.stats;
        h_init = out.last_h;
        t = out.t;
        y.copy_from_slice(&out.y);
        let i = match out.stop {
            Stop::End => {
                let (pos, _) = model.cartesian(stage, &y);
                return Err(RollingError::Stuck { height, time_limit: p.time_limit_s, x: pos[0], y: pos[1] });
            }
            Stop::Event(i) => i,
        };
        events += 1;
        if events > MAX_EVENTS {
            let (pos, _) = model.cartesian(stage, &y);
            return Err(RollingError::Stuck { height, time_limit: t, x: pos[0], y: pos[1] });
        }
        if stage == Stage::Approach && i == RISER_EVENT && !model.step.flat {
            let (pos, _) = model.cartesian(stage, &y);
            let st = &model.step;
            touched_riser |= pos[0] >= st.riser_x - p.wheel_radius_m && pos[1] <= st.height - st.corner_radius;
        }
        match StageEvent::of(stage, i).0 {
            StageEvent::Restart => {}
            StageEvent::Finish => break,
            StageEvent::Enter(next) => {
                let before = global(&model, stage, &y);
                let accel_before = accel(&model, stage, &y);
                let new_y = match (stage, next) {
                    (Stage::Corner, _) => to_cartesian(&model.step, &y),
                    (_, Stage::Corner) => to_polar(&model.step, &y),
                    _ => y,
                };
                y = new_y;
                handovers.push(Handover {
                    t,
                    from: stage,
                    to: next,
                    before,
                    after: global(&model, next, &y),
                    accel_before,
                    accel_after: accel(&model, next, &y),
                });
                stage = next;
                max_stage = max_stage.max(stage);
            }
        }
    }
    let stored_change = model.stored_energy(stage, &y) - model.stored_energy(Stage::Approach, &y_start);
    let n_other = p.other_wheels;
    let electrical_in = y[E_IN] + y[W_PUSH] + n_other * y[E_JOULE];
    let resistance = (1.0 + n_other) * y[E_JOULE];
    let balance = EnergyBalance {
        electrical_in,
        stored_change,
        damper: y[E_DAMPER],
        friction: y[E_FRICTION],
        resistance,
        residual: electrical_in - (stored_change + y[E_DAMPER] + y[E_FRICTION] + resistance),
    };
    Ok(RollingRun {
        height,
        speed,
        time: t,
        energy: y[E_DRAWN],
        vehicle_energy: y[E_DRAWN] + y[E_OTHERS],
        balance,
        low_step: model.is_low_step(),
        touched_riser,
        handovers,
        max_stage,
        stats,
        events,
        trajectory,
    })
}

fn global(model: &WheelModel, stage: Stage, y: &[f64]) -> [f64; 6] {
    let (p, v) = model.cartesian(stage, y);
    [p[0], p[1], v[0], v[1], y[THETA], y[OMEGA]]
}

fn accel(model: &WheelModel, stage: Stage, y: &[f64]) -> [f64; 3] {
    let s = model.snapshot(stage, y);
    [s.a[0], s.a[1], s.alpha]
}

fn sample(model: &WheelModel, stage: Stage, t: f64, y: &[f64]) -> Sample {
    let s = model.snapshot(stage, y);
    Sample {
        t,
        stage,
        x: s.p[0],
        y: s.p[1],
        theta: y[THETA],
        vx: s.v[0],
        vy: s.v[1],
        omega: s.omega,
        voltage: s.drive.voltage,
        current: s.drive.current,
        torque: s.drive.torque,
        power: model.p.motor.drawn_power(s.drive.torque, s.omega),
        energy: y[E_DRAWN],
        normal: s.normal_sum,
    }
}
