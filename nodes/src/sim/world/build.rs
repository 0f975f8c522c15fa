//! Building the world: the URDF checked and prepared (each sprocket lumped into its
//! carrier, the track joints fixed), the rapier bodies, colliders and multibody joints of the
//! robot (one multibody per leg on a mount glued to the body, or one for the whole robot),
//! the floor and the step, the motors and belts. [`World`] itself steps and reads out.
use super::*;

impl World {
    /// Build the world. Errors: a broken or inconsistent URDF, a parameter naming a joint
    /// that does not exist, a motor kind missing from the motor table, bad numbers.
    pub fn new(spec: &WorldSpec) -> Result<Self, SimError> {
        let p = spec.sim.clone();
        p.validate()?;
        if !spec.sprocket_radius_m.is_finite() || spec.sprocket_radius_m <= 0.0 {
            return Err(SimError::Param(format!("sprocket radius {} m: must be finite and > 0", spec.sprocket_radius_m)));
        }
        let mut robot = parse_and_check(&spec.urdf, &spec.urdf_source)?;
        for name in p.initial_positions_rad.keys() {
            if !robot.joints.iter().any(|j| &j.name == name) {
                return Err(SimError::Param(format!(
                    "`sim.initial_positions_rad.{name}` names a joint that is not in {}",
                    spec.urdf_source
                )));
            }
        }
        let motor_of = |kind: &str| -> Result<MotorParams, SimError> {
            let mk = p
                .motor_of_joint_kind
                .get(kind)
                .ok_or_else(|| SimError::Param(format!("`sim.motor_of_joint_kind` has no entry for joint kind `{kind}`")))?;
            let m = spec
                .motors
                .get(mk)
                .ok_or_else(|| SimError::Param(format!("motor kind `{mk}` (for `{kind}` joints) is not in the motor table")))?;
            m.validate().map_err(|e| SimError::Param(format!("motor `{mk}`: {e}")))?;
            Ok(*m)
        };
        for kind in p.motor_of_joint_kind.keys() {
            if !LEG_JOINT_KINDS.contains(&kind.as_str()) && kind != TRACK_JOINT_KIND {
                return Err(SimError::Param(format!("`sim.motor_of_joint_kind.{kind}` names a joint kind that Cricket does not have")));
            }
        }

        // Track joints: the belt is a state of its own, not a body. The sprocket turns with
        // the belt, so its inertia about the axis joins the belt's; its mass and the rest of
        // its inertia are lumped into the carrier link (a collision-less link on a fixed
        // joint would only cost the multibody a link).
        let mut track_axis_in_parent = vec![];
        for leg in LEGS {
            let name = format!("{leg}_{TRACK_JOINT_KIND}");
            let ji = robot.joints.iter().position(|j| j.name == name).expect("checked");
            let j = robot.joints[ji].clone();
            let a = j.axis.xyz.0;
            let a = Vector::new(a[0] as Real, a[1] as Real, a[2] as Real).normalize();
            let child = robot.links.iter().position(|l| l.name == j.child.link).expect("checked");
            let sprocket_axial = {
                let l = &robot.links[child];
                let i = &l.inertial.inertia;
                let m = Mat3::from_cols_array(&[
                    i.ixx as Real,
                    i.ixy as Real,
                    i.ixz as Real,
                    i.ixy as Real,
                    i.iyy as Real,
                    i.iyz as Real,
                    i.ixz as Real,
                    i.iyz as Real,
                    i.izz as Real,
                ]);
                let r = Mat3::from_quat(urdf_rotation(&l.inertial.origin.rpy.0));
                (a.dot((r * m * r.transpose()) * a)) as f64
            };
            let lumped = robot.links[child].collision.is_empty() && !robot.joints.iter().any(|k| k.parent.link == j.child.link);
            if lumped {
                let parent = robot.links.iter().position(|l| l.name == j.parent.link).expect("checked");
                let merged = lump_inertial(&robot.links[parent].inertial, &robot.links[child].inertial, &j.origin);
                robot.links[parent].inertial = merged;
                robot.links.remove(child);
                robot.joints.remove(ji);
            } else {
                robot.joints[ji].joint_type = JointType::Fixed;
            }
            track_axis_in_parent.push((urdf_rotation(&j.origin.rpy.0) * a, j.parent.link.clone(), j.child.link.clone(), sprocket_axial));
        }
        let home: HashMap<String, (f64, f64, f64)> = robot
            .joints
            .iter()
            .filter(|j| matches!(j.joint_type, JointType::Revolute))
            .map(|j| {
                let start = p.initial_positions_rad.get(&j.name).copied().unwrap_or(0.5 * (j.limit.lower + j.limit.upper));
                (j.name.clone(), (start, j.limit.lower, j.limit.upper))
            })
            .collect();
        let subtree_links = subtrees(&robot);

        // Friction belongs to the terrain: its colliders carry the coefficient with the
        // Multiply rule, which outranks the robot's Average, and the robot's carry 1.0, so a
        // robot-terrain pair has exactly the terrain's value (params/sim.yaml).
        let options = UrdfLoaderOptions {
            collider_blueprint: ColliderBuilder::default()
                .density(0.0)
                .friction(1.0)
                .friction_combine_rule(CoefficientCombineRule::Average)
                .restitution(0.0),
            rigid_body_blueprint: RigidBodyBuilder::dynamic().can_sleep(false),
            squeeze_empty_fixed_links: true,
            ..Default::default()
        };
        let urdf_robot = UrdfRobot::from_robot(&robot, options, std::path::Path::new("."));
        let link_index: Vec<usize> = urdf_robot.links.iter().map(|l| l.urdf_link_index).collect();
        let joint_index: Vec<usize> = urdf_robot.joints.iter().map(|j| j.urdf_joint_index).collect();

        // The links that carry a track (their colliders are the belt).
        let hull_links: Vec<String> = track_axis_in_parent.iter().map(|t| t.1.clone()).collect();
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut multibodies = MultibodyJointSet::new();
        let mut impulse_joints = ImpulseJointSet::new();
        let (handles, mounts) = insert_legs_as_multibodies(
            urdf_robot,
            &robot,
            p.leg_mount_mass_fraction,
            &hull_links,
            p.track_hull_segments,
            &mut bodies,
            &mut colliders,
            &mut multibodies,
            &mut impulse_joints,
        )?;
        let rb_of_link: HashMap<String, RigidBodyHandle> =
            link_index.iter().zip(&handles.links).map(|(i, h)| (robot.links[*i].name.clone(), h.body)).collect();
        let colliders_of_link: HashMap<String, Vec<ColliderHandle>> = link_index
            .iter()
            .zip(&handles.links)
            .map(|(i, h)| (robot.links[*i].name.clone(), h.colliders.iter().map(|c| c.handle).collect()))
            .collect();
        let root_name = robot
            .links
            .iter()
            .find(|l| !robot.joints.iter().any(|j| j.child.link == l.name))
            .map(|l| l.name.clone())
            .expect("checked: one root");
        let root = *rb_of_link
            .get(&root_name)
            .ok_or_else(|| SimError::Urdf(format!("{}: root link `{root_name}` has no body", spec.urdf_source)))?;
        let robot_bodies: Vec<RigidBodyHandle> = handles.links.iter().map(|l| l.body).chain(mounts.iter().copied()).collect();

        // Joint table.
        let mut joints = vec![];
        for (h, ji) in handles.joints.iter().zip(&joint_index) {
            let uj = &robot.joints[*ji];
            let Some(kind) = LEG_JOINT_KINDS.iter().find(|k| LEGS.iter().any(|l| uj.name == format!("{l}_{k}"))) else {
                continue;
            };
            let handle = h.joint.ok_or_else(|| SimError::Urdf(format!("joint `{}` could not be built", uj.name)))?;
            let motor = motor_of(kind)?;
            let (mb, link_id) = multibodies.get(handle).expect("just inserted");
            let link = mb.link(link_id).expect("link");
            let (_, lower, upper) = home[&uj.name];
            let subtree = subtree_links[&uj.child.link].iter().filter_map(|l| rb_of_link.get(l).copied()).collect();
            joints.push(LegJoint {
                name: uj.name.clone(),
                mb_handle: handle,
                child: h.link2,
                parent: h.link1,
                subtree,
                dof: link.assembly_id(),
                motor,
                armature: motor.gear_ratio * motor.gear_ratio * p.rotor_inertia_kg_m2,
                lower,
                upper,
                target: JointTarget::hold(home[&uj.name].0),
                op: OperatingPoint::default(),
                q: 0.0,
                qd: 0.0,
                clamping: false,
            });
        }
        // Order: by leg, then proximal to distal, as LEGS x LEG_JOINT_KINDS.
        let order = |n: &str| {
            LEGS.iter()
                .enumerate()
                .flat_map(|(i, l)| LEG_JOINT_KINDS.iter().enumerate().map(move |(k, kind)| (i * 10 + k, format!("{l}_{kind}"))))
                .find(|(_, s)| s == n)
                .map(|(i, _)| i)
                .unwrap_or(usize::MAX)
        };
        joints.sort_by_key(|j| order(&j.name));
        let mb_handles = one_handle_per_multibody(&multibodies, joints.iter().map(|j| j.mb_handle));
        if mb_handles.is_empty() {
            return Err(SimError::Urdf("no leg joint was built".into()));
        }

        // Multibody setup: no default joint damping (it would dissipate unaccounted energy),
        // the reflected rotor inertia as armature, joints at their start positions.
        for h in &mb_handles {
            let (mb, _) = multibodies.get_mut(*h).expect("multibody");
            let mb_root = mb.root().rigid_body_handle();
            mb.damping_mut().fill(0.0);
            let n = mb.ndofs();
            let mut disp = vec![0.0 as Real; n];
            for j in &joints {
                if multibody_root(&multibodies, j.mb_handle) != mb_root {
                    continue;
                }
                let (mb, _) = multibodies.get_mut(*h).expect("multibody");
                mb.armature_mut()[j.dof] = j.armature as Real;
                let link = mb.links().find(|l| l.assembly_id() == j.dof && l.joint().ndofs() == 1).expect("dof link");
                let q_now = link.joint().coords()[3] as f64;
                disp[j.dof] = (home[&j.name].0 - q_now) as Real;
            }
            let (mb, _) = multibodies.get_mut(*h).expect("multibody");
            mb.apply_displacements(&disp);
            mb.forward_kinematics(&bodies, true);
            mb.update_rigid_bodies(&mut bodies, false);
        }

        // Tracks.
        let mut tracks = vec![];
        for (i, leg) in LEGS.iter().enumerate() {
            let (axis, parent, child, sprocket) = &track_axis_in_parent[i];
            let sprocket = *sprocket;
            let motor = motor_of(TRACK_JOINT_KIND)?;
            let carrier = *rb_of_link
                .get(parent)
                .ok_or_else(|| SimError::Urdf(format!("link `{parent}` carrying `{leg}_track` has no body (no inertial)")))?;
            let mut cs: Vec<ColliderHandle> = colliders_of_link.get(parent).cloned().unwrap_or_default();
            cs.extend(colliders_of_link.get(child).cloned().unwrap_or_default());
            if cs.is_empty() {
                return Err(SimError::Urdf(format!(
                    "{}: neither `{parent}` nor `{child}` has a collision shape for the {leg} track",
                    spec.urdf_source
                )));
            }
            tracks.push(Track {
                name: format!("{leg}_{TRACK_JOINT_KIND}"),
                carrier,
                axis_local: *axis,
                colliders: cs,
                motor,
                inertia: motor.gear_ratio * motor.gear_ratio * p.rotor_inertia_kg_m2 + sprocket,
                omega: 0.0,
                angle: 0.0,
                omega_target: 0.0,
                clamping: false,
                op: OperatingPoint::default(),
            });
        }

        let mut owners = HashMap::new();
        let mut hooks = BeltHooks::default();
        for (li, lh) in link_index.iter().zip(&handles.links) {
            let lname = &robot.links[*li].name;
            let leg = LEGS.iter().position(|l| lname.starts_with(&format!("{l}_")));
            for c in &lh.colliders {
                let belt = tracks.iter().position(|t| t.colliders.contains(&c.handle));
                owners.insert(c.handle, Owner::Robot { leg: leg.or(belt), belt });
                if let Some(t) = belt {
                    colliders[c.handle].set_active_hooks(ActiveHooks::MODIFY_SOLVER_CONTACTS);
                    let roller = colliders[c.handle].shape().as_cylinder().is_some();
                    let covered_by = (p.drop_covered_roller_contacts && roller)
                        .then(|| BoxSpan::of_track(&colliders, &tracks[t].colliders, p.covered_roller_tolerance_m as Real))
                        .flatten();
                    hooks.belts.insert(c.handle, BeltSurface { track: t, axis_world: Vector::Z, speed: 0.0, covered_by });
                }
            }
        }

        // Spawn: lowest point at the clearance above the floor, front-most point at x = 0.
        let (min, max) = robot_aabb(&bodies, &colliders, &robot_bodies);
        let shift = Vector::new(-max.x, -(min.y + max.y) * 0.5, p.spawn_clearance_m as Real - min.z);
        {
            let rb = &mut bodies[root];
            let mut pose = *rb.position();
            pose.translation += shift;
            rb.set_position(pose, true);
            for m in &mounts {
                bodies[*m].set_position(pose, true);
            }
            for h in &mb_handles {
                let (mb, _) = multibodies.get_mut(*h).expect("multibody");
                mb.forward_kinematics(&bodies, true);
                mb.update_rigid_bodies(&mut bodies, false);
            }
        }
        for h in &robot_bodies {
            let rb = &mut bodies[*h];
            let pose = *rb.position();
            rb.set_position(pose, true);
        }

        // Floor: the plane z = 0, unbounded (a half-space: its contacts with the track
        // shapes are closed forms, where a floor box needs the general convex-convex test).
        let floor = ColliderBuilder::new(SharedShape::halfspace(Vector::Z))
            .friction(p.floor_friction as Real)
            .friction_combine_rule(CoefficientCombineRule::Multiply)
            .restitution(0.0)
            .build();
        owners.insert(colliders.insert(floor), Owner::Floor);
        let step_x = p.step.distance_m;
        let step_height = p.step.height_m;
        if step_height > 0.0 {
            let s = p.step;
            let step = ColliderBuilder::cuboid(0.5 * s.depth_m as Real, 0.5 * s.width_m as Real, 0.5 * s.height_m as Real)
                .translation(Vector::new((step_x + 0.5 * s.depth_m) as Real, 0.0, 0.5 * s.height_m as Real))
                .friction(s.friction as Real)
                .friction_combine_rule(CoefficientCombineRule::Multiply)
                .restitution(0.0)
                .build();
            owners.insert(colliders.insert(step), Owner::Step);
        }

        let mut integration = IntegrationParameters::default();
        integration.dt = p.time_step_s as Real;
        integration.num_solver_iterations = p.solver_substeps;
        integration.contact_clustering = false;
        integration.num_internal_stabilization_iterations = p.solver_stabilization_iterations;
        let gravity = Vector::new(0.0, 0.0, -(p.gravity_m_s2 as Real));
        let watchdog = Watchdog::new(p.watchdog_timeout_s, 0.0);
        let mut w = World {
            params: p,
            gravity,
            integration,
            pipeline: PhysicsPipeline::new(),
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            bodies,
            colliders,
            impulse_joints,
            multibodies,
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            hooks,
            link_bodies: rb_of_link,
            owners,
            robot_bodies,
            root,
            mb_handles,
            joints,
            tracks,
            sprocket_radius: spec.sprocket_radius_m,
            time_s: 0.0,
            steps: 0,
            ledger: EnergyLedger::default(),
            detector: NegotiationDetector::default(),
            watchdog,
            notices: vec![],
            step_x,
            step_height,
            last_contacts: StepContacts::default(),
            belt_force: [0.0; 4],
            before: vec![],
        };
        w.read_joint_state();
        Ok(w)
    }
}

fn urdf_rotation(rpy: &[f64; 3]) -> Rotation {
    // URDF: R = Rz(yaw) Ry(pitch) Rx(roll).
    Rotation::from_rotation_z(rpy[2] as Real) * Rotation::from_rotation_y(rpy[1] as Real) * Rotation::from_rotation_x(rpy[0] as Real)
}

/// The inertial of two rigidly joined links, in the first one's frame: `b` is given in a
/// frame at pose `b_frame` (URDF origin) in the first link's frame (`model::Inertial`'s
/// rules: masses add, inertias move to the common centre by the parallel-axis theorem).
fn lump_inertial(
    a: &rapier3d_urdf::urdf_rs::Inertial,
    b: &rapier3d_urdf::urdf_rs::Inertial,
    b_frame: &rapier3d_urdf::urdf_rs::Pose,
) -> rapier3d_urdf::urdf_rs::Inertial {
    use locomotion::model::Inertial;
    let lumped = Inertial::of_urdf(a).combined(&Inertial::of_urdf(b).transformed(&locomotion::model::robot::pose_of(b_frame)));
    let i = lumped.inertia;
    let mut out = a.clone();
    out.mass.value = lumped.mass;
    out.origin.xyz.0 = [lumped.com.x, lumped.com.y, lumped.com.z];
    out.origin.rpy.0 = [0.0, 0.0, 0.0];
    out.inertia.ixx = i[(0, 0)];
    out.inertia.ixy = i[(0, 1)];
    out.inertia.ixz = i[(0, 2)];
    out.inertia.iyy = i[(1, 1)];
    out.inertia.iyz = i[(1, 2)];
    out.inertia.izz = i[(2, 2)];
    out
}

/// Links below each link (itself included), by URDF link name.
fn subtrees(robot: &Robot) -> HashMap<String, Vec<String>> {
    let mut out: HashMap<String, Vec<String>> = HashMap::new();
    for l in &robot.links {
        let mut v = vec![l.name.clone()];
        let mut i = 0;
        while i < v.len() {
            let here = v[i].clone();
            for j in robot.joints.iter().filter(|j| j.parent.link == here) {
                v.push(j.child.link.clone());
            }
            i += 1;
        }
        out.insert(l.name.clone(), v);
    }
    out
}

/// Insert the robot: bodies and colliders from the URDF loader and the joints as multibody
/// joints. With `mount_fraction` 0 the whole robot is one multibody (as
/// `insert_using_multibody_joints` builds it). With `mount_fraction` > 0 every leg is a
/// multibody of its own, rooted at a *mount* body glued to the root link by a fixed impulse
/// joint.
///
/// Why the split exists: one multibody for the whole robot has 6 + 16 dofs and rapier's multibody cost is
/// dense in the dofs (mass matrix O(links · n²) per step, an O(n²) LU solve per contact
/// row); four legs of 6 + 4 dofs cost about a quarter of that (measured, `cricket sim
/// bench`). Every leg joint stays a reduced-coordinate multibody joint with its armature
/// (the reflected rotor inertia), so the leg torques are still exact generalized forces.
/// The mount takes `mount_fraction` of the root link's mass properties (same centre of
/// mass, the inertia scaled alike) and the root keeps the rest, so root + mounts, glued,
/// are exactly the URDF root link. Robot colliders only collide with the environment (the
/// one multibody had its self-contacts disabled: same contact set).
///
/// How many stabilization passes keep the standstill's holding currents steady depends on
/// the contact set (`params/sim.yaml`, `solver_stabilization_iterations`).
///
/// Returns the handles in the loader's layout (a root joint's `link1` is its mount, if
/// any) and the mount bodies.
#[allow(clippy::too_many_arguments)]
fn insert_legs_as_multibodies(
    urdf_robot: UrdfRobot,
    robot: &Robot,
    mount_fraction: f64,
    hull_links: &[String],
    hull_segments: usize,
    bodies: &mut RigidBodySet,
    colliders: &mut ColliderSet,
    multibodies: &mut MultibodyJointSet,
    impulse_joints: &mut ImpulseJointSet,
) -> Result<(UrdfRobotHandles<Option<MultibodyJointHandle>>, Vec<RigidBodyHandle>), SimError> {
    let robot_groups = InteractionGroups::new(Group::GROUP_1, Group::GROUP_2, InteractionTestMode::And);
    let links: Vec<UrdfLinkHandle> = urdf_robot
        .links
        .into_iter()
        .map(|mut link| {
            if hull_segments > 0 && hull_links.contains(&robot.links[link.urdf_link_index].name) && link.colliders.len() > 1 {
                link.colliders = vec![convex_hull_of(link.colliders, hull_segments)?];
            }
            let body = bodies.insert(link.body);
            let colliders = link
                .colliders
                .into_iter()
                .map(|co| {
                    let mut c = co.collider;
                    c.set_collision_groups(robot_groups);
                    UrdfColliderHandle { handle: colliders.insert_with_parent(c, body, bodies), visual: co.visual }
                })
                .collect();
            Ok(UrdfLinkHandle { body, colliders })
        })
        .collect::<Result<_, SimError>>()?;
    for l in &links {
        bodies[l.body].recompute_mass_properties_from_colliders(colliders);
    }
    let children: Vec<usize> = urdf_robot.joints.iter().map(|j| j.link2).collect();
    let root = (0..links.len()).find(|i| !children.contains(i)).ok_or_else(|| SimError::Urdf("no root link".into()))?;
    let root_h = links[root].body;
    let n_mounts = urdf_robot.joints.iter().filter(|j| j.link1 == root).count();
    let f = mount_fraction as Real;
    if !(f >= 0.0 && f * n_mounts as Real <= 0.5) {
        return Err(SimError::Param(format!(
            "`sim.leg_mount_mass_fraction` = {mount_fraction}: need >= 0 and at most 0.5 / {n_mounts} (the root keeps half)"
        )));
    }
    let root_mp = bodies[root_h].mass_properties().local_mprops;
    let scaled = |s: Real| {
        MassProperties::with_principal_inertia_frame(
            root_mp.local_com,
            root_mp.mass() * s,
            root_mp.principal_inertia() * s,
            root_mp.principal_inertia_local_frame,
        )
    };
    let root_pose = *bodies[root_h].position();
    if f > 0.0 {
        let rb = &mut bodies[root_h];
        rb.set_additional_mass_properties(scaled(1.0 - f * n_mounts as Real), false);
        rb.recompute_mass_properties_from_colliders(colliders);
    }
    let mut mounts = vec![];
    let mut joints = vec![];
    for uj in urdf_robot.joints {
        let link2 = links[uj.link2].body;
        let link1 = if uj.link1 == root && f > 0.0 {
            let mount = bodies.insert(RigidBodyBuilder::dynamic().pose(root_pose).can_sleep(false).additional_mass_properties(scaled(f)));
            impulse_joints.insert(root_h, mount, FixedJointBuilder::new().contacts_enabled(false), false);
            mounts.push(mount);
            mount
        } else {
            links[uj.link1].body
        };
        // `None` (a joint closing a loop): the joint table reports it for a leg joint.
        let joint = multibodies.insert(link1, link2, uj.joint, false);
        if let Some(h) = joint {
            let (mb, _) = multibodies.get_mut(h).expect("just inserted");
            mb.set_self_contacts_enabled(false);
        }
        joints.push(UrdfJointHandle { joint, link1, link2 });
    }
    Ok((UrdfRobotHandles { links, joints }, mounts))
}

/// The root body of the multibody a joint belongs to.
fn multibody_root(multibodies: &MultibodyJointSet, h: MultibodyJointHandle) -> RigidBodyHandle {
    multibodies.get(h).expect("joint").0.root().rigid_body_handle()
}

/// One joint handle per distinct multibody among `handles`, in first-seen order.
fn one_handle_per_multibody(
    multibodies: &MultibodyJointSet,
    handles: impl Iterator<Item = MultibodyJointHandle>,
) -> Vec<MultibodyJointHandle> {
    let mut roots = vec![];
    let mut out = vec![];
    for h in handles {
        let r = multibody_root(multibodies, h);
        if !roots.contains(&r) {
            roots.push(r);
            out.push(h);
        }
    }
    out
}

/// One collider for a track link: the convex hull of its URDF shapes (boxes and cylinders;
/// each cylinder rim as a polygon of `segments` sides), in the link frame, with the first
/// shape's material. For Cricket's track (a box between two end cylinders of the box's
/// height, a stadium) the union is convex, so the hull is the same solid up to the polygon
/// (chord error r (1 − cos(π / segments))). Why: three colliders touching the ground make
/// three contact manifolds, each with its own friction rows in the solver; one convex
/// shape makes one (measured, `cricket sim bench`).
fn convex_hull_of(parts: Vec<rapier3d_urdf::UrdfCollider>, segments: usize) -> Result<rapier3d_urdf::UrdfCollider, SimError> {
    let mut pts = vec![];
    for c in &parts {
        let pose = *c.collider.position();
        let shape = c.collider.shape();
        if let Some(b) = shape.as_cuboid() {
            let h = b.half_extents;
            for k in 0..8 {
                let s = |bit: usize| if k & bit == 0 { -1.0 } else { 1.0 };
                pts.push(pose.transform_point(Vector::new(s(1) * h.x, s(2) * h.y, s(4) * h.z)));
            }
        } else if let Some(cy) = shape.as_cylinder() {
            for k in 0..segments {
                let a = std::f64::consts::TAU * k as f64 / segments as f64;
                let (x, z) = ((cy.radius as f64 * a.cos()) as Real, (cy.radius as f64 * a.sin()) as Real);
                for y in [-cy.half_height, cy.half_height] {
                    pts.push(pose.transform_point(Vector::new(x, y, z)));
                }
            }
        } else {
            return Err(SimError::Urdf("a track link's collision shapes must be boxes and cylinders".into()));
        }
    }
    let shape = SharedShape::convex_hull(&pts).ok_or_else(|| SimError::Urdf("a track's collision shapes have no convex hull".into()))?;
    let mut out = parts.into_iter().next().expect("at least two parts");
    out.collider.set_shape(shape);
    out.collider.set_position(Pose::IDENTITY);
    Ok(out)
}
