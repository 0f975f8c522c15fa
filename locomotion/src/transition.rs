//! The refined locomotion mode transition of thesis 9.2, Fig. 9-2, as a ROS-free state machine.
//!
//! Rolling is the default. While the robot rolls over a step, the energy monitor measures
//! E_Rw (whole negotiation: from the front legs reaching the step) and E_Rr (rear body: from
//! the rear legs reaching it). The thresholds T_wb(h), T_rb(h) are the pre-studied walking
//! energies of the whole-body and rear-body climbing gaits (9.4, [`crate::thresholds`]). If
//! E_Rw > T_wb or E_Rr > T_rb the robot
//! 1. prepares: backs up until its tracks are clear of the step (9.5: "move backward for a
//!    small distance to make rear tracks get apart from the step"),
//! 2. walks one cycle of a climbing gait: whole-body (8.2) if the whole-negotiation window
//!    triggered before the rear legs reached the step, rear-body (8.3) otherwise,
//! 3. rolls again.
//!
//! It never switches in the middle of a gait: while walking, energies and events are
//! recorded but only the gait's own "done" or "failed" ends the walking mode. One transition
//! per negotiation: after the gait the robot rolls until the negotiation is finished.
//!
//! The comparison E_R > T is the tentative rule of Fig. 6-9 (`locomotion::decision`),
//! applied to each of the two windows. An optional confirmation window (the authors' earlier paper,
//! WorkPartner) requires the crossing to hold for a time [s] or a travelled distance [m]
//! before the switch; if the negotiation finishes inside the window, no switch is made.
//! It is off by default.
//!
//! Inputs are plain numbers with sim (or wall) time stamps `t_s` [s]; outputs are the mode
//! with its reason and the numbers behind each switch, the track speed command [m/s] while
//! rolling or preparing, and requests to the gait node.

use serde::Deserialize;

use crate::decision::{Decision, Threshold, decide};
use crate::negotiation::{Gait, NegotiationEvent};
use crate::params::{ParamError, ParamSet};
use crate::thresholds::{ThresholdError, ThresholdSource, Thresholds};

/// The tentative rule of Fig. 6-9 ([`crate::decision::decide`]) applied to one window:
/// does the measured rolling energy `measured_j` [J] exceed the threshold `threshold_j` [J]?
/// An energy the rule refuses (NaN, negative) never triggers a switch.
fn fires(measured_j: f64, threshold_j: f64) -> bool {
    matches!(Threshold::from_walking_prediction(threshold_j).and_then(|t| decide(measured_j, t)), Ok(Decision::SwitchToWalking))
}

/// Which criterion of Fig. 9-2 fired.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trigger {
    /// E_Rw > T_wb.
    WholeBody,
    /// E_Rr > T_rb.
    RearBody,
}

impl Trigger {
    pub const ALL: [Trigger; 2] = [Trigger::WholeBody, Trigger::RearBody];

    pub fn name(&self) -> &'static str {
        match self {
            Trigger::WholeBody => "whole_body",
            Trigger::RearBody => "rear_body",
        }
    }
}

/// Why the machine stopped the robot.
#[derive(Debug, Clone, PartialEq)]
pub enum StopReason {
    /// The step cannot be negotiated: no thresholds for its height, or the gait refused it
    /// before moving (e.g. out of the legs' workspace).
    CannotNegotiate(String),
    /// The gait failed after it had started.
    GaitFailed(String),
    /// Rolling made no forward progress for the stall time.
    Stalled(String),
    /// Backing up did not clear the step in time, or the gait node did not start the gait.
    Timeout(String),
    /// Stopped from outside (a node died, the user interrupted).
    External(String),
}

/// The kind of a [`StopReason`], without its message: what a program reading the mode
/// branches on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopKind {
    CannotNegotiate,
    GaitFailed,
    Stalled,
    Timeout,
    External,
}

impl StopKind {
    pub const ALL: [StopKind; 5] =
        [StopKind::CannotNegotiate, StopKind::GaitFailed, StopKind::Stalled, StopKind::Timeout, StopKind::External];
}

impl StopReason {
    pub fn kind(&self) -> StopKind {
        match self {
            StopReason::CannotNegotiate(_) => StopKind::CannotNegotiate,
            StopReason::GaitFailed(_) => StopKind::GaitFailed,
            StopReason::Stalled(_) => StopKind::Stalled,
            StopReason::Timeout(_) => StopKind::Timeout,
            StopReason::External(_) => StopKind::External,
        }
    }
    pub fn describe(&self) -> String {
        match self {
            StopReason::CannotNegotiate(m) => format!("cannot negotiate: {m}"),
            StopReason::GaitFailed(m) => format!("gait failed: {m}"),
            StopReason::Stalled(m) => format!("stalled: {m}"),
            StopReason::Timeout(m) => format!("timeout: {m}"),
            StopReason::External(m) => format!("stopped: {m}"),
        }
    }
}

/// The locomotion mode of Fig. 9-2.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    Rolling,
    /// Backing up before `gait`.
    Preparing(Gait),
    Walking(Gait),
    Stopped(StopReason),
}

/// The kind of a [`Mode`], without its gait or stop reason.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeKind {
    Rolling,
    Preparing,
    Walking,
    Stopped,
}

impl ModeKind {
    pub const ALL: [ModeKind; 4] = [ModeKind::Rolling, ModeKind::Preparing, ModeKind::Walking, ModeKind::Stopped];

    pub fn name(self) -> &'static str {
        match self {
            ModeKind::Rolling => "rolling",
            ModeKind::Preparing => "preparing",
            ModeKind::Walking => "walking",
            ModeKind::Stopped => "stopped",
        }
    }
}

impl Mode {
    pub fn kind(&self) -> ModeKind {
        match self {
            Mode::Rolling => ModeKind::Rolling,
            Mode::Preparing(_) => ModeKind::Preparing,
            Mode::Walking(_) => ModeKind::Walking,
            Mode::Stopped(_) => ModeKind::Stopped,
        }
    }
    pub fn name(&self) -> &'static str {
        self.kind().name()
    }
    pub fn stop_kind(&self) -> Option<StopKind> {
        match self {
            Mode::Stopped(r) => Some(r.kind()),
            _ => None,
        }
    }
    pub fn gait(&self) -> Option<Gait> {
        match self {
            Mode::Preparing(g) | Mode::Walking(g) => Some(*g),
            _ => None,
        }
    }
}

/// The latest energy state of the monitor (both windows of 9.1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnergySample {
    /// Whole-negotiation window open (front legs reached the step, not finished).
    pub whole_open: bool,
    /// E_Rw [J].
    pub e_rw_j: f64,
    /// Rear-body window open.
    pub rear_open: bool,
    /// E_Rr [J].
    pub e_rr_j: f64,
}

/// What the gait node reports about the gait it runs.
#[derive(Debug, Clone, PartialEq)]
pub enum GaitState {
    Idle,
    Running { progress: f64 },
    Done,
    Failed { progress: f64, message: String },
}

/// One input to the machine.
#[derive(Debug, Clone, PartialEq)]
pub enum Input {
    Energy(EnergySample),
    /// The step ahead: height [m] (0 = none) and riser position along the odometry x [m].
    Step {
        height_m: f64,
        riser_x_m: f64,
    },
    Event(NegotiationEvent),
    /// Gait status; `gait` is `None` when the gait node is idle.
    Gait {
        gait: Option<Gait>,
        state: GaitState,
    },
    /// Body position along the path (odometry x) [m].
    Odometry {
        x_m: f64,
    },
    /// Stop the robot now (fault elsewhere, user).
    Stop(String),
}

/// A request to the gait node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitRequest {
    pub gait: Gait,
    /// Step height [m].
    pub step_height_m: f64,
    /// Horizontal distance from the body origin to the riser along the body x axis [m].
    pub step_distance_m: f64,
}

/// A mode switch with its reason and the numbers behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeReport {
    /// Time of the switch [s].
    pub t_s: f64,
    pub mode: Mode,
    /// The criterion that fired, on the switch to preparing (and carried on after it).
    pub trigger: Option<Trigger>,
    pub reason: String,
    pub e_rw_j: f64,
    pub e_rr_j: f64,
    /// T_wb [J] for the step (None: no step known yet).
    pub t_wb_j: Option<f64>,
    /// T_rb [J] (None: no step known, or the rear-body gait does not apply).
    pub t_rb_j: Option<f64>,
    pub step_height_m: f64,
}

/// What the machine asks for after an input.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Output {
    /// A mode switch happened: publish it (latched).
    pub report: Option<ModeReport>,
    /// Start this gait.
    pub start_gait: Option<GaitRequest>,
}

/// The confirmation window against needless switching (off by default).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "ConfirmationParams")]
pub enum Confirmation {
    Off,
    /// The crossing must hold for this time [s].
    Time {
        duration_s: f64,
    },
    /// The crossing must hold while the robot travels this far forward [m].
    Distance {
        distance_m: f64,
    },
}

/// The confirmation window as ROS parameters: `kind` is `off`, `time` or `distance`; the
/// length of the other kind is present but unused (ROS parameters have no sum types).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfirmationParams {
    pub kind: String,
    /// Window length for `time` [s].
    pub duration_s: f64,
    /// Window length for `distance` [m].
    pub distance_m: f64,
}

impl TryFrom<ConfirmationParams> for Confirmation {
    type Error = String;
    fn try_from(p: ConfirmationParams) -> Result<Self, String> {
        match p.kind.as_str() {
            "off" => Ok(Confirmation::Off),
            "time" => Ok(Confirmation::Time { duration_s: p.duration_s }),
            "distance" => Ok(Confirmation::Distance { distance_m: p.distance_m }),
            other => Err(format!("confirmation.kind `{other}` is not `off`, `time` or `distance`")),
        }
    }
}

/// Parameters of the machine (`params/transition.yaml`, section `transition`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransitionParams {
    /// Switching enabled; false = rolling only (the thesis's comparison runs).
    pub enabled: bool,
    /// Track speed while rolling [m/s].
    pub rolling_speed_m_per_s: f64,
    /// Backing-up speed while preparing [m/s], > 0 (the command is its negative).
    pub preparation_speed_m_per_s: f64,
    /// Distance backed up in the preparation phase [m].
    pub preparation_distance_m: f64,
    /// Backing up that has not covered the distance after this time [s] stops the robot.
    pub preparation_timeout_s: f64,
    /// After backing up, the robot stands still this long [s] before the gait is asked
    /// for, so the gait is planned from a settled state.
    pub preparation_settle_s: f64,
    /// The gait node must report the requested gait running (or done) within this time [s].
    pub gait_start_timeout_s: f64,
    /// Rolling that advances less than `stall_distance_m` [m] in `stall_time_s` [s] while
    /// a negotiation is under way stops the robot.
    pub stall_distance_m: f64,
    pub stall_time_s: f64,
    pub confirmation: Confirmation,
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TransitionError {
    #[error("transition parameters: {0}")]
    Param(String),
    #[error("{0}")]
    Thresholds(#[from] ThresholdError),
}

impl From<ParamError> for TransitionError {
    fn from(e: ParamError) -> Self {
        TransitionError::Param(e.to_string())
    }
}

impl TransitionParams {
    /// The `transition` section of a parameter set, validated.
    pub fn from_params(set: &ParamSet) -> Result<Self, TransitionError> {
        let p: Self = set.section("transition")?;
        p.validate()?;
        Ok(p)
    }

    /// `params/transition.yaml` of this repository.
    pub fn load_default() -> Result<Self, TransitionError> {
        Self::from_params(&crate::params::load_default("transition.yaml", "/cricket_transition")?)
    }

    pub fn validate(&self) -> Result<(), TransitionError> {
        let pos = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(TransitionError::Param(format!("`transition.{name}` = {v}: must be finite and > 0")))
            }
        };
        pos("rolling_speed_m_per_s", self.rolling_speed_m_per_s)?;
        pos("preparation_speed_m_per_s", self.preparation_speed_m_per_s)?;
        pos("preparation_distance_m", self.preparation_distance_m)?;
        pos("preparation_timeout_s", self.preparation_timeout_s)?;
        if !self.preparation_settle_s.is_finite() || self.preparation_settle_s < 0.0 {
            return Err(TransitionError::Param(format!(
                "`transition.preparation_settle_s` = {}: must be finite and >= 0",
                self.preparation_settle_s
            )));
        }
        pos("gait_start_timeout_s", self.gait_start_timeout_s)?;
        pos("stall_distance_m", self.stall_distance_m)?;
        pos("stall_time_s", self.stall_time_s)?;
        match self.confirmation {
            Confirmation::Off => {}
            Confirmation::Time { duration_s } => pos("confirmation.duration_s", duration_s)?,
            Confirmation::Distance { distance_m } => pos("confirmation.distance_m", distance_m)?,
        }
        Ok(())
    }
}

/// Where the robot is in the negotiation of the current step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Before the front legs reach the step.
    Approaching,
    /// Front legs reached, rear legs not yet.
    FrontOn,
    /// Rear legs reached.
    RearOn,
    /// The whole robot is on the step.
    Finished,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Pending {
    trigger: Trigger,
    gait: Gait,
    since_t_s: f64,
    since_x_m: f64,
}

/// The state machine of Fig. 9-2.
#[derive(Debug, Clone)]
pub struct TransitionMachine {
    params: TransitionParams,
    source: ThresholdSource,
    mode: Mode,
    phase: Phase,
    energy: EnergySample,
    step_height_m: f64,
    riser_x_m: f64,
    thresholds: Option<Thresholds>,
    /// Where no gait applies to the step: why (the table's notes, the planner's refusal).
    no_gait_why: String,
    x_m: Option<f64>,
    pending: Option<Pending>,
    trigger: Option<Trigger>,
    transitioned: bool,
    /// Mode entry time [s] and position [m].
    entered_t_s: f64,
    entered_x_m: Option<f64>,
    /// Start of the current stall check: time [s] and position [m].
    stall_ref: Option<(f64, f64)>,
    /// Time of the gait request [s] and whether the gait node has shown it running.
    gait_started: bool,
    /// While preparing: when the backing-up distance was covered [s] and how far [m].
    settling: Option<(f64, f64)>,
    history: Vec<ModeReport>,
}

impl TransitionMachine {
    /// A machine in the rolling mode at time `t_s` [s], with its thresholds from `source`
    /// (a [`crate::thresholds::ThresholdTable`] or the prediction).
    pub fn new(params: TransitionParams, source: impl Into<ThresholdSource>, t_s: f64) -> Self {
        let mut m = Self {
            params,
            source: source.into(),
            mode: Mode::Rolling,
            phase: Phase::Approaching,
            energy: EnergySample::default(),
            step_height_m: 0.0,
            riser_x_m: 0.0,
            thresholds: None,
            no_gait_why: String::new(),
            x_m: None,
            pending: None,
            trigger: None,
            transitioned: false,
            entered_t_s: t_s,
            entered_x_m: None,
            stall_ref: None,
            gait_started: false,
            settling: None,
            history: vec![],
        };
        let r = m.report(t_s, "rolling is the default mode (Fig. 9-2)".into());
        m.history.push(r);
        m
    }

    pub fn mode(&self) -> &Mode {
        &self.mode
    }
    pub fn phase(&self) -> Phase {
        self.phase
    }
    /// Every mode switch so far, the initial rolling mode first.
    pub fn history(&self) -> &[ModeReport] {
        &self.history
    }
    /// The criterion that fired in this negotiation, if any.
    pub fn trigger(&self) -> Option<Trigger> {
        self.trigger
    }
    /// Did the robot switch to walking in this negotiation?
    pub fn transitioned(&self) -> bool {
        self.transitioned
    }
    pub fn thresholds(&self) -> Option<&Thresholds> {
        self.thresholds.as_ref()
    }
    pub fn energy(&self) -> &EnergySample {
        &self.energy
    }
    pub fn params(&self) -> &TransitionParams {
        &self.params
    }

    /// Track speed command [m/s]: the rolling speed while rolling, backing up while
    /// preparing, zero when stopped; `None` while walking (the gait drives the tracks).
    pub fn track_speed_m_per_s(&self) -> Option<f64> {
        match self.mode {
            Mode::Rolling if self.phase == Phase::Finished => Some(0.0),
            Mode::Rolling => Some(self.params.rolling_speed_m_per_s),
            Mode::Preparing(_) if self.settling.is_some() => Some(0.0),
            Mode::Preparing(_) => Some(-self.params.preparation_speed_m_per_s),
            Mode::Walking(_) => None,
            Mode::Stopped(_) => Some(0.0),
        }
    }

    fn report(&self, t_s: f64, reason: String) -> ModeReport {
        ModeReport {
            t_s,
            mode: self.mode.clone(),
            trigger: self.trigger,
            reason,
            e_rw_j: self.energy.e_rw_j,
            e_rr_j: self.energy.e_rr_j,
            t_wb_j: self.thresholds.and_then(|t| t.t_wb_j()),
            t_rb_j: self.thresholds.and_then(|t| t.t_rb_j()),
            step_height_m: self.step_height_m,
        }
    }

    fn switch(&mut self, t_s: f64, mode: Mode, reason: String, out: &mut Output) {
        self.mode = mode;
        self.entered_t_s = t_s;
        self.entered_x_m = self.x_m;
        self.stall_ref = self.x_m.map(|x| (t_s, x));
        let r = self.report(t_s, reason);
        self.history.push(r.clone());
        out.report = Some(r);
    }

    fn stop(&mut self, t_s: f64, why: StopReason, out: &mut Output) {
        let reason = why.describe();
        self.pending = None;
        self.switch(t_s, Mode::Stopped(why), reason, out);
    }

    /// Feed one input observed at time `t_s` [s].
    pub fn handle(&mut self, t_s: f64, input: Input) -> Output {
        let mut out = Output::default();
        if let Mode::Stopped(_) = self.mode {
            // Stopped is final: the robot holds still until restarted.
            if let Input::Energy(e) = input {
                self.energy = e;
            }
            return out;
        }
        match input {
            Input::Stop(why) => self.stop(t_s, StopReason::External(why), &mut out),
            Input::Step { height_m, riser_x_m } => self.on_step(t_s, height_m, riser_x_m, &mut out),
            Input::Event(e) => self.on_event(t_s, e, &mut out),
            Input::Energy(e) => {
                self.energy = e;
                // The monitor's windows are opened by the same events; if an event message
                // was lost, the open window still says where the negotiation is.
                if e.whole_open && self.phase == Phase::Approaching {
                    self.on_event(t_s, NegotiationEvent::FrontReached, &mut out);
                }
                if e.rear_open && self.phase == Phase::FrontOn {
                    self.on_event(t_s, NegotiationEvent::RearReached, &mut out);
                }
                self.decide(t_s, &mut out);
            }
            Input::Odometry { x_m } => {
                if !x_m.is_finite() {
                    return out;
                }
                self.x_m = Some(x_m);
                if self.entered_x_m.is_none() {
                    self.entered_x_m = Some(x_m);
                }
                self.on_motion(t_s, x_m, &mut out);
                self.decide(t_s, &mut out);
            }
            Input::Gait { gait, state } => self.on_gait(t_s, gait, state, &mut out),
        }
        self.check_timeouts(t_s, &mut out);
        out
    }

    fn on_step(&mut self, t_s: f64, height_m: f64, riser_x_m: f64, out: &mut Output) {
        if !height_m.is_finite() || !riser_x_m.is_finite() || height_m < 0.0 {
            self.stop(t_s, StopReason::CannotNegotiate(format!("step height {height_m} m is not valid")), out);
            return;
        }
        self.step_height_m = height_m;
        self.riser_x_m = riser_x_m;
        if height_m == 0.0 {
            // Flat ground: nothing to negotiate, nothing to look up.
            self.thresholds = None;
            return;
        }
        match self.source.lookup(height_m) {
            Ok((t, why)) => {
                self.thresholds = Some(t);
                self.no_gait_why = why;
            }
            Err(e) => {
                self.thresholds = None;
                self.stop(t_s, StopReason::CannotNegotiate(e.to_string()), out);
            }
        }
    }

    fn on_event(&mut self, t_s: f64, e: NegotiationEvent, out: &mut Output) {
        match e {
            NegotiationEvent::FrontReached => {
                if matches!(self.phase, Phase::Approaching | Phase::Finished) {
                    self.phase = Phase::FrontOn;
                    self.transitioned = false;
                    self.trigger = None;
                    self.pending = None;
                    self.stall_ref = self.x_m.map(|x| (t_s, x));
                }
            }
            NegotiationEvent::RearReached => {
                if self.phase != Phase::Finished {
                    self.phase = Phase::RearOn;
                }
            }
            NegotiationEvent::Finished => {
                let before = self.phase;
                self.phase = Phase::Finished;
                if let Some(p) = self.pending.take() {
                    // The confirmation window did its job: the step was done without walking.
                    let r = format!("negotiation finished inside the confirmation window of {} trigger: no switch", p.trigger.name());
                    if self.mode == Mode::Rolling {
                        self.switch(t_s, Mode::Rolling, r, out);
                    }
                } else if self.mode == Mode::Rolling && before != Phase::Finished {
                    self.switch(t_s, Mode::Rolling, "negotiation finished".into(), out);
                }
            }
            NegotiationEvent::Reset => {
                self.phase = Phase::Approaching;
                self.pending = None;
            }
        }
    }

    fn on_motion(&mut self, t_s: f64, x_m: f64, out: &mut Output) {
        match self.mode {
            Mode::Preparing(_) => {
                let start = self.entered_x_m.unwrap_or(x_m);
                if self.settling.is_none() && start - x_m >= self.params.preparation_distance_m {
                    self.settling = Some((t_s, start - x_m));
                }
                self.maybe_start_gait(t_s, out);
            }
            // A stall is a failure only when the energy rule can no longer act (switching
            // off, its one transition made, or no gait applies): otherwise the energy a stalled
            // robot keeps drawing is exactly what makes the rule switch (thesis 9.3: rolling
            // fails above 3 h_t "due to the track traction forces limitation").
            Mode::Rolling
                if matches!(self.phase, Phase::FrontOn | Phase::RearOn)
                    && !(self.params.enabled && !self.transitioned && self.thresholds.is_some_and(|t| t.walking_available())) =>
            {
                self.check_stall(t_s, x_m, out)
            }
            _ => {}
        }
    }

    fn check_stall(&mut self, t_s: f64, x_m: f64, out: &mut Output) {
        match self.stall_ref {
            None => self.stall_ref = Some((t_s, x_m)),
            Some((t0, x0)) => {
                if x_m - x0 >= self.params.stall_distance_m {
                    self.stall_ref = Some((t_s, x_m));
                } else if t_s - t0 >= self.params.stall_time_s {
                    let why = format!(
                        "rolling advanced {:.3} m in {:.1} s at the step (E_Rw {:.1} J, E_Rr {:.1} J)",
                        x_m - x0,
                        t_s - t0,
                        self.energy.e_rw_j,
                        self.energy.e_rr_j
                    );
                    let no_gait = self.params.enabled && self.thresholds.is_some_and(|t| !t.walking_available());
                    let reason = if no_gait {
                        StopReason::CannotNegotiate(format!(
                            "{why}, and no climbing gait applies to a {:.4} m step ({})",
                            self.step_height_m, self.no_gait_why
                        ))
                    } else {
                        StopReason::Stalled(why)
                    };
                    self.stop(t_s, reason, out);
                }
            }
        }
    }

    fn on_gait(&mut self, t_s: f64, gait: Option<Gait>, state: GaitState, out: &mut Output) {
        let Mode::Walking(ours) = self.mode else { return };
        if gait != Some(ours) {
            return;
        }
        match state {
            GaitState::Idle => {}
            GaitState::Running { .. } => self.gait_started = true,
            GaitState::Done => {
                let reason = format!("{} climbing gait cycle done: rolling again", ours.name());
                self.stall_ref = self.x_m.map(|x| (t_s, x));
                self.switch(t_s, Mode::Rolling, reason, out);
            }
            GaitState::Failed { progress, message } => {
                let why = if !self.gait_started && progress <= 0.0 {
                    StopReason::CannotNegotiate(format!("the {} gait refused the step: {message}", ours.name()))
                } else {
                    StopReason::GaitFailed(format!("{} gait at {:.0} %: {message}", ours.name(), progress * 100.0))
                };
                self.stop(t_s, why, out);
            }
        }
    }

    /// End of the preparation: backed up and settled -> walk one gait cycle.
    fn maybe_start_gait(&mut self, t_s: f64, out: &mut Output) {
        let (Mode::Preparing(gait), Some((t0, backed))) = (&self.mode, self.settling) else {
            return;
        };
        let gait = *gait;
        if t_s - t0 < self.params.preparation_settle_s {
            return;
        }
        let x = self.x_m.unwrap_or(0.0);
        let req = GaitRequest { gait, step_height_m: self.step_height_m, step_distance_m: self.riser_x_m - x };
        self.gait_started = false;
        self.settling = None;
        let reason = format!(
            "backed up {backed:.3} m, tracks clear of the step, settled {:.2} s: one {} climbing gait cycle",
            t_s - t0,
            gait.name()
        );
        self.switch(t_s, Mode::Walking(gait), reason, out);
        out.start_gait = Some(req);
    }

    fn check_timeouts(&mut self, t_s: f64, out: &mut Output) {
        self.maybe_start_gait(t_s, out);
        let dt = t_s - self.entered_t_s;
        match self.mode {
            Mode::Preparing(_) if dt > self.params.preparation_timeout_s => {
                let why =
                    format!("backing up did not cover {} m in {} s", self.params.preparation_distance_m, self.params.preparation_timeout_s);
                self.stop(t_s, StopReason::Timeout(why), out);
            }
            Mode::Walking(g) if !self.gait_started && dt > self.params.gait_start_timeout_s => {
                let why = format!("the gait node did not start the {} gait within {} s", g.name(), self.params.gait_start_timeout_s);
                self.stop(t_s, StopReason::Timeout(why), out);
            }
            _ => {}
        }
    }

    /// The decision of Fig. 9-2, only while rolling during a negotiation not yet switched.
    fn decide(&mut self, t_s: f64, out: &mut Output) {
        if self.mode != Mode::Rolling || !self.params.enabled || self.transitioned || !matches!(self.phase, Phase::FrontOn | Phase::RearOn)
        {
            return;
        }
        let Some(th) = self.thresholds else { return };
        let e = self.energy;
        let rear_fires = e.rear_open && th.t_rb_j().is_some_and(|t| fires(e.e_rr_j, t));
        let whole_fires = e.whole_open && th.t_wb_j().is_some_and(|t| fires(e.e_rw_j, t));
        let rear_reached = self.phase == Phase::RearOn || e.rear_open;
        let candidate = if rear_fires {
            Some((Trigger::RearBody, Gait::RearBody))
        } else if whole_fires {
            // Whole-body gait if the whole window fired before the rear legs reached the
            // step; rear-body otherwise (where that gait applies at this height).
            let gait = if rear_reached && th.rear_body.is_some() { Gait::RearBody } else { Gait::WholeBody };
            Some((Trigger::WholeBody, gait))
        } else {
            None
        };
        let Some((trigger, gait)) = candidate else {
            self.pending = None;
            return;
        };
        let x = self.x_m.unwrap_or(0.0);
        let pending = match self.pending {
            Some(p) if p.trigger == trigger && p.gait == gait => p,
            _ => Pending { trigger, gait, since_t_s: t_s, since_x_m: x },
        };
        let confirmed = match self.params.confirmation {
            Confirmation::Off => true,
            Confirmation::Time { duration_s } => t_s - pending.since_t_s >= duration_s,
            Confirmation::Distance { distance_m } => x - pending.since_x_m >= distance_m,
        };
        if !confirmed {
            self.pending = Some(pending);
            return;
        }
        self.pending = None;
        self.trigger = Some(trigger);
        self.transitioned = true;
        let reason = match trigger {
            Trigger::RearBody => {
                format!("E_Rr {:.1} J > T_rb {:.1} J: prepare for the rear_body gait", e.e_rr_j, th.t_rb_j().unwrap_or(f64::NAN))
            }
            Trigger::WholeBody => format!(
                "E_Rw {:.1} J > T_wb {:.1} J{}: prepare for the {} gait",
                e.e_rw_j,
                th.t_wb_j().unwrap_or(f64::NAN),
                if rear_reached { " after the rear legs reached the step" } else { " before the rear legs reached the step" },
                gait.name()
            ),
        };
        self.settling = None;
        self.switch(t_s, Mode::Preparing(gait), reason, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::thresholds::{GaitEntry, ThresholdTable};

    fn params() -> TransitionParams {
        TransitionParams {
            enabled: true,
            rolling_speed_m_per_s: 0.2,
            preparation_speed_m_per_s: 0.1,
            preparation_distance_m: 0.1,
            preparation_timeout_s: 5.0,
            preparation_settle_s: 0.0,
            gait_start_timeout_s: 2.0,
            stall_distance_m: 0.01,
            stall_time_s: 3.0,
            confirmation: Confirmation::Off,
        }
    }

    /// T_wb = 800 + 1000 h, T_rb = 300 + 500 h over h in [0.1, 0.4]; rear-body not at 0.4.
    fn table() -> ThresholdTable {
        let g = |e: f64| GaitEntry { energy_j: e, duration_s: 30.0, min_margin_m: 0.02 };
        let hs = vec![0.1, 0.2, 0.3, 0.4];
        ThresholdTable::new(
            "test".into(),
            hs.clone(),
            hs.iter().map(|h| Some(g(800.0 + 1000.0 * h))).collect(),
            vec![Some(g(350.0)), Some(g(400.0)), Some(g(450.0)), None],
            vec![String::new(); 4],
            "test",
        )
        .unwrap()
    }

    struct Run {
        m: TransitionMachine,
        t: f64,
        x: f64,
    }

    impl Run {
        fn new(p: TransitionParams, h: f64) -> Self {
            let mut m = TransitionMachine::new(p, table(), 0.0);
            m.handle(0.0, Input::Step { height_m: h, riser_x_m: 1.0 });
            m.handle(0.0, Input::Odometry { x_m: 0.0 });
            Run { m, t: 0.0, x: 0.0 }
        }
        fn at(&mut self, dt: f64, input: Input) -> Output {
            self.t += dt;
            self.m.handle(self.t, input)
        }
        fn go(&mut self, dt: f64, dx: f64) -> Output {
            self.x += dx;
            let x = self.x;
            self.at(dt, Input::Odometry { x_m: x })
        }
        fn energy(&mut self, whole: Option<f64>, rear: Option<f64>) -> Output {
            let e = EnergySample {
                whole_open: whole.is_some(),
                e_rw_j: whole.unwrap_or(0.0),
                rear_open: rear.is_some(),
                e_rr_j: rear.unwrap_or(0.0),
            };
            self.at(0.01, Input::Energy(e))
        }
        /// Back up until the machine asks for the gait; returns the request.
        fn back_up(&mut self) -> GaitRequest {
            for _ in 0..100 {
                if let Some(r) = self.go(0.1, -0.01).start_gait {
                    return r;
                }
            }
            panic!("no gait request; mode {:?}", self.m.mode());
        }
        fn modes(&self) -> Vec<&'static str> {
            self.m.history().iter().map(|r| r.mode.name()).collect()
        }
    }

    #[test]
    fn low_step_stays_rolling_to_the_end() {
        // Fig. 9-6: both energies stay below their thresholds.
        let mut r = Run::new(params(), 0.1);
        let th = *r.m.thresholds().unwrap();
        assert_eq!((th.t_wb_j(), th.t_rb_j()), (Some(900.0), Some(350.0)));
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        for k in 0..50 {
            r.go(0.1, 0.02);
            r.energy(Some(10.0 * k as f64), None);
        }
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        for k in 0..50 {
            r.go(0.1, 0.02);
            assert!(r.energy(Some(500.0 + 7.0 * k as f64), Some(6.9 * k as f64)).report.is_none());
            assert_eq!(r.m.track_speed_m_per_s(), Some(0.2));
        }
        r.at(0.1, Input::Event(NegotiationEvent::Finished));
        assert!(!r.m.transitioned());
        assert_eq!(r.m.trigger(), None);
        assert_eq!(r.modes(), ["rolling", "rolling"]);
        assert_eq!(r.m.history()[1].reason, "negotiation finished");
        assert_eq!(r.m.track_speed_m_per_s(), Some(0.0));
    }

    #[test]
    fn rear_body_trigger_backs_up_walks_one_cycle_and_rolls_again() {
        // Fig. 9-7: the switch on E_Rr > T_rb.
        let mut r = Run::new(params(), 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.go(0.1, 0.05);
        r.energy(Some(200.0), None);
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        r.go(0.1, 0.05);
        assert!(r.energy(Some(500.0), Some(400.0)).report.is_none(), "400 = T_rb is not > T_rb");
        let out = r.energy(Some(501.0), Some(400.5));
        let rep = out.report.expect("switch");
        assert_eq!(rep.mode, Mode::Preparing(Gait::RearBody));
        assert_eq!(rep.trigger, Some(Trigger::RearBody));
        assert_eq!((rep.e_rr_j, rep.t_rb_j, rep.t_wb_j), (400.5, Some(400.0), Some(1000.0)));
        assert!(rep.reason.contains("E_Rr 400.5 J > T_rb 400.0 J"), "{}", rep.reason);
        assert_eq!(r.m.track_speed_m_per_s(), Some(-0.1));
        let x_switch = r.x;
        let req = r.back_up();
        assert_eq!(req.gait, Gait::RearBody);
        assert!(x_switch - r.x >= 0.1 - 1e-12 && x_switch - r.x < 0.1 + 0.011);
        assert!((req.step_distance_m - (1.0 - r.x)).abs() < 1e-12);
        assert_eq!(req.step_height_m, 0.2);
        assert_eq!(r.m.mode(), &Mode::Walking(Gait::RearBody));
        assert_eq!(r.m.track_speed_m_per_s(), None);
        r.at(0.1, Input::Gait { gait: Some(Gait::RearBody), state: GaitState::Running { progress: 0.1 } });
        r.at(0.1, Input::Gait { gait: Some(Gait::RearBody), state: GaitState::Done });
        assert_eq!(r.m.mode(), &Mode::Rolling);
        r.at(0.1, Input::Event(NegotiationEvent::Finished));
        assert_eq!(r.modes(), ["rolling", "preparing", "walking", "rolling", "rolling"]);
        assert!(r.m.transitioned());
        assert_eq!(r.m.trigger(), Some(Trigger::RearBody));
    }

    #[test]
    fn whole_body_trigger_before_rear_legs_picks_the_whole_body_gait() {
        let mut r = Run::new(params(), 0.3);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.go(0.1, 0.05);
        let rep = r.energy(Some(1100.5), None).report.expect("switch");
        assert_eq!(rep.mode, Mode::Preparing(Gait::WholeBody));
        assert_eq!(rep.trigger, Some(Trigger::WholeBody));
        assert!(rep.reason.contains("before the rear legs"), "{}", rep.reason);
        assert_eq!(r.back_up().gait, Gait::WholeBody);
    }

    #[test]
    fn whole_body_trigger_after_rear_legs_picks_the_rear_body_gait_where_it_applies() {
        let mut r = Run::new(params(), 0.3);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        r.go(0.1, 0.05);
        let rep = r.energy(Some(1101.0), Some(100.0)).report.expect("switch");
        assert_eq!(rep.mode, Mode::Preparing(Gait::RearBody));
        assert_eq!(rep.trigger, Some(Trigger::WholeBody));
        // At 0.4 m the rear-body gait does not apply: whole-body even after the rear legs.
        let mut r = Run::new(params(), 0.4);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        r.go(0.1, 0.05);
        assert_eq!(r.m.thresholds().unwrap().t_rb_j(), None);
        let rep = r.energy(Some(1201.0), Some(99999.0)).report.expect("switch");
        assert_eq!(rep.mode, Mode::Preparing(Gait::WholeBody));
        assert_eq!(rep.t_rb_j, None);
    }

    #[test]
    fn never_switches_mid_gait_and_only_once_per_negotiation() {
        let mut r = Run::new(params(), 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        r.go(0.1, 0.05);
        r.energy(Some(600.0), Some(401.0));
        r.back_up();
        // During the gait: energies far above both thresholds, events, odometry, idle or
        // other-gait status: still walking, nothing asked.
        r.at(0.1, Input::Gait { gait: Some(Gait::RearBody), state: GaitState::Running { progress: 0.2 } });
        for k in 0..20 {
            let o = r.energy(Some(5000.0 + k as f64), Some(5000.0));
            assert_eq!(o, Output::default());
            assert_eq!(r.go(1.0, 0.05), Output::default());
            r.at(0.1, Input::Gait { gait: Some(Gait::WholeBody), state: GaitState::Done });
            r.at(0.1, Input::Gait { gait: None, state: GaitState::Idle });
            r.at(0.1, Input::Event(NegotiationEvent::RearReached));
            assert_eq!(r.m.mode(), &Mode::Walking(Gait::RearBody), "k={k}");
        }
        r.at(0.1, Input::Gait { gait: Some(Gait::RearBody), state: GaitState::Done });
        assert_eq!(r.m.mode(), &Mode::Rolling);
        // Rolling again with energies above the thresholds: no second switch.
        for _ in 0..5 {
            r.go(0.1, 0.05);
            assert!(r.energy(Some(9000.0), Some(9000.0)).report.is_none());
        }
        assert_eq!(r.modes(), ["rolling", "preparing", "walking", "rolling"]);
    }

    #[test]
    fn no_transition_rolls_on_and_a_stall_stops_the_robot() {
        let mut p = params();
        p.enabled = false;
        let mut r = Run::new(p, 0.4);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.go(0.1, 0.05);
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        // Last progress (0.05 m) at t = 0.2 s; then 0.1 mm per step, < 1 cm in total.
        let t_progress = 0.2;
        while r.t + 0.11 < t_progress + 3.0 {
            assert!(r.energy(Some(1e5), Some(1e5)).report.is_none(), "t={}", r.t);
            assert!(r.go(0.1, 0.0001).report.is_none(), "t={}", r.t);
        }
        let mut stopped = None;
        for _ in 0..5 {
            if let Some(rep) = r.go(0.1, 0.0001).report {
                stopped = Some(rep);
                break;
            }
        }
        assert!(r.t - t_progress >= 3.0 && r.t - t_progress < 3.2, "{}", r.t);
        let rep = stopped.expect("stall");
        assert!(matches!(rep.mode, Mode::Stopped(StopReason::Stalled(_))), "{rep:?}");
        assert_eq!(r.m.track_speed_m_per_s(), Some(0.0));
        assert!(!r.m.transitioned());
        // Stopped is final.
        assert!(r.at(0.1, Input::Event(NegotiationEvent::Finished)).report.is_none());
    }

    #[test]
    fn time_confirmation_window_delays_and_can_avoid_the_switch() {
        let mut p = params();
        p.confirmation = Confirmation::Time { duration_s: 1.0 };
        // Case 1: the crossing persists for the window: switch 1 s after it.
        let mut r = Run::new(p.clone(), 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        let t_cross = r.t + 0.01;
        let mut switched_at = None;
        for k in 0..200 {
            let o = r.energy(Some(600.0), Some(401.0 + k as f64));
            r.go(0.0, 0.001);
            if o.report.is_some() {
                switched_at = Some(r.t);
                break;
            }
        }
        let t = switched_at.expect("switch after the window");
        assert!(t - t_cross >= 1.0 - 1e-9 && t - t_cross < 1.0 + 0.011, "{}", t - t_cross);
        // Case 2: the negotiation finishes inside the window: no switch at all.
        let mut r = Run::new(p, 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        for _ in 0..50 {
            assert!(r.energy(Some(600.0), Some(450.0)).report.is_none());
        }
        let rep = r.at(0.1, Input::Event(NegotiationEvent::Finished)).report.unwrap();
        assert!(rep.reason.contains("confirmation window"), "{}", rep.reason);
        assert!(!r.m.transitioned());
        assert_eq!(r.modes(), ["rolling", "rolling"]);
    }

    #[test]
    fn distance_confirmation_window_counts_forward_travel() {
        let mut p = params();
        p.confirmation = Confirmation::Distance { distance_m: 0.05 };
        let mut r = Run::new(p, 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        r.energy(Some(600.0), Some(401.0));
        // Time passes without travel: no switch however long (below the stall time).
        for _ in 0..20 {
            assert!(r.energy(Some(600.0), Some(402.0)).report.is_none());
        }
        let mut travelled = 0.0;
        loop {
            travelled += 0.01;
            let o = r.go(0.01, 0.01);
            if o.report.is_some() {
                break;
            }
            assert!(travelled < 0.1, "no switch after {travelled} m");
        }
        assert!((travelled - 0.05f64).abs() < 1e-9, "{travelled}");
        assert_eq!(r.m.mode(), &Mode::Preparing(Gait::RearBody));
    }

    #[test]
    fn gait_refusal_is_cannot_negotiate_and_mid_gait_failure_is_gait_failed() {
        for (progress, running_first, want_cannot) in [(0.0, false, true), (0.4, true, false)] {
            let mut r = Run::new(params(), 0.2);
            r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
            r.at(0.1, Input::Event(NegotiationEvent::RearReached));
            r.energy(Some(600.0), Some(401.0));
            r.back_up();
            if running_first {
                r.at(0.1, Input::Gait { gait: Some(Gait::RearBody), state: GaitState::Running { progress } });
            }
            let state = GaitState::Failed { progress, message: "out of workspace".into() };
            let rep = r.at(0.1, Input::Gait { gait: Some(Gait::RearBody), state }).report.unwrap();
            match rep.mode {
                Mode::Stopped(StopReason::CannotNegotiate(m)) if want_cannot => assert!(m.contains("refused"), "{m}"),
                Mode::Stopped(StopReason::GaitFailed(m)) if !want_cannot => assert!(m.contains("40 %"), "{m}"),
                other => panic!("{other:?}"),
            }
            assert_eq!(r.m.track_speed_m_per_s(), Some(0.0));
        }
    }

    #[test]
    fn out_of_table_step_and_timeouts_stop_the_robot() {
        let mut m = TransitionMachine::new(params(), table(), 0.0);
        let rep = m.handle(0.0, Input::Step { height_m: 0.5, riser_x_m: 1.0 }).report.unwrap();
        match rep.mode {
            Mode::Stopped(StopReason::CannotNegotiate(msg)) => assert!(msg.contains("outside"), "{msg}"),
            other => panic!("{other:?}"),
        }
        // Flat ground is not a step: keeps rolling.
        let mut m = TransitionMachine::new(params(), table(), 0.0);
        assert!(m.handle(0.0, Input::Step { height_m: 0.0, riser_x_m: 0.0 }).report.is_none());
        assert_eq!(m.mode(), &Mode::Rolling);
        // Backing up blocked: preparation timeout.
        let mut r = Run::new(params(), 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        r.energy(Some(600.0), Some(401.0));
        for _ in 0..60 {
            r.go(0.1, 0.0);
        }
        assert!(matches!(r.m.mode(), Mode::Stopped(StopReason::Timeout(_))), "{:?}", r.m.mode());
        // The gait node never answers: gait start timeout.
        let mut r = Run::new(params(), 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        r.energy(Some(600.0), Some(401.0));
        r.back_up();
        for _ in 0..25 {
            r.go(0.1, 0.0);
        }
        match r.m.mode() {
            Mode::Stopped(StopReason::Timeout(m)) => assert!(m.contains("did not start"), "{m}"),
            other => panic!("{other:?}"),
        }
        // An external stop.
        let mut r = Run::new(params(), 0.2);
        let rep = r.at(0.1, Input::Stop("cricket_gait died".into())).report.unwrap();
        assert_eq!(rep.reason, "stopped: cricket_gait died");
    }

    #[test]
    fn open_windows_stand_in_for_lost_events() {
        // No FRONT_REACHED / REAR_REACHED message arrives, but the monitor's windows are
        // open: the rear-body rule still applies, with the rear-body gait.
        let mut r = Run::new(params(), 0.2);
        r.go(0.1, 0.05);
        assert!(r.energy(Some(100.0), None).report.is_none());
        assert_eq!(r.m.phase(), Phase::FrontOn);
        let rep = r.energy(Some(600.0), Some(401.0)).report.expect("switch");
        assert_eq!(r.m.phase(), Phase::RearOn);
        assert_eq!(rep.mode, Mode::Preparing(Gait::RearBody));
    }

    #[test]
    fn preparation_ends_standing_still_for_the_settle_time() {
        let mut p = params();
        p.preparation_settle_s = 0.5;
        let mut r = Run::new(p, 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        r.energy(Some(600.0), Some(401.0));
        // Back up 0.1 m in steps of 0.0101 m: still backing for nine of them.
        for _ in 0..9 {
            assert!(r.go(0.1, -0.0101).start_gait.is_none());
            assert_eq!(r.m.track_speed_m_per_s(), Some(-0.1));
        }
        assert!(r.go(0.1, -0.0101).start_gait.is_none());
        let t_covered = r.t;
        assert_eq!(r.m.track_speed_m_per_s(), Some(0.0), "standing still while settling");
        let mut asked = None;
        for _ in 0..20 {
            if let Some(req) = r.go(0.05, 0.0).start_gait {
                asked = Some((r.t, req));
                break;
            }
            assert_eq!(r.m.mode(), &Mode::Preparing(Gait::RearBody));
        }
        let (t, req) = asked.expect("gait request after settling");
        assert!(t - t_covered >= 0.5 - 1e-9 && t - t_covered < 0.5 + 0.051, "{}", t - t_covered);
        assert_eq!(req.gait, Gait::RearBody);
        assert!(r.m.history().last().unwrap().reason.contains("settled"), "{:?}", r.m.history().last());
    }

    #[test]
    fn where_no_gait_applies_a_stall_is_cannot_negotiate_with_the_calibration_reason() {
        let g = |e: f64| GaitEntry { energy_j: e, duration_s: 30.0, min_margin_m: 0.02 };
        let table = ThresholdTable::new(
            "test".into(),
            vec![0.1, 0.2],
            vec![Some(g(900.0)), None],
            vec![Some(g(350.0)), None],
            vec![String::new(), "whole-body: phase 2a refused".into()],
            "test",
        )
        .unwrap();
        let mut m = TransitionMachine::new(params(), table, 0.0);
        m.handle(0.0, Input::Step { height_m: 0.2, riser_x_m: 1.0 });
        let (mut t, x) = (0.0, 0.0);
        m.handle(t, Input::Odometry { x_m: x });
        m.handle(t, Input::Event(NegotiationEvent::FrontReached));
        let mut rep = None;
        while rep.is_none() && t < 10.0 {
            t += 0.1;
            // Energies far above any threshold: with no gait there is nothing to switch to.
            let e = EnergySample { whole_open: true, e_rw_j: 1e6, rear_open: false, e_rr_j: 0.0 };
            assert!(m.handle(t, Input::Energy(e)).start_gait.is_none());
            rep = m.handle(t, Input::Odometry { x_m: x }).report;
        }
        let rep = rep.expect("a stall stop");
        assert!(t >= params().stall_time_s && t < params().stall_time_s + 0.2, "t {t}");
        match &rep.mode {
            Mode::Stopped(StopReason::CannotNegotiate(why)) => {
                assert!(why.contains("no climbing gait applies") && why.contains("phase 2a refused"), "{why}")
            }
            other => panic!("{other:?}"),
        }
        assert_eq!((rep.t_wb_j, rep.t_rb_j), (None, None));
        assert!(!m.transitioned());
        assert_eq!(m.track_speed_m_per_s(), Some(0.0));
    }

    #[test]
    fn with_switching_on_a_stall_waits_for_the_energy_rule() {
        // Stalled at the riser far longer than the stall time: the energy keeps rising and
        // the rule switches; no stall stop before it.
        let mut r = Run::new(params(), 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        for k in 0..100 {
            r.go(0.1, 0.0);
            let o = r.energy(Some(20.0 * k as f64), None);
            if k * 20 <= 1000 {
                assert!(o.report.is_none(), "k={k}: {:?}", o.report);
            } else {
                assert_eq!(o.report.expect("switch").mode, Mode::Preparing(Gait::WholeBody));
                return;
            }
        }
        panic!("no switch");
    }

    #[test]
    fn invalid_energies_never_trigger() {
        let mut r = Run::new(params(), 0.2);
        r.at(0.1, Input::Event(NegotiationEvent::FrontReached));
        r.at(0.1, Input::Event(NegotiationEvent::RearReached));
        for e in [f64::NAN, f64::INFINITY, -1e9] {
            assert!(r.energy(Some(e), Some(e)).report.is_none(), "{e}");
        }
        assert_eq!(r.m.mode(), &Mode::Rolling);
        assert!(r.energy(Some(10.0), Some(400.1)).report.is_some());
    }

    #[test]
    fn shipped_parameters_load_and_validate() {
        let p = TransitionParams::load_default().unwrap();
        assert_eq!(p.confirmation, Confirmation::Off, "the confirmation window is off by default");
        assert!(p.enabled);
        let mut bad = p.clone();
        bad.stall_time_s = f64::NAN;
        assert!(bad.validate().unwrap_err().to_string().contains("stall_time_s"));
    }
}
