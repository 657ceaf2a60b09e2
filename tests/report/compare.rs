//! `guideway compare --html FILE --pdf FILE`: the comparison written through the report's
//! template and plot machinery. The PDF is a PDF whose text holds every design name and check
//! code; the HTML holds them too, with hostile names escaped; the same SOURCE_DATE_EPOCH gives
//! byte-identical files; and the files appear whole beside nothing else. The span study
//! (`--study`) writes its HTML and PDF the same way.
#![cfg(feature = "report")]

use crate::support::guideway_command;
use std::path::Path;
use std::process::Output;

const BASE: &str = "examples/simply-supported-25m.yaml";

fn compare(args: &[&str], out: &Path) -> Output {
    guideway_command()
        .arg("compare")
        .arg(BASE)
        .args(args)
        .arg("--html")
        .arg(out.join("c.html"))
        .arg("--pdf")
        .arg(out.join("c.pdf"))
        .args(["--format", "json"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("SOURCE_DATE_EPOCH", "1700000000")
        .output()
        .unwrap()
}

fn pdf_text(pdf: &[u8]) -> String {
    let t = pdf_extract::extract_text_from_mem(pdf).unwrap();
    t.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Names and check codes as the JSON result has them, in rank order.
fn names_and_codes(out: &Output) -> (Vec<String>, Vec<String>) {
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let designs = json["designs"].as_array().unwrap();
    let names = designs
        .iter()
        .map(|d| d["name"].as_str().unwrap().to_string())
        .collect();
    let mut codes: Vec<String> = vec![];
    for d in designs {
        for c in d["checks"].as_array().unwrap() {
            let id = c["id"].as_str().unwrap().to_string();
            if !codes.contains(&id) {
                codes.push(id);
            }
        }
    }
    (names, codes)
}

#[test]
fn three_spans_give_a_pdf_and_html_with_every_design_and_check() {
    let dir = tempfile::tempdir().unwrap();
    let out = compare(&["--vary", "bridge.spans=[20 m];[25 m];[31 m]"], dir.path());
    // The Table 1 beam fails f1 >= 1.1 v/l at every span: exit 1, files still written.
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (names, codes) = names_and_codes(&out);
    assert_eq!(names.len(), 3);
    assert!(!codes.is_empty());
    let pdf = std::fs::read(dir.path().join("c.pdf")).unwrap();
    let html = std::fs::read_to_string(dir.path().join("c.html")).unwrap();
    assert!(pdf.starts_with(b"%PDF"));
    let text = pdf_text(&pdf);
    assert!(text.contains("3 designs compared") && text.contains("FAIL"));
    for n in names.iter().chain(&codes) {
        assert!(text.contains(n.as_str()), "PDF text lacks {n}");
        assert!(html.contains(n.as_str()), "HTML lacks {n}");
    }
    // The table's columns follow the ranking: #1 before #2 before #3.
    let cols: Vec<usize> = names
        .iter()
        .enumerate()
        .map(|(i, n)| {
            html.find(&format!("<th class=\"design\">#{} {n}</th>", i + 1))
                .unwrap_or_else(|| panic!("column #{} {n}", i + 1))
        })
        .collect();
    assert!(cols.windows(2).all(|w| w[0] < w[1]));
    // Three overlaid figures, one legend entry per design in each (plus the table's column).
    assert_eq!(html.matches("<svg").count(), 3);
    for (i, n) in names.iter().enumerate() {
        assert_eq!(html.matches(&format!("#{} {n}", i + 1)).count(), 4, "{n}");
    }
    let mut files: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    files.sort();
    assert_eq!(files, ["c.html", "c.pdf"], "no temporary file left");
}

/// Project names that would inject HTML or Typst if spliced come out as text in both.
#[test]
fn hostile_design_names_are_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let out = compare(
        &[
            "--vary",
            "project.name=<script>alert(1)</script> & co;'#read(\"/etc/passwd\") ]*_$'",
        ],
        dir.path(),
    );
    assert!(matches!(out.status.code(), Some(0 | 1)));
    let html = std::fs::read_to_string(dir.path().join("c.html")).unwrap();
    assert!(!html.contains("<script"), "unescaped script tag");
    assert!(html.contains("<td>&lt;script&gt;alert(1)&lt;/script&gt; &amp; co</td>"));
    assert!(html.contains("<td>#read(&quot;/etc/passwd&quot;) ]*_$</td>"));
    let text = pdf_text(&std::fs::read(dir.path().join("c.pdf")).unwrap());
    assert!(text.contains("<script>alert(1)</script> & co"));
    assert!(text.contains("#read(\"/etc/passwd\") ]*_$"));
    assert!(!text.contains("root:"), "a file was read");
}

#[test]
fn same_source_date_epoch_gives_identical_bytes() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    let vary = ["--vary", "bridge.spans=[20 m];[31 m]"];
    compare(&vary, a.path());
    compare(&vary, b.path());
    for f in ["c.html", "c.pdf"] {
        let x = std::fs::read(a.path().join(f)).unwrap();
        let y = std::fs::read(b.path().join(f)).unwrap();
        assert!(x == y, "{f} differs between two runs");
    }
    let html = std::fs::read_to_string(a.path().join("c.html")).unwrap();
    assert!(html.contains("2023-11-14"), "date from SOURCE_DATE_EPOCH");
}

/// `compare --study --html --pdf`: the span study as HTML and PDF, each holding every span
/// length studied, every check code and the check governing each range as the JSON names
/// them; written all or none, never over an input.
#[test]
fn the_span_study_writes_html_and_pdf_with_every_span_and_check() {
    let dir = tempfile::tempdir().unwrap();
    let out = compare(&["--study", "span=20..30:5"], dir.path());
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["kind"], "span_study");
    let ids: Vec<&str> = doc["check_ids"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert!(!ids.is_empty());
    let html = std::fs::read_to_string(dir.path().join("c.html")).unwrap();
    let pdf = std::fs::read(dir.path().join("c.pdf")).unwrap();
    assert!(pdf.starts_with(b"%PDF"));
    let text = pdf_text(&pdf);
    assert!(html.contains("<svg"), "the study's figure is inline");
    for span in ["20", "25", "30"] {
        let cell = format!("<td class=\"num\">{span}</td>");
        assert!(html.contains(&cell), "HTML lacks span {span}");
    }
    for id in &ids {
        assert!(html.contains(id), "HTML lacks check {id}");
        assert!(text.contains(id), "PDF lacks check {id}");
    }
    for g in doc["governs"].as_array().unwrap() {
        let (check, from, to) = (
            g["check"].as_str().unwrap(),
            g["from_span_m"].as_f64().unwrap(),
            g["to_span_m"].as_f64().unwrap(),
        );
        let line = format!("{check} from {from} m to {to} m");
        let single = format!("{check} at {from} m");
        // Each number and its unit kept together by a no-break space, as in the report.
        let nb = |s: &str| s.replace(" m", "\u{a0}m");
        assert!(
            html.contains(&nb(&line)) || html.contains(&nb(&single)),
            "HTML lacks the governing range {line} (number and unit on one line)"
        );
        let text = text.replace('\u{a0}', " ");
        assert!(
            text.contains(&line) || text.contains(&single),
            "PDF lacks the governing range {line}"
        );
    }

    // Outputs over the base design are refused before any work, and nothing is written.
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join(BASE);
    let before = std::fs::read(&base).unwrap();
    let other = tempfile::tempdir().unwrap();
    let refused = guideway_command()
        .args(["compare", BASE, "--study", "span=20..30:5", "--html"])
        .arg(other.path().join("s.html"))
        .arg("--pdf")
        .arg(&base)
        .output()
        .unwrap();
    assert_eq!(refused.status.code(), Some(2));
    assert_eq!(std::fs::read(&base).unwrap(), before);
    assert!(!other.path().join("s.html").exists(), "all or none");
}
