//! T004: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// Two pulleys, or two tendons, have the same name.
    ///
    /// ## What it checks
    /// Pulley names are unique among pulleys, tendon names among tendons.
    ///
    /// ## Why
    /// A wrap names its pulley: with two of the same name it is ambiguous (the first
    /// wins), and analysis output keyed by tendon name would mix two tendons.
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
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01" fixed_to="l1"/>
    ///   <capstan:pulley name="p1" joint="j2" radius="0.01" fixed_to="l2"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Rename one of them.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_DUPLICATE_NAME,
        name: "tendon-duplicate-name",
        check_urdf: Accepts,
        check: None,
    }
}
