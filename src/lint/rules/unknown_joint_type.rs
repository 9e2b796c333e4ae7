use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A joint's `type` is not one of the six URDF types.
    ///
    /// ## What it checks
    /// `type` must be revolute, continuous, prismatic, fixed, floating or
    /// planar (lower case).
    ///
    /// ## Why
    /// urdfdom refuses the file; simulators would not know how the joint moves.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="hinge">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Use a URDF type: `hinge` is `revolute` (with a `<limit>`) or `continuous`.
    ///
    /// ## check_urdf
    /// Rejects the file ("Joint [j] has no known type [hinge]").
    pub static RULE = {
        code: codes::UNKNOWN_JOINT_TYPE,
        name: "unknown-joint-type",
        check_urdf: Rejects,
        check: None,
    }
}
