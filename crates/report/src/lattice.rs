//! The failure lattice: every analysed pattern, one row per number of failed rotors,
//! coloured by its verdict, its least thrust-to-weight in its tooltip; the minimal
//! non-compensable sets outlined and listed. Small lattices are drawn with labelled
//! nodes and the Hasse diagram's edges, large ones as rows of cells.

use crate::html::{esc, px, set};
use crate::verdict::{Class, tooltip};
use crate::view::{Page, PatternView};

const WIDTH: f64 = 1100.0;
const GAP: f64 = 4.0;
/// Width of a level's label on the left, in px.
const LABEL: f64 = 150.0;
/// A cell of a large lattice.
const CELL: f64 = 13.0;
/// Lattices with more patterns than this get no edges.
const MAX_EDGES_NODES: usize = 120;

pub fn body(page: &Page) -> String {
    let doc = page.doc;
    let f = &doc.failures;
    let mut s = String::new();
    if f.patterns.is_empty() {
        return "<p>No pattern was analysed.</p>\n".into();
    }
    s.push_str(&diagram(page));
    s.push_str(&format!(
        "<p>Minimal non-compensable sets (outlined): {}.</p>\n",
        if f.minimal_uncompensable.is_empty() {
            "none".to_string()
        } else {
            f.minimal_uncompensable
                .iter()
                .map(|m| esc(&set(m)))
                .collect::<Vec<_>>()
                .join(" ")
        }
    ));
    s.push_str(
        "<p class=\"hint\">Hover a pattern for its verdict and least thrust-to-weight.</p>\n",
    );
    s
}

/// A node's place and size.
struct Node<'a> {
    p: &'a PatternView,
    x: f64,
    y: f64,
    w: f64,
    h: f64,
}

fn diagram(page: &Page) -> String {
    let doc = page.doc;
    let levels: Vec<Vec<&PatternView>> = (0..=doc.failures.max_failures)
        .map(|k| doc.patterns_of(k).collect())
        .collect();
    let widest_label = doc
        .failures
        .patterns
        .iter()
        .map(|p| set(&p.failed).len())
        .max()
        .unwrap_or(2);
    let label_w = 7.5 * widest_label as f64 + 10.0;
    let widest_level = levels.iter().map(Vec::len).max().unwrap_or(1);
    let room = WIDTH - LABEL;
    let labelled = widest_level as f64 * (label_w + GAP) <= room;
    let (w, h) = if labelled {
        (label_w, 22.0)
    } else {
        (CELL, CELL)
    };
    let per_row = ((room / (w + GAP)).floor() as usize).max(1);
    let row_gap = if labelled { 46.0 } else { 10.0 };
    let mut nodes: Vec<Node> = Vec::new();
    let mut heads: Vec<(usize, f64)> = Vec::new();
    let mut y = 10.0;
    for (k, level) in levels.iter().enumerate() {
        heads.push((k, y));
        for (row, chunk) in level.chunks(per_row).enumerate() {
            let used = chunk.len() as f64 * (w + GAP) - GAP;
            let x0 = LABEL + (room - used) / 2.0;
            for (j, p) in chunk.iter().enumerate() {
                nodes.push(Node {
                    p,
                    x: x0 + j as f64 * (w + GAP),
                    y: y + row as f64 * (h + GAP),
                    w,
                    h,
                });
            }
        }
        let rows = level.len().div_ceil(per_row).max(1);
        y += rows as f64 * (h + GAP) - GAP + row_gap;
    }
    let height = y - row_gap + 10.0;
    let mut s = format!(
        "<svg class=\"lattice\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{}\" viewBox=\"0 0 {WIDTH} {}\" role=\"img\" aria-label=\"the failure lattice\">\n",
        px(height),
        px(height)
    );
    for (k, top) in heads {
        let count = doc.failures.count(k);
        s.push_str(&format!(
            "<text class=\"level\" x=\"4\" y=\"{}\">{k} failed: {count} of {}</text>\n",
            px(top + h * 0.7),
            levels[k].len()
        ));
    }
    if labelled && nodes.len() <= MAX_EDGES_NODES {
        s.push_str(&edges(&nodes));
    }
    let minimal = &doc.failures.minimal_uncompensable;
    for n in &nodes {
        let class = Class::of(n.p).css();
        let outline = if minimal.contains(&n.p.failed) {
            " minimal"
        } else {
            ""
        };
        let text = if labelled {
            format!(
                "<text x=\"{}\" y=\"{}\">{}</text>",
                px(n.x + n.w / 2.0),
                px(n.y + n.h * 0.7),
                esc(&set(&n.p.failed))
            )
        } else {
            String::new()
        };
        s.push_str(&format!(
            "<g class=\"node {class}{outline}\"><title>{}</title><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"3\"/>{text}</g>\n",
            esc(&tooltip(doc, n.p)),
            px(n.x),
            px(n.y),
            px(n.w),
            px(n.h)
        ));
    }
    s.push_str("</svg>\n");
    s
}

/// The Hasse diagram's edges: each pattern to the patterns with one rotor fewer.
fn edges(nodes: &[Node]) -> String {
    let mut s = String::from("<g class=\"edges\">");
    for a in nodes {
        for b in nodes {
            let covers = b.p.failed.len() + 1 == a.p.failed.len()
                && b.p.failed.iter().all(|r| a.p.failed.contains(r));
            if covers {
                s.push_str(&format!(
                    "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>",
                    px(b.x + b.w / 2.0),
                    px(b.y + b.h),
                    px(a.x + a.w / 2.0),
                    px(a.y)
                ));
            }
        }
    }
    s.push_str("</g>\n");
    s
}
