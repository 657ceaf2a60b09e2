//! The EN 1991-2:2003 and EN 1990:2002/A1:2005 kinds (`max_code_damping`,
//! `first_frequency_limits`, `max_deck_acceleration_by_track`, `train_selection`; the
//! load-effect kinds are in `load_effects`): the limits come from the code tables of
//! [`crate::codes::en1991_2`] and the Table 6.4 train set of [`crate::trains::required`], called
//! here, never copied. Each working gives the table row or formula used, with L and the other
//! numbers substituted.

use super::{CheckRange, Governing, Measure, WorkingLine, missing, q, q_limit, speeds_in_range};
use crate::analysis::Analysis;
use crate::codes::en1991_2::{self as en, FrequencyCheck};
use crate::model::Design;
use crate::units::{format_sig, ms_to_kmh};

/// "l = 20 m (the span length)" for the governing case of span-based code checks.
fn span_case(a_rule: &str, l: f64) -> String {
    format!("L = {} m ({a_rule})", format_sig(l, 5))
}

fn span_rule(design: &Design) -> &'static str {
    if design.bridge.beam.spans.len() == 1 {
        "the span"
    } else {
        "the longest span"
    }
}

/// Damping used against EN 1991-2:2003 Table 6.6 (+ Δζ of eq. 6.13), for the longest span:
/// the bound falls with L, so the longest span gives the smallest (safe) limit.
pub(super) fn code_damping(design: &Design, with_interaction: bool) -> Measure {
    let Some(bt) = design.bridge.kind else {
        return missing("bridge.type", "%", true);
    };
    let l = design.bridge.beam.longest_span();
    let (zeta, dzeta) = match (en::damping_lower_bound(bt, l), en::additional_damping(l)) {
        (Ok(z), Ok(dz)) => (z, if with_interaction { dz } else { 0.0 }),
        _ => return missing("bridge.spans", "%", true),
    };
    let limit = zeta + dzeta;
    let mut working = vec![
        WorkingLine::new(
            "span",
            &format!("L, {} (the bounds fall as L grows)", span_rule(design)),
            String::new(),
            q(l, "m"),
        ),
        WorkingLine::new(
            "damping used",
            "ζ, from the design file",
            String::new(),
            q(design.bridge.damping * 100.0, "%"),
        ),
        if l < 20.0 {
            let (base, slope) = bt.table_6_6();
            WorkingLine::new(
                "Table 6.6 lower bound",
                &format!("ζ = a + b (20 - L) %, {}", bt.table_6_6_row()),
                format!(
                    "{} + {} × (20 - {}) %",
                    format_sig(base, 3),
                    format_sig(slope, 3),
                    format_sig(l, 5)
                ),
                q(zeta * 100.0, "%"),
            )
        } else {
            WorkingLine::new(
                "Table 6.6 lower bound",
                &format!("ζ for L >= 20 m, {}", bt.table_6_6_row()),
                String::new(),
                q(zeta * 100.0, "%"),
            )
        },
    ];
    if with_interaction {
        working.push(if l < 30.0 {
            WorkingLine::new(
                "additional damping",
                "Δζ = (0.0187 L - 0.00064 L²) / (1 - 0.0441 L - 0.0044 L² + 0.000255 L³) %, eq. (6.13)",
                {
                    let x = format_sig(l, 5);
                    format!(
                        "(0.0187 × {x} - 0.00064 × {x}²) / (1 - 0.0441 × {x} - 0.0044 × {x}² + 0.000255 × {x}³)"
                    )
                },
                q(dzeta * 100.0, "%"),
            )
        } else {
            WorkingLine::new(
                "additional damping",
                "Δζ = 0 from L = 30 m, eq. (6.13)",
                String::new(),
                q(0.0, "%"),
            )
        });
    }
    working.push(WorkingLine::new(
        "limit",
        if with_interaction {
            "ζ_TOTAL = ζ + Δζ, eq. (6.14)"
        } else {
            "ζ of Table 6.6"
        },
        if with_interaction {
            format!("{} + {}", q(zeta * 100.0, "%"), q(dzeta * 100.0, "%"))
        } else {
            String::new()
        },
        q_limit(limit * 100.0, "%", false),
    ));
    let table = if l < 20.0 {
        let (base, slope) = bt.table_6_6();
        format!(
            "{} + {} (20 - L) = {} %",
            format_sig(base, 3),
            format_sig(slope, 3),
            format_sig(zeta * 100.0, 4)
        )
    } else {
        format!("{} % (L >= 20 m)", format_sig(zeta * 100.0, 4))
    };
    let extra = if with_interaction {
        if l < 30.0 {
            format!(
                " + Δζ of eq. (6.13) = {} % (ζ_TOTAL, eq. 6.14)",
                format_sig(dzeta * 100.0, 4)
            )
        } else {
            " + Δζ = 0 (eq. 6.13 applies below L = 30 m)".to_string()
        }
    } else {
        String::new()
    };
    Measure {
        value: design.bridge.damping * 100.0,
        limit: limit * 100.0,
        unit: "%",
        max: true,
        governing: Governing {
            case: Some(span_case(span_rule(design), l)),
            ..Default::default()
        },
        informative: false,
        working,
        detail: format!(
            "damping used {} % against the Table 6.6 lower bound for {} at L = {} m ({}): {}{} = {} %",
            format_sig(design.bridge.damping * 100.0, 4),
            bt.table_6_6_row(),
            format_sig(l, 5),
            span_rule(design),
            table,
            extra,
            format_sig(limit * 100.0, 4)
        ),
    }
}

/// f1 against EN 1991-2:2003 Figure 6.10 for the longest span. Informative unless `required`:
/// guideway runs the dynamic analysis that the figure asks for when f1 lies outside.
pub(super) fn frequency_limits(design: &Design, a: &Analysis, required: bool) -> Measure {
    let l = design.bridge.beam.longest_span();
    let f1 = a.derived.f1_hz;
    let rule = span_rule(design);
    let governing = Governing {
        case: Some(span_case(rule, l)),
        ..Default::default()
    };
    let mode = if required { "required" } else { "informative" };
    let check = en::check_first_frequency(l, f1);
    let Some(lim) = check.limits() else {
        return Measure {
            value: f1,
            limit: f64::NAN,
            unit: "Hz",
            max: false,
            governing,
            informative: !required,
            working: vec![
                WorkingLine::new("span", &format!("L, {rule}"), String::new(), q(l, "m")),
                WorkingLine::new(
                    "Figure 6.10",
                    "applies for 4 m <= L <= 100 m",
                    format!("L = {}", q(l, "m")),
                    format!("not applicable ({mode})"),
                ),
            ],
            detail: format!(
                "{mode}: Figure 6.10 is not applicable: L = {} m ({rule}) is outside 4 m to 100 m, \
                 so the static method is not allowed and a dynamic analysis is required",
                format_sig(l, 5)
            ),
        };
    };
    // Each bound prints the same wherever it appears, rounded in its strict direction: the
    // lower up, the upper down (10.0799 Hz reads 10.07 Hz, never 10.08 Hz).
    let lower_text = if l <= 20.0 {
        format!("80/L = {}", q_limit(lim.lower, "Hz", true))
    } else {
        format!("23.58 L^-0.592 = {}", q_limit(lim.lower, "Hz", true))
    };
    // The bound nearer to being exceeded governs: lower/f1 against f1/upper.
    let (u_low, u_up) = (lim.lower / f1, f1 / lim.upper);
    let (limit, max) = if u_up > u_low {
        (lim.upper, true)
    } else {
        (lim.lower, false)
    };
    let (lower_formula, lower_subst) = if l <= 20.0 {
        (
            "n0,lower = 80 / L (4 m <= L <= 20 m)",
            format!("80 / {}", format_sig(l, 5)),
        )
    } else {
        (
            "n0,lower = 23.58 L^-0.592 (20 m < L <= 100 m)",
            format!("23.58 × {}^-0.592", format_sig(l, 5)),
        )
    };
    let working = vec![
        WorkingLine::new("span", &format!("L, {rule}"), String::new(), q(l, "m")),
        WorkingLine::new(
            "first natural frequency",
            "n0 = f1, mode 1 of the analysis",
            String::new(),
            q(f1, "Hz"),
        ),
        WorkingLine::new(
            "lower bound",
            lower_formula,
            lower_subst,
            q_limit(lim.lower, "Hz", true),
        ),
        WorkingLine::new(
            "upper bound",
            "n0,upper = 94.76 L^-0.748",
            format!("94.76 × {}^-0.748", format_sig(l, 5)),
            q_limit(lim.upper, "Hz", false),
        ),
        WorkingLine::new(
            "bound nearer to being crossed",
            "max(n0,lower / f1, f1 / n0,upper)",
            format!(
                "max({} / {}, {} / {})",
                q_limit(lim.lower, "Hz", true),
                q(f1, "Hz"),
                q(f1, "Hz"),
                q_limit(lim.upper, "Hz", false)
            ),
            if max { "upper" } else { "lower" }.to_string(),
        ),
        WorkingLine::new(
            "what it decides",
            if required {
                "required by the rule set: f1 must lie within the bounds"
            } else {
                "informative: the figure decides whether the static method may be used; a dynamic analysis was made anyway"
            },
            String::new(),
            String::new(),
        ),
    ];
    let verdict = match check {
        FrequencyCheck::Within { .. } => {
            "within the limits: the static method with Φ would be allowed (with the other \
             conditions of Figure 6.9, such as v <= 200 km/h)"
        }
        FrequencyCheck::BelowLower { .. } => {
            "below the lower limit: a dynamic analysis is required"
        }
        FrequencyCheck::AboveUpper { .. } => {
            "above the upper limit: a dynamic analysis is required"
        }
        FrequencyCheck::NotApplicable => "not applicable",
    };
    Measure {
        value: f1,
        limit,
        unit: "Hz",
        max,
        governing,
        informative: !required,
        working,
        detail: format!(
            "{mode}: f1 = {} Hz against {lower_text} <= n0 <= 94.76 L^-0.748 = {} for L = {} m ({rule}); {verdict}",
            format_sig(f1, 4),
            q_limit(lim.upper, "Hz", false),
            format_sig(l, 5)
        ),
    }
}

/// What the detail of a sweep-based code check says about the modes used against
/// EN 1991-2:2003 6.4.6.5(3).
fn modes_note(a: &Analysis) -> String {
    let f = &a.derived.frequencies_hz;
    let top = f.last().copied().unwrap_or(f64::NAN);
    let need = en::modes_cutoff_frequency(a.derived.f1_hz, f.get(2).copied()).ok();
    let base = format!("{} modes up to {} Hz", f.len(), format_sig(top, 4));
    match need {
        Some(n) if top >= n * (1.0 - 1e-6) => format!(
            "{base}, covering max(30 Hz, 1.5 f1, f3) = {} Hz of 6.4.6.5(3)",
            format_sig(n, 4)
        ),
        Some(n) => format!(
            "{base}, BELOW the max(30 Hz, 1.5 f1, f3) = {} Hz of 6.4.6.5(3)",
            format_sig(n, 4)
        ),
        None => base,
    }
}

/// The mode cut-off as a working line: how many modes, up to which frequency, against the
/// max(30 Hz, 1.5 f1, f3) of EN 1991-2:2003 6.4.6.5(3), and why the analysis stopped there.
fn modes_line(a: &Analysis) -> WorkingLine {
    let f = &a.derived.frequencies_hz;
    let top = f.last().copied().unwrap_or(f64::NAN);
    let need = en::modes_cutoff_frequency(a.derived.f1_hz, f.get(2).copied()).ok();
    let why = match &a.mode_cutoff {
        Some(c) => format!("cut-off raised by the rule set: {}", c.rule),
        None => "the design's own mode selection".to_string(),
    };
    let (subst, result) = match need {
        Some(n) => (
            format!(
                "max(30 Hz, 1.5 × {}, {}) = {}",
                q(a.derived.f1_hz, "Hz"),
                f.get(2).map(|x| q(*x, "Hz")).unwrap_or_else(|| "f3".into()),
                q(n, "Hz")
            ),
            format!(
                "{} modes up to {}{}",
                f.len(),
                q(top, "Hz"),
                if top >= n * (1.0 - 1e-6) {
                    ", covered"
                } else {
                    ", BELOW the cut-off"
                }
            ),
        ),
        None => (
            String::new(),
            format!("{} modes up to {}", f.len(), q(top, "Hz")),
        ),
    };
    WorkingLine::new(
        "modes included",
        &format!("every mode up to max(30 Hz, 1.5 f1, f3), 6.4.6.5(3); {why}"),
        subst,
        result,
    )
}

/// Peak deck acceleration against the limit for the design's track form, EN 1990:2002/A1:2005
/// A2.4.4.2.1(4)P.
pub(super) fn deck_acceleration_by_track(
    design: &Design,
    a: &Analysis,
    range: &CheckRange,
) -> Measure {
    let speed_factor = range.factor;
    let Some(track) = design.bridge.track else {
        return missing("bridge.track", "m/s^2", true);
    };
    let name = track.describe();
    let limit = en::deck_acceleration_limit(track);
    let idx = speeds_in_range(&a.speeds, range);
    let peak = super::sweep::peak_acceleration(design, a, range, &idx);
    let (acc, i) = (peak.value, peak.speed_index);
    let mut working = peak.working;
    working.push(modes_line(a));
    working.push(WorkingLine::new(
        "peak deck acceleration",
        "max |a(x, t)| over the passage, the deck and the points",
        String::new(),
        q(acc, "m/s^2"),
    ));
    working.push(WorkingLine::new(
        "limit",
        "A2.4.4.2.1(4)P: 3.5 m/s² ballasted, 5 m/s² direct fastening",
        name.to_string(),
        q_limit(limit, "m/s^2", false),
    ));
    Measure {
        working,
        value: acc,
        limit,
        unit: "m/s^2",
        max: true,
        governing: peak.governing,
        informative: false,
        detail: format!(
            "peak deck acceleration {} m/s^2 at {} km/h (speeds up to {} × {} km/h = {} km/h) against {} m/s^2 for {name}; {}",
            format_sig(acc, 4),
            format_sig(ms_to_kmh(a.speeds[i]), 4),
            format_sig(speed_factor, 3),
            format_sig(ms_to_kmh(design.design_speed), 4),
            format_sig(ms_to_kmh(speed_factor * design.design_speed), 4),
            format_sig(limit, 3),
            modes_note(a)
        ),
    }
}

/// The trains run against the set EN 1991-2:2003 6.4.6.1.1 and Table 6.4 require for the
/// structure ([`crate::trains::required`]): one span is simply supported, several continuous,
/// for the longest span. The real trains of the library that the design runs join the set (the
/// code asks for them in addition). The value is the number of required trains not run, the
/// limit 0; the detail names the missing trains.
pub(super) fn train_selection(design: &Design) -> Measure {
    use crate::trains::{self, required};
    let spans = design.bridge.beam.spans.len();
    let l = design.bridge.beam.longest_span();
    let structure = required::Structure::of_line_beam(spans);
    let Ok(set) = required::required_trains(structure, l) else {
        return missing("bridge.spans", "trains", true);
    };
    // A real train of the library runs under its title ("ICE 3 / Velaro E (AVE S103)"); it is
    // matched, required and named by its library id ("ice-3").
    let real_id = |n: &str| {
        let id = trains::normalize(n);
        trains::REAL_TRAINS
            .iter()
            .find(|r| r.id == id || trains::normalize(r.title) == id)
            .map(|r| r.id)
    };
    let run: Vec<&str> = design
        .trains
        .iter()
        .map(|t| real_id(&t.load.name).unwrap_or(t.load.name.as_str()))
        .collect();
    let real: Vec<&str> = run
        .iter()
        .copied()
        .filter(|n| real_id(n).is_some())
        .collect();
    let set = set.with_real_trains(real);
    let absent = set.missing(run.iter().copied());
    let display = |ids: &[String]| {
        ids.iter()
            .map(|id| display_train_id(id))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let verdict = if absent.is_empty() {
        format!("all {} required trains were run", set.ids.len())
    } else {
        let hint = if absent.iter().any(|id| id == required::HSLM_B) {
            format!(
                "; HSLM-B runs with its N and d read from EN 1991-2:2003 Figure 6.14: add `{}` \
                 to `trains` (for example `{}`)",
                trains::hslm_b::DESIGN_FORM,
                trains::hslm_b::EXAMPLE
            )
        } else {
            String::new()
        };
        format!(
            "{} of {} required trains not run: {}{hint}",
            absent.len(),
            set.ids.len(),
            display(&absent)
        )
    };
    Measure {
        value: absent.len() as f64,
        limit: 0.0,
        unit: "trains",
        max: true,
        governing: Governing {
            case: Some(span_case(span_rule(design), l)),
            ..Default::default()
        },
        informative: false,
        working: vec![
            WorkingLine::new(
                "structure",
                &format!("{}, {}", set.clause, set.reason),
                format!(
                    "{} span{}, L = {}",
                    spans,
                    if spans == 1 { "" } else { "s" },
                    q(l, "m")
                ),
                format!("{} trains required", set.ids.len()),
            ),
            WorkingLine::new(
                "required trains",
                "Table 6.4 and the real trains run",
                display(&set.ids),
                String::new(),
            ),
            WorkingLine::new(
                "trains run",
                "from the design file",
                run.join(", "),
                format!("{} run", run.len()),
            ),
            WorkingLine::new(
                "not run",
                "required and not run",
                if absent.is_empty() {
                    "none".to_string()
                } else {
                    display(&absent)
                },
                format!("{} trains", absent.len()),
            ),
        ],
        detail: format!(
            "{verdict}; required by {}: {} ({})",
            set.clause,
            display(&set.ids),
            set.reason
        ),
    }
}

/// A library id as the code writes it: "hslm-a4" as HSLM-A4, "ice-2" as ICE-2.
fn display_train_id(id: &str) -> String {
    id.to_ascii_uppercase()
}
