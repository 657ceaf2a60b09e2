//! `guideway report` end to end: the three files are written, the PDF's text and the HTML
//! carry the project, the verdict and every check code, the same SOURCE_DATE_EPOCH gives the
//! same bytes, a failing design still gets its report (exit 1), and the input is untouched.

use crate::support::guideway_command;
use std::path::Path;
use std::process::Output;

fn report(design: &Path, out: &Path) -> Output {
    guideway_command()
        .args([
            "report",
            design.to_str().unwrap(),
            "--out-dir",
            out.to_str().unwrap(),
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("SOURCE_DATE_EPOCH", "1700000000")
        .env("GUIDEWAY_SOURCE_REVISION", "0123456789abcdef")
        .output()
        .unwrap()
}

fn pdf_text(pdf: &[u8]) -> String {
    let t = pdf_extract::extract_text_from_mem(pdf).unwrap();
    t.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn report_writes_html_pdf_and_json_with_verdict_and_every_check() {
    let dir = tempfile::tempdir().unwrap();
    let design =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/shanghai-double-span-n8.yaml");
    let before = std::fs::read(&design).unwrap();
    let out = report(&design, dir.path());
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        std::fs::read(&design).unwrap(),
        before,
        "the design file is untouched"
    );
    let html = std::fs::read_to_string(dir.path().join("shanghai-double-span-n8.html")).unwrap();
    let pdf = std::fs::read(dir.path().join("shanghai-double-span-n8.pdf")).unwrap();
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("shanghai-double-span-n8.json")).unwrap(),
    )
    .unwrap();
    assert!(pdf.starts_with(b"%PDF"));
    let text = pdf_text(&pdf);
    for needle in [
        "Shanghai demonstration line",
        "PASS",
        "SHM-F1",
        "SHM-DEFL",
        "SHM-DAF",
        "2023-11-14",
    ] {
        assert!(text.contains(needle), "PDF text lacks {needle}");
        assert!(html.contains(needle), "HTML lacks {needle}");
    }
    assert_eq!(json["status"], "pass");
    // The shipped rule set's source and note sit beside the verdict, in both renderings.
    for needle in [
        "What this verdict covers",
        "Source: Ji et al., Sensors 2024, 24(17), 5527, sections 2.2 and 5",
        "Limits as quoted in the paper; the primary code text of the line should be checked.",
        "Not checked: not listed by the rule set",
    ] {
        assert!(text.contains(needle), "PDF text lacks {needle}");
        assert!(html.contains(needle), "HTML lacks {needle}");
    }
    // Without a `document:` section the document-control fields and signatures are blank.
    for label in [
        "Document number",
        "Revision",
        "Client",
        "Structure",
        "Design stage",
        "Prepared",
        "Checked",
        "Approved",
        "Signature",
    ] {
        assert!(text.contains(label), "PDF text lacks {label}");
        assert!(html.contains(label), "HTML lacks {label}");
    }
    assert!(html.contains("<tr><th>Document number</th><td></td><th>Revision</th><td></td></tr>"));
    assert!(html.contains("<tr><th>Prepared</th><td></td><td></td><td class=\"sign\"></td></tr>"));
    assert!(
        text.contains("Prepared Checked Approved"),
        "blank names and dates between the roles: {text:.2000}"
    );
    assert!(
        !html.contains("id=\"revision-history\""),
        "no history table without one"
    );
    // The revision the test fixed, in the cover, the provenance and the JSON.
    assert!(text.contains("source revision 0123456789abcdef"));
    assert!(html.contains("<span class=\"mono\" id=\"source-revision\">0123456789abcdef</span>"));
    assert_eq!(json["source_revision"], "0123456789abcdef");
    assert_eq!(
        json["rules"]["note"],
        "Limits as quoted in the paper; the primary code text of the line should be checked."
    );
    // Only the three outputs: no temporary file is left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 3);
}

#[test]
fn same_inputs_and_source_date_epoch_give_identical_bytes() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    let design = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/simply-supported-25m.yaml");
    let ra = report(&design, a.path());
    let rb = report(&design, b.path());
    // The Table 1 beam fails f1 >= 1.1 v/l: its report is still written, and the exit is 1.
    assert_eq!(ra.status.code(), Some(1));
    assert_eq!(rb.status.code(), Some(1));
    for f in [
        "simply-supported-25m.html",
        "simply-supported-25m.pdf",
        "simply-supported-25m.json",
    ] {
        let x = std::fs::read(a.path().join(f)).unwrap();
        let y = std::fs::read(b.path().join(f)).unwrap();
        assert!(x == y, "{f} differs between two runs");
    }
    let text = pdf_text(&std::fs::read(a.path().join("simply-supported-25m.pdf")).unwrap());
    assert!(text.contains("FAIL"));
}

#[test]
fn invalid_input_writes_no_report() {
    let dir = tempfile::tempdir().unwrap();
    let design =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/invalid/negative-span.yaml");
    let out = report(&design, &dir.path().join("out"));
    assert_eq!(out.status.code(), Some(2));
    assert!(!dir.path().join("out").exists());
}

/// A design with a `document:` section and a rule set holding an informative check: every
/// document-control field, the rule set's source, note and not-checked list appear in the HTML
/// and the PDF text, and the informative check reads INFO and is not counted.
#[test]
fn document_control_rule_scope_and_informative_checks_in_html_and_pdf() {
    let dir = tempfile::tempdir().unwrap();
    let design =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/report/documented.yaml");
    let out = report(&design, dir.path());
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = std::fs::read_to_string(dir.path().join("documented.html")).unwrap();
    let text = pdf_text(&std::fs::read(dir.path().join("documented.pdf")).unwrap());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("documented.json")).unwrap())
            .unwrap();
    for needle in [
        "GW-CALC-0042",
        "Example Rail Authority",
        "Viaduct V12, spans 3-4",
        "Detailed design",
        "Prepared Person",
        "2026-11-02",
        "Checking Person",
        "2026-11-09",
        "Approving Person",
        "2026-11-16",
        "First issue for comment",
        "2026-09-01",
        "Comments of the checker closed",
        "Issued for construction",
        "Fixture note that the reader must see beside the verdict.",
        "Ji et al., Sensors 2024, 24(17), 5527, section 2.2; EN 1991-2:2003 Figure 6.10",
        "fixture item one not checked; fixture item two not checked",
        "1 of 1 checks pass; 1 informative, not counted",
        "0123456789abcdef",
    ] {
        assert!(
            text.contains(needle),
            "PDF text lacks {needle}: {text:.3000}"
        );
        assert!(html.contains(needle), "HTML lacks {needle}");
    }
    assert!(html.contains("<th>Revision</th><td>C</td>"));
    // FX-FIG is informative: INFO in its row, never PASS.
    let row = &html[html.find("FX-FIG").unwrap()..];
    let row = &row[..row.find("</tr>").unwrap()];
    assert!(row.contains(">INFO</td>"), "{row}");
    assert!(!row.contains("PASS"), "{row}");
    // Issue 24 (item 4): the reference beside the value, no comparison sign, no bar.
    assert!(row.contains(">reference "), "{row}");
    assert!(!row.contains('≤') && !row.contains('≥'), "{row}");
    assert!(!row.contains("class=\"util"), "{row}");
    let at = text
        .find("FX-FIG First natural frequency against the limits")
        .unwrap();
    let pdf_row = &text[at..at + 300];
    assert!(
        pdf_row.contains("INFO") && !pdf_row.contains("PASS"),
        "{pdf_row}"
    );
    let pdf_row = &pdf_row[..pdf_row.find("INFO").unwrap()];
    assert!(pdf_row.contains("reference "), "{pdf_row}");
    assert!(
        !pdf_row.contains('≤') && !pdf_row.contains('≥'),
        "{pdf_row}"
    );
    // An informative check's status is "info" (document_version 2).
    let fig = json["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "FX-FIG")
        .unwrap();
    assert_eq!(fig["status"], "info");
    assert_eq!(fig["informative"], true);
    assert_eq!(json["document"]["number"], "GW-CALC-0042");
    // Issue 24 (item 6): number and revision on every page: the PDF's running header and the
    // HTML's print header.
    let pdf = std::fs::read(dir.path().join("documented.pdf")).unwrap();
    let pages = pdf_extract::extract_text_from_mem_by_pages(&pdf).unwrap();
    assert!(pages.len() > 1);
    for (k, page) in pages.iter().enumerate() {
        let page = page.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(
            page.contains("Doc. GW-CALC-0042, rev. C"),
            "page {} lacks the document number and revision: {page:.400}",
            k + 1
        );
    }
    let page_rule = &html[html.find("@page").unwrap()..];
    let page_rule = &page_rule[..page_rule.find("@bottom-right").unwrap()];
    assert!(
        page_rule.contains("Doc. GW-CALC-0042, rev. C"),
        "{page_rule}"
    );
    assert_eq!(json["document"]["checked"]["name"], "Checking Person");
    assert_eq!(json["document"]["history"][2]["revision"], "C");
    assert_eq!(
        json["rules"]["not_checked"][1],
        "fixture item two not checked"
    );
}

// Issue 29, items 9 and 10: an output in a folder that does not exist gets its folder, as
// --out-dir's does (not exit 3 after the analysis), and only the files asked for are written:
// `--html FILE` alone writes no PDF and no JSON beside it or in the working folder.
#[test]
fn report_writes_only_what_was_asked_and_creates_its_folders() {
    let dir = tempfile::tempdir().unwrap();
    let design = dir.path().join("d.yaml");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/simply-supported-25m.yaml"),
        &design,
    )
    .unwrap();
    let run = |args: &[&str]| {
        let out = guideway_command()
            .arg("report")
            .arg("d.yaml")
            .args(args)
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert!(
            matches!(out.status.code(), Some(0 | 1)),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    let files = |folder: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(folder)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    run(&["--html", "out/new/x.html"]);
    let html = std::fs::read_to_string(dir.path().join("out/new/x.html")).unwrap();
    assert!(html.contains("<html"), "an HTML report");
    assert_eq!(files(&dir.path().join("out/new")), ["x.html"]);
    assert_eq!(
        files(dir.path()),
        ["d.yaml", "out"],
        "nothing beside the design"
    );
    run(&["--json", "j/r.json", "--pdf", "p/r.pdf"]);
    assert!(
        std::fs::read(dir.path().join("p/r.pdf"))
            .unwrap()
            .starts_with(b"%PDF")
    );
    assert_eq!(files(&dir.path().join("j")), ["r.json"]);
    assert_eq!(files(dir.path()), ["d.yaml", "j", "out", "p"]);
    // --out-dir asks for the three default files, except those named elsewhere.
    run(&["--out-dir", "all", "--json", "extra.json"]);
    assert_eq!(files(&dir.path().join("all")), ["d.html", "d.pdf"]);
    assert!(dir.path().join("extra.json").exists());
}
