//! The text of a survival document: the thrust-to-weight that survives any k
//! failures, and the depth the model's motors survive.

use rotorproof_engine::{ExactValue, SurvivalDoc};
use std::fmt::Write;

/// An exact value's text in a table column: up to this long, else a decimal (`--exact`: always).
pub const SHORT_EXACT: usize = 40;

/// "1.2247  (√6/2)", the exact text only when short (`--exact`: always).
pub fn threshold(v: &ExactValue, exact: bool) -> String {
    if exact || v.exact.chars().count() <= SHORT_EXACT {
        format!("{:.4}  ({})", v.value, v.exact)
    } else {
        format!("{:.4}", v.value)
    }
}

/// `heading` then a line per k, then the model's own depth; `what` qualifies
/// "survive" ("" for full compensation).
pub fn section(s: &mut String, heading: &str, d: &SurvivalDoc, what: &str, exact: bool) {
    let _ = writeln!(s, "\n{heading}");
    for row in &d.any {
        let need = row
            .min_thrust_to_weight
            .as_ref()
            .map_or("never".into(), |t| format!("> {}", threshold(t, exact)));
        let _ = writeln!(s, "  any {} failed: {need}", row.failures);
    }
    let own = d
        .model_thrust_to_weight
        .as_ref()
        .map_or("unlimited thrust".into(), |t| {
            format!(
                "thrust-to-weight {:.4}{}",
                t.value,
                crate::survey::defaults(&d.model_thrust_to_weight_defaults)
            )
        });
    let _ = match d.survives {
        Some(k) => writeln!(
            s,
            "the model's motors ({own}) survive any {k} failure(s){what}"
        ),
        None => writeln!(s, "the model's motors ({own}) cannot hover{what}"),
    };
}
