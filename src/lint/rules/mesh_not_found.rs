use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::{Shape, Spanned};

declare_rule! {
    /// A mesh file does not resolve, does not exist, or is not a file.
    ///
    /// ## What it checks
    /// Every `<mesh filename>` (and `<texture filename>`) must resolve —
    /// `package://NAME/…` through `--package`, `ROS_PACKAGE_PATH`,
    /// `AMENT_PREFIX_PATH` and the `package.xml` files above the URDF (by
    /// `<name>`, else by folder name, as ament installs packages);
    /// relative paths against the URDF's folder — to a file that exists
    /// (a folder, FIFO or device by that name is reported as what it is).
    /// `package:///NAME/…` (no package name) is read as `package://NAME/…`
    /// with a warning: Pinocchio reads it, ROS's resource_retriever refuses
    /// it ("Package [] does not exist").
    ///
    /// ## Why
    /// A missing mesh shows as nothing in RViz and makes MuJoCo refuse the
    /// whole model; the typo is usually a renamed file or package.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <visual>
    ///       <geometry><mesh filename="meshes/missing_part.stl"/></geometry>
    ///     </visual>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Fix the path, or tell capstan where the package lives with
    /// `--package NAME=DIR`.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom never opens meshes).
    pub static RULE = {
        code: codes::MESH_NOT_FOUND,
        name: "mesh-not-found",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for l in cx.robot.links.values() {
        let shapes = l
            .visuals
            .iter()
            .filter_map(|v| v.geometry.as_ref())
            .chain(l.collisions.iter().filter_map(|c| c.geometry.as_ref()));
        for g in shapes {
            if let Shape::Mesh(m) = &g.shape {
                check_file(cx, &m.filename, "mesh", out);
            }
        }
        for v in &l.visuals {
            if let Some(t) = v.material.as_ref().and_then(|m| m.texture.as_ref()) {
                check_file(cx, t, "texture", out);
            }
        }
    }
}

fn check_file(cx: &LintContext<'_>, f: &Spanned<String>, what: &str, out: &mut Vec<Diagnostic>) {
    match cx.resolver.resolve(&f.value, cx.base_dir) {
        Err(e) => out.push(
            Diagnostic::new(
                codes::MESH_NOT_FOUND,
                format!("{what} `{}` does not resolve: {e}", f.value),
            )
            .at(f.span)
            .help("point capstan at the package with --package NAME=DIR"),
        ),
        Ok(r) => {
            let msg = match crate::source::kind_of(&r.path) {
                Some(crate::source::FileKind::File) => {
                    if r.empty_authority {
                        out.push(empty_authority(f, what));
                    }
                    return;
                }
                Some(k) => format!(
                    "{what} `{}` is {}, not a file",
                    r.path.display(),
                    k.describe()
                ),
                None => format!("{what} file `{}` does not exist", r.path.display()),
            };
            out.push(
                Diagnostic::new(codes::MESH_NOT_FOUND, msg)
                    .at(f.span)
                    .with_label(format!("resolved from `{}`", f.value)),
            );
        }
    }
}

/// `package:///NAME/…`: read (as Pinocchio does), but ROS cannot.
fn empty_authority(f: &Spanned<String>, what: &str) -> Diagnostic {
    let fixed = format!("package://{}", f.value.trim_start_matches("package:///"));
    Diagnostic::secondary(
        codes::MESH_NOT_FOUND,
        format!("{what} `{}` has an empty package name; read as `{fixed}`", f.value),
    )
    .at(f.span)
    .help(format!("write `{fixed}`"))
    .note("ROS's resource_retriever (RViz, Gazebo) refuses it: \"Package [] does not exist\"; Pinocchio reads it")
}
