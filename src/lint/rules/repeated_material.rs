use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A `<visual>` holds more than one `<material>`.
    ///
    /// ## What it checks
    /// Each `<visual>` may have one `<material>`; the reader reports every
    /// further one.
    ///
    /// ## Why
    /// MuJoCo refuses the file ("XML Error: Schema violation: repeated
    /// element: material"), so its URDF importer loads nothing. urdfdom
    /// reads the first (`FirstChildElement`) and ignores the rest
    /// silently, so the colours the later ones write are never drawn.
    /// `convert --to mjcf` uses the first, as urdfdom does.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <visual>
    ///       <geometry><box size="1 1 1"/></geometry>
    ///       <material name="dark"><color rgba="0.1 0.1 0.1 1"/></material>
    ///       <material name="white"><color rgba="1 1 1 1"/></material>
    ///     </visual>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Keep the one `<material>` the visual should have.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::REPEATED_MATERIAL,
        name: "repeated-material",
        check_urdf: Accepts,
        check: None,
    }
}
