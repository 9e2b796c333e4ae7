use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// No link is free of a parent joint, so the tree has no root.
    ///
    /// ## What it checks
    /// At least one link must not be the child of any joint.
    ///
    /// ## Why
    /// Without a root there is no base to place the robot in the world;
    /// every link is in a cycle.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
    ///   <joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Remove the joint that makes the base a child.
    ///
    /// ## check_urdf
    /// Rejects the file ("No root link found. The robot xml is not a valid tree.").
    pub static RULE = {
        code: codes::NO_ROOT,
        name: "no-root",
        check_urdf: Rejects,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if !cx.robot.links.is_empty() && cx.roots().is_empty() {
        out.push(
            Diagnostic::new(
                codes::NO_ROOT,
                "no root link: every link is the child of a joint",
            )
            .at(cx.robot.span)
            .help("one link (the base) must not be the child of any joint"),
        );
    }
}
