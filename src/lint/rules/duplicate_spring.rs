//! T020: reported by the tendon extension reader and analysis
//! (`crate::analysis::statics`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// Two springs on one joint.
    ///
    /// ## What it checks
    /// At most one `<capstan:spring>` per joint.
    ///
    /// ## Why
    /// Two springs with different rest angles on one joint are one spring of summed stiffness and
    /// a weighted rest: say that one spring, so every tool reads the same joint stiffness.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:capstan="urn:capstan:tendon:1">
    ///   <link name="base"/>
    ///   <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <joint name="j1" type="continuous">
    ///     <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01" fixed_to="l1"/>
    ///   <capstan:spring joint="j1" stiffness="0.5"/>
    ///   <capstan:spring joint="j1" stiffness="0.2" rest="0.1"/>
    ///   <capstan:tendon name="t" type="open">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Merge them: stiffness K1 + K2, rest (K1 Q1 + K2 Q2) / (K1 + K2).
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::DUPLICATE_SPRING,
        name: "duplicate-spring",
        check_urdf: Accepts,
        check: None,
    }
}
