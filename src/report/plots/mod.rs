//! Every report figure, drawn once with plotters to SVG strings that the HTML and the PDF both
//! embed. It reads only the view model (or, for `identify`, the identification result) and
//! computes nothing beyond what a figure shows (axis ranges, resonance crossings).
//!
//! `style` owns the figure style (palette, dash patterns, fonts, sizes) and the one chart
//! setup every figure uses; `speed`, `history`, `resonance`, `modes`, `row` and `identify` draw
//! the figures of their name, `trains` the small multiples (one small chart per train), `study`
//! the span study's utilization against span length, `load_effects` the 6.4.6.5(3) envelopes
//! along the deck, `deck` the envelope along the deck (acceleration, moment, shear), `model`
//! the model sketch and the trains' axle diagrams. Nothing here reaches back to the renderers.

mod deck;
mod history;
mod identify;
mod load_effects;
mod model;
mod modes;
mod resonance;
mod row;
mod speed;
mod study;
mod style;
mod trains;

use serde::Serialize;

use super::error::ReportError;
use super::view::{ReportView, fmt_fixed};
use history::{history_plot, measured_history_plot};
pub use identify::identification;
use modes::mode_plot;
use resonance::resonance_plot;
pub use resonance::{ResonanceSpeed, resonance_speeds};
pub(crate) use speed::{Overlay, overlay_plot};
use speed::{SpeedCommon, SpeedSpec, speed_plot};
pub(crate) use study::study_plot;
pub use style::FONT;

/// All figures of one report.
#[derive(Debug, Clone, Serialize)]
pub struct Plots {
    /// DAF against speed per evaluation point, with limit, design speed, governing point and a
    /// secondary eta axis.
    pub daf: String,
    /// Peak acceleration against speed.
    pub acceleration: String,
    /// Peak dynamic deflection against speed.
    pub deflection: String,
    /// Deflection and acceleration time histories at the governing speed.
    pub history: Option<String>,
    /// Natural frequencies against passing frequencies v/L.
    pub resonance: String,
    /// First mode shapes.
    pub modes: String,
    /// Resonance speeds inside the sweep range, ascending.
    pub resonance_speeds: Vec<ResonanceSpeed>,
    /// Measured over computed deflection histories, one per `PlotData::measured_histories`.
    pub measured_histories: Vec<String>,
    /// With several trains: one small DAF chart per train at the governing point.
    pub daf_panels: Option<String>,
    /// With several trains: one small dynamic deflection chart per train.
    pub deflection_panels: Option<String>,
    /// With several trains: one small acceleration chart per train.
    pub acceleration_panels: Option<String>,
    /// The row of girders with its joints, and the kink at every joint against speed (only
    /// for a row of girders).
    pub row: Option<String>,
    pub kink: Option<String>,
    /// The 6.4.6.5(3) design bending moment and shear along the deck, when the view has the
    /// comparison.
    pub load_moment: Option<String>,
    pub load_shear: Option<String>,
    /// The envelope along the deck: acceleration, bending moment and shear against x, when
    /// the view has it.
    pub deck_acceleration: Option<String>,
    pub deck_moment: Option<String>,
    pub deck_shear: Option<String>,
    /// The model sketch (spans, supports, evaluation points, section properties).
    pub model: Option<String>,
    /// One axle diagram per train (small multiples), when the view has trains.
    pub axles: Option<String>,
}

/// Draws every figure of `view`.
pub fn draw_all(view: &ReportView) -> Result<Plots, ReportError> {
    let s = &view.plots.sweep;
    let daf: Vec<(&str, &[f64])> = s
        .points
        .iter()
        .map(|p| (p.label.as_str(), p.daf.as_slice()))
        .collect();
    let defl: Vec<(&str, &[f64])> = s
        .points
        .iter()
        .map(|p| (p.label.as_str(), p.deflection_mm.as_slice()))
        .collect();
    let acc: Vec<(&str, &[f64])> = s
        .points
        .iter()
        .map(|p| (p.label.as_str(), p.acceleration_m_s2.as_slice()))
        .collect();
    let common = SpeedCommon {
        speeds: &s.speeds_kmh,
        design: s.design_speed_kmh,
        eta_length_m: s.eta_length_m,
        eta_f1_hz: s.eta_f1_hz,
    };
    let panels = |id: &'static str,
                  curves: Option<&crate::report::view::TrainCurves>,
                  y_desc: &str,
                  limit: Option<f64>,
                  value_fmt: fn(f64) -> String,
                  floor_one: bool|
     -> Result<Option<String>, ReportError> {
        curves
            .map(|curves| {
                trains::train_panels(
                    id,
                    &trains::Panels {
                        speeds: &s.speeds_kmh,
                        curves,
                        y_desc,
                        limit,
                        design: s.design_speed_kmh,
                        value_fmt,
                        floor_one,
                    },
                )
            })
            .transpose()
    };
    Ok(Plots {
        daf_panels: panels(
            "daf-panels",
            s.daf_panels.as_ref(),
            "DAF",
            s.daf_limit,
            |v| fmt_fixed(v, 3),
            true,
        )?,
        deflection_panels: panels(
            "deflection-panels",
            s.deflection_panels.as_ref(),
            "deflection (mm)",
            s.deflection_limit_mm,
            |v| format!("{} mm", fmt_fixed(v, 2)),
            false,
        )?,
        acceleration_panels: panels(
            "acceleration-panels",
            s.acceleration_panels.as_ref(),
            "acceleration (m/s²)",
            s.acceleration_limit_m_s2,
            |v| format!("{} m/s²", fmt_fixed(v, 2)),
            false,
        )?,
        daf: speed_plot(
            "daf",
            &common,
            &SpeedSpec {
                y_desc: "DAF (peak dynamic / peak static deflection)",
                series: &daf,
                limit: s.daf_limit,
                limit_label: "DAF limit",
                governing: s.daf_governing.as_ref(),
                largest: s.daf_peak.as_ref(),
                value_fmt: |v| fmt_fixed(v, 3),
                floor_one: true,
                trains: s.daf_trains.as_ref(),
                measured: &s.measured_daf,
            },
        )?,
        acceleration: speed_plot(
            "acceleration",
            &common,
            &SpeedSpec {
                y_desc: "peak acceleration (m/s²)",
                series: &acc,
                limit: s.acceleration_limit_m_s2,
                limit_label: "acceleration limit",
                governing: s.acceleration_governing.as_ref(),
                largest: None,
                value_fmt: |v| format!("{} m/s²", fmt_fixed(v, 2)),
                floor_one: false,
                trains: s.acceleration_trains.as_ref(),
                measured: &s.measured_acceleration_m_s2,
            },
        )?,
        deflection: speed_plot(
            "deflection",
            &common,
            &SpeedSpec {
                y_desc: "peak dynamic deflection (mm)",
                series: &defl,
                limit: s.deflection_limit_mm,
                limit_label: "deflection limit",
                governing: s.deflection_governing.as_ref(),
                largest: None,
                value_fmt: |v| format!("{} mm", fmt_fixed(v, 2)),
                floor_one: false,
                trains: s.deflection_trains.as_ref(),
                measured: &s.measured_deflection_mm,
            },
        )?,
        history: match &view.plots.history {
            Some(h) => Some(history_plot(h)?),
            None => None,
        },
        resonance: resonance_plot(&view.plots.resonance)?,
        modes: mode_plot(&view.plots.modes)?,
        resonance_speeds: resonance_speeds(&view.plots.resonance),
        measured_histories: view
            .plots
            .measured_histories
            .iter()
            .map(measured_history_plot)
            .collect::<Result<_, _>>()?,
        row: view.row.as_ref().map(row::row_plot).transpose()?,
        kink: view.row.as_ref().map(row::kink_plot).transpose()?,
        load_moment: match &view.load_effects {
            Some(v) => Some(load_effects::load_effect_plot(v, "moment")?),
            None => None,
        },
        load_shear: match &view.load_effects {
            Some(v) => Some(load_effects::load_effect_plot(v, "shear")?),
            None => None,
        },
        deck_acceleration: view
            .deck
            .as_ref()
            .map(|d| deck::deck_plot(d, "acceleration"))
            .transpose()?,
        deck_moment: view
            .deck
            .as_ref()
            .map(|d| deck::deck_plot(d, "moment"))
            .transpose()?,
        deck_shear: view
            .deck
            .as_ref()
            .map(|d| deck::deck_plot(d, "shear"))
            .transpose()?,
        model: view.model.as_ref().map(model::model_plot).transpose()?,
        axles: if view.axles.is_empty() {
            None
        } else {
            Some(model::axle_plot(&view.axles)?)
        },
    })
}

#[cfg(test)]
mod tests {
    use super::history::decimate;
    use super::*;
    use crate::report::view::{CharacteristicLength, ResonancePlot};

    /// Resonance of a regular force series: v = f_n L. f1 = 6.77 Hz and L = 24.768 m give
    /// 167.68 m/s = 603.6 km/h (outside a 600 km/h sweep); L = 6.192 m gives 150.9 km/h.
    #[test]
    fn resonance_speeds_are_f_times_l_inside_the_range() {
        let r = ResonancePlot {
            frequencies_hz: vec![6.77, 10.58],
            lengths: vec![
                CharacteristicLength {
                    name: "car".into(),
                    length_m: 24.768,
                },
                CharacteristicLength {
                    name: "spacing".into(),
                    length_m: 6.192,
                },
            ],
            speed_from_kmh: 20.0,
            speed_to_kmh: 600.0,
            harmonics: 1,
        };
        let v = resonance_speeds(&r);
        let speeds: Vec<f64> = v.iter().map(|c| c.speed_kmh).collect();
        let expect = [6.77 * 6.192 * 3.6, 10.58 * 6.192 * 3.6];
        assert_eq!(speeds.len(), 2, "{speeds:?}");
        for (a, e) in speeds.iter().zip(expect) {
            assert!((a - e).abs() < 1e-9, "{a} vs {e}");
        }
        assert_eq!(v[0].speed_text, "151");
        assert_eq!(v[0].length_text, "6.192");
        // With j = 1, 2: 24.768 m also resonates at 603.6 / 2 = 301.8 km/h (mode 1) and
        // 10.58 * 24.768 * 3.6 / 2 = 471.7 km/h (mode 2).
        let r2 = ResonancePlot { harmonics: 2, ..r };
        let v2 = resonance_speeds(&r2);
        let car: Vec<(u32, u32, f64)> = v2
            .iter()
            .filter(|c| c.length_name == "car")
            .map(|c| (c.mode, c.harmonic, c.speed_kmh))
            .collect();
        assert_eq!(car.len(), 2, "{car:?}");
        assert!((car[0].2 - 6.77 * 24.768 * 3.6 / 2.0).abs() < 1e-9);
        assert_eq!((car[1].0, car[1].1), (2, 2));
        assert!(v2.windows(2).all(|w| w[0].speed_kmh <= w[1].speed_kmh));
    }

    /// The stored view with two trains' curves at its second point and one measured point: the DAF figure
    /// names each train in its legend, marks the envelope as such, and draws the measurement.
    #[test]
    fn train_curves_and_measurements_are_drawn_and_named() {
        use crate::report::view::{MeasuredMark, TrainCurve, TrainCurves};
        let mut v = crate::report::view::stored_fixture();
        let s = &mut v.plots.sweep;
        let base = s.points[1].daf.clone();
        s.daf_trains = Some(TrainCurves {
            point: 1,
            train_count: 2,
            curves: vec![
                TrainCurve {
                    train: "Train <A>".into(),
                    peak: base.iter().copied().fold(0.0, f64::max),
                    values: base.clone(),
                },
                TrainCurve {
                    train: "Train B".into(),
                    peak: 0.9,
                    values: base.iter().map(|d| 0.9 * d).collect(),
                },
            ],
            all_shown: true,
        });
        s.measured_daf = vec![MeasuredMark {
            speed_kmh: 300.0,
            value: 1.1,
            point: 0,
        }];
        let label = s.points[1].label.clone();
        let p = draw_all(&v).unwrap();
        assert!(
            p.daf.contains(&format!("Train &lt;A&gt; at {label}")),
            "escaped legend"
        );
        assert!(p.daf.contains(&format!("Train B at {label}")));
        assert!(p.daf.contains(": envelope of 2 trains"));
        assert!(
            p.daf.contains("\nmeasured\n"),
            "legend entry of the measured marks"
        );
        // Figures without train curves keep plain point labels.
        assert!(!p.deflection.contains("envelope of"));
        let captions = crate::report::context::captions(&v);
        assert!(
            captions.daf.contains("each of the 2 trains, at"),
            "{}",
            captions.daf
        );
        assert!(captions.daf.contains("Triangles: measured peak deflection"));
        assert!(captions.deflection.is_empty());
    }

    /// Ten trains: the small multiples draw one panel per train, each captioned with its
    /// train and peak, each with its axes and the limit line.
    #[test]
    fn small_multiples_draw_every_train_with_its_limit() {
        use crate::report::view::{TrainCurve, TrainCurves};
        let mut v = crate::report::view::stored_fixture();
        let s = &mut v.plots.sweep;
        let base = s.points[0].daf.clone();
        let curves: Vec<TrainCurve> = (0..10)
            .map(|k| {
                let f = 1.0 - 0.02 * k as f64;
                let values: Vec<f64> = base.iter().map(|d| f * d).collect();
                TrainCurve {
                    train: format!("T<{k}>"),
                    peak: values.iter().copied().fold(f64::NAN, f64::max),
                    values,
                }
            })
            .collect();
        s.daf_panels = Some(TrainCurves {
            point: 0,
            train_count: 10,
            curves: curves.clone(),
            all_shown: true,
        });
        let p = draw_all(&v).unwrap();
        let svg = p.daf_panels.expect("panels with several trains");
        assert!(p.deflection_panels.is_none() && p.acceleration_panels.is_none());
        for c in &curves {
            let caption = format!("T&lt;{}&gt;: peak {}", &c.train[2..3], fmt_fixed(c.peak, 3));
            assert!(svg.contains(&caption), "{caption}");
        }
        // The limit (dashed, red) once per panel.
        let red = "stroke=\"#B2182B\"";
        assert!(
            svg.matches(red).count() >= 10,
            "a limit line in every panel"
        );
        assert_eq!(svg.matches("\nDAF\n").count(), 10, "one y axis per panel");
    }

    /// Ten series keep ten colours, each far enough from the others to tell apart (more than
    /// 60 in RGB distance).
    #[test]
    fn palette_stays_distinct_for_ten_series() {
        let p = super::style::PALETTE;
        assert!(p.len() >= 10);
        for (i, a) in p.iter().enumerate() {
            for b in &p[i + 1..] {
                let d = [(a.0, b.0), (a.1, b.1), (a.2, b.2)]
                    .iter()
                    .map(|(x, y)| (f64::from(*x) - f64::from(*y)).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!(d > 60.0, "{a:?} and {b:?} too close ({d:.0})");
            }
        }
    }

    /// A rule set without a DAF limit (EN 1991-2 since EN-PHI compares load effects): no limit
    /// line, the largest DAF ringed and labelled with value, speed and train, and the caption
    /// says there is no limit and where the dynamic factor is used. With a limit (the stored
    /// view's FX-DAF) the limit line and the governing ring are drawn.
    #[test]
    fn daf_figure_without_a_limit_rings_the_largest_daf() {
        use crate::report::view::DafPeak;
        let with_limit = crate::report::view::stored_fixture();
        assert!(with_limit.plots.sweep.daf_limit.is_some());
        let p = draw_all(&with_limit).unwrap();
        assert!(p.daf.contains("DAF limit ") && p.daf.contains("governing: "));
        assert!(p.daf.contains("stroke=\"#B2182B\""), "the limit line");
        let lead = crate::report::context::captions(&with_limit).daf_lead;
        assert!(lead.contains("with the limit") && !lead.contains("no DAF limit"));

        let mut v = with_limit.clone();
        let s = &mut v.plots.sweep;
        s.daf_limit = None;
        s.daf_governing = None;
        let (i, value) = s.points[1]
            .daf
            .iter()
            .copied()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        s.daf_peak = Some(DafPeak {
            point: 1,
            speed_index: i,
            speed_kmh: s.speeds_kmh[i],
            value,
            text: crate::units::format_value(value),
            train: "HSLM-A7".into(),
        });
        s.daf_used_by = Some("EN-PHI".into());
        let p = draw_all(&v).unwrap();
        assert!(p.daf.contains("(no DAF limit in the rule set)"));
        assert!(!p.daf.contains("stroke=\"#B2182B\""), "no limit line");
        let label = format!(
            "largest: {} at {} km/h, HSLM-A7",
            crate::units::format_value(value),
            fmt_fixed(v.plots.sweep.speeds_kmh[i], 0)
        );
        assert!(p.daf.contains(&label), "{label}");
        let lead = crate::report::context::captions(&v).daf_lead;
        assert!(lead.contains("The rule set has no DAF limit"), "{lead}");
        assert!(
            lead.contains("check EN-PHI") && lead.contains("6.4.6.5(3)"),
            "{lead}"
        );
        assert!(lead.contains("φ'dyn = DAF − 1"), "{lead}");
    }

    /// Ten trains' lengths: the legend is drawn below the plot area (every entry's text lies
    /// below the chart's height), one entry per length, and no two crossing labels overlap.
    #[test]
    fn resonance_legend_sits_outside_the_plot_with_ten_trains() {
        let r = ResonancePlot {
            frequencies_hz: vec![3.0, 11.8, 26.0],
            lengths: (0..10)
                .map(|k| CharacteristicLength {
                    name: format!("coach length (HSLM-A{})", k + 1),
                    length_m: 18.0 + k as f64,
                })
                .collect(),
            speed_from_kmh: 100.0,
            speed_to_kmh: 420.0,
            harmonics: 3,
        };
        let svg = resonance_plot(&r).unwrap();
        let texts: Vec<(f64, f64, String)> = svg
            .split("<text")
            .skip(1)
            .filter_map(|t| {
                let attr = |name: &str| -> Option<f64> {
                    let k = t.find(&format!(" {name}=\""))? + name.len() + 3;
                    t[k..].split('"').next()?.parse().ok()
                };
                let body = t.split('>').nth(1)?.split('<').next()?.trim().to_string();
                Some((attr("x")?, attr("y")?, body))
            })
            .collect();
        for k in 1..=10 {
            let name = format!("coach length (HSLM-A{k}), L = ");
            let (_, y, _) = texts
                .iter()
                .find(|(_, _, b)| b.starts_with(&name))
                .unwrap_or_else(|| panic!("{name}"));
            assert!(*y > f64::from(style::H), "{name} at y = {y}");
        }
        // Crossing labels: estimated boxes (7.6 px a character, 18 px high) do not overlap.
        let labels: Vec<&(f64, f64, String)> = texts
            .iter()
            .filter(|(_, _, b)| b.ends_with(" km/h"))
            .collect();
        assert!(!labels.is_empty());
        for (i, a) in labels.iter().enumerate() {
            for b in &labels[i + 1..] {
                let wa = 7.6 * a.2.chars().count() as f64;
                let apart = (a.0 - b.0).abs() > wa.min(7.6 * b.2.chars().count() as f64)
                    || (a.1 - b.1).abs() > 18.0;
                assert!(apart, "{:?} and {:?} overlap", a, b);
            }
        }
    }

    /// The mode shapes as the view carries them: max |φ| = 1, the largest ordinate positive
    /// (downward, the engine's sign); the caption says so and the figure draws down as down.
    #[test]
    fn mode_shapes_state_their_normalisation_and_sign() {
        let v = crate::report::view::stored_fixture();
        for m in &v.plots.modes.shapes {
            let k = (0..m.shape.len())
                .max_by(|&a, &b| m.shape[a].abs().total_cmp(&m.shape[b].abs()))
                .unwrap();
            assert!((m.shape[k] - 1.0).abs() < 1e-12, "mode {}", m.mode);
        }
        let c = crate::report::context::captions(&v).modes;
        assert!(c.contains("max |φ_n| = 1") && c.contains("downward, the direction of the load"));
        let p = draw_all(&v).unwrap();
        assert!(p.modes.contains("(down: direction of the load)"));
    }

    #[test]
    fn decimation_keeps_the_extremes() {
        let t: Vec<f64> = (0..10_000).map(|i| i as f64 * 1e-3).collect();
        let mut y: Vec<f64> = t.iter().map(|t| (10.0 * t).sin()).collect();
        y[4321] = 5.0;
        y[7000] = -4.0;
        let d = decimate(&t, &y, 500);
        assert!(d.len() <= 1002);
        assert!(d.iter().any(|p| p.1 == 5.0));
        assert!(d.iter().any(|p| p.1 == -4.0));
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0));
    }

    #[test]
    fn figures_carry_the_font_labels_and_legends() {
        let v = crate::report::view::stored_fixture();
        let p = draw_all(&v).unwrap();
        for svg in [
            &p.daf,
            &p.acceleration,
            &p.deflection,
            &p.resonance,
            &p.modes,
        ] {
            assert!(svg.starts_with("<svg"), "{}", &svg[..40]);
            assert!(svg.contains("DejaVu Sans, sans-serif"));
        }
        assert!(p.daf.contains("speed v (km/h)"));
        assert!(p.daf.contains("η = v / (l f1)"));
        assert!(p.daf.contains("DAF limit 1.200"));
        assert!(p.daf.contains("design speed 360 km/h"));
        assert!(p.daf.contains("governing:"));
        assert!(p.history.as_ref().unwrap().contains("time t (s)"));
        assert!(p.modes.contains("mode 1, 5.73 Hz"));
        // Dashed series are drawn (black-and-white printing): more than one path per series.
        assert!(p.modes.matches("<polyline").count() > 10);
    }
}
