//! Scripted runs of the world without ROS: the rolling study of the README (rolling
//! capability in the home configuration for steps of h_t .. 4 h_t) and the bench scenarios.

use std::time::Instant;

use locomotion::params::{ParamSet, ParamValue};
use serde::Serialize;

use super::load::default_spec_with;
use super::{Friction, SimError, SimNotice, World};
use locomotion::motor::MotorUseLog;
use locomotion::negotiation::NegotiationEvent;

/// Parameters of a rolling run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollingRun {
    /// Step height [m] (0 = flat).
    pub step_height_m: f64,
    /// Commanded belt speed of all four tracks [m/s].
    pub speed_m_s: f64,
    /// Give up after this much sim time [s].
    pub timeout_s: f64,
    /// Terrain friction over `params/sim.yaml`'s.
    pub friction: Friction,
    /// A leg joint further than this from its home value [rad] means the legs left the
    /// rolling configuration (`sim.study.home_deviation_limit_rad`).
    pub home_deviation_limit_rad: f64,
}

/// Which pair of tracks a failed climb stalled with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Pair {
    /// The front tracks never both got onto the step top.
    Front,
    /// The front tracks got up, the rear ones did not.
    Rear,
}

/// Outcome of a rolling run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollingResult {
    pub step_height_m: f64,
    pub speed_m_s: f64,
    /// Friction of the floor's and the step's contacts [-] (the same in a map: `friction`).
    pub floor_friction: f64,
    pub step_friction: f64,
    /// The whole robot got on top of the step.
    pub climbed: bool,
    /// The pair a failed climb stalled with; `None` when it climbed.
    pub stalled_pair: Option<Pair>,
    /// Sim times of the events [s]; `front_up_s`: both front tracks on the step top.
    pub front_touch_s: Option<f64>,
    pub front_up_s: Option<f64>,
    pub rear_touch_s: Option<f64>,
    pub on_top_s: Option<f64>,
    /// Negotiation time: from the front tracks touching the step to on top, or to the end
    /// of the run when it failed [s].
    pub negotiation_time_s: Option<f64>,
    /// Drawn energy (eq. 6.3) from the front tracks touching the step (E_Rw) and from the
    /// rear tracks touching it (E_Rr) to on top / the end [J].
    pub energy_whole_j: Option<f64>,
    pub energy_rear_j: Option<f64>,
    /// Drawn energy of the whole run, and its legs' and tracks' parts [J].
    pub energy_total_j: f64,
    pub energy_legs_j: f64,
    pub energy_tracks_j: f64,
    /// Largest distance of any leg joint from its home value over the run [rad], and which.
    pub max_leg_deviation_rad: f64,
    pub max_leg_deviation_joint: String,
    /// The legs left the rolling configuration: `max_leg_deviation_rad` above the limit.
    pub legs_left_home: bool,
    /// Sim time during which at least one leg motor was at its current limit [s].
    pub leg_current_limit_s: f64,
    /// Where the robot's front-most point and its centre of mass ended [m].
    pub final_front_x_m: f64,
    pub final_com_z_m: f64,
    /// Sim time run [s].
    pub sim_time_s: f64,
}

impl RollingResult {
    /// The friction of a run whose floor and step have the same [-] (a map cell), else `None`.
    pub fn friction(&self) -> Option<f64> {
        (self.floor_friction == self.step_friction).then_some(self.floor_friction)
    }
}

/// A world with the repository's parameters, the given step height and terrain friction.
pub fn world_with_step(step_height_m: f64, friction: Friction) -> Result<World, SimError> {
    friction.validate()?;
    let mut o = ParamSet::new();
    o.set("sim.step.height_m", ParamValue::Double(step_height_m));
    friction.apply(&mut o);
    World::new(&default_spec_with(o)?)
}

/// Roll in the home configuration at constant commanded speed towards the step, joints
/// held, until the robot is on top (plus 0.5 s) or the timeout.
pub fn rolling_run(run: &RollingRun) -> Result<RollingResult, SimError> {
    let mut w = world_with_step(run.step_height_m, run.friction)?;
    let dt = w.params().time_step_s;
    let every = ((w.params().control_period_s / dt).round() as u64).max(1);
    // Leg joints come first in the joint and motor states; home is the centre of the range
    // (thesis 7.2).
    let legs = w.leg_joint_names();
    let home: Vec<f64> = legs.iter().map(|n| w.joint_limits(n).map_or(0.0, |(lo, hi)| 0.5 * (lo + hi))).collect();
    let mut leg_motors = MotorUseLog::new(legs.iter().cloned().zip(w.motor_params().iter().map(|m| m.current_limit_a)));
    // Largest deviation from home [rad] and the joint's index in `legs`.
    let mut deviation = (0.0f64, 0usize);
    let mut front_up = None;
    let mut at_front = None;
    let mut at_rear = None;
    let mut end_at = None;
    let mut energy_end = None;
    while w.time_s() < run.timeout_s {
        if w.steps() % every == 0 {
            w.hold_joints();
            w.set_belt_speed_all(run.speed_m_s)?;
        }
        w.step();
        for (k, q) in w.leg_joint_positions().enumerate() {
            let d = (q - home[k]).abs();
            if d > deviation.0 {
                deviation = (d, k);
            }
        }
        leg_motors.record(w.motor_currents(), dt);
        if front_up.is_none() && w.last_contacts().leg_above_step_top[..2].iter().all(|x| *x) && w.negotiation().front_touch_s.is_some() {
            front_up = Some(w.time_s());
        }
        for n in w.drain_notices() {
            if let SimNotice::Negotiation { event, .. } = n {
                let e = w.energy().drawn_j;
                match event {
                    NegotiationEvent::FrontReached => at_front = Some(e),
                    NegotiationEvent::RearReached => at_rear = Some(e),
                    NegotiationEvent::Finished => {
                        energy_end = Some(e);
                        end_at = Some(w.time_s() + 0.5);
                    }
                    // The detector never resets a negotiation.
                    NegotiationEvent::Reset => {}
                }
            }
        }
        if end_at.is_some_and(|t| w.time_s() >= t) {
            break;
        }
    }
    let d = w.negotiation().clone();
    let e_end = energy_end.unwrap_or(w.energy().drawn_j);
    let t_end = d.on_top_s.unwrap_or(w.time_s());
    let (_, max) = w.robot_extent();
    let (com, _) = w.robot_com();
    let climbed = d.on_top_s.is_some();
    let p = w.params();
    Ok(RollingResult {
        step_height_m: run.step_height_m,
        speed_m_s: run.speed_m_s,
        floor_friction: p.floor_friction,
        step_friction: p.step.friction,
        climbed,
        stalled_pair: match (climbed, front_up) {
            (true, _) => None,
            (false, Some(_)) => Some(Pair::Rear),
            (false, None) => Some(Pair::Front),
        },
        front_touch_s: d.front_touch_s,
        front_up_s: front_up,
        rear_touch_s: d.rear_touch_s,
        on_top_s: d.on_top_s,
        negotiation_time_s: d.front_touch_s.map(|t| t_end - t),
        energy_whole_j: at_front.map(|e| e_end - e),
        energy_rear_j: at_rear.map(|e| e_end - e),
        energy_total_j: w.energy().drawn_j,
        energy_legs_j: w.energy().drawn_legs_j,
        energy_tracks_j: w.energy().drawn_tracks_j,
        max_leg_deviation_rad: deviation.0,
        // Empty when no joint ever left home (as before: no name without a deviation).
        max_leg_deviation_joint: if deviation.0 > 0.0 { legs[deviation.1].clone() } else { String::new() },
        legs_left_home: deviation.0 > run.home_deviation_limit_rad,
        leg_current_limit_s: leg_motors.any_at_limit_s(),
        final_front_x_m: max[0],
        final_com_z_m: com[2],
        sim_time_s: w.time_s(),
    })
}

/// One bench scenario's figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchResult {
    pub scenario: String,
    pub steps: u64,
    pub wall_s: f64,
    pub steps_per_s: f64,
    pub real_time_factor: f64,
    pub peak_rss_mb: f64,
}

/// Peak resident set size of this process (VmHWM) [MB]; 0 where /proc is unavailable.
pub fn peak_rss_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with("VmHWM:")).and_then(|l| l.split_whitespace().nth(1).and_then(|v| v.parse::<f64>().ok()))
        })
        .map(|kb| kb / 1024.0)
        .unwrap_or(0.0)
}

/// Time `steps` physics steps of the full robot rolling at `speed_m_s` towards a step of
/// `step_height_m` (0 = flat), commands every control period as the node would get them, and
/// `per_period` called on the world every control period (what the node computes from it to
/// publish; a no-op for the physics alone).
pub fn bench(
    scenario: &str,
    step_height_m: f64,
    speed_m_s: f64,
    steps: u64,
    mut per_period: impl FnMut(&World) -> Result<(), SimError>,
) -> Result<BenchResult, SimError> {
    let mut w = world_with_step(step_height_m, Friction::default())?;
    let dt = w.params().time_step_s;
    let every = ((w.params().control_period_s / dt).round() as u64).max(1);
    let t0 = Instant::now();
    for k in 0..steps {
        if k % every == 0 {
            w.hold_joints();
            w.set_belt_speed_all(speed_m_s)?;
            per_period(&w)?;
        }
        w.step();
        w.drain_notices();
    }
    let wall = t0.elapsed().as_secs_f64();
    let sps = steps as f64 / wall.max(1e-9);
    Ok(BenchResult {
        scenario: scenario.to_string(),
        steps,
        wall_s: wall,
        steps_per_s: sps,
        real_time_factor: sps * dt,
        peak_rss_mb: peak_rss_mb(),
    })
}
