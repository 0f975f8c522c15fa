//! The node's clock: system time, or with `use_sim_time` the time of the last
//! rosgraph_msgs/msg/Clock on /clock (zero until the first one arrives), as rclpy's
//! time source does. Stamps and timers of a node come from here.
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use cricket_msgs::builtin_interfaces::Time;
use tokio::sync::watch;

#[derive(Clone)]
pub struct NodeClock {
    sim: Option<watch::Receiver<Time>>,
}

impl NodeClock {
    /// System time.
    pub fn system() -> Self {
        NodeClock { sim: None }
    }

    /// Simulated time, fed by the sender (the node's /clock subscription).
    pub fn simulated() -> (Self, watch::Sender<Time>) {
        let (tx, rx) = watch::channel(Time::default());
        (NodeClock { sim: Some(rx) }, tx)
    }

    pub fn is_simulated(&self) -> bool {
        self.sim.is_some()
    }

    pub fn now(&self) -> Time {
        match &self.sim {
            Some(rx) => rx.borrow().clone(),
            None => {
                let ns = SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_nanos() as i64).unwrap_or(0);
                Time::from_nanos(ns)
            }
        }
    }

    /// Wait until the clock reads `t` or later. With sim time this waits for /clock (for
    /// ever if the clock stops: callers select it against shutdown).
    pub async fn sleep_until(&self, t: Time) {
        match &self.sim {
            Some(rx) => {
                let mut rx = rx.clone();
                let _ = rx.wait_for(|now| now.as_nanos() >= t.as_nanos()).await;
            }
            None => {
                let dt = t.as_nanos() - self.now().as_nanos();
                if dt > 0 {
                    tokio::time::sleep(Duration::from_nanos(dt as u64)).await;
                }
            }
        }
    }

    /// A timer firing every `period` of this clock.
    pub fn timer(&self, period: Duration) -> Timer {
        let period_ns = period.as_nanos().max(1) as i64;
        Timer { clock: self.clone(), period_ns, next_ns: None }
    }
}

/// Fires every period on the node's clock. Missed periods are not caught up (a jump of sim
/// time gives one tick, not a burst); a clock that goes backwards restarts it.
pub struct Timer {
    clock: NodeClock,
    period_ns: i64,
    next_ns: Option<i64>,
}

impl Timer {
    pub async fn tick(&mut self) -> Time {
        let now = self.clock.now().as_nanos();
        let next = match self.next_ns {
            Some(n) if n - now <= 2 * self.period_ns => n,
            _ => now + self.period_ns,
        };
        self.next_ns = Some(next);
        self.clock.sleep_until(Time::from_nanos(next)).await;
        let now = self.clock.now().as_nanos();
        self.next_ns = Some(if next + self.period_ns > now { next + self.period_ns } else { now + self.period_ns });
        Time::from_nanos(now)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn sim_timer_follows_clock_without_bursts() {
        let (clock, tx) = NodeClock::simulated();
        assert!(clock.now().is_zero());
        let mut timer = clock.timer(Duration::from_millis(100));
        let feeder = tokio::spawn(async move {
            for k in 1..=30 {
                tokio::time::sleep(Duration::from_millis(2)).await;
                let _ = tx.send(Time::from_nanos(k * 20_000_000));
            }
            tx
        });
        let mut ticks = vec![];
        for _ in 0..5 {
            ticks.push(timer.tick().await.as_nanos());
        }
        // Ticks at 100, 200, ... ms of sim time (read as soon as /clock passes them, so
        // at most one or two clock messages late), whatever the wall time.
        for (k, t) in ticks.iter().enumerate() {
            let due = (k as i64 + 1) * 100_000_000;
            assert!(*t >= due && *t < due + 60_000_000, "tick {k} at {t}");
        }
        let tx = feeder.await.unwrap();
        // A jump of 10 s gives one tick, then the period again.
        tx.send(Time::from_nanos(10_600_000_000)).unwrap();
        let t = timer.tick().await.as_nanos();
        assert_eq!(t, 10_600_000_000);
    }
}
