//! Peak refinement within each check's own speed range: a check whose range ends below the
//! sweep's largest peak is governed by a lower peak, and that peak must be refined as well as
//! the sweep's largest, or the check's value depends on where the sweep's steps fall.
//!
//! Case: one simply supported 20 m span, f1 = 5 Hz, 1 % damping, three modes, one train of
//! ten 18 m cars, design speed 100 km/h, swept from 30 to 180 km/h; the checks' ranges start at
//! 60 km/h (the rule set's lowest speed). The train's resonance
//! speeds v = f1 d / j (Yang et al. 1997) with d = 18 m are 162 km/h (j = 2: the sweep's
//! largest peak, DAF about 3.6, above the design speed) and 81 km/h (j = 4: DAF about 1.2,
//! inside the range of every check up to the design speed, far below 98 % of the sweep's
//! largest). Reference: the same checks on a 0.1 km/h sweep. Tolerance 0.05 %: three rounds of
//! refinement locate a 5 km/h sweep's peak to 0.005 km/h; a DAF is flat to second order
//! there, an acceleration peak (a corner) is not, and with two rounds (0.05 km/h) the peak
//! acceleration missed by 0.06 %. The test can fail: without the refinement within each check's range the coarse
//! DAF up to the design speed misses the reference by more than the tolerance (asserted).

use guideway::analysis::{self, AnalysisNeeds};
use guideway::model::parse_design;
use guideway::rules::{self, Outcome, RuleSet, evaluate, parse_rules};

const DESIGN: &str = "
project: {name: refinement within a check's range}
bridge: {spans: [20 m], mass: 10 t/m, f1: 5 Hz, damping: 1 %, modes: {count: 3}}
train: {cars: 10, car_length: 18 m, car_load: 400 kN, forces_per_car: 2}
";

/// Every kind that reads the sweep, up to the design speed (below the sweep's largest peak)
/// and up to the sweep's end.
const RULES: &str = "
id: ranges
title: checks over two speed ranges
version: 1
source: test
checks:
  - {code: DAF-V, title: DAF to v, clause: t, kind: max_daf, limit: 1.5, speed_factor: 1.0}
  - {code: DAF-1.8V, title: DAF to 1.8 v, clause: t, kind: max_daf, limit: 1.5, speed_factor: 1.8}
  - {code: ACC-V, title: acceleration to v, clause: t, kind: max_acceleration, limit: 3.5, speed_factor: 1.0}
  - {code: DEFL-V, title: deflection to v, clause: t, kind: max_dynamic_deflection_ratio, limit: 800, speed_factor: 1.0}
  - {code: PHI-V, title: Phi to v, clause: t, kind: dynamic_factor_envelope, maintenance: standard, speed_factor: 1.0}
  - {code: F1, title: f1, clause: t, kind: min_first_frequency, factor: 1.1}
";

fn check(rules: &RuleSet, step: &str, per_range: bool) -> Outcome {
    let design = parse_design(
        "d.yaml",
        &format!(
            "{DESIGN}speeds: {{design: 100 km/h, sweep: {{from: 30 km/h, to: 180 km/h, step: {step}}}}}\n"
        ),
    )
    .unwrap();
    let mut needs = rules::evaluate::analysis_needs(rules, &design).unwrap();
    if !per_range {
        needs = AnalysisNeeds {
            peak_ranges: vec![],
            ..needs
        };
    }
    let a = analysis::analyze_with(&design, &needs).unwrap();
    evaluate(rules, &design, &a)
}

/// `RULES` with its ranges starting at 60 km/h (the case of the module's header), `RULES` with
/// guideway's default lower end (39 km/h: there the j = 4 resonance of the 9 m force spacing
/// at 40.5 km/h gives the largest acceleration on the 1 km/h grid, and the sharp j = 4 peak of
/// the 18 m cars at 81.6 km/h reads 8 % low between its samples: it is refined because every
/// local maximum from 85 % of the top is, `analysis::PEAK_FRACTION`), and the Shanghai set.
fn rule_sets() -> Vec<RuleSet> {
    let (file, text) = rules::builtin("shanghai-hsm").unwrap();
    let from_60 = RULES.replace(
        "source: test\n",
        "source: test\nanalysis: {lowest_speed: {speed: 60 km/h, clause: t}}\n",
    );
    vec![
        parse_rules("ranges.yaml", &from_60).unwrap(),
        parse_rules(
            "ranges-default.yaml",
            &RULES.replace("id: ranges", "id: ranges-default"),
        )
        .unwrap(),
        parse_rules(file, text).unwrap(),
    ]
}

#[test]
fn every_check_s_value_and_verdict_agree_between_5_and_0_1_km_h_sweeps() {
    for rules in rule_sets() {
        let coarse = check(&rules, "5 km/h", true);
        let fine = check(&rules, "0.1 km/h", true);
        assert_eq!(coarse.status, fine.status, "rule set {}", rules.id);
        assert_eq!(coarse.findings.len(), fine.findings.len());
        for (c, f) in coarse.findings.iter().zip(&fine.findings) {
            assert_eq!(c.id, f.id);
            assert_eq!(c.status, f.status, "{}: verdict", c.id);
            assert!(
                (c.value - f.value).abs() <= 5e-4 * f.value.abs(),
                "{} ({}): {} at {:?} km/h with a 5 km/h sweep, {} at {:?} km/h with 0.1 km/h",
                c.id,
                rules.id,
                c.value,
                c.governing.speed_kmh,
                f.value,
                f.governing.speed_kmh
            );
        }
        if rules.id != "ranges" {
            continue;
        }
        // The case is one the refinement within the check's range is needed for.
        let daf = |o: &Outcome, id: &str| {
            let f = o.findings.iter().find(|f| f.id == id).unwrap();
            (f.value, f.governing.speed_kmh.unwrap())
        };
        let (reference, v_ref) = daf(&fine, "DAF-V");
        let (largest, v_largest) = daf(&fine, "DAF-1.8V");
        assert!((v_ref - 81.0).abs() < 3.0, "DAF-V governed at {v_ref} km/h");
        assert!(
            (v_largest - 162.0).abs() < 3.0 && largest > 2.0 * reference,
            "DAF-1.8V {largest} at {v_largest} km/h"
        );
        let (whole, v_whole) = daf(&check(&rules, "5 km/h", false), "DAF-V");
        assert!(
            (whole - reference).abs() > 5e-4 * reference,
            "the whole sweep's refinement alone finds {whole} at {v_whole} km/h (reference {reference}): the case does not test the range"
        );
    }
}
