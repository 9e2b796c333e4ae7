//! A lossless, span-carrying XML tree built on quick-xml.
//!
//! Every node and attribute knows its byte range in the source file.
//! Comments, processing instructions, the declaration, the doctype and
//! all whitespace are kept, so [`write::to_string`] reproduces an
//! unchanged document byte for byte. Nodes built or changed in memory
//! lose their raw text and are written in a canonical form.

pub mod escape;
pub mod num;
mod parse;
pub mod write;

pub use escape::{escape_attr, escape_text};
pub use parse::{ParseOptions, is_name, parse};

use crate::source::{FileId, Span};
use std::sync::Arc;

/// The text of a name, attribute value or text node: stored inline up to
/// 24 bytes (nearly every URDF name, number list and whitespace run), so a
/// large file's tree is not a million small heap strings.
pub type XStr = compact_str::CompactString;

/// Index of a node in a [`Document`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);

impl From<NodeId> for crate::diag::Anchor {
    fn from(n: NodeId) -> crate::diag::Anchor {
        crate::diag::Anchor(n.0)
    }
}

/// A parsed (or built) XML document.
#[derive(Debug, Clone)]
pub struct Document {
    pub file: FileId,
    nodes: Vec<Node>,
    /// Top-level nodes in order (declaration, comments, whitespace, root…).
    pub top: Vec<NodeId>,
    /// The root element.
    pub root: Option<NodeId>,
    /// The source text, for raw (byte-stable) output.
    pub source: Arc<str>,
    /// Whether the file started with a UTF-8 byte order mark.
    pub bom: bool,
}

#[derive(Debug, Clone)]
pub struct Node {
    pub kind: NodeKind,
    /// The whole node, from `<` of the start tag to `>` of the end tag.
    pub span: Span,
    pub parent: Option<NodeId>,
    /// Whether the source bytes in `span` are still this node's text.
    /// Cleared by every mutation.
    pub raw: bool,
}

#[derive(Debug, Clone)]
pub enum NodeKind {
    /// Boxed: an element is four times the size of the other kinds, and
    /// the node list holds as many texts (the whitespace between tags).
    Element(Box<Element>),
    /// Character data, unescaped. `cdata` marks `<![CDATA[…]]>` sections.
    Text {
        value: XStr,
        cdata: bool,
    },
    Comment(String),
    /// `<?target content?>` (content as written).
    Pi(String),
    /// `<?xml …?>` (content as written).
    Decl(String),
    /// `<!DOCTYPE …>` (content as written).
    DocType(String),
}

#[derive(Debug, Clone)]
pub struct Element {
    /// The qualified name as written (`capstan:pulley`).
    pub name: XStr,
    /// The namespace URI the prefix (or default namespace) is bound to.
    pub ns: Option<Arc<str>>,
    pub attrs: Vec<Attr>,
    pub children: Vec<NodeId>,
    /// `<name …>` or `<name …/>`.
    pub start_tag: Span,
    /// `</name>`; `None` when self-closing.
    pub end_tag: Option<Span>,
}

impl Element {
    /// The name without its prefix.
    pub fn local_name(&self) -> &str {
        self.name.rsplit_once(':').map_or(&self.name, |(_, l)| l)
    }

    /// The prefix, if any.
    pub fn prefix(&self) -> Option<&str> {
        self.name.split_once(':').map(|(p, _)| p)
    }

    pub fn attr(&self, name: &str) -> Option<&Attr> {
        self.attrs.iter().find(|a| a.name == name)
    }

    pub fn attr_value(&self, name: &str) -> Option<&str> {
        self.attr(name).map(|a| a.value.as_str())
    }

    /// Whether the element is `local` in namespace `ns`.
    pub fn is(&self, ns: Option<&str>, local: &str) -> bool {
        self.local_name() == local && self.ns.as_deref() == ns
    }
}

#[derive(Debug, Clone)]
pub struct Attr {
    /// Qualified name as written.
    pub name: XStr,
    /// The namespace URI of a prefixed attribute.
    pub ns: Option<Arc<str>>,
    /// Value with references replaced and whitespace normalised (XML 1.0 §3.3.3).
    pub value: XStr,
    /// `name="value"` as a whole.
    pub span: Span,
    pub name_span: Span,
    /// The value between the quotes.
    pub value_span: Span,
    /// The quote character used.
    pub quote: u8,
}

impl Document {
    /// An empty document for building trees in memory.
    pub fn new(file: FileId) -> Document {
        Document {
            file,
            nodes: Vec::new(),
            top: Vec::new(),
            root: None,
            source: Arc::from(""),
            bom: false,
        }
    }

    pub fn node(&self, id: NodeId) -> Option<&Node> {
        self.nodes.get(id.0 as usize)
    }

    pub fn node_mut(&mut self, id: NodeId) -> Option<&mut Node> {
        self.nodes.get_mut(id.0 as usize)
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub fn element(&self, id: NodeId) -> Option<&Element> {
        match &self.node(id)?.kind {
            NodeKind::Element(e) => Some(e),
            _ => None,
        }
    }

    /// The element, marked as changed (its raw text is dropped).
    pub fn element_mut(&mut self, id: NodeId) -> Option<&mut Element> {
        let node = self.node_mut(id)?;
        node.raw = false;
        match &mut node.kind {
            NodeKind::Element(e) => Some(e),
            _ => None,
        }
    }

    /// Child elements of `id`, in order.
    pub fn child_elements(&self, id: NodeId) -> impl Iterator<Item = (NodeId, &Element)> + '_ {
        self.element(id)
            .map(|e| e.children.as_slice())
            .unwrap_or(&[])
            .iter()
            .filter_map(move |&c| self.element(c).map(|e| (c, e)))
    }

    /// The concatenated text of the direct text children of `id`.
    pub fn text(&self, id: NodeId) -> String {
        let mut s = String::new();
        if let Some(e) = self.element(id) {
            for &c in &e.children {
                if let Some(Node {
                    kind: NodeKind::Text { value, .. },
                    ..
                }) = self.node(c)
                {
                    s.push_str(value);
                }
            }
        }
        s
    }

    /// Room for `n` more nodes without growing (the parser reserves an
    /// estimate from the text, so a large file is not copied at every
    /// doubling of the node list).
    pub fn reserve(&mut self, n: usize) {
        self.nodes.reserve_exact(n);
    }

    /// Gives back room reserved beyond the nodes there are.
    pub fn shrink_to_fit(&mut self) {
        self.nodes.shrink_to_fit();
    }

    /// Adds a node (not yet linked to a parent).
    pub fn push(&mut self, kind: NodeKind, span: Span) -> NodeId {
        let id = NodeId(u32::try_from(self.nodes.len()).unwrap_or(u32::MAX));
        self.nodes.push(Node {
            kind,
            span,
            parent: None,
            raw: false,
        });
        id
    }

    /// Appends `child` to the children of element `parent`.
    pub fn append(&mut self, parent: NodeId, child: NodeId) {
        if let Some(e) = self.element_mut(parent) {
            e.children.push(child);
        }
        if let Some(n) = self.node_mut(child) {
            n.parent = Some(parent);
        }
    }

    /// The child list of element `id`, for inserting or removing children.
    /// Unlike [`Document::element_mut`] the element's own start and end tags
    /// stay raw (the writer writes children from the list), so an element
    /// whose children change keeps its tags byte for byte. A self-closing
    /// source element has no end tag to keep and is marked changed.
    pub fn children_mut(&mut self, id: NodeId) -> Option<&mut Vec<NodeId>> {
        let node = self.node_mut(id)?;
        if let NodeKind::Element(e) = &node.kind
            && e.end_tag.is_none()
        {
            node.raw = false;
        }
        match &mut node.kind {
            NodeKind::Element(e) => Some(&mut e.children),
            _ => None,
        }
    }

    /// Iterates over all nodes below `id` (not including it) in document order.
    pub fn descendants(&self, id: NodeId) -> Descendants<'_> {
        let mut stack = Vec::new();
        if let Some(e) = self.element(id) {
            stack.extend(e.children.iter().rev().copied());
        }
        Descendants { doc: self, stack }
    }
}

/// Pre-order iterator over a subtree (no recursion, any depth).
pub struct Descendants<'a> {
    doc: &'a Document,
    stack: Vec<NodeId>,
}

impl Iterator for Descendants<'_> {
    type Item = NodeId;
    fn next(&mut self) -> Option<NodeId> {
        let id = self.stack.pop()?;
        if let Some(e) = self.doc.element(id) {
            self.stack.extend(e.children.iter().rev().copied());
        }
        Some(id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::SourceMap;

    fn parse_str(s: &str) -> (Option<Document>, Vec<crate::diag::Diagnostic>) {
        let mut sm = SourceMap::new();
        let text: Arc<str> = Arc::from(s);
        let id = sm.add("t.xml", None, text.clone());
        parse(&text, id, &ParseOptions::default())
    }

    #[test]
    fn round_trip_is_byte_stable() {
        let src = "<?xml version=\"1.0\"?>\n<!-- c -->\n<robot name='r' xmlns:capstan=\"urn:capstan:tendon:1\">\n  <link  name = \"a\" />\n  <capstan:pulley name=\"p\"/><?pi x?>\n  <![CDATA[ <x> ]]> &amp; &#65;\n</robot>\n";
        let (doc, diags) = parse_str(src);
        assert!(diags.is_empty(), "{diags:?}");
        let doc = doc.unwrap();
        assert_eq!(write::to_string(&doc), src);
        let root = doc.root.unwrap();
        let kids: Vec<_> = doc
            .child_elements(root)
            .map(|(_, e)| e.local_name().to_string())
            .collect();
        assert_eq!(kids, ["link", "pulley"]);
        let (_, p) = doc.child_elements(root).nth(1).unwrap();
        assert_eq!(p.ns.as_deref(), Some("urn:capstan:tendon:1"));
        let (_, l) = doc.child_elements(root).next().unwrap();
        let a = l.attr("name").unwrap();
        assert_eq!(&src[a.value_span.range()], "a");
        assert_eq!(&src[a.span.range()], "name = \"a\"");
    }

    #[test]
    fn modified_nodes_are_rewritten() {
        let (doc, _) = parse_str("<robot name=\"r\">\n  <link name=\"a\"/>\n</robot>");
        let mut doc = doc.unwrap();
        let root = doc.root.unwrap();
        let (lid, _) = doc.child_elements(root).next().unwrap();
        doc.element_mut(lid).unwrap().attrs[0].value = "b\"".into();
        assert_eq!(
            write::to_string(&doc),
            "<robot name=\"r\">\n  <link name=\"b&quot;\"/>\n</robot>"
        );
    }

    #[test]
    fn errors_have_positions() {
        for (src, needle) in [
            ("<robot><link></robot>", "syntax"),
            ("<robot name=\"a\"><link nam", "syntax"),
            ("", "no root"),
            ("<a/><b/>", "second root"),
            ("<a>&lol;</a>", "unknown entity"),
            ("<a x=\"1\" x=\"2\"/>", "attribute"),
            ("<a>", "never closed"),
            ("<a/> junk", "outside"),
            ("< />\n", "without a name"),
            ("<a><1b/></a>", "not a valid element name"),
            ("<a -x=\"1\"/>", "not a valid attribute name"),
        ] {
            let (doc, diags) = parse_str(src);
            assert!(doc.is_none(), "{src}");
            let d = diags.last().unwrap();
            assert!(d.message.contains(needle), "{src}: {}", d.message);
            assert!(d.span.is_some());
        }
    }

    #[test]
    fn deep_nesting_hits_the_limit() {
        let n = 100_000;
        let src = format!("{}{}", "<a>".repeat(n), "</a>".repeat(n));
        let (doc, diags) = parse_str(&src);
        assert!(doc.is_none());
        assert_eq!(diags.last().unwrap().code.as_str(), "X003");
    }
}
