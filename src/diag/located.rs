//! Diagnostics with their positions resolved to file names, lines and
//! columns, for the machine formats (JSON, SARIF, GitHub, JUnit) that do
//! not need the source text.

use super::{Diagnostic, Severity};
use crate::source::SourceMap;

#[derive(Clone, Debug, PartialEq)]
pub struct Located {
    pub code: &'static str,
    pub severity: Severity,
    pub message: String,
    pub file: String,
    /// 1-based; `None` for a file that could not be read.
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub end_line: Option<usize>,
    pub end_column: Option<usize>,
    pub help: Option<String>,
}

/// Resolves a diagnostic's primary position. `fallback` names the file
/// when the diagnostic has no span.
pub fn locate(d: &Diagnostic, sources: &SourceMap, fallback: &str) -> Located {
    let mut l = Located {
        code: d.code.as_str(),
        severity: d.severity,
        message: d.message.clone(),
        file: d.file_name.clone().unwrap_or_else(|| fallback.to_string()),
        line: None,
        column: None,
        end_line: None,
        end_column: None,
        help: d.help.clone(),
    };
    if let Some(span) = d.span {
        if let Some(f) = sources.get(span.file) {
            let a = f.line_col(span.start as usize);
            let b = f.line_col(span.end as usize);
            l.file = f.name.clone();
            l.line = Some(a.line);
            l.column = Some(a.col);
            l.end_line = Some(b.line);
            l.end_column = Some(b.col);
        }
    }
    l
}
