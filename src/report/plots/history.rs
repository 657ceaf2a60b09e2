//! The figures against time: the deflection and acceleration histories at the governing
//! speed (the deflection beside the static crawl curve of the same train, with the peaks and
//! the entry and exit of the train marked, so that the DAF reads off the figure), and a
//! measured deflection record over the computed one; long records are decimated keeping
//! their extremes. The crawl curve comes with the view (exact statics of the library); it is
//! not computed here.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::style::*;
use crate::report::error::ReportError;
use crate::report::view::{HistoryPeak, HistoryPlot, MeasuredHistoryPlot, fmt_fixed};

/// Keeps at most about `2 * bins` points of a long record: the first, then per bin the minimum
/// and maximum in time order, so that peaks survive.
pub(super) fn decimate(t: &[f64], y: &[f64], bins: usize) -> Vec<(f64, f64)> {
    let n = t.len().min(y.len());
    let pts = (0..n).filter(|&i| t[i].is_finite() && y[i].is_finite());
    if n <= 2 * bins {
        return pts.map(|i| (t[i], y[i])).collect();
    }
    let per = n.div_ceil(bins);
    let mut out = Vec::with_capacity(2 * bins + 2);
    let idx: Vec<usize> = pts.collect();
    for chunk in idx.chunks(per) {
        let (mut lo, mut hi) = (chunk[0], chunk[0]);
        for &i in chunk {
            if y[i] < y[lo] {
                lo = i;
            }
            if y[i] > y[hi] {
                hi = i;
            }
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push((t[a], y[a]));
        if b != a {
            out.push((t[b], y[b]));
        }
    }
    out
}

/// What a history panel marks beside its record: the static crawl curve, the peak, and the
/// times the head enters and the tail leaves the bridge.
struct PanelMarks<'a> {
    /// The quasi-static crawl at the same times (empty: not drawn).
    crawl: &'a [f64],
    peak: Option<&'a HistoryPeak>,
    static_peak: Option<&'a HistoryPeak>,
    entry_s: Option<f64>,
    exit_s: Option<f64>,
}

/// True for a peak below the time axis.
fn below_axis_side(p: &HistoryPeak) -> bool {
    p.value < 0.0
}

/// A labelled dot at a marked peak: "<what> <value> at <time>".
fn peak_marker(
    chart: &mut Chart<'_, '_>,
    p: &HistoryPeak,
    what: &str,
    color: RGBColor,
    right_half: bool,
) -> Result<(), ReportError> {
    let label = svg_text(&format!("{what} {} at {}", p.text, p.time_text));
    // Labels of peaks in the right half of the panel go to the left of the dot.
    let dx = if right_half {
        -12 - 7 * label.chars().count() as i32
    } else {
        12
    };
    // The record's own peak is labelled level with its dot; the static peak, which lies
    // nearer the axis, further towards it (above a downward peak, below an upward one).
    let dy = match (below_axis_side(p), what == "peak") {
        (_, true) => -7,
        (true, false) => -28,
        (false, false) => 12,
    };
    chart
        .draw_series(std::iter::once(
            EmptyElement::at((p.time_s, p.value))
                + Circle::new((0, 0), 6, color.stroke_width(2))
                + Text::new(label, (dx, dy), font(14)),
        ))
        .map_err(plot_err("history"))?;
    Ok(())
}

fn history_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    t: &[f64],
    y: &[f64],
    y_desc: &str,
    k: usize,
    label: &str,
    marks: &PanelMarks,
) -> Result<(), ReportError> {
    let (x0, x1) = bounds(t.iter());
    let crawl_y = marks.crawl.iter().take(t.len());
    let (mut y0, mut y1) = bounds(y.iter().chain(crawl_y).chain([&0.0]));
    let span = y1 - y0;
    // Room above the record for the legend and the entry and exit labels.
    y0 -= 0.12 * span;
    y1 += 0.34 * span;
    // The record fills the panel, so the title goes above it.
    let axes = Axes {
        y_labels: Some(7),
        caption: Some(label),
        x_label_area: 48,
        ..Axes::figure(
            "history",
            "time t (s), t = 0 when the head enters the bridge",
            y_desc,
        )
    };
    let mut chart = new_chart(area, x0..x1, y0..y1, &axes)?;
    // Dense oscillations read badly dashed: the dynamic record is solid, the crawl dashed.
    let st = PALETTE[k % PALETTE.len()].stroke_width(1);
    let dynamic = if marks.crawl.is_empty() {
        ""
    } else {
        "dynamic"
    };
    draw_styled(&mut chart, decimate(t, y, 900), st, (0, 0), dynamic)?;
    if !marks.crawl.is_empty() {
        draw_styled(
            &mut chart,
            decimate(t, marks.crawl, 900),
            BLACK.stroke_width(2),
            (8, 4),
            "static (the same train crawling)",
        )?;
    }
    let mid = 0.5 * (x0 + x1);
    for (at, what, left) in [
        (marks.entry_s, "head enters", false),
        (marks.exit_s, "tail leaves", true),
    ] {
        let Some(x) = at.filter(|x| (x0..=x1).contains(x)) else {
            continue;
        };
        draw_ref_line(&mut chart, [(x, y0), (x, y1)], GREY, (4, 4), 1, "")?;
        let text = svg_text(&format!("{what}, {} s", crate::units::format_sig(x, 4)));
        let dx = if left {
            -8 - 7 * text.chars().count() as i32
        } else {
            6
        };
        chart
            .draw_series(std::iter::once(
                EmptyElement::at((x, y1)) + Text::new(text, (dx, 6), font(14)),
            ))
            .map_err(plot_err("history"))?;
    }
    if let Some(p) = marks.peak {
        peak_marker(
            &mut chart,
            p,
            "peak",
            PALETTE[k % PALETTE.len()],
            p.time_s > mid,
        )?;
    }
    if let Some(p) = marks.static_peak {
        peak_marker(&mut chart, p, "static peak", BLACK, p.time_s > mid)?;
    }
    // No legend box: it would cover the entry and exit labels; the caption names the lines.
    Ok(())
}

/// Deflection (top, with the static crawl curve) and acceleration (bottom) against time at
/// the governing speed, peaks and the entry and exit of the train marked.
pub(super) fn history_plot(h: &HistoryPlot) -> Result<String, ReportError> {
    svg("history", (W, 2 * HISTORY_PANEL_H), |root| {
        let (top, bottom) = root.split_vertically(HISTORY_PANEL_H);
        let speed = fmt_fixed(h.speed_kmh, 0);
        history_panel(
            &top,
            &h.time_s,
            &h.deflection_mm,
            "deflection (mm)",
            0,
            &format!("deflection, {}, {speed} km/h", h.point_label),
            &PanelMarks {
                crawl: &h.static_deflection_mm,
                peak: h.deflection_peak.as_ref(),
                static_peak: h.static_peak.as_ref(),
                entry_s: h.entry_s,
                exit_s: h.exit_s,
            },
        )?;
        history_panel(
            &bottom,
            &h.time_s,
            &h.acceleration_m_s2,
            "acceleration (m/s²)",
            1,
            &format!("acceleration, {}, {speed} km/h", h.point_label),
            &PanelMarks {
                crawl: &[],
                peak: h.acceleration_peak.as_ref(),
                static_peak: None,
                entry_s: h.entry_s,
                exit_s: h.exit_s,
            },
        )
    })
}

/// A measured deflection history (dashed) over the computed one (solid) at one speed.
pub(super) fn measured_history_plot(h: &MeasuredHistoryPlot) -> Result<String, ReportError> {
    let id = "measured history";
    svg(id, (W, H), |root| {
        let (x0, x1) = bounds(h.time_s.iter());
        let inside: Vec<usize> = (0..h.measured_time_s.len().min(h.measured_deflection_mm.len()))
            .filter(|&i| (x0..=x1).contains(&h.measured_time_s[i]))
            .collect();
        let measured_y = inside.iter().map(|&i| &h.measured_deflection_mm[i]);
        let (mut y0, mut y1) = bounds(h.deflection_mm.iter().chain(measured_y).chain([&0.0]));
        let pad = 0.08 * (y1 - y0);
        y0 -= pad;
        y1 += 0.25 * (y1 - y0);
        let axes = Axes {
            y_labels: Some(7),
            ..Axes::figure(
                id,
                "time t (s), t = 0 when the train enters the bridge",
                "deflection (mm)",
            )
        };
        let mut chart = new_chart(root, x0..x1, y0..y1, &axes)?;
        let speed = fmt_fixed(h.speed_kmh, 0);
        draw_styled(
            &mut chart,
            decimate(&h.time_s, &h.deflection_mm, 900),
            PALETTE[0].stroke_width(2),
            (0, 0),
            &format!("computed, {}, {speed} km/h", h.point_label),
        )?;
        let t: Vec<f64> = inside.iter().map(|&i| h.measured_time_s[i]).collect();
        let y: Vec<f64> = inside
            .iter()
            .map(|&i| h.measured_deflection_mm[i])
            .collect();
        let (st, dash) = style(1, 2);
        draw_styled(
            &mut chart,
            decimate(&t, &y, 900),
            st,
            dash,
            &format!("measured ({})", h.file),
        )?;
        legend(&mut chart, SeriesLabelPosition::UpperRight)
    })
}
