//! The energy study of thesis 6.1 (Fig. 6-1 to 6-8): rolling and walking energy over a grid
//! of step heights h and desired speeds ẋ_d.
//!
//! For each (h, ẋ_d) the rolling model ([`crate::rolling`]) gives the time to negotiate t_r
//! and the drawn energy E_r (the modelled wheel's motor, eq. 6.3); the walking model
//! ([`crate::walking`]) is then run with the cycle time matched, t_w = t_r (6.1: "the
//! simulation time t_w is defined to match the rolling simulation time t_r"), giving E_w of
//! the one leg. Both are one-wheel / one-leg energies. The tentative rule ([`crate::decision`])
//! says, with the walking prediction as threshold, whether and when the robot would switch.
//!
//! The grid runs on several threads (points are handed out one at a time, since a climb costs
//! ten times a roll over a low step); a callback reports each finished point.

use crate::decision::{self, Decision, Threshold};
use crate::rolling::{self, RollingParams};
use crate::walking::WalkingModel;

/// Rolling result at one grid point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollingPoint {
    /// t_r [s], E_r [J] (modelled wheel), all four wheels' energy [J].
    pub time: f64,
    pub energy: f64,
    pub vehicle_energy: f64,
    /// Relative residual of the energy balance [-].
    pub balance_error: f64,
    /// Stage-1 riser contact happened (a climb rather than a roll-over).
    pub climbed_riser: bool,
}

/// Walking result at one grid point, for t_w = t_r.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WalkingPoint {
    pub energy: f64,
    /// Could Cricket's leg motors deliver it?
    pub within_limits: bool,
    pub peak_leg_torque: f64,
    pub peak_leg_speed: f64,
}

/// One grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct MapPoint {
    /// h [m], ẋ_d [m/s].
    pub height: f64,
    pub speed: f64,
    /// The models' results, or their one-line error.
    pub rolling: Result<RollingPoint, String>,
    pub walking: Option<Result<WalkingPoint, String>>,
    /// Fig. 6-9 with the final rolling energy: switch when E_r > E_w.
    pub decision: Option<Decision>,
    /// When the measured rolling energy crosses E_w during the negotiation [s].
    pub switch_time: Option<f64>,
}

impl MapPoint {
    /// Walking cheaper than rolling here (Fig. 6-7/6-8's region)?
    pub fn walking_cheaper(&self) -> Option<bool> {
        match (&self.rolling, &self.walking) {
            (Ok(r), Some(Ok(w))) => Some(w.energy < r.energy),
            _ => None,
        }
    }
}

/// A grid: `heights` [m] × `speeds` [m/s], points in row-major order (height rows).
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyMap {
    pub heights: Vec<f64>,
    pub speeds: Vec<f64>,
    pub points: Vec<MapPoint>,
}

impl EnergyMap {
    pub fn at(&self, ih: usize, iv: usize) -> &MapPoint {
        &self.points[ih * self.speeds.len() + iv]
    }
}

/// `n` evenly spaced values from `a` to `b` inclusive.
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    match n {
        0 => vec![],
        1 => vec![a],
        _ => (0..n).map(|i| a + (b - a) * i as f64 / (n - 1) as f64).collect(),
    }
}

/// One grid point: rolling, then walking at the matched time, then the decision.
pub fn evaluate(rolling_params: &RollingParams, walking: &WalkingModel, height: f64, speed: f64) -> MapPoint {
    let mut point = MapPoint { height, speed, rolling: Err(String::new()), walking: None, decision: None, switch_time: None };
    let run = match rolling::simulate(rolling_params, height, speed, true) {
        Ok(r) => r,
        Err(e) => {
            point.rolling = Err(e.to_string());
            return point;
        }
    };
    point.rolling = Ok(RollingPoint {
        time: run.time,
        energy: run.energy,
        vehicle_energy: run.vehicle_energy,
        balance_error: run.balance.relative_error(),
        climbed_riser: run.touched_riser,
    });
    let w = walking.simulate(height, run.time, false);
    point.walking = Some(w.as_ref().map_err(|e| e.to_string()).map(|w| WalkingPoint {
        energy: w.energy,
        within_limits: w.within_limits,
        peak_leg_torque: w.peak_leg_torque,
        peak_leg_speed: w.peak_leg_speed,
    }));
    if let Ok(w) = w
        && let Ok(th) = Threshold::from_walking_prediction(w.energy)
    {
        point.decision = decision::decide(run.energy, th).ok();
        point.switch_time = decision::switch_time(run.trajectory.iter().map(|s| (s.t, s.energy)), th);
    }
    point
}

/// The whole grid on `threads` threads (≥ 1); `progress()` is called once per finished point.
pub fn compute(
    rolling_params: &RollingParams,
    walking: &WalkingModel,
    heights: &[f64],
    speeds: &[f64],
    threads: usize,
    progress: &(dyn Fn() + Sync),
) -> EnergyMap {
    let n = heights.len() * speeds.len();
    let point = |k: usize| evaluate(rolling_params, walking, heights[k / speeds.len()], speeds[k % speeds.len()]);
    let points = crate::parallel::map_indexed(n, threads, &point, progress);
    EnergyMap { heights: heights.to_vec(), speeds: speeds.to_vec(), points }
}

/// Walking energy over a range of cycle times at fixed heights (the walking slices of
/// Fig. 6-6, over times beyond those rolling produces): `(h [m], t_w [s], E_w [J])`.
pub fn walking_time_sweep(walking: &WalkingModel, heights: &[f64], times: &[f64]) -> Vec<(f64, f64, Result<f64, String>)> {
    let mut out = vec![];
    for &h in heights {
        for &t in times {
            out.push((h, t, walking.simulate(h, t, false).map(|r| r.energy).map_err(|e| e.to_string())));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn grid_runs_in_parallel_and_matches_serial_points() {
        let rp = RollingParams::load_default().unwrap();
        let wm = WalkingModel::load_default().unwrap();
        let heights = linspace(0.0, 0.392, 3);
        let speeds = linspace(3.0, 5.0, 2);
        let count = AtomicUsize::new(0);
        let map = compute(&rp, &wm, &heights, &speeds, 2, &|| {
            count.fetch_add(1, Ordering::Relaxed);
        });
        assert_eq!(count.load(Ordering::Relaxed), 6);
        for ih in 0..3 {
            for iv in 0..2 {
                let p = map.at(ih, iv);
                assert_eq!((p.height, p.speed), (heights[ih], speeds[iv]));
                let serial = evaluate(&rp, &wm, heights[ih], speeds[iv]);
                assert_eq!(p, &serial);
                let r = p.rolling.as_ref().unwrap();
                let w = p.walking.as_ref().unwrap().as_ref().unwrap();
                // The decision is the rule applied to the two energies, and a switch has a time
                // inside the negotiation.
                assert_eq!(p.decision == Some(Decision::SwitchToWalking), r.energy > w.energy);
                assert_eq!(p.switch_time.is_some(), r.energy > w.energy);
                if let Some(ts) = p.switch_time {
                    assert!(ts > 0.0 && ts <= r.time);
                }
            }
        }
    }

    #[test]
    fn out_of_range_points_are_reported_not_panicked() {
        let rp = RollingParams::load_default().unwrap();
        let wm = WalkingModel::load_default().unwrap();
        let p = evaluate(&rp, &wm, -0.1, 4.0);
        assert!(p.rolling.unwrap_err().contains("step height"));
        assert!(p.walking.is_none());
    }
}
