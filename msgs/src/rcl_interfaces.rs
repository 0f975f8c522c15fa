//! rcl_interfaces: Log, the type of /rosout (so a recorder has its schema).
use crate::builtin_interfaces::Time;
use crate::ros_message;

ros_message! {
    pub struct Log = ("rcl_interfaces/msg/Log", "../std/rcl_interfaces/msg/Log.msg") {
        pub stamp: Time,
        pub level: u8,
        pub name: String,
        pub msg: String,
        pub file: String,
        pub function: String,
        pub line: u32,
    }
    consts {
        DEBUG: u8 = 10,
        INFO: u8 = 20,
        WARN: u8 = 30,
        ERROR: u8 = 40,
        FATAL: u8 = 50,
    }
}
