use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The root element is not `<robot>`.
    ///
    /// ## What it checks
    /// The document's root element must be `<robot>` without a namespace.
    ///
    /// ## Why
    /// Every URDF consumer looks for `<robot>`; anything else is not a robot
    /// description (an SDFormat or MJCF file passed by mistake, say).
    ///
    /// ## Example
    /// ```xml
    /// <model name="r">
    ///   <link name="a"/>
    /// </model>
    /// ```
    ///
    /// ## Fix
    /// Pass a URDF file, or rename the root element to `<robot>`.
    ///
    /// ## check_urdf
    /// Rejects the file ("Could not find the 'robot' element in the xml file").
    pub static RULE = {
        code: codes::NOT_A_ROBOT,
        name: "not-a-robot",
        check_urdf: Rejects,
        check: None,
    }
}
