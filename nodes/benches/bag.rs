//! Throughput of the bag storage layer: writing and reading 1 kHz-style JointState
//! streams (12 joints, ~480 bytes of CDR each) with the chunking and compression of
//! `params/bag.yaml`. Criterion reports messages/s (and bytes/s in the second group).
use std::hint::black_box;

use cricket_msgs::RosMessage;
use cricket_msgs::builtin_interfaces::Time;
use cricket_msgs::sensor_msgs::JointState;
use cricket_msgs::std_msgs::Header;
use cricket_nodes::bag::{BagQos, BagReader, BagWriter, TopicSpec, WriterOptions};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ros2_client::dds::rustdds::CDRSerializerAdapter;
use ros2_client::dds::rustdds::no_key::SerializerAdapter;

const N: u64 = 10_000;

fn messages() -> Vec<Vec<u8>> {
    (0..N)
        .map(|i| {
            let m = JointState {
                header: Header::new(Time { sec: (i / 1000) as i32, nanosec: ((i % 1000) * 1_000_000) as u32 }, "base_link"),
                name: (0..12).map(|k| format!("leg{}_joint{}", k / 3, k % 3)).collect(),
                position: (0..12).map(|k| (i as f64 * 1e-3 + k as f64).sin()).collect(),
                velocity: (0..12).map(|k| (i as f64 * 1e-3 + k as f64).cos()).collect(),
                effort: (0..12).map(|k| 0.1 * k as f64 + i as f64 * 1e-6).collect(),
            };
            let mut v = vec![0, 1, 0, 0];
            v.extend_from_slice(&CDRSerializerAdapter::<JointState>::to_bytes(&m).unwrap());
            v
        })
        .collect()
}

fn spec() -> TopicSpec {
    TopicSpec {
        name: "/joint_states".into(),
        type_name: JointState::TYPE_NAME.into(),
        schema_text: JointState::full_definition(),
        qos: vec![BagQos::reliable(1000)],
        type_hash: String::new(),
    }
}

fn dir(tag: &str, i: u64) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("cricket_bag_bench_{tag}_{}_{i}", std::process::id()))
}

fn write_bag(path: &std::path::Path, opts: &WriterOptions, msgs: &[Vec<u8>]) {
    let mut w = BagWriter::create(path, opts).unwrap();
    let t = w.add_topic(&spec()).unwrap();
    for (i, m) in msgs.iter().enumerate() {
        let ns = 1_765_000_000_000_000_000 + i as u64 * 1_000_000;
        w.write(t, ns, ns, m).unwrap();
    }
    w.finish().unwrap();
}

fn bench(c: &mut Criterion) {
    let msgs = messages();
    let bytes: u64 = msgs.iter().map(|m| m.len() as u64).sum();
    let defaults = WriterOptions::load_default().unwrap();
    let mut run = 0u64;
    for (label, opts) in
        [("zstd (params/bag.yaml)", defaults.clone()), ("uncompressed", WriterOptions { compression: "none".into(), ..defaults.clone() })]
    {
        let mut g = c.benchmark_group(format!("bag write 10k JointState, {label}"));
        g.throughput(Throughput::Elements(N));
        g.sample_size(10);
        g.bench_function("messages", |b| {
            b.iter(|| {
                run += 1;
                let d = dir("w", run);
                write_bag(&d, &opts, black_box(&msgs));
                std::fs::remove_dir_all(&d).unwrap();
            })
        });
        g.throughput(Throughput::Bytes(bytes));
        g.bench_function("bytes", |b| {
            b.iter(|| {
                run += 1;
                let d = dir("w", run);
                write_bag(&d, &opts, black_box(&msgs));
                std::fs::remove_dir_all(&d).unwrap();
            })
        });
        g.finish();
    }
    let d = dir("r", 0);
    let _ = std::fs::remove_dir_all(&d);
    write_bag(&d, &defaults, &msgs);
    let mut g = c.benchmark_group("bag read 10k JointState, zstd");
    g.throughput(Throughput::Elements(N));
    g.sample_size(10);
    g.bench_function("messages", |b| {
        b.iter(|| {
            let bag = BagReader::open(&d).unwrap();
            let n = bag.messages().map(|m| m.data.len()).sum::<usize>();
            black_box(n)
        })
    });
    g.finish();
    std::fs::remove_dir_all(&d).unwrap();
}

criterion_group!(benches, bench);
criterion_main!(benches);
