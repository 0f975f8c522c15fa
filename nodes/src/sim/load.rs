//! Building a [`WorldSpec`] from the repository's files: `urdf/cricket.urdf`,
//! `params/sim.yaml` (section `sim`), `params/motors.yaml` (sections `motor.<kind>`) and
//! `params/robot.yaml` (the track height h_t).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use locomotion::motor::MotorParams;
use locomotion::params::{ParamSet, default_params_dir};

use super::{SimError, SimParams, WorldSpec};

/// Fully qualified name of the sim node: its section of the parameter files.
pub const NODE: &str = "/cricket_sim";
/// Name of the track height parameter in `params/robot.yaml` [m].
pub use locomotion::params::TRACK_HEIGHT_PARAM;

/// `urdf/cricket.urdf` of this repository (or `$CRICKET_URDF`).
pub fn default_urdf_path() -> PathBuf {
    std::env::var_os("CRICKET_URDF").map(PathBuf::from).unwrap_or_else(|| default_params_dir().join("..").join("urdf").join("cricket.urdf"))
}

fn perr(e: impl std::fmt::Display) -> SimError {
    SimError::Param(e.to_string())
}

/// The three parameter sets the sim reads, for the node `NODE`.
pub fn default_param_sets() -> Result<(ParamSet, ParamSet, ParamSet), SimError> {
    let dir = default_params_dir();
    let read = |f: &str| ParamSet::from_file(&dir.join(f), NODE).map_err(perr);
    Ok((read("sim.yaml")?, read("motors.yaml")?, read("robot.yaml")?))
}

/// Build the spec from a URDF file and the sim, motor and robot parameter sets.
pub fn spec_from(urdf_path: &Path, sim: &ParamSet, motors: &ParamSet, robot: &ParamSet) -> Result<WorldSpec, SimError> {
    let urdf = std::fs::read_to_string(urdf_path).map_err(|e| SimError::Urdf(format!("cannot read {}: {e}", urdf_path.display())))?;
    let sim_params: SimParams = sim.section("sim").map_err(perr)?;
    let mut table = BTreeMap::new();
    for kind in sim_params.motor_of_joint_kind.values() {
        let m: MotorParams = motors.section(&format!("motor.{kind}")).map_err(perr)?;
        table.insert(kind.clone(), m);
    }
    let h_t = robot.double(TRACK_HEIGHT_PARAM).map_err(perr)?;
    Ok(WorldSpec {
        urdf,
        urdf_source: urdf_path.display().to_string(),
        sim: sim_params,
        motors: table,
        sprocket_radius_m: locomotion::params::sprocket_radius_m(h_t),
    })
}

/// The spec of the repository's robot and parameter files, with `overrides` (e.g. `-p`
/// values or a study's step height) merged over `params/sim.yaml`.
pub fn default_spec_with(overrides: ParamSet) -> Result<WorldSpec, SimError> {
    let (mut sim, motors, robot) = default_param_sets()?;
    sim.merge(overrides);
    spec_from(&default_urdf_path(), &sim, &motors, &robot)
}

/// Track height h_t of `params/robot.yaml` [m].
pub fn track_height_m() -> Result<f64, SimError> {
    let robot = ParamSet::from_file(&default_params_dir().join("robot.yaml"), NODE).map_err(perr)?;
    robot.double(TRACK_HEIGHT_PARAM).map_err(perr)
}
