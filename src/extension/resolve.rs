//! Resolving the extension's names once: pulley names (unique), joint and
//! link names against the robot, wrap pulleys against the pulleys.

use super::attrs::Sink;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{
    Arena, ByName, Extension, Handle, Joint, Link, Mount, Pulley, Robot, Spanned, Tendon,
};
use crate::source::Span;
use std::collections::HashMap;
use std::fmt;

/// Resolves every name of `ext`; unknown and duplicate names are reported.
/// Every lookup is a hash-map probe: a 1000-joint chain has 500,000
/// pulleys and wraps (issue 14 item 1).
pub fn resolve(robot: &Robot, ext: &mut Extension, sink: &mut Sink) {
    let Extension {
        tendons,
        pulleys,
        springs,
        drives,
        ..
    } = ext;
    // The pulley index borrows the names from the pulleys (no copy of
    // 500,000 names): the mounts are resolved into a list while it lives
    // and written back after, in the same order of diagnostics.
    let (pulley_names, first) = index_pulleys(pulleys, sink);
    check_tendon_names(tendons, sink);
    let names = Names::of(robot);
    let mounts = resolve_mounts(pulleys, &names, sink);
    // Wraps mostly name the pulley defined right after the one the wrap
    // before named (a generated chain lists its pulleys in routing order):
    // that one is tried first, and taken when it has the name and is its
    // first definition (what the map holds), before hashing the name and
    // probing a map of 500,000 entries at random.
    let mut next = 0usize;
    for h in tendons.handles() {
        let Some(t) = tendons.get_mut(h) else {
            continue;
        };
        for w in &mut t.wraps {
            let Some(n) = &w.pulley_name else { continue };
            let guess = Handle::<Pulley>::new(next);
            w.pulley = match pulleys.get(guess) {
                Some(p) if first.get(next) == Some(&true) && p.name.value == n.value => Some(guess),
                _ => pulley_names.get(n.value.as_bytes()).copied(),
            };
            next = w.pulley.map_or(0, |p| p.index() + 1);
            if w.pulley.is_none() {
                sink.push(unknown(
                    "pulley",
                    n,
                    "define <capstan:pulley name=\"…\"/> or fix the name",
                ));
            }
        }
        for v in &mut t.vias {
            if let Some(n) = &v.link_name {
                v.link = names.link(n, sink);
            }
        }
    }
    drop(pulley_names);
    set_mounts(pulleys, mounts);
    for s in springs.iter_mut() {
        if let Some(n) = &s.joint_name {
            s.joint = names.joint(n, sink);
        }
    }
    for h in drives.handles() {
        let Some(d) = drives.get_mut(h) else {
            continue;
        };
        if let Some(n) = &d.joint_name {
            d.joint = names.joint(n, sink);
        }
    }
}

/// A pulley's mount and `fixed_to` link, resolved while the pulley index
/// borrows the pulleys, written back after.
struct Resolved {
    mount: MountTo,
    fixed_to: Option<Option<Handle<Link>>>,
}

enum MountTo {
    Joint(Option<Handle<Joint>>),
    Link(Option<Handle<Link>>),
    Invalid,
}

/// Each pulley's names resolved, in pulley order with their diagnostics.
fn resolve_mounts(pulleys: &Arena<Pulley>, names: &Names<'_>, sink: &mut Sink) -> Vec<Resolved> {
    pulleys
        .values()
        .map(|p| Resolved {
            mount: match &p.mount {
                Mount::Joint { name, .. } => MountTo::Joint(names.joint(name, sink)),
                Mount::Link { name, .. } => MountTo::Link(names.link(name, sink)),
                Mount::Invalid => MountTo::Invalid,
            },
            fixed_to: p
                .fixed_to
                .as_deref()
                .map(|(name, _)| names.link(name, sink)),
        })
        .collect()
}

/// Writes [`resolve_mounts`]'s answers into the pulleys.
fn set_mounts(pulleys: &mut Arena<Pulley>, resolved: Vec<Resolved>) {
    for (p, r) in pulleys.values_mut().zip(resolved) {
        match (&mut p.mount, r.mount) {
            (Mount::Joint { joint, .. }, MountTo::Joint(h)) => *joint = h,
            (Mount::Link { link, .. }, MountTo::Link(h)) => *link = h,
            _ => {}
        }
        if let (Some((_, link)), Some(h)) = (p.fixed_to.as_deref_mut(), r.fixed_to) {
            *link = h;
        }
    }
}

fn unknown<N: fmt::Display>(what: &str, n: &Spanned<N>, help: &str) -> Diagnostic {
    Diagnostic::new(
        codes::TENDON_UNKNOWN_NAME,
        format!("there is no {what} called `{}`", n.value),
    )
    .at(n.span)
    .with_label(format!("unknown {what}"))
    .help(help.to_string())
}

/// The robot's joint and link names as hash maps (the first definition
/// of a name wins, as in `Robot::joint` and `Robot::link`), seeded foldhash:
/// every pulley looks up its joint.
struct Names<'a> {
    joints: ByName<'a, Joint>,
    links: ByName<'a, Link>,
}

impl<'a> Names<'a> {
    fn of(robot: &'a Robot) -> Self {
        Names {
            joints: robot
                .joint_names
                .handles()
                .map(|h| (robot.joint_name(h).as_bytes(), h))
                .collect(),
            links: robot
                .link_names
                .handles()
                .map(|h| (robot.link_name(h).as_bytes(), h))
                .collect(),
        }
    }

    fn joint<N: AsRef<[u8]> + fmt::Display>(
        &self,
        n: &Spanned<N>,
        sink: &mut Sink,
    ) -> Option<Handle<Joint>> {
        find(&self.joints, n, "joint", sink)
    }

    fn link<N: AsRef<[u8]> + fmt::Display>(
        &self,
        n: &Spanned<N>,
        sink: &mut Sink,
    ) -> Option<Handle<Link>> {
        find(&self.links, n, "link", sink)
    }
}

/// The item named `n` (by its bytes: a [`crate::model::Name`]'s are not checked as
/// UTF-8 again, for the 500,000 pulleys of a 1000-joint chain); an unknown
/// `what` is reported.
fn find<T, N: AsRef<[u8]> + fmt::Display>(
    map: &ByName<'_, T>,
    n: &Spanned<N>,
    what: &str,
    sink: &mut Sink,
) -> Option<Handle<T>> {
    let h = map.get(n.value.as_ref()).copied();
    if h.is_none() {
        sink.push(unknown(what, n, &format!("name a <{what}> of this robot")));
    }
    h
}

/// The pulleys by name (the first definition of a name wins) and whether
/// each pulley is that first definition; a duplicate is reported.
fn index_pulleys<'e>(
    pulleys: &'e Arena<Pulley>,
    sink: &mut Sink,
) -> (ByName<'e, Pulley>, Vec<bool>) {
    let mut map = foldhash::HashMap::with_capacity_and_hasher(pulleys.len(), Default::default());
    let mut first = Vec::with_capacity(pulleys.len());
    for (h, p) in pulleys.iter() {
        match map.entry(p.name.value.as_bytes()) {
            std::collections::hash_map::Entry::Occupied(e) => {
                let first_span = pulleys.get(*e.get()).map(|f| f.name.span);
                sink.push(duplicate("pulley", &p.name, first_span));
                first.push(false);
            }
            std::collections::hash_map::Entry::Vacant(e) => {
                e.insert(h);
                first.push(true);
            }
        }
    }
    (map, first)
}

fn check_tendon_names(tendons: &Arena<Tendon>, sink: &mut Sink) {
    let mut seen: HashMap<&str, Span> = HashMap::with_capacity(tendons.len());
    for t in tendons.values() {
        if let Some(&first) = seen.get(t.name.value.as_str()) {
            sink.push(duplicate("tendon", &t.name, Some(first)));
        } else {
            seen.insert(&t.name.value, t.name.span);
        }
    }
}

fn duplicate<N: fmt::Display>(what: &str, n: &Spanned<N>, first: Option<Span>) -> Diagnostic {
    let mut d = Diagnostic::new(
        codes::TENDON_DUPLICATE_NAME,
        format!("{what} name `{}` is used twice", n.value),
    )
    .at(n.span)
    .with_label("second definition")
    .help(format!("rename one; {what} names must be unique"));
    if let Some(s) = first {
        d = d.also(s, "first defined here");
    }
    d
}
