//! A row of girders end to end (issue 15): the example of three Shanghai-type double-span
//! girders reports the end rotations of every girder and the kink at both joints, with the
//! governing joint, speed and position; the end-rotation and joint-kink kinds read them with
//! limits from a user's rule file; a single girder's end rotations (issue 12) are checked at
//! every support; a joint-kink check on a single girder is refused at the `bridge:` section.

use crate::support::guideway;
use serde_json::Value;

const EXAMPLE: &str = "examples/shanghai-girder-row.yaml";

fn json(args: &[&str]) -> (Option<i32>, Value) {
    let out = guideway(args);
    let doc = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "{e}: {}\n{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )
    });
    (out.status.code(), doc)
}

fn rules(dir: &std::path::Path, checks: &str) -> String {
    let path = dir.join("row-rules.yaml");
    std::fs::write(
        &path,
        format!("id: row\ntitle: Row\nversion: 1\nsource: test\nchecks:\n{checks}"),
    )
    .unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn the_girder_row_example_reports_both_joints_and_the_governing_one() {
    let (code, doc) = json(&["check", EXAMPLE, "--format", "json"]);
    // SHM-DAF fails over the whole range of speeds (tests/validation/sweep_independence.rs).
    assert_eq!(code, Some(1));
    let row = &doc["row"];
    let girders = row["girders"].as_array().unwrap();
    assert_eq!(girders.len(), 3);
    for (g, girder) in girders.iter().enumerate() {
        assert_eq!(girder["start_m"], 50.0 * g as f64);
        assert_eq!(girder["spans_m"], serde_json::json!([25.0, 25.0]));
        let supports = girder["supports"].as_array().unwrap();
        assert_eq!(supports.len(), 3, "two ends and the inner support");
        // A sagging girder turns forward at its left end and back at its right end.
        assert!(supports[0]["peak"].as_f64().unwrap() > 0.0);
        assert!(supports[1]["peak"].as_f64().unwrap() < 0.0);
    }
    let joints = row["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 2);
    // The row runs at every speed of the analysis: the sweep from 20 to 505 km/h and its
    // refinements.
    let speeds: Vec<f64> = row["speeds_kmh"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(
        speeds.len() as u64,
        doc["analysis"]["speeds"].as_u64().unwrap()
    );
    assert_eq!((speeds[0], speeds[speeds.len() - 1]), (20.0, 505.0));
    for (j, joint) in joints.iter().enumerate() {
        let kink = &joint["kink_mrad"];
        assert_eq!(joint["joint"], j + 1);
        assert_eq!(kink["x_m"], 50.0 * (j + 1) as f64);
        assert!(kink["peak"].as_f64().unwrap() > 0.0);
        let v = kink["speed_kmh"].as_f64().unwrap();
        assert!(speeds.contains(&v), "{v}");
        // The head has passed the joint when the kink peaks, by less than one train length.
        let head = kink["head_m"].as_f64().unwrap();
        let x = kink["x_m"].as_f64().unwrap();
        assert!(
            head > x && head < x + 5.0 * 24.768,
            "head {head} m, joint {x} m"
        );
        assert!(kink["daf"].as_f64().unwrap() > 1.0);
        assert_eq!(
            joint["peak_kink_mrad_by_speed"].as_array().unwrap().len(),
            speeds.len()
        );
        // Two sagging girders: the kink is about the sum of the two end rotations.
        let (left, right) = (
            girders[j]["supports"][1]["peak"].as_f64().unwrap(),
            girders[j + 1]["supports"][0]["peak"].as_f64().unwrap(),
        );
        let sum = right - left;
        let peak = kink["peak"].as_f64().unwrap();
        assert!(
            peak <= sum * 1.000001 && peak > 0.6 * sum,
            "{peak} against {sum}"
        );
    }
    assert_eq!(row["governing_joint"], 1);
    assert_eq!(row["integrations_per_speed"], 1);
}

#[test]
fn end_rotation_and_kink_checks_name_the_joint_speed_and_position() {
    let dir = tempfile::tempdir().unwrap();
    let file = rules(
        dir.path(),
        "  - {code: R-END, title: end rotation, clause: none, kind: max_end_rotation, limit: 0.1 mrad}\n  - {code: R-KINK, title: kink, clause: none, kind: max_joint_kink, limit: 1 mrad}\n",
    );
    let (code, doc) = json(&["check", EXAMPLE, "--rules", &file, "--format", "json"]);
    assert_eq!(code, Some(1), "the 0.1 mrad end-rotation limit fails");
    let checks = doc["checks"].as_array().unwrap();
    let end = &checks[0];
    assert_eq!(end["status"], "fail");
    assert_eq!(end["unit"], "mrad");
    assert_eq!(end["limit"], 0.1);
    // The check's value is the largest |peak| over every support of every girder of the row,
    // and it names that girder and support.
    let mut worst = (0.0_f64, 0, String::new());
    for (g, girder) in doc["row"]["girders"].as_array().unwrap().iter().enumerate() {
        for s in girder["supports"].as_array().unwrap() {
            let p = s["peak"].as_f64().unwrap().abs();
            if p > worst.0 {
                worst = (p, g + 1, s["position"].as_str().unwrap().to_string());
            }
        }
    }
    assert_eq!(end["value"].as_f64().unwrap(), worst.0);
    assert_eq!(end["governing"]["girder"], worst.1);
    assert_eq!(end["governing"]["point"], worst.2.as_str());
    let kink = &checks[1];
    assert_eq!(kink["status"], "pass");
    assert_eq!(kink["governing"]["joint"], 1);
    assert_eq!(kink["governing"]["x_m"], 50.0);
    let k1 = &doc["row"]["joints"][0]["kink_mrad"];
    assert_eq!(kink["governing"]["speed_kmh"], k1["speed_kmh"]);
    assert_eq!(kink["value"], k1["peak"]);
    assert_eq!(kink["governing"]["head_m"], k1["head_m"]);
    let text = guideway(&["check", EXAMPLE, "--rules", &file]);
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(text.contains("joint 1"), "{text}");
}

#[test]
fn a_single_girder_checks_every_support_and_refuses_a_kink_check() {
    let dir = tempfile::tempdir().unwrap();
    let file = rules(
        dir.path(),
        "  - {code: R-END, title: end rotation, clause: none, kind: max_end_rotation, limit: 1 mrad}\n",
    );
    let (code, doc) = json(&[
        "check",
        "examples/shanghai-double-span-n4.yaml",
        "--rules",
        &file,
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0));
    let supports = doc["row"]["girders"][0]["supports"].as_array().unwrap();
    assert_eq!(supports.len(), 3);
    assert!(doc["row"]["joints"].as_array().unwrap().is_empty());
    let end = &doc["checks"][0];
    assert!(end["governing"].get("girder").is_none());
    let largest = supports
        .iter()
        .map(|s| s["peak"].as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    assert_eq!(end["value"].as_f64().unwrap(), largest);
    let kink = rules(
        dir.path(),
        "  - {code: R-KINK, title: kink, clause: none, kind: max_joint_kink, limit: 1 mrad}\n",
    );
    let out = guideway(&[
        "check",
        "examples/shanghai-double-span-n4.yaml",
        "--rules",
        &kink,
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bridge.girders"), "{err}");
}

#[test]
fn girder_rows_are_validated_with_their_field_paths() {
    let dir = tempfile::tempdir().unwrap();
    let design = |bridge: &str| {
        let path = dir.path().join("row.yaml");
        std::fs::write(
            &path,
            format!(
                "project: {{name: row}}\nbridge:\n{bridge}train: {{cars: 2, car_length: 20 m, car_load: 400 kN}}\nspeeds: {{design: 100 km/h, sweep: {{from: 20 km/h, to: 100 km/h, step: 40 km/h}}}}\nrules: shanghai-hsm\n"
            ),
        )
        .unwrap();
        let out = guideway(&["check", path.to_str().unwrap()]);
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let (code, err) = design("  mass: 12 t/m\n  f1: 5 Hz\n  girders:\n    - {spans: [-20 m]}\n");
    assert_eq!(code, Some(2));
    assert!(err.contains("bridge.girders[0].spans[0]"), "{err}");
    let (code, err) =
        design("  mass: 12 t/m\n  f1: 5 Hz\n  girders:\n    - {spans: [20 m], count: 500}\n");
    assert_eq!(code, Some(2));
    assert!(err.contains("bridge.girders[0].count"), "{err}");
    let (code, err) = design(
        "  mass: 12 t/m\n  f1: 5 Hz\n  girders:\n    - {spans: [20 m], count: 150}\n    - {spans: [20 m], count: 100}\n",
    );
    assert_eq!(code, Some(2));
    assert!(err.contains("more than 200 girders"), "{err}");
    let (code, err) =
        design("  spans: [20 m]\n  mass: 12 t/m\n  f1: 5 Hz\n  girders:\n    - {spans: [20 m]}\n");
    assert_eq!(code, Some(2));
    assert!(err.contains("both `spans` and `girders`"), "{err}");
    let (code, err) =
        design("  mass: 12 t/m\n  girders:\n    - {spans: [20 m], f1: 5 Hz, gap: -1 m}\n");
    assert_eq!(code, Some(2));
    assert!(err.contains("bridge.girders[0].gap"), "{err}");
    let (code, err) = design("  girders:\n    - {spans: [20 m], f1: 5 Hz}\n");
    assert_eq!(code, Some(2));
    assert!(err.contains("bridge.girders[0].spans[0].mass"), "{err}");
    // Girders of their own: f1 per girder, the bridge's mass shared, a gap at the joint.
    let (code, err) = design(
        "  mass: 12 t/m\n  girders:\n    - {spans: [20 m], f1: 5 Hz, gap: 0.1 m}\n    - {spans: [20 m, 20 m], f1: 4 Hz, damping: 1 %}\n",
    );
    assert!(matches!(code, Some(0) | Some(1)), "{err}");
}
