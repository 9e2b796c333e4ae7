//! Whole-run reports in the machine formats CI systems read: JSON
//! (`docs/json-format.md`), SARIF 2.1.0 (GitHub code scanning), GitHub
//! workflow commands, and JUnit XML. The human format is rendered per file
//! by `diag::render::human`, which needs the source text.

mod github;
mod junit;
mod sarif;

pub use github::github;
pub use junit::junit;
pub use sarif::sarif;

use crate::diag::Severity;
use crate::diag::located::Located;

/// What one file produced.
#[derive(Clone, Debug, Default)]
pub struct FileReport {
    /// The path as shown to the user.
    pub path: String,
    pub diagnostics: Vec<Located>,
    /// The human rendering (snippets), made while the source was at hand.
    pub human: String,
    /// Each diagnostic as its JSON object (docs/json-format.md), with
    /// secondary labels and byte offsets.
    pub json: Vec<serde_json::Value>,
    /// The file could not be read at all.
    pub io_error: bool,
}

/// Counts over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Summary {
    pub files: usize,
    pub errors: usize,
    pub warnings: usize,
}

pub fn summarize(files: &[FileReport]) -> Summary {
    let all = files.iter().flat_map(|f| &f.diagnostics);
    let (mut errors, mut warnings) = (0, 0);
    for d in all {
        match d.severity {
            Severity::Error => errors += 1,
            Severity::Warning => warnings += 1,
            Severity::Info => {}
        }
    }
    Summary {
        files: files.len(),
        errors,
        warnings,
    }
}

/// The JSON report (format version 1, see docs/json-format.md).
pub fn json(files: &[FileReport]) -> String {
    let diags: Vec<serde_json::Value> = files.iter().flat_map(|f| f.json.iter().cloned()).collect();
    let s = summarize(files);
    let v = serde_json::json!({
        "version": 1,
        "diagnostics": diags,
        "summary": { "files": s.files, "errors": s.errors, "warnings": s.warnings },
    });
    let mut text = serde_json::to_string_pretty(&v).unwrap_or_default();
    text.push('\n');
    text
}
