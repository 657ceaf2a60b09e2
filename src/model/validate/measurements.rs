//! The `measurements:` section: measured f1, damping and peaks at given speeds, with the
//! history files they name, and the band of measured / computed ratios taken as agreement.

use super::*;

impl Validator<'_> {
    pub(super) fn measurements(
        &mut self,
        m: Option<&S<RawMeasurements>>,
        points: &[EvalPoint],
    ) -> Option<Measurements> {
        let Some(m) = m else {
            return Some(Measurements::default());
        };
        let m = &m.value;
        let mut out = Measurements::default();
        let value = |v: &mut Self, s: &S<ScalarOr<RawMeasuredValue>>, path: &str, d| {
            let (val, source) = match &s.value {
                ScalarOr::Scalar(sc) => (S::new(sc.clone(), s.referenced, s.defined), None),
                ScalarOr::Map(rv) => (
                    rv.value.clone(),
                    rv.source.as_ref().map(|x| x.value.clone()),
                ),
            };
            let x = if d == Dimension::Ratio {
                v.quantity(&val, path, d)
            } else {
                v.positive(&val, path, d)
            }?;
            Some(Measured { value: x, source })
        };
        if let Some(f) = &m.f1 {
            out.f1 = Some(value(self, f, "measurements.f1", Dimension::Frequency)?);
        }
        if let Some(d) = &m.damping {
            let z = value(self, d, "measurements.damping", Dimension::Ratio)?;
            if !(0.0..1.0).contains(&z.value) {
                self.errors.push(
                    "measurements.damping",
                    &d.referenced,
                    "damping ratio must be >= 0 % and < 100 %",
                    Some("a ratio such as `1.5 %`".into()),
                );
                return None;
            }
            out.damping = Some(z);
        }
        if let Some(peaks) = &m.peaks {
            for (i, p) in peaks.value.iter().enumerate() {
                let path = format!("measurements.peaks[{i}]");
                let p = &p.value;
                let speed = self.positive(&p.speed, &format!("{path}.speed"), Dimension::Speed)?;
                let point = match &p.point {
                    None => 0,
                    Some(s) => self.count(s, &format!("{path}.point"), 1, points.len())? - 1,
                };
                let deflection = match &p.deflection {
                    Some(d) => {
                        Some(self.positive(d, &format!("{path}.deflection"), Dimension::Length)?)
                    }
                    None => None,
                };
                let acceleration = match &p.acceleration {
                    Some(a) => Some(self.positive(
                        a,
                        &format!("{path}.acceleration"),
                        Dimension::Acceleration,
                    )?),
                    None => None,
                };
                out.peaks.push(MeasuredPeak {
                    speed,
                    point,
                    deflection,
                    acceleration,
                    source: p.source.as_ref().map(|s| s.value.clone()),
                    history: p.history.as_ref().map(|s| {
                        // Where the file is named, for errors found when it is read.
                        self.locations.push((
                            format!("{path}.history"),
                            s.referenced.line(),
                            s.referenced.column(),
                        ));
                        s.value.clone()
                    }),
                });
            }
        }
        if let Some(b) = &m.ratio_band {
            let low = self.positive(
                &b.value.low,
                "measurements.ratio_band.low",
                Dimension::Ratio,
            )?;
            let high = self.positive(
                &b.value.high,
                "measurements.ratio_band.high",
                Dimension::Ratio,
            )?;
            // A band of agreement holds 1 (measured equal to computed) and is not empty.
            if !(low <= 1.0 && high >= 1.0 && low < high) {
                self.errors.push(
                    "measurements.ratio_band",
                    &b.referenced,
                    format!(
                        "the band must hold 1 with low < high (got low = {low}, high = {high})"
                    ),
                    Some("a band such as `{low: 0.8, high: 1.25}`".into()),
                );
                return None;
            }
            out.ratio_band = Some((low, high));
        }
        Some(out)
    }
}
