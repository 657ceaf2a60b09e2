//! Plain-text check output: one line per check (INFO for an informative check, its value
//! beside its reference with no comparison sign), then the
//! verdict, which counts only the checks that can fail. Values, limits and utilizations in
//! the one format of the reports (`cells`).

use super::CheckDocument;
use super::cells::{limit_with_unit, printable, utilization_text, value_with_unit};
use crate::rules::Status;
use crate::units::format_sig;

pub fn render(doc: &CheckDocument) -> String {
    let d = &doc.derived;
    let mut s = String::new();
    s.push_str(&format!("{}\n", printable(&doc.design.project)));
    s.push_str(&format!(
        "rules: {} {} ({})\n",
        doc.rules.id, doc.rules.version, doc.rules.title
    ));
    s.push_str(&format!(
        "f1 = {} Hz, V_cr = 2 l f1 = {} km/h, at {} km/h: eta = {}, alpha = {} (l = {} m, {})\n\n",
        format_sig(d.f1_hz, 4),
        format_sig(d.critical_speed_kmh, 4),
        format_sig(doc.design.design_speed_kmh, 4),
        format_sig(d.eta_design, 3),
        format_sig(d.alpha_design, 3),
        format_sig(d.span_length_m, 5),
        d.span_length_rule
    ));
    let code_w = doc.checks.iter().map(|c| c.id.len()).max().unwrap_or(4);
    let title_w = doc
        .checks
        .iter()
        .map(|c| c.title.chars().count())
        .max()
        .unwrap_or(5);
    for c in &doc.checks {
        let pad = title_w - c.title.chars().count();
        let value = value_with_unit(c.value, &c.unit);
        let limit = limit_with_unit(c.limit, &c.unit, c.sense == "min");
        // An informative check states where the design lies: its value beside the reference,
        // no inequality and no utilization that could read as a margin.
        let against = if c.status == Status::Info {
            format!("{value}, reference {limit}")
        } else {
            let op = if c.sense == "min" { ">=" } else { "<=" };
            format!(
                "{value} {op} {limit}  utilization {:>5}",
                utilization_text(c.utilization)
            )
        };
        s.push_str(&format!(
            "{:<code_w$}  {}{}  {against}  {}  [{}]\n",
            c.id,
            printable(&c.title),
            " ".repeat(pad),
            c.status.label(),
            c.governing.describe()
        ));
    }
    let (counted, passed, info) = doc.counts();
    let worst = doc.worst();
    if !doc.design.defaults.is_empty() {
        let list: Vec<String> = doc
            .design
            .defaults
            .iter()
            .map(|d| format!("{} = {}", d.path, printable(&d.value)))
            .collect();
        s.push_str(&format!("\ndefaults used: {}\n", list.join("; ")));
    }
    s.push_str(&format!(
        "\nverdict: {} ({passed} of {counted} checks pass{}{})\n",
        doc.status.label(),
        if info > 0 {
            format!("; {info} informative, not counted")
        } else {
            String::new()
        },
        worst
            .map(|w| format!(
                "; worst utilization {}, {}",
                utilization_text(w.utilization),
                w.id
            ))
            .unwrap_or_default()
    ));
    s.push_str(&scope(doc));
    s
}

/// What the rule set is, where it comes from and what it leaves out, printed under the
/// verdict so that a PASS is read as no more than it is.
fn scope(doc: &CheckDocument) -> String {
    let r = &doc.rules;
    let mut s = format!(
        "rule set: {} ({} version {}); source: {}\n",
        printable(&r.title),
        printable(&r.id),
        printable(&r.version),
        printable(&r.source)
    );
    if let Some(n) = &r.note {
        s.push_str(&format!("note: {}\n", printable(&n.replace('\n', " "))));
    }
    if r.not_checked.is_empty() {
        s.push_str("not checked: not listed by the rule set; only the checks above were made\n");
    } else {
        let list: Vec<String> = r.not_checked.iter().map(|x| printable(x)).collect();
        s.push_str(&format!("not checked: {}\n", list.join("; ")));
    }
    s
}
