//! The structs serialize to the CDR byte layout the ROS IDL prescribes, checked against
//! byte counts worked out by hand from the CDR rules (4-byte length prefixes, strings with
//! a NUL, fixed arrays without a prefix, natural alignment relative to the payload start).
use byteorder::LittleEndian;
use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::geometry_msgs::*;
use cricket_msgs::nav_msgs::Odometry;
use cricket_msgs::std_msgs::Header;
use cricket_msgs::*;

fn round_trip<T: RosMessage + PartialEq>(m: &T) -> Vec<u8> {
    let bytes = cdr_encoding::to_vec::<T, LittleEndian>(m).unwrap();
    let (back, used): (T, usize) = cdr_encoding::from_bytes::<T, LittleEndian>(&bytes).unwrap();
    assert_eq!(&back, m);
    assert_eq!(used, bytes.len());
    bytes
}

#[test]
fn odometry_has_the_ros_layout() {
    let mut o =
        Odometry { header: Header::new(Time { sec: 7, nanosec: 9 }, "odom"), child_frame_id: "base_link".into(), ..Default::default() };
    o.pose.pose.orientation = Quaternion::identity();
    o.pose.covariance.0[35] = 2.5;
    let b = round_trip(&o);
    // header: sec 4 + nanosec 4 + len 4 + "odom\0" 5 = 17; child: pad to 20, len 4 + 10 = 34;
    // pad to 40: pose 7 doubles 56 + covariance 36 doubles 288 = 384; twist 6 + 36 doubles
    // = 336 -> 720 bytes.
    assert_eq!(b.len(), 720);
    assert_eq!(&b[0..4], &7i32.to_le_bytes());
    // The last pose covariance element sits right before the twist.
    let at = 40 + 56 + 35 * 8;
    assert_eq!(&b[at..at + 8], &2.5f64.to_le_bytes());
}

#[test]
fn motor_states_arrays_are_length_prefixed() {
    let m = cricket::MotorStates {
        header: Header::new(Time { sec: 1, nanosec: 2 }, ""),
        name: vec!["a".into(), "bc".into()],
        voltage: vec![1.0, 2.0],
        current: vec![3.0, 4.0],
        torque: vec![5.0, 6.0],
        speed: vec![7.0, 8.0],
        events_published: 9,
    };
    let b = round_trip(&m);
    // header 8 + len 4 + "\0" 1 = 13; names: pad 16, count 4, "a\0" (4+2) -> 26, pad 28,
    // "bc\0" (4+3) -> 35; voltage: pad 36, count 4 -> 40, 2 doubles -> 56; three more arrays
    // of count 4 + pad 4 + 16 = 24 each -> 128; the event count 4 -> 132.
    assert_eq!(b.len(), 132);
    assert_eq!(&b[128..132], &9u32.to_le_bytes());
}
