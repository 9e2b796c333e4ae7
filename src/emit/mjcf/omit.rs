//! What the MJCF writer leaves out for findings whose code says they only
//! degrade MJCF ([`Effect::Degrades`]): each finding's anchor names the
//! element, and the warning it becomes says what was left out. A finding
//! about none of the parts its code may leave out blocks instead.

use crate::diag::codes::{Effect, Output, Part};
use crate::diag::{Anchor, Diagnostic};
use crate::model::Robot;
use crate::xml::NodeId;
use std::collections::BTreeSet;

/// The elements left out, by node.
#[derive(Debug, Default)]
pub struct Omitted {
    /// ROS 1 and ros2_control transmissions: no actuator.
    pub transmissions: BTreeSet<NodeId>,
    /// URDF joints none of whose transmissions become actuators.
    pub joint_actuators: BTreeSet<String>,
    /// `<visual>`s not written.
    pub visuals: BTreeSet<NodeId>,
    /// `<visual>`s written without a colour.
    pub colours: BTreeSet<NodeId>,
    /// Joints written without their `<limit>`.
    pub limits: BTreeSet<NodeId>,
    /// Mimic joints without an equality.
    pub equalities: BTreeSet<NodeId>,
}

fn node(a: Anchor) -> NodeId {
    NodeId(a.0)
}

impl Omitted {
    /// Leaves out what `d` is about, if it is one of `parts`; returns what
    /// was left out, or `None` when `d` is about none of them.
    pub fn place(&mut self, robot: &Robot, d: &Diagnostic, parts: &[Part]) -> Option<String> {
        parts
            .iter()
            .find_map(|&p| self.place_part(robot, d.anchor.map(node), p))
    }

    fn place_part(&mut self, robot: &Robot, at: Option<NodeId>, part: Part) -> Option<String> {
        if !part.anchored() {
            return Some(part.describe().to_string());
        }
        let at = at?;
        match part {
            Part::Actuator => self.actuator(robot, at),
            Part::Visual | Part::Colour => {
                let link = robot
                    .links
                    .values()
                    .find(|l| l.visuals.iter().any(|v| v.node == at))?;
                if part == Part::Visual {
                    self.visuals.insert(at);
                    Some(format!("a visual of link `{}`", link.name.value))
                } else {
                    self.colours.insert(at);
                    Some(format!(
                        "the colour of a visual of link `{}`",
                        link.name.value
                    ))
                }
            }
            Part::Limit | Part::Equality => {
                let j = robot.joints.values().find(|j| j.node == at)?;
                if part == Part::Limit {
                    self.limits.insert(at);
                    Some(format!(
                        "the limit of joint `{}` (written unlimited)",
                        j.name.value
                    ))
                } else {
                    self.equalities.insert(at);
                    Some(format!("the equality of mimic joint `{}`", j.name.value))
                }
            }
            Part::RobotName | Part::LaterMaterials | Part::Constraint | Part::ExtraMaterials => {
                None
            }
        }
    }

    fn actuator(&mut self, robot: &Robot, at: NodeId) -> Option<String> {
        let name = |n: &Option<crate::model::Spanned<String>>| {
            n.as_ref().map_or("?", |n| n.value.as_str()).to_string()
        };
        if let Some(t) = robot.transmissions.iter().find(|t| t.node == at) {
            self.transmissions.insert(at);
            return Some(format!("the actuator of transmission `{}`", name(&t.name)));
        }
        let ros2 = robot.ros2_control.iter().flat_map(|rc| &rc.transmissions);
        if let Some(t) = ros2.clone().find(|t| t.node == at) {
            self.transmissions.insert(at);
            return Some(format!("the actuator of transmission `{}`", name(&t.name)));
        }
        if let Some(j) = robot.joints.values().find(|j| j.node == at) {
            self.joint_actuators.insert(j.name.value.to_string());
            return Some(format!("every actuator of joint `{}`", j.name.value));
        }
        let rc = robot.ros2_control.iter().find(|rc| rc.node == at)?;
        Some(format!(
            "nothing (the joints of ros2_control `{}` are not MJCF)",
            name(&rc.name)
        ))
    }
}

/// The MJCF effect of `d` when it degrades (`None` otherwise).
pub fn degrades(d: &Diagnostic) -> Option<&'static [Part]> {
    match d.code.effect(Output::Mjcf) {
        Effect::Degrades(parts) => Some(parts),
        _ => None,
    }
}
