//! Field measurements: `guideway identify` on a synthetic record, and a design's
//! `measurements:` checked and listed beside the computed values.

use crate::support::guideway;

/// The fixture record is generated with modes at 9.15 and 14.29 Hz and 2 % damping
/// (tests/validation/identify_fixture.rs documents it); identification must find them within
/// 0.5 % and the damping within 15 % (the tolerances of the identification tests).
#[test]
fn identify_prints_json_with_f1_frequencies_and_damping_per_method() {
    let out = guideway(&[
        "identify",
        "tests/fixtures/records/maglev_300kmh_200hz.csv",
        "--format",
        "json",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f1 = doc["f1_hz"].as_f64().unwrap();
    assert!((f1 - 9.15).abs() < 0.005 * 9.15, "{f1}");
    let freqs = doc["frequencies_hz"].as_array().unwrap();
    assert!(freqs.windows(2).all(|w| w[0].as_f64() < w[1].as_f64()));
    let damping = doc["damping"].as_object().unwrap();
    assert!(damping.len() >= 2);
    for (method, z) in damping {
        let z = z.as_f64().unwrap();
        assert!((z - 0.02).abs() < 0.15 * 0.02, "{method}: {z}");
    }
}

#[test]
fn identify_rejects_a_record_with_nan_naming_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.csv");
    std::fs::write(&p, "t,acc\n0,0.1\n0.001,nan\n0.002,0.3\n").unwrap();
    let out = guideway(&["identify", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 3"));
}

#[test]
fn measured_f1_is_checked_and_measured_peaks_are_listed_beside_computed() {
    let out = guideway(&[
        "check",
        "examples/shanghai-measured.yaml",
        "--format",
        "json",
    ]);
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = doc["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "SHM-F1-MEASURED")
        .expect("the measured f1 has its own finding");
    // 9.15 Hz against 1.1 × 140.28 m/s / 25 m = 6.172 Hz.
    assert_eq!(m["value"], 9.15);
    assert!((m["utilization"].as_f64().unwrap() - 6.172_222 / 9.15).abs() < 1e-5);
    assert_eq!(m["status"], "pass");
    let peaks = doc["measurements"]["peaks"].as_array().unwrap();
    assert_eq!(peaks.len(), 2);
    assert_eq!(peaks[0]["speed_kmh"], 300.0);
    assert_eq!(peaks[1]["speed_kmh"], 430.0);
    for p in peaks {
        let r = p["deflection_ratio"].as_f64().unwrap();
        let expected = p["measured_deflection_mm"].as_f64().unwrap()
            / p["computed_deflection_mm"].as_f64().unwrap();
        assert!((r - expected).abs() < 1e-12);
    }
}

/// Issue 24 (item 9): the measured f1 is labelled measured in the working (it read "f1, mode 1
/// of the analysis") and is banded against the computed f1 as the measured peaks are:
/// 9.15 Hz / 6.77 Hz = 1.352, outside the default band 0.8 to 1.25.
#[test]
fn measured_f1_is_labelled_measured_and_banded_against_the_computed_f1() {
    let out = guideway(&[
        "check",
        "examples/shanghai-measured.yaml",
        "--format",
        "json",
    ]);
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = doc["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "SHM-F1-MEASURED")
        .unwrap();
    let working = m["working"].as_array().unwrap();
    let f1 = working
        .iter()
        .find(|w| w["quantity"] == "first natural frequency")
        .unwrap();
    assert_eq!(f1["formula"], "f1, measured (Ji et al. 2024, Figure 9)");
    assert_eq!(f1["result"], "9.15 Hz");
    assert!(
        !working.iter().any(|w| w["formula"]
            .as_str()
            .unwrap()
            .contains("mode 1 of the analysis")
            && w["result"] == "9.15 Hz"),
        "{working:?}"
    );
    let band = working
        .iter()
        .find(|w| w["quantity"] == "measured against computed f1")
        .unwrap();
    assert_eq!(band["substituted"], "9.15 Hz / 6.77 Hz");
    assert_eq!(band["result"], "1.35, outside the band");
    let ratio = doc["measurements"]["f1_ratio"].as_f64().unwrap();
    assert!((ratio - 9.15 / 6.77).abs() < 1e-9, "{ratio}");
    assert_eq!(doc["measurements"]["f1_outside_band"], true);
    // The computed f1's own check still says where its f1 comes from.
    let computed = doc["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "SHM-F1")
        .unwrap();
    assert!(
        computed["working"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w["formula"] == "f1, mode 1 of the analysis"),
        "{computed}"
    );
}

#[test]
fn identify_plot_is_an_svg_with_the_spectrum_and_the_decay() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("id.svg");
    let out = guideway(&[
        "identify",
        "tests/fixtures/records/maglev_300kmh_200hz.csv",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.starts_with("<svg"));
    assert!(s.contains("frequency f (Hz)") && s.contains("time t (s)"));
    assert!(s.contains("f1 = 9.1"), "the identified f1 is labelled");
}
