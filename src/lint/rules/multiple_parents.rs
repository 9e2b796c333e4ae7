use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A link is the child of two or more joints.
    ///
    /// ## What it checks
    /// In a URDF tree every link has at most one parent joint.
    ///
    /// ## Why
    /// A closed loop cannot be written in URDF; tools keep one of the
    /// joints and drop the other without saying which. For tendons and
    /// belts, use the tendon extension instead of a second joint.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="base"/>
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <link name="c"/>
    ///   <joint name="j1" type="fixed"><parent link="base"/><child link="a"/></joint>
    ///   <joint name="j2" type="fixed"><parent link="base"/><child link="b"/></joint>
    ///   <joint name="j3" type="fixed"><parent link="a"/><child link="c"/></joint>
    ///   <joint name="j4" type="fixed"><parent link="b"/><child link="c"/></joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Remove one of the joints, or give the second one its own child link.
    ///
    /// ## check_urdf
    /// Accepts the file: link `c` silently gets the later joint as its
    /// parent and appears twice in the printed tree.
    pub static RULE = {
        code: codes::MULTIPLE_PARENTS,
        name: "multiple-parents",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (h, link) in cx.robot.links.iter() {
        let Some(ps) = cx.parents.get(h.index()) else {
            continue;
        };
        if ps.len() < 2 {
            continue;
        }
        let names: Vec<&str> = ps.iter().map(|&j| cx.robot.joint_name(j)).collect();
        let mut d = Diagnostic::new(
            codes::MULTIPLE_PARENTS,
            format!("link `{}` is the child of {} joints: {}", link.name.value, ps.len(), names.join(", ")),
        )
        .help("a URDF tree gives every link one parent joint; model closed loops with the tendon extension");
        for (i, &j) in ps.iter().enumerate() {
            if let Some(span) = cx
                .robot
                .joints
                .get(j)
                .and_then(|j| j.child_name.as_ref())
                .map(|c| c.span)
            {
                if i == 1 {
                    d = d.at(span).with_label("second parent joint");
                } else {
                    d = d.also(
                        span,
                        if i == 0 {
                            "first parent joint"
                        } else {
                            "another parent joint"
                        },
                    );
                }
            }
        }
        out.push(d);
    }
}
