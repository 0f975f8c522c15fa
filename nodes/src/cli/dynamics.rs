//! `cricket dynamics inverse|forward|mass-matrix`: DeNOC dynamics of the robot of a URDF
//! with its root (the body) fixed, JSON in and out.
//!
//! Input (`--input FILE`, `-` for stdin): one state object or an array of them:
//! `{"q": {joint: rad}, "qd": {joint: rad/s}, "qdd": {joint: rad/s²} | "tau": {joint: N·m},
//! "gravity": [x, y, z] (m/s², default [0, 0, -9.81])}`. Joints left out of a map are 0.
//! `inverse` needs q, qd, qdd and prints `{"tau": {joint: N·m}}`; `forward` needs q, qd, tau
//! and prints `{"qdd": {joint: rad/s²}}`; `mass-matrix` needs q and prints
//! `{"joints": [...], "M": [[kg·m²]]}`. Every movable joint of the URDF is in the output;
//! an array of states gives an array of results.
use std::io::{Read, Write};
use std::path::PathBuf;

use locomotion::dynamics::TreeDynamics;
use locomotion::model::{RobotModel, default_urdf_path};
use nalgebra::Vector3;
use serde_json::{Map, Value};

use super::{CliError, CliResult};

/// Standard gravity of the CLI contract [m/s²], base frame z up: (0, 0, −g0) with
/// g0 = 9.81 m/s² (the value the command-line contract fixes).
const DEFAULT_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

const FIELDS: [&str; 5] = ["q", "qd", "qdd", "tau", "gravity"];

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Sub,
}

#[derive(Debug, clap::Subcommand)]
enum Sub {
    /// Joint torques for given angles, rates and accelerations (recursive DeNOC ID).
    Inverse(Io),
    /// Joint accelerations for given angles, rates and torques (O(n) DeNOC FD).
    Forward(Io),
    /// Generalized inertia matrix at given angles (block diagonal: one block per leg).
    MassMatrix(Io),
}

#[derive(Debug, clap::Args)]
struct Io {
    /// Robot description [default: the repository's urdf/cricket.urdf].
    #[arg(long)]
    urdf: Option<PathBuf>,
    /// State file (JSON: one state or an array of states); `-` reads stdin.
    #[arg(long)]
    input: String,
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Inverse,
    Forward,
    MassMatrix,
}

pub fn run(args: Args) -> CliResult {
    let (kind, io) = match args.command {
        Sub::Inverse(io) => (Kind::Inverse, io),
        Sub::Forward(io) => (Kind::Forward, io),
        Sub::MassMatrix(io) => (Kind::MassMatrix, io),
    };
    let out = evaluate(kind, &io)?;
    let mut stdout = std::io::stdout().lock();
    match writeln!(stdout, "{out}").and_then(|()| stdout.flush()) {
        // A reader that stops early (`| head`) is not a failure of this command.
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError(format!("cannot write the result: {e}"))),
        _ => Ok(()),
    }
}

fn evaluate(kind: Kind, io: &Io) -> Result<Value, CliError> {
    let urdf = io.urdf.clone().unwrap_or_else(default_urdf_path);
    let model = RobotModel::from_urdf_file(&urdf).map_err(|e| CliError(format!("cannot load URDF {}: {e}", urdf.display())))?;
    let mut tree = TreeDynamics::new(&model).map_err(|e| CliError(format!("URDF {}: {e}", urdf.display())))?;
    let text = if io.input == "-" {
        let mut s = String::new();
        std::io::stdin().read_to_string(&mut s).map_err(|e| CliError(format!("cannot read stdin: {e}")))?;
        s
    } else {
        std::fs::read_to_string(&io.input).map_err(|e| CliError(format!("cannot read state file {}: {e}", io.input)))?
    };
    let input: Value = serde_json::from_str(&text).map_err(|e| {
        let hint = if text.contains("NaN") || text.contains("Infinity") { " (NaN and Infinity are not JSON numbers)" } else { "" };
        CliError(format!("state file is not valid JSON: {e}{hint}"))
    })?;
    match input {
        Value::Array(states) => {
            let mut out = Vec::with_capacity(states.len());
            for (i, s) in states.iter().enumerate() {
                out.push(one(kind, &mut tree, s).map_err(|CliError(m)| CliError(format!("state {i}: {m}")))?);
            }
            Ok(Value::Array(out))
        }
        s => one(kind, &mut tree, &s),
    }
}

fn one(kind: Kind, tree: &mut TreeDynamics, state: &Value) -> Result<Value, CliError> {
    let Value::Object(obj) = state else {
        return Err(CliError("a state must be a JSON object with q, qd, qdd or tau".into()));
    };
    if let Some(k) = obj.keys().find(|k| !FIELDS.contains(&k.as_str())) {
        return Err(CliError(format!("unknown field `{k}` (expected one of {})", FIELDS.join(", "))));
    }
    let names = tree.joint_names().to_vec();
    let q = joint_map(obj, "q", &names)?;
    let gravity = gravity(obj)?;
    let map_of = |v: &[f64]| -> Result<Value, CliError> {
        let mut m = Map::new();
        for (name, &x) in names.iter().zip(v) {
            m.insert(name.clone(), number(x)?);
        }
        Ok(Value::Object(m))
    };
    Ok(match kind {
        Kind::Inverse => {
            let qd = joint_map(obj, "qd", &names)?;
            let qdd = joint_map(obj, "qdd", &names)?;
            let tau = tree.inverse(&q, &qd, &qdd, gravity)?;
            serde_json::json!({ "tau": map_of(tau.as_slice())? })
        }
        Kind::Forward => {
            let qd = joint_map(obj, "qd", &names)?;
            let tau = joint_map(obj, "tau", &names)?;
            let qdd = tree.forward(&q, &qd, &tau, gravity)?;
            serde_json::json!({ "qdd": map_of(qdd.as_slice())? })
        }
        Kind::MassMatrix => {
            let m = tree.mass_matrix(&q)?;
            let mut rows = Vec::with_capacity(m.nrows());
            for i in 0..m.nrows() {
                rows.push(Value::Array((0..m.ncols()).map(|j| number(m[(i, j)])).collect::<Result<_, _>>()?));
            }
            serde_json::json!({ "joints": names, "M": rows })
        }
    })
}

fn number(x: f64) -> Result<Value, CliError> {
    serde_json::Number::from_f64(x).map(Value::Number).ok_or_else(|| CliError(format!("result {x} is not finite")))
}

/// A required map from movable joint name to a finite number; joints left out are 0.
fn joint_map(obj: &Map<String, Value>, field: &str, names: &[String]) -> Result<Vec<f64>, CliError> {
    let v = obj.get(field).ok_or_else(|| CliError(format!("missing field `{field}`")))?;
    let Value::Object(m) = v else {
        return Err(CliError(format!("`{field}` must be an object mapping joint names to numbers")));
    };
    let mut out = vec![0.0; names.len()];
    for (joint, x) in m {
        let k = names
            .iter()
            .position(|n| n == joint)
            .ok_or_else(|| CliError(format!("`{field}`: unknown joint `{joint}` (not a movable joint of the URDF)")))?;
        let x = x
            .as_f64()
            .filter(|x| x.is_finite())
            .ok_or_else(|| CliError(format!("`{field}`.`{joint}` must be a finite number, got {x}")))?;
        out[k] = x;
    }
    Ok(out)
}

fn gravity(obj: &Map<String, Value>) -> Result<Vector3<f64>, CliError> {
    let Some(v) = obj.get("gravity") else {
        return Ok(Vector3::from(DEFAULT_GRAVITY));
    };
    let bad = || CliError(format!("`gravity` must be an array of 3 finite numbers [m/s²], got {v}"));
    let a = v.as_array().filter(|a| a.len() == 3).ok_or_else(bad)?;
    let mut g = [0.0; 3];
    for (i, x) in a.iter().enumerate() {
        g[i] = x.as_f64().filter(|x| x.is_finite()).ok_or_else(bad)?;
    }
    Ok(Vector3::from(g))
}
