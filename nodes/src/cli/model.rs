//! `cricket model [--urdf FILE]`: a human-readable summary that shows the robot model working:
//! links and masses, joints and limits, the legs' share of the mass, the home pose, the leg
//! tips by D-H (eq. 7.2 / 7.7) against the URDF chain, an inverse kinematics round trip per
//! leg (Appendix C), and the static stability margin of the home stance (ch. 8).
use std::fmt::Write as _;
use std::path::PathBuf;

use locomotion::kinematics::ik::{self, IkCase};
use locomotion::model::{JointType, Leg, LegJoint, RobotModel, default_urdf_path};
use locomotion::params::load_default;
use locomotion::stability::robot_stability_margin;
use nalgebra::{Isometry3, Point3};

use super::kinematics::{LegKinematics, ik_defaults};
use super::{CliError, CliResult};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Robot description [default: the repository's urdf/cricket.urdf].
    #[arg(long)]
    urdf: Option<PathBuf>,
}

fn deg(r: f64) -> f64 {
    r.to_degrees()
}

pub fn run(args: Args) -> CliResult {
    let path = args.urdf.clone().unwrap_or_else(default_urdf_path);
    let model = RobotModel::from_urdf_file(&path).map_err(|e| CliError(format!("cannot load URDF {}: {e}", path.display())))?;
    let mut o = String::new();
    let w = &mut o;
    let total = model.total_mass();
    writeln!(w, "robot `{}` from {}", model.name(), path.display()).ok();
    writeln!(
        w,
        "{} links, {} joints ({} movable), total mass {:.3} kg, root `{}`",
        model.links().len(),
        model.joints().len(),
        model.movable_joint_indices().len(),
        total,
        model.root().name
    )
    .ok();
    writeln!(w, "\nlinks (mass kg, centre of mass in the link frame m, principal moments kg m^2):").ok();
    for l in model.links() {
        let mut ev: Vec<f64> = l.inertial.inertia.symmetric_eigenvalues().iter().copied().collect();
        ev.sort_by(f64::total_cmp);
        let parent = l.parent_joint.map(|j| model.joints()[j].name.as_str()).unwrap_or("-");
        writeln!(
            w,
            "  {:<14} {:>6.3}  com ({:>7.4}, {:>7.4}, {:>7.4})  I ({:.2e}, {:.2e}, {:.2e})  parent joint {}",
            l.name, l.inertial.mass, l.inertial.com.x, l.inertial.com.y, l.inertial.com.z, ev[0], ev[1], ev[2], parent
        )
        .ok();
    }
    writeln!(w, "\njoints (type, limits deg, effort N m, velocity rad/s, home deg):").ok();
    let home = model.home_pose();
    for j in model.joints() {
        let kind = match j.kind {
            JointType::Revolute { lower, upper } => format!("revolute [{:>7.2}, {:>7.2}]", deg(lower), deg(upper)),
            JointType::Continuous => format!("{:<26}", "continuous"),
            JointType::Fixed => format!("{:<26}", "fixed"),
        };
        let h = model.movable_position(&j.name).map(|k| format!("{:>7.2}", deg(home[k]))).unwrap_or_else(|_| "-".into());
        writeln!(w, "  {:<24} {kind}  effort {:>7.3}  velocity {:>7.3}  home {h}", j.name, j.effort_limit, j.velocity_limit).ok();
    }
    let cricket_legs: Result<Vec<LegKinematics>, CliError> = Leg::ALL.iter().map(|&l| LegKinematics::load(Some(path.clone()), l)).collect();
    let legs = match cricket_legs {
        Ok(l) => l,
        Err(CliError(m)) => {
            writeln!(w, "\nnot a Cricket leg layout ({m}): leg summary skipped").ok();
            print!("{o}");
            return Ok(());
        }
    };
    let leg_mass: f64 = Leg::ALL.iter().map(|&l| model.leg_mass(l)).sum::<Result<f64, _>>()?;
    writeln!(w, "\nlegs: {:.3} kg of {:.3} kg = {:.1} % of the robot (thesis 7.2: over 60 %)", leg_mass, total, 100.0 * leg_mass / total)
        .ok();
    let robot = load_default("robot.yaml", "/cricket")?;
    writeln!(w, "track height h_t = {} m (params/robot.yaml)", robot.double("robot.track_height_m")?).ok();
    let home4 = |lk: &LegKinematics| -> [f64; 4] {
        std::array::from_fn(|k| model.joint(&lk.dh.joint_names[k]).map(|j| j.range_centre()).unwrap_or(0.0))
    };
    writeln!(w, "\nhome pose (centre of every range, thesis 7.2), deg:").ok();
    for lk in &legs {
        let h = home4(lk);
        writeln!(w, "  {}: abduction {:.2}, flexion {:.2}, knee {:.2}, ankle {:.2}", lk.dh.leg, deg(h[0]), deg(h[1]), deg(h[2]), deg(h[3]))
            .ok();
    }
    writeln!(w, "\nleg tips (D-H frame 5) in {}, m: D-H eq. 7.7 vs URDF chain", model.root().name).ok();
    let mut worst: f64 = 0.0;
    let probe = [0.3, -1.2, 1.0, -0.6];
    for lk in &legs {
        for (label, q) in [("home", home4(lk)), ("probe", probe)] {
            let a = lk.dh.tip_in_body(&q)?;
            let b = lk.urdf_tip(&q)?;
            worst = worst.max((a - b).norm());
            writeln!(
                w,
                "  {} {label:<5} D-H ({:>8.5}, {:>8.5}, {:>8.5})  URDF ({:>8.5}, {:>8.5}, {:>8.5})  |diff| {:.1e}",
                lk.dh.leg,
                a.x,
                a.y,
                a.z,
                b.x,
                b.y,
                b.z,
                (a - b).norm()
            )
            .ok();
        }
    }
    writeln!(w, "  largest difference {worst:.1e} m").ok();
    let (ankle, pitch) = ik_defaults()?;
    writeln!(w, "\ninverse kinematics round trip from the probe pose's tip (Appendix C):").ok();
    for lk in &legs {
        for (name, case, q) in [
            ("fixed-ankle", IkCase::FixedAnkle { ankle }, [probe[0], probe[1], probe[2], ankle]),
            ("zero-abduction", IkCase::ZeroAbduction { track_pitch: pitch }, [0.0, probe[1], probe[2], pitch - probe[1] - probe[2]]),
        ] {
            let target = lk.urdf_tip(&q)?;
            let sols = ik::solve(&lk.dh, &target, case)?;
            let chosen = ik::choose(&sols, &q)?;
            let err = (lk.urdf_tip(&chosen.q)? - target).norm();
            let dq = chosen.q.iter().zip(&q).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            writeln!(
                w,
                "  {} {name:<14} {} solutions ({} within limits); chosen `{}`: tip error {:.1e} m, joint error {:.1e} rad",
                lk.dh.leg,
                sols.len(),
                sols.iter().filter(|s| s.within_limits).count(),
                chosen.branch,
                err,
                dq
            )
            .ok();
        }
    }
    let body = Isometry3::identity();
    let poses = model.link_poses(&home, &body)?;
    let tips: Vec<Point3<f64>> = Leg::ALL
        .iter()
        .map(|&l| {
            let j = model.joint(&l.joint_name(LegJoint::Track))?;
            Ok(Point3::from(poses[j.child].translation.vector))
        })
        .collect::<Result<_, locomotion::model::ModelError>>()?;
    let com = model.center_of_mass(&home, &body)?;
    let s4 = robot_stability_margin(&model, &home, &body, &tips)?;
    let s3 = robot_stability_margin(&model, &home, &body, &tips[1..])?;
    writeln!(w, "\nstatic stability (thesis ch. 8, contacts at the track tips, home pose):").ok();
    writeln!(w, "  centre of mass in {}: ({:.4}, {:.4}, {:.4}) m", model.root().name, com.x, com.y, com.z).ok();
    writeln!(w, "  stability margin on 4 tracks {s4:.4} m; with FL lifted {s3:.4} m (move the body first, thesis 8.2)").ok();
    print!("{o}");
    Ok(())
}
