//! Inverse kinematics of the planar 2-link leg of the walking model (Fig. 5-3a), in the
//! frame and sign convention of [`crate::chains::walking_leg`]: x forward, z up, both joint
//! axes +y, the leg hanging along −z at zero angles. A rotation by q about +y turns the
//! hanging direction (0, −1) of the x-z plane into (−sin q, −cos q), so the wheel centre
//! relative to the hip is
//!   x = −l_1 sin q_1 − l_2 sin(q_1 + q_2),  z = −l_1 cos q_1 − l_2 cos(q_1 + q_2).
//! Closed form by the law of cosines (the algebraic method of 5.2).

/// Joint angles (q_1 hip, q_2 knee) [rad].
pub type LegAngles = [f64; 2];

#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum IkError {
    #[error("wheel target ({x:.3}, {z:.3}) m from the hip is out of the leg's reach ({min:.3}..{max:.3} m)")]
    OutOfReach { x: f64, z: f64, min: f64, max: f64 },
}

/// Forward kinematics: wheel centre (x, z) relative to the hip [m] for angles `q` [rad]
/// and link lengths l_1, l_2 [m].
pub fn forward(l1: f64, l2: f64, q: LegAngles) -> [f64; 2] {
    let a12 = q[0] + q[1];
    [-l1 * q[0].sin() - l2 * a12.sin(), -l1 * q[0].cos() - l2 * a12.cos()]
}

/// Inverse kinematics on a given knee branch: q_2 has the sign of `knee_sign` (±1).
pub fn inverse_branch(l1: f64, l2: f64, x: f64, z: f64, knee_sign: f64) -> Result<LegAngles, IkError> {
    let (big_x, big_y) = (-z, -x);
    let r2 = big_x * big_x + big_y * big_y;
    let (min, max) = ((l1 - l2).abs(), l1 + l2);
    let r = r2.sqrt();
    if !r.is_finite() || r > max * (1.0 + 1e-12) || r < min * (1.0 - 1e-12) || r == 0.0 {
        return Err(IkError::OutOfReach { x, z, min, max });
    }
    let c2 = ((r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let q2 = knee_sign.signum() * c2.acos();
    let q1 = big_y.atan2(big_x) - (l2 * q2.sin()).atan2(l1 + l2 * q2.cos());
    Ok([q1, q2])
}

/// Joint rates and accelerations [rad/s, rad/s²] for a wheel-centre velocity `v` and
/// acceleration `a` relative to the hip [m/s, m/s²] at angles `q`: q̇ = J⁻¹ v,
/// q̈ = J⁻¹ (a − J̇ q̇), with J the Jacobian of [`forward`]. Near a stretched or folded leg
/// (sin q_2 = 0) J is singular; the gait keeps away from it.
pub fn rates(l1: f64, l2: f64, q: LegAngles, v: [f64; 2], a: [f64; 2]) -> (LegAngles, LegAngles) {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let j = [[-l1 * c1 - l2 * c12, -l2 * c12], [l1 * s1 + l2 * s12, l2 * s12]];
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    let solve = |b: [f64; 2]| [(j[1][1] * b[0] - j[0][1] * b[1]) / det, (-j[1][0] * b[0] + j[0][0] * b[1]) / det];
    let qd = solve(v);
    let w1 = qd[0];
    let w12 = qd[0] + qd[1];
    let jd = [[l1 * s1 * w1 + l2 * s12 * w12, l2 * s12 * w12], [l1 * c1 * w1 + l2 * c12 * w12, l2 * c12 * w12]];
    let b = [a[0] - (jd[0][0] * qd[0] + jd[0][1] * qd[1]), a[1] - (jd[1][0] * qd[0] + jd[1][1] * qd[1])];
    (qd, solve(b))
}

/// Inverse kinematics: angles that put the wheel centre at (x, z) relative to the hip [m].
/// Of the two solutions, the one with the knee behind the hip-wheel line (−x side, away
/// from the step) is returned, so the knee never leads into the riser.
pub fn inverse(l1: f64, l2: f64, x: f64, z: f64) -> Result<LegAngles, IkError> {
    // Standard 2R form: X = l1 cos a1 + l2 cos(a1 + a2), Y = l1 sin a1 + l2 sin(a1 + a2)
    // with X = −z, Y = −x and a = q.
    let (big_x, big_y) = (-z, -x);
    let r2 = big_x * big_x + big_y * big_y;
    let (min, max) = ((l1 - l2).abs(), l1 + l2);
    let r = r2.sqrt();
    if !r.is_finite() || r > max * (1.0 + 1e-12) || r < min * (1.0 - 1e-12) || r == 0.0 {
        return Err(IkError::OutOfReach { x, z, min, max });
    }
    let c2 = ((r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let candidates = [c2.acos(), -c2.acos()];
    let mut best: Option<(f64, LegAngles)> = None;
    for q2 in candidates {
        let q1 = big_y.atan2(big_x) - (l2 * q2.sin()).atan2(l1 + l2 * q2.cos());
        // Knee x relative to the hip: −l1 sin q1; keep the rearmost knee.
        let knee_x = -l1 * q1.sin();
        if best.is_none_or(|(kx, _)| knee_x < kx) {
            best = Some((knee_x, [q1, q2]));
        }
    }
    Ok(best.map(|(_, q)| q).expect("two candidates"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chains::walking_leg::WalkingLegParams;
    use crate::kinematics::chain_fk::ChainFk;
    use nalgebra::Isometry3;

    #[test]
    fn inverse_then_forward_and_agrees_with_the_chain() {
        let leg = WalkingLegParams::load_default().unwrap();
        let (l1, l2) = (leg.link1_length(), leg.link2_length());
        let chain = leg.chain();
        let mut fk = ChainFk::new(&chain);
        for (x, z) in [(0.0, -0.392), (0.392, -0.098), (0.098, 0.0), (0.2, -0.3), (-0.1, -0.5)] {
            let q = inverse(l1, l2, x, z).unwrap();
            let p = forward(l1, l2, q);
            assert!((p[0] - x).abs() < 1e-12 && (p[1] - z).abs() < 1e-12, "{x} {z}: {p:?}");
            // The URDF-convention chain puts its wheel link origin at the same point.
            let poses = fk.compute(&chain, &Isometry3::identity(), &[q[0], q[1], 0.0]).unwrap();
            let w = poses[2].translation.vector;
            assert!((w.x - x).abs() < 1e-12 && (w.z - z).abs() < 1e-12 && w.y.abs() < 1e-12, "{w:?}");
            // Knee behind the hip-wheel line (away from the step), for targets below the hip.
            if z < -0.1 {
                let knee = poses[1].translation.vector;
                assert!(knee.x < x / 2.0, "{x} {z}: knee {knee:?}");
            }
        }
        assert!(matches!(inverse(l1, l2, 1.0, 0.0), Err(IkError::OutOfReach { .. })));
    }

    #[test]
    fn rates_match_finite_differences_of_a_path() {
        // Wheel on a circle around a point: compare q̇, q̈ with central differences of the IK.
        let (l1, l2) = (0.294, 0.294);
        let path = |t: f64| [0.1 + 0.05 * (2.0 * t).cos(), -0.35 + 0.05 * (2.0 * t).sin()];
        let ikq = |t: f64| {
            let p = path(t);
            inverse_branch(l1, l2, p[0], p[1], 1.0).unwrap()
        };
        let t: f64 = 0.4;
        let dt = 1e-4;
        let v = [-0.1 * (2.0 * t).sin(), 0.1 * (2.0 * t).cos()];
        let a = [-0.2 * (2.0 * t).cos(), -0.2 * (2.0 * t).sin()];
        let (qd, qdd) = rates(l1, l2, ikq(t), v, a);
        for i in 0..2 {
            let fd = (ikq(t + dt)[i] - ikq(t - dt)[i]) / (2.0 * dt);
            let fdd = (ikq(t + dt)[i] - 2.0 * ikq(t)[i] + ikq(t - dt)[i]) / (dt * dt);
            assert!((qd[i] - fd).abs() < 1e-6, "{i}: {} vs {fd}", qd[i]);
            assert!((qdd[i] - fdd).abs() < 1e-4, "{i}: {} vs {fdd}", qdd[i]);
        }
    }
}
