//! HSLM-B through the binary (issue 26, item 1): EN 1991-2:2003 Table 6.4 asks for HSLM-B on a
//! simply supported span under 7 m, and `trains: en-1991-2` runs it with the N and d that the
//! designer reads from Figure 6.14 and gives beside it (`{hslm-b: {n, d}}`). No published
//! reading of Figure 6.14 could be cited, so guideway checks N and d against the figure's
//! ranges only (N a whole number from 10 to 20, d from 2.5 m to 3.5 m) and says whose reading
//! they are. Refusals are input errors: exit 2, file, line, column, field path and expected.

use crate::support::guideway;

/// A 5 m simple span (< 7 m: HSLM-B alone, Table 6.4) checked against the shipped EN rules,
/// with `trains` as given. The sweep covers the range every check reads, from 40 m/s
/// (EN 1991-2:2003 6.4.6.2(3)) to 1.2 × the design speed (6.4.6.2(1)), coarsely: EN-TRAINS
/// reads no sweep.
fn short_span(trains: &str) -> String {
    format!(
        "bridge:\n  spans: [5 m]\n  mass: 15 t/m\n  f1: 20 Hz\n  damping: 1 %\n  type: prestressed_concrete\n  track: ballasted\ntrains: {trains}\nspeeds:\n  design: 300 km/h\n  sweep: {{from: 144 km/h, to: 360 km/h, step: 54 km/h}}\nrules: en-1991-2\n"
    )
}

fn run(text: &str, args: &[&str]) -> std::process::Output {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("short.yaml");
    std::fs::write(&d, text).unwrap();
    let mut all = vec![args[0], d.to_str().unwrap()];
    all.extend(&args[1..]);
    guideway(&all)
}

/// `trains: [en-1991-2, {hslm-b: {n: 10, d: 3.5 m}}]` on 5 m runs one train, HSLM-B: ten
/// forces of 170 kN, 3.5 m apart (1700 kN, 9 × 3.5 = 31.5 m first to last), and EN-TRAINS
/// passes with nothing missing. The trains' description says whose reading N and d are.
#[test]
fn a_five_metre_simple_span_with_the_en_trains_runs_hslm_b_and_passes_en_trains() {
    let out = run(
        &short_span("[en-1991-2, {hslm-b: {n: 10, d: 3.5 m}}]"),
        &["check", "--format", "json"],
    );
    // The other checks may fail on this deck (exit 1); the input is valid.
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["design"]["trains"], serde_json::json!(["HSLM-B"]));
    let trains = doc["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "EN-TRAINS")
        .expect("the EN rules check the train selection");
    assert_eq!(trains["status"], "pass", "{trains}");
    assert_eq!(trains["value"], 0.0);
    let detail = trains["detail"].as_str().unwrap();
    assert!(
        detail.contains("all 1 required trains were run") && detail.contains("HSLM-B"),
        "{detail}"
    );
}

/// The report names the reading: "N and d read from Figure 6.14 by the designer", with the
/// forces it gives (10 forces, 1700 kN, 31.5 m), in its table of inputs.
#[cfg(feature = "report")]
#[test]
fn the_report_says_n_and_d_were_read_by_the_designer() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("short.yaml");
    std::fs::write(&d, short_span("[en-1991-2, {hslm-b: {n: 10, d: 3.5 m}}]")).unwrap();
    let html = dir.path().join("short.html");
    let out = guideway(&[
        "report",
        d.to_str().unwrap(),
        "--html",
        html.to_str().unwrap(),
    ]);
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Units are kept on the line with no-break spaces.
    let text = std::fs::read_to_string(&html)
        .unwrap()
        .replace('\u{a0}', " ");
    assert!(
        text.contains("N and d read from Figure 6.14 by the designer"),
        "the report does not say whose reading N and d are"
    );
    assert!(
        text.contains("N = 10 point forces of 170 kN at d = 3.5 m")
            && text.contains("10 forces, 1700 kN, 31.5 m"),
        "the forces of N = 10, d = 3.5 m are not in the report"
    );
}

/// `trains: en-1991-2` alone on 5 m is refused at `trains` (line 8, column 9) with a hint
/// that says where N and d go.
#[test]
fn en_trains_without_n_and_d_are_refused_with_a_hint_where_they_go() {
    let out = run(&short_span("en-1991-2"), &["check"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("short.yaml:8:9: trains:"), "{err}");
    assert!(
        err.contains("HSLM-B") && err.contains("Figure 6.14"),
        "{err}"
    );
    assert!(
        err.contains("trains: [en-1991-2, {hslm-b: {n: N, d: D}}]"),
        "the hint says where N and d go: {err}"
    );
    assert!(err.contains("L = 5 m"), "{err}");
}

/// N and d outside Figure 6.14's ranges (N 10 to 20 whole, d 2.5 m to 3.5 m), or missing, are
/// located input errors naming the field; the bounds themselves are accepted.
#[test]
fn n_and_d_outside_figure_6_14_are_located_input_errors() {
    for (hslm_b, field, says) in [
        (
            "{n: 21, d: 3 m}",
            "trains[1].hslm-b.n",
            "outside Figure 6.14's range of N",
        ),
        (
            "{n: 9, d: 3 m}",
            "trains[1].hslm-b.n",
            "outside Figure 6.14's range of N",
        ),
        (
            "{n: 12.5, d: 3 m}",
            "trains[1].hslm-b.n",
            "outside Figure 6.14's range of N",
        ),
        (
            "{n: 12, d: 3.6 m}",
            "trains[1].hslm-b.d",
            "outside Figure 6.14's range of d",
        ),
        (
            "{n: 12, d: 2400 mm}",
            "trains[1].hslm-b.d",
            "outside Figure 6.14's range of d",
        ),
        ("{n: 12}", "trains[1].hslm-b.d", "missing field `d`"),
        ("{d: 3 m}", "trains[1].hslm-b.n", "missing field `n`"),
    ] {
        let text = short_span(&format!("[en-1991-2, {{hslm-b: {hslm_b}}}]"));
        let out = run(&text, &["check"]);
        assert_eq!(out.status.code(), Some(2), "{hslm_b}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("short.yaml:8:"), "{hslm_b}: {err}");
        assert!(err.contains(&format!("{field}: ")), "{hslm_b}: {err}");
        assert!(err.contains(says), "{hslm_b}: {err}");
        assert!(err.contains("expected:"), "{hslm_b}: {err}");
    }
    // Combined with another train field, it is refused too.
    let out = run(
        &short_span("[{hslm-b: {n: 12, d: 3 m}, name: B}]"),
        &["check"],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot be combined with `name`"));
    // The bounds, in their own unit and in another, are inside.
    for hslm_b in ["{n: 10, d: 2.5 m}", "{n: 20, d: 3500 mm}"] {
        let text = short_span(&format!("[en-1991-2, {{hslm-b: {hslm_b}}}]"));
        let out = run(&text, &["check"]);
        assert!(
            matches!(out.status.code(), Some(0 | 1)),
            "{hslm_b}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// A bare `hslm-b` names no train (it has no N and d of its own): refused at its entry with
/// the form that gives them; `trains show hslm-b` says the same; `guideway trains` lists how
/// to give HSLM-B, with its source.
#[test]
fn a_bare_hslm_b_name_says_how_to_give_n_and_d() {
    let out = run(&short_span("[hslm-b]"), &["check"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("short.yaml:8:") && err.contains("trains[0]: "),
        "{err}"
    );
    assert!(err.contains("{hslm-b: {n: N, d: D}}"), "{err}");

    let show = guideway(&["trains", "show", "hslm-b"]);
    assert_eq!(show.status.code(), Some(2));
    let err = String::from_utf8_lossy(&show.stderr);
    assert!(
        err.contains("Figure 6.14") && err.contains("{hslm-b: {n: N, d: D}}"),
        "{err}"
    );

    let list = guideway(&["trains"]);
    assert_eq!(list.status.code(), Some(0));
    let text = String::from_utf8_lossy(&list.stdout);
    let line = text
        .lines()
        .find(|l| l.starts_with("hslm-b "))
        .expect("guideway trains lists HSLM-B");
    assert!(
        line.contains("read from Figure 6.14 by the designer")
            && line.contains("EN 1991-2:2003 6.4.6.1.1"),
        "{line}"
    );
}
