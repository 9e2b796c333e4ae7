use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::{Geometry, Shape};

declare_rule! {
    /// A `<capsule>` shape, which urdfdom does not know.
    ///
    /// ## What it checks
    /// `<capsule radius length>` in a `<visual>` or `<collision>`: an
    /// extension (Drake, MuJoCo, PyBullet, Gazebo's sdformat read it), not
    /// URDF.
    ///
    /// ## Why
    /// urdfdom 3 (`link.cpp`, `parseGeometry`) logs "Unknown geometry type
    /// 'capsule'" and refuses the element; `parseLink` then stops reading
    /// the link. A capsule `<collision>` and the link's later collisions
    /// are missing from the model; a capsule `<visual>` drops that visual,
    /// the later ones and every collision of the link. So RViz, MoveIt and
    /// everything built on robot_state_publisher's model lose that
    /// geometry, while check_urdf still exits 0. MuJoCo's importer and
    /// `convert --to mjcf` read capsules, hence a warning.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <collision>
    ///       <geometry><capsule radius="0.1" length="0.5"/></geometry>
    ///     </collision>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// For ROS tools, a `<cylinder>` (with two `<sphere>` collisions for the
    /// caps) says the same; keep the capsule where only simulators read the
    /// file.
    ///
    /// ## check_urdf
    /// Accepts the file (exit 0), logging "Unknown geometry type 'capsule'".
    pub static RULE = {
        code: codes::CAPSULE_GEOMETRY,
        name: "capsule-geometry",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn is_capsule(g: Option<&Geometry>) -> Option<&Geometry> {
    g.filter(|g| matches!(g.shape, Shape::Capsule { .. }))
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for l in cx.robot.links.values() {
        let visuals = l.visuals.iter().map(|v| (v.geometry.as_ref(), "visual"));
        let collisions = l
            .collisions
            .iter()
            .map(|c| (c.geometry.as_ref(), "collision"));
        for (g, what) in visuals.chain(collisions) {
            let Some(g) = is_capsule(g) else { continue };
            let dropped = if what == "visual" {
                "this visual, the link's later visuals and all its collisions"
            } else {
                "this collision and the link's later collisions"
            };
            out.push(
                Diagnostic::new(
                    codes::CAPSULE_GEOMETRY,
                    format!(
                        "link `{}` has a capsule {what}: urdfdom does not know <capsule> and leaves out {dropped}",
                        l.name.value
                    ),
                )
                .at(g.span)
                .note("MuJoCo and `capstan convert --to mjcf` read capsules")
                .help("for ROS tools, use a <cylinder> (and two <sphere>s for the caps)"),
            );
        }
    }
}
