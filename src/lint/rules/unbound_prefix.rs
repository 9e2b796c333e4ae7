use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// An element or attribute uses a namespace prefix that is not declared.
    ///
    /// ## What it checks
    /// `capstan:pulley`, `xacro:macro` or `gazebo:x` without a matching
    /// `xmlns:PREFIX="…"` on the element or an ancestor.
    ///
    /// ## Why
    /// Namespace-aware tools reject such files, and capstan recognises the
    /// tendon extension by its namespace URI: an unbound `capstan:` prefix
    /// would be silently ignored.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <capstan:drive joint="j" name="m"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Declare the namespace on the root:
    /// `<robot name="r" xmlns:capstan="urn:capstan:tendon:1">`.
    ///
    /// ## check_urdf
    /// Accepts the file (tinyxml2 is not namespace-aware).
    pub static RULE = {
        code: codes::UNBOUND_PREFIX,
        name: "unbound-prefix",
        check_urdf: Accepts,
        check: None,
    }
}
