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
use crate::analysis::{Analysis, AnalysisNeeds, PeakRange, ResonanceRefinement};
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

/// Evaluates every check. Speeds outside a check's range ([`check_range`]) are ignored by
/// that check.
pub fn evaluate(rules: &RuleSet, design: &Design, analysis: &Analysis) -> Outcome {
    let comparisons = load_effects::Comparisons::for_rules(rules, design, analysis);
    let low = lowest_speed(rules, design);
    let findings: Vec<Finding> = rules
        .checks
        .iter()
        .map(|c| evaluate_check(c, design, analysis, &comparisons, &low))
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

/// The resonance refinement of a rule set that gives none: speeds every 1 km/h within ±3 %
/// of each predicted resonance speed v = f_n d / j, j = 1 to 4 (the harmonics of EN
/// 1991-2:2003 6.4.6.2(4), eq. (6.9), λ_i = d / i, i = 1 to 4, as we read it).
pub const DEFAULT_RESONANCE_REFINEMENT: ResonanceRefinement = ResonanceRefinement {
    step: 1.0 / 3.6,
    band: 0.03,
    harmonics: 4,
};

/// Where no rule gives the lowest speed, the default lower end is this fraction of the lowest
/// predicted resonance speed f1 d / 4 (below it by the default refinement's band), rounded
/// down to a whole km/h.
pub const DEFAULT_LOWEST_FRACTION: f64 = 1.0 - DEFAULT_RESONANCE_REFINEMENT.band;

/// The lower end of every check's speed range, m/s, and where it comes from (printed in the
/// working).
#[derive(Debug, Clone, PartialEq)]
pub struct LowEnd {
    /// m/s.
    pub speed: f64,
    /// The clause of the rule set, or how the default was found, with its numbers.
    pub basis: String,
}

/// The speeds one check reads: from the rule set's lower end ([`lowest_speed`]) to its speed
/// factor × the design speed (the lower end is taken no higher than the upper one).
#[derive(Debug, Clone, PartialEq)]
pub struct CheckRange {
    /// The check's speed factor k: the upper end is k × the design speed.
    pub factor: f64,
    /// m/s.
    pub speeds: dynamics::SpeedRange,
    /// Where the lower end comes from ([`LowEnd::basis`]).
    pub from_basis: String,
}

/// f1 of the design's beam (the first girder's, for a row of girders), Hz, computed the same
/// way wherever a speed range needs it, so that every caller finds the same range.
fn first_frequency(design: &Design) -> Option<f64> {
    dynamics::compute_modes(&design.bridge.beam, &dynamics::ModeSelection::Count(1))
        .ok()
        .and_then(|m| m.frequencies_hz.first().copied())
        .filter(|f| f.is_finite() && *f > 0.0)
}

/// The lower end of every check's speed range: the rule set's `analysis.lowest_speed` (EN
/// 1991-2:2003 6.4.6.2(3): from 40 m/s) or, where it gives none (the Shanghai basis gives no
/// lowest speed), a default below the lowest predicted resonance: [`DEFAULT_LOWEST_FRACTION`]
/// of min over every regular length d of every train of f1 d / 4, rounded down to a whole km/h.
/// Where no train has a regular length no resonance is predicted, and the range starts where
/// the sweep does.
pub fn lowest_speed(rules: &RuleSet, design: &Design) -> LowEnd {
    if let Some(l) = &rules.analysis.lowest_speed {
        return LowEnd {
            speed: l.speed,
            basis: l.clause.clone(),
        };
    }
    let shortest = design
        .trains
        .iter()
        .flat_map(|t| {
            t.characteristic_lengths
                .iter()
                .map(move |(what, d)| (*d, what.as_str(), t.load.name.as_str()))
        })
        .filter(|(d, _, _)| d.is_finite() && *d > 0.0)
        .min_by(|a, b| a.0.total_cmp(&b.0));
    let from_sweep = |why: &str| LowEnd {
        speed: design.sweep.from,
        basis: format!("the sweep's start: {why} (the rule set gives no lowest speed)"),
    };
    let Some((d, what, train)) = shortest else {
        return from_sweep("no train has a regular length, so no resonance is predicted");
    };
    let Some(f1) = first_frequency(design) else {
        return from_sweep("f1 could not be computed");
    };
    let resonance = f1 * d / 4.0;
    let speed = kmh_to_ms(
        (ms_to_kmh(DEFAULT_LOWEST_FRACTION * resonance))
            .floor()
            .max(1.0),
    );
    LowEnd {
        speed,
        basis: format!(
            "{} % of the lowest predicted resonance f1 d / 4 = {} × {} / 4 = {} ({what} of {train}), rounded down to 1 km/h; the rule set gives no lowest speed",
            format_sig(DEFAULT_LOWEST_FRACTION * 100.0, 3),
            q(f1, "Hz"),
            q(d, "m"),
            q(ms_to_kmh(resonance), "km/h"),
        ),
    }
}

/// The speed range of a check of kind `kind`, when it reads speeds (it has a speed factor).
pub fn check_range(kind: &CheckKind, design: &Design, low: &LowEnd) -> Option<CheckRange> {
    let factor = kind.speed_factor()?;
    let to = factor * design.design_speed;
    Some(CheckRange {
        factor,
        speeds: dynamics::SpeedRange {
            from: low.speed.min(to),
            to,
        },
        from_basis: low.basis.clone(),
    })
}

/// Every check's speed range, in the order of the rule set's checks (`None` for a check that
/// reads no speeds).
pub fn check_ranges(rules: &RuleSet, design: &Design) -> Vec<Option<CheckRange>> {
    let low = lowest_speed(rules, design);
    rules
        .checks
        .iter()
        .map(|c| check_range(&c.kind, design, &low))
        .collect()
}

/// What the rule set needs from the analysis of `design`: the speeds of [`needed_speeds`],
/// the rule set's mode cut-off and resonance refinement, and the peak refinement within each
/// check's speed range ([`peak_ranges`]). Fails, naming the design file, the
/// line of its `bridge` section and the field, when a check needs a design field the design
/// lacks (such as `bridge.type` for `max_code_damping`).
pub fn analysis_needs(rules: &RuleSet, design: &Design) -> Result<AnalysisNeeds, InputError> {
    check_design_fields(rules, design)?;
    let ranges = check_ranges(rules, design);
    Ok(AnalysisNeeds {
        extra_speeds: needed_speeds(rules, design),
        mode_cutoff: rules.analysis.mode_cutoff,
        // Every predicted resonance inside a check's range is analysed and refined, with the
        // rule set's refinement or the default.
        resonance: Some(
            rules
                .analysis
                .resonance_refinement
                .unwrap_or(DEFAULT_RESONANCE_REFINEMENT),
        ),
        // A check's verdict must not depend on where the sweep's steps fall: its peaks are
        // refined within its own speed range.
        refine_peaks: true,
        peak_ranges: peak_ranges(rules, &ranges),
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
        deck_refine: deck_quantities(rules),
        deck_per_speed_ranges: Some(
            rules
                .checks
                .iter()
                .zip(&ranges)
                .filter(|(c, _)| {
                    matches!(
                        c.kind,
                        CheckKind::MaxAcceleration { .. }
                            | CheckKind::MaxDeckAccelerationByTrack { .. }
                    )
                })
                .filter_map(|(_, r)| r.as_ref().map(|r| r.speeds))
                .collect(),
        ),
    })
}

/// The quantities the checks of the set read along the deck: bending moment and shear for the
/// 6.4.6.5(3) comparison and its capacities, acceleration for the acceleration checks.
fn deck_quantities(rules: &RuleSet) -> Vec<dynamics::Quantity> {
    use dynamics::Quantity as Q;
    let mut out = vec![];
    for c in &rules.checks {
        let read: &[Q] = if c.kind.load_effect_factors().is_some() {
            &[Q::BendingMoment, Q::Shear]
        } else if c.kind.reads_deck() {
            &[Q::Acceleration]
        } else {
            &[]
        };
        for q in read {
            if !out.contains(q) {
                out.push(*q);
            }
        }
    }
    out
}

/// The quantity each check of the set reads from the sweep and its speeds (`ranges`, from
/// [`check_ranges`]), for the peak refinement.
pub fn peak_ranges(rules: &RuleSet, ranges: &[Option<CheckRange>]) -> Vec<PeakRange> {
    rules
        .checks
        .iter()
        .zip(ranges)
        .filter_map(|(c, r)| {
            Some(PeakRange {
                metric: c.kind.kind().metric()?,
                speeds: r.as_ref()?.speeds,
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

/// Speeds the checks need evaluated exactly: both ends of each check's speed range (the
/// design speed times its speed factor, and its lowest speed) and the design speed.
pub fn needed_speeds(rules: &RuleSet, design: &Design) -> Vec<f64> {
    let mut v: Vec<f64> = check_ranges(rules, design)
        .into_iter()
        .flatten()
        .flat_map(|r| [r.speeds.from, r.speeds.to])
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
    low: &LowEnd,
) -> Finding {
    let range = check_range(&c.kind, design, low);
    let m = measure(&c.kind, design, a, comparisons, range.as_ref());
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

/// Indices of the analysed speeds inside a check's range.
fn speeds_in_range(speeds: &[f64], range: &CheckRange) -> Vec<usize> {
    (0..speeds.len())
        .filter(|&i| range.speeds.contains(speeds[i]))
        .collect()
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

/// What a sweep-based check reads at each of its speeds, as its range line says it.
const OVER_POINTS: &str = "every train and evaluation point";

/// The first lines of the working of a sweep-based check: the speeds it reads (at `over`, what
/// it reads them at: [`OVER_POINTS`] unless it reads the deck too) and where it is governed
/// (train, point, speed).
fn sweep_lines(
    design: &Design,
    a: &Analysis,
    range: &CheckRange,
    idx: &[usize],
    (i, j, t): (usize, usize, usize),
    over: &str,
) -> Vec<WorkingLine> {
    let p = &design.points[j];
    let mut where_ = format!("{} (x = {}), span {}", p.label, q(p.x, "m"), p.span + 1);
    if a.trains.len() > 1 {
        where_ = format!("{}, {where_}", a.trains[t].name);
    }
    vec![
        range_line(design, range, idx.len(), over),
        WorkingLine::new(
            "governing case",
            "the worst over those speeds, trains and points",
            where_,
            q(ms_to_kmh(a.speeds[i]), "km/h"),
        ),
    ]
}

/// The working line that states a check's speed range, both ends with their basis, and how
/// many speeds of the analysis it read (`over`: what else it reads them at).
fn range_line(design: &Design, range: &CheckRange, count: usize, over: &str) -> WorkingLine {
    let r = &range.speeds;
    WorkingLine::new(
        "speeds checked",
        &format!(
            "v_low <= v <= k × v_design, {over}; v_low: {}",
            range.from_basis
        ),
        format!(
            "{} to {} × {}, {count} speeds",
            q(ms_to_kmh(r.from), "km/h"),
            format_sig(range.factor, 4),
            q(ms_to_kmh(design.design_speed), "km/h"),
        ),
        format!(
            "{} to {}",
            q(ms_to_kmh(r.from), "km/h"),
            q(ms_to_kmh(r.to), "km/h")
        ),
    )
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
    range: Option<&CheckRange>,
) -> Measure {
    // A kind with a speed factor has a range (`check_range`); the rest never read it.
    let unbounded = CheckRange {
        factor: f64::NAN,
        speeds: dynamics::SpeedRange::ALL,
        from_basis: String::new(),
    };
    let range = range.unwrap_or(&unbounded);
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
        CheckKind::MaxDynamicDeflectionRatio { limit, .. } => {
            sweep::max_dynamic_deflection_ratio(design, a, limit, range)
        }
        CheckKind::MaxDaf { limit, .. } => sweep::max_daf(design, a, limit, range),
        CheckKind::MaxAcceleration { limit, .. } => {
            sweep::max_acceleration(design, a, limit, range)
        }
        CheckKind::MaxCodeDamping { with_interaction } => {
            en1991::code_damping(design, with_interaction)
        }
        CheckKind::FirstFrequencyLimits { required } => {
            en1991::frequency_limits(design, a, required)
        }
        CheckKind::MaxDeckAccelerationByTrack { .. } => {
            en1991::deck_acceleration_by_track(design, a, range)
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
        CheckKind::MaxEndRotation { limit, .. } => row::max_end_rotation(design, a, limit, range),
        CheckKind::MaxJointKink { limit, .. } => row::max_joint_kink(design, a, limit, range),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::parse_design;
    use crate::rules::{builtin, parse_rules};

    fn rules(id: &str) -> RuleSet {
        let (file, text) = builtin(id).unwrap();
        parse_rules(file, text).unwrap()
    }

    fn design(train: &str) -> Design {
        let text = format!(
            "bridge: {{spans: [25 m, 25 m], mass: 18 t/m, f1: 6.77 Hz, damping: 2 %, type: prestressed concrete, track: ballasted}}\n\
             {train}\nspeeds: {{design: 505 km/h, sweep: {{from: 10 km/h, to: 606 km/h, step: 5 km/h}}}}\n"
        );
        parse_design("d.yaml", &text).unwrap()
    }

    /// The EN sets start every check's range at 40 m/s (EN 1991-2:2003 6.4.6.2(3)) and end it
    /// at 1.2 × the design speed (6.4.6.2(1)).
    #[test]
    fn an_en_range_runs_from_40_m_s_to_its_speed_factor_times_the_design_speed() {
        let d = design("train: {cars: 5, car_length: 24.768 m, car_load: 690 kN}");
        let r = rules("en-1991-2");
        let acc = r.checks.iter().position(|c| c.code == "EN-ACC").unwrap();
        let range = check_ranges(&r, &d)[acc].clone().unwrap();
        assert_eq!(range.speeds.from, 40.0);
        assert!((range.speeds.to - 1.2 * 505.0 / 3.6).abs() < 1e-9);
        assert!(
            range.from_basis.contains("6.4.6.2(3)"),
            "{}",
            range.from_basis
        );
        // Checks that read no speeds have no range.
        let damp = r.checks.iter().position(|c| c.code == "EN-DAMP").unwrap();
        assert!(check_ranges(&r, &d)[damp].is_none());
    }

    /// Without a lowest speed in the rule set (the Shanghai basis), the lower end is 97 % of
    /// min over d of f1 d / 4, rounded down to a whole km/h. By hand, f1 = 6.77 Hz: the 24.768 m
    /// car alone gives 6.77 × 24.768 / 4 = 41.92 m/s = 150.9 km/h, 97 % = 146.4, so 146 km/h;
    /// four forces per car add the 6.192 m spacing: 10.48 m/s = 37.73 km/h, 97 % = 36.6, so
    /// 36 km/h.
    #[test]
    fn the_default_lower_end_lies_below_the_lowest_predicted_resonance() {
        let r = rules("shanghai-hsm");
        let one =
            design("train: {cars: 5, car_length: 24.768 m, car_load: 690 kN, forces_per_car: 1}");
        let low = lowest_speed(&r, &one);
        assert!(
            (low.speed - 146.0 / 3.6).abs() < 1e-12,
            "{}",
            low.speed * 3.6
        );
        assert!(low.basis.contains("car length"), "{}", low.basis);
        let four =
            design("train: {cars: 5, car_length: 24.768 m, car_load: 690 kN, forces_per_car: 4}");
        let low = lowest_speed(&r, &four);
        assert!(
            (low.speed - 36.0 / 3.6).abs() < 1e-12,
            "{}",
            low.speed * 3.6
        );
        assert!(low.basis.contains("force spacing"), "{}", low.basis);
        // A list of forces has no regular length: the range starts with the sweep.
        let forces = design(
            "train: {name: two axles, forces: [{offset: 0 m, load: 200 kN}, {offset: 3 m, load: 200 kN}]}",
        );
        let low = lowest_speed(&r, &forces);
        assert_eq!(low.speed, forces.sweep.from);
        assert!(
            low.basis.contains("no train has a regular length"),
            "{}",
            low.basis
        );
    }

    /// Both ends of every range are evaluated exactly, and the refinement of a rule set without
    /// one is the default (1 km/h, ±3 %, j = 1 to 4).
    #[test]
    fn both_ends_are_analysed_and_the_default_refinement_applies() {
        let r = rules("shanghai-hsm");
        let d =
            design("train: {cars: 5, car_length: 24.768 m, car_load: 690 kN, forces_per_car: 4}");
        let needs = analysis_needs(&r, &d).unwrap();
        for v in [36.0 / 3.6, 505.0 / 3.6] {
            assert!(
                needs.extra_speeds.iter().any(|s| (s - v).abs() < 1e-9),
                "{} km/h not in {:?}",
                v * 3.6,
                needs.extra_speeds
            );
        }
        assert_eq!(needs.resonance, Some(DEFAULT_RESONANCE_REFINEMENT));
        assert_eq!(DEFAULT_RESONANCE_REFINEMENT.harmonics, 4);
        assert!(
            needs
                .peak_ranges
                .iter()
                .all(|p| p.speeds.from == 36.0 / 3.6)
        );
    }
}
