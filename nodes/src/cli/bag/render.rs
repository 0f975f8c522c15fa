//! `cricket bag render BAG [--out FILE] [--gif]`: the side-view filmstrip of a recorded run, or
//! an animated GIF of it (`crate::plot::filmstrip`, the pictures `cricket negotiate` draws).
//!
//! Topics are found by type, so a remapped or namespaced bag renders too: the robot from the
//! bag's `std_msgs/String` robot description (else `urdf/cricket.urdf`), its poses from `/tf`
//! (else from `sensor_msgs/JointState` and `nav_msgs/Odometry` of the same stamp), the panels from
//! `cricket_msgs/LocomotionMode`, `GaitStatus` and `NegotiationEvent`, the step from `StepDescription`. A damaged
//! bag is drawn from its readable part, and the command then fails with what is wrong.
use std::path::{Path, PathBuf};

use cricket_msgs::cricket::{GaitStatus, LocomotionMode, NegotiationEvent, StepDescription};
use cricket_msgs::nav_msgs::Odometry;
use cricket_msgs::sensor_msgs::JointState;
use cricket_msgs::std_msgs::StringMsg;
use cricket_msgs::tf2_msgs::TFMessage;
use locomotion::model::{RobotModel, default_urdf_path};

use super::RenderArgs;
use crate::bag::{BagMessage, BagReader};
use crate::cli::{CliError, CliResult};
use crate::plot::filmstrip::{Film, FilmOptions, filmstrip, gif};

/// The robot of the bag (its first robot description that parses, else the repository's
/// URDF) and whether the bag has /tf.
fn robot_of(reader: &BagReader) -> Result<(RobotModel, String, bool), CliError> {
    let (mut robot, mut has_tf) = (None, false);
    for m in reader.messages() {
        has_tf |= m.is::<TFMessage>() && m.topic.name == "/tf";
        if robot.is_none()
            && m.is::<StringMsg>()
            && m.topic.name.ends_with("robot_description")
            && let Ok(s) = m.decode::<StringMsg>()
            && let Ok(model) = RobotModel::from_urdf_str(&s.data)
        {
            robot = Some((model, m.topic.name.to_string()));
        }
    }
    let (model, from) = match robot {
        Some(r) => r,
        None => {
            let path = default_urdf_path();
            (RobotModel::from_urdf_file(&path).map_err(|e| CliError(format!("{}: {e}", path.display())))?, path.display().to_string())
        }
    };
    Ok((model, from, has_tf))
}

/// Feed one bag message to the film; messages of other types are not for it. The poses come
/// from /tf when the bag has it (`use_tf`, as `cricket negotiate` draws them live), else from
/// the joint states with the odometry.
pub fn feed(film: &mut Film, m: &BagMessage, use_tf: bool) -> Result<(), String> {
    if use_tf {
        if m.is::<TFMessage>() && m.topic.name == "/tf" {
            film.tf(&m.decode()?);
        }
    } else if m.is::<JointState>() {
        film.joint_states(&m.decode()?);
    } else if m.is::<Odometry>() {
        film.odom(&m.decode()?);
    }
    if m.is::<LocomotionMode>() {
        film.mode(&m.decode()?);
    } else if m.is::<GaitStatus>() {
        film.gait_status(&m.decode()?);
    } else if m.is::<NegotiationEvent>() {
        film.event(&m.decode()?);
    } else if m.is::<StepDescription>() {
        film.step(&m.decode()?);
    }
    Ok(())
}

fn default_out(bag: &Path, gif: bool) -> PathBuf {
    let stem = bag.file_stem().map_or("bag".into(), |s| s.to_string_lossy().to_string());
    PathBuf::from("out").join(format!("{stem}_{}", if gif { "film.gif" } else { "filmstrip.png" }))
}

pub fn run(a: RenderArgs) -> CliResult {
    let options = FilmOptions::load_default().map_err(CliError)?;
    let reader = BagReader::open(&a.bag)?;
    let (model, robot_from, use_tf) = robot_of(&reader)?;
    let mut film = Film::new(model, options.pose_frequency_hz).map_err(CliError)?;
    let mut it = reader.messages();
    let mut bad = 0usize;
    for m in it.by_ref() {
        if let Err(e) = feed(&mut film, &m, use_tf) {
            // A malformed message is skipped with a warning; the rest still draws.
            if bad == 0 {
                eprintln!("warning: {e}");
            }
            bad += 1;
        }
    }
    if bad > 1 {
        eprintln!("warning: {bad} messages could not be decoded and were skipped");
    }
    let out = a.out.clone().unwrap_or_else(|| default_out(&a.bag, a.gif));
    if let Some(d) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| CliError(format!("cannot create {}: {e}", d.display())))?;
    }
    let (n, what) = if a.gif { (gif(&out, &film, &options)?, "frames") } else { (filmstrip(&out, &film, &options)?, "panels") };
    let size = std::fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
    if a.json {
        let panels: Vec<serde_json::Value> =
            film.panels().iter().map(|(m, p)| serde_json::json!({"t_s": m.t_s, "pose_t_s": p.t_s, "label": m.label})).collect();
        let j = serde_json::json!({"out": out.display().to_string(), "bytes": size, "kind": what, "count": n, "robot_from": robot_from, "panels": panels});
        println!("{j}");
    } else {
        println!("{}: {n} {what}, {:.2} MB (robot from {robot_from})", out.display(), size as f64 / 1e6);
    }
    if let Some(d) = it.damage().first() {
        return Err(CliError(format!("drawn from the readable part only: {d}")));
    }
    Ok(())
}
