//! The envelope over speeds of many outputs (the deck: every span/20), evaluated only where it
//! can change, with the same numbers as evaluating every output at every speed.
//!
//! An output is a row on the modal state: its value at any instant the kernel evaluates it is
//! sum_n c_n x_n(t) plus, for a static-type row, its static part r(s) (the interpolated
//! correction with the exact jumps, a function of the head position alone). So over one
//! passage
//!
//!   value(t) <= max_s r(s) + sum_n |c_n| max_t |x_n(t)|,   value(t) >= min_s r(s) - (the same sum),
//!
//! where max_t runs over every instant the kernel evaluates (the steps, the corners where a
//! force enters or leaves the beam, the jump events; [`super::kernel::ModalPeaks`]) and max_s over every head
//! position ([`StaticRange`], once per train, whatever the speed). The modal pass alone gives
//! the peaks, at a fraction of the cost of the rows. An output whose upper bound lies below the
//! maximum already found for it at another speed, and whose lower bound lies above the minimum,
//! cannot change the envelope there (a tie keeps the first speed, so it cannot win even on a
//! tie) and is not evaluated; likewise, for the per-speed extremes over the outputs of one
//! quantity ([`SpeedPeaks`]), an output whose bounds cannot reach the extremes found at that
//! speed. Each bound is widened by a rounding margin ([`margin`]) far above the round-off of
//! the kernel's sums, so the pruned envelope is the full one exactly: the same values, speeds,
//! times and head positions, to the bit (tests below, and `tests/validation` on the examples
//! and on random designs).
//!
//! Trains are taken in order, each with the envelope of those before it to beat; within a
//! train, speeds strongest first (by their bounds), in small parallel batches, so the resonant
//! speeds fill the envelope before the many that cannot beat them are looked at. Where the
//! per-speed extremes are read only as peaks over ranges of speeds (a check's speeds up to
//! its lowest speed up to k × the design speed, [`EnvelopeOptions::per_speed_ranges`]), a speed and train whose bounds
//! cannot reach the peak found so far in its range keeps no per-speed entry, so most speeds
//! need no evaluation at all. An envelope over more speeds can start from one over other
//! speeds ([`Earlier`]: the refinement in speed adds speeds to an envelope already found), and
//! then evaluates only what could beat it. Pure computation; never prints, never reads files.

use super::error::AnalysisError;
use super::kernel::Prepared;
use super::options::SolverOptions;
use super::output::{Extremes, Quantity, SweepExtreme};
use super::response::{EnvelopeOptions, QuantityPeaks, SpeedPeaks, TrainExtreme, speed_peaks};
use super::speeds::SpeedRange;
use rayon::prelude::*;

/// The range of a static-type row's static part over every head position (0 included), in the
/// row's SI unit, and the largest magnitude of the terms that form it (for [`margin`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StaticRange {
    pub min: f64,
    pub max: f64,
    pub scale: f64,
}

impl StaticRange {
    /// Takes a value formed from terms of magnitude up to `magnitude`.
    pub(crate) fn take(&mut self, value: f64, magnitude: f64) {
        self.min = self.min.min(value);
        self.max = self.max.max(value);
        self.scale = self.scale.max(magnitude);
    }
}

/// Bounds on every value of one output over one passage, SI units of its quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Bound {
    pub upper: f64,
    pub lower: f64,
}

impl Bound {
    /// No bound: the output must be evaluated.
    pub(crate) const UNBOUNDED: Bound = Bound {
        upper: f64::INFINITY,
        lower: f64::NEG_INFINITY,
    };
}

/// The rounding margin added to a bound formed from terms of total magnitude `magnitude`: the
/// kernel forms each value as sums of at most a few hundred products and terms, each rounded
/// once, so it differs from the exact sum by a few hundred units of 2^-53 of `magnitude` at
/// most (under 1e-13 of it); 1e-9 of it leaves four orders of magnitude to spare and prunes as
/// well (peaks that close are evaluated anyway). A zero magnitude needs none: every term is
/// then exactly zero, and so is the value (an output on a support).
pub(crate) fn margin(magnitude: f64) -> f64 {
    1e-9 * magnitude
}

/// The first guess at which outputs of a quantity can give its extremes at one speed: those
/// whose bound lies within this fraction of the quantity's range of bounds from the top (or the
/// bottom). The guess only saves a second pass: whatever it leaves out that could still reach
/// the extremes found is evaluated after it.
const FIRST_GUESS: f64 = 0.1;

/// What the trains swept so far found, for the next train's bounds to beat.
#[derive(Debug, Clone)]
pub(crate) struct Carry {
    /// Per output, the largest maximum and smallest minimum so far, each with its train and
    /// speed index.
    pub best: Vec<Option<[Found; 2]>>,
    /// Per quantity kept per speed and per range of [`EnvelopeOptions::per_speed_ranges`], the
    /// largest magnitude of its per-speed extremes so far (over speeds and trains).
    pub ranges: Vec<Vec<f64>>,
}

/// An envelope over other speeds of the same outputs and trains, which an envelope over more
/// speeds starts from ([`super::response::sweep_envelope_trains`]): per output its maximum and
/// minimum over those speeds and every train, and every per-speed extreme it kept (speed m/s,
/// per train and quantity).
#[derive(Debug, Clone, Copy)]
pub struct Earlier<'a> {
    pub extremes: &'a [[TrainExtreme; 2]],
    pub peaks: &'a [(f64, QuantityPeaks)],
}

/// One extreme found: the value's case (its speed among it) and its train.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Found {
    pub at: SweepExtreme,
    pub train: usize,
}

impl Found {
    /// Whether a value bounded by `bound` at train `train` and speed `speed` (m/s) could
    /// replace `self` as the maximum (`max`) or the minimum: beat it, or tie it and come first
    /// (the earlier train, then the lower speed, keeps a tie).
    fn reachable(&self, bound: f64, train: usize, speed: f64, max: bool) -> bool {
        let (a, b) = (bound, self.at.value);
        let beyond = if max { a > b } else { a < b };
        beyond || (a == b && (train, speed) < (self.train, self.at.speed))
    }
}

impl Carry {
    pub(crate) fn new(outputs: usize, kept: usize, ranges: usize) -> Self {
        Carry {
            best: vec![None; outputs],
            ranges: vec![vec![0.0; ranges]; kept],
        }
    }

    /// What an envelope over other speeds found ([`Earlier`]), for an envelope over more
    /// speeds to beat, kept as `envelope` keeps it: the same as the trains of that envelope
    /// had been swept over these speeds too.
    pub(crate) fn earlier(earlier: &Earlier<'_>, envelope: &EnvelopeOptions) -> Self {
        let ranges = envelope.per_speed_ranges.as_deref().unwrap_or(&[]);
        let found = |e: &TrainExtreme| Found {
            at: e.extreme,
            train: e.train,
        };
        Carry {
            best: earlier
                .extremes
                .iter()
                .map(|[max, min]| Some([found(max), found(min)]))
                .collect(),
            ranges: envelope
                .per_speed
                .iter()
                .map(|q| {
                    ranges
                        .iter()
                        .map(|range| {
                            earlier
                                .peaks
                                .iter()
                                .filter(|(v, p)| p.quantity == *q && range.contains(*v))
                                .map(|(_, p)| p.peak().value.abs())
                                .fold(0.0, f64::max)
                        })
                        .collect()
                })
                .collect(),
        }
    }

    /// The envelope so far as (train, max, min) per output.
    pub(crate) fn extremes(&self) -> Option<Vec<[TrainExtreme; 2]>> {
        self.best
            .iter()
            .map(|b| {
                b.map(|[max, min]| {
                    [max, min].map(|f| TrainExtreme {
                        extreme: f.at,
                        train: f.train,
                    })
                })
            })
            .collect()
    }
}

/// The quantities kept per speed, each with its outputs in list order.
fn groups(prep: &Prepared, per_speed: &[Quantity]) -> Vec<(Quantity, Vec<usize>)> {
    let mut groups: Vec<(Quantity, Vec<usize>)> = vec![];
    for q in per_speed {
        let g: Vec<usize> = (0..prep.outputs.len())
            .filter(|&k| prep.outputs[k].quantity == *q)
            .collect();
        if !g.is_empty() && !groups.iter().any(|(p, _)| p == q) {
            groups.push((*q, g));
        }
    }
    // In the order the quantities first appear in the output list, as [`speed_peaks`] has it.
    groups.sort_by_key(|(_, g)| g[0]);
    groups
}

/// Train `train`'s sweep over `speeds` (m/s) of every output of `prep`, merged into `carry`
/// (the trains before it): the envelope over speeds and trains where it can change, and per
/// speed this train's [`SpeedPeaks`] over the outputs of each quantity of `envelope.per_speed`
/// (one needed only as a peak over ranges, [`EnvelopeOptions::per_speed_ranges`], only where it
/// could change that peak). The same envelope and the same entries, to the bit, as evaluating
/// every output at every speed (module notes). Calls `done` once after each speed.
pub(crate) fn envelope(
    prep: &Prepared,
    train: usize,
    speeds: &[f64],
    options: &SolverOptions,
    envelope: &EnvelopeOptions,
    carry: &mut Carry,
    done: &(dyn Fn() + Sync),
) -> Result<Vec<SpeedPeaks>, AnalysisError> {
    // The modal pass of every speed: its peaks, hence every output's bounds (the peaks are
    // not kept).
    let ranges = prep.static_ranges();
    let passes: Vec<(f64, usize, Vec<Bound>)> = speeds
        .par_iter()
        .map(|&v| {
            let (dt, steps) = prep.steps(v, options)?;
            let peaks = prep.modal_peaks(v, dt, steps);
            Ok((dt, steps, prep.output_bounds(&ranges, &peaks)))
        })
        .collect::<Result<_, AnalysisError>>()?;
    let (passes, bounds): (Vec<(f64, usize)>, Vec<Vec<Bound>>) = passes
        .into_iter()
        .map(|(dt, steps, b)| ((dt, steps), b))
        .unzip();
    let order = strongest_first(&bounds, prep.outputs.len());
    let groups = groups(prep, &envelope.per_speed);
    // Each group's place in `envelope.per_speed`, where `carry.ranges` keeps its peaks.
    let slots: Vec<usize> = groups
        .iter()
        .map(|(q, _)| envelope.per_speed.iter().position(|p| p == q).unwrap_or(0))
        .collect();
    let ranges = envelope.per_speed_ranges.as_deref();
    let mut peaks: Vec<Option<SpeedPeaks>> = vec![None; speeds.len()];
    let batch = 2 * rayon::current_num_threads().max(1);
    for chunk in order.chunks(batch) {
        let seen = &*carry;
        let results: Vec<(usize, Vec<Option<Extremes>>, SpeedPeaks)> = chunk
            .par_iter()
            .map(|&i| {
                let (dt, steps) = passes[i];
                // The quantities this speed must give its per-speed extremes of.
                let wanted: Vec<bool> = (0..groups.len())
                    .map(|q| match ranges {
                        None => true,
                        Some(ranges) => needed_in_ranges(
                            speeds[i],
                            ranges,
                            &seen.ranges[slots[q]],
                            groups[q].1.iter().map(|&k| bounds[i][k]),
                        ),
                    })
                    .collect();
                let at = Speed {
                    speed: speeds[i],
                    dt,
                    steps,
                };
                let here = (train, speeds[i]);
                let (extremes, p) =
                    evaluate(prep, at, here, &bounds[i], &seen.best, &groups, &wanted);
                done();
                (i, extremes, p)
            })
            .collect();
        for (i, extremes, p) in results {
            for (k, e) in extremes.iter().enumerate() {
                let Some(e) = e else { continue };
                let found = |x| Found {
                    at: SweepExtreme::at(speeds[i], x),
                    train,
                };
                let (max, min) = (found(&e.max), found(&e.min));
                carry.best[k] = Some(match carry.best[k] {
                    None => [max, min],
                    Some([m, n]) => [
                        if m.reachable(max.at.value, train, speeds[i], true) {
                            max
                        } else {
                            m
                        },
                        if n.reachable(min.at.value, train, speeds[i], false) {
                            min
                        } else {
                            n
                        },
                    ],
                });
            }
            if let Some(ranges) = ranges {
                for (q, (quantity, _)) in groups.iter().enumerate() {
                    let Some(entry) = p.quantities.iter().find(|e| e.quantity == *quantity) else {
                        continue;
                    };
                    let magnitude = entry.peak().value.abs();
                    for (r, range) in ranges.iter().enumerate() {
                        if range.contains(speeds[i]) {
                            let b = &mut carry.ranges[slots[q]][r];
                            *b = b.max(magnitude);
                        }
                    }
                }
            }
            peaks[i] = Some(p);
        }
    }
    peaks
        .into_iter()
        .collect::<Option<Vec<_>>>()
        .ok_or(AnalysisError::NoSpeeds)
}

/// Whether a speed `v` (m/s) must give its per-speed extremes of a quantity read only as the
/// largest magnitude over `ranges` of speeds ([`SpeedRange::contains`]),
/// given the largest magnitude found so far in each range (`found`) and the bounds of the
/// quantity's outputs at that speed: only if it lies in a range and its bound reaches the
/// magnitude found in every range it lies in (the narrowest has the smallest), a tie
/// included (the first speed and train keep a tie, and this one may come first).
fn needed_in_ranges(
    v: f64,
    ranges: &[SpeedRange],
    found: &[f64],
    bounds: impl Iterator<Item = Bound>,
) -> bool {
    let within: Vec<f64> = ranges
        .iter()
        .zip(found)
        .filter(|(range, _)| range.contains(v))
        .map(|(_, f)| *f)
        .collect();
    if within.is_empty() {
        return false;
    }
    let least = within.iter().copied().fold(f64::INFINITY, f64::min);
    let reach = bounds.fold(0.0_f64, |m, b| m.max(b.upper.abs()).max(b.lower.abs()));
    // A NaN bound reaches anything.
    reach.partial_cmp(&least) != Some(std::cmp::Ordering::Less)
}

/// Speed indices by descending strength: the sum over outputs of each speed's bound range
/// (upper - lower) over that output's largest range over speeds (ties in speed order). Only
/// the order of the work depends on it, never the result.
fn strongest_first(bounds: &[Vec<Bound>], m: usize) -> Vec<usize> {
    let mut widest = vec![0.0_f64; m];
    for b in bounds {
        for (w, x) in widest.iter_mut().zip(b) {
            *w = w.max(x.upper - x.lower);
        }
    }
    let strength: Vec<f64> = bounds
        .iter()
        .map(|b| {
            b.iter()
                .zip(&widest)
                .filter(|(_, w)| w.is_finite() && **w > 0.0)
                .map(|(x, w)| (x.upper - x.lower) / w)
                .sum()
        })
        .collect();
    let mut order: Vec<usize> = (0..bounds.len()).collect();
    order.sort_by(|&a, &b| strength[b].total_cmp(&strength[a]).then(a.cmp(&b)));
    order
}

/// One speed's passage: speed m/s, time step s and steps.
#[derive(Debug, Clone, Copy)]
struct Speed {
    speed: f64,
    dt: f64,
    steps: usize,
}

/// One speed (train `train`, speed `speed` m/s): the outputs that could change the envelope
/// stored so far (`stored`, from other speeds and trains) or this speed's extremes over the outputs of each quantity of `groups`
/// that is `wanted`, evaluated; their extremes (`None` for those left out) and the speed's
/// [`SpeedPeaks`] over the wanted quantities.
fn evaluate(
    prep: &Prepared,
    at: Speed,
    (train, speed): (usize, f64),
    bounds: &[Bound],
    stored: &[Option<[Found; 2]>],
    groups: &[(Quantity, Vec<usize>)],
    wanted: &[bool],
) -> (Vec<Option<Extremes>>, SpeedPeaks) {
    let m = bounds.len();
    let groups: Vec<&Vec<usize>> = groups
        .iter()
        .zip(wanted)
        .filter(|(_, w)| **w)
        .map(|((_, g), _)| g)
        .collect();
    // Could change the envelope: no value stored yet, or a bound that reaches it.
    let mut chosen: Vec<bool> = (0..m)
        .map(|k| match &stored[k] {
            None => true,
            Some([max, min]) => {
                max.reachable(bounds[k].upper, train, speed, true)
                    || min.reachable(bounds[k].lower, train, speed, false)
            }
        })
        .collect();
    // The first guess at each quantity's extremes at this speed.
    for g in &groups {
        let top = g
            .iter()
            .map(|&k| bounds[k].upper)
            .fold(f64::NEG_INFINITY, f64::max);
        let bottom = g
            .iter()
            .map(|&k| bounds[k].lower)
            .fold(f64::INFINITY, f64::min);
        let reach = FIRST_GUESS * (top - bottom);
        for &k in g.iter() {
            let b = bounds[k];
            if !(b.upper < top - reach && b.lower > bottom + reach) {
                chosen[k] = true;
            }
        }
    }
    let run = |mask: &[bool]| {
        let (e, _) = prep.run_selected(at.speed, at.dt, at.steps, false, 0.0, Some(mask));
        e
    };
    let mut extremes = if chosen.iter().any(|&c| c) {
        run(&chosen)
    } else {
        vec![None; m]
    };
    // Then whatever could still reach the extremes found (a tie included: the first output
    // in list order keeps it, and one left out might come first).
    let mut more = vec![false; m];
    for g in &groups {
        let found = g.iter().filter_map(|&k| extremes[k]);
        let hi = found
            .clone()
            .map(|e| e.max.value)
            .fold(f64::NEG_INFINITY, f64::max);
        let lo = found.map(|e| e.min.value).fold(f64::INFINITY, f64::min);
        for &k in g.iter() {
            if extremes[k].is_none() && (bounds[k].upper >= hi || bounds[k].lower <= lo) {
                more[k] = true;
            }
        }
    }
    if more.iter().any(|&c| c) {
        for (e, r) in extremes.iter_mut().zip(run(&more)) {
            if r.is_some() {
                *e = r;
            }
        }
    }
    let mut kept: Vec<usize> = groups.iter().flat_map(|g| g.iter().copied()).collect();
    kept.sort_unstable();
    let peaks = speed_peaks(
        at.speed,
        kept.iter()
            .filter_map(|&k| extremes[k].as_ref().map(|e| (&prep.outputs[k], e))),
    );
    (extremes, peaks)
}
