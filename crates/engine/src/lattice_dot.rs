//! The failure lattice of a verify document as Graphviz DOT (`verify --dot`):
//! drawn from the document's patterns alone, node for node and edge for edge
//! as the lattice the analysis built.

use crate::VerifyDocument;
use std::collections::HashSet;
use std::fmt::Write;

/// The node id of a pattern: the bit set of its failed rotors (rotor r is bit r − 1).
fn id(failed: &[usize]) -> u64 {
    failed.iter().fold(0, |m, r| m | 1 << (r - 1))
}

/// DOT: one node per analysed pattern (compensable green, others red), one edge
/// σ → σ ∪ {r} labelled r between analysed patterns.
pub fn lattice_dot(doc: &VerifyDocument) -> String {
    let patterns = &doc.failures.patterns;
    let mut s =
        String::from("digraph failures {\n  rankdir=TB;\n  node [shape=box, style=filled];\n");
    for p in patterns {
        let color = if p.compensable {
            "palegreen"
        } else {
            "lightpink"
        };
        let rotors: Vec<String> = p.failed.iter().map(usize::to_string).collect();
        let _ = writeln!(
            s,
            "  n{} [label=\"{{{}}}\", fillcolor={color}];",
            id(&p.failed),
            rotors.join(",")
        );
    }
    let analysed: HashSet<u64> = patterns.iter().map(|p| id(&p.failed)).collect();
    for p in patterns {
        let from = id(&p.failed);
        for r in 0..doc.airframe.rotors {
            let to = from | 1 << r;
            if to != from && analysed.contains(&to) {
                let _ = writeln!(s, "  n{from} -> n{to} [label=\"{}\"];", r + 1);
            }
        }
    }
    s.push_str("}\n");
    s
}

#[cfg(test)]
mod tests {
    use crate::{NoProgress, Source, VerifyRequest};

    /// The document's drawing is the analysis's own, for a frame with
    /// compensable and non-compensable patterns at several depths.
    #[test]
    fn the_document_draws_the_lattice_the_analysis_built() {
        for (frame, spins) in [("hexa", "NNPPNP"), ("quad", "X"), ("octo", "NNPPNNPP")] {
            let req = VerifyRequest::new(Source::Builtin {
                frame: frame.into(),
                arrangement: spins.into(),
            });
            let f = crate::verify::find(&req, &NoProgress).expect("a built-in frame verifies");
            let doc = crate::verify::report_of(&f, &req).document;
            assert_eq!(
                super::lattice_dot(&doc),
                f.lattice.to_dot(),
                "{frame} {spins}"
            );
        }
    }
}
