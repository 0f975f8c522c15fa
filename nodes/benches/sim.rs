//! Speed of the sim world: one 2 ms physics step of the full robot (four leg multibodies,
//! 16 leg joints, four conveyor tracks), rolling at the study speed on flat ground and pushing
//! against a step of h_t. Criterion reports steps/s; the real-time factor is that times
//! `sim.time_step_s`. `cricket sim bench` gives the same figures with peak memory.
use std::hint::black_box;

use cricket_nodes::sim::World;
use cricket_nodes::sim::load::{default_spec_with, track_height_m};
use cricket_nodes::sim::scenario::world_with_step;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn rolling_world(h: f64) -> World {
    let v = default_spec_with(Default::default()).unwrap().sim.study.speed_m_s;
    let mut w = world_with_step(h, Default::default()).unwrap();
    // Settle and get rolling (and, with a step, against it) before timing.
    for k in 0..1500 {
        if k % 5 == 0 {
            w.hold_joints();
            w.set_belt_speed_all(v).unwrap();
        }
        w.step();
    }
    w
}

fn bench(c: &mut Criterion) {
    let h_t = track_height_m().unwrap();
    let mut g = c.benchmark_group("sim_step");
    g.throughput(Throughput::Elements(1));
    for (name, h) in [("flat", 0.0), ("step_h_t", h_t)] {
        let mut w = rolling_world(h);
        let v = w.params().study.speed_m_s;
        g.bench_function(name, |b| {
            b.iter(|| {
                if w.steps() % 5 == 0 {
                    w.hold_joints();
                    w.set_belt_speed_all(v).unwrap();
                }
                w.step();
                black_box(w.time_s())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
