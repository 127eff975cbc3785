//! Survival by k: how many of the patterns of k failed rotors are compensable, and the
//! least thrust-to-weight at which any k failures are.

use crate::html::{choose, esc, exact_full, exact_text};
use crate::view::Page;

pub fn body(page: &Page) -> String {
    let doc = page.doc;
    let f = &doc.failures;
    let n = doc.airframe.rotors;
    let mut s = String::from(
        "<table class=\"grid\">\n<thead><tr><th>failed rotors k</th><th>compensable with the \
         model's motors</th><th>compensable at some motor size</th><th>any k failures need \
         thrust-to-weight above</th><th>the model's motors</th></tr></thead>\n<tbody>\n",
    );
    for k in 0..=f.max_failures {
        let total = choose(n, k);
        let count = f.count(k);
        let unlimited = doc
            .patterns_of(k)
            .filter(|p| p.compensable_unlimited)
            .count();
        let need = doc
            .survival
            .any
            .iter()
            .find(|r| r.failures == k)
            .and_then(|r| r.min_thrust_to_weight.as_ref());
        let need_cell = need.map_or("never (no motor size)".into(), |t| {
            format!(
                "<span title=\"{}\">{}</span>",
                esc(&exact_full(t)),
                esc(&exact_text(t))
            )
        });
        let own = match doc.survival.survives {
            Some(d) if k <= d => "<td class=\"ok\">survive</td>",
            _ => "<td class=\"never\">do not survive every pattern</td>",
        };
        s.push_str(&format!(
            "<tr><td class=\"num\">{k}</td><td>{}</td><td class=\"num\">{unlimited} of {total}</td><td>{need_cell}</td>{own}</tr>\n",
            bar(count, total)
        ));
    }
    s.push_str("</tbody>\n</table>\n");
    s.push_str(
        "<p class=\"hint\">Thrust-to-weight is n·max f_max/(m·g) with the motor ranges scaled \
         together; a pattern is compensable when the hover wrench lies strictly inside what \
         the remaining rotors give.</p>\n",
    );
    s
}

/// "3 of 6" with a bar of that fraction.
fn bar(count: usize, total: usize) -> String {
    let pct = if total == 0 {
        0.0
    } else {
        100.0 * count as f64 / total as f64
    };
    format!(
        "<div class=\"bar\"><div style=\"width:{pct:.1}%\"></div></div><span class=\"num\">{count} of {total}</span>"
    )
}
