//! The time-step rule against a four times finer step: what a sampled peak loses.
//!
//! Each mode is advanced exactly for a load linear within a step (Nigam and Jennings 1969),
//! and a step that holds a corner of the load (a force entering or leaving the beam) exactly
//! too, so a finer step changes a result only through the load's sampling and through where
//! the samples fall on the response: a smooth peak is the largest sampled value, and a
//! component of frequency f sampled every dt can read up to 1 - cos(pi f dt) of its amplitude
//! low (1.2 % at 20 samples per period, 3.4 % at 12); a peak at a corner is evaluated at the
//! corner. The rule (dt at most 1 / (12 f_max), f_max the highest included mode, and at most
//! 1 / (20 f_b), f_b the highest mode at or below max(30 Hz, 1.5 f1, f3)) is measured here
//! against dt / 4 at every speed (its three counts four times the rule's, see [`finer`]) on
//! the benchmark bridge: two continuous 25 m spans, f1 = 6.77 Hz, m = 18 t/m, 2 % damping; 10 cars of 24.768 m and 690 kN with 8 forces each; peak |acceleration| and
//! |deflection| at both mid-spans.
//!
//! Modes to 30 Hz (3 modes, 27.08 Hz the highest) over 20 to 600 km/h every 1 km/h: every
//! speed's peak acceleration within 0.5 % of the finer step (docs/method.md states 0.18 %; it
//! was 2.9 % at 173 km/h before the corners were exact: the instant the last forces leave the
//! beam), the sweep's largest within 0.05 % and every deflection within 0.06 %. Three modes lie
//! within the band, so 20 samples per period of the highest govern. Twenty modes (711 Hz, 12
//! samples per period of it govern) over 400 to 600 km/h every 20 km/h (short passages, to
//! keep the test short): every speed's peak acceleration within 0.5 % of the finer step
//! (measured 0.18 %; 0.23 % over 20 to 600 km/h every 1 km/h, too long for a test).
//!
//! Moments and shears have corners of their own: as a force passes a section its static
//! shear jumps and its static moment kinks, and a sampled peak there reads up to one step's
//! travel of the influence line low (6.7 % for a shear, 0.7 % for a moment, at 545 and 540
//! km/h against a step 3.6 times finer there, before the engine evaluated each row at those
//! instants too, both sides of a jump).
//! Modes to 30 Hz over 20 to 600 km/h every 2 km/h, moment and shear every 2.5 m along both
//! spans (supports included): every speed's signed maximum and minimum at every section within
//! 0.5 % of the finer step's (measured 0.27 %), sections whose value is under 5 % of the
//! quantity's largest at that speed left out (the moment at an end support is zero). Twenty
//! modes over 400 to 600 km/h every 20 km/h: within 0.5 % (measured 0.013 %). With 12 samples
//! per period of three modes (no band) the shear read 0.7 % low: the band's rule is why.

use crate::support::{beam, ei_for_f1};
use guideway::dynamics::*;

const L: f64 = 25.0;
const M: f64 = 18e3;

/// The time-step rule's options with its three counts (samples per period of the highest mode
/// and of the band's, steps per passage) `fineness` times the default: a step `fineness` times
/// finer at every speed, whichever part of the rule governs there.
fn finer(fineness: f64) -> SolverOptions {
    let rule = SolverOptions::default();
    SolverOptions {
        samples_per_period: fineness * rule.samples_per_period,
        band_samples_per_period: fineness * rule.band_samples_per_period,
        min_steps_per_passage: (fineness * rule.min_steps_per_passage as f64).round() as usize,
        ..rule
    }
}

fn sweep_at(modes: &ModeSelection, speeds_kmh: &[f64], fineness: f64) -> SweepResult {
    let b = beam(&[L, L], ei_for_f1(6.77, L, M), M);
    let modes = compute_modes(&b, modes).unwrap();
    let train = LoadTrain::cars("benchmark", 10, 24.768, 690e3, 8);
    let speeds: Vec<f64> = speeds_kmh.iter().map(|v| v / 3.6).collect();
    let options = finer(fineness);
    sweep(
        &b,
        &modes,
        &Damping::Uniform(0.02),
        &train,
        &b.midspans(),
        &speeds,
        &options,
    )
    .unwrap()
}

/// (worst relative difference of a speed's peak acceleration at a point, its speed km/h;
/// the sweep's largest acceleration's relative difference; worst deflection difference).
fn compare(coarse: &SweepResult, fine: &SweepResult) -> ((f64, f64), f64, f64) {
    let (mut worst, mut worst_deflection) = ((0.0_f64, 0.0), 0.0_f64);
    for (a, b) in coarse.speeds.iter().zip(&fine.speeds) {
        for (p, q) in a.points.iter().zip(&b.points) {
            let rel = (p.max_acceleration - q.max_acceleration).abs() / q.max_acceleration;
            if rel > worst.0 {
                worst = (rel, b.speed * 3.6);
            }
            let w = (p.max_deflection - q.max_deflection).abs() / q.max_deflection;
            worst_deflection = worst_deflection.max(w);
        }
    }
    let largest = |r: &SweepResult| {
        r.speeds
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.max_acceleration))
            .fold(0.0, f64::max)
    };
    let sweep_largest = (largest(coarse) - largest(fine)).abs() / largest(fine);
    (worst, sweep_largest, worst_deflection)
}

#[test]
fn three_modes_every_speeds_peak_acceleration_holds() {
    let speeds: Vec<f64> = (20..=600).map(f64::from).collect();
    let coarse = sweep_at(&ModeSelection::default(), &speeds, 1.0);
    let fine = sweep_at(&ModeSelection::default(), &speeds, 4.0);
    assert_eq!(coarse.mode_count, 3);
    let ((worst, at), largest, deflection) = compare(&coarse, &fine);
    println!(
        "3 modes: a speed's peak acceleration up to {:.3} % (at {at} km/h), the sweep's largest \
         {:.3} %, deflections up to {:.4} %",
        worst * 100.0,
        largest * 100.0,
        deflection * 100.0
    );
    // Within 0.5 %, and the figures docs/method.md states (0.18 %, 0.04 %, under 0.06 %,
    // measured 0.175 %, 0.036 %, 0.055 %) to their printed precision.
    assert!(worst <= 0.002, "peak acceleration {worst} at {at} km/h");
    assert!(largest <= 0.0005, "sweep's largest acceleration {largest}");
    assert!(deflection < 0.0006, "deflection {deflection}");
}

#[test]
fn twenty_modes_every_speeds_peak_acceleration_holds() {
    let speeds: Vec<f64> = (400..=600).step_by(20).map(f64::from).collect();
    let coarse = sweep_at(&ModeSelection::Count(20), &speeds, 1.0);
    let fine = sweep_at(&ModeSelection::Count(20), &speeds, 4.0);
    let ((worst, at), largest, deflection) = compare(&coarse, &fine);
    println!(
        "20 modes: a speed's peak acceleration up to {:.3} % (at {at} km/h), the sweep's \
         largest {:.3} %, deflections up to {:.4} %",
        worst * 100.0,
        largest * 100.0,
        deflection * 100.0
    );
    assert!(worst <= 0.005, "peak acceleration {worst} at {at} km/h");
    assert!(deflection <= 0.005, "deflection {deflection}");
}

/// (worst relative difference of a signed extreme of a moment or shear row, its speed km/h,
/// its section m, the quantity) between a coarse and a finer sweep over `outputs`.
fn worst_effect(
    coarse: &SweepResult,
    fine: &SweepResult,
    outputs: &[Output],
) -> (f64, f64, f64, Quantity) {
    let mut worst = (0.0, 0.0, 0.0, Quantity::Shear);
    for (a, b) in coarse.speeds.iter().zip(&fine.speeds) {
        for quantity in [Quantity::BendingMoment, Quantity::Shear] {
            let rows: Vec<usize> = (0..outputs.len())
                .filter(|&k| outputs[k].quantity == quantity)
                .collect();
            let largest = rows
                .iter()
                .map(|&k| b.extremes[k].peak_abs())
                .fold(0.0, f64::max);
            for &k in &rows {
                let (p, q) = (&a.extremes[k], &b.extremes[k]);
                for (x, y) in [(p.max.value, q.max.value), (p.min.value, q.min.value)] {
                    let rel = (x - y).abs() / y.abs();
                    if y.abs() >= 0.05 * largest && rel > worst.0 {
                        worst = (rel, b.speed * 3.6, outputs[k].x, quantity);
                    }
                }
            }
        }
    }
    worst
}

/// Moments and shears every 2.5 m along both spans, supports included, at `speeds_kmh`: the
/// rule against a four times finer step (see [`worst_effect`]), every speed's signed extremes
/// within 0.5 %.
fn effects_hold(modes: &ModeSelection, speeds_kmh: &[f64]) {
    let b = beam(&[L, L], ei_for_f1(6.77, L, M), M);
    let modes = compute_modes(&b, modes).unwrap();
    let train = LoadTrain::cars("benchmark", 10, 24.768, 690e3, 8);
    let outputs: Vec<Output> = (0..=20)
        .flat_map(|i| {
            let x = 2.5 * f64::from(i);
            [Output::bending_moment(x), Output::shear(x)]
        })
        .collect();
    let speeds: Vec<f64> = speeds_kmh.iter().map(|v| v / 3.6).collect();
    let run = |fineness: f64| {
        let damping = Damping::Uniform(0.02);
        let options = finer(fineness);
        sweep_outputs(&b, &modes, &damping, &train, &outputs, &speeds, &options).unwrap()
    };
    let (worst, at, x, quantity) = worst_effect(&run(1.0), &run(4.0), &outputs);
    println!(
        "{} modes: a speed's moment or shear extreme up to {:.3} % ({quantity:?} at x = {x} m, \
         {at} km/h)",
        modes.len(),
        worst * 100.0
    );
    assert!(
        worst <= 0.005,
        "{quantity:?} at x = {x} m, {at} km/h: {worst}"
    );
}

#[test]
fn three_modes_every_speeds_moments_and_shears_hold() {
    let speeds: Vec<f64> = (20..=600).step_by(2).map(f64::from).collect();
    effects_hold(&ModeSelection::default(), &speeds);
}

#[test]
fn twenty_modes_every_speeds_moments_and_shears_hold() {
    let speeds: Vec<f64> = (400..=600).step_by(20).map(f64::from).collect();
    effects_hold(&ModeSelection::Count(20), &speeds);
}
