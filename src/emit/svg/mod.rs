//! Pictures without Graphviz: the mechanism graph (Tsai & Lee §3c, as in
//! their Figs. 3 and 5b, [`mechanism`]) and the kinematic tree ([`tree`]) as
//! SVG, laid out by [`super::layout`], edges routed around the nodes
//! ([`route`]) and labelled where they overlap nothing ([`labels`]).
//!
//! Mechanism graph: links are ellipses (the ground link grey), idlers
//! boxes, transfer vertices get a violet outer ring; thin edges (turning
//! pairs) are thin lines labelled with their joint axis, parallel-type
//! pulley pairs double lines, cross-type pairs heavy lines, labelled with
//! their two pulleys. Kinematic tree: links as rounded boxes, joints as
//! edges from parent to child labelled `name · type`, dashed when
//! prismatic, dotted when fixed.
//!
//! Every vertex is one `<g class="vertex …">` and every edge one
//! `<g class="edge …">` (tests count them); legends use `class="legend"`.
//! Elements are built with the writers' shared [`El`] and written in its
//! flat layout, so all text and attribute values are escaped ([`esc`]).
//! Coordinates are written with one decimal, so the output is deterministic.

mod labels;
mod mechanism;
mod route;
mod tree;

pub use mechanism::{GraphItems, mechanism_panel, mechanism_panel_of};
pub use tree::{Tree, TreeJoint, tree_panel};

use crate::emit::xml::El;

/// Font stack of every picture.
pub const FONT: &str = "DejaVu Sans, Verdana, Arial, Helvetica, sans-serif";
const FS: f64 = 13.0;
const LABEL_FS: f64 = 12.0;
/// Longest label drawn in full; longer ones are cut with `…` (the full text
/// is in the element's `<title>`).
const MAX_LABEL: usize = 32;

/// Largest graph drawn: a bigger one gets a panel that says so (a picture
/// of thousands of vertices helps nobody, and its layout and file would
/// grow without bound).
pub const MAX_DRAWN_VERTICES: usize = 1500;
pub const MAX_DRAWN_EDGES: usize = 5000;

/// Colours (the browser test looks for the fills).
pub const LINK_FILL: &str = "#fde68a";
pub const TREE_FILL: &str = "#dbeafe";
const LINK_STROKE: &str = "#92400e";
const GROUND_FILL: &str = "#e5e7eb";
pub const IDLER_FILL: &str = "#bbf7d0";
const IDLER_STROKE: &str = "#166534";
const TRANSFER: &str = "#7c3aed";
const THIN: &str = "#475569";
const DOUBLE: &str = "#1d4ed8";
const HEAVY: &str = "#b91c1c";
const TREE_STROKE: &str = "#1e3a8a";

/// Where a panel's drawing starts, below its title block.
const TOP: f64 = 62.0;

pub use crate::xml::escape::escape_markup as esc;

/// A label as drawn: at most [`MAX_LABEL`] characters.
fn short(s: &str) -> String {
    if s.chars().count() <= MAX_LABEL {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(MAX_LABEL - 1).collect();
        t.push('…');
        t
    }
}

/// Estimated width of `s` at font size `fs` (DejaVu Sans averages ~0.6 em).
fn text_width(s: &str, fs: f64) -> f64 {
    s.chars().count() as f64 * fs * 0.62
}

/// A coordinate: one decimal, no trailing `.0`, `0` for −0 and non-finite.
fn f(x: f64) -> String {
    let r = (x * 10.0).round() / 10.0;
    if r == 0.0 || !r.is_finite() {
        "0".into()
    } else if r.fract() == 0.0 {
        format!("{r:.0}")
    } else {
        format!("{r:.1}")
    }
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// One drawing with its size; `body` is SVG content in its own coordinates.
#[derive(Debug, Clone)]
pub struct Panel {
    /// `mechanism-graph` or `kinematic-tree`.
    pub id: &'static str,
    pub title: String,
    pub width: f64,
    pub height: f64,
    pub body: String,
}

impl Panel {
    /// The panel as an `<svg>` element of its own (for inline HTML).
    pub fn to_svg_element(&self) -> String {
        let (w, h) = (f(self.width), f(self.height));
        El::new("svg")
            .attr("xmlns", "http://www.w3.org/2000/svg")
            .attr("id", self.id)
            .attr("class", "picture")
            .attr("width", w.clone())
            .attr("height", h.clone())
            .attr("viewBox", format!("0 0 {w} {h}"))
            .attr("font-family", FONT)
            .attr("role", "img")
            .attr("aria-label", self.title.clone())
            .child(El::new("title").text(self.title.clone()))
            .child(background(&w, &h))
            .raw(self.body.clone())
            .render_flat()
    }
}

/// The white rectangle behind a picture.
fn background(w: &str, h: &str) -> El {
    El::new("rect")
        .attr("class", "background")
        .attr("width", w)
        .attr("height", h)
        .attr("fill", "#ffffff")
}

/// A standalone SVG file: the panels side by side.
pub fn document(title: &str, panels: &[Panel]) -> String {
    const GAP: f64 = 24.0;
    let width =
        panels.iter().map(|p| p.width).sum::<f64>() + GAP * panels.len().saturating_sub(1) as f64;
    let height = panels.iter().map(|p| p.height).fold(0.0, f64::max);
    let (w, h) = (f(width), f(height));
    let mut svg = El::new("svg")
        .attr("xmlns", "http://www.w3.org/2000/svg")
        .attr("width", w.clone())
        .attr("height", h.clone())
        .attr("viewBox", format!("0 0 {w} {h}"))
        .attr("font-family", FONT)
        .child(El::new("title").text(title))
        .child(background(&w, &h));
    let mut x = 0.0;
    for (k, p) in panels.iter().enumerate() {
        if k > 0 {
            let sx = f(x - GAP / 2.0);
            svg.push(
                El::new("line")
                    .attr("class", "separator")
                    .attr("x1", sx.clone())
                    .attr("y1", "12")
                    .attr("x2", sx)
                    .attr("y2", f(height - 12.0))
                    .attr("stroke", "#d1d5db"),
            );
        }
        svg.push(
            El::group("g")
                .attr("id", p.id)
                .attr("transform", format!("translate({},0)", f(x)))
                .raw(p.body.clone()),
        );
        x += p.width + GAP;
    }
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{}",
        svg.render_flat()
    )
}

// ---- shared drawing -------------------------------------------------------

/// A `<text>` at (x, y) of size `fs`, anchored `anchor`; add its content.
fn text_at(x: f64, y: f64, fs: f64, anchor: &str) -> El {
    El::new("text")
        .attr("x", f(x))
        .attr("y", f(y))
        .attr("font-size", f(fs))
        .attr("text-anchor", anchor)
}

/// A line of text starting at (x, y) with extra attributes.
fn plain_text(x: f64, y: f64, fs: f64, extra: &[(&'static str, &str)], text: &str) -> El {
    let mut el = text_at(x, y, fs, "start");
    for &(k, v) in extra {
        el.set(k, v);
    }
    el.text(text)
}

/// A legend sample: the drawing at (x, y), 44 wide and 16 high.
type Sample = Box<dyn Fn(f64, f64) -> Vec<El>>;

/// The legend below a panel's drawing at `top`; its width and height.
fn legend(top: f64, items: Vec<(Sample, String)>) -> (El, f64, f64) {
    const ROW: f64 = 22.0;
    let grey = [("fill", "#374151")];
    let mut g = El::group("g").attr("class", "legend").child(plain_text(
        24.0,
        top + 4.0,
        12.0,
        &[("font-weight", "bold"), ("fill", "#374151")],
        "Legend",
    ));
    let mut width: f64 = 0.0;
    let mut y = top + 16.0;
    for (sample, text) in &items {
        g = g
            .children(sample(24.0, y))
            .child(plain_text(80.0, y + 12.0, 12.0, &grey, text));
        width = width.max(80.0 + text_width(text, 12.0) + 24.0);
        y += ROW;
    }
    (g, width, y - top)
}

/// A legend sample line of `stroke`, `width` wide, with extra attributes.
fn line_sample(
    stroke: &'static str,
    width: f64,
    extra: &'static [(&'static str, &'static str)],
) -> Sample {
    Box::new(move |x, y| vec![line(x, y, stroke, width, extra)])
}

fn line(x: f64, y: f64, stroke: &str, width: f64, extra: &[(&'static str, &str)]) -> El {
    let mut el = El::new("line")
        .attr("x1", f(x))
        .attr("y1", f(y + 8.0))
        .attr("x2", f(x + 44.0))
        .attr("y2", f(y + 8.0))
        .attr("stroke", stroke)
        .attr("stroke-width", f(width));
    for &(k, v) in extra {
        el.set(k, v);
    }
    el
}

/// A panel's title and subtitle.
fn title_block(title: &str, subtitle: &str) -> [El; 2] {
    [
        plain_text(
            24.0,
            30.0,
            17.0,
            &[("font-weight", "bold"), ("fill", "#111827")],
            title,
        ),
        plain_text(24.0, 50.0, 12.0, &[("fill", "#6b7280")], subtitle),
    ]
}

/// The SVG text of `els`, one after the other.
fn render_all<'e>(els: impl IntoIterator<Item = &'e El>) -> String {
    let mut out = String::new();
    for e in els {
        out.push_str(&e.render_flat());
    }
    out
}

/// A panel that only says why there is no drawing.
fn too_large(id: &'static str, title: String, what: &str) -> Panel {
    let note = format!(
        "Too large to draw legibly (more than {MAX_DRAWN_VERTICES} vertices or {MAX_DRAWN_EDGES} edges); capstan analyze --format json lists them all."
    );
    let [t, s] = title_block(&title, what);
    let n = plain_text(24.0, TOP + 20.0, 13.0, &[("fill", "#b91c1c")], &note);
    Panel {
        id,
        width: text_width(&note, 13.0).max(text_width(&title, 17.0)) + 48.0,
        height: TOP + 44.0,
        title,
        body: render_all([&t, &s, &n]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup_and_control_characters() {
        assert_eq!(esc("<&\"'>"), "&lt;&amp;&quot;&#39;&gt;");
        assert_eq!(esc("a\u{1}b\nc"), "a\u{FFFD}b c");
    }

    #[test]
    fn numbers_are_short_and_stable() {
        assert_eq!(f(1.0), "1");
        assert_eq!(f(-0.04), "0");
        assert_eq!(f(2.25), "2.3");
        assert_eq!(f(f64::NAN), "0");
    }

    #[test]
    fn long_labels_are_cut() {
        let l = "x".repeat(100);
        assert_eq!(short(&l).chars().count(), MAX_LABEL);
    }

    #[test]
    fn huge_graphs_get_a_note_instead_of_a_drawing() {
        let t = Tree {
            links: (0..=MAX_DRAWN_VERTICES).map(|k| format!("l{k}")).collect(),
            joints: Vec::new(),
        };
        let p = tree_panel("big", &t);
        assert!(p.body.contains("Too large") && !p.body.contains("class=\"vertex"));
    }

    #[test]
    fn empty_inputs_draw_empty_panels() {
        let p = mechanism_panel("r", &GraphItems::default());
        assert!(p.width > 0.0 && !p.body.contains("class=\"vertex"));
        let t = tree_panel("r", &Tree::default());
        assert!(t.height > 0.0);
    }
}
