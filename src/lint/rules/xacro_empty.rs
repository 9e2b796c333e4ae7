use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The xacro expansion produced a robot without links or joints.
    ///
/// ## What it checks
/// A `<robot>` root with no `<link>` or `<joint>` child after expansion.
///
/// ## Why
/// A file that only defines macros expands to nothing; the reference
/// xacro writes the empty robot without a word.
///
/// ## Example
/// ```xml
/// <robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
///   <xacro:macro name="arm"><link name="base"/></xacro:macro>
/// </robot>
/// ```
///
/// ## Fix
/// Expand the file that includes this one and calls its macros, or call
/// the macro here (`<xacro:arm/>`).
///
/// ## check_urdf
/// Does not read xacro.
    pub static RULE = {
        code: codes::XACRO_EMPTY,
        name: "xacro-empty-robot",
        check_urdf: NotApplicable,
        check: None,
    }
}
