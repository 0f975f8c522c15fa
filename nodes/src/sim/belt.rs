//! The track as a conveyor belt (the choice and why: see the module docs of `sim`).
//!
//! Each track is one or more colliders on the leg's distal links whose contacts get a
//! surface velocity: the belt, running around the sprocket axis `a` (the URDF axis of the
//! `<leg>_track` joint) at sprocket speed ω and radius R, moves at v = ω R along a × n at a
//! contact whose outward normal (out of the track) is n — backwards on the bottom run,
//! down on the front face, forwards on top. The solver then enforces "belt surface sticks
//! to the ground" within the friction cone, so the track can push on a step edge with its
//! front face as well as roll on its bottom run.
//!
//! The belt's speed is a state of its own (sprocket + reflected rotor inertia J_b):
//!   J_b ω⁺ = J_b ω + τ_motor dt + R Σ_c (P_c · ê_c)
//! where P_c is the contact impulse the ground gave the track at contact c and ê_c = a × n_c
//! the belt direction there (the ground resisting the belt slows it). The motor torque of
//! the step is the operating point computed at ω, so τ ω dt is exactly the motor's
//! mechanical work on the belt.

use std::collections::HashMap;

use rapier3d::prelude::*;

/// Per-track data the contact hook needs for one physics step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeltSurface {
    /// Track index (into the sim's per-leg arrays).
    pub track: usize,
    /// Sprocket axis a in world coordinates (unit).
    pub axis_world: Vector,
    /// Belt surface speed v = ω R [m/s].
    pub speed: Real,
    /// For an end roller whose duplicate contacts are dropped: the belt box beside it.
    pub covered_by: Option<BoxSpan>,
}

/// The stretch of an end roller's surface that the belt box also covers.
///
/// A track is a box between two end cylinders of the box's height (the URDF's stadium).
/// Where a roller's contact point lies within the box's span along the track — its top or
/// bottom tangent line, or its end cap beside the box — the box's face passes through the
/// same point, and the box's own manifold with the same terrain carries that contact. Two
/// constraints on one point only split the load and double the solver rows, so the hook
/// drops the roller's. Beyond the span (a tilted track's roller below the box corner, a
/// roller on a step edge) the roller's contacts stay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxSpan {
    /// The belt box collider of the same track.
    pub belt_box: ColliderHandle,
    /// The box's long axis in its own frame (0 = x, 1 = y, 2 = z).
    pub axis: usize,
    /// Half the box's length along that axis plus the tolerance (`sim.covered_roller_tolerance_m`) [m].
    pub reach: Real,
}

impl BoxSpan {
    /// The span of the belt box among a track's colliders (its one cuboid; None if it has
    /// none), its long axis the box's largest half extent, `tolerance` [m] beyond each end.
    pub fn of_track(colliders: &ColliderSet, track: &[ColliderHandle], tolerance: Real) -> Option<BoxSpan> {
        track.iter().find_map(|o| {
            let he = colliders[*o].shape().as_cuboid()?.half_extents;
            let axis = if he.x >= he.y && he.x >= he.z {
                0
            } else if he.y >= he.z {
                1
            } else {
                2
            };
            Some(BoxSpan { belt_box: *o, axis, reach: he[axis] + tolerance })
        })
    }
}

/// The physics hook: sets `tangent_velocity` on every solver contact of a belt collider,
/// and drops an end roller's contacts that the belt box covers ([`BoxSpan`]).
#[derive(Debug, Default)]
pub struct BeltHooks {
    pub belts: HashMap<ColliderHandle, BeltSurface>,
}

impl BeltHooks {
    /// Surface velocity of the belt at a contact with outward normal `n_out`, relative
    /// to the link carrying it [m/s].
    pub fn surface_velocity(b: &BeltSurface, n_out: Vector) -> Vector {
        b.axis_world.cross(n_out) * b.speed
    }
}

impl PhysicsHooks for BeltHooks {
    fn modify_solver_contacts(&self, context: &mut ContactModificationContext) {
        let (c1, c2) = (context.collider1, context.collider2);
        let (belt, sign) = match (self.belts.get(&c1), self.belts.get(&c2)) {
            (Some(b), _) => (*b, 1.0),
            (None, Some(b)) => (*b, -1.0),
            (None, None) => return,
        };
        let box_pose = belt.covered_by.map(|s| *context.colliders[s.belt_box].position());
        let Some(rigid) = context.rigid_mut() else { return };
        // The manifold normal points from collider 1 to collider 2.
        let n_out = *rigid.normal * sign;
        // The solver drives (v1 − v2)·t to −tangent_velocity·t: for the belt on collider 1
        // "belt surface v1 + u equals v2" means tangent_velocity = u; on collider 2, −u.
        let u = BeltHooks::surface_velocity(&belt, n_out) * sign;
        for c in rigid.solver_contacts.iter_mut() {
            c.tangent_velocity = u;
        }
        if let (Some(span), Some(pose)) = (belt.covered_by, box_pose) {
            // Inside the hook the anchors are world points; the belt's own side is taken.
            rigid.solver_contacts.retain(|c| {
                let p = if sign > 0.0 { c.anchor1 } else { c.anchor2 };
                pose.inverse_transform_point(p)[span.axis].abs() > span.reach
            });
        }
    }
}
