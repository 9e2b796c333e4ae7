use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// `<robot version>` is not `1.0`.
    ///
    /// ## What it checks
    /// When present, the `version` attribute must have the form `x.y`, and
    /// urdfdom supports only `1.0`.
    ///
    /// ## Why
    /// urdfdom refuses any other version, so ROS cannot load the robot.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" version="2.0">
    ///   <link name="base"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Remove the attribute or write `version="1.0"`.
    ///
    /// ## check_urdf
    /// Rejects the file ("Invalid 'version' specified; only version 1.0 is currently supported").
    pub static RULE = {
        code: codes::INVALID_VERSION,
        name: "invalid-version",
        check_urdf: Rejects,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if let Some(v) = &cx.robot.version {
        let t = v.value.trim();
        let well_formed = t
            .split_once('.')
            .is_some_and(|(a, b)| a.parse::<u32>().is_ok() && b.parse::<u32>().is_ok());
        if !well_formed
            || t.split_once('.')
                .is_some_and(|(a, b)| a.parse() != Ok(1u32) || b.parse() != Ok(0u32))
        {
            out.push(
                Diagnostic::new(
                    codes::INVALID_VERSION,
                    format!("URDF version `{t}` is not supported"),
                )
                .at(v.span)
                .help("only version 1.0 exists; remove the attribute or write version=\"1.0\""),
            );
        }
    }
}
