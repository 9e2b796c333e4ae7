use super::transmission_support::tname;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A URDF mimic joint is given command interfaces in ros2_control.
    ///
    /// ## What it checks
    /// A `<joint>` of a `<ros2_control>` block that is a `<mimic>` joint in
    /// the URDF must have no `<command_interface>`, unless it says
    /// `mimic="false"`.
    ///
    /// ## Why
    /// The parser refuses it ("Joint '…' has <mimic> tag and therefore
    /// cannot have command interfaces"): the joint follows its leader, so
    /// nothing may command it.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <link name="c"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <joint name="j2" type="continuous">
    ///     <parent link="b"/><child link="c"/><mimic joint="j1" multiplier="2"/>
    ///   </joint>
    ///   <ros2_control name="rc" type="system">
    ///     <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    ///     <joint name="j1"><command_interface name="position"/></joint>
    ///     <joint name="j2"><command_interface name="position"/></joint>
    ///   </ros2_control>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Keep only `<state_interface>`s on the mimic joint.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores `<ros2_control>`).
    pub static RULE = {
        code: codes::MIMIC_JOINT_COMMANDED,
        name: "mimic-joint-commanded",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for rc in &cx.robot.ros2_control {
        for j in &rc.joints {
            let Some(n) = j.name.as_ref() else { continue };
            let mimic = cx
                .robot
                .joint(&n.value)
                .and_then(|h| cx.robot.joints.get(h))
                .filter(|rj| rj.mimic.is_some());
            let opted_out = j.mimic.as_ref().is_some_and(|m| m.value == "false");
            let Some(ci) = j.command_interfaces.first() else {
                continue;
            };
            if let (Some(rj), false) = (mimic, opted_out) {
                out.push(
                    Diagnostic::new(
                        codes::MIMIC_JOINT_COMMANDED,
                        format!(
                            "joint `{}` is a mimic joint but ros2_control `{}` gives it command interface `{}`",
                            n.value,
                            tname(&rc.name),
                            ci.value
                        ),
                    )
                    .at(ci.span)
                    .about(rj.node)
                    .help("remove its <command_interface>s (or set mimic=\"false\" on the joint)"),
                );
            }
        }
    }
}
