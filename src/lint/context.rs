//! What a rule pass sees: the robot, its document and sources, the
//! package resolver, the tendon extension's analysis, and the link tree
//! computed once.

use crate::analysis::Analysed;
use crate::model::{Handle, Joint, Link, Robot};
use crate::source::{PackageResolver, Reader, SourceMap};
use crate::xml::Document;
use std::path::Path;

/// Random configurations T024 checks unless told (`--clearance-samples`;
/// `lint::rules::tendon_clearance::SAMPLES`).
pub const CLEARANCE_SAMPLES: usize = 32;

pub struct LintContext<'a> {
    pub robot: &'a Robot,
    pub doc: &'a Document,
    pub sources: &'a SourceMap,
    pub resolver: &'a PackageResolver,
    /// Folder of the file, for relative mesh paths.
    pub base_dir: Option<&'a Path>,
    /// For each link, the joints that name it as child (document order).
    pub parents: JointsOf,
    /// For each link, the joints that name it as parent (document order).
    pub children: JointsOf,
    /// The tendon extension's analysis, computed once by the session (the
    /// analysis is the expensive part of a lint and runs under its limits).
    pub analysis: Option<&'a Analysed>,
    /// Reads the files a rule opens (collision meshes, T024) under the
    /// run's size limit; `None`: a reader of the default limit.
    pub reader: Option<&'a Reader>,
    /// Random configurations T024 checks (`--clearance-samples`).
    pub clearance_samples: usize,
    /// Whether the rules of a large robot may run on this thread and one
    /// more ([`crate::lint::check`]; when the run has a core to spare).
    pub parallel: bool,
}

impl<'a> LintContext<'a> {
    pub fn new(
        robot: &'a Robot,
        doc: &'a Document,
        sources: &'a SourceMap,
        resolver: &'a PackageResolver,
        base_dir: Option<&'a Path>,
        analysis: Option<&'a Analysed>,
    ) -> LintContext<'a> {
        let parents = JointsOf::new(robot, |j| j.child);
        let children = JointsOf::new(robot, |j| j.parent);
        LintContext {
            robot,
            doc,
            sources,
            resolver,
            base_dir,
            parents,
            children,
            analysis,
            reader: None,
            clearance_samples: CLEARANCE_SAMPLES,
            parallel: false,
        }
    }

    /// Links with no parent joint, in document order.
    pub fn roots(&self) -> Vec<Handle<Link>> {
        self.robot
            .links
            .handles()
            .filter(|h| self.parents.get(h.index()).is_some_and(<[_]>::is_empty))
            .filter(|&h| self.is_first_definition(h))
            .collect()
    }

    /// Whether the link is the one its name resolves to (a duplicate is not).
    pub fn is_first_definition(&self, h: Handle<Link>) -> bool {
        self.robot
            .links
            .get(h)
            .is_some_and(|l| self.robot.link(&l.name.value) == Some(h))
    }

    /// Whether the link moves relative to the root: some joint on its path
    /// to the root is not fixed. Follows the first parent; bounded by the
    /// number of links so cycles end.
    pub fn is_moving(&self, link: Handle<Link>) -> bool {
        let mut cur = link;
        for _ in 0..=self.robot.links.len() {
            let Some(&j) = self.parents.get(cur.index()).and_then(|p| p.first()) else {
                return false;
            };
            let Some(joint) = self.robot.joints.get(j) else {
                return false;
            };
            if joint
                .kind
                .is_some_and(|k| k != crate::model::JointKind::Fixed)
            {
                return true;
            }
            match joint.parent {
                Some(p) => cur = p,
                None => return false,
            }
        }
        false
    }
}

/// For each link, the joints that name it in one role, in document order:
/// one list of all the joints and where each link's run starts, not a
/// vector per link (40,000 small allocations for the 20,000-link chain).
#[derive(Clone, Debug, Default)]
pub struct JointsOf {
    /// `start[i]..start[i + 1]` is link `i`'s run of `joints`.
    start: Vec<u32>,
    joints: Vec<Handle<Joint>>,
}

impl JointsOf {
    fn new(robot: &Robot, link: impl Fn(&Joint) -> Option<Handle<Link>>) -> JointsOf {
        let n = robot.links.len();
        let of = |j: &Joint| link(j).map(Handle::index).filter(|&i| i < n);
        // Counted first, then each link's run filled in document order.
        let mut start = vec![0u32; n + 1];
        for j in robot.joints.values() {
            if let Some(c) = of(j).and_then(|i| start.get_mut(i + 1)) {
                *c += 1;
            }
        }
        let mut sum = 0u32;
        for s in &mut start {
            sum += *s;
            *s = sum;
        }
        let mut next: Vec<u32> = start.clone();
        let mut joints = vec![Handle::new(0); sum as usize];
        for (h, j) in robot.joints.iter() {
            let Some(at) = of(j).and_then(|i| next.get_mut(i)) else {
                continue;
            };
            if let Some(slot) = joints.get_mut(*at as usize) {
                *slot = h;
            }
            *at += 1;
        }
        JointsOf { start, joints }
    }

    /// The joints of link `i` (`None` past the last link).
    pub fn get(&self, i: usize) -> Option<&[Handle<Joint>]> {
        let from = *self.start.get(i)? as usize;
        let to = *self.start.get(i + 1)? as usize;
        self.joints.get(from..to)
    }

    /// The number of links.
    pub fn len(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}
