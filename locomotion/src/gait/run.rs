//! A walk under supervision: the rules the gait node and `cricket calibrate` share, so the
//! two cannot drift apart.
//!
//! - **Answer.** Each measured state (joints and body pose at walk time t) gets the joint
//!   targets of the plan at t + L (L: the actuation delay of a pipelined lockstep sim, 0
//!   otherwise) and the static margin of the measured state for the stance the plan has at
//!   t.
//! - **Fail.** A measured margin below zero stops the walk.
//! - **Done.** The walk is done at the first answer with t + L at or past its duration,
//!   unless it holds at its re-plan point there.
//! - **Re-plan.** At the re-plan point ([`Walk::replan_due`] at t + L) the walk holds until
//!   the rest is planned from the measured state ([`GaitRun::plan_rest`]) and handed over
//!   ([`GaitRun::go_on`]).
//!
//! - **Start.** A gait is planned from the measured state ([`plan_start`]) before it moves.
//!
//! The smallest measured margin so far is kept for the gait's status and the calibration.
//! Times are the walk's own, from its start [s].
use crate::negotiation::Gait;

use super::GaitError;
use super::climbing::{plan_rear_body, plan_whole_body};
use super::control::{self, Measured};
use super::params::GaitParams;
use super::plan::{GaitSample, Plan};
use super::robot::GaitRobot;
use super::terrain::Step;
use super::walk::Walk;

/// What the walk is doing after an answer.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    Running,
    Done,
    /// Stopped, with the reason (for the gait status and the calibration row).
    Failed(String),
}

/// The answer to one measured state.
#[derive(Debug, Clone)]
pub struct Answer {
    /// The plan at t + L: its joint positions, rates and accelerations are the targets.
    pub sample: GaitSample,
    /// Static stability margin of the measured state for the stance at t [m]
    /// (-inf without a body pose).
    pub margin_m: f64,
    /// The measured support the margin is of (`None` without a body pose).
    pub support: Option<control::Support>,
    pub verdict: Verdict,
}

/// A [`Walk`] with its supervision state.
#[derive(Debug, Clone)]
pub struct GaitRun {
    walk: Walk,
    lookahead_s: f64,
    min_margin_m: f64,
}

impl GaitRun {
    /// Walks `plan`; answers give the plan `lookahead_s` ahead of the measured time.
    pub fn new(plan: Plan, lookahead_s: f64) -> Self {
        GaitRun { walk: Walk::new(plan), lookahead_s, min_margin_m: f64::INFINITY }
    }

    pub fn walk(&self) -> &Walk {
        &self.walk
    }

    /// The smallest measured margin so far [m] (+inf before the first answer).
    pub fn min_margin_m(&self) -> f64 {
        self.min_margin_m
    }

    /// Whether the walk holds at the answer to walk time `t_s` for its rest to be planned.
    pub fn replan_due(&self, t_s: f64) -> bool {
        self.walk.replan_due(t_s + self.lookahead_s)
    }

    /// The rest of the walk planned from the measured state (at its re-plan point).
    pub fn plan_rest(&self, robot: &GaitRobot, params: &GaitParams, measured: &Measured) -> Result<Plan, GaitError> {
        plan_rest(self.walk.first(), robot, params, measured)
    }

    /// Goes on with `rest` from plan time `plan_t_s`: the held answer's t + L in lockstep,
    /// or now in real time (the robot held while the rest was planned).
    pub fn go_on(&mut self, plan_t_s: f64, rest: Plan) {
        self.walk.go_on(plan_t_s, rest);
    }

    /// The plan time the answer to walk time `t_s` acts at (t + L).
    pub fn acting_time(&self, t_s: f64) -> f64 {
        t_s + self.lookahead_s
    }

    /// The answer to the state measured at walk time `t_s` (`None`: no body pose yet, which
    /// counts as a margin of -inf).
    pub fn answer(&mut self, robot: &GaitRobot, t_s: f64, measured: Option<&Measured>) -> Result<Answer, GaitError> {
        let t_act = self.acting_time(t_s);
        let sample = self.walk.sample(robot, t_act)?;
        let stance = if self.lookahead_s > 0.0 { self.walk.sample(robot, t_s).map_or(sample.stance, |s| s.stance) } else { sample.stance };
        let support = measured.and_then(|m| control::measured_support(robot, m, &stance, &self.walk.first().step).ok());
        let margin_m = support.as_ref().map_or(f64::NEG_INFINITY, control::Support::margin);
        self.min_margin_m = self.min_margin_m.min(margin_m);
        let verdict = if margin_m < 0.0 {
            Verdict::Failed(format!("measured stability margin {margin_m:.3} m < 0 in phase {}: stopped", sample.phase))
        } else if t_act >= self.walk.duration_s() && !self.walk.replan_due(t_act) {
            Verdict::Done
        } else {
            Verdict::Running
        };
        Ok(Answer { sample, margin_m, support, verdict })
    }
}

/// `gait`'s plan for `step` from the measured state (the gait node's START). With
/// `CRICKET_GAIT_DEBUG` set in the environment, prints the start's tips and their gaps to the
/// riser [m] (as the planner prints a failed move).
pub fn plan_start(gait: Gait, robot: &GaitRobot, params: &GaitParams, step: Step, measured: &Measured) -> Result<Plan, GaitError> {
    let start = control::measured_state(robot, measured)?;
    if std::env::var_os("CRICKET_GAIT_DEBUG").is_some() {
        eprintln!("gait debug: start body {:?} tracks {:?}", start.body, start.track);
        for (i, t) in robot.tips_world(&start).iter().enumerate() {
            let gap = step.riser_x_m - robot.roller_radius_m - t.x;
            eprintln!("  {} tip ({:.4}, {:.4}, {:.4}) gap to riser {gap:.4} q {:?}", robot.legs[i].leg, t.x, t.y, t.z, start.q[i]);
        }
    }
    match gait {
        Gait::WholeBody => plan_whole_body(robot, params, start, step),
        Gait::RearBody => plan_rear_body(robot, params, start, step),
    }
}

/// The rest of a walk that started with `first`, from the measured state.
pub fn plan_rest(first: &Plan, robot: &GaitRobot, params: &GaitParams, measured: &Measured) -> Result<Plan, GaitError> {
    control::measured_state(robot, measured).and_then(|now| Walk::plan_rest(first, robot, params, now))
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use nalgebra::{Isometry3, Translation3, UnitQuaternion};

    use super::*;

    /// The state a plan is in at `t`, as joint states and odometry would report it.
    fn as_measured(robot: &GaitRobot, s: &GaitSample) -> (HashMap<String, f64>, Isometry3<f64>) {
        let names = control::joint_names(robot);
        let (q, _, _) = control::targets(s);
        (names.into_iter().zip(q).collect(), s.body.isometry())
    }

    #[test]
    fn a_run_answers_with_the_plan_fails_on_a_negative_margin_re_plans_once_and_ends_done() {
        let (robot, params, plan) = crate::gait::ht_level_plan();
        let tr = plan.replan_at_s.unwrap();
        let mut run = GaitRun::new(plan.clone(), 0.0);
        assert_eq!(run.min_margin_m(), f64::INFINITY);

        // Measured exactly as planned: the planner's margin (checked every 0.05 s against the
        // safety margin) is what the measured state gives, and the walk runs on.
        let mut smallest = f64::INFINITY;
        for k in 0..40 {
            let t = tr * k as f64 / 40.0;
            let (j, b) = as_measured(&robot, &run.walk().sample(&robot, t).unwrap());
            let a = run.answer(&robot, t, Some(&Measured { joints: &j, body: b })).unwrap();
            assert_eq!(a.verdict, Verdict::Running, "at {t} s");
            assert!((a.sample.t_s - t).abs() < 1e-12);
            assert!(a.margin_m >= plan.min_margin_m - 1e-9, "margin {} at {t} s, planned min {}", a.margin_m, plan.min_margin_m);
            smallest = smallest.min(a.margin_m);
        }
        assert_eq!(run.min_margin_m(), smallest);

        // The robot rolled 1.4 rad onto its side has its centre of gravity outside the
        // support polygon: the verdict says so.
        let (j, mut b) = as_measured(&robot, &run.walk().sample(&robot, 1.0).unwrap());
        b = Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_euler_angles(1.4, 0.0, 0.0)) * b;
        let a = run.clone().answer(&robot, 1.0, Some(&Measured { joints: &j, body: b })).unwrap();
        assert!(matches!(&a.verdict, Verdict::Failed(why) if why.contains("< 0")), "{:?}", a.verdict);
        // No body pose at all is no margin.
        let a = run.clone().answer(&robot, 1.0, None).unwrap();
        assert!(a.margin_m == f64::NEG_INFINITY && matches!(a.verdict, Verdict::Failed(_)));

        // The re-plan point: the walk holds (running, not done) until its rest comes.
        assert!(!run.replan_due(tr - 0.01) && run.replan_due(tr));
        let (j, b) = as_measured(&robot, &run.walk().sample(&robot, tr).unwrap());
        let now = Measured { joints: &j, body: b };
        let late = run.walk().duration_s() + 5.0;
        assert_eq!(run.clone().answer(&robot, late, Some(&now)).unwrap().verdict, Verdict::Running, "held, not done");
        let rest = run.plan_rest(&robot, &params, &now).unwrap();
        run.go_on(tr, rest);
        assert!(!run.replan_due(tr + 1.0));
        let end = run.walk().duration_s();
        assert!((end - plan.duration_s).abs() < 1e-6, "rest from the planned state: {end} vs {}", plan.duration_s);
        let (j, b) = as_measured(&robot, &run.walk().sample(&robot, end).unwrap());
        let now = Measured { joints: &j, body: b };
        assert_eq!(run.clone().answer(&robot, end - 0.02, Some(&now)).unwrap().verdict, Verdict::Running);
        assert_eq!(run.answer(&robot, end, Some(&now)).unwrap().verdict, Verdict::Done);
    }

    #[test]
    fn with_a_lookahead_the_targets_lead_and_the_re_plan_comes_early_by_it() {
        let (robot, _, plan) = crate::gait::ht_level_plan();
        let tr = plan.replan_at_s.unwrap();
        let l = 0.01;
        let mut run = GaitRun::new(plan, l);
        assert!(run.replan_due(tr - l) && !run.replan_due(tr - 2.0 * l));
        let (j, b) = as_measured(&robot, &run.walk().sample(&robot, 2.0).unwrap());
        let a = run.answer(&robot, 2.0, Some(&Measured { joints: &j, body: b })).unwrap();
        assert!((a.sample.t_s - (2.0 + l)).abs() < 1e-12, "targets of the acting time, got {}", a.sample.t_s);
        assert!((run.acting_time(2.0) - 2.0 - l).abs() < 1e-15);
    }

    #[test]
    fn a_start_planned_from_the_measured_state_is_the_plan_of_that_state() {
        let (robot, params, plan) = crate::gait::ht_plan();
        let (j, b) = as_measured(&robot, &Walk::new(plan.clone()).sample(&robot, 0.0).unwrap());
        let measured = Measured { joints: &j, body: b };
        let again = plan_start(Gait::WholeBody, &robot, &params, plan.step, &measured).unwrap();
        assert_eq!(again.gait, Gait::WholeBody);
        assert_eq!(again.segments.len(), plan.segments.len());
        assert!((again.duration_s - plan.duration_s).abs() < 1e-6, "{} vs {}", again.duration_s, plan.duration_s);
        // The rear-body gait starts with the front on the step: not from all four on the ground.
        assert!(matches!(plan_start(Gait::RearBody, &robot, &params, plan.step, &measured), Err(GaitError::BadStart(_))));
    }
}
