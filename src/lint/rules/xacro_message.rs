use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A message from `xacro.message()` or `xacro.error()`.
    ///
/// ## What it checks
/// Text a xacro file prints on purpose with `xacro.message(...)`
/// (info) or `xacro.error(...)` (warning; it does not stop the expansion).
///
/// ## Why
/// The author wanted it seen; capstan shows it with its location.
///
/// ## Example
/// ```xml
/// <robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
///   <link name="base${xacro.message('building r')}"/>
/// </robot>
/// ```
///
/// ## Fix
/// Nothing to fix; remove the call to silence it.
///
/// ## check_urdf
/// Does not read xacro.
    pub static RULE = {
        code: codes::XACRO_MESSAGE,
        name: "xacro-message",
        check_urdf: NotApplicable,
        check: None,
    }
}
