//! `<link>`, `<inertial>`, `<visual>`, `<collision>`, `<geometry>` and materials.

use super::values::{AnElement, Ctx, Found};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{
    Collision, Geometry, Inertia, Inertial, Link, Material, MaterialRef, MeshFile, Shape, Spanned,
    Visual,
};
use crate::xml::{Element, NodeId};

pub fn read_link<'d>(cx: &mut Ctx<'d>, id: NodeId, el: Element<'d>) -> Option<Link> {
    let name = cx.req_str(el, "name", "a <link>")?;
    // One walk of the children finds the first <inertial> and every
    // <visual> and <collision> (one walk for each, and one more to count
    // each, were a fifth of reading a link); they are then read in the
    // order they always were: the inertial, the visuals, the collisions.
    let mut parts = std::mem::take(&mut cx.parts);
    let doc = cx.doc;
    let mut inertial_el = None;
    for (cid, e) in doc.child_elements(id) {
        match (e.ns().is_none(), e.name()) {
            (true, "inertial") if inertial_el.is_none() => inertial_el = Some((cid, e)),
            (true, "visual") => parts.push((true, cid)),
            (true, "collision") => parts.push((false, cid)),
            _ => {}
        }
    }
    let of = |visual: bool| {
        parts
            .iter()
            .filter(move |p| p.0 == visual)
            .filter_map(|&(_, pid)| doc.element(pid).map(|e| (pid, e)))
    };
    let inertial = inertial_el.map(|(iid, iel)| read_inertial(cx, iid, iel));
    // Sized exactly: collecting a filter would give room for four (a
    // 264-byte visual and a 160-byte collision).
    let n_visuals = parts.iter().filter(|p| p.0).count();
    let mut visuals = Vec::with_capacity(n_visuals);
    for (vid, vel) in of(true) {
        visuals.push(read_visual(cx, vid, vel));
    }
    let mut collisions = Vec::with_capacity(parts.len() - n_visuals);
    for (cid, cel) in of(false) {
        let [origin, geometry] = cx.first_children(cid, ["origin", "geometry"]);
        collisions.push(Collision {
            span: cel.start_tag(),
            name: cel.attr_value("name").map(Box::from),
            origin: cx.origin_of(origin.map(|(_, e)| e)),
            geometry: read_geometry(cx, geometry, cel),
        });
    }
    parts.clear();
    cx.parts = parts;
    Some(Link {
        name: name.into_name(),
        span: el.start_tag(),
        node: id,
        inertial,
        visuals: visuals.into_boxed_slice(),
        collisions: collisions.into_boxed_slice(),
    })
}

fn read_visual<'d>(cx: &mut Ctx<'d>, vid: NodeId, vel: Element<'d>) -> Visual {
    let from = cx.diags.len();
    let [origin, geometry, material] = cx.first_children(vid, ["origin", "geometry", "material"]);
    let v = Visual {
        span: vel.start_tag(),
        node: vid,
        name: vel.attr_value("name").map(Box::from),
        origin: cx.origin_of(origin.map(|(_, e)| e)),
        geometry: read_geometry(cx, geometry, vel),
        material: read_visual_material(cx, material),
    };
    cx.anchor_since(from, vid);
    v
}

fn read_inertial(cx: &mut Ctx<'_>, id: NodeId, el: Element<'_>) -> Inertial {
    let [origin, mass, inertia] = cx.first_children(id, ["origin", "mass", "inertia"]);
    let origin = cx.origin_of(origin.map(|(_, e)| e));
    let (mass, mass_span) = match mass {
        Some((_, mel)) => (cx.req_num(mel, "value", "<mass>"), Some(mel.start_tag())),
        None => {
            cx.missing(el, "<mass> element", "an <inertial>");
            (None, None)
        }
    };
    let inertia = match inertia {
        Some((_, iel)) => read_inertia(cx, iel),
        None => {
            cx.missing(el, "<inertia> element", "an <inertial>");
            None
        }
    };
    Inertial {
        span: el.start_tag(),
        origin,
        mass,
        mass_span,
        inertia,
    }
}

fn read_inertia(cx: &mut Ctx<'_>, el: Element<'_>) -> Option<Inertia> {
    let mut v = [0.0; 6];
    let mut ok = true;
    for (slot, name) in v.iter_mut().zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]) {
        match cx.req_num(el, name, "<inertia>") {
            Some(n) => *slot = n.value,
            None => ok = false,
        }
    }
    ok.then_some(Inertia {
        span: el.start_tag(),
        ixx: v[0],
        ixy: v[1],
        ixz: v[2],
        iyy: v[3],
        iyz: v[4],
        izz: v[5],
    })
}

/// The shape of the `<geometry>` child found in `parent_el` (reported
/// when there is none).
fn read_geometry(cx: &mut Ctx<'_>, found: Found<'_>, parent_el: Element<'_>) -> Option<Geometry> {
    let Some((gid, gel)) = found else {
        cx.missing(parent_el, "<geometry> element", AnElement(parent_el.name()));
        return None;
    };
    let doc = cx.doc;
    let mut shapes = doc.child_elements(gid);
    let Some((_, sel)) = shapes.next() else {
        cx.push(
            Diagnostic::new(codes::INVALID_GEOMETRY, "<geometry> holds no shape")
                .at(gel.start_tag())
                .help("add one of <box>, <cylinder>, <sphere>, <mesh> or <capsule>"),
        );
        return None;
    };
    if let Some((_, extra)) = shapes.next() {
        cx.push(
            Diagnostic::secondary(
                codes::INVALID_GEOMETRY,
                format!(
                    "<geometry> holds more than one shape; `<{}>` is ignored",
                    extra.name()
                ),
            )
            .at(extra.start_tag())
            .help("give each <visual> or <collision> one shape"),
        );
    }
    let shape = read_shape(cx, sel)?;
    Some(Geometry {
        span: sel.start_tag(),
        shape,
    })
}

fn read_shape(cx: &mut Ctx<'_>, el: Element<'_>) -> Option<Shape> {
    let what = AnElement(el.name());
    let shape = match (el.ns().is_none(), el.name()) {
        (true, "box") => {
            if el.attr("size").is_none() {
                cx.missing(el, "attribute `size`", what);
            }
            Shape::Box {
                size: cx.vec::<3>(el, "size")?.0,
            }
        }
        (true, "cylinder") => {
            let radius = cx.req_num(el, "radius", what);
            let length = cx.req_num(el, "length", what);
            Shape::Cylinder {
                radius: radius?.value,
                length: length?.value,
            }
        }
        (true, "capsule") => {
            let radius = cx.req_num(el, "radius", what);
            let length = cx.req_num(el, "length", what);
            Shape::Capsule {
                radius: radius?.value,
                length: length?.value,
            }
        }
        (true, "sphere") => Shape::Sphere {
            radius: cx.req_num(el, "radius", what)?.value,
        },
        (true, "mesh") => {
            let filename = cx.req_str(el, "filename", what);
            let scale = match el.attr("scale") {
                Some(_) => cx.vec::<3>(el, "scale").map_or([1.0; 3], |v| v.0),
                None => [1.0; 3],
            };
            Shape::Mesh(Box::new(MeshFile {
                filename: filename?,
                scale,
            }))
        }
        _ => {
            cx.push(
                Diagnostic::new(codes::INVALID_GEOMETRY, format!("unknown geometry `<{}>`", el.name()))
                    .at(el.start_tag())
                    .help("URDF knows <box>, <cylinder>, <sphere> and <mesh>; <capsule> is a common extension"),
            );
            return None;
        }
    };
    check_sizes(cx, el, &shape);
    Some(shape)
}

fn check_sizes(cx: &mut Ctx<'_>, el: Element<'_>, shape: &Shape) {
    let bad = match shape {
        Shape::Box { size } => size.iter().any(|&s| s <= 0.0),
        Shape::Cylinder { radius, length } | Shape::Capsule { radius, length } => {
            *radius <= 0.0 || *length < 0.0
        }
        Shape::Sphere { radius } => *radius <= 0.0,
        Shape::Mesh(m) => m.scale.contains(&0.0),
    };
    if bad {
        cx.push(
            Diagnostic::new(
                codes::INVALID_GEOMETRY,
                format!("<{}> has a zero or negative size", el.name()),
            )
            .at(el.start_tag())
            .help("sizes and radii must be positive (mesh scales non-zero)"),
        );
    }
}

fn read_color(cx: &mut Ctx<'_>, id: NodeId) -> Option<[f64; 4]> {
    let (_, cel) = cx.child(id, "color")?;
    if cel.attr("rgba").is_none() {
        cx.missing(cel, "attribute `rgba`", "a <color>");
        return None;
    }
    cx.vec::<4>(cel, "rgba").map(|v| v.0)
}

fn read_texture(cx: &mut Ctx<'_>, id: NodeId) -> Option<Spanned<String>> {
    let (_, tel) = cx.child(id, "texture")?;
    cx.str(tel, "filename")
}

/// The visual's first `<material>` (urdfdom's `FirstChildElement`); each
/// further one is U032 (MuJoCo refuses the file).
fn read_visual_material(cx: &mut Ctx<'_>, first: Found<'_>) -> Option<MaterialRef> {
    let (mid, mel) = first?;
    for (_, extra) in cx.later_siblings(mid, "material") {
        cx.push(
            Diagnostic::new(
                codes::REPEATED_MATERIAL,
                "a <visual> holds more than one <material>",
            )
            .at(extra.start_tag())
            .with_label("a second <material> in this <visual>")
            .also(mel.start_tag(), "the first, which urdfdom uses")
            .help("keep one <material> per <visual>; MuJoCo refuses the file (\"repeated element: material\")"),
        );
    }
    Some(read_material_ref(cx, mid, mel))
}

fn read_material_ref(cx: &mut Ctx<'_>, id: NodeId, el: Element<'_>) -> MaterialRef {
    MaterialRef {
        span: el.start_tag(),
        name: cx.str(el, "name").map(Spanned::into_name),
        color: read_color(cx, id).map(Box::new),
        texture: read_texture(cx, id).map(Box::new),
    }
}

pub fn read_global_material(cx: &mut Ctx<'_>, id: NodeId, el: Element<'_>) -> Option<Material> {
    let name = cx.req_str(el, "name", "a global <material>")?;
    Some(Material {
        span: el.start_tag(),
        name,
        color: read_color(cx, id),
        texture: read_texture(cx, id),
    })
}
