//! Walking a gait with one closed-loop point: the gait node and `cricket calibrate` walk a
//! [`Plan`] through this, so both re-plan at the same place by the same rule.
//!
//! A plan is made from the state measured before anything moves and then walked open loop
//! (joint targets only). The sim's robot slides a few millimetres on its tracks over the
//! minutes of phases 1 and 2, and phase 3 of the whole-body gait needs the rear tracks a
//! known distance short of the riser (their ankle rollers stop `terrain_clearance_m`, 1 cm,
//! before it). So at [`Plan::replan_at_s`] (the start of phase 2's last rear pair) the walk
//! holds, the rest of the gait is planned from the measured state
//! ([`super::climbing::plan_whole_body_rest`]: the last rear strides measured from where the
//! tips are), and the walk goes on with that plan. A plan without a re-plan point (the
//! front-on-end sequence, whose front tracks on their ankle rollers the measured state cannot
//! tell from tracks held by their tips) is walked open loop to its end. Times below are the
//! walk's own, from its start [s].

use super::GaitError;
use super::climbing::plan_whole_body_rest;
use super::params::GaitParams;
use super::plan::{GaitSample, Plan};
use super::robot::{GaitRobot, GaitState};

/// A plan being walked, and the rest planned at its re-plan point once there is one.
#[derive(Debug, Clone)]
pub struct Walk {
    plan: Plan,
    /// (walk time the rest starts at [s], the rest).
    rest: Option<(f64, Plan)>,
}

impl Walk {
    pub fn new(plan: Plan) -> Self {
        Walk { plan, rest: None }
    }

    /// The plan the walk started with.
    pub fn first(&self) -> &Plan {
        &self.plan
    }

    /// True once `t` has reached the re-plan point and no rest is planned yet: the walk
    /// holds there ([`Walk::sample`]) until [`Walk::go_on`].
    pub fn replan_due(&self, t: f64) -> bool {
        self.rest.is_none() && self.plan.replan_at_s.is_some_and(|tr| t >= tr)
    }

    /// Plan the rest of the gait from `measured`, the state measured at the re-plan point
    /// (see the module doc). Pure: the walk is changed by [`Walk::go_on`].
    pub fn plan_rest(plan: &Plan, robot: &GaitRobot, params: &GaitParams, measured: GaitState) -> Result<Plan, GaitError> {
        let Some(tr) = plan.replan_at_s else {
            return Err(GaitError::BadStart("this plan has no re-plan point".into()));
        };
        let label = plan.segments.iter().find(|s| s.start_s >= tr - 1e-9).map_or("2a", |s| s.phase);
        plan_whole_body_rest(robot, params, measured, plan.step, label)
    }

    /// Walk `rest` from walk time `t` on (the time its planning ended; in lockstep the
    /// re-plan point itself).
    pub fn go_on(&mut self, t: f64, rest: Plan) {
        self.rest = Some((t, rest));
    }

    /// Walk time at which the rear legs start on the step (phase 3): where the rear-body
    /// energy window starts [s].
    pub fn rear_start_s(&self) -> f64 {
        match &self.rest {
            Some((t0, r)) => t0 + r.rear_start_s,
            None => self.plan.rear_start_s,
        }
    }

    /// Walk time at which the gait ends [s]: the first plan's end until a rest is planned.
    pub fn duration_s(&self) -> f64 {
        match &self.rest {
            Some((t0, r)) => t0 + r.duration_s,
            None => self.plan.duration_s,
        }
    }

    /// Smallest planned margin of what is planned so far [m].
    pub fn planned_min_margin_m(&self) -> f64 {
        let head = match self.plan.replan_at_s {
            Some(tr) if self.rest.is_some() => {
                self.plan.segments.iter().filter(|s| s.start_s < tr - 1e-9).map(|s| s.min_margin_m).fold(f64::INFINITY, f64::min)
            }
            _ => self.plan.min_margin_m,
        };
        head.min(self.rest.as_ref().map_or(f64::INFINITY, |(_, r)| r.min_margin_m))
    }

    /// Leg moves (swings) of what is planned so far: the first plan's up to its re-plan point
    /// once a rest is planned, then the rest's (AIM 2016 counts the whole-body gait in these:
    /// 11 numbered moves, each after its body shift).
    pub fn leg_moves(&self) -> usize {
        let swings = |p: &Plan, before: f64| p.segments.iter().filter(|s| s.start_s < before && s.is_swing()).count();
        match (&self.rest, self.plan.replan_at_s) {
            (Some((_, r)), Some(tr)) => swings(&self.plan, tr - 1e-9) + swings(r, f64::INFINITY),
            _ => swings(&self.plan, f64::INFINITY),
        }
    }

    /// The move under way at walk time `t` (the segment [`Walk::sample`] samples): its
    /// description, empty for an empty plan.
    pub fn move_at(&self, t: f64) -> &str {
        let (plan, local) = match (&self.rest, self.plan.replan_at_s) {
            (Some((t0, r)), _) if t >= *t0 => (r, t - t0),
            (_, Some(tr)) if t >= tr => (&self.plan, tr),
            _ => (&self.plan, t),
        };
        let seg = plan.segments.iter().rev().find(|s| s.start_s <= local).or(plan.segments.first());
        seg.map_or("", |s| s.description.as_str())
    }

    /// The gait at walk time `t`: the first plan up to its re-plan point, held there (at
    /// rest) until the rest is planned, then the rest. `progress` is of
    /// [`Walk::duration_s`].
    pub fn sample(&self, robot: &GaitRobot, t: f64) -> Result<GaitSample, GaitError> {
        let mut s = match (&self.rest, self.plan.replan_at_s) {
            (Some((t0, r)), _) if t >= *t0 => {
                let mut s = r.sample(robot, t - t0)?;
                s.t_s = t;
                s
            }
            (_, Some(tr)) if t >= tr => {
                let mut s = self.plan.sample(robot, tr)?;
                s.t_s = t;
                s.qd = [[0.0; 4]; 4];
                s.qdd = [[0.0; 4]; 4];
                s
            }
            _ => self.plan.sample(robot, t)?,
        };
        s.progress = (t / self.duration_s()).clamp(0.0, 1.0);
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rest_re_planned_from_the_planned_state_is_the_plan_and_a_slide_is_absorbed() {
        let (robot, params, plan) = crate::gait::ht_level_plan();
        let tr = plan.replan_at_s.expect("a whole-body plan has a re-plan point");
        assert!(tr > 0.0 && tr < plan.rear_start_s, "re-plan at {tr} s, phase 3 at {} s", plan.rear_start_s);
        let k = plan.segments.iter().position(|s| s.start_s >= tr - 1e-9).unwrap();
        assert!(plan.segments[k].phase.starts_with('2'));

        // Second method: from exactly the state the plan is in there, the rest is the plan's
        // own remainder, move for move.
        let at = plan.segments[k].start;
        let rest = Walk::plan_rest(&plan, &robot, &params, at).unwrap();
        assert_eq!(rest.segments.len(), plan.segments.len() - k);
        for (a, b) in rest.segments.iter().zip(&plan.segments[k..]) {
            assert_eq!((a.phase, &a.description), (b.phase, &b.description));
            assert!((a.start_s + tr - b.start_s).abs() < 1e-9 && (a.duration_s - b.duration_s).abs() < 1e-9, "{}", a.description);
        }
        assert!((rest.rear_start_s + tr - plan.rear_start_s).abs() < 1e-9);

        // The walk: the first plan up to tr, held there until the rest comes, then the rest.
        let mut walk = Walk::new(plan.clone());
        assert!(!walk.replan_due(tr - 0.01) && walk.replan_due(tr));
        let held = walk.sample(&robot, tr + 1.0).unwrap();
        // Held at the re-plan point: the move is the one starting there, as the sample's.
        assert_eq!(walk.move_at(tr + 1.0), plan.segments[k].description);
        assert_eq!(walk.move_at(0.0), plan.segments[0].description);
        assert_eq!(held.q, plan.sample(&robot, tr).unwrap().q);
        assert_eq!(held.qd, [[0.0; 4]; 4]);
        let t_on = tr + 2.0;
        walk.go_on(t_on, rest.clone());
        assert!(!walk.replan_due(t_on));
        assert!((walk.duration_s() - (t_on + rest.duration_s)).abs() < 1e-9);
        assert!((walk.rear_start_s() - (t_on + rest.rear_start_s)).abs() < 1e-9);
        // The rest is the plan's remainder, so the walk has the plan's leg moves.
        let swings = plan.segments.iter().filter(|s| s.is_swing()).count();
        assert_eq!(walk.leg_moves(), swings);
        assert!(swings > 0);
        let t = t_on + 0.5 * rest.duration_s;
        assert_eq!(walk.sample(&robot, t).unwrap().q, rest.sample(&robot, t - t_on).unwrap().q);

        // The robot slid 12 mm forward while walking (2 h_t in the sim, from the state after
        // a long push: 7.6 mm by phase 3): walked open loop, the rear tracks' ankle rollers
        // would end inside the terrain clearance to the riser (h_t stops them 7.7 mm short
        // of its limit); the re-planned rest stops them short of it again.
        let limit = plan.step.riser_x_m - robot.roller_radius_m - params.terrain_clearance_m;
        let ankles = |s: &GaitState| {
            let iso = s.body.isometry();
            [2, 3].map(|i| (iso * robot.legs[i].frames(&s.q[i]).ankle()).x)
        };
        let open_loop = plan.segments.iter().find(|s| s.phase == "3").unwrap().start;
        let slide = 0.012;
        let slid = GaitState { body: crate::gait::BodyPose { x: at.body.x + slide, ..at.body }, ..at };
        let rest = Walk::plan_rest(&plan, &robot, &params, slid).unwrap();
        let closed_loop = rest.segments.iter().find(|s| s.phase == "3").unwrap().start;
        for (o, c) in ankles(&open_loop).iter().zip(ankles(&closed_loop)) {
            assert!(o + slide > limit + 1e-3, "open loop: ankle at {o} + {slide} vs limit {limit}");
            // Within the stance IK's tolerance (1e-8 m) of the limit.
            assert!(c <= limit + 1e-8, "re-planned: ankle at {c} past {limit}");
        }
    }
}
