//! The summary (the airframe, the verdict, notes and broken expectations) and the
//! data section (the link to the verify JSON).

use crate::html::{esc, exact_text, set};
use crate::view::{AirframeView, Page, VerifyView};

pub fn body(page: &Page) -> String {
    let doc = page.doc;
    let a = &doc.airframe;
    let mut s = String::new();
    s.push_str(&verdict(doc));
    s.push_str("<table class=\"facts\">\n");
    let mut row = |k: &str, v: String| s.push_str(&format!("<tr><th>{k}</th><td>{v}</td></tr>\n"));
    row("model", esc(&a.name));
    row("source", esc(&a.source));
    row(
        "rotors",
        format!("{}, spins {} from rotor 1", a.rotors, esc(&a.arrangement)),
    );
    if let Some(w) = &a.resolved_from {
        let note = a.resolution_note.as_deref().unwrap_or("");
        row("written", format!("{} ({})", esc(w), esc(note)));
    }
    row(
        "mass, g",
        format!("{} kg, {} m/s²", esc(&a.mass), esc(&a.g)),
    );
    row("thrust limit", limit(a));
    let ttw = doc
        .survival
        .model_thrust_to_weight
        .as_ref()
        .map_or("unlimited thrust".into(), |t| esc(&exact_text(t)));
    row("thrust-to-weight", ttw);
    let f = &doc.failures;
    if let (Some(closed), Some(seq)) = (f.closed_under_subsets, &f.longest_safe_sequence) {
        row(
            "closed under subsets",
            if closed { "yes" } else { "no" }.into(),
        );
        row("longest safe failure sequence", esc(&set(seq)));
    }
    s.push_str("</table>\n");
    // verify's notes say "note: …" themselves.
    s.push_str(&lines("notes", "", &doc.notes));
    s.push_str(&lines(
        "broken",
        "<b>expectation failed:</b> ",
        &doc.expectations.broken,
    ));
    s
}

/// The one-line verdict: what the model's motors survive, or why it cannot hover.
fn verdict(doc: &VerifyView) -> String {
    if let Some(why) = &doc.hover_failure {
        return format!("<p class=\"verdict never\">{}</p>\n", esc(why));
    }
    let deeper = doc
        .survival
        .any
        .iter()
        .rev()
        .find(|r| r.min_thrust_to_weight.is_some() && Some(r.failures) > doc.survival.survives)
        .map_or(String::new(), |r| {
            let t = r
                .min_thrust_to_weight
                .as_ref()
                .map_or(String::new(), exact_text);
            format!(
                " Any {} failed rotor(s) would be compensable above thrust-to-weight {}.",
                r.failures,
                esc(&t)
            )
        });
    match doc.survival.survives {
        Some(0) => format!(
            "<p class=\"verdict needs\">The model's motors hover, but some single failure is not compensable.{deeper}</p>\n"
        ),
        Some(k) => format!(
            "<p class=\"verdict ok\">The model's motors compensate any {k} failed rotor(s).{deeper}</p>\n"
        ),
        None => {
            format!("<p class=\"verdict never\">The model's motors cannot hover.{deeper}</p>\n")
        }
    }
}

/// "6.5 N per rotor", each rotor's range when they differ, or "none".
fn limit(a: &AirframeView) -> String {
    if let Some(ranges) = &a.thrust_ranges {
        let each: Vec<String> = ranges
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let top = if r.f_max.is_empty() { "∞" } else { &r.f_max };
                format!("{}: [{}, {}]", i + 1, esc(&r.f_min), esc(top))
            })
            .collect();
        return format!("per rotor (N) {}", each.join(", "));
    }
    a.f_max
        .as_ref()
        .map_or("none (thrusts in [0, ∞))".into(), |f| {
            format!("{} N per rotor", esc(f))
        })
}

/// A list of document texts after a fixed (markup) label.
fn lines(class: &str, label: &str, items: &[String]) -> String {
    if items.is_empty() {
        return String::new();
    }
    let mut s = format!("<ul class=\"{class}\">\n");
    for i in items {
        s.push_str(&format!("<li>{label}{}</li>\n", esc(i)));
    }
    s.push_str("</ul>\n");
    s
}

pub fn files(page: &Page) -> String {
    let href = esc(page.json_href);
    let command = esc(page.json_command);
    format!(
        "<p>Everything on this page is drawn from <a href=\"{href}\">{href}</a>, the output of \
         <code>{command}</code> for this frame (schema: docs/schema/verify.json \
         of rotorproof), and from the model's rotor positions and spins. Thresholds are exact \
         there; the page rounds them to four decimals.</p>\n"
    )
}
