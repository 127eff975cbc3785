//! Which single failures are fatal, and why.

use crate::html::{esc, exact_full, exact_text};
use crate::verdict::{Class, why_not};
use crate::view::Page;

pub fn body(page: &Page) -> String {
    let doc = page.doc;
    let singles: Vec<_> = doc.patterns_of(1).collect();
    if singles.is_empty() {
        return "<p>No single failure was analysed (patterns of at most 0 failed rotors).</p>\n"
            .into();
    }
    let fatal = singles.iter().filter(|p| !p.compensable).count();
    let mut s = format!(
        "<p>{fatal} of {} single failures are fatal with the model's motors.</p>\n",
        singles.len()
    );
    s.push_str(
        "<table class=\"grid\">\n<thead><tr><th>rotor</th><th>spin</th><th>verdict</th>\
         <th>least thrust-to-weight</th><th>why not</th></tr></thead>\n<tbody>\n",
    );
    for p in singles {
        let rotor = p.failed[0];
        let spin = page
            .frame
            .rotors
            .get(rotor - 1)
            .map_or('?', |r| r.spin.letter());
        let class = Class::of(p);
        let ttw = p.min_thrust_to_weight.as_ref().map_or("never".into(), |t| {
            format!(
                "<span title=\"{}\">{}</span>",
                esc(&exact_full(t)),
                esc(&exact_text(t))
            )
        });
        let why = why_not(doc, p).map_or(String::new(), |w| esc(&w));
        s.push_str(&format!(
            "<tr><td class=\"num\">{rotor}</td><td>{spin}</td><td class=\"{}\">{}</td><td>{ttw}</td><td>{why}</td></tr>\n",
            class.css(),
            class.words()
        ));
    }
    s.push_str("</tbody>\n</table>\n");
    s
}
