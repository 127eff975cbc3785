//! The text of verify's yaw-free section, rendered from its document alone.

use crate::survival::threshold;
use crate::text::{shown, wrap_into, wrap_items};
use rotorproof_engine::{ExactValue, YawFreeDoc, YawFreePatternDoc};
use std::fmt::Write;

fn value(v: &ExactValue, exact: bool) -> String {
    shown(&v.exact, v.value, exact)
}

/// The cells of one pattern that hovers only with yaw given up.
fn row(p: &YawFreePatternDoc, exact: bool) -> Option<[String; 6]> {
    let yaw = p.yaw.as_ref()?;
    let r: Vec<String> = p.verdict.failed.iter().map(usize::to_string).collect();
    let ttw = p
        .verdict
        .min_thrust_to_weight
        .as_ref()
        .map_or("-".into(), |t| threshold(t.get(), exact));
    let rate = yaw
        .steady_yaw_rate
        .as_ref()
        .map_or("none (c_r = 0)".into(), |r| value(r, exact));
    let end =
        |e: &Option<ExactValue>, inf: &str| e.as_ref().map_or(inf.into(), |v| value(v, exact));
    Some([
        format!("{{{}}}", r.join(",")),
        crate::text::acai_text(p.verdict.acai),
        ttw,
        format!(
            "[{}, {}]",
            end(&yaw.torque_min, "-∞"),
            end(&yaw.torque_max, "∞")
        ),
        value(&yaw.least_torque, exact),
        rate,
    ])
}

/// One line per pattern (wrapped within 100 columns): the first three
/// columns aligned, then the yaw torques held, the least and the rate.
fn table(s: &mut String, rows: &[[String; 6]]) {
    let head = ["pattern", "ACAI", "min thrust-to-weight", "", "", ""].map(String::from);
    let w = crate::text::column_widths(&head, rows, 3);
    let lead = |r: &[String]| {
        format!(
            "{:<a$} {:>b$}  {:<c$}  ",
            r[0],
            r[1],
            r[2],
            a = w[0],
            b = w[1],
            c = w[2]
        )
    };
    let _ = writeln!(s, "{}T_z held, least T_z, yaw rate", lead(&head));
    let indent = " ".repeat(w[0] + 1);
    for r in rows {
        let text = format!("{}{}, least {}, rate {}", lead(r), r[3], r[4], r[5]);
        wrap_into(s, &text, "", &indent);
    }
}

pub fn section(s: &mut String, d: &YawFreeDoc, ttw_definition: &str, exact: bool) {
    let _ = writeln!(s);
    wrap_into(s, &format!("yaw given up: {}", d.definition), "", "  ");
    let t = &d.tallies;
    let counts: Vec<String> = t
        .iter()
        .enumerate()
        .map(|(i, k)| {
            let end = if i + 1 == t.len() { "" } else { ";" };
            format!(
                "{} failed: {} of {}{end}",
                k.failed, k.compensable, k.analysed
            )
        })
        .collect();
    wrap_items(s, &counts, "  hover yaw free: ", "    ");
    let rows: Vec<[String; 6]> = d.patterns.iter().filter_map(|p| row(p, exact)).collect();
    if rows.is_empty() {
        let _ = writeln!(
            s,
            "  no pattern hovers only with yaw given up (with the model's motors)"
        );
    } else {
        let _ = writeln!(
            s,
            "  patterns that hover only with yaw given up: the yaw torques T_z they hold at hover (N·m),"
        );
        let _ = writeln!(
            s,
            "  the least |T_z| of them, and the steady yaw rate T_z/c_r it gives (rad/s):"
        );
        table(s, &rows);
    }
    let heading =
        format!("thrust-to-weight {ttw_definition} to survive any k failures with yaw given up:");
    crate::survival::section(s, &heading, &d.survival, " with yaw given up", exact);
}
