//! T018: reported by the tendon extension reader and analysis
//! (`crate::analysis::statics`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A stiffness that is negative, zero on a tendon, or not a number.
    ///
    /// ## What it checks
    /// A spring's `stiffness` (N·m/rad, N/m on a prismatic joint) must be finite and ≥ 0, a
    /// tendon's `stiffness` (N/m) finite and > 0; a spring's `rest` must be a finite number.
    ///
    /// ## Why
    /// A negative stiffness pushes a joint away from rest (the mechanism has no stable posture),
    /// and a tendon of zero stiffness transmits nothing.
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
    ///   <capstan:spring joint="j1" stiffness="-0.5"/>
    ///   <capstan:tendon name="t" type="open">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give a stiffness ≥ 0 (a tendon: > 0, or leave it out for an inextensible one).
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::BAD_STIFFNESS,
        name: "bad-stiffness",
        check_urdf: Accepts,
        check: None,
    }
}
