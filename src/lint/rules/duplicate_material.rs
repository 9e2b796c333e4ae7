use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::urdf::urdfdom::{Outcome, each_visual_material};

declare_rule! {
    /// Two materials have the same name.
    ///
    /// ## What it checks
    /// Every top-level `<material>` name must be unique in the robot (an
    /// error: urdfdom refuses the file). The reader keeps the first
    /// definition and points at both. A warning: a `<visual>`'s material
    /// with its own colour and a name urdfdom has already registered (a
    /// top-level material, or an earlier visual's: see U029), with another
    /// colour; identical redefinitions are silent.
    ///
    /// ## Why
    /// Names are how joints, transmissions, controllers and simulators refer
    /// to materials; with two definitions, which one they get depends on the tool.
    /// For a visual's redefinition, urdfdom (`model.cpp`, `assignMaterial`)
    /// gives the visual the registered material, so RViz draws the first
    /// colour; MuJoCo's importer and `convert --to mjcf` use the visual's
    /// own colour.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <material name="m"><color rgba="1 0 0 1"/></material>
    ///   <material name="m"><color rgba="1 0 0 1"/></material>
    ///   <link name="a"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Rename one of them, or delete the copy.
    ///
    /// ## check_urdf
    /// Rejects the file ("material '%s' is not unique.").
    pub static RULE = {
        code: codes::DUPLICATE_MATERIAL,
        name: "duplicate-material",
        check_urdf: Rejects,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    each_visual_material(cx.robot, |v| {
        let Outcome::Found { def, differs: true } = v.outcome else {
            return;
        };
        out.push(
            Diagnostic::secondary(
                codes::DUPLICATE_MATERIAL,
                format!(
                    "link `{}` redefines material `{}` with another colour: urdfdom (RViz) uses the first definition",
                    cx.robot.link_name(v.link),
                    v.name
                ),
            )
            .at(v.material.span)
            .also(def.span, "the definition urdfdom uses")
            .help("give the second colour its own material name"),
        );
    });
}
