//! T023: the contact ranges of `crate::analysis::route`. `capstan lint`
//! reports them for the tendons the user routed with `<capstan:via>`
//! points; `capstan convert --to mjcf --tendons spatial` also for the routes
//! it makes itself (`crate::emit::mjcf::spatial`), whose free ends are its
//! own choice and so no finding about the file.

use crate::analysis::route;
use crate::diag::{Diagnostic, codes};
use crate::lint::context::LintContext;
use crate::lint::declare_rule;

declare_rule! {
    /// A routed tendon lifts off a pulley inside the joint's limits.
    ///
    /// ## What it checks
    /// `convert --to mjcf --tendons spatial` routes each tendon over its pulleys at the zero
    /// configuration. The wrap angle on a pulley changes by ∓θ with the pulley's joint; where it
    /// reaches 0 the tendon lifts off the pulley, and MuJoCo wraps a cylinder on the intended side
    /// only while the wrap angle stays below π (less a small margin for its side site). The
    /// warning gives the joint range over which the route keeps contact, when that range does not
    /// cover the joint's limits (or the joint has none). `capstan lint` checks the tendons routed
    /// with `<capstan:via>` points (version 1.1); the spatial conversion checks every route.
    ///
    /// ## Why
    /// Over the contact range the spatial tendon's length is L0 − A θ exactly, as the analysis
    /// says; beyond it the MuJoCo tendon runs straight past the pulley (or around its other side)
    /// and no longer follows A. A real tendon does the same: it needs a guide or a second pulley.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:capstan="urn:capstan:tendon:1">
    ///   <link name="base"/>
    ///   <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <joint name="j1" type="revolute">
    ///     <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    ///     <limit lower="-3" upper="3" effort="1" velocity="1"/>
    ///   </joint>
    ///   <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <joint name="j2" type="revolute">
    ///     <parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
    ///     <limit lower="-1" upper="1" effort="1" velocity="1"/>
    ///   </joint>
    ///   <capstan:drive joint="j1" name="m1"/>
    ///   <capstan:drive joint="j2" name="m2"/>
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01"/>
    ///   <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l2"/>
    ///   <capstan:tendon name="t" type="open">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:via link="l1" xyz="0.05 0.03 0"/>
    ///     <capstan:via link="l1" xyz="0.05 0 0.03"/>
    ///     <capstan:wrap pulley="p2" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    /// A wrap keeps contact over a range of π at most; the limits of `j1` span 6 rad.
    ///
    /// ## Fix
    /// Narrow the joint limits to the contact range, or route the tendon so that it stays on the
    /// pulley (a larger wrap, an idler, `<capstan:via>` points).
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_LIFTS_OFF,
        name: "tendon-lifts-off",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(a) = cx.analysis else { return };
    if a.complete().is_err() || a.ext().tendons.values().all(|t| t.vias.is_empty()) {
        return;
    }
    for tr in route::routes(cx.robot, a).tendons {
        let via = a
            .ext()
            .tendons
            .get(tr.tendon)
            .is_some_and(|t| !t.vias.is_empty());
        if let (true, Ok(r)) = (via, &tr.route) {
            out.extend(route::lift_off(cx.robot, a, r));
        }
    }
}
