//! The step loop of one passage: everything that does not depend on the speed, prepared once
//! ([`Prepared`]: checked inputs, modal rows of the outputs, the load and correction tables, the
//! quasi-static references), then each mode advanced by the piecewise-exact recurrence of
//! `integrate` and every output's signed extremes tracked at every step. The steps go in
//! chunks: the modal pass advances every mode over a chunk's steps (and forms the static
//! correction of every row at each of them), then each row is evaluated over the whole chunk
//! in one pass, its coefficients held and the steps in the inner loop, which vectorises
//! across steps. On an x86-64 processor with AVX the loop runs compiled for it, with the same
//! results to the bit. Owns the time-step rule; never prints, never reads files, and records a
//! history only when asked.
//!
//! An output is a row on the modal state: static-type rows (deflection, rotation, bending
//! moment, shear, reaction) multiply the modal displacements and add the static correction of
//! the omitted modes, acceleration rows multiply the modal accelerations. Rows of the two kinds
//! are kept in two groups so the inner loop has no branch. A shear over an inner support has
//! two rows (just left and just right of it) whose extremes are merged into its output. The
//! jumps and kinks of a static value as point forces pass a shear or moment section or a beam
//! end are added exactly at each step, not interpolated from the correction table.

use super::beam::Beam;
use super::bounds::{Bound, StaticRange};
use super::error::AnalysisError;
use super::hermite::Break;
use super::integrate::{StepCoefficients, ramp_response};
use super::loads::LoadTrain;
use super::modes::Modes;
use super::options::{Damping, SolverOptions};
use super::output::{Extreme, Extremes, Output, Quantity, StaticExtremes, larger, smaller};
use super::statics::{Side, check_crawl, crawl_extremes, influence_lines};
use super::table::{LANES, Lane, LoadTable, add, correction_table, mul, sub, to_lanes};
use rayon::prelude::*;

/// Step coefficients of one lane block of modes (see [`StepCoefficients`]), with 2 zeta omega
/// and omega² for the modal acceleration.
#[derive(Debug, Clone, Copy)]
struct BlockCoef {
    a00: Lane,
    a01: Lane,
    b00: Lane,
    b01: Lane,
    a10: Lane,
    a11: Lane,
    b10: Lane,
    b11: Lane,
    cd: Lane,
    ck: Lane,
    /// 1 / omega² with the static correction (the static-type rows sum c_n (q_n - P_n /
    /// omega_n²), see [`correction_table`]), 0 without.
    inv_k: Lane,
}

/// Modal displacement, velocity and force at the start of the step of a block.
#[derive(Debug, Clone, Copy)]
struct BlockState {
    q: Lane,
    v: Lane,
    p0: Lane,
}

/// Signed extremes of one row, each with where it was found (`At`): (largest value, its
/// place), (smallest value, its place). Before any value the maximum is -inf and the minimum
/// +inf, so the first value beats both.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Track<At> {
    max: (f64, At),
    min: (f64, At),
}

/// A row's extremes at the steps, each with its first step.
type Running = Track<usize>;

/// A row's extremes between steps, each with its time s: of an acceleration row at the
/// instants a point force enters or leaves the beam, of a static-type row at the instants a
/// force passes a break of its influence line (both sides of a jump).
type Between = Track<f64>;

impl<At: Copy> Track<At> {
    /// Before any value, with `at` as the place of both.
    fn start(at: At) -> Self {
        Track {
            max: (f64::NEG_INFINITY, at),
            min: (f64::INFINITY, at),
        }
    }
}

impl Running {
    /// Takes the values of steps `first`, `first + 1`, ...: a value replaces the extreme it
    /// strictly exceeds, so a tie keeps the first step (and the value of that step, whatever
    /// the sign of a zero). The chunk's largest and smallest values are found in four lanes
    /// (branch-free), and only when one beats the running extreme is its first step looked up.
    #[inline(always)]
    fn update(&mut self, first: usize, values: &[f64]) {
        let mut hi = [f64::NEG_INFINITY; LANES];
        let mut lo = [f64::INFINITY; LANES];
        let mut lanes = values.chunks_exact(LANES);
        for c in &mut lanes {
            for j in 0..LANES {
                hi[j] = if c[j] > hi[j] { c[j] } else { hi[j] };
                lo[j] = if c[j] < lo[j] { c[j] } else { lo[j] };
            }
        }
        for &v in lanes.remainder() {
            hi[0] = if v > hi[0] { v } else { hi[0] };
            lo[0] = if v < lo[0] { v } else { lo[0] };
        }
        let high = hi
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, |a, b| if b > a { b } else { a });
        let low = lo
            .iter()
            .copied()
            .fold(f64::INFINITY, |a, b| if b < a { b } else { a });
        if high > self.max.0
            && let Some(t) = values.iter().position(|&v| v == high)
        {
            self.max = (values[t], first + t);
        }
        if low < self.min.0
            && let Some(t) = values.iter().position(|&v| v == low)
        {
            self.min = (values[t], first + t);
        }
    }
}

impl Between {
    /// Takes `value` at `time` s where it beats an extreme (the first on a tie).
    fn take(&mut self, value: f64, time: f64) {
        if value > self.max.0 {
            self.max = (value, time);
        }
        if value < self.min.0 {
            self.min = (value, time);
        }
    }
}

/// The cubic Hermite weights at fraction `theta` of a step of `dt` s: of the start's value and
/// slope and the end's value and slope, for the value (`[0]`) and for the derivative (`[1]`).
fn hermite_weights(theta: f64, dt: f64) -> [[f64; 4]; 2] {
    let (t, t2, t3) = (theta, theta * theta, theta * theta * theta);
    [
        [
            2.0 * t3 - 3.0 * t2 + 1.0,
            (t3 - 2.0 * t2 + t) * dt,
            -2.0 * t3 + 3.0 * t2,
            (t3 - t2) * dt,
        ],
        [
            (6.0 * t2 - 6.0 * t) / dt,
            3.0 * t2 - 4.0 * t + 1.0,
            (-6.0 * t2 + 6.0 * t) / dt,
            3.0 * t2 - 2.0 * t,
        ],
    ]
}

/// The Hermite combination `w` of a block's states at a step's start `x` and end `y`.
#[inline(always)]
fn hermite(w: &[f64; 4], x: &BlockState, y: &BlockState) -> Lane {
    add(
        add(mul([w[0]; LANES], x.q), mul([w[1]; LANES], x.v)),
        add(mul([w[2]; LANES], y.q), mul([w[3]; LANES], y.v)),
    )
}

/// What [`modal_between`] forms at an instant inside a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Modal {
    /// The modal accelerations p - 2 zeta omega v - omega² q.
    Accelerations,
    /// The modal vectors q - p / omega² of the static-type rows (with the static correction).
    Vectors,
}

/// The modal accelerations or vectors (`what`) at fraction `theta` of a step of `dt` s into
/// `out`, from the block states at the step's start (`before`) and end (`after`) and the
/// exact modal load `p` at that instant: the modal displacement and velocity by the cubic
/// Hermite interpolation of the two ends (the displacement's error is about (omega dt)^4 / 384
/// of the mode's amplitude, the bound for a mode in free vibration: 3e-5 at 20 samples per
/// period, 2e-4 at 12; the velocity's is of order (omega dt)^3).
#[allow(clippy::too_many_arguments)]
fn modal_between(
    what: Modal,
    blocks: &[BlockCoef],
    before: &[BlockState],
    after: &[BlockState],
    p: &[Lane],
    theta: f64,
    dt: f64,
    out: &mut [Lane],
) {
    let [wq, wv] = hermite_weights(theta, dt);
    for b in 0..out.len() {
        let (c, x, y) = (&blocks[b], &before[b], &after[b]);
        let q = hermite(&wq, x, y);
        out[b] = match what {
            Modal::Accelerations => {
                let v = hermite(&wv, x, y);
                sub(sub(p[b], mul(c.cd, v)), mul(c.ck, q))
            }
            Modal::Vectors => sub(q, mul(c.inv_k, p[b])),
        };
    }
}

/// The ramps of the kinks passed by a step's end, per lane block (slopes, offsets: ramp =
/// slope s - offset), and the kinks of that step.
type StepRamps<'a> = (&'a [Lane], &'a [Lane], &'a [(f64, Vec<Lane>)]);

/// The exact modal load at head position `at` inside a step, into `out`: the table's rows
/// around it (`rows`, weight `frac`), plus the ramps of the kinks up to `at`, which are those
/// passed by the step's end less the step's own kinks beyond `at` (`ramps`); past the table
/// (`past`) the ramps are zero with the rows.
fn load_between(
    rows: (&[Lane], &[Lane]),
    frac: f64,
    past: bool,
    at: f64,
    ramps: StepRamps<'_>,
    out: &mut [Lane],
) {
    let ((r0, r1), (slope, offset, kinks)) = (rows, ramps);
    for b in 0..out.len() {
        let mut ramp = sub(mul(slope[b], [at; LANES]), offset[b]);
        for (k_at, slopes) in kinks {
            if *k_at > at {
                ramp = sub(ramp, mul(slopes[b], [at - k_at; LANES]));
            }
        }
        if past {
            ramp = [0.0; LANES];
        }
        out[b] = add(add(r0[b], mul([frac; LANES], sub(r1[b], r0[b]))), ramp);
    }
}

/// sum_n c_n x_n of lane blocks: per lane the blocks in order, then the lanes pairwise.
fn lane_dot(coef: &[Lane], x: &[Lane]) -> f64 {
    let mut sum = mul(coef[0], x[0]);
    for b in 1..x.len() {
        sum = add(sum, mul(coef[b], x[b]));
    }
    (sum[0] + sum[1]) + (sum[2] + sum[3])
}

/// A break of the exact static value of static-type row `row` as a point force passes a break
/// of its influence line: from head position `at` on, the value holds `step` + `slope` x (s -
/// at) more (see [`correction_table`]).
#[derive(Debug, Clone, Copy)]
struct JumpEvent {
    at: f64,
    row: usize,
    step: f64,
    slope: f64,
}

/// The running extremes of every row at the steps, and of every row between steps (see
/// [`Between`]), in row order.
type Extrema = (Vec<Running>, Vec<Between>);

/// History buffers of the rows, `[row][step]` (static-type rows first, then acceleration rows).
type Record<'a> = Option<&'a mut [Vec<f64>]>;

/// One passage's run: (speed m/s, time step s, steps, head position at t = 0 m).
type Run = (f64, f64, usize, f64);

/// The rows one run of the step loop evaluates: indices into the static-type group and into
/// the acceleration group, each ascending. A row left out keeps the extremes of
/// [`Track::start`]; every row evaluated gets the same values, to the bit, as in a run of all
/// rows (each row's sums, correction and jumps are its own; the modal pass is the same).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rows<'a> {
    pub statics: &'a [usize],
    pub accelerations: &'a [usize],
}

/// The largest magnitude over one passage of each mode's modal vector q_n - P_n / omega_n²
/// (what the static-type rows multiply; q_n without the static correction) and of its modal
/// acceleration, over every instant at which any row of the passage is evaluated: the steps,
/// the corners where a force enters or leaves the beam, and the jump events of every
/// static-type row. So |sum_n c_n x_n(t)| <= sum_n |c_n| peak_n at each of them (see
/// [`super::bounds`]). Per mode, padded to whole lane blocks; `finite` is false when any value
/// was NaN or infinite (no bound is then taken from them).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ModalPeaks {
    pub vectors: Vec<f64>,
    pub accelerations: Vec<f64>,
    pub finite: bool,
}

impl ModalPeaks {
    fn new(modes: usize) -> Self {
        ModalPeaks {
            vectors: vec![0.0; modes],
            accelerations: vec![0.0; modes],
            finite: true,
        }
    }

    /// Takes the magnitudes of a lane block's values for modes `b * LANES ..`.
    #[inline(always)]
    fn take(peaks: &mut [f64], finite: &mut bool, b: usize, x: &Lane) {
        for j in 0..LANES {
            let a = x[j].abs();
            *finite &= a.is_finite();
            let p = &mut peaks[b * LANES + j];
            *p = if a > *p { a } else { *p };
        }
    }
}

/// Steps evaluated together: the modal pass advances the modes over this many steps, then
/// each row is evaluated over them in one pass (its coefficients held, the steps in the inner
/// loop). Longer chunks share more of each pass's set-up, but the static correction of every
/// row over a chunk (rows x CHUNK x 8 B, 31 KB for the deck envelope's 124 static-type rows)
/// must stay in the first-level cache: 128 ran the deck envelope 40 % slower, 16 about as much.
const CHUNK: usize = 32;

/// What the modal pass leaves for the row passes, for the steps of one chunk: the modal
/// vectors q_n - P_n / omega_n² (`z`) and the modal accelerations (`acc`), mode by mode
/// (`z[mode][t]`, modes padded to whole lane blocks), and the static correction with the
/// jumps of every static-type row (`correction[row][t]`).
struct Chunk {
    z: Vec<[f64; CHUNK]>,
    acc: Vec<[f64; CHUNK]>,
    correction: Vec<[f64; CHUNK]>,
}

/// The modal sums of one row with lane-block coefficients `coef` (`coef[b]`: block b) on the
/// mode-major vectors `x` (`x[mode][t]`) into `out[t]` for each step t of the chunk, plus
/// `plus[t]` when given (the row's static correction): per lane the blocks in order, then the
/// lanes pairwise, then the addend.
#[inline(always)]
fn row_sums<const NB: usize>(
    nb: usize,
    coef: &[Lane],
    x: &[[f64; CHUNK]],
    plus: Option<&[f64; CHUNK]>,
    out: &mut [f64],
) {
    let nb = if NB > 0 { NB } else { nb };
    let coef = &coef[..nb];
    let x = &x[..nb * LANES];
    let n = out.len().min(CHUNK);
    match plus {
        Some(plus) => {
            for (t, o) in out[..n].iter_mut().enumerate() {
                *o = modal_sum(nb, coef, x, t) + plus[t];
            }
        }
        None => {
            for (t, o) in out[..n].iter_mut().enumerate() {
                *o = modal_sum(nb, coef, x, t);
            }
        }
    }
}

/// One step's modal sum of [`row_sums`].
#[inline(always)]
fn modal_sum(nb: usize, coef: &[Lane], x: &[[f64; CHUNK]], t: usize) -> f64 {
    let mut s = [0.0; LANES];
    for j in 0..LANES {
        s[j] = coef[0][j] * x[j][t];
    }
    for b in 1..nb {
        for j in 0..LANES {
            s[j] += coef[b][j] * x[b * LANES + j][t];
        }
    }
    (s[0] + s[1]) + (s[2] + s[3])
}

/// The jump part of the static-type rows at a step: (head position s, per row the steps
/// passed, the slopes of the ramps passed, their offsets).
type Jumps<'a> = Option<(f64, &'a [f64], &'a [f64], &'a [f64])>;

/// The static correction of every static-type row at step `t` of a chunk into `out[r][t]`:
/// interpolated between the correction rows `c0` and `c1` with weight `frac` and, when
/// `jumps` = (head position s, steps passed, slopes passed, offsets passed) is given, the
/// exact jump part step + (slope s - offset) of every row.
#[inline(always)]
fn step_correction(
    out: &mut [[f64; CHUNK]],
    t: usize,
    c0: &[f64],
    c1: &[f64],
    frac: f64,
    jumps: Jumps<'_>,
) {
    let n = out.len();
    let t = t.min(CHUNK - 1);
    let (c0, c1) = (&c0[..n], &c1[..n]);
    match jumps {
        Some((s, step, slope, offset)) => {
            let (step, slope, offset) = (&step[..n], &slope[..n], &offset[..n]);
            for r in 0..n {
                out[r][t] = c0[r] + frac * (c1[r] - c0[r]) + (step[r] + (slope[r] * s - offset[r]));
            }
        }
        None => {
            for r in 0..n {
                out[r][t] = c0[r] + frac * (c1[r] - c0[r]) + 0.0;
            }
        }
    }
}

/// [`step_correction`] for the static-type rows `rows` alone (the same value of each, to the
/// bit); the others' entries are left as they are.
#[inline(always)]
fn step_correction_of(
    rows: &[usize],
    out: &mut [[f64; CHUNK]],
    t: usize,
    c0: &[f64],
    c1: &[f64],
    frac: f64,
    jumps: Jumps<'_>,
) {
    let t = t.min(CHUNK - 1);
    match jumps {
        Some((s, step, slope, offset)) => {
            for &r in rows {
                out[r][t] = c0[r] + frac * (c1[r] - c0[r]) + (step[r] + (slope[r] * s - offset[r]));
            }
        }
        None => {
            for &r in rows {
                out[r][t] = c0[r] + frac * (c1[r] - c0[r]) + 0.0;
            }
        }
    }
}

/// Everything that does not depend on the speed.
pub(crate) struct Prepared {
    omegas: Vec<f64>,
    zetas: Vec<f64>,
    pub outputs: Vec<Output>,
    /// Output indices of the static-type rows (an output may have two, see the module
    /// comment), then of the acceleration rows.
    static_rows: Vec<usize>,
    /// The breaks of the static-type rows' exact static values as point forces pass a break
    /// of a row's influence line, every row's in one list by ascending head position (see
    /// [`correction_table`]); applied only with the static correction.
    jump_events: Vec<JumpEvent>,
    acceleration_rows: Vec<usize>,
    /// Modal rows in lane blocks: `static_coef[r * blocks + b]` (c_n of static-type row r),
    /// `acceleration_coef[r * blocks + b]` (phi_n of acceleration row r).
    static_coef: Vec<Lane>,
    acceleration_coef: Vec<Lane>,
    /// The exact quasi-static crawl of each static-type output (`None` for the others).
    pub statics: Vec<Option<StaticExtremes>>,
    table: LoadTable,
    /// Static correction per static-type row and table row, a column per row (see
    /// [`correction_table`]); empty when off.
    correction: Vec<f64>,
    beam_length: f64,
    /// Shortest span, m: the passage rule resolves a load crossing it.
    shortest_span: f64,
    train_length: f64,
    /// Mode frequencies, Hz, ascending: f1 first, f_max last (the time-step rule and the
    /// record length read them).
    frequencies: Vec<f64>,
}

fn check_positive(name: &'static str, value: f64) -> Result<(), AnalysisError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(AnalysisError::InvalidOption { name, value })
    }
}

/// The modal row c_n(x) of `quantity` for every mode: phi_n(x) for deflection and
/// acceleration, phi_n'(x) for rotation, -EI phi_n''(x) for the bending moment, -EI
/// phi_n'''(x) on `side` for the shear, and the jump of the modal shear for a reaction. For
/// finite-element modes the derivatives come from the element cubics; where x is a node they
/// are averaged over the two elements (`Side::Both`).
fn modal_row(beam: &Beam, modes: &Modes, quantity: Quantity, x: f64, side: Side) -> Vec<f64> {
    let count = modes.len();
    match quantity {
        Quantity::Deflection | Quantity::Acceleration => {
            (0..count).map(|n| modes.shape(n, x)).collect()
        }
        Quantity::Rotation => (0..count).map(|n| modes.shape_slope(n, x)).collect(),
        Quantity::BendingMoment => (0..count)
            .map(|n| -ei_times(beam, x, Side::Both, |r| modes.shape_curvature(n, x, r)))
            .collect(),
        Quantity::Shear => (0..count)
            .map(|n| -ei_times(beam, x, side, |r| modes.shape_third(n, x, r)))
            .collect(),
        Quantity::Reaction => (0..count)
            .map(|n| {
                let v = |s: Side| -ei_times(beam, x, s, |r| modes.shape_third(n, x, r));
                v(Side::Right) - v(Side::Left)
            })
            .collect(),
    }
}

/// EI times a derivative `d(right)` on `side` of x (the mean over the sides that exist for
/// `Side::Both`; zero where none does).
fn ei_times(beam: &Beam, x: f64, side: Side, d: impl Fn(bool) -> Option<f64>) -> f64 {
    let sides: &[bool] = match side {
        Side::Left => &[false],
        Side::Right => &[true],
        Side::Both => &[false, true],
    };
    let supports = beam.supports();
    let values: Vec<f64> = sides
        .iter()
        .filter_map(|&right| {
            let span = (0..beam.spans.len()).find(|&i| {
                if right {
                    x >= supports[i] && x < supports[i + 1]
                } else {
                    x > supports[i] && x <= supports[i + 1]
                }
            })?;
            d(right).map(|v| beam.spans[span].ei * v)
        })
        .collect();
    if values.is_empty() {
        0.0
    } else {
        values.iter().sum::<f64>() / values.len() as f64
    }
}

/// The highest mode within the band of `options` (the modes at or below max(band
/// frequency, 1.5 f1, f3), see [`SolverOptions::band_frequency`]) among `frequencies` (Hz,
/// ascending, at least one): (its index, its frequency Hz, the band's top Hz).
fn band_top(frequencies: &[f64], options: &SolverOptions) -> (usize, f64, f64) {
    let f3 = frequencies.get(2).copied().unwrap_or(0.0);
    let top = options.band_frequency.max(1.5 * frequencies[0]).max(f3);
    let k = frequencies.iter().rposition(|&f| f <= top).unwrap_or(0);
    (k, frequencies[k], top)
}

/// The step the modes ask for, s: min(1 / (samples per period x f_max), 1 / (band samples
/// per period x f_b)), f_b the highest mode within the band.
fn step_by_modes(options: &SolverOptions, frequencies: &[f64]) -> f64 {
    let f_max = frequencies[frequencies.len() - 1];
    let (_, f_band, _) = band_top(frequencies, options);
    (1.0 / (options.samples_per_period * f_max))
        .min(1.0 / (options.band_samples_per_period * f_band))
}

/// The time step at `speed` (m/s): the given one, or the smaller of the modes' step
/// ([`step_by_modes`]) and l_min / (min steps per passage x v).
fn time_step(options: &SolverOptions, frequencies: &[f64], shortest_span: f64, speed: f64) -> f64 {
    options.time_step.unwrap_or_else(|| {
        let by_modes = step_by_modes(options, frequencies);
        let by_passage = shortest_span / speed / options.min_steps_per_passage as f64;
        by_modes.min(by_passage)
    })
}

/// Prepares the passages of `train` at any speed.
pub(crate) fn prepare(
    beam: &Beam,
    modes: &Modes,
    damping: &Damping,
    train: &LoadTrain,
    outputs: &[Output],
    options: &SolverOptions,
) -> Result<Prepared, AnalysisError> {
    beam.validate()?;
    let count = modes.len();
    if count == 0 {
        return Err(AnalysisError::InvalidModeSelection {
            reason: "no modes to superpose".into(),
        });
    }
    if (modes.length - beam.length()).abs() > 1e-9 * beam.length() {
        return Err(AnalysisError::ModesDoNotMatchBeam {
            modes_length: modes.length,
            beam_length: beam.length(),
        });
    }
    let zetas = damping.ratios(count)?;
    check_positive("samples_per_period", options.samples_per_period)?;
    check_positive("band_samples_per_period", options.band_samples_per_period)?;
    check_positive("band_frequency", options.band_frequency)?;
    let fv = options.free_vibration_periods;
    if !(fv.is_finite() && fv >= 0.0) {
        return Err(AnalysisError::InvalidOption {
            name: "free_vibration_periods",
            value: fv,
        });
    }
    if let Some(dt) = options.time_step {
        check_positive("time_step", dt)?;
    }
    if let Some(ds) = options.load_table_spacing {
        check_positive("load_table_spacing", ds)?;
    }
    check_positive(
        "min_steps_per_passage",
        options.min_steps_per_passage as f64,
    )?;
    if train.forces.is_empty() && train.patches.is_empty() {
        return Err(AnalysisError::EmptyTrain);
    }
    for (index, p) in train.forces.iter().enumerate() {
        if !(p.offset.is_finite() && p.offset >= 0.0 && p.force.is_finite()) {
            return Err(AnalysisError::InvalidLoad { index });
        }
    }
    for (i, p) in train.patches.iter().enumerate() {
        let ok = p.offset.is_finite()
            && p.offset >= 0.0
            && p.length.is_finite()
            && p.length > 0.0
            && p.intensity.is_finite();
        if !ok {
            return Err(AnalysisError::InvalidLoad {
                index: train.forces.len() + i,
            });
        }
    }
    if outputs.is_empty() {
        return Err(AnalysisError::NoPoints);
    }
    let len = beam.length();
    // Positions on supports are allowed: moments, shears, reactions and rotations live there,
    // and a deflection there is simply zero (its DAF undefined, see `output::daf`).
    for o in outputs {
        if !(o.x.is_finite() && (0.0..=len).contains(&o.x)) {
            return Err(AnalysisError::PointOutsideBeam {
                x: o.x,
                length: len,
            });
        }
    }
    // The static-type rows with their exact influence lines (two rows for a shear over an
    // inner support), then the acceleration rows.
    let mut static_rows = Vec::new();
    let mut lines = Vec::new();
    let mut sides = Vec::new();
    for (k, o) in outputs.iter().enumerate() {
        if o.quantity.is_static_type() {
            for (line, side) in influence_lines(beam, o.quantity, o.x)? {
                static_rows.push(k);
                lines.push(line);
                sides.push(side);
            }
        }
    }
    let acceleration_rows: Vec<usize> = (0..outputs.len())
        .filter(|&k| !outputs[k].quantity.is_static_type())
        .collect();
    let omegas: Vec<f64> = (0..count).map(|n| modes.omega(n)).collect();
    let shortest_span = beam
        .spans
        .iter()
        .map(|s| s.length)
        .fold(f64::INFINITY, f64::min);
    // The rows of both tables: the given spacing, or the half-wavelength pi / k of the
    // highest mode in the most flexible span / 200 (at most the beam length / 200), whatever
    // the speed. Linear interpolation between rows h apart errs by about (pi h / half)² / 8 of
    // a mode's load, 3e-5 for the highest mode; the kinks where forces enter and leave, which
    // interpolation would smear, are added exactly (see [`LoadTable`]). Finer rows tied to the
    // step at low speed changed peak accelerations by less than 0.05 % (the load-sampling
    // validation) for many times the memory and the work.
    let spacing = match options.load_table_spacing {
        Some(ds) => ds,
        None => {
            let w = omegas[count - 1];
            let half = beam
                .spans
                .iter()
                .map(|s| std::f64::consts::PI / (w * w * s.mass / s.ei).sqrt().sqrt())
                .fold(f64::INFINITY, f64::min);
            (half / 200.0).min(len / 200.0)
        }
    };
    // Bound the memory of the load table (lane blocks of 4 modes, 8 B each) and the
    // correction table (one value per static-type row) before building either.
    let end = len + train.length();
    let rows = (end / spacing).ceil() as usize;
    let per_load_row = count.div_ceil(LANES) * LANES;
    let per_correction_row = if options.static_correction {
        static_rows.len()
    } else {
        0
    };
    let bytes = rows
        .saturating_add(3)
        .saturating_mul(per_load_row.saturating_add(per_correction_row))
        .saturating_mul(8);
    if bytes > options.max_table_bytes {
        return Err(AnalysisError::LoadTableTooLarge {
            rows,
            modes: count,
            spacing,
            bytes,
            limit: options.max_table_bytes,
        });
    }
    check_crawl(beam, train)?;
    let mut statics: Vec<Option<StaticExtremes>> = vec![None; outputs.len()];
    let crawls: Vec<StaticExtremes> = lines
        .par_iter()
        .map(|line| crawl_extremes(line, train, len))
        .collect();
    for (&k, crawl) in static_rows.iter().zip(crawls) {
        statics[k] = Some(match statics[k] {
            Some(other) => other.merge(&crawl),
            None => crawl,
        });
    }
    let breaks: Vec<Vec<Break>> = lines.iter().map(|l| l.breaks()).collect();
    let jump_events = breaks
        .iter()
        .map(|bs| {
            let mut events: Vec<(f64, f64, f64)> = bs
                .iter()
                .flat_map(|b| {
                    train
                        .forces
                        .iter()
                        .map(move |p| (b.at + p.offset, p.force * b.jump, p.force * b.kink))
                })
                .collect();
            events.sort_by(|a, b| a.0.total_cmp(&b.0));
            events
        })
        .collect::<Vec<_>>();
    // One list for all rows (stable: each row's events keep their order).
    let mut jump_events: Vec<JumpEvent> = jump_events
        .iter()
        .enumerate()
        .flat_map(|(row, events)| {
            events.iter().map(move |&(at, step, slope)| JumpEvent {
                at,
                row,
                step,
                slope,
            })
        })
        .collect();
    jump_events.sort_by(|a, b| a.at.total_cmp(&b.at));
    let mut static_coef = Vec::new();
    for (&k, &side) in static_rows.iter().zip(&sides) {
        let values = modal_row(beam, modes, outputs[k].quantity, outputs[k].x, side);
        static_coef.extend(to_lanes(&values));
    }
    let mut acceleration_coef = Vec::new();
    for &k in &acceleration_rows {
        acceleration_coef.extend(to_lanes(&modal_row(
            beam,
            modes,
            outputs[k].quantity,
            outputs[k].x,
            Side::Both,
        )));
    }
    let table = LoadTable::new(modes, count, train, spacing);
    let correction = if options.static_correction {
        correction_table(&table, &lines, &breaks, train, len)
    } else {
        Vec::new()
    };
    Ok(Prepared {
        omegas,
        zetas,
        outputs: outputs.to_vec(),
        static_rows,
        jump_events,
        acceleration_rows,
        static_coef,
        acceleration_coef,
        statics,
        table,
        correction,
        beam_length: len,
        shortest_span,
        train_length: train.length(),
        frequencies: modes.frequencies_hz[..count].to_vec(),
    })
}

impl Prepared {
    /// (time step, number of steps) at `speed`.
    pub fn steps(
        &self,
        speed: f64,
        options: &SolverOptions,
    ) -> Result<(f64, usize), AnalysisError> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(AnalysisError::InvalidSpeed { speed });
        }
        let dt = time_step(options, &self.frequencies, self.shortest_span, speed);
        let duration = (self.beam_length + self.train_length) / speed
            + options.free_vibration_periods / self.frequencies[0];
        let steps = (duration / dt).ceil();
        if steps.is_nan() || steps > options.max_steps as f64 {
            return Err(AnalysisError::TooManySteps {
                speed,
                steps: if steps.is_finite() {
                    steps as usize
                } else {
                    usize::MAX
                },
                limit: options.max_steps,
            });
        }
        Ok((dt, steps as usize))
    }

    /// The time-step and record rule in words, and whether the static correction is applied.
    pub fn rule(&self, options: &SolverOptions) -> String {
        let correction = if options.static_correction {
            format!(
                "; deflections include the static correction of the {} superposed modes (the \
                 quasi-static remainder of the omitted modes: the modal sum taken on q_n - P_n / \
                 omega_n² plus the exact static value; mode-acceleration method), accelerations \
                 are the modal sum alone",
                self.omegas.len()
            )
        } else {
            format!(
                "; deflections are the modal sum of {} modes without static correction",
                self.omegas.len()
            )
        };
        let rule = self.step_rule(options);
        format!("{rule}{correction}")
    }

    fn step_rule(&self, options: &SolverOptions) -> String {
        let record = format!(
            "the record runs until the last load leaves the beam ((L + train length) / v, \
             L = {:.3} m, train length {:.3} m) plus {} periods of mode 1 (f1 = {:.4} Hz, {:.4} s)",
            self.beam_length,
            self.train_length,
            options.free_vibration_periods,
            self.frequencies[0],
            options.free_vibration_periods / self.frequencies[0]
        );
        match options.time_step {
            Some(dt) => format!("fixed time step dt = {:.6} s (given); {record}", dt),
            None => {
                let by_modes = step_by_modes(options, &self.frequencies);
                let v_switch =
                    self.shortest_span / (options.min_steps_per_passage as f64 * by_modes);
                let (band_mode, f_band, top) = band_top(&self.frequencies, options);
                format!(
                    "time step dt = min(1 / ({} x f_max), 1 / ({} x f_b), l_min / ({} x v)) with \
                     f_max = {:.4} Hz (mode {}), f_b = {:.4} Hz (mode {}, the highest at or below \
                     max({} Hz, 1.5 f1, f3) = {:.4} Hz) and l_min = {:.3} m the shortest span: \
                     dt = {:.6} s up to {:.1} km/h, shorter above so that a load crossing any \
                     span takes at least {} steps; modal loads and static corrections tabulated \
                     every {:.4} m of head position at every speed and interpolated linearly, the \
                     kinks of the modal loads where forces enter and leave added exactly; {record}",
                    options.samples_per_period,
                    options.band_samples_per_period,
                    options.min_steps_per_passage,
                    self.frequencies[self.frequencies.len() - 1],
                    self.omegas.len(),
                    f_band,
                    band_mode + 1,
                    options.band_frequency,
                    top,
                    self.shortest_span,
                    by_modes,
                    v_switch * 3.6,
                    options.min_steps_per_passage,
                    self.table.spacing,
                )
            }
        }
    }

    /// Values of a recorded history: (steps + 1) x (outputs + 1), the times included.
    pub fn record_values(&self, steps: usize) -> usize {
        (steps + 1).saturating_mul(self.outputs.len() + 1)
    }

    /// Integrates one passage: the signed extremes of every output, in output order, and,
    /// when `record` is set, every output's history `[output][step]` (steps + 1 values each;
    /// empty otherwise).
    pub fn run(
        &self,
        speed: f64,
        dt: f64,
        steps: usize,
        record: bool,
    ) -> (Vec<Extremes>, Vec<Vec<f64>>) {
        self.run_from(speed, dt, steps, record, 0.0)
    }

    /// [`Prepared::run`] with the head at `head0` (m, <= 0) at t = 0 instead of at x = 0: the
    /// same train entering a fraction of a step later, on the same load tables (a row of
    /// girders puts every girder's samples on one time grid so). The extremes' head positions
    /// stay `speed * time`.
    pub fn run_from(
        &self,
        speed: f64,
        dt: f64,
        steps: usize,
        record: bool,
        head0: f64,
    ) -> (Vec<Extremes>, Vec<Vec<f64>>) {
        let (extremes, histories) = self.run_selected(speed, dt, steps, record, head0, None);
        (extremes.into_iter().flatten().collect(), histories)
    }

    /// [`Prepared::run_from`] for the outputs marked in `selected` (all when `None`): their
    /// extremes, in output order, `None` for an output left out; each evaluated output's
    /// values are those of a run of every output, to the bit.
    pub(crate) fn run_selected(
        &self,
        speed: f64,
        dt: f64,
        steps: usize,
        record: bool,
        head0: f64,
        selected: Option<&[bool]>,
    ) -> (Vec<Option<Extremes>>, Vec<Vec<f64>>) {
        let chosen = |k: usize| selected.is_none_or(|s| s[k]);
        let statics: Vec<usize> = (0..self.static_rows.len())
            .filter(|&r| chosen(self.static_rows[r]))
            .collect();
        let accelerations: Vec<usize> = (0..self.acceleration_rows.len())
            .filter(|&r| chosen(self.acceleration_rows[r]))
            .collect();
        let rows_of = Rows {
            statics: &statics,
            accelerations: &accelerations,
        };
        // Row r is output order[r]: static-type rows first, then acceleration rows.
        let order: Vec<usize> = self
            .static_rows
            .iter()
            .chain(&self.acceleration_rows)
            .copied()
            .collect();
        let mut rows: Vec<Vec<f64>> = if record {
            vec![vec![0.0; steps + 1]; order.len()]
        } else {
            Vec::new()
        };
        let run = (speed, dt, steps, head0);
        let (running, between) = self.run_rows(run, record.then_some(&mut rows[..]), rows_of, None);
        let extreme = |(v, i): (f64, usize)| {
            let time = i as f64 * dt;
            Extreme {
                value: v,
                time,
                head: speed * time,
            }
        };
        let mut extremes: Vec<Option<Extremes>> = vec![None; self.outputs.len()];
        let mut histories: Vec<Vec<f64>> =
            vec![Vec::new(); if record { self.outputs.len() } else { 0 }];
        let at = |(value, time): (f64, f64)| Extreme {
            value,
            time,
            head: speed * time,
        };
        for (r, (&k, run)) in order.iter().zip(running).enumerate() {
            if !chosen(k) {
                continue;
            }
            let mut e = Extremes {
                max: extreme(run.max),
                min: extreme(run.min),
            };
            // The row's extreme between steps, where it beats the samples.
            let b = between[r];
            e.max = larger(e.max, at(b.max), |x| x.value);
            e.min = smaller(e.min, at(b.min), |x| x.value);
            let history = if record {
                std::mem::take(&mut rows[r])
            } else {
                Vec::new()
            };
            match &mut extremes[k] {
                Some(first) => {
                    // The second side of a shear over a support: the larger of the two.
                    *first = first.merge(&e);
                    for (a, b) in histories.get_mut(k).into_iter().flatten().zip(history) {
                        if b.abs() > a.abs() {
                            *a = b;
                        }
                    }
                }
                slot => {
                    *slot = Some(e);
                    if record {
                        histories[k] = history;
                    }
                }
            }
        }
        (extremes, histories)
    }

    /// Per static-type row, the range of its static part over every head position: the
    /// correction interpolated from the table plus the exact jumps, which is what the row
    /// adds to its modal sum at any instant (0 before the train and once it has left), with a
    /// magnitude for the rounding margin (see [`super::bounds`]). The part is piecewise linear
    /// in the head position between the table's rows and the row's jump events, so its
    /// extremes lie at those: each row of the table, and each event on both sides of its
    /// jump. Zero for every row without the static correction. Independent of the speed.
    pub(crate) fn static_ranges(&self) -> Vec<StaticRange> {
        let nd = self.static_rows.len();
        let zero = StaticRange {
            min: 0.0,
            max: 0.0,
            scale: 0.0,
        };
        if self.correction.is_empty() {
            return vec![zero; nd];
        }
        let mut events: Vec<Vec<JumpEvent>> = vec![Vec::new(); nd];
        for e in &self.jump_events {
            events[e.row].push(*e);
        }
        let table = &self.table;
        let rows = table.rows;
        let c = |k: usize, r: usize| self.correction[k * nd + r];
        // The kernel's reading of the table at head position `at` (see `run_blocks`).
        let inv_ds = 1.0 / table.spacing;
        let last_row = rows.saturating_sub(1).min(i32::MAX as usize) as f64;
        let read = |at: f64, r: usize| -> f64 {
            let u = at * inv_ds;
            let (k, f) = if u >= 0.0 && u < last_row {
                let k = u as i32;
                (k as usize, u - f64::from(k))
            } else {
                (rows.saturating_sub(2), 1.0)
            };
            c(k, r) + f * (c(k + 1, r) - c(k, r))
        };
        (0..nd)
            .into_par_iter()
            .map(|r| {
                let mut range = zero;
                // The jump part so far: [steps passed, slopes passed, their offsets].
                let mut jumps = [0.0_f64; 3];
                let ev = &events[r];
                let mut next = 0;
                // Each event on both sides of its jump, then the jump passed.
                let pass = |e: &JumpEvent, range: &mut StaticRange, j: &mut [f64; 3]| {
                    let cv = read(e.at, r);
                    let left = cv + (j[0] + (j[1] * e.at - j[2]));
                    let m = cv.abs() + j[0].abs() + (j[1] * e.at).abs() + j[2].abs();
                    range.take(left, m);
                    range.take(left + e.step, m + e.step.abs());
                    j[0] += e.step;
                    j[1] += e.slope;
                    j[2] += e.slope * e.at;
                };
                for k in 0..rows {
                    let sk = k as f64 * table.spacing;
                    while next < ev.len() && ev[next].at <= sk {
                        pass(&ev[next], &mut range, &mut jumps);
                        next += 1;
                    }
                    let [step, slope, offset] = jumps;
                    let cv = c(k, r);
                    let m = cv.abs() + step.abs() + (slope * sk).abs() + offset.abs();
                    range.take(cv + (step + (slope * sk - offset)), m);
                }
                for e in &ev[next..] {
                    pass(e, &mut range, &mut jumps);
                }
                range
            })
            .collect()
    }

    /// Per output, bounds on every value the passage with modal peaks `peaks` evaluates for
    /// it (at the steps, the corners and the jump events): (upper, lower) = (static max + B,
    /// static min - B) for a static-type output, (B, -B) for an acceleration, with B =
    /// sum_n |c_n| peak_n over the output's rows (both sides of a shear over a support), each
    /// widened by the rounding margin of [`super::bounds::margin`]. Unbounded when a peak is
    /// not finite. `ranges` from [`Prepared::static_ranges`].
    pub(crate) fn output_bounds(&self, ranges: &[StaticRange], peaks: &ModalPeaks) -> Vec<Bound> {
        let nb = self.table.blocks;
        let mut bounds = vec![
            Bound {
                upper: f64::NEG_INFINITY,
                lower: f64::INFINITY,
            };
            self.outputs.len()
        ];
        let weighted = |coef: &[Lane], p: &[f64]| -> f64 {
            let mut sum = 0.0;
            for (b, lane) in coef.iter().enumerate() {
                for j in 0..LANES {
                    sum += lane[j].abs() * p[b * LANES + j];
                }
            }
            sum
        };
        let mut widen = |k: usize, upper: f64, lower: f64| {
            let b = &mut bounds[k];
            b.upper = b.upper.max(upper);
            b.lower = b.lower.min(lower);
        };
        for (r, &k) in self.static_rows.iter().enumerate() {
            let m = weighted(&self.static_coef[r * nb..(r + 1) * nb], &peaks.vectors);
            let range = &ranges[r];
            let e = super::bounds::margin(m + range.scale);
            widen(k, range.max + m + e, range.min - m - e);
        }
        for (r, &k) in self.acceleration_rows.iter().enumerate() {
            let m = weighted(
                &self.acceleration_coef[r * nb..(r + 1) * nb],
                &peaks.accelerations,
            );
            let e = super::bounds::margin(m);
            widen(k, m + e, -m - e);
        }
        if !peaks.finite {
            bounds.fill(Bound::UNBOUNDED);
        }
        bounds
    }

    /// The modal peaks of one passage ([`ModalPeaks`]) from the head at x = 0, with no row
    /// evaluated: the modal pass alone, visiting every instant at which any row is evaluated.
    pub(crate) fn modal_peaks(&self, speed: f64, dt: f64, steps: usize) -> ModalPeaks {
        let mut peaks = ModalPeaks::new(self.table.blocks * LANES);
        let none = Rows {
            statics: &[],
            accelerations: &[],
        };
        self.run_rows((speed, dt, steps, 0.0), None, none, Some(&mut peaks));
        peaks
    }

    /// The running extremes of every row at the steps and between them, in row order.
    fn run_rows(
        &self,
        run: Run,
        record: Record<'_>,
        rows: Rows<'_>,
        peaks: Option<&mut ModalPeaks>,
    ) -> Extrema {
        // Where the processor has AVX, the same loop compiled for it: lane blocks of four
        // modes fill one register instead of two, and every value is formed by the same
        // operations in the same order (AVX has no fused multiply-add), so the results are the
        // same bits on any x86-64 (unit test). The check is cached after its first call.
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: `run_rows_avx` needs AVX, which the processor has (checked just above).
            #[allow(unsafe_code)]
            return unsafe { self.run_rows_avx(run, record, rows, peaks) };
        }
        self.run_rows_any(run, record, rows, peaks)
    }

    /// [`Prepared::run_rows_any`] compiled for AVX (see [`Prepared::run_rows`]).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    fn run_rows_avx(
        &self,
        run: Run,
        record: Record<'_>,
        rows: Rows<'_>,
        peaks: Option<&mut ModalPeaks>,
    ) -> Extrema {
        self.run_rows_any(run, record, rows, peaks)
    }

    /// The step loop for the table's block count, in the instruction set of its caller.
    #[inline(always)]
    fn run_rows_any(
        &self,
        run: Run,
        record: Record<'_>,
        rows: Rows<'_>,
        peaks: Option<&mut ModalPeaks>,
    ) -> Extrema {
        // A compile-time block count lets the compiler unroll the mode loops for the usual
        // cases (up to 24 modes); 0 is the general case.
        match self.table.blocks {
            1 => self.run_blocks::<1>(run, record, rows, peaks),
            2 => self.run_blocks::<2>(run, record, rows, peaks),
            3 => self.run_blocks::<3>(run, record, rows, peaks),
            4 => self.run_blocks::<4>(run, record, rows, peaks),
            5 => self.run_blocks::<5>(run, record, rows, peaks),
            6 => self.run_blocks::<6>(run, record, rows, peaks),
            _ => self.run_blocks::<0>(run, record, rows, peaks),
        }
    }

    /// The step loop with `NB` lane blocks of modes (0: read at run time), a chunk of
    /// [`CHUNK`] steps at a time: the modal pass takes the modal load from the table and
    /// advances every block over the chunk's steps, then each row is evaluated over the chunk
    /// in one pass (modal sums, the static correction with the exact jumps for static-type
    /// rows, the running extremes, the history when recorded).
    #[inline(always)]
    fn run_blocks<const NB: usize>(
        &self,
        (speed, dt, steps, head0): Run,
        mut record: Record<'_>,
        rows: Rows<'_>,
        mut peaks: Option<&mut ModalPeaks>,
    ) -> Extrema {
        let nb = if NB > 0 { NB } else { self.table.blocks };
        let nd = self.static_rows.len();
        let na = self.acceleration_rows.len();
        // The rows evaluated (all of them, or those a bound could not rule out), and whether
        // the modal peaks are tracked: then every instant any row would be evaluated at is
        // visited, evaluated rows or not.
        let all_static = rows.statics.len() == nd;
        let mut wanted = vec![false; nd];
        for &r in rows.statics {
            wanted[r] = true;
        }
        let tracking = peaks.is_some();
        let corners_wanted = (!rows.accelerations.is_empty() || tracking) && na > 0;
        let coef: Vec<StepCoefficients> = self
            .omegas
            .iter()
            .zip(&self.zetas)
            .map(|(&w, &z)| StepCoefficients::new(w, z, dt))
            .collect();
        let lanes =
            |f: &dyn Fn(usize) -> f64| to_lanes(&(0..coef.len()).map(f).collect::<Vec<f64>>());
        let (a00, a01) = (lanes(&|n| coef[n].a[0][0]), lanes(&|n| coef[n].a[0][1]));
        let (b00, b01) = (lanes(&|n| coef[n].b[0][0]), lanes(&|n| coef[n].b[0][1]));
        let (a10, a11) = (lanes(&|n| coef[n].a[1][0]), lanes(&|n| coef[n].a[1][1]));
        let (b10, b11) = (lanes(&|n| coef[n].b[1][0]), lanes(&|n| coef[n].b[1][1]));
        let cd = lanes(&|n| 2.0 * self.zetas[n] * self.omegas[n]);
        let ck = lanes(&|n| self.omegas[n] * self.omegas[n]);
        let corrected = !self.correction.is_empty();
        let inv_k = lanes(&|n| {
            if corrected {
                1.0 / (self.omegas[n] * self.omegas[n])
            } else {
                0.0
            }
        });
        let blocks: Vec<BlockCoef> = (0..nb)
            .map(|b| BlockCoef {
                a00: a00[b],
                a01: a01[b],
                b00: b00[b],
                b01: b01[b],
                a10: a10[b],
                a11: a11[b],
                b10: b10[b],
                b11: b11[b],
                cd: cd[b],
                ck: ck[b],
                inv_k: inv_k[b],
            })
            .collect();
        let blocks = &blocks[..nb];
        let zero = [0.0; LANES];
        let mut state = vec![
            BlockState {
                q: zero,
                v: zero,
                p0: zero,
            };
            nb
        ];
        let state = &mut state[..nb];
        let table = &self.table;
        let inv_ds = 1.0 / table.spacing;
        // The row below head position s and the interpolation weight, in both tables (the
        // zero rows past the end).
        // (floor(u) + 1 < rows is u < rows - 1; a table has far fewer than 2^31 rows, the
        // bound keeps the conversion exact regardless.)
        let last_row = table.rows.saturating_sub(1).min(i32::MAX as usize) as f64;
        let locate = |s: f64| -> (usize, f64) {
            let u = s * inv_ds;
            if u >= 0.0 && u < last_row {
                let k = u as i32;
                (k as usize, u - f64::from(k))
            } else {
                (table.rows, 0.0)
            }
        };
        let load_rows = |k: usize| -> (&[Lane], &[Lane]) {
            let rows = &table.values[k * nb..(k + 2) * nb];
            rows.split_at(nb)
        };
        // The kinks' ramps of the modal load (see [`LoadTable`]), advanced with the head
        // position: per block the slopes passed and their offsets, ramp = slope s - offset.
        // The step loop tests the next kink's position itself and calls `pass_kinks` only when
        // the head has reached it (likewise the jump events below): the test is all most
        // steps need.
        let kinks = &table.kinks;
        let mut kink_cursor = 0;
        let mut ramp_slope = vec![zero; nb];
        let mut ramp_offset = vec![zero; nb];
        let (ramp_slope, ramp_offset) = (&mut ramp_slope[..nb], &mut ramp_offset[..nb]);
        let mut next_kink = kinks.first().map_or(f64::INFINITY, |k| k.0);
        let pass_kinks = |s: f64,
                          cursor: &mut usize,
                          next: &mut f64,
                          ramp_slope: &mut [Lane],
                          ramp_offset: &mut [Lane]| {
            while *next <= s {
                let (at, slopes) = &kinks[*cursor];
                for b in 0..nb {
                    ramp_slope[b] = add(ramp_slope[b], slopes[b]);
                    ramp_offset[b] = add(ramp_offset[b], mul(slopes[b], [*at; LANES]));
                }
                *cursor += 1;
                *next = kinks.get(*cursor).map_or(f64::INFINITY, |k| k.0);
            }
        };
        let correction = &self.correction[..];
        let correction_rows =
            |k: usize| -> (&[f64], &[f64]) { correction[k * nd..(k + 2) * nd].split_at(nd) };
        // The exact jump part of the static-type rows (with the static correction only),
        // advanced with the head position: per row the steps passed, the slopes of the ramps
        // passed and their offsets.
        let events: &[JumpEvent] = if corrected { &self.jump_events } else { &[] };
        let mut event_cursor = 0;
        let mut next_event = events.first().map_or(f64::INFINITY, |e| e.at);
        let mut jump_step = vec![0.0; nd];
        let mut jump_slope = vec![0.0; nd];
        let mut jump_offset = vec![0.0; nd];
        let pass_events = |s: f64,
                           cursor: &mut usize,
                           next: &mut f64,
                           step: &mut [f64],
                           slope: &mut [f64],
                           offset: &mut [f64]| {
            while *next <= s {
                let e = events[*cursor];
                step[e.row] += e.step;
                slope[e.row] += e.slope;
                offset[e.row] += e.slope * e.at;
                *cursor += 1;
                *next = events.get(*cursor).map_or(f64::INFINITY, |e| e.at);
            }
        };
        let (dc, ac) = (&self.static_coef[..], &self.acceleration_coef[..]);
        let mut running = vec![Running::start(0); nd + na];
        let mut chunk = Chunk {
            z: vec![[0.0; CHUNK]; nb * LANES],
            acc: vec![[0.0; CHUNK]; nb * LANES],
            correction: vec![[0.0; CHUNK]; if corrected { nd } else { 0 }],
        };
        let mut values = [0.0; CHUNK];
        // Where a point force enters or leaves the beam the modal load has a corner, and so
        // has every acceleration: a peak there falls between two samples and a sampled peak
        // reads it up to half a step's change low. At each such instant (the table's kinks)
        // the acceleration rows are also evaluated, from the two states around it and the
        // exact modal load there (see [`modal_between`]).
        let mut between = vec![Between::start(0.0); nd + na];
        let (between_static, between_acc) = between.split_at_mut(nd);
        let mut prev_s = head0;
        let mut before = vec![
            BlockState {
                q: zero,
                v: zero,
                p0: zero,
            };
            nb
        ];
        let (mut p_at, mut acc_at) = (vec![zero; nb], vec![zero; nb]);
        // The modal vectors at the last jump event's instant (`z_at`, for head position
        // `z_at_s`): the events of several rows at one instant share them.
        let (mut z_at, mut z_at_s) = (vec![zero; nb], f64::NAN);
        // What the corners passed in a step add to its end state (see below).
        let (mut corner_q, mut corner_v) = (vec![zero; nb], vec![zero; nb]);
        let mut first = 0;
        let mut count = 0.0;
        while first <= steps {
            let n = (steps + 1 - first).min(CHUNK);
            let modes_z = &mut chunk.z[..nb * LANES];
            let modes_acc = &mut chunk.acc[..nb * LANES];
            for t in 0..n {
                let i = first + t;
                // i as f64, counted (exact below 2^53 steps).
                let s = if i == 0 {
                    head0
                } else {
                    head0 + speed * (count * dt)
                };
                count += 1.0;
                let (k, frac) = locate(s);
                let past = k == table.rows;
                let kinked = i > 0 && next_kink <= s;
                let kinks_from = kink_cursor;
                let evented = i > 0 && next_event <= s;
                if (kinked && na > 0) || evented {
                    before.copy_from_slice(state);
                }
                if next_kink <= s {
                    pass_kinks(s, &mut kink_cursor, &mut next_kink, ramp_slope, ramp_offset);
                }
                if kinked {
                    // The step takes the modal load linear between its ends, but a corner at
                    // fraction theta of it adds the ramp sigma (tau - tau_k) from there on
                    // (sigma = the kink's slope x v, per second): the end state gains the
                    // response to that ramp over the rest of the step, less the response to
                    // the part of it the linear load already holds, sigma (1 - theta) over the
                    // whole step. So a step with a force entering or leaving the beam is exact
                    // as well.
                    corner_q.fill(zero);
                    corner_v.fill(zero);
                    for (at, slopes) in &kinks[kinks_from..kink_cursor] {
                        let theta = ((at - prev_s) / (s - prev_s)).clamp(0.0, 1.0);
                        let rest = (1.0 - theta) * dt;
                        for (n, c) in coef.iter().enumerate() {
                            let (b, j) = (n / LANES, n % LANES);
                            let sigma = slopes[b][j] * speed;
                            let (rq, rv) = ramp_response(self.omegas[n], self.zetas[n], rest);
                            corner_q[b][j] += sigma * (rq - rest * c.b[0][1]);
                            corner_v[b][j] += sigma * (rv - rest * c.b[1][1]);
                        }
                    }
                }
                let (r0, r1) = load_rows(k);
                let w = [frac; LANES];
                for b in 0..nb {
                    let c = &blocks[b];
                    let st = &mut state[b];
                    let ramp = if past {
                        zero
                    } else {
                        sub(mul(ramp_slope[b], [s; LANES]), ramp_offset[b])
                    };
                    let a = r0[b];
                    let p = add(add(a, mul(w, sub(r1[b], a))), ramp);
                    let (z, acc) = if i == 0 {
                        // At rest at t = 0 the modal acceleration is the modal force.
                        st.p0 = p;
                        (sub(zero, mul(c.inv_k, p)), p)
                    } else {
                        let q = add(
                            add(mul(c.a00, st.q), mul(c.a01, st.v)),
                            add(mul(c.b00, st.p0), mul(c.b01, p)),
                        );
                        let v = add(
                            add(mul(c.a10, st.q), mul(c.a11, st.v)),
                            add(mul(c.b10, st.p0), mul(c.b11, p)),
                        );
                        st.q = q;
                        st.v = v;
                        st.p0 = p;
                        // Modal acceleration from the equation of motion.
                        (
                            sub(q, mul(c.inv_k, p)),
                            sub(sub(p, mul(c.cd, v)), mul(c.ck, q)),
                        )
                    };
                    for j in 0..LANES {
                        modes_z[b * LANES + j][t] = z[j];
                        modes_acc[b * LANES + j][t] = acc[j];
                    }
                }
                if kinked {
                    // The corners' part of the end state, added apart from the loop above so
                    // that the loop stays as lean as a step without a corner; then the step's
                    // modal vectors again.
                    for b in 0..nb {
                        let (c, st) = (&blocks[b], &mut state[b]);
                        st.q = add(st.q, corner_q[b]);
                        st.v = add(st.v, corner_v[b]);
                        let z = sub(st.q, mul(c.inv_k, st.p0));
                        let acc = sub(sub(st.p0, mul(c.cd, st.v)), mul(c.ck, st.q));
                        for j in 0..LANES {
                            modes_z[b * LANES + j][t] = z[j];
                            modes_acc[b * LANES + j][t] = acc[j];
                        }
                    }
                }
                if kinked && corners_wanted {
                    // The kinks passed in this step, each at fraction theta of it: the modal
                    // load there, then every acceleration row's value.
                    let passed = &kinks[kinks_from..kink_cursor];
                    for (at, _) in passed {
                        let (ka, fa) = locate(*at);
                        let ramps = (&ramp_slope[..], &ramp_offset[..], passed);
                        load_between(load_rows(ka), fa, ka == table.rows, *at, ramps, &mut p_at);
                        let theta = ((at - prev_s) / (s - prev_s)).clamp(0.0, 1.0);
                        modal_between(
                            Modal::Accelerations,
                            blocks,
                            &before,
                            state,
                            &p_at,
                            theta,
                            dt,
                            &mut acc_at,
                        );
                        let time = ((i - 1) as f64 + theta) * dt;
                        for &r in rows.accelerations {
                            let e = &mut between_acc[r];
                            e.take(lane_dot(&ac[r * nb..(r + 1) * nb], &acc_at), time);
                        }
                        if let Some(p) = peaks.as_deref_mut() {
                            for (b, x) in acc_at.iter().enumerate() {
                                ModalPeaks::take(&mut p.accelerations, &mut p.finite, b, x);
                            }
                        }
                    }
                }
                if corrected {
                    if evented {
                        // The jump events passed in this step, in order of head position: a
                        // force passing a break of a row's influence line, where the row's
                        // static value jumps (a shear under the force) or kinks (a moment),
                        // so its peak falls between two samples. Each is evaluated at its
                        // instant, on both sides: the modal vectors there (Hermite state,
                        // exact load, as the accelerations at the corners), the correction
                        // interpolated there and the jumps of the events before it, then the
                        // event's own step.
                        while next_event <= s {
                            let e = events[event_cursor];
                            let at = e.at;
                            let (ka, fa) = locate(at);
                            let theta = ((at - prev_s) / (s - prev_s)).clamp(0.0, 1.0);
                            let r = e.row;
                            if (wanted[r] || tracking) && at != z_at_s {
                                let passed = &kinks[kinks_from..kink_cursor];
                                let ramps = (&ramp_slope[..], &ramp_offset[..], passed);
                                let rows = load_rows(ka);
                                load_between(rows, fa, ka == table.rows, at, ramps, &mut p_at);
                                modal_between(
                                    Modal::Vectors,
                                    blocks,
                                    &before,
                                    state,
                                    &p_at,
                                    theta,
                                    dt,
                                    &mut z_at,
                                );
                                z_at_s = at;
                                if let Some(p) = peaks.as_deref_mut() {
                                    for (b, x) in z_at.iter().enumerate() {
                                        ModalPeaks::take(&mut p.vectors, &mut p.finite, b, x);
                                    }
                                }
                            }
                            // An event lies on the table (at most at its end, where the last
                            // force leaves), but `locate` counts the end's row as past it when
                            // the end falls on a row: the correction is read there, since the
                            // jumps passed are added to it.
                            let (kc, fc) = if ka == table.rows {
                                (table.rows - 2, 1.0)
                            } else {
                                (ka, fa)
                            };
                            if wanted[r] {
                                let (c0, c1) = correction_rows(kc);
                                let jump = jump_step[r] + (jump_slope[r] * at - jump_offset[r]);
                                let left = lane_dot(&dc[r * nb..(r + 1) * nb], &z_at)
                                    + (c0[r] + fc * (c1[r] - c0[r]) + jump);
                                let time = ((i - 1) as f64 + theta) * dt;
                                between_static[r].take(left, time);
                                between_static[r].take(left + e.step, time);
                            }
                            jump_step[r] += e.step;
                            jump_slope[r] += e.slope;
                            jump_offset[r] += e.slope * at;
                            event_cursor += 1;
                            next_event = events.get(event_cursor).map_or(f64::INFINITY, |e| e.at);
                        }
                    } else if next_event <= s {
                        pass_events(
                            s,
                            &mut event_cursor,
                            &mut next_event,
                            &mut jump_step,
                            &mut jump_slope,
                            &mut jump_offset,
                        );
                    }
                    let out = &mut chunk.correction[..];
                    let jumps = (s, &jump_step[..], &jump_slope[..], &jump_offset[..]);
                    // The correction rows at head position 0 with the jumps at the head; past
                    // the table the train has left: the correction rows and the jumps are zero.
                    let (c0, c1, w, jumps) = if i == 0 {
                        let (c0, c1) = correction_rows(0);
                        (c0, c1, 0.0, Some(jumps))
                    } else {
                        let (c0, c1) = correction_rows(k);
                        (c0, c1, frac, (!past).then_some(jumps))
                    };
                    if all_static {
                        step_correction(out, t, c0, c1, w, jumps);
                    } else {
                        step_correction_of(rows.statics, out, t, c0, c1, w, jumps);
                    }
                }
                prev_s = s;
            }
            if let Some(p) = peaks.as_deref_mut() {
                // Each mode's largest magnitudes over the chunk in locals, with no branch, so
                // the loop vectorises; a maximum does not depend on the order it is taken in.
                for (m, (z, acc)) in chunk.z.iter().zip(&chunk.acc).enumerate() {
                    let (mut top_z, mut top_acc, mut finite) =
                        (p.vectors[m], p.accelerations[m], true);
                    for t in 0..n {
                        let (a, b) = (z[t].abs(), acc[t].abs());
                        finite &= a.is_finite() & b.is_finite();
                        top_z = if a > top_z { a } else { top_z };
                        top_acc = if b > top_acc { b } else { top_acc };
                    }
                    p.finite &= finite;
                    p.vectors[m] = top_z;
                    p.accelerations[m] = top_acc;
                }
            }
            let values = &mut values[..n];
            for &r in rows.statics {
                let plus = chunk.correction.get(r);
                row_sums::<NB>(nb, &dc[r * nb..(r + 1) * nb], &chunk.z, plus, values);
                running[r].update(first, values);
                if let Some(h) = &mut record {
                    h[r][first..first + n].copy_from_slice(values);
                }
            }
            for &r in rows.accelerations {
                row_sums::<NB>(nb, &ac[r * nb..(r + 1) * nb], &chunk.acc, None, values);
                running[nd + r].update(first, values);
                if let Some(h) = &mut record {
                    h[nd + r][first..first + n].copy_from_slice(values);
                }
            }
            first += n;
        }
        (running, between)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The deck-like outputs of a two-span beam under a short train: every quantity at
    /// several sections, over the inner support and at the abutments.
    fn bounded_case(count: usize, corrected: bool) -> (Prepared, SolverOptions) {
        use crate::dynamics::Span;
        let span = Span {
            length: 20.0,
            ei: 6e10,
            mass: 15e3,
        };
        let beam = Beam {
            spans: vec![span, span],
        };
        let train = LoadTrain::cars("t", 3, 18.0, 400e3, 4);
        let mut outputs = vec![];
        for x in [0.0, 3.0, 7.5, 10.0, 20.0, 26.0, 30.0, 40.0] {
            outputs.extend([
                Output::deflection(x),
                Output::acceleration(x),
                Output::bending_moment(x),
                Output::shear(x),
                Output::rotation(x),
            ]);
        }
        outputs.extend([0.0, 20.0, 40.0].map(Output::reaction));
        prepared(&beam, &train, &outputs, count, corrected)
    }

    /// `outputs` of `beam` under `train` prepared with `count` modes, 2 % damping, with or
    /// without the static correction, and the options used.
    fn prepared(
        beam: &Beam,
        train: &LoadTrain,
        outputs: &[Output],
        count: usize,
        corrected: bool,
    ) -> (Prepared, SolverOptions) {
        use crate::dynamics::{ModeSelection, compute_modes};
        let modes = compute_modes(beam, &ModeSelection::Count(count)).unwrap();
        let options = SolverOptions {
            static_correction: corrected,
            ..SolverOptions::default()
        };
        let damping = Damping::Uniform(0.02);
        let prep = prepare(beam, &modes, &damping, train, outputs, &options).unwrap();
        (prep, options)
    }

    /// A run of some outputs gives each of them the bits of a run of all outputs (times and
    /// head positions included), and nothing for the others.
    #[test]
    fn a_run_of_some_outputs_gives_them_the_bits_of_a_run_of_all() {
        for (count, corrected) in [(3, true), (7, true), (3, false)] {
            let (prep, options) = bounded_case(count, corrected);
            let m = prep.outputs.len();
            for speed in [90.0 / 3.6, 233.0 / 3.6] {
                let (dt, steps) = prep.steps(speed, &options).unwrap();
                let (all, _) = prep.run(speed, dt, steps, false);
                for pick in [3_usize, 5, 7] {
                    let mask: Vec<bool> = (0..m).map(|k| k % pick == 1).collect();
                    let (some, _) = prep.run_selected(speed, dt, steps, false, 0.0, Some(&mask));
                    for k in 0..m {
                        let bits = |e: &Extremes| {
                            [e.max.value, e.max.time, e.max.head, e.min.value, e.min.time]
                                .map(f64::to_bits)
                        };
                        match some[k] {
                            Some(e) => {
                                assert!(mask[k]);
                                assert_eq!(bits(&e), bits(&all[k]), "output {k}");
                            }
                            None => assert!(!mask[k], "output {k} missing"),
                        }
                    }
                }
            }
        }
    }

    /// Every output's extremes over a passage (the steps, the corners and the jump events)
    /// lie within the bounds from the modal pass alone, at low and at resonant speeds, with
    /// and without the static correction; and the bounds are not vacuous: with one mode an
    /// acceleration is phi(x) times the modal acceleration, so its bound is its peak magnitude
    /// to the rounding margin.
    #[test]
    fn every_value_lies_within_its_bound_and_one_mode_attains_it() {
        for (count, corrected) in [(1, true), (3, true), (8, true), (3, false)] {
            let (prep, options) = bounded_case(count, corrected);
            let ranges = prep.static_ranges();
            for kmh in [40.0, 157.0, 260.0, 320.0] {
                let speed = kmh / 3.6;
                let (dt, steps) = prep.steps(speed, &options).unwrap();
                let peaks = prep.modal_peaks(speed, dt, steps);
                assert!(peaks.finite);
                let bounds = prep.output_bounds(&ranges, &peaks);
                let (all, _) = prep.run(speed, dt, steps, false);
                for (k, (b, e)) in bounds.iter().zip(&all).enumerate() {
                    assert!(b.upper.is_finite() && b.lower.is_finite());
                    assert!(
                        e.max.value <= b.upper && e.min.value >= b.lower,
                        "{count} modes, {kmh} km/h, output {k} ({:?}): [{}, {}] not in [{}, {}]",
                        prep.outputs[k],
                        e.min.value,
                        e.max.value,
                        b.lower,
                        b.upper
                    );
                    if count == 1 && prep.outputs[k].quantity == Quantity::Acceleration {
                        let peak = e.max.value.max(-e.min.value);
                        assert!(
                            (b.upper - peak).abs() <= 1e-8 * peak.max(1e-12),
                            "output {k}: bound {} against peak {peak}",
                            b.upper
                        );
                    }
                }
            }
        }
    }

    /// The static part's range over head positions is the exact crawl's (the quasi-static
    /// value of the output) to the table's interpolation, 0 included: the crawl extremes come
    /// from a separate golden-section search on the exact influence line.
    #[test]
    fn the_static_range_is_the_crawl_range() {
        let (prep, _) = bounded_case(3, true);
        let ranges = prep.static_ranges();
        for (r, &k) in prep.static_rows.iter().enumerate() {
            let crawl = prep.statics[k].expect("a static-type output has its crawl");
            let range = ranges[r];
            let scale = crawl.max.value.abs().max(crawl.min.value.abs());
            if scale == 0.0 {
                continue;
            }
            let (hi, lo) = (crawl.max.value.max(0.0), crawl.min.value.min(0.0));
            // A shear over the support has two rows, each of which lies within the output's
            // crawl; the others match it.
            assert!(
                range.max <= hi + 1e-4 * scale,
                "row {r}: {} > {hi}",
                range.max
            );
            assert!(
                range.min >= lo - 1e-4 * scale,
                "row {r}: {} < {lo}",
                range.min
            );
            let two_sided = prep.static_rows.iter().filter(|&&j| j == k).count() == 2;
            if !two_sided {
                assert!(
                    (range.max - hi).abs() <= 1e-3 * scale,
                    "row {r}: {} vs {hi}",
                    range.max
                );
                assert!(
                    (range.min - lo).abs() <= 1e-3 * scale,
                    "row {r}: {} vs {lo}",
                    range.min
                );
            }
        }
    }

    /// Every row of `prep`: (static-type rows, acceleration rows).
    fn every_row(prep: &Prepared) -> (Vec<usize>, Vec<usize>) {
        (
            (0..prep.static_rows.len()).collect(),
            (0..prep.acceleration_rows.len()).collect(),
        )
    }

    /// A deterministic spread of values of both signs and several magnitudes.
    fn value(i: usize) -> f64 {
        let x = (i as f64 * 0.618_033_988_749_895).fract() - 0.5;
        x * 10f64.powi((i % 7) as i32 - 3)
    }

    /// The row pass against the plain sums, mode by mode: sum_n c_n x_n(t) at every step of
    /// a chunk (the modes padded to whole lane blocks), to 1e-14 of the sum of magnitudes; the
    /// compile-time block count gives the same bits as the run-time one.
    #[test]
    fn row_sums_are_the_plain_dot_products() {
        for (count, steps) in [
            (3_usize, CHUNK),
            (3, 5),
            (7, CHUNK - 3),
            (20, CHUNK),
            (29, 17),
        ] {
            let nb = count.div_ceil(LANES);
            let c: Vec<f64> = (0..count).map(|n| value(31 + n)).collect();
            let x = |n: usize, t: usize| value(1000 + 37 * n + t);
            let mut modes = vec![[0.0; CHUNK]; nb * LANES];
            for (n, mode) in modes.iter_mut().enumerate().take(count) {
                for (t, v) in mode.iter_mut().enumerate().take(steps) {
                    *v = x(n, t);
                }
            }
            let coef = to_lanes(&c);
            let mut out = vec![f64::NAN; steps];
            row_sums::<0>(nb, &coef, &modes, None, &mut out);
            for (t, o) in out.iter().enumerate() {
                let plain: f64 = (0..count).map(|n| c[n] * x(n, t)).sum();
                let scale: f64 = (0..count).map(|n| (c[n] * x(n, t)).abs()).sum();
                assert!((o - plain).abs() <= 1e-14 * scale, "{o} vs {plain}");
            }
            let mut fixed = vec![f64::NAN; steps];
            match nb {
                1 => row_sums::<1>(nb, &coef, &modes, None, &mut fixed),
                2 => row_sums::<2>(nb, &coef, &modes, None, &mut fixed),
                5 => row_sums::<5>(nb, &coef, &modes, None, &mut fixed),
                _ => row_sums::<0>(nb, &coef, &modes, None, &mut fixed),
            }
            assert_eq!(fixed, out);
            // With an addend: the same sums, then the addend added, bit for bit.
            let plus: [f64; CHUNK] = std::array::from_fn(|t| value(2000 + t));
            let mut with = vec![f64::NAN; steps];
            row_sums::<0>(nb, &coef, &modes, Some(&plus), &mut with);
            for t in 0..steps {
                assert_eq!(with[t].to_bits(), (out[t] + plus[t]).to_bits());
            }
        }
    }

    /// The correction pass against the plain formula: interpolated static value plus the
    /// jumps' steps and ramps, or nothing of the jumps past the table, to rounding.
    #[test]
    fn the_correction_pass_is_the_plain_formula() {
        let n = 9;
        let c0: Vec<f64> = (0..n).map(|r| value(50 + r)).collect();
        let c1: Vec<f64> = (0..n).map(|r| value(80 + r)).collect();
        let step: Vec<f64> = (0..n).map(|r| value(110 + r)).collect();
        let slope: Vec<f64> = (0..n).map(|r| value(140 + r)).collect();
        let offset: Vec<f64> = (0..n).map(|r| value(170 + r)).collect();
        let (s, frac) = (12.5, 0.375);
        let t = 17;
        let mut with = vec![[f64::NAN; CHUNK]; n];
        step_correction(
            &mut with,
            t,
            &c0,
            &c1,
            frac,
            Some((s, &step, &slope, &offset)),
        );
        let mut without = vec![[f64::NAN; CHUNK]; n];
        step_correction(&mut without, t, &c0, &c1, frac, None);
        let (with, without): (Vec<f64>, Vec<f64>) =
            with.iter().zip(&without).map(|(a, b)| (a[t], b[t])).unzip();
        for r in 0..n {
            let stat = c0[r] + frac * (c1[r] - c0[r]);
            let jump = step[r] + slope[r] * s - offset[r];
            // To rounding: 1e-15 of the magnitudes summed.
            let scale = c0[r].abs() + c1[r].abs();
            let jump_scale = step[r].abs() + (slope[r] * s).abs() + offset[r].abs();
            assert!((with[r] - (stat + jump)).abs() <= 1e-15 * (scale + jump_scale));
            assert!((without[r] - stat).abs() <= 1e-15 * scale);
        }
    }

    /// The step loop compiled for AVX gives the same bits as the baseline build: every
    /// extreme (value and step) and every history value of every kind of row (the static
    /// correction with jumps under forces, a shear over the inner support, accelerations), for
    /// a compile-time block count (20 modes) and the general one (30 modes), with and without
    /// the static correction. Vector width changes how many values one instruction forms, not
    /// how any value is formed (no fused multiply-add, no reordering). On a processor without
    /// AVX both calls take the baseline build and the test shows nothing.
    #[test]
    fn the_avx_build_gives_the_baseline_bits() {
        use crate::dynamics::Span;
        let span = Span {
            length: 25.0,
            ei: 1.2e11,
            mass: 18e3,
        };
        let beam = Beam {
            spans: vec![span, span],
        };
        let train = LoadTrain::cars("t", 2, 24.768, 690e3, 4);
        let outputs = [
            Output::deflection(12.5),
            Output::rotation(0.0),
            Output::bending_moment(25.0),
            Output::shear(25.0),
            Output::shear(31.25),
            Output::reaction(25.0),
            Output::acceleration(12.5),
            Output::acceleration(37.5),
        ];
        for (count, corrected) in [(20, true), (30, true), (20, false)] {
            let (prep, options) = prepared(&beam, &train, &outputs, count, corrected);
            let speed = 250.0 / 3.6;
            let (dt, steps) = prep.steps(speed, &options).unwrap();
            let rows = prep.static_rows.len() + prep.acceleration_rows.len();
            let mut dispatched = vec![vec![0.0; steps + 1]; rows];
            let mut baseline = vec![vec![0.0; steps + 1]; rows];
            let (st, ac) = every_row(&prep);
            let all = Rows {
                statics: &st,
                accelerations: &ac,
            };
            let run = (speed, dt, steps, -0.3);
            let (a, a_between) = prep.run_rows(run, Some(&mut dispatched), all, None);
            let (b, b_between) = prep.run_rows_any(run, Some(&mut baseline), all, None);
            let bits = |r: &Running| (r.max.0.to_bits(), r.max.1, r.min.0.to_bits(), r.min.1);
            assert_eq!(
                a.iter().map(bits).collect::<Vec<_>>(),
                b.iter().map(bits).collect::<Vec<_>>()
            );
            let between_bits = |r: &Between| [r.max.0, r.max.1, r.min.0, r.min.1].map(f64::to_bits);
            assert_eq!(
                a_between.iter().map(between_bits).collect::<Vec<_>>(),
                b_between.iter().map(between_bits).collect::<Vec<_>>()
            );
            // Not vacuous either: every acceleration row and every static-type row with jump
            // events has values between the steps (with the correction: the moment and the
            // shears here), and only those.
            let nd = prep.static_rows.len();
            for (r, e) in a_between.iter().enumerate() {
                let evented = corrected && prep.jump_events.iter().any(|j| j.row == r);
                assert_eq!(e.max.0 > e.min.0, r >= nd || evented, "row {r}");
            }
            assert_eq!(
                (0..nd)
                    .filter(|&r| prep.jump_events.iter().any(|j| j.row == r))
                    .count(),
                4
            );
            for (x, y) in dispatched.iter().zip(&baseline) {
                assert!(x.iter().zip(y).all(|(u, v)| u.to_bits() == v.to_bits()));
            }
            // Not a vacuous comparison: the rows moved.
            assert!(a.iter().all(|r| r.max.0 > r.min.0));
        }
    }

    /// A jump event where the last force leaves the beam, with the end of the table on a row
    /// (25 m span, forces 7 m apart, rows every 0.5 m: the end at head position 32 m is row
    /// 64): the right reaction's value just before the force leaves is the force itself, read
    /// with the correction of that row. Reading the row as past the table (no correction, but
    /// the first force's jump of -F kept) gave a minimum near -F at a crawl, where the true
    /// reaction never drops below zero by more than its small dynamic part.
    #[test]
    fn an_event_at_the_end_of_the_table_reads_its_last_row() {
        use crate::dynamics::{ModeSelection, PointForce, Span, compute_modes};
        let beam = Beam {
            spans: vec![Span {
                length: 25.0,
                ei: 1.2e11,
                mass: 18e3,
            }],
        };
        let force = 100e3;
        let train = LoadTrain {
            name: "two forces".into(),
            forces: vec![
                PointForce { offset: 0.0, force },
                PointForce { offset: 7.0, force },
            ],
            patches: vec![],
        };
        let modes = compute_modes(&beam, &ModeSelection::Count(3)).unwrap();
        let options = SolverOptions {
            load_table_spacing: Some(0.5),
            ..SolverOptions::default()
        };
        let outputs = [Output::reaction(25.0), Output::reaction(0.0)];
        let prep = prepare(
            &beam,
            &modes,
            &Damping::Uniform(0.02),
            &train,
            &outputs,
            &options,
        )
        .unwrap();
        // The end (32 m) is the last data row, which `locate` counts as past.
        assert_eq!(prep.table.rows, 65);
        assert!(prep.jump_events.iter().any(|e| e.at == 32.0));
        let speed = 2.0;
        let (dt, steps) = prep.steps(speed, &options).unwrap();
        let (extremes, _) = prep.run(speed, dt, steps, false);
        for e in &extremes {
            // Both forces on the span with one at a support: F (1 + 18 / 25) at most.
            assert!(e.min.value > -0.01 * force, "{e:?}");
            assert!((e.max.value / (force * (1.0 + 18.0 / 25.0)) - 1.0).abs() < 0.01);
        }
    }

    /// The chunked extremes against a plain scan of all steps: the largest and smallest value
    /// of a series with the first step that reaches it, whatever the chunk boundaries, ties
    /// (values rounded to 0.1) and zeros of either sign included.
    #[test]
    fn extremes_keep_the_first_step_of_each_extreme() {
        for steps in [1_usize, 7, 200, 3 * CHUNK + 5] {
            let at = |i: usize| {
                let v = (value(i * 13) * 1e3).round() / 10.0;
                if v == 0.0 && i % 2 == 1 { -0.0 } else { v }
            };
            let series: Vec<f64> = (0..steps).map(at).collect();
            let mut run = Running::start(0);
            for (c, values) in series.chunks(CHUNK).enumerate() {
                run.update(c * CHUNK, values);
            }
            let mut plain = Running::start(0);
            for (i, &v) in series.iter().enumerate() {
                if v > plain.max.0 {
                    plain.max = (v, i);
                }
                if v < plain.min.0 {
                    plain.min = (v, i);
                }
            }
            assert_eq!(run.max.1, plain.max.1);
            assert_eq!(run.min.1, plain.min.1);
            assert_eq!(run.max.0.to_bits(), plain.max.0.to_bits());
            assert_eq!(run.min.0.to_bits(), plain.min.0.to_bits());
        }
    }
}
