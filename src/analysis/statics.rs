//! Version 1.1 of the extension in the analysis (spec §6): the springs and
//! the tendons' stiffness and control checked against the chain (T019–T022),
//! then the restrained verdict, the maps G and H and the springs over θ.

use super::build::Built;
use crate::coupling::Coupling;
use crate::coupling::statics::{Restraint, Springs, compliance, posture_map, restraint};
use crate::diag::{Diagnostic, codes};
use crate::graph::Element;
use crate::model::{Control, ExtElement, Extension, JointKind, Robot};
use nalgebra::DMatrix;

/// A spring on a mechanism joint: stiffness and rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointSpring {
    pub stiffness: f64,
    pub rest: f64,
}

/// How one input row is actuated (1.1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputPhysics {
    /// The tendon's stiffness (N/m), if elastic.
    pub stiffness: Option<f64>,
    /// `control="position"`.
    pub position: bool,
}

/// What version 1.1 adds to a coupling analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Statics {
    /// K and θ₀ over the θ columns.
    pub springs: Springs,
    pub restraint: Restraint,
    /// G (θ × inputs), when NᵀKN is positive definite.
    pub compliance: Option<DMatrix<f64>>,
    /// H (θ × inputs), when it exists.
    pub posture_map: Option<DMatrix<f64>>,
    /// Per input row of M.
    pub inputs: Vec<InputPhysics>,
}

/// Checks every spring against the chain and returns the spring of each
/// mechanism joint (T019 fixed joint or a `link` pulley's own joint, T020 a
/// second spring on a joint); checks `control="position"` has a stiffness
/// (T021).
pub fn springs(
    robot: &Robot,
    ext: &Extension,
    b: &Built,
    diags: &mut Vec<Diagnostic>,
) -> Vec<Option<JointSpring>> {
    let mut out: Vec<Option<JointSpring>> = vec![None; b.mech.joints.len()];
    let mut first: Vec<Option<crate::source::Span>> = vec![None; robot.joints.len()];
    for s in &ext.springs {
        let Some(h) = s.joint else { continue };
        let Some(joint) = robot.joints.get(h) else {
            continue;
        };
        let name = &joint.name.value;
        let at = s.joint_name.as_ref().map_or(s.span, |n| n.span);
        if let Some(prev) = first.get(h.index()).copied().flatten() {
            diags.push(
                Diagnostic::new(
                    codes::DUPLICATE_SPRING,
                    format!("joint `{name}` has a second spring"),
                )
                .at(at)
                .with_label("second spring")
                .also(prev, "first spring here")
                .help("give one <capstan:spring> per joint; springs in parallel add their stiffnesses"),
            );
            continue;
        }
        if let Some(slot) = first.get_mut(h.index()) {
            *slot = Some(at);
        }
        let why = match joint.kind {
            Some(JointKind::Fixed) => Some(format!("joint `{name}` is fixed")),
            Some(JointKind::Floating | JointKind::Planar) => Some(format!(
                "joint `{name}` has more than one degree of freedom"
            )),
            _ if b
                .chain
                .dropped_joints
                .get(h.index())
                .copied()
                .unwrap_or(false) =>
            {
                Some(format!(
                    "joint `{name}` carries a `link` pulley and is not part of the chain"
                ))
            }
            _ => None,
        };
        if let Some(why) = why {
            diags.push(
                Diagnostic::new(
                    codes::SPRING_BAD_JOINT,
                    format!("a spring on a joint that cannot take one: {why}"),
                )
                .at(at)
                .with_label("not a joint of the chain")
                .help("put springs on revolute, continuous or prismatic joints of the chain"),
            );
            continue;
        }
        let (Some(k), Some(i)) = (
            s.stiffness.as_ref(),
            b.chain.joint_index.get(h.index()).copied().flatten(),
        ) else {
            continue;
        };
        if let Some(slot) = out.get_mut(i) {
            *slot = Some(JointSpring {
                stiffness: k.value,
                rest: s.rest.as_ref().map_or(0.0, |r| r.value),
            });
        }
    }
    position_needs_stiffness(ext, diags);
    out
}

fn position_needs_stiffness(ext: &Extension, diags: &mut Vec<Diagnostic>) {
    for t in ext.tendons.values() {
        let Some(c) = t.actuator.as_ref().and_then(|a| a.control.as_ref()) else {
            continue;
        };
        if c.value == Control::Position && t.stiffness.is_none() {
            diags.push(
                Diagnostic::new(
                    codes::POSITION_WITHOUT_STIFFNESS,
                    format!(
                        "tendon `{}` has a position actuator but no `stiffness`",
                        t.name.value
                    ),
                )
                .at(c.span)
                .with_label("position control needs an elastic tendon")
                .also(t.name.span, "this tendon")
                .help("give the tendon's stiffness in N/m (stiffness=\"2000\"), or use control=\"force\""),
            );
        }
    }
}

/// T022 for every spring on a joint that is in the chain but not in θ (no
/// tendon or drive reaches it).
pub fn unused_springs(
    robot: &Robot,
    ext: &Extension,
    b: &Built,
    c: &Coupling,
    per_joint: &[Option<JointSpring>],
    diags: &mut Vec<Diagnostic>,
) {
    for s in &ext.springs {
        let Some(h) = s.joint else { continue };
        let Some(i) = b.chain.joint_index.get(h.index()).copied().flatten() else {
            continue;
        };
        if per_joint.get(i).copied().flatten().is_none() || c.joints.contains(&i) {
            continue;
        }
        let name = robot.joints.get(h).map_or("", |j| j.name.value.as_str());
        diags.push(
            Diagnostic::new(
                codes::SPRING_OUTSIDE_ANALYSIS,
                format!(
                    "the spring on `{name}` acts on a joint no tendon or drive reaches: the analysis leaves it out"
                ),
            )
            .at(s.joint_name.as_ref().map_or(s.span, |n| n.span))
            .with_label("not a joint of θ")
            .help("MJCF still gets the spring; route a tendon over the joint to analyse it"),
        );
    }
}

/// The statics of coupling `c`: springs over θ, the verdict and the maps.
pub fn statics(
    ext: &Extension,
    b: &Built,
    c: &Coupling,
    per_joint: &[Option<JointSpring>],
) -> Statics {
    let spring = |j: usize| per_joint.get(j).copied().flatten();
    let springs = Springs {
        stiffness: c
            .joints
            .iter()
            .map(|&j| spring(j).map_or(0.0, |s| s.stiffness))
            .collect(),
        rest: c
            .joints
            .iter()
            .map(|&j| spring(j).map_or(0.0, |s| s.rest))
            .collect(),
    };
    let inputs = c
        .inputs
        .iter()
        .map(|i| input_physics(ext, b, i.element))
        .collect();
    Statics {
        restraint: restraint(c, &springs.stiffness),
        compliance: compliance(c, &springs.stiffness),
        posture_map: posture_map(c, &springs.stiffness),
        springs,
        inputs,
    }
}

fn input_physics(ext: &Extension, b: &Built, element: usize) -> InputPhysics {
    let Some(Element::Tendon(_)) = b.mech.elements.get(element) else {
        return InputPhysics::default();
    };
    let Some(ExtElement::Tendon(h)) = b.elements.get(element) else {
        return InputPhysics::default();
    };
    let Some(t) = ext.tendons.get(*h) else {
        return InputPhysics::default();
    };
    InputPhysics {
        stiffness: t.stiffness.as_ref().map(|k| k.value),
        position: t
            .actuator
            .as_ref()
            .and_then(|a| a.control.as_ref())
            .is_some_and(|c| c.value == Control::Position),
    }
}
