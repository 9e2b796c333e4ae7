//! Resolving the extension's names once: pulley names (unique), joint and
//! link names against the robot, wrap pulleys against the pulleys.

use super::attrs::Sink;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Extension, Handle, Joint, Link, Mount, Pulley, Robot, Spanned};
use crate::source::Span;
use std::collections::HashMap;

/// Resolves every name of `ext`; unknown and duplicate names are reported.
/// Every lookup is a hash-map probe: a 1000-joint chain has 500,000
/// pulleys and wraps (issue 14 item 1).
pub fn resolve(robot: &Robot, ext: &mut Extension, sink: &mut Sink) {
    let first = index_pulleys(ext, sink);
    check_tendon_names(ext, sink);
    let names = Names::of(robot);
    for h in ext.pulleys.handles() {
        let Some(p) = ext.pulleys.get_mut(h) else {
            continue;
        };
        match &mut p.mount {
            Mount::Joint { name, joint } => *joint = names.joint(name, sink),
            Mount::Link { name, link } => *link = names.link(name, sink),
            Mount::Invalid => {}
        }
        if let Some((name, link)) = &mut p.fixed_to {
            *link = names.link(name, sink);
        }
    }
    let Extension {
        tendons,
        pulleys,
        pulley_names,
        ..
    } = &mut *ext;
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
                _ => pulley_names.get(n.value.as_str()).copied(),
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
    for s in &mut ext.springs {
        if let Some(n) = &s.joint_name {
            s.joint = names.joint(n, sink);
        }
    }
    for h in ext.drives.handles() {
        let Some(d) = ext.drives.get_mut(h) else {
            continue;
        };
        if let Some(n) = &d.joint_name {
            d.joint = names.joint(n, sink);
        }
    }
}

fn unknown(what: &str, n: &Spanned<String>, help: &str) -> Diagnostic {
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
    joints: foldhash::HashMap<&'a str, Handle<Joint>>,
    links: foldhash::HashMap<&'a str, Handle<Link>>,
}

impl<'a> Names<'a> {
    fn of(robot: &'a Robot) -> Self {
        Names {
            joints: robot
                .joint_names
                .iter()
                .map(|(k, &h)| (k.as_str(), h))
                .collect(),
            links: robot
                .link_names
                .iter()
                .map(|(k, &h)| (k.as_str(), h))
                .collect(),
        }
    }

    fn joint(&self, n: &Spanned<String>, sink: &mut Sink) -> Option<Handle<Joint>> {
        let h = self.joints.get(n.value.as_str()).copied();
        if h.is_none() {
            sink.push(unknown("joint", n, "name a <joint> of this robot"));
        }
        h
    }

    fn link(&self, n: &Spanned<String>, sink: &mut Sink) -> Option<Handle<Link>> {
        let h = self.links.get(n.value.as_str()).copied();
        if h.is_none() {
            sink.push(unknown("link", n, "name a <link> of this robot"));
        }
        h
    }
}

/// Fills `ext.pulley_names`; whether each pulley is the first definition
/// of its name (the one the map holds).
fn index_pulleys(ext: &mut Extension, sink: &mut Sink) -> Vec<bool> {
    let mut map =
        foldhash::HashMap::with_capacity_and_hasher(ext.pulleys.len(), Default::default());
    let mut first = Vec::with_capacity(ext.pulleys.len());
    for (h, p) in ext.pulleys.iter() {
        // One hash and probe per pulley (the entry API needs the key
        // owned, so a duplicate's name is cloned in vain: those are errors).
        match map.entry(p.name.value.clone()) {
            std::collections::hash_map::Entry::Occupied(e) => {
                let first_span = ext.pulleys.get(*e.get()).map(|f| f.name.span);
                sink.push(duplicate("pulley", &p.name, first_span));
                first.push(false);
            }
            std::collections::hash_map::Entry::Vacant(e) => {
                e.insert(h);
                first.push(true);
            }
        }
    }
    ext.pulley_names = map;
    first
}

fn check_tendon_names(ext: &Extension, sink: &mut Sink) {
    let mut seen: HashMap<&str, Span> = HashMap::with_capacity(ext.tendons.len());
    for t in ext.tendons.values() {
        if let Some(&first) = seen.get(t.name.value.as_str()) {
            sink.push(duplicate("tendon", &t.name, Some(first)));
        } else {
            seen.insert(&t.name.value, t.name.span);
        }
    }
}

fn duplicate(what: &str, n: &Spanned<String>, first: Option<Span>) -> Diagnostic {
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
