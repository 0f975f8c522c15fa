//! The real `cricket_transition` binary in lockstep (`lockstep:=true`, as `cricket negotiate`
//! runs it) answers a period only once it holds the events the period's motor state counts,
//! and not before its `negotiation_events` reader has matched a writer. DDS orders messages
//! per topic only, so an event can arrive after the odometry of its period; an event sent
//! before the reader matched the writer would only come after the writer's next heartbeat.
//! (README, "Lockstep repeatability".)
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::cricket::{MotorStates, NegotiationEvent, StepDescription};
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

#[test]
fn lockstep_answers_a_period_once_its_events_are_in_and_their_writer_matched() {
    let claim = cricket_nodes::ros::claim_private_domain(100, 229).expect("a free DDS domain");
    let domain = claim.domain;
    // SAFETY: set before any thread of this test binary reads the environment (one test).
    unsafe { std::env::set_var("ROS_DOMAIN_ID", domain.to_string()) };
    let _node = Kill(
        Command::new(env!("CARGO_BIN_EXE_cricket_transition"))
            .args(["--ros-args", "-p", "lockstep:=true"])
            .env("ROS_DOMAIN_ID", domain.to_string())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap(),
    );
    let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap();
    rt.block_on(async {
        let argv = vec!["transition_lockstep_test".to_string()];
        let mut me =
            RosNode::start_with_args(NodeSpec { name: "transition_lockstep_test", default_param_files: &[], params: vec![] }, &argv)
                .unwrap();
        let cmd = me.subscription::<Twist>("cmd_vel", qos::reliable()).unwrap();
        let step = me.publisher::<StepDescription>("step_description", qos::latched()).unwrap();
        let odom = me.publisher::<Odometry>("odom", qos::reliable()).unwrap();
        let motors = me.publisher::<MotorStates>("motor_states", qos::reliable()).unwrap();
        // All of ours matched on the node's side too: it has heard the writers.
        let t0 = std::time::Instant::now();
        while (step.matched(&me) == 0 || odom.matched(&me) == 0 || motors.matched(&me) == 0 || cmd.matched(&me) == 0)
            && t0.elapsed() < Duration::from_secs(20)
        {
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
        tokio::time::sleep(Duration::from_millis(500)).await;
        let stamp = Time::from_secs(0.01).unwrap();
        step.publish(StepDescription {
            header: Header::new(stamp.clone(), "odom"),
            height_m: 0.098,
            riser_x_m: 1.0,
            depth_m: 0.0,
            width_m: 0.0,
        });
        // The sim's order: the motor state (one event sent up to this period), then the
        // odometry; the event itself comes last, as it did under load.
        motors.publish(MotorStates { header: Header::new(stamp.clone(), "odom"), events_published: 1, ..Default::default() });
        let mut o = Odometry { header: Header::new(stamp.clone(), "odom"), ..Default::default() };
        o.pose.pose.position.x = 0.5;
        odom.publish(o);
        // No events writer exists: no answer.
        let early = tokio::time::timeout(Duration::from_secs(2), cmd.recv()).await;
        assert!(early.is_err(), "answered before any negotiation_events writer matched: {early:?}");
        // An events writer appears: still no answer, the counted event is not in.
        let events = me.publisher::<NegotiationEvent>("negotiation_events", qos::reliable()).unwrap();
        while events.matched(&me) == 0 && t0.elapsed() < Duration::from_secs(40) {
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
        let early = tokio::time::timeout(Duration::from_secs(2), cmd.recv()).await;
        assert!(early.is_err(), "answered before the event its motor state counts: {early:?}");
        events.publish(NegotiationEvent {
            header: Header::new(stamp, "odom"),
            event: NegotiationEvent::FRONT_REACHED,
            detail: "test".into(),
        });
        let v = tokio::time::timeout(Duration::from_secs(20), cmd.recv()).await.expect("the period answered once its event came");
        assert!((v.linear.x - 0.2).abs() < 1e-12, "rolling speed of params/transition.yaml: {v:?}");
    });
    drop(claim);
}
