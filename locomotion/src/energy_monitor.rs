//! On-line energy of a step negotiation while rolling (thesis 3.3.2, 6.1, 9.1-9.2): the
//! energy-monitor node's logic, without ROS.
//!
//! Each motor's drawn power comes from its measured armature voltage U [V] and current
//! I [A] by eq. 6.2 ([`crate::motor::drawn_power_from_measurement`]: the mechanical part
//! U I − I² R only when positive, the Joule part I² R always), and is integrated over the
//! samples' stamps [s] by the trapezoidal rule ([`crate::motor::EnergyIntegrator`]).
//!
//! Two windows of the summed energy are kept (9.1):
//! - E_Rw, the whole negotiation: from the moment the front legs reach the step to the
//!   end of the negotiation;
//! - E_Rr, the rear-body negotiation: from the moment the rear legs reach it to the end.
//!
//! A window edge falls between two samples in general: the power is taken as linear
//! between samples (what the trapezoidal rule assumes), so the energy up to an instant
//! inside an interval is the integral of that line. Events may arrive after samples that
//! are already later than the event's stamp (two topics, two DDS paths): a short history
//! of the cumulative energy (`event_lookback_s`) lets such an event still open its window
//! at its own stamp.
//!
//! Bad input never panics and never poisons the sums: a sample with a NaN, mismatched
//! array sizes, a changed motor set or a stamp that does not advance is rejected with a
//! reason (and counted); a gap longer than `max_gap_s` is integrated across (the best
//! estimate there is) and reported.
use std::collections::VecDeque;

use crate::motor::{EnergyIntegrator, drawn_power_from_measurement};
use crate::negotiation::NegotiationEvent;

/// Configuration, from `params/energy_monitor.yaml` and the motor files.
#[derive(Debug, Clone, PartialEq)]
pub struct MonitorConfig {
    /// Armature resistance R_a [Ω] of each motor, by a rule on the motor's name: the first
    /// `(substring, R)` whose substring the name contains, else `default_resistance_ohm`.
    pub resistance_rules: Vec<(String, f64)>,
    pub default_resistance_ohm: f64,
    /// A gap between samples longer than this is reported [s].
    pub max_gap_s: f64,
    /// How far back an event's stamp may lie behind the newest sample and still open or
    /// close its window exactly [s].
    pub event_lookback_s: f64,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MonitorConfigError {
    #[error("energy monitor: {what} = {value} must be finite and > 0")]
    NotPositive { what: String, value: f64 },
}

/// One motor-state message: stamp [s] and arrays parallel to `names`. `torque` and `speed`
/// are not used for energy but must be empty or of the same length.
#[derive(Debug, Clone, Copy)]
pub struct MotorSample<'a> {
    pub stamp_s: f64,
    pub names: &'a [String],
    pub voltage: &'a [f64],
    pub current: &'a [f64],
    pub torque: &'a [f64],
    pub speed: &'a [f64],
}

/// Why a sample was not integrated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Rejected {
    #[error("no motors in the message")]
    Empty,
    #[error("array `{array}` has {len} elements for {names} motor names")]
    SizeMismatch { array: &'static str, len: usize, names: usize },
    #[error("{field} of motor `{motor}` is {value}")]
    NotFinite { motor: String, field: &'static str, value: f64 },
    #[error("stamp {stamp_s} s is not finite")]
    BadStamp { stamp_s: f64 },
    #[error("stamp {stamp_s} s is not after the last sample's {last_s} s")]
    StampNotIncreasing { stamp_s: f64, last_s: f64 },
    #[error("motor names {got:?} differ from the motors seen first {expected:?}")]
    MotorSetChanged { expected: Vec<String>, got: Vec<String> },
    #[error("motor name `{0}` appears twice")]
    DuplicateMotor(String),
}

/// What a sample did besides adding energy.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Accepted {
    /// Time since the previous sample when it exceeded `max_gap_s` [s].
    pub gap_s: Option<f64>,
}

/// What an event did.
#[derive(Debug, Clone, PartialEq)]
pub enum EventOutcome {
    /// Negotiation `n` started: the whole-negotiation window is open.
    WholeOpened {
        negotiation: u32,
    },
    RearOpened,
    /// Both open windows closed at the event's stamp.
    Closed,
    Reset,
    /// Nothing changed, and why.
    Ignored(String),
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Window {
    start_s: f64,
    end_s: Option<f64>,
    /// Cumulative energy at `start_s`, once a sample at or after it arrived [J].
    start_energy: Option<f64>,
    /// Window energy once a sample at or after `end_s` arrived [J].
    frozen: Option<f64>,
}

impl Window {
    fn open(&self) -> bool {
        self.end_s.is_none()
    }
}

/// One window as reported.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WindowState {
    /// Opened and not yet closed.
    pub open: bool,
    /// Ever opened in this negotiation.
    pub started: bool,
    /// Stamp of the opening event [s] (0 when never opened).
    pub start_s: f64,
    /// Energy in the window so far, or its final value once closed [J].
    pub energy_j: f64,
}

/// Everything the node publishes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Snapshot {
    pub negotiation: u32,
    pub whole: WindowState,
    pub rear: WindowState,
    /// Energy of all motors since the first sample [J].
    pub total_energy_j: f64,
    /// Total drawn power at the last sample [W].
    pub power_w: f64,
    /// Per motor, in first-seen order: name and energy since the first sample [J].
    pub motors: Vec<(String, f64)>,
    /// Stamp of the last sample integrated [s].
    pub last_sample_s: Option<f64>,
    /// Samples rejected so far.
    pub dropped: u64,
}

#[derive(Debug)]
struct Motor {
    name: String,
    resistance_ohm: f64,
    energy: EnergyIntegrator,
}

/// The energy monitor's state.
#[derive(Debug)]
pub struct EnergyMonitor {
    cfg: MonitorConfig,
    motors: Vec<Motor>,
    /// (stamp [s], cumulative energy [J], total power [W]) of recent samples, oldest first.
    history: VecDeque<(f64, f64, f64)>,
    negotiation: u32,
    whole: Option<Window>,
    rear: Option<Window>,
    dropped: u64,
    /// The message index of each known motor, refilled by every sample (so a good sample
    /// allocates nothing once the history has reached its length).
    index: Vec<usize>,
}

impl EnergyMonitor {
    pub fn new(cfg: MonitorConfig) -> Result<Self, MonitorConfigError> {
        let mut checks: Vec<(String, f64)> = vec![
            ("default_resistance_ohm".into(), cfg.default_resistance_ohm),
            ("max_gap_s".into(), cfg.max_gap_s),
            ("event_lookback_s".into(), cfg.event_lookback_s),
        ];
        for (pat, r) in &cfg.resistance_rules {
            checks.push((format!("resistance of motors matching `{pat}`"), *r));
        }
        for (what, value) in checks {
            if !value.is_finite() || value <= 0.0 {
                return Err(MonitorConfigError::NotPositive { what, value });
            }
        }
        Ok(EnergyMonitor {
            cfg,
            motors: Vec::new(),
            history: VecDeque::new(),
            negotiation: 0,
            whole: None,
            rear: None,
            dropped: 0,
            index: Vec::new(),
        })
    }

    /// R_a [Ω] the monitor uses for a motor name.
    pub fn resistance_for(&self, name: &str) -> f64 {
        self.cfg
            .resistance_rules
            .iter()
            .find(|(pat, _)| name.contains(pat.as_str()))
            .map(|(_, r)| *r)
            .unwrap_or(self.cfg.default_resistance_ohm)
    }

    /// Checks a sample and writes into `idx` the message index of each known motor.
    fn validate(&self, s: &MotorSample, idx: &mut Vec<usize>) -> Result<(), Rejected> {
        let n = s.names.len();
        if n == 0 {
            return Err(Rejected::Empty);
        }
        for (array, len, optional) in [
            ("voltage", s.voltage.len(), false),
            ("current", s.current.len(), false),
            ("torque", s.torque.len(), true),
            ("speed", s.speed.len(), true),
        ] {
            if len != n && !(optional && len == 0) {
                return Err(Rejected::SizeMismatch { array, len, names: n });
            }
        }
        if !s.stamp_s.is_finite() {
            return Err(Rejected::BadStamp { stamp_s: s.stamp_s });
        }
        for k in 0..n {
            for (field, v) in [("voltage", s.voltage[k]), ("current", s.current[k])] {
                if !v.is_finite() {
                    return Err(Rejected::NotFinite { motor: s.names[k].clone(), field, value: v });
                }
            }
        }
        for (i, a) in s.names.iter().enumerate() {
            if s.names[..i].contains(a) {
                return Err(Rejected::DuplicateMotor(a.clone()));
            }
        }
        if let Some(&(last_s, _, _)) = self.history.back()
            && s.stamp_s <= last_s
        {
            return Err(Rejected::StampNotIncreasing { stamp_s: s.stamp_s, last_s });
        }
        // Index of each known motor in the message (the first message fixes the set).
        idx.clear();
        if self.motors.is_empty() {
            idx.extend(0..n);
            return Ok(());
        }
        for m in &self.motors {
            match s.names.iter().position(|x| *x == m.name) {
                Some(k) if n == self.motors.len() => idx.push(k),
                _ => {
                    return Err(Rejected::MotorSetChanged {
                        expected: self.motors.iter().map(|m| m.name.clone()).collect(),
                        got: s.names.to_vec(),
                    });
                }
            }
        }
        Ok(())
    }

    /// Integrate one motor-state message.
    pub fn add_sample(&mut self, s: &MotorSample) -> Result<Accepted, Rejected> {
        let mut idx = std::mem::take(&mut self.index);
        if let Err(e) = self.validate(s, &mut idx) {
            self.index = idx;
            self.dropped += 1;
            return Err(e);
        }
        if self.motors.is_empty() {
            self.motors = s
                .names
                .iter()
                .map(|n| Motor { name: n.clone(), resistance_ohm: self.resistance_for(n), energy: EnergyIntegrator::new() })
                .collect();
        }
        let gap_s = self.history.back().map(|&(t, _, _)| s.stamp_s - t).filter(|&dt| dt > self.cfg.max_gap_s);
        let mut total_p = 0.0;
        let mut total_e = 0.0;
        for (m, &k) in self.motors.iter_mut().zip(&idx) {
            let p = drawn_power_from_measurement(s.voltage[k], s.current[k], m.resistance_ohm);
            m.energy.add(s.stamp_s, p);
            total_p += p;
            total_e += m.energy.energy();
        }
        self.history.push_back((s.stamp_s, total_e, total_p));
        while self.history.len() > 2 && self.history.get(1).is_some_and(|&(t, _, _)| t < s.stamp_s - self.cfg.event_lookback_s) {
            self.history.pop_front();
        }
        self.index = idx;
        self.settle();
        Ok(Accepted { gap_s })
    }

    /// Cumulative energy at `t` [J], with power linear between samples; before the oldest
    /// sample kept it is the oldest value, after the newest the newest.
    fn energy_at(&self, t: f64) -> f64 {
        let (Some(&first), Some(&last)) = (self.history.front(), self.history.back()) else {
            return 0.0;
        };
        if t <= first.0 {
            return first.1;
        }
        if t >= last.0 {
            return last.1;
        }
        // First sample after t.
        let i = self.history.partition_point(|&(ts, _, _)| ts <= t);
        let (t0, e0, p0) = self.history[i - 1];
        let (t1, _, p1) = self.history[i];
        let dt = t - t0;
        e0 + p0 * dt + 0.5 * (p1 - p0) / (t1 - t0) * dt * dt
    }

    /// Fix the edges of the windows that the samples have reached.
    fn settle(&mut self) {
        let Some(&(t_last, _, _)) = self.history.back() else { return };
        let mut ws = [self.whole, self.rear];
        for w in ws.iter_mut().flatten() {
            if w.start_energy.is_none() && t_last >= w.start_s {
                w.start_energy = Some(self.energy_at(w.start_s));
            }
            if let (Some(end), Some(e0), None) = (w.end_s, w.start_energy, w.frozen)
                && t_last >= end
            {
                w.frozen = Some((self.energy_at(end) - e0).max(0.0));
            }
        }
        [self.whole, self.rear] = ws;
    }

    /// Apply a negotiation event stamped `stamp_s` [s].
    pub fn event(&mut self, ev: NegotiationEvent, stamp_s: f64) -> EventOutcome {
        if !stamp_s.is_finite() {
            return EventOutcome::Ignored(format!("event stamp {stamp_s} is not finite"));
        }
        let fresh = |t: f64| Window { start_s: t, ..Default::default() };
        let outcome = match ev {
            NegotiationEvent::FrontReached => match self.whole {
                Some(w) if w.open() => EventOutcome::Ignored("front legs already reached the step".into()),
                _ => {
                    self.negotiation += 1;
                    self.whole = Some(fresh(stamp_s));
                    self.rear = None;
                    EventOutcome::WholeOpened { negotiation: self.negotiation }
                }
            },
            NegotiationEvent::RearReached => match (self.whole, self.rear) {
                (Some(w), _) if !w.open() => EventOutcome::Ignored("the negotiation is already finished".into()),
                (None, _) => EventOutcome::Ignored("rear legs reached the step before the front legs".into()),
                (_, Some(_)) => EventOutcome::Ignored("rear legs already reached the step".into()),
                (Some(w), None) if stamp_s < w.start_s => {
                    EventOutcome::Ignored(format!("rear event at {stamp_s} s is before the front event at {} s", w.start_s))
                }
                _ => {
                    self.rear = Some(fresh(stamp_s));
                    EventOutcome::RearOpened
                }
            },
            NegotiationEvent::Finished => match self.whole {
                Some(w) if w.open() => {
                    if stamp_s < w.start_s {
                        EventOutcome::Ignored(format!("finish at {stamp_s} s is before the start at {} s", w.start_s))
                    } else {
                        for slot in [&mut self.whole, &mut self.rear] {
                            if let Some(w) = slot.as_mut() {
                                w.end_s = Some(stamp_s.max(w.start_s));
                            }
                        }
                        EventOutcome::Closed
                    }
                }
                _ => EventOutcome::Ignored("no negotiation is open".into()),
            },
            NegotiationEvent::Reset => {
                self.whole = None;
                self.rear = None;
                EventOutcome::Reset
            }
        };
        self.settle();
        outcome
    }

    fn window_state(&self, w: Option<Window>) -> WindowState {
        let Some(w) = w else { return WindowState::default() };
        let energy_j = match (w.frozen, w.start_energy) {
            (Some(f), _) => f,
            (None, Some(e0)) => {
                let t_last = self.history.back().map(|h| h.0).unwrap_or(w.start_s);
                let upto = w.end_s.map_or(t_last, |e| e.min(t_last));
                (self.energy_at(upto) - e0).max(0.0)
            }
            (None, None) => 0.0,
        };
        WindowState { open: w.open(), started: true, start_s: w.start_s, energy_j }
    }

    pub fn snapshot(&self) -> Snapshot {
        let last = self.history.back();
        Snapshot {
            negotiation: self.negotiation,
            whole: self.window_state(self.whole),
            rear: self.window_state(self.rear),
            total_energy_j: last.map_or(0.0, |h| h.1),
            power_w: last.map_or(0.0, |h| h.2),
            motors: self.motors.iter().map(|m| (m.name.clone(), m.energy.energy())).collect(),
            last_sample_s: last.map(|h| h.0),
            dropped: self.dropped,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> MonitorConfig {
        MonitorConfig { resistance_rules: vec![("track".into(), 0.5)], default_resistance_ohm: 2.0, max_gap_s: 0.05, event_lookback_s: 1.0 }
    }

    fn names() -> Vec<String> {
        vec!["fl_knee".into(), "fl_track".into()]
    }

    fn add(m: &mut EnergyMonitor, t: f64, v: [f64; 2], i: [f64; 2]) -> Result<Accepted, Rejected> {
        let n = names();
        m.add_sample(&MotorSample { stamp_s: t, names: &n, voltage: &v, current: &i, torque: &[], speed: &[] })
    }

    #[test]
    fn constant_power_gives_power_times_time_with_braking_not_recovered() {
        let mut m = EnergyMonitor::new(cfg()).unwrap();
        // Knee: U = 12 V, I = 1 A, R = 2 Ω: mechanical 10 W + Joule 2 W = 12 W.
        // Track braking: U = -3 V, I = 2 A, R = 0.5 Ω: mechanical -8 W (not recovered) + 2 W.
        for k in 0..=1000 {
            add(&mut m, k as f64 * 0.002, [12.0, -3.0], [1.0, 2.0]).unwrap();
        }
        let s = m.snapshot();
        assert!((s.motors[0].1 - 12.0 * 2.0).abs() < 1e-9, "{:?}", s.motors);
        assert!((s.motors[1].1 - 2.0 * 2.0).abs() < 1e-9, "{:?}", s.motors);
        assert!((s.total_energy_j - 28.0).abs() < 1e-9);
        assert!((s.power_w - 14.0).abs() < 1e-12);
    }

    #[test]
    fn windows_open_mid_interval_and_match_the_integral_of_a_smooth_power() {
        // Current i(t) = 1 + 0.5 sin(3t) through a pure resistance (U = I R): P = I² R.
        // The exact ∫ P dt over [a, b] against the monitor's windows, sampled at 2 ms;
        // the trapezoid's error is O(dt²), far under the 1e-5 relative tolerance.
        let mut m = EnergyMonitor::new(cfg()).unwrap();
        let r = 2.0;
        // Antiderivative of (1 + 0.5 sin 3t)² R = R (1 + sin 3t + 0.25 sin² 3t).
        let big_p = |t: f64| r * (t - (3.0 * t).cos() / 3.0 + 0.125 * t - (6.0 * t).sin() / 48.0);
        let (front, rear, finish) = (1.0031, 2.5017, 4.2009);
        let mut t: f64 = 0.0;
        let mut fired = [false; 3];
        while t <= 5.0 {
            let i = 1.0 + 0.5 * (3.0 * t).sin();
            add(&mut m, t, [i * r, 0.0], [i, 0.0]).unwrap();
            // Events arrive a little after the sample past their stamp.
            for (k, (ev, at)) in
                [(NegotiationEvent::FrontReached, front), (NegotiationEvent::RearReached, rear), (NegotiationEvent::Finished, finish)]
                    .into_iter()
                    .enumerate()
            {
                if !fired[k] && t > at + 0.01 {
                    m.event(ev, at);
                    fired[k] = true;
                }
            }
            t += 0.002;
        }
        let s = m.snapshot();
        let exact_w = big_p(finish) - big_p(front);
        let exact_r = big_p(finish) - big_p(rear);
        assert!(!s.whole.open && !s.rear.open && s.whole.started);
        assert!(((s.whole.energy_j - exact_w) / exact_w).abs() < 1e-5, "{} vs {exact_w}", s.whole.energy_j);
        assert!(((s.rear.energy_j - exact_r) / exact_r).abs() < 1e-5, "{} vs {exact_r}", s.rear.energy_j);
        assert!(s.total_energy_j > s.whole.energy_j && s.whole.energy_j > s.rear.energy_j);
        // The trapezoid over the first 5 s agrees with the antiderivative too.
        let t_last = s.last_sample_s.unwrap();
        assert!((s.total_energy_j - (big_p(t_last) - big_p(0.0))).abs() / s.total_energy_j < 1e-5);
    }

    #[test]
    fn window_edges_are_exact_for_linear_power() {
        // Power ramps linearly, so the linear-in-interval rule is exact: a window from
        // 0.0105 s (mid-interval) reads ∫ exactly whether the event comes before or after.
        for late in [false, true] {
            let mut m = EnergyMonitor::new(cfg()).unwrap();
            if !late {
                m.event(NegotiationEvent::FrontReached, 0.0105);
            }
            for k in 0..=20 {
                let t = k as f64 * 0.002;
                // Knee as a resistor: P = U I with U = I R, I = sqrt(t) -> P = R t = 2 t.
                let i = t.sqrt();
                add(&mut m, t, [i * 2.0, 0.0], [i, 0.0]).unwrap();
                if late && k == 15 {
                    m.event(NegotiationEvent::FrontReached, 0.0105);
                }
            }
            let s = m.snapshot();
            let exact = 0.040f64.powi(2) - 0.0105f64.powi(2); // ∫ 2t dt
            assert!((s.whole.energy_j - exact).abs() < 1e-12, "late={late}: {} vs {exact}", s.whole.energy_j);
            assert!(s.whole.open && !s.rear.started);
        }
    }

    #[test]
    fn next_negotiation_starts_from_zero_and_reset_clears() {
        let mut m = EnergyMonitor::new(cfg()).unwrap();
        assert_eq!(m.event(NegotiationEvent::FrontReached, 0.0), EventOutcome::WholeOpened { negotiation: 1 });
        for k in 0..=10 {
            add(&mut m, k as f64 * 0.1, [2.0, 0.0], [1.0, 0.0]).unwrap();
        }
        assert_eq!(m.event(NegotiationEvent::Finished, 0.5), EventOutcome::Closed);
        assert!((m.snapshot().whole.energy_j - 1.0).abs() < 1e-12); // 2 W for 0.5 s
        assert!(matches!(m.event(NegotiationEvent::Finished, 0.6), EventOutcome::Ignored(_)));
        assert!(matches!(m.event(NegotiationEvent::RearReached, 0.6), EventOutcome::Ignored(_)));
        assert_eq!(m.event(NegotiationEvent::FrontReached, 1.0), EventOutcome::WholeOpened { negotiation: 2 });
        let s = m.snapshot();
        assert_eq!((s.negotiation, s.whole.energy_j, s.rear.started), (2, 0.0, false));
        add(&mut m, 1.2, [2.0, 0.0], [1.0, 0.0]).unwrap();
        assert!((m.snapshot().whole.energy_j - 0.4).abs() < 1e-12);
        assert_eq!(m.event(NegotiationEvent::Reset, 1.2), EventOutcome::Reset);
        let s = m.snapshot();
        assert!(!s.whole.started && s.whole.energy_j == 0.0);
        assert!((s.total_energy_j - 2.4).abs() < 1e-12, "total is kept: {}", s.total_energy_j);
    }

    #[test]
    fn garbage_is_dropped_with_a_reason_and_does_not_poison_the_sums() {
        let mut m = EnergyMonitor::new(cfg()).unwrap();
        add(&mut m, 0.0, [2.0, 0.0], [1.0, 0.0]).unwrap();
        add(&mut m, 0.01, [2.0, 0.0], [1.0, 0.0]).unwrap();
        let n = names();
        let e = add(&mut m, 0.02, [f64::NAN, 0.0], [1.0, 0.0]).unwrap_err();
        assert!(e.to_string().contains("voltage of motor `fl_knee` is NaN"), "{e}");
        let e = m
            .add_sample(&MotorSample { stamp_s: 0.02, names: &n, voltage: &[1.0], current: &[1.0, 1.0], torque: &[], speed: &[] })
            .unwrap_err();
        assert_eq!(e, Rejected::SizeMismatch { array: "voltage", len: 1, names: 2 });
        let e = m
            .add_sample(&MotorSample { stamp_s: 0.02, names: &n, voltage: &[1.0; 2], current: &[1.0; 2], torque: &[1.0; 3], speed: &[] })
            .unwrap_err();
        assert!(matches!(e, Rejected::SizeMismatch { array: "torque", .. }));
        assert!(matches!(add(&mut m, 0.005, [2.0, 0.0], [1.0, 0.0]), Err(Rejected::StampNotIncreasing { .. })));
        assert!(matches!(add(&mut m, 0.01, [2.0, 0.0], [1.0, 0.0]), Err(Rejected::StampNotIncreasing { .. })));
        let other = vec!["fl_knee".to_string(), "rr_track".to_string()];
        let e = m
            .add_sample(&MotorSample { stamp_s: 0.03, names: &other, voltage: &[1.0; 2], current: &[1.0; 2], torque: &[], speed: &[] })
            .unwrap_err();
        assert!(matches!(e, Rejected::MotorSetChanged { .. }));
        let dup = vec!["a".to_string(), "a".to_string()];
        let e = m
            .add_sample(&MotorSample { stamp_s: 0.03, names: &dup, voltage: &[1.0; 2], current: &[1.0; 2], torque: &[], speed: &[] })
            .unwrap_err();
        assert_eq!(e, Rejected::DuplicateMotor("a".into()));
        assert!(matches!(add(&mut m, f64::INFINITY, [2.0, 0.0], [1.0, 0.0]), Err(Rejected::BadStamp { .. })));
        // Motors in another order are matched by name.
        let swapped = vec!["fl_track".to_string(), "fl_knee".to_string()];
        m.add_sample(&MotorSample { stamp_s: 0.02, names: &swapped, voltage: &[0.0, 2.0], current: &[0.0, 1.0], torque: &[], speed: &[] })
            .unwrap();
        let s = m.snapshot();
        assert_eq!(s.dropped, 8);
        assert!((s.total_energy_j - 0.04).abs() < 1e-12, "2 W over 0.02 s: {}", s.total_energy_j);
        assert!(s.total_energy_j.is_finite());
        // A long gap is integrated across and reported.
        let a = add(&mut m, 0.52, [2.0, 0.0], [1.0, 0.0]).unwrap();
        assert!((a.gap_s.unwrap() - 0.5).abs() < 1e-12);
        assert!(add(&mut m, 0.53, [2.0, 0.0], [1.0, 0.0]).unwrap().gap_s.is_none());
    }

    #[test]
    fn bad_configuration_is_refused() {
        let mut c = cfg();
        c.max_gap_s = 0.0;
        assert!(EnergyMonitor::new(c).unwrap_err().to_string().contains("max_gap_s"));
        let mut c = cfg();
        c.resistance_rules[0].1 = f64::NAN;
        assert!(EnergyMonitor::new(c).unwrap_err().to_string().contains("`track`"));
        let m = EnergyMonitor::new(cfg()).unwrap();
        assert_eq!((m.resistance_for("rr_track"), m.resistance_for("fl_hip")), (0.5, 2.0));
    }
}
