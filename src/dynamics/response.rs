//! Moving-load response by modal superposition, the public face of the engine: one passage ([`passage_outputs`]: peaks and histories) and the parallel
//! speed sweep ([`sweep_outputs`]: peaks per speed, one governing history; [`sweep_envelope`]:
//! the envelope over speeds, with per speed only the extremes over positions of each quantity,
//! for long output lists) of a list of
//! [`Output`]s, with the per-point view of deflection and acceleration ([`PointPeak`],
//! [`passage`], [`sweep`]) that the rules and the report read. Damping and the solver
//! options live in `options`, the step loop in `kernel`, the load tables in `table`; nothing
//! here prints or reads files.

use super::beam::Beam;
use super::error::AnalysisError;
use super::kernel::{Prepared, prepare};
use super::loads::LoadTrain;
use super::modes::Modes;
use super::options::{Damping, SolverOptions};
use super::output::{
    Extremes, Output, Quantity, StaticExtremes, SweepExtreme, SweepExtremes, daf, envelope, larger,
    smaller,
};
use super::speeds::SpeedRange;
use super::statics::StaticPeak;
use rayon::prelude::*;

/// Peaks of the dynamic response at one evaluation point during one passage: the per-point
/// view of a point's deflection and acceleration outputs (see [`SweepResult::point_outputs`]),
/// kept for the rules and the report until they read the output list.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PointPeak {
    /// Evaluation point, m.
    pub x: f64,
    /// Peak |w|, m (with the static correction of the omitted modes when it is on).
    pub max_deflection: f64,
    /// Time of the peak |w|, s (t = 0 when the head enters at x = 0).
    pub max_deflection_time: f64,
    /// Head position at that time, m (beyond the beam during free vibration).
    pub max_deflection_head: f64,
    /// Peak |acceleration|, m/s² (the modal sum of the included modes, never corrected).
    pub max_acceleration: f64,
    pub max_acceleration_time: f64,
    pub max_acceleration_head: f64,
    /// Peak |w| of the exact quasi-static crawl of the same train, m.
    pub static_deflection: f64,
    /// Dynamic amplification factor max_deflection / static_deflection; 0 where the static
    /// deflection is zero (a point on a support), where the ratio is undefined (the output
    /// list gives `None` there, see [`super::output::daf`]).
    pub daf: f64,
}

impl PointPeak {
    fn from_outputs(
        x: f64,
        deflection: &Extremes,
        acceleration: &Extremes,
        reference: &StaticExtremes,
    ) -> Self {
        let (w, a) = (deflection.peak(), acceleration.peak());
        PointPeak {
            x,
            max_deflection: w.value.abs(),
            max_deflection_time: w.time,
            max_deflection_head: w.head,
            max_acceleration: a.value.abs(),
            max_acceleration_time: a.time,
            max_acceleration_head: a.head,
            static_deflection: reference.peak_abs(),
            daf: daf(deflection, reference).unwrap_or(0.0),
        }
    }
}

/// The outputs behind one point of the per-point view: indices into the output list.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct PointOutputs {
    pub deflection: usize,
    pub acceleration: usize,
}

/// The per-point view of an output list: each deflection output, in order, paired with the
/// first acceleration output at the same position not yet paired. Deflections without an
/// acceleration (and the other quantities) have no point.
pub fn point_outputs(outputs: &[Output]) -> Vec<PointOutputs> {
    let mut used = vec![false; outputs.len()];
    let mut pairs = vec![];
    for (d, o) in outputs.iter().enumerate() {
        if o.quantity != Quantity::Deflection {
            continue;
        }
        let partner = (0..outputs.len()).find(|&a| {
            !used[a] && outputs[a].quantity == Quantity::Acceleration && outputs[a].x == o.x
        });
        if let Some(a) = partner {
            used[a] = true;
            pairs.push(PointOutputs {
                deflection: d,
                acceleration: a,
            });
        }
    }
    pairs
}

/// Peaks of every output for one speed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SpeedResult {
    /// Speed, m/s.
    pub speed: f64,
    /// Signed extremes of each output of the sweep ([`SweepResult::outputs`]), in order.
    pub extremes: Vec<Extremes>,
    /// The per-point view, one per entry of [`SweepResult::point_outputs`].
    pub points: Vec<PointPeak>,
    /// Time step used, s.
    pub time_step: f64,
    /// Number of time steps.
    pub steps: usize,
}

/// Full time histories of one passage.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Passage {
    /// Speed, m/s.
    pub speed: f64,
    /// Time step, s.
    pub time_step: f64,
    /// Times, s, from 0 (head enters) to the end of the free-vibration record.
    pub times: Vec<f64>,
    /// The outputs evaluated.
    pub outputs: Vec<Output>,
    /// Signed extremes of each output, in order.
    pub extremes: Vec<Extremes>,
    /// History of each output, `[output][step]`, except the outputs of the per-point view,
    /// whose histories live (once) in `deflection` and `acceleration` and are empty here: read
    /// any output's history with [`Passage::history`].
    pub histories: Vec<Vec<f64>>,
    /// The outputs behind each point of the per-point view.
    pub point_outputs: Vec<PointOutputs>,
    /// Evaluation points of the per-point view, m.
    pub points: Vec<f64>,
    /// Deflection w, m, downward positive: `deflection[point][step]`.
    pub deflection: Vec<Vec<f64>>,
    /// Acceleration, m/s²: `acceleration[point][step]`.
    pub acceleration: Vec<Vec<f64>>,
    pub peaks: Vec<PointPeak>,
}

impl Passage {
    /// The history of output `k` (index into [`Passage::outputs`]); empty when k is out of
    /// range.
    pub fn history(&self, k: usize) -> &[f64] {
        for (j, p) in self.point_outputs.iter().enumerate() {
            if p.deflection == k {
                return &self.deflection[j];
            }
            if p.acceleration == k {
                return &self.acceleration[j];
            }
        }
        match self.histories.get(k) {
            Some(h) => h,
            None => &[],
        }
    }
}

/// Peaks at every speed plus the full history at the governing speed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SweepResult {
    /// The outputs evaluated at every speed.
    pub outputs: Vec<Output>,
    /// The outputs behind each point of the per-point view ([`SpeedResult::points`]).
    pub point_outputs: Vec<PointOutputs>,
    /// The exact quasi-static crawl of each static-type output (`None` for acceleration): the
    /// DAF references.
    pub statics: Vec<Option<StaticExtremes>>,
    pub speeds: Vec<SpeedResult>,
    /// History at the speed with the largest peak |deflection| over all deflection outputs
    /// (over all outputs when there is none).
    pub governing: Passage,
    /// Index into `speeds` of the governing speed.
    pub governing_index: usize,
    /// How the time step and the record length were chosen, in words.
    pub time_step_rule: String,
    /// The exact quasi-static envelope at each point of the per-point view (the DAF
    /// denominators).
    pub static_peaks: Vec<StaticPeak>,
    /// Number of modes superposed.
    pub mode_count: usize,
}

impl SweepResult {
    /// Signed maximum and minimum of output `k` over every speed, each with its speed, time
    /// and head position. `None` when k is out of range or there are no speeds.
    pub fn envelope(&self, k: usize) -> Option<SweepExtremes> {
        if k >= self.outputs.len() {
            return None;
        }
        envelope(self.speeds.iter().map(|s| (s.speed, &s.extremes[k])))
    }

    /// DAF of output `k` at speed index `i`: `None` for an output without a static reference
    /// (acceleration), where that reference is zero (a deflection on a support), or out of
    /// range.
    pub fn daf(&self, i: usize, k: usize) -> Option<f64> {
        let reference = self.statics.get(k)?.as_ref()?;
        daf(self.speeds.get(i)?.extremes.get(k)?, reference)
    }
}

impl Prepared {
    fn point_view(&self, pairs: &[PointOutputs], extremes: &[Extremes]) -> Vec<PointPeak> {
        pairs
            .iter()
            .map(|p| {
                let reference = self.statics[p.deflection]
                    .as_ref()
                    .expect("a deflection output has a static reference");
                PointPeak::from_outputs(
                    self.outputs[p.deflection].x,
                    &extremes[p.deflection],
                    &extremes[p.acceleration],
                    reference,
                )
            })
            .collect()
    }

    fn passage(&self, speed: f64, options: &SolverOptions) -> Result<Passage, AnalysisError> {
        let (dt, steps) = self.steps(speed, options)?;
        let values = self.record_values(steps);
        if values > options.max_record_values {
            return Err(AnalysisError::RecordTooLong {
                speed,
                values,
                limit: options.max_record_values,
            });
        }
        let (extremes, mut histories) = self.run(speed, dt, steps, true);
        let pairs = point_outputs(&self.outputs);
        let peaks = self.point_view(&pairs, &extremes);
        let mut deflection = Vec::with_capacity(pairs.len());
        let mut acceleration = Vec::with_capacity(pairs.len());
        for p in &pairs {
            deflection.push(std::mem::take(&mut histories[p.deflection]));
            acceleration.push(std::mem::take(&mut histories[p.acceleration]));
        }
        Ok(Passage {
            speed,
            time_step: dt,
            times: (0..=steps).map(|i| i as f64 * dt).collect(),
            outputs: self.outputs.clone(),
            extremes,
            histories,
            points: pairs.iter().map(|p| self.outputs[p.deflection].x).collect(),
            point_outputs: pairs,
            deflection,
            acceleration,
            peaks,
        })
    }
}

/// The response to one passage of `train` at `speed` (m/s) of every output in `outputs`
/// (positions on supports allowed): histories and signed extremes, by superposition of the
/// given modes with each modal equation integrated piecewise-exactly (Nigam and Jennings
/// 1969), the static-type outputs corrected by the quasi-static remainder of the omitted modes
/// unless [`SolverOptions::static_correction`] is off (accelerations are never corrected).
pub fn passage_outputs(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    outputs: &[Output],
    speed: f64,
    options: &SolverOptions,
) -> Result<Passage, AnalysisError> {
    let prep = prepare(beam, modes, damping, train, outputs, options)?;
    prep.passage(speed, options)
}

/// [`passage_outputs`] of the deflection and the acceleration at each of `points` (m), with
/// the per-point view filled; DAF against the exact quasi-static crawl.
pub fn passage(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    points: &[f64],
    speed: f64,
    options: &SolverOptions,
) -> Result<Passage, AnalysisError> {
    let outputs = Output::at_points(points);
    passage_outputs(beam, modes, damping, train, &outputs, speed, options)
}

/// Peaks of the deflection and the acceleration at each of `points` (m) at every speed in
/// `speeds` (m/s), evaluated in parallel, plus the full history at the governing speed
/// (largest peak |w| over all points): [`sweep_outputs`] of [`Output::at_points`]. Memory does
/// not grow with the number of speeds beyond one `SpeedResult` each.
pub fn sweep(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    points: &[f64],
    speeds: &[f64],
    options: &SolverOptions,
) -> Result<SweepResult, AnalysisError> {
    sweep_with_progress(beam, modes, damping, train, points, speeds, options, &|| {})
}

/// [`sweep`], calling `done` once after each speed (from worker threads, in no particular
/// order), so that a caller can show progress. The engine itself prints nothing.
#[allow(clippy::too_many_arguments)]
pub fn sweep_with_progress(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    points: &[f64],
    speeds: &[f64],
    options: &SolverOptions,
    done: &(dyn Fn() + Sync),
) -> Result<SweepResult, AnalysisError> {
    let outputs = Output::at_points(points);
    sweep_outputs_with_progress(beam, modes, damping, train, &outputs, speeds, options, done)
}

/// Signed extremes of every output in `outputs` (positions on supports allowed) at every
/// speed in `speeds` (m/s), evaluated in parallel, plus the full history of every output at
/// the governing speed (largest peak |deflection| over the deflection outputs, over all
/// outputs when there is none). Keeps peaks, never a history per speed.
pub fn sweep_outputs(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    outputs: &[Output],
    speeds: &[f64],
    options: &SolverOptions,
) -> Result<SweepResult, AnalysisError> {
    sweep_outputs_with_progress(
        beam,
        modes,
        damping,
        train,
        outputs,
        speeds,
        options,
        &|| {},
    )
}

/// The engine prepared for a sweep over `speeds` (one load table serves every speed), every
/// speed's step count checked first so that a bad speed fails before any work.
fn prepare_sweep(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    outputs: &[Output],
    speeds: &[f64],
    options: &SolverOptions,
) -> Result<Prepared, AnalysisError> {
    if speeds.is_empty() {
        return Err(AnalysisError::NoSpeeds);
    }
    let prep = prepare(beam, modes, damping, train, outputs, options)?;
    for &v in speeds {
        prep.steps(v, options)?;
    }
    Ok(prep)
}

/// [`sweep_outputs`], calling `done` once after each speed (from worker threads, in no
/// particular order).
#[allow(clippy::too_many_arguments)]
pub fn sweep_outputs_with_progress(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    outputs: &[Output],
    speeds: &[f64],
    options: &SolverOptions,
    done: &(dyn Fn() + Sync),
) -> Result<SweepResult, AnalysisError> {
    let prep = prepare_sweep(beam, modes, damping, train, outputs, speeds, options)?;
    let pairs = point_outputs(outputs);
    let results: Vec<SpeedResult> = speeds
        .par_iter()
        .map(|&speed| {
            let (dt, steps) = prep.steps(speed, options)?;
            let (extremes, _) = prep.run(speed, dt, steps, false);
            let points = prep.point_view(&pairs, &extremes);
            done();
            Ok(SpeedResult {
                speed,
                extremes,
                points,
                time_step: dt,
                steps,
            })
        })
        .collect::<Result<_, AnalysisError>>()?;
    let deflections: Vec<usize> = (0..outputs.len())
        .filter(|&k| outputs[k].quantity == Quantity::Deflection)
        .collect();
    let governs: Vec<usize> = if deflections.is_empty() {
        (0..outputs.len()).collect()
    } else {
        deflections
    };
    let worst = |r: &SpeedResult| {
        governs
            .iter()
            .map(|&k| r.extremes[k].peak_abs())
            .fold(0.0, f64::max)
    };
    let governing_index = (0..results.len())
        .max_by(|&a, &b| worst(&results[a]).total_cmp(&worst(&results[b])))
        .unwrap_or(0);
    let governing = prep.passage(results[governing_index].speed, options)?;
    let static_peaks = pairs
        .iter()
        .map(|p| {
            let s = prep.statics[p.deflection].expect("a deflection output has a static reference");
            let peak = s.peak();
            StaticPeak {
                x: outputs[p.deflection].x,
                max_deflection: peak.value.abs(),
                signed_deflection: peak.value,
                head_position: peak.head,
            }
        })
        .collect();
    Ok(SweepResult {
        outputs: outputs.to_vec(),
        point_outputs: pairs,
        statics: prep.statics.clone(),
        speeds: results,
        governing,
        governing_index,
        time_step_rule: prep.rule(options),
        static_peaks,
        mode_count: modes.len(),
    })
}

/// Signed extremes of every output of a sweep over all its speeds, without the per-speed
/// table: what [`sweep_envelope`] returns.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SweepEnvelope {
    /// The outputs evaluated.
    pub outputs: Vec<Output>,
    /// Signed maximum and minimum of each output over every speed, in output order.
    pub extremes: Vec<SweepExtremes>,
    /// The exact quasi-static crawl of each static-type output (`None` for acceleration).
    pub statics: Vec<Option<StaticExtremes>>,
    /// Number of modes superposed.
    pub mode_count: usize,
    /// One entry per speed, in the order of `speeds`: per quantity, the extremes over every
    /// output of that quantity at that speed ([`SpeedPeaks`]). Envelopes over positions, never
    /// a value per output and speed.
    pub per_speed: Vec<SpeedPeaks>,
}

/// The extremes over positions of every quantity of a sweep's output list at one speed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SpeedPeaks {
    /// Speed, m/s.
    pub speed: f64,
    /// One per quantity of the output list, in the order the quantities first appear in it.
    pub quantities: Vec<QuantityPeaks>,
}

/// Signed maximum and minimum over every output of one quantity (over positions and time) at
/// one speed, each with the position giving it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct QuantityPeaks {
    pub quantity: Quantity,
    /// The largest signed value over the outputs of the quantity (the first output, in list
    /// order, on a tie).
    pub max: PlacedExtreme,
    /// The smallest signed value, likewise.
    pub min: PlacedExtreme,
}

impl QuantityPeaks {
    /// The extreme of larger magnitude (the maximum when both are equal), signed.
    pub fn peak(&self) -> PlacedExtreme {
        if self.max.value >= -self.min.value {
            self.max
        } else {
            self.min
        }
    }
}

/// One signed extreme at one speed with the position where it occurs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PlacedExtreme {
    /// Signed value, SI units of the quantity.
    pub value: f64,
    /// Position of the output giving it, m.
    pub x: f64,
    /// Time within the passage, s.
    pub time: f64,
    /// Head position at that time, m.
    pub head: f64,
}

/// Per quantity, the extremes over its outputs of one speed's `extremes` (pairs of an output
/// and its extremes, in output order; the first output on a tie), the quantities in the order
/// they first appear.
pub(crate) fn speed_peaks<'a>(
    speed: f64,
    extremes: impl IntoIterator<Item = (&'a Output, &'a Extremes)>,
) -> SpeedPeaks {
    let mut quantities: Vec<QuantityPeaks> = vec![];
    for (o, e) in extremes {
        let at = |x: &super::output::Extreme| PlacedExtreme {
            value: x.value,
            x: o.x,
            time: x.time,
            head: x.head,
        };
        match quantities.iter_mut().find(|q| q.quantity == o.quantity) {
            None => quantities.push(QuantityPeaks {
                quantity: o.quantity,
                max: at(&e.max),
                min: at(&e.min),
            }),
            Some(q) => {
                q.max = larger(q.max, at(&e.max), |p| p.value);
                q.min = smaller(q.min, at(&e.min), |p| p.value);
            }
        }
    }
    SpeedPeaks { speed, quantities }
}

/// How [`sweep_envelope`] evaluates.
#[derive(Debug, Clone, PartialEq)]
pub struct EnvelopeOptions {
    /// The quantities whose extremes over the outputs are kept per speed
    /// ([`SweepEnvelope::per_speed`]); the others are left out of it.
    pub per_speed: Vec<Quantity>,
    /// When set, the per-speed extremes are read only as the largest magnitude over each of
    /// these ranges of speeds ([`SpeedRange::contains`]) and over every train, as a check over
    /// a speed range reads them: a speed and train whose bound cannot reach the largest
    /// magnitude found in its ranges keeps no entry for that quantity, and a speed outside
    /// every range none (with `bounds` only).
    pub per_speed_ranges: Option<Vec<SpeedRange>>,
    /// Evaluate an output at a speed only where its bound could change the envelope or the
    /// per-speed extremes ([`super::bounds`]): the same result, to the bit, at a fraction of the
    /// work. Off: every output at every speed (the reference the tests compare it with).
    pub bounds: bool,
}

impl EnvelopeOptions {
    /// Every quantity per speed, with the bounds.
    pub fn all_per_speed() -> Self {
        EnvelopeOptions {
            per_speed: vec![
                Quantity::Deflection,
                Quantity::Acceleration,
                Quantity::BendingMoment,
                Quantity::Shear,
                Quantity::Rotation,
                Quantity::Reaction,
            ],
            per_speed_ranges: None,
            bounds: true,
        }
    }
}

/// One extreme over speeds and trains, with the index of the train giving it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TrainExtreme {
    pub extreme: SweepExtreme,
    pub train: usize,
}

/// The envelope of one output list over speeds and several trains ([`sweep_envelope_trains`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TrainsEnvelope {
    /// The outputs evaluated.
    pub outputs: Vec<Output>,
    /// Per output, [maximum, minimum] over every speed and train (the first train, then the
    /// first speed, on a tie).
    pub extremes: Vec<[TrainExtreme; 2]>,
    /// Per train, the exact quasi-static crawl of each static-type output (`None` for
    /// acceleration).
    pub statics: Vec<Vec<Option<StaticExtremes>>>,
    /// Per speed (in the order of `speeds`), per train: the extremes over the outputs of each
    /// quantity kept per speed ([`EnvelopeOptions`]; a quantity with no entry there under
    /// [`EnvelopeOptions::per_speed_ranges`] is left out).
    pub per_speed: Vec<Vec<SpeedPeaks>>,
}

/// [`sweep_envelope`] of every train of `trains` in turn, merged over trains: with
/// `envelope.bounds` each train's outputs are evaluated only where they could change the
/// envelope of the trains before it and its own (the same result as evaluating every output of
/// every train at every speed, to the bit; [`super::bounds`]). Only one train's tables are held
/// at a time. Calls `done` once per speed and train. `speeds` ascend; on a tie the earlier
/// train, then the lower speed, keeps an extreme.
///
/// With `earlier`, the envelope of the same outputs and trains over other speeds (with
/// `envelope.bounds` only), the result's extremes are those over both sets of speeds, and
/// whatever cannot beat what `earlier` holds is not evaluated: an output whose bound lies
/// within its earlier extremes, and under [`EnvelopeOptions::per_speed_ranges`] a per-speed
/// entry whose bound cannot reach the peak `earlier` found in its ranges (which then keeps no
/// entry, as such a speed of a single sweep over both sets keeps none). The per-speed entries
/// are this call's speeds only.
#[allow(clippy::too_many_arguments)]
pub fn sweep_envelope_trains(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    trains: &[&LoadTrain],
    outputs: &[Output],
    speeds: &[f64],
    options: &SolverOptions,
    envelope: &EnvelopeOptions,
    earlier: Option<super::bounds::Earlier<'_>>,
    done: &(dyn Fn() + Sync),
) -> Result<TrainsEnvelope, AnalysisError> {
    let mut statics = vec![];
    let mut by_train: Vec<Vec<SpeedPeaks>> = vec![];
    let extremes = if envelope.bounds {
        let ranges = envelope.per_speed_ranges.as_ref().map_or(0, Vec::len);
        let kept = envelope.per_speed.len();
        let mut carry = match &earlier {
            Some(e) if e.extremes.len() == outputs.len() => {
                super::bounds::Carry::earlier(e, envelope)
            }
            _ => super::bounds::Carry::new(outputs.len(), kept, ranges),
        };
        for (t, train) in trains.iter().enumerate() {
            let prep = prepare_sweep(beam, modes, damping, train, outputs, speeds, options)?;
            let per =
                super::bounds::envelope(&prep, t, speeds, options, envelope, &mut carry, done)?;
            statics.push(prep.statics.clone());
            by_train.push(per);
        }
        carry.extremes().ok_or(AnalysisError::NoSpeeds)?
    } else {
        let mut best: Option<Vec<[TrainExtreme; 2]>> = None;
        for (t, train) in trains.iter().enumerate() {
            let env = sweep_envelope(
                beam, modes, damping, train, outputs, speeds, options, envelope, done,
            )?;
            let here = env
                .extremes
                .iter()
                .map(|e| [e.max, e.min].map(|extreme| TrainExtreme { extreme, train: t }));
            // An earlier train keeps a tie.
            best = Some(match best {
                None => here.collect(),
                Some(b) => b
                    .into_iter()
                    .zip(here)
                    .map(|([a, c], [x, y])| {
                        [
                            larger(a, x, |e| e.extreme.value),
                            smaller(c, y, |e| e.extreme.value),
                        ]
                    })
                    .collect(),
            });
            statics.push(env.statics);
            by_train.push(env.per_speed);
        }
        best.ok_or(AnalysisError::NoSpeeds)?
    };
    let per_speed = (0..speeds.len())
        .map(|i| by_train.iter().map(|p| p[i].clone()).collect())
        .collect();
    Ok(TrainsEnvelope {
        outputs: outputs.to_vec(),
        extremes,
        statics,
        per_speed,
    })
}

/// The envelope over speeds ([`SweepExtremes`]) of every output in `outputs` (positions on
/// supports allowed) at every speed in `speeds` (m/s), evaluated in parallel like
/// [`sweep_outputs`] and with the same numbers, but folded as it goes: memory holds one
/// extremes list per speed at most, never a history. For long output lists over many speeds
/// (the envelope along the deck). The first speed wins a tie. Also keeps, per speed, the
/// extremes over positions of each quantity of `envelope.per_speed` ([`SpeedPeaks`]: a few
/// numbers per speed, whatever the number of outputs). With `envelope.bounds`, an output is
/// evaluated at a speed only where it could change either ([`super::bounds`]), with the same
/// result. Calls `done` once after each speed.
#[allow(clippy::too_many_arguments)]
pub fn sweep_envelope(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    outputs: &[Output],
    speeds: &[f64],
    options: &SolverOptions,
    envelope: &EnvelopeOptions,
    done: &(dyn Fn() + Sync),
) -> Result<SweepEnvelope, AnalysisError> {
    let prep = prepare_sweep(beam, modes, damping, train, outputs, speeds, options)?;
    let keep = &envelope.per_speed;
    let (extremes, per_speed) = if envelope.bounds {
        let ranges = envelope.per_speed_ranges.as_ref().map_or(0, Vec::len);
        let mut carry = super::bounds::Carry::new(outputs.len(), keep.len(), ranges);
        let per_speed =
            super::bounds::envelope(&prep, 0, speeds, options, envelope, &mut carry, done)?;
        let extremes = carry
            .extremes()
            .ok_or(AnalysisError::NoSpeeds)?
            .into_iter()
            .map(|[max, min]| SweepExtremes {
                max: max.extreme,
                min: min.extreme,
            })
            .collect();
        (extremes, per_speed)
    } else {
        let merge = |a: Vec<SweepExtremes>, b: Vec<SweepExtremes>| -> Vec<SweepExtremes> {
            a.into_iter()
                .zip(b)
                .map(|(a, b)| SweepExtremes {
                    max: larger(a.max, b.max, |e| e.value),
                    min: smaller(a.min, b.min, |e| e.value),
                })
                .collect()
        };
        // rayon's reduce combines neighbours in speed order, so the first speed keeps a tie
        // and the per-speed peaks stay in speed order.
        speeds
            .par_iter()
            .map(|&speed| {
                let (dt, steps) = prep.steps(speed, options)?;
                let (extremes, _) = prep.run(speed, dt, steps, false);
                done();
                let kept = outputs
                    .iter()
                    .zip(&extremes)
                    .filter(|(o, _)| keep.contains(&o.quantity));
                let peaks = speed_peaks(speed, kept);
                Ok((
                    extremes
                        .iter()
                        .map(|e| SweepExtremes {
                            max: SweepExtreme::at(speed, &e.max),
                            min: SweepExtreme::at(speed, &e.min),
                        })
                        .collect::<Vec<_>>(),
                    vec![peaks],
                ))
            })
            .try_reduce_with(|(a, mut pa), (b, pb)| {
                pa.extend(pb);
                Ok((merge(a, b), pa))
            })
            .unwrap_or(Err(AnalysisError::NoSpeeds))?
    };
    Ok(SweepEnvelope {
        outputs: outputs.to_vec(),
        extremes,
        statics: prep.statics.clone(),
        mode_count: modes.len(),
        per_speed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::output::Output;
    use crate::dynamics::{ModeSelection, Span, compute_modes};

    fn setup() -> (Beam, Modes, LoadTrain) {
        let s = Span {
            length: 20.0,
            ei: 4e10,
            mass: 12e3,
        };
        let beam = Beam { spans: vec![s, s] };
        let modes = compute_modes(&beam, &ModeSelection::Count(3)).unwrap();
        (beam, modes, LoadTrain::cars("t", 3, 20.0, 500e3, 2))
    }

    #[test]
    fn per_mode_damping_repeats_the_last_ratio() {
        let d = Damping::PerMode(vec![0.01, 0.03]);
        assert_eq!(d.ratios(4).unwrap(), vec![0.01, 0.03, 0.03, 0.03]);
        assert_eq!(
            Damping::PerMode(vec![]).ratios(2),
            Err(AnalysisError::EmptyDamping)
        );
        assert_eq!(
            Damping::Uniform(-0.1).ratios(1),
            Err(AnalysisError::InvalidDamping {
                mode: 0,
                ratio: -0.1
            })
        );
    }

    #[test]
    fn bad_inputs_are_errors_with_their_values() {
        let (beam, modes, train) = setup();
        let z = Damping::Uniform(0.02);
        let o = SolverOptions::default();
        let run = |pts: &[f64], v: f64, t: &LoadTrain, o: &SolverOptions| {
            passage(&beam, &modes, &z, t, pts, v, o).err()
        };
        assert_eq!(
            run(&[41.0], 50.0, &train, &o),
            Some(AnalysisError::PointOutsideBeam {
                x: 41.0,
                length: 40.0
            })
        );
        // Supports are positions like any other (see `outputs_on_supports_are_zero_...`).
        assert_eq!(run(&[20.0], 50.0, &train, &o), None);
        assert_eq!(run(&[], 50.0, &train, &o), Some(AnalysisError::NoPoints));
        assert_eq!(
            run(&[10.0], 0.0, &train, &o),
            Some(AnalysisError::InvalidSpeed { speed: 0.0 })
        );
        assert_eq!(
            run(&[10.0], 50.0, &LoadTrain::default(), &o),
            Some(AnalysisError::EmptyTrain)
        );
        let tiny = SolverOptions {
            max_steps: 10,
            ..SolverOptions::default()
        };
        assert!(matches!(
            run(&[10.0], 50.0, &train, &tiny),
            Some(AnalysisError::TooManySteps { limit: 10, .. })
        ));
        let short = SolverOptions {
            max_record_values: 100,
            ..SolverOptions::default()
        };
        assert!(matches!(
            run(&[10.0], 50.0, &train, &short),
            Some(AnalysisError::RecordTooLong { limit: 100, .. })
        ));
        let neg = SolverOptions {
            time_step: Some(-1.0),
            ..SolverOptions::default()
        };
        assert!(matches!(
            run(&[10.0], 50.0, &train, &neg),
            Some(AnalysisError::InvalidOption {
                name: "time_step",
                ..
            })
        ));
        // A force 1e7 m behind the head: the load table would need 2.4e8 rows; refused by its
        // size, before any of it is built, not as a bad spacing.
        let mut far = train.clone();
        far.forces.push(crate::dynamics::PointForce {
            offset: 1e7,
            force: 1e5,
        });
        let start = std::time::Instant::now();
        match run(&[10.0], 50.0, &far, &o) {
            Some(AnalysisError::LoadTableTooLarge {
                rows,
                modes: 3,
                spacing,
                bytes,
                limit,
            }) => {
                assert_eq!(limit, 512 << 20);
                assert!(bytes > limit && rows as f64 >= (40.0 + 1e7) / spacing);
            }
            other => panic!("expected LoadTableTooLarge, got {other:?}"),
        }
        assert!(start.elapsed().as_secs_f64() < 1.0);
        let small = SolverOptions {
            max_table_bytes: 1000,
            ..SolverOptions::default()
        };
        assert!(matches!(
            run(&[10.0], 50.0, &train, &small),
            Some(AnalysisError::LoadTableTooLarge { limit: 1000, .. })
        ));
        assert_eq!(
            sweep(&beam, &modes, &z, &train, &[10.0], &[], &o).err(),
            Some(AnalysisError::NoSpeeds)
        );
        let other = Beam {
            spans: vec![beam.spans[0]],
        };
        assert_eq!(
            passage(&other, &modes, &z, &train, &[10.0], 50.0, &o).err(),
            Some(AnalysisError::ModesDoNotMatchBeam {
                modes_length: 40.0,
                beam_length: 20.0
            })
        );
    }

    #[test]
    fn time_step_and_record_follow_the_stated_rule() {
        let (beam, modes, train) = setup();
        let o = SolverOptions::default();
        let z = Damping::Uniform(0.02);
        let slow = passage(&beam, &modes, &z, &train, &[10.0], 20.0, &o).unwrap();
        let f_max = modes.frequencies_hz[2];
        assert!((slow.time_step - 1.0 / (20.0 * f_max)).abs() < 1e-15);
        let t_end = (40.0 + train.length()) / 20.0 + 5.0 / modes.frequencies_hz[0];
        let last = *slow.times.last().unwrap();
        assert!(last >= t_end && last < t_end + slow.time_step);
        // Fast enough that the passage rule governs: 100 steps over a 20 m span.
        let fast = passage(&beam, &modes, &z, &train, &[10.0], 400.0, &o).unwrap();
        assert!((fast.time_step - 20.0 / 400.0 / 100.0).abs() < 1e-15);
        // With unequal spans the shortest one sets the step (not the total length, which
        // would give 100 / n steps per span), here 10 m of 10 + 30 m.
        let (short, long) = (
            Span {
                length: 10.0,
                ..beam.spans[0]
            },
            Span {
                length: 30.0,
                ..beam.spans[0]
            },
        );
        let uneven = Beam {
            spans: vec![short, long],
        };
        let m2 = compute_modes(&uneven, &ModeSelection::Count(3)).unwrap();
        let f2 = m2.frequencies_hz[2];
        let v = 2.0 * 10.0 * 20.0 * f2;
        let p = passage(&uneven, &m2, &z, &train, &[25.0], v, &o).unwrap();
        assert!((p.time_step - 10.0 / v / 100.0).abs() < 1e-15);
        assert!(p.time_step < 1.0 / (20.0 * f2));
        let r = sweep(&beam, &modes, &z, &train, &[10.0], &[20.0, 400.0], &o).unwrap();
        assert!(r.time_step_rule.contains("12 x f_max"));
        assert!(r.time_step_rule.contains("20 x f_b"));
        assert!(r.time_step_rule.contains(&format!("{:.4} Hz", f_max)));
        // Modes above the band (max(30 Hz, 1.5 f1, f3)): 12 samples per period of the highest
        // govern, or 20 of the highest mode within the band, whichever is shorter.
        let many = compute_modes(&beam, &ModeSelection::Count(20)).unwrap();
        let f = &many.frequencies_hz;
        let top = 30.0_f64.max(1.5 * f[0]).max(f[2]);
        let f_band = f.iter().copied().filter(|&x| x <= top).fold(0.0, f64::max);
        assert!(f[19] > top && f_band < f[19]);
        let p = passage(&beam, &many, &z, &train, &[10.0], 20.0, &o).unwrap();
        let expected = (1.0 / (12.0 * f[19])).min(1.0 / (20.0 * f_band));
        assert!((p.time_step - expected).abs() < 1e-15 * expected.max(1.0));
        assert!(p.time_step > 1.0 / (20.0 * f[19]));
    }

    #[test]
    fn sweep_keeps_peaks_and_the_governing_history() {
        let (beam, modes, train) = setup();
        let z = Damping::Uniform(0.02);
        let o = SolverOptions::default();
        let pts = beam.midspans();
        let speeds: Vec<f64> = (10..=60).step_by(5).map(|v| v as f64).collect();
        let r = sweep(&beam, &modes, &z, &train, &pts, &speeds, &o).unwrap();
        assert_eq!(r.speeds.len(), speeds.len());
        let worst = |s: &SpeedResult| {
            s.points
                .iter()
                .map(|p| p.max_deflection)
                .fold(0.0, f64::max)
        };
        let g = &r.speeds[r.governing_index];
        assert!(r.speeds.iter().all(|s| worst(s) <= worst(g)));
        assert_eq!(r.governing.speed, g.speed);
        assert_eq!(r.governing.peaks, g.points);
        for s in &r.speeds {
            let single = passage(&beam, &modes, &z, &train, &pts, s.speed, &o).unwrap();
            assert_eq!(single.peaks, s.points);
        }
        // The recorded history reproduces its peaks, at the stated time and head position.
        let p = &r.governing.peaks[0];
        let i = (p.max_deflection_time / r.governing.time_step).round() as usize;
        assert_eq!(r.governing.deflection[0][i].abs(), p.max_deflection);
        assert!((p.max_deflection_head - r.governing.speed * p.max_deflection_time).abs() < 1e-9);
        assert!((p.daf - p.max_deflection / p.static_deflection).abs() < 1e-15);
        // Results serialise for the report and JSON layers.
        let json = serde_json::to_value(&r).unwrap();
        assert_eq!(
            json["speeds"].as_array().map(|a| a.len()),
            Some(speeds.len())
        );
        assert_eq!(
            json["governing"]["peaks"][0]["max_deflection"],
            p.max_deflection
        );
    }

    /// On a support of a continuous beam every mode shape and the deflection influence line
    /// vanish (the FE mesh has a node there with w = 0), so the deflection and the
    /// acceleration there are exactly zero at every step, and the DAF is undefined: `None` in
    /// the output list, 0 in the per-point view, never NaN.
    #[test]
    fn outputs_on_supports_are_zero_and_have_no_daf() {
        let (beam, modes, train) = setup();
        let z = Damping::Uniform(0.02);
        let o = SolverOptions::default();
        let outputs = [
            Output::deflection(0.0),
            Output::deflection(20.0),
            Output::acceleration(20.0),
            Output::deflection(40.0),
            Output::deflection(10.0),
        ];
        let r = sweep_outputs(&beam, &modes, &z, &train, &outputs, &[30.0, 50.0], &o).unwrap();
        for (i, s) in r.speeds.iter().enumerate() {
            for k in 0..4 {
                assert_eq!(s.extremes[k].max.value, 0.0, "output {k}");
                assert_eq!(s.extremes[k].min.value, 0.0, "output {k}");
            }
            assert_eq!(r.daf(i, 0), None);
            assert_eq!(r.daf(i, 1), None);
            assert_eq!(r.daf(i, 2), None);
            let d = r.daf(i, 4).unwrap();
            assert!(d.is_finite() && d > 0.9, "DAF at mid-span {d}");
        }
        assert_eq!(r.statics[2], None);
        assert_eq!(r.statics[1].unwrap().peak_abs(), 0.0);
        // The per-point view pairs the deflection and acceleration at 20 m.
        assert_eq!(
            r.point_outputs,
            vec![PointOutputs {
                deflection: 1,
                acceleration: 2
            }]
        );
        let p = r.speeds[0].points[0];
        assert_eq!((p.x, p.max_deflection, p.daf), (20.0, 0.0, 0.0));
        // The history of an output outside the per-point view is kept and reproduces it.
        let g = &r.governing;
        let h = g.history(4);
        let e = g.extremes[4];
        assert_eq!(h[(e.max.time / g.time_step).round() as usize], e.max.value);
        assert_eq!(h[(e.min.time / g.time_step).round() as usize], e.min.value);
        assert!(h.iter().all(|&v| v <= e.max.value && v >= e.min.value));
        assert_eq!(g.history(1), &g.deflection[0][..]);
        assert!(g.history(9).is_empty());
    }

    /// The output list is data: the same quantities in another order give bit-identical
    /// extremes, and the per-point view equals that of [`sweep`] at the same points.
    #[test]
    fn output_order_does_not_change_a_number() {
        let (beam, modes, train) = setup();
        let z = Damping::Uniform(0.02);
        let o = SolverOptions::default();
        let pts = [10.0, 31.0];
        let speeds = [25.0, 45.0];
        let legacy = sweep(&beam, &modes, &z, &train, &pts, &speeds, &o).unwrap();
        let outputs = [
            Output::acceleration(31.0),
            Output::deflection(10.0),
            Output::acceleration(10.0),
            Output::deflection(31.0),
        ];
        let r = sweep_outputs(&beam, &modes, &z, &train, &outputs, &speeds, &o).unwrap();
        // at_points order: w(10), a(10), w(31), a(31).
        let map = [3, 0, 1, 2];
        for (a, b) in legacy.speeds.iter().zip(&r.speeds) {
            for (k, &m) in map.iter().enumerate() {
                assert_eq!(b.extremes[k], a.extremes[m]);
            }
            assert_eq!(a.points, b.points);
        }
        assert_eq!(legacy.static_peaks, r.static_peaks);
        // Signed extremes: downward forces at mid-span deflect mostly downward.
        let e = r.envelope(1).unwrap();
        assert!(e.max.value > 0.0 && e.max.value > -e.min.value);
        let best = r
            .speeds
            .iter()
            .map(|s| s.extremes[1].max.value)
            .fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(e.max.value, best);
        assert!((e.max.head - e.max.speed * e.max.time).abs() < 1e-9);
        assert_eq!(r.envelope(4), None);
    }

    /// A single force crawling over a simple span (alpha = v / (2 l f1) = 0.007): the end
    /// rotation, completed by the static correction of the omitted modes, follows the static
    /// closed form PL²/(9 sqrt(3) EI) (largest end rotation over force positions; see
    /// `statics::tests::end_rotation_of_a_simple_span`) to within the dynamic part of a slow
    /// passage (0.5 % allowed), with DAF 1 to the same tolerance, and the right end rotates
    /// the other way.
    #[test]
    fn a_crawling_force_gives_the_static_end_rotation() {
        let s = Span {
            length: 20.0,
            ei: 4e10,
            mass: 12e3,
        };
        let beam = Beam { spans: vec![s] };
        let modes = compute_modes(&beam, &ModeSelection::Count(3)).unwrap();
        let p = 1e5;
        let train = LoadTrain::single("p", p);
        let outputs = [Output::rotation(0.0), Output::rotation(20.0)];
        let z = Damping::Uniform(0.02);
        let r = sweep_outputs(
            &beam,
            &modes,
            &z,
            &train,
            &outputs,
            &[2.0],
            &SolverOptions::default(),
        )
        .unwrap();
        let top = p * 400.0 / (9.0 * 3.0_f64.sqrt() * 4e10);
        let left = r.speeds[0].extremes[0];
        assert!(
            (left.max.value / top - 1.0).abs() < 5e-3,
            "{}",
            left.max.value / top
        );
        assert!((left.max.head - 20.0 * (1.0 - 1.0 / 3.0_f64.sqrt())).abs() < 0.5);
        assert!((r.daf(0, 0).unwrap() - 1.0).abs() < 5e-3);
        let right = r.speeds[0].extremes[1];
        assert!((right.min.value / -top - 1.0).abs() < 5e-3);
        assert!(r.point_outputs.is_empty() && r.speeds[0].points.is_empty());
        // No deflection output: the governing speed is the one of the largest |rotation|.
        assert_eq!(r.governing.history(0).len(), r.governing.times.len());
    }
}
