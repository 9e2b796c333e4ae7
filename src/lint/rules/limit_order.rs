use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::JointKind;

declare_rule! {
    /// A joint limit has `lower` greater than `upper`.
    ///
    /// ## What it checks
    /// For revolute and prismatic joints, `lower <= upper`.
    ///
    /// ## Why
    /// The range is empty: MuJoCo drops the limit (treats the joint as
    /// unlimited), planners find no valid configuration.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="revolute">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///     <limit lower="1.0" upper="-1.0" effort="10" velocity="1"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Swap them: `lower="-1.0" upper="1.0"`.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::LIMIT_ORDER,
        name: "limit-order",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for j in cx.robot.joints.values() {
        if !matches!(j.kind, Some(JointKind::Revolute | JointKind::Prismatic)) {
            continue;
        }
        let Some(l) = &j.limit else { continue };
        let (Some(lo), Some(hi)) = (&l.lower, &l.upper) else {
            continue;
        };
        if lo.value > hi.value {
            out.push(
                Diagnostic::new(
                    codes::LIMIT_ORDER,
                    format!(
                        "joint `{}`: lower limit {} is above upper limit {}",
                        j.name.value, lo.value, hi.value
                    ),
                )
                .at(lo.span)
                .about(j.node)
                .also(hi.span, "upper limit")
                .help("swap lower and upper"),
            );
        }
    }
}
