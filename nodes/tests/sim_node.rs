//! The real `cricket_sim` binary over DDS in lockstep, driven by this test as the
//! controller: it answers every odometry message with a track speed. Two runs with the
//! same inputs must give the same outputs (odometry, motor states), and the motor states
//! must obey U = K_emf ω + I R with the constants of params/motors.yaml.
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use cricket_msgs::cricket::MotorStates;
use cricket_msgs::geometry_msgs::Twist;
use cricket_msgs::nav_msgs::Odometry;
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

fn run(domain: u16, rt: &tokio::runtime::Runtime) -> (Vec<[f64; 3]>, Vec<MotorStates>) {
    let _sim = Kill(
        Command::new(env!("CARGO_BIN_EXE_cricket_sim"))
            .args(["--ros-args", "-p", "lockstep:=true", "-p", "lockstep_wait_s:=60.0", "-p", "sim.step.height_m:=0.05"])
            .env("ROS_DOMAIN_ID", domain.to_string())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap(),
    );
    rt.block_on(async {
        let argv = vec!["sim_test".to_string()];
        let mut me =
            RosNode::start_with_args(NodeSpec { name: "sim_test", default_param_files: &[], params: vec![] }, &argv).unwrap();
        let odom = me.subscription::<Odometry>("odom", qos::reliable()).unwrap();
        let motors = me.subscription::<MotorStates>("motor_states", qos::reliable()).unwrap();
        let cmd = me.publisher::<Twist>("cmd_vel", qos::reliable()).unwrap();
        let answer = || {
            let mut t = Twist::default();
            t.linear.x = 0.25;
            cmd.publish(t);
        };
        // Until the sim's first state arrives, keep offering the (same) command: the sim
        // waits for it, so the first period gets it whatever the discovery timing. Every
        // command has the same value, so an early or duplicate one can change when the sim
        // advances, never what it computes.
        let first = loop {
            answer();
            if let Ok(o) = tokio::time::timeout(Duration::from_millis(200), odom.recv()).await {
                break o;
            }
        };
        answer();
        let mut xs = vec![[first.pose.pose.position.x, first.pose.pose.position.z, first.header.stamp.as_secs()]];
        let mut ms = vec![];
        while xs.len() < PERIODS {
            let o = tokio::time::timeout(Duration::from_secs(30), odom.recv()).await.expect("odometry");
            xs.push([o.pose.pose.position.x, o.pose.pose.position.z, o.header.stamp.as_secs()]);
            answer();
        }
        while let Ok(m) = tokio::time::timeout(Duration::from_millis(300), motors.recv()).await {
            ms.push(m);
        }
        (xs, ms)
    })
}

#[test]
fn lockstep_runs_repeat_exactly() {
    let domain = 100 + (std::process::id() % 120) as u16 + 3;
    // SAFETY: set before any thread of this test binary reads the environment (one test).
    unsafe { std::env::set_var("ROS_DOMAIN_ID", domain.to_string()) };
    let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap();
    let (a, ma) = run(domain, &rt);
    let (b, _) = run(domain, &rt);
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
}
