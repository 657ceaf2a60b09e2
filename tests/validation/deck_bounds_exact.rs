//! The envelope along the deck evaluated with its bounds (an output is evaluated at a speed
//! only where sum_n |c_n| max_t |x_n(t)| plus its static range could change the envelope or
//! that speed's extremes; `dynamics::bounds`) against the envelope of every output at every
//! speed: they must be the same, exactly (`DeckEnvelope`'s `PartialEq` on f64: every value,
//! speed, time, head position and train of every position's maximum and minimum, the crawl,
//! and every speed's extremes over the deck with their positions).
//!
//! Source: none but the definition; this is the proof that the pruning loses nothing. Cases:
//! every shipped example, at the speeds and modes its own analysis uses (the ten-train EN
//! example at every twelfth speed, to keep the suite short: the unpruned reference is the
//! slow side; a subset of speeds is a sweep like any other), and random designs: one to four spans of 5 to 60 m, f1 from 0.5 to 2.5 times
//! 80 / L (L the longest span), 10 to 25 t/m, 0.5 to 4 % damping, 1 to 8 modes, with or
//! without the static correction, under an HSLM-A train or a maglev train of 2 to 6 cars of
//! 4 to 8 forces, swept around the train's first resonance v = f1 d. Each case also runs as a
//! check reads the deck (per-speed accelerations only as peaks over ranges of speeds, one of
//! them starting above the sweep's first speed), where
//! the envelope and every range's peak must be the full ones, and continued: the envelope over
//! half the speeds carried on over the other half, as the refinement in speed does it
//! (`deck_envelope_beyond`, which evaluates only what can beat the first half's envelope),
//! must give the full envelope and peaks too. Three random designs
//! run in `cargo test`; `cargo test --test validation deck_bounds -- --ignored` runs twenty
//! more. Tolerance: none (bit-for-bit).

use guideway::analysis::deck::{deck_envelope, deck_envelope_beyond};
use guideway::analysis::{self, DeckEnvelope};
use guideway::dynamics::{EnvelopeOptions, Quantity, SpeedRange};
use guideway::model::Design;
use guideway::pipeline::{self, PathPolicy, RulesSource};
use guideway::rules::evaluate::analysis_needs;
use std::path::PathBuf;

const EVERY: [Quantity; 6] = [
    Quantity::Deflection,
    Quantity::Acceleration,
    Quantity::BendingMoment,
    Quantity::Shear,
    Quantity::Rotation,
    Quantity::Reaction,
];

/// The deck envelope of `design` over `speeds` with the design's analysis modes, with and
/// without the bounds, every quantity kept per speed.
fn both(design: &Design, modes: &guideway::dynamics::Modes, speeds: &[f64]) -> [DeckEnvelope; 2] {
    [true, false].map(|bounds| {
        let options = EnvelopeOptions {
            per_speed: EVERY.to_vec(),
            per_speed_ranges: None,
            bounds,
        };
        deck_envelope(design, modes, speeds, &options, &()).expect("deck envelope")
    })
}

/// As a check reads the deck (`rules::evaluate`): the per-speed accelerations only as the peak
/// over each of a few ranges of speeds; here four, from the first speed to a third, two thirds
/// and the end of the sweep, and from a third to two thirds (a range with a lower end above
/// the sweep's start, as a check's lowest speed makes). The bounded envelope in that mode keeps
/// only the entries that could give such a peak: its envelope along the deck must be the full
/// one, and so must every range's peak (value, position, speed, time, head and train).
fn assert_same_as_a_check_reads_it(
    name: &str,
    design: &Design,
    modes: &guideway::dynamics::Modes,
    speeds: &[f64],
    full: &DeckEnvelope,
) {
    let (lo, hi) = (speeds[0], speeds[speeds.len() - 1]);
    let at = |f: f64| lo + f * (hi - lo);
    let ranges: Vec<SpeedRange> = [
        (0.0, 1.0 / 3.0),
        (0.0, 2.0 / 3.0),
        (0.0, 1.0),
        (1.0 / 3.0, 2.0 / 3.0),
    ]
    .iter()
    .map(|&(a, b)| SpeedRange {
        from: at(a),
        to: at(b),
    })
    .collect();
    let options = EnvelopeOptions {
        per_speed: vec![Quantity::Acceleration],
        per_speed_ranges: Some(ranges.clone()),
        bounds: true,
    };
    let checked = deck_envelope(design, modes, speeds, &options, &()).expect("deck envelope");
    assert!(
        checked.series == full.series,
        "{name}: series in the check's mode"
    );
    for range in ranges {
        let idx: Vec<usize> = (0..speeds.len())
            .filter(|&i| range.contains(speeds[i]))
            .collect();
        assert_eq!(
            checked.peak_over(Quantity::Acceleration, &idx),
            full.peak_over(Quantity::Acceleration, &idx),
            "{name}: the peak acceleration from {} to {} km/h",
            range.from * 3.6,
            range.to * 3.6
        );
    }
}

/// The envelope over some speeds continued over the others, as the refinement in speed runs
/// it (`deck_envelope_beyond`: what cannot beat the earlier envelope is not evaluated), merged
/// with the earlier one, against the envelope over all the speeds at once: the same series,
/// the same entry at every speed with every quantity kept per speed, and the same peak over
/// every range of speeds as a check reads the deck (where speeds that cannot give a peak keep
/// no entry). The speeds are split every other one and, with `halves`, once more as a low
/// half and a high half.
fn assert_same_beyond(
    name: &str,
    design: &Design,
    modes: &guideway::dynamics::Modes,
    speeds: &[f64],
    full: &DeckEnvelope,
    halves: bool,
) {
    let (lo, hi) = (speeds[0], speeds[speeds.len() - 1]);
    let at = |f: f64| lo + f * (hi - lo);
    let ranges: Vec<SpeedRange> = [(0.0, 0.5), (0.0, 1.0), (0.25, 0.75)]
        .iter()
        .map(|&(a, b)| SpeedRange {
            from: at(a),
            to: at(b),
        })
        .collect();
    let every = EnvelopeOptions {
        per_speed: EVERY.to_vec(),
        per_speed_ranges: None,
        bounds: true,
    };
    let checked = EnvelopeOptions {
        per_speed: vec![Quantity::Acceleration],
        per_speed_ranges: Some(ranges.clone()),
        bounds: true,
    };
    let half = speeds.len() / 2;
    let splits: [(Vec<f64>, Vec<f64>); 2] = [
        (
            speeds.iter().step_by(2).copied().collect(),
            speeds.iter().skip(1).step_by(2).copied().collect(),
        ),
        (speeds[..half].to_vec(), speeds[half..].to_vec()),
    ];
    for (first, rest) in splits.iter().take(if halves { 2 } else { 1 }) {
        if rest.is_empty() {
            continue;
        }
        for options in [&every, &checked] {
            let earlier = deck_envelope(design, modes, first, options, &()).expect("earlier");
            let beyond = deck_envelope_beyond(design, modes, rest, options, Some(&earlier), &())
                .expect("beyond");
            let merged = earlier.merge(beyond);
            assert!(merged.series == full.series, "{name}: series continued");
            if options.per_speed_ranges.is_none() {
                assert_eq!(merged.per_speed.len(), full.per_speed.len(), "{name}");
                for (m, f) in merged.per_speed.iter().zip(&full.per_speed) {
                    assert_eq!(m, f, "{name}: continued, at {} km/h", f.speed * 3.6);
                }
            }
            for range in &ranges {
                let idx: Vec<usize> = (0..speeds.len())
                    .filter(|&i| range.contains(speeds[i]))
                    .collect();
                let peak = |d: &DeckEnvelope| {
                    let mine: Vec<usize> = (0..d.per_speed.len())
                        .filter(|&i| range.contains(d.per_speed[i].speed))
                        .collect();
                    d.peak_over(Quantity::Acceleration, &mine)
                        .map(|p| (p.value, p.x, p.speed, p.time, p.head, p.train))
                };
                assert_eq!(
                    peak(&merged),
                    full.peak_over(Quantity::Acceleration, &idx)
                        .map(|p| (p.value, p.x, p.speed, p.time, p.head, p.train)),
                    "{name}: continued, the peak acceleration from {} to {} km/h",
                    range.from * 3.6,
                    range.to * 3.6
                );
            }
        }
    }
}

fn assert_same(name: &str, [bounded, full]: &[DeckEnvelope; 2]) {
    assert_eq!(bounded.positions, full.positions, "{name}");
    for (b, f) in bounded.series.iter().zip(&full.series) {
        for (p, q) in b.points.iter().zip(&f.points) {
            assert_eq!(p, q, "{name}: {:?} at x = {} m", b.quantity, p.x);
        }
    }
    for (b, f) in bounded.per_speed.iter().zip(&full.per_speed) {
        assert_eq!(b, f, "{name}: at {} km/h", b.speed * 3.6);
    }
    assert!(bounded == full, "{name}");
}

fn examples() -> Vec<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut v: Vec<PathBuf> = std::fs::read_dir(root)
        .expect("examples")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    v.sort();
    v
}

#[test]
fn the_bounded_deck_envelope_is_the_full_one_on_every_example() {
    for path in examples() {
        let loaded = pipeline::load(&path, RulesSource::Design, PathPolicy::DesignFolder)
            .expect("example loads");
        let design = &loaded.design.design;
        let mut needs = match &loaded.rules {
            Some(r) => analysis_needs(&r.rules, design).expect("needs"),
            None => analysis::AnalysisNeeds::default(),
        };
        needs.deck = false;
        let a = analysis::analyze_with(design, &needs).expect("analysis");
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        // The ten-train EN example at every twelfth speed of its analysis.
        let heavy = design.trains.len() > 4;
        let speeds: Vec<f64> = a
            .speeds
            .iter()
            .enumerate()
            .filter(|(i, _)| !heavy || i % 12 == 0)
            .map(|(_, &v)| v)
            .collect();
        let pair = both(design, &a.modes, &speeds);
        assert_same(&name, &pair);
        assert_same_as_a_check_reads_it(&name, design, &a.modes, &speeds, &pair[1]);
        assert_same_beyond(&name, design, &a.modes, &speeds, &pair[1], false);
    }
}

/// splitmix64: a small deterministic generator, so every run draws the same designs.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn within(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn count(&mut self, lo: usize, hi: usize) -> usize {
        (lo + (self.next() * (hi - lo + 1) as f64) as usize).min(hi)
    }
}

/// A random design (module notes) as a design file's text, and whether the static correction
/// is applied.
fn random_design(seed: u64) -> (String, bool) {
    let mut d = Draw(seed);
    let n = d.count(1, 4);
    let spans: Vec<f64> = (0..n)
        .map(|_| (d.within(5.0, 60.0) * 2.0).round() / 2.0)
        .collect();
    let longest = spans.iter().copied().fold(0.0, f64::max);
    let f1 = d.within(0.5, 2.5) * 80.0 / longest;
    let mass = d.within(10.0, 25.0);
    let damping = d.within(0.5, 4.0);
    let modes = d.count(1, 8);
    let corrected = d.next() < 0.8;
    let (train, spacing) = if d.next() < 0.6 {
        let k = d.count(1, 10);
        (format!("trains: [hslm-a{k}]"), 17.0 + k as f64)
    } else {
        let cars = d.count(2, 6);
        let forces = d.count(4, 8);
        (
            format!(
                "train:\n  name: maglev\n  cars: {cars}\n  car_length: 24.768 m\n  \
                 car_load: 690 kN\n  forces_per_car: {forces}"
            ),
            24.768,
        )
    };
    // Around the first resonance v = f1 d, within 20 to 600 km/h.
    let resonance = f1 * spacing * 3.6;
    let from = (0.4 * resonance).clamp(20.0, 560.0).round();
    let to = (1.3 * resonance).clamp(from + 12.0, 600.0).round();
    let step = ((to - from) / 11.0).max(1.0).round();
    let spans = spans
        .iter()
        .map(|s| format!("{s} m"))
        .collect::<Vec<_>>()
        .join(", ");
    let text = format!(
        "project: {{name: random {seed}}}\n\
         bridge:\n  spans: [{spans}]\n  mass: {mass:.3} t/m\n  f1: {f1:.4} Hz\n  \
         damping: {damping:.3} %\n  modes: {{count: {modes}}}\n\
         {train}\n\
         speeds:\n  design: {to} km/h\n  sweep: {{from: {from} km/h, to: {to} km/h, step: {step} km/h}}\n"
    );
    (text, corrected)
}

fn random_case(seed: u64) {
    let (text, corrected) = random_design(seed);
    let mut design = guideway::model::parse_design("random.yaml", &text)
        .unwrap_or_else(|e| panic!("{e}\n{text}"));
    design.solver.static_correction = corrected;
    let a = analysis::analyze_with(&design, &analysis::AnalysisNeeds::default())
        .unwrap_or_else(|e| panic!("{e}\n{text}"));
    let pair = both(&design, &a.modes, &a.speeds);
    assert_same(&text, &pair);
    assert_same_as_a_check_reads_it(&text, &design, &a.modes, &a.speeds, &pair[1]);
    assert_same_beyond(&text, &design, &a.modes, &a.speeds, &pair[1], true);
}

#[test]
fn the_bounded_deck_envelope_is_the_full_one_on_random_designs() {
    for seed in 1..=3 {
        random_case(seed);
    }
}

#[test]
#[ignore = "twenty random designs, about a minute in a debug build: run before a closing note"]
fn the_bounded_deck_envelope_is_the_full_one_on_twenty_more_random_designs() {
    for seed in 100..120 {
        random_case(seed);
    }
}
