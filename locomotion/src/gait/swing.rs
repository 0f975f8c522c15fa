//! A swing's timing: its joint-space knots joined by quintic pieces (eq. 5.41-5.52) that
//! follow one rest-to-rest time law along each straight leg of the swing's Cartesian path
//! (lift, rise, carry, place), scaled so that the largest joint acceleration anywhere along
//! it is the gait's limit. The swing rests at the corners between those legs, as a move of
//! lift, carry and place quintics does: going round a corner at speed would ask an
//! acceleration of v²/ρ, unbounded for a sharp one.
//!
//! Along one straight leg the path is parametrised by σ ∈ [0, 1], its length so far in the joints' max-norm
//! (Σ max_j |Δq_j| over the knot intervals). Knot k is reached at τ_k = s⁻¹(σ_k), with s(τ)
//! the quintic time law of [`super::plan::time_law`]; its rate is the path tangent dq/dσ
//! (central differences of the knots) times ṡ, its acceleration that tangent times s̈. A
//! swing starts and ends at rest with zero acceleration, as a single rest-to-rest quintic
//! does. Between knots the pieces are quintics with those end states, so the motion is the
//! time law along a smooth path through the knots.
//!
//! All pieces scale together: with every time multiplied by T, rates scale by 1/T and
//! accelerations by 1/T². The swing is built for T = 1, its peak |q̈| measured on every
//! piece, and T chosen so that peak equals the limit. A straight swing of one piece is the
//! closed form T = √(10√3/3 · Δ / a_max).

use crate::trajectory::{JointState, Quintic};

use super::GaitError;
use super::leg::LegAngles;
use super::plan::time_law;

/// Samples per piece when the peak acceleration is measured (the pieces are quintics: their
/// acceleration is a cubic, so a few dozen samples find its peak to a small fraction).
const PEAK_SAMPLES_PER_PIECE: usize = 64;
/// Floor of a knot interval's share of the path length [rad]: a repeated knot still gets a
/// positive (tiny) duration.
const MIN_INTERVAL_RAD: f64 = 1e-9;

/// τ with s(τ) = σ (s increases monotonically on [0, 1]), by bisection.
fn inverse_time_law(sigma: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if time_law(mid).0 < sigma {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The piece durations [s] and per-joint quintics of a swing through `knots` [rad] (at least
/// two), at rest at the knots listed in `rests` (besides the first and the last), whose peak
/// joint acceleration is `max_acceleration` [rad/s²].
pub fn timed_swing(knots: &[LegAngles], rests: &[usize], max_acceleration: f64) -> Result<(Vec<f64>, Vec<[Quintic; 4]>), GaitError> {
    if knots.len() < 2 {
        return Err(GaitError::Geometry(format!("a swing needs at least two knots, got {}", knots.len())));
    }
    if !(max_acceleration.is_finite() && max_acceleration > 0.0) {
        return Err(GaitError::NotFinite("swing joint acceleration limit"));
    }
    let mut bounds: Vec<usize> = rests.iter().copied().filter(|&k| k > 0 && k < knots.len() - 1).collect();
    bounds.push(0);
    bounds.push(knots.len() - 1);
    bounds.sort_unstable();
    bounds.dedup();
    let (mut durations, mut pieces) = (Vec::new(), Vec::new());
    for w in bounds.windows(2) {
        let (d, p) = rest_to_rest(&knots[w[0]..=w[1]], max_acceleration)?;
        durations.extend(d);
        pieces.extend(p);
    }
    Ok((durations, pieces))
}

/// [`timed_swing`] of knots with no rest between the first and the last.
fn rest_to_rest(knots: &[LegAngles], max_acceleration: f64) -> Result<(Vec<f64>, Vec<[Quintic; 4]>), GaitError> {
    let n = knots.len();
    let lengths: Vec<f64> =
        knots.windows(2).map(|w| (0..4).map(|j| (w[1][j] - w[0][j]).abs()).fold(0.0, f64::max).max(MIN_INTERVAL_RAD)).collect();
    let total: f64 = lengths.iter().sum();
    let mut sigma = vec![0.0; n];
    for k in 1..n {
        sigma[k] = sigma[k - 1] + lengths[k - 1] / total;
    }
    sigma[n - 1] = 1.0;
    let tau: Vec<f64> = sigma
        .iter()
        .map(|&s| {
            if s <= 0.0 {
                0.0
            } else if s >= 1.0 {
                1.0
            } else {
                inverse_time_law(s)
            }
        })
        .collect();
    // Tangent dq/dσ at each knot: central differences inside, one-sided at the ends (where
    // ṡ = s̈ = 0, so it does not matter).
    let tangent = |k: usize, j: usize| -> f64 {
        let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
        (knots[b][j] - knots[a][j]) / (sigma[b] - sigma[a])
    };
    // States at the knots for T = 1, then the pieces for duration `t_total`.
    let state = |k: usize, j: usize, t_total: f64| {
        let (_, ds, dds) = time_law(tau[k]);
        let m = tangent(k, j);
        JointState { pos: knots[k][j], vel: m * ds / t_total, acc: m * dds / (t_total * t_total) }
    };
    let build = |t_total: f64| -> Result<(Vec<f64>, Vec<[Quintic; 4]>), GaitError> {
        let durations: Vec<f64> = (0..n - 1).map(|k| (tau[k + 1] - tau[k]).max(f64::MIN_POSITIVE) * t_total).collect();
        let mut pieces = Vec::with_capacity(n - 1);
        for k in 0..n - 1 {
            let mut piece = Vec::with_capacity(4);
            for j in 0..4 {
                piece.push(Quintic::new(state(k, j, t_total), state(k + 1, j, t_total), durations[k]).map_err(GaitError::Trajectory)?);
            }
            let [a, b, c, d]: [Quintic; 4] = piece.try_into().expect("four joints");
            pieces.push([a, b, c, d]);
        }
        Ok((durations, pieces))
    };
    let (unit_durations, unit_pieces) = build(1.0)?;
    let mut peak: f64 = 0.0;
    for (d, piece) in unit_durations.iter().zip(&unit_pieces) {
        for q in piece {
            for i in 0..=PEAK_SAMPLES_PER_PIECE {
                let t = d * i as f64 / PEAK_SAMPLES_PER_PIECE as f64;
                peak = peak.max(q.at(t.min(*d)).map_err(GaitError::Trajectory)?.acc.abs());
            }
        }
    }
    if peak <= 0.0 {
        // Every knot the same: nothing moves; keep the unit timing.
        return Ok((unit_durations, unit_pieces));
    }
    build((peak / max_acceleration).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::plan::TIME_LAW_PEAK_ACC;

    fn sample(durations: &[f64], pieces: &[[Quintic; 4]], t: f64) -> [JointState; 4] {
        let mut t0 = 0.0;
        for (d, p) in durations.iter().zip(pieces) {
            if t <= t0 + d {
                return std::array::from_fn(|j| p[j].at((t - t0).clamp(0.0, *d)).unwrap());
            }
            t0 += d;
        }
        let (d, p) = (durations.last().unwrap(), pieces.last().unwrap());
        std::array::from_fn(|j| p[j].at(*d).unwrap())
    }

    #[test]
    fn a_straight_swing_is_the_closed_form_rest_to_rest_quintic() {
        // One piece from a to b: T = sqrt(10 sqrt(3)/3 * D / a_max), D the largest joint move.
        let a = [0.1, -0.5, 1.0, -1.6];
        let b = [0.1, 0.3, 0.6, -1.2];
        let (d, _) = timed_swing(&[a, b], &[], 3.0).unwrap();
        let expected = (TIME_LAW_PEAK_ACC * 0.8 / 3.0).sqrt();
        assert_eq!(d.len(), 1);
        assert!((d[0] - expected).abs() < 1e-3 * expected, "{} vs {expected}", d[0]);
        // The same straight move cut into five knots is timed the same (one time law).
        let knots: Vec<LegAngles> = (0..5).map(|k| std::array::from_fn(|j| a[j] + (b[j] - a[j]) * k as f64 / 4.0)).collect();
        let (d5, _) = timed_swing(&knots, &[], 3.0).unwrap();
        // Resting at the middle knot: two rest-to-rest halves, each of the closed form.
        let (d2, _) = timed_swing(&knots, &[2], 3.0).unwrap();
        let half = (TIME_LAW_PEAK_ACC * 0.4 / 3.0).sqrt();
        assert!((d2[0] + d2[1] - half).abs() < 1e-3 * half && (d2[2] + d2[3] - half).abs() < 1e-3 * half, "{d2:?}");
        let total: f64 = d5.iter().sum();
        assert!((total - expected).abs() < 1e-3 * expected, "{total} vs {expected}");
    }

    #[test]
    fn a_curved_swing_passes_its_knots_at_rest_ends_and_peaks_at_the_limit() {
        // A curved joint path with a rest at knot 3. Second method for the acceleration:
        // central differences of the sampled positions.
        let knots = [[0.0, 0.0, 0.0, 0.0], [0.0, -0.3, 0.5, 0.0], [0.0, -0.4, 0.9, -0.1], [0.05, -0.3, 1.2, -0.3], [0.05, 0.0, 1.4, -0.4]];
        let a_max = 3.0;
        let (d, p) = timed_swing(&knots, &[3], a_max).unwrap();
        let total: f64 = d.iter().sum();
        let mut t0 = 0.0;
        for (k, dk) in d.iter().enumerate() {
            let s = sample(&d, &p, t0);
            for j in 0..4 {
                assert!((s[j].pos - knots[k][j]).abs() < 1e-12, "knot {k} joint {j}");
            }
            t0 += dk;
        }
        let end = sample(&d, &p, total);
        let start = sample(&d, &p, 0.0);
        for j in 0..4 {
            assert!((end[j].pos - knots[4][j]).abs() < 1e-12);
            assert!(start[j].vel.abs() < 1e-12 && end[j].vel.abs() < 1e-12);
            assert!(start[j].acc.abs() < 1e-12 && end[j].acc.abs() < 1e-12);
        }
        let h = 1e-4;
        let mut peak: f64 = 0.0;
        let steps = 4000;
        for i in 1..steps {
            let t = total * i as f64 / steps as f64;
            if t < h || t > total - h {
                continue;
            }
            let (m, c, q) = (sample(&d, &p, t - h), sample(&d, &p, t), sample(&d, &p, t + h));
            for j in 0..4 {
                peak = peak.max(((q[j].pos - 2.0 * c[j].pos + m[j].pos) / (h * h)).abs());
            }
        }
        assert!(peak <= a_max * 1.01 && peak >= a_max * 0.97, "peak {peak} rad/s^2 against the limit {a_max}");
        // At rest at knot 3.
        let at3: f64 = d[..3].iter().sum();
        assert!(sample(&d, &p, at3).iter().all(|s| s.vel.abs() < 1e-12));
        // One time law between rests is faster than resting at every knot.
        let rest_to_rest: f64 = knots
            .windows(2)
            .map(|w| (TIME_LAW_PEAK_ACC * (0..4).map(|j| (w[1][j] - w[0][j]).abs()).fold(0.0, f64::max) / a_max).sqrt())
            .sum();
        assert!(total < rest_to_rest, "{total} s against {rest_to_rest} s");
    }

    #[test]
    fn bad_limits_and_too_few_knots_are_refused() {
        let a = [0.0; 4];
        assert!(timed_swing(&[a], &[], 3.0).is_err());
        assert!(timed_swing(&[a, [0.1; 4]], &[], f64::NAN).is_err());
        assert!(timed_swing(&[a, [0.1; 4]], &[], 0.0).is_err());
        // A swing that does not move is still a valid, timed trajectory.
        let (d, _) = timed_swing(&[a, a], &[], 3.0).unwrap();
        assert!(d[0] > 0.0);
    }
}
