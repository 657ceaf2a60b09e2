//! The tabulated modal load and the static correction table, in lane blocks of modes: what a
//! passage reads at every time step, built once per train and beam (in parallel over head
//! positions). Never steps in time; the step loop lives in `kernel`.

use super::hermite::{Break, HermiteField};
use super::loads::LoadTrain;
use super::modes::Modes;
use super::statics::{forces_ascend, train_deflection_of, with_patches};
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
/// head at s (m), at the same side of a node as the line itself in [`super::statics::train_deflection`] (the
/// value from the right, at the last node from the left). A force keeps its steps and ramps
/// after it leaves the beam: the line minus them is then continuous with a continuous slope
/// (a shear line jumps by +1 at its section and falls back to zero continuously), and the step
/// loop drops both terms once the head is past the table.
///
/// `ascending` is [`forces_ascend`] of the train: then the forces that have reached no break
/// yet (a tail of the list) are not visited; the others are summed in list order, so the sum
/// is the same to the bit.
pub(crate) fn force_steps(breaks: &[Break], train: &LoadTrain, ascending: bool, s: f64) -> f64 {
    let Some(first) = breaks.iter().map(|b| b.at).reduce(f64::min) else {
        return 0.0;
    };
    let forces = if ascending {
        // Every term needs x >= b.at for some break, so x >= the first break.
        &train.forces[..train.forces.partition_point(|p| s - p.offset >= first)]
    } else {
        &train.forces[..]
    };
    let mut sum = 0.0;
    for p in forces {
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
/// One line's column of [`correction_table`]: at each row j (head at s = j `spacing`, m) the
/// static value [`super::statics::train_deflection`] less [`force_steps`]. Where the forces
/// ascend in offset, each force is taken over the rows where it is on the beam, its element
/// walked forward rather than bisected ([`HermiteField::value_from`]), and each force's steps
/// over the rows past each break; every row still sums its terms in the order of the plain
/// formula from 0 (forces in list order, then patches; steps by force, then break), so each
/// value is the same to the bit.
fn correction_column(
    line: &HermiteField,
    breaks: &[Break],
    train: &LoadTrain,
    ascending: bool,
    rows: usize,
    spacing: f64,
    len: f64,
) -> Vec<f64> {
    let head = |j: usize| j as f64 * spacing;
    let mut w = vec![0.0; rows];
    if ascending {
        for p in &train.forces {
            // The first row at or after the force's entry (x = s - offset >= 0), found from an
            // estimate and then by the test itself.
            let mut j = ((p.offset / spacing).floor().max(0.0) as usize).min(rows);
            while j > 0 && head(j - 1) - p.offset >= 0.0 {
                j -= 1;
            }
            let mut hint = 0;
            while j < rows {
                let x = head(j) - p.offset;
                if x > len {
                    break;
                }
                if x >= 0.0 {
                    w[j] += p.force * line.value_from(&mut hint, x);
                }
                j += 1;
            }
        }
        for (j, v) in w.iter_mut().enumerate() {
            *v = with_patches(line, train, head(j), *v);
        }
    } else {
        for (j, v) in w.iter_mut().enumerate() {
            *v = train_deflection_of(line, train, false, head(j), len);
        }
    }
    // Lines that only jump (a shear, a reaction) add a constant F J per force past a jump, so
    // rows with the same forces past each jump have the same sum: it is formed again only
    // where that changes.
    let jumps_only = ascending && breaks.iter().all(|b| b.kink == 0.0);
    let past = |s: f64| -> Vec<usize> {
        breaks
            .iter()
            .map(|b| {
                train.forces.partition_point(|p| {
                    let x = s - p.offset;
                    (b.last && x > b.at) || (!b.last && x >= b.at)
                })
            })
            .collect()
    };
    if jumps_only {
        let mut last: Option<(Vec<usize>, f64)> = None;
        for (j, v) in w.iter_mut().enumerate() {
            let s = head(j);
            let now = past(s);
            let steps = match &last {
                Some((before, sum)) if *before == now => *sum,
                _ => {
                    let sum = force_steps(breaks, train, ascending, s);
                    last = Some((now, sum));
                    sum
                }
            };
            *v -= steps;
        }
        return w;
    }
    // Otherwise each force and break in list order, over the rows from the first where the
    // force is past the break (the test holds from there on: x grows with the row): every row
    // gets the terms of `force_steps` in its order, from 0, so the same sum to the bit.
    let mut steps = vec![0.0; rows];
    for p in &train.forces {
        for b in breaks {
            let passed = |j: usize| {
                let x = head(j) - p.offset;
                (b.last && x > b.at) || (!b.last && x >= b.at)
            };
            let (mut lo, mut hi) = (0, rows);
            while lo < hi {
                let mid = lo + (hi - lo) / 2;
                if passed(mid) {
                    hi = mid;
                } else {
                    lo = mid + 1;
                }
            }
            for (j, sum) in steps.iter_mut().enumerate().skip(lo) {
                let x = head(j) - p.offset;
                *sum += p.force * (b.jump + b.kink * (x - b.at));
            }
        }
    }
    for (v, s) in w.iter_mut().zip(&steps) {
        *v -= s;
    }
    w
}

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
    let ascending = forces_ascend(train);
    let rows = table.rows;
    let mut values = vec![0.0; (rows + 2) * np];
    // A few lines at a time, each line's column in parallel, then stored row by row: the
    // extra memory is a few columns, not a second table.
    let group = 4 * rayon::current_num_threads().max(1);
    for (g, chunk) in lines.chunks(group).enumerate() {
        let columns: Vec<Vec<f64>> = chunk
            .par_iter()
            .enumerate()
            .map(|(i, line)| {
                let p = g * group + i;
                correction_column(line, &breaks[p], train, ascending, rows, table.spacing, len)
            })
            .collect();
        for (i, column) in columns.iter().enumerate() {
            let p = g * group + i;
            for (j, v) in column.iter().enumerate() {
                values[j * np + p] = *v;
            }
        }
    }
    values
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::statics::{influence_lines, train_deflection_of};
    use crate::dynamics::{Beam, ModeSelection, Patch, Quantity, Span, compute_modes};

    /// The correction table, formed a column at a time with each force taken over the rows
    /// where it is on the beam, its steps formed again only where they change, is the plain
    /// formula (at every row, every force's static value, then the patches, less every force's
    /// steps) to the bit: for lines that jump (shears, reactions), kink (moments) or neither
    /// (deflection, rotation), on a two-span beam, under forces in ascending order of offset,
    /// the same forces in another order (the plain path) and forces with a patch.
    #[test]
    fn the_correction_table_is_the_plain_formula_to_the_bit() {
        let span = |length| Span {
            length,
            ei: 6e10,
            mass: 15e3,
        };
        let beam = Beam {
            spans: vec![span(20.0), span(30.0)],
        };
        let len = beam.length();
        let modes = compute_modes(&beam, &ModeSelection::Count(3)).unwrap();
        let sections = [
            (Quantity::BendingMoment, 7.5),
            (Quantity::BendingMoment, 20.0),
            (Quantity::BendingMoment, 31.0),
            (Quantity::Shear, 7.5),
            (Quantity::Shear, 20.0),
            (Quantity::Reaction, 0.0),
            (Quantity::Reaction, 20.0),
            (Quantity::Reaction, 50.0),
            (Quantity::Deflection, 10.0),
            (Quantity::Rotation, 0.0),
        ];
        let lines: Vec<HermiteField> = sections
            .iter()
            .flat_map(|&(q, x)| influence_lines(&beam, q, x).unwrap())
            .map(|(line, _)| line)
            .collect();
        let breaks: Vec<Vec<Break>> = lines.iter().map(HermiteField::breaks).collect();
        assert!(breaks.iter().any(|b| b.iter().any(|b| b.kink != 0.0)));
        assert!(
            breaks
                .iter()
                .any(|b| !b.is_empty() && b.iter().all(|b| b.kink == 0.0))
        );
        let ascending = LoadTrain::cars("t", 4, 18.7, 610e3, 4);
        let mut shuffled = ascending.clone();
        shuffled.forces.swap(0, 5);
        shuffled.forces.swap(3, 11);
        let mut patched = ascending.clone();
        patched.patches.push(Patch {
            offset: 6.0,
            length: 9.5,
            intensity: 25e3,
        });
        for (name, train) in [
            ("ascending", &ascending),
            ("shuffled", &shuffled),
            ("patched", &patched),
        ] {
            assert_eq!(forces_ascend(train), name != "shuffled");
            let table = LoadTable::new(&modes, modes.len(), train, 0.037);
            let got = correction_table(&table, &lines, &breaks, train, len);
            let np = lines.len();
            assert_eq!(got.len(), (table.rows + 2) * np);
            for j in 0..table.rows {
                let s = j as f64 * table.spacing;
                for p in 0..np {
                    let plain = train_deflection_of(&lines[p], train, false, s, len)
                        - force_steps(&breaks[p], train, false, s);
                    assert_eq!(
                        got[j * np + p].to_bits(),
                        plain.to_bits(),
                        "{name}: line {p} at s = {s} m"
                    );
                }
            }
            assert!(got[table.rows * np..].iter().all(|&v| v == 0.0));
        }
    }
}
