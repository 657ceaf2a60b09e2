//! The envelope along the deck as the binary writes it: `analysis.deck` of `check --format
//! json` (docs/json.md) and the per-speed deck columns of `guideway sweep` (README, the module
//! doc of `src/format/csv.rs`), each against the library's own numbers for the same file and,
//! where one exists, a closed form.
//!
//! Case: one 20 m span, m = 12 t/m, f1 = 5 Hz, 2 % damping, 3 modes, a single force P = 100 kN
//! at 20 to 60 km/h. Closed form (Timoshenko and Gere 1961, simple span under one force): the
//! exact quasi-static crawl's largest mid-span moment is P l / 4 = 500 kN·m (to round-off,
//! 1e-9: the crawl is exact by influence lines), and its largest end shear P = 100 kN.

use crate::support::{assert_close, guideway};
use guideway::dynamics::Quantity;
use guideway::pipeline::{self, PathPolicy, RulesSource};
use serde_json::Value;
use std::path::Path;

const DESIGN: &str = "project: {name: deck outputs}
bridge: {spans: [20 m], mass: 12 t/m, f1: 5 Hz, damping: 2 %, modes: {count: 3}}
train: {name: P, forces: [{offset: 0 m, load: 100 kN}]}
speeds: {design: 50 km/h, sweep: {from: 20 km/h, to: 60 km/h, step: 10 km/h}}
rules: rules.yaml
";

const RULES: &str = "id: deck-out
title: deck outputs
version: 1
source: test
checks:
  - {code: ACC, title: acceleration, clause: t, kind: max_acceleration, limit: 3.5, speed_factor: 1.0}
";

fn folder() -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("d.yaml");
    std::fs::write(&d, DESIGN).unwrap();
    std::fs::write(dir.path().join("rules.yaml"), RULES).unwrap();
    (dir, d)
}

fn json_of(args: &[&str]) -> Value {
    let out = guideway(args);
    assert!(
        out.status.code() == Some(0) || out.status.code() == Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

fn library_check(d: &Path) -> pipeline::Checked {
    let loaded = pipeline::load(d, RulesSource::Design, PathPolicy::DesignFolder).unwrap();
    pipeline::check(loaded, &()).unwrap()
}

#[test]
fn check_json_carries_the_deck_envelope_with_units_in_its_keys() {
    let (_dir, d) = folder();
    let json = json_of(&["check", d.to_str().unwrap(), "--format", "json"]);
    let deck = &json["analysis"]["deck"];
    let positions = deck["positions_m"].as_array().expect("positions");
    assert_eq!(positions.len(), 21);
    assert_eq!(deck["supports_m"], serde_json::json!([0.0, 20.0]));
    let quantities = deck["quantities"].as_array().expect("quantities");
    let names: Vec<&str> = quantities
        .iter()
        .map(|q| q["quantity"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "deflection",
            "acceleration",
            "bending_moment",
            "shear",
            "rotation",
            "reaction"
        ]
    );
    let units: Vec<&str> = quantities
        .iter()
        .map(|q| q["unit"].as_str().unwrap())
        .collect();
    assert_eq!(units, ["mm", "m/s²", "kN·m", "kN", "mrad", "kN"]);

    let moment = &quantities[2]["points"][10];
    assert_eq!(moment["x_m"], 10.0);
    for key in [
        "max_kn_m",
        "max_speed_kmh",
        "max_time_s",
        "max_head_m",
        "min_kn_m",
        "min_speed_kmh",
        "min_time_s",
        "min_head_m",
        "crawl_max_kn_m",
        "crawl_max_head_m",
        "crawl_min_kn_m",
        "crawl_min_head_m",
    ] {
        assert!(moment[key].is_number(), "{key} in {moment}");
    }
    assert_eq!(moment["max_train"], "P");
    assert_eq!(moment["crawl_max_train"], "P");
    // Closed forms of the crawl: P l / 4 at mid-span, P at an end.
    assert_close(moment["crawl_max_kn_m"].as_f64().unwrap(), 500.0, 1e-9, 0.0);
    let end_shear = &quantities[3]["points"][0];
    let v = end_shear["crawl_max_kn"].as_f64().unwrap();
    let w = end_shear["crawl_min_kn"].as_f64().unwrap();
    assert_close(v.abs().max(w.abs()), 100.0, 1e-9, 0.0);
    // Acceleration has no crawl; reactions are at the supports only.
    let acc = &quantities[1]["points"][10];
    assert!(acc["max_m_s2"].is_number() && acc.get("crawl_max_m_s2").is_none());
    assert_eq!(quantities[5]["points"].as_array().unwrap().len(), 2);
    assert!(quantities[5]["points"][0]["max_kn"].is_number());
    assert!(quantities[4]["points"][0]["max_mrad"].is_number());

    // Against the library: the same numbers, scaled to the units of the keys.
    let checked = library_check(&d);
    let lib = checked.analysis.deck.as_ref().expect("deck");
    let m = lib.series(Quantity::BendingMoment).unwrap().points[10];
    assert_eq!(moment["max_kn_m"].as_f64().unwrap(), m.max.value * 1e-3);
    assert_eq!(moment["min_kn_m"].as_f64().unwrap(), m.min.value * 1e-3);
    let a = lib.series(Quantity::Acceleration).unwrap();
    let g = a.governing().unwrap();
    let governing = &quantities[1]["governing"];
    assert_eq!(governing["x_m"].as_f64().unwrap(), g.x);
    assert_eq!(governing["peak_m_s2"].as_f64().unwrap(), g.peak().value);
    assert_eq!(governing["peak_train"], "P");
    let hi = lib
        .series(Quantity::Deflection)
        .unwrap()
        .largest_max()
        .unwrap();
    assert_eq!(quantities[0]["largest_max"]["x_m"].as_f64().unwrap(), hi.x);
    assert_eq!(
        quantities[0]["largest_max"]["max_mm"].as_f64().unwrap(),
        hi.max.value * 1e3
    );
}

#[test]
fn sweep_appends_the_per_speed_deck_columns_after_the_contract() {
    let (_dir, d) = folder();
    let out = guideway(&["sweep", d.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let contract = [
        "speed_kmh",
        "eta",
        "point",
        "x_m",
        "max_deflection_mm",
        "static_deflection_mm",
        "daf",
        "max_acceleration_m_s2",
        "alpha",
        "train",
        "max_deflection_time_s",
        "max_acceleration_time_s",
    ];
    assert_eq!(header[..contract.len()], contract);
    let deck = [
        "deck_max_deflection_mm",
        "deck_max_deflection_x_m",
        "deck_min_deflection_mm",
        "deck_min_deflection_x_m",
        "deck_max_acceleration_m_s2",
        "deck_max_acceleration_x_m",
        "deck_min_acceleration_m_s2",
        "deck_min_acceleration_x_m",
        "deck_max_bending_moment_kn_m",
        "deck_max_bending_moment_x_m",
        "deck_min_bending_moment_kn_m",
        "deck_min_bending_moment_x_m",
        "deck_max_shear_kn",
        "deck_max_shear_x_m",
        "deck_min_shear_kn",
        "deck_min_shear_x_m",
    ];
    assert_eq!(header[contract.len()..], deck);
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 5, "five speeds, one point, one train");

    // The library's per-speed peaks for the same file, with the deck.
    let loaded = pipeline::load(&d, RulesSource::Skip, PathPolicy::DesignFolder).unwrap();
    let columns = guideway::format::deck::SWEEP_QUANTITIES;
    let a = pipeline::analyze_with_deck(&loaded.design.design, None, &(), Some(&columns)).unwrap();
    let lib = a.deck.as_ref().expect("deck");
    assert_eq!(a.speeds.len(), 5);
    for (i, row) in rows.iter().enumerate() {
        let cell = |name: &str| row[col(name)].parse::<f64>().unwrap();
        let acc = lib.at_speed(i, 0, Quantity::Acceleration).unwrap();
        // Six decimals printed for values, four for positions.
        assert_close(cell("deck_max_acceleration_m_s2"), acc.max.value, 0.0, 5e-7);
        assert_close(cell("deck_max_acceleration_x_m"), acc.max.x, 0.0, 5e-5);
        let m = lib.at_speed(i, 0, Quantity::BendingMoment).unwrap();
        assert_close(
            cell("deck_max_bending_moment_kn_m"),
            m.max.value * 1e-3,
            0.0,
            5e-7,
        );
        assert_close(cell("deck_min_bending_moment_x_m"), m.min.x, 0.0, 5e-5);
        // A single force on a simple span: the sagging moment peaks near mid-span.
        assert!((m.max.x - 10.0).abs() <= 2.0, "x = {}", m.max.x);
    }

    // The JSON rows carry the same columns, unrounded.
    let json = json_of(&["sweep", d.to_str().unwrap(), "--format", "json"]);
    let r = &json["rows"][2];
    let s = lib.at_speed(2, 0, Quantity::Shear).unwrap();
    assert_eq!(r["deck_max_shear_kn"].as_f64().unwrap(), s.max.value * 1e-3);
    assert_eq!(r["deck_max_shear_x_m"].as_f64().unwrap(), s.max.x);
    assert!(r["max_deflection_mm"].is_number(), "the old keys stay");
}
