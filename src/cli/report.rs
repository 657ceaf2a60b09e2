//! `guideway report`: the library's check, rendered as the HTML and PDF report and written
//! with the JSON result (and, with `--xlsx`, the results workbook). Everything is rendered
//! before anything is written, and the files are written all or none: each to a temporary
//! first, renamed into place only when every one was written. A failing design still gets
//! its report and exits 1.

use super::CliError;
use super::args::ReportArgs;
use super::check::{self, check_design};
use guideway::report::{self, build};
use std::path::PathBuf;

pub fn run(a: &ReportArgs) -> Result<i32, CliError> {
    let stem = a
        .file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "report".into());
    let dir = a.out_dir.clone().unwrap_or_else(|| PathBuf::from("."));
    let html_path = a
        .html
        .clone()
        .unwrap_or_else(|| dir.join(format!("{stem}.html")));
    let pdf_path = a
        .pdf
        .clone()
        .unwrap_or_else(|| dir.join(format!("{stem}.pdf")));
    let json_path = a
        .json
        .clone()
        .unwrap_or_else(|| dir.join(format!("{stem}.json")));
    let mut outputs: Vec<&std::path::Path> = vec![&html_path, &pdf_path, &json_path];
    if let Some(x) = &a.xlsx {
        outputs.push(x);
    }
    // The template a --templates folder gives is an input like the design.
    if let Some(t) = &a.templates {
        super::refuse_outputs_over_inputs(&outputs, &[&t.join("report.html")])?;
    }
    let c = check_design(&a.file, a.rules.as_deref(), a.paths.policy(), &outputs)?;
    if let Some(d) = &a.out_dir {
        std::fs::create_dir_all(d).map_err(|e| CliError::Write {
            path: d.display().to_string(),
            reason: e.to_string(),
        })?;
    }
    let date = report::report_date();
    // The figure shows the time history at the speed and train of the governing check.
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
            design_file: &a.file.display().to_string(),
            design_sha256: &c.design.sha256,
            rules_file: &c.rules.file,
            rules_sha256: &c.rules.sha256,
            date: &date,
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
    let rendered = report::render_both(&view, a.templates.as_deref());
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
    let json = c.document.to_json();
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
    let mut files: Vec<(&std::path::Path, &[u8])> = vec![
        (&html_path, html.as_bytes()),
        (&pdf_path, pdf.as_slice()),
        (&json_path, json.as_bytes()),
    ];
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
