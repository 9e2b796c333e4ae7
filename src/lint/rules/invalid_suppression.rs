use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// A `capstan:` suppression comment is malformed or names no rule.
    ///
    /// ## What it checks
    /// `<!-- capstan: ignore CODES -->` must come just before an element and
    /// name existing rule codes, names or prefixes; `<!-- capstan:
    /// ignore-file CODES -->` silences them in the whole file.
    ///
    /// ## Why
    /// A typo in a suppression would silently suppress nothing (or, worse,
    /// be taken for a rule that does not exist); capstan treats unknown
    /// codes as errors, never silence.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <!-- capstan: ignore Q123 -->
    ///   <link name="a"/>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Name a real rule (`capstan rule` lists them): `<!-- capstan: ignore U024 -->`.
    ///
    /// ## check_urdf
    /// Accepts the file (comments are ignored).
    pub static RULE = {
        code: codes::INVALID_SUPPRESSION,
        name: "invalid-suppression",
        check_urdf: Accepts,
        check: None,
    }
}
