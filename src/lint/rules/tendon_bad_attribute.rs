//! T003: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// An extension element has a missing or invalid attribute, or an unknown child.
    ///
    /// ## What it checks
    /// Names, `type` (`open` or `endless`), wrap `sense` (`+` or `-`), exactly one of
    /// `joint`/`link` on a pulley, numbers (`offset`, `width`, actuator `reduction`,
    /// `max_tension`, `max_torque`: finite, and > 0 where they are sizes or limits), and the
    /// children of `<capstan:tendon>` (wraps, then at most one actuator).
    ///
    /// ## Why
    /// A guessed default (a sense, a type) would silently change the coupling matrix.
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
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01" fixed_to="l1"/>
    ///   <capstan:tendon name="t" type="endless">
    ///     <capstan:wrap pulley="p1" sense="up"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Write what the message asks for (here `sense="+"` or `sense="-"`).
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_BAD_ATTRIBUTE,
        name: "tendon-bad-attribute",
        check_urdf: Accepts,
        check: None,
    }
}
