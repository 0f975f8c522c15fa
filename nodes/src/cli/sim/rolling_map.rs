//! `cricket sim rolling-study --map`: rolling capability over step height x terrain friction
//! (issue 21). Every height runs at the frictions of `params/maps.yaml`; then each edge
//! along the friction axis (front pair up, whole robot up, legs leaving home) is bisected to
//! `maps.rolling.edge_resolution` ([`locomotion::sweep::refine`]). Every run is a row of the
//! CSV; the PNG colours the grid runs by outcome and draws the refined edges over them.
use std::path::PathBuf;
use std::time::Instant;

use locomotion::sweep::{Edge, edges, refine};
use serde::{Deserialize, Serialize};

use crate::cli::maps::{Maps, check_heights, progress, write_rows};
use crate::cli::{CliError, CliResult};
use crate::plot::{CategoryMap, Mark, Series, category_map};
use crate::sim::scenario::{Pair, RollingResult, RollingRun, rolling_run};
use crate::sim::{self, Friction};

pub struct MapArgs {
    pub json: bool,
    pub heights: Vec<f64>,
    pub csv: PathBuf,
    pub plot: PathBuf,
    pub jobs: usize,
    pub quiet: bool,
}

/// One run as a CSV row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    pub friction: f64,
    pub height_ht: f64,
    pub height_m: f64,
    pub climbed: bool,
    /// `front`, `rear`, or empty when it climbed.
    pub stalled_pair: String,
    pub front_up_s: Option<f64>,
    pub e_rw_j: Option<f64>,
    pub e_rr_j: Option<f64>,
    pub energy_total_j: f64,
    pub max_leg_deviation_rad: f64,
    pub max_leg_deviation_joint: String,
    pub legs_left_home: bool,
    pub leg_current_limit_s: f64,
    pub sim_time_s: f64,
}

fn pair_name(p: Option<Pair>) -> Option<&'static str> {
    p.map(|p| if p == Pair::Front { "front" } else { "rear" })
}

/// A run as one JSON object: `friction` (null if floor and step differ), `height_m`,
/// `climbed`, `stalled_pair` ("front", "rear" or null) beside every figure of the run.
pub fn row_json(r: &RollingResult) -> serde_json::Value {
    let mut j = serde_json::to_value(r).unwrap_or_default();
    j["friction"] = r.friction().map_or(serde_json::Value::Null, Into::into);
    j["height_m"] = r.step_height_m.into();
    j["stalled_pair"] = pair_name(r.stalled_pair).map_or(serde_json::Value::Null, Into::into);
    j
}

fn row(r: &RollingResult, height_ht: f64) -> Row {
    Row {
        friction: r.step_friction,
        height_ht,
        height_m: r.step_height_m,
        climbed: r.climbed,
        stalled_pair: pair_name(r.stalled_pair).unwrap_or("").to_string(),
        front_up_s: r.front_up_s,
        e_rw_j: r.energy_whole_j,
        e_rr_j: r.energy_rear_j,
        energy_total_j: r.energy_total_j,
        max_leg_deviation_rad: r.max_leg_deviation_rad,
        max_leg_deviation_joint: r.max_leg_deviation_joint.clone(),
        legs_left_home: r.legs_left_home,
        leg_current_limit_s: r.leg_current_limit_s,
        sim_time_s: r.sim_time_s,
    }
}

/// The outcomes whose edges are located: front pair up, whole robot up, legs off home.
const KEYS: [&str; 3] = ["front pair up", "whole robot up", "legs leave home"];

fn keys(r: &Row) -> Vec<bool> {
    vec![r.front_up_s.is_some() || r.climbed, r.climbed, r.legs_left_home]
}

/// The first edge of `key` where it turns on with rising friction, at one height.
fn rising(edges: &[Edge], key: usize) -> Option<Edge> {
    edges.iter().find(|e| e.key == key && !e.at_lo && e.at_hi).copied()
}

pub fn run(a: &MapArgs) -> CliResult {
    let maps = Maps::load()?;
    let heights = if a.heights.is_empty() { maps.rolling.heights_in_track_heights.clone() } else { a.heights.clone() };
    check_heights("--heights", &heights)?;
    if a.jobs == 0 {
        return Err(CliError("--jobs must be at least 1".into()));
    }
    let spec = sim::load::default_spec_with(Default::default())?;
    let s = &spec.sim.study;
    let h_t = sim::load::track_height_m()?;
    let wall = Instant::now();
    let run_one = |(k, mu): (f64, f64)| -> Result<Row, String> {
        let r = rolling_run(&RollingRun {
            step_height_m: k * h_t,
            speed_m_s: s.speed_m_s,
            timeout_s: s.timeout_s,
            friction: Friction::both(mu),
            home_deviation_limit_rad: s.home_deviation_limit_rad,
        })
        .map_err(|e| e.to_string())?;
        if a.json {
            println!("{}", row_json(&r));
        }
        Ok(row(&r, k))
    };
    let mut todo: Vec<(f64, f64)> = heights.iter().flat_map(|k| maps.frictions.iter().map(move |mu| (*k, *mu))).collect();
    let bar = progress(todo.len(), "rolling map", a.quiet)?;
    let mut rows: Vec<Row> = vec![];
    while !todo.is_empty() {
        let got = locomotion::parallel::map_indexed(todo.len(), a.jobs, &|i| run_one(todo[i]), &|| bar.inc(1));
        rows.extend(got.into_iter().collect::<Result<Vec<_>, _>>().map_err(CliError)?);
        todo = heights
            .iter()
            .flat_map(|k| {
                let pts: Vec<(f64, Vec<bool>)> = rows.iter().filter(|r| r.height_ht == *k).map(|r| (r.friction, keys(r))).collect();
                refine(&pts, maps.rolling.edge_resolution).into_iter().map(move |mu| (*k, mu))
            })
            .collect();
        bar.inc_length(todo.len() as u64);
    }
    bar.finish_and_clear();
    rows.sort_by(|a, b| a.height_ht.total_cmp(&b.height_ht).then(a.friction.total_cmp(&b.friction)));
    write_rows(&a.csv, &rows)?;
    let wall_s = wall.elapsed().as_secs_f64();
    // Edges per height, and the map.
    let per_height: Vec<(f64, Vec<Edge>)> = heights
        .iter()
        .map(|k| (*k, edges(&rows.iter().filter(|r| r.height_ht == *k).map(|r| (r.friction, keys(r))).collect::<Vec<_>>())))
        .collect();
    let class = |r: &Row| match (r.climbed, r.legs_left_home, r.stalled_pair.as_str()) {
        (true, false, _) => 0,
        (true, true, _) => 1,
        (false, _, "rear") => 2,
        _ => 3,
    };
    let map = CategoryMap {
        title: "Rolling in the home configuration: step height x friction".into(),
        x_label: "step height [h_t]".into(),
        y_label: "friction coefficient (floor and step) [-]".into(),
        xs: heights.clone(),
        ys: maps.frictions.clone(),
        classes: maps
            .frictions
            .iter()
            .map(|mu| heights.iter().map(|k| rows.iter().find(|r| r.height_ht == *k && r.friction == *mu).map(class)).collect())
            .collect(),
        labels: vec![
            "climbed, legs at home".into(),
            "climbed, legs off home".into(),
            "rear pair stalled (front up)".into(),
            "front pair stalled".into(),
        ],
        overlay: KEYS
            .iter()
            .enumerate()
            .map(|(key, name)| {
                let pts = per_height.iter().filter_map(|(k, e)| rising(e, key).map(|e| (*k, e.hi))).collect();
                let s = Series {
                    label: format!("edge: {name} (to {})", maps.rolling.edge_resolution),
                    points: pts,
                    mark: Mark::Line,
                    color: None,
                };
                s.mark([Mark::Line, Mark::Points, Mark::Dashed][key])
            })
            .collect(),
        size: (1100, 750),
    };
    category_map(&a.plot, &map)?;
    if !a.json {
        println!(
            "rolling map: {} runs ({} heights x {} frictions, edges bisected to {}) in {:.0} s on {} threads",
            rows.len(),
            heights.len(),
            maps.frictions.len(),
            maps.rolling.edge_resolution,
            wall_s,
            a.jobs
        );
        println!("| step | front pair up from mu | whole robot up from mu | legs leave home from mu | rear pair the limit for mu in |");
        println!("|---|---|---|---|---|");
        let b = |e: Option<Edge>| e.map_or("-".to_string(), |e| format!("{:.3}..{:.3}", e.lo, e.hi));
        for (k, e) in &per_height {
            let rear: Vec<f64> = rows.iter().filter(|r| r.height_ht == *k && r.stalled_pair == "rear").map(|r| r.friction).collect();
            let range = match (rear.iter().copied().reduce(f64::min), rear.iter().copied().reduce(f64::max)) {
                (Some(lo), Some(hi)) => format!("{lo:.3}..{hi:.3}"),
                _ => "-".into(),
            };
            println!("| {k} h_t | {} | {} | {} | {range} |", b(rising(e, 0)), b(rising(e, 1)), b(rising(e, 2)));
        }
        println!("csv: {}\nmap: {}", a.csv.display(), a.plot.display());
    }
    Ok(())
}
