//! The text of verify's lock-in-place section, rendered from its document alone.

use crate::text::{shown, wrap_items};
use rotorproof_engine::{EndDoc, ExactValue, LockInPlaceDoc, LockRotorDoc};
use std::fmt::Write;

fn value(v: &ExactValue, exact: bool) -> String {
    shown(&v.exact, v.value, exact)
}

/// "(0.82, 8.1667]", "[0, ∞)", "none".
fn interval(r: &LockRotorDoc, exact: bool) -> String {
    let Some([lo, hi]) = &r.interval else {
        return "none".into();
    };
    let end = |e: &EndDoc| e.thrust.as_ref().map_or("∞".into(), |v| value(v, exact));
    let open = if lo.closed { '[' } else { '(' };
    let close = if hi.closed && hi.thrust.is_some() {
        ']'
    } else {
        ')'
    };
    format!("{open}{}, {}{close}", end(lo), end(hi))
}

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

pub fn section(s: &mut String, d: &LockInPlaceDoc, exact: bool) {
    let _ = writeln!(
        s,
        "\nlock in place (a failed rotor keeps delivering thrust t; hover trim m·g/n = {} N):",
        value(&d.trim, exact)
    );
    let rows: Vec<[String; 5]> = d
        .rotors
        .iter()
        .map(|r| {
            let f_max = r
                .f_max
                .as_ref()
                .map_or("∞)".into(), |v| format!("{}]", value(v, exact)));
            [
                r.rotor.to_string(),
                format!("[{}, {f_max}", value(&r.f_min, exact)),
                interval(r, exact),
                yes(r.stopped).to_string(),
                format!("{:<9}{}", yes(r.at_trim), yes(r.anywhere)),
            ]
        })
        .collect();
    let head = [
        "rotor",
        "range (N)",
        "compensable lock thrusts t (N)",
        "stopped",
        "at trim  anywhere",
    ]
    .map(String::from);
    let w = crate::text::column_widths(&head, &rows, 4);
    for r in std::iter::once(&head).chain(&rows) {
        let _ = writeln!(
            s,
            "  {:<a$}  {:<b$}  {:<c$}  {:<d$}  {}",
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            a = w[0],
            b = w[1],
            c = w[2],
            d = w[3]
        );
    }
    let (Some(boxes), Some(counts)) = (&d.boxes, &d.box_counts) else {
        let _ = writeln!(
            s,
            "  (no thrust limit: sets locked anywhere are not decided)"
        );
        return;
    };
    if boxes.is_empty() {
        return;
    }
    let good: Vec<String> = boxes
        .iter()
        .filter(|b| b.anywhere)
        .map(|b| {
            let r: Vec<String> = b.failed.iter().map(usize::to_string).collect();
            format!("{{{}}}", r.join(","))
        })
        .collect();
    let _ = writeln!(
        s,
        "  sets of 2+ rotors compensable as stopped: {} of {} also locked anywhere in their ranges",
        counts.anywhere, counts.sets
    );
    if !good.is_empty() {
        wrap_items(s, &good, "    ", "    ");
    }
}
