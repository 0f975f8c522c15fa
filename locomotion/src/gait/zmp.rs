//! How far a plan's accelerations move the centre of pressure off the centre of gravity's
//! ground projection: the error of the quasi-static stability margin S_SM (thesis 8.1) on a
//! moving robot.
//!
//! S_SM measures the centre of gravity's projection c against the support polygon, as if
//! the robot stood still. Moving, the point the ground's reaction must act through is the
//! zero-moment point p. With the body and the 16 leg links of the URDF as rigid bodies of
//! mass m_i at c_i, accelerations c̈_i and rates of angular momentum about their own centres
//! L̇_i (world axes), on a horizontal plane at height z₀ (Kajita et al., *Introduction to
//! Humanoid Robotics*, the ZMP of a multibody):
//!
//!   f_i = m_i (ẍ_i, ÿ_i, z̈_i + g)
//!   p_x = (Σ x_i f_iz − (z_i − z₀) f_ix − L̇_iy) / Σ f_iz
//!   p_y = (Σ y_i f_iz − (z_i − z₀) f_iy + L̇_ix) / Σ f_iz
//!
//! so the dynamic margin is at least S_SM − |p − c|. The support lies on two planes, the
//! floor (z = 0) and the step top (z = h); p − c is affine in z₀, so the larger of the two
//! bounds every plane between them, and that is the shift reported.

use nalgebra::{Matrix3, Point3, UnitQuaternion, Vector2, Vector3};

use super::GaitError;
use super::plan::Plan;
use super::robot::GaitRobot;

/// One rigid body of the robot at an instant, in the world: mass [kg], centre of mass [m], its
/// acceleration [m/s²], and the rate of its angular momentum about that centre [N m].
#[derive(Debug, Clone, Copy)]
pub struct BodyState {
    pub mass: f64,
    pub pos: Point3<f64>,
    pub acc: Vector3<f64>,
    pub angular_momentum_rate: Vector3<f64>,
}

/// p − c [m] (horizontal, world x and y) of `bodies` under gravity `g` [m/s²] along −z, the
/// zero-moment point taken on the plane z = `z0` [m].
pub fn shift(bodies: &[BodyState], g: f64, z0: f64) -> Vector2<f64> {
    let (mut num, mut den, mut m, mut c) = (Vector2::zeros(), 0.0, 0.0, Vector2::zeros());
    for b in bodies {
        let fz = b.mass * (g + b.acc.z);
        let l = b.angular_momentum_rate;
        num += fz * b.pos.xy().coords - b.mass * (b.pos.z - z0) * b.acc.xy() + Vector2::new(-l.y, l.x);
        den += fz;
        m += b.mass;
        c += b.mass * b.pos.xy().coords;
    }
    num / den - c / m
}

/// The largest |p − c| over a plan and where it happens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanShift {
    /// Largest horizontal shift of the zero-moment point from the centre of gravity [m].
    pub max_m: f64,
    /// Plan time of that sample [s].
    pub at_s: f64,
    /// Phase label of that sample.
    pub phase: &'static str,
}

/// Rigid bodies: mass [kg], world centre of mass [m], world orientation, inertia about the
/// centre in the body's own axes [kg m²].
type Bodies = Vec<(f64, Point3<f64>, UnitQuaternion<f64>, Matrix3<f64>)>;

/// Each rigid body of `plan` at time `t` [s], and the sample's phase.
fn bodies_at(robot: &GaitRobot, plan: &Plan, t: f64) -> Result<(Bodies, &'static str), GaitError> {
    let s = plan.sample(robot, t)?;
    let iso = s.body.isometry();
    let frames = robot.frames(&s.q);
    Ok((robot.rigid_bodies(&frames).iter().map(|&(m, p, r, i)| (m, iso * p, iso.rotation * r, i)).collect(), s.phase))
}

/// Angular velocity [rad/s] (world axes) carrying `a` to `b` in `dt` [s].
fn angular_velocity(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>, dt: f64) -> Vector3<f64> {
    (b * a.inverse()).scaled_axis() / dt
}

/// The step of the central differences [s]: the sim's physics step.
const H_S: f64 = 2e-3;

/// [`shift`] sampled every `dt` [s] over `plan` under the robot's gravity, the larger of the
/// floor's and the step top's plane: accelerations by central differences of the bodies'
/// positions, angular momenta R I Rᵀ ω from their orientations, both with a step of 2 ms.
pub fn plan_shift(robot: &GaitRobot, plan: &Plan, dt: f64) -> Result<PlanShift, GaitError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(GaitError::NotFinite("ZMP sampling period"));
    }
    let h = H_S;
    let mut worst = PlanShift { max_m: 0.0, at_s: 0.0, phase: plan.segments.first().map_or("", |s| s.phase) };
    let n = (plan.duration_s / dt).ceil() as usize;
    for k in 0..=n {
        let t = (k as f64 * dt).min(plan.duration_s);
        if t < 2.0 * h || t > plan.duration_s - 2.0 * h {
            continue; // the plan starts and ends at rest
        }
        let at = |d: f64| bodies_at(robot, plan, t + d * h).map(|(b, _)| b);
        let (mm, m, (c, phase), p, pp) = (at(-2.0)?, at(-1.0)?, bodies_at(robot, plan, t)?, at(1.0)?, at(2.0)?);
        let momentum = |before: &Bodies, mid: &Bodies, after: &Bodies, i: usize| {
            let (r, inertia) = (mid[i].2.to_rotation_matrix(), mid[i].3);
            r * inertia * r.transpose() * angular_velocity(&before[i].2, &after[i].2, 2.0 * h)
        };
        let bodies: Vec<BodyState> = (0..c.len())
            .map(|i| BodyState {
                mass: c[i].0,
                pos: c[i].1,
                acc: (p[i].1.coords - 2.0 * c[i].1.coords + m[i].1.coords) / (h * h),
                angular_momentum_rate: (momentum(&c, &p, &pp, i) - momentum(&mm, &m, &c, i)) / (2.0 * h),
            })
            .collect();
        let d = [0.0, plan.step.height_m].iter().map(|&z0| shift(&bodies, robot.gravity_m_s2, z0).norm()).fold(0.0, f64::max);
        if d > worst.max_m {
            worst = PlanShift { max_m: d, at_s: t, phase };
        }
    }
    Ok(worst)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn still(mass: f64, pos: Point3<f64>) -> BodyState {
        BodyState { mass, pos, acc: Vector3::zeros(), angular_momentum_rate: Vector3::zeros() }
    }

    #[test]
    fn a_point_mass_is_the_cart_table_closed_form() {
        // One mass at height z accelerating by a: p − c = −z a / (g + a_z) (the cart-table model).
        let pm = BodyState { acc: Vector3::new(0.8, -0.3, 0.5), ..still(3.0, Point3::new(0.2, -0.1, 0.25)) };
        let s = shift(&[pm], 9.81, 0.0);
        assert!((s.x - (-0.25 * 0.8 / 10.31)).abs() < 1e-12 && (s.y - (0.25 * 0.3 / 10.31)).abs() < 1e-12, "{s:?}");
        // At rest, any number of bodies: no shift; a higher plane, shorter levers.
        assert!(shift(&[still(3.0, pm.pos), still(1.0, Point3::new(-0.4, 0.3, 0.1))], 9.81, 0.0).norm() < 1e-15);
        assert!(shift(&[pm], 9.81, 0.1).norm() < s.norm());
    }

    #[test]
    fn two_masses_accelerating_oppositely_at_one_height_cancel() {
        // Equal and opposite horizontal inertial forces at the same height: no net moment.
        let a = BodyState { acc: Vector3::new(1.0, 0.0, 0.0), ..still(2.0, Point3::new(0.0, 0.0, 0.3)) };
        let b = BodyState { acc: Vector3::new(-2.0, 0.0, 0.0), ..still(1.0, Point3::new(0.5, 0.0, 0.3)) };
        assert!(shift(&[a, b], 9.81, 0.0).norm() < 1e-12);
    }

    #[test]
    fn a_spinning_up_body_moves_the_point_by_its_torque_over_its_weight() {
        // A body still but gaining angular momentum about world y at rate τ needs the ground to
        // supply −τ: the reaction m g acts at −τ / (m g) in x. About x the sign turns.
        let mut b = still(2.0, Point3::new(0.1, 0.2, 0.3));
        b.angular_momentum_rate = Vector3::new(0.0, 0.5, 0.0);
        let s = shift(&[b], 9.81, 0.0);
        assert!((s.x + 0.5 / (2.0 * 9.81)).abs() < 1e-12 && s.y.abs() < 1e-15, "{s:?}");
        b.angular_momentum_rate = Vector3::new(0.5, 0.0, 0.0);
        let s = shift(&[b], 9.81, 0.0);
        assert!((s.y - 0.5 / (2.0 * 9.81)).abs() < 1e-12 && s.x.abs() < 1e-15, "{s:?}");
    }

    #[test]
    fn angular_velocity_recovers_a_constant_rotation() {
        let w = Vector3::new(0.3, -1.2, 0.7);
        let a = UnitQuaternion::from_euler_angles(0.2, -0.4, 1.0);
        let b = UnitQuaternion::from_scaled_axis(w * 0.004) * a;
        assert!((angular_velocity(&a, &b, 0.004) - w).norm() < 1e-9);
    }

    #[test]
    fn the_shift_of_a_plan_walked_twice_as_fast_is_four_times_as_large() {
        // Second method for the sampling: every acceleration x4 (and the shortest body move
        // halved) times every move by 1/2, the same poses; the inertial terms then scale by 4
        // and the shift with them, within what z̈ changes in the denominator.
        use crate::gait::{Step, plan_whole_body, whole_body_start};
        let (robot, params, plan) = super::super::ht_plan();
        let mut fast = params.clone();
        fast.joint_acceleration_rad_per_s2 *= 4.0;
        fast.body_acceleration_m_per_s2 *= 4.0;
        fast.min_body_move_s *= 0.5;
        let quick = plan_whole_body(&robot, &fast, whole_body_start(&robot, &fast, 1.0), Step::new(0.098, 1.0).unwrap()).unwrap();
        assert_eq!(quick.segments.len(), plan.segments.len());
        assert!((quick.duration_s - 0.5 * plan.duration_s).abs() < 1e-6 * plan.duration_s, "{} vs {}", quick.duration_s, plan.duration_s);
        let (slow, fast) = (plan_shift(&robot, &plan, 0.01).unwrap(), plan_shift(&robot, &quick, 0.005).unwrap());
        let ratio = fast.max_m / slow.max_m;
        assert!((3.6..4.4).contains(&ratio), "{fast:?} against {slow:?}: x{ratio}");
    }

    #[test]
    fn the_plans_inertia_keeps_within_the_safety_margin() {
        // The gait's accelerations (params/gait.yaml) are chosen so that the quasi-static
        // margin the planner keeps at the safety margin leaves the zero-moment point inside
        // the support: at h_t and at 2 h_t, the highest step that plans and the largest shift.
        use crate::gait::{Step, plan_whole_body, whole_body_start};
        let (robot, params, plan) = super::super::ht_plan();
        let two = plan_whole_body(&robot, &params, whole_body_start(&robot, &params, 1.0), Step::new(0.196, 1.0).unwrap()).unwrap();
        for plan in [plan, two] {
            let s = plan_shift(&robot, &plan, 0.01).unwrap();
            assert!(s.max_m > 1e-3, "a moving plan shifts the centre of pressure: {s:?}");
            assert!(s.max_m <= params.safety_margin_m, "{s:?} against the safety margin {} m", params.safety_margin_m);
        }
    }
}
