use super::transmission_support::{SIMPLE, tname};
use crate::diag::codes;
use crate::diag::{Diagnostic, anchor_since};
use crate::lint::{LintContext, declare_rule};
use crate::model::Num;
use crate::xml::NodeId;

declare_rule! {
    /// A transmission's mechanical reduction is zero (or a ROS 1 simple
    /// transmission's actuator has none, or one that is not a number).
    ///
    /// ## What it checks
    /// `<mechanicalReduction>` (ROS 1) and `<mechanical_reduction>`
    /// (ros2_control) of every transmission joint and actuator must not be
    /// 0; the actuator of a ROS 1 `SimpleTransmission` must have one.
    /// Non-finite and unreadable values are U026; negative values are
    /// allowed (the sign reverses the direction, formats §3.7).
    ///
    /// ## Why
    /// Every transmission constructor throws "Transmission reduction
    /// ratio(s) cannot be zero." and the controller manager refuses the
    /// hardware; the ROS 1 simple loader requires the actuator's reduction.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <ros2_control name="rc" type="system">
    ///     <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    ///     <joint name="j1"><command_interface name="position"/></joint>
    ///     <transmission name="t">
    ///       <plugin>transmission_interface/SimpleTransmission</plugin>
    ///       <actuator name="m1" role="actuator1"/>
    ///       <joint name="j1" role="joint1"><mechanical_reduction>0</mechanical_reduction></joint>
    ///     </transmission>
    ///   </ros2_control>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give the gear ratio (motor turns per joint turn), e.g. `50`.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores transmissions).
    pub static RULE = {
        code: codes::TRANSMISSION_ZERO_REDUCTION,
        name: "transmission-zero-reduction",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn zero(n: &Num, what: &str, owner: &str, out: &mut Vec<Diagnostic>) {
    if let Some(v) = n.as_ref().filter(|v| v.value == 0.0) {
        out.push(
            Diagnostic::new(
                codes::TRANSMISSION_ZERO_REDUCTION,
                format!("{what} of transmission `{owner}` has mechanical reduction 0"),
            )
            .at(v.span)
            .with_label("cannot be zero"),
        );
    }
}

/// Whether the `k`-th `<actuator>` of the ROS 1 transmission `node` has a
/// `<mechanicalReduction>` element (the reader keeps only its number).
fn has_reduction_element(cx: &LintContext<'_>, node: NodeId, k: usize) -> bool {
    let plain = |e: crate::xml::Element<'_>, name: &str| e.ns().is_none() && e.name() == name;
    cx.doc
        .child_elements(node)
        .filter(|(_, e)| plain(*e, "actuator"))
        .nth(k)
        .is_some_and(|(aid, _)| {
            cx.doc
                .child_elements(aid)
                .any(|(_, e)| plain(e, "mechanicalReduction"))
        })
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for t in &cx.robot.transmissions {
        let from = out.len();
        let owner = tname(&t.name);
        for j in &t.joints {
            zero(
                &j.mechanical_reduction,
                &format!("joint `{}`", tname(&j.name)),
                owner,
                out,
            );
        }
        let simple = t.kind.as_ref().is_some_and(|k| k.value == SIMPLE);
        for (k, a) in t.actuators.iter().enumerate() {
            let what = format!("actuator `{}`", tname(&a.name));
            zero(&a.mechanical_reduction, &what, owner, out);
            if simple && a.mechanical_reduction.is_none() {
                let why = if has_reduction_element(cx, t.node, k) {
                    "a <mechanicalReduction> that is not a number"
                } else {
                    "no <mechanicalReduction>"
                };
                out.push(
                    Diagnostic::new(
                        codes::TRANSMISSION_ZERO_REDUCTION,
                        format!("{what} of simple transmission `{owner}` has {why}"),
                    )
                    .at(a.span)
                    .help("the ROS 1 SimpleTransmission loader requires a number: e.g. <mechanicalReduction>1</mechanicalReduction>"),
                );
            }
        }
        anchor_since(out, from, t.node.into());
    }
    for rc in &cx.robot.ros2_control {
        for t in &rc.transmissions {
            let from = out.len();
            let owner = tname(&t.name);
            for j in &t.joints {
                zero(
                    &j.mechanical_reduction,
                    &format!("joint `{}`", tname(&j.name)),
                    owner,
                    out,
                );
            }
            for a in &t.actuators {
                zero(
                    &a.mechanical_reduction,
                    &format!("actuator `{}`", tname(&a.name)),
                    owner,
                    out,
                );
            }
            anchor_since(out, from, t.node.into());
        }
    }
}
