use super::transmission_support::{is_transmission_interface, tname};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::Spanned;
use crate::xml::NodeId;
use std::collections::BTreeMap;

declare_rule! {
    /// Two transmissions (or one twice) name the same actuator.
    ///
    /// ## What it checks
    /// Actuator names must be unique among the ROS 1 `<transmission>`s of
    /// `transmission_interface/…` types, and within each `<ros2_control>`
    /// block's transmissions. Vendor transmissions may share a motor on
    /// purpose (TIAGo's `tiago_transmissions/Hey5Reducer` drives several
    /// finger joints from one motor) and are not checked.
    ///
    /// ## Why
    /// One motor cannot be commanded by two transmissions: ROS 1 RobotHW
    /// refuses the second ("already registered"), ros2_control's
    /// transmission handles collide and the last write wins.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <link name="c"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <joint name="j2" type="continuous"><parent link="b"/><child link="c"/></joint>
    ///   <transmission name="t1">
    ///     <type>transmission_interface/SimpleTransmission</type>
    ///     <joint name="j1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    ///     <actuator name="m1"><mechanicalReduction>1</mechanicalReduction></actuator>
    ///   </transmission>
    ///   <transmission name="t2">
    ///     <type>transmission_interface/SimpleTransmission</type>
    ///     <joint name="j2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    ///     <actuator name="m1"><mechanicalReduction>1</mechanicalReduction></actuator>
    ///   </transmission>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give each motor its own name (`m2`), or use one coupled transmission
    /// (`DifferentialTransmission`) for both joints.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores transmissions).
    pub static RULE = {
        code: codes::TRANSMISSION_DUPLICATE_ACTUATOR,
        name: "transmission-duplicate-actuator",
        check_urdf: Accepts,
        check: Some(check),
    }
}

/// Reports every name after its first use.
fn dups<'a>(
    items: impl Iterator<Item = (&'a Spanned<String>, &'a str, NodeId)>,
    out: &mut Vec<Diagnostic>,
) {
    let mut seen: BTreeMap<&str, (&Spanned<String>, &str)> = BTreeMap::new();
    for (n, owner, node) in items {
        if let Some((first, first_owner)) = seen.get(n.value.as_str()) {
            out.push(
                Diagnostic::new(
                    codes::TRANSMISSION_DUPLICATE_ACTUATOR,
                    format!(
                        "actuator `{}` of transmission `{owner}` is already used by transmission `{first_owner}`",
                        n.value
                    ),
                )
                .at(n.span)
                .also(first.span, "first used here")
                .about(node),
            );
        } else {
            seen.insert(&n.value, (n, owner));
        }
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let ros1 = cx
        .robot
        .transmissions
        .iter()
        .filter(|t| is_transmission_interface(t))
        .flat_map(|t| {
            t.actuators
                .iter()
                .filter_map(move |a| a.name.as_ref().map(|n| (n, tname(&t.name), t.node)))
        });
    dups(ros1, out);
    for rc in &cx.robot.ros2_control {
        let items = rc.transmissions.iter().flat_map(|t| {
            t.actuators
                .iter()
                .filter_map(move |a| a.name.as_ref().map(|n| (n, tname(&t.name), t.node)))
        });
        dups(items, out);
    }
}
