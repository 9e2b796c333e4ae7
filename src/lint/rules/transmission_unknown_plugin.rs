use super::transmission_support::{arity, tname};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A ros2_control transmission names a plugin that does not exist.
    ///
    /// ## What it checks
    /// The `<plugin>` of every `<transmission>` in a `<ros2_control>` block
    /// must be one that ros2_control exports
    /// (`transmission_interface/SimpleTransmission`,
    /// `…/DifferentialTransmission`, `…/FourBarLinkageTransmission`) or
    /// capstan's general form `capstan/CoupledTransmission`
    /// (docs/urdf-output.md); a transmission without `<plugin>` is reported too.
    ///
    /// ## Why
    /// pluginlib cannot load the class and the resource manager refuses the
    /// hardware component; a missing `<plugin>` throws "Missing <plugin>
    /// tag of <transmission> element".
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
    ///       <plugin>transmission_interface/SimpleTransmision</plugin>
    ///       <actuator name="m1" role="actuator1"/>
    ///       <joint name="j1" role="joint1"/>
    ///     </transmission>
    ///   </ros2_control>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Correct the name (`transmission_interface/SimpleTransmission`).
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores `<ros2_control>`).
    pub static RULE = {
        code: codes::TRANSMISSION_UNKNOWN_PLUGIN,
        name: "transmission-unknown-plugin",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for t in cx
        .robot
        .ros2_control
        .iter()
        .flat_map(|rc| &rc.transmissions)
    {
        let d = match &t.plugin {
            None => Diagnostic::new(
                codes::TRANSMISSION_UNKNOWN_PLUGIN,
                format!("transmission `{}` has no <plugin>", tname(&t.name)),
            )
            .at(t.span),
            Some(p) if arity(&p.value).is_none() => Diagnostic::new(
                codes::TRANSMISSION_UNKNOWN_PLUGIN,
                format!(
                    "transmission `{}` uses plugin `{}`, which ros2_control does not export",
                    tname(&t.name),
                    p.value
                ),
            )
            .at(p.span)
            .with_label("unknown plugin")
            .note("known: transmission_interface/SimpleTransmission, transmission_interface/DifferentialTransmission, transmission_interface/FourBarLinkageTransmission, capstan/CoupledTransmission"),
            Some(_) => continue,
        };
        out.push(d.about(t.node));
    }
}
