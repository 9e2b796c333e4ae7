use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A joint mimics itself.
    ///
    /// ## What it checks
    /// `<mimic joint>` must name another joint.
    ///
    /// ## Why
    /// `q = m·q + o` either locks the joint (m ≠ 1) or says nothing, and
    /// ros2_control rejects it.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="continuous">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///     <mimic joint="j"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Name the joint this one follows, or remove `<mimic>`.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::MIMIC_SELF,
        name: "mimic-self",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (h, j) in cx.robot.joints.iter() {
        let Some(m) = &j.mimic else { continue };
        if m.joint == Some(h) {
            out.push(
                Diagnostic::new(
                    codes::MIMIC_SELF,
                    format!("joint `{}` mimics itself", j.name.value),
                )
                .at_opt(m.joint_name.as_ref().map(|n| n.span))
                .help("name the joint this one follows")
                .about(j.node),
            );
        }
    }
}
