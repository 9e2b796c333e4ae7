//! A small indenting XML text builder and the number format MJCF gets.

/// One element being built: name, attributes in insertion order, children.
#[derive(Debug, Clone, Default)]
pub struct El {
    name: &'static str,
    attrs: Vec<(&'static str, String)>,
    children: Vec<El>,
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
    pub fn attr(mut self, key: &'static str, value: impl Into<String>) -> El {
        self.attrs.push((key, value.into()));
        self
    }

    /// Adds an attribute in place.
    pub fn set(&mut self, key: &'static str, value: impl Into<String>) {
        self.attrs.push((key, value.into()));
    }

    /// Adds a child in place.
    pub fn push(&mut self, child: El) {
        self.children.push(child);
    }

    /// Adds a child (builder style).
    pub fn child(mut self, child: El) -> El {
        self.children.push(child);
        self
    }

    /// Whether the element has children.
    pub fn has_children(&self) -> bool {
        !self.children.is_empty()
    }

    /// The element as indented text (two spaces per level), no
    /// declaration. Iterative, so any nesting depth is fine.
    pub fn render(&self) -> String {
        let mut out = String::new();
        // (element, depth, whether its children were already written)
        let mut stack: Vec<(&El, usize, bool)> = vec![(self, 0, false)];
        while let Some((el, depth, closing)) = stack.pop() {
            indent(&mut out, depth);
            if closing {
                out.push_str("</");
                out.push_str(el.name);
                out.push_str(">\n");
                continue;
            }
            el.open_tag(&mut out);
            if el.children.is_empty() {
                out.push_str("/>\n");
                continue;
            }
            out.push_str(">\n");
            stack.push((el, depth, true));
            for c in el.children.iter().rev() {
                stack.push((c, depth + 1, false));
            }
        }
        out
    }

    fn open_tag(&self, out: &mut String) {
        out.push('<');
        out.push_str(self.name);
        for (k, v) in &self.attrs {
            out.push(' ');
            out.push_str(k);
            out.push_str("=\"");
            escape_into(out, v);
            out.push('"');
        }
    }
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

/// Escapes an attribute value.
fn escape_into(out: &mut String, v: &str) {
    for c in v.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\n' => out.push_str("&#10;"),
            '\t' => out.push_str("&#9;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
}

pub use crate::xml::num::{num, nums};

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
}
