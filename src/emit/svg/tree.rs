//! The kinematic tree panel: links as rounded boxes, joints as edges from
//! parent to child labelled `name · type`, dashed when prismatic, dotted
//! when fixed.

use super::labels::{Labels, halo_text};
use super::mechanism::rect_sample;
use super::route::{Boxed, node_boxes, route_edges};
use super::{
    FS, GROUND_FILL, LABEL_FS, MAX_DRAWN_EDGES, MAX_DRAWN_VERTICES, Panel, Sample, TOP, TREE_FILL,
    TREE_STROKE, f, legend, line_sample, plural, render_all, short, text_at, text_width,
    title_block, too_large,
};
use crate::emit::layout::{self, Graph, Placed, Spacing};
use crate::emit::xml::El;
use crate::model::Robot;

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
        let links = robot
            .links
            .values()
            .map(|l| l.name.value.to_string())
            .collect();
        let joints = robot
            .joints
            .values()
            .filter_map(|j| {
                Some(TreeJoint {
                    name: j.name.value.to_string(),
                    kind: j.kind.map_or("?", |k| k.as_str()).to_string(),
                    parent: j.parent?.index(),
                    child: j.child?.index(),
                })
            })
            .collect();
        Tree { links, joints }
    }
}

/// Stroke, dash attribute and width of a joint's edge.
type Style = (&'static str, &'static [(&'static str, &'static str)], f64);

fn joint_style(kind: &str) -> Style {
    match kind {
        "revolute" | "continuous" => (TREE_STROKE, &[], 1.8),
        "prismatic" => (TREE_STROKE, &[("stroke-dasharray", "7 4")], 1.8),
        "fixed" => ("#6b7280", &[("stroke-dasharray", "2 3")], 1.6),
        _ => ("#6b7280", &[("stroke-dasharray", "9 3 2 3")], 1.6),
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
    let subtitle = format!(
        "{}, {}",
        plural(n, "link", "links"),
        plural(joints.len(), "joint", "joints")
    );
    let title = format!("Kinematic tree — {}", short(robot));
    let boxes = node_boxes(&p, &sizes, TOP);
    let (edges, labels) = draw_joints(t, &joints, &boxes);
    let vertices = draw_links(t, &boxes, &p);
    let (legend, lw, lh) = legend(TOP + p.height + 8.0, legend_items(&joints));
    let [ti, s] = title_block(&title, &subtitle);
    let title_w = text_width(&title, 17.0) + 48.0;
    Panel {
        id: "kinematic-tree",
        title: format!("Kinematic tree of {robot}"),
        width: p.width.max(lw).max(title_w),
        height: TOP + p.height + 8.0 + lh + 12.0,
        body: render_all([&ti, &s, &edges, &vertices, &labels, &legend]),
    }
}

/// The joints' edges and their labels.
fn draw_joints(t: &Tree, joints: &[&TreeJoint], boxes: &[Boxed]) -> (El, El) {
    let pairs: Vec<(usize, usize)> = joints.iter().map(|j| (j.parent, j.child)).collect();
    let routes = route_edges(&pairs, boxes);
    let mut labels = El::group("g").attr("class", "labels");
    let mut placer = Labels::new(joints.len());
    let mut group = El::group("g").attr("class", "edges");
    for (j, r) in joints.iter().zip(&routes) {
        let (stroke, dash, w) = joint_style(&j.kind);
        let parent = t.links.get(j.parent).map_or("", String::as_str);
        let child = t.links.get(j.child).map_or("", String::as_str);
        let mut path = El::new("path")
            .attr("d", r.d())
            .attr("fill", "none")
            .attr("stroke", stroke)
            .attr("stroke-width", f(w));
        for &(k, v) in dash {
            path.set(k, v);
        }
        group.push(
            El::group("g")
                .attr("class", format!("edge joint {}", j.kind))
                .attr("data-name", j.name.clone())
                .tooltip(format!("{} joint {}: {parent} → {child}", j.kind, j.name))
                .child(path),
        );
        let text = format!("{} · {}", short(&j.name), j.kind);
        let (x, y) = placer.place(r, text_width(&text, LABEL_FS), LABEL_FS + 4.0, boxes);
        labels.push(halo_text(x, y, LABEL_FS, "#1f2937", &text));
    }
    (group, labels)
}

/// The links as boxes, the roots grey.
fn draw_links(t: &Tree, boxes: &[Boxed], p: &Placed) -> El {
    let mut group = El::group("g").attr("class", "vertices");
    for (i, l) in t.links.iter().enumerate() {
        let Some(b) = boxes.get(i) else { continue };
        let root = p.layer.get(i) == Some(&0);
        let shape = El::new("rect")
            .attr("x", f(b.cx - b.hw))
            .attr("y", f(b.cy - b.hh))
            .attr("width", f(2.0 * b.hw))
            .attr("height", f(2.0 * b.hh))
            .attr("rx", "8")
            .attr("fill", if root { GROUND_FILL } else { TREE_FILL })
            .attr("stroke", TREE_STROKE)
            .attr("stroke-width", "1.5");
        let label = text_at(b.cx, b.cy, FS, "middle")
            .attr("dominant-baseline", "central")
            .attr("fill", "#111827")
            .text(short(l));
        group.push(
            El::group("g")
                .attr(
                    "class",
                    if root {
                        "vertex link root"
                    } else {
                        "vertex link"
                    },
                )
                .attr("data-name", l.clone())
                .tooltip(format!("link {l}"))
                .child(shape)
                .child(label),
        );
    }
    group
}

/// A box for links, then one line per kind of joint drawn.
fn legend_items(joints: &[&TreeJoint]) -> Vec<(Sample, String)> {
    let mut kinds: Vec<&str> = joints.iter().map(|j| j.kind.as_str()).collect();
    kinds.sort_unstable();
    kinds.dedup();
    let mut items: Vec<(Sample, String)> = vec![(
        Box::new(|x, y| {
            vec![rect_sample(
                x + 7.0,
                y + 1.0,
                "30",
                "5",
                TREE_FILL,
                TREE_STROKE,
            )]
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
    items
}
