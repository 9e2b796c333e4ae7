//! T001: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// An extension element names a joint, link or pulley that does not exist.
    ///
    /// ## What it checks
    /// The `joint`, `link` and `fixed_to` attributes of `<capstan:pulley>`, the `joint` of
    /// `<capstan:drive>` and the `pulley` of `<capstan:wrap>` must name a URDF joint, a URDF
    /// link and a `<capstan:pulley>` of the same robot.
    ///
    /// ## Why
    /// The analysis cannot place the item; the tendon or pulley is left out and the
    /// mechanism is analysed without it.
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
    ///   <capstan:tendon name="t" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p3" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Fix the name (here `p2`), or define the missing item.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_UNKNOWN_NAME,
        name: "tendon-unknown-name",
        check_urdf: Accepts,
        check: None,
    }
}
