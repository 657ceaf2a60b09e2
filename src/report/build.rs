//! Fills the [`ReportView`] from a checked design: the one place where domain results are
//! re-shaped for display. Computes no physics beyond sampling mode shapes for the figure:
//! f1, V_cr, eta and alpha come from the analysis' derived values, every limit drawn in a
//! figure from the finding of its check, and the swept speed nearest to a given one from
//! [`crate::analysis::nearest_speed`].

use super::view::{self, *};
use crate::analysis::{Analysis, Metric};
use crate::dynamics::Passage;
use crate::model::Design;
use crate::rules::{Figure, Finding, RuleSet, Status};
use crate::units::{format_sig, keep_units_on_line, ms_to_kmh};

/// Where the inputs came from, for the cover and the provenance table.
pub struct Provenance<'a> {
    pub design_file: &'a str,
    pub design_sha256: &'a str,
    pub rules_file: &'a str,
    pub rules_sha256: &'a str,
    /// YYYY-MM-DD (see [`super::report_date`]).
    pub date: &'a str,
}

fn bridge_text(design: &Design) -> String {
    let spans: Vec<String> = design
        .bridge
        .beam
        .spans
        .iter()
        .map(|s| format_sig(s.length, 5))
        .collect();
    let kind = if spans.len() == 1 {
        "simply supported"
    } else {
        "continuous"
    };
    let equal = spans.iter().all(|s| *s == spans[0]);
    let lengths = if equal && spans.len() > 1 {
        format!("{} × {} m", spans.len(), spans[0])
    } else {
        format!("{} m", spans.join(" + "))
    };
    let girders = design.bridge.row.girders.len();
    let lengths = if girders > 1 {
        format!("row of {girders} girders, the first {lengths}")
    } else {
        lengths
    };
    format!(
        "{lengths} {kind}; {} t/m; damping {} %",
        format_sig(design.bridge.beam.spans[0].mass / 1e3, 4),
        format_sig(design.bridge.damping * 100.0, 3)
    )
}

fn check_row(f: &Finding) -> CheckRow {
    let unit = if f.unit == "-" { "" } else { f.unit.as_str() };
    let mut row = CheckRow::new(
        &f.id,
        &f.title,
        &f.clause,
        f.value,
        f.limit,
        f.sense == "min",
        &crate::units::display_unit(unit),
        &keep_units_on_line(&f.governing.describe()),
    );
    row.working = f
        .working
        .iter()
        .map(|w| WorkingRow {
            quantity: w.quantity.clone(),
            formula: keep_units_on_line(&w.formula),
            substituted: keep_units_on_line(&w.substituted),
            result: keep_units_on_line(&w.result),
        })
        .collect();
    // The verdict and utilization are the rule evaluation's, not a re-computation from rounded
    // numbers (a count against a limit of 0 has no value / limit).
    row.status = f.status;
    row.utilization = f.utilization;
    row.utilization_text = fmt_utilization(f.utilization);
    row.informative = f.status == Status::Info;
    // An informative check states where the design lies: its reference beside the value, with
    // no comparison sign (and the templates draw no utilization bar for it).
    if row.informative {
        row.limit_text = format!(
            "reference {}",
            crate::units::format_limit(f.limit, f.sense == "min")
        );
    }
    row
}

/// Most trains drawn one by one beside the envelope; with more, only [`TRAINS_WHEN_MANY`].
const MAX_TRAINS_DRAWN: usize = 4;
/// Trains drawn (highest peaks) when a design has more than [`MAX_TRAINS_DRAWN`].
const TRAINS_WHEN_MANY: usize = 3;

/// The per-train curves of `metric` (scaled by `scale` for display) at the governing point:
/// `governing` when a check names one, else the point where the envelope is largest; every
/// train with `every_train` (the small multiples), else the few with the highest peaks when
/// there are many. `None` with a single train.
fn train_curves(
    a: &Analysis,
    points: &[PointSeries],
    values: impl Fn(&PointSeries) -> &Vec<f64>,
    governing: Option<&GoverningMark>,
    metric: Metric,
    scale: f64,
    every_train: bool,
) -> Option<TrainCurves> {
    if a.trains.len() < 2 || points.is_empty() {
        return None;
    }
    let point = match governing {
        Some(g) => g.point,
        None => (0..points.len()).max_by(|&p, &q| {
            let m = |k: usize| values(&points[k]).iter().copied().fold(f64::NAN, f64::max);
            m(p).total_cmp(&m(q))
        })?,
    };
    let mut curves: Vec<TrainCurve> = a
        .trains
        .iter()
        .enumerate()
        .map(|(t, tr)| {
            let values: Vec<f64> = a
                .train_curve(t, point, metric)
                .into_iter()
                .map(|(_, v)| v * scale)
                .collect();
            let peak = values.iter().copied().fold(f64::NAN, f64::max);
            TrainCurve {
                train: tr.name.clone(),
                values,
                peak,
            }
        })
        .collect();
    // Highest peak first; a stable sort keeps the design's train order among equals.
    curves.sort_by(|x, y| y.peak.total_cmp(&x.peak));
    let train_count = curves.len();
    let all_shown = every_train || train_count <= MAX_TRAINS_DRAWN;
    if !all_shown {
        curves.truncate(TRAINS_WHEN_MANY);
    }
    Some(TrainCurves {
        point,
        train_count,
        curves,
        all_shown,
    })
}

/// The sweep curves: per evaluation point, the envelope over trains at each speed; with
/// several trains, also the per-train curves at the governing point; measured peaks as marks.
fn sweep_plot(design: &Design, a: &Analysis, findings: &[Finding]) -> SweepPlot {
    let points: Vec<PointSeries> = design
        .points
        .iter()
        .enumerate()
        .map(|(j, p)| {
            let env = |f: &dyn Fn(&crate::dynamics::PointPeak) -> f64| -> Vec<f64> {
                (0..a.speeds.len()).map(|i| a.envelope(i, j, f).1).collect()
            };
            PointSeries {
                label: p.label.clone(),
                x_m: p.x,
                daf: env(&|r| r.daf),
                deflection_mm: env(&|r| r.max_deflection * 1e3),
                acceleration_m_s2: env(&|r| r.max_acceleration),
            }
        })
        .collect();
    // The first finding drawn on a figure (the kind table says which) gives its limit line, in
    // the figure's unit, and rings its governing case.
    let finding = |figure: Figure| findings.iter().find(|f| f.kind.figure() == Some(figure));
    let limit = |figure: Figure| finding(figure).map(|f| f.limit).filter(|l| l.is_finite());
    let mark = |figure: Figure| -> Option<GoverningMark> {
        let f = finding(figure)?;
        let label = f.governing.point.as_ref()?;
        // A deck position (the acceleration checks read the whole deck): the named point
        // nearest to it carries the ring.
        let point = match design.points.iter().position(|p| &p.label == label) {
            Some(j) => j,
            None => {
                let x = f.governing.x_m?;
                (0..design.points.len()).min_by(|&i, &j| {
                    (design.points[i].x - x)
                        .abs()
                        .total_cmp(&(design.points[j].x - x).abs())
                })?
            }
        };
        let speed_kmh = f.governing.speed_kmh?;
        let speed_index =
            crate::analysis::nearest_speed(&a.speeds, crate::units::kmh_to_ms(speed_kmh))?;
        Some(GoverningMark {
            point,
            speed_kmh,
            speed_index,
        })
    };
    let daf_governing = mark(Figure::Daf);
    let deflection_governing = mark(Figure::Deflection);
    let acceleration_governing = mark(Figure::Acceleration);
    let daf_trains = train_curves(
        a,
        &points,
        |p| &p.daf,
        daf_governing.as_ref(),
        Metric::Daf,
        1.0,
        false,
    );
    let daf_panels = train_curves(
        a,
        &points,
        |p| &p.daf,
        daf_governing.as_ref(),
        Metric::Daf,
        1.0,
        true,
    );
    let deflection_trains = train_curves(
        a,
        &points,
        |p| &p.deflection_mm,
        deflection_governing.as_ref(),
        Metric::Deflection,
        1e3,
        false,
    );
    let deflection_panels = train_curves(
        a,
        &points,
        |p| &p.deflection_mm,
        deflection_governing.as_ref(),
        Metric::Deflection,
        1e3,
        true,
    );
    let acceleration_trains = train_curves(
        a,
        &points,
        |p| &p.acceleration_m_s2,
        acceleration_governing.as_ref(),
        Metric::Acceleration,
        1.0,
        false,
    );
    let acceleration_panels = train_curves(
        a,
        &points,
        |p| &p.acceleration_m_s2,
        acceleration_governing.as_ref(),
        Metric::Acceleration,
        1.0,
        true,
    );
    let marks = measured_marks(design, a);
    let daf_peak = daf_peak(design, a);
    let daf_used_by = findings
        .iter()
        .find(|f| f.kind == crate::rules::Kind::DynamicFactorEnvelope)
        .map(|f| f.id.clone());
    SweepPlot {
        daf_peak,
        daf_used_by,
        speeds_kmh: a.speeds.iter().map(|v| ms_to_kmh(*v)).collect(),
        points,
        daf_limit: limit(Figure::Daf),
        // The finding's limit is the governing point's span over the ratio: the number the
        // check compared against, not one of another span.
        deflection_limit_mm: limit(Figure::Deflection),
        acceleration_limit_m_s2: limit(Figure::Acceleration),
        design_speed_kmh: ms_to_kmh(design.design_speed),
        daf_governing,
        deflection_governing,
        acceleration_governing,
        eta_length_m: a.derived.span_length_m,
        eta_f1_hz: a.derived.f1_hz,
        daf_trains,
        deflection_trains,
        acceleration_trains,
        daf_panels,
        deflection_panels,
        acceleration_panels,
        measured_daf: marks.daf,
        measured_deflection_mm: marks.deflection_mm,
        measured_acceleration_m_s2: marks.acceleration,
    }
}

/// The largest DAF over every swept speed, evaluation point and train (the first wins a tie).
fn daf_peak(design: &Design, a: &Analysis) -> Option<DafPeak> {
    let mut best: Option<(f64, usize, usize, usize)> = None;
    for i in 0..a.speeds.len() {
        for j in 0..design.points.len() {
            let (t, v) = a.envelope(i, j, |r| r.daf);
            if v.is_finite() && best.is_none_or(|b| v > b.0) {
                best = Some((v, t, i, j));
            }
        }
    }
    let (value, t, i, j) = best?;
    Some(DafPeak {
        point: j,
        speed_index: i,
        speed_kmh: ms_to_kmh(a.speeds[i]),
        value,
        text: crate::units::format_value(value),
        train: a
            .trains
            .get(t)
            .map(|tr| tr.name.clone())
            .unwrap_or_default(),
    })
}

struct Marks {
    daf: Vec<MeasuredMark>,
    deflection_mm: Vec<MeasuredMark>,
    acceleration: Vec<MeasuredMark>,
}

/// Measured peaks as figure marks. The measured DAF is the measured peak deflection over the
/// computed static deflection (exact statics of the crawling train) at that point, for the
/// train whose computed peak the comparison shows, at the nearest analysed speed.
fn measured_marks(design: &Design, a: &Analysis) -> Marks {
    let mut out = Marks {
        daf: vec![],
        deflection_mm: vec![],
        acceleration: vec![],
    };
    for m in &design.measurements.peaks {
        let Some(i) = crate::analysis::nearest_speed(&a.speeds, m.speed) else {
            continue;
        };
        let speed_kmh = ms_to_kmh(m.speed);
        let point = m.point;
        if let Some(w) = m.deflection {
            out.deflection_mm.push(MeasuredMark {
                speed_kmh,
                value: w * 1e3,
                point,
            });
            let (t, _) = a.envelope(i, point, |r| r.max_deflection);
            let stat = a
                .trains
                .get(t)
                .and_then(|tr| tr.sweep.speeds.get(i))
                .and_then(|s| s.points.get(point))
                .map(|p| p.static_deflection);
            if let Some(st) = stat.filter(|s| s.is_finite() && *s > 0.0) {
                out.daf.push(MeasuredMark {
                    speed_kmh,
                    value: w / st,
                    point,
                });
            }
        }
        if let Some(acc) = m.acceleration {
            out.acceleration.push(MeasuredMark {
                speed_kmh,
                value: acc,
                point,
            });
        }
    }
    out
}

/// With several trains: the train of the sweep-based check with the largest utilization
/// that names one, and a note saying which check that is.
fn governing_train(design: &Design, findings: &[Finding]) -> (Option<String>, Option<String>) {
    if design.trains.len() < 2 {
        return (None, None);
    }
    let best = findings
        .iter()
        .filter(|f| f.governing.train.is_some())
        .max_by(|x, y| {
            let u = |f: &Finding| {
                if f.utilization.is_nan() {
                    f64::INFINITY
                } else {
                    f.utilization
                }
            };
            u(x).total_cmp(&u(y))
        });
    match best {
        Some(f) => (
            f.governing.train.clone(),
            Some(format!(
                "{}, utilization {}",
                f.id,
                view::fmt_utilization(f.utilization)
            )),
        ),
        None => (None, None),
    }
}

/// The time histories at the governing speed: `governing` when the caller computed the
/// passage of the governing check (`rules::governing_case`), else the speed of the largest
/// dynamic deflection of the sweep; at the governing check's point when it names one, else
/// where the deflection is largest. Beside the dynamic deflection, the exact quasi-static
/// crawl of the same train at the same point and head positions
/// (`dynamics::static_deflection_crawl`), its peak (`dynamics::static_deflection_envelope`),
/// and the times the head enters and the tail leaves the bridge.
fn history_plot(
    design: &Design,
    a: &Analysis,
    findings: &[Finding],
    governing: Option<&Passage>,
) -> Option<HistoryPlot> {
    // The caller names the train of a passage it computed; the fallback names its own.
    let check = governing.and(crate::rules::governing_finding(findings));
    let (best, t, train): (&Passage, usize, Option<String>) = match governing {
        Some(p) => {
            let (_, t) = crate::rules::governing_case(design, findings).unwrap_or((p.speed, 0));
            (p, t, None)
        }
        None => {
            let t = (0..a.trains.len()).max_by(|&x, &y| {
                peak(&a.trains[x].sweep.governing).total_cmp(&peak(&a.trains[y].sweep.governing))
            })?;
            let name = (a.trains.len() > 1).then(|| a.trains[t].name.clone());
            (&a.trains[t].sweep.governing, t, name)
        }
    };
    let largest = (0..best.peaks.len()).max_by(|&p, &q| {
        best.peaks[p]
            .max_deflection
            .total_cmp(&best.peaks[q].max_deflection)
    })?;
    let named = check
        .and_then(|f| f.governing.point.as_ref())
        .and_then(|label| design.points.iter().position(|p| &p.label == label))
        .filter(|&j| j < best.peaks.len());
    let j = named.unwrap_or(largest);
    // The engine counts deflection positive downward; the figure draws downward negative.
    let deflection_mm: Vec<f64> = best.deflection[j].iter().map(|w| -w * 1e3).collect();
    let acceleration_m_s2 = best.acceleration[j].clone();
    let pk = &best.peaks[j];
    let v = best.speed;
    let beam = &design.bridge.beam;
    let load = design.trains.get(t).map(|tr| &tr.load);
    let x = design.points.get(j).map_or(pk.x, |p| p.x);
    let heads: Vec<f64> = best.times.iter().map(|t| v * t).collect();
    let crawl =
        load.and_then(|l| crate::dynamics::static_deflection_crawl(beam, l, x, &heads).ok());
    let static_head = load
        .and_then(|l| crate::dynamics::static_deflection_envelope(beam, l, &[x]).ok())
        .and_then(|e| e.first().copied());
    let mm = |v: f64| format!("{}\u{a0}mm", crate::units::format_value(v));
    let s = |t: f64| format!("{}\u{a0}s", format_sig(t, 4));
    // The sign a peak has in the drawn record: that of the sample nearest its time.
    let sign_at = |y: &[f64], time: f64| -> f64 {
        let k = (0..best.times.len())
            .min_by(|&a, &b| {
                (best.times[a] - time)
                    .abs()
                    .total_cmp(&(best.times[b] - time).abs())
            })
            .unwrap_or(0);
        if y.get(k).copied().unwrap_or(1.0) < 0.0 {
            -1.0
        } else {
            1.0
        }
    };
    let deflection_peak = pk.max_deflection.is_finite().then(|| HistoryPeak {
        value: sign_at(&deflection_mm, pk.max_deflection_time) * pk.max_deflection * 1e3,
        time_s: pk.max_deflection_time,
        text: mm(pk.max_deflection * 1e3),
        time_text: s(pk.max_deflection_time),
    });
    let acceleration_peak = pk.max_acceleration.is_finite().then(|| HistoryPeak {
        value: sign_at(&acceleration_m_s2, pk.max_acceleration_time) * pk.max_acceleration,
        time_s: pk.max_acceleration_time,
        text: format!(
            "{}\u{a0}m/s²",
            crate::units::format_value(pk.max_acceleration)
        ),
        time_text: s(pk.max_acceleration_time),
    });
    let static_peak = static_head
        .filter(|e| e.max_deflection.is_finite() && e.max_deflection > 0.0 && v > 0.0)
        .map(|e| {
            let time = e.head_position / v;
            HistoryPeak {
                // Drawn downward negative, as the records.
                value: -e.signed_deflection * 1e3,
                time_s: time,
                // The check's number: the sweep's exact static peak at this point.
                text: mm(pk.static_deflection * 1e3),
                time_text: s(time),
            }
        });
    let daf_text = if static_peak.is_some() && pk.static_deflection > 0.0 {
        crate::units::format_value(pk.daf)
    } else {
        String::new()
    };
    let exit = load.map(|l| (beam.length() + l.length()) / v);
    let on_point = check.filter(|_| named.is_some());
    Some(HistoryPlot {
        speed_kmh: ms_to_kmh(v),
        point_label: design
            .points
            .get(j)
            .map(|p| p.label.clone())
            .unwrap_or_default(),
        time_s: best.times.clone(),
        deflection_mm,
        acceleration_m_s2,
        train,
        static_deflection_mm: crawl
            .map(|c| c.iter().map(|w| -w * 1e3).collect())
            .unwrap_or_default(),
        entry_s: load.map(|_| 0.0),
        exit_s: exit.filter(|e| e.is_finite()),
        deflection_peak,
        static_peak,
        acceleration_peak,
        daf_text,
        check: on_point.map(|f| f.id.clone()),
        check_is_daf: on_point.is_some_and(|f| f.kind.figure() == Some(Figure::Daf)),
    })
}

fn peak(p: &Passage) -> f64 {
    p.peaks.iter().map(|x| x.max_deflection).fold(0.0, f64::max)
}

fn resonance_plot(design: &Design, a: &Analysis) -> ResonancePlot {
    let mut lengths: Vec<CharacteristicLength> = vec![];
    for t in &design.trains {
        for (name, l) in &t.characteristic_lengths {
            if !lengths.iter().any(|c| (c.length_m - l).abs() < 1e-9) {
                let name = if design.trains.len() > 1 {
                    format!("{name} ({})", t.load.name)
                } else {
                    name.clone()
                };
                lengths.push(CharacteristicLength { name, length_m: *l });
            }
        }
    }
    ResonancePlot {
        frequencies_hz: a.modes.frequencies_hz.clone(),
        lengths,
        speed_from_kmh: a.speeds.first().map(|v| ms_to_kmh(*v)).unwrap_or(0.0),
        speed_to_kmh: a.speeds.last().map(|v| ms_to_kmh(*v)).unwrap_or(0.0),
        harmonics: 3,
    }
}

fn mode_plot(design: &Design, a: &Analysis) -> ModeShapePlot {
    let beam = &design.bridge.beam;
    let total = beam.length();
    let n = 240;
    let shapes = (0..a.modes.len().min(3))
        .map(|m| {
            let x_m: Vec<f64> = (0..=n).map(|k| total * k as f64 / n as f64).collect();
            let raw: Vec<f64> = x_m.iter().map(|&x| a.modes.shape(m, x)).collect();
            let max = raw.iter().fold(0.0_f64, |acc, v| acc.max(v.abs()));
            // Sign: the largest ordinate positive, that is downward (the engine's w and φ are
            // positive downward, the direction of the load), for a stable figure.
            let k = raw.iter().position(|v| v.abs() == max).unwrap_or(0);
            let sign = if raw[k] < 0.0 { -1.0 } else { 1.0 };
            ModeShape {
                mode: m as u32 + 1,
                frequency_hz: a.modes.frequencies_hz[m],
                x_m,
                shape: raw
                    .iter()
                    .map(|v| if max > 0.0 { sign * v / max } else { 0.0 })
                    .collect(),
            }
        })
        .collect();
    ModeShapePlot {
        supports_m: beam.supports(),
        shapes,
    }
}

fn method_rows(design: &Design, a: &Analysis) -> Vec<TextRow> {
    let row = |label: &str, text: String| TextRow {
        label: label.into(),
        text: keep_units_on_line(&text),
    };
    let beam = if design.bridge.beam.spans.len() == 1 {
        "Euler-Bernoulli beam, simply supported; analytic modes sin(nπx/l)".to_string()
    } else {
        "Euler-Bernoulli beam, continuous over pinned supports; Hermite cubic finite elements with consistent mass, mass-normalized modes evaluated between nodes with the element shape functions".to_string()
    };
    let step = a
        .trains
        .first()
        .map(|t| t.sweep.time_step_rule.clone())
        .unwrap_or_default();
    let modes_text = match &design.modes {
        crate::dynamics::ModeSelection::UpTo {
            max_frequency_hz,
            min_count,
        } => format!(
            "all modes up to {} Hz, at least {min_count}: {} modes used ({} Hz highest)",
            format_sig(*max_frequency_hz, 4),
            a.modes.len(),
            format_sig(*a.modes.frequencies_hz.last().unwrap_or(&0.0), 4)
        ),
        crate::dynamics::ModeSelection::Count(n) => format!("the first {n} modes"),
    };
    vec![
        row("Beam theory", beam),
        row("Modes", modes_text),
        row(
            "Damping",
            format!(
                "modal damping ratio {} % in every mode",
                format_sig(design.bridge.damping * 100.0, 3)
            ),
        ),
        row(
            "Loads",
            "constant forces (and uniform patches for distributed cars) moving at constant speed; no vehicle dynamics, no track irregularity".into(),
        ),
        row(
            "Integration",
            format!("modal superposition, each mode integrated by a recurrence exact for a load linear within a step (Nigam-Jennings). {step}"),
        ),
        row(
            "Peak refinement",
            {
                let r = crate::format::document::peak_refinement(a);
                if r.is_empty() {
                    "none: the sweep speeds as given".to_string()
                } else {
                    format!("{r}; a check's verdict does not depend on where the sweep's steps fall")
                }
            },
        ),
        row(
            "DAF",
            "peak dynamic |deflection| over the passage divided by the peak static |deflection| at the same point under the same train crawling (Fryba; EN 1991-2 6.4.6.5). Not the paper's Z_m, which divides by the deflection under one concentrated force.".into(),
        ),
        row(
            "Static reference",
            "exact statics (influence lines by Maxwell reciprocity from an exact beam solution), not truncated modes".into(),
        ),
        row(
            "l in V_cr, η, α",
            format!("{} m, {}", format_sig(a.derived.span_length_m, 5), a.derived.span_length_rule),
        ),
        row(
            "References",
            "Ji W. et al., Development of Simplified Methods for Levitation Force Distribution in Maglev Vehicles Using Frequency Ratio Tests, Sensors 24 (2024) 5527. Frýba L., Vibration of Solids and Structures under Moving Loads, 3rd ed., Thomas Telford 1999. EN 1991-2:2003.".into(),
        ),
    ]
}

/// The derived quantities' display strings with every number kept on one line with its unit.
fn on_one_line(mut d: view::Derived) -> view::Derived {
    for s in [
        &mut d.f1_text,
        &mut d.length_note,
        &mut d.design_speed_text,
        &mut d.critical_speed_text,
        &mut d.modes_note,
    ] {
        *s = keep_units_on_line(s);
    }
    for f in &mut d.formulas {
        f.value_text = keep_units_on_line(&f.value_text);
    }
    d
}

/// Which modes the analysis includes and why there: the design's selection, raised (never
/// lowered) by the rule set's cut-off when it has one.
fn modes_note(design: &Design, a: &Analysis) -> String {
    let top = a.modes.frequencies_hz.last().copied().unwrap_or(f64::NAN);
    let own = match &design.modes {
        crate::dynamics::ModeSelection::UpTo {
            max_frequency_hz,
            min_count,
        } => format!(
            "every mode up to {} Hz, at least {min_count}",
            format_sig(*max_frequency_hz, 4)
        ),
        crate::dynamics::ModeSelection::Count(n) => format!("the first {n} modes"),
    };
    match &a.mode_cutoff {
        Some(c) => format!(
            "{} modes up to {} Hz. The design asks for {own}; the rule set raises the cut-off to {} Hz ({}), so every mode up to it is included.",
            a.modes.len(),
            format_sig(top, 4),
            format_sig(c.required_hz, 4),
            c.rule
        ),
        None => format!(
            "{} modes up to {} Hz: {own}, as the design file asks; the rule set sets no cut-off.",
            a.modes.len(),
            format_sig(top, 4)
        ),
    }
}

/// The assumptions behind the verdict, stated so that a checker need not infer them.
fn assumption_rows(design: &Design, rules: &RuleSet, a: &Analysis) -> Vec<TextRow> {
    use crate::rules::Kind;
    let row = |label: &str, text: String| TextRow {
        label: label.into(),
        text: keep_units_on_line(&text),
    };
    let has = |k: Kind| rules.checks.iter().any(|c| c.kind.kind() == k);
    let en = rules
        .checks
        .iter()
        .any(|c| c.clause.contains("EN 199") || c.kind.kind().name().contains("code"))
        || has(Kind::DynamicFactorEnvelope)
        || has(Kind::FirstFrequencyLimits)
        || has(Kind::MaxDeckAccelerationByTrack)
        || has(Kind::TrainSelection);
    let masses: Vec<String> = design
        .bridge
        .beam
        .spans
        .iter()
        .map(|s| format_sig(s.mass / 1e3, 4))
        .collect();
    let mut masses_u = masses.clone();
    masses_u.dedup();
    let mut rows = vec![row(
        "Mass",
        format!(
            "the mass per length of the design file ({} t/m) is taken as exact: no lower or upper bound of the mass was varied (EN 1991-2:2003 6.4.6.3.2 asks for both when resonance governs), so frequencies, speeds of resonance and peaks hold for this mass only",
            masses_u.join(", ")
        ),
    )];
    rows.push(row(
        "Track irregularity φ''",
        if has(Kind::DynamicFactorEnvelope) {
            "not modelled in the dynamic analysis: the loads cross a perfect track, so each DAF is 1 + φ'_dyn. It enters the load-effect comparison of EN 1991-2:2003 6.4.6.5(3) as the allowance φ''/2 of Annex C at the design speed (with n0 = f1): the trains' side is (1 + φ'_dyn + φ''/2) times their static effect".to_string()
        } else {
            "not modelled: the loads cross a perfect track and no allowance for irregularity enters any check; each DAF is that of the smooth passage".to_string()
        },
    ));
    rows.push(row(
        "National Annex",
        if en {
            "none: the EN 1991-2 and EN 1990 values are the recommended values of the EN text; no National Annex choice is applied".to_string()
        } else {
            format!(
                "none: the limits are those of the rule set `{}` as it states them",
                rules.id
            )
        },
    ));
    let spans = design.bridge.beam.spans.len();
    if has(Kind::FirstFrequencyLimits) {
        rows.push(row(
            "Figure 6.10",
            if spans > 1 {
                "the figure's limits are drawn for simply supported spans; on this continuous beam they are applied with L the longest span and f1 of the continuous beam, an approximation the code does not state. The check is informative unless the rule set requires it".to_string()
            } else {
                "applied to the simply supported span with L its length and n0 = f1".to_string()
            },
        ));
    }
    if let Some(r) = design.inputs.iter().find(|r| r.path.contains("(derived")) {
        rows.push(row(
            "Derived values",
            format!(
                "{} = {}: derived from the given f1 = {} Hz for the spans and mass of the design file, not given; marked \"derived\" in the inputs",
                r.path.split(" (").next().unwrap_or(&r.path),
                crate::units::si_symbols(&r.value),
                format_sig(a.derived.f1_hz, 4)
            ),
        ));
    }
    let lengths: Vec<String> = design
        .trains
        .iter()
        .take(3)
        .map(|t| format!("{} m ({})", format_sig(t.load.length(), 5), t.load.name))
        .collect();
    rows.push(row(
        "Train length",
        format!(
            "the train's length from its first to its last load, {}{}; with the beam length it sets how long each passage is computed ((L + train length) / v, then free vibration)",
            lengths.join(", "),
            if design.trains.len() > 3 { ", …" } else { "" }
        ),
    ));
    rows
}

/// f1, V_cr, eta and alpha as the analysis derived them (Ji et al. 2024, eq. 7; Fryba 1972),
/// shaped for display: nothing is computed again here.
fn derived(d: &crate::analysis::Derived) -> view::Derived {
    let vcr = d.critical_speed_ms;
    let v = d.design_speed_ms;
    let vcr_text = format!(
        "{} km/h ({} m/s)",
        fmt_fixed(ms_to_kmh(vcr), 0),
        fmt_fixed(vcr, 1)
    );
    let eta_text = fmt_fixed(d.eta_design, 3);
    let alpha_text = fmt_fixed(d.alpha_design, 3);
    view::Derived {
        frequencies: d
            .frequencies_hz
            .iter()
            .enumerate()
            .map(|(i, &f)| FrequencyRow {
                mode: i as u32 + 1,
                frequency_hz: f,
                frequency_text: fmt_fixed(f, 2),
                period_text: fmt_fixed(1.0 / f, 3),
            })
            .collect(),
        f1_hz: d.f1_hz,
        f1_text: format!("{} Hz", format_sig(d.f1_hz, 4)),
        length_m: d.span_length_m,
        length_note: d.span_length_rule.clone(),
        design_speed_kmh: ms_to_kmh(v),
        design_speed_text: format!(
            "{} km/h ({} m/s)",
            fmt_fixed(ms_to_kmh(v), 0),
            fmt_fixed(v, 1)
        ),
        critical_speed_kmh: ms_to_kmh(vcr),
        critical_speed_ms: vcr,
        critical_speed_text: vcr_text.clone(),
        eta_design: d.eta_design,
        eta_text: eta_text.clone(),
        alpha_design: d.alpha_design,
        alpha_text: alpha_text.clone(),
        modes_note: String::new(),
        formulas: vec![
            FormulaRow {
                quantity: "Critical speed V_cr".into(),
                formula: "V_cr = 2 l f1".into(),
                value_text: vcr_text,
                source: "Ji et al. 2024".into(),
            },
            FormulaRow {
                quantity: "Frequency ratio η (at the design speed)".into(),
                formula: "η = v / (l f1) = 2 v / V_cr".into(),
                value_text: eta_text,
                source: "Ji et al. 2024".into(),
            },
            FormulaRow {
                quantity: "Speed parameter α (at the design speed)".into(),
                formula: "α = v / (2 l f1)".into(),
                value_text: alpha_text,
                source: "Frýba 1999".into(),
            },
        ],
    }
}

/// The whole view for one checked design.
pub fn build(
    design: &Design,
    rules: &RuleSet,
    analysis: &Analysis,
    findings: &[Finding],
    status: Status,
    governing: Option<&Passage>,
    p: &Provenance,
) -> ReportView {
    let trains: Vec<String> = design.trains.iter().map(|t| t.load.name.clone()).collect();
    let (governing_train, governing_train_note) = governing_train(design, findings);
    ReportView {
        cover: Cover {
            project: design.project.name.clone(),
            bridge: keep_units_on_line(&bridge_text(design)),
            train: if trains.len() > 3 {
                format!(
                    "{} trains: {} … {}",
                    trains.len(),
                    trains[0],
                    trains[trains.len() - 1]
                )
            } else {
                trains.join(", ")
            },
            rules_id: rules.id.clone(),
            rules_title: rules.title.clone(),
            rules_version: rules.version.clone(),
            status,
            date: p.date.into(),
            guideway_version: env!("CARGO_PKG_VERSION").into(),
            source_revision: crate::format::document::source_revision(),
            rules_source: rules.source.clone(),
            rules_note: rules.note.clone(),
            rules_not_checked: rules.not_checked.clone(),
            document: design.document.clone(),
            governing_train,
            governing_train_note,
        },
        checks: findings.iter().map(check_row).collect(),
        derived: on_one_line(view::Derived {
            modes_note: modes_note(design, analysis),
            ..derived(&analysis.derived)
        }),
        plots: PlotData {
            sweep: sweep_plot(design, analysis, findings),
            history: history_plot(design, analysis, findings, governing),
            resonance: resonance_plot(design, analysis),
            modes: mode_plot(design, analysis),
            measured_histories: vec![],
        },
        inputs: design
            .inputs
            .iter()
            .map(|r| view::InputRow {
                path: r.path.clone(),
                value: keep_units_on_line(&crate::units::si_symbols(&r.value)),
                default: r.default,
                derived: r.path.contains("(derived"),
            })
            .chain(design.trains.iter().map(|t| view::InputRow {
                path: format!("train `{}`", t.load.name),
                value: keep_units_on_line(&t.description),
                default: false,
                derived: false,
            }))
            .collect(),
        measured: measured_rows(design, analysis),
        measured_note: measured_note(design, analysis),
        method: method_rows(design, analysis),
        tables: result_tables(design, analysis),
        assumptions: assumption_rows(design, rules, analysis),
        provenance: view::Provenance {
            guideway_version: env!("CARGO_PKG_VERSION").into(),
            design_file: p.design_file.into(),
            design_sha256: p.design_sha256.into(),
            rules_file: p.rules_file.into(),
            rules_sha256: p.rules_sha256.into(),
            date: p.date.into(),
        },
        row: row_view(design, analysis),
        // Set by the caller from the outcome's comparison (see [`load_effects`]).
        load_effects: None,
        deck: analysis.deck.as_ref().map(|d| deck_view(d, analysis)),
        model: Some(model_sketch(design)),
        axles: axle_diagrams(design),
    }
}

/// The envelope along the deck for display: the acceleration, moment and shear curves in
/// m/s², kN·m and kN, and the governing extreme of every quantity with its case.
fn deck_view(d: &crate::analysis::DeckEnvelope, a: &Analysis) -> view::DeckView {
    use crate::dynamics::Quantity as Q;
    let train = |i: usize| a.trains.get(i).map_or_else(String::new, |t| t.name.clone());
    let span = |x: f64| crate::format::deck_table::span_of(&d.supports, x).to_string();
    let with_unit = |v: f64, unit: &str| format!("{}\u{a0}{unit}", format_sig(v, 4));
    let curves = |q: Q, scale: f64, unit: &str| -> view::DeckCurves {
        let pts = d.series(q).map_or(&[][..], |s| s.points.as_slice());
        let crawl = |f: fn(&crate::analysis::CrawlEnvelope) -> f64| -> Vec<f64> {
            pts.iter()
                .filter_map(|p| p.crawl.as_ref().map(|c| f(c) * scale))
                .collect()
        };
        let g = d.series(q).and_then(|s| s.governing());
        let (gx, gv) = g.map_or((f64::NAN, f64::NAN), |p| (p.x, p.peak().value * scale));
        view::DeckCurves {
            max: pts.iter().map(|p| p.max.value * scale).collect(),
            min: pts.iter().map(|p| p.min.value * scale).collect(),
            crawl_max: crawl(|c| c.max.value),
            crawl_min: crawl(|c| c.min.value),
            governing_x_m: gx,
            governing_value: gv,
            governing_text: format!(
                "governing: {} at x\u{a0}=\u{a0}{}\u{a0}m",
                with_unit(gv, unit),
                format_sig(gx, 5)
            ),
        }
    };
    let row = |quantity: String, p: &crate::analysis::DeckPoint, scale: f64, unit: &str| {
        let e = p.peak();
        let crawl = p.crawl.as_ref().map(|c| {
            let v = if e.value >= 0.0 {
                c.max.value
            } else {
                c.min.value
            };
            with_unit(v * scale, unit)
        });
        view::DeckMaxRow {
            quantity,
            value_text: with_unit(e.value * scale, unit),
            x_text: format_sig(p.x, 5),
            span_text: span(p.x),
            speed_text: fmt_fixed(ms_to_kmh(e.speed), 1),
            train: train(e.train),
            crawl_text: crawl.unwrap_or_default(),
        }
    };
    let mut maxima = vec![];
    for (q, name, scale, unit) in [
        (Q::Deflection, "deflection", 1e3, "mm"),
        (Q::Acceleration, "acceleration", 1.0, "m/s²"),
        (Q::BendingMoment, "bending moment", 1e-3, "kN·m"),
        (Q::Shear, "shear", 1e-3, "kN"),
        (Q::Rotation, "rotation", 1e3, "mrad"),
    ] {
        if let Some(p) = d.series(q).and_then(|s| s.governing()) {
            maxima.push(row(name.into(), p, scale, unit));
        }
    }
    if let Some(s) = d.series(Q::Reaction) {
        for (k, p) in s.points.iter().enumerate() {
            maxima.push(row(format!("reaction, support {}", k + 1), p, 1e-3, "kN"));
        }
    }
    view::DeckView {
        x_m: d.positions.clone(),
        supports_m: d.supports.clone(),
        acceleration: curves(Q::Acceleration, 1.0, "m/s²"),
        moment: curves(Q::BendingMoment, 1e-3, "kN·m"),
        shear: curves(Q::Shear, 1e-3, "kN"),
        maxima,
    }
}

// ---- model sketch and axle diagrams

/// `v` to four significant digits, large and small magnitudes as "1.234 × 10¹¹" (no "e").
fn sci(v: f64) -> String {
    let s = format_sig(v, 4);
    let Some((m, e)) = s.split_once('e') else {
        return s;
    };
    let sup: String = e
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            other => other,
        })
        .collect();
    format!("{m} × 10{sup}")
}

/// The model as analysed: every girder's spans with EI and mass (EI marked where it was
/// derived from the given f1, as the inputs table marks it), supports, evaluation points,
/// and the girders and joints of a row.
fn model_sketch(design: &Design) -> ModelSketch {
    let row = &design.bridge.row;
    let starts = row.starts();
    let many = row.girders.len() > 1;
    let nb = crate::units::NBSP;
    let mut spans = vec![];
    let mut supports_m = vec![];
    for (g, (girder, start)) in row.girders.iter().zip(&starts).enumerate() {
        // EI derived from f1: the inputs say so ("bridge.ei (derived from f1)" for every
        // girder, or a girder's own path in a row).
        let derived = design.inputs.iter().any(|r| {
            r.path.contains("(derived from f1)")
                && (!r.path.contains("girders[") || r.path.contains(&format!("girders[{g}]")))
        });
        let sup = girder.beam.supports();
        supports_m.extend(sup.iter().map(|x| start + x));
        for (k, sp) in girder.beam.spans.iter().enumerate() {
            spans.push(SketchSpan {
                label: if many {
                    format!("girder {}, span {}", g + 1, k + 1)
                } else {
                    format!("span {}", k + 1)
                },
                start_m: start + sup[k],
                length_m: sp.length,
                length_text: format!("{}{nb}m", format_sig(sp.length, 5)),
                ei_text: format!("{}{nb}N·m²", sci(sp.ei)),
                mass_text: format!("{}{nb}kg/m", sci(sp.mass)),
                ei_derived: derived,
            });
        }
    }
    let girders = if many {
        row.girders
            .iter()
            .zip(&starts)
            .enumerate()
            .map(|(g, (girder, start))| SketchGirder {
                label: format!("girder {}", g + 1),
                start_m: *start,
                length_m: girder.beam.length(),
            })
            .collect()
    } else {
        vec![]
    };
    let joints_m = row
        .girders
        .iter()
        .zip(&starts)
        .take(row.girders.len().saturating_sub(1))
        .map(|(girder, start)| start + girder.beam.length() + 0.5 * girder.gap_after)
        .collect();
    ModelSketch {
        spans,
        supports_m,
        points: design
            .points
            .iter()
            .map(|p| SketchPoint {
                label: p.label.clone(),
                x_m: p.x,
            })
            .collect(),
        girders,
        joints_m,
        supports_note: "Supports restrain the vertical deflection only (the beam rotates freely over each and carries no axial force): drawn pinned at the left end of each girder and as rollers elsewhere.".into(),
    }
}

/// Each train's loads for its axle diagram (kN, kN/m, m behind the head).
fn axle_diagrams(design: &Design) -> Vec<AxleDiagram> {
    let nb = crate::units::NBSP;
    design
        .trains
        .iter()
        .map(|t| {
            let l = &t.load;
            let (lo, hi) = l.forces.iter().fold((f64::INFINITY, 0.0_f64), |(a, b), p| {
                (a.min(p.force), b.max(p.force))
            });
            let mut parts = vec![];
            if !l.forces.is_empty() {
                let range = if format_sig(lo / 1e3, 4) == format_sig(hi / 1e3, 4) {
                    format!("{}{nb}kN each", format_sig(hi / 1e3, 4))
                } else {
                    format!(
                        "{}{nb}kN to {}{nb}kN",
                        format_sig(lo / 1e3, 4),
                        format_sig(hi / 1e3, 4)
                    )
                };
                parts.push(format!("{} forces, {range}", l.forces.len()));
            }
            if !l.patches.is_empty() {
                let q = l
                    .patches
                    .iter()
                    .map(|p| p.intensity)
                    .fold(0.0_f64, f64::max);
                parts.push(format!(
                    "{} uniform patches, up to {}{nb}kN/m",
                    l.patches.len(),
                    format_sig(q / 1e3, 4)
                ));
            }
            parts.push(format!(
                "{}{nb}kN in all",
                format_sig(l.total_force() / 1e3, 5)
            ));
            parts.push(format!("{}{nb}m long", format_sig(l.length(), 5)));
            AxleDiagram {
                train: l.name.clone(),
                forces: l
                    .forces
                    .iter()
                    .map(|p| AxleForce {
                        offset_m: p.offset,
                        force_kn: p.force / 1e3,
                    })
                    .collect(),
                patches: l
                    .patches
                    .iter()
                    .map(|p| AxlePatch {
                        offset_m: p.offset,
                        length_m: p.length,
                        intensity_kn_m: p.intensity / 1e3,
                    })
                    .collect(),
                length_m: l.length(),
                summary: parts.join(", "),
            }
        })
        .collect()
}

/// The 6.4.6.5(3) comparison along the deck, re-shaped for display: series in kN·m and kN,
/// and the largest design effect of each sign with its position and governing side.
pub fn load_effects(c: &crate::rules::evaluate::Comparison) -> view::LoadEffectsView {
    use crate::codes::dynamic_comparison::{Governs, SectionDesign};
    use crate::units::format_sig;
    let series = |list: &[SectionDesign]| view::EffectSeries {
        design_max: list.iter().map(|s| s.max.design / 1e3).collect(),
        design_min: list.iter().map(|s| s.min.design / 1e3).collect(),
        trains_max: list.iter().map(|s| s.max.trains / 1e3).collect(),
        trains_min: list.iter().map(|s| s.min.trains / 1e3).collect(),
        static_max: list.iter().map(|s| s.max.classified / 1e3).collect(),
        static_min: list.iter().map(|s| s.min.classified / 1e3).collect(),
        trains_govern_max: list
            .iter()
            .map(|s| s.max.governs == Governs::Trains)
            .collect(),
        trains_govern_min: list
            .iter()
            .map(|s| s.min.governs == Governs::Trains)
            .collect(),
    };
    let mut maxima = vec![];
    for (list, unit, names) in [
        (&c.moment, "kN·m", ["sagging moment", "hogging moment"]),
        (&c.shear, "kN", ["positive shear", "negative shear"]),
    ] {
        for (k, name) in names.iter().enumerate() {
            let side = |s: &SectionDesign| if k == 0 { s.max } else { s.min };
            let best = list.iter().max_by(|a, b| {
                let (a, b) = (side(a).design, side(b).design);
                if k == 0 {
                    a.total_cmp(&b)
                } else {
                    b.total_cmp(&a)
                }
            });
            if let Some(s) = best {
                let d = side(s);
                if d.design != 0.0 {
                    maxima.push(view::LoadEffectRow {
                        effect: (*name).into(),
                        design_text: format_sig(d.design / 1e3, 4),
                        unit: unit.into(),
                        x_text: format_sig(s.x, 5),
                        governs: d.governs.describe().into(),
                        trains_text: format_sig(d.trains / 1e3, 4),
                        static_text: format_sig(d.classified / 1e3, 4),
                    });
                }
            }
        }
    }
    let models: Vec<&str> = c.models.iter().map(|m| m.label()).collect();
    view::LoadEffectsView {
        factors_text: format!(
            "Φ{} = {} for L_Φ = {} m ({}); φ'' = {} (Annex C at the design speed); α = {}; static load models: {}",
            match c.maintenance {
                crate::codes::en1991_2::Maintenance::Careful => "2",
                crate::codes::en1991_2::Maintenance::Standard => "3",
            },
            format_sig(c.phi, 4),
            format_sig(c.l_phi_m, 4),
            c.l_phi_case,
            format_sig(c.phi_double_prime, 3),
            format_sig(c.alpha, 3),
            models.join(" and ")
        ),
        x_m: c.moment.iter().map(|s| s.x).collect(),
        moment: series(&c.moment),
        shear: series(&c.shear),
        maxima,
    }
}

/// The row of girders for display, from the result document's shape of it; `None` for a
/// single girder.
fn row_view(design: &Design, a: &Analysis) -> Option<view::RowView> {
    if design.bridge.row.girders.len() < 2 {
        return None;
    }
    let r = crate::format::row::RowOut::build(design, a)?;
    let dec = |_unit: &str, v: f64| crate::units::format_value(v);
    let line = |what: String, unit: &str, p: &crate::format::row::PeakOut| view::RowLine {
        what,
        unit: unit.into(),
        peak_text: dec(unit, p.peak),
        static_text: dec(unit, p.static_peak),
        daf_text: p.daf.map(|d| fmt_fixed(d, 3)).unwrap_or_else(|| "–".into()),
        speed_text: fmt_fixed(p.speed_kmh, 0),
        head_text: format_sig(p.head_m, 5),
    };
    let girders = r
        .girders
        .iter()
        .map(|g| {
            let beam = &design.bridge.row.girders[g.girder - 1].beam;
            let spans: Vec<String> = g.spans_m.iter().map(|l| format_sig(*l, 5)).collect();
            let kind = if spans.len() == 1 {
                format!("{} m simply supported", spans[0])
            } else {
                format!("{} m continuous", spans.join(" + "))
            };
            let mut lines: Vec<view::RowLine> = g
                .supports
                .iter()
                .map(|p| {
                    line(
                        format!("rotation, {} (x = {} m)", p.position, format_sig(p.x_m, 5)),
                        "mrad",
                        p,
                    )
                })
                .collect();
            lines.extend(g.midspans.iter().map(|p| {
                line(
                    format!(
                        "deflection, {} (x = {} m)",
                        p.position,
                        format_sig(p.x_m, 5)
                    ),
                    "mm",
                    p,
                )
            }));
            view::RowGirder {
                label: format!("Girder {}", g.girder),
                description: format!(
                    "{kind}, f1 = {} Hz, from x = {} m",
                    fmt_fixed(g.f1_hz, 2),
                    format_sig(g.start_m, 5)
                ),
                start_m: g.start_m,
                length_m: g.length_m,
                supports_m: beam.supports().iter().map(|x| g.start_m + x).collect(),
                lines,
            }
        })
        .collect();
    let joints: Vec<view::RowJoint> = r
        .joints
        .iter()
        .map(|j| view::RowJoint {
            label: format!("J{}", j.joint),
            x_m: j.kink_mrad.x_m,
            governing: r.governing_joint == Some(j.joint),
            line: line(
                format!(
                    "joint {} (girder {} | girder {}, x = {} m)",
                    j.joint,
                    j.girders[0],
                    j.girders[1],
                    format_sig(j.kink_mrad.x_m, 5)
                ),
                "mrad",
                &j.kink_mrad,
            ),
            kink_mrad: j.peak_kink_mrad_by_speed.clone(),
        })
        .collect();
    let summary = match r.governing_joint.and_then(|g| r.joints.get(g - 1)) {
        Some(j) => format!(
            "{} girders, {} joints. Governing joint: joint {} between girders {} and {} (x = {} m), kink {} mrad at {} km/h with the head of the train at {} m ({}).",
            r.girders.len(),
            r.joints.len(),
            j.joint,
            j.girders[0],
            j.girders[1],
            format_sig(j.kink_mrad.x_m, 5),
            dec("mrad", j.kink_mrad.peak),
            fmt_fixed(j.kink_mrad.speed_kmh, 0),
            format_sig(j.kink_mrad.head_m, 5),
            j.kink_mrad.train
        ),
        None => format!("{} girders.", r.girders.len()),
    };
    Some(view::RowView {
        summary,
        governing_joint: r.governing_joint,
        girders,
        joints,
        speeds_kmh: r.speeds_kmh.clone(),
        design_speed_kmh: crate::units::ms_to_kmh(design.design_speed),
    })
}

/// A speed as displayed in the results tables, km/h: to 0.01 km/h, trailing zeros dropped
/// (475, 476.2).
fn speed_text(kmh: f64) -> String {
    let s = fmt_fixed(kmh, 2);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The results tables' quantities: the metric and its display scale (SI to the table's unit:
/// DAF -, deflection mm, acceleration m/s²), printed in the one number format of the report.
const TABLE_METRICS: [(Metric, f64); 3] = [
    (Metric::Daf, 1.0),
    (Metric::Deflection, 1e3),
    (Metric::Acceleration, 1.0),
];

/// The largest finite value of `metric` over the (train, speed index) pairs given and every
/// evaluation point, with where it occurs; the first wins a tie. `None` when no value is
/// finite (a DAF where the static deflection is zero).
fn table_peak(
    design: &Design,
    a: &Analysis,
    cases: impl Iterator<Item = (usize, usize)>,
    (metric, scale): (Metric, f64),
) -> Option<TablePeak> {
    let mut best: Option<(f64, usize, usize, usize)> = None;
    for (t, i) in cases {
        let Some(s) = a.trains.get(t).and_then(|tr| tr.sweep.speeds.get(i)) else {
            continue;
        };
        for (j, p) in s.points.iter().enumerate() {
            let v = metric.of(p);
            if v.is_finite() && best.is_none_or(|b| v > b.0) {
                best = Some((v, t, i, j));
            }
        }
    }
    let (v, t, i, j) = best?;
    let value = v * scale;
    let kmh = ms_to_kmh(a.trains[t].sweep.speeds[i].speed);
    Some(TablePeak {
        value,
        text: crate::units::format_value(value),
        speed_kmh: kmh,
        speed_text: speed_text(kmh),
        point: design
            .points
            .get(j)
            .map(|p| p.label.clone())
            .unwrap_or_default(),
        train: a.trains[t].name.clone(),
    })
}

/// The envelope row at speed index `i` (over every train and point), labelled.
fn speed_row(design: &Design, a: &Analysis, label: String, kmh: f64, i: Option<usize>) -> SpeedRow {
    let peak = |m| {
        let i = i?;
        table_peak(design, a, (0..a.trains.len()).map(|t| (t, i)), m)
    };
    let analysed = i.and_then(|i| a.speeds.get(i)).map(|v| ms_to_kmh(*v));
    SpeedRow {
        label,
        speed_kmh: kmh,
        speed_text: speed_text(kmh),
        analysed_kmh: analysed,
        analysed_text: analysed.map_or_else(|| "outside the sweep".to_string(), speed_text),
        daf: peak(TABLE_METRICS[0]),
        deflection_mm: peak(TABLE_METRICS[1]),
        acceleration_m_s2: peak(TABLE_METRICS[2]),
    }
}

/// The results tables: per train the maxima over the whole sweep; the envelope at the design
/// speed, at 1.2 × it (EN 1991-2:2003 6.4.6.2(1)) and at every predicted resonance speed
/// v = f_n L / j inside the sweep (the ones the resonance figure marks), each read at the
/// nearest analysed speed; and the envelope at every analysed speed.
fn result_tables(design: &Design, a: &Analysis) -> ResultTables {
    let n = a.speeds.len();
    let trains = a
        .trains
        .iter()
        .enumerate()
        .map(|(t, tr)| {
            let peak = |m| table_peak(design, a, (0..n).map(|i| (t, i)), m);
            TrainMaxima {
                train: tr.name.clone(),
                daf: peak(TABLE_METRICS[0]),
                deflection_mm: peak(TABLE_METRICS[1]),
                acceleration_m_s2: peak(TABLE_METRICS[2]),
            }
        })
        .collect();
    // A named speed is read at the nearest analysed one only inside the swept range (a
    // rounding's width beyond its ends).
    let (lo, hi) = match (a.speeds.first(), a.speeds.last()) {
        (Some(l), Some(h)) => (*l, *h),
        _ => (f64::NAN, f64::NAN),
    };
    let at = |v_ms: f64| -> Option<usize> {
        let tol = 1e-9 * hi.abs().max(1.0);
        if v_ms >= lo - tol && v_ms <= hi + tol {
            crate::analysis::nearest_speed(&a.speeds, v_ms)
        } else {
            None
        }
    };
    let design_kmh = ms_to_kmh(design.design_speed);
    let mut named: Vec<(String, f64)> = vec![
        ("design speed".to_string(), design_kmh),
        ("1.2 × design speed".to_string(), 1.2 * design_kmh),
    ];
    for r in super::plots::resonance_speeds(&resonance_plot(design, a)) {
        named.push((
            format!(
                "resonance: mode {}, {} {} m, j = {}",
                r.mode, r.length_name, r.length_text, r.harmonic
            ),
            r.speed_kmh,
        ));
    }
    // Stable: the design speed stays before a resonance at the same speed.
    named.sort_by(|x, y| x.1.total_cmp(&y.1));
    let key_speeds = named
        .into_iter()
        .map(|(label, kmh)| speed_row(design, a, label, kmh, at(crate::units::kmh_to_ms(kmh))))
        .collect();
    let speeds = (0..n)
        .map(|i| speed_row(design, a, String::new(), ms_to_kmh(a.speeds[i]), Some(i)))
        .collect();
    ResultTables {
        trains,
        key_speeds,
        speeds,
    }
}

/// The comment under the measured table: the band of agreement and, when ratios fall outside
/// it, what that says about the model.
fn measured_note(design: &Design, a: &Analysis) -> String {
    let peaks = crate::measured::compare_peaks(design, a);
    let f1 = crate::measured::compare_f1(design, a);
    if peaks.is_empty() && f1.is_none() {
        return String::new();
    }
    let (low, high) = design.measurements.band();
    let source = if design.measurements.ratio_band.is_some() {
        "measurements.ratio_band of the design file"
    } else {
        "the default; set it with measurements.ratio_band"
    };
    let band = format!(
        "Band of agreement: measured / computed from {} to {} ({source}).",
        format_sig(low, 4),
        format_sig(high, 4)
    );
    let ratios: Vec<f64> = peaks
        .iter()
        .flat_map(|p| [p.deflection_ratio, p.acceleration_ratio])
        .chain(std::iter::once(f1.map(|c| c.ratio)))
        .flatten()
        .filter(|r| !(low..=high).contains(r))
        .collect();
    if ratios.is_empty() {
        return format!("{band} Every ratio lies inside it.");
    }
    let lo = ratios.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // Three digits, as each ratio prints in the table above it (1.35 there reads 1.35 here).
    let range = if format_sig(lo, 3) == format_sig(hi, 3) {
        format_sig(lo, 3)
    } else {
        format!("{} to {}", format_sig(lo, 3), format_sig(hi, 3))
    };
    keep_units_on_line(&format!(
        "{band} OUTSIDE THE BAND: {} of the ratios ({range}). The model does not reproduce the measured structure at these speeds (its stiffness, mass, supports or section differ from the real beam's, or the measurement is not of the quantity computed); until the difference is explained, the computed response is not confirmed by the site data.",
        ratios.len()
    ))
}

/// Measured peaks beside the computed ones: one row per measured quantity.
fn measured_rows(design: &Design, a: &Analysis) -> Vec<MeasuredRow> {
    let mut rows = vec![];
    let (low, high) = design.measurements.band();
    for m in crate::measured::compare_peaks(design, a) {
        let source = m.source.clone().unwrap_or_default();
        let speed_text = format_sig(m.speed_kmh, 4);
        let mut push = |quantity: &str, unit: &str, measured: f64, computed: f64, ratio: f64| {
            rows.push(MeasuredRow {
                speed_text: speed_text.clone(),
                point: m.point.clone(),
                quantity: quantity.into(),
                measured_text: format_sig(measured, 4),
                computed_text: format_sig(computed, 4),
                unit: unit.into(),
                ratio_text: format_sig(ratio, 3),
                ratio,
                train: m.train.clone(),
                source: source.clone(),
                outside_band: !(low..=high).contains(&ratio),
            })
        };
        if let (Some(x), Some(r)) = (m.measured_deflection_mm, m.deflection_ratio) {
            push("deflection", "mm", x, m.computed_deflection_mm, r);
        }
        if let (Some(x), Some(r)) = (m.measured_acceleration_m_s2, m.acceleration_ratio) {
            push("acceleration", "m/s²", x, m.computed_acceleration_m_s2, r);
        }
    }
    // The measured f1 against mode 1 of the analysis, in the same band (last, so that the
    // table's note names the train of the first peak).
    if let Some(c) = crate::measured::compare_f1(design, a) {
        rows.push(MeasuredRow {
            speed_text: "–".into(),
            point: "mode 1".into(),
            quantity: "f1".into(),
            measured_text: format_sig(c.measured_hz, 4),
            computed_text: format_sig(c.computed_hz, 4),
            unit: "Hz".into(),
            ratio_text: format_sig(c.ratio, 3),
            ratio: c.ratio,
            train: String::new(),
            source: design
                .measurements
                .f1
                .as_ref()
                .and_then(|m| m.source.clone())
                .unwrap_or_default(),
            outside_band: c.outside_band,
        });
    }
    rows
}

/// A measured deflection record (time in s on the record's clock, deflection in mm as
/// recorded) laid over the computed history `computed` at `point` (index into the design's
/// evaluation points). The record is shifted in time so that its largest |deflection| meets
/// the computed one, and its sign flipped when its peak points the other way than the
/// computed (downward negative) one; `note` says what was done.
pub fn measured_history(
    design: &Design,
    computed: &Passage,
    train: &str,
    point: usize,
    file: &str,
    time_s: &[f64],
    deflection_mm: &[f64],
) -> Option<MeasuredHistoryPlot> {
    let w: Vec<f64> = computed
        .deflection
        .get(point)?
        .iter()
        .map(|w| -w * 1e3)
        .collect();
    let peak_at = |y: &[f64]| -> Option<usize> {
        (0..y.len())
            .filter(|&i| y[i].is_finite())
            .max_by(|&a, &b| y[a].abs().total_cmp(&y[b].abs()))
    };
    let kc = peak_at(&w)?;
    let km = peak_at(deflection_mm)?;
    let flip = (w[kc] < 0.0) != (deflection_mm[km] < 0.0);
    let shift = computed.times.get(kc)? - time_s.get(km)?;
    let mut note = format!(
        "measured record shifted by {} s so that its peak meets the computed peak",
        format_sig(shift, 3)
    );
    if flip {
        note.push_str("; its sign reversed to downward negative");
    }
    Some(MeasuredHistoryPlot {
        speed_kmh: ms_to_kmh(computed.speed),
        speed_text: format_sig(ms_to_kmh(computed.speed), 4),
        point_label: design
            .points
            .get(point)
            .map(|p| p.label.clone())
            .unwrap_or_default(),
        train: train.to_string(),
        time_s: computed.times.clone(),
        deflection_mm: w,
        measured_time_s: time_s.iter().map(|t| t + shift).collect(),
        measured_deflection_mm: deflection_mm
            .iter()
            .map(|y| if flip { -y } else { *y })
            .collect(),
        time_shift_s: shift,
        file: file.to_string(),
        note,
    })
}
