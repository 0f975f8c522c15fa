//! Joint trajectories of the walking gaits.
//! - [`quintic`]: fifth-order polynomials between two joint states, eq. 5.41-5.52.
pub mod quintic;

pub use quintic::{JointState, Quintic, TrajectoryError};
