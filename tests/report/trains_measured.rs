//! Reports of designs with several trains and with field measurements, end to end through
//! `guideway report`: the governing train is named on the cover, the figures show the envelope
//! and the per-train curves of the trains with the highest peaks (said so in the caption), and
//! measured peaks get their own "measured against computed" table whose ratios are
//! measured / computed of the numbers shown.
#![cfg(feature = "report")]

use crate::support::guideway_command;
use std::path::Path;

/// Runs `guideway report` on an example into a fresh folder: (HTML, PDF text, sweep CSV rows).
fn report(example: &str) -> (String, String, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let design = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(example);
    let out = guideway_command()
        .args(["report", design.to_str().unwrap(), "--out-dir"])
        .arg(dir.path())
        .env("SOURCE_DATE_EPOCH", "1700000000")
        .env("GUIDEWAY_SOURCE_REVISION", "0123456789abcdef")
        .output()
        .unwrap();
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stem = example.trim_end_matches(".yaml");
    let html = std::fs::read_to_string(dir.path().join(format!("{stem}.html"))).unwrap();
    let pdf = std::fs::read(dir.path().join(format!("{stem}.pdf"))).unwrap();
    let text = pdf_extract::extract_text_from_mem(&pdf).unwrap();
    let text = text.split_whitespace().collect::<Vec<_>>().join(" ");
    (html, text, dir)
}

/// The per-train peak DAF at span1-mid over the sweep, from `guideway sweep --format csv`
/// (the engine's own numbers, independent of the report code): (train, peak), highest first.
fn train_daf_peaks(example: &str) -> Vec<(String, f64)> {
    let design = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(example);
    let out = guideway_command()
        .args(["sweep", design.to_str().unwrap(), "--format", "csv"])
        .output()
        .unwrap();
    let csv = String::from_utf8(out.stdout).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (daf, train) = (col("daf"), col("train"));
    let mut peaks: Vec<(String, f64)> = vec![];
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let v: f64 = f[daf].parse().unwrap();
        match peaks.iter_mut().find(|(t, _)| t == f[train]) {
            Some(p) => p.1 = p.1.max(v),
            None => peaks.push((f[train].to_string(), v)),
        }
    }
    peaks.sort_by(|a, b| b.1.total_cmp(&a.1));
    peaks
}

/// Ten HSLM-A trains: the cover names the governing train (the EN-ACC check's, from the JSON
/// result), and the DAF caption names the three trains with the highest DAF peaks, in order.
#[test]
fn several_trains_name_the_governing_train_and_the_drawn_trains() {
    let example = "hslm-a-high-speed-rail.yaml";
    let (html, text, dir) = report(example);
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("hslm-a-high-speed-rail.json")).unwrap(),
    )
    .unwrap();
    // The governing train is that of the worst check naming a train.
    let worst = json["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["governing"]["train"].is_string())
        .max_by(|a, b| {
            a["utilization"]
                .as_f64()
                .unwrap()
                .total_cmp(&b["utilization"].as_f64().unwrap())
        })
        .unwrap();
    let train = worst["governing"]["train"].as_str().unwrap();
    let cover = format!("governing train: {train}");
    assert!(html.contains(&format!(
        "<dt>Governing train</dt><dd id=\"governing-train\">{train} ("
    )));
    assert!(html.contains(&cover), "HTML lacks {cover}");
    assert!(text.contains(&cover), "PDF lacks {cover}");

    let peaks = train_daf_peaks(example);
    assert_eq!(peaks.len(), 10);
    let top: Vec<&str> = peaks[..3].iter().map(|(t, _)| t.as_str()).collect();
    let caption = format!(
        "the three trains with the highest peaks of the 10 ({})",
        top.join(", ")
    );
    assert!(html.contains(&caption), "HTML caption lacks {caption}");
    assert!(text.contains(&caption), "PDF caption lacks {caption}");
    // Legends: the envelope and each drawn train, and no train beyond the three.
    assert!(html.contains("span1-mid: envelope of 10 trains"));
    for t in &top {
        assert!(
            html.contains(&format!("{t} at span1-mid")),
            "legend lacks {t}"
        );
    }
    // The time-history figure names whose passage it shows.
    assert!(html.contains("at the governing speed ") && html.contains("km/h, train HSLM-A"));
    let fourth = &peaks[3].0;
    assert!(!html.contains(&format!("{fourth} at span1-mid")));
    // The EN 1991-2:2003 6.4.6.5(3) comparison along the deck (its own block, two figures and
    // the table of maxima) and the L/600 deformation check, in both renderings; the table's
    // sagging moment is the JSON's largest design moment.
    for t in [&html, &text] {
        assert!(t.contains("Design load effects, EN 1991-2:2003 6.4.6.5(3)"));
        assert!(t.contains("EN-DEFL"));
        assert!(t.contains("sagging moment"));
    }
    assert!(html.contains("id=\"fig-load-moment\"") && html.contains("id=\"fig-load-shear\""));
    // The envelope along the deck (its own block: three figures, each ringing its governing
    // extreme, and the table of maxima with a row per support's reaction), in both renderings.
    for t in [&html, &text] {
        assert!(t.contains("Envelope along the deck"));
        assert!(t.contains("reaction, support 1") && t.contains("reaction, support 2"));
        assert!(t.contains("bending moment") && t.contains("kN·m"));
    }
    for id in ["fig-deck-acceleration", "fig-deck-moment", "fig-deck-shear"] {
        assert!(html.contains(&format!("id=\"{id}\"")), "HTML lacks {id}");
    }
    assert!(html.contains("governing: ") && html.contains("crawl (quasi-static), max and min"));
    let sections = json["load_effect_comparison"]["sections"]
        .as_array()
        .unwrap();
    assert_eq!(sections.len(), 21);
    let largest = sections
        .iter()
        .map(|r| r["design_moment_max_kn_m"].as_f64().unwrap())
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(html.contains(&format!(
        "<td>sagging moment</td><td class=\"num\">{}</td>",
        guideway::units::format_sig(largest, 4)
    )));
}

fn cell_numbers(row: &str) -> Vec<f64> {
    row.split("<td class=\"num\">")
        .skip(1)
        .filter_map(|c| c.split('<').next()?.parse().ok())
        .collect()
}

/// The paper's measured midspan deflections (Ji et al. 2024, Figures 10 and 11: 1.875 mm at
/// 300 km/h, 2.00 mm at 430 km/h) appear in their own table, with ratio = measured / computed
/// of the shown values (to the 3 significant digits shown: 0.5 % plus rounding of the inputs),
/// and as markers on the DAF and deflection figures; they are no longer in the method table.
#[test]
fn measurements_get_their_own_table_and_markers() {
    let (html, text, _dir) = report("shanghai-measured.yaml");
    let start = html
        .find("<table class=\"measured\">")
        .expect("measured table");
    let table = &html[start..start + html[start..].find("</table>").unwrap()];
    let rows: Vec<&str> = table.split("<tr>").skip(2).collect();
    // The two measured peaks, then (issue 24, item 9) the measured f1 against mode 1 of the
    // analysis: 9.15 Hz / 6.77 Hz = 1.35, outside the default band.
    assert_eq!(rows.len(), 3, "{table}");
    let f1 = rows[2];
    for needle in [
        "<td>f1</td>",
        ">9.15<",
        ">6.77<",
        "1.35<strong class=\"flag\"> outside band",
        "Ji et al. 2024, Figure 9",
    ] {
        assert!(f1.contains(needle), "{needle}: {f1}");
    }
    for (row, (speed, measured)) in rows.iter().zip([(300.0, 1.875), (430.0, 2.0)]) {
        let n = cell_numbers(row);
        // speed, measured, computed, ratio
        assert_eq!(n.len(), 4, "{row}");
        assert_eq!(n[0], speed);
        assert_eq!(n[1], measured);
        let ratio = n[1] / n[2];
        assert!((n[3] - ratio).abs() <= 0.006 * ratio, "{row}");
        assert!(row.contains("Ji et al. 2024, Figure 1"), "{row}");
    }
    assert!(text.contains("Measured against computed"));
    assert!(text.contains("Ji et al. 2024, Figure 10"));
    let method_at = html.find("<section id=\"method\">").unwrap();
    assert!(!html[method_at..].contains("Measured at"));
    assert!(html.contains("Triangles: measured peak deflection / computed static deflection"));
    assert!(html.contains("Triangles: measured peak deflections."));
}

/// The measured example with a time-history CSV beside it for the 300 km/h peak: a half sine
/// of 1.875 mm (positive down, as a displacement transducer often records it) over 2.5 s at
/// 1 kHz. Returns the folder holding `d.yaml` and, when `write_csv`, `rec-300.csv`.
fn design_with_history(write_csv: bool) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let src = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/shanghai-measured.yaml"),
    )
    .unwrap();
    let with = src.replace(
        "source: \"Ji et al. 2024, Figure 10\"}",
        "source: \"Ji et al. 2024, Figure 10\", history: rec-300.csv}",
    );
    assert_ne!(with, src, "the example's 300 km/h peak was found");
    std::fs::write(dir.path().join("d.yaml"), with).unwrap();
    if write_csv {
        let mut csv = String::from("t,deflection_mm\n");
        for i in 0..3000 {
            let t = i as f64 / 1000.0;
            let w = if t < 2.5 {
                1.875 * (std::f64::consts::PI * t / 2.5).sin()
            } else {
                0.0
            };
            csv.push_str(&format!("{t:.3},{w:.5}\n"));
        }
        std::fs::write(dir.path().join("rec-300.csv"), csv).unwrap();
    }
    dir
}

fn report_file(design: &Path, out: &Path) -> std::process::Output {
    guideway_command()
        .arg("report")
        .arg(design)
        .arg("--out-dir")
        .arg(out)
        .env("SOURCE_DATE_EPOCH", "1700000000")
        .env("GUIDEWAY_SOURCE_REVISION", "0123456789abcdef")
        .output()
        .unwrap()
}

/// A measured history is read relative to the design file and drawn over the computed one at
/// its speed; a record whose peak points up is reversed to the figure's downward-negative sign,
/// and the caption says so.
#[test]
fn measured_history_is_overlaid_on_the_computed_one() {
    let dir = design_with_history(true);
    let out = dir.path().join("out");
    let run = report_file(&dir.path().join("d.yaml"), &out);
    // The design fails SHM-DAF (1.212 at 237 km/h, found by the peak refinement); a failing
    // design still gets its report, and exits 1.
    assert_eq!(
        run.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let html = std::fs::read_to_string(out.join("d.html")).unwrap();
    let pdf = std::fs::read(out.join("d.pdf")).unwrap();
    let text = pdf_extract::extract_text_from_mem(&pdf).unwrap();
    let text = text.split_whitespace().collect::<Vec<_>>().join(" ");
    // The page keeps "300 km/h" on one line with a no-break space; read as a reader sees it.
    let html_text = html.replace("&nbsp;", " ").replace('\u{a0}', " ");
    for t in [&html_text, &text] {
        assert!(t.contains("Measured against computed deflection history at span1-mid, 300 km/h"));
        assert!(t.contains("its sign reversed to downward negative"));
    }
    assert!(
        html.contains("measured (rec-300.csv)"),
        "legend names the record"
    );
    assert_eq!(
        html.matches("<svg").count(),
        9,
        "six figures, the overlay, the model sketch and the axle diagram"
    );
}

/// A history file that is not there is an input error (exit 2) naming it; nothing is written.
#[test]
fn missing_history_file_is_an_input_error() {
    let dir = design_with_history(false);
    let out = dir.path().join("out");
    let run = report_file(&dir.path().join("d.yaml"), &out);
    assert_eq!(run.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&run.stderr).contains("rec-300.csv"));
    assert!(
        std::fs::read_dir(&out).map_or(true, |mut d| d.next().is_none()),
        "no report written"
    );
}
