//! The text of verify's policy section, rendered from its document alone.

use crate::survival::threshold;
use crate::text::wrap_into;
use rotorproof_engine::{PolicyDoc, PolicyVerdictDoc};
use std::fmt::Write;

fn verdict(v: Option<&PolicyVerdictDoc>, exact: bool) -> String {
    let Some(v) = v else {
        return "-".into();
    };
    let need = v
        .min_thrust_to_weight
        .as_ref()
        .map_or("never".into(), |t| format!("> {}", threshold(t, exact)));
    format!("{:<4} {need}", if v.compensable { "yes" } else { "no" })
}

pub fn section(s: &mut String, d: &PolicyDoc, exact: bool) {
    let _ = writeln!(s);
    wrap_into(
        s,
        &format!("failure policy {}: {}", d.name, d.action),
        "",
        "  ",
    );
    wrap_into(s, &format!("({})", d.scope), "  ", "   ");
    let _ = writeln!(
        s,
        "{:<7} {:>8}  {:<36} yaw given up",
        "failed", "opposite", "full: compensable, thrust-to-weight"
    );
    for c in &d.cases {
        let opposite = c.opposite.map_or("-".into(), |o| o.to_string());
        let decided = match &c.reason {
            Some(r) => r.clone(),
            None => format!(
                "{:<36} {}",
                verdict(c.full.as_ref(), exact),
                verdict(c.yaw_free.as_ref(), exact)
            ),
        };
        let _ = writeln!(s, "{:<7} {:>8}  {decided}", c.failed, opposite);
    }
    let n = d.cases.len();
    let _ = writeln!(
        s,
        "recovered with the model's motors: {} of {n} single failures in full, {} of {n} with yaw given up",
        d.recovered, d.recovered_yaw_free
    );
}
