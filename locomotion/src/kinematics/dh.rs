//! Forward kinematics by the D-H method of the thesis (7.3.1): the frame i+1 attached to the
//! end of link i, and the homogeneous transform from frame i+1 back to frame i (eq. 7.2)
//!
//! ```text
//! iT(i+1) = | cθ  -sθ cα   sθ sα   a cθ |
//!           | sθ   cθ cα  -cθ sα   a sθ |   = Rz(θ_i) Tz(b_i) Tx(a_i) Rx(α_i)
//!           | 0     sα      cα      b   |
//!           | 0     0       0       1   |
//! ```
//!
//! with b_i, a_i in metres and θ_i, α_i in radians. The product over the four links of
//! Table 7-1 is eq. 7.7; its printed third row has a typo (s_123, c_123 where the product
//! gives s_234, c_234), corrected here in [`leg_tip_closed_form`].
//!
//! [`DhLeg`] ties the table to one leg of a [`RobotModel`]: the fixed transform body -> D-H
//! frame 1 (the abduction joint's URDF origin) and the signs between URDF joint values and D-H
//! angles (mirrored legs turn their axes to −z).

use std::f64::consts::PI;

use nalgebra::{Isometry3, Matrix4, Point3, Vector3};
use serde::Deserialize;

use super::KinematicsError;
use super::chain_fk::ChainFk;
use crate::model::{Leg, RobotModel};
use crate::params::{ParamSet, load_default};

/// The D-H table of one leg, thesis Table 7-1 (values in `params/robot.yaml`, `robot.dh`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhParams {
    /// Joint offsets b_1..b_4 along z_i [m].
    pub b: [f64; 4],
    /// Link lengths a_1..a_4 along x_(i+1) [m].
    pub a: [f64; 4],
    /// Link twists α_1..α_4 [rad].
    pub alpha: [f64; 4],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DhTable {
    b_m: Vec<f64>,
    a_m: Vec<f64>,
    alpha_rad: Vec<f64>,
}

/// Largest tip difference [m] between the table and the URDF chain that
/// [`DhLeg::check_against`] accepts: round-off of the two products (the tests find 1e-15).
pub const DH_MATCH_TOL_M: f64 = 1e-9;

/// Tolerance on the structure of the table for the closed forms (α = (π/2, 0, 0, 0),
/// a1 = b1 = 0): the file writes π/2 to 17 digits.
const STRUCTURE_TOL: f64 = 1e-12;

impl DhParams {
    /// The table from a parameter set (section `robot.dh`: arrays `b_m`, `a_m`, `alpha_rad`).
    pub fn from_params(p: &ParamSet) -> Result<Self, KinematicsError> {
        let t: DhTable = p.section("robot.dh")?;
        let four = |name: &str, v: &[f64]| -> Result<[f64; 4], KinematicsError> {
            let arr: [f64; 4] = v.try_into().map_err(|_| KinematicsError::BadDh(format!("`{name}` needs 4 values, has {}", v.len())))?;
            if let Some(x) = arr.iter().find(|x| !x.is_finite()) {
                return Err(KinematicsError::BadDh(format!("`{name}` holds {x}")));
            }
            Ok(arr)
        };
        let d = DhParams { b: four("b_m", &t.b_m)?, a: four("a_m", &t.a_m)?, alpha: four("alpha_rad", &t.alpha_rad)? };
        if d.a.iter().any(|&a| a < 0.0) {
            return Err(KinematicsError::BadDh("link lengths a_i must be >= 0".into()));
        }
        Ok(d)
    }

    /// The table of `params/robot.yaml`.
    pub fn load_default() -> Result<Self, KinematicsError> {
        Self::from_params(&load_default("robot.yaml", "/cricket")?)
    }

    /// Does the table have the structure of Table 7-1 that the closed forms (eq. 7.7, Appendix
    /// C) assume: b1 = a1 = 0, α1 = π/2, α2 = α3 = α4 = 0?
    pub fn check_cricket_structure(&self) -> Result<(), KinematicsError> {
        let ok = self.b[0].abs() < STRUCTURE_TOL
            && self.a[0].abs() < STRUCTURE_TOL
            && (self.alpha[0] - std::f64::consts::FRAC_PI_2).abs() < STRUCTURE_TOL
            && self.alpha[1..].iter().all(|a| a.abs() < STRUCTURE_TOL);
        if ok {
            Ok(())
        } else {
            Err(KinematicsError::BadDh("the closed forms need b1 = a1 = 0, alpha = (pi/2, 0, 0, 0) as in Table 7-1".into()))
        }
    }

    /// b2 + b3 + b4, the lateral offset of the tip from the abduction axis's plane [m].
    pub fn lateral_offset(&self) -> f64 {
        self.b[1] + self.b[2] + self.b[3]
    }
}

/// Eq. 7.2: the transform from frame i+1 to frame i for joint angle `theta` [rad], offset `b`
/// [m], length `a` [m], twist `alpha` [rad].
pub fn dh_transform(theta: f64, b: f64, a: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        a * ct, //
        st,
        ct * ca,
        -ct * sa,
        a * st, //
        0.0,
        sa,
        ca,
        b, //
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// 1T5 = 1T2 2T3 3T4 4T5 (eq. 7.7 as a product of eq. 7.2) for D-H angles θ1..θ4 [rad]:
/// frame 5 (the leg tip) in the shoulder frame 1.
pub fn dh_chain_fk(p: &DhParams, theta: &[f64; 4]) -> Matrix4<f64> {
    (0..4).fold(Matrix4::identity(), |t, i| t * dh_transform(theta[i], p.b[i], p.a[i], p.alpha[i]))
}

/// Eq. 7.7 / 7.8 in closed form (third row corrected to s_234, c_234) for a table with the
/// structure of Table 7-1 ([`DhParams::check_cricket_structure`]); D-H angles [rad].
pub fn leg_tip_closed_form(p: &DhParams, theta: &[f64; 4]) -> Matrix4<f64> {
    let [t1, t2, t3, t4] = *theta;
    let (s1, c1) = t1.sin_cos();
    let (s2, c2) = t2.sin_cos();
    let (s23, c23) = (t2 + t3).sin_cos();
    let (s234, c234) = (t2 + t3 + t4).sin_cos();
    let bsum = p.lateral_offset();
    let reach = p.a[1] * c2 + p.a[2] * c23 + p.a[3] * c234;
    let height = p.a[1] * s2 + p.a[2] * s23 + p.a[3] * s234;
    Matrix4::new(
        c1 * c234,
        -c1 * s234,
        s1,
        bsum * s1 + c1 * reach, //
        s1 * c234,
        -s1 * s234,
        -c1,
        -bsum * c1 + s1 * reach, //
        s234,
        c234,
        0.0,
        height, //
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// One leg of the model seen through the D-H table: the table, the fixed transform from the
/// body to D-H frame 1, and the sign of each joint (URDF joint value q_i, D-H angle
/// θ_i = sign_i q_i).
#[derive(Debug, Clone, PartialEq)]
pub struct DhLeg {
    pub leg: Leg,
    pub params: DhParams,
    /// Body (root link) -> D-H frame 1: the URDF origin of `<leg>_shoulder_abduction`.
    pub mount: Isometry3<f64>,
    /// ±1 per D-H joint: the sign of the URDF axis along z.
    pub signs: [f64; 4],
    /// URDF names of the four joints.
    pub joint_names: [String; 4],
    /// URDF limits of the four joints (joint values) [rad].
    pub limits: [(f64, f64); 4],
}

impl DhLeg {
    /// Read a leg's mount, axis signs and limits from the model. Every D-H joint must turn
    /// about ±z of its frame (the D-H convention) and have limits.
    pub fn from_model(model: &RobotModel, leg: Leg, params: DhParams) -> Result<Self, KinematicsError> {
        let joint_names = leg.dh_joint_names();
        let mut signs = [0.0; 4];
        let mut limits = [(0.0, 0.0); 4];
        for (k, name) in joint_names.iter().enumerate() {
            let j = model.joint(name)?;
            let a = j.axis.into_inner();
            if a.x.abs() > STRUCTURE_TOL || a.y.abs() > STRUCTURE_TOL {
                return Err(KinematicsError::NotDh { joint: name.clone(), why: format!("axis ({}, {}, {}) is not +-z", a.x, a.y, a.z) });
            }
            signs[k] = a.z.signum();
            limits[k] = j
                .limits()
                .ok_or_else(|| KinematicsError::NotDh { joint: name.clone(), why: "has no position limits (not revolute)".into() })?;
        }
        let mount = model.joint(&joint_names[0])?.origin;
        Ok(DhLeg { leg, params, mount, signs, joint_names, limits })
    }

    /// Whether the table describes the model's own chain for this leg: the tips of the two
    /// routes (eq. 7.2's product with the mount, and the URDF origins and axes) agree within
    /// [`DH_MATCH_TOL_M`] at nine joint vectors spread over the ranges. Code that inverts the
    /// URDF chain through the table (the gait's closed-form IK) needs that; `from_model` alone
    /// does not ask it, so a mismatch can still be shown (`cricket kinematics fk`).
    pub fn check_against(&self, model: &RobotModel) -> Result<(), KinematicsError> {
        let chain = model.leg(self.leg)?;
        let mut fk = ChainFk::new(&chain);
        let mut qc = vec![0.0; chain.dof()];
        for k in 0..=8 {
            let f = k as f64 / 8.0;
            let q: [f64; 4] = std::array::from_fn(|i| {
                let (lo, hi) = (self.limits[i].0.max(-PI), self.limits[i].1.min(PI));
                lo + (hi - lo) * ((f + 0.3 * i as f64) % 1.0)
            });
            qc[..4].copy_from_slice(&q);
            // Frame of the track joint: the tip (sprocket axis point).
            let urdf_tip = fk.compute(&chain, &Isometry3::identity(), &qc)?[4].translation.vector;
            let d = (urdf_tip - self.tip_in_body(&q)?).norm();
            if d > DH_MATCH_TOL_M {
                return Err(KinematicsError::BadDh(format!("{} tip {d:.3e} m off the URDF chain's at q = {q:?}", self.leg)));
            }
        }
        Ok(())
    }

    /// D-H angles θ1..θ4 for URDF joint values q [rad].
    pub fn dh_angles(&self, q: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| self.signs[i] * q[i])
    }

    /// URDF joint values for D-H angles [rad].
    pub fn joint_values(&self, theta: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| self.signs[i] * theta[i])
    }

    fn check(&self, q: &[f64; 4]) -> Result<(), KinematicsError> {
        for (k, v) in q.iter().enumerate() {
            if !v.is_finite() {
                return Err(KinematicsError::NotFinite { joint: self.joint_names[k].clone(), value: *v });
            }
        }
        Ok(())
    }

    /// Leg tip (D-H frame 5 origin) in D-H frame 1 for joint values q [rad] -> [m], by the
    /// product of eq. 7.2.
    pub fn tip_in_shoulder(&self, q: &[f64; 4]) -> Result<Vector3<f64>, KinematicsError> {
        self.check(q)?;
        let t = dh_chain_fk(&self.params, &self.dh_angles(q));
        Ok(Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]))
    }

    /// Leg tip in the body frame for joint values q [rad] -> [m].
    pub fn tip_in_body(&self, q: &[f64; 4]) -> Result<Vector3<f64>, KinematicsError> {
        Ok((self.mount * Point3::from(self.tip_in_shoulder(q)?)).coords)
    }

    /// Full pose of frame 5 in the body frame (eq. 7.7 with the mount) for joint values q.
    pub fn tip_pose_in_body(&self, q: &[f64; 4]) -> Result<Matrix4<f64>, KinematicsError> {
        self.check(q)?;
        Ok(self.mount.to_homogeneous() * dh_chain_fk(&self.params, &self.dh_angles(q)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::chain_fk::ChainFk;
    use crate::model::{LegJoint, default_urdf_path};
    use nalgebra::{Rotation3, Translation3};
    use rand::{Rng, SeedableRng, rngs::StdRng};

    fn model() -> RobotModel {
        RobotModel::from_urdf_file(&default_urdf_path()).unwrap()
    }

    #[test]
    fn eq_7_2_is_rz_tz_tx_rx() {
        // Independent construction from elementary transforms.
        let mut rng = StdRng::seed_from_u64(1);
        for _ in 0..50 {
            let (t, b, a, al) =
                (rng.random_range(-4.0..4.0), rng.random_range(-1.0..1.0), rng.random_range(0.0..1.0), rng.random_range(-4.0..4.0));
            let m = Rotation3::from_axis_angle(&Vector3::z_axis(), t).to_homogeneous()
                * Translation3::new(0.0, 0.0, b).to_homogeneous()
                * Translation3::new(a, 0.0, 0.0).to_homogeneous()
                * Rotation3::from_axis_angle(&Vector3::x_axis(), al).to_homogeneous();
            assert!((dh_transform(t, b, a, al) - m).norm() < 1e-14);
        }
    }

    #[test]
    fn eq_7_7_closed_form_equals_the_product_and_the_printed_row_3_is_a_typo() {
        let p = DhParams::load_default().unwrap();
        p.check_cricket_structure().unwrap();
        let mut rng = StdRng::seed_from_u64(2);
        let mut typo_differs = false;
        for _ in 0..200 {
            let th: [f64; 4] = std::array::from_fn(|_| rng.random_range(-PI..PI));
            let prod = dh_chain_fk(&p, &th);
            assert!((prod - leg_tip_closed_form(&p, &th)).norm() < 1e-14);
            // Printed eq. 7.7 row 3: (s_123, c_123, 0).
            let printed = (th[0] + th[1] + th[2]).sin();
            typo_differs |= (printed - prod[(2, 0)]).abs() > 1e-3;
        }
        assert!(typo_differs);
    }
    use std::f64::consts::PI;

    fn random_q(rng: &mut StdRng, leg: &DhLeg) -> [f64; 4] {
        std::array::from_fn(|k| rng.random_range(leg.limits[k].0..=leg.limits[k].1))
    }

    /// The two routes to the tip: D-H (Table 7-1 of params/robot.yaml, eq. 7.2 product) and
    /// the URDF chain's origins and axes, with the URDF's own mount as the body -> frame 1 link.
    #[test]
    fn dh_and_urdf_chain_agree_to_1e_9_on_every_leg() {
        let m = model();
        let p = DhParams::load_default().unwrap();
        let mut rng = StdRng::seed_from_u64(3);
        let mut worst: f64 = 0.0;
        for leg in Leg::ALL {
            let dh = DhLeg::from_model(&m, leg, p).unwrap();
            let chain = m.leg(leg).unwrap();
            let mut fk = ChainFk::new(&chain);
            for _ in 0..500 {
                let q = random_q(&mut rng, &dh);
                let track = rng.random_range(-10.0..10.0);
                let qc = [q[0], q[1], q[2], q[3], track];
                let poses = fk.compute(&chain, &nalgebra::Isometry3::identity(), &qc).unwrap();
                let urdf_tip = poses[4].translation.vector;
                let dh_tip = dh.tip_in_body(&q).unwrap();
                worst = worst.max((urdf_tip - dh_tip).norm());
                // Frame 5 orientation up to the track's spin about z5: the z axes agree, and x
                // of the distal link (frame 4 turned by θ4) equals x5 of the D-H product.
                let t = dh.tip_pose_in_body(&q).unwrap();
                let x5 = Vector3::new(t[(0, 0)], t[(1, 0)], t[(2, 0)]);
                let z5 = Vector3::new(t[(0, 2)], t[(1, 2)], t[(2, 2)]);
                assert!((poses[3].rotation * Vector3::x() - x5).norm() < 1e-12);
                assert!((poses[3].rotation * Vector3::z() - z5).norm() < 1e-12);
            }
        }
        assert!(worst < 1e-9, "worst tip difference {worst} m");
    }

    /// The comparison above can fail: a URDF whose FL knee sits 1 mm off Table 7-1 is caught.
    #[test]
    fn a_urdf_off_the_dh_table_is_caught() {
        let text = std::fs::read_to_string(default_urdf_path()).unwrap();
        let i = text.find("<joint name=\"FL_knee\"").unwrap();
        let j = i + text[i..].find("<origin xyz=\"0.133 0 0.102\"").unwrap();
        let shifted = format!("{}<origin xyz=\"0.134 0 0.102\"{}", &text[..j], &text[j + "<origin xyz=\"0.133 0 0.102\"".len()..]);
        let m = RobotModel::from_urdf_str(&shifted).unwrap();
        let dh = DhLeg::from_model(&m, Leg::FL, DhParams::load_default().unwrap()).unwrap();
        let chain = m.leg(Leg::FL).unwrap();
        let mut fk = ChainFk::new(&chain);
        let q = [0.1, -0.5, 0.6, -1.2];
        let urdf_tip = fk.compute(&chain, &nalgebra::Isometry3::identity(), &[q[0], q[1], q[2], q[3], 0.0]).unwrap()[4].translation.vector;
        let d = (urdf_tip - dh.tip_in_body(&q).unwrap()).norm();
        assert!((d - 1e-3).abs() < 1e-9, "{d}");
        let e = dh.check_against(&m).unwrap_err().to_string();
        assert!(e.contains("FL") && e.contains("off the URDF chain"), "{e}");
        DhLeg::from_model(&model(), Leg::FL, DhParams::load_default().unwrap()).unwrap().check_against(&model()).unwrap();
    }

    #[test]
    fn robot_yaml_agrees_with_the_urdf() {
        let m = model();
        let robot = load_default("robot.yaml", "/cricket").unwrap();
        // Home pose = URDF range centres, the same on every leg.
        let home = match robot.get("robot.home_pose_rad") {
            Some(crate::params::ParamValue::DoubleArray(v)) => v.clone(),
            other => panic!("robot.home_pose_rad: {other:?}"),
        };
        for leg in Leg::ALL {
            for (k, j) in LegJoint::DH.iter().enumerate() {
                let joint = m.joint(&leg.joint_name(*j)).unwrap();
                assert!((joint.range_centre() - home[k]).abs() < 1e-15, "{leg} {j:?}");
            }
        }
        // h_t = the height of the track's collision stadium on every distal link.
        let h_t = robot.double("robot.track_height_m").unwrap();
        let urdf = urdf_rs::read_file(default_urdf_path()).unwrap();
        for leg in Leg::ALL {
            let l = urdf.links.iter().find(|l| l.name == leg.link_name("distal")).unwrap();
            assert_eq!(l.collision.len(), 3);
            for c in &l.collision {
                match &c.geometry {
                    urdf_rs::Geometry::Box { size } => {
                        assert!((size.0[1] - h_t).abs() < 1e-15);
                        assert!((size.0[0] - DhParams::load_default().unwrap().a[3]).abs() < 1e-15);
                    }
                    urdf_rs::Geometry::Cylinder { radius, .. } => assert!((radius - h_t / 2.0).abs() < 1e-15),
                    g => panic!("{g:?}"),
                }
            }
        }
    }

    /// The URDF's effort and velocity limits are the motors' (n K_t I_max, U_max / (n K_emf)),
    /// and the leg motor holds a stretched leg horizontally with margin.
    #[test]
    fn urdf_limits_come_from_the_motors_and_hold_a_stretched_leg() {
        let m = model();
        let motors = load_default("motors.yaml", "/cricket").unwrap();
        let leg_m: crate::motor::MotorParams = motors.section("motor.leg").unwrap();
        let track_m: crate::motor::MotorParams = motors.section("motor.track").unwrap();
        for leg in Leg::ALL {
            for j in LegJoint::ALL {
                let joint = m.joint(&leg.joint_name(j)).unwrap();
                let mp = if j == LegJoint::Track { &track_m } else { &leg_m };
                assert!((joint.effort_limit - mp.torque_limit()).abs() < 1e-9, "{}", joint.name);
                let v = mp.voltage_limit_v / mp.joint_back_emf_constant();
                assert!((joint.velocity_limit - v).abs() < 1e-9, "{}", joint.name);
            }
        }
        // Stretched leg held horizontally by the flexion joint: q = 0 gives thigh, shank and
        // track in one line along x2 (D-H frame 2), i.e. straight down; the gravity torque of
        // the leg held horizontally is g * sum(m_i * distance of CoM_i from the flexion axis
        // along the leg), computed from the model's link inertials in that pose.
        let chain = m.leg(Leg::FL).unwrap();
        let mut fk = ChainFk::new(&chain);
        let poses = fk.compute(&chain, &nalgebra::Isometry3::identity(), &[0.0; 5]).unwrap().to_vec();
        let axis_point = poses[1].translation.vector;
        let along = poses[1].rotation * Vector3::x();
        let moment: f64 = chain.links[1..]
            .iter()
            .zip(&poses[1..])
            .map(|(l, p)| l.mass * (p * nalgebra::Point3::from(l.com) - nalgebra::Point3::from(axis_point)).dot(&along))
            .sum();
        let torque = 9.81 * moment;
        assert!((torque - 8.13).abs() < 0.005, "stretched-leg gravity torque {torque} N m (params/motors.yaml says 8.13)");
        assert!(leg_m.torque_limit() > 1.5 * torque, "{} vs {}", leg_m.torque_limit(), torque);
    }

    #[test]
    fn bad_tables_and_axes_are_errors() {
        let p = crate::params::ParamSet::from_yaml_str(
            "/**: {ros__parameters: {robot: {dh: {b_m: [0, 1], a_m: [0, 0, 0, 0], alpha_rad: [0, 0, 0, 0]}}}}",
            "t",
            "/n",
        )
        .unwrap();
        assert!(DhParams::from_params(&p).unwrap_err().to_string().contains("needs 4 values"));
        let mut bad = DhParams::load_default().unwrap();
        bad.alpha[0] = 0.0;
        assert!(bad.check_cricket_structure().is_err());
        // A leg whose abduction axis is not along z is not a D-H leg.
        let text = std::fs::read_to_string(default_urdf_path()).unwrap();
        let i = text.find("<joint name=\"FL_shoulder_abduction\"").unwrap();
        let j = i + text[i..].find("<axis xyz=\"0 0 1\"/>").unwrap();
        let broken = format!("{}<axis xyz=\"0 1 0\"/>{}", &text[..j], &text[j + "<axis xyz=\"0 0 1\"/>".len()..]);
        let m = RobotModel::from_urdf_str(&broken).unwrap();
        let e = DhLeg::from_model(&m, Leg::FL, DhParams::load_default().unwrap()).unwrap_err().to_string();
        assert!(e.contains("FL_shoulder_abduction") && e.contains("not +-z"), "{e}");
        let dh = DhLeg::from_model(&model(), Leg::FL, DhParams::load_default().unwrap()).unwrap();
        assert!(dh.tip_in_body(&[0.0, f64::NAN, 0.0, 0.0]).unwrap_err().to_string().contains("FL_shoulder_flexion"));
    }
}
