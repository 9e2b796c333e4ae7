//! GitHub Actions workflow commands: one `::error …::message` line per
//! diagnostic, so findings appear as annotations on the pull request.

use super::FileReport;
use crate::diag::Severity;

/// Escapes data (the message) as the runner expects: `%`, CR and LF
/// encoded (a message may span lines, but never starts a new command), and
/// every other control character escaped as `\u{1b}` (the log viewer
/// would interpret ANSI sequences). Long messages are cut.
fn data(s: &str) -> String {
    let cut = crate::diag::text::truncate(s, crate::diag::text::MAX_MESSAGE);
    crate::diag::text::escape_keeping_lines(&cut)
        .replace('%', "%25")
        .replace('\r', "%0D")
        .replace('\n', "%0A")
}

/// Escapes a property value (file, title).
fn prop(s: &str) -> String {
    data(s).replace(':', "%3A").replace(',', "%2C")
}

pub fn github(files: &[FileReport]) -> String {
    let mut out = String::new();
    for d in files.iter().flat_map(|f| &f.located) {
        let level = match d.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Info => "notice",
        };
        let mut props = vec![format!("file={}", prop(&d.file))];
        if let (Some(l), Some(c)) = (d.line, d.column) {
            props.push(format!("line={l}"));
            props.push(format!("col={c}"));
        }
        if let (Some(l), Some(c)) = (d.end_line, d.end_column) {
            props.push(format!("endLine={l}"));
            props.push(format!("endColumn={c}"));
        }
        props.push(format!("title={}", prop(&format!("capstan {}", d.code))));
        out.push_str(&format!(
            "::{level} {}::{}\n",
            props.join(","),
            data(&format!("{} {}", d.code, d.message))
        ));
    }
    out
}
