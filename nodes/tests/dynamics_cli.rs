//! `cricket dynamics`: the command-line contract, run as a user runs it.
mod common;
use common::cricket;

use locomotion::model::{RobotModel, default_urdf_path};
use serde_json::{Value, json};

fn ok(sub: &str, state: &Value) -> Value {
    let r = cricket(&["dynamics", sub, "--input", "-"], &state.to_string());
    assert_eq!(r.code, 0, "stderr: {}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

fn movable() -> Vec<String> {
    let model = RobotModel::from_urdf_file(&default_urdf_path()).unwrap();
    model.movable_joints().iter().map(|j| j.name.clone()).collect()
}

#[test]
fn inverse_then_forward_round_trips_and_lists_every_joint() {
    let names = movable();
    assert_eq!(names.len(), 20, "4 legs x (4 D-H joints + track)");
    let mut q = serde_json::Map::new();
    let mut qd = serde_json::Map::new();
    let mut qdd = serde_json::Map::new();
    for (i, n) in names.iter().enumerate() {
        let x = i as f64;
        q.insert(n.clone(), json!(0.3 * (x * 1.3).sin()));
        qd.insert(n.clone(), json!(0.5 * (x * 0.7).cos()));
        if i % 3 != 0 {
            qdd.insert(n.clone(), json!(2.0 * (x * 2.1).sin())); // others left out: zero
        }
    }
    let state = json!({"q": q, "qd": qd, "qdd": qdd});
    let tau = ok("inverse", &state)["tau"].clone();
    let tau = tau.as_object().unwrap();
    assert_eq!(tau.len(), names.len());
    for n in &names {
        assert!(tau[n].as_f64().unwrap().is_finite(), "{n}");
    }
    let back = ok("forward", &json!({"q": q, "qd": qd, "tau": tau}))["qdd"].clone();
    for n in &names {
        let want = qdd.get(n).and_then(Value::as_f64).unwrap_or(0.0);
        let got = back[n].as_f64().unwrap();
        assert!((got - want).abs() < 1e-9, "{n}: {got} vs {want}");
    }
}

#[test]
fn mass_matrix_is_block_diagonal_symmetric_and_ordered_like_the_urdf() {
    let names = movable();
    let out = ok("mass-matrix", &json!({"q": {"FL_knee": 0.4, "RR_ankle": -1.0}}));
    let joints: Vec<String> = serde_json::from_value(out["joints"].clone()).unwrap();
    assert_eq!(joints, names);
    let m: Vec<Vec<f64>> = serde_json::from_value(out["M"].clone()).unwrap();
    assert_eq!(m.len(), names.len());
    for i in 0..m.len() {
        assert_eq!(m[i].len(), names.len());
        assert!(m[i][i] > 0.0);
        for j in 0..m.len() {
            assert!((m[i][j] - m[j][i]).abs() <= 1e-15 * m[i][i].max(m[j][j]));
            if names[i][..2] != names[j][..2] {
                assert_eq!(m[i][j], 0.0, "legs {} and {} coupled", names[i], names[j]);
            }
        }
    }
}

#[test]
fn gravity_default_and_override_and_arrays() {
    // Without gravity and at rest nothing needs torque; with the default every leg's
    // shoulder joints carry its weight.
    let zero = json!({"q": {}, "qd": {}, "qdd": {}, "gravity": [0.0, 0.0, 0.0]});
    let rest = json!({"q": {}, "qd": {}, "qdd": {}});
    let explicit = json!({"q": {}, "qd": {}, "qdd": {}, "gravity": [0.0, 0.0, -9.81]});
    let out = ok("inverse", &json!([zero, rest, explicit]));
    let arr = out.as_array().unwrap();
    assert_eq!(arr.len(), 3);
    assert!(arr[0]["tau"].as_object().unwrap().values().all(|v| v.as_f64().unwrap() == 0.0));
    assert!(arr[1]["tau"].as_object().unwrap().values().any(|v| v.as_f64().unwrap().abs() > 1.0));
    assert_eq!(arr[1], arr[2], "default gravity is (0, 0, -9.81)");
    // Gravity is linear in ID at rest: doubling it doubles every torque.
    let double = ok("inverse", &json!({"q": {}, "qd": {}, "qdd": {}, "gravity": [0.0, 0.0, -19.62]}));
    for (k, v) in arr[1]["tau"].as_object().unwrap() {
        let d = double["tau"][k].as_f64().unwrap();
        assert!((d - 2.0 * v.as_f64().unwrap()).abs() < 1e-12 * (1.0 + d.abs()));
    }
}

#[test]
fn input_from_a_file_and_an_explicit_urdf() {
    let dir = std::env::temp_dir().join(format!("cricket-dyn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("state.json");
    std::fs::write(&file, r#"{"q": {"FR_knee": 0.2}}"#).unwrap();
    let urdf = default_urdf_path();
    let r = cricket(&["dynamics", "mass-matrix", "--urdf", urdf.to_str().unwrap(), "--input", file.to_str().unwrap()], "");
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["joints"].as_array().unwrap().len(), 20);
    std::fs::remove_dir_all(&dir).ok();
}

fn fails(args: &[&str], stdin: &str, expect: &str) {
    let r = cricket(args, stdin);
    assert_eq!(r.code, 2, "stdout {} stderr {}", r.stdout, r.stderr);
    assert!(r.stdout.is_empty(), "{}", r.stdout);
    assert_eq!(r.stderr.lines().count(), 1, "one line: {}", r.stderr);
    assert!(r.stderr.starts_with("error: "), "{}", r.stderr);
    assert!(r.stderr.contains(expect), "`{expect}` not in {}", r.stderr);
    assert!(!r.stderr.contains("panicked"));
}

#[test]
fn bad_input_is_one_line_and_exit_status_2() {
    let inv = ["dynamics", "inverse", "--input", "-"];
    fails(&inv, r#"{"q": {"FL_elbow": 1}, "qd": {}, "qdd": {}}"#, "unknown joint `FL_elbow`");
    fails(&inv, r#"{"q": {}, "qd": {}}"#, "missing field `qdd`");
    fails(&["dynamics", "forward", "--input", "-"], r#"{"q": {}, "qd": {}, "qdd": {}}"#, "missing field `tau`");
    fails(&["dynamics", "mass-matrix", "--input", "-"], r#"{"qd": {}}"#, "missing field `q`");
    fails(&inv, r#"{"q": {"FL_knee": NaN}, "qd": {}, "qdd": {}}"#, "NaN");
    fails(&inv, r#"{"q": {"FL_knee": "1"}, "qd": {}, "qdd": {}}"#, "finite number");
    fails(&inv, r#"{"q": {}, "qd": {}, "qdd": {}, "gravity": [0, 0]}"#, "gravity");
    fails(&inv, r#"{"q": {}, "qd": {}, "qdd": {}, "qdot": {}}"#, "unknown field `qdot`");
    fails(&inv, r#"[{"q": {}, "qd": {}, "qdd": {}}, {"q": {}}]"#, "state 1: missing field `qd`");
    fails(&inv, "", "not valid JSON");
    fails(&["dynamics", "inverse", "--input", "/nonexistent/state.json"], "", "cannot read state file");
    let dir = std::env::temp_dir().join(format!("cricket-dyn-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let broken = dir.join("broken.urdf");
    std::fs::write(&broken, "<robot name=\"x\"><link name=\"a\">").unwrap();
    fails(&["dynamics", "inverse", "--urdf", broken.to_str().unwrap(), "--input", "-"], "{}", "cannot load URDF");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn every_subcommand_has_help() {
    for sub in ["inverse", "forward", "mass-matrix"] {
        let r = cricket(&["dynamics", sub, "--help"], "");
        assert_eq!(r.code, 0);
        assert!(r.stdout.contains("--input") && r.stdout.contains("--urdf"), "{}", r.stdout);
    }
}

#[test]
fn a_pendulum_urdf_needs_m_g_l_sin_q() {
    // Bob of 2 kg at 0.5 m below a joint about y (inertial origin), tiny own inertia:
    // τ = m g l sin q + (m l² + I) q̈, and forward gives back q̈.
    let dir = std::env::temp_dir().join(format!("cricket-dyn-pend-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("pendulum.urdf");
    std::fs::write(
        &urdf,
        r#"<robot name="pendulum"><link name="base"/>
        <link name="bob"><inertial><origin xyz="0 0 -0.5"/><mass value="2"/>
        <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
        <joint name="swing" type="revolute"><parent link="base"/><child link="bob"/><axis xyz="0 1 0"/>
        <limit lower="-3" upper="3" effort="100" velocity="10"/></joint></robot>"#,
    )
    .unwrap();
    let (q, qdd) = (0.3_f64, 1.5);
    let state = json!({"q": {"swing": q}, "qd": {"swing": 0.7}, "qdd": {"swing": qdd}});
    let r = cricket(&["dynamics", "inverse", "--urdf", urdf.to_str().unwrap(), "--input", "-"], &state.to_string());
    assert_eq!(r.code, 0, "{}", r.stderr);
    let tau = serde_json::from_str::<Value>(&r.stdout).unwrap()["tau"]["swing"].as_f64().unwrap();
    let expect = 2.0 * 9.81 * 0.5 * q.sin() + (2.0 * 0.25 + 0.001) * qdd;
    assert!((tau - expect).abs() < 1e-12, "{tau} vs {expect}");
    let state = json!({"q": {"swing": q}, "qd": {"swing": 0.7}, "tau": {"swing": tau}});
    let r = cricket(&["dynamics", "forward", "--urdf", urdf.to_str().unwrap(), "--input", "-"], &state.to_string());
    let back = serde_json::from_str::<Value>(&r.stdout).unwrap()["qdd"]["swing"].as_f64().unwrap();
    assert!((back - qdd).abs() < 1e-12);
    std::fs::remove_dir_all(&dir).ok();
}
