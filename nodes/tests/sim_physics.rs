//! Physical checks of the sim world (issue 5). Each builds the robot from
//! `urdf/cricket.urdf` and `params/*.yaml` and checks it against something computed
//! outside the solver: statics from the URDF masses, the energy balance, rest.

use cricket_nodes::sim::load::default_spec_with;
use cricket_nodes::sim::{JointTarget, SimNotice, World, WorldSpec};
use locomotion::model::RobotModel;
use locomotion::params::{ParamSet, ParamValue};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

fn spec(step_height: f64) -> WorldSpec {
    let mut o = ParamSet::new();
    o.set("sim.step.height_m", ParamValue::Double(step_height));
    default_spec_with(o).unwrap()
}

/// The robot spawned 0.3 m above the floor: with its body fixed, no leg reaches the ground.
fn spec_in_the_air() -> WorldSpec {
    let mut s = spec(0.0);
    s.sim.spawn_clearance_m = 0.3;
    s
}

fn run(w: &mut World, steps: usize, mut each: impl FnMut(&mut World, usize)) {
    for k in 0..steps {
        each(w, k);
        w.step();
    }
}

/// The ankle holds the distal segment (track) and its sprocket horizontal, body fixed in
/// the air: its motor torque must equal the gravity torque of those links about the ankle
/// axis, computed from the URDF masses and centres of mass (parsed by `RobotModel`, not
/// by rapier) at the link poses the sim reached.
#[test]
fn held_segment_reads_its_gravity_torque() {
    let s = spec_in_the_air();
    let model = RobotModel::from_urdf_str(&s.urdf).unwrap();
    let mut w = World::new(&s).unwrap();
    w.fix_root();
    run(&mut w, 500, |w, _| w.hold_joints());
    let g = Vector3::new(0.0, 0.0, -s.sim.gravity_m_s2);
    for leg in ["FL", "RR"] {
        let (anchor, axis) = w.joint_frame(&format!("{leg}_ankle")).unwrap();
        let anchor = Vector3::from(anchor);
        let axis = Vector3::from(axis);
        // Distal link and sprocket (at the track joint's origin in the distal frame).
        let (p, q) = w.link_pose(&format!("{leg}_distal")).unwrap();
        let rot = UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[0], q[1], q[2]));
        let distal = model.link(&format!("{leg}_distal")).unwrap();
        let sprocket = model.link(&format!("{leg}_sprocket")).unwrap();
        let track = model.joint(&format!("{leg}_track")).unwrap();
        let mut tau_g = 0.0;
        for (com_local, mass) in [
            (nalgebra::Point3::from(distal.inertial.com), distal.inertial.mass),
            (track.transform(0.0) * nalgebra::Point3::from(sprocket.inertial.com), sprocket.inertial.mass),
        ] {
            let com = Vector3::from(p) + rot * com_local.coords;
            tau_g += (com - anchor).cross(&(g * mass)).dot(&axis);
        }
        let name = format!("{leg}_ankle");
        let js = w.joint_states();
        let effort = js.iter().find(|j| j.name == name).unwrap().effort;
        let rel = (effort + tau_g).abs() / tau_g.abs();
        println!("{leg}: motor {effort:.5} N·m, gravity {tau_g:.5} N·m, rel {rel:.2e}");
        assert!(tau_g.abs() > 1.0, "the check needs a real load");
        assert!(rel < 0.01, "{leg}: motor torque {effort} vs gravity torque {tau_g}");
        // The track is horizontal: the lever is the distal segment's, m g L/2-like.
        let m = w.motor_states().into_iter().find(|m| m.name == name).unwrap();
        let mp = w.motor_params()[w.leg_joint_names().iter().position(|n| *n == name).unwrap()];
        assert!((m.current - m.torque / mp.joint_torque_constant()).abs() < 1e-9);
        assert!((m.voltage - mp.voltage(m.current, m.speed)).abs() < 1e-9);
    }
}

/// Standing still on flat ground for 60 s of sim time: the body drifts less than 1 mm and
/// the motor currents stay constant (no jitter).
#[test]
fn standing_still_for_a_minute() {
    let mut w = World::new(&spec(0.0)).unwrap();
    let settle = 500; // 1 s
    run(&mut w, settle, |w, _| w.hold_joints());
    let p0 = w.body_state().position;
    let n = 30_000; // 60 s
    let window = 5000; // last 10 s
    let mut currents: Vec<Vec<f64>> = vec![];
    run(&mut w, n, |w, k| {
        if k % 5 == 0 {
            w.hold_joints();
        }
        if k >= n - window {
            currents.push(w.motor_states().iter().map(|m| m.current).collect());
        }
    });
    let p1 = w.body_state().position;
    let drift = ((p1[0] - p0[0]).powi(2) + (p1[1] - p0[1]).powi(2) + (p1[2] - p0[2]).powi(2)).sqrt();
    println!("drift over 60 s: {:.3e} m", drift);
    assert!(drift < 1e-3, "drift {drift} m");
    let names: Vec<String> = w.motor_states().into_iter().map(|m| m.name).collect();
    let mut worst = (0.0f64, 0usize, 0.0f64);
    for i in 0..names.len() {
        let (lo, hi) = currents.iter().map(|c| c[i]).fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
        let mean = currents.iter().map(|c| c[i]).sum::<f64>() / currents.len() as f64;
        if hi - lo > worst.0 {
            worst = (hi - lo, i, mean);
        }
    }
    let largest_holding = currents.last().unwrap().iter().fold(0.0f64, |a, c| a.max(c.abs()));
    println!(
        "largest peak-to-peak current over the last 10 s: {:.3e} A ({}, mean {:.3e} A); largest holding current {:.3} A",
        worst.0, names[worst.1], worst.2, largest_holding
    );
    // No jitter: every current stays within 1 % of the largest holding current.
    assert!(worst.0 < 0.01 * largest_holding, "current jitter {} A on {}", worst.0, names[worst.1]);
    assert!(w.drain_notices().iter().all(|n| !matches!(n, SimNotice::Watchdog(_))));
}

/// Rolling then a leg motion: signed electrical energy in = Δ mechanical energy + Joule
/// heat + contact dissipation (measured from the contact impulses and velocities), 2 %.
#[test]
fn energy_balance_rolling_and_leg_motion() {
    let mut w = World::new(&spec(0.0)).unwrap();
    run(&mut w, 500, |w, _| w.hold_joints());
    let e0 = w.energy().clone();
    let m0 = w.mechanical_energy();
    let knee = "FL_knee";
    let q0 = w.joint_target(knee).unwrap().position;
    let (a, om) = (0.3, std::f64::consts::PI); // 0.3 rad, half a hertz
    run(&mut w, 2500, |w, k| {
        let t = k as f64 * 0.002;
        if k % 5 == 0 {
            w.hold_joints();
            w.set_belt_speed_all(if t < 2.0 { 0.2 } else { 0.0 }).unwrap();
        }
        if t >= 2.0 {
            // Knee: a raised-cosine swing with exact velocity and acceleration feed-forward.
            let tt = t - 2.0;
            let target = JointTarget {
                position: q0 + a * (1.0 - (om * tt).cos()),
                velocity: a * om * (om * tt).sin(),
                acceleration: a * om * om * (om * tt).cos(),
            };
            w.set_joint_target(knee, target).unwrap();
        }
    });
    let e = w.energy();
    let m1 = w.mechanical_energy();
    let elec = e.electrical_j - e0.electrical_j;
    let joule = e.joule_j - e0.joule_j;
    let diss = e.contact_dissipation_j - e0.contact_dissipation_j;
    let dmech = m1.total() - m0.total();
    let residual = elec - (dmech + joule + diss);
    println!(
        "electrical {elec:.4} J = Δmech {dmech:.4} + Joule {joule:.4} + contact {diss:.4} + residual {residual:.4} ({:.3} %)",
        100.0 * residual / elec
    );
    assert!(elec > 1.0);
    assert!(residual.abs() < 0.02 * elec, "residual {residual} J of {elec} J");
    // The knee moved: the leg did mechanical work, not only Joule heat.
    assert!((e.mechanical_j - e0.mechanical_j).abs() > 0.05);
}

/// Two runs with the same inputs give identical outputs.
#[test]
fn runs_are_deterministic() {
    let go = || {
        let mut w = World::new(&spec(0.098)).unwrap();
        run(&mut w, 600, |w, k| {
            if k % 5 == 0 {
                w.hold_joints();
                w.set_belt_speed_all(0.2).unwrap();
            }
        });
        (w.body_state(), w.motor_states(), *w.energy())
    };
    assert_eq!(go(), go());
}

/// Commands stop: tracks stop and joints hold with a warning; commands resume: it goes on.
#[test]
fn watchdog_stops_and_resumes() {
    let mut w = World::new(&spec(0.0)).unwrap();
    let timeout = w.params().watchdog_timeout_s;
    run(&mut w, 1000, |w, k| {
        if k % 5 == 0 {
            w.hold_joints();
            w.set_belt_speed_all(0.2).unwrap();
        }
    });
    assert!(w.body_state().linear_velocity[0] > 0.15);
    w.drain_notices();
    // Silence for the timeout plus 1 s.
    run(&mut w, ((timeout + 1.0) / 0.002) as usize, |_, _| {});
    let n = w.drain_notices();
    assert!(n.iter().any(|n| matches!(n, SimNotice::Watchdog(cricket_nodes::sim::watchdog::WatchdogChange::Tripped { .. }))), "{n:?}");
    assert!(w.watchdog_tripped());
    assert!(w.body_state().linear_velocity[0].abs() < 0.01, "tracks stopped");
    run(&mut w, 1000, |w, k| {
        if k % 5 == 0 {
            w.hold_joints();
            w.set_belt_speed_all(0.2).unwrap();
        }
    });
    let n = w.drain_notices();
    assert!(n.iter().any(|n| matches!(n, SimNotice::Watchdog(cricket_nodes::sim::watchdog::WatchdogChange::Resumed))));
    assert!(w.body_state().linear_velocity[0] > 0.15, "rolling again");
}

/// Bad input: clear one-line errors, and for commands a warning with the last safe target.
#[test]
fn bad_input_is_refused_clearly() {
    let good = spec(0.0);
    let mut s = good.clone();
    s.urdf = s.urdf.replacen("<parent link=\"FL_thigh\"/>", "<parent link=\"FL_nothing\"/>", 1);
    let mut s2 = good.clone();
    s2.urdf = s2.urdf.replacen("</robot>", "", 1);
    let mut s3 = good.clone();
    s3.sim.initial_positions_rad.insert("FL_elbow".into(), 0.1);
    let mut s4 = good.clone();
    s4.sim.step.height_m = -0.1;
    for (what, s, needle) in [
        ("joint naming a missing link", s, "FL_nothing"),
        ("truncated URDF", s2, "URDF"),
        ("unknown joint in a parameter", s3, "FL_elbow"),
        ("negative step height", s4, "step.height_m"),
    ] {
        let e = World::new(&s).err().unwrap_or_else(|| panic!("{what}: accepted")).to_string();
        println!("{what}: {e}");
        assert!(e.contains(needle) && !e.contains('\n'), "{what}: {e}");
    }
    let mut w = World::new(&good).unwrap();
    let before = w.joint_target("FR_knee").unwrap();
    let bad = JointTarget { position: f64::NAN, velocity: 0.0, acceleration: 0.0 };
    assert!(w.set_joint_target("FR_knee", bad).is_err());
    assert_eq!(w.joint_target("FR_knee").unwrap(), before);
    assert!(w.set_track_speed("FR_track", f64::INFINITY).is_err());
    assert!(w.set_joint_target("FR_elbow", before).is_err());
    let n = w.drain_notices();
    assert_eq!(n.iter().filter(|n| matches!(n, SimNotice::BadCommand(_))).count(), 2);
    w.step();
    assert!(w.joint_states().iter().all(|j| j.position.is_finite() && j.effort.is_finite()));
}

/// The belt hook drops an end roller's contacts where the belt box covers the same point
/// (`sim.drop_covered_roller_contacts`). Checked against the sim with every contact kept:
/// standing, both carry the robot's weight (Σ normal impulse = m g dt), with 4 contact points
/// a track instead of up to 10; rolling at 0.2 m/s for 1.5 s, both travel as far (1 %) and
/// draw the same energy within 5 %. Measured: 0.3000 m both; 9.97 vs 9.79 J (1.8 %). The
/// energy bound is wider than the travel's because how four tracks on the ground share the
/// traction is statically indeterminate and the solver's split moves with its settings
/// alone: 1, 2, 3 stabilization passes drew 9.97, 10.44, 10.42 J with the drop and 9.79,
/// 10.12, 10.10 J without.
#[test]
fn dropping_covered_roller_contacts_keeps_the_physics() {
    let mut runs = vec![];
    for drop in [true, false] {
        let mut s = spec(0.0);
        s.sim.drop_covered_roller_contacts = drop;
        let mut w = World::new(&s).unwrap();
        run(&mut w, 500, |w, _| w.hold_joints());
        let (_, mass) = w.robot_com();
        let contacts = w.contact_list();
        let support: f64 = contacts.iter().map(|c| c.impulse_n_s[2]).sum::<f64>() / s.sim.time_step_s;
        let weight = mass * s.sim.gravity_m_s2;
        assert!((support - weight).abs() < 0.005 * weight, "drop {drop}: support {support} N, weight {weight} N");
        assert!(contacts.iter().all(|c| c.belt && !c.on_step), "only belts on the floor");
        let x0 = w.body_state().position[0];
        let e0 = w.energy().drawn_j;
        run(&mut w, 1000, |w, k| {
            if k % 5 == 0 {
                w.hold_joints();
                w.set_belt_speed_all(if k < 750 { 0.2 } else { 0.0 }).unwrap();
            }
        });
        let dx = w.body_state().position[0] - x0;
        let drawn = w.energy().drawn_j - e0;
        println!(
            "drop {drop}: {} contact points standing, support {support:.2} N of {weight:.2} N; rolled {dx:.4} m drawing {drawn:.3} J",
            contacts.len()
        );
        runs.push((contacts.len(), dx, drawn));
    }
    let ((n_drop, dx_drop, e_drop), (n_all, dx_all, e_all)) = (runs[0], runs[1]);
    assert_eq!(n_drop, 16, "4 box corners a track");
    assert!(n_all >= 2 * n_drop, "the rollers' duplicates kept: {n_all}");
    assert!(dx_drop > 0.2, "it rolled: {dx_drop} m");
    assert!((dx_drop - dx_all).abs() < 0.01 * dx_all, "travel {dx_drop} vs {dx_all} m");
    assert!((e_drop - e_all).abs() < 0.05 * e_all, "energy {e_drop} vs {e_all} J");
}

/// Where the belt box does not cover a roller's contact, the roller keeps it: rolling into an
/// h_t riser, the front tracks' leading rollers push on the riser face (contact normal
/// horizontal, out of the robot forwards), which no face of a level belt box can touch.
#[test]
fn a_roller_on_the_riser_keeps_its_contacts() {
    let s = spec(0.098);
    let mut w = World::new(&s).unwrap();
    let drive = |w: &mut World, k: usize| {
        if k % 5 == 0 {
            w.hold_joints();
            w.set_belt_speed_all(0.25).unwrap();
        }
    };
    run(&mut w, 1400, drive);
    // Pressed against the riser the contacts come and go from step to step (the solver's
    // impulses alternate between the two front tracks), so the last 100 steps are counted.
    // A roller contact the hook dropped would never be there.
    let (mut steps_with, mut push_sum) = ([0usize; 2], 0.0);
    for k in 1400..1500 {
        run(&mut w, 1, |w, _| drive(w, k));
        let on_riser: Vec<_> = w.contact_list().into_iter().filter(|c| c.belt && c.on_step && c.normal_out[0] > 0.9).collect();
        for (l, n) in steps_with.iter_mut().enumerate() {
            if on_riser.iter().any(|c| c.leg == Some(l)) {
                *n += 1;
            }
        }
        push_sum += on_riser.iter().map(|c| -c.impulse_n_s[0]).sum::<f64>() / s.sim.time_step_s;
    }
    let push = push_sum / 100.0;
    // The rollers' surfaces are the robot's front-most points: they stop at the riser (a
    // dropped roller contact would let them pass into it until the box's end face met it,
    // one roller radius on).
    let front = w.robot_extent().1[0];
    let (riser_x, _, _) = w.step_geometry();
    println!(
        "steps of 100 with a riser contact (FL, FR) {steps_with:?}, pushing {push:.1} N on average; front-most point {:.4} m from the riser",
        front - riser_x
    );
    assert!(front - riser_x < 0.002, "the rollers stop at the riser: {} m past it", front - riser_x);
    assert!(steps_with.iter().all(|&n| n >= 25), "both front rollers on the riser: {steps_with:?} of 100 steps");
    assert!(push > 10.0, "they carry the push: {push} N");
}

/// Leaving the idle limit rows out of the solver (`sim.prune_idle_limit_rows`) changes
/// nothing. In range (rolling onto an h_t step while a knee swings) the motion is the same
/// bit for bit. Driven into its upper stop, a knee goes past the stop by the same amount
/// either way and is held there: the limit row is handed to the solver when it must act.
#[test]
fn idle_limit_rows_left_out_change_nothing() {
    let rolling = |prune: bool| {
        let mut s = spec(0.098);
        s.sim.prune_idle_limit_rows = prune;
        let mut w = World::new(&s).unwrap();
        let q0 = w.joint_target("FL_knee").unwrap().position;
        run(&mut w, 1500, |w, k| {
            if k % 5 == 0 {
                w.hold_joints();
                w.set_belt_speed_all(0.25).unwrap();
                let t = k as f64 * 0.002;
                let target = JointTarget {
                    position: q0 + 0.2 * (1.0 - (3.0 * t).cos()),
                    velocity: 0.6 * (3.0 * t).sin(),
                    acceleration: 1.8 * (3.0 * t).cos(),
                };
                w.set_joint_target("RL_knee", target).unwrap();
            }
        });
        (w.body_state(), w.joint_states(), w.motor_states(), *w.energy())
    };
    assert_eq!(rolling(true), rolling(false));

    let at_the_stop = |prune: bool| {
        let mut s = spec_in_the_air();
        s.sim.prune_idle_limit_rows = prune;
        let mut w = World::new(&s).unwrap();
        w.fix_root();
        let (_, upper) = w.joint_limits("FL_knee").unwrap();
        let knee = |w: &World| w.joint_states().into_iter().find(|j| j.name == "FL_knee").unwrap().position;
        let mut q_max = f64::MIN;
        // At the stop with a 2 rad/s velocity feed-forward: the PD keeps pushing outwards.
        let push = JointTarget { position: upper, velocity: 2.0, acceleration: 0.0 };
        run(&mut w, 1000, |w, _| {
            w.set_joint_target("FL_knee", push).unwrap();
            q_max = q_max.max(knee(w));
        });
        let q_end = knee(&w);
        (q_max - upper, q_end - upper)
    };
    let (pruned, full) = (at_the_stop(true), at_the_stop(false));
    println!("past the knee's upper stop: pruned {pruned:?} rad, every row {full:?} rad");
    assert_eq!(pruned, full);
    assert!(pruned.0 > 0.0, "the knee reached its stop: {pruned:?}");
    assert!(pruned.0 < 0.02 && pruned.1.abs() < 0.02, "the stop holds it: {pruned:?} rad past");
}

/// Friction is each surface's own (issue 21): the floor's and the step's coefficients reach
/// their contacts unmixed. Stalled against a 2 h_t riser with the belts driven, every belt
/// contact slides, and a sliding Coulomb contact carries exactly mu times its normal force:
/// the largest tangential-to-normal ratio over the contacts on each surface must be that
/// surface's coefficient, for two different pairs of coefficients.
#[test]
fn each_surface_has_its_own_friction() {
    for (floor, step) in [(0.5, 0.7), (0.7, 0.5)] {
        let mut o = ParamSet::new();
        o.set("sim.step.height_m", ParamValue::Double(0.196));
        o.set("sim.floor_friction", ParamValue::Double(floor));
        o.set("sim.step.friction", ParamValue::Double(step));
        let s = default_spec_with(o).unwrap();
        let mut w = World::new(&s).unwrap();
        run(&mut w, 2500, |w, k| {
            if k % 5 == 0 {
                w.hold_joints();
                w.set_belt_speed_all(0.25).unwrap();
            }
        });
        let (mut on_floor, mut on_step) = (0.0f64, 0.0f64);
        let contacts = w.contact_list();
        for c in contacts.iter().filter(|c| c.belt) {
            let n = Vector3::from(c.normal_out);
            let p = Vector3::from(c.impulse_n_s);
            let normal = -p.dot(&n);
            if normal < 1e-4 {
                continue;
            }
            let ratio = (p + n * normal).norm() / normal;
            let slot = if c.on_step { &mut on_step } else { &mut on_floor };
            *slot = slot.max(ratio);
        }
        println!(
            "floor {floor}, step {step}: largest |F_t| / F_n {on_floor:.4} on the floor, {on_step:.4} on the step ({} contacts)",
            contacts.len()
        );
        assert!((on_floor - floor).abs() < 0.01 * floor, "floor: {on_floor} vs {floor}");
        assert!((on_step - step).abs() < 0.01 * step, "step: {on_step} vs {step}");
    }
}
