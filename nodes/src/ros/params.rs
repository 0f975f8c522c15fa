//! Declared parameters: every parameter a node reads is declared with its type, an
//! optional range and default, and a description. Values from parameter files and `-p`
//! are checked against the declarations when the node starts (a wrong type or a value out
//! of range is refused with the parameter's name, the value and what was expected), and the
//! same check guards `ros2 param set` at run time.
use locomotion::params::{ParamSet, ParamValue};

use super::RosError;

/// The ROS 2 parameter types.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamType {
    Bool,
    Integer,
    Double,
    String,
    BoolArray,
    IntegerArray,
    DoubleArray,
    StringArray,
}

impl ParamType {
    fn name(self) -> &'static str {
        match self {
            ParamType::Bool => "bool",
            ParamType::Integer => "integer",
            ParamType::Double => "double",
            ParamType::String => "string",
            ParamType::BoolArray => "bool array",
            ParamType::IntegerArray => "integer array",
            ParamType::DoubleArray => "double array",
            ParamType::StringArray => "string array",
        }
    }
}

/// One declared parameter.
#[derive(Debug, Clone)]
pub struct ParamDecl {
    pub name: String,
    pub ty: ParamType,
    pub default: Option<ParamValue>,
    /// Inclusive range for numbers (every element, for arrays).
    pub range: Option<(f64, f64)>,
    pub description: String,
}

impl ParamDecl {
    pub fn new(name: &str, ty: ParamType, description: &str) -> Self {
        ParamDecl { name: name.into(), ty, default: None, range: None, description: description.into() }
    }
    pub fn double(name: &str, description: &str) -> Self {
        Self::new(name, ParamType::Double, description)
    }
    pub fn integer(name: &str, description: &str) -> Self {
        Self::new(name, ParamType::Integer, description)
    }
    pub fn bool(name: &str, description: &str) -> Self {
        Self::new(name, ParamType::Bool, description)
    }
    pub fn string(name: &str, description: &str) -> Self {
        Self::new(name, ParamType::String, description)
    }
    pub fn string_array(name: &str, description: &str) -> Self {
        Self::new(name, ParamType::StringArray, description)
    }
    pub fn double_array(name: &str, description: &str) -> Self {
        Self::new(name, ParamType::DoubleArray, description)
    }
    /// Inclusive range `[lo, hi]`.
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo, hi));
        self
    }
    pub fn default(mut self, v: ParamValue) -> Self {
        self.default = Some(v);
        self
    }

    /// The value, converted to the declared type (an integer is accepted for a double, as
    /// YAML writes `2` for 2.0), or why it is refused.
    pub fn check(&self, v: &ParamValue) -> Result<ParamValue, String> {
        use ParamValue as V;
        let v = match (self.ty, v) {
            (ParamType::Double, V::Integer(i)) => V::Double(*i as f64),
            (ParamType::DoubleArray, V::IntegerArray(a)) => V::DoubleArray(a.iter().map(|&i| i as f64).collect()),
            // `[]` reads as an empty string array; it is an empty array of any type.
            (ParamType::DoubleArray, V::StringArray(a)) if a.is_empty() => V::DoubleArray(vec![]),
            (ParamType::IntegerArray, V::StringArray(a)) if a.is_empty() => V::IntegerArray(vec![]),
            (ParamType::BoolArray, V::StringArray(a)) if a.is_empty() => V::BoolArray(vec![]),
            (_, v) => v.clone(),
        };
        let ok_type = matches!(
            (self.ty, &v),
            (ParamType::Bool, V::Bool(_))
                | (ParamType::Integer, V::Integer(_))
                | (ParamType::Double, V::Double(_))
                | (ParamType::String, V::String(_))
                | (ParamType::BoolArray, V::BoolArray(_))
                | (ParamType::IntegerArray, V::IntegerArray(_))
                | (ParamType::DoubleArray, V::DoubleArray(_))
                | (ParamType::StringArray, V::StringArray(_))
        );
        if !ok_type {
            return Err(format!("expected {}, got {} {v}", self.ty.name(), v.type_name()));
        }
        let numbers: Vec<f64> = match &v {
            V::Integer(i) => vec![*i as f64],
            V::Double(d) => vec![*d],
            V::IntegerArray(a) => a.iter().map(|&i| i as f64).collect(),
            V::DoubleArray(a) => a.clone(),
            _ => vec![],
        };
        if let Some(bad) = numbers.iter().find(|x| !x.is_finite()) {
            return Err(format!("{bad} is not finite"));
        }
        if let Some((lo, hi)) = self.range
            && let Some(bad) = numbers.iter().find(|&&x| x < lo || x > hi)
        {
            return Err(format!("{bad} is out of range [{lo}, {hi}]"));
        }
        Ok(v)
    }
}

/// The checked values of a node's declared parameters.
#[derive(Debug, Clone, Default)]
pub struct Params {
    values: ParamSet,
    decls: Vec<ParamDecl>,
}

impl Params {
    /// Check `given` against `decls`: every declared parameter gets its given value or its
    /// default, or the node refuses to start. Given parameters nobody declared are returned
    /// by name (the node warns about them; a parameter file is often shared by nodes).
    pub fn declare(given: &ParamSet, decls: Vec<ParamDecl>) -> Result<(Self, Vec<String>), RosError> {
        let mut values = ParamSet::new();
        for d in &decls {
            let v = match given.get(&d.name) {
                Some(v) => d.check(v).map_err(|why| RosError::Param(format!("parameter `{}`: {why}", d.name)))?,
                None => match &d.default {
                    Some(v) => v.clone(),
                    None => {
                        return Err(RosError::Param(format!("parameter `{}` ({}) is missing: {}", d.name, d.ty.name(), d.description)));
                    }
                },
            };
            values.set(&d.name, v);
        }
        let unknown = given.iter().map(|(n, _)| n.clone()).filter(|n| !decls.iter().any(|d| &d.name == n)).collect();
        Ok((Params { values, decls }, unknown))
    }

    pub fn decls(&self) -> &[ParamDecl] {
        &self.decls
    }

    /// All values, for typed sections (`set().section::<T>("motor.leg")`).
    pub fn set(&self) -> &ParamSet {
        &self.values
    }

    pub fn double(&self, name: &str) -> Result<f64, RosError> {
        Ok(self.values.double(name)?)
    }

    pub fn get(&self, name: &str) -> Option<&ParamValue> {
        self.values.get(name)
    }

    pub fn bool(&self, name: &str) -> Result<bool, RosError> {
        match self.values.get(name) {
            Some(ParamValue::Bool(b)) => Ok(*b),
            _ => Err(RosError::Param(format!("parameter `{name}` is not a declared bool"))),
        }
    }

    pub fn integer(&self, name: &str) -> Result<i64, RosError> {
        match self.values.get(name) {
            Some(ParamValue::Integer(i)) => Ok(*i),
            _ => Err(RosError::Param(format!("parameter `{name}` is not a declared integer"))),
        }
    }

    pub fn string(&self, name: &str) -> Result<String, RosError> {
        match self.values.get(name) {
            Some(ParamValue::String(s)) => Ok(s.clone()),
            _ => Err(RosError::Param(format!("parameter `{name}` is not a declared string"))),
        }
    }

    pub fn string_array(&self, name: &str) -> Result<Vec<String>, RosError> {
        match self.values.get(name) {
            Some(ParamValue::StringArray(s)) => Ok(s.clone()),
            _ => Err(RosError::Param(format!("parameter `{name}` is not a declared string array"))),
        }
    }

    pub fn double_array(&self, name: &str) -> Result<Vec<f64>, RosError> {
        match self.values.get(name) {
            Some(ParamValue::DoubleArray(s)) => Ok(s.clone()),
            _ => Err(RosError::Param(format!("parameter `{name}` is not a declared double array"))),
        }
    }
}

/// Our value as ros2-client's.
pub fn to_ros2(v: &ParamValue) -> ros2_client::ParameterValue {
    use ros2_client::ParameterValue as R;
    match v {
        ParamValue::Bool(b) => R::Boolean(*b),
        ParamValue::Integer(i) => R::Integer(*i),
        ParamValue::Double(d) => R::Double(*d),
        ParamValue::String(s) => R::String(s.clone()),
        ParamValue::BoolArray(a) => R::BooleanArray(a.clone()),
        ParamValue::IntegerArray(a) => R::IntegerArray(a.clone()),
        ParamValue::DoubleArray(a) => R::DoubleArray(a.clone()),
        ParamValue::StringArray(a) => R::StringArray(a.clone()),
    }
}

/// ros2-client's value as ours (None for byte arrays and "not set").
pub fn from_ros2(v: &ros2_client::ParameterValue) -> Option<ParamValue> {
    use ros2_client::ParameterValue as R;
    Some(match v {
        R::Boolean(b) => ParamValue::Bool(*b),
        R::Integer(i) => ParamValue::Integer(*i),
        R::Double(d) => ParamValue::Double(*d),
        R::String(s) => ParamValue::String(s.clone()),
        R::BooleanArray(a) => ParamValue::BoolArray(a.clone()),
        R::IntegerArray(a) => ParamValue::IntegerArray(a.clone()),
        R::DoubleArray(a) => ParamValue::DoubleArray(a.clone()),
        R::StringArray(a) => ParamValue::StringArray(a.clone()),
        R::NotSet | R::ByteArray(_) => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decls() -> Vec<ParamDecl> {
        vec![
            ParamDecl::double("rate_hz", "publish rate").range(0.1, 1000.0),
            ParamDecl::bool("use_sim_time", "follow /clock").default(ParamValue::Bool(false)),
            ParamDecl::string_array("names", "motors").default(ParamValue::StringArray(vec![])),
        ]
    }

    #[test]
    fn values_defaults_and_unknowns() {
        let mut given = ParamSet::new();
        given.set("rate_hz", ParamValue::Integer(20));
        given.set("stray", ParamValue::Bool(true));
        let (p, unknown) = Params::declare(&given, decls()).unwrap();
        assert_eq!(p.double("rate_hz").unwrap(), 20.0);
        assert!(!p.bool("use_sim_time").unwrap());
        assert_eq!(unknown, vec!["stray".to_string()]);
    }

    #[test]
    fn wrong_type_out_of_range_and_missing_are_refused_clearly() {
        let mut given = ParamSet::new();
        given.set("rate_hz", ParamValue::String("fast".into()));
        let e = Params::declare(&given, decls()).unwrap_err().to_string();
        assert!(e.contains("rate_hz") && e.contains("expected double") && e.contains("fast"), "{e}");
        given.set("rate_hz", ParamValue::Double(5000.0));
        let e = Params::declare(&given, decls()).unwrap_err().to_string();
        assert!(e.contains("out of range [0.1, 1000]"), "{e}");
        given.set("rate_hz", ParamValue::Double(f64::NAN));
        assert!(Params::declare(&given, decls()).unwrap_err().to_string().contains("not finite"));
        let e = Params::declare(&ParamSet::new(), decls()).unwrap_err().to_string();
        assert!(e.contains("`rate_hz`") && e.contains("missing"), "{e}");
    }
}
