//! The result of comparing a check result with a baseline: what changed per check. Data only,
//! so that the check document can carry it ([`super::document`]) and [`super::baseline`] can
//! compute it from the document without the two depending on each other.

use crate::rules::Status;
use serde::{Deserialize, Serialize};

/// The change of one check against the baseline.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CheckChange {
    pub id: String,
    /// Unit of the values ("-" for dimensionless ones).
    #[serde(default)]
    pub unit: String,
    /// None when the check is new (not in the baseline).
    pub old_value: Option<f64>,
    pub new_value: f64,
    pub delta_value: Option<f64>,
    pub old_utilization: Option<f64>,
    pub new_utilization: f64,
    pub delta_utilization: Option<f64>,
    pub old_status: Option<Status>,
    pub new_status: Status,
    /// The utilization rose by more than the tolerance.
    pub worse: bool,
}

/// All changes against a baseline.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Comparison {
    pub baseline_file: String,
    pub baseline_sha256: String,
    /// Absolute utilization increase above which a check counts as worse.
    pub tolerance: f64,
    pub changes: Vec<CheckChange>,
    /// Checks in the baseline that the new result no longer has.
    pub removed: Vec<String>,
    /// Number of checks that got worse beyond the tolerance.
    pub regressions: usize,
}
