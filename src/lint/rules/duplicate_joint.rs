use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// Two joints have the same name.
    ///
    /// ## What it checks
    /// Every `<joint>` name must be unique in the robot. The reader keeps
    /// the first definition and points at both.
    ///
    /// ## Why
    /// Names are how joints, transmissions, controllers and simulators refer
    /// to joints; with two definitions, which one they get depends on the tool.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
    ///   <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Rename one of them, or delete the copy.
    ///
    /// ## check_urdf
    /// Rejects the file ("joint '%s' is not unique.").
    pub static RULE = {
        code: codes::DUPLICATE_JOINT,
        name: "duplicate-joint",
        check_urdf: Rejects,
        check: None,
    }
}
