//! T002: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A pulley's radius is missing, zero, negative or not a number.
    ///
    /// ## What it checks
    /// `radius` of every `<capstan:pulley>` is required, a finite number, > 0 (metres).
    ///
    /// ## Why
    /// Tendon displacement is radius times rotation: a zero or negative radius has no
    /// physical meaning and makes the coupling matrix wrong or singular.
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
    ///   <capstan:pulley name="p1" joint="j1" radius="0" fixed_to="l1"/>
    ///   <capstan:tendon name="t" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give the pitch radius in metres, e.g. `radius="0.01"`.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::PULLEY_BAD_RADIUS,
        name: "pulley-bad-radius",
        check_urdf: Accepts,
        check: None,
    }
}
