//! The real `cricket_transition` binary in lockstep (`lockstep:=true`, as `cricket negotiate`
//! runs it) does not answer its first period before its `negotiation_events` reader has
//! matched a writer. Events are sparse, so the node cannot wait for them by stamp; an event
//! that reached the reader before that match would only come after the writer's next
//! heartbeat, periods late. One such run of `cricket negotiate` stopped a period early
//! (11.51 s instead of 11.52 s: the stall timer never took FRONT_REACHED).
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::cricket::{NegotiationEvent, StepDescription};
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
fn lockstep_answers_only_once_the_events_writer_is_matched() {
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
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        let argv = vec!["transition_lockstep_test".to_string()];
        let mut me = RosNode::start_with_args(
            NodeSpec {
                name: "transition_lockstep_test",
                default_param_files: &[],
                params: vec![],
            },
            &argv,
        )
        .unwrap();
        let cmd = me
            .subscription::<Twist>("cmd_vel", qos::reliable())
            .unwrap();
        let step = me
            .publisher::<StepDescription>("step_description", qos::latched())
            .unwrap();
        let odom = me.publisher::<Odometry>("odom", qos::reliable()).unwrap();
        // Both of ours matched on the node's side too: it has heard the writers.
        let t0 = std::time::Instant::now();
        while (step.matched(&me) == 0 || odom.matched(&me) == 0 || cmd.matched(&me) == 0)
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
        let mut o = Odometry::default();
        o.header = Header::new(stamp, "odom");
        o.pose.pose.position.x = 0.5;
        odom.publish(o);
        // The period's inputs are all in, but no events writer exists: no answer.
        let early = tokio::time::timeout(Duration::from_secs(2), cmd.recv()).await;
        assert!(
            early.is_err(),
            "answered before any negotiation_events writer matched: {early:?}"
        );
        // An events writer appears (it publishes nothing): the period is answered.
        let _events = me
            .publisher::<NegotiationEvent>("negotiation_events", qos::reliable())
            .unwrap();
        let v = tokio::time::timeout(Duration::from_secs(20), cmd.recv())
            .await
            .expect("the period answered once the writer matched");
        assert!(
            (v.linear.x - 0.2).abs() < 1e-12,
            "rolling speed of params/transition.yaml: {v:?}"
        );
    });
    drop(claim);
}
