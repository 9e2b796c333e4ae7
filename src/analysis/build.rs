//! From the extension IR and the chain to a [`graph::Mechanism`] in document
//! order, keeping the maps back to the IR for diagnostics.

use super::chain::Chain;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::graph::{self, ActuatorSpec, ChainJoint, Element, Mechanism, PulleySpec, TendonSpec};
use crate::model::{
    Drive, ExtElement, Extension, Handle, JointKind, Mount, Pulley, Robot, Tendon, TendonType,
};

/// The mechanism and where each of its items came from.
#[derive(Debug, Clone, Default)]
pub struct Built {
    pub mech: Mechanism,
    pub chain: Chain,
    /// Extension pulley of each mechanism pulley.
    pub pulleys: Vec<Handle<Pulley>>,
    /// Mechanism pulley of each extension pulley and whether its senses flip.
    pub pulley_index: Vec<Option<(usize, bool)>>,
    /// Extension element of each mechanism element.
    pub elements: Vec<ExtElement>,
    /// Something was left out because of a problem already reported.
    pub incomplete: bool,
}

/// Builds the mechanism; items with reported problems are left out.
pub fn build(robot: &Robot, ext: &Extension, chain: Chain, diags: &mut Vec<Diagnostic>) -> Built {
    let mut b = Built {
        chain,
        pulley_index: vec![None; ext.pulleys.len()],
        ..Built::default()
    };
    b.mech.links = b
        .chain
        .links
        .iter()
        .map(|&l| robot.link_name(l).to_string())
        .collect();
    b.mech.joints = b
        .chain
        .joints
        .iter()
        .filter_map(|&h| robot.joints.get(h))
        .map(|j| ChainJoint {
            name: j.name.value.to_string(),
            parent: link_of(&b.chain, j.parent),
            child: link_of(&b.chain, j.child),
            revolute: j.kind.is_some_and(JointKind::is_rotational),
        })
        .collect();
    // At most one entry per pulley and per element: sized up front, not
    // grown by doubling (500,000 pulleys in a 1000-joint chain).
    b.mech.pulleys.reserve_exact(ext.pulleys.len());
    b.pulleys.reserve_exact(ext.pulleys.len());
    b.mech.elements.reserve_exact(ext.elements.len());
    b.elements.reserve_exact(ext.elements.len());
    for (h, p) in ext.pulleys.iter() {
        add_pulley(robot, ext, &mut b, h, p, diags);
    }
    for &e in &ext.elements {
        let el = match e {
            ExtElement::Tendon(h) => ext.tendons.get(h).and_then(|t| tendon(&mut b, t)),
            ExtElement::Drive(h) => ext.drives.get(h).and_then(|d| drive(robot, &b, d, diags)),
        };
        match el {
            Some(el) => {
                b.mech.elements.push(el);
                b.elements.push(e);
            }
            None => b.incomplete = true,
        }
    }
    b
}

fn link_of(chain: &Chain, l: Option<Handle<crate::model::Link>>) -> usize {
    l.and_then(|l| chain.body.get(l.index()).copied().flatten())
        .unwrap_or(usize::MAX)
}

/// Why a robot joint is not a mechanism joint a pulley or drive can use.
fn joint_problem(robot: &Robot, chain: &Chain, j: Handle<crate::model::Joint>) -> Option<String> {
    let joint = robot.joints.get(j)?;
    if joint.kind == Some(JointKind::Fixed) {
        return Some(format!("joint `{}` is fixed", joint.name.value));
    }
    if chain
        .dropped_joints
        .get(j.index())
        .copied()
        .unwrap_or(false)
    {
        return Some(format!(
            "joint `{}` carries a `link` pulley and is not part of the chain",
            joint.name.value
        ));
    }
    None
}

fn not_revolute(span: crate::source::Span, what: String, why: String) -> Diagnostic {
    Diagnostic::new(
        codes::TENDON_JOINT_NOT_REVOLUTE,
        format!("{what} is on a joint that cannot turn: {why}"),
    )
    .at(span)
    .help("pulleys and drives need a revolute or continuous joint of the chain")
}

fn mech_joint(
    robot: &Robot,
    b: &Built,
    p: &Pulley,
    diags: &mut Vec<Diagnostic>,
) -> Option<(usize, bool)> {
    match &p.mount {
        Mount::Joint { joint: Some(j), .. } => {
            if let Some(why) = joint_problem(robot, &b.chain, *j) {
                diags.push(not_revolute(
                    p.span,
                    format!("pulley `{}`", p.name.value),
                    why,
                ));
                return None;
            }
            b.chain
                .joint_index
                .get(j.index())
                .copied()
                .flatten()
                .map(|i| (i, false))
        }
        _ => None,
    }
}

fn add_pulley(
    robot: &Robot,
    _ext: &Extension,
    b: &mut Built,
    h: Handle<Pulley>,
    p: &Pulley,
    diags: &mut Vec<Diagnostic>,
) {
    let joint = match &p.mount {
        Mount::Link { .. } => {
            let lp = b
                .chain
                .link_pulleys
                .iter()
                .find(|lp| lp.pulley == h)
                .copied();
            lp.and_then(|lp| {
                b.chain
                    .joint_index
                    .get(lp.arm.index())
                    .copied()
                    .flatten()
                    .map(|i| (i, lp.flip))
            })
        }
        _ => mech_joint(robot, b, p, diags),
    };
    let (Some((joint, flip)), Some(radius)) = (joint, p.radius.as_ref()) else {
        return;
    };
    let fixed_to = match p.fixed_to.as_deref() {
        None => None,
        Some((_, None)) => return,
        Some((n, Some(l))) => match b.chain.body.get(l.index()).copied().flatten() {
            Some(body) => Some(body),
            None => {
                diags.push(
                    Diagnostic::new(
                        codes::PULLEY_FIXED_TO_NOT_ON_JOINT,
                        format!(
                            "pulley `{}` is fixed to link `{}`, which is a pulley link, not a link of the chain",
                            p.name.value, n.value
                        ),
                    )
                    .at(n.span),
                );
                return;
            }
        },
    };
    let Some(slot) = b.pulley_index.get_mut(h.index()) else {
        return;
    };
    *slot = Some((b.mech.pulleys.len(), flip));
    b.pulleys.push(h);
    b.mech.pulleys.push(PulleySpec {
        name: p.name.value.clone(),
        joint,
        radius: radius.value,
        fixed_to,
    });
}

fn tendon(b: &mut Built, t: &Tendon) -> Option<Element> {
    let kind = match t.kind? {
        TendonType::Open => graph::TendonKind::Open,
        TendonType::Endless => graph::TendonKind::Endless,
    };
    let mut wraps = Vec::with_capacity(t.wraps.len());
    for w in &t.wraps {
        let (pulley, flip) = b.pulley_index.get(w.pulley?.index()).copied().flatten()?;
        let sense = w.sense.as_ref()?.value;
        wraps.push(graph::Wrap {
            pulley,
            sense: if flip { -sense } else { sense },
        });
    }
    let actuator = t.actuator.as_ref().map(|a| ActuatorSpec {
        name: a.name.as_ref().map_or(String::new(), |n| n.value.clone()),
        reduction: a.reduction.as_ref().map_or(1.0, |v| v.value),
        max_tension: a.max_tension.as_ref().map(|v| v.value),
        max_torque: a.max_torque.as_ref().map(|v| v.value),
    });
    Some(Element::Tendon(TendonSpec {
        name: t.name.value.clone(),
        kind,
        wraps,
        actuator,
    }))
}

fn drive(robot: &Robot, b: &Built, d: &Drive, diags: &mut Vec<Diagnostic>) -> Option<Element> {
    let j = d.joint?;
    if let Some(why) = joint_problem(robot, &b.chain, j) {
        diags.push(not_revolute(
            d.span,
            format!("drive `{}`", d.display_name()),
            why,
        ));
        return None;
    }
    let joint = b.chain.joint_index.get(j.index()).copied().flatten()?;
    Some(Element::Drive {
        name: d.display_name().to_string(),
        joint,
    })
}
