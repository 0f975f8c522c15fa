//! Command watchdog: when commands stop arriving for longer than a timeout (sim time),
//! the tracks stop and the joints hold; when a command arrives again, the sim goes on.

/// What the watchdog reports on a change of state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WatchdogChange {
    /// No command for `silent_s` [s]: tracks commanded to 0, joints hold their last position
    /// target without feed-forward.
    Tripped { silent_s: f64 },
    /// A command arrived after a trip.
    Resumed,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Watchdog {
    timeout_s: f64,
    last_command_s: f64,
    tripped: bool,
}

impl Watchdog {
    /// `timeout_s` [s]; the clock starts at `now_s` as if a command had just arrived.
    pub fn new(timeout_s: f64, now_s: f64) -> Self {
        Self { timeout_s, last_command_s: now_s, tripped: false }
    }

    /// A command arrived at `now_s`.
    pub fn feed(&mut self, now_s: f64) -> Option<WatchdogChange> {
        self.last_command_s = now_s;
        if self.tripped {
            self.tripped = false;
            Some(WatchdogChange::Resumed)
        } else {
            None
        }
    }

    /// Called every step with the sim time.
    pub fn check(&mut self, now_s: f64) -> Option<WatchdogChange> {
        let silent = now_s - self.last_command_s;
        if !self.tripped && silent > self.timeout_s {
            self.tripped = true;
            Some(WatchdogChange::Tripped { silent_s: silent })
        } else {
            None
        }
    }

    pub fn tripped(&self) -> bool {
        self.tripped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trips_once_and_resumes() {
        let mut w = Watchdog::new(0.5, 0.0);
        assert_eq!(w.check(0.4), None);
        assert!(matches!(w.check(0.6), Some(WatchdogChange::Tripped { .. })));
        assert_eq!(w.check(0.7), None, "reported once");
        assert!(w.tripped());
        assert_eq!(w.feed(0.8), Some(WatchdogChange::Resumed));
        assert_eq!(w.check(1.2), None);
        assert_eq!(w.feed(1.25), None);
    }
}
