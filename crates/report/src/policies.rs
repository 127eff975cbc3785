//! What the flight stacks' failure policies recover: each single failure, the
//! rotor the policy also stops or reverses, and the verdicts, full and yaw free.

use crate::html::{esc, exact_full, exact_text};
use crate::view::{Page, PolicyVerdictView, PolicyView};

fn verdict(v: Option<&PolicyVerdictView>) -> String {
    let Some(v) = v else {
        return "<td>-</td>".into();
    };
    let need = v.min_thrust_to_weight.as_ref().map_or("never".into(), |t| {
        format!(
            "above <span title=\"{}\">{}</span>",
            esc(&exact_full(t)),
            esc(&exact_text(t))
        )
    });
    let (class, word) = if v.compensable {
        ("ok", "recovered")
    } else {
        ("never", "not recovered")
    };
    format!("<td class=\"{class}\">{word}; {need}</td>")
}

fn table(p: &PolicyView) -> String {
    let n = p.cases.len();
    let mut s = format!(
        "<h3>{}</h3>\n<p>{}. {}. With the model's motors: {} of {n} single failures recovered in full, {} of {n} with yaw given up.</p>\n",
        esc(&p.name),
        esc(&p.action),
        esc(&p.scope),
        p.recovered,
        p.recovered_yaw_free
    );
    s.push_str("<table class=\"grid\">\n<thead><tr><th>failed</th><th>opposite</th><th>all four outputs</th><th>yaw given up</th></tr></thead>\n<tbody>\n");
    for c in &p.cases {
        let opposite = c.opposite.map_or("-".into(), |o| o.to_string());
        let cells = match &c.reason {
            Some(r) => format!("<td colspan=\"2\">{}</td>", esc(r)),
            None => format!(
                "{}{}",
                verdict(c.full.as_ref()),
                verdict(c.yaw_free.as_ref())
            ),
        };
        s.push_str(&format!(
            "<tr><td class=\"num\">{}</td><td class=\"num\">{opposite}</td>{cells}</tr>\n",
            c.failed
        ));
    }
    s.push_str("</tbody>\n</table>\n");
    s
}

pub fn body(page: &Page) -> String {
    let mut s = format!(
        "<p>Thresholds are n·max f_max/(m·g), the motor ranges scaled together. <a href=\"{}\">policies JSON</a></p>\n",
        esc(page.policies_href)
    );
    for p in page.policies {
        s.push_str(&table(p));
    }
    s
}
