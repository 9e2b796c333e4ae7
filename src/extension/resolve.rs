//! Resolving the extension's names once: pulley names (unique), joint and
//! link names against the robot, wrap pulleys against the pulleys.

use super::attrs::Sink;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Extension, Mount, Robot, Spanned};
use crate::source::Span;
use std::collections::BTreeMap;

/// Resolves every name of `ext`; unknown and duplicate names are reported.
pub fn resolve(robot: &Robot, ext: &mut Extension, sink: &mut Sink) {
    index_pulleys(ext, sink);
    check_tendon_names(ext, sink);
    for h in ext.pulleys.handles() {
        let Some(p) = ext.pulleys.get_mut(h) else {
            continue;
        };
        match &mut p.mount {
            Mount::Joint { name, joint } => *joint = joint_ref(robot, name, sink),
            Mount::Link { name, link } => *link = link_ref(robot, name, sink),
            Mount::Invalid => {}
        }
        if let Some((name, link)) = &mut p.fixed_to {
            *link = link_ref(robot, name, sink);
        }
    }
    let names = ext.pulley_names.clone();
    for h in ext.tendons.handles() {
        let Some(t) = ext.tendons.get_mut(h) else {
            continue;
        };
        for w in &mut t.wraps {
            let Some(n) = &w.pulley_name else { continue };
            w.pulley = names.get(&n.value).copied();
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
                v.link = link_ref(robot, n, sink);
            }
        }
    }
    for s in &mut ext.springs {
        if let Some(n) = &s.joint_name {
            s.joint = joint_ref(robot, n, sink);
        }
    }
    for h in ext.drives.handles() {
        let Some(d) = ext.drives.get_mut(h) else {
            continue;
        };
        if let Some(n) = &d.joint_name {
            d.joint = joint_ref(robot, n, sink);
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

fn joint_ref(
    robot: &Robot,
    n: &Spanned<String>,
    sink: &mut Sink,
) -> Option<crate::model::Handle<crate::model::Joint>> {
    let h = robot.joint(&n.value);
    if h.is_none() {
        sink.push(unknown("joint", n, "name a <joint> of this robot"));
    }
    h
}

fn link_ref(
    robot: &Robot,
    n: &Spanned<String>,
    sink: &mut Sink,
) -> Option<crate::model::Handle<crate::model::Link>> {
    let h = robot.link(&n.value);
    if h.is_none() {
        sink.push(unknown("link", n, "name a <link> of this robot"));
    }
    h
}

fn index_pulleys(ext: &mut Extension, sink: &mut Sink) {
    let mut map = BTreeMap::new();
    for (h, p) in ext.pulleys.iter() {
        if let Some(&first) = map.get(&p.name.value) {
            let first_span = ext.pulleys.get(first).map(|f| f.name.span);
            sink.push(duplicate("pulley", &p.name, first_span));
        } else {
            map.insert(p.name.value.clone(), h);
        }
    }
    ext.pulley_names = map;
}

fn check_tendon_names(ext: &Extension, sink: &mut Sink) {
    let mut seen: BTreeMap<&str, Span> = BTreeMap::new();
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
