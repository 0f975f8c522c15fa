//! `cricket kinematics fk|ik --leg LEG --input FILE|-`: leg kinematics, JSON in and out.
//!
//! `fk` input: `{"q": {joint: rad}}` (joints of that leg, URDF names; left out = 0), or an
//! array of such objects. Output per state: `{"leg", "q": {joint: rad}, "position": [x, y, z]`
//! (leg tip = D-H frame 5, body frame `base_link`, m, by the D-H product eq. 7.2 / 7.7),
//! `"position_urdf"` (the same point along the URDF chain), `"dh_urdf_difference_m"`,
//! `"position_shoulder"` (in D-H frame 1), `"rotation"` (frame 5 in the body frame)`}`.
//!
//! `ik` input: `{"target": [x, y, z]` (body frame, m), `"case": "fixed-ankle" | "zero-abduction"
//! | "track-slope"` (default fixed-ankle, thesis Appendix C; aliases theta4 / theta1), `"ankle"`
//! (rad, for fixed-ankle, default `robot.ik_fixed_ankle_rad`), `"track_pitch"` (rad, q2 + q3 +
//! q4 for zero-abduction, default `robot.ik_level_track_pitch_rad`), `"up"` ([x, y, z], world
//! up in the body frame, default [0, 0, 1]) and `"rise"` (the track's ankle end above its tip
//! over its length, default 0: level) for track-slope, `"seed": {joint: rad}` (default
//! the home pose)`}`, or an array. Output: `{"leg", "case", "target", "solutions": [{"q",
//! "branch", "within_limits", "position_error_m"}], "chosen": {...}}`: every branch, and the
//! one within the limits nearest to the seed. No solution within the limits is an error.
use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::PathBuf;

use locomotion::kinematics::chain_fk::ChainFk;
use locomotion::kinematics::dh::{DhLeg, DhParams};
use locomotion::kinematics::ik::{self, IkCase};
use locomotion::model::{Leg, RobotModel, SerialChain, default_urdf_path};
use locomotion::params::load_default;
use nalgebra::{Isometry3, Vector3};
use serde_json::{Map, Value, json};

use super::{CliError, CliResult};

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Sub,
}

#[derive(Debug, clap::Subcommand)]
enum Sub {
    /// Leg tip position for joint values, by D-H and by the URDF chain.
    ///
    /// Input: {"q": {joint: rad}} (this leg's URDF joint names; left out = 0), or an array.
    /// Output: {"position": [x, y, z] (m, body frame, D-H eq. 7.7), "position_urdf",
    /// "dh_urdf_difference_m", "position_shoulder" (D-H frame 1), "rotation", "q", "leg"}.
    Fk(Io),
    /// All joint solutions for a tip target (Appendix C), and the one chosen.
    ///
    /// Input: {"target": [x, y, z] (m, body frame), "case": "fixed-ankle" (default) |
    /// "zero-abduction" | "track-slope", "ankle": rad (fixed-ankle; default -pi/2),
    /// "track_pitch": rad (zero-abduction, q2+q3+q4; default -pi/2 = track level), "up":
    /// [x, y, z] and "rise" (track-slope; default [0, 0, 1] and 0), "seed": {joint: rad}
    /// (default home pose)}, or an array. Output: {"solutions": [{"q", "branch",
    /// "within_limits", "position_error_m"}], "chosen": the solution within the limits nearest
    /// the seed, "case", "target", "leg"}. No solution within the limits: exit 2.
    Ik(Io),
}

#[derive(Debug, clap::Args)]
struct Io {
    /// Leg: FL, FR, RL or RR.
    #[arg(long)]
    leg: Leg,
    /// Robot description [default: the repository's urdf/cricket.urdf].
    #[arg(long)]
    urdf: Option<PathBuf>,
    /// Input JSON file (one object or an array of objects); `-` reads stdin.
    #[arg(long)]
    input: String,
}

/// What the two subcommands share: the model, the leg's chain and its D-H view.
pub struct LegKinematics {
    pub model: RobotModel,
    pub chain: SerialChain,
    pub dh: DhLeg,
}

impl LegKinematics {
    pub fn load(urdf: Option<PathBuf>, leg: Leg) -> Result<Self, CliError> {
        let urdf = urdf.unwrap_or_else(default_urdf_path);
        let model = RobotModel::from_urdf_file(&urdf).map_err(|e| CliError(format!("cannot load URDF {}: {e}", urdf.display())))?;
        let chain = model.leg(leg).map_err(|e| CliError(format!("URDF {}: leg {leg}: {e}", urdf.display())))?;
        let dh = DhLeg::from_model(&model, leg, DhParams::load_default()?)
            .map_err(|e| CliError(format!("URDF {}: leg {leg}: {e}", urdf.display())))?;
        Ok(LegKinematics { model, chain, dh })
    }

    /// Tip by the URDF chain for the 4 D-H joint values (track at 0: it does not move the tip).
    pub fn urdf_tip(&self, q: &[f64; 4]) -> Result<Vector3<f64>, CliError> {
        let mut fk = ChainFk::new(&self.chain);
        let mut qc = vec![0.0; self.chain.dof()];
        qc[..4].copy_from_slice(q);
        let poses = fk.compute(&self.chain, &Isometry3::identity(), &qc)?;
        Ok(poses[poses.len() - 1].translation.vector)
    }

    fn joint_map(&self, q: &[f64; 4]) -> Value {
        let m: Map<String, Value> = self.dh.joint_names.iter().zip(q).map(|(n, v)| (n.clone(), json!(v))).collect();
        Value::Object(m)
    }

    /// A `{joint: rad}` map into the leg's 4 joint values; left out = `default`.
    fn read_q(&self, v: Option<&Value>, field: &str, default: [f64; 4]) -> Result<[f64; 4], CliError> {
        let mut q = default;
        let Some(v) = v else { return Ok(q) };
        let obj = v.as_object().ok_or_else(|| CliError(format!("`{field}` must be an object {{joint: rad}}")))?;
        let track = self.chain.links.get(4).map(|l| l.joint_name.clone());
        for (name, val) in obj {
            let x = number(val, &format!("{field}.{name}"))?;
            match self.dh.joint_names.iter().position(|n| n == name) {
                Some(k) => q[k] = x,
                // The track angle is accepted (it is a joint of the leg) but moves no frame 5.
                None if Some(name) == track.as_ref() => {}
                None => {
                    return Err(CliError(format!(
                        "unknown joint `{name}` in `{field}` (leg {} has {})",
                        self.dh.leg,
                        self.dh.joint_names.join(", ")
                    )));
                }
            }
        }
        Ok(q)
    }
}

fn number(v: &Value, what: &str) -> Result<f64, CliError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(CliError(format!("`{what}` must be a finite number, got {v}"))),
    }
}

fn vec3(v: &Vector3<f64>) -> Value {
    json!([v.x, v.y, v.z])
}

fn read_input(input: &str) -> Result<Value, CliError> {
    let text = if input == "-" {
        let mut s = String::new();
        std::io::stdin().read_to_string(&mut s).map_err(|e| CliError(format!("cannot read stdin: {e}")))?;
        s
    } else {
        std::fs::read_to_string(input).map_err(|e| CliError(format!("cannot read {input}: {e}")))?
    };
    serde_json::from_str(&text).map_err(|e| CliError(format!("input {input} is not JSON: {e}")))
}

fn check_fields(obj: &Map<String, Value>, allowed: &[&str]) -> Result<(), CliError> {
    match obj.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => Err(CliError(format!("unknown field `{k}` (expected {})", allowed.join(", ")))),
        None => Ok(()),
    }
}

fn fk_one(lk: &LegKinematics, state: &Value) -> Result<Value, CliError> {
    let obj = state.as_object().ok_or_else(|| CliError("each fk input must be an object with `q`".into()))?;
    check_fields(obj, &["q"])?;
    let q = lk.read_q(Some(obj.get("q").ok_or_else(|| CliError("missing field `q`".into()))?), "q", [0.0; 4])?;
    let dh = lk.dh.tip_in_body(&q)?;
    let urdf = lk.urdf_tip(&q)?;
    let t = lk.dh.tip_pose_in_body(&q)?;
    let rot: Vec<Value> = (0..3).map(|r| json!([t[(r, 0)], t[(r, 1)], t[(r, 2)]])).collect();
    Ok(json!({
        "leg": lk.dh.leg.name(),
        "frame": lk.model.root().name,
        "q": lk.joint_map(&q),
        "position": vec3(&dh),
        "position_urdf": vec3(&urdf),
        "dh_urdf_difference_m": (dh - urdf).norm(),
        "position_shoulder": vec3(&lk.dh.tip_in_shoulder(&q)?),
        "rotation": rot,
    }))
}

/// Default θ4 and track pitch of the IK cases (`params/robot.yaml`).
pub fn ik_defaults() -> Result<(f64, f64), CliError> {
    let robot = load_default("robot.yaml", "/cricket")?;
    Ok((robot.double("robot.ik_fixed_ankle_rad")?, robot.double("robot.ik_level_track_pitch_rad")?))
}

fn ik_one(lk: &LegKinematics, state: &Value) -> Result<Value, CliError> {
    let obj = state.as_object().ok_or_else(|| CliError("each ik input must be an object with `target`".into()))?;
    check_fields(obj, &["target", "case", "ankle", "track_pitch", "up", "rise", "seed"])?;
    let target = obj.get("target").ok_or_else(|| CliError("missing field `target`".into()))?;
    let arr = target.as_array().filter(|a| a.len() == 3).ok_or_else(|| CliError("`target` must be [x, y, z] (m)".into()))?;
    let target = Vector3::new(number(&arr[0], "target[0]")?, number(&arr[1], "target[1]")?, number(&arr[2], "target[2]")?);
    let (ankle0, pitch0) = ik_defaults()?;
    let opt = |k: &str, d: f64| obj.get(k).map(|v| number(v, k)).unwrap_or(Ok(d));
    let case_name = match obj.get("case") {
        None => "fixed-ankle".to_string(),
        Some(v) => v.as_str().ok_or_else(|| CliError("`case` must be a string".into()))?.to_string(),
    };
    let case = match case_name.as_str() {
        "fixed-ankle" | "theta4" => {
            if obj.contains_key("track_pitch") {
                return Err(CliError("`track_pitch` belongs to case zero-abduction".into()));
            }
            IkCase::FixedAnkle { ankle: opt("ankle", ankle0)? }
        }
        "zero-abduction" | "theta1" => {
            if obj.contains_key("ankle") {
                return Err(CliError("`ankle` belongs to case fixed-ankle".into()));
            }
            IkCase::ZeroAbduction { track_pitch: opt("track_pitch", pitch0)? }
        }
        "track-slope" => {
            if obj.contains_key("ankle") || obj.contains_key("track_pitch") {
                return Err(CliError("case track-slope takes `up` and `rise`, not `ankle` or `track_pitch`".into()));
            }
            // World up in the body frame (a level body by default) and the track's slope.
            let up = match obj.get("up") {
                None => Vector3::z(),
                Some(v) => {
                    let a = v.as_array().filter(|a| a.len() == 3).ok_or_else(|| CliError("`up` must be [x, y, z]".into()))?;
                    let u = Vector3::new(number(&a[0], "up[0]")?, number(&a[1], "up[1]")?, number(&a[2], "up[2]")?);
                    u.try_normalize(1e-12).ok_or_else(|| CliError("`up` must not be zero".into()))?
                }
            };
            IkCase::TrackSlope { up, rise: opt("rise", 0.0)? }
        }
        other => return Err(CliError(format!("unknown case `{other}` (fixed-ankle, zero-abduction or track-slope)"))),
    };
    let home: [f64; 4] = std::array::from_fn(|k| {
        let (lo, hi) = lk.dh.limits[k];
        0.5 * (lo + hi)
    });
    let seed = lk.read_q(obj.get("seed"), "seed", home)?;
    let sols = ik::solve(&lk.dh, &target, case)?;
    let chosen = ik::choose(&sols, &seed)?;
    let show = |s: &ik::IkSolution| -> Result<Value, CliError> {
        let err = (lk.urdf_tip(&s.q)? - target).norm();
        Ok(json!({
            "q": lk.joint_map(&s.q),
            "branch": s.branch,
            "within_limits": s.within_limits,
            "position_error_m": err,
        }))
    };
    let all: Vec<Value> = sols.iter().map(show).collect::<Result<_, _>>()?;
    let mut case_json = BTreeMap::new();
    match case {
        IkCase::FixedAnkle { ankle } => case_json.insert("fixed-ankle", json!({"ankle": ankle})),
        IkCase::ZeroAbduction { track_pitch } => case_json.insert("zero-abduction", json!({"track_pitch": track_pitch})),
        IkCase::TrackSlope { up, rise } => case_json.insert("track-slope", json!({"up": vec3(&up), "rise": rise})),
    };
    Ok(json!({
        "leg": lk.dh.leg.name(),
        "frame": lk.model.root().name,
        "case": case_json,
        "target": vec3(&target),
        "solutions": all,
        "chosen": show(chosen)?,
    }))
}

pub fn run(args: Args) -> CliResult {
    let (is_fk, io) = match args.command {
        Sub::Fk(io) => (true, io),
        Sub::Ik(io) => (false, io),
    };
    let lk = LegKinematics::load(io.urdf.clone(), io.leg)?;
    let input = read_input(&io.input)?;
    let one = |v: &Value| if is_fk { fk_one(&lk, v) } else { ik_one(&lk, v) };
    let out = match &input {
        Value::Array(items) => Value::Array(
            items
                .iter()
                .enumerate()
                .map(|(i, v)| one(v).map_err(|CliError(m)| CliError(format!("input [{i}]: {m}"))))
                .collect::<Result<_, _>>()?,
        ),
        v => one(v)?,
    };
    let mut stdout = std::io::stdout().lock();
    match writeln!(stdout, "{out}").and_then(|()| stdout.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError(format!("cannot write the result: {e}"))),
        _ => Ok(()),
    }
}
