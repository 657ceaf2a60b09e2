//! Checks on the passage over the row of girders (`max_end_rotation`, `max_joint_kink`): the
//! worst peak over trains, girder supports or joints and the speeds of the check's range
//! ([`CheckRange`]), against a limit of the rule in rad (shown in mrad), with the static value and the
//! DAF beside it. Reads [`Analysis::rows`]; nothing else.

use super::{CheckRange, Governing, Measure, WorkingLine, q, q_limit, range_line, speeds_in_range};
use crate::analysis::Analysis;
use crate::dynamics::{Extremes, Quantity, StaticExtremes, output::daf};
use crate::model::Design;
use crate::units::{format_sig, ms_to_kmh};

/// The worst case found: peak |value| (rad), its signed extremes, static reference, speed
/// (m/s), train index and where it is.
struct Worst {
    value: f64,
    extremes: Extremes,
    statics: StaticExtremes,
    speed: f64,
    train: usize,
    place: Governing,
}

fn mrad(x: f64) -> String {
    format_sig(x * 1e3, 4)
}

/// The name of support `x` (girder coordinates) of a girder `length` m long.
fn support_name(x: f64, length: f64) -> String {
    if x == 0.0 {
        "left end".into()
    } else if (x - length).abs() <= 1e-9 * length {
        "right end".into()
    } else {
        format!("support at {} m", format_sig(x, 5))
    }
}

/// Keeps the first of equal peaks (to round-off: symmetric cases).
fn better(best: &Option<Worst>, v: f64) -> bool {
    match best {
        None => v.is_finite(),
        Some(b) => v > b.value + 1e-12 * b.value.abs(),
    }
}

fn finish(
    w: Option<Worst>,
    a: &Analysis,
    design: &Design,
    limit: f64,
    what: &str,
    range: &CheckRange,
) -> Measure {
    let count = a
        .rows
        .first()
        .map_or(0, |r| speeds_in_range(&r.speeds, range).len());
    let Some(w) = w else {
        return Measure {
            value: f64::NAN,
            limit: limit * 1e3,
            unit: "mrad",
            max: true,
            governing: Governing::default(),
            informative: false,
            detail: format!("no {what} was computed (no speed in range)"),
            working: vec![],
        };
    };
    let peak = w.extremes.peak();
    let st = w.statics.peak_abs();
    let amp = daf(&w.extremes, &w.statics);
    let mut place = w.place;
    place.speed_kmh = Some(ms_to_kmh(w.speed));
    place.head_m = Some(peak.head);
    place.train = (a.trains.len() > 1 || design.trains.len() > 1)
        .then(|| design.trains[w.train].load.name.clone());
    let train = &design.trains[w.train].load.name;
    let mut working = vec![
        range_line(design, range, count, "every train and place"),
        WorkingLine::new(
            &format!("peak dynamic {what}"),
            "max |θ| over trains, the check's speeds and places",
            format!(
                "{train} at {}, head at {}",
                q(ms_to_kmh(w.speed), "km/h"),
                q(peak.head, "m")
            ),
            q(w.value * 1e3, "mrad"),
        ),
        WorkingLine::new(
            &format!("static {what}"),
            "max |θ_stat| of the same train at a crawl (exact influence line)",
            String::new(),
            q(st * 1e3, "mrad"),
        ),
    ];
    if let Some(d) = amp {
        working.push(WorkingLine::new(
            "DAF",
            "θ_dyn / θ_stat",
            format!("{} / {}", q(w.value * 1e3, "mrad"), q(st * 1e3, "mrad")),
            format_sig(d, 4),
        ));
    }
    working.push(WorkingLine::new(
        "limit",
        "θ_lim, from the rule",
        String::new(),
        q_limit(limit * 1e3, "mrad", false),
    ));
    Measure {
        working,
        value: w.value * 1e3,
        limit: limit * 1e3,
        unit: "mrad",
        max: true,
        detail: format!(
            "peak {what} {} mrad at {} km/h (head at {} m), static {} mrad{}, against {} mrad",
            mrad(w.value),
            format_sig(ms_to_kmh(w.speed), 4),
            format_sig(peak.head, 5),
            mrad(st),
            match amp {
                Some(d) => format!(", DAF {}", format_sig(d, 4)),
                None => String::new(),
            },
            mrad(limit)
        ),
        governing: place,
        informative: false,
    }
}

/// Peak |w'| at every support of every girder <= limit (rad).
pub(super) fn max_end_rotation(
    design: &Design,
    a: &Analysis,
    limit: f64,
    range: &CheckRange,
) -> Measure {
    let mut best: Option<Worst> = None;
    for (t, row) in a.rows.iter().enumerate() {
        let idx = speeds_in_range(&row.speeds, range);
        for (g, girder) in row.girders.iter().enumerate() {
            for (k, o) in girder.outputs.iter().enumerate() {
                if o.quantity != Quantity::Rotation {
                    continue;
                }
                for &i in &idx {
                    let e = girder.extremes[i][k];
                    let v = e.peak_abs();
                    if better(&best, v) {
                        best = Some(Worst {
                            value: v,
                            extremes: e,
                            statics: girder.statics[k],
                            speed: row.speeds[i],
                            train: t,
                            place: Governing {
                                girder: (row.girders.len() > 1).then_some(g + 1),
                                span: Some(design.bridge.row.girders[g].beam.span_index(o.x) + 1),
                                point: Some(support_name(o.x, girder.length)),
                                x_m: Some(girder.start + o.x),
                                ..Governing::default()
                            },
                        });
                    }
                }
            }
        }
    }
    finish(best, a, design, limit, "end rotation", range)
}

/// Peak |w'(next, start) - w'(girder, end)| at every joint <= limit (rad).
pub(super) fn max_joint_kink(
    design: &Design,
    a: &Analysis,
    limit: f64,
    range: &CheckRange,
) -> Measure {
    let mut best: Option<Worst> = None;
    for (t, row) in a.rows.iter().enumerate() {
        let idx = speeds_in_range(&row.speeds, range);
        for (j, joint) in row.joints.iter().enumerate() {
            for &i in &idx {
                let e = joint.extremes[i];
                let v = e.peak_abs();
                if better(&best, v) {
                    best = Some(Worst {
                        value: v,
                        extremes: e,
                        statics: joint.statics,
                        speed: row.speeds[i],
                        train: t,
                        place: Governing {
                            joint: Some(j + 1),
                            point: Some(format!("girder {} | girder {}", j + 1, j + 2)),
                            x_m: Some(joint.x),
                            ..Governing::default()
                        },
                    });
                }
            }
        }
    }
    finish(best, a, design, limit, "joint kink", range)
}
