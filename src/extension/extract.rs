//! The extension elements of a robot as a standalone XML document, for
//! schema validation (`schema/capstan-tendon.xsd`): a URDF's `<robot>` root
//! is in no namespace, so the schema validates a `<capstan:extension>`
//! wrapper holding copies of the extension elements, as written.

use super::read::is_ext;
use crate::model::{Robot, TENDON_NS};
use crate::xml::write::write_node;
use crate::xml::{Document, escape_attr};

/// `<capstan:extension>` with every extension element of the robot, or
/// `None` when it has none. The wrapper repeats the `<robot>` element's
/// namespace declarations so the copies' prefixes stay bound.
pub fn extension_document(doc: &Document, robot: &Robot) -> Option<String> {
    let ids: Vec<_> = robot
        .other
        .iter()
        .copied()
        .filter(|&id| doc.element(id).is_some_and(is_ext))
        .collect();
    if ids.is_empty() {
        return None;
    }
    let mut out =
        format!("<?xml version=\"1.0\"?>\n<capstan_x:extension xmlns:capstan_x=\"{TENDON_NS}\"");
    let root = doc.root.and_then(|r| doc.element(r));
    for a in root.into_iter().flat_map(|r| r.attrs()) {
        if a.name().starts_with("xmlns:") && a.name() != "xmlns:capstan_x" {
            out.push_str(&format!(" {}=\"{}\"", a.name(), escape_attr(a.value())));
        }
    }
    out.push_str(">\n");
    for id in ids {
        out.push_str("  ");
        write_node(doc, id, &mut out);
        out.push('\n');
    }
    out.push_str("</capstan_x:extension>\n");
    Some(out)
}
