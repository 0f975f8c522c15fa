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
}

/// The physics hook: sets `tangent_velocity` on every solver contact of a belt collider.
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
        let Some(rigid) = context.rigid_mut() else { return };
        // The manifold normal points from collider 1 to collider 2.
        let n_out = *rigid.normal * sign;
        // The solver drives (v1 − v2)·t to −tangent_velocity·t: for the belt on collider 1
        // "belt surface v1 + u equals v2" means tangent_velocity = u; on collider 2, −u.
        let u = BeltHooks::surface_velocity(&belt, n_out) * sign;
        for c in rigid.solver_contacts.iter_mut() {
            c.tangent_velocity = u;
        }
    }
}
