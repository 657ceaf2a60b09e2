//! Validation of the engine against closed forms and published values (the README's table
//! names each file's source), the rule sets' check kinds, the train library and the
//! identification of modes from records. One test binary: the crate is linked once.

#[path = "../support/mod.rs"]
mod support;

mod clough_penzien_1993;
mod convergence_sweep_step;
mod deck_acceleration_mode2_yang_1997;
mod deck_bounds_exact;
mod deck_timoshenko_gere_1961;
mod en1991_2;
mod en1991_2_load_models;
mod en1991_2_rules;
mod frequencies_blevins_1979;
mod fryba_1972;
mod identify_fixture;
mod identify_record;
mod identify_synthetic;
mod ji_2024_force_distribution;
mod load_sampling_exact;
mod nigam_jennings_1969;
mod paper_ji_2024;
mod refinement_check_range;
mod roark_2002_girder_row;
mod rules_kinds;
mod statics_three_moment;
mod superposition;
mod sweep_independence;
mod time_step_refinement;
mod trains_hslm;
mod trains_library;
mod trains_real;
mod yang_1997_resonance;
