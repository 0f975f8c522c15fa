//! Generic (type-agnostic) DDS readers and writers for `cricket bag`: messages pass as raw
//! CDR bytes, never decoded, so the recorder and player handle any ROS 2 type.
//!
//! RustDDS hands a [`no_key::DeserializerAdapter`] the payload without its 4-byte
//! encapsulation header, plus the representation id; the adapter here puts the header back,
//! so a [`RawCdr`] is exactly what rosbag2 stores (`cdr` message encoding). The serializer
//! adapter does the reverse for the player.
use std::time::{SystemTime, UNIX_EPOCH};

use ros2_client::dds::rustdds::{
    self, Duration, QosPolicies, QosPolicyBuilder, RepresentationIdentifier, Timestamp,
    bytes::Bytes,
    no_key::{self, Decode},
    policy,
};

use crate::bag::BagQos;
use crate::bag::qos::{Durability, History, Liveliness, QosTime, Reliability};

/// A serialized message: 4-byte encapsulation header (representation id, options) + payload.
#[derive(Debug, Clone, PartialEq)]
pub struct RawCdr(pub Vec<u8>);

/// Error of the raw adapters (only a message without encapsulation header can fail).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct RawError(String);

/// Adapter that reads and writes [`RawCdr`].
pub struct RawAdapter;

const ENCODINGS: [RepresentationIdentifier; 2] = [RepresentationIdentifier::CDR_LE, RepresentationIdentifier::CDR_BE];

impl no_key::DeserializerAdapter<RawCdr> for RawAdapter {
    type Error = RawError;
    type Decoded = RawCdr;
    fn supported_encodings() -> &'static [RepresentationIdentifier] {
        &ENCODINGS
    }
    fn transform_decoded(decoded: RawCdr) -> RawCdr {
        decoded
    }
}

/// The decoder: prepends the encapsulation header to the payload.
#[derive(Clone, Copy)]
pub struct RawDecoder;

impl<'de> Decode<'de, RawCdr> for RawDecoder {
    type Error = RawError;
    fn decode_bytes(self, input: &'de [u8], encoding: RepresentationIdentifier) -> Result<RawCdr, RawError> {
        let mut v = Vec::with_capacity(input.len() + 4);
        v.extend_from_slice(&encoding.to_bytes());
        v.extend_from_slice(&[0, 0]);
        v.extend_from_slice(input);
        Ok(RawCdr(v))
    }
}

impl no_key::DefaultDecoder<RawCdr> for RawAdapter {
    type Decoder = RawDecoder;
    const DECODER: RawDecoder = RawDecoder;
}

impl no_key::SerializerAdapter<RawCdr> for RawAdapter {
    type Error = RawError;
    fn output_encoding() -> RepresentationIdentifier {
        RepresentationIdentifier::CDR_LE
    }
    fn to_bytes(value: &RawCdr) -> Result<Bytes, RawError> {
        match value.0.get(..2) {
            Some([0x00, 0x01]) => Ok(Bytes::copy_from_slice(&value.0[4..])),
            Some(h) => Err(RawError(format!("encapsulation {h:02x?} is not little-endian CDR"))),
            None => Err(RawError("message shorter than its encapsulation header".into())),
        }
    }
}

/// Whether bytes can be played through [`RawAdapter`] (little-endian CDR with header).
pub fn playable(cdr: &[u8]) -> bool {
    cdr.len() >= 4 && cdr[..2] == [0x00, 0x01]
}

/// `pkg/msg/Type` -> DDS type name `pkg::msg::dds_::Type_`.
pub fn dds_type_name(ros_type: &str) -> Option<String> {
    let mut parts = ros_type.split('/');
    match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some(p), Some(kind), Some(t), None) if !p.is_empty() && !t.is_empty() => Some(format!("{p}::{kind}::dds_::{t}_")),
        (Some(p), Some(t), None, None) if !p.is_empty() && !t.is_empty() => Some(format!("{p}::msg::dds_::{t}_")),
        _ => None,
    }
}

/// DDS type name `pkg::msg::dds_::Type_` -> `pkg/msg/Type`.
pub fn ros_type_name(dds_type: &str) -> Option<String> {
    let parts: Vec<&str> = dds_type.split("::").collect();
    match parts.as_slice() {
        [p, kind, "dds_", t] if t.ends_with('_') && t.len() > 1 => Some(format!("{p}/{kind}/{}", &t[..t.len() - 1])),
        _ => None,
    }
}

/// DDS topic `rt/a/b` -> ROS topic `/a/b` (None for services, actions, non-ROS topics).
pub fn ros_topic_name(dds_topic: &str) -> Option<String> {
    dds_topic.strip_prefix("rt/").map(|t| format!("/{t}"))
}

/// ROS topic `/a/b` -> DDS topic `rt/a/b`.
pub fn dds_topic_name(ros_topic: &str) -> String {
    format!("rt/{}", ros_topic.trim_start_matches('/'))
}

fn to_qos_time(d: Duration) -> QosTime {
    if d == Duration::INFINITE {
        return QosTime::INFINITE;
    }
    let ns = d.to_nanoseconds();
    QosTime { sec: ns.div_euclid(1_000_000_000), nsec: ns.rem_euclid(1_000_000_000) as u32 }
}

fn from_qos_time(t: QosTime) -> Duration {
    if t.is_infinite() {
        Duration::INFINITE
    } else {
        Duration::from_nanos(t.sec.saturating_mul(1_000_000_000).saturating_add(t.nsec as i64))
    }
}

/// The QoS a discovered publisher offers, in bag form. DDS discovery does not carry the
/// history policy, so, as `ros2 bag record` does for discovered publishers, history is
/// `unknown` with depth 0.
pub fn offered_qos(p: &rustdds::discovery::PublicationBuiltinTopicData) -> BagQos {
    let mut q = BagQos::reliable(0);
    q.history = History::Unknown;
    // DDS defaults when a policy is absent from discovery: reliable for writers, volatile,
    // infinite deadline/lifespan, automatic liveliness.
    q.reliability = match p.reliability {
        Some(policy::Reliability::BestEffort) => Reliability::BestEffort,
        _ => Reliability::Reliable,
    };
    q.durability = match p.durability {
        Some(policy::Durability::TransientLocal) | Some(policy::Durability::Transient) | Some(policy::Durability::Persistent) => {
            Durability::TransientLocal
        }
        _ => Durability::Volatile,
    };
    if let Some(policy::Deadline(d)) = p.deadline {
        q.deadline = to_qos_time(d);
    }
    if let Some(l) = p.lifespan {
        q.lifespan = to_qos_time(l.duration);
    }
    if let Some(l) = p.liveliness {
        let (kind, lease) = match l {
            policy::Liveliness::Automatic { lease_duration } => (Liveliness::Automatic, lease_duration),
            policy::Liveliness::ManualByParticipant { lease_duration } => (Liveliness::ManualByNode, lease_duration),
            policy::Liveliness::ManualByTopic { lease_duration } => (Liveliness::ManualByTopic, lease_duration),
        };
        q.liveliness = kind;
        q.liveliness_lease_duration = to_qos_time(lease);
    }
    q
}

/// QoS for a subscription that matches every one of `offered` (rosbag2's adaptation: reliable
/// only if all publishers are, transient-local only if all are), keeping `depth` samples.
pub fn subscription_qos(offered: &[BagQos], depth: i32) -> QosPolicies {
    let reliable = !offered.is_empty() && offered.iter().all(|q| q.reliability == Reliability::Reliable);
    let transient = !offered.is_empty() && offered.iter().all(|q| q.durability == Durability::TransientLocal);
    let b = QosPolicyBuilder::new().history(policy::History::KeepLast { depth });
    let b = if reliable { b.reliable(Duration::from_millis(100)) } else { b.best_effort() };
    b.durability(if transient { policy::Durability::TransientLocal } else { policy::Durability::Volatile }).build()
}

/// QoS for a publisher that offers what the bag recorded (first profile), keeping `depth`.
pub fn publisher_qos(recorded: &[BagQos], depth: i32) -> QosPolicies {
    let q = recorded.first().cloned().unwrap_or_else(|| BagQos::reliable(0));
    let b = QosPolicyBuilder::new().history(policy::History::KeepLast { depth });
    let b = if q.reliability == Reliability::BestEffort { b.best_effort() } else { b.reliable(Duration::from_millis(100)) };
    let b = b.durability(if q.durability == Durability::TransientLocal {
        policy::Durability::TransientLocal
    } else {
        policy::Durability::Volatile
    });
    let b = if q.deadline.is_infinite() { b } else { b.deadline(policy::Deadline(from_qos_time(q.deadline))) };
    let b = if q.lifespan.is_infinite() { b } else { b.lifespan(policy::Lifespan { duration: from_qos_time(q.lifespan) }) };
    b.build()
}

/// The time in a serialized rosgraph_msgs/Clock (or builtin_interfaces/Time), ns; None if
/// the bytes are too short or the time is negative.
pub fn clock_ns(cdr: &[u8]) -> Option<u64> {
    let f: [u8; 4] = cdr.get(4..8)?.try_into().ok()?;
    let g: [u8; 4] = cdr.get(8..12)?.try_into().ok()?;
    let (sec, nsec) = match cdr.get(..2)? {
        [0x00, 0x01] => (i32::from_le_bytes(f), u32::from_le_bytes(g)),
        [0x00, 0x00] => (i32::from_be_bytes(f), u32::from_be_bytes(g)),
        _ => return None,
    };
    u64::try_from(sec).ok().map(|s| s * 1_000_000_000 + u64::from(nsec))
}

/// The RIHS01 type hash a Jazzy publisher announces in its discovery USER_DATA
/// (`typehash=RIHS01_<64 hex>;`), if any. ros2-client publishers announce none.
pub fn type_hash_from_user_data(user_data: &[u8]) -> Option<String> {
    let text = std::str::from_utf8(user_data).ok()?;
    let start = text.find("typehash=")? + "typehash=".len();
    let hash = text[start..].split(';').next()?.trim_end_matches('\0');
    let hex = hash.strip_prefix("RIHS01_")?;
    (hex.len() == 64 && hex.chars().all(|c| c.is_ascii_hexdigit())).then(|| hash.to_string())
}

/// System time now, ns since the epoch.
pub fn now_ns() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_nanos() as u64).unwrap_or(0)
}

/// An RTPS timestamp (32.32 fixed point seconds) in ns since the epoch.
pub fn timestamp_ns(t: Timestamp) -> u64 {
    let ticks = t.to_ticks();
    (ticks >> 32) * 1_000_000_000 + (((ticks & 0xFFFF_FFFF) * 1_000_000_000) >> 32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ros2_client::dds::rustdds::no_key::SerializerAdapter;

    #[test]
    fn names_convert_both_ways() {
        assert_eq!(dds_type_name("sensor_msgs/msg/JointState").unwrap(), "sensor_msgs::msg::dds_::JointState_");
        assert_eq!(ros_type_name("sensor_msgs::msg::dds_::JointState_").unwrap(), "sensor_msgs/msg/JointState");
        assert_eq!(ros_type_name("DCPSParticipant"), None);
        assert_eq!(ros_topic_name("rt/cricket/mode").unwrap(), "/cricket/mode");
        assert_eq!(ros_topic_name("rq/x/get_parametersRequest"), None);
        assert_eq!(dds_topic_name("/a/b"), "rt/a/b");
    }

    #[test]
    fn raw_bytes_survive_decode_and_encode() {
        let payload = [1u8, 2, 3, 4, 5, 6, 7, 8];
        let raw = RawDecoder.decode_bytes(&payload, RepresentationIdentifier::CDR_LE).unwrap();
        assert_eq!(&raw.0[..4], &[0, 1, 0, 0]);
        assert_eq!(RawAdapter::to_bytes(&raw).unwrap().as_ref(), &payload);
        let be = RawDecoder.decode_bytes(&payload, RepresentationIdentifier::CDR_BE).unwrap();
        assert!(!playable(&be.0) && RawAdapter::to_bytes(&be).is_err());
        assert!(RawAdapter::to_bytes(&RawCdr(vec![0])).is_err());
    }

    #[test]
    fn type_hash_is_taken_from_jazzy_user_data_only_when_well_formed() {
        let h = format!("RIHS01_{}", "ab12".repeat(16));
        assert_eq!(type_hash_from_user_data(format!("typehash={h};").as_bytes()), Some(h.clone()));
        assert_eq!(type_hash_from_user_data(format!("x=1;typehash={h};\0").as_bytes()), Some(h));
        assert_eq!(type_hash_from_user_data(b"typehash=RIHS01_12;"), None);
        assert_eq!(type_hash_from_user_data(b""), None);
        assert_eq!(type_hash_from_user_data(&[0xff, 0xfe]), None);
    }

    #[test]
    fn clock_messages_decode_in_both_byte_orders() {
        let mut le = vec![0, 1, 0, 0];
        le.extend_from_slice(&12i32.to_le_bytes());
        le.extend_from_slice(&345u32.to_le_bytes());
        assert_eq!(clock_ns(&le), Some(12_000_000_345));
        let mut be = vec![0, 0, 0, 0];
        be.extend_from_slice(&12i32.to_be_bytes());
        be.extend_from_slice(&345u32.to_be_bytes());
        assert_eq!(clock_ns(&be), Some(12_000_000_345));
        assert_eq!(clock_ns(&le[..10]), None);
        let mut neg = vec![0, 1, 0, 0];
        neg.extend_from_slice(&(-1i32).to_le_bytes());
        neg.extend_from_slice(&0u32.to_le_bytes());
        assert_eq!(clock_ns(&neg), None);
    }

    #[test]
    fn rtps_timestamps_convert_to_nanoseconds() {
        // 1.5 s is 1 << 32 | 1 << 31 in 32.32 fixed point.
        assert_eq!(timestamp_ns(Timestamp::from_ticks((1 << 32) | (1 << 31))), 1_500_000_000);
        let now = now_ns();
        let ts = timestamp_ns(Timestamp::now());
        assert!(ts.abs_diff(now) < 1_000_000_000);
    }
}
