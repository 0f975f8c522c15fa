//! Node logging: every line goes to stderr (`[WARN] [stamp] [node]: text`, as rclpy prints
//! it) and to /rosout as rcl_interfaces/msg/Log stamped with the node's clock.
use std::collections::HashMap;
use std::panic::Location;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use ros2_client::ros2::LogLevel;
use ros2_client::rosout::{NodeLoggingHandle, RosoutRaw};

use super::clock::NodeClock;

#[derive(Clone)]
pub struct Logger {
    inner: Arc<Inner>,
}

struct Inner {
    handle: Option<NodeLoggingHandle>,
    name: String,
    clock: NodeClock,
    /// Lowest level printed: 0 debug, 1 info, 2 warn, 3 error.
    min_level: u8,
    last: Mutex<HashMap<String, Instant>>,
}

impl Logger {
    /// A logger named `name` (the node's logger name: namespace and name joined by dots)
    /// printing levels from `min_level` up (0 debug, 1 info, 2 warn, 3 error).
    pub fn new(handle: Option<NodeLoggingHandle>, name: &str, clock: NodeClock, min_level: u8) -> Self {
        Logger { inner: Arc::new(Inner { handle, name: name.to_string(), clock, min_level, last: Mutex::new(HashMap::new()) }) }
    }

    #[track_caller]
    fn emit(&self, level: LogLevel, label: &str, msg: &str) {
        let rank = match level {
            LogLevel::Debug => 0,
            LogLevel::Info => 1,
            LogLevel::Warn => 2,
            _ => 3,
        };
        if rank < self.inner.min_level {
            return;
        }
        let loc = Location::caller();
        let t = self.inner.clock.now();
        eprintln!("[{label}] [{}.{:09}] [{}]: {msg}", t.sec, t.nanosec, self.inner.name);
        if let Some(h) = &self.inner.handle {
            h.rosout_raw(
                ros2_client::builtin_interfaces::Time::new(t.sec, t.nanosec),
                level,
                &self.inner.name,
                msg,
                loc.file(),
                "",
                loc.line(),
            );
        }
    }

    #[track_caller]
    pub fn debug(&self, msg: &str) {
        self.emit(LogLevel::Debug, "DEBUG", msg)
    }
    #[track_caller]
    pub fn info(&self, msg: &str) {
        self.emit(LogLevel::Info, "INFO", msg)
    }
    #[track_caller]
    pub fn warn(&self, msg: &str) {
        self.emit(LogLevel::Warn, "WARN", msg)
    }
    #[track_caller]
    pub fn error(&self, msg: &str) {
        self.emit(LogLevel::Error, "ERROR", msg)
    }

    /// A warning at most once per `period` (wall time) for each `key`, so a flood of bad
    /// messages does not flood the log. Returns whether it was printed.
    #[track_caller]
    pub fn warn_throttled(&self, key: &str, period: Duration, msg: &str) -> bool {
        let now = Instant::now();
        {
            let mut last = self.inner.last.lock().unwrap_or_else(|p| p.into_inner());
            if last.get(key).is_some_and(|t| now.duration_since(*t) < period) {
                return false;
            }
            last.insert(key.to_string(), now);
        }
        self.warn(msg);
        true
    }
}
