use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// `<mimic joint>` names a joint that does not exist.
    ///
    /// ## What it checks
    /// The `joint` attribute of `<mimic>` must name a joint of the robot.
    ///
    /// ## Why
    /// The follower is then driven by nothing: ros2_control refuses the
    /// robot, simulators leave the joint free.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="continuous">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///     <mimic joint="leader"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Name the leading joint correctly.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom does not resolve mimic joints).
    pub static RULE = {
        code: codes::MIMIC_UNKNOWN_JOINT,
        name: "mimic-unknown-joint",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for j in cx.robot.joints.values() {
        let Some(m) = &j.mimic else { continue };
        let Some(name) = &m.joint_name else { continue };
        if m.joint.is_none() {
            out.push(
                Diagnostic::new(
                    codes::MIMIC_UNKNOWN_JOINT,
                    format!(
                        "joint `{}` mimics `{}`, which is not a joint",
                        j.name.value, name.value
                    ),
                )
                .at(name.span)
                .about(j.node)
                .with_label("no such joint"),
            );
        }
    }
}
