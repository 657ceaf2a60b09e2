//! Report rendering: one view model ([`ReportView`]) rendered to HTML (tera), PDF (typst),
//! SVG plots (plotters) and the results workbook (`.xlsx`). It re-shapes results for display
//! and writes files atomically; it computes no physics.
//!
//! Modules depend one way, without cycles: `view`, `error` and `templates` are leaves;
//! `plots` draws from `view`; `context` holds what the HTML and PDF templates share;
//! `typeset` compiles any Typst template to PDF; `html`, `pdf`, `workbook`, `compare` and
//! `study` render; `build` fills the view from domain results (reading the predicted resonance
//! speeds from `plots`); this file ties them together.

pub mod build;
pub mod compare;
mod context;
pub mod error;
pub mod html;
pub mod pdf;
pub mod plots;
pub mod study;
pub mod templates;
mod typeset;
pub mod view;
pub mod workbook;

use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

pub use error::ReportError;
pub use view::ReportView;

/// Renders the HTML report. Templates come from the binary unless `templates_dir` holds a
/// `report.html`, which then replaces the built-in one.
pub fn render_html(view: &ReportView, templates_dir: Option<&Path>) -> Result<String, ReportError> {
    let plots = plots::draw_all(view)?;
    html::render(view, &plots, templates_dir)
}

/// Renders the PDF report (A4, fonts embedded, vector plots).
pub fn render_pdf(view: &ReportView) -> Result<Vec<u8>, ReportError> {
    let plots = plots::draw_all(view)?;
    pdf::render(view, &plots)
}

/// Both formats from one drawing of the figures: what a command writing HTML and PDF together
/// should call (same content as [`render_html`] and [`render_pdf`], half the plotting).
pub fn render_both(
    view: &ReportView,
    templates_dir: Option<&Path>,
) -> Result<(String, Vec<u8>), ReportError> {
    let plots = plots::draw_all(view)?;
    // The two renderings share nothing but the view and the figures: on two cores the PDF's
    // layout (most of a small report's time) runs beside the HTML.
    let (html, pdf) = rayon::join(
        || html::render(view, &plots, templates_dir),
        || pdf::render(view, &plots),
    );
    Ok((html?, pdf?))
}

/// The report view of a checked design: the view [`build::build`] makes from the check's own
/// result, with the load-effect comparison, each measured history beside the computed passage
/// at its speed, and the governing passage's train named when there are several. It reads
/// what the check computed and analyses nothing again: the only passages it runs are the ones
/// its figures draw (the governing case's history, and one per measured history).
pub fn view(
    c: &crate::pipeline::Checked,
    design_file: &str,
    date: &str,
) -> Result<ReportView, crate::pipeline::CheckError> {
    let governing = c.governing_passage()?;
    let d = &c.design.design;
    let mut view = build::build(
        d,
        &c.rules.rules,
        &c.analysis,
        &c.outcome.findings,
        c.outcome.status,
        governing.as_ref().map(|(_, _, p)| p),
        &build::Provenance {
            design_file,
            design_sha256: &c.design.sha256,
            rules_file: &c.rules.file,
            rules_sha256: &c.rules.sha256,
            date,
        },
    );
    view.load_effects = c.outcome.comparison.as_ref().map(build::load_effects);
    view.plots.measured_histories = c
        .measured_passages()?
        .iter()
        .filter_map(|m| {
            build::measured_history(
                d,
                &m.passage,
                &m.train,
                m.point,
                &m.history.file,
                &m.history.time_s,
                &m.history.deflection_mm,
            )
        })
        .collect();
    // With several trains, the history figure says whose passage it is.
    if let (Some(h), Some((_, train, _))) = (view.plots.history.as_mut(), &governing)
        && d.trains.len() > 1
    {
        h.train = d.trains.get(*train).map(|t| t.load.name.clone());
    }
    Ok(view)
}

/// Writes `bytes` to `path` whole or not at all: a temporary file in the same folder, flushed
/// to disk, then renamed over `path`. On failure the temporary file is removed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    crate::atomic::write_atomic(path, bytes).map_err(|source| ReportError::Write {
        path: path.to_path_buf(),
        source,
    })
}

/// The report date, YYYY-MM-DD in UTC: from `SOURCE_DATE_EPOCH` (seconds since 1970) when it
/// is set and valid, otherwise today. Reproducible builds set it so the same inputs give the
/// same bytes.
pub fn report_date() -> String {
    let secs = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .unwrap_or_else(|| {
            SystemTime::now()
                .duration_since(UNIX_EPOCH)
                .map(|d| d.as_secs() as i64)
                .unwrap_or(0)
        });
    date_from_unix(secs)
}

/// UTC calendar date of a Unix time in seconds, YYYY-MM-DD (proleptic Gregorian; days to civil
/// date after H. Hinnant's `civil_from_days`).
pub fn date_from_unix(secs: i64) -> String {
    let days = secs.div_euclid(86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Known dates: the epoch, a leap day, the last second of 1999, and 2038-01-19 (2^31 s).
    #[test]
    fn unix_dates() {
        assert_eq!(date_from_unix(0), "1970-01-01");
        assert_eq!(date_from_unix(951_782_400), "2000-02-29");
        assert_eq!(date_from_unix(946_684_799), "1999-12-31");
        assert_eq!(date_from_unix(2_147_483_647), "2038-01-19");
        assert_eq!(date_from_unix(-1), "1969-12-31");
    }

    #[test]
    fn atomic_write_replaces_whole_and_leaves_nothing_on_failure() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.html");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        let bad = dir.path().join("missing-dir").join("r.html");
        assert!(matches!(
            write_atomic(&bad, b"x"),
            Err(ReportError::Write { .. })
        ));
        // Renaming over a folder fails after the temporary file was written: it must go.
        let folder = dir.path().join("taken");
        std::fs::create_dir(&folder).unwrap();
        assert!(matches!(
            write_atomic(&folder, b"x"),
            Err(ReportError::Write { .. })
        ));
        std::fs::remove_dir(&folder).unwrap();
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("r.html")]);
    }
}
