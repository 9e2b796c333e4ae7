//! The mechanism graph (Tsai & Lee §3c) as Graphviz DOT: thin edges are plain
//! lines labelled with their axis (joint), parallel-type pulley pairs
//! double lines (`color="black:invis:black"`), cross-type pairs heavy lines
//! (`penwidth=3`); transfer vertices are drawn double-circled; idlers are boxes.

use super::analysis::{EdgeItem, GraphSection, PairKind, VertexItem, VertexKind};
use std::collections::{HashMap, HashSet};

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
    let transfer: HashSet<usize> = g.circuits().filter_map(|f| f.transfer_index).collect();
    let mut ids = NodeIds::new(g);
    for (i, v) in g.vertices().enumerate() {
        let id = ids.assign(i, &v);
        let mut attrs = Vec::new();
        if id != v.name {
            attrs.push(format!("label={}", quote(&v.name)));
        }
        if v.kind == VertexKind::Idler {
            attrs.push("shape=box".to_string());
        }
        if transfer.contains(&i) {
            attrs.push("peripheries=2".to_string());
            attrs.push("xlabel=\"transfer\"".to_string());
        }
        let a = if attrs.is_empty() {
            String::new()
        } else {
            format!(" [{}]", attrs.join(", "))
        };
        out.push_str(&format!("  {}{a};\n", quote(&id)));
    }
    for e in g.edges() {
        let [a, b] = e.ends();
        let (from, to) = (quote(ids.get(a, e.from())), quote(ids.get(b, e.to())));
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

/// DOT node ids: a vertex's name, except for an idler named like a link
/// (the extension lets a pulley and a link share a name), which gets the
/// name with `(idler)` (and a number if that is taken too) so that the two
/// stay two nodes; its label shows the plain name. Only the renamed are
/// kept, so a chain's n²/2 idlers are not held.
struct NodeIds {
    links: HashSet<String>,
    taken: HashSet<String>,
    renamed: HashMap<usize, String>,
}

impl NodeIds {
    fn new(g: GraphSection<'_>) -> NodeIds {
        let links: HashSet<String> = g
            .vertices()
            .filter(|v| v.kind == VertexKind::Link)
            .map(|v| v.name)
            .collect();
        let mut taken = links.clone();
        let idlers = || g.vertices().filter(|v| v.kind == VertexKind::Idler);
        if idlers().any(|v| links.contains(&v.name)) {
            // A new id must not be any vertex's name either.
            taken.extend(idlers().map(|v| v.name));
        }
        NodeIds {
            links,
            taken,
            renamed: HashMap::new(),
        }
    }

    fn assign(&mut self, i: usize, v: &VertexItem) -> String {
        let clash = v.kind == VertexKind::Idler && self.links.contains(&v.name);
        if !clash {
            return v.name.clone();
        }
        let base = format!("{} (idler)", v.name);
        let mut id = base.clone();
        let mut k = 2;
        while !self.taken.insert(id.clone()) {
            id = format!("{base} {k}");
            k += 1;
        }
        self.renamed.insert(i, id.clone());
        id
    }

    fn get<'a>(&'a self, i: usize, name: &'a str) -> &'a str {
        self.renamed.get(&i).map_or(name, String::as_str)
    }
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
