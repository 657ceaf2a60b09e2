//! What the HTML and the PDF templates of the design report share beyond the view: the check
//! rows with their utilization bars, the pass/fail counts, the resonance range and the figure
//! captions (the DAF figure's lead, the time history's with its DAF, the mode shapes' sign
//! convention) and their additions. Display shaping only.

use crate::rules::Status;
use serde::Serialize;

use super::view::{CheckRow, MeasuredMark, ReportView, TrainCurves, fmt_fixed};

/// A check row with its utilization bar, shared by the HTML and PDF templates.
#[derive(Serialize)]
pub(super) struct Row<'a> {
    #[serde(flatten)]
    pub row: &'a CheckRow,
    /// Bar length as a fraction of the bar, 0 to 1 (a non-finite utilization fills it).
    pub bar: f64,
    /// Bar width in percent of the cell, 0 to 100.
    pub bar_pct: String,
    /// True when the utilization exceeds 1 (never for an informative check, which has no
    /// limit to exceed).
    pub over: bool,
}

/// What the speed figures' captions add for several trains and for measurements, shared by
/// the HTML and PDF templates (empty strings when there is nothing to add).
#[derive(Serialize)]
pub(super) struct Captions {
    pub daf: String,
    pub acceleration: String,
    pub deflection: String,
    /// The DAF figure's first sentence: what the figure draws (the limit only when the rule
    /// set has one).
    pub daf_lead: String,
    /// The time history's caption: what is drawn and the DAF read off it, with the numbers of
    /// the check that governs there (empty without a history).
    pub history: String,
    /// The mode shapes' caption with their normalisation and sign convention.
    pub modes: String,
}

/// The DAF figure's first sentence and, without a DAF limit, what the ring marks and where
/// the rule set uses the dynamic factor instead.
fn daf_lead(view: &ReportView) -> String {
    let s = &view.plots.sweep;
    let eta = "top axis: frequency ratio η = v / (l f1).";
    if s.daf_limit.is_some() {
        return format!(
            "Dynamic amplification factor against speed at each evaluation point, with the limit, the design speed and the governing case; {eta}"
        );
    }
    let ring = match &s.daf_peak {
        Some(p) => format!(
            " The ring marks the largest DAF of the sweep: {} at {} km/h, train {}, at {}.",
            p.text,
            fmt_fixed(p.speed_kmh, 0),
            p.train,
            s.points.get(p.point).map_or("", |x| x.label.as_str())
        ),
        None => String::new(),
    };
    let used = match &s.daf_used_by {
        Some(code) => format!(
            " The dynamic factor is used in check {code}, the EN 1991-2:2003 6.4.6.5(3) comparison of load effects, as φ'dyn = DAF − 1 in the trains' side (1 + φ'dyn + φ''/2) × their static effect."
        ),
        None => String::new(),
    };
    crate::units::keep_units_on_line(&format!(
        "Dynamic amplification factor against speed at each evaluation point, with the design speed; {eta} The rule set has no DAF limit, so no limit line is drawn.{ring}{used}"
    ))
}

/// The time history's caption.
fn history_caption(view: &ReportView) -> String {
    let Some(h) = &view.plots.history else {
        return String::new();
    };
    let mut out = format!(
        "Deflection and acceleration time histories at {}, at the governing speed {} km/h",
        h.point_label,
        fmt_fixed(h.speed_kmh, 0)
    );
    if let Some(t) = &h.train {
        out.push_str(&format!(", train {t}"));
    }
    out.push_str(". Deflection downward negative.");
    if !h.static_deflection_mm.is_empty() {
        out.push_str(" Solid: the dynamic deflection; dashed black: the static deflection of the same train crawling (exact statics), at the same head positions.");
    }
    if let (Some(a), Some(b)) = (h.entry_s, h.exit_s) {
        out.push_str(&format!(
            " Grey dashed verticals: the head of the train enters the bridge (t = {} s) and its tail leaves it (t = {} s).",
            crate::units::format_sig(a, 4),
            crate::units::format_sig(b, 4)
        ));
    }
    if let (Some(d), Some(st)) = (&h.deflection_peak, &h.static_peak)
        && !h.daf_text.is_empty()
    {
        out.push_str(&format!(
            " DAF = dynamic peak / static peak = {} / {} = {}",
            d.text, st.text, h.daf_text
        ));
        match (&h.check, h.check_is_daf) {
            (Some(code), true) => out.push_str(&format!(", the value of check {code}.")),
            (Some(code), false) => out.push_str(&format!(
                " at this point and speed (check {code} governs here; its working gives its numbers)."
            )),
            (None, _) => out.push_str(" at this point and speed."),
        }
    }
    crate::units::keep_units_on_line(&out)
}

/// The mode shapes' caption: the normalisation and sign the view's shapes carry
/// (`report::build`), and the direction the figure draws.
fn modes_caption() -> String {
    "First mode shapes of the beam. Each shape φ_n(x) is scaled to max |φ_n| = 1 and signed so that its largest ordinate points downward, the direction of the load (a mode's sign is arbitrary); drawn as the beam deflects: downward, the direction of the load, is down (negative ordinate).".to_string()
}

fn names(n: usize) -> String {
    match n {
        1 => "the train".into(),
        2 => "both trains".into(),
        3 => "the three trains".into(),
        n => format!("the {n} trains"),
    }
}

/// " Thin dashed lines: ..." for the per-train curves of a figure, "" without them.
fn train_note(view: &ReportView, t: Option<&TrainCurves>) -> String {
    let Some(t) = t else {
        return String::new();
    };
    let at = view
        .plots
        .sweep
        .points
        .get(t.point)
        .map(|p| p.label.as_str())
        .unwrap_or("the governing point");
    let list: Vec<&str> = t.curves.iter().map(|c| c.train.as_str()).collect();
    let which = if t.all_shown {
        format!("each of the {} trains", t.train_count)
    } else {
        format!(
            "{} with the highest peaks of the {} ({}); the other trains are inside the envelope and not drawn",
            names(t.curves.len()),
            t.train_count,
            list.join(", ")
        )
    };
    format!(
        " Solid lines: the envelope over all {} trains at each point. Thin dashed lines: {which}, at {at}, the governing point.",
        t.train_count
    )
}

fn measured_note(m: &[MeasuredMark], what: &str) -> String {
    if m.is_empty() {
        String::new()
    } else {
        format!(" Triangles: {what}.")
    }
}

pub(super) fn captions(view: &ReportView) -> Captions {
    let s = &view.plots.sweep;
    Captions {
        daf_lead: daf_lead(view),
        history: history_caption(view),
        modes: modes_caption(),
        daf: format!(
            "{}{}",
            train_note(view, s.daf_trains.as_ref()),
            measured_note(
                &s.measured_daf,
                "measured peak deflection / computed static deflection at that point and speed"
            )
        ),
        acceleration: format!(
            "{}{}",
            train_note(view, s.acceleration_trains.as_ref()),
            measured_note(&s.measured_acceleration_m_s2, "measured peak accelerations")
        ),
        deflection: format!(
            "{}{}",
            train_note(view, s.deflection_trains.as_ref()),
            measured_note(&s.measured_deflection_mm, "measured peak deflections")
        ),
    }
}

/// The check rows with their utilization bars.
pub(super) fn rows(view: &ReportView) -> Vec<Row<'_>> {
    view.checks
        .iter()
        .map(|row| {
            let u = if row.utilization.is_finite() {
                row.utilization.clamp(0.0, 1.0)
            } else {
                1.0
            };
            Row {
                row,
                bar: u,
                bar_pct: format!("{:.1}", 100.0 * u),
                over: row.status != Status::Info
                    && (row.utilization > 1.0 || row.utilization.is_nan()),
            }
        })
        .collect()
}

/// Check counts for the verdict line: informative checks are counted apart, never as passes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub(super) struct Counts {
    /// Checks that can fail (all but the informative ones).
    pub n_counted: usize,
    pub n_pass: usize,
    pub n_fail: usize,
    pub n_info: usize,
}

pub(super) fn counts(view: &ReportView) -> Counts {
    let n_info = view
        .checks
        .iter()
        .filter(|c| c.status == Status::Info)
        .count();
    let n_pass = view
        .checks
        .iter()
        .filter(|c| c.status == Status::Pass)
        .count();
    let n_counted = view.checks.len() - n_info;
    Counts {
        n_counted,
        n_pass,
        n_fail: n_counted - n_pass,
        n_info,
    }
}

/// The document's number and revision for the running header of every printed page, e.g.
/// "Doc. GW-CALC-0042, rev. C" (empty when the design's `document:` gives neither), so that a
/// page taken out of the report still says which issue it belongs to.
pub(super) fn document_id(view: &ReportView) -> String {
    let d = &view.cover.document;
    let (n, r) = (d.number.trim(), d.revision.trim());
    match (n.is_empty(), r.is_empty()) {
        (true, true) => String::new(),
        (false, true) => format!("Doc. {n}"),
        (true, false) => format!("Rev. {r}"),
        (false, false) => format!("Doc. {n}, rev. {r}"),
    }
}

/// The resonance diagram's speed range as displayed, e.g. "20 to 600 km/h".
pub(super) fn range_text(view: &ReportView) -> String {
    let r = &view.plots.resonance;
    format!(
        "{} to {} km/h",
        fmt_fixed(r.speed_from_kmh, 0),
        fmt_fixed(r.speed_to_kmh, 0)
    )
}
