//! T014: reported by the tendon extension reader and analysis
//! (`crate::extension`, `crate::analysis`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The mechanism is not controllable.
    ///
    /// ## What it checks
    /// Stacking the tendon rows and drive rows into M (open tendons pull only), every joint
    /// torque must be reachable: rank M N = n and some tension vector with (M N)ᵀ f = 0 is
    /// strictly positive on the open tendons. The message gives a joint motion that no
    /// inputs can resist, by joint names.
    ///
    /// ## Why
    /// An uncontrollable joint flops: some load moves it whatever the actuators do. Driven
    /// only by open tendons, n joints need at least n + 1 of them.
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
    ///   <capstan:tendon name="t" type="open">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Add tendons or drives (here a second open tendon with `sense="-"`), or use endless
    /// tendons.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::NOT_CONTROLLABLE,
        name: "mechanism-not-controllable",
        check_urdf: Accepts,
        check: None,
    }
}
