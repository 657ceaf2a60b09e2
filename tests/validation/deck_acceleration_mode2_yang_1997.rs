//! The acceleration checks read the whole deck: at a resonance of the second bending mode of
//! a simple span the peak acceleration is at a quarter point, not at mid-span.
//!
//! Sources: the modes of a simply supported uniform beam are phi_n(x) = sin(n pi x / l) with
//! f_n = n² f1 (Blevins 1979, table 8-1; Fryba 1972, ch. 1), so mode 2 has its node at
//! mid-span and its antinodes at l/4 and 3l/4; a train of equal cars of length d excites mode n
//! in resonance at v = f_n d / j (Yang et al. 1997, eq. 27; EN 1991-2:2003 6.4.6.2 with
//! f_n for f0).
//!
//! Case: one 20 m span, m = 12 t/m, f1 = 5 Hz (f2 = 20 Hz), 1 % damping, 3 modes; ten 18 m
//! cars of two 200 kN forces. Between 200 and 270 km/h the second mode is in resonance at
//! 20 × 18 / j m/s for j = 5, 6 (259.2, 216 km/h) and the first mode at none (its resonances
//! f1 d / j are 324, 162, 108 km/h). The rule set starts every range at 200 km/h, so a check
//! from there up to the design speed 270 km/h reads a mode-2 resonance; one up to 1.6 × 270 = 432 km/h reads 324 km/h, where the first mode (j = 1)
//! and the second (j = 4) are both in resonance.
//!
//! Asserted, exactly (the check reads the same numbers): the check's value is the largest
//! |acceleration| of the deck's per-speed peaks over the speeds of its range and every train;
//! up to the design speed it lies at a quarter point (the mode-2 antinode, a deck position: x =
//! 5 m or 15 m) and exceeds the mid-span value by more than 20 % (at mode-2 resonance mid-span
//! sees only modes 1 and 3) at a speed within 3 km/h of a mode-2 resonance speed; over the whole
//! sweep the check reads a different, larger value, at 324 km/h.
//! The working shows the deck's value and the named point's beside it.

use guideway::analysis::{self, Analysis};
use guideway::dynamics::Quantity;
use guideway::model::{Design, parse_design};
use guideway::rules::{self, Finding, evaluate, parse_rules};
use guideway::units::ms_to_kmh;

const DESIGN: &str = "
project: {name: mode-2 resonance of a simple span}
bridge: {spans: [20 m], mass: 12 t/m, f1: 5 Hz, damping: 1 %, modes: {count: 3}, track: ballasted}
train: {cars: 10, car_length: 18 m, car_load: 400 kN, forces_per_car: 2}
speeds: {design: 270 km/h, sweep: {from: 200 km/h, to: 432 km/h, step: 2 km/h}}
";

const RULES: &str = "
id: deck-acc
title: accelerations along the deck
version: 1
source: test
analysis:
  # The ranges start where the sweep does: below 200 km/h lie the mode-1 resonances at 162 and
  # 108 km/h, which would govern and hide the mode-2 case this test is about.
  lowest_speed: {speed: 200 km/h, clause: 'test: from 200 km/h'}
checks:
  - {code: ACC-V, title: a to v, clause: t, kind: max_acceleration, limit: 3.5, speed_factor: 1.0}
  - {code: ACC-ALL, title: a to 1.6 v, clause: t, kind: max_acceleration, limit: 3.5, speed_factor: 1.6}
  - {code: EN-ACC, title: by track, clause: t, kind: max_deck_acceleration_by_track, speed_factor: 1.0}
";

fn run() -> (Design, Analysis, Vec<Finding>) {
    let design = parse_design("d.yaml", DESIGN).expect("design");
    let rules = parse_rules("r.yaml", RULES).expect("rules");
    let needs = rules::evaluate::analysis_needs(&rules, &design).expect("needs");
    assert!(
        needs.deck,
        "an acceleration check asks for the deck envelope"
    );
    let a = analysis::analyze_with(&design, &needs).expect("analysis");
    let findings = evaluate(&rules, &design, &a).findings;
    (design, a, findings)
}

/// The largest |acceleration| over the deck's per-speed peaks up to `top` (m/s), every train:
/// (value, x, speed).
fn deck_peak(a: &Analysis, top: f64) -> (f64, f64, f64) {
    let deck = a.deck.as_ref().expect("deck");
    let mut best = (0.0, f64::NAN, f64::NAN);
    for (i, s) in deck.per_speed.iter().enumerate() {
        if a.speeds[i] > top * (1.0 + 1e-9) {
            continue;
        }
        for t in 0..a.trains.len() {
            // A check's analysis keeps a speed's entry only where it could give the peak over
            // a check's range (`EnvelopeOptions::per_speed_ranges`; tests/validation/
            // deck_bounds_exact.rs shows the peak is the full one's), so absent entries are
            // those that cannot.
            let Some(q) = deck.at_speed(i, t, Quantity::Acceleration) else {
                continue;
            };
            for e in [q.max, q.min] {
                if e.value.abs() > best.0 {
                    best = (e.value.abs(), e.x, s.speed);
                }
            }
        }
    }
    best
}

/// The largest mid-span |acceleration| up to `top` (m/s).
fn midspan_peak(a: &Analysis, top: f64) -> f64 {
    (0..a.speeds.len())
        .filter(|&i| a.speeds[i] <= top * (1.0 + 1e-9))
        .map(|i| a.trains[0].sweep.speeds[i].points[0].max_acceleration)
        .fold(0.0, f64::max)
}

#[test]
fn at_mode_2_resonance_the_check_reads_the_quarter_point() {
    let (design, a, findings) = run();
    let v = design.design_speed;
    let (deck, x, speed) = deck_peak(&a, v);
    let mid = midspan_peak(&a, v);
    let acc = &findings[0];
    assert_eq!(acc.value, deck, "the check's value is the deck's");
    assert!(
        x == 5.0 || x == 15.0,
        "the peak is at a quarter point, the antinode of mode 2 (x = {x} m)"
    );
    assert!(
        deck > 1.2 * mid,
        "the deck ({deck} m/s²) exceeds mid-span ({mid} m/s²) by more than 20 %"
    );
    // At a mode-2 resonance speed f2 d / j (to the 2 km/h sweep step and its refinement).
    let near = |j: f64| (ms_to_kmh(speed) - ms_to_kmh(20.0 * 18.0 / j)).abs() < 3.0;
    assert!(
        near(5.0) || near(6.0),
        "governed near a mode-2 resonance, at {} km/h",
        ms_to_kmh(speed)
    );
    let g = &acc.governing;
    assert_eq!(g.x_m, Some(x));
    assert_eq!(g.span, Some(1));
    assert_eq!(g.point.as_deref(), Some("deck"));
    assert_eq!(g.speed_kmh, Some(ms_to_kmh(speed)));
    // The working shows the deck's value with its position and the named point's beside it.
    let line = |name: &str| {
        acc.working
            .iter()
            .find(|w| w.quantity == name)
            .unwrap_or_else(|| panic!("working line {name}"))
    };
    let along = line("peak acceleration along the deck");
    assert!(
        along.substituted.contains(&format!("x = {} m", x)),
        "{along:?}"
    );
    let named = line("peak acceleration at the evaluation points");
    assert!(named.substituted.contains("span1-mid"), "{named:?}");
    assert!(
        line("governing case")
            .substituted
            .starts_with("deck at x =")
    );
    // EN-ACC reads the same deck over the same speeds.
    assert_eq!(findings[2].value, deck);
    assert_eq!(findings[2].governing, acc.governing);
}

#[test]
fn a_restricted_speed_range_reads_only_its_speeds() {
    let (design, a, findings) = run();
    let top = 1.6 * design.design_speed;
    let (whole, x, speed) = deck_peak(&a, top);
    let all = &findings[1];
    assert_eq!(all.value, whole);
    // Over the whole sweep the resonance of both modes at 324 km/h governs, larger than the
    // mode-2 peak of the range up to the design speed.
    assert!(
        whole > 1.2 * findings[0].value,
        "{whole} against {}",
        findings[0].value
    );
    assert!(
        (ms_to_kmh(speed) - 324.0).abs() < 3.0,
        "resonance of modes 1 and 2 at {} km/h",
        ms_to_kmh(speed)
    );
    // The deck holds the mid-span: its peak is at least the mid-span's, and the finding
    // names the deck position.
    assert!(whole >= midspan_peak(&a, top), "x = {x} m");
    assert_eq!(all.governing.x_m, Some(x));
}
