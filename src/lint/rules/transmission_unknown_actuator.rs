use super::transmission_support::{derived, tname};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::Spanned;
use crate::xml::NodeId;

declare_rule! {
    /// A transmission names an actuator the tendon extension does not declare.
    ///
    /// ## What it checks
    /// When the robot has the tendon extension, every actuator of a ROS 1
    /// or ros2_control transmission must be a `<capstan:actuator>` or a
    /// `<capstan:drive>` of the extension.
    ///
    /// ## Why
    /// The extension says which motors exist and how they pull the joints;
    /// a transmission on another name drives a motor the mechanism does
    /// not have (usually a renamed actuator).
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:capstan="urn:capstan:tendon:1">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <capstan:drive joint="j1" name="m1"/>
    ///   <transmission name="t">
    ///     <type>transmission_interface/SimpleTransmission</type>
    ///     <joint name="j1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    ///     <actuator name="motor"><mechanicalReduction>1</mechanicalReduction></actuator>
    ///   </transmission>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Use the extension's actuator name (`m1`).
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores transmissions and the extension).
    pub static RULE = {
        code: codes::TRANSMISSION_UNKNOWN_ACTUATOR,
        name: "transmission-unknown-actuator",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(d) = derived(cx) else { return };
    let known: Vec<&str> = d.plan.actuators.iter().map(|a| a.name.as_str()).collect();
    let mut report = |n: &Option<Spanned<String>>, owner: &str, node: NodeId| {
        if let Some(n) = n.as_ref().filter(|n| !known.contains(&n.value.as_str())) {
            out.push(
                Diagnostic::new(
                    codes::TRANSMISSION_UNKNOWN_ACTUATOR,
                    format!(
                        "transmission `{owner}` names actuator `{}`, which the tendon extension does not declare",
                        n.value
                    ),
                )
                .at(n.span)
                .with_label("no such actuator")
                .note(format!("actuators: {}", known.join(", ")))
                .about(node),
            );
        }
    };
    for t in &cx.robot.transmissions {
        for a in &t.actuators {
            report(&a.name, tname(&t.name), t.node);
        }
    }
    for rc in &cx.robot.ros2_control {
        for t in &rc.transmissions {
            for a in &t.actuators {
                report(&a.name, tname(&t.name), t.node);
            }
        }
    }
}
