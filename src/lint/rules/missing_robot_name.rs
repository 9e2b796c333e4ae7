use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// `<robot>` has no `name`, or an empty one.
    ///
    /// ## What it checks
    /// The `name` attribute of the root `<robot>` element.
    ///
    /// ## Why
    /// The URDF spec requires it; urdfdom refuses the file, so
    /// robot_state_publisher and every ROS tool built on it fail to load
    /// the robot.
    ///
    /// ## Example
    /// ```xml
    /// <robot>
    ///   <link name="base"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Name the robot: `<robot name="ur3">`.
    ///
    /// ## check_urdf
    /// Rejects the file ("No name given for the robot.").
    pub static RULE = {
        code: codes::MISSING_ROBOT_NAME,
        name: "missing-robot-name",
        check_urdf: Rejects,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let r = cx.robot;
    let missing = r.name.as_ref().is_none_or(|n| n.value.trim().is_empty());
    let is_robot = cx
        .doc
        .root
        .and_then(|id| cx.doc.element(id))
        .is_some_and(|e| e.name == "robot" && e.ns.is_none());
    if missing && is_robot {
        out.push(
            Diagnostic::new(codes::MISSING_ROBOT_NAME, "the robot has no name")
                .at(r.span)
                .with_label("`name` attribute missing or empty")
                .help("add name=\"…\" to <robot>"),
        );
    }
}
