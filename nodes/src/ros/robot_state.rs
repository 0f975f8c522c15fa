//! What robot_state_publisher gives a ROS graph, from the sim's own state (issue 18):
//! `robot_description` (the URDF text), `/tf_static` (fixed joints) and `/tf` (every movable
//! joint from the joint state, and `odom → base_link` from the body pose, REP 105), all with
//! the URDF's link names as frame ids; and the world (the step) as markers.
//!
//! The sim publishes these itself rather than through a robot_state_publisher-like node of its
//! own: it has the joint values and the body pose of the same instant, so `/tf` carries the
//! `/joint_states` and `/odom` stamp exactly, with no extra process on the lockstep path and no
//! matching of two topics by stamp. The edges come from `locomotion::kinematics::frames`.

use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::geometry_msgs::{Point, Pose, Quaternion, Transform, TransformStamped, Vector3};
use cricket_msgs::std_msgs::{ColorRGBA, Header, StringMsg};
use cricket_msgs::tf2_msgs::TFMessage;
use cricket_msgs::visualization_msgs::{Marker, MarkerArray};
use locomotion::kinematics::frames::JointFrames;
use locomotion::model::{ModelError, RobotModel};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

/// REP 105's world-fixed frame, in which the sim reports the body pose.
pub const ODOM_FRAME: &str = "odom";

/// The robot's description and frame tree, built once from the URDF; [`Self::tf`] fills a
/// preallocated message.
#[derive(Debug, Clone)]
pub struct RobotState {
    urdf: String,
    model: RobotModel,
    frames: JointFrames,
    /// Indices of the movable joints, in the order of `tf.transforms[1..]`.
    moving: Vec<usize>,
    tf: TFMessage,
}

fn transform_of(p: &Isometry3<f64>) -> Transform {
    let t = p.translation.vector;
    let q = p.rotation.quaternion();
    Transform { translation: Vector3 { x: t.x, y: t.y, z: t.z }, rotation: Quaternion { x: q.i, y: q.j, z: q.k, w: q.w } }
}

/// A pose [m] and quaternion (x, y, z, w) from a message, if every value is finite and the
/// quaternion is not near zero (it is normalised).
pub fn checked_isometry(position: [f64; 3], xyzw: [f64; 4]) -> Option<Isometry3<f64>> {
    let finite = position.iter().chain(&xyzw).all(|v| v.is_finite());
    (finite && xyzw.iter().map(|v| v * v).sum::<f64>() > 1e-12).then(|| isometry(position, xyzw))
}

/// A pose [m] and quaternion (x, y, z, w) as an isometry; the quaternion is normalised.
pub fn isometry(position: [f64; 3], xyzw: [f64; 4]) -> Isometry3<f64> {
    let [x, y, z, w] = xyzw;
    Isometry3::from_parts(
        Translation3::new(position[0], position[1], position[2]),
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z)),
    )
}

impl RobotState {
    /// From the URDF text and the joint-state name order the sim publishes.
    pub fn new<S: AsRef<str>>(urdf: &str, joint_names: &[S]) -> Result<RobotState, ModelError> {
        let model = RobotModel::from_urdf_str(urdf)?;
        let frames = JointFrames::new(&model, joint_names)?;
        let moving: Vec<usize> = (0..model.joints().len()).filter(|&j| model.joints()[j].is_movable()).collect();
        let edge = |frame: &str, child: &str| TransformStamped {
            header: Header::new(Time::default(), frame),
            child_frame_id: child.to_string(),
            transform: Transform::default(),
        };
        let mut transforms = vec![edge(ODOM_FRAME, &model.root().name)];
        for &j in &moving {
            let joint = &model.joints()[j];
            transforms.push(edge(&model.links()[joint.parent].name, &model.links()[joint.child].name));
        }
        Ok(RobotState { urdf: urdf.to_string(), model, frames, moving, tf: TFMessage { transforms } })
    }

    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    /// `robot_description`: the URDF text.
    pub fn description(&self) -> StringMsg {
        StringMsg { data: self.urdf.clone() }
    }

    /// `/tf_static`: every fixed joint at `stamp` (an empty list when the URDF has none).
    pub fn tf_static(&self, stamp: Time) -> TFMessage {
        let m = &self.model;
        let transforms = m
            .joints()
            .iter()
            .filter(|j| !j.is_movable())
            .map(|j| TransformStamped {
                header: Header::new(stamp.clone(), &m.links()[j.parent].name),
                child_frame_id: m.links()[j.child].name.clone(),
                transform: transform_of(&j.origin),
            })
            .collect();
        TFMessage { transforms }
    }

    /// `/tf` at `stamp`: `odom → root` at `root_pose`, then every movable joint's child in its
    /// parent for `positions` [rad] in the joint-state order given to [`Self::new`].
    pub fn tf(&mut self, stamp: Time, positions: &[f64], root_pose: &Isometry3<f64>) -> Result<&TFMessage, ModelError> {
        let edges = self.frames.compute(&self.model, positions)?;
        let out = &mut self.tf.transforms;
        out[0].transform = transform_of(root_pose);
        for (slot, &j) in out[1..].iter_mut().zip(&self.moving) {
            slot.transform = transform_of(&edges[j]);
        }
        for t in out.iter_mut() {
            t.header.stamp = stamp.clone();
        }
        Ok(&self.tf)
    }
}

/// Which instants to take at most `frequency_hz` on sim time: the first of each 1/f interval,
/// as robot_state_publisher's `publish_frequency` thins /tf; none for 0. The sim gates /tf with
/// it, and the filmstrip its poses, so both keep the same instants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Throttle {
    frequency_hz: f64,
    last: Option<i64>,
}

impl Throttle {
    /// A finite frequency >= 0 [Hz].
    pub fn new(frequency_hz: f64) -> Result<Throttle, String> {
        if !(frequency_hz.is_finite() && frequency_hz >= 0.0) {
            return Err(format!("frequency {frequency_hz} Hz: need a finite value >= 0"));
        }
        Ok(Throttle { frequency_hz, last: None })
    }

    /// Whether the instant `t_s` [s] is taken; call once per candidate, in time order.
    pub fn due(&mut self, t_s: f64) -> bool {
        if self.frequency_hz == 0.0 {
            return false;
        }
        // The slack keeps t = k/f in interval k: sim time is a sum of steps, which after
        // 100 s lies up to about 1e-9 s below k/f. 1e-6 of an interval (50 ns at 20 Hz)
        // covers that and stays far below a control period.
        let k = (t_s * self.frequency_hz + 1e-6).floor() as i64;
        let due = self.last != Some(k);
        self.last = Some(k);
        due
    }
}

/// The step as a box in `odom` (riser at `riser_x_m`, `depth_m` deep, `width_m` wide, `height_m`
/// high, on the floor z = 0), for a latched MarkerArray; no marker for a flat floor.
pub fn step_markers(stamp: Time, riser_x_m: f64, height_m: f64, depth_m: f64, width_m: f64) -> MarkerArray {
    if height_m <= 0.0 {
        return MarkerArray::default();
    }
    let cube = Marker {
        header: Header::new(stamp, ODOM_FRAME),
        ns: "step".into(),
        id: 0,
        r#type: Marker::CUBE,
        action: Marker::ADD,
        pose: Pose { position: Point { x: riser_x_m + 0.5 * depth_m, y: 0.0, z: 0.5 * height_m }, orientation: Quaternion::identity() },
        scale: Vector3 { x: depth_m, y: width_m, z: height_m },
        color: ColorRGBA { r: 0.72, g: 0.6, b: 0.45, a: 1.0 },
        ..Default::default()
    };
    MarkerArray { markers: vec![cube] }
}

/// The measured support while walking, in `odom` on the ground plane (z = 0): the support
/// polygon of `contacts` (hull, closed line) and the centre of gravity's projection, green
/// while the stability margin is positive, red otherwise. An empty polygon draws nothing but
/// the projection.
pub fn support_markers(stamp: Time, contacts: &[nalgebra::Point3<f64>], cog: &nalgebra::Point3<f64>, margin_m: f64) -> MarkerArray {
    let colour = if margin_m > 0.0 { ColorRGBA { r: 0.1, g: 0.7, b: 0.2, a: 1.0 } } else { ColorRGBA { r: 0.85, g: 0.1, b: 0.1, a: 1.0 } };
    let marker = |id: i32, ty: i32| Marker {
        header: Header::new(stamp.clone(), ODOM_FRAME),
        ns: "support".into(),
        id,
        r#type: ty,
        action: Marker::ADD,
        pose: Pose { position: Point::default(), orientation: Quaternion::identity() },
        color: colour.clone(),
        ..Default::default()
    };
    let mut polygon = marker(0, Marker::LINE_STRIP);
    polygon.scale.x = 0.005;
    if let Ok(hull) = locomotion::stability::SupportPolygon::from_contacts(contacts) {
        polygon.points = hull.vertices().iter().chain(hull.vertices().first()).map(|v| Point { x: v.x, y: v.y, z: 0.0 }).collect();
    }
    let mut centre = marker(1, Marker::SPHERE);
    centre.pose.position = Point { x: cog.x, y: cog.y, z: 0.0 };
    centre.scale = Vector3 { x: 0.02, y: 0.02, z: 0.02 };
    MarkerArray { markers: vec![polygon, centre] }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn urdf() -> String {
        std::fs::read_to_string(locomotion::model::default_urdf_path()).unwrap()
    }

    fn iso(t: &Transform) -> Isometry3<f64> {
        let (p, q) = (&t.translation, &t.rotation);
        isometry([p.x, p.y, p.z], [q.x, q.y, q.z, q.w])
    }

    #[test]
    fn tf_chain_from_odom_is_the_models_link_poses() {
        let text = urdf();
        let model = RobotModel::from_urdf_str(&text).unwrap();
        let names: Vec<String> = model.movable_joints().iter().map(|j| j.name.clone()).collect();
        let q: Vec<f64> = (0..names.len()).map(|k| 0.2 * (1.7 * k as f64).cos()).collect();
        let root = isometry([1.0, 0.2, 0.15], [0.01, 0.1, -0.03, 0.99]);
        let mut rs = RobotState::new(&text, &names).unwrap();
        let stamp = Time { sec: 3, nanosec: 5 };
        let tf = rs.tf(stamp.clone(), &q, &root).unwrap().clone();
        assert_eq!(tf.transforms.len(), 1 + names.len());
        let mut pose: HashMap<String, Isometry3<f64>> = HashMap::from([(ODOM_FRAME.to_string(), Isometry3::identity())]);
        while pose.len() <= model.links().len() {
            let before = pose.len();
            for t in &tf.transforms {
                assert_eq!(t.header.stamp, stamp);
                if let Some(p) = pose.get(&t.header.frame_id).copied() {
                    pose.entry(t.child_frame_id.clone()).or_insert(p * iso(&t.transform));
                }
            }
            assert!(pose.len() > before, "the tf tree does not reach every link");
        }
        let want = model.link_poses(&q, &root).unwrap();
        for (l, w) in model.links().iter().zip(&want) {
            let g = pose[&l.name];
            assert!((g.translation.vector - w.translation.vector).norm() < 1e-12, "{}", l.name);
            assert!((g.rotation.inverse() * w.rotation).angle() < 1e-9, "{}", l.name);
        }
        // No fixed joint in cricket.urdf: /tf_static is empty but well formed.
        assert!(rs.tf_static(stamp).transforms.is_empty());
    }

    #[test]
    fn fixed_joints_go_to_tf_static() {
        let text = urdf().replace(
            "</robot>",
            r#"<link name="imu"/><joint name="imu_mount" type="fixed"><parent link="base_link"/><child link="imu"/><origin xyz="0.1 0 0.06" rpy="0 0 0"/></joint></robot>"#,
        );
        let model = RobotModel::from_urdf_str(&text).unwrap();
        let names: Vec<String> = model.movable_joints().iter().map(|j| j.name.clone()).collect();
        let rs = RobotState::new(&text, &names).unwrap();
        let st = rs.tf_static(Time::default());
        assert_eq!(st.transforms.len(), 1);
        assert_eq!((st.transforms[0].header.frame_id.as_str(), st.transforms[0].child_frame_id.as_str()), ("base_link", "imu"));
        assert!((st.transforms[0].transform.translation.x - 0.1).abs() < 1e-15);
        // A fixed joint named in the joint state is refused.
        let mut bad = names.clone();
        bad.push("imu_mount".into());
        assert!(RobotState::new(&text, &bad).is_err());
    }

    #[test]
    fn support_markers_close_the_hull_and_colour_by_margin() {
        use nalgebra::Point3;
        let c = [
            Point3::new(0.0, 0.0, 0.1),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(1.0, 1.0, 0.0),
            Point3::new(0.0, 1.0, 0.2),
            Point3::new(0.5, 0.5, 0.0),
        ];
        let m = support_markers(Time::default(), &c, &Point3::new(0.4, 0.5, 0.3), 0.4);
        let line = &m.markers[0].points;
        // The four corners (the inner contact is not a vertex), closed, on the ground.
        assert_eq!(line.len(), 5);
        assert_eq!(line.first(), line.last());
        assert!(line.iter().all(|p| p.z == 0.0));
        assert_eq!((m.markers[1].pose.position.x, m.markers[1].pose.position.z), (0.4, 0.0));
        assert!(m.markers[0].color.g > m.markers[0].color.r);
        let bad = support_markers(Time::default(), &[], &Point3::new(0.0, 0.0, 0.3), f64::NEG_INFINITY);
        assert!(bad.markers[0].points.is_empty() && bad.markers[1].color.r > bad.markers[1].color.g);
    }

    #[test]
    fn throttle_takes_the_first_instant_of_each_interval() {
        let mut r = Throttle::new(20.0).unwrap();
        let due: Vec<usize> = (0..30).filter(|&k| r.due(k as f64 * 0.01)).collect();
        assert_eq!(due, [0, 5, 10, 15, 20, 25]);
        let mut every = Throttle::new(100.0).unwrap();
        assert!((0..30).all(|k| every.due(k as f64 * 0.01)));
        let mut off = Throttle::new(0.0).unwrap();
        assert!(!(0..30).any(|k| off.due(k as f64 * 0.01)));
        assert!(Throttle::new(f64::NAN).is_err() && Throttle::new(-1.0).is_err());
        // Instants that are a running sum of 2 ms steps, as the sim's clock is, up to 300 s:
        // every 25th step (each 50 ms) is taken, none other.
        let mut r = Throttle::new(20.0).unwrap();
        let mut t = 0.0;
        for k in 0..150_000 {
            assert_eq!(r.due(t), k % 25 == 0, "step {k} at t = {t:.12} s");
            t += 0.002;
        }
    }

    #[test]
    fn step_marker_is_the_step_box() {
        let m = step_markers(Time::default(), 1.0, 0.2, 0.6, 1.5);
        let c = &m.markers[0];
        assert_eq!((c.r#type, c.header.frame_id.as_str()), (Marker::CUBE, ODOM_FRAME));
        // Riser face at x = 1.0, top at z = 0.2.
        assert!((c.pose.position.x - 0.5 * c.scale.x - 1.0).abs() < 1e-12);
        assert!((c.pose.position.z + 0.5 * c.scale.z - 0.2).abs() < 1e-12);
        assert!(step_markers(Time::default(), 1.0, 0.0, 0.6, 1.5).markers.is_empty());
    }
}
