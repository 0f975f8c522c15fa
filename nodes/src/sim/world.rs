//! The simulated world: Cricket from its URDF on a floor with an optional step, leg joints
//! as rapier multibody joints (reduced coordinates: no joint drift, joints do not sag; one
//! multibody per leg on a mount glued to the body, or one for the whole robot, see
//! [`build`]), leg
//! motors applying their operating-point torque as a pair of equal and opposite torques on
//! the two links of each joint (exactly the generalized force τ on that joint), tracks as
//! conveyor belts ([`super::belt`]), and the energy ledger.
//!
//! [`World::new`] (in [`build`]) makes the world from the URDF and the parameters; this
//! file steps it and reads it out.

use std::collections::{BTreeMap, HashMap};

use locomotion::motor::{MotorParams, OperatingPoint};
use locomotion::negotiation::NegotiationEvent;
use rapier3d::prelude::*;
use rapier3d_urdf::urdf_rs::{JointType, Robot};
use rapier3d_urdf::{UrdfColliderHandle, UrdfJointHandle, UrdfLinkHandle, UrdfLoaderOptions, UrdfRobot, UrdfRobotHandles};

use super::SimError;
use super::belt::{BeltHooks, BeltSurface, BoxSpan};
use super::config::SimParams;
use super::control::{JointTarget, joint_drive, track_drive};
use super::energy::{EnergyLedger, MechanicalEnergy};
use super::events::{NegotiationDetector, StepContacts};
use super::urdf_check::{LEG_JOINT_KINDS, LEGS, TRACK_JOINT_KIND, parse_and_check};
use super::watchdog::{Watchdog, WatchdogChange};

mod build;

/// Everything the world is built from.
#[derive(Debug, Clone)]
pub struct WorldSpec {
    /// URDF text and a name for messages.
    pub urdf: String,
    pub urdf_source: String,
    pub sim: SimParams,
    /// Motor constants by kind (the `<kind>` of `motor.<kind>` in `params/motors.yaml`).
    pub motors: BTreeMap<String, MotorParams>,
    /// Sprocket (drive wheel) radius of the tracks R [m].
    pub sprocket_radius_m: f64,
}

/// A leg joint and its motor.
#[derive(Debug, Clone)]
struct LegJoint {
    name: String,
    mb_handle: MultibodyJointHandle,
    child: RigidBodyHandle,
    parent: RigidBodyHandle,
    /// Bodies moved by this joint (its child and everything below it).
    subtree: Vec<RigidBodyHandle>,
    dof: usize,
    motor: MotorParams,
    /// Reflected rotor inertia n² J [kg·m²], the multibody's armature on this dof.
    armature: f64,
    lower: f64,
    upper: f64,
    target: JointTarget,
    op: OperatingPoint,
    q: f64,
    qd: f64,
    /// Whether the last target was clamped into the range (a burst of clamped commands is
    /// warned about once, at its start).
    clamping: bool,
}

/// A track: its belt colliders, sprocket axis and belt state.
#[derive(Debug, Clone)]
struct Track {
    name: String,
    /// The link the sprocket axis is fixed in (parent of `<leg>_track`).
    carrier: RigidBodyHandle,
    /// Sprocket axis in the carrier's frame (unit).
    axis_local: Vector,
    colliders: Vec<ColliderHandle>,
    motor: MotorParams,
    /// Sprocket + reflected rotor inertia J_b = n² J [kg·m²].
    inertia: f64,
    omega: f64,
    angle: f64,
    omega_target: f64,
    op: OperatingPoint,
    /// Whether the last speed command was clamped to the no-load speed (as for a joint).
    clamping: bool,
}

/// One joint's reading for /joint_states: position [rad], velocity [rad/s], effort [N·m].
#[derive(Debug, Clone, PartialEq)]
pub struct JointReading {
    pub name: String,
    pub position: f64,
    pub velocity: f64,
    pub effort: f64,
}

/// One motor's state: the operating point applied over the last step.
#[derive(Debug, Clone, PartialEq)]
pub struct MotorReading {
    pub name: String,
    pub voltage: f64,
    pub current: f64,
    pub torque: f64,
    pub speed: f64,
}

/// Pose and twist of the robot's root body (the URDF root link).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState {
    /// Position [m] and orientation quaternion (x, y, z, w) in the world (z up).
    pub position: [f64; 3],
    pub orientation: [f64; 4],
    /// Linear velocity of the root link's origin [m/s] and angular velocity [rad/s], world.
    pub linear_velocity: [f64; 3],
    pub angular_velocity: [f64; 3],
}

/// Something the sim tells its user (the node logs or publishes it).
#[derive(Debug, Clone, PartialEq)]
pub enum SimNotice {
    Negotiation {
        event: NegotiationEvent,
        time_s: f64,
    },
    Watchdog(WatchdogChange),
    /// A command was refused; the last safe target is kept.
    BadCommand(String),
    /// A command was clamped into what the joint or motor can do (first of a burst).
    Clamped(String),
}

/// What a collider belongs to, for contact bookkeeping.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Owner {
    Floor,
    Step,
    /// A robot collider: leg index (None for the body) and track index if it is a belt.
    Robot {
        leg: Option<usize>,
        belt: Option<usize>,
    },
}

/// A robot contact point of the last step, as [`World::contact_list`] reports it.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactReading {
    /// The leg of the robot's collider (None for the body).
    pub leg: Option<usize>,
    /// The collider is a track's belt.
    pub belt: bool,
    /// It touches the step (else the floor).
    pub on_step: bool,
    /// World contact normal out of the robot.
    pub normal_out: [f64; 3],
    /// Impulse on the robot over the step [N·s].
    pub impulse_n_s: [f64; 3],
}

/// The robot's side of a contact pair ([`World::robot_side`]).
#[derive(Debug, Clone, Copy)]
struct RobotSide {
    collider: ColliderHandle,
    leg: Option<usize>,
    belt: Option<usize>,
    other: Owner,
    /// +1 if the robot's collider is the pair's collider 1, else -1.
    sign: Real,
}

/// One contact point of a robot collider in the last step ([`World::robot_contacts`]).
struct RobotContact {
    /// The robot's collider, its leg (None for the body) and track index if it is a belt.
    collider: ColliderHandle,
    leg: Option<usize>,
    belt: Option<usize>,
    /// What it touches.
    other: Owner,
    /// Contact normal out of the robot, world frame.
    normal_out: Vector,
    /// World contact point (on collider 1 of the pair) [m].
    point: Vector,
    /// Impulse on the robot over the step [N·s].
    impulse: Vector,
}

pub struct World {
    params: SimParams,
    gravity: Vector,
    integration: IntegrationParameters,
    pipeline: PhysicsPipeline,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    impulse_joints: ImpulseJointSet,
    multibodies: MultibodyJointSet,
    soft_bodies: SoftBodySet,
    ccd: CCDSolver,
    hooks: BeltHooks,
    link_bodies: HashMap<String, RigidBodyHandle>,
    owners: HashMap<ColliderHandle, Owner>,
    robot_bodies: Vec<RigidBodyHandle>,
    root: RigidBodyHandle,
    /// One joint handle of each leg multibody.
    mb_handles: Vec<MultibodyJointHandle>,
    joints: Vec<LegJoint>,
    tracks: Vec<Track>,
    sprocket_radius: f64,
    time_s: f64,
    steps: u64,
    ledger: EnergyLedger,
    detector: NegotiationDetector,
    watchdog: Watchdog,
    notices: Vec<SimNotice>,
    /// Step geometry: riser x [m] and height [m] (height 0: no step).
    step_x: f64,
    step_height: f64,
    last_contacts: StepContacts,
    /// Last step's belt drive force along the belt, per track [N] (from contact impulses).
    belt_force: [f64; 4],
    /// Robot bodies' velocities and centres of mass at the start of the step (reused buffer).
    before: Vec<(RigidBodyHandle, (Vector, Vector, Vector))>,
}

fn v3(v: Vector) -> [f64; 3] {
    [v.x as f64, v.y as f64, v.z as f64]
}

impl World {
    fn read_joint_state(&mut self) {
        for j in &mut self.joints {
            let (mb, link_id) = self.multibodies.get(j.mb_handle).expect("joint");
            let link = mb.link(link_id).expect("link");
            j.dof = link.assembly_id();
            j.q = link.joint().coords()[3] as f64;
            j.qd = mb.generalized_velocity()[j.dof] as f64;
        }
    }

    /// Hands each leg joint's limit to the solver only if the joint starts this step outside
    /// its range. rapier builds a limit row whenever the axis has a limit, but bounds its
    /// impulse to [0, 0] unless `coords < min` or `max < coords` at the step's start
    /// (rapier3d 0.36 `unit_joint_limit_constraint`): the same test on the same numbers
    /// here leaves out only rows that cannot push. The limit values stay in the joint.
    fn arm_violated_limits(&mut self) {
        for j in &self.joints {
            let Some((mb, link_id)) = self.multibodies.get_mut(j.mb_handle) else { continue };
            let Some(link) = mb.link_mut(link_id) else { continue };
            let axis = JointAxis::AngX as usize; // a revolute joint's one free axis
            let q = link.joint.coords()[axis];
            let data = &mut link.joint.data;
            let lim = data.limits[axis];
            let violated = q < lim.min || lim.max < q;
            data.limit_axes.set(JointAxesMask::ANG_X, violated);
        }
    }

    /// Joint axis in the world (unit).
    fn joint_axis(&self, j: &LegJoint) -> Vector {
        let child = &self.bodies[j.child];
        let (mb, link_id) = self.multibodies.get(j.mb_handle).expect("joint");
        let frame2 = mb.link(link_id).expect("link").joint().data.local_frame2;
        (child.position().rotation * frame2.rotation * Vector::X).normalize()
    }

    /// Diagonal of the joint-space mass matrix for joint `j`: composite inertia of its
    /// subtree about its axis plus the armature [kg·m²].
    fn joint_inertia(&self, j: &LegJoint) -> (f64, Vector) {
        let child = &self.bodies[j.child];
        let (mb, link_id) = self.multibodies.get(j.mb_handle).expect("joint");
        let data = &mb.link(link_id).expect("link").joint().data;
        let frame2 = data.local_frame2;
        let axis = (child.position().rotation * frame2.rotation * Vector::X).normalize();
        let anchor = child.position().transform_point(frame2.translation);
        let mut m = j.armature;
        for h in &j.subtree {
            let rb = &self.bodies[*h];
            let mp = &rb.mass_properties().local_mprops;
            let r = rb.center_of_mass() - anchor;
            let d = r - axis * r.dot(axis);
            let rot = rb.position().rotation * mp.principal_inertia_local_frame;
            let a_loc = rot.inverse() * axis;
            let pi = mp.principal_inertia();
            m += (mp.mass() * d.length_squared()) as f64
                + (pi.x * a_loc.x * a_loc.x + pi.y * a_loc.y * a_loc.y + pi.z * a_loc.z * a_loc.z) as f64;
        }
        (m, axis)
    }

    /// Advance one physics step (`sim.time_step_s`).
    pub fn step(&mut self) {
        let dt = self.params.time_step_s;
        if let Some(c) = self.watchdog.check(self.time_s) {
            for j in &mut self.joints {
                j.target = JointTarget::hold(j.target.position);
            }
            for t in &mut self.tracks {
                t.omega_target = 0.0;
            }
            self.notices.push(SimNotice::Watchdog(c));
        }
        for h in &self.robot_bodies {
            self.bodies[*h].reset_torques(false);
        }
        // Leg motors.
        let (kp, kd) = (self.params.joint_control.kp_nm_per_rad, self.params.joint_control.kd_nm_s_per_rad);
        for i in 0..self.joints.len() {
            // M_jj only multiplies the acceleration feed-forward: computed when there is one.
            let (inertia, axis) = if self.joints[i].target.acceleration != 0.0 {
                self.joint_inertia(&self.joints[i])
            } else {
                (0.0, self.joint_axis(&self.joints[i]))
            };
            let j = &mut self.joints[i];
            j.op = joint_drive(&j.motor, kp, kd, &j.target, j.q, j.qd, inertia);
            let tau = axis * j.op.torque as Real;
            self.bodies[j.child].add_torque(tau, false);
            self.bodies[j.parent].add_torque(-tau, false);
            self.ledger.add_motor(&j.op, j.motor.resistance_ohm, dt, false);
        }
        // Track motors and the belt surfaces the contact hook will use.
        for (i, t) in self.tracks.iter_mut().enumerate() {
            let axis_world = self.bodies[t.carrier].position().rotation * t.axis_local;
            for c in &t.colliders {
                if let Some(b) = self.hooks.belts.get_mut(c) {
                    b.track = i;
                    b.axis_world = axis_world;
                    b.speed = (t.omega * self.sprocket_radius) as Real;
                }
            }
        }

        self.before.clear();
        for h in &self.robot_bodies {
            let rb = &self.bodies[*h];
            self.before.push((*h, (rb.linvel(), rb.angvel(), rb.center_of_mass())));
        }
        if self.params.prune_idle_limit_rows {
            self.arm_violated_limits();
        }
        let ip = self.integration;
        self.run_pipeline(&ip);

        // Contacts: dissipation, belt reactions, what touches what.
        let mut belt_impulse = [0.0f64; 4];
        let mut contacts = StepContacts::default();
        let mut dissipated = 0.0f64;
        for c in self.robot_contacts() {
            let Some(rb_h) = self.colliders[c.collider].parent() else { continue };
            let rb = &self.bodies[rb_h];
            let x = c.point;
            // The belt's surface velocity at the point, over the step (its speed is held).
            let belt_v = match c.belt {
                Some(t) => {
                    let b = self.hooks.belts[&c.collider];
                    let e = b.axis_world.cross(c.normal_out);
                    belt_impulse[t] += c.impulse.dot(e) as f64;
                    e * b.speed
                }
                None => Vector::ZERO,
            };
            let v = rb.velocity_at_point(x) + belt_v;
            // The work of an impulse that takes a velocity from v⁻ to v⁺ is
            // P·(v⁻ + v⁺)/2; v⁻ is taken at the start of the step.
            let (lv, av, com) = self.before.iter().find(|b| b.0 == rb_h).expect("robot body").1;
            let v0 = lv + av.cross(x - com) + belt_v;
            dissipated -= 0.5 * (c.impulse.dot(v) as f64 + c.impulse.dot(v0) as f64);
            match c.other {
                Owner::Floor => contacts.robot_touches_floor = true,
                Owner::Step => {
                    if let Some(l) = c.leg {
                        contacts.leg_touches_step[l] = true;
                    }
                }
                Owner::Robot { .. } => {}
            }
        }
        self.ledger.contact_dissipation_j += dissipated;

        // Track motors and belt states: J ω⁺ = J ω + τ dt + R Σ P·ê (see `track_drive`).
        for (i, t) in self.tracks.iter_mut().enumerate() {
            self.belt_force[i] = -belt_impulse[i] / dt;
            let load = self.sprocket_radius * belt_impulse[i];
            let (op, next) = track_drive(&t.motor, t.inertia, t.omega_target, t.omega, load, dt);
            t.op = op;
            self.ledger.add_motor(&t.op, t.motor.resistance_ohm, dt, true);
            t.angle += t.op.speed * dt;
            t.omega = next;
        }
        self.read_joint_state();
        self.time_s += dt;
        self.steps += 1;

        // Which tracks sit above the step top.
        if self.step_height > 0.0 {
            for (i, t) in self.tracks.iter().enumerate() {
                let lowest = t.colliders.iter().map(|c| self.colliders[*c].compute_aabb().mins.z as f64).fold(f64::INFINITY, f64::min);
                contacts.leg_above_step_top[i] = lowest > self.step_height - self.params.events.on_top_margin_m;
            }
            for e in self.detector.update(self.time_s, &contacts) {
                self.notices.push(SimNotice::Negotiation { event: e, time_s: self.time_s });
            }
        }
        self.last_contacts = contacts;
    }

    /// Set one leg joint's target. A non-finite value keeps the last safe target and
    /// returns the warning (also queued as a notice).
    pub fn set_joint_target(&mut self, name: &str, target: JointTarget) -> Result<(), SimError> {
        let now = self.time_s;
        let j = self.joints.iter_mut().find(|j| j.name == name).ok_or_else(|| SimError::Command(format!("no leg joint `{name}`")))?;
        if !target.is_finite() {
            let msg = format!("joint `{name}`: non-finite target {:?}; keeping the last safe target {:.4} rad", target, j.target.position);
            self.notices.push(SimNotice::BadCommand(msg.clone()));
            return Err(SimError::Command(msg));
        }
        let mut t = target;
        t.position = t.position.clamp(j.lower, j.upper);
        // Rounding at a limit is not a clamp worth a word.
        let clamped = (t.position - target.position).abs() > 1e-9;
        if clamped && !j.clamping {
            self.notices.push(SimNotice::Clamped(format!(
                "joint `{name}`: target {:.4} rad is outside its range [{:.4}, {:.4}] rad; clamped to {:.4} rad \
                 (said once until a target is in range again)",
                target.position, j.lower, j.upper, t.position
            )));
        }
        j.clamping = clamped;
        j.target = t;
        if let Some(c) = self.watchdog.feed(now) {
            self.notices.push(SimNotice::Watchdog(c));
        }
        Ok(())
    }

    /// Set a track's sprocket speed target [rad/s] (positive drives forward).
    pub fn set_track_speed(&mut self, name: &str, omega: f64) -> Result<(), SimError> {
        let now = self.time_s;
        let radius = self.sprocket_radius;
        let t = self.tracks.iter_mut().find(|t| t.name == name).ok_or_else(|| SimError::Command(format!("no track `{name}`")))?;
        if !omega.is_finite() {
            let msg = format!("track `{name}`: non-finite speed {omega}; keeping {:.4} rad/s", t.omega_target);
            self.notices.push(SimNotice::BadCommand(msg.clone()));
            return Err(SimError::Command(msg));
        }
        // The belt cannot run faster than its motor's no-load speed (params/motors.yaml).
        let limit = t.motor.no_load_speed();
        let clamped = omega.abs() > limit;
        if clamped && !t.clamping {
            self.notices.push(SimNotice::Clamped(format!(
                "track `{name}`: speed {omega:.3} rad/s ({:.3} m/s of belt) is beyond its no-load speed {limit:.3} rad/s \
                 ({:.3} m/s); clamped (said once until a command is within it again)",
                omega * radius,
                limit * radius
            )));
        }
        t.clamping = clamped;
        t.omega_target = omega.clamp(-limit, limit);
        if let Some(c) = self.watchdog.feed(now) {
            self.notices.push(SimNotice::Watchdog(c));
        }
        Ok(())
    }

    /// Set all four tracks to a belt speed [m/s].
    pub fn set_belt_speed_all(&mut self, v_m_s: f64) -> Result<(), SimError> {
        let names: Vec<String> = self.tracks.iter().map(|t| t.name.clone()).collect();
        for n in names {
            self.set_track_speed(&n, v_m_s / self.sprocket_radius)?;
        }
        Ok(())
    }

    /// Hold every leg joint at its current target (feeds the watchdog).
    pub fn hold_joints(&mut self) {
        let now = self.time_s;
        for j in &mut self.joints {
            j.target = JointTarget::hold(j.target.position);
        }
        if let Some(c) = self.watchdog.feed(now) {
            self.notices.push(SimNotice::Watchdog(c));
        }
    }

    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    pub fn steps(&self) -> u64 {
        self.steps
    }

    pub fn params(&self) -> &SimParams {
        &self.params
    }

    pub fn sprocket_radius_m(&self) -> f64 {
        self.sprocket_radius
    }

    pub fn leg_joint_names(&self) -> Vec<String> {
        self.joints.iter().map(|j| j.name.clone()).collect()
    }

    pub fn track_names(&self) -> Vec<String> {
        self.tracks.iter().map(|t| t.name.clone()).collect()
    }

    /// Position limits of a leg joint [rad].
    pub fn joint_limits(&self, name: &str) -> Option<(f64, f64)> {
        self.joints.iter().find(|j| j.name == name).map(|j| (j.lower, j.upper))
    }

    pub fn joint_target(&self, name: &str) -> Option<JointTarget> {
        self.joints.iter().find(|j| j.name == name).map(|j| j.target)
    }

    /// Every leg joint's position [rad], in the order of [`Self::leg_joint_names`], without
    /// building the readings (for per-step checks such as the rolling study's deviation).
    pub fn leg_joint_positions(&self) -> impl Iterator<Item = f64> + '_ {
        self.joints.iter().map(|j| j.q)
    }

    /// Every leg joint, then every track (position = sprocket angle, effort = motor torque).
    pub fn joint_states(&self) -> Vec<JointReading> {
        let mut v: Vec<JointReading> =
            self.joints.iter().map(|j| JointReading { name: j.name.clone(), position: j.q, velocity: j.qd, effort: j.op.torque }).collect();
        v.extend(self.tracks.iter().map(|t| JointReading {
            name: t.name.clone(),
            position: t.angle,
            velocity: t.omega,
            effort: t.op.torque,
        }));
        v
    }

    /// Every motor's operating point over the last step, same order as [`Self::joint_states`].
    pub fn motor_states(&self) -> Vec<MotorReading> {
        let r = |name: &str, p: &OperatingPoint| MotorReading {
            name: name.to_string(),
            voltage: p.voltage,
            current: p.current,
            torque: p.torque,
            speed: p.speed,
        };
        let mut v: Vec<MotorReading> = self.joints.iter().map(|j| r(&j.name, &j.op)).collect();
        v.extend(self.tracks.iter().map(|t| r(&t.name, &t.op)));
        v
    }

    /// Every motor's current over the last step [A], in the order of [`Self::motor_states`],
    /// without building the readings (for per-step logs such as `MotorUseLog`).
    pub fn motor_currents(&self) -> impl Iterator<Item = f64> + '_ {
        self.joints.iter().map(|j| j.op.current).chain(self.tracks.iter().map(|t| t.op.current))
    }

    /// The leg joints' mechanical power summed, each joint's counted as eq. 6.3 counts it,
    /// max(τ ω, 0) (braking is not recovered) [W]: the "power" AIM 2016 plots for its gait.
    pub fn leg_joint_power_w(&self) -> f64 {
        self.joints.iter().map(|j| locomotion::motor::counted_mechanical_power_w(j.op.torque * j.op.speed)).sum()
    }

    /// Motor constants in the order of [`Self::motor_states`].
    pub fn motor_params(&self) -> Vec<MotorParams> {
        self.joints.iter().map(|j| j.motor).chain(self.tracks.iter().map(|t| t.motor)).collect()
    }

    pub fn body_state(&self) -> BodyState {
        let rb = &self.bodies[self.root];
        let pose = rb.position();
        let q = pose.rotation;
        BodyState {
            position: v3(pose.translation),
            orientation: [q.x as f64, q.y as f64, q.z as f64, q.w as f64],
            linear_velocity: v3(rb.velocity_at_point(pose.translation)),
            angular_velocity: v3(rb.angvel()),
        }
    }

    /// Centre of mass of the whole robot [m] and its total mass [kg].
    pub fn robot_com(&self) -> ([f64; 3], f64) {
        let mut m = 0.0;
        let mut c = [0.0; 3];
        for h in &self.robot_bodies {
            let rb = &self.bodies[*h];
            let mi = rb.mass() as f64;
            let x = v3(rb.center_of_mass());
            m += mi;
            for k in 0..3 {
                c[k] += mi * x[k];
            }
        }
        (c.map(|x| x / m.max(1e-12)), m)
    }

    /// Robot's lowest and highest points (of its colliders) [m].
    pub fn robot_extent(&self) -> ([f64; 3], [f64; 3]) {
        let (a, b) = robot_aabb(&self.bodies, &self.colliders, &self.robot_bodies);
        (v3(a), v3(b))
    }

    pub fn step_geometry(&self) -> (f64, f64, f64) {
        (self.step_x, self.step_height, self.params.step.depth_m)
    }

    pub fn energy(&self) -> &EnergyLedger {
        &self.ledger
    }

    /// Last step's belt drive force along each belt [N] (from the contact impulses).
    pub fn belt_forces(&self) -> [f64; 4] {
        self.belt_force
    }

    pub fn last_contacts(&self) -> &StepContacts {
        &self.last_contacts
    }

    pub fn negotiation(&self) -> &NegotiationDetector {
        &self.detector
    }

    pub fn watchdog_tripped(&self) -> bool {
        self.watchdog.tripped()
    }

    /// Notices since the last call.
    pub fn drain_notices(&mut self) -> Vec<SimNotice> {
        std::mem::take(&mut self.notices)
    }

    /// Mechanical energy now: bodies, rotors and belts, potential (z = 0 datum).
    pub fn mechanical_energy(&self) -> MechanicalEnergy {
        let g = self.params.gravity_m_s2;
        let mut e = MechanicalEnergy::default();
        for h in &self.robot_bodies {
            let rb = &self.bodies[*h];
            let mp = &rb.mass_properties().local_mprops;
            let m = mp.mass() as f64;
            let v = rb.linvel();
            let w_loc = (rb.position().rotation * mp.principal_inertia_local_frame).inverse() * rb.angvel();
            let pi = mp.principal_inertia();
            e.bodies_kinetic_j += 0.5 * m * (v.length_squared() as f64)
                + 0.5 * ((pi.x * w_loc.x * w_loc.x + pi.y * w_loc.y * w_loc.y + pi.z * w_loc.z * w_loc.z) as f64);
            e.potential_j += m * g * rb.center_of_mass().z as f64;
        }
        for j in &self.joints {
            e.rotors_kinetic_j += 0.5 * j.armature * j.qd * j.qd;
        }
        for t in &self.tracks {
            e.rotors_kinetic_j += 0.5 * t.inertia * t.omega * t.omega;
        }
        e
    }

    /// Masses and centres of mass of the bodies below a joint, with its axis and anchor in
    /// the world — for checks against statics computed outside the solver.
    pub fn joint_frame(&self, name: &str) -> Option<([f64; 3], [f64; 3])> {
        let j = self.joints.iter().find(|j| j.name == name)?;
        let (_, axis) = self.joint_inertia(j);
        let child = &self.bodies[j.child];
        let (mb, link_id) = self.multibodies.get(j.mb_handle)?;
        let frame2 = mb.link(link_id)?.joint().data.local_frame2;
        Some((v3(child.position().transform_point(frame2.translation)), v3(axis)))
    }

    /// Every robot contact point of the last step, for diagnostics.
    pub fn contact_list(&self) -> Vec<ContactReading> {
        self.robot_contacts()
            .map(|c| ContactReading {
                leg: c.leg,
                belt: c.belt.is_some(),
                on_step: c.other == Owner::Step,
                normal_out: v3(c.normal_out),
                impulse_n_s: v3(c.impulse),
            })
            .collect()
    }

    /// Every point at which a robot collider pushed on the terrain in the last step: the
    /// points the solver used ([`solved_points`]) with an impulse, in the narrow phase's
    /// order. The one reading of rapier's contact impulses, for the energy ledger and for
    /// diagnostics.
    fn robot_contacts(&self) -> impl Iterator<Item = RobotContact> + '_ {
        self.narrow_phase.contact_pairs().filter_map(|pair| self.robot_side(pair)).flat_map(move |(pair, rigid, side)| {
            let c1_pose = *self.colliders[pair.collider1].position();
            rigid.solver_manifolds().iter().flat_map(move |m| {
                let n = m.data.normal;
                solved_points(m).filter_map(move |pt| {
                    let d = &pt.data;
                    if d.impulse == 0.0 && d.warmstart_tangent_world == Vector::ZERO {
                        return None;
                    }
                    // Impulse on collider 1's body: λ_n along −n plus the friction impulse.
                    let p1 = -n * d.impulse + d.warmstart_tangent_world;
                    Some(RobotContact {
                        collider: side.collider,
                        leg: side.leg,
                        belt: side.belt,
                        other: side.other,
                        normal_out: n * side.sign,
                        point: c1_pose.transform_point(pt.local_p1),
                        impulse: p1 * side.sign,
                    })
                })
            })
        })
    }

    /// A rigid contact pair between a robot collider and something else, with the robot's
    /// side of it (its collider, leg, belt, what it touches, and the sign that turns the
    /// pair's quantities, given for collider 1, into the robot's); None for any other pair.
    fn robot_side<'p>(&self, pair: &'p ContactPair) -> Option<(&'p ContactPair, &'p RigidPairContacts, RobotSide)> {
        let PairContacts::Rigid(rigid) = &pair.contacts else { return None };
        let side = |collider, owner: &Owner, other: &Owner, sign: Real| match owner {
            Owner::Robot { leg, belt } => Some(RobotSide { collider, leg: *leg, belt: *belt, other: *other, sign }),
            _ => None,
        };
        let (o1, o2) = (self.owners.get(&pair.collider1)?, self.owners.get(&pair.collider2)?);
        let s = side(pair.collider1, o1, o2, 1.0).or_else(|| side(pair.collider2, o2, o1, -1.0))?;
        Some((pair, rigid, s))
    }

    /// World pose of a URDF link's frame: position [m] and rotation (x, y, z, w).
    pub fn link_pose(&self, name: &str) -> Option<([f64; 3], [f64; 4])> {
        let rb = &self.bodies[*self.link_bodies.get(name)?];
        let p = rb.position();
        let q = p.rotation;
        Some((v3(p.translation), [q.x as f64, q.y as f64, q.z as f64, q.w as f64]))
    }

    /// World centre of mass [m] and mass [kg] of a URDF link's body, as the solver has them.
    pub fn link_mass_and_com(&self, name: &str) -> Option<(f64, [f64; 3])> {
        let rb = &self.bodies[*self.link_bodies.get(name)?];
        Some((rb.mass() as f64, v3(rb.center_of_mass())))
    }

    /// One rapier pipeline step of the whole world with the given integration parameters.
    fn run_pipeline(&mut self, ip: &IntegrationParameters) {
        self.pipeline.step(
            self.gravity,
            ip,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibodies,
            &mut self.soft_bodies,
            &mut self.ccd,
            &self.hooks,
            &(),
        );
    }

    /// Make the robot's root body fixed in the world (for bench-top checks of one leg).
    pub fn fix_root(&mut self) {
        self.bodies[self.root].set_body_type(RigidBodyType::Fixed, true);
        // A zero-length step applies the change (the multibody loses its 6 root dofs and
        // rebuilds its per-dof vectors), then the damping and armature are set again.
        let mut ip = self.integration;
        ip.dt = 0.0;
        self.run_pipeline(&ip);
        self.read_joint_state();
        for h in &self.mb_handles {
            let (mb, _) = self.multibodies.get_mut(*h).expect("multibody");
            mb.damping_mut().fill(0.0);
        }
        for j in &self.joints {
            let (mb, _) = self.multibodies.get_mut(j.mb_handle).expect("multibody");
            mb.armature_mut()[j.dof] = j.armature as Real;
        }
    }
}

/// The points of a contact manifold the solver used in the last step. A point the belt hook
/// dropped (`belt.rs`, an end roller the box covers) keeps the impulse it last had, so the
/// impulse read-back must not walk `m.points` itself.
fn solved_points(m: &ContactManifold) -> impl Iterator<Item = &TrackedContact<ContactData>> {
    m.data.solver_contacts.iter().map(|sc| &m.points[sc.contact_indices()[0] as usize])
}

fn robot_aabb(bodies: &RigidBodySet, colliders: &ColliderSet, robot: &[RigidBodyHandle]) -> (Vector, Vector) {
    let mut min = Vector::splat(Real::MAX);
    let mut max = Vector::splat(Real::MIN);
    for h in robot {
        let rb = &bodies[*h];
        for c in rb.colliders() {
            let co = &colliders[*c];
            let pose = *rb.position() * co.position_wrt_parent().copied().unwrap_or(Pose::IDENTITY);
            let aabb = co.shape().compute_aabb(&pose);
            min = min.min(aabb.mins);
            max = max.max(aabb.maxs);
        }
    }
    (min, max)
}
