//! Accelerations against exact load sampling.
//!
//! The engine tabulates the modal loads P_n(s) = sum_i F_i phi_n(s - o_i) against head
//! position s once per train and reads them by linear interpolation at every step; the modal
//! acceleration is formed from that load (q'' = p - 2 zeta omega q' - omega² q), so an
//! interpolation error reaches the acceleration directly. The largest such error came from the
//! kinks of P_n where a force enters or leaves the beam (phi_n is zero at an end, its slope is
//! not), smeared over a table row; the engine now adds those kinks exactly. Reference: the
//! same piecewise-exact recurrence (Nigam and Jennings 1969; Chopra 2012, section 5.2) with
//! the same modes and time step, but each modal load evaluated exactly at the force positions
//! at every step, and every step that holds a corner (a force entering or leaving) split there
//! into two pieces with their own coefficients, the acceleration taken at the corner too: a
//! direct implementation written out here (no table, none of the engine's ramp responses or
//! interpolation at the corners).
//!
//! Case: the benchmark bridge, two continuous 25 m spans, f1 = 6.77 Hz, m = 18 t/m, 2 %
//! damping, modes up to 30 Hz (3 modes); 10 cars of 24.768 m and 690 kN with 8 forces each;
//! accelerations at both mid-spans. Speeds: 20 to 60 km/h and the bands 130 to 160 and 280 to
//! 300 km/h (mode-3 resonances), where a table spaced 0.0625 m regardless of the speed, with
//! the kinks interpolated, biased the peaks low by up to 4 %, plus a few others. With the kinks
//! added exactly, the table (0.0625 m here, at every speed) gives them within 0.04 % (measured
//! 0.036 %, at 53 km/h). Tolerance 0.5 % on the peak |acceleration| of every point at every
//! speed: what a design check may lose to the tabulation.

use crate::support::{beam, ei_for_f1};
use guideway::dynamics::integrate::StepCoefficients;
use guideway::dynamics::*;

const L: f64 = 25.0;
const M: f64 = 18e3;
const ZETA: f64 = 0.02;

/// Peak |acceleration| at each of `points` with every modal load evaluated at the force
/// positions at every step.
fn exact_sampling_peaks(
    modes: &Modes,
    train: &LoadTrain,
    points: &[f64],
    speed: f64,
    dt: f64,
    steps: usize,
) -> Vec<f64> {
    let count = modes.len();
    let len = modes.length;
    let load = |n: usize, t: f64| -> f64 {
        let s = speed * t;
        train
            .forces
            .iter()
            .map(|p| {
                let x = s - p.offset;
                if x > 0.0 && x < len {
                    p.force * modes.shape(n, x)
                } else {
                    0.0
                }
            })
            .sum()
    };
    let shapes: Vec<Vec<f64>> = points
        .iter()
        .map(|&x| (0..count).map(|n| modes.shape(n, x)).collect())
        .collect();
    // The samples' times and the corners' (a force entering or leaving the beam), in order:
    // each piece between two of them has a linear load, and the peak is taken at both.
    let end = steps as f64 * dt;
    let mut times: Vec<f64> = (0..=steps).map(|i| i as f64 * dt).collect();
    times.extend(
        train
            .forces
            .iter()
            .flat_map(|p| [p.offset / speed, (p.offset + len) / speed])
            .filter(|&t| t > 0.0 && t < end && (t / dt - (t / dt).round()).abs() > 1e-9),
    );
    times.sort_by(f64::total_cmp);
    let mut modal = vec![vec![0.0; times.len()]; count];
    for (n, history) in modal.iter_mut().enumerate() {
        let omega = modes.omega(n);
        let full = StepCoefficients::new(omega, ZETA, dt);
        let (mut q, mut v) = (0.0, 0.0);
        let mut p0 = load(n, 0.0);
        history[0] = p0;
        for k in 1..times.len() {
            let h = times[k] - times[k - 1];
            let c = if (h - dt).abs() <= 1e-12 * dt {
                full
            } else {
                StepCoefficients::new(omega, ZETA, h)
            };
            let p1 = load(n, times[k]);
            (q, v) = c.step(q, v, p0, p1);
            history[k] = p1 - 2.0 * ZETA * omega * v - omega * omega * q;
            p0 = p1;
        }
    }
    let mut peaks = vec![0.0_f64; points.len()];
    for (peak, row) in peaks.iter_mut().zip(&shapes) {
        for k in 0..times.len() {
            let a: f64 = row.iter().zip(&modal).map(|(c, h)| c * h[k]).sum();
            *peak = peak.max(a.abs());
        }
    }
    peaks
}

#[test]
fn accelerations_match_exact_load_sampling_at_every_speed() {
    let ei = ei_for_f1(6.77, L, M);
    let b = beam(&[L, L], ei, M);
    let modes = compute_modes(&b, &ModeSelection::default()).unwrap();
    assert_eq!(modes.len(), 3);
    let train = LoadTrain::cars("cars", 10, 24.768, 690e3, 8);
    let points = b.midspans();
    let kmh: Vec<f64> = [
        20.0, 23.0, 27.0, 31.0, 36.0, 42.0, 47.0, 53.0, 60.0, 100.0, 130.0, 137.0, 143.0, 150.0,
        156.0, 160.0, 200.0, 237.0, 280.0, 287.0, 293.0, 300.0, 420.0, 600.0,
    ]
    .into();
    let speeds: Vec<f64> = kmh.iter().map(|v| v / 3.6).collect();
    let outputs: Vec<Output> = points.iter().map(|&x| Output::acceleration(x)).collect();
    let options = SolverOptions::default();
    let sweep = sweep_outputs(
        &b,
        &modes,
        &Damping::Uniform(ZETA),
        &train,
        &outputs,
        &speeds,
        &options,
    )
    .unwrap();
    let mut worst = (0.0_f64, 0.0, 0);
    for (r, v) in sweep.speeds.iter().zip(&kmh) {
        let exact = exact_sampling_peaks(&modes, &train, &points, r.speed, r.time_step, r.steps);
        for (k, e) in exact.iter().enumerate() {
            let rel = ((r.extremes[k].peak_abs() - e) / e).abs();
            if rel > worst.0 {
                worst = (rel, *v, k);
            }
        }
    }
    let (rel, v, k) = worst;
    println!("worst peak acceleration: {rel:e} at point {k}, {v} km/h");
    assert!(
        rel <= 5e-3,
        "peak acceleration at point {k}, {v} km/h: {rel:e} from exact load sampling"
    );
}
