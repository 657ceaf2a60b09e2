//! Validation of the static correction of the truncated modal deflection: the mode-acceleration
//! method of Clough and Penzien (1993), Dynamics of Structures, 2nd ed. (the response is the
//! exact static response to the current loads plus the inertial part carried by the included
//! modes), applied to moving loads as in Fryba (1972).
//!
//! Sketch:   5 sections x 4 forces ->  v
//!   o============o============o     two continuous spans l = 25 m, m = 18 t/m, f1 = 6.77 Hz
//!   ^            ^            ^     (EI from f1: two equal continuous spans share f1 with one
//!                                   simple span), 690 kN per 24.768 m section, 2 % damping
//!                                   (the Shanghai double-span example of Ji et al. 2024).
//!
//! Without the correction the deflection is sum phi_n q_n over the included modes while the DAF
//! divides by the exact static deflection, so a truncated series biases every DAF by the
//! truncation error of the static deflection (+0.53 % with 3 modes at midspan 1). With the
//! correction the quasi-static part is exact and only the inertia of the omitted modes is lost.

use crate::support::{beam, ei_for_f1};
use guideway::dynamics::*;

const L: f64 = 25.0;
const M: f64 = 18e3;
const F1: f64 = 6.77;
const ZETA: f64 = 0.02;

fn two_spans() -> Beam {
    beam(&[L, L], ei_for_f1(F1, L, M), M)
}

fn train() -> LoadTrain {
    LoadTrain::cars("5 sections", 5, 24.768, 690e3, 4)
}

fn peak(modes: &Modes, x: f64, kmh: f64, opts: &SolverOptions) -> PointPeak {
    let r = passage(
        &two_spans(),
        modes,
        &Damping::Uniform(ZETA),
        &train(),
        &[x],
        kmh / 3.6,
        opts,
    )
    .unwrap();
    r.peaks[0]
}

/// DAF -> 1 as v -> 0. At 2 km/h (alpha = v / (2 l f1) = 1.64e-3) the dynamic overshoot left
/// is the free vibration excited when a force enters the beam: at most alpha of the static
/// deflection (Fryba 1972, ch. 1, the free term alpha / (1 - alpha²) of a moving force),
/// decayed by exp(-zeta omega1 dt_entry) over the time dt_entry since the last force entered
/// (computed below from the offsets and the head position of the peak), plus the forced part
/// alpha² and the linear interpolation of the static deflection between table rows (1e-5
/// allowed; (pi h / l)² / 8 ~ 1e-6 at the table spacing h). Without the correction the DAF
/// keeps the 3-mode truncation error of the static deflection, which does not fall with speed:
/// it must stay above 4e-3 (measured 5.3e-3), over 50 times the corrected deviation allowed.
#[test]
fn daf_tends_to_one_as_speed_tends_to_zero_with_three_modes() {
    let modes = compute_modes(&two_spans(), &ModeSelection::Count(3)).unwrap();
    let on = SolverOptions::default();
    let off = SolverOptions {
        static_correction: false,
        ..SolverOptions::default()
    };
    let x = L / 2.0;
    let kmh = 2.0;
    let v = kmh / 3.6;
    let alpha = v / (2.0 * L * F1);
    let corrected = peak(&modes, x, kmh, &on);
    let modal = peak(&modes, x, kmh, &off);
    let head = corrected.max_deflection_head;
    let since_entry = train()
        .forces
        .iter()
        .map(|f| head - f.offset)
        .filter(|&d| d >= 0.0)
        .fold(f64::INFINITY, f64::min)
        / v;
    let decay = (-ZETA * 2.0 * std::f64::consts::PI * F1 * since_entry).exp();
    let tol = alpha * decay + alpha * alpha + 1e-5;
    assert!(tol < 1e-4, "tolerance {tol} (entry {since_entry} s before)");
    let dev = (corrected.daf - 1.0).abs();
    assert!(
        dev <= tol,
        "corrected DAF {} at {kmh} km/h, tolerance {tol}",
        corrected.daf
    );
    assert!(
        modal.daf - 1.0 > 4e-3,
        "the modal series alone keeps its truncation bias: DAF {}",
        modal.daf
    );
    // The corrected deviation falls with speed (20 -> 5 -> 2 km/h).
    let d20 = (peak(&modes, x, 20.0, &on).daf - 1.0).abs();
    let d5 = (peak(&modes, x, 5.0, &on).daf - 1.0).abs();
    assert!(dev < d5 && d5 < d20, "{dev} < {d5} < {d20}");
}

/// Mode-count convergence of the peak deflection at 505 km/h (midspan 1) and 235 km/h (midspan
/// 2, where the forces pass at f2 and the example's DAF governs). The time step (5e-5 s, 30
/// samples per period of mode 20 at 677 Hz) and the table spacing (0.01 m) are fixed so the
/// comparison isolates the modal truncation. With the correction the omitted modes lose only
/// their inertial part, a fraction (f_load / f_n)² of their static share (f_load = v / 6.19 m,
/// the force spacing: 22.7 Hz at 505 km/h against f4 = 34.3 Hz and higher), so 3, 5 and 10
/// modes must lie within 0.05 % of 20; without it 3 modes are off by the static truncation
/// error, which must exceed 0.2 % (measured 0.36 %). With 20 modes both must agree to 1e-4
/// (the static truncation error at 20 modes, terms falling as 1/n⁴).
#[test]
fn peak_deflection_converges_fast_in_the_mode_count() {
    let b = two_spans();
    let fixed = SolverOptions {
        time_step: Some(5e-5),
        load_table_spacing: Some(0.01),
        ..SolverOptions::default()
    };
    let off = SolverOptions {
        static_correction: false,
        ..fixed.clone()
    };
    let all: Vec<Modes> = [3, 5, 10, 20]
        .iter()
        .map(|&n| compute_modes(&b, &ModeSelection::Count(n)).unwrap())
        .collect();
    for &(x, kmh) in &[(L / 2.0, 505.0), (1.5 * L, 235.0)] {
        let reference = peak(&all[3], x, kmh, &fixed).max_deflection;
        for modes in &all[..3] {
            let w = peak(modes, x, kmh, &fixed).max_deflection;
            let rel = (w / reference - 1.0).abs();
            assert!(
                rel < 5e-4,
                "{} modes at {kmh} km/h: {w} against {reference} (rel {rel})",
                modes.len()
            );
        }
        let uncorrected = peak(&all[0], x, kmh, &off).max_deflection;
        assert!(
            uncorrected / reference - 1.0 > 2e-3,
            "3 modes uncorrected at {kmh} km/h: {uncorrected} against {reference}"
        );
        let series20 = peak(&all[3], x, kmh, &off).max_deflection;
        assert!((series20 / reference - 1.0).abs() < 1e-4);
    }
}

/// The stated rule says whether the correction is applied.
#[test]
fn the_time_step_rule_states_the_correction() {
    let b = two_spans();
    let modes = compute_modes(&b, &ModeSelection::Count(3)).unwrap();
    let rule = |opts: &SolverOptions| {
        sweep(
            &b,
            &modes,
            &Damping::Uniform(ZETA),
            &train(),
            &[L / 2.0],
            &[100.0],
            opts,
        )
        .unwrap()
        .time_step_rule
    };
    assert!(rule(&SolverOptions::default()).contains("include the static correction"));
    let off = SolverOptions {
        static_correction: false,
        ..SolverOptions::default()
    };
    assert!(rule(&off).contains("without static correction"));
}

/// Moments and shears converge fast in the mode count only with the mode-acceleration
/// correction (Clough and Penzien 1993, ch. 13): the truncated modal sums of -EI phi_n'' and
/// -EI phi_n''' converge as 1/n and 1/n² of the static part, the correction restores that part
/// exactly. Simple 25 m span (analytic modes), the 5-section train, 2 % damping, the moment
/// at mid-span and at the quarter point, the shear at the quarter point and at the left
/// support, the left reaction; 3 modes with the correction against 50 modes with it, at a crawl
/// (1 m/s) and at the resonance v = f1 x 24.768 m (603 km/h). Same fixed step in both (the
/// recurrence is exact for a load linear in the step, and for a step holding a force's entry
/// or exit), fine enough that the 50-mode peaks no longer move with it (12.5 µs: at 50 µs
/// the 50-mode support shear, which weights mode n by n³, read 0.5 % low between samples), so
/// only the truncation differs: within 0.5 % of the 50-mode peak (measured: 2e-5 at the
/// crawl; at resonance 0.05 % and 0.11 % for the moments, 0.19 % for the support shear and
/// the reaction). One exception: at
/// resonance the quarter-point shear from 3 modes is 0.54 % below 50 modes, the inertia the
/// omitted modes carry (the forces 6.19 m apart excite 27 Hz and its harmonics against
/// f4 = 108 Hz, and the shear weights mode n by n³), so there 5 modes are required (0.28 %).
/// Without the correction the 3-mode shear misses its static part by far more than that
/// (checked, so the test can fail).
#[test]
fn moments_and_shears_from_three_modes_match_fifty_with_the_correction() {
    let b = beam(&[L], ei_for_f1(F1, L, M), M);
    let few = compute_modes(&b, &ModeSelection::Count(3)).unwrap();
    let five = compute_modes(&b, &ModeSelection::Count(5)).unwrap();
    let many = compute_modes(&b, &ModeSelection::Count(50)).unwrap();
    let outputs = [
        Output::bending_moment(L / 2.0),
        Output::bending_moment(L / 4.0),
        Output::shear(L / 4.0),
        Output::shear(0.0),
        Output::reaction(0.0),
    ];
    for (speed, dt) in [(1.0, 2e-3), (F1 * 24.768, 1.25e-5)] {
        let run = |modes: &Modes, correction: bool| {
            let opts = SolverOptions {
                time_step: Some(dt),
                static_correction: correction,
                ..SolverOptions::default()
            };
            passage_outputs(
                &b,
                modes,
                &Damping::Uniform(ZETA),
                &train(),
                &outputs,
                speed,
                &opts,
            )
            .unwrap()
        };
        let reference = run(&many, true);
        let three = run(&few, true);
        // The quarter-point shear at resonance needs 5 modes (see above).
        let five = run(&five, true);
        let (got, want) = (
            five.extremes[2].peak_abs(),
            reference.extremes[2].peak_abs(),
        );
        assert!(
            (got / want - 1.0).abs() < 5e-3,
            "5 modes {got}, 50 modes {want}"
        );
        let bare = run(&few, false);
        for (k, o) in outputs.iter().enumerate() {
            if k == 2 && speed > 1.0 {
                continue;
            }
            let want = reference.extremes[k].peak_abs();
            let got = three.extremes[k].peak_abs();
            assert!(
                (got / want - 1.0).abs() < 5e-3,
                "{:?} at {} m, {speed} m/s: 3 modes {got}, 50 modes {want}",
                o.quantity,
                o.x
            );
        }
        // The shear at the quarter point without the correction misses by more than 5 %.
        let (got, want) = (
            bare.extremes[2].peak_abs(),
            reference.extremes[2].peak_abs(),
        );
        assert!((got / want - 1.0).abs() > 0.05, "{got} against {want}");
    }
}

/// Two continuous spans with 3 finite-element modes, crawling at 2 km/h: with the correction
/// every load effect equals its exact quasi-static crawl (the DAF reference) to the dynamic
/// part alpha ~ 2e-4 that remains at that speed, 5e-4 allowed: the shear 10 m into span 1
/// (its static value jumps as each force passes the section: the jump is added exactly, not
/// interpolated between the table rows 0.03 m apart), the shear over the middle support
/// (the larger of V(x-) and V(x+)), the support moment (three-moment equation) and the
/// middle reaction.
#[test]
fn load_effects_of_two_spans_at_a_crawl_match_the_exact_statics() {
    let b = two_spans();
    let modes = compute_modes(&b, &ModeSelection::Count(3)).unwrap();
    let outputs = [
        Output::shear(10.0),
        Output::shear(L),
        Output::bending_moment(L),
        Output::reaction(L),
        Output::bending_moment(10.0),
    ];
    let pass = passage_outputs(
        &b,
        &modes,
        &Damping::Uniform(ZETA),
        &train(),
        &outputs,
        2.0 / 3.6,
        &SolverOptions::default(),
    )
    .unwrap();
    let statics = static_envelope(&b, &train(), &outputs).unwrap();
    for (k, o) in outputs.iter().enumerate() {
        let st = statics[k].unwrap();
        let e = pass.extremes[k];
        for (got, want) in [(e.max.value, st.max.value), (e.min.value, st.min.value)] {
            let scale = st.peak_abs();
            assert!(
                (got - want).abs() <= 5e-4 * scale,
                "{:?} at {} m: {got} against the crawl {want}",
                o.quantity,
                o.x
            );
        }
    }
    // The support moment is hogging and the middle reaction carries more than a car.
    assert!(statics[2].unwrap().min.value < 0.0);
    assert!(statics[3].unwrap().max.value > 690e3);
}
