//! The span-study report (`guideway compare BASE --study span=... --html/--pdf`): a view model
//! of one span study ([`StudyView`]) and its HTML (tera, `templates/study.html`) and PDF
//! (typst, `templates/study.typ`) renderings, with one figure of every check's utilization
//! against span length drawn by [`super::plots`]. It re-shapes the study document for display
//! and computes nothing.

use serde::{Deserialize, Serialize};

use super::error::ReportError;
use super::plots;
use super::templates;
use super::view::fmt_utilization;
use crate::format::compare::StudyDocument;
use crate::units::{format_sig, keep_units_on_line};

/// The built-in HTML template of the study.
pub const HTML_TEMPLATE: &str = templates::STUDY_HTML;
/// Its registered name (the `.html` suffix turns autoescape on).
pub const HTML_TEMPLATE_NAME: &str = templates::STUDY_HTML_NAME;
/// The built-in Typst template of the study.
pub const TYPST_TEMPLATE: &str = templates::STUDY_TYP;

/// Everything the study report shows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyView {
    /// The base design file, as given (user text).
    pub base: String,
    /// The rule set, as displayed: title, id and version.
    pub rules_text: String,
    /// How the section follows the span.
    pub section: String,
    /// Report date, YYYY-MM-DD (see `report::report_date`).
    pub date: String,
    /// guideway version that made the report.
    pub guideway_version: String,
    /// The check codes, in rule-set order: the table's columns.
    pub check_ids: Vec<String>,
    /// One row per span length, ascending.
    pub rows: Vec<StudyViewRow>,
    /// Where each check governs: "SHM-F1 from 15 m to 22 m".
    pub governs: Vec<String>,
    /// The shortest span length at which each check fails, per check (`check_ids` order):
    /// "fails first at 31 m", or "passes at every span studied".
    pub first_failure: Vec<String>,
    /// Span lengths, m, ascending (the figure's x).
    pub spans_m: Vec<f64>,
    /// Utilization per check (`check_ids` order), one value per span length.
    pub utilizations: Vec<Vec<f64>>,
}

/// One span length of the study, as displayed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyViewRow {
    /// Every span, m: "25 + 25".
    pub spans_text: String,
    pub f1_text: String,
    /// Utilization per check, displayed.
    pub cells: Vec<String>,
    pub worst_text: String,
    pub governing_check: String,
    /// "PASS" or "FAIL".
    pub status: String,
}

impl StudyView {
    /// The view of `doc`, dated `date`.
    pub fn build(doc: &StudyDocument, date: &str) -> Self {
        let m = |x: f64| format_sig(x, 5);
        let rows = doc
            .rows
            .iter()
            .map(|r| StudyViewRow {
                spans_text: r
                    .spans_m
                    .iter()
                    .map(|x| m(*x))
                    .collect::<Vec<_>>()
                    .join(" + "),
                f1_text: format_sig(r.f1_hz, 4),
                cells: r.utilizations.iter().map(|u| fmt_utilization(*u)).collect(),
                worst_text: fmt_utilization(r.worst_utilization),
                governing_check: r.governing_check.clone(),
                status: r.status.label().to_string(),
            })
            .collect();
        let governs: Vec<String> = doc
            .governs
            .iter()
            .map(|g| {
                if g.from_span_m == g.to_span_m {
                    format!("{} at {} m", g.check, m(g.from_span_m))
                } else {
                    format!(
                        "{} from {} m to {} m",
                        g.check,
                        m(g.from_span_m),
                        m(g.to_span_m)
                    )
                }
            })
            .collect();
        let utilizations: Vec<Vec<f64>> = (0..doc.check_ids.len())
            .map(|k| {
                doc.rows
                    .iter()
                    .map(|r| r.utilizations.get(k).copied().unwrap_or(f64::NAN))
                    .collect()
            })
            .collect();
        let first_failure: Vec<String> = utilizations
            .iter()
            .map(|u| {
                match doc
                    .rows
                    .iter()
                    .zip(u)
                    .find(|(_, u)| !(u.is_finite() && **u <= 1.0 + 1e-9))
                {
                    Some((r, _)) => format!("fails first at {} m", m(r.span_m)),
                    None => "passes at every span studied".into(),
                }
            })
            .collect();
        StudyView {
            base: doc.base.clone(),
            rules_text: format!(
                "{} ({}, version {})",
                doc.rules.title, doc.rules.id, doc.rules.version
            ),
            section: doc.section.clone(),
            date: date.into(),
            guideway_version: doc.guideway_version.clone(),
            check_ids: doc.check_ids.clone(),
            rows,
            // A number and its unit never split across lines, as in the design report.
            governs: governs
                .iter()
                .map(|g: &String| keep_units_on_line(g))
                .collect(),
            first_failure: first_failure
                .iter()
                .map(|f: &String| keep_units_on_line(f))
                .collect(),
            spans_m: doc.rows.iter().map(|r| r.span_m).collect(),
            utilizations,
        }
    }
}

#[derive(Serialize)]
struct Context<'a> {
    #[serde(flatten)]
    view: &'a StudyView,
    /// The figure for HTML; the PDF gets it as bytes beside the data instead.
    #[serde(skip_serializing_if = "Option::is_none")]
    figure: Option<&'a str>,
    /// The report stylesheet (HTML only).
    #[serde(skip_serializing_if = "str::is_empty")]
    style: &'static str,
}

/// The study's figure as SVG: every check's utilization against span length, with the line
/// at 1 above which a check fails.
pub fn figure(view: &StudyView) -> Result<String, ReportError> {
    let series: Vec<plots::Overlay<'_>> = view
        .check_ids
        .iter()
        .zip(&view.utilizations)
        .map(|(id, u)| plots::Overlay {
            label: id.clone(),
            x: &view.spans_m,
            y: u,
        })
        .collect();
    plots::study_plot(&series)
}

/// The study as one self-contained HTML page.
pub fn render_html(view: &StudyView, figure: &str) -> Result<String, ReportError> {
    let html_err = |e: tera::Error| ReportError::Html {
        template: HTML_TEMPLATE_NAME.to_string(),
        message: e.to_string(),
    };
    let mut tera = tera::Tera::default();
    tera.add_raw_template(HTML_TEMPLATE_NAME, HTML_TEMPLATE)
        .map_err(html_err)?;
    let ctx = Context {
        view,
        figure: Some(figure),
        style: templates::STYLE,
    };
    let ctx = tera::Context::from_serialize(&ctx).map_err(html_err)?;
    tera.render(HTML_TEMPLATE_NAME, &ctx).map_err(html_err)
}

/// The study as PDF (A4, fonts embedded, the figure as vectors); data goes in as JSON.
pub fn render_pdf(view: &StudyView, figure: &str) -> Result<Vec<u8>, ReportError> {
    let json = serde_json::to_string(&Context {
        view,
        figure: None,
        style: "",
    })?;
    super::typeset::compile(
        TYPST_TEMPLATE,
        "study.typ",
        json,
        &[("utilization", figure)],
        &view.date,
    )
}
