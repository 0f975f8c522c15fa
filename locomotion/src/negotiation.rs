//! The vocabulary of a step negotiation (thesis 9.1-9.2): one type for each concept, shared
//! by the sim's event detector, the energy monitor, the gait planner and node, and the
//! transition machine. Their wire codes are converted in one place, `cricket_nodes::ros::codes`.

/// A climbing gait of chapter 8.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Gait {
    /// Whole-body climbing (8.2): from all four tracks on the ground in front of the riser.
    WholeBody,
    /// Rear-body climbing (8.3): front legs and body already on the step, rear tracks at the
    /// riser.
    RearBody,
}

impl Gait {
    pub const ALL: [Gait; 2] = [Gait::WholeBody, Gait::RearBody];

    /// The name in logs, mode reasons and `--json` output.
    pub fn name(self) -> &'static str {
        match self {
            Gait::WholeBody => "whole_body",
            Gait::RearBody => "rear_body",
        }
    }
}

/// A milestone of a step negotiation (9.1). The energy windows E_Rw and E_Rr open on the
/// front legs, resp. the rear legs, reaching the step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NegotiationEvent {
    /// The front legs (front tracks) first touch the step: the negotiation starts.
    FrontReached,
    /// The rear legs (rear tracks) first touch the step: the rear-body negotiation starts.
    RearReached,
    /// The whole robot is on top of the step: the negotiation is finished.
    Finished,
    /// Abandon the current negotiation (windows closed and cleared).
    Reset,
}

impl NegotiationEvent {
    pub const ALL: [NegotiationEvent; 4] =
        [NegotiationEvent::FrontReached, NegotiationEvent::RearReached, NegotiationEvent::Finished, NegotiationEvent::Reset];

    pub fn name(self) -> &'static str {
        match self {
            NegotiationEvent::FrontReached => "front_reached",
            NegotiationEvent::RearReached => "rear_reached",
            NegotiationEvent::Finished => "finished",
            NegotiationEvent::Reset => "reset",
        }
    }
}
