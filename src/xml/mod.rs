//! A lossless, span-carrying XML tree built on quick-xml.
//!
//! Every node and attribute knows its byte range in the source file.
//! Comments, processing instructions, the declaration, the doctype and
//! all whitespace are kept, so [`write::to_string`] reproduces an
//! unchanged document byte for byte. Nodes built or changed in memory
//! lose their raw text and are written in a canonical form.
//!
//! The tree is flat: nodes, elements and attributes live in three lists of
//! small fixed-size records, and every name, value and text is a range of
//! the source text (or, when it had references to replace or was built in
//! memory, of one buffer the document owns). Parsing allocates a handful of
//! growing lists, not a few strings per element; [`Element`] and [`Attr`]
//! are borrowed views that read those records.

pub mod escape;
pub mod num;
mod parse;
pub mod write;

pub use escape::{escape_attr, escape_text};
#[cfg(feature = "fuzz-hooks")]
pub use parse::readers_agree;
pub use parse::{Fragment, ParseOptions, Window, is_name, parse, parse_fragment, parse_windowed};

use crate::source::{FileId, Span, Text};
use std::sync::Arc;

/// Index of a node in a [`Document`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);

impl From<NodeId> for crate::diag::Anchor {
    fn from(n: NodeId) -> crate::diag::Anchor {
        crate::diag::Anchor(n.0)
    }
}

/// "No node" in the links of [`Node`].
const NONE: u32 = u32::MAX;
/// The flag of a [`Str`] held in the document's own buffer.
const OWNED: u32 = 1 << 31;

/// A string of the document: `len` bytes at `off` of the source text, or of
/// the document's own buffer when `len` has the [`OWNED`] bit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Str {
    off: u32,
    len: u32,
}

/// What a node is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Element,
    Text,
    CData,
    Comment,
    Pi,
    Decl,
    DocType,
}

/// One node: 24 bytes. Children are a linked list (`first`/`last` of the
/// element, `next` of each child), so appending is O(1) without a list per
/// element.
#[derive(Clone, Copy, Debug)]
struct Node {
    /// The whole node, from `<` of the start tag to `>` of the end tag, in
    /// the document's file (or the node's entry of `files`).
    start: u32,
    end: u32,
    parent: u32,
    next: u32,
    /// The element's index in `elems`, or the text's index in `strs`.
    data: u32,
    kind: Kind,
    /// Whether the source bytes in `span` are still this node's text.
    /// Cleared by every change of the node.
    raw: bool,
}

#[derive(Clone, Copy, Debug)]
struct ElemData {
    name: Str,
    /// 0: no namespace; else 1 + the index in `nss`.
    ns: u32,
    attr_start: u32,
    attr_len: u32,
    first: u32,
    last: u32,
    /// End of the start tag (it starts where the node does).
    tag_end: u32,
    /// Start of the end tag (it ends where the node does); `NONE` when
    /// self-closing or built.
    end_tag: u32,
}

/// One attribute: 24 bytes (a 20,000-link URDF has half a million).
///
/// A parsed attribute is `name`, `=`, the quoted value, all in the
/// document's file: its name starts its span, and its value starts `gap`
/// bytes after its name. Everything else (an attribute built in memory or
/// changed, a namespace index or a gap past 16 bits) keeps its spans in
/// the document's side list ([`AttrSide`]), found through `end`.
#[derive(Clone, Copy, Debug)]
struct AttrData {
    name: Str,
    value: Str,
    /// The end of `name="value"`; the index in `Document::attr_side` when
    /// `gap` is [`SIDE`].
    end: u32,
    /// From the start of the name to the start of the value (after the
    /// opening quote), or [`SIDE`].
    gap: u16,
    /// 0: no namespace; else 1 + the index in `nss`.
    ns: u16,
}

/// `AttrData::gap` of an attribute whose spans are in the side list.
const SIDE: u16 = u16::MAX;

/// The spans of an attribute that is not a plain parsed one.
#[derive(Clone, Copy, Debug)]
struct AttrSide {
    /// `name="value"` as a whole.
    span: Span,
    /// Start of the value between the quotes; `NONE` for an attribute
    /// built in memory, whose three spans are all `span`.
    value_start: u32,
    /// 0: no namespace; else 1 + the index in `nss`.
    ns: u32,
    quote: u8,
}

/// The lengths of a document's lists, to forget what was added after
/// ([`Document::forget_subtree`]).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Marks {
    nodes: usize,
    files: usize,
    elems: usize,
    attrs: usize,
    attr_side: usize,
    strs: usize,
    owned: usize,
}

/// A parsed (or built) XML document.
#[derive(Debug, Clone)]
pub struct Document {
    pub file: FileId,
    nodes: Vec<Node>,
    /// The file of each node's span, when some node is not in `file` (a
    /// xacro expansion's nodes come from many files); empty otherwise.
    files: Vec<FileId>,
    elems: Vec<ElemData>,
    attrs: Vec<AttrData>,
    /// See [`AttrData`]: the attributes built in memory, changed, or odd.
    attr_side: Vec<AttrSide>,
    /// The value of each text, comment, PI, declaration and doctype node
    /// (but a parsed text that is its own source range).
    strs: Vec<Str>,
    /// Text that is not a range of the source: values with references
    /// replaced, and everything built in memory.
    owned: String,
    /// Namespace URIs, each once, and where each is in that list (a file
    /// may declare 100,000 of them).
    nss: Vec<Arc<str>>,
    ns_index: foldhash::HashMap<Arc<str>, u32>,
    /// Top-level nodes in order (declaration, comments, whitespace, root…).
    pub top: Vec<NodeId>,
    /// The root element.
    pub root: Option<NodeId>,
    /// The source text, for raw (byte-stable) output.
    pub source: Text,
    /// Whether the file started with a UTF-8 byte order mark.
    pub bom: bool,
}

/// What a node holds, borrowed from its document.
#[derive(Clone, Copy, Debug)]
pub enum NodeKind<'a> {
    Element(Element<'a>),
    /// Character data, unescaped. `cdata` marks `<![CDATA[…]]>` sections.
    Text {
        value: &'a str,
        cdata: bool,
    },
    Comment(&'a str),
    /// `<?target content?>` (content as written).
    Pi(&'a str),
    /// `<?xml …?>` (content as written).
    Decl(&'a str),
    /// `<!DOCTYPE …>` (content as written).
    DocType(&'a str),
}

/// An element of a [`Document`], borrowed.
#[derive(Clone, Copy)]
pub struct Element<'a> {
    doc: &'a Document,
    id: NodeId,
    d: &'a ElemData,
}

impl std::fmt::Debug for Element<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Element")
            .field("id", &self.id)
            .field("name", &self.name())
            .finish_non_exhaustive()
    }
}

impl<'a> Element<'a> {
    /// The qualified name as written (`capstan:pulley`).
    pub fn name(&self) -> &'a str {
        self.doc.str(self.d.name)
    }

    /// The name without its prefix. (A byte loop: names are short, and
    /// readers ask this of every element several times; `rsplit_once`'s
    /// memrchr was 3.5% of reading a tendon chain.)
    pub fn local_name(&self) -> &'a str {
        let n = self.name();
        match n.as_bytes().iter().rposition(|&b| b == b':') {
            Some(i) => n.get(i + 1..).unwrap_or(n),
            None => n,
        }
    }

    /// The prefix, if any.
    pub fn prefix(&self) -> Option<&'a str> {
        self.name().split_once(':').map(|(p, _)| p)
    }

    /// The namespace URI the prefix (or default namespace) is bound to.
    pub fn ns(&self) -> Option<&'a str> {
        self.doc.ns(self.d.ns)
    }

    /// The attributes in source order.
    pub fn attrs(&self) -> impl DoubleEndedIterator<Item = Attr<'a>> + ExactSizeIterator + use<'a> {
        let doc = self.doc;
        self.attr_slice().iter().map(move |d| Attr { doc, d })
    }

    fn attr_slice(&self) -> &'a [AttrData] {
        let s = self.d.attr_start as usize;
        self.doc
            .attrs
            .get(s..s + self.d.attr_len as usize)
            .unwrap_or(&[])
    }

    pub fn attr(&self, name: &str) -> Option<Attr<'a>> {
        // Lengths first: most attributes differ in length from the one
        // asked for, and the length is in the record.
        let len = u32::try_from(name.len()).ok()?;
        self.attrs()
            .find(|a| a.d.name.len & !OWNED == len && parse::same_bytes(a.name(), name))
    }

    pub fn attr_value(&self, name: &str) -> Option<&'a str> {
        self.attr(name).map(|a| a.value())
    }

    /// Whether the element is `local` in namespace `ns`.
    pub fn is(&self, ns: Option<&str>, local: &str) -> bool {
        self.local_name() == local && self.ns() == ns
    }

    /// The child nodes in order.
    pub fn children(&self) -> Children<'a> {
        Children {
            doc: self.doc,
            cur: self.d.first,
        }
    }

    pub fn has_children(&self) -> bool {
        self.d.first != NONE
    }

    pub fn first_child(&self) -> Option<NodeId> {
        (self.d.first != NONE).then_some(NodeId(self.d.first))
    }

    pub fn last_child(&self) -> Option<NodeId> {
        (self.d.last != NONE).then_some(NodeId(self.d.last))
    }

    /// `<name …>` or `<name …/>`.
    pub fn start_tag(&self) -> Span {
        let s = self.doc.span_of(self.id);
        Span {
            end: self.d.tag_end,
            ..s
        }
    }

    /// `</name>`; `None` when self-closing (or built in memory).
    pub fn end_tag(&self) -> Option<Span> {
        let s = self.doc.span_of(self.id);
        (self.d.end_tag != NONE).then_some(Span {
            start: self.d.end_tag,
            ..s
        })
    }
}

/// An attribute of an [`Element`], borrowed.
#[derive(Clone, Copy)]
pub struct Attr<'a> {
    doc: &'a Document,
    d: &'a AttrData,
}

impl std::fmt::Debug for Attr<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}={:?}", self.name(), self.value())
    }
}

impl<'a> Attr<'a> {
    /// Qualified name as written.
    pub fn name(&self) -> &'a str {
        self.doc.str(self.d.name)
    }

    /// Value with references replaced and whitespace normalised (XML 1.0 §3.3.3).
    pub fn value(&self) -> &'a str {
        self.doc.str(self.d.value)
    }

    /// The namespace URI of a prefixed attribute.
    pub fn ns(&self) -> Option<&'a str> {
        match self.side() {
            Some(x) => self.doc.ns(x.ns),
            None => self.doc.ns(u32::from(self.d.ns)),
        }
    }

    fn side(&self) -> Option<&'a AttrSide> {
        if self.d.gap != SIDE {
            return None;
        }
        self.doc.attr_side.get(self.d.end as usize)
    }

    /// `name="value"` as a whole.
    pub fn span(&self) -> Span {
        if self.d.gap == SIDE {
            return self
                .side()
                .map_or(Span::point(self.doc.file, 0), |x| x.span);
        }
        Span {
            file: self.doc.file,
            start: self.d.name.off,
            end: self.d.end,
        }
    }

    /// Start of the value between the quotes, `None` for an attribute
    /// built in memory.
    fn value_start(&self) -> Option<u32> {
        match self.side() {
            Some(x) => (x.value_start != NONE).then_some(x.value_start),
            None if self.d.gap == SIDE => None,
            None => Some(self.d.name.off.saturating_add(u32::from(self.d.gap))),
        }
    }

    pub fn name_span(&self) -> Span {
        let span = self.span();
        if self.value_start().is_none() {
            return span;
        }
        let end = span.start.saturating_add(self.d.name.len & !OWNED);
        Span { end, ..span }
    }

    /// The value between the quotes.
    pub fn value_span(&self) -> Span {
        let span = self.span();
        let Some(start) = self.value_start() else {
            return span;
        };
        Span {
            start,
            end: span.end.saturating_sub(1).max(start),
            ..span
        }
    }

    /// The quote character used.
    pub fn quote(&self) -> u8 {
        match self.side() {
            Some(x) => x.quote,
            None if self.d.gap == SIDE => b'"',
            None => self
                .value_start()
                .and_then(|v| self.doc.source.as_bytes().get((v as usize).wrapping_sub(1)))
                .copied()
                .unwrap_or(b'"'),
        }
    }
}

/// The children of an element, in order.
#[derive(Clone)]
pub struct Children<'a> {
    doc: &'a Document,
    cur: u32,
}

impl Iterator for Children<'_> {
    type Item = NodeId;
    fn next(&mut self) -> Option<NodeId> {
        let n = self.doc.nodes.get(self.cur as usize)?;
        let id = NodeId(self.cur);
        self.cur = n.next;
        Some(id)
    }
}

impl Document {
    /// An empty document for building trees in memory.
    pub fn new(file: FileId) -> Document {
        Document {
            file,
            nodes: Vec::new(),
            files: Vec::new(),
            elems: Vec::new(),
            attrs: Vec::new(),
            attr_side: Vec::new(),
            strs: Vec::new(),
            owned: String::new(),
            nss: Vec::new(),
            ns_index: Default::default(),
            top: Vec::new(),
            root: None,
            source: Text::default(),
            bom: false,
        }
    }

    fn str(&self, s: Str) -> &str {
        let (text, len) = if s.len & OWNED != 0 {
            (self.owned.as_str(), s.len & !OWNED)
        } else {
            (&*self.source, s.len)
        };
        let off = s.off as usize;
        text.get(off..off + len as usize).unwrap_or("")
    }

    /// `s` copied into the document's buffer. The buffer holds at most
    /// 4 GiB (file and expansion limits keep documents far below it);
    /// past that the string is stored empty rather than wrapping around.
    fn own(&mut self, s: &str) -> Str {
        let off = self.owned.len();
        match (u32::try_from(off), u32::try_from(s.len())) {
            (Ok(o), Ok(l)) if l < OWNED && off + s.len() <= u32::MAX as usize => {
                self.owned.push_str(s);
                Str {
                    off: o,
                    len: l | OWNED,
                }
            }
            _ => Str { off: 0, len: OWNED },
        }
    }

    /// The range `start..end` of the source text as a string.
    fn source_str(start: usize, end: usize) -> Str {
        let off = u32::try_from(start).unwrap_or(u32::MAX);
        let len = u32::try_from(end.saturating_sub(start)).unwrap_or(0) & !OWNED;
        Str { off, len }
    }

    fn ns(&self, i: u32) -> Option<&str> {
        let i = i.checked_sub(1)? as usize;
        self.nss.get(i).map(|u| &**u)
    }

    fn intern_ns(&mut self, uri: Option<&str>) -> u32 {
        let Some(uri) = uri else { return 0 };
        if let Some(&i) = self.ns_index.get(uri) {
            return i;
        }
        let Ok(i) = u32::try_from(self.nss.len() + 1) else {
            return 0;
        };
        let uri: Arc<str> = Arc::from(uri);
        self.nss.push(uri.clone());
        self.ns_index.insert(uri, i);
        i
    }

    fn slot(&self, id: NodeId) -> Option<&Node> {
        self.nodes.get(id.0 as usize)
    }

    fn span_of(&self, id: NodeId) -> Span {
        self.span(id).unwrap_or(Span::point(self.file, 0))
    }

    /// What node `id` holds.
    pub fn node(&self, id: NodeId) -> Option<NodeKind<'_>> {
        let n = self.slot(id)?;
        // A parsed text with nothing to replace is its own source range
        // (most texts: the whitespace between tags) and has no entry.
        let text = || match self.strs.get(n.data as usize) {
            Some(&s) => self.str(s),
            None => self
                .source
                .get(n.start as usize..n.end as usize)
                .unwrap_or(""),
        };
        Some(match n.kind {
            Kind::Element => NodeKind::Element(self.element(id)?),
            Kind::Text => NodeKind::Text {
                value: text(),
                cdata: false,
            },
            Kind::CData => NodeKind::Text {
                value: text(),
                cdata: true,
            },
            Kind::Comment => NodeKind::Comment(text()),
            Kind::Pi => NodeKind::Pi(text()),
            Kind::Decl => NodeKind::Decl(text()),
            Kind::DocType => NodeKind::DocType(text()),
        })
    }

    /// The whole node, from `<` of the start tag to `>` of the end tag.
    pub fn span(&self, id: NodeId) -> Option<Span> {
        let n = self.slot(id)?;
        let file = self.files.get(id.0 as usize).copied().unwrap_or(self.file);
        Some(Span {
            file,
            start: n.start,
            end: n.end,
        })
    }

    pub fn parent(&self, id: NodeId) -> Option<NodeId> {
        self.slot(id)
            .and_then(|n| (n.parent != NONE).then_some(NodeId(n.parent)))
    }

    /// The node after `id` among its parent's children.
    pub fn next_sibling(&self, id: NodeId) -> Option<NodeId> {
        self.slot(id)
            .and_then(|n| (n.next != NONE).then_some(NodeId(n.next)))
    }

    /// Whether the source bytes of `id` are still its text.
    pub fn is_raw(&self, id: NodeId) -> bool {
        self.slot(id).is_some_and(|n| n.raw)
    }

    /// Marks `id` changed: the writer writes it canonically, not as its
    /// source bytes.
    pub fn mark_changed(&mut self, id: NodeId) {
        if let Some(n) = self.nodes.get_mut(id.0 as usize) {
            n.raw = false;
        }
    }

    /// Moves every span in the document's own file to `file`: a file
    /// parsed ahead of time, under an id of its own, gets the id its
    /// source map gives it (xacro's prefetching of included files).
    pub fn move_to_file(&mut self, file: FileId) {
        let old = self.file;
        for side in self.attr_side.iter_mut().filter(|s| s.span.file == old) {
            side.span.file = file;
        }
        for f in self.files.iter_mut().filter(|f| **f == old) {
            *f = file;
        }
        self.file = file;
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub fn element(&self, id: NodeId) -> Option<Element<'_>> {
        let n = self.slot(id)?;
        if n.kind != Kind::Element {
            return None;
        }
        let d = self.elems.get(n.data as usize)?;
        Some(Element { doc: self, id, d })
    }

    /// Child elements of `id`, in order.
    pub fn child_elements(&self, id: NodeId) -> impl Iterator<Item = (NodeId, Element<'_>)> + '_ {
        self.element(id)
            .map(|e| e.children())
            .into_iter()
            .flatten()
            .filter_map(move |c| self.element(c).map(|e| (c, e)))
    }

    /// The concatenated text of the direct text children of `id`.
    pub fn text(&self, id: NodeId) -> String {
        let mut s = String::new();
        if let Some(e) = self.element(id) {
            for c in e.children() {
                if let Some(NodeKind::Text { value, .. }) = self.node(c) {
                    s.push_str(value);
                }
            }
        }
        s
    }

    /// Room for `n` more nodes without growing (the parser reserves an
    /// estimate from the text, so a large file is not copied at every
    /// doubling of the node list).
    pub fn reserve(&mut self, nodes: usize, elems: usize, attrs: usize) {
        self.nodes.reserve_exact(nodes);
        self.elems.reserve_exact(elems);
        self.attrs.reserve_exact(attrs);
    }

    /// Where each list ends now.
    pub(crate) fn marks(&self) -> Marks {
        Marks {
            nodes: self.nodes.len(),
            files: self.files.len(),
            elems: self.elems.len(),
            attrs: self.attrs.len(),
            attr_side: self.attr_side.len(),
            strs: self.strs.len(),
            owned: self.owned.len(),
        }
    }

    /// Forgets the descendants of element `id`, the last element opened
    /// before `marks` were taken (so everything past the marks is its
    /// subtree); the element stays, without children. Gives the number of
    /// nodes forgotten.
    pub(crate) fn forget_subtree(&mut self, id: NodeId, marks: Marks) -> usize {
        let Some(ei) = self.elem_index(id) else {
            return 0;
        };
        if marks.nodes <= id.0 as usize || marks.elems <= ei {
            return 0;
        }
        let gone = self.nodes.len().saturating_sub(marks.nodes);
        self.nodes.truncate(marks.nodes);
        self.files.truncate(marks.files);
        self.elems.truncate(marks.elems);
        self.attrs.truncate(marks.attrs);
        self.attr_side.truncate(marks.attr_side);
        self.strs.truncate(marks.strs);
        self.owned.truncate(marks.owned);
        if let Some(e) = self.elems.get_mut(ei) {
            e.first = NONE;
            e.last = NONE;
        }
        gone
    }

    /// Appends the children of node 0 of `frag` to element `parent`: each
    /// an element without children (a [`parse::Fragment`]'s), read from
    /// this document's file. Gives how much higher each is numbered here.
    pub(crate) fn adopt_children(&mut self, parent: NodeId, frag: &Document) -> Option<u32> {
        let shift = u32::try_from(self.nodes.len()).ok()?.checked_sub(1)?;
        if !self.files.is_empty() || frag.file != self.file {
            return None;
        }
        self.nodes.reserve(frag.nodes.len().saturating_sub(1));
        for n in frag.nodes.iter().skip(1) {
            let e = frag.elems.get(n.data as usize)?;
            let from = e.attr_start as usize;
            let attrs = frag.attrs.get(from..from + e.attr_len as usize)?;
            let attr_start = u32::try_from(self.attrs.len()).ok()?;
            self.attrs.extend_from_slice(attrs);
            let data = u32::try_from(self.elems.len()).ok()?;
            self.elems.push(ElemData {
                attr_start,
                first: NONE,
                last: NONE,
                ..*e
            });
            let id = NodeId(u32::try_from(self.nodes.len()).ok()?);
            self.nodes.push(Node {
                parent: NONE,
                next: NONE,
                data,
                ..*n
            });
            self.link(parent, id);
        }
        Some(shift)
    }

    /// Gives back room reserved beyond the nodes there are.
    pub fn shrink_to_fit(&mut self) {
        self.nodes.shrink_to_fit();
        self.elems.shrink_to_fit();
        self.attrs.shrink_to_fit();
        self.attr_side.shrink_to_fit();
        self.strs.shrink_to_fit();
        self.owned.shrink_to_fit();
    }

    fn push_node(&mut self, kind: Kind, data: u32, span: Span) -> NodeId {
        let id = NodeId(u32::try_from(self.nodes.len()).unwrap_or(NONE));
        if span.file != self.file && self.files.is_empty() {
            self.files = vec![self.file; self.nodes.len()];
        }
        if !self.files.is_empty() {
            self.files.push(span.file);
        }
        self.nodes.push(Node {
            start: span.start,
            end: span.end,
            parent: NONE,
            next: NONE,
            data,
            kind,
            raw: false,
        });
        id
    }

    fn push_str_node(&mut self, kind: Kind, value: Str, span: Span) -> NodeId {
        let data = u32::try_from(self.strs.len()).unwrap_or(NONE);
        self.strs.push(value);
        self.push_node(kind, data, span)
    }

    /// Adds an element (not yet linked to a parent) with no attributes;
    /// [`Document::push_attr`] gives it some.
    pub fn push_element(&mut self, name: &str, ns: Option<&str>, span: Span) -> NodeId {
        let name = self.own(name);
        let ns = self.intern_ns(ns);
        self.push_elem_data(name, ns, span.end, NONE, span)
    }

    fn push_elem_data(
        &mut self,
        name: Str,
        ns: u32,
        tag_end: u32,
        end_tag: u32,
        span: Span,
    ) -> NodeId {
        let data = u32::try_from(self.elems.len()).unwrap_or(NONE);
        let attr_start = u32::try_from(self.attrs.len()).unwrap_or(NONE);
        self.elems.push(ElemData {
            name,
            ns,
            attr_start,
            attr_len: 0,
            first: NONE,
            last: NONE,
            tag_end,
            end_tag,
        });
        self.push_node(Kind::Element, data, span)
    }

    /// Adds an attribute to element `id` (after its others), built in
    /// memory: its name, value and whole spans are all `span`.
    pub fn push_attr(&mut self, id: NodeId, name: &str, ns: Option<&str>, value: &str, span: Span) {
        let name = self.own(name);
        let value = self.own(value);
        let ns = self.intern_ns(ns);
        let a = self.side_attr(
            name,
            value,
            AttrSide {
                span,
                value_start: NONE,
                ns,
                quote: b'"',
            },
        );
        self.push_attr_data(id, a);
    }

    /// An attribute whose spans go to the side list.
    fn side_attr(&mut self, name: Str, value: Str, side: AttrSide) -> AttrData {
        let end = u32::try_from(self.attr_side.len()).unwrap_or(NONE);
        self.attr_side.push(side);
        AttrData {
            name,
            value,
            end,
            gap: SIDE,
            ns: 0,
        }
    }

    /// A parsed attribute of this document's text: `name` (a range of it)
    /// starts its span, which ends at `end`, and its value starts at
    /// `value_start`, after the opening quote.
    fn parsed_attr(
        &mut self,
        name: Str,
        value: Str,
        value_start: u32,
        end: u32,
        ns: u32,
    ) -> AttrData {
        let gap = value_start
            .checked_sub(name.off)
            .and_then(|g| u16::try_from(g).ok());
        match (gap, u16::try_from(ns)) {
            (Some(gap), Ok(ns)) if gap != SIDE => AttrData {
                name,
                value,
                end,
                gap,
                ns,
            },
            _ => {
                let quote = self
                    .source
                    .as_bytes()
                    .get((value_start as usize).wrapping_sub(1))
                    .copied()
                    .unwrap_or(b'"');
                let side = AttrSide {
                    span: Span {
                        file: self.file,
                        start: name.off,
                        end,
                    },
                    value_start,
                    ns,
                    quote,
                };
                self.side_attr(name, value, side)
            }
        }
    }

    fn push_attr_data(&mut self, id: NodeId, a: AttrData) {
        let Some(ei) = self
            .slot(id)
            .filter(|n| n.kind == Kind::Element)
            .map(|n| n.data as usize)
        else {
            return;
        };
        let Some(&e) = self.elems.get(ei) else { return };
        let (s, l) = (e.attr_start as usize, e.attr_len as usize);
        if s + l != self.attrs.len() {
            // Not the last element's list: move the list to the end first.
            let moved: Vec<AttrData> = self.attrs.get(s..s + l).unwrap_or(&[]).to_vec();
            self.attrs.extend(moved);
            if let Some(e) = self.elems.get_mut(ei) {
                e.attr_start = u32::try_from(self.attrs.len() - l).unwrap_or(NONE);
            }
        }
        self.attrs.push(a);
        if let Some(e) = self.elems.get_mut(ei) {
            e.attr_len += 1;
        }
        if let Some(n) = self.nodes.get_mut(id.0 as usize) {
            n.raw = false;
        }
    }

    /// Adds a text node (not yet linked to a parent).
    pub fn push_text(&mut self, value: &str, cdata: bool, span: Span) -> NodeId {
        let v = self.own(value);
        let kind = if cdata { Kind::CData } else { Kind::Text };
        self.push_str_node(kind, v, span)
    }

    /// Adds a comment (not yet linked to a parent).
    pub fn push_comment(&mut self, value: &str, span: Span) -> NodeId {
        let v = self.own(value);
        self.push_str_node(Kind::Comment, v, span)
    }

    /// Adds a processing instruction (content as written).
    pub fn push_pi(&mut self, value: &str, span: Span) -> NodeId {
        let v = self.own(value);
        self.push_str_node(Kind::Pi, v, span)
    }

    /// Adds a doctype (content as written).
    pub fn push_doctype(&mut self, value: &str, span: Span) -> NodeId {
        let v = self.own(value);
        self.push_str_node(Kind::DocType, v, span)
    }

    fn elem_index(&self, id: NodeId) -> Option<usize> {
        self.slot(id)
            .filter(|n| n.kind == Kind::Element)
            .map(|n| n.data as usize)
    }

    /// Appends `child` to the children of element `parent`, keeping the
    /// parent's raw flag (the builder and the parser link this way).
    fn link(&mut self, parent: NodeId, child: NodeId) {
        let Some(ei) = self.elem_index(parent) else {
            return;
        };
        let Some(last) = self.elems.get(ei).map(|e| e.last) else {
            return;
        };
        if last == NONE {
            if let Some(e) = self.elems.get_mut(ei) {
                e.first = child.0;
            }
        } else if let Some(n) = self.nodes.get_mut(last as usize) {
            n.next = child.0;
        }
        if let Some(e) = self.elems.get_mut(ei) {
            e.last = child.0;
        }
        if let Some(n) = self.nodes.get_mut(child.0 as usize) {
            n.parent = parent.0;
            n.next = NONE;
        }
    }

    /// Appends `child` to the children of element `parent`.
    pub fn append(&mut self, parent: NodeId, child: NodeId) {
        self.link(parent, child);
        if let Some(n) = self.nodes.get_mut(parent.0 as usize) {
            n.raw = false;
        }
    }

    /// Replaces the child list of element `id`, for inserting or removing
    /// children. The element's own start and end tags stay raw (the
    /// writer writes children from the list), so an element whose children
    /// change keeps its tags byte for byte. A self-closing source element
    /// has no end tag to keep and is marked changed. A node is in one child
    /// list at a time (the lists are linked through the nodes): `kids` are
    /// this element's children or nodes not yet linked anywhere.
    pub fn set_children(&mut self, id: NodeId, kids: &[NodeId]) {
        let Some(ei) = self.elem_index(id) else {
            return;
        };
        let self_closing = self.elems.get(ei).is_some_and(|e| e.end_tag == NONE);
        if let Some(e) = self.elems.get_mut(ei) {
            e.first = NONE;
            e.last = NONE;
        }
        for &k in kids {
            self.link(id, k);
        }
        if self_closing && let Some(n) = self.nodes.get_mut(id.0 as usize) {
            n.raw = false;
        }
    }

    /// Renames attribute `name` of element `id` to `new_name` and sets its
    /// value; the element is marked changed. Returns whether it was there.
    pub fn set_attr(&mut self, id: NodeId, name: &str, new_name: &str, value: &str) -> bool {
        let Some(e) = self.element(id) else {
            return false;
        };
        let start = e.d.attr_start as usize;
        let Some((i, old)) = e.attrs().enumerate().find(|(_, a)| a.name() == name) else {
            return false;
        };
        // Its name no longer starts its span: the spans go to the side.
        let side = AttrSide {
            span: old.span(),
            value_start: old.value_start().unwrap_or(NONE),
            ns: old.side().map_or(u32::from(old.d.ns), |x| x.ns),
            quote: old.quote(),
        };
        let reuse = old.side().map(|_| old.d.end);
        let n = self.own(new_name);
        let v = self.own(value);
        let a = match reuse {
            // Already on the side: its entry is rewritten, not left behind.
            Some(k) => {
                if let Some(x) = self.attr_side.get_mut(k as usize) {
                    *x = side;
                }
                AttrData {
                    name: n,
                    value: v,
                    end: k,
                    gap: SIDE,
                    ns: 0,
                }
            }
            None => self.side_attr(n, v, side),
        };
        if let Some(slot) = self.attrs.get_mut(start + i) {
            *slot = a;
        }
        if let Some(node) = self.nodes.get_mut(id.0 as usize) {
            node.raw = false;
        }
        true
    }

    /// Iterates over all nodes below `id` (not including it) in document order.
    pub fn descendants(&self, id: NodeId) -> Descendants<'_> {
        let mut stack = Vec::new();
        if let Some(f) = self.element(id).and_then(|e| e.first_child()) {
            stack.push(f);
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
        if let Some(s) = self.doc.next_sibling(id) {
            self.stack.push(s);
        }
        if let Some(f) = self.doc.element(id).and_then(|e| e.first_child()) {
            self.stack.push(f);
        }
        Some(id)
    }
}

/// The files of the repository's examples/ and tests/ whose extension is
/// one of `exts`, sorted: the inputs of the tests that compare two ways of
/// reading every file.
#[cfg(test)]
pub(crate) fn repository_files(exts: &[&str]) -> Vec<std::path::PathBuf> {
    fn collect(dir: &std::path::Path, exts: &[&str], out: &mut Vec<std::path::PathBuf>) {
        let Ok(rd) = std::fs::read_dir(dir) else {
            return;
        };
        let mut entries: Vec<_> = rd.filter_map(Result::ok).map(|e| e.path()).collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                collect(&p, exts, out);
            } else if p
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| exts.contains(&e))
            {
                out.push(p);
            }
        }
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["examples", "tests"] {
        collect(&root.join(dir), exts, &mut files);
    }
    files
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::SourceMap;

    fn parse_str(s: &str) -> (Option<Document>, Vec<crate::diag::Diagnostic>) {
        let mut sm = SourceMap::new();
        let text = Text::from(s);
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
        assert_eq!(p.ns(), Some("urn:capstan:tendon:1"));
        let (_, l) = doc.child_elements(root).next().unwrap();
        let a = l.attr("name").unwrap();
        assert_eq!(&src[a.value_span().range()], "a");
        assert_eq!(&src[a.span().range()], "name = \"a\"");
        assert_eq!(&src[a.name_span().range()], "name");
    }

    #[test]
    fn modified_nodes_are_rewritten() {
        let (doc, _) = parse_str("<robot name=\"r\">\n  <link name=\"a\"/>\n</robot>");
        let mut doc = doc.unwrap();
        let root = doc.root.unwrap();
        let (lid, _) = doc.child_elements(root).next().unwrap();
        assert!(doc.set_attr(lid, "name", "name", "b\""));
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

    fn parse_with(
        s: &str,
        opts: &ParseOptions,
    ) -> (Option<Document>, Vec<crate::diag::Diagnostic>) {
        let mut sm = SourceMap::new();
        let text = Text::from(s);
        let id = sm.add("t.xml", None, text.clone());
        parse(&text, id, opts)
    }

    /// Without blank texts, the indentation between tags is gone (so the
    /// document is not for writing back), leaf texts and texts that are
    /// not blank stay, and the node limit falls at the same place.
    #[test]
    fn blank_texts_can_be_left_out() {
        let src = "<r>\n  <a> 1 </a>\n  <b>  </b>\n  <!-- c -->\n  <m>x <i/> y</m>\n  <e/>\n</r>\n";
        let lean = ParseOptions {
            blank_text: false,
            ..ParseOptions::default()
        };
        let (full, _) = parse_with(src, &ParseOptions::default());
        let (doc, diags) = parse_with(src, &lean);
        assert!(diags.is_empty(), "{diags:?}");
        let (full, doc) = (full.unwrap(), doc.unwrap());
        assert_eq!(write::to_string(&full), src);
        // Written back, only the indentation is missing.
        let squeeze = |t: &str| t.split_whitespace().collect::<String>();
        assert_eq!(squeeze(&write::to_string(&doc)), squeeze(src));
        assert!(doc.len() < full.len());
        let root = doc.root.unwrap();
        let kinds: Vec<&str> = doc
            .element(root)
            .unwrap()
            .children()
            .map(|c| match doc.node(c) {
                Some(NodeKind::Element(e)) => e.name(),
                Some(NodeKind::Comment(_)) => "comment",
                Some(NodeKind::Text { value, .. }) if value.trim().is_empty() => "blank",
                _ => "other",
            })
            .collect();
        // The blank before the comment is followed by markup that is not
        // a tag: it stays.
        assert_eq!(kinds, ["a", "b", "blank", "comment", "m", "e"]);
        let text_of = |d: &Document, name: &str| {
            let (id, _) = d
                .child_elements(d.root.unwrap())
                .find(|(_, e)| e.name() == name)
                .unwrap();
            d.text(id)
        };
        for name in ["a", "b", "m"] {
            assert_eq!(text_of(&doc, name), text_of(&full, name), "{name}");
        }
        // 14 nodes with the blanks: a limit of 14 passes and 13 fails, both ways.
        for (max_nodes, ok) in [(full.len(), true), (full.len() - 1, false)] {
            for blank_text in [true, false] {
                let opts = ParseOptions {
                    max_nodes,
                    blank_text,
                    ..ParseOptions::default()
                };
                assert_eq!(
                    parse_with(src, &opts).0.is_some(),
                    ok,
                    "{max_nodes} {blank_text}"
                );
            }
        }
    }

    /// Attributes keep their spans and quotes whether they are plain
    /// parsed ones, have a gap past 16 bits or a prefix, or were changed.
    #[test]
    fn attribute_spans_survive_every_record_form() {
        let pad = " ".repeat(70_000);
        let src = format!("<r xmlns:p=\"u\"><a x='1' y{pad}=\"2\" p:z=\"&amp;3\"/></r>");
        let (doc, diags) = parse_with(&src, &ParseOptions::default());
        assert!(diags.is_empty(), "{diags:?}");
        let mut doc = doc.unwrap();
        let (aid, a) = doc.child_elements(doc.root.unwrap()).next().unwrap();
        let got: Vec<_> = a
            .attrs()
            .map(|t| {
                (
                    t.name().to_string(),
                    t.value().to_string(),
                    src[t.span().range()].len(),
                    src[t.name_span().range()].to_string(),
                    src[t.value_span().range()].to_string(),
                    t.quote(),
                    t.ns().map(str::to_string),
                )
            })
            .collect();
        assert_eq!(
            got[0],
            (
                "x".into(),
                "1".into(),
                5,
                "x".into(),
                "1".into(),
                b'\'',
                None
            )
        );
        assert_eq!(got[1].2, 70_005);
        assert_eq!(
            (got[1].3.as_str(), got[1].4.as_str(), got[1].5),
            ("y", "2", b'"')
        );
        assert_eq!(got[2].4, "&amp;3");
        assert_eq!((got[2].1.as_str(), got[2].6.as_deref()), ("&3", Some("u")));
        let before = doc.element(aid).unwrap().attr("x").unwrap().span();
        assert!(doc.set_attr(aid, "x", "w", "9"));
        let w = doc.element(aid).unwrap().attr("w").unwrap();
        assert_eq!((w.value(), w.span(), w.quote()), ("9", before, b'\''));
        assert!(doc.set_attr(aid, "w", "w", "8"));
        let w = doc.element(aid).unwrap().attr("w").unwrap();
        assert_eq!((w.value(), w.span()), ("8", before));
        // `y` (its gap) and `w` (renamed) are on the side; a second change
        // of `w` rewrites its entry.
        assert_eq!(doc.attr_side.len(), 2);
        assert!(doc.set_attr(aid, "w", "x", "9"));
        // A changed element is written canonically, in double quotes.
        assert!(write::to_string(&doc).contains("<a x=\"9\" y=\"2\" p:z=\"&amp;3\"/>"));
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
