//! T022: reported by the tendon extension reader and analysis
//! (`crate::analysis::statics`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A spring on a joint that no tendon or drive reaches.
    ///
    /// ## What it checks
    /// The analysis' joints θ are those some tendon or drive reaches; a spring elsewhere has no
    /// column in K (MJCF still gets it as the joint's stiffness).
    ///
    /// ## Why
    /// Usually a tendon was meant to cross that joint, or the spring names the wrong joint.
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
    ///   <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <joint name="j2" type="continuous">
    ///     <parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <capstan:spring joint="j1" stiffness="0.5"/>
    ///   <capstan:spring joint="j2" stiffness="0.5"/>
    ///   <capstan:tendon name="t" type="open">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Route a tendon over the joint, or fix the spring's `joint`.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::SPRING_OUTSIDE_ANALYSIS,
        name: "spring-outside-analysis",
        check_urdf: Accepts,
        check: None,
    }
}
