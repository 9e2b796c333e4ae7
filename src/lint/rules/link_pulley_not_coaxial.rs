//! T013: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A `link` pulley is coaxial with no arm joint.
    ///
    /// ## What it checks
    /// A `<capstan:pulley link="L">` needs L to hang from its parent by a revolute or
    /// continuous joint whose axis is the same line, at the zero configuration, as the axis
    /// of a joint of the chain (within 1e-6 rad and 1e-6 m).
    ///
    /// ## Why
    /// The pulley turns about that arm joint; if no joint shares its axis, the CAD model
    /// puts it somewhere no tendon analysis can place it.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:capstan="urn:capstan:tendon:1">
    ///   <link name="base"/>
    ///   <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <link name="wheel"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <joint name="j1" type="continuous">
    ///     <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <joint name="j2" type="continuous">
    ///     <parent link="l1"/><child link="l2"/>
    ///     <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <joint name="wheel_joint" type="continuous">
    ///     <parent link="l1"/><child link="wheel"/>
    ///     <origin xyz="0.05 0.02 0"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <capstan:pulley name="p1" link="wheel" radius="0.01"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Put the pulley link's joint on the arm joint's axis (same origin line and direction),
    /// or give the pulley `joint="…"` instead.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::LINK_PULLEY_NOT_COAXIAL,
        name: "link-pulley-not-coaxial",
        check_urdf: Accepts,
        check: None,
    }
}
