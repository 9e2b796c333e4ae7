use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A required attribute or child element is missing.
    ///
    /// ## What it checks
    /// Every item the URDF spec requires: link, joint and material names,
    /// joint `type`, `<parent link>` and `<child link>`, `<geometry>` in
    /// visuals and collisions, shape sizes, mesh `filename`, `<mass value>`
    /// and all six `<inertia>` entries, `<mimic joint>`, the
    /// `k_velocity` of `<safety_controller>`, `<color rgba>`.
    ///
    /// ## Why
    /// urdfdom refuses the file, and a reader that guessed a default would
    /// hide a real mistake.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <inertial>
    ///       <mass value="1"/>
    ///       <inertia ixx="1" iyy="1" izz="1"/>
    ///     </inertial>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Add what the message names (here `ixy="0" ixz="0" iyz="0"`).
    ///
    /// ## check_urdf
    /// Depends on the item. For this example it prints "Inertial: inertia
    /// element missing ixy attribute" and "Could not parse inertial element
    /// for Link [a]" but still exits 0, dropping the link's inertial; a
    /// joint without `type` or a link without `name` makes it fail.
    pub static RULE = {
        code: codes::MISSING_ATTRIBUTE,
        name: "missing-attribute",
        check_urdf: Accepts,
        check: None,
    }
}
