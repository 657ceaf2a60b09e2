//! Raw design -> typed [`Design`]: units resolved, ranges and contradictions checked, defaults
//! filled in and recorded. Every problem is collected with its file location and field path.
//! This module holds the validator, its checks of single values and the top-level sections
//! (project, document, speeds, analysis); the bridge, the trains and the measurements have a
//! module each.

use super::error::{Errors, InputError};
use super::raw::*;
use super::*;
use crate::dynamics::{self, Span};
use crate::trains::required::{self, Structure};
use crate::units::{self, Dimension, format_sig};

mod bridge;
mod measurements;
mod trains;

/// Most speeds a sweep may have. A finer sweep would run for hours without telling the
/// engineer anything a 0.1 km/h step does not.
pub const MAX_SWEEP_SPEEDS: usize = 20_000;
/// Most spans of one beam (or girder): the finite-element beam has at least
/// [`dynamics::modes::MIN_ELEMENTS_PER_SPAN`] elements a span and at most
/// [`dynamics::modes::MAX_ELEMENTS`] in all.
pub const MAX_SPANS: usize = dynamics::modes::MAX_ELEMENTS / dynamics::modes::MIN_ELEMENTS_PER_SPAN;
/// Longest train, m: far beyond any real one, and short enough that the modal load table
/// over the train and the bridge stays within its limit for the usual mode counts.
pub const MAX_TRAIN_LENGTH: f64 = 10_000.0;
/// Most evaluation points: each one multiplies the work of every speed and train.
pub const MAX_EVALUATION_POINTS: usize = 100;
/// Smallest time step a user may force, s.
pub const MIN_TIME_STEP: f64 = 1e-6;
/// Default modal damping ratio: 2 %, the value of Ji et al. (2024), Table 1.
pub const DEFAULT_DAMPING: f64 = 0.02;
/// Default mode cut-off frequency, Hz, and the fewest modes ever used.
pub const DEFAULT_MAX_FREQUENCY: f64 = 30.0;
pub const DEFAULT_MIN_MODES: usize = 3;
/// Default number of concentrated forces per car: four, the paper's recommendation
/// (Ji et al. 2024, section 5: N >= 4 represents the levitation force well).
pub const DEFAULT_FORCES_PER_CAR: usize = 4;

/// Parses and validates a design file. `file` is the name used in messages.
pub fn parse_design(file: &str, text: &str) -> Result<Design, InputError> {
    parse_design_with(file, text, None)
}

/// The train name that means "the trains EN 1991-2:2003 Table 6.4 requires for this bridge".
pub const CODE_TRAINS: &str = "en-1991-2";

/// Reads a trains file named in a design (`train: my-train.yaml`): given the name as written,
/// the file's name for messages and its text, or why it cannot be read. The caller decides
/// where files are looked for (the command line: next to the design file).
pub type TrainFileLoader<'a> = &'a dyn Fn(&str) -> Result<(String, String), String>;

/// [`parse_design`], with trains files read through `loader`.
pub fn parse_design_with(
    file: &str,
    text: &str,
    loader: Option<TrainFileLoader>,
) -> Result<Design, InputError> {
    let raw: RawDesign =
        serde_saphyr::from_str(text).map_err(|e| InputError::from_yaml(file, text, &e))?;
    let mut v = Validator {
        errors: Errors::default(),
        inputs: vec![],
        locations: vec![],
        loader,
        table_6_4: None,
        hslm_b_listed: false,
    };
    let design = v.design(raw);
    match design {
        Some(mut d) if v.errors.is_empty() => {
            d.file = file.to_string();
            Ok(d)
        }
        _ => Err(InputError::Invalid {
            file: file.to_string(),
            errors: v.errors.list,
        }),
    }
}

struct Validator<'a> {
    errors: Errors,
    inputs: Vec<InputRow>,
    locations: Vec<(String, u64, u64)>,
    loader: Option<TrainFileLoader<'a>>,
    /// The structure and longest span (m) of the validated bridge, for `trains: en-1991-2`;
    /// None until the bridge is validated, or when it is invalid.
    table_6_4: Option<(Structure, f64)>,
    /// Whether the `trains:` list holds an `hslm-b` entry, which gives `trains: en-1991-2` the
    /// HSLM-B that Table 6.4 asks for on a simple span under 7 m.
    hslm_b_listed: bool,
}

/// The range a positive quantity must lie in (see [`plausible_range`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plausible {
    /// Smallest accepted value, SI (0: any positive value).
    pub low: f64,
    /// Largest accepted value, SI.
    pub high: f64,
    /// The range as a phrase that follows "a value": `up to 1500 km/h`.
    pub range: &'static str,
    /// What the value is, when the range is its own: `a span`.
    pub what: &'static str,
}

impl Plausible {
    /// Whether `x` (SI) lies inside the range, bounds included. The bounds are parsed from
    /// the same text the message shows (`1500 km/h`) by the same conversion as the input, so
    /// a value written as the bound in the bound's unit is the bound to the last bit; in
    /// another unit, a value within round-off (1e-12) of a bound is that bound.
    pub fn contains(&self, x: f64) -> bool {
        const ROUND_OFF: f64 = 1e-12;
        x >= self.low * (1.0 - ROUND_OFF) && x <= self.high * (1.0 + ROUND_OFF)
    }
}

/// The range a positive quantity must lie in, SI, with its description: far beyond any real
/// guideway, and bounded so that no analysis is asked for counts that cannot be run (a span of
/// 1000 km, a load of 1e308 kN). Refused at validation with the field's place, not after.
/// Every range here is a row of the README's limits table.
pub fn plausible_range(d: Dimension, path: &str) -> Option<Plausible> {
    let bound = |text: &str| units::parse_quantity(text, d).unwrap_or(f64::NAN);
    let up_to = |high: &str, range: &'static str| Plausible {
        low: 0.0,
        high: bound(high),
        range,
        what: "a value",
    };
    Some(match d {
        Dimension::Length
            if path.starts_with("bridge.spans")
                || (path.starts_with("bridge.girders") && path.contains(".spans")) =>
        {
            Plausible {
                low: bound("0.5 m"),
                high: bound("1000 m"),
                range: "from 0.5 m to 1000 m",
                what: "a span",
            }
        }
        Dimension::Length => up_to("10 km", "up to 10 km"),
        Dimension::Force => up_to("100000 kN", "up to 100 000 kN"),
        Dimension::Mass => up_to("10000 t", "up to 10 000 t"),
        Dimension::MassPerLength => up_to("1000 t/m", "up to 1000 t/m"),
        Dimension::BendingStiffness => up_to("1e16 N*m^2", "up to 1e16 N*m^2"),
        Dimension::Speed => up_to("1500 km/h", "up to 1500 km/h"),
        Dimension::Frequency => up_to("1000 Hz", "up to 1000 Hz"),
        _ => return None,
    })
}

fn expected_units(d: Dimension) -> String {
    format!(
        "{} in {} (a bare number is {})",
        d.describe(),
        d.unit_list(),
        d.base_unit()
    )
}

impl Validator<'_> {
    fn record(&mut self, path: &str, value: String, default: bool) {
        self.inputs.push(InputRow {
            path: path.to_string(),
            value,
            default,
        });
    }

    /// A quantity in SI units, or an error at its location.
    fn quantity(&mut self, s: &S<Scalar>, path: &str, d: Dimension) -> Option<f64> {
        self.locations
            .push((path.to_string(), s.referenced.line(), s.referenced.column()));
        let r = match &s.value {
            Scalar::Number(x) if x.is_finite() => Ok(*x),
            Scalar::Number(x) => Err(units::UnitError::NotFinite {
                value: x.to_string(),
            }),
            Scalar::Text(t) => units::parse_quantity(t, d),
        };
        match r {
            Ok(x) => {
                self.record(path, shown(&s.value, x, d), false);
                Some(x)
            }
            Err(e) => {
                self.errors
                    .push(path, &s.referenced, e.to_string(), Some(expected_units(d)));
                None
            }
        }
    }

    /// `x`, read from `s`, if it lies inside its plausible range ([`plausible_range`]); else
    /// an error at its location.
    fn plausible(&mut self, s: &S<Scalar>, path: &str, d: Dimension, x: f64) -> Option<f64> {
        if let Some(r) = plausible_range(d, path)
            && !r.contains(x)
        {
            self.errors.push(
                path,
                &s.referenced,
                format!(
                    "{} is outside the range guideway analyses ({}, bounds included)",
                    crate::sanitize::excerpt(&s.value.to_string(), 40),
                    r.range
                ),
                Some(format!("{} {}", r.what, r.range)),
            );
            return None;
        }
        Some(x)
    }

    /// A quantity that must be > 0 and inside its plausible range ([`plausible_range`]).
    fn positive(&mut self, s: &S<Scalar>, path: &str, d: Dimension) -> Option<f64> {
        let x = self.quantity(s, path, d)?;
        if x > 0.0 {
            self.plausible(s, path, d, x)
        } else {
            self.errors.push(
                path,
                &s.referenced,
                format!("must be > 0 {} (got {})", d.base_unit(), s.value),
                Some(format!("a positive value, {}", expected_units(d))),
            );
            None
        }
    }

    /// A one-line name or title of at most `max` characters (see [`crate::sanitize`]): no
    /// control or bidirectional formatting characters, which would reach terminals and reports.
    fn text(&mut self, s: &S<String>, path: &str, max: usize, multiline: bool) -> String {
        if let Some(why) = crate::sanitize::text_problem(&s.value, max, multiline) {
            self.errors.push(
                path,
                &s.referenced,
                format!("the text {why}"),
                Some(if multiline {
                    format!("text of at most {max} characters without control characters other than newline and tab")
                } else {
                    format!("one line of at most {max} characters without control characters")
                }),
            );
        }
        s.value.clone()
    }

    fn count(&mut self, s: &S<Scalar>, path: &str, min: usize, max: usize) -> Option<usize> {
        let ok = match &s.value {
            Scalar::Number(x) if x.fract() == 0.0 && *x >= min as f64 && *x <= max as f64 => {
                Some(*x as usize)
            }
            _ => None,
        };
        self.locations
            .push((path.to_string(), s.referenced.line(), s.referenced.column()));
        if ok.is_none() {
            self.errors.push(
                path,
                &s.referenced,
                format!("`{}` is not a whole number from {min} to {max}", s.value),
                Some(format!("a whole number from {min} to {max}")),
            );
        } else {
            self.record(path, s.value.to_string(), false);
        }
        ok
    }

    fn design(&mut self, raw: RawDesign) -> Option<Design> {
        let project = self.project(raw.project);
        let document = self.document(raw.document.as_ref());
        let bridge = self.bridge(&raw.bridge);
        self.table_6_4 = bridge.as_ref().map(|(b, ..)| {
            (
                Structure::of_line_beam(b.beam.spans.len()),
                b.beam.longest_span(),
            )
        });
        let trains = self.trains(raw.train.as_ref(), raw.trains.as_ref(), &raw.bridge);
        let (design_speed, sweep) = self.speeds(&raw.speeds);
        let solver = self.analysis(raw.analysis.as_ref());
        let rules = raw.rules.as_ref().map(|r| {
            self.record("rules", r.value.clone(), false);
            r.value.clone()
        });
        let (bridge, modes, points) = bridge?;
        let measurements = self.measurements(raw.measurements.as_ref(), &points);
        if rules.is_none() {
            self.record("rules", "(none: pass --rules)".into(), true);
        }
        Some(Design {
            project,
            bridge,
            modes,
            points,
            trains: trains?,
            design_speed: design_speed?,
            sweep: sweep?,
            rules,
            solver: solver?,
            measurements: measurements?,
            document,
            inputs: std::mem::take(&mut self.inputs),
            locations: std::mem::take(&mut self.locations),
            file: String::new(),
        })
    }

    /// One line of document-control text (a name, a number, a date as written), checked as
    /// names are; "" when absent.
    fn line(&mut self, s: Option<&S<Scalar>>, path: &str) -> String {
        let Some(s) = s else {
            return String::new();
        };
        let text = S::new(s.value.to_string(), s.referenced, s.defined);
        self.text(&text, path, crate::sanitize::MAX_NAME_CHARS, false)
    }

    fn line_str(&mut self, s: Option<&S<String>>, path: &str, max: usize) -> String {
        s.map(|s| self.text(s, path, max, false))
            .unwrap_or_default()
    }

    fn document(&mut self, d: Option<&S<RawDocument>>) -> super::DocumentControl {
        use crate::sanitize::{MAX_NAME_CHARS, MAX_TITLE_CHARS};
        let Some(d) = d else {
            return super::DocumentControl::default();
        };
        let d = &d.value;
        let sign = |me: &mut Self, s: Option<&S<RawSignature>>, role: &str| {
            let Some(s) = s else {
                return super::Signature::default();
            };
            super::Signature {
                name: me.line_str(
                    s.value.name.as_ref(),
                    &format!("document.{role}.name"),
                    MAX_NAME_CHARS,
                ),
                date: me.line(s.value.date.as_ref(), &format!("document.{role}.date")),
            }
        };
        let prepared = sign(self, d.prepared.as_ref(), "prepared");
        let checked = sign(self, d.checked.as_ref(), "checked");
        let approved = sign(self, d.approved.as_ref(), "approved");
        let history = d
            .history
            .as_ref()
            .map(|h| {
                h.value
                    .iter()
                    .enumerate()
                    .map(|(i, r)| super::Revision {
                        revision: self.line(
                            Some(&r.value.revision),
                            &format!("document.history[{i}].revision"),
                        ),
                        date: self.line(
                            r.value.date.as_ref(),
                            &format!("document.history[{i}].date"),
                        ),
                        description: self.line_str(
                            r.value.description.as_ref(),
                            &format!("document.history[{i}].description"),
                            MAX_TITLE_CHARS,
                        ),
                    })
                    .collect()
            })
            .unwrap_or_default();
        super::DocumentControl {
            number: self.line(d.number.as_ref(), "document.number"),
            revision: self.line(d.revision.as_ref(), "document.revision"),
            client: self.line_str(d.client.as_ref(), "document.client", MAX_TITLE_CHARS),
            structure: self.line_str(d.structure.as_ref(), "document.structure", MAX_NAME_CHARS),
            stage: self.line_str(d.stage.as_ref(), "document.stage", MAX_NAME_CHARS),
            prepared,
            checked,
            approved,
            history,
        }
    }

    fn project(&mut self, p: Option<RawProject>) -> Project {
        let p = p.unwrap_or(RawProject {
            name: None,
            id: None,
            description: None,
            engineer: None,
        });
        use crate::sanitize::{MAX_NAME_CHARS, MAX_TEXT_CHARS};
        let name = match p.name {
            Some(n) => {
                let name = self.text(&n, "project.name", MAX_NAME_CHARS, false);
                self.record("project.name", name.clone(), false);
                name
            }
            None => {
                self.record("project.name", "Unnamed design".into(), true);
                "Unnamed design".into()
            }
        };
        Project {
            name,
            id: p
                .id
                .map(|s| self.text(&s, "project.id", MAX_NAME_CHARS, false)),
            description: p
                .description
                .map(|s| self.text(&s, "project.description", MAX_TEXT_CHARS, true)),
            engineer: p
                .engineer
                .map(|s| self.text(&s, "project.engineer", MAX_NAME_CHARS, false)),
        }
    }

    fn speeds(&mut self, s: &S<RawSpeeds>) -> (Option<f64>, Option<Sweep>) {
        let design = self.positive(&s.value.design, "speeds.design", Dimension::Speed);
        let sweep = match &s.value.sweep {
            Some(sw) => {
                let from = self.positive(&sw.value.from, "speeds.sweep.from", Dimension::Speed);
                let to = self.positive(&sw.value.to, "speeds.sweep.to", Dimension::Speed);
                let step = self.positive(&sw.value.step, "speeds.sweep.step", Dimension::Speed);
                match (from, to, step) {
                    (Some(from), Some(to), Some(step)) => {
                        if from > to {
                            self.errors.push(
                                "speeds.sweep.from",
                                &sw.value.from.referenced,
                                format!(
                                    "the sweep starts at {} km/h, above its end {} km/h",
                                    format_sig(units::ms_to_kmh(from), 5),
                                    format_sig(units::ms_to_kmh(to), 5)
                                ),
                                Some("from <= to".into()),
                            );
                            None
                        } else if (Sweep { from, to, step }).count() > MAX_SWEEP_SPEEDS {
                            // Counted as the analysis makes them: the grid and an end that
                            // falls off it, so 20 000 is the limit however the end falls.
                            let count = Sweep { from, to, step }.count();
                            self.errors.push(
                                "speeds.sweep.step",
                                &sw.value.step.referenced,
                                format!(
                                    "a step of {} km/h gives {} speeds, more than the {MAX_SWEEP_SPEEDS} allowed (it would run for hours)",
                                    format_sig(units::ms_to_kmh(step), 4),
                                    if count == usize::MAX { "billions of".to_string() } else { count.to_string() },
                                ),
                                Some(format!(
                                    "a step of at least {} km/h for this range (at most {MAX_SWEEP_SPEEDS} speeds, both ends included)",
                                    units::format_limit(
                                        units::ms_to_kmh((to - from) / (MAX_SWEEP_SPEEDS - 1) as f64),
                                        true
                                    )
                                )),
                            );
                            None
                        } else {
                            Some(Sweep { from, to, step })
                        }
                    }
                    _ => None,
                }
            }
            None => design.map(|v| {
                // Default: 10 km/h up to 1.2 times the design speed (EN 1991-2 6.4.6.2 asks for
                // 1.2 × the line speed) in 5 km/h steps.
                let to = 1.2 * v;
                let sw = Sweep {
                    from: units::kmh_to_ms(10.0).min(to),
                    to,
                    step: units::kmh_to_ms(5.0),
                };
                self.record(
                    "speeds.sweep",
                    format!(
                        "from 10 km/h to {} km/h (1.2 × design) step 5 km/h",
                        format_sig(units::ms_to_kmh(to), 5)
                    ),
                    true,
                );
                sw
            }),
        };
        (design, sweep)
    }

    fn analysis(&mut self, a: Option<&S<RawAnalysis>>) -> Option<dynamics::SolverOptions> {
        let mut o = dynamics::SolverOptions::default();
        let Some(a) = a else {
            self.record(
                "analysis",
                format!(
                    "automatic time step: {} samples per period of the highest mode and {} of the highest mode at or below max({} Hz, 1.5 f1, f3); {} periods of mode 1 of free vibration after the train",
                    format_sig(o.samples_per_period, 3),
                    format_sig(o.band_samples_per_period, 3),
                    format_sig(o.band_frequency, 3),
                    format_sig(o.free_vibration_periods, 3)
                ),
                true,
            );
            return Some(o);
        };
        let a = &a.value;
        if let Some(dt) = &a.time_step {
            let v = self.positive(dt, "analysis.time_step", Dimension::Time)?;
            if v < MIN_TIME_STEP {
                self.errors.push(
                    "analysis.time_step",
                    &dt.referenced,
                    format!("a time step of {} s would run for hours", format_sig(v, 3)),
                    Some(format!(
                        "at least {MIN_TIME_STEP} s, or leave it out for the automatic step"
                    )),
                );
                return None;
            }
            o.time_step = Some(v);
        }
        if let Some(s) = &a.samples_per_period {
            let v = self.count(s, "analysis.samples_per_period", 4, 10_000)?;
            o.samples_per_period = v as f64;
        }
        if let Some(s) = &a.free_vibration_periods {
            let v = self.quantity(s, "analysis.free_vibration_periods", Dimension::Ratio)?;
            if !(0.0..=1000.0).contains(&v) {
                self.errors.push(
                    "analysis.free_vibration_periods",
                    &s.referenced,
                    format!("must be from 0 to 1000 (got {})", s.value),
                    Some("a number of periods of mode 1, such as 5".into()),
                );
                return None;
            }
            o.free_vibration_periods = v;
        }
        Some(o)
    }
}

/// How an input is shown in the report: as written when it had a unit, else with the base unit.
fn shown(s: &Scalar, si: f64, d: Dimension) -> String {
    match s {
        Scalar::Text(t) => t.trim().to_string(),
        Scalar::Number(_) => format!("{} {}", format_sig(si, 6), d.base_unit()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A one-span design with the given `speeds:` sweep line.
    fn with_sweep(sweep: &str) -> Result<Design, InputError> {
        parse_design(
            "d.yaml",
            &format!(
                "bridge:\n  spans: [25 m]\n  mass: 18 t/m\n  f1: 2.09 Hz\ntrain:\n  forces:\n    - {{offset: 0 m, load: 690 kN}}\nspeeds:\n  design: 505 km/h\n  sweep: {sweep}\n"
            ),
        )
    }

    // Issue 29, item 2: the limit counts the speeds the analysis runs, the grid and an end
    // that falls off it, so 20 000 is accepted and 20 001 refused however the end falls.
    #[test]
    fn a_sweep_of_20000_speeds_is_accepted_and_20001_refused_however_the_end_falls() {
        let cases = [
            // (sweep, speeds it gives)
            (
                "{from: 100 km/h, to: 1099.95 km/h, step: 0.05 km/h}",
                20_000,
            ), // end on the grid
            ("{from: 100 km/h, to: 1100 km/h, step: 0.05 km/h}", 20_001),
            (
                "{from: 1000 km/h, to: 1499.9625 km/h, step: 0.025 km/h}",
                20_000,
            ), // end off it
            (
                "{from: 1000 km/h, to: 1499.999 km/h, step: 0.025 km/h}",
                20_001,
            ),
        ];
        for (sweep, n) in cases {
            match with_sweep(sweep) {
                Ok(d) => {
                    assert_eq!(n, MAX_SWEEP_SPEEDS, "{sweep} was accepted");
                    assert_eq!(d.sweep.count(), n, "{sweep}");
                    assert_eq!(d.sweep.speeds().len(), n, "{sweep}");
                }
                Err(e) => {
                    assert!(n > MAX_SWEEP_SPEEDS, "{sweep}: {e}");
                    let s = e.to_string();
                    assert!(s.starts_with("d.yaml:10:"), "{s}");
                    assert!(s.contains("speeds.sweep.step"), "{s}");
                    assert!(s.contains(&format!("gives {n} speeds")), "{s}");
                }
            }
        }
    }

    // Issue 29, item 1: a bound is inclusive in the unit the user wrote (1500 km/h converts
    // to 416.6666666666667 m/s, above 1500 / 3.6), and the hint reads as a sentence.
    #[test]
    fn every_bound_is_inclusive_in_its_own_unit() {
        let d = with_sweep("{from: 1000 km/h, to: 1500 km/h, step: 5 km/h}").unwrap();
        assert_eq!(d.sweep.to, units::kmh_to_ms(1500.0));
        let e = with_sweep("{from: 1000 km/h, to: 1500.001 km/h, step: 5 km/h}")
            .unwrap_err()
            .to_string();
        assert!(e.contains("speeds.sweep.to"), "{e}");
        assert!(e.contains("expected: a value up to 1500 km/h"), "{e}");
        for (d, path, low, high) in [
            (Dimension::Length, "bridge.spans[0]", "500 mm", "1 km"),
            (
                Dimension::Length,
                "train.forces[1].offset",
                "0 m",
                "10000 m",
            ),
            (Dimension::Force, "train.car_load", "1 N", "100 MN"),
            (Dimension::Mass, "train.car_mass", "1 kg", "10000 t"),
            (
                Dimension::MassPerLength,
                "bridge.mass",
                "1 kg/m",
                "1000 t/m",
            ),
            (
                Dimension::BendingStiffness,
                "bridge.ei",
                "1 N*m^2",
                "1e7 GN*m^2",
            ),
            (Dimension::Speed, "speeds.design", "1 m/s", "1500 km/h"),
            (Dimension::Frequency, "bridge.f1", "0.1 Hz", "1000 Hz"),
        ] {
            let r = plausible_range(d, path).unwrap();
            for bound in [low, high] {
                let x = units::parse_quantity(bound, d).unwrap();
                assert!(r.contains(x), "{path}: {bound}");
            }
            let above = units::parse_quantity(high, d).unwrap() * (1.0 + 1e-9);
            assert!(!r.contains(above), "{path}: above {high}");
            assert!(r.range.starts_with("up to ") || r.range.starts_with("from "));
        }
    }
}
