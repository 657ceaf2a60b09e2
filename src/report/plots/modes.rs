//! The mode-shape figure: the first mode shapes along the bridge, supports marked. The view's
//! shapes follow the engine (positive downward, the direction of the load); the figure draws
//! them as the beam deflects, downward down, so a positive ordinate is drawn below the axis.

use plotters::prelude::*;

use super::style::*;
use crate::report::error::ReportError;
use crate::report::view::{ModeShapePlot, fmt_fixed};

/// The first mode shapes along the bridge, supports marked.
pub(super) fn mode_plot(m: &ModeShapePlot) -> Result<String, ReportError> {
    let id = "modes";
    svg(id, (W, H - 40), |root| {
        let xs = m.shapes.iter().flat_map(|s| s.x_m.iter());
        let (x0, x1) = bounds(xs.chain(m.supports_m.iter()));
        let axes = Axes {
            y_labels: Some(6),
            ..Axes::figure(
                id,
                "position along the bridge x (m)",
                "φ_n / max |φ_n| (down: direction of the load)",
            )
        };
        let mut chart = new_chart(root, x0..x1, -1.25..1.6, &axes)?;
        chart
            .draw_series(LineSeries::new(
                [(x0, 0.0), (x1, 0.0)],
                BLACK.stroke_width(1),
            ))
            .map_err(plot_err(id))?;
        for (k, s) in m.shapes.iter().enumerate() {
            let pts: Vec<(f64, f64)> = s
                .x_m
                .iter()
                .zip(&s.shape)
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                // Downward (positive in the engine) is drawn down.
                .map(|(x, y)| (*x, -*y))
                .collect();
            draw_line(
                &mut chart,
                pts,
                k,
                2,
                &format!("mode {}, {} Hz", s.mode, fmt_fixed(s.frequency_hz, 2)),
            )?;
        }
        chart
            .draw_series(
                m.supports_m
                    .iter()
                    .map(|&x| TriangleMarker::new((x, -0.07), 9, BLACK.filled())),
            )
            .map_err(plot_err(id))?
            .label(svg_text("supports"))
            .legend(|(x, y)| TriangleMarker::new((x + 14, y), 7, BLACK.filled()));
        legend(&mut chart, SeriesLabelPosition::UpperRight)
    })
}
