//! The envelope along the deck: deflection, acceleration, bending moment, shear and rotation
//! at every span/20 along every span (supports included, each once) and the reaction at
//! every support, each as its signed maximum and minimum over time, speeds and trains with
//! the case that gives it, beside the exact quasi-static crawl of the static-type quantities
//! over trains; and per speed and train the extremes over positions of each quantity
//! ([`DeckEnvelope::per_speed`], for checks over a speed range and the per-speed `sweep`
//! columns). Keeps envelopes only, never a value per position and speed. Pure
//! computation; the named evaluation points and their DAF checks are untouched by it.

use super::{OutputExtreme, Progress};
use crate::dynamics::output::{larger, smaller};
use crate::dynamics::{
    self, AnalysisError, Modes, Output, Quantity, QuantityPeaks, StaticExtremes,
};
use crate::model::Design;
use serde::Serialize;

/// Positions per span of the envelope, less one: a point every span/20.
pub const DIVISIONS_PER_SPAN: usize = 20;

/// The quantities enveloped at every position along the deck, in the order of
/// [`DeckEnvelope::series`] (the reactions, at the supports only, follow them).
pub const DECK_QUANTITIES: [Quantity; 5] = [
    Quantity::Deflection,
    Quantity::Acceleration,
    Quantity::BendingMoment,
    Quantity::Shear,
    Quantity::Rotation,
];

/// The envelope of every deck quantity along the deck, over every speed and train of the
/// analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeckEnvelope {
    /// Positions along the deck, m from the left abutment, ascending: every span/20 of every
    /// span, each support once (21 per span, 20 n + 1 for n spans).
    pub positions: Vec<f64>,
    /// Support positions, m, ascending (every one is also in `positions`).
    pub supports: Vec<f64>,
    /// One series per quantity: those of [`DECK_QUANTITIES`] at every position, in that order,
    /// then [`Quantity::Reaction`] at every support.
    pub series: Vec<DeckSeries>,
    /// One entry per speed of the analysis, aligned with [`super::Analysis::speeds`]: per
    /// train, per quantity (in series order), the signed maximum and minimum over every
    /// position (over time at that speed) with the position giving each.
    pub per_speed: Vec<DeckSpeed>,
}

/// The deck's extremes over positions at one speed, per train.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeckSpeed {
    /// Speed, m/s.
    pub speed: f64,
    /// One list per train, in the order of [`super::Analysis::trains`]; each holds one entry
    /// per series of [`DeckEnvelope::series`], in that order.
    pub trains: Vec<Vec<QuantityPeaks>>,
}

/// The largest magnitude of one quantity over the deck, a set of speeds and every train.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DeckPeak {
    /// Signed value of the largest magnitude, SI units of the quantity.
    pub value: f64,
    /// Position, m.
    pub x: f64,
    /// Index into [`super::Analysis::speeds`].
    pub speed_index: usize,
    /// Speed, m/s.
    pub speed: f64,
    /// Time within that passage, s.
    pub time: f64,
    /// Head position at that time, m.
    pub head: f64,
    /// Index into [`super::Analysis::trains`].
    pub train: usize,
}

/// One quantity along the deck.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeckSeries {
    pub quantity: Quantity,
    /// One entry per position (per support for a reaction), ascending in x.
    pub points: Vec<DeckPoint>,
}

/// The envelope of one quantity at one position.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DeckPoint {
    /// Position, m.
    pub x: f64,
    /// Signed maximum over time, speeds and trains, SI units of the quantity (m, m/s², N·m,
    /// N, rad), with its speed (m/s), time (s), head position (m) and train.
    pub max: OutputExtreme,
    /// Signed minimum, likewise.
    pub min: OutputExtreme,
    /// The exact quasi-static crawl's signed maximum and minimum over trains (static-type
    /// quantities only; `None` for acceleration): the DAF reference at this position.
    pub crawl: Option<CrawlEnvelope>,
}

/// One signed extreme of the quasi-static crawl over trains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CrawlExtreme {
    /// Signed value, SI units of the quantity.
    pub value: f64,
    /// Head position at which it occurs, m.
    pub head: f64,
    /// Index into [`super::Analysis::trains`] of the train giving it.
    pub train: usize,
}

/// Signed maximum and minimum of the quasi-static crawl over trains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CrawlEnvelope {
    pub max: CrawlExtreme,
    pub min: CrawlExtreme,
}

impl CrawlEnvelope {
    /// The peak magnitude max(|max|, |min|).
    pub fn peak_abs(&self) -> f64 {
        self.max.value.abs().max(self.min.value.abs())
    }
}

impl DeckPoint {
    /// The extreme of larger magnitude (the maximum when both are equal), signed.
    pub fn peak(&self) -> OutputExtreme {
        if self.max.value >= -self.min.value {
            self.max
        } else {
            self.min
        }
    }
}

impl DeckSeries {
    /// The point whose envelope has the largest magnitude max(|max|, |min|) along the deck
    /// (the first, from the left, on a tie). `None` for an empty series.
    pub fn governing(&self) -> Option<&DeckPoint> {
        self.points
            .iter()
            .fold(None, |best: Option<&DeckPoint>, p| match best {
                Some(b) if b.peak().value.abs() >= p.peak().value.abs() => Some(b),
                _ => Some(p),
            })
    }

    /// The point of the largest signed maximum along the deck (the first on a tie).
    pub fn largest_max(&self) -> Option<&DeckPoint> {
        self.points
            .iter()
            .fold(None, |best: Option<&DeckPoint>, p| match best {
                Some(b) if b.max.value >= p.max.value => Some(b),
                _ => Some(p),
            })
    }

    /// The point of the smallest signed minimum along the deck (the first on a tie).
    pub fn smallest_min(&self) -> Option<&DeckPoint> {
        self.points
            .iter()
            .fold(None, |best: Option<&DeckPoint>, p| match best {
                Some(b) if b.min.value <= p.min.value => Some(b),
                _ => Some(p),
            })
    }
}

impl DeckEnvelope {
    /// The envelope over the speeds of `self` and of `other`, another envelope of the same
    /// design, trains and modes over other speeds: per position the larger maximum and the
    /// smaller minimum, the earlier train and then the lower speed on a tie (as one envelope
    /// over both sets of speeds decides it), and the per-speed entries of both in speed order.
    /// The crawl does not depend on the speeds and is kept.
    pub fn merge(mut self, other: DeckEnvelope) -> DeckEnvelope {
        let first = |a: &OutputExtreme, b: &OutputExtreme| (a.train, a.speed) <= (b.train, b.speed);
        for (s, o) in self.series.iter_mut().zip(&other.series) {
            for (p, q) in s.points.iter_mut().zip(&o.points) {
                if q.max.value > p.max.value
                    || (q.max.value == p.max.value && !first(&p.max, &q.max))
                {
                    p.max = q.max;
                }
                if q.min.value < p.min.value
                    || (q.min.value == p.min.value && !first(&p.min, &q.min))
                {
                    p.min = q.min;
                }
            }
        }
        self.per_speed.extend(other.per_speed);
        self.per_speed.sort_by(|a, b| a.speed.total_cmp(&b.speed));
        self
    }

    /// The series of `quantity`, if the envelope has one.
    pub fn series(&self, quantity: Quantity) -> Option<&DeckSeries> {
        self.series.iter().find(|s| s.quantity == quantity)
    }

    /// The extremes over positions of `quantity` at speed index `i` (into
    /// [`super::Analysis::speeds`]) for train `t`, if there are any.
    pub fn at_speed(&self, i: usize, t: usize, quantity: Quantity) -> Option<&QuantityPeaks> {
        self.per_speed
            .get(i)?
            .trains
            .get(t)?
            .iter()
            .find(|q| q.quantity == quantity)
    }

    /// The largest magnitude of `quantity` over every position, the speeds of index `speeds`
    /// and every train (the first speed, then train, then position on a tie). `None` when
    /// none of those speeds has the quantity.
    pub fn peak_over(&self, quantity: Quantity, speeds: &[usize]) -> Option<DeckPeak> {
        let mut best: Option<DeckPeak> = None;
        for &i in speeds {
            let Some(s) = self.per_speed.get(i) else {
                continue;
            };
            for t in 0..s.trains.len() {
                let Some(q) = self.at_speed(i, t, quantity) else {
                    continue;
                };
                let p = q.peak();
                if best.is_none_or(|b| p.value.abs() > b.value.abs()) {
                    best = Some(DeckPeak {
                        value: p.value,
                        x: p.x,
                        speed_index: i,
                        speed: s.speed,
                        time: p.time,
                        head: p.head,
                        train: t,
                    });
                }
            }
        }
        best
    }
}

/// The positions of the envelope along `beam`, m: every span/[`DIVISIONS_PER_SPAN`] of every
/// span, ascending, each support once and exactly at the support's own coordinate (so that a
/// shear there is taken on both sides of it).
pub fn deck_positions(beam: &dynamics::Beam) -> Vec<f64> {
    let supports = beam.supports();
    let mut x = vec![supports[0]];
    for (i, s) in beam.spans.iter().enumerate() {
        for j in 1..DIVISIONS_PER_SPAN {
            x.push(supports[i] + s.length * j as f64 / DIVISIONS_PER_SPAN as f64);
        }
        x.push(supports[i + 1]);
    }
    x
}

/// The deck outputs in series order: each of [`DECK_QUANTITIES`] at every position, then the
/// reaction at every support.
fn deck_outputs(positions: &[f64], supports: &[f64]) -> Vec<Output> {
    let mut outputs: Vec<Output> = DECK_QUANTITIES
        .iter()
        .flat_map(|&quantity| positions.iter().map(move |&x| Output { quantity, x }))
        .collect();
    outputs.extend(supports.iter().map(|&x| Output::reaction(x)));
    outputs
}

/// The envelope along the deck of `design` over `speeds` (m/s, ascending) for every train of
/// the design, with the given modes, keeping per speed the quantities of `envelope.per_speed`
/// (and, with `envelope.bounds`, evaluating only what could change the result: the same
/// envelope; see [`dynamics::sweep_envelope`]). Calls `progress.tick()` once per speed and
/// train.
pub fn deck_envelope(
    design: &Design,
    modes: &Modes,
    speeds: &[f64],
    envelope: &dynamics::EnvelopeOptions,
    progress: &dyn Progress,
) -> Result<DeckEnvelope, AnalysisError> {
    deck_envelope_beyond(design, modes, speeds, envelope, None, progress)
}

/// [`deck_envelope`] over more speeds than `earlier`, the envelope of the same design and
/// modes over other speeds, kept as `envelope` keeps it: the envelope along the deck over both
/// sets of speeds (as [`DeckEnvelope::merge`] of the two gives it) and the per-speed entries
/// of `speeds`, where (with `envelope.bounds`) nothing that cannot beat `earlier` is
/// evaluated ([`dynamics::sweep_envelope_trains`]). The refinement in speed runs on this.
pub fn deck_envelope_beyond(
    design: &Design,
    modes: &Modes,
    speeds: &[f64],
    envelope: &dynamics::EnvelopeOptions,
    earlier: Option<&DeckEnvelope>,
    progress: &dyn Progress,
) -> Result<DeckEnvelope, AnalysisError> {
    let beam = &design.bridge.beam;
    let damping = dynamics::Damping::Uniform(design.bridge.damping);
    let positions = deck_positions(beam);
    let supports = beam.supports();
    let outputs = deck_outputs(&positions, &supports);
    let trains: Vec<&dynamics::LoadTrain> = design.trains.iter().map(|t| &t.load).collect();
    let extremes: Vec<[dynamics::TrainExtreme; 2]>;
    let peaks: Vec<(f64, QuantityPeaks)>;
    let earlier = match earlier {
        Some(e) => {
            let train_extreme = |x: &OutputExtreme| dynamics::TrainExtreme {
                extreme: dynamics::SweepExtreme {
                    value: x.value,
                    speed: x.speed,
                    time: x.time,
                    head: x.head,
                },
                train: x.train,
            };
            extremes = e
                .series
                .iter()
                .flat_map(|s| &s.points)
                .map(|p| [train_extreme(&p.max), train_extreme(&p.min)])
                .collect();
            peaks = e
                .per_speed
                .iter()
                .flat_map(|s| s.trains.iter().flatten().map(|q| (s.speed, *q)))
                .collect();
            Some(dynamics::Earlier {
                extremes: &extremes,
                peaks: &peaks,
            })
        }
        None => None,
    };
    let env = dynamics::sweep_envelope_trains(
        beam,
        modes,
        &damping,
        &trains,
        &outputs,
        speeds,
        &design.solver,
        envelope,
        earlier,
        &|| progress.tick(),
    )?;
    let per_speed: Vec<DeckSpeed> = speeds
        .iter()
        .zip(&env.per_speed)
        .map(|(&speed, by_train)| DeckSpeed {
            speed,
            trains: by_train.iter().map(|p| p.quantities.clone()).collect(),
        })
        .collect();
    let points: Vec<DeckPoint> = outputs
        .iter()
        .enumerate()
        .map(|(k, o)| {
            let at = |x: &dynamics::TrainExtreme| OutputExtreme {
                value: x.extreme.value,
                speed: x.extreme.speed,
                time: x.extreme.time,
                head: x.extreme.head,
                train: x.train,
            };
            // The crawl over trains: the larger maximum, the smaller minimum, the earlier
            // train on a tie.
            let crawl = env
                .statics
                .iter()
                .enumerate()
                .filter_map(|(t, s)| s[k].map(|s| crawl_of(&s, t)))
                .reduce(|a, c| CrawlEnvelope {
                    max: larger(a.max, c.max, |e| e.value),
                    min: smaller(a.min, c.min, |e| e.value),
                });
            let [max, min] = &env.extremes[k];
            DeckPoint {
                x: o.x,
                max: at(max),
                min: at(min),
                crawl,
            }
        })
        .collect();
    let n = positions.len();
    let mut series: Vec<DeckSeries> = DECK_QUANTITIES
        .iter()
        .enumerate()
        .map(|(q, &quantity)| DeckSeries {
            quantity,
            points: points[q * n..(q + 1) * n].to_vec(),
        })
        .collect();
    series.push(DeckSeries {
        quantity: Quantity::Reaction,
        points: points[DECK_QUANTITIES.len() * n..].to_vec(),
    });
    Ok(DeckEnvelope {
        positions,
        supports,
        series,
        per_speed,
    })
}

fn crawl_of(s: &StaticExtremes, train: usize) -> CrawlEnvelope {
    CrawlEnvelope {
        max: CrawlExtreme {
            value: s.max.value,
            head: s.max.head,
            train,
        },
        min: CrawlExtreme {
            value: s.min.value,
            head: s.min.head,
            train,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Beam, Span};

    #[test]
    fn positions_are_every_twentieth_of_every_span_with_each_support_once() {
        let s = |length| Span {
            length,
            ei: 1e10,
            mass: 1e4,
        };
        let beam = Beam {
            spans: vec![s(20.0), s(30.0)],
        };
        let x = deck_positions(&beam);
        assert_eq!(x.len(), 41);
        assert_eq!((x[0], x[20], x[40]), (0.0, 20.0, 50.0));
        assert!((x[1] - 1.0).abs() < 1e-12 && (x[21] - 21.5).abs() < 1e-12);
        assert!(x.windows(2).all(|w| w[1] > w[0]));
        let outputs = deck_outputs(&x, &beam.supports());
        assert_eq!(outputs.len(), 5 * 41 + 3);
        assert_eq!(outputs[41].quantity, Quantity::Acceleration);
        assert_eq!(outputs[5 * 41 + 1], Output::reaction(20.0));
    }
}
