//! The equivalent open-loop chain: rigid bodies (links welded by fixed joints
//! are one body), moving joints, and `link` pulleys resolved to the arm joint
//! they are coaxial with (and removed from the chain).

use super::kin::robot_kin;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::kinematics::{CoaxialTol, Line, Sense, coaxial};
use crate::model::{Extension, Handle, Joint, JointKind, Link, Mount, Pulley, Robot};

/// A `link` pulley resolved to its arm joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkPulley {
    pub pulley: Handle<Pulley>,
    /// The pulley link's own joint (removed from the chain).
    pub own: Handle<Joint>,
    /// The arm joint whose axis the pulley turns about.
    pub arm: Handle<Joint>,
    /// The own axis points opposite to the arm's: senses are flipped.
    pub flip: bool,
}

/// The chain the analysis sees, with maps to and from the robot.
#[derive(Debug, Clone, Default)]
pub struct Chain {
    /// Mechanism link of each robot link (`None`: a pulley link, or unread).
    pub body: Vec<Option<usize>>,
    /// Representative robot link of each mechanism link (the body's top link).
    pub links: Vec<Handle<Link>>,
    /// Robot joint of each mechanism joint.
    pub joints: Vec<Handle<Joint>>,
    /// Mechanism joint of each robot joint.
    pub joint_index: Vec<Option<usize>>,
    /// Resolved `link` pulleys.
    pub link_pulleys: Vec<LinkPulley>,
    /// Robot links and joints removed as pulley links.
    pub dropped_links: Vec<bool>,
    pub dropped_joints: Vec<bool>,
}

/// The first joint (document order) naming each link as child.
pub fn parent_joints(robot: &Robot) -> Vec<Option<Handle<Joint>>> {
    let mut out = vec![None; robot.links.len()];
    for (h, j) in robot.joints.iter() {
        if let Some(slot) = j.child.and_then(|c| out.get_mut(c.index())) {
            slot.get_or_insert(h);
        }
    }
    out
}

/// The top link of `link`'s body: climbs fixed parent joints (bounded, so cycles end).
fn body_top(robot: &Robot, parents: &[Option<Handle<Joint>>], link: usize) -> usize {
    let mut cur = link;
    for _ in 0..=robot.links.len() {
        let Some(j) = parents
            .get(cur)
            .copied()
            .flatten()
            .and_then(|h| robot.joints.get(h))
        else {
            break;
        };
        match (j.kind, j.parent) {
            (Some(JointKind::Fixed), Some(p)) if p.index() != cur => cur = p.index(),
            _ => break,
        }
    }
    cur
}

/// Builds the chain; reports `link` pulleys that cannot be resolved (T013).
pub fn build(robot: &Robot, ext: &Extension, diags: &mut Vec<Diagnostic>) -> Chain {
    let parents = parent_joints(robot);
    let mut chain = Chain {
        dropped_links: vec![false; robot.links.len()],
        dropped_joints: vec![false; robot.joints.len()],
        ..Chain::default()
    };
    chain.link_pulleys = link_pulleys(robot, ext, &parents, diags);
    for lp in &chain.link_pulleys {
        if let Some(d) = chain.dropped_joints.get_mut(lp.own.index()) {
            *d = true;
        }
    }
    let tops: Vec<usize> = (0..robot.links.len())
        .map(|l| body_top(robot, &parents, l))
        .collect();
    let pulley_links: Vec<usize> = chain
        .link_pulleys
        .iter()
        .filter_map(|lp| robot.joints.get(lp.own).and_then(|j| j.child))
        .map(|h| h.index())
        .collect();
    for (l, top) in tops.iter().enumerate() {
        if pulley_links.contains(top) {
            if let Some(d) = chain.dropped_links.get_mut(l) {
                *d = true;
            }
        }
    }
    assign_bodies(robot, &mut chain, &tops);
    assign_joints(robot, &mut chain);
    chain
}

fn assign_bodies(robot: &Robot, chain: &mut Chain, tops: &[usize]) {
    chain.body = vec![None; robot.links.len()];
    for (l, &top) in tops.iter().enumerate() {
        let kept = !chain.dropped_links.get(l).copied().unwrap_or(true);
        if let (true, true, Some(slot)) = (top == l, kept, chain.body.get_mut(l)) {
            *slot = Some(chain.links.len());
            chain.links.push(Handle::new(l));
        }
    }
    for (l, &top) in tops.iter().enumerate() {
        let b = chain.body.get(top).copied().flatten();
        if let Some(slot) = chain.body.get_mut(l) {
            *slot = b;
        }
    }
}

fn assign_joints(robot: &Robot, chain: &mut Chain) {
    chain.joint_index = vec![None; robot.joints.len()];
    for (h, j) in robot.joints.iter() {
        let (Some(kind), Some(p), Some(c)) = (j.kind, j.parent, j.child) else {
            continue;
        };
        let body = |l: Handle<Link>| chain.body.get(l.index()).copied().flatten();
        let dropped = chain.dropped_joints.get(h.index()).copied().unwrap_or(true);
        if kind == JointKind::Fixed || dropped || body(p).is_none() || body(c).is_none() {
            continue;
        }
        if let Some(slot) = chain.joint_index.get_mut(h.index()) {
            *slot = Some(chain.joints.len());
        }
        chain.joints.push(h);
    }
}

fn not_coaxial(p: &Pulley, why: String) -> Diagnostic {
    Diagnostic::new(
        codes::LINK_PULLEY_NOT_COAXIAL,
        format!("pulley `{}`: {why}", p.name.value),
    )
    .at(p.span)
    .help("a `link` pulley must hang by a revolute joint whose axis is the same line as an arm joint's axis at the zero configuration; or give `joint=\"…\"` instead")
}

fn link_pulleys(
    robot: &Robot,
    ext: &Extension,
    parents: &[Option<Handle<Joint>>],
    diags: &mut Vec<Diagnostic>,
) -> Vec<LinkPulley> {
    let wanted: Vec<(Handle<Pulley>, Handle<Link>)> = ext
        .pulleys
        .iter()
        .filter_map(|(h, p)| match &p.mount {
            Mount::Link { link: Some(l), .. } => Some((h, *l)),
            _ => None,
        })
        .collect();
    if wanted.is_empty() {
        return Vec::new();
    }
    let none = vec![false; robot.links.len()];
    let axes = match robot_kin(robot, &none, &vec![false; robot.joints.len()])
        .and_then(|k| k.world_axes())
    {
        Ok(a) => a,
        Err(e) => {
            for (h, _) in &wanted {
                if let Some(p) = ext.pulleys.get(*h) {
                    diags.push(not_coaxial(
                        p,
                        format!("cannot compute joint axes, the kinematic tree is invalid ({e})"),
                    ));
                }
            }
            return Vec::new();
        }
    };
    let own_joints: Vec<Option<Handle<Joint>>> = wanted
        .iter()
        .map(|(_, l)| parents.get(l.index()).copied().flatten())
        .collect();
    let mut out = Vec::new();
    for ((h, link), own) in wanted.iter().zip(&own_joints) {
        let Some(p) = ext.pulleys.get(*h) else {
            continue;
        };
        match resolve_one(robot, &axes, *link, *own, &own_joints) {
            Ok((own, arm, flip)) => out.push(LinkPulley {
                pulley: *h,
                own,
                arm,
                flip,
            }),
            Err(why) => diags.push(not_coaxial(p, why)),
        }
    }
    out
}

/// The arm joint of one pulley link: `(own joint, arm joint, flip)` or why not.
fn resolve_one(
    robot: &Robot,
    axes: &[Option<Line>],
    link: Handle<Link>,
    own: Option<Handle<Joint>>,
    own_joints: &[Option<Handle<Joint>>],
) -> Result<(Handle<Joint>, Handle<Joint>, bool), String> {
    let lname = robot.link_name(link);
    let own = own.ok_or_else(|| format!("link `{lname}` has no parent joint"))?;
    let oj = robot.joints.get(own).ok_or("bad joint")?;
    if !oj.kind.is_some_and(JointKind::is_rotational) {
        return Err(format!(
            "link `{lname}` hangs from its parent by joint `{}`, which is not revolute or continuous",
            oj.name.value
        ));
    }
    let own_axis = axes
        .get(own.index())
        .copied()
        .flatten()
        .ok_or("its joint has no axis")?;
    let carrier = oj.parent;
    let mut candidates: Vec<(bool, Handle<Joint>, Sense)> = Vec::new();
    for (h, j) in robot.joints.iter() {
        if own_joints.contains(&Some(h)) || !j.kind.is_some_and(JointKind::is_rotational) {
            continue;
        }
        let Some(axis) = axes.get(h.index()).copied().flatten() else {
            continue;
        };
        if let Some(sense) = coaxial(&own_axis, &axis, &CoaxialTol::default()) {
            let adjacent = carrier.is_some() && (j.parent == carrier || j.child == carrier);
            candidates.push((adjacent, h, sense));
        }
    }
    let best = candidates
        .iter()
        .find(|c| c.0)
        .or(candidates.first())
        .ok_or_else(|| {
            format!(
                "the axis of joint `{}` (link `{lname}`) is coaxial with no arm joint",
                oj.name.value
            )
        })?;
    Ok((own, best.1, best.2 == Sense::Opposite))
}
