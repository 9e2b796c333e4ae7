//! `<joint>` and its children, and resolving parent/child link names.

use super::values::Ctx;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{
    Calibration, Dynamics, Joint, JointKind, Limit, Mimic, Robot, SafetyController,
};
use crate::xml::{Element, NodeId};

pub fn read_joint(cx: &mut Ctx<'_>, id: NodeId, el: Element<'_>) -> Option<Joint> {
    let name = cx.req_str(el, "name", "a <joint>")?;
    let what = format!("joint `{}`", name.value);
    let (kind, kind_span) = joint_kind(cx, el, &what);
    let origin = cx.origin(id);
    let (axis, axis_span) = axis(cx, id);
    let parent_name = link_ref(cx, id, "parent", &what);
    let child_name = link_ref(cx, id, "child", &what);
    let limit = cx.child(id, "limit").map(|(_, l)| Limit {
        span: l.start_tag(),
        lower: cx.num(l, "lower"),
        upper: cx.num(l, "upper"),
        effort: cx.num(l, "effort"),
        velocity: cx.num(l, "velocity"),
    });
    let dynamics = cx.child(id, "dynamics").map(|(_, d)| Dynamics {
        span: d.start_tag(),
        damping: cx.num(d, "damping"),
        friction: cx.num(d, "friction"),
    });
    let mimic = cx.child(id, "mimic").map(|(_, m)| Mimic {
        span: m.start_tag(),
        joint_name: cx.req_str(m, "joint", "a <mimic>"),
        joint: None,
        multiplier: cx.num(m, "multiplier"),
        offset: cx.num(m, "offset"),
    });
    let safety = safety_controller(cx, id);
    let calibration = cx.child(id, "calibration").map(|(_, c)| Calibration {
        span: c.start_tag(),
        rising: cx.num(c, "rising"),
        falling: cx.num(c, "falling"),
        reference_position: cx.num(c, "reference_position"),
    });
    Some(Joint {
        name,
        span: el.start_tag(),
        node: id,
        kind,
        kind_span,
        origin,
        axis,
        axis_span,
        parent: None,
        parent_name,
        child: None,
        child_name,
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
    what: &str,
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
fn axis(cx: &mut Ctx<'_>, id: NodeId) -> ([f64; 3], Option<crate::source::Span>) {
    match cx.child(id, "axis") {
        Some((_, ael)) => match cx.vec::<3>(ael, "xyz") {
            Some((v, s)) => (v, Some(s)),
            None => ([1.0, 0.0, 0.0], Some(ael.start_tag())),
        },
        None => ([1.0, 0.0, 0.0], None),
    }
}

fn safety_controller(cx: &mut Ctx<'_>, id: NodeId) -> Option<SafetyController> {
    cx.child(id, "safety_controller")
        .map(|(_, s)| SafetyController {
            span: s.start_tag(),
            soft_lower_limit: cx.num(s, "soft_lower_limit"),
            soft_upper_limit: cx.num(s, "soft_upper_limit"),
            k_position: cx.num(s, "k_position"),
            k_velocity: cx.req_num(s, "k_velocity", "a <safety_controller>"),
        })
}

fn link_ref(
    cx: &mut Ctx<'_>,
    id: NodeId,
    which: &str,
    what: &str,
) -> Option<crate::model::Spanned<String>> {
    match cx.child(id, which) {
        Some((_, el)) => cx.req_str(el, "link", &format!("the <{which}> of {what}")),
        None => {
            if let Some(el) = cx.doc.element(id) {
                cx.missing(el, &format!("<{which} link=\"…\"> element"), what);
            }
            None
        }
    }
}

/// Resolves parent/child link names and mimic joint names to handles.
pub fn resolve_links(cx: &mut Ctx<'_>, robot: &mut Robot) {
    let links = robot.link_names.clone();
    let joints = robot.joint_names.clone();
    for h in robot.joints.handles() {
        let Some(j) = robot.joints.get_mut(h) else {
            continue;
        };
        for (which, name, slot) in [
            ("parent", &j.parent_name, &mut j.parent),
            ("child", &j.child_name, &mut j.child),
        ] {
            let Some(n) = name else { continue };
            *slot = links.get(&n.value).copied();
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
        if let Some(m) = &mut j.mimic {
            m.joint = m
                .joint_name
                .as_ref()
                .and_then(|n| joints.get(&n.value).copied());
        }
    }
}
