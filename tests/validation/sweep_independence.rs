//! A verdict that does not depend on the sweep: every shipped example with its own rule set,
//! checked with the design's sweep and with a 0.5 km/h sweep over the union of its checks'
//! speed ranges (both ends from `rules::evaluate::check_ranges`: the rule set's lowest speed
//! or the default below the lowest predicted resonance, up to each check's speed factor × the
//! design speed), every other input and the rule set's refinement the same. Each check's
//! value must agree within 0.05 % and its status must be the same.
//!
//! Source: none but the definition of a check over a range of speeds (EN 1991-2:2003
//! 6.4.6.2(3): a series of speeds, with smaller steps near the resonance speeds). The fine
//! sweep is the reference: a 0.5 km/h step is 0.2 % of the lowest resonance speed of these
//! examples' ranges, where a peak's half-width is about zeta of its speed (1 to 2 %).
//! Tolerance 0.05 %: the peak refinement locates each peak to a thousandth of the design
//! sweep's step, and a peak is flat to second order (an acceleration's corner, to first:
//! convergence_sweep_step.rs and refinement_check_range.rs measure both). The test can fail:
//! before the lower end was part of each range, `examples/shanghai-girder-row.yaml` swept
//! 430 to 505 km/h and passed SHM-DAF at 1.113 where 237 km/h gives 1.21.

use guideway::model::Sweep;
use guideway::pipeline::{self, PathPolicy, RulesSource};
use guideway::rules::Status;
use guideway::rules::evaluate::check_ranges;
use guideway::units::kmh_to_ms;
use std::path::{Path, PathBuf};

/// Every example that names its own rule set.
fn examples() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir("examples")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .filter(|p| {
            std::fs::read_to_string(p)
                .unwrap()
                .lines()
                .any(|l| l.starts_with("rules:"))
        })
        .collect();
    v.sort();
    v
}

/// (code, value, status) of every check of `path`, with its sweep replaced by `sweep`.
fn checked(path: &Path, sweep: Option<Sweep>) -> Vec<(String, f64, Status)> {
    let mut loaded = pipeline::load(path, RulesSource::Design, PathPolicy::DesignFolder)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    if let Some(s) = sweep {
        loaded.design.design.sweep = s;
    }
    let c = pipeline::check(loaded, &()).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    c.outcome
        .findings
        .iter()
        .map(|f| (f.id.clone(), f.value, f.status))
        .collect()
}

/// The fine sweep over the union of the checks' speed ranges: 0.5 km/h from the lowest lower
/// end to the highest upper end (the upper end added by the sweep when off the grid).
fn fine_sweep(path: &Path) -> Option<Sweep> {
    let loaded = pipeline::load(path, RulesSource::Design, PathPolicy::DesignFolder).unwrap();
    let rules = &loaded.rules.as_ref()?.rules;
    let ranges: Vec<_> = check_ranges(rules, &loaded.design.design)
        .into_iter()
        .flatten()
        .collect();
    let from = ranges
        .iter()
        .map(|r| r.speeds.from)
        .fold(f64::INFINITY, f64::min);
    let to = ranges.iter().map(|r| r.speeds.to).fold(0.0, f64::max);
    (from < to).then(|| Sweep {
        from,
        to,
        step: kmh_to_ms(0.5),
    })
}

#[test]
fn every_examples_verdict_is_the_same_with_a_half_km_h_sweep_over_its_checks_ranges() {
    let all = examples();
    assert!(all.len() >= 8, "{all:?}");
    let mut compared = 0;
    for path in all {
        let Some(fine) = fine_sweep(&path) else {
            continue;
        };
        let design = checked(&path, None);
        let reference = checked(&path, Some(fine));
        assert_eq!(design.len(), reference.len());
        for ((code, v, s), (_, r, rs)) in design.iter().zip(&reference) {
            let close = (v - r).abs() <= 5e-4 * r.abs() || (v.is_nan() && r.is_nan());
            assert!(
                close,
                "{}: {code} is {v} with the design's sweep, {r} with a 0.5 km/h sweep",
                path.display()
            );
            assert_eq!(s, rs, "{}: {code}: {v} against {r}", path.display());
        }
        compared += 1;
    }
    assert!(
        compared >= 7,
        "only {compared} examples have a check over speeds"
    );
}
