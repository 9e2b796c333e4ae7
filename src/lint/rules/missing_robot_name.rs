use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// `<robot>` has no `name` attribute.
    ///
    /// ## What it checks
    /// The root `<robot>` element must have a `name` attribute. An empty
    /// `name=""` is not reported: urdfdom accepts it (`model.cpp` refuses
    /// only a missing attribute; check_urdf prints "robot name is: " and
    /// parses the file), and so does MuJoCo's importer.
    ///
    /// ## Why
    /// The URDF spec requires it; urdfdom refuses the file ("No name given
    /// for the robot."), so robot_state_publisher and every ROS tool built
    /// on it fail to load the robot.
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
    let missing = r.name.is_none();
    let is_robot = cx
        .doc
        .root
        .and_then(|id| cx.doc.element(id))
        .is_some_and(|e| e.name() == "robot" && e.ns().is_none());
    if missing && is_robot {
        out.push(
            Diagnostic::new(codes::MISSING_ROBOT_NAME, "the robot has no name")
                .at(r.span)
                .with_label("no `name` attribute")
                .help("add name=\"…\" to <robot>"),
        );
    }
}
