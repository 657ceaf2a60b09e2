//! The static load models of EN 1991-2:2003 for railway bridges, placed at their most adverse
//! position on the line beam: Load Model 71 (6.3.2, Figure 6.1: four 250 kN axles at 1.6 m,
//! 0.8 m clear of 80 kN/m either side, unlimited), multiplied by the classification factor α of
//! 6.3.2(3), and Load Model SW/0 (6.3.3, Table 6.1: 133 kN/m over 15 m, a gap of 5.3 m, 133
//! kN/m over 15 m), which 6.3.2(3) multiplies by the same α and which applies to continuous
//! beams. Each model is placed for one effect (bending moment, shear, deflection, ...) at one
//! section by the exact static influence line of that effect ([`crate::dynamics::statics`],
//! Müller-Breslau).
//!
//! Placement rules, as engineering assumptions stated here once:
//! - LM71: the four axles are one rigid group (none is left out); the 80 kN/m is applied
//!   wherever outside the 6.4 m of the group the influence line has the adverse sign, and
//!   nowhere else ("unlimited" in Figure 6.1 read as: as long as it is unfavourable).
//! - SW/0: the two 15 m patches and their 5.3 m gap are one rigid pattern, applied in full
//!   (Figure 6.3 fixes a and c), at the position that is most adverse.
//! - The most adverse position is searched over every position of the group along the beam
//!   (also partly off it): the effect is exact between the positions where an axle or a patch
//!   end crosses a node or a sign change of the influence line, so it is sampled on each such
//!   piece, every piece end evaluated exactly, and the best candidates refined by
//!   golden-section search.
//!
//! SI units in and out: N, N/m, m; effects in the units of the quantity (N·m, N, m, rad).
//! Nothing here evaluates rules, prints or reads files.

use super::{CodeError, positive};
use crate::dynamics::hermite::HermiteField;
use crate::dynamics::output::{larger, smaller};
use crate::dynamics::statics::{golden_max, influence_lines};
use crate::dynamics::{AnalysisError, Beam, Quantity};
use serde::{Deserialize, Serialize};

/// LM71 axle load, N (EN 1991-2:2003 Figure 6.1: Q_vk = 250 kN).
pub const LM71_AXLE_N: f64 = 250e3;
/// Number of LM71 axles.
pub const LM71_AXLES: usize = 4;
/// LM71 axle spacing, m (1.6 m).
pub const LM71_AXLE_SPACING_M: f64 = 1.6;
/// Clear length between the distributed load and the outer axles, m (0.8 m).
pub const LM71_END_GAP_M: f64 = 0.8;
/// LM71 distributed load, N/m (q_vk = 80 kN/m).
pub const LM71_UDL_N_PER_M: f64 = 80e3;
/// SW/0 distributed load, N/m (EN 1991-2:2003 Table 6.1: q_vk = 133 kN/m).
pub const SW0_UDL_N_PER_M: f64 = 133e3;
/// Length of each SW/0 patch, m (a = 15 m).
pub const SW0_PATCH_M: f64 = 15.0;
/// Gap between the two SW/0 patches, m (c = 5.3 m).
pub const SW0_GAP_M: f64 = 5.3;

/// Length of the LM71 axle group without distributed load, m: 0.8 + 3 × 1.6 + 0.8 = 6.4 m.
pub fn lm71_group_length() -> f64 {
    2.0 * LM71_END_GAP_M + (LM71_AXLES - 1) as f64 * LM71_AXLE_SPACING_M
}

/// Offsets of the LM71 axles from the start of the group, m: 0.8, 2.4, 4.0, 5.6.
pub fn lm71_axle_offsets() -> [f64; LM71_AXLES] {
    std::array::from_fn(|k| LM71_END_GAP_M + k as f64 * LM71_AXLE_SPACING_M)
}

/// One of the static load models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum StaticModel {
    /// Load Model 71, EN 1991-2:2003 6.3.2.
    #[serde(rename = "LM71")]
    Lm71,
    /// Load Model SW/0, EN 1991-2:2003 6.3.3.
    #[serde(rename = "SW/0")]
    Sw0,
}

impl StaticModel {
    /// The name as the code writes it: "LM71", "SW/0".
    pub fn label(self) -> &'static str {
        match self {
            StaticModel::Lm71 => "LM71",
            StaticModel::Sw0 => "SW/0",
        }
    }
}

/// A load model at one position and the effect it gives there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Placement {
    /// The model placed.
    pub model: StaticModel,
    /// Signed effect, units of the quantity, α included.
    pub value: f64,
    /// Where the model starts, m from the left abutment: for LM71 the left end of the 6.4 m
    /// axle group (the first axle 0.8 m to its right), for SW/0 the left end of the first
    /// patch. May lie off the beam.
    pub start: f64,
}

/// The most adverse placements of one model (or of the envelope of several) for one effect at
/// one section: the largest and the smallest signed value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModelExtremes {
    pub max: Placement,
    pub min: Placement,
}

impl ModelExtremes {
    /// The envelope of two: the larger maximum and the smaller minimum (`self` on a tie).
    pub fn merge(&self, other: &ModelExtremes) -> ModelExtremes {
        ModelExtremes {
            max: larger(self.max, other.max, |p| p.value),
            min: smaller(self.min, other.min, |p| p.value),
        }
    }

    /// The placement of larger magnitude (the maximum on a tie).
    pub fn adverse(&self) -> Placement {
        if self.min.value.abs() > self.max.value.abs() {
            self.min
        } else {
            self.max
        }
    }

    /// Both extremes times `factor` (> 0), such as the dynamic factor Φ.
    pub fn scaled(&self, factor: f64) -> ModelExtremes {
        let s = |p: Placement| Placement {
            value: p.value * factor,
            ..p
        };
        ModelExtremes {
            max: s(self.max),
            min: s(self.min),
        }
    }
}

/// Errors of the load-model placement.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadModelError {
    #[error(transparent)]
    Code(#[from] CodeError),
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
}

/// The most adverse effects of α × LM71 (EN 1991-2:2003 6.3.2, Figure 6.1; α of 6.3.2(3),
/// positive) on `quantity` at `x` (m) of `beam`. Errors for α not positive, x off the beam, or a
/// quantity without a static value.
pub fn lm71_extremes(
    beam: &Beam,
    quantity: Quantity,
    x: f64,
    alpha: f64,
) -> Result<ModelExtremes, LoadModelError> {
    extremes(beam, quantity, x, alpha, StaticModel::Lm71)
}

/// The most adverse effects of α × SW/0 (EN 1991-2:2003 6.3.3, Table 6.1; α of 6.3.2(3),
/// positive) on `quantity` at `x` (m) of `beam`. Errors as [`lm71_extremes`].
pub fn sw0_extremes(
    beam: &Beam,
    quantity: Quantity,
    x: f64,
    alpha: f64,
) -> Result<ModelExtremes, LoadModelError> {
    extremes(beam, quantity, x, alpha, StaticModel::Sw0)
}

/// The static load models EN 1991-2:2003 6.3 asks for on this beam: LM71, and SW/0 as well for
/// a continuous beam (more than one span; 6.3.3(1) and 6.8.1).
pub fn models_for(beam: &Beam) -> &'static [StaticModel] {
    if beam.spans.len() > 1 {
        &[StaticModel::Lm71, StaticModel::Sw0]
    } else {
        &[StaticModel::Lm71]
    }
}

/// The envelope of α × LM71 "+" α × SW/0 (the more adverse of the two, each placed at its
/// worst; SW/0 only for a continuous beam, [`models_for`]) on `quantity` at `x` (m): the
/// classified static load of EN 1991-2:2003 6.3.2(3) that 6.4.6.5(3) multiplies by Φ.
pub fn classified_extremes(
    beam: &Beam,
    quantity: Quantity,
    x: f64,
    alpha: f64,
) -> Result<ModelExtremes, LoadModelError> {
    let mut out: Option<ModelExtremes> = None;
    for &m in models_for(beam) {
        let e = extremes(beam, quantity, x, alpha, m)?;
        out = Some(match out {
            None => e,
            Some(o) => o.merge(&e),
        });
    }
    Ok(out.expect("LM71 is always among the models"))
}

fn extremes(
    beam: &Beam,
    quantity: Quantity,
    x: f64,
    alpha: f64,
    model: StaticModel,
) -> Result<ModelExtremes, LoadModelError> {
    let alpha = positive("classification factor alpha", alpha)?;
    let len = beam.length();
    let lines = influence_lines(beam, quantity, x)?;
    let mut out: Option<ModelExtremes> = None;
    for (line, _) in &lines {
        let hi = best_placement(line, 1.0, len, model);
        let lo = best_placement(line, -1.0, len, model);
        let e = ModelExtremes {
            max: Placement {
                model,
                value: alpha * hi.1,
                start: hi.0,
            },
            min: Placement {
                model,
                value: -alpha * lo.1,
                start: lo.0,
            },
        };
        out = Some(match out {
            None => e,
            Some(o) => o.merge(&e),
        });
    }
    out.ok_or(LoadModelError::Analysis(AnalysisError::PointOutsideBeam {
        x,
        length: len,
    }))
}

/// An influence line seen with a sign: g = sign × line, with the intervals of the beam where
/// g > 0 (where a distributed load is adverse).
struct Signed<'a> {
    line: &'a HermiteField,
    sign: f64,
    positive: Vec<(f64, f64)>,
    /// Sign changes of g, m.
    roots: Vec<f64>,
}

/// Subdivisions per element in which sign changes of the cubic are looked for (a cubic has at
/// most three roots per element; a double root touching zero adds nothing to the integral).
const ROOT_SAMPLES: usize = 48;

impl<'a> Signed<'a> {
    fn new(line: &'a HermiteField, sign: f64) -> Self {
        let g = |x: f64| sign * line.value(x);
        let nodes = line.nodes();
        let mut cuts: Vec<f64> = vec![];
        let mut roots = vec![];
        for e in 0..nodes.len().saturating_sub(1) {
            let (a, b) = (nodes[e], nodes[e + 1]);
            cuts.push(a);
            let gv = |t: f64| sign * line.value_in(e, t);
            let mut prev = (a, gv(a));
            for k in 1..=ROOT_SAMPLES {
                let t = a + (b - a) * k as f64 / ROOT_SAMPLES as f64;
                let here = (t, gv(t));
                if prev.1 * here.1 < 0.0 {
                    let (mut lo, mut hi) = (prev.0, here.0);
                    for _ in 0..80 {
                        let mid = 0.5 * (lo + hi);
                        if (gv(mid) > 0.0) == (prev.1 > 0.0) {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    let r = 0.5 * (lo + hi);
                    roots.push(r);
                    cuts.push(r);
                }
                prev = here;
            }
        }
        if let Some(&last) = nodes.last() {
            cuts.push(last);
        }
        cuts.sort_by(f64::total_cmp);
        let mut positive: Vec<(f64, f64)> = vec![];
        for w in cuts.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a || g(0.5 * (a + b)) <= 0.0 {
                continue;
            }
            match positive.last_mut() {
                Some(last) if (last.1 - a).abs() <= 1e-12 * (1.0 + a.abs()) => last.1 = b,
                _ => positive.push((a, b)),
            }
        }
        Signed {
            line,
            sign,
            positive,
            roots,
        }
    }

    fn g(&self, x: f64) -> f64 {
        self.sign * self.line.value(x)
    }

    /// ∫ g over [a, b], the whole line (a distributed load applied in full).
    fn integral(&self, a: f64, b: f64) -> f64 {
        self.sign * self.line.integral(a, b)
    }

    /// ∫ max(g, 0) over [a, b]: a distributed load applied only where it is adverse.
    fn positive_integral(&self, a: f64, b: f64) -> f64 {
        self.positive
            .iter()
            .filter_map(|&(lo, hi)| {
                let (l, h) = (lo.max(a), hi.min(b));
                (h > l).then(|| self.integral(l, h))
            })
            .sum()
    }
}

/// The effect (sign × value, in units of the quantity per unit α) of `model` with its start
/// at `s`.
fn effect(line: &Signed, model: StaticModel, s: f64, len: f64) -> f64 {
    match model {
        StaticModel::Lm71 => {
            let group = lm71_group_length();
            let axles: f64 = lm71_axle_offsets()
                .iter()
                .map(|o| s + o)
                .filter(|p| (0.0..=len).contains(p))
                .map(|p| line.g(p))
                .sum();
            LM71_AXLE_N * axles
                + LM71_UDL_N_PER_M
                    * (line.positive_integral(0.0, s) + line.positive_integral(s + group, len))
        }
        StaticModel::Sw0 => {
            let second = SW0_PATCH_M + SW0_GAP_M;
            SW0_UDL_N_PER_M
                * (line.integral(s, s + SW0_PATCH_M)
                    + line.integral(s + second, s + second + SW0_PATCH_M))
        }
    }
}

/// Samples of the effect on each piece between breakpoints.
const SAMPLES_PER_PIECE: usize = 8;
/// Candidate maxima refined by golden-section search.
const REFINED: usize = 6;

/// The start position and value of the largest sign × effect of `model` over every start
/// position (the model entering from the left until it has left on the right).
fn best_placement(line: &HermiteField, sign: f64, len: f64, model: StaticModel) -> (f64, f64) {
    let signed = Signed::new(line, sign);
    // Offsets (from the start) of every point of the model at which the effect has a kink or
    // a jump when it crosses a node or a sign change of the line.
    let offsets: Vec<f64> = match model {
        StaticModel::Lm71 => {
            let mut o = lm71_axle_offsets().to_vec();
            o.extend([0.0, lm71_group_length()]);
            o
        }
        StaticModel::Sw0 => {
            let a = SW0_PATCH_M;
            vec![0.0, a, a + SW0_GAP_M, 2.0 * a + SW0_GAP_M]
        }
    };
    let reach = offsets.iter().copied().fold(0.0, f64::max);
    let (lo, hi) = (-reach, len);
    let mut cuts = vec![lo, hi];
    for &n in line.nodes().iter().chain(&signed.roots) {
        cuts.extend(offsets.iter().map(|o| n - o));
    }
    cuts.retain(|s| (lo..=hi).contains(s));
    cuts.sort_by(f64::total_cmp);
    cuts.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (1.0 + len));
    let f = |s: f64| effect(&signed, model, s, len);
    let mut samples: Vec<(f64, f64)> = vec![];
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        for k in 0..SAMPLES_PER_PIECE {
            let s = a + (b - a) * k as f64 / SAMPLES_PER_PIECE as f64;
            samples.push((s, f(s)));
        }
        // Just before the next cut too: the effect may jump there (an axle entering the beam,
        // or the jump of a shear line).
        let s = b - 1e-9 * (b - a);
        samples.push((s, f(s)));
    }
    samples.push((hi, f(hi)));
    let n = samples.len();
    let mut best = samples[0];
    for &p in &samples {
        if p.1 > best.1 {
            best = p;
        }
    }
    let mut candidates: Vec<usize> = (0..n)
        .filter(|&i| {
            (i == 0 || samples[i - 1].1 <= samples[i].1)
                && (i + 1 == n || samples[i + 1].1 <= samples[i].1)
        })
        .collect();
    candidates.sort_by(|&i, &j| samples[j].1.total_cmp(&samples[i].1));
    for &i in candidates.iter().take(REFINED) {
        let a = samples[i.saturating_sub(1)].0;
        let b = samples[(i + 1).min(n - 1)].0;
        let p = golden_max(&f, a, b, 70);
        if p.1 > best.1 {
            best = p;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Span;

    fn simple(l: f64) -> Beam {
        Beam {
            spans: vec![Span {
                length: l,
                ei: 1e10,
                mass: 1.0,
            }],
        }
    }

    #[test]
    fn geometry_of_figure_6_1() {
        assert!((lm71_group_length() - 6.4).abs() < 1e-12);
        for (got, want) in lm71_axle_offsets().iter().zip([0.8, 2.4, 4.0, 5.6]) {
            assert!((got - want).abs() < 1e-12);
        }
    }

    #[test]
    fn bad_alpha_and_points_are_errors() {
        let b = simple(10.0);
        assert!(lm71_extremes(&b, Quantity::BendingMoment, 5.0, 0.0).is_err());
        assert!(lm71_extremes(&b, Quantity::BendingMoment, 11.0, 1.0).is_err());
        assert!(lm71_extremes(&b, Quantity::Acceleration, 5.0, 1.0).is_err());
    }

    /// α scales every effect; a simple span's midspan moment has no hogging side (the minimum
    /// is no load on the beam: zero).
    #[test]
    fn alpha_scales_and_a_one_signed_line_has_a_zero_other_side() {
        let b = simple(20.0);
        let one = lm71_extremes(&b, Quantity::BendingMoment, 10.0, 1.0).unwrap();
        let more = lm71_extremes(&b, Quantity::BendingMoment, 10.0, 1.33).unwrap();
        assert!((more.max.value / one.max.value - 1.33).abs() < 1e-12);
        assert!(one.min.value.abs() < 1e-9 * one.max.value);
        assert_eq!(models_for(&b), &[StaticModel::Lm71]);
    }
}
