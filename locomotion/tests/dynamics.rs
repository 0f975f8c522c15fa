//! DeNOC dynamics checked against independent references: its own inverse (FD∘ID), the
//! GIM by unit accelerations, Cholesky solves, closed forms (2-link arm, pendulum), the
//! Jacobian transpose, Christoffel symbols of the GIM, and energy conservation.
mod common;

use common::*;
use locomotion::chains::planar_arm::PlanarArm;
use locomotion::chains::walking_leg::WalkingLegParams;
use locomotion::dynamics::{DynamicsError, DynamicsWorkspace, TipWrench, convective, forward_dynamics, inverse_dynamics, mass_matrix};
use locomotion::model::SerialChain;
use nalgebra::{DMatrix, DVector, Vector2, Vector3};
use rand::Rng;

const G: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// Chains every general check runs on: random ones of several lengths and the walking leg.
fn chains() -> Vec<SerialChain> {
    let mut r = rng(7);
    let mut v: Vec<SerialChain> = [1, 2, 3, 4, 5, 8, 16].iter().map(|&n| random_chain(&mut r, n)).collect();
    v.push(WalkingLegParams::load_default().unwrap().chain());
    v
}

fn random_tip(r: &mut rand::rngs::StdRng) -> TipWrench {
    TipWrench {
        force: Vector3::from_column_slice(&random_vec(r, 3, 20.0)),
        moment: Vector3::from_column_slice(&random_vec(r, 3, 2.0)),
        point: Vector3::from_column_slice(&random_vec(r, 3, 0.2)),
    }
}

#[test]
fn forward_dynamics_inverts_inverse_dynamics() {
    let mut r = rng(11);
    for chain in chains() {
        let n = chain.dof();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        for k in 0..20 {
            let q = random_vec(&mut r, n, 3.0);
            let qd = random_vec(&mut r, n, 3.0);
            let qdd = random_vec(&mut r, n, 10.0);
            let tip = (k % 2 == 0).then(|| random_tip(&mut r));
            let tau = inverse_dynamics(&chain, &mut ws, &q, &qd, &qdd, G, tip.as_ref()).unwrap().clone();
            let back = forward_dynamics(&chain, &mut ws, &q, &qd, tau.as_slice(), G, tip.as_ref()).unwrap();
            let err = max_abs_diff(back.as_slice(), &qdd);
            assert!(err < 1e-9, "n = {n}: FD(ID(qdd)) differs from qdd by {err:e}");
        }
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_and_matches_unit_accelerations() {
    let mut r = rng(12);
    for chain in chains() {
        let n = chain.dof();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        for _ in 0..10 {
            let q = random_vec(&mut r, n, 3.0);
            let m = mass_matrix(&chain, &mut ws, &q).unwrap().clone();
            let scale = m.amax();
            assert!((&m - m.transpose()).amax() <= 1e-14 * scale, "GIM not symmetric");
            let ev = m.clone().symmetric_eigen().eigenvalues;
            assert!(ev.min() > 0.0, "GIM not positive definite: eigenvalues {ev}");
            assert!(m.clone().cholesky().is_some());
            // Second method: column j of I is ID with θ̇ = 0, θ̈ = e_j and no gravity.
            let zero = vec![0.0; n];
            for j in 0..n {
                let mut e = zero.clone();
                e[j] = 1.0;
                let col = inverse_dynamics(&chain, &mut ws, &q, &zero, &e, Vector3::zeros(), None).unwrap();
                let err = max_abs_diff(col.as_slice(), m.column(j).as_slice());
                assert!(err < 1e-12 * scale.max(1.0), "GIM column {j} differs from ID by {err:e}");
            }
        }
    }
}

#[test]
fn gim_times_qdd_plus_convective_is_torque() {
    let mut r = rng(13);
    for chain in chains() {
        let n = chain.dof();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        for _ in 0..10 {
            let q = random_vec(&mut r, n, 3.0);
            let qd = random_vec(&mut r, n, 3.0);
            let qdd = random_vec(&mut r, n, 10.0);
            let tau = inverse_dynamics(&chain, &mut ws, &q, &qd, &qdd, G, None).unwrap().clone();
            let m = mass_matrix(&chain, &mut ws, &q).unwrap().clone();
            let h = convective(&chain, &mut ws, &q, &qd, G).unwrap().clone();
            let lhs = &m * dvec(&qdd) + &h;
            let err = (lhs - &tau).amax();
            assert!(err < 1e-10 * tau.amax().max(1.0), "I qdd + h - tau = {err:e}");
            // FD against a second method: Cholesky solve of I qdd = tau - h.
            let qdd_chol = m.cholesky().unwrap().solve(&(&tau - &h));
            let fd = forward_dynamics(&chain, &mut ws, &q, &qd, tau.as_slice(), G, None).unwrap();
            assert!((fd - qdd_chol).amax() < 1e-8);
        }
    }
}

#[test]
fn convective_terms_match_christoffel_symbols_of_the_gim() {
    // h_i = Σ_jk (∂I_ij/∂q_k − ½ ∂I_jk/∂q_i) q̇_j q̇_k, derivatives by central differences.
    let mut r = rng(14);
    for chain in chains().into_iter().filter(|c| c.dof() <= 8) {
        let n = chain.dof();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        let q = random_vec(&mut r, n, 3.0);
        let qd = random_vec(&mut r, n, 3.0);
        let step = 1e-5;
        let mut dm: Vec<DMatrix<f64>> = Vec::new();
        for k in 0..n {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[k] += step;
            qm[k] -= step;
            let mp = mass_matrix(&chain, &mut ws, &qp).unwrap().clone();
            let mm = mass_matrix(&chain, &mut ws, &qm).unwrap().clone();
            dm.push((mp - mm) / (2.0 * step));
        }
        let mut expect = DVector::zeros(n);
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    expect[i] += (dm[k][(i, j)] - 0.5 * dm[i][(j, k)]) * qd[j] * qd[k];
                }
            }
        }
        let h = convective(&chain, &mut ws, &q, &qd, Vector3::zeros()).unwrap();
        let err = (h - &expect).amax();
        assert!(err < 1e-7 * expect.amax().max(1.0), "n = {n}: h differs from Christoffel terms by {err:e}");
    }
}

#[test]
fn planar_two_link_arm_matches_closed_form() {
    let mut r = rng(15);
    for _ in 0..20 {
        let l1 = r.random_range(0.2..1.0);
        let arm = PlanarArm {
            l1,
            lc1: r.random_range(0.05..l1),
            lc2: r.random_range(0.05..0.8),
            m1: r.random_range(0.5..5.0),
            m2: r.random_range(0.5..5.0),
            i1: r.random_range(0.01..0.5),
            i2: r.random_range(0.01..0.5),
        };
        let chain = arm.chain();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        let q = Vector2::new(r.random_range(-3.0..3.0), r.random_range(-3.0..3.0));
        let qd = Vector2::new(r.random_range(-3.0..3.0), r.random_range(-3.0..3.0));
        let g = 9.81;
        let gravity = Vector3::new(0.0, -g, 0.0);
        let m = mass_matrix(&chain, &mut ws, q.as_slice()).unwrap().clone();
        let m_ref = arm.mass_matrix(&q);
        assert!((m.fixed_view::<2, 2>(0, 0) - m_ref).amax() < 1e-12, "M {m} vs {m_ref}");
        let c = convective(&chain, &mut ws, q.as_slice(), qd.as_slice(), Vector3::zeros()).unwrap().clone();
        assert!((c.fixed_rows::<2>(0) - arm.coriolis(&q, &qd)).amax() < 1e-12);
        let zero = [0.0; 2];
        let gt = convective(&chain, &mut ws, q.as_slice(), &zero, gravity).unwrap().clone();
        assert!((gt.fixed_rows::<2>(0) - arm.gravity(&q, g)).amax() < 1e-12);
        let qdd = Vector2::new(r.random_range(-5.0..5.0), r.random_range(-5.0..5.0));
        let tau = inverse_dynamics(&chain, &mut ws, q.as_slice(), qd.as_slice(), qdd.as_slice(), gravity, None).unwrap();
        let tau_ref = m_ref * qdd + arm.coriolis(&q, &qd) + arm.gravity(&q, g);
        assert!((tau.fixed_rows::<2>(0) - tau_ref).amax() < 1e-11);
    }
}

#[test]
fn single_pendulum_needs_m_g_l_sin_q() {
    // A point-like bob of mass m at distance l below a joint about +y:
    // τ = m g l sin q + (m l² + I) q̈.
    let arm = PlanarArm { l1: 0.0, lc1: 0.0, lc2: 0.0, m1: 1.0, m2: 0.0, i1: 0.0, i2: 0.0 };
    let mut chain = arm.chain();
    chain.links.truncate(1);
    let (m, l, i_bob) = (2.5, 0.7, 1e-3);
    let link = &mut chain.links[0];
    link.axis = nalgebra::Unit::new_normalize(Vector3::y());
    link.mass = m;
    link.com = Vector3::new(0.0, 0.0, -l);
    link.inertia = nalgebra::Matrix3::from_diagonal_element(i_bob);
    let mut ws = DynamicsWorkspace::new(&chain).unwrap();
    let mut r = rng(16);
    for _ in 0..20 {
        let q = r.random_range(-3.0..3.0);
        let qdd = r.random_range(-5.0..5.0);
        let qd = r.random_range(-5.0..5.0);
        let tau = inverse_dynamics(&chain, &mut ws, &[q], &[qd], &[qdd], G, None).unwrap()[0];
        let expect = m * 9.81 * l * f64::sin(q) + (m * l * l + i_bob) * qdd;
        assert!((tau - expect).abs() < 1e-12, "tau {tau} vs {expect}");
    }
}

#[test]
fn tip_wrench_maps_through_the_jacobian_transpose() {
    let mut r = rng(17);
    for chain in chains() {
        let n = chain.dof();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        for _ in 0..5 {
            let q = random_vec(&mut r, n, 3.0);
            let qd = random_vec(&mut r, n, 3.0);
            let qdd = random_vec(&mut r, n, 10.0);
            let tip = random_tip(&mut r);
            let with = inverse_dynamics(&chain, &mut ws, &q, &qd, &qdd, G, Some(&tip)).unwrap().clone();
            let without = inverse_dynamics(&chain, &mut ws, &q, &qd, &qdd, G, None).unwrap().clone();
            let (jv, jw) = tip_jacobian(&chain, &q, &tip.point);
            // The environment pushes the link, so the joints need J^T F less.
            let expect = -(jv.transpose() * dvec(tip.force.as_slice()) + jw.transpose() * dvec(tip.moment.as_slice()));
            let err = ((with - without) - &expect).amax();
            assert!(err < 1e-7 * expect.amax().max(1.0), "n = {n}: J^T F mismatch {err:e}");
        }
    }
}

/// One RK4 step of free motion (τ = 0) under gravity.
fn rk4(chain: &SerialChain, ws: &mut DynamicsWorkspace, q: &mut [f64], qd: &mut [f64], dt: f64) {
    let n = q.len();
    let zero = vec![0.0; n];
    let f = |ws: &mut DynamicsWorkspace, q: &[f64], qd: &[f64]| -> (Vec<f64>, Vec<f64>) {
        let a = forward_dynamics(chain, ws, q, qd, &zero, G, None).unwrap();
        (qd.to_vec(), a.as_slice().to_vec())
    };
    let add = |x: &[f64], d: &[f64], s: f64| -> Vec<f64> { x.iter().zip(d).map(|(a, b)| a + s * b).collect() };
    let (k1q, k1v) = f(ws, q, qd);
    let (k2q, k2v) = f(ws, &add(q, &k1q, dt / 2.0), &add(qd, &k1v, dt / 2.0));
    let (k3q, k3v) = f(ws, &add(q, &k2q, dt / 2.0), &add(qd, &k2v, dt / 2.0));
    let (k4q, k4v) = f(ws, &add(q, &k3q, dt), &add(qd, &k3v, dt));
    for i in 0..n {
        q[i] += dt / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
        qd[i] += dt / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
    }
}

#[test]
fn free_motion_conserves_energy() {
    // RK4 with dt = 0.2 ms over 1 s; energy from independent kinematics (link_velocities).
    // Measured drift here: 1e-13 to 4e-11 of the scale; RK4 truncation error at this step.
    // The tolerance is relative to the energy scale Σ m g |reach| + initial kinetic energy.
    let mut r = rng(18);
    let mut cases: Vec<SerialChain> = [2, 3, 5].iter().map(|&n| random_chain(&mut r, n)).collect();
    cases.push(WalkingLegParams::load_default().unwrap().chain());
    for chain in cases {
        let n = chain.dof();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        let mut q = random_vec(&mut r, n, 3.0);
        let mut qd = random_vec(&mut r, n, 2.0);
        let e0 = energy(&chain, &q, &qd, &G);
        let reach: f64 = chain.links.iter().map(|l| l.origin.translation.vector.norm() + l.com.norm()).sum();
        let total_mass: f64 = chain.links.iter().map(|l| l.mass).sum();
        let scale = total_mass * 9.81 * reach + (e0 + total_mass * 9.81 * reach).abs();
        let dt = 2e-4;
        let mut worst: f64 = 0.0;
        for _ in 0..5000 {
            rk4(&chain, &mut ws, &mut q, &mut qd, dt);
            worst = worst.max((energy(&chain, &q, &qd, &G) - e0).abs());
        }
        eprintln!("n = {n}: energy drift {worst:.3e} J, scale {scale:.3e} J");
        assert!(worst < 1e-9 * scale, "n = {n}: energy drifted by {worst:e} J of scale {scale:e} J");
    }
}

#[test]
fn bad_input_is_an_error_not_nan() {
    let mut r = rng(19);
    let chain = random_chain(&mut r, 3);
    let mut ws = DynamicsWorkspace::new(&chain).unwrap();
    let ok = [0.1, 0.2, 0.3];
    let e = inverse_dynamics(&chain, &mut ws, &ok[..2], &ok, &ok, G, None).unwrap_err();
    assert!(matches!(e, DynamicsError::Length { name: "q", got: 2, expected: 3 }), "{e}");
    let e = forward_dynamics(&chain, &mut ws, &ok, &[0.0, f64::NAN, 0.0], &ok, G, None).unwrap_err();
    assert!(matches!(e, DynamicsError::NotFinite { name: "qd", .. }), "{e}");
    assert!(e.to_string().contains("j1"), "{e}");
    let e = mass_matrix(&chain, &mut ws, &[f64::INFINITY, 0.0, 0.0]).unwrap_err();
    assert!(matches!(e, DynamicsError::NotFinite { name: "q", .. }));
    let e = convective(&chain, &mut ws, &ok, &ok, Vector3::new(0.0, f64::NAN, 0.0)).unwrap_err();
    assert!(matches!(e, DynamicsError::NotFiniteVector { name: "gravity" }));
    let other = random_chain(&mut r, 4);
    assert!(matches!(mass_matrix(&other, &mut ws, &[0.0; 4]), Err(DynamicsError::Workspace { .. })));

    // A last link with no mass and no inertia: FD is singular, and says which joint.
    let mut massless = chain.clone();
    massless.links[2].mass = 0.0;
    massless.links[2].inertia = nalgebra::Matrix3::zeros();
    let mut ws2 = DynamicsWorkspace::new(&massless).unwrap();
    let e = forward_dynamics(&massless, &mut ws2, &ok, &ok, &ok, G, None).unwrap_err();
    assert!(matches!(&e, DynamicsError::Singular { joint, .. } if joint == "j2"), "{e}");

    // Physically impossible inertia tensors are refused up front.
    let mut bad = chain.clone();
    bad.links[1].inertia = nalgebra::Matrix3::from_diagonal(&Vector3::new(1.0, 0.1, 0.1));
    assert!(matches!(DynamicsWorkspace::new(&bad), Err(DynamicsError::BadLink { .. })));
    bad.links[1].inertia = nalgebra::Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, 1.0));
    assert!(DynamicsWorkspace::new(&bad).is_err());
    bad.links[1].inertia[(0, 1)] = 0.5;
    assert!(DynamicsWorkspace::new(&bad).is_err());
    bad.links[1].inertia = nalgebra::Matrix3::identity();
    bad.links[1].mass = -1.0;
    assert!(DynamicsWorkspace::new(&bad).is_err());
    assert!(matches!(DynamicsWorkspace::new(&SerialChain { base_link: "b".into(), links: vec![] }), Err(DynamicsError::EmptyChain)));
}

#[test]
fn gravity_torques_are_the_static_moments_of_the_links_below() {
    // At rest, τ_j = −e_j · Σ_{k ≥ j} (C_k − O_j) × m_k g, from independent link poses.
    let mut r = rng(20);
    let mut cases = chains();
    cases.extend(cricket_legs());
    for chain in cases {
        let n = chain.dof();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        let q = random_vec(&mut r, n, 3.0);
        let zero = vec![0.0; n];
        let tau = inverse_dynamics(&chain, &mut ws, &q, &zero, &zero, G, None).unwrap().clone();
        let poses = link_poses(&chain, &q);
        for j in 0..n {
            let e = poses[j].rotation * chain.links[j].axis.into_inner();
            let o = poses[j].translation.vector;
            let moment: Vector3<f64> = (j..n)
                .map(|k| {
                    let c = (poses[k] * nalgebra::Point3::from(chain.links[k].com)).coords;
                    (c - o).cross(&(G * chain.links[k].mass))
                })
                .sum();
            let expect = -e.dot(&moment);
            assert!((tau[j] - expect).abs() < 1e-11 * (1.0 + expect.abs()), "joint {j}: {} vs {expect}", tau[j]);
        }
    }
}

/// The Cricket's legs from urdf/cricket.urdf: 5-joint chains and the 4-joint walking legs.
fn cricket_legs() -> Vec<SerialChain> {
    use locomotion::model::{Leg, RobotModel, default_urdf_path};
    let model = RobotModel::from_urdf_file(&default_urdf_path()).unwrap();
    let mut v = model.leg_chains().unwrap();
    v.extend(Leg::ALL.iter().map(|&l| model.leg_locked_track(l).unwrap()));
    v
}

#[test]
fn cricket_legs_pass_the_chain_checks() {
    let mut r = rng(21);
    for chain in cricket_legs() {
        let n = chain.dof();
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        for _ in 0..20 {
            let q = random_vec(&mut r, n, 3.0);
            let qd = random_vec(&mut r, n, 3.0);
            let qdd = random_vec(&mut r, n, 10.0);
            let tip = random_tip(&mut r);
            let tau = inverse_dynamics(&chain, &mut ws, &q, &qd, &qdd, G, Some(&tip)).unwrap().clone();
            let back = forward_dynamics(&chain, &mut ws, &q, &qd, tau.as_slice(), G, Some(&tip)).unwrap();
            assert!(max_abs_diff(back.as_slice(), &qdd) < 1e-9);
            let m = mass_matrix(&chain, &mut ws, &q).unwrap().clone();
            assert!(m.clone().cholesky().is_some());
            let h = convective(&chain, &mut ws, &q, &qd, G).unwrap().clone();
            let without = inverse_dynamics(&chain, &mut ws, &q, &qd, &qdd, G, None).unwrap().clone();
            assert!((&m * dvec(&qdd) + &h - &without).amax() < 1e-10 * without.amax().max(1.0));
            let (jv, jw) = tip_jacobian(&chain, &q, &tip.point);
            let expect = -(jv.transpose() * dvec(tip.force.as_slice()) + jw.transpose() * dvec(tip.moment.as_slice()));
            assert!(((&tau - &without) - &expect).amax() < 1e-7 * expect.amax().max(1.0));
        }
    }
}

#[test]
fn whole_cricket_tree_is_its_legs() {
    use locomotion::dynamics::TreeDynamics;
    use locomotion::model::{RobotModel, default_urdf_path};
    let model = RobotModel::from_urdf_file(&default_urdf_path()).unwrap();
    let mut tree = TreeDynamics::new(&model).unwrap();
    let names: Vec<String> = model.movable_joints().iter().map(|j| j.name.clone()).collect();
    assert_eq!(tree.joint_names(), &names[..], "every movable joint, URDF order");
    assert_eq!(tree.chains().count(), 4);
    let n = names.len();
    let mut r = rng(22);
    let q = random_vec(&mut r, n, 3.0);
    let qd = random_vec(&mut r, n, 3.0);
    let qdd = random_vec(&mut r, n, 10.0);
    let tau = tree.inverse(&q, &qd, &qdd, G).unwrap().clone();
    let back = tree.forward(&q, &qd, tau.as_slice(), G).unwrap().clone();
    assert!(max_abs_diff(back.as_slice(), &qdd) < 1e-9);
    let m = tree.mass_matrix(&q).unwrap().clone();
    assert!(m.clone().cholesky().is_some());
    // Block diagonal: joints of different legs do not couple.
    for a in 0..n {
        for b in 0..n {
            if names[a][..2] != names[b][..2] {
                assert_eq!(m[(a, b)], 0.0);
            }
        }
    }
    // The leg's own chain gives the same numbers as the tree.
    let leg = model.leg(locomotion::model::Leg::FL).unwrap();
    let idx: Vec<usize> = leg.joint_names().map(|j| model.movable_position(j).unwrap()).collect();
    let mut ws = DynamicsWorkspace::new(&leg).unwrap();
    let pick = |v: &[f64]| idx.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let t_leg = inverse_dynamics(&leg, &mut ws, &pick(&q), &pick(&qd), &pick(&qdd), G, None).unwrap();
    assert_eq!(t_leg.as_slice(), &pick(tau.as_slice())[..]);
    assert!(matches!(tree.inverse(&q[1..], &qd, &qdd, G), Err(DynamicsError::Length { .. })));
}

#[test]
fn a_tree_branching_below_a_movable_joint_is_refused() {
    use locomotion::dynamics::TreeDynamics;
    use locomotion::model::RobotModel;
    let inertial = r#"<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;
    let urdf = format!(
        r#"<robot name="y"><link name="base">{inertial}</link><link name="a">{inertial}</link>
        <link name="b">{inertial}</link><link name="c">{inertial}</link>
        <joint name="ja" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
        <joint name="jb" type="continuous"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
        <joint name="jc" type="continuous"><parent link="a"/><child link="c"/><origin xyz="0 1 0"/><axis xyz="0 0 1"/></joint>
        </robot>"#
    );
    let model = RobotModel::from_urdf_str(&urdf).unwrap();
    let e = TreeDynamics::new(&model).err().expect("branching tree accepted");
    assert!(matches!(&e, DynamicsError::Branch { joint, .. } if joint == "ja"), "{e}");
}
