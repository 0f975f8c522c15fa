//! Speed of the energy monitor's per-sample work: one motor-state message of the 20 motors
//! of Cricket (16 leg joints + 4 tracks) integrated by eq. 6.2, with both windows open.
//! The node must keep up with 500 Hz (2 ms control step, thesis 9.1) with a wide margin.
use criterion::{Criterion, criterion_group, criterion_main};
use locomotion::energy_monitor::{EnergyMonitor, MonitorConfig, MotorSample};
use locomotion::negotiation::NegotiationEvent;

fn bench(c: &mut Criterion) {
    let names: Vec<String> = ["FL", "FR", "RL", "RR"]
        .iter()
        .flat_map(|l| ["shoulder_abduction", "shoulder_flexion", "knee", "ankle", "track"].map(|j| format!("{l}_{j}")))
        .collect();
    let u: Vec<f64> = (0..names.len()).map(|k| 12.0 - k as f64).collect();
    let i: Vec<f64> = (0..names.len()).map(|k| 0.1 * k as f64 - 1.0).collect();
    let cfg = MonitorConfig {
        resistance_rules: vec![("_track".into(), 0.299)],
        default_resistance_ohm: 0.299,
        max_gap_s: 0.1,
        event_lookback_s: 2.0,
    };
    let mut m = EnergyMonitor::new(cfg).unwrap();
    m.event(NegotiationEvent::FrontReached, 0.0);
    m.event(NegotiationEvent::RearReached, 0.0);
    let mut t = 0.0;
    c.bench_function("energy_monitor add_sample 20 motors + snapshot", |b| {
        b.iter(|| {
            t += 0.002;
            let s = MotorSample { stamp_s: t, names: &names, voltage: &u, current: &i, torque: &[], speed: &[] };
            m.add_sample(&s).unwrap();
            std::hint::black_box(m.snapshot().whole.energy_j)
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
