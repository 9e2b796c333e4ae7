use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::Spanned;
use crate::xml::NodeId;

declare_rule! {
    /// A transmission or ros2_control block names a joint that does not exist.
    ///
    /// ## What it checks
    /// The `<joint name>` of every ROS 1 `<transmission>`, and of every
    /// `<joint>` and transmission `<joint>` in a `<ros2_control>` block,
    /// must name a joint of the robot.
    ///
    /// ## Why
    /// ros2_control refuses to start the hardware interface ("joint … not
    /// found"), Gazebo plugins drive nothing; usually a joint was renamed.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <transmission name="t">
    ///     <type>transmission_interface/SimpleTransmission</type>
    ///     <joint name="joint1">
    ///       <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    ///     </joint>
    ///     <actuator name="m1"><mechanicalReduction>1</mechanicalReduction></actuator>
    ///   </transmission>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Use the joint's name (`j1`).
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores transmissions).
    pub static RULE = {
        code: codes::TRANSMISSION_UNKNOWN_JOINT,
        name: "transmission-unknown-joint",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let mut report = |name: &Option<Spanned<String>>, owner: &str, node: NodeId| {
        if let Some(n) = name {
            if cx.robot.joint(&n.value).is_none() {
                out.push(
                    Diagnostic::new(
                        codes::TRANSMISSION_UNKNOWN_JOINT,
                        format!(
                            "{owner} names joint `{}`, which is not a joint of the robot",
                            n.value
                        ),
                    )
                    .at(n.span)
                    .with_label("no such joint")
                    .about(node),
                );
            }
        }
    };
    for t in &cx.robot.transmissions {
        let owner = format!(
            "transmission `{}`",
            t.name.as_ref().map_or("?", |n| n.value.as_str())
        );
        for j in &t.joints {
            report(&j.name, &owner, t.node);
        }
    }
    for rc in &cx.robot.ros2_control {
        let owner = format!(
            "ros2_control `{}`",
            rc.name.as_ref().map_or("?", |n| n.value.as_str())
        );
        for j in &rc.joints {
            report(&j.name, &owner, rc.node);
        }
        for t in &rc.transmissions {
            let owner = format!(
                "ros2_control transmission `{}`",
                t.name.as_ref().map_or("?", |n| n.value.as_str())
            );
            for j in &t.joints {
                report(&j.name, &owner, t.node);
            }
        }
    }
}
