//! HTML report: snapshot of the part a reviewer reads (verdict, summary, derived quantities),
//! escaping of hostile user text, self-containment, template override and determinism. The
//! view rendered is the stored view of a real run (`tests/fixtures/report/view.json`).
#![cfg(feature = "report")]

use crate::support::report::*;
use guideway::report::{ReportError, render_html};

/// The text between the opening of `<section id="{from}">` and `<section id="{to}">`.
fn section<'a>(html: &'a str, from: &str, to: &str) -> &'a str {
    let a = html
        .find(&format!("<section id=\"{from}\">"))
        .unwrap_or_else(|| panic!("no section {from}"));
    let b = html
        .find(&format!("<section id=\"{to}\">"))
        .unwrap_or_else(|| panic!("no section {to}"));
    &html[a..b]
}

/// The verdict, the checks table and the derived quantities, with every number as displayed.
#[test]
fn summary_and_derived_snapshot() {
    let html = render_html(&stored_view(), None).unwrap();
    let verdict_at = html.find("<div class=\"verdict").unwrap();
    let verdict = &html[verdict_at..verdict_at + html[verdict_at..].find("</div>").unwrap()];
    insta::assert_snapshot!("verdict", verdict);
    insta::assert_snapshot!("summary_and_derived", section(&html, "summary", "plots"));
}

#[test]
fn failing_report_shows_fail_first_and_marks_the_row() {
    let html = render_html(&stored_view(), None).unwrap();
    let verdict = html.find("class=\"verdict fail\"").expect("fail verdict");
    let table = html.find("<section id=\"summary\">").unwrap();
    assert!(verdict < table, "the verdict comes before the table");
    assert!(html.contains("<span class=\"word\">FAIL</span>"));
    assert!(html.contains("3 of 4 checks pass, 1 fail"));
    assert!(html.contains("<div class=\"util over\">"));
    // FX-DAF: 1.288 against 1.2.
    assert!(html.contains("<span class=\"n\">1.07</span>"));
    let pass = render_html(&passing_view(), None).unwrap();
    assert!(pass.contains("class=\"verdict pass\""));
    assert!(pass.contains("4 of 4 checks pass"));
    assert!(!pass.contains("<div class=\"util over\">"));
}

#[test]
fn hostile_text_is_escaped() {
    let html = render_html(&hostile_view(), None).unwrap();
    // The template itself has no script at all, so any "<script" would be injected.
    assert!(!html.contains("<script"), "unescaped script tag");
    assert!(html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"));
    assert!(html.contains("#read(&quot;/etc/passwd&quot;)"));
    assert!(html.contains("]*_$"));
}

/// One self-contained file: no scripts, stylesheets, fonts or images fetched from anywhere.
#[test]
fn html_is_self_contained() {
    let html = render_html(&stored_view(), None).unwrap();
    for needle in [
        "<script", "<link", "<img", "<iframe", "@import", "url(", " src=", "href=",
    ] {
        assert!(!html.contains(needle), "found {needle}");
    }
    // The only URL is the SVG namespace, which is not fetched.
    let urls: Vec<&str> = html
        .match_indices("http")
        .map(|(i, _)| &html[i..(i + 26).min(html.len())])
        .collect();
    assert!(
        urls.iter()
            .all(|u| u.starts_with("http://www.w3.org/2000/svg")),
        "{urls:?}"
    );
    // Six figures of the results, three along the deck (the fixture's acceleration check
    // reads the deck), the model sketch and the axle diagram.
    assert_eq!(html.matches("<svg").count(), 11, "eleven inline figures");
    assert!(html.contains("name=\"viewport\""), "phone layout");
    assert!(html.contains("@media print"), "print layout");
}

#[test]
fn templates_folder_overrides_and_still_escapes() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("report.html"),
        "{{ cover.status }}|{{ cover.project }}|{{ rows | length }}",
    )
    .unwrap();
    let html = render_html(&hostile_view(), Some(dir.path())).unwrap();
    assert_eq!(
        html,
        "FAIL|#read(&quot;/etc/passwd&quot;) &lt;script&gt;alert(1)&lt;/script&gt;|4"
    );
    // A folder without report.html keeps the built-in template.
    let empty = tempfile::tempdir().unwrap();
    let html = render_html(&stored_view(), Some(empty.path())).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
}

#[test]
fn template_errors_are_reported() {
    let missing = std::path::Path::new("no-such-templates-folder");
    assert!(matches!(
        render_html(&stored_view(), Some(missing)),
        Err(ReportError::TemplateRead { .. })
    ));
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("report.html"), "{% for x in %}").unwrap();
    let err = render_html(&stored_view(), Some(dir.path())).unwrap_err();
    assert!(matches!(err, ReportError::Html { .. }), "{err}");
    assert!(err.to_string().contains("report.html"), "{err}");
}

#[test]
fn html_render_is_deterministic() {
    let v = stored_view();
    assert_eq!(
        render_html(&v, None).unwrap(),
        render_html(&v, None).unwrap()
    );
}

/// The results tables: each train's maxima and the named speeds in their own scrolling
/// containers (a wide table never widens the page), the full per-speed table collapsible in
/// `<details>`, every row with the view's numbers as displayed.
#[test]
fn results_tables_scroll_and_the_full_table_is_collapsible() {
    let v = stored_view();
    let html = render_html(&v, None).unwrap();
    let at = html.find("<section id=\"results-tables\">").unwrap();
    let end = at + html[at..].find("<footer>").unwrap();
    let part = &html[at..end];
    let tables = part.matches("<table class=\"results\">").count();
    assert_eq!(tables, 3);
    assert_eq!(
        part.matches("<div class=\"scroll\">\n<table class=\"results\">")
            .count(),
        tables,
        "every results table inside a scroll container"
    );
    let details = part.find("<details>").expect("a collapsible appendix");
    assert!(part[details..].contains("</details>"));
    for r in &v.tables.trains {
        let p = r.daf.as_ref().unwrap();
        assert!(part.contains(&format!(
            "<td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td>",
            p.text, p.speed_text, p.point
        )));
    }
    for r in &v.tables.key_speeds {
        assert!(
            part.contains(&format!("<td>{}</td>", r.label)),
            "{}",
            r.label
        );
    }
    let appendix = &part[details..];
    for r in &v.tables.speeds {
        let d = r.daf.as_ref().unwrap();
        assert!(appendix.contains(&format!(
            "<tr><td class=\"num\">{}</td><td class=\"num\">{}</td>",
            r.speed_text, d.text
        )));
    }
    assert_eq!(
        appendix.matches("<tr>").count(),
        v.tables.speeds.len() + 1,
        "a header and one row per analysed speed"
    );
}
