//! The failure lattice: patterns ordered by inclusion, one more failed rotor per edge.

use crate::analysis::{FailureAnalysis, Pattern};
use petgraph::graph::{DiGraph, NodeIndex};
use std::collections::HashMap;
use std::fmt::Write;

/// The Hasse diagram of the analysed patterns, with what it tells a designer.
#[derive(Clone, Debug)]
pub struct Lattice {
    /// Node weight: (pattern, compensable); edge σ → σ ∪ {r}.
    pub graph: DiGraph<(Pattern, bool), usize>,
    /// Non-compensable patterns all of whose one-smaller subsets are compensable.
    pub minimal_uncompensable: Vec<Pattern>,
    /// The aircraft hovers with every rotor working (the empty pattern is
    /// compensable). Without it no failure analysis applies, and the three
    /// facts below are `None` instead of vacuous.
    pub hovers: bool,
    /// Every subset of a compensable pattern is compensable (within the analysed range).
    pub closed_under_subsets: Option<bool>,
    /// The largest k such that any k failures are compensable.
    pub tolerates_any: Option<usize>,
    /// A largest rotor set whose every subset is compensable: these rotors may
    /// fail one at a time in any order and the aircraft stays controllable.
    pub longest_safe_sequence: Option<Pattern>,
}

impl Lattice {
    pub fn new(analysis: &FailureAnalysis) -> Lattice {
        let mut graph = DiGraph::new();
        let index: HashMap<Pattern, NodeIndex> = analysis
            .verdicts
            .iter()
            .map(|v| (v.pattern, graph.add_node((v.pattern, v.compensable))))
            .collect();
        for v in &analysis.verdicts {
            for r in 0..analysis.rotors {
                let bigger = Pattern(v.pattern.0 | 1 << r);
                if let (true, Some(&to)) = (bigger != v.pattern, index.get(&bigger)) {
                    graph.add_edge(index[&v.pattern], to, r + 1);
                }
            }
        }
        let parents_ok = |n: NodeIndex| {
            graph
                .neighbors_directed(n, petgraph::Incoming)
                .all(|p| graph[p].1)
        };
        let minimal_uncompensable = graph
            .node_indices()
            .filter(|&n| !graph[n].1 && parents_ok(n))
            .map(|n| graph[n].0)
            .collect();
        let hovers = analysis.get(Pattern(0)).is_some_and(|v| v.compensable);
        let closed_under_subsets =
            hovers.then(|| graph.node_indices().filter(|&n| graph[n].1).all(parents_ok));
        let tolerates_any = (0..=analysis.max_failures)
            .take_while(|&k| {
                analysis
                    .verdicts
                    .iter()
                    .filter(|v| v.pattern.len() == k)
                    .all(|v| v.compensable)
            })
            .last();
        let longest_safe_sequence = hovers.then(|| longest_safe(&graph));
        Lattice {
            graph,
            minimal_uncompensable,
            hovers,
            closed_under_subsets,
            tolerates_any,
            longest_safe_sequence,
        }
    }

    /// Graphviz DOT: compensable patterns green, others red.
    pub fn to_dot(&self) -> String {
        let mut s =
            String::from("digraph failures {\n  rankdir=TB;\n  node [shape=box, style=filled];\n");
        for n in self.graph.node_indices() {
            let (p, ok) = self.graph[n];
            let color = if ok { "palegreen" } else { "lightpink" };
            let _ = writeln!(s, "  n{} [label=\"{}\", fillcolor={color}];", p.0, p);
        }
        for e in self.graph.edge_indices() {
            let (a, b) = self.graph.edge_endpoints(e).expect("edge of this graph");
            let _ = writeln!(
                s,
                "  n{} -> n{} [label=\"{}\"];",
                self.graph[a].0.0, self.graph[b].0.0, self.graph[e]
            );
        }
        s.push_str("}\n");
        s
    }
}

/// Patterns are visited by size, so a pattern is "safe" when it is compensable
/// and every parent is safe; the first largest safe pattern wins.
fn longest_safe(graph: &DiGraph<(Pattern, bool), usize>) -> Pattern {
    let mut order: Vec<NodeIndex> = graph.node_indices().collect();
    order.sort_by_key(|&n| (graph[n].0.len(), graph[n].0.failed()));
    let mut safe = vec![false; graph.node_count()];
    let mut best = Pattern(0);
    for n in order {
        let ok = graph[n].1
            && graph
                .neighbors_directed(n, petgraph::Incoming)
                .all(|p| safe[p.index()]);
        safe[n.index()] = ok;
        if ok && graph[n].0.len() > best.len() {
            best = graph[n].0;
        }
    }
    best
}
