//! cricket_msgs: the messages of our own interface package (`msgs/msg/*.msg`). The `.msg`
//! files document every field; the structs here are their wire form.
use crate::builtin_interfaces::Time;
use crate::ros_message;
use crate::std_msgs::Header;

ros_message! {
    /// Per-motor voltage [V], current [A], joint torque [N m] and speed [rad/s], parallel to
    /// `name`; and how many negotiation events precede the sample (the lockstep's order).
    pub struct MotorStates = ("cricket_msgs/msg/MotorStates", "../msg/MotorStates.msg") {
        pub header: Header,
        pub name: Vec<String>,
        pub voltage: Vec<f64>,
        pub current: Vec<f64>,
        pub torque: Vec<f64>,
        pub speed: Vec<f64>,
        pub events_published: u32,
    }
    consts {}
}

ros_message! {
    /// The energy windows E_Rw and E_Rr of thesis 9.1-9.2 [J].
    pub struct EnergyState = ("cricket_msgs/msg/EnergyState", "../msg/EnergyState.msg") {
        pub header: Header,
        pub trigger: u8,
        pub negotiation: u32,
        pub whole_window_open: bool,
        pub whole_window_start: Time,
        pub whole_energy_j: f64,
        pub rear_window_open: bool,
        pub rear_window_start: Time,
        pub rear_energy_j: f64,
        pub total_energy_j: f64,
        pub power_w: f64,
        pub motor_names: Vec<String>,
        pub motor_energy_j: Vec<f64>,
        pub last_sample: Time,
        pub dropped_messages: u32,
    }
    consts {
        TRIGGER_PERIODIC: u8 = 0,
        TRIGGER_EVENT: u8 = 1,
    }
}

ros_message! {
    /// A step-negotiation milestone.
    pub struct NegotiationEvent = ("cricket_msgs/msg/NegotiationEvent", "../msg/NegotiationEvent.msg") {
        pub header: Header,
        pub event: u8,
        pub detail: String,
    }
    consts {
        FRONT_REACHED: u8 = 1,
        REAR_REACHED: u8 = 2,
        FINISHED: u8 = 3,
        RESET: u8 = 4,
    }
}

ros_message! {
    /// The transition node's mode, with the reason and numbers behind the last switch.
    pub struct LocomotionMode = ("cricket_msgs/msg/LocomotionMode", "../msg/LocomotionMode.msg") {
        pub header: Header,
        pub mode: u8,
        pub gait: u8,
        pub trigger: u8,
        pub stop_kind: u8,
        pub reason: String,
        pub e_rw_j: f64,
        pub e_rr_j: f64,
        pub t_wb_j: f64,
        pub t_rb_j: f64,
        pub step_height_m: f64,
    }
    consts {
        ROLLING: u8 = 0,
        PREPARING: u8 = 1,
        WALKING: u8 = 2,
        STOPPED: u8 = 3,
        GAIT_NONE: u8 = 0,
        GAIT_WHOLE_BODY: u8 = 1,
        GAIT_REAR_BODY: u8 = 2,
        TRIGGER_NONE: u8 = 0,
        TRIGGER_WHOLE_BODY: u8 = 1,
        TRIGGER_REAR_BODY: u8 = 2,
        STOP_NONE: u8 = 0,
        STOP_CANNOT_NEGOTIATE: u8 = 1,
        STOP_GAIT_FAILED: u8 = 2,
        STOP_STALLED: u8 = 3,
        STOP_TIMEOUT: u8 = 4,
        STOP_EXTERNAL: u8 = 5,
    }
}

ros_message! {
    /// Progress and stability margin [m] of the running gait.
    pub struct GaitStatus = ("cricket_msgs/msg/GaitStatus", "../msg/GaitStatus.msg") {
        pub header: Header,
        pub gait: u8,
        pub state: u8,
        pub phase: String,
        pub r#move: String,
        pub progress: f64,
        pub stability_margin_m: f64,
        pub min_stability_margin_m: f64,
        pub message: String,
    }
    consts {
        STATE_IDLE: u8 = 0,
        STATE_RUNNING: u8 = 1,
        STATE_DONE: u8 = 2,
        STATE_FAILED: u8 = 3,
    }
}

ros_message! {
    /// Start or abort one gait cycle for a step of `step_height_m` at `step_distance_m` [m].
    pub struct GaitCommand = ("cricket_msgs/msg/GaitCommand", "../msg/GaitCommand.msg") {
        pub header: Header,
        pub command: u8,
        pub gait: u8,
        pub step_height_m: f64,
        pub step_distance_m: f64,
    }
    consts {
        START: u8 = 0,
        ABORT: u8 = 1,
    }
}

ros_message! {
    /// The step ahead: height, riser position, depth and width [m].
    pub struct StepDescription = ("cricket_msgs/msg/StepDescription", "../msg/StepDescription.msg") {
        pub header: Header,
        pub height_m: f64,
        pub riser_x_m: f64,
        pub depth_m: f64,
        pub width_m: f64,
    }
    consts {}
}
