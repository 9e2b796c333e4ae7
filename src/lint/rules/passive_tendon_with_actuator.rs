//! T011: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A passive tendon has an actuator.
    ///
    /// ## What it checks
    /// A tendon of two or more wraps whose first pulley is `fixed_to` a link is passive:
    /// anchored at both ends. It may carry no `<capstan:actuator>`.
    ///
    /// ## Why
    /// Nothing can pull a tendon tied at both ends; the actuator would be ignored, which
    /// hides a routing mistake (the first pulley was probably meant to be an idler).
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
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01" fixed_to="base"/>
    ///   <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l2"/>
    ///   <capstan:tendon name="t" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p2" sense="+"/>
    ///     <capstan:actuator name="m"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Remove the actuator, or make the first pulley an idler (drop `fixed_to`).
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::PASSIVE_TENDON_WITH_ACTUATOR,
        name: "passive-tendon-with-actuator",
        check_urdf: Accepts,
        check: None,
    }
}
