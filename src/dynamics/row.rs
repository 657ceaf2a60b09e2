//! A row of girders under one train: separate beams end to end on their own bearings
//! (optionally with gaps at the joints), such as the 25 m girders of a maglev guideway, each
//! with its own modes, crossed by a train longer than one of them. Owns the passage over the
//! row, each girder's end rotations and the kink at every joint; the single-beam step loop
//! (`kernel`) does the integration. Pure computation: never prints, never reads files.
//!
//! Physics. The girders share no degree of freedom (no coupling through the joints), so girder
//! g starting at X_g responds to the train exactly as a lone beam would, a time X_g / v later:
//! its passage is the single-beam passage of the same train. The row adds what only the
//! common time axis gives: at joint j, between girders j and j + 1, the kink
//! w'(j + 1, start) - w'(j, end), the change of slope across the joint (for two sagging
//! girders its magnitude is the sum of their end-rotation magnitudes), dynamic and, as its
//! DAF reference, the exact quasi-static crawl of the same difference.
//!
//! Time axis: t = 0 when the head enters the row at x = 0; head positions are row positions.
//! Girder g is integrated from the step k_g at which the head reaches it (the head a fraction
//! of a step short of the girder then, so that every girder's samples fall on the common grid)
//! until the last force has left girder g + 1 plus the free vibration of the slower of the
//! two: each girder is integrated over about (its length + the next girder's + the train's) /
//! v, so the work grows linearly with the number of girders, and a joint only combines two
//! recorded end-rotation histories.
//!
//! What is exploited: girders equal in spans, EI, mass and damping share their modes (the
//! caller passes one [`Modes`] per girder) and their prepared tables, which no speed changes
//! (the fraction of a step is a head offset at the start, not a new table); when the girders follow
//! at a constant pitch P (equal lengths and gaps), the time step is shortened to P / (v m), the
//! largest that is no longer than the single-beam rule, so that every girder enters on a step
//! and identical girders share one integration outright (a row of N equal girders costs one
//! beam passage plus N - 1 joint combinations per speed). With one girder the row is the
//! single-beam sweep of the same outputs, number for number.

use super::beam::Beam;
use super::error::AnalysisError;
use super::hermite::HermiteField;
use super::kernel::{Prepared, prepare};
use super::loads::LoadTrain;
use super::modes::Modes;
use super::options::{Damping, SolverOptions};
use super::output::{Extreme, Extremes, Output, StaticExtreme, StaticExtremes, SweepExtremes};
use super::statics::{golden_max, rotation_influence_line, train_deflection};
use rayon::prelude::*;
use serde::Serialize;

/// Most girders in a row (a rule of the input limits: the work and the results grow with it).
pub const MAX_GIRDERS: usize = 200;

/// Head positions sampled per metre of the crawl of a joint's static kink are bounded by this
/// many samples in all (the extremes are then refined by golden-section search).
const MAX_KINK_SAMPLES: usize = 400_000;

/// One girder of a row: a beam (one span: simply supported; several: continuous) with its
/// damping, and the gap to the next girder.
#[derive(Debug, Clone, PartialEq)]
pub struct Girder {
    pub beam: Beam,
    /// Modal damping ratio of every mode (fraction).
    pub damping: f64,
    /// Clear gap between this girder's end and the next girder's start, m (>= 0; ignored on
    /// the last girder).
    pub gap_after: f64,
}

/// Girders end to end, in the direction of travel.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub girders: Vec<Girder>,
}

impl Row {
    /// Row position of each girder's left end, m (the first at 0).
    pub fn starts(&self) -> Vec<f64> {
        let mut x = 0.0;
        self.girders
            .iter()
            .map(|g| {
                let s = x;
                x += g.beam.length() + g.gap_after;
                s
            })
            .collect()
    }

    /// Row position of the last girder's right end, m.
    pub fn length(&self) -> f64 {
        match (self.starts().last(), self.girders.last()) {
            (Some(s), Some(g)) => s + g.beam.length(),
            _ => 0.0,
        }
    }

    /// Row position of each joint, m: the middle of the gap after girder j (its end when
    /// there is no gap), one per pair of neighbours.
    pub fn joints(&self) -> Vec<f64> {
        let starts = self.starts();
        (0..self.girders.len().saturating_sub(1))
            .map(|j| {
                let end = starts[j] + self.girders[j].beam.length();
                0.5 * (end + starts[j + 1])
            })
            .collect()
    }

    /// For each girder the index of the first girder equal to it in spans, EI, mass and
    /// damping: girders of one class share modes and tables.
    pub fn classes(&self) -> Vec<usize> {
        let same = |a: &Girder, b: &Girder| a.beam == b.beam && a.damping == b.damping;
        (0..self.girders.len())
            .map(|g| {
                (0..g)
                    .find(|&h| same(&self.girders[h], &self.girders[g]))
                    .unwrap_or(g)
            })
            .collect()
    }

    /// The common distance from one girder's start to the next one's, m, when all are equal
    /// (to 1e-12 relative); `None` for fewer than two girders or an irregular row.
    pub fn pitch(&self) -> Option<f64> {
        let s = self.starts();
        if s.len() < 2 {
            return None;
        }
        let p = s[1] - s[0];
        s.windows(2)
            .all(|w| ((w[1] - w[0]) - p).abs() <= 1e-12 * p)
            .then_some(p)
    }
}

/// The outputs evaluated on every girder, in girder coordinates (x from its left end): the
/// rotation at each support (ends first: left end, right end, then inner supports from left to
/// right), then the deflection at each mid-span.
pub fn girder_outputs(beam: &Beam) -> Vec<Output> {
    let supports = beam.supports();
    let n = supports.len();
    let mut out = vec![
        Output::rotation(supports[0]),
        Output::rotation(supports[n - 1]),
    ];
    out.extend(supports[1..n - 1].iter().map(|&x| Output::rotation(x)));
    out.extend(beam.midspans().into_iter().map(Output::deflection));
    out
}

/// Index of the left-end rotation in [`girder_outputs`].
pub const START_ROTATION: usize = 0;
/// Index of the right-end rotation in [`girder_outputs`].
pub const END_ROTATION: usize = 1;

/// One girder's results over the sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GirderSweep {
    /// Row position of the girder's left end, m.
    pub start: f64,
    /// Girder length, m.
    pub length: f64,
    /// Number of spans.
    pub spans: usize,
    /// First natural frequency of the girder, Hz.
    pub f1_hz: f64,
    /// The outputs, x in girder coordinates ([`girder_outputs`]).
    pub outputs: Vec<Output>,
    /// Exact quasi-static crawl of each output, head positions in row coordinates.
    pub statics: Vec<StaticExtremes>,
    /// Signed extremes `[speed][output]`; times from the head entering the row, head positions
    /// in row coordinates.
    pub extremes: Vec<Vec<Extremes>>,
}

impl GirderSweep {
    /// Envelope of output `k` over the speeds `speeds` (m/s, one per row of `extremes`).
    pub fn envelope(&self, speeds: &[f64], k: usize) -> Option<SweepExtremes> {
        if k >= self.outputs.len() {
            return None;
        }
        super::output::envelope(speeds.iter().zip(&self.extremes).map(|(&v, e)| (v, &e[k])))
    }
}

/// One joint's results over the sweep: the kink w'(next, start) - w'(girder, end), rad.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointSweep {
    /// Row position of the joint, m.
    pub x: f64,
    /// Index of the girder before the joint (the next one is `girder + 1`).
    pub girder: usize,
    /// Exact quasi-static crawl of the kink, head positions in row coordinates.
    pub statics: StaticExtremes,
    /// Signed extremes of the kink per speed (times and heads as for the girders).
    pub extremes: Vec<Extremes>,
}

impl JointSweep {
    /// Envelope of the kink over the speeds `speeds` (m/s, one per entry of `extremes`).
    pub fn envelope(&self, speeds: &[f64]) -> Option<SweepExtremes> {
        super::output::envelope(speeds.iter().copied().zip(&self.extremes))
    }
}

/// The sweep of one train over a row.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RowSweep {
    /// Speeds, m/s, as given.
    pub speeds: Vec<f64>,
    pub girders: Vec<GirderSweep>,
    pub joints: Vec<JointSweep>,
    /// How the time step and the records were chosen, and what was shared, in words.
    pub time_step_rule: String,
    /// Beam integrations run at each speed (at most the number of girders; one for a regular
    /// row of equal girders).
    pub integrations_per_speed: usize,
}

/// Signed extremes of `h` (first on a tie), sample i at row step `k0 + i`.
fn extremes_of(h: &[f64], k0: usize, dt: f64, speed: f64) -> Extremes {
    let (mut hi, mut lo) = ((f64::NEG_INFINITY, 0), (f64::INFINITY, 0));
    for (i, &v) in h.iter().enumerate() {
        if v > hi.0 {
            hi = (v, i);
        }
        if v < lo.0 {
            lo = (v, i);
        }
    }
    let at = |(value, i): (f64, usize)| {
        let time = (k0 + i) as f64 * dt;
        Extreme {
            value,
            time,
            head: speed * time,
        }
    };
    Extremes {
        max: at(hi),
        min: at(lo),
    }
}

/// The static kink at joint `joint` of `row` with the train's head at row position `head`
/// (m): w'(j + 1, start) - w'(j, end) of the exact statics of the two girders, rad.
pub fn static_kink(row: &Row, train: &LoadTrain, joint: usize, head: f64) -> f64 {
    let starts = row.starts();
    let (a, b) = (&row.girders[joint].beam, &row.girders[joint + 1].beam);
    match (
        rotation_influence_line(a, a.length()),
        rotation_influence_line(b, 0.0),
    ) {
        (Some(end), Some(start)) => kink_value(
            &end,
            &start,
            a,
            b,
            train,
            head,
            starts[joint],
            starts[joint + 1],
        ),
        _ => f64::NAN,
    }
}

#[allow(clippy::too_many_arguments)]
fn kink_value(
    end: &HermiteField,
    start: &HermiteField,
    a: &Beam,
    b: &Beam,
    train: &LoadTrain,
    head: f64,
    xa: f64,
    xb: f64,
) -> f64 {
    train_deflection(start, train, head - xb, b.length())
        - train_deflection(end, train, head - xa, a.length())
}

/// Exact quasi-static crawl extremes of the kink at joint `joint`: the kink sampled over every
/// head position from the head reaching girder j to the last load leaving girder j + 1 (at
/// least 400 samples per length of the shorter girder), the largest and smallest samples
/// refined by golden-section search.
fn kink_statics(
    row: &Row,
    train: &LoadTrain,
    joint: usize,
) -> Result<StaticExtremes, AnalysisError> {
    let starts = row.starts();
    let (a, b) = (&row.girders[joint].beam, &row.girders[joint + 1].beam);
    let (Some(end), Some(start)) = (
        rotation_influence_line(a, a.length()),
        rotation_influence_line(b, 0.0),
    ) else {
        return Err(AnalysisError::EmptyBeam);
    };
    let (xa, xb) = (starts[joint], starts[joint + 1]);
    let f = |s: f64| kink_value(&end, &start, a, b, train, s, xa, xb);
    let (lo, hi) = (xa, xb + b.length() + train.length());
    let h_fine = a.length().min(b.length()) / 400.0;
    let n = (((hi - lo) / h_fine).ceil() as usize).clamp(2, MAX_KINK_SAMPLES);
    let loads = train.forces.len() + train.patches.len();
    if n.saturating_mul(loads) > super::statics::MAX_CRAWL_EVALUATIONS {
        return Err(AnalysisError::CrawlTooLarge {
            positions: n,
            loads,
            limit: super::statics::MAX_CRAWL_EVALUATIONS,
        });
    }
    let h = (hi - lo) / n as f64;
    let (mut imax, mut imin) = ((f64::NEG_INFINITY, lo), (f64::INFINITY, lo));
    for i in 0..=n {
        let s = lo + i as f64 * h;
        let v = f(s);
        if v > imax.0 {
            imax = (v, s);
        }
        if v < imin.0 {
            imin = (v, s);
        }
    }
    let (smax, vmax) = golden_max(&f, (imax.1 - h).max(lo), (imax.1 + h).min(hi), 60);
    let (smin, vmin) = golden_max(&|s| -f(s), (imin.1 - h).max(lo), (imin.1 + h).min(hi), 60);
    let max = if vmax > imax.0 {
        StaticExtreme {
            value: vmax,
            head: smax,
        }
    } else {
        StaticExtreme {
            value: imax.0,
            head: imax.1,
        }
    };
    let min = if -vmin < imin.0 {
        StaticExtreme {
            value: -vmin,
            head: smin,
        }
    } else {
        StaticExtreme {
            value: imin.0,
            head: imin.1,
        }
    };
    Ok(StaticExtremes { max, min })
}

/// What does not depend on the speed, per girder class.
struct ClassPrep {
    prep: Prepared,
    f1: f64,
}

/// What one speed gives: extremes per girder `[girder][output]`, per joint, and the number of
/// integrations run.
type SpeedOutcome = (Vec<Vec<Extremes>>, Vec<Extremes>, usize);

/// The passage of `train` over `row` at every speed in `speeds` (m/s), in parallel over the
/// speeds: each girder's end rotations, inner-support rotations and mid-span deflections
/// ([`girder_outputs`]) and each joint's kink, signed extremes with their time and head
/// position, and the exact quasi-static references. `modes[g]` are girder g's modes (girders
/// of one class may pass the same). Errors as [`super::sweep_outputs`] does for any girder,
/// and for a row without girders or with more than [`MAX_GIRDERS`].
pub fn row_sweep(
    row: &Row,
    modes: &[&Modes],
    train: &LoadTrain,
    speeds: &[f64],
    options: &SolverOptions,
) -> Result<RowSweep, AnalysisError> {
    let n = row.girders.len();
    if n == 0 {
        return Err(AnalysisError::EmptyBeam);
    }
    if n > MAX_GIRDERS || modes.len() != n {
        return Err(AnalysisError::InvalidModeSelection {
            reason: format!(
                "a row of {n} girders with {} mode sets (at most {MAX_GIRDERS} girders, one mode set each)",
                modes.len()
            ),
        });
    }
    for g in &row.girders {
        if !(g.gap_after.is_finite() && g.gap_after >= 0.0) {
            return Err(AnalysisError::InvalidOption {
                name: "gap_after",
                value: g.gap_after,
            });
        }
    }
    if speeds.is_empty() {
        return Err(AnalysisError::NoSpeeds);
    }
    let classes = row.classes();
    let outputs: Vec<Vec<Output>> = row
        .girders
        .iter()
        .map(|g| girder_outputs(&g.beam))
        .collect();
    let mut preps: Vec<Option<ClassPrep>> = (0..n).map(|_| None).collect();
    for g in 0..n {
        if classes[g] == g {
            let girder = &row.girders[g];
            let prep = prepare(
                &girder.beam,
                modes[g],
                &Damping::Uniform(girder.damping),
                train,
                &outputs[g],
                options,
            )?;
            preps[g] = Some(ClassPrep {
                prep,
                f1: modes[g].frequencies_hz[0],
            });
        }
    }
    let class = |g: usize| preps[classes[g]].as_ref().expect("every class is prepared");
    let starts = row.starts();
    // Static references: the girder's own crawl, its head positions moved onto the row.
    let girder_statics: Vec<Vec<StaticExtremes>> = (0..n)
        .map(|g| {
            class(g)
                .prep
                .statics
                .iter()
                .map(|s| {
                    let mut s = s.expect("girder outputs are static-type");
                    s.max.head += starts[g];
                    s.min.head += starts[g];
                    s
                })
                .collect()
        })
        .collect();
    let joint_statics: Vec<StaticExtremes> = (0..n - 1)
        .map(|j| kink_statics(row, train, j))
        .collect::<Result<_, _>>()?;
    // Check every speed first so a bad one fails before any work.
    for &v in speeds {
        for g in 0..n {
            class(g).prep.steps(v, options)?;
        }
    }
    let pitch = row.pitch();
    let per_speed = |v: f64| -> Result<SpeedOutcome, AnalysisError> {
        let mut dt = f64::INFINITY;
        for g in 0..n {
            dt = dt.min(class(g).prep.steps(v, options)?.0);
        }
        if let (Some(p), None) = (pitch, options.time_step) {
            let m = (p / (v * dt) - 1e-9).ceil().max(1.0);
            dt = p / (v * m);
        }
        let travel = v * dt;
        let fv = options.free_vibration_periods;
        let mut k = vec![0usize; n];
        let mut shift = vec![0.0; n];
        let mut own_end = vec![0.0; n];
        for g in 0..n {
            let steps = starts[g] / travel;
            let whole = (steps + 1e-9).floor();
            k[g] = whole as usize;
            let r = starts[g] - whole * travel;
            shift[g] = if r <= 1e-9 * travel { 0.0 } else { r };
            own_end[g] =
                (starts[g] + row.girders[g].beam.length() + train.length()) / v + fv / class(g).f1;
        }
        let mut length = vec![0usize; n];
        for g in 0..n {
            let end = if g + 1 < n {
                own_end[g].max(own_end[g + 1])
            } else {
                own_end[g]
            };
            // A lone girder keeps the single-beam record exactly.
            let steps = if n == 1 {
                class(g).prep.steps(v, options)?.1 as f64
            } else {
                (end / dt - k[g] as f64 - 1e-9).ceil().max(1.0)
            };
            if steps > options.max_steps as f64 {
                return Err(AnalysisError::TooManySteps {
                    speed: v,
                    steps: steps as usize,
                    limit: options.max_steps,
                });
            }
            length[g] = steps as usize;
        }
        // One integration per (class, shift): equal girders entering on a step share it.
        let mut keys: Vec<(usize, u64)> = vec![];
        let mut key_of = vec![0usize; n];
        for g in 0..n {
            let key = (classes[g], shift[g].to_bits());
            key_of[g] = match keys.iter().position(|q| *q == key) {
                Some(i) => i,
                None => {
                    keys.push(key);
                    keys.len() - 1
                }
            };
        }
        let mut histories: Vec<Vec<Vec<f64>>> = Vec::with_capacity(keys.len());
        for (i, &(c, _)) in keys.iter().enumerate() {
            let members: Vec<usize> = (0..n).filter(|&g| key_of[g] == i).collect();
            let steps = members.iter().map(|&g| length[g]).max().unwrap_or(1);
            let g = members[0];
            let base = &class(c).prep;
            let values = base.record_values(steps);
            if values > options.max_record_values {
                return Err(AnalysisError::RecordTooLong {
                    speed: v,
                    values,
                    limit: options.max_record_values,
                });
            }
            // The head a fraction of a step behind the girder's start at its first step.
            let (_, h) = base.run_from(v, dt, steps, true, -shift[g]);
            histories.push(h);
        }
        let girders: Vec<Vec<Extremes>> = (0..n)
            .map(|g| {
                histories[key_of[g]]
                    .iter()
                    .map(|h| extremes_of(&h[..=length[g]], k[g], dt, v))
                    .collect()
            })
            .collect();
        let joints: Vec<Extremes> = (0..n - 1)
            .map(|j| {
                let before = &histories[key_of[j]][END_ROTATION];
                let after = &histories[key_of[j + 1]][START_ROTATION];
                let last = (k[j] + length[j]).min(k[j + 1] + length[j + 1]);
                let kink: Vec<f64> = (k[j]..=last)
                    .map(|i| {
                        let next = if i >= k[j + 1] {
                            after[i - k[j + 1]]
                        } else {
                            0.0
                        };
                        next - before[i - k[j]]
                    })
                    .collect();
                extremes_of(&kink, k[j], dt, v)
            })
            .collect();
        Ok((girders, joints, keys.len()))
    };
    let results: Vec<SpeedOutcome> = speeds
        .par_iter()
        .map(|&v| per_speed(v))
        .collect::<Result<_, _>>()?;
    let integrations_per_speed = results.iter().map(|r| r.2).max().unwrap_or(0);
    let mut girder_extremes: Vec<Vec<Vec<Extremes>>> = vec![Vec::with_capacity(speeds.len()); n];
    let mut joint_extremes: Vec<Vec<Extremes>> = vec![Vec::with_capacity(speeds.len()); n - 1];
    for (g, j, _) in results {
        for (slot, e) in girder_extremes.iter_mut().zip(g) {
            slot.push(e);
        }
        for (slot, e) in joint_extremes.iter_mut().zip(j) {
            slot.push(e);
        }
    }
    let girders = (0..n)
        .map(|g| GirderSweep {
            start: starts[g],
            length: row.girders[g].beam.length(),
            spans: row.girders[g].beam.spans.len(),
            f1_hz: class(g).f1,
            outputs: outputs[g].clone(),
            statics: girder_statics[g].clone(),
            extremes: std::mem::take(&mut girder_extremes[g]),
        })
        .collect();
    let joint_x = row.joints();
    let joints = (0..n - 1)
        .map(|j| JointSweep {
            x: joint_x[j],
            girder: j,
            statics: joint_statics[j],
            extremes: std::mem::take(&mut joint_extremes[j]),
        })
        .collect();
    let shared = match pitch {
        Some(p) if options.time_step.is_none() => format!(
            "; the girders follow at a pitch of {p:.3} m, so the step is shortened to P / (v m), \
             the largest not above that rule, and every girder enters on a step"
        ),
        _ => String::new(),
    };
    let time_step_rule = format!(
        "each girder integrated as a lone beam from the head reaching it until the last load \
         has left the next girder plus {} periods of the slower girder's mode 1, on one time \
         grid: the smallest step of the single-beam rule over the girders ({}){shared}; equal \
         girders share modes, and one integration where they also enter on a step; joint kinks \
         w'(next, start) - w'(girder, end) from the two recorded end-rotation histories",
        options.free_vibration_periods,
        class(0).prep.rule(options)
    );
    Ok(RowSweep {
        speeds: speeds.to_vec(),
        girders,
        joints,
        time_step_rule,
        integrations_per_speed,
    })
}
