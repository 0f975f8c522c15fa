//! Checks a URDF before rapier sees it (rapier3d-urdf panics on a joint naming a missing
//! link), and finds Cricket's joints in it.
//!
//! Cricket's convention (`urdf/cricket.urdf`): legs `FL FR RL RR`, each with revolute
//! `<leg>_shoulder_abduction`, `<leg>_shoulder_flexion`, `<leg>_knee`, `<leg>_ankle` and a
//! continuous `<leg>_track` whose axis is the sprocket axis.

use std::collections::{BTreeMap, BTreeSet};

use rapier3d_urdf::urdf_rs::{self, JointType, Robot};

use super::SimError;

/// Legs in the order every per-leg array of the sim uses.
pub const LEGS: [&str; 4] = ["FL", "FR", "RL", "RR"];
/// Revolute joints of a leg, proximal to distal.
pub const LEG_JOINT_KINDS: [&str; 4] = ["shoulder_abduction", "shoulder_flexion", "knee", "ankle"];
/// The continuous track drive of a leg.
pub const TRACK_JOINT_KIND: &str = "track";

/// Is this leg a front leg?
pub fn is_front(leg: &str) -> bool {
    leg.starts_with('F')
}

/// Parse and check a URDF text: links and joints named once, every joint's parent and
/// child exist, one root, each link has at most one parent, no cycle, inertials with a
/// positive finite mass and finite inertia, revolute limits with lower < upper, and all of
/// Cricket's joints present with the right types.
pub fn parse_and_check(text: &str, source: &str) -> Result<Robot, SimError> {
    let bad = |m: String| SimError::Urdf(format!("{source}: {m}"));
    let robot = urdf_rs::read_from_string(text).map_err(|e| bad(format!("not a URDF: {e}").replace('\n', " ")))?;
    let mut links = BTreeSet::new();
    for l in &robot.links {
        if !links.insert(l.name.as_str()) {
            return Err(bad(format!("link `{}` is defined twice", l.name)));
        }
        let m = l.inertial.mass.value;
        let i = &l.inertial.inertia;
        let finite = [i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz].iter().chain(l.inertial.origin.xyz.iter()).all(|v| v.is_finite());
        if !m.is_finite() || m < 0.0 || !finite {
            return Err(bad(format!("link `{}` has a bad inertial (mass {m})", l.name)));
        }
        if m > 0.0 && (i.ixx <= 0.0 || i.iyy <= 0.0 || i.izz <= 0.0) {
            return Err(bad(format!("link `{}` has mass {m} but a non-positive principal inertia", l.name)));
        }
    }
    let mut joints = BTreeSet::new();
    let mut parent_of: BTreeMap<&str, &str> = BTreeMap::new();
    for j in &robot.joints {
        if !joints.insert(j.name.as_str()) {
            return Err(bad(format!("joint `{}` is defined twice", j.name)));
        }
        for (role, link) in [("parent", &j.parent.link), ("child", &j.child.link)] {
            if !links.contains(link.as_str()) {
                return Err(bad(format!("joint `{}` names {role} link `{link}` that does not exist", j.name)));
            }
        }
        if parent_of.insert(j.child.link.as_str(), j.parent.link.as_str()).is_some() {
            return Err(bad(format!("link `{}` is the child of two joints", j.child.link)));
        }
        let axis = &j.axis.xyz;
        let norm = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
        if matches!(j.joint_type, JointType::Revolute | JointType::Continuous) && !(norm.is_finite() && norm > 1e-9) {
            return Err(bad(format!("joint `{}` has a zero or non-finite axis", j.name)));
        }
        if matches!(j.joint_type, JointType::Revolute)
            && !(j.limit.lower.is_finite() && j.limit.upper.is_finite() && j.limit.lower < j.limit.upper)
        {
            return Err(bad(format!(
                "revolute joint `{}` has limits [{}, {}]: need finite lower < upper",
                j.name, j.limit.lower, j.limit.upper
            )));
        }
    }
    let roots: Vec<&str> = links.iter().copied().filter(|l| !parent_of.contains_key(l)).collect();
    if roots.len() != 1 {
        return Err(bad(format!("expected one root link, found {}: {:?}", roots.len(), roots)));
    }
    // Every link reaches the root without a cycle.
    for start in &links {
        let mut at = *start;
        for _ in 0..=links.len() {
            match parent_of.get(at) {
                Some(p) => at = p,
                None => break,
            }
        }
        if parent_of.contains_key(at) {
            return Err(bad(format!("the joints form a cycle through link `{start}`")));
        }
    }
    for leg in LEGS {
        for kind in LEG_JOINT_KINDS.iter().chain(std::iter::once(&TRACK_JOINT_KIND)) {
            let name = format!("{leg}_{kind}");
            let j = robot.joints.iter().find(|j| j.name == name).ok_or_else(|| bad(format!("joint `{name}` is missing")))?;
            let ok = if *kind == TRACK_JOINT_KIND {
                matches!(j.joint_type, JointType::Continuous | JointType::Revolute)
            } else {
                matches!(j.joint_type, JointType::Revolute)
            };
            if !ok {
                return Err(bad(format!("joint `{name}` has type {:?}", j.joint_type)));
            }
        }
    }
    Ok(robot)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn leg(leg: &str) -> String {
        let mut s = String::new();
        let chain = ["shoulder_abduction", "shoulder_flexion", "knee", "ankle"];
        let mut parent = "base".to_string();
        for k in chain {
            let child = format!("{leg}_{k}_link");
            s += &format!(
                r#"<link name="{child}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
<joint name="{leg}_{k}" type="revolute"><parent link="{parent}"/><child link="{child}"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
"#
            );
            parent = child;
        }
        s += &format!(
            r#"<link name="{leg}_track_link"/><joint name="{leg}_track" type="continuous"><parent link="{parent}"/><child link="{leg}_track_link"/><axis xyz="0 1 0"/></joint>
"#
        );
        s
    }

    fn robot(extra: &str) -> String {
        let legs: String = LEGS.iter().map(|l| leg(l)).collect();
        format!(
            r#"<robot name="t"><link name="base"><inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>{legs}{extra}</robot>"#
        )
    }

    #[test]
    fn a_consistent_robot_passes() {
        parse_and_check(&robot(""), "t.urdf").unwrap();
    }

    #[test]
    fn inconsistent_robots_give_one_clear_line() {
        let e = parse_and_check(&robot(r#"<joint name="x" type="fixed"><parent link="nope"/><child link="base"/></joint>"#), "t.urdf")
            .unwrap_err()
            .to_string();
        assert!(e.contains("`nope`") && e.contains("does not exist"), "{e}");
        assert!(!e.contains('\n'));
        let e = parse_and_check(&robot("").replace("FL_knee\"", "FL_kne\""), "t.urdf").unwrap_err().to_string();
        assert!(e.contains("FL_knee") && e.contains("missing"), "{e}");
        let e = parse_and_check(&robot("").replacen("lower=\"-1\"", "lower=\"2\"", 1), "t.urdf").unwrap_err().to_string();
        assert!(e.contains("limits"), "{e}");
        let e = parse_and_check("<robot name=\"x\"><link", "t.urdf").unwrap_err().to_string();
        assert!(e.contains("not a URDF"), "{e}");
        let e = parse_and_check(&robot("").replacen("mass value=\"1\"", "mass value=\"nan\"", 1), "t.urdf").unwrap_err().to_string();
        assert!(e.contains("inertial"), "{e}");
    }
}
