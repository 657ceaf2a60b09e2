//! HSLM-B, the universal dynamic train of EN 1991-2:2003 6.4.6.1.1 for simply supported spans
//! under 7 m (Table 6.4): N point forces of 170 kN at a uniform spacing d (Figure 6.13), N and d
//! read for the span from Figure 6.14. Pure geometry: no files, no printing.
//!
//! No published, citable reading of Figure 6.14 (a named repository and commit, or a paper's
//! table) was found, so guideway does not read the figure itself: the designer reads N and d
//! for the span and gives them in the design file (`{hslm-b: {n: 10, d: 3.5 m}}`), and they
//! are checked against the figure's ranges only, N a whole number from 10 to 20 and d from
//! 2.5 m to 3.5 m. That the pair is the one the figure gives for the span is the designer's
//! reading, and every output says so ([`DESIGNER_READING`]).

use super::TrainError;
use crate::dynamics::{LoadTrain, PointForce};

/// The point force of every axle of HSLM-B, N (EN 1991-2:2003 Figure 6.13: 170 kN).
pub const FORCE: f64 = 170e3;

/// Fewest point forces N on Figure 6.14's axis.
pub const N_MIN: usize = 10;
/// Most point forces N on Figure 6.14's axis.
pub const N_MAX: usize = 20;

/// Smallest spacing d on Figure 6.14's axis, m.
pub const D_MIN: f64 = 2.5;
/// Largest spacing d on Figure 6.14's axis, m.
pub const D_MAX: f64 = 3.5;

/// The round-off within which a spacing given in another unit counts as a bound.
const ROUND_OFF: f64 = 1e-12;

/// Where HSLM-B is defined.
pub const SOURCE: &str = "EN 1991-2:2003 6.4.6.1.1, Figure 6.13 (N point forces of 170 kN at \
    a uniform spacing d) and Figure 6.14 (N and d against the span L)";

/// How N and d were obtained, printed wherever the train is described.
pub const DESIGNER_READING: &str = "N and d read from Figure 6.14 by the designer";

/// The design-file form that gives HSLM-B, for hints (N and d stand for the figure's values).
pub const DESIGN_FORM: &str = "{hslm-b: {n: N, d: D}}";

/// One filled-in example of [`DESIGN_FORM`], inside the figure's ranges, for hints.
pub const EXAMPLE: &str = "{hslm-b: {n: 10, d: 3.5 m}}";

/// HSLM-B with its N and d.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HslmB {
    /// Number of point forces N, 10 ..= 20.
    pub n: usize,
    /// Uniform spacing d of the forces, m, 2.5 ..= 3.5.
    pub d: f64,
}

impl HslmB {
    /// HSLM-B with `n` forces at spacing `d` (m), both inside Figure 6.14's ranges (d within
    /// round-off, 1e-12, of a bound counts as the bound).
    pub fn new(n: usize, d: f64) -> Result<Self, TrainError> {
        if !(N_MIN..=N_MAX).contains(&n) {
            return Err(TrainError::OutOfRange {
                what: "HSLM-B's number of forces N",
                expected: "a whole number from 10 to 20 (EN 1991-2:2003 Figure 6.14)",
                value: n as f64,
            });
        }
        if !(D_MIN * (1.0 - ROUND_OFF)..=D_MAX * (1.0 + ROUND_OFF)).contains(&d) {
            return Err(TrainError::OutOfRange {
                what: "HSLM-B's spacing d, m",
                expected: "from 2.5 m to 3.5 m (EN 1991-2:2003 Figure 6.14)",
                value: d,
            });
        }
        Ok(Self { n, d })
    }

    /// First to last force, m: (N - 1) d.
    pub fn length(&self) -> f64 {
        (self.n - 1) as f64 * self.d
    }

    /// Sum of the forces, N: 170 kN × N.
    pub fn total_force(&self) -> f64 {
        self.n as f64 * FORCE
    }

    /// The train as moving point forces (N at offsets k d, m, k = 0 ..= N - 1).
    pub fn train(&self) -> LoadTrain {
        LoadTrain {
            name: "HSLM-B".to_string(),
            forces: (0..self.n)
                .map(|k| PointForce {
                    offset: k as f64 * self.d,
                    force: FORCE,
                })
                .collect(),
            patches: vec![],
        }
    }

    /// The regular length that drives resonance, m: the spacing d (v = f_n d / j).
    pub fn characteristic_lengths(&self) -> Vec<(String, f64)> {
        vec![("force spacing d".to_string(), self.d)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forces_are_equal_and_evenly_spaced() {
        let t = HslmB::new(12, 3.0).unwrap();
        let l = t.train();
        assert_eq!(l.name, "HSLM-B");
        assert_eq!(l.forces.len(), 12);
        assert!(l.forces.iter().all(|p| p.force == 170e3));
        assert_eq!(l.forces[11].offset, 33.0);
        assert_eq!(t.length(), 33.0);
        assert_eq!(t.total_force(), 12.0 * 170e3);
        assert_eq!(t.characteristic_lengths()[0].1, 3.0);
    }

    #[test]
    fn outside_figure_6_14_is_an_error() {
        assert!(HslmB::new(10, 2.5).is_ok());
        assert!(HslmB::new(20, 3.5).is_ok());
        assert!(HslmB::new(9, 3.0).is_err());
        assert!(HslmB::new(21, 3.0).is_err());
        assert!(HslmB::new(10, 2.49).is_err());
        assert!(HslmB::new(10, 3.51).is_err());
        assert!(HslmB::new(10, f64::NAN).is_err());
    }
}
