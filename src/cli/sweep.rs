//! `guideway sweep`: the per-speed peaks of the sweep as CSV or JSON on standard output, with
//! the per-speed peaks along the deck (the envelope along the deck is always computed).

use super::args::{SweepArgs, SweepFormat};
use super::progress::Bar;
use super::{CliError, EXIT_PASS, emit};
use guideway::format;
use guideway::pipeline::{self, RulesSource};
use guideway::units::ms_to_kmh;
use serde::Serialize;

#[derive(Serialize)]
struct Row<'a> {
    speed_kmh: f64,
    eta: f64,
    alpha: f64,
    point: &'a str,
    x_m: f64,
    train: &'a str,
    max_deflection_mm: f64,
    static_deflection_mm: f64,
    daf: f64,
    max_acceleration_m_s2: f64,
    /// The per-speed deck columns (`format::deck::sweep_columns`).
    #[serde(flatten)]
    deck: serde_json::Map<String, serde_json::Value>,
}

pub fn run(a: &SweepArgs) -> Result<i32, CliError> {
    super::refuse_overwrite(a.output.as_deref(), &[a.file.as_path()])?;
    let d = pipeline::load(&a.file, RulesSource::Skip, a.paths.policy())?;
    let outputs: Vec<&std::path::Path> = a.output.as_deref().into_iter().collect();
    super::check::refuse_outputs(&outputs, &d.files)?;
    let design = &d.design.design;
    // The per-speed deck columns: their quantities at every speed.
    let columns = guideway::format::deck::SWEEP_QUANTITIES;
    let analysis = pipeline::analyze_with_deck(design, None, &Bar::new("sweep"), Some(&columns))?;
    let text = match a.format {
        SweepFormat::Csv => format::csv::render(design, &analysis),
        SweepFormat::Json => {
            let der = &analysis.derived;
            let mut rows = vec![];
            let columns = format::deck::sweep_columns();
            for (t, tr) in analysis.trains.iter().enumerate() {
                for (i, &v) in analysis.speeds.iter().enumerate() {
                    let deck: serde_json::Map<String, serde_json::Value> = match &analysis.deck {
                        Some(deck) => columns
                            .iter()
                            .zip(format::deck::sweep_values(deck, i, t))
                            .map(|(c, x)| (c.clone(), serde_json::json!(x)))
                            .collect(),
                        None => serde_json::Map::new(),
                    };
                    for (j, p) in design.points.iter().enumerate() {
                        let r = &tr.sweep.speeds[i].points[j];
                        rows.push(Row {
                            speed_kmh: ms_to_kmh(v),
                            eta: der.eta_at(v),
                            alpha: der.alpha_at(v),
                            point: &p.label,
                            x_m: p.x,
                            train: &tr.name,
                            max_deflection_mm: r.max_deflection * 1e3,
                            static_deflection_mm: r.static_deflection * 1e3,
                            daf: r.daf,
                            max_acceleration_m_s2: r.max_acceleration,
                            deck: deck.clone(),
                        });
                    }
                }
            }
            let doc = serde_json::json!({
                "derived": der,
                "rows": rows,
            });
            let mut s = serde_json::to_string_pretty(&doc).unwrap_or_default();
            s.push('\n');
            s
        }
    };
    emit(a.output.as_deref(), &text)?;
    Ok(EXIT_PASS)
}
