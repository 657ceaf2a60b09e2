//! The `guideway` binary end to end: every example runs and matches its stored result, invalid
//! input fails with its message, comparisons, baselines, measurements and the envelope along
//! the deck. One test binary: the crate is linked once.

#[path = "../support/mod.rs"]
mod support;

mod baseline;
mod cli;
mod compare;
mod deck_outputs;
mod envelope;
mod example_results;
mod girder_row;
mod hostile_input;
mod hslm_b;
mod job_designs;
mod measured_band;
mod measurements;
mod pipeline;
mod quoted_numbers;
