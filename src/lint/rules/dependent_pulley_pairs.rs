//! T017: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The pulley-pair equations are dependent (special proportions).
    ///
    /// ## What it checks
    /// The degrees of freedom counted from the rank of the pulley-pair equations (turning
    /// pairs minus rank) must equal the paper's F = n − 1 − p (n vertices, p pulley pairs).
    ///
    /// ## Why
    /// Tsai & Lee assume no special proportions are needed for mobility (assumption iii):
    /// here some pair only works because radii match exactly, so a manufacturing tolerance
    /// would lock or free a joint.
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
    ///   <capstan:pulley name="p3" joint="j2" radius="0.01" fixed_to="l2"/>
    ///   <capstan:tendon name="a" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p2" sense="+"/>
    ///   </capstan:tendon>
    ///   <capstan:tendon name="b" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p3" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Route the second tendon over its own idler, or merge the two pulleys into one.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::DEPENDENT_PULLEY_PAIRS,
        name: "dependent-pulley-pairs",
        check_urdf: Accepts,
        check: None,
    }
}
