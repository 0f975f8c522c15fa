//! Wire types (serde structs in ROS IDL field order) of every message Cricket publishes.
