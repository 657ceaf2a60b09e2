//! The rules file: a raw serde mirror (unknown keys rejected, every value located), then a
//! validated [`RuleSet`] whose checks each hold one [`CheckKind`] with its parameters. Which
//! parameters a kind takes is read from the kind table ([`super::kinds::KINDS`]).

use super::kinds::{DesignField, Kind};
use crate::analysis::{ModeCutoff, ResonanceRefinement};
use crate::codes::en1991_2::Maintenance;
use crate::model::error::{Errors, InputError};
use crate::model::raw::{S, Scalar};
use crate::units::{self, Dimension};
use serde::{Deserialize, Serialize};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRuleSet {
    id: S<String>,
    title: S<String>,
    version: S<Scalar>,
    source: S<String>,
    note: Option<S<String>>,
    /// What the rule set does not check, one item each, as its source says.
    not_checked: Option<S<Vec<S<String>>>>,
    analysis: Option<S<RawNeeds>>,
    checks: S<Vec<S<RawCheck>>>,
}

/// What the rule set asks of the analysis (the `analysis:` section of a rules file).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawNeeds {
    /// `en-1991-2` (max of 30 Hz, 1.5 f1, f3) or a frequency.
    mode_cutoff: Option<S<Scalar>>,
    resonance_refinement: Option<S<RawRefinement>>,
    lowest_speed: Option<S<RawLowestSpeed>>,
}

/// The lowest speed of every check's speed range and the clause that sets it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLowestSpeed {
    speed: S<Scalar>,
    clause: S<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRefinement {
    step: S<Scalar>,
    band: S<Scalar>,
    harmonics: S<Scalar>,
}

/// One check as written. Parameters that a kind does not take are rejected in validation.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCheck {
    code: S<String>,
    title: S<String>,
    clause: S<String>,
    kind: S<String>,
    source: Option<S<String>>,
    note: Option<S<String>>,
    limit: Option<S<Scalar>>,
    factor: Option<S<Scalar>>,
    load: Option<S<Scalar>>,
    speed_factor: Option<S<Scalar>>,
    with_interaction: Option<S<bool>>,
    required: Option<S<bool>>,
    maintenance: Option<S<String>>,
    alpha: Option<S<Scalar>>,
    max_bending_moment: Option<S<Scalar>>,
    max_shear: Option<S<Scalar>>,
}

/// A validated rule set.
#[derive(Debug, Clone, Serialize)]
pub struct RuleSet {
    pub id: String,
    pub title: String,
    pub version: String,
    pub source: String,
    pub note: Option<String>,
    /// What the rule set does not check (the `not_checked:` list; empty when absent), printed
    /// beside the verdict so a pass is not read as more than it is.
    pub not_checked: Vec<String>,
    /// What the checks need from the analysis beyond the design file.
    pub analysis: RuleNeeds,
    pub checks: Vec<Check>,
}

/// The `analysis:` section of a rules file: a mode cut-off and a resonance refinement of the
/// speeds (both off when absent).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct RuleNeeds {
    pub mode_cutoff: Option<ModeCutoff>,
    /// (rules file, line, column) of `analysis.mode_cutoff`, for a refusal it causes after
    /// validation (a mesh or a load table too large for the design).
    #[serde(skip)]
    pub mode_cutoff_at: Option<(String, u64, u64)>,
    pub resonance_refinement: Option<ResonanceRefinement>,
    /// The lowest speed of every check's speed range, with its clause; `None`: the stated
    /// default below the lowest predicted resonance ([`crate::rules::evaluate::lowest_speed`]).
    pub lowest_speed: Option<LowestSpeed>,
}

/// A speed range's lower end given by the rule set (`analysis.lowest_speed`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LowestSpeed {
    /// m/s.
    pub speed: f64,
    /// The clause that sets it, as printed in the working.
    pub clause: String,
}

/// One check of a rule set.
#[derive(Debug, Clone, Serialize)]
pub struct Check {
    /// Stable code such as `SHM-F1`: unique within the set.
    pub code: String,
    pub title: String,
    /// The clause or source the limit comes from.
    pub clause: String,
    pub source: Option<String>,
    pub note: Option<String>,
    pub kind: CheckKind,
}

/// A check kind with its typed parameters, one variant per row of the kind table (its name,
/// parameters and figure are there: [`CheckKind::kind`]). Limits are in SI units. Serialized
/// with its name under `kind` (the same as the table's: a test holds them together).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CheckKind {
    /// f1 >= factor × v / l at the design speed (l = the longest span).
    MinFirstFrequency { factor: f64 },
    /// eta = v / (l f1) at the design speed <= limit.
    MaxFrequencyRatio { limit: f64 },
    /// V_cr = 2 l f1 >= factor × design speed.
    CriticalSpeedMargin { factor: f64 },
    /// Static deflection under a uniform load, worst of each span loaded alone and all spans
    /// loaded, <= span / limit. `load` None: the train's car load / car length.
    StaticDeflectionRatio { limit: f64, load: Option<f64> },
    /// Peak dynamic deflection over the sweep <= span / limit at every point.
    MaxDynamicDeflectionRatio { limit: f64, speed_factor: f64 },
    /// Peak DAF over the sweep <= limit.
    MaxDaf { limit: f64, speed_factor: f64 },
    /// Peak deck acceleration over the sweep <= limit (m/s²).
    MaxAcceleration { limit: f64, speed_factor: f64 },
    /// Damping ratio used <= the EN 1991-2:2003 Table 6.6 lower bound for `bridge.type` and the
    /// longest span (+ Δζ of equation 6.13 when `with_interaction`).
    MaxCodeDamping { with_interaction: bool },
    /// f1 within the limits of EN 1991-2:2003 Figure 6.10 for the longest span. Informative
    /// (always passes, says whether the static method would be allowed) unless `required`.
    FirstFrequencyLimits { required: bool },
    /// Peak deck acceleration over the sweep <= the EN 1990:2002/A1:2005 A2.4.4.2.1 limit for
    /// `bridge.track` (3.5 m/s² ballasted, 5 m/s² direct fastening).
    MaxDeckAccelerationByTrack { speed_factor: f64 },
    /// Largest DAF over trains, points and speeds up to speed_factor × design speed <= the
    /// static dynamic factor Φ2 (careful) or Φ3 (standard maintenance) of EN 1991-2:2003
    /// 6.4.5.2 for the determinant length; Annex C at the design speed is reported beside it.
    DynamicFactorEnvelope {
        maintenance: Maintenance,
        speed_factor: f64,
        /// α of EN 1991-2:2003 6.3.2(3) on LM71 and SW/0 (default 1).
        alpha: f64,
        /// Capacities that make the check gate: bending moment, N·m, and shear, N.
        max_bending_moment: Option<f64>,
        max_shear: Option<f64>,
    },
    /// The 6.4.6.5(3) design bending moment (larger magnitude along the deck) <= `limit`, N·m.
    MaxBendingMoment {
        limit: f64,
        maintenance: Maintenance,
        alpha: f64,
    },
    /// The 6.4.6.5(3) design shear (larger magnitude along the deck) <= `limit`, N.
    MaxShear {
        limit: f64,
        maintenance: Maintenance,
        alpha: f64,
    },
    /// Static deflection of every span under Φ × α (LM71 "+" SW/0) <= span / `limit`
    /// (EN 1990:2002/A1:2005 A2.4.4.2.3).
    Lm71DeflectionRatio {
        limit: f64,
        maintenance: Maintenance,
        alpha: f64,
    },
    /// The trains run cover the set EN 1991-2:2003 6.4.6.1.1 and Table 6.4 require for the
    /// structure (one span: simply supported; several: continuous), with the real trains the
    /// design runs: the number of required trains not run <= 0.
    TrainSelection,
    /// Peak end rotation |w'| over trains, every support of every girder and speeds up to
    /// speed_factor × design speed <= limit (rad).
    MaxEndRotation { limit: f64, speed_factor: f64 },
    /// Peak kink |w'(next, start) - w'(girder, end)| over trains, every joint of the row and
    /// speeds up to speed_factor × design speed <= limit (rad).
    MaxJointKink { limit: f64, speed_factor: f64 },
}

/// Every parameter a check may give, spelled as in rule files (the fields of a raw check beside
/// code, title, clause, kind, source and note).
pub const PARAMETERS: [&str; 10] = [
    "limit",
    "factor",
    "load",
    "speed_factor",
    "with_interaction",
    "required",
    "maintenance",
    "alpha",
    "max_bending_moment",
    "max_shear",
];

impl CheckKind {
    /// The factor on the design speed up to which the sweep is searched, where the kind has one.
    pub fn speed_factor(&self) -> Option<f64> {
        match self {
            CheckKind::MaxDynamicDeflectionRatio { speed_factor, .. }
            | CheckKind::MaxDaf { speed_factor, .. }
            | CheckKind::MaxAcceleration { speed_factor, .. }
            | CheckKind::MaxDeckAccelerationByTrack { speed_factor }
            | CheckKind::DynamicFactorEnvelope { speed_factor, .. }
            | CheckKind::MaxEndRotation { speed_factor, .. }
            | CheckKind::MaxJointKink { speed_factor, .. } => Some(*speed_factor),
            _ => None,
        }
    }

    /// The track maintenance and α of a kind that uses the 6.4.6.5(3) comparison along the
    /// deck (`dynamic_factor_envelope`, `max_bending_moment`, `max_shear`).
    pub fn load_effect_factors(&self) -> Option<(Maintenance, f64)> {
        match *self {
            CheckKind::DynamicFactorEnvelope {
                maintenance, alpha, ..
            }
            | CheckKind::MaxBendingMoment {
                maintenance, alpha, ..
            }
            | CheckKind::MaxShear {
                maintenance, alpha, ..
            } => Some((maintenance, alpha)),
            _ => None,
        }
    }

    /// Whether the kind reads the envelope along the deck ([`crate::analysis::Analysis::deck`]):
    /// the 6.4.6.5(3) comparison and its capacities, and the acceleration checks (the peak
    /// over every deck position).
    pub fn reads_deck(&self) -> bool {
        self.load_effect_factors().is_some()
            || matches!(
                self,
                CheckKind::MaxAcceleration { .. } | CheckKind::MaxDeckAccelerationByTrack { .. }
            )
    }

    /// The kind without its parameters: its row of the kind table.
    pub fn kind(&self) -> Kind {
        match self {
            CheckKind::MinFirstFrequency { .. } => Kind::MinFirstFrequency,
            CheckKind::MaxFrequencyRatio { .. } => Kind::MaxFrequencyRatio,
            CheckKind::CriticalSpeedMargin { .. } => Kind::CriticalSpeedMargin,
            CheckKind::StaticDeflectionRatio { .. } => Kind::StaticDeflectionRatio,
            CheckKind::MaxDynamicDeflectionRatio { .. } => Kind::MaxDynamicDeflectionRatio,
            CheckKind::MaxDaf { .. } => Kind::MaxDaf,
            CheckKind::MaxAcceleration { .. } => Kind::MaxAcceleration,
            CheckKind::MaxCodeDamping { .. } => Kind::MaxCodeDamping,
            CheckKind::FirstFrequencyLimits { .. } => Kind::FirstFrequencyLimits,
            CheckKind::MaxDeckAccelerationByTrack { .. } => Kind::MaxDeckAccelerationByTrack,
            CheckKind::DynamicFactorEnvelope { .. } => Kind::DynamicFactorEnvelope,
            CheckKind::MaxBendingMoment { .. } => Kind::MaxBendingMoment,
            CheckKind::MaxShear { .. } => Kind::MaxShear,
            CheckKind::Lm71DeflectionRatio { .. } => Kind::Lm71DeflectionRatio,
            CheckKind::TrainSelection => Kind::TrainSelection,
            CheckKind::MaxEndRotation { .. } => Kind::MaxEndRotation,
            CheckKind::MaxJointKink { .. } => Kind::MaxJointKink,
        }
    }

    /// The design fields the kind cannot do without.
    pub fn required_design_fields(&self) -> &'static [DesignField] {
        self.kind().spec().design_fields
    }
}

/// Parses and validates a rules file; `file` names it in messages.
pub fn parse_rules(file: &str, text: &str) -> Result<RuleSet, InputError> {
    let raw: RawRuleSet = serde_saphyr::from_str(text).map_err(|e| {
        InputError::from_yaml(file, text, &e).of_kind(crate::model::error::FileKind::Rules)
    })?;
    let mut errors = Errors::default();
    let mut checks = vec![];
    for (i, c) in raw.checks.value.iter().enumerate() {
        if let Some(check) = check(&mut errors, i, c) {
            checks.push(check);
        }
    }
    if raw.checks.value.is_empty() {
        errors.push(
            "checks",
            &raw.checks.referenced,
            "the rule set has no checks",
            Some("a list of checks with code, title, clause, kind and parameters".into()),
        );
    }
    for (i, c) in raw.checks.value.iter().enumerate() {
        if raw.checks.value[..i]
            .iter()
            .any(|p| p.value.code.value == c.value.code.value)
        {
            errors.push(
                format!("checks[{i}].code"),
                &c.value.code.referenced,
                format!("check code `{}` is used twice", c.value.code.value),
                Some("a code unique within the rule set".into()),
            );
        }
    }
    text_checks(&mut errors, &raw);
    let analysis = match &raw.analysis {
        Some(n) => needs(&mut errors, file, &n.value),
        None => RuleNeeds::default(),
    };
    if !errors.is_empty() {
        return Err(InputError::Invalid {
            file: file.to_string(),
            errors: errors.list,
        });
    }
    Ok(RuleSet {
        id: raw.id.value,
        title: raw.title.value,
        version: raw.version.value.to_string(),
        source: raw.source.value,
        note: raw.note.map(|n| n.value),
        not_checked: raw
            .not_checked
            .map(|l| l.value.into_iter().map(|s| s.value).collect())
            .unwrap_or_default(),
        analysis,
        checks,
    })
}

/// Ids, codes, titles and notes are printed on terminals and in reports: one line each (notes
/// may have several) without control or bidirectional characters, of bounded length (see
/// [`crate::sanitize`]).
fn text_checks(errors: &mut Errors, raw: &RawRuleSet) {
    use crate::sanitize::{MAX_NAME_CHARS, MAX_TEXT_CHARS, MAX_TITLE_CHARS, text_problem};
    let mut fields: Vec<(String, &S<String>, usize, bool)> = vec![
        ("id".into(), &raw.id, MAX_NAME_CHARS, false),
        ("title".into(), &raw.title, MAX_TITLE_CHARS, false),
        ("source".into(), &raw.source, MAX_TITLE_CHARS, false),
    ];
    if let Some(n) = &raw.analysis
        && let Some(l) = &n.value.lowest_speed
    {
        fields.push((
            "analysis.lowest_speed.clause".into(),
            &l.value.clause,
            MAX_TITLE_CHARS,
            false,
        ));
    }
    if let Some(n) = &raw.note {
        fields.push(("note".into(), n, MAX_TEXT_CHARS, true));
    }
    if let Some(list) = &raw.not_checked {
        for (i, item) in list.value.iter().enumerate() {
            fields.push((format!("not_checked[{i}]"), item, MAX_TITLE_CHARS, false));
        }
    }
    for (i, c) in raw.checks.value.iter().enumerate() {
        let c = &c.value;
        fields.push((format!("checks[{i}].code"), &c.code, MAX_NAME_CHARS, false));
        fields.push((
            format!("checks[{i}].title"),
            &c.title,
            MAX_TITLE_CHARS,
            false,
        ));
        fields.push((
            format!("checks[{i}].clause"),
            &c.clause,
            MAX_TITLE_CHARS,
            false,
        ));
        if let Some(s) = &c.source {
            fields.push((format!("checks[{i}].source"), s, MAX_TITLE_CHARS, false));
        }
        if let Some(n) = &c.note {
            fields.push((format!("checks[{i}].note"), n, MAX_TEXT_CHARS, true));
        }
    }
    for (path, s, max, multiline) in fields {
        if let Some(why) = text_problem(&s.value, max, multiline) {
            errors.push(
                path,
                &s.referenced,
                format!("the text {why}"),
                Some(format!(
                    "text of at most {max} characters without control characters{}",
                    if multiline {
                        " other than newline and tab"
                    } else {
                        ""
                    }
                )),
            );
        }
    }
}

/// Most harmonics j a resonance refinement may ask for.
pub const MAX_HARMONICS: usize = 10;

fn needs(errors: &mut Errors, file: &str, n: &RawNeeds) -> RuleNeeds {
    let mut out = RuleNeeds::default();
    if let Some(c) = &n.mode_cutoff {
        let r = match &c.value {
            Scalar::Text(t) if t.trim().eq_ignore_ascii_case("en-1991-2") => {
                Ok(ModeCutoff::En1991_2)
            }
            Scalar::Number(x) if x.is_finite() && *x > 0.0 => Ok(ModeCutoff::Frequency { hz: *x }),
            Scalar::Text(t) => match units::parse_quantity(t, Dimension::Frequency) {
                Ok(x) if x > 0.0 => Ok(ModeCutoff::Frequency { hz: x }),
                Ok(x) => Err(format!("must be > 0 Hz (got {x})")),
                Err(e) => Err(e.to_string()),
            },
            Scalar::Number(x) => Err(format!("must be finite and > 0 Hz (got {x})")),
        };
        // The same range as a frequency in a design file: no analysis resolves modes beyond.
        let range = crate::model::validate::plausible_range(Dimension::Frequency, "");
        let r = match (r, range) {
            (Ok(ModeCutoff::Frequency { hz }), Some(range)) if !range.contains(hz) => Err(format!(
                "{} is outside the range guideway analyses ({}, bounds included)",
                crate::sanitize::excerpt(&c.value.to_string(), 40),
                range.range
            )),
            (r, _) => r,
        };
        match r {
            Ok(m) => {
                out.mode_cutoff = Some(m);
                out.mode_cutoff_at =
                    Some((file.to_string(), c.referenced.line(), c.referenced.column()));
            }
            Err(m) => errors.push(
                "analysis.mode_cutoff",
                &c.referenced,
                m,
                Some(
                    "`en-1991-2` (max of 30 Hz, 1.5 f1 and f3) or a frequency up to 1000 Hz, such as 30 Hz".into(),
                ),
            ),
        }
    }
    if let Some(r) = &n.resonance_refinement {
        let r = &r.value;
        let step = match &r.step.value {
            Scalar::Number(x) => Ok(*x),
            Scalar::Text(t) => {
                units::parse_quantity(t, Dimension::Speed).map_err(|e| e.to_string())
            }
        };
        let step = match step {
            Ok(x) if x.is_finite() && x > 0.0 => Some(x),
            Ok(x) => {
                errors.push(
                    "analysis.resonance_refinement.step",
                    &r.step.referenced,
                    format!("must be > 0 (got {x} m/s)"),
                    Some("a speed step such as 1 km/h".into()),
                );
                None
            }
            Err(m) => {
                errors.push(
                    "analysis.resonance_refinement.step",
                    &r.step.referenced,
                    m,
                    Some("a speed step such as 1 km/h".into()),
                );
                None
            }
        };
        let band = match &r.band.value {
            Scalar::Number(x) => Ok(*x),
            Scalar::Text(t) => {
                units::parse_quantity(t, Dimension::Ratio).map_err(|e| e.to_string())
            }
        };
        let band = match band {
            Ok(x) if x.is_finite() && (0.0..=0.5).contains(&x) => Some(x),
            Ok(x) => {
                errors.push(
                    "analysis.resonance_refinement.band",
                    &r.band.referenced,
                    format!("must be from 0 % to 50 % (got {} %)", x * 100.0),
                    Some("a half-width such as 3 %".into()),
                );
                None
            }
            Err(m) => {
                errors.push(
                    "analysis.resonance_refinement.band",
                    &r.band.referenced,
                    m,
                    Some("a half-width such as 3 %".into()),
                );
                None
            }
        };
        let harmonics = match &r.harmonics.value {
            Scalar::Number(x) if x.fract() == 0.0 && *x >= 1.0 && *x <= MAX_HARMONICS as f64 => {
                Some(*x as usize)
            }
            v => {
                errors.push(
                    "analysis.resonance_refinement.harmonics",
                    &r.harmonics.referenced,
                    format!("`{v}` is not a whole number from 1 to {MAX_HARMONICS}"),
                    Some(format!("a whole number from 1 to {MAX_HARMONICS}")),
                );
                None
            }
        };
        if let (Some(step), Some(band), Some(harmonics)) = (step, band, harmonics) {
            out.resonance_refinement = Some(ResonanceRefinement {
                step,
                band,
                harmonics,
            });
        }
    }
    if let Some(l) = &n.lowest_speed {
        let l = &l.value;
        let speed = match &l.speed.value {
            Scalar::Number(x) => Ok(*x),
            Scalar::Text(t) => {
                units::parse_quantity(t, Dimension::Speed).map_err(|e| e.to_string())
            }
        };
        // The design file's range for a speed: a sweep can start anywhere in it.
        let range = crate::model::validate::plausible_range(Dimension::Speed, "");
        let speed = match (speed, range) {
            (Ok(x), Some(r)) if x.is_finite() && x > 0.0 && r.contains(x) => Ok(x),
            (Ok(x), Some(r)) => Err(format!(
                "{} m/s is outside the range of a speed ({}, bounds included)",
                crate::units::format_sig(x, 6),
                r.range
            )),
            (Ok(x), None) if x.is_finite() && x > 0.0 => Ok(x),
            (Ok(x), None) => Err(format!("must be > 0 (got {x} m/s)")),
            (Err(m), _) => Err(m),
        };
        match speed {
            Ok(speed) => {
                out.lowest_speed = Some(LowestSpeed {
                    speed,
                    clause: l.clause.value.clone(),
                })
            }
            Err(m) => errors.push(
                "analysis.lowest_speed.speed",
                &l.speed.referenced,
                m,
                Some("a speed such as 40 m/s or 144 km/h".into()),
            ),
        }
    }
    out
}

fn check(errors: &mut Errors, i: usize, c: &S<RawCheck>) -> Option<Check> {
    let rc = &c.value;
    let path = format!("checks[{i}]");
    let kind = rc.kind.value.as_str();
    let Some(spec) = Kind::from_name(kind).map(Kind::spec) else {
        errors.push(
            format!("{path}.kind"),
            &rc.kind.referenced,
            format!("unknown check kind `{kind}`"),
            Some(Kind::names().join(", ")),
        );
        return None;
    };
    let located = |s: &Option<S<Scalar>>| s.as_ref().map(|s| s.referenced);
    let given: [(&str, Option<serde_saphyr::Location>); PARAMETERS.len()] = [
        ("limit", located(&rc.limit)),
        ("factor", located(&rc.factor)),
        ("load", located(&rc.load)),
        ("speed_factor", located(&rc.speed_factor)),
        (
            "with_interaction",
            rc.with_interaction.as_ref().map(|s| s.referenced),
        ),
        ("required", rc.required.as_ref().map(|s| s.referenced)),
        ("maintenance", rc.maintenance.as_ref().map(|s| s.referenced)),
        ("alpha", located(&rc.alpha)),
        ("max_bending_moment", located(&rc.max_bending_moment)),
        ("max_shear", located(&rc.max_shear)),
    ];
    debug_assert!(given.iter().map(|(n, _)| *n).eq(PARAMETERS));
    let parameters = spec.parameters().join(", ");
    let mut ok = true;
    for (name, v) in given {
        let takes = spec.takes(name);
        match v {
            Some(at) if !takes => {
                errors.push(
                    format!("{path}.{name}"),
                    &at,
                    format!("`{name}` does not apply to kind `{kind}`"),
                    Some(format!("parameters of `{kind}`: {parameters}")),
                );
                ok = false;
            }
            None if spec.required.contains(&name) => {
                errors.push(
                    format!("{path}.{name}"),
                    &c.referenced,
                    format!("kind `{kind}` needs `{name}`"),
                    Some(format!("parameters of `{kind}`: {parameters}")),
                );
                ok = false;
            }
            _ => {}
        }
    }
    if !ok {
        return None;
    }
    let maintenance = match &rc.maintenance {
        Some(m) => match m.value.trim().to_ascii_lowercase().as_str() {
            "careful" => Some(Maintenance::Careful),
            "standard" => Some(Maintenance::Standard),
            other => {
                errors.push(
                    format!("{path}.maintenance"),
                    &m.referenced,
                    format!("unknown track maintenance `{other}`"),
                    Some("careful (Φ2) or standard (Φ3)".into()),
                );
                return None;
            }
        },
        None => None,
    };
    let mut num = |s: &Option<S<Scalar>>, name: &str, d: Option<Dimension>| -> Option<f64> {
        let s = s.as_ref()?;
        let r = match (&s.value, d) {
            (Scalar::Number(x), _) if x.is_finite() => Ok(*x),
            (Scalar::Text(t), Some(d)) => units::parse_quantity(t, d).map_err(|e| e.to_string()),
            (Scalar::Text(t), None) => {
                // Ratios like "L/4000" are accepted for deflection limits.
                t.trim()
                    .strip_prefix("L/")
                    .and_then(|n| n.trim().parse::<f64>().ok())
                    .ok_or_else(|| format!("`{t}` is not a number"))
            }
            (Scalar::Number(x), _) => Err(format!("{x} is not finite")),
        };
        match r {
            Ok(x) if x > 0.0 && x.is_finite() => Some(x),
            Ok(x) => {
                errors.push(
                    format!("{path}.{name}"),
                    &s.referenced,
                    format!("must be > 0 (got {x})"),
                    None,
                );
                None
            }
            Err(m) => {
                errors.push(format!("{path}.{name}"), &s.referenced, m, None);
                None
            }
        }
    };
    let speed_factor = if rc.speed_factor.is_some() {
        num(&rc.speed_factor, "speed_factor", None)?
    } else {
        1.0
    };
    // α of EN 1991-2:2003 6.3.2(3): 1 unless the rule gives it.
    let alpha = if rc.alpha.is_some() {
        num(&rc.alpha, "alpha", None)?
    } else {
        1.0
    };

    let kind = match spec.kind {
        Kind::MinFirstFrequency => CheckKind::MinFirstFrequency {
            factor: num(&rc.factor, "factor", None)?,
        },
        Kind::MaxFrequencyRatio => CheckKind::MaxFrequencyRatio {
            limit: num(&rc.limit, "limit", None)?,
        },
        Kind::CriticalSpeedMargin => CheckKind::CriticalSpeedMargin {
            factor: num(&rc.factor, "factor", None)?,
        },
        Kind::StaticDeflectionRatio => {
            let load = match &rc.load {
                Some(s) if matches!(&s.value, Scalar::Text(t) if t.trim() == "train") => None,
                Some(_) => Some(num(&rc.load, "load", Some(Dimension::ForcePerLength))?),
                None => None,
            };
            CheckKind::StaticDeflectionRatio {
                limit: num(&rc.limit, "limit", None)?,
                load,
            }
        }
        Kind::MaxDynamicDeflectionRatio => CheckKind::MaxDynamicDeflectionRatio {
            limit: num(&rc.limit, "limit", None)?,
            speed_factor,
        },
        Kind::MaxDaf => CheckKind::MaxDaf {
            limit: num(&rc.limit, "limit", None)?,
            speed_factor,
        },
        Kind::MaxAcceleration => CheckKind::MaxAcceleration {
            limit: num(&rc.limit, "limit", Some(Dimension::Acceleration))?,
            speed_factor,
        },
        Kind::MaxCodeDamping => CheckKind::MaxCodeDamping {
            with_interaction: rc.with_interaction.as_ref().is_some_and(|b| b.value),
        },
        Kind::FirstFrequencyLimits => CheckKind::FirstFrequencyLimits {
            required: rc.required.as_ref().is_some_and(|b| b.value),
        },
        Kind::MaxDeckAccelerationByTrack => CheckKind::MaxDeckAccelerationByTrack { speed_factor },
        Kind::DynamicFactorEnvelope => CheckKind::DynamicFactorEnvelope {
            maintenance: maintenance?,
            speed_factor,
            alpha,
            max_bending_moment: match rc.max_bending_moment {
                Some(_) => Some(num(
                    &rc.max_bending_moment,
                    "max_bending_moment",
                    Some(Dimension::Moment),
                )?),
                None => None,
            },
            max_shear: match rc.max_shear {
                Some(_) => Some(num(&rc.max_shear, "max_shear", Some(Dimension::Force))?),
                None => None,
            },
        },
        Kind::MaxBendingMoment => CheckKind::MaxBendingMoment {
            limit: num(&rc.limit, "limit", Some(Dimension::Moment))?,
            maintenance: maintenance?,
            alpha,
        },
        Kind::MaxShear => CheckKind::MaxShear {
            limit: num(&rc.limit, "limit", Some(Dimension::Force))?,
            maintenance: maintenance?,
            alpha,
        },
        Kind::Lm71DeflectionRatio => CheckKind::Lm71DeflectionRatio {
            limit: num(&rc.limit, "limit", None)?,
            maintenance: maintenance?,
            alpha,
        },
        Kind::TrainSelection => CheckKind::TrainSelection,
        Kind::MaxEndRotation => CheckKind::MaxEndRotation {
            limit: num(&rc.limit, "limit", Some(Dimension::Angle))?,
            speed_factor,
        },
        Kind::MaxJointKink => CheckKind::MaxJointKink {
            limit: num(&rc.limit, "limit", Some(Dimension::Angle))?,
            speed_factor,
        },
    };
    Some(Check {
        code: rc.code.value.clone(),
        title: rc.title.value.clone(),
        clause: rc.clause.value.clone(),
        source: rc.source.as_ref().map(|s| s.value.clone()),
        note: rc.note.as_ref().map(|s| s.value.clone()),
        kind,
    })
}

#[cfg(test)]
mod tests {
    use super::super::kinds::KINDS;
    use super::*;

    /// A value for each parameter, as a rule file would write it.
    fn sample(parameter: &str) -> &'static str {
        match parameter {
            "limit" => "1000",
            "factor" => "1.2",
            "load" => "20 kN/m",
            "speed_factor" => "1.2",
            "with_interaction" => "true",
            "required" => "true",
            "maintenance" => "careful",
            "alpha" => "1.33",
            "max_bending_moment" => "12 MN m",
            "max_shear" => "3 MN",
            other => panic!("no sample value for parameter `{other}`"),
        }
    }

    /// Every kind of the table builds from a rule file giving its parameters, into the variant
    /// of that kind, serialized under the table's name; without a required parameter, or with
    /// one it does not take, it is a located error.
    #[test]
    fn every_kind_of_the_table_parses_with_its_parameters() {
        for spec in KINDS {
            for p in spec.parameters() {
                assert!(
                    PARAMETERS.contains(&p),
                    "{}: unknown parameter {p}",
                    spec.name
                );
            }
            let params: String = spec
                .parameters()
                .iter()
                .map(|p| format!("    {p}: {}\n", sample(p)))
                .collect();
            let text = format!(
                "id: t\ntitle: t\nversion: 1\nsource: s\nchecks:\n  - code: C\n    title: t\n    clause: c\n    kind: {}\n{params}",
                spec.name
            );
            let rs = parse_rules("t.yaml", &text).unwrap_or_else(|e| panic!("{}: {e}", spec.name));
            let kind = &rs.checks[0].kind;
            assert_eq!(kind.kind(), spec.kind);
            let json = serde_json::to_value(kind).unwrap();
            assert_eq!(json["kind"], spec.name);
            assert_eq!(
                kind.speed_factor().is_some(),
                spec.takes("speed_factor"),
                "{}",
                spec.name
            );
            for p in spec.required {
                let without: String = text
                    .lines()
                    .filter(|l| !l.trim_start().starts_with(&format!("{p}:")))
                    .map(|l| format!("{l}\n"))
                    .collect();
                let e = parse_rules("t.yaml", &without).unwrap_err().to_string();
                assert!(e.contains(&format!("needs `{p}`")), "{}: {e}", spec.name);
            }
            if let Some(p) = PARAMETERS.iter().find(|p| !spec.takes(p)) {
                let extra = format!("{text}    {p}: {}\n", sample(p));
                let e = parse_rules("t.yaml", &extra).unwrap_err().to_string();
                assert!(e.contains("does not apply"), "{}: {e}", spec.name);
            }
        }
    }

    #[test]
    fn an_unknown_kind_lists_the_kinds_of_the_table() {
        let text = "id: t\ntitle: t\nversion: 1\nsource: s\nchecks:\n  - code: C\n    title: t\n    clause: c\n    kind: max_dafs\n    limit: 1\n";
        let e = parse_rules("t.yaml", text).unwrap_err().to_string();
        assert!(e.contains("unknown check kind `max_dafs`"), "{e}");
        assert!(e.contains(&Kind::names().join(", ")), "{e}");
    }
}
