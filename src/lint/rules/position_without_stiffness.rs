//! T021: reported by the tendon extension reader and analysis
//! (`crate::analysis::statics`), not by a pass over the URDF IR.

use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A position actuator on an inextensible tendon.
    ///
    /// ## What it checks
    /// `control="position"` on an `<capstan:actuator>` requires the tendon's `stiffness`: the
    /// actuator sets the drawn-out length and pulls through that elasticity.
    ///
    /// ## Why
    /// A position actuator's tension is stiffness · (s_command − s); without a stiffness it is
    /// undefined, and MuJoCo's `<position>` actuator has no gain `kp`.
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
    ///   <capstan:spring joint="j1" stiffness="0.5"/>
    ///   <capstan:tendon name="t" type="open">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:actuator name="m" control="position"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give the tendon's `stiffness` (N/m), or use `control="force"`.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::POSITION_WITHOUT_STIFFNESS,
        name: "position-without-stiffness",
        check_urdf: Accepts,
        check: None,
    }
}
