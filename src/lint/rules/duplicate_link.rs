use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// Two links have the same name.
    ///
    /// ## What it checks
    /// Every `<link>` name must be unique in the robot. The reader keeps
    /// the first definition and points at both.
    ///
    /// ## Why
    /// Names are how joints, transmissions, controllers and simulators refer
    /// to links; with two definitions, which one they get depends on the tool.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="a"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Rename one of them, or delete the copy.
    ///
    /// ## check_urdf
    /// Rejects the file ("link '%s' is not unique.").
    pub static RULE = {
        code: codes::DUPLICATE_LINK,
        name: "duplicate-link",
        check_urdf: Rejects,
        check: None,
    }
}
