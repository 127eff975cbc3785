//! `survey` as a Markdown table: one row per frame, what the frame table of docs/flight-stacks.md is.

use rotorproof_engine::{ExactValue, SurveyReport};
use std::fmt::Write;

/// Exact text when it is short ("4/3"), with the decimal.
fn threshold(t: Option<&ExactValue>) -> String {
    t.map_or_else(
        || "never".into(),
        |t| {
            if t.exact.chars().count() <= 8 && !t.exact.contains('√') {
                format!("> {:.3} ({})", t.value, t.exact)
            } else {
                format!("> {:.3}", t.value)
            }
        },
    )
}

/// " (default mass, f_max)" when the value rests on an importer's defaults.
pub fn defaults(inputs: &[String]) -> String {
    if inputs.is_empty() {
        String::new()
    } else {
        format!(" (default {})", inputs.join(", "))
    }
}

/// The Markdown table of a survey (rows in the order given).
pub fn markdown(r: &SurveyReport) -> String {
    let k = r.max_failures;
    let mut s = String::new();
    let counts: Vec<String> = (0..=k).map(|i| i.to_string()).collect();
    let any: Vec<String> = (1..=k)
        .map(|i| format!("T/W for any {i}"))
        .chain((1..=k).map(|i| format!("any {i}, yaw free")))
        .collect();
    let _ = writeln!(
        s,
        "| frame | model | n | spins | compensable, {} failed | {} | T/W of the model | survives |",
        counts.join("/"),
        any.join(" | ")
    );
    let _ = writeln!(s, "|{}", " --- |".repeat(7 + 2 * k));
    for row in &r.rows {
        let counts: Vec<String> = row.counts.iter().map(|[c, n]| format!("{c}/{n}")).collect();
        let any: Vec<String> = row.survive_any[1..]
            .iter()
            .chain(&row.yaw_free_survive_any[1..])
            .map(|t| threshold(t.as_ref()))
            .collect();
        let own = row.model_thrust_to_weight.as_ref().map_or_else(
            || "unlimited".into(),
            |t| {
                format!(
                    "{:.3}{}",
                    t.value,
                    defaults(&row.model_thrust_to_weight_defaults)
                )
            },
        );
        let survives = row
            .survives
            .map_or_else(|| "cannot hover".into(), |k| format!("any {k}"));
        let _ = writeln!(
            s,
            "| {} | `{}` | {} | {} | {} | {} | {own} | {survives} |",
            row.name,
            row.source,
            row.rotors,
            row.arrangement,
            counts.join(", "),
            any.join(" | ")
        );
    }
    s
}
