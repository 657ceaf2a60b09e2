//! The load-effect kinds of EN 1991-2:2003 6.4.6.5(3) and EN 1990:2002/A1:2005 A2.4.4.2.3:
//! `dynamic_factor_envelope` (the comparison of the trains' dynamic design effect with
//! Φ × α (LM71 "+" SW/0) for bending moment and shear at every section along the deck,
//! informative unless a capacity is given), `max_bending_moment` and `max_shear` (the design
//! effect against a user-given capacity) and `lm71_deflection_ratio` (the deflection under
//! Φ × α LM71 against L/N). The comparison itself ([`comparison`]) is one value the JSON
//! document and the report show as well: the load models come from
//! [`crate::codes::load_models`], the per-section rule from [`crate::codes::dynamic_comparison`],
//! Φ, L_Φ and φ'' from [`crate::codes::en1991_2`]; the trains' dynamic and static effects from
//! the deck envelope of the analysis ([`crate::analysis::deck`]).

use super::{Governing, Measure, WorkingLine, q, q_limit};
use crate::analysis::Analysis;
use crate::codes::dynamic_comparison::{self as cmp, Governs, SectionDesign, SectionEffects};
use crate::codes::en1991_2::{self as en, Maintenance};
use crate::codes::load_models::{self as lm, StaticModel};
use crate::dynamics::Quantity;
use crate::model::Design;
use crate::rules::RuleSet;
use crate::units::format_sig;
use serde::{Deserialize, Serialize};

/// The clause of the comparison, for details and documents.
pub const COMPARISON_CLAUSE: &str = "EN 1991-2:2003 6.4.6.5(3)";

/// The 6.4.6.5(3) comparison along the deck, with the factors it used. Numbers in the JSON
/// keys' units (kN·m, kN, m); the per-section results in SI units are kept beside them for
/// the checks.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Comparison {
    /// "EN 1991-2:2003 6.4.6.5(3)".
    pub clause: String,
    /// Track maintenance: `careful` (Φ2, φ''/2) or `standard` (Φ3).
    pub maintenance: Maintenance,
    /// The classification factor α of 6.3.2(3) on LM71 and SW/0.
    pub alpha: f64,
    /// The static load models applied: LM71, and SW/0 for a continuous beam.
    pub models: Vec<StaticModel>,
    /// Determinant length L_Φ, m, and the Table 6.2 case it comes from.
    pub l_phi_m: f64,
    pub l_phi_case: String,
    /// Φ2 or Φ3 for L_Φ.
    pub phi: f64,
    /// φ'' of Annex C at the design speed, with n0 = f1.
    pub phi_double_prime: f64,
    /// One row per section along the deck, ascending in x.
    pub sections: Vec<ComparisonRow>,
    /// Bending moment per section, SI units (N·m).
    #[serde(skip)]
    pub moment: Vec<SectionDesign>,
    /// Shear per section, SI units (N).
    #[serde(skip)]
    pub shear: Vec<SectionDesign>,
}

/// One section of the comparison, in kN·m and kN. `governs_*` is `trains`, `LM71` or `SW/0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ComparisonRow {
    pub x_m: f64,
    pub design_moment_max_kn_m: f64,
    pub design_moment_min_kn_m: f64,
    pub moment_governs_max: Governs,
    pub moment_governs_min: Governs,
    /// (1 + φ'_dyn + φ''/2) × the trains' static moment (the trains' side).
    pub trains_moment_max_kn_m: f64,
    pub trains_moment_min_kn_m: f64,
    /// Φ × α (LM71 "+" SW/0) (the static side).
    pub static_moment_max_kn_m: f64,
    pub static_moment_min_kn_m: f64,
    pub design_shear_max_kn: f64,
    pub design_shear_min_kn: f64,
    pub shear_governs_max: Governs,
    pub shear_governs_min: Governs,
    pub trains_shear_max_kn: f64,
    pub trains_shear_min_kn: f64,
    pub static_shear_max_kn: f64,
    pub static_shear_min_kn: f64,
}

/// The trains' bending moment and shear at every section of the deck envelope
/// ([`Analysis::deck`]: every span/20, each support once): per quantity, per section,
/// (x m, dynamic max, dynamic min, static max, static min) in SI units, the dynamic extremes
/// over every speed of the analysis and every train (with the static correction of the
/// truncated modes), the static ones the exact crawl over trains.
fn train_effects(a: &Analysis) -> Result<[Vec<[f64; 5]>; 2], String> {
    let deck = a
        .deck
        .as_ref()
        .ok_or("the analysis has no envelope along the deck")?;
    let rows = |q: Quantity| -> Result<Vec<[f64; 5]>, String> {
        let series = deck
            .series(q)
            .ok_or("the deck envelope has no bending moment or shear")?;
        Ok(series
            .points
            .iter()
            .map(|p| {
                let (smax, smin) = p
                    .crawl
                    .map_or((f64::NAN, f64::NAN), |c| (c.max.value, c.min.value));
                [p.x, p.max.value, p.min.value, smax, smin]
            })
            .collect())
    };
    Ok([rows(Quantity::BendingMoment)?, rows(Quantity::Shear)?])
}

/// The 6.4.6.5(3) comparison along the deck of `design` for track `maintenance` and
/// classification factor `alpha`; an error in words when it cannot be made (no deck envelope
/// in the analysis, or a code formula outside its domain).
pub fn comparison(
    design: &Design,
    a: &Analysis,
    maintenance: Maintenance,
    alpha: f64,
) -> Result<Comparison, String> {
    let beam = &design.bridge.beam;
    let spans: Vec<f64> = beam.spans.iter().map(|s| s.length).collect();
    let l_phi = en::determinant_length(&spans).map_err(|e| e.to_string())?;
    let phi = en::dynamic_factor(maintenance, l_phi).map_err(|e| e.to_string())?;
    let phi_dd = en::annex_c_phi_double_prime(design.design_speed, l_phi, a.derived.f1_hz)
        .map_err(|e| e.to_string())?;
    let effects = train_effects(a)?;
    let mut per = vec![];
    for (q, rows) in [Quantity::BendingMoment, Quantity::Shear]
        .into_iter()
        .zip(effects)
    {
        let mut out = vec![];
        for [x, dmax, dmin, smax, smin] in rows {
            let classified =
                lm::classified_extremes(beam, q, x, alpha).map_err(|e| e.to_string())?;
            let s = SectionEffects {
                x,
                dynamic_max: dmax,
                dynamic_min: dmin,
                static_max: smax,
                static_min: smin,
                classified,
            };
            out.push(cmp::design_effect(&s, phi, phi_dd));
        }
        per.push(out);
    }
    let shear = per.pop().unwrap_or_default();
    let moment = per.pop().unwrap_or_default();
    let sections = moment
        .iter()
        .zip(&shear)
        .map(|(m, v)| ComparisonRow {
            x_m: m.x,
            design_moment_max_kn_m: m.max.design / 1e3,
            design_moment_min_kn_m: m.min.design / 1e3,
            moment_governs_max: m.max.governs,
            moment_governs_min: m.min.governs,
            trains_moment_max_kn_m: m.max.trains / 1e3,
            trains_moment_min_kn_m: m.min.trains / 1e3,
            static_moment_max_kn_m: m.max.classified / 1e3,
            static_moment_min_kn_m: m.min.classified / 1e3,
            design_shear_max_kn: v.max.design / 1e3,
            design_shear_min_kn: v.min.design / 1e3,
            shear_governs_max: v.max.governs,
            shear_governs_min: v.min.governs,
            trains_shear_max_kn: v.max.trains / 1e3,
            trains_shear_min_kn: v.min.trains / 1e3,
            static_shear_max_kn: v.max.classified / 1e3,
            static_shear_min_kn: v.min.classified / 1e3,
        })
        .collect();
    Ok(Comparison {
        clause: COMPARISON_CLAUSE.to_string(),
        maintenance,
        alpha,
        models: lm::models_for(beam).to_vec(),
        l_phi_m: l_phi,
        l_phi_case: en::determinant_length_case(spans.len()).to_string(),
        phi,
        phi_double_prime: phi_dd,
        sections,
        moment,
        shear,
    })
}

/// The comparisons the checks of a rule set ask for, one per distinct (maintenance, α), each
/// made once.
pub(super) struct Comparisons(Vec<(Maintenance, f64, Result<Comparison, String>)>);

impl Comparisons {
    /// Every comparison the load-effect checks of `rules` need, in the order of the checks.
    pub(super) fn for_rules(rules: &RuleSet, design: &Design, a: &Analysis) -> Comparisons {
        let mut out: Vec<(Maintenance, f64, Result<Comparison, String>)> = vec![];
        for c in &rules.checks {
            let Some((m, alpha)) = c.kind.load_effect_factors() else {
                continue;
            };
            if !out.iter().any(|(mm, aa, _)| *mm == m && *aa == alpha) {
                out.push((m, alpha, comparison(design, a, m, alpha)));
            }
        }
        Comparisons(out)
    }

    /// The comparison for `maintenance` and `alpha` (made by [`Comparisons::for_rules`]).
    fn get(&self, maintenance: Maintenance, alpha: f64) -> Result<&Comparison, String> {
        match self
            .0
            .iter()
            .find(|(m, a, _)| *m == maintenance && *a == alpha)
        {
            Some((_, _, Ok(c))) => Ok(c),
            Some((_, _, Err(e))) => Err(e.clone()),
            None => Err("the comparison was not made for these factors".into()),
        }
    }

    /// The first comparison that could be made, for the JSON document and the report.
    pub(super) fn first(&self) -> Option<Comparison> {
        self.0.iter().find_map(|(_, _, c)| c.as_ref().ok().cloned())
    }
}

/// The section of larger design magnitude of `list` (the first on a tie) and its side.
fn governing_section(list: &[SectionDesign]) -> Option<(&SectionDesign, &cmp::SideDesign)> {
    list.iter()
        .map(|s| (s, s.adverse()))
        .fold(None, |best, (s, d)| match best {
            Some((_, b)) if b.design.abs() >= d.design.abs() => best,
            _ => Some((s, d)),
        })
}

/// Where on the deck `x` lies, for a governing case.
fn section_governing(design: &Design, x: f64, what: &str, governs: Governs) -> Governing {
    Governing {
        span: Some(design.bridge.beam.span_index(x) + 1),
        point: Some(what.to_string()),
        x_m: Some(x),
        case: Some(format!("{} governs", governs.describe())),
        ..Default::default()
    }
}

/// "design moment 5210 kN·m at x = 10 m (Φ × α LM71 governs: trains 4100, Φ × α LM71 5210)".
fn side_text(
    label: &str,
    unit: &str,
    scale: f64,
    s: &SectionDesign,
    d: &cmp::SideDesign,
) -> String {
    let phi_dyn = if d.phi_dyn.is_finite() {
        format!(", φ'dyn = {}", format_sig(d.phi_dyn, 3))
    } else {
        String::new()
    };
    format!(
        "design {label} {} {unit} at x = {} m, {} governs (trains {} {unit}{phi_dyn}; Φ × α (LM71 \"+\" SW/0) {} {unit})",
        format_sig(d.design / scale, 4),
        format_sig(s.x, 5),
        d.governs.describe(),
        format_sig(d.trains / scale, 4),
        format_sig(d.classified / scale, 4),
    )
}

fn factors_text(c: &Comparison) -> String {
    let models: Vec<&str> = c.models.iter().map(|m| m.label()).collect();
    format!(
        "{}: Φ{} = {} for L_Φ = {} m ({}), φ'' = {} (Annex C at the design speed), α = {}, models {}",
        c.clause,
        match c.maintenance {
            Maintenance::Careful => "2",
            Maintenance::Standard => "3",
        },
        format_sig(c.phi, 4),
        format_sig(c.l_phi_m, 4),
        c.l_phi_case,
        format_sig(c.phi_double_prime, 3),
        format_sig(c.alpha, 3),
        models.join(" and ")
    )
}

/// The factors of the comparison as working lines: L_Φ with its Table 6.2 case, Φ, φ'' and α.
fn factor_lines(c: &Comparison) -> Vec<WorkingLine> {
    let (phi_name, phi_formula) = match c.maintenance {
        Maintenance::Careful => ("Φ2", "Φ2 = 1.44 / (√L_Φ − 0.2) + 0.82, careful maintenance"),
        Maintenance::Standard => (
            "Φ3",
            "Φ3 = 2.16 / (√L_Φ − 0.2) + 0.73, standard maintenance",
        ),
    };
    vec![
        WorkingLine::new(
            "determinant length",
            &format!("L_Φ, {}", c.l_phi_case),
            String::new(),
            q(c.l_phi_m, "m"),
        ),
        WorkingLine::new(
            "dynamic factor",
            phi_formula,
            format!("L_Φ = {}", q(c.l_phi_m, "m")),
            format!("{phi_name} = {}", format_sig(c.phi, 4)),
        ),
        WorkingLine::new(
            "track irregularity",
            "φ'' of Annex C at the design speed, n0 = f1",
            String::new(),
            format!("φ'' = {}", format_sig(c.phi_double_prime, 3)),
        ),
        WorkingLine::new(
            "classification factor",
            "α on LM71 and SW/0, EN 1991-2:2003 6.3.2(3)",
            String::new(),
            format!("α = {}", format_sig(c.alpha, 3)),
        ),
    ]
}

/// The two sides of the comparison at the governing section, and the design effect.
fn side_lines(label: &str, unit: &str, s: &SectionDesign, d: &cmp::SideDesign) -> Vec<WorkingLine> {
    let phi_dyn = if d.phi_dyn.is_finite() {
        format!("φ'dyn = {}", format_sig(d.phi_dyn, 3))
    } else {
        "no static effect of this sign: the dynamic maximum itself".to_string()
    };
    vec![
        WorkingLine::new(
            &format!("trains' {label}"),
            "(1 + φ'dyn + φ''/2) × static effect of the trains (HSLM or real trains)",
            format!("x = {}, {phi_dyn}", q(s.x, "m")),
            q(d.trains / 1e3, unit),
        ),
        WorkingLine::new(
            &format!("static {label}"),
            "Φ × α × (LM71 \"+\" SW/0), each at its most adverse position",
            format!("x = {}", q(s.x, "m")),
            q(d.classified / 1e3, unit),
        ),
        WorkingLine::new(
            &format!("design {label}"),
            "the more unfavourable of the two, EN 1991-2:2003 6.4.6.5(3)",
            format!("{} governs", d.governs.describe()),
            q(d.design / 1e3, unit),
        ),
    ]
}

fn unavailable(why: String, unit: &'static str, informative: bool) -> Measure {
    Measure {
        value: f64::NAN,
        limit: f64::NAN,
        unit,
        max: true,
        governing: Governing::default(),
        informative,
        detail: format!("the {COMPARISON_CLAUSE} comparison could not be made: {why}"),
        working: vec![],
    }
}

/// The recast `dynamic_factor_envelope`: the 6.4.6.5(3) comparison. Without capacities it is
/// informative: value = the largest ratio of the trains' design effect to Φ × α (LM71 "+"
/// SW/0) over sections, moment and shear (each at its larger magnitude of the two signs),
/// limit 1 (above 1 the trains govern somewhere).
/// With `max_bending_moment` and/or `max_shear` it gates: value = the larger utilization of
/// the design effects against them, limit 1.
pub(super) fn dynamic_factor_envelope(
    design: &Design,
    comparisons: &Comparisons,
    maintenance: Maintenance,
    alpha: f64,
    max_bending_moment: Option<f64>,
    max_shear: Option<f64>,
) -> Measure {
    let informative = max_bending_moment.is_none() && max_shear.is_none();
    let c = match comparisons.get(maintenance, alpha) {
        Ok(c) => c,
        Err(e) => return unavailable(e, "-", informative),
    };
    let (Some((ms, md)), Some((vs, vd))) =
        (governing_section(&c.moment), governing_section(&c.shear))
    else {
        return unavailable("no sections along the deck".into(), "-", informative);
    };
    let moment = side_text("moment", "kN·m", 1e3, ms, md);
    let shear = side_text("shear", "kN", 1e3, vs, vd);
    if informative {
        // The largest ratio of the trains' side to the static side over every section and
        // quantity, each side taken at its larger magnitude over both signs (a sign the
        // static load hardly gives, such as the negative shear next to an end support,
        // would make a ratio of small numbers).
        let mut best = (f64::NEG_INFINITY, 0.0, "moment");
        for (list, what) in [(&c.moment, "moment"), (&c.shear, "shear")] {
            for s in list.iter() {
                let trains = s.max.trains.abs().max(s.min.trains.abs());
                let stat = s.max.classified.abs().max(s.min.classified.abs());
                if stat > 0.0 && trains / stat > best.0 {
                    best = (trains / stat, s.x, what);
                }
            }
        }
        let (ratio, x, what) = best;
        let verdict = if ratio > 1.0 {
            "the trains' dynamic effect governs somewhere along the deck: carry it into the design"
        } else {
            "Φ × α (LM71 \"+\" SW/0) covers the trains' dynamic effect at every section"
        };
        let mut working = factor_lines(c);
        working.extend(side_lines("moment", "kN·m", ms, md));
        working.extend(side_lines("shear", "kN", vs, vd));
        working.push(WorkingLine::new(
            "largest ratio",
            "max over sections of |trains' effect| / |Φ × α (LM71 \"+\" SW/0)| (informative)",
            format!("{what} at x = {}", q(x, "m")),
            format_sig(ratio, 4),
        ));
        return Measure {
            working,
            value: ratio,
            limit: 1.0,
            unit: "-",
            max: true,
            governing: Governing {
                span: Some(design.bridge.beam.span_index(x) + 1),
                point: Some(format!("largest trains / static {what}")),
                x_m: Some(x),
                ..Default::default()
            },
            informative: true,
            detail: format!(
                "informative: largest (1 + φ'dyn + φ''/2) × trains over Φ × α (LM71 \"+\" SW/0) = {} ({what} at x = {} m); {verdict}; {moment}; {shear}; {}",
                format_sig(ratio, 4),
                format_sig(x, 5),
                factors_text(c)
            ),
        };
    }
    let um = max_bending_moment.map(|cap| md.design.abs() / cap);
    let uv = max_shear.map(|cap| vd.design.abs() / cap);
    let (u, s, d, what) = match (um, uv) {
        (Some(m), Some(v)) if v > m => (v, vs, vd, "design shear"),
        (Some(m), _) => (m, ms, md, "design moment"),
        (None, Some(v)) => (v, vs, vd, "design shear"),
        (None, None) => unreachable!("informative returned above"),
    };
    let caps = [
        max_bending_moment.map(|m| format!("moment capacity {} kN·m", format_sig(m / 1e3, 4))),
        max_shear.map(|v| format!("shear capacity {} kN", format_sig(v / 1e3, 4))),
    ]
    .into_iter()
    .flatten()
    .collect::<Vec<_>>()
    .join(", ");
    let mut working = factor_lines(c);
    working.extend(side_lines("moment", "kN·m", ms, md));
    working.extend(side_lines("shear", "kN", vs, vd));
    working.push(WorkingLine::new(
        "utilization",
        "|design effect| / capacity, the larger of moment and shear",
        caps.clone(),
        format_sig(u, 3),
    ));
    Measure {
        working,
        value: u,
        limit: 1.0,
        unit: "-",
        max: true,
        governing: section_governing(design, s.x, what, d.governs),
        informative: false,
        detail: format!(
            "utilization {} of the {what} against the {caps}; {moment}; {shear}; {}",
            format_sig(u, 3),
            factors_text(c)
        ),
    }
}

/// `max_bending_moment` and `max_shear`: the 6.4.6.5(3) design effect of larger magnitude
/// along the deck against a capacity `limit` (N·m or N).
pub(super) fn max_design_effect(
    design: &Design,
    comparisons: &Comparisons,
    quantity: Quantity,
    limit: f64,
    maintenance: Maintenance,
    alpha: f64,
) -> Measure {
    let (unit, label): (&'static str, &str) = match quantity {
        Quantity::Shear => ("kN", "shear"),
        _ => ("kN·m", "moment"),
    };
    let c = match comparisons.get(maintenance, alpha) {
        Ok(c) => c,
        Err(e) => return unavailable(e, unit, false),
    };
    let list = if quantity == Quantity::Shear {
        &c.shear
    } else {
        &c.moment
    };
    let Some((s, d)) = governing_section(list) else {
        return unavailable("no sections along the deck".into(), unit, false);
    };
    let mut working = factor_lines(c);
    working.extend(side_lines(label, unit, s, d));
    working.push(WorkingLine::new(
        "capacity",
        "from the rule",
        String::new(),
        q_limit(limit / 1e3, unit, false),
    ));
    Measure {
        working,
        value: d.design.abs() / 1e3,
        limit: limit / 1e3,
        unit,
        max: true,
        governing: section_governing(design, s.x, &format!("design {label}"), d.governs),
        informative: false,
        detail: format!(
            "{} against the capacity {} {unit}; {}",
            side_text(label, unit, 1e3, s, d),
            format_sig(limit / 1e3, 4),
            factors_text(c)
        ),
    }
}

/// Positions per span at which the deflection under the load model is searched before the
/// largest is refined.
const DEFLECTION_GRID: usize = 20;

/// `lm71_deflection_ratio`: the largest deflection of each span under Φ × α (LM71 "+" SW/0),
/// each model at its most adverse position for the deflection at each section, against
/// span / `limit` (EN 1990:2002/A1:2005 A2.4.4.2.3: L/600), worst span governs.
pub(super) fn lm71_deflection(
    design: &Design,
    limit: f64,
    maintenance: Maintenance,
    alpha: f64,
) -> Measure {
    let beam = &design.bridge.beam;
    let spans: Vec<f64> = beam.spans.iter().map(|s| s.length).collect();
    let factors = en::determinant_length(&spans)
        .and_then(|l| en::dynamic_factor(maintenance, l).map(|p| (l, p)));
    let Ok((l_phi, phi)) = factors else {
        return super::missing("bridge.spans", "mm", true);
    };
    // EN 1990 A2.4.4.2.3 loads a continuous beam with LM71 and with SW/0: each model's own
    // largest deflection over every span, the larger of the two governs (and is named).
    let models = lm::models_for(beam);
    let supports = beam.supports();
    // Per model, in the order of `models`: (model, utilization, deflection m, span index, x)
    // at that model's largest utilization.
    let per_model: Vec<(StaticModel, f64, f64, usize, f64)> = models
        .iter()
        .map(|&m| {
            let w = |x: f64| {
                model_extremes(beam, Quantity::Deflection, x, alpha, m)
                    .map(|e| phi * e.adverse().value.abs())
                    .unwrap_or(f64::NAN)
            };
            let mut best = (f64::NEG_INFINITY, f64::NAN, 0, f64::NAN);
            for (i, span) in beam.spans.iter().enumerate() {
                let (x, wx) = max_on(&w, supports[i], supports[i + 1]);
                let u = wx / (span.length / limit);
                if u > best.0 * (1.0 + 1e-9) || !best.0.is_finite() {
                    best = (u, wx, i, x);
                }
            }
            (m, best.0, best.1, best.2, best.3)
        })
        .collect();
    // The governing model: the largest utilization; a tie (to round-off) keeps the first, LM71.
    let mut g = 0;
    for (k, p) in per_model.iter().enumerate() {
        let bu = per_model[g].1;
        if p.1 > bu * (1.0 + 1e-9) || !bu.is_finite() {
            g = k;
        }
    }
    let (model, _, wmax, i, x) = per_model[g];
    let l = spans[i];
    let labels: Vec<&str> = models.iter().map(|m| m.label()).collect();
    let mut working = vec![WorkingLine::new(
        "dynamic factor",
        &format!("Φ for L_Φ, {}", en::determinant_length_case(spans.len())),
        format!("L_Φ = {}", q(l_phi, "m")),
        format_sig(phi, 4),
    )];
    for &(m, _, wm, im, xm) in &per_model {
        working.push(WorkingLine::new(
            &format!("deflection under Φ × α {}", m.label()),
            &format!(
                "Φ × α × w({}), at the most adverse position (exact influence line)",
                m.label()
            ),
            format!(
                "α = {}, span {}, x = {}",
                format_sig(alpha, 3),
                im + 1,
                q(xm, "m")
            ),
            q(wm * 1e3, "mm"),
        ));
    }
    let others: Vec<&(StaticModel, f64, f64, usize, f64)> = per_model
        .iter()
        .enumerate()
        .filter(|(k, _)| *k != g)
        .map(|(_, p)| p)
        .collect();
    if !others.is_empty() {
        let against: Vec<String> = others
            .iter()
            .map(|p| format!("{} ({})", q(p.2 * 1e3, "mm"), p.0.label()))
            .collect();
        working.push(WorkingLine::new(
            "governing load model",
            &format!("the larger of {}", labels.join(" and ")),
            format!(
                "{} ({}) against {}",
                q(wmax * 1e3, "mm"),
                model.label(),
                against.join(", ")
            ),
            format!("{}, {}", model.label(), q(wmax * 1e3, "mm")),
        ));
    }
    working.push(WorkingLine::new(
        "limit",
        "L / N, EN 1990 A2.4.4.2.3",
        format!("{} / {}", q(l * 1e3, "mm"), format_sig(limit, 6)),
        q_limit(l / limit * 1e3, "mm", false),
    ));
    let alternatives: String = others
        .iter()
        .map(|p| {
            format!(
                "; under Φ × α {} {} mm",
                p.0.label(),
                format_sig(p.2 * 1e3, 4)
            )
        })
        .collect();
    Measure {
        working,
        value: wmax * 1e3,
        limit: l / limit * 1e3,
        unit: "mm",
        max: true,
        governing: Governing {
            span: Some(i + 1),
            point: Some(format!("max deflection under Φ × α {}", model.label())),
            x_m: Some(x),
            ..Default::default()
        },
        informative: false,
        detail: format!(
            "deflection {} mm = L/{} at x = {} m under Φ × α ({}){} with Φ{} = {} for L_Φ = {} m ({}), α = {}, against L/{} = {} mm",
            format_sig(wmax * 1e3, 4),
            format_sig(l / wmax, 4),
            format_sig(x, 5),
            labels.join(" \"+\" "),
            if others.is_empty() {
                String::new()
            } else {
                format!(", {} governs{alternatives}", model.label())
            },
            match maintenance {
                Maintenance::Careful => "2",
                Maintenance::Standard => "3",
            },
            format_sig(phi, 4),
            format_sig(l_phi, 4),
            en::determinant_length_case(spans.len()),
            format_sig(alpha, 3),
            format_sig(limit, 4),
            format_sig(l / limit * 1e3, 4),
        ),
    }
}

/// The most adverse placements of one static load model (see [`lm::models_for`]).
fn model_extremes(
    beam: &crate::dynamics::Beam,
    quantity: Quantity,
    x: f64,
    alpha: f64,
    model: StaticModel,
) -> Result<lm::ModelExtremes, lm::LoadModelError> {
    match model {
        StaticModel::Lm71 => lm::lm71_extremes(beam, quantity, x, alpha),
        StaticModel::Sw0 => lm::sw0_extremes(beam, quantity, x, alpha),
    }
}

/// The position and value of the largest `f` on [a, b]: a grid of [`DEFLECTION_GRID`]
/// intervals, then golden-section refinement around the best grid point (the envelope of the
/// deflection over load positions is continuous in x).
fn max_on(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let h = (b - a) / DEFLECTION_GRID as f64;
    let (mut xb, mut fb) = (a, f64::NEG_INFINITY);
    for k in 0..=DEFLECTION_GRID {
        let x = a + k as f64 * h;
        let v = f(x);
        if v > fb {
            xb = x;
            fb = v;
        }
    }
    let (mut lo, mut hi) = ((xb - h).max(a), (xb + h).min(b));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..50 {
        let x1 = hi - g * (hi - lo);
        let x2 = lo + g * (hi - lo);
        if f(x1) >= f(x2) {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    let x = 0.5 * (lo + hi);
    let v = f(x);
    if v > fb { (x, v) } else { (xb, fb) }
}
