//! The envelope along the deck ([`DeckEnvelope`]) as a table, one row per position, ascending
//! in x, each support once: CSV and the same rows as JSON (`guideway envelope`). Pure functions
//! from the envelope to strings.
//!
//! The columns are a contract (docs/json.md, "`guideway envelope`"): `x_m`, `span` (1-based; a
//! support ends the span to its left, the left abutment starts span 1), `support` (1-based from
//! the left on a support's row, empty elsewhere), then for each quantity of [`COLUMNS`]
//! `max_<q>_<unit>`, `max_<q>_speed_kmh`, `max_<q>_train`, `min_<q>_<unit>`,
//! `min_<q>_speed_kmh`, `min_<q>_train` and, for the static-type quantities,
//! `crawl_max_<q>_<unit>`, `crawl_min_<q>_<unit>`. The reaction's cells are filled on support
//! rows only. Text cells (train names) are neutralised against spreadsheet formulas
//! ([`crate::sanitize::csv_field`]).

use crate::analysis::{DeckEnvelope, DeckPoint};
use crate::dynamics::Quantity;
use crate::units::ms_to_kmh;

/// One quantity of the table: its column stem, unit suffix, the factor from SI and the
/// decimals it is printed with in the CSV.
#[derive(Debug, Clone, Copy)]
pub struct DeckColumn {
    pub quantity: Quantity,
    /// Column stem, such as `bending_moment`.
    pub name: &'static str,
    /// Unit suffix of the value columns, such as `kn_m`.
    pub unit: &'static str,
    /// Multiplies the SI value (m, m/s², N·m, N, rad) into the column's unit.
    pub scale: f64,
    /// Decimals of the value in the CSV.
    pub decimals: usize,
}

/// The quantities of the table, in column order.
pub const COLUMNS: [DeckColumn; 6] = [
    DeckColumn {
        quantity: Quantity::Deflection,
        name: "deflection",
        unit: "mm",
        scale: 1e3,
        decimals: 6,
    },
    DeckColumn {
        quantity: Quantity::Acceleration,
        name: "acceleration",
        unit: "m_s2",
        scale: 1.0,
        decimals: 6,
    },
    DeckColumn {
        quantity: Quantity::BendingMoment,
        name: "bending_moment",
        unit: "kn_m",
        scale: 1e-3,
        decimals: 4,
    },
    DeckColumn {
        quantity: Quantity::Shear,
        name: "shear",
        unit: "kn",
        scale: 1e-3,
        decimals: 4,
    },
    DeckColumn {
        quantity: Quantity::Rotation,
        name: "rotation",
        unit: "mrad",
        scale: 1e3,
        decimals: 6,
    },
    DeckColumn {
        quantity: Quantity::Reaction,
        name: "reaction",
        unit: "kn",
        scale: 1e-3,
        decimals: 4,
    },
];

/// One cell of the table.
#[derive(Debug, Clone, PartialEq)]
enum Cell {
    /// A number with the decimals it is printed with in the CSV.
    Num(f64, usize),
    Int(usize),
    Text(String),
    Empty,
}

/// The column names, in order.
pub fn header() -> Vec<String> {
    let mut h = vec!["x_m".to_string(), "span".into(), "support".into()];
    for c in COLUMNS {
        let (q, u) = (c.name, c.unit);
        for side in ["max", "min"] {
            h.push(format!("{side}_{q}_{u}"));
            h.push(format!("{side}_{q}_speed_kmh"));
            h.push(format!("{side}_{q}_train"));
        }
        if c.quantity.is_static_type() {
            h.push(format!("crawl_max_{q}_{u}"));
            h.push(format!("crawl_min_{q}_{u}"));
        }
    }
    h
}

/// The 1-based span that `x` (m) lies in; a support ends the span to its left.
pub fn span_of(supports: &[f64], x: f64) -> usize {
    let last = supports.len().saturating_sub(1).max(1);
    (1..supports.len())
        .find(|&i| x <= supports[i] + 1e-9)
        .unwrap_or(last)
}

/// The 1-based number of the support at `x`, if one is there.
fn support_at(supports: &[f64], x: f64) -> Option<usize> {
    supports
        .iter()
        .position(|&s| (s - x).abs() <= 1e-9 * s.abs().max(1.0))
        .map(|i| i + 1)
}

/// The cells of one quantity at one point (`None`: the quantity has no value here).
fn quantity_cells(
    c: &DeckColumn,
    p: Option<&DeckPoint>,
    train: &dyn Fn(usize) -> String,
) -> Vec<Cell> {
    let n = if c.quantity.is_static_type() { 8 } else { 6 };
    let Some(p) = p else {
        return vec![Cell::Empty; n];
    };
    let mut v = vec![];
    for e in [&p.max, &p.min] {
        v.push(Cell::Num(e.value * c.scale, c.decimals));
        v.push(Cell::Num(ms_to_kmh(e.speed), 3));
        v.push(Cell::Text(train(e.train)));
    }
    if c.quantity.is_static_type() {
        match &p.crawl {
            Some(k) => {
                v.push(Cell::Num(k.max.value * c.scale, c.decimals));
                v.push(Cell::Num(k.min.value * c.scale, c.decimals));
            }
            None => v.extend([Cell::Empty, Cell::Empty]),
        }
    }
    v
}

/// The table's rows, one per position of `deck`; `trains` names the trains by their index.
fn rows(deck: &DeckEnvelope, trains: &[&str]) -> Vec<Vec<Cell>> {
    let train = |i: usize| trains.get(i).map_or_else(String::new, |s| s.to_string());
    deck.positions
        .iter()
        .enumerate()
        .map(|(k, &x)| {
            let support = support_at(&deck.supports, x);
            let mut row = vec![
                Cell::Num(x, 4),
                Cell::Int(span_of(&deck.supports, x)),
                support.map_or(Cell::Empty, Cell::Int),
            ];
            for c in &COLUMNS {
                let point = deck.series(c.quantity).and_then(|s| {
                    if c.quantity == Quantity::Reaction {
                        support.and_then(|i| s.points.get(i - 1))
                    } else {
                        s.points.get(k)
                    }
                });
                row.extend(quantity_cells(c, point, &train));
            }
            row
        })
        .collect()
}

/// A number as printed: fixed decimals, without a sign on a zero.
fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => s,
    }
}

/// The envelope as CSV: the [`header`] line, then one line per position.
pub fn render_csv(deck: &DeckEnvelope, trains: &[&str]) -> String {
    let mut s = header().join(",");
    s.push('\n');
    for row in rows(deck, trains) {
        let cells: Vec<String> = row
            .iter()
            .map(|c| match c {
                Cell::Num(v, d) => fixed(*v, *d),
                Cell::Int(i) => i.to_string(),
                Cell::Text(t) => crate::sanitize::csv_field(t),
                Cell::Empty => String::new(),
            })
            .collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

/// The envelope as JSON: `{"kind": "deck_envelope", "supports_m", "trains", "columns",
/// "rows"}`, each row an object keyed by the CSV's column names; numbers unrounded, empty
/// cells `null`.
pub fn render_json(deck: &DeckEnvelope, trains: &[&str]) -> String {
    let header = header();
    let rows: Vec<serde_json::Value> = rows(deck, trains)
        .into_iter()
        .map(|row| {
            let mut m = serde_json::Map::new();
            for (name, c) in header.iter().zip(row) {
                let v = match c {
                    Cell::Num(v, _) => serde_json::json!(v),
                    Cell::Int(i) => serde_json::json!(i),
                    Cell::Text(t) => serde_json::json!(t),
                    Cell::Empty => serde_json::Value::Null,
                };
                m.insert(name.clone(), v);
            }
            serde_json::Value::Object(m)
        })
        .collect();
    let doc = serde_json::json!({
        "kind": "deck_envelope",
        "supports_m": deck.supports,
        "trains": trains,
        "columns": header,
        "rows": rows,
    });
    let mut s = serde_json::to_string_pretty(&doc).unwrap_or_default();
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_and_supports_are_numbered_from_the_left() {
        let s = [0.0, 20.0, 50.0];
        assert_eq!(span_of(&s, 0.0), 1);
        assert_eq!(span_of(&s, 20.0), 1);
        assert_eq!(span_of(&s, 21.5), 2);
        assert_eq!(span_of(&s, 50.0), 2);
        assert_eq!(support_at(&s, 20.0), Some(2));
        assert_eq!(support_at(&s, 21.5), None);
    }

    #[test]
    fn the_header_has_six_columns_per_quantity_and_two_crawl_columns_per_static_one() {
        let h = header();
        assert_eq!(h.len(), 3 + 6 * 6 + 2 * 5);
        assert_eq!(h[3], "max_deflection_mm");
        assert!(h.contains(&"crawl_min_reaction_kn".to_string()));
        assert!(!h.iter().any(|c| c.starts_with("crawl_max_acceleration")));
    }

    #[test]
    fn a_negative_zero_prints_without_its_sign() {
        assert_eq!(fixed(-0.00001, 4), "0.0000");
        assert_eq!(fixed(-0.5, 1), "-0.5");
    }
}
