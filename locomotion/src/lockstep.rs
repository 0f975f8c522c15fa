//! The lockstep protocol of `cricket negotiate`, the transition node's input scheduler and
//! the gait node's state history.
//!
//! # The protocol
//! In lockstep the graph is deterministic: every node acts on stamps only, never on arrival
//! order, its own clock or a wall-clock timer, so two runs with the same inputs give the
//! same outputs.
//! 1. Before its first period the sim waits until every peer it names (`lockstep_peers`:
//!    publishers and subscriptions of its topics) has matched, so no reader misses its first
//!    state.
//! 2. Each control period k the sim publishes, stamped t_k, the period's negotiation events
//!    first, then motor states (which count the events sent so far), joint states, odometry
//!    and /clock.
//! 3. The energy monitor answers every motor state with an energy state of the same stamp,
//!    once it holds the events that motor state counts.
//!    While a gait walks, the gait node answers every joint state after its START with the
//!    joint targets and then the gait status of that stamp ([`StateHistory`]).
//! 4. The transition node closes period k with exactly one `cmd_vel`, once it holds the
//!    inputs that period needs ([`Scheduler`]): the events its motor state counts, the
//!    energy state of t_{k-1} (one period of
//!    decision latency keeps the monitor off the critical path) and, while the gait walks,
//!    its status of t_k. The sim steps only on that answer (`lockstep_pipelined`: the
//!    answer to t_k drives the period after, a one-period actuation delay the gait node
//!    compensates with `lockstep_lookahead_s`).
//! 5. A node that lacks a period's inputs for its wall-clock wait (`lockstep_wait_s`,
//!    `lockstep_input_wait_s`) warns and goes on; that run is not reproducible.
//!
//! Events are sparse, so no reader can wait for them by stamp, and DDS keeps the order of
//! one topic's messages, not across topics: an event of period k can reach a reader after
//! that period's other messages, or before the period before's. So every motor state counts
//! the events the sim sent up to its period (`MotorStates.events_published`) and a reader
//! puts events and periods back in that order ([`EventOrder`]); the transition node reads
//! the motor states for that count alone. Both readers also match the events writer before their
//! first period, so no event waits for a writer's heartbeat to be resent.
use std::collections::VecDeque;
use std::time::{Duration, Instant};

use crate::transition::Input;

/// Order of inputs with equal stamps: events, then gait status, then energy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Rank {
    Event,
    Gait,
    Energy,
}

/// The sim's order of events and the messages that count them, restored: DDS orders each
/// topic's messages, not across topics. Every event comes out after the messages published
/// before it and before the first message that counts it. The energy monitor holds its
/// events and motor states here: an event applied before the motor state of the period
/// before would open its window one period early. The transition node's [`Scheduler`]
/// holds only the motor states' stamps.
#[derive(Debug)]
pub struct EventOrder<E, M> {
    events: VecDeque<E>,
    /// Held, oldest first: (events counted up to it, the message).
    messages: VecDeque<(u32, M)>,
    /// Events that came out (or were given up).
    released: u64,
}

/// What comes out of an [`EventOrder`] next.
#[derive(Debug, Clone, PartialEq)]
pub enum Next<E, M> {
    Event(E),
    Message(M),
}

impl<E, M> Default for EventOrder<E, M> {
    fn default() -> Self {
        Self { events: VecDeque::new(), messages: VecDeque::new(), released: 0 }
    }
}

impl<E, M> EventOrder<E, M> {
    pub fn new() -> Self {
        Self::default()
    }

    /// An event came in.
    pub fn event(&mut self, e: E) {
        self.events.push_back(e);
    }

    /// A message that counts `published` events sent up to it (its own period's included).
    pub fn push(&mut self, published: u32, m: M) {
        self.messages.push_back((published, m));
    }

    /// The next event or message in the sim's order, if it is known: an event waits for the
    /// message that counts it, a message for the events it counts.
    pub fn pop(&mut self) -> Option<Next<E, M>> {
        let counted = u64::from(self.messages.front()?.0);
        if self.released >= counted {
            return self.messages.pop_front().map(|m| Next::Message(m.1));
        }
        let e = self.events.pop_front()?;
        self.released += 1;
        Some(Next::Event(e))
    }

    /// The oldest message stops waiting (the reader's wall-clock wait ran out; call it when
    /// `pop` gives nothing): the events it counts that are not in are given up, so later
    /// messages do not wait for them again.
    pub fn give_up(&mut self) {
        if let Some(&(counted, _)) = self.messages.front() {
            self.released = self.released.max(u64::from(counted));
        }
    }

    /// The oldest held message.
    pub fn front(&self) -> Option<&M> {
        self.messages.front().map(|m| &m.1)
    }

    /// Whether a message waits for its events.
    pub fn waiting(&self) -> bool {
        !self.messages.is_empty()
    }
}

/// Protocol step 5's wall-clock wait, as the energy monitor and the transition node keep it:
/// from the moment a period first lacks an input, at most `wait`, then the node goes on.
#[derive(Debug)]
pub struct InputWait {
    wait: Duration,
    since: Option<Instant>,
}

impl InputWait {
    pub fn new(wait: Duration) -> Self {
        Self { wait, since: None }
    }

    /// When the running wait runs out (for the node's timer), if one runs.
    pub fn deadline(&self) -> Option<Instant> {
        self.since.map(|s| s + self.wait)
    }

    /// A period lacks an input: starts the wait if none runs; whether it has run out.
    pub fn expired(&mut self) -> bool {
        self.since.get_or_insert_with(Instant::now).elapsed() >= self.wait
    }

    /// The period went on; the next one that lacks an input waits afresh.
    pub fn reset(&mut self) {
        self.since = None;
    }
}

/// The transition node's lockstep inputs, held until the period they belong to can be
/// closed (protocol step 4).
#[derive(Debug, Default)]
pub struct Scheduler {
    /// Received, not yet due: (stamp, rank, input, a terminal gait status).
    pending: Vec<(f64, Rank, Input, bool)>,
    odometry: VecDeque<(f64, f64)>,
    step: Option<Input>,
    step_seen: bool,
    newest_energy_s: Option<f64>,
    newest_gait_s: Option<f64>,
    previous_s: Option<f64>,
    /// The gait node answers every period after a START until its DONE/FAILED status.
    gait_walks: bool,
    /// Stamps of the motor states, each released once the events it counts are in.
    counted: EventOrder<(), f64>,
    /// The newest released stamp: every event up to it is in.
    events_complete_s: Option<f64>,
}

impl Scheduler {
    pub fn new() -> Self {
        Self::default()
    }

    /// The step description (latched; fed before the first period after it).
    pub fn step(&mut self, input: Input) {
        self.step = Some(input);
        self.step_seen = true;
    }

    pub fn event(&mut self, t_s: f64, input: Input) {
        self.pending.push((t_s, Rank::Event, input, false));
        self.counted.event(());
        self.release();
    }

    /// An event that was refused (an unknown code): not fed, but counted, as the sim did.
    pub fn event_refused(&mut self) {
        self.counted.event(());
        self.release();
    }

    /// A motor state of `t_s` counted `published` events sent up to it.
    pub fn events_published(&mut self, t_s: f64, published: u32) {
        self.counted.push(published, t_s);
        self.release();
    }

    fn release(&mut self) {
        while let Some(n) = self.counted.pop() {
            if let Next::Message(t) = n {
                self.events_complete_s = Some(self.events_complete_s.map_or(t, |c| c.max(t)));
            }
        }
    }

    /// A gait status; `terminal`: DONE or FAILED (the gait's last answer). Only a status of
    /// a gait answers a period: an idle one (the gait node's greeting, stamped by its own
    /// clock, off the sim's time line) is fed at its stamp but waited for by nobody.
    pub fn gait(&mut self, t_s: f64, input: Input, terminal: bool) {
        if matches!(input, Input::Gait { gait: Some(_), .. }) {
            self.newest_gait_s = Some(self.newest_gait_s.map_or(t_s, |t| t.max(t_s)));
        }
        self.pending.push((t_s, Rank::Gait, input, terminal));
    }

    pub fn energy(&mut self, t_s: f64, input: Input) {
        self.newest_energy_s = Some(self.newest_energy_s.map_or(t_s, |t| t.max(t_s)));
        self.pending.push((t_s, Rank::Energy, input, false));
    }

    pub fn odometry(&mut self, t_s: f64, x_m: f64) {
        self.odometry.push_back((t_s, x_m));
    }

    /// The transition machine asked the gait node to start: it answers every period from now
    /// until its terminal status.
    pub fn gait_started(&mut self) {
        self.gait_walks = true;
    }

    /// Whether an odometry message waits for its period to be closed.
    pub fn has_period(&self) -> bool {
        !self.odometry.is_empty()
    }

    /// Whether the oldest waiting period has every input it needs.
    pub fn ready(&self) -> bool {
        self.has_period() && self.lacks().iter().all(Option::is_none)
    }

    /// What the oldest waiting period still lacks, in words (for the node's warning when its
    /// wait runs out); empty when it is ready or there is none.
    pub fn missing(&self) -> Vec<&'static str> {
        self.lacks().into_iter().flatten().collect()
    }

    /// The one rule of [`Self::ready`] and [`Self::missing`], without allocating (`ready`
    /// runs on every message in lockstep): each input the oldest period lacks.
    fn lacks(&self) -> [Option<&'static str>; 4] {
        let Some(&(t_k, _)) = self.odometry.front() else { return [None; 4] };
        let terminal_in = self.pending.iter().any(|p| p.3);
        let lack = |missing: bool, what| missing.then_some(what);
        [
            lack(!self.step_seen, "the step description"),
            lack(!self.events_complete_s.is_some_and(|c| c >= t_k), "the period's motor state and the events it counts"),
            lack(
                !self.previous_s.is_none_or(|prev| self.newest_energy_s.is_some_and(|e| e >= prev)),
                "the energy state of the period before",
            ),
            lack(self.gait_walks && !self.newest_gait_s.is_some_and(|g| g >= t_k) && !terminal_in, "the walking gait's status"),
        ]
    }

    /// Closes the oldest waiting period, whether or not [`Scheduler::ready`] (the node's
    /// wall-clock wait decides when to go on without its inputs; the events counted up to t_k
    /// are then no longer waited for): feeds `feed(t_s, t_k, input)`
    /// the step description (first period only), the events and gait status stamped up to
    /// t_k and the energy states up to t_{k-1}, each at its own stamp, in stamp order
    /// (events, gait status, energy on equal stamps), then the period's odometry at t_k.
    /// `feed` returns whether the input made the machine start a gait. Returns t_k.
    pub fn close_period(&mut self, mut feed: impl FnMut(f64, f64, Input) -> bool) -> Option<f64> {
        let (t_k, x_k) = self.odometry.pop_front()?;
        while self.counted.front().is_some_and(|&t| t <= t_k) {
            self.counted.give_up();
            self.release();
        }
        if let Some(s) = self.step.take() {
            feed(t_k, t_k, s);
        }
        let energy_upto = self.previous_s.unwrap_or(f64::NEG_INFINITY);
        let (mut due, rest): (Vec<_>, Vec<_>) =
            self.pending.drain(..).partition(|p| p.0 <= if p.1 == Rank::Energy { energy_upto } else { t_k });
        self.pending = rest;
        due.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        for (t_s, _, input, terminal) in due {
            if terminal {
                // The gait's last answer: it does not answer the next periods.
                self.gait_walks = false;
            }
            if feed(t_s, t_k, input) {
                self.gait_walks = true;
            }
        }
        if feed(t_k, t_k, Input::Odometry { x_m: x_k }) {
            self.gait_walks = true;
        }
        self.previous_s = Some(t_k);
        Some(t_k)
    }
}

/// The gait node's side of protocol step 3: the last joint states `J` and body poses `B` by
/// stamp [s], whether the state of a START's period is in, and which joint states a walking
/// gait answers next, in stamp order.
#[derive(Debug)]
pub struct StateHistory<J, B> {
    joints: VecDeque<(f64, J)>,
    bodies: VecDeque<(f64, B)>,
    /// Messages of each kind kept; older ones are dropped.
    capacity: usize,
    answer: Bound,
}

/// Which joint states are still to be answered.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Bound {
    /// Those stamped after t (t is answered, or is the START's own, closed period).
    After(f64),
    /// Those stamped at or after t (t waits for its answer: a re-plan, a missing pose).
    From(f64),
}

impl Bound {
    fn admits(self, t_s: f64) -> bool {
        match self {
            Bound::After(t) => t_s > t,
            Bound::From(t) => t_s >= t,
        }
    }
}

impl<J: Clone, B: Clone> StateHistory<J, B> {
    pub fn new(capacity: usize) -> Self {
        Self { joints: VecDeque::new(), bodies: VecDeque::new(), capacity: capacity.max(1), answer: Bound::After(f64::INFINITY) }
    }

    pub fn joints(&mut self, t_s: f64, j: J) {
        Self::push(&mut self.joints, self.capacity, t_s, j);
    }

    pub fn body(&mut self, t_s: f64, b: B) {
        Self::push(&mut self.bodies, self.capacity, t_s, b);
    }

    fn push<T>(q: &mut VecDeque<(f64, T)>, capacity: usize, t_s: f64, v: T) {
        q.push_back((t_s, v));
        if q.len() > capacity {
            q.pop_front();
        }
    }

    /// A joint state and a body pose stamped at or after `t_s` are in: the state of the
    /// period of `t_s` is known.
    pub fn period_in(&self, t_s: f64) -> bool {
        let newest = |q: Option<f64>| q.is_some_and(|t| t >= t_s);
        newest(self.joints.back().map(|e| e.0)) && newest(self.bodies.back().map(|e| e.0))
    }

    /// The newest joint state and body pose stamped at or before `t_s`: what a START of
    /// `t_s` plans from.
    pub fn state_at(&self, t_s: f64) -> (Option<&J>, Option<&B>) {
        (at_or_before(&self.joints, t_s), at_or_before(&self.bodies, t_s))
    }

    /// Answer the joint states stamped after `t_s` (a gait started at `t_s`, or `t_s` was
    /// just answered).
    pub fn answer_after(&mut self, t_s: f64) {
        self.answer = Bound::After(t_s);
    }

    /// Answer the joint states stamped at or after `t_s`: the one of `t_s` is answered later.
    pub fn answer_from(&mut self, t_s: f64) {
        self.answer = Bound::From(t_s);
    }

    /// The joint states to answer now, oldest first: not yet answered, and with a body pose
    /// of their period in; each with its stamp and the body pose at or before it.
    pub fn due(&self) -> Vec<(f64, J, Option<B>)> {
        let bodies_upto = self.bodies.back().map_or(f64::NEG_INFINITY, |(t, _)| *t);
        self.joints
            .iter()
            .filter(|(t, _)| self.answer.admits(*t) && *t <= bodies_upto)
            .map(|(t, j)| (*t, j.clone(), at_or_before(&self.bodies, *t).cloned()))
            .collect()
    }
}

fn at_or_before<T>(q: &VecDeque<(f64, T)>, t_s: f64) -> Option<&T> {
    q.iter().rev().find(|(t, _)| *t <= t_s).map(|(_, v)| v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::negotiation::{Gait, NegotiationEvent};
    use crate::transition::{EnergySample, GaitState};

    fn energy(e: f64) -> Input {
        Input::Energy(EnergySample { whole_open: true, e_rw_j: e, rear_open: false, e_rr_j: 0.0 })
    }
    fn gait(done: bool) -> Input {
        let state = if done { GaitState::Done } else { GaitState::Running { progress: 0.5 } };
        Input::Gait { gait: Some(Gait::WholeBody), state }
    }
    fn step() -> Input {
        Input::Step { height_m: 0.098, riser_x_m: 1.0 }
    }
    /// Closes a period, returning what was fed; `start`: the fed input that starts a gait.
    fn close(s: &mut Scheduler, start: impl Fn(&Input) -> bool) -> Vec<(f64, Input)> {
        let mut fed = vec![];
        s.close_period(|t, _, i| {
            let started = start(&i);
            fed.push((t, i));
            started
        })
        .unwrap();
        fed
    }
    fn none(_: &Input) -> bool {
        false
    }
    /// The first period closed with the machine starting a gait, the second waiting with
    /// the energy of the first in.
    fn walking(s: &mut Scheduler) {
        s.step(step());
        period(s, 0.0, 0.0);
        close(s, |i| matches!(i, Input::Odometry { .. }));
        period(s, 0.01, 0.0);
        s.energy(0.0, energy(1.0));
    }
    /// A scheduler whose first period (0.00 s, step known, no events) is closed.
    fn first_closed() -> Scheduler {
        let mut s = Scheduler::new();
        s.step(step());
        period(&mut s, 0.0, 0.0);
        close(&mut s, none);
        s
    }
    /// The sim's motor state of `t` (no events sent) and odometry `x`.
    fn period(s: &mut Scheduler, t: f64, x: f64) {
        s.events_published(t, 0);
        s.odometry(t, x);
    }

    #[test]
    fn a_period_waits_for_the_step_and_the_energy_of_the_period_before() {
        let mut s = Scheduler::new();
        assert!(s.missing().is_empty(), "no period waits");
        s.odometry(0.0, 0.0);
        assert_eq!(s.missing(), ["the step description", "the period's motor state and the events it counts"]);
        s.step(step());
        assert!(s.has_period() && !s.ready(), "no motor state yet: the events it counts are unknown");
        s.events_published(0.0, 0);
        assert!(s.ready(), "the first period needs no energy");
        assert_eq!(close(&mut s, none), vec![(0.0, step()), (0.0, Input::Odometry { x_m: 0.0 })]);
        period(&mut s, 0.01, 0.001);
        assert!(!s.ready(), "needs the energy of 0.00");
        assert_eq!(s.missing(), ["the energy state of the period before"]);
        s.energy(0.01, energy(2.0)); // early: the energy of this very period
        assert!(s.ready());
        s.energy(0.0, energy(1.0));
        // The energy of t_k waits for the next period: one period of decision latency.
        assert_eq!(close(&mut s, none), vec![(0.0, energy(1.0)), (0.01, Input::Odometry { x_m: 0.001 })]);
        period(&mut s, 0.02, 0.002);
        assert_eq!(close(&mut s, none)[0], (0.01, energy(2.0)));
    }

    #[test]
    fn an_event_that_arrives_after_its_periods_odometry_is_still_fed_before_it() {
        // Fed after it, FRONT_REACHED would start the stall check from the next position.
        let mut s = first_closed();
        s.events_published(0.01, 1); // the motor state: one event was sent up to 0.01
        s.odometry(0.01, 0.001);
        s.energy(0.0, energy(1.0));
        assert!(!s.ready(), "the event counted by the motor state is not in");
        s.event(0.01, Input::Event(NegotiationEvent::FrontReached));
        assert!(s.ready());
        let fed = close(&mut s, none);
        assert_eq!(fed[1..], [(0.01, Input::Event(NegotiationEvent::FrontReached)), (0.01, Input::Odometry { x_m: 0.001 })]);
        // Counts are totals: the next period waits for nothing more.
        s.events_published(0.02, 1);
        s.odometry(0.02, 0.002);
        s.energy(0.01, energy(2.0));
        assert!(s.ready());
    }

    #[test]
    fn an_event_given_up_after_the_wait_is_not_waited_for_again() {
        let mut s = Scheduler::new();
        s.step(step());
        s.events_published(0.0, 1);
        s.odometry(0.0, 0.0);
        assert!(!s.ready());
        close(&mut s, none); // the node's wait ran out
        s.events_published(0.01, 1);
        s.odometry(0.01, 0.0);
        s.energy(0.0, energy(1.0));
        assert!(s.ready(), "the lost event holds up only its own period");
        // It comes after all: fed with the next period, at its own stamp.
        s.event(0.0, Input::Event(NegotiationEvent::FrontReached));
        assert_eq!(close(&mut s, none)[0], (0.0, Input::Event(NegotiationEvent::FrontReached)));
    }

    #[test]
    fn the_input_wait_runs_from_the_first_lack_until_reset() {
        let mut w = InputWait::new(Duration::from_secs(3600));
        assert!(w.deadline().is_none(), "no wait runs before a period lacks an input");
        assert!(!w.expired());
        let d = w.deadline().expect("running");
        assert!(!w.expired() && w.deadline() == Some(d), "a second look does not restart it");
        w.reset();
        assert!(w.deadline().is_none());
        let mut now = InputWait::new(Duration::ZERO);
        assert!(now.expired());
    }

    #[test]
    fn events_and_messages_come_out_in_the_order_the_sim_sent_them() {
        use Next::{Event as E, Message as M};
        let mut o = EventOrder::new();
        // Sent: a (0 events), event 1, b (1), c (1), event 2, d (2). Received: event 1 and 2
        // first, then the messages.
        o.event(1);
        o.event(2);
        assert_eq!(o.pop(), None, "an event waits for the message that counts it");
        o.push(0, "a");
        o.push(1, "b");
        o.push(1, "c");
        assert_eq!(o.pop(), Some(M("a")), "a was sent before event 1");
        assert_eq!((o.pop(), o.pop(), o.pop()), (Some(E(1)), Some(M("b")), Some(M("c"))));
        assert_eq!(o.pop(), None, "event 2 waits for d");
        o.push(2, "d");
        assert_eq!((o.pop(), o.pop(), o.pop()), (Some(E(2)), Some(M("d")), None));
        assert!(!o.waiting());
        // A message that counts an event not in waits, until it is given up.
        o.push(3, "e");
        o.push(4, "f");
        assert!(o.waiting() && o.pop().is_none());
        o.give_up();
        assert_eq!(o.pop(), Some(M("e")));
        assert_eq!(o.pop(), None, "f waits for its own event");
        o.event(4);
        assert_eq!((o.pop(), o.pop()), (Some(E(4)), Some(M("f"))));
    }

    #[test]
    fn equal_stamps_feed_events_then_gait_then_energy_and_a_walking_gait_is_waited_for() {
        let mut s = Scheduler::new();
        // The first period's odometry makes the machine start a gait: it is waited for now.
        walking(&mut s);
        assert!(!s.ready(), "a walking gait's status of the period is needed");
        assert_eq!(s.missing(), ["the walking gait's status"]);
        s.gait(0.01, gait(false), false);
        s.event(0.0, Input::Event(NegotiationEvent::FrontReached));
        assert!(s.ready());
        let fed = close(&mut s, none);
        let stamps: Vec<f64> = fed.iter().map(|f| f.0).collect();
        assert_eq!(stamps, vec![0.0, 0.0, 0.01, 0.01]);
        assert!(matches!(fed[0].1, Input::Event(_)) && matches!(fed[1].1, Input::Energy(_)));
        assert_eq!(fed[2].1, gait(false));
        // The terminal status ends the gait's answers: the next period needs none.
        period(&mut s, 0.02, 0.0);
        s.energy(0.01, energy(2.0));
        s.gait(0.02, gait(true), true);
        close(&mut s, none);
        period(&mut s, 0.03, 0.0);
        s.energy(0.02, energy(3.0));
        assert!(s.ready(), "no gait status needed after DONE");
    }

    #[test]
    fn an_idle_status_stamped_off_the_sim_time_line_does_not_answer_for_a_walking_gait() {
        // The gait node greets with an idle status stamped by its wall clock (1.8e9 s): were
        // it counted, no period would wait for the walking gait's answers.
        let mut s = Scheduler::new();
        s.gait(1.8e9, Input::Gait { gait: None, state: GaitState::Idle }, false);
        walking(&mut s);
        assert!(!s.ready(), "the walking gait's status of 0.01 is still to come");
        s.gait(0.01, gait(false), false);
        assert!(s.ready());
    }

    #[test]
    fn a_period_can_be_closed_unready_and_nothing_is_lost() {
        let mut s = first_closed();
        period(&mut s, 0.01, 0.0);
        assert!(!s.ready());
        assert_eq!(close(&mut s, none), vec![(0.01, Input::Odometry { x_m: 0.0 })], "nothing was due");
        s.energy(0.0, energy(1.0)); // late: fed with the next period, at its own stamp
        period(&mut s, 0.02, 0.0);
        assert_eq!(close(&mut s, none)[0], (0.0, energy(1.0)));
        assert!(s.close_period(|_, _, _| false).is_none());
    }

    /// Joint states j0..j4 at 0, 0.01, .. 0.04 s; body poses up to 0.02 s.
    fn history() -> StateHistory<&'static str, u32> {
        let mut h = StateHistory::new(64);
        for (k, j) in ["j0", "j1", "j2", "j3", "j4"].into_iter().enumerate() {
            h.joints(k as f64 * 0.01, j);
        }
        for k in 0..3 {
            h.body(k as f64 * 0.01, k);
        }
        h
    }
    fn stamps(d: &[(f64, &str, Option<u32>)]) -> Vec<f64> {
        d.iter().map(|x| x.0).collect()
    }

    #[test]
    fn a_start_waits_for_the_joint_state_and_body_pose_of_its_period() {
        let mut h = history();
        assert!(h.period_in(0.02));
        assert!(!h.period_in(0.03), "no body pose of 0.03 yet");
        assert_eq!(h.state_at(0.025), (Some(&"j2"), Some(&2)));
        assert_eq!(h.state_at(-1.0), (None, None));
        assert!(h.due().is_empty(), "nothing is answered before a gait starts");
        h.body(0.03, 3);
        assert!(h.period_in(0.03));
    }

    #[test]
    fn a_walking_gait_answers_each_later_state_once_its_body_pose_is_in() {
        let mut h = history();
        h.answer_after(0.0); // START of 0.00: its own period is closed
        assert_eq!(stamps(&h.due()), [0.01, 0.02], "0.03 and 0.04 wait for their body poses");
        assert_eq!(h.due()[1], (0.02, "j2", Some(2)));
        h.answer_after(0.01);
        assert_eq!(stamps(&h.due()), [0.02]);
        h.answer_from(0.02); // 0.02 waits (a re-plan): it is answered later
        h.body(0.04, 4);
        assert_eq!(stamps(&h.due()), [0.02, 0.03, 0.04]);
        assert_eq!(h.due()[1], (0.03, "j3", Some(2)), "the newest pose at or before 0.03");
    }

    #[test]
    fn the_history_keeps_its_capacity() {
        let mut h: StateHistory<u32, u32> = StateHistory::new(2);
        for k in 0..5 {
            h.joints(k as f64, k);
            h.body(k as f64, k);
        }
        assert_eq!(h.state_at(2.5), (None, None), "stamps 0..2 dropped");
        assert_eq!(h.state_at(3.0), (Some(&3), Some(&3)));
    }
}
