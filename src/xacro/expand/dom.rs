//! A small mutable DOM that mirrors the parts of `xml.dom.minidom` the
//! reference xacro relies on: ordered children with parent links,
//! ordered attributes, in-place replacement, deep cloning.
//!
//! Every node keeps the span of the source node it came from and the id
//! of the macro call chain that produced it ([`ChainId`]).

use crate::source::{Span, Text};
use crate::xml::{Document, NodeId, NodeKind};
use foldhash::HashMap;

/// A piece of text the [`Dom`] holds, in twelve bytes: a range of one of
/// its buffers ([`Dom::s`] gives the text). A text or attribute value
/// imported as written is a range of its file's text, which is not
/// copied; any other text (a name, an evaluated value) is appended to
/// the Dom's own text. Copying a node (every macro call copies the
/// macro's body) copies these three numbers: no count to change, no
/// string to allocate.
///
/// Handles are not compared: two handles of equal text may differ (the
/// same value imported from two places), so text is compared by
/// [`Dom::s`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Str {
    buf: u32,
    start: u32,
    len: u32,
}

/// One of the [`Dom`]'s buffers of text.
#[derive(Debug)]
enum Buf {
    /// An imported file's text, shared with its parse.
    Source(Text),
    /// Text made during the expansion, appended to (the last of these);
    /// a handle is a range, so the buffer may grow and move.
    Made(String),
}

/// Nodes and attributes the first import reserves room for. Room is
/// address space until it is written (the allocator maps a block this
/// size on its own, and the kernel gives pages as they are touched), so
/// a small document pays for the pages it uses; a large one is not
/// grown by doubling, where each step copied the whole list into new
/// pages (expanding PR2: 12 211 nodes of 88 bytes, 4 015 attributes;
/// the copies were a fifth of the expansion's page faults). A node is 60
/// bytes since texts became [`Str`] handles (a page a node list touches
/// costs the kernel about 2.6 µs on the benchmark machine: BENCHMARKS.md,
/// sixth stop of 2026-12-18).
const NODES_UP_FRONT: usize = 1 << 15;
const ATTRS_UP_FRONT: usize = 1 << 13;

/// Slots of [`Dom::intern`]'s cache of recent names (a power of two).
const RECENT: usize = 256;

/// Index of a node in a [`Dom`].
pub type Id = usize;

/// Index into the expander's table of macro call chains (0 = top level).
pub type ChainId = u32;

/// One attribute, in document order.
#[derive(Debug, Clone, Copy)]
pub struct DAttr {
    pub name: Str,
    pub value: Str,
    pub span: Span,
}

/// An element's attributes: a run of [`Dom`]'s attribute list.
///
/// A deep copy (every macro call copies the macro's body) shares the run
/// with the original (both are marked shared); the first change to a
/// shared run copies it to the end of the list (copy on write), so the
/// attributes that no `${}` touches are never copied.
///
/// Eight bytes: every node holds one, and the node list's pages are most
/// of an expansion's memory. The top bit of `len` is the mark.
#[derive(Debug, Clone, Copy, Default)]
pub struct Attrs {
    start: u32,
    len: u32,
}

/// The bit of [`Attrs::len`] that marks a shared run.
const SHARED: u32 = 1 << 31;

impl Attrs {
    /// The run `start..start + len`, unshared; a run past `u32::MAX`, or
    /// longer than `SHARED - 1` (far beyond
    /// [`super::ExpandOptions::max_nodes`]), is left empty.
    fn run(start: usize, len: usize) -> Attrs {
        match (u32::try_from(start), u32::try_from(len)) {
            (Ok(start), Ok(len)) if len < SHARED && start.checked_add(len).is_some() => {
                Attrs { start, len }
            }
            _ => Attrs::default(),
        }
    }

    /// The run's positions in the attribute list.
    fn range(&self) -> std::ops::Range<usize> {
        let start = self.start as usize;
        start..start + self.len()
    }

    /// Whether the run is shared with a copy (or the original).
    fn shared(&self) -> bool {
        self.len & SHARED != 0
    }

    /// The run, marked shared.
    fn marked_shared(self) -> Attrs {
        Attrs {
            len: self.len | SHARED,
            ..self
        }
    }

    /// Number of attributes.
    pub fn len(&self) -> usize {
        (self.len & !SHARED) as usize
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// What a node is.
#[derive(Debug, Clone, Copy)]
pub enum DKind {
    Element {
        name: Str,
        attrs: Attrs,
    },
    Text(Str),
    /// A CDATA section: minidom keeps it apart and never evaluates it.
    CData(Str),
    Comment(Str),
    Pi(Str),
    /// `<!DOCTYPE …>` (content as written); only at the top level.
    DocType(Str),
}

/// One node. Siblings are linked both ways (as in minidom), so removing,
/// inserting and stepping to a sibling take constant time however many
/// children the parent has.
#[derive(Debug, Clone)]
pub struct DNode {
    pub kind: DKind,
    parent: Link,
    first: Link,
    last: Link,
    prev: Link,
    next: Link,
    pub span: Span,
    pub chain: ChainId,
}

/// A link to a node (`None` or an [`Id`]) in four bytes: the node list is
/// copied as it grows, and every macro call adds a body's worth of nodes.
/// Ids past `u32::MAX - 1` (far beyond [`super::ExpandOptions::max_nodes`])
/// are not linked.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
struct Link(u32);

impl Link {
    const NONE: Link = Link(0);

    fn of(id: Option<Id>) -> Link {
        id.and_then(|i| u32::try_from(i).ok())
            .and_then(|i| i.checked_add(1))
            .map_or(Link::NONE, Link)
    }

    fn get(self) -> Option<Id> {
        self.0.checked_sub(1).map(|i| i as usize)
    }

    fn take(&mut self) -> Option<Id> {
        std::mem::take(self).get()
    }

    fn replace(&mut self, id: Id) -> Option<Id> {
        std::mem::replace(self, Link::of(Some(id))).get()
    }
}

/// The children of a node, in order.
pub struct Children<'d> {
    dom: &'d Dom,
    cur: Option<Id>,
}

impl Iterator for Children<'_> {
    type Item = Id;
    fn next(&mut self) -> Option<Id> {
        let c = self.cur?;
        self.cur = self.dom.nodes.get(c).and_then(|n| n.next.get());
        Some(c)
    }
}

/// The arena.
#[derive(Debug, Default)]
pub struct Dom {
    nodes: Vec<DNode>,
    /// Every element's attributes, each element's a run ([`Attrs`]).
    attrs: Vec<DAttr>,
    /// The texts [`Str`]s are ranges of: imported files' and made ones.
    bufs: Vec<Buf>,
    /// Which of `bufs` made text is appended to.
    made: Option<usize>,
    /// Element and attribute names, one handle for each name.
    names: HashMap<Box<str>, Str>,
    /// Recently interned names, by a hash of their length and end bytes
    /// (most names of a description are a few dozen words met again and
    /// again): a hit costs a compare, not a hash lookup.
    recent: Vec<Option<Str>>,
    /// Leave out the indentation between plain elements when importing
    /// (see [`indentation`]): for a text output only. A document keeps
    /// it (`convert --to urdf` writes the document's text as it is).
    drop_indentation: bool,
}

/// Bytes of made text reserved up front (address space until written,
/// as for [`NODES_UP_FRONT`]).
const MADE_UP_FRONT: usize = 1 << 18;

impl Dom {
    /// An empty Dom; `text_only` when only the text output is wanted
    /// (the indentation between plain elements is then not imported).
    pub fn for_text_only(text_only: bool) -> Dom {
        Dom {
            drop_indentation: text_only,
            ..Dom::default()
        }
    }

    /// Number of nodes ever allocated.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether no node was allocated.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// A node (panics never: out-of-range ids give `None`).
    pub fn get(&self, id: Id) -> Option<&DNode> {
        self.nodes.get(id)
    }

    /// Allocate a detached node.
    pub fn alloc(&mut self, kind: DKind, span: Span, chain: ChainId) -> Id {
        self.nodes.push(DNode {
            kind,
            parent: Link::NONE,
            first: Link::NONE,
            last: Link::NONE,
            prev: Link::NONE,
            next: Link::NONE,
            span,
            chain,
        });
        self.nodes.len() - 1
    }

    /// The text of `x` (empty for a handle of no buffer here).
    pub fn s(&self, x: Str) -> &str {
        let text = match self.bufs.get(x.buf as usize) {
            Some(Buf::Source(t)) => t.as_str(),
            Some(Buf::Made(m)) => m.as_str(),
            None => "",
        };
        let start = x.start as usize;
        text.get(start..start + x.len as usize).unwrap_or("")
    }

    /// `text`, appended to the made text. A text of 4 GiB or more is
    /// left empty (no text of a file within the limits is this long).
    pub fn make(&mut self, text: &str) -> Str {
        let Ok(len) = u32::try_from(text.len()) else {
            return Str::default();
        };
        let fits = |m: &String| u32::try_from(m.len() + text.len()).is_ok();
        let at = match self.made {
            Some(i) if matches!(self.bufs.get(i), Some(Buf::Made(m)) if fits(m)) => i,
            _ => {
                self.bufs
                    .push(Buf::Made(String::with_capacity(MADE_UP_FRONT)));
                self.bufs.len() - 1
            }
        };
        self.made = Some(at);
        match (self.bufs.get_mut(at), u32::try_from(at)) {
            (Some(Buf::Made(m)), Ok(buf)) => {
                let start = m.len() as u32; // (fits: checked above)
                m.push_str(text);
                Str { buf, start, len }
            }
            _ => Str::default(),
        }
    }

    /// `x`'s text followed by `tail`. When `x` ends the made text (it was
    /// extended before), `tail` is appended to it in place: merging many
    /// pieces into one text stays linear in their length.
    fn extend(&mut self, x: Str, tail: &str) -> Str {
        let at_end = match (self.made, self.bufs.get(x.buf as usize)) {
            (Some(i), Some(Buf::Made(m))) => {
                i == x.buf as usize && x.start as usize + x.len as usize == m.len()
            }
            _ => false,
        };
        if at_end {
            let more = self.make(tail);
            if more.buf == x.buf && more.start == x.start + x.len {
                return Str {
                    len: x.len + more.len,
                    ..x
                };
            }
        }
        let joined = format!("{}{tail}", self.s(x));
        self.make(&joined)
    }

    /// `text` as a range of buffer `buf` (an imported file's, whose text
    /// is `source`) when it lies inside `source`, else made.
    fn within(&mut self, buf: u32, source: &str, text: &str) -> Str {
        let base = source.as_ptr() as usize;
        let at = (text.as_ptr() as usize).wrapping_sub(base);
        let known = (buf as usize) < self.bufs.len();
        if known && at <= source.len() && text.len() <= source.len() - at {
            if let (Ok(start), Ok(len)) = (u32::try_from(at), u32::try_from(text.len())) {
                return Str { buf, start, len };
            }
        }
        self.make(text)
    }

    /// The element name, if `id` is an element.
    pub fn tag(&self, id: Id) -> Option<&str> {
        match &self.nodes.get(id)?.kind {
            DKind::Element { name, .. } => Some(self.s(*name)),
            _ => None,
        }
    }

    /// Whether `id` is an element.
    pub fn is_element(&self, id: Id) -> bool {
        self.tag(id).is_some()
    }

    /// The children of `id` (none for unknown ids).
    pub fn children(&self, id: Id) -> Children<'_> {
        Children {
            dom: self,
            cur: self.first_child(id),
        }
    }

    /// The first child of `id`.
    pub fn first_child(&self, id: Id) -> Option<Id> {
        self.nodes.get(id)?.first.get()
    }

    /// The parent of `id`.
    pub fn parent(&self, id: Id) -> Option<Id> {
        self.nodes.get(id)?.parent.get()
    }

    /// The attributes of an element (empty otherwise).
    pub fn attrs(&self, id: Id) -> &[DAttr] {
        match self.nodes.get(id).map(|n| &n.kind) {
            Some(DKind::Element { attrs, .. }) => self.attr_list(*attrs),
            _ => &[],
        }
    }

    /// The attributes of a run.
    pub fn attr_list(&self, a: Attrs) -> &[DAttr] {
        self.attrs.get(a.range()).unwrap_or(&[])
    }

    /// The element's own run, to change: a shared run is copied first;
    /// with `grow`, the run is also moved to the end of the list (where
    /// it can take one more attribute) unless it is there already.
    fn own_attrs(&mut self, id: Id, grow: bool) -> Option<std::ops::Range<usize>> {
        let Some(DKind::Element { attrs, .. }) = self.nodes.get_mut(id).map(|n| &mut n.kind) else {
            return None;
        };
        let at_end = attrs.range().end == self.attrs.len();
        if attrs.shared() || (grow && !at_end) {
            let start = self.attrs.len();
            let run = attrs.range();
            self.attrs.extend_from_within(run.clone());
            *attrs = Attrs::run(start, run.len());
        }
        Some(attrs.range())
    }

    /// Change the attribute count of an element's run (after [`Self::own_attrs`]).
    fn set_attr_len(&mut self, id: Id, len: usize) {
        if let Some(DKind::Element { attrs, .. }) = self.nodes.get_mut(id).map(|n| &mut n.kind) {
            let run = Attrs::run(attrs.start as usize, len);
            *attrs = if attrs.shared() {
                run.marked_shared()
            } else {
                run
            };
        }
    }

    /// Attribute value by name.
    pub fn attr(&self, id: Id, name: &str) -> Option<&str> {
        self.attrs(id)
            .iter()
            .find(|a| self.s(a.name) == name)
            .map(|a| self.s(a.value))
    }

    /// Attribute span by name (falls back to the node span).
    pub fn attr_span(&self, id: Id, name: &str) -> Span {
        self.attrs(id)
            .iter()
            .find(|a| self.s(a.name) == name)
            .map_or_else(|| self.span(id), |a| a.span)
    }

    /// The node's span.
    pub fn span(&self, id: Id) -> Span {
        self.nodes.get(id).map(|n| n.span).unwrap_or_default()
    }

    /// The node's call chain.
    pub fn chain(&self, id: Id) -> ChainId {
        self.nodes.get(id).map_or(0, |n| n.chain)
    }

    /// Mutable kind.
    pub fn kind_mut(&mut self, id: Id) -> Option<&mut DKind> {
        self.nodes.get_mut(id).map(|n| &mut n.kind)
    }

    /// The node's kind.
    pub fn kind(&self, id: Id) -> Option<&DKind> {
        self.nodes.get(id).map(|n| &n.kind)
    }

    /// The one handle of a name.
    pub fn intern(&mut self, name: &str) -> Str {
        let b = name.as_bytes();
        let slot = match (b.first(), b.get(b.len() / 2), b.last()) {
            (Some(&f), Some(&m), Some(&l)) => {
                let h =
                    ((b.len() * 31 + usize::from(f)) * 31 + usize::from(m)) * 31 + usize::from(l);
                (h ^ (h >> 7)) & (RECENT - 1)
            }
            _ => 0,
        };
        if let Some(&Some(n)) = self.recent.get(slot) {
            if self.s(n) == name {
                return n;
            }
        }
        let n = match self.names.get(name) {
            Some(&n) => n,
            None => {
                let n = self.make(name);
                self.names.insert(name.into(), n);
                n
            }
        };
        if self.recent.len() < RECENT {
            self.recent.resize(RECENT, None);
        }
        if let Some(r) = self.recent.get_mut(slot) {
            *r = Some(n);
        }
        n
    }

    /// Set (or add at the end) an attribute, like `setAttribute`.
    pub fn set_attr(&mut self, id: Id, name: &str, value: Str, span: Span) {
        let name = self.intern(name);
        self.set_attr_named(id, name, value, span);
    }

    /// [`Dom::set_attr`] with the name's handle (as [`Dom::intern`] gives it).
    pub fn set_attr_named(&mut self, id: Id, name: Str, value: Str, span: Span) {
        if !self.is_element(id) {
            return;
        }
        let key = self.s(name);
        match self.attrs(id).iter().position(|a| self.s(a.name) == key) {
            Some(i) => {
                if let Some(r) = self.own_attrs(id, false) {
                    if let Some(a) = self.attrs.get_mut(r.start + i) {
                        a.value = value;
                    }
                }
            }
            None => {
                if let Some(r) = self.own_attrs(id, true) {
                    self.attrs.push(DAttr { name, value, span });
                    self.set_attr_len(id, r.len() + 1);
                }
            }
        }
    }

    /// Set the value of the attribute at position `i`.
    pub fn set_attr_at(&mut self, id: Id, i: usize, value: &str) {
        if i >= self.attrs(id).len() {
            return;
        }
        let value = self.make(value);
        if let Some(r) = self.own_attrs(id, false) {
            if let Some(a) = self.attrs.get_mut(r.start + i) {
                a.value = value;
            }
        }
    }

    /// Remove the attribute at position `i`.
    pub fn remove_attr_at(&mut self, id: Id, i: usize) {
        if i >= self.attrs(id).len() {
            return;
        }
        if let Some(r) = self.own_attrs(id, false) {
            // The removed attribute moves past the run's end (unused).
            if let Some(run) = self.attrs.get_mut(r.start + i..r.end) {
                run.rotate_left(1);
            }
            self.set_attr_len(id, r.len() - 1);
        }
    }

    /// Remove an attribute, like `removeAttribute`.
    pub fn remove_attr(&mut self, id: Id, name: &str) {
        while let Some(i) = self.attrs(id).iter().position(|a| self.s(a.name) == name) {
            self.remove_attr_at(id, i);
        }
    }

    /// Rename an element.
    pub fn rename(&mut self, id: Id, new: &str) {
        let new = self.intern(new);
        if let Some(DKind::Element { name, .. }) = self.kind_mut(id) {
            *name = new;
        }
    }

    /// The sibling before `id`.
    pub fn prev_sibling(&self, id: Id) -> Option<Id> {
        self.nodes.get(id)?.prev.get()
    }

    /// The sibling after `id`.
    pub fn next_sibling(&self, id: Id) -> Option<Id> {
        self.nodes.get(id)?.next.get()
    }

    fn set_next(&mut self, id: Option<Id>, next: Option<Id>) {
        if let Some(n) = id.and_then(|i| self.nodes.get_mut(i)) {
            n.next = Link::of(next);
        }
    }

    fn set_prev(&mut self, id: Option<Id>, prev: Option<Id>) {
        if let Some(n) = id.and_then(|i| self.nodes.get_mut(i)) {
            n.prev = Link::of(prev);
        }
    }

    /// Detach `id` from its parent (`removeChild`).
    pub fn detach(&mut self, id: Id) {
        let Some(n) = self.nodes.get_mut(id) else {
            return;
        };
        let (parent, prev, next) = (n.parent.take(), n.prev.take(), n.next.take());
        let Some(p) = parent else {
            return;
        };
        self.set_next(prev, next);
        self.set_prev(next, prev);
        if let Some(pn) = self.nodes.get_mut(p) {
            if pn.first.get() == Some(id) {
                pn.first = Link::of(next);
            }
            if pn.last.get() == Some(id) {
                pn.last = Link::of(prev);
            }
        }
    }

    /// Append a node as the last child (moving it from where it was).
    pub fn append(&mut self, parent: Id, child: Id) {
        self.detach(child);
        let Some(pn) = self.nodes.get_mut(parent) else {
            return;
        };
        let last = pn.last.replace(child);
        if last.is_none() {
            pn.first = Link::of(Some(child));
        }
        self.set_next(last, Some(child));
        if let Some(c) = self.nodes.get_mut(child) {
            c.parent = Link::of(Some(parent));
            c.prev = Link::of(last);
        }
    }

    /// Append, merging adjacent text (minidom coalesces character data
    /// and CDATA sections into one text node).
    fn append_merging_text(&mut self, parent: Id, child: Id) {
        let last = self.nodes.get(parent).and_then(|n| n.last.get());
        if let (Some(l), Some(&DKind::Text(t))) = (last, self.kind(child)) {
            if let Some(&DKind::Text(prev)) = self.kind(l) {
                let tail = self.s(t).to_string();
                let joined = self.extend(prev, &tail);
                if let Some(DKind::Text(prev)) = self.kind_mut(l) {
                    *prev = joined;
                }
                return;
            }
        }
        self.append(parent, child);
    }

    /// Insert `new` before `reference` (`insertBefore`); `new` is moved.
    pub fn insert_before(&mut self, new: Id, reference: Id) {
        self.detach(new);
        let Some(r) = self.nodes.get(reference) else {
            return;
        };
        let (Some(p), prev) = (r.parent.get(), r.prev.get()) else {
            return;
        };
        self.set_prev(Some(reference), Some(new));
        self.set_next(prev, Some(new));
        if prev.is_none() {
            if let Some(pn) = self.nodes.get_mut(p) {
                pn.first = Link::of(Some(new));
            }
        }
        if let Some(n) = self.nodes.get_mut(new) {
            n.parent = Link::of(Some(p));
            n.prev = Link::of(prev);
            n.next = Link::of(Some(reference));
        }
    }

    /// Whether `a` is `n` or one of its ancestors.
    fn is_ancestor_or_self(&self, a: Id, n: Id) -> bool {
        let mut cur = Some(n);
        let mut steps = 0;
        while let Some(c) = cur {
            if c == a || steps > self.nodes.len() {
                return true; // (a cycle counts as "yes": the general path)
            }
            steps += 1;
            cur = self.parent(c);
        }
        false
    }

    /// xacro's `replace_node(node, by, content_only)`: `node` is replaced
    /// by the nodes `by` (or, with `content_only`, by their children).
    pub fn replace_node(&mut self, node: Id, by: &[Id], content_only: bool) {
        if let ([b], true, Some(p)) = (by, content_only, self.parent(node)) {
            // The common case (a macro body, an `if`'s content, a block
            // copy, none of them holding `node`'s parent): move the
            // children one by one, with no list.
            if !self.is_ancestor_or_self(*b, p) {
                let mut cur = self.first_child(*b);
                while let Some(c) = cur {
                    cur = self.next_sibling(c);
                    self.insert_before(c, node);
                }
                self.detach(node);
                return;
            }
        }
        let mut new: Vec<Id> = Vec::new();
        for &b in by {
            if content_only {
                let kids: Vec<Id> = self.children(b).collect();
                for &c in &kids {
                    self.detach(c);
                }
                new.extend(kids);
            } else {
                self.detach(b);
                new.push(b);
            }
        }
        if self.parent(node).is_none() {
            return; // no parent: the nodes stay detached, as in minidom
        }
        for c in new {
            self.insert_before(c, node);
        }
        self.detach(node);
    }

    /// Deep clone of a subtree; clones get `chain` when it is `Some`.
    ///
    /// Nodes are allocated in document order (as a recursive copy would)
    /// and linked as they are made, with no detach-and-append per child.
    pub fn clone_deep(&mut self, id: Id, chain: Option<ChainId>) -> Id {
        let Some(src) = self.nodes.get(id) else {
            return id;
        };
        let (kind, span, ch, first) = (
            src.kind,
            src.span,
            chain.unwrap_or(src.chain),
            src.first.get(),
        );
        let kind = self.share_attrs(id, kind);
        let new = self.alloc(kind, span, ch);
        // (next source node to copy, the copy's parent)
        let mut stack: Vec<(Id, Id)> = Vec::new();
        if let Some(f) = first {
            stack.push((f, new));
        }
        while let Some(&mut (k, parent)) = stack.last_mut() {
            let Some(s) = self.nodes.get(k) else {
                stack.pop();
                continue;
            };
            let (kind, span, ch, first, next) = (
                s.kind,
                s.span,
                chain.unwrap_or(s.chain),
                s.first.get(),
                s.next.get(),
            );
            match (next, stack.last_mut()) {
                (Some(n), Some(top)) => top.0 = n,
                _ => {
                    stack.pop();
                }
            }
            let kind = self.share_attrs(k, kind);
            let c = self.nodes.len();
            let last = self.nodes.get(parent).and_then(|p| p.last.get());
            self.nodes.push(DNode {
                kind,
                parent: Link::of(Some(parent)),
                first: Link::NONE,
                last: Link::NONE,
                prev: Link::of(last),
                next: Link::NONE,
                span,
                chain: ch,
            });
            match last {
                Some(l) => self.set_next(Some(l), Some(c)),
                None => {
                    if let Some(p) = self.nodes.get_mut(parent) {
                        p.first = Link::of(Some(c));
                    }
                }
            }
            if let Some(p) = self.nodes.get_mut(parent) {
                p.last = Link::of(Some(c));
            }
            if let Some(f) = first {
                stack.push((f, c));
            }
        }
        new
    }

    /// A copy's kind: an element's run becomes shared by the copy and
    /// the original `id` (copied when either changes).
    fn share_attrs(&mut self, id: Id, mut kind: DKind) -> DKind {
        if let DKind::Element { attrs, .. } = &mut kind {
            if !attrs.is_empty() {
                *attrs = attrs.marked_shared();
                if let Some(DKind::Element { attrs, .. }) = self.kind_mut(id) {
                    *attrs = attrs.marked_shared();
                }
            }
        }
        kind
    }

    /// First element child.
    pub fn first_child_element(&self, id: Id) -> Option<Id> {
        self.children(id).find(|&c| self.is_element(c))
    }

    /// Next element sibling.
    pub fn next_sibling_element(&self, id: Id) -> Option<Id> {
        let mut cur = self.next_sibling(id);
        while let Some(c) = cur {
            if self.is_element(c) {
                return Some(c);
            }
            cur = self.next_sibling(c);
        }
        None
    }

    /// Import a parsed [`Document`]: returns the ids of the top-level nodes
    /// (declaration and doctype are dropped, as minidom does on output;
    /// whitespace outside the root is dropped) and the root element.
    pub fn import(&mut self, doc: &Document, chain: ChainId) -> (Vec<Id>, Option<Id>) {
        let mut top = Vec::new();
        let mut root = None;
        // (an estimate for the attributes: grown once, not by doubling)
        if self.nodes.capacity() == 0 {
            self.nodes.reserve(NODES_UP_FRONT);
            self.attrs.reserve(ATTRS_UP_FRONT);
        }
        self.nodes.reserve(doc.len());
        self.attrs.reserve(doc.len());
        let known = self
            .bufs
            .iter()
            .position(|b| matches!(b, Buf::Source(t) if Text::ptr_eq(t, &doc.source)));
        let at = known.unwrap_or_else(|| {
            self.bufs.push(Buf::Source(doc.source.clone()));
            self.bufs.len() - 1
        });
        // (a file's text past the 4 billionth buffer is made, not shared)
        let buf = u32::try_from(at).unwrap_or(u32::MAX);
        for &t in &doc.top {
            if let Some(id) = self.import_node(doc, buf, t, chain, true) {
                if Some(t) == doc.root {
                    root = Some(id);
                }
                top.push(id);
            }
        }
        (top, root)
    }

    fn import_node(
        &mut self,
        doc: &Document,
        buf: u32,
        nid: NodeId,
        chain: ChainId,
        top: bool,
    ) -> Option<Id> {
        let n = doc.node(nid)?;
        let kind = match n {
            NodeKind::Element(e) => {
                let name = self.intern(e.name());
                let start = self.attrs.len();
                for a in e.attrs() {
                    let name = self.intern(a.name());
                    let value = self.within(buf, &doc.source, a.value());
                    self.attrs.push(DAttr {
                        name,
                        value,
                        span: a.span(),
                    });
                }
                let attrs = Attrs::run(start, self.attrs.len() - start);
                DKind::Element { name, attrs }
            }
            NodeKind::Text { value, .. } if top && is_blank(value) => return None,
            NodeKind::Text { value, cdata: true } => {
                DKind::CData(self.within(buf, &doc.source, &eol(value)))
            }
            NodeKind::Text { value, .. } => DKind::Text(self.within(buf, &doc.source, value)),
            NodeKind::Comment(c) => DKind::Comment(self.within(buf, &doc.source, &eol(c))),
            NodeKind::Pi(p) => DKind::Pi(self.make(&eol(p))),
            NodeKind::DocType(d) => DKind::DocType(self.make(d)),
            NodeKind::Decl(_) => return None,
        };
        let span = doc.span(nid)?;
        let id = self.alloc(kind, span, chain);
        if let NodeKind::Element(e) = n {
            let mut prev: Option<NodeId> = None;
            let mut kids = e.children().peekable();
            while let Some(c) = kids.next() {
                let (before, after) = (prev.replace(c), kids.peek().copied());
                let alone = before.is_none() && after.is_none();
                if self.drop_indentation && !alone && indentation(doc, before, c, after) {
                    continue;
                }
                if let Some(cid) = self.import_node(doc, buf, c, chain, false) {
                    self.append_merging_text(id, cid);
                }
            }
        }
        Some(id)
    }
}

/// Whether child `c` is white space between plain elements (or between
/// one and its parent's start or end), which the pass never reads and
/// the text output never writes, so a text-only expansion does not
/// import it: a fifth of the nodes of PR2's expansion were this.
///
/// Such text is written only when it is its element's only child (the
/// caller keeps that), and read only by `remove_previous_comments`, next
/// to a comment (kept: a neighbour that is not a plain element). A plain
/// element (not `xacro:`) is never removed, so the text could never
/// become an only child, nor find a comment beside it.
fn indentation(doc: &Document, before: Option<NodeId>, c: NodeId, after: Option<NodeId>) -> bool {
    let plain = |n: Option<NodeId>| match n.map(|n| doc.node(n)) {
        None => true,
        Some(Some(NodeKind::Element(e))) => !e.name().starts_with("xacro:"),
        Some(_) => false,
    };
    matches!(doc.node(c), Some(NodeKind::Text { value, cdata: false }) if is_blank(value))
        && plain(before)
        && plain(after)
}

/// XML's end-of-line handling (XML 1.0 §2.11), which expat applies for the
/// reference xacro: `\r\n` and a lone `\r` become `\n`. The lossless tree
/// keeps them as written; comments, CDATA and processing instructions hold
/// no character references, so normalising their text is exact.
fn eol(s: &str) -> std::borrow::Cow<'_, str> {
    if s.contains('\r') {
        std::borrow::Cow::Owned(s.replace("\r\n", "\n").replace('\r', "\n"))
    } else {
        std::borrow::Cow::Borrowed(s)
    }
}

/// Whether `s` is empty or all white space (`s.trim().is_empty()`), by a
/// byte loop for ASCII (the indentation between elements); any other
/// byte falls back to `trim`.
pub fn is_blank(s: &str) -> bool {
    for b in s.bytes() {
        match b {
            b' ' | b'\n' | b'\t' | b'\r' | 0x0b | 0x0c => {}
            0x80.. => return s.trim().is_empty(),
            _ => return false,
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text of a text node.
    fn text_of(d: &Dom, id: Id) -> Option<&str> {
        match d.kind(id)? {
            DKind::Text(t) => Some(d.s(*t)),
            _ => None,
        }
    }

    #[test]
    fn nodes_and_attributes_stay_small() {
        // Most of an expansion's memory is these two lists (see NODES_UP_FRONT).
        assert_eq!(std::mem::size_of::<Str>(), 12);
        assert_eq!(std::mem::size_of::<DAttr>(), 36);
        assert_eq!(std::mem::size_of::<DNode>(), 60);
    }

    #[test]
    fn handles_give_their_text_back() {
        let mut d = Dom::default();
        let a = d.make("link");
        let b = d.intern("joint");
        assert_eq!((d.s(a), d.s(b)), ("link", "joint"));
        // one handle for each name; made text is appended, not shared
        let again = d.intern("joint");
        assert_eq!(d.s(again), "joint");
        assert_eq!((again.buf, again.start, again.len), (b.buf, b.start, b.len));
        assert_eq!(d.s(Str::default()), "");
        // a handle of no buffer here reads as empty
        let stray = Str {
            buf: 7,
            start: 0,
            len: 3,
        };
        assert_eq!(d.s(stray), "");
    }

    #[test]
    fn text_only_expansions_write_what_document_ones_write() {
        // A text-only expansion (`capstan expand`) leaves indentation
        // between plain elements out of the DOM: the text must not change.
        use crate::source::{PackageResolver, SourceMap};
        use crate::xacro::expand::{ExpandOptions, expand_file};
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut files = crate::xml::repository_files(&["xacro"]);
        files.push(root.join("bench/pr2/share/pr2_description/robots/pr2.urdf.xacro"));
        let mut resolver = PackageResolver::new();
        let pr2 = root.join("bench/pr2/share/pr2_description");
        resolver.add_package("pr2_description", pr2);
        let run = |path: &std::path::Path, document: bool| {
            let opts = ExpandOptions {
                document,
                ..ExpandOptions::default()
            };
            let x = expand_file(path, &mut SourceMap::new(), &resolver, &opts);
            (x.text, format!("{:?}", x.diags), x.deps)
        };
        let mut written = 0;
        for f in &files {
            let text_only = run(f, false);
            assert_eq!(text_only, run(f, true), "{}", f.display());
            written += usize::from(text_only.0.is_some());
        }
        assert!(written >= 50, "only {written} files expanded");
    }

    #[test]
    fn indentation_is_left_out_of_text_only_imports_only() {
        let src = "<r>\n  <a/>\n  <b>\n  </b>\n  <!-- c -->\n  <xacro:m/>\n</r>";
        let text = crate::source::Text::from(src.to_string());
        let (doc, _) = crate::xml::parse(&text, crate::source::FileId::new(0), &Default::default());
        let doc = doc.unwrap();
        let count = |text_only: bool| {
            let mut d = Dom::for_text_only(text_only);
            let (_, root) = d.import(&doc, 0);
            let kids: Vec<Id> = d.children(root.unwrap()).collect();
            let texts = kids
                .iter()
                .filter(|&&k| text_of(&d, k).is_some_and(is_blank))
                .count();
            let b = kids
                .iter()
                .find(|&&k| d.tag(k) == Some("b"))
                .copied()
                .unwrap();
            (kids.len(), texts, d.children(b).count())
        };
        // a, b, the comment, xacro:m and the five texts between them
        assert_eq!(count(false), (9, 5, 1));
        // the texts between r's start, a and b go; the ones beside the
        // comment and the macro call stay; b's only child stays
        assert_eq!(count(true), (7, 3, 1));
    }

    #[test]
    fn merged_text_grows_in_place() {
        let made = |d: &Dom| -> usize {
            let len = |b: &Buf| match b {
                Buf::Made(m) => m.len(),
                Buf::Source(_) => 0,
            };
            d.bufs.iter().map(len).sum()
        };
        let mut d = Dom::default();
        let mut t = d.make("a");
        let before = made(&d);
        for _ in 0..1000 {
            t = d.extend(t, "bc");
        }
        assert_eq!(d.s(t).len(), 2001);
        assert!(d.s(t).starts_with("abcbc") && d.s(t).ends_with("bc"));
        // each piece appended once, not the whole text each time
        assert_eq!(made(&d) - before, 2000);
        // a text that does not end the made text is copied once
        let other = d.make("x");
        let u = d.extend(t, "!");
        assert_eq!(d.s(u).len(), 2002);
        assert_eq!(d.s(other), "x");
    }

    #[test]
    fn imported_text_is_a_range_of_its_file() {
        let text = crate::source::Text::from(
            "<robot name=\"r\">\n  <link name=\"a\"/>\n</robot>\n".to_string(),
        );
        let (doc, _) = crate::xml::parse(&text, crate::source::FileId::new(0), &Default::default());
        let doc = doc.unwrap();
        let mut d = Dom::default();
        let (_, root) = d.import(&doc, 0);
        let root = root.unwrap();
        assert_eq!(d.tag(root), Some("robot"));
        assert_eq!(d.attr(root, "name"), Some("r"));
        let value = d.attrs(root)[0].value;
        // (buffer 0 is the first made text: the names)
        assert!(matches!(
            d.bufs.get(value.buf as usize),
            Some(Buf::Source(_))
        ));
        let link = d.first_child_element(root).unwrap();
        assert_eq!(d.attr(link, "name"), Some("a"));
        assert_eq!(text_of(&d, d.first_child(root).unwrap()), Some("\n  "));
    }
}
