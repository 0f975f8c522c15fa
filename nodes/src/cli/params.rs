//! `cricket params`: what a node gets from parameter files, after `/**` and its own section.
use std::path::PathBuf;

use locomotion::params::{ParamSet, default_params_dir};

use super::CliResult;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Fully qualified node name, e.g. /cricket_sim.
    #[arg(long, default_value = "/cricket")]
    node: String,
    /// Parameter files (default: every .yaml file in params/).
    files: Vec<PathBuf>,
}

pub fn run(args: Args) -> CliResult {
    let files = if args.files.is_empty() {
        let mut v: Vec<PathBuf> = std::fs::read_dir(default_params_dir())?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
            .collect();
        v.sort();
        v
    } else {
        args.files
    };
    let mut set = ParamSet::new();
    for f in &files {
        set.merge(ParamSet::from_file(f, &args.node)?);
    }
    for (name, value) in set.iter() {
        println!("{name}: {value}");
    }
    Ok(())
}
