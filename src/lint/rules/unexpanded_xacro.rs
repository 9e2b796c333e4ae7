use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A `.urdf` file holds a xacro substitution where a number must be.
    ///
    /// ## What it checks
    /// A file whose name does not end in `.xacro` but whose root declares
    /// `xmlns:xacro` and which uses `${…}` or `$(…)` is expanded as xacro
    /// by capstan (as `xacro` would). Every number attribute of the file as
    /// written (an origin's `xyz`, a `<mass value>`, a `<limit>`, a
    /// geometry size, …, outside `xacro:` elements) that still holds such a
    /// substitution is reported. Substitutions in names and file names are
    /// not: the consumers read them as literal text.
    ///
    /// ## Why
    /// urdfdom and MuJoCo read a `.urdf` as it is, without xacro: urdfdom
    /// refuses the file ("Unable to parse component [$(optenv] to a
    /// double"), so robot_state_publisher and RViz cannot load it, and
    /// MuJoCo's importer stops with "bad format in attribute". capstan's
    /// other findings, and `convert`, are about the expansion.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j" type="fixed">
    ///     <parent link="a"/>
    ///     <child link="b"/>
    ///     <origin xyz="$(optenv B_XYZ 0 0 1)"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Ship xacro's output (`xacro robot.urdf > robot.urdf` from the
    /// source), or name the file `.urdf.xacro` so every tool expands it.
    ///
    /// ## check_urdf
    /// Rejects the file ("Unable to parse component [$(optenv] to a double").
    pub static RULE = {
        code: codes::UNEXPANDED_XACRO,
        name: "unexpanded-xacro",
        check_urdf: Rejects,
        check: None,
    }
}
