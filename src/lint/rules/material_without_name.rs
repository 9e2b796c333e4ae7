use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A `<material>` inside a `<visual>` has no `name`.
    ///
    /// ## What it checks
    /// Every `<material>` of a `<visual>` must have a `name` attribute,
    /// even when it carries its own `<color>` (the URDF spec requires it).
    ///
    /// ## Why
    /// urdfdom (`link.cpp`, `parseVisual`) logs "Visual material must
    /// contain a name attribute" and refuses the visual; `parseLink` then
    /// stops reading the link, so that visual, the link's later visuals and
    /// all its collisions are missing from the model (RViz draws nothing,
    /// MoveIt checks no collision for the link), while check_urdf still
    /// exits 0. MuJoCo's importer uses the `<color>` and needs no name
    /// (without a `<color>` it refuses the file); `convert --to mjcf`
    /// writes the colour.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <visual>
    ///       <geometry><box size="1 1 1"/></geometry>
    ///       <material><color rgba="0 0 1 1"/></material>
    ///     </visual>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Name it: `<material name="blue"><color rgba="0 0 1 1"/></material>`.
    ///
    /// ## check_urdf
    /// Accepts the file (exit 0), logging "Visual material must contain a
    /// name attribute" and "Could not parse visual element for Link [a]".
    pub static RULE = {
        code: codes::MATERIAL_WITHOUT_NAME,
        name: "material-without-name",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for l in cx.robot.links.values() {
        for m in l.visuals.iter().filter_map(|v| v.material.as_ref()) {
            if m.name.is_some() {
                continue;
            }
            out.push(
                Diagnostic::new(
                    codes::MATERIAL_WITHOUT_NAME,
                    format!("a <material> of link `{}` has no name", l.name.value),
                )
                .at(m.span)
                .with_label("no `name` attribute")
                .note("urdfdom refuses the visual and stops reading the link: this visual, its later visuals and all its collisions are left out")
                .help("add name=\"…\" to the <material>"),
            );
        }
    }
}
