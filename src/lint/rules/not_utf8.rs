use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The file is not UTF-8 text.
    ///
    /// ## What it checks
    /// Bytes that are not valid UTF-8 (binary files, Latin-1 text) and
    /// UTF-16 files (recognised by their byte order mark). The diagnostic
    /// points at the first bad byte.
    ///
    /// ## Why
    /// URDF tools (urdfdom, ros2_control, MuJoCo) read UTF-8 only.
    ///
    /// ## Example
    /// A file saved as UTF-16 by a Windows editor.
    ///
    /// ## Fix
    /// Save the file as UTF-8 (`iconv -f UTF-16 -t UTF-8`).
    ///
    /// ## check_urdf
    /// Rejects UTF-16 files; may accept some invalid UTF-8 inside text.
    pub static RULE = {
        code: codes::NOT_UTF8,
        name: "not-utf8",
        check_urdf: NotApplicable,
        check: None,
    }
}
