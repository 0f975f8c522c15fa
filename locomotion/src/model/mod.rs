//! The robot model: built once from the URDF, immutable afterwards.
pub mod chain;
pub use chain::{ChainLink, JointKind, SerialChain};
