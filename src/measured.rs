//! Measured against computed: the rules' frequency checks re-run with a measured f1, and the
//! measured peak deflections and accelerations set beside the computed ones at the same speed,
//! each ratio flagged when it lies outside the design's band of agreement.
//! Pure computation on an analysed design.

use crate::analysis::Analysis;
use crate::model::Design;
use crate::rules::evaluate::frequency::F1_QUANTITY;
use crate::rules::{CheckKind, Finding, RuleSet, WorkingLine, evaluate};
use crate::units::{format_sig, ms_to_kmh};
use serde::{Deserialize, Serialize};

/// One measured peak beside the computed one.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PeakComparison {
    pub speed_kmh: f64,
    pub point: String,
    pub x_m: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub measured_deflection_mm: Option<f64>,
    pub computed_deflection_mm: f64,
    /// measured / computed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deflection_ratio: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub measured_acceleration_m_s2: Option<f64>,
    pub computed_acceleration_m_s2: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acceleration_ratio: Option<f64>,
    /// The train whose computed peak is shown (the envelope over trains).
    pub train: String,
    /// A ratio (deflection or acceleration) lies outside the design's band of agreement
    /// (`measurements.ratio_band`, default 0.8 to 1.25).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub outside_band: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// The measured f1 beside the computed one (mode 1 of the analysis), banded like the peaks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct F1Comparison {
    pub measured_hz: f64,
    pub computed_hz: f64,
    /// measured / computed.
    pub ratio: f64,
    /// The ratio lies outside the design's band of agreement.
    pub outside_band: bool,
}

/// The measured f1 against the computed one, when the design gives a measured f1.
pub fn compare_f1(design: &Design, a: &Analysis) -> Option<F1Comparison> {
    let m = design.measurements.f1.as_ref()?;
    let computed = a.derived.f1_hz;
    let ratio = m.value / computed;
    let (low, high) = design.measurements.band();
    Some(F1Comparison {
        measured_hz: m.value,
        computed_hz: computed,
        ratio,
        outside_band: !(low..=high).contains(&ratio),
    })
}

/// The speeds at which measurements were taken, m/s: the analysis must include them.
pub fn measured_speeds(design: &Design) -> Vec<f64> {
    design.measurements.peaks.iter().map(|p| p.speed).collect()
}

/// Measured peaks beside the computed envelope over trains at the nearest analysed speed.
pub fn compare_peaks(design: &Design, a: &Analysis) -> Vec<PeakComparison> {
    design
        .measurements
        .peaks
        .iter()
        .filter_map(|m| {
            let i = crate::analysis::nearest_speed(&a.speeds, m.speed)?;
            let p = &design.points[m.point];
            let (td, w) = a.envelope(i, m.point, |r| r.max_deflection);
            let (_, acc) = a.envelope(i, m.point, |r| r.max_acceleration);
            let (low, high) = design.measurements.band();
            let outside = |r: Option<f64>| r.is_some_and(|r| !(low..=high).contains(&r));
            let deflection_ratio = m.deflection.map(|d| d / w);
            let acceleration_ratio = m.acceleration.map(|x| x / acc);
            Some(PeakComparison {
                outside_band: outside(deflection_ratio) || outside(acceleration_ratio),
                speed_kmh: crate::units::tidy(ms_to_kmh(a.speeds[i])),
                point: p.label.clone(),
                x_m: p.x,
                measured_deflection_mm: m.deflection.map(|d| d * 1e3),
                computed_deflection_mm: w * 1e3,
                deflection_ratio,
                measured_acceleration_m_s2: m.acceleration,
                computed_acceleration_m_s2: acc,
                acceleration_ratio,
                train: a.trains[td].name.clone(),
                source: m.source.clone(),
            })
        })
        .collect()
}

/// The rules' frequency checks (minimum f1, frequency ratio, critical speed) evaluated with the
/// measured f1 instead of the computed one. Codes get the suffix `-MEASURED`.
pub fn measured_frequency_findings(rules: &RuleSet, design: &Design, a: &Analysis) -> Vec<Finding> {
    let Some(m) = &design.measurements.f1 else {
        return vec![];
    };
    let checks: Vec<_> = rules
        .checks
        .iter()
        .filter(|c| {
            matches!(
                c.kind,
                CheckKind::MinFirstFrequency { .. }
                    | CheckKind::MaxFrequencyRatio { .. }
                    | CheckKind::CriticalSpeedMargin { .. }
            )
        })
        .map(|c| {
            let mut c = c.clone();
            c.code = format!("{}-MEASURED", c.code);
            c.title = format!(
                "{} (measured f1 = {} Hz{})",
                c.title,
                format_sig(m.value, 4),
                m.source
                    .as_ref()
                    .map(|s| format!(", {s}"))
                    .unwrap_or_default()
            );
            c
        })
        .collect();
    if checks.is_empty() {
        return vec![];
    }
    let subset = RuleSet {
        checks,
        ..rules.clone()
    };
    let measured = Analysis {
        derived: a.derived.with_f1(m.value),
        ..a.clone()
    };
    let mut findings = evaluate(&subset, design, &measured).findings;
    // The working states f1 as the analysis' mode 1; here it is the measured value, which is
    // said, and set beside the computed f1 in the band the measured peaks are read in.
    let lines = measured_f1_lines(design, a);
    for f in &mut findings {
        if let Some(k) = f.working.iter().position(|w| w.quantity == F1_QUANTITY) {
            f.working.splice(k..=k, lines.iter().cloned());
        }
    }
    findings
}

/// The working lines of a measured f1: its value and source, and its ratio to the computed f1
/// against the band of agreement.
fn measured_f1_lines(design: &Design, a: &Analysis) -> Vec<WorkingLine> {
    let (Some(m), Some(c)) = (&design.measurements.f1, compare_f1(design, a)) else {
        return vec![];
    };
    let (low, high) = design.measurements.band();
    let hz = |v: f64| format!("{} Hz", format_sig(v, 4));
    vec![
        WorkingLine::new(
            F1_QUANTITY,
            &match &m.source {
                Some(s) => format!("f1, measured ({s})"),
                None => "f1, measured".to_string(),
            },
            String::new(),
            hz(c.measured_hz),
        ),
        WorkingLine::new(
            "measured against computed f1",
            &format!(
                "f1,measured / f1,computed (mode 1 of the analysis); agreement: {} to {}",
                format_sig(low, 4),
                format_sig(high, 4)
            ),
            format!("{} / {}", hz(c.measured_hz), hz(c.computed_hz)),
            format!(
                "{}{}",
                format_sig(c.ratio, 3),
                if c.outside_band {
                    ", outside the band"
                } else {
                    ", inside the band"
                }
            ),
        ),
    ]
}
