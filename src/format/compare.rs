//! Side-by-side results of several designs (`guideway compare`) and of a span-length study:
//! the serializable documents and their text, Markdown, JSON and CSV renderings. Built from
//! check documents and analyses; pure functions, no files, no terminal.

use super::cells::cell;
use super::document::{AnalysisInfo, CheckDocument, CheckOut, DerivedOut, RulesInfo};
use crate::analysis::Analysis;
use crate::model::Design;
use crate::rules::{Kind, Status};
use crate::units::{format_sig, ms_to_kmh};
use crate::variants::Change;
use serde::{Deserialize, Serialize};

/// Version of the comparison and study layouts; bumped only when a key changes meaning. 2: an
/// informative check's `status` in `designs[].checks` is `"info"` (it was `"pass"`), as in
/// the check document.
pub const COMPARE_VERSION: u32 = 2;

/// `guideway compare --format json`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CompareDocument {
    pub document_version: u32,
    /// "compare".
    pub kind: String,
    pub guideway_version: String,
    /// "pass" when every design passes, else "fail".
    pub status: Status,
    /// The `--rules` every design was checked against, or null: each design's own `rules:`.
    pub rules_override: Option<String>,
    /// Ranked by worst utilization, best (lowest) first; ties keep the command-line order.
    pub designs: Vec<DesignOut>,
}

/// One design of a comparison.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DesignOut {
    /// 1 = best.
    pub rank: usize,
    /// The file, or for a variant what changed (`bridge.spans=[20 m]`).
    pub name: String,
    /// The design file (for a variant: its base file).
    pub file: String,
    /// The fields a variant changed; empty for a design file as written.
    pub changes: Vec<Change>,
    pub project: String,
    /// "pass" or "fail".
    pub status: Status,
    /// Largest utilization over the checks (a NaN utilization, nothing measured, counts as
    /// failing and ranks last; it is written as null).
    pub worst_utilization: f64,
    /// The check with the worst utilization.
    pub governing_check: String,
    pub spans_m: Vec<f64>,
    pub design_speed_kmh: f64,
    pub rules: RulesInfo,
    pub derived: DerivedOut,
    pub envelope: Envelope,
    /// Exactly as in `guideway check --format json`.
    pub checks: Vec<CheckOut>,
    /// Modes, damping, speeds: as in `guideway check --format json`.
    pub analysis: AnalysisInfo,
}

/// Peaks over the whole sweep (every speed, point and train), whatever the rules look at.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Envelope {
    pub max_daf: Option<PeakOut>,
    /// m/s².
    pub max_acceleration_m_s2: Option<PeakOut>,
    /// Peak dynamic deflection, mm.
    pub max_deflection_mm: Option<PeakOut>,
    /// From the rule set's static-deflection check, when it has one.
    pub static_deflection: Option<StaticDeflectionOut>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PeakOut {
    pub value: f64,
    pub speed_kmh: f64,
    pub point: String,
    pub x_m: f64,
    pub train: String,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StaticDeflectionOut {
    pub check: String,
    pub value_mm: f64,
    pub limit_mm: f64,
    pub utilization: f64,
}

/// The envelope of the sweep results of `analysis`.
pub fn envelope(design: &Design, analysis: &Analysis, doc: &CheckDocument) -> Envelope {
    let mut best: [Option<PeakOut>; 3] = [None, None, None];
    for tr in &analysis.trains {
        for s in &tr.sweep.speeds {
            for (j, p) in s.points.iter().enumerate() {
                let values = [p.daf, p.max_acceleration, p.max_deflection * 1e3];
                for (k, v) in values.into_iter().enumerate() {
                    if v.is_finite() && best[k].as_ref().is_none_or(|b| v > b.value) {
                        best[k] = Some(PeakOut {
                            value: v,
                            speed_kmh: ms_to_kmh(s.speed),
                            point: design
                                .points
                                .get(j)
                                .map(|q| q.label.clone())
                                .unwrap_or_else(|| format!("point {}", j + 1)),
                            x_m: p.x,
                            train: tr.name.clone(),
                        });
                    }
                }
            }
        }
    }
    let [daf, acc, defl] = best;
    Envelope {
        max_daf: daf,
        max_acceleration_m_s2: acc,
        max_deflection_mm: defl,
        static_deflection: doc
            .checks
            .iter()
            .find(|c| Kind::from_name(&c.kind) == Some(Kind::StaticDeflectionRatio))
            .map(|c| StaticDeflectionOut {
                check: c.id.clone(),
                value_mm: c.value,
                limit_mm: c.limit,
                utilization: c.utilization,
            }),
    }
}

/// Worst utilization for ranking: NaN (nothing measured) is worse than anything.
fn rank_key(u: f64) -> f64 {
    if u.is_nan() { f64::INFINITY } else { u }
}

/// The worst check of a list that can fail: (utilization, id). Informative checks never fail
/// a design, so they neither govern nor rank it (as in `check`).
pub fn worst_check(checks: &[CheckOut]) -> (f64, String) {
    checks
        .iter()
        .filter(|c| !c.informative)
        .map(|c| (c.utilization, c.id.clone()))
        .max_by(|a, b| rank_key(a.0).total_cmp(&rank_key(b.0)))
        .unwrap_or((f64::NAN, String::new()))
}

impl DesignOut {
    pub fn build(
        name: String,
        changes: Vec<Change>,
        design: &Design,
        analysis: &Analysis,
        doc: &CheckDocument,
    ) -> Self {
        let (worst, governing) = worst_check(&doc.checks);
        DesignOut {
            rank: 0,
            name,
            file: doc.design.file.clone(),
            changes,
            project: doc.design.project.clone(),
            status: doc.status,
            worst_utilization: worst,
            governing_check: governing,
            spans_m: doc.design.spans_m.clone(),
            design_speed_kmh: doc.design.design_speed_kmh,
            rules: doc.rules.clone(),
            derived: doc.derived.clone(),
            envelope: envelope(design, analysis, doc),
            checks: doc.checks.clone(),
            analysis: doc.analysis.clone(),
        }
    }
}

impl CompareDocument {
    /// Ranks the designs (best first, stable) and sets the overall status.
    pub fn new(mut designs: Vec<DesignOut>, rules_override: Option<String>) -> Self {
        designs.sort_by(|a, b| {
            rank_key(a.worst_utilization).total_cmp(&rank_key(b.worst_utilization))
        });
        for (i, d) in designs.iter_mut().enumerate() {
            d.rank = i + 1;
        }
        let status = Status::verdict(designs.iter().map(|d| d.status));
        CompareDocument {
            document_version: COMPARE_VERSION,
            kind: "compare".into(),
            guideway_version: env!("CARGO_PKG_VERSION").into(),
            status,
            rules_override,
            designs,
        }
    }

    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_else(|_| "{}".into());
        s.push('\n');
        s
    }

    /// Every check id, in the order first met (designs may have different rule sets).
    fn check_ids(&self) -> Vec<String> {
        let mut ids: Vec<String> = vec![];
        for d in &self.designs {
            for c in &d.checks {
                if !ids.contains(&c.id) {
                    ids.push(c.id.clone());
                }
            }
        }
        ids
    }

    /// The table: one row per quantity, one column per design (ranked).
    pub fn rows(&self) -> (Vec<String>, Vec<Vec<String>>) {
        let header: Vec<String> = self
            .designs
            .iter()
            .map(|d| format!("#{} {}", d.rank, d.name))
            .collect();
        let several_trains = self.designs.iter().any(|d| {
            d.envelope
                .max_daf
                .as_ref()
                .zip(d.envelope.max_acceleration_m_s2.as_ref())
                .is_some_and(|(a, b)| a.train != b.train)
                || d.checks.iter().any(|c| c.governing.train.is_some())
        });
        let at = |p: &Option<PeakOut>| -> String {
            p.as_ref()
                .map(|p| {
                    let mut s = format!("{} km/h, {}", format_sig(p.speed_kmh, 4), p.point);
                    if several_trains {
                        s.push_str(&format!(", {}", p.train));
                    }
                    s
                })
                .unwrap_or_else(|| "-".into())
        };
        let val = |p: &Option<PeakOut>, sig: usize| -> String {
            p.as_ref()
                .map(|p| format_sig(p.value, sig))
                .unwrap_or_else(|| "-".into())
        };
        let mut rows: Vec<Vec<String>> = vec![];
        let mut row = |label: &str, f: &dyn Fn(&DesignOut) -> String| {
            let mut r = vec![label.to_string()];
            r.extend(self.designs.iter().map(f));
            rows.push(r);
        };
        row("rules", &|d| d.rules.id.clone());
        row("spans (m)", &|d| {
            d.spans_m
                .iter()
                .map(|x| format_sig(*x, 5))
                .collect::<Vec<_>>()
                .join(" + ")
        });
        row("f1 (Hz)", &|d| format_sig(d.derived.f1_hz, 4));
        row("V_cr = 2 l f1 (km/h)", &|d| {
            format_sig(d.derived.critical_speed_kmh, 4)
        });
        row("eta at design speed", &|d| {
            format!(
                "{} at {} km/h",
                format_sig(d.derived.eta_design, 3),
                format_sig(d.design_speed_kmh, 4)
            )
        });
        row("static deflection (mm)", &|d| {
            d.envelope
                .static_deflection
                .as_ref()
                .map(|s| {
                    format!(
                        "{} <= {}",
                        format_sig(s.value_mm, 3),
                        format_sig(s.limit_mm, 3)
                    )
                })
                .unwrap_or_else(|| "-".into())
        });
        // The envelope runs over every swept speed, beyond the range a check reads (up to its
        // speed factor × the design speed): named so, it is not read as the check's value.
        row("max DAF over the whole sweep", &|d| {
            val(&d.envelope.max_daf, 4)
        });
        row("  at", &|d| at(&d.envelope.max_daf));
        row("max acceleration over the whole sweep (m/s²)", &|d| {
            val(&d.envelope.max_acceleration_m_s2, 3)
        });
        row("  at", &|d| at(&d.envelope.max_acceleration_m_s2));
        for id in self.check_ids() {
            row(&format!("{id} utilization"), &|d| {
                d.checks
                    .iter()
                    .find(|c| c.id == id)
                    .map(|c| {
                        // INFO for an informative check, as check and report print it.
                        format!(
                            "{}{}",
                            crate::units::format_utilization(c.utilization),
                            match c.status {
                                Status::Pass => String::new(),
                                other => format!(" {}", other.label()),
                            }
                        )
                    })
                    .unwrap_or_else(|| "-".into())
            });
        }
        row("worst utilization", &|d| {
            format!(
                "{} ({})",
                crate::units::format_utilization(d.worst_utilization),
                d.governing_check
            )
        });
        row("verdict", &|d| d.status.label().to_string());
        (header, rows)
    }
}

/// Plain-text table, columns padded.
pub fn render_text(doc: &CompareDocument) -> String {
    let (header, rows) = doc.rows();
    let ncol = header.len() + 1;
    let mut widths = vec![0usize; ncol];
    let mut all = vec![
        std::iter::once(String::new())
            .chain(header)
            .collect::<Vec<_>>(),
    ];
    all.extend(rows);
    for r in &all {
        for (k, c) in r.iter().enumerate() {
            widths[k] = widths[k].max(c.chars().count());
        }
    }
    let mut s = format!(
        "{} designs compared, ranked by worst utilization (best first)\n\n",
        doc.designs.len()
    );
    for r in &all {
        let line: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(k, c)| format!("{c}{}", " ".repeat(widths[k] - c.chars().count())))
            .collect();
        s.push_str(line.join("  ").trim_end());
        s.push('\n');
    }
    let fails = doc
        .designs
        .iter()
        .filter(|d| d.status == Status::Fail)
        .count();
    s.push_str(&format!(
        "\nverdict: {} ({} of {} designs pass)\n",
        doc.status.label(),
        doc.designs.len() - fails,
        doc.designs.len()
    ));
    s
}

/// Markdown table for a pull-request comment or a CI job summary.
pub fn render_markdown(doc: &CompareDocument) -> String {
    let (header, rows) = doc.rows();
    let mark = if doc.status == Status::Pass {
        "✅ PASS"
    } else {
        "❌ FAIL"
    };
    let mut s = format!(
        "### guideway compare: {} designs — {}\n\nRanked by worst utilization, best first.\n\n| |",
        doc.designs.len(),
        mark
    );
    for h in &header {
        s.push_str(&format!(" {} |", cell(h)));
    }
    s.push_str("\n|---|");
    s.push_str(&"---:|".repeat(header.len()));
    s.push('\n');
    for r in rows {
        s.push('|');
        for (k, c) in r.iter().enumerate() {
            let c = if k == 0 {
                cell(c.trim())
            } else {
                cell(&c.replace(" FAIL", " **FAIL**"))
            };
            s.push_str(&format!(" {c} |"));
        }
        s.push('\n');
    }
    s
}

/// `guideway compare --study span=...`: utilization of every check against span length.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StudyDocument {
    pub document_version: u32,
    /// "span_study".
    pub kind: String,
    pub guideway_version: String,
    /// The base design file.
    pub base: String,
    pub rules: RulesInfo,
    /// How the section follows the span.
    pub section: String,
    /// The check ids, in rule-set order: the CSV's columns.
    pub check_ids: Vec<String>,
    /// One row per span length, ascending.
    pub rows: Vec<StudyRow>,
    /// Ranges of span length over which one check governs (has the worst utilization).
    pub governs: Vec<GoverningRange>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StudyRow {
    /// The longest span, m (every span, for one span or equal spans).
    pub span_m: f64,
    pub spans_m: Vec<f64>,
    pub f1_hz: f64,
    /// Utilization of each check, in `check_ids` order.
    pub utilizations: Vec<f64>,
    pub worst_utilization: f64,
    pub governing_check: String,
    pub status: Status,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GoverningRange {
    pub check: String,
    pub from_span_m: f64,
    pub to_span_m: f64,
}

impl StudyDocument {
    pub fn new(
        base: String,
        rules: RulesInfo,
        section: String,
        check_ids: Vec<String>,
        rows: Vec<StudyRow>,
    ) -> Self {
        let mut governs: Vec<GoverningRange> = vec![];
        for r in &rows {
            match governs.last_mut() {
                Some(g) if g.check == r.governing_check => g.to_span_m = r.span_m,
                _ => governs.push(GoverningRange {
                    check: r.governing_check.clone(),
                    from_span_m: r.span_m,
                    to_span_m: r.span_m,
                }),
            }
        }
        StudyDocument {
            document_version: COMPARE_VERSION,
            kind: "span_study".into(),
            guideway_version: env!("CARGO_PKG_VERSION").into(),
            base,
            rules,
            section,
            check_ids,
            rows,
            governs,
        }
    }

    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_else(|_| "{}".into());
        s.push('\n');
        s
    }

    /// `span_m,<check id>...,worst_utilization,governing_check`, one row per span.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("span_m");
        for id in &self.check_ids {
            s.push(',');
            s.push_str(&csv_field(id));
        }
        s.push_str(",worst_utilization,governing_check\n");
        for r in &self.rows {
            s.push_str(&format!("{}", r.span_m));
            for u in &r.utilizations {
                s.push_str(&format!(",{u:.6}"));
            }
            s.push_str(&format!(
                ",{:.6},{}\n",
                r.worst_utilization,
                csv_field(&r.governing_check)
            ));
        }
        s
    }

    fn governs_text(&self) -> String {
        self.governs
            .iter()
            .map(|g| {
                if g.from_span_m == g.to_span_m {
                    format!("{} governs at {} m", g.check, format_sig(g.from_span_m, 5))
                } else {
                    format!(
                        "{} governs from {} m to {} m",
                        g.check,
                        format_sig(g.from_span_m, 5),
                        format_sig(g.to_span_m, 5)
                    )
                }
            })
            .collect::<Vec<_>>()
            .join("; ")
    }

    /// A table of utilization against span, then where each check governs.
    pub fn render_text(&self) -> String {
        let mut s = format!(
            "span study of {}: {}\nrules: {} {}\n\n",
            self.base, self.section, self.rules.id, self.rules.version
        );
        let mut head = vec!["span (m)".to_string(), "f1 (Hz)".to_string()];
        head.extend(self.check_ids.iter().cloned());
        head.extend(["worst".to_string(), "governing".to_string(), String::new()]);
        let mut all = vec![head];
        for r in &self.rows {
            let mut line = vec![format_sig(r.span_m, 5), format_sig(r.f1_hz, 4)];
            line.extend(r.utilizations.iter().map(|u| format!("{u:.3}")));
            line.push(format!("{:.3}", r.worst_utilization));
            line.push(r.governing_check.clone());
            line.push(r.status.label().to_string());
            all.push(line);
        }
        let mut widths = vec![0usize; all[0].len()];
        for r in &all {
            for (k, c) in r.iter().enumerate() {
                widths[k] = widths[k].max(c.chars().count());
            }
        }
        for r in &all {
            let line: Vec<String> = r
                .iter()
                .enumerate()
                .map(|(k, c)| format!("{:>w$}", c, w = widths[k]))
                .collect();
            s.push_str(line.join("  ").trim_end());
            s.push('\n');
        }
        s.push_str(&format!("\n{}\n", self.governs_text()));
        s
    }

    pub fn render_markdown(&self) -> String {
        let mut s = format!(
            "### guideway span study: {}\n\n{} · rules `{}` {}\n\n| span (m) | f1 (Hz) |",
            cell(&self.base),
            cell(&self.section),
            cell(&self.rules.id),
            cell(&self.rules.version)
        );
        for id in &self.check_ids {
            s.push_str(&format!(" `{}` |", cell(id)));
        }
        s.push_str(" worst | governing |\n|---:|---:|");
        s.push_str(&"---:|".repeat(self.check_ids.len()));
        s.push_str("---:|---|\n");
        for r in &self.rows {
            s.push_str(&format!(
                "| {} | {} |",
                format_sig(r.span_m, 5),
                format_sig(r.f1_hz, 4)
            ));
            for u in &r.utilizations {
                s.push_str(&format!(" {u:.3} |"));
            }
            s.push_str(&format!(
                " {:.3} | `{}` |\n",
                r.worst_utilization,
                cell(&r.governing_check)
            ));
        }
        s.push_str(&format!("\n{}\n", cell(&self.governs_text())));
        s
    }
}

/// A text cell: neutralised against spreadsheet formulas and quoted (see [`crate::sanitize`]).
fn csv_field(s: &str) -> String {
    crate::sanitize::csv_field(s)
}
