use super::transmission_support::tname;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A ros2_control transmission's joint is not declared in its block.
    ///
    /// ## What it checks
    /// Every `<joint>` of a `<transmission>` inside `<ros2_control>` must
    /// also be a `<joint>` of the same `<ros2_control>` block. (A name that
    /// is not a joint of the robot at all is U030.)
    ///
    /// ## Why
    /// The parser throws "Transmission '…' declared joint '…' is not
    /// available in component" and the hardware is not loaded.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <ros2_control name="rc" type="system">
    ///     <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    ///     <transmission name="t">
    ///       <plugin>transmission_interface/SimpleTransmission</plugin>
    ///       <actuator name="m1" role="actuator1"/>
    ///       <joint name="j1" role="joint1"/>
    ///     </transmission>
    ///   </ros2_control>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Declare the joint in the block:
    /// `<joint name="j1"><command_interface name="position"/></joint>`.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores `<ros2_control>`).
    pub static RULE = {
        code: codes::TRANSMISSION_JOINT_NOT_DECLARED,
        name: "transmission-joint-not-declared",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for rc in &cx.robot.ros2_control {
        let declared: Vec<&str> = rc
            .joints
            .iter()
            .filter_map(|j| j.name.as_ref().map(|n| n.value.as_str()))
            .collect();
        for t in &rc.transmissions {
            for j in &t.joints {
                let Some(n) = j.name.as_ref() else { continue };
                if declared.contains(&n.value.as_str()) || cx.robot.joint(&n.value).is_none() {
                    continue;
                }
                out.push(
                    Diagnostic::new(
                        codes::TRANSMISSION_JOINT_NOT_DECLARED,
                        format!(
                            "transmission `{}` drives joint `{}`, which ros2_control `{}` does not declare",
                            tname(&t.name),
                            n.value,
                            tname(&rc.name)
                        ),
                    )
                    .at(n.span)
                    .about(t.node)
                    .help(format!("add <joint name=\"{}\"> with its interfaces to the block", n.value)),
                );
            }
        }
    }
}
