//! The real `cricket_sim` binary over DDS in lockstep, driven by this test as the
//! controller: it answers every odometry message with a track speed. Two runs with the
//! same inputs must give the same outputs (odometry, motor states), the motor states
//! must obey U = K_emf ω + I R with the constants of params/motors.yaml, and each must count
//! the negotiation events sent up to its period (the lockstep's order across topics).
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::cricket::{MotorStates, NegotiationEvent};
use cricket_msgs::geometry_msgs::Twist;
use cricket_msgs::nav_msgs::Odometry;
use cricket_msgs::std_msgs::Header;
use cricket_msgs::trajectory_msgs::{JointTrajectory, JointTrajectoryPoint};
use cricket_nodes::ros::{NodeSpec, RosNode, qos};
use locomotion::motor::MotorParams;
use locomotion::params::load_default;

struct Kill(Child);
impl Drop for Kill {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

const PERIODS: usize = 60;

/// How long the first state may take to arrive: DDS discovery plus the sim's start-up.
const FIRST_STATE_WITHIN: Duration = Duration::from_secs(20);

/// One lockstep run of the sim binary on `domain`, or `None` when no state ever arrived
/// within [`FIRST_STATE_WITHIN`] (discovery never matched: seen once in a CI-like run, both
/// processes idle, each waiting for the other). Never waits unboundedly.
fn run(domain: u16, rt: &tokio::runtime::Runtime) -> Option<Run> {
    // The riser 2 cm ahead, so the front tracks reach it (an event) within the run.
    let _sim = Kill(
        Command::new(env!("CARGO_BIN_EXE_cricket_sim"))
            .args([
                "--ros-args",
                "-p",
                "lockstep:=true",
                "-p",
                "lockstep_wait_s:=60.0",
                "-p",
                "sim.step.height_m:=0.05",
                "-p",
                "sim.step.distance_m:=0.02",
                "-p",
                "lockstep_peers:=[negotiation_events=1,motor_states=1,odom=1]",
            ])
            .env("ROS_DOMAIN_ID", domain.to_string())
            .stdout(Stdio::null())
            .stderr(std::fs::File::create(log_path(domain)).unwrap())
            .spawn()
            .unwrap(),
    );
    // SAFETY: this binary has one test, and nothing else reads the environment while the
    // node is being created (the nodes of earlier runs have been dropped).
    unsafe { std::env::set_var("ROS_DOMAIN_ID", domain.to_string()) };
    rt.block_on(async {
        let argv = vec!["sim_test".to_string()];
        let mut me = RosNode::start_with_args(NodeSpec { name: "sim_test", default_param_files: &[], params: vec![] }, &argv).unwrap();
        let odom = me.subscription::<Odometry>("odom", qos::reliable()).unwrap();
        let motors = me.subscription::<MotorStates>("motor_states", qos::reliable()).unwrap();
        let events = me.subscription::<NegotiationEvent>("negotiation_events", qos::reliable()).unwrap();
        let cmd = me.publisher::<Twist>("cmd_vel", qos::reliable()).unwrap();
        let targets = me.publisher::<JointTrajectory>("joint_targets", qos::reliable()).unwrap();
        let answer = || {
            let mut t = Twist::default();
            t.linear.x = 0.25;
            cmd.publish(t);
        };
        // Until the sim's first state arrives, keep offering the (same) command: the sim
        // waits for it, so the first period gets it whatever the discovery timing. Every
        // command has the same value, so an early or duplicate one can change when the sim
        // advances, never what it computes.
        let started = std::time::Instant::now();
        let first = loop {
            answer();
            if let Ok(o) = tokio::time::timeout(Duration::from_millis(200), odom.recv()).await {
                break o;
            }
            if started.elapsed() > FIRST_STATE_WITHIN {
                eprintln!("no state from the sim on domain {domain} within {FIRST_STATE_WITHIN:?}");
                return None;
            }
        };
        answer();
        let mut xs = vec![[first.pose.pose.position.x, first.pose.pose.position.z, first.header.stamp.as_secs()]];
        let mut ms = vec![];
        while xs.len() < PERIODS {
            let o = tokio::time::timeout(Duration::from_secs(30), odom.recv()).await.expect("odometry");
            xs.push([o.pose.pose.position.x, o.pose.pose.position.z, o.header.stamp.as_secs()]);
            if xs.len() == PERIODS / 2 {
                // Targets stamped for the first period (the FL knee's home value, so the
                // motion is unchanged): late, and the sim must say so.
                targets.publish(JointTrajectory {
                    header: Header::new(Time::default(), "base_link"),
                    joint_names: vec!["FL_knee".into()],
                    points: vec![JointTrajectoryPoint { positions: vec![std::f64::consts::FRAC_PI_4], ..Default::default() }],
                });
            }
            answer();
        }
        while let Ok(m) = tokio::time::timeout(Duration::from_millis(300), motors.recv()).await {
            ms.push(m);
        }
        let mut evs = vec![];
        while let Some(e) = events.try_recv() {
            evs.push(e);
        }
        Some((xs, ms, evs))
    })
}

/// Where a run on `domain` writes the sim's stderr.
fn log_path(domain: u16) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("cricket-sim-node-test-{}-{domain}.log", std::process::id()))
}

/// A pair of runs on one domain; a pair in which either run never matched is tried again
/// on another domain (at most three pairs), so a lost discovery fails loudly, never hangs.
/// One run's odometry samples (x, z, stamp), motor states and events.
type Run = (Vec<[f64; 3]>, Vec<MotorStates>, Vec<NegotiationEvent>);

fn two_runs(rt: &tokio::runtime::Runtime) -> (Run, Vec<[f64; 3]>) {
    // Claims held to the end, so each attempt gets a domain of its own, which no other
    // private graph on this machine uses.
    let mut held = vec![];
    for _attempt in 0..3u16 {
        let claim = cricket_nodes::ros::claim_private_domain(100, 229).expect("a free DDS domain");
        let domain = claim.domain;
        held.push(claim);
        if let Some(a) = run(domain, rt)
            && let Some((b, _, _)) = run(domain, rt)
        {
            let log = std::fs::read_to_string(log_path(domain)).unwrap_or_default();
            let _ = std::fs::remove_file(log_path(domain));
            assert!(log.contains("joint targets for 0.000 s came in the period of") && log.contains("act late"), "{log}");
            return (a, b);
        }
        let _ = std::fs::remove_file(log_path(domain));
    }
    panic!("the sim never answered on three domains: DDS discovery failed");
}

#[test]
fn lockstep_runs_repeat_exactly() {
    let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap();
    let ((a, ma, events), b) = two_runs(&rt);
    assert_eq!(a.len(), PERIODS);
    // One control period (10 ms) per answer.
    for w in a.windows(2) {
        assert!((w[1][2] - w[0][2] - 0.01).abs() < 1e-6, "{:?}", w);
    }
    // Compare at equal sim times (the first state seen may be a period later in one run
    // if DDS matched later).
    let common: Vec<([f64; 3], [f64; 3])> =
        a.iter().filter_map(|x| b.iter().find(|y| (y[2] - x[2]).abs() < 1e-9).map(|y| (*x, *y))).collect();
    assert!(common.len() >= PERIODS - 5, "only {} common periods", common.len());
    for (x, y) in &common {
        assert_eq!(x, y, "two lockstep runs with the same inputs differ at t = {} s", x[2]);
    }
    assert!(a.last().unwrap()[0] - a[0][0] > 0.05, "the robot rolled: {:?}", (a[0], a.last()));
    let leg: MotorParams = load_default("motors.yaml", "/cricket_sim").unwrap().section("motor.leg").unwrap();
    let m = ma.last().expect("motor states");
    for i in 0..m.name.len() {
        if m.name[i].ends_with("_track") {
            continue;
        }
        let u = leg.voltage(m.current[i], m.speed[i]);
        assert!((u - m.voltage[i]).abs() < 1e-9 && (m.torque[i] - m.current[i] * leg.joint_torque_constant()).abs() < 1e-9);
    }
    // Every motor state counts the events stamped up to it (an event is stamped within the
    // period it is published in, at or before the period's own stamp).
    assert!(events.iter().any(|e| e.event == NegotiationEvent::FRONT_REACHED), "the front reached the riser: {events:?}");
    assert!(ma.len() >= PERIODS - 5, "{} motor states", ma.len());
    for m in &ma {
        let t = m.header.stamp.as_secs();
        let sent = events.iter().filter(|e| e.header.stamp.as_secs() <= t + 1e-9).count();
        assert_eq!(m.events_published as usize, sent, "motor state of {t} s");
    }
    assert!(ma.last().unwrap().events_published >= 1);
}
