use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A joint axis is not a unit vector.
    ///
    /// ## What it checks
    /// `<axis xyz>` of a moving joint should have length 1 (within 1e-6).
    ///
    /// ## Why
    /// The spec says the axis is normalised; tools disagree on whether they
    /// normalise it (urdfdom does not, MuJoCo does), so velocities, limits of
    /// prismatic joints and tendon coefficients may differ between them.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="continuous">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///     <axis xyz="0 0 2"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Normalise it: `xyz="0 0 1"`.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::NON_UNIT_AXIS,
        name: "non-unit-axis",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for j in cx.robot.joints.values() {
        let n = j.axis.iter().map(|a| a * a).sum::<f64>().sqrt();
        if super::zero_axis::axis_used(j.kind) && n >= 1e-12 && (n - 1.0).abs() > 1e-6 {
            let u: Vec<String> = j.axis.iter().map(|a| format!("{}", a / n)).collect();
            out.push(
                Diagnostic::new(
                    codes::NON_UNIT_AXIS,
                    format!("joint `{}` has an axis of length {n}, not 1", j.name.value),
                )
                .at_opt(j.axis_span.or(Some(j.span)))
                .help(format!("normalise it: xyz=\"{}\"", u.join(" "))),
            );
        }
    }
}
