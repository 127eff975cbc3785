//! Yaw given up: which patterns still hover spinning, above which
//! thrust-to-weight, and at what yaw torque and steady yaw rate.

use crate::html::{esc, exact_full, exact_text, set};
use crate::view::{ExactView, Page, YawPatternView};

fn exact(t: &ExactView) -> String {
    format!(
        "<span title=\"{}\">{}</span>",
        esc(&exact_full(t)),
        esc(&exact_text(t))
    )
}

fn row(p: &YawPatternView) -> Option<String> {
    let yaw = p.yaw.as_ref()?;
    let ttw = p.min_thrust_to_weight.as_ref().map_or("-".into(), exact);
    let end = |e: &Option<ExactView>, inf: &str| e.as_ref().map_or(inf.into(), exact);
    let rate = yaw
        .steady_yaw_rate
        .as_ref()
        .map_or("none (c_r = 0)".into(), exact);
    Some(format!(
        "<tr><td>{}</td><td>{ttw}</td><td>[{}, {}]</td><td>{}</td><td>{rate}</td></tr>\n",
        set(&p.failed),
        end(&yaw.torque_min, "−∞"),
        end(&yaw.torque_max, "∞"),
        exact(&yaw.least_torque)
    ))
}

pub fn body(page: &Page) -> String {
    let d = &page.doc.yaw_free;
    let mut s = format!(
        "<p>With yaw given up: {}. The vehicle spins, and can still hover and land.</p>\n",
        esc(&d.definition)
    );
    s.push_str("<table class=\"grid\">\n<thead><tr><th>any k failures</th><th>need thrust-to-weight above, yaw given up</th></tr></thead>\n<tbody>\n");
    for r in &d.survival.any {
        let need = r
            .min_thrust_to_weight
            .as_ref()
            .map_or("never (no motor size)".into(), exact);
        s.push_str(&format!(
            "<tr><td class=\"num\">{}</td><td>{need}</td></tr>\n",
            r.failures
        ));
    }
    s.push_str("</tbody>\n</table>\n");
    let rows: Vec<String> = d.patterns.iter().filter_map(row).collect();
    if rows.is_empty() {
        s.push_str("<p>No pattern hovers only with yaw given up (with the model's motors).</p>\n");
        return s;
    }
    s.push_str(&format!(
        "<p>{} pattern(s) hover only with yaw given up (with the model's motors):</p>\n",
        rows.len()
    ));
    s.push_str("<table class=\"grid\">\n<thead><tr><th>failed</th><th>least thrust-to-weight</th><th>yaw torques held at hover (N·m)</th><th>least T_z (N·m)</th><th>steady yaw rate T_z/c_r (rad/s)</th></tr></thead>\n<tbody>\n");
    for r in rows {
        s.push_str(&r);
    }
    s.push_str("</tbody>\n</table>\n");
    s
}
