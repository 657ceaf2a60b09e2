//! Speed-sweep benchmark of the workload: two continuous 25 m spans, f1 = 6.77 Hz,
//! m = 18 t/m, 2 % damping, modes up to 30 Hz (3 modes) and a 20-mode variant; 10 cars of
//! 24.768 m and 690 kN with 8 forces per car; both midspans, or the deck envelope (21 points
//! per span; deflection, acceleration, bending moment and shear at each); 20 to 600 km/h in
//! 1 km/h steps (581 speeds). Run: `cargo bench --no-default-features --bench sweep`.

use guideway::dynamics::*;
use std::f64::consts::PI;

fn main() {
    divan::main();
}

struct Case {
    beam: Beam,
    modes: Modes,
    train: LoadTrain,
    points: Vec<f64>,
    speeds: Vec<f64>,
}

fn case(selection: ModeSelection) -> Case {
    let (l, m, f1) = (25.0, 18e3, 6.77);
    // f1 of two equal continuous spans equals the simply supported f1 of one span:
    // f1 = (pi / (2 l²)) sqrt(EI / m).
    let root = f1 * 2.0 * l * l / PI;
    let ei = root * root * m;
    let span = Span {
        length: l,
        ei,
        mass: m,
    };
    let beam = Beam {
        spans: vec![span, span],
    };
    let modes = compute_modes(&beam, &selection).expect("modes");
    Case {
        points: beam.midspans(),
        beam,
        modes,
        train: LoadTrain::cars("maglev", 10, 24.768, 690e3, 8),
        speeds: (20..=600).map(|k| k as f64 / 3.6).collect(),
    }
}

fn run(c: &Case) -> SweepResult {
    sweep(
        &c.beam,
        &c.modes,
        &Damping::Uniform(0.02),
        &c.train,
        &c.points,
        &c.speeds,
        &SolverOptions::default(),
    )
    .expect("sweep")
}

/// Modes up to 30 Hz (3 modes): the deflection-grade sweep.
#[divan::bench(sample_count = 20)]
fn sweep_modes_to_30_hz(bencher: divan::Bencher) {
    let c = case(ModeSelection::default());
    assert_eq!(c.modes.len(), 3);
    bencher.bench(|| run(divan::black_box(&c)));
}

/// Deflection, acceleration, bending moment and shear at 21 points per span (every span / 20,
/// supports included, the inner support once).
fn deck_outputs(c: &Case) -> Vec<Output> {
    let supports = c.beam.supports();
    let mut xs: Vec<f64> = supports
        .windows(2)
        .flat_map(|w| (0..=20).map(move |i| w[0] + (w[1] - w[0]) * i as f64 / 20.0))
        .collect();
    xs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    assert_eq!(xs.len(), 41);
    xs.iter()
        .flat_map(|&x| {
            [
                Output::deflection(x),
                Output::acceleration(x),
                Output::bending_moment(x),
                Output::shear(x),
            ]
        })
        .collect()
}

/// The deck envelope with modes up to 30 Hz: deflection, acceleration, bending moment and
/// shear at 21 points per span (every span / 20, supports included, the inner support once).
#[divan::bench(sample_count = 10)]
fn sweep_deck_envelope_modes_to_30_hz(bencher: divan::Bencher) {
    let c = case(ModeSelection::default());
    let outputs = deck_outputs(&c);
    bencher.bench(|| {
        sweep_outputs(
            &c.beam,
            &c.modes,
            &Damping::Uniform(0.02),
            &c.train,
            divan::black_box(&outputs),
            &c.speeds,
            &SolverOptions::default(),
        )
        .expect("sweep")
    });
}

/// The same deck outputs through `sweep_envelope` as the deck envelope runs them (the
/// envelope over speeds and every speed's extremes over the deck), with the bounds that skip
/// what cannot change the result, and without (every output at every speed): the same
/// numbers, `tests/validation/deck_bounds_exact.rs`.
#[divan::bench(args = [true, false], sample_count = 10)]
fn sweep_envelope_deck_modes_to_30_hz(bencher: divan::Bencher, bounds: bool) {
    let c = case(ModeSelection::default());
    let outputs = deck_outputs(&c);
    let envelope = EnvelopeOptions {
        bounds,
        ..EnvelopeOptions::all_per_speed()
    };
    bencher.bench(|| {
        sweep_envelope(
            &c.beam,
            &c.modes,
            &Damping::Uniform(0.02),
            &c.train,
            divan::black_box(&outputs),
            &c.speeds,
            &SolverOptions::default(),
            &envelope,
            &|| {},
        )
        .expect("sweep")
    });
}

/// 20 modes: the acceleration-grade sweep.
#[divan::bench(sample_count = 5)]
fn sweep_20_modes(bencher: divan::Bencher) {
    let c = case(ModeSelection::Count(20));
    bencher.bench(|| run(divan::black_box(&c)));
}

/// The exact quasi-static envelope alone (part of every sweep).
#[divan::bench(sample_count = 20)]
fn static_envelope(bencher: divan::Bencher) {
    let c = case(ModeSelection::default());
    bencher.bench(|| static_deflection_envelope(&c.beam, &c.train, divan::black_box(&c.points)));
}

/// One passage at 300 km/h with 20 modes (history recorded).
#[divan::bench(sample_count = 10)]
fn passage_20_modes_300_kmh(bencher: divan::Bencher) {
    let c = case(ModeSelection::Count(20));
    bencher.bench(|| {
        passage(
            &c.beam,
            &c.modes,
            &Damping::Uniform(0.02),
            &c.train,
            &c.points,
            divan::black_box(300.0 / 3.6),
            &SolverOptions::default(),
        )
    });
}
