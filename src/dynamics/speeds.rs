//! A closed range of speeds, m/s: the speeds a check reads, from its lower end (a code's
//! lowest speed or a stated default) to its upper end (a factor times the design speed).

use serde::Serialize;

/// The speeds v with `from` <= v <= `to`, m/s, each end taken with a relative hair of 1e-9
/// so that a speed computed onto an end (k × the design speed) is in.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedRange {
    /// Lowest speed, m/s.
    pub from: f64,
    /// Highest speed, m/s (infinite: no upper end).
    pub to: f64,
}

impl SpeedRange {
    /// Every speed: from 0 with no upper end.
    pub const ALL: SpeedRange = SpeedRange {
        from: 0.0,
        to: f64::INFINITY,
    };

    /// Whether `v` (m/s) lies in the range, ends included.
    pub fn contains(&self, v: f64) -> bool {
        v >= self.from * (1.0 - 1e-9) && v <= self.to * (1.0 + 1e-9)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_ends_are_in_and_a_speed_past_either_is_out() {
        let r = SpeedRange {
            from: 40.0,
            to: 1.2 * 250.0 / 3.6,
        };
        assert!(r.contains(40.0));
        assert!(r.contains(1.2 * 250.0 / 3.6));
        assert!(r.contains(60.0));
        assert!(!r.contains(39.99));
        assert!(!r.contains(83.34));
        assert!(SpeedRange::ALL.contains(0.0) && SpeedRange::ALL.contains(1e6));
    }
}
