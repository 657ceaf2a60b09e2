//! The job benchmark's own designs and rule set (`benches/jobs/`, run by `cargo bench --bench
//! jobs`) are valid inputs of today's guideway: each loads, and its sweep covers every check's
//! speed range, so a benchmark run times the job rather than a refusal. The three-span design
//! is the one issue 23 specifies (spans, mass, f1, damping, trains, design speed and sweep),
//! and the EN set without its deck-reading checks is the shipped EN set less exactly those
//! checks, so that its time is the reference the issue's 1.5 x target speaks of.
//!
//! Source: the job table of issue 23 and `rules/en-1991-2.yaml`. Tolerance: 1e-12 relative on
//! the unit conversions of the design's fields; 1e-4 on the computed f1 (the finite-element
//! modes of the three spans against the f1 their stiffness is set from).

use guideway::pipeline::{self, PathPolicy, RulesSource};
use guideway::rules::{self, RuleSet};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn loaded(design: &str, rules: RulesSource) -> (guideway::model::Design, RuleSet) {
    let path = root().join(design);
    let l = pipeline::load(&path, rules, PathPolicy::DesignFolder)
        .unwrap_or_else(|e| panic!("{design}: {e}"));
    let rules = l.rules.unwrap_or_else(|| panic!("{design}: no rule set"));
    (l.design.design, rules.rules)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs()
}

#[test]
fn every_job_design_loads_and_its_sweep_covers_every_check() {
    let without_deck = root().join("benches/jobs/en-1991-2-without-deck.yaml");
    let without_deck = without_deck.to_str().expect("path");
    for (design, rules) in [
        ("benches/jobs/continuous-20-30-20.yaml", RulesSource::Design),
        ("benches/jobs/engine-benchmark.yaml", RulesSource::Design),
        (
            "examples/hslm-a-high-speed-rail.yaml",
            RulesSource::Given(without_deck),
        ),
    ] {
        let (d, r) = loaded(design, rules);
        pipeline::check_sweep_covers(&d, &r).unwrap_or_else(|e| panic!("{design}: {e}"));
    }
}

#[test]
fn the_three_span_job_is_the_design_the_issue_specifies() {
    let (d, r) = loaded("benches/jobs/continuous-20-30-20.yaml", RulesSource::Design);
    let spans: Vec<f64> = d.bridge.beam.spans.iter().map(|s| s.length).collect();
    assert_eq!(spans, [20.0, 30.0, 20.0]);
    assert!(d.bridge.beam.spans.iter().all(|s| close(s.mass, 15e3)));
    assert!(close(d.bridge.damping, 0.01));
    assert!(close(d.design_speed, 250.0 / 3.6));
    assert!(close(d.sweep.from, 144.0 / 3.6));
    assert!(close(d.sweep.to, 300.0 / 3.6));
    assert!(close(d.sweep.step, 4.0 / 3.6));
    let names: Vec<String> = d.trains.iter().map(|t| t.load.name.clone()).collect();
    let hslm: Vec<String> = (1..=10).map(|k| format!("HSLM-A{k}")).collect();
    assert_eq!(names, hslm);
    assert_eq!(r.id, "en-1991-2");
    let f1 = guideway::dynamics::compute_modes(
        &d.bridge.beam,
        &guideway::dynamics::ModeSelection::Count(1),
    )
    .expect("modes")
    .frequencies_hz[0];
    // The beam's stiffness follows from the f1 the file gives; the finite-element modes of
    // the three spans reproduce it to the mesh's discretisation (5e-5 relative seen).
    assert!((f1 - 4.0).abs() < 1e-4 * 4.0, "f1 = {f1} Hz");
}

#[test]
fn the_en_set_without_the_deck_is_the_shipped_set_less_its_deck_reading_checks() {
    let (file, text) = rules::builtin("en-1991-2").expect("shipped EN set");
    let shipped = rules::parse_rules(file, text).expect("parses");
    let path = root().join("benches/jobs/en-1991-2-without-deck.yaml");
    let text = std::fs::read_to_string(&path).expect("reads");
    let cut = rules::parse_rules("en-1991-2-without-deck.yaml", &text).expect("parses");
    let json = |c: &rules::Check| serde_json::to_string(c).expect("json");
    let kept: Vec<String> = shipped
        .checks
        .iter()
        .filter(|c| !c.kind.reads_deck())
        .map(json)
        .collect();
    let theirs: Vec<String> = cut.checks.iter().map(json).collect();
    assert_eq!(theirs, kept);
    assert!(shipped.checks.iter().any(|c| c.kind.reads_deck()));
    assert_eq!(
        serde_json::to_string(&cut.analysis).expect("json"),
        serde_json::to_string(&shipped.analysis).expect("json")
    );
}
