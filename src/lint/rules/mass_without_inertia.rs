use super::nonpositive_mass::{moves_itself, rigid_group, rigid_mass};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::{Handle, Link};

/// MuJoCo's `mjMINVAL`: it refuses a moving body whose mass or principal
/// moments of inertia are not larger.
const MJ_MINVAL: f64 = 1e-15;

declare_rule! {
    /// A moving link has mass but an all-zero inertia tensor.
    ///
    /// ## What it checks
    /// A link that moves (its parent joint is not fixed) and has, together
    /// with the links welded to it by fixed joints, a positive mass, but
    /// whose `<inertia>` values are all zero (or below MuJoCo's `mjMINVAL`,
    /// 1e-15) in every one of those links. A non-zero tensor that is not
    /// physical is U024; no mass at all is U025.
    ///
    /// ## Why
    /// MuJoCo refuses the model: its URDF importer reads an all-zero
    /// tensor as "undefined" and the compiler stops with "mass and inertia
    /// of moving bodies must be larger than mjMINVAL" (capstan's MJCF
    /// writer calls it M004). PyBullet recomputes the inertia from the
    /// collision shapes unless `URDF_USE_INERTIA_FROM_FILE` is set, and
    /// then divides by zero. urdfdom and ROS tools accept it.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="base"/>
    ///   <link name="leg">
    ///     <inertial>
    ///       <mass value="1.5"/>
    ///       <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    ///     </inertial>
    ///   </link>
    ///   <joint name="hip" type="continuous">
    ///     <parent link="base"/>
    ///     <child link="leg"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give the link its real inertia (from CAD, or computed from its
    /// collision shapes); `capstan convert --to mjcf --fix-inertia` gives
    /// it a small one for simulation.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::MASS_WITHOUT_INERTIA,
        name: "mass-without-inertia",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (h, l) in cx.robot.links.iter() {
        // The cheap test first: most links have their own tensor.
        if !moves_itself(cx, h) || has_inertia(cx, h) || rigid_mass(cx, h) <= MJ_MINVAL {
            continue;
        }
        let span = l
            .inertial
            .as_ref()
            .and_then(|i| i.inertia.as_ref().map(|t| t.span))
            .unwrap_or(l.span);
        out.push(
            Diagnostic::new(
                codes::MASS_WITHOUT_INERTIA,
                format!(
                    "link `{}` moves and has mass but no rotational inertia (nor do the links fixed to it)",
                    l.name.value
                ),
            )
            .at(span)
            .with_label("every value is zero")
            .help("give it its inertia; MuJoCo refuses it (`convert --to mjcf --fix-inertia` repairs it)"),
        );
    }
}

/// Whether some link of the rigid group has a tensor with a value above
/// `mjMINVAL` (a tensor that is not physical is U024's).
fn has_inertia(cx: &LintContext<'_>, start: Handle<Link>) -> bool {
    let own = |h: Handle<Link>| {
        cx.robot
            .links
            .get(h)
            .and_then(|l| l.inertial.as_ref())
            .and_then(|i| i.inertia.as_ref())
            .is_some_and(|t| t.matrix().iter().flatten().any(|v| v.abs() > MJ_MINVAL))
    };
    // The link itself first, before walking its group.
    own(start) || rigid_group(cx, start).into_iter().any(own)
}
