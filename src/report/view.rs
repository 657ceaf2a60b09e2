//! The report view model: everything a report shows, already shaped for display, in plain
//! types. It only re-shapes results; it computes no physics and knows no engine types.
//!
//! Numbers that both the HTML and the PDF print are carried as display strings beside the raw
//! `f64` (the raw value drives plots and bars, the string is what a reader sees), so both
//! renderings agree digit for digit. A check's value, limit and utilization are made with
//! `units::format_value`, `units::format_limit` (four significant digits, in the strict
//! direction) and `units::format_utilization`, the functions the text and Markdown outputs
//! use too; other numbers with [`fmt_fixed`] (fixed decimals) and `units::format_sig`.
//! Display strings keep a number and its unit on one line (a no-break space between them).
//!
//! The view serializes to JSON and back, so tests can render a stored view of a real run
//! (`tests/fixtures/report/`).

use crate::rules::Status;
use serde::{Deserialize, Serialize};

/// A [`Status`] in the view as the reports print it, "PASS", "FAIL" or "INFO": the strings
/// the templates (ours and a user's) compare with.
mod label {
    use super::Status;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(s: &Status, ser: S) -> Result<S::Ok, S::Error> {
        ser.serialize_str(s.label())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(de: D) -> Result<Status, D::Error> {
        let text = String::deserialize(de)?;
        [Status::Pass, Status::Fail, Status::Info]
            .into_iter()
            .find(|s| s.label() == text)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown status `{text}`")))
    }
}

/// Everything one report shows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReportView {
    /// Title block and verdict.
    pub cover: Cover,
    /// One row per check, in rule-file order.
    pub checks: Vec<CheckRow>,
    /// Natural frequencies, critical speed and frequency ratios.
    pub derived: Derived,
    /// Raw series for every figure (drawn by `report::plots`).
    pub plots: PlotData,
    /// Measured peaks beside the computed ones, one row per measured quantity (empty without
    /// measurements).
    #[serde(default)]
    pub measured: Vec<MeasuredRow>,
    /// The comment on the measured ratios: the band of agreement, and what a ratio outside it
    /// means (empty without measured peaks).
    #[serde(default)]
    pub measured_note: String,
    /// The design file as interpreted: one row per value.
    pub inputs: Vec<InputRow>,
    /// Method and assumptions: one row per topic.
    pub method: Vec<TextRow>,
    /// The assumptions a checker must know to read the verdict (mass bounds, track
    /// irregularity, National Annex, Figure 6.10 on continuous beams, derived values, what
    /// "train length" means): one row per topic, in a section of their own.
    #[serde(default)]
    pub assumptions: Vec<TextRow>,
    /// Where the report came from.
    pub provenance: Provenance,
    /// The results tables: maxima per train, the envelope at the named speeds and at every
    /// swept speed (also written as the workbook).
    #[serde(default)]
    pub tables: ResultTables,
    /// The row of girders: end rotations and joint kinks (absent for a single girder).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub row: Option<RowView>,
    /// The EN 1991-2:2003 6.4.6.5(3) comparison along the deck, when a check made it.
    #[serde(default)]
    pub load_effects: Option<LoadEffectsView>,
    /// The envelope along the deck (acceleration, moment, shear figures and the maxima),
    /// when the analysis computed it.
    #[serde(default)]
    pub deck: Option<DeckView>,
    // ---- model sketch and axle diagrams (added fields; older views lack them)
    /// The model as analysed: spans, supports, evaluation points, section properties per
    /// span, girders and joints of a row.
    #[serde(default)]
    pub model: Option<ModelSketch>,
    /// One axle diagram per train, in design order.
    #[serde(default)]
    pub axles: Vec<AxleDiagram>,
}

/// The beam as the analysis models it, for the model sketch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelSketch {
    /// Every span of every girder, in order along the bridge.
    pub spans: Vec<SketchSpan>,
    /// Support positions, m from the start of the bridge (the first girder's left end).
    pub supports_m: Vec<f64>,
    /// The evaluation points.
    pub points: Vec<SketchPoint>,
    /// The girders of a row (empty for a single girder).
    pub girders: Vec<SketchGirder>,
    /// The joints between girders, m (empty for a single girder).
    pub joints_m: Vec<f64>,
    /// What the support symbols mean, as displayed.
    pub supports_note: String,
}

/// One span of the sketch with its section properties.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SketchSpan {
    /// "span 1" (or "girder 2, span 1" in a row).
    pub label: String,
    /// Left support, m.
    pub start_m: f64,
    pub length_m: f64,
    /// The length as displayed, with its unit: "25 m".
    pub length_text: String,
    /// EI as displayed, with its unit: "1.234 × 10¹¹ N·m²".
    pub ei_text: String,
    /// Mass per length as displayed, with its unit: "18 000 kg/m".
    pub mass_text: String,
    /// EI was derived from the given f1, not given.
    pub ei_derived: bool,
}

/// An evaluation point of the sketch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SketchPoint {
    pub label: String,
    pub x_m: f64,
}

/// A girder of a row in the sketch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SketchGirder {
    /// "girder 1".
    pub label: String,
    pub start_m: f64,
    pub length_m: f64,
}

/// The loads of one train for its axle diagram: positions behind the head and magnitudes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AxleDiagram {
    /// Train name (user text).
    pub train: String,
    /// Concentrated forces: distance behind the head, m, and force, kN (downward positive).
    pub forces: Vec<AxleForce>,
    /// Uniform patches: from, length (m) and intensity (kN/m).
    pub patches: Vec<AxlePatch>,
    /// The train's length, m (first to last load).
    pub length_m: f64,
    /// One line about the train, as displayed: "26 forces, 170 kN to 195 kN, 4 420 kN in all,
    /// 386.5 m long".
    pub summary: String,
}

/// One concentrated force of an axle diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AxleForce {
    pub offset_m: f64,
    pub force_kn: f64,
}

/// One uniform patch of an axle diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AxlePatch {
    pub offset_m: f64,
    pub length_m: f64,
    pub intensity_kn_m: f64,
}

/// The results tables. Each covers the quantities swept at every evaluation point: DAF, peak
/// dynamic deflection and peak acceleration.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ResultTables {
    /// One row per train, in design order: the largest value of each quantity over every
    /// speed and point, with its speed and point.
    pub trains: Vec<TrainMaxima>,
    /// The envelope over trains and points at the design speed, 1.2 × the design speed and
    /// every predicted resonance speed inside the sweep, ascending by speed.
    pub key_speeds: Vec<SpeedRow>,
    /// The envelope over trains and points at every analysed speed, ascending.
    pub speeds: Vec<SpeedRow>,
}

/// The maxima of one train.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainMaxima {
    /// Train name (user text).
    pub train: String,
    /// Largest DAF.
    pub daf: Option<TablePeak>,
    /// Largest peak |dynamic deflection|, mm.
    pub deflection_mm: Option<TablePeak>,
    /// Largest peak |acceleration|, m/s².
    pub acceleration_m_s2: Option<TablePeak>,
}

/// One row of a per-speed table: the envelope over trains and points at one speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedRow {
    /// Why this speed is listed, e.g. "design speed" or "resonance: mode 1, car length
    /// 24.768 m, j = 1"; empty in the full per-speed table.
    pub label: String,
    /// The speed named, km/h.
    pub speed_kmh: f64,
    /// The speed named as displayed, km/h (no unit).
    pub speed_text: String,
    /// The analysed speed nearest to it, km/h (the values are at this speed); `None` when the
    /// speed lies outside the swept range.
    pub analysed_kmh: Option<f64>,
    /// The analysed speed as displayed, km/h (no unit), or "outside the sweep".
    pub analysed_text: String,
    /// Largest DAF at this speed.
    pub daf: Option<TablePeak>,
    /// Largest peak |dynamic deflection| at this speed, mm.
    pub deflection_mm: Option<TablePeak>,
    /// Largest peak |acceleration| at this speed, m/s².
    pub acceleration_m_s2: Option<TablePeak>,
}

/// A largest value in a results table, with where it occurs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TablePeak {
    /// The value in the column's unit.
    pub value: f64,
    /// The value as displayed (no unit).
    pub text: String,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Speed as displayed, km/h (no unit).
    pub speed_text: String,
    /// Evaluation point label.
    pub point: String,
    /// Train name (user text).
    pub train: String,
}

/// The row of girders as the report shows it: the sketch, the kink against speed at every
/// joint, the governing joint, a table per girder.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RowView {
    /// One sentence naming the governing joint with its kink, speed and head position.
    pub summary: String,
    /// 1-based number of the governing joint.
    pub governing_joint: Option<usize>,
    pub girders: Vec<RowGirder>,
    pub joints: Vec<RowJoint>,
    /// Speeds of the joints' `kink_mrad`, km/h.
    pub speeds_kmh: Vec<f64>,
    pub design_speed_kmh: f64,
}

/// One girder: where it lies and its table of peaks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RowGirder {
    /// "Girder 1".
    pub label: String,
    /// "2 × 25 m continuous, f1 = 6.77 Hz, from x = 0 m".
    pub description: String,
    pub start_m: f64,
    pub length_m: f64,
    /// Support positions, m from the start of the row.
    pub supports_m: Vec<f64>,
    pub lines: Vec<RowLine>,
}

/// One line of a girder's or the joints' table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RowLine {
    /// "rotation, left end (x = 0 m)", "deflection, span 1 mid", "joint 1 (girder 1 | girder 2)".
    pub what: String,
    pub unit: String,
    pub peak_text: String,
    pub static_text: String,
    pub daf_text: String,
    pub speed_text: String,
    pub head_text: String,
}

/// One joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RowJoint {
    /// "J1".
    pub label: String,
    /// Position, m from the start of the row.
    pub x_m: f64,
    pub governing: bool,
    pub line: RowLine,
    /// Peak |kink| per speed of [`RowView::speeds_kmh`], mrad.
    pub kink_mrad: Vec<f64>,
}

/// The 6.4.6.5(3) comparison along the deck: the envelopes of the design bending moment and
/// shear with the trains' and the static side, the governing side per section, and the
/// maxima with their positions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoadEffectsView {
    /// The factors used, as displayed: "Φ3 = 1.19 for L_Φ = 24 m (Table 6.2 case 5.2), ...".
    pub factors_text: String,
    /// Section positions, m, ascending; every series below has one value per position.
    pub x_m: Vec<f64>,
    /// Bending moment, kN·m: the design effect, the trains' side and the static side, each
    /// sign.
    pub moment: EffectSeries,
    /// Shear, kN, likewise.
    pub shear: EffectSeries,
    /// The largest design effect of each sign of moment and shear, with where and which side.
    pub maxima: Vec<LoadEffectRow>,
}

/// One quantity of the comparison along the deck, in display units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EffectSeries {
    pub design_max: Vec<f64>,
    pub design_min: Vec<f64>,
    pub trains_max: Vec<f64>,
    pub trains_min: Vec<f64>,
    pub static_max: Vec<f64>,
    pub static_min: Vec<f64>,
    /// True where the trains govern the maximum (the minimum), one per position.
    pub trains_govern_max: Vec<bool>,
    pub trains_govern_min: Vec<bool>,
}

/// One maximum of the comparison, as displayed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoadEffectRow {
    /// "sagging moment", "hogging moment", "positive shear", "negative shear".
    pub effect: String,
    /// The design effect (no unit).
    pub design_text: String,
    /// "kN·m" or "kN".
    pub unit: String,
    /// The section, m (no unit).
    pub x_text: String,
    /// Which side governs: "trains (1 + φ'dyn + φ''/2)", "Φ × α LM71", "Φ × α SW/0".
    pub governs: String,
    /// The trains' side and the static side there (no unit).
    pub trains_text: String,
    pub static_text: String,
}

/// The envelope along the deck over every speed and train, in display units, with the
/// maxima of every quantity and where they occur.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DeckView {
    /// Positions, m, ascending (every span/20, each support once); every curve below has one
    /// value per position.
    pub x_m: Vec<f64>,
    /// Support positions, m.
    pub supports_m: Vec<f64>,
    /// Acceleration, m/s² (no crawl).
    pub acceleration: DeckCurves,
    /// Bending moment, kN·m, sagging positive.
    pub moment: DeckCurves,
    /// Shear, kN.
    pub shear: DeckCurves,
    /// One row per quantity (deflection, acceleration, moment, shear, rotation: the extreme
    /// of larger magnitude along the deck), then one per support for the reaction.
    pub maxima: Vec<DeckMaxRow>,
}

/// One quantity along the deck, display units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DeckCurves {
    /// Signed maximum and minimum over time, speeds and trains, one per position.
    pub max: Vec<f64>,
    pub min: Vec<f64>,
    /// The quasi-static crawl's signed maximum and minimum (empty for the acceleration).
    pub crawl_max: Vec<f64>,
    pub crawl_min: Vec<f64>,
    /// The governing extreme (larger magnitude along the deck): position, m, and value.
    pub governing_x_m: f64,
    pub governing_value: f64,
    /// "governing: 4.733 m/s² at x = 32 m", units kept on their line.
    pub governing_text: String,
}

/// One maximum of the envelope along the deck, as displayed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DeckMaxRow {
    /// "acceleration", "bending moment", "reaction, support 2", ...
    pub quantity: String,
    /// Signed value with its unit ("-3875 kN·m").
    pub value_text: String,
    /// Position, m (no unit).
    pub x_text: String,
    /// Span, 1-based (a support ends the span to its left).
    pub span_text: String,
    /// Speed, km/h (no unit).
    pub speed_text: String,
    /// Train name (user text).
    pub train: String,
    /// The crawl's extreme of the same sign there, with its unit (empty for acceleration).
    pub crawl_text: String,
}

/// Title block.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cover {
    /// Project name from the design file (user text, shown verbatim).
    pub project: String,
    /// Short bridge summary, e.g. "2 × 25 m continuous".
    pub bridge: String,
    /// Train name (user text).
    pub train: String,
    /// Rule set id, e.g. "shanghai-hsm".
    pub rules_id: String,
    /// Rule set title.
    pub rules_title: String,
    /// Rule set version.
    pub rules_version: String,
    /// Overall verdict: "PASS" or "FAIL".
    #[serde(with = "label")]
    pub status: Status,
    /// Report date, YYYY-MM-DD (see `report::report_date`).
    pub date: String,
    /// guideway version that made the report.
    pub guideway_version: String,
    /// The source revision that guideway was built from (see
    /// `format::document::source_revision`).
    #[serde(default)]
    pub source_revision: String,
    /// Rule set source, as the rules file gives it.
    #[serde(default)]
    pub rules_source: String,
    /// Rule set note (its caveats), when it has one.
    #[serde(default)]
    pub rules_note: Option<String>,
    /// What the rule set says it does not check (empty: it does not say).
    #[serde(default)]
    pub rules_not_checked: Vec<String>,
    /// Document control from the design's `document:` section; empty fields print as blanks.
    #[serde(default)]
    pub document: crate::model::DocumentControl,
    /// With several trains: the train of the governing check (the sweep-based check with the
    /// largest utilization that names a train), e.g. "HSLM-A3"; `None` with one train.
    #[serde(default)]
    pub governing_train: Option<String>,
    /// Which check that train governs, as displayed, e.g. "EN-ACC, utilization 10.12".
    #[serde(default)]
    pub governing_train_note: Option<String>,
}

/// One check in the summary table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CheckRow {
    /// Stable check code, e.g. "DAF-001".
    pub code: String,
    /// Check title.
    pub title: String,
    /// Clause or source citation.
    pub clause: String,
    /// Computed value, in `unit`.
    pub value: f64,
    /// Computed value as displayed (no unit).
    pub value_text: String,
    /// Limit, in `unit`.
    pub limit: f64,
    /// Limit as displayed, with its comparison, e.g. "≤ 1.20" or "≥ 6.17" (no unit).
    pub limit_text: String,
    /// Unit of value and limit as displayed, e.g. "Hz", "mm", "m/s²"; empty for ratios.
    pub unit: String,
    /// value/limit (or limit/value for a minimum); > 1 fails.
    pub utilization: f64,
    /// Utilization as displayed, e.g. "0.93".
    pub utilization_text: String,
    /// "PASS", "FAIL" or, for an informative check, "INFO" (never counted as a pass).
    #[serde(with = "label")]
    pub status: Status,
    /// An informative check: reported with its value and limit, never a pass or a fail.
    #[serde(default)]
    pub informative: bool,
    /// Governing case as text: span, point, speed, train; e.g.
    /// "span 1, x = 12.5 m, 505 km/h, High-speed maglev".
    pub governing: String,
    /// The working of the check, step by step, as displayed (empty in views stored before it
    /// was added).
    #[serde(default)]
    pub working: Vec<WorkingRow>,
}

/// One step of a check's working, as displayed: a number and its unit never split.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorkingRow {
    /// What the step finds, e.g. "required f1".
    pub quantity: String,
    /// The formula or where the value comes from, e.g. "f_req = k v / l".
    pub formula: String,
    /// The formula with the numbers substituted, with units (may be empty).
    pub substituted: String,
    /// The result with its unit (may be empty for a statement).
    pub result: String,
}

/// Derived quantities.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Derived {
    /// Natural frequencies, ascending.
    pub frequencies: Vec<FrequencyRow>,
    /// First natural frequency f1 in Hz.
    pub f1_hz: f64,
    /// f1 as displayed, with unit, e.g. "6.77 Hz".
    pub f1_text: String,
    /// The length l used in V_cr, eta and alpha, in m.
    pub length_m: f64,
    /// Which l was used, e.g. "l = 25 m (the longest span)".
    pub length_note: String,
    /// Design speed in km/h.
    pub design_speed_kmh: f64,
    /// Design speed as displayed, e.g. "505 km/h (140.3 m/s)".
    pub design_speed_text: String,
    /// Critical speed V_cr = 2 l f1, in km/h.
    pub critical_speed_kmh: f64,
    /// Critical speed in m/s.
    pub critical_speed_ms: f64,
    /// V_cr as displayed, e.g. "1219 km/h (338.5 m/s)".
    pub critical_speed_text: String,
    /// eta = v/(l f1) at the design speed.
    pub eta_design: f64,
    /// eta as displayed, e.g. "0.829".
    pub eta_text: String,
    /// alpha = v/(2 l f1) at the design speed.
    pub alpha_design: f64,
    /// alpha as displayed.
    pub alpha_text: String,
    /// The formulas, written out.
    pub formulas: Vec<FormulaRow>,
    /// Which modes the analysis includes and why there: the design's own selection, or the
    /// cut-off the rule set raised it to (printed where the modes are listed).
    #[serde(default)]
    pub modes_note: String,
}

/// One natural frequency.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrequencyRow {
    /// Mode number, 1-based.
    pub mode: u32,
    /// Frequency in Hz.
    pub frequency_hz: f64,
    /// Frequency as displayed (no unit), e.g. "6.77".
    pub frequency_text: String,
    /// Period as displayed in s (no unit), e.g. "0.148".
    pub period_text: String,
}

/// One formula with its value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FormulaRow {
    /// Quantity name, e.g. "Frequency ratio η".
    pub quantity: String,
    /// The formula as text, e.g. "η = v / (l f1) = 2 v / V_cr".
    pub formula: String,
    /// The value as displayed, with unit where it has one.
    pub value_text: String,
    /// Who defines it, e.g. "Ji et al. 2024".
    pub source: String,
}

/// Raw data for every figure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlotData {
    /// Per-speed peaks at every evaluation point.
    pub sweep: SweepPlot,
    /// Time histories at the governing speed, if kept.
    pub history: Option<HistoryPlot>,
    /// Resonance diagram input.
    pub resonance: ResonancePlot,
    /// First mode shapes.
    pub modes: ModeShapePlot,
    /// Measured deflection histories over the computed ones at the measured speeds (only
    /// for measured peaks that name a history file).
    #[serde(default)]
    pub measured_histories: Vec<MeasuredHistoryPlot>,
}

/// A measured deflection history over the computed one at the same speed and point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeasuredHistoryPlot {
    /// The measured speed, km/h.
    pub speed_kmh: f64,
    /// The speed as displayed, km/h (no unit).
    pub speed_text: String,
    /// The evaluation point's label.
    pub point_label: String,
    /// The train whose computed history is drawn.
    pub train: String,
    /// Computed time, s (t = 0 when the head enters the bridge).
    pub time_s: Vec<f64>,
    /// Computed deflection, mm (downward negative).
    pub deflection_mm: Vec<f64>,
    /// Measured time, s, shifted by `time_shift_s` so that its peak meets the computed peak.
    pub measured_time_s: Vec<f64>,
    /// Measured deflection, mm, in the computed sign convention (see `note`).
    pub measured_deflection_mm: Vec<f64>,
    /// Shift added to the record's own clock, s.
    pub time_shift_s: f64,
    /// The history file as written in the design file (user text).
    pub file: String,
    /// How the record was aligned, as displayed.
    pub note: String,
}

/// Speed sweep results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPlot {
    /// Speeds in km/h, ascending; every series below has one value per speed.
    pub speeds_kmh: Vec<f64>,
    /// One entry per evaluation point.
    pub points: Vec<PointSeries>,
    /// DAF limit: the DAF check's, if the rules have one.
    pub daf_limit: Option<f64>,
    /// Dynamic deflection limit in mm: the dynamic deflection check's limit, which is set by
    /// the span of its governing point (the same number the check compares against).
    pub deflection_limit_mm: Option<f64>,
    /// Deck acceleration limit in m/s²: the acceleration check's, if the rules have one.
    pub acceleration_limit_m_s2: Option<f64>,
    /// Design speed in km/h (marked on the speed plots).
    pub design_speed_kmh: f64,
    /// Governing case of the DAF check (ringed on the DAF plot), if there is one.
    pub daf_governing: Option<GoverningMark>,
    /// Governing case of the dynamic deflection check, if there is one.
    pub deflection_governing: Option<GoverningMark>,
    /// Governing case of the acceleration check, if there is one.
    pub acceleration_governing: Option<GoverningMark>,
    /// l in m for the secondary eta axis (eta = v / (l f1)).
    pub eta_length_m: f64,
    /// f1 in Hz for the secondary eta axis.
    pub eta_f1_hz: f64,
    /// With several trains: the per-train DAF curves at the governing point.
    #[serde(default)]
    pub daf_trains: Option<TrainCurves>,
    /// With several trains: the per-train dynamic deflection curves (mm) at the governing point.
    #[serde(default)]
    pub deflection_trains: Option<TrainCurves>,
    /// With several trains: the per-train acceleration curves (m/s²) at the governing point.
    #[serde(default)]
    pub acceleration_trains: Option<TrainCurves>,
    /// With several trains: every train's DAF curve at the governing point, for the small
    /// multiples (one small chart per train).
    #[serde(default)]
    pub daf_panels: Option<TrainCurves>,
    /// With several trains: every train's dynamic deflection curve (mm), for the small
    /// multiples.
    #[serde(default)]
    pub deflection_panels: Option<TrainCurves>,
    /// With several trains: every train's acceleration curve (m/s²), for the small multiples.
    #[serde(default)]
    pub acceleration_panels: Option<TrainCurves>,
    /// Measured DAF points: measured peak deflection / computed static deflection at that
    /// point and speed.
    #[serde(default)]
    pub measured_daf: Vec<MeasuredMark>,
    // ---- DAF figure without a DAF check (added fields; older views lack them)
    /// The largest DAF of the sweep over every speed, point and train: ringed on the DAF figure
    /// when no check draws its governing case there (a rule set without a DAF limit).
    #[serde(default)]
    pub daf_peak: Option<DafPeak>,
    /// The check in which the rule set uses the dynamic factor when it has no DAF limit
    /// (EN 1991-2:2003 6.4.6.5(3) comparison of load effects), e.g. "EN-PHI".
    #[serde(default)]
    pub daf_used_by: Option<String>,
    /// Measured peak deflections, mm.
    #[serde(default)]
    pub measured_deflection_mm: Vec<MeasuredMark>,
    /// Measured peak accelerations, m/s².
    #[serde(default)]
    pub measured_acceleration_m_s2: Vec<MeasuredMark>,
}

/// The per-train curves of one quantity at one evaluation point, for a design with several
/// trains: the envelope is drawn per point, these are drawn thin beside it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainCurves {
    /// Index into `SweepPlot::points`: the point whose curves these are (the governing one).
    pub point: usize,
    /// How many trains the design has (the envelope is over all of them).
    pub train_count: usize,
    /// The trains drawn, highest peak first: all of them when there are few, else the few with
    /// the highest peaks (see `all_shown`).
    pub curves: Vec<TrainCurve>,
    /// True when every train is drawn.
    pub all_shown: bool,
}

/// One train's curve at one point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainCurve {
    /// Train name (user text).
    pub train: String,
    /// One value per speed of `SweepPlot::speeds_kmh`.
    pub values: Vec<f64>,
    /// The largest value of the curve.
    pub peak: f64,
}

/// The largest DAF of the sweep, where it occurs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DafPeak {
    /// Index into `SweepPlot::points`.
    pub point: usize,
    /// Index into `SweepPlot::speeds_kmh`.
    pub speed_index: usize,
    /// The speed, km/h.
    pub speed_kmh: f64,
    /// The DAF.
    pub value: f64,
    /// The DAF as displayed.
    pub text: String,
    /// The train that gives it (user text).
    pub train: String,
}

/// A measured value drawn as a marker on a speed plot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeasuredMark {
    /// Speed in km/h.
    pub speed_kmh: f64,
    /// The value in the figure's unit.
    pub value: f64,
    /// Index into `SweepPlot::points`.
    pub point: usize,
}

/// One measured quantity beside the computed one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeasuredRow {
    /// Speed as displayed, km/h (no unit), e.g. "300".
    pub speed_text: String,
    /// Evaluation point label.
    pub point: String,
    /// "deflection" or "acceleration".
    pub quantity: String,
    /// Measured value as displayed (no unit).
    pub measured_text: String,
    /// Computed value (envelope over trains at that point and speed) as displayed (no unit).
    pub computed_text: String,
    /// Unit of both, e.g. "mm", "m/s²".
    pub unit: String,
    /// measured / computed, as displayed.
    pub ratio_text: String,
    /// measured / computed.
    pub ratio: f64,
    /// The train whose computed peak is shown.
    pub train: String,
    /// Where the measurement comes from (user text), empty when not given.
    pub source: String,
    /// The ratio lies outside the band of agreement (see `ReportView::measured_note`).
    #[serde(default)]
    pub outside_band: bool,
}

/// Where a check governs on a speed plot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GoverningMark {
    /// Index into `SweepPlot::points`.
    pub point: usize,
    /// The check's governing speed in km/h.
    pub speed_kmh: f64,
    /// Index into `SweepPlot::speeds_kmh` of the swept speed nearest to it: the one ringed.
    pub speed_index: usize,
}

/// Peaks at one evaluation point over the sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointSeries {
    /// Legend label, e.g. "span 1 mid (x = 12.5 m)".
    pub label: String,
    /// Position along the bridge in m.
    pub x_m: f64,
    /// DAF per speed.
    pub daf: Vec<f64>,
    /// Peak |dynamic deflection| per speed, mm.
    pub deflection_mm: Vec<f64>,
    /// Peak |acceleration| per speed, m/s².
    pub acceleration_m_s2: Vec<f64>,
}

/// Time histories at the governing speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HistoryPlot {
    /// The speed in km/h.
    pub speed_kmh: f64,
    /// The evaluation point's label.
    pub point_label: String,
    /// Time in s.
    pub time_s: Vec<f64>,
    /// Deflection in mm (sign as computed; downward negative).
    pub deflection_mm: Vec<f64>,
    /// Acceleration in m/s².
    pub acceleration_m_s2: Vec<f64>,
    /// With several trains: the train whose passage this is.
    #[serde(default)]
    pub train: Option<String>,
    // ---- time history: crawl curve, peaks, entry and exit (added fields; older views lack them)
    /// The exact quasi-static deflection of the same train crawling, at the same point and the
    /// same head positions (head = v t), mm, in the sign of `deflection_mm`; empty when not
    /// computed.
    #[serde(default)]
    pub static_deflection_mm: Vec<f64>,
    /// Time the head of the train enters the bridge, s (0).
    #[serde(default)]
    pub entry_s: Option<f64>,
    /// Time the tail of the train leaves the bridge, s: (bridge length + train length) / v.
    #[serde(default)]
    pub exit_s: Option<f64>,
    /// The peak |dynamic deflection| of the passage at the point, as drawn.
    #[serde(default)]
    pub deflection_peak: Option<HistoryPeak>,
    /// The peak |static deflection| of the crawl at the point, as drawn.
    #[serde(default)]
    pub static_peak: Option<HistoryPeak>,
    /// The peak |acceleration| of the passage at the point.
    #[serde(default)]
    pub acceleration_peak: Option<HistoryPeak>,
    /// DAF = peak dynamic / peak static deflection at the point, as displayed (empty without
    /// a static peak).
    #[serde(default)]
    pub daf_text: String,
    /// The check whose governing case this passage is, with its code (e.g. "SHM-DAF"), when
    /// it governs at this point: the numbers above are then that check's.
    #[serde(default)]
    pub check: Option<String>,
    /// True when `check` is a DAF check (the DAF in the caption is its value).
    #[serde(default)]
    pub check_is_daf: bool,
}

/// A marked peak of a time history.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HistoryPeak {
    /// The value as drawn (signed), in the panel's unit.
    pub value: f64,
    /// Its time, s.
    pub time_s: f64,
    /// |value| as displayed, with its unit, e.g. "12.34 mm".
    pub text: String,
    /// Its time as displayed, with its unit, e.g. "0.4123 s".
    pub time_text: String,
}

/// Resonance diagram input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResonancePlot {
    /// Natural frequencies in Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    /// The train's characteristic lengths (car length, force spacing, ...).
    pub lengths: Vec<CharacteristicLength>,
    /// Sweep range start, km/h.
    pub speed_from_kmh: f64,
    /// Sweep range end, km/h.
    pub speed_to_kmh: f64,
    /// How many multiples j of each passing frequency to draw (j v / L, j = 1 ..= harmonics);
    /// 1 draws v / L only. A regular series of forces at spacing L resonates at v = f_n L / j.
    pub harmonics: u32,
}

/// A characteristic length of the train.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CharacteristicLength {
    /// What it is, e.g. "car length".
    pub name: String,
    /// Length in m.
    pub length_m: f64,
}

/// Mode shapes of the beam.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeShapePlot {
    /// Support positions in m (abutments and piers).
    pub supports_m: Vec<f64>,
    /// The first few modes.
    pub shapes: Vec<ModeShape>,
}

/// One mode shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeShape {
    /// Mode number, 1-based.
    pub mode: u32,
    /// Frequency in Hz.
    pub frequency_hz: f64,
    /// Positions in m.
    pub x_m: Vec<f64>,
    /// Shape normalized to max |shape| = 1, one value per position, positive downward (the
    /// direction of the load), signed so that the largest ordinate is positive.
    pub shape: Vec<f64>,
}

/// One interpreted input value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InputRow {
    /// Field path, e.g. "bridge.spans[0]".
    pub path: String,
    /// Value with its unit, e.g. "25 m".
    pub value: String,
    /// True when the value was not in the file and a default was used.
    pub default: bool,
    /// True when the value was derived from others (EI from f1), not given.
    #[serde(default)]
    pub derived: bool,
}

/// A labelled paragraph (method and assumptions).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TextRow {
    /// Topic, e.g. "Damping".
    pub label: String,
    /// Text.
    pub text: String,
}

/// Where the report came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// guideway version.
    pub guideway_version: String,
    /// Design file name as given (user text).
    pub design_file: String,
    /// SHA-256 of the design file bytes, lowercase hex.
    pub design_sha256: String,
    /// Rules file name or built-in id.
    pub rules_file: String,
    /// SHA-256 of the rules file bytes, lowercase hex.
    pub rules_sha256: String,
    /// Report date, YYYY-MM-DD.
    pub date: String,
}

/// `x` with `decimals` digits after the point; "-0.00" becomes "0.00"; non-finite is "n/a".
pub fn fmt_fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return "n/a".to_string();
    }
    let s = format!("{x:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// Utilization with two decimals, or more where two would hide which side of 1 it is on
/// (1.0004 shows as "1.0004", not "1.00", so a failing check never reads as exactly 1): the
/// one utilization format of every output, `units::format_utilization`.
pub fn fmt_utilization(u: f64) -> String {
    crate::units::format_utilization(u)
}

impl CheckRow {
    /// A row from raw numbers: the value to four significant digits, the limit to four in the
    /// strict direction (a minimum rounded up, a maximum down), the utilization as every
    /// output prints it; `minimum` picks "≥" (a lower bound) instead of "≤". Status follows
    /// utilization <= 1.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        code: &str,
        title: &str,
        clause: &str,
        value: f64,
        limit: f64,
        minimum: bool,
        unit: &str,
        governing: &str,
    ) -> Self {
        let utilization = if minimum {
            limit / value
        } else {
            value / limit
        };
        let cmp = if minimum { "≥" } else { "≤" };
        Self {
            code: code.to_string(),
            title: title.to_string(),
            clause: clause.to_string(),
            value,
            value_text: crate::units::format_value(value),
            limit,
            limit_text: format!("{cmp} {}", crate::units::format_limit(limit, minimum)),
            unit: unit.to_string(),
            utilization,
            utilization_text: fmt_utilization(utilization),
            status: if utilization <= 1.0 {
                Status::Pass
            } else {
                Status::Fail
            },
            informative: false,
            governing: governing.to_string(),
            working: vec![],
        }
    }
}

/// The stored view of a real run that the report tests render (see `tests/report_view.rs`).
#[cfg(test)]
pub(crate) fn stored_fixture() -> ReportView {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/report/view.json"
    );
    let text = std::fs::read_to_string(path).expect("the stored view");
    serde_json::from_str(&text).expect("a report view")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_formatting_drops_negative_zero_and_handles_nan() {
        assert_eq!(fmt_fixed(-0.0001, 2), "0.00");
        assert_eq!(fmt_fixed(-0.5, 1), "-0.5");
        assert_eq!(fmt_fixed(812.0, 0), "812");
        assert_eq!(fmt_fixed(f64::NAN, 2), "n/a");
    }

    #[test]
    fn utilization_never_rounds_a_failure_to_one() {
        assert_eq!(fmt_utilization(0.934), "0.93");
        assert_eq!(fmt_utilization(1.0), "1.00");
        assert_eq!(fmt_utilization(1.0008), "1.001");
        assert_eq!(fmt_utilization(1.00004), "1.00004");
        assert_eq!(fmt_utilization(0.9999), "1.00");
    }

    /// Ji et al. 2024, sec. 2.2: f1 >= 1.1 v/l at 505 km/h on a 25 m span needs 6.17 Hz; a
    /// minimum check's utilization is limit/value.
    #[test]
    fn minimum_check_row_uses_limit_over_value() {
        let req = 1.1 * (505.0 / 3.6) / 25.0;
        let row = CheckRow::new("F", "t", "c", 6.77, req, true, "Hz", "g");
        // 6.1722 Hz, a minimum: rounded up, so the printed limit is not less strict.
        assert_eq!(row.limit_text, "≥ 6.173");
        assert!((row.utilization - req / 6.77).abs() < 1e-12);
        assert_eq!(row.status, Status::Pass);
        let fail = CheckRow::new("D", "t", "c", 1.3, 1.2, false, "", "g");
        assert_eq!(fail.status, Status::Fail);
        assert_eq!(fail.utilization_text, "1.08");
    }
}
