//! `search` as Markdown: the summary lines and a table of the best classes
//! (the Pareto front by default; every class with `--all`), thresholds exact.

use rotorproof_engine::{ExactValue, SearchReport};
use std::fmt::Write;

/// The threshold with its exact value ("> 1.547 (8/7 + 2√2/7)"), "never" for ∞.
fn threshold(t: Option<&ExactValue>) -> String {
    t.map_or_else(
        || "never".into(),
        |t| format!("> {:.3} ({})", t.value, t.exact),
    )
}

/// The summary line and the table, rows in the report's rank order.
pub fn markdown(r: &SearchReport) -> String {
    let k = r.max_failures;
    let mut s = String::new();
    let motors = r.f_max.as_ref().map_or_else(
        || "the frame's motors (unlimited if none)".to_string(),
        |f| format!("f_max = {} N on every rotor", f.exact),
    );
    let symmetries = if r.symmetries.is_empty() {
        "no symmetry".to_string()
    } else {
        r.symmetries.join(", ")
    };
    // Two lines of prose, each well under 100 columns, then the table.
    let _ = writeln!(
        s,
        "{}: {} spin strings, group of order {} ({symmetries}), {} classes.",
        r.frame, r.strings, r.group_order, r.classes,
    );
    let _ = writeln!(
        s,
        "Decided to {k} failures at {motors}; {} on the Pareto front.",
        r.front_size
    );
    let ranked = r.objective != "front";
    if ranked {
        // Each line under 100 columns: the objective's name, then how many tie.
        let _ = writeln!(
            s,
            "Objective {}: {} best (tied), listed first.",
            r.objective, r.best_size
        );
    }
    s.push('\n');
    let counts: Vec<String> = (0..=k).map(|i| i.to_string()).collect();
    let yaw_free = r.rows.iter().any(|r| r.yaw_free_survive_any.is_some());
    let any: Vec<String> = std::iter::once("T/W to hover".to_string())
        .chain((1..=k).map(|i| format!("T/W for any {i}")))
        .chain(
            (1..=k)
                .filter(|_| yaw_free)
                .map(|i| format!("yaw free, any {i}")),
        )
        .chain(yaw_free.then(|| format!("worst least yaw torque (N·m), any {k}")))
        .collect();
    let mut head = format!(
        "| spins | orbit | compensable, {} failed |",
        counts.join("/")
    );
    for a in &any {
        let _ = write!(head, " {a} |");
    }
    head.push_str(" survives | min ACAI, 1 failed | front |");
    if ranked {
        head.push_str(" best |");
    }
    let _ = writeln!(s, "{head}");
    let _ = writeln!(
        s,
        "|{}",
        " --- |".repeat(6 + any.len() + usize::from(ranked))
    );
    for row in &r.rows {
        let counts: Vec<String> = row.counts.iter().map(|[c, n]| format!("{c}/{n}")).collect();
        let free = row.yaw_free_survive_any.as_deref().unwrap_or(&[]);
        let any: Vec<String> = row
            .survive_any
            .iter()
            .chain(free.iter().skip(1))
            .map(|t| threshold(t.as_ref()))
            .chain(row.yaw_free_worst_torque.as_ref().map(|t| {
                t.as_ref()
                    .map_or_else(|| "-".into(), |t| format!("{:.4} ({})", t.value, t.exact))
            }))
            .collect();
        let survives = row
            .survives
            .map_or_else(|| "cannot hover".into(), |k| format!("any {k}"));
        let acai = row
            .min_acai_single
            .map_or_else(|| "-".into(), |a| format!("{a:.4}"));
        let mut line = format!("| {} | {} | {} |", row.spins, row.orbit, counts.join(", "));
        for a in &any {
            let _ = write!(line, " {a} |");
        }
        let yes = |b: bool| if b { "yes" } else { "no" };
        let _ = write!(line, " {survives} | {acai} | {} |", yes(row.front));
        if ranked {
            let _ = write!(line, " {} |", yes(row.best));
        }
        line.push('\n');
        s.push_str(&line);
    }
    s
}
