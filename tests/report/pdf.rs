//! PDF report: a real PDF with the expected pages, whose text carries the project, the verdict
//! and every check code; hostile user text prints as text; Typst errors carry line and column;
//! and the same SOURCE_DATE_EPOCH gives byte-identical HTML and PDF across processes. The
//! view rendered is the stored view of a real run (`tests/fixtures/report/view.json`).
#![cfg(feature = "report")]

use crate::support::report::*;
use guideway::report::{ReportError, plots, render_html, render_pdf};

fn pages(pdf: &[u8]) -> usize {
    pdf_extract::Document::load_mem(pdf)
        .expect("a PDF lopdf can read")
        .get_pages()
        .len()
}

/// pdf-extract text with runs of whitespace collapsed (table cells come out spaced).
fn text(pdf: &[u8]) -> String {
    let t = pdf_extract::extract_text_from_mem(pdf).expect("extractable text");
    t.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Page breaks fix where the parts start: page 1 holds the cover, the summary and the start
/// of the working of each check, which ends before the derived quantities; the six figures and
/// the resonance table start on a page of their own, two figures a page; inputs, method and
/// assumptions follow on a page of their own; provenance and the results tables follow, and the
/// appendix of every analysed speed (the fixture's 88 speeds) ends the report.
#[test]
fn pdf_has_pages_verdict_project_and_every_check_code() {
    let v = passing_view();
    let pdf = render_pdf(&v).unwrap();
    assert!(pdf.starts_with(b"%PDF-"), "PDF header");
    let n = pages(&pdf);
    let by_page = pdf_extract::extract_text_from_mem_by_pages(&pdf).unwrap();
    assert_eq!(by_page.len(), n);
    let page_of = |needle: &str| {
        by_page
            .iter()
            .position(|p| p.contains(needle))
            .unwrap_or_else(|| panic!("no page holds {needle}"))
    };
    assert!(by_page[0].contains("PASS") && by_page[0].contains("1 Summary of checks"));
    assert_eq!(page_of("Working of each check"), 0);
    let derived = page_of("2 Derived quantities");
    let figures = page_of("3 Figures");
    let inputs = page_of("4 Inputs as interpreted");
    assert!(
        derived <= 1 && figures == derived + 1,
        "{derived} {figures}"
    );
    // Six figures of the results and three along the deck with their maxima table (the
    // fixture's acceleration check reads the deck), two figures a page.
    assert_eq!(inputs, figures + 5, "two figures a page, on five pages");
    assert!(page_of("Assumptions") >= inputs);
    let provenance = page_of("6 Provenance");
    assert!(provenance > inputs);
    let tables = page_of("7 Results tables");
    assert!(tables >= provenance && by_page[tables].contains("Maxima per train"));
    let appendix_page = page_of("Appendix A Results at every analysed speed");
    assert!(appendix_page >= tables && appendix_page < n);
    let t = text(&pdf);
    assert!(t.contains(&v.cover.project), "project name in {t:.300}");
    assert!(t.contains("PASS"));
    assert!(t.contains("4 of 4 checks pass"));
    for c in &v.checks {
        assert!(t.contains(&c.code), "check code {}", c.code);
        assert!(
            t.contains(&c.value_text),
            "value {} of {}",
            c.value_text,
            c.code
        );
    }
    // The view keeps a number and its unit together with a no-break space; the text here has
    // every run of white space as one space.
    let spaced = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(t.contains(&spaced(&v.derived.critical_speed_text)));
    assert!(t.contains(&v.provenance.design_sha256));
    assert!(
        t.contains(&format!("1 / {n}")) && t.contains(&format!("{n} / {n}")),
        "page numbers"
    );
    // The results tables print the view's numbers: each train's maxima and every speed's row.
    for r in &v.tables.trains {
        for p in [&r.daf, &r.deflection_mm, &r.acceleration_m_s2] {
            let p = p.as_ref().expect("a maximum");
            assert!(
                t.contains(&format!("{} {} {}", p.text, p.speed_text, p.point)),
                "{p:?}"
            );
        }
    }
    let appendix = by_page[appendix_page..]
        .join(" ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    for r in &v.tables.speeds {
        let daf = r.daf.as_ref().expect("a DAF at every speed");
        assert!(
            appendix.contains(&format!("{} {}", r.speed_text, daf.text)),
            "{r:?}"
        );
    }
}

#[test]
fn failing_pdf_says_fail() {
    let pdf = render_pdf(&stored_view()).unwrap();
    let t = text(&pdf);
    assert!(t.contains("FAIL"));
    assert!(t.contains("3 of 4 checks pass, 1 fail"));
}

/// User text goes in as data: Typst code and markup print as themselves and are not run.
#[test]
fn hostile_text_prints_as_text() {
    let v = hostile_view();
    let pdf = render_pdf(&v).unwrap();
    let t = text(&pdf);
    assert!(
        t.contains(TYPST_INJECTION),
        "injection text printed literally"
    );
    assert!(t.contains(TYPST_MARKUP), "markup printed literally");
    assert!(t.contains(HTML_INJECTION));
    assert!(!t.contains("root:"), "a file was read");
}

#[test]
fn typst_errors_name_line_and_column() {
    let v = stored_view();
    let figs = plots::draw_all(&v).unwrap();
    let broken = "#let data = json(bytes(sys.inputs.data))\n= Title\n#data.no_such_field\n";
    let err = guideway::report::pdf::render_with_template(&v, &figs, broken).unwrap_err();
    let ReportError::Typst { diagnostics } = &err else {
        panic!("expected a Typst error, got {err}");
    };
    assert!(
        diagnostics.iter().any(|d| d.starts_with("report.typ:3:")),
        "{diagnostics:?}"
    );
    assert!(err.to_string().contains("no_such_field"), "{err}");
}

/// The builtin template renders without warnings turning into errors for a view without a
/// time history (the figure is optional).
#[test]
fn pdf_without_history() {
    let mut v = stored_view();
    v.plots.history = None;
    let pdf = render_pdf(&v).unwrap();
    assert!(pdf.starts_with(b"%PDF-"));
    assert!(!text(&pdf).contains("time histories at"));
}

/// Child half of `same_source_date_epoch_gives_identical_bytes`: renders a report dated by
/// `report_date()` into the folder named by GUIDEWAY_REPORT_CHILD_OUT. Run only by the parent.
#[test]
#[ignore]
fn child_render_dated_report() {
    let out = std::env::var("GUIDEWAY_REPORT_CHILD_OUT").expect("run by the parent test");
    let mut v = stored_view();
    v.cover.date = guideway::report::report_date();
    v.provenance.date = v.cover.date.clone();
    let dir = std::path::Path::new(&out);
    guideway::report::write_atomic(
        &dir.join("r.html"),
        render_html(&v, None).unwrap().as_bytes(),
    )
    .unwrap();
    guideway::report::write_atomic(&dir.join("r.pdf"), &render_pdf(&v).unwrap()).unwrap();
}

/// Two separate processes with SOURCE_DATE_EPOCH = 1700000000 (2023-11-14T22:13:20Z) write
/// byte-identical HTML and PDF, dated 2023-11-14 in the text and in the PDF metadata.
#[test]
fn same_source_date_epoch_gives_identical_bytes() {
    let run = || {
        let dir = tempfile::tempdir().unwrap();
        let status = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "--ignored",
                "--exact",
                "pdf::child_render_dated_report",
                "--test-threads=1",
            ])
            .env("SOURCE_DATE_EPOCH", "1700000000")
            .env("GUIDEWAY_SOURCE_REVISION", "0123456789abcdef")
            .env("GUIDEWAY_REPORT_CHILD_OUT", dir.path())
            .stdout(std::process::Stdio::null())
            .status()
            .unwrap();
        assert!(status.success());
        let html = std::fs::read(dir.path().join("r.html")).unwrap();
        let pdf = std::fs::read(dir.path().join("r.pdf")).unwrap();
        (html, pdf)
    };
    let (h1, p1) = run();
    let (h2, p2) = run();
    assert!(h1 == h2, "HTML differs between runs");
    assert!(p1 == p2, "PDF differs between runs");
    let html = String::from_utf8(h1).unwrap();
    assert!(
        html.contains("2023-11-14") && !html.contains("2026-01-15"),
        "date from the epoch"
    );
    assert!(text(&p1).contains("2023-11-14"));
    // The PDF creation date is the report date too, not the clock.
    let needle = b"D:20231114000000Z";
    assert!(
        p1.windows(needle.len()).any(|w| w == needle),
        "creation date"
    );
}

/// A view with nothing in it (no checks, no sweep, no modes, no train lengths, f1 unknown)
/// still renders both formats instead of panicking, and says what it has.
#[test]
fn empty_view_renders_both_formats() {
    let mut v = stored_view();
    v.checks.clear();
    // f1 unknown: every number derived from it is unknown too.
    let na = guideway::report::view::fmt_fixed(f64::NAN, 3);
    v.derived.frequencies.clear();
    v.derived.f1_hz = f64::NAN;
    v.derived.f1_text = na.clone();
    v.derived.critical_speed_text = na.clone();
    v.derived.eta_text = na.clone();
    v.derived.alpha_text = na.clone();
    for f in &mut v.derived.formulas {
        f.value_text = na.clone();
    }
    v.plots.sweep.speeds_kmh.clear();
    v.plots.sweep.points.clear();
    v.plots.sweep.eta_f1_hz = f64::NAN;
    v.plots.history = None;
    v.plots.resonance.frequencies_hz.clear();
    v.plots.resonance.lengths.clear();
    v.plots.modes.shapes.clear();
    v.plots.modes.supports_m.clear();
    let (html, pdf) = guideway::report::render_both(&v, None).unwrap();
    assert_eq!(html, render_html(&v, None).unwrap(), "same HTML either way");
    assert!(html.contains("0 of 0 checks pass"));
    assert!(html.contains("None: no natural frequency is crossed"));
    let t = text(&pdf);
    assert!(t.contains("0 of 0 checks pass"));
    assert!(t.contains("n/a"), "unknown f1 shows as n/a");
}

/// Page 1 as a reader sees it (extracted text, whitespace collapsed): verdict, cover and the
/// checks table at display precision, the same strings as the HTML.
#[test]
fn first_page_text_snapshot() {
    let pdf = render_pdf(&stored_view()).unwrap();
    let pages = pdf_extract::extract_text_from_mem_by_pages(&pdf).unwrap();
    let page1 = pages[0].split_whitespace().collect::<Vec<_>>().join(" ");
    insta::assert_snapshot!("pdf_page1_text", page1);
}
