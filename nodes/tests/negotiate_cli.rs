//! `cricket negotiate` as a user runs it: bad input is refused before any node starts, and
//! a node that dies mid-run is named, gives its own exit status, and leaves no process
//! behind. Stand-in nodes (shell scripts in `CRICKET_NODE_DIR`) play the sim, energy
//! monitor and gait; the transition node is the real binary (one test has a stand-in for it
//! too, to read the arguments it is given). Two runs use the four real
//! nodes: the repeatability check and a whole 2 h_t negotiation.
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

fn cricket() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cricket"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cricket-negotiate-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn table(dir: &Path) -> PathBuf {
    let p = dir.join("thresholds.yaml");
    std::fs::write(
        &p,
        "/**:\n  ros__parameters:\n    thresholds:\n      method: test\n      heights_m: [0.098, 0.392]\n      \
         whole_body_energy_j: [800.0, 900.0]\n      whole_body_duration_s: [36.0, 42.0]\n      \
         whole_body_min_margin_m: [0.02, 0.02]\n      rear_body_energy_j: [300.0, 350.0]\n      \
         rear_body_duration_s: [15.0, 18.0]\n      rear_body_min_margin_m: [0.02, 0.02]\n",
    )
    .unwrap();
    p
}

fn alive(pid: i32) -> bool {
    // Zombies count as gone: look at the state in /proc.
    match std::fs::read_to_string(format!("/proc/{pid}/stat")) {
        Err(_) => false,
        Ok(s) => !s.split(") ").nth(1).is_some_and(|r| r.starts_with('Z')),
    }
}

#[test]
fn bad_input_is_refused_before_anything_starts() {
    let dir = scratch("bad");
    let t = table(&dir);
    // An empty node dir: if anything tried to start, the error would be "cannot start".
    let nodes = dir.join("no-nodes");
    std::fs::create_dir_all(&nodes).unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["--step-height".into(), "5ht".into(), "--thresholds".into(), t.display().to_string()], "outside the thresholds table"),
        (vec!["--step-height".into(), "0.05".into(), "--thresholds".into(), t.display().to_string()], "outside the thresholds table"),
        (vec!["--step-height".into(), "two".into(), "--thresholds".into(), t.display().to_string()], "is not metres"),
        (vec!["--step-height".into(), "2ht".into(), "--thresholds".into(), dir.join("none.yaml").display().to_string()], "none.yaml"),
        (vec!["--step-height".into(), "2ht".into(), "--thresholds".into(), dir.display().to_string()], "thresholds file"),
    ];
    for (args, want) in cases {
        let out = cricket().arg("negotiate").args(&args).env("CRICKET_NODE_DIR", &nodes).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.starts_with("error: ") && err.contains(want), "{args:?}: want `{want}` in {err}");
        assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
        assert!(!err.contains("cannot start"), "nothing may start: {err}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_node_dying_is_named_and_nothing_is_left_behind() {
    let dir = scratch("die");
    let t = table(&dir);
    let nodes = dir.join("nodes");
    std::fs::create_dir_all(&nodes).unwrap();
    let script = |name: &str, body: &str| {
        let p = nodes.join(name);
        std::fs::write(&p, format!("#!/bin/sh\necho $$ > {}/{name}.pid\n{body}\n", dir.display())).unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
    };
    script("cricket_sim", "exec sleep 60");
    script("cricket_energy_monitor", "exec sleep 60");
    // Dies once the sim runs.
    let sim_pid = dir.join("cricket_sim.pid");
    script(
        "cricket_gait",
        &format!(
            "while [ ! -f {} ]; do sleep 0.05; done; sleep 0.5; echo 'gait: joint limit table corrupt' >&2; exit 9",
            sim_pid.display()
        ),
    );
    std::os::unix::fs::symlink(Path::new(env!("CARGO_BIN_EXE_cricket_transition")), nodes.join("cricket_transition")).unwrap();
    let out = cricket()
        .args(["negotiate", "--step-height", "2ht", "--json", "--thresholds"])
        .arg(&t)
        .arg("--plot")
        .arg(dir.join("p.png"))
        .arg("--record")
        .arg(dir.join("bag"))
        .env("CRICKET_NODE_DIR", &nodes)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(4), "stderr: {err}\nstdout: {stdout}");
    assert!(err.contains("cricket_gait exited") && err.contains("joint limit table corrupt"), "{err}");
    // The nodes' logs are kept after a failure, and named.
    let logs = err.lines().find_map(|l| l.strip_prefix("node logs: ")).unwrap_or_else(|| panic!("no log directory named: {err}"));
    let gait_log = std::fs::read_to_string(Path::new(logs).join("cricket_gait.log")).unwrap();
    assert!(gait_log.contains("joint limit table corrupt"), "{gait_log}");
    let _ = std::fs::remove_dir_all(logs);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).expect("one JSON object");
    assert_eq!(v["succeeded"], false);
    assert_eq!(v["transitioned"], false);
    assert!((v["step_height"].as_f64().unwrap() - 0.196).abs() < 1e-12);
    // T_wb interpolated a third of the way from 0.098 m to 0.392 m.
    assert!((v["t_wb_j"].as_f64().unwrap() - (800.0 + 100.0 / 3.0)).abs() < 1e-9, "{v}");
    assert_eq!(v["bag"].as_str(), Some(dir.join("bag").display().to_string().as_str()));
    // The recorder was stopped last and properly: the bag is readable and holds the mode
    // the transition node published before the gait node died.
    let info = cricket().args(["bag", "info", "--json"]).arg(dir.join("bag")).output().unwrap();
    let info_text = String::from_utf8_lossy(&info.stdout);
    assert!(info.status.success(), "{}", String::from_utf8_lossy(&info.stderr));
    assert!(info_text.contains("/locomotion_mode"), "{info_text}");
    std::thread::sleep(Duration::from_millis(100));
    for n in ["cricket_sim", "cricket_energy_monitor", "cricket_gait"] {
        let pid: i32 = std::fs::read_to_string(dir.join(format!("{n}.pid"))).unwrap().trim().parse().unwrap();
        assert!(!alive(pid), "{n} (pid {pid}) left behind");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn predicted_thresholds_are_asked_for_the_terrain_the_sim_is_given() {
    // A stand-in transition node writes the arguments it was started with and dies; the
    // prediction must be asked for the friction given to the sim.
    let dir = scratch("predfric");
    let nodes = dir.join("nodes");
    std::fs::create_dir_all(&nodes).unwrap();
    let args = dir.join("transition.args");
    for (name, body) in [
        ("cricket_sim", "exec sleep 60".to_string()),
        ("cricket_energy_monitor", "exec sleep 60".to_string()),
        ("cricket_gait", "exec sleep 60".to_string()),
        ("cricket_transition", format!("echo \"$@\" > {}; exit 9", args.display())),
    ] {
        let p = nodes.join(name);
        std::fs::write(&p, format!("#!/bin/sh\necho $$ > {}/{name}.pid\n{body}\n", dir.display())).unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let out = cricket()
        .args(["negotiate", "--step-height", "ht", "--thresholds", "predicted", "--friction", "0.6", "--no-figures"])
        .env("CRICKET_NODE_DIR", &nodes)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "{err}");
    assert!(err.contains("cricket_transition exited"), "{err}");
    let given = std::fs::read_to_string(&args).unwrap();
    assert!(given.contains("thresholds_source:=predicted") && given.contains("prediction_friction:=[0.6, 0.6]"), "{given}");
    if let Some(logs) = err.lines().find_map(|l| l.strip_prefix("node logs: ")) {
        let _ = std::fs::remove_dir_all(logs);
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn ctrl_c_stops_every_node() {
    let dir = scratch("int");
    let t = table(&dir);
    let nodes = dir.join("nodes");
    std::fs::create_dir_all(&nodes).unwrap();
    for name in ["cricket_sim", "cricket_energy_monitor", "cricket_gait"] {
        let p = nodes.join(name);
        std::fs::write(&p, format!("#!/bin/sh\necho $$ > {}/{name}.pid\nexec sleep 60\n", dir.display())).unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    std::os::unix::fs::symlink(Path::new(env!("CARGO_BIN_EXE_cricket_transition")), nodes.join("cricket_transition")).unwrap();
    let child = cricket()
        .args(["negotiate", "--step-height", "0.2", "--thresholds"])
        .arg(&t)
        .arg("--plot")
        .arg(dir.join("p.png"))
        .env("CRICKET_NODE_DIR", &nodes)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the stand-ins run, then interrupt as a terminal would.
    let t0 = std::time::Instant::now();
    while !dir.join("cricket_sim.pid").exists() {
        assert!(t0.elapsed() < Duration::from_secs(10));
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300));
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) };
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(err.contains("error: interrupted"), "{err}");
    for n in ["cricket_sim", "cricket_energy_monitor", "cricket_gait"] {
        let pid: i32 = std::fs::read_to_string(dir.join(format!("{n}.pid"))).unwrap().trim().parse().unwrap();
        assert!(!alive(pid), "{n} (pid {pid}) left behind");
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// The real graph (sim, energy monitor, gait, transition as processes) in lockstep, twice
/// on the same input: every number of the summary and the mode timeline must be identical
/// (issue 5: "two runs with the same inputs give identical outputs"): a node acting on a
/// message at its arrival instead of on its period, or an event taken out of turn across
/// topics, shows here as a different energy or stall distance (README, "Lockstep
/// repeatability", has the runs that did). Rolling only, so the run is short (the robot
/// stalls against the h_t riser: 10 s without progress after the first touch, ~11.5 s of
/// sim).
#[test]
fn two_lockstep_runs_give_identical_summaries() {
    let dir = scratch("repeat");
    let t = table(&dir);
    let run = |k: usize| -> serde_json::Value {
        let out = cricket()
            .args(["negotiate", "--step-height", "1ht", "--no-transition", "--json", "--thresholds"])
            .arg(&t)
            .arg("--plot")
            .arg(dir.join(format!("p{k}.png")))
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        let err = String::from_utf8_lossy(&out.stderr);
        // Exit 1: the rolling-only negotiation of h_t fails (stalls), as the thesis's rolling
        // at low steps with the rear tracks against the riser; what matters is that it repeats.
        assert!(out.status.code().is_some_and(|c| c == 0 || c == 1), "run {k}: {err}\n{stdout}");
        serde_json::from_str(stdout.trim()).unwrap_or_else(|e| panic!("run {k}: not one JSON object ({e}): {stdout}"))
    };
    let (a, b) = (run(0), run(1));
    // The wall-clock figures differ by nature; everything else is the sim's.
    let strip = |v: &serde_json::Value| {
        let mut v = v.clone();
        let o = v.as_object_mut().unwrap();
        for k in ["wall_time_s", "real_time_factor"] {
            assert!(o.remove(k).is_some(), "{k} in the summary");
        }
        // The filmstrip's poses come best effort (a lost /tf moves a panel to the next pose):
        // its panels' instants and labels must repeat, not which pose each one found.
        for p in o.get_mut("filmstrip_panels").and_then(|p| p.as_array_mut()).into_iter().flatten() {
            p.as_object_mut().map(|p| p.remove("pose_t_s"));
        }
        v
    };
    assert!(a["total_energy_j"].as_f64().unwrap() > 100.0, "the robot rolled and drew energy: {a}");
    assert!(a["timeline"].as_array().unwrap().len() >= 2, "a mode change was seen: {a}");
    assert_eq!(strip(&a), strip(&b), "two lockstep runs with the same inputs differ");
    let _ = std::fs::remove_dir_all(dir);
}

/// The whole graph (the real four nodes, lockstep) over a step of 2 h_t with the
/// repository's calibrated thresholds: the rule switches to the whole-body gait, the gait
/// node re-plans the rest of the walk from the measured state before phase 2's last rear
/// pair (`locomotion::gait::Walk`) and the robot ends on the top, rolling. Walked open loop
/// from the state after the push, the robot slid 7.6 mm towards the riser by phase 3 and the
/// gait stopped at 91 % (a rear track caught the step edge); this run failed that way before
/// the re-plan. About a minute of wall time.
#[test]
fn two_track_heights_are_negotiated_by_the_whole_body_gait() {
    let dir = scratch("2ht");
    let out = cricket()
        .args(["negotiate", "--step-height", "2ht", "--json", "--plot"])
        .arg(dir.join("2ht.png"))
        .arg("--filmstrip")
        .arg(dir.join("strip.png"))
        .arg("--record")
        .arg(dir.join("bag"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}\n{stdout}");
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|e| panic!("not one JSON object ({e}): {stdout}"));
    assert_eq!(v["succeeded"], true, "{v}");
    assert_eq!(v["trigger"], "whole_body", "{v}");
    let modes: Vec<&str> = v["timeline"].as_array().unwrap().iter().map(|m| m["mode"].as_str().unwrap()).collect();
    assert_eq!(modes, ["rolling", "preparing", "walking", "rolling"], "{v}");
    // Walking drew energy beyond the switch point, and the threshold is the calibrated one.
    let (e_rw, t_wb) = (v["e_rw_j"].as_f64().unwrap(), v["t_wb_j"].as_f64().unwrap());
    assert!(t_wb > 1000.0 && e_rw > 1.5 * t_wb, "E_Rw {e_rw} J, T_wb {t_wb} J");

    // The filmstrip (issue 18): a panel at each mode change, milestone and move end, in
    // time order, and `bag render` draws the same panels from the recorded bag (live the
    // topics arrive in any order and the poses best effort; the bag is in log order).
    let live = v["filmstrip_panels"].as_array().unwrap_or_else(|| panic!("no filmstrip_panels: {v}"));
    assert!(std::fs::metadata(dir.join("strip.png")).is_ok_and(|m| m.len() > 10_000));
    let labels = |ps: &[serde_json::Value]| -> Vec<(String, f64)> {
        ps.iter().map(|p| (p["label"].as_str().unwrap().to_string(), p["t_s"].as_f64().unwrap())).collect()
    };
    let live_l = labels(live);
    let ends = live_l.iter().filter(|(l, _)| l.starts_with("end of: ")).count();
    assert!(ends >= 11, "{ends} move ends: {live_l:?}");
    assert!(live_l.windows(2).all(|w| w[0].1 <= w[1].1), "{live_l:?}");
    let firsts: Vec<&str> = live_l.iter().map(|(l, _)| l.as_str()).filter(|l| !l.starts_with("end of")).collect();
    assert_eq!(
        firsts,
        [
            "rolling",
            "front tracks reach the step",
            "preparing (whole_body)",
            "walking (whole_body)",
            "rear tracks reach the step",
            "on top of the step",
            "rolling"
        ],
        "{live_l:?}"
    );
    let r = cricket().args(["bag", "render", "--json", "--out"]).arg(dir.join("strip_bag.png")).arg(dir.join("bag")).output().unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let rv: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    let bag_l = labels(rv["panels"].as_array().unwrap());
    assert_eq!(bag_l, live_l);
    // Each panel's pose is the first at or after its mark, in both. The poses are best effort,
    // so the first ones may reach the recorder and the supervisor differently (seen: 0.0 live,
    // 0.45 s in the bag); after the first second both have every pose.
    for (a, b) in live.iter().zip(rv["panels"].as_array().unwrap()) {
        let t = a["t_s"].as_f64().unwrap();
        let (pa, pb) = (a["pose_t_s"].as_f64().unwrap(), b["pose_t_s"].as_f64().unwrap());
        for p in [pa, pb] {
            assert!(p >= t - 1e-6 && p - t <= 1.0, "pose {p} s for the mark at {t} s: {a} vs {b}");
        }
        if t > 1.0 {
            assert!((pa - pb).abs() <= 0.05, "{a} vs {b}");
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}
