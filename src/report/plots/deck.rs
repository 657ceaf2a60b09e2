//! The figures of the envelope along the deck: acceleration, bending moment and shear against
//! x, the signed maximum and minimum over speeds and trains, the crawl's for moment and shear,
//! the supports marked and the governing extreme ringed with its value, unit and x in the
//! legend.

use plotters::prelude::*;

use super::style::*;
use crate::report::error::ReportError;
use crate::report::view::{DeckCurves, DeckView};

/// One figure along the deck: `which` is "acceleration", "moment" or "shear".
pub(super) fn deck_plot(v: &DeckView, which: &'static str) -> Result<String, ReportError> {
    let (id, c, y_desc): (&'static str, &DeckCurves, &str) = match which {
        "acceleration" => ("deck-acceleration", &v.acceleration, "acceleration (m/s²)"),
        "shear" => ("deck-shear", &v.shear, "shear (kN)"),
        _ => ("deck-moment", &v.moment, "bending moment (kN·m)"),
    };
    svg(id, (W, H), |root| {
        let (x0, x1) = bounds(&v.x_m);
        let all = c
            .max
            .iter()
            .chain(&c.min)
            .chain(&c.crawl_max)
            .chain(&c.crawl_min);
        let (lo, hi) = bounds(all.chain([0.0].iter()));
        // Room above the curves for the legend.
        let pad = 0.08 * (hi - lo);
        let (lo, hi) = (lo - pad, hi + 0.45 * (hi - lo));
        let axes = Axes::figure(id, "position along the deck x (m)", y_desc);
        let mut chart = new_chart(root, x0..x1, lo..hi, &axes)?;
        let line = |ys: &[f64]| -> Vec<(f64, f64)> {
            v.x_m
                .iter()
                .zip(ys)
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .map(|(x, y)| (*x, *y))
                .collect()
        };
        let (env, dash) = style(0, 3);
        draw_styled(
            &mut chart,
            line(&c.max),
            env,
            dash,
            "max and min over speeds and trains",
        )?;
        draw_styled(&mut chart, line(&c.min), env, dash, "")?;
        if !c.crawl_max.is_empty() {
            let (crawl, dash) = style(1, 2);
            draw_styled(
                &mut chart,
                line(&c.crawl_max),
                crawl,
                dash,
                "crawl (quasi-static), max and min",
            )?;
            draw_styled(&mut chart, line(&c.crawl_min), crawl, dash, "")?;
        }
        chart
            .draw_series(LineSeries::new(
                [(x0, 0.0), (x1, 0.0)],
                GREY.stroke_width(1),
            ))
            .map_err(plot_err(id))?;
        for (k, &s) in v.supports_m.iter().enumerate() {
            draw_ref_line(
                &mut chart,
                [(s, lo), (s, hi)],
                GREY,
                (4, 4),
                1,
                if k == 0 { "support" } else { "" },
            )?;
        }
        if c.governing_x_m.is_finite() && c.governing_value.is_finite() {
            chart
                .draw_series(std::iter::once(Circle::new(
                    (c.governing_x_m, c.governing_value),
                    7,
                    BLACK.stroke_width(2),
                )))
                .map_err(plot_err(id))?
                .label(svg_text(&c.governing_text))
                .legend(|(x, y)| Circle::new((x + 14, y), 6, BLACK.stroke_width(2)));
        }
        legend(&mut chart, SeriesLabelPosition::UpperRight)
    })
}
