//! Each Rust struct matches its `.msg` file field by field (type, name, order) and constant
//! by constant, so the wire types cannot drift from the interface files; and every `.msg`
//! file of our package has a Rust type and is in CMakeLists.txt.
use std::path::Path;

use cricket_msgs::idl::{constants, fields, parse_msg};
use cricket_msgs::*;

fn check<T: RosMessage>() {
    let items = parse_msg(T::DEFINITION, T::package(), T::TYPE_NAME).unwrap_or_else(|e| panic!("{}: {e}", T::TYPE_NAME));
    let from_file = fields(&items);
    let from_struct: Vec<(String, String)> = T::fields().into_iter().map(|(t, n)| (t, n.to_string())).collect();
    assert_eq!(from_file, from_struct, "{}: .msg fields vs Rust struct", T::TYPE_NAME);
    let mut cf = constants(&items);
    let mut cs: Vec<(String, String, String)> = T::constants().into_iter().map(|(t, n, v)| (t, n.to_string(), v)).collect();
    cf.sort();
    cs.sort();
    assert_eq!(cf, cs, "{}: .msg constants vs Rust constants", T::TYPE_NAME);
    // Every nested type is declared: the full definition has a section for each.
    let full = T::full_definition();
    for (ty, _) in &from_file {
        let base = ty.split('[').next().unwrap();
        if base.contains('/') {
            assert!(full.contains(&format!("MSG: {base}\n")), "{}: no schema section for {base}", T::TYPE_NAME);
        }
    }
}

macro_rules! check_all {
    ($($t:ty),* $(,)?) => {{ $( check::<$t>(); )* vec![ $( <$t>::TYPE_NAME ),* ] }};
}

#[test]
fn every_struct_matches_its_msg_file() {
    // The list the crate exports for recorders (`all_types`), each type named once.
    let names = cricket_msgs::for_all_types!(check_all);
    let mut unique = names.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), names.len(), "a type listed twice: {names:?}");
}

#[test]
fn every_msg_file_has_a_type_and_is_built() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cmake = std::fs::read_to_string(dir.join("CMakeLists.txt")).unwrap();
    let mut n = 0;
    for e in std::fs::read_dir(dir.join("msg")).unwrap() {
        let p = e.unwrap().path();
        let stem = p.file_stem().unwrap().to_str().unwrap().to_string();
        let ty = format!("cricket_msgs/msg/{stem}");
        let def = definition_of(&ty).unwrap_or_else(|| panic!("{} has no Rust type", p.display()));
        let text = std::fs::read_to_string(&p).unwrap();
        assert!(def.starts_with(text.trim_end()), "{ty}: definition is not the file's text");
        assert!(cmake.contains(&format!("\"msg/{stem}.msg\"")), "msg/{stem}.msg not in CMakeLists.txt");
        n += 1;
    }
    assert_eq!(n, 7);
}

#[test]
fn full_definition_lists_each_nested_type_once_in_rosbag2_form() {
    let d = nav_msgs::Odometry::full_definition();
    let sep = "=".repeat(80);
    let sections: Vec<&str> = d.split(&format!("{sep}\n")).collect();
    let heads: Vec<&str> = sections[1..].iter().map(|s| s.lines().next().unwrap()).collect();
    assert_eq!(
        heads,
        vec![
            "MSG: std_msgs/Header",
            "MSG: builtin_interfaces/Time",
            "MSG: geometry_msgs/PoseWithCovariance",
            "MSG: geometry_msgs/Pose",
            "MSG: geometry_msgs/Point",
            "MSG: geometry_msgs/Quaternion",
            "MSG: geometry_msgs/TwistWithCovariance",
            "MSG: geometry_msgs/Twist",
            "MSG: geometry_msgs/Vector3",
        ]
    );
    assert_eq!(definition_of("nav_msgs/Odometry"), Some(d));
}
