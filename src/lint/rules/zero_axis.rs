use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::JointKind;

declare_rule! {
    /// A moving joint's axis is the zero vector.
    ///
    /// ## What it checks
    /// `<axis xyz>` of revolute, continuous, prismatic and planar joints must
    /// not be `0 0 0` (within 1e-12).
    ///
    /// ## Why
    /// The joint has no direction to move in: simulators divide by the axis
    /// length and produce NaN, or refuse the model.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="continuous">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///     <axis xyz="0 0 0"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give the axis a direction, e.g. `xyz="0 0 1"`.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom does not check axes).
    pub static RULE = {
        code: codes::ZERO_AXIS,
        name: "zero-axis",
        check_urdf: Accepts,
        check: Some(check),
    }
}

/// Whether the axis of a joint of this kind matters.
pub(crate) fn axis_used(kind: Option<JointKind>) -> bool {
    matches!(
        kind,
        Some(
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic | JointKind::Planar
        )
    )
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for j in cx.robot.joints.values() {
        let n2: f64 = j.axis.iter().map(|a| a * a).sum();
        if axis_used(j.kind) && n2.sqrt() < 1e-12 {
            out.push(
                Diagnostic::new(
                    codes::ZERO_AXIS,
                    format!("joint `{}` has a zero axis", j.name.value),
                )
                .at_opt(j.axis_span.or(Some(j.span)))
                .help("give the axis a direction, e.g. xyz=\"0 0 1\""),
            );
        }
    }
}
