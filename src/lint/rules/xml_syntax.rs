use crate::diag::codes;
use crate::lint::declare_rule;

declare_rule! {
    /// The file is not well-formed XML.
    ///
    /// ## What it checks
    /// Mis-nested or unclosed tags, truncated files, bad attributes,
    /// unknown entities (DTD entities are never expanded, so entity bombs
    /// cannot blow up), text outside the root, an empty file.
    ///
    /// ## Why
    /// No tool can read the robot; the reader stops here and reports the
    /// line and column where the XML breaks.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Close every element in the order it was opened (`<link name="a"/>`).
    ///
    /// ## check_urdf
    /// Rejects the file ("Error=XML_ERROR_MISMATCHED_ELEMENT").
    pub static RULE = {
        code: codes::XML_SYNTAX,
        name: "xml-syntax",
        check_urdf: Rejects,
        check: None,
    }
}
