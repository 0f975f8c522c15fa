//! [`RobotModel`]: the robot as a tree of links and joints, built once from a URDF and
//! immutable afterwards. Every tool (kinematics, dynamics, the simulator, the CLI) reads the
//! robot through it; [`RobotModel::chain`] and [`RobotModel::leg`] cut serial chains out of
//! the tree in the form the dynamics take ([`SerialChain`]).
//!
//! Conventions are URDF's: a joint's `origin` places its frame in the parent link's frame,
//! the child link's frame is the joint frame rotated by q about `axis`; inertials are given
//! about the centre of mass in a frame placed by the inertial `origin` and are stored here
//! rotated into the link frame.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3};

use super::chain::{ChainLink, JointKind, SerialChain};
use super::leg::{Leg, LegJoint};

/// Relative tolerance of the inertia checks (principal moments and triangle inequality), to
/// accept tensors rounded to ~12 digits in a file.
const INERTIA_REL_TOL: f64 = 1e-9;

/// Why a URDF could not become a model, or a request on the model failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error("cannot read URDF {path}: {message}")]
    Io { path: String, message: String },
    #[error("URDF is not valid XML / URDF: {0}")]
    Parse(String),
    #[error("URDF has no links")]
    Empty,
    #[error("URDF names link `{0}` twice")]
    DuplicateLink(String),
    #[error("URDF names joint `{0}` twice")]
    DuplicateJoint(String),
    #[error("joint `{joint}` refers to link `{link}`, which the URDF does not define")]
    MissingLink { joint: String, link: String },
    #[error("link `{link}` is the child of two joints (`{first}` and `{second}`): a URDF must be a tree")]
    TwoParents { link: String, first: String, second: String },
    #[error("the URDF's joints form a loop through link `{0}`")]
    Loop(String),
    #[error("the URDF has {count} root links ({names}); it needs exactly one")]
    Roots { count: usize, names: String },
    #[error("joint `{joint}` has type {kind}, which this model does not support (revolute, continuous, fixed)")]
    UnsupportedJoint { joint: String, kind: String },
    #[error("joint `{joint}`: {why}")]
    InvalidJoint { joint: String, why: String },
    #[error("link `{link}` has an invalid inertial: {why}")]
    InvalidInertia { link: String, why: String },
    #[error("unknown link `{0}`")]
    UnknownLink(String),
    #[error("unknown joint `{0}`")]
    UnknownJoint(String),
    #[error("no serial chain from `{base}` to `{tip}`: {why}")]
    NotAChain { base: String, tip: String, why: String },
}

/// Mass properties of a link, in the link frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// [kg]
    pub mass: f64,
    /// Centre of mass in the link frame [m].
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, in the link frame's axes [kg·m²].
    pub inertia: Matrix3<f64>,
}

impl Inertial {
    pub fn zero() -> Self {
        Inertial { mass: 0.0, com: Vector3::zeros(), inertia: Matrix3::zeros() }
    }

    /// The same body described in a frame `pose` relative to which this one is given:
    /// `pose` maps this inertial's frame into the new frame.
    pub fn transformed(&self, pose: &Isometry3<f64>) -> Inertial {
        let r = pose.rotation.to_rotation_matrix();
        Inertial {
            mass: self.mass,
            com: (pose * nalgebra::Point3::from(self.com)).coords,
            inertia: r.matrix() * self.inertia * r.matrix().transpose(),
        }
    }

    /// A URDF `<inertial>` in its link's frame (its origin's pose applied), unchecked: the
    /// checks of a whole robot are [`RobotModel`]'s.
    pub fn of_urdf(i: &urdf_rs::Inertial) -> Inertial {
        let t = &i.inertia;
        let tensor = Matrix3::new(t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz);
        Inertial { mass: i.mass.value, com: Vector3::zeros(), inertia: tensor }.transformed(&pose_of(&i.origin))
    }

    /// Two rigidly joined bodies as one (both in the same frame): masses add, the centre of
    /// mass is the weighted mean, inertias move to it by the parallel-axis theorem.
    pub fn combined(&self, other: &Inertial) -> Inertial {
        let m = self.mass + other.mass;
        if m == 0.0 {
            return Inertial::zero();
        }
        let c = (self.com * self.mass + other.com * other.mass) / m;
        let shift = |i: &Inertial| {
            let d = i.com - c;
            i.inertia + i.mass * (Matrix3::identity() * d.dot(&d) - d * d.transpose())
        };
        Inertial { mass: m, com: c, inertia: shift(self) + shift(other) }
    }
}

/// A link of the tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    pub name: String,
    pub inertial: Inertial,
    /// Index (into [`RobotModel::joints`]) of the joint whose child this link is; `None` for
    /// the root.
    pub parent_joint: Option<usize>,
    /// Indices of the joints whose parent this link is, in URDF order.
    pub child_joints: Vec<usize>,
    /// The link's collision shapes, in URDF order (what the sim collides and the pictures
    /// draw).
    pub collisions: Vec<Collision>,
}

/// A collision primitive of a link; dimensions [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// Full edge lengths along the shape's x, y, z.
    Box {
        size: [f64; 3],
    },
    /// Axis along the shape's z.
    Cylinder {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// Axis along the shape's z; `length` between the two sphere centres.
    Capsule {
        radius: f64,
        length: f64,
    },
    /// A mesh file: kept by name only (the model draws and measures primitives).
    Mesh,
}

/// One collision shape and its pose in the link frame [m, rad].
#[derive(Debug, Clone, PartialEq)]
pub struct Collision {
    pub origin: Isometry3<f64>,
    pub shape: Shape,
}

fn collisions_of(l: &urdf_rs::Link) -> Vec<Collision> {
    l.collision
        .iter()
        .map(|c| Collision {
            origin: pose_of(&c.origin),
            shape: match &c.geometry {
                urdf_rs::Geometry::Box { size } => Shape::Box { size: size.0 },
                urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder { radius: *radius, length: *length },
                urdf_rs::Geometry::Sphere { radius } => Shape::Sphere { radius: *radius },
                urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule { radius: *radius, length: *length },
                urdf_rs::Geometry::Mesh { .. } => Shape::Mesh,
            },
        })
        .collect()
}

/// What a joint does, with its limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointType {
    /// Rotation about the axis within [lower, upper] [rad].
    Revolute { lower: f64, upper: f64 },
    /// Rotation about the axis without position limits.
    Continuous,
    /// Rigid.
    Fixed,
}

/// A joint of the tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub name: String,
    pub kind: JointType,
    /// Index of the parent link in [`RobotModel::links`].
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// Pose of the joint frame in the parent link frame at q = 0 [m, rad].
    pub origin: Isometry3<f64>,
    /// Unit rotation axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// Largest joint torque the URDF allows [N·m] (0 when the URDF gives none).
    pub effort_limit: f64,
    /// Largest joint speed the URDF allows [rad/s] (0 when the URDF gives none).
    pub velocity_limit: f64,
}

impl Joint {
    pub fn is_movable(&self) -> bool {
        !matches!(self.kind, JointType::Fixed)
    }

    /// Centre of the joint's range (thesis 7.2: the home configuration has every joint at its
    /// centre); 0 for continuous joints [rad].
    pub fn range_centre(&self) -> f64 {
        match self.kind {
            JointType::Revolute { lower, upper } => 0.5 * (lower + upper),
            _ => 0.0,
        }
    }

    /// Position limits [rad], or `None` for a continuous / fixed joint.
    pub fn limits(&self) -> Option<(f64, f64)> {
        match self.kind {
            JointType::Revolute { lower, upper } => Some((lower, upper)),
            _ => None,
        }
    }

    /// Pose of the child link frame in the parent link frame at joint value q [rad].
    pub fn transform(&self, q: f64) -> Isometry3<f64> {
        match self.kind {
            JointType::Fixed => self.origin,
            _ => self.origin * UnitQuaternion::from_axis_angle(&self.axis, q),
        }
    }
}

/// The immutable robot model: a tree of links and joints from a URDF.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotModel {
    name: String,
    links: Vec<Link>,
    joints: Vec<Joint>,
    root: usize,
    movable: Vec<usize>,
    link_index: HashMap<String, usize>,
    joint_index: HashMap<String, usize>,
}

/// A URDF pose (xyz, then roll-pitch-yaw about fixed axes) as an isometry.
pub fn pose_of(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, ya] = p.rpy.0;
    Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_rotation_matrix(&Rotation3::from_euler_angles(r, pi, ya)))
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Mass, centre and tensor of a URDF inertial, checked: finite, mass ≥ 0, tensor symmetric
/// positive semi-definite with principal moments that satisfy the triangle inequality
/// (I_a + I_b ≥ I_c, a property of every real mass distribution), zero when the mass is.
fn inertial_of(link: &urdf_rs::Link) -> Result<Inertial, ModelError> {
    let bad = |why: String| ModelError::InvalidInertia { link: link.name.clone(), why };
    let i = &link.inertial;
    let t = &i.inertia;
    let nums = [i.mass.value, t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz];
    if !all_finite(&nums) || !all_finite(&i.origin.xyz.0) || !all_finite(&i.origin.rpy.0) {
        return Err(bad("a number is not finite".into()));
    }
    let m = i.mass.value;
    if m < 0.0 {
        return Err(bad(format!("mass {m} kg is negative")));
    }
    let tensor = Matrix3::new(t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz);
    let scale = tensor.abs().max();
    if m == 0.0 {
        if scale > 0.0 {
            return Err(bad("zero mass with a non-zero inertia tensor".into()));
        }
    } else {
        let mut ev: Vec<f64> = tensor.symmetric_eigenvalues().iter().copied().collect();
        ev.sort_by(f64::total_cmp);
        let tol = INERTIA_REL_TOL * scale.max(f64::MIN_POSITIVE);
        if ev[0] < -tol {
            return Err(bad(format!(
                "the inertia tensor is not positive semi-definite (principal moments {:.6e}, {:.6e}, {:.6e} kg m^2)",
                ev[0], ev[1], ev[2]
            )));
        }
        if ev[0] + ev[1] < ev[2] - tol {
            return Err(bad(format!(
                "principal moments {:.6e} + {:.6e} < {:.6e} kg m^2 break the triangle inequality",
                ev[0], ev[1], ev[2]
            )));
        }
    }
    Ok(Inertial::of_urdf(i))
}

impl RobotModel {
    /// Read and check a URDF file.
    pub fn from_urdf_file(path: &Path) -> Result<RobotModel, ModelError> {
        let text =
            std::fs::read_to_string(path).map_err(|e| ModelError::Io { path: path.display().to_string(), message: e.to_string() })?;
        Self::from_urdf_str(&text)
    }

    /// Build the model from URDF text. Checks: the XML parses as URDF, names are unique, every
    /// joint's links exist, the joints form one tree (one root, no link with two parents, no
    /// loop), joint types are revolute / continuous / fixed with a finite unit axis and ordered
    /// finite limits, every inertial is physically valid.
    pub fn from_urdf_str(text: &str) -> Result<RobotModel, ModelError> {
        let robot = urdf_rs::read_from_string(text)
            .map_err(|e| ModelError::Parse(e.to_string().lines().next().unwrap_or("unknown error").to_string()))?;
        if robot.links.is_empty() {
            return Err(ModelError::Empty);
        }
        let mut link_index = HashMap::new();
        let mut links = Vec::with_capacity(robot.links.len());
        for l in &robot.links {
            if link_index.insert(l.name.clone(), links.len()).is_some() {
                return Err(ModelError::DuplicateLink(l.name.clone()));
            }
            links.push(Link {
                name: l.name.clone(),
                inertial: inertial_of(l)?,
                parent_joint: None,
                child_joints: Vec::new(),
                collisions: collisions_of(l),
            });
        }
        let mut joint_index = HashMap::new();
        let mut joints = Vec::with_capacity(robot.joints.len());
        for j in &robot.joints {
            let invalid = |why: String| ModelError::InvalidJoint { joint: j.name.clone(), why };
            if joint_index.insert(j.name.clone(), joints.len()).is_some() {
                return Err(ModelError::DuplicateJoint(j.name.clone()));
            }
            let find = |name: &str| {
                link_index.get(name).copied().ok_or_else(|| ModelError::MissingLink { joint: j.name.clone(), link: name.to_string() })
            };
            let parent = find(&j.parent.link)?;
            let child = find(&j.child.link)?;
            if parent == child {
                return Err(ModelError::Loop(j.child.link.clone()));
            }
            if !all_finite(&j.origin.xyz.0) || !all_finite(&j.origin.rpy.0) {
                return Err(invalid("origin is not finite".into()));
            }
            let lim = &j.limit;
            let kind = match j.joint_type {
                urdf_rs::JointType::Revolute => {
                    // urdf-rs gives all zeros for a missing <limit>, which URDF requires here.
                    if lim.lower == 0.0 && lim.upper == 0.0 && lim.effort == 0.0 && lim.velocity == 0.0 {
                        return Err(invalid("a revolute joint needs <limit lower upper effort velocity>".into()));
                    }
                    if !lim.lower.is_finite() || !lim.upper.is_finite() || lim.lower > lim.upper {
                        return Err(invalid(format!("revolute limits [{}, {}] are not finite and ordered", lim.lower, lim.upper)));
                    }
                    JointType::Revolute { lower: lim.lower, upper: lim.upper }
                }
                urdf_rs::JointType::Continuous => JointType::Continuous,
                urdf_rs::JointType::Fixed => JointType::Fixed,
                ref other => {
                    return Err(ModelError::UnsupportedJoint { joint: j.name.clone(), kind: format!("{other:?}").to_lowercase() });
                }
            };
            if !lim.effort.is_finite() || lim.effort < 0.0 || !lim.velocity.is_finite() || lim.velocity < 0.0 {
                return Err(invalid(format!("effort {} and velocity {} limits must be finite and >= 0", lim.effort, lim.velocity)));
            }
            let a = Vector3::from(j.axis.xyz.0);
            let axis = if kind == JointType::Fixed {
                Unit::try_new(a, 1e-12).unwrap_or(Vector3::x_axis())
            } else {
                if !all_finite(&j.axis.xyz.0) {
                    return Err(invalid("axis is not finite".into()));
                }
                Unit::try_new(a, 1e-12).ok_or_else(|| invalid("axis has zero length".into()))?
            };
            if let Some(first) = links[child].parent_joint {
                return Err(ModelError::TwoParents {
                    link: links[child].name.clone(),
                    first: joints_name(&joints, first),
                    second: j.name.clone(),
                });
            }
            links[child].parent_joint = Some(joints.len());
            links[parent].child_joints.push(joints.len());
            joints.push(Joint {
                name: j.name.clone(),
                kind,
                parent,
                child,
                origin: pose_of(&j.origin),
                axis,
                effort_limit: lim.effort,
                velocity_limit: lim.velocity,
            });
        }
        let roots: Vec<usize> = (0..links.len()).filter(|&i| links[i].parent_joint.is_none()).collect();
        if roots.is_empty() {
            // Every link has a parent: the joints must close a loop.
            return Err(ModelError::Loop(links[0].name.clone()));
        }
        if roots.len() > 1 {
            // Either a forest, or a loop detached from the tree (its links all have parents,
            // so they are no root; the roots we see are then the real ones).
            let names: Vec<&str> = roots.iter().map(|&i| links[i].name.as_str()).collect();
            return Err(ModelError::Roots { count: roots.len(), names: names.join(", ") });
        }
        let root = roots[0];
        // Every link must be reachable from the root, else some joints form a loop.
        let mut seen = vec![false; links.len()];
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            seen[l] = true;
            for &j in &links[l].child_joints {
                stack.push(joints[j].child);
            }
        }
        if let Some(l) = seen.iter().position(|s| !s) {
            return Err(ModelError::Loop(links[l].name.clone()));
        }
        let movable = (0..joints.len()).filter(|&j| joints[j].is_movable()).collect();
        Ok(RobotModel { name: robot.name, links, joints, root, movable, link_index, joint_index })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn links(&self) -> &[Link] {
        &self.links
    }

    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The root link (for Cricket `base_link`).
    pub fn root(&self) -> &Link {
        &self.links[self.root]
    }

    pub fn root_index(&self) -> usize {
        self.root
    }

    pub fn link(&self, name: &str) -> Result<&Link, ModelError> {
        self.link_index.get(name).map(|&i| &self.links[i]).ok_or_else(|| ModelError::UnknownLink(name.into()))
    }

    pub fn link_idx(&self, name: &str) -> Result<usize, ModelError> {
        self.link_index.get(name).copied().ok_or_else(|| ModelError::UnknownLink(name.into()))
    }

    pub fn joint(&self, name: &str) -> Result<&Joint, ModelError> {
        self.joint_index.get(name).map(|&i| &self.joints[i]).ok_or_else(|| ModelError::UnknownJoint(name.into()))
    }

    pub fn joint_idx(&self, name: &str) -> Result<usize, ModelError> {
        self.joint_index.get(name).copied().ok_or_else(|| ModelError::UnknownJoint(name.into()))
    }

    /// Indices (into [`Self::joints`]) of the revolute and continuous joints, in URDF order.
    pub fn movable_joint_indices(&self) -> &[usize] {
        &self.movable
    }

    /// The revolute and continuous joints, in URDF order (the order of every joint vector
    /// `q` taken by the whole-robot functions).
    pub fn movable_joints(&self) -> Vec<&Joint> {
        self.movable.iter().map(|&j| &self.joints[j]).collect()
    }

    /// Position of a joint in [`Self::movable_joints`].
    pub fn movable_position(&self, name: &str) -> Result<usize, ModelError> {
        let j = self.joint_idx(name)?;
        self.movable
            .iter()
            .position(|&m| m == j)
            .ok_or_else(|| ModelError::InvalidJoint { joint: name.into(), why: "is fixed, not movable".into() })
    }

    /// Sum of all link masses [kg].
    pub fn total_mass(&self) -> f64 {
        self.links.iter().map(|l| l.inertial.mass).sum()
    }

    /// Home configuration: every movable joint at the centre of its range, continuous joints
    /// at 0 (thesis 7.2, Fig. 7-5), in [`Self::movable_joints`] order [rad].
    pub fn home_pose(&self) -> Vec<f64> {
        self.movable.iter().map(|&j| self.joints[j].range_centre()).collect()
    }

    /// Mass of the subtree hanging from a link, the link included [kg].
    pub fn subtree_mass(&self, link: usize) -> f64 {
        self.links[link].inertial.mass + self.links[link].child_joints.iter().map(|&j| self.subtree_mass(self.joints[j].child)).sum::<f64>()
    }

    /// Mass of the links of one leg (everything below its abduction joint) [kg].
    pub fn leg_mass(&self, leg: Leg) -> Result<f64, ModelError> {
        let j = self.joint(&leg.joint_name(LegJoint::ShoulderAbduction))?;
        Ok(self.subtree_mass(j.child))
    }

    /// Inertial (in `link`'s frame) of the rigid body that moves with `link`: the link, the
    /// links reached from it through fixed joints and, when `locked` is given, through movable
    /// joints held at `locked(joint_name)` [rad]. Joints in `skip` (the chain's own movable
    /// joints) and everything below them are left out.
    fn body_inertial(&self, link: usize, skip: &[usize], locked: Option<&dyn Fn(&str) -> f64>) -> Inertial {
        let mut acc = self.links[link].inertial;
        for &j in &self.links[link].child_joints {
            if skip.contains(&j) {
                continue;
            }
            let joint = &self.joints[j];
            let pose = match (joint.kind, locked) {
                (JointType::Fixed, _) => joint.origin,
                (_, Some(f)) => joint.transform(f(&joint.name)),
                (_, None) => continue,
            };
            acc = acc.combined(&self.body_inertial(joint.child, skip, locked).transformed(&pose));
        }
        acc
    }

    /// The serial chain of movable joints on the path from `base_link` (held fixed) down to
    /// `tip_link`. Fixed joints on the path are folded into the next joint's origin; links
    /// hanging from a chain link by fixed joints are lumped into it (they move with it); links
    /// below the tip or on movable branches off the path are left out (see
    /// [`Self::chain_locked`] to lump them in).
    pub fn chain(&self, base_link: &str, tip_link: &str) -> Result<SerialChain, ModelError> {
        self.chain_impl(base_link, tip_link, None)
    }

    /// Like [`Self::chain`], but movable joints off the path (below the tip, or side branches)
    /// are held at `locked(joint_name)` [rad] and their links lumped rigidly into the chain
    /// link they hang from (e.g. a leg with its track held: the sprocket joins the distal).
    pub fn chain_locked(&self, base_link: &str, tip_link: &str, locked: &dyn Fn(&str) -> f64) -> Result<SerialChain, ModelError> {
        self.chain_impl(base_link, tip_link, Some(locked))
    }

    fn chain_impl(&self, base_link: &str, tip_link: &str, locked: Option<&dyn Fn(&str) -> f64>) -> Result<SerialChain, ModelError> {
        let base = self.link_idx(base_link)?;
        let tip = self.link_idx(tip_link)?;
        let not_chain = |why: &str| ModelError::NotAChain { base: base_link.into(), tip: tip_link.into(), why: why.into() };
        let mut path = Vec::new();
        let mut l = tip;
        while l != base {
            match self.links[l].parent_joint {
                Some(j) => {
                    path.push(j);
                    l = self.joints[j].parent;
                }
                None => return Err(not_chain("the base is not an ancestor of the tip")),
            }
        }
        path.reverse();
        let movable_path: Vec<usize> = path.iter().copied().filter(|&j| self.joints[j].is_movable()).collect();
        if movable_path.is_empty() {
            return Err(not_chain("there is no movable joint between them"));
        }
        let mut out: Vec<ChainLink> = Vec::with_capacity(movable_path.len());
        let mut pending = Isometry3::identity(); // fixed transforms since the last movable joint
        for &j in &path {
            let joint = &self.joints[j];
            if joint.kind == JointType::Fixed {
                pending *= joint.origin;
                continue;
            }
            let inertial = self.body_inertial(joint.child, &movable_path, locked);
            out.push(ChainLink {
                joint_name: joint.name.clone(),
                link_name: self.links[joint.child].name.clone(),
                kind: match joint.kind {
                    JointType::Revolute { lower, upper } => JointKind::Revolute { lower, upper },
                    _ => JointKind::Continuous,
                },
                origin: pending * joint.origin,
                axis: joint.axis,
                mass: inertial.mass,
                com: inertial.com,
                inertia: inertial.inertia,
            });
            pending = Isometry3::identity();
        }
        Ok(SerialChain { base_link: base_link.into(), links: out })
    }

    /// One leg on the fixed body: the five movable joints abduction, flexion, knee, ankle and
    /// track, root -> `<leg>_sprocket`. The last link's frame origin is the leg tip (D-H
    /// frame 5) whatever the track angle.
    pub fn leg(&self, leg: Leg) -> Result<SerialChain, ModelError> {
        self.chain(&self.root().name, &leg.link_name("sprocket"))
    }

    /// One leg with its track held (walking, thesis 5.2 / 7.3): the four D-H joints, root ->
    /// `<leg>_distal`, the sprocket lumped into the distal link at track angle 0 (it is
    /// axisymmetric, so the angle does not matter).
    pub fn leg_locked_track(&self, leg: Leg) -> Result<SerialChain, ModelError> {
        self.chain_locked(&self.root().name, &leg.link_name("distal"), &|_| 0.0)
    }

    /// The four legs as 5-joint chains (see [`Self::leg`]), in [`Leg::ALL`] order.
    pub fn leg_chains(&self) -> Result<Vec<SerialChain>, ModelError> {
        Leg::ALL.iter().map(|&l| self.leg(l)).collect()
    }

    /// Pose of every link in the root frame for joint values `q` in
    /// [`Self::movable_joints`] order [rad], with the root at `root_pose`.
    pub fn link_poses(&self, q: &[f64], root_pose: &Isometry3<f64>) -> Result<Vec<Isometry3<f64>>, ModelError> {
        if q.len() != self.movable.len() {
            return Err(ModelError::InvalidJoint {
                joint: "(all)".into(),
                why: format!("{} joint values given, the model has {} movable joints", q.len(), self.movable.len()),
            });
        }
        if let Some(k) = q.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::InvalidJoint {
                joint: self.joints[self.movable[k]].name.clone(),
                why: format!("value {} is not finite", q[k]),
            });
        }
        let mut value = vec![0.0; self.joints.len()];
        for (k, &j) in self.movable.iter().enumerate() {
            value[j] = q[k];
        }
        Ok(self.compose(root_pose, |j| Some(self.joints[j].transform(value[j]))).unwrap_or_default())
    }

    /// Pose of every link with the root at `root_pose`, composed down the tree from each
    /// joint's child-in-parent pose `edge(joint index)`; `None` if an edge is missing.
    pub fn compose(
        &self,
        root_pose: &Isometry3<f64>,
        mut edge: impl FnMut(usize) -> Option<Isometry3<f64>>,
    ) -> Option<Vec<Isometry3<f64>>> {
        let mut poses = vec![Isometry3::identity(); self.links.len()];
        poses[self.root] = *root_pose;
        let mut stack = vec![self.root];
        while let Some(l) = stack.pop() {
            for &j in &self.links[l].child_joints {
                let child = self.joints[j].child;
                poses[child] = poses[l] * edge(j)?;
                stack.push(child);
            }
        }
        Some(poses)
    }

    /// Centre of mass of the whole robot in the world frame, for joint values `q`
    /// ([`Self::movable_joints`] order, rad) and the root at `root_pose` [m].
    pub fn center_of_mass(&self, q: &[f64], root_pose: &Isometry3<f64>) -> Result<Vector3<f64>, ModelError> {
        let poses = self.link_poses(q, root_pose)?;
        let mut m = 0.0;
        let mut c = Vector3::zeros();
        for (l, p) in self.links.iter().zip(&poses) {
            m += l.inertial.mass;
            c += l.inertial.mass * (p * nalgebra::Point3::from(l.inertial.com)).coords;
        }
        if m <= 0.0 {
            return Err(ModelError::InvalidInertia { link: self.root().name.clone(), why: "the robot has no mass".into() });
        }
        Ok(c / m)
    }
}

fn joints_name(joints: &[Joint], i: usize) -> String {
    joints[i].name.clone()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::default_urdf_path;

    fn cricket() -> RobotModel {
        RobotModel::from_urdf_file(&default_urdf_path()).expect("urdf/cricket.urdf loads")
    }

    fn point(p: &Isometry3<f64>) -> Vector3<f64> {
        p.translation.vector
    }

    #[test]
    fn cricket_urdf_is_a_22_kg_quadruped_with_heavy_legs() {
        let m = cricket();
        assert_eq!(m.root().name, "base_link");
        assert_eq!(m.movable_joints().len(), 20);
        let names: Vec<&str> = m.movable_joints().iter().map(|j| j.name.as_str()).collect();
        for leg in Leg::ALL {
            for j in LegJoint::ALL {
                assert!(names.contains(&leg.joint_name(j).as_str()), "{leg} {j:?}");
            }
        }
        // Masses sum link by link to the URDF header's budget: 22.334 kg, the author's V-REP
        // model (AIM 2016).
        assert!((m.total_mass() - 22.334).abs() < 1e-12, "{}", m.total_mass());
        let legs: f64 = Leg::ALL.iter().map(|&l| m.leg_mass(l).unwrap()).sum();
        assert!(legs / m.total_mass() > 0.6, "legs over 60 % of the robot (thesis 7.2)");
    }

    #[test]
    fn home_pose_is_the_range_centre_and_a_rolling_stance() {
        let m = cricket();
        let home = m.home_pose();
        for (j, q) in m.movable_joints().iter().zip(&home) {
            match j.limits() {
                Some((lo, hi)) => assert!((q - 0.5 * (lo + hi)).abs() < 1e-15),
                None => assert_eq!(*q, 0.0),
            }
        }
        let poses = m.link_poses(&home, &Isometry3::identity()).unwrap();
        let mut bottoms = Vec::new();
        for leg in Leg::ALL {
            let d = &poses[m.link_idx(&leg.link_name("distal")).unwrap()];
            // The track runs along the distal x axis: horizontal, along the body's length.
            let x = d.rotation * Vector3::x();
            assert!(x.z.abs() < 1e-12 && (x.x.abs() - 1.0).abs() < 1e-12, "{leg} track not flat: {x}");
            // Front tracks point forward from the ankle, rear ones backward (mirror images).
            assert_eq!(x.x.signum(), leg.longitudinal_sign());
            // Lateral axis of the track along y: the belt's ground face is horizontal.
            assert!(((d.rotation * Vector3::z()).y.abs() - 1.0).abs() < 1e-12);
            bottoms.push(point(d).z);
        }
        for b in &bottoms {
            assert!((b - bottoms[0]).abs() < 1e-12, "track centre lines in one plane: {bottoms:?}");
        }
        // Body box (half height 0.06 m, from the URDF) clear of the ground plane under the
        // tracks (h_t/2 = 0.049 m below the centre lines).
        let base = m.root();
        assert!(base.inertial.mass > 0.0);
        let ground = bottoms[0] - 0.049;
        assert!(-0.06 - ground > 0.2, "body clearance {}", -0.06 - ground);
    }

    #[test]
    fn equal_joint_values_give_mirror_images() {
        let m = cricket();
        let mut q = m.home_pose();
        // A pose away from every symmetry: each leg gets the same values.
        for leg in Leg::ALL {
            for (k, j) in LegJoint::ALL.iter().enumerate() {
                let i = m.movable_position(&leg.joint_name(*j)).unwrap();
                q[i] = [0.3, -1.1, 0.7, -0.4, 2.0][k];
            }
        }
        let poses = m.link_poses(&q, &Isometry3::identity()).unwrap();
        for suffix in ["thigh", "shank", "distal", "sprocket"] {
            let p = |leg: Leg| point(&poses[m.link_idx(&leg.link_name(suffix)).unwrap()]);
            let fl = p(Leg::FL);
            for leg in [Leg::FR, Leg::RL, Leg::RR] {
                let mirrored = Vector3::new(fl.x * leg.longitudinal_sign(), fl.y * leg.lateral_sign(), fl.z);
                assert!((p(leg) - mirrored).norm() < 1e-12, "{leg} {suffix}: {} vs {}", p(leg), mirrored);
            }
        }
    }

    #[test]
    fn leg_chains_cut_from_the_tree() {
        let m = cricket();
        for leg in Leg::ALL {
            let c = m.leg(leg).unwrap();
            let names: Vec<&str> = c.joint_names().collect();
            let want: Vec<String> = LegJoint::ALL.iter().map(|&j| leg.joint_name(j)).collect();
            assert_eq!(names, want);
            assert_eq!(c.base_link, "base_link");
            let locked = m.leg_locked_track(leg).unwrap();
            assert_eq!(locked.dof(), 4);
            // The locked distal carries the sprocket: masses add, CoM moves toward the tip.
            let d = m.link(&leg.link_name("distal")).unwrap().inertial;
            let s = m.link(&leg.link_name("sprocket")).unwrap().inertial;
            let l = locked.links.last().unwrap();
            assert!((l.mass - d.mass - s.mass).abs() < 1e-12);
            let tip = m.joint(&leg.joint_name(LegJoint::Track)).unwrap().origin.translation.vector;
            let want_com = (d.com * d.mass + tip * s.mass) / (d.mass + s.mass);
            assert!((l.com - want_com).norm() < 1e-12);
            // Total chain mass equals the leg's subtree mass.
            let sum: f64 = c.links.iter().map(|l| l.mass).sum();
            assert!((sum - m.leg_mass(leg).unwrap()).abs() < 1e-12);
        }
        let e = m.chain("FL_distal", "base_link").unwrap_err().to_string();
        assert!(e.contains("not an ancestor"), "{e}");
        assert!(m.chain("base_link", "nope").unwrap_err().to_string().contains("unknown link `nope`"));
        assert!(m.joint("FL_elbow").unwrap_err().to_string().contains("unknown joint `FL_elbow`"));
    }

    /// Composite inertia by parallel axes against a closed form: two unit cubes side by side
    /// are one 2 x 1 x 1 box.
    #[test]
    fn combined_inertia_matches_the_box_formula() {
        let cube = |x: f64| Inertial { mass: 1.0, com: Vector3::new(x, 0.0, 0.0), inertia: Matrix3::from_diagonal_element(1.0 / 6.0) };
        let both = cube(-0.5).combined(&cube(0.5));
        let (m, a, b, c) = (2.0, 2.0, 1.0, 1.0);
        let want =
            Matrix3::from_diagonal(&Vector3::new(m / 12.0 * (b * b + c * c), m / 12.0 * (a * a + c * c), m / 12.0 * (a * a + b * b)));
        assert!((both.inertia - want).norm() < 1e-15 && both.com.norm() < 1e-15);
        // A rotated inertial is the same body: R I R^T keeps the trace and the eigenvalues.
        let r = Isometry3::rotation(Vector3::new(0.3, -0.2, 1.1));
        let t = both.transformed(&r);
        assert!((t.inertia.trace() - want.trace()).abs() < 1e-14);
    }

    const SMALL: &str = r#"<robot name="t">
      <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="b"><inertial><origin xyz="0.5 0 0"/><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="c"><inertial><origin xyz="0 0 0.25"/><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="d"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="f" type="fixed"><origin xyz="1 0 0" rpy="0 0 0.5"/><parent link="b"/><child link="c"/></joint>
      <joint name="j2" type="continuous"><origin xyz="0.2 0 0"/><parent link="c"/><child link="d"/><axis xyz="0 1 0"/></joint>
    </robot>"#;

    #[test]
    fn fixed_joints_fold_into_the_chain_and_agree_with_the_tree() {
        let m = RobotModel::from_urdf_str(SMALL).unwrap();
        let c = m.chain("a", "d").unwrap();
        assert_eq!(c.dof(), 2);
        // b and c move together: 2.5 kg.
        assert!((c.links[0].mass - 2.5).abs() < 1e-15);
        // Second method: the tree's link poses against the chain's product of transforms.
        let q = [0.4, -0.9];
        let tree = m.link_poses(&q, &Isometry3::identity()).unwrap();
        let mut t = Isometry3::identity();
        for (l, qi) in c.links.iter().zip(q) {
            t = t * l.origin * UnitQuaternion::from_axis_angle(&l.axis, qi);
        }
        let d = &tree[m.link_idx("d").unwrap()];
        assert!((t.to_homogeneous() - d.to_homogeneous()).norm() < 1e-14);
        // Whole-robot CoM from link poses against the hand sum.
        let com = m.center_of_mass(&q, &Isometry3::identity()).unwrap();
        let mut want = Vector3::zeros();
        for (name, mass) in [("a", 1.0), ("b", 2.0), ("c", 0.5), ("d", 1.0)] {
            let l = m.link(name).unwrap();
            want += mass * (tree[m.link_idx(name).unwrap()] * nalgebra::Point3::from(l.inertial.com)).coords;
        }
        assert!((com - want / 4.5).norm() < 1e-14);
        assert!(m.center_of_mass(&[0.0], &Isometry3::identity()).is_err());
        assert!(m.center_of_mass(&[f64::NAN, 0.0], &Isometry3::identity()).unwrap_err().to_string().contains("j1"));
    }

    fn err(text: &str) -> String {
        RobotModel::from_urdf_str(text).unwrap_err().to_string()
    }

    #[test]
    fn broken_urdfs_give_clear_errors() {
        assert!(err("<robot name=\"x\"><link name=\"a\"></robot").starts_with("URDF is not valid"));
        let e = err(&SMALL.replace("<parent link=\"c\"/>", "<parent link=\"zz\"/>"));
        assert!(e.contains("joint `j2`") && e.contains("`zz`"), "{e}");
        let e = err(&SMALL.replace("<child link=\"d\"/>", "<child link=\"b\"/>"));
        assert!(e.contains("two joints"), "{e}");
        // A loop: d -> a makes every link a child.
        let looped = SMALL.replace("</robot>", r#"<joint name="back" type="fixed"><parent link="d"/><child link="a"/></joint></robot>"#);
        assert!(err(&looped).contains("loop"), "{}", err(&looped));
        let e = err(&SMALL.replace("ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\"", "ixx=\"0.01\" iyy=\"0.01\" izz=\"0.05\""));
        assert!(e.contains("link `c`") && e.contains("triangle"), "{e}");
        let e = err(&SMALL.replace("<mass value=\"2\"/>", "<mass value=\"-2\"/>"));
        assert!(e.contains("negative"), "{e}");
        let e = err(&SMALL.replace("ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\"", "ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0.5\""));
        assert!(e.contains("positive semi-definite"), "{e}");
        let e = err(&SMALL.replace("lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\""));
        assert!(e.contains("j1") && e.contains("ordered"), "{e}");
        let e = err(&SMALL.replace("<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>", ""));
        assert!(e.contains("j1") && e.contains("needs <limit"), "{e}");
        let e = err(&SMALL.replace("type=\"continuous\"", "type=\"prismatic\""));
        assert!(e.contains("prismatic"), "{e}");
        let e = err(&SMALL.replace("<link name=\"d\">", "<link name=\"a\">"));
        assert!(e.contains("twice"), "{e}");
        let two_roots = SMALL.replace("</robot>", r#"<link name="lonely"/></robot>"#);
        assert!(err(&two_roots).contains("root links"), "{}", err(&two_roots));
        for e in [err("<robot name=\"x\"><link name=\"a\"></robot"), err(&two_roots)] {
            assert_eq!(e.lines().count(), 1, "one line: {e}");
        }
    }
}
