//! End-to-end tests of the `guideway` binary: every shipped example runs, every invalid-input
//! fixture fails with its expected message and exit code 2, and outputs are whole or absent.

use crate::support::guideway;
use std::path::{Path, PathBuf};

fn files(dir: &str, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .collect();
    v.sort();
    v
}

#[test]
fn every_example_checks_with_a_verdict_and_a_matching_exit_code() {
    let examples = files("examples", "yaml");
    assert!(
        examples.len() >= 6,
        "examples/ holds the shipped design files"
    );
    for e in examples {
        let out = guideway(&["check", e.to_str().unwrap(), "--format", "json"]);
        let code = out.status.code().unwrap();
        assert!(
            code == 0 || code == 1,
            "{}: exit {code}\n{}",
            e.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let status = doc["status"].as_str().unwrap();
        assert_eq!(status == "pass", code == 0, "{}", e.display());
        for key in [
            "frequencies_hz",
            "f1_hz",
            "critical_speed_kmh",
            "eta_design",
            "alpha_design",
        ] {
            assert!(
                doc["derived"][key].is_number() || doc["derived"][key].is_array(),
                "{key}"
            );
        }
        for c in doc["checks"].as_array().unwrap() {
            for key in [
                "id",
                "title",
                "clause",
                "value",
                "limit",
                "unit",
                "utilization",
                "status",
                "governing",
            ] {
                assert!(!c[key].is_null(), "{}: check lacks {key}", e.display());
            }
        }
    }
}

#[test]
fn invalid_inputs_fail_with_their_expected_message_and_exit_2_writing_nothing() {
    let fixtures = files("tests/fixtures/invalid", "yaml");
    assert!(fixtures.len() >= 15);
    let dir = tempfile::tempdir().unwrap();
    for f in fixtures {
        let expected = std::fs::read_to_string(f.with_extension("expected")).unwrap();
        let expected = expected.trim();
        let out_file = dir.path().join("out.json");
        let out = guideway(&[
            "check",
            f.to_str().unwrap(),
            "--format",
            "json",
            "--output",
            out_file.to_str().unwrap(),
        ]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: {stderr}", f.display());
        assert!(
            stderr.contains(expected),
            "{}:\n  expected: {expected}\n  got: {stderr}",
            f.display()
        );
        assert!(stderr.starts_with("error: "), "{stderr}");
        assert!(out.stdout.is_empty());
        assert!(!out_file.exists(), "{}: an output was written", f.display());
    }
}

#[test]
fn check_formats_text_markdown_and_junit_name_every_check() {
    let ex = "examples/shanghai-double-span-n8.yaml";
    let json = guideway(&["check", ex, "--format", "json"]);
    let doc: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    let codes: Vec<&str> = doc["checks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["id"].as_str().unwrap())
        .collect();
    assert_eq!(codes, ["SHM-F1", "SHM-DEFL", "SHM-DAF"]);
    for fmt in ["text", "markdown", "junit"] {
        let out = guideway(&["check", ex, "--format", fmt]);
        let s = String::from_utf8(out.stdout).unwrap();
        for c in &codes {
            assert!(s.contains(c), "{fmt} output lacks {c}");
        }
        assert!(s.contains("Hz"), "{fmt} output shows units");
    }
    let junit = String::from_utf8(guideway(&["check", ex, "--format", "junit"]).stdout).unwrap();
    assert!(junit.starts_with("<?xml"));
    assert_eq!(junit.matches("<testcase").count(), codes.len());
    let text = String::from_utf8(guideway(&["check", ex]).stdout).unwrap();
    assert!(text.contains("verdict: "));
}

#[test]
fn a_failing_design_exits_1_and_junit_reports_the_failure() {
    let ex = "examples/simply-supported-25m.yaml";
    let out = guideway(&["check", ex, "--format", "junit"]);
    assert_eq!(out.status.code(), Some(1));
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.contains("<failure"), "{s}");
}

#[test]
fn output_file_is_written_whole_and_equals_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("result.json");
    let ex = "examples/shanghai-double-span-n8.yaml";
    let a = guideway(&[
        "check",
        ex,
        "--format",
        "json",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert!(a.stdout.is_empty());
    let b = guideway(&["check", ex, "--format", "json"]);
    assert_eq!(std::fs::read(&path).unwrap(), b.stdout);
    let leftovers: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(leftovers.len(), 1, "no temporary file is left behind");
}

#[test]
fn sweep_csv_has_the_contract_columns_and_one_row_per_speed_and_point() {
    let out = guideway(&["sweep", "examples/shanghai-double-span-n4.yaml"]);
    assert_eq!(out.status.code(), Some(0));
    let s = String::from_utf8(out.stdout).unwrap();
    let mut lines = s.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with(
        "speed_kmh,eta,point,x_m,max_deflection_mm,static_deflection_mm,daf,max_acceleration_m_s2"
    ));
    // 20..600 km/h step 5 is 117 speeds; two mid-spans.
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 117 * 2);
    let first: Vec<&str> = rows[0].split(',').collect();
    assert_eq!(first[0], "20.000");
    assert_eq!(first[2], "span1-mid");
    assert!(
        out.stderr.is_empty(),
        "no progress bar when stderr is not a terminal"
    );
}

#[test]
fn rules_from_a_user_file_and_from_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let rules = dir.path().join("mine.yaml");
    std::fs::write(
        &rules,
        "id: mine\ntitle: Mine\nversion: 1\nsource: test\nchecks:\n  - code: M-1\n    title: eta\n    clause: none\n    kind: max_frequency_ratio\n    limit: 0.5\n",
    )
    .unwrap();
    let out = guideway(&[
        "check",
        "examples/shanghai-double-span-n4.yaml",
        "--rules",
        rules.to_str().unwrap(),
        "--format",
        "json",
    ]);
    // eta at 505 km/h is 0.83 > 0.5.
    assert_eq!(out.status.code(), Some(1));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["rules"]["id"], "mine");
    assert_eq!(doc["checks"][0]["status"], "fail");
    let bad = guideway(&[
        "check",
        "examples/shanghai-double-span-n4.yaml",
        "--rules",
        "no-such-set",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("shanghai-hsm"));
}

#[test]
fn schema_is_json_and_knows_every_key_of_the_starter_file() {
    let out = guideway(&["schema"]);
    let schema: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let props = &schema["properties"];
    for key in ["project", "bridge", "train", "trains", "speeds", "rules"] {
        assert!(props.get(key).is_some(), "{key}");
    }
    for key in ["spans", "mass", "f1", "ei", "damping", "modes"] {
        assert!(
            props["bridge"]["properties"].get(key).is_some(),
            "bridge.{key}"
        );
    }
}

#[test]
fn init_writes_a_starter_file_that_checks_and_refuses_to_overwrite() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("design.yaml");
    let p = path.to_str().unwrap();
    let init = guideway(&["init", p]);
    assert_eq!(init.status.code(), Some(0));
    // Issue 29, item 8: the hint names the form a new user from a clone has.
    let said = String::from_utf8_lossy(&init.stderr);
    assert!(said.contains("`cargo run -- check "), "{said}");
    assert!(said.contains("`guideway check "), "{said}");
    // The starter passes its own check, and its first lines say what it is.
    let out = guideway(&["check", p, "--format", "json"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.lines().next().unwrap().contains("starter"), "{text}");
    assert!(text.contains("passes its own check"), "{text}");
    let again = guideway(&["init", p]);
    assert_eq!(again.status.code(), Some(2));
}

#[test]
fn an_output_that_names_the_input_is_refused_and_the_input_kept() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("d.yaml");
    std::fs::copy("examples/shanghai-double-span-n8.yaml", &d).unwrap();
    let before = std::fs::read(&d).unwrap();
    for cmd in ["check", "sweep"] {
        let out = guideway(&[cmd, d.to_str().unwrap(), "--output", d.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{cmd}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("would overwrite the input"));
        assert_eq!(std::fs::read(&d).unwrap(), before);
    }
}

#[test]
fn a_design_asking_for_an_impossible_analysis_is_an_input_error() {
    // A 1000 m span crossed at 16 and 20 km/h with a forced time step of 1e-6 s needs about
    // 1.9e8 steps at 20 km/h, past the engine's limit, though every value is inside its
    // plausible range. The sweep starts below the check's lowest speed (17 km/h: 97 % of
    // f1 d / 4 = 1 Hz × 20 m / 4), as every sweep must.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("d.yaml");
    std::fs::write(
        &d,
        "bridge: {spans: [1000 m], mass: 18 t/m, f1: 1 Hz}\ntrain: {cars: 1, car_length: 20 m, car_load: 100 kN, forces_per_car: 1}\nspeeds: {design: 20 km/h, sweep: {from: 16 km/h, to: 20 km/h, step: 4 km/h}}\nanalysis: {time_step: 1e-6 s}\nrules: shanghai-hsm\n",
    )
    .unwrap();
    let out = guideway(&["check", d.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("d.yaml") && err.contains("time steps"),
        "{err}"
    );
}

#[test]
fn trains_files_next_to_the_design_are_read_and_their_errors_located() {
    let dir = tempfile::tempdir().unwrap();
    let trains = "- name: Short maglev\n  cars: 3\n  car_length: 24.768 m\n  car_load: 690 kN\n  forces_per_car: 4\n- name: Axle pair\n  forces: [{offset: 0 m, load: 200 kN}, {offset: 3 m, load: 200 kN}]\n";
    std::fs::write(dir.path().join("trains.yaml"), trains).unwrap();
    let d = dir.path().join("d.yaml");
    std::fs::write(
        &d,
        "bridge: {spans: [25 m], mass: 18 t/m, f1: 6 Hz}\ntrains: [trains.yaml]\nspeeds: {design: 200 km/h, sweep: {from: 30 km/h, to: 200 km/h, step: 10 km/h}}\nrules: shanghai-hsm\n",
    )
    .unwrap();
    let out = guideway(&["check", d.to_str().unwrap(), "--format", "json"]);
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        doc["design"]["trains"],
        serde_json::json!(["Short maglev", "Axle pair"])
    );
    std::fs::write(
        dir.path().join("trains.yaml"),
        trains.replace("car_load", "car_lode"),
    )
    .unwrap();
    let bad = guideway(&["check", d.to_str().unwrap()]);
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("trains.yaml:4:3") && err.contains("car_lode"),
        "{err}"
    );
}

fn check_documented(format: &str, revision: Option<&str>) -> std::process::Output {
    let mut cmd = crate::support::guideway_command();
    cmd.args([
        "check",
        "tests/fixtures/report/documented.yaml",
        "--format",
        format,
    ]);
    match revision {
        Some(r) => cmd.env("GUIDEWAY_SOURCE_REVISION", r),
        None => cmd.env_remove("GUIDEWAY_SOURCE_REVISION"),
    };
    cmd.output().expect("run guideway")
}

/// An informative check (EN 1991-2:2003 Figure 6.10, informative by default) prints INFO, not
/// PASS, in text, Markdown and JUnit, and is not counted in "n of n checks pass"; the JSON gives
/// it `status: info` with `informative: true`, and the exit code is that of the other checks.
/// Issue 24 (item 4): it states no inequality, so its value stands beside the reference with no
/// comparison sign and no utilization (EN-PHI printed "3.086 <= 1, 3.09").
#[test]
fn informative_checks_print_info_and_are_not_counted() {
    let text = check_documented("text", None);
    assert_eq!(text.status.code(), Some(0));
    let text = String::from_utf8(text.stdout).unwrap();
    let line = text.lines().find(|l| l.starts_with("FX-FIG")).unwrap();
    assert!(
        line.contains("  INFO  ") && !line.contains("PASS"),
        "{line}"
    );
    assert!(line.contains(", reference "), "{line}");
    for sign in ["<=", ">=", "utilization"] {
        assert!(!line.contains(sign), "{line}");
    }
    assert!(
        text.contains("verdict: PASS (1 of 1 checks pass; 1 informative, not counted;"),
        "{text}"
    );
    let md = String::from_utf8(check_documented("markdown", None).stdout).unwrap();
    let row = md.lines().find(|l| l.starts_with("| `FX-FIG`")).unwrap();
    assert!(row.contains("| INFO |") && !row.contains("PASS"), "{row}");
    assert!(row.contains("| reference "), "{row}");
    assert!(!row.contains('≤') && !row.contains('≥'), "{row}");
    let junit = String::from_utf8(check_documented("junit", None).stdout).unwrap();
    assert!(
        junit.contains("tests=\"2\" skipped=\"1\" failures=\"0\""),
        "{junit}"
    );
    let case = &junit[junit.find("name=\"FX-FIG").unwrap()..];
    let case = &case[..case.find("</testcase>").unwrap()];
    assert!(case.contains("<skipped message=\"FX-FIG: INFO"), "{case}");
    let json: serde_json::Value =
        serde_json::from_slice(&check_documented("json", None).stdout).unwrap();
    let fig = json["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "FX-FIG")
        .unwrap();
    assert_eq!(fig["status"], "info");
    assert_eq!(fig["informative"], true);
    assert_eq!(
        json["status"], "pass",
        "an informative check neither passes nor fails"
    );
    assert_eq!(json["document_version"], 2);
}

/// The rule set's title, version, source, note and not-checked list are printed under the
/// verdict in text and Markdown, and are keys of the JSON.
#[test]
fn rule_set_source_note_and_scope_are_printed() {
    let text = String::from_utf8(check_documented("text", None).stdout).unwrap();
    let verdict = &text[text.find("verdict:").unwrap()..];
    for needle in [
        "rule set: Fixture rules with an informative check (informative-fixture version 7); source: Ji et al., Sensors 2024, 24(17), 5527, section 2.2; EN 1991-2:2003 Figure 6.10",
        "note: Fixture note that the reader must see beside the verdict.",
        "not checked: fixture item one not checked; fixture item two not checked",
    ] {
        assert!(
            verdict.contains(needle),
            "{needle} missing after the verdict:\n{text}"
        );
    }
    let md = String::from_utf8(check_documented("markdown", None).stdout).unwrap();
    assert!(md.contains("Note: Fixture note that the reader must see beside the verdict."));
    assert!(
        md.contains("Not checked: fixture item one not checked; fixture item two not checked.")
    );
    let json: serde_json::Value =
        serde_json::from_slice(&check_documented("json", None).stdout).unwrap();
    assert_eq!(
        json["rules"]["note"],
        "Fixture note that the reader must see beside the verdict."
    );
    assert_eq!(
        json["rules"]["not_checked"][0],
        "fixture item one not checked"
    );
}

/// The shipped EN rule set lists what its own note says it does not check.
#[test]
fn en_rule_set_lists_what_it_does_not_check() {
    let (file, text) = guideway::rules::builtin("en-1991-2").expect("the shipped EN rule set");
    let rules = guideway::rules::parse_rules(file, text).expect("it parses");
    assert_eq!(
        rules.not_checked,
        [
            "deck twist",
            "vertical deflection for passenger comfort",
            "end rotations",
            "fatigue (EN 1991-2:2003 6.4.6.6)",
            "a capacity for the design moment and shear of 6.4.6.5(3) (informative here)",
        ]
    );
    let note = rules.note.unwrap();
    for item in [
        "deck twist",
        "vertical deflection for passenger comfort",
        "end rotations",
    ] {
        assert!(note.contains(item), "the note says {item}");
    }
}

/// GUIDEWAY_SOURCE_REVISION replaces the revision recorded at build time; without it the
/// build's own revision (a 40-digit commit, `-dirty` when the tree had changes) or "unknown".
#[test]
fn source_revision_override_and_build_value() {
    let fixed: serde_json::Value =
        serde_json::from_slice(&check_documented("json", Some("abc123-test")).stdout).unwrap();
    assert_eq!(fixed["source_revision"], "abc123-test");
    let built: serde_json::Value =
        serde_json::from_slice(&check_documented("json", None).stdout).unwrap();
    let rev = built["source_revision"].as_str().unwrap();
    let commit = rev.strip_suffix("-dirty").unwrap_or(rev);
    assert!(
        rev == "unknown" || (commit.len() == 40 && commit.chars().all(|c| c.is_ascii_hexdigit())),
        "source revision {rev:?}"
    );
}

// Issue 29, item 12: `check` and `report` show a progress bar on standard error when it is a
// terminal, labelled with the command, and never otherwise. The terminal is `script`'s
// pseudo-terminal (util-linux); without it the terminal half is skipped with a note.
#[test]
fn check_shows_its_progress_on_a_terminal_only() {
    let dir = tempfile::tempdir().unwrap();
    let design = dir.path().join("d.yaml");
    // One force on one span over 601 speeds: a few seconds, and enough runs for a bar.
    std::fs::write(
        &design,
        "bridge:\n  spans: [25 m]\n  mass: 18 t/m\n  f1: 2.09 Hz\ntrain:\n  forces:\n    - {offset: 0 m, load: 690 kN}\nspeeds:\n  design: 505 km/h\n  sweep: {from: 20 km/h, to: 620 km/h, step: 1 km/h}\nrules: shanghai-hsm\n",
    )
    .unwrap();
    let d = design.to_str().unwrap();
    let piped = guideway(&["check", d]);
    let err = String::from_utf8_lossy(&piped.stderr);
    assert!(!err.contains("speeds × trains"), "a bar on a pipe: {err}");
    let has_script = std::process::Command::new("script")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_script {
        eprintln!("note: no `script` command; the terminal half of this test is skipped");
        return;
    }
    let typescript = dir.path().join("typescript");
    let bin = env!("CARGO_BIN_EXE_guideway");
    let status = std::process::Command::new("script")
        .args(["-qfec", &format!("'{bin}' check '{d}' > /dev/null")])
        .arg(&typescript)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(matches!(status.code(), Some(0 | 1)), "{status:?}");
    let seen = String::from_utf8_lossy(&std::fs::read(&typescript).unwrap()).into_owned();
    assert!(seen.contains("check: "), "no bar on the terminal: {seen}");
    assert!(
        seen.contains("speeds × trains"),
        "no bar on the terminal: {seen}"
    );
}

/// A design without `speeds.sweep` gets the default sweep from 10 km/h, started lower where a
/// check reads lower speeds (here 97 % of f1 d / 4 = 2 Hz × 3.096 m / 4 = 5.57 km/h, so 5 km/h),
/// and says so in its inputs; a sweep the file gives is refused instead.
#[test]
fn a_default_sweep_starts_at_the_lowest_speed_a_check_reads() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("d.yaml");
    let design = "bridge: {spans: [25 m], mass: 18 t/m, f1: 2 Hz}\ntrain: {cars: 2, car_length: 24.768 m, car_load: 690 kN, forces_per_car: 8}\nspeeds: {design: 100 km/h}\nrules: shanghai-hsm\n";
    std::fs::write(&d, design).unwrap();
    let out = guideway(&["check", d.to_str().unwrap(), "--format", "json"]);
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["analysis"]["speed_from_kmh"].as_f64(), Some(5.0));
    let text = serde_json::to_string(&doc["design"]).unwrap();
    assert!(text.contains("the lowest speed a check"), "{text}");
    std::fs::write(
        &d,
        design.replace(
            "{design: 100 km/h}",
            "{design: 100 km/h, sweep: {from: 10 km/h, to: 120 km/h, step: 5 km/h}}",
        ),
    )
    .unwrap();
    let out = guideway(&["check", d.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("speeds.sweep.from") && err.contains("5 to 10 km/h is left out"),
        "{err}"
    );
}
