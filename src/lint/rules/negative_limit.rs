use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A joint limit has a negative `effort` or `velocity`.
    ///
    /// ## What it checks
    /// `effort` and `velocity` of `<limit>` are magnitudes and must be >= 0.
    ///
    /// ## Why
    /// ros2_control takes the absolute value, MuJoCo builds an invalid force
    /// range, and safety limits computed from them are wrong.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="revolute">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///     <limit lower="-1" upper="1" effort="-10" velocity="1"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Write the magnitude: `effort="10"`.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::NEGATIVE_LIMIT,
        name: "negative-limit",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for j in cx.robot.joints.values() {
        let Some(l) = &j.limit else { continue };
        for (what, v) in [("effort", &l.effort), ("velocity", &l.velocity)] {
            if let Some(v) = v.as_ref().filter(|v| v.value < 0.0) {
                out.push(
                    Diagnostic::new(
                        codes::NEGATIVE_LIMIT,
                        format!(
                            "joint `{}` has a negative {what} limit ({})",
                            j.name.value, v.value
                        ),
                    )
                    .at(v.span)
                    .about(j.node)
                    .help(format!("{what} is a magnitude; write {}", -v.value)),
                );
            }
        }
    }
}
