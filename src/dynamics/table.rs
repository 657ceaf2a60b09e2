//! The tabulated modal load and the static correction table, in lane blocks of modes: what a
//! passage reads at every time step, built once per train and beam (in parallel over head
//! positions). Never steps in time; the step loop lives in `kernel`.

use super::hermite::{Break, HermiteField};
use super::loads::LoadTrain;
use super::modes::Modes;
use super::statics::train_deflection;
use rayon::prelude::*;

/// Modes are processed in blocks of this many lanes so the step loop vectorises.
pub(crate) const LANES: usize = 4;
pub(crate) type Lane = [f64; LANES];

#[inline(always)]
pub(crate) fn add(a: Lane, b: Lane) -> Lane {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
}

#[inline(always)]
pub(crate) fn sub(a: Lane, b: Lane) -> Lane {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
}

#[inline(always)]
pub(crate) fn mul(a: Lane, b: Lane) -> Lane {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]]
}

/// Splits per-mode values into zero-padded lane blocks.
pub(crate) fn to_lanes(values: &[f64]) -> Vec<Lane> {
    values
        .chunks(LANES)
        .map(|c| {
            let mut lane = [0.0; LANES];
            lane[..c.len()].copy_from_slice(c);
            lane
        })
        .collect()
}

/// Modal load of the whole train against head position, tabulated once and interpolated
/// linearly: P_n(s) = sum_i F_i phi_n(s - o_i) + sum_j q_j ∫ phi_n over the loaded part of
/// patch j. A point force entering or leaving the beam puts a kink in P_n (phi_n is zero at an
/// end but its slope is not), which linear interpolation would smear over a row; so the table
/// holds P_n minus the ramps of those kinks ([`LoadTable::kinks`]), which the step loop adds
/// back exactly while the head is on the table. Stored as `rows` x `blocks` lane blocks,
/// `spacing` apart from head position 0; the static correction table has the same rows. The
/// spacing does not depend on the speed, so one table serves every speed of a sweep alike.
pub(crate) struct LoadTable {
    pub spacing: f64,
    pub rows: usize,
    pub blocks: usize,
    pub values: Vec<Lane>,
    /// The kinks of P at head positions `at` (ascending): from there on P holds the ramp
    /// `slope` x (s - at) (lane blocks, N/(m sqrt(kg))) that the table leaves out.
    pub kinks: Vec<(f64, Vec<Lane>)>,
}

impl LoadTable {
    /// Rows `spacing` (m) apart from head position 0 until the train has left.
    pub fn new(modes: &Modes, count: usize, train: &LoadTrain, spacing: f64) -> Self {
        let len = modes.length;
        let end = len + train.length();
        let rows = (end / spacing).ceil() as usize + 1;
        let blocks = count.div_ceil(LANES);
        // A force entering adds the ramp F phi_n'(0) x, one leaving F (-phi_n'(l)) (x - l).
        let enter: Vec<f64> = (0..count).map(|n| modes.shape_slope(n, 0.0)).collect();
        let leave: Vec<f64> = (0..count).map(|n| -modes.shape_slope(n, len)).collect();
        let mut kinks: Vec<(f64, Vec<Lane>)> = train
            .forces
            .iter()
            .flat_map(|p| {
                let scaled =
                    |v: &[f64]| to_lanes(&v.iter().map(|d| p.force * d).collect::<Vec<_>>());
                [(p.offset, scaled(&enter)), (p.offset + len, scaled(&leave))]
            })
            .collect();
        kinks.sort_by(|a, b| a.0.total_cmp(&b.0));
        // Prefix sums over the kinks: slopes and slope x position of the first i.
        let at: Vec<f64> = kinks.iter().map(|k| k.0).collect();
        let mut slope_sum = vec![vec![0.0; count]];
        let mut offset_sum = vec![vec![0.0; count]];
        for (a, slopes) in &kinks {
            let flat: Vec<f64> = slopes.iter().flatten().copied().collect();
            let (last_s, last_o) = (slope_sum.last().unwrap(), offset_sum.last().unwrap());
            let next_s: Vec<f64> = (0..count).map(|n| last_s[n] + flat[n]).collect();
            let next_o: Vec<f64> = (0..count).map(|n| last_o[n] + flat[n] * a).collect();
            slope_sum.push(next_s);
            offset_sum.push(next_o);
        }
        // Two zero rows after the last: head positions past the end read zeros without a branch.
        let mut values = vec![[0.0; LANES]; (rows + 2) * blocks];
        values[..rows * blocks]
            .par_chunks_mut(blocks)
            .enumerate()
            .for_each_init(
                || (vec![0.0; count], vec![0.0; count]),
                |(shape, sum), (k, row)| {
                    let s = k as f64 * spacing;
                    sum.iter_mut().for_each(|v| *v = 0.0);
                    for p in &train.forces {
                        let x = s - p.offset;
                        if x > 0.0 && x < len {
                            modes.shapes_into(x, shape);
                            for (v, phi) in sum.iter_mut().zip(shape.iter()) {
                                *v += p.force * phi;
                            }
                        }
                    }
                    // Less the ramps of the kinks passed (the step loop's test: at or past).
                    let i = at.partition_point(|&a| a <= s);
                    for (n, v) in sum.iter_mut().enumerate() {
                        *v -= slope_sum[i][n] * s - offset_sum[i][n];
                    }
                    for p in &train.patches {
                        let (front, back) = (s - p.offset, s - p.offset - p.length);
                        if front > 0.0 && back < len {
                            for (n, v) in sum.iter_mut().enumerate() {
                                *v += p.intensity * modes.shape_integral(n, back, front);
                            }
                        }
                    }
                    row.copy_from_slice(&to_lanes(sum));
                },
            );
        LoadTable {
            spacing,
            rows,
            blocks,
            values,
            kinks,
        }
    }
}

/// The point forces' part S(s) = sum_i F_i sum_m [s - o_i past xi_m] (J_m + K_m (s - o_i -
/// xi_m)) of the breaks (jumps J_m, kinks K_m) of a line (see [`correction_table`]) with the
/// head at s (m), at the same side of a node as the line itself in [`train_deflection`] (the
/// value from the right, at the last node from the left). A force keeps its steps and ramps
/// after it leaves the beam: the line minus them is then continuous with a continuous slope
/// (a shear line jumps by +1 at its section and falls back to zero continuously), and the step
/// loop drops both terms once the head is past the table.
pub(crate) fn force_steps(breaks: &[Break], train: &LoadTrain, s: f64) -> f64 {
    let mut sum = 0.0;
    for p in &train.forces {
        let x = s - p.offset;
        for b in breaks {
            if (b.last && x > b.at) || (!b.last && x >= b.at) {
                sum += p.force * (b.jump + b.kink * (x - b.at));
            }
        }
    }
    sum
}

/// Quasi-static remainder of the modes left out of the superposition (the mode-acceleration
/// method: Clough and Penzien 1993, Dynamics of Structures, 2nd ed.; Fryba 1972 for moving
/// loads) of each static-type output row: r = sum c_n (q_n - P_n / omega_n²) + r_st(s), where
/// r_st is the exact static value with the train's head at s (m), from the output's influence
/// line `lines[r]`, c_n the output's modal row (phi_n(x) for the deflection) and P_n the modal
/// load of the step. The step loop forms the modal sum on q_n - P_n / omega_n² (the same P_n
/// it integrates with), and this table holds r_st alone, on the rows of `table` (`spacing`
/// apart), interpolated linearly: whenever every q_n is quasi-static (q_n = P_n /
/// omega_n²) the result is the interpolated exact static value. Stored as `correction[row * rows_out + r]`, with two zero rows after the last
/// (past the end of the table the train has left and both terms vanish).
///
/// A line that jumps (a shear under its section, a reaction or an end shear where a force
/// enters or leaves) gives a static value that jumps whenever a point force passes the jump,
/// and a line with a kink (a moment under its section) a value with a sharp peak there;
/// interpolating either between rows would smear it over a row. So the part of the breaks
/// `breaks[r]` due to point forces ([`force_steps`]) is left out of the table, which stays
/// smooth, and the step loop adds it exactly at every step while the head is on the table
/// (past it both vanish: every force has left).
pub(crate) fn correction_table(
    table: &LoadTable,
    lines: &[HermiteField],
    breaks: &[Vec<Break>],
    train: &LoadTrain,
    len: f64,
) -> Vec<f64> {
    let np = lines.len();
    if np == 0 {
        return Vec::new();
    }
    let mut values = vec![0.0; (table.rows + 2) * np];
    values[..table.rows * np]
        .par_chunks_mut(np)
        .enumerate()
        .for_each(|(j, row)| {
            let s = j as f64 * table.spacing;
            for (p, out) in row.iter_mut().enumerate() {
                *out =
                    train_deflection(&lines[p], train, s, len) - force_steps(&breaks[p], train, s);
            }
        });
    values
}
