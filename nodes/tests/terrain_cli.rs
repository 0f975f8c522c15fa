//! Terrain friction on the command line (issue 21), as a user runs it: bad values are refused
//! with one line before anything runs, the rolling study's JSON rows carry the friction and
//! the outcome, and the decision map's shards fill CSVs that merge, and resume skips what
//! is done.
use std::path::PathBuf;
use std::process::Command;

fn cricket() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cricket"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cricket-terrain-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn bad_friction_and_shards_are_refused_with_one_line() {
    let dir = scratch("bad");
    let nodes = dir.join("no-nodes");
    std::fs::create_dir_all(&nodes).unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["sim", "rolling-study", "--friction", "nan"], "friction"),
        (vec!["sim", "rolling-study", "--step-friction=-0.5"], "sim.step.friction"),
        (vec!["negotiate", "--step-height", "1ht", "--floor-friction", "inf"], "sim.floor_friction"),
        (vec!["calibrate", "--heights", "1ht", "--friction=-1"], "friction"),
        (vec!["decision-map", "--shard", "3/2"], "shard"),
        (vec!["decision-map", "--frictions", "0.6,nan"], "--frictions"),
        (vec!["sim", "rolling-study", "--friction", "0.9", "--floor-friction", "0.8"], "cannot be used with"),
    ];
    for (args, want) in cases {
        let out = cricket().args(&args).env("CRICKET_NODE_DIR", &nodes).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: want `{want}` in {err}");
        assert!(!err.contains("cannot start") && !err.contains("panicked"), "{args:?}: {err}");
        if !(want.contains("cannot be used") || want == "shard") {
            // clap's parse errors add a usage hint; ours are one line.
            assert_eq!(err.trim().lines().count(), 1, "{args:?}: one line: {err}");
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}

fn rolling_row(mu: &str) -> serde_json::Value {
    let out = cricket().args(["sim", "rolling-study", "--heights", "1", "--json", "--friction", mu]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let rows: Vec<serde_json::Value> = text.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(rows.len(), 1, "{text}");
    rows[0].clone()
}

/// More grip climbs where less cannot: at 0.6 the front tracks stall at an h_t riser, at 1.5
/// the robot gets up. The rows name the friction they ran with, and a climb says how far
/// the legs were pushed from home.
#[test]
fn rolling_rows_carry_the_friction_and_the_pair_that_stalled() {
    let low = rolling_row("0.6");
    assert_eq!(low["friction"], 0.6);
    assert_eq!((low["floor_friction"].as_f64(), low["step_friction"].as_f64()), (Some(0.6), Some(0.6)));
    assert_eq!(low["height_m"], 0.098);
    assert_eq!(low["climbed"], false, "{low}");
    assert_eq!(low["stalled_pair"], "front", "{low}");
    let high = rolling_row("1.5");
    assert_eq!(high["climbed"], true, "{high}");
    assert!(high["stalled_pair"].is_null(), "{high}");
    let dev = high["max_leg_deviation_rad"].as_f64().unwrap();
    assert_eq!(high["legs_left_home"].as_bool().unwrap(), dev > 0.05, "{high}");
}

fn csv_rows(p: &std::path::Path) -> Vec<String> {
    std::fs::read_to_string(p).unwrap().lines().skip(1).map(str::to_string).collect()
}

/// Two shards of a one-cell map (4 h_t at friction 0.6: the stall is "cannot negotiate"
/// within 10 s of sim) each run one of the cell's two negotiations; merged they are the
/// whole map; resumed from the merged CSV nothing runs again.
#[test]
fn decision_map_shards_merge_and_resume() {
    let dir = scratch("map");
    let grid = ["decision-map", "--heights", "4", "--frictions", "0.6", "--quiet"];
    let mut shard_csvs = vec![];
    for (i, mode) in [(1, "transition"), (2, "rolling_only")] {
        let csv = dir.join(format!("shard{i}.csv"));
        let out = cricket()
            .args(grid)
            .args(["--shard", &format!("{i}/2"), "--csv"])
            .arg(&csv)
            .arg("--plot")
            .arg(dir.join(format!("s{i}.png")))
            .output()
            .unwrap();
        assert!(out.status.success(), "shard {i}: {}", String::from_utf8_lossy(&out.stderr));
        let rows = csv_rows(&csv);
        assert_eq!(rows.len(), 1, "shard {i}: {rows:?}");
        assert!(rows[0].starts_with(&format!("4.0,0.6,{mode},")), "shard {i}: {rows:?}");
        shard_csvs.push(csv);
    }
    let merged = dir.join("map.csv");
    let plot = dir.join("map.png");
    let out = cricket().args(grid).arg("--csv").arg(&merged).arg("--plot").arg(&plot).arg("--merge").args(&shard_csvs).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(csv_rows(&merged).len(), 2);
    assert!(String::from_utf8_lossy(&out.stdout).contains("| 0.6 | stalled, no gait |"), "{}", String::from_utf8_lossy(&out.stdout));
    for p in [plot.clone(), dir.join("map_saved.png")] {
        assert!(std::fs::read(&p).unwrap().starts_with(b"\x89PNG"), "{}", p.display());
    }
    let out = cricket().args(grid).arg("--csv").arg(&merged).arg("--plot").arg(&plot).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && err.contains("0 to run, 2 already in"), "{err}");
    assert_eq!(csv_rows(&merged).len(), 2, "nothing ran again");
    let _ = std::fs::remove_dir_all(dir);
}
