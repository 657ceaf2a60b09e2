//! Per-speed sweep results as CSV: one row per speed, evaluation point and train.
//! Columns are a contract: `speed_kmh,eta,point,x_m,max_deflection_mm,static_deflection_mm,
//! daf,max_acceleration_m_s2`, then added columns: `alpha,train,max_deflection_time_s,
//! max_acceleration_time_s` ([`HEADER`]), then, when the analysis has the envelope along the
//! deck, the per-speed deck columns ([`super::deck::sweep_columns`]): for deflection (mm),
//! acceleration (m/s²), bending moment (kN·m) and shear (kN), `deck_max_<quantity>_<unit>`,
//! the largest signed value over every deck position (every span/20, supports included) and
//! over time at that speed for that train, and `deck_max_<quantity>_x_m`, its position; then
//! `deck_min_...`, the smallest signed value and its position (signs as computed: deflection
//! and acceleration downward positive, sagging moment positive, shear positive where the
//! moment grows toward +x). They are the same for every point of a speed and train. Text
//! cells that a spreadsheet would run as a formula are neutralised
//! ([`crate::sanitize::csv_cell`]).

use crate::analysis::Analysis;
use crate::model::Design;
use crate::units::ms_to_kmh;

pub const HEADER: &str = "speed_kmh,eta,point,x_m,max_deflection_mm,static_deflection_mm,daf,max_acceleration_m_s2,alpha,train,max_deflection_time_s,max_acceleration_time_s";

/// A text cell (point label, train name): neutralised against spreadsheet formulas (`=`, `+`,
/// `-`, `@`, tab or CR first get a leading `'`) and quoted when it holds `,`, `"`, LF or CR.
fn quote(s: &str) -> String {
    crate::sanitize::csv_field(s)
}

/// The header line (without its newline): [`HEADER`], then the deck columns when `deck`.
pub fn header(deck: bool) -> String {
    let mut h = HEADER.to_string();
    if deck {
        for c in super::deck::sweep_columns() {
            h.push(',');
            h.push_str(&c);
        }
    }
    h
}

pub fn render(design: &Design, analysis: &Analysis) -> String {
    let d = &analysis.derived;
    let mut s = String::with_capacity(256 * analysis.speeds.len() * design.points.len());
    s.push_str(&header(analysis.deck.is_some()));
    s.push('\n');
    for (t, tr) in analysis.trains.iter().enumerate() {
        for (i, &v) in analysis.speeds.iter().enumerate() {
            let eta = d.eta_at(v);
            let alpha = d.alpha_at(v);
            // Values to 6 decimals, positions to 4 (as x_m).
            let deck: String = match &analysis.deck {
                Some(deck) => super::deck::sweep_values(deck, i, t)
                    .chunks(2)
                    .map(|c| format!(",{:.6},{:.4}", c[0], c[1]))
                    .collect(),
                None => String::new(),
            };
            for (j, p) in design.points.iter().enumerate() {
                let r = &tr.sweep.speeds[i].points[j];
                s.push_str(&format!(
                    "{:.3},{:.5},{},{:.4},{:.6},{:.6},{:.5},{:.6},{:.5},{},{:.5},{:.5}{deck}\n",
                    ms_to_kmh(v),
                    eta,
                    quote(&p.label),
                    p.x,
                    r.max_deflection * 1e3,
                    r.static_deflection * 1e3,
                    r.daf,
                    r.max_acceleration,
                    alpha,
                    quote(&tr.name),
                    r.max_deflection_time,
                    r.max_acceleration_time
                ));
            }
        }
    }
    s
}
