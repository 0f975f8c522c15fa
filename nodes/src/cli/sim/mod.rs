//! `cricket sim`: the simulated world without ROS.
//!
//! - `cricket sim bench [--json]`: steps per second, real-time factor and peak resident
//!   memory of the full robot on flat ground and towards a step (h_t), each with and
//!   without what the sim node computes for /tf (issue 18: its cost in steps/s).
//! - `cricket sim rolling-study [--json]`: rolling capability in the home configuration at
//!   a constant commanded speed for the step heights of `sim.study` (README table).
use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::tf2_msgs::TFMessage;

use std::path::PathBuf;

use super::CliResult;

mod rolling_map;
use crate::ros::robot_state::{RobotState, Throttle, isometry};
use crate::sim::{self, SimError};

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
    /// Rolling capability for steps of h_t .. 4 h_t (heights from params/sim.yaml); with
    /// --map, over step height x friction (params/maps.yaml) to a CSV and a PNG.
    RollingStudy {
        /// One JSON object per run.
        #[arg(long)]
        json: bool,
        /// Step heights in track heights h_t, comma separated (default: sim.study, or
        /// maps.rolling with --map).
        #[arg(long, value_delimiter = ',')]
        heights: Vec<f64>,
        #[command(flatten)]
        friction: super::FrictionArgs,
        /// The map over height x friction (frictions of maps.frictions, each edge bisected
        /// to maps.rolling.edge_resolution; floor and step alike).
        #[arg(long, conflicts_with_all = ["friction", "floor_friction", "step_friction"])]
        map: bool,
        /// With --map: the CSV of every run.
        #[arg(long, default_value = "out/rolling_map.csv", requires = "map")]
        csv: PathBuf,
        /// With --map: the map as a PNG.
        #[arg(long, default_value = "out/rolling_map.png", requires = "map")]
        plot: PathBuf,
        /// With --map: parallel worlds.
        #[arg(long, default_value_t = 2)]
        jobs: usize,
        /// With --map: no progress bar.
        #[arg(long)]
        quiet: bool,
    },
}

pub fn run(args: Args) -> CliResult {
    match args.command {
        Cmd::Bench { json, steps } => bench(json, steps),
        Cmd::RollingStudy { json, heights, friction, map, csv, plot, jobs, quiet } => {
            if map {
                rolling_map::run(&rolling_map::MapArgs { json, heights, csv, plot, jobs, quiet })
            } else {
                study(json, heights, friction.friction()?)
            }
        }
    }
}

fn bench(json: bool, steps: u64) -> CliResult {
    if steps == 0 {
        return Err(super::CliError("--steps must be at least 1".into()));
    }
    let spec = sim::load::default_spec_with(Default::default())?;
    let h_t = sim::load::track_height_m()?;
    let v = spec.sim.study.speed_m_s;
    let tf_hz = locomotion::params::load_default("sim.yaml", "/cricket_sim")?.double("robot_state.tf_publish_frequency_hz")?;
    for (name, h) in [("flat", 0.0), ("step", h_t)] {
        let plain = sim::scenario::bench(name, h, v, steps, |_| Ok(()))?;
        // The same run with what the node adds for /tf (at `robot_state.tf_publish_frequency_hz`
        // of params/sim.yaml): the frame tree of the joint state and body pose, the message
        // copy it publishes, and its CDR. DDS's own send is not in it (the negotiation's wall
        // time measures that; README "Seeing the robot").
        let mut robot: Option<RobotState> = None;
        let mut tf_bytes = 0usize;
        // Wall time inside the /tf work itself: the steps/s of two runs differ by a few % from
        // run to run on a loaded machine, this share of one run does not.
        let mut tf_wall = 0.0f64;
        let mut rate = Throttle::new(tf_hz).map_err(super::CliError)?;
        let mut tf_messages = 0u64;
        let tf = sim::scenario::bench(&format!("{name}+tf"), h, v, steps, |w| {
            if !rate.due(w.time_s()) {
                return Ok(());
            }
            tf_messages += 1;
            let t0 = std::time::Instant::now();
            let js = w.joint_states();
            let robot = match &mut robot {
                Some(r) => r,
                None => robot.insert(
                    RobotState::new(&spec.urdf, &js.iter().map(|j| j.name.clone()).collect::<Vec<_>>())
                        .map_err(|e| SimError::Urdf(e.to_string()))?,
                ),
            };
            let q: Vec<f64> = js.iter().map(|j| j.position).collect();
            let b = w.body_state();
            let stamp = Time::from_secs(w.time_s()).unwrap_or_default();
            let m = robot.tf(stamp, &q, &isometry(b.position, b.orientation)).map_err(|e| SimError::Urdf(e.to_string()))?.clone();
            let bytes = cdr_encoding::to_vec::<TFMessage, byteorder::LittleEndian>(&m).map_err(|e| SimError::Param(e.to_string()))?;
            tf_bytes = bytes.len();
            tf_wall += t0.elapsed().as_secs_f64();
            Ok(())
        })?;
        // The steps/s lost to /tf: its share of the run with it.
        let cost = 100.0 * tf_wall / tf.wall_s;
        let per_message_us = 1e6 * tf_wall / tf_messages.max(1) as f64;
        for r in [&plain, &tf] {
            if json {
                let mut j = serde_json::to_value(r)?;
                if r.scenario.ends_with("+tf") {
                    j["tf_cost_percent"] = cost.into();
                    j["tf_us_per_message"] = per_message_us.into();
                    j["tf_publish_frequency_hz"] = tf_hz.into();
                    j["tf_message_bytes"] = tf_bytes.into();
                }
                println!("{j}");
            } else {
                println!(
                    "{:<8} {:>8} steps in {:>6.2} s: {:>8.0} steps/s, {:>6.1} x real time, peak RSS {:.1} MB",
                    r.scenario, r.steps, r.wall_s, r.steps_per_s, r.real_time_factor, r.peak_rss_mb
                );
            }
        }
        if !json {
            println!(
                "{name}: /tf at {tf_hz} Hz takes {cost:.2} % of the run's wall time ({per_message_us:.1} us and {tf_bytes} bytes of CDR a message)"
            );
        }
    }
    Ok(())
}

fn study(json: bool, heights: Vec<f64>, friction: sim::Friction) -> CliResult {
    let mut o = locomotion::params::ParamSet::new();
    friction.apply(&mut o);
    let spec = sim::load::default_spec_with(o)?;
    let h_t = sim::load::track_height_m()?;
    let s = &spec.sim.study;
    if heights.iter().any(|h| !h.is_finite() || *h < 0.0) {
        return Err(super::CliError(format!("--heights {heights:?}: need finite values >= 0")));
    }
    let heights = if heights.is_empty() { s.heights_in_track_heights.clone() } else { heights };
    if !json {
        println!(
            "rolling in the home configuration at {} m/s, h_t = {} m, friction floor {} / step {}, timeout {} s",
            s.speed_m_s, h_t, spec.sim.floor_friction, spec.sim.step.friction, s.timeout_s
        );
        println!(
            "| step | height [m] | climbed | stalled pair | negotiation time [s] | E_Rw [J] | E_Rr [J] | total drawn [J] (legs / tracks) | largest leg joint off home | leg motor at its limit [s] |"
        );
        println!("|---|---|---|---|---|---|---|---|---|---|");
    }
    for k in &heights {
        let r = sim::scenario::rolling_run(&sim::scenario::RollingRun {
            step_height_m: k * h_t,
            speed_m_s: s.speed_m_s,
            timeout_s: s.timeout_s,
            friction,
            home_deviation_limit_rad: s.home_deviation_limit_rad,
        })?;
        if json {
            println!("{}", rolling_map::row_json(&r));
        } else {
            let f = |x: Option<f64>| x.map(|v| format!("{v:.2}")).unwrap_or_else(|| "-".into());
            println!(
                "| {k} h_t | {:.3} | {} | {} | {}{} | {} | {} | {:.1} ({:.1} / {:.1}) | {:.3} rad ({}){} | {:.2} |",
                r.step_height_m,
                if r.climbed { "yes" } else { "no" },
                r.stalled_pair.map_or("-", |p| if p == sim::scenario::Pair::Front { "front" } else { "rear" }),
                f(r.negotiation_time_s),
                if r.climbed { "" } else { " (not on top)" },
                f(r.energy_whole_j),
                f(r.energy_rear_j),
                r.energy_total_j,
                r.energy_legs_j,
                r.energy_tracks_j,
                r.max_leg_deviation_rad,
                r.max_leg_deviation_joint,
                if r.legs_left_home { ", left home" } else { "" },
                r.leg_current_limit_s,
            );
        }
    }
    Ok(())
}
