//! The check pipeline, for any caller (the command line, a binding, a server): read a design
//! with what it names ([`load`]), run the analysis the rule set needs, evaluate the rules and
//! the measured data, and build the result document ([`check`] -> [`Checked`]). Every number
//! of the verdict is computed here once; renderings and reports only re-shape it.
//!
//! Reading input files is done here ([`load`]); nothing here writes a file or prints. Progress
//! goes through [`Progress`], which the caller implements (or `&()` for none).

pub mod load;
pub mod read;

pub use crate::analysis::Progress;
pub use load::{
    Base, Loaded, LoadedDesign, LoadedRules, MeasuredHistory, PathPolicy, RulesSource, load,
    load_base, load_variant, read_text, sha256_hex,
};

use crate::analysis::{self, Analysis};
use crate::dynamics::{AnalysisError, Passage};
use crate::format::CheckDocument;
use crate::format::document::Sources;
use crate::measured::{self, PeakComparison};
use crate::model::{Design, InputError};
use crate::rules::{self, Outcome, RuleSet, Status};
use crate::units::{format_sig, ms_to_kmh};

/// Why a check stopped without a verdict.
#[derive(Debug, thiserror::Error)]
pub enum CheckError {
    /// A design, trains, history or rules file is unreadable or invalid.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The engine failed where no input could cause it: guideway's own failure.
    #[error("analysis failed: {0}")]
    Analysis(#[from] AnalysisError),
    /// The input asks for what guideway refuses (no rule set named, an analysis too large).
    #[error("{message}")]
    Refused {
        message: String,
        hint: Option<String>,
    },
}

/// Everything a check produced, for the callers that build on it (reports, comparisons).
#[derive(Debug, Clone)]
pub struct Checked {
    pub design: LoadedDesign,
    pub rules: LoadedRules,
    /// Every file read for this check (see [`Loaded::files`]).
    pub files: Vec<std::path::PathBuf>,
    pub analysis: Analysis,
    /// The verdict: the rules' findings, with the measured-f1 findings added.
    pub outcome: Outcome,
    /// Measured peaks beside the computed ones.
    pub peaks: Vec<PeakComparison>,
    pub document: CheckDocument,
}

/// One measured history with the computed passage it is laid over.
#[derive(Debug, Clone)]
pub struct MeasuredPassage<'a> {
    pub history: &'a MeasuredHistory,
    /// Evaluation point index of the measured peak.
    pub point: usize,
    /// Name of the train whose computed peak the comparison shows at the measured speed.
    pub train: String,
    pub passage: Passage,
}

/// Analyses and evaluates a loaded design against its rule set. The envelope along the deck
/// ([`Analysis::deck`]) is computed when a check of the rule set reads it (the 6.4.6.5(3)
/// load-effect comparison, capacities, the peak accelerations along the deck): it costs far
/// more than the named points.
/// `loaded.rules` must be set (load with [`RulesSource::Design`] or [`RulesSource::Given`]).
pub fn check(loaded: Loaded, progress: &dyn Progress) -> Result<Checked, CheckError> {
    check_with(loaded, progress, false)
}

/// [`check`], enveloping the deck also when `deck` is set.
pub fn check_with(
    loaded: Loaded,
    progress: &dyn Progress,
    deck: bool,
) -> Result<Checked, CheckError> {
    let Loaded {
        design,
        rules,
        files,
    } = loaded;
    let Some(rules) = rules else {
        return Err(CheckError::Refused {
            message: format!("{}: no rule set is named", design.path.display()),
            hint: Some(format!(
                "add `rules: shanghai-hsm` to the design file or pass --rules ID|PATH (shipped: {})",
                rules::builtin_ids().join(", ")
            )),
        });
    };
    let mut design = design;
    default_sweep_covers(&mut design.design, &rules.rules);
    check_sweep_covers(&design.design, &rules.rules)?;
    let every = crate::dynamics::EnvelopeOptions::all_per_speed().per_speed;
    let deck = deck.then_some(every.as_slice());
    let analysis = analyze_with_deck(&design.design, Some(&rules.rules), progress, deck)?;
    let mut outcome = rules::evaluate(&rules.rules, &design.design, &analysis);
    // A measured f1 is checked against the same requirements as the computed one.
    let measured = measured::measured_frequency_findings(&rules.rules, &design.design, &analysis);
    if !measured.is_empty() {
        outcome.findings.extend(measured);
        outcome.status = if outcome.findings.iter().all(|f| f.status == Status::Pass) {
            Status::Pass
        } else {
            Status::Fail
        };
    }
    let peaks = measured::compare_peaks(&design.design, &analysis);
    let document = CheckDocument::build(
        &design.design,
        &rules.rules,
        &analysis,
        &outcome,
        &peaks,
        &Sources {
            design_file: &design.path.display().to_string(),
            design_sha256: &design.sha256,
            rules_file: &rules.file,
            rules_sha256: &rules.sha256,
        },
    );
    Ok(Checked {
        design,
        rules,
        files,
        analysis,
        outcome,
        peaks,
        document,
    })
}

impl Checked {
    /// The speed (m/s), train index and full time history of the case that governs among the
    /// sweep-based checks, for a report's figure; `None` when no such check names a speed.
    pub fn governing_passage(&self) -> Result<Option<(f64, usize, Passage)>, CheckError> {
        let d = &self.design.design;
        let Some((speed, train)) = crate::rules::governing_case(d, &self.outcome.findings) else {
            return Ok(None);
        };
        let p = analysis::passage_at(d, &self.analysis, train, speed)?;
        Ok(Some((speed, train, p)))
    }

    /// Each measured history with the computed passage at its measured speed, for the train
    /// whose computed peak the comparison shows there.
    pub fn measured_passages(&self) -> Result<Vec<MeasuredPassage<'_>>, CheckError> {
        let d = &self.design.design;
        let a = &self.analysis;
        let mut out = vec![];
        for h in &self.design.histories {
            let m = &d.measurements.peaks[h.peak];
            let Some(i) = analysis::nearest_speed(&a.speeds, m.speed) else {
                continue;
            };
            let (train, _) = a.envelope(i, m.point, |r| r.max_deflection);
            out.push(MeasuredPassage {
                history: h,
                point: m.point,
                train: a
                    .trains
                    .get(train)
                    .map(|t| t.name.clone())
                    .unwrap_or_default(),
                passage: analysis::passage_at(d, a, train, m.speed)?,
            });
        }
        Ok(out)
    }
}

/// A sweep the design file leaves to its default (from 10 km/h) starts no higher than the
/// lowest speed any check reads, so that a design without `speeds.sweep` is never refused for
/// it; the inputs table says where it starts and why.
pub fn default_sweep_covers(design: &mut Design, rules: &RuleSet) {
    let defaulted = design
        .inputs
        .iter()
        .any(|r| r.path == "speeds.sweep" && r.default);
    let low = rules::evaluate::check_ranges(rules, design)
        .into_iter()
        .flatten()
        .map(|r| r.speeds.from)
        .fold(f64::INFINITY, f64::min);
    if !defaulted || low >= design.sweep.from {
        return;
    }
    design.sweep.from = low;
    let text = format!(
        "from {} km/h (the lowest speed a check of rule set `{}` reads) to {} km/h (1.2 × design) step {} km/h",
        format_sig(ms_to_kmh(low), 5),
        rules.id,
        format_sig(ms_to_kmh(design.sweep.to), 5),
        format_sig(ms_to_kmh(design.sweep.step), 5),
    );
    for r in design
        .inputs
        .iter_mut()
        .filter(|r| r.path == "speeds.sweep")
    {
        r.value = text.clone();
    }
}

/// The sweep must cover every check's speed range, both ends: a sweep that starts above a
/// check's lowest speed, or ends below its highest, leaves speeds out that could govern it.
/// Refused as an input error located at `speeds.sweep.from` or `.to` (both when both fall
/// short), naming the checks and the speeds left out.
pub fn check_sweep_covers(design: &Design, rules: &RuleSet) -> Result<(), CheckError> {
    let ranges = rules::evaluate::check_ranges(rules, design);
    let kmh = |v: f64| format_sig(ms_to_kmh(v), 5);
    let checks = rules.checks.iter().zip(&ranges);
    let mut errors = vec![];
    // The lower end: the highest lowest speed any check needs covered is the sweep's bound.
    let short_below: Vec<(&str, f64, &str)> = checks
        .clone()
        .filter_map(|(c, r)| r.as_ref().map(|r| (c.code.as_str(), r)))
        .filter(|(_, r)| design.sweep.from > r.speeds.from * (1.0 + 1e-9))
        .map(|(code, r)| (code, r.speeds.from, r.from_basis.as_str()))
        .collect();
    if let Some(&(_, need, basis)) = short_below.iter().min_by(|a, b| a.1.total_cmp(&b.1)) {
        let codes: Vec<&str> = short_below.iter().map(|c| c.0).collect();
        errors.push(field_error(
            design,
            "speeds.sweep.from",
            format!(
                "the sweep starts at {} km/h, but {} {} of rule set `{}` {} speeds from {} km/h: {} to {} km/h is left out",
                kmh(design.sweep.from),
                if codes.len() > 1 { "checks" } else { "check" },
                codes.join(", "),
                rules.id,
                if codes.len() > 1 { "read" } else { "reads" },
                kmh(need),
                kmh(need),
                kmh(design.sweep.from),
            ),
            Some(format!(
                "`from` of at most {} km/h (the lowest speed: {basis})",
                kmh(need)
            )),
        ));
    }
    let need = rules::evaluate::required_speed(rules, design);
    if need > design.sweep.to * (1.0 + 1e-9) {
        let codes: Vec<&str> = checks
            .filter(|(_, r)| {
                r.as_ref()
                    .is_some_and(|r| r.speeds.to > design.sweep.to * (1.0 + 1e-9))
            })
            .map(|(c, _)| c.code.as_str())
            .collect();
        errors.push(field_error(
            design,
            "speeds.sweep.to",
            format!(
                "the sweep ends at {} km/h, but rule set `{}` looks at speeds up to {} km/h ({} {}): {} to {} km/h is left out",
                kmh(design.sweep.to),
                rules.id,
                kmh(need),
                if codes.len() > 1 { "checks" } else { "check" },
                codes.join(", "),
                kmh(design.sweep.to),
                kmh(need),
            ),
            Some(format!("`to` of at least {} km/h", kmh(need))),
        ));
    }
    if errors.is_empty() {
        return Ok(());
    }
    Err(crate::model::error::InputError::Invalid {
        file: design.file.clone(),
        errors,
    }
    .into())
}

/// One located error at a field of the design file.
fn field_error(
    design: &Design,
    path: &str,
    message: String,
    expected: Option<String>,
) -> crate::model::error::FieldError {
    let (line, column) = design
        .location_of(path)
        .map_or((0, 0), |(_, line, column)| (line, column));
    crate::model::error::FieldError {
        path: path.to_string(),
        line,
        column,
        message,
        expected,
    }
}

/// Runs the analysis over the sweep plus what the rules need (speeds, mode cut-off, resonance
/// refinement) and the measured speeds, with the envelope along the deck when a check reads
/// it; a design field a check needs but the design lacks is an input error.
pub fn analyze(
    design: &Design,
    rules: Option<&RuleSet>,
    progress: &dyn Progress,
) -> Result<Analysis, CheckError> {
    analyze_with_deck(design, rules, progress, None)
}

/// [`analyze`], with the envelope along the deck when `deck` is given (or the rules need it),
/// keeping per speed the extremes over the deck of the quantities `deck` names (those a
/// command prints per speed; none for one that prints the envelope alone).
pub fn analyze_with_deck(
    design: &Design,
    rules: Option<&RuleSet>,
    progress: &dyn Progress,
    deck: Option<&[crate::dynamics::Quantity]>,
) -> Result<Analysis, CheckError> {
    let mut needs = match rules {
        Some(r) => rules::evaluate::analysis_needs(r, design)?,
        None => analysis::AnalysisNeeds::default(),
    };
    // Measured peaks are compared at their own speeds.
    needs.extra_speeds.extend(measured::measured_speeds(design));
    // The envelope along the deck, when the caller asks for it beyond the rules' needs, with
    // the caller's quantities per speed, every speed.
    if let Some(quantities) = deck {
        needs.deck = true;
        needs.deck_per_speed = Some(quantities.to_vec());
        needs.deck_per_speed_ranges = None;
    }
    analysis::analyze_with_progress(design, &needs, progress)
        .map_err(|e| analysis_error(design, rules, e))
}

/// An engine error is guideway's own failure only where no input could cause it; the rest are
/// designs that ask for what the engine refuses to do (too many time steps, too many finite
/// elements, a load table too large). Those can only be judged once the modes and speeds are
/// known, after validation, so they are input errors located at the design field that drives
/// them, naming the other fields they follow from and, where it adds modes, the rule set's
/// `analysis.mode_cutoff` with its line in the rules file.
fn analysis_error(design: &Design, rules: Option<&RuleSet>, e: AnalysisError) -> CheckError {
    use AnalysisError as A;
    let beam = if design.location_of("bridge.girders").is_some() {
        "bridge.girders"
    } else {
        "bridge.spans"
    };
    let train = if design.location_of("trains").is_some() {
        "trains"
    } else {
        "train"
    };
    let longest_train = design
        .trains
        .iter()
        .map(|t| t.load.length())
        .fold(0.0, f64::max);
    // (the fields in order of how much they drive it: the first is where the error points;
    // whether a rule set's mode cut-off counts; what would be accepted)
    let (fields, cutoff, expected): (Vec<&str>, bool, &str) = match &e {
        A::EigenSolveFailed { .. }
        | A::ModesDoNotMatchBeam { .. }
        | A::InvalidElementCount { .. }
        | A::EmptyDamping => return CheckError::Analysis(e),
        A::LoadTableTooLarge { .. } if longest_train > design.bridge.row.length() => (
            vec![train, beam, "bridge.modes"],
            true,
            "a shorter train or bridge, or fewer modes",
        ),
        A::LoadTableTooLarge { .. } => (
            vec![beam, train, "bridge.modes"],
            true,
            "a shorter bridge or train, or fewer modes",
        ),
        A::InvalidModeSelection { .. } | A::TooFewModes { .. } => (
            vec!["bridge.modes", beam],
            true,
            "fewer or shorter spans, or fewer modes",
        ),
        A::TooManySteps { .. } | A::RecordTooLong { .. } => (
            vec![
                "speeds.sweep.from",
                "speeds.design",
                "analysis.time_step",
                "bridge.modes",
                beam,
                train,
            ],
            true,
            "a higher slowest speed, a larger time step, fewer modes, or a shorter bridge or train",
        ),
        A::CrawlTooLarge { .. } => (
            vec![train, beam, "bridge.evaluation_points"],
            false,
            "a shorter train or bridge, or fewer forces",
        ),
        _ => (
            vec!["bridge", train],
            false,
            "check f1 or EI, the spans and the train",
        ),
    };
    // The error points at the first of the fields the file gives (a default has no place).
    let primary = fields
        .iter()
        .copied()
        .find(|f| design.location_of(f).is_some())
        .unwrap_or("bridge");
    let (line, column) = design
        .location_of(primary)
        .map(|(_, l, c)| (l, c))
        .unwrap_or((0, 0));
    let mut from: Vec<String> = vec![format!("`{primary}`")];
    from.extend(
        fields
            .iter()
            .filter(|f| **f != primary)
            .map(|f| match design.location_of(f) {
                Some((_, l, c)) => format!("`{f}` (line {l}, column {c})"),
                None => format!("`{f}` (its default)"),
            }),
    );
    if cutoff && let Some((file, l, c)) = rules.and_then(|r| r.analysis.mode_cutoff_at.as_ref()) {
        from.push(format!(
            "the rule set's `analysis.mode_cutoff` ({file}:{l}:{c})"
        ));
    }
    CheckError::Input(InputError::Invalid {
        file: design.file.clone(),
        errors: vec![crate::model::FieldError {
            path: primary.to_string(),
            line,
            column,
            message: format!("the analysis is refused: {e}; it follows from {}", {
                let last = from.pop().unwrap_or_default();
                if from.is_empty() {
                    last
                } else {
                    format!("{} and {last}", from.join(", "))
                }
            }),
            expected: Some(expected.to_string()),
        }],
    })
}
