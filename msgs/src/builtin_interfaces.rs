//! builtin_interfaces: Time and Duration.
use crate::ros_message;

ros_message! {
    /// A point in time: seconds and nanoseconds since the clock's epoch (ROS time or sim time).
    pub struct Time = ("builtin_interfaces/msg/Time", "../std/builtin_interfaces/msg/Time.msg") {
        pub sec: i32,
        pub nanosec: u32,
    }
    consts {}
}

ros_message! {
    /// A span of time: `sec` may be negative, `nanosec` is always the positive fraction.
    pub struct Duration = ("builtin_interfaces/msg/Duration", "../std/builtin_interfaces/msg/Duration.msg") {
        pub sec: i32,
        pub nanosec: u32,
    }
    consts {}
}

/// Seconds as a float to (sec, nanosec), rounded to the nanosecond, with the fraction in
/// [0, 1e9). None when the value is not finite or outside the i32 range of `sec`.
fn split(seconds: f64) -> Option<(i32, u32)> {
    if !seconds.is_finite() {
        return None;
    }
    let total_ns = (seconds * 1e9).round();
    let sec = (total_ns / 1e9).floor();
    if sec < i32::MIN as f64 || sec > i32::MAX as f64 {
        return None;
    }
    let ns = (total_ns - sec * 1e9) as i64;
    let (sec, ns) = if ns >= 1_000_000_000 { (sec as i64 + 1, ns - 1_000_000_000) } else { (sec as i64, ns) };
    Some((i32::try_from(sec).ok()?, ns as u32))
}

impl Time {
    /// A time from seconds [s]; None when not finite or out of range.
    pub fn from_secs(seconds: f64) -> Option<Self> {
        split(seconds).map(|(sec, nanosec)| Time { sec, nanosec })
    }
    /// A time from nanoseconds since the epoch.
    pub fn from_nanos(ns: i64) -> Self {
        Time { sec: ns.div_euclid(1_000_000_000) as i32, nanosec: ns.rem_euclid(1_000_000_000) as u32 }
    }
    /// Seconds as a float [s].
    pub fn as_secs(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
    /// Nanoseconds since the epoch.
    pub fn as_nanos(&self) -> i64 {
        self.sec as i64 * 1_000_000_000 + self.nanosec as i64
    }
    /// True for the all-zero stamp ("no time").
    pub fn is_zero(&self) -> bool {
        self.sec == 0 && self.nanosec == 0
    }
}

impl Duration {
    /// A duration from seconds [s]; None when not finite or out of range.
    pub fn from_secs(seconds: f64) -> Option<Self> {
        split(seconds).map(|(sec, nanosec)| Duration { sec, nanosec })
    }
    /// Seconds as a float [s].
    pub fn as_secs(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seconds_round_trip_and_negative_fractions_stay_positive() {
        let t = Time::from_secs(12.345_678_901).unwrap();
        assert_eq!((t.sec, t.nanosec), (12, 345_678_901));
        let d = Duration::from_secs(-1.25).unwrap();
        assert_eq!((d.sec, d.nanosec), (-2, 750_000_000));
        assert!((d.as_secs() + 1.25).abs() < 1e-12);
        assert_eq!(Time::from_nanos(-1), Time { sec: -1, nanosec: 999_999_999 });
        assert_eq!(Time::from_nanos(Time::from_secs(3.5).unwrap().as_nanos()).as_secs(), 3.5);
        assert!(Time::from_secs(f64::NAN).is_none());
        assert!(Time::from_secs(1e12).is_none());
        // 0.9999999999 s rounds up to exactly 1 s, not to 0 s + 1e9 ns.
        assert_eq!(Time::from_secs(0.999_999_999_9).unwrap(), Time { sec: 1, nanosec: 0 });
    }
}
