//! The science of Cricket's autonomous locomotion mode transition, with no ROS in it.
//!
//! Method and equation numbers are those of the thesis (`shared/reference/thesis.txt`,
//! J. Wang, "Autonomous Locomotion Mode Transition of Ground Hybrid Robots"). Units are SI
//! throughout; every doc comment names the dimension of what it takes.
//!
//! Layout, one algorithm per file:
//! - [`params`]: ROS 2 parameter files, read without ROS.
//! - [`motor`]: DC motor, driver limits and drawn energy (eq. 4.3-4.7, 6.1-6.3).
//! - [`model`]: the immutable robot model built once from the URDF, and serial chains.
//! - [`negotiation`]: the one vocabulary of a negotiation (gaits, milestones) every part uses.
//! - [`lockstep`]: the lockstep protocol of the node graph, told once, and the transition
//!   node's input scheduler.
pub mod chains;
pub mod decision;
pub mod dynamics;
pub mod energy_map;
pub mod energy_monitor;
pub mod gait;
pub mod kinematics;
pub mod lockstep;
pub mod model;
pub mod motor;
pub mod negotiation;
pub mod ode;
pub mod parallel;
pub mod params;
pub mod rolling;
pub mod stability;
pub mod sweep;
pub mod thresholds;
pub mod trajectory;
pub mod transition;
pub mod walking;
