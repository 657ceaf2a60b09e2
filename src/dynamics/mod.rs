//! The moving-load dynamics engine: beam modes, load sets, exact modal time integration,
//! statics and speed sweeps. Pure computation on SI `f64`s: no files, no printing.
//!
//! Flow: [`compute_modes`] (analytic for one simply supported span, Hermite finite elements for
//! continuous beams) -> [`passage_outputs`] for one speed or [`sweep_outputs`] over many, of a
//! list of [`Output`]s (a [`Quantity`] at a position, supports allowed; modal superposition,
//! each mode stepped with the piecewise-exact recurrence of [`integrate`], the static-type
//! quantities completed by the static correction of the omitted modes) -> signed extremes per
//! output and speed, DAF against the exact quasi-static crawl of [`static_envelope`].
//! [`passage`] and [`sweep`] do the same for the deflection and acceleration at a list of
//! points and fill the per-point view ([`PointPeak`]). [`Derived`] gives f1, V_cr, the paper's
//! eta = v / (l f1) and Fryba's alpha = v / (2 l f1). [`row`] runs one train over a row of
//! separate girders on top of the same step loop: end rotations and the kinks at the joints.
//!
//! Conventions: x from the left abutment, m; the head of the train enters at x = 0 at t = 0 and
//! moves toward +x; forces and deflections are positive downward; speeds in m/s (km/h exists
//! only at the interface).

pub mod beam;
mod bounds;
pub mod derived;
pub mod error;
pub(crate) mod hermite;
pub mod integrate;
mod kernel;
pub mod loads;
pub mod modes;
pub mod options;
pub mod output;
pub mod response;
pub mod row;
pub mod speeds;
pub mod statics;
mod table;

pub use beam::{Beam, Span};
pub use bounds::Earlier;
pub use derived::{Derived, alpha, critical_speed, eta};
pub use error::AnalysisError;
pub use loads::{LoadTrain, Patch, PointForce};
pub use modes::{ModeMethod, ModeSelection, Modes, compute_modes, compute_modes_finite_element};
pub use options::{Damping, SolverOptions};
pub use output::{
    Extreme, Extremes, Output, Quantity, StaticExtreme, StaticExtremes, SweepExtreme, SweepExtremes,
};
pub use response::{
    EnvelopeOptions, Passage, PlacedExtreme, PointOutputs, PointPeak, QuantityPeaks, SpeedPeaks,
    SpeedResult, SweepEnvelope, SweepResult, TrainExtreme, TrainsEnvelope, passage,
    passage_outputs, point_outputs, sweep, sweep_envelope, sweep_envelope_trains, sweep_outputs,
    sweep_outputs_with_progress, sweep_with_progress,
};
pub use row::{Girder, GirderSweep, JointSweep, Row, RowSweep, row_sweep};
pub use speeds::SpeedRange;
pub use statics::{
    StaticPeak, static_deflection_crawl, static_deflection_envelope, static_deflection_point,
    static_deflection_udl, static_envelope, static_value, static_value_udl,
};
