//! JUnit XML: one test case per check, failures carrying the check's message, for CI test
//! reporting. An informative check is a skipped case marked INFO, so it never counts as a pass.

use super::CheckDocument;
use crate::rules::Status;
use quick_junit::{NonSuccessKind, Report, TestCase, TestCaseStatus, TestSuite};

pub fn render(doc: &CheckDocument) -> String {
    let mut report = Report::new("guideway");
    let mut suite = TestSuite::new(format!("{} ({})", doc.design.project, doc.rules.id));
    for c in &doc.checks {
        let status = if c.status == Status::Info {
            // Reported, never a pass: a skipped case is not counted among the passes.
            let mut st = TestCaseStatus::skipped();
            st.set_message(format!("{}: INFO, informative check ({})", c.id, c.detail));
            st.set_type("informative");
            st
        } else if c.status == Status::Pass {
            TestCaseStatus::success()
        } else {
            let mut st = TestCaseStatus::non_success(NonSuccessKind::Failure);
            st.set_message(format!(
                "{}: utilization {} > 1 ({})",
                c.id,
                crate::units::format_utilization(c.utilization),
                c.detail
            ));
            st.set_type("limit exceeded");
            st
        };
        let mut tc = TestCase::new(format!("{} {}", c.id, c.title), status);
        tc.set_classname(doc.rules.id.clone());
        tc.set_system_out(format!(
            "{} [{}; governing: {}]",
            c.detail,
            c.clause,
            c.governing.describe()
        ));
        suite.add_test_case(tc);
    }
    report.add_test_suite(suite);
    report
        .to_string()
        .unwrap_or_else(|e| format!("<!-- junit serialization failed: {e} -->\n"))
}
