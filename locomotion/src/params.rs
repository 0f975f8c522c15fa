//! ROS 2 parameter files (`params/*.yaml`), read without ROS.
//!
//! The format is the one `--params-file` takes in ROS 2 (rcl_yaml_param_parser):
//!
//! ```yaml
//! /**:                       # every node
//!   ros__parameters:
//!     motor:
//!       leg: {resistance_ohm: 0.6}
//! cricket_sim:               # one node (also `/ns/cricket_sim`, `/ns/*`)
//!   ros__parameters:
//!     step_height_m: 0.1
//! ```
//!
//! Nested maps flatten to dotted names (`motor.leg.resistance_ohm`), as rclpy does.
//! This module is the one place that format is parsed: the ROS layer of the nodes and the
//! `cricket` command line both read parameters through [`ParamSet`].

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

/// A parameter value, with the types ROS 2 parameters have.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    Bool(bool),
    Integer(i64),
    Double(f64),
    String(String),
    BoolArray(Vec<bool>),
    IntegerArray(Vec<i64>),
    DoubleArray(Vec<f64>),
    StringArray(Vec<String>),
}

impl ParamValue {
    /// ROS type name, for error messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            ParamValue::Bool(_) => "bool",
            ParamValue::Integer(_) => "integer",
            ParamValue::Double(_) => "double",
            ParamValue::String(_) => "string",
            ParamValue::BoolArray(_) => "bool array",
            ParamValue::IntegerArray(_) => "integer array",
            ParamValue::DoubleArray(_) => "double array",
            ParamValue::StringArray(_) => "string array",
        }
    }

    /// Parse a value as `-p name:=value` gives it (YAML scalar or flow sequence).
    pub fn parse_cli(text: &str) -> Result<Self, ParamError> {
        let v: serde_yaml_ng::Value =
            serde_yaml_ng::from_str(text).map_err(|e| ParamError::Syntax { source_name: "-p".into(), message: e.to_string() })?;
        Self::from_yaml(&v).ok_or_else(|| ParamError::Syntax {
            source_name: "-p".into(),
            message: format!("`{text}` is not a bool, integer, double, string or array of one of them"),
        })
    }

    fn from_yaml(v: &serde_yaml_ng::Value) -> Option<Self> {
        use serde_yaml_ng::Value as Y;
        Some(match v {
            Y::Bool(b) => ParamValue::Bool(*b),
            Y::Number(n) if n.is_i64() => ParamValue::Integer(n.as_i64()?),
            Y::Number(n) => ParamValue::Double(n.as_f64()?),
            Y::String(s) => ParamValue::String(s.clone()),
            Y::Sequence(items) if items.is_empty() => ParamValue::StringArray(vec![]),
            Y::Sequence(items) => match &items[0] {
                Y::Bool(_) => ParamValue::BoolArray(items.iter().map(|i| i.as_bool()).collect::<Option<_>>()?),
                Y::Number(n) if n.is_i64() && items.iter().all(|i| i.as_i64().is_some()) => {
                    ParamValue::IntegerArray(items.iter().map(|i| i.as_i64()).collect::<Option<_>>()?)
                }
                Y::Number(_) => ParamValue::DoubleArray(items.iter().map(|i| i.as_f64()).collect::<Option<_>>()?),
                Y::String(_) => ParamValue::StringArray(items.iter().map(|i| i.as_str().map(str::to_owned)).collect::<Option<_>>()?),
                _ => return None,
            },
            _ => return None,
        })
    }

    fn to_json(&self) -> serde_json::Value {
        use serde_json::Value as J;
        match self {
            ParamValue::Bool(b) => J::from(*b),
            ParamValue::Integer(i) => J::from(*i),
            ParamValue::Double(d) => serde_json::Number::from_f64(*d).map(J::Number).unwrap_or(J::Null),
            ParamValue::String(s) => J::from(s.clone()),
            ParamValue::BoolArray(a) => J::from(a.clone()),
            ParamValue::IntegerArray(a) => J::from(a.clone()),
            ParamValue::DoubleArray(a) => {
                J::Array(a.iter().map(|d| serde_json::Number::from_f64(*d).map(J::Number).unwrap_or(J::Null)).collect())
            }
            ParamValue::StringArray(a) => J::from(a.clone()),
        }
    }
}

impl std::fmt::Display for ParamValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.to_json())
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ParamError {
    #[error("cannot read parameter file {path}: {message}")]
    Io { path: PathBuf, message: String },
    #[error("parameter file {source_name}: {message}")]
    Syntax { source_name: String, message: String },
    #[error("parameter `{name}` is missing")]
    Missing { name: String },
    #[error("parameter `{name}`: {message}")]
    Invalid { name: String, message: String },
}

/// Flat map of dotted parameter names to values, for one node.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ParamSet {
    values: BTreeMap<String, ParamValue>,
}

/// Does a node-name key of a parameter file apply to the node `fqn` (e.g. `/cricket_sim`)?
/// Keys are fully qualified names where `*` matches one path segment and `**` any number
/// of them; a key without a leading `/` is in the root namespace, as rcl reads it.
pub fn node_key_matches(key: &str, fqn: &str) -> bool {
    let key = if key.starts_with('/') { key.to_string() } else { format!("/{key}") };
    let k: Vec<&str> = key.trim_start_matches('/').split('/').collect();
    let n: Vec<&str> = fqn.trim_start_matches('/').split('/').collect();
    fn m(k: &[&str], n: &[&str]) -> bool {
        match (k.first(), n.first()) {
            (None, None) => true,
            (Some(&"**"), _) => m(&k[1..], n) || (!n.is_empty() && m(k, &n[1..])),
            (Some(&"*"), Some(_)) => m(&k[1..], &n[1..]),
            (Some(a), Some(b)) if a == b => m(&k[1..], &n[1..]),
            _ => false,
        }
    }
    m(&k, &n)
}

impl ParamSet {
    pub fn new() -> Self {
        Self::default()
    }

    /// Parameters of the node `node_fqn` (like `/cricket_sim`) in a parameter file's text.
    /// Sections apply in file order, so a node's own section after `/**` overrides it.
    pub fn from_yaml_str(text: &str, source_name: &str, node_fqn: &str) -> Result<Self, ParamError> {
        let syntax = |message: String| ParamError::Syntax { source_name: source_name.to_string(), message };
        let doc: serde_yaml_ng::Value = serde_yaml_ng::from_str(text).map_err(|e| syntax(e.to_string()))?;
        let top = doc.as_mapping().ok_or_else(|| syntax("top level is not a map of node names".into()))?;
        let mut set = ParamSet::new();
        for (key, section) in top {
            let key = key.as_str().ok_or_else(|| syntax("a node-name key is not a string".into()))?;
            let params = section
                .as_mapping()
                .and_then(|m| m.get("ros__parameters"))
                .ok_or_else(|| syntax(format!("section `{key}` has no `ros__parameters`")))?;
            if node_key_matches(key, node_fqn) {
                set.flatten_into("", params, &syntax)?;
            }
        }
        Ok(set)
    }

    fn flatten_into(&mut self, prefix: &str, v: &serde_yaml_ng::Value, syntax: &dyn Fn(String) -> ParamError) -> Result<(), ParamError> {
        match v {
            serde_yaml_ng::Value::Mapping(m) => {
                for (k, child) in m {
                    let k = match k {
                        serde_yaml_ng::Value::String(s) => s.clone(),
                        other => serde_yaml_ng::to_string(other).unwrap_or_default().trim().to_string(),
                    };
                    let name = if prefix.is_empty() { k } else { format!("{prefix}.{k}") };
                    self.flatten_into(&name, child, syntax)?;
                }
                Ok(())
            }
            other => {
                let value = ParamValue::from_yaml(other)
                    .ok_or_else(|| syntax(format!("`{prefix}` is not a bool, integer, double, string or uniform array")))?;
                self.values.insert(prefix.to_string(), value);
                Ok(())
            }
        }
    }

    /// Read a parameter file for the node `node_fqn`.
    pub fn from_file(path: &Path, node_fqn: &str) -> Result<Self, ParamError> {
        let text = std::fs::read_to_string(path).map_err(|e| ParamError::Io { path: path.to_path_buf(), message: e.to_string() })?;
        Self::from_yaml_str(&text, &path.display().to_string(), node_fqn)
    }

    /// Later values win: `merge` a node's `-p` overrides after its files.
    pub fn merge(&mut self, other: ParamSet) {
        self.values.extend(other.values);
    }

    pub fn set(&mut self, name: &str, value: ParamValue) {
        self.values.insert(name.to_string(), value);
    }

    pub fn get(&self, name: &str) -> Option<&ParamValue> {
        self.values.get(name)
    }

    pub fn iter(&self) -> impl Iterator<Item = (&String, &ParamValue)> {
        self.values.iter()
    }

    /// A finite double (an integer in the file is accepted as a double, as in YAML `2`).
    pub fn double(&self, name: &str) -> Result<f64, ParamError> {
        let v = match self.get(name) {
            None => return Err(ParamError::Missing { name: name.into() }),
            Some(ParamValue::Double(d)) => *d,
            Some(ParamValue::Integer(i)) => *i as f64,
            Some(other) => {
                return Err(ParamError::Invalid {
                    name: name.into(),
                    message: format!("expected a double, got {} {other}", other.type_name()),
                });
            }
        };
        if !v.is_finite() {
            return Err(ParamError::Invalid { name: name.into(), message: format!("{v} is not finite") });
        }
        Ok(v)
    }

    /// Deserialize every parameter under `prefix` (e.g. `motor.leg`) into a typed struct.
    /// Unknown and missing fields are reported by serde with the parameter's dotted name.
    pub fn section<T: DeserializeOwned>(&self, prefix: &str) -> Result<T, ParamError> {
        let mut root = serde_json::Map::new();
        let dotted = format!("{prefix}.");
        let mut found = false;
        for (name, value) in &self.values {
            let rest = if prefix.is_empty() {
                name.as_str()
            } else if let Some(r) = name.strip_prefix(&dotted) {
                r
            } else {
                continue;
            };
            found = true;
            let mut node = &mut root;
            let parts: Vec<&str> = rest.split('.').collect();
            for p in &parts[..parts.len() - 1] {
                node = node
                    .entry(p.to_string())
                    .or_insert_with(|| serde_json::Value::Object(Default::default()))
                    .as_object_mut()
                    .ok_or_else(|| ParamError::Invalid { name: name.clone(), message: "is both a value and a group".into() })?;
            }
            node.insert(parts[parts.len() - 1].to_string(), value.to_json());
        }
        if !found {
            return Err(ParamError::Missing { name: prefix.into() });
        }
        serde_json::from_value(serde_json::Value::Object(root))
            .map_err(|e| ParamError::Invalid { name: prefix.into(), message: e.to_string() })
    }
}

/// `params/` of this repository: where the `cricket` command and the nodes find their
/// default parameter files when none is given.
pub fn default_params_dir() -> PathBuf {
    std::env::var_os("CRICKET_PARAMS_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join("params"))
}

/// Read one file of `params/` for a node, e.g. `load_default("motors.yaml", "/cricket")`.
pub fn load_default(file: &str, node_fqn: &str) -> Result<ParamSet, ParamError> {
    ParamSet::from_file(&default_params_dir().join(file), node_fqn)
}

/// The track height h_t: the parameter of `params/robot.yaml` that holds it.
pub const TRACK_HEIGHT_PARAM: &str = "robot.track_height_m";

/// The track height h_t [m] (`params/robot.yaml`), the unit of step heights (`2ht`).
pub fn track_height_m() -> Result<f64, ParamError> {
    load_default("robot.yaml", "/cricket")?.double(TRACK_HEIGHT_PARAM)
}

/// The track sprocket's radius [m] for track height `track_height_m`: half of it, the belt's
/// pitch line (`params/motors.yaml`); the sim's belt drive and the prediction's belt pull
/// both use it.
pub fn sprocket_radius_m(track_height_m: f64) -> f64 {
    0.5 * track_height_m
}

/// Gravity g [m/s^2]: `sim.gravity_m_s2` of `params/sim.yaml`, the one place it is written;
/// the sim, the chapter 4/5 models and the gait planner's statics all take it from there.
/// The terrain's Coulomb friction, (floor, step) [-], `params/sim.yaml`'s `sim.floor_friction`
/// and `sim.step.friction`: what the sim gives its contacts unless a run overrides them.
pub fn terrain_friction() -> Result<(f64, f64), ParamError> {
    let sim = load_default("sim.yaml", "/cricket_sim")?;
    Ok((sim.double("sim.floor_friction")?, sim.double("sim.step.friction")?))
}

pub fn gravity_m_s2() -> Result<f64, ParamError> {
    let g = load_default("sim.yaml", "/cricket_sim")?.double("sim.gravity_m_s2")?;
    if g > 0.0 { Ok(g) } else { Err(ParamError::Invalid { name: "sim.gravity_m_s2".into(), message: format!("must be > 0, got {g}") }) }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = r#"
/**:
  ros__parameters:
    use_sim_time: true
    motor:
      leg: {resistance_ohm: 0.6, gear_ratio: 100}
      names: [a, b]
cricket_sim:
  ros__parameters:
    step_height_m: 0.1
    motor:
      leg: {resistance_ohm: 0.7}
/other:
  ros__parameters:
    step_height_m: 9.0
"#;

    #[test]
    fn node_sections_apply_in_order_and_flatten() {
        let p = ParamSet::from_yaml_str(TEXT, "t", "/cricket_sim").unwrap();
        assert_eq!(p.get("use_sim_time"), Some(&ParamValue::Bool(true)));
        assert_eq!(p.double("motor.leg.resistance_ohm").unwrap(), 0.7);
        assert_eq!(p.double("motor.leg.gear_ratio").unwrap(), 100.0);
        assert_eq!(p.double("step_height_m").unwrap(), 0.1);
        let q = ParamSet::from_yaml_str(TEXT, "t", "/ns/other").unwrap();
        assert!(q.get("step_height_m").is_none(), "`/other` is only the root namespace node");
        let r = ParamSet::from_yaml_str(TEXT, "t", "/other").unwrap();
        assert_eq!(r.double("step_height_m").unwrap(), 9.0);
        assert_eq!(q.double("motor.leg.resistance_ohm").unwrap(), 0.6);
    }

    #[test]
    fn wildcards() {
        assert!(node_key_matches("/**", "/a/b/c"));
        assert!(node_key_matches("/*/c", "/a/c"));
        assert!(!node_key_matches("/*/c", "/a/b/c"));
        assert!(node_key_matches("/**/c", "/a/b/c"));
        assert!(node_key_matches("c", "/c"));
        assert!(!node_key_matches("c", "/a/c"));
        assert!(!node_key_matches("/c", "/a/c"));
    }

    #[test]
    fn typed_sections() {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Leg {
            resistance_ohm: f64,
            gear_ratio: f64,
        }
        let p = ParamSet::from_yaml_str(TEXT, "t", "/cricket_sim").unwrap();
        let leg: Leg = p.section("motor.leg").unwrap();
        assert_eq!((leg.resistance_ohm, leg.gear_ratio), (0.7, 100.0));
        assert!(p.section::<Leg>("motor.track").is_err());
    }

    #[test]
    fn errors_are_clear() {
        let e = ParamSet::from_yaml_str("a: {b: 1}", "f.yaml", "/n").unwrap_err().to_string();
        assert!(e.contains("f.yaml") && e.contains("ros__parameters"), "{e}");
        let p = ParamSet::from_yaml_str("/**: {ros__parameters: {x: .nan, s: hi}}", "f", "/n").unwrap();
        assert!(p.double("x").unwrap_err().to_string().contains("not finite"));
        assert!(p.double("s").unwrap_err().to_string().contains("expected a double"));
        assert!(p.double("y").unwrap_err().to_string().contains("missing"));
        assert_eq!(ParamValue::parse_cli("[1.5, 2]").unwrap(), ParamValue::DoubleArray(vec![1.5, 2.0]));
    }
}
