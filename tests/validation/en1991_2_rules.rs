//! The EN 1991-2 check kinds (`max_code_damping`, `first_frequency_limits`,
//! `max_deck_acceleration_by_track`, `dynamic_factor_envelope` (the 6.4.6.5(3) comparison),
//! `max_bending_moment`, `max_shear`, `lm71_deflection_ratio`), the analysis needs a rule
//! set can state (mode cut-off, resonance-refined speeds) and the governing train of
//! sweep-based findings. Sources: EN 1991-2:2003 6.4.4 (Figure 6.10), 6.4.5.2 (Φ2, Φ3),
//! 6.4.5.3 (Table 6.2), 6.4.6.2, 6.4.6.3.1 (Table 6.6, eq. 6.13), 6.4.6.5(3), Annex C;
//! EN 1990:2002/A1:2005 A2.4.4.2.1(4)P. Every expected value is worked by hand in the comment
//! above its test; tolerances are to the 4 to 6 figures written there.
//!
//! The base deck: one simply supported span L = 20 m, m = 15 t/m, f1 = 5 Hz given, so
//! EI = m (2 L² f1 / π)² = 15e3 × (2 × 400 × 5 / π)² = 2.4317e10 N m²; the simply supported
//! frequencies are n² f1 = 5, 20, 45, 80 Hz. Unless a test says otherwise the load is one
//! 180 kN force crawling at 2 to 6 km/h (quasi-static: DAF -> 1, acceleration -> 0).

use crate::support::assert_close;
use guideway::analysis::{self, AnalysisNeeds, Metric, ModeCutoff};
use guideway::model::{InputError, parse_design};
use guideway::rules::{Status, evaluate, evaluate::analysis_needs, parse_rules};
use guideway::units::kmh_to_ms;

/// A design file: the base deck with `bridge_extra` lines added to `bridge:` and the given
/// spans, damping, f1, train(s) and sweep.
struct Deck<'a> {
    spans: &'a str,
    f1: &'a str,
    damping: &'a str,
    bridge_extra: &'a str,
    trains: &'a str,
    design: &'a str,
    sweep: &'a str,
}

impl Default for Deck<'_> {
    fn default() -> Self {
        Deck {
            spans: "[20 m]",
            f1: "5 Hz",
            damping: "1 %",
            bridge_extra: "  type: prestressed_concrete\n  track: ballasted\n",
            trains: "train:\n  forces: [{offset: 0 m, load: 180 kN}]",
            design: "5 km/h",
            sweep: "{from: 2 km/h, to: 6 km/h, step: 2 km/h}",
        }
    }
}

impl Deck<'_> {
    fn text(&self) -> String {
        format!(
            "bridge:\n  spans: {}\n  mass: 15 t/m\n  f1: {}\n  damping: {}\n{}{}\nspeeds:\n  design: {}\n  sweep: {}\n",
            self.spans,
            self.f1,
            self.damping,
            self.bridge_extra,
            self.trains,
            self.design,
            self.sweep
        )
    }
}

fn rules_with(check: &str) -> guideway::rules::RuleSet {
    let text = format!(
        "id: t\ntitle: t\nversion: 1\nsource: test\nchecks:\n  - code: T-1\n    title: t\n    clause: t\n{check}"
    );
    parse_rules("rules.yaml", &text).unwrap_or_else(|e| panic!("{e}"))
}

/// Runs one check the way `guideway check` does (needs from the rules, then the analysis).
fn run(deck: &Deck, check: &str) -> guideway::rules::Finding {
    let design = parse_design("design.yaml", &deck.text()).unwrap_or_else(|e| panic!("{e}"));
    let rules = rules_with(check);
    let needs = analysis_needs(&rules, &design).unwrap_or_else(|e| panic!("{e}"));
    let a = analysis::analyze_with(&design, &needs).unwrap();
    evaluate(&rules, &design, &a).findings.remove(0)
}

// --- max_code_damping --------------------------------------------------------------------

/// Table 6.6, prestressed concrete, L = 20 m (L >= 20 m): ζ = 1.0 %. 1.0 % used passes (equal
/// to the bound), 1.1 % fails with utilization 1.1.
#[test]
fn code_damping_prestressed_20m_is_1_percent() {
    let f = run(&Deck::default(), "    kind: max_code_damping\n");
    assert_eq!(f.status, Status::Pass, "{}", f.detail);
    assert_close(f.value, 1.0, 1e-12, 0.0);
    assert_close(f.limit, 1.0, 1e-12, 0.0);
    assert_eq!(f.unit, "%");
    let f = run(
        &Deck {
            damping: "1.1 %",
            ..Deck::default()
        },
        "    kind: max_code_damping\n",
    );
    assert_eq!(f.status, Status::Fail);
    assert_close(f.utilization, 1.1, 1e-9, 0.0);
}

/// L = 15 m prestressed concrete: ζ = 1.0 + 0.07 (20 − 15) = 1.35 %; eq. (6.13):
/// Δζ = (0.0187 × 15 − 0.00064 × 225) / (1 − 0.0441 × 15 − 0.0044 × 225 + 0.000255 × 3375)
///    = (0.2805 − 0.144) / (1 − 0.6615 − 0.99 + 0.860625) = 0.1365 / 0.209125 = 0.65272 %.
/// 2.0 % used: fails against 1.35 % alone, passes against ζ + Δζ = 2.00272 %.
#[test]
fn code_damping_with_interaction_adds_equation_6_13() {
    let deck = Deck {
        spans: "[15 m]",
        f1: "7 Hz",
        damping: "2 %",
        ..Deck::default()
    };
    let f = run(&deck, "    kind: max_code_damping\n");
    assert_eq!(f.status, Status::Fail);
    assert_close(f.limit, 1.35, 1e-9, 0.0);
    let f = run(
        &deck,
        "    kind: max_code_damping\n    with_interaction: true\n",
    );
    assert_eq!(f.status, Status::Pass, "{}", f.detail);
    assert_close(f.limit, 1.35 + 0.1365 / 0.209125, 1e-9, 0.0);
}

/// Two spans 12 m + 20 m, steel-composite: the longest span (20 m) gives 0.5 %, where the
/// 12 m span alone would give 0.5 + 0.125 × 8 = 1.5 %; the detail says the longest span.
#[test]
fn code_damping_uses_the_longest_span_and_says_so() {
    let deck = Deck {
        spans: "[12 m, 20 m]",
        damping: "0.5 %",
        bridge_extra: "  type: steel_composite\n",
        ..Deck::default()
    };
    let f = run(&deck, "    kind: max_code_damping\n");
    assert_eq!(f.status, Status::Pass);
    assert_close(f.limit, 0.5, 1e-12, 0.0);
    assert!(f.detail.contains("longest span"), "{}", f.detail);
    assert!(
        f.governing.case.as_deref().unwrap().contains("20 m"),
        "{:?}",
        f.governing
    );
}

/// Without `bridge.type` the rule set cannot be applied: an input error naming the field, at
/// the line of the `bridge:` section (line 1 of the file).
#[test]
fn code_damping_without_a_bridge_type_is_a_located_error() {
    let deck = Deck {
        bridge_extra: "",
        ..Deck::default()
    };
    let design = parse_design("design.yaml", &deck.text()).unwrap();
    let rules = rules_with("    kind: max_code_damping\n");
    match analysis_needs(&rules, &design) {
        Err(InputError::Invalid { file, errors }) => {
            assert_eq!(file, "design.yaml");
            assert_eq!(errors.len(), 1);
            assert_eq!(errors[0].path, "bridge.type");
            assert!(errors[0].line >= 1, "{:?}", errors[0]);
            assert!(errors[0].message.contains("T-1"), "{}", errors[0].message);
            assert!(
                errors[0]
                    .expected
                    .as_deref()
                    .unwrap()
                    .contains("prestressed_concrete")
            );
        }
        other => panic!("expected a located input error, got {other:?}"),
    }
}

// --- first_frequency_limits --------------------------------------------------------------

/// L = 20 m: lower 80 / 20 = 4 Hz; upper 94.76 × 20^-0.748 = 94.76 × e^(−0.748 × 2.995732)
/// = 94.76 × 0.106373 = 10.0799 Hz. f1 = 5 Hz is within: informative (INFO), and the lower
/// bound governs (4 / 5 = 0.8 against 5 / 10.08 = 0.50).
#[test]
fn figure_6_10_within_limits_passes() {
    let f = run(&Deck::default(), "    kind: first_frequency_limits\n");
    assert_eq!(f.status, Status::Info);
    assert!(f.informative);
    assert_close(f.limit, 4.0, 1e-12, 0.0);
    assert_close(f.utilization, 0.8, 1e-9, 0.0);
    assert_eq!(f.sense, "min");
    assert!(f.detail.contains("static method"), "{}", f.detail);
    // Issue 24 (item 8): the upper bound 10.0799 Hz is a maximum, so it prints rounded down,
    // 10.07 Hz, in every appearance (it printed 10.08 Hz in the detail and one working line).
    let texts: Vec<String> = std::iter::once(f.detail.clone())
        .chain(
            f.working
                .iter()
                .flat_map(|w| [w.formula.clone(), w.substituted.clone(), w.result.clone()]),
        )
        .collect();
    assert!(!texts.iter().any(|t| t.contains("10.08")), "{texts:?}");
    assert_eq!(
        texts.iter().filter(|t| t.contains("10.07 Hz")).count(),
        3,
        "{texts:?}"
    );
    let f = run(
        &Deck::default(),
        "    kind: first_frequency_limits\n    required: true\n",
    );
    assert_eq!(f.status, Status::Pass);
    assert!(!f.informative);
}

/// f1 = 3.5 Hz < 4 Hz: outside. Informative: status INFO, the detail says a dynamic
/// analysis is required; `required: true`: fails with utilization 4 / 3.5 = 1.142857.
/// f1 = 11 Hz > 10.0799 Hz with `required: true`: fails against the upper limit.
#[test]
fn figure_6_10_outside_limits_fails_only_when_required() {
    let low = Deck {
        f1: "3.5 Hz",
        ..Deck::default()
    };
    let f = run(&low, "    kind: first_frequency_limits\n");
    assert_eq!(
        f.status,
        Status::Info,
        "informative: neither a pass nor a fail"
    );
    assert!(
        f.detail.contains("dynamic analysis is required"),
        "{}",
        f.detail
    );
    let f = run(
        &low,
        "    kind: first_frequency_limits\n    required: true\n",
    );
    assert_eq!(f.status, Status::Fail);
    assert_close(f.utilization, 4.0 / 3.5, 1e-9, 0.0);
    let high = Deck {
        f1: "11 Hz",
        ..Deck::default()
    };
    let f = run(
        &high,
        "    kind: first_frequency_limits\n    required: true\n",
    );
    assert_eq!(f.status, Status::Fail);
    assert_eq!(f.sense, "max");
    assert_close(f.limit, 94.76 * 0.106373, 1e-5, 0.0);
}

/// L = 30 m: lower 23.58 × 30^-0.592 = 23.58 × e^(−0.592 × 3.401197) = 23.58 × 0.133519
/// = 3.1484 Hz. L = 3 m is outside 4 m ..= 100 m: not applicable, stated; informative reads
/// INFO, required fails.
#[test]
fn figure_6_10_long_span_branch_and_not_applicable_short_span() {
    let f = run(
        &Deck {
            spans: "[30 m]",
            f1: "3 Hz",
            ..Deck::default()
        },
        "    kind: first_frequency_limits\n    required: true\n",
    );
    assert_eq!(f.status, Status::Fail);
    assert_close(f.limit, 23.58 * 0.133519, 1e-5, 0.0);
    let short = Deck {
        spans: "[3 m]",
        f1: "40 Hz",
        ..Deck::default()
    };
    let f = run(&short, "    kind: first_frequency_limits\n");
    assert_eq!(f.status, Status::Info);
    assert!(f.detail.contains("not applicable"), "{}", f.detail);
    assert!(f.limit.is_nan());
    let f = run(
        &short,
        "    kind: first_frequency_limits\n    required: true\n",
    );
    assert_eq!(f.status, Status::Fail);
}

// --- max_deck_acceleration_by_track ------------------------------------------------------

/// At a crawl (2 to 6 km/h) the response is quasi-static and the deck acceleration is far
/// below 1 m/s²: passes against 3.5 m/s² (ballasted) and the limit is 5 m/s² for direct
/// fastening (A2.4.4.2.1(4)P). Without `bridge.track` it is a located error.
#[test]
fn deck_acceleration_limit_follows_the_track_form() {
    let f = run(
        &Deck::default(),
        "    kind: max_deck_acceleration_by_track\n",
    );
    assert_eq!(f.status, Status::Pass);
    assert_close(f.limit, 3.5, 1e-12, 0.0);
    assert!(f.value < 1.0, "{}", f.value);
    let f = run(
        &Deck {
            bridge_extra: "  track: direct_fastening\n",
            ..Deck::default()
        },
        "    kind: max_deck_acceleration_by_track\n",
    );
    assert_close(f.limit, 5.0, 1e-12, 0.0);
    let design = parse_design(
        "design.yaml",
        &Deck {
            bridge_extra: "",
            ..Deck::default()
        }
        .text(),
    )
    .unwrap();
    let rules = rules_with("    kind: max_deck_acceleration_by_track\n");
    let e = analysis_needs(&rules, &design).unwrap_err().to_string();
    assert!(e.contains("bridge.track"), "{e}");
}

/// HSLM-A3 (coach length D = 20 m) at v = f1 D = 5 Hz × 20 m = 100 m/s = 360 km/h is in first
/// resonance (j = 1) with the 20 m, 5 Hz deck: each of its 16 coaches adds in phase, with
/// only 2 π ζ = 6 % lost per cycle at ζ = 1 %. The static midspan deflection under one bogie
/// pair (4 × 180 kN near midspan) is P L³ / 48 EI = 720e3 × 8000 / (48 × 2.4317e10) = 4.9 mm;
/// some ten coaches' worth of build-up gives tens of mm, and the acceleration (2 π f1)² w
/// = 987 s⁻² × w is well above 3.5 m/s²: fails. (Order-of-magnitude estimate, so the test
/// asserts only the failure, the limit and a lower bound of 2 × 3.5 m/s².) The peak lies near
/// v = f1 D, not exactly at it: damping and the finite train (power cars, end coaches) move it
/// by a fraction of the resonance width (359.8 km/h with the end coaches of Figure 6.12), so
/// the governing speed is asserted within 0.2 % of 360 km/h.
#[test]
fn deck_acceleration_at_hslm_a3_resonance_fails() {
    let f = run(
        &Deck {
            trains: "train: hslm-a3",
            design: "300 km/h",
            sweep: "{from: 350 km/h, to: 360 km/h, step: 10 km/h}",
            ..Deck::default()
        },
        "    kind: max_deck_acceleration_by_track\n    speed_factor: 1.2\n",
    );
    assert_eq!(f.status, Status::Fail);
    assert_close(f.limit, 3.5, 1e-12, 0.0);
    assert!(f.value > 7.0, "{}", f.value);
    assert_close(f.governing.speed_kmh.unwrap(), 360.0, 2e-3, 0.0);
}

// --- dynamic_factor_envelope: the 6.4.6.5(3) comparison along the deck -----------------

/// The rule set of `check`, the design of `deck`, analysed as the checks ask: the findings and
/// the comparison the set made.
fn run_comparison(
    deck: &Deck,
    check: &str,
) -> (
    guideway::rules::Finding,
    guideway::rules::evaluate::Comparison,
) {
    let design = parse_design("design.yaml", &deck.text()).unwrap_or_else(|e| panic!("{e}"));
    let rules = rules_with(check);
    let needs = analysis_needs(&rules, &design).unwrap_or_else(|e| panic!("{e}"));
    assert!(needs.deck, "a load-effect check asks for the deck envelope");
    let a = analysis::analyze_with(&design, &needs).unwrap();
    let mut out = evaluate(&rules, &design, &a);
    (
        out.findings.remove(0),
        out.comparison.expect("the comparison"),
    )
}

/// At a crawl (2 to 6 km/h) a single 180 kN force on the 20 m span: the trains' side at
/// midspan is (1 + φ'dyn + φ''/2) × P L / 4 with φ'dyn -> 0 and φ'' = 0.0035506 at the design
/// speed 5 km/h (worked above), so 900 kN·m × 1.0018 (to 1 %: the crawl's dynamic part); the
/// static side is Φ3 × LM71 = 1.235601 × 6075.2 kN·m = 7506.5 kN·m (the LM71 midspan moment
/// by hand in `en1991_2_load_models`), which governs. L_Φ = L is Table 6.2 case 5.1. No
/// capacity: informative, the largest trains / static ratio is below 1.
#[test]
fn comparison_at_a_crawl_is_governed_by_lm71() {
    let (f, c) = run_comparison(
        &Deck::default(),
        "    kind: dynamic_factor_envelope\n    maintenance: standard\n",
    );
    assert!(f.informative, "{}", f.detail);
    assert_eq!(f.status, Status::Info);
    assert!(f.value < 1.0, "{}", f.value);
    assert_close(f.limit, 1.0, 0.0, 0.0);
    assert!(f.detail.contains("Table 6.2 case 5.1"), "{}", f.detail);
    assert!(f.detail.contains("Φ × α LM71 governs"), "{}", f.detail);
    let phi3 = 2.16 / (20f64.sqrt() - 0.2) + 0.73;
    assert_close(c.phi, phi3, 1e-12, 0.0);
    assert_close(c.phi_double_prime, 0.0035506, 1e-4, 0.0);
    assert_eq!(c.sections.len(), 21);
    let mid = c
        .sections
        .iter()
        .find(|r| (r.x_m - 10.0).abs() < 1e-9)
        .unwrap();
    assert_close(mid.design_moment_max_kn_m, phi3 * 6075.2, 1e-9, 0.0);
    assert_eq!(
        serde_json::to_value(mid.moment_governs_max).unwrap(),
        "LM71"
    );
    assert_close(
        mid.trains_moment_max_kn_m,
        180.0 * 20.0 / 4.0 * (1.0 + 0.0035506 / 2.0),
        0.01,
        0.0,
    );
    // End shear: Φ3 × (250 (4 - 9.6 / L) + 80 (L - 5.6)² / (2 L)) = Φ3 × 1294.72 kN.
    assert_close(c.sections[0].design_shear_max_kn, phi3 * 1294.72, 1e-9, 0.0);
}

/// Two continuous spans of 20 m: L_Φ = 1.2 × 20 = 24 m (Table 6.2 case 5.2, n = 2);
/// Φ3 = 2.16 / (√24 − 0.2) + 0.73 = 1.189674; SW/0 joins LM71 for the continuous beam. Over
/// the middle support the hogging design moment is Φ3 times the more adverse of the two
/// models there (each checked by hand in `en1991_2_load_models`).
#[test]
fn comparison_on_two_spans_uses_case_5_2_and_sw0() {
    let (f, c) = run_comparison(
        &Deck {
            spans: "[20 m, 20 m]",
            ..Deck::default()
        },
        "    kind: dynamic_factor_envelope\n    maintenance: standard\n",
    );
    assert!(f.detail.contains("L_Φ = 24 m"), "{}", f.detail);
    assert!(f.detail.contains("Table 6.2 case 5.2"), "{}", f.detail);
    assert_close(c.phi, 1.189674, 1e-6, 0.0);
    assert_eq!(
        serde_json::to_value(&c.models).unwrap(),
        serde_json::json!(["LM71", "SW/0"])
    );
    let beam = guideway::dynamics::Beam {
        spans: vec![
            guideway::dynamics::Span {
                length: 20.0,
                ei: 1.0,
                mass: 1.0,
            };
            2
        ],
    };
    let q = guideway::dynamics::Quantity::BendingMoment;
    let lm71 = guideway::codes::load_models::lm71_extremes(&beam, q, 20.0, 1.0).unwrap();
    let sw0 = guideway::codes::load_models::sw0_extremes(&beam, q, 20.0, 1.0).unwrap();
    let support = c
        .sections
        .iter()
        .find(|r| (r.x_m - 20.0).abs() < 1e-9)
        .unwrap();
    let worst = lm71.min.value.min(sw0.min.value) / 1e3;
    assert_close(support.design_moment_min_kn_m, c.phi * worst, 1e-9, 0.0);
    let governs = if sw0.min.value < lm71.min.value {
        "SW/0"
    } else {
        "LM71"
    };
    assert_eq!(
        serde_json::to_value(support.moment_governs_min).unwrap(),
        governs
    );
}

/// At the HSLM-A3 resonance of the 20 m, 5 Hz deck (360 km/h, see the acceleration test) the
/// dynamic moment is several times its static value, so the trains' side exceeds Φ3 × LM71
/// somewhere: the informative ratio is above 1 and the detail says the trains govern. With a
/// capacity the check gates: 1 kN·m fails, 1e6 kN·m passes.
#[test]
fn comparison_at_resonance_is_governed_by_the_trains() {
    let deck = Deck {
        trains: "train: hslm-a3",
        design: "300 km/h",
        sweep: "{from: 350 km/h, to: 360 km/h, step: 10 km/h}",
        ..Deck::default()
    };
    let (f, c) = run_comparison(
        &deck,
        "    kind: dynamic_factor_envelope\n    maintenance: standard\n    speed_factor: 1.2\n",
    );
    assert!(f.informative);
    // Issue 24 (item 4): over the reference, an informative check is still no pass and no fail.
    assert_eq!(f.status, Status::Info);
    assert!(f.value > 1.0, "{}", f.value);
    assert!(
        f.detail.contains("trains' dynamic effect governs"),
        "{}",
        f.detail
    );
    assert!(
        c.sections
            .iter()
            .any(|r| serde_json::to_value(r.moment_governs_max).unwrap() == "trains")
    );
    let (f, _) = run_comparison(
        &deck,
        "    kind: dynamic_factor_envelope\n    maintenance: standard\n    max_bending_moment: 1 kN m\n",
    );
    assert!(!f.informative);
    assert_eq!(f.status, Status::Fail);
    let (f, _) = run_comparison(
        &deck,
        "    kind: dynamic_factor_envelope\n    maintenance: standard\n    max_bending_moment: 1e6 kN m\n    max_shear: 1e6 kN\n",
    );
    assert_eq!(f.status, Status::Pass, "{}", f.detail);
}

/// `max_bending_moment` and `max_shear` gate on the design effect: at a crawl the largest
/// design moment is the midspan Φ3 × 6075.2 kN·m (within 1 % and not below it: a section beside
/// midspan cannot exceed it by more), the largest shear Φ3 × 1294.72 kN at the end support.
#[test]
fn capacities_gate_on_the_design_effect() {
    let phi3 = 2.16 / (20f64.sqrt() - 0.2) + 0.73;
    let (f, _) = run_comparison(
        &Deck::default(),
        "    kind: max_bending_moment\n    limit: 12 MN m\n    maintenance: standard\n",
    );
    assert_eq!(f.unit, "kN·m");
    assert_close(f.limit, 12000.0, 1e-12, 0.0);
    assert!(f.value >= phi3 * 6075.2 * (1.0 - 1e-9), "{}", f.value);
    assert_close(f.value, phi3 * 6075.2, 0.01, 0.0);
    assert_eq!(f.status, Status::Pass);
    let (f, _) = run_comparison(
        &Deck::default(),
        "    kind: max_shear\n    limit: 1 MN\n    maintenance: standard\n",
    );
    assert_eq!(f.unit, "kN");
    assert_close(f.value, phi3 * 1294.72, 1e-9, 0.0);
    assert_close(f.governing.x_m.unwrap(), 0.0, 0.0, 1e-9);
    assert_eq!(f.status, Status::Fail);
}

// --- lm71_deflection_ratio ----------------------------------------------------------------

/// EN 1990:2002/A1:2005 A2.4.4.2.3: deflection under Φ × α LM71 <= L/600. The base deck
/// (L = 20 m, EI = 2.4317e10 N m²): Φ3 = 1.235601 (above); the LM71 midspan deflection by
/// hand (see `en1991_2_load_models`) with EI = m (2 L² f1 / π)²; the largest over the span
/// is at or a hair beside midspan (within 0.1 %). Limit 20 m / 600 = 33.333 mm. α = 1.21
/// scales the value by 1.21.
#[test]
fn lm71_deflection_against_l_over_600() {
    let (l, m, f1) = (20.0_f64, 15e3, 5.0);
    let ei = m * (2.0 * l * l * f1 / std::f64::consts::PI).powi(2);
    let w = |xi: f64| {
        let xi = xi.min(l - xi);
        xi * (3.0 * l * l - 4.0 * xi * xi) / (48.0 * ei)
    };
    let area = |u: f64| (1.5 * l * l * u * u - u.powi(4)) / (48.0 * ei);
    let axles: f64 = [-2.4, -0.8, 0.8, 2.4].iter().map(|d| w(l / 2.0 + d)).sum();
    let excluded = 2.0 * (area(l / 2.0) - area(l / 2.0 - 3.2));
    let lm71 = 250e3 * axles + 80e3 * (5.0 * l.powi(4) / (384.0 * ei) - excluded);
    let phi3 = 2.16 / (l.sqrt() - 0.2) + 0.73;
    let want_mm = phi3 * lm71 * 1e3;
    let f = run(
        &Deck::default(),
        "    kind: lm71_deflection_ratio\n    limit: 600\n    maintenance: standard\n",
    );
    assert_eq!(f.status, Status::Pass, "{}", f.detail);
    assert_eq!(f.unit, "mm");
    assert_close(f.limit, 20.0 / 600.0 * 1e3, 1e-12, 0.0);
    assert!(f.value >= want_mm * (1.0 - 1e-9), "{} < {want_mm}", f.value);
    assert_close(f.value, want_mm, 1e-3, 0.0);
    assert_close(f.governing.x_m.unwrap(), 10.0, 0.0, 0.5);
    assert!(f.detail.contains("Table 6.2 case 5.1"), "{}", f.detail);
    let g = run(
        &Deck::default(),
        "    kind: lm71_deflection_ratio\n    limit: 600\n    maintenance: standard\n    alpha: 1.21\n",
    );
    assert_close(g.value, 1.21 * f.value, 1e-6, 0.0);
}

/// Issue 24 (item 5): on a continuous beam EN 1990 A2.4.4.2.3 loads LM71 and SW/0; each
/// model's largest deflection is printed and the larger one is named as governing (the check
/// said "under Φ × α LM71" where SW/0 governed). Two 20 m spans: the value is the larger of the
/// two working lines, and the governing point and the detail name that model.
#[test]
fn lm71_deflection_on_a_continuous_beam_names_the_governing_model() {
    let deck = Deck {
        spans: "[20 m, 20 m]",
        ..Deck::default()
    };
    let f = run(
        &deck,
        "    kind: lm71_deflection_ratio\n    limit: 600\n    maintenance: standard\n",
    );
    let line = |model: &str| {
        f.working
            .iter()
            .find(|w| w.quantity == format!("deflection under Φ × α {model}"))
            .unwrap_or_else(|| panic!("no line for {model}: {:?}", f.working))
    };
    let mm = |w: &guideway::rules::WorkingLine| -> f64 {
        w.result.trim_end_matches(" mm").parse().unwrap()
    };
    let (lm71, sw0) = (mm(line("LM71")), mm(line("SW/0")));
    let (governs, larger) = if sw0 > lm71 {
        ("SW/0", sw0)
    } else {
        ("LM71", lm71)
    };
    // The lines print four significant digits.
    assert_close(f.value, larger, 1e-3, 0.0);
    let point = f.governing.point.as_deref().unwrap();
    assert_eq!(point, format!("max deflection under Φ × α {governs}"));
    let g = f
        .working
        .iter()
        .find(|w| w.quantity == "governing load model")
        .expect("a governing-model line");
    assert!(g.result.starts_with(governs), "{g:?}");
    assert!(
        f.detail.contains(&format!("{governs} governs")),
        "{}",
        f.detail
    );
    // One span: LM71 alone, no comparison to make.
    let f = run(
        &Deck::default(),
        "    kind: lm71_deflection_ratio\n    limit: 600\n    maintenance: standard\n",
    );
    assert!(f.working.iter().all(|w| !w.quantity.contains("SW/0")));
    assert!(
        !f.working
            .iter()
            .any(|w| w.quantity == "governing load model")
    );
}

// --- several trains: the governing train is named ----------------------------------------

/// All ten HSLM-A trains at 350 and 360 km/h on the 20 m, 5 Hz deck. Only HSLM-A3 has a first
/// resonance speed f1 D inside that range (A2: 5 × 19 = 95 m/s = 342 km/h, A3: 100 m/s =
/// 360 km/h, A4: 105 m/s = 378 km/h), so A3 governs every sweep-based check, and each names
/// it; with one train no train is named (as before).
#[test]
fn every_sweep_based_finding_names_the_governing_train() {
    let deck = Deck {
        trains: "trains: hslm-a",
        design: "300 km/h",
        sweep: "{from: 350 km/h, to: 360 km/h, step: 10 km/h}",
        ..Deck::default()
    };
    let checks = [
        "    kind: max_deck_acceleration_by_track\n    speed_factor: 1.2\n",
        "    kind: max_acceleration\n    limit: 3.5\n    speed_factor: 1.2\n",
        "    kind: max_daf\n    limit: 1.2\n    speed_factor: 1.2\n",
        "    kind: max_dynamic_deflection_ratio\n    limit: 600\n    speed_factor: 1.2\n",
    ];
    let design = parse_design("design.yaml", &deck.text()).unwrap();
    assert_eq!(design.trains.len(), 10);
    let mut body = String::new();
    for (i, c) in checks.iter().enumerate() {
        body.push_str(&format!(
            "  - code: T-{i}\n    title: t\n    clause: t\n{c}"
        ));
    }
    let rules = parse_rules(
        "rules.yaml",
        &format!("id: t\ntitle: t\nversion: 1\nsource: test\nchecks:\n{body}"),
    )
    .unwrap();
    let needs = analysis_needs(&rules, &design).unwrap();
    let a = analysis::analyze_with(&design, &needs).unwrap();
    for f in evaluate(&rules, &design, &a).findings {
        assert_eq!(
            f.governing.train.as_deref(),
            Some("HSLM-A3"),
            "{}: {}",
            f.kind,
            f.detail
        );
    }
    // The envelope over trains at the midspan: at 360 km/h it is HSLM-A3's value, and at
    // every speed the envelope equals the largest of the per-train curves.
    let env = a.envelope_curve(0, Metric::Acceleration);
    assert_eq!(env.len(), a.speeds.len());
    let a3 = a.trains.iter().position(|t| t.name == "HSLM-A3").unwrap();
    let last = env.last().unwrap();
    assert_eq!(last.train, a3);
    assert_close(last.speed, 100.0, 1e-9, 0.0);
    for (i, e) in env.iter().enumerate() {
        let best = (0..a.trains.len())
            .map(|t| a.train_curve(t, 0, Metric::Acceleration)[i].1)
            .fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(e.value, best);
        assert_eq!(
            a.train_curve(e.train, 0, Metric::Acceleration)[i].1,
            e.value
        );
    }
    assert!(a.envelope_curve(5, Metric::Daf).is_empty());

    let one = run(
        &Deck {
            trains: "train: hslm-a3",
            design: "300 km/h",
            sweep: "{from: 350 km/h, to: 360 km/h, step: 10 km/h}",
            ..Deck::default()
        },
        "    kind: max_daf\n    limit: 1.2\n    speed_factor: 1.2\n",
    );
    assert_eq!(one.governing.train, None);
}

// --- analysis needs: resonance-refined speeds and the mode cut-off -----------------------

/// HSLM-A3 alone (D = 20 m) on the 5 Hz deck, sweep 300 to 360 km/h at 20 km/h, refinement
/// step 1 km/h, band 3 %, harmonics 1: resonance speeds f_n D / j in range are only
/// 5 × 20 = 100 m/s = 360 km/h (mode 2: 20 × 20 = 400 m/s, out of range). Added: 360 km/h and
/// 360 − k km/h for k = 1 ..= floor(0.03 × 360 / 1) = 10 (none above: the sweep ends there).
/// Speeds: 300, 320, 340, 350 ..= 360 km/h = 3 + 11 = 14 (the rule set starts the check's
/// range at 300 km/h, where the sweep does).
#[test]
fn speeds_are_refined_near_the_predicted_resonance_speed() {
    let design = parse_design(
        "design.yaml",
        &Deck {
            trains: "train: hslm-a3",
            design: "300 km/h",
            sweep: "{from: 300 km/h, to: 360 km/h, step: 20 km/h}",
            ..Deck::default()
        }
        .text(),
    )
    .unwrap();
    let rules = parse_rules(
        "rules.yaml",
        "id: t\ntitle: t\nversion: 1\nsource: test\nanalysis:\n  resonance_refinement: {step: 1 km/h, band: 3 %, harmonics: 1}\n  lowest_speed: {speed: 300 km/h, clause: t}\nchecks:\n  - code: T-1\n    title: t\n    clause: t\n    kind: max_daf\n    limit: 10\n    speed_factor: 1.2\n",
    )
    .unwrap();
    // The resonance refinement alone: peak refinement (on for every rule set) would add
    // speeds around the response peaks too; it has its own test (convergence_sweep_step).
    let needs = AnalysisNeeds {
        refine_peaks: false,
        ..analysis_needs(&rules, &design).unwrap()
    };
    let a = analysis::analyze_with(&design, &needs).unwrap();
    let kmh: Vec<f64> = a.speeds.iter().map(|v| v * 3.6).collect();
    let mut expected = vec![300.0, 320.0, 340.0];
    expected.extend((350..=360).map(f64::from));
    assert_eq!(kmh.len(), expected.len(), "{kmh:?}");
    for (got, want) in kmh.iter().zip(&expected) {
        assert_close(*got, *want, 1e-9, 0.0);
    }
    assert_eq!(a.resonance_speeds.len(), 1);
    assert_close(a.resonance_speeds[0].speed, kmh_to_ms(360.0), 1e-12, 0.0);
    assert_eq!(a.resonance_speeds[0].harmonic, 1);
    // Without the refinement: the sweep and the design speed only.
    let plain = analysis::analyze_with(
        &design,
        &AnalysisNeeds {
            extra_speeds: needs.extra_speeds.clone(),
            ..AnalysisNeeds::default()
        },
    )
    .unwrap();
    assert_eq!(plain.speeds.len(), 4);
    assert!(plain.resonance_speeds.is_empty());
}

/// A design asking for one mode (`modes: 1`): f1 = 5 Hz, 1.5 f1 = 7.5 Hz, f3 = 45 Hz, so
/// the cut-off of 6.4.6.5(3) is max(30, 7.5, 45) = 45 Hz and modes 5, 20 and 45 Hz are used
/// (f3 itself included). A fixed cut-off of 80 Hz adds mode 4 (16 × 5 = 80 Hz, on the bound);
/// with no cut-off the design's single mode stands.
#[test]
fn the_mode_cut_off_of_6_4_6_5_is_honoured() {
    let text = Deck::default()
        .text()
        .replace("  damping: 1 %\n", "  damping: 1 %\n  modes: 1\n");
    let design = parse_design("design.yaml", &text).unwrap_or_else(|e| panic!("{e}"));
    let plain = analysis::analyze_with(&design, &AnalysisNeeds::default()).unwrap();
    assert_eq!(plain.modes.frequencies_hz.len(), 1);
    assert!(plain.mode_cutoff.is_none());
    let en = analysis::analyze_with(
        &design,
        &AnalysisNeeds {
            mode_cutoff: Some(ModeCutoff::En1991_2),
            ..AnalysisNeeds::default()
        },
    )
    .unwrap();
    let f = &en.modes.frequencies_hz;
    assert_eq!(f.len(), 3, "{f:?}");
    for (got, want) in f.iter().zip([5.0, 20.0, 45.0]) {
        assert_close(*got, want, 1e-9, 0.0);
    }
    assert_close(
        en.mode_cutoff.as_ref().unwrap().required_hz,
        45.0,
        1e-9,
        0.0,
    );
    assert_eq!(en.trains[0].sweep.mode_count, 3);
    let fixed = analysis::analyze_with(
        &design,
        &AnalysisNeeds {
            mode_cutoff: Some(ModeCutoff::Frequency { hz: 80.0 }),
            ..AnalysisNeeds::default()
        },
    )
    .unwrap();
    assert_eq!(fixed.modes.frequencies_hz.len(), 4);
}

/// A continuous beam of five equal 8 m spans with f1 = 25 Hz: the first five modes cluster
/// between f1 and about 2.3 f1 (the band of one span between pinned-pinned and
/// clamped-clamped), so 1.5 f1 = 37.5 Hz and f3 compete and both lie above 30 Hz. Whatever the
/// largest is, every mode at or below max(30 Hz, 1.5 f1, f3) of a finer reference list must be
/// in the analysis, and none above it beyond the design's minimum of 3.
#[test]
fn the_mode_cut_off_is_honoured_on_a_continuous_beam() {
    let text = Deck {
        spans: "[8 m, 8 m, 8 m, 8 m, 8 m]",
        f1: "25 Hz",
        ..Deck::default()
    }
    .text();
    let design = parse_design("design.yaml", &text).unwrap();
    let all = guideway::dynamics::compute_modes(
        &design.bridge.beam,
        &guideway::dynamics::ModeSelection::Count(12),
    )
    .unwrap()
    .frequencies_hz;
    let need = 30f64.max(1.5 * all[0]).max(all[2]);
    assert!(need > 30.0);
    let a = analysis::analyze_with(
        &design,
        &AnalysisNeeds {
            mode_cutoff: Some(ModeCutoff::En1991_2),
            ..AnalysisNeeds::default()
        },
    )
    .unwrap();
    let expected = all.iter().filter(|f| **f <= need * (1.0 + 1e-9)).count();
    assert_eq!(a.modes.frequencies_hz.len(), expected.max(3), "{all:?}");
    // The reference list comes from a different (finer) mesh: the frequencies agree to the
    // mesh convergence, about 1e-5.
    for (got, want) in a.modes.frequencies_hz.iter().zip(&all) {
        assert_close(*got, *want, 1e-4, 0.0);
    }
}

/// The default needs change nothing: the same speeds and modes as the plain analysis.
#[test]
fn default_needs_reproduce_the_plain_analysis() {
    let design = parse_design("design.yaml", &Deck::default().text()).unwrap();
    let speeds = analysis::speeds_for(&design, &[]);
    let a = analysis::analyze(&design, &speeds).unwrap();
    let b = analysis::analyze_with(&design, &AnalysisNeeds::default()).unwrap();
    assert_eq!(a.speeds, b.speeds);
    assert_eq!(a.modes.frequencies_hz, b.modes.frequencies_hz);
    assert_eq!(
        a.trains[0].sweep.speeds[0].points[0].max_deflection,
        b.trains[0].sweep.speeds[0].points[0].max_deflection
    );
}

// --- the shipped rule set and rule-file errors -------------------------------------------

#[test]
fn the_shipped_rule_set_asks_for_the_code_cut_off_and_refinement() {
    let (file, text) = guideway::rules::builtin("en-1991-2").unwrap();
    let rs = parse_rules(file, text).unwrap();
    assert_eq!(rs.analysis.mode_cutoff, Some(ModeCutoff::En1991_2));
    let r = rs.analysis.resonance_refinement.unwrap();
    assert_close(r.step, kmh_to_ms(1.0), 1e-12, 0.0);
    assert_close(r.band, 0.03, 1e-12, 0.0);
    for c in &rs.checks {
        assert!(
            c.clause.contains("EN 1991-2:2003") || c.clause.contains("EN 1990:2002/A1:2005"),
            "{}: {}",
            c.code,
            c.clause
        );
        if let Some(f) = c.kind.speed_factor() {
            assert_close(f, 1.2, 1e-12, 0.0);
        }
    }
}

/// `mode_cutoff` takes `en-1991-2` or a frequency with its unit; anything else is an error
/// naming `analysis.mode_cutoff`.
#[test]
fn a_fixed_mode_cut_off_parses_with_its_unit() {
    let head = "id: t\ntitle: t\nversion: 1\nsource: test\nanalysis:\n  mode_cutoff: ";
    let tail =
        "\nchecks:\n  - code: T-1\n    title: t\n    clause: t\n    kind: max_daf\n    limit: 1\n";
    let rs = parse_rules("rules.yaml", &format!("{head}40 Hz{tail}")).unwrap();
    assert_eq!(
        rs.analysis.mode_cutoff,
        Some(ModeCutoff::Frequency { hz: 40.0 })
    );
    assert!(rs.analysis.resonance_refinement.is_none());
    let e = parse_rules("rules.yaml", &format!("{head}lots{tail}"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("analysis.mode_cutoff"), "{e}");
}

#[test]
fn bad_parameters_of_the_new_kinds_are_located_errors() {
    let bad = [
        ("    kind: dynamic_factor_envelope\n", "needs `maintenance`"),
        (
            "    kind: dynamic_factor_envelope\n    maintenance: sloppy\n",
            "unknown track maintenance",
        ),
        (
            "    kind: max_code_damping\n    required: true\n",
            "does not apply",
        ),
        (
            "    kind: first_frequency_limits\n    limit: 3\n",
            "does not apply",
        ),
    ];
    for (check, msg) in bad {
        let text = format!(
            "id: t\ntitle: t\nversion: 1\nsource: test\nchecks:\n  - code: T-1\n    title: t\n    clause: t\n{check}"
        );
        let e = parse_rules("rules.yaml", &text).unwrap_err().to_string();
        assert!(e.contains(msg) && e.contains("rules.yaml:"), "{e}");
    }
    let text = "id: t\ntitle: t\nversion: 1\nsource: test\nanalysis:\n  resonance_refinement: {step: 0 km/h, band: 80 %, harmonics: 0}\nchecks:\n  - code: T-1\n    title: t\n    clause: t\n    kind: max_daf\n    limit: 1\n";
    let e = parse_rules("rules.yaml", text).unwrap_err().to_string();
    for path in ["step", "band", "harmonics"] {
        assert!(
            e.contains(&format!("analysis.resonance_refinement.{path}")),
            "{e}"
        );
    }
}

// --- train_selection ---------------------------------------------------------------------
// EN 1991-2:2003 6.4.6.1.1 and Table 6.4: HSLM-A1 to A10 for continuous structures and for
// simply supported spans of 7 m or more (the single critical train of Annex E that note c of
// Table 6.4 would allow for simple spans is not implemented, so all ten), HSLM-B for simply
// supported spans under 7 m, real trains in addition. The value is the number of required
// trains not run, counted exactly; the limit is 0. The check reads no sweep, so the decks
// below are run at two speeds only.

const FAST: &str = "{from: 300 km/h, to: 310 km/h, step: 10 km/h}";

fn selection(deck: &Deck) -> guideway::rules::Finding {
    run(deck, "    kind: train_selection\n")
}

/// Two 20 m spans (continuous) run with HSLM-A4 alone: nine of the ten required trains are
/// missing, each named in the detail, HSLM-A4 not among them; the check fails.
#[test]
fn train_selection_one_hslm_a_train_on_a_continuous_beam_fails_naming_the_missing_nine() {
    let deck = Deck {
        spans: "[20 m, 20 m]",
        trains: "trains: hslm-a4",
        design: "300 km/h",
        sweep: FAST,
        ..Deck::default()
    };
    let f = selection(&deck);
    assert_eq!(f.status, Status::Fail, "{}", f.detail);
    assert_eq!(f.value, 9.0);
    assert_eq!(f.limit, 0.0);
    assert!(f.utilization > 1.0, "{}", f.utilization);
    assert!(f.detail.contains("continuous"), "{}", f.detail);
    assert!(
        f.detail.contains("9 of 10 required trains not run"),
        "{}",
        f.detail
    );
    let (missing, required) = f.detail.split_once("; required by").unwrap();
    for k in (1..=10).filter(|k| *k != 4) {
        assert!(
            missing.contains(&format!("HSLM-A{k},")) || missing.ends_with(&format!("HSLM-A{k}")),
            "HSLM-A{k}: {missing}"
        );
    }
    assert!(!missing.contains("HSLM-A4"), "{missing}");
    assert!(required.contains("Table 6.4"), "{required}");
}

/// The same continuous beam with all ten HSLM-A trains, given as the group or as
/// `trains: en-1991-2` (which resolves to exactly those ten): nothing missing, passes.
#[test]
fn train_selection_all_ten_hslm_a_trains_on_a_continuous_beam_pass() {
    for trains in ["trains: hslm-a", "trains: en-1991-2"] {
        let deck = Deck {
            spans: "[20 m, 20 m]",
            trains,
            design: "300 km/h",
            sweep: FAST,
            ..Deck::default()
        };
        let design = parse_design("design.yaml", &deck.text()).unwrap();
        let names: Vec<String> = design
            .trains
            .iter()
            .map(|t| t.load.name.to_lowercase())
            .collect();
        let expected: Vec<String> = (1..=10).map(|k| format!("hslm-a{k}")).collect();
        assert_eq!(names, expected, "{trains}");
        let f = selection(&deck);
        assert_eq!(f.status, Status::Pass, "{trains}: {}", f.detail);
        assert_eq!(f.value, 0.0);
        assert_eq!(f.utilization, 0.0);
        assert!(
            f.detail.contains("all 10 required trains were run"),
            "{}",
            f.detail
        );
    }
}

/// A simply supported 20 m span (>= 7 m) needs all ten as well; one train fails it.
#[test]
fn train_selection_simple_span_of_seven_metres_or_more_needs_all_ten() {
    let deck = Deck {
        trains: "trains: [hslm-a1, hslm-a2]",
        design: "300 km/h",
        sweep: FAST,
        ..Deck::default()
    };
    let f = selection(&deck);
    assert_eq!(f.status, Status::Fail);
    assert_eq!(f.value, 8.0);
    assert!(
        f.detail.contains("Annex E is not implemented"),
        "{}",
        f.detail
    );
}

/// A simply supported 5 m span (< 7 m) requires HSLM-B alone, whose N and d the designer reads
/// from Figure 6.14: a design run with all ten HSLM-A trains (none of which counts) fails the
/// check naming HSLM-B, with a hint saying how to give it; `trains: en-1991-2` without an
/// `hslm-b` entry is refused as an input error at `trains` whose hint says where N and d go;
/// with one, it runs HSLM-B alone (10 forces of 170 kN at 3.5 m) and passes.
#[test]
fn train_selection_simple_span_under_seven_metres_requires_hslm_b() {
    let deck = Deck {
        spans: "[5 m]",
        f1: "20 Hz",
        trains: "trains: hslm-a",
        design: "300 km/h",
        sweep: FAST,
        ..Deck::default()
    };
    let f = selection(&deck);
    assert_eq!(f.status, Status::Fail, "{}", f.detail);
    assert_eq!(f.value, 1.0);
    assert!(
        f.detail.contains("1 of 1 required trains not run: HSLM-B"),
        "{}",
        f.detail
    );
    assert!(
        f.detail
            .contains("add `{hslm-b: {n: N, d: D}}` to `trains`"),
        "{}",
        f.detail
    );

    let refused = Deck {
        trains: "trains: en-1991-2",
        ..deck
    };
    match parse_design("design.yaml", &refused.text()) {
        Err(InputError::Invalid { errors, .. }) => {
            assert_eq!(errors.len(), 1, "{errors:?}");
            assert_eq!(errors[0].path, "trains");
            assert!(
                errors[0].message.contains("HSLM-B"),
                "{}",
                errors[0].message
            );
            assert!(
                errors[0].message.contains("L = 5 m < 7 m"),
                "{}",
                errors[0].message
            );
            let hint = errors[0].expected.as_deref().unwrap();
            assert!(
                hint.contains("`trains: [en-1991-2, {hslm-b: {n: N, d: D}}]`")
                    && hint.contains("Figure 6.14")
                    && hint.contains("L = 5 m"),
                "{hint}"
            );
        }
        other => panic!("expected an input error at `trains`, got {other:?}"),
    }

    let given = Deck {
        trains: "trains: [en-1991-2, {hslm-b: {n: 10, d: 3.5 m}}]",
        ..deck
    };
    let design = parse_design("design.yaml", &given.text()).unwrap();
    assert_eq!(design.trains.len(), 1);
    let b = &design.trains[0].load;
    assert_eq!(b.name, "HSLM-B");
    assert_eq!(b.forces.len(), 10);
    assert!(b.forces.iter().all(|p| p.force == 170e3));
    assert!((b.length() - 31.5).abs() < 1e-12, "{}", b.length());
    let f = selection(&given);
    assert_eq!(f.status, Status::Pass, "{}", f.detail);
    assert_eq!(f.value, 0.0);
}

/// A real train the design runs joins the required set (real trains in addition): the detail
/// lists ICE-2 among the required trains, and the ten HSLM-A plus ICE 2 pass.
#[test]
fn train_selection_adds_the_real_trains_the_design_runs() {
    let deck = Deck {
        trains: "trains: [en-1991-2, ice-2]",
        design: "300 km/h",
        sweep: FAST,
        ..Deck::default()
    };
    let design = parse_design("design.yaml", &deck.text()).unwrap();
    assert_eq!(design.trains.len(), 11);
    let f = selection(&deck);
    assert_eq!(f.status, Status::Pass, "{}", f.detail);
    assert!(
        f.detail.contains("all 11 required trains were run"),
        "{}",
        f.detail
    );
    assert!(f.detail.contains("ICE-2"), "{}", f.detail);
}

/// A real train whose title is not its id ("ICE 3 / Velaro E (AVE S103)" for `ice-3`) is
/// required and matched by its id: the ten HSLM-A plus ICE 3 pass, and the detail names it
/// as ICE-3.
#[test]
fn train_selection_matches_a_real_train_by_its_id_whatever_its_title() {
    let deck = Deck {
        trains: "trains: [en-1991-2, ice-3]",
        design: "300 km/h",
        sweep: FAST,
        ..Deck::default()
    };
    let design = parse_design("design.yaml", &deck.text()).unwrap();
    assert_eq!(design.trains[10].load.name, "ICE 3 / Velaro E (AVE S103)");
    let f = selection(&deck);
    assert_eq!(f.status, Status::Pass, "{}", f.detail);
    assert!(
        f.detail.contains("all 11 required trains were run") && f.detail.contains("ICE-3"),
        "{}",
        f.detail
    );
}

/// The shipped `en-1991-2` rule set reports the train selection.
#[test]
fn the_shipped_rule_set_checks_the_train_selection() {
    let (file, text) = guideway::rules::builtin("en-1991-2").unwrap();
    let rs = parse_rules(file, text).unwrap();
    let c = rs
        .checks
        .iter()
        .find(|c| c.kind == guideway::rules::CheckKind::TrainSelection)
        .expect("a train_selection check");
    assert_eq!(c.code, "EN-TRAINS");
    assert!(c.clause.contains("Table 6.4"), "{}", c.clause);
}
