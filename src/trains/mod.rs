//! The train library: named trains (HSLM-A1 ..= A10 of EN 1991-2:2003 6.4.6.1.1, the high-speed
//! maglev vehicle of Ji et al. 2024) as [`LoadTrain`]s, a registry looked up by name, and a
//! serializable view for display, and the set of trains EN 1991-2 requires for a structure
//! ([`required`]). Builds load sets only: it never runs dynamics, prints or reads files.
//!
//! Names are matched case-insensitively, with `_` and spaces read as `-`:
//! - `hslm-a1` ..= `hslm-a10`: one HSLM-A train;
//! - `hslm-a`: the group of all ten;
//! - `ave`, `ice-2`, `talgo-350`: real high-speed trains from published axle lists
//!   ([`real`]), each with its source;
//! - HSLM-B ([`hslm_b`]) is not a name: its N and d come from the design file
//!   (`{hslm-b: {n: 10, d: 3.5 m}}`), read from EN 1991-2:2003 Figure 6.14 by the designer;
//! - `maglev-hsm`: the maglev train, 5 sections of 4 forces each; `maglev-hsm-S` for S sections
//!   (4 forces each), `maglev-hsm-SxN` for N forces per section, `maglev-hsm-S-distributed`
//!   for the uniformly distributed load.

pub mod hslm;
pub mod hslm_b;
pub mod maglev;
pub mod real;
pub mod required;
pub mod spacing;
pub mod view;

pub use hslm::{HSLM_A, HslmA, hslm_a, hslm_a_params};
pub use hslm_b::HslmB;
pub use maglev::{maglev_characteristic_lengths, maglev_hsm};
pub use real::{REAL_TRAINS, RealTrain, real_train};
pub use spacing::regular_spacings;
pub use view::{ForceView, LengthView, PatchView, TrainView};

use crate::dynamics::LoadTrain;
use serde::Serialize;

/// Errors of the train library.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrainError {
    #[error("the number of {what} must be at least 1 (got 0)")]
    ZeroCount { what: &'static str },
    #[error("force {index}: {field} must be finite and {expected} (got {value})")]
    BadForce {
        index: usize,
        field: &'static str,
        expected: &'static str,
        value: f64,
    },
    #[error("patch {index}: {field} must be finite and {expected} (got {value})")]
    BadPatch {
        index: usize,
        field: &'static str,
        expected: &'static str,
        value: f64,
    },
    #[error("a train needs at least one force or patch")]
    Empty,
    #[error("{what} must be {expected} (got {value})")]
    OutOfRange {
        what: &'static str,
        expected: &'static str,
        value: f64,
    },
}

/// One entry of the library, for listing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrainInfo {
    /// The name to use in a design file, lower case ("hslm-a4", "maglev-hsm", "hslm-a").
    pub id: &'static str,
    /// Display title ("HSLM-A4").
    pub title: &'static str,
    /// One line: composition, axle count, total load, length.
    pub description: String,
    /// Where the train is defined.
    pub source: &'static str,
}

/// A train taken from the library, with the regular lengths that drive its resonances.
#[derive(Debug, Clone, PartialEq)]
pub struct LibraryTrain {
    /// Canonical id ("hslm-a4", "maglev-hsm-5x4").
    pub id: String,
    pub train: LoadTrain,
    /// Named regular spacings, m, for resonance speeds v = f_n d / j.
    pub characteristic_lengths: Vec<(String, f64)>,
}

impl LibraryTrain {
    /// The characteristic lengths alone, m, as [`crate::codes::en1991_2::analysis_speeds`]
    /// takes them.
    pub fn spacings(&self) -> Vec<f64> {
        self.characteristic_lengths
            .iter()
            .map(|(_, d)| *d)
            .collect()
    }
}

const HSLM_SOURCE: &str = "EN 1991-2:2003 6.4.6.1.1, Table 6.3 and Figure 6.12; axle lists checked against CALDINTAV (UPM) trains/a01.def ... a10.def";
const MAGLEV_SOURCE: &str = "Ji et al. (2024), Sensors 24, 5527, sections 3 to 5";

const HSLM_IDS: [&str; 10] = [
    "hslm-a1", "hslm-a2", "hslm-a3", "hslm-a4", "hslm-a5", "hslm-a6", "hslm-a7", "hslm-a8",
    "hslm-a9", "hslm-a10",
];
const HSLM_TITLES: [&str; 10] = [
    "HSLM-A1", "HSLM-A2", "HSLM-A3", "HSLM-A4", "HSLM-A5", "HSLM-A6", "HSLM-A7", "HSLM-A8",
    "HSLM-A9", "HSLM-A10",
];

/// Every single train of the library: HSLM-A1 ..= A10, the real trains, then the maglev train.
pub fn library() -> Vec<TrainInfo> {
    let mut v: Vec<TrainInfo> = HSLM_A
        .iter()
        .enumerate()
        .map(|(i, t)| TrainInfo {
            id: HSLM_IDS[i],
            title: HSLM_TITLES[i],
            description: format!(
                "{} intermediate coaches of D = {} m, bogie axle spacing d = {} m, P = {} kN: \
                 {} axles, {} kN, {:.3} m first to last axle",
                t.coaches,
                t.coach_length,
                t.bogie_axle_spacing,
                t.axle_force / 1e3,
                t.axle_count(),
                t.total_force() / 1e3,
                t.length()
            ),
            source: HSLM_SOURCE,
        })
        .collect();
    v.extend(REAL_TRAINS.iter().map(|t| TrainInfo {
        id: t.id,
        title: t.title,
        description: format!(
            "{} axles, {} kN, {:.3} m first to last axle; regular length {}",
            t.axles.len(),
            crate::units::format_sig(t.total_kn(), 6),
            t.length(),
            t.regular_lengths
                .iter()
                .map(|(n, d)| format!("{n} {d} m"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        source: t.source,
    }));
    v.push(TrainInfo {
        id: "maglev-hsm",
        title: "High-speed maglev",
        description: format!(
            "{} sections of {} m and {} kN, {} forces per section; also maglev-hsm-S, \
             maglev-hsm-SxN, maglev-hsm-S-distributed",
            maglev::DEFAULT_SECTIONS,
            maglev::SECTION_LENGTH,
            maglev::SECTION_FORCE / 1e3,
            maglev::DEFAULT_FORCES_PER_SECTION
        ),
        source: MAGLEV_SOURCE,
    });
    v
}

/// The named groups of trains: `hslm-a`, all ten HSLM-A trains.
pub fn groups() -> Vec<TrainInfo> {
    vec![TrainInfo {
        id: "hslm-a",
        title: "HSLM-A1 to HSLM-A10",
        description: "all ten HSLM-A universal trains, for EN 1991-2 dynamic analysis".into(),
        source: HSLM_SOURCE,
    }]
}

/// A name as the library compares it: trimmed, lower case, `_` and spaces read as `-`.
pub fn normalize(name: &str) -> String {
    name.trim()
        .to_ascii_lowercase()
        .chars()
        .map(|c| if c == '_' || c == ' ' { '-' } else { c })
        .collect()
}

/// The library entry for a single train name, or `None` when it names no single train.
pub fn info(name: &str) -> Option<TrainInfo> {
    let n = normalize(name);
    let id = if parse_maglev(&n).is_some() {
        "maglev-hsm"
    } else {
        &n
    };
    library().into_iter().find(|t| t.id == id)
}

/// Most sections of a library maglev train (`maglev-hsm-S`): ten sections is the longest
/// Transrapid consist; the bound keeps a typing slip from asking for millions of forces.
pub const MAX_MAGLEV_SECTIONS: usize = 50;
/// Most concentrated forces per maglev section (`maglev-hsm-SxN`).
pub const MAX_FORCES_PER_SECTION: usize = 64;

/// Why a maglev library name with counts (`maglev-hsm-SxN`) is out of bounds, if it is.
pub fn count_problem(name: &str) -> Option<String> {
    let (s, per) = parse_maglev_counts(&normalize(name))?;
    if s > MAX_MAGLEV_SECTIONS {
        return Some(format!("{s} sections are more than {MAX_MAGLEV_SECTIONS}"));
    }
    match per {
        Some(k) if k > MAX_FORCES_PER_SECTION => Some(format!(
            "{k} forces per section are more than {MAX_FORCES_PER_SECTION}"
        )),
        _ => None,
    }
}

/// Parses `maglev-hsm`, `maglev-hsm-S`, `maglev-hsm-SxN`, `maglev-hsm-S-distributed` into
/// (sections, forces per section). Counts of zero, and counts above [`MAX_MAGLEV_SECTIONS`]
/// and [`MAX_FORCES_PER_SECTION`], are rejected here, before any force is built.
fn parse_maglev(n: &str) -> Option<(usize, Option<usize>)> {
    let (s, per) = parse_maglev_counts(n)?;
    (s <= MAX_MAGLEV_SECTIONS && per.is_none_or(|k| k <= MAX_FORCES_PER_SECTION))
        .then_some((s, per))
}

/// The counts of a maglev name, unbounded above.
fn parse_maglev_counts(n: &str) -> Option<(usize, Option<usize>)> {
    let rest = n.strip_prefix("maglev-hsm")?;
    let default_n = Some(maglev::DEFAULT_FORCES_PER_SECTION);
    if rest.is_empty() {
        return Some((maglev::DEFAULT_SECTIONS, default_n));
    }
    let rest = rest.strip_prefix('-')?;
    let (s, per) = if let Some(s) = rest.strip_suffix("-distributed") {
        (s.parse::<usize>().ok()?, None)
    } else if let Some((s, k)) = rest.split_once('x') {
        (s.parse::<usize>().ok()?, Some(k.parse::<usize>().ok()?))
    } else {
        (rest.parse::<usize>().ok()?, default_n)
    };
    (s > 0 && per != Some(0)).then_some((s, per))
}

/// One train by name (case-insensitive, see the module docs), or `None` when the name is not a
/// single library train (a group name gives `None`: use [`group`] or [`resolve`]).
pub fn by_name(name: &str) -> Option<LibraryTrain> {
    let n = normalize(name);
    if let Some(num) = n.strip_prefix("hslm-a").and_then(|k| k.parse::<u8>().ok()) {
        // Reject "hslm-a04" and the like so that ids stay canonical.
        let t = hslm_a_params(num).filter(|t| t.id() == n)?;
        return Some(LibraryTrain {
            id: t.id(),
            train: t.train(),
            characteristic_lengths: t.characteristic_lengths(),
        });
    }
    if let Some(t) = real_train(&n) {
        return Some(LibraryTrain {
            id: t.id.to_string(),
            train: t.train(),
            characteristic_lengths: t.characteristic_lengths(),
        });
    }
    let (sections, per) = parse_maglev(&n)?;
    let train = maglev_hsm(sections, per).ok()?;
    let id = match per {
        Some(k) => format!("maglev-hsm-{sections}x{k}"),
        None => format!("maglev-hsm-{sections}-distributed"),
    };
    Some(LibraryTrain {
        id,
        train,
        characteristic_lengths: maglev_characteristic_lengths(per),
    })
}

/// The trains of a group name (`hslm-a`: HSLM-A1 ..= A10 in order), or `None`.
pub fn group(name: &str) -> Option<Vec<LoadTrain>> {
    group_entries(name).map(|v| v.into_iter().map(|t| t.train).collect())
}

/// Like [`group`], with each train's id and characteristic lengths.
pub fn group_entries(name: &str) -> Option<Vec<LibraryTrain>> {
    (normalize(name) == "hslm-a").then(|| {
        HSLM_A
            .iter()
            .map(|t| LibraryTrain {
                id: t.id(),
                train: t.train(),
                characteristic_lengths: t.characteristic_lengths(),
            })
            .collect()
    })
}

/// A single train or a group by name: always a list (one element for a single train), or
/// `None` when the name is unknown.
pub fn resolve(name: &str) -> Option<Vec<LibraryTrain>> {
    by_name(name)
        .map(|t| vec![t])
        .or_else(|| group_entries(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_case_insensitive() {
        assert_eq!(by_name("HSLM-A4").unwrap().id, "hslm-a4");
        assert_eq!(by_name(" hslm_a4 ").unwrap().train.name, "HSLM-A4");
        assert!(by_name("hslm-a11").is_none());
        assert!(by_name("hslm-a04").is_none());
        assert!(by_name("hslm-a").is_none());
        assert!(by_name("nonsense").is_none());
    }

    #[test]
    fn maglev_names_parse() {
        assert_eq!(by_name("maglev-hsm").unwrap().id, "maglev-hsm-5x4");
        assert_eq!(by_name("MAGLEV-HSM-10").unwrap().id, "maglev-hsm-10x4");
        let t = by_name("maglev-hsm-3x8").unwrap();
        assert_eq!(t.train.forces.len(), 24);
        let d = by_name("maglev-hsm-3-distributed").unwrap();
        assert_eq!(d.train.patches.len(), 3);
        assert!(d.train.forces.is_empty());
        assert!(by_name("maglev-hsm-0").is_none());
        assert!(by_name("maglev-hsm-3x0").is_none());
        assert!(by_name("maglev-hsmx").is_none());
        assert!(by_name("maglev-hsm-1000000x1000").is_none());
        assert!(by_name("maglev-hsm-50x64").is_some());
        assert!(
            count_problem("maglev-hsm-51")
                .unwrap()
                .contains("51 sections")
        );
        assert!(
            count_problem("maglev-hsm-2x65")
                .unwrap()
                .contains("65 forces")
        );
        assert_eq!(count_problem("maglev-hsm-3x8"), None);
        assert_eq!(info("maglev-hsm-3x8").unwrap().id, "maglev-hsm");
    }

    #[test]
    fn groups_and_resolve() {
        let g = group("HSLM-A").unwrap();
        assert_eq!(g.len(), 10);
        assert_eq!(g[9].name, "HSLM-A10");
        assert_eq!(resolve("hslm-a").unwrap().len(), 10);
        assert_eq!(resolve("hslm-a7").unwrap().len(), 1);
        assert!(resolve("hslm-b").is_none());
        assert!(group("hslm-a1").is_none());
    }

    #[test]
    fn library_ids_are_unique_and_resolve() {
        let lib = library();
        // HSLM-A1 ..= A10, seven real trains, the maglev train.
        assert_eq!(lib.len(), 18);
        for (i, a) in lib.iter().enumerate() {
            assert!(lib[i + 1..].iter().all(|b| b.id != a.id));
            assert!(by_name(a.id).is_some(), "{} does not resolve", a.id);
            assert_eq!(info(a.id).unwrap().id, a.id);
        }
        for g in groups() {
            assert!(group(g.id).is_some());
        }
    }
}
