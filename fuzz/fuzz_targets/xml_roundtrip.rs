//! The lossless XML tree: bytes → decode → parse. When it parses,
//! 1. writing the unchanged tree gives the decoded text back byte for byte
//!    (the documented invariant of `xml::write`);
//! 2. writing every node canonically (all nodes marked changed) gives a
//!    text that parses again, to the same tree, and whose canonical write
//!    is the same text (a fixed point).
#![no_main]

use capstan::source::{SourceMap, decode};
use capstan::xml::{Document, NodeKind, ParseOptions, parse, write};
use libfuzzer_sys::fuzz_target;

/// Small limits so deep or huge inputs stop early instead of timing out.
const OPTS: ParseOptions = ParseOptions {
    max_depth: 200,
    max_nodes: 100_000,
    blank_text: true,
};

fn parse_str(sm: &mut SourceMap, name: &str, text: &str) -> Option<Document> {
    let text = capstan::source::Text::from(text);
    let id = sm.add(name, None, text.clone());
    parse(&text, id, &OPTS).0
}

fn canonical(doc: &Document) -> String {
    let mut d = doc.clone();
    for i in 0..d.len() {
        d.mark_changed(capstan::xml::NodeId(i as u32));
    }
    write::to_string(&d)
}

/// The tree as a list of items (what a reader sees), for comparing trees.
fn shape(doc: &Document) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack: Vec<(capstan::xml::NodeId, bool)> =
        doc.top.iter().rev().map(|&t| (t, false)).collect();
    while let Some((id, exit)) = stack.pop() {
        let Some(n) = doc.node(id) else { continue };
        if exit {
            out.push("end".into());
            continue;
        }
        match n {
            NodeKind::Element(e) => {
                let attrs: Vec<String> = e
                    .attrs()
                    .map(|a| format!("{}={:?}@{:?}", a.name(), a.value(), a.ns()))
                    .collect();
                out.push(format!("<{} {:?} {}", e.name(), e.ns(), attrs.join(" ")));
                stack.push((id, true));
                let kids: Vec<_> = e.children().collect();
                stack.extend(kids.into_iter().rev().map(|c| (c, false)));
            }
            NodeKind::Text { value, cdata } => out.push(format!("text {cdata} {value:?}")),
            NodeKind::Comment(c) => out.push(format!("comment {c:?}")),
            NodeKind::Pi(p) => out.push(format!("pi {p:?}")),
            NodeKind::Decl(d) => out.push(format!("decl {d:?}")),
            NodeKind::DocType(d) => out.push(format!("doctype {d:?}")),
        }
    }
    out
}

fuzz_target!(|data: &[u8]| {
    let Ok((text, _bom)) = decode(data) else {
        return;
    };
    let mut sm = SourceMap::new();
    let Some(doc) = parse_str(&mut sm, "a.xml", &text) else {
        return;
    };
    let raw = write::to_string(&doc);
    assert_eq!(raw, text, "an unchanged tree must round-trip byte for byte");

    let c1 = canonical(&doc);
    let doc2 = parse_str(&mut sm, "b.xml", &c1)
        .unwrap_or_else(|| panic!("canonical output does not parse: {c1:?}"));
    assert_eq!(
        shape(&doc),
        shape(&doc2),
        "canonical output changed the tree: {c1:?}"
    );
    let c2 = canonical(&doc2);
    assert_eq!(c1, c2, "canonical write is not a fixed point");
    assert_eq!(write::to_string(&doc2), c1);
});
