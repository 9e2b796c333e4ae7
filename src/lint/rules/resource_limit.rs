use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The input exceeds a resource limit.
    ///
    /// ## What it checks
    /// Element nesting deeper than `--max-xml-depth` (default 1000), more
    /// than `--max-xml-nodes` nodes (default 20,000,000), or a file larger
    /// than `--max-file-size`. The message names the limit.
    ///
    /// ## Why
    /// capstan runs unattended in CI on files anyone can commit; limits keep
    /// a hostile file from exhausting memory or the stack.
    ///
    /// ## Example
    /// A file of 100,000 nested `<a>` elements.
    ///
    /// ## Fix
    /// Real robots are nowhere near the defaults; raise the limit with the
    /// flag the message names if yours is.
    ///
    /// ## check_urdf
    /// Parses deep files (tinyxml2 has a depth limit of its own) and
    /// rejects them only if they are not URDF.
    pub static RULE = {
        code: codes::RESOURCE_LIMIT,
        name: "resource-limit",
        check_urdf: NotApplicable,
        check: None,
    }
}
