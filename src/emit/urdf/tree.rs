//! Small edits of the lossless XML tree: build new elements with the
//! document's indentation, insert them before an element's closing
//! whitespace, remove children with the whitespace before them.
//!
//! Untouched nodes stay raw and are copied byte for byte by
//! [`crate::xml::write::to_string`]; new nodes are written canonically.

use crate::source::Span;
use crate::xml::{Document, NodeId, NodeKind};

/// An element to build: name, attributes, text or children.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub text: Option<String>,
    pub children: Vec<Spec>,
}

impl Spec {
    /// `<name/>`.
    pub fn new(name: &str) -> Spec {
        Spec {
            name: name.to_string(),
            attrs: Vec::new(),
            text: None,
            children: Vec::new(),
        }
    }

    /// Adds an attribute.
    pub fn attr(mut self, name: &str, value: impl Into<String>) -> Spec {
        self.attrs.push((name.to_string(), value.into()));
        self
    }

    /// Sets the text content.
    pub fn text(mut self, text: impl Into<String>) -> Spec {
        self.text = Some(text.into());
        self
    }

    /// Adds a child element.
    pub fn child(mut self, c: Spec) -> Spec {
        self.children.push(c);
        self
    }
}

/// A span for nodes built in memory (never raw, so never read).
fn no_span(doc: &Document) -> Span {
    Span::point(doc.file, 0)
}

/// A text node.
pub fn text_node(doc: &mut Document, s: &str) -> NodeId {
    let span = no_span(doc);
    doc.push_text(s, false, span)
}

/// Builds `spec` as a subtree; children go on their own lines, indented
/// by `indent` + `unit`.
pub fn build(doc: &mut Document, spec: &Spec, indent: &str, unit: &str) -> NodeId {
    let span = no_span(doc);
    let id = doc.push_element(&spec.name, None, span);
    for (n, v) in &spec.attrs {
        doc.push_attr(id, n, None, v, span);
    }
    if let Some(t) = &spec.text {
        let t = text_node(doc, t);
        doc.append(id, t);
    }
    let inner = format!("{indent}{unit}");
    for c in &spec.children {
        let ws = text_node(doc, &format!("\n{inner}"));
        doc.append(id, ws);
        let cid = build(doc, c, &inner, unit);
        doc.append(id, cid);
    }
    if !spec.children.is_empty() {
        let ws = text_node(doc, &format!("\n{indent}"));
        doc.append(id, ws);
    }
    id
}

/// Whitespace-only text.
fn is_ws(doc: &Document, id: NodeId) -> Option<&str> {
    match doc.node(id) {
        Some(NodeKind::Text {
            value,
            cdata: false,
        }) if value.trim().is_empty() => Some(value),
        _ => None,
    }
}

/// The indentation of `parent`'s children (the text after the last newline
/// of the first whitespace child), and of its closing tag.
pub fn indents(doc: &Document, parent: NodeId) -> (String, String) {
    let kids = doc
        .element(parent)
        .map(|e| e.children().collect::<Vec<_>>())
        .unwrap_or_default();
    let after_nl = |s: &str| s.rsplit('\n').next().unwrap_or("").to_string();
    let child = kids
        .first()
        .and_then(|&k| is_ws(doc, k))
        .map(after_nl)
        .unwrap_or_default();
    let close = kids
        .last()
        .and_then(|&k| is_ws(doc, k))
        .map(after_nl)
        .unwrap_or_default();
    (child, close)
}

/// The indentation step: the child indent minus the closing indent.
pub fn unit(doc: &Document, parent: NodeId) -> String {
    let (child, close) = indents(doc, parent);
    let u = child.strip_prefix(close.as_str()).unwrap_or("");
    if u.is_empty() {
        "  ".to_string()
    } else {
        u.to_string()
    }
}

/// Appends `spec` as the last child element of `parent`, on its own line
/// before the closing whitespace.
pub fn append_spec(doc: &mut Document, parent: NodeId, spec: &Spec, unit: &str) -> NodeId {
    let (child_indent, _) = indents(doc, parent);
    let closing = doc
        .element(parent)
        .and_then(|e| e.last_child())
        .filter(|&k| is_ws(doc, k).is_some());
    let has_ws = closing.is_some();
    let ws = text_node(
        doc,
        &if has_ws {
            format!("\n{child_indent}")
        } else {
            String::new()
        },
    );
    let id = build(doc, spec, &child_indent, unit);
    if let Some(e) = doc.element(parent) {
        let mut kids: Vec<NodeId> = e.children().collect();
        let at = if has_ws {
            kids.len().saturating_sub(1)
        } else {
            kids.len()
        };
        // After the element before the closing whitespace: the existing
        // closing whitespace stays last, ours goes before the new element.
        kids.insert(at, id);
        if has_ws {
            kids.insert(at, ws);
        }
        doc.set_children(parent, &kids);
    }
    id
}

/// Removes `child` from `parent`, with the whitespace just before it.
pub fn remove(doc: &mut Document, parent: NodeId, child: NodeId) {
    let kids = doc
        .element(parent)
        .map(|e| e.children().collect::<Vec<_>>())
        .unwrap_or_default();
    let Some(pos) = kids.iter().position(|&k| k == child) else {
        return;
    };
    let ws_before = pos
        .checked_sub(1)
        .and_then(|p| kids.get(p).copied())
        .filter(|&k| is_ws(doc, k).is_some());
    let kept: Vec<NodeId> = kids
        .into_iter()
        .filter(|&k| k != child && Some(k) != ws_before)
        .collect();
    doc.set_children(parent, &kept);
}
