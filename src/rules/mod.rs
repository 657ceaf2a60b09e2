//! Rule sets as data and check kinds as code: the table of check kinds ([`kinds`]), the
//! rules-file schema ([`schema`]), the rule sets shipped in `rules/` ([`builtin`]), and
//! evaluation into findings and the governing case ([`evaluate`]).
//! Parses text it is given; reading user rule files from disk is the caller's business.

pub mod evaluate;
pub mod kinds;
pub mod schema;

pub use evaluate::{
    Finding, Governing, Outcome, Status, WorkingLine, evaluate, governing_case, governing_finding,
};
pub use kinds::{Figure, Kind, KindSpec};
pub use schema::{Check, CheckKind, RuleNeeds, RuleSet, parse_rules};

/// The rule sets shipped with guideway: (id, file name, YAML text).
pub const BUILTIN: &[(&str, &str, &str)] = &[
    (
        "shanghai-hsm",
        "rules/shanghai-hsm.yaml",
        include_str!("../../rules/shanghai-hsm.yaml"),
    ),
    (
        "cjj-t-262-2017",
        "rules/cjj-t-262-2017.yaml",
        include_str!("../../rules/cjj-t-262-2017.yaml"),
    ),
    (
        "en-1991-2",
        "rules/en-1991-2.yaml",
        include_str!("../../rules/en-1991-2.yaml"),
    ),
];

/// A shipped rule set by id: (file name, YAML text).
pub fn builtin(id: &str) -> Option<(&'static str, &'static str)> {
    BUILTIN
        .iter()
        .find(|(i, _, _)| *i == id)
        .map(|(_, f, t)| (*f, *t))
}

/// The ids of the shipped rule sets.
pub fn builtin_ids() -> Vec<&'static str> {
    BUILTIN.iter().map(|(i, _, _)| *i).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn every_shipped_rule_set_parses_and_its_id_matches() {
        for (id, file, text) in BUILTIN {
            let rs = parse_rules(file, text).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(rs.id, *id);
            assert!(!rs.checks.is_empty());
        }
    }

    /// Issue 24: titles and clauses are printed as written, so they spell units with SI
    /// symbols (m/s², not m/s^2).
    #[test]
    fn shipped_titles_and_clauses_use_si_unit_symbols() {
        for (_, file, text) in BUILTIN {
            for c in parse_rules(file, text).unwrap().checks {
                for t in [&c.title, &c.clause] {
                    assert!(!t.contains('^'), "{file} {}: {t}", c.code);
                }
            }
        }
    }

    #[test]
    fn check_codes_are_unique_across_all_shipped_rule_sets() {
        let mut seen = HashSet::new();
        for (_, file, text) in BUILTIN {
            for c in parse_rules(file, text).unwrap().checks {
                assert!(
                    seen.insert(c.code.clone()),
                    "duplicate check code {}",
                    c.code
                );
            }
        }
    }
}
