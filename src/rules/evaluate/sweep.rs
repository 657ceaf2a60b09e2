//! Checks on the peaks of the speed sweep against a limit of the rule
//! (`max_dynamic_deflection_ratio`, `max_daf`, `max_acceleration`): the worst over trains,
//! evaluation points and speeds of the check's range ([`CheckRange`]); the acceleration also over
//! every position of the deck envelope ([`peak_acceleration`]). The working names the speeds
//! read, the governing train, point (or deck position) and speed, and the values behind the
//! result.

use super::{
    CheckRange, Governing, Measure, OVER_POINTS, WorkingLine, governing_at, q, q_limit,
    speeds_in_range, sweep_lines, worst,
};
use crate::analysis::Analysis;
use crate::dynamics::Quantity;
use crate::model::Design;
use crate::units::{self, format_sig, ms_to_kmh};

/// Peak dynamic deflection <= L_span / limit at every point (the worst utilization governs).
pub(super) fn max_dynamic_deflection_ratio(
    design: &Design,
    a: &Analysis,
    limit: f64,
    range: &CheckRange,
) -> Measure {
    let idx = speeds_in_range(&a.speeds, range);
    let spans = &design.bridge.beam.spans;
    // Utilization per point: w / (L_span / limit); keep the worst.
    let (u, i, j, t) = worst(a, &idx, design.points.len(), |p, j| {
        p.max_deflection / (spans[design.points[j].span].length / limit)
    });
    let span_l = spans[design.points[j].span].length;
    let w = a.trains[t].sweep.speeds[i].points[j].max_deflection;
    let mut working = sweep_lines(design, a, range, &idx, (i, j, t), OVER_POINTS);
    working.push(WorkingLine::new(
        "peak dynamic deflection",
        "max |w(x, t)| over the passage",
        String::new(),
        q(w * 1e3, "mm"),
    ));
    working.push(WorkingLine::new(
        "limit",
        "L / N, L the span of the point",
        format!("{} / {}", q(span_l * 1e3, "mm"), format_sig(limit, 6)),
        q_limit(span_l / limit * 1e3, "mm", false),
    ));
    Measure {
        working,
        value: w * 1e3,
        limit: span_l / limit * 1e3,
        unit: "mm",
        max: true,
        governing: governing_at(design, a, i, j, t),
        informative: false,
        detail: format!(
            "peak dynamic deflection {} mm = L/{} against L/{} = {} mm (utilization {})",
            format_sig(w * 1e3, 4),
            format_sig(span_l / w, 4),
            format_sig(limit, 4),
            format_sig(span_l / limit * 1e3, 4),
            format_sig(u, 3)
        ),
    }
}

/// Peak DAF <= limit.
pub(super) fn max_daf(design: &Design, a: &Analysis, limit: f64, range: &CheckRange) -> Measure {
    let v = design.design_speed;
    let speed_factor = range.factor;
    let kmh = |x: f64| format_sig(ms_to_kmh(x), 4);
    let idx = speeds_in_range(&a.speeds, range);
    let (daf, i, j, t) = worst(a, &idx, design.points.len(), |p, _| p.daf);
    let mut working = sweep_lines(design, a, range, &idx, (i, j, t), OVER_POINTS);
    working.extend(super::daf_lines(a, i, j, t, daf));
    working.push(WorkingLine::new(
        "limit",
        "DAF_max, from the rule",
        String::new(),
        q_limit(limit, "-", false),
    ));
    Measure {
        working,
        value: daf,
        limit,
        unit: "-",
        max: true,
        governing: governing_at(design, a, i, j, t),
        informative: false,
        detail: format!(
            "largest DAF = peak dynamic / peak static deflection = {} at {} km/h (speeds up to {} km/h) against {}",
            format_sig(daf, 4),
            kmh(a.speeds[i]),
            kmh(speed_factor * v),
            format_sig(limit, 3)
        ),
    }
}

/// The largest |acceleration| over the speeds of index `idx` and every train: over every
/// position of the deck envelope (when the analysis has one) and over the named evaluation
/// points, with where it occurs and the working lines that show both.
pub(super) struct PeakAcceleration {
    /// m/s².
    pub value: f64,
    /// Index into [`Analysis::speeds`] of the governing speed.
    pub speed_index: usize,
    pub governing: Governing,
    /// "speeds checked", "governing case", the deck's and the points' values, then the
    /// larger of the two.
    pub working: Vec<WorkingLine>,
}

/// [`PeakAcceleration`] of `a` over the speeds `idx` (those of the check's `range`). The deck wins only where it exceeds the named points' value beyond round-off, so
/// that a peak at a named point (which is also a deck position) keeps naming it.
pub(super) fn peak_acceleration(
    design: &Design,
    a: &Analysis,
    range: &CheckRange,
    idx: &[usize],
) -> PeakAcceleration {
    let (named, i, j, t) = worst(a, idx, design.points.len(), |p, _| p.max_acceleration);
    let deck = a
        .deck
        .as_ref()
        .and_then(|d| d.peak_over(Quantity::Acceleration, idx));
    // The range line names what is read over: the deck's positions beside the named points.
    let over = match deck {
        Some(_) => "every train, evaluation point and deck position",
        None => OVER_POINTS,
    };
    let mut working = sweep_lines(design, a, range, idx, (i, j, t), over);
    let Some(d) = deck else {
        return PeakAcceleration {
            value: named,
            speed_index: i,
            governing: governing_at(design, a, i, j, t),
            working,
        };
    };
    let kmh = |v: f64| q(ms_to_kmh(v), "km/h");
    let beam = &design.bridge.beam;
    let span = beam.span_index(d.x) + 1;
    let deck_value = d.value.abs();
    let deck_governs = deck_value > named * (1.0 + 1e-9);
    let several = a.trains.len() > 1;
    let train_of = |t: usize| {
        if several {
            format!(", {}", a.trains[t].name)
        } else {
            String::new()
        }
    };
    let p = &design.points[j];
    if deck_governs {
        working[1] = WorkingLine::new(
            "governing case",
            "the worst over those speeds, trains, points and deck positions",
            format!(
                "deck at x = {}, span {span}{}",
                q(d.x, "m"),
                train_of(d.train)
            ),
            kmh(d.speed),
        );
    }
    working.push(WorkingLine::new(
        "peak acceleration along the deck",
        &format!(
            "max |a(x, t)| over the passage at every span/{} of every span",
            crate::analysis::deck::DIVISIONS_PER_SPAN
        ),
        format!(
            "x = {}, span {span}, {}{}",
            q(d.x, "m"),
            kmh(d.speed),
            train_of(d.train)
        ),
        q(deck_value, "m/s^2"),
    ));
    working.push(WorkingLine::new(
        "peak acceleration at the evaluation points",
        "max |a(x, t)| over the passage at the named points",
        format!(
            "{} (x = {}), {}{}",
            p.label,
            q(p.x, "m"),
            kmh(a.speeds[i]),
            train_of(t)
        ),
        q(named, "m/s^2"),
    ));
    if deck_governs {
        let governing = Governing {
            span: Some(span),
            point: Some("deck".to_string()),
            x_m: Some(d.x),
            speed_kmh: Some(ms_to_kmh(d.speed)),
            train: (several || design.trains.len() > 1).then(|| a.trains[d.train].name.clone()),
            head_m: Some(d.head),
            ..Governing::default()
        };
        PeakAcceleration {
            value: deck_value,
            speed_index: d.speed_index,
            governing,
            working,
        }
    } else {
        PeakAcceleration {
            value: named,
            speed_index: i,
            governing: governing_at(design, a, i, j, t),
            working,
        }
    }
}

/// Peak deck acceleration <= limit, m/s²: the largest over every deck position and named
/// point ([`peak_acceleration`]).
pub(super) fn max_acceleration(
    design: &Design,
    a: &Analysis,
    limit: f64,
    range: &CheckRange,
) -> Measure {
    let kmh = |x: f64| format_sig(ms_to_kmh(x), 4);
    let idx = speeds_in_range(&a.speeds, range);
    let peak = peak_acceleration(design, a, range, &idx);
    let (acc, i) = (peak.value, peak.speed_index);
    let mut working = peak.working;
    working.push(WorkingLine::new(
        "peak deck acceleration",
        "max |a(x, t)| over the passage, the deck and the points; in g: a / g",
        format!("{} / {}", q(acc, "m/s^2"), q(units::G, "m/s^2")),
        format!("{} ({} g)", q(acc, "m/s^2"), format_sig(acc / units::G, 3)),
    ));
    working.push(WorkingLine::new(
        "limit",
        "a_max, from the rule",
        String::new(),
        q_limit(limit, "m/s^2", false),
    ));
    Measure {
        working,
        value: acc,
        limit,
        unit: "m/s^2",
        max: true,
        governing: peak.governing,
        informative: false,
        detail: format!(
            "peak deck acceleration {} m/s^2 ({} g) at {} km/h against {} m/s^2",
            format_sig(acc, 4),
            format_sig(acc / units::G, 3),
            kmh(a.speeds[i]),
            format_sig(limit, 3)
        ),
    }
}
