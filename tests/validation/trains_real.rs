//! Real high-speed trains of the library against their published axle lists, and the trains
//! EN 1991-2:2003 Table 6.4 requires for a structure.
//!
//! Sources (axle offsets in m behind the first axle, static axle loads):
//! - AVE: CALDINTAV (Universidad Politécnica de Madrid), repository `khanh-nguyen-gia/caldintav`,
//!   `caldintav/trains/ave.def`, commit `06ff19d4e852d1f1e3b36d98ab12fa22a0f6363e` (52 lines of
//!   offset, N);
//! - ICE 2 and Talgo 350: IAPF (2007) Annex C, C.2, as transcribed in repository `xcfem/xc`,
//!   `python_modules/actions/railway_traffic/IAPF_rail_load_models.py`, commit
//!   `02e597dddc9b7fecd3c01f9541c04dc17ba1762b` (lists of [offset, N]).
//!
//! - ICE 3 / Velaro E (AVE S103) and Shinkansen series 300: the vehicle models of TTB-2D
//!   (D. Cantero, NTNU), repository `DanielCanteroNTNU/TTB-2D`, commit
//!   `ebb0721dd9a7f4473d167b3f3d847b787aea79f1`: `TrainProp_AVE_S103_ICE3_Velaro_E_C1.m`,
//!   `_C2367.m`, `_C45.m`, `_C8.m` (after Goicolea 2014) with the 8-car composition of
//!   `A01_Train.m`, and `TrainProp_ShinkansenS300.m` (after Wu and Yang 2003), one car, sixteen
//!   of which make the train. Each car: body mass m_b, two bogies of m_g, four wheelsets of m_w,
//!   bogie centres L apart, wheelbase b, `Le` from a bogie centre to the coupling; an axle
//!   carries m_b / 4 + m_g / 2 + m_w (centred bodies), times g = 9.81 m/s^2;
//! - EN 1991-2:2003 Annex D, fatigue traffic types 3 and 4 (high-speed passenger trains): KTH's
//!   BeamStat_rail, repository `addeKTH/BeamStat_rail`, `trains.js`, commit
//!   `8b19cdacd0fb1ff5604726cad2396a9d5e1d74cd` (`FT3`, `FT4`: front overhang, axle spacings,
//!   rear overhang and axle loads in kN per vehicle).
//!
//! Only one citable list was found for each train, so no list is checked against a second one;
//! the checks here are the counts, totals and lengths summed by hand from those sources, a few
//! axles read off them, and each declared regular length against the distances that repeat in
//! the list (`regular_spacings`). Tolerances: 1e-9 m for offsets and lengths, 1e-6 kN for totals
//! (sums of a few dozen decimals given to 0.001 m and 0.0001 kN).
//!
//! Table 6.4 (EN 1991-2:2003, application of HSLM-A and HSLM-B): simple spans under 7 m take
//! HSLM-B, simple spans of 7 m or more and continuous or complex structures HSLM-A1 to A10,
//! complex structures with significant floor modes HSLM-B as well.

use guideway::trains::required::{Structure, required_trains};
use guideway::trains::{TrainView, by_name, info, library, real_train, regular_spacings};

/// (id, axles, total kN, first to last axle m, [(axle number, offset m, load kN)]).
type Expected = (&'static str, usize, f64, f64, [(usize, f64, f64); 3]);

const EXPECTED: [Expected; 7] = [
    // AVE: 2 units x 26 axles, 2 x 4214.6 = 8429.2 kN (see `ave_total_by_hand`); last axle
    // 393.31 m.
    (
        "ave",
        52,
        8429.2,
        393.31,
        [(1, 0.0, 172.1), (5, 20.28, 131.6), (27, 200.15, 172.1)],
    ),
    // ICE 2: 8 power-car axles of 195 kN and 48 trailer axles of 112 kN:
    // 8 x 195 + 48 x 112 = 1560 + 5376 = 6936 kN; last axle 350.52 m.
    (
        "ice-2",
        56,
        6936.0,
        350.52,
        [(1, 0.0, 195.0), (5, 19.31, 112.0), (53, 336.06, 195.0)],
    ),
    // Talgo 350: 40 axles of 170 kN = 6800 kN; last axle 356.05 m.
    (
        "talgo-350",
        40,
        6800.0,
        356.05,
        [(1, 0.0, 170.0), (6, 28.10, 170.0), (21, 181.60, 170.0)],
    ),
    // ICE 3 (TTB-2D): cars 1, 2, 3, 6, 7, 8 of 47800 + 2 x 3500 + 4 x 1800 = 62000 kg, cars 4
    // and 5 of 41200 + 7000 + 7200 = 55400 kg: 6 x 62000 + 2 x 55400 = 482800 kg, x 9.81 =
    // 4736.268 kN on 8 x 4 = 32 axles. Car pitch 3.7 + 17.375 + 3.7 = 24.775 m; first to last
    // axle 7 x 24.775 + 17.375 + 2.5 = 193.3 m. Axle loads: (47800 / 4 + 3500 / 2 + 1800) x 9.81
    // = 15500 x 9.81 = 152.055 kN; car 4: (41200 / 4 + 1750 + 1800) x 9.81 = 135.8685 kN, its
    // first axle at 3 x 24.775 = 74.325 m.
    (
        "ice-3",
        32,
        4736.268,
        193.3,
        [
            (1, 0.0, 152.055),
            (13, 74.325, 135.8685),
            (32, 193.3, 152.055),
        ],
    ),
    // Shinkansen 300 (TTB-2D): a car of 41750 + 2 x 3040 + 4 x 1780 = 54950 kg, sixteen cars
    // 879200 kg, x 9.81 = 8624.952 kN on 64 axles of (41750 / 4 + 3040 / 2 + 1780) x 9.81 =
    // 134.764875 kN. Car pitch 3.75 + 17.5 + 3.75 = 25 m; first to last axle 15 x 25 + 17.5 +
    // 2.5 = 395 m; the second car's first axle at 25 m.
    (
        "shinkansen-300",
        64,
        8624.952,
        395.0,
        [
            (3, 17.5, 134.764875),
            (5, 25.0, 134.764875),
            (64, 395.0, 134.764875),
        ],
    ),
    // Annex D type 3 (BeamStat_rail FT3): power cars of 4 x 200 kN, 13 coaches of 4 x 150 kN:
    // 8 x 200 + 52 x 150 = 9400 kN on 60 axles. Power car 4.7 + 3 + 8.46 + 3 + 2.0 = 21.16 m,
    // coach 26.4 m; the rear power car's last axle 21.16 + 13 x 26.4 + 2.0 + 3 + 8.46 + 3 =
    // 380.82 m from the front, the first axle at 4.7 m: 376.12 m. The first coach axle at
    // 21.16 + 2.45 - 4.7 = 18.91 m, the rear power car's first at 21.16 + 343.2 + 2.0 - 4.7 =
    // 361.66 m.
    (
        "en-fatigue-type-3",
        60,
        9400.0,
        376.12,
        [(4, 14.46, 200.0), (5, 18.91, 150.0), (57, 361.66, 200.0)],
    ),
    // Annex D type 4 (BeamStat_rail FT4): 30 axles of 170 kN = 5100 kN. Power car 3.5 + 3 + 11
    // + 3 + 1.65 = 22.15 m, end trailers 1.65 + 3 + 15.7 + 1.5 = 21.85 m, eight trailers of
    // 1.5 + 15.7 + 1.5 = 18.7 m: 2 x 22.15 + 2 x 21.85 + 8 x 18.7 = 237.6 m over the ends, the
    // first and last axles 3.5 m inside them: 230.6 m. The end trailer's own bogie at 22.15 +
    // 1.65 - 3.5 = 20.3 m, the first shared bogie's axles at 22.15 + 21.85 - 1.5 - 3.5 = 39.0 m
    // and 42.0 m.
    (
        "en-fatigue-type-4",
        30,
        5100.0,
        230.6,
        [(5, 20.3, 170.0), (7, 39.0, 170.0), (8, 42.0, 170.0)],
    ),
];

#[test]
fn counts_totals_lengths_and_sample_axles() {
    for (id, axles, total_kn, length, samples) in EXPECTED {
        let t = by_name(id).unwrap_or_else(|| panic!("{id} is not in the library"));
        assert_eq!(t.id, id);
        assert_eq!(t.train.forces.len(), axles, "{id} axles");
        assert!(
            (t.train.total_force() / 1e3 - total_kn).abs() < 1e-6,
            "{id}: total {} kN, expected {total_kn} kN",
            t.train.total_force() / 1e3
        );
        assert!(
            (t.train.length() - length).abs() < 1e-9,
            "{id}: length {} m",
            t.train.length()
        );
        for (n, x, kn) in samples {
            let p = t.train.forces[n - 1];
            assert!(
                (p.offset - x).abs() < 1e-9 && (p.force / 1e3 - kn).abs() < 1e-9,
                "{id} axle {n}: {} m, {} kN; expected {x} m, {kn} kN",
                p.offset,
                p.force / 1e3
            );
        }
    }
}

#[test]
fn ave_total_by_hand() {
    // Per unit of 26 axles, counted in ave.def: 4 x 172.1 + 4 x 170.7 + 4 x 131.6 + 4 x 161.9
    // + 4 x 169.2 + 4 x 167.9 + 2 x 160.5 = 688.4 + 682.8 + 526.4 + 647.6 + 676.8 + 671.6
    // + 321.0 = 4214.6 kN; 8429.2 kN for two units.
    let t = real_train("ave").unwrap();
    let unit: f64 = t.axles[..26].iter().map(|a| a.1).sum();
    assert!((unit - 4214.6).abs() < 1e-6, "one unit {unit} kN");
    // The second unit repeats the first 200.15 m behind it.
    for (a, b) in t.axles[..26].iter().zip(&t.axles[26..]) {
        assert!((b.0 - a.0 - 200.15).abs() < 1e-9 && a.1 == b.1);
    }
}

#[test]
fn declared_regular_lengths_repeat_in_the_axle_lists() {
    for id in [
        "ave",
        "ice-2",
        "talgo-350",
        "ice-3",
        "shinkansen-300",
        "en-fatigue-type-3",
        "en-fatigue-type-4",
    ] {
        let t = by_name(id).unwrap();
        assert!(!t.characteristic_lengths.is_empty(), "{id}");
        let found = regular_spacings(&t.train, 3);
        for (name, d) in &t.characteristic_lengths {
            assert!(
                found.iter().any(|(_, s)| (s - d).abs() < 1e-9),
                "{id}: declared {name} = {d} m not among {found:?}"
            );
        }
    }
    // For the AVE and the ICE 2 the declared length is the most repeated distance.
    assert!((regular_spacings(&by_name("ave").unwrap().train, 1)[0].1 - 18.7).abs() < 1e-9);
    assert!((regular_spacings(&by_name("ice-2").unwrap().train, 1)[0].1 - 26.4).abs() < 1e-9);
}

#[test]
fn every_library_train_names_its_source() {
    for t in library() {
        assert!(!t.source.is_empty(), "{}", t.id);
    }
    assert!(info("ICE-2").unwrap().source.contains("IAPF"));
    assert!(
        info("ave")
            .unwrap()
            .source
            .contains("caldintav/trains/ave.def")
    );
    let t = by_name("talgo-350").unwrap();
    let v = TrainView::new(&t.train, &t.characteristic_lengths)
        .with_source(info("talgo-350").unwrap().source);
    let j = serde_json::to_value(&v).unwrap();
    assert_eq!(j["forces"][0]["offset_m"], 0.0);
    assert_eq!(j["forces"][0]["load_kn"], 170.0);
    assert!(j["source"].as_str().unwrap().contains("xcfem/xc"));
}

#[test]
fn table_6_4_required_trains() {
    let all_a: Vec<String> = (1..=10).map(|k| format!("hslm-a{k}")).collect();
    // Simple spans: HSLM-B below 7 m, all ten HSLM-A from 7 m.
    let r = required_trains(Structure::SimplySupported, 5.0).unwrap();
    assert_eq!(r.ids, vec!["hslm-b"]);
    assert!(r.clause.contains("Table 6.4"));
    let r = required_trains(Structure::SimplySupported, 20.0).unwrap();
    assert_eq!(r.ids, all_a);
    assert!(r.reason.contains("Annex E"));
    // Continuous and complex structures: all ten whatever the span.
    assert_eq!(
        required_trains(Structure::Continuous, 5.0).unwrap().ids,
        all_a
    );
    let c = required_trains(Structure::Complex { floor_modes: false }, 30.0).unwrap();
    assert_eq!(c.ids, all_a);
    let f = required_trains(Structure::Complex { floor_modes: true }, 30.0).unwrap();
    assert_eq!(f.ids.len(), 11);
    assert_eq!(f.ids[10], "hslm-b");
}

#[test]
fn missing_trains_are_named() {
    let r = required_trains(Structure::SimplySupported, 20.0)
        .unwrap()
        .with_real_trains(["ICE-2"]);
    assert_eq!(r.ids.len(), 11);
    assert!(r.reason.contains("ICE-2"));
    // One arbitrary train leaves ten missing.
    let m = r.missing(["HSLM-A4"]);
    assert_eq!(m.len(), 10);
    assert!(!m.contains(&"hslm-a4".to_string()));
    assert!(m.contains(&"ice-2".to_string()));
    // The whole set leaves nothing missing, whatever the spelling.
    let run: Vec<String> = (1..=10)
        .map(|k| format!("HSLM_A{k}"))
        .chain(["ice 2".to_string()])
        .collect();
    assert!(r.missing(run.iter().map(String::as_str)).is_empty());
}

/// Annex D type 3's coach as read here (2.45 m from the coach end to the first axle, 2.5 m
/// wheelbase) against BeamStat_rail's order of the same chain (2.5 m end, 2.45 m wheelbase),
/// which would put every coach axle 0.05 m off (the first coach axle at 21.16 + 2.5 - 4.7 =
/// 18.96 m, not 18.91 m). The reading follows the ICE 2 list of IAPF (via `xcfem/xc`, the
/// library's `ice-2`), whose 26.4 m coaches type 3 stands for: a 2.5 m wheelbase and
/// 2 x 2.45 = 4.9 m between the axles either side of a coupling.
#[test]
fn annex_d_type_3_coaches_follow_the_ice_2_wheelbase() {
    let t3 = real_train("en-fatigue-type-3").unwrap();
    let ice2 = real_train("ice-2").unwrap();
    // ICE 2: axles 7 and 8 (40.81, 45.71 m) either side of the first trailer coupling, axles 5
    // and 6 (19.31, 21.81 m) one bogie.
    assert!((ice2.axles[8].0 - ice2.axles[7].0 - 4.9).abs() < 1e-9);
    assert!((ice2.axles[5].0 - ice2.axles[4].0 - 2.5).abs() < 1e-9);
    // Type 3, coaches 1 and 2: axles 5 to 12.
    let x: Vec<f64> = t3.axles[4..12].iter().map(|a| a.0).collect();
    assert!((x[0] - 18.91).abs() < 1e-9, "{x:?}");
    assert!((x[1] - x[0] - 2.5).abs() < 1e-9, "wheelbase: {x:?}");
    assert!((x[2] - x[1] - 16.5).abs() < 1e-9, "{x:?}");
    assert!(
        (x[4] - x[3] - 4.9).abs() < 1e-9,
        "across the coupling: {x:?}"
    );
    assert!((x[4] - x[0] - 26.4).abs() < 1e-9, "coach length: {x:?}");
}

/// The TTB-2D cars as strung: ICE 3 bogies 17.375 m apart with a 2.5 m wheelbase and 7.4 m
/// (2 x 3.7 m) between bogie centres across a coupling; the sixteen Shinkansen cars identical,
/// 25 m apart.
#[test]
fn ttb_2d_cars_keep_their_bogie_geometry() {
    let ice3 = real_train("ice-3").unwrap();
    for car in ice3.axles.chunks(4) {
        let x: Vec<f64> = car.iter().map(|a| a.0).collect();
        assert!((x[1] - x[0] - 2.5).abs() < 1e-9 && (x[3] - x[2] - 2.5).abs() < 1e-9);
        assert!((x[2] - x[0] - 17.375).abs() < 1e-9, "{x:?}");
    }
    for w in ice3.axles.chunks(4).collect::<Vec<_>>().windows(2) {
        let rear = 0.5 * (w[0][2].0 + w[0][3].0);
        let front = 0.5 * (w[1][0].0 + w[1][1].0);
        assert!((front - rear - 7.4).abs() < 1e-9, "{rear} -> {front}");
    }
    let s300 = real_train("shinkansen-300").unwrap();
    let first = &s300.axles[..4];
    for (k, car) in s300.axles.chunks(4).enumerate() {
        for (a, b) in car.iter().zip(first) {
            assert!((a.0 - b.0 - 25.0 * k as f64).abs() < 1e-9 && a.1 == b.1);
        }
    }
}

/// `guideway trains` lists every real train of the library with its source, as
/// `library()` gives them (the listing prints id, description and source on one line).
#[test]
fn the_new_trains_are_listed_with_their_sources() {
    for (id, source) in [
        ("ice-3", "DanielCanteroNTNU/TTB-2D"),
        ("shinkansen-300", "TrainProp_ShinkansenS300.m"),
        ("en-fatigue-type-3", "addeKTH/BeamStat_rail"),
        (
            "en-fatigue-type-4",
            "8b19cdacd0fb1ff5604726cad2396a9d5e1d74cd",
        ),
    ] {
        let t = info(id).unwrap_or_else(|| panic!("{id} is not listed"));
        assert!(t.source.contains(source), "{id}: {}", t.source);
        assert!(t.description.contains("regular length"), "{id}");
    }
    assert!(
        info("ice-3")
            .unwrap()
            .source
            .contains("ebb0721dd9a7f4473d167b3f3d847b787aea79f1")
    );
}
