use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A property in a macro hides an outer one.
    ///
/// ## What it checks
/// `<xacro:property>` inside a macro body whose name is already a
/// property of an enclosing scope.
///
/// ## Why
/// Macro bodies have their own scope: the outer property keeps its value
/// after the macro, which surprises whoever meant to change it.
///
/// ## Example
/// ```xml
/// <robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
///   <xacro:property name="len" value="1"/>
///   <xacro:macro name="set_len"><xacro:property name="len" value="2"/></xacro:macro>
///   <xacro:set_len/>
///   <link name="base_${len}"/>
/// </robot>
/// ```
///
/// ## Fix
/// Rename the local property, or set the outer one with
/// `scope="parent"` or `scope="global"`.
///
/// ## check_urdf
/// Does not read xacro.
    pub static RULE = {
        code: codes::XACRO_SHADOWED,
        name: "xacro-shadowed-property",
        check_urdf: NotApplicable,
        check: None,
    }
}
