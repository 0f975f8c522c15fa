//! The tentative locomotion mode decision of thesis 6.2 (Fig. 6-9).
//!
//! While rolling, the robot measures the energy E_r it has drawn since the negotiation of the
//! step began, and predicts the energy E_c the walking mode would need for the sensed step
//! (one gait cycle). The threshold is that prediction, T_t = E_c. If E_r > T_t it switches to
//! walking for one gait cycle (then rolls again); otherwise it keeps rolling.
//!
//! The rule is kept as one small pure function, [`decide`], on a [`Threshold`] built from the
//! walking prediction, so that chapter 9's method (two windows, E_Rw against T_wb and E_Rr
//! against T_rb, Fig. 9-2) applies the same rule to each window instead of restating it.

/// What to do now.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Decision {
    KeepRolling,
    /// Switch to walking for one gait cycle.
    SwitchToWalking,
}

/// A switching threshold T_t [J].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Threshold {
    joules: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum DecisionError {
    #[error("{what} energy {value} J: must be finite and >= 0")]
    BadEnergy { what: &'static str, value: f64 },
}

fn check(what: &'static str, value: f64) -> Result<f64, DecisionError> {
    if value.is_finite() && value >= 0.0 { Ok(value) } else { Err(DecisionError::BadEnergy { what, value }) }
}

impl Threshold {
    /// T_t = E_c, the predicted walking energy for the sensed step [J] (Fig. 6-9).
    pub fn from_walking_prediction(predicted_walking_j: f64) -> Result<Self, DecisionError> {
        Ok(Threshold { joules: check("predicted walking", predicted_walking_j)? })
    }

    /// The threshold [J].
    pub fn joules(&self) -> f64 {
        self.joules
    }
}

/// Fig. 6-9: switch to walking when the rolling energy measured since the negotiation began,
/// `measured_rolling_j` [J], exceeds the threshold (strictly); keep rolling otherwise.
pub fn decide(measured_rolling_j: f64, threshold: Threshold) -> Result<Decision, DecisionError> {
    let e_r = check("measured rolling", measured_rolling_j)?;
    Ok(if e_r > threshold.joules { Decision::SwitchToWalking } else { Decision::KeepRolling })
}

/// The first time [s] at which a rolling energy record `(t [s], E_r [J])`, in time order,
/// crosses the threshold, by linear interpolation between samples; `None` if it never does.
pub fn switch_time(samples: impl IntoIterator<Item = (f64, f64)>, threshold: Threshold) -> Option<f64> {
    let mut prev: Option<(f64, f64)> = None;
    for (t, e) in samples {
        if e > threshold.joules {
            return Some(match prev {
                Some((t0, e0)) if e > e0 => t0 + (threshold.joules - e0) / (e - e0) * (t - t0),
                _ => t,
            });
        }
        prev = Some((t, e));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn switches_only_above_the_walking_prediction() {
        let t = Threshold::from_walking_prediction(100.0).unwrap();
        assert_eq!(decide(99.9, t).unwrap(), Decision::KeepRolling);
        assert_eq!(decide(100.0, t).unwrap(), Decision::KeepRolling);
        assert_eq!(decide(100.1, t).unwrap(), Decision::SwitchToWalking);
        assert_eq!(t.joules(), 100.0);
    }

    #[test]
    fn bad_energies_are_errors() {
        assert!(Threshold::from_walking_prediction(f64::NAN).is_err());
        assert!(Threshold::from_walking_prediction(-1.0).is_err());
        let t = Threshold::from_walking_prediction(1.0).unwrap();
        assert!(matches!(decide(f64::INFINITY, t), Err(DecisionError::BadEnergy { .. })));
    }

    #[test]
    fn switch_time_interpolates_the_crossing() {
        let t = Threshold::from_walking_prediction(5.0).unwrap();
        // E = 10 t: crosses 5 J at 0.5 s.
        let rec = (0..=10).map(|k| (k as f64 * 0.1, k as f64));
        assert!((switch_time(rec, t).unwrap() - 0.5).abs() < 1e-12);
        assert_eq!(switch_time([(0.0, 1.0), (1.0, 2.0)], t), None);
    }
}
