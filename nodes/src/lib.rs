//! Cricket's ROS 2 side: the `cricket` command's subcommands ([`cli`]).
pub mod bag;
pub mod cli;
pub mod plot;
pub mod ros;
pub mod sim;
