use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// xacro expansion failed.
    ///
/// ## What it checks
/// Everything the reference xacro rejects: undefined properties or
/// macros, bad macro calls (unknown or missing parameters, blocks),
/// expression errors, missing includes, invalid conditionals.
///
/// ## Why
/// There is no robot to check. capstan reports the line and column in the
/// xacro source and the macro call chain; the reference gives neither.
///
/// ## Example
/// ```xml
/// <robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
///   <link name="${undefined_name}"/>
/// </robot>
/// ```
///
/// ## Fix
/// Define the property (`<xacro:property name="undefined_name" value="base"/>`)
/// or fix the expression.
///
/// ## check_urdf
/// Does not read xacro.
    pub static RULE = {
        code: codes::XACRO_ERROR,
        name: "xacro-error",
        check_urdf: NotApplicable,
        check: None,
    }
}
