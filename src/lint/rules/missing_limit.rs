use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::JointKind;

declare_rule! {
    /// A revolute or prismatic joint has no `<limit>`, or a limit without
    /// `effort` or `velocity`.
    ///
    /// ## What it checks
    /// The URDF spec requires `<limit>` on revolute and prismatic joints, and
    /// `effort` and `velocity` on every `<limit>`.
    ///
    /// ## Why
    /// urdfdom refuses the file. Without limits, controllers and planners do
    /// not know the joint's range or how hard it may be driven.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="revolute">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Add `<limit lower="-1.57" upper="1.57" effort="10" velocity="2"/>`,
    /// or make the joint `continuous` if it turns without end.
    ///
    /// ## check_urdf
    /// Rejects the file ("Joint [j] is of type REVOLUTE but it does not specify limits";
    /// "joint limit: no effort" / "no velocity").
    pub static RULE = {
        code: codes::MISSING_LIMIT,
        name: "missing-limit",
        check_urdf: Rejects,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for j in cx.robot.joints.values() {
        let needs = matches!(j.kind, Some(JointKind::Revolute | JointKind::Prismatic));
        match &j.limit {
            None if needs => out.push(
                Diagnostic::new(
                    codes::MISSING_LIMIT,
                    format!(
                        "{} joint `{}` has no <limit>",
                        j.kind.map_or("", |k| k.as_str()),
                        j.name.value
                    ),
                )
                .at(j.span)
                .about(j.node)
                .help("add <limit lower=\"…\" upper=\"…\" effort=\"…\" velocity=\"…\"/>"),
            ),
            Some(l) => {
                for (what, written) in [
                    ("effort", l.effort_written),
                    ("velocity", l.velocity_written),
                ] {
                    if !written {
                        out.push(
                            Diagnostic::new(
                                codes::MISSING_LIMIT,
                                format!("the <limit> of joint `{}` has no `{what}`", j.name.value),
                            )
                            .at(l.span)
                            .about(j.node)
                            .help(format!("add {what}=\"…\" (urdfdom requires it)")),
                        );
                    }
                }
            }
            None => {}
        }
    }
}
