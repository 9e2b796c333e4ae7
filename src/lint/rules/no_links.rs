use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// The robot has no links.
    ///
    /// ## What it checks
    /// A `<robot>` must hold at least one `<link>`.
    ///
    /// ## Why
    /// There is nothing to simulate or display; often the result of a xacro
    /// expansion whose macros were never called.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Add the links, or call the macros that define them.
    ///
    /// ## check_urdf
    /// Rejects the file ("No link elements found in urdf file").
    pub static RULE = {
        code: codes::NO_LINKS,
        name: "no-links",
        check_urdf: Rejects,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let is_robot = cx
        .doc
        .root
        .and_then(|r| cx.doc.element(r))
        .is_some_and(|e| e.name() == "robot" && e.ns().is_none());
    if is_robot && cx.robot.links.is_empty() {
        out.push(Diagnostic::new(codes::NO_LINKS, "the robot has no links").at(cx.robot.span));
    }
}
