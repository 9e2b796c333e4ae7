use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A check was not run: its input is past the bound that keeps its work finite.
    ///
    /// ## What it checks
    /// Nothing of its own: a rule whose work grows with the product of two
    /// sizes of the robot reports here, instead of its finding, that it did
    /// not run and why. Today that is `tendon-clearance` (T024): past
    /// 1,000,000 pairs of a tendon segment and a collision shape, or
    /// 1,000,000 triangles of collision meshes (docs/limits.md, "Bounds of
    /// the lint rules"). The warning points at the first tendon
    /// the check would have looked at and names the counts.
    ///
    /// ## Why
    /// capstan runs unattended in CI on files anyone can commit, so no rule
    /// may take unbounded time; a check that was skipped must say so rather
    /// than pass silently.
    ///
    /// ## Example
    /// A hand with 100 routed tendon segments and 20,000 collision boxes
    /// (2,000,000 segment–shape pairs).
    ///
    /// ## Fix
    /// Run the check on a model with simpler collision geometry (a few
    /// primitives or a coarse mesh per link), or ignore X005 if the check is
    /// not wanted for this robot. `--select T024` alone hides X005: select
    /// both.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::CHECK_NOT_RUN,
        name: "check-not-run",
        check_urdf: Accepts,
        check: None,
    }
}
