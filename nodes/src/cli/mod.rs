//! The `cricket` command line. One file per subcommand; this file only dispatches.
//!
//! Contract for scripts: results go to stdout (JSON where a subcommand says so), a failure
//! is one line `error: ...` on stderr and exit status 2.
use std::process::ExitCode;

use clap::{Parser, Subcommand};

pub mod analyze;
pub mod bag;
pub mod calibrate;
pub mod decision_map;
pub mod dynamics;
pub mod kinematics;
pub mod maps;
pub mod model;
pub mod negotiate;
pub mod params;
pub mod predict;
pub mod sim;

#[derive(Debug, Parser)]
#[command(name = "cricket", version, about = "Cricket: autonomous locomotion mode transition of a track-legged quadruped")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Show the parameters a node would get from parameter files.
    Params(params::Args),
    /// The chapter 4-6 models without ROS: rolling and walking energy, the energy map.
    Analyze(analyze::Args),
    /// Record, inspect and replay rosbag2 bags (MCAP, Jazzy).
    Bag(bag::Args),
    /// Run one step negotiation through the whole node graph (sim, energy monitor, gait,
    /// transition) in lockstep and summarize it.
    Negotiate(negotiate::Args),
    /// Run the node graph live in real time until Ctrl-C (for rclpy echo / plot / record).
    Launch(negotiate::LaunchArgs),
    /// Leg forward / inverse kinematics (D-H, URDF chain, Appendix C), JSON in and out.
    Kinematics(kinematics::Args),
    /// Summary of the robot model: links, joints, masses, home pose, FK and IK checks.
    Model(model::Args),
    /// DeNOC dynamics of the robot with its body fixed: inverse, forward, mass matrix (JSON).
    Dynamics(dynamics::Args),
    /// The simulated world without ROS: bench (speed, memory) and the rolling study.
    Sim(sim::Args),
    /// Measure the climbing gaits' walking energy over step heights in the sim and write
    /// the threshold table (params/thresholds.yaml).
    Calibrate(calibrate::Args),
    /// Predict the walking thresholds T_wb, T_rb of a step from the model alone (no sim).
    Predict(predict::Args),
    /// Negotiate every step height x friction with and without the transition and map
    /// which outcome wins (resumable, shardable; params/maps.yaml).
    DecisionMap(decision_map::Args),
}

/// A failure the user can act on: printed as one line, exit status 2.
#[derive(Debug)]
pub struct CliError(pub String);

impl<E: std::fmt::Display> From<E> for CliError {
    fn from(e: E) -> Self {
        CliError(e.to_string())
    }
}

pub type CliResult = Result<(), CliError>;

/// The terrain friction options shared by `sim rolling-study`, `negotiate`, `calibrate`,
/// `launch` and `decision-map` (issue 21); unset options keep `params/sim.yaml`'s values.
#[derive(Debug, Clone, Copy, Default, clap::Args)]
pub struct FrictionArgs {
    /// Friction coefficient of the floor and the step alike [-].
    #[arg(long, value_name = "MU", conflicts_with_all = ["floor_friction", "step_friction"])]
    pub friction: Option<f64>,
    /// Friction coefficient of the floor [-].
    #[arg(long, value_name = "MU")]
    pub floor_friction: Option<f64>,
    /// Friction coefficient of the step (riser, edge and top) [-].
    #[arg(long, value_name = "MU")]
    pub step_friction: Option<f64>,
}

impl FrictionArgs {
    /// The friction these options set, checked (finite, >= 0).
    pub fn friction(&self) -> Result<crate::sim::Friction, CliError> {
        let f = crate::sim::Friction { floor: self.friction.or(self.floor_friction), step: self.friction.or(self.step_friction) };
        f.validate()?;
        Ok(f)
    }
}

pub fn main() -> ExitCode {
    // A reader that stops early (`cricket sim bench --json | head -1`) ends the command the
    // way it ends any Unix tool, by SIGPIPE, instead of a panic in `println!` (Rust ignores
    // SIGPIPE by default). Safe here: the CLI's only pipes are its own standard streams (node
    // processes get /dev/null and log files; DDS is UDP).
    // SAFETY: called first thing in main, before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Params(a) => params::run(a),
        Command::Analyze(a) => analyze::run(a),
        Command::Bag(a) => bag::run(a),
        Command::Negotiate(a) => negotiate::run(a),
        Command::Launch(a) => negotiate::launch(a),
        Command::Kinematics(a) => kinematics::run(a),
        Command::Model(a) => model::run(a),
        Command::Dynamics(a) => dynamics::run(a),
        Command::Sim(a) => sim::run(a),
        Command::Calibrate(a) => calibrate::run(a),
        Command::Predict(a) => predict::run(a),
        Command::DecisionMap(a) => decision_map::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError(msg)) => {
            eprintln!("error: {}", msg.lines().next().unwrap_or("unknown error"));
            ExitCode::from(2)
        }
    }
}
