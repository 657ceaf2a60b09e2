//! The envelope along the deck ([`DeckEnvelope`]) in display units, for the JSON document
//! (`analysis.deck` of `check --format json`, docs/json.md) and the per-speed deck columns of
//! `guideway sweep`. Every numeric key names its unit ([`unit_of`]: `_mm`, `_m_s2`, `_kn_m`,
//! `_kn`, `_mrad`; `_m`, `_kmh`, `_s` for positions, speeds and times); trains by name. Only
//! re-shapes the analysis, never recomputes.

use crate::analysis::{Analysis, DeckEnvelope, OutputExtreme};
use crate::dynamics::Quantity;
use crate::units::ms_to_kmh;
use serde_json::{Map, Value, json};

/// How a quantity reads in display units: its key suffix, the factor from SI and its symbol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    /// Key suffix without the leading `_`: `mm`, `m_s2`, `kn_m`, `kn`, `mrad`.
    pub suffix: &'static str,
    /// Display value = SI value × `scale`.
    pub scale: f64,
    /// Unit symbol: "mm", "m/s²", "kN·m", "kN", "mrad".
    pub symbol: &'static str,
}

/// The display unit of `q`: deflection mm, acceleration m/s², bending moment kN·m, shear and
/// reaction kN, rotation mrad.
pub fn unit_of(q: Quantity) -> DisplayUnit {
    let (suffix, scale, symbol) = match q {
        Quantity::Deflection => ("mm", 1e3, "mm"),
        Quantity::Acceleration => ("m_s2", 1.0, "m/s²"),
        Quantity::BendingMoment => ("kn_m", 1e-3, "kN·m"),
        Quantity::Shear => ("kn", 1e-3, "kN"),
        Quantity::Reaction => ("kn", 1e-3, "kN"),
        Quantity::Rotation => ("mrad", 1e3, "mrad"),
    };
    DisplayUnit {
        suffix,
        scale,
        symbol,
    }
}

/// The quantity's name as in the JSON (`deflection`, `bending_moment`, ...).
pub fn name_of(q: Quantity) -> String {
    serde_json::to_value(q)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

fn train_name(a: &Analysis, t: usize) -> Value {
    Value::String(a.trains.get(t).map(|t| t.name.clone()).unwrap_or_default())
}

/// `{side}_{suffix}`, `{side}_speed_kmh`, `{side}_time_s`, `{side}_head_m`, `{side}_train` of
/// one extreme into `m`.
fn put_extreme(
    m: &mut Map<String, Value>,
    a: &Analysis,
    side: &str,
    u: DisplayUnit,
    e: &OutputExtreme,
) {
    m.insert(format!("{side}_{}", u.suffix), json!(e.value * u.scale));
    m.insert(format!("{side}_speed_kmh"), json!(ms_to_kmh(e.speed)));
    m.insert(format!("{side}_time_s"), json!(e.time));
    m.insert(format!("{side}_head_m"), json!(e.head));
    m.insert(format!("{side}_train"), train_name(a, e.train));
}

/// The deck envelope of `a` as the `analysis.deck` object of the JSON document: positions,
/// supports, and per quantity its name, unit, the governing position (largest magnitude, with
/// its case), the largest maximum and smallest minimum along the deck, and every position's
/// signed maximum and minimum with their case and the crawl's (static-type quantities). `None`
/// without a deck envelope.
pub fn deck_json(a: &Analysis) -> Option<Value> {
    let deck: &DeckEnvelope = a.deck.as_ref()?;
    let quantities: Vec<Value> = deck
        .series
        .iter()
        .map(|s| {
            let u = unit_of(s.quantity);
            let points: Vec<Value> = s
                .points
                .iter()
                .map(|p| {
                    let mut m = Map::new();
                    m.insert("x_m".into(), json!(p.x));
                    put_extreme(&mut m, a, "max", u, &p.max);
                    put_extreme(&mut m, a, "min", u, &p.min);
                    if let Some(c) = &p.crawl {
                        for (side, e) in [("crawl_max", &c.max), ("crawl_min", &c.min)] {
                            m.insert(format!("{side}_{}", u.suffix), json!(e.value * u.scale));
                            m.insert(format!("{side}_head_m"), json!(e.head));
                            m.insert(format!("{side}_train"), train_name(a, e.train));
                        }
                    }
                    Value::Object(m)
                })
                .collect();
            let mut q = Map::new();
            q.insert("quantity".into(), Value::String(name_of(s.quantity)));
            q.insert("unit".into(), Value::String(u.symbol.into()));
            if let Some(g) = s.governing() {
                let mut m = Map::new();
                m.insert("x_m".into(), json!(g.x));
                put_extreme(&mut m, a, "peak", u, &g.peak());
                q.insert("governing".into(), Value::Object(m));
            }
            if let (Some(hi), Some(lo)) = (s.largest_max(), s.smallest_min()) {
                q.insert(
                    "largest_max".into(),
                    json!({"x_m": hi.x, format!("max_{}", u.suffix): hi.max.value * u.scale}),
                );
                q.insert(
                    "smallest_min".into(),
                    json!({"x_m": lo.x, format!("min_{}", u.suffix): lo.min.value * u.scale}),
                );
            }
            q.insert("points".into(), Value::Array(points));
            Value::Object(q)
        })
        .collect();
    Some(json!({
        "positions_m": deck.positions,
        "supports_m": deck.supports,
        "quantities": quantities,
    }))
}

/// The deck quantities of the per-speed `sweep` columns, in column order.
pub const SWEEP_QUANTITIES: [Quantity; 4] = [
    Quantity::Deflection,
    Quantity::Acceleration,
    Quantity::BendingMoment,
    Quantity::Shear,
];

/// The names of the per-speed deck columns of `guideway sweep`, in order: for each of
/// [`SWEEP_QUANTITIES`], `deck_max_{name}_{unit}`, `deck_max_{name}_x_m`, `deck_min_{name}_{unit}`,
/// `deck_min_{name}_x_m` (`deck_max_deflection_mm`, `deck_max_deflection_x_m`, ...).
pub fn sweep_columns() -> Vec<String> {
    let mut v = vec![];
    for q in SWEEP_QUANTITIES {
        let (name, u) = (name_of(q), unit_of(q));
        for side in ["max", "min"] {
            v.push(format!("deck_{side}_{name}_{}", u.suffix));
            v.push(format!("deck_{side}_{name}_x_m"));
        }
    }
    v
}

/// The values of [`sweep_columns`] at speed index `i` and train `t`, in display units: per
/// quantity the signed maximum over every deck position at that speed and its x (m), then the
/// signed minimum and its x. NaN where the deck has no such entry.
pub fn sweep_values(deck: &DeckEnvelope, i: usize, t: usize) -> Vec<f64> {
    let mut v = vec![];
    for q in SWEEP_QUANTITIES {
        let u = unit_of(q);
        match deck.at_speed(i, t, q) {
            Some(p) => v.extend([
                p.max.value * u.scale,
                p.max.x,
                p.min.value * u.scale,
                p.min.x,
            ]),
            None => v.extend([f64::NAN; 4]),
        }
    }
    v
}
