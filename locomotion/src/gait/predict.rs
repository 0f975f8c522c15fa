//! The electrical energy a planned gait will draw, from the model alone (no rapier): the
//! walking threshold of thesis 9.4 predicted instead of walked beforehand (9.6: "the
//! predictive on-line calculation hasn't achieved"; future work ii of 10.2).
//!
//! The plan is sampled every motor control period Δt. At each sample (angles q, rates q̇,
//! accelerations q̈ of the 16 leg joints, body pose, stance) every leg joint's torque is
//!
//!   τ = τ_s + τ_d + n² J_r q̈
//!
//! - τ_s, the quasi-static load of [`super::statics::static_load`]: the whole robot's weight
//!   carried by the stance contacts, distributed by least joint-spring energy, plus each
//!   leg's own link weights. This is how the floating body is handled: it moves slowly
//!   (static gaits, thesis chapter 8), so its accelerations are neglected and the stance legs
//!   carry its weight only.
//! - τ_d, the legs' own inertial and velocity terms: DeNOC inverse dynamics (eq. 5.28-5.33,
//!   [`crate::dynamics::inverse_dynamics`]) of each leg chain on a still body with gravity
//!   off (gravity is in τ_s).
//! - n² J_r q̈: the motor rotor's inertia seen through the gearbox (`params/sim.yaml`).
//!
//! The power of each joint is eq. 6.3 through the leg motor model the sim uses: the driver's
//! operating point for the torque at the joint's rate ([`MotorParams::operating_point`]:
//! current, then voltage, clamped to the driver's limits), then f(τω) + I² R, braking not
//! recovered. The tracks stand
//! still while walking; the stance contacts' forces along a track's belt are held by its
//! track motor at the sprocket, τ = R_s Σ F_t over the track's contacts, which costs I² R.
//! Each contact's pull F_t is bounded by Coulomb friction, |F_t| ≤ μ N (N its normal force,
//! μ the floor's or the step's): where the split asks more, the belt slips on the ground
//! there and carries the friction force, as the sim's belt does (its contacts stick only
//! inside the friction cone). The legs keep the split's forces. Energies are integrated by
//! the trapezoidal rule, then the last state is held for `hold_s` (what `cricket calibrate`
//! measures after a gait). The rear-body energy is the part from the plan's
//! `rear_start_s` (thesis 9.1), as the calibration measures it.
//!
//! Not modelled (so where the sim can differ): impacts at touchdown, a slipping track's
//! effect on the legs' forces, internal forces between the four stuck belts beyond the
//! split's (they grow with friction in the sim), the belt resting on the step edge (only
//! the end rollers are contacts, as for S_SM), the joint position controllers' tracking
//! errors.
use nalgebra::Vector3;

use crate::dynamics::{DynamicsWorkspace, inverse_dynamics};
use crate::motor::MotorParams;
use crate::params::{ParamError, load_default};

use super::GaitError;
use super::params::GaitParams;
use super::plan::{GaitSample, Plan};
use super::robot::GaitRobot;
use super::statics::{StaticsCache, static_load_cached};
use super::terrain::Step;
use super::walk::Walk;
use crate::thresholds::{GaitEntry, Thresholds};

/// The constants of a prediction, each read from the file the sim reads it from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PredictConfig {
    /// Sampling period Δt [s]: the sim's motor control period (`sim.control_period_s`).
    pub dt_s: f64,
    /// Hold of the last state after the plan [s] (`gait.calibration_hold_s`).
    pub hold_s: f64,
    /// Rotor inertia J_r of a motor [kg m²] (`sim.rotor_inertia_kg_m2`).
    pub rotor_inertia_kg_m2: f64,
    /// The track drive (`params/motors.yaml` `motor.track`).
    pub track_motor: MotorParams,
    /// Sprocket radius R_s [m] ([`crate::params::sprocket_radius_m`], as the sim builds it).
    pub sprocket_radius_m: f64,
    /// Coulomb friction μ of the floor's contacts [-] (`sim.floor_friction`): a belt holds at
    /// most μ N along itself at a contact.
    pub floor_friction: f64,
    /// The same for the step's contacts, riser, edge and top (`sim.step.friction`).
    pub step_friction: f64,
}

impl PredictConfig {
    /// From the shipped `params/` (sim.yaml, motors.yaml, robot.yaml) and `gait`.
    pub fn load_default(gait: &GaitParams) -> Result<Self, GaitError> {
        let p = |e: ParamError| GaitError::Param(e);
        let sim = load_default("sim.yaml", "/cricket_sim").map_err(p)?;
        let motors = load_default("motors.yaml", "/cricket").map_err(p)?;
        let track_motor: MotorParams = motors.section("motor.track").map_err(p)?;
        track_motor.validate().map_err(|e| GaitError::Geometry(format!("params/motors.yaml: {e}")))?;
        let friction = crate::params::terrain_friction().map_err(p)?;
        let c = PredictConfig {
            dt_s: sim.double("sim.control_period_s").map_err(p)?,
            hold_s: gait.calibration_hold_s,
            rotor_inertia_kg_m2: sim.double("sim.rotor_inertia_kg_m2").map_err(p)?,
            track_motor,
            sprocket_radius_m: crate::params::sprocket_radius_m(crate::params::track_height_m().map_err(p)?),
            floor_friction: friction.0,
            step_friction: friction.1,
        };
        c.validate()?;
        Ok(c)
    }

    pub fn validate(&self) -> Result<(), GaitError> {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !(self.dt_s.is_finite() && self.dt_s > 0.0) {
            return Err(GaitError::NotFinite("the prediction's sampling period (> 0)"));
        }
        if !(ok(self.hold_s)
            && ok(self.rotor_inertia_kg_m2)
            && ok(self.sprocket_radius_m)
            && ok(self.floor_friction)
            && ok(self.step_friction))
        {
            return Err(GaitError::NotFinite("a prediction constant (hold, rotor inertia, sprocket radius, friction; >= 0)"));
        }
        Ok(())
    }
}

/// A gait's predicted energies [J].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Prediction {
    /// Everything drawn, plan and hold: the whole-body threshold T_wb of this plan.
    pub total_j: f64,
    /// Drawn from `rear_start_s` on: the rear-body threshold T_rb.
    pub rear_j: f64,
    /// Of `total_j`: the leg motors' positive mechanical work ∫ max(τω, 0) dt.
    pub mechanical_j: f64,
    /// Of `total_j`: the leg motors' Joule heat ∫ I² R dt.
    pub joule_j: f64,
    /// Of `total_j`: the track motors holding the belts (Joule heat only).
    pub tracks_j: f64,
    /// Of `rear_j`: the track motors' part.
    pub rear_tracks_j: f64,
    /// Of `total_j`, by leg (FL, FR, RL, RR), leg joints only.
    pub legs_j: [f64; 4],
    /// Largest |τ| / τ_max a leg joint asked for [-] (τ_max at the driver's current limit).
    pub peak_utilisation: f64,
    /// (Joint, sample) pairs where the torque asked for was beyond the current limit: the
    /// motor gives its limit there (as the sim's driver does), so the plan is not followed
    /// exactly.
    pub saturated_joint_samples: usize,
    /// Samples where the stance could not be solved (fewer than three contacts): their
    /// legs were taken to carry only their own links.
    pub unsolved_samples: usize,
    /// Samples taken.
    pub samples: usize,
}

/// The drawn power of one instant, split as [`Prediction`] reports it [W].
#[derive(Debug, Clone, Copy, Default)]
struct Power {
    mechanical: f64,
    joule: f64,
    tracks: f64,
    legs: [f64; 4],
}

impl Power {
    fn total(&self) -> f64 {
        self.mechanical + self.joule + self.tracks
    }
}

/// Predicts the energy `plan` draws when walked by `robot` (module doc). O(samples);
/// one [`Workspace`] reused over the samples.
pub fn predict(robot: &GaitRobot, plan: &Plan, cfg: &PredictConfig) -> Result<Prediction, GaitError> {
    predict_by(robot, &plan.step, plan.duration_s, plan.rear_start_s, |t| plan.sample(robot, t), cfg)
}

/// The same for a [`Walk`] as walked: its first plan up to the re-plan point, then the rest
/// planned from the measured state (what `cricket calibrate` measures, move for move).
pub fn predict_walk(robot: &GaitRobot, walk: &Walk, cfg: &PredictConfig) -> Result<Prediction, GaitError> {
    predict_by(robot, &walk.first().step, walk.duration_s(), walk.rear_start_s(), |t| walk.sample(robot, t), cfg)
}

/// Samples `sample(t)` every `cfg.dt_s` over [0, `duration_s`] (module doc), the rear part
/// from `rear_start_s` [s].
fn predict_by(
    robot: &GaitRobot,
    step: &Step,
    duration_s: f64,
    rear_start_s: f64,
    sample: impl Fn(f64) -> Result<GaitSample, GaitError>,
    cfg: &PredictConfig,
) -> Result<Prediction, GaitError> {
    cfg.validate()?;
    let mut ws = Workspace::new(robot)?;
    let n = (duration_s / cfg.dt_s).ceil().max(1.0) as usize;
    let mut out = Prediction::default();
    let mut prev: Option<(f64, Power)> = None;
    let add = |out: &mut Prediction, t0: f64, p0: &Power, t1: f64, p1: &Power| {
        let dt = t1 - t0;
        let mean = |a: f64, b: f64| 0.5 * (a + b) * dt;
        out.mechanical_j += mean(p0.mechanical, p1.mechanical);
        out.joule_j += mean(p0.joule, p1.joule);
        out.tracks_j += mean(p0.tracks, p1.tracks);
        for l in 0..4 {
            out.legs_j[l] += mean(p0.legs[l], p1.legs[l]);
        }
        let e = mean(p0.total(), p1.total());
        out.total_j += e;
        // The share of this interval at or after the rear start.
        let rear = if t0 >= rear_start_s {
            1.0
        } else if t1 > rear_start_s {
            (t1 - rear_start_s) / dt
        } else {
            0.0
        };
        out.rear_j += rear * e;
        out.rear_tracks_j += rear * mean(p0.tracks, p1.tracks);
    };
    for k in 0..=n {
        let t = (k as f64 * cfg.dt_s).min(duration_s);
        let s = sample(t)?;
        let p = power(robot, step, &s, cfg, &mut ws, &mut out)?;
        if let Some((t0, p0)) = prev {
            add(&mut out, t0, &p0, t, &p);
        }
        prev = Some((t, p));
    }
    // The hold: the last state, still.
    if let Some((t_end, _)) = prev
        && cfg.hold_s > 0.0
    {
        let mut still = sample(duration_s)?;
        still.qd = [[0.0; 4]; 4];
        still.qdd = [[0.0; 4]; 4];
        let p = power(robot, step, &still, cfg, &mut ws, &mut out)?;
        add(&mut out, t_end, &p, t_end + cfg.hold_s, &p);
    }
    Ok(out)
}

/// What the samples of a prediction reuse: the legs' dynamics workspaces and the statics
/// solves of the stance of a swing.
struct Workspace {
    legs: Vec<DynamicsWorkspace>,
    statics: StaticsCache,
}

impl Workspace {
    fn new(robot: &GaitRobot) -> Result<Self, GaitError> {
        let legs = robot.legs.iter().map(|l| DynamicsWorkspace::new(l.chain())).collect::<Result<_, _>>();
        Ok(Workspace { legs: legs.map_err(|e| GaitError::Geometry(format!("leg dynamics: {e}")))?, statics: StaticsCache::default() })
    }
}

/// The torques of one sample [N m] (module doc): `held` τ_s, `inertial` τ_d + n² J_r q̈,
/// per leg and joint, and the stance contacts τ_s was solved with (empty when the stance
/// could not be solved and the legs carry only their links).
struct Torques {
    /// The legs' frames at the sample's angles (forward kinematics, done once).
    frames: [super::leg::LegFrames; 4],
    held: [[f64; 4]; 4],
    inertial: [[f64; 4]; 4],
    contacts: Vec<super::statics::ContactForce>,
}

fn torques(robot: &GaitRobot, step: &Step, s: &GaitSample, cfg: &PredictConfig, ws: &mut Workspace) -> Result<Torques, GaitError> {
    let frames = robot.frames(&s.q);
    let g = robot.gravity_m_s2;
    let (held, contacts) = match static_load_cached(robot, &s.body, &frames, &s.stance, step, g, &mut ws.statics) {
        Ok(load) => (load.torques, load.contacts),
        Err(_) => (super::statics::leg_torques(robot, &s.body, &frames, &[], g), vec![]),
    };
    let motor = &robot.leg_motor;
    let reflected = motor.gear_ratio * motor.gear_ratio * cfg.rotor_inertia_kg_m2;
    let mut inertial = [[0.0; 4]; 4];
    for (i, leg) in robot.legs.iter().enumerate() {
        let tau_d = inverse_dynamics(leg.chain(), &mut ws.legs[i], &s.q[i], &s.qd[i], &s.qdd[i], Vector3::zeros(), None)
            .map_err(|e| GaitError::Geometry(format!("leg dynamics: {e}")))?;
        for j in 0..4 {
            inertial[i][j] = tau_d[j] + reflected * s.qdd[i][j];
        }
    }
    Ok(Torques { frames, held, inertial, contacts })
}

/// Drawn power at one sample; counts the sample (and an unsolved stance) into `out`.
fn power(
    robot: &GaitRobot,
    step: &Step,
    s: &GaitSample,
    cfg: &PredictConfig,
    ws: &mut Workspace,
    out: &mut Prediction,
) -> Result<Power, GaitError> {
    out.samples += 1;
    let t = torques(robot, step, s, cfg, ws)?;
    if t.contacts.is_empty() {
        out.unsolved_samples += 1;
    }
    let motor = &robot.leg_motor;
    let limit = motor.torque_limit();
    let mut p = Power::default();
    for i in 0..4 {
        for j in 0..4 {
            let tau = t.held[i][j] + t.inertial[i][j];
            let w = s.qd[i][j];
            // The driver's limits, as in the sim: a torque the current limit cannot give is
            // delivered at the limit (and counted).
            let op = motor.operating_point(tau, w);
            if op.current.abs() >= motor.current_limit_a * (1.0 - 1e-12) {
                out.saturated_joint_samples += 1;
            }
            let joule = op.current * op.current * motor.resistance_ohm;
            let mech = crate::motor::counted_mechanical_power_w(op.torque * w);
            p.mechanical += mech;
            p.joule += joule;
            p.legs[i] += mech + joule;
            out.peak_utilisation = out.peak_utilisation.max(tau.abs() / limit);
        }
    }
    let iso = s.body.isometry();
    p.tracks += track_holding_power_w(
        cfg,
        t.contacts.iter().map(|c| {
            // The belt runs at the contact along ê = a × n (a: the sprocket axis, parallel to
            // the ankle's; n: the terrain's outward normal), as in the sim (sim/belt.rs).
            let axis = (iso * t.frames[c.leg].links[3]).rotation * robot.legs[c.leg].chain().links[3].axis.into_inner();
            let (normal, on_step) = step.normal(c.point.x, c.point.z);
            let mu = if on_step { cfg.step_friction } else { cfg.floor_friction };
            let pull = axis.cross(&normal).try_normalize(1e-9).map_or(0.0, |e| c.force.dot(&e));
            (c.leg, belt_pull_n(pull, c.force.dot(&normal), mu))
        }),
    );
    Ok(p)
}

/// The pull [N] a contact puts on its belt: the split's force along the belt `along` [N],
/// bounded by Coulomb friction to μ times its normal force `normal` [N]. Where the split asks
/// more, the belt slips on the ground there and carries the friction force (as the sim's
/// belt, whose contacts stick only within the friction cone). The sideways component shares
/// that cone and is not counted against the bound.
fn belt_pull_n(along: f64, normal: f64, mu: f64) -> f64 {
    let bound = mu * normal.max(0.0);
    along.clamp(-bound, bound)
}

/// Joule power [W] of the four track motors holding still belts against the contacts' pulls
/// `(leg, force along its belt [N])`. A belt carries the pull of every contact on it to its
/// one sprocket, so each motor holds the sum, τ = R_s Σ F_t (as the sim's belt does), and
/// pays I² R for it.
fn track_holding_power_w(cfg: &PredictConfig, pulls: impl Iterator<Item = (usize, f64)>) -> f64 {
    let mut sum = [0.0; 4];
    for (leg, f_t) in pulls {
        sum[leg] += f_t;
    }
    sum.iter()
        .map(|f_t| {
            let op = cfg.track_motor.operating_point(f_t * cfg.sprocket_radius_m, 0.0);
            op.current * op.current * cfg.track_motor.resistance_ohm
        })
        .sum()
}

/// Walking thresholds for any step height the planner can plan: T(h) predicted, not looked
/// up (thesis 9.6). The whole-body gait is planned from the state the robot stands in when
/// the transition node asks for it (home pose, level, the front tip rollers `start_gap_m`
/// before the riser: [`super::whole_body_start`]); T_wb is its prediction, T_rb the part from
/// its phase 3 (9.1: the rear-body gait is the whole-body gait's rear portion), as
/// `cricket calibrate` measures them.
#[derive(Debug, Clone)]
pub struct PredictedThresholds {
    robot: GaitRobot,
    params: GaitParams,
    cfg: PredictConfig,
}

/// Where the step is put for planning [m]: any x works, the plan is relative to the riser.
const RISER_X_M: f64 = 1.0;

/// One height's predicted thresholds with the plan and prediction behind them.
#[derive(Debug, Clone)]
pub struct PredictedStep {
    pub plan: Plan,
    pub prediction: Prediction,
    /// Wall time of the planning and of the prediction [s].
    pub plan_wall_s: f64,
    pub predict_wall_s: f64,
}

impl PredictedThresholds {
    pub fn new(robot: GaitRobot, params: GaitParams, cfg: PredictConfig) -> Self {
        Self { robot, params, cfg }
    }

    /// The shipped URDF and `params/`.
    pub fn load_default() -> Result<Self, GaitError> {
        let params = GaitParams::load_default()?;
        let cfg = PredictConfig::load_default(&params)?;
        Ok(Self::new(GaitRobot::load_default()?, params, cfg))
    }

    /// The same for terrain of floor and step friction `floor`, `step` [-] instead of
    /// `params/sim.yaml`'s (a run at another friction, issue 21).
    pub fn with_friction(mut self, floor: f64, step: f64) -> Result<Self, GaitError> {
        self.cfg.floor_friction = floor;
        self.cfg.step_friction = step;
        self.cfg.validate()?;
        Ok(self)
    }

    /// The constants the predictions use.
    pub fn config(&self) -> &PredictConfig {
        &self.cfg
    }

    /// Plans and predicts the whole-body gait for a step of `height_m` [m]. `Err`: the gait
    /// cannot be planned (the reason says which move and joint).
    pub fn predict_step(&self, height_m: f64) -> Result<PredictedStep, GaitError> {
        let t0 = std::time::Instant::now();
        let step = super::Step::new(height_m, RISER_X_M)?;
        let start = super::whole_body_start(&self.robot, &self.params, RISER_X_M);
        let plan = super::plan_whole_body(&self.robot, &self.params, start, step)?;
        let plan_wall_s = t0.elapsed().as_secs_f64();
        let t1 = std::time::Instant::now();
        let prediction = predict(&self.robot, &plan, &self.cfg)?;
        Ok(PredictedStep { plan, prediction, plan_wall_s, predict_wall_s: t1.elapsed().as_secs_f64() })
    }

    /// The thresholds of a step of `height_m` [m], as the table would give them; where the
    /// gait cannot be planned, no gait applies and the second value says why.
    pub fn thresholds(&self, height_m: f64) -> (Thresholds, String) {
        match self.predict_step(height_m) {
            Ok(p) => (p.thresholds(), String::new()),
            Err(e) => (
                Thresholds { height_m, whole_body: None, rear_body: None },
                format!("predicted: the whole-body gait cannot be planned: {e}"),
            ),
        }
    }
}

impl PredictedStep {
    /// T_wb and T_rb with the plan's durations and planned margins.
    pub fn thresholds(&self) -> Thresholds {
        let plan = &self.plan;
        let rear_margin =
            plan.segments.iter().filter(|s| s.start_s >= plan.rear_start_s).map(|s| s.min_margin_m).fold(f64::INFINITY, f64::min);
        Thresholds {
            height_m: plan.step.height_m,
            whole_body: Some(GaitEntry { energy_j: self.prediction.total_j, duration_s: plan.duration_s, min_margin_m: plan.min_margin_m }),
            rear_body: Some(GaitEntry {
                energy_j: self.prediction.rear_j,
                duration_s: plan.duration_s - plan.rear_start_s,
                min_margin_m: if rear_margin.is_finite() { rear_margin } else { plan.min_margin_m },
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::statics;

    fn cfg(params: &GaitParams) -> PredictConfig {
        PredictConfig::load_default(params).unwrap()
    }

    /// `plan` cut to its first instant (no rear part), for a prediction of that state held.
    fn first_state_only(plan: &Plan) -> Plan {
        Plan { duration_s: 0.0, rear_start_s: f64::INFINITY, ..plan.clone() }
    }

    #[test]
    fn a_held_state_costs_its_static_joule_heat_times_the_hold() {
        // A plan of one state held: no motion, so the energy is the closed form
        // Σ_j (τ_j / n K_t)² R · T over the statics' torques, plus the belts' holding.
        let (robot, params, plan) = crate::gait::ht_plan();
        let mut c = cfg(&params);
        let s = plan.sample(&robot, 0.0).unwrap();
        let frames = robot.frames(&s.q);
        let load = statics::static_load(&robot, &s.body, &frames, &s.stance, &plan.step, robot.gravity_m_s2).unwrap();
        let m = &robot.leg_motor;
        let legs_w: f64 = load.torques.iter().flatten().map(|t| (t / m.joint_torque_constant()).powi(2) * m.resistance_ohm).sum();
        // Sample only t = 0 of the plan (Δt longer than the plan), then hold 10 s.
        c.dt_s = 1e6;
        c.hold_s = 10.0;
        let first = first_state_only(&plan);
        let p = predict(&robot, &first, &c).unwrap();
        assert!(legs_w > 0.0, "the home stance loads the joints: {legs_w} W");
        assert!((p.joule_j - 10.0 * legs_w).abs() < 1e-6 * legs_w, "{} vs {}", p.joule_j, 10.0 * legs_w);
        assert!(p.mechanical_j.abs() < 1e-9 && p.rear_j == 0.0 && p.unsolved_samples == 0);
        assert!((p.total_j - (p.joule_j + p.tracks_j)).abs() < 1e-9);
        assert!((p.legs_j.iter().sum::<f64>() - p.joule_j).abs() < 1e-6);
    }

    #[test]
    fn a_track_motor_holds_the_sum_of_its_contacts_pulls() {
        let (_, params, _) = crate::gait::ht_plan();
        let c = cfg(&params);
        let one = |f: f64| {
            let i = c.track_motor.operating_point(f * c.sprocket_radius_m, 0.0).current;
            i * i * c.track_motor.resistance_ohm
        };
        // Closed form: I = τ / (n K_t) below the current limit, τ = R_s F.
        let kt = c.track_motor.joint_torque_constant();
        let i10 = 10.0 * c.sprocket_radius_m / kt;
        assert!((one(10.0) - i10 * i10 * c.track_motor.resistance_ohm).abs() < 1e-12);
        // Two 10 N pulls on one belt: one motor holds 20 N; on two belts: two hold 10 N each.
        let same = track_holding_power_w(&c, [(0, 10.0), (0, 10.0)].into_iter());
        let apart = track_holding_power_w(&c, [(0, 10.0), (2, 10.0)].into_iter());
        assert!((same - one(20.0)).abs() < 1e-12 && (apart - 2.0 * one(10.0)).abs() < 1e-12);
        assert!((same / apart - 2.0).abs() < 1e-9, "{same} vs {apart}");
        // Opposite pulls on one belt cancel at its sprocket.
        assert!(track_holding_power_w(&c, [(1, 7.0), (1, -7.0)].into_iter()).abs() < 1e-15);
    }

    #[test]
    fn a_belt_holds_at_most_its_friction_bound() {
        // Coulomb: |pull| <= mu N; a contact that does not press (N <= 0) holds nothing.
        assert_eq!(belt_pull_n(30.0, 100.0, 0.87), 30.0);
        assert!((belt_pull_n(-120.0, 100.0, 0.87) + 87.0).abs() < 1e-12);
        assert!((belt_pull_n(120.0, 100.0, 0.6) - 60.0).abs() < 1e-12);
        assert_eq!(belt_pull_n(5.0, -1.0, 0.87), 0.0);
        // Over a plan: no friction, no belt load (the tracks' energy is then zero, the legs'
        // unchanged), and over this plan the tracks' energy rises with friction (not a law:
        // opposite pulls on one belt cancel less as the bound loosens).
        let (robot, params, plan) = crate::gait::ht_plan();
        let at =
            |mu: f64| predict(&robot, &plan, &PredictConfig { floor_friction: mu, step_friction: mu, dt_s: 0.05, ..cfg(&params) }).unwrap();
        let (none, low, sim, high) = (at(0.0), at(0.3), at(0.87), at(100.0));
        assert_eq!(none.tracks_j, 0.0);
        assert!((none.joule_j - sim.joule_j).abs() < 1e-9 && (none.mechanical_j - sim.mechanical_j).abs() < 1e-9);
        assert!(
            0.0 < low.tracks_j && low.tracks_j < sim.tracks_j && sim.tracks_j < high.tracks_j,
            "{} {} {}",
            low.tracks_j,
            sim.tracks_j,
            high.tracks_j
        );
        // Each coefficient bounds its own surface's contacts: the start stance, held, stands
        // on the floor only.
        let first = first_state_only(&plan);
        let held = |floor: f64, step: f64| {
            let c = PredictConfig { floor_friction: floor, step_friction: step, dt_s: 1e6, hold_s: 10.0, ..cfg(&params) };
            predict(&robot, &first, &c).unwrap().tracks_j
        };
        assert_eq!(held(0.0, 0.87), 0.0);
        assert!(held(0.87, 0.0) > 0.0 && held(0.87, 0.0) == held(0.87, 0.87));
    }

    #[test]
    fn the_inertial_torques_do_no_net_work_over_a_rest_to_rest_gait() {
        // Second method for τ_d + n² J q̈ (DeNOC inverse dynamics with gravity off, plus the
        // rotors): the work-energy theorem. τ_d = M(q) q̈ + C(q, q̇) q̇ gives
        // τ_d · q̇ = d/dt (½ q̇ᵀ M q̇), so over a plan that starts and ends at rest the net
        // work of the inertial torques is zero, however large the work each way.
        let (robot, params, plan) = crate::gait::ht_plan();
        let c = PredictConfig { dt_s: 0.002, ..cfg(&params) };
        let mut ws = Workspace::new(&robot).unwrap();
        let (mut net, mut each_way, mut prev) = (0.0, 0.0, None::<(f64, f64, f64)>);
        let n = (plan.duration_s / c.dt_s).ceil() as usize;
        for k in 0..=n {
            let t = (k as f64 * c.dt_s).min(plan.duration_s);
            let s = plan.sample(&robot, t).unwrap();
            let tq = torques(&robot, &plan.step, &s, &c, &mut ws).unwrap();
            let (mut w, mut a) = (0.0, 0.0);
            for i in 0..4 {
                for j in 0..4 {
                    w += tq.inertial[i][j] * s.qd[i][j];
                    a += (tq.inertial[i][j] * s.qd[i][j]).abs();
                }
            }
            if let Some((t0, w0, a0)) = prev {
                net += 0.5 * (w0 + w) * (t - t0);
                each_way += 0.5 * (a0 + a) * (t - t0);
            }
            prev = Some((t, w, a));
        }
        assert!(each_way > 0.1, "the legs move: {each_way} J each way");
        assert!(net.abs() < 0.01 * each_way, "net {net} J of {each_way} J");
        // With the static load, the prediction grows with the rotor inertia (more positive
        // work to accelerate the joints) and splits consistently.
        let base = predict(&robot, &plan, &cfg(&params)).unwrap();
        let heavier = predict(&robot, &plan, &PredictConfig { rotor_inertia_kg_m2: 10.0 * c.rotor_inertia_kg_m2, ..cfg(&params) }).unwrap();
        assert!(heavier.mechanical_j > base.mechanical_j, "{} vs {}", heavier.mechanical_j, base.mechanical_j);
        assert!(base.rear_j > 0.0 && base.rear_j < base.total_j);
        let parts = base.mechanical_j + base.joule_j + base.tracks_j;
        assert!((base.total_j - parts).abs() < 1e-6 * base.total_j);
        assert!((base.legs_j.iter().sum::<f64>() - (base.mechanical_j + base.joule_j)).abs() < 1e-6 * base.total_j);
        assert_eq!(base.samples, (plan.duration_s / cfg(&params).dt_s).ceil() as usize + 2);
    }

    #[test]
    fn the_predicted_source_gives_the_prediction_or_the_planners_refusal() {
        use crate::thresholds::ThresholdSource;
        let predictor = PredictedThresholds::load_default().unwrap();
        let direct = predictor.predict_step(0.098).unwrap();
        let c = *predictor.config();
        let src = ThresholdSource::Predicted(Box::new(predictor));
        // The node's log names the terrain the prediction assumes.
        assert!(src.describe().contains(&format!("friction floor {}, step {}", c.floor_friction, c.step_friction)), "{}", src.describe());
        let (th, why) = src.lookup(0.098).unwrap();
        assert_eq!(th.t_wb_j(), Some(direct.prediction.total_j));
        assert_eq!(th.t_rb_j(), Some(direct.prediction.rear_j));
        assert_eq!(th.whole_body.unwrap().duration_s, direct.plan.duration_s);
        assert!(why.is_empty());
        // A step no leg reaches over: no gait applies, and the planner says why.
        let (th, why) = src.lookup(1.5).unwrap();
        assert!(!th.walking_available());
        assert!(why.contains("cannot be planned") && why.contains("too high"), "{why}");
        assert!(src.lookup(f64::NAN).is_err());
    }

    #[test]
    fn bad_constants_are_refused() {
        let (robot, params, plan) = crate::gait::ht_plan();
        let c = cfg(&params);
        assert!(predict(&robot, &plan, &PredictConfig { dt_s: 0.0, ..c }).is_err());
        assert!(predict(&robot, &plan, &PredictConfig { hold_s: f64::NAN, ..c }).is_err());
        assert!(predict(&robot, &plan, &PredictConfig { step_friction: -0.1, ..c }).is_err());
        assert!(PredictedThresholds::load_default().unwrap().with_friction(f64::NAN, 0.87).is_err());
    }
}
