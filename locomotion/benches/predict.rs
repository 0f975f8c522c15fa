//! Speed of the walking-energy prediction (issue 19: at most 5 ms for the prediction of one
//! height, 100 ms with the planning). The h_t whole-body plan of `params/gait.yaml` is
//! planned once outside the measurement; measured: its planning, the whole
//! prediction (one sample every 10 ms control period, the plan's length in centiseconds), and the two parts
//! of one sample that dominate it, the plan's sample (inverse kinematics of the standing
//! legs) and the statics solve of its stance.
use criterion::{Criterion, criterion_group, criterion_main};
use locomotion::gait::predict::{PredictConfig, predict};
use locomotion::gait::statics::static_load;
use locomotion::gait::{GaitParams, GaitRobot, Step, plan_whole_body, whole_body_start};

fn bench(c: &mut Criterion) {
    let robot = GaitRobot::load_default().unwrap();
    let params = GaitParams::load_default().unwrap();
    let cfg = PredictConfig::load_default(&params).unwrap();
    let plan = plan_whole_body(&robot, &params, whole_body_start(&robot, &params, 1.0), Step::new(0.098, 1.0).unwrap()).unwrap();
    let mut g = c.benchmark_group("predict");
    g.sample_size(10);
    g.bench_function("planning the h_t gait", |b| {
        b.iter(|| {
            std::hint::black_box(
                plan_whole_body(&robot, &params, whole_body_start(&robot, &params, 1.0), Step::new(0.098, 1.0).unwrap())
                    .unwrap()
                    .duration_s,
            )
        })
    });
    g.bench_function("whole h_t plan", |b| b.iter(|| std::hint::black_box(predict(&robot, &plan, &cfg).unwrap().total_j)));
    g.finish();
    // A body move of phase 2 (four legs standing, every one solved by IK each sample).
    let t = plan.segments.iter().find(|s| s.phase == "2a").map_or(0.5 * plan.duration_s, |s| s.start_s + 0.5 * s.duration_s);
    c.bench_function("predict: one plan sample (IK)", |b| b.iter(|| std::hint::black_box(plan.sample(&robot, t).unwrap().q)));
    let s = plan.sample(&robot, t).unwrap();
    let frames = robot.frames(&s.q);
    c.bench_function("predict: one statics solve", |b| {
        b.iter(|| std::hint::black_box(static_load(&robot, &s.body, &frames, &s.stance, &plan.step, robot.gravity_m_s2).unwrap().torques))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
