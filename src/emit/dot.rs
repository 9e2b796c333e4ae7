//! The mechanism graph (Tsai & Lee §3c) as Graphviz DOT: thin edges are plain
//! lines labelled with their axis (joint), parallel-type pulley pairs
//! double lines (`color="black:invis:black"`), cross-type pairs heavy lines
//! (`penwidth=3`); transfer vertices are drawn double-circled; idlers are boxes.

use super::analysis::{EdgeItem, GraphSection, PairKind, VertexKind};
use std::collections::HashSet;

fn quote(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// DOT text of the mechanism graph, written from the graph section one
/// vertex and edge at a time.
pub fn to_dot(name: &str, g: GraphSection<'_>) -> String {
    let mut out = format!("graph {} {{\n  node [shape=circle];\n", quote(name));
    // A set: a chain of n joints has about n²/2 f-circuits and as many
    // idler vertices.
    let transfer: HashSet<String> = g.circuits().filter_map(|f| f.transfer_vertex).collect();
    for v in g.vertices() {
        let mut attrs = Vec::new();
        if v.kind == VertexKind::Idler {
            attrs.push("shape=box".to_string());
        }
        if transfer.contains(&v.name) {
            attrs.push("peripheries=2".to_string());
            attrs.push("xlabel=\"transfer\"".to_string());
        }
        let a = if attrs.is_empty() {
            String::new()
        } else {
            format!(" [{}]", attrs.join(", "))
        };
        out.push_str(&format!("  {}{a};\n", quote(&v.name)));
    }
    for e in g.edges() {
        let (from, to) = (quote(e.from()), quote(e.to()));
        let attrs = match &e {
            EdgeItem::Thin(t) => format!("label={}", quote(&t.axis)),
            EdgeItem::Pair(p) => {
                let style = match p.kind {
                    PairKind::Double => "color=\"black:invis:black\"",
                    PairKind::Heavy => "penwidth=3",
                };
                format!("{style}, label={}", quote(&p.pulleys.join("-")))
            }
        };
        out.push_str(&format!("  {from} -- {to} [{attrs}];\n"));
    }
    out.push_str("}\n");
    out
}

/// The kinematic tree as a second DOT graph (`digraph "NAME kinematic
/// tree"`), written after the mechanism graph so that the first graph of
/// the file stays what `capstan graph` always wrote: links as boxes,
/// joints as edges parent → child labelled `name (type)`.
pub fn tree_to_dot(name: &str, t: &super::svg::Tree) -> String {
    let mut out = format!(
        "digraph {} {{\n  node [shape=box, style=rounded];\n",
        quote(&format!("{name} kinematic tree"))
    );
    for l in &t.links {
        out.push_str(&format!("  {};\n", quote(l)));
    }
    for j in &t.joints {
        let (Some(p), Some(c)) = (t.links.get(j.parent), t.links.get(j.child)) else {
            continue;
        };
        let style = match j.kind.as_str() {
            "prismatic" => ", style=dashed",
            "fixed" => ", style=dotted",
            _ => "",
        };
        out.push_str(&format!(
            "  {} -> {} [label={}{style}];\n",
            quote(p),
            quote(c),
            quote(&format!("{} ({})", j.name, j.kind))
        ));
    }
    out.push_str("}\n");
    out
}
