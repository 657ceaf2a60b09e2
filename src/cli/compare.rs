//! `guideway compare`: several designs, or variants of one base file, checked side by side and
//! ranked by worst utilization; and the span-length study (its table, and with `--html` and
//! `--pdf` its report). Exit 0 when every design passes, 1 when any fails (a study that ran
//! exits 0: crossing a limit is what a study looks for), 2 for bad input.

use super::args::{CompareArgs, CompareFormat};
use super::check::rules_source;
use super::progress::Bar;
use super::{CliError, EXIT_FAIL, EXIT_PASS, emit};
use guideway::format::compare::{self, CompareDocument, DesignOut, StudyDocument, StudyRow};
use guideway::pipeline::{self, Base, Checked, Loaded};
use guideway::variants::{self, Change, SectionRule, VaryError};
use std::path::Path;

fn usage(e: VaryError) -> CliError {
    let hint = match &e {
        VaryError::UnknownRoot { .. } => Some(format!(
            "a path starts with a section of the design file: {}",
            variants::ROOTS.join(", ")
        )),
        VaryError::BadStudy { .. } => Some("such as --study span=15..40:1".into()),
        VaryError::BadF1Rule { .. } => {
            Some("such as --f1-rule '94.76*L^-0.748' (f1 in Hz, L in m)".into())
        }
        VaryError::TooMany { .. } => Some("vary fewer fields or fewer values at once".into()),
        _ => Some(
            "write --vary 'PATH=V1;V2;...', such as --vary 'bridge.spans=[20 m];[25 m]'".into(),
        ),
    };
    CliError::Usage {
        message: e.to_string(),
        hint,
    }
}

/// A design to check, with its name and what a variant changed.
struct Candidate {
    name: String,
    /// The variant's own name (without the file), for its error messages.
    variant: Option<String>,
    changes: Vec<Change>,
    design: Loaded,
}

/// Marks an error found while checking a variant with the variant's name.
fn in_variant(e: CliError, variant: Option<&str>, changes: &[Change]) -> CliError {
    match (e, variant) {
        (CliError::Input(ie), Some(name)) => {
            CliError::Input(variants::mark_variant(ie, name, changes))
        }
        (e, _) => e,
    }
}

/// Reads and validates a base file with what it names: its own errors point at its own lines.
fn load_base(path: &Path, a: &CompareArgs) -> Result<Base, CliError> {
    Ok(pipeline::load_base(
        path,
        rules_source(a.rules.as_deref()),
        a.paths.policy(),
    )?)
}

/// Validates a variant of `base` and reads what it names, as its base does.
fn variant_design(base: &Base, v: &variants::Variant, a: &CompareArgs) -> Result<Loaded, CliError> {
    Ok(pipeline::load_variant(
        base,
        v,
        rules_source(a.rules.as_deref()),
        a.paths.policy(),
    )?)
}

/// `--output`, `--html` and `--pdf`, those given.
fn outputs(a: &CompareArgs) -> Vec<&Path> {
    [&a.output, &a.html, &a.pdf]
        .into_iter()
        .filter_map(|p| p.as_deref())
        .collect()
}

/// Analyses and evaluates one candidate.
fn check_loaded(design: Loaded) -> Result<Checked, CliError> {
    // The envelope along the deck only where a check of the rule set reads it.
    Ok(pipeline::check_with(design, &Bar::new("compare"), false)?)
}

fn candidates(a: &CompareArgs) -> Result<Vec<Candidate>, CliError> {
    let varies = a
        .vary
        .iter()
        .map(|e| variants::parse_vary(e))
        .collect::<Result<Vec<_>, _>>()
        .map_err(usage)?;
    let mut out = vec![];
    for path in &a.files {
        let base = load_base(path, a)?;
        let file = path.display().to_string();
        // --vary replaces the file's own `variants:`; without either, the file as written.
        let list = if varies.is_empty() {
            match variants::file_variants(&file, &base.text)? {
                Some(list) => list,
                None => {
                    out.push(Candidate {
                        name: file,
                        variant: None,
                        changes: vec![],
                        design: base.loaded,
                    });
                    continue;
                }
            }
        } else {
            variants::expand(&file, &base.text, &varies).map_err(usage)?
        };
        for v in list {
            let name = if a.files.len() > 1 {
                format!("{file}: {}", v.name)
            } else {
                v.name.clone()
            };
            out.push(Candidate {
                name,
                design: variant_design(&base, &v, a)?,
                variant: Some(v.name),
                changes: v.changes,
            });
        }
    }
    Ok(out)
}

pub fn run(a: &CompareArgs) -> Result<i32, CliError> {
    let outputs = outputs(a);
    let mut inputs: Vec<&Path> = a.files.iter().map(|p| p.as_path()).collect();
    if let Some(r) = &a.rules {
        inputs.push(Path::new(r));
    }
    super::refuse_outputs_over_inputs(&outputs, &inputs)?;
    if a.study.is_some() {
        return study(a);
    }
    if a.format == CompareFormat::Csv {
        return Err(CliError::Usage {
            message: "--format csv is the table of a span study".into(),
            hint: Some("use --study span=FROM..TO:STEP, or --format text|json|markdown".into()),
        });
    }
    let candidates = candidates(a)?;
    // Every file a base or a variant read (rules and trains files, histories) is an input.
    for c in &candidates {
        super::check::refuse_outputs(&outputs, &c.design.files)?;
    }
    let mut designs = vec![];
    #[cfg(feature = "report")]
    let mut curves = vec![];
    for c in candidates {
        let checked =
            check_loaded(c.design).map_err(|e| in_variant(e, c.variant.as_deref(), &c.changes))?;
        #[cfg(feature = "report")]
        curves.push((
            c.name.clone(),
            guideway::report::compare::DesignCurves::from_analysis(&checked.analysis),
        ));
        designs.push(design_out(c.name, c.changes, &checked));
    }
    let doc = CompareDocument::new(designs, a.rules.clone());
    #[cfg(feature = "report")]
    let files = reports(a, &doc, &curves)?;
    #[cfg(not(feature = "report"))]
    let files: Vec<(&Path, Vec<u8>)> = vec![];
    #[cfg(not(feature = "report"))]
    if a.html.is_some() || a.pdf.is_some() {
        return Err(CliError::Usage {
            message: "--html and --pdf need guideway built with the `report` feature".into(),
            hint: None,
        });
    }
    let text = match a.format {
        CompareFormat::Json => doc.to_json(),
        CompareFormat::Markdown => compare::render_markdown(&doc),
        _ => guideway::sanitize::terminal(&compare::render_text(&doc)).into_owned(),
    };
    // The reports and `--output` all or none; standard output only once the files are in place.
    let mut list: Vec<(&Path, &[u8])> = files.iter().map(|(p, b)| (*p, b.as_slice())).collect();
    if let Some(p) = a.output.as_deref() {
        list.push((p, text.as_bytes()));
    }
    super::write_all(&list)?;
    if a.output.is_none() {
        emit(None, &text)?;
    }
    Ok(if doc.status == guideway::rules::Status::Pass {
        EXIT_PASS
    } else {
        EXIT_FAIL
    })
}

/// The HTML and PDF comparison, when asked for: both rendered, nothing written yet.
#[cfg(feature = "report")]
fn reports<'a>(
    a: &'a CompareArgs,
    doc: &CompareDocument,
    curves: &[(String, guideway::report::compare::DesignCurves)],
) -> Result<Vec<(&'a Path, Vec<u8>)>, CliError> {
    use guideway::report::compare as rc;
    let mut out: Vec<(&Path, Vec<u8>)> = vec![];
    if a.html.is_none() && a.pdf.is_none() {
        return Ok(out);
    }
    let view = rc::CompareView::build(doc, curves, &guideway::report::report_date());
    let failed = |e: guideway::report::ReportError| CliError::Write {
        path: "comparison report".into(),
        reason: e.to_string(),
    };
    let figures = rc::figures(&view).map_err(failed)?;
    if let Some(p) = &a.html {
        out.push((
            p,
            rc::render_html(&view, &figures)
                .map_err(failed)?
                .into_bytes(),
        ));
    }
    if let Some(p) = &a.pdf {
        out.push((p, rc::render_pdf(&view, &figures).map_err(failed)?));
    }
    Ok(out)
}

fn design_out(name: String, changes: Vec<Change>, c: &Checked) -> DesignOut {
    DesignOut::build(name, changes, &c.design.design, &c.analysis, &c.document)
}

fn study(a: &CompareArgs) -> Result<i32, CliError> {
    let expr = a.study.as_deref().unwrap_or_default();
    let span_study = variants::parse_span_study(expr).map_err(usage)?;
    let rule = match &a.f1_rule {
        Some(r) => variants::parse_f1_rule(r).map_err(usage)?,
        None => SectionRule::Hold,
    };
    let [path] = a.files.as_slice() else {
        return Err(CliError::Usage {
            message: format!("--study takes one base design file (got {})", a.files.len()),
            hint: Some("compare several files without --study".into()),
        });
    };
    let base = load_base(path, a)?;
    let outputs = outputs(a);
    super::check::refuse_outputs(&outputs, &base.loaded.files)?;
    let file = path.display().to_string();
    let mut rows = vec![];
    let mut ids: Vec<String> = vec![];
    let mut rules_info = None;
    for l in span_study.lengths() {
        let v = variants::span_variant(&file, &base.text, &base.loaded.design.design, l, &rule)
            .map_err(usage)?;
        let loaded = variant_design(&base, &v, a)?;
        super::check::refuse_outputs(&outputs, &loaded.files)?;
        let checked = check_loaded(loaded).map_err(|e| in_variant(e, Some(&v.name), &v.changes))?;
        let doc = &checked.document;
        if rules_info.is_none() {
            ids = doc.checks.iter().map(|c| c.id.clone()).collect();
            rules_info = Some(doc.rules.clone());
        }
        let (worst, governing) = compare::worst_check(&doc.checks);
        rows.push(StudyRow {
            span_m: l,
            spans_m: doc.design.spans_m.clone(),
            f1_hz: doc.derived.f1_hz,
            utilizations: ids
                .iter()
                .map(|id| {
                    doc.checks
                        .iter()
                        .find(|c| &c.id == id)
                        .map_or(f64::NAN, |c| c.utilization)
                })
                .collect(),
            worst_utilization: worst,
            governing_check: governing,
            status: doc.status,
        });
    }
    let Some(rules_info) = rules_info else {
        return Err(CliError::Usage {
            message: format!("--study `{expr}` holds no span length"),
            hint: None,
        });
    };
    let doc = StudyDocument::new(file, rules_info, rule.describe(), ids, rows);
    #[cfg(feature = "report")]
    let files = study_reports(a, &doc)?;
    #[cfg(not(feature = "report"))]
    let files: Vec<(&Path, Vec<u8>)> = vec![];
    #[cfg(not(feature = "report"))]
    if a.html.is_some() || a.pdf.is_some() {
        return Err(CliError::Usage {
            message: "--html and --pdf need guideway built with the `report` feature".into(),
            hint: None,
        });
    }
    let out = match a.format {
        CompareFormat::Csv => doc.to_csv(),
        CompareFormat::Json => doc.to_json(),
        CompareFormat::Markdown => doc.render_markdown(),
        CompareFormat::Text => guideway::sanitize::terminal(&doc.render_text()).into_owned(),
    };
    // The reports and `--output` all or none; standard output only once the files are in place.
    let mut list: Vec<(&Path, &[u8])> = files.iter().map(|(p, b)| (*p, b.as_slice())).collect();
    if let Some(p) = a.output.as_deref() {
        list.push((p, out.as_bytes()));
    }
    super::write_all(&list)?;
    if a.output.is_none() {
        emit(None, &out)?;
    }
    Ok(EXIT_PASS)
}

/// The study's HTML and PDF, when asked for: both rendered, nothing written yet.
#[cfg(feature = "report")]
fn study_reports<'a>(
    a: &'a CompareArgs,
    doc: &StudyDocument,
) -> Result<Vec<(&'a Path, Vec<u8>)>, CliError> {
    use guideway::report::study;
    let mut out: Vec<(&Path, Vec<u8>)> = vec![];
    if a.html.is_none() && a.pdf.is_none() {
        return Ok(out);
    }
    let view = study::StudyView::build(doc, &guideway::report::report_date());
    let failed = |e: guideway::report::ReportError| CliError::Write {
        path: "span study report".into(),
        reason: e.to_string(),
    };
    let figure = study::figure(&view).map_err(failed)?;
    if let Some(p) = &a.html {
        out.push((
            p,
            study::render_html(&view, &figure)
                .map_err(failed)?
                .into_bytes(),
        ));
    }
    if let Some(p) = &a.pdf {
        out.push((p, study::render_pdf(&view, &figure).map_err(failed)?));
    }
    Ok(out)
}
