use super::transmission_support::{arity, tname};
use crate::diag::codes;
use crate::diag::{Diagnostic, anchor_since};
use crate::lint::{LintContext, declare_rule};
use crate::model::Ros2TransmissionItem;

declare_rule! {
    /// A ros2_control transmission has joints or actuators its plugin does not take.
    ///
    /// ## What it checks
    /// A `SimpleTransmission` takes one actuator and one joint, a
    /// `DifferentialTransmission` or `FourBarLinkageTransmission` two of
    /// each; the general form `capstan/CoupledTransmission` any number.
    /// Each `<joint>` and `<actuator>` needs a `role`. In a two-joint
    /// plugin the roles must be `joint1`, `joint2` and `actuator1`,
    /// `actuator2` in document order (a Simple transmission's role is only a
    /// label: ros2_control_demos example 8 writes `actuator2`/`joint2`).
    ///
    /// ## Why
    /// The loaders throw on a wrong count ("requires exactly two unique
    /// joint and actuator names"), the parser throws on a missing `role`
    /// ("no attribute 'role'"). The ros2 loaders take items in document
    /// order and ignore the role's value, so a role that does not match
    /// the order says one thing and does another.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <link name="c"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <joint name="j2" type="continuous"><parent link="b"/><child link="c"/></joint>
    ///   <ros2_control name="rc" type="system">
    ///     <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    ///     <joint name="j1"><command_interface name="position"/></joint>
    ///     <joint name="j2"><command_interface name="position"/></joint>
    ///     <transmission name="t">
    ///       <plugin>transmission_interface/SimpleTransmission</plugin>
    ///       <actuator name="m1" role="actuator1"/>
    ///       <joint name="j1" role="joint1"/>
    ///       <joint name="j2" role="joint2"/>
    ///     </transmission>
    ///   </ros2_control>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// One transmission per joint for `SimpleTransmission`, or a two-joint
    /// plugin; roles `joint1`, `joint2`… in document order.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores `<ros2_control>`).
    pub static RULE = {
        code: codes::TRANSMISSION_BAD_ROLES,
        name: "transmission-bad-roles",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn err(msg: String) -> Diagnostic {
    Diagnostic::new(codes::TRANSMISSION_BAD_ROLES, msg)
}

/// Roles in document order must be `{prefix}1`, `{prefix}2`, …
fn roles(
    items: &[Ros2TransmissionItem],
    prefix: &str,
    owner: &str,
    ordered: bool,
    out: &mut Vec<Diagnostic>,
) {
    for (k, it) in items.iter().enumerate() {
        let want = format!("{prefix}{}", k + 1);
        match &it.role {
            None => out.push(
                err(format!("{prefix} `{}` of transmission `{owner}` has no `role`", tname(&it.name)))
                    .at(it.span)
                    .help(format!("add role=\"{want}\"")),
            ),
            Some(r) if ordered && r.value != want => out.push(
                err(format!(
                    "{prefix} `{}` of transmission `{owner}` has role `{}`, but the plugin takes it as `{want}` (document order)",
                    tname(&it.name),
                    r.value
                ))
                .at(r.span),
            ),
            Some(_) => {}
        }
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for t in cx
        .robot
        .ros2_control
        .iter()
        .flat_map(|rc| &rc.transmissions)
    {
        let Some(Some(want)) = t.plugin.as_ref().and_then(|p| arity(&p.value)).map(Some) else {
            continue;
        };
        let from = out.len();
        let owner = tname(&t.name);
        let got = (t.actuators.len(), t.joints.len());
        if let Some((a, j)) = want.filter(|&w| w != got) {
            out.push(
                err(format!(
                    "transmission `{owner}` has {} actuator(s) and {} joint(s); its plugin takes {a} and {j}",
                    got.0, got.1
                ))
                .at(t.span)
                .about(t.node),
            );
            continue;
        }
        let ordered = want == Some((2, 2));
        roles(&t.actuators, "actuator", owner, ordered, out);
        roles(&t.joints, "joint", owner, ordered, out);
        anchor_since(out, from, t.node.into());
    }
}
