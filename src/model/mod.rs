//! The design file: a raw serde mirror of the YAML ([`raw`]), then a validated, typed model
//! ([`Design`]). After validation nothing downstream sees a negative span or a missing mass.
//!
//! This module parses text it is given; reading the file from disk is the caller's business.

pub mod error;
pub mod library;
pub mod raw;
pub mod validate;

pub use error::{FieldError, InputError};
pub use validate::{TrainFileLoader, parse_design, parse_design_with};

use crate::dynamics::{Beam, LoadTrain, ModeSelection, SolverOptions};
use serde::Serialize;

/// A validated design: everything the analysis needs, in SI units.
#[derive(Debug, Clone)]
pub struct Design {
    pub project: Project,
    pub bridge: Bridge,
    pub modes: ModeSelection,
    pub points: Vec<EvalPoint>,
    pub trains: Vec<TrainSpec>,
    /// Design (line) speed, m/s.
    pub design_speed: f64,
    pub sweep: Sweep,
    /// The rule set the file names (`shanghai-hsm` or a path), if any.
    pub rules: Option<String>,
    pub solver: SolverOptions,
    pub measurements: Measurements,
    /// Document control from the optional `document:` section (all empty when absent).
    pub document: DocumentControl,
    /// Every input as interpreted, with its unit, defaults marked: for the report.
    pub inputs: Vec<InputRow>,
    /// (field path, line, column) of every quantity read, for errors found after validation.
    pub locations: Vec<(String, u64, u64)>,
    /// The file name used in messages.
    pub file: String,
}

impl Design {
    /// The first recorded (path, line, column) of the field `prefix` or of a field below it
    /// (`bridge.modes` finds `bridge.modes.max_frequency`); `None` when it is not in the file.
    pub fn location_of(&self, prefix: &str) -> Option<(&str, u64, u64)> {
        self.locations
            .iter()
            .find(|(p, ..)| {
                p.strip_prefix(prefix)
                    .is_some_and(|rest| rest.is_empty() || rest.starts_with(['.', '[']))
            })
            .map(|(p, l, c)| (p.as_str(), *l, *c))
    }

    /// A located error about one field of this design, for problems found after validation
    /// (for example a sweep that does not reach the speed a rule needs).
    pub fn field_error(&self, path: &str, message: String, expected: Option<String>) -> InputError {
        let (line, column) = self
            .locations
            .iter()
            .find(|(p, _, _)| p == path)
            .map(|(_, l, c)| (*l, *c))
            .unwrap_or((0, 0));
        InputError::Invalid {
            file: self.file.clone(),
            errors: vec![FieldError {
                path: path.to_string(),
                line,
                column,
                message,
                expected,
            }],
        }
    }
}

#[derive(Debug, Clone, Default)]
pub struct Project {
    pub name: String,
    pub id: Option<String>,
    pub description: Option<String>,
    pub engineer: Option<String>,
}

/// Document control of the calculation report (the design file's `document:` section): printed,
/// never analysed. Empty strings stand for fields left out, shown as blanks to fill in.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DocumentControl {
    pub number: String,
    pub revision: String,
    pub client: String,
    pub structure: String,
    pub stage: String,
    pub prepared: Signature,
    pub checked: Signature,
    pub approved: Signature,
    pub history: Vec<Revision>,
}

/// Who signed one role of the document, and when (both blank when not given).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Signature {
    pub name: String,
    pub date: String,
}

/// One row of the revision history.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Revision {
    pub revision: String,
    pub date: String,
    pub description: String,
}

#[derive(Debug, Clone)]
pub struct Bridge {
    pub name: Option<String>,
    pub beam: Beam,
    /// f1 as given in the file, Hz; EI was derived from it.
    pub f1_given: Option<f64>,
    /// `bridge.type`, for code damping values (EN 1991-2 Table 6.6).
    pub kind: Option<BridgeType>,
    /// `bridge.track`, for deck acceleration limits (EN 1990 A2.4.4.2.1).
    pub track: Option<TrackType>,
    /// `bridge.damping`: the modal damping ratio applied to every mode (fraction, 0.02 = 2 %).
    pub damping: f64,
    /// The girders in a row (`bridge.girders`); one girder, `beam` with `damping`, for
    /// `bridge.spans`. `beam`, `damping` and the evaluation points are the first girder's.
    pub row: crate::dynamics::Row,
}

/// Bridge construction type (EN 1991-2 Table 6.6) and track form (EN 1990 A2.4.4.2.1): one
/// vocabulary each, defined beside the code tables that use them.
pub use crate::codes::en1991_2::{BridgeType, TrackType};

/// A point where the response is recorded.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvalPoint {
    /// Short label used in tables and CSV (`span1-mid`).
    pub label: String,
    /// Distance from the left abutment, m.
    pub x: f64,
    /// 0-based index of the span that holds the point.
    pub span: usize,
}

/// A train as analysed, with what the rules and the report need to know about it.
#[derive(Debug, Clone)]
pub struct TrainSpec {
    pub load: LoadTrain,
    /// How the train was described, for the report ("5 cars × 24.768 m, 690 kN, 4 forces/car").
    pub description: String,
    /// Regular lengths of the train (name, m) whose passing frequencies v/L can excite the beam.
    pub characteristic_lengths: Vec<(String, f64)>,
    /// Uniform static live load equivalent to the train (car load / car length), N/m, when the
    /// train is made of equal cars.
    pub uniform_load: Option<f64>,
}

/// The speed sweep, m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sweep {
    pub from: f64,
    pub to: f64,
    pub step: f64,
}

impl Sweep {
    /// The sweep speeds from `from` to `to` inclusive (m/s): the grid `from + i step` up to
    /// `to`, and `to` itself when it falls off the grid.
    pub fn speeds(&self) -> Vec<f64> {
        let n = self.grid_steps() as usize;
        let mut v: Vec<f64> = (0..=n).map(|i| self.from + i as f64 * self.step).collect();
        if let Some(last) = v.last()
            && self.end_off_grid(*last)
        {
            v.push(self.to);
        }
        v
    }

    /// How many speeds [`Self::speeds`] gives, counted the same way without building them
    /// (so that a sweep of a billion speeds is refused, not allocated); saturates at
    /// `usize::MAX`.
    pub fn count(&self) -> usize {
        let n = self.grid_steps();
        if n.is_nan() || n >= 1e15 {
            return usize::MAX;
        }
        let last = self.from + n * self.step;
        n as usize + 1 + usize::from(self.end_off_grid(last))
    }

    /// Whole steps from `from` to `to` (a hair of round-off allowed), as a float.
    fn grid_steps(&self) -> f64 {
        ((self.to - self.from) / self.step + 1e-9).floor()
    }

    /// Whether `to` lies beyond the grid's `last` speed, and so is a speed of its own.
    fn end_off_grid(&self, last: f64) -> bool {
        (self.to - last) > 1e-9 * self.to.abs().max(1.0)
    }
}

#[derive(Debug, Clone, Default)]
pub struct Measurements {
    /// Measured first natural frequency, Hz, with its source.
    pub f1: Option<Measured>,
    /// Measured damping ratio (fraction) with its source.
    pub damping: Option<Measured>,
    pub peaks: Vec<MeasuredPeak>,
    /// The band (low, high) of measured / computed ratios taken as agreement, as the design
    /// file gives it; `None`: [`DEFAULT_RATIO_BAND`].
    pub ratio_band: Option<(f64, f64)>,
}

/// The measured / computed ratios taken as agreement when the design file sets no
/// `measurements.ratio_band`: 0.8 to 1.25 (a factor of 1.25 either way).
pub const DEFAULT_RATIO_BAND: (f64, f64) = (0.8, 1.25);

impl Measurements {
    /// The band of measured / computed ratios taken as agreement.
    pub fn band(&self) -> (f64, f64) {
        self.ratio_band.unwrap_or(DEFAULT_RATIO_BAND)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measured {
    pub value: f64,
    pub source: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeasuredPeak {
    /// m/s
    pub speed: f64,
    /// Evaluation point index the measurement belongs to.
    pub point: usize,
    /// Peak deflection, m.
    pub deflection: Option<f64>,
    /// Peak acceleration, m/s².
    pub acceleration: Option<f64>,
    pub source: Option<String>,
    /// Path of a time-history CSV, as written in the file.
    pub history: Option<String>,
}

/// One interpreted input for the report's inputs table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputRow {
    pub path: String,
    pub value: String,
    pub default: bool,
}
