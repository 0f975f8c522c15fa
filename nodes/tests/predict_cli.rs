//! `cricket predict`: the command-line contract, run as a user runs it, and the prediction
//! held against the independent measurement, the energy `cricket calibrate` measured in the
//! rapier sim (`params/thresholds.yaml`).
mod common;
use common::cricket;

use locomotion::thresholds::ThresholdTable;
use serde_json::Value;

/// Issue 19 aims at 15 %: the h_t prediction is held to it against the sim's measurement,
/// at the sim's friction and at 0.6 (the table calibrated there), and the parts add up. The
/// belts' friction bound makes the prediction lower on the slipperier terrain, as measured.
#[test]
fn the_h_t_prediction_is_within_15_percent_of_the_measured_energy_at_two_frictions() {
    let predict = |friction: Option<&str>| {
        let mut args = vec!["predict", "--step-height", "ht", "--json", "--compare"];
        if let Some(mu) = friction {
            args.extend(["--friction", mu]);
        }
        let r = cricket(&args, "");
        assert_eq!(r.code, 0, "stderr: {}", r.stderr);
        let rows: Vec<Value> = serde_json::from_str(&r.stdout).unwrap();
        assert_eq!(rows.len(), 1);
        rows[0].clone()
    };
    let (row, slippery) = (predict(None), predict(Some("0.6")));
    let params = locomotion::params::default_params_dir();
    for (row, table) in [(&row, params.join("thresholds.yaml")), (&slippery, params.join("thresholds_by_friction/mu0.60.yaml"))] {
        let measured = ThresholdTable::from_file(&table, "/cricket_transition").unwrap().lookup(0.098).unwrap().t_wb_j().unwrap();
        assert_eq!(row["measured_t_wb_j"].as_f64(), Some(measured), "{}", table.display());
        let predicted = row["t_wb_j"].as_f64().unwrap();
        assert!((predicted - measured).abs() < 0.15 * measured, "{}: predicted {predicted} J, measured {measured} J", table.display());
        // The breakdown adds up, the rear part is a part.
        let sum = row["mechanical_j"].as_f64().unwrap() + row["joule_j"].as_f64().unwrap() + row["tracks_j"].as_f64().unwrap();
        assert!((sum - predicted).abs() < 1e-6 * predicted, "{sum} vs {predicted}");
        let rear = row["t_rb_j"].as_f64().unwrap();
        assert!(rear > 0.0 && rear < predicted);
    }
    let tracks = |r: &Value| r["tracks_j"].as_f64().unwrap();
    assert!(tracks(&slippery) < tracks(&row), "{} vs {}", tracks(&slippery), tracks(&row));
    assert_eq!(slippery["joule_j"], row["joule_j"]);
}

#[test]
fn a_step_no_leg_reaches_is_a_clear_error_with_exit_3() {
    let r = cricket(&["predict", "--step-height", "2m"], "");
    assert_eq!(r.code, 3, "stdout: {} stderr: {}", r.stdout, r.stderr);
    assert!(r.stderr.contains("error: cannot predict") && r.stderr.contains("too high"), "{}", r.stderr);
    let r = cricket(&["predict", "--step-height", "abc"], "");
    assert_eq!(r.code, 2);
    assert_eq!(r.stderr.lines().count(), 1, "{}", r.stderr);
}
