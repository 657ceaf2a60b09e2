//! The resonance diagram: natural frequencies against the passing frequencies j v / L of the
//! train's characteristic lengths, and the resonance speeds v = f_n L / j where they cross
//! (drawn in the figure and listed in the report's table).

use plotters::prelude::*;
use serde::Serialize;

use super::style::*;
use crate::report::error::ReportError;
use crate::report::view::{ResonancePlot, fmt_fixed};
use crate::units::{kmh_to_ms, ms_to_kmh};

/// A speed where a multiple of a passing frequency equals a natural frequency:
/// j v / L = f_n, so v = f_n L / j.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResonanceSpeed {
    /// Mode number, 1-based.
    pub mode: u32,
    /// Multiple j of the passing frequency, 1-based.
    pub harmonic: u32,
    /// Natural frequency in Hz.
    pub frequency_hz: f64,
    /// Characteristic length name.
    pub length_name: String,
    /// Characteristic length in m.
    pub length_m: f64,
    /// Resonance speed in km/h.
    pub speed_kmh: f64,
    /// Display text of the frequency, e.g. "6.77".
    pub frequency_text: String,
    /// Display text of the length, e.g. "24.768".
    pub length_text: String,
    /// Display text of the speed, e.g. "604".
    pub speed_text: String,
}

/// Resonance speeds v = f_n L / j (Frýba 1999: resonance of a regular series of forces at
/// spacing L; f_n in Hz, L in m, v returned in km/h) for every natural frequency, every
/// characteristic length and j = 1 ..= `r.harmonics`, kept when inside the sweep range,
/// ascending by speed.
pub fn resonance_speeds(r: &ResonancePlot) -> Vec<ResonanceSpeed> {
    let mut out = Vec::new();
    for (i, &f) in r.frequencies_hz.iter().enumerate() {
        for l in &r.lengths {
            for j in 1..=r.harmonics.max(1) {
                let v = ms_to_kmh(f * l.length_m / f64::from(j));
                if v.is_finite() && v >= r.speed_from_kmh && v <= r.speed_to_kmh {
                    out.push(ResonanceSpeed {
                        mode: i as u32 + 1,
                        harmonic: j,
                        frequency_hz: f,
                        length_name: l.name.clone(),
                        length_m: l.length_m,
                        speed_kmh: v,
                        frequency_text: fmt_fixed(f, 2),
                        length_text: fmt_length(l.length_m),
                        speed_text: fmt_fixed(v, 0),
                    });
                }
            }
        }
    }
    out.sort_by(|a, b| a.speed_kmh.total_cmp(&b.speed_kmh));
    out
}

pub(super) fn fmt_length(l: f64) -> String {
    // Lengths such as 24.768 m or 6.192 m are quoted to the millimetre.
    let s = fmt_fixed(l, 3);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// Natural frequencies (horizontal lines) against the passing frequency v / L of each
/// characteristic length (lines through the origin) and its multiples j v / L, with the
/// crossings v = f_n L / j marked. The legend sits below the plot area, in two columns when it
/// is long (ten trains' lengths), so it never covers a line; crossing labels are kept only
/// where they collide with no other label, and the "j =" labels only for a few lengths (the
/// table beside the figure lists every crossing).
pub(super) fn resonance_plot(r: &ResonancePlot) -> Result<String, ReportError> {
    let id = "resonance";
    let usable: Vec<(usize, &crate::report::view::CharacteristicLength)> = r
        .lengths
        .iter()
        .enumerate()
        .filter(|(_, l)| l.length_m.is_finite() && l.length_m > 0.0)
        .collect();
    let harmonics = r.harmonics.max(1);
    let n_entries = usable.len() + 2;
    let cols = if n_entries > 4 { 2 } else { 1 };
    let legend_h = legend_below_height(n_entries, cols);
    svg(id, (W, H + legend_h), |root| {
        let (plot_area, legend_area) = root.split_vertically(H);
        let (x0, x1) = bounds([r.speed_from_kmh, r.speed_to_kmh].iter());
        let x0 = x0.min(0.0);
        let v_max = kmh_to_ms(x1);
        let l_min = usable
            .iter()
            .map(|(_, l)| l.length_m)
            .fold(f64::INFINITY, f64::min);
        let f_pass_max = if l_min.is_finite() {
            v_max / l_min
        } else {
            0.0
        };
        let f_top = r
            .frequencies_hz
            .iter()
            .copied()
            .filter(|f| f.is_finite())
            .fold(0.0, f64::max);
        // Every natural frequency, and the passing frequency v / L up to the sweep end; the
        // steeper multiples j v / L leave through the top.
        let y1 = (f_pass_max.max(f_top) * 1.1).max(1.0);
        let axes = Axes::figure(id, "speed v (km/h)", "frequency (Hz)");
        let mut chart = new_chart(&plot_area, x0..x1, 0.0..y1, &axes)?;
        let mut entries: Vec<LegendEntry> = vec![];
        // "j =" at the line ends reads only while the lines are few.
        let label_j = harmonics > 1 && usable.len() <= 3;
        for (k, l) in &usable {
            for j in 1..=harmonics {
                // j v / L, clipped at the top of the axis so that its end can carry a label.
                let slope = f64::from(j) * kmh_to_ms(1.0) / l.length_m;
                let x_end = (y1 / slope).min(x1);
                let (st, dash) = style(*k, if j == 1 { 2 } else { 1 });
                draw_styled(
                    &mut chart,
                    vec![(0.0, 0.0), (x_end, slope * x_end)],
                    st,
                    dash,
                    "",
                )?;
                if j == 1 {
                    entries.push(LegendEntry {
                        label: format!("{}, L = {} m", l.name, fmt_length(l.length_m)),
                        style: st,
                        dash,
                        ring: false,
                    });
                }
                if label_j {
                    chart
                        .draw_series(std::iter::once(Text::new(
                            svg_text(&format!("j={j}")),
                            (x_end - 0.004 * (x1 - x0), slope * x_end - 0.012 * y1),
                            font(13).color(&PALETTE[k % PALETTE.len()]).pos(
                                plotters::style::text_anchor::Pos::new(
                                    plotters::style::text_anchor::HPos::Right,
                                    plotters::style::text_anchor::VPos::Top,
                                ),
                            ),
                        )))
                        .map_err(plot_err(id))?;
                }
            }
        }
        for (n, &f) in r.frequencies_hz.iter().enumerate() {
            if !(f.is_finite() && f <= y1) {
                continue;
            }
            draw_ref_line(&mut chart, [(x0, f), (x1, f)], GREY, (16, 4), 1, "")?;
            chart
                .draw_series(std::iter::once(Text::new(
                    svg_text(&format!("f{} = {} Hz", n + 1, fmt_fixed(f, 2))),
                    (x1 - 0.01 * (x1 - x0), f),
                    font(14).pos(plotters::style::text_anchor::Pos::new(
                        plotters::style::text_anchor::HPos::Right,
                        plotters::style::text_anchor::VPos::Bottom,
                    )),
                )))
                .map_err(plot_err(id))?;
        }
        entries.push(LegendEntry {
            label: "natural frequencies f_n".into(),
            style: GREY.stroke_width(1),
            dash: (16, 4),
            ring: false,
        });
        let crossings = resonance_speeds(r);
        if !crossings.is_empty() {
            chart
                .draw_series(
                    crossings.iter().map(|c| {
                        Circle::new((c.speed_kmh, c.frequency_hz), 6, BLACK.stroke_width(2))
                    }),
                )
                .map_err(plot_err(id))?;
            entries.push(LegendEntry {
                label: "resonance v = f_n L / j (labels where they fit; the table lists all)"
                    .into(),
                style: BLACK.stroke_width(2),
                dash: (0, 0),
                ring: true,
            });
            // Label boxes in px (estimated widths): a crossing is labelled only where its box
            // overlaps no earlier label, no frequency label at the right edge, and stays
            // inside the plot.
            let (pw, ph) = (f64::from(W) - 74.0 - 36.0, f64::from(H) - 52.0 - 24.0);
            let to_px = |v: f64, f: f64| ((v - x0) / (x1 - x0) * pw, (1.0 - f / y1) * ph);
            let mut boxes: Vec<[f64; 4]> = r
                .frequencies_hz
                .iter()
                .filter(|f| f.is_finite() && **f <= y1)
                .map(|&f| {
                    let (x, y) = to_px(x1, f);
                    [x - 130.0, y - 18.0, x, y]
                })
                .collect();
            let mut labelled: Vec<&ResonanceSpeed> = vec![];
            for c in &crossings {
                let (x, y) = to_px(c.speed_kmh, c.frequency_hz);
                let text = format!("{} km/h", c.speed_text);
                let w = 7.6 * text.chars().count() as f64;
                let b = [x + 6.0, y - 22.0, x + 6.0 + w, y - 4.0];
                let inside = b[2] < pw && b[1] > 0.0;
                let free = boxes
                    .iter()
                    .all(|o| b[2] < o[0] || b[0] > o[2] || b[3] < o[1] || b[1] > o[3]);
                if inside && free {
                    boxes.push(b);
                    labelled.push(c);
                }
            }
            chart
                .draw_series(labelled.iter().map(|c| {
                    Text::new(
                        svg_text(&format!("{} km/h", c.speed_text)),
                        (c.speed_kmh + 0.012 * (x1 - x0), c.frequency_hz + 0.012 * y1),
                        font(14).pos(plotters::style::text_anchor::Pos::new(
                            plotters::style::text_anchor::HPos::Left,
                            plotters::style::text_anchor::VPos::Bottom,
                        )),
                    )
                }))
                .map_err(plot_err(id))?;
        }
        legend_below(&legend_area, &entries, cols)
    })
}
