use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// Two materials have the same name.
    ///
    /// ## What it checks
    /// Every `<material>` name must be unique in the robot. The reader keeps
    /// the first definition and points at both.
    ///
    /// ## Why
    /// Names are how joints, transmissions, controllers and simulators refer
    /// to materials; with two definitions, which one they get depends on the tool.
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
        check: None,
    }
}
