//! The element builder every writer of new XML shares (MJCF, SVG): elements
//! with attributes in insertion order, children, text and verbatim
//! fragments, written iteratively (any nesting depth) in one of two layouts.
//!
//! - [`El::render`], MJCF's: two spaces of indentation per level, one
//!   element per line, attribute values escaped as [`crate::xml::escape_attr`].
//! - [`El::render_flat`], SVG's: no indentation, a tooltip (`<title>`) on the
//!   start tag's line, every other child on its own line; text and attribute
//!   values escaped as [`crate::xml::escape::escape_markup`] (no control
//!   characters, which XML 1.0 forbids).
//!
//! Numbers are the writers' own: MJCF and URDF use [`crate::xml::num`], SVG
//! its coordinate format.

use crate::xml::escape::{escape_attr_into, escape_markup_into};
use crate::xml::num::push_num;

/// One element being built.
#[derive(Debug, Clone, Default)]
pub struct El {
    name: &'static str,
    /// The start tag's attributes as written, ` key="value"` each in
    /// insertion order, so writing the tag copies one string. A value
    /// neither layout escapes (every number, most names) is in place; any
    /// other is in `escaped`, its place here empty.
    attrs: String,
    /// Values to escape when written (the layout chooses how): the offset
    /// in `attrs` each goes at (after its `="`) and the value, in order.
    escaped: Vec<(usize, String)>,
    /// A `<title>` written inline after the start tag (an SVG tooltip).
    tooltip: Option<String>,
    /// Written with an end tag even when empty (an SVG group).
    group: bool,
    children: Vec<Node>,
}

/// A child of an element.
#[derive(Debug, Clone)]
enum Node {
    El(El),
    /// Character data, escaped when written.
    Text(String),
    /// Markup written as is (a fragment another builder made).
    Raw(String),
}

impl El {
    /// An element with no attributes or children.
    pub fn new(name: &'static str) -> El {
        El {
            name,
            ..El::default()
        }
    }

    /// Adds an attribute (builder style).
    pub fn attr(mut self, key: &'static str, value: impl AsRef<str>) -> El {
        self.set(key, value);
        self
    }

    /// Adds an attribute in place.
    pub fn set(&mut self, key: &'static str, value: impl AsRef<str>) {
        let value = value.as_ref();
        self.start_attr(key);
        if is_plain(value) {
            self.attrs.push_str(value);
        } else {
            self.escaped.push((self.attrs.len(), value.to_owned()));
        }
        self.attrs.push('"');
    }

    /// Adds a number attribute (builder style), written as
    /// [`crate::xml::num`] straight into the tag.
    pub fn attr_num(mut self, key: &'static str, value: f64) -> El {
        self.set_num(key, value);
        self
    }

    /// Adds a number attribute in place ([`El::attr_num`]).
    pub fn set_num(&mut self, key: &'static str, value: f64) {
        self.start_attr(key);
        push_num(&mut self.attrs, value);
        self.attrs.push('"');
    }

    /// Adds an attribute of numbers separated by spaces (builder style),
    /// as [`crate::xml::num::nums`] writes them, straight into the tag.
    pub fn attr_nums(mut self, key: &'static str, values: &[f64]) -> El {
        self.set_nums(key, values);
        self
    }

    /// Adds an attribute of numbers in place ([`El::attr_nums`]).
    pub fn set_nums(&mut self, key: &'static str, values: &[f64]) {
        self.start_attr(key);
        for (i, &v) in values.iter().enumerate() {
            if i > 0 {
                self.attrs.push(' ');
            }
            push_num(&mut self.attrs, v);
        }
        self.attrs.push('"');
    }

    /// ` key="` (the first one reserves room for a typical tag's worth).
    fn start_attr(&mut self, key: &'static str) {
        if self.attrs.capacity() == 0 {
            self.attrs.reserve(ATTRS_CAPACITY);
        }
        self.attrs.push(' ');
        self.attrs.push_str(key);
        self.attrs.push_str("=\"");
    }

    /// The same element with `key` = `value` as its first attribute.
    pub fn with_first(self, key: &'static str, value: impl AsRef<str>) -> El {
        let mut first = El::new(self.name);
        first.set(key, value);
        let shift = first.attrs.len();
        first.attrs.push_str(&self.attrs);
        first
            .escaped
            .extend(self.escaped.into_iter().map(|(at, v)| (at + shift, v)));
        El {
            attrs: first.attrs,
            escaped: first.escaped,
            ..self
        }
    }

    /// Adds a child in place.
    pub fn push(&mut self, child: El) {
        self.children.push(Node::El(child));
    }

    /// Adds a child (builder style).
    pub fn child(mut self, child: El) -> El {
        self.children.push(Node::El(child));
        self
    }

    /// Adds children (builder style).
    pub fn children(mut self, children: impl IntoIterator<Item = El>) -> El {
        self.children.extend(children.into_iter().map(Node::El));
        self
    }

    /// Adds character data (builder style).
    pub fn text(mut self, text: impl Into<String>) -> El {
        self.children.push(Node::Text(text.into()));
        self
    }

    /// Adds markup written as is (builder style).
    pub fn raw(mut self, markup: impl Into<String>) -> El {
        self.children.push(Node::Raw(markup.into()));
        self
    }

    /// An element always written with its end tag, even without children
    /// (`<g class="labels">` of a graph with no labels).
    pub fn group(name: &'static str) -> El {
        El {
            group: true,
            ..El::new(name)
        }
    }

    /// Sets the inline `<title>` tooltip (builder style).
    pub fn tooltip(mut self, title: impl Into<String>) -> El {
        self.tooltip = Some(title.into());
        self
    }

    /// Whether the element has children.
    pub fn has_children(&self) -> bool {
        !self.children.is_empty()
    }

    /// The bytes of the verbatim fragments ([`El::raw`]) in this element's
    /// subtree: a lower bound of its written size that a writer reserves
    /// once, instead of growing by doubling past a large fragment (MJCF's
    /// bodies of a 20,000-link tree, 10 MB, were copied and their pages
    /// touched twice).
    pub fn raw_len(&self) -> usize {
        let mut len = 0;
        let mut stack: Vec<&El> = vec![self];
        while let Some(el) = stack.pop() {
            for c in &el.children {
                match c {
                    Node::El(e) => stack.push(e),
                    Node::Raw(r) => len += r.len(),
                    Node::Text(_) => {}
                }
            }
        }
        len
    }

    /// How many elements written with an end tag nest on the deepest path,
    /// this one included: what MuJoCo's XML parser (tinyxml2) bounds.
    /// Elements without children are written `<x/>` and do not count.
    pub fn open_depth(&self) -> usize {
        let mut deepest = 0;
        let mut stack: Vec<(&El, usize)> = vec![(self, 1)];
        while let Some((el, depth)) = stack.pop() {
            if el.children.is_empty() && el.tooltip.is_none() && !el.group {
                continue;
            }
            deepest = deepest.max(depth);
            stack.extend(el.children.iter().filter_map(|c| match c {
                Node::El(e) => Some((e, depth + 1)),
                Node::Text(_) | Node::Raw(_) => None,
            }));
        }
        deepest
    }

    /// The element as indented text (two spaces per level), no
    /// declaration: MJCF's layout, one element per line.
    pub fn render(&self) -> String {
        let mut out = String::new();
        self.render_into(&mut out);
        out
    }

    /// [`El::render`] appended to `out` (a caller with a banner writes both
    /// into one buffer, not the document copied after it).
    pub fn render_into(&self, out: &mut String) {
        out.reserve(self.raw_len());
        render_frames(out, vec![Frame::Open(Item::El(self), 0)]);
    }

    /// The start tag in [`El::render`]'s layout at `depth`, without its
    /// `>` or `/>` ([`end_start_tag`]): the first part of an element written
    /// in parts, for a writer that streams a tree too big to build first
    /// (MJCF's bodies). Then [`El::render_children_at`] and [`end_tag_at`];
    /// the tooltip is not written.
    pub fn render_start_at(&self, out: &mut String, depth: usize) {
        indent(out, depth);
        self.open_tag(out, escape_attr_into);
    }

    /// The children in [`El::render`]'s layout, each at `depth`.
    pub fn render_children_at(&self, out: &mut String, depth: usize) {
        let frames = self.children.iter().rev();
        render_frames(out, frames.map(|c| Frame::Open(c.item(), depth)).collect());
    }

    /// The element in SVG's layout (see the module doc).
    pub fn render_flat(&self) -> String {
        let mut out = String::new();
        let mut stack = vec![Frame::Open(Item::El(self), 0)];
        while let Some(frame) = stack.pop() {
            match frame {
                Frame::Close(el, _) => close_tag(&mut out, el.name),
                Frame::Open(Item::El(el), _) => {
                    el.open_tag(&mut out, escape_markup_into);
                    if el.tooltip.is_none() && el.children.is_empty() && !el.group {
                        out.push_str("/>\n");
                        continue;
                    }
                    out.push('>');
                    if let Some(t) = &el.tooltip {
                        tooltip(&mut out, t);
                    }
                    if let [Node::Text(t)] = el.children.as_slice() {
                        escape_markup_into(&mut out, t);
                        close_tag(&mut out, el.name);
                        continue;
                    }
                    out.push('\n');
                    stack.push(Frame::Close(el, 0));
                    stack.extend(el.children.iter().rev().map(|c| Frame::Open(c.item(), 0)));
                }
                Frame::Open(Item::Text(t), _) => {
                    escape_markup_into(&mut out, t);
                    out.push('\n');
                }
                Frame::Open(Item::Raw(r), _) => out.push_str(r),
            }
        }
        out
    }

    fn open_tag(&self, out: &mut String, escape: fn(&mut String, &str)) {
        out.push('<');
        out.push_str(self.name);
        let mut from = 0;
        for (at, v) in &self.escaped {
            out.push_str(self.attrs.get(from..*at).unwrap_or_default());
            escape(out, v);
            from = *at;
        }
        out.push_str(self.attrs.get(from..).unwrap_or_default());
    }
}

/// Room the first attribute reserves: most MJCF tags' attributes fit
/// (one allocation per element, not one per doubling).
const ATTRS_CAPACITY: usize = 64;

/// Whether neither layout's escaping changes `value` (so it is written
/// as is): what [`escape_markup_into`] copies in one step, which
/// [`escape_attr_into`] copies too.
fn is_plain(value: &str) -> bool {
    value
        .bytes()
        .all(|b| b >= 0x20 && !matches!(b, b'&' | b'<' | b'>' | b'"' | b'\'' | 0xEF))
}

/// What is left to write: a node to open (at a depth), or an element to close.
enum Frame<'a> {
    Open(Item<'a>, usize),
    Close(&'a El, usize),
}

#[derive(Clone, Copy)]
enum Item<'a> {
    El(&'a El),
    Text(&'a str),
    Raw(&'a str),
}

impl Node {
    fn item(&self) -> Item<'_> {
        match self {
            Node::El(e) => Item::El(e),
            Node::Text(t) => Item::Text(t),
            Node::Raw(r) => Item::Raw(r),
        }
    }
}

/// Writes `stack` (popped from its end) in [`El::render`]'s layout.
fn render_frames<'a>(out: &mut String, mut stack: Vec<Frame<'a>>) {
    while let Some(frame) = stack.pop() {
        match frame {
            Frame::Close(el, depth) => {
                indent(out, depth);
                close_tag(out, el.name);
            }
            Frame::Open(Item::El(el), depth) => {
                indent(out, depth);
                el.open_tag(out, escape_attr_into);
                if el.tooltip.is_none() && el.children.is_empty() {
                    out.push_str("/>\n");
                    continue;
                }
                out.push_str(">\n");
                if let Some(t) = &el.tooltip {
                    indent(out, depth + 1);
                    tooltip(out, t);
                    out.push('\n');
                }
                stack.push(Frame::Close(el, depth));
                stack.extend(
                    el.children
                        .iter()
                        .rev()
                        .map(|c| Frame::Open(c.item(), depth + 1)),
                );
            }
            Frame::Open(Item::Text(t), depth) => {
                indent(out, depth);
                escape_markup_into(out, t);
                out.push('\n');
            }
            Frame::Open(Item::Raw(r), _) => out.push_str(r),
        }
    }
}

/// Ends a start tag [`El::render_start_at`] wrote: `/>` when the element
/// is `empty`, else `>` (its children and [`end_tag_at`] follow).
pub fn end_start_tag(out: &mut String, empty: bool) {
    out.push_str(if empty { "/>\n" } else { ">\n" });
}

/// The end tag of an element written in parts, at `depth`.
pub fn end_tag_at(out: &mut String, name: &str, depth: usize) {
    indent(out, depth);
    close_tag(out, name);
}

/// The bytes [`end_tag_at`] writes.
pub fn end_tag_len(name: &str, depth: usize) -> usize {
    2 * depth.min(MAX_INDENT_LEVELS) + name.len() + 4
}

fn close_tag(out: &mut String, name: &str) {
    out.push_str("</");
    out.push_str(name);
    out.push_str(">\n");
}

fn tooltip(out: &mut String, t: &str) {
    out.push_str("<title>");
    escape_markup_into(out, t);
    out.push_str("</title>");
}

/// Deepest level that gets its own indentation. MJCF nests each body in
/// its parent, so indenting every level makes the text quadratic in the
/// depth of the tree (a 20,000-link chain was 2.4 GB); past this level
/// lines keep the same indentation.
const MAX_INDENT_LEVELS: usize = 40;

fn indent(out: &mut String, depth: usize) {
    for _ in 0..depth.min(MAX_INDENT_LEVELS) {
        out.push_str("  ");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_and_escapes() {
        let e = El::new("a").attr("x", "1 < 2 & \"q\"").child(El::new("b"));
        assert_eq!(
            e.render(),
            "<a x=\"1 &lt; 2 &amp; &quot;q&quot;\">\n  <b/>\n</a>\n"
        );
    }

    #[test]
    fn the_flat_layout_puts_tooltips_and_text_inline() {
        let e = El::new("g")
            .attr("class", "edge")
            .tooltip("a → b's")
            .child(El::new("path").attr("d", "M0 0"))
            .child(El::new("text").attr("x", "1").text("t<1>\u{1}"))
            .raw("<x/>\n");
        assert_eq!(
            e.render_flat(),
            "<g class=\"edge\"><title>a → b&#39;s</title>\n<path d=\"M0 0\"/>\n<text x=\"1\">t&lt;1&gt;\u{FFFD}</text>\n<x/>\n</g>\n"
        );
        assert_eq!(El::new("g").render_flat(), "<g/>\n");
        assert_eq!(El::group("g").render_flat(), "<g>\n</g>\n");
    }

    #[test]
    fn numbers_and_a_first_attribute_are_written_like_strings() {
        use crate::xml::num::{num, nums};
        let v = [0.1, -2.0, 1e-7, 123456.789];
        let by_num = El::new("a").attr_num("x", v[0]).attr_nums("v", &v);
        let by_str = El::new("a").attr("x", num(v[0])).attr("v", nums(&v));
        assert_eq!(by_num.render(), by_str.render());
        let mut set = El::new("a");
        set.set_num("x", v[0]);
        set.set_nums("v", &v);
        assert_eq!(set.render(), by_str.render());
        // A value that needs escaping, put first, escaped in each layout.
        let e = El::new("a").attr("y", "2").with_first("name", "a<'b'>&\"");
        assert_eq!(
            e.render(),
            "<a name=\"a&lt;'b'&gt;&amp;&quot;\" y=\"2\"/>\n"
        );
        assert_eq!(
            e.render_flat(),
            "<a name=\"a&lt;&#39;b&#39;&gt;&amp;&quot;\" y=\"2\"/>\n"
        );
    }

    #[test]
    fn an_element_written_in_parts_equals_its_render() {
        let e = El::new("body")
            .attr("name", "l&1")
            .child(El::new("geom").attr_num("size", 0.5))
            .child(El::new("body").attr("name", "l2"));
        let mut out = String::new();
        e.render_start_at(&mut out, 1);
        end_start_tag(&mut out, false);
        e.render_children_at(&mut out, 2);
        end_tag_at(&mut out, "body", 1);
        let whole = El::new("w").child(e.clone()).render();
        assert_eq!(format!("<w>\n{out}</w>\n"), whole);
        let mut empty = String::new();
        El::new("site").render_start_at(&mut empty, 0);
        end_start_tag(&mut empty, true);
        assert_eq!(empty, El::new("site").render());
    }

    #[test]
    fn deep_nesting_is_iterative() {
        let mut e = El::new("b");
        for _ in 0..20_000 {
            e = El::new("b").child(e);
        }
        assert_eq!(e.render().matches("<b>").count(), 20_000);
        assert_eq!(e.render_flat().matches("</b>").count(), 20_000);
    }

    #[test]
    fn open_depth_counts_elements_with_children() {
        assert_eq!(El::new("a").open_depth(), 0);
        let e = El::new("a")
            .child(El::new("b").child(El::new("c").child(El::new("d"))))
            .child(El::new("e"));
        assert_eq!(e.open_depth(), 3);
    }
}
