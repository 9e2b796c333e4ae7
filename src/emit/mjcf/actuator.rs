//! ROS transmissions → MJCF actuators.
//!
//! `SimpleTransmission` (ROS 1 `<transmission>` and ros2_control) becomes
//! `<motor joint gear>`: actuator→joint τj = n·τa, so `gear = n`. ROS 1
//! takes n from the actuator's `<mechanicalReduction>`, ros2_control from
//! the joint's `<mechanical_reduction>` (default 1), as their loaders do
//! (formats.md §3.5–3.7). Offsets have no gear equivalent and are
//! dropped; Differential and FourBar transmissions (fixed tendons) are
//! not written yet and are reported.

use super::names::NameSet;
use super::xml::{El, num};
use crate::diag::Diagnostic;
use crate::lint::codes;
use crate::model::{Num, Robot, Spanned};
use crate::source::Span;

/// One transmission reduced to what a motor needs.
struct Simple<'a> {
    span: Span,
    name: Option<&'a Spanned<String>>,
    plugin: Option<&'a str>,
    joint: Option<&'a str>,
    gear: &'a Num,
    one_to_one: bool,
}

/// `<actuator>` for the robot's transmissions.
pub fn actuators(robot: &Robot, diags: &mut Vec<Diagnostic>) -> El {
    let mut out = El::new("actuator");
    let mut names = NameSet::default();
    let ros1 = robot.transmissions.iter().map(|t| Simple {
        span: t.span,
        name: t
            .actuators
            .first()
            .and_then(|a| a.name.as_ref())
            .or(t.name.as_ref()),
        plugin: t.kind.as_ref().map(|k| k.value.as_str()),
        joint: t
            .joints
            .first()
            .and_then(|j| j.name.as_ref())
            .map(|n| n.value.as_str()),
        gear: t
            .actuators
            .first()
            .map_or(&None, |a| &a.mechanical_reduction),
        one_to_one: t.joints.len() == 1 && t.actuators.len() == 1,
    });
    let ros2 = robot
        .ros2_control
        .iter()
        .flat_map(|b| &b.transmissions)
        .map(|t| Simple {
            span: t.span,
            name: t
                .actuators
                .first()
                .and_then(|a| a.name.as_ref())
                .or(t.name.as_ref()),
            plugin: t.plugin.as_ref().map(|k| k.value.as_str()),
            joint: t
                .joints
                .first()
                .and_then(|j| j.name.as_ref())
                .map(|n| n.value.as_str()),
            gear: t.joints.first().map_or(&None, |j| &j.mechanical_reduction),
            one_to_one: t.joints.len() == 1 && t.actuators.len() <= 1,
        });
    for t in ros1.chain(ros2) {
        match motor(robot, &t, &mut names) {
            Ok(el) => out.push(el),
            Err(why) => {
                diags.push(Diagnostic::warning(codes::MJCF_TRANSMISSION_SKIPPED, why).at(t.span))
            }
        }
    }
    out
}

fn motor(robot: &Robot, t: &Simple<'_>, names: &mut NameSet) -> Result<El, String> {
    let label = t.name.map_or("?", |n| n.value.as_str());
    let plugin = t.plugin.unwrap_or("");
    if !plugin.ends_with("SimpleTransmission") || !t.one_to_one {
        return Err(format!(
            "transmission `{label}` ({plugin}): only one-joint SimpleTransmissions become actuators so far"
        ));
    }
    let joint = t
        .joint
        .and_then(|j| robot.joint(j).and_then(|h| robot.joints.get(h)))
        .filter(|j| j.kind.is_some_and(|k| k.is_scalar()))
        .ok_or_else(|| format!("transmission `{label}`: its joint is not a revolute, continuous or prismatic joint of the robot"))?;
    let gear = t.gear.as_ref().map_or(1.0, |g| g.value);
    if gear == 0.0 {
        return Err(format!("transmission `{label}`: mechanical reduction 0"));
    }
    let name = names.claim(label);
    let mut el = El::new("motor")
        .attr("name", name)
        .attr("joint", &joint.name.value);
    if gear != 1.0 {
        el.set("gear", num(gear));
    }
    Ok(el)
}
