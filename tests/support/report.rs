//! Fixtures shared by the report tests: the stored view of a real run (see `report_view.rs`)
//! and hostile and passing variants of it.
#![allow(dead_code)]

use guideway::report::ReportView;
use guideway::report::view::CheckRow;

/// Strings that would inject markup or code if they were spliced into a template.
pub const TYPST_INJECTION: &str = "#read(\"/etc/passwd\")";
pub const TYPST_MARKUP: &str = "]*_$";
pub const HTML_INJECTION: &str = "<script>alert(1)</script>";

/// The view of `tests/fixtures/report/two-span.yaml`, as stored: one failing check (FX-DAF)
/// of four.
pub fn stored_view() -> ReportView {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/report/view.json"
    );
    let text = std::fs::read_to_string(path).expect("the stored view");
    serde_json::from_str(&text).expect("a report view")
}

/// The stored view with hostile user text in the project name, the train name and a check
/// title.
pub fn hostile_view() -> ReportView {
    let mut v = stored_view();
    v.cover.project = format!("{TYPST_INJECTION} {HTML_INJECTION}");
    v.cover.train = TYPST_MARKUP.to_string();
    v.checks[0].title = format!("{HTML_INJECTION} {TYPST_MARKUP}");
    v.provenance.design_file = TYPST_INJECTION.to_string();
    v
}

/// The stored view with its DAF check passing (value below the limit): every check passes.
pub fn passing_view() -> ReportView {
    let mut v = stored_view();
    let i = v
        .checks
        .iter()
        .position(|c| c.code == "FX-DAF")
        .expect("the stored view has a DAF check");
    let c = &v.checks[i];
    v.checks[i] = CheckRow::new(
        &c.code,
        &c.title,
        &c.clause,
        1.15,
        1.2,
        false,
        "",
        &c.governing,
    );
    v.cover.status = guideway::rules::Status::Pass;
    v
}
