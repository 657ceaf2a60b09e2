//! The figures against speed: a report's DAF, acceleration and deflection per evaluation
//! point (with limit, design speed, governing case, per-train curves, measured marks and an
//! eta axis on top), and the comparison's overlaid curves of several designs.

use plotters::prelude::*;

use super::style::*;
use crate::report::error::ReportError;
use crate::report::view::{DafPeak, GoverningMark, MeasuredMark, TrainCurves, fmt_fixed};
use crate::units::kmh_to_ms;

/// What the three speed figures of a report share.
pub(super) struct SpeedCommon<'a> {
    pub speeds: &'a [f64],
    pub design: f64,
    /// l (m) and f1 (Hz) of the analysis' eta = v / (l f1), for the top axis.
    pub eta_length_m: f64,
    pub eta_f1_hz: f64,
}

/// One speed figure: the quantity, its limit and governing case, trains and measurements.
pub(super) struct SpeedSpec<'a> {
    pub y_desc: &'a str,
    pub series: &'a [(&'a str, &'a [f64])],
    pub limit: Option<f64>,
    pub limit_label: &'a str,
    pub value_fmt: fn(f64) -> String,
    pub governing: Option<&'a GoverningMark>,
    /// Without a governing case (no check draws on the figure): the largest value of the sweep,
    /// ringed and labelled with its value, speed and train.
    pub largest: Option<&'a DafPeak>,
    /// DAF plots start at or below 1.
    pub floor_one: bool,
    /// Per-train curves at the governing point (several trains only).
    pub trains: Option<&'a TrainCurves>,
    /// Measured values, drawn as markers.
    pub measured: &'a [MeasuredMark],
}

/// A quantity against speed for every evaluation point, with its limit, the design speed, the
/// governing case marked, and eta = v / (l f1) (Ji et al. 2024) on the top axis.
pub(super) fn speed_plot(
    id: &'static str,
    c: &SpeedCommon,
    s: &SpeedSpec,
) -> Result<String, ReportError> {
    svg(id, (W, H), |root| {
        let (x0, x1) = bounds(c.speeds.iter().chain([&c.design]));
        let all = s.series.iter().flat_map(|(_, v)| v.iter());
        // On the DAF figure the axis is set by the computed curves and the limit: a measured
        // point far above them (a model that misses the structure) would squeeze the curves
        // and the limit into a strip, so it is drawn at the top edge with its value instead.
        let measured = s.measured.iter().map(|m| &m.value).filter(|_| !s.floor_one);
        let (y0, y1) = y_range(all.chain(s.limit.iter()).chain(measured), s.floor_one);
        let axes = Axes {
            top_label_area: Some(52),
            ..Axes::figure(id, "speed v (km/h)", s.y_desc)
        };
        let chart = frame(root, x0..x1, y0..y1, &axes)?;
        // The top axis maps speed to the analysis' eta through the one formula. Without a
        // usable l and f1 it stays, unlabelled, and says why.
        let eta = |kmh: f64| crate::dynamics::eta(kmh_to_ms(kmh), c.eta_length_m, c.eta_f1_hz);
        let (e0, e1) = (eta(x0), eta(x1));
        let eta_ok = e0.is_finite() && e1.is_finite() && e1 > e0;
        let (e0, e1) = if eta_ok { (e0, e1) } else { (0.0, 1.0) };
        let mut chart = chart.set_secondary_coord(e0..e1, y0..y1);
        draw_mesh(&mut chart, &axes)?;
        let top_desc = svg_text(if eta_ok {
            "frequency ratio η = v / (l f1)"
        } else {
            "frequency ratio η: not available (l or f1 unknown)"
        });
        chart
            .configure_secondary_axes()
            .x_desc(top_desc)
            .label_style(font(15))
            .axis_desc_style(font(16))
            .x_labels(if eta_ok { 10 } else { 0 })
            .y_labels(0)
            .x_label_formatter(&|v| trim_tick(*v))
            .draw()
            .map_err(plot_err(id))?;
        let curve = |ys: &[f64]| -> Vec<(f64, f64)> {
            c.speeds
                .iter()
                .zip(ys.iter())
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .map(|(x, y)| (*x, *y))
                .collect()
        };
        // Per-train curves first, thin and dashed (never solid, so that they stay apart from
        // the envelope in black and white), each in its own palette slot after the points'.
        if let Some(t) = s.trains {
            let at = s.series.get(t.point).map(|(l, _)| *l).unwrap_or_default();
            for (i, tc) in t.curves.iter().enumerate() {
                let slot = s.series.len() + i;
                let st = PALETTE[slot % PALETTE.len()].stroke_width(1);
                let dash = DASHES[1 + i % (DASHES.len() - 1)];
                draw_styled(
                    &mut chart,
                    curve(&tc.values),
                    st,
                    dash,
                    &format!("{} at {at}", tc.train),
                )?;
            }
        }
        for (k, (label, ys)) in s.series.iter().enumerate() {
            let label = match s.trains {
                Some(t) => format!("{label}: envelope of {} trains", t.train_count),
                None => label.to_string(),
            };
            draw_line(&mut chart, curve(ys), k, 2, &label)?;
        }
        if !s.measured.is_empty() {
            let top = y1 - 0.04 * (y1 - y0);
            let off_scale: Vec<(f64, f64)> = s
                .measured
                .iter()
                .filter(|m| m.speed_kmh.is_finite() && m.value.is_finite() && m.value > top)
                .map(|m| (m.speed_kmh, m.value))
                .collect();
            let pts: Vec<(f64, f64)> = s
                .measured
                .iter()
                .filter(|m| m.speed_kmh.is_finite() && m.value.is_finite())
                .map(|m| (m.speed_kmh, m.value.min(top)))
                .collect();
            for (x, v) in &off_scale {
                chart
                    .draw_series(std::iter::once(Text::new(
                        svg_text(&format!("measured {} (off scale)", (s.value_fmt)(*v))),
                        (*x, top),
                        font(13),
                    )))
                    .map_err(plot_err(id))?;
            }
            chart
                .draw_series(
                    pts.iter()
                        .map(|&p| TriangleMarker::new(p, 8, BLACK.filled())),
                )
                .map_err(plot_err(id))?
                .label(svg_text("measured"))
                .legend(|(x, y)| TriangleMarker::new((x + 14, y), 7, BLACK.filled()));
        }
        if let Some(lim) = s.limit {
            draw_ref_line(
                &mut chart,
                [(x0, lim), (x1, lim)],
                LIMIT_COLOR,
                (14, 5),
                2,
                &format!("{} {}", s.limit_label, (s.value_fmt)(lim)),
            )?;
        }
        draw_ref_line(
            &mut chart,
            [(c.design, y0), (c.design, y1)],
            GREY,
            (5, 4),
            1,
            &format!("design speed {} km/h", fmt_fixed(c.design, 0)),
        )?;
        // Governing case: ring on the governing point's curve at the swept speed nearest to
        // the governing speed (picked when the view was built).
        if let Some(g) = s.governing
            && let Some((_, ys)) = s.series.get(g.point)
            && let Some(&x) = c.speeds.get(g.speed_index)
            && let Some(&y) = ys.get(g.speed_index)
            && y.is_finite()
        {
            chart
                .draw_series(std::iter::once(Circle::new(
                    (x, y),
                    7,
                    BLACK.stroke_width(2),
                )))
                .map_err(plot_err(id))?
                .label(svg_text(&format!(
                    "governing: {} at {} km/h",
                    (s.value_fmt)(y),
                    fmt_fixed(x, 0)
                )))
                .legend(|(x, y)| Circle::new((x + 14, y), 6, BLACK.stroke_width(2)));
        }
        // No check governs here (a rule set without a limit on this quantity): the largest
        // value of the sweep is ringed instead, and labelled beside the ring.
        if s.governing.is_none()
            && s.limit.is_none()
            && let Some(p) = s.largest
            && let Some(&x) = c.speeds.get(p.speed_index)
            && p.value.is_finite()
        {
            let label = format!(
                "largest: {} at {} km/h, {}",
                p.text,
                fmt_fixed(x, 0),
                p.train
            );
            let right_half = x > 0.5 * (x0 + x1);
            let text = svg_text(&label);
            let dx = if right_half {
                -14 - 7 * text.chars().count() as i32
            } else {
                14
            };
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((x, p.value))
                        + Circle::new((0, 0), 7, BLACK.stroke_width(2))
                        + Text::new(text, (dx, -20), font(14)),
                ))
                .map_err(plot_err(id))?
                .label(svg_text(&format!("{label} (no DAF limit in the rule set)")))
                .legend(|(x, y)| Circle::new((x + 14, y), 6, BLACK.stroke_width(2)));
        }
        legend(&mut chart, SeriesLabelPosition::UpperLeft)
    })
}

/// One curve with its own speeds.
pub(crate) struct Overlay<'a> {
    pub label: String,
    pub x: &'a [f64],
    pub y: &'a [f64],
}

/// Curves against speed (km/h), each in its own palette slot and dash pattern, with an
/// optional limit line and design-speed marker.
pub(crate) fn overlay_plot(
    id: &'static str,
    y_desc: &str,
    series: &[Overlay],
    limit: Option<(f64, String)>,
    design_kmh: Option<f64>,
    floor_one: bool,
) -> Result<String, ReportError> {
    svg(id, (W, H), |root| {
        let xs = series.iter().flat_map(|s| s.x.iter());
        let (x0, x1) = bounds(xs.chain(design_kmh.iter()));
        let ys = series.iter().flat_map(|s| s.y.iter());
        let (y0, y1) = y_range(ys.chain(limit.as_ref().map(|l| &l.0)), floor_one);
        let axes = Axes::figure(id, "speed v (km/h)", y_desc);
        let mut chart = new_chart(root, x0..x1, y0..y1, &axes)?;
        for (k, s) in series.iter().enumerate() {
            let pts: Vec<(f64, f64)> =
                s.x.iter()
                    .zip(s.y.iter())
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .map(|(x, y)| (*x, *y))
                    .collect();
            draw_line(&mut chart, pts, k, 2, &s.label)?;
        }
        if let Some((lim, label)) = &limit {
            draw_ref_line(
                &mut chart,
                [(x0, *lim), (x1, *lim)],
                LIMIT_COLOR,
                (14, 5),
                2,
                label,
            )?;
        }
        if let Some(d) = design_kmh {
            draw_ref_line(
                &mut chart,
                [(d, y0), (d, y1)],
                GREY,
                (5, 4),
                1,
                &format!("design speed {} km/h", fmt_fixed(d, 0)),
            )?;
        }
        legend(&mut chart, SeriesLabelPosition::UpperLeft)
    })
}

/// The y range of a speed figure over `values`: a DAF figure (`floor_one`) starts at or below
/// 1 with a little room below and more above (for the legend); the others start at 0.
pub(super) fn y_range<'a>(
    values: impl IntoIterator<Item = &'a f64>,
    floor_one: bool,
) -> (f64, f64) {
    let (mut y0, mut y1) = bounds(values);
    if floor_one {
        y0 = y0.min(1.0);
        let span = y1 - y0;
        y0 -= 0.03 * span;
        y1 += 0.12 * span;
    } else {
        y0 = y0.min(0.0);
        y1 *= 1.12;
    }
    (y0, y1)
}
