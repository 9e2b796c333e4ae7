use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A property in a macro hides an outer one with another value.
    ///
/// ## What it checks
/// `<xacro:property>` inside a macro body whose name is already a
/// property of an enclosing scope, with another value. An identical
/// re-definition (the same value, or the same unevaluated text), as a
/// file of constants included again inside a macro makes (TALOS in
/// example-robot-data), changes nothing and is not reported. A line with
/// `scope="parent"` that hides a property further out is told of
/// `scope="global"`, never of what it already does.
///
/// ## Why
/// Macro bodies have their own scope: the outer property keeps its value
/// after the macro, which surprises whoever meant to change it. No
/// consumer sees it (the reference xacro is silent); it is a warning
/// about the expansion's intent.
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
