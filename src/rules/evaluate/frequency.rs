//! Checks on the first natural frequency at the design speed (`min_first_frequency`,
//! `max_frequency_ratio`, `critical_speed_margin`): closed forms of f1, the design speed and
//! the span length l of the analysis; no sweep is read. Each builds its working from the same
//! numbers it compares.

use super::{Measure, WorkingLine, at_design_speed, q, q_limit};
use crate::analysis::Analysis;
use crate::model::Design;
use crate::units::{format_sig, ms_to_kmh};

/// The quantity of the working line that states f1 (a measured f1 replaces that line, see
/// `measured::measured_frequency_findings`).
pub const F1_QUANTITY: &str = "first natural frequency";

/// The inputs every frequency check starts from: the design speed, l and f1.
fn inputs(design: &Design, a: &Analysis) -> Vec<WorkingLine> {
    let d = &a.derived;
    let v = design.design_speed;
    vec![
        WorkingLine::new(
            "design speed",
            "v, from the design file",
            format!("{} / 3.6", q(ms_to_kmh(v), "km/h")),
            q(v, "m/s"),
        ),
        WorkingLine::new(
            "span length",
            &format!("l: {}", d.span_length_rule),
            String::new(),
            q(d.span_length_m, "m"),
        ),
        WorkingLine::new(
            F1_QUANTITY,
            "f1, mode 1 of the analysis",
            String::new(),
            q(d.f1_hz, "Hz"),
        ),
    ]
}

/// f1 >= factor × v / l at the design speed.
pub(super) fn min_first_frequency(design: &Design, a: &Analysis, factor: f64) -> Measure {
    let d = &a.derived;
    let l = d.span_length_m;
    let v = design.design_speed;
    let need = factor * v / l;
    Measure {
        value: d.f1_hz,
        limit: need,
        unit: "Hz",
        max: false,
        governing: at_design_speed(v, l),
        informative: false,
        working: {
            let mut w = inputs(design, a);
            w.push(WorkingLine::new(
                "required f1",
                "f_req = k v / l",
                format!(
                    "{} × {} / {}",
                    format_sig(factor, 4),
                    q(v, "m/s"),
                    q(l, "m")
                ),
                q_limit(need, "Hz", true),
            ));
            w
        },
        detail: format!(
            "f1 = {} Hz against {} v/l = {} × {} m/s / {} m = {} Hz",
            format_sig(d.f1_hz, 4),
            format_sig(factor, 3),
            format_sig(factor, 3),
            format_sig(v, 5),
            format_sig(l, 5),
            format_sig(need, 4)
        ),
    }
}

/// eta = v / (l f1) <= limit at the design speed.
pub(super) fn max_frequency_ratio(design: &Design, a: &Analysis, limit: f64) -> Measure {
    let d = &a.derived;
    let l = d.span_length_m;
    let v = design.design_speed;
    Measure {
        value: d.eta_design,
        limit,
        unit: "-",
        max: true,
        governing: at_design_speed(v, l),
        informative: false,
        working: {
            let mut w = inputs(design, a);
            w.push(WorkingLine::new(
                "frequency ratio",
                "η = v / (l f1)",
                format!("{} / ({} × {})", q(v, "m/s"), q(l, "m"), q(d.f1_hz, "Hz")),
                q(d.eta_design, "-"),
            ));
            w.push(WorkingLine::new(
                "limit",
                "η_max, from the rule",
                String::new(),
                q_limit(limit, "-", false),
            ));
            w
        },
        detail: format!(
            "eta = v/(l f1) = {} m/s / ({} m × {} Hz) = {} against {}",
            format_sig(v, 5),
            format_sig(l, 5),
            format_sig(d.f1_hz, 4),
            format_sig(d.eta_design, 3),
            format_sig(limit, 3)
        ),
    }
}

/// V_cr = 2 l f1 >= factor × the design speed, in km/h.
pub(super) fn critical_speed_margin(design: &Design, a: &Analysis, factor: f64) -> Measure {
    let d = &a.derived;
    let l = d.span_length_m;
    let v = design.design_speed;
    let kmh = |x: f64| format_sig(ms_to_kmh(x), 4);
    let need = factor * v;
    Measure {
        value: ms_to_kmh(d.critical_speed_ms),
        limit: ms_to_kmh(need),
        unit: "km/h",
        max: false,
        governing: at_design_speed(v, l),
        informative: false,
        working: {
            let mut w = inputs(design, a);
            w.push(WorkingLine::new(
                "critical speed",
                "V_cr = 2 l f1",
                format!(
                    "2 × {} × {} = {}",
                    q(l, "m"),
                    q(d.f1_hz, "Hz"),
                    q(d.critical_speed_ms, "m/s")
                ),
                q(ms_to_kmh(d.critical_speed_ms), "km/h"),
            ));
            w.push(WorkingLine::new(
                "required V_cr",
                "k v",
                format!("{} × {}", format_sig(factor, 4), q(ms_to_kmh(v), "km/h")),
                q_limit(ms_to_kmh(need), "km/h", true),
            ));
            w
        },
        detail: format!(
            "V_cr = 2 l f1 = {} km/h against {} × {} km/h = {} km/h",
            kmh(d.critical_speed_ms),
            format_sig(factor, 3),
            kmh(v),
            kmh(need)
        ),
    }
}
