//! `cricket kinematics fk|ik` and `cricket model`: the command-line contract, run as a user
//! runs it, checked against the library's URDF chain (a route the CLI's D-H output is not
//! computed by).
mod common;
use common::cricket;

use locomotion::kinematics::chain_fk::ChainFk;
use locomotion::model::{Leg, RobotModel, default_urdf_path};
use nalgebra::Isometry3;
use serde_json::{Value, json};

fn ok(args: &[&str], input: &Value) -> Value {
    let r = cricket(args, &input.to_string());
    assert_eq!(r.code, 0, "stderr: {}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

fn fails(args: &[&str], input: &str, needle: &str) {
    let r = cricket(args, input);
    assert_eq!(r.code, 2, "stdout {} stderr {}", r.stdout, r.stderr);
    assert!(r.stdout.is_empty());
    assert_eq!(r.stderr.lines().count(), 1, "one line: {}", r.stderr);
    assert!(r.stderr.starts_with("error: ") && r.stderr.contains(needle), "{}", r.stderr);
    assert!(!r.stderr.contains("panicked"));
}

fn urdf_tip(leg: Leg, q: [f64; 5]) -> [f64; 3] {
    let m = RobotModel::from_urdf_file(&default_urdf_path()).unwrap();
    let chain = m.leg(leg).unwrap();
    let mut fk = ChainFk::new(&chain);
    let t = fk.compute(&chain, &Isometry3::identity(), &q).unwrap()[4].translation.vector;
    [t.x, t.y, t.z]
}

fn vec3(v: &Value) -> [f64; 3] {
    let a = v.as_array().unwrap();
    [0, 1, 2].map(|i| a[i].as_f64().unwrap())
}

#[test]
fn fk_and_ik_round_trip_through_the_command_line() {
    let q = [0.2, -0.9, 1.1, -1.0];
    for leg in ["FL", "RR"] {
        let l: Leg = leg.parse().unwrap();
        let names = l.dh_joint_names();
        let qmap: serde_json::Map<String, Value> = names.iter().zip(q).map(|(n, v)| (n.clone(), json!(v))).collect();
        let out = ok(&["kinematics", "fk", "--leg", leg, "--input", "-"], &json!({"q": qmap}));
        let p = vec3(&out["position"]);
        let want = urdf_tip(l, [q[0], q[1], q[2], q[3], 0.0]);
        for k in 0..3 {
            assert!((p[k] - want[k]).abs() < 1e-9, "{leg}: {p:?} vs {want:?}");
        }
        assert!(out["dh_urdf_difference_m"].as_f64().unwrap() < 1e-9);
        // Back through ik with the ankle case at this ankle value, seeded at the pose.
        let ik = ok(
            &["kinematics", "ik", "--leg", leg, "--input", "-"],
            &json!({"target": p, "case": "fixed-ankle", "ankle": q[3], "seed": qmap}),
        );
        let sols = ik["solutions"].as_array().unwrap();
        assert_eq!(sols.len(), 4, "{ik}");
        for s in sols {
            assert!(s["position_error_m"].as_f64().unwrap() < 1e-9);
        }
        let chosen = &ik["chosen"]["q"];
        for (n, v) in names.iter().zip(q) {
            assert!((chosen[n].as_f64().unwrap() - v).abs() < 1e-9, "{n}: {ik}");
        }
        // And through the track-slope case at this pose's track slope (body level: up = z;
        // the track direction is frame 5's x, column 0 of the rotation).
        let rise = -out["rotation"][2][0].as_f64().unwrap();
        let ik = ok(
            &["kinematics", "ik", "--leg", leg, "--input", "-"],
            &json!({"target": p, "case": "track-slope", "rise": rise, "seed": qmap}),
        );
        let sols = ik["solutions"].as_array().unwrap();
        assert!((2..=8).contains(&sols.len()), "{ik}");
        assert!(sols.iter().all(|s| s["position_error_m"].as_f64().unwrap() < 1e-9), "{ik}");
        for (n, v) in names.iter().zip(q) {
            assert!((ik["chosen"]["q"][n].as_f64().unwrap() - v).abs() < 1e-9, "{n}: {ik}");
        }
    }
    // Arrays in, arrays out; the default URDF equals an explicit --urdf.
    let urdf = default_urdf_path();
    let arr = ok(
        &["kinematics", "fk", "--leg", "FR", "--urdf", urdf.to_str().unwrap(), "--input", "-"],
        &json!([{"q": {}}, {"q": {"FR_knee": 0.5}}]),
    );
    assert_eq!(arr.as_array().unwrap().len(), 2);
    let p0 = vec3(&arr[0]["position"]);
    let want = urdf_tip(Leg::FR, [0.0; 5]);
    assert!((0..3).all(|k| (p0[k] - want[k]).abs() < 1e-9));
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    let fk = ["kinematics", "fk", "--leg", "FL", "--input", "-"];
    fails(&fk, r#"{"q": {"FL_elbow": 1}}"#, "unknown joint `FL_elbow`");
    fails(&fk, r#"{"q": {"FR_knee": 1}}"#, "unknown joint `FR_knee`");
    fails(&fk, r#"{"x": 1}"#, "unknown field `x`");
    fails(&fk, r#"{}"#, "missing field `q`");
    fails(&fk, r#"{"q": {"FL_knee": NaN}}"#, "not JSON");
    fails(&fk, r#"{"q": {"FL_knee": "a"}}"#, "finite number");
    let ik = ["kinematics", "ik", "--leg", "FL", "--input", "-"];
    fails(&ik, r#"{"case": "fixed-ankle"}"#, "missing field `target`");
    fails(&ik, r#"{"target": [5, 0, 0]}"#, "out of the leg's workspace");
    fails(&ik, r#"{"target": [0.5, 0.2, -0.3], "case": "sideways"}"#, "unknown case");
    fails(&ik, r#"{"target": [0.5, 0.2, -0.3], "case": "zero-abduction"}"#, "abduction 0");
    fails(&ik, r#"{"target": [0.5, 0.2, -0.3], "case": "track-slope", "rise": 2}"#, "no track direction");
    fails(&ik, r#"{"target": [0.5, 0.2, -0.3], "case": "track-slope", "ankle": 0}"#, "takes `up` and `rise`");
    // Straight up above the shoulder at full stretch: reachable only beyond the limits.
    let up = urdf_tip(Leg::FL, [0.0, -std::f64::consts::PI, 0.0, -std::f64::consts::FRAC_PI_2, 0.0]);
    fails(&ik, &json!({"target": up}).to_string(), "joint limits");
    // A broken URDF.
    let dir = std::env::temp_dir().join(format!("cricket_kin_cli_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let broken = dir.join("broken.urdf");
    let text = std::fs::read_to_string(default_urdf_path()).unwrap();
    std::fs::write(&broken, &text[..text.len() / 2]).unwrap();
    let b = broken.to_str().unwrap();
    fails(&["kinematics", "fk", "--leg", "FL", "--urdf", b, "--input", "-"], r#"{"q": {}}"#, "cannot load URDF");
    fails(&["model", "--urdf", b], "", "cannot load URDF");
    let missing_link = text.replace("<parent link=\"FL_shank\"/>", "<parent link=\"FL_shin\"/>");
    std::fs::write(&broken, missing_link).unwrap();
    fails(&["model", "--urdf", b], "", "`FL_shin`");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn model_summary_shows_the_model_working() {
    let r = cricket(&["model"], "");
    assert_eq!(r.code, 0, "{}", r.stderr);
    for needle in ["total mass 22.334 kg", "66.7 %", "home pose", "largest difference", "round trip", "stability margin"] {
        assert!(r.stdout.contains(needle), "missing `{needle}` in\n{}", r.stdout);
    }
    // The printed D-H / URDF difference is tiny.
    let line = r.stdout.lines().find(|l| l.contains("largest difference")).unwrap();
    let v: f64 = line.split_whitespace().nth(2).unwrap().parse().unwrap();
    assert!(v < 1e-9, "{line}");
}

/// A reader that stops before the output ends (`cricket ... | head -1`) ends the command
/// quietly, as it ends any Unix tool (SIGPIPE), not with a panic. The reader here closes
/// the pipe before the command writes: 3,000 forward-kinematics results are far more than
/// the pipe buffer, so the write fails whatever the timing.
#[test]
fn a_reader_that_stops_early_ends_the_command_quietly() {
    use std::io::Write;
    use std::os::unix::process::ExitStatusExt;
    use std::process::{Command, Stdio};
    let input = Value::Array((0..3000).map(|_| json!({"q": {}})).collect()).to_string();
    let mut child = Command::new(env!("CARGO_BIN_EXE_cricket"))
        .args(["kinematics", "fk", "--leg", "FL", "--input", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(out.status.signal(), Some(libc::SIGPIPE), "{:?}: {stderr}", out.status);
}
