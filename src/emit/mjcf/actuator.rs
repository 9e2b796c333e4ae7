//! ROS transmissions → MJCF actuators (formats.md §3.5–3.7).
//!
//! `SimpleTransmission` becomes `<motor joint gear>`: actuator→joint
//! τj = n·τa, so `gear = n`. ROS 1 takes n from the actuator's
//! `<mechanicalReduction>`, ros2_control from the joint's
//! `<mechanical_reduction>` (default 1), as their loaders do.
//!
//! The 2×2 transmissions are exact with fixed tendons, their joints and
//! actuators taken in role order (`joint1`/`joint2`, `actuator1`/
//! `actuator2`) when every item has such a role, else document order;
//! reductions are the items' own (default 1):
//! - `DifferentialTransmission`: actuator k on the fixed tendon
//!   `jr1·q1 ± jr2·q2` (+ for k = 1) with `gear = ark`;
//! - `FourBarLinkageTransmission`: actuator 1 on joint 1 with
//!   `gear = ar1·jr1`, actuator 2 on the fixed tendon `q1 + jr2·q2` with
//!   `gear = ar2`.
//!
//! The moment rows are then ∂xa/∂xj of the ros2_control maps. Offsets have
//! no gear equivalent and are dropped.

use super::omit::Omitted;
use super::parts::Parts;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Num, Robot, Ros2TransmissionItem, Spanned};
use crate::source::Span;
use crate::xml::NodeId;

/// A transmission joint or actuator.
#[derive(Clone, Copy)]
struct Item<'a> {
    name: Option<&'a str>,
    role: Option<&'a str>,
    reduction: Option<f64>,
}

/// One transmission, ROS 1 or ros2_control.
struct Trans<'a> {
    span: Span,
    node: NodeId,
    label: &'a str,
    plugin: &'a str,
    ros1: bool,
    joints: Vec<Item<'a>>,
    actuators: Vec<Item<'a>>,
}

fn item<'a>(
    name: &'a Option<Spanned<String>>,
    role: &'a Option<Spanned<String>>,
    n: &Num,
) -> Item<'a> {
    Item {
        name: name.as_ref().map(|s| s.value.as_str()),
        role: role.as_ref().map(|s| s.value.as_str()),
        reduction: n.as_ref().map(|v| v.value),
    }
}

fn label<'a>(acts: &[Item<'a>], name: &'a Option<Spanned<String>>) -> &'a str {
    acts.first()
        .and_then(|a| a.name)
        .or(name.as_ref().map(|n| n.value.as_str()))
        .unwrap_or("?")
}

fn ros2_items(v: &[Ros2TransmissionItem]) -> Vec<Item<'_>> {
    v.iter()
        .map(|j| item(&j.name, &j.role, &j.mechanical_reduction))
        .collect()
}

/// Every transmission of the robot, ROS 1 first.
fn transmissions(robot: &Robot) -> Vec<Trans<'_>> {
    let mut out = Vec::new();
    for t in &robot.transmissions {
        let joints: Vec<Item> = t
            .joints
            .iter()
            .map(|j| item(&j.name, &j.role, &j.mechanical_reduction))
            .collect();
        let actuators: Vec<Item> = t
            .actuators
            .iter()
            .map(|a| item(&a.name, &a.role, &a.mechanical_reduction))
            .collect();
        out.push(Trans {
            span: t.span,
            node: t.node,
            label: label(&actuators, &t.name),
            plugin: t.kind.as_ref().map_or("", |k| k.value.as_str()),
            ros1: true,
            joints,
            actuators,
        });
    }
    for t in robot.ros2_control.iter().flat_map(|b| &b.transmissions) {
        let actuators = ros2_items(&t.actuators);
        out.push(Trans {
            span: t.span,
            node: t.node,
            label: label(&actuators, &t.name),
            plugin: t.plugin.as_ref().map_or("", |k| k.value.as_str()),
            ros1: false,
            joints: ros2_items(&t.joints),
            actuators,
        });
    }
    out
}

/// Actuators (and their fixed tendons) for the robot's transmissions, but
/// those `omitted` leaves out (their findings say so).
pub fn actuators(robot: &Robot, omitted: &Omitted, parts: &mut Parts, diags: &mut Vec<Diagnostic>) {
    for t in transmissions(robot) {
        let on_omitted_joint = t
            .joints
            .iter()
            .any(|j| j.name.is_some_and(|n| omitted.joint_actuators.contains(n)));
        if omitted.transmissions.contains(&t.node) || on_omitted_joint {
            continue;
        }
        let done = if t.plugin.ends_with("SimpleTransmission") {
            simple(robot, &t, parts)
        } else if t.plugin.ends_with("DifferentialTransmission") {
            two_by_two(robot, &t, parts, false)
        } else if t.plugin.ends_with("FourBarLinkageTransmission") {
            two_by_two(robot, &t, parts, true)
        } else {
            Err(format!(
                "transmission `{}` ({}): only Simple, Differential and FourBarLinkage transmissions become actuators",
                t.label, t.plugin
            ))
        };
        if let Err(why) = done {
            diags.push(Diagnostic::new(codes::MJCF_TRANSMISSION_SKIPPED, why).at(t.span));
        }
    }
}

/// The robot's scalar joint called `name`.
fn scalar_joint<'a>(
    robot: &'a Robot,
    t: &Trans<'_>,
    name: Option<&str>,
) -> Result<&'a str, String> {
    name.and_then(|j| robot.joint(j).and_then(|h| robot.joints.get(h)))
        .filter(|j| j.kind.is_some_and(|k| k.is_scalar()))
        .map(|j| j.name.value.as_str())
        .ok_or_else(|| {
            format!(
                "transmission `{}`: a joint is not a revolute, continuous or prismatic joint of the robot",
                t.label
            )
        })
}

/// A nonzero reduction (default 1).
fn reduction(t: &Trans<'_>, i: Option<&Item<'_>>) -> Result<f64, String> {
    let n = i.and_then(|i| i.reduction).unwrap_or(1.0);
    if n == 0.0 || !n.is_finite() {
        return Err(format!(
            "transmission `{}`: mechanical reduction {n}",
            t.label
        ));
    }
    Ok(n)
}

fn simple(robot: &Robot, t: &Trans<'_>, parts: &mut Parts) -> Result<(), String> {
    let one_to_one = t.joints.len() == 1
        && if t.ros1 {
            t.actuators.len() == 1
        } else {
            t.actuators.len() <= 1
        };
    if !one_to_one {
        return Err(format!(
            "transmission `{}` ({}): a SimpleTransmission needs one joint and one actuator",
            t.label, t.plugin
        ));
    }
    let joint = scalar_joint(robot, t, t.joints.first().and_then(|j| j.name))?;
    let from = if t.ros1 {
        t.actuators.first()
    } else {
        t.joints.first()
    };
    let gear = reduction(t, from)?;
    let el = parts.motor(t.label, ("joint", joint), gear);
    parts.actuators.push(el);
    Ok(())
}

/// Two items in role order (`{prefix}1`, `{prefix}2`) when all have those
/// roles, else document order.
fn ordered<'a>(items: &[Item<'a>], prefix: &str) -> Option<[Item<'a>; 2]> {
    let [a, b] = items else { return None };
    let role = |i: &Item<'_>| {
        i.role
            .and_then(|r| r.strip_prefix(prefix))
            .map(str::to_owned)
    };
    match (role(a).as_deref(), role(b).as_deref()) {
        (Some("2"), Some("1")) => Some([*b, *a]),
        _ => Some([*a, *b]),
    }
}

fn two_by_two(
    robot: &Robot,
    t: &Trans<'_>,
    parts: &mut Parts,
    four_bar: bool,
) -> Result<(), String> {
    let (Some(js), Some(acts)) = (
        ordered(&t.joints, "joint"),
        ordered(&t.actuators, "actuator"),
    ) else {
        return Err(format!(
            "transmission `{}` ({}): needs exactly two joints and two actuators",
            t.label, t.plugin
        ));
    };
    let q1 = scalar_joint(robot, t, js[0].name)?;
    let q2 = scalar_joint(robot, t, js[1].name)?;
    if q1 == q2 {
        return Err(format!(
            "transmission `{}`: both joints are `{q1}`",
            t.label
        ));
    }
    let (jr1, jr2) = (reduction(t, Some(&js[0]))?, reduction(t, Some(&js[1]))?);
    let (ar1, ar2) = (reduction(t, Some(&acts[0]))?, reduction(t, Some(&acts[1]))?);
    let n1 = acts[0].name.unwrap_or(t.label);
    let n2 = acts[1].name.unwrap_or(t.label);
    if four_bar {
        let el = parts.motor(n1, ("joint", q1), ar1 * jr1);
        parts.actuators.push(el);
        let tendon = parts.fixed(n2, &[(q1, 1.0), (q2, jr2)]);
        let el = parts.motor(n2, ("tendon", &tendon), ar2);
        parts.actuators.push(el);
    } else {
        for (name, sign, ar) in [(n1, 1.0, ar1), (n2, -1.0, ar2)] {
            let tendon = parts.fixed(name, &[(q1, jr1), (q2, sign * jr2)]);
            let el = parts.motor(name, ("tendon", &tendon), ar);
            parts.actuators.push(el);
        }
    }
    Ok(())
}
