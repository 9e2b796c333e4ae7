//! T012: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// Two tendons wrap the same pulley pair with opposite routing.
    ///
    /// ## What it checks
    /// Tendons passing the same two pulleys in turn must use the same routing (both
    /// parallel or both cross).
    ///
    /// ## Why
    /// The two fundamental circuit equations contradict each other unless the joint does
    /// not move: the pair locks the joint.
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
    ///   <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l2"/>
    ///   <capstan:tendon name="a" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p2" sense="+"/>
    ///   </capstan:tendon>
    ///   <capstan:tendon name="b" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p2" sense="-"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Route both tendons the same way, or give each its own pulleys.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_OPPOSITE_ROUTING,
        name: "tendon-opposite-routing",
        check_urdf: Accepts,
        check: None,
    }
}
