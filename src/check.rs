//! `rotorproof check` rendered from the engine's [`CheckDocument`]: the text (one line
//! per model, the findings of each failed check, the certificates written), the JUnit
//! XML of `--junit` (one testsuite per model, one testcase per check) and the GitHub
//! workflow annotations of `--github`. The engine decides; this only presents.

use crate::text::fit;
use quick_junit::{NonSuccessKind, Report, TestCase, TestCaseStatus, TestSuite};
use rotorproof_engine::{CheckCase, CheckDocument, CheckStatus};
use std::time::Duration;

/// A check's findings, the first with how to fix it (the remedy's flag).
fn findings(c: &CheckCase) -> Vec<String> {
    let mut out = c.details.clone();
    if let (Some(first), Some(field)) = (out.first_mut(), c.remedy.as_deref()) {
        let flag = match field {
            "update" => "--update",
            other => other,
        };
        *first += &format!("; `rotorproof check {flag}` writes it");
    }
    out
}

fn verdict(c: &CheckCase) -> &'static str {
    match c.status {
        CheckStatus::Passed => "ok",
        CheckStatus::Failed => "FAILED",
        CheckStatus::Written => "written",
    }
}

/// The text: a line per model, each failed check's findings, the written certificates
/// and the tally, within 100 columns.
pub fn text(doc: &CheckDocument) -> String {
    let mut s = String::new();
    for m in &doc.models {
        let checks: Vec<String> = m
            .checks
            .iter()
            .map(|c| format!("{} {}", c.name, verdict(c)))
            .collect();
        s += &format!("{}: {}\n", m.model, checks.join(", "));
        for c in m.checks.iter().filter(|c| c.status == CheckStatus::Failed) {
            for d in &findings(c) {
                s += &format!("  {}: {d}\n", c.name);
            }
        }
    }
    for (_, why) in doc.written() {
        s += &format!("{why}\n");
    }
    let cases: Vec<&CheckCase> = doc.models.iter().flat_map(|m| &m.checks).collect();
    let failed = cases
        .iter()
        .filter(|c| c.status == CheckStatus::Failed)
        .count();
    let (models, checks) = (doc.models.len(), cases.len());
    let plural = |n: usize, one: &str| format!("{n} {one}{}", if n == 1 { "" } else { "s" });
    s += &format!(
        "{}, {}: {} hold, {failed} failed\n",
        plural(models, "model"),
        plural(checks, "check"),
        checks - failed
    );
    fit(&s)
}

/// The JUnit report: a testsuite per model (named by its file), a testcase per check;
/// a failure carries the first finding as its message and every finding as its text.
pub fn junit(doc: &CheckDocument) -> Report {
    let mut report = Report::new("rotorproof check");
    for m in &doc.models {
        let mut suite = TestSuite::new(m.model.as_str());
        for c in &m.checks {
            let status = match c.status {
                CheckStatus::Failed => {
                    let found = findings(c);
                    let mut s = TestCaseStatus::non_success(NonSuccessKind::Failure);
                    s.set_message(found.first().cloned().unwrap_or_default());
                    s.set_description(location(c) + "\n" + &found.join("\n"));
                    s
                }
                _ => TestCaseStatus::success(),
            };
            let mut case = TestCase::new(c.name.as_str(), status);
            case.set_classname(m.name.as_str());
            case.set_time(Duration::from_secs_f64(c.elapsed_ms.max(0.0) / 1e3));
            if c.status == CheckStatus::Written {
                case.set_system_out(c.message.clone().unwrap_or_default());
            }
            suite.add_test_case(case);
        }
        report.add_test_suite(suite);
    }
    report
}

/// "FILE:LINE" or "FILE".
fn location(c: &CheckCase) -> String {
    match c.line {
        Some(l) => format!("{}:{l}", c.file),
        None => c.file.clone(),
    }
}

/// GitHub's escaping of an annotation's message: %, CR, LF.
fn escape_data(s: &str) -> String {
    s.replace('%', "%25")
        .replace('\r', "%0D")
        .replace('\n', "%0A")
}

/// And of a property's value: also `:` and `,`.
fn escape_property(s: &str) -> String {
    escape_data(s).replace(':', "%3A").replace(',', "%2C")
}

/// `::error file=…,line=…,title=…::message` for each failed check.
pub fn github(doc: &CheckDocument) -> String {
    let mut s = String::new();
    for m in &doc.models {
        for c in m.checks.iter().filter(|c| c.status == CheckStatus::Failed) {
            let line = c.line.map_or(String::new(), |l| format!(",line={l}"));
            let title = format!("rotorproof check: {} {}", m.name, c.name);
            s += &format!(
                "::error file={}{line},title={}::{}\n",
                escape_property(&c.file),
                escape_property(&title),
                escape_data(&findings(c).join("\n"))
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn annotations_escape_as_github_reads_them() {
        assert_eq!(escape_data("50% a\r\nb"), "50%25 a%0D%0Ab");
        assert_eq!(escape_property("a:b,c%"), "a%3Ab%2Cc%25");
    }
}
