use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// An inertia tensor is not physically possible.
    ///
    /// ## What it checks
    /// The inertia matrix must be positive definite, and its principal
    /// moments must satisfy the triangle inequality A + B ≥ C (for every
    /// order), within a relative tolerance of 1e-9 of the largest moment.
    /// An all-zero tensor is treated as absent, as MuJoCo does.
    ///
    /// ## Why
    /// No rigid body has such an inertia. MuJoCo refuses the model
    /// ("inertia must satisfy A + B >= C; use 'balanceinertia' to fix"),
    /// and other simulators go unstable.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <inertial>
    ///       <mass value="1"/>
    ///       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5"/>
    ///     </inertial>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Recompute the inertia from the CAD model; `capstan convert --to mjcf
    /// --fix-inertia` repairs it for simulation.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom does not check physics).
    pub static RULE = {
        code: codes::INVALID_INERTIA,
        name: "invalid-inertia",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for l in cx.robot.links.values() {
        let Some(i) = l.inertial.as_ref().and_then(|i| i.inertia.as_ref()) else {
            continue;
        };
        if let Some(why) = i.problem() {
            out.push(
                Diagnostic::new(
                    codes::INVALID_INERTIA,
                    format!("link `{}`: inertia {why}", l.name.value),
                )
                .at(i.span)
                .help("recompute it from the geometry; MuJoCo refuses such a body"),
            );
        }
    }
}
