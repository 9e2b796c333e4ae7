use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A `<geometry>` holds no shape, an unknown shape, or a non-positive size.
    ///
    /// ## What it checks
    /// `<geometry>` must hold exactly one of `<box>`, `<cylinder>`,
    /// `<sphere>`, `<mesh>` (or the common extension `<capsule>`), with
    /// positive sizes and a non-zero mesh scale.
    ///
    /// ## Why
    /// urdfdom refuses unknown or empty geometry; zero-sized shapes break
    /// collision checking and mass computation from geometry.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <collision>
    ///       <geometry><cone radius="1" length="1"/></geometry>
    ///     </collision>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Use a URDF shape or a mesh.
    ///
    /// ## check_urdf
    /// Prints "Unknown geometry type 'cone'" and "Could not parse collision
    /// element for Link [a]" but exits 0: the collision is silently dropped.
    pub static RULE = {
        code: codes::INVALID_GEOMETRY,
        name: "invalid-geometry",
        check_urdf: Accepts,
        check: None,
    }
}
