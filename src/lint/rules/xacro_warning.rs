use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A warning the reference xacro prints too.
    ///
/// ## What it checks
/// Unknown attributes on xacro tags, redefined built-in names (`pi`),
/// include globs that match nothing, conflicting namespace declarations,
/// deprecated names, `xacro.warning()`.
///
/// ## Why
/// The reference only prints these and goes on; the result is often not
/// what was meant (a misspelt `vaule=` makes a block property).
///
/// ## Example
/// ```xml
/// <robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
///   <xacro:property name="w" value="1" unit="m"/>
///   <link name="base${w}"/>
/// </robot>
/// ```
///
/// ## Fix
/// Remove or correct the attribute the warning names.
///
/// ## check_urdf
/// Does not read xacro.
    pub static RULE = {
        code: codes::XACRO_WARNING,
        name: "xacro-warning",
        check_urdf: NotApplicable,
        check: None,
    }
}
