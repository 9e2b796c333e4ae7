use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A joint names a parent or child link that does not exist.
    ///
    /// ## What it checks
    /// The `link` of `<parent>` and `<child>` must name a `<link>` of the robot.
    ///
    /// ## Why
    /// The joint connects nothing: urdfdom refuses the file, and a typo
    /// here usually means part of the robot silently falls off.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="base"/>
    ///   <joint name="j" type="fixed">
    ///     <parent link="base"/>
    ///     <child link="tool"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Fix the name, or define the link (`<link name="tool"/>`).
    ///
    /// ## check_urdf
    /// Rejects the file ("Failed to find child_link [tool] for joint [j]" with a hint to add the link).
    pub static RULE = {
        code: codes::JOINT_MISSING_LINK,
        name: "joint-missing-link",
        check_urdf: Rejects,
        check: None,
    }
}
