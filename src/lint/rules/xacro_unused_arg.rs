use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// An `xacro:arg` that nothing reads.
    ///
/// ## What it checks
/// `<xacro:arg name="x" …/>` declarations that no `$(arg x)` or
/// `xacro.arg('x')` uses during the expansion.
///
/// ## Why
/// Usually a typo in the argument name or a leftover; passing `x:=…` then
/// silently changes nothing.
///
/// ## Example
/// ```xml
/// <robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
///   <xacro:arg name="use_sim" default="false"/>
///   <link name="base"/>
/// </robot>
/// ```
///
/// ## Fix
/// Use the argument (`$(arg use_sim)`) or remove its declaration.
///
/// ## check_urdf
/// Does not read xacro.
    pub static RULE = {
        code: codes::XACRO_UNUSED_ARG,
        name: "xacro-unused-arg",
        check_urdf: NotApplicable,
        check: None,
    }
}
