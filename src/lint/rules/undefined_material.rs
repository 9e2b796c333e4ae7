use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::urdf::urdfdom::{Outcome, undefined_materials};

declare_rule! {
    /// A visual uses a material name that urdfdom has not registered.
    ///
    /// ## What it checks
    /// A `<material name="…"/>` inside a `<visual>` without its own
    /// `<color rgba>` or `<texture filename>` must name a material urdfdom
    /// has registered when it reads that visual. urdfdom 3
    /// (`urdf_parser/src/model.cpp`, `parseURDF` and `assignMaterial`)
    /// registers every top-level `<material>` first, then reads the links
    /// in document order and, after each link, its visuals in order: a
    /// visual whose material has its own colour or texture and a name not
    /// yet registered registers it *for every later visual of the file*
    /// (so a colour defined in one link's visual and referenced by name in
    /// a later link is fine, and not reported). A name-only reference
    /// before that definition (an earlier link, or an earlier visual of the
    /// same link) is undefined for urdfdom: it looks a name up when it
    /// reads the visual, never later. An empty `name=""` is not looked up.
    /// Visuals urdfdom refuses (`link.cpp`'s `parseVisual`: no geometry,
    /// `<capsule>`, a `<material>` without `name`) and the later visuals
    /// of their link register nothing. A redefinition of a registered name
    /// with another colour is U006's warning.
    ///
    /// ## Why
    /// The colour is lost: urdfdom warns "link '…' material '…' undefined."
    /// and leaves the visual without a material, so RViz (and everything on
    /// robot_state_publisher's model) draws it in the default colour.
    /// MuJoCo's importer (`xml_urdf.cc`, `MakeMaterials`) collects every
    /// named material with a `<color>` in the file before it reads a link,
    /// so it colours a reference to a later definition; `convert --to mjcf`
    /// does the same. For a name defined nowhere, MuJoCo gives the geom no
    /// colour either.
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
    /// under `<robot>` (top-level materials are registered before every
    /// link), or give the visual's material a `<color>`.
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
    for v in undefined_materials(cx.robot) {
        let Outcome::Undefined { later } = v.outcome else {
            continue;
        };
        let nowhere = later.is_none();
        let link = cx.robot.link_name(v.link);
        let Some(span) = v.material.name.as_ref().map(|n| n.span) else {
            continue;
        };
        let d = Diagnostic::new(
            codes::UNDEFINED_MATERIAL,
            match later {
                Some(_) => format!(
                    "link `{link}` uses material `{}` before it is defined: urdfdom (RViz) leaves this visual uncoloured",
                    v.name
                ),
                None => format!(
                    "link `{link}` uses material `{}`, which is not defined",
                    v.name
                ),
            },
        )
        .at(span);
        let d = match later {
            Some(def) => d
                .also(def.span, "defined here, after the reference; urdfdom registers a visual's material only for later visuals (MuJoCo's importer uses it)")
                .help("move the definition under <robot>, or into the first visual that uses the name"),
            None => d.help(format!(
                "define <material name=\"{}\"><color rgba=\"…\"/></material> under <robot>",
                v.name
            )),
        };
        // A name defined nowhere leaves that visual uncoloured in MJCF (its
        // code degrades it); one defined later is coloured, as MuJoCo's
        // importer does, so nothing is left out.
        let visual = cx
            .robot
            .links
            .get(v.link)
            .and_then(|l| {
                l.visuals.iter().find(|x| {
                    x.material
                        .as_ref()
                        .is_some_and(|m| std::ptr::eq(m, v.material))
                })
            })
            .filter(|_| nowhere);
        out.push(match visual {
            Some(x) => d.about(x.node),
            None => d,
        });
    }
}
