//! The summary of a run: the `--json` object, the text, and the energy plot (thesis
//! Fig. 9-6..9-8).
use std::path::Path;

use super::observed::{EnergyPoint, Observed, Outcome};

/// The thresholds a run was decided with [J] (`None`: that gait does not apply), and where
/// they came from (`table` or `predicted`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShownThresholds {
    pub source: &'static str,
    pub t_wb_j: Option<f64>,
    pub t_rb_j: Option<f64>,
}

/// The `--json` object.
pub fn summary_json(
    height_m: f64,
    th: &ShownThresholds,
    o: &Outcome,
    seen: &Observed,
    bag: Option<&Path>,
    wall_s: f64,
) -> serde_json::Value {
    let transitioned = seen.transitioned();
    serde_json::json!({
        "step_height": height_m,
        "transitioned": transitioned,
        "trigger": if transitioned { seen.trigger.map(|t| t.name()) } else { None },
        "succeeded": *o == Outcome::Succeeded,
        "total_energy_j": seen.total_energy_j,
        "e_rw_j": seen.e_rw_j,
        "e_rr_j": seen.e_rr_j,
        "t_wb_j": th.t_wb_j,
        "t_rb_j": th.t_rb_j,
        "thresholds": th.source,
        "duration_s": seen.duration_s(),
        "bag": bag.map(|b| b.display().to_string()),
        "outcome": o.describe(),
        "sim_time_s": seen.sim_time_s,
        "wall_time_s": wall_s,
        "real_time_factor": seen.real_time_factor(),
        "timeline": seen.timeline.iter().map(|e| serde_json::json!({"t_s": e.t_s, "mode": e.mode, "gait": e.gait, "reason": e.reason})).collect::<Vec<_>>(),
    })
}

/// The text summary.
pub fn summary_text(
    height_m: f64,
    th: &ShownThresholds,
    o: &Outcome,
    seen: &Observed,
    bag: Option<&Path>,
    plot: Option<&Path>,
    wall_s: f64,
) -> String {
    let mut s = format!("step {height_m:.4} m: {}\n", o.describe());
    s.push_str("mode timeline (sim time):\n");
    for e in &seen.timeline {
        let g = if e.gait == "none" { String::new() } else { format!(" ({})", e.gait) };
        s.push_str(&format!("  {:>9.3} s  {:<9}{g}  {}\n", e.t_s, e.mode, e.reason));
    }
    let t_rb = th.t_rb_j.map_or("n/a (rear-body gait does not apply)".to_string(), |t| format!("{t:.1} J"));
    let t_wb = th.t_wb_j.map_or("n/a (whole-body gait does not apply)".to_string(), |t| format!("{t:.1} J"));
    s.push_str(&format!("E_Rw {:.1} J   T_wb {t_wb}\n", seen.e_rw_j));
    s.push_str(&format!("E_Rr {:.1} J   T_rb {t_rb}\n", seen.e_rr_j));
    let trig = if seen.transitioned() { seen.trigger.map_or("?", |t| t.name()) } else { "none (stayed rolling)" };
    s.push_str(&format!("trigger: {trig}\n"));
    s.push_str(&format!(
        "total energy {:.1} J, negotiation {:.2} s, run {:.2} s sim in {wall_s:.2} s wall\n",
        seen.total_energy_j,
        seen.duration_s(),
        seen.sim_time_s
    ));
    if let Some(f) = seen.real_time_factor() {
        s.push_str(&format!("lockstep speed: {f:.1} x real time while the sim ran\n"));
    }
    s.push_str(&format!("success: {}\n", if *o == Outcome::Succeeded { "yes" } else { "no" }));
    if let Some(b) = bag {
        s.push_str(&format!("bag: {}\n", b.display()));
    }
    if let Some(p) = plot {
        s.push_str(&format!("plot: {}\n", p.display()));
    }
    s
}

/// Energy over sim time with the two thresholds (what Fig. 9-6..9-8 show), and the mode
/// switches as markers on the time axis.
pub fn write_plot(path: &Path, height_m: f64, th: &ShownThresholds, seen: &Observed) -> Result<(), String> {
    use crate::plot::{LinePlot, Mark, Series, line_plot};
    if seen.energy.is_empty() {
        return Err("no energy state was received".into());
    }
    let (t0, t1) = (seen.energy[0].t_s, seen.energy[seen.energy.len() - 1].t_s.max(seen.energy[0].t_s + 1e-3));
    let pts = |f: fn(&EnergyPoint) -> f64| seen.energy.iter().map(|p| (p.t_s, f(p))).collect::<Vec<_>>();
    let mut plot =
        LinePlot::new(format!("Step negotiation energy, h = {height_m:.3} m (cf. thesis Fig. 9-6..9-8)"), "sim time [s]", "energy [J]")
            .with(Series::line("E_Rw, whole negotiation", pts(|p| p.e_rw_j)).color(0))
            .with(Series::line("E_Rr, rear body", pts(|p| p.e_rr_j)).color(1));
    if let Some(t) = th.t_wb_j {
        plot = plot.with(Series::line(format!("T_wb = {t:.1} J"), vec![(t0, t), (t1, t)]).mark(Mark::Dashed).color(0));
    }
    if let Some(t) = th.t_rb_j {
        plot = plot.with(Series::line(format!("T_rb = {t:.1} J"), vec![(t0, t), (t1, t)]).mark(Mark::Dashed).color(1));
    }
    let switches: Vec<(f64, f64)> = seen.timeline.iter().skip(1).map(|e| (e.t_s, 0.0)).collect();
    if !switches.is_empty() {
        plot = plot.with(Series::points("mode switches", switches).color(3));
    }
    line_plot(path, &plot).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::super::observed::TimelineEntry;
    use super::*;
    use locomotion::negotiation::NegotiationEvent;
    use locomotion::transition::Trigger;

    #[test]
    fn summary_and_plot_of_a_synthetic_run() {
        let th = ShownThresholds { source: "table", t_wb_j: Some(900.0), t_rb_j: Some(400.0) };
        let mut seen = Observed::default();
        for k in 0..100 {
            let t = k as f64 * 0.1;
            seen.energy.push(EnergyPoint { t_s: t, e_rw_j: 50.0 * t, e_rr_j: (40.0 * (t - 3.0)).max(0.0), total_j: 60.0 * t });
        }
        seen.events = vec![(1.0, NegotiationEvent::FrontReached), (3.0, NegotiationEvent::RearReached), (9.5, NegotiationEvent::Finished)];
        let e = |t_s, mode, gait| TimelineEntry { t_s, mode, gait, reason: "r".into() };
        seen.timeline =
            vec![e(0.0, "rolling", "none"), e(5.0, "preparing", "rear_body"), e(6.0, "walking", "rear_body"), e(9.0, "rolling", "none")];
        seen.trigger = Some(Trigger::RearBody);
        seen.sim_time_s = 9.9;
        let v = summary_json(0.196, &th, &Outcome::Succeeded, &seen, None, 0.5);
        assert_eq!(v["transitioned"], true);
        assert_eq!(v["trigger"], "rear_body");
        assert!((v["duration_s"].as_f64().unwrap() - 8.5).abs() < 1e-12, "FRONT_REACHED to FINISHED");
        assert_eq!(v["t_rb_j"], 400.0);
        assert_eq!(v["thresholds"], "table");
        for key in ["step_height", "succeeded", "total_energy_j", "e_rw_j", "e_rr_j", "t_wb_j", "bag"] {
            assert!(v.get(key).is_some(), "{key}");
        }
        let text = summary_text(0.196, &th, &Outcome::Succeeded, &seen, None, None, 0.5);
        assert!(text.contains("trigger: rear_body") && text.contains("success: yes"), "{text}");
        let path = std::env::temp_dir().join(format!("cricket-negotiate-plot-{}.png", std::process::id()));
        write_plot(&path, 0.196, &th, &seen).unwrap();
        assert!(std::fs::metadata(&path).unwrap().len() > 1000);
        let _ = std::fs::remove_file(path);
        assert!(write_plot(Path::new("/tmp/x.png"), 0.196, &th, &Observed::default()).is_err());
    }
}
