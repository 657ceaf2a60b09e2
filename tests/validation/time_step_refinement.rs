//! The time-step rule against a four times finer step: what a sampled peak loses.
//!
//! Each mode is advanced exactly for a load linear within a step (Nigam and Jennings 1969),
//! and a step that holds a corner of the load (a force entering or leaving the beam) exactly
//! too, so a finer step changes a result only through the load's sampling and through where
//! the samples fall on the response: a smooth peak is the largest sampled value, and a
//! component of frequency f sampled every dt can read up to 1 - cos(pi f dt) of its amplitude
//! low (1.2 % at 20 samples per period); a peak at a corner is evaluated at the corner. The
//! rule (dt at most 1 / (20 f_max), f_max the highest included mode) is measured here against
//! dt / 4 on the benchmark bridge: two continuous 25 m spans, f1 = 6.77 Hz, m = 18 t/m, 2 %
//! damping; 10 cars of 24.768 m and 690 kN with 8 forces each; peak |acceleration| and
//! |deflection| at both mid-spans.
//!
//! Modes to 30 Hz (3 modes, 27.08 Hz the highest) over 20 to 600 km/h every 1 km/h: every
//! speed's peak acceleration within 0.5 % of the finer step (docs/method.md states 0.18 %; it
//! was 2.9 % at 173 km/h before the corners were exact: the instant the last forces leave the
//! beam), the sweep's largest within 0.05 % and every deflection within 0.06 %. Twenty modes
//! (711 Hz) over 400 to 600 km/h every 20 km/h (short passages, to keep the test short): every
//! speed's peak acceleration within 0.5 % of the finer step.

use crate::support::{beam, ei_for_f1};
use guideway::dynamics::*;

const L: f64 = 25.0;
const M: f64 = 18e3;

fn sweep_at(modes: &ModeSelection, speeds_kmh: &[f64], samples_per_period: f64) -> SweepResult {
    let b = beam(&[L, L], ei_for_f1(6.77, L, M), M);
    let modes = compute_modes(&b, modes).unwrap();
    let train = LoadTrain::cars("benchmark", 10, 24.768, 690e3, 8);
    let speeds: Vec<f64> = speeds_kmh.iter().map(|v| v / 3.6).collect();
    let options = SolverOptions {
        samples_per_period,
        ..SolverOptions::default()
    };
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
    let coarse = sweep_at(&ModeSelection::default(), &speeds, 20.0);
    let fine = sweep_at(&ModeSelection::default(), &speeds, 80.0);
    assert_eq!(coarse.mode_count, 3);
    let ((worst, at), largest, deflection) = compare(&coarse, &fine);
    println!(
        "3 modes: a speed's peak acceleration up to {:.3} % (at {at} km/h), the sweep's largest \
         {:.3} %, deflections up to {:.4} %",
        worst * 100.0,
        largest * 100.0,
        deflection * 100.0
    );
    // Within 0.5 %, and the figures docs/method.md states (0.18 %, 0.03 %, under 0.06 %,
    // measured 0.175 %, 0.033 %, 0.055 %) to their printed precision.
    assert!(worst <= 0.002, "peak acceleration {worst} at {at} km/h");
    assert!(largest <= 0.0005, "sweep's largest acceleration {largest}");
    assert!(deflection < 0.0006, "deflection {deflection}");
}

#[test]
fn twenty_modes_every_speeds_peak_acceleration_holds() {
    let speeds: Vec<f64> = (400..=600).step_by(20).map(f64::from).collect();
    let coarse = sweep_at(&ModeSelection::Count(20), &speeds, 20.0);
    let fine = sweep_at(&ModeSelection::Count(20), &speeds, 80.0);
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
