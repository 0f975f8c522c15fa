//! Threshold look-up table of the transition criterion (thesis 9.3-9.4, future work 10.2 i).
//!
//! The thresholds T_wb(h) and T_rb(h) of Fig. 9-2 are "defined to be equal to the energy
//! consumption of the walking locomotion" (9.4): the energies [J] the whole-body climbing gait
//! (8.2) and the rear-body climbing gait (8.3) draw to negotiate a step of height h [m],
//! measured beforehand (`cricket calibrate`). This module holds that table, validates it, and
//! interpolates it linearly for any height inside it, as the thesis's future work 10.2 i
//! proposes. A height outside the table is an error ([`ThresholdError::OutOfTable`]): the
//! walking energy beyond the measured range is unknown and is never extrapolated.
//!
//! A height inside the table where a gait was refused (the planner found no statically safe
//! sequence, or the sim run failed) is a row of its own with that gait marked as not
//! applying and the reason in `notes`: the explicit policy there is "that gait is not
//! available", never an energy borrowed from a neighbour. Where neither gait applies the
//! transition rule cannot switch and rolling is the only mode left.
//!
//! # File format (`params/thresholds.yaml`)
//!
//! A ROS 2 parameter file (see [`crate::params`]); the table lives under the prefix
//! `thresholds` of the section for `/**` (or for the transition node). Parallel arrays, one
//! element per calibrated step height, because ROS 2 parameters have no arrays of maps:
//!
//! ```yaml
//! /**:
//!   ros__parameters:
//!     thresholds:
//!       # Free text: how the table was obtained (command, sim, commit, date).
//!       method: "cricket calibrate --heights 0.1,0.2,0.3,0.4 (sim, lockstep, 2 ms)"
//!       # Step heights [m], strictly increasing, >= 0.
//!       heights_m: [0.1, 0.2, 0.3, 0.4]
//!       # Whole-body climbing gait (8.2): energy drawn [J], gait duration [s],
//!       # smallest static stability margin seen [m]. T_wb(h) = whole_body_energy_j.
//!       whole_body_energy_j: [820.0, 850.0, 861.0, 880.0]
//!       whole_body_duration_s: [36.0, 41.0, 41.5, 42.0]
//!       whole_body_min_margin_m: [0.03, 0.03, 0.02, 0.02]
//!       # Rear-body climbing gait (8.3), same quantities. T_rb(h) = rear_body_energy_j.
//!       rear_body_energy_j: [300.0, 320.0, 330.0, 0.0]
//!       rear_body_duration_s: [15.0, 17.0, 18.0, 0.0]
//!       rear_body_min_margin_m: [0.03, 0.03, 0.02, 0.0]
//!       # Optional (default: all true). False where the rear-body gait does not apply,
//!       # e.g. a step the front of the robot cannot reach the top of by rolling; the
//!       # rear-body numbers of that height are then ignored (write 0.0).
//!       rear_body_applies: [true, true, true, false]
//!       # Optional (default: all true), the same for the whole-body gait.
//!       whole_body_applies: [true, true, true, true]
//!       # Optional (default: all empty): why a gait does not apply at that height.
//!       notes: ["", "", "", "rear-body: phase 3 refused: ..."]
//! ```
//!
//! `method`, the durations and the margins are documentation of the calibration and are
//! carried along (the summary of `cricket negotiate` shows them); only the energies are
//! thresholds. Every array must have the length of `heights_m`; every number must be finite,
//! energies and durations >= 0. Any violation is a [`ThresholdError`] naming the file and
//! the entry.
//!
//! # Interpolation
//!
//! For h_i <= h <= h_{i+1}: T(h) = T_i + (T_{i+1} - T_i) (h - h_i) / (h_{i+1} - h_i).
//! T_wb(h) and T_rb(h) are `None` (that gait does not apply) unless both bracketing heights
//! have it (or h is a height that has it, up to [`EDGE_ROUNDING_M`]).

use std::path::{Path, PathBuf};

use crate::params::{ParamError, ParamSet, ParamValue};

/// Parameter prefix of the table inside the parameter file.
pub const PREFIX: &str = "thresholds";

/// Heights within this distance [m] of the table's ends count as on the end. It only absorbs
/// floating-point rounding (e.g. `3 * h_t` computed in binary), not a physical tolerance.
pub const EDGE_ROUNDING_M: f64 = 1e-9;

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ThresholdError {
    #[error("thresholds file {path}: {message}")]
    File { path: PathBuf, message: String },
    #[error("thresholds table {source_name}: `{field}` {message}")]
    Invalid { source_name: String, field: String, message: String },
    #[error(
        "step height {height_m} m is outside the thresholds table [{min_m} m, {max_m} m]: no walking energy was measured there (run `cricket calibrate` over a wider range)"
    )]
    OutOfTable { height_m: f64, min_m: f64, max_m: f64 },
    #[error("step height {0} is not a finite number")]
    BadHeight(f64),
}

/// The walking-energy measurements of one climbing gait at one height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitEntry {
    /// Energy drawn over one gait cycle [J]: the threshold.
    pub energy_j: f64,
    /// Duration of the gait cycle [s].
    pub duration_s: f64,
    /// Smallest static stability margin over the cycle [m].
    pub min_margin_m: f64,
}

/// The thresholds (and calibration data behind them) for one step height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thresholds {
    /// Step height looked up [m].
    pub height_m: f64,
    /// Whole-body climbing gait: `energy_j` is T_wb [J]; `None` where that gait does not apply.
    pub whole_body: Option<GaitEntry>,
    /// Rear-body climbing gait: `energy_j` is T_rb [J]; `None` where that gait does not apply.
    pub rear_body: Option<GaitEntry>,
}

impl Thresholds {
    /// T_wb [J], or `None` where the whole-body gait does not apply.
    pub fn t_wb_j(&self) -> Option<f64> {
        self.whole_body.map(|g| g.energy_j)
    }
    /// Whether any climbing gait applies (else the transition rule cannot switch).
    pub fn walking_available(&self) -> bool {
        self.whole_body.is_some() || self.rear_body.is_some()
    }
    /// T_rb [J], or `None` where the rear-body gait does not apply.
    pub fn t_rb_j(&self) -> Option<f64> {
        self.rear_body.map(|g| g.energy_j)
    }
}

/// Where the walking thresholds come from (`thresholds_source` of `params/transition.yaml`):
/// the table measured beforehand in the sim (thesis 9.4), or the prediction from the model
/// for any height the planner can plan (9.6, [`crate::gait::predict`]).
#[derive(Debug, Clone)]
pub enum ThresholdSource {
    Table(ThresholdTable),
    Predicted(Box<crate::gait::predict::PredictedThresholds>),
}

impl From<ThresholdTable> for ThresholdSource {
    fn from(t: ThresholdTable) -> Self {
        ThresholdSource::Table(t)
    }
}

impl ThresholdSource {
    /// The thresholds for a step of `height_m` [m] and, where no gait applies, why (the
    /// table's notes near that height, or why the gait could not be planned).
    pub fn lookup(&self, height_m: f64) -> Result<(Thresholds, String), ThresholdError> {
        match self {
            ThresholdSource::Table(t) => t.lookup(height_m).map(|th| (th, t.notes_near(height_m))),
            ThresholdSource::Predicted(p) => {
                if !height_m.is_finite() {
                    return Err(ThresholdError::BadHeight(height_m));
                }
                Ok(p.thresholds(height_m))
            }
        }
    }

    /// What the thresholds cover, for a log line.
    pub fn describe(&self) -> String {
        match self {
            ThresholdSource::Table(t) => {
                let (lo, hi) = t.range_m();
                format!("thresholds for steps of {lo} m to {hi} m")
            }
            ThresholdSource::Predicted(p) => {
                let c = p.config();
                format!(
                    "thresholds predicted from the model for each step (locomotion::gait::predict; friction floor {}, step {})",
                    c.floor_friction, c.step_friction
                )
            }
        }
    }
}

/// The validated table: strictly increasing heights, finite values.
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdTable {
    /// How the table was obtained (free text from the file).
    pub method: String,
    heights_m: Vec<f64>,
    whole: Vec<Option<GaitEntry>>,
    rear: Vec<Option<GaitEntry>>,
    /// Per height: why a gait does not apply there (empty where both do).
    notes: Vec<String>,
}

impl ThresholdTable {
    /// Build and validate a table from its columns (as `cricket calibrate` measures them).
    /// `whole[i]` / `rear[i]` is `None` where that gait does not apply at `heights_m[i]`;
    /// `notes[i]` says why (empty when both apply).
    pub fn new(
        method: String,
        heights_m: Vec<f64>,
        whole: Vec<Option<GaitEntry>>,
        rear: Vec<Option<GaitEntry>>,
        notes: Vec<String>,
        source_name: &str,
    ) -> Result<Self, ThresholdError> {
        let bad = |field: &str, message: String| ThresholdError::Invalid {
            source_name: source_name.to_string(),
            field: field.to_string(),
            message,
        };
        if heights_m.is_empty() {
            return Err(bad("heights_m", "is empty: the table needs at least one height".into()));
        }
        for (i, h) in heights_m.iter().enumerate() {
            if !h.is_finite() || *h < 0.0 {
                return Err(bad("heights_m", format!("[{i}] = {h} is not a finite height >= 0")));
            }
            if i > 0 && *h <= heights_m[i - 1] {
                return Err(bad("heights_m", format!("is not strictly increasing: [{}] = {} then [{i}] = {h}", i - 1, heights_m[i - 1])));
            }
        }
        let n = heights_m.len();
        if whole.len() != n {
            return Err(bad("whole_body", format!("has {} entries, heights_m has {n}", whole.len())));
        }
        if rear.len() != n {
            return Err(bad("rear_body", format!("has {} entries, heights_m has {n}", rear.len())));
        }
        if notes.len() != n {
            return Err(bad("notes", format!("has {} entries, heights_m has {n}", notes.len())));
        }
        let check = |name: &str, i: usize, g: &GaitEntry| -> Result<(), ThresholdError> {
            for (field, v, nonneg) in
                [("energy_j", g.energy_j, true), ("duration_s", g.duration_s, true), ("min_margin_m", g.min_margin_m, false)]
            {
                if !v.is_finite() || (nonneg && v < 0.0) {
                    let need = if nonneg { "a finite number >= 0" } else { "a finite number" };
                    return Err(bad(&format!("{name}_{field}"), format!("[{i}] = {v} is not {need}")));
                }
            }
            Ok(())
        };
        for i in 0..n {
            if let Some(g) = &whole[i] {
                check("whole_body", i, g)?;
            }
            if let Some(g) = &rear[i] {
                check("rear_body", i, g)?;
            }
        }
        Ok(Self { method, heights_m, whole, rear, notes })
    }

    /// Read the table from a ROS 2 parameter file (format in the module doc). `node_fqn` picks
    /// the section (`/**` applies to every node), e.g. `/cricket_transition`.
    pub fn from_file(path: &Path, node_fqn: &str) -> Result<Self, ThresholdError> {
        let set = ParamSet::from_file(path, node_fqn).map_err(|e| ThresholdError::File {
            path: path.to_path_buf(),
            message: match e {
                ParamError::Io { message, .. } => message,
                ParamError::Syntax { message, .. } => message,
                other => other.to_string(),
            },
        })?;
        Self::from_params(&set, &path.display().to_string())
    }

    /// Parse a parameter file's text (for tests and for tools that hold the text).
    pub fn from_yaml_str(text: &str, source_name: &str, node_fqn: &str) -> Result<Self, ThresholdError> {
        let set = ParamSet::from_yaml_str(text, source_name, node_fqn)
            .map_err(|e| ThresholdError::File { path: PathBuf::from(source_name), message: e.to_string() })?;
        Self::from_params(&set, source_name)
    }

    /// The table from already-loaded parameters (prefix [`PREFIX`]).
    pub fn from_params(set: &ParamSet, source_name: &str) -> Result<Self, ThresholdError> {
        let bad = |field: &str, message: String| ThresholdError::Invalid {
            source_name: source_name.to_string(),
            field: field.to_string(),
            message,
        };
        let doubles = |field: &str| -> Result<Vec<f64>, ThresholdError> {
            let name = format!("{PREFIX}.{field}");
            match set.get(&name) {
                None => Err(bad(field, "is missing".into())),
                Some(ParamValue::DoubleArray(v)) => Ok(v.clone()),
                Some(ParamValue::IntegerArray(v)) => Ok(v.iter().map(|&i| i as f64).collect()),
                // `[]` has no element type in YAML.
                Some(ParamValue::StringArray(v)) if v.is_empty() => Ok(vec![]),
                // A one-element YAML list of `.nan` etc. still parses as doubles; scalars don't.
                Some(other) => Err(bad(field, format!("must be an array of numbers, got {} {other}", other.type_name()))),
            }
        };
        let method = match set.get(&format!("{PREFIX}.method")) {
            None => String::new(),
            Some(ParamValue::String(s)) => s.clone(),
            Some(other) => return Err(bad("method", format!("must be a string, got {}", other.type_name()))),
        };
        let heights = doubles("heights_m")?;
        let n = heights.len();
        let column = |field: &str| -> Result<Vec<f64>, ThresholdError> {
            let v = doubles(field)?;
            if v.len() != n {
                return Err(bad(field, format!("has {} entries, heights_m has {n}", v.len())));
            }
            Ok(v)
        };
        let gait = |prefix: &str| -> Result<Vec<GaitEntry>, ThresholdError> {
            let e = column(&format!("{prefix}_energy_j"))?;
            let d = column(&format!("{prefix}_duration_s"))?;
            let m = column(&format!("{prefix}_min_margin_m"))?;
            Ok((0..n).map(|i| GaitEntry { energy_j: e[i], duration_s: d[i], min_margin_m: m[i] }).collect())
        };
        let applies = |field: &str| -> Result<Vec<bool>, ThresholdError> {
            match set.get(&format!("{PREFIX}.{field}")) {
                None => Ok(vec![true; n]),
                Some(ParamValue::BoolArray(v)) if v.len() == n => Ok(v.clone()),
                Some(ParamValue::BoolArray(v)) => Err(bad(field, format!("has {} entries, heights_m has {n}", v.len()))),
                Some(other) => Err(bad(field, format!("must be an array of bools, got {}", other.type_name()))),
            }
        };
        let only = |g: Vec<GaitEntry>, a: Vec<bool>| g.into_iter().zip(a).map(|(g, a)| a.then_some(g)).collect();
        let whole = only(gait("whole_body")?, applies("whole_body_applies")?);
        let rear = only(gait("rear_body")?, applies("rear_body_applies")?);
        let notes = match set.get(&format!("{PREFIX}.notes")) {
            None => vec![String::new(); n],
            Some(ParamValue::StringArray(v)) if v.len() == n => v.clone(),
            Some(ParamValue::StringArray(v)) => return Err(bad("notes", format!("has {} entries, heights_m has {n}", v.len()))),
            Some(other) => return Err(bad("notes", format!("must be an array of strings, got {}", other.type_name()))),
        };
        Self::new(method, heights, whole, rear, notes, source_name)
    }

    /// `params/thresholds.yaml` of this repository (or `$CRICKET_PARAMS_DIR`).
    pub fn load_default() -> Result<Self, ThresholdError> {
        Self::from_file(&crate::params::default_params_dir().join("thresholds.yaml"), "/cricket_transition")
    }

    /// Calibrated heights [m], increasing.
    pub fn heights_m(&self) -> &[f64] {
        &self.heights_m
    }

    /// Range of heights the table covers [m].
    pub fn range_m(&self) -> (f64, f64) {
        (self.heights_m[0], *self.heights_m.last().expect("validated non-empty"))
    }

    /// Thresholds for a step of height `height_m` [m], linearly interpolated between the two
    /// calibrated heights around it. A height outside the table is [`ThresholdError::OutOfTable`].
    pub fn lookup(&self, height_m: f64) -> Result<Thresholds, ThresholdError> {
        if !height_m.is_finite() {
            return Err(ThresholdError::BadHeight(height_m));
        }
        let (lo, hi) = self.range_m();
        if height_m < lo - EDGE_ROUNDING_M || height_m > hi + EDGE_ROUNDING_M {
            return Err(ThresholdError::OutOfTable { height_m, min_m: lo, max_m: hi });
        }
        let h = height_m.clamp(lo, hi);
        // A calibrated height, up to rounding (`1.5 * h_t` in binary is 2.8e-17 m off 0.147):
        // its own row, whether or not its neighbour has the gait.
        if let Some(k) = self.heights_m.iter().position(|&x| (x - h).abs() <= EDGE_ROUNDING_M) {
            return Ok(Thresholds { height_m, whole_body: self.whole[k], rear_body: self.rear[k] });
        }
        // Index of the segment [h_i, h_{i+1}] holding h (the last segment for h = hi).
        let n = self.heights_m.len();
        if n == 1 {
            return Ok(Thresholds { height_m, whole_body: self.whole[0], rear_body: self.rear[0] });
        }
        let i = self.segment(h);
        let (h0, h1) = (self.heights_m[i], self.heights_m[i + 1]);
        let s = (h - h0) / (h1 - h0);
        let lerp = |a: &GaitEntry, b: &GaitEntry| GaitEntry {
            energy_j: a.energy_j + (b.energy_j - a.energy_j) * s,
            duration_s: a.duration_s + (b.duration_s - a.duration_s) * s,
            min_margin_m: a.min_margin_m + (b.min_margin_m - a.min_margin_m) * s,
        };
        let between = |a: &Option<GaitEntry>, b: &Option<GaitEntry>| match (a, b) {
            (Some(a), Some(b)) => Some(lerp(a, b)),
            (Some(a), None) if s == 0.0 => Some(*a),
            (None, Some(b)) if s == 1.0 => Some(*b),
            _ => None,
        };
        Ok(Thresholds {
            height_m,
            whole_body: between(&self.whole[i], &self.whole[i + 1]),
            rear_body: between(&self.rear[i], &self.rear[i + 1]),
        })
    }

    /// Index of the segment [h_i, h_{i+1}] holding `h` (the last segment for the top).
    fn segment(&self, h: f64) -> usize {
        let n = self.heights_m.len();
        match self.heights_m.iter().position(|&x| x > h) {
            Some(0) => 0,
            Some(k) => k - 1,
            None => n - 2,
        }
    }

    /// Why a gait does not apply near `height_m`: the notes of the calibrated heights that
    /// bracket it (or of the height itself), joined; empty where every gait applies.
    pub fn notes_near(&self, height_m: f64) -> String {
        let n = self.heights_m.len();
        let idx: Vec<usize> = if let Some(k) = self.heights_m.iter().position(|&x| (x - height_m).abs() <= EDGE_ROUNDING_M) {
            vec![k]
        } else if n == 1 {
            vec![0]
        } else {
            let i = self.segment(height_m.clamp(self.heights_m[0], self.heights_m[n - 1]));
            vec![i, i + 1]
        };
        let parts: Vec<String> = idx
            .into_iter()
            .filter(|&k| !self.notes[k].is_empty())
            .map(|k| format!("at {:.4} m: {}", self.heights_m[k], self.notes[k]))
            .collect();
        parts.join("; ")
    }

    /// The table as the text of a ROS 2 parameter file in the format of the module doc, with
    /// `header` (comment lines, without `#`) on top. `cricket calibrate` writes it this way;
    /// [`ThresholdTable::from_yaml_str`] reads it back identically.
    pub fn to_yaml(&self, header: &str) -> String {
        #[derive(serde::Serialize)]
        struct File<'a> {
            #[serde(rename = "/**")]
            all: Node<'a>,
        }
        #[derive(serde::Serialize)]
        struct Node<'a> {
            #[serde(rename = "ros__parameters")]
            ros_parameters: Params<'a>,
        }
        #[derive(serde::Serialize)]
        struct Params<'a> {
            thresholds: Columns<'a>,
        }
        // The column order of the module doc; a refused height is 0 with `applies` false.
        #[derive(serde::Serialize)]
        struct Columns<'a> {
            method: &'a str,
            heights_m: &'a [f64],
            whole_body_energy_j: Vec<f64>,
            whole_body_duration_s: Vec<f64>,
            whole_body_min_margin_m: Vec<f64>,
            rear_body_energy_j: Vec<f64>,
            rear_body_duration_s: Vec<f64>,
            rear_body_min_margin_m: Vec<f64>,
            rear_body_applies: Vec<bool>,
            whole_body_applies: Vec<bool>,
            notes: &'a [String],
        }
        let col = |c: &[Option<GaitEntry>], f: fn(&GaitEntry) -> f64| c.iter().map(|g| g.as_ref().map_or(0.0, f)).collect();
        let file = File {
            all: Node {
                ros_parameters: Params {
                    thresholds: Columns {
                        method: &self.method,
                        heights_m: &self.heights_m,
                        whole_body_energy_j: col(&self.whole, |g| g.energy_j),
                        whole_body_duration_s: col(&self.whole, |g| g.duration_s),
                        whole_body_min_margin_m: col(&self.whole, |g| g.min_margin_m),
                        rear_body_energy_j: col(&self.rear, |g| g.energy_j),
                        rear_body_duration_s: col(&self.rear, |g| g.duration_s),
                        rear_body_min_margin_m: col(&self.rear, |g| g.min_margin_m),
                        rear_body_applies: self.rear.iter().map(Option::is_some).collect(),
                        whole_body_applies: self.whole.iter().map(Option::is_some).collect(),
                        notes: &self.notes,
                    },
                },
            },
        };
        let mut out: String = header.lines().map(|l| format!("# {l}\n")).collect();
        // Plain data (numbers, strings, bools) always serializes.
        out.push_str(&serde_yaml_ng::to_string(&file).unwrap_or_default());
        out
    }
}

/// Directory of the tables calibrated at frictions other than `params/sim.yaml`'s, under
/// the parameter directory (issue 21: the walking energy depends on the terrain's friction).
pub const BY_FRICTION_DIR: &str = "thresholds_by_friction";

/// The table for terrain of friction `mu` [-] (floor and step alike; `None` when they differ
/// or are `params/sim.yaml`'s): `<dir>/thresholds_by_friction/mu<mu, two decimals>.yaml`,
/// written by `cricket calibrate --friction MU`, where there is one; else
/// `<dir>/thresholds.yaml`, calibrated at `params/sim.yaml`'s friction.
pub fn table_for_friction(params_dir: &Path, mu: Option<f64>) -> PathBuf {
    if let Some(mu) = mu {
        let own = params_dir.join(BY_FRICTION_DIR).join(format!("mu{mu:.2}.yaml"));
        if own.exists() {
            return own;
        }
    }
    params_dir.join("thresholds.yaml")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(heights: &str, we: &str, re: &str, applies: Option<&str>) -> String {
        let n = if heights == "[]" { 0 } else { heights.split(',').count() };
        let zeros = format!("[{}]", vec!["1.0"; n].join(", "));
        let mut t = format!(
            "/**:\n  ros__parameters:\n    thresholds:\n      method: test\n      heights_m: {heights}\n      \
             whole_body_energy_j: {we}\n      whole_body_duration_s: {zeros}\n      whole_body_min_margin_m: {zeros}\n      \
             rear_body_energy_j: {re}\n      rear_body_duration_s: {zeros}\n      rear_body_min_margin_m: {zeros}\n"
        );
        if let Some(a) = applies {
            t.push_str(&format!("      rear_body_applies: {a}\n"));
        }
        t
    }

    fn table(heights: &str, we: &str, re: &str, applies: Option<&str>) -> Result<ThresholdTable, ThresholdError> {
        ThresholdTable::from_yaml_str(&text(heights, we, re, applies), "t.yaml", "/cricket_transition")
    }

    #[test]
    fn linear_data_is_reproduced_exactly_between_and_at_nodes() {
        // Energies on straight lines of height: linear interpolation must give the line
        // itself everywhere (an independent closed form), at and between the nodes.
        let (a, b, c, d) = (700.0, 500.0, 200.0, 900.0);
        let hs = [0.1, 0.15, 0.25, 0.4];
        let fmt = |f: &dyn Fn(f64) -> f64| format!("[{}]", hs.iter().map(|&h| format!("{:?}", f(h))).collect::<Vec<_>>().join(", "));
        let t = table(&fmt(&|h| h), &fmt(&|h| a + b * h), &fmt(&|h| c + d * h), None).unwrap();
        for k in 0..=300 {
            let h = 0.1 + 0.3 * k as f64 / 300.0;
            let th = t.lookup(h).unwrap();
            assert!((th.t_wb_j().unwrap() - (a + b * h)).abs() < 1e-9, "h={h}");
            assert!((th.t_rb_j().unwrap() - (c + d * h)).abs() < 1e-9, "h={h}");
        }
    }

    #[test]
    fn interpolation_stays_between_neighbours_of_curved_data() {
        // Non-linear data: the interpolant at a midpoint is the mean of its neighbours
        // and never leaves their interval.
        let t = table("[0.1, 0.2, 0.3]", "[800, 850, 1000]", "[300, 310, 400]", None).unwrap();
        let mid = t.lookup(0.25).unwrap();
        assert!((mid.t_wb_j().unwrap() - 925.0).abs() < 1e-9);
        assert!((mid.t_rb_j().unwrap() - 355.0).abs() < 1e-9);
        assert_eq!(t.lookup(0.2).unwrap().t_wb_j(), Some(850.0));
        assert_eq!(t.lookup(0.3).unwrap().t_wb_j(), Some(1000.0));
        assert_eq!(t.lookup(0.1).unwrap().t_rb_j(), Some(300.0));
    }

    #[test]
    fn outside_the_table_is_an_error_not_an_extrapolation() {
        let t = table("[0.1, 0.2]", "[800, 850]", "[300, 310]", None).unwrap();
        for h in [0.0, 0.099, 0.2001, 1.0] {
            match t.lookup(h) {
                Err(ThresholdError::OutOfTable { min_m, max_m, .. }) => assert_eq!((min_m, max_m), (0.1, 0.2)),
                other => panic!("h={h}: {other:?}"),
            }
        }
        // 2 * 0.1 in binary is within rounding of the top and is accepted.
        assert_eq!(t.lookup(0.1 + 0.1).unwrap().t_wb_j(), Some(850.0));
        assert!(matches!(t.lookup(f64::NAN), Err(ThresholdError::BadHeight(_))));
        let msg = t.lookup(0.5).unwrap_err().to_string();
        assert!(msg.contains("outside the thresholds table") && msg.contains("0.5"), "{msg}");
    }

    #[test]
    fn rear_body_not_applicable_is_none_around_it() {
        let t = table("[0.1, 0.2, 0.3]", "[800, 850, 900]", "[300, 310, 0]", Some("[true, true, false]")).unwrap();
        assert_eq!(t.lookup(0.2).unwrap().t_rb_j(), Some(310.0));
        assert_eq!(t.lookup(0.15).unwrap().t_rb_j(), Some(305.0));
        assert_eq!(t.lookup(0.25).unwrap().t_rb_j(), None);
        assert_eq!(t.lookup(0.3).unwrap().t_rb_j(), None);
        assert_eq!(t.lookup(0.25).unwrap().t_wb_j(), Some(875.0));
    }

    #[test]
    fn a_refused_height_makes_its_gait_unavailable_around_it_with_the_reason() {
        let mut t = text("[0.1, 0.2, 0.3]", "[800, 0, 900]", "[300, 0, 320]", Some("[true, false, true]"));
        t.push_str("      whole_body_applies: [true, false, true]\n");
        t.push_str("      notes: [\"\", \"phase 2a refused\", \"\"]\n");
        let t = ThresholdTable::from_yaml_str(&t, "t.yaml", "/n").unwrap();
        let at = |h: f64| t.lookup(h).unwrap();
        assert_eq!(at(0.1).t_wb_j(), Some(800.0));
        assert_eq!(at(0.3).t_rb_j(), Some(320.0));
        // Never an energy borrowed across the refused row, on either side of it.
        for h in [0.1001, 0.15, 0.2, 0.25, 0.2999] {
            assert_eq!((at(h).t_wb_j(), at(h).t_rb_j()), (None, None), "h={h}");
            assert!(!at(h).walking_available());
            assert!(t.notes_near(h).contains("phase 2a refused"), "h={h}: {}", t.notes_near(h));
        }
        assert!(at(0.1).walking_available());
        assert_eq!(t.notes_near(0.1), "");
        // A calibrated height reached by arithmetic, a rounding above the row (as 1.5 * 0.098
        // is above 0.147), is that row, though the row above it has no gait.
        assert_eq!(at(0.1 + 1e-12).t_wb_j(), Some(800.0));
        // Without the optional columns every gait applies (older files).
        let plain = table("[0.1, 0.2]", "[800, 850]", "[300, 310]", None).unwrap();
        assert!(plain.lookup(0.15).unwrap().walking_available());
        assert_eq!(plain.notes_near(0.15), "");
    }

    #[test]
    fn malformed_tables_are_clear_errors() {
        let cases: Vec<(String, &str)> = vec![
            (text("[0.1, 0.3, 0.2]", "[1, 2, 3]", "[1, 2, 3]", None), "strictly increasing"),
            (text("[0.1, 0.1]", "[1, 2]", "[1, 2]", None), "strictly increasing"),
            (text("[0.1, 0.2]", "[1, .nan]", "[1, 2]", None), "whole_body_energy_j"),
            (text("[0.1, .nan]", "[1, 2]", "[1, 2]", None), "heights_m"),
            (text("[0.1, 0.2]", "[1, 2, 3]", "[1, 2]", None), "has 3 entries"),
            (text("[0.1, 0.2]", "[1, -2]", "[1, 2]", None), ">= 0"),
            (text("[0.1, 0.2]", "[1, 2]", "[1, 2]", Some("[true]")), "rear_body_applies"),
            (text("[0.1, 0.2]", "5.0", "[1, 2]", None), "array of numbers"),
            ("/**:\n  ros__parameters:\n    other: 1\n".into(), "`heights_m` is missing"),
            ("/**: [unclosed".into(), "t.yaml"),
            (text("[]", "[]", "[]", None), "empty"),
        ];
        for (t, want) in cases {
            let e = ThresholdTable::from_yaml_str(&t, "t.yaml", "/n").unwrap_err().to_string();
            assert!(e.contains(want), "want `{want}` in `{e}` for\n{t}");
            assert!(!e.contains('\n'), "one line: {e}");
        }
        let e = ThresholdTable::from_file(Path::new("/nonexistent/thresholds.yaml"), "/n").unwrap_err().to_string();
        assert!(e.contains("/nonexistent/thresholds.yaml"), "{e}");
    }

    #[test]
    fn written_yaml_reads_back_identically() {
        let g = |e: f64| GaitEntry { energy_j: e, duration_s: e / 20.0, min_margin_m: 0.0123456789 };
        let t = ThresholdTable::new(
            "calibrate \"quoted\" run".into(),
            vec![0.1, 0.125, 0.3],
            vec![Some(g(801.123456789)), None, Some(g(900.0))],
            vec![Some(g(300.5)), None, None],
            vec![String::new(), "refused: \"phase 2a\", no pose".into(), "rear-body: n/a".into()],
            "mem",
        )
        .unwrap();
        let text = t.to_yaml("made by a test\nsecond line");
        let back = ThresholdTable::from_yaml_str(&text, "mem", "/cricket_transition").unwrap();
        assert_eq!(back, t, "{text}");
    }

    #[test]
    fn a_friction_with_its_own_table_gets_it_and_any_other_the_default() {
        let dir = std::env::temp_dir().join(format!("cricket-thresholds-by-friction-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join(BY_FRICTION_DIR)).unwrap();
        std::fs::write(dir.join(BY_FRICTION_DIR).join("mu0.60.yaml"), "").unwrap();
        assert_eq!(table_for_friction(&dir, Some(0.6)), dir.join(BY_FRICTION_DIR).join("mu0.60.yaml"));
        assert_eq!(table_for_friction(&dir, Some(0.6000001)), dir.join(BY_FRICTION_DIR).join("mu0.60.yaml"));
        assert_eq!(table_for_friction(&dir, Some(0.7)), dir.join("thresholds.yaml"));
        assert_eq!(table_for_friction(&dir, None), dir.join("thresholds.yaml"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
