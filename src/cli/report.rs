//! `guideway report`: the library's check, rendered as the HTML and PDF report and written
//! with the JSON result (and, with `--xlsx`, the results workbook). Everything is rendered
//! before anything is written, and the files are written all or none: each to a temporary
//! first, renamed into place only when every one was written. A failing design still gets
//! its report and exits 1.

use super::CliError;
use super::args::ReportArgs;
use super::check::{self, check_design};
use guideway::report;
use std::path::PathBuf;

pub fn run(a: &ReportArgs) -> Result<i32, CliError> {
    let stem = a
        .file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "report".into());
    // What was asked for is written: the files named with --html, --pdf, --json and --xlsx,
    // and, for those of the three not named, the default files (`<name>.html`, `.pdf`,
    // `.json`) in --out-dir, or in the current folder when no output is named at all.
    let named = a.html.is_some() || a.pdf.is_some() || a.json.is_some() || a.xlsx.is_some();
    let defaults = a.out_dir.is_some() || !named;
    let dir = a.out_dir.clone().unwrap_or_else(|| PathBuf::from("."));
    let default = |given: &Option<PathBuf>, ext: &str| {
        given
            .clone()
            .or_else(|| defaults.then(|| dir.join(format!("{stem}.{ext}"))))
    };
    let html_path = default(&a.html, "html");
    let pdf_path = default(&a.pdf, "pdf");
    let json_path = default(&a.json, "json");
    let outputs: Vec<&std::path::Path> = [&html_path, &pdf_path, &json_path, &a.xlsx]
        .into_iter()
        .filter_map(|p| p.as_deref())
        .collect();
    // The template a --templates folder gives is an input like the design.
    if let Some(t) = &a.templates {
        super::refuse_outputs_over_inputs(&outputs, &[&t.join("report.html")])?;
    }
    let c = check_design(
        &a.file,
        a.rules.as_deref(),
        a.paths.policy(),
        &outputs,
        "report",
    )?;
    // Folders an output names are created as --out-dir's is, once the input is known to be
    // valid (an invalid input writes nothing), so that a missing folder does not fail the
    // run after the analysis.
    for folder in a
        .out_dir
        .iter()
        .map(PathBuf::as_path)
        .chain(outputs.iter().filter_map(|p| p.parent()))
        .filter(|f| !f.as_os_str().is_empty())
    {
        std::fs::create_dir_all(folder).map_err(|e| CliError::Write {
            path: folder.display().to_string(),
            reason: e.to_string(),
        })?;
    }
    let date = report::report_date();
    let view = report::view(&c, &a.file.display().to_string(), &date)?;
    // Only the formats asked for are rendered (the PDF takes seconds).
    let rendered = match (&html_path, &pdf_path) {
        (Some(_), Some(_)) => {
            report::render_both(&view, a.templates.as_deref()).map(|(h, p)| (Some(h), Some(p)))
        }
        (Some(_), None) => {
            report::render_html(&view, a.templates.as_deref()).map(|h| (Some(h), None))
        }
        (None, Some(_)) => report::render_pdf(&view).map(|p| (None, Some(p))),
        (None, None) => Ok((None, None)),
    };
    let (html, pdf) = rendered.map_err(|e| match e {
        report::ReportError::TemplateRead { .. } | report::ReportError::Html { .. } => {
            CliError::Usage {
                message: e.to_string(),
                hint: Some("check the templates folder given with --templates".into()),
            }
        }
        other => CliError::Write {
            path: "report".into(),
            reason: other.to_string(),
        },
    })?;
    let json = json_path.as_ref().map(|_| c.document.to_json());
    let xlsx = match &a.xlsx {
        Some(p) => Some((
            p,
            report::workbook::render(&view).map_err(|e| CliError::Write {
                path: p.display().to_string(),
                reason: e.to_string(),
            })?,
        )),
        None => None,
    };
    let mut files: Vec<(&std::path::Path, &[u8])> = vec![];
    if let (Some(p), Some(h)) = (&html_path, &html) {
        files.push((p, h.as_bytes()));
    }
    if let (Some(p), Some(b)) = (&pdf_path, &pdf) {
        files.push((p, b.as_slice()));
    }
    if let (Some(p), Some(j)) = (&json_path, &json) {
        files.push((p, j.as_bytes()));
    }
    if let Some((p, bytes)) = &xlsx {
        files.push((p, bytes.as_slice()));
    }
    // All or none: a later failure (a full disk, a folder in the way) replaces nothing.
    super::write_all(&files)?;
    let written: Vec<String> = files.iter().map(|(p, _)| p.display().to_string()).collect();
    super::diagnostic(&format!(
        "{}: {} — wrote {}",
        c.document.design.project,
        c.document.status.label(),
        written.join(", ")
    ));
    Ok(check::exit_for(&c.document))
}
