//! How far a plan's accelerations move the centre of pressure off the centre of gravity's
//! ground projection: the error of the quasi-static stability margin S_SM (thesis 8.1) on a
//! moving robot.
//!
//! S_SM measures the centre of gravity's projection c against the support polygon, as if
//! the robot stood still. Moving, the point the ground's reaction must act through is the
//! zero-moment point p. With the body and the 16 leg links of the URDF as point masses m_i
//! at c_i with accelerations c̈_i, on a horizontal plane at height z₀ (the zero-moment
//! point of Vukobratović, for point masses: the links' own rotational inertia I_i ω̇_i is
//! left out):
//!
//!   p = Σ m_i ((g + z̈_i) (x_i, y_i) − (z_i − z₀) (ẍ_i, ÿ_i)) / Σ m_i (g + z̈_i)
//!
//! so the dynamic margin is at least S_SM − |p − c|. z₀ is the floor (z = 0), at or below
//! every support point (the floor, the step top): of the planes the support lies on, it
//! gives every lever z_i − z₀ its longest. A plan whose shift stays within the
//! safety margin keeps the zero-moment point inside the support wherever the planner's
//! static check passes.

use nalgebra::{Point3, Vector2};

use super::GaitError;
use super::plan::Plan;
use super::robot::GaitRobot;

/// One point mass of the robot: mass [kg], position [m] and acceleration [m/s²] in the world.
#[derive(Debug, Clone, Copy)]
pub struct PointMass {
    pub mass: f64,
    pub pos: Point3<f64>,
    pub acc: nalgebra::Vector3<f64>,
}

/// p − c [m] (horizontal, world x and y) of point masses under gravity `g` [m/s²] along −z,
/// with the zero-moment point taken on the plane z = `z0` [m].
pub fn shift(masses: &[PointMass], g: f64, z0: f64) -> Vector2<f64> {
    let (mut num, mut den, mut m, mut c) = (Vector2::zeros(), 0.0, 0.0, Vector2::zeros());
    for pm in masses {
        let w = pm.mass * (g + pm.acc.z);
        num += w * pm.pos.xy().coords - pm.mass * (pm.pos.z - z0) * pm.acc.xy();
        den += w;
        m += pm.mass;
        c += pm.mass * pm.pos.xy().coords;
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

/// The link point masses of `plan` at time `t` [s] (positions from the plan's sample).
fn positions(robot: &GaitRobot, plan: &Plan, t: f64) -> Result<(Vec<(f64, Point3<f64>)>, &'static str), GaitError> {
    let s = plan.sample(robot, t)?;
    let iso = s.body.isometry();
    let frames = robot.frames(&s.q);
    Ok((robot.point_masses(&frames).iter().map(|&(m, p)| (m, iso * p)).collect(), s.phase))
}

/// [`shift`] sampled every `dt` [s] over `plan` under the robot's gravity, the links'
/// accelerations by central differences of their positions (h = 2 ms, the sim's step).
pub fn plan_shift(robot: &GaitRobot, plan: &Plan, dt: f64) -> Result<PlanShift, GaitError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(GaitError::NotFinite("ZMP sampling period"));
    }
    let h = 2e-3;
    let mut worst = PlanShift { max_m: 0.0, at_s: 0.0, phase: plan.segments.first().map_or("", |s| s.phase) };
    let n = (plan.duration_s / dt).ceil() as usize;
    for k in 0..=n {
        let t = (k as f64 * dt).min(plan.duration_s);
        if t < h || t > plan.duration_s - h {
            continue; // the plan starts and ends at rest
        }
        let (m, phase) = positions(robot, plan, t - h)?;
        let (c, _) = positions(robot, plan, t)?;
        let (p, _) = positions(robot, plan, t + h)?;
        let masses: Vec<PointMass> = c
            .iter()
            .zip(m.iter().zip(&p))
            .map(|(&(mass, pos), (a, b))| PointMass { mass, pos, acc: (b.1.coords - 2.0 * pos.coords + a.1.coords) / (h * h) })
            .collect();
        let d = shift(&masses, robot.gravity_m_s2, 0.0).norm();
        if d > worst.max_m {
            worst = PlanShift { max_m: d, at_s: t, phase };
        }
    }
    Ok(worst)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn a_point_mass_is_the_cart_table_closed_form() {
        // One mass at height z accelerating by a: p − c = −z a / (g + a_z) (the cart-table model).
        let pm = PointMass { mass: 3.0, pos: Point3::new(0.2, -0.1, 0.25), acc: Vector3::new(0.8, -0.3, 0.5) };
        let s = shift(&[pm], 9.81, 0.0);
        assert!((s.x - (-0.25 * 0.8 / 10.31)).abs() < 1e-12 && (s.y - (0.25 * 0.3 / 10.31)).abs() < 1e-12, "{s:?}");
        // At rest, any number of masses: no shift; a higher plane, shorter levers.
        let still = [pm, PointMass { mass: 1.0, pos: Point3::new(-0.4, 0.3, 0.1), acc: Vector3::zeros() }].map(|mut p| {
            p.acc = Vector3::zeros();
            p
        });
        assert!(shift(&still, 9.81, 0.0).norm() < 1e-15);
        assert!(shift(&[pm], 9.81, 0.1).norm() < s.norm());
    }

    #[test]
    fn two_masses_accelerating_oppositely_at_one_height_cancel() {
        // Equal and opposite horizontal inertial forces at the same height: no net moment.
        let a = PointMass { mass: 2.0, pos: Point3::new(0.0, 0.0, 0.3), acc: Vector3::new(1.0, 0.0, 0.0) };
        let b = PointMass { mass: 1.0, pos: Point3::new(0.5, 0.0, 0.3), acc: Vector3::new(-2.0, 0.0, 0.0) };
        assert!(shift(&[a, b], 9.81, 0.0).norm() < 1e-12);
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
