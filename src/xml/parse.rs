//! Building the tree from quick-xml events.

use super::escape::unescape;
use super::{Document, Kind, NONE, NodeId, Str};
use crate::diag::{Diagnostic, Limit};
use crate::source::{FileId, Span, Text};
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use std::collections::HashSet;

mod fast;
#[cfg(feature = "fuzz-hooks")]
pub use fast::readers_agree;

use crate::diag::codes::{UNBOUND_PREFIX as XML_UNBOUND_PREFIX, XML_SYNTAX};

/// A diagnostic that stops the parse (boxed: it travels through `?`).
type Fatal = Box<Diagnostic>;

const XML_NS: &str = "http://www.w3.org/XML/1998/namespace";

/// Limits that keep hostile input from exhausting the machine.
#[derive(Clone, Copy, Debug)]
pub struct ParseOptions {
    /// Deepest element nesting accepted (`--max-xml-depth`).
    pub max_depth: usize,
    /// Most nodes (elements, texts, comments…) in one file (`--max-xml-nodes`).
    pub max_nodes: usize,
    /// Whether to keep the text nodes that are only whitespace (no
    /// reference) right before a child element, or right before the end
    /// tag of an element whose last child is an element: the indentation
    /// between tags. Readers that never write the document back (lint,
    /// meshes) drop them, which saves a node per tag; written back, such a
    /// document has lost its indentation. They still count
    /// against `max_nodes`, so a limit is hit at the same place either
    /// way. Without them, [`Document::text`] of mixed content (text and
    /// elements in one element) lacks those blanks; a leaf element's text
    /// is the same.
    pub blank_text: bool,
}

impl Default for ParseOptions {
    fn default() -> Self {
        ParseOptions {
            max_depth: 1000,
            max_nodes: 20_000_000,
            blank_text: true,
        }
    }
}

/// Parses `text` (the contents of `file`). A document that is not
/// well-formed XML gives `None` and a diagnostic with its position.
pub fn parse(
    text: &Text,
    file: FileId,
    opts: &ParseOptions,
) -> (Option<Document>, Vec<Diagnostic>) {
    parse_in(text, file, opts, None)
}

/// Sees each child element of the root as soon as its end tag is read, in
/// document order, while the rest of the file is still to be parsed (see
/// [`parse_windowed`]).
pub trait Window {
    /// Element `id`, a child of the root, is complete in `doc`. `true`
    /// lets the parser forget the element's descendants: the element
    /// itself stays (its name, attributes and span), without children,
    /// and the records of its subtree are reused for the next one.
    fn child(&mut self, doc: &Document, id: NodeId) -> bool;
    /// The parse starts again from the first byte (the one-pass reader
    /// gave up): every child seen so far will be seen again, and no
    /// fragment is offered.
    fn restart(&mut self);
    /// Where a fragment read on another thread starts ([`parse_fragment`]):
    /// the parser offers to adopt it when a child of the root starts there.
    fn split(&self) -> Option<usize> {
        None
    }
    /// The fragment, once read (this waits for it); `None` when it could
    /// not be read or is not one to adopt.
    fn fragment(&mut self) -> Option<Fragment> {
        None
    }
    /// Whether the fragment taken was adopted: `Some(shift)` when its
    /// children are now in the document, each numbered `shift` higher
    /// than in the fragment; `None` when the parser reads that part itself.
    fn adopted(&mut self, _shift: Option<u32>) {}
}

/// Children of the root read from the middle of a file on another thread
/// ([`parse_fragment`]), to be adopted by the parse of the whole file.
#[derive(Debug)]
pub struct Fragment {
    /// A stand-in for the root (node 0) and its children, each an element
    /// whose subtree was forgotten.
    doc: Document,
    /// Where the fragment stops: the start of the root's end tag, or of
    /// the text before it.
    stop: usize,
    /// Nodes left out or forgotten, which count against the node limit.
    dropped: usize,
}

/// Reads the children of the root from offset `from` of `text` (the start
/// of a start tag, which the caller guesses is a child of the root) up to
/// the root's end tag, with a `window` that forgets every child. `None`
/// unless the fragment is one the parse of the whole file can adopt as if
/// it had read it: every child an element without namespaces or
/// attributes to unescape, nothing else between them but blanks left out,
/// no warning, read by the one-pass reader, the blanks not kept.
pub fn parse_fragment(
    text: &Text,
    file: FileId,
    opts: &ParseOptions,
    from: usize,
    window: &mut dyn Window,
) -> Option<Fragment> {
    if opts.blank_text {
        return None;
    }
    let mut b = Builder::new(text, file, opts);
    let nss = b.doc.nss.len();
    let root = b.doc.push_element("", None, Span::point(file, from));
    b.stack.push(root);
    b.ns_marks.push(0);
    b.fragment = true;
    b.window = Some(window);
    let stop = b.run_fast_from(from).ok()?;
    let d = &b.doc;
    let plain = b.diags.is_empty()
        && d.nss.len() == nss
        && d.strs.is_empty()
        && d.owned.is_empty()
        && d.attr_side.is_empty()
        && d.attrs.iter().all(|a| a.ns == 0);
    let children_only = d.nodes.iter().skip(1).all(|n| {
        n.kind == Kind::Element
            && n.parent == root.0
            && d.elems
                .get(n.data as usize)
                .is_some_and(|e| e.first == NONE && e.ns == 0)
    });
    (plain && children_only && d.len() > 1).then_some(Fragment {
        stop,
        dropped: b.dropped,
        doc: b.doc,
    })
}

/// [`parse`], showing each child of the root to `window` once it is
/// complete. A reader that takes what it needs from each child (the URDF
/// reader in lint) then holds one link's subtree at a time instead of the
/// whole tree. The document is the same but for the subtrees forgotten,
/// and the node limit falls at the same place: forgotten nodes still
/// count against it. When the parse fails, what the window saw is of a
/// document that does not exist.
pub fn parse_windowed(
    text: &Text,
    file: FileId,
    opts: &ParseOptions,
    window: &mut dyn Window,
) -> (Option<Document>, Vec<Diagnostic>) {
    parse_in(text, file, opts, Some(window))
}

fn parse_in<'a>(
    text: &'a Text,
    file: FileId,
    opts: &'a ParseOptions,
    mut window: Option<&'a mut dyn Window>,
) -> (Option<Document>, Vec<Diagnostic>) {
    // The one-pass reader reads plain documents; everything else, and
    // every error, is read (again) by the quick-xml reader.
    let mut b = Builder::new(text, file, opts);
    // A windowed parse holds one subtree at a time: the estimate of the
    // whole tree would be room never used.
    if window.is_none() {
        b.reserve_for_text();
    }
    b.window = window.take();
    if b.run_fast().is_ok() {
        let diags = std::mem::take(&mut b.diags);
        return (Some(b.doc), diags);
    }
    window = b.window.take();
    if let Some(w) = window.as_deref_mut() {
        w.restart();
    }
    let mut b = Builder::new(text, file, opts);
    if window.is_none() {
        b.reserve_for_text();
    }
    b.window = window;
    match b.run() {
        Ok(()) => {
            let diags = std::mem::take(&mut b.diags);
            (Some(b.doc), diags)
        }
        Err(d) => {
            let mut diags = std::mem::take(&mut b.diags);
            diags.push(*d);
            (None, diags)
        }
    }
}

struct Builder<'a> {
    text: &'a str,
    file: FileId,
    opts: &'a ParseOptions,
    doc: Document,
    /// Open elements.
    stack: Vec<NodeId>,
    /// In-scope namespace bindings (prefix, uri as an index of the
    /// document's namespaces, 0 when the binding is empty); "" is the
    /// default namespace.
    ns: Vec<(&'a str, u32)>,
    /// How many bindings each open element pushed.
    ns_marks: Vec<usize>,
    /// A run of text and references not yet turned into a node.
    pending_text: Option<(usize, usize)>,
    /// Whether that text is known to hold no reference (set by the fast
    /// reader, which has looked).
    pending_plain: bool,
    /// Blank texts left out (`ParseOptions::blank_text` off), counted
    /// against the node limit.
    dropped: usize,
    /// The attributes of the tag being read, before its element exists.
    scratch: Vec<TagAttr>,
    /// The attribute names of the tag being read, and past a few of them
    /// the same as a set, for the duplicate check.
    names: Vec<&'a str>,
    seen: HashSet<&'a str>,
    diags: Vec<Diagnostic>,
    /// Sees each child of the root once it is complete ([`Window`]).
    window: Option<&'a mut dyn Window>,
    /// The lengths of the document's lists once the open child of the
    /// root had its own records: what its subtree is forgotten back to.
    child_marks: super::Marks,
    /// Reading a [`Fragment`]: stop at the end tag of the stand-in root.
    fragment: bool,
}

impl<'a> Builder<'a> {
    fn new(text: &'a Text, file: FileId, opts: &'a ParseOptions) -> Builder<'a> {
        let mut doc = Document::new(file);
        doc.source = text.clone();
        let xml_ns = doc.intern_ns(Some(XML_NS));
        Builder {
            text,
            file,
            opts,
            doc,
            stack: Vec::new(),
            ns: vec![("xml", xml_ns)],
            ns_marks: Vec::new(),
            pending_text: None,
            pending_plain: false,
            dropped: 0,
            scratch: Vec::new(),
            names: Vec::new(),
            seen: HashSet::new(),
            diags: Vec::new(),
            window: None,
            child_marks: super::Marks::default(),
            fragment: false,
        }
    }

    /// Room for the whole tree of the text, estimated from it, so that a
    /// large file is not copied at every doubling of the lists.
    fn reserve_for_text(&mut self) {
        // Every node but the text between tags starts with `<`, and there
        // is at most one text node after each tag: twice the count of `<`
        // bounds the node list (clamped by the node limit), given back at
        // the end of the parse.
        // Attributes are about one per `=`; both estimates are given back
        // at the end of the parse.
        let text = self.text.as_bytes();
        let tags = memchr::memchr_iter(b'<', text).count();
        let eqs = memchr::memchr_iter(b'=', text).count();
        let nodes = (2 * tags + 1).min(self.opts.max_nodes.saturating_add(1));
        self.doc.reserve(nodes, tags.min(nodes), eqs);
    }

    fn span(&self, start: usize, end: usize) -> Span {
        Span::new(self.file, start, end)
    }

    fn syntax(&self, at: usize, len: usize, msg: impl Into<String>) -> Diagnostic {
        Diagnostic::new(XML_SYNTAX, msg).at(self.span(at, at + len))
    }

    fn run(&mut self) -> Result<(), Fatal> {
        let mut reader = Reader::from_str(self.text);
        let cfg = reader.config_mut();
        cfg.trim_text(false);
        cfg.check_end_names = true;
        cfg.expand_empty_elements = false;
        cfg.check_comments = true;
        loop {
            let start = pos(&reader);
            let ev = match reader.read_event() {
                Ok(ev) => ev,
                Err(e) => {
                    let at = usize::try_from(reader.error_position()).unwrap_or(start);
                    return Err(self
                        .syntax(at.min(self.text.len()), 1, format!("XML syntax error: {e}"))
                        .into());
                }
            };
            let end = pos(&reader);
            match ev {
                Event::Text(_) | Event::GeneralRef(_) => {
                    let s = self.pending_text.map_or(start, |(s, _)| s);
                    self.pending_text = Some((s, end));
                    continue;
                }
                Event::Eof => {
                    self.flush_text(Next::Other)?;
                    self.doc.shrink_to_fit();
                    return self.finish();
                }
                Event::Start(_) | Event::Empty(_) => self.flush_text(Next::Start)?,
                Event::End(_) => self.flush_text(Next::End)?,
                _ => self.flush_text(Next::Other)?,
            }
            self.check_count(start)?;
            match ev {
                Event::Start(e) => self.open(&e, start, end, false)?,
                Event::Empty(e) => self.open(&e, start, end, true)?,
                Event::End(_) => self.close(start, end),
                Event::CData(c) => {
                    let v = self.borrowed(&c);
                    self.leaf(Kind::CData, v, start, end)?;
                }
                Event::Comment(c) => {
                    let v = self.borrowed(&c);
                    self.leaf(Kind::Comment, v, start, end)?;
                }
                Event::PI(p) => {
                    let v = self.borrowed(&p);
                    self.leaf(Kind::Pi, v, start, end)?;
                }
                Event::Decl(d) => {
                    let v = self.borrowed(&d);
                    self.leaf(Kind::Decl, v, start, end)?;
                }
                Event::DocType(d) => {
                    let v = self.borrowed(&d);
                    self.leaf(Kind::DocType, v, start, end)?;
                }
                Event::Text(_) | Event::GeneralRef(_) | Event::Eof => {}
            }
        }
    }

    /// Room for one more node under `--max-xml-nodes` (inlined: it runs
    /// for every node; the refusal is out of line).
    #[inline]
    fn check_count(&self, at: usize) -> Result<(), Fatal> {
        if self.doc.len() + self.dropped >= self.opts.max_nodes {
            return Err(self.too_many_nodes(at));
        }
        Ok(())
    }

    #[cold]
    fn too_many_nodes(&self, at: usize) -> Fatal {
        Limit::MaxXmlNodes
            .exceeded(format!("more than {} XML nodes", self.opts.max_nodes))
            .at(self.span(at, at + 1))
            .into()
    }

    fn finish(&mut self) -> Result<(), Fatal> {
        if let Some(&open) = self.stack.last() {
            let (name, tag) = self
                .doc
                .element(open)
                .map(|e| (e.name().to_string(), e.start_tag()))
                .unwrap_or_default();
            return Err(
                Diagnostic::new(XML_SYNTAX, format!("element `<{name}>` is never closed"))
                    .at(tag)
                    .with_label("opened here")
                    .help("the file may be truncated")
                    .into(),
            );
        }
        if self.doc.root.is_none() {
            let at = self.text.len();
            return Err(self
                .syntax(
                    at,
                    0,
                    "no root element: the file is empty or holds no XML element",
                )
                .help("a URDF file starts with <robot name=\"…\">")
                .into());
        }
        Ok(())
    }

    /// Turns the pending text into a node, or leaves it out (see
    /// [`ParseOptions::blank_text`]); `next` is what follows it. Inlined,
    /// with the node made out of line: most texts of a file read without
    /// blanks are left out.
    #[inline]
    fn flush_text(&mut self, next: Next) -> Result<(), Fatal> {
        let Some((s, e)) = self.pending_text else {
            return Ok(());
        };
        let raw = self.text.get(s..e).unwrap_or("");
        if !self.opts.blank_text && self.droppable(raw, next) {
            self.pending_text = None;
            self.pending_plain = false;
            self.check_count(s)?;
            self.dropped += 1;
            return Ok(());
        }
        self.text_node()
    }

    /// The pending text as a node.
    #[inline(never)]
    fn text_node(&mut self) -> Result<(), Fatal> {
        let Some((s, e)) = self.pending_text.take() else {
            return Ok(());
        };
        let raw = self.text.get(s..e).unwrap_or("");
        let value = if std::mem::take(&mut self.pending_plain) {
            std::borrow::Cow::Borrowed(raw)
        } else {
            unescape(raw, false)
                .map_err(|r| Box::new(self.syntax(s + r.offset, r.len, r.message)))?
        };
        if self.stack.is_empty() && !value.trim().is_empty() {
            let lead = raw.len() - raw.trim_start().len();
            return Err(self
                .syntax(s + lead, 1, "text outside the root element")
                .into());
        }
        self.check_count(s)?;
        let span = self.span(s, e);
        let id = match value {
            // The text is its span: no string entry.
            std::borrow::Cow::Borrowed(_) => self.doc.push_node(Kind::Text, NONE, span),
            std::borrow::Cow::Owned(o) => {
                let v = self.doc.own(&o);
                self.doc.push_str_node(Kind::Text, v, span)
            }
        };
        self.attach(id, s)
    }

    /// Whether `raw`, followed by `next`, is indentation between tags (see
    /// [`ParseOptions::blank_text`]).
    #[inline]
    fn droppable(&self, raw: &str, next: Next) -> bool {
        let Some(&parent) = self.stack.last() else {
            return false;
        };
        let after_element = || {
            self.doc
                .element(parent)
                .and_then(|e| e.last_child())
                .is_some_and(|c| self.doc.element(c).is_some())
        };
        let ok = match next {
            Next::Start => true,
            Next::End => after_element(),
            Next::Other => false,
        };
        ok && raw
            .bytes()
            .all(|b| matches!(b, b' ' | b'\t' | b'\r' | b'\n'))
    }

    /// A string of the source text that quick-xml handed back: its range
    /// when it is a slice of the text (always, for a `&str` reader), else
    /// a copy.
    fn borrowed(&mut self, part: &[u8]) -> Str {
        match self.offset_of(part) {
            Some(at) => Document::source_str(at, at + part.len()),
            None => {
                let s = String::from_utf8_lossy(part);
                self.doc.own(&s)
            }
        }
    }

    fn leaf(&mut self, kind: Kind, value: Str, start: usize, end: usize) -> Result<(), Fatal> {
        let id = self.doc.push_str_node(kind, value, self.span(start, end));
        self.attach(id, start)
    }

    fn attach(&mut self, id: NodeId, at: usize) -> Result<(), Fatal> {
        if let Some(n) = self.doc.nodes.get_mut(id.0 as usize) {
            n.raw = true;
        }
        match self.stack.last().copied() {
            // Linking must not clear the parent's raw flag.
            Some(parent) => self.doc.link(parent, id),
            None => {
                let is_elem = self.doc.element(id).is_some();
                if is_elem {
                    if self.doc.root.is_some() {
                        return Err(self
                            .syntax(at, 1, "a second root element: an XML file has exactly one")
                            .help("wrap the elements in one <robot> element")
                            .into());
                    }
                    self.doc.root = Some(id);
                }
                self.doc.top.push(id);
            }
        }
        Ok(())
    }

    fn open(
        &mut self,
        e: &BytesStart<'_>,
        start: usize,
        end: usize,
        empty: bool,
    ) -> Result<(), Fatal> {
        if self.stack.len() >= self.opts.max_depth {
            return Err(Limit::MaxXmlDepth
                .exceeded(format!(
                    "elements nested more than {} deep",
                    self.opts.max_depth
                ))
                .at(self.span(start, end))
                .into());
        }
        // The tag is a slice of the `&str` source, so its bytes are UTF-8.
        let raw_name = e.name().into_inner();
        let n0 = self.offset_of(raw_name).unwrap_or(start + 1);
        let text: &'a str = self.text;
        let name: &'a str = text.get(n0..n0 + raw_name.len()).unwrap_or("\u{FFFD}");
        if !is_name(name) {
            return Err(self
                .syntax(
                    start,
                    (end - start).min(name.len() + 1).max(1),
                    bad_name("element", name),
                )
                .into());
        }
        self.attributes(e, start, end)?;
        self.open_with(n0, name, start, end, empty)
    }

    /// Makes the element of a start tag whose name is `name` (at `n0` of
    /// the source) and whose attributes are in `scratch`, checked.
    fn open_with(
        &mut self,
        n0: usize,
        name: &'a str,
        start: usize,
        end: usize,
        empty: bool,
    ) -> Result<(), Fatal> {
        let text: &'a str = self.text;
        let attrs = std::mem::take(&mut self.scratch);
        let pushed = self.push_ns(&attrs);
        let el_ns = self.resolve_prefix(prefix(name).unwrap_or(""), true, start, name);
        let id = self.doc.push_elem_data(
            Document::source_str(n0, n0 + name.len()),
            el_ns,
            u32::try_from(end).unwrap_or(NONE),
            NONE,
            self.span(start, end),
        );
        // The new element's list starts at the end of the attribute list
        // (`push_elem_data`): its attributes go straight there.
        let first = self.doc.attrs.len();
        for a in attrs.iter().copied() {
            // Attribute names of a parsed tag are ranges of the source.
            let an: &'a str = text.get(source_range(a.name)).unwrap_or("");
            let ns = match prefix(an) {
                Some(p) if p != "xmlns" => self.resolve_prefix(p, false, a.name.off as usize, an),
                _ => 0,
            };
            let d = self
                .doc
                .parsed_attr(a.name, a.value, a.value_start, a.end, ns);
            self.doc.attrs.push(d);
        }
        if let Some(e) = self.doc.elems.last_mut() {
            e.attr_len = u32::try_from(self.doc.attrs.len() - first).unwrap_or(0);
        }
        self.scratch = attrs;
        self.attach(id, start)?;
        if let Some(n) = self.doc.nodes.get_mut(id.0 as usize) {
            n.raw = true;
        }
        let root_child = self.stack.len() == 1;
        if empty {
            self.pop_ns(pushed);
            if root_child {
                self.show_child(id);
            }
        } else {
            if root_child && self.window.is_some() {
                self.child_marks = self.doc.marks();
            }
            self.stack.push(id);
            self.ns_marks.push(pushed);
        }
        Ok(())
    }

    /// Adopts the window's fragment, which starts at the child of the
    /// root starting here; where to go on reading, or `None` to read on
    /// from here. The fragment is what this parse would have built: it is
    /// taken only when no default namespace is in scope (the fragment was
    /// read without one). Its nodes count against the node limit from
    /// here on, and the root's end tag, where it stops, is checked against
    /// the limit with all of them: a limit reached inside the fragment
    /// fails the parse there, as it fails the quick-xml reader's.
    fn adopt(&mut self) -> Option<usize> {
        let w = self.window.as_deref_mut()?;
        let frag = w.fragment();
        let root = self.stack.first().copied();
        let ok = self.stack.len() == 1 && !self.ns.iter().any(|(p, _)| p.is_empty());
        let shift = match (frag, root) {
            (Some(f), Some(root)) if ok => self
                .doc
                .adopt_children(root, &f.doc)
                .map(|shift| (shift, f)),
            _ => None,
        };
        let w = self.window.as_deref_mut()?;
        w.adopted(shift.as_ref().map(|(s, _)| *s));
        let (_, f) = shift?;
        self.dropped += f.dropped;
        Some(f.stop)
    }

    /// Shows the window the complete child `id` of the root, and forgets
    /// its subtree when the window is done with it.
    fn show_child(&mut self, id: NodeId) {
        let Some(w) = self.window.as_deref_mut() else {
            return;
        };
        if w.child(&self.doc, id) {
            self.dropped += self.doc.forget_subtree(id, self.child_marks);
        }
    }

    fn close(&mut self, start: usize, end: usize) {
        let Some(id) = self.stack.pop() else {
            return;
        };
        let pushed = self.ns_marks.pop().unwrap_or(0);
        self.pop_ns(pushed);
        let Some(n) = self.doc.nodes.get_mut(id.0 as usize) else {
            return;
        };
        n.end = u32::try_from(end).unwrap_or(NONE);
        let ei = n.data as usize;
        if let Some(e) = self.doc.elems.get_mut(ei) {
            e.end_tag = u32::try_from(start).unwrap_or(NONE);
        }
        if self.stack.len() == 1 {
            self.show_child(id);
        }
    }

    fn attributes(&mut self, e: &BytesStart<'_>, start: usize, end: usize) -> Result<(), Fatal> {
        let mut out = std::mem::take(&mut self.scratch);
        out.clear();
        let result = self.read_attributes(e, start, end, &mut out);
        self.scratch = out;
        result
    }

    /// Reads the attributes of one tag into `out`.
    fn read_attributes(
        &mut self,
        e: &BytesStart<'_>,
        start: usize,
        end: usize,
        out: &mut Vec<TagAttr>,
    ) -> Result<(), Fatal> {
        let text: &'a str = self.text;
        self.start_tag();
        for a in e.attributes().with_checks(false) {
            let a = match a {
                Ok(a) => a,
                Err(err) => {
                    let at = attr_error_pos(&err).map_or(start, |p| start + p);
                    return Err(self
                        .syntax(at.min(end), 1, format!("bad attribute: {err}"))
                        .into());
                }
            };
            let key = a.key.as_ref();
            let k0 = self.offset_of(key).unwrap_or(start);
            let name: &'a str = text.get(k0..k0 + key.len()).unwrap_or("\u{FFFD}");
            if !is_name(name) {
                return Err(self
                    .syntax(k0, key.len().max(1), bad_name("attribute", name))
                    .into());
            }
            let raw_val: &[u8] = a.value.as_ref();
            let v0 = self.offset_of(raw_val).unwrap_or(k0);
            let raw = text.get(v0..v0 + raw_val.len()).unwrap_or("");
            self.push_attr(k0, name, v0, raw, false, out)?;
        }
        Ok(())
    }

    /// Forgets the attribute names of the tag before. A set grown by one
    /// huge tag is dropped, not cleared, so that every later tag does not
    /// pay for its size.
    fn start_tag(&mut self) {
        self.names.clear();
        if !self.seen.is_empty() {
            self.seen = HashSet::new();
        }
    }

    /// Adds the attribute `name` (at `k0`) with the raw value `raw` (at
    /// `v0`, between its quotes) to `out`: refused when the tag already
    /// has it or the value holds a bad reference. `plain`: the value is
    /// known to need no unescaping.
    fn push_attr(
        &mut self,
        k0: usize,
        name: &'a str,
        v0: usize,
        raw: &str,
        plain: bool,
        out: &mut Vec<TagAttr>,
    ) -> Result<(), Fatal> {
        // Duplicates: a tag with a few attributes compares with the earlier
        // ones; past `SMALL` they go into a set (quick-xml's own check
        // compares each attribute with every earlier one: 100,000
        // attributes on one element took 27 s).
        const SMALL: usize = 8;
        let twice = if self.names.len() < SMALL {
            self.names.iter().any(|n| same_bytes(n, name))
        } else {
            if self.seen.is_empty() {
                self.seen.extend(self.names.iter().copied());
            }
            !self.seen.insert(name)
        };
        self.names.push(name);
        if twice {
            let msg = format!(
                "bad attribute: `{name}` is given twice in this element (XML allows each attribute once)"
            );
            return Err(self.syntax(k0, name.len().max(1), msg).into());
        }
        let value = if plain {
            std::borrow::Cow::Borrowed(raw)
        } else {
            unescape(raw, true)
                .map_err(|r| Box::new(self.syntax(v0 + r.offset, r.len, r.message)))?
        };
        let value = match value {
            std::borrow::Cow::Borrowed(_) => Document::source_str(v0, v0 + raw.len()),
            std::borrow::Cow::Owned(o) => self.doc.own(&o),
        };
        out.push(TagAttr {
            name: Document::source_str(k0, k0 + name.len()),
            value,
            value_start: u32::try_from(v0).unwrap_or(NONE),
            end: u32::try_from(v0 + raw.len() + 1).unwrap_or(NONE),
        });
        Ok(())
    }

    /// Byte offset of a slice borrowed from the source text.
    fn offset_of(&self, part: &[u8]) -> Option<usize> {
        let base = self.text.as_ptr() as usize;
        let p = part.as_ptr() as usize;
        (p >= base && p + part.len() <= base + self.text.len()).then(|| p - base)
    }

    fn push_ns(&mut self, attrs: &[TagAttr]) -> usize {
        let text: &'a str = self.text;
        let mut n = 0;
        for a in attrs {
            // Attribute names of a parsed tag are ranges of the source.
            let name: &'a str = text.get(source_range(a.name)).unwrap_or("");
            let prefix = if name == "xmlns" {
                ""
            } else if let Some(p) = name.strip_prefix("xmlns:") {
                p
            } else {
                continue;
            };
            let uri = self.doc.str(a.value).to_string();
            let i = if uri.is_empty() {
                0
            } else {
                self.doc.intern_ns(Some(&uri))
            };
            self.ns.push((prefix, i));
            n += 1;
        }
        n
    }

    fn pop_ns(&mut self, n: usize) {
        let keep = self.ns.len().saturating_sub(n);
        self.ns.truncate(keep);
    }

    /// The namespace (index) `prefix` is bound to; 0 for none.
    fn resolve_prefix(&mut self, prefix: &str, element: bool, at: usize, name: &str) -> u32 {
        if prefix.is_empty() && !element {
            return 0;
        }
        let found = self
            .ns
            .iter()
            .rev()
            .find(|(p, _)| *p == prefix)
            .map(|&(_, u)| u);
        match found {
            Some(u) => u,
            None => {
                if !prefix.is_empty() {
                    self.diags.push(
                        Diagnostic::new(
                            XML_UNBOUND_PREFIX,
                            format!("prefix `{prefix}` of `{name}` is not bound to a namespace"),
                        )
                        .at(Span::new(
                            self.file,
                            at,
                            at + name.len() + usize::from(element),
                        ))
                        .help(format!("declare it on the root, e.g. xmlns:{prefix}=\"…\"")),
                    );
                }
                0
            }
        }
    }
}

/// An attribute of the tag being read, before its element exists: its
/// name and value, where its value starts and where it ends.
#[derive(Clone, Copy, Debug)]
struct TagAttr {
    name: Str,
    value: Str,
    value_start: u32,
    end: u32,
}

/// What follows a run of text.
#[derive(Clone, Copy)]
enum Next {
    /// A start tag (or an empty element's tag).
    Start,
    /// An end tag.
    End,
    /// Anything else: a comment, a PI, CDATA, the end of the file.
    Other,
}

/// The part of a name before its first `:` (a loop: names are short, and
/// a call to `memchr` costs more than it finds).
fn prefix(name: &str) -> Option<&str> {
    let i = name.bytes().position(|b| b == b':')?;
    name.get(..i)
}

/// Whether two short strings are equal, compared inline.
pub(super) fn same_bytes(a: &str, b: &str) -> bool {
    a.len() == b.len() && a.bytes().zip(b.bytes()).all(|(x, y)| x == y)
}

/// The byte range of a string of the source text.
fn source_range(s: Str) -> std::ops::Range<usize> {
    s.off as usize..s.off as usize + s.len as usize
}

fn pos(r: &Reader<&[u8]>) -> usize {
    usize::try_from(r.buffer_position()).unwrap_or(usize::MAX)
}

fn attr_error_pos(e: &quick_xml::events::attributes::AttrError) -> Option<usize> {
    use quick_xml::events::attributes::AttrError as E;
    match e {
        E::ExpectedEq(p)
        | E::ExpectedValue(p)
        | E::UnquotedValue(p)
        | E::ExpectedQuote(p, _)
        | E::Duplicated(p, _) => Some(*p),
    }
}

/// Whether `s` is an XML 1.0 `Name`: a letter, `_`, `:` or a non-ASCII
/// character, then those, digits, `-` and `.` (non-ASCII characters are
/// accepted without checking the Unicode classes). quick-xml takes `< />`
/// or `<1/>` as elements; they are not well-formed, and the canonical
/// writer could not write them back.
pub fn is_name(s: &str) -> bool {
    let mut chars = s.chars();
    let Some(first) = chars.next() else {
        return false;
    };
    let start = |c: char| c.is_ascii_alphabetic() || c == '_' || c == ':' || !c.is_ascii();
    start(first) && chars.all(|c| start(c) || c.is_ascii_digit() || c == '-' || c == '.')
}

fn bad_name(what: &str, name: &str) -> String {
    if name.is_empty() {
        format!("XML syntax error: {what} without a name")
    } else {
        format!("XML syntax error: `{name}` is not a valid {what} name")
    }
}
