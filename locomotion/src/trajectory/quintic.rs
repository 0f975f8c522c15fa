//! Quintic joint trajectory, thesis eq. 5.41-5.52.
//!
//! θ(t) = a_0 + a_1 t + a_2 t² + a_3 t³ + a_4 t⁴ + a_5 t⁵ on 0 ≤ t ≤ t_f (eq. 5.41), with
//! position, rate and acceleration given at both ends (eq. 5.44-5.45). The six conditions
//! form A x = b of eq. 5.52; its solution in closed form is
//! a_0 = θ_0, a_1 = θ̇_0, a_2 = θ̈_0 / 2, and with T = t_f, Δ = θ_f − θ_0:
//! - a_3 = [20 Δ − (8 θ̇_f + 12 θ̇_0) T − (3 θ̈_0 − θ̈_f) T²] / (2 T³)
//! - a_4 = [−30 Δ + (14 θ̇_f + 16 θ̇_0) T + (3 θ̈_0 − 2 θ̈_f) T²] / (2 T⁴)
//! - a_5 = [12 Δ − 6 (θ̇_f + θ̇_0) T − (θ̈_0 − θ̈_f) T²] / (2 T⁵)
//!
//! Eq. 5.51 as printed starts with "3 a_2"; the matrix of eq. 5.52 has the correct 2 (the
//! second derivative of a_2 t² is 2 a_2), which is what is solved here.
//! Time is local: t = 0 at the start of the segment.

/// Position [rad], rate [rad/s] and acceleration [rad/s²] of a joint.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointState {
    pub pos: f64,
    pub vel: f64,
    pub acc: f64,
}

impl JointState {
    /// At rest at `pos` [rad].
    pub fn at_rest(pos: f64) -> Self {
        JointState { pos, vel: 0.0, acc: 0.0 }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrajectoryError {
    #[error("trajectory duration must be a positive finite number of seconds, got {0}")]
    Duration(f64),
    #[error("trajectory {which} state is not finite ({state:?})")]
    State { which: &'static str, state: JointState },
    #[error("time {t} s is outside the trajectory [0, {duration}] s")]
    Time { t: f64, duration: f64 },
}

/// One joint's quintic between two states over `duration` = t_f seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quintic {
    /// a_0 .. a_5 of eq. 5.41 [rad, rad/s, rad/s², rad/s³, rad/s⁴, rad/s⁵].
    pub coefficients: [f64; 6],
    /// t_f [s].
    pub duration: f64,
}

impl Quintic {
    /// Solve eq. 5.52 for the coefficients. A duration ≤ 0, infinite or NaN, or a
    /// non-finite state, is an error.
    pub fn new(start: JointState, end: JointState, duration: f64) -> Result<Self, TrajectoryError> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(TrajectoryError::Duration(duration));
        }
        for (which, s) in [("start", start), ("end", end)] {
            if !(s.pos.is_finite() && s.vel.is_finite() && s.acc.is_finite()) {
                return Err(TrajectoryError::State { which, state: s });
            }
        }
        let t = duration;
        let (t2, t3) = (t * t, t * t * t);
        let delta = end.pos - start.pos;
        let a3 = (20.0 * delta - (8.0 * end.vel + 12.0 * start.vel) * t - (3.0 * start.acc - end.acc) * t2) / (2.0 * t3);
        let a4 = (-30.0 * delta + (14.0 * end.vel + 16.0 * start.vel) * t + (3.0 * start.acc - 2.0 * end.acc) * t2) / (2.0 * t3 * t);
        let a5 = (12.0 * delta - 6.0 * (end.vel + start.vel) * t - (start.acc - end.acc) * t2) / (2.0 * t3 * t2);
        let coefficients = [start.pos, start.vel, start.acc / 2.0, a3, a4, a5];
        if coefficients.iter().any(|c| !c.is_finite()) {
            // A duration so short that t_f⁵ underflows.
            return Err(TrajectoryError::Duration(duration));
        }
        Ok(Quintic { coefficients, duration })
    }

    /// Position, rate and acceleration at local time `t` [s], 0 ≤ t ≤ t_f (eq. 5.41-5.43).
    pub fn at(&self, t: f64) -> Result<JointState, TrajectoryError> {
        if !(t >= 0.0 && t <= self.duration) {
            return Err(TrajectoryError::Time { t, duration: self.duration });
        }
        let a = &self.coefficients;
        let pos = a[0] + t * (a[1] + t * (a[2] + t * (a[3] + t * (a[4] + t * a[5]))));
        let vel = a[1] + t * (2.0 * a[2] + t * (3.0 * a[3] + t * (4.0 * a[4] + t * 5.0 * a[5])));
        let acc = 2.0 * a[2] + t * (6.0 * a[3] + t * (12.0 * a[4] + t * 20.0 * a[5]));
        Ok(JointState { pos, vel, acc })
    }

    /// The matrix A of eq. 5.52 for a duration `t_f` [s] (rows: θ(0), θ(t_f), θ̇(0), θ̇(t_f),
    /// θ̈(0), θ̈(t_f)), so that A a = b with b = [θ_0, θ_f, θ̇_0, θ̇_f, θ̈_0, θ̈_f].
    pub fn boundary_matrix(t_f: f64) -> nalgebra::Matrix6<f64> {
        let t = t_f;
        nalgebra::Matrix6::from_row_slice(&[
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0, //
            1.0,
            t,
            t.powi(2),
            t.powi(3),
            t.powi(4),
            t.powi(5), //
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0, //
            0.0,
            1.0,
            2.0 * t,
            3.0 * t.powi(2),
            4.0 * t.powi(3),
            5.0 * t.powi(4), //
            0.0,
            0.0,
            2.0,
            0.0,
            0.0,
            0.0, //
            0.0,
            0.0,
            2.0,
            6.0 * t,
            12.0 * t.powi(2),
            20.0 * t.powi(3),
        ])
    }
}
