//! T019: reported by the tendon extension reader and analysis
//! (`crate::analysis::statics`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A spring on a joint that cannot take one.
    ///
    /// ## What it checks
    /// A `<capstan:spring>` names a revolute, continuous or prismatic joint of the equivalent
    /// chain: not a fixed joint, nor the joint a `link` pulley hangs from (not in the chain).
    ///
    /// ## Why
    /// A fixed joint does not move and a pulley link's own joint is not a joint of the chain:
    /// the spring would act on nothing the analysis or MuJoCo knows.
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
    ///   <link name="tip"/>
    ///   <joint name="tip_fixed" type="fixed"><parent link="l1"/><child link="tip"/></joint>
    ///   <capstan:spring joint="tip_fixed" stiffness="0.5"/>
    ///   <capstan:tendon name="t" type="open">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Put the spring on the moving joint it returns.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::SPRING_BAD_JOINT,
        name: "spring-bad-joint",
        check_urdf: Accepts,
        check: None,
    }
}
