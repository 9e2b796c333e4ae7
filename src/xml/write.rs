//! Writes a [`Document`] back to text.
//!
//! Nodes still marked `raw` are copied from the source byte for byte, so
//! an unchanged document round-trips exactly; other nodes are written in
//! a canonical form (double quotes, `&quot;` escapes, `<a/>` when empty).

use super::{Document, NodeId, NodeKind, escape_attr, escape_text};

enum Step {
    Enter(NodeId),
    Exit(NodeId),
}

/// The document as text.
pub fn to_string(doc: &Document) -> String {
    let mut out = String::with_capacity(doc.source.len() + 64);
    if doc.bom {
        out.push('\u{feff}');
    }
    for &id in &doc.top {
        write_node(doc, id, &mut out);
    }
    out
}

/// One node and its subtree as text.
pub fn write_node(doc: &Document, id: NodeId, out: &mut String) {
    let mut stack = vec![Step::Enter(id)];
    while let Some(step) = stack.pop() {
        match step {
            Step::Enter(id) => enter(doc, id, out, &mut stack),
            Step::Exit(id) => exit(doc, id, out),
        }
    }
}

fn raw_slice(doc: &Document, id: NodeId, part: Option<crate::source::Span>) -> Option<&str> {
    let span = part?;
    (doc.is_raw(id) && span.file == doc.file)
        .then(|| doc.source.get(span.range()))
        .flatten()
}

fn enter(doc: &Document, id: NodeId, out: &mut String, stack: &mut Vec<Step>) {
    let Some(node) = doc.node(id) else {
        return;
    };
    if let NodeKind::Element(e) = node {
        if let Some(raw) = raw_slice(doc, id, Some(e.start_tag())) {
            out.push_str(raw);
        } else {
            out.push('<');
            out.push_str(e.name());
            for a in e.attrs() {
                out.push(' ');
                out.push_str(a.name());
                out.push_str("=\"");
                out.push_str(&escape_attr(a.value()));
                out.push('"');
            }
            if !e.has_children() {
                out.push_str("/>");
                return;
            }
            out.push('>');
        }
        if e.end_tag().is_none() && doc.is_raw(id) {
            return; // self-closing in the source
        }
        stack.push(Step::Exit(id));
        let mark = stack.len();
        stack.extend(e.children().map(Step::Enter));
        if let Some(kids) = stack.get_mut(mark..) {
            kids.reverse();
        }
        return;
    }
    if let Some(raw) = raw_slice(doc, id, doc.span(id)) {
        out.push_str(raw);
        return;
    }
    match node {
        NodeKind::Text { value, cdata: true } => {
            out.push_str("<![CDATA[");
            out.push_str(value);
            out.push_str("]]>");
        }
        NodeKind::Text { value, .. } => out.push_str(&escape_text(value)),
        NodeKind::Comment(c) => {
            out.push_str("<!--");
            out.push_str(c);
            out.push_str("-->");
        }
        NodeKind::Pi(p) => {
            out.push_str("<?");
            out.push_str(p);
            out.push_str("?>");
        }
        NodeKind::Decl(d) => {
            out.push_str("<?");
            out.push_str(d);
            out.push_str("?>");
        }
        NodeKind::DocType(d) => {
            out.push_str("<!DOCTYPE ");
            out.push_str(d);
            out.push('>');
        }
        NodeKind::Element(_) => {}
    }
}

fn exit(doc: &Document, id: NodeId, out: &mut String) {
    let Some(e) = doc.element(id) else {
        return;
    };
    if let Some(raw) = raw_slice(doc, id, e.end_tag()) {
        out.push_str(raw);
    } else {
        out.push_str("</");
        out.push_str(e.name());
        out.push('>');
    }
}
