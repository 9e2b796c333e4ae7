//! Pictures without Graphviz: the mechanism graph (Tsai & Lee §3c, as in
//! their Figs. 3 and 5b) and the kinematic tree as SVG, laid out by
//! [`super::layout`].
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
//! All text goes through [`esc`]. Coordinates are written with one
//! decimal, so the output is deterministic.

use super::analysis::{CircuitItem, EdgeItem, GraphSection, PairKind, VertexItem, VertexKind};
use super::layout::{self, Graph, Placed, Spacing};
use crate::model::Robot;
use std::collections::BTreeMap;
use std::fmt::Write as _;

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

/// The kinematic tree of a robot: links and the joints between them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tree {
    pub links: Vec<String>,
    pub joints: Vec<TreeJoint>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct TreeJoint {
    pub name: String,
    /// `revolute`, `prismatic`, … or `?` when the type was bad.
    pub kind: String,
    /// Indices into [`Tree::links`].
    pub parent: usize,
    pub child: usize,
}

impl Tree {
    /// Links in document order; joints whose parent and child both resolved.
    pub fn of(robot: &Robot) -> Tree {
        let links = robot.links.values().map(|l| l.name.value.clone()).collect();
        let joints = robot
            .joints
            .values()
            .filter_map(|j| {
                Some(TreeJoint {
                    name: j.name.value.clone(),
                    kind: j.kind.map_or("?", |k| k.as_str()).to_string(),
                    parent: j.parent?.index(),
                    child: j.child?.index(),
                })
            })
            .collect();
        Tree { links, joints }
    }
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
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"{id}\" class=\"picture\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"{FONT}\" role=\"img\" aria-label=\"{t}\">\n<title>{t}</title>\n<rect class=\"background\" width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n{body}</svg>\n",
            id = self.id,
            w = f(self.width),
            h = f(self.height),
            t = esc(&self.title),
            body = self.body
        )
    }
}

/// A standalone SVG file: the panels side by side.
pub fn document(title: &str, panels: &[Panel]) -> String {
    const GAP: f64 = 24.0;
    let width =
        panels.iter().map(|p| p.width).sum::<f64>() + GAP * panels.len().saturating_sub(1) as f64;
    let height = panels.iter().map(|p| p.height).fold(0.0, f64::max);
    let mut out = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"{FONT}\">\n<title>{t}</title>\n<rect class=\"background\" width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n",
        w = f(width),
        h = f(height),
        t = esc(title)
    );
    let mut x = 0.0;
    for (k, p) in panels.iter().enumerate() {
        if k > 0 {
            let _ = writeln!(
                out,
                "<line class=\"separator\" x1=\"{x}\" y1=\"12\" x2=\"{x}\" y2=\"{y}\" stroke=\"#d1d5db\"/>",
                x = f(x - GAP / 2.0),
                y = f(height - 12.0)
            );
        }
        let _ = writeln!(
            out,
            "<g id=\"{}\" transform=\"translate({},0)\">",
            p.id,
            f(x)
        );
        out.push_str(&p.body);
        out.push_str("</g>\n");
        x += p.width + GAP;
    }
    out.push_str("</svg>\n");
    out
}

// ---- shared drawing -------------------------------------------------------

/// A node box for collision tests: centre and half sizes.
#[derive(Clone, Copy)]
struct Boxed {
    cx: f64,
    cy: f64,
    hw: f64,
    hh: f64,
}

impl Boxed {
    fn overlaps(&self, o: &Boxed) -> bool {
        (self.cx - o.cx).abs() < self.hw + o.hw && (self.cy - o.cy).abs() < self.hh + o.hh
    }
    fn contains(&self, x: f64, y: f64, pad: f64) -> bool {
        (x - self.cx).abs() < self.hw + pad && (y - self.cy).abs() < self.hh + pad
    }
}

/// An edge's route: a straight line or a quadratic Bézier.
#[derive(Clone, Copy)]
struct Route {
    a: (f64, f64),
    c: (f64, f64),
    b: (f64, f64),
    curved: bool,
}

impl Route {
    fn at(&self, t: f64) -> (f64, f64) {
        let u = 1.0 - t;
        (
            u * u * self.a.0 + 2.0 * u * t * self.c.0 + t * t * self.b.0,
            u * u * self.a.1 + 2.0 * u * t * self.c.1 + t * t * self.b.1,
        )
    }
    fn d(&self) -> String {
        if self.curved {
            format!(
                "M{} {} Q{} {} {} {}",
                f(self.a.0),
                f(self.a.1),
                f(self.c.0),
                f(self.c.1),
                f(self.b.0),
                f(self.b.1)
            )
        } else {
            format!(
                "M{} {} L{} {}",
                f(self.a.0),
                f(self.a.1),
                f(self.b.0),
                f(self.b.1)
            )
        }
    }
}

/// Offsets (control-point distances from the chord) tried for each edge.
const BOWS: [f64; 13] = [
    0.0, 44.0, -44.0, 88.0, -88.0, 132.0, -132.0, 176.0, -176.0, 230.0, -230.0, 300.0, -300.0,
];
/// Above this many node–edge tests the router stops avoiding nodes.
const ROUTE_BUDGET: usize = 4_000_000;

/// Routes for edges `(u, v)` between node boxes: straight when clear,
/// otherwise bowed (the first offset whose curve misses every other node);
/// parallel edges between one pair get distinct offsets.
fn route_edges(edges: &[(usize, usize)], boxes: &[Boxed]) -> Vec<Route> {
    let avoid = edges.len().saturating_mul(boxes.len()).saturating_mul(12) <= ROUTE_BUDGET;
    let mut used: BTreeMap<(usize, usize), Vec<f64>> = BTreeMap::new();
    let mut out = Vec::with_capacity(edges.len());
    for &(u, v) in edges {
        let (lo, hi) = (u.min(v), u.max(v));
        let (Some(pl), Some(ph)) = (boxes.get(lo), boxes.get(hi)) else {
            out.push(Route {
                a: (0.0, 0.0),
                c: (0.0, 0.0),
                b: (0.0, 0.0),
                curved: false,
            });
            continue;
        };
        let (a, b) = ((pl.cx, pl.cy), (ph.cx, ph.cy));
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt().max(1e-9);
        let normal = (-dy / len, dx / len);
        let mid = ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
        let taken = used.entry((lo, hi)).or_default();
        let make = |bow: f64| Route {
            a,
            c: (mid.0 + normal.0 * bow, mid.1 + normal.1 * bow),
            b,
            curved: bow != 0.0,
        };
        let clear = |r: &Route| {
            !avoid
                || (1..12).all(|k| {
                    let (x, y) = r.at(k as f64 / 12.0);
                    boxes
                        .iter()
                        .enumerate()
                        .all(|(i, bx)| i == lo || i == hi || !bx.contains(x, y, 6.0))
                })
        };
        let free = |bow: f64| taken.iter().all(|t| (t - bow).abs() > 30.0);
        let bow = BOWS
            .iter()
            .copied()
            .find(|&bw| free(bw) && clear(&make(bw)))
            .or_else(|| BOWS.iter().copied().find(|&bw| free(bw)))
            .unwrap_or(BOWS.last().copied().unwrap_or(0.0) + 40.0 * taken.len() as f64);
        taken.push(bow);
        // Keep the orientation of the edge as given (from u to v).
        let mut r = make(bow);
        if u != lo {
            std::mem::swap(&mut r.a, &mut r.b);
        }
        out.push(r);
    }
    out
}

/// Greedy label placement along a route: the first spot (midpoint first)
/// that overlaps no node and no earlier label.
struct Labels {
    placed: Vec<Boxed>,
    check: bool,
}

impl Labels {
    fn new(count: usize) -> Labels {
        Labels {
            placed: Vec::new(),
            check: count <= 3000,
        }
    }

    fn place(&mut self, r: &Route, w: f64, h: f64, nodes: &[Boxed]) -> (f64, f64) {
        const TS: [f64; 9] = [0.5, 0.4, 0.6, 0.3, 0.7, 0.22, 0.78, 0.15, 0.85];
        let mut first = None;
        for &t in &TS {
            let (x, y) = r.at(t);
            let bx = Boxed {
                cx: x,
                cy: y,
                hw: w / 2.0 + 5.0,
                hh: h / 2.0 + 1.5,
            };
            first.get_or_insert(bx);
            if !self.check
                || (nodes.iter().all(|n| !n.overlaps(&bx))
                    && self.placed.iter().all(|p| !p.overlaps(&bx)))
            {
                self.placed.push(bx);
                return (x, y);
            }
        }
        match first {
            Some(bx) => {
                self.placed.push(bx);
                (bx.cx, bx.cy)
            }
            None => r.at(0.5),
        }
    }
}

/// `<text>` with a white halo, centred on (x, y).
fn halo_text(out: &mut String, x: f64, y: f64, fs: f64, fill: &str, text: &str) {
    let _ = writeln!(
        out,
        "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"{fill}\" stroke=\"#ffffff\" stroke-width=\"4\" stroke-linejoin=\"round\" paint-order=\"stroke\">{}</text>",
        f(x),
        f(y),
        f(fs),
        esc(text)
    );
}

fn plain_text(out: &mut String, x: f64, y: f64, fs: f64, anchor: &str, extra: &str, text: &str) {
    let _ = writeln!(
        out,
        "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{anchor}\"{extra}>{}</text>",
        f(x),
        f(y),
        f(fs),
        esc(text)
    );
}

/// A legend: (sample drawing at (x, y) of height 16, width 44, text).
type Sample = Box<dyn Fn(f64, f64) -> String>;

fn legend(out: &mut String, top: f64, items: Vec<(Sample, String)>) -> (f64, f64) {
    const ROW: f64 = 22.0;
    let _ = writeln!(out, "<g class=\"legend\">");
    plain_text(
        out,
        24.0,
        top + 4.0,
        12.0,
        "start",
        " font-weight=\"bold\" fill=\"#374151\"",
        "Legend",
    );
    let mut width: f64 = 0.0;
    let mut y = top + 16.0;
    for (sample, text) in &items {
        out.push_str(&sample(24.0, y));
        plain_text(
            out,
            80.0,
            y + 12.0,
            12.0,
            "start",
            " fill=\"#374151\"",
            text,
        );
        width = width.max(80.0 + text_width(text, 12.0) + 24.0);
        y += ROW;
    }
    out.push_str("</g>\n");
    (width, y - top)
}

fn line_sample(stroke: &'static str, width: f64, extra: &'static str) -> Sample {
    Box::new(move |x, y| {
        format!(
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{stroke}\" stroke-width=\"{}\"{extra}/>\n",
            f(x),
            f(y + 8.0),
            f(x + 44.0),
            f(y + 8.0),
            f(width)
        )
    })
}

fn title_block(out: &mut String, title: &str, subtitle: &str) {
    plain_text(
        out,
        24.0,
        30.0,
        17.0,
        "start",
        " font-weight=\"bold\" fill=\"#111827\"",
        title,
    );
    plain_text(
        out,
        24.0,
        50.0,
        12.0,
        "start",
        " fill=\"#6b7280\"",
        subtitle,
    );
}

const TOP: f64 = 62.0;

// ---- the mechanism graph --------------------------------------------------

/// The graph section's items, collected to be laid out.
#[derive(Debug, Clone, Default)]
pub struct GraphItems {
    pub vertices: Vec<VertexItem>,
    pub edges: Vec<EdgeItem>,
    pub circuits: Vec<CircuitItem>,
    /// The paper's F = n − 1 − p.
    pub paper_f: Option<i64>,
}

impl GraphItems {
    /// Every item of `g`.
    pub fn of(g: GraphSection<'_>) -> GraphItems {
        GraphItems {
            vertices: g.vertices().collect(),
            edges: g.edges().collect(),
            circuits: g.circuits().collect(),
            paper_f: Some(g.paper_f()),
        }
    }
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// A panel that only says why there is no drawing.
fn too_large(id: &'static str, title: String, what: &str) -> Panel {
    let mut out = String::new();
    title_block(&mut out, &title, what);
    let note = format!(
        "Too large to draw legibly (more than {MAX_DRAWN_VERTICES} vertices or {MAX_DRAWN_EDGES} edges); capstan analyze --format json lists them all."
    );
    plain_text(
        &mut out,
        24.0,
        TOP + 20.0,
        13.0,
        "start",
        " fill=\"#b91c1c\"",
        &note,
    );
    Panel {
        id,
        width: text_width(&note, 13.0).max(text_width(&title, 17.0)) + 48.0,
        height: TOP + 44.0,
        title,
        body: out,
    }
}

/// The note drawn instead of a mechanism graph too large to lay out, or
/// `None` when it can be drawn.
fn oversized(robot: &str, vertices: usize, edges: usize) -> Option<Panel> {
    (vertices > MAX_DRAWN_VERTICES || edges > MAX_DRAWN_EDGES).then(|| {
        too_large(
            "mechanism-graph",
            format!("Mechanism graph — {}", short(robot)),
            &format!(
                "{}, {}",
                plural(vertices, "vertex", "vertices"),
                plural(edges, "edge", "edges")
            ),
        )
    })
}

/// [`mechanism_panel`] of a graph section, whose items are collected only
/// when it is small enough to draw.
pub fn mechanism_panel_of(robot: &str, g: GraphSection<'_>) -> Panel {
    let (vertices, edges) = g.counts();
    oversized(robot, vertices, edges).unwrap_or_else(|| mechanism_panel(robot, &GraphItems::of(g)))
}

/// The mechanism graph of an analysis.
pub fn mechanism_panel(robot: &str, g: &GraphItems) -> Panel {
    let vertices = &g.vertices;
    if let Some(p) = oversized(robot, vertices.len(), g.edges.len()) {
        return p;
    }
    let mut index: BTreeMap<&str, usize> = BTreeMap::new();
    for (i, v) in vertices.iter().enumerate() {
        index.entry(v.name.as_str()).or_insert(i);
    }
    let transfer: Vec<&str> = g
        .circuits
        .iter()
        .filter_map(|c| c.transfer_vertex.as_deref())
        .collect();
    struct E<'a> {
        from: usize,
        to: usize,
        kind: &'a str,
        label: String,
        title: String,
    }
    let edges: Vec<E<'_>> = g
        .edges
        .iter()
        .filter_map(|e| {
            let from = *index.get(e.from())?;
            let to = *index.get(e.to())?;
            let (kind, label, title) = match e {
                EdgeItem::Thin(t) => (
                    "thin",
                    t.axis.clone(),
                    format!("turning pair {} — {} on axis {}", t.from, t.to, t.axis),
                ),
                EdgeItem::Pair(p) => {
                    let routing = match p.kind {
                        PairKind::Double => "parallel",
                        PairKind::Heavy => "cross",
                    };
                    (
                        p.kind.as_str(),
                        p.pulleys.join("–"),
                        format!(
                            "{routing}-type pulley pair {} on axes {}, carrier {}; tendons {}",
                            p.pulleys.join(", "),
                            p.axes.join(", "),
                            p.carrier,
                            p.tendons.join(", ")
                        ),
                    )
                }
            };
            Some(E {
                from,
                to,
                kind,
                label,
                title,
            })
        })
        .collect();
    // Sizes: ellipses for links, boxes for idlers.
    let sizes: Vec<(f64, f64)> = vertices
        .iter()
        .map(|v| {
            let tw = text_width(&short(&v.name), FS);
            let ring = if transfer.contains(&v.name.as_str()) {
                10.0
            } else {
                0.0
            };
            if v.kind == VertexKind::Idler {
                ((tw + 20.0).max(44.0) + ring, 32.0 + ring)
            } else {
                ((tw + 28.0).max(48.0) + ring, 40.0 + ring)
            }
        })
        .collect();
    let lg = Graph {
        sizes: sizes.clone(),
        tree: edges
            .iter()
            .filter(|e| e.kind == "thin")
            .map(|e| (e.from, e.to))
            .collect(),
        extra: edges
            .iter()
            .filter(|e| e.kind != "thin")
            .map(|e| (e.from, e.to))
            .collect(),
    };
    let sp = Spacing::default();
    let p = layout::layout(&lg, &sp);
    let mut out = String::new();
    let nf = g.circuits.len();
    let mut subtitle = format!(
        "{}, {}, {}",
        plural(vertices.len(), "vertex", "vertices"),
        plural(edges.len(), "edge", "edges"),
        plural(nf, "f-circuit", "f-circuits")
    );
    if let Some(fv) = g.paper_f {
        let _ = write!(subtitle, "; F = {fv}");
    }
    title_block(
        &mut out,
        &format!("Mechanism graph — {}", short(robot)),
        &subtitle,
    );
    let boxes = node_boxes(&p, &sizes, TOP);
    let pairs: Vec<(usize, usize)> = edges.iter().map(|e| (e.from, e.to)).collect();
    let routes = route_edges(&pairs, &boxes);
    // Edges first, so vertices cover their ends; labels last, over everything.
    let mut labels = String::new();
    let mut placer = Labels::new(edges.len());
    let _ = writeln!(out, "<g class=\"edges\">");
    for (e, r) in edges.iter().zip(&routes) {
        let kind = match e.kind {
            "double" | "heavy" => e.kind,
            _ => "thin",
        };
        let _ = writeln!(
            out,
            "<g class=\"edge {kind}\" data-from=\"{}\" data-to=\"{}\"><title>{}</title>",
            esc(vertices.get(e.from).map_or("", |v| v.name.as_str())),
            esc(vertices.get(e.to).map_or("", |v| v.name.as_str())),
            esc(&e.title)
        );
        let d = r.d();
        let colour = match kind {
            "double" => {
                let _ = writeln!(
                    out,
                    "<path d=\"{d}\" fill=\"none\" stroke=\"{DOUBLE}\" stroke-width=\"6.5\"/>\n<path d=\"{d}\" fill=\"none\" stroke=\"#ffffff\" stroke-width=\"2.5\"/>"
                );
                DOUBLE
            }
            "heavy" => {
                let _ = writeln!(
                    out,
                    "<path d=\"{d}\" fill=\"none\" stroke=\"{HEAVY}\" stroke-width=\"5\" stroke-linecap=\"round\"/>"
                );
                HEAVY
            }
            _ => {
                let _ = writeln!(
                    out,
                    "<path d=\"{d}\" fill=\"none\" stroke=\"{THIN}\" stroke-width=\"1.6\"/>"
                );
                THIN
            }
        };
        out.push_str("</g>\n");
        let text = short(&e.label);
        if !text.is_empty() {
            let (x, y) = placer.place(r, text_width(&text, LABEL_FS), LABEL_FS + 4.0, &boxes);
            halo_text(&mut labels, x, y, LABEL_FS, colour, &text);
        }
    }
    out.push_str("</g>\n<g class=\"vertices\">\n");
    for (i, v) in vertices.iter().enumerate() {
        let name = v.name.as_str();
        let Some(b) = boxes.get(i) else { continue };
        let idler = v.kind == VertexKind::Idler;
        let is_transfer = transfer.contains(&name);
        let ground = !idler && p.layer.get(i) == Some(&0);
        let mut classes = vec![if idler { "idler" } else { "link" }];
        if is_transfer {
            classes.push("transfer");
        }
        if ground {
            classes.push("ground");
        }
        let mut what = if idler { "idler pulley" } else { "link" }.to_string();
        if ground {
            what.push_str(" (ground)");
        }
        if is_transfer {
            what.push_str(", transfer vertex");
        }
        let _ = writeln!(
            out,
            "<g class=\"vertex {}\" data-name=\"{}\"><title>{} {}</title>",
            classes.join(" "),
            esc(name),
            esc(&what),
            esc(name)
        );
        let ring = if is_transfer { 5.0 } else { 0.0 };
        let (hw, hh) = (b.hw - ring, b.hh - ring);
        if idler {
            if is_transfer {
                let _ = writeln!(
                    out,
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"6\" fill=\"none\" stroke=\"{TRANSFER}\" stroke-width=\"2\"/>",
                    f(b.cx - b.hw),
                    f(b.cy - b.hh),
                    f(2.0 * b.hw),
                    f(2.0 * b.hh)
                );
            }
            let _ = writeln!(
                out,
                "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"3\" fill=\"{IDLER_FILL}\" stroke=\"{IDLER_STROKE}\" stroke-width=\"1.5\"/>",
                f(b.cx - hw),
                f(b.cy - hh),
                f(2.0 * hw),
                f(2.0 * hh)
            );
        } else {
            if is_transfer {
                let _ = writeln!(
                    out,
                    "<ellipse cx=\"{}\" cy=\"{}\" rx=\"{}\" ry=\"{}\" fill=\"none\" stroke=\"{TRANSFER}\" stroke-width=\"2\"/>",
                    f(b.cx),
                    f(b.cy),
                    f(b.hw),
                    f(b.hh)
                );
            }
            let fill = if ground { GROUND_FILL } else { LINK_FILL };
            let _ = writeln!(
                out,
                "<ellipse cx=\"{}\" cy=\"{}\" rx=\"{}\" ry=\"{}\" fill=\"{fill}\" stroke=\"{LINK_STROKE}\" stroke-width=\"1.5\"/>",
                f(b.cx),
                f(b.cy),
                f(hw),
                f(hh)
            );
        }
        let _ = writeln!(
            out,
            "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"#111827\">{}</text>\n</g>",
            f(b.cx),
            f(b.cy),
            f(FS),
            esc(&short(name))
        );
    }
    out.push_str("</g>\n<g class=\"labels\">\n");
    out.push_str(&labels);
    out.push_str("</g>\n");
    let top = TOP + p.height + 8.0;
    let items: Vec<(Sample, String)> = vec![
        (
            line_sample(THIN, 1.6, ""),
            "thin edge: turning pair, labelled with its joint axis".into(),
        ),
        (
            Box::new(|x, y| {
                format!(
                    "{}{}",
                    line_sample(DOUBLE, 6.5, "")(x, y),
                    line_sample("#ffffff", 2.5, "")(x, y)
                )
            }),
            "double line: parallel-type pulley pair (its two pulleys)".into(),
        ),
        (
            line_sample(HEAVY, 5.0, " stroke-linecap=\"round\""),
            "heavy line: cross-type pulley pair (its two pulleys)".into(),
        ),
        (
            Box::new(|x, y| {
                format!(
                    "<ellipse cx=\"{}\" cy=\"{}\" rx=\"14\" ry=\"8\" fill=\"{LINK_FILL}\" stroke=\"{LINK_STROKE}\" stroke-width=\"1.5\"/>\n<ellipse cx=\"{}\" cy=\"{}\" rx=\"8\" ry=\"6\" fill=\"{GROUND_FILL}\" stroke=\"{LINK_STROKE}\" stroke-width=\"1.5\"/>\n",
                    f(x + 12.0),
                    f(y + 8.0),
                    f(x + 36.0),
                    f(y + 8.0)
                )
            }),
            "link (grey: the ground link, at the top)".into(),
        ),
        (
            Box::new(|x, y| {
                format!(
                    "<rect x=\"{}\" y=\"{}\" width=\"28\" height=\"14\" rx=\"3\" fill=\"{IDLER_FILL}\" stroke=\"{IDLER_STROKE}\" stroke-width=\"1.5\"/>\n",
                    f(x + 8.0),
                    f(y + 1.0)
                )
            }),
            "box: idler pulley (turns freely on its axis)".into(),
        ),
        (
            Box::new(|x, y| {
                format!(
                    "<ellipse cx=\"{}\" cy=\"{}\" rx=\"17\" ry=\"10\" fill=\"none\" stroke=\"{TRANSFER}\" stroke-width=\"2\"/>\n<ellipse cx=\"{}\" cy=\"{}\" rx=\"12\" ry=\"6\" fill=\"{LINK_FILL}\" stroke=\"{LINK_STROKE}\" stroke-width=\"1.5\"/>\n",
                    f(x + 22.0),
                    f(y + 8.0),
                    f(x + 22.0),
                    f(y + 8.0)
                )
            }),
            "violet ring: transfer vertex of an f-circuit".into(),
        ),
    ];
    let (lw, lh) = legend(&mut out, top, items);
    let title_w = text_width(&format!("Mechanism graph — {}", short(robot)), 17.0) + 48.0;
    Panel {
        id: "mechanism-graph",
        title: format!("Mechanism graph of {robot}"),
        width: p
            .width
            .max(lw)
            .max(title_w)
            .max(text_width(&subtitle, 12.0) + 48.0),
        height: top + lh + 12.0,
        body: out,
    }
}

fn node_boxes(p: &Placed, sizes: &[(f64, f64)], top: f64) -> Vec<Boxed> {
    sizes
        .iter()
        .enumerate()
        .map(|(i, &(w, h))| Boxed {
            cx: p.x.get(i).copied().unwrap_or(0.0),
            cy: p.y.get(i).copied().unwrap_or(0.0) + top,
            hw: w / 2.0,
            hh: h / 2.0,
        })
        .collect()
}

// ---- the kinematic tree ---------------------------------------------------

fn joint_style(kind: &str) -> (&'static str, &'static str, f64) {
    match kind {
        "revolute" | "continuous" => (TREE_STROKE, "", 1.8),
        "prismatic" => (TREE_STROKE, " stroke-dasharray=\"7 4\"", 1.8),
        "fixed" => ("#6b7280", " stroke-dasharray=\"2 3\"", 1.6),
        _ => ("#6b7280", " stroke-dasharray=\"9 3 2 3\"", 1.6),
    }
}

/// The kinematic tree: links as boxes, joints as edges parent → child.
pub fn tree_panel(robot: &str, t: &Tree) -> Panel {
    let n = t.links.len();
    if n > MAX_DRAWN_VERTICES || t.joints.len() > MAX_DRAWN_EDGES {
        return too_large(
            "kinematic-tree",
            format!("Kinematic tree — {}", short(robot)),
            &format!(
                "{}, {}",
                plural(n, "link", "links"),
                plural(t.joints.len(), "joint", "joints")
            ),
        );
    }
    let joints: Vec<&TreeJoint> = t
        .joints
        .iter()
        .filter(|j| j.parent < n && j.child < n)
        .collect();
    let sizes: Vec<(f64, f64)> = t
        .links
        .iter()
        .map(|l| ((text_width(&short(l), FS) + 24.0).max(56.0), 32.0))
        .collect();
    let lg = Graph {
        sizes: sizes.clone(),
        tree: joints.iter().map(|j| (j.parent, j.child)).collect(),
        extra: Vec::new(),
    };
    let p = layout::layout(&lg, &Spacing::default());
    let mut out = String::new();
    let subtitle = format!(
        "{}, {}",
        plural(n, "link", "links"),
        plural(joints.len(), "joint", "joints")
    );
    title_block(
        &mut out,
        &format!("Kinematic tree — {}", short(robot)),
        &subtitle,
    );
    let boxes = node_boxes(&p, &sizes, TOP);
    let pairs: Vec<(usize, usize)> = joints.iter().map(|j| (j.parent, j.child)).collect();
    let routes = route_edges(&pairs, &boxes);
    let mut labels = String::new();
    let mut placer = Labels::new(joints.len());
    out.push_str("<g class=\"edges\">\n");
    for (j, r) in joints.iter().zip(&routes) {
        let (stroke, dash, w) = joint_style(&j.kind);
        let parent = t.links.get(j.parent).map_or("", String::as_str);
        let child = t.links.get(j.child).map_or("", String::as_str);
        let _ = writeln!(
            out,
            "<g class=\"edge joint {}\" data-name=\"{}\"><title>{} joint {}: {} → {}</title>\n<path d=\"{}\" fill=\"none\" stroke=\"{stroke}\" stroke-width=\"{}\"{dash}/>\n</g>",
            esc(&j.kind),
            esc(&j.name),
            esc(&j.kind),
            esc(&j.name),
            esc(parent),
            esc(child),
            r.d(),
            f(w)
        );
        let text = format!("{} · {}", short(&j.name), j.kind);
        let (x, y) = placer.place(r, text_width(&text, LABEL_FS), LABEL_FS + 4.0, &boxes);
        halo_text(&mut labels, x, y, LABEL_FS, "#1f2937", &text);
    }
    out.push_str("</g>\n<g class=\"vertices\">\n");
    for (i, l) in t.links.iter().enumerate() {
        let Some(b) = boxes.get(i) else { continue };
        let root = p.layer.get(i) == Some(&0);
        let _ = writeln!(
            out,
            "<g class=\"vertex link{}\" data-name=\"{}\"><title>link {}</title>\n<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"8\" fill=\"{}\" stroke=\"{TREE_STROKE}\" stroke-width=\"1.5\"/>\n<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"#111827\">{}</text>\n</g>",
            if root { " root" } else { "" },
            esc(l),
            esc(l),
            f(b.cx - b.hw),
            f(b.cy - b.hh),
            f(2.0 * b.hw),
            f(2.0 * b.hh),
            if root { GROUND_FILL } else { TREE_FILL },
            f(b.cx),
            f(b.cy),
            f(FS),
            esc(&short(l))
        );
    }
    out.push_str("</g>\n<g class=\"labels\">\n");
    out.push_str(&labels);
    out.push_str("</g>\n");
    let top = TOP + p.height + 8.0;
    let mut kinds: Vec<&str> = joints.iter().map(|j| j.kind.as_str()).collect();
    kinds.sort_unstable();
    kinds.dedup();
    let mut items: Vec<(Sample, String)> = vec![(
        Box::new(|x, y| {
            format!(
                "<rect x=\"{}\" y=\"{}\" width=\"30\" height=\"14\" rx=\"5\" fill=\"{TREE_FILL}\" stroke=\"{TREE_STROKE}\" stroke-width=\"1.5\"/>\n",
                f(x + 7.0),
                f(y + 1.0)
            )
        }),
        "link (grey: a root)".into(),
    )];
    let mut described: Vec<&str> = Vec::new();
    for k in kinds {
        let (stroke, dash, w) = joint_style(k);
        let text = match k {
            "revolute" | "continuous" => "revolute / continuous joint (name · type)",
            "prismatic" => "prismatic joint",
            "fixed" => "fixed joint",
            _ => "floating / planar / unknown joint",
        };
        if described.contains(&text) {
            continue;
        }
        described.push(text);
        items.push((line_sample(stroke, w, dash), text.into()));
    }
    let (lw, lh) = legend(&mut out, top, items);
    let title_w = text_width(&format!("Kinematic tree — {}", short(robot)), 17.0) + 48.0;
    Panel {
        id: "kinematic-tree",
        title: format!("Kinematic tree of {robot}"),
        width: p.width.max(lw).max(title_w),
        height: top + lh + 12.0,
        body: out,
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
