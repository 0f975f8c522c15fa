//! `cricket analyze`: the chapter 6 study and its models, without ROS.
//!
//! - `analyze energy-map [--out DIR]`: rolling and walking energy over step height × desired
//!   speed (thesis Fig. 6-1..6-8) and the tentative decision of Fig. 6-9; CSV and PNG files.
//! - `analyze rolling --step-height H --speed V`: one run of the one-wheel model (ch. 4):
//!   t_r, energy, energy balance, hand-overs as JSON; trajectory CSV and plots with `--out`.
//! - `analyze walking --step-height H --time T`: one leg cycle of the walking model (5.2).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Args as ClapArgs, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use locomotion::decision::Decision;
use locomotion::energy_map::{self, EnergyMap, MapPoint};
use locomotion::rolling::{self, RollingParams};
use locomotion::walking::WalkingModel;
use serde_json::json;

use super::{CliError, CliResult};
use crate::plot::{HeatMap, LinePlot, Mark, Series, heat_map, line_plot};

#[derive(Debug, ClapArgs)]
pub struct Args {
    #[command(subcommand)]
    what: What,
}

#[derive(Debug, Subcommand)]
enum What {
    /// Rolling vs walking energy over step height and speed (Fig. 6-1..6-8), CSV + PNG.
    EnergyMap(MapArgs),
    /// One step negotiation of the one-wheel rolling model (chapter 4).
    Rolling(RollingArgs),
    /// One leg cycle of the walking model (5.2) in a given time.
    Walking(WalkingArgs),
}

#[derive(Debug, ClapArgs)]
struct MapArgs {
    /// Output directory.
    #[arg(long, default_value = "out/energy-map")]
    out: PathBuf,
    /// Number of step heights from 0 to the study's largest (params/rolling.yaml).
    #[arg(long, default_value_t = 41)]
    heights: usize,
    /// Number of desired speeds across the study's range.
    #[arg(long, default_value_t = 21)]
    speeds: usize,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

#[derive(Debug, ClapArgs)]
struct RollingArgs {
    /// Step height h [m].
    #[arg(long, allow_hyphen_values = true)]
    step_height: f64,
    /// Desired speed ẋ_d [m/s].
    #[arg(long, allow_hyphen_values = true)]
    speed: f64,
    /// Directory for the trajectory CSV and plots.
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Debug, ClapArgs)]
struct WalkingArgs {
    /// Step height h [m].
    #[arg(long, allow_hyphen_values = true)]
    step_height: f64,
    /// Cycle time t_w [s].
    #[arg(long, allow_hyphen_values = true)]
    time: f64,
    /// Directory for the trajectory CSV and plots.
    #[arg(long)]
    out: Option<PathBuf>,
}

pub fn run(a: Args) -> CliResult {
    match a.what {
        What::EnergyMap(m) => run_map(m),
        What::Rolling(r) => run_rolling(r),
        What::Walking(w) => run_walking(w),
    }
}

fn write(path: &Path, text: &str) -> CliResult {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| CliError(format!("cannot create {}: {e}", d.display())))?;
    }
    std::fs::write(path, text).map_err(|e| CliError(format!("cannot write {}: {e}", path.display())))
}

fn opt(v: Option<f64>) -> String {
    v.map(|x| format!("{x}")).unwrap_or_default()
}

fn run_rolling(a: RollingArgs) -> CliResult {
    let p = RollingParams::load_default()?;
    let r = rolling::simulate(&p, a.step_height, a.speed, a.out.is_some())?;
    let handovers: Vec<_> = r
        .handovers
        .iter()
        .map(|h| json!({"t_s": h.t, "from": h.from as u8, "to": h.to as u8, "x_m": h.before[0], "y_m": h.before[1]}))
        .collect();
    let b = r.balance;
    let out = json!({
        "step_height_m": r.height, "speed_m_per_s": r.speed,
        "time_s": r.time, "energy_j": r.energy, "vehicle_energy_j": r.vehicle_energy,
        "low_step": r.low_step, "touched_riser": r.touched_riser,
        "energy_balance": {"electrical_in_j": b.electrical_in, "stored_change_j": b.stored_change,
            "damper_j": b.damper, "friction_j": b.friction, "resistance_j": b.resistance,
            "residual_j": b.residual, "relative_error": b.relative_error()},
        "handovers": handovers,
        "integrator": {"accepted": r.stats.accepted, "rejected": r.stats.rejected, "rhs_evals": r.stats.rhs_evals, "events": r.events},
    });
    println!("{}", serde_json::to_string_pretty(&out)?);
    if let Some(dir) = a.out {
        let mut csv = String::from(
            "t_s,stage,x_m,y_m,theta_rad,vx_m_per_s,vy_m_per_s,omega_rad_per_s,voltage_v,current_a,torque_nm,power_w,energy_j,normal_n\n",
        );
        for s in &r.trajectory {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                s.t, s.stage as u8, s.x, s.y, s.theta, s.vx, s.vy, s.omega, s.voltage, s.current, s.torque, s.power, s.energy, s.normal
            );
        }
        write(&dir.join("rolling_trajectory.csv"), &csv)?;
        let tag = format!("h = {:.3} m, desired speed {:.2} m/s", r.height, r.speed);
        let path: Vec<_> = r.trajectory.iter().map(|s| (s.x, s.y)).collect();
        let h = r.height;
        let rc = p.corner_radius_per_height * h;
        let d = p.step_distance_m;
        let step = vec![(0.0, 0.0), (d, 0.0), (d, h - rc), (d + rc, h), (d + p.end_past_riser_m + 0.1, h)];
        line_plot(
            dir.join("rolling_path.png"),
            &LinePlot::new(format!("Wheel centre path ({tag})"), "x [m]", "y [m]")
                .with(Series::line("wheel centre", path))
                .with(Series::line("step profile", step).mark(Mark::Dashed).color(6)),
        )?;
        let e: Vec<_> = r.trajectory.iter().map(|s| (s.t, s.energy)).collect();
        let pw: Vec<_> = r.trajectory.iter().map(|s| (s.t, s.power / 10.0)).collect();
        line_plot(
            dir.join("rolling_energy.png"),
            &LinePlot::new(format!("Wheel motor energy, eq. 6.3 ({tag})"), "time [s]", "energy [J]; power [W / 10]")
                .with(Series::line("drawn energy [J]", e))
                .with(Series::line("drawn power [W / 10]", pw)),
        )?;
        eprintln!("wrote {}", dir.display());
    }
    Ok(())
}

fn run_walking(a: WalkingArgs) -> CliResult {
    let m = WalkingModel::load_default()?;
    let r = m.simulate(a.step_height, a.time, a.out.is_some())?;
    let out = json!({
        "step_height_m": r.height, "time_s": r.time, "energy_j": r.energy,
        "segment_energy_j": {"lift": r.segment_energy[0], "forward": r.segment_energy[1], "body": r.segment_energy[2]},
        "mechanical_work_j": r.mechanical_work,
        "peak_leg_torque_nm": r.peak_leg_torque, "peak_leg_speed_rad_per_s": r.peak_leg_speed,
        "within_motor_limits": r.within_limits, "min_step_clearance_m": r.min_clearance,
    });
    println!("{}", serde_json::to_string_pretty(&out)?);
    if let Some(dir) = a.out {
        let mut csv = String::from(
            "t_s,segment,q1_rad,q2_rad,q3_rad,qd1_rad_per_s,qd2_rad_per_s,qd3_rad_per_s,tau1_nm,tau2_nm,tau3_nm,power_w,wheel_x_m,wheel_z_m,hip_x_m,hip_z_m\n",
        );
        for s in &r.trajectory {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                s.t,
                s.segment as u8,
                s.q[0],
                s.q[1],
                s.q[2],
                s.qd[0],
                s.qd[1],
                s.qd[2],
                s.tau[0],
                s.tau[1],
                s.tau[2],
                s.power,
                s.wheel[0],
                s.wheel[1],
                s.hip[0],
                s.hip[1]
            );
        }
        write(&dir.join("walking_trajectory.csv"), &csv)?;
        let tag = format!("h = {:.3} m, t_w = {:.2} s", r.height, r.time);
        let tau = |j: usize| r.trajectory.iter().map(|s| (s.t, s.tau[j])).collect::<Vec<_>>();
        line_plot(
            dir.join("walking_torques.png"),
            &LinePlot::new(format!("Joint torques, DeNOC inverse dynamics ({tag})"), "time [s]", "torque [N m]")
                .with(Series::line("joint 1 (hip; ankle in body phase)", tau(0)))
                .with(Series::line("joint 2 (knee)", tau(1)))
                .with(Series::line("joint 3 (wheel; hip in body phase)", tau(2))),
        )?;
        let wheel: Vec<_> = r.trajectory.iter().map(|s| (s.wheel[0], s.wheel[1])).collect();
        let hip: Vec<_> = r.trajectory.iter().map(|s| (s.hip[0], s.hip[1])).collect();
        let (d, h) = (m.leg.step_distance(), r.height);
        line_plot(
            dir.join("walking_paths.png"),
            &LinePlot::new(format!("Peristaltic gait paths ({tag})"), "x [m]", "z [m]")
                .with(Series::line("wheel centre", wheel))
                .with(Series::line("hip", hip))
                .with(Series::line("step", vec![(0.0, 0.0), (d, 0.0), (d, h), (d + 0.3, h)]).mark(Mark::Dashed).color(6)),
        )?;
        eprintln!("wrote {}", dir.display());
    }
    Ok(())
}

fn run_map(a: MapArgs) -> CliResult {
    if a.heights < 2 || a.speeds < 2 {
        return Err(CliError("--heights and --speeds must be at least 2".into()));
    }
    let rp = RollingParams::load_default()?;
    let wm = WalkingModel::load_default()?;
    let heights = energy_map::linspace(0.0, rp.max_step_height_m, a.heights);
    let speeds = energy_map::linspace(rp.min_speed_m_per_s, rp.max_speed_m_per_s, a.speeds);
    let threads = a.threads.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)).max(1);
    let n = heights.len() * speeds.len();
    let bar = if a.quiet { ProgressBar::hidden() } else { ProgressBar::new(n as u64) };
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} points, {elapsed} elapsed, ~{eta} left")
            .map_err(|e| CliError(e.to_string()))?
            .progress_chars("=> "),
    );
    bar.set_message("energy map");
    let start = Instant::now();
    let map = energy_map::compute(&rp, &wm, &heights, &speeds, threads, &|| bar.inc(1));
    let sweep_elapsed = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    // Walking over a wide range of times at a few heights (Fig. 6-6's curve beyond t_r).
    let times: Vec<f64> = (0..=40).map(|i| 0.1 * 10f64.powf(i as f64 / 20.0)).collect();
    let slice_heights: Vec<f64> = [0.0, 0.098, 0.196, 0.294, 0.392].into_iter().filter(|h| *h <= rp.max_step_height_m).collect();
    let walk_sweep = energy_map::walking_time_sweep(&wm, &slice_heights, &times);
    std::fs::create_dir_all(&a.out).map_err(|e| CliError(format!("cannot create {}: {e}", a.out.display())))?;
    write(&a.out.join("energy_map.csv"), &map_csv(&map))?;
    let mut csv = String::from("step_height_m,walking_time_s,walking_energy_j,error\n");
    for (h, t, e) in &walk_sweep {
        let _ = writeln!(
            csv,
            "{h},{t},{},{}",
            e.as_ref().map(|v| v.to_string()).unwrap_or_default(),
            e.as_ref().err().cloned().unwrap_or_default()
        );
    }
    write(&a.out.join("walking_time_sweep.csv"), &csv)?;
    let mut plots = map_plots(&map, &walk_sweep, &a.out)?;
    plots.push(decision_plot(&rp, &wm, &map, &a.out)?);
    let failed = map.points.iter().filter(|p| p.rolling.is_err()).count();
    let cheaper = map.points.iter().filter(|p| p.walking_cheaper() == Some(true)).count();
    let lowest_walking_cheaper =
        map.points.iter().filter(|p| p.walking_cheaper() == Some(true)).map(|p| p.height).fold(f64::INFINITY, f64::min);
    let out = json!({
        "points": n, "heights": heights.len(), "speeds": speeds.len(), "threads": threads,
        "sweep_seconds": sweep_elapsed, "total_seconds": start.elapsed().as_secs_f64(),
        "rolling_failed": failed, "walking_cheaper_points": cheaper,
        "lowest_height_walking_cheaper_m": if lowest_walking_cheaper.is_finite() { json!(lowest_walking_cheaper) } else { json!(null) },
        "max_energy_balance_error": map.points.iter().filter_map(|p| p.rolling.as_ref().ok()).map(|r| r.balance_error).fold(0.0, f64::max),
        "out": a.out.display().to_string(), "files": plots,
    });
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}

fn map_csv(map: &EnergyMap) -> String {
    let mut s = String::from(
        "step_height_m,speed_m_per_s,rolling_time_s,rolling_energy_j,rolling_vehicle_energy_j,rolling_balance_rel_error,climbed_riser,walking_energy_j,walking_within_motor_limits,walking_peak_torque_nm,walking_peak_speed_rad_per_s,walking_cheaper,decision,switch_time_s,error\n",
    );
    for p in &map.points {
        let r = p.rolling.as_ref().ok();
        let w = p.walking.as_ref().and_then(|w| w.as_ref().ok());
        let error = match (&p.rolling, &p.walking) {
            (Err(e), _) => e.clone(),
            (_, Some(Err(e))) => e.clone(),
            _ => String::new(),
        };
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},\"{}\"",
            p.height,
            p.speed,
            opt(r.map(|r| r.time)),
            opt(r.map(|r| r.energy)),
            opt(r.map(|r| r.vehicle_energy)),
            opt(r.map(|r| r.balance_error)),
            r.map(|r| r.climbed_riser.to_string()).unwrap_or_default(),
            opt(w.map(|w| w.energy)),
            w.map(|w| w.within_limits.to_string()).unwrap_or_default(),
            opt(w.map(|w| w.peak_leg_torque)),
            opt(w.map(|w| w.peak_leg_speed)),
            p.walking_cheaper().map(|b| b.to_string()).unwrap_or_default(),
            match p.decision {
                Some(Decision::KeepRolling) => "keep_rolling",
                Some(Decision::SwitchToWalking) => "switch_to_walking",
                None => "",
            },
            opt(p.switch_time),
            error.replace('"', "'"),
        );
    }
    s
}

fn grid(map: &EnergyMap, f: impl Fn(&MapPoint) -> Option<f64>) -> Vec<Vec<f64>> {
    // Rows are speeds (y), columns heights (x).
    (0..map.speeds.len()).map(|iv| (0..map.heights.len()).map(|ih| f(map.at(ih, iv)).unwrap_or(f64::NAN)).collect()).collect()
}

fn e_r(p: &MapPoint) -> Option<f64> {
    p.rolling.as_ref().ok().map(|r| r.energy)
}
fn t_r(p: &MapPoint) -> Option<f64> {
    p.rolling.as_ref().ok().map(|r| r.time)
}
fn e_w(p: &MapPoint) -> Option<f64> {
    p.walking.as_ref().and_then(|w| w.as_ref().ok()).map(|w| w.energy)
}

/// Indices of about `k` evenly spread entries of `0..n`.
fn pick(n: usize, k: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (0..k).map(|i| (i * (n - 1)) / (k - 1).max(1)).collect();
    v.dedup();
    v
}

fn map_plots(map: &EnergyMap, walk_sweep: &[(f64, f64, Result<f64, String>)], out: &Path) -> Result<Vec<String>, CliError> {
    let mut files = vec![];
    let hs = map.heights.clone();
    let vs = map.speeds.clone();
    let mut save_heat = |name: &str, hm: HeatMap| -> CliResult {
        heat_map(out.join(name), &hm)?;
        files.push(name.to_string());
        Ok(())
    };
    save_heat(
        "fig6-1_rolling_energy.png",
        HeatMap::new(
            "Rolling energy E_r (one wheel motor, eq. 6.3)",
            "step height h [m]",
            "desired speed [m/s]",
            "E_r [J]",
            hs.clone(),
            vs.clone(),
            grid(map, e_r),
        ),
    )?;
    save_heat(
        "fig6-1_rolling_time.png",
        HeatMap::new(
            "Rolling time to negotiate t_r",
            "step height h [m]",
            "desired speed [m/s]",
            "t_r [s]",
            hs.clone(),
            vs.clone(),
            grid(map, t_r),
        ),
    )?;
    save_heat(
        "fig6-2_walking_energy.png",
        HeatMap::new(
            "Walking energy E_w (one leg cycle in t_w = t_r, eq. 6.3), log scale",
            "step height h [m]",
            "desired speed [m/s] (sets t_w = t_r)",
            "log10(E_w / 1 J) [-]",
            hs.clone(),
            vs.clone(),
            grid(map, |p| e_w(p).filter(|e| *e > 0.0).map(f64::log10)),
        ),
    )?;
    // Where walking beats rolling: log10(E_w / E_r), contour at 0.
    let ratio = grid(map, |p| match (e_r(p), e_w(p)) {
        (Some(r), Some(w)) if r > 0.0 && w > 0.0 => Some((w / r).log10()),
        _ => None,
    });
    let mut hm = HeatMap::new(
        "Walking vs rolling: log10(E_w / E_r); below 0 walking is cheaper",
        "step height h [m]",
        "desired speed [m/s]",
        "log10(E_w / E_r) [-]",
        hs.clone(),
        vs.clone(),
        ratio,
    )
    .contour(0.0, "E_w = E_r");
    let cheaper: Vec<_> = map.points.iter().filter(|p| p.walking_cheaper() == Some(true)).map(|p| (p.height, p.speed)).collect();
    hm.overlay.push(Series::points("walking cheaper (Fig. 6-9 switches)", cheaper).color(4));
    save_heat("fig6-7_8_walking_vs_rolling.png", hm)?;

    let mut save_line = |name: &str, lp: LinePlot| -> CliResult {
        line_plot(out.join(name), &lp)?;
        files.push(name.to_string());
        Ok(())
    };
    // Slices at fixed speed over height (Fig. 6-3 / 6-4).
    let speed_idx = pick(vs.len(), 5);
    let mut lp = LinePlot::new("Rolling energy over step height (Fig. 6-3 / 6-5)", "step height h [m]", "E_r [J]");
    for &iv in &speed_idx {
        lp = lp.with(
            Series::line(format!("{:.1} m/s", vs[iv]), (0..hs.len()).map(|ih| (hs[ih], e_r(map.at(ih, iv)).unwrap_or(f64::NAN))).collect())
                .mark(Mark::LineAndPoints),
        );
    }
    save_line("fig6-3_rolling_energy_vs_height.png", lp)?;
    let mut lp = LinePlot::new("Walking energy over step height, t_w = t_r (Fig. 6-4)", "step height h [m]", "E_w [J] (log10)");
    for &iv in &speed_idx {
        let pts = (0..hs.len()).map(|ih| (hs[ih], e_w(map.at(ih, iv)).filter(|e| *e > 0.0).map(f64::log10).unwrap_or(f64::NAN))).collect();
        lp = lp.with(Series::line(format!("t_w = t_r at {:.1} m/s", vs[iv]), pts).mark(Mark::LineAndPoints));
    }
    save_line("fig6-4_walking_energy_vs_height.png", lp)?;
    // Slices at fixed height over time (Fig. 6-5 / 6-6).
    let height_idx = pick(hs.len(), 6);
    let mut lp = LinePlot::new("Rolling energy over time to negotiate, one line per height (Fig. 6-5)", "t_r [s]", "E_r [J]");
    for &ih in &height_idx {
        let mut pts: Vec<_> = (0..vs.len()).filter_map(|iv| Some((t_r(map.at(ih, iv))?, e_r(map.at(ih, iv))?))).collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        lp = lp.with(Series::line(format!("h = {:.3} m", hs[ih]), pts).mark(Mark::Points));
    }
    save_line("fig6-5_rolling_energy_vs_time.png", lp)?;
    let mut lp =
        LinePlot::new("Walking energy over cycle time (Fig. 6-6); dots: t_w = t_r of the map", "t_w [s] (log10)", "E_w [J] (log10)");
    let mut heights_seen: Vec<f64> = walk_sweep.iter().map(|w| w.0).collect();
    heights_seen.dedup();
    for (k, h) in heights_seen.iter().enumerate() {
        let pts: Vec<_> = walk_sweep.iter().filter(|w| w.0 == *h).filter_map(|w| Some((w.1.log10(), w.2.as_ref().ok()?.log10()))).collect();
        lp = lp.with(Series::line(format!("h = {h:.3} m"), pts).color(k));
    }
    for (k, h) in heights_seen.iter().enumerate() {
        if let Some(ih) = hs.iter().position(|x| (x - h).abs() < 1e-9) {
            let pts: Vec<_> = (0..vs.len()).filter_map(|iv| Some((t_r(map.at(ih, iv))?.log10(), e_w(map.at(ih, iv))?.log10()))).collect();
            lp = lp.with(Series::points("", pts).color(k));
        }
    }
    save_line("fig6-6_walking_energy_vs_time.png", lp)?;
    // The x-y plane of Fig. 6-7/6-8: each point (h, t_r), marked by the cheaper mode.
    let sel = |w: bool| {
        map.points.iter().filter(|p| p.walking_cheaper() == Some(w)).filter_map(|p| Some((p.height, t_r(p)?))).collect::<Vec<_>>()
    };
    let lp = LinePlot::new("Cheaper mode in the height-time plane (Fig. 6-7 / 6-8)", "step height h [m]", "time t = t_r = t_w [s]")
        .with(Series::points("rolling cheaper", sel(false)).color(0))
        .with(Series::points("walking cheaper", sel(true)).color(1));
    save_line("fig6-7_8_height_time_plane.png", lp)?;
    // Both energies at the slowest and fastest speed (log scale: walking spans 3 decades).
    let log = |v: Option<f64>| v.filter(|e| *e > 0.0).map(f64::log10).unwrap_or(f64::NAN);
    let mut lp = LinePlot::new("Rolling and walking energy over step height", "step height h [m]", "energy [J] (log10)");
    for (k, &iv) in [0, vs.len() - 1].iter().enumerate() {
        lp = lp
            .with(
                Series::line(format!("rolling, {:.1} m/s", vs[iv]), (0..hs.len()).map(|ih| (hs[ih], log(e_r(map.at(ih, iv))))).collect())
                    .color(2 * k),
            )
            .with(
                Series::line(
                    format!("walking, t_w = t_r at {:.1} m/s", vs[iv]),
                    (0..hs.len()).map(|ih| (hs[ih], log(e_w(map.at(ih, iv))))).collect(),
                )
                .mark(Mark::Dashed)
                .color(2 * k + 1),
            );
    }
    save_line("rolling_vs_walking_energy.png", lp)?;
    Ok(files)
}

/// Fig. 6-9 at work: for the highest step at the fastest speed, the measured rolling energy
/// over time against the walking prediction used as threshold, and when the rule switches.
fn decision_plot(rp: &RollingParams, wm: &WalkingModel, map: &EnergyMap, out: &Path) -> Result<String, CliError> {
    let name = "fig6-9_tentative_decision.png";
    let (ih, iv) = (map.heights.len() - 1, map.speeds.len() - 1);
    let (h, v) = (map.heights[ih], map.speeds[iv]);
    let run = rolling::simulate(rp, h, v, true)?;
    let walk = wm.simulate(h, run.time, false)?;
    let threshold = locomotion::decision::Threshold::from_walking_prediction(walk.energy)?;
    let e: Vec<_> = run.trajectory.iter().map(|s| (s.t, s.energy)).collect();
    let mut lp = LinePlot::new(
        format!("Tentative decision (Fig. 6-9): h = {h:.3} m, desired speed {v:.1} m/s"),
        "time since the negotiation began [s]",
        "energy [J]",
    )
    .with(Series::line("measured rolling energy E_r", e))
    .with(
        Series::line(
            format!("threshold T_t = predicted walking energy E_w = {:.0} J", walk.energy),
            vec![(0.0, walk.energy), (run.time, walk.energy)],
        )
        .mark(Mark::Dashed),
    );
    if let Some(ts) = locomotion::decision::switch_time(run.trajectory.iter().map(|s| (s.t, s.energy)), threshold) {
        lp = lp.with(Series::points(format!("E_r > T_t: switch to walking at {ts:.3} s"), vec![(ts, walk.energy)]).color(6));
    }
    line_plot(out.join(name), &lp)?;
    Ok(name.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_map_writes_csv_and_plots() {
        let dir = std::env::temp_dir().join(format!("cricket-analyze-test-{}", std::process::id()));
        run_map(MapArgs { out: dir.clone(), heights: 3, speeds: 2, threads: Some(2), quiet: true }).unwrap();
        let csv = std::fs::read_to_string(dir.join("energy_map.csv")).unwrap();
        assert_eq!(csv.lines().count(), 1 + 6);
        for f in ["fig6-1_rolling_energy.png", "fig6-6_walking_energy_vs_time.png", "fig6-7_8_walking_vs_rolling.png"] {
            assert!(dir.join(f).exists(), "{f}");
        }
        let _ = std::fs::remove_dir_all(dir);
        assert!(run_map(MapArgs { out: "x".into(), heights: 1, speeds: 2, threads: None, quiet: true }).is_err());
    }

    #[test]
    fn bad_rolling_input_is_a_one_line_error() {
        let e = run_rolling(RollingArgs { step_height: -0.1, speed: 4.0, out: None }).unwrap_err();
        assert!(e.0.contains("step height") && !e.0.contains('\n'), "{}", e.0);
        let e = run_rolling(RollingArgs { step_height: 0.1, speed: 40.0, out: None }).unwrap_err();
        assert!(e.0.contains("speed"), "{}", e.0);
    }
}
