//! Negotiation events of a step (thesis 9.2: the energies E_Rw and E_Rr are measured from
//! the front legs, resp. the rear legs, reaching the step), detected from contacts: the
//! front tracks touch the step, the rear tracks touch it, the whole robot is on top.
use locomotion::negotiation::NegotiationEvent;

/// What the sim detected for each event it reports (the event message's `detail`).
pub fn detected(e: NegotiationEvent) -> &'static str {
    match e {
        NegotiationEvent::FrontReached => "front_tracks_touch_step",
        NegotiationEvent::RearReached => "rear_tracks_touch_step",
        NegotiationEvent::Finished => "on_top",
        NegotiationEvent::Reset => "reset",
    }
}

/// What the contacts of one step say.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepContacts {
    /// Per leg (FL FR RL RR): does any collider of the leg touch the step?
    pub leg_touches_step: [bool; 4],
    /// Per leg: does its track's lowest point lie on or above the step top (within margin)?
    pub leg_above_step_top: [bool; 4],
    /// Does any robot collider touch the floor?
    pub robot_touches_floor: bool,
}

/// Turns per-step contacts into FrontReached, RearReached and Finished, each once.
#[derive(Debug, Clone, Default)]
pub struct NegotiationDetector {
    pub front_touch_s: Option<f64>,
    pub rear_touch_s: Option<f64>,
    pub on_top_s: Option<f64>,
}

impl NegotiationDetector {
    /// Legs 0 and 1 are the front legs, 2 and 3 the rear ones.
    pub fn update(&mut self, now_s: f64, c: &StepContacts) -> Vec<NegotiationEvent> {
        let mut out = vec![];
        if self.front_touch_s.is_none() && (c.leg_touches_step[0] || c.leg_touches_step[1]) {
            self.front_touch_s = Some(now_s);
            out.push(NegotiationEvent::FrontReached);
        }
        if self.rear_touch_s.is_none() && (c.leg_touches_step[2] || c.leg_touches_step[3]) {
            self.rear_touch_s = Some(now_s);
            out.push(NegotiationEvent::RearReached);
        }
        if self.on_top_s.is_none()
            && self.rear_touch_s.is_some()
            && !c.robot_touches_floor
            && c.leg_above_step_top.iter().all(|x| *x)
            && c.leg_touches_step.iter().all(|x| *x)
        {
            self.on_top_s = Some(now_s);
            out.push(NegotiationEvent::Finished);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn events_come_in_order_and_once() {
        let mut d = NegotiationDetector::default();
        let mut c = StepContacts { robot_touches_floor: true, ..Default::default() };
        assert!(d.update(0.0, &c).is_empty());
        c.leg_touches_step[1] = true;
        assert_eq!(d.update(1.0, &c), vec![NegotiationEvent::FrontReached]);
        assert!(d.update(1.1, &c).is_empty());
        // All on the step top but still a floor contact: not on top.
        c.leg_touches_step = [true; 4];
        c.leg_above_step_top = [true; 4];
        assert_eq!(d.update(2.0, &c), vec![NegotiationEvent::RearReached]);
        c.robot_touches_floor = false;
        assert_eq!(d.update(3.0, &c), vec![NegotiationEvent::Finished]);
        assert_eq!((d.front_touch_s, d.rear_touch_s, d.on_top_s), (Some(1.0), Some(2.0), Some(3.0)));
    }
}
