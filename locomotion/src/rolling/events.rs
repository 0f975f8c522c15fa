//! Stage hand-overs of the rolling model, eq. 4.30-4.39: the state at the end of one stage
//! becomes the initial state of the next by a change of coordinates, with no jump in the
//! wheel's position, velocity or spin (the hand-over is a coordinate change, not a collision).
//!
//! Stage 1/3 states are Cartesian (x, y, ẋ, ẏ); stage 2 is polar about the corner-arc centre
//! C = (d + r_c, h − r_c), r = |CP| (4.30), φ from the backward-pointing local x_c axis
//! (4.31-4.32, with atan2 so every quadrant is right), ṙ and φ̇ from the velocity's projection on
//! e_r = (−cos φ, sin φ) and e_φ = (sin φ, cos φ) (4.33-4.35). The way back, 4.37-4.38, is the
//! inverse map (the thesis's 4.37 prints `+ h + r_c` and `− r sin φ`; the geometry of 4.31
//! gives y = h − r_c + r sin φ, which is what is used). θ, θ̇ (global frame) and the energy
//! accumulators carry over unchanged (see `stages`).

use super::stages::{DIM, Q0, Q1, StepGeometry, V0, V1};

/// Stage 1 or 3 (Cartesian) state to stage 2 (polar), eq. 4.30-4.35.
pub fn to_polar(step: &StepGeometry, y: &[f64]) -> [f64; DIM] {
    let c = step.corner_centre();
    let rcx = -(y[Q0] - c[0]);
    let rcy = y[Q1] - c[1];
    let r = rcx.hypot(rcy);
    let phi = rcy.atan2(rcx);
    let (s, co) = phi.sin_cos();
    let (vx, vy) = (y[V0], y[V1]);
    let mut out = [0.0; DIM];
    out.copy_from_slice(&y[..DIM]);
    out[Q0] = r;
    out[Q1] = phi;
    out[V0] = -vx * co + vy * s;
    out[V1] = (vx * s + vy * co) / r;
    out
}

/// Stage 2 (polar) state to stage 1 or 3 (Cartesian), eq. 4.37-4.38.
pub fn to_cartesian(step: &StepGeometry, y: &[f64]) -> [f64; DIM] {
    let c = step.corner_centre();
    let (r, phi, rd, phid) = (y[Q0], y[Q1], y[V0], y[V1]);
    let (s, co) = phi.sin_cos();
    let mut out = [0.0; DIM];
    out.copy_from_slice(&y[..DIM]);
    out[Q0] = c[0] - r * co;
    out[Q1] = c[1] + r * s;
    out[V0] = -rd * co + r * phid * s;
    out[V1] = rd * s + r * phid * co;
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rolling::stages::{OMEGA, THETA};

    #[test]
    fn hand_over_maps_are_inverse_and_keep_speed() {
        let step = StepGeometry { height: 0.2, riser_x: 0.392, corner_radius: 0.002, end_x: 0.49, flat: false };
        // A wheel against the riser, just reaching the arc centre's height, moving up-right.
        let mut y = [0.0; DIM];
        y[Q0] = 0.3;
        y[Q1] = 0.198;
        y[THETA] = -3.0;
        y[V0] = 0.4;
        y[V1] = 1.7;
        y[OMEGA] = -30.0;
        let p = to_polar(&step, &y);
        // 4.30-4.32 by hand: r_cx = −(0.3 − 0.394) = 0.094, r_cy = 0.198 − 0.198 = 0.
        assert!((p[Q0] - 0.094).abs() < 1e-12 && p[Q1].abs() < 1e-12);
        // Speed is preserved (eq. 4.34): ṙ² + (r φ̇)² = ẋ² + ẏ².
        let v2 = p[V0].powi(2) + (p[Q0] * p[V1]).powi(2);
        assert!((v2 - (0.4f64.powi(2) + 1.7f64.powi(2))).abs() < 1e-12);
        let back = to_cartesian(&step, &p);
        for i in 0..DIM {
            assert!((back[i] - y[i]).abs() < 1e-12, "component {i}: {} vs {}", back[i], y[i]);
        }
    }
}
