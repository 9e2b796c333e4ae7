//! T009: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// Two consecutive wraps have no carrier.
    ///
    /// ## What it checks
    /// Consecutive wraps of a tendon are on consecutive joint axes of the chain, proximal
    /// first: the child link of the first axis is the parent of the second (the carrier).
    /// The message says which case failed: same axis, listed distal first, or not adjacent.
    ///
    /// ## Why
    /// Every pulley pair needs a carrier keeping the centre distance constant (Tsai & Lee,
    /// assumption iv and characteristic vi); without it the fundamental circuit equation does
    /// not exist.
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
    ///     <capstan:wrap pulley="p2" sense="+"/>
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// List the wraps from the root outwards, one per axis, with an idler on every axis passed.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_NO_CARRIER,
        name: "tendon-no-carrier",
        check_urdf: Accepts,
        check: None,
    }
}
