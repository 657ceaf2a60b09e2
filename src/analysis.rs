//! Runs the engine for a validated design: modes once, then the speed sweep for every train of
//! the deflection and acceleration outputs at every evaluation point, with whatever a rule set
//! needs beyond the design file ([`AnalysisNeeds`]: a mode cut-off, extra speeds, speeds
//! refined near resonance). Results are read per point ([`Metric`], [`Analysis::envelope`]) or
//! per output over speeds and trains ([`Analysis::output_envelope`]). When asked
//! ([`AnalysisNeeds::deck`]), also the envelope along the whole deck ([`deck`]: every span/20,
//! deflection, acceleration, moment, shear, rotation and the reactions) over the same speeds,
//! apart from the named points so that their numbers do not depend on it. A row of girders
//! adds the passage of every train over all of them ([`Analysis::rows`]: end rotations, joint
//! kinks); the per-point results are the first girder's. Pure computation; the caller decides
//! what to print or write.

use crate::codes::en1991_2::{self, ResonanceSpeed};
use crate::dynamics::{self, AnalysisError, ModeSelection, Modes, SweepResult};
use crate::model::Design;
use serde::Serialize;

pub mod deck;
pub use deck::{
    CrawlEnvelope, CrawlExtreme, DeckEnvelope, DeckPeak, DeckPoint, DeckSeries, DeckSpeed,
};

/// Everything computed for one design.
#[derive(Debug, Clone)]
pub struct Analysis {
    pub modes: Modes,
    /// The speeds evaluated, m/s, ascending.
    pub speeds: Vec<f64>,
    pub trains: Vec<TrainResult>,
    pub derived: Derived,
    /// The mode cut-off a rule set asked for, Hz, and how it was obtained; `None` when the
    /// design's own mode selection was used as it stands.
    pub mode_cutoff: Option<CutoffApplied>,
    /// Predicted resonance speeds v = f_n d / j inside the sweep range around which speeds were
    /// added (empty unless a rule set asked for the refinement).
    pub resonance_speeds: Vec<ResonanceSpeed>,
    /// Speeds (m/s) of the response peaks around which the sweep was refined, in the order
    /// found; empty when no refinement was asked for.
    pub refined_peaks: Vec<f64>,
    /// The passage of each train over the row of girders (`bridge.girders`) at every speed of
    /// `speeds`, in train order: end rotations per girder and kinks per joint. Empty unless
    /// the bridge has several girders or a rule set asked for end rotations.
    pub rows: Vec<dynamics::RowSweep>,
    /// The envelope along the deck over every speed of `speeds` and every train, when
    /// [`AnalysisNeeds::deck`] asked for it.
    pub deck: Option<DeckEnvelope>,
}

/// What a rule set needs from the analysis beyond the design file. The default asks for
/// nothing: the design's sweep and mode selection as they stand.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct AnalysisNeeds {
    /// Speeds to evaluate exactly, m/s (the design speed, each check's top speed).
    pub extra_speeds: Vec<f64>,
    /// Include every mode up to at least this cut-off.
    pub mode_cutoff: Option<ModeCutoff>,
    /// Add speeds near the predicted resonance speeds of the trains.
    pub resonance: Option<ResonanceRefinement>,
    /// Refine the sweep around its largest response peaks (see [`refine_peaks`]), so that a
    /// sharp resonance peak between two sweep speeds is not missed.
    pub refine_peaks: bool,
    /// The speed ranges and quantities the checks read (each check's own speeds): with
    /// `refine_peaks`, the peaks of each range are refined as well as those of the whole
    /// sweep, so a check whose range leaves out the sweep's largest peak gets its own.
    pub peak_ranges: Vec<PeakRange>,
    /// Run the row of girders ([`Analysis::rows`]) even for a single girder: a check reads
    /// end rotations.
    pub end_rotations: bool,
    /// Envelope the deck ([`Analysis::deck`]) over the final speeds (the refined ones
    /// included).
    pub deck: bool,
    /// The quantities whose extremes over the deck the envelope keeps per speed
    /// ([`DeckEnvelope::per_speed`]: a check over a speed range, the per-speed `sweep`
    /// columns); `None`: every quantity. The fewer, the fewer outputs its bounds must evaluate.
    pub deck_per_speed: Option<Vec<dynamics::Quantity>>,
    /// The quantities whose envelope along the deck a check reads: every position's maximum
    /// and minimum of each is refined in speed like the named points' peaks
    /// ([`refine_deck`]), so that its value does not depend on where the sweep's steps fall.
    pub deck_refine: Vec<dynamics::Quantity>,
    /// When the per-speed extremes are read only as peaks over ranges of speeds (see
    /// [`dynamics::EnvelopeOptions::per_speed_ranges`]), the ranges: the envelope then keeps
    /// only the entries that could give such a peak.
    pub deck_per_speed_ranges: Option<Vec<dynamics::SpeedRange>>,
}

/// The speeds one check reads and the quantity read over them, within which
/// [`refine_peaks`] looks for the peaks that could govern it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PeakRange {
    pub metric: Metric,
    /// The check's speeds, m/s ([`dynamics::SpeedRange::ALL`]: the whole sweep).
    pub speeds: dynamics::SpeedRange,
}

/// A lower bound on the mode cut-off frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "rule", rename_all = "kebab-case")]
pub enum ModeCutoff {
    /// At least this frequency, Hz.
    Frequency { hz: f64 },
    /// The largest of 30 Hz, 1.5 f1 and f3, EN 1991-2:2003 6.4.6.5(3).
    En1991_2,
}

/// Speeds added around each predicted resonance speed v_r = f_n d / j (EN 1991-2:2003
/// 6.4.6.2 and 6.4.6.5), for every included mode f_n, every characteristic length d of every
/// train and j = 1 ..= `harmonics`, where v_r lies inside the sweep: v_r itself and the
/// multiples k `step` of the step inside v_r (1 ± `band`), clipped to the sweep. The fine
/// speeds lie on one grid for every resonance, so bands that overlap share their speeds: no
/// two fine speeds are closer than `step` apart, and every band still has a speed at least
/// every `step`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ResonanceRefinement {
    /// Fine step, m/s (> 0).
    pub step: f64,
    /// Half-width of the refined band as a fraction of v_r (>= 0).
    pub band: f64,
    /// Highest harmonic j (>= 1).
    pub harmonics: usize,
}

/// Most speeds added on each side of one resonance speed; a rule file cannot ask for more.
pub const MAX_REFINED_PER_SIDE: usize = 100;

/// The mode cut-off that was honoured.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CutoffApplied {
    /// Required cut-off, Hz: every mode at or below it is included.
    pub required_hz: f64,
    /// How it was found ("max(30 Hz, 1.5 f1 = 7.5 Hz, f3 = 45 Hz), EN 1991-2:2003 6.4.6.5(3)").
    pub rule: String,
}

/// A quantity recorded per speed and point, for curves over the sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Peak |w|, m.
    Deflection,
    /// Peak |acceleration|, m/s².
    Acceleration,
    /// Peak dynamic / peak static deflection.
    Daf,
}

impl Metric {
    /// The metric's value in a point's peaks (SI units).
    pub fn of(self, p: &dynamics::PointPeak) -> f64 {
        match self {
            Metric::Deflection => p.max_deflection,
            Metric::Acceleration => p.max_acceleration,
            Metric::Daf => p.daf,
        }
    }
}

/// One speed of an envelope over trains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnvelopePoint {
    /// Speed, m/s.
    pub speed: f64,
    /// The largest value over the trains at this speed (SI units of the metric).
    pub value: f64,
    /// Index into [`Analysis::trains`] of the train giving it.
    pub train: usize,
}

/// One signed extreme of an output over every speed and train.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OutputExtreme {
    /// Signed value, SI units of the quantity.
    pub value: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// Time within that passage, s.
    pub time: f64,
    /// Head position at that time, m.
    pub head: f64,
    /// Index into [`Analysis::trains`] of the train giving it.
    pub train: usize,
}

/// Signed maximum and minimum of one output over every speed and train.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OutputEnvelope {
    pub output: dynamics::Output,
    pub max: OutputExtreme,
    pub min: OutputExtreme,
}

/// The sweep of one train.
#[derive(Debug, Clone)]
pub struct TrainResult {
    pub name: String,
    pub sweep: SweepResult,
}

/// Quantities derived from f1 and the span (Ji et al. 2024, eqs. 6-7; Fryba 1972).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Derived {
    /// Natural frequencies included in the analysis, Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    pub f1_hz: f64,
    /// The span length l used in V_cr, eta and alpha, m.
    pub span_length_m: f64,
    /// How l was chosen ("the span" or "the longest span, spans differ").
    pub span_length_rule: String,
    /// V_cr = 2 l f1, m/s.
    pub critical_speed_ms: f64,
    /// Design speed, m/s.
    pub design_speed_ms: f64,
    /// eta = v / (l f1) = 2 v / V_cr at the design speed (Ji et al. 2024, eq. 7).
    pub eta_design: f64,
    /// alpha = v / (2 l f1) at the design speed (Fryba 1972): alpha = eta / 2.
    pub alpha_design: f64,
}

impl Derived {
    /// These quantities with `f1_hz` (Hz) as the first frequency, V_cr, eta and alpha at the
    /// design speed following from it (a measured f1 in place of the computed one). The one
    /// place where V_cr, eta and alpha of a design are set from f1.
    pub fn with_f1(&self, f1_hz: f64) -> Derived {
        let (l, v) = (self.span_length_m, self.design_speed_ms);
        Derived {
            f1_hz,
            critical_speed_ms: dynamics::critical_speed(l, f1_hz),
            eta_design: dynamics::eta(v, l, f1_hz),
            alpha_design: dynamics::alpha(v, l, f1_hz),
            ..self.clone()
        }
    }

    /// eta = v / (l f1) at `speed` (m/s), with this design's l and f1 (Ji et al. 2024, eq. 7).
    pub fn eta_at(&self, speed: f64) -> f64 {
        dynamics::eta(speed, self.span_length_m, self.f1_hz)
    }

    /// alpha = v / (2 l f1) at `speed` (m/s), with this design's l and f1 (Fryba 1972).
    pub fn alpha_at(&self, speed: f64) -> f64 {
        dynamics::alpha(speed, self.span_length_m, self.f1_hz)
    }
}

impl Analysis {
    /// The outputs every train's sweep evaluated (the same list for each), in order: the
    /// deflection and the acceleration at each evaluation point.
    pub fn outputs(&self) -> &[dynamics::Output] {
        match self.trains.first() {
            Some(t) => &t.sweep.outputs,
            None => &[],
        }
    }

    /// Signed maximum and minimum of output `k` (index into [`Analysis::outputs`]) over every
    /// speed and train, each with its speed, time and train (the first train wins a tie).
    /// `None` when the output does not exist.
    pub fn output_envelope(&self, k: usize) -> Option<OutputEnvelope> {
        let output = *self.outputs().get(k)?;
        let mut best: Option<OutputEnvelope> = None;
        for (t, tr) in self.trains.iter().enumerate() {
            let Some(e) = tr.sweep.envelope(k) else {
                continue;
            };
            let at = |x: &dynamics::SweepExtreme| OutputExtreme {
                value: x.value,
                speed: x.speed,
                time: x.time,
                head: x.head,
                train: t,
            };
            let (hi, lo) = (at(&e.max), at(&e.min));
            best = Some(match best {
                None => OutputEnvelope {
                    output,
                    max: hi,
                    min: lo,
                },
                Some(b) => OutputEnvelope {
                    output,
                    max: if hi.value > b.max.value { hi } else { b.max },
                    min: if lo.value < b.min.value { lo } else { b.min },
                },
            });
        }
        best
    }

    /// Envelope over trains at speed index `i`, point `j`: the train with the largest value of
    /// `f` and that value.
    pub fn envelope(
        &self,
        i: usize,
        j: usize,
        f: impl Fn(&dynamics::PointPeak) -> f64,
    ) -> (usize, f64) {
        let mut best = (0, f64::NEG_INFINITY);
        for (t, tr) in self.trains.iter().enumerate() {
            let v = f(&tr.sweep.speeds[i].points[j]);
            if v > best.1 {
                best = (t, v);
            }
        }
        best
    }

    /// The envelope over trains of `metric` at point `point` (index into the design's
    /// evaluation points), one entry per speed in ascending order, each naming the train that
    /// gives it. Empty when the point does not exist.
    pub fn envelope_curve(&self, point: usize, metric: Metric) -> Vec<EnvelopePoint> {
        if self.trains.is_empty()
            || self.trains.iter().any(|t| {
                t.sweep
                    .speeds
                    .first()
                    .is_none_or(|s| point >= s.points.len())
            })
        {
            return vec![];
        }
        (0..self.speeds.len())
            .map(|i| {
                let (train, value) = self.envelope(i, point, |p| metric.of(p));
                EnvelopePoint {
                    speed: self.speeds[i],
                    value,
                    train,
                }
            })
            .collect()
    }

    /// One train's curve of `metric` at `point`: (speed m/s, value) per speed, ascending.
    /// Empty when the train or the point does not exist.
    pub fn train_curve(&self, train: usize, point: usize, metric: Metric) -> Vec<(f64, f64)> {
        let Some(t) = self.trains.get(train) else {
            return vec![];
        };
        t.sweep
            .speeds
            .iter()
            .filter_map(|s| s.points.get(point).map(|p| (s.speed, metric.of(p))))
            .collect()
    }
}

/// The speeds to evaluate: the design's sweep plus any speeds a rule needs (such as the design
/// speed itself), sorted and without near-duplicates.
pub fn speeds_for(design: &Design, extra: &[f64]) -> Vec<f64> {
    let mut v = design.sweep.speeds();
    v.extend_from_slice(extra);
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() < 1e-9 * b.abs().max(1.0));
    v
}

/// Receives the progress of an analysis: the number of (speed, train) runs, then one tick per
/// finished run, from worker threads. `()` ignores it.
pub trait Progress: Sync {
    fn start(&self, total: usize);
    fn tick(&self);
}

impl Progress for () {
    fn start(&self, _: usize) {}
    fn tick(&self) {}
}

/// Modes, derived quantities and one sweep per train, over exactly `speeds` (m/s) with the
/// design's own mode selection.
pub fn analyze(design: &Design, speeds: &[f64]) -> Result<Analysis, AnalysisError> {
    let modes = dynamics::compute_modes(&design.bridge.beam, &design.modes)?;
    let mut a = run(design, modes, speeds, None, vec![], &())?;
    if design.bridge.row.girders.len() > 1 {
        a.rows = row_sweeps(design, &a.modes, &design.modes, speeds)?;
    }
    Ok(a)
}

/// Like [`analyze`], with what a rule set needs: the design's sweep plus
/// `needs.extra_speeds`, every mode up to `needs.mode_cutoff` (modes are added to the design's
/// selection, never removed), and speeds refined near the predicted resonance speeds. With
/// `AnalysisNeeds::default()` this is `analyze(design, &speeds_for(design, &[]))`.
pub fn analyze_with(design: &Design, needs: &AnalysisNeeds) -> Result<Analysis, AnalysisError> {
    analyze_with_progress(design, needs, &())
}

/// [`analyze_with`], reporting progress through `progress` (one tick per speed and train).
pub fn analyze_with_progress(
    design: &Design,
    needs: &AnalysisNeeds,
    progress: &dyn Progress,
) -> Result<Analysis, AnalysisError> {
    let beam = &design.bridge.beam;
    let mut modes = dynamics::compute_modes(beam, &design.modes)?;
    let mut applied = None;
    let mut used = design.modes.clone();
    if let Some(cut) = needs.mode_cutoff {
        let (required, rule) = match cut {
            ModeCutoff::Frequency { hz } => (hz, format!("{} Hz, asked by the rule set", fmt(hz))),
            ModeCutoff::En1991_2 => {
                let f1 = modes.frequencies_hz[0];
                let f3 = match modes.frequencies_hz.get(2) {
                    Some(&f) => f,
                    None => {
                        dynamics::compute_modes(beam, &ModeSelection::Count(3))?.frequencies_hz[2]
                    }
                };
                let c = en1991_2::modes_cutoff_frequency(f1, Some(f3)).map_err(|e| {
                    AnalysisError::InvalidModeSelection {
                        reason: e.to_string(),
                    }
                })?;
                (
                    c,
                    format!(
                        "max(30 Hz, 1.5 f1 = {} Hz, f3 = {} Hz) = {} Hz, EN 1991-2:2003 6.4.6.5(3)",
                        fmt(1.5 * f1),
                        fmt(f3),
                        fmt(c)
                    ),
                )
            }
        };
        // A hair above the bound, so that a mode equal to it (f3 itself) is not lost to the
        // round-off of a recomputed finite-element mesh.
        let reach = required * (1.0 + 1e-6);
        let selection = match design.modes {
            ModeSelection::UpTo {
                max_frequency_hz,
                min_count,
            } => ModeSelection::UpTo {
                max_frequency_hz: max_frequency_hz.max(reach),
                min_count,
            },
            ModeSelection::Count(n) => ModeSelection::UpTo {
                max_frequency_hz: reach,
                min_count: n,
            },
        };
        if selection != design.modes {
            modes = dynamics::compute_modes(beam, &selection)?;
        }
        used = selection;
        applied = Some(CutoffApplied {
            required_hz: required,
            rule,
        });
    }
    let mut speeds = speeds_for(design, &needs.extra_speeds);
    let mut resonance = vec![];
    if let Some(r) = needs.resonance {
        let (lo, hi) = (speeds[0], speeds[speeds.len() - 1]);
        // Every train's regular lengths, each once (trains of a group may share one).
        let mut spacings: Vec<f64> = design
            .trains
            .iter()
            .flat_map(|t| t.characteristic_lengths.iter().map(|(_, d)| *d))
            .collect();
        spacings.sort_by(f64::total_cmp);
        spacings.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let (added, found) = refine(&modes.frequencies_hz, &spacings, &r, lo, hi);
        speeds.extend(added);
        speeds.sort_by(f64::total_cmp);
        speeds.dedup_by(|a, b| (*a - *b).abs() < 1e-9 * b.abs().max(1.0));
        resonance = found;
    }
    let runs = speeds.len() * design.trains.len();
    // With the deck envelope, the bar counts the named points' runs and the deck's.
    progress.start(if needs.deck { 2 * runs } else { runs });
    let mut a = run(design, modes, &speeds, applied, resonance, progress)?;
    if needs.refine_peaks {
        refine_peaks(design, &mut a, &needs.peak_ranges)?;
    }
    if needs.deck {
        if a.speeds.len() > speeds.len() {
            progress.start(runs + a.speeds.len() * design.trains.len());
        }
        let envelope = match &needs.deck_per_speed {
            Some(q) => dynamics::EnvelopeOptions {
                per_speed: q.clone(),
                per_speed_ranges: needs.deck_per_speed_ranges.clone(),
                bounds: true,
            },
            None => dynamics::EnvelopeOptions::all_per_speed(),
        };
        let first = deck::deck_envelope(design, &a.modes, &a.speeds, &envelope, progress)?;
        a.deck = Some(refine_deck(
            design,
            &mut a,
            first,
            &needs.deck_refine,
            &envelope,
            progress,
        )?);
    }
    if design.bridge.row.girders.len() > 1 || needs.end_rotations {
        a.rows = row_sweeps(design, &a.modes, &used, &a.speeds)?;
    }
    Ok(a)
}

/// The passage of every train over the row of girders at `speeds` (m/s): girders with the
/// first girder's beam use `modes`, the others modes of their own by `selection`, computed
/// once per distinct beam.
pub fn row_sweeps(
    design: &Design,
    modes: &Modes,
    selection: &ModeSelection,
    speeds: &[f64],
) -> Result<Vec<dynamics::RowSweep>, AnalysisError> {
    let row = &design.bridge.row;
    let mut own: Vec<(usize, Modes)> = vec![];
    for (g, girder) in row.girders.iter().enumerate() {
        let known = girder.beam == design.bridge.beam
            || own.iter().any(|(h, _)| row.girders[*h].beam == girder.beam);
        if !known {
            own.push((g, dynamics::compute_modes(&girder.beam, selection)?));
        }
    }
    let refs: Vec<&Modes> = row
        .girders
        .iter()
        .map(|girder| {
            own.iter()
                .find(|(h, _)| row.girders[*h].beam == girder.beam)
                .map(|(_, m)| m)
                .unwrap_or(modes)
        })
        .collect();
    design
        .trains
        .iter()
        .map(|t| dynamics::row_sweep(row, &refs, &t.load, speeds, &design.solver))
        .collect()
}

/// Rounds of peak refinement: each divides the speed step around a peak by
/// [`PEAK_SUBDIVISIONS`], so three rounds find a 5 km/h sweep's peak to 0.005 km/h. Two
/// would do for a DAF, which is flat to second order at its top, but not for a peak
/// acceleration, whose curve over speed has corners where the instant of the maximum jumps.
pub const PEAK_ROUNDS: usize = 3;
/// New speeds per side of a peak in each round, plus one.
pub const PEAK_SUBDIVISIONS: usize = 10;
/// A local maximum is refined when it is within this fraction of its curve's largest value
/// over the range it is looked for in: peaks that could govern, not every ripple. A sharp
/// resonance peak can rise well above its samples: ten 18 m cars at 1 % damping, j = 4 of a
/// 5 Hz span, sampled every 1 km/h, read 0.884 m/s² at mid-span where the peak between the
/// samples is 0.932 (5 % higher) and the deck's 8 % higher
/// (tests/validation/refinement_check_range.rs), so a peak is refined from 85 % of the top.
pub const PEAK_FRACTION: f64 = 0.85;
/// Most peaks refined per range and round.
pub const MAX_PEAKS: usize = 24;

/// Adds speeds around the local maxima of every train's peak deflection, DAF and acceleration
/// curves at every point that come within [`PEAK_FRACTION`] of that curve's largest value,
/// and evaluates only the new speeds. The maxima are looked for over the whole sweep and, for
/// each of `ranges` (a check's quantity over its speeds), within that range alone, each
/// range with its own cap of [`MAX_PEAKS`]: a check whose range leaves out the sweep's
/// largest peak is governed by another peak, which must be refined too. A resonance peak is
/// sharp (its width is about 2 zeta of its speed), so a fixed sweep step can straddle it and
/// miss its top; this keeps a verdict from depending on the step.
pub fn refine_peaks(
    design: &Design,
    a: &mut Analysis,
    ranges: &[PeakRange],
) -> Result<(), AnalysisError> {
    let points: Vec<f64> = design.points.iter().map(|p| p.x).collect();
    const WHOLE: [Metric; 3] = [Metric::Deflection, Metric::Daf, Metric::Acceleration];
    for _ in 0..PEAK_ROUNDS {
        let n = a.speeds.len();
        if n < 3 {
            return Ok(());
        }
        // The whole sweep, every quantity, under one cap; then each range that leaves part of
        // the sweep out (one covering it is the whole sweep), each under its own cap.
        let mut chosen = range_peaks(a, points.len(), &WHOLE, 0..n);
        let mut looked: Vec<PeakRange> = vec![];
        for r in ranges {
            let first = a
                .speeds
                .iter()
                .position(|&v| r.speeds.contains(v))
                .unwrap_or(n);
            let end = first
                + a.speeds[first..]
                    .iter()
                    .take_while(|&&v| r.speeds.contains(v))
                    .count();
            if (first == 0 && end == n) || first == end || looked.contains(r) {
                continue;
            }
            looked.push(*r);
            for i in range_peaks(a, points.len(), &[r.metric], first..end) {
                if !chosen.contains(&i) {
                    chosen.push(i);
                }
            }
        }
        let mut extra: Vec<f64> = vec![];
        for &i in &chosen {
            let v = a.speeds[i];
            let lo = if i > 0 { a.speeds[i - 1] } else { v };
            let hi = if i + 1 < n { a.speeds[i + 1] } else { v };
            for k in 1..PEAK_SUBDIVISIONS {
                let f = k as f64 / PEAK_SUBDIVISIONS as f64;
                extra.push(v - f * (v - lo));
                extra.push(v + f * (hi - v));
            }
            a.refined_peaks.push(v);
        }
        extra.sort_by(f64::total_cmp);
        extra.dedup_by(|x, y| (*x - *y).abs() < 1e-9 * y.abs().max(1.0));
        extra.retain(|v| {
            !a.speeds
                .iter()
                .any(|s| (s - v).abs() < 1e-9 * v.abs().max(1.0))
        });
        if extra.is_empty() {
            return Ok(());
        }
        extend_sweeps(design, a, &extra)?;
    }
    Ok(())
}

/// Evaluates the named points of every train at the new speeds `extra` (m/s, none already in
/// `a.speeds`) and adds them to the analysis in speed order, each train's governing speed
/// moved where a new speed's peak deflection beats it.
fn extend_sweeps(design: &Design, a: &mut Analysis, extra: &[f64]) -> Result<(), AnalysisError> {
    let beam = &design.bridge.beam;
    let damping = dynamics::Damping::Uniform(design.bridge.damping);
    let points: Vec<f64> = design.points.iter().map(|p| p.x).collect();
    for (t, tr) in a.trains.iter_mut().enumerate() {
        let more = dynamics::sweep(
            beam,
            &a.modes,
            &damping,
            &design.trains[t].load,
            &points,
            extra,
            &design.solver,
        )?;
        let sw = &mut tr.sweep;
        let old_peak = peak_deflection(&sw.speeds[sw.governing_index]);
        let governing_speed = sw.speeds[sw.governing_index].speed;
        let new_best = more
            .speeds
            .iter()
            .max_by(|x, y| peak_deflection(x).total_cmp(&peak_deflection(y)));
        let new_governing = match new_best {
            Some(r) if peak_deflection(r) > old_peak => Some(more.governing),
            _ => None,
        };
        sw.speeds.extend(more.speeds);
        sw.speeds.sort_by(|x, y| x.speed.total_cmp(&y.speed));
        let target = match &new_governing {
            Some(p) => p.speed,
            None => governing_speed,
        };
        if let Some(p) = new_governing {
            sw.governing = p;
        }
        sw.governing_index = sw
            .speeds
            .iter()
            .position(|r| r.speed == target)
            .unwrap_or(sw.governing_index);
    }
    a.speeds.extend_from_slice(extra);
    a.speeds.sort_by(f64::total_cmp);
    Ok(())
}

/// Refines the envelope along the deck in speed, as [`refine_peaks`] does the named points:
/// in each of [`PEAK_ROUNDS`] rounds, around every speed that gives some position's maximum or
/// minimum of a quantity of `quantities`, [`PEAK_SUBDIVISIONS`] - 1 new speeds on each side
/// between it and its neighbours, unless both neighbours are already as close as the finest
/// round makes them (a peak the named points' refinement already refined). The new speeds are
/// evaluated at the named points and along the deck, the deck from the envelope found so far
/// (so that only what could beat it is evaluated, [`deck::deck_envelope_beyond`]), and merged
/// into the analysis ([`DeckEnvelope::merge`]: the envelope over all the speeds, as one run
/// over them gives).
/// The deck's moments, shears and accelerations peak at speeds and positions the named points
/// do not see (the moment over an inner support of a continuous beam), so without this a
/// check of the deck depends on the sweep's step.
pub fn refine_deck(
    design: &Design,
    a: &mut Analysis,
    mut deck: DeckEnvelope,
    quantities: &[dynamics::Quantity],
    envelope: &dynamics::EnvelopeOptions,
    progress: &dyn Progress,
) -> Result<DeckEnvelope, AnalysisError> {
    if quantities.is_empty() {
        return Ok(deck);
    }
    let finest = design.sweep.step / (PEAK_SUBDIVISIONS as f64).powi(PEAK_ROUNDS as i32);
    for _ in 0..PEAK_ROUNDS {
        let n = a.speeds.len();
        let mut governing: Vec<f64> = deck
            .series
            .iter()
            .filter(|s| quantities.contains(&s.quantity))
            .flat_map(|s| s.points.iter().flat_map(|p| [p.max.speed, p.min.speed]))
            .collect();
        governing.sort_by(f64::total_cmp);
        governing.dedup();
        let mut extra: Vec<f64> = vec![];
        for v in governing {
            let Ok(i) = a.speeds.binary_search_by(|s| s.total_cmp(&v)) else {
                continue;
            };
            let lo = if i > 0 { a.speeds[i - 1] } else { v };
            let hi = if i + 1 < n { a.speeds[i + 1] } else { v };
            if (v - lo).max(hi - v) <= 1.5 * finest {
                continue;
            }
            a.refined_peaks.push(v);
            for k in 1..PEAK_SUBDIVISIONS {
                let f = k as f64 / PEAK_SUBDIVISIONS as f64;
                extra.push(v - f * (v - lo));
                extra.push(v + f * (hi - v));
            }
        }
        extra.sort_by(f64::total_cmp);
        extra.dedup_by(|x, y| (*x - *y).abs() < 1e-9 * y.abs().max(1.0));
        extra.retain(|v| {
            !a.speeds
                .iter()
                .any(|s| (s - v).abs() < 1e-9 * v.abs().max(1.0))
        });
        if extra.is_empty() {
            break;
        }
        progress.start(extra.len() * design.trains.len());
        extend_sweeps(design, a, &extra)?;
        let more =
            deck::deck_envelope_beyond(design, &a.modes, &extra, envelope, Some(&deck), progress)?;
        deck = deck.merge(more);
    }
    Ok(deck)
}

/// Speed indices of the local maxima over the speeds of index `within` of every train's curve
/// of each of `metrics` at every point that come within [`PEAK_FRACTION`] of that curve's
/// largest value over those speeds: at most [`MAX_PEAKS`], the closest to their curve's
/// largest first. Both ends of the range count as edges (a curve still rising at the range's
/// top speed peaks there, and one still falling at its lowest speed peaks there).
fn range_peaks(
    a: &Analysis,
    points: usize,
    metrics: &[Metric],
    within: std::ops::Range<usize>,
) -> Vec<usize> {
    // (closeness to the curve's maximum, speed index)
    let mut peaks: Vec<(f64, usize)> = vec![];
    for tr in &a.trains {
        for j in 0..points {
            for &metric in metrics {
                let y: Vec<f64> = tr.sweep.speeds[within.clone()]
                    .iter()
                    .map(|r| metric.of(&r.points[j]))
                    .collect();
                let top = y.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                if !(top.is_finite() && top > 0.0) {
                    continue;
                }
                let m = y.len();
                for i in 0..m {
                    let left = i == 0 || y[i] >= y[i - 1];
                    let right = i + 1 == m || y[i] >= y[i + 1];
                    if left && right && y[i] >= PEAK_FRACTION * top {
                        peaks.push((y[i] / top, within.start + i));
                    }
                }
            }
        }
    }
    peaks.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut chosen: Vec<usize> = vec![];
    for (_, i) in peaks {
        if !chosen.contains(&i) && chosen.len() < MAX_PEAKS {
            chosen.push(i);
        }
    }
    chosen
}

fn peak_deflection(r: &dynamics::SpeedResult) -> f64 {
    r.points
        .iter()
        .map(|p| p.max_deflection)
        .fold(0.0, f64::max)
}

/// The speeds added by a resonance refinement inside [lo, hi] (m/s), and the resonance speeds
/// they surround.
fn refine(
    frequencies: &[f64],
    spacings: &[f64],
    r: &ResonanceRefinement,
    lo: f64,
    hi: f64,
) -> (Vec<f64>, Vec<ResonanceSpeed>) {
    let mut added = vec![];
    let mut found = vec![];
    if !(r.step.is_finite() && r.step > 0.0 && r.band.is_finite() && r.band >= 0.0) {
        return (added, found);
    }
    for v in en1991_2::resonance_speeds(frequencies, spacings, r.harmonics) {
        if v.speed < lo || v.speed > hi {
            continue;
        }
        added.push(v.speed);
        // The grid k `step` inside the band, at most MAX_REFINED_PER_SIDE on each side of v_r.
        let half = (v.speed * r.band).min(MAX_REFINED_PER_SIDE as f64 * r.step);
        let first = ((v.speed - half).max(lo) / r.step).ceil() as u64;
        let last = ((v.speed + half).min(hi) / r.step).floor() as u64;
        added.extend((first..=last).map(|k| k as f64 * r.step));
        found.push(v);
    }
    (added, found)
}

fn fmt(x: f64) -> String {
    crate::units::format_sig(x, 4)
}

fn run(
    design: &Design,
    modes: Modes,
    speeds: &[f64],
    mode_cutoff: Option<CutoffApplied>,
    resonance_speeds: Vec<ResonanceSpeed>,
    progress: &dyn Progress,
) -> Result<Analysis, AnalysisError> {
    let beam = &design.bridge.beam;
    let damping = dynamics::Damping::Uniform(design.bridge.damping);
    let points: Vec<f64> = design.points.iter().map(|p| p.x).collect();
    let mut trains = vec![];
    for t in &design.trains {
        let sweep = dynamics::sweep_with_progress(
            beam,
            &modes,
            &damping,
            &t.load,
            &points,
            speeds,
            &design.solver,
            &|| progress.tick(),
        )?;
        trains.push(TrainResult {
            name: t.load.name.clone(),
            sweep,
        });
    }
    let derived = derive(design, &modes);
    Ok(Analysis {
        modes,
        speeds: speeds.to_vec(),
        trains,
        derived,
        mode_cutoff,
        resonance_speeds,
        refined_peaks: vec![],
        rows: vec![],
        deck: None,
    })
}

/// f1, V_cr, eta and alpha for the design. Where spans differ, l is the longest span: the
/// longest span has the lowest "own" frequency and is the one a train crosses slowest.
pub fn derive(design: &Design, modes: &Modes) -> Derived {
    let beam = &design.bridge.beam;
    let l = beam.longest_span();
    let equal = beam
        .spans
        .iter()
        .all(|s| (s.length - beam.spans[0].length).abs() < 1e-9 * l);
    let f1 = modes.frequencies_hz[0];
    let v = design.design_speed;
    // V_cr, eta and alpha follow from f1 in one place: `Derived::with_f1`.
    let placeholder = Derived {
        frequencies_hz: modes.frequencies_hz.clone(),
        f1_hz: f1,
        span_length_m: l,
        span_length_rule: if beam.spans.len() == 1 {
            "the span length".into()
        } else if equal {
            "the span length (all spans equal)".into()
        } else {
            "the longest span (spans differ)".into()
        },
        critical_speed_ms: f64::NAN,
        design_speed_ms: v,
        eta_design: f64::NAN,
        alpha_design: f64::NAN,
    };
    placeholder.with_f1(f1)
}

/// Index of the speed in `speeds` (m/s) nearest to `v` (m/s), the first of equally near ones;
/// `None` when there are no speeds. The one rule by which a measured or governing speed is
/// matched to an analysed one.
pub fn nearest_speed(speeds: &[f64], v: f64) -> Option<usize> {
    (0..speeds.len()).min_by(|&a, &b| (speeds[a] - v).abs().total_cmp(&(speeds[b] - v).abs()))
}

/// The full time history of train `train` at `speed` (m/s) at every evaluation point: for the
/// report's figure at the governing speed of a check.
pub fn passage_at(
    design: &Design,
    analysis: &Analysis,
    train: usize,
    speed: f64,
) -> Result<dynamics::Passage, AnalysisError> {
    let points: Vec<f64> = design.points.iter().map(|p| p.x).collect();
    dynamics::passage(
        &design.bridge.beam,
        &analysis.modes,
        &dynamics::Damping::Uniform(design.bridge.damping),
        &design.trains[train].load,
        &points,
        speed,
        &design.solver,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const DESIGN: &str = "\
project: {name: two trains}
bridge:
  spans: [20 m]
  mass: 12 t/m
  f1: 5 Hz
trains:
  - {name: light, cars: 2, car_length: 20 m, car_load: 400 kN}
  - {name: heavy, cars: 2, car_length: 20 m, car_load: 800 kN}
speeds:
  design: 150 km/h
  sweep: {from: 60 km/h, to: 180 km/h, step: 20 km/h}
";

    /// The output envelope over speeds and trains reads the output list and agrees with the
    /// per-point view: the heavier of two otherwise equal trains gives twice the deflection
    /// (linearity), at the speed and time the per-point peaks name.
    #[test]
    fn output_envelope_names_speed_time_and_train() {
        let design = crate::model::parse_design("two.yaml", DESIGN).expect("design");
        let a = analyze(&design, &speeds_for(&design, &[])).expect("analysis");
        let outputs = a.outputs();
        assert_eq!(outputs, &dynamics::Output::at_points(&[10.0])[..]);
        let w = a.output_envelope(0).expect("deflection envelope");
        assert_eq!(w.output.quantity, dynamics::Quantity::Deflection);
        assert_eq!(w.max.train, 1);
        let light = a.trains[0].sweep.envelope(0).expect("light train");
        assert!((w.max.value / light.max.value - 2.0).abs() < 1e-9);
        assert_eq!(w.max.speed, light.max.speed);
        let per_point = (0..a.speeds.len())
            .map(|i| a.envelope(i, 0, |p| p.max_deflection).1)
            .fold(0.0, f64::max);
        assert_eq!(w.max.value.abs().max(w.min.value.abs()), per_point);
        let i = a.speeds.iter().position(|&v| v == w.max.speed).unwrap();
        let p = a.trains[1].sweep.speeds[i].points[0];
        if w.max.value >= -w.min.value {
            assert_eq!(p.max_deflection_time, w.max.time);
        }
        assert!(a.output_envelope(2).is_none());
    }
    /// The deck envelope runs apart from the named points: asking for it moves none of their
    /// numbers, and where a deck position is a named point the two agree (same rows, same
    /// modal integration).
    #[test]
    fn the_deck_envelope_leaves_the_named_points_alone_and_agrees_with_them() {
        let design = crate::model::parse_design("two.yaml", DESIGN).expect("design");
        let plain = analyze_with(&design, &AnalysisNeeds::default()).expect("plain");
        let with = analyze_with(
            &design,
            &AnalysisNeeds {
                deck: true,
                ..AnalysisNeeds::default()
            },
        )
        .expect("with the deck");
        assert!(plain.deck.is_none());
        for (a, b) in plain.trains.iter().zip(&with.trains) {
            assert_eq!(a.sweep, b.sweep);
        }
        let deck = with.deck.as_ref().expect("deck");
        assert_eq!(deck.positions.len(), 21);
        assert_eq!(deck.supports, vec![0.0, 20.0]);
        let mid = |q: dynamics::Quantity| deck.series(q).expect("series").points[10];
        for (k, q) in [
            (0, dynamics::Quantity::Deflection),
            (1, dynamics::Quantity::Acceleration),
        ] {
            let named = with.output_envelope(k).expect("named");
            let p = mid(q);
            assert_eq!(p.x, 10.0);
            for (d, n) in [(p.max, named.max), (p.min, named.min)] {
                assert!((d.value - n.value).abs() <= 1e-12 * n.value.abs().max(1e-30));
                assert_eq!((d.speed, d.train), (n.speed, n.train));
            }
        }
        // The crawl reference at mid-span is the named point's static deflection (heavy train).
        let crawl = mid(dynamics::Quantity::Deflection).crawl.expect("crawl");
        let st = with.trains[1].sweep.static_peaks[0].max_deflection;
        assert!((crawl.peak_abs() / st - 1.0).abs() < 1e-12);
        assert_eq!(crawl.max.train, 1);
        assert!(mid(dynamics::Quantity::Acceleration).crawl.is_none());
        assert_eq!(
            deck.series(dynamics::Quantity::Reaction)
                .unwrap()
                .points
                .len(),
            2
        );
    }

    /// The per-speed peaks of the deck are the same numbers as its envelope, folded the other
    /// way: per speed and train over positions, then over speeds and trains they give each
    /// series' largest maximum and smallest minimum along the deck, at the same position.
    #[test]
    fn the_deck_per_speed_peaks_fold_to_its_envelope() {
        let design = crate::model::parse_design("two.yaml", DESIGN).expect("design");
        let a = analyze_with(
            &design,
            &AnalysisNeeds {
                deck: true,
                ..AnalysisNeeds::default()
            },
        )
        .expect("with the deck");
        let deck = a.deck.as_ref().expect("deck");
        assert_eq!(deck.per_speed.len(), a.speeds.len());
        for (d, &v) in deck.per_speed.iter().zip(&a.speeds) {
            assert_eq!(d.speed, v);
            assert_eq!(d.trains.len(), a.trains.len());
            for peaks in &d.trains {
                let names: Vec<_> = peaks.iter().map(|q| q.quantity).collect();
                let series: Vec<_> = deck.series.iter().map(|s| s.quantity).collect();
                assert_eq!(names, series);
            }
        }
        let all: Vec<usize> = (0..a.speeds.len()).collect();
        for s in &deck.series {
            let mut hi = f64::NEG_INFINITY;
            let mut lo = f64::INFINITY;
            let (mut hi_x, mut lo_x) = (f64::NAN, f64::NAN);
            for i in 0..a.speeds.len() {
                for t in 0..a.trains.len() {
                    let q = deck.at_speed(i, t, s.quantity).expect("peaks");
                    if q.max.value > hi {
                        (hi, hi_x) = (q.max.value, q.max.x);
                    }
                    if q.min.value < lo {
                        (lo, lo_x) = (q.min.value, q.min.x);
                    }
                }
            }
            let (m, n) = (s.largest_max().unwrap(), s.smallest_min().unwrap());
            assert_eq!((hi, hi_x), (m.max.value, m.x), "{:?}", s.quantity);
            assert_eq!((lo, lo_x), (n.min.value, n.x), "{:?}", s.quantity);
            let g = s.governing().unwrap();
            let p = deck.peak_over(s.quantity, &all).expect("peak");
            assert_eq!(p.value.abs(), g.peak().value.abs(), "{:?}", s.quantity);
            assert_eq!(a.speeds[p.speed_index], p.speed);
        }
        // A speed range reads only its speeds.
        let first = deck
            .peak_over(dynamics::Quantity::Acceleration, &[0])
            .expect("first speed");
        assert_eq!(first.speed_index, 0);
        assert!(
            deck.peak_over(dynamics::Quantity::Acceleration, &[])
                .is_none()
        );
    }
}
