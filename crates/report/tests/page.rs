//! The page of a verify document: balanced markup with one element per section, every
//! document text escaped, and the document's numbers on the page.
//!
//! The documents in tests/data are `rotorproof verify … --json` outputs with the parts the
//! page does not read removed: `models/hexa-nnppnp.json --f-max 5` (every verdict class,
//! broken expectations; its name, source, a note and an expectation replaced by markup)
//! and `quad PPPP` (cannot hover).

use rotorproof_report::{Frame, Page, RotorMark, SECTIONS, Spin, VerifyView, render};

const HEXA: &str = include_str!("data/hexa-nnppnp-fmax5.json");
const QUAD: &str = include_str!("data/quad-pppp.json");

/// A regular frame with the document's spins (positions do not change the numbers shown).
fn frame_of(doc: &VerifyView) -> Frame {
    let n = doc.airframe.arrangement.len() as f64;
    Frame {
        rotors: doc
            .airframe
            .arrangement
            .chars()
            .enumerate()
            .map(|(i, c)| {
                let a = std::f64::consts::TAU * i as f64 / n;
                RotorMark {
                    x: 0.3 * a.cos(),
                    y: 0.3 * a.sin(),
                    z: 0.0,
                    spin: if c == 'P' { Spin::P } else { Spin::N },
                    tilted: false,
                }
            })
            .collect(),
    }
}

fn page_of(json: &str) -> (VerifyView, String) {
    let doc = VerifyView::from_json(json).unwrap();
    let frame = frame_of(&doc);
    let html = render(&Page {
        doc: &doc,
        frame: &frame,
        json_href: "verify.json",
        json_command: "rotorproof verify MODEL --json",
        policies: &[],
        policies_href: "policies.json",
    });
    (doc, html)
}

/// Elements without content in HTML.
const VOID: [&str; 3] = ["meta", "br", "hr"];

/// Every start tag closed in order (`<x/>` closes itself); the names of the tags seen.
fn balanced(html: &str) -> Result<Vec<String>, String> {
    let body = html.strip_prefix("<!DOCTYPE html>\n").ok_or("no doctype")?;
    let mut stack: Vec<String> = Vec::new();
    let mut seen = Vec::new();
    let mut rest = body;
    while let Some(start) = rest.find('<') {
        let end = rest[start..].find('>').ok_or("an unclosed '<'")? + start;
        let tag = &rest[start + 1..end];
        rest = &rest[end + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            match stack.pop() {
                Some(open) if open == name => {}
                other => return Err(format!("</{name}> closes {other:?}")),
            }
            continue;
        }
        let name: String = tag
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric())
            .collect();
        if name.is_empty() {
            return Err(format!("a stray '<' before {tag:?}"));
        }
        seen.push(name.clone());
        if name == "style" {
            let close = rest.find("</style>").ok_or("an unclosed style")?;
            rest = &rest[close + "</style>".len()..];
            continue;
        }
        if !tag.ends_with('/') && !VOID.contains(&name.as_str()) {
            stack.push(name);
        }
    }
    if stack.is_empty() {
        Ok(seen)
    } else {
        Err(format!("unclosed {stack:?}"))
    }
}

#[test]
fn markup_is_balanced_with_one_element_per_section() {
    for json in [HEXA, QUAD] {
        let (doc, html) = page_of(json);
        let tags = balanced(&html).unwrap_or_else(|e| panic!("{}: {e}", doc.airframe.arrangement));
        assert_eq!(
            tags.iter().filter(|t| *t == "section").count(),
            SECTIONS.len()
        );
        for s in SECTIONS {
            assert_eq!(
                html.matches(&format!("<section id=\"{}\">", s.id)).count(),
                1,
                "{}",
                s.id
            );
            assert!(
                html.contains(&format!("<a href=\"#{}\">", s.id)),
                "{}",
                s.id
            );
        }
        assert!(
            !tags.iter().any(|t| t == "script" || t == "img"),
            "{tags:?}"
        );
    }
}

#[test]
fn every_document_text_is_escaped() {
    let (doc, html) = page_of(HEXA);
    let texts = [
        doc.airframe.name.as_str(),
        doc.airframe.source.as_str(),
        doc.notes.last().unwrap().as_str(),
        doc.expectations.broken.last().unwrap().as_str(),
    ];
    for t in texts {
        assert!(t.contains('<') && !html.contains(t), "{t} appears raw");
        let escaped = rotorproof_report::esc(t);
        assert!(html.contains(&escaped), "{escaped} is not on the page");
    }
    // The name is in the title, the heading and the summary.
    assert!(html.matches(&rotorproof_report::esc(texts[0])).count() >= 3);
    assert!(!html.contains("<script") && !html.contains("<img") && !html.contains("<b>bold"));
}

/// "{count} of {total}" for every k, as the survival table and the lattice show it.
#[test]
fn the_document_numbers_are_on_the_page() {
    for json in [HEXA, QUAD] {
        let (doc, html) = page_of(json);
        let f = &doc.failures;
        for k in 0..=f.max_failures {
            let total = doc.patterns_of(k).count();
            let count = f.count(k);
            assert_eq!(
                count,
                doc.patterns_of(k).filter(|p| p.compensable).count(),
                "the document's count of {k}"
            );
            assert!(
                html.contains(&format!("<span class=\"num\">{count} of {total}</span>")),
                "survival: {count} of {total} for k = {k}"
            );
            assert!(
                html.contains(&format!(">{k} failed: {count} of {total}</text>")),
                "lattice: {k} failed: {count} of {total}"
            );
        }
        for p in &f.patterns {
            if let Some(t) = &p.min_thrust_to_weight {
                assert!(
                    html.contains(&rotorproof_report::esc(&t.exact)),
                    "threshold {} of {:?}",
                    t.exact,
                    p.failed
                );
            }
        }
        for row in &doc.survival.any {
            if let Some(t) = &row.min_thrust_to_weight {
                assert!(html.contains(&t.exact), "survival threshold {}", t.exact);
            }
        }
        for m in &f.minimal_uncompensable {
            let items: Vec<String> = m.iter().map(usize::to_string).collect();
            assert!(html.contains(&format!("{{{}}}", items.join(","))), "{m:?}");
        }
        if let Some(why) = &doc.hover_failure {
            assert!(html.contains(&rotorproof_report::esc(why)), "{why}");
        }
    }
}

/// Each single failure's row carries the class its document fields give and, when fatal, a reason.
#[test]
fn single_failures_show_their_verdict_and_why() {
    let (doc, html) = page_of(HEXA);
    let mut classes = std::collections::BTreeSet::new();
    for p in doc.patterns_of(1) {
        let class = rotorproof_report::Class::of(p);
        classes.insert(class.css());
        let why = rotorproof_report::why_not(&doc, p);
        assert_eq!(why.is_some(), !p.compensable, "{:?}", p.failed);
        let row = format!(
            "<tr><td class=\"num\">{}</td><td>{}</td><td class=\"{}\">{}</td>",
            p.failed[0],
            doc.airframe.arrangement.as_bytes()[p.failed[0] - 1] as char,
            class.css(),
            class.words()
        );
        assert!(html.contains(&row), "{row}");
        if let Some(why) = why {
            assert!(html.contains(&rotorproof_report::esc(&why)), "{why}");
        }
    }
    // The fixture was chosen to have all three.
    assert_eq!(classes.len(), 3, "{classes:?}");
}
