//! Speed of the DeNOC routines: inverse dynamics (ID), forward dynamics (FD) and the
//! generalized inertia matrix (GIM) of one Cricket leg, of the Table 5-2 walking leg, and
//! of random chains of n = 4..64 joints (ID and FD grow linearly in n, the GIM as n²).
//!
//! `cargo bench -p locomotion --bench dynamics` (add `-- --quick` for a short run).
#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use locomotion::chains::walking_leg::WalkingLegParams;
use locomotion::dynamics::{DynamicsWorkspace, forward_dynamics, inverse_dynamics, mass_matrix};
use locomotion::model::{Leg, RobotModel, SerialChain, default_urdf_path};
use nalgebra::Vector3;

const G: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

fn bench_chain(c: &mut Criterion, group: &str, chain: &SerialChain) {
    let n = chain.dof();
    let mut r = common::rng(31);
    let q = common::random_vec(&mut r, n, 1.0);
    let qd = common::random_vec(&mut r, n, 1.0);
    let qdd = common::random_vec(&mut r, n, 1.0);
    let mut ws = DynamicsWorkspace::new(chain).unwrap();
    let tau = inverse_dynamics(chain, &mut ws, &q, &qd, &qdd, G, None).unwrap().clone();
    let mut g = c.benchmark_group(group);
    g.bench_function("inverse", |b| {
        b.iter(|| inverse_dynamics(chain, &mut ws, black_box(&q), black_box(&qd), black_box(&qdd), G, None).unwrap()[0])
    });
    g.bench_function("forward", |b| {
        b.iter(|| forward_dynamics(chain, &mut ws, black_box(&q), black_box(&qd), black_box(tau.as_slice()), G, None).unwrap()[0])
    });
    g.bench_function("mass_matrix", |b| b.iter(|| mass_matrix(chain, &mut ws, black_box(&q)).unwrap()[(0, 0)]));
    g.finish();
}

fn legs(c: &mut Criterion) {
    let model = RobotModel::from_urdf_file(&default_urdf_path()).unwrap();
    // The walking leg of the Cricket: the four D-H joints, track held (sprocket lumped).
    bench_chain(c, "cricket_leg_4dof", &model.leg_locked_track(Leg::FL).unwrap());
    // The same leg with the track joint: five joints.
    bench_chain(c, "cricket_leg_5dof", &model.leg(Leg::FL).unwrap());
    let walking = WalkingLegParams::load_default().unwrap().chain();
    bench_chain(c, "walking_leg_3dof", &walking);
}

fn long_chains(c: &mut Criterion) {
    let mut r = common::rng(32);
    let mut g = c.benchmark_group("chain");
    for n in [4usize, 8, 16, 32, 64] {
        let chain = common::random_chain(&mut r, n);
        let q = common::random_vec(&mut r, n, 1.0);
        let qd = common::random_vec(&mut r, n, 1.0);
        let qdd = common::random_vec(&mut r, n, 1.0);
        let mut ws = DynamicsWorkspace::new(&chain).unwrap();
        let tau = inverse_dynamics(&chain, &mut ws, &q, &qd, &qdd, G, None).unwrap().clone();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::new("inverse", n), &n, |b, _| {
            b.iter(|| inverse_dynamics(&chain, &mut ws, black_box(&q), black_box(&qd), black_box(&qdd), G, None).unwrap()[0])
        });
        g.bench_with_input(BenchmarkId::new("forward", n), &n, |b, _| {
            b.iter(|| forward_dynamics(&chain, &mut ws, black_box(&q), black_box(&qd), black_box(tau.as_slice()), G, None).unwrap()[0])
        });
        g.bench_with_input(BenchmarkId::new("mass_matrix", n), &n, |b, _| {
            b.iter(|| mass_matrix(&chain, &mut ws, black_box(&q)).unwrap()[(0, 0)])
        });
    }
    g.finish();
}

criterion_group!(benches, legs, long_chains);
criterion_main!(benches);
