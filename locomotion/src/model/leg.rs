//! The four legs of Cricket and the joints of one leg, with the naming the URDF uses.
//!
//! Naming contract of `urdf/cricket.urdf`: joints `<leg>_shoulder_abduction` (θ1),
//! `<leg>_shoulder_flexion` (θ2), `<leg>_knee` (θ3), `<leg>_ankle` (θ4), `<leg>_track`
//! (continuous), moving links `<leg>_shoulder`, `<leg>_thigh`, `<leg>_shank`, `<leg>_distal`
//! (carries the track), `<leg>_sprocket`.
//!
//! Mirroring: the thesis gives the D-H table of the front left leg (Table 7-1); the other legs
//! are its mirror images. In the URDF equal joint values give mirror-symmetric poses on all
//! four legs, so limits and the home pose are the same numbers for every leg.

use std::fmt;
use std::str::FromStr;

/// One of the four legs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Leg {
    FL,
    FR,
    RL,
    RR,
}

impl Leg {
    pub const ALL: [Leg; 4] = [Leg::FL, Leg::FR, Leg::RL, Leg::RR];

    /// The prefix used in URDF names: "FL", "FR", "RL", "RR".
    pub fn name(self) -> &'static str {
        match self {
            Leg::FL => "FL",
            Leg::FR => "FR",
            Leg::RL => "RL",
            Leg::RR => "RR",
        }
    }

    pub fn is_front(self) -> bool {
        matches!(self, Leg::FL | Leg::FR)
    }

    pub fn is_left(self) -> bool {
        matches!(self, Leg::FL | Leg::RL)
    }

    /// +1 for a front leg, −1 for a rear leg: the sign of the shoulder's x in the body frame.
    pub fn longitudinal_sign(self) -> f64 {
        if self.is_front() { 1.0 } else { -1.0 }
    }

    /// +1 for a left leg, −1 for a right leg: the sign of the shoulder's y in the body frame.
    pub fn lateral_sign(self) -> f64 {
        if self.is_left() { 1.0 } else { -1.0 }
    }

    /// Is this leg the front left leg reflected an odd number of times (FR: left-right, RL:
    /// front-back)? Those legs turn their flexion, knee and ankle axes to −z so that equal joint
    /// values stay mirror images; their D-H angles θ2..θ4 are minus the joint values.
    pub fn is_odd_mirror(self) -> bool {
        self.is_front() != self.is_left()
    }

    /// URDF joint name of one of this leg's joints.
    pub fn joint_name(self, joint: LegJoint) -> String {
        format!("{}_{}", self.name(), joint.suffix())
    }

    /// URDF names of the four D-H joints θ1..θ4, in chain order.
    pub fn dh_joint_names(self) -> [String; 4] {
        LegJoint::DH.map(|j| self.joint_name(j))
    }

    /// URDF name of one of this leg's links (`<leg>_<suffix>`, e.g. `FL_distal`).
    pub fn link_name(self, suffix: &str) -> String {
        format!("{}_{}", self.name(), suffix)
    }
}

impl fmt::Display for Leg {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown leg `{0}` (expected FL, FR, RL or RR)")]
pub struct UnknownLeg(pub String);

impl FromStr for Leg {
    type Err = UnknownLeg;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_uppercase().as_str() {
            "FL" => Ok(Leg::FL),
            "FR" => Ok(Leg::FR),
            "RL" => Ok(Leg::RL),
            "RR" => Ok(Leg::RR),
            _ => Err(UnknownLeg(s.to_string())),
        }
    }
}

/// The joints of one leg.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LegJoint {
    /// θ1, rotation about the body's long axis.
    ShoulderAbduction,
    /// θ2.
    ShoulderFlexion,
    /// θ3.
    Knee,
    /// θ4, between the shank and the tracked distal segment.
    Ankle,
    /// The track drive (continuous).
    Track,
}

impl LegJoint {
    /// The four D-H joints in chain order.
    pub const DH: [LegJoint; 4] = [LegJoint::ShoulderAbduction, LegJoint::ShoulderFlexion, LegJoint::Knee, LegJoint::Ankle];
    pub const ALL: [LegJoint; 5] =
        [LegJoint::ShoulderAbduction, LegJoint::ShoulderFlexion, LegJoint::Knee, LegJoint::Ankle, LegJoint::Track];

    pub fn suffix(self) -> &'static str {
        match self {
            LegJoint::ShoulderAbduction => "shoulder_abduction",
            LegJoint::ShoulderFlexion => "shoulder_flexion",
            LegJoint::Knee => "knee",
            LegJoint::Ankle => "ankle",
            LegJoint::Track => "track",
        }
    }

    /// Which leg and joint a URDF joint name belongs to, if it follows the naming contract.
    pub fn parse_joint_name(name: &str) -> Option<(Leg, LegJoint)> {
        let (leg, rest) = name.split_once('_')?;
        let leg: Leg = leg.parse().ok()?;
        if leg.name() != &name[..2] {
            return None;
        }
        let joint = LegJoint::ALL.into_iter().find(|j| j.suffix() == rest)?;
        Some((leg, joint))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for leg in Leg::ALL {
            assert_eq!(leg.name().parse::<Leg>().unwrap(), leg);
            for j in LegJoint::ALL {
                assert_eq!(LegJoint::parse_joint_name(&leg.joint_name(j)), Some((leg, j)));
            }
        }
        assert!("XX".parse::<Leg>().unwrap_err().to_string().contains("FL, FR"));
        assert_eq!(LegJoint::parse_joint_name("FL_elbow"), None);
    }

    #[test]
    fn mirror_parity() {
        // FR and RL are single reflections of FL; RR is FL turned by π about the vertical.
        assert!(!Leg::FL.is_odd_mirror() && !Leg::RR.is_odd_mirror());
        assert!(Leg::FR.is_odd_mirror() && Leg::RL.is_odd_mirror());
        assert_eq!(Leg::RR.longitudinal_sign() * Leg::RR.lateral_sign(), 1.0);
    }
}
