//! `cricket predict --step-height H[,H...] [--friction MU] [--json] [--compare] [--plot FILE]`: the walking
//! thresholds T_wb and T_rb of a step predicted from the model alone, with no sim run
//! (`locomotion::gait::predict::PredictedThresholds`, what the transition node uses with
//! `thresholds_source: predicted`).
//!
//! Per height: T_wb, T_rb, the breakdown (leg motors' positive mechanical work and Joule
//! heat, the tracks holding the belts, each leg's share), the plan's moves and durations,
//! and the wall time of the planning and of the prediction [ms], on the terrain friction of
//! `params/sim.yaml` or the one given. `--compare` adds the energies `cricket calibrate`
//! measured on that terrain (the rows of `params/thresholds.yaml` at these heights, or of the
//! friction's own table, `params/thresholds_by_friction/`; none where no table was calibrated
//! at it) and the difference; `--plot` draws predicted against measured over height.
//! A height the gait cannot be planned for is reported with the planner's reason; when no
//! height could be predicted the exit status is 3, as for `negotiate`'s "cannot negotiate".
use locomotion::gait::predict::{PredictedStep, PredictedThresholds};
use locomotion::thresholds::{ThresholdTable, Thresholds};
use serde::Serialize;

use super::negotiate::{parse_height, track_height_m};
use super::{CliError, CliResult};
use crate::plot::{LinePlot, Mark, Series, SeriesLabelPosition, line_plot};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Step heights, comma separated: metres (0.196) or track heights (2ht). `calibrated`:
    /// every height of the threshold table of the friction (params/thresholds.yaml).
    #[arg(long, value_delimiter = ',', required = true)]
    step_height: Vec<String>,
    /// One JSON array on stdout, an object per height, instead of the text.
    #[arg(long)]
    json: bool,
    /// Also give the energies measured by `cricket calibrate` at these heights.
    #[arg(long)]
    compare: bool,
    /// PNG of predicted (and with --compare measured) T_wb, T_rb over height.
    #[arg(long)]
    plot: Option<std::path::PathBuf>,
    // The terrain's friction (default params/sim.yaml's); with --compare, the table
    // calibrated at it (params/thresholds_by_friction/mu<MU>.yaml).
    #[command(flatten)]
    friction: super::FrictionArgs,
}

/// One height's result.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Row {
    pub step_height_m: f64,
    /// The terrain predicted for [-].
    pub floor_friction: f64,
    pub step_friction: f64,
    /// The table the measured energies are from (with --compare), or empty.
    pub measured_table: String,
    /// Why the gait cannot be planned, or empty.
    pub refused: String,
    pub t_wb_j: Option<f64>,
    pub t_rb_j: Option<f64>,
    pub moves: usize,
    pub duration_s: f64,
    pub rear_duration_s: f64,
    pub mechanical_j: f64,
    pub joule_j: f64,
    pub tracks_j: f64,
    pub legs_j: [f64; 4],
    pub peak_utilisation: f64,
    pub saturated_joint_samples: usize,
    pub unsolved_samples: usize,
    pub samples: usize,
    pub plan_ms: f64,
    pub predict_ms: f64,
    pub measured_t_wb_j: Option<f64>,
    pub measured_t_rb_j: Option<f64>,
}

fn row(h: f64, p: Result<PredictedStep, String>, measured: Option<Thresholds>) -> Row {
    let (m_wb, m_rb) = measured.map_or((None, None), |t| (t.t_wb_j(), t.t_rb_j()));
    match p {
        Ok(p) => {
            let (plan, e) = (&p.plan, &p.prediction);
            Row {
                step_height_m: h,
                refused: String::new(),
                t_wb_j: Some(e.total_j),
                t_rb_j: Some(e.rear_j),
                moves: plan.segments.len(),
                duration_s: plan.duration_s,
                rear_duration_s: plan.duration_s - plan.rear_start_s,
                mechanical_j: e.mechanical_j,
                joule_j: e.joule_j,
                tracks_j: e.tracks_j,
                legs_j: e.legs_j,
                peak_utilisation: e.peak_utilisation,
                saturated_joint_samples: e.saturated_joint_samples,
                unsolved_samples: e.unsolved_samples,
                samples: e.samples,
                plan_ms: p.plan_wall_s * 1e3,
                predict_ms: p.predict_wall_s * 1e3,
                measured_t_wb_j: m_wb,
                measured_t_rb_j: m_rb,
                ..Row::default()
            }
        }
        Err(why) => Row { step_height_m: h, refused: why, measured_t_wb_j: m_wb, measured_t_rb_j: m_rb, ..Row::default() },
    }
}

pub fn run(a: Args) -> CliResult {
    let ht = track_height_m()?;
    let friction = a.friction.friction()?;
    let (floor, step) = friction.resolved()?;
    let path = locomotion::thresholds::table_for_friction(&locomotion::params::default_params_dir(), friction.uniform());
    let table = ThresholdTable::from_file(&path, "/cricket_transition")?;
    // thresholds.yaml is the table of params/sim.yaml's friction only: on other terrain with
    // no table of its own there is nothing measured to compare with.
    let measured_here =
        path.file_name().is_some_and(|n| n != "thresholds.yaml") || (floor, step) == locomotion::params::terrain_friction()?;
    if a.compare && !measured_here {
        eprintln!("warning: no threshold table was calibrated at floor friction {floor}, step friction {step}: nothing to compare with");
    }
    let mut heights = vec![];
    for s in &a.step_height {
        if s.trim() == "calibrated" {
            heights.extend_from_slice(table.heights_m());
        } else {
            heights.push(parse_height(s, ht).map_err(|e| CliError(format!("--step-height: {e}")))?);
        }
    }
    let predictor = PredictedThresholds::load_default()?.with_friction(floor, step)?;
    let measured = |h: f64| {
        // Only a row the calibration measured at this height, not an interpolation.
        let at_row = table.heights_m().iter().any(|x| (x - h).abs() <= locomotion::thresholds::EDGE_ROUNDING_M);
        (a.compare && measured_here && at_row).then(|| table.lookup(h).ok()).flatten()
    };
    let mut rows: Vec<Row> = heights.iter().map(|&h| row(h, predictor.predict_step(h).map_err(|e| e.to_string()), measured(h))).collect();
    let shown = if a.compare && measured_here { std::fs::canonicalize(&path).unwrap_or(path).display().to_string() } else { String::new() };
    for r in &mut rows {
        (r.floor_friction, r.step_friction, r.measured_table) = (floor, step, shown.clone());
    }
    if let Some(path) = &a.plot {
        plot(path, &rows)?;
    }
    if a.json {
        println!("{}", serde_json::to_string(&rows)?);
    } else {
        let vs = if shown.is_empty() { String::new() } else { format!("; measured: {shown}") };
        println!("terrain friction: floor {floor}, step {step}{vs}");
        for r in &rows {
            print!("{}", text(r));
        }
        if let Some(p) = &a.plot {
            println!("plot: {}", p.display());
        }
    }
    // As `negotiate` says "cannot negotiate": no height could be predicted (exit 3). In a
    // list, a refused height is a result like the others.
    if let Some(r) = rows.iter().find(|r| !r.refused.is_empty()).filter(|_| rows.iter().all(|r| !r.refused.is_empty())) {
        eprintln!("error: cannot predict a {:.4} m step: the whole-body gait cannot be planned: {}", r.step_height_m, r.refused);
        std::process::exit(super::negotiate::EXIT_CANNOT_NEGOTIATE);
    }
    Ok(())
}

fn text(r: &Row) -> String {
    let h = r.step_height_m;
    let (Some(t_wb), Some(t_rb)) = (r.t_wb_j, r.t_rb_j) else {
        return format!("step {h:.4} m: cannot predict: the whole-body gait cannot be planned: {}\n", r.refused);
    };
    let vs = |pred: f64, m: Option<f64>| m.map_or(String::new(), |m| format!("   measured {m:.1} J ({:+.1} %)", 100.0 * (pred - m) / m));
    let mut s =
        format!("step {h:.4} m: whole-body gait of {} moves, {:.1} s (rear-body part {:.1} s)\n", r.moves, r.duration_s, r.rear_duration_s);
    s += &format!("  T_wb predicted {t_wb:.1} J{}\n", vs(t_wb, r.measured_t_wb_j));
    s += &format!("  T_rb predicted {t_rb:.1} J{}\n", vs(t_rb, r.measured_t_rb_j));
    s += &format!(
        "  leg motors: mechanical {:.1} J, Joule {:.1} J; tracks holding the belts {:.1} J\n",
        r.mechanical_j, r.joule_j, r.tracks_j
    );
    s += &format!("  by leg (FL FR RL RR): {:.1} {:.1} {:.1} {:.1} J\n", r.legs_j[0], r.legs_j[1], r.legs_j[2], r.legs_j[3]);
    s += &format!(
        "  peak leg torque asked {:.2} x the motors' limit ({} joint samples at the limit); {} of {} samples without a solvable stance\n",
        r.peak_utilisation, r.saturated_joint_samples, r.unsolved_samples, r.samples
    );
    s += &format!("  planning {:.0} ms, prediction {:.1} ms\n", r.plan_ms, r.predict_ms);
    s
}

fn plot(path: &std::path::Path, rows: &[Row]) -> CliResult {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| CliError(format!("cannot create {}: {e}", d.display())))?;
    }
    let pts = |f: &dyn Fn(&Row) -> Option<f64>| rows.iter().filter_map(|r| f(r).map(|v| (r.step_height_m, v))).collect::<Vec<_>>();
    // Whole-body energies above, rear-body below: the legend fits between them.
    let mut p = LinePlot::new("Walking thresholds: predicted from the model vs measured in the sim", "step height [m]", "energy [J]")
        .legend_at(SeriesLabelPosition::MiddleRight)
        .with(Series::line("T_wb predicted", pts(&|r| r.t_wb_j)).mark(Mark::LineAndPoints).color(0))
        .with(Series::line("T_rb predicted", pts(&|r| r.t_rb_j)).mark(Mark::LineAndPoints).color(1));
    let (m_wb, m_rb) = (pts(&|r| r.measured_t_wb_j), pts(&|r| r.measured_t_rb_j));
    if !m_wb.is_empty() {
        p = p.with(Series::points("T_wb measured (cricket calibrate)", m_wb).color(0));
    }
    if !m_rb.is_empty() {
        p = p.with(Series::points("T_rb measured (cricket calibrate)", m_rb).color(1));
    }
    line_plot(path, &p).map_err(|e| CliError(e.to_string()))
}
