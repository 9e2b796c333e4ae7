use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// More than one link has no parent joint.
    ///
    /// ## What it checks
    /// A URDF robot is one tree: exactly one link (the base) has no parent.
    ///
    /// ## Why
    /// A second root is a part of the robot that is attached to nothing;
    /// urdfdom refuses the file.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="base"/>
    ///   <link name="camera"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Attach the loose link with a joint (`fixed` if it does not move).
    ///
    /// ## check_urdf
    /// Rejects the file ("Two root links found: [base] and [camera]").
    pub static RULE = {
        code: codes::MULTIPLE_ROOTS,
        name: "multiple-roots",
        check_urdf: Rejects,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let roots = cx.roots();
    if roots.len() < 2 {
        return;
    }
    let names: Vec<&str> = roots.iter().map(|&h| cx.robot.link_name(h)).collect();
    let shown = if names.len() > 6 {
        let first: Vec<&str> = names.iter().take(6).copied().collect();
        format!("{}, … ({} in all)", first.join(", "), names.len())
    } else {
        names.join(", ")
    };
    let mut d = Diagnostic::new(
        codes::MULTIPLE_ROOTS,
        format!("{} links have no parent joint: {shown}", roots.len()),
    )
    .help("attach every link but the base with a joint (`fixed` if it does not move)");
    for (i, &h) in roots.iter().enumerate().take(6) {
        if let Some(l) = cx.robot.links.get(h) {
            if i == 1 {
                d = d.at(l.name.span).with_label("second root");
            } else if i == 0 {
                d = d.also(l.name.span, "first root");
            } else {
                d = d.also(l.name.span, "another root");
            }
        }
    }
    out.push(d);
}
