//! The stored report view `tests/fixtures/report/view.json`, which the HTML, PDF and figure
//! tests render, is the view of a real run: `tests/fixtures/report/two-span.yaml` (20 m + 30 m
//! continuous, one two-section train, 20 swept speeds) checked against
//! `tests/fixtures/report/rules.yaml` and shaped by `report::build`. This test builds it again
//! and compares; numbers to 1e-9 relative (absolute 1e-12 near zero), as the stored example
//! results. The date is fixed (2026-01-15) so that the view does not follow the clock.
//!
//! Work that changes the view on purpose (its fields, or the engine's numbers) regenerates it in
//! the same commit: `GUIDEWAY_BLESS=1 cargo test --test report view`, then reviews the
//! snapshots that render it (`cargo insta review`).
#![cfg(feature = "report")]

use crate::support::JsonDiff;
use guideway::report::{ReportView, build, view::fmt_fixed};
use serde_json::Value;
use std::path::{Path, PathBuf};

const REL: f64 = 1e-9;
const ABS: f64 = 1e-12;
const DATE: &str = "2026-01-15";

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/report")
        .join(name)
}

/// The view `guideway report` builds for the fixture design, with the time history at the
/// governing case, as the command computes it. The file names are given relative to the
/// repository so that the view does not depend on where it is.
fn real_view() -> ReportView {
    let path = fixture("two-span.yaml");
    let loaded = guideway::pipeline::load(
        &path,
        guideway::pipeline::RulesSource::Design,
        guideway::pipeline::PathPolicy::DesignFolder,
    )
    .expect("the fixture loads");
    let c = guideway::pipeline::check(loaded, &()).expect("the fixture checks");
    let design = &c.design.design;
    let passage = c.governing_passage().expect("a passage").map(|(_, _, p)| p);
    build::build(
        design,
        &c.rules.rules,
        &c.analysis,
        &c.outcome.findings,
        c.outcome.status,
        passage.as_ref(),
        &build::Provenance {
            design_file: "tests/fixtures/report/two-span.yaml",
            design_sha256: &c.design.sha256,
            rules_file: "tests/fixtures/report/rules.yaml",
            rules_sha256: &c.rules.sha256,
            date: DATE,
        },
    )
}

/// The comparison: the view is compared whole, every key both ways.
const DIFF: JsonDiff = JsonDiff {
    rel: REL,
    abs: ABS,
    new_keys_allowed: false,
    skip: &[],
};

#[test]
fn stored_view_is_the_view_of_a_real_run() {
    let mut view = real_view();
    // The version would otherwise move the fixture with every release.
    view.cover.guideway_version = "0.0.0".into();
    view.provenance.guideway_version = "0.0.0".into();
    // So would the source revision with every commit.
    view.cover.source_revision = "0000000".into();
    let actual = serde_json::to_value(&view).unwrap();
    let path = fixture("view.json");
    if std::env::var_os("GUIDEWAY_BLESS").is_some() {
        let text = serde_json::to_string_pretty(&actual).unwrap() + "\n";
        std::fs::write(&path, text).unwrap();
        return;
    }
    let stored: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let diffs = DIFF.diff("view", &stored, &actual);
    assert!(
        diffs.is_empty(),
        "the stored view is not what the run gives ({} differences; regenerate with \
         GUIDEWAY_BLESS=1 if that is meant):\n{}",
        diffs.len(),
        diffs.join("\n")
    );
    // The stored file is what the other report tests render.
    assert_eq!(crate::support::report::stored_view().cover, view.cover);
}

/// The deflection figure's limit line is the limit the check compared against: L/4000 of the
/// governing point's span (20 m: 5 mm), not of the longest span (30 m: 7.5 mm). The fixture's
/// points are placed so that the short span governs.
#[test]
fn deflection_limit_line_is_the_checks_limit_of_the_governing_span() {
    let view = real_view();
    let check = view
        .checks
        .iter()
        .find(|c| c.code == "FX-DDEF")
        .expect("the deflection check");
    assert!(
        (check.limit - 20.0 / 4000.0 * 1e3).abs() < 1e-9,
        "{}",
        check.limit
    );
    let line = view.plots.sweep.deflection_limit_mm.expect("a limit line");
    assert_eq!(line, check.limit);
    let g = view.plots.sweep.deflection_governing.as_ref().unwrap();
    assert!(
        view.plots.sweep.points[g.point].x_m < 20.0,
        "governs on span 1"
    );
    let figures = guideway::report::plots::draw_all(&view).unwrap();
    let label = format!("deflection limit {} mm", fmt_fixed(check.limit, 2));
    assert!(figures.deflection.contains(&label), "{label}");
    assert!(!figures.deflection.contains("deflection limit 7.50 mm"));
}

/// V_cr, eta and alpha in the view are the analysis' (l = 30 m, the longest span), shown as
/// computed: V_cr = 2 l f1 (Ji et al. 2024, eq. 7), eta = 2 v / V_cr, alpha = eta / 2.
#[test]
fn derived_quantities_are_the_analysis_values() {
    let view = real_view();
    let d = &view.derived;
    assert_eq!(d.length_m, 30.0);
    let vcr = 2.0 * 30.0 * d.f1_hz;
    assert!((d.critical_speed_ms - vcr).abs() <= 1e-12 * vcr);
    let eta = 2.0 * (360.0 / 3.6) / vcr;
    assert!((d.eta_design - eta).abs() <= 1e-12 * eta);
    assert!((d.alpha_design - eta / 2.0).abs() <= 1e-12 * eta);
    assert_eq!(d.eta_text, fmt_fixed(eta, 3));
    assert_eq!(d.formulas[1].value_text, d.eta_text);
}

/// The ring on a speed figure sits at the swept speed nearest to the check's governing speed
/// (the check refines its peak between swept speeds: 299.4 km/h is ringed at 300 km/h).
#[test]
fn governing_mark_is_at_the_nearest_swept_speed() {
    let view = real_view();
    let s = &view.plots.sweep;
    for g in [
        &s.daf_governing,
        &s.deflection_governing,
        &s.acceleration_governing,
    ] {
        let g = g.as_ref().expect("a governing mark");
        let k = g.speed_index;
        let best = s
            .speeds_kmh
            .iter()
            .map(|v| (v - g.speed_kmh).abs())
            .fold(f64::INFINITY, f64::min);
        assert_eq!((s.speeds_kmh[k] - g.speed_kmh).abs(), best);
    }
}
