//! The HTML report: renders the view model and the figures through the tera template
//! `templates/report.html` (embedded, see `report::templates`; a templates folder may replace
//! it). Autoescape is on
//! because the template is registered under a name ending in `.html`; only the figures,
//! which plotters has already escaped, are inserted with `| safe`.

use std::path::Path;

use serde::Serialize;

use super::context::{self, Captions, Row, captions, range_text, rows};
use super::error::ReportError;
use super::plots::Plots;
use super::templates;
use super::view::ReportView;

/// The built-in template.
pub const TEMPLATE: &str = templates::REPORT_HTML;
/// The stylesheet shared by the report and the comparison, inserted inline.
pub const STYLE: &str = templates::STYLE;
/// The name the template is registered under (its `.html` suffix turns autoescape on).
pub const TEMPLATE_NAME: &str = templates::REPORT_HTML_NAME;

#[derive(Serialize)]
struct Context<'a> {
    #[serde(flatten)]
    view: &'a ReportView,
    rows: Vec<Row<'a>>,
    figures: &'a Plots,
    passed: bool,
    resonance_range: String,
    #[serde(flatten)]
    counts: context::Counts,
    captions: Captions,
    style: &'static str,
    /// The printed page's running header and page numbers (CSS, see [`print_page`]).
    print_page: String,
    /// Whether any check carries its working (the section is left out otherwise).
    has_working: bool,
    /// Whether the view has a row of girders (its section is drawn).
    has_row: bool,
}

/// Renders `view` with its `plots`. When `templates_dir` is given it must exist; a
/// `report.html` inside it replaces the built-in template.
pub fn render(
    view: &ReportView,
    plots: &Plots,
    templates_dir: Option<&Path>,
) -> Result<String, ReportError> {
    let source = match templates_dir {
        None => TEMPLATE.to_string(),
        Some(dir) => {
            let path = dir.join(TEMPLATE_NAME);
            if !dir.is_dir() {
                return Err(ReportError::TemplateRead {
                    path: dir.to_path_buf(),
                    source: std::io::Error::new(
                        std::io::ErrorKind::NotFound,
                        "templates folder not found",
                    ),
                });
            }
            if path.is_file() {
                // Through the bounded reader, as every input (a template is no larger than a
                // design file may be).
                crate::pipeline::read::read_text(&path).map_err(|e| ReportError::TemplateRead {
                    path,
                    source: std::io::Error::other(e.to_string()),
                })?
            } else {
                TEMPLATE.to_string()
            }
        }
    };
    let html_err = |e: tera::Error| ReportError::Html {
        template: TEMPLATE_NAME.to_string(),
        message: error_chain(&e),
    };
    let mut tera = tera::Tera::default();
    tera.add_raw_template(TEMPLATE_NAME, &source)
        .map_err(html_err)?;
    let ctx = Context {
        view,
        rows: rows(view),
        figures: plots,
        passed: view.cover.status == crate::rules::Status::Pass,
        resonance_range: range_text(view),
        counts: context::counts(view),
        captions: captions(view),
        style: STYLE,
        print_page: print_page(view),
        has_working: view.checks.iter().any(|c| !c.working.is_empty()),
        has_row: view.row.is_some(),
    };
    let ctx = tera::Context::from_serialize(&ctx).map_err(html_err)?;
    tera.render(TEMPLATE_NAME, &ctx).map_err(html_err)
}

/// The `@page` rule of the printed report: a running header (project, document number and
/// revision when given, status and date) and
/// "Page n of N" in the page margins. The project name is the user's text: it goes in as a
/// CSS string with every character but letters, digits, spaces and plain punctuation written
/// as a hex escape, so it can neither end the string nor the `<style>` element.
pub fn print_page(view: &ReportView) -> String {
    let c = &view.cover;
    let doc = context::document_id(view);
    let left = if doc.is_empty() {
        css_string(&format!("{} · guideway report", c.project))
    } else {
        css_string(&format!("{} · {doc} · guideway report", c.project))
    };
    let right = css_string(&format!("{} · {}", c.status.label(), c.date));
    format!(
        "@page {{ @top-left {{ content: {left}; font-size: 8pt; color: #5b6475; }} @top-right {{ content: {right}; font-size: 8pt; color: #5b6475; }} @bottom-right {{ content: \"Page \" counter(page) \" of \" counter(pages); font-size: 8pt; color: #5b6475; }} }}"
    )
}

/// `text` as a double-quoted CSS string safe inside a `<style>` element.
fn css_string(text: &str) -> String {
    let mut out = String::from("\"");
    for ch in text.chars() {
        if ch.is_ascii_alphanumeric() || " .,:;-_()/+=%#!?'".contains(ch) {
            out.push(ch);
        } else {
            out.push_str(&format!("\\{:x} ", ch as u32));
        }
    }
    out.push('"');
    out
}

/// tera's message with every cause, so that a template error names the line and the reason.
fn error_chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut msg = e.to_string();
    let mut cur = e.source();
    while let Some(c) = cur {
        msg.push_str(": ");
        msg.push_str(&c.to_string());
        cur = c.source();
    }
    msg
}

#[cfg(test)]
mod tests {
    use super::css_string;

    /// A project name cannot end the CSS string or the `<style>` element it is printed in.
    #[test]
    fn css_strings_escape_quotes_backslashes_and_markup() {
        assert_eq!(css_string("Span 3-4, V12"), "\"Span 3-4, V12\"");
        assert_eq!(
            css_string("a\"b\\c</style>·"),
            "\"a\\22 b\\5c c\\3c /style\\3e \\b7 \""
        );
    }
}
