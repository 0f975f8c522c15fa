//! What the two terrain maps of issue 21 share (`cricket sim rolling-study --map`,
//! `cricket decision-map`): their grid (`params/maps.yaml`), a progress bar, and CSV files
//! of one row per run read back (resume, merge) and written with the `csv` crate.
use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use serde::de::DeserializeOwned;

use super::CliError;

/// `maps` of `params/maps.yaml`.
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Maps {
    /// Friction coefficients of both maps [-].
    pub frictions: Vec<f64>,
    pub rolling: RollingGrid,
    pub decision: DecisionGrid,
}

#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollingGrid {
    /// Step heights in track heights h_t [-].
    pub heights_in_track_heights: Vec<f64>,
    /// Width each friction edge is bisected to [-].
    pub edge_resolution: f64,
}

#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DecisionGrid {
    /// Step heights in track heights h_t [-].
    pub heights_in_track_heights: Vec<f64>,
}

impl Maps {
    /// `params/maps.yaml`, checked: frictions finite and >= 0, heights finite and > 0.
    pub fn load() -> Result<Maps, CliError> {
        let m: Maps = locomotion::params::load_default("maps.yaml", "/cricket")?.section("maps")?;
        if m.frictions.is_empty() || m.frictions.iter().any(|f| !f.is_finite() || *f < 0.0) {
            return Err(CliError(format!("params/maps.yaml: maps.frictions {:?}: need finite values >= 0", m.frictions)));
        }
        for (name, hs) in [("rolling", &m.rolling.heights_in_track_heights), ("decision", &m.decision.heights_in_track_heights)] {
            check_heights(&format!("params/maps.yaml: maps.{name}.heights_in_track_heights"), hs)?;
        }
        if !(m.rolling.edge_resolution.is_finite() && m.rolling.edge_resolution > 0.0) {
            return Err(CliError(format!("params/maps.yaml: maps.rolling.edge_resolution {}: must be > 0", m.rolling.edge_resolution)));
        }
        Ok(m)
    }
}

/// Heights in track heights: at least one, each finite and > 0.
pub fn check_heights(what: &str, hs: &[f64]) -> Result<(), CliError> {
    if hs.is_empty() || hs.iter().any(|h| !h.is_finite() || *h <= 0.0) {
        return Err(CliError(format!("{what} {hs:?}: need finite step heights > 0")));
    }
    Ok(())
}

/// A progress bar over `n` runs (hidden with `quiet`).
pub fn progress(n: usize, what: &str, quiet: bool) -> Result<ProgressBar, CliError> {
    let bar = if quiet { ProgressBar::hidden() } else { ProgressBar::new(n as u64) };
    bar.set_style(
        ProgressStyle::with_template(&format!("{what} [{{bar:40}}] {{pos}}/{{len}} runs, {{elapsed}} elapsed, ~{{eta}} left"))
            .map_err(|e| CliError(e.to_string()))?
            .progress_chars("=> "),
    );
    Ok(bar)
}

/// The rows of a CSV file written by [`write_rows`] or [`append_row`]; none if it does not
/// exist. A row that does not parse (a run cut off mid-line) is an error naming its line.
pub fn read_rows<T: DeserializeOwned>(path: &Path) -> Result<Vec<T>, CliError> {
    if !path.exists() {
        return Ok(vec![]);
    }
    let mut r = csv::Reader::from_path(path).map_err(|e| CliError(format!("{}: {e}", path.display())))?;
    let mut rows = vec![];
    for (k, row) in r.deserialize().enumerate() {
        rows.push(row.map_err(|e| CliError(format!("{} row {}: {e} (delete the row to run that cell again)", path.display(), k + 1)))?);
    }
    Ok(rows)
}

fn ensure_parent(path: &Path) -> Result<(), CliError> {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => {
            std::fs::create_dir_all(d).map_err(|e| CliError(format!("cannot create {}: {e}", d.display())))
        }
        _ => Ok(()),
    }
}

/// Write `rows` to `path` (header first), replacing it.
pub fn write_rows<T: Serialize>(path: &Path, rows: &[T]) -> Result<(), CliError> {
    ensure_parent(path)?;
    let tmp = path.with_extension("csv.tmp");
    {
        let mut w = csv::Writer::from_path(&tmp).map_err(|e| CliError(format!("{}: {e}", tmp.display())))?;
        for r in rows {
            w.serialize(r).map_err(|e| CliError(format!("{}: {e}", tmp.display())))?;
        }
        w.flush().map_err(|e| CliError(format!("{}: {e}", tmp.display())))?;
    }
    // Renamed into place, so a reader (or a resumed run) never sees half a file.
    std::fs::rename(&tmp, path).map_err(|e| CliError(format!("cannot write {}: {e}", path.display())))
}

/// Append one row to `path` (with the header if the file is new or empty), flushed at once so
/// a run that is stopped keeps every finished cell.
pub fn append_row<T: Serialize>(path: &Path, row: &T) -> Result<(), CliError> {
    ensure_parent(path)?;
    let fresh = std::fs::metadata(path).map_or(true, |m| m.len() == 0);
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| CliError(format!("cannot open {}: {e}", path.display())))?;
    let mut w = csv::WriterBuilder::new().has_headers(fresh).from_writer(file);
    w.serialize(row).map_err(|e| CliError(format!("{}: {e}", path.display())))?;
    w.flush().map_err(|e| CliError(format!("{}: {e}", path.display())))
}
