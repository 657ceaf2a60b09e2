//! The working of every check (issue 13, item 1): for every shipped example, `guideway report`
//! writes each check's working into the JSON (`checks[].working`), and every step's
//! substituted numbers and result are found in the PDF's extracted text and in the HTML. The
//! numbers themselves are checked where a closed form gives them: the required f1 of the
//! Shanghai rule set, 1.1 v / l = 1.1 × (505 / 3.6) m/s / 25 m = 6.1722 Hz (Ji et al. 2024,
//! Sensors 24(17) 5527, sec. 2.2), printed rounded up as 6.173 Hz; and every DAF step, whose
//! quotient of the substituted deflections must give the printed DAF to the four digits shown.

use crate::support::guideway_command;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn examples() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    v.sort();
    v
}

/// Text with every kind of white space (the no-break space between a number and its unit,
/// and the line breaks of table cells) removed, so that a step is found however it wraps.
fn squeeze(s: &str) -> String {
    s.chars().filter(|c| !c.is_whitespace()).collect()
}

/// The HTML's text as a reader sees it: the few entities tera writes decoded.
fn html_text(html: &str) -> String {
    html.replace("&#x2F;", "/")
        .replace("&#x27;", "'")
        .replace("&#39;", "'")
        .replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

struct Report {
    json: Value,
    pdf_text: String,
    html_text: String,
}

fn report(design: &Path) -> Report {
    let dir = tempfile::tempdir().unwrap();
    let out = guideway_command()
        .args([
            "report",
            design.to_str().unwrap(),
            "--out-dir",
            dir.path().to_str().unwrap(),
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("SOURCE_DATE_EPOCH", "1700000000")
        .env("GUIDEWAY_SOURCE_REVISION", "0123456789abcdef")
        .output()
        .unwrap();
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{}: {}",
        design.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let stem = design.file_stem().unwrap().to_str().unwrap();
    let read = |ext: &str| std::fs::read(dir.path().join(format!("{stem}.{ext}"))).unwrap();
    let pdf = read("pdf");
    Report {
        json: serde_json::from_slice(&read("json")).unwrap(),
        pdf_text: squeeze(&pdf_extract::extract_text_from_mem(&pdf).unwrap()),
        html_text: squeeze(&html_text(&String::from_utf8(read("html")).unwrap())),
    }
}

/// "0.8569 mm / 0.7635 mm" as (0.8569, 0.7635).
fn quotient(s: &str) -> Option<(f64, f64)> {
    let (a, b) = s.split_once(" / ")?;
    let num = |t: &str| t.split_whitespace().next()?.parse::<f64>().ok();
    Some((num(a)?, num(b)?))
}

#[test]
fn every_check_of_every_example_shows_its_working_in_the_pdf_and_the_html() {
    let mut lines = 0;
    let mut dafs = 0;
    for design in examples() {
        let r = report(&design);
        let name = design.file_name().unwrap().to_string_lossy().to_string();
        let checks = r.json["checks"].as_array().expect("checks");
        assert!(!checks.is_empty(), "{name}");
        for c in checks {
            let id = c["id"].as_str().unwrap();
            let working = c["working"].as_array().expect("a working");
            assert!(working.len() >= 2, "{name} {id}: {working:?}");
            assert!(
                working.iter().any(|w| w["quantity"] == "utilization")
                    || !c["utilization"].as_f64().is_some_and(f64::is_finite),
                "{name} {id}: the working ends with the utilization"
            );
            for w in working {
                for key in ["substituted", "result"] {
                    let s = w[key].as_str().unwrap();
                    if s.is_empty() {
                        continue;
                    }
                    let needle = squeeze(s);
                    assert!(
                        r.pdf_text.contains(&needle),
                        "{name} {id}: the PDF lacks the {key} `{s}` of `{}`",
                        w["quantity"]
                    );
                    assert!(
                        r.html_text.contains(&needle),
                        "{name} {id}: the HTML lacks the {key} `{s}` of `{}`",
                        w["quantity"]
                    );
                    lines += 1;
                }
                if w["quantity"] == "dynamic amplification" {
                    let (dyn_, stat) = quotient(w["substituted"].as_str().unwrap())
                        .unwrap_or_else(|| panic!("{name} {id}: {w}"));
                    let daf: f64 = w["result"].as_str().unwrap().parse().unwrap();
                    // Each of the three numbers is rounded to four digits: 1.5e-3 relative.
                    assert!(
                        ((dyn_ / stat) / daf - 1.0).abs() < 1.5e-3,
                        "{name} {id}: {dyn_} / {stat} is not {daf}"
                    );
                    dafs += 1;
                }
            }
        }
        if name == "shanghai-measured.yaml" {
            // Issue 13: the measured peaks are 2.33 and 2.48 times the computed ones, outside the
            // default band of 0.8 to 1.25: flagged beside the ratio and commented. Issue 24
            // (item 9): the measured f1 is banded too (9.15 / 6.77 = 1.35), and the comment gives
            // the ratios as the table does, to three digits.
            for t in [&r.pdf_text, &r.html_text] {
                assert!(t.contains(&squeeze("outside band")), "{name}: no flag");
                assert!(
                    t.contains(&squeeze("OUTSIDE THE BAND: 3 of the ratios (1.35 to 2.48)")),
                    "{name}: no comment"
                );
            }
        }
        if name == "shanghai-double-span-n8.yaml" {
            let f1 = checks.iter().find(|c| c["id"] == "SHM-F1").unwrap();
            let req = f1["working"]
                .as_array()
                .unwrap()
                .iter()
                .find(|w| w["quantity"] == "required f1")
                .expect("the required f1 step");
            let exact: f64 = 1.1 * (505.0 / 3.6) / 25.0;
            assert!((exact - 6.17222).abs() < 1e-5);
            assert_eq!(req["substituted"], "1.1 × 140.3 m/s / 25 m");
            assert_eq!(req["result"], "6.173 Hz", "a minimum rounded up");
        }
    }
    assert!(lines > 100, "{lines} steps found");
    assert!(dafs >= 7, "{dafs} DAF steps checked");
}
