//! The train library: the high-speed maglev train of Ji et al. (2024), lookup by name, and
//! the JSON view of `trains show`.
//!
//! Source: Ji et al. (2024), Sensors 24, 5527, sections 3 to 5: sections of L_car = 24.768 m
//! carrying F_car = 690 kN, as N equal forces per section (the centres of N equal segments)
//! or uniformly distributed. Tolerance: 1e-9 m and 1e-6 N (a few sums of exact decimals).

use guideway::trains::{TrainView, by_name, library, maglev_hsm, resolve};

#[test]
fn maglev_five_sections_four_forces() {
    // 5 sections x 4 forces = 20 forces of 690 / 4 = 172.5 kN, total 5 * 690 = 3450 kN.
    // Spacing 24.768 / 4 = 6.192 m; first force at 6.192 / 2 = 3.096 m; last at
    // 4 * 24.768 + 3.5 * 6.192 = 99.072 + 21.672 = 120.744 m.
    let t = maglev_hsm(5, Some(4)).unwrap();
    assert_eq!(t.forces.len(), 20);
    assert!(t.forces.iter().all(|p| (p.force - 172.5e3).abs() < 1e-6));
    assert!((t.total_force() - 3450e3).abs() < 1e-6);
    assert!((t.forces[0].offset - 3.096).abs() < 1e-9);
    assert!((t.length() - 120.744).abs() < 1e-9);
    let lib = by_name("maglev-hsm").unwrap();
    assert_eq!(lib.train, t);
    // Characteristic lengths: the section 24.768 m and the force spacing 6.192 m.
    assert_eq!(lib.characteristic_lengths.len(), 2);
    assert!((lib.characteristic_lengths[1].1 - 6.192).abs() < 1e-12);
}

#[test]
fn maglev_distributed() {
    // 5 patches of 690 / 24.768 = 27.8585 kN/m over 24.768 m each: total 3450 kN, length
    // 5 * 24.768 = 123.84 m.
    let t = maglev_hsm(5, None).unwrap();
    assert!(t.forces.is_empty());
    assert_eq!(t.patches.len(), 5);
    assert!((t.patches[0].intensity - 690e3 / 24.768).abs() < 1e-6);
    assert!((t.total_force() - 3450e3).abs() < 1e-6);
    assert!((t.length() - 123.84).abs() < 1e-9);
    let lib = by_name("Maglev-HSM-5-Distributed").unwrap();
    assert_eq!(lib.train, t);
    assert_eq!(lib.characteristic_lengths.len(), 1);
}

#[test]
fn library_lists_hslm_and_maglev() {
    let ids: Vec<&str> = library().iter().map(|t| t.id).collect();
    assert_eq!(ids[0], "hslm-a1");
    assert_eq!(ids[9], "hslm-a10");
    assert!(ids.contains(&"maglev-hsm"));
    // The listing's description carries the numbers of the HSLM test (A4: 44 axles, 8360 kN).
    let a4 = &library()[3];
    assert!(a4.description.contains("44 axles") && a4.description.contains("8360 kN"));
    assert!(a4.source.contains("EN 1991-2:2003"));
}

#[test]
fn resolve_single_and_group() {
    assert_eq!(resolve("HSLM-A").unwrap().len(), 10);
    let one = resolve("hslm-a2").unwrap();
    assert_eq!(one.len(), 1);
    assert_eq!(one[0].id, "hslm-a2");
    assert!(resolve("thalys").is_none());
}

#[test]
fn trains_show_json() {
    // HSLM-A2: first axle 0 m at 200 kN; 48 axles; total 9600 kN; length 398.525 m.
    let t = by_name("hslm-a2").unwrap();
    let j = serde_json::to_value(TrainView::new(&t.train, &t.characteristic_lengths)).unwrap();
    assert_eq!(j["name"], "HSLM-A2");
    assert_eq!(j["forces"].as_array().unwrap().len(), 48);
    assert_eq!(j["forces"][0]["offset_m"], 0.0);
    assert_eq!(j["forces"][0]["load_kn"], 200.0);
    assert_eq!(j["forces"][47]["offset_m"], 398.525);
    assert_eq!(j["force_count"], 48);
    assert!((j["total_kn"].as_f64().unwrap() - 9600.0).abs() < 1e-9);
    assert_eq!(j["length_m"], 398.525);
    assert_eq!(j["characteristic_lengths"][0]["length_m"], 19.0);
    // The distributed maglev train shows its patches and no forces.
    let d = by_name("maglev-hsm-2-distributed").unwrap();
    let j = serde_json::to_value(TrainView::new(&d.train, &d.characteristic_lengths)).unwrap();
    assert_eq!(j["forces"].as_array().unwrap().len(), 0);
    assert_eq!(j["patches"].as_array().unwrap().len(), 2);
    assert_eq!(j["patches"][1]["offset_m"], 24.768);
}
