//! Quintic trajectories (eq. 5.41-5.52): boundary conditions, the thesis's linear system,
//! derivatives, the rest-to-rest closed form, and input validation.
mod common;

use common::rng;
use locomotion::trajectory::{JointState, Quintic, TrajectoryError};
use nalgebra::Vector6;
use rand::Rng;

fn random_state(r: &mut rand::rngs::StdRng) -> JointState {
    JointState { pos: r.random_range(-3.0..3.0), vel: r.random_range(-2.0..2.0), acc: r.random_range(-5.0..5.0) }
}

#[test]
fn boundary_conditions_are_hit_exactly() {
    let mut r = rng(21);
    for _ in 0..200 {
        let (s, e) = (random_state(&mut r), random_state(&mut r));
        let tf = r.random_range(0.05..10.0);
        let traj = Quintic::new(s, e, tf).unwrap();
        let a = traj.at(0.0).unwrap();
        assert_eq!(a, s, "the start state is a0, a1, 2 a2 exactly");
        let b = traj.at(tf).unwrap();
        let scale = 1.0 + e.pos.abs() + s.pos.abs();
        assert!((b.pos - e.pos).abs() < 1e-12 * scale, "{b:?} vs {e:?}");
        assert!((b.vel - e.vel).abs() < 1e-11 * scale / tf.min(1.0), "{b:?} vs {e:?}");
        assert!((b.acc - e.acc).abs() < 1e-10 * scale / tf.min(1.0).powi(2), "{b:?} vs {e:?}");
    }
}

#[test]
fn coefficients_solve_the_thesis_linear_system() {
    // Solve A x = b of eq. 5.52 by LU, independently of the closed form.
    let mut r = rng(22);
    for _ in 0..100 {
        let (s, e) = (random_state(&mut r), random_state(&mut r));
        let tf = r.random_range(0.2..5.0);
        let traj = Quintic::new(s, e, tf).unwrap();
        let b = Vector6::new(s.pos, e.pos, s.vel, e.vel, s.acc, e.acc);
        let x = Quintic::boundary_matrix(tf).lu().solve(&b).unwrap();
        for k in 0..6 {
            let c = traj.coefficients[k];
            assert!((c - x[k]).abs() < 1e-9 * (1.0 + x[k].abs()), "a{k}: {c} vs {}", x[k]);
        }
    }
}

#[test]
fn rate_and_acceleration_are_the_derivatives_of_position() {
    let mut r = rng(23);
    let traj = Quintic::new(random_state(&mut r), random_state(&mut r), 2.0).unwrap();
    let h = 1e-5;
    for k in 1..20 {
        let t = k as f64 * 0.1;
        let (m, c, p) = (traj.at(t - h).unwrap(), traj.at(t).unwrap(), traj.at(t + h).unwrap());
        assert!(((p.pos - m.pos) / (2.0 * h) - c.vel).abs() < 1e-7);
        assert!(((p.vel - m.vel) / (2.0 * h) - c.acc).abs() < 1e-7);
    }
}

#[test]
fn rest_to_rest_is_the_minimum_jerk_polynomial() {
    // θ = θ0 + Δ (10 s³ − 15 s⁴ + 6 s⁵), s = t / t_f.
    let traj = Quintic::new(JointState::at_rest(0.3), JointState::at_rest(-1.2), 1.5).unwrap();
    for k in 0..=30 {
        let t = k as f64 * 0.05;
        let s = t / 1.5;
        let expect = 0.3 - 1.5 * (10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5));
        assert!((traj.at(t).unwrap().pos - expect).abs() < 1e-13);
    }
}

#[test]
fn bad_durations_times_and_states_are_errors() {
    let s = JointState::at_rest(0.0);
    for tf in [0.0, -1.0, f64::NAN, f64::INFINITY, -0.0, 1e-80] {
        let e = Quintic::new(s, s, tf).unwrap_err();
        assert!(matches!(e, TrajectoryError::Duration(_)), "{tf}: {e}");
    }
    let nan = JointState { pos: 0.0, vel: f64::NAN, acc: 0.0 };
    assert!(matches!(Quintic::new(s, nan, 1.0), Err(TrajectoryError::State { which: "end", .. })));
    let traj = Quintic::new(s, JointState::at_rest(1.0), 1.0).unwrap();
    for t in [-1e-9, 1.0 + 1e-9, f64::NAN] {
        assert!(matches!(traj.at(t), Err(TrajectoryError::Time { .. })), "{t}");
    }
}
