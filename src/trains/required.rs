//! Which trains EN 1991-2:2003 requires a dynamic analysis to run for a structure (Table 6.4,
//! application of HSLM-A and HSLM-B), and which of them a set of analysed trains misses. Pure
//! logic on names: no dynamics, no files, no printing. The rule layer turns [`RequiredTrains::
//! missing`] into a check (value = number missing, limit 0).
//!
//! Table 6.4, as applied here:
//!
//! | structure | L < 7 m | L >= 7 m |
//! |---|---|---|
//! | simply supported span | HSLM-B | HSLM-A1 ..= A10 |
//! | continuous or complex structure | HSLM-A1 ..= A10 | HSLM-A1 ..= A10 |
//!
//! plus HSLM-B for complex structures with significant floor vibration modes, and, in addition,
//! every real train the design names ([`RequiredTrains::with_real_trains`]). Note c of Table 6.4
//! lets a simple span of 7 m or more use the single critical HSLM-A train of Annex E instead of
//! all ten; that selection is not implemented, so all ten are required. HSLM-B is run with the N
//! and d the designer reads from Figure 6.14 ([`super::hslm_b`]).

use crate::codes::{CodeError, positive};

/// The structural configuration of EN 1991-2:2003 Table 6.4.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Structure {
    /// A simply supported span (line-beam or simple plate behaviour, negligible skew, rigid
    /// supports: note a of Table 6.4).
    SimplySupported,
    /// A beam continuous over two or more spans.
    Continuous,
    /// A complex structure (skew, significant torsion, half-through decks, ...).
    /// `floor_modes`: it has significant floor vibration modes (then HSLM-B is also required).
    Complex { floor_modes: bool },
}

impl Structure {
    /// The configuration of a line beam of `spans` spans as a design file describes it: one
    /// span is simply supported, several are continuous (a design file cannot say "complex").
    pub fn of_line_beam(spans: usize) -> Structure {
        if spans > 1 {
            Structure::Continuous
        } else {
            Structure::SimplySupported
        }
    }
}

/// The trains the code requires for one structure.
#[derive(Debug, Clone, PartialEq)]
pub struct RequiredTrains {
    /// Library ids of the required trains, lower case ("hslm-a1", ..., "hslm-b", "ice-2").
    pub ids: Vec<String>,
    /// The clause that requires them.
    pub clause: &'static str,
    /// One line: why this set (structure and span).
    pub reason: String,
}

/// The clause cited for the choice of trains.
pub const TABLE_6_4: &str =
    "EN 1991-2:2003 6.4.6.1.1 and Table 6.4 (application of HSLM-A and HSLM-B)";

/// Span below which a simple span takes HSLM-B instead of HSLM-A, m (Table 6.4).
pub const HSLM_B_SPAN_LIMIT: f64 = 7.0;

/// The id of HSLM-B (its N and d come from the design file, see [`super::hslm_b`]).
pub const HSLM_B: &str = "hslm-b";

fn hslm_a_ids() -> Vec<String> {
    (1..=10).map(|k| format!("hslm-a{k}")).collect()
}

/// The trains EN 1991-2:2003 Table 6.4 requires for `structure` with (longest) span `span`, m
/// (> 0, finite; for a simple span its span length).
pub fn required_trains(structure: Structure, span: f64) -> Result<RequiredTrains, CodeError> {
    let l = positive("span length L", span)?;
    let short = l < HSLM_B_SPAN_LIMIT;
    let (ids, reason) = match structure {
        Structure::SimplySupported if short => (
            vec![HSLM_B.to_string()],
            format!("simply supported span L = {l} m < 7 m: HSLM-B"),
        ),
        Structure::SimplySupported => (
            hslm_a_ids(),
            format!(
                "simply supported span L = {l} m >= 7 m: HSLM-A1 to A10 (the single critical \
                 train of Annex E is not implemented)"
            ),
        ),
        Structure::Continuous => (
            hslm_a_ids(),
            "continuous structure: HSLM-A1 to A10".to_string(),
        ),
        Structure::Complex { floor_modes } => {
            let mut ids = hslm_a_ids();
            let mut reason = "complex structure: HSLM-A1 to A10".to_string();
            if floor_modes {
                ids.push(HSLM_B.to_string());
                reason.push_str(", and HSLM-B for its significant floor vibration modes");
            }
            (ids, reason)
        }
    };
    Ok(RequiredTrains {
        ids,
        clause: TABLE_6_4,
        reason,
    })
}

impl RequiredTrains {
    /// Adds the real trains the design names (library ids or names, matched like design-file
    /// names), after the universal trains, each once.
    pub fn with_real_trains<'a>(mut self, names: impl IntoIterator<Item = &'a str>) -> Self {
        let mut added = Vec::new();
        for n in names {
            let id = super::normalize(n);
            if !self.ids.contains(&id) {
                self.ids.push(id);
                added.push(n.trim().to_string());
            }
        }
        if !added.is_empty() {
            self.reason.push_str(&format!(
                "; real trains named by the design: {}",
                added.join(", ")
            ));
        }
        self
    }

    /// The required ids that `run` (the ids or names of the trains analysed) does not cover, in
    /// the order of [`RequiredTrains::ids`]. Names are matched case-insensitively, with `_` and
    /// spaces read as `-` ("HSLM-A4" covers "hslm-a4").
    pub fn missing<'a>(&self, run: impl IntoIterator<Item = &'a str>) -> Vec<String> {
        let run: Vec<String> = run.into_iter().map(super::normalize).collect();
        self.ids
            .iter()
            .filter(|id| !run.contains(id))
            .cloned()
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hslm_b_only_below_seven_metres_of_simple_span() {
        let r = required_trains(Structure::SimplySupported, 6.99).unwrap();
        assert_eq!(r.ids, vec!["hslm-b"]);
        let r = required_trains(Structure::SimplySupported, 7.0).unwrap();
        assert_eq!(r.ids.len(), 10);
        assert_eq!(r.ids[0], "hslm-a1");
        assert_eq!(r.ids[9], "hslm-a10");
        assert!(required_trains(Structure::SimplySupported, 0.0).is_err());
        assert!(required_trains(Structure::Continuous, f64::NAN).is_err());
    }

    #[test]
    fn one_span_is_simply_supported_and_several_are_continuous() {
        assert_eq!(Structure::of_line_beam(1), Structure::SimplySupported);
        assert_eq!(Structure::of_line_beam(2), Structure::Continuous);
        assert_eq!(Structure::of_line_beam(5), Structure::Continuous);
    }
}
