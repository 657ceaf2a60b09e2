//! `guideway envelope`: the envelope along the deck as CSV and JSON, one row per position.
//!
//! The header is the documented contract (docs/json.md, "`guideway envelope`"). On a simple
//! span the crawl columns are the static influence-line extremes of one moving force P, whose
//! closed forms are Timoshenko and Gere, Mechanics of Materials (simply supported beam under a
//! concentrated load): the largest moment at mid-span P l / 4 (force at mid-span) and the
//! largest shear at an end P (force at that end). The continuous-beam example shows what the
//! envelope exists for: the hogging moment over the inner support and the largest deck
//! acceleration away from every mid-span.

use crate::support::{assert_close, guideway};

const HEADER: &str = "x_m,span,support,\
max_deflection_mm,max_deflection_speed_kmh,max_deflection_train,\
min_deflection_mm,min_deflection_speed_kmh,min_deflection_train,\
crawl_max_deflection_mm,crawl_min_deflection_mm,\
max_acceleration_m_s2,max_acceleration_speed_kmh,max_acceleration_train,\
min_acceleration_m_s2,min_acceleration_speed_kmh,min_acceleration_train,\
max_bending_moment_kn_m,max_bending_moment_speed_kmh,max_bending_moment_train,\
min_bending_moment_kn_m,min_bending_moment_speed_kmh,min_bending_moment_train,\
crawl_max_bending_moment_kn_m,crawl_min_bending_moment_kn_m,\
max_shear_kn,max_shear_speed_kmh,max_shear_train,\
min_shear_kn,min_shear_speed_kmh,min_shear_train,\
crawl_max_shear_kn,crawl_min_shear_kn,\
max_rotation_mrad,max_rotation_speed_kmh,max_rotation_train,\
min_rotation_mrad,min_rotation_speed_kmh,min_rotation_train,\
crawl_max_rotation_mrad,crawl_min_rotation_mrad,\
max_reaction_kn,max_reaction_speed_kmh,max_reaction_train,\
min_reaction_kn,min_reaction_speed_kmh,min_reaction_train,\
crawl_max_reaction_kn,crawl_min_reaction_kn";

/// A 20 m simple span crossed by one 100 kN force at three speeds, no rule set.
const SIMPLE_SPAN: &str = "\
bridge: {spans: [20 m], mass: 10 t/m, f1: 4 Hz, damping: 2 %}
train: {name: One force, forces: [{offset: 0 m, load: 100 kN}]}
speeds: {design: 100 km/h, sweep: {from: 50 km/h, to: 150 km/h, step: 50 km/h}}
";

/// The CSV as a header and rows of cells by column name.
struct Table {
    header: String,
    rows: Vec<Vec<String>>,
    names: Vec<String>,
}

impl Table {
    fn parse(text: &str) -> Table {
        let mut lines = text.lines();
        let header = lines.next().expect("a header").to_string();
        let names = header.split(',').map(str::to_string).collect();
        // No train name here holds a comma, so a plain split is exact.
        let rows = lines
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect();
        Table {
            header,
            rows,
            names,
        }
    }

    fn col(&self, name: &str) -> usize {
        self.names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    }

    fn cell<'a>(&self, row: &'a [String], name: &str) -> &'a str {
        &row[self.col(name)]
    }

    fn num(&self, row: &[String], name: &str) -> f64 {
        let c = self.cell(row, name);
        c.parse()
            .unwrap_or_else(|_| panic!("{name}: `{c}` is not a number"))
    }
}

fn envelope_in(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    let mut full = vec!["envelope"];
    full.extend_from_slice(args);
    crate::support::guideway_command()
        .current_dir(dir)
        .args(&full)
        .output()
        .expect("run guideway")
}

/// The CSV table of a successful `envelope` run (exit 0, or the failure with its message).
fn table_of(out: std::process::Output) -> Table {
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    Table::parse(&String::from_utf8(out.stdout).unwrap())
}

#[test]
fn envelope_csv_header_is_the_contract() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("d.yaml"), SIMPLE_SPAN).unwrap();
    let t = table_of(envelope_in(dir.path(), &["d.yaml"]));
    assert_eq!(t.header, HEADER);
    assert!(t.rows.iter().all(|r| r.len() == t.names.len()));
}

/// Timoshenko and Gere, Mechanics of Materials, simply supported beam under a concentrated
/// load P at a: M(x) = P a (l - x) / l for x >= a, so the crawl's largest mid-span moment is
/// P l / 4 = 100 kN × 20 m / 4 = 500 kN·m, and the end shear tends to P = 100 kN as the force
/// reaches the support (the reaction likewise). The crawl samples the head positions, so the
/// moment under the force at mid-span and the shear at the end are hit exactly; tolerance
/// 1e-6 relative for the four-decimal printing.
#[test]
fn timoshenko_gere_simple_span_crawl_moment_is_pl_over_4_and_end_shear_is_p() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("d.yaml"), SIMPLE_SPAN).unwrap();
    let t = table_of(envelope_in(dir.path(), &["d.yaml"]));
    // 21 positions: every span/20 with both supports, ascending, each support once.
    assert_eq!(t.rows.len(), 21);
    let x: Vec<f64> = t.rows.iter().map(|r| t.num(r, "x_m")).collect();
    assert!(x.windows(2).all(|w| w[1] > w[0]), "{x:?}");
    let supports: Vec<(f64, &str)> = t
        .rows
        .iter()
        .filter(|r| !t.cell(r, "support").is_empty())
        .map(|r| (t.num(r, "x_m"), t.cell(r, "support")))
        .collect();
    assert_eq!(supports, vec![(0.0, "1"), (20.0, "2")]);
    assert!(t.rows.iter().all(|r| t.cell(r, "span") == "1"));
    let mid = &t.rows[10];
    assert_close(t.num(mid, "x_m"), 10.0, 0.0, 1e-12);
    let (p, l) = (100.0, 20.0);
    assert_close(
        t.num(mid, "crawl_max_bending_moment_kn_m"),
        p * l / 4.0,
        1e-6,
        0.0,
    );
    let end = &t.rows[0];
    assert_close(t.num(end, "crawl_max_shear_kn"), p, 1e-6, 0.0);
    assert_close(t.num(end, "crawl_max_reaction_kn"), p, 1e-6, 0.0);
    assert_close(t.num(&t.rows[20], "crawl_min_shear_kn"), -p, 1e-6, 0.0);
    // Reactions are filled at the supports only; the train is named in every case column.
    for r in &t.rows[1..20] {
        assert_eq!(t.cell(r, "max_reaction_kn"), "");
        assert_eq!(t.cell(r, "crawl_min_reaction_kn"), "");
    }
    assert_eq!(t.cell(mid, "max_bending_moment_train"), "One force");
    // The dynamic moment envelope contains the crawl's at mid-span.
    assert!(t.num(mid, "max_bending_moment_kn_m") >= p * l / 4.0 * 0.99);
}

#[test]
fn envelope_json_has_the_csv_columns_and_rows() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("d.yaml"), SIMPLE_SPAN).unwrap();
    let out = envelope_in(dir.path(), &["d.yaml", "--format", "json"]);
    assert_eq!(out.status.code(), Some(0));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["kind"], "deck_envelope");
    assert_eq!(doc["supports_m"], serde_json::json!([0.0, 20.0]));
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 21);
    let names: Vec<&str> = HEADER.split(',').collect();
    assert_eq!(doc["columns"], serde_json::json!(names));
    assert!(rows[5]["max_reaction_kn"].is_null());
    let m = rows[10]["crawl_max_bending_moment_kn_m"].as_f64().unwrap();
    assert_close(m, 500.0, 1e-9, 0.0);
}

#[test]
fn envelope_refuses_bad_input_and_an_output_over_its_input() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("bad.yaml"),
        SIMPLE_SPAN.replace("spans:", "spanz:"),
    )
    .unwrap();
    let out = envelope_in(dir.path(), &["bad.yaml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.yaml:1:10") && err.contains("spanz"),
        "{err}"
    );

    std::fs::write(dir.path().join("d.yaml"), SIMPLE_SPAN).unwrap();
    let out = envelope_in(dir.path(), &["d.yaml", "-o", "d.yaml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("would overwrite the input"));
    assert_eq!(
        std::fs::read_to_string(dir.path().join("d.yaml")).unwrap(),
        SIMPLE_SPAN
    );
    // Written whole to a file: the same bytes as on standard output.
    let out = envelope_in(dir.path(), &["d.yaml", "-o", "env.csv"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(out.stdout.is_empty());
    let printed = envelope_in(dir.path(), &["d.yaml"]).stdout;
    assert_eq!(std::fs::read(dir.path().join("env.csv")).unwrap(), printed);
}

/// The continuous-beam example: over the inner support the hogging moment is the smallest
/// (most negative) moment along the deck, and the largest deck acceleration is more than
/// span/20 from every mid-span (a mode-2 resonance; see the example's header).
#[test]
fn continuous_example_hogs_over_the_inner_support_and_peaks_away_from_mid_span() {
    let t = table_of(guideway(&[
        "envelope",
        "examples/continuous-two-span-hslm.yaml",
    ]));
    assert_eq!(t.rows.len(), 41);
    let inner = t
        .rows
        .iter()
        .find(|r| t.cell(r, "support") == "2")
        .expect("the inner support's row");
    assert_close(t.num(inner, "x_m"), 20.0, 0.0, 1e-12);
    let m_inner = t.num(inner, "min_bending_moment_kn_m");
    assert!(m_inner < 0.0, "hogging: {m_inner}");
    for r in &t.rows {
        assert!(
            t.num(r, "min_bending_moment_kn_m") >= m_inner,
            "x = {}: {} below the inner support's {m_inner}",
            t.cell(r, "x_m"),
            t.cell(r, "min_bending_moment_kn_m")
        );
    }
    assert!(t.num(inner, "crawl_min_bending_moment_kn_m") < 0.0);
    let peak = |r: &Vec<String>| {
        t.num(r, "max_acceleration_m_s2")
            .abs()
            .max(t.num(r, "min_acceleration_m_s2").abs())
    };
    let top = t
        .rows
        .iter()
        .max_by(|a, b| peak(a).total_cmp(&peak(b)))
        .unwrap();
    let x = t.num(top, "x_m");
    let span = 20.0;
    for mid in [10.0, 30.0] {
        assert!(
            (x - mid).abs() > span / 20.0 + 1e-9,
            "largest acceleration {} m/s² at x = {x} m, within span/20 of the mid-span {mid} m",
            peak(top)
        );
    }
}
