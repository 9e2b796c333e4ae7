//! The mechanism graph panel: vertices laid out by layer, turning pairs,
//! pulley pairs, transfer rings, labels and the legend.

use super::labels::{Labels, halo_text};
use super::route::{Boxed, node_boxes, route_edges};
use super::{
    DOUBLE, FS, GROUND_FILL, HEAVY, IDLER_FILL, IDLER_STROKE, LABEL_FS, LINK_FILL, LINK_STROKE,
    MAX_DRAWN_EDGES, MAX_DRAWN_VERTICES, Panel, Sample, THIN, TOP, TRANSFER, f, legend,
    line_sample, plural, render_all, short, text_at, text_width, title_block, too_large,
};
use crate::emit::analysis::{
    CircuitItem, EdgeItem, GraphSection, PairKind, VertexItem, VertexKind,
};
use crate::emit::layout::{self, Graph, Placed, Spacing};
use crate::emit::xml::El;
use std::collections::HashSet;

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

/// An edge to draw: its vertices, kind (`thin`, `double`, `heavy`), label
/// and tooltip.
struct Edge {
    from: usize,
    to: usize,
    kind: &'static str,
    label: String,
    title: String,
}

/// The edges whose two vertices exist, with their labels and tooltips.
fn edges(g: &GraphItems) -> Vec<Edge> {
    let n = g.vertices.len();
    g.edges
        .iter()
        .filter_map(|e| {
            // By index: a pulley may be named like a link.
            let [from, to] = e.ends();
            if from >= n || to >= n {
                return None;
            }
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
            Some(Edge {
                from,
                to,
                kind,
                label,
                title,
            })
        })
        .collect()
}

/// Node sizes: ellipses for links, boxes for idlers, wider with a ring.
fn sizes(vertices: &[VertexItem], transfer: &HashSet<usize>) -> Vec<(f64, f64)> {
    vertices
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let tw = text_width(&short(&v.name), FS);
            let ring = if transfer.contains(&i) { 10.0 } else { 0.0 };
            if v.kind == VertexKind::Idler {
                ((tw + 20.0).max(44.0) + ring, 32.0 + ring)
            } else {
                ((tw + 28.0).max(48.0) + ring, 40.0 + ring)
            }
        })
        .collect()
}

/// The mechanism graph of an analysis.
pub fn mechanism_panel(robot: &str, g: &GraphItems) -> Panel {
    let vertices = &g.vertices;
    if let Some(p) = oversized(robot, vertices.len(), g.edges.len()) {
        return p;
    }
    let transfer: HashSet<usize> = g.circuits.iter().filter_map(|c| c.transfer_index).collect();
    let edges = edges(g);
    let sizes = sizes(vertices, &transfer);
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
    let p = layout::layout(&lg, &Spacing::default());
    let mut subtitle = format!(
        "{}, {}, {}",
        plural(vertices.len(), "vertex", "vertices"),
        plural(edges.len(), "edge", "edges"),
        plural(g.circuits.len(), "f-circuit", "f-circuits")
    );
    if let Some(fv) = g.paper_f {
        subtitle.push_str(&format!("; F = {fv}"));
    }
    let title = format!("Mechanism graph — {}", short(robot));
    let boxes = node_boxes(&p, &sizes, TOP);
    let (edge_group, label_group) = draw_edges(&edges, vertices, &boxes);
    let vertex_group = draw_vertices(vertices, &transfer, &boxes, &p);
    let (legend, lw, lh) = legend(TOP + p.height + 8.0, legend_items());
    let [t, s] = title_block(&title, &subtitle);
    let title_w = text_width(&title, 17.0) + 48.0;
    Panel {
        id: "mechanism-graph",
        title: format!("Mechanism graph of {robot}"),
        width: p
            .width
            .max(lw)
            .max(title_w)
            .max(text_width(&subtitle, 12.0) + 48.0),
        height: TOP + p.height + 8.0 + lh + 12.0,
        body: render_all([&t, &s, &edge_group, &vertex_group, &label_group, &legend]),
    }
}

/// The edges (lines first, so vertices cover their ends) and their labels
/// (drawn last, over everything).
fn draw_edges(edges: &[Edge], vertices: &[VertexItem], boxes: &[Boxed]) -> (El, El) {
    let pairs: Vec<(usize, usize)> = edges.iter().map(|e| (e.from, e.to)).collect();
    let routes = route_edges(&pairs, boxes);
    let mut labels = El::group("g").attr("class", "labels");
    let mut placer = Labels::new(edges.len());
    let mut group = El::group("g").attr("class", "edges");
    let name = |i: usize| vertices.get(i).map_or("", |v| v.name.as_str());
    for (e, r) in edges.iter().zip(&routes) {
        let kind = match e.kind {
            "double" | "heavy" => e.kind,
            _ => "thin",
        };
        let d = r.d();
        let path = |stroke: &str, width: &str| {
            El::new("path")
                .attr("d", d.clone())
                .attr("fill", "none")
                .attr("stroke", stroke)
                .attr("stroke-width", width)
        };
        let (colour, paths) = match kind {
            "double" => (DOUBLE, vec![path(DOUBLE, "6.5"), path("#ffffff", "2.5")]),
            "heavy" => (
                HEAVY,
                vec![path(HEAVY, "5").attr("stroke-linecap", "round")],
            ),
            _ => (THIN, vec![path(THIN, "1.6")]),
        };
        group.push(
            El::group("g")
                .attr("class", format!("edge {kind}"))
                .attr("data-from", name(e.from))
                .attr("data-to", name(e.to))
                .tooltip(e.title.clone())
                .children(paths),
        );
        let text = short(&e.label);
        if !text.is_empty() {
            let (x, y) = placer.place(r, text_width(&text, LABEL_FS), LABEL_FS + 4.0, boxes);
            labels.push(halo_text(x, y, LABEL_FS, colour, &text));
        }
    }
    (group, labels)
}

/// The vertices: links as ellipses (the ground grey), idlers as boxes,
/// transfer vertices with a ring.
fn draw_vertices(
    vertices: &[VertexItem],
    transfer: &HashSet<usize>,
    boxes: &[Boxed],
    p: &Placed,
) -> El {
    let mut group = El::group("g").attr("class", "vertices");
    for (i, v) in vertices.iter().enumerate() {
        let Some(b) = boxes.get(i) else { continue };
        let idler = v.kind == VertexKind::Idler;
        let is_transfer = transfer.contains(&i);
        let ground = !idler && p.layer.get(i) == Some(&0);
        let mut classes = vec![if idler { "idler" } else { "link" }];
        let mut what = if idler { "idler pulley" } else { "link" }.to_string();
        if is_transfer {
            classes.push("transfer");
        }
        if ground {
            classes.push("ground");
            what.push_str(" (ground)");
        }
        if is_transfer {
            what.push_str(", transfer vertex");
        }
        let shapes = if idler {
            idler_shapes(b, is_transfer)
        } else {
            link_shapes(b, is_transfer, ground)
        };
        let label = text_at(b.cx, b.cy, FS, "middle")
            .attr("dominant-baseline", "central")
            .attr("fill", "#111827")
            .text(short(&v.name));
        group.push(
            El::group("g")
                .attr("class", format!("vertex {}", classes.join(" ")))
                .attr("data-name", v.name.clone())
                .tooltip(format!("{what} {}", v.name))
                .children(shapes)
                .child(label),
        );
    }
    group
}

/// A rectangle `[x, y, width, height]`.
fn rect([x, y, w, h]: [f64; 4], rx: &str, fill: &str, stroke: &str, sw: &str) -> El {
    El::new("rect")
        .attr("x", f(x))
        .attr("y", f(y))
        .attr("width", f(w))
        .attr("height", f(h))
        .attr("rx", rx)
        .attr("fill", fill)
        .attr("stroke", stroke)
        .attr("stroke-width", sw)
}

fn ellipse(cx: f64, cy: f64, rx: &str, ry: &str, fill: &str, stroke: &str, sw: &str) -> El {
    El::new("ellipse")
        .attr("cx", f(cx))
        .attr("cy", f(cy))
        .attr("rx", rx)
        .attr("ry", ry)
        .attr("fill", fill)
        .attr("stroke", stroke)
        .attr("stroke-width", sw)
}

/// Half sizes inside the transfer ring.
fn inner(b: &Boxed, is_transfer: bool) -> (f64, f64) {
    let ring = if is_transfer { 5.0 } else { 0.0 };
    (b.hw - ring, b.hh - ring)
}

fn idler_shapes(b: &Boxed, is_transfer: bool) -> Vec<El> {
    let (hw, hh) = inner(b, is_transfer);
    let mut out = Vec::new();
    if is_transfer {
        let frame = [b.cx - b.hw, b.cy - b.hh, 2.0 * b.hw, 2.0 * b.hh];
        out.push(rect(frame, "6", "none", TRANSFER, "2"));
    }
    let frame = [b.cx - hw, b.cy - hh, 2.0 * hw, 2.0 * hh];
    out.push(rect(frame, "3", IDLER_FILL, IDLER_STROKE, "1.5"));
    out
}

fn link_shapes(b: &Boxed, is_transfer: bool, ground: bool) -> Vec<El> {
    let (hw, hh) = inner(b, is_transfer);
    let mut out = Vec::new();
    if is_transfer {
        out.push(ellipse(
            b.cx,
            b.cy,
            &f(b.hw),
            &f(b.hh),
            "none",
            TRANSFER,
            "2",
        ));
    }
    let fill = if ground { GROUND_FILL } else { LINK_FILL };
    out.push(ellipse(
        b.cx,
        b.cy,
        &f(hw),
        &f(hh),
        fill,
        LINK_STROKE,
        "1.5",
    ));
    out
}

fn legend_items() -> Vec<(Sample, String)> {
    vec![
        (
            line_sample(THIN, 1.6, &[]),
            "thin edge: turning pair, labelled with its joint axis".into(),
        ),
        (
            Box::new(|x, y| {
                let mut els = line_sample(DOUBLE, 6.5, &[])(x, y);
                els.extend(line_sample("#ffffff", 2.5, &[])(x, y));
                els
            }),
            "double line: parallel-type pulley pair (its two pulleys)".into(),
        ),
        (
            line_sample(HEAVY, 5.0, &[("stroke-linecap", "round")]),
            "heavy line: cross-type pulley pair (its two pulleys)".into(),
        ),
        (
            Box::new(|x, y| {
                vec![
                    ellipse(x + 12.0, y + 8.0, "14", "8", LINK_FILL, LINK_STROKE, "1.5"),
                    ellipse(x + 36.0, y + 8.0, "8", "6", GROUND_FILL, LINK_STROKE, "1.5"),
                ]
            }),
            "link (grey: the ground link, at the top)".into(),
        ),
        (
            Box::new(|x, y| {
                vec![rect_sample(
                    x + 8.0,
                    y + 1.0,
                    "28",
                    "3",
                    IDLER_FILL,
                    IDLER_STROKE,
                )]
            }),
            "box: idler pulley (turns freely on its axis)".into(),
        ),
        (
            Box::new(|x, y| {
                vec![
                    ellipse(x + 22.0, y + 8.0, "17", "10", "none", TRANSFER, "2"),
                    ellipse(x + 22.0, y + 8.0, "12", "6", LINK_FILL, LINK_STROKE, "1.5"),
                ]
            }),
            "violet ring: transfer vertex of an f-circuit".into(),
        ),
    ]
}

/// A legend box 14 high.
pub(super) fn rect_sample(x: f64, y: f64, w: &str, rx: &str, fill: &str, stroke: &str) -> El {
    El::new("rect")
        .attr("x", f(x))
        .attr("y", f(y))
        .attr("width", w)
        .attr("height", "14")
        .attr("rx", rx)
        .attr("fill", fill)
        .attr("stroke", stroke)
        .attr("stroke-width", "1.5")
}
