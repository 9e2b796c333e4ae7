//! The URDF reader: XML tree → [`Robot`] IR.
//!
//! It reads the whole URDF spec (and `capsule`, the common extension),
//! ROS 1 transmissions and ros2_control blocks, keeps every other element
//! as an opaque node, resolves link, joint and material names to handles
//! once, and never stops at the first problem.

#[cfg(any(test, feature = "fuzz-hooks"))]
pub(crate) mod agree;
mod joint;
mod link;
mod transmission;
pub mod unexpanded;
pub mod urdfdom;
pub mod values;
#[cfg(test)]
mod window_tests;

use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Arena, Handle, NameIndex, Named, Robot, Spanned};
use crate::xml::{Document, Fragment, NodeId};
use std::sync::mpsc::Receiver;
use values::Ctx;

/// Reads a robot from a parsed document.
pub fn read(doc: &Document) -> (Robot, Vec<Diagnostic>) {
    let mut r = Reading::new(doc.file);
    if let Some(root) = doc.root.filter(|_| r.begin(doc)) {
        // Links and joints are large: room for exactly as many as there
        // are, not up to twice that from doubling.
        let (mut links, mut joints) = (0, 0);
        for (_, el) in doc.child_elements(root) {
            match el.name() {
                "link" => links += 1,
                "joint" => joints += 1,
                _ => {}
            }
        }
        r.robot.links.reserve(links);
        r.robot.joints.reserve(joints);
        for (id, _) in doc.child_elements(root) {
            r.child(doc, id);
        }
    }
    r.finish(doc)
}

/// Parses `text` (the contents of `file`) and reads the robot while the
/// parse goes on: each link and joint is read as soon as it is complete,
/// and its subtree is then forgotten ([`crate::xml::parse_windowed`]), so
/// that the tree and the model of a large file are never held at once.
///
/// The document keeps the root's other children whole, and the links and
/// joints holding a comment that names `capstan:` (lint looks up its
/// suppression comments in the tree). The robot and the findings are those [`read`] gives for
/// the whole document, but the robot's nodes inside links and joints (a
/// visual's `node`, the anchors of findings) are of the forgotten
/// subtrees: only for a caller that uses the document for nothing else
/// (lint).
pub fn parse_and_read(
    text: &crate::source::Text,
    file: crate::source::FileId,
    opts: &crate::xml::ParseOptions,
    parallel: bool,
) -> (Option<Document>, Option<Robot>, Vec<Diagnostic>) {
    let at = (parallel && !opts.blank_text && text.len() >= PARALLEL_MIN)
        .then(|| split_point(text))
        .flatten();
    let (doc, robot, diags, _) = parse_and_read_at(text, file, opts, at);
    (doc, robot, diags)
}

/// [`parse_and_read`], with the second half read on another thread from
/// `at` when given; also whether the second half was taken.
fn parse_and_read_at(
    text: &crate::source::Text,
    file: crate::source::FileId,
    opts: &crate::xml::ParseOptions,
    at: Option<usize>,
) -> (Option<Document>, Option<Robot>, Vec<Diagnostic>, bool) {
    let mut r = Reading::new(file);
    r.forget = true;
    let (doc, mut diags) = match at {
        Some(at) => std::thread::scope(|s| {
            let (tx, rx) = std::sync::mpsc::sync_channel(1);
            let second = std::thread::Builder::new().spawn_scoped(s, move || {
                // The second half's names and parts are small allocations
                // on a new thread's heap: about one byte for two of text
                // (at most 8 MB in advance; the heap grows by pages after).
                crate::source::warm_heap((text.len().saturating_sub(at) / 2).min(8 << 20));
                let mut b = Reading::new(file);
                b.forget = true;
                b.is_robot = Some(true);
                let f = crate::xml::parse_fragment(text, file, opts, at, &mut b);
                // The receiver is gone when the parse of the whole file
                // passed the split without taking the fragment.
                let _ = tx.send((f, b));
            });
            if second.is_ok() {
                r.split = Some((at, rx));
            }
            crate::xml::parse_windowed(text, file, opts, &mut r)
        }),
        None => crate::xml::parse_windowed(text, file, opts, &mut r),
    };
    let taken = r.taken;
    let robot = doc.as_ref().map(|d| {
        let (robot, rd) = r.finish(d);
        diags.extend(rd);
        robot
    });
    (doc, robot, diags, taken)
}

/// The smallest file [`parse_and_read`] reads in two halves at once: below
/// it, a thread costs more than it saves.
const PARALLEL_MIN: usize = 1 << 20;

/// Where the second half of a large file is guessed to start: the first
/// `<link` or `<joint` start tag after the middle that follows a tag, only
/// blanks between. The parse of the first half checks the guess (that the
/// tag is a child of the root) before it takes the second half.
fn split_point(text: &str) -> Option<usize> {
    let b = text.as_bytes();
    let mid = b.len() / 2;
    let rest = b.get(mid..)?;
    let found = |tag: &[u8]| {
        memchr::memmem::find_iter(rest, tag)
            .map(|p| mid + p)
            .find(|&p| {
                let after = b.get(p + tag.len()).copied().unwrap_or(0);
                let before = b.get(..p).unwrap_or(&[]);
                let last = before.iter().rposition(|c| !c.is_ascii_whitespace());
                matches!(after, b' ' | b'\t' | b'\r' | b'\n' | b'>' | b'/')
                    && last.and_then(|i| before.get(i)) == Some(&b'>')
            })
    };
    [found(b"<link"), found(b"<joint")]
        .into_iter()
        .flatten()
        .min()
}

/// What the reading of the second half sends back: the fragment, if it is
/// one to adopt, and the robot's parts read from it.
type SecondHalf = (Option<Fragment>, Reading);

/// A robot being read one child of the root at a time.
struct Reading {
    robot: Robot,
    diags: Vec<Diagnostic>,
    parts: Vec<(bool, NodeId)>,
    /// Whether the root is a `<robot>`, once it was looked at.
    is_robot: Option<bool>,
    /// Whether links and joints are forgotten once read (but those with a
    /// comment naming `capstan:`).
    forget: bool,
    /// Where the second half of the file starts, and the reading of it on
    /// another thread ([`parse_and_read`]).
    split: Option<(usize, Receiver<SecondHalf>)>,
    /// The second half's reading, between the fragment and its adoption.
    second: Option<Box<Reading>>,
    /// Whether the second half was taken.
    taken: bool,
}

impl Reading {
    fn new(file: crate::source::FileId) -> Reading {
        Reading {
            robot: Robot {
                file,
                ..Robot::default()
            },
            diags: Vec::new(),
            parts: Vec::new(),
            is_robot: None,
            forget: false,
            split: None,
            second: None,
            taken: false,
        }
    }

    /// Reads the root element the first time; whether it is a `<robot>`.
    fn begin(&mut self, doc: &Document) -> bool {
        if let Some(r) = self.is_robot {
            return r;
        }
        let Some(rel) = doc.root.and_then(|r| doc.element(r)) else {
            self.is_robot = Some(false);
            return false;
        };
        let mut cx = Ctx::with(doc, std::mem::take(&mut self.diags), Vec::new());
        self.robot.span = rel.start_tag();
        let is_robot = rel.name() == "robot" && rel.ns().is_none();
        if is_robot {
            self.robot.name = cx.str(rel, "name");
            self.robot.version = cx.str(rel, "version");
        } else {
            cx.push(
                Diagnostic::new(
                    codes::NOT_A_ROBOT,
                    format!("the root element is `<{}>`, not `<robot>`", rel.name()),
                )
                .at(rel.start_tag())
                .help("a URDF file has one <robot name=\"…\"> root element"),
            );
        }
        self.diags = cx.diags;
        self.is_robot = Some(is_robot);
        is_robot
    }

    /// Reads child `id` of the root into the robot.
    fn child(&mut self, doc: &Document, id: NodeId) {
        let Some(el) = doc.element(id) else {
            return;
        };
        let robot = &mut self.robot;
        if el.ns().is_some() {
            robot.other.push(id);
            return;
        }
        let parts = std::mem::take(&mut self.parts);
        let mut cx = Ctx::with(doc, std::mem::take(&mut self.diags), parts);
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
        self.diags = cx.diags;
        self.parts = cx.parts;
    }

    /// The robot with its names indexed, and every finding.
    fn finish(mut self, doc: &Document) -> (Robot, Vec<Diagnostic>) {
        if !self.begin(doc) {
            return (self.robot, self.diags);
        }
        let mut cx = Ctx::with(doc, self.diags, Vec::new());
        index_names(&mut cx, &mut self.robot);
        (self.robot, cx.diags)
    }
}

impl crate::xml::Window for Reading {
    fn child(&mut self, doc: &Document, id: NodeId) -> bool {
        if !self.begin(doc) {
            return false;
        }
        Reading::child(self, doc, id);
        let Some(el) = doc.element(id).filter(|e| self.forget && e.ns().is_none()) else {
            return false;
        };
        // A suppression comment is a `capstan:` comment; the walk stops
        // at the subtree, a handful of nodes.
        let directive = |n| matches!(doc.node(n), Some(crate::xml::NodeKind::Comment(c)) if c.contains("capstan:"));
        matches!(el.name(), "link" | "joint") && !doc.descendants(id).any(directive)
    }

    fn restart(&mut self) {
        let forget = self.forget;
        *self = Reading::new(self.robot.file);
        self.forget = forget;
    }

    fn split(&self) -> Option<usize> {
        self.split.as_ref().map(|(at, _)| *at)
    }

    /// The second half, when it holds links and joints only (the rest of
    /// the robot is read by the first half's reader, in document order).
    fn fragment(&mut self) -> Option<Fragment> {
        let (_, rx) = self.split.take()?;
        let (frag, second) = rx.recv().ok()?;
        let r = &second.robot;
        let only_links_and_joints = r.materials.is_empty()
            && r.transmissions.is_empty()
            && r.ros2_control.is_empty()
            && r.other.is_empty();
        if !(self.is_robot == Some(true) && only_links_and_joints) {
            return None;
        }
        self.second = Some(Box::new(second));
        frag
    }

    fn adopted(&mut self, shift: Option<u32>) {
        let (Some(second), Some(shift)) = (self.second.take(), shift) else {
            return;
        };
        self.absorb(*second, shift);
        self.taken = true;
    }
}

impl Reading {
    /// Takes the links, joints and findings of `second`, whose nodes are
    /// numbered `shift` higher in the document.
    fn absorb(&mut self, second: Reading, shift: u32) {
        let moved = |n: NodeId| NodeId(n.0.saturating_add(shift));
        // Renumbered where they are, then moved as one block each.
        let (mut links, mut joints) = (second.robot.links, second.robot.joints);
        for l in links.values_mut() {
            l.node = moved(l.node);
            for v in l.visuals.iter_mut() {
                v.node = moved(v.node);
            }
        }
        for j in joints.values_mut() {
            j.node = moved(j.node);
        }
        self.robot.links.append(links);
        self.robot.joints.append(joints);
        self.diags.extend(second.diags.into_iter().map(|mut d| {
            if let Some(a) = &mut d.anchor {
                a.0 = a.0.saturating_add(shift);
            }
            d
        }));
    }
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
fn names<'a, T: Named, N: AsRef<[u8]> + std::fmt::Display + 'a>(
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

pub(crate) use crate::model::ByName;
