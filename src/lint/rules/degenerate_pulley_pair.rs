//! T016: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The two pulleys of a pair are fixed to the same body.
    ///
    /// ## What it checks
    /// For consecutive wraps, the two pulleys must not both be rigid with the carrier link.
    ///
    /// ## Why
    /// The pair's fundamental circuit has no turning pair (Tsai & Lee, characteristic iii):
    /// its equation says nothing, so the tendon segment is useless or the `fixed_to` is wrong.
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
    ///   <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l1"/>
    ///   <capstan:tendon name="t" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p2" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Fix the pulleys where they are meant to be (often the distal one to the next link),
    /// or make one an idler.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::DEGENERATE_PULLEY_PAIR,
        name: "degenerate-pulley-pair",
        check_urdf: Accepts,
        check: None,
    }
}
