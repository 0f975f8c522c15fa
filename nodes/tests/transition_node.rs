//! The real `cricket_transition` binary over DDS, fed synthetic inputs by this test: a
//! 2 h_t step, the rear-body window crossing T_rb, backing up by odometry, the gait node's
//! answer. Checks the latched mode sequence with its numbers, the track commands in each
//! mode and the gait request (Fig. 9-2 through the node, not just the library), and the
//! typed trigger and stop kind on every mode message.
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use cricket_msgs::cricket::{EnergyState, GaitCommand, GaitStatus, LocomotionMode, NegotiationEvent, StepDescription};
use cricket_msgs::geometry_msgs::Twist;
use cricket_msgs::nav_msgs::Odometry;
use cricket_msgs::std_msgs::Header;
use cricket_nodes::ros::{NodeSpec, RosNode, qos};

struct Kill(Child);
impl Drop for Kill {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn table(dir: &std::path::Path) -> std::path::PathBuf {
    let p = dir.join("thresholds.yaml");
    std::fs::write(
        &p,
        "/**:\n  ros__parameters:\n    thresholds:\n      method: test\n      heights_m: [0.098, 0.392]\n      \
         whole_body_energy_j: [800.0, 900.0]\n      whole_body_duration_s: [36.0, 42.0]\n      \
         whole_body_min_margin_m: [0.02, 0.02]\n      rear_body_energy_j: [300.0, 600.0]\n      \
         rear_body_duration_s: [15.0, 18.0]\n      rear_body_min_margin_m: [0.02, 0.02]\n",
    )
    .unwrap();
    p
}

#[test]
fn node_walks_one_rear_body_cycle_when_e_rr_exceeds_t_rb() {
    // A domain no other private graph on this machine uses (held for the test).
    let claim = cricket_nodes::ros::claim_private_domain(100, 229).expect("a free DDS domain");
    let domain = claim.domain;
    // SAFETY: set before any thread of this test binary reads the environment (one test).
    unsafe { std::env::set_var("ROS_DOMAIN_ID", domain.to_string()) };
    let dir = std::env::temp_dir().join(format!("cricket-transition-node-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let t = table(&dir);
    let _node = Kill(
        Command::new(env!("CARGO_BIN_EXE_cricket_transition"))
            .args(["--ros-args", "-p"])
            .arg(format!("thresholds_file:={}", t.display()))
            .env("ROS_DOMAIN_ID", domain.to_string())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap(),
    );
    let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap();
    rt.block_on(async {
        let argv = vec!["transition_test".to_string()];
        let mut me =
            RosNode::start_with_args(NodeSpec { name: "transition_test", default_param_files: &[], params: vec![] }, &argv).unwrap();
        let modes = me.subscription::<LocomotionMode>("locomotion_mode", qos::latched()).unwrap();
        let cmd = me.subscription::<Twist>("cmd_vel", qos::reliable()).unwrap();
        let gait_cmd = me.subscription::<GaitCommand>("gait_command", qos::reliable()).unwrap();
        let step = me.publisher::<StepDescription>("step_description", qos::latched()).unwrap();
        let events = me.publisher::<NegotiationEvent>("negotiation_events", qos::reliable()).unwrap();
        let energy = me.publisher::<EnergyState>("energy_state", qos::reliable()).unwrap();
        let odom = me.publisher::<Odometry>("odom", qos::reliable()).unwrap();
        let gait = me.publisher::<GaitStatus>("gait_status", qos::reliable()).unwrap();

        let within = Duration::from_secs(20);
        let first = tokio::time::timeout(within, modes.recv()).await.expect("initial mode (latched)");
        assert_eq!(first.mode, LocomotionMode::ROLLING);
        assert_eq!((first.trigger, first.stop_kind), (LocomotionMode::TRIGGER_NONE, LocomotionMode::STOP_NONE), "{first:?}");
        // Let every writer of ours match the node's readers.
        tokio::time::sleep(Duration::from_millis(1500)).await;
        let h = Header::default();
        step.publish(StepDescription { header: h.clone(), height_m: 0.196, riser_x_m: 1.0, depth_m: 0.0, width_m: 0.0 });
        let ev = |e: u8| NegotiationEvent { header: h.clone(), event: e, detail: String::new() };
        let x = std::cell::Cell::new(0.5);
        let send_odom = |dx: f64| {
            x.set(x.get() + dx);
            let mut o = Odometry::default();
            o.pose.pose.position.x = x.get();
            odom.publish(o);
        };
        send_odom(0.0);
        let v = tokio::time::timeout(within, cmd.recv()).await.expect("cmd_vel while rolling");
        assert!((v.linear.x - 0.2).abs() < 1e-12, "rolling speed of params/transition.yaml: {v:?}");
        tokio::time::sleep(Duration::from_millis(200)).await;
        events.publish(ev(NegotiationEvent::FRONT_REACHED));
        events.publish(ev(NegotiationEvent::REAR_REACHED));
        tokio::time::sleep(Duration::from_millis(300)).await;
        // T_rb(0.196) = 300 + 300/3 = 400 J: below, then above.
        let es = |e_rw: f64, e_rr: f64| EnergyState {
            whole_window_open: true,
            whole_energy_j: e_rw,
            rear_window_open: true,
            rear_energy_j: e_rr,
            ..Default::default()
        };
        energy.publish(es(500.0, 399.0));
        tokio::time::sleep(Duration::from_millis(300)).await;
        energy.publish(es(520.0, 401.0));
        let prep = tokio::time::timeout(within, modes.recv()).await.expect("switch to preparing");
        assert_eq!((prep.mode, prep.gait), (LocomotionMode::PREPARING, LocomotionMode::GAIT_REAR_BODY), "{prep:?}");
        assert_eq!((prep.e_rr_j, prep.e_rw_j, prep.step_height_m), (401.0, 520.0, 0.196));
        assert!((prep.t_rb_j - 400.0).abs() < 1e-9 && (prep.t_wb_j - (800.0 + 100.0 / 3.0)).abs() < 1e-9, "{prep:?}");
        assert!(prep.reason.contains("E_Rr 401.0 J > T_rb 400.0 J"), "{}", prep.reason);
        assert_eq!((prep.trigger, prep.stop_kind), (LocomotionMode::TRIGGER_REAR_BODY, LocomotionMode::STOP_NONE), "{prep:?}");
        // Back up: the node commands a negative speed until 0.1 m are covered.
        let mut backing = None;
        let mut request = None;
        let deadline = Instant::now() + within;
        let mut settling = false;
        while request.is_none() && Instant::now() < deadline {
            // Move back while commanded back; stand still once the node settles (speed 0).
            send_odom(if settling { 0.0 } else { -0.004 });
            tokio::select! {
                v = cmd.recv() => {
                    if v.linear.x < 0.0 { backing = Some(v.linear.x); }
                    if backing.is_some() && v.linear.x == 0.0 { settling = true; }
                }
                g = gait_cmd.recv() => request = Some(g),
                _ = tokio::time::sleep(Duration::from_millis(50)) => {}
            }
        }
        assert_eq!(backing, Some(-0.1), "preparation speed of params/transition.yaml");
        let request = request.expect("gait request after backing up");
        assert_eq!((request.command, request.gait), (GaitCommand::START, LocomotionMode::GAIT_REAR_BODY));
        assert_eq!(request.step_height_m, 0.196);
        // Riser at 1.0 m, body where the odometry said when the gait was asked for.
        assert!(settling, "the node stood still before asking for the gait");
        assert!((request.step_distance_m - (1.0 - x.get())).abs() < 0.0041, "{request:?} at x = {}", x.get());
        assert!(0.5 - x.get() >= 0.01 - 1e-9, "backed up at least preparation_distance_m");
        let walk = tokio::time::timeout(within, modes.recv()).await.expect("walking");
        assert_eq!(walk.mode, LocomotionMode::WALKING);
        assert_eq!(walk.trigger, LocomotionMode::TRIGGER_REAR_BODY, "the trigger is kept while walking");
        let status = |state: u8| GaitStatus { gait: LocomotionMode::GAIT_REAR_BODY, state, progress: 0.5, ..Default::default() };
        gait.publish(status(GaitStatus::STATE_RUNNING));
        // Mid-gait: huge energies change nothing.
        energy.publish(es(5000.0, 5000.0));
        tokio::time::sleep(Duration::from_millis(300)).await;
        gait.publish(status(GaitStatus::STATE_DONE));
        let back = tokio::time::timeout(within, modes.recv()).await.expect("rolling again");
        assert_eq!(back.mode, LocomotionMode::ROLLING, "{back:?}");
        assert!(back.reason.contains("gait cycle done"), "{}", back.reason);
        assert_eq!((back.trigger, back.stop_kind), (LocomotionMode::TRIGGER_REAR_BODY, LocomotionMode::STOP_NONE), "{back:?}");
    });
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_prediction_friction_that_is_not_a_floor_and_step_pair_of_coefficients_is_a_one_line_error() {
    for bad in ["[0.87]", "[0.87, -1.0]"] {
        let out = Command::new(env!("CARGO_BIN_EXE_cricket_transition"))
            .args(["--ros-args", "-p", "thresholds_source:=predicted", "-p"])
            .arg(format!("prediction_friction:={bad}"))
            .env("ROS_DOMAIN_ID", "231")
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{bad}: {err}");
        let lines: Vec<&str> = err.lines().filter(|l| l.contains("error")).collect();
        assert_eq!(lines.len(), 1, "{bad}: {err}");
        assert!(lines[0].contains("prediction_friction"), "{bad}: {err}");
    }
}
