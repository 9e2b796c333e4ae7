//! T015: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The links of a robot with tendons do not form one tree.
    ///
    /// ## What it checks
    /// The equivalent open-loop chain (links welded by fixed joints are one body, `link`
    /// pulleys left out) must be one tree: one root, every other link with one parent.
    ///
    /// ## Why
    /// The mechanism graph's turning pairs must form a tree (Tsai & Lee, characteristic ii);
    /// otherwise the joint angles are not independent coordinates.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:capstan="urn:capstan:tendon:1">
    ///   <link name="base"/>
    ///   <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <link name="stray"/>
    ///   <joint name="j1" type="continuous">
    ///     <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <joint name="j2" type="continuous">
    ///     <parent link="l1"/><child link="l2"/>
    ///     <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
    ///   </joint>
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01" fixed_to="l1"/>
    ///   <capstan:tendon name="t" type="endless">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Connect every link to the tree (here attach `stray` with a joint), or remove it.
    ///
    /// ## check_urdf
    /// Rejects this example: it has two root links.
    pub static RULE = {
        code: codes::TENDON_CHAIN_NOT_TREE,
        name: "tendon-chain-not-tree",
        check_urdf: Rejects,
        check: None,
    }
}
