//! The machine-readable check result: one serializable document that `--format json` prints
//! and that baselines and comparisons read back. Keys are a contract (docs/json.md): add to
//! them, never rename or remove.

use crate::analysis::Analysis;
use crate::model::{Design, DocumentControl};
use crate::rules::{Governing, Outcome, RuleSet, Status};
use crate::units::ms_to_kmh;
use serde::{Deserialize, Serialize};

pub use super::cells::{printable, utilization_text};

/// Environment variable that, when set and not empty, replaces the source revision recorded at
/// build time (tests set it, so snapshots and byte-identity checks do not depend on the commit).
pub const SOURCE_REVISION_VAR: &str = "GUIDEWAY_SOURCE_REVISION";

/// The source revision guideway was built from: the git commit, `-dirty` when the tree had
/// changes, "unknown" when built without git; [`SOURCE_REVISION_VAR`] overrides it.
pub fn source_revision() -> String {
    match std::env::var(SOURCE_REVISION_VAR) {
        Ok(v) if !v.trim().is_empty() => v
            .trim()
            .chars()
            .filter(|c| !c.is_control() && !crate::sanitize::is_bidi_control(*c))
            .take(crate::sanitize::MAX_NAME_CHARS)
            .collect(),
        _ => env!("GUIDEWAY_BUILD_REVISION").to_string(),
    }
}

/// Version of the document's layout; bumped only when a key changes meaning. 2: an
/// informative check's `status` is `"info"` (it was `"pass"`).
pub const DOCUMENT_VERSION: u32 = 2;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CheckDocument {
    pub document_version: u32,
    pub guideway_version: String,
    /// The exact source revision guideway was built from (see [`source_revision`]).
    #[serde(default)]
    pub source_revision: String,
    /// "pass" or "fail" (informative checks neither pass nor fail a design).
    pub status: Status,
    pub design: DesignInfo,
    pub rules: RulesInfo,
    pub derived: DerivedOut,
    pub checks: Vec<CheckOut>,
    pub analysis: AnalysisInfo,
    /// Measured values from the design's `measurements:` beside the computed ones.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub measurements: Option<MeasurementsOut>,
    /// Changes against `--baseline`, when one was given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub baseline: Option<super::changes::Comparison>,
    /// Document control from the design's `document:` section (empty strings when absent).
    #[serde(default)]
    pub document: DocumentControl,
    /// The row of girders: end rotations per girder, kinks per joint (when the row was run).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub row: Option<super::row::RowOut>,
    /// The EN 1991-2:2003 6.4.6.5(3) comparison along the deck (design bending moment and
    /// shear per section, which side governs), when a check of the rule set made it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_effect_comparison: Option<crate::rules::evaluate::Comparison>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DesignInfo {
    pub file: String,
    pub sha256: String,
    pub project: String,
    pub spans_m: Vec<f64>,
    pub trains: Vec<String>,
    pub design_speed_kmh: f64,
    /// Inputs the design file left out, with the default value used.
    #[serde(default)]
    pub defaults: Vec<DefaultUsed>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DefaultUsed {
    pub path: String,
    pub value: String,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RulesInfo {
    pub id: String,
    pub title: String,
    pub version: String,
    pub source: String,
    /// The rule set's note (its own caveats), when it has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// What the rule set says it does not check.
    #[serde(default)]
    pub not_checked: Vec<String>,
    pub file: String,
    pub sha256: String,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DerivedOut {
    /// Natural frequencies included, Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    pub f1_hz: f64,
    /// V_cr = 2 l f1.
    pub critical_speed_kmh: f64,
    /// eta = v / (l f1) = 2 v / V_cr at the design speed (Ji et al. 2024).
    pub eta_design: f64,
    /// alpha = v / (2 l f1) at the design speed (Fryba).
    pub alpha_design: f64,
    /// The l used above, m, and why.
    pub span_length_m: f64,
    pub span_length_rule: String,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CheckOut {
    pub id: String,
    pub title: String,
    pub clause: String,
    pub kind: String,
    pub value: f64,
    pub limit: f64,
    pub unit: String,
    pub utilization: f64,
    /// "max" (value <= limit) or "min" (value >= limit).
    pub sense: String,
    /// "pass", "fail" or, for an informative check, "info".
    pub status: Status,
    pub governing: Governing,
    /// An informative check: reported, never failing the design.
    #[serde(default)]
    pub informative: bool,
    pub detail: String,
    /// The check's working, step by step (formula, substituted values, result).
    #[serde(default)]
    pub working: Vec<crate::rules::WorkingLine>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MeasurementsOut {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f1_hz: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f1_source: Option<String>,
    /// Measured damping ratio (fraction).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    pub computed_f1_hz: f64,
    /// Measured f1 / computed f1, when f1 was measured.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f1_ratio: Option<f64>,
    /// The f1 ratio lies outside `ratio_band` (present only then, as for the peaks).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub f1_outside_band: bool,
    pub peaks: Vec<crate::measured::PeakComparison>,
    /// The band [low, high] of measured / computed ratios taken as agreement.
    #[serde(default)]
    pub ratio_band: Option<[f64; 2]>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AnalysisInfo {
    pub modes: usize,
    pub damping_ratio: f64,
    pub speeds: usize,
    pub speed_from_kmh: f64,
    pub speed_to_kmh: f64,
    pub time_step_rule: String,
    /// How the sweep was refined around its response peaks (empty when it was not).
    #[serde(default)]
    pub peak_refinement: String,
    /// The envelope along the deck in display units ([`super::deck::deck_json`]), when the
    /// analysis made it (a check of the rule set reads it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deck: Option<serde_json::Value>,
}

/// Provenance of the inputs, for the document.
pub struct Sources<'a> {
    pub design_file: &'a str,
    pub design_sha256: &'a str,
    pub rules_file: &'a str,
    pub rules_sha256: &'a str,
}

impl CheckDocument {
    pub fn build(
        design: &Design,
        rules: &RuleSet,
        analysis: &Analysis,
        outcome: &Outcome,
        peaks: &[crate::measured::PeakComparison],
        sources: &Sources,
    ) -> Self {
        let d = &analysis.derived;
        CheckDocument {
            document_version: DOCUMENT_VERSION,
            guideway_version: env!("CARGO_PKG_VERSION").into(),
            source_revision: source_revision(),
            status: outcome.status,
            design: DesignInfo {
                file: sources.design_file.into(),
                sha256: sources.design_sha256.into(),
                project: design.project.name.clone(),
                spans_m: design.bridge.beam.spans.iter().map(|s| s.length).collect(),
                trains: design.trains.iter().map(|t| t.load.name.clone()).collect(),
                design_speed_kmh: crate::units::tidy(ms_to_kmh(design.design_speed)),
                defaults: design
                    .inputs
                    .iter()
                    .filter(|r| r.default)
                    .map(|r| DefaultUsed {
                        path: r.path.clone(),
                        value: r.value.clone(),
                    })
                    .collect(),
            },
            rules: RulesInfo {
                id: rules.id.clone(),
                title: rules.title.clone(),
                version: rules.version.clone(),
                source: rules.source.clone(),
                note: rules.note.clone(),
                not_checked: rules.not_checked.clone(),
                file: sources.rules_file.into(),
                sha256: sources.rules_sha256.into(),
            },
            derived: DerivedOut {
                frequencies_hz: d.frequencies_hz.clone(),
                f1_hz: d.f1_hz,
                critical_speed_kmh: ms_to_kmh(d.critical_speed_ms),
                eta_design: d.eta_design,
                alpha_design: d.alpha_design,
                span_length_m: d.span_length_m,
                span_length_rule: d.span_length_rule.clone(),
            },
            checks: outcome
                .findings
                .iter()
                .map(|f| CheckOut {
                    id: f.id.clone(),
                    title: f.title.clone(),
                    clause: f.clause.clone(),
                    kind: f.kind.name().into(),
                    value: f.value,
                    limit: f.limit,
                    unit: f.unit.clone(),
                    utilization: f.utilization,
                    sense: f.sense.into(),
                    status: f.status,
                    governing: Governing {
                        speed_kmh: f.governing.speed_kmh.map(crate::units::tidy),
                        ..f.governing.clone()
                    },
                    informative: f.informative,
                    detail: f.detail.clone(),
                    working: f.working.clone(),
                })
                .collect(),
            analysis: AnalysisInfo {
                modes: analysis.modes.len(),
                damping_ratio: design.bridge.damping,
                speeds: analysis.speeds.len(),
                speed_from_kmh: analysis
                    .speeds
                    .first()
                    .copied()
                    .map(ms_to_kmh)
                    .unwrap_or(0.0),
                speed_to_kmh: analysis
                    .speeds
                    .last()
                    .copied()
                    .map(ms_to_kmh)
                    .unwrap_or(0.0),
                time_step_rule: analysis
                    .trains
                    .first()
                    .map(|t| t.sweep.time_step_rule.clone())
                    .unwrap_or_default(),
                peak_refinement: peak_refinement(analysis),
                deck: super::deck::deck_json(analysis),
            },
            measurements: measurements(design, analysis, peaks),
            baseline: None,
            document: design.document.clone(),
            row: super::row::RowOut::build(design, analysis),
            load_effect_comparison: outcome.comparison.clone(),
        }
    }

    /// The worst utilization over the checks that can fail (informative checks and values
    /// that are not numbers are left out).
    pub fn worst_utilization(&self) -> f64 {
        self.worst().map(|c| c.utilization).unwrap_or(f64::NAN)
    }

    /// The check with the worst utilization, among those that can fail.
    pub fn worst(&self) -> Option<&CheckOut> {
        self.checks
            .iter()
            .filter(|c| !c.informative && c.utilization.is_finite())
            .max_by(|a, b| a.utilization.total_cmp(&b.utilization))
    }

    /// How a check reads in text, Markdown, JUnit and the reports: "PASS", "FAIL" or "INFO".
    pub fn label(c: &CheckOut) -> &'static str {
        c.status.label()
    }

    /// (checks that count, of them passing, informative checks): informative checks never
    /// count towards "n of n checks pass".
    pub fn counts(&self) -> (usize, usize, usize) {
        let info = self
            .checks
            .iter()
            .filter(|c| c.status == Status::Info)
            .count();
        let passed = self
            .checks
            .iter()
            .filter(|c| c.status == Status::Pass)
            .count();
        (self.checks.len() - info, passed, info)
    }

    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_else(|_| "{}".into());
        s.push('\n');
        s
    }
}

/// One sentence on the peak refinement, for the JSON and the report.
pub fn peak_refinement(a: &Analysis) -> String {
    if a.refined_peaks.is_empty() {
        return String::new();
    }
    let v: Vec<f64> = a.refined_peaks.iter().map(|s| ms_to_kmh(*s)).collect();
    let list = refined_speeds_text(&v);
    format!(
        "speeds refined around the response peaks near {} km/h (to the nearest km/h; a peak refined again in a later round is listed once), those of the whole sweep, of each check's own speed range and of the deck's envelope where a check reads it, in {} rounds, each dividing the step by {}: {} speeds evaluated in all",
        list.join(", "),
        crate::analysis::PEAK_ROUNDS,
        crate::analysis::PEAK_SUBDIVISIONS,
        a.speeds.len()
    )
}

/// The refined peak speeds (km/h) as listed: ascending, to the nearest km/h, each printed
/// speed once (each round refines again around the peaks of the last, so 236.4 and 236.45
/// both print as 236).
fn refined_speeds_text(kmh: &[f64]) -> Vec<String> {
    let mut v = kmh.to_vec();
    v.sort_by(f64::total_cmp);
    let mut list: Vec<String> = v.iter().map(|s| format!("{s:.0}")).collect();
    list.dedup();
    list
}

fn measurements(
    design: &Design,
    analysis: &Analysis,
    peaks: &[crate::measured::PeakComparison],
) -> Option<MeasurementsOut> {
    let m = &design.measurements;
    if m.f1.is_none() && m.damping.is_none() && m.peaks.is_empty() {
        return None;
    }
    let f1 = crate::measured::compare_f1(design, analysis);
    Some(MeasurementsOut {
        f1_ratio: f1.map(|c| c.ratio),
        f1_outside_band: f1.is_some_and(|c| c.outside_band),
        f1_hz: m.f1.as_ref().map(|x| x.value),
        f1_source: m.f1.as_ref().and_then(|x| x.source.clone()),
        damping_ratio: m.damping.as_ref().map(|x| x.value),
        computed_f1_hz: analysis.derived.f1_hz,
        peaks: peaks.to_vec(),
        ratio_band: Some({
            let (l, h) = m.band();
            [l, h]
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The review's "477, 477": speeds that print alike are listed once, after rounding (476.6
    /// and 477.4 differ by more than half a km/h yet both print as 477).
    #[test]
    fn refined_speeds_are_listed_once_as_printed() {
        let list = refined_speeds_text(&[477.4, 236.45, 476.6, 236.4, 505.0, 235.0]);
        assert_eq!(list, ["235", "236", "477", "505"]);
    }

    #[test]
    fn a_failing_utilization_never_reads_as_one() {
        assert_eq!(utilization_text(1.003), "1.003");
        // 0.999 passes and reads as 1.00, as in the reports: only a failure needs more digits.
        assert_eq!(utilization_text(0.999), "1.00");
        assert_eq!(utilization_text(1.00004), "1.00004");
        assert_eq!(utilization_text(1.0), "1.00");
        assert_eq!(utilization_text(0.912), "0.91");
        assert_eq!(utilization_text(f64::NAN), "n/a");
    }

    #[test]
    fn control_characters_are_not_printed() {
        assert_eq!(printable("a\u{1b}[31mb"), "a\u{fffd}[31mb");
        assert_eq!(printable("line\nnext"), "line\nnext");
    }
}
