//! What a passage is run with: the modal damping ratios and the solver options (time-step
//! rule, record length, load-table spacing, static correction, work bounds). Data and their
//! checks only; the engine that reads them is `kernel` and `response`.

use super::error::AnalysisError;

/// Modal damping ratios, as fractions of critical (0.02 = 2 %).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum Damping {
    /// The same ratio for every mode.
    Uniform(f64),
    /// One ratio per mode, in mode order; when shorter than the mode count the last value
    /// repeats for the higher modes.
    PerMode(Vec<f64>),
}

impl Damping {
    /// Ratios for the first `count` modes, checked to be finite and in [0, 1).
    pub fn ratios(&self, count: usize) -> Result<Vec<f64>, AnalysisError> {
        let ratios: Vec<f64> = match self {
            Damping::Uniform(z) => vec![*z; count],
            Damping::PerMode(v) => {
                let last = *v.last().ok_or(AnalysisError::EmptyDamping)?;
                (0..count)
                    .map(|i| v.get(i).copied().unwrap_or(last))
                    .collect()
            }
        };
        for (mode, &ratio) in ratios.iter().enumerate() {
            if !(ratio.is_finite() && (0.0..1.0).contains(&ratio)) {
                return Err(AnalysisError::InvalidDamping { mode, ratio });
            }
        }
        Ok(ratios)
    }
}

/// How the time step and the record length are chosen.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SolverOptions {
    /// Samples per period of the highest included mode (default 12).
    pub samples_per_period: f64,
    /// Samples per period of the highest mode within the band (default 20): the modes that
    /// carry the dynamic response, whose smooth peaks the samples must resolve more finely
    /// than those of the modes above, included for the convergence of accelerations.
    pub band_samples_per_period: f64,
    /// The band's floor, Hz: the band is every mode at or below max(this, 1.5 f1, f3)
    /// (default 30 Hz: the range of modes of EN 1991-2:2003 6.4.6.5(3)).
    pub band_frequency: f64,
    /// A fixed time step, s, overriding the automatic rule.
    pub time_step: Option<f64>,
    /// Periods of mode 1 recorded after the last load leaves the beam (default 5).
    pub free_vibration_periods: f64,
    /// At least this many steps while one load crosses the shortest span (default 100).
    pub min_steps_per_passage: usize,
    /// Spacing of the head positions at which the modal load and the static correction are
    /// tabulated, m; `None`: the half-wavelength of the highest included mode in the most
    /// flexible span / 200, at most the beam length / 200 (the same at every speed).
    pub load_table_spacing: Option<f64>,
    /// Refuse a passage needing more steps than this (default 50 million; a sweep keeps only
    /// peaks, so this bounds time, not memory).
    pub max_steps: usize,
    /// Refuse to record a history (a [`Passage`], or the governing passage of a sweep) of more
    /// than this many values, (steps + 1) x (2 x points + 1) (default 40 million, 320 MB).
    pub max_record_values: usize,
    /// Add the quasi-static remainder of the omitted modes to the modal deflection (the
    /// mode-acceleration method; default `true`). Off: the deflection is the truncated modal
    /// sum alone. Accelerations are the modal sum either way.
    pub static_correction: bool,
    /// Refuse a modal load table (with the static correction table) of more than this many
    /// bytes: load rows x modes rounded up to 4 x 8 B + correction rows x static-type rows x 8
    /// B (default 512 MiB); the load rows are refined only as far as this allows.
    pub max_table_bytes: usize,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            samples_per_period: 12.0,
            band_samples_per_period: 20.0,
            band_frequency: 30.0,
            time_step: None,
            free_vibration_periods: 5.0,
            min_steps_per_passage: 100,
            load_table_spacing: None,
            max_steps: 50_000_000,
            max_record_values: 40_000_000,
            static_correction: true,
            max_table_bytes: 512 << 20,
        }
    }
}
