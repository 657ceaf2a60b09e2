//! Applies a rule set to an analysed design: one [`Finding`] per check, each with the value
//! against the limit in display units, the utilization and the governing case; and the
//! governing case of the whole rule set for the report ([`governing_case`]).
//! A failed check is a result, not an error.
//!
//! One file per family of kinds holds their evaluation functions: [`frequency`] (f1 at the
//! design speed), [`statics`] (static deflection), [`sweep`] (peaks of the speed sweep against
//! a limit of the rule), [`en1991`] (limits from the EN 1991-2 and EN 1990 code tables) and
//! [`row`] (end rotations and joint kinks of a row of girders), [`load_effects`] (the
//! 6.4.6.5(3) comparison along the deck, capacities, and the deflection under Φ × α LM71).
//! This file dispatches on [`CheckKind`] and holds what the families share.
//!
//! Every finding carries its working ([`WorkingLine`]): each step as a formula, the formula
//! with the numbers substituted (units included) and the result, built by the same function
//! that computes the value, so the report shows what was computed, not a re-derivation. The
//! `detail` sentence stays as it was (a JSON contract).

mod en1991;
pub mod frequency;
mod load_effects;
mod row;
mod statics;
mod sweep;

pub use load_effects::{COMPARISON_CLAUSE, Comparison, ComparisonRow, comparison};

use super::kinds::{DesignField, Kind};
use super::schema::{Check, CheckKind, RuleSet};
use crate::analysis::{Analysis, AnalysisNeeds, PeakRange};
use crate::dynamics;
use crate::model::Design;
use crate::model::error::{FieldError, InputError};
use crate::units::{format_limit, format_sig, format_utilization, kmh_to_ms, ms_to_kmh};
use serde::{Deserialize, Serialize};

/// The outcome of a check, or of a design: a check is met, not met, or informative (it states
/// where the design lies and is neither a pass nor a fail). In the JSON it is written
/// `"pass"`, `"fail"` or `"info"`; every other output prints [`Status::label`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Pass,
    Fail,
    /// An informative check: reported with its value beside its reference, never counted.
    Info,
}

impl Status {
    /// "PASS", "FAIL" or "INFO", as text, Markdown, JUnit and the reports print it.
    pub fn label(self) -> &'static str {
        match self {
            Status::Pass => "PASS",
            Status::Fail => "FAIL",
            Status::Info => "INFO",
        }
    }

    /// The verdict over several statuses: a fail if any fails, else a pass (informative
    /// checks neither pass nor fail a design).
    pub fn verdict(all: impl IntoIterator<Item = Status>) -> Status {
        if all.into_iter().any(|s| s == Status::Fail) {
            Status::Fail
        } else {
            Status::Pass
        }
    }
}

/// Where a check is governed: which span, point, speed and train. Keys that do not apply are
/// left out of the JSON.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Governing {
    /// 1-based span number.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub span: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub point: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub x_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_kmh: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub train: Option<String>,
    /// A load case or other words ("span 1 loaded", "all spans loaded").
    #[serde(skip_serializing_if = "Option::is_none")]
    pub case: Option<String>,
    /// 1-based girder number in a row of girders.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub girder: Option<usize>,
    /// 1-based joint number in a row of girders (joint j between girders j and j + 1).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint: Option<usize>,
    /// Head position of the train at the governing instant, m from the start of the bridge.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head_m: Option<f64>,
}

impl Governing {
    /// One line for tables: "span 1, span1-mid, 505 km/h, HSLM-A4".
    pub fn describe(&self) -> String {
        let mut parts = vec![];
        if let Some(c) = &self.case {
            parts.push(c.clone());
        }
        if let Some(j) = self.joint {
            parts.push(format!("joint {j}"));
        }
        if let Some(g) = self.girder {
            parts.push(format!("girder {g}"));
        }
        if let Some(s) = self.span {
            parts.push(format!("span {s}"));
        }
        if let Some(p) = &self.point {
            parts.push(match self.x_m {
                Some(x) => format!("{p} (x = {} m)", format_sig(x, 5)),
                None => p.clone(),
            });
        }
        if let Some(v) = self.speed_kmh {
            parts.push(format!("{} km/h", format_sig(v, 4)));
        }
        if let Some(t) = &self.train {
            parts.push(t.clone());
        }
        if let Some(h) = self.head_m {
            parts.push(format!("head at {} m", format_sig(h, 5)));
        }
        parts.join(", ")
    }
}

/// The outcome of one check.
#[derive(Debug, Clone, Serialize)]
pub struct Finding {
    /// The check's stable code.
    pub id: String,
    pub title: String,
    pub clause: String,
    /// The check's kind, written as its name (`max_daf`).
    pub kind: Kind,
    /// Computed value, in `unit`.
    pub value: f64,
    /// The limit, in `unit`.
    pub limit: f64,
    pub unit: String,
    /// value / limit for a maximum, limit / value for a minimum: > 1 fails.
    pub utilization: f64,
    /// Whether the limit is a maximum ("max") or a minimum ("min").
    pub sense: &'static str,
    pub status: Status,
    /// An informative check: its status is [`Status::Info`], and its value, limit and
    /// utilization say where the design lies (for example f1 against EN 1991-2 Figure 6.10).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub informative: bool,
    pub governing: Governing,
    /// A sentence with the numbers, for text output and reports.
    pub detail: String,
    /// The working, step by step: formula, substituted values with units, result.
    pub working: Vec<WorkingLine>,
}

/// One step of a check's working: what is found, the formula, the formula with the numbers
/// substituted (with units) and the result (with its unit). A step that is read from the
/// analysis rather than computed by a formula says so in `formula` and leaves `substituted`
/// empty; a statement (the scope of a clause, why the modes were cut where they are) has an
/// empty `result`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorkingLine {
    /// What the step finds, e.g. "required f1".
    pub quantity: String,
    /// The formula or the source of the value, e.g. "f_req = k v / l".
    pub formula: String,
    /// The formula with the numbers in, e.g. "1.1 × 140.3 m/s / 25 m".
    pub substituted: String,
    /// The result with its unit, e.g. "6.173 Hz".
    pub result: String,
}

impl WorkingLine {
    pub(crate) fn new(quantity: &str, formula: &str, substituted: String, result: String) -> Self {
        Self {
            quantity: quantity.to_string(),
            formula: formula.to_string(),
            substituted,
            result,
        }
    }
}

/// "6.77 Hz": a quantity in a working line, four significant digits and its unit.
pub(crate) fn q(v: f64, unit: &str) -> String {
    let n = crate::units::format_value(v);
    let u = crate::units::display_unit(unit);
    if u.is_empty() { n } else { format!("{n} {u}") }
}

/// A limit in a working line, rounded in the strict direction ([`format_limit`]).
pub(crate) fn q_limit(v: f64, unit: &str, minimum: bool) -> String {
    let n = format_limit(v, minimum);
    let u = crate::units::display_unit(unit);
    if u.is_empty() { n } else { format!("{n} {u}") }
}

/// The last line of every working: the utilization and how it was formed.
fn utilization_line(m: &Measure, utilization: f64) -> WorkingLine {
    let (formula, subst) = if m.max && m.limit == 0.0 {
        (
            "u = 0 when the count is 0, else 1 + count",
            format!("count {}", format_sig(m.value, 4)),
        )
    } else if m.max {
        (
            "u = value / limit",
            format!(
                "{} / {}",
                q(m.value, m.unit),
                q_limit(m.limit, m.unit, false)
            ),
        )
    } else {
        (
            "u = limit / value",
            format!(
                "{} / {}",
                q_limit(m.limit, m.unit, true),
                q(m.value, m.unit)
            ),
        )
    };
    WorkingLine::new(
        "utilization",
        formula,
        subst,
        format_utilization(utilization),
    )
}

/// All findings for one design and rule set.
#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    pub status: Status,
    pub findings: Vec<Finding>,
    /// The EN 1991-2:2003 6.4.6.5(3) comparison along the deck, when a check of the set made
    /// it (the first one's factors), for the JSON document and the report.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub comparison: Option<Comparison>,
}

/// Evaluates every check. Speeds beyond a check's range are ignored by that check.
pub fn evaluate(rules: &RuleSet, design: &Design, analysis: &Analysis) -> Outcome {
    let comparisons = load_effects::Comparisons::for_rules(rules, design, analysis);
    let findings: Vec<Finding> = rules
        .checks
        .iter()
        .map(|c| evaluate_check(c, design, analysis, &comparisons))
        .collect();
    let status = Status::verdict(findings.iter().map(|f| f.status));
    Outcome {
        status,
        findings,
        comparison: comparisons.first(),
    }
}

/// The largest speed any check of the set needs, m/s: the sweep must reach it.
pub fn required_speed(rules: &RuleSet, design: &Design) -> f64 {
    rules
        .checks
        .iter()
        .filter_map(|c| c.kind.speed_factor())
        .map(|f| f * design.design_speed)
        .fold(0.0, f64::max)
}

/// What the rule set needs from the analysis of `design`: the speeds of [`needed_speeds`],
/// the rule set's mode cut-off and resonance refinement, and the peak refinement within each
/// check's speed range ([`peak_ranges`]). Fails, naming the design file, the
/// line of its `bridge` section and the field, when a check needs a design field the design
/// lacks (such as `bridge.type` for `max_code_damping`).
pub fn analysis_needs(rules: &RuleSet, design: &Design) -> Result<AnalysisNeeds, InputError> {
    check_design_fields(rules, design)?;
    Ok(AnalysisNeeds {
        extra_speeds: needed_speeds(rules, design),
        mode_cutoff: rules.analysis.mode_cutoff,
        resonance: rules.analysis.resonance_refinement,
        // A check's verdict must not depend on where the sweep's steps fall: its peaks are
        // refined within its own speed range.
        refine_peaks: true,
        peak_ranges: peak_ranges(rules, design),
        end_rotations: rules.checks.iter().any(|c| {
            matches!(
                c.kind,
                CheckKind::MaxEndRotation { .. } | CheckKind::MaxJointKink { .. }
            )
        }),
        // The envelope along the deck is the caller's to ask for (see `pipeline::analyze`),
        // unless a check of the set reads it (load effects, accelerations along the deck).
        deck: rules.checks.iter().any(|c| c.kind.reads_deck()),
        // The checks read the deck's per-speed extremes of acceleration alone, and only as the
        // peak over each check's speeds (`speeds_in_range`); the load effects read the
        // envelope.
        deck_per_speed: Some(vec![crate::dynamics::Quantity::Acceleration]),
        deck_per_speed_tops: Some(
            rules
                .checks
                .iter()
                .filter(|c| {
                    matches!(
                        c.kind,
                        CheckKind::MaxAcceleration { .. }
                            | CheckKind::MaxDeckAccelerationByTrack { .. }
                    )
                })
                .filter_map(|c| c.kind.speed_factor())
                .map(|factor| range_top(design, factor))
                .collect(),
        ),
    })
}

/// The quantity each check of the set reads from the sweep and its top speed (speed factor ×
/// design speed), for the peak refinement.
pub fn peak_ranges(rules: &RuleSet, design: &Design) -> Vec<PeakRange> {
    rules
        .checks
        .iter()
        .filter_map(|c| {
            Some(PeakRange {
                metric: c.kind.kind().metric()?,
                top: c.kind.speed_factor()? * design.design_speed,
            })
        })
        .collect()
}

/// Every design field some check of the set needs is present; else one located error per
/// missing field.
pub fn check_design_fields(rules: &RuleSet, design: &Design) -> Result<(), InputError> {
    let (line, column) = design
        .locations
        .iter()
        .find(|(p, _, _)| p == "bridge")
        .map(|(_, l, c)| (*l, *c))
        .unwrap_or((0, 0));
    let mut errors: Vec<FieldError> = vec![];
    for c in &rules.checks {
        for field in c.kind.required_design_fields() {
            let present = match field {
                DesignField::BridgeType => design.bridge.kind.is_some(),
                DesignField::Track => design.bridge.track.is_some(),
                DesignField::Joints => design.bridge.row.girders.len() > 1,
            };
            if !present && !errors.iter().any(|e| e.path == field.path()) {
                errors.push(FieldError {
                    path: field.path().to_string(),
                    line,
                    column,
                    message: format!(
                        "missing: check {} ({}) of rule set `{}` needs it",
                        c.code,
                        c.kind.kind(),
                        rules.id
                    ),
                    expected: Some(field.expected().to_string()),
                });
            }
        }
    }
    // `load: train` needs a train of equal cars: a list of axle forces has no load per length
    // that a uniform static load could stand for.
    for c in &rules.checks {
        if let CheckKind::StaticDeflectionRatio { load: None, .. } = c.kind
            && design.trains.iter().all(|t| t.uniform_load.is_none())
        {
            let names: Vec<&str> = design.trains.iter().map(|t| t.load.name.as_str()).collect();
            errors.push(FieldError {
                path: "train".into(),
                line,
                column,
                message: format!(
                    "check {} of rule set `{}` loads the beam with the train's load per length, but {} has no car geometry",
                    c.code,
                    rules.id,
                    names.join(", ")
                ),
                expected: Some(
                    "a train of cars (cars, car_length, car_load), or a rule with `load:` in kN/m"
                        .into(),
                ),
            });
        }
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(InputError::Invalid {
            file: design.file.clone(),
            errors,
        })
    }
}

/// Speeds the checks need evaluated exactly (the design speed times each speed factor).
pub fn needed_speeds(rules: &RuleSet, design: &Design) -> Vec<f64> {
    let mut v: Vec<f64> = rules
        .checks
        .iter()
        .filter_map(|c| c.kind.speed_factor())
        .map(|f| f * design.design_speed)
        .collect();
    v.push(design.design_speed);
    v
}

/// What an evaluation function measures: the value against the limit, in display units.
struct Measure {
    value: f64,
    limit: f64,
    unit: &'static str,
    max: bool,
    governing: Governing,
    detail: String,
    informative: bool,
    /// The steps to the value and the limit (the utilization line is added by the caller).
    working: Vec<WorkingLine>,
}

fn evaluate_check(
    c: &Check,
    design: &Design,
    a: &Analysis,
    comparisons: &load_effects::Comparisons,
) -> Finding {
    let m = measure(&c.kind, design, a, comparisons);
    let utilization = if m.max && m.limit == 0.0 {
        // A count that must be zero (trains not run): value / 0 says nothing, so a met limit
        // is 0 and each missing item adds one beyond 1, to fail and to rank by the count.
        if m.value <= 0.0 { 0.0 } else { 1.0 + m.value }
    } else if m.max {
        m.value / m.limit
    } else {
        m.limit / m.value
    };
    // A tiny tolerance keeps a value equal to its limit (to round-off) passing. A value that is
    // not a finite number (nothing to measure) never passes.
    let status = if m.informative {
        Status::Info
    } else if utilization.is_finite() && utilization <= 1.0 + 1e-9 {
        Status::Pass
    } else {
        Status::Fail
    };
    let mut working = m.working.clone();
    if utilization.is_finite() {
        working.push(utilization_line(&m, utilization));
    }
    Finding {
        id: c.code.clone(),
        title: c.title.clone(),
        clause: c.clause.clone(),
        kind: c.kind.kind(),
        value: m.value,
        limit: m.limit,
        unit: m.unit.to_string(),
        utilization,
        sense: if m.max { "max" } else { "min" },
        status,
        informative: m.informative,
        governing: m.governing,
        detail: m.detail,
        working,
    }
}

fn speeds_in_range(a: &Analysis, design: &Design, factor: f64) -> Vec<usize> {
    let top = range_top(design, factor);
    (0..a.speeds.len())
        .filter(|&i| a.speeds[i] <= top)
        .collect()
}

/// The top of a check's speed range, m/s: `factor` × the design speed, a hair above so that a
/// speed on it is in (a speed v is in the range when v <= top).
fn range_top(design: &Design, factor: f64) -> f64 {
    factor * design.design_speed * (1.0 + 1e-9)
}

/// The worst (largest) value of `f` over speeds in range, points and trains:
/// (value, speed index, point index, train index).
fn worst(
    a: &Analysis,
    idx: &[usize],
    points: usize,
    f: impl Fn(&dynamics::PointPeak, usize) -> f64,
) -> (f64, usize, usize, usize) {
    let mut best = (f64::NEG_INFINITY, 0, 0, 0);
    for &i in idx {
        for j in 0..points {
            for (t, tr) in a.trains.iter().enumerate() {
                let v = f(&tr.sweep.speeds[i].points[j], j);
                // Ties to round-off (symmetric points) keep the first found.
                if !best.0.is_finite() || v > best.0 + 1e-12 * best.0.abs() {
                    best = (v, i, j, t);
                }
            }
        }
    }
    best
}

fn governing_at(design: &Design, a: &Analysis, i: usize, j: usize, t: usize) -> Governing {
    let p = &design.points[j];
    Governing {
        span: Some(p.span + 1),
        point: Some(p.label.clone()),
        x_m: Some(p.x),
        speed_kmh: Some(ms_to_kmh(a.speeds[i])),
        train: (a.trains.len() > 1 || design.trains.len() > 1).then(|| a.trains[t].name.clone()),
        ..Governing::default()
    }
}

/// The first lines of the working of a sweep-based check: the speeds it reads and where it is
/// governed (train, point, speed).
fn sweep_lines(
    design: &Design,
    a: &Analysis,
    speed_factor: f64,
    idx: &[usize],
    i: usize,
    j: usize,
    t: usize,
) -> Vec<WorkingLine> {
    let v = design.design_speed;
    let p = &design.points[j];
    let mut where_ = format!("{} (x = {}), span {}", p.label, q(p.x, "m"), p.span + 1);
    if a.trains.len() > 1 {
        where_ = format!("{}, {where_}", a.trains[t].name);
    }
    vec![
        WorkingLine::new(
            "speeds checked",
            "v <= k × v_design, every train and evaluation point",
            format!(
                "{} × {}, {} speeds",
                format_sig(speed_factor, 4),
                q(ms_to_kmh(v), "km/h"),
                idx.len()
            ),
            format!("up to {}", q(ms_to_kmh(speed_factor * v), "km/h")),
        ),
        WorkingLine::new(
            "governing case",
            "the worst over those speeds, trains and points",
            where_,
            q(ms_to_kmh(a.speeds[i]), "km/h"),
        ),
    ]
}

/// The values behind a DAF at speed `i`, point `j`, train `t`: the peak dynamic and the peak
/// static deflection and their ratio.
fn daf_lines(a: &Analysis, i: usize, j: usize, t: usize, daf: f64) -> Vec<WorkingLine> {
    let p = &a.trains[t].sweep.speeds[i].points[j];
    vec![
        WorkingLine::new(
            "peak dynamic deflection",
            "w_dyn = max |w(x, t)| over the passage",
            String::new(),
            q(p.max_deflection * 1e3, "mm"),
        ),
        WorkingLine::new(
            "peak static deflection",
            "w_stat, the same train crawling (exact statics)",
            String::new(),
            q(p.static_deflection * 1e3, "mm"),
        ),
        WorkingLine::new(
            "dynamic amplification",
            "DAF = w_dyn / w_stat",
            format!(
                "{} / {}",
                q(p.max_deflection * 1e3, "mm"),
                q(p.static_deflection * 1e3, "mm")
            ),
            q(daf, "-"),
        ),
    ]
}

/// The governing case of a check taken at the design speed `v` (m/s) on span length `l` (m).
fn at_design_speed(v: f64, l: f64) -> Governing {
    Governing {
        speed_kmh: Some(ms_to_kmh(v)),
        case: Some(format!("l = {} m", format_sig(l, 5))),
        ..Default::default()
    }
}

fn measure(
    kind: &CheckKind,
    design: &Design,
    a: &Analysis,
    comparisons: &load_effects::Comparisons,
) -> Measure {
    match *kind {
        CheckKind::MinFirstFrequency { factor } => {
            frequency::min_first_frequency(design, a, factor)
        }
        CheckKind::MaxFrequencyRatio { limit } => frequency::max_frequency_ratio(design, a, limit),
        CheckKind::CriticalSpeedMargin { factor } => {
            frequency::critical_speed_margin(design, a, factor)
        }
        CheckKind::StaticDeflectionRatio { limit, load } => {
            statics::static_deflection(design, limit, load)
        }
        CheckKind::MaxDynamicDeflectionRatio {
            limit,
            speed_factor,
        } => sweep::max_dynamic_deflection_ratio(design, a, limit, speed_factor),
        CheckKind::MaxDaf {
            limit,
            speed_factor,
        } => sweep::max_daf(design, a, limit, speed_factor),
        CheckKind::MaxAcceleration {
            limit,
            speed_factor,
        } => sweep::max_acceleration(design, a, limit, speed_factor),
        CheckKind::MaxCodeDamping { with_interaction } => {
            en1991::code_damping(design, with_interaction)
        }
        CheckKind::FirstFrequencyLimits { required } => {
            en1991::frequency_limits(design, a, required)
        }
        CheckKind::MaxDeckAccelerationByTrack { speed_factor } => {
            en1991::deck_acceleration_by_track(design, a, speed_factor)
        }
        CheckKind::DynamicFactorEnvelope {
            maintenance,
            alpha,
            max_bending_moment,
            max_shear,
            ..
        } => load_effects::dynamic_factor_envelope(
            design,
            comparisons,
            maintenance,
            alpha,
            max_bending_moment,
            max_shear,
        ),
        CheckKind::MaxBendingMoment {
            limit,
            maintenance,
            alpha,
        } => load_effects::max_design_effect(
            design,
            comparisons,
            dynamics::Quantity::BendingMoment,
            limit,
            maintenance,
            alpha,
        ),
        CheckKind::MaxShear {
            limit,
            maintenance,
            alpha,
        } => load_effects::max_design_effect(
            design,
            comparisons,
            dynamics::Quantity::Shear,
            limit,
            maintenance,
            alpha,
        ),
        CheckKind::Lm71DeflectionRatio {
            limit,
            maintenance,
            alpha,
        } => load_effects::lm71_deflection(design, limit, maintenance, alpha),
        CheckKind::TrainSelection => en1991::train_selection(design),
        CheckKind::MaxEndRotation {
            limit,
            speed_factor,
        } => row::max_end_rotation(design, a, limit, speed_factor),
        CheckKind::MaxJointKink {
            limit,
            speed_factor,
        } => row::max_joint_kink(design, a, limit, speed_factor),
    }
}

/// A measure that cannot be made because the design lacks a field: fails, saying why.
fn missing(field: &str, unit: &'static str, max: bool) -> Measure {
    Measure {
        value: f64::NAN,
        limit: f64::NAN,
        unit,
        max,
        governing: Governing::default(),
        informative: false,
        detail: format!("`{field}` is not given in the design file, so the limit is unknown"),
        working: vec![WorkingLine::new(
            "limit",
            &format!("needs `{field}` of the design file"),
            String::new(),
            "not given: the check cannot pass".into(),
        )],
    }
}

/// The case that governs the rule set as a whole, for the report's time history: of the
/// findings of kinds that read the sweep (a [`Kind::metric`]), the one of highest utilization
/// that names a speed; returns its speed (m/s) and the index of its train in `design` (the
/// first train when the finding names none). `None` when no such finding exists.
pub fn governing_case(design: &Design, findings: &[Finding]) -> Option<(f64, usize)> {
    let f = governing_finding(findings)?;
    let train = match &f.governing.train {
        Some(name) => design.trains.iter().position(|t| &t.load.name == name)?,
        None => 0,
    };
    Some((kmh_to_ms(f.governing.speed_kmh?), train))
}

/// The finding behind [`governing_case`]: of the kinds that read the sweep, the one of
/// highest utilization that names a speed.
pub fn governing_finding(findings: &[Finding]) -> Option<&Finding> {
    findings
        .iter()
        .filter(|f| f.kind.metric().is_some() && f.governing.speed_kmh.is_some())
        .max_by(|a, b| a.utilization.total_cmp(&b.utilization))
}
