//! Exact statics of the continuous beam: influence lines of deflection, rotation, bending
//! moment, shear and support reactions, point and uniform loads, and the quasi-static envelope
//! (signed extremes) of a crawling train for every static-type output. Exact because the FE
//! mesh has a node at every support and at the evaluation point, so the Hermite cubics
//! reproduce the exact piecewise-cubic deflection line and the exact nodal displacements under
//! any force; no modal truncation is involved.

use super::beam::Beam;
use super::error::AnalysisError;
use super::hermite::{HermiteField, Mesh};
use super::loads::{LoadTrain, PointForce};
use super::output::{Output, Quantity, StaticExtreme, StaticExtremes};
use nalgebra::{Cholesky, DVector, Dyn};

/// The peak quasi-static deflection at one point while the train crawls over the beam.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StaticPeak {
    /// Evaluation point, m.
    pub x: f64,
    /// Peak |w| over all head positions, m (positive: the largest absolute value).
    pub max_deflection: f64,
    /// Signed deflection at that head position, m (downward positive).
    pub signed_deflection: f64,
    /// Head position at which it occurs, m.
    pub head_position: f64,
}

/// Influence line of the deflection at `x`: by Maxwell's reciprocity the deflection at x due
/// to a unit force at xi equals the deflection at xi due to a unit force at x, which is the
/// exact solution of K w = e_x (m/N). `None` for an invalid beam or x off the beam.
pub(crate) fn influence_line(beam: &Beam, x: f64) -> Option<HermiteField> {
    unit_load_line(beam, x, 0)
}

/// Influence line of the rotation w' at `x`: by Betti's reciprocal theorem the rotation at x
/// due to a unit force at xi equals the deflection at xi due to a unit moment at x (the load
/// conjugate to the rotation degree of freedom), the exact solution of K w = e_(theta, x)
/// (rad/N). Exact because under nodal loads the deflection is cubic between nodes. Supports
/// are allowed: the rotation is free there. `None` for an invalid beam or x off the beam.
pub(crate) fn rotation_influence_line(beam: &Beam, x: f64) -> Option<HermiteField> {
    unit_load_line(beam, x, 1)
}

/// The deflection line under a unit load on degree of freedom `dof` (0: deflection, 1:
/// rotation) of a node at x.
fn unit_load_line(beam: &Beam, x: f64, dof: usize) -> Option<HermiteField> {
    beam.validate().ok()?;
    let len = beam.length();
    if !(0.0..=len).contains(&x) {
        return None;
    }
    let per_span = vec![1; beam.spans.len()];
    let mesh = Mesh::new(beam, &per_span, &[x]);
    let (k, _m, map) = mesh.assemble();
    let node = mesh
        .nodes
        .iter()
        .position(|&p| (p - x).abs() <= 1e-9 * len)?;
    let mut f = DVector::zeros(k.nrows());
    match map[2 * node + dof] {
        Some(i) => f[i] = 1.0,
        // A deflection on a support: zero for any load.
        None => {
            return Some(HermiteField::new(
                mesh.nodes.clone(),
                vec![0.0; mesh.nodes.len()],
                vec![0.0; mesh.nodes.len()],
            ));
        }
    }
    let w = k.cholesky()?.solve(&f);
    Some(mesh.field(&map, w.as_slice()))
}

/// The beam cut at x: a mesh with one element per span and a node at x, its factored
/// stiffness and the node of x.
struct Cut {
    mesh: Mesh,
    map: Vec<Option<usize>>,
    chol: Cholesky<f64, Dyn>,
    node: usize,
}

/// Nodal (deflection, rotation) pairs.
type Nodal = Vec<[f64; 2]>;

impl Cut {
    fn new(beam: &Beam, x: f64) -> Option<Cut> {
        beam.validate().ok()?;
        let len = beam.length();
        if !(0.0..=len).contains(&x) {
            return None;
        }
        let per_span = vec![1; beam.spans.len()];
        let mesh = Mesh::new(beam, &per_span, &[x]);
        let (k, _m, map) = mesh.assemble();
        let node = mesh
            .nodes
            .iter()
            .position(|&p| (p - x).abs() <= 1e-9 * len)?;
        let chol = k.cholesky()?;
        Some(Cut {
            mesh,
            map,
            chol,
            node,
        })
    }

    fn size(&self) -> usize {
        self.chol.l_dirty().nrows()
    }

    /// Nodal values of K^-1 b (zero on the supports' deflections).
    fn solve(&self, b: &DVector<f64>) -> Nodal {
        let z = self.chol.solve(b);
        (0..self.mesh.nodes.len())
            .map(|n| [0, 1].map(|d| self.map[2 * n + d].map_or(0.0, |i| z[i])))
            .collect()
    }

    /// The row b on the free DOFs with b . u = the internal force (bending moment -EI w'' when
    /// `moment`, else shear -EI w''') at the left end (`start`) or the right end of element e,
    /// from the element's Hermite cubic: exact when no load acts inside that element.
    fn internal_row(&self, e: usize, start: bool, moment: bool) -> DVector<f64> {
        let h = self.mesh.nodes[e + 1] - self.mesh.nodes[e];
        let ei = self.mesh.ei[e];
        let (h2, h3) = (h * h, h * h * h);
        let c = match (moment, start) {
            (true, true) => [-6.0 / h2, -4.0 / h, 6.0 / h2, -2.0 / h],
            (true, false) => [6.0 / h2, 2.0 / h, -6.0 / h2, 4.0 / h],
            (false, _) => [12.0 / h3, 6.0 / h2, -12.0 / h3, 6.0 / h2],
        };
        let mut b = DVector::zeros(self.size());
        for (j, cj) in c.iter().enumerate() {
            if let Some(i) = self.map[2 * e + j] {
                b[i] = -ei * cj;
            }
        }
        b
    }

    /// Influence line (nodal) of the internal force at x for loads left of x (from the
    /// unloaded element right of x) and for loads right of x (from the element left of x); by
    /// Maxwell-Betti the line of b . u is the deflection under the load b, K z = b. Zero where
    /// the element does not exist (beyond an end).
    fn internal_lines(&self, moment: bool) -> (Nodal, Nodal) {
        let nn = self.mesh.nodes.len();
        let zero = vec![[0.0; 2]; nn];
        let from_right = if self.node + 1 < nn {
            self.solve(&self.internal_row(self.node, true, moment))
        } else {
            zero.clone()
        };
        let from_left = if self.node > 0 {
            self.solve(&self.internal_row(self.node - 1, false, moment))
        } else {
            zero
        };
        (from_right, from_left)
    }

    /// Influence line (nodal) of the upward reaction of the support at the cut's node
    /// (Müller-Breslau: the deflection line for a unit displacement of that support): the
    /// reaction is f_c - K_cf u_f, so its line is 1 at the support and -K_ff^-1 K_fc elsewhere.
    fn reaction_line(&self) -> Nodal {
        let j = self.node;
        let mut kfc = DVector::zeros(self.size());
        for (e, local) in [(j.checked_sub(1), 2), (Some(j), 0)] {
            let Some(e) = e.filter(|&e| e + 1 < self.mesh.nodes.len()) else {
                continue;
            };
            let ke = super::hermite::element_stiffness(
                self.mesh.ei[e],
                self.mesh.nodes[e + 1] - self.mesh.nodes[e],
            );
            for (a, row) in ke.iter().enumerate() {
                if let Some(i) = self.map[2 * e + a] {
                    kfc[i] += row[local];
                }
            }
        }
        let mut line = self.solve(&kfc);
        for v in line.iter_mut().flatten() {
            *v = -*v;
        }
        line[j][0] = 1.0;
        line
    }

    fn on_support(&self) -> bool {
        self.mesh.supported.contains(&self.node)
    }

    /// The field equal to `left` on the elements left of the node and `right` on the others.
    fn join(&self, left: &Nodal, right: &Nodal) -> HermiteField {
        let ends = (0..self.mesh.nodes.len() - 1)
            .map(|e| {
                let src = if e < self.node { left } else { right };
                [src[e][0], src[e][1], src[e + 1][0], src[e + 1][1]]
            })
            .collect();
        HermiteField::from_ends(self.mesh.nodes.clone(), ends)
    }
}

fn combine(a: &Nodal, b: &Nodal, sign: f64) -> Nodal {
    a.iter()
        .zip(b)
        .map(|(p, q)| [p[0] + sign * q[0], p[1] + sign * q[1]])
        .collect()
}

/// Which side of x an influence line belongs to: the value just left of x, just right of it,
/// or either (the quantity does not jump at x for a load elsewhere).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Side {
    Left,
    Right,
    Both,
}

/// The exact static influence lines of a static-type quantity at `x` (its value at x under a
/// unit force at xi, as a function of xi), one per side of x that must be tracked: two for a
/// shear over an inner support (V(x-) and V(x+) differ by the reaction; the section's shear is
/// the one of larger magnitude), one otherwise. Bending moment and shear come from the element
/// next to x on the side away from the load (where the Hermite cubic is exact), so the moment
/// line is continuous with a unit kink at x and the shear line jumps by 1 at x (Müller-Breslau);
/// a reaction line is the deflection for a unit support displacement. Errors for x off the
/// beam, a reaction away from a support, or a quantity without a static value.
pub(crate) fn influence_lines(
    beam: &Beam,
    quantity: Quantity,
    x: f64,
) -> Result<Vec<(HermiteField, Side)>, AnalysisError> {
    let outside = AnalysisError::PointOutsideBeam {
        x,
        length: beam.length(),
    };
    let single = |line: Option<HermiteField>| line.map(|l| vec![(l, Side::Both)]);
    let lines = match quantity {
        Quantity::Deflection => single(influence_line(beam, x)),
        Quantity::Rotation => single(rotation_influence_line(beam, x)),
        Quantity::Acceleration => return Err(AnalysisError::NoStaticValue { quantity }),
        Quantity::BendingMoment => Cut::new(beam, x).map(|cut| {
            let (left, right) = cut.internal_lines(true);
            let mut line = cut.join(&left, &right);
            // The moment line is continuous at x: one value for both sides.
            let n = cut.node;
            if n > 0 && n + 1 < cut.mesh.nodes.len() {
                let w = 0.5 * (left[n][0] + right[n][0]);
                let mut ends = line.ends().to_vec();
                ends[n - 1][2] = w;
                ends[n][0] = w;
                line = HermiteField::from_ends(cut.mesh.nodes.clone(), ends);
            }
            vec![(line, Side::Both)]
        }),
        Quantity::Shear => Cut::new(beam, x).map(|cut| {
            let (left, right) = cut.internal_lines(false);
            if !cut.on_support() {
                return vec![(cut.join(&left, &right), Side::Both)];
            }
            let rho = cut.reaction_line();
            let nn = cut.mesh.nodes.len();
            let mut out = Vec::new();
            if cut.node > 0 {
                out.push((cut.join(&combine(&left, &rho, -1.0), &right), Side::Left));
            }
            if cut.node + 1 < nn {
                out.push((cut.join(&left, &combine(&right, &rho, 1.0)), Side::Right));
            }
            out
        }),
        Quantity::Reaction => match Cut::new(beam, x) {
            Some(cut) if cut.on_support() => {
                let rho = cut.reaction_line();
                Some(vec![(cut.join(&rho, &rho), Side::Both)])
            }
            Some(_) => return Err(AnalysisError::NotASupport { x }),
            None => None,
        },
    };
    lines.ok_or(outside)
}

/// The value of larger magnitude (the first on a tie).
fn larger(a: f64, b: f64) -> f64 {
    if b.abs() > a.abs() { b } else { a }
}

/// Exact static value of a static-type `quantity` at `x` (m) under a force `force` (N,
/// downward positive) at `at` (m); for a shear over a support the side of larger magnitude.
/// NaN for a quantity without a static value (acceleration), an invalid beam, x off the beam
/// or a reaction away from a support.
pub fn static_value(beam: &Beam, quantity: Quantity, force: f64, at: f64, x: f64) -> f64 {
    match influence_lines(beam, quantity, x) {
        Ok(lines) => lines
            .iter()
            .map(|(l, _)| force * l.value(at))
            .reduce(larger)
            .unwrap_or(f64::NAN),
        Err(_) => f64::NAN,
    }
}

/// Exact static deflection at `x` (m) under a force `force` (N, downward positive) at `at`
/// (m); Euler-Bernoulli statics of the continuous beam (three-moment equation equivalent).
/// NaN for an invalid beam or x off the beam.
pub fn static_deflection_point(beam: &Beam, force: f64, at: f64, x: f64) -> f64 {
    match influence_line(beam, x) {
        Some(line) => force * line.value(at),
        None => f64::NAN,
    }
}

/// Exact static deflection at `x` (m) under a uniform load `intensity` (N/m) on the spans with
/// `loaded_spans[i] == true` (missing entries count as unloaded). NaN for an invalid beam or x
/// off the beam.
pub fn static_deflection_udl(beam: &Beam, intensity: f64, loaded_spans: &[bool], x: f64) -> f64 {
    let Some(line) = influence_line(beam, x) else {
        return f64::NAN;
    };
    let supports = beam.supports();
    (0..beam.spans.len())
        .filter(|&i| loaded_spans.get(i).copied().unwrap_or(false))
        .map(|i| intensity * line.integral(supports[i], supports[i + 1]))
        .sum()
}

/// Exact static value of a static-type `quantity` at `x` (m) under a uniform load
/// `intensity` (N/m, downward positive) on the spans with `loaded_spans[i] == true` (missing
/// entries count as unloaded): the integral of its influence line over the loaded spans; for a
/// shear over a support the side of larger magnitude. NaN where [`static_value`] is.
pub fn static_value_udl(
    beam: &Beam,
    quantity: Quantity,
    intensity: f64,
    loaded_spans: &[bool],
    x: f64,
) -> f64 {
    let Ok(lines) = influence_lines(beam, quantity, x) else {
        return f64::NAN;
    };
    let supports = beam.supports();
    lines
        .iter()
        .map(|(line, _)| {
            (0..beam.spans.len())
                .filter(|&i| loaded_spans.get(i).copied().unwrap_or(false))
                .map(|i| intensity * line.integral(supports[i], supports[i + 1]))
                .sum::<f64>()
        })
        .reduce(larger)
        .unwrap_or(f64::NAN)
}

/// Static deflection at the point of `line` with the train's head at `head` (m).
pub(crate) fn train_deflection(line: &HermiteField, train: &LoadTrain, head: f64, len: f64) -> f64 {
    train_deflection_of(line, train, forces_ascend(train), head, len)
}

/// Whether the train's point forces come in ascending order of offset (as the constructors
/// and the train library give them): then the forces on a beam at any head position are one
/// run of the list ([`on_beam`]).
pub(crate) fn forces_ascend(train: &LoadTrain) -> bool {
    train.forces.is_sorted_by(|a, b| a.offset <= b.offset)
}

/// The run of `forces` (ascending in offset) on a beam of length `len` (m) with the head at
/// `head` (m): those with 0 <= head - offset <= len, found by bisection with that very test,
/// so the run holds exactly the forces the test admits, in list order.
pub(crate) fn on_beam(forces: &[PointForce], head: f64, len: f64) -> std::ops::Range<usize> {
    let start = forces.partition_point(|p| head - p.offset > len);
    let end = start + forces[start..].partition_point(|p| head - p.offset >= 0.0);
    start..end
}

/// [`train_deflection`] with `ascending` = [`forces_ascend`] of the train known: where the
/// forces ascend, only those on the beam are visited, in list order, so the sum is the same
/// to the bit.
pub(crate) fn train_deflection_of(
    line: &HermiteField,
    train: &LoadTrain,
    ascending: bool,
    head: f64,
    len: f64,
) -> f64 {
    let forces = if ascending {
        &train.forces[on_beam(&train.forces, head, len)]
    } else {
        &train.forces[..]
    };
    let mut w = 0.0;
    for p in forces {
        let x = head - p.offset;
        if (0.0..=len).contains(&x) {
            w += p.force * line.value(x);
        }
    }
    with_patches(line, train, head, w)
}

/// `w` plus the deflection at the point of `line` under each of the train's patches with the
/// head at `head` (m), added in list order (the patches' part of [`train_deflection`]).
pub(crate) fn with_patches(line: &HermiteField, train: &LoadTrain, head: f64, mut w: f64) -> f64 {
    for p in &train.patches {
        let (front, back) = (head - p.offset, head - p.offset - p.length);
        w += p.intensity * line.integral(back, front);
    }
    w
}

/// Samples of the crawl curve on each of its polynomial pieces.
const SAMPLES_PER_PIECE: usize = 16;
/// How far before a piece's end (as a fraction of the piece) the crawl takes the piece's
/// left-hand limit there: the curve is a polynomial on the piece, so the value differs from the
/// limit by about this fraction of the piece's change, far below any figure reported.
const LEFT_LIMIT: f64 = 1e-9;
/// Candidate maxima of the sampled crawl curve refined by golden-section search.
const REFINED_CANDIDATES: usize = 4;
/// Refuse a crawl needing more load evaluations per point (head positions x loads) than this.
pub const MAX_CRAWL_EVALUATIONS: usize = 500_000_000;

/// Golden-section search of the maximum of `f` on [a, b] in `iterations` steps (the bracket
/// shrinks by 0.618 each: 60 leave 3e-13 of it, 70 2e-15); returns (position, value).
pub(crate) fn golden_max(
    f: &dyn Fn(f64) -> f64,
    mut a: f64,
    mut b: f64,
    iterations: usize,
) -> (f64, f64) {
    let g = 0.5 * (5.0_f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..iterations {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    let s = 0.5 * (a + b);
    (s, f(s))
}

/// Quasi-static envelope: for each point, the peak |w| while the train crawls from entry to
/// exit, with the head position where it occurs (the larger-magnitude extreme of
/// [`crawl_extremes`]). Points off the beam give NaN; points on a support give zero. Errors
/// with [`AnalysisError::CrawlTooLarge`] when the pieces x samples x loads would exceed
/// [`MAX_CRAWL_EVALUATIONS`] per point.
pub fn static_deflection_envelope(
    beam: &Beam,
    train: &LoadTrain,
    points: &[f64],
) -> Result<Vec<StaticPeak>, AnalysisError> {
    check_crawl(beam, train)?;
    let len = beam.length();
    Ok(points
        .iter()
        .map(|&x| match influence_line(beam, x) {
            Some(line) => {
                let peak = crawl_extremes(&line, train, len).peak();
                StaticPeak {
                    x,
                    max_deflection: peak.value.abs(),
                    signed_deflection: peak.value,
                    head_position: peak.head,
                }
            }
            None => StaticPeak {
                x,
                max_deflection: f64::NAN,
                signed_deflection: f64::NAN,
                head_position: f64::NAN,
            },
        })
        .collect())
}

/// The quasi-static crawl curve itself: the exact static deflection at `x` (m, downward
/// positive, m) with the head of `train` at each of `heads` (m from the start of the beam;
/// head positions beyond the beam carry only the loads still on it). Its largest |w| over a
/// fine enough set of head positions is [`static_deflection_envelope`]'s peak, whose head
/// position it also reproduces; a report draws it beside the dynamic history (head = v t).
/// Errors with [`AnalysisError::PointOutsideBeam`] for x off the beam.
pub fn static_deflection_crawl(
    beam: &Beam,
    train: &LoadTrain,
    x: f64,
    heads: &[f64],
) -> Result<Vec<f64>, AnalysisError> {
    let len = beam.length();
    let line = influence_line(beam, x).ok_or(AnalysisError::PointOutsideBeam { x, length: len })?;
    Ok(heads
        .iter()
        .map(|&s| train_deflection(&line, train, s, len))
        .collect())
}

/// Refuses a crawl of `train` over `beam` that would need more than [`MAX_CRAWL_EVALUATIONS`]
/// load evaluations per influence line.
pub(crate) fn check_crawl(beam: &Beam, train: &LoadTrain) -> Result<(), AnalysisError> {
    let loads = train.forces.len() + train.patches.len();
    // Upper bound of the breakpoints: (supports + the point) x (forces + patch ends) + the ends.
    let nodes = beam.spans.len() + 2;
    let breaks = nodes
        .saturating_mul(train.forces.len() + 2 * train.patches.len())
        .saturating_add(2);
    let positions = breaks.saturating_mul(SAMPLES_PER_PIECE).saturating_add(1);
    if positions.saturating_mul(loads.max(1)) > MAX_CRAWL_EVALUATIONS {
        return Err(AnalysisError::CrawlTooLarge {
            positions,
            loads,
            limit: MAX_CRAWL_EVALUATIONS,
        });
    }
    Ok(())
}

/// Signed extremes of the quasi-static crawl of the quantity whose influence line is `line`
/// (on a beam `len` m long), with the head positions where they occur. The crawl curve
/// v(s) = sum F_i IL(s - o_i) + sum q_j ∫ IL is a polynomial of degree <= 4 between the head
/// positions where a load (or a patch end) passes a node of the influence line (a support or
/// the point itself), so it is sampled 16 times on each such piece (however short: a tiny span
/// costs no more than a long one) and the largest local maxima of |v|, and the largest of each
/// sign, are refined by golden-section search, which finds them to round-off. The caller
/// bounds the work with [`check_crawl`].
pub(crate) fn crawl_extremes(line: &HermiteField, train: &LoadTrain, len: f64) -> StaticExtremes {
    let end = len + train.length();
    let mut cuts = vec![0.0, end];
    for &n in line.nodes() {
        cuts.extend(train.forces.iter().map(|p| n + p.offset));
        for p in &train.patches {
            cuts.push(n + p.offset);
            cuts.push(n + p.offset + p.length);
        }
    }
    cuts.retain(|s| (0.0..=end).contains(s));
    cuts.sort_by(f64::total_cmp);
    cuts.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * end);
    let ascending = forces_ascend(train);
    let w = |s: f64| train_deflection_of(line, train, ascending, s, len);
    let mut samples: Vec<(f64, f64)> = Vec::with_capacity(cuts.len() * (SAMPLES_PER_PIECE + 1));
    for piece in cuts.windows(2) {
        let (a, b) = (piece[0], piece[1]);
        for k in 0..SAMPLES_PER_PIECE {
            let s = a + (b - a) * k as f64 / SAMPLES_PER_PIECE as f64;
            samples.push((s, w(s)));
        }
        // The limit from the left at the piece's end: where a line jumps (a shear as a force
        // passes its section), the value at the cut is the right-hand one, and the extreme
        // of the other side is only approached, never sampled, from within the piece.
        let s = b - LEFT_LIMIT * (b - a);
        if s > a {
            samples.push((s, w(s)));
        }
    }
    samples.push((end, w(end)));
    // Local maxima of |v| among the samples, largest first.
    let n = samples.len();
    let mut candidates: Vec<usize> = (0..n)
        .filter(|&i| {
            let here = samples[i].1.abs();
            (i == 0 || samples[i - 1].1.abs() <= here)
                && (i + 1 == n || samples[i + 1].1.abs() <= here)
        })
        .collect();
    candidates.sort_by(|&i, &j| samples[j].1.abs().total_cmp(&samples[i].1.abs()));
    // The first sample of largest and of smallest value.
    let (mut hi, mut lo) = (samples[0], samples[0]);
    for &(s, v) in &samples {
        if v > hi.1 {
            hi = (s, v);
        }
        if v < lo.1 {
            lo = (s, v);
        }
    }
    let f = |s: f64| w(s).abs();
    // The largest candidates, then the largest of each sign if not among them.
    let mut refine: Vec<usize> = candidates
        .iter()
        .take(REFINED_CANDIDATES)
        .copied()
        .collect();
    for positive in [true, false] {
        let top = candidates
            .iter()
            .find(|&&i| (samples[i].1 > 0.0) == positive && samples[i].1 != 0.0);
        if let Some(&i) = top
            && !refine.contains(&i)
        {
            refine.push(i);
        }
    }
    for i in refine {
        let a = samples[i.saturating_sub(1)].0;
        let b = samples[(i + 1).min(n - 1)].0;
        let (s, _) = golden_max(&f, a, b, 60);
        let ws = w(s);
        if ws > hi.1 {
            hi = (s, ws);
        }
        if ws < lo.1 {
            lo = (s, ws);
        }
    }
    StaticExtremes {
        max: StaticExtreme {
            value: hi.1,
            head: hi.0,
        },
        min: StaticExtreme {
            value: lo.1,
            head: lo.0,
        },
    }
}

/// The exact quasi-static crawl extremes of every static-type output (`None` for the others,
/// such as acceleration). Positions must lie on the beam (supports allowed); off the beam
/// gives [`AnalysisError::PointOutsideBeam`].
pub fn static_envelope(
    beam: &Beam,
    train: &LoadTrain,
    outputs: &[Output],
) -> Result<Vec<Option<StaticExtremes>>, AnalysisError> {
    check_crawl(beam, train)?;
    let len = beam.length();
    outputs
        .iter()
        .map(|o| {
            if !o.quantity.is_static_type() {
                return Ok(None);
            }
            let lines = influence_lines(beam, o.quantity, o.x)?;
            Ok(lines
                .iter()
                .map(|(line, _)| crawl_extremes(line, train, len))
                .reduce(|a, b| a.merge(&b)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Span;

    /// The golden-section search finds the maximum of a unimodal function inside its bracket
    /// (a parabola's vertex at 0.3 on [0, 1], sin's at pi / 2 on [0, 3]): the value to
    /// rounding, the position to where the values near a maximum stop differing in f64
    /// (about sqrt(2^-52) = 1.5e-8 of the curvature scale), and with few iterations no closer
    /// than the bracket they leave (0.618^n of it).
    #[test]
    fn golden_section_finds_the_maximum_to_its_bracket() {
        let parabola = |x: f64| 2.0 - (x - 0.3) * (x - 0.3);
        let (x, v) = golden_max(&parabola, 0.0, 1.0, 60);
        assert!((x - 0.3).abs() < 3e-8, "{x}");
        assert!((v - 2.0).abs() <= 4.0 * f64::EPSILON);
        let (x, v) = golden_max(&f64::sin, 0.0, 3.0, 70);
        assert!((x - std::f64::consts::FRAC_PI_2).abs() < 3e-8, "{x}");
        assert!((v - 1.0).abs() <= f64::EPSILON);
        // Ten iterations leave a bracket of 0.618^10 = 0.0081 of [0, 1]: the position is
        // within it, and not yet at the vertex.
        let (x, _) = golden_max(&parabola, 0.0, 1.0, 10);
        assert!((x - 0.3).abs() < 0.0082 && (x - 0.3).abs() > 1e-6, "{x}");
    }

    #[test]
    fn point_load_at_midspan_of_simple_span() {
        let beam = Beam {
            spans: vec![Span {
                length: 10.0,
                ei: 2e9,
                mass: 1.0,
            }],
        };
        let w = static_deflection_point(&beam, 1e5, 5.0, 5.0);
        let want = 1e5 * 1000.0 / (48.0 * 2e9);
        assert!((w - want).abs() < 1e-12 * want.abs().max(1.0) + 1e-15);
        assert!(static_deflection_point(&beam, 1.0, 5.0, 11.0).is_nan());
        let env = static_deflection_envelope(&beam, &LoadTrain::single("p", 1e5), &[5.0]).unwrap();
        assert!((env[0].max_deflection - want).abs() < 1e-9 * want);
        assert!((env[0].head_position - 5.0).abs() < 1e-6);
    }

    /// The crawl curve of one force P over a simple span l at midspan is the influence line
    /// P a (3 l² - 4 a²) / (48 EI) for the force at a <= l/2 (Timoshenko and Gere 1961), zero
    /// before the head enters and after it leaves; its peak is the envelope's, P l³ / (48 EI).
    #[test]
    fn crawl_curve_of_one_force_is_the_influence_line() {
        let (l, ei, p) = (10.0, 2e9, 1e5);
        let beam = Beam {
            spans: vec![Span {
                length: l,
                ei,
                mass: 1.0,
            }],
        };
        let train = LoadTrain::single("p", p);
        let heads = [-1.0, 0.0, 2.0, 4.0, 5.0, 7.0, 10.0, 11.0];
        let w = static_deflection_crawl(&beam, &train, l / 2.0, &heads).unwrap();
        for (&s, &w) in heads.iter().zip(&w) {
            let a = if s <= l / 2.0 { s } else { l - s };
            let want = if (0.0..=l).contains(&s) {
                p * a * (3.0 * l * l - 4.0 * a * a) / (48.0 * ei)
            } else {
                0.0
            };
            assert!(
                (w - want).abs() <= 1e-9 * p * l.powi(3) / (48.0 * ei),
                "{s}: {w} vs {want}"
            );
        }
        let env = static_deflection_envelope(&beam, &train, &[l / 2.0]).unwrap();
        assert!((w[4] - env[0].max_deflection).abs() < 1e-12 * env[0].max_deflection);
        assert!(static_deflection_crawl(&beam, &train, 11.0, &heads).is_err());
    }

    /// The shear at a section jumps by the force as the force passes it: on a simple span l
    /// under one force P, the shear at x takes every value of P (1 - a/l) for a > x and of
    /// -P a/l for a < x (Timoshenko and Gere 1961), so the crawl's extremes at mid-span are +P/2
    /// and -P/2, both reached only as limits beside the jump, and at x = l/4 +3P/4 and -P/4.
    /// Sampling the pieces alone (not their left limits) gave -0.469 P at mid-span.
    #[test]
    fn the_shear_crawl_reaches_both_sides_of_the_jump() {
        let (l, p) = (20.0, 1e5);
        let beam = simple(l, 2e9);
        let train = LoadTrain::single("p", p);
        let env = static_envelope(
            &beam,
            &train,
            &[Output::shear(l / 2.0), Output::shear(l / 4.0)],
        )
        .unwrap();
        let mid = env[0].expect("static type");
        let quarter = env[1].expect("static type");
        for (got, want) in [
            (mid.max.value, 0.5 * p),
            (mid.min.value, -0.5 * p),
            (quarter.max.value, 0.75 * p),
            (quarter.min.value, -0.25 * p),
        ] {
            assert!((got - want).abs() <= 1e-6 * p, "{got} against {want}");
        }
    }

    /// A span of 1 µm next to a 25 m span: the two close supports clamp the long span, which
    /// becomes a propped cantilever with w(l/2) = 7 P l³ / (768 EI) under a central force
    /// (Timoshenko and Gere 1961; 1e-5 relative allowed for the 1 µm span's flexibility). The
    /// crawl is sampled per polynomial piece, so it takes no longer than for ordinary spans
    /// (a grid of 1/2000 of the shortest span took minutes), and its peak must match a dense
    /// scan of the influence line (2.5 mm spacing: error < 1e-7 relative near the smooth max).
    #[test]
    fn a_tiny_span_crawls_fast_and_exactly() {
        let span = |length: f64| Span {
            length,
            ei: 2e9,
            mass: 1.0,
        };
        let (l, p) = (25.0, 1e5);
        let beam = Beam {
            spans: vec![span(1e-6), span(l)],
        };
        let x = 1e-6 + l / 2.0;
        let want = 7.0 * p * l.powi(3) / (768.0 * 2e9);
        let w = static_deflection_point(&beam, p, x, x);
        assert!((w / want - 1.0).abs() < 1e-5, "{w} against {want}");
        let start = std::time::Instant::now();
        let env = static_deflection_envelope(&beam, &LoadTrain::single("p", p), &[x]).unwrap();
        assert!(start.elapsed().as_secs_f64() < 5.0);
        let dense = (0..=10_000)
            .map(|i| static_deflection_point(&beam, p, 1e-6 + l * i as f64 / 1e4, x))
            .fold(0.0, f64::max);
        assert!(env[0].max_deflection >= w);
        assert!((env[0].max_deflection / dense - 1.0).abs() < 1e-7);
    }

    #[test]
    fn a_crawl_beyond_the_limit_is_an_error() {
        let beam = Beam {
            spans: vec![
                Span {
                    length: 10.0,
                    ei: 2e9,
                    mass: 1.0,
                };
                3
            ],
        };
        let train = LoadTrain::cars("long", 5000, 4.0, 1e5, 4);
        match static_deflection_envelope(&beam, &train, &[5.0]) {
            Err(AnalysisError::CrawlTooLarge {
                positions,
                loads,
                limit,
            }) => {
                assert_eq!(loads, 20_000);
                assert_eq!(limit, MAX_CRAWL_EVALUATIONS);
                assert!(positions * loads > limit);
            }
            other => panic!("expected CrawlTooLarge, got {other:?}"),
        }
    }

    fn simple(l: f64, ei: f64) -> Beam {
        Beam {
            spans: vec![Span {
                length: l,
                ei,
                mass: 1.0,
            }],
        }
    }

    /// End rotations of a simple span: theta_A = P a b (l + b) / (6 EI l) under a force P at a
    /// (b = l - a), so PL²/(16 EI) for a mid-span force, and the largest over force positions
    /// PL²/(9 sqrt(3) EI) at b = l / sqrt(3) (Timoshenko and Gere 1961, Mechanics of Materials,
    /// simple-beam table; Gere and Goodno 2009, Appendix G, case 5). Influence lines are exact
    /// statics, so 1e-12 relative; the crawl's golden-section peak to 1e-9.
    #[test]
    fn end_rotation_of_a_simple_span() {
        let (l, ei, p) = (10.0, 2e9, 1e5);
        let beam = simple(l, ei);
        let mid = p * l * l / (16.0 * ei);
        let rot = |at: f64, x: f64| static_value(&beam, Quantity::Rotation, p, at, x);
        assert!(
            (rot(5.0, 0.0) / mid - 1.0).abs() < 1e-12,
            "{}",
            rot(5.0, 0.0)
        );
        assert!((rot(5.0, l) / -mid - 1.0).abs() < 1e-12);
        assert!(rot(5.0, 5.0).abs() < 1e-12 * mid);
        let a = 3.0;
        let b = l - a;
        let want = p * a * b * (l + b) / (6.0 * ei * l);
        assert!((rot(a, 0.0) / want - 1.0).abs() < 1e-12);
        assert!(static_value(&beam, Quantity::Acceleration, p, a, 0.0).is_nan());
        let train = LoadTrain::single("p", p);
        let env =
            static_envelope(&beam, &train, &[Output::rotation(0.0), Output::rotation(l)]).unwrap();
        let top = p * l * l / (9.0 * 3.0_f64.sqrt() * ei);
        let left = env[0].unwrap();
        assert!(
            (left.max.value / top - 1.0).abs() < 1e-9,
            "{}",
            left.max.value
        );
        assert!((left.max.head - l * (1.0 - 1.0 / 3.0_f64.sqrt())).abs() < 1e-4);
        assert!(left.min.value.abs() < 1e-12 * top);
        let right = env[1].unwrap();
        assert!((right.min.value / -top - 1.0).abs() < 1e-9);
        assert!((right.min.head - l / 3.0_f64.sqrt()).abs() < 1e-4);
    }

    /// Two equal continuous spans, a force P at the middle of span 1: the support moment is
    /// M_B = 3 P l / 32 (three-moment equation; Ghali and Neville, Structural Analysis, table of
    /// continuous beams), and span 2, a simple span under that end moment, rotates at B by
    /// theta_B = -M_B l / (3 EI) = -P l² / (32 EI) (it lifts next to the loaded span).
    #[test]
    fn rotation_over_the_middle_support_of_two_spans() {
        let (l, ei, p) = (20.0, 3e9, 2e5);
        let s = Span {
            length: l,
            ei,
            mass: 1.0,
        };
        let beam = Beam { spans: vec![s, s] };
        let got = static_value(&beam, Quantity::Rotation, p, l / 2.0, l);
        let want = -p * l * l / (32.0 * ei);
        assert!((got / want - 1.0).abs() < 1e-12, "{got} against {want}");
        // Deflection on that support: zero, its crawl too.
        let env =
            static_envelope(&beam, &LoadTrain::single("p", p), &[Output::deflection(l)]).unwrap();
        assert_eq!(env[0].unwrap().peak_abs(), 0.0);
    }
}
