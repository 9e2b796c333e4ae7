use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};

declare_rule! {
    /// A visual uses a material name that is defined nowhere.
    ///
    /// ## What it checks
    /// A `<material name="…"/>` inside a `<visual>` without its own
    /// `<color>` or `<texture>` must name a global `<material>`.
    ///
    /// ## Why
    /// The colour is lost: urdfdom only warns, RViz draws the link in the
    /// default colour, MuJoCo gives it none.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <visual>
    ///       <geometry><box size="1 1 1"/></geometry>
    ///       <material name="blue"/>
    ///     </visual>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Define it: `<material name="blue"><color rgba="0 0 1 1"/></material>`
    /// under `<robot>`, or give the visual's material a `<color>`.
    ///
    /// ## check_urdf
    /// Accepts the file, with a warning on stderr ("link 'a' material 'blue' undefined.").
    pub static RULE = {
        code: codes::UNDEFINED_MATERIAL,
        name: "undefined-material",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for l in cx.robot.links.values() {
        for v in &l.visuals {
            let Some(m) = &v.material else { continue };
            let Some(name) = &m.name else { continue };
            let inline = m.color.is_some() || m.texture.is_some();
            if !inline && !cx.robot.material_names.contains_key(&name.value) {
                out.push(
                    Diagnostic::new(
                        codes::UNDEFINED_MATERIAL,
                        format!(
                            "link `{}` uses material `{}`, which is not defined",
                            l.name.value, name.value
                        ),
                    )
                    .at(name.span)
                    .help(format!(
                        "define <material name=\"{}\"><color rgba=\"…\"/></material> under <robot>",
                        name.value
                    )),
                );
            }
        }
    }
}
