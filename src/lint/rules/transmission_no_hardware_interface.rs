use super::transmission_support::{is_transmission_interface, tname};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A ROS 1 transmission joint has no `<hardwareInterface>`.
    ///
    /// ## What it checks
    /// Every `<joint>` of a ROS 1 `<transmission>` whose `<type>` is a
    /// `transmission_interface/…` class must have at least one
    /// `<hardwareInterface>` child. Other stacks' transmissions (the old
    /// `pr2_mechanism_model` format of pr2.urdf, vendor plugins) have their
    /// own rules and are not checked.
    ///
    /// ## Why
    /// The ROS 1 transmission parser skips the whole transmission ("No
    /// valid hardware interface element found in joint"), so the joint is
    /// never driven; gazebo_ros_control does the same.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <transmission name="t">
    ///     <type>transmission_interface/SimpleTransmission</type>
    ///     <joint name="j1"/>
    ///     <actuator name="m1"><mechanicalReduction>1</mechanicalReduction></actuator>
    ///   </transmission>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Add `<hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>`
    /// (or the position/velocity interface the controller uses) to the joint.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores transmissions).
    pub static RULE = {
        code: codes::TRANSMISSION_NO_HARDWARE_INTERFACE,
        name: "transmission-no-hardware-interface",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for t in cx
        .robot
        .transmissions
        .iter()
        .filter(|t| is_transmission_interface(t))
    {
        for j in t.joints.iter().filter(|j| j.hardware_interfaces.is_empty()) {
            out.push(
                Diagnostic::new(
                    codes::TRANSMISSION_NO_HARDWARE_INTERFACE,
                    format!(
                        "joint `{}` of transmission `{}` has no <hardwareInterface>",
                        tname(&j.name),
                        tname(&t.name)
                    ),
                )
                .at(j.span)
                .about(t.node)
                .help("add <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>"),
            );
        }
    }
}
