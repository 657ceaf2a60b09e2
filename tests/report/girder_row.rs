//! The report of a row of girders (issue 15): the example of three Shanghai-type double-span
//! girders gets a section with the sketch of the row and its joints, the kink at every joint
//! against speed, the governing joint named and a table per girder, in the HTML and the PDF
//! alike; a single girder's report has no such section.
#![cfg(feature = "report")]

use crate::support::report::stored_view;
use guideway::report::{ReportView, build, render_html, render_pdf};

fn row_view() -> ReportView {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/shanghai-girder-row.yaml");
    let loaded = guideway::pipeline::load(
        &path,
        guideway::pipeline::RulesSource::Design,
        guideway::pipeline::PathPolicy::DesignFolder,
    )
    .expect("the example loads");
    let c = guideway::pipeline::check(loaded, &()).expect("the example checks");
    let passage = c.governing_passage().expect("a passage").map(|(_, _, p)| p);
    build::build(
        &c.design.design,
        &c.rules.rules,
        &c.analysis,
        &c.outcome.findings,
        c.outcome.status,
        passage.as_ref(),
        &build::Provenance {
            design_file: "examples/shanghai-girder-row.yaml",
            design_sha256: &c.design.sha256,
            rules_file: "rules/shanghai-hsm.yaml",
            rules_sha256: &c.rules.sha256,
            date: "2026-01-15",
        },
    )
}

#[test]
fn a_row_of_girders_gets_its_figures_governing_joint_and_tables() {
    let view = row_view();
    let row = view.row.as_ref().expect("a row section");
    assert_eq!(row.girders.len(), 3);
    assert_eq!(row.joints.len(), 2);
    assert_eq!(row.governing_joint, Some(1));
    assert!(row.joints[0].governing && !row.joints[1].governing);
    assert_eq!(row.joints[0].kink_mrad.len(), row.speeds_kmh.len());
    assert!(
        row.summary
            .contains("Governing joint: joint 1 between girders 1 and 2"),
        "{}",
        row.summary
    );
    // The governing joint's speed is the one of its largest kink over the sweep.
    let k = &row.joints[0].kink_mrad;
    let top = (0..k.len())
        .max_by(|&a, &b| k[a].abs().total_cmp(&k[b].abs()))
        .unwrap();
    let at = format!("{:.0} km/h", row.speeds_kmh[top]);
    assert!(row.summary.contains(&at), "{at}: {}", row.summary);
    assert!(
        view.cover.bridge.starts_with("row of 3 girders"),
        "{}",
        view.cover.bridge
    );
    let html = render_html(&view, None).unwrap();
    for needle in [
        "<figure id=\"fig-row\"><svg",
        "<figure id=\"fig-kink\"><svg",
        "J1 (governing)",
        "joint 2 (girder 2 | girder 3, x = 100 m)",
        "Girder 3: 25 + 25 m continuous",
        "rotation, left end (x = 0 m)",
        "<span class=\"tag\">governing</span>",
    ] {
        assert!(html.contains(needle), "the HTML lacks {needle}");
    }
    let pdf = render_pdf(&view).unwrap();
    assert!(pdf.starts_with(b"%PDF"));
}

#[test]
fn a_single_girder_has_no_row_section() {
    let view = stored_view();
    assert!(view.row.is_none());
    let html = render_html(&view, None).unwrap();
    assert!(!html.contains("fig-row") && !html.contains("Row of girders"));
}
