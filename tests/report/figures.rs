//! The figures a checking engineer reads (issue 13): the time history beside the static crawl
//! curve with its peaks and the entry and exit of the train, its caption giving the DAF with
//! the numbers of the check; the model sketch with every span; the axle diagram of each
//! train. Real runs of two fast examples, built as `guideway report` builds them.
#![cfg(feature = "report")]

use crate::support::assert_close;
use guideway::report::{ReportView, build, render_html};

struct Run {
    view: ReportView,
    design: guideway::model::Design,
}

fn run(example: &str) -> Run {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(example);
    let loaded = guideway::pipeline::load(
        &path,
        guideway::pipeline::RulesSource::Design,
        guideway::pipeline::PathPolicy::DesignFolder,
    )
    .expect("the example loads");
    let c = guideway::pipeline::check(loaded, &()).expect("the example checks");
    let passage = c.governing_passage().expect("a passage").map(|(_, _, p)| p);
    let view = build::build(
        &c.design.design,
        &c.rules.rules,
        &c.analysis,
        &c.outcome.findings,
        c.outcome.status,
        passage.as_ref(),
        &build::Provenance {
            design_file: example,
            design_sha256: &c.design.sha256,
            rules_file: "rules",
            rules_sha256: &c.rules.sha256,
            date: "2026-01-15",
        },
    );
    Run {
        view,
        design: c.design.design.clone(),
    }
}

/// The HTML as text: the escapes tera writes for '/' undone, no-break spaces as spaces.
fn html_text(view: &ReportView) -> String {
    render_html(view, None)
        .unwrap()
        .replace("&#x2F;", "/")
        .replace("&#47;", "/")
        .replace('\u{a0}', " ")
}

/// The N = 4 example fails SHM-DAF (1.208 at 237 km/h, span2-mid), the governing check: the
/// history is drawn at its case, and its caption gives DAF = dynamic peak / static peak with
/// the check's own numbers (from its working), the peaks and the train's entry and exit are
/// marked, and the exit is (bridge length + train length) / v.
#[test]
fn history_caption_gives_the_daf_of_the_check() {
    let r = run("shanghai-double-span-n4.yaml");
    let v = &r.view;
    let h = v.plots.history.as_ref().expect("a history");
    let check = v.checks.iter().find(|c| c.code == "SHM-DAF").unwrap();
    assert_eq!(h.check.as_deref(), Some("SHM-DAF"));
    assert!(h.check_is_daf);
    assert!(
        check.governing.contains(&h.point_label),
        "{}",
        check.governing
    );
    let daf_line = check
        .working
        .iter()
        .find(|w| w.quantity == "dynamic amplification")
        .expect("the DAF line of the working");
    let caption = format!(
        "DAF = dynamic peak / static peak = {} = {}, the value of check SHM-DAF.",
        daf_line.substituted, daf_line.result
    )
    .replace('\u{a0}', " ");
    let html = html_text(v);
    assert!(html.contains(&caption), "{caption}");
    assert_eq!(daf_line.result, check.value_text);

    // Entry at 0 s, exit when the tail leaves: (2 x 25 m + 5 x 24.768 m) / v.
    let speed = h.speed_kmh / 3.6;
    assert_eq!(h.entry_s, Some(0.0));
    let train_length = r.design.trains[0].load.length();
    assert_close(h.exit_s.unwrap(), (50.0 + train_length) / speed, 1e-12, 0.0);
    // The crawl curve: one value per time, its largest |value| the static peak of the check
    // (sampled at the record's steps, so at most that, and within 0.1 %).
    assert_eq!(h.static_deflection_mm.len(), h.time_s.len());
    let sampled = h
        .static_deflection_mm
        .iter()
        .fold(0.0_f64, |m, w| m.max(w.abs()));
    let exact = h.static_peak.as_ref().unwrap().value.abs();
    assert!(
        sampled <= exact * (1.0 + 1e-12) && sampled > 0.999 * exact,
        "{sampled} {exact}"
    );
    let plots = guideway::report::plots::draw_all(v).unwrap();
    let svg = plots.history.unwrap();
    for mark in ["head enters, 0 s", "tail leaves, ", "static peak ", "peak "] {
        assert!(svg.contains(mark), "{mark}");
    }
    // The crawl is drawn dashed in black beside the record.
    assert!(svg.matches("stroke=\"#000000\"").count() > 20);
}

/// One 690 kN force over the simply supported 25 m span (Ji et al. 2024, Table 1): the crawl
/// curve at midspan is the influence line P a (3 l² − 4 a²) / (48 EI), a = min(s, l − s) for
/// the force at s = v t on the span and 0 once it has left (Timoshenko and Gere 1961), drawn
/// downward negative in mm; to 1e-9 of its peak P l³ / (48 EI).
#[test]
fn history_crawl_is_the_closed_form_influence_line() {
    let r = run("simply-supported-25m.yaml");
    let h = r.view.plots.history.as_ref().expect("a history");
    let ei = r.design.bridge.beam.spans[0].ei;
    let (l, p): (f64, f64) = (25.0, 690e3);
    let v = h.speed_kmh / 3.6;
    let peak = p * l.powi(3) / (48.0 * ei) * 1e3;
    assert!(!h.static_deflection_mm.is_empty());
    for (t, w) in h.time_s.iter().zip(&h.static_deflection_mm) {
        let s = v * t;
        let want = if (0.0..=l).contains(&s) {
            let a = s.min(l - s);
            -p * a * (3.0 * l * l - 4.0 * a * a) / (48.0 * ei) * 1e3
        } else {
            0.0
        };
        assert_close(*w, want, 0.0, 1e-9 * peak);
    }
    let st = h.static_peak.as_ref().unwrap();
    assert_close(st.value, -peak, 1e-9, 0.0);
    assert_close(st.time_s, l / 2.0 / v, 1e-6, 0.0);
}

/// The model sketch lists every span with its length and section properties (EI derived from
/// f1 where the inputs say so), the supports and the evaluation points; the axle diagram
/// carries each train's forces (kN) at their offsets.
#[test]
fn model_sketch_and_axle_diagram_show_every_span_and_force() {
    let r = run("shanghai-double-span-n4.yaml");
    let m = r.view.model.as_ref().expect("a model sketch");
    assert_eq!(m.spans.len(), 2);
    assert_eq!(m.supports_m, vec![0.0, 25.0, 50.0]);
    let plots = guideway::report::plots::draw_all(&r.view).unwrap();
    let svg = plots.model.expect("the sketch");
    for s in &m.spans {
        assert!(s.ei_derived, "EI follows from f1 in this example");
        let text = format!("{}: {}", s.label, s.length_text);
        assert!(svg.contains(&text), "{text}");
    }
    assert!(svg.contains("(derived from f1)"));
    for p in &m.points {
        assert!(svg.contains(&format!(">{}<", p.label)) || svg.contains(&p.label));
    }
    let ei = r.design.bridge.beam.spans[0].ei;
    assert!(
        m.spans[0].ei_text.starts_with(&format!("{:.3}", ei / 1e11)),
        "{}",
        m.spans[0].ei_text
    );
    assert!(m.spans[0].ei_text.ends_with("10¹¹\u{a0}N·m²"));
    // 5 cars x 4 forces of 690 / 4 = 172.5 kN.
    assert_eq!(r.view.axles.len(), 1);
    let a = &r.view.axles[0];
    assert_eq!(a.forces.len(), 20);
    assert!(a.forces.iter().all(|f| (f.force_kn - 172.5).abs() < 1e-9));
    assert!(
        a.summary.contains("20 forces, 172.5\u{a0}kN each"),
        "{}",
        a.summary
    );
    let html = html_text(&r.view);
    assert!(html.contains("id=\"fig-model\"") && html.contains("id=\"fig-axles\""));
    assert!(html.contains("span 2</td><td class=\"num\">25 m</td>"));
}
