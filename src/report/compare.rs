//! The comparison report (`guideway compare --html/--pdf`): a view model of several ranked
//! designs ([`CompareView`]) and its HTML (tera, `templates/compare.html`) and PDF (typst,
//! `templates/compare.typ`) renderings, with the overlaid speed figures drawn by
//! [`super::plots`] from the series this module picks. It re-shapes results for display and computes no physics beyond taking
//! the envelope over evaluation points and trains of each design's sweep.

use serde::{Deserialize, Serialize};

use super::error::ReportError;
use super::plots::{self, Overlay};
use super::templates;
use super::view::{fmt_fixed, fmt_utilization};
use crate::analysis::{Analysis, Metric};
use crate::format::compare::CompareDocument;
use crate::rules::{Figure, Kind};
use crate::units::{keep_units_on_line, ms_to_kmh};

/// The built-in HTML template of the comparison.
pub const HTML_TEMPLATE: &str = templates::COMPARE_HTML;
/// Its registered name (the `.html` suffix turns autoescape on).
pub const HTML_TEMPLATE_NAME: &str = templates::COMPARE_HTML_NAME;
/// The built-in Typst template of the comparison.
pub const TYPST_TEMPLATE: &str = templates::COMPARE_TYP;

/// Everything the comparison report shows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompareView {
    /// "PASS" when every design passes, else "FAIL".
    pub status: String,
    /// How many designs pass.
    pub n_pass: usize,
    /// The rule set used, as displayed: the `--rules` override, or "each design's own".
    pub rules_text: String,
    /// Report date, YYYY-MM-DD (see `report::report_date`).
    pub date: String,
    /// guideway version that made the report.
    pub guideway_version: String,
    /// The designs, ranked best first.
    pub designs: Vec<CompareDesign>,
    /// Every check code, in the order first met.
    pub check_codes: Vec<String>,
    /// The comparison table: one row per quantity, one cell per design (ranked).
    pub rows: Vec<CompareRow>,
    /// DAF limit, when every design that has a DAF check has the same limit.
    pub daf_limit: Option<f64>,
    /// Acceleration limit in m/s², when every design that has one agrees.
    pub acceleration_limit_m_s2: Option<f64>,
    /// Design speed in km/h, when every design has the same.
    pub design_speed_kmh: Option<f64>,
}

/// One design of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompareDesign {
    /// 1 = best.
    pub rank: usize,
    /// The design's name in the comparison (user text).
    pub name: String,
    /// Project name (user text).
    pub project: String,
    /// "PASS" or "FAIL".
    pub status: String,
    /// Worst utilization as displayed.
    pub worst_text: String,
    /// The check with the worst utilization.
    pub governing_check: String,
    /// The envelope curves against speed.
    pub curves: DesignCurves,
}

/// One design's sweep: at each speed, the envelope over its evaluation points and trains.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct DesignCurves {
    /// Speeds in km/h, ascending.
    pub speeds_kmh: Vec<f64>,
    /// DAF per speed.
    pub daf: Vec<f64>,
    /// Peak dynamic deflection per speed, mm.
    pub deflection_mm: Vec<f64>,
    /// Peak acceleration per speed, m/s².
    pub acceleration_m_s2: Vec<f64>,
}

/// One row of the comparison table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompareRow {
    /// What the row shows.
    pub label: String,
    /// One cell per design, ranked.
    pub cells: Vec<String>,
}

impl DesignCurves {
    /// The envelope over every evaluation point and every train of `a`, per speed.
    pub fn from_analysis(a: &Analysis) -> Self {
        let points = a
            .trains
            .first()
            .and_then(|t| t.sweep.speeds.first())
            .map_or(0, |s| s.points.len());
        let env = |metric: Metric, scale: f64| -> Vec<f64> {
            (0..a.speeds.len())
                .map(|i| {
                    (0..points)
                        .map(|j| a.envelope(i, j, |p| metric.of(p)).1 * scale)
                        .fold(f64::NAN, f64::max)
                })
                .collect()
        };
        DesignCurves {
            speeds_kmh: a.speeds.iter().map(|v| ms_to_kmh(*v)).collect(),
            daf: env(Metric::Daf, 1.0),
            deflection_mm: env(Metric::Deflection, 1e3),
            acceleration_m_s2: env(Metric::Acceleration, 1.0),
        }
    }
}

/// The one value all `values` share (to a relative 1e-9), if they do and there is one.
fn common(values: impl IntoIterator<Item = f64>) -> Option<f64> {
    let mut it = values.into_iter();
    let first = it.next()?;
    it.all(|v| (v - first).abs() <= 1e-9 * first.abs().max(1.0))
        .then_some(first)
}

impl CompareView {
    /// The view of a ranked comparison. `curves` holds each design's curves under its name
    /// (as in `doc.designs[..].name`); a design without curves draws none.
    pub fn build(doc: &CompareDocument, curves: &[(String, DesignCurves)], date: &str) -> Self {
        let (_, table) = doc.rows();
        let rows = table
            .into_iter()
            .map(|mut r| {
                let label = if r.is_empty() {
                    String::new()
                } else {
                    r.remove(0).trim().to_string()
                };
                // A number and its unit never split across lines, as in the design report.
                CompareRow {
                    label: keep_units_on_line(&label),
                    cells: r.iter().map(|c| keep_units_on_line(c)).collect(),
                }
            })
            .collect();
        let mut check_codes: Vec<String> = vec![];
        for d in &doc.designs {
            for c in &d.checks {
                if !check_codes.contains(&c.id) {
                    check_codes.push(c.id.clone());
                }
            }
        }
        // The limits drawn on a figure are those of the kinds the kind table draws there.
        let limit = |figure: Figure| {
            common(
                doc.designs
                    .iter()
                    .flat_map(|d| d.checks.iter())
                    .filter(|c| {
                        Kind::from_name(&c.kind).and_then(Kind::figure) == Some(figure)
                            && c.limit.is_finite()
                    })
                    .map(|c| c.limit),
            )
        };
        let designs: Vec<CompareDesign> = doc
            .designs
            .iter()
            .map(|d| CompareDesign {
                rank: d.rank,
                name: d.name.clone(),
                project: d.project.clone(),
                status: d.status.label().to_string(),
                worst_text: fmt_utilization(d.worst_utilization),
                governing_check: d.governing_check.clone(),
                curves: curves
                    .iter()
                    .find(|(n, _)| *n == d.name)
                    .map(|(_, c)| c.clone())
                    .unwrap_or_default(),
            })
            .collect();
        CompareView {
            status: doc.status.label().to_string(),
            n_pass: doc
                .designs
                .iter()
                .filter(|d| d.status == crate::rules::Status::Pass)
                .count(),
            rules_text: match &doc.rules_override {
                Some(r) => format!("{r}, for every design"),
                None => "each design's own rule set".into(),
            },
            date: date.into(),
            guideway_version: env!("CARGO_PKG_VERSION").into(),
            designs,
            check_codes,
            rows,
            daf_limit: limit(Figure::Daf),
            acceleration_limit_m_s2: limit(Figure::Acceleration),
            design_speed_kmh: common(doc.designs.iter().map(|d| d.design_speed_kmh)),
        }
    }
}

/// The three overlaid figures of a comparison, as SVG.
#[derive(Debug, Clone, Serialize)]
pub struct CompareFigures {
    pub daf: String,
    pub acceleration: String,
    pub deflection: String,
}

#[derive(Serialize)]
struct Context<'a> {
    #[serde(flatten)]
    view: &'a CompareView,
    /// The figures for HTML; the PDF gets them as bytes beside the data instead.
    #[serde(skip_serializing_if = "Option::is_none")]
    figures: Option<&'a CompareFigures>,
    passed: bool,
    n_fail: usize,
    limits: String,
    /// The report stylesheet (HTML only).
    #[serde(skip_serializing_if = "str::is_empty")]
    style: &'static str,
}

fn context<'a>(view: &'a CompareView, figures: Option<&'a CompareFigures>) -> Context<'a> {
    let mut limits = vec![];
    if let Some(l) = view.daf_limit {
        limits.push(format!("DAF limit {}", fmt_fixed(l, 3)));
    }
    if let Some(l) = view.acceleration_limit_m_s2 {
        limits.push(format!("acceleration limit {} m/s²", fmt_fixed(l, 2)));
    }
    Context {
        view,
        figures,
        passed: view.status == "PASS",
        n_fail: view.designs.len() - view.n_pass,
        limits: keep_units_on_line(&limits.join(", ")),
        style: if figures.is_some() {
            templates::STYLE
        } else {
            ""
        },
    }
}

/// Draws the figures of `view` once, for both formats: DAF, acceleration and deflection
/// against speed, one curve per design (the envelope over its points and trains), in rank
/// order.
pub fn figures(view: &CompareView) -> Result<CompareFigures, ReportError> {
    let series = |f: fn(&DesignCurves) -> &Vec<f64>| -> Vec<Overlay<'_>> {
        view.designs
            .iter()
            .map(|d| Overlay {
                label: format!("#{} {}", d.rank, d.name),
                x: &d.curves.speeds_kmh,
                y: f(&d.curves),
            })
            .collect()
    };
    Ok(CompareFigures {
        daf: plots::overlay_plot(
            "compare daf",
            "DAF (peak dynamic / peak static deflection)",
            &series(|c| &c.daf),
            view.daf_limit
                .map(|l| (l, format!("DAF limit {}", fmt_fixed(l, 3)))),
            view.design_speed_kmh,
            true,
        )?,
        acceleration: plots::overlay_plot(
            "compare acceleration",
            "peak acceleration (m/s²)",
            &series(|c| &c.acceleration_m_s2),
            view.acceleration_limit_m_s2
                .map(|l| (l, format!("acceleration limit {} m/s²", fmt_fixed(l, 2)))),
            view.design_speed_kmh,
            false,
        )?,
        deflection: plots::overlay_plot(
            "compare deflection",
            "peak dynamic deflection (mm)",
            &series(|c| &c.deflection_mm),
            None,
            view.design_speed_kmh,
            false,
        )?,
    })
}

/// The comparison as one self-contained HTML page.
pub fn render_html(view: &CompareView, figures: &CompareFigures) -> Result<String, ReportError> {
    let html_err = |e: tera::Error| ReportError::Html {
        template: HTML_TEMPLATE_NAME.to_string(),
        message: e.to_string(),
    };
    let mut tera = tera::Tera::default();
    tera.add_raw_template(HTML_TEMPLATE_NAME, HTML_TEMPLATE)
        .map_err(html_err)?;
    let ctx = tera::Context::from_serialize(&context(view, Some(figures))).map_err(html_err)?;
    tera.render(HTML_TEMPLATE_NAME, &ctx).map_err(html_err)
}

/// The comparison as PDF (A4, fonts embedded, vector figures); data goes in as JSON.
pub fn render_pdf(view: &CompareView, figures: &CompareFigures) -> Result<Vec<u8>, ReportError> {
    let json = serde_json::to_string(&context(view, None))?;
    super::typeset::compile(
        TYPST_TEMPLATE,
        "compare.typ",
        json,
        &[
            ("daf", &figures.daf),
            ("acceleration", &figures.acceleration),
            ("deflection", &figures.deflection),
        ],
        &view.date,
    )
}
