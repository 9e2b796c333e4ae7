//! T007: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A tendon has no wrap.
    ///
    /// ## What it checks
    /// Every `<capstan:tendon>` lists one or more `<capstan:wrap>`.
    ///
    /// ## Why
    /// A tendon that touches no pulley transmits nothing; it is almost certainly unfinished.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:capstan="urn:capstan:tendon:1">
    ///   <link name="base"/>
    ///   <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <joint name="j1" type="continuous">
    ///     <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <joint name="j2" type="continuous">
    ///     <parent link="l1"/><child link="l2"/>
    ///     <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <capstan:tendon name="t" type="open"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// List the pulleys it passes, proximal first, or remove the tendon.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_EMPTY_ROUTE,
        name: "tendon-empty-route",
        check_urdf: Accepts,
        check: None,
    }
}
