//! `<joint>` and its children, and resolving parent/child link names.

use super::ByName;
use super::values::Ctx;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{
    Arena, Calibration, Dynamics, Joint, JointKind, Limit, Link, Mimic, NameIndex, SafetyController,
};
use crate::xml::{Element, NodeId};

/// "joint `name`", written only when a diagnostic needs it.
#[derive(Clone, Copy)]
struct JointWhat<'a>(&'a str);

impl std::fmt::Display for JointWhat<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "joint `{}`", self.0)
    }
}

/// The children a `<joint>` reads, in the order of [`JointChildren`]'s slots.
const JOINT_CHILDREN: [&str; 9] = [
    "origin",
    "axis",
    "parent",
    "child",
    "limit",
    "dynamics",
    "mimic",
    "safety_controller",
    "calibration",
];

/// The first child element of each name in [`JOINT_CHILDREN`] (no
/// namespace), found in one walk of the children instead of one walk per name.
struct JointChildren<'d>([Option<Element<'d>>; 9]);

impl<'d> JointChildren<'d> {
    fn find(cx: &Ctx<'d>, id: NodeId) -> JointChildren<'d> {
        let mut found = [None; 9];
        for (_, e) in cx.doc.child_elements(id) {
            if e.ns().is_some() {
                continue;
            }
            let name = e.name();
            if let Some(slot) = JOINT_CHILDREN
                .iter()
                .position(|&n| n == name)
                .and_then(|i| found.get_mut(i))
                && slot.is_none()
            {
                *slot = Some(e);
            }
        }
        JointChildren(found)
    }
    fn get(&self, local: &str) -> Option<Element<'d>> {
        let i = JOINT_CHILDREN.iter().position(|&n| n == local)?;
        self.0.get(i).copied().flatten()
    }
}

pub fn read_joint(cx: &mut Ctx<'_>, id: NodeId, el: Element<'_>) -> Option<Joint> {
    let name = cx.req_str(el, "name", "a <joint>")?;
    let what = JointWhat(&name.value);
    let (kind, kind_span) = joint_kind(cx, el, what);
    let kids = JointChildren::find(cx, id);
    let origin = cx.origin_of(kids.get("origin"));
    let (axis, axis_span) = axis(cx, kids.get("axis"));
    let parent_name = link_ref(cx, el, kids.get("parent"), "parent", what);
    let child_name = link_ref(cx, el, kids.get("child"), "child", what);
    let limit = kids.get("limit").map(|l| Limit {
        span: l.start_tag(),
        lower: cx.num(l, "lower"),
        upper: cx.num(l, "upper"),
        effort: cx.num(l, "effort"),
        velocity: cx.num(l, "velocity"),
        effort_written: l.attr("effort").is_some(),
        velocity_written: l.attr("velocity").is_some(),
    });
    let dynamics = kids.get("dynamics").map(|d| {
        Box::new(Dynamics {
            span: d.start_tag(),
            damping: cx.num(d, "damping"),
            friction: cx.num(d, "friction"),
        })
    });
    let mimic = kids.get("mimic").map(|m| {
        Box::new(Mimic {
            span: m.start_tag(),
            joint_name: cx.req_str(m, "joint", "a <mimic>"),
            joint: None,
            multiplier: cx.num(m, "multiplier"),
            offset: cx.num(m, "offset"),
        })
    });
    let safety = kids.get("safety_controller").map(|s| {
        Box::new(SafetyController {
            span: s.start_tag(),
            soft_lower_limit: cx.num(s, "soft_lower_limit"),
            soft_upper_limit: cx.num(s, "soft_upper_limit"),
            k_position: cx.num(s, "k_position"),
            k_velocity: cx.req_num(s, "k_velocity", "a <safety_controller>"),
        })
    });
    let calibration = kids.get("calibration").map(|c| {
        Box::new(Calibration {
            span: c.start_tag(),
            rising: cx.num(c, "rising"),
            falling: cx.num(c, "falling"),
            reference_position: cx.num(c, "reference_position"),
        })
    });
    Some(Joint {
        name: name.into_name(),
        span: el.start_tag(),
        node: id,
        kind,
        kind_span,
        origin,
        axis,
        axis_span,
        parent: None,
        parent_name: parent_name.map(crate::model::Spanned::into_name),
        child: None,
        child_name: child_name.map(crate::model::Spanned::into_name),
        limit,
        dynamics,
        mimic,
        safety,
        calibration,
    })
}

/// The `type` attribute and its span (U007 when missing, U008 when unknown).
fn joint_kind(
    cx: &mut Ctx<'_>,
    el: Element<'_>,
    what: JointWhat<'_>,
) -> (Option<JointKind>, Option<crate::source::Span>) {
    let Some(a) = el.attr("type") else {
        cx.missing(el, "attribute `type`", what);
        return (None, None);
    };
    let k = JointKind::parse(a.value());
    if k.is_none() {
        cx.push(
            Diagnostic::new(
                codes::UNKNOWN_JOINT_TYPE,
                format!("{what} has unknown type `{}`", a.value()),
            )
            .at(a.value_span())
            .help("use revolute, continuous, prismatic, fixed, floating or planar"),
        );
    }
    (k, Some(a.value_span()))
}

/// `<axis xyz>` (x when absent or malformed) and the span it came from.
fn axis(cx: &mut Ctx<'_>, ael: Option<Element<'_>>) -> ([f64; 3], Option<crate::source::Span>) {
    match ael {
        Some(ael) => match cx.vec::<3>(ael, "xyz") {
            Some((v, s)) => (v, Some(s)),
            None => ([1.0, 0.0, 0.0], Some(ael.start_tag())),
        },
        None => ([1.0, 0.0, 0.0], None),
    }
}

fn link_ref(
    cx: &mut Ctx<'_>,
    joint: Element<'_>,
    el: Option<Element<'_>>,
    which: &str,
    what: JointWhat<'_>,
) -> Option<crate::model::Spanned<String>> {
    match el {
        Some(el) => cx.req_str(el, "link", format_args!("the <{which}> of {what}")),
        None => {
            cx.missing(joint, format_args!("<{which} link=\"…\"> element"), what);
            None
        }
    }
}

/// Resolves parent/child link names to handles.
pub fn resolve_links(cx: &mut Ctx<'_>, joints: &mut Arena<Joint>, links: &ByName<'_, Link>) {
    for j in joints.values_mut() {
        for (which, name, slot) in [
            ("parent", &j.parent_name, &mut j.parent),
            ("child", &j.child_name, &mut j.child),
        ] {
            let Some(n) = name else { continue };
            *slot = links.get(n.value.as_bytes()).copied();
            if slot.is_none() {
                cx.push(
                    Diagnostic::new(
                        codes::JOINT_MISSING_LINK,
                        format!(
                            "joint `{}` names {which} link `{}`, which is not defined",
                            j.name.value, n.value
                        ),
                    )
                    .at(n.span)
                    .with_label("no such link")
                    .help(format!(
                        "define <link name=\"{}\"/> or fix the name",
                        n.value
                    )),
                );
            }
        }
    }
}

/// Resolves mimic joint names to handles (the few mimics found first: the
/// index looks names up in the arena being written).
pub fn resolve_mimics(joints: &mut Arena<Joint>, names: &NameIndex<Joint>) {
    let found: Vec<_> = joints
        .iter()
        .filter_map(|(h, j)| {
            let m = j.mimic.as_ref()?;
            let n = m.joint_name.as_ref()?;
            Some((h, names.get(joints, &n.value)))
        })
        .collect();
    for (h, target) in found {
        if let Some(m) = joints.get_mut(h).and_then(|j| j.mimic.as_mut()) {
            m.joint = target;
        }
    }
}
