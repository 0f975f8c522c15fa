//! `cricket decision-map`: the thesis's method judged over a terrain space (issue 21). For
//! every cell of step height x friction (`params/maps.yaml`) it runs the negotiation through
//! the whole node graph (`cricket negotiate --json --no-figures`, a child process per cell,
//! each on its own private DDS domain) with the transition and rolling only, and draws which
//! outcome wins in each cell and the energy the transition saved against rolling only.
//!
//! An embarrassingly parallel sweep: `--jobs` cells at once with a progress bar; every
//! finished cell is appended to the CSV at once, and cells already in it are skipped, so a
//! stopped run resumes; `--shard i/n` runs every n-th cell, so a job array (Slurm, GNU
//! parallel) on many machines fills one CSV each, which `--merge` joins and plots.
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::time::Instant;

use locomotion::sweep::Shard;
use serde::{Deserialize, Serialize};

use super::maps::{Maps, append_row, check_heights, progress, read_rows, write_rows};
use super::negotiate::{EXIT_CANNOT_NEGOTIATE, EXIT_FAILED, track_height_m};
use super::{CliError, CliResult};
use crate::plot::{CategoryMap, HeatMap, category_map, heat_map};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Step heights in track heights h_t, comma separated (default: maps.decision of
    /// params/maps.yaml).
    #[arg(long, value_delimiter = ',')]
    heights: Vec<f64>,
    /// Friction coefficients (floor and step alike), comma separated (default: maps.frictions).
    #[arg(long, value_delimiter = ',')]
    frictions: Vec<f64>,
    /// The CSV of every cell: read to skip finished cells, appended to as cells finish.
    #[arg(long, default_value = "out/decision_map.csv")]
    csv: PathBuf,
    /// The maps: `<plot>` (which outcome wins) and `<plot stem>_saved.png` (energy saved).
    #[arg(long, default_value = "out/decision_map.png")]
    plot: PathBuf,
    /// Cells at once (each a negotiation of five processes).
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Run only shard i of n (1-based): every n-th cell of the grid.
    #[arg(long, value_parser = Shard::parse)]
    shard: Option<Shard>,
    /// Merge these CSVs (shards of one grid) into --csv and draw the maps; runs nothing.
    #[arg(long, num_args = 1..)]
    merge: Vec<PathBuf>,
    /// Threshold table for every cell, or `predicted` (default: negotiate's for the cell's
    /// friction, the table calibrated at it, params/thresholds_by_friction/mu<MU>.yaml,
    /// where there is one, else params/thresholds.yaml).
    #[arg(long)]
    thresholds: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// The two runs of a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    Transition,
    RollingOnly,
}

/// One negotiation of the map, a CSV row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    pub height_ht: f64,
    pub friction: f64,
    pub mode: Mode,
    pub height_m: f64,
    /// `cricket negotiate`'s exit status (0 negotiated, 1 failed, 3 cannot negotiate, ...).
    pub exit: i32,
    pub succeeded: bool,
    pub transitioned: bool,
    /// `whole_body`, `rear_body`, or empty.
    pub trigger: String,
    pub total_energy_j: f64,
    pub e_rw_j: f64,
    pub e_rr_j: f64,
    pub t_wb_j: Option<f64>,
    pub t_rb_j: Option<f64>,
    pub sim_time_s: f64,
    pub wall_time_s: f64,
    pub outcome: String,
    /// The threshold table the transition node looked up, under params/ (or `predicted`).
    pub thresholds: String,
}

/// Which outcome wins in a cell (the transition run's), for the map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Winner {
    RolledThrough,
    WalkedOnErw,
    WalkedOnErr,
    /// The rule switched, then the gait refused to start from the state rolling left.
    SwitchedGaitRefused,
    /// The rule switched, then the walk failed (measured margin, a re-plan refused).
    SwitchedGaitFailed,
    /// Rolling stalled and no gait applies to the height (the table says so).
    CannotNegotiate,
    /// Anything else (time limit, a node died).
    Failed,
}

impl Winner {
    pub const LABELS: [&'static str; 7] = [
        "rolled through",
        "E_Rw switched, walked up (whole-body)",
        "E_Rr switched, walked up (rear-body)",
        "switched, the gait refused the start",
        "switched, the walk failed",
        "stalled, no gait for the height",
        "failed otherwise",
    ];

    pub fn of(r: &Row) -> Winner {
        match (r.exit, r.transitioned, r.trigger.as_str()) {
            (0, false, _) => Winner::RolledThrough,
            (0, true, "rear_body") => Winner::WalkedOnErr,
            (0, true, _) => Winner::WalkedOnErw,
            (e, true, _) if e == EXIT_CANNOT_NEGOTIATE => Winner::SwitchedGaitRefused,
            (e, false, _) if e == EXIT_CANNOT_NEGOTIATE => Winner::CannotNegotiate,
            (e, true, _) if e == EXIT_FAILED => Winner::SwitchedGaitFailed,
            _ => Winner::Failed,
        }
    }
}

/// Energy the transition saved against rolling only [J]: where both negotiated the step,
/// rolling only's total minus the transition's; `None` where either did not.
pub fn saved_j(transition: &Row, rolling: &Row) -> Option<f64> {
    (transition.succeeded && rolling.succeeded).then(|| rolling.total_energy_j - transition.total_energy_j)
}

fn key(h: f64, mu: f64, m: Mode) -> (u64, u64, Mode) {
    (h.to_bits(), mu.to_bits(), m)
}

/// Run one cell: `cricket negotiate` as a child, its JSON summary into a row.
fn run_cell(h_t: f64, h: f64, mu: f64, mode: Mode, thresholds: &Option<PathBuf>) -> Result<Row, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot find the cricket binary: {e}"))?;
    let mut cmd = Command::new(exe);
    cmd.args(["negotiate", "--step-height", &format!("{h}ht"), "--friction", &format!("{mu}"), "--json", "--no-figures"]);
    if mode == Mode::RollingOnly {
        cmd.arg("--no-transition");
    }
    if let Some(t) = thresholds {
        cmd.arg("--thresholds").arg(t);
    }
    let out = cmd.output().map_err(|e| format!("cannot run cricket negotiate: {e}"))?;
    let exit = out.status.code().unwrap_or(-1);
    let text = String::from_utf8_lossy(&out.stdout);
    let last_err = || String::from_utf8_lossy(&out.stderr).lines().last().unwrap_or("").to_string();
    let j: serde_json::Value = serde_json::from_str(text.trim())
        .map_err(|_| format!("{h} h_t, friction {mu}, {mode:?}: negotiate exited {exit} without a summary: {}", last_err()))?;
    let f = |k: &str| j[k].as_f64();
    Ok(Row {
        height_ht: h,
        friction: mu,
        mode,
        height_m: h * h_t,
        exit,
        succeeded: j["succeeded"].as_bool().unwrap_or(false),
        transitioned: j["transitioned"].as_bool().unwrap_or(false),
        trigger: j["trigger"].as_str().unwrap_or("").to_string(),
        total_energy_j: f("total_energy_j").unwrap_or(f64::NAN),
        e_rw_j: f("e_rw_j").unwrap_or(f64::NAN),
        e_rr_j: f("e_rr_j").unwrap_or(f64::NAN),
        t_wb_j: f("t_wb_j"),
        t_rb_j: f("t_rb_j"),
        sim_time_s: f("sim_time_s").unwrap_or(f64::NAN),
        wall_time_s: f("wall_time_s").unwrap_or(f64::NAN),
        outcome: j["outcome"].as_str().unwrap_or("").to_string(),
        thresholds: j["thresholds_file"].as_str().unwrap_or("predicted").to_string(),
    })
}

pub fn run(a: Args) -> CliResult {
    let maps = Maps::load()?;
    let heights = if a.heights.is_empty() { maps.decision.heights_in_track_heights.clone() } else { a.heights.clone() };
    let frictions = if a.frictions.is_empty() { maps.frictions.clone() } else { a.frictions.clone() };
    check_heights("--heights", &heights)?;
    if frictions.iter().any(|f| !f.is_finite() || *f < 0.0) {
        return Err(CliError(format!("--frictions {frictions:?}: need finite values >= 0")));
    }
    if a.jobs == 0 {
        return Err(CliError("--jobs must be at least 1".into()));
    }
    if !a.merge.is_empty() {
        let mut rows: Vec<Row> = vec![];
        for p in &a.merge {
            rows.extend(read_rows::<Row>(p)?);
        }
        rows = dedup(rows);
        write_rows(&a.csv, &rows)?;
        println!("merged {} rows from {} files into {}", rows.len(), a.merge.len(), a.csv.display());
        return draw(&a.plot, &heights, &frictions, &rows);
    }
    let h_t = track_height_m()?;
    let shard = a.shard.unwrap_or(Shard::ALL);
    let done: Vec<Row> = read_rows(&a.csv)?;
    let have: std::collections::HashSet<_> = done.iter().map(|r| key(r.height_ht, r.friction, r.mode)).collect();
    let grid: Vec<(f64, f64, Mode)> = heights
        .iter()
        .flat_map(|h| frictions.iter().flat_map(move |mu| [Mode::Transition, Mode::RollingOnly].map(|m| (*h, *mu, m))))
        .collect();
    let todo: Vec<(f64, f64, Mode)> =
        grid.iter().enumerate().filter(|(k, c)| shard.owns(*k) && !have.contains(&key(c.0, c.1, c.2))).map(|(_, c)| *c).collect();
    eprintln!(
        "decision map: {} cells x 2 modes, shard {}/{}: {} to run, {} already in {}",
        heights.len() * frictions.len(),
        shard.index,
        shard.count,
        todo.len(),
        done.len(),
        a.csv.display()
    );
    let bar = progress(todo.len(), "decision map", a.quiet)?;
    let wall = Instant::now();
    let csv_lock = Mutex::new(());
    let results = locomotion::parallel::map_indexed(
        todo.len(),
        a.jobs,
        &|i| {
            let (h, mu, m) = todo[i];
            let row = run_cell(h_t, h, mu, m, &a.thresholds)?;
            let _g = csv_lock.lock().unwrap_or_else(|e| e.into_inner());
            append_row(&a.csv, &row).map_err(|e| e.0)?;
            Ok::<_, String>(row)
        },
        &|| bar.inc(1),
    );
    bar.finish_and_clear();
    let wall_s = wall.elapsed().as_secs_f64();
    let mut errors = results.iter().filter_map(|r| r.as_ref().err());
    if let Some(e) = errors.next() {
        return Err(CliError(format!("{e} ({} more cells failed to run; the finished ones are in {})", errors.count(), a.csv.display())));
    }
    let ran: Vec<&Row> = results.iter().filter_map(|r| r.as_ref().ok()).collect();
    let cell_wall: f64 = ran.iter().map(|r| r.wall_time_s).sum();
    eprintln!(
        "ran {} negotiations in {wall_s:.0} s wall on {} jobs ({:.1} s of negotiate wall time each on average)",
        ran.len(),
        a.jobs,
        if ran.is_empty() { 0.0 } else { cell_wall / ran.len() as f64 }
    );
    let rows = dedup(read_rows(&a.csv)?);
    draw(&a.plot, &heights, &frictions, &rows)
}

/// One row per (height, friction, mode), the last one read winning.
fn dedup(rows: Vec<Row>) -> Vec<Row> {
    let mut last = std::collections::HashMap::new();
    for r in rows {
        last.insert(key(r.height_ht, r.friction, r.mode), r);
    }
    let mut out: Vec<Row> = last.into_values().collect();
    out.sort_by(|a, b| {
        a.height_ht.total_cmp(&b.height_ht).then(a.friction.total_cmp(&b.friction)).then((a.mode as u8).cmp(&(b.mode as u8)))
    });
    out
}

fn find<'a>(rows: &'a [Row], h: f64, mu: f64, m: Mode) -> Option<&'a Row> {
    rows.iter().find(|r| key(r.height_ht, r.friction, r.mode) == key(h, mu, m))
}

/// The two maps and a text table of the winners (cells not yet run are grey / blank).
fn draw(plot: &Path, heights: &[f64], frictions: &[f64], rows: &[Row]) -> CliResult {
    let classes = frictions
        .iter()
        .map(|mu| heights.iter().map(|h| find(rows, *h, *mu, Mode::Transition).map(|r| Winner::of(r) as usize)).collect())
        .collect();
    let map = CategoryMap {
        title: "Step negotiation with the transition method: which outcome wins".into(),
        x_label: "step height [h_t]".into(),
        y_label: "friction coefficient (floor and step) [-]".into(),
        xs: heights.to_vec(),
        ys: frictions.to_vec(),
        classes,
        labels: Winner::LABELS.iter().map(|s| s.to_string()).collect(),
        overlay: vec![],
        size: (1100, 750),
    };
    category_map(plot, &map)?;
    let saved: Vec<Vec<f64>> = frictions
        .iter()
        .map(|mu| {
            heights
                .iter()
                .map(|h| match (find(rows, *h, *mu, Mode::Transition), find(rows, *h, *mu, Mode::RollingOnly)) {
                    (Some(t), Some(r)) => saved_j(t, r).unwrap_or(f64::NAN),
                    _ => f64::NAN,
                })
                .collect()
        })
        .collect();
    let stem = plot.file_stem().map_or("decision_map".into(), |s| s.to_string_lossy().to_string());
    let saved_path = plot.with_file_name(format!("{stem}_saved.png"));
    let hm = HeatMap::new(
        "Energy saved by the transition against rolling only (grey: not both negotiated)",
        "step height [h_t]",
        "friction coefficient (floor and step) [-]",
        "saved [J]",
        heights.to_vec(),
        frictions.to_vec(),
        saved,
    );
    heat_map(&saved_path, &hm)?;
    println!("| friction \\ step | {} |", heights.iter().map(|h| format!("{h} h_t")).collect::<Vec<_>>().join(" | "));
    println!("|---|{}", "---|".repeat(heights.len()));
    const SHORT: [&str; 7] =
        ["rolled", "E_Rw, walked", "E_Rr, walked", "switched, refused", "switched, failed", "stalled, no gait", "failed"];
    for mu in frictions {
        let cells: Vec<String> = heights
            .iter()
            .map(|h| match (find(rows, *h, *mu, Mode::Transition), find(rows, *h, *mu, Mode::RollingOnly)) {
                (Some(t), r) => {
                    let s = r.and_then(|r| saved_j(t, r)).map_or(String::new(), |s| format!(" ({s:+.0} J)"));
                    format!("{}{s}", SHORT[Winner::of(t) as usize])
                }
                _ => "".into(),
            })
            .collect();
        println!("| {mu} | {} |", cells.join(" | "));
    }
    println!("maps: {} and {}", plot.display(), saved_path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(exit: i32, transitioned: bool, trigger: &str, total: f64) -> Row {
        Row {
            height_ht: 1.0,
            friction: 0.87,
            mode: Mode::Transition,
            height_m: 0.098,
            exit,
            succeeded: exit == 0,
            transitioned,
            trigger: trigger.into(),
            total_energy_j: total,
            e_rw_j: 0.0,
            e_rr_j: 0.0,
            t_wb_j: None,
            t_rb_j: None,
            sim_time_s: 1.0,
            wall_time_s: 1.0,
            outcome: String::new(),
            thresholds: "thresholds.yaml".into(),
        }
    }

    #[test]
    fn each_exit_and_trigger_is_its_own_winner() {
        assert_eq!(Winner::of(&row(0, false, "", 1.0)), Winner::RolledThrough);
        assert_eq!(Winner::of(&row(0, true, "whole_body", 1.0)), Winner::WalkedOnErw);
        assert_eq!(Winner::of(&row(0, true, "rear_body", 1.0)), Winner::WalkedOnErr);
        assert_eq!(Winner::of(&row(3, true, "rear_body", 1.0)), Winner::SwitchedGaitRefused);
        assert_eq!(Winner::of(&row(3, false, "", 1.0)), Winner::CannotNegotiate);
        assert_eq!(Winner::of(&row(1, true, "whole_body", 1.0)), Winner::SwitchedGaitFailed);
        assert_eq!(Winner::of(&row(4, false, "", 1.0)), Winner::Failed);
        assert_eq!(Winner::LABELS.len(), Winner::Failed as usize + 1);
    }

    #[test]
    fn energy_is_saved_only_where_both_runs_negotiated() {
        let mut rolling = row(0, false, "", 900.0);
        rolling.mode = Mode::RollingOnly;
        assert_eq!(saved_j(&row(0, true, "rear_body", 700.0), &rolling), Some(200.0));
        rolling.exit = 1;
        rolling.succeeded = false;
        assert_eq!(saved_j(&row(0, true, "rear_body", 700.0), &rolling), None);
    }

    /// Resume and merge through the CSV: rows written, appended and read back are the same,
    /// and a later row of a cell replaces the earlier one.
    #[test]
    fn rows_survive_the_csv_and_the_last_of_a_cell_wins() {
        let dir = std::env::temp_dir().join(format!("cricket-decision-map-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let path = dir.join("map.csv");
        let a = row(0, true, "whole_body", 6455.4);
        let mut b = row(3, false, "", 930.3);
        b.friction = 1.5;
        b.t_wb_j = Some(3105.9);
        append_row(&path, &a).unwrap();
        append_row(&path, &b).unwrap();
        let back: Vec<Row> = read_rows(&path).unwrap();
        assert_eq!(back, vec![a.clone(), b.clone()]);
        let mut a2 = a.clone();
        a2.total_energy_j = 1.0;
        let merged = dedup(vec![a, b.clone(), a2.clone()]);
        assert_eq!(merged, vec![a2, b]);
        // A cut-off last line is an error naming the row, not a silent skip.
        std::fs::write(&path, std::fs::read_to_string(&path).unwrap() + "1.0,0.87,transition,0.098,0\n").unwrap();
        let e = read_rows::<Row>(&path).unwrap_err();
        assert!(e.0.contains("row 3"), "{}", e.0);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
