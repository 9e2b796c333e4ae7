//! The JSON form (format version 1, `docs/json-format.md`): one object per
//! diagnostic, with secondary labels and byte offsets.
#![allow(
    clippy::indexing_slicing,
    reason = "serde_json::Value indexing: reading a missing key or index gives Null, and writes go to objects built in this module"
)]

use crate::diag::{Diagnostic, text};
use crate::source::{SourceMap, Span};

/// One diagnostic as a JSON object (see docs/json-format.md).
pub fn json_value(d: &Diagnostic, sources: &SourceMap) -> serde_json::Value {
    use serde_json::json;
    let loc = |s: Span| {
        let f = sources.get(s.file);
        let a = f.map(|f| f.line_col(s.start as usize));
        let b = f.map(|f| f.line_col(s.end as usize));
        json!({
            "file": f.map(|f| text::escape(&f.name).into_owned()),
            "line": a.map(|l| l.line),
            "column": a.map(|l| l.col),
            "end_line": b.map(|l| l.line),
            "end_column": b.map(|l| l.col),
            "byte_start": s.start,
            "byte_end": s.end,
        })
    };
    let mut v = json!({
        "code": d.code,
        "severity": d.severity.as_str(),
        "message": text::message(&d.message),
        "location": d.span.map(loc),
        "label": d.label.as_deref().map(text::message),
        "labels": d.labels.iter().map(|l| json!({"message": text::message(&l.message), "location": loc(l.span)})).collect::<Vec<_>>(),
        "help": d.help.as_deref().map(text::message),
        "notes": d.notes.iter().map(|n| text::message(n)).collect::<Vec<_>>(),
    });
    if d.span.is_none() {
        v["location"] = json!({ "file": d.file_name.as_deref().map(text::escape) });
    }
    v
}

/// The JSON report of a lint run: every file's diagnostic objects, then
/// the summary.
pub fn report(files: &[super::FileReport]) -> String {
    let diags: Vec<&serde_json::Value> = files.iter().flat_map(|f| &f.json).collect();
    let s = super::summarize(files);
    let mut v = serde_json::json!({
        "version": 1,
        "diagnostics": diags,
        "summary": { "files": s.files, "errors": s.errors, "warnings": s.warnings },
    });
    if s.skipped > 0 {
        v["summary"]["skipped"] = s.skipped.into();
    }
    let mut text = serde_json::to_string_pretty(&v).unwrap_or_default();
    text.push('\n');
    text
}
