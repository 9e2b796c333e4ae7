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

    /// How many elements with children nest on the deepest path, this
    /// one included: what MuJoCo's XML parser (tinyxml2) bounds. Elements
    /// without children are written `<x/>` and do not count.
    pub fn open_depth(&self) -> usize {
        let mut deepest = 0;
        let mut stack: Vec<(&El, usize)> = vec![(self, 1)];
        while let Some((el, depth)) = stack.pop() {
            if el.children.is_empty() {
                continue;
            }
            deepest = deepest.max(depth);
            stack.extend(el.children.iter().map(|c| (c, depth + 1)));
        }
        deepest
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

/// A number as MJCF gets it: the shortest text that reads back to the same
/// `f64` (Rust's `{}`), switching to exponent form for very small or large
/// magnitudes so the text stays short. `-0` is written `0`.
pub fn num(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let a = v.abs();
    if (1e-5..1e16).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Numbers separated by spaces.
pub fn nums(vs: &[f64]) -> String {
    vs.iter().map(|&v| num(v)).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip() {
        for v in [0.1, 1.0 / 3.0, 1e-7, 123456.789, -2.5e-12, 1e300, 0.3, 7.0] {
            let back: f64 = num(v).parse().unwrap_or(f64::NAN);
            assert_eq!(back, v, "{}", num(v));
        }
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(7.0), "7");
        assert_eq!(num(1e-7), "1e-7");
    }

    #[test]
    fn renders_and_escapes() {
        let e = El::new("a").attr("x", "1 < 2 & \"q\"").child(El::new("b"));
        assert_eq!(
            e.render(),
            "<a x=\"1 &lt; 2 &amp; &quot;q&quot;\">\n  <b/>\n</a>\n"
        );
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
