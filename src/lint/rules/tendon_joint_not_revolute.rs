//! T005: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A pulley or drive is on a joint that is not revolute or continuous.
    ///
    /// ## What it checks
    /// The joint of a `<capstan:pulley>` or `<capstan:drive>` must be a revolute or
    /// continuous joint of the equivalent chain (not fixed, prismatic, planar or floating,
    /// nor the joint of a `link` pulley).
    ///
    /// ## Why
    /// A pulley needs a turning pair on its axis (Tsai & Lee, characteristic v); a
    /// prismatic or fixed joint has none.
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
    ///   <joint name="j2" type="prismatic">
    ///     <parent link="l1"/><child link="l2"/>
    ///     <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
    ///     <limit lower="0" upper="0.1" effort="10" velocity="1"/>
    ///   </joint>
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01"/>
    ///   <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l2"/>
    ///   <capstan:tendon name="t" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p2" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Put the pulley on a revolute or continuous joint, or make the joint one.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_JOINT_NOT_REVOLUTE,
        name: "tendon-joint-not-revolute",
        check_urdf: Accepts,
        check: None,
    }
}
