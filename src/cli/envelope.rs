//! `guideway envelope`: the envelope along the deck, always computed, as CSV or JSON on
//! standard output or in a file. The speeds are those the check of the design analyses (its
//! sweep, refined where its own rule set refines), so the numbers are the report's.

use super::args::{EnvelopeArgs, SweepFormat};
use super::progress::Bar;
use super::{CliError, EXIT_PASS, emit};
use guideway::format::deck_table;
use guideway::pipeline::{self, RulesSource};

pub fn run(a: &EnvelopeArgs) -> Result<i32, CliError> {
    super::refuse_overwrite(a.output.as_deref(), &[a.file.as_path()])?;
    let d = pipeline::load(&a.file, RulesSource::Design, a.paths.policy())?;
    let outputs: Vec<&std::path::Path> = a.output.as_deref().into_iter().collect();
    super::check::refuse_outputs(&outputs, &d.files)?;
    let design = &d.design.design;
    let rules = d.rules.as_ref().map(|r| &r.rules);
    // The envelope alone: nothing per speed.
    let analysis = pipeline::analyze_with_deck(design, rules, &Bar::new("envelope"), Some(&[]))?;
    let Some(env) = analysis.deck.as_ref() else {
        return Err(CliError::Usage {
            message: format!("{}: no envelope along the deck was computed", design.file),
            hint: None,
        });
    };
    let trains: Vec<&str> = analysis.trains.iter().map(|t| t.name.as_str()).collect();
    let text = match a.format {
        SweepFormat::Csv => deck_table::render_csv(env, &trains),
        SweepFormat::Json => deck_table::render_json(env, &trains),
    };
    emit(a.output.as_deref(), &text)?;
    Ok(EXIT_PASS)
}
