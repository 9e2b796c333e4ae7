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
use crate::model::{Arena, Handle, NameIndex, Named, Robot, Spanned};
use crate::xml::Document;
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
    (robot, cx.diags)
}

/// Builds the name maps (a repeated name is reported and the first wins)
/// and resolves the joints' link and mimic names to handles.
fn index_names(cx: &mut Ctx<'_>, robot: &mut Robot) {
    // The link names are also indexed by hash for resolving the joints'
    // links (40,000 searches of the ordered map compared long shared
    // prefixes with memcmp: 7% of reading the chain).
    let (link_names, by_name) = names(cx, &robot.links, |l| &l.name, "link", codes::DUPLICATE_LINK);
    robot.link_names = link_names;
    // The joints' links are resolved while only the links' hash index
    // exists (the joints' would be a second at the reader's peak); their
    // findings follow the duplicate names', as they always did.
    let dups = std::mem::take(&mut cx.diags);
    joint::resolve_links(cx, &mut robot.joints, &by_name);
    drop(by_name);
    let unknown = std::mem::replace(&mut cx.diags, dups);
    robot.joint_names = names(
        cx,
        &robot.joints,
        |j| &j.name,
        "joint",
        codes::DUPLICATE_JOINT,
    )
    .0;
    robot.material_names = names(
        cx,
        &robot.materials,
        |m| &m.name,
        "material",
        codes::DUPLICATE_MATERIAL,
    )
    .0;
    cx.diags.extend(unknown);
    joint::resolve_mimics(&mut robot.joints, &robot.joint_names);
}

/// The name index of an arena and the same by hash; a repeated name is
/// reported and the first wins. Repeats are found by hash, in arena order,
/// and the index is sorted once from the first of each name.
fn names<'a, T: Named, N: AsRef<str> + std::fmt::Display + 'a>(
    cx: &mut Ctx<'_>,
    arena: &'a Arena<T>,
    name: impl Fn(&T) -> &Spanned<N>,
    what: &str,
    code: crate::diag::Code,
) -> (NameIndex<T>, ByName<'a, T>) {
    let mut by_name: ByName<'a, T> = ByName::default();
    by_name.reserve(arena.len());
    let mut firsts: Vec<Handle<T>> = Vec::with_capacity(arena.len());
    for (h, item) in arena.iter() {
        let n = name(item);
        match by_name.entry(n.value.as_ref()) {
            std::collections::hash_map::Entry::Vacant(v) => {
                v.insert(h);
                firsts.push(h);
            }
            std::collections::hash_map::Entry::Occupied(o) => {
                let first_span = arena.get(*o.get()).map(|f| name(f).span);
                let mut d =
                    Diagnostic::new(code, format!("{what} name `{}` is used twice", n.value))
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
    }
    (NameIndex::new(arena, firsts), by_name)
}

/// Handles by name, borrowing the names from their arena (lookups only:
/// never iterated, so the hash order shows nowhere).
pub(crate) type ByName<'a, T> = foldhash::HashMap<&'a str, Handle<T>>;
