use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A number is NaN, infinite, too large for a double, or not a number.
    ///
    /// ## What it checks
    /// Every numeric attribute (origins, axes, limits, masses, inertias,
    /// sizes, colours, reductions) must hold finite decimal numbers, and
    /// vectors the right count of them (`xyz` three, `rgba` four).
    ///
    /// ## Why
    /// urdfdom refuses unparseable numbers; NaN and infinity parse in some
    /// tools and poison every computation downstream.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="fixed">
    ///     <origin xyz="0 0 O.1"/>
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Write the number (`0.1`, here the letter O was typed for a zero).
    ///
    /// ## check_urdf
    /// Rejects the file ("Unable to parse component [O.1] to a double").
    pub static RULE = {
        code: codes::INVALID_NUMBER,
        name: "invalid-number",
        check_urdf: Rejects,
        check: None,
    }
}
