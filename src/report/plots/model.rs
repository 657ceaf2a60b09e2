//! The model figures: a sketch of the beam as analysed (spans with their lengths, supports,
//! evaluation points, section properties per span, girders and joints of a row) and the axle
//! diagram of each train (forces and patches against the distance behind the head), one small
//! chart per train on common axes. Drawn from the view's `model` and `axles`; nothing is
//! computed here beyond label placement.

use plotters::prelude::*;

use super::style::*;
use crate::report::error::ReportError;
use crate::report::view::{AxleDiagram, ModelSketch};

/// Height of the model sketch, SVG px.
const SKETCH_H: u32 = 330;
/// Height of one axle-diagram panel, SVG px.
const AXLE_PANEL_H: u32 = 170;

/// Rough width of `text` at font size 14 in SVG px (plotters without font features cannot
/// measure; this errs on the wide side).
fn text_px(text: &str) -> f64 {
    7.6 * text.chars().count() as f64
}

/// The beam on its supports: each span's length under a dimension line and its EI and mass
/// below (once for all when every span shares them, and "derived from f1" where EI was),
/// pinned supports (triangle on a base) at each girder's left end and rollers (triangle on
/// circles) elsewhere, evaluation points marked and labelled above the beam (staggered where
/// they crowd), joints of a row as dashed lines.
pub(super) fn model_plot(m: &ModelSketch) -> Result<String, ReportError> {
    let id = "model";
    svg(id, (W, SKETCH_H), |root| {
        let ends = m
            .spans
            .iter()
            .flat_map(|s| [s.start_m, s.start_m + s.length_m]);
        let ends: Vec<f64> = ends.chain(m.supports_m.iter().copied()).collect();
        let (x0, x1) = bounds(ends.iter());
        let pad = 0.04 * (x1 - x0);
        let axes = Axes {
            y_labels: Some(0),
            x_label_area: 48,
            ..Axes::figure(id, "position along the bridge x (m)", "")
        };
        let (lo, hi) = (x0 - pad, x1 + pad);
        let mut chart = new_chart(root, lo..hi, -1.25..1.0, &axes)?;
        // px per m, from the plot area (the chart's width less the label areas).
        let plot_w = f64::from(W) - 74.0 - 36.0;
        let px_per_m = plot_w / (hi - lo);
        // The beam: one bar per girder (a single girder: one bar over all spans).
        let bars: Vec<(f64, f64)> = if m.girders.is_empty() {
            vec![(x0, x1)]
        } else {
            m.girders
                .iter()
                .map(|g| (g.start_m, g.start_m + g.length_m))
                .collect()
        };
        for (a, b) in &bars {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(*a, 0.0), (*b, 0.1)],
                    PALETTE[0].mix(0.3).filled(),
                )))
                .map_err(plot_err(id))?;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(*a, 0.0), (*b, 0.1)],
                    PALETTE[0].stroke_width(2),
                )))
                .map_err(plot_err(id))?;
        }
        // Supports: pinned at each girder's left end, rollers elsewhere.
        let pinned: Vec<f64> = bars.iter().map(|(a, _)| *a).collect();
        for &x in &m.supports_m {
            let is_pin = pinned
                .iter()
                .any(|p| (p - x).abs() < 1e-9 * (x1 - x0).max(1.0));
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((x, 0.0))
                        + Polygon::new(vec![(0, 0), (-9, 16), (9, 16)], BLACK.filled()),
                ))
                .map_err(plot_err(id))?;
            if is_pin {
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at((x, 0.0))
                            + PathElement::new(vec![(-13, 18), (13, 18)], BLACK.stroke_width(2)),
                    ))
                    .map_err(plot_err(id))?;
            } else {
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at((x, 0.0))
                            + Circle::new((-5, 20), 3, BLACK.stroke_width(1))
                            + Circle::new((5, 20), 3, BLACK.stroke_width(1))
                            + PathElement::new(vec![(-13, 24), (13, 24)], BLACK.stroke_width(1)),
                    ))
                    .map_err(plot_err(id))?;
            }
        }
        // Span lengths under dimension lines; section properties below them.
        let same = m.spans.windows(2).all(|w| {
            w[0].ei_text == w[1].ei_text
                && w[0].mass_text == w[1].mass_text
                && w[0].ei_derived == w[1].ei_derived
        });
        let derived = |d: bool| if d { " (derived from f1)" } else { "" };
        for s in &m.spans {
            let (a, b) = (s.start_m, s.start_m + s.length_m);
            let mid = 0.5 * (a + b);
            let y = -0.42;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(a, y), (b, y)],
                    GREY.stroke_width(1),
                )))
                .map_err(plot_err(id))?;
            for x in [a, b] {
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at((x, y))
                            + PathElement::new(vec![(0, -6), (0, 6)], GREY.stroke_width(1)),
                    ))
                    .map_err(plot_err(id))?;
            }
            let width_px = s.length_m * px_per_m;
            let fits = |t: &str| text_px(t) < width_px - 6.0;
            let centred = |t: &str, y: f64, size: u32| {
                let dx = -(text_px(t) * f64::from(size) / 14.0 / 2.0) as i32;
                EmptyElement::at((mid, y)) + Text::new(svg_text(t), (dx, 0), font(size))
            };
            let name = format!("{}: {}", s.label, s.length_text);
            let name = if fits(&name) {
                name
            } else {
                s.length_text.clone()
            };
            chart
                .draw_series(std::iter::once(centred(&name, -0.5, 14)))
                .map_err(plot_err(id))?;
            if !same {
                let ei = format!("EI = {}{}", s.ei_text, derived(s.ei_derived));
                let mass = format!("m = {}", s.mass_text);
                if fits(&ei) {
                    chart
                        .draw_series(std::iter::once(centred(&ei, -0.72, 14)))
                        .map_err(plot_err(id))?;
                    chart
                        .draw_series(std::iter::once(centred(&mass, -0.9, 14)))
                        .map_err(plot_err(id))?;
                }
            }
        }
        let props = if same {
            m.spans.first().map(|s| {
                format!(
                    "every span: EI = {}{}, m = {}",
                    s.ei_text,
                    derived(s.ei_derived),
                    s.mass_text
                )
            })
        } else {
            let all_fit = m.spans.iter().all(|s| {
                text_px(&format!("EI = {}{}", s.ei_text, derived(s.ei_derived)))
                    < s.length_m * px_per_m - 6.0
            });
            (!all_fit).then(|| "EI and m of each span: see the table below".to_string())
        };
        if let Some(p) = props {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((lo, -1.1)) + Text::new(svg_text(&p), (8, 0), font(14)),
                ))
                .map_err(plot_err(id))?;
        }
        // Joints of a row.
        for (k, &x) in m.joints_m.iter().enumerate() {
            draw_ref_line(
                &mut chart,
                [(x, -0.3), (x, 0.95)],
                LIMIT_COLOR,
                (4, 3),
                1,
                "",
            )?;
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((x, 0.95))
                        + Text::new(svg_text(&format!("J{}", k + 1)), (4, 0), font(13)),
                ))
                .map_err(plot_err(id))?;
        }
        // Evaluation points: a marker on the beam, the label above, staggered in up to three
        // rows where labels would overlap.
        let mut rows_end: [f64; 3] = [f64::NEG_INFINITY; 3];
        for p in &m.points {
            let w = text_px(&p.label);
            let left_px = (p.x_m - lo) * px_per_m - w / 2.0;
            let row = (0..3).find(|&r| left_px > rows_end[r] + 8.0).unwrap_or(0);
            rows_end[row] = left_px + w;
            let y = 0.3 + 0.2 * row as f64;
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((p.x_m, 0.1))
                        + TriangleMarker::new((0, -8), 6, PALETTE[1].filled()),
                ))
                .map_err(plot_err(id))?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(p.x_m, 0.16), (p.x_m, y - 0.04)],
                    PALETTE[1].stroke_width(1),
                )))
                .map_err(plot_err(id))?;
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((p.x_m, y))
                        + Text::new(svg_text(&p.label), (-(w / 2.0) as i32, -16), font(14)),
                ))
                .map_err(plot_err(id))?;
        }
        Ok(())
    })
}

/// One small chart per train: each concentrated force a stem from 0 to its magnitude (kN),
/// each uniform patch a shaded band of its intensity (kN/m), against the distance behind the
/// head (m); common axes, so that trains compare at a glance. Two columns from four trains.
pub(super) fn axle_plot(trains: &[AxleDiagram]) -> Result<String, ReportError> {
    let id = "axles";
    let n = trains.len().max(1);
    let cols = if n >= 4 { 2 } else { 1 };
    let rows = n.div_ceil(cols);
    let h = AXLE_PANEL_H * rows as u32;
    let any_force = trains.iter().any(|t| !t.forces.is_empty());
    let y_desc = if any_force {
        "force (kN)"
    } else {
        "load (kN/m)"
    };
    svg(id, (W, h), |root| {
        let panels = root.split_evenly((rows, cols));
        let len = trains.iter().map(|t| t.length_m).fold(0.0_f64, f64::max);
        let top = trains
            .iter()
            .flat_map(|t| {
                t.forces
                    .iter()
                    .map(|f| f.force_kn)
                    .chain(t.patches.iter().map(|p| p.intensity_kn_m))
            })
            .fold(0.0_f64, f64::max);
        let top = if top > 0.0 { 1.25 * top } else { 1.0 };
        let pad = 0.03 * len.max(1.0);
        for (t, area) in trains.iter().zip(panels.iter()) {
            let caption = format!("{}: {}", t.train, t.summary);
            let axes = Axes {
                x_labels: Some(if cols == 2 { 6 } else { 10 }),
                y_labels: Some(3),
                caption: Some(&caption),
                x_label_area: 44,
                ..Axes::figure(id, "distance behind the head (m)", y_desc)
            };
            let mut chart = new_chart(area, -pad..(len + pad), 0.0..top, &axes)?;
            for p in &t.patches {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [
                            (p.offset_m, 0.0),
                            (p.offset_m + p.length_m, p.intensity_kn_m),
                        ],
                        PALETTE[2].mix(0.35).filled(),
                    )))
                    .map_err(plot_err(id))?;
            }
            chart
                .draw_series(t.forces.iter().map(|f| {
                    PathElement::new(
                        vec![(f.offset_m, 0.0), (f.offset_m, f.force_kn)],
                        PALETTE[0].stroke_width(2),
                    )
                }))
                .map_err(plot_err(id))?;
            chart
                .draw_series(
                    t.forces
                        .iter()
                        .map(|f| Circle::new((f.offset_m, f.force_kn), 2, PALETTE[0].filled())),
                )
                .map_err(plot_err(id))?;
        }
        Ok(())
    })
}
