//! The figure style and the pieces every figure is built from: palette, dash patterns, font,
//! sizes, the one chart setup (frame, axes, mesh), lines with legend entries, the legend
//! (inside the plot, or in an area of its own below it), and [`svg_text`], through which
//! every string drawn passes.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::report::error::ReportError;

/// Font family list for all figure text. Typst ignores generic families inside SVG images, so
/// the named family comes first and is loaded into the PDF; browsers fall back to the generic.
pub const FONT: &str = "DejaVu Sans, sans-serif";

/// Figure size in SVG pixels (scaled to the text width in both formats).
pub(super) const W: u32 = 820;
pub(super) const H: u32 = 440;
/// Height of one time-history panel (two panels share one figure).
pub(super) const HISTORY_PANEL_H: u32 = 330;

/// Okabe-Ito colours (the first six: distinguishable with colour-vision deficiency), then
/// four more of other hues and lightness, so that ten series (ten trains) keep ten colours;
/// each is paired with a dash pattern below so that series stay apart when printed in black
/// and white.
pub(super) const PALETTE: [RGBColor; 10] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(102, 51, 153),
    RGBColor(136, 34, 85),
    RGBColor(128, 128, 0),
    RGBColor(90, 60, 30),
];
/// (dash, gap) in px; (0, 0) is solid.
pub(super) const DASHES: [(u32, u32); 6] = [(0, 0), (10, 5), (3, 3), (16, 4), (6, 2), (2, 6)];
pub(super) const LIMIT_COLOR: RGBColor = RGBColor(178, 24, 43);
pub(super) const GREY: RGBColor = RGBColor(110, 110, 110);
pub(super) const LIGHT_GREY: RGBColor = RGBColor(225, 225, 225);

pub(super) fn plot_err<E: std::fmt::Display>(plot: &'static str) -> impl Fn(E) -> ReportError {
    move |e| ReportError::Plot {
        plot,
        message: e.to_string(),
    }
}

pub(super) fn font(size: u32) -> TextStyle<'static> {
    (FONT, size).into_font().color(&BLACK)
}

pub(super) fn style(k: usize, width: u32) -> (ShapeStyle, (u32, u32)) {
    (
        PALETTE[k % PALETTE.len()].stroke_width(width),
        DASHES[k % DASHES.len()],
    )
}

/// Finite min and max of `values`, widened so that lo < hi.
pub(super) fn bounds<'a>(values: impl IntoIterator<Item = &'a f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in values {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 * hi.abs().max(1.0) {
        let pad = 0.5 * hi.abs().max(1.0);
        return (lo - pad, hi + pad);
    }
    (lo, hi)
}

pub(super) type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Draws one polyline in palette slot `k` (colour and dash pattern), with a legend entry.
pub(super) fn draw_line<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    points: Vec<(f64, f64)>,
    k: usize,
    width: u32,
    label: &str,
) -> Result<(), ReportError> {
    let (st, dash_gap) = style(k, width);
    draw_styled(chart, points, st, dash_gap, label)
}

/// Draws one polyline with an explicit style; (0, _) dash is solid.
pub(super) fn draw_styled<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    points: Vec<(f64, f64)>,
    st: ShapeStyle,
    (dash, gap): (u32, u32),
    label: &str,
) -> Result<(), ReportError> {
    let legend_style = st;
    let anno = if dash == 0 {
        chart
            .draw_series(LineSeries::new(points, st))
            .map_err(plot_err("line"))?
    } else {
        chart
            .draw_series(DashedLineSeries::new(points, dash, gap, st))
            .map_err(plot_err("line"))?
    };
    if !label.is_empty() {
        anno.label(svg_text(label)).legend(move |(x, y)| {
            if dash == 0 {
                PathElement::new(vec![(x, y), (x + 28, y)], legend_style).into_dyn()
            } else {
                DashedPathElement::new(vec![(x, y), (x + 28, y)], dash, gap, legend_style)
                    .into_dyn()
            }
        });
    }
    Ok(())
}

/// A dashed horizontal or vertical reference line with a legend entry.
pub(super) fn draw_ref_line<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    points: [(f64, f64); 2],
    color: RGBColor,
    dash: (u32, u32),
    width: u32,
    label: &str,
) -> Result<(), ReportError> {
    let st = color.stroke_width(width);
    let anno = chart
        .draw_series(DashedLineSeries::new(points, dash.0, dash.1, st))
        .map_err(plot_err("reference line"))?;
    if !label.is_empty() {
        anno.label(svg_text(label)).legend(move |(x, y)| {
            DashedPathElement::new(vec![(x, y), (x + 28, y)], dash.0, dash.1, st)
        });
    }
    Ok(())
}

pub(super) fn legend<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    pos: SeriesLabelPosition,
) -> Result<(), ReportError> {
    chart
        .configure_series_labels()
        .position(pos)
        .margin(8)
        .legend_area_size(34)
        .label_font(font(15))
        .background_style(WHITE.mix(0.9))
        .border_style(GREY)
        .draw()
        .map_err(plot_err("legend"))
}

/// One entry of a legend drawn outside the plot area ([`legend_below`]).
pub(super) struct LegendEntry {
    pub label: String,
    pub style: ShapeStyle,
    /// (dash, gap) px; (0, _) is solid.
    pub dash: (u32, u32),
    /// A ring marker instead of a line sample.
    pub ring: bool,
}

/// Row height of a legend below a figure, SVG px.
const LEGEND_ROW: u32 = 22;

/// Height of a legend below a figure with `n` entries in `cols` columns, SVG px.
pub(super) fn legend_below_height(n: usize, cols: usize) -> u32 {
    10 + LEGEND_ROW * n.div_ceil(cols.max(1)) as u32
}

/// A legend in an area of its own below the plot (so that it never covers a curve): the
/// entries in `cols` columns, row by row, each a line sample (or ring) and its label.
pub(super) fn legend_below(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    entries: &[LegendEntry],
    cols: usize,
) -> Result<(), ReportError> {
    let cols = cols.max(1);
    let (w, _) = area.dim_in_pixel();
    let left = 74_i32;
    let col_w = (w as i32 - left - 12) / cols as i32;
    for (i, e) in entries.iter().enumerate() {
        let x = left + (i % cols) as i32 * col_w;
        let y = 8 + (i / cols) as i32 * LEGEND_ROW as i32 + LEGEND_ROW as i32 / 2;
        if e.ring {
            area.draw(&Circle::new((x + 14, y), 5, e.style))
                .map_err(plot_err("legend"))?;
        } else if e.dash.0 == 0 {
            area.draw(&PathElement::new(vec![(x, y), (x + 28, y)], e.style))
                .map_err(plot_err("legend"))?;
        } else {
            area.draw(&DashedPathElement::new(
                vec![(x, y), (x + 28, y)],
                e.dash.0,
                e.dash.1,
                e.style,
            ))
            .map_err(plot_err("legend"))?;
        }
        area.draw(&Text::new(svg_text(&e.label), (x + 36, y - 8), font(15)))
            .map_err(plot_err("legend"))?;
    }
    Ok(())
}

/// Tick labels without trailing zeros: 1.10 -> "1.1", 500.0 -> "500".
pub(super) fn trim_tick(v: f64) -> String {
    let s = format!("{:.4}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// Every string a figure draws (legend entries, axis titles, captions, annotations) passes
/// through here on its way into the SVG: the one place where text is prepared for SVG.
/// plotters escapes XML markup itself; this makes the text valid XML 1.0 (characters XML 1.0
/// forbids, such as most control characters, are replaced), so that any name a valid design
/// carries still gives a valid figure.
pub(super) fn svg_text(s: &str) -> String {
    crate::sanitize::xml(s).into_owned()
}

/// The frame and axes of one chart: what differs between figures; everything else of the
/// setup (margins, label areas, fonts, grid, tick format) is the same for all of them.
pub(super) struct Axes<'a> {
    /// Names the figure in errors.
    pub id: &'static str,
    pub x_desc: &'a str,
    pub y_desc: &'a str,
    /// Number of tick labels; `None` leaves plotters' default.
    pub x_labels: Option<usize>,
    pub y_labels: Option<usize>,
    /// A title above the plot area (for panels whose record fills the area).
    pub caption: Option<&'a str>,
    /// Height of the bottom label area: 52 for a figure, 48 for a panel of two.
    pub x_label_area: u32,
    /// Height of a top label area for a secondary axis.
    pub top_label_area: Option<u32>,
}

impl<'a> Axes<'a> {
    /// A full-size figure's axes: 12 x and 8 y tick labels, no caption, no top axis.
    pub fn figure(id: &'static str, x_desc: &'a str, y_desc: &'a str) -> Self {
        Axes {
            id,
            x_desc,
            y_desc,
            x_labels: Some(12),
            y_labels: Some(8),
            caption: None,
            x_label_area: 52,
            top_label_area: None,
        }
    }
}

/// The one chart setup: a cartesian chart over `x` by `y` on `area` with the house margins,
/// label areas, fonts, light grid and trimmed tick labels, its mesh drawn.
pub(super) fn new_chart<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    x: Range<f64>,
    y: Range<f64>,
    axes: &Axes,
) -> Result<Chart<'a, 'b>, ReportError> {
    let mut chart = frame(area, x, y, axes)?;
    draw_mesh(&mut chart, axes)?;
    Ok(chart)
}

/// The chart of [`new_chart`] before its mesh is drawn: a figure with a secondary axis sets
/// that first (drawn before it, the primary mesh would label the top axis too).
pub(super) fn frame<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    x: Range<f64>,
    y: Range<f64>,
    axes: &Axes,
) -> Result<Chart<'a, 'b>, ReportError> {
    let mut builder = ChartBuilder::on(area);
    builder.margin(12).margin_right(24);
    if let Some(c) = axes.caption {
        builder.caption(svg_text(c), font(15));
    }
    builder
        .x_label_area_size(axes.x_label_area)
        .y_label_area_size(74);
    if let Some(t) = axes.top_label_area {
        builder.top_x_label_area_size(t);
    }
    builder.build_cartesian_2d(x, y).map_err(plot_err(axes.id))
}

/// The house mesh of [`new_chart`]: light grid, axis titles, fonts and trimmed tick labels.
pub(super) fn draw_mesh(chart: &mut Chart<'_, '_>, axes: &Axes) -> Result<(), ReportError> {
    let (x_desc, y_desc) = (svg_text(axes.x_desc), svg_text(axes.y_desc));
    let mut mesh = chart.configure_mesh();
    mesh.light_line_style(TRANSPARENT)
        .bold_line_style(LIGHT_GREY)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(font(15))
        .axis_desc_style(font(16));
    if let Some(n) = axes.x_labels {
        mesh.x_labels(n);
    }
    if let Some(n) = axes.y_labels {
        mesh.y_labels(n);
    }
    mesh.y_label_formatter(&|v| trim_tick(*v))
        .x_label_formatter(&|v| trim_tick(*v))
        .draw()
        .map_err(plot_err(axes.id))
}

/// A white SVG canvas of `size` px drawn by `draw`, returned as the SVG text.
pub(super) fn svg(
    id: &'static str,
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), ReportError>,
) -> Result<String, ReportError> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err(id))?;
        draw(&root)?;
        root.present().map_err(plot_err(id))?;
    }
    Ok(out)
}
