//! The body tree MJCF nests: links as bodies under their parent links,
//! roots under `<worldbody>`, weld groups for the mass checks.

use crate::model::{Handle, Joint, JointKind, Link, Robot};

/// The name MuJoCo gives the world: a URDF link with this name is not a
/// body, its children attach to `<worldbody>` (as MuJoCo's importer does).
pub const WORLD: &str = "world";

/// Parents and children of every link, in declaration order.
#[derive(Debug, Clone)]
pub struct BodyTree {
    /// Links without a parent joint, in declaration order.
    pub roots: Vec<Handle<Link>>,
    /// Per link (arena index): the joints whose parent it is.
    pub children: Vec<Vec<Handle<Joint>>>,
    /// Per link: the joint whose child it is.
    pub parent: Vec<Option<Handle<Joint>>>,
}

impl BodyTree {
    /// The tree of a robot whose joints all name existing links and whose
    /// links have at most one parent (the lint rules guarantee it; other
    /// joints are left out).
    pub fn new(robot: &Robot) -> BodyTree {
        let n = robot.links.len();
        let mut children = vec![Vec::new(); n];
        let mut parent = vec![None; n];
        for (h, j) in robot.joints.iter() {
            let (Some(p), Some(c)) = (j.parent, j.child) else {
                continue;
            };
            let free = parent.get(c.index()).is_some_and(Option::is_none);
            if let (true, Some(list)) = (free, children.get_mut(p.index())) {
                list.push(h);
                if let Some(slot) = parent.get_mut(c.index()) {
                    *slot = Some(h);
                }
            }
        }
        let roots = robot
            .links
            .handles()
            .filter(|h| parent.get(h.index()).is_some_and(Option::is_none))
            .collect();
        BodyTree {
            roots,
            children,
            parent,
        }
    }

    /// The joints under `link`.
    pub fn children_of(&self, link: Handle<Link>) -> &[Handle<Joint>] {
        self.children.get(link.index()).map_or(&[], Vec::as_slice)
    }

    /// The joint above `link`.
    pub fn parent_of(&self, link: Handle<Link>) -> Option<Handle<Joint>> {
        self.parent.get(link.index()).copied().flatten()
    }

    /// The body nested deepest and how many bodies deep it is (a body
    /// under `<worldbody>` is 1; the `world` link is no body), first in
    /// declaration order among equals.
    pub fn deepest(&self, robot: &Robot) -> Option<(Handle<Link>, usize)> {
        let mut best: Option<(Handle<Link>, usize)> = None;
        let mut stack: Vec<(Handle<Link>, usize)> = Vec::new();
        for &r in self.roots.iter().rev() {
            stack.push((r, usize::from(!self.is_world(robot, r))));
        }
        while let Some((link, depth)) = stack.pop() {
            if best.is_none_or(|(_, d)| depth > d) {
                best = Some((link, depth));
            }
            for jh in self.children_of(link).iter().rev() {
                if let Some(c) = robot.joints.get(*jh).and_then(|j| j.child) {
                    stack.push((c, depth + 1));
                }
            }
        }
        best
    }

    /// Whether `link` is the URDF `world` link (a root named `world`).
    pub fn is_world(&self, robot: &Robot, link: Handle<Link>) -> bool {
        self.parent_of(link).is_none() && robot.link_name(link) == WORLD
    }

    /// The weld groups: each moving body (a link whose parent joint moves,
    /// or a free root) with the links fixed to it. Static links (welded to
    /// the world) are in no group. Depth-first, parents first.
    pub fn weld_groups(&self, robot: &Robot, floating_base: bool) -> Vec<Vec<Handle<Link>>> {
        let mut groups: Vec<Vec<Handle<Link>>> = Vec::new();
        // (link, index of its group or None when static)
        let mut stack: Vec<(Handle<Link>, Option<usize>)> = Vec::new();
        for &r in self.roots.iter().rev() {
            let free = floating_base && !self.is_world(robot, r);
            stack.push((r, free.then_some(usize::MAX)));
        }
        while let Some((link, group)) = stack.pop() {
            let group = match group {
                Some(usize::MAX) => {
                    groups.push(Vec::new());
                    Some(groups.len() - 1)
                }
                g => g,
            };
            if let Some(g) = group.and_then(|g| groups.get_mut(g)) {
                g.push(link);
            }
            for &jh in self.children_of(link).iter().rev() {
                let Some(j) = robot.joints.get(jh) else {
                    continue;
                };
                let Some(child) = j.child else { continue };
                let moves = j.kind.is_some_and(|k| k != JointKind::Fixed);
                let welded_free = floating_base
                    && !moves
                    && self.is_world(robot, link)
                    && j.kind == Some(JointKind::Fixed);
                let next = if moves || welded_free {
                    Some(usize::MAX)
                } else {
                    group
                };
                stack.push((child, next));
            }
        }
        groups
    }
}
