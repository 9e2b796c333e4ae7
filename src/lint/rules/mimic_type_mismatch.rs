use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::JointKind;

declare_rule! {
    /// A mimic couples joints of incompatible types.
    ///
    /// ## What it checks
    /// Both the follower and the leader must be single-coordinate joints
    /// (revolute, continuous or prismatic), and a rotational joint should
    /// not follow a prismatic one or the other way round. A `<mimic>` on a
    /// fixed joint is meaningless.
    ///
    /// ## Why
    /// `q_f = m·q_l + o` mixes radians and metres, or has no meaning for a
    /// fixed, floating or planar joint. It is a warning, not an error,
    /// because no consumer refuses or misreads the file: urdfdom accepts
    /// it, ros2_control applies `position = m·q_l + o` as written, and
    /// MuJoCo's URDF import maps a mimic to a joint equality and skips,
    /// with a warning, one whose joints are fixed, planar or floating (as
    /// `capstan convert --to mjcf` does, M007).
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <link name="c"/>
    ///   <joint name="slide" type="prismatic">
    ///     <parent link="a"/><child link="b"/>
    ///     <limit lower="0" upper="0.1" effort="10" velocity="1"/>
    ///   </joint>
    ///   <joint name="turn" type="continuous">
    ///     <parent link="b"/><child link="c"/><mimic joint="slide"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Mimic a joint of the same kind; if the coupling really converts
    /// metres to radians, state it with a multiplier and write it as a
    /// tendon coupling instead.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::MIMIC_TYPE_MISMATCH,
        name: "mimic-type-mismatch",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (h, j) in cx.robot.joints.iter() {
        let Some(m) = &j.mimic else { continue };
        let Some(lh) = m.joint.filter(|&l| l != h) else {
            continue;
        };
        let Some(l) = cx.robot.joints.get(lh) else {
            continue;
        };
        let (Some(fk), Some(lk)) = (j.kind, l.kind) else {
            continue;
        };
        if fk == JointKind::Fixed {
            // Harmless but meaningless: every tool ignores it.
            out.push(
                Diagnostic::new(
                    codes::MIMIC_TYPE_MISMATCH,
                    format!("joint `{}` is fixed; its <mimic> is ignored", j.name.value),
                )
                .at(m.span)
                .help("remove the <mimic>, or make the joint move")
                .about(j.node),
            );
            continue;
        }
        let why = if !fk.is_scalar() {
            format!("a {} joint cannot mimic", fk.as_str())
        } else if !lk.is_scalar() {
            format!(
                "the leader `{}` is {}, not a single-coordinate joint",
                l.name.value,
                lk.as_str()
            )
        } else if (fk == JointKind::Prismatic) != (lk == JointKind::Prismatic) {
            format!(
                "{} `{}` follows {} `{}`",
                fk.as_str(),
                j.name.value,
                lk.as_str(),
                l.name.value
            )
        } else {
            continue;
        };
        out.push(
            Diagnostic::new(codes::MIMIC_TYPE_MISMATCH, format!("joint `{}`: {why}", j.name.value))
                .at_opt(m.joint_name.as_ref().map(|n| n.span).or(Some(m.span)))
                .help("mimic joints couple revolute/continuous to revolute/continuous, prismatic to prismatic")
                .about(j.node),
        );
    }
}
