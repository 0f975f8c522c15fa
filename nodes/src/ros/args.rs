//! The `--ros-args` part of a node's command line, as the ROS 2 design document defines it:
//! `-r from:=to` (also `node:from:=to`, `__node:=name`, `__ns:=/ns`), `-p name:=value`
//! (also `node:name:=value`), `--params-file FILE`. Parsing is the `ros2args` crate's;
//! parameter files are read by [`locomotion::params::ParamSet`], the one YAML reader.
use std::path::PathBuf;

use locomotion::params::{ParamSet, ParamValue};

use super::RosError;
use super::names;

/// What the command line says about one node.
#[derive(Debug, Clone, Default)]
pub struct NodeArgs {
    /// Node base name after `__node:=` (else the node's default).
    pub name: String,
    /// Namespace after `__ns:=` (else `/`).
    pub namespace: String,
    /// Topic remappings that apply to this node, `(from, to)` as written.
    pub remaps: Vec<(String, String)>,
    /// Parameter files in command-line order.
    pub param_files: Vec<PathBuf>,
    /// `-p` values for this node, in order (later ones win).
    pub overrides: Vec<(String, ParamValue)>,
    /// Everything that was not inside `--ros-args` (argv[0] first).
    pub user_args: Vec<String>,
    /// `--log-level LEVEL` or `--log-level LOGGER:=LEVEL` for this node's logger: the
    /// lowest level printed (0 debug .. 4 fatal; default info).
    pub log_level: u8,
}

/// A ros2args YAML value as a ROS parameter value.
fn to_param_value(a: &ros2args::ParamAssignment) -> Option<ParamValue> {
    if let Some(b) = a.as_bool() {
        return Some(ParamValue::Bool(b));
    }
    if let Some(i) = a.as_i64() {
        return Some(ParamValue::Integer(i));
    }
    if let Some(d) = a.as_f64() {
        return Some(ParamValue::Double(d));
    }
    if let Some(s) = a.as_str() {
        return Some(ParamValue::String(s.to_string()));
    }
    let items = a.as_vec()?;
    if items.is_empty() {
        return Some(ParamValue::StringArray(vec![]));
    }
    if items.iter().all(|y| y.as_bool().is_some()) {
        return Some(ParamValue::BoolArray(items.iter().filter_map(|y| y.as_bool()).collect()));
    }
    if items.iter().all(|y| y.as_i64().is_some()) {
        return Some(ParamValue::IntegerArray(items.iter().filter_map(|y| y.as_i64()).collect()));
    }
    if items.iter().all(|y| y.as_f64().is_some() || y.as_i64().is_some()) {
        return Some(ParamValue::DoubleArray(items.iter().filter_map(|y| y.as_f64().or(y.as_i64().map(|i| i as f64))).collect()));
    }
    if items.iter().all(|y| y.as_str().is_some()) {
        return Some(ParamValue::StringArray(items.iter().filter_map(|y| y.as_str().map(str::to_string)).collect()));
    }
    None
}

impl NodeArgs {
    /// Parse `argv` (program name first) for the node whose default name is `default_name`.
    pub fn parse(argv: &[String], default_name: &str) -> Result<Self, RosError> {
        let (ros, user_args) = ros2args::parse_ros2_args(argv).map_err(|e| RosError::Args(e.to_string()))?;
        let mut out =
            NodeArgs { name: default_name.to_string(), namespace: "/".to_string(), user_args, log_level: 1, ..Default::default() };
        // `__node` / `__ns` first: node-specific rules are matched against the default name.
        for r in &ros.remap_rules {
            if r.node_name.as_deref().is_some_and(|n| n != default_name) {
                continue;
            }
            match r.from.as_str() {
                "__node" | "__name" => out.name = r.to.clone(),
                "__ns" => out.namespace = r.to.clone(),
                _ => {}
            }
        }
        names::validate_node_name(&out.name)?;
        out.namespace = names::normalize_namespace(&out.namespace)?;
        for r in &ros.remap_rules {
            if r.node_name.as_deref().is_some_and(|n| n != default_name && n != out.name) {
                continue;
            }
            if !matches!(r.from.as_str(), "__node" | "__name" | "__ns") {
                out.remaps.push((r.from.clone(), r.to.clone()));
            }
        }
        let logger = out.fqn().trim_start_matches('/').replace('/', ".");
        for l in &ros.log_levels {
            if l.logger_name.as_deref().is_none_or(|n| n == logger || n == out.name) {
                out.log_level = match l.level {
                    ros2args::LogLevel::Debug => 0,
                    ros2args::LogLevel::Info => 1,
                    ros2args::LogLevel::Warn => 2,
                    ros2args::LogLevel::Error => 3,
                    ros2args::LogLevel::Fatal => 4,
                };
            }
        }
        out.param_files = ros.param_files.clone();
        for p in &ros.param_assignments {
            if p.node_name.as_deref().is_some_and(|n| n != default_name && n != out.name) {
                continue;
            }
            let v = to_param_value(p)
                .ok_or_else(|| RosError::Args(format!("-p {}: value is not a bool, integer, double, string or uniform array", p.name)))?;
            out.overrides.push((p.name.clone(), v));
        }
        Ok(out)
    }

    /// Fully qualified node name, e.g. `/cricket_energy_monitor` or `/robot/monitor`.
    pub fn fqn(&self) -> String {
        names::fqn(&self.namespace, &self.name)
    }

    /// The node's parameters: `defaults` (files of `params/`, read when present), then the
    /// `--params-file` files in order, then the `-p` values.
    pub fn parameters(&self, defaults: &[&str]) -> Result<ParamSet, RosError> {
        let fqn = self.fqn();
        let mut set = ParamSet::new();
        for f in defaults {
            let path = locomotion::params::default_params_dir().join(f);
            if path.exists() {
                set.merge(ParamSet::from_file(&path, &fqn)?);
            }
        }
        for f in &self.param_files {
            set.merge(ParamSet::from_file(f, &fqn)?);
        }
        for (name, v) in &self.overrides {
            set.set(name, v.clone());
        }
        Ok(set)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn argv(s: &str) -> Vec<String> {
        s.split_whitespace().map(str::to_string).collect()
    }

    #[test]
    fn names_remaps_and_params() {
        let a = NodeArgs::parse(
            &argv("prog --rate 3 --ros-args -r __node:=mon -r __ns:=/robot -r motor_states:=/sim/motors -r other:x:=y -p rate_hz:=20.5 -p mon:names:=[a,b] -p other:q:=1 -p flag:=true"),
            "cricket_energy_monitor",
        )
        .unwrap();
        assert_eq!(a.fqn(), "/robot/mon");
        assert_eq!(a.remaps, vec![("motor_states".to_string(), "/sim/motors".to_string())]);
        assert_eq!(
            a.overrides,
            vec![
                ("rate_hz".to_string(), ParamValue::Double(20.5)),
                ("names".to_string(), ParamValue::StringArray(vec!["a".into(), "b".into()])),
                ("flag".to_string(), ParamValue::Bool(true)),
            ]
        );
        assert_eq!(a.user_args, argv("prog --rate 3"));
        assert_eq!(a.log_level, 1);
        let b = NodeArgs::parse(&argv("p --ros-args --log-level WARN --log-level other:=DEBUG"), "n").unwrap();
        assert_eq!(b.log_level, 2);
        let c = NodeArgs::parse(&argv("p --ros-args --log-level n:=debug"), "n").unwrap();
        assert_eq!(c.log_level, 0);
    }

    #[test]
    fn bad_arguments_are_errors() {
        assert!(NodeArgs::parse(&argv("p --ros-args -r nonsense"), "n").is_err());
        assert!(NodeArgs::parse(&argv("p --ros-args -r __node:=9bad"), "n").is_err());
        assert!(NodeArgs::parse(&argv("p --ros-args -r __ns:=/a//b"), "n").is_err());
        let e = NodeArgs::parse(&argv("p --ros-args -p"), "n").unwrap_err().to_string();
        assert!(e.contains("param"), "{e}");
    }

    #[test]
    fn params_file_then_overrides() {
        let dir = std::env::temp_dir().join(format!("cricket_args_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("p.yaml");
        std::fs::write(&f, "/**:\n  ros__parameters:\n    a: 1.0\n    b: x\nn:\n  ros__parameters:\n    a: 2.0\n").unwrap();
        let a = NodeArgs::parse(&argv(&format!("p --ros-args --params-file {} -p b:=y", f.display())), "n").unwrap();
        let p = a.parameters(&[]).unwrap();
        assert_eq!(p.double("a").unwrap(), 2.0);
        assert_eq!(p.get("b"), Some(&ParamValue::String("y".into())));
        let missing = NodeArgs::parse(&argv("p --ros-args --params-file /nonexistent.yaml"), "n").unwrap();
        assert!(missing.parameters(&[]).unwrap_err().to_string().contains("/nonexistent.yaml"));
    }
}
