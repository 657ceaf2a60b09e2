//! The PDF report: compiles the embedded Typst template `templates/report.typ` through
//! `report::typeset` (which the comparison shares). The view model goes in as one JSON string
//! in `sys.inputs.data` and the figures as SVG bytes in `sys.inputs.figures`, never spliced
//! into markup, so user text always prints as text. The date comes from the view, never from
//! the clock.

use serde::Serialize;

use super::context::{self, Captions, Row};
use super::error::ReportError;
use super::plots::{Plots, ResonanceSpeed};
use super::view::ReportView;

/// The built-in Typst template.
pub const TEMPLATE: &str = super::templates::REPORT_TYP;

#[derive(Serialize)]
struct Data<'a> {
    #[serde(flatten)]
    view: &'a ReportView,
    rows: Vec<Row<'a>>,
    #[serde(flatten)]
    counts: context::Counts,
    resonance_speeds: &'a [ResonanceSpeed],
    resonance_range: String,
    has_history: bool,
    captions: Captions,
    /// Number and revision for the running header ([`context::document_id`]).
    document_id: String,
}

/// Renders `view` with its `plots` to PDF bytes.
pub fn render(view: &ReportView, plots: &Plots) -> Result<Vec<u8>, ReportError> {
    render_with_template(view, plots, TEMPLATE)
}

/// As [`render`], with another Typst template source (used to test error reporting).
pub fn render_with_template(
    view: &ReportView,
    plots: &Plots,
    template: &str,
) -> Result<Vec<u8>, ReportError> {
    let data = Data {
        view,
        rows: context::rows(view),
        counts: context::counts(view),
        resonance_speeds: &plots.resonance_speeds,
        resonance_range: context::range_text(view),
        has_history: plots.history.is_some(),
        captions: context::captions(view),
        document_id: context::document_id(view),
    };
    let json = serde_json::to_string(&data)?;
    let mut figures: Vec<(&str, &str)> = vec![
        ("daf", &plots.daf),
        ("acceleration", &plots.acceleration),
        ("deflection", &plots.deflection),
        ("resonance", &plots.resonance),
        ("modes", &plots.modes),
    ];
    if let Some(h) = &plots.history {
        figures.push(("history", h));
    }
    for (k, svg) in [
        ("daf-panels", &plots.daf_panels),
        ("deflection-panels", &plots.deflection_panels),
        ("acceleration-panels", &plots.acceleration_panels),
    ] {
        if let Some(svg) = svg {
            figures.push((k, svg));
        }
    }
    if let (Some(r), Some(k)) = (&plots.row, &plots.kink) {
        figures.push(("row", r));
        figures.push(("kink", k));
    }
    if let (Some(m), Some(v)) = (&plots.load_moment, &plots.load_shear) {
        figures.push(("load-moment", m));
        figures.push(("load-shear", v));
    }
    for (k, svg) in [
        ("model", &plots.model),
        ("axles", &plots.axles),
        ("deck-acceleration", &plots.deck_acceleration),
        ("deck-moment", &plots.deck_moment),
        ("deck-shear", &plots.deck_shear),
    ] {
        if let Some(svg) = svg {
            figures.push((k, svg));
        }
    }
    let keys: Vec<String> = (0..plots.measured_histories.len())
        .map(|i| format!("measured-history-{i}"))
        .collect();
    for (k, svg) in keys.iter().zip(&plots.measured_histories) {
        figures.push((k, svg));
    }
    super::typeset::compile(template, "report.typ", json, &figures, &view.cover.date)
}
