//! The text of verify's yaw-free section, rendered from its document alone.

use crate::report::{shown, wrap_into};
use crate::survival::threshold;
use rotorproof_engine::{ExactValue, YawFreeDoc, YawFreePatternDoc};
use std::fmt::Write;

fn value(v: &ExactValue, exact: bool) -> String {
    shown(&v.exact, v.value, exact)
}

/// Hovering yaw free out of analysed, by number of failed rotors.
fn tallies(d: &YawFreeDoc) -> Vec<[usize; 2]> {
    let mut t: Vec<[usize; 2]> = Vec::new();
    for p in &d.patterns {
        let k = p.verdict.failed.len();
        if t.len() <= k {
            t.resize(k + 1, [0, 0]);
        }
        t[k][0] += usize::from(p.verdict.compensable);
        t[k][1] += 1;
    }
    t
}

fn row(p: &YawFreePatternDoc, exact: bool) -> Option<String> {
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
    let held = format!(
        "[{}, {}]",
        end(&yaw.torque_min, "-∞"),
        end(&yaw.torque_max, "∞")
    );
    Some(format!(
        "{:<14} {:>4} {:>10}  {:<24} {:<22} {:>10}  {rate}",
        format!("{{{}}}", r.join(",")),
        p.verdict.rank,
        crate::report::acai_text(p.verdict.acai),
        ttw,
        held,
        value(&yaw.least_torque, exact),
    ))
}

pub fn section(s: &mut String, d: &YawFreeDoc, ttw_definition: &str, exact: bool) {
    let _ = writeln!(s);
    wrap_into(s, &format!("yaw given up: {}", d.definition), "", "  ");
    let counts: Vec<String> = tallies(d)
        .iter()
        .enumerate()
        .map(|(k, [c, n])| format!("{k} failed: {c} of {n}"))
        .collect();
    let _ = writeln!(s, "  hover yaw free: {}", counts.join("; "));
    let rows: Vec<String> = d.patterns.iter().filter_map(|p| row(p, exact)).collect();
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
        let _ = writeln!(
            s,
            "{:<14} {:>4} {:>10}  {:<24} {:<22} {:>10}  yaw rate",
            "pattern", "rank", "ACAI", "min thrust-to-weight", "T_z held", "least T_z"
        );
        for r in rows {
            let _ = writeln!(s, "{r}");
        }
    }
    let heading =
        format!("thrust-to-weight {ttw_definition} to survive any k failures with yaw given up:");
    crate::survival::section(s, &heading, &d.survival, " with yaw given up", exact);
}
