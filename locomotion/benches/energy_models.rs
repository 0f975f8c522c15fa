//! Speed of the chapter 6 models: one rolling negotiation (ch. 4, adaptive DP5(4) with
//! events) and one walking leg cycle (5.2, DeNOC inverse dynamics at every sample), at a low
//! step rolled over and at the study's highest step.
use criterion::{Criterion, criterion_group, criterion_main};
use locomotion::rolling::{RollingParams, simulate};
use locomotion::walking::WalkingModel;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let rp = RollingParams::load_default().expect("params/rolling.yaml");
    let wm = WalkingModel::load_default().expect("walking params");
    for (h, v) in [(0.05, 4.0), (0.392, 4.0)] {
        c.bench_function(&format!("rolling h={h} v={v}"), |b| {
            b.iter(|| simulate(black_box(&rp), black_box(h), black_box(v), false).expect("run"))
        });
    }
    for (h, t) in [(0.05, 0.2), (0.392, 0.5)] {
        c.bench_function(&format!("walking h={h} t_w={t}"), |b| b.iter(|| wm.simulate(black_box(h), black_box(t), false).expect("run")));
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
