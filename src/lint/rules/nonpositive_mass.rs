use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::{Handle, JointKind, Link};

declare_rule! {
    /// A link has negative mass, or a moving rigid body has no mass at all.
    ///
    /// ## What it checks
    /// `<mass value>` must not be negative. A link that moves (some joint
    /// between it and the root is not fixed) must, together with the links
    /// welded to it by fixed joints, have a mass above 1e-15 (MuJoCo's
    /// `mjMINVAL`: a subnormal such as `1e-320` is no mass to a simulator).
    ///
    /// ## Why
    /// A massless moving body has no dynamics: MuJoCo refuses the model
    /// ("mass and inertia of moving bodies must be larger than mjMINVAL"),
    /// other simulators divide by zero. Negative mass is never physical.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="base"/>
    ///   <link name="arm">
    ///     <inertial>
    ///       <mass value="0"/>
    ///       <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    ///     </inertial>
    ///   </link>
    ///   <joint name="j" type="continuous">
    ///     <parent link="base"/>
    ///     <child link="arm"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give the link its real mass and inertia; `capstan convert --to mjcf
    /// --fix-inertia` gives massless moving bodies a small one for simulation.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::NONPOSITIVE_MASS,
        name: "nonpositive-mass",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (h, l) in cx.robot.links.iter() {
        if let Some(m) = l.inertial.as_ref().and_then(|i| i.mass.as_ref()) {
            if m.value < 0.0 {
                out.push(
                    Diagnostic::new(
                        codes::NONPOSITIVE_MASS,
                        format!("link `{}` has negative mass {}", l.name.value, m.value),
                    )
                    .at(m.span),
                );
                continue;
            }
        }
        let mass = rigid_mass(cx, h);
        if mass <= crate::model::MIN_MASS && moves_itself(cx, h) {
            let span = l
                .inertial
                .as_ref()
                .map_or(l.span, |i| i.mass_span.unwrap_or(i.span));
            let msg = if mass > 0.0 {
                format!(
                    "link `{}` moves but its mass {mass:e} (with the links fixed to it) is not above {:e}, which simulators take as none",
                    l.name.value,
                    crate::model::MIN_MASS
                )
            } else {
                format!(
                    "link `{}` moves but has no mass (nor do the links fixed to it)",
                    l.name.value
                )
            };
            out.push(Diagnostic::new(codes::NONPOSITIVE_MASS, msg).at(span).help(
                "give it a mass and inertia; simulators cannot integrate a massless moving body",
            ));
        }
    }
}

/// Whether the link's own parent joint moves (the start of a rigid body).
fn moves_itself(cx: &LintContext<'_>, h: Handle<Link>) -> bool {
    cx.parents
        .get(h.index())
        .and_then(|p| p.first())
        .and_then(|&j| cx.robot.joints.get(j))
        .is_some_and(|j| j.kind.is_some_and(|k| k != JointKind::Fixed))
}

/// Mass of the link plus every link welded below it by fixed joints.
fn rigid_mass(cx: &LintContext<'_>, start: Handle<Link>) -> f64 {
    let mut total = 0.0;
    let mut stack = vec![start];
    let mut seen = vec![false; cx.robot.links.len()];
    while let Some(h) = stack.pop() {
        match seen.get_mut(h.index()) {
            Some(s) if !*s => *s = true,
            _ => continue,
        }
        if let Some(m) = cx
            .robot
            .links
            .get(h)
            .and_then(|l| l.inertial.as_ref())
            .and_then(|i| i.mass.as_ref())
        {
            total += m.value.max(0.0);
        }
        for &j in cx.children.get(h.index()).map_or(&[][..], Vec::as_slice) {
            if let Some(joint) = cx.robot.joints.get(j) {
                if joint.kind == Some(JointKind::Fixed) {
                    stack.extend(joint.child);
                }
            }
        }
    }
    total
}
