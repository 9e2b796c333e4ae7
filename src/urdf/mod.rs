//! The URDF reader: XML tree → [`Robot`] IR.
//!
//! It reads the whole URDF spec (and `capsule`, the common extension),
//! ROS 1 transmissions and ros2_control blocks, keeps every other element
//! as an opaque node, resolves link, joint and material names to handles
//! once, and never stops at the first problem.

mod joint;
mod link;
mod transmission;
pub mod unexpanded;
pub mod urdfdom;
pub mod values;

use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Arena, Robot, Spanned};
use crate::xml::Document;
use std::collections::BTreeMap;
use values::Ctx;

/// Reads a robot from a parsed document.
pub fn read(doc: &Document) -> (Robot, Vec<Diagnostic>) {
    let mut cx = Ctx::new(doc);
    let mut robot = Robot {
        file: doc.file,
        ..Robot::default()
    };
    let Some(root) = doc.root else {
        return (robot, cx.diags);
    };
    let Some(rel) = doc.element(root) else {
        return (robot, cx.diags);
    };
    robot.span = rel.start_tag();
    if rel.name() != "robot" || rel.ns().is_some() {
        cx.push(
            Diagnostic::new(
                codes::NOT_A_ROBOT,
                format!("the root element is `<{}>`, not `<robot>`", rel.name()),
            )
            .at(rel.start_tag())
            .help("a URDF file has one <robot name=\"…\"> root element"),
        );
        return (robot, cx.diags);
    }
    robot.name = cx.str(rel, "name");
    robot.version = cx.str(rel, "version");
    // Links and joints are large: room for exactly as many as there are,
    // not up to twice that from doubling.
    let (mut links, mut joints) = (0, 0);
    for (_, el) in doc.child_elements(root) {
        match el.name() {
            "link" => links += 1,
            "joint" => joints += 1,
            _ => {}
        }
    }
    robot.links.reserve(links);
    robot.joints.reserve(joints);
    for (id, el) in doc.child_elements(root) {
        if el.ns().is_some() {
            robot.other.push(id);
            continue;
        }
        match el.name() {
            "link" => {
                if let Some(l) = link::read_link(&mut cx, id, el) {
                    robot.links.push(l);
                }
            }
            "joint" => {
                if let Some(j) = joint::read_joint(&mut cx, id, el) {
                    robot.joints.push(j);
                }
            }
            "material" => {
                if let Some(m) = link::read_global_material(&mut cx, id, el) {
                    robot.materials.push(m);
                }
            }
            "transmission" => robot
                .transmissions
                .push(transmission::read_ros1(&mut cx, id, el)),
            "ros2_control" => robot
                .ros2_control
                .push(transmission::read_ros2(&mut cx, id, el)),
            _ => robot.other.push(id),
        }
    }
    index_names(&mut cx, &mut robot);
    joint::resolve_links(&mut cx, &mut robot);
    (robot, cx.diags)
}

/// Builds the name maps; a repeated name is reported and the first wins.
fn index_names(cx: &mut Ctx<'_>, robot: &mut Robot) {
    robot.link_names = names(cx, &robot.links, |l| &l.name, "link", codes::DUPLICATE_LINK);
    robot.joint_names = names(
        cx,
        &robot.joints,
        |j| &j.name,
        "joint",
        codes::DUPLICATE_JOINT,
    );
    robot.material_names = names(
        cx,
        &robot.materials,
        |m| &m.name,
        "material",
        codes::DUPLICATE_MATERIAL,
    );
}

fn names<T>(
    cx: &mut Ctx<'_>,
    arena: &Arena<T>,
    name: impl Fn(&T) -> &Spanned<String>,
    what: &str,
    code: crate::diag::Code,
) -> BTreeMap<String, crate::model::Handle<T>> {
    let mut map: BTreeMap<String, crate::model::Handle<T>> = BTreeMap::new();
    for (h, item) in arena.iter() {
        let n = name(item);
        // One search of the map for each name (a repeat is rare).
        let first = match map.entry(n.value.clone()) {
            std::collections::btree_map::Entry::Vacant(v) => {
                v.insert(h);
                None
            }
            std::collections::btree_map::Entry::Occupied(o) => Some(*o.get()),
        };
        if let Some(first) = first {
            let first_span = arena.get(first).map(|f| name(f).span);
            let mut d = Diagnostic::new(code, format!("{what} name `{}` is used twice", n.value))
                .at(n.span)
                .with_label("second definition")
                .help(format!(
                    "rename one of the {what}s; every {what} name must be unique"
                ));
            if let Some(s) = first_span {
                d = d.also(s, "first defined here");
            }
            cx.push(d);
        }
    }
    map
}
