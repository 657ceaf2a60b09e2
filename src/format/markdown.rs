//! Markdown check summary, fit for a pull-request comment or a CI job summary.

use super::CheckDocument;
use crate::rules::Status;
use crate::units::format_sig;

pub use super::cells::cell;

pub fn render(doc: &CheckDocument) -> String {
    let d = &doc.derived;
    let mark = if doc.status == Status::Pass {
        "✅ PASS"
    } else {
        "❌ FAIL"
    };
    let mut s = format!(
        "### guideway: {} — {}\n\nRules `{}` {} · f1 = {} Hz · V_cr = {} km/h · eta at {} km/h = {} (alpha = {})\n\n",
        cell(&doc.design.project),
        mark,
        cell(&doc.rules.id),
        cell(&doc.rules.version),
        format_sig(d.f1_hz, 4),
        format_sig(d.critical_speed_kmh, 4),
        format_sig(doc.design.design_speed_kmh, 4),
        format_sig(d.eta_design, 3),
        format_sig(d.alpha_design, 3),
    );
    s.push_str("| Check | Title | Value | Limit | Utilization | Status | Governing |\n");
    s.push_str("|---|---|---:|---:|---:|---|---|\n");
    for c in &doc.checks {
        // An informative check: the reference beside the value, no inequality, no utilization.
        let info = c.status == Status::Info;
        let op = if info {
            "reference "
        } else if c.sense == "min" {
            "≥ "
        } else {
            "≤ "
        };
        s.push_str(&format!(
            "| `{}` | {} | {} | {}{} | {} | {} | {} |\n",
            cell(&c.id),
            cell(&c.title),
            super::cells::value_with_unit(c.value, &c.unit),
            op,
            super::cells::limit_with_unit(c.limit, &c.unit, c.sense == "min"),
            if info {
                "—".to_string()
            } else {
                super::cells::utilization_text(c.utilization)
            },
            match c.status {
                Status::Fail => "**FAIL**",
                other => other.label(),
            },
            cell(&c.governing.describe())
        ));
    }
    let r = &doc.rules;
    s.push_str(&format!(
        "\nRule set: {} (`{}` {}). Source: {}.",
        cell(&r.title),
        cell(&r.id),
        cell(&r.version),
        cell(&r.source)
    ));
    if let Some(n) = &r.note {
        s.push_str(&format!(" Note: {}", cell(&n.replace('\n', " "))));
    }
    if r.not_checked.is_empty() {
        s.push_str(" Not checked: not listed by the rule set; only the checks above were made.\n");
    } else {
        let list: Vec<String> = r.not_checked.iter().map(|x| cell(x)).collect();
        s.push_str(&format!(" Not checked: {}.\n", list.join("; ")));
    }
    if doc.checks.iter().any(|c| c.status == Status::Info) {
        s.push_str("\nINFO: an informative check, neither a pass nor a fail and not counted.\n");
    }
    s
}
