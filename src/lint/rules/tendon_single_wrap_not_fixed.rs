//! T008: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A tendon with a single wrap is not on a pulley fixed to its joint's child link.
    ///
    /// ## What it checks
    /// A one-wrap tendon is pulled straight onto a pulley: that pulley must be `fixed_to`
    /// the child link of its joint.
    ///
    /// ## Why
    /// On an idler, or on a pulley fixed to the parent link, pulling the tendon moves no
    /// joint.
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
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01"/>
    ///   <capstan:tendon name="t" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Add `fixed_to="l1"` (the child link), or route the tendon on to a fixed pulley.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_SINGLE_WRAP_NOT_FIXED,
        name: "tendon-single-wrap-not-fixed",
        check_urdf: Accepts,
        check: None,
    }
}
