//! `cricket sim`: the simulated world without ROS.
//!
//! - `cricket sim bench [--json]`: steps per second, real-time factor and peak resident
//!   memory of the full robot on flat ground and towards a step (h_t).
//! - `cricket sim rolling-study [--json]`: rolling capability in the home configuration at
//!   a constant commanded speed for the step heights of `sim.study` (README table).
use super::CliResult;
use crate::sim;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Debug, clap::Subcommand)]
enum Cmd {
    /// Speed and memory of the sim: flat ground and a step of h_t.
    Bench {
        /// One JSON object per scenario (scenario, steps_per_s, real_time_factor, peak_rss_mb).
        #[arg(long)]
        json: bool,
        /// Physics steps per scenario.
        #[arg(long, default_value_t = 10_000)]
        steps: u64,
    },
    /// Rolling capability for steps of h_t .. 4 h_t (heights from params/sim.yaml).
    RollingStudy {
        /// One JSON object per step height.
        #[arg(long)]
        json: bool,
        /// Step heights in track heights h_t, comma separated (default: sim.study).
        #[arg(long, value_delimiter = ',')]
        heights: Vec<f64>,
    },
}

pub fn run(args: Args) -> CliResult {
    match args.command {
        Cmd::Bench { json, steps } => bench(json, steps),
        Cmd::RollingStudy { json, heights } => study(json, heights),
    }
}

fn bench(json: bool, steps: u64) -> CliResult {
    if steps == 0 {
        return Err(super::CliError("--steps must be at least 1".into()));
    }
    let spec = sim::load::default_spec_with(Default::default())?;
    let h_t = sim::load::track_height_m()?;
    let v = spec.sim.study.speed_m_s;
    for (name, h) in [("flat", 0.0), ("step", h_t)] {
        let r = sim::scenario::bench(name, h, v, steps)?;
        if json {
            println!("{}", serde_json::to_string(&r)?);
        } else {
            println!(
                "{:<5} {:>8} steps in {:>6.2} s: {:>8.0} steps/s, {:>6.1} x real time, peak RSS {:.1} MB",
                r.scenario, r.steps, r.wall_s, r.steps_per_s, r.real_time_factor, r.peak_rss_mb
            );
        }
    }
    Ok(())
}

fn study(json: bool, heights: Vec<f64>) -> CliResult {
    let spec = sim::load::default_spec_with(Default::default())?;
    let h_t = sim::load::track_height_m()?;
    let s = &spec.sim.study;
    if heights.iter().any(|h| !h.is_finite() || *h < 0.0) {
        return Err(super::CliError(format!("--heights {heights:?}: need finite values >= 0")));
    }
    let heights = if heights.is_empty() { s.heights_in_track_heights.clone() } else { heights };
    if !json {
        println!("rolling in the home configuration at {} m/s, h_t = {} m, timeout {} s", s.speed_m_s, h_t, s.timeout_s);
        println!("| step | height [m] | climbed | negotiation time [s] | E_Rw [J] | E_Rr [J] | total drawn [J] (legs / tracks) |");
        println!("|---|---|---|---|---|---|---|");
    }
    for k in &heights {
        let r = sim::scenario::rolling_run(&sim::scenario::RollingRun {
            step_height_m: k * h_t,
            speed_m_s: s.speed_m_s,
            timeout_s: s.timeout_s,
        })?;
        if json {
            println!("{}", serde_json::to_string(&r)?);
        } else {
            let f = |x: Option<f64>| x.map(|v| format!("{v:.2}")).unwrap_or_else(|| "-".into());
            println!(
                "| {k} h_t | {:.3} | {} | {}{} | {} | {} | {:.1} ({:.1} / {:.1}) |",
                r.step_height_m,
                if r.climbed { "yes" } else { "no" },
                f(r.negotiation_time_s),
                if r.climbed { "" } else { " (not on top)" },
                f(r.energy_whole_j),
                f(r.energy_rear_j),
                r.energy_total_j,
                r.energy_legs_j,
                r.energy_tracks_j
            );
        }
    }
    Ok(())
}
