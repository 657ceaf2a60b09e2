//! Comparing a check result with a baseline (an earlier `--format json` result): the change of
//! each check's value and utilization, and which checks got worse.

use super::document::{CheckDocument, DOCUMENT_VERSION};
use crate::units::format_sig;

pub use super::changes::{CheckChange, Comparison};

/// Why a baseline file cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum BaselineError {
    #[error("{file}: not a guideway check result: {reason}")]
    NotADocument { file: String, reason: String },
    #[error(
        "{file}: baseline has document_version {found}, this guideway writes {expected}: regenerate the baseline with this version"
    )]
    Incompatible {
        file: String,
        found: u64,
        expected: u32,
    },
}

/// Reads a baseline document, refusing other layouts and versions with a clear message.
pub fn parse_baseline(file: &str, text: &str) -> Result<CheckDocument, BaselineError> {
    let value: serde_json::Value =
        serde_json::from_str(text).map_err(|e| BaselineError::NotADocument {
            file: file.into(),
            reason: e.to_string(),
        })?;
    let version = value
        .get("document_version")
        .and_then(|v| v.as_u64())
        .ok_or_else(|| BaselineError::NotADocument {
            file: file.into(),
            reason: "no `document_version` key".into(),
        })?;
    if version != DOCUMENT_VERSION as u64 {
        return Err(BaselineError::Incompatible {
            file: file.into(),
            found: version,
            expected: DOCUMENT_VERSION,
        });
    }
    serde_json::from_value(value).map_err(|e| BaselineError::NotADocument {
        file: file.into(),
        reason: e.to_string(),
    })
}

/// Compares `new` with `old`, check by check (matched by `id`).
pub fn compare(
    old: &CheckDocument,
    new: &CheckDocument,
    baseline_file: &str,
    baseline_sha256: &str,
    tolerance: f64,
) -> Comparison {
    let changes: Vec<CheckChange> = new
        .checks
        .iter()
        .map(|c| {
            let o = old.checks.iter().find(|o| o.id == c.id);
            let du = o.map(|o| c.utilization - o.utilization);
            CheckChange {
                id: c.id.clone(),
                unit: c.unit.clone(),
                old_value: o.map(|o| o.value),
                new_value: c.value,
                delta_value: o.map(|o| c.value - o.value),
                old_utilization: o.map(|o| o.utilization),
                new_utilization: c.utilization,
                delta_utilization: du,
                old_status: o.map(|o| o.status),
                new_status: c.status,
                worse: du.is_some_and(|d| d > tolerance + 1e-12),
            }
        })
        .collect();
    let removed = old
        .checks
        .iter()
        .filter(|o| !new.checks.iter().any(|c| c.id == o.id))
        .map(|o| o.id.clone())
        .collect();
    let regressions = changes.iter().filter(|c| c.worse).count();
    Comparison {
        baseline_file: baseline_file.into(),
        baseline_sha256: baseline_sha256.into(),
        tolerance,
        changes,
        removed,
        regressions,
    }
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() || unit == "-" {
        String::new()
    } else {
        format!(" {unit}")
    }
}

fn signed(v: f64) -> String {
    if v >= 0.0 {
        format!("+{}", format_sig(v, 3))
    } else {
        format_sig(v, 3)
    }
}

/// Text lines for the terminal.
pub fn render_text(c: &Comparison) -> String {
    let mut s = format!("\nagainst baseline {}:\n", c.baseline_file);
    for ch in &c.changes {
        match (ch.delta_value, ch.delta_utilization) {
            (Some(dv), Some(du)) => s.push_str(&format!(
                "  {:<12} value {} -> {} ({}{}), utilization {:.3} -> {:.3} ({}){}\n",
                ch.id,
                format_sig(ch.old_value.unwrap_or(f64::NAN), 4),
                format_sig(ch.new_value, 4),
                signed(dv),
                unit_suffix(&ch.unit),
                ch.old_utilization.unwrap_or(f64::NAN),
                ch.new_utilization,
                signed(du),
                if ch.worse { "  WORSE" } else { "" }
            )),
            _ => s.push_str(&format!("  {:<12} new check\n", ch.id)),
        }
    }
    for r in &c.removed {
        s.push_str(&format!("  {r:<12} removed (in the baseline only)\n"));
    }
    s.push_str(&format!(
        "  {} check(s) worse beyond a utilization tolerance of {}\n",
        c.regressions,
        format_sig(c.tolerance, 3)
    ));
    s
}

/// A Markdown table of the changes, for a pull-request comment.
pub fn render_markdown(c: &Comparison) -> String {
    let mut s = format!(
        "\n#### Against the baseline ({} worse)\n\n| Check | Value | Δ value | Utilization | Δ utilization | |\n|---|---:|---:|---:|---:|---|\n",
        c.regressions
    );
    for ch in &c.changes {
        let (dv, du) = match (ch.delta_value, ch.delta_utilization) {
            (Some(dv), Some(du)) => (
                format!("{}{}", signed(dv), unit_suffix(&ch.unit)),
                signed(du),
            ),
            _ => ("new".into(), "new".into()),
        };
        s.push_str(&format!(
            "| `{}` | {}{} | {} | {:.3} | {} | {} |\n",
            super::cells::cell(&ch.id),
            format_sig(ch.new_value, 4),
            unit_suffix(&ch.unit),
            dv,
            ch.new_utilization,
            du,
            if ch.worse { "⚠️ worse" } else { "" }
        ));
    }
    for r in &c.removed {
        s.push_str(&format!(
            "| `{}` | removed | | | | |\n",
            super::cells::cell(r)
        ));
    }
    s
}
